/// The spherical-wrist family with axes 2 and 3 parallel: most industrial arms (ABB IRB,
/// KUKA KR, FANUC, Yaskawa, Kawasaki, Staubli, Denso, the Puma 560). Its structure test, its
/// form, its solver (all 8 solutions by Subproblems 4, 3 and 1 for the arm and the wrist of
/// spherical_wrist.hpp, written once over the lane type), branch names and measures.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "geoik/families/spherical_wrist.hpp"
#include "geoik/family.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/lane_io.hpp"
#include "geoik/lane_pose.hpp"
#include "geoik/lane_sp.hpp"
#include "geoik/lanes.hpp"
#include "geoik/measures.hpp"

namespace geoik {

/// Inverse kinematics of a spherical-wrist arm with axes 2 and 3 parallel.
///
/// Preconditions (the form, SphericalTwoParallelFamily::form): h3 = h2, p_45 = p_56 = 0
/// (joint origins 4, 5, 6 at the wrist centre). The centre c = p_0T - R_06 p_6T with
/// R_06 = R_0T R_6T^T depends on q1, q2, q3 alone, p_06 = c - p_01 = R_01 (p_12 + R_12 (p_23
/// + R_23 p_34)). Projecting onto h2 removes q2 and q3 (h2^T R_12 = h2^T R_23 = h2^T):
///   q1   SP4   h2^T R_10 p_06 = h2^T (p_12 + p_23 + p_34)
///   q3   SP3   ||p_23 + R_23 p_34|| = ||d||,  d = R_10 p_06 - p_12
///   q2   SP1   R_12 (p_23 + R_23 p_34) = d
///   q4, q5, q6: the spherical wrist (spherical::Wrist) from R_36 = R_03^T R_06, with
///   R_03 = R(h1, q1) R(h2, q2 + q3).
/// Output: always 8 solutions, solution 4*b1 + 2*b3 + b5 taking root b1 of q1 (shoulder), b3
/// of q3 (elbow) and b5 of q5 (wrist). Where a subproblem has only its least-squares root,
/// both branches carry it, flagged is_ls: q1 when the wrist centre is nearer axis 1 than the
/// lateral offset h2^T (p_12 + p_23 + p_34) allows, q3 when the elbow cannot reach it. Angles
/// in [-pi, pi].
/// Singular poses: the shoulder (centre on axis 1, no lateral offset): every q1 places it, the
/// two shoulder branches take q1 half a turn apart (0 and pi on the axis exactly); the wrist (q5 = 0): q4 = 0 and q6 completes the
/// orientation; shoulder and elbow folds (tangent cases of q1 and q3): the double root twice,
/// flagged exact within a relative 1e-12. A pose whose centre is more than 1e6 arm sizes away
/// is pulled in along its direction and flagged.
/// The position needs only the first three joints, so no answer depends on the wrist's
/// conditioning: every solution is exact to rounding, at and next to the singularities.
/// Every pose, alone or in a stack, runs the same lane code (lane_io.hpp). No heap.
template <typename T>
class SphericalTwoParallelSolver
    : public lanes::PoseCalls<SphericalTwoParallelSolver<T>, T, 8, 6> {
 public:
  static constexpr int max_solutions = 8, dof = 6;
  using Scalar = T;

  /// kin in the family's form; sign[j] = -1 where the form flipped axis j+1.
  explicit SphericalTwoParallelSolver(const Kinematics<T>& kin,
                                      const std::array<T, 6>& sign = {1, 1, 1, 1, 1, 1})
      : kin_(kin), sign_(sign),
        wrist_(Vec3<T>(kin.H.col(3)), Vec3<T>(kin.H.col(4)), Vec3<T>(kin.H.col(5))) {
    h1_ = kin.H.col(0), h2_ = kin.H.col(1);
    p_12_ = kin.P.col(1), p_23_ = kin.P.col(2), p_34_ = kin.P.col(3);
    h6_ = kin.H.col(5);
    // The folds see the pose through several rotations: a relative 1e-12, as the UR family.
    fold_ = std::max(tol<T>(), T(1e-12));
    // q1: h2^T R(-h1, q1) p_06 = b1, in SP4 form a.(sin, cos) = b with
    // a_s = (h1 x h2).p_06, a_c = (h2 - (h1.h2) h1).p_06, b = b1 - (h1.h2)(h1.p_06).
    g1_s_ = h1_.cross(h2_);
    h12_ = h1_.dot(h2_);
    g1_c_ = h2_ - h12_ * h1_;
    b1_ = h2_.dot(p_12_ + p_23_ + p_34_);
    // q3: ||R_23 p_34 + p_23|| = ||d|| as SP4 with h = p_23, p = -p_34, k = h2.
    const Vec3<T> kxp = h2_.cross(-p_34_);
    a3_s_ = p_23_.dot(kxp);
    a3_c_ = -p_23_.dot(h2_.cross(kxp));
    b3_ = p_23_.dot(h2_) * h2_.dot(-p_34_);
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
    std::array<Pk, 6> twin;
    chain<false>(X, static_cast<const Pk*>(nullptr),
                 [&](int i, Pk yi, Pk xi) { y[i] = yi, x[i] = xi; },
                 [&](int i, Pk ls) { out.ls[i] = ls; }, [&](int i, Pk ls) { twin[i] = ls; });
    lanes::atan2_lanes(y, x, a);
    for (int i = 0; i < 8; ++i) {
      const int b1 = i >> 2, b3 = (i >> 1) & 1, b5 = i & 1, i13 = i >> 1;
      const Pk q3 = lanes::from_centre(q3_centre_, a[2 + b1], twin[b1], b3);
      const Pk q5 = lanes::from_centre(q5_centre_, a[8 + i13], twin[2 + i13], b5);
      assemble(a[b1], q3, a[4 + i13], q5, a[12 + i], a[20 + i], out.q[i]);
    }
  }

  /// One solution per lane: lane l's branch is branch[l] in [0, 8).
  template <typename P>
  void solve_branch_lanes(const lanes::PoseIn<T, P>& X, lanes::Pack<T, P> branch,
                          lanes::SolutionsOut<T, P, 1, 6>& out) const {
    using Pk = lanes::Pack<T, P>;
    // Bits of the branch: b1 = branch >= 4, b3 = (branch mod 4) >= 2, b5 = branch odd.
    const std::array<Pk, 3> bits = lanes::branch_bits(branch);
    // Branch 0's slots: q1 0, q3's spread 2, q2 4, q5's spread 8, q4 12, q6 20.
    std::array<Pk, 6> y, x, a;
    std::array<Pk, 2> twin;
    const auto slot = [](int i) {
      return int(i >= 2) + int(i >= 4) + int(i >= 8) + int(i >= 12) + int(i >= 20);
    };
    chain<true>(X, bits.data(), [&](int i, Pk yi, Pk xi) { y[slot(i)] = yi, x[slot(i)] = xi; },
                [&](int, Pk ls) { out.ls[0] = ls; }, [&](int i, Pk ls) { twin[i < 2 ? 0 : 1] = ls; });
    lanes::atan2_lanes(y, x, a);
    const Pk q3 = lanes::from_centre(q3_centre_, a[1], twin[0], bits[1]);
    const Pk q5 = lanes::from_centre(q5_centre_, a[3], twin[1], bits[0]);
    assemble(a[0], q3, a[2], q5, a[4], a[5], out.q[0]);
  }

 private:
  static constexpr int slots = 28;  // q1 2, q3's spread 2, q2 4, q5's spread 4, q4 8, q6 8

  template <typename P>
  void assemble(lanes::Pack<T, P> q1, lanes::Pack<T, P> q3, lanes::Pack<T, P> q2,
                lanes::Pack<T, P> q5, lanes::Pack<T, P> q4, lanes::Pack<T, P> q6,
                lanes::Pack<T, P> (&q)[6]) const {
    q[0] = q1, q[1] = q2, q[2] = q3, q[3] = q4, q[4] = q5, q[5] = q6;
    for (int j = 0; j < 6; ++j)
      if (sign_[j] < T(0)) q[j] = -q[j];
  }

  /// The subproblems, every branch (per_lane false: each angle goes to put(i, y, x) as
  /// atan2(y, x), at index q1 [0, 2), q3's spread [2, 4) (by b1), q2 [4, 8), q5's spread
  /// [8, 12) (by b1, b3), q4 [12, 20), q6 [20, 28), by branch (b1, b3, b5) within each; each
  /// solution's flag to flag(4*b1 + 2*b3 + b5, ls), the least-squares lanes of q3 and q5 to
  /// twin(i, ls), i = b1 and 2 + 2*b1 + b3); or one branch per lane (per_lane: bits = {b5,
  /// b3, b1} lane masks choose each subproblem's root, at the indices of branch 0). q3 and q5
  /// are their constant centres +- the spread (lanes::from_centre).
  template <bool per_lane, typename P, typename Put, typename Flag, typename Twin>
  void chain(const lanes::PoseIn<T, P>& X, const lanes::Pack<T, P>* bits, Put put_xy,
             Flag flag, Twin twin) const {
    using Pk = lanes::Pack<T, P>;
    using V3 = lanes::V3<T, P>;
    using CS = lanes::CS<T, P>;
    constexpr int roots = per_lane ? 1 : 2;
    const auto pick = [&](const lanes::Roots<T, P>& r, int bit, int b) {
      return lanes::pick_root<per_lane>(r, bits, bit, b);
    };
    const auto put = [&](int i, const CS& c) { put_xy(i, c.s, c.c); };

    const lanes::Pose06<T, P> X6 = lanes::pose06(X, kin_, far_);
    const V3& p_06 = X6.p;  // the wrist centre from joint 1's origin
    const V3 R_06_h6 = X6.times(h6_), R_06_x6 = X6.times(wrist_.x6());

    const Pk a1_s = lanes::dot(g1_s_, p_06), a1_c = lanes::dot(g1_c_, p_06);
    const Pk t1 = fold_ * lanes::sqrt(lanes::squared_norm(p_06));
    lanes::Roots<T, P> q1 = lanes::sp4(a1_s, a1_c, b1_ - h12_ * lanes::dot(h1_, p_06), t1);
    // The centre on axis 1 (within the tolerance) with no lateral offset: every q1 places
    // it; the shoulder's two branches take half a turn apart (front and back), both exact.
    const Pk free = lanes::less_equal(a1_s * a1_s + a1_c * a1_c, t1 * t1) & lanes::lnot(q1.ls);
    if (lanes::any(free))
      q1.r[1] = {lanes::select(free, -q1.r[0].c, q1.r[1].c), lanes::select(free, -q1.r[0].s, q1.r[1].s)};

    for (int b1 = 0; b1 < roots; ++b1) {
      const CS c1 = pick(q1, 2, b1), c1_inv = c1.inverse();
      put(b1, c1);
      // Seen from frame 1: the centre, and the pose's h6 and x6.
      const V3 d = lanes::rotate(h1_, c1_inv, p_06) - V3::all(p_12_);  // from joint origin 2
      const V3 v1 = lanes::rotate(h1_, c1_inv, R_06_h6);
      const V3 u1 = lanes::rotate(h1_, c1_inv, R_06_x6);
      const lanes::Roots<T, P> q3 =
          lanes::sp4(Pk::all(a3_s_), Pk::all(a3_c_),
                     half_l2_ - T(0.5) * lanes::squared_norm(d) - b3_, Pk::all(t3_));
      put(2 + b1, q3.spread);
      twin(b1, q3.ls);

      for (int b3 = 0; b3 < roots; ++b3) {
        const int i13 = 2 * b1 + b3;
        const CS c3 = pick(q3, 1, b3);
        // q2: SP1 rotating p_23 + R_23 p_34 onto d about h2.
        const V3 p_24 = V3::all(p_23_) + lanes::rotate(h2_, c3, p_34_);
        const V3 kxp = lanes::cross(h2_, p_24);
        const CS c2 = lanes::unit_pair(-lanes::dot(lanes::cross(h2_, kxp), d), lanes::dot(kxp, d));
        put(4 + i13, c2);
        // Frame 3 is frame 1 turned by q2 + q3 about h2 (h3 = h2).
        const CS c23_inv{c2.c * c3.c - c2.s * c3.s, -(c2.s * c3.c + c2.c * c3.s)};
        const V3 v = lanes::rotate(h2_, c23_inv, v1), u = lanes::rotate(h2_, c23_inv, u1);
        const lanes::Roots<T, P> q5 = wrist_.q5(v);
        put(8 + i13, q5.spread);
        twin(2 + i13, q5.ls);

        for (int b5 = 0; b5 < roots; ++b5) {
          const int i = 4 * b1 + 2 * b3 + b5;
          const CS c5 = pick(q5, 0, b5);
          const CS c4 = wrist_.q4(v, c5);
          put(12 + i, c4);
          Pk y6, x6;
          wrist_.q6(u, c4, c5, y6, x6);
          put_xy(20 + i, y6, x6);
          // A Subproblem 4 set is all exact or a single least-squares root: ls speaks for it.
          flag(i, q1.ls | q3.ls | q5.ls | X6.far);
        }
      }
    }
  }

  Kinematics<T> kin_;
  std::array<T, 6> sign_;
  spherical::Wrist<T> wrist_;
  Vec3<T> h1_, h2_, h6_, p_12_, p_23_, p_34_, g1_s_, g1_c_;
  T fold_, h12_, b1_, a3_s_, a3_c_, b3_, q3_centre_, q5_centre_, half_l2_, t3_, far_;
};

/// The family's description, for the registry (families.hpp) and the near-family path.
struct SphericalTwoParallelFamily {
  static constexpr const char* name = "spherical_two_parallel";
  static constexpr const char* title = "spherical wrist, axes 2 and 3 parallel";
  static constexpr int dof = 6, max_solutions = 8;
  template <typename T> using Solver = SphericalTwoParallelSolver<T>;

