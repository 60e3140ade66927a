/// Damped Newton (Levenberg-Marquardt) refinement of an IK solution on exact kinematics:
/// for arms that are nearly, not exactly, UR-structured (calibrated robots), the analytic
/// solution of the nearest UR model is the start.
#pragma once

#include <Eigen/Cholesky>

#include "geoik/kinematics.hpp"
#include "geoik/rot.hpp"

namespace geoik {

template <typename T> struct Refinement {
  Vec6<T> q;
  T position_error;     // ||p_0T - p(q)||, m
  T orientation_error;  // angle of R_0T R(q)^T, rad
  int iterations;
  bool converged;       // both errors within the tolerances
};

namespace detail {
/// The pose error [p_0T - p; w] (w the rotation vector of R_0T R^T, both in the base frame)
/// and the geometric Jacobian [h_i x (p - p_i); h_i] at q.
template <typename T>
void pose_error_and_jacobian(const Kinematics<T>& kin, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                             const Vec6<T>& q, Vec6<T>& e, Eigen::Matrix<T, 6, 6>& J) {
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> p = kin.P.col(0);
  Vec3<T> h[6], o[6];
  for (int i = 0; i < 6; ++i) {
    h[i] = R * kin.H.col(i);
    o[i] = p;
    R = R * rot<T>(kin.H.col(i), q[i]);
    p += R * kin.P.col(i + 1);
  }
  R = R * kin.R_6T;
  const Mat3<T> E = R_0T * R.transpose();
  const Vec3<T> w(E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1));
  const T s = T(0.5) * w.norm(), c = T(0.5) * (E.trace() - T(1));
  const T angle = std::atan2(s, c);
  e.template head<3>() = p_0T - p;
  e.template tail<3>() = (s > T(0) ? angle / (T(2) * s) : T(0.5)) * w;
  for (int i = 0; i < 6; ++i) {
    J.col(i).template head<3>() = h[i].cross(p - o[i]);
    J.col(i).template tail<3>() = h[i];
  }
}
}  // namespace detail

/// Refines q towards fwdkin(kin, q) = (R_0T, p_0T) by Levenberg-Marquardt steps
/// (J^T J + lambda diag(J^T J)) dq = J^T e, lambda shrinking after a step that lowers |e|
/// and growing (the step retried) after one that does not. Stops when the position error is
/// within tol_p (m) and the orientation error within tol_R (rad), or after max_iterations
/// evaluations; converged says which. The start should be near: this keeps its branch.
/// No heap allocation.
template <typename T>
Refinement<T> refine(const Kinematics<T>& kin, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                     Vec6<T> q, T tol_p = T(1e-12), T tol_R = T(1e-12), int max_iterations = 50) {
  using Mat6 = Eigen::Matrix<T, 6, 6>;
  Vec6<T> e;
  Mat6 J;
  detail::pose_error_and_jacobian(kin, R_0T, p_0T, q, e, J);
  T lambda = T(1e-3);
  int it = 0;
  const auto done = [&](const Vec6<T>& err) {
    return err.template head<3>().norm() <= tol_p && err.template tail<3>().norm() <= tol_R;
  };
  while (!done(e) && it < max_iterations) {
    ++it;
    Mat6 A = J.transpose() * J;
    A.diagonal() += lambda * A.diagonal() + Vec6<T>::Constant(lambda * T(1e-12));
    const Vec6<T> dq = A.ldlt().solve(J.transpose() * e);
    const Vec6<T> q_new = q + dq;
    Vec6<T> e_new;
    Mat6 J_new;
    detail::pose_error_and_jacobian(kin, R_0T, p_0T, q_new, e_new, J_new);
    if (e_new.squaredNorm() < e.squaredNorm()) {
      q = q_new, e = e_new, J = J_new;
      lambda = std::max(lambda * T(0.1), T(1e-12));
    } else {
      lambda *= T(10);
    }
  }
  for (int i = 0; i < 6; ++i) q[i] = wrap_to_pi(q[i]);
  return {q, e.template head<3>().norm(), e.template tail<3>().norm(), it, done(e)};
}

}  // namespace geoik
