/// Product-of-exponentials kinematics of a 6R arm and its forward kinematics.
#pragma once

#include "geoik/rot.hpp"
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

/// Forward kinematics: the tool pose (R_0T, p_0T) in the base frame for joint angles q (rad),
///   R_0T = R_01 R_12 ... R_56 R_6T,  p_0T = p_01 + R_01 p_12 + ... + R_06 p_6T,
/// with R_{i-1,i} = R(h_i, q_i). Reference: the seed's "Forward Kinematics Problem".
template <typename T> Pose<T> fwdkin(const Kinematics<T>& kin, const Vec6<T>& q) {
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> p = kin.P.col(0);
  for (int i = 0; i < 6; ++i) {
    R = R * rot<T>(kin.H.col(i), q[i]);
    p += R * kin.P.col(i + 1);
  }
  return {R * kin.R_6T, p};
}

}  // namespace geoik
