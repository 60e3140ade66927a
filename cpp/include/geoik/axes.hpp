/// Relations between joint axes at q = 0 (any number of joints): parallel pairs, intersecting pairs, common points.
#pragma once

#include "geoik/kinematics.hpp"

namespace geoik {

/// A unit vector perpendicular to the unit vector h.
template <typename T> Vec3<T> perpendicular(const Vec3<T>& h) {
  int i;
  h.cwiseAbs().minCoeff(&i);  // the coordinate axis least aligned with h
  return h.cross(Vec3<T>::Unit(i)).normalized();
}

/// Origin of joint i (0-based) in the base frame at q = 0: p_01 + p_12 + ... + p_{i-1,i}.
template <typename T, int N> Vec3<T> joint_origin(const Kinematics<T, N>& kin, int i) {
  return kin.P.leftCols(i + 1).rowwise().sum();
}

/// The closest points of two lines o + t h_a and o + p_ab + u h_b (unit, non-parallel axes):
/// p_ab = t h_a - u h_b in the least-squares sense; residual is the distance between the
/// lines, zero when they intersect at the point o + t h_a = o + p_ab + u h_b.
template <typename T> struct CommonPoint {
  T t, u, residual;
};

template <typename T>
CommonPoint<T> common_point(const Vec3<T>& h_a, const Vec3<T>& h_b, const Vec3<T>& p_ab) {
  const T c = h_a.dot(h_b);
  const T u = (c * h_a.dot(p_ab) - h_b.dot(p_ab)) / (T(1) - c * c);
  const T t = h_a.dot(p_ab) + c * u;
  return {t, u, (t * h_a - u * h_b - p_ab).norm()};
}

/// Joint origins a and a+1 (0-based) moved to where axes a and a+1 meet (nearly: their
/// closest points), which changes no forward kinematics since a POE origin may slide along
/// its axis: p_{a,a+1} = t h_a - u h_{a+1}  =>  p_{a-1,a} += t h_a, p_{a,a+1} = 0,
/// p_{a+1,a+2} -= u h_{a+1}. Read from `from`, written to `to` (the same arm, or a form of it
/// with the same axes a and a+1).
template <typename T, int N> void meet_axes(const Kinematics<T, N>& from, Kinematics<T, N>& to, int a) {
  const Vec3<T> h_a = from.H.col(a), h_b = from.H.col(a + 1);
  const CommonPoint<T> X = common_point(h_a, h_b, Vec3<T>(from.P.col(a + 1)));
  to.P.col(a) += X.t * h_a;
  to.P.col(a + 1).setZero();
  to.P.col(a + 2) -= X.u * h_b;
}

/// sin of the angle between axes i and j (0-based); 0 for parallel or antiparallel axes.
template <typename T, int N> T axis_angle_sin(const Kinematics<T, N>& kin, int i, int j) {
  return kin.H.col(i).cross(kin.H.col(j)).norm();
}

/// Distance between the lines of axes i and j (0-based) at q = 0 (metres).
template <typename T, int N> T axis_distance(const Kinematics<T, N>& kin, int i, int j) {
  const Vec3<T> h_i = kin.H.col(i), h_j = kin.H.col(j);
  const Vec3<T> o_ij = joint_origin(kin, j) - joint_origin(kin, i);
  const Vec3<T> n = h_i.cross(h_j);
  const T s = n.norm();
  if (s <= tol<T>()) return h_i.cross(o_ij).norm();  // parallel: distance from one line
  return std::abs(o_ij.dot(n)) / s;
}

/// Axes i and j parallel (or antiparallel) within tol_angle (rad).
template <typename T, int N> bool axes_parallel(const Kinematics<T, N>& kin, int i, int j, T tol_angle) {
  return axis_angle_sin(kin, i, j) <= tol_angle;
}

/// Axes i and j meet in one point: not parallel, and within tol_length (metres) of each other.
template <typename T, int N>
bool axes_intersect(const Kinematics<T, N>& kin, int i, int j, T tol_angle, T tol_length) {
  return !axes_parallel(kin, i, j, tol_angle) && axis_distance(kin, i, j) <= tol_length;
}

}  // namespace geoik
