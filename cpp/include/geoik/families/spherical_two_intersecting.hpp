/// The spherical-wrist family with axes 1 and 2 intersecting: a shoulder whose first two axes
/// meet in one point, any elbow axis (axes 2 and 3 need not be parallel), a spherical wrist.
/// Its structure test, its form, its solver (all 8 solutions by Subproblems 3, 2 and 1 for
/// the arm and the wrist of spherical_wrist.hpp, written once over the lane type), branch
/// names and measures.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "geoik/axes.hpp"
#include "geoik/families/spherical_wrist.hpp"
#include "geoik/family.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/lane_io.hpp"
#include "geoik/lane_pose.hpp"
#include "geoik/lane_sp.hpp"
#include "geoik/lanes.hpp"
#include "geoik/measures.hpp"

namespace geoik {

/// Inverse kinematics of a spherical-wrist arm whose axes 1 and 2 intersect.
///
/// Preconditions (the form, SphericalTwoIntersectingFamily::form): p_12 = 0 (joint origins 1
/// and 2 where axes 1 and 2 meet), p_45 = p_56 = 0 (joint origins 4, 5, 6 at the wrist
/// centre). The centre seen from joint origin 1, p_06 = c - p_01 = R_01 R_12 x with
/// x = p_23 + R_23 p_34, depends on q1, q2, q3 alone; rotations keep lengths, so:
///   q3       SP3  ||p_23 + R(h3, q3) p_34|| = ||p_06||  (as SP4 with constant coefficients)
///   q1, q2   SP2  R(h2, q2) x = R(h1, -q1) p_06         (two cones meet in z, lanes::sp2)
///   q4, q5, q6: the spherical wrist (spherical::Wrist) from R_36 = R_03^T R_06, with
///   R_03 = R(h1, q1) R(h2, q2) R(h3, q3).
/// Output: always 8 solutions, solution 4*b1 + 2*b3 + b5 taking root b1 of Subproblem 2
/// (shoulder: q1 and q2 together), b3 of q3 (elbow) and b5 of q5 (wrist). Where a subproblem
/// has only its least-squares root, both branches carry it, flagged is_ls: q3 when the elbow
/// cannot bring the centre to its distance from the shoulder point, q1 and q2 when the two
/// cones miss each other. Angles in [-pi, pi].
/// Singular poses: the shoulder (the centre on axis 1): every q1 places it, the two shoulder
/// branches take q1 = 0 and pi (q2 is the same for both); the wrist (q5 = 0): q4 = 0 and q6
/// completes the orientation; shoulder and elbow folds (tangent cases of Subproblems 2 and
/// 3): the double root twice, flagged exact within a relative 1e-12. A pose whose centre is
/// more than 1e6 arm sizes away is pulled in along its direction and flagged.
/// The position needs only the first three joints, so no answer depends on the wrist's
/// conditioning. Every pose, alone or in a stack, runs the same lane code (lane_io.hpp). No
/// heap.
template <typename T>
class SphericalTwoIntersectingSolver
    : public lanes::PoseCalls<SphericalTwoIntersectingSolver<T>, T, 8, 6> {
 public:
  static constexpr int max_solutions = 8, dof = 6;
  using Scalar = T;

  /// kin in the family's form; sign[j] = -1 where the form flipped axis j+1 (this family's
  /// form flips none; kept for the common interface).
  explicit SphericalTwoIntersectingSolver(const Kinematics<T>& kin,
                                          const std::array<T, 6>& sign = {1, 1, 1, 1, 1, 1})
      : kin_(kin), sign_(sign),
        wrist_(Vec3<T>(kin.H.col(3)), Vec3<T>(kin.H.col(4)), Vec3<T>(kin.H.col(5))) {
    h1_ = kin.H.col(0), h2_ = kin.H.col(1), h3_ = kin.H.col(2), h6_ = kin.H.col(5);
    p_23_ = kin.P.col(2), p_34_ = kin.P.col(3);
    // The folds see the pose through several rotations: a relative 1e-12, as the UR family.
    fold_ = std::max(tol<T>(), T(1e-12));
    // q3: p_23^T R(h3, q3) p_34 = (||p_06||^2 - ||p_23||^2 - ||p_34||^2) / 2, in SP4 form
    // a.(sin, cos) = b with a_s = p_23.(h3 x p_34), a_c = -p_23.(h3 x (h3 x p_34)) and the
    // constant part (p_23.h3)(h3.p_34) moved to b.
    const Vec3<T> kxp = h3_.cross(p_34_);
    a3_s_ = p_23_.dot(kxp);
    a3_c_ = -p_23_.dot(h3_.cross(kxp));
    b3_ = p_23_.dot(h3_) * h3_.dot(p_34_);
    q3_centre_ = std::atan2(a3_s_, a3_c_);
    q5_centre_ = wrist_.q5_centre();
    half_l2_ = T(0.5) * (p_23_.squaredNorm() + p_34_.squaredNorm());
    t3_ = fold_ * std::sqrt(p_23_.squaredNorm() * p_34_.squaredNorm());
    far_ = T(1e6) * arm_size(kin);
  }

  const Kinematics<T>& kin() const { return kin_; }
  const std::array<T, 6>& sign() const { return sign_; }

  /// Every solution of one pose per lane (lane_io.hpp calls this).
  template <typename P>
  void solve_lanes(const lanes::PoseIn<T, P>& X, lanes::SolutionsOut<T, P, 8, 6>& out) const {
    using Pk = lanes::Pack<T, P>;
    std::array<Pk, slots> y, x, a;
    std::array<Pk, 5> twin;
    chain<false>(X, static_cast<const Pk*>(nullptr),
                 [&](int i, Pk yi, Pk xi) { y[i] = yi, x[i] = xi; },
                 [&](int i, Pk ls) { out.ls[i] = ls; }, [&](int i, Pk ls) { twin[i] = ls; });
    lanes::atan2_lanes(y, x, a);
    for (int i = 0; i < 8; ++i) {
      const int b3 = (i >> 1) & 1, b5 = i & 1, i13 = i >> 1;
      const Pk q3 = lanes::from_centre(q3_centre_, a[0], twin[0], b3);
      const Pk q5 = lanes::from_centre(q5_centre_, a[9 + i13], twin[1 + i13], b5);
      assemble(a[1 + i13], a[5 + i13], q3, q5, a[13 + i], a[21 + i], out.q[i]);
    }
  }

  /// One solution per lane: lane l's branch is branch[l] in [0, 8).
  template <typename P>
  void solve_branch_lanes(const lanes::PoseIn<T, P>& X, lanes::Pack<T, P> branch,
                          lanes::SolutionsOut<T, P, 1, 6>& out) const {
    using Pk = lanes::Pack<T, P>;
    // Bits of the branch: b1 = branch >= 4, b3 = (branch mod 4) >= 2, b5 = branch odd.
    const std::array<Pk, 3> bits = lanes::branch_bits(branch);
    // Branch 0's slots: q3's spread 0, q1 1, q2 5, q5's spread 9, q4 13, q6 21.
    std::array<Pk, 6> y, x, a;
    std::array<Pk, 2> twin;
    const auto slot = [](int i) {
      return int(i >= 1) + int(i >= 5) + int(i >= 9) + int(i >= 13) + int(i >= 21);
    };
    chain<true>(X, bits.data(), [&](int i, Pk yi, Pk xi) { y[slot(i)] = yi, x[slot(i)] = xi; },
                [&](int, Pk ls) { out.ls[0] = ls; }, [&](int i, Pk ls) { twin[i == 0 ? 0 : 1] = ls; });
    lanes::atan2_lanes(y, x, a);
    const Pk q3 = lanes::from_centre(q3_centre_, a[0], twin[0], bits[1]);
    const Pk q5 = lanes::from_centre(q5_centre_, a[3], twin[1], bits[0]);
    assemble(a[1], a[2], q3, q5, a[4], a[5], out.q[0]);
  }

 private:
  static constexpr int slots = 29;  // q3's spread 1, q1 4, q2 4, q5's spread 4, q4 8, q6 8

  template <typename P>
  void assemble(lanes::Pack<T, P> q1, lanes::Pack<T, P> q2, lanes::Pack<T, P> q3,
                lanes::Pack<T, P> q5, lanes::Pack<T, P> q4, lanes::Pack<T, P> q6,
                lanes::Pack<T, P> (&q)[6]) const {
    q[0] = q1, q[1] = q2, q[2] = q3, q[3] = q4, q[4] = q5, q[5] = q6;
    for (int j = 0; j < 6; ++j)
      if (sign_[j] < T(0)) q[j] = -q[j];
  }

  /// The subproblems, every branch (per_lane false: each angle goes to put(i, y, x) as
  /// atan2(y, x), at index q3's spread 0, q1 [1, 5), q2 [5, 9), q5's spread [9, 13) (by b1,
  /// b3), q4 [13, 21), q6 [21, 29), by branch (b1, b3, b5) within each; each solution's flag
  /// to flag(4*b1 + 2*b3 + b5, ls), the least-squares lanes of q3 and q5 to twin(i, ls),
  /// i = 0 and 1 + 2*b1 + b3); or one branch per lane (per_lane: bits = {b5, b3, b1} lane
  /// masks choose each subproblem's root, at the indices of branch 0). q3 and q5 are their
  /// constant centres +- the spread (lanes::from_centre).
  template <bool per_lane, typename P, typename Put, typename Flag, typename Twin>
  void chain(const lanes::PoseIn<T, P>& X, const lanes::Pack<T, P>* bits, Put put_xy,
             Flag flag, Twin twin) const {
    using Pk = lanes::Pack<T, P>;
    using V3 = lanes::V3<T, P>;
    using CS = lanes::CS<T, P>;
    constexpr int roots = per_lane ? 1 : 2;
    const auto pick_cs = [&](const CS& r0, const CS& r1, int bit, int b) {
      if constexpr (per_lane)
        return CS{lanes::select(bits[bit], r1.c, r0.c), lanes::select(bits[bit], r1.s, r0.s)};
      else
        return b == 0 ? r0 : r1;
    };
    const auto pick = [&](const lanes::Roots<T, P>& r, int bit, int b) {
      return pick_cs(r.r[0], r.r[1], bit, b);
    };
    const auto put = [&](int i, const CS& c) { put_xy(i, c.s, c.c); };
    const Pk zero = Pk::all(T(0)), one = Pk::all(T(1));

    const lanes::Pose06<T, P> X6 = lanes::pose06(X, kin_, far_);
    const V3& p_06 = X6.p;  // the wrist centre from joint 1's origin (the shoulder point)
    const V3 R_06_h6 = X6.times(h6_), R_06_x6 = X6.times(wrist_.x6());
    const Pk r2 = lanes::squared_norm(p_06);
    // The centre on axis 1: every q1 places it; the shoulder's two branches take 0 and pi.
    const Pk free = lanes::less_equal(lanes::squared_norm(lanes::cross(h1_, p_06)), zero);

    const lanes::Roots<T, P> q3 = lanes::sp4(Pk::all(a3_s_), Pk::all(a3_c_),
                                             T(0.5) * r2 - half_l2_ - b3_, Pk::all(t3_));
    put(0, q3.spread);
    twin(0, q3.ls);
    for (int b3 = 0; b3 < roots; ++b3) {
      const CS c3 = pick(q3, 1, b3);
      const V3 x = V3::all(p_23_) + lanes::rotate(h3_, c3, p_34_);
      // R(h1, -q1) p_06 = R(h2, q2) x: theta1 = -q1, theta2 = q2.
      const lanes::Roots2<T, P> s2 = lanes::sp2(h1_, p_06, h2_, x, fold_);
      CS t1[2] = {s2.t1[0], s2.t1[1]};
      if (lanes::any(free)) t1[1] = {lanes::select(free, -one, t1[1].c), lanes::select(free, zero, t1[1].s)};

      for (int b1 = 0; b1 < roots; ++b1) {
        const int i13 = 2 * b1 + b3;
        const CS c1_inv = pick_cs(t1[0], t1[1], 2, b1);  // R(h1, -q1)
        const CS c2 = pick_cs(s2.t2[0], s2.t2[1], 2, b1);
        put(1 + i13, c1_inv.inverse());
        put(5 + i13, c2);
        // The pose's h6 and x6 seen from frame 3.
        const CS c2_inv = c2.inverse(), c3_inv = c3.inverse();
        const V3 v = lanes::rotate(h3_, c3_inv, lanes::rotate(h2_, c2_inv, lanes::rotate(h1_, c1_inv, R_06_h6)));
        const V3 u = lanes::rotate(h3_, c3_inv, lanes::rotate(h2_, c2_inv, lanes::rotate(h1_, c1_inv, R_06_x6)));
        const lanes::Roots<T, P> q5 = wrist_.q5(v);
        put(9 + i13, q5.spread);
        twin(1 + i13, q5.ls);

        for (int b5 = 0; b5 < roots; ++b5) {
          const int i = 4 * b1 + 2 * b3 + b5;
          const CS c5 = pick(q5, 0, b5);
          const CS c4 = wrist_.q4(v, c5);
          put(13 + i, c4);
          Pk y6, x6;
          wrist_.q6(u, c4, c5, y6, x6);
          put_xy(21 + i, y6, x6);
          flag(i, q3.ls | s2.ls | q5.ls | X6.far);
        }
      }
    }
  }

  Kinematics<T> kin_;
  std::array<T, 6> sign_;
  spherical::Wrist<T> wrist_;
  Vec3<T> h1_, h2_, h3_, h6_, p_23_, p_34_;
  T fold_, a3_s_, a3_c_, b3_, q3_centre_, q5_centre_, half_l2_, t3_, far_;
};

/// The family's description, for the registry (families.hpp) and the near-family path.
struct SphericalTwoIntersectingFamily {
  static constexpr const char* name = "spherical_two_intersecting";
  static constexpr const char* title = "spherical wrist, axes 1 and 2 intersecting";
  static constexpr int dof = 6, max_solutions = 8;
  template <typename T> using Solver = SphericalTwoIntersectingSolver<T>;

