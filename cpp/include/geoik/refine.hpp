/// Damped Newton (Levenberg-Marquardt) refinement of an IK solution on exact kinematics:
/// for arms that are nearly, not exactly, UR-structured (calibrated robots), the analytic
/// solution of the nearest UR model is the start.
#pragma once

#include <algorithm>
#include <limits>

#include "geoik/frames.hpp"

namespace geoik {

template <typename T> struct Refinement {
  Vec6<T> q;
  T position_error;     // ||p_0T - p(q)||, m
  T orientation_error;  // angle of R_0T R(q)^T, rad
  int iterations;
  bool converged;       // both errors within the tolerances
};

/// Default tolerance of a refinement, m and rad: 1e-12, or float's own tol<float>() = 7.6e-6.
template <typename T> constexpr T refine_tol() { return std::max(T(1e-12), tol<T>()); }

namespace detail {
/// The pose error [p_0T - p; w] (w the rotation vector of R_0T R^T, both in the base frame)
/// of the tool pose X.
template <typename T>
Vec6<T> pose_error(const Pose<T>& X, const Mat3<T>& R_0T, const Vec3<T>& p_0T) {
  const Mat3<T> E = R_0T * X.R.transpose();
  const Vec3<T> w(E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1));
  const T s = T(0.5) * w.norm(), c = T(0.5) * (E.trace() - T(1));
  // angle / (2 s) with angle = atan2(s, c); near zero, where a refinement spends its last
  // steps, by the series of asin(s) / (2 s), whose next term (5 s^6 / 224) is below 1e-25.
  const T small = s * s;
  const T scale = c > T(0) && small < T(1e-8)
                      ? T(0.5) + small * (T(1) / T(12) + small * (T(3) / T(80)))
                      : (s > T(0) ? std::atan2(s, c) / (T(2) * s) : T(0.5));
  Vec6<T> e;
  e << p_0T - X.p, scale * w;
  return e;
}

/// Solves A x = b for a symmetric positive definite 6x6 A by Cholesky, written out: Eigen's
/// LDLT works on dynamic blocks at this size and took a tenth of the refinement's time.
/// A pivot that is not positive (A singular to rounding) gives NaN, which no step accepts.
template <typename T> Vec6<T> cholesky_solve(Eigen::Matrix<T, 6, 6> A, Vec6<T> b) {
  for (int j = 0; j < 6; ++j) {
    T d = A(j, j);
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > T(0))) return Vec6<T>::Constant(std::numeric_limits<T>::quiet_NaN());
    const T l = std::sqrt(d);
    A(j, j) = l;
    for (int i = j + 1; i < 6; ++i) {
      T x = A(i, j);
      for (int k = 0; k < j; ++k) x -= A(i, k) * A(j, k);
      A(i, j) = x / l;
    }
  }
  for (int i = 0; i < 6; ++i) {  // L y = b
    for (int k = 0; k < i; ++k) b[i] -= A(i, k) * b[k];
    b[i] /= A(i, i);
  }
  for (int i = 5; i >= 0; --i) {  // L^T x = y
    for (int k = i + 1; k < 6; ++k) b[i] -= A(k, i) * b[k];
    b[i] /= A(i, i);
  }
  return b;
}

/// The pose error at q and the geometric Jacobian [h_i x (p - o_i); h_i] there.
template <typename T>
void pose_error_and_jacobian(const Kinematics<T>& kin, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                             const Vec6<T>& q, Vec6<T>& e, Eigen::Matrix<T, 6, 6>& J) {
  const Frames<T> f = frames(kin, q);
  e = pose_error(f.tool, R_0T, p_0T);
  for (int i = 0; i < 6; ++i) {
    J.col(i).template head<3>() = f.h[i].cross(f.tool.p - f.o[i]);
    J.col(i).template tail<3>() = f.h[i];
  }
}
}  // namespace detail

/// Refines q towards fwdkin(kin, q) = (R_0T, p_0T) by Levenberg-Marquardt steps
/// (J^T J + lambda diag(J^T J)) dq = J^T e, lambda shrinking after a step that lowers |e|
/// and growing (the step retried) after one that does not. Stops when the position error is
/// within tol_p (m) and the orientation error within tol_R (rad), after max_iterations
/// evaluations, after four accepted steps in a row that did not halve |e|, or once lambda
/// passes 1e10 (both: a least-squares minimum, as on an unreachable pose); converged says
/// whether the tolerances were met. The start should be near: this keeps its branch.
/// No heap allocation.
template <typename T>
Refinement<T> refine(const Kinematics<T>& kin, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                     Vec6<T> q, T tol_p = refine_tol<T>(), T tol_R = refine_tol<T>(),
                     int max_iterations = 50) {
  using Mat6 = Eigen::Matrix<T, 6, 6>;
  Vec6<T> e;
  Mat6 J;
  detail::pose_error_and_jacobian(kin, R_0T, p_0T, q, e, J);
  T lambda = T(1e-6);  // starts are near: begin almost as Gauss-Newton
  int it = 0, slow = 0;
  const auto done = [&](const Vec6<T>& err) {
    return err.template head<3>().norm() <= tol_p && err.template tail<3>().norm() <= tol_R;
  };
  while (!done(e) && it < max_iterations && slow < 10) {
    ++it;
    Mat6 A = J.transpose() * J;
    A.diagonal() += lambda * A.diagonal() + Vec6<T>::Constant(lambda * T(1e-12));
    const Vec6<T> dq = detail::cholesky_solve<T>(A, J.transpose() * e);
    const Vec6<T> q_new = q + dq;
    Vec6<T> e_new;
    Mat6 J_new;
    detail::pose_error_and_jacobian(kin, R_0T, p_0T, q_new, e_new, J_new);
    const T ratio = e_new.squaredNorm() / e.squaredNorm();  // NaN if the solve failed
    if (ratio < T(1)) {
      // Near a solution an accepted step at least halves |e|; four in a row that do not
      // mean a least-squares minimum (an unreachable pose): stop there.
      slow = ratio < T(0.5) ? 0 : slow + 1;
      q = q_new, e = e_new, J = J_new;
      lambda = std::max(lambda * T(0.1), T(1e-12));
    } else if ((lambda *= T(10)) > T(1e10)) {
      break;  // no step lowers |e|
    }
  }
  for (int i = 0; i < 6; ++i) q[i] = wrap_to_pi(q[i]);
  return {q, e.template head<3>().norm(), e.template tail<3>().norm(), it, done(e)};
}

}  // namespace geoik
