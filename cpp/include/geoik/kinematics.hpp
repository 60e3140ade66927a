/// Product-of-exponentials kinematics of a 6R arm and its forward kinematics.
#pragma once

#include "geoik/rot.hpp"
#include "geoik/sincos.hpp"
#include "geoik/types.hpp"

namespace geoik {

/// Kinematic parameters in the product-of-exponentials (POE) convention, all in the base
/// frame at the zero configuration q = 0:
///   H.col(i)  unit axis of joint i+1;
///   P.col(0)  p_01, base origin to joint 1 origin; P.col(i) p_{i,i+1}; P.col(6) p_6T,
///             joint 6 origin to the tool origin (metres). A joint origin is any point on
///             its axis;
///   R_6T      tool orientation relative to frame 6 (the tool orientation at q = 0).
template <typename T> struct Kinematics {
  Eigen::Matrix<T, 3, 6> H = Eigen::Matrix<T, 3, 6>::Zero();
  Eigen::Matrix<T, 3, 7> P = Eigen::Matrix<T, 3, 7>::Zero();
  Mat3<T> R_6T = Mat3<T>::Identity();
};

/// A rigid pose: orientation R and position p of a frame.
template <typename T> struct Pose {
  Mat3<T> R;
  Vec3<T> p;
};

namespace detail {
/// The six joint angles padded to whole SIMD packets.
template <typename T> struct JointCosSin {
  static constexpr int L = Eigen::internal::packet_traits<T>::size;
  static constexpr int N = (6 + L - 1) / L * L;
  Eigen::Array<T, N, 1> c, s;

  explicit JointCosSin(const Vec6<T>& q) {
    Eigen::Array<T, N, 1> x = Eigen::Array<T, N, 1>::Zero();
    x.template head<6>() = q.array();
    sincos_array(x, s, c);
  }
};
}  // namespace detail

/// R R(k, theta) in place, from c = cos theta and s = sin theta: each row r of R becomes
/// r R(k, theta) = c r + s (r x k) + (1 - c)(r.k) k (Rodrigues' formula on row vectors).
/// Written out in scalars: Eigen's 3x3 products here took twice the time.
template <typename T>
EIGEN_STRONG_INLINE void rotate_right(Mat3<T>& R, const Vec3<T>& k, T c, T s) {
  const T v = T(1) - c;
  for (int i = 0; i < 3; ++i) {
    const T a = R(i, 0), b = R(i, 1), d = R(i, 2);
    const T w = v * (a * k[0] + b * k[1] + d * k[2]);
    R(i, 0) = c * a + s * (b * k[2] - d * k[1]) + w * k[0];
    R(i, 1) = c * b + s * (d * k[0] - a * k[2]) + w * k[1];
    R(i, 2) = c * d + s * (a * k[1] - b * k[0]) + w * k[2];
  }
}

/// Forward kinematics: the tool pose (R_0T, p_0T) in the base frame for joint angles q (rad),
///   R_0T = R_01 R_12 ... R_56 R_6T,  p_0T = p_01 + R_01 p_12 + ... + R_06 p_6T,
/// with R_{i-1,i} = R(h_i, q_i). Reference: the seed's "Forward Kinematics Problem".
/// The twelve sines and cosines come from one vectorised call (sincos.hpp).
template <typename T> Pose<T> fwdkin(const Kinematics<T>& kin, const Vec6<T>& q) {
  const detail::JointCosSin<T> cs(q);
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> p = kin.P.col(0);
  for (int i = 0; i < 6; ++i) {
    rotate_right<T>(R, kin.H.col(i), cs.c[i], cs.s[i]);
    p += R * kin.P.col(i + 1);
  }
  return {R * kin.R_6T, p};
}

}  // namespace geoik
