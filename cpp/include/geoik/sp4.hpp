/// Subproblem 4, circle and plane: rotate p about k into the plane h^T x = d.
#pragma once

#include <array>

#include "geoik/cos_sin.hpp"
#include "geoik/solution_set.hpp"
#include "geoik/types.hpp"

namespace geoik {

namespace detail {

/// Which case a_s sin(theta) + a_c cos(theta) = b is in, with absolute tolerance t on the
/// residual: exact when |b| <= |A| + t, |A| = hypot(a_s, a_c), with the root offset
/// xi = sqrt(|A|^2 - b^2) clamped at 0 (so |b| >= |A| gives a double root, never NaN);
/// otherwise least-squares.
template <typename T> struct Sp4Case {
  bool is_ls;
  T xi;
};
template <typename T> Sp4Case<T> sp4_case(T a_s, T a_c, T b, T t) {
  using std::sqrt;
  const T norm_A2 = a_s * a_s + a_c * a_c;
  const T excess = (b < T(0) ? -b : b) - t;  // |b| > |A| + t without a square root
  if (excess > T(0) && excess * excess > norm_A2) return {true, T(0)};
  const T gap2 = norm_A2 - b * b;
  return {false, gap2 > T(0) ? sqrt(gap2) : T(0)};
}

/// The two roots of a_s sin(theta) + a_c cos(theta) = b, given xi = sqrt(|A|^2 - b^2) >= 0:
///   (sin, cos) = b (a_s, a_c) +- xi (a_c, -a_s),
/// since that point has A.(sin, cos) = b |A|^2 and norm |A|^2, and atan2 ignores the scale.
/// A caller that can measure xi directly (as a cross product) avoids the cancellation in
/// |A|^2 - b^2 near a double root.
template <typename T> SolutionSet<T, 2> sp4_roots_xi(T a_s, T a_c, T b, T xi) {
  using std::atan2;
  SolutionSet<T, 2> theta;
  theta.push_back(atan2(b * a_s + xi * a_c, b * a_c - xi * a_s), false);
  theta.push_back(atan2(b * a_s - xi * a_c, b * a_c + xi * a_s), false);
  return theta;
}

/// The same two roots as unit (cos, sin) pairs, for solvers that rotate by them. Both
/// directions have the norm sqrt((b^2 + xi^2) |A|^2): one square root normalises both.
template <typename T> SolutionSet<CosSin<T>, 2> sp4_pairs_xi(T a_s, T a_c, T b, T xi) {
  using std::sqrt;
  const T c1 = b * a_c - xi * a_s, s1 = b * a_s + xi * a_c;
  const T c2 = b * a_c + xi * a_s, s2 = b * a_s - xi * a_c;
  const T n2 = (b * b + xi * xi) * (a_s * a_s + a_c * a_c);
  SolutionSet<CosSin<T>, 2> theta;
  if (n2 > T(0)) {
    const T inv = T(1) / sqrt(n2);
    theta.push_back({c1 * inv, s1 * inv}, false);
    theta.push_back({c2 * inv, s2 * inv}, false);
  } else {  // A = 0 or b = xi = 0: from_xy gives angle 0, or passes NaN on
    theta.push_back(CosSin<T>::from_xy(c1, s1), false);
    theta.push_back(CosSin<T>::from_xy(c2, s2), false);
  }
  return theta;
}

/// Solves a_s sin(theta) + a_c cos(theta) = b (see sp4_case): two roots (sp4_roots_xi), or
/// one least-squares root, atan2(b a_s, b a_c): the point of the circle (sin, cos) closest to
/// the line A.x = b, on the side of sign(b).
template <typename T> SolutionSet<T, 2> sp4_roots(T a_s, T a_c, T b, T t) {
  const Sp4Case<T> c = sp4_case(a_s, a_c, b, t);
  if (!c.is_ls) return sp4_roots_xi(a_s, a_c, b, c.xi);
  SolutionSet<T, 2> theta;
  theta.push_back(std::atan2(b * a_s, b * a_c), true);
  return theta;
}

/// sp4_roots as unit (cos, sin) pairs.
template <typename T> SolutionSet<CosSin<T>, 2> sp4_pairs(T a_s, T a_c, T b, T t) {
  const Sp4Case<T> c = sp4_case(a_s, a_c, b, t);
  if (!c.is_ls) return sp4_pairs_xi(a_s, a_c, b, c.xi);
  SolutionSet<CosSin<T>, 2> theta;
  theta.push_back(CosSin<T>::from_xy(b * a_c, b * a_s), true);
  return theta;
}

/// h^T R(k, theta) p = (h.k)(k.p) + sin(theta) h.(k x p) - cos(theta) h.(k x (k x p)):
/// the coefficients (a_s, a_c) and right-hand side b of sp4_roots.
/// The coefficients of h^T R(k, theta) p = d in sp4_roots' form.
template <typename T>
std::array<T, 3> sp4_coefficients(const Vec3<T>& h, const Vec3<T>& p, const Vec3<T>& k, T d) {
  const Vec3<T> kxp = k.cross(p);
  return {h.dot(kxp), -h.dot(k.cross(kxp)), d - h.dot(k) * k.dot(p)};
}

template <typename T>
SolutionSet<T, 2> sp4(const Vec3<T>& h, const Vec3<T>& p, const Vec3<T>& k, T d, T t) {
  const auto a = sp4_coefficients(h, p, k, d);
  return sp4_roots(a[0], a[1], a[2], t);
}

template <typename T>
SolutionSet<CosSin<T>, 2> sp4_pairs(const Vec3<T>& h, const Vec3<T>& p, const Vec3<T>& k, T d,
                                    T t) {
  const auto a = sp4_coefficients(h, p, k, d);
  return sp4_pairs(a[0], a[1], a[2], t);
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