  /// The structure test: axes 2 and 3 parallel on different lines, axis 1 not parallel to
  /// them (q1 must move the centre across the plane it is read in), the wrist centre off axis
  /// 3 (q3 must move it), and a spherical wrist.
  template <typename T> static std::array<Condition, 7> conditions(const Kinematics<T>& kin) {
    const double size = double(arm_size(kin));
    const Vec3<T> h2 = kin.H.col(1), h3 = kin.H.col(2);
    const double parallel23 = double(std::atan2(h2.cross(h3).norm(), std::abs(h2.dot(h3))));
    const bool near23 = parallel23 <= near_gap;
    const auto off_axis = [&](int axis, const Vec3<T>& point) {  // 1 when on the axis
      const Vec3<T> o = point - joint_origin(kin, axis);
      return double(Vec3<T>(kin.H.col(axis)).cross(o).norm()) / size <= 1e-9 ? 1.0 : 0.0;
    };
    const spherical::WristCentre<T> c = spherical::wrist_centre(kin);
    const Vec3<T> centre = joint_origin(kin, 4) + c.u45 * Vec3<T>(kin.H.col(4));
    const std::array<Condition, 3> w = spherical::wrist_conditions(kin, size);
    return {{{"axes 2 and 3 parallel", parallel23, true},
             w[0], w[1], w[2],
             {"axes 1 and 2 not parallel", axis_angle_sin(kin, 0, 1) <= T(near_gap) ? 1.0 : 0.0, false},
             {"axes 2 and 3 on different lines", near23 ? off_axis(1, joint_origin(kin, 2)) : 0.0, false},
             {"wrist centre off axis 3", c.defined ? off_axis(2, centre) : 0.0, false}}};
  }

