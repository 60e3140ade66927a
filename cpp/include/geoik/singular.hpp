/// How near q is to each of the three singularities of a UR-style arm, as signed measures
/// that vanish there and change sign across it. Their signs name the IK branch: each pair of
/// branches that one branch bit separates lies on the two sides of one of them.
#pragma once

#include <algorithm>

#include "geoik/frames.hpp"
#include "geoik/refine_lanes.hpp"

namespace geoik {

template <typename T> struct SingularMeasures {
  T wrist;     // (h2 x h6).h5: sine of the angle between axes 2 and 6 (q5 = 0 or pi)
  T elbow;     // sine of the angle from upper arm to forearm about axis 2 (stretched, folded)
  T shoulder;  // wrist centre's signed distance (m) from the plane of axes 1 and 2
};

/// The measures of geoik.jacobian.singular_measures, for one q. Meant for UR-form
/// kinematics (axis 2 stands for 3 and 4); on a nearly UR arm they are nearly its own.
template <typename T>
SingularMeasures<T> singular_measures(const Kinematics<T>& kin, const Vec6<T>& q) {
  const Frames<T> f = frames(kin, q);
  const Vec3<T>& h2 = f.h[1];
  const auto perp = [&](const Vec3<T>& x) -> Vec3<T> { return x - x.dot(h2) * h2; };
  const Vec3<T> upper = perp(f.o[2] - f.o[1]), fore = perp(f.o[3] - f.o[2]);
  const T lengths = std::max(upper.norm() * fore.norm(), std::numeric_limits<T>::min());
  const Vec3<T> normal = f.h[0].cross(h2).normalized();
  return {h2.cross(f.h[5]).dot(f.h[4]), upper.cross(fore).dot(h2) / lengths,
          normal.dot(f.o[4] - f.o[0])};
}

namespace lanes {
template <typename T> struct SingularMeasuresLanes {
  Pack<T> wrist, elbow, shoulder;
};

/// geoik::singular_measures per lane.
template <typename T>
SingularMeasuresLanes<T> singular_measures(const Kinematics<T>& kin, const Joints<T>& q) {
  const FramesLanes<T> f = frames(kin, q);
  const V3<T>& h2 = f.h[1];
  const auto perp = [&](const V3<T>& x) { return x - dot(x, h2) * h2; };
  const V3<T> upper = perp(f.o[2] - f.o[1]), fore = perp(f.o[3] - f.o[2]);
  const Pack<T> lengths = max(sqrt(squared_norm(upper)) * sqrt(squared_norm(fore)),
                              Pack<T>::all(std::numeric_limits<T>::min()));
  V3<T> normal = cross(f.h[0], h2);
  normal = (T(1) / sqrt(squared_norm(normal))) * normal;
  return {dot(cross(h2, f.h[5]), f.h[4]), dot(cross(upper, fore), h2) / lengths,
          dot(normal, f.o[4] - f.o[0])};
}
}  // namespace lanes

}  // namespace geoik
