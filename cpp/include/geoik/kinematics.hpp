/// Product-of-exponentials kinematics of an N-joint revolute arm (N = 6 or 7) and its forward
/// kinematics.
#pragma once

#include "geoik/rot.hpp"
#include "geoik/sincos.hpp"
#include "geoik/types.hpp"

namespace geoik {

/// Kinematic parameters in the product-of-exponentials (POE) convention, all in the base
/// frame at the zero configuration q = 0:
///   H.col(i)  unit axis of joint i+1;
///   P.col(0)  p_01, base origin to joint 1 origin; P.col(i) p_{i,i+1}; P.col(N) p_NT,
///             last joint origin to the tool origin (metres). A joint origin is any point on
///             its axis;
///   R_6T      tool orientation relative to the last joint frame (the tool orientation at
///             q = 0); the name is the 6R one, R_7T for N = 7.
template <typename T, int N = 6> struct Kinematics {
  static_assert(N == 6 || N == 7, "geoik arms have 6 or 7 joints");
  static constexpr int dof = N;
  Eigen::Matrix<T, 3, N> H = Eigen::Matrix<T, 3, N>::Zero();
  Eigen::Matrix<T, 3, N + 1> P = Eigen::Matrix<T, 3, N + 1>::Zero();
  Mat3<T> R_6T = Mat3<T>::Identity();
};


/// A rigid pose: orientation R and position p of a frame.
template <typename T> struct Pose {
  Mat3<T> R;
  Vec3<T> p;
};

namespace detail {
/// cos and sin of the N joint angles, padded to whole SIMD packets.
template <typename T, int N> struct JointCosSin {
  static constexpr int L = Eigen::internal::packet_traits<T>::size;
  static constexpr int padded = (N + L - 1) / L * L;
  Eigen::Array<T, padded, 1> c, s;

  explicit JointCosSin(const VecN<T, N>& q) {
    Eigen::Array<T, padded, 1> x = Eigen::Array<T, padded, 1>::Zero();
    x.template head<N>() = q.array();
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
///   R_0T = R_01 R_12 ... R_{N-1,N} R_NT,  p_0T = p_01 + R_01 p_12 + ... + R_0N p_NT,
/// with R_{i-1,i} = R(h_i, q_i) (Lynch and Park, Modern Robotics, 4.1).
/// The sines and cosines come from one vectorised call (sincos.hpp).
template <typename T, int N> Pose<T> fwdkin(const Kinematics<T, N>& kin, const VecN<T, N>& q) {
  const detail::JointCosSin<T, N> cs(q);
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> p = kin.P.col(0);
  for (int i = 0; i < N; ++i) {
    rotate_right<T>(R, kin.H.col(i), cs.c[i], cs.s[i]);
    p += R * kin.P.col(i + 1);
  }
  return {R * kin.R_6T, p};
}

}  // namespace geoik
