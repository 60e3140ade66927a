/// Rotations about an axis: hat(k) and rot(k, theta) (Rodrigues' formula).
#pragma once

#include "geoik/types.hpp"

namespace geoik {

/// The cross-product matrix: hat(k) * v == k.cross(v).
template <typename T> Mat3<T> hat(const Vec3<T>& k) {
  Mat3<T> K;
  K << T(0), -k.z(), k.y(),
       k.z(), T(0), -k.x(),
       -k.y(), k.x(), T(0);
  return K;
}

/// R(k, theta) from its cosine and sine, for solvers that carry (cos, sin) pairs:
/// R = c I + s hat(k) + (1 - c) k k^T, with k a unit vector.
template <typename T> Mat3<T> rot_cs(const Vec3<T>& k, T c, T s) {
  Mat3<T> R = ((T(1) - c) * k) * k.transpose();
  R.diagonal().array() += c;
  R += s * hat(k);
  return R;
}

/// R(k, theta): rotation by theta (rad) about the unit vector k, right-handed.
template <typename T> Mat3<T> rot(const Vec3<T>& k, T theta) {
  using std::cos;
  using std::sin;
  return rot_cs(k, cos(theta), sin(theta));
}

}  // namespace geoik