  /// The form: h3 = h2 (axis 3 turned around if antiparallel, its joint's sign flipped) and
  /// joint origins 4, 5, 6 at the wrist centre (spherical::centre_wrist). Throws
  /// std::invalid_argument naming the first condition that fails by more than max_gap.
  template <typename T>
  static Formed<T, 6> form(const Kinematics<T>& kin, double max_gap = exact_gap) {
    require_conditions(conditions(kin), max_gap, "not a spherical-wrist arm with axes 2 and 3 parallel: ");
    Formed<T, 6> f{kin, {1, 1, 1, 1, 1, 1}};
    if (kin.H.col(2).dot(kin.H.col(1)) < T(0)) f.kin.H.col(2) *= T(-1), f.sign[2] = T(-1);
    f.kin.H.col(2) = f.kin.H.col(1);  // equal to rounding; the solver takes them as one
    spherical::centre_wrist(kin, f.kin);
    return f;
  }

  /// The exactly structured model nearest a nearly structured arm: joint origins compacted,
  /// axes 2 and 3 replaced by their mean direction (each keeping its sense), joint origins
  /// 4, 5, 6 at the mean of the wrist's two centre points.
  template <typename T> static Kinematics<T> nearest(const Kinematics<T>& kin) {
    require_conditions(conditions(kin), near_gap, "not a nearly spherical-wrist arm with axes 2 and 3 parallel: ");
    Kinematics<T> k = compact(kin);
    const T s3 = k.H.col(2).dot(k.H.col(1)) < T(0) ? T(-1) : T(1);
    const Vec3<T> mean = (k.H.col(1) + s3 * k.H.col(2)).normalized();
    k.H.col(1) = mean, k.H.col(2) = s3 * mean;
    spherical::centre_wrist(Kinematics<T>(k), k);
    return k;
  }