  /// The structure test: axes 1 and 2 meet in one point (the shoulder point; parallel axes
  /// fail it), a spherical wrist, and q3 able to change the centre's distance from the
  /// shoulder point: neither the shoulder point nor the wrist centre on axis 3. Axes 2 and 3
  /// may be parallel (such an arm is also spherical_two_parallel's, which comes first in the
  /// registry, but this solver solves it as well).
  template <typename T> static std::array<Condition, 6> conditions(const Kinematics<T>& kin) {
    const double size = double(arm_size(kin));
    const bool meet = axis_angle_sin(kin, 0, 1) > T(near_gap);
    const auto off_axis = [&](int axis, const Vec3<T>& point) {  // 1 when on the axis
      const Vec3<T> o = point - joint_origin(kin, axis);
      return double(Vec3<T>(kin.H.col(axis)).cross(o).norm()) / size <= 1e-9 ? 1.0 : 0.0;
    };
    const spherical::WristCentre<T> c = spherical::wrist_centre(kin);
    const Vec3<T> centre = joint_origin(kin, 4) + c.u45 * Vec3<T>(kin.H.col(4));
    Vec3<T> shoulder = joint_origin(kin, 0);
    if (meet)
      shoulder += common_point(Vec3<T>(kin.H.col(0)), Vec3<T>(kin.H.col(1)), Vec3<T>(kin.P.col(1))).t *
                  Vec3<T>(kin.H.col(0));
    const std::array<Condition, 3> w = spherical::wrist_conditions(kin, size);
    return {{{"axes 1 and 2 intersect", meet ? double(axis_distance(kin, 0, 1)) / size : 1.0, false},
             w[0], w[1], w[2],
             {"shoulder point off axis 3", meet ? off_axis(2, shoulder) : 0.0, false},
             {"wrist centre off axis 3", c.defined ? off_axis(2, centre) : 0.0, false}}};
  }

