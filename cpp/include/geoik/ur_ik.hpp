/// All 8 inverse-kinematics solutions of a UR-style arm, by Subproblems 1, 3 and 4.
#pragma once

#include <algorithm>

#include "geoik/kinematics.hpp"
#include "geoik/rot.hpp"
#include "geoik/solution_set.hpp"
#include "geoik/sp1.hpp"
#include "geoik/sp4.hpp"

namespace geoik {

namespace detail {
/// Root b of a solution set, or its only root.
template <typename T> T pick(const SolutionSet<T, 2>& roots, int b) {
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
/// No heap allocation.
template <typename T>
SolutionSet<Vec6<T>, 8> ur_ik(const Kinematics<T>& kin, const Mat3<T>& R_0T,
                              const Vec3<T>& p_0T) {
  using detail::pick;
  const Vec3<T> h1 = kin.H.col(0), h2 = kin.H.col(1), h5 = kin.H.col(4), h6 = kin.H.col(5);
  const Vec3<T> p_23 = kin.P.col(2), p_34 = kin.P.col(3), p_45 = kin.P.col(4);
  const T eps = tol<T>();
  // The shoulder and elbow folds (q1's and q3's tangent cases) see the pose through several
  // rotations, so their residual carries more rounding than a subproblem's own inputs: with
  // tol<double>() = 1.4e-14, 0.1-0.3% of elbow-stretched poses lost their exact double root
  // (pose reproduced to 6e-14 m but flagged least-squares); a relative 1e-12 admits them.
  // float's own tolerance is already coarser than its rounding.
  const T fold = std::max(eps, T(1e-12));

  // Pose-independent: q5's Subproblem 4 coefficients, h2^T R(h5, q5) h6 = a_s s5 + a_c c5 + ...
  // When h5 is perpendicular to h2 and h6 (every UR), |A| = 1 and the root offset
  // xi = sqrt(1 - (h2.v)^2) equals ||h2 x v||, measured without cancellation: near q5 = 0 the
  // subtraction would lose half the digits of q5, and q14 and the pose with it.
  const Vec3<T> h5xh6 = h5.cross(h6);
  const T a5_s = h2.dot(h5xh6), a5_c = -h2.dot(h5.cross(h5xh6));
  const bool wrist_perpendicular = std::abs(h2.dot(h5)) <= eps && std::abs(h6.dot(h5)) <= eps;
  const Vec3<T> x6 = detail::perpendicular(h6);
  const T l2_23 = p_23.squaredNorm(), l2_34 = p_34.squaredNorm();
  // ||p_23 + R_23 p_34||^2 at the middle of its range (elbow at 90 degrees on a UR).
  const T r_mid2 = l2_23 + l2_34 + T(2) * h2.dot(p_23) * h2.dot(p_34);
  // q3 by Subproblem 3, ||R_23 p_34 + p_23|| = ||d|| (p1 = -p_34, p2 = p_23), in its SP4 form.
  const T t3 = fold * std::sqrt(l2_23 * l2_34);
  const auto solve_q3 = [&](const Vec3<T>& d) {
    return detail::sp4<T>(p_23, -p_34, h2, T(0.5) * (l2_23 + l2_34 - d.squaredNorm()), t3);
  };

  const Mat3<T> R_06 = R_0T * kin.R_6T.transpose();
  const Vec3<T> p_06 = p_0T - kin.P.col(0) - R_06 * kin.P.col(6);
  const SolutionSet<T, 2> q1 =
      detail::sp4<T>(h2, p_06, -h1, h2.dot(p_23 + p_34 + p_45), fold * p_06.norm());

  SolutionSet<Vec6<T>, 8> Q;
  for (int b1 = 0; b1 < 2; ++b1) {
    const T q_1 = pick(q1, b1);
    const Mat3<T> R_10 = rot<T>(h1, q_1).transpose();
    const Mat3<T> R_10_06 = R_10 * R_06;  // = R_14 R_45 R_56
    const Vec3<T> p_16 = R_10 * p_06;     // wrist centre seen from frame 1
    const Vec3<T> v = R_10_06 * h6;       // = R_14 R_45 h6
    const SolutionSet<T, 2> q5 =
        wrist_perpendicular
            ? detail::sp4_roots_xi(a5_s, a5_c, h2.dot(v), h2.cross(v).norm())
            : detail::sp4_roots(a5_s, a5_c, h2.dot(v) - h2.dot(h5) * h5.dot(h6), eps);

    for (int b5 = 0; b5 < 2; ++b5) {
      const T q_5 = pick(q5, b5);
      const Mat3<T> R_45 = rot<T>(h5, q_5);
      const Vec3<T> w = R_45 * h6;
      // At the wrist singularity (w and v on the axis h2) only q14 + q6 is fixed: q14 = 0 is
      // taken if the arm then reaches joint 4 (so q = 0 is found at the zero pose), else joint
      // 4 is placed where the arm reaches it with the elbow mid-range, by Subproblem 3:
      // ||R_14 p_45 - p_16|| = r_mid, the two q5 branches taking its two roots.
      const bool wrist_singular =
          std::min(h2.cross(w).squaredNorm(), h2.cross(v).squaredNorm()) <= eps * eps;
      T q14 = wrist_singular ? T(0) : detail::sp1_angle<T>(w, v, h2);
      if (wrist_singular && solve_q3(p_16 - p_45).is_ls[0])
        q14 = pick(detail::sp4<T>(p_16, p_45, h2,
                                  T(0.5) * (p_16.squaredNorm() + p_45.squaredNorm() - r_mid2),
                                  eps * p_16.norm() * p_45.norm()),
                   b5);
      const Mat3<T> R_14 = rot<T>(h2, q14);
      const Mat3<T> R_15 = R_14 * R_45;
      const T q_6 = detail::sp1_angle<T>(x6, R_15.transpose() * (R_10_06 * x6), h6);
      const Vec3<T> d = p_16 - R_14 * p_45;
      const SolutionSet<T, 2> q3 = solve_q3(d);

      for (int b3 = 0; b3 < 2; ++b3) {
        const T q_3 = pick(q3, b3);
        const T q_2 = detail::sp1_angle<T>(p_23 + rot<T>(h2, q_3) * p_34, d, h2);
        Vec6<T> q;
        q << q_1, q_2, q_3, wrap_to_pi(q14 - q_2 - q_3), q_5, q_6;
        // A Subproblem 4 set is all exact or a single least-squares root: [0] speaks for it.
        Q.push_back(q, q1.is_ls[0] || q5.is_ls[0] || q3.is_ls[0]);
      }
    }
  }
  return Q;
}

}  // namespace geoik
