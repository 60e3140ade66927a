/// The joint axes and origins of a 6R arm at q, in the base frame: what the geometric
/// Jacobian, the singularity measures and the refinement are made of. Written over the lane
/// type (lanes::frames); frames(kin, q) is its one-lane form.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <array>

#include "geoik/kinematics.hpp"
#include "geoik/lane_math.hpp"

namespace geoik {
namespace lanes {

template <typename T, typename P = typename Pack<T>::Packet> using Joints = std::array<Pack<T, P>, 6>;

/// A rotation per lane, stored by rows.
template <typename T, typename P = typename Pack<T>::Packet> struct Rot {
  V3<T, P> row[3];
};

/// R v for a vector the same in every lane.
template <typename T, typename P> V3<T, P> apply(const Rot<T, P>& R, const Vec3<T>& v) {
  return {dot(v, R.row[0]), dot(v, R.row[1]), dot(v, R.row[2])};
}

template <typename T, typename P = typename Pack<T>::Packet> struct PoseLanes {
  Rot<T, P> R;
  V3<T, P> p;
};

template <typename T, typename P = typename Pack<T>::Packet> struct FramesLanes {
  V3<T, P> h[6], o[6];  // axis and origin of joint i+1, as geoik::Frames
  PoseLanes<T, P> tool;
};

/// The walk of fwdkin per lane over N joints: joint(j, h, o) with joint j+1's axis and origin
/// on the way, then the tool pose.
template <typename T, typename P, int N, class Joint>
PoseLanes<T, P> walk(const Kinematics<T, N>& kin, const std::array<Pack<T, P>, std::size_t(N)>& q, Joint&& joint) {
  using Pk = Pack<T, P>;
  const Pk zero = Pk::all(T(0)), one = Pk::all(T(1));
  Rot<T, P> R{{{one, zero, zero}, {zero, one, zero}, {zero, zero, one}}};
  V3<T, P> p = V3<T, P>::all(kin.P.col(0));
  std::array<CS<T, P>, N> c;
  sincos_lanes(q, c);
  for (int j = 0; j < N; ++j) {
    const Vec3<T> k = kin.H.col(j);
    const CS<T, P>& cs = c[j];
    joint(j, apply(R, k), p);
    // Each row r becomes r R(k, q) = c r + s (r x k) + (1 - c)(r.k) k: Rodrigues with -s.
    for (auto& r : R.row) r = rotate(k, cs.inverse(), r);
    p = p + apply(R, Vec3<T>(kin.P.col(j + 1)));
  }
  PoseLanes<T, P> tool;
  for (int i = 0; i < 3; ++i)  // R R_6T, row by row
    tool.R.row[i] = {dot(Vec3<T>(kin.R_6T.col(0)), R.row[i]), dot(Vec3<T>(kin.R_6T.col(1)), R.row[i]),
                     dot(Vec3<T>(kin.R_6T.col(2)), R.row[i])};
  tool.p = p;
  return tool;
}

/// The joint axes and origins at q, and the tool pose, per lane: the walk of fwdkin, keeping
/// each axis and origin on the way.
template <typename T, typename P> FramesLanes<T, P> frames(const Kinematics<T>& kin, const Joints<T, P>& q) {
  FramesLanes<T, P> f;
  f.tool = walk(kin, q, [&](int j, const V3<T, P>& h, const V3<T, P>& o) { f.h[j] = h, f.o[j] = o; });
  return f;
}

/// The tool pose at q per lane, any number of joints (fwdkin's walk, to rounding).
template <typename T, typename P, int N>
PoseLanes<T, P> fwdkin_lanes(const Kinematics<T, N>& kin, const std::array<Pack<T, P>, std::size_t(N)>& q) {
  return walk(kin, q, [](int, const V3<T, P>&, const V3<T, P>&) {});
}

}  // namespace lanes

template <typename T> struct Frames {
  Vec3<T> h[6];  // axis of joint i+1
  Vec3<T> o[6];  // origin of joint i+1: p_01 + R_01 p_12 + ... (a point on its axis)
  Pose<T> tool;  // fwdkin(kin, q), to rounding
};

namespace lanes {
template <typename T> Joints<T, T> one_lane(const Vec6<T>& q) {
  Joints<T, T> x;
  for (int j = 0; j < 6; ++j) x[j] = Pack<T, T>{q[j]};
  return x;
}
template <typename T> Vec3<T> vec(const V3<T, T>& v) { return {v.x.v, v.y.v, v.z.v}; }
}  // namespace lanes

/// lanes::frames for one q.
template <typename T> Frames<T> frames(const Kinematics<T>& kin, const Vec6<T>& q) {
  const lanes::FramesLanes<T, T> l = lanes::frames(kin, lanes::one_lane(q));
  Frames<T> f;
  for (int i = 0; i < 6; ++i) f.h[i] = lanes::vec(l.h[i]), f.o[i] = lanes::vec(l.o[i]);
  for (int r = 0; r < 3; ++r) f.tool.R.row(r) = lanes::vec(l.tool.R.row[r]).transpose();
  f.tool.p = lanes::vec(l.tool.p);
  return f;
}

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