  /// The form: joint origins 1 and 2 at the intersection of axes 1 and 2 (p_12 = 0: POE
  /// origins slide along their axes, p_12 = t h1 - u h2 => p_01 += t h1, p_23 -= u h2, as
  /// URFamily::meet) and joint origins 4, 5, 6 at the wrist centre (spherical::centre_wrist).
  /// No axis is turned around. Throws std::invalid_argument naming the first condition that
  /// fails by more than max_gap.
  template <typename T>
  static Formed<T, 6> form(const Kinematics<T>& kin, double max_gap = exact_gap) {
    require_conditions(conditions(kin), max_gap, "not a spherical-wrist arm with axes 1 and 2 intersecting: ");
    Formed<T, 6> f{kin, {1, 1, 1, 1, 1, 1}};
    meet_axes(kin, f.kin, 0);
    spherical::centre_wrist(Kinematics<T>(f.kin), f.kin);
    return f;
  }

  /// The exactly structured model nearest a nearly structured arm: joint origins compacted,
  /// axes 1 and 2 made to meet where they nearly do (joint origin 2 at axis 1's point nearest
  /// axis 2), joint origins 4, 5, 6 at the mean of the wrist's two centre points. The axes'
  /// directions are kept.
  template <typename T> static Kinematics<T> nearest(const Kinematics<T>& kin) {
    require_conditions(conditions(kin), near_gap, "not a nearly spherical-wrist arm with axes 1 and 2 intersecting: ");
    Kinematics<T> k = compact(kin);
    meet_axes(k, k, 0);
    spherical::centre_wrist(Kinematics<T>(k), k);
    return k;
  }

