/// The three singularities of a 6R arm whose shoulder, elbow and wrist come from separate
/// subproblems (the UR and spherical-wrist families), as signed measures that vanish there
/// and change sign across them. Their signs name the branch: each pair of branches that one
/// branch bit separates lies on the two sides of one of them.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <array>
#include <limits>

#include "geoik/frames.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/lanes.hpp"

namespace geoik {

template <typename T, typename P = typename lanes::Pack<T>::Packet> struct ArmMeasures {
  lanes::Pack<T, P> wrist;     // (h_w x h6).h5: sine of the angle between axes w and 6
  lanes::Pack<T, P> elbow;     // sine of the angle from upper arm to forearm about axis e
  lanes::Pack<T, P> shoulder;  // wrist centre's signed distance (m) from the plane of axes 1, 2

  /// The three for the near-family path's branch check: the shoulder's distance over the
  /// arm's size, so the check's band is scale-free too.
  std::array<lanes::Pack<T, P>, 3> relative(T size) const {
    return {wrist, elbow, shoulder * (T(1) / size)};
  }
};

/// The measures of q per lane, on kinematics in the family's form: joint origin 5 is the
/// wrist centre (where axes 5 and 6 meet), joint origins 2, 3, 4 are the shoulder, elbow and
/// wrist ends of the upper arm and forearm. wrist_axis (0-based) is the axis that axis 6
/// lines up with at the wrist singularity (axis 4 of a spherical wrist; axis 2 in UR form,
/// where axes 2, 3, 4 are one direction); elbow_axis the axis the elbow's subproblem turns
/// about (axis 3; 2 in the forms where axes 2 and 3 are one direction).
///   wrist      zero where axes w, 5, 6 are coplanar (q5 = 0 or pi);
///   elbow      zero where upper arm and forearm line up across the elbow axis (stretched or
///              folded: the elbow's two roots meet);
///   shoulder   zero where the wrist centre lies in the plane of axes 1 and 2 (the shoulder's
///              two roots meet; on an arm without lateral offset, the centre on axis 1).
/// The fold of each subproblem is where its measure vanishes (docs/architecture.md).
template <typename T, typename P>
ArmMeasures<T, P> arm_measures(const Kinematics<T>& kin, const lanes::Joints<T, P>& q,
                               int wrist_axis, int elbow_axis) {
  using Pk = lanes::Pack<T, P>;
  using V3 = lanes::V3<T, P>;
  const lanes::FramesLanes<T, P> f = lanes::frames(kin, q);
  const V3& h_e = f.h[elbow_axis];
  const auto perp = [&](const V3& x) { return x - lanes::dot(x, h_e) * h_e; };
  const V3 upper = perp(f.o[2] - f.o[1]), fore = perp(f.o[3] - f.o[2]);
  const Pk lengths = lanes::max(lanes::sqrt(lanes::squared_norm(upper)) *
                                    lanes::sqrt(lanes::squared_norm(fore)),
                                Pk::all(std::numeric_limits<T>::min()));
  V3 normal = lanes::cross(f.h[0], f.h[1]);
  normal = (T(1) / lanes::sqrt(lanes::squared_norm(normal))) * normal;
  return {lanes::dot(lanes::cross(f.h[wrist_axis], f.h[5]), f.h[4]),
          lanes::dot(lanes::cross(upper, fore), h_e) / lengths,
          lanes::dot(normal, f.o[4] - f.o[0])};
}

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
