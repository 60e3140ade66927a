/// The UR family: axes 2, 3, 4 parallel, axes 1-2 and 5-6 intersecting (Universal Robots and
/// the cobots that copy them). Its structure test, its form, its solver (all 8 solutions by
/// Subproblems 1, 3 and 4, written once over the lane type: a pose's branches side by side
/// on SIMD lanes, or stacks one pose per lane), its branch names and the measures that tell
/// its branches apart. The worked example of docs/architecture.md.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "geoik/family.hpp"
#include "geoik/frames.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/lane_io.hpp"
#include "geoik/lane_pose.hpp"
#include "geoik/lane_sp.hpp"
#include "geoik/lanes.hpp"
#include "geoik/measures.hpp"
#include "geoik/presets.hpp"
#include "geoik/refine.hpp"
#include "geoik/solution_set.hpp"

namespace geoik {

/// Inverse kinematics of a UR-style arm: every q with fwdkin(kin, q) = (R_0T, p_0T).
/// URSolver holds what does not depend on the pose; ur_ik(kin, R, p) builds one and solves.
///
/// Preconditions (UR form, see URFamily::form): h2 = h3 = h4, p_12 = p_56 = 0.
/// With R_06 = R_0T R_6T^T and p_06 = p_0T - p_01 - R_06 p_6T, projecting onto h2 removes
/// q2, q3, q4 (h2^T R_12 = h2^T R_23 = h2^T R_34 = h2^T), and each joint follows from one
/// subproblem (the seed's "Inverse Kinematics"):
///   q1   SP4   h2^T R_10 p_06 = h2^T (p_23 + p_34 + p_45)
///   q5   SP4   h2^T R_45 h6 = h2^T R_10 R_06 h6
///   q14  SP1   R_14 R_45 h6 = R_10 R_06 h6,  q14 = q2 + q3 + q4
///   q6   SP1   R_56 x = (R_14 R_45)^T R_10 R_06 x, for x perpendicular to h6: taken from the
///              whole rotation (not only h2 as in the seed), so the orientation stays exact
///              when q14 is ill-defined at the wrist singularity
///   q3   SP3   ||p_23 + R_23 p_34|| = ||d||,  d = R_10 p_06 - R_14 p_45
///   q2   SP1   R_12 (p_23 + R_23 p_34) = d
///   q4   = q14 - q2 - q3, wrapped.
/// Output: always 8 solutions, solution 4*b1 + 2*b5 + b3 taking root b1 of q1, b5 of q5 and
/// b3 of q3 (root order of Subproblem 4). Where a subproblem has only its least-squares
/// root, both branches carry it, and those solutions have is_ls = true; q1 is least-squares
/// when the wrist centre is nearer axis 1 than the shoulder offset allows, q3 when the elbow
/// cannot reach. A least-squares solution is continuous across the boundary. Angles in
/// [-pi, pi].
/// Wrist singularity (sin q5 = 0 within tolerance): q14 and q6 are free up to their sum.
///   q14 = 0 if the arm reaches the pose with it; otherwise q14 makes the arm reach with the
///   elbow mid-range, whenever any q14 lets it reach. q6 completes the orientation exactly.
/// Shoulder and elbow folds (tangent cases of q1 and q3): within tolerance the double root
///   is returned twice, flagged exact.
/// Far beyond reach (a wrist centre more than 1e6 arm sizes away): the pose is pulled in
///   along its direction to that distance, whose answer is the limit's to 1e-6, and flagged.
/// Arithmetic: every intermediate angle is carried as its (cos, sin) pair (no sin or cos is
/// called); the returned angles go through the vectorised atan2 (atan2.hpp) at the end, 24
/// of them: the roots of q3 and q5 are a constant centre +- delta, one atan2 for both.
/// Every pose, alone or in a stack, runs the same lane code (lane_io.hpp). No heap.
template <typename T> class URSolver : public lanes::PoseCalls<URSolver<T>, T, 8, 6> {
 public:
  static constexpr int max_solutions = 8, dof = 6;
  using Scalar = T;

  /// kin in UR form (URFamily::form); sign[j] = -1 where the form flipped axis j+1 (the
  /// user's joint j+1 is then -q).
  explicit URSolver(const Kinematics<T>& kin, const std::array<T, 6>& sign = unit_signs())
      : kin_(kin), sign_(sign) {
    h1_ = kin.H.col(0), h2_ = kin.H.col(1), h5_ = kin.H.col(4), h6_ = kin.H.col(5);
    p_23_ = kin.P.col(2), p_34_ = kin.P.col(3), p_45_ = kin.P.col(4);
    eps_ = tol<T>();
    // The shoulder and elbow folds (q1's and q3's tangent cases) see the pose through several
    // rotations, so their residual carries more rounding than a subproblem's own inputs:
    // with tol<double>() = 1.4e-14, 0.1-0.3% of elbow-stretched poses lost their exact double
    // root (pose reproduced to 6e-14 m but flagged least-squares); a relative 1e-12 admits
    // them. float's own tolerance is already coarser than its rounding.
    fold_ = std::max(eps_, T(1e-12));
    // q1: h2^T R(-h1, q1) p_06 = h2^T (p_23 + p_34 + p_45), in SP4 form a.(sin, cos) = b,
    // a_s = (h1 x h2).p_06, a_c = (h2 - (h1.h2) h1).p_06, b = b1 - (h1.h2)(h1.p_06).
    g1_s_ = h1_.cross(h2_);
    h12_ = h1_.dot(h2_);
    g1_c_ = h2_ - h12_ * h1_;
    b1_ = h2_.dot(p_23_ + p_34_ + p_45_);
    // q5: h2^T R(h5, q5) h6 = h2.v, SP4 in its spherical form (lanes::Cone), so q5 keeps
    // its digits next to the wrist singularity.
    q5_ = lanes::Cone<T>(h2_, h5_, h6_);
    q5_centre_ = q5_.centre();
    x6_ = perpendicular(h6_);
    y6_ = h6_.cross(x6_);
    // q3 by Subproblem 3, ||R_23 p_34 + p_23|| = ||d||: SP4 with h = p_23, p = -p_34, k = h2,
    // whose coefficients do not depend on the pose; b = (l2_23 + l2_34 - ||d||^2) / 2 - b3.
    const Vec3<T> kxp = h2_.cross(-p_34_);
    a3_s_ = p_23_.dot(kxp);
    a3_c_ = -p_23_.dot(h2_.cross(kxp));
    b3_ = p_23_.dot(h2_) * h2_.dot(-p_34_);
    q3_centre_ = std::atan2(a3_s_, a3_c_);
    half_l2_ = T(0.5) * (p_23_.squaredNorm() + p_34_.squaredNorm());
    t3_ = fold_ * std::sqrt(p_23_.squaredNorm() * p_34_.squaredNorm());
    // ||p_23 + R_23 p_34||^2 at the middle of its range (elbow at 90 degrees on a UR).
    r_mid2_ = p_23_.squaredNorm() + p_34_.squaredNorm() + T(2) * h2_.dot(p_23_) * h2_.dot(p_34_);
    h2xp45_ = h2_.cross(p_45_);
    user_ = kin;  // the input's joint senses, for the polish below
    for (int j = 0; j < 6; ++j) user_.H.col(j) *= sign[j];
    const T size = arm_size(kin);
    far_ = T(1e6) * size;
    polish_tol_p_ = refine_tol<T>() * size;
    inv_size_ = T(1) / size;
  }

  const Kinematics<T>& kin() const { return kin_; }
  const std::array<T, 6>& sign() const { return sign_; }

  // solve(R_0T, p_0T): all 8 solutions in the order 4*b1 + 2*b5 + b3; solve_branch(R_0T,
  // p_0T, b): solution b alone; solve(n, R, p, Q, is_ls, branch): stacks (lanes::PoseCalls).

  /// Every solution of one pose per lane (lane_io.hpp calls this).
  template <typename P>
  void solve_lanes(const lanes::PoseIn<T, P>& X, lanes::SolutionsOut<T, P, 8, 6>& out) const {
    using Pk = lanes::Pack<T, P>;
    std::array<Pk, 24> y, x, a;
    std::array<Pk, 6> twin;
    chain<false>(X, static_cast<const Pk*>(nullptr), [&](int i, Pk yi, Pk xi) { y[i] = yi, x[i] = xi; },
                 [&](int i, Pk ls) { out.ls[i] = ls; }, [&](int i, Pk ls) { twin[i] = ls; });
    lanes::atan2_lanes(y, x, a);
    for (int i = 0; i < 8; ++i) {
      const int b1 = i >> 2, b5 = (i >> 1) & 1, b3 = i & 1, i15 = i >> 1;
      const Pk q5 = lanes::from_centre(q5_centre_, a[2 + b1], twin[b1], b5);
      const Pk q3 = lanes::from_centre(q3_centre_, a[12 + i15], twin[2 + i15], b3);
      assemble(a[b1], q5, a[4 + i15], a[8 + i15], q3, a[16 + i], out.q[i]);
      polish(X, out.q[i], out.ls[i]);
    }
  }

  /// One solution per lane: lane l's branch is the value branch[l] in [0, 8) (lane_io.hpp,
  /// and the near-family solver, which carries the 8 branches of one pose side by side).
  template <typename P>
  void solve_branch_lanes(const lanes::PoseIn<T, P>& X, lanes::Pack<T, P> branch,
                          lanes::SolutionsOut<T, P, 1, 6>& out) const {
    using Pk = lanes::Pack<T, P>;
    // Bits of the branch: b1 = branch >= 4, b5 = (branch mod 4) >= 2, b3 = branch odd.
    const std::array<Pk, 3> bits = lanes::branch_bits(branch);
    // The angles of branch 0's slots: q1 0, q5's spread 2, q14 4, q6 8, q3's spread 12, q2 16.
    std::array<Pk, 6> y, x, a;
    std::array<Pk, 2> twin;
    const auto slot = [](int i) {
      return int(i >= 2) + int(i >= 4) + int(i >= 8) + int(i >= 12) + int(i >= 16);
    };
    chain<true>(X, bits.data(), [&](int i, Pk yi, Pk xi) { y[slot(i)] = yi, x[slot(i)] = xi; },
                [&](int, Pk ls) { out.ls[0] = ls; }, [&](int i, Pk ls) { twin[i < 2 ? 0 : 1] = ls; });
    lanes::atan2_lanes(y, x, a);
    const Pk q5 = lanes::from_centre(q5_centre_, a[1], twin[0], bits[1]);
    const Pk q3 = lanes::from_centre(q3_centre_, a[4], twin[1], bits[0]);
    assemble(a[0], q5, a[2], a[3], q3, a[5], out.q[0]);
    polish(X, out.q[0], out.ls[0]);
  }

 private:
  static std::array<T, 6> unit_signs() { return {1, 1, 1, 1, 1, 1}; }

  /// Next to the wrist singularity (|sin q5| < 1e-4) q14 is fixed by the orientation only to
  /// eps / |sin q5| while the position needs it far better: with the elbow nearly stretched,
  /// q5 = 1e-12 left 8-18% of reachable poses without an exact row. Such a row, if flagged,
  /// is refined on the arm (Levenberg-Marquardt, refine.hpp) from the closed form's answer:
  /// converged, it is exact; otherwise the refined answer is kept where it is nearer the
  /// pose (a least-squares answer that stays near-optimal beside the singularity). Other
  /// lanes are left as they are; rare, so it costs nothing on ordinary poses.
  template <typename P>
  EIGEN_STRONG_INLINE void polish(const lanes::PoseIn<T, P>& X, lanes::Pack<T, P> (&q)[6],
                                  lanes::Pack<T, P>& ls) const {
    using Pk = lanes::Pack<T, P>;
    if (!lanes::any(ls)) return;
    const Pk band = Pk::all(T(1e-4)), q5 = lanes::abs(q[4]);
    const Pk want = ls & (lanes::less(q5, band) | lanes::less(Pk::all(pi<T>() - T(1e-4)), q5)) &
                    lanes::finite(X);
    if (lanes::any(want)) polish_lanes(X, want, q, ls);
  }
  /// The refinement itself, out of line: inlined eight times into the chain it doubled the
  /// solve's code and cost 30% of its time on poses that never need it.
  template <typename P>
  EIGEN_DONT_INLINE void polish_lanes(const lanes::PoseIn<T, P>& X, lanes::Pack<T, P> want,
                                      lanes::Pack<T, P> (&q)[6], lanes::Pack<T, P>& ls) const {
    using Pk = lanes::Pack<T, P>;
    lanes::Joints<T, P> start;
    for (int j = 0; j < 6; ++j) start[j] = q[j];
    const Pk budget = lanes::select(want, Pk::all(T(30)), Pk::all(T(0)));
    // The errors compared with positions over the arm's size, as refine weighs them.
    const auto error = [&](const lanes::Joints<T, P>& x) {
      std::array<Pk, 6> e;
      lanes::pose_error(lanes::frames(user_, x).tool, X, e);
      for (int k = 0; k < 3; ++k) e[k] = e[k] * inv_size_;
      return lanes::squared_norm6(e);
    };
    const Pk e0 = error(start);
    const lanes::RefinementLanes<T, P> r = lanes::refine(
        user_, X, start, budget, polish_tol_p_, refine_tol<T>(), T(1) / inv_size_);
    const Pk take = want & lanes::less_equal(error(r.q), e0);
    for (int j = 0; j < 6; ++j) q[j] = lanes::select(take, lanes::wrap_to_pi(r.q[j]), q[j]);
    ls = lanes::select(take & r.converged, Pk::all(T(0)), ls);
  }

  template <typename P>
  void assemble(lanes::Pack<T, P> q1, lanes::Pack<T, P> q5, lanes::Pack<T, P> q14,
                lanes::Pack<T, P> q6, lanes::Pack<T, P> q3, lanes::Pack<T, P> q2,
                lanes::Pack<T, P> (&q)[6]) const {
    q[0] = q1, q[1] = q2, q[2] = q3, q[3] = lanes::wrap_near(q14 - q2 - q3), q[4] = q5,
    q[5] = q6;
    for (int j = 0; j < 6; ++j)
      if (sign_[j] < T(0)) q[j] = -q[j];
  }

  template <typename P> lanes::Roots<T, P> solve_q3(const lanes::V3<T, P>& d) const {
    using Pk = lanes::Pack<T, P>;
    return lanes::sp4(Pk::all(a3_s_), Pk::all(a3_c_), half_l2_ - T(0.5) * lanes::squared_norm(d) - b3_,
               Pk::all(t3_));
  }

  /// The subproblems, every branch (per_lane false: each angle to return goes to
  /// put(i, y, x) as atan2(y, x), at index q1 [0, 2), q5's spread [2, 4) (by b1), q14
  /// [4, 8), q6 [8, 12), q3's spread [12, 16) (by b1, b5), q2 [16, 24), by branch (b1, b5,
  /// b3) within each; each solution's flag to flag(4*b1 + 2*b5 + b3, ls), and the
  /// least-squares lanes of q5 and q3 to twin(i, ls), i = b1 and 2 + 2*b1 + b5); or one
  /// branch per lane (per_lane: bits = {b3, b5, b1} lane masks choose each subproblem's root,
  /// at the indices of branch 0). q5 and q3 are their constant centres +- the spread.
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
    const auto put = [&](int i, const CS& a) { put_xy(i, a.s, a.c); };
    const Pk zero = Pk::all(T(0)), one = Pk::all(T(1));

    // Frame 6's pose (R_06, p_06 from joint 1's origin, far poses pulled in), R_06 h6, R_06 x6.
    const lanes::Pose06<T, P> X6 = lanes::pose06(X, kin_, far_);
    const V3& p_06 = X6.p;
    const Pk far = X6.far;
    const V3 R_06_h6 = X6.times(h6_), R_06_x6 = X6.times(x6_);

    const Pk h1_p = lanes::dot(h1_, p_06);
    const lanes::Roots<T, P> q1 = lanes::sp4(lanes::dot(g1_s_, p_06), lanes::dot(g1_c_, p_06), b1_ - h12_ * h1_p,
                            fold_ * lanes::sqrt(lanes::squared_norm(p_06)));
    for (int b1 = 0; b1 < roots; ++b1) {
      const CS c1 = pick(q1, 2, b1), c1_inv = c1.inverse();
      put(b1, c1);
      // R_10 = R(h1, q1)^T applied to the pose: frame 1 sees R_10 R_06 = R_14 R_45 R_56.
      const V3 p_16 = lanes::rotate(h1_, c1_inv, p_06);    // wrist centre seen from frame 1
      const V3 v = lanes::rotate(h1_, c1_inv, R_06_h6);    // = R_14 R_45 h6
      const V3 u = lanes::rotate(h1_, c1_inv, R_06_x6);    // = R_14 R_45 R_56 x6
      const Pk h2_v = lanes::dot(h2_, v);
      const Pk h2xv2 = lanes::squared_norm(lanes::cross(h2_, v));  // sin^2 of phi
      const lanes::Roots<T, P> q5 = q5_.solve(h2_v, h2xv2);
      put(2 + b1, q5.spread);
      twin(b1, q5.ls);

      for (int b5 = 0; b5 < roots; ++b5) {
        const int i15 = 2 * b1 + b5;
        const CS c5 = pick(q5, 1, b5);
        const V3 w = lanes::rotate(h5_, c5, h6_);
        // At the wrist singularity (w and v on the axis h2) only q14 + q6 is fixed: q14 = 0
        // is taken if the arm then reaches joint 4 (so q = 0 is found at the zero pose), else
        // joint 4 is placed where the arm reaches it with the elbow mid-range, by
        // Subproblem 3: ||R_14 p_45 - p_16|| = r_mid, the two q5 branches taking its roots.
        const Pk singular = lanes::less_equal(
            lanes::min(lanes::squared_norm(lanes::cross(h2_, w)), h2xv2), Pk::all(eps_ * eps_));
        // q14 by SP1 (w onto v about h2), as a unit pair.
        const V3 kxw = lanes::cross(h2_, w);
        CS c14 = lanes::unit_pair(-lanes::dot(lanes::cross(h2_, kxw), v), lanes::dot(kxw, v));
        if (lanes::any(singular)) {  // rare: only then the wrist-singular rule's extra work
          const lanes::Roots<T, P> reach = solve_q3(p_16 - V3::all(p_45_));
          const Pk a_s = lanes::dot(h2xp45_, p_16);
          const Pk a_c = -lanes::dot(h2_.cross(h2xp45_), p_16);
          const Pk p16_2 = lanes::squared_norm(p_16);
          const Pk b = T(0.5) * (p16_2 + p_45_.squaredNorm() - r_mid2_) -
                       lanes::dot(h2_, p_16) * h2_.dot(p_45_);
          const CS mid = pick(lanes::sp4(a_s, a_c, b, eps_ * lanes::sqrt(p16_2) * p_45_.norm()), 1, b5);
          const CS alt{lanes::select(reach.ls, mid.c, one), lanes::select(reach.ls, mid.s, zero)};
          c14 = {lanes::select(singular, alt.c, c14.c), lanes::select(singular, alt.s, c14.s)};
        }
        put(4 + i15, c14);
        // q6: SP1 turning x6 onto R_56 x6 = R_45^T R_14^T u about h6 (x6 is perpendicular
        // to h6, so the atan2 arguments are its components along h6 x x6 and x6).
        const V3 R_56_x6 = lanes::rotate(h5_, c5.inverse(), lanes::rotate(h2_, c14.inverse(), u));
        put_xy(8 + i15, lanes::dot(y6_, R_56_x6), lanes::dot(x6_, R_56_x6));
        const V3 d = p_16 - lanes::rotate(h2_, c14, p_45_);
        const lanes::Roots<T, P> q3 = solve_q3(d);
        put(12 + i15, q3.spread);
        twin(2 + i15, q3.ls);

        for (int b3 = 0; b3 < roots; ++b3) {
          const int i = 4 * b1 + 2 * b5 + b3;
          const CS c3 = pick(q3, 0, b3);
          // q2: SP1 rotating p_23 + R_23 p_34 onto d about h2; atan2 needs no normalising.
          const V3 p_24 = V3::all(p_23_) + lanes::rotate(h2_, c3, p_34_);
          const V3 kxp = lanes::cross(h2_, p_24);
          put_xy(16 + i, lanes::dot(kxp, d), -lanes::dot(lanes::cross(h2_, kxp), d));
          // A Subproblem 4 set is all exact or a single least-squares root: ls speaks for it.
          flag(i, q1.ls | q5.ls | q3.ls | far);
        }
      }
    }
  }

