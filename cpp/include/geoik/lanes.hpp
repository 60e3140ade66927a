/// SIMD lanes for solving several poses at once: one value per pose in each lane of an Eigen
/// packet (2 doubles with SSE2, 4 with AVX, 8 with AVX-512), with the arithmetic, the
/// comparisons (masks) and select that branch-free solvers need.
#pragma once

#include <limits>

#include "geoik/types.hpp"

namespace geoik {
namespace lanes {

template <typename T> struct Pack {
  using Packet = typename Eigen::internal::packet_traits<T>::type;
  static constexpr int size = Eigen::internal::packet_traits<T>::size;
  Packet v;

  static Pack all(T x) { return {Eigen::internal::pset1<Packet>(x)}; }
  static Pack load(const T* p) { return {Eigen::internal::ploadu<Packet>(p)}; }
  void store(T* p) const { Eigen::internal::pstoreu(p, v); }
};

#define GEOIK_LANES_BINARY(op, fn)                                 \
  template <typename T> Pack<T> operator op(Pack<T> a, Pack<T> b) { \
    return {Eigen::internal::fn(a.v, b.v)};                        \
  }                                                                \
  template <typename T> Pack<T> operator op(Pack<T> a, T b) {       \
    return {Eigen::internal::fn(a.v, Pack<T>::all(b).v)};          \
  }                                                                \
  template <typename T> Pack<T> operator op(T a, Pack<T> b) {       \
    return {Eigen::internal::fn(Pack<T>::all(a).v, b.v)};          \
  }
GEOIK_LANES_BINARY(+, padd)
GEOIK_LANES_BINARY(-, psub)
GEOIK_LANES_BINARY(*, pmul)
GEOIK_LANES_BINARY(/, pdiv)
#undef GEOIK_LANES_BINARY

template <typename T> Pack<T> operator-(Pack<T> a) { return {Eigen::internal::pnegate(a.v)}; }
template <typename T> Pack<T> sqrt(Pack<T> a) { return {Eigen::internal::psqrt(a.v)}; }
template <typename T> Pack<T> abs(Pack<T> a) { return {Eigen::internal::pabs(a.v)}; }
template <typename T> Pack<T> min(Pack<T> a, Pack<T> b) { return {Eigen::internal::pmin(a.v, b.v)}; }
template <typename T> Pack<T> max(Pack<T> a, Pack<T> b) { return {Eigen::internal::pmax(a.v, b.v)}; }

/// Masks: all bits set in a lane where the comparison holds.
template <typename T> Pack<T> less(Pack<T> a, Pack<T> b) {
  return {Eigen::internal::pcmp_lt(a.v, b.v)};
}
template <typename T> Pack<T> less_equal(Pack<T> a, Pack<T> b) {
  return {Eigen::internal::pcmp_le(a.v, b.v)};
}
template <typename T> Pack<T> operator&(Pack<T> a, Pack<T> b) {
  return {Eigen::internal::pand(a.v, b.v)};
}
template <typename T> Pack<T> operator|(Pack<T> a, Pack<T> b) {
  return {Eigen::internal::por(a.v, b.v)};
}
/// mask ? a : b, lane by lane.
template <typename T> Pack<T> select(Pack<T> mask, Pack<T> a, Pack<T> b) {
  return {Eigen::internal::pselect(mask.v, a.v, b.v)};
}
template <typename T> bool any(Pack<T> mask) { return Eigen::internal::predux_any(mask.v); }

/// wrap_to_pi per lane: x - 2pi round(x / 2pi), rounding to nearest (even on ties, as
/// nearbyint does) by adding and subtracting 1.5 * 2^(mantissa bits).
template <typename T> Pack<T> wrap_to_pi(Pack<T> x) {
  const T magic = T(1.5) * T(1ull << (std::numeric_limits<T>::digits - 1));
  const T two_pi = T(2) * pi<T>();
  const Pack<T> k = (x / two_pi + magic) - magic;
  return x - two_pi * k;
}

/// A 3-vector with one pose per lane.
template <typename T> struct V3 {
  Pack<T> x, y, z;
  static V3 all(const Vec3<T>& a) {
    return {Pack<T>::all(a.x()), Pack<T>::all(a.y()), Pack<T>::all(a.z())};
  }
};
template <typename T> V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <typename T> V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename T> V3<T> operator*(Pack<T> s, const V3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <typename T> Pack<T> dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
/// Dot and cross with a vector that is the same in every lane (a robot constant).
template <typename T> Pack<T> dot(const Vec3<T>& a, const V3<T>& b) {
  return a.x() * b.x + a.y() * b.y + a.z() * b.z;
}
template <typename T> V3<T> cross(const Vec3<T>& a, const V3<T>& b) {
  return {a.y() * b.z - a.z() * b.y, a.z() * b.x - a.x() * b.z, a.x() * b.y - a.y() * b.x};
}
template <typename T> V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <typename T> Pack<T> squared_norm(const V3<T>& a) { return dot(a, a); }

/// (cos, sin) of one angle per lane.
template <typename T> struct CS {
  Pack<T> c, s;
  CS inverse() const { return {c, -s}; }
};

/// The unit pair in the direction (x, y), or (1, 0) where x = y = 0 (atan2(0, 0) = 0).
template <typename T> CS<T> unit_pair(Pack<T> x, Pack<T> y) {
  const Pack<T> n2 = x * x + y * y;
  const Pack<T> zero = Pack<T>::all(T(0));
  const Pack<T> ok = less(zero, n2);
  const Pack<T> inv = T(1) / sqrt(select(ok, n2, Pack<T>::all(T(1))));
  return {select(ok, x * inv, Pack<T>::all(T(1))), select(ok, y * inv, zero)};
}

/// R(k, theta) v by Rodrigues' formula, k the same unit vector in every lane.
template <typename T> V3<T> rotate(const Vec3<T>& k, const CS<T>& a, const V3<T>& v) {
  const V3<T> kxv = cross(k, v);
  const Pack<T> w = (T(1) - a.c) * dot(k, v);
  return {a.c * v.x + a.s * kxv.x + w * k.x(), a.c * v.y + a.s * kxv.y + w * k.y(),
          a.c * v.z + a.s * kxv.z + w * k.z()};
}
/// The same with a constant vector v.
template <typename T> V3<T> rotate(const Vec3<T>& k, const CS<T>& a, const Vec3<T>& v) {
  return rotate(k, a, V3<T>::all(v));
}

}  // namespace lanes
}  // namespace geoik
