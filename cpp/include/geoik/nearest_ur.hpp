/// The UR-form model nearest a nearly UR-structured arm (a calibrated one): the analytic
/// solver's model, whose solutions start the refinement on the exact one.
#pragma once

#include <stdexcept>
#include <string>

#include "geoik/ur_form.hpp"

namespace geoik {

/// Default of nearest_ur_model: 0.05 rad between the axes meant parallel, 0.05 m between the
/// axis lines meant to meet. Calibrations differ from nominal by tenths of a degree and mm.
template <typename T> constexpr T near_ur_tol() { return T(0.05); }

/// The same kinematics with each joint origin slid along its axis to the point nearest the
/// previous joint's origin. DH origins of nearly parallel axes lie hundreds of metres away
/// (their common normal is far off), and the nearest UR model must not inherit those lever
/// arms: tilting a 300 m offset by 1e-5 rad moves the tool by 3 mm.
template <typename T> Kinematics<T> compact(const Kinematics<T>& kin) {
  Vec3<T> origin[6], moved[6];
  origin[0] = kin.P.col(0);
  for (int i = 1; i < 6; ++i) origin[i] = origin[i - 1] + kin.P.col(i);
  moved[0] = origin[0];
  for (int i = 1; i < 6; ++i) {
    const Vec3<T> h = kin.H.col(i);
    moved[i] = origin[i] + h * h.dot(moved[i - 1] - origin[i]);
  }
  Kinematics<T> out = kin;
  for (int i = 1; i < 6; ++i) out.P.col(i) = moved[i] - moved[i - 1];
  out.P.col(6) = origin[5] + kin.P.col(6) - moved[5];
  return out;
}

/// A UR-form model near kin: axes 2, 3, 4 replaced by their mean direction, joint origins
/// compacted, axes 1-2 and 5-6 made to meet where they nearly do (to_ur_form). Throws
/// std::invalid_argument when kin is not within tol of UR structure.
template <typename T>
Kinematics<T> nearest_ur_model(const Kinematics<T>& kin, T tol = near_ur_tol<T>()) {
  Kinematics<T> k = compact(kin);
  const Vec3<T> h2 = k.H.col(1);
  for (int j : {2, 3})
    if (k.H.col(j).dot(h2) < T(0))
      throw std::invalid_argument("axis " + std::to_string(j + 1) +
                                  " is antiparallel to axis 2; flip that axis and the sign "
                                  "of its joint angle");
  const Vec3<T> mean = (k.H.col(1) + k.H.col(2) + k.H.col(3)).normalized();
  T gap = T(0);
  for (int j : {1, 2, 3}) gap = std::max(gap, (k.H.col(j) - mean).norm());
  if (gap > tol)
    throw std::invalid_argument("not a nearly UR-style arm: axes 2, 3, 4 are " +
                                detail::num(double(gap)) + " rad from parallel (tolerance " +
                                detail::num(double(tol)) + ")");
  for (int j : {1, 2, 3}) k.H.col(j) = mean;
  return to_ur_form(k, ur_tol_angle<T>(), tol);
}

}  // namespace geoik
