/// The first step of every 6R family solver: the tool pose turned into the pose of frame 6
/// seen from joint 1's origin, per lane, with poses far beyond reach pulled in.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include "geoik/kinematics.hpp"
#include "geoik/lanes.hpp"

namespace geoik {
namespace lanes {

/// R_06 = R_0T R_6T^T and p_06 = p_0T - p_01 - R_06 p_6T (frame 6's origin seen from joint
/// 1's), and the lanes whose p_06 was pulled in.
template <typename T, typename P> struct Pose06 {
  Pack<T, P> R[3][3];
  V3<T, P> p;
  Pack<T, P> far;

  /// R_06 v for a constant vector v.
  V3<T, P> times(const Vec3<T>& v) const {
    return {R[0][0] * v.x() + R[0][1] * v.y() + R[0][2] * v.z(),
            R[1][0] * v.x() + R[1][1] * v.y() + R[1][2] * v.z(),
            R[2][0] * v.x() + R[2][1] * v.y() + R[2][2] * v.z()};
  }
};

/// The pose of frame 6 for the tool pose X on kin. A p_06 beyond `far` (a million arm sizes)
/// is pulled in to `far` along its direction (scaled by its largest coordinate, so nothing
/// is squared that could overflow) and flagged: far beyond reach means least-squares, and
/// the answer there is the limit's to 1e-6.
template <typename T, typename P>
EIGEN_STRONG_INLINE Pose06<T, P> pose06(const PoseIn<T, P>& X, const Kinematics<T>& kin, T far) {
  using Pk = Pack<T, P>;
  Pose06<T, P> out;
  const Mat3<T>& R_6T = kin.R_6T;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out.R[r][c] = X.R[r][0] * R_6T(c, 0) + X.R[r][1] * R_6T(c, 1) + X.R[r][2] * R_6T(c, 2);
  out.p = X.p - V3<T, P>::all(Vec3<T>(kin.P.col(0))) - out.times(kin.P.col(6));
  const Pk extent = max(max(abs(out.p.x), abs(out.p.y)), abs(out.p.z));
  out.far = less(Pk::all(far), extent);
  if (any(out.far))
    out.p = select(out.far, far / select(out.far, extent, Pk::all(T(1))), Pk::all(T(1))) * out.p;
  return out;
}

}  // namespace lanes
}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