  Kinematics<T> kin_, user_;
  std::array<T, 6> sign_;
  Vec3<T> h1_, h2_, h5_, h6_, p_23_, p_34_, p_45_, x6_, y6_, g1_s_, g1_c_, h2xp45_;
  lanes::Cone<T> q5_;
  T eps_, fold_, b1_, h12_, a3_s_, a3_c_, b3_, q3_centre_, q5_centre_,
      half_l2_, t3_, r_mid2_, far_, polish_tol_p_, inv_size_;
};

/// The UR family's description, for the registry (families.hpp) and the near-family path.
struct URFamily {
  static constexpr const char* name = "ur";
  static constexpr const char* title = "UR-style: axes 2, 3, 4 parallel, 1-2 and 5-6 meet";
  static constexpr int dof = 6, max_solutions = 8;
  template <typename T> using Solver = URSolver<T>;

  /// The structure test: what a UR-style arm needs, and how far kin is from each.
  template <typename T> static std::array<Condition, 6> conditions(const Kinematics<T>& kin) {
    const double size = double(arm_size(kin));
    const auto parallel = [&](int i, int j) {  // the angle between the lines, in [0, pi/2]
      const Vec3<T> a = kin.H.col(i), b = kin.H.col(j);
      return double(std::atan2(a.cross(b).norm(), std::abs(a.dot(b))));
    };
    const auto meet = [&](int i, int j) {  // parallel axes meet in no single point
      return axis_angle_sin(kin, i, j) <= T(near_gap) ? 1.0
                                                      : double(axis_distance(kin, i, j)) / size;
    };
    const auto apart = [&](int i, int j) {  // two parallel axes on one line: joints redundant
      // Joint j's origin's distance from axis i (the common normal of two nearly parallel
      // lines in one plane is far away and short, so it cannot tell them apart).
      const Vec3<T> o = joint_origin(kin, j) - joint_origin(kin, i);
      return axis_angle_sin(kin, i, j) <= T(near_gap) &&
                     double(kin.H.col(i).cross(o).norm()) / size <= 1e-9
                 ? 1.0
                 : 0.0;
    };
    return {{{"axes 2 and 3 parallel", parallel(1, 2), true},
             {"axes 2 and 4 parallel", parallel(1, 3), true},
             {"axes 1 and 2 intersect", meet(0, 1), false},
             {"axes 5 and 6 intersect", meet(4, 5), false},
             {"axes 2 and 3 on different lines", apart(1, 2), false},
             {"axes 3 and 4 on different lines", apart(2, 3), false}}};
  }

