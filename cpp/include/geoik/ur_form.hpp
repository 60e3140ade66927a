/// UR structure: check that an arm is UR-style and slide its joint origins into UR form.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

#include "geoik/axes.hpp"

namespace geoik {

/// Default tolerances of the structure check: 1e-9 rad between axes, 1e-9 m between lines.
template <typename T> constexpr T ur_tol_angle() { return T(1e-9) > tol<T>() ? T(1e-9) : tol<T>(); }
template <typename T> constexpr T ur_tol_length() { return ur_tol_angle<T>(); }

namespace detail {
/// A length or angle for an error message, to 3 significant digits.
inline std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}
inline std::string axes_name(int i, int j) {
  return "axes " + std::to_string(i + 1) + " and " + std::to_string(j + 1);
}
}  // namespace detail

/// Puts UR-style kinematics into the form the UR solver needs, or throws.
///
/// UR structure: h2 = h3 = h4 (axes 2, 3, 4 parallel and pointing the same way), axes 1 and 2
/// intersect, axes 5 and 6 intersect. UR form adds p_12 = p_56 = 0: POE joint origins are free
/// to slide along their axes (the FK is unchanged when the neighbouring displacements absorb
/// the move), so joint origins 1 and 2 are both moved to the intersection of axes 1 and 2,
/// and joint origins 5 and 6 to the intersection of axes 5 and 6:
///   p_12 = t h1 - u h2  =>  p_01 += t h1, p_12 = 0, p_23 -= u h2   (likewise for 4, 5, 6).
/// Forward kinematics of the result equals that of the input to within tol_length.
/// Throws std::invalid_argument naming the failed condition and by how much it fails.
/// An antiparallel axis (h3 = -h2) is refused: flip it and the sign of its joint first.
template <typename T>
Kinematics<T> to_ur_form(const Kinematics<T>& kin, T tol_angle = ur_tol_angle<T>(),
                         T tol_length = ur_tol_length<T>()) {
  const Vec3<T> h2 = kin.H.col(1);
  const std::string not_ur = "not a UR-style arm: ";
  for (int j : {2, 3}) {
    const T gap = (kin.H.col(j) - h2).norm();
    if (gap <= tol_angle) continue;
    if ((kin.H.col(j) + h2).norm() <= tol_angle)
      throw std::invalid_argument(not_ur + "axis " + std::to_string(j + 1) +
                                  " is antiparallel to axis 2; flip that axis and the sign "
                                  "of its joint angle");
    throw std::invalid_argument(not_ur + detail::axes_name(1, j) + " are not parallel, |h" +
                                std::to_string(j + 1) + " - h2| = " + detail::num(double(gap)));
  }
  Kinematics<T> ur = kin;
  for (int a : {0, 4}) {  // the pairs (1, 2) and (5, 6), 0-based first joint
    const Vec3<T> h_a = kin.H.col(a), h_b = kin.H.col(a + 1);
    const T s = axis_angle_sin(kin, a, a + 1);
    if (s <= tol_angle)
      throw std::invalid_argument(not_ur + detail::axes_name(a, a + 1) +
                                  " are parallel, so they meet in no single point");
    const CommonPoint<T> X = common_point(h_a, h_b, Vec3<T>(kin.P.col(a + 1)));
    if (X.residual > tol_length)
      throw std::invalid_argument(not_ur + detail::axes_name(a, a + 1) +
                                  " do not intersect: they pass " +
                                  detail::num(double(X.residual)) + " m apart");
    ur.P.col(a) += X.t * h_a;
    ur.P.col(a + 1).setZero();
    ur.P.col(a + 2) -= X.u * h_b;
  }
  return ur;
}

/// True if kin is already in UR form within the tolerances (what ur_ik assumes).
template <typename T>
bool is_ur_form(const Kinematics<T>& kin, T tol_angle = ur_tol_angle<T>(),
                T tol_length = ur_tol_length<T>()) {
  return (kin.H.col(2) - kin.H.col(1)).norm() <= tol_angle &&
         (kin.H.col(3) - kin.H.col(1)).norm() <= tol_angle &&
         kin.P.col(1).norm() <= tol_length && kin.P.col(5).norm() <= tol_length &&
         axis_angle_sin(kin, 0, 1) > tol_angle && axis_angle_sin(kin, 4, 5) > tol_angle;
}

}  // namespace geoik
