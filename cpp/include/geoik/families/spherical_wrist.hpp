/// What the spherical-wrist families share (axes 4, 5, 6 meeting in one point, the wrist
/// centre): the wrist's structure test, its form (joint origins 4, 5, 6 at the centre), and
/// the wrist's solve over the lane type, q5 by the cone form of Subproblem 4 and q4, q6 by
/// Subproblem 1. With the centre fixed by the pose, the arm's first three joints place it
/// (each family its own way) and the wrist turns frame 3 into R_36 = R_03^T R_06.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <array>
#include <cmath>

#include "geoik/axes.hpp"
#include "geoik/family.hpp"
#include "geoik/lane_sp.hpp"
#include "geoik/lanes.hpp"

namespace geoik {
namespace spherical {

/// The wrist centre of kin at q = 0: the points of axis 5 nearest axis 4 (at u45 along h5
/// from joint origin 5) and nearest axis 6 (at u56), which coincide on a spherical wrist.
template <typename T> struct WristCentre {
  T u45, u56;
  bool defined;  // axes 4-5 and 5-6 not parallel
};

template <typename T> WristCentre<T> wrist_centre(const Kinematics<T>& kin) {
  const Vec3<T> h4 = kin.H.col(3), h5 = kin.H.col(4), h6 = kin.H.col(5);
  if (!(axis_angle_sin(kin, 3, 4) > T(near_gap) && axis_angle_sin(kin, 4, 5) > T(near_gap)))
    return {T(0), T(0), false};
  // Axis 4 through o4 and axis 5 through o5 = o4 + p_45: closest where o4 + t h4 =
  // o5 + u h5; axis 5 and axis 6 through o6 = o5 + p_56: where o5 + t h5 = o6 + u h6.
  const CommonPoint<T> a = common_point(h4, h5, Vec3<T>(kin.P.col(4)));
  const CommonPoint<T> b = common_point(h5, h6, Vec3<T>(kin.P.col(5)));
  return {a.u, b.t, true};
}

/// The wrist's conditions: axes 4-5 and 5-6 meet, and in one point.
template <typename T> std::array<Condition, 3> wrist_conditions(const Kinematics<T>& kin, double size) {
  const auto meet = [&](int i, int j) {  // parallel axes meet in no single point
    return axis_angle_sin(kin, i, j) <= T(near_gap) ? 1.0 : double(axis_distance(kin, i, j)) / size;
  };
  const WristCentre<T> c = wrist_centre(kin);
  return {{{"axes 4 and 5 intersect", meet(3, 4), false},
           {"axes 5 and 6 intersect", meet(4, 5), false},
           {"axes 4, 5, 6 meet in one point", c.defined ? double(std::abs(c.u45 - c.u56)) / size : 1.0,
            false}}};
}

/// Joint origins 4, 5, 6 moved to the wrist centre (the mean of the two points of axis 5,
/// which are one point on a spherical wrist): p_34 reaches the centre, p_45 = p_56 = 0, and
/// p_6T starts from it. Read from `from`, written to `to` (the same arm or its form: axes 4,
/// 5, 6 alike). On a nearly spherical wrist this moves axes 4 and 6 onto the centre, which
/// is the exactly spherical model nearest it.
template <typename T> void centre_wrist(const Kinematics<T>& from, Kinematics<T>& to) {
  const WristCentre<T> c = wrist_centre(from);
  const Vec3<T> o3 = joint_origin(from, 2), o6 = joint_origin(from, 5);
  const Vec3<T> centre = joint_origin(from, 4) + T(0.5) * (c.u45 + c.u56) * Vec3<T>(from.H.col(4));
  const Vec3<T> p_6T = from.P.col(6);
  to.P.col(3) = centre - o3;
  to.P.col(4).setZero();
  to.P.col(5).setZero();
  to.P.col(6) = o6 + p_6T - centre;
}

/// The wrist's solve per lane: R_34 R_45 R_56 = R_36, read through v = R_36 h6 and
/// u = R_36 x6 (x6 perpendicular to h6), both the pose's, seen from frame 3.
///   q5   cone form of SP4   h4^T R(h5, q5) h6 = h4^T v   (lanes::Cone: two roots, digits kept
///                           next to the singularity, where h6 turned lines up with h4)
///   q4   SP1                R(h4, q4) w = v, w = R(h5, q5) h6
///   q6   SP1                R(h6, q6) x6 = R_45^T R_34^T u
/// At the wrist singularity (w and v on the axis h4 within rounding) only q4 + q6 is fixed:
/// q4 = 0 is taken, and q6 completes the orientation exactly.
template <typename T> class Wrist {
 public:
  Wrist() = default;
  Wrist(const Vec3<T>& h4, const Vec3<T>& h5, const Vec3<T>& h6)
      : h4_(h4), h5_(h5), h6_(h6), x6_(perpendicular(h6)), y6_(h6.cross(perpendicular(h6))),
        cone_(h4, h5, h6), eps2_(tol<T>() * tol<T>()) {}

  const Vec3<T>& x6() const { return x6_; }
  /// The centre of q5's two roots (lanes::Roots::spread is their half-difference).
  T q5_centre() const { return cone_.centre(); }

  template <typename P> lanes::Roots<T, P> q5(const lanes::V3<T, P>& v) const {
    return cone_.solve(lanes::dot(h4_, v), lanes::squared_norm(lanes::cross(h4_, v)));
  }

  template <typename P>
  lanes::CS<T, P> q4(const lanes::V3<T, P>& v, const lanes::CS<T, P>& c5) const {
    using Pk = lanes::Pack<T, P>;
    const lanes::V3<T, P> w = lanes::rotate(h5_, c5, h6_);
    const lanes::V3<T, P> kxw = lanes::cross(h4_, w);
    const lanes::CS<T, P> c4 =
        lanes::unit_pair(-lanes::dot(lanes::cross(h4_, kxw), v), lanes::dot(kxw, v));
    const Pk singular = lanes::less_equal(
        lanes::min(lanes::squared_norm(kxw), lanes::squared_norm(lanes::cross(h4_, v))), Pk::all(eps2_));
    return {lanes::select(singular, Pk::all(T(1)), c4.c), lanes::select(singular, Pk::all(T(0)), c4.s)};
  }

  /// q6's atan2 arguments (y, x).
  template <typename P>
  void q6(const lanes::V3<T, P>& u, const lanes::CS<T, P>& c4, const lanes::CS<T, P>& c5,
          lanes::Pack<T, P>& y, lanes::Pack<T, P>& x) const {
    const lanes::V3<T, P> R_56_x6 = lanes::rotate(h5_, c5.inverse(), lanes::rotate(h4_, c4.inverse(), u));
    y = lanes::dot(y6_, R_56_x6), x = lanes::dot(x6_, R_56_x6);
  }

 private:
  Vec3<T> h4_, h5_, h6_, x6_, y6_;
  lanes::Cone<T> cone_;
  T eps2_ = 0;
};

}  // namespace spherical
}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
