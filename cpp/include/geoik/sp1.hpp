/// Subproblem 1, circle and point: rotate p1 about k onto p2.
#pragma once

#include <algorithm>

#include "geoik/cos_sin.hpp"
#include "geoik/types.hpp"

namespace geoik {

template <typename T> struct Sp1Solution {
  T theta;
  bool is_ls;
};

namespace detail {

/// The angle of SP1, without the flag or the ill-posed check.
/// R(k, theta) p1 = k(k.p1) + cos(theta) p1_perp + sin(theta) k x p1, so the dot product with
/// p2 is maximised at theta = atan2((k x p1).p2, p1_perp.p2), p1_perp = -k x (k x p1); atan2
/// is scale-free, so nothing is normalised.
template <typename T> T sp1_angle(const Vec3<T>& p1, const Vec3<T>& p2, const Vec3<T>& k) {
  using std::atan2;
  const Vec3<T> kxp1 = k.cross(p1);
  return atan2(kxp1.dot(p2), -k.cross(kxp1).dot(p2));
}

/// sp1_angle as a (cos, sin) pair.
template <typename T>
CosSin<T> sp1_pair(const Vec3<T>& p1, const Vec3<T>& p2, const Vec3<T>& k) {
  const Vec3<T> kxp1 = k.cross(p1);
  return CosSin<T>::from_xy(-k.cross(kxp1).dot(p2), kxp1.dot(p2));
}

}  // namespace detail

/// Subproblem 1: circle and point.
///
/// Problem: find theta with R(k, theta) p1 = p2.
/// Fallback: if no theta solves it (||p1|| != ||p2|| or k.p1 != k.p2), theta minimises
///   ||R(k, theta) p1 - p2||, and is_ls is true. The flag compares that minimal residual,
///   sqrt((k.p1 - k.p2)^2 + (||k x p1|| - ||k x p2||)^2), with tol<T>() * max(||p1||, ||p2||).
/// Count: always one theta, in [-pi, pi].
/// Ill-posed: p1 or p2 parallel to k (within the tolerance): every theta gives the same
///   residual and theta = 0 is returned; is_ls still reports whether that residual is zero.
/// Inputs: p1, p2 any 3-vectors (metres); k a unit vector.
/// Reference: Elias and Wen, IK-Geo (Mech. Mach. Theory 2025), Subproblem 1.
template <typename T>
Sp1Solution<T> sp1(const Vec3<T>& p1, const Vec3<T>& p2, const Vec3<T>& k) {
  const T t = tol<T>() * std::max(p1.norm(), p2.norm());
  const T gap_axial = k.dot(p1) - k.dot(p2);
  const T r1 = k.cross(p1).norm(), r2 = k.cross(p2).norm();  // distances from the axis
  const T gap_radial = r1 - r2;
  const bool is_ls = gap_axial * gap_axial + gap_radial * gap_radial > t * t;
  const bool on_axis = std::min(r1, r2) <= t;  // every theta is as good: take 0
  return {on_axis ? T(0) : detail::sp1_angle(p1, p2, k), is_ls};
}

}  // namespace geoik
