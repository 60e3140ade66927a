/// Vocabulary of geoik: fixed-size Eigen types, the tolerance rule, angle wrapping.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace geoik {

template <typename T> using Vec2 = Eigen::Matrix<T, 2, 1>;
template <typename T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T> using Vec6 = Eigen::Matrix<T, 6, 1>;
template <typename T> using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T, int N> using VecN = Eigen::Matrix<T, N, 1>;

using Vec3d = Vec3<double>;
using Vec3f = Vec3<float>;
using Vec6d = Vec6<double>;
using Vec6f = Vec6<float>;
using Mat3d = Mat3<double>;
using Mat3f = Mat3<float>;

template <typename T> constexpr T pi() { return T(3.14159265358979323846264338327950288L); }

/// The one relative tolerance of the library: 64 ulp of 1 (1.4e-14 for double, 7.6e-6 for
/// float). Every threshold is tol<T>() times the lengths of the problem at hand, so a test
/// is scale-free: a robot measured in millimetres behaves as one measured in metres.
template <typename T> constexpr T tol() { return T(64) * std::numeric_limits<T>::epsilon(); }

/// Wraps an angle to [-pi, pi]. Inputs are sums of a few atan2 results, so one rounding
/// step suffices; exact multiples of 2*pi are not special-cased.
template <typename T> T wrap_to_pi(T x) {
  using std::nearbyint;
  return x - T(2) * pi<T>() * nearbyint(x / (T(2) * pi<T>()));
}

}  // namespace geoik
