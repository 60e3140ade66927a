/// The joint axes and origins of a 6R arm at q, in the base frame: what the geometric
/// Jacobian and the singularity measures are made of.
#pragma once

#include "geoik/kinematics.hpp"

namespace geoik {

template <typename T> struct Frames {
  Vec3<T> h[6];  // axis of joint i+1
  Vec3<T> o[6];  // origin of joint i+1: p_01 + R_01 p_12 + ... (a point on its axis)
  Pose<T> tool;  // fwdkin(kin, q)
};

/// The same walk as fwdkin, keeping each axis and origin on the way.
template <typename T> Frames<T> frames(const Kinematics<T>& kin, const Vec6<T>& q) {
  const detail::JointCosSin<T> cs(q);
  Frames<T> f;
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> p = kin.P.col(0);
  for (int i = 0; i < 6; ++i) {
    f.h[i] = R * kin.H.col(i);
    f.o[i] = p;
    rotate_right<T>(R, kin.H.col(i), cs.c[i], cs.s[i]);
    p += R * kin.P.col(i + 1);
  }
  f.tool = {R * kin.R_6T, p};
  return f;
}

}  // namespace geoik