  template <typename T> static Solver<T> solver(const Kinematics<T>& kin) {
    const Formed<T, 6> f = form(kin);
    return Solver<T>(f.kin, f.sign);
  }

  /// Branch b = 4*b1 + 2*b3 + b5: root b1 of Subproblem 2 (q1 and q2: shoulder front or
  /// back), b3 of q3 (elbow up or down), b5 of q5 (wrist flipped or not). Which root is which
  /// side depends on the arm, so the Python Robot names branches by the measures' signs.
  static constexpr const char* bit_names[3] = {"wrist", "elbow", "shoulder"};

  /// The near-family path's branch check (measures.hpp: the wrist about axis 4, the elbow
  /// about axis 3), the shoulder's distance over the arm's size; and the branch pairs a fold
  /// merges (branch bit, joint whose two roots coincide there). Each bit flips one measure:
  /// the shoulder's is the centre's distance from the plane of axes 1 and 2, the sign of
  /// gamma in Subproblem 2; the elbow's is the slope of q3's equation, opposite at its two
  /// roots; the wrist's is sin q5's side.
  template <typename T, typename P>
  static std::array<lanes::Pack<T, P>, 3> measures(const Kinematics<T>& nominal,
                                                   const lanes::Joints<T, P>& q, T size) {
    return arm_measures(nominal, q, wrist_axis, elbow_axis).relative(size);
  }
  static constexpr int measure_count = 3;
  static constexpr int wrist_axis = 3, elbow_axis = 2;
  static constexpr std::array<std::pair<int, int>, 3> folds = {{{4, 0}, {2, 2}, {1, 4}}};

