/// All 8 inverse-kinematics solutions of a UR-style arm, by Subproblems 1, 3 and 4.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "geoik/atan2.hpp"
#include "geoik/cos_sin.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/solution_set.hpp"
#include "geoik/sp1.hpp"
#include "geoik/sp4.hpp"

namespace geoik {

namespace detail {
/// Root b of a solution set, or its only root.
template <typename V> const V& pick(const SolutionSet<V, 2>& roots, int b) {
  return roots[std::min(b, roots.size() - 1)];
}

/// A unit vector perpendicular to the unit vector h.
template <typename T> Vec3<T> perpendicular(const Vec3<T>& h) {
  int i;
  h.cwiseAbs().minCoeff(&i);  // the coordinate axis least aligned with h
  return h.cross(Vec3<T>::Unit(i)).normalized();
}
}  // namespace detail

/// Inverse kinematics of a UR-style arm: every q with fwdkin(kin, q) = (R_0T, p_0T).
/// URSolver holds what does not depend on the pose; ur_ik(kin, R, p) builds one and solves.
///
/// Preconditions (UR form, see to_ur_form): h2 = h3 = h4, p_12 = p_56 = 0.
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
/// Output: always 8 solutions (n == 8), solution 4*b1 + 2*b5 + b3 taking root b1 of q1, b5 of
/// q5 and b3 of q3 (root order of Subproblem 4). Where a subproblem has only its least-
/// squares root, both branches carry it, and those solutions have is_ls = true; q1 is
/// least-squares when the wrist centre is nearer axis 1 than the shoulder offset allows, q3
/// when the elbow cannot reach. A least-squares solution is continuous across the boundary.
/// Angles in [-pi, pi].
/// Wrist singularity (sin q5 = 0 within tolerance): q14 and q6 are free up to their sum.
///   q14 = 0 if the arm reaches the pose with it; otherwise q14 makes the arm reach with the
///   elbow mid-range, whenever any q14 lets it reach. q6 completes the orientation exactly.
/// Shoulder and elbow folds (tangent cases of q1 and q3): within tolerance the double root
///   is returned twice, flagged exact.
/// Inputs: R_0T a rotation matrix and p_0T (metres), in the frames fwdkin returns.
/// Arithmetic: every intermediate angle is carried as its (cos, sin) pair (no sin or cos is
/// called), and the 30 returned angles go through one vectorised atan2 (atan2.hpp) at the end.
/// No heap allocation.
template <typename T> class URSolver {
 public:
  explicit URSolver(const Kinematics<T>& kin) : kin_(kin) {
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
    // q5: h2^T R(h5, q5) h6 = a5_s s5 + a5_c c5 + (h2.h5)(h5.h6). When h5 is perpendicular to
    // h2 and h6 (every UR), |A| = 1 and the root offset xi = sqrt(1 - (h2.v)^2) equals
    // ||h2 x v||, measured without cancellation: near q5 = 0 the subtraction would lose half
    // the digits of q5, and q14 and the pose with it.
    const Vec3<T> h5xh6 = h5_.cross(h6_);
    a5_s_ = h2_.dot(h5xh6);
    a5_c_ = -h2_.dot(h5_.cross(h5xh6));
    b5_ = h2_.dot(h5_) * h5_.dot(h6_);
    wrist_perpendicular_ = std::abs(h2_.dot(h5_)) <= eps_ && std::abs(h6_.dot(h5_)) <= eps_;
    x6_ = detail::perpendicular(h6_);
    y6_ = h6_.cross(x6_);
    // q3 by Subproblem 3, ||R_23 p_34 + p_23|| = ||d||: SP4 with h = p_23, p = -p_34, k = h2,
    // whose coefficients do not depend on the pose; b = (l2_23 + l2_34 - ||d||^2) / 2 - b3.
    const Vec3<T> kxp = h2_.cross(-p_34_);
    a3_s_ = p_23_.dot(kxp);
    a3_c_ = -p_23_.dot(h2_.cross(kxp));
    b3_ = p_23_.dot(h2_) * h2_.dot(-p_34_);
    half_l2_ = T(0.5) * (p_23_.squaredNorm() + p_34_.squaredNorm());
    t3_ = fold_ * std::sqrt(p_23_.squaredNorm() * p_34_.squaredNorm());
    // ||p_23 + R_23 p_34||^2 at the middle of its range (elbow at 90 degrees on a UR).
    r_mid2_ = p_23_.squaredNorm() + p_34_.squaredNorm() + T(2) * h2_.dot(p_23_) * h2_.dot(p_34_);
  }

  const Kinematics<T>& kin() const { return kin_; }

  /// All 8 solutions, in the order 4*b1 + 2*b5 + b3.
  SolutionSet<Vec6<T>, 8> solve(const Mat3<T>& R_0T, const Vec3<T>& p_0T) const {
    // Two lanes of padding make whole SIMD packets.
    Eigen::Array<T, 32, 1> y, x;
    y.template tail<2>().setZero();
    x.template tail<2>().setOnes();
    std::array<bool, 8> is_ls;
    atan2_arguments(R_0T, p_0T, -1, [&](int i, T yi, T xi) { y[i] = yi, x[i] = xi; },
                    [&](int i, bool ls) { is_ls[i] = ls; });
    const Eigen::Array<T, 32, 1> a = atan2_array(y, x);
    SolutionSet<Vec6<T>, 8> Q;
    for (int i = 0; i < 8; ++i) {
      const int b1 = i >> 2, i15 = i >> 1;
      const T q2 = a[22 + i], q3 = a[14 + i];
      Vec6<T> q;
      q << a[b1], q2, q3, wrap_to_pi(a[6 + i15] - q2 - q3), a[2 + i15], a[10 + i15];
      Q.push_back(q, is_ls[i]);
    }
    return Q;
  }

  /// Solution 4*b1 + 2*b5 + b3 alone (branch in [0, 8)), as solve()[branch] gives it, with
  /// its least-squares flag: only that branch's subproblems are solved.
  std::pair<Vec6<T>, bool> solve_branch(const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                                        int branch) const {
    using A = Eigen::Array<T, branch_lanes, 1>;
    A y = A::Zero(), x = A::Ones();
    bool is_ls = false;
    // Each range of the index layout receives exactly one angle: q1 q5 q14 q6 q3 q2.
    const auto lane = [](int i) {
      return int(i >= 2) + int(i >= 6) + int(i >= 10) + int(i >= 14) + int(i >= 22);
    };
    atan2_arguments(R_0T, p_0T, branch,
                    [&](int i, T yi, T xi) { y[lane(i)] = yi, x[lane(i)] = xi; },
                    [&](int, bool ls) { is_ls = ls; });
    const A a = atan2_array(y, x);
    Vec6<T> q;
    q << a[0], a[5], a[4], wrap_to_pi(a[2] - a[5] - a[4]), a[1], a[3];
    return {q, is_ls};
  }

 private:
  template <typename> friend class URStackSolver;  // reads the coefficients below

  // SIMD lanes for one branch's 6 angles: 8, or a whole packet where packets are wider.
  static constexpr int branch_lanes =
      Eigen::internal::packet_traits<T>::size > 8 ? Eigen::internal::packet_traits<T>::size : 8;

  /// The subproblems of every branch (only = -1) or of branch `only`: each angle to return
  /// goes to put(i, y, x) as atan2(y, x), at index q1 [0, 2), q5 [2, 6), q14 [6, 10),
  /// q6 [10, 14), q3 [14, 22), q2 [22, 30), by branch (b1, b5, b3) within each; each
  /// solution's flag goes to flag(4*b1 + 2*b5 + b3, is_ls).
  template <typename Put, typename Flag>
  void atan2_arguments(const Mat3<T>& R_0T, const Vec3<T>& p_0T, int only, Put&& put_xy,
                       Flag&& flag) const {
    using detail::pick;
    const auto put = [&](int i, const CosSin<T>& a) { put_xy(i, a.s, a.c); };
    const auto wanted = [only](int bit, int value) {
      return only < 0 || ((only >> bit) & 1) == value;
    };

    const Mat3<T> R_06 = R_0T * kin_.R_6T.transpose();
    const Vec3<T> p_06 = p_0T - kin_.P.col(0) - R_06 * kin_.P.col(6);
    const Vec3<T> R_06_h6 = R_06 * h6_, R_06_x6 = R_06 * x6_;
    const T h1_p = h1_.dot(p_06);
    const auto q1 = detail::sp4_pairs(g1_s_.dot(p_06), g1_c_.dot(p_06),
                                      b1_ - h12_ * h1_p, fold_ * p_06.norm());
    for (int b1 = 0; b1 < 2; ++b1) {
      if (!wanted(2, b1)) continue;
      const CosSin<T> c1 = pick(q1, b1), c1_inv = c1.inverse();
      put(b1, c1);
      // R_10 = R(h1, q1)^T applied to the pose: frame 1 sees R_10 R_06 = R_14 R_45 R_56.
      const Vec3<T> p_16 = rotate(h1_, c1_inv, p_06);  // wrist centre seen from frame 1
      const Vec3<T> v = rotate(h1_, c1_inv, R_06_h6);  // = R_14 R_45 h6
      const Vec3<T> u = rotate(h1_, c1_inv, R_06_x6);  // = R_14 R_45 R_56 x6
      const T h2xv2 = h2_.cross(v).squaredNorm();    // q5's root offset, and the singularity
      const auto q5 = wrist_perpendicular_
                          ? detail::sp4_pairs_xi(a5_s_, a5_c_, h2_.dot(v), std::sqrt(h2xv2))
                          : detail::sp4_pairs(a5_s_, a5_c_, h2_.dot(v) - b5_, eps_);

      for (int b5 = 0; b5 < 2; ++b5) {
        if (!wanted(1, b5)) continue;
        const int i15 = 2 * b1 + b5;
        const CosSin<T> c5 = pick(q5, b5);
        put(2 + i15, c5);
        const Vec3<T> w = rotate(h5_, c5, h6_);
        // At the wrist singularity (w and v on the axis h2) only q14 + q6 is fixed: q14 = 0
        // is taken if the arm then reaches joint 4 (so q = 0 is found at the zero pose), else
        // joint 4 is placed where the arm reaches it with the elbow mid-range, by
        // Subproblem 3: ||R_14 p_45 - p_16|| = r_mid, the two q5 branches taking its roots.
        const bool wrist_singular =
            std::min(h2_.cross(w).squaredNorm(), h2xv2) <= eps_ * eps_;
        CosSin<T> c14 = wrist_singular ? CosSin<T>{} : detail::sp1_pair<T>(w, v, h2_);
        if (wrist_singular && solve_q3(p_16 - p_45_).is_ls[0])
          c14 = pick(detail::sp4_pairs<T>(
                         p_16, p_45_, h2_,
                         T(0.5) * (p_16.squaredNorm() + p_45_.squaredNorm() - r_mid2_),
                         eps_ * p_16.norm() * p_45_.norm()),
                     b5);
        put(6 + i15, c14);
        // q6: SP1 turning x6 onto R_56 x6 = R_45^T R_14^T u about h6 (x6 is perpendicular
        // to h6, so the atan2 arguments are its components along h6 x x6 and x6).
        const Vec3<T> R_56_x6 = rotate(h5_, c5.inverse(), rotate(h2_, c14.inverse(), u));
        put_xy(10 + i15, y6_.dot(R_56_x6), x6_.dot(R_56_x6));
        const Vec3<T> d = p_16 - rotate(h2_, c14, p_45_);
        const auto q3 = solve_q3(d);

        for (int b3 = 0; b3 < 2; ++b3) {
          if (!wanted(0, b3)) continue;
          const int i = 4 * b1 + 2 * b5 + b3;
          const CosSin<T> c3 = pick(q3, b3);
          put(14 + i, c3);
          // q2: SP1 rotating p_23 + R_23 p_34 onto d about h2; atan2 needs no normalising.
          const Vec3<T> p_24 = p_23_ + rotate(h2_, c3, p_34_);
          const Vec3<T> kxp = h2_.cross(p_24);
          put_xy(22 + i, kxp.dot(d), -h2_.cross(kxp).dot(d));
          // A Subproblem 4 set is all exact or a single least-squares root: [0] speaks for it.
          flag(i, q1.is_ls[0] || q5.is_ls[0] || q3.is_ls[0]);
        }
      }
    }

  }


  SolutionSet<CosSin<T>, 2> solve_q3(const Vec3<T>& d) const {
    return detail::sp4_pairs(a3_s_, a3_c_, half_l2_ - T(0.5) * d.squaredNorm() - b3_, t3_);
  }

  Kinematics<T> kin_;
  Vec3<T> h1_, h2_, h5_, h6_, p_23_, p_34_, p_45_, x6_, y6_, g1_s_, g1_c_;
  T eps_, fold_, b1_, h12_, a5_s_, a5_c_, b5_, a3_s_, a3_c_, b3_, half_l2_, t3_, r_mid2_;
  bool wrist_perpendicular_;
};

/// All 8 solutions for kinematics in UR form: URSolver<T>(kin).solve(R_0T, p_0T). Keep a
/// URSolver to solve many poses of one arm.
template <typename T>
SolutionSet<Vec6<T>, 8> ur_ik(const Kinematics<T>& kin, const Mat3<T>& R_0T,
                              const Vec3<T>& p_0T) {
  return URSolver<T>(kin).solve(R_0T, p_0T);
}

}  // namespace geoik
