/// Subproblem 4, circle and plane: rotate p about k into the plane h^T x = d.
#pragma once

#include "geoik/solution_set.hpp"
#include "geoik/types.hpp"

namespace geoik {

namespace detail {

/// The two roots of a_s sin(theta) + a_c cos(theta) = b, given xi = sqrt(|A|^2 - b^2) >= 0:
///   (sin, cos) = b (a_s, a_c) +- xi (a_c, -a_s),
/// since that point has A.(sin, cos) = b |A|^2 and norm |A|^2, and atan2 ignores the scale.
/// A caller that can measure xi directly (as a cross product) avoids the cancellation in
/// |A|^2 - b^2 near a double root.
template <typename T>
SolutionSet<T, 2> sp4_roots_xi(T a_s, T a_c, T b, T xi) {
  using std::atan2;
  SolutionSet<T, 2> theta;
  theta.push_back(atan2(b * a_s + xi * a_c, b * a_c - xi * a_s), false);
  theta.push_back(atan2(b * a_s - xi * a_c, b * a_c + xi * a_s), false);
  return theta;
}

/// Solves a_s sin(theta) + a_c cos(theta) = b, with absolute tolerance t on the residual.
/// Exact when |b| <= |A| + t, |A| = hypot(a_s, a_c): two roots (sp4_roots_xi), equal when
/// |b| >= |A| (the value under the root is clamped at 0, never NaN). Otherwise one
/// least-squares root, atan2(b a_s, b a_c): the point of the circle (sin, cos) closest to
/// the line A.x = b, on the side of sign(b).
template <typename T>
SolutionSet<T, 2> sp4_roots(T a_s, T a_c, T b, T t) {
  using std::atan2;
  using std::sqrt;
  const T norm_A2 = a_s * a_s + a_c * a_c;
  const T abs_b = b < T(0) ? -b : b;
  if (abs_b > sqrt(norm_A2) + t) {
    SolutionSet<T, 2> theta;
    theta.push_back(atan2(b * a_s, b * a_c), true);
    return theta;
  }
  const T gap2 = norm_A2 - b * b;
  return sp4_roots_xi(a_s, a_c, b, gap2 > T(0) ? sqrt(gap2) : T(0));
}

/// h^T R(k, theta) p = (h.k)(k.p) + sin(theta) h.(k x p) - cos(theta) h.(k x (k x p)):
/// the coefficients (a_s, a_c) and right-hand side b of sp4_roots.
template <typename T>
SolutionSet<T, 2> sp4(const Vec3<T>& h, const Vec3<T>& p, const Vec3<T>& k, T d, T t) {
  const Vec3<T> kxp = k.cross(p);
  return sp4_roots(h.dot(kxp), -h.dot(k.cross(kxp)), d - h.dot(k) * k.dot(p), t);
}

}  // namespace detail

/// Subproblem 4: circle and plane.
///
/// Problem: find theta with h^T R(k, theta) p = d.
/// Fallback: if no theta solves it, theta minimises |h^T R(k, theta) p - d| and is_ls is true.
///   Residuals up to tol<T>() * ||h|| * ||p|| count as exact.
/// Count and order: exact, two roots (equal at a tangency), the first taking +xi in
///   (sin, cos) = b A +- xi A_perp (see detail::sp4_roots); least-squares, one root.
/// Ill-posed: h or p parallel to k, so h^T R p does not depend on theta: theta = 0, flagged
///   exact (as two equal roots) if |d - (h.k)(k.p)| is within the tolerance.
/// Inputs: h, p any 3-vectors (h need not be unit: SP3 passes a point); k a unit vector;
///   d a scalar in the units of h^T p.
/// Reference: Elias and Wen, IK-Geo (Mech. Mach. Theory 2025), Subproblem 4.
template <typename T>
SolutionSet<T, 2> sp4(const Vec3<T>& h, const Vec3<T>& p, const Vec3<T>& k, T d) {
  return detail::sp4(h, p, k, d, tol<T>() * h.norm() * p.norm());
}

}  // namespace geoik