  /// An arm of the family, for the contract tests. No arm with axes 1 and 2 intersecting and
  /// axes 2 and 3 not parallel was found with a source, so this is a real spherical arm with
  /// its axis 3 tilted: the ABB IRB 120 as geoik/data/urdf/abb_irb120.urdf gives it (axes z,
  /// y, y, x, y, x; joint origins at 0, +0.29 z, +0.27 z, +0.07 z, +0.302 x, +0.072 x; tool0
  /// turned pi/2 about y), with axis 3 turned from y by 10 deg about x and then 20 deg about
  /// z: h3 = (-cos 10 sin 20, cos 10 cos 20, sin 10), 21.6 deg from axis 2.
  template <typename T> static Kinematics<T> example() {
    const double deg = 3.141592653589793 / 180;
    Kinematics<T> kin;
    kin.H << 0, 0, T(-std::cos(10 * deg) * std::sin(20 * deg)), 1, 0, 1,
             0, 1, T(std::cos(10 * deg) * std::cos(20 * deg)), 0, 1, 0,
             1, 0, T(std::sin(10 * deg)), 0, 0, 0;
    kin.P.setZero();
    kin.P(2, 1) = T(0.29);
    kin.P(2, 2) = T(0.27);
    kin.P(2, 3) = T(0.07);
    kin.P(0, 4) = T(0.302);
    kin.P(0, 5) = T(0.072);
    kin.R_6T << 0, 0, 1,
                0, 1, 0,
                -1, 0, 0;
    return kin;
  }

};

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
