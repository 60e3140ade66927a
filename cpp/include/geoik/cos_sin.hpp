/// Angles carried as (cos, sin) pairs: solvers rotate by them without calling sin or cos, and
/// call atan2 only for the angles they return.
#pragma once

#include "geoik/types.hpp"

namespace geoik {

/// cos and sin of one angle; (1, 0) is angle 0.
template <typename T> struct CosSin {
  T c = T(1), s = T(0);

  /// The angle atan2(y, x) as a unit pair; (1, 0) when x = y = 0, as atan2(0, 0) = 0.
  static CosSin from_xy(T x, T y) {
    using std::sqrt;
    const T n2 = x * x + y * y;
    if (!(n2 > T(0))) return n2 == T(0) ? CosSin{} : CosSin{x, y};  // NaN passes through
    const T inv = T(1) / sqrt(n2);
    return {x * inv, y * inv};
  }
  CosSin inverse() const { return {c, -s}; }
  T angle() const {
    using std::atan2;
    return atan2(s, c);
  }
};

/// R(k, theta) v by Rodrigues' formula, theta given by its (cos, sin): c v + s k x v +
/// (1 - c)(k.v) k, for a unit vector k. Cheaper than forming R when R is used once.
template <typename T>
Vec3<T> rotate(const Vec3<T>& k, const CosSin<T>& a, const Vec3<T>& v) {
  return a.c * v + a.s * k.cross(v) + ((T(1) - a.c) * k.dot(v)) * k;
}

}  // namespace geoik