  /// UR form: h2 = h3 = h4 (an axis antiparallel to axis 2 is turned around and its joint's
  /// sign flipped) and p_12 = p_56 = 0. POE joint origins slide freely along their axes (the
  /// neighbouring displacements absorb the move), so joint origins 1 and 2 go to the
  /// intersection of axes 1 and 2, and 5 and 6 to that of axes 5 and 6:
  ///   p_12 = t h1 - u h2  =>  p_01 += t h1, p_12 = 0, p_23 -= u h2   (likewise 4, 5, 6).
  /// Throws std::invalid_argument naming the first condition that fails by more than
  /// max_gap (exact_gap: rounding), and by how much.
  template <typename T>
  static Formed<T, 6> form(const Kinematics<T>& kin, double max_gap = exact_gap) {
    require_conditions(conditions(kin), max_gap, "not a UR-style arm: ");
    Formed<T, 6> f{kin, {1, 1, 1, 1, 1, 1}};
    for (int j : {2, 3})
      if (kin.H.col(j).dot(kin.H.col(1)) < T(0)) f.kin.H.col(j) *= T(-1), f.sign[j] = T(-1);
    meet(kin, f.kin);
    return f;
  }

  /// The UR-structured model nearest a nearly UR-style arm: joint origins compacted, axes
  /// 2, 3, 4 replaced by their mean direction (each keeping its sense, so joint angles mean
  /// what they mean on kin), axes 1-2 and 5-6 made to meet where they nearly do. Throws
  /// std::invalid_argument when kin is not within near_gap of the family.
  template <typename T> static Kinematics<T> nearest(const Kinematics<T>& kin) {
    Kinematics<T> k = compact(kin);
    const Vec3<T> h2 = k.H.col(1);
    T s[4] = {1, 1, 1, 1};
    for (int j : {2, 3}) s[j] = k.H.col(j).dot(h2) < T(0) ? T(-1) : T(1);
    const Vec3<T> mean = (k.H.col(1) + s[2] * k.H.col(2) + s[3] * k.H.col(3)).normalized();
    for (int j : {1, 2, 3}) k.H.col(j) = s[j] * mean;
    require_conditions(conditions(kin), near_gap, "not a nearly UR-style arm: ");
    meet(k, k);
    return k;
  }