  template <typename T> static Solver<T> solver(const Kinematics<T>& kin) {
    const Formed<T, 6> f = form(kin);
    return Solver<T>(f.kin, f.sign);
  }

  /// Branch b = 4*b1 + 2*b3 + b5: root b1 of q1 (shoulder: front or back), b3 of q3 (elbow up
  /// or down), b5 of q5 (wrist flipped or not). Which root is which side depends on the arm,
  /// so the Python Robot names branches by the measures' signs.
  static constexpr const char* bit_names[3] = {"wrist", "elbow", "shoulder"};

  /// The near-family path's branch check (measures.hpp: the wrist about axis 4, the elbow
  /// about axis 2), the shoulder's distance over the arm's size; and the branch pairs a fold
  /// merges (branch bit, joint whose two roots coincide there).
  template <typename T, typename P>
  static std::array<lanes::Pack<T, P>, 3> measures(const Kinematics<T>& nominal,
                                                   const lanes::Joints<T, P>& q, T size) {
    return arm_measures(nominal, q, wrist_axis, elbow_axis).relative(size);
  }
  static constexpr int measure_count = 3;
  static constexpr int wrist_axis = 3, elbow_axis = 1;
  static constexpr std::array<std::pair<int, int>, 3> folds = {{{4, 0}, {2, 2}, {1, 4}}};

  /// An arm of the family, for the contract tests: the KUKA KR 6 R900 sixx as
  /// ros-industrial/kuka_experimental's kuka_kr6_support gives it (kr6r900sixx_macro.xacro,
  /// base_link to tool0), in POE: axes -z, y, y, -x, y, -x; joint origins at (0, 0, 0.4),
  /// +0.025 x, +0.455 x, +0.035 z, +0.420 x, +0.080 x; tool0 turned pi/2 about y.
  template <typename T> static Kinematics<T> example() {
    Kinematics<T> kin;
    kin.H << 0, 0, 0, -1, 0, -1,
             0, 1, 1, 0, 1, 0,
             -1, 0, 0, 0, 0, 0;
    kin.P.setZero();
    kin.P(2, 0) = T(0.4);
    kin.P(0, 1) = T(0.025);
    kin.P(0, 2) = T(0.455);
    kin.P(2, 3) = T(0.035);
    kin.P(0, 4) = T(0.42);
    kin.P(0, 5) = T(0.08);
    kin.R_6T << 0, 0, 1,
                0, 1, 0,
                -1, 0, 0;
    return kin;
  }
};

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