  /// Joint origins 1 and 2 moved to where axes 1 and 2 meet (nearly: their closest points),
  /// and 5 and 6 likewise: p_12 = t h1 - u h2  =>  p_01 += t h1, p_12 = 0, p_23 -= u h2.
  /// Read from `from`, written to `to` (the same arm, or its form: axes 1, 2, 5, 6 alike).
  template <typename T> static void meet(const Kinematics<T>& from, Kinematics<T>& to) {
    for (int a : {0, 4}) meet_axes(from, to, a);  // the pairs (1, 2) and (5, 6)
  }

  template <typename T> static Solver<T> solver(const Kinematics<T>& kin) {
    const Formed<T, 6> f = form(kin);
    return Solver<T>(f.kin, f.sign);
  }

  /// Branch b = 4*b1 + 2*b5 + b3 takes root b1 of q1 (shoulder), b5 of q5 (wrist) and b3 of
  /// q3 (elbow); which root is "front" or "elbow up" depends on the arm's geometry, so the
  /// Python Robot names branches by the measures' signs (Robot.configuration).
  static constexpr const char* bit_names[3] = {"elbow", "wrist", "shoulder"};

  /// The near-family path's branch check: the measures on the nominal model (its size
  /// given, arm_size(nominal)), and the pairs of branches that a fold merges (branch bit,
  /// joint whose two roots coincide there).
  template <typename T, typename P>
  static std::array<lanes::Pack<T, P>, 3> measures(const Kinematics<T>& nominal,
                                                   const lanes::Joints<T, P>& q, T size) {
    return arm_measures(nominal, q, wrist_axis, elbow_axis).relative(size);
  }
  static constexpr int measure_count = 3;
  static constexpr int wrist_axis = 1, elbow_axis = 1;  // axis 2 for 3 and 4 (arm_measures)

  /// An arm of the family, for the contract tests: the UR3e (robots::ur3e).
  template <typename T> static Kinematics<T> example() { return robots::ur3e<T>(); }
  static constexpr std::array<std::pair<int, int>, 3> folds = {{{4, 0}, {2, 4}, {1, 2}}};
};

}  // namespace geoik

namespace geoik {
/// The UR family's singular measures (measures.hpp) per lane, on UR-form kinematics (axis 2
/// stands for 3 and 4); on a nearly UR arm they are nearly its own.
template <typename T, typename P>
ArmMeasures<T, P> ur_measures(const Kinematics<T>& kin, const lanes::Joints<T, P>& q) {
  return arm_measures(kin, q, URFamily::wrist_axis, URFamily::elbow_axis);
}

/// All 8 solutions for kinematics in UR form (URFamily::form): URSolver<T>(kin).solve(R_0T,
/// p_0T). Keep a URSolver, or URFamily::solver(kin) for any UR-style kin, to solve many poses.
template <typename T>
SolutionSet<Vec6<T>, 8> ur_ik(const Kinematics<T>& kin, const Mat3<T>& R_0T,
                              const Vec3<T>& p_0T) {
  return URSolver<T>(kin).solve(R_0T, p_0T);
}
}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
