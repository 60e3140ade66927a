/// SIMD lanes for solving several poses at once: one value per pose in each lane of an Eigen
/// packet (2 doubles with SSE2, 4 with AVX, 8 with AVX-512), with the arithmetic, the
/// comparisons (masks) and select that branch-free solvers need.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "geoik/types.hpp"

namespace geoik {
namespace lanes {

template <typename T, typename P = typename Eigen::internal::packet_traits<T>::type>
struct Pack {
  using Scalar = T;
  using Packet = P;
  static constexpr int size = Eigen::internal::unpacket_traits<P>::size;
  Packet v;

  static Pack all(T x) { return {Eigen::internal::pset1<Packet>(x)}; }
  static Pack load(const T* p) { return {Eigen::internal::ploadu<Packet>(p)}; }
  void store(T* p) const { Eigen::internal::pstoreu(p, v); }
};

#define GEOIK_LANES_BINARY(op, fn)                                 \
  template <typename T, typename P> Pack<T, P> operator op(Pack<T, P> a, Pack<T, P> b) { \
    return {Eigen::internal::fn(a.v, b.v)};                        \
  }                                                                \
  template <typename T, typename P> Pack<T, P> operator op(Pack<T, P> a, T b) {       \
    return {Eigen::internal::fn(a.v, Pack<T, P>::all(b).v)};          \
  }                                                                \
  template <typename T, typename P> Pack<T, P> operator op(T a, Pack<T, P> b) {       \
    return {Eigen::internal::fn(Pack<T, P>::all(a).v, b.v)};     \
  }
GEOIK_LANES_BINARY(+, padd)
GEOIK_LANES_BINARY(-, psub)
GEOIK_LANES_BINARY(*, pmul)
GEOIK_LANES_BINARY(/, pdiv)
#undef GEOIK_LANES_BINARY

template <typename T, typename P> Pack<T, P> operator-(Pack<T, P> a) { return {Eigen::internal::pnegate(a.v)}; }
namespace detail {
/// Correctly rounded square roots. Eigen's psqrt takes an approximate reciprocal square root
/// and a Newton step for AVX-512 doubles and for SSE/AVX floats (EIGEN_FAST_MATH), which can
/// be an ulp off: a pose in a stack would then differ from the same pose alone.
template <typename P> P exact_sqrt(const P& x) { return Eigen::internal::psqrt(x); }
#ifdef __SSE2__
inline __m128d exact_sqrt(const __m128d& x) { return _mm_sqrt_pd(x); }
inline __m128 exact_sqrt(const __m128& x) { return _mm_sqrt_ps(x); }
#endif
#ifdef __AVX__
inline __m256d exact_sqrt(const __m256d& x) { return _mm256_sqrt_pd(x); }
inline __m256 exact_sqrt(const __m256& x) { return _mm256_sqrt_ps(x); }
#endif
#ifdef __AVX512F__
inline __m512d exact_sqrt(const __m512d& x) { return _mm512_sqrt_pd(x); }
inline __m512 exact_sqrt(const __m512& x) { return _mm512_sqrt_ps(x); }
#endif
}  // namespace detail

template <typename T, typename P> Pack<T, P> sqrt(Pack<T, P> a) { return {detail::exact_sqrt(a.v)}; }
template <typename T, typename P> Pack<T, P> abs(Pack<T, P> a) { return {Eigen::internal::pabs(a.v)}; }
template <typename T, typename P> Pack<T, P> min(Pack<T, P> a, Pack<T, P> b) { return {Eigen::internal::pmin(a.v, b.v)}; }
template <typename T, typename P> Pack<T, P> max(Pack<T, P> a, Pack<T, P> b) { return {Eigen::internal::pmax(a.v, b.v)}; }

/// Rounding to an integer per lane: down, up, and to nearest (even on ties; the scalar lane
/// is std::floor, std::ceil and std::rint, which std::nearbyint equals).
template <typename T, typename P> Pack<T, P> floor(Pack<T, P> a) { return {Eigen::internal::pfloor(a.v)}; }
template <typename T, typename P> Pack<T, P> ceil(Pack<T, P> a) { return {Eigen::internal::pceil(a.v)}; }
template <typename T, typename P> Pack<T, P> rint(Pack<T, P> a) { return {Eigen::internal::print(a.v)}; }

/// a * b + c, fused (one rounding) where the target has FMA: explicitly, in the scalar lane
/// as in the SIMD ones, so that both round alike (the compiler contracts nothing itself,
/// -ffp-contract=off).
template <typename T, typename P>
EIGEN_STRONG_INLINE Pack<T, P> madd(Pack<T, P> a, Pack<T, P> b, Pack<T, P> c) {
  if constexpr (Pack<T, P>::size == 1) {
#ifdef __FMA__
    return {std::fma(a.v, b.v, c.v)};
#else
    return {a.v * b.v + c.v};
#endif
  } else {
    return {Eigen::internal::pmadd(a.v, b.v, c.v)};
  }
}
template <typename T, typename P>
EIGEN_STRONG_INLINE Pack<T, P> madd(T a, Pack<T, P> b, Pack<T, P> c) {
  return madd(Pack<T, P>::all(a), b, c);
}

/// Masks: all bits set in a lane where the comparison holds.
template <typename T, typename P> Pack<T, P> less(Pack<T, P> a, Pack<T, P> b) {
  return {Eigen::internal::pcmp_lt(a.v, b.v)};
}
template <typename T, typename P> Pack<T, P> less_equal(Pack<T, P> a, Pack<T, P> b) {
  return {Eigen::internal::pcmp_le(a.v, b.v)};
}
template <typename T, typename P> Pack<T, P> operator&(Pack<T, P> a, Pack<T, P> b) {
  return {Eigen::internal::pand(a.v, b.v)};
}
template <typename T, typename P> Pack<T, P> operator|(Pack<T, P> a, Pack<T, P> b) {
  return {Eigen::internal::por(a.v, b.v)};
}
/// mask ? a : b, lane by lane.
template <typename T, typename P> Pack<T, P> select(Pack<T, P> mask, Pack<T, P> a, Pack<T, P> b) {
  return {Eigen::internal::pselect(mask.v, a.v, b.v)};
}

namespace detail {
template <typename T> using Bits = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
template <typename T> Bits<T> bits(T x) {
  Bits<T> b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
template <typename T> T from_bits(Bits<T> b) {
  T x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
}  // namespace detail

/// One scalar lane (P = T): the same masks as a SIMD lane (all bits set, a NaN, or zero), made
/// and read with floating-point comparisons so they stay in floating-point registers (a mask
/// is set exactly when it is not equal to itself); Eigen's generic scalar versions go byte by
/// byte through integer registers.
template <typename T> EIGEN_STRONG_INLINE T mask_of(bool b) {
  return b ? detail::from_bits<T>(~detail::Bits<T>(0)) : T(0);
}
template <typename T> EIGEN_STRONG_INLINE bool is_set(T m) { return m != m; }
template <typename T> EIGEN_STRONG_INLINE Pack<T, T> less(Pack<T, T> a, Pack<T, T> b) {
  return {mask_of<T>(a.v < b.v)};
}
template <typename T> EIGEN_STRONG_INLINE Pack<T, T> less_equal(Pack<T, T> a, Pack<T, T> b) {
  return {mask_of<T>(a.v <= b.v)};
}
template <typename T> EIGEN_STRONG_INLINE Pack<T, T> operator&(Pack<T, T> a, Pack<T, T> b) {
  return {mask_of<T>(is_set(a.v) && is_set(b.v))};
}
template <typename T> EIGEN_STRONG_INLINE Pack<T, T> operator|(Pack<T, T> a, Pack<T, T> b) {
  return {mask_of<T>(is_set(a.v) || is_set(b.v))};
}
template <typename T>
EIGEN_STRONG_INLINE Pack<T, T> select(Pack<T, T> mask, Pack<T, T> a, Pack<T, T> b) {
  return is_set(mask.v) ? a : b;
}
template <typename T> EIGEN_STRONG_INLINE bool any(Pack<T, T> mask) { return is_set(mask.v); }

namespace detail {
template <typename P> unsigned set_lanes(const P& m) {  // any other SIMD: lane by lane
  using T = typename Eigen::internal::unpacket_traits<P>::type;
  constexpr int W = Eigen::internal::unpacket_traits<P>::size;
  alignas(64) T lane[W];
  Eigen::internal::pstoreu(lane, m);
  unsigned b = 0;
  for (int j = 0; j < W; ++j) b |= unsigned(bits(lane[j]) != 0) << j;
  return b;
}
inline unsigned set_lanes(double m) { return unsigned(is_set(m)); }
inline unsigned set_lanes(float m) { return unsigned(is_set(m)); }
#ifdef __SSE2__
inline unsigned set_lanes(const __m128d& m) { return unsigned(_mm_movemask_pd(m)); }
inline unsigned set_lanes(const __m128& m) { return unsigned(_mm_movemask_ps(m)); }
#endif
#ifdef __AVX__
inline unsigned set_lanes(const __m256d& m) { return unsigned(_mm256_movemask_pd(m)); }
inline unsigned set_lanes(const __m256& m) { return unsigned(_mm256_movemask_ps(m)); }
#endif
#ifdef __AVX512F__
inline unsigned set_lanes(const __m512d& m) {
  const __m512i i = _mm512_castpd_si512(m);
  return unsigned(_mm512_test_epi64_mask(i, i));
}
inline unsigned set_lanes(const __m512& m) {
  const __m512i i = _mm512_castps_si512(m);
  return unsigned(_mm512_test_epi32_mask(i, i));
}
#endif
}  // namespace detail

/// A mask's lanes as bits: bit j set where lane j is (one movemask or test instruction).
template <typename T, typename P> unsigned mask_bits(Pack<T, P> mask) { return detail::set_lanes(mask.v); }
/// Whether any lane of a mask is set (Eigen's predux_any sums double lanes with horizontal
/// adds: a fifth of the UR stack's time outside its chain, 8 calls a pass).
template <typename T, typename P> bool any(Pack<T, P> mask) { return mask_bits(mask) != 0; }
/// Whether every lane of a mask is set.
template <typename T, typename P> bool all(Pack<T, P> mask) {
  return mask_bits(mask) == (1u << Pack<T, P>::size) - 1u;
}
template <typename T> EIGEN_STRONG_INLINE bool all(Pack<T, T> mask) { return is_set(mask.v); }

/// wrap_to_pi per lane: x - 2pi round(x / 2pi), rounding to nearest (even on ties, as
/// nearbyint does) by adding and subtracting 1.5 * 2^(mantissa bits).
template <typename T, typename P> Pack<T, P> wrap_to_pi(Pack<T, P> x) {
  const T magic = T(1.5) * T(1ull << (std::numeric_limits<T>::digits - 1));
  const T two_pi = T(2) * pi<T>();
  const Pack<T, P> k = (x / two_pi + magic) - magic;
  return x - two_pi * k;
}

/// wrap_to_pi for |x| <= 3 pi (a sum or difference of a few angles in [-pi, pi]): one turn
/// added or taken away by comparisons, where wrap_to_pi divides. The same subtraction, so the
/// same bits, but at x within an ulp of +-pi, which this puts inside [-pi, pi].
template <typename T, typename P> Pack<T, P> wrap_near(Pack<T, P> x) {
  using Pk = Pack<T, P>;
  const T two_pi = T(2) * pi<T>();
  const Pk zero = Pk::all(T(0)), turn = Pk::all(two_pi);
  return (x - select(less(Pk::all(pi<T>()), x), turn, zero)) + select(less(x, Pk::all(-pi<T>())), turn, zero);
}

/// A 3-vector with one pose per lane.
template <typename T, typename P = typename Pack<T>::Packet> struct V3 {
  Pack<T, P> x, y, z;
  static V3 all(const Vec3<T>& a) {
    return {Pack<T, P>::all(a.x()), Pack<T, P>::all(a.y()), Pack<T, P>::all(a.z())};
  }
};
template <typename T, typename P> V3<T, P> operator+(const V3<T, P>& a, const V3<T, P>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <typename T, typename P> V3<T, P> operator-(const V3<T, P>& a, const V3<T, P>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename T, typename P> V3<T, P> operator*(Pack<T, P> s, const V3<T, P>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <typename T, typename P>
EIGEN_STRONG_INLINE Pack<T, P> dot(const V3<T, P>& a, const V3<T, P>& b) {
  return madd(a.x, b.x, madd(a.y, b.y, a.z * b.z));
}
/// Dot and cross with a vector that is the same in every lane (a robot constant).
template <typename T, typename P>
EIGEN_STRONG_INLINE Pack<T, P> dot(const Vec3<T>& a, const V3<T, P>& b) {
  return madd(a.x(), b.x, madd(a.y(), b.y, a.z() * b.z));
}
template <typename T, typename P>
EIGEN_STRONG_INLINE V3<T, P> cross(const Vec3<T>& a, const V3<T, P>& b) {
  return {madd(a.y(), b.z, -(a.z() * b.y)), madd(a.z(), b.x, -(a.x() * b.z)),
          madd(a.x(), b.y, -(a.y() * b.x))};
}
template <typename T, typename P>
EIGEN_STRONG_INLINE V3<T, P> cross(const V3<T, P>& a, const V3<T, P>& b) {
  return {madd(a.y, b.z, -(a.z * b.y)), madd(a.z, b.x, -(a.x * b.z)), madd(a.x, b.y, -(a.y * b.x))};
}
template <typename T, typename P> Pack<T, P> squared_norm(const V3<T, P>& a) { return dot(a, a); }

/// A tool pose per lane: R_0T by rows, p_0T.
template <typename T, typename P = typename Pack<T>::Packet> struct PoseIn {
  Pack<T, P> R[3][3];
  V3<T, P> p;
};

/// The same pose in every lane.
template <typename T, typename P> PoseIn<T, P> broadcast(const Mat3<T>& R, const Vec3<T>& p) {
  PoseIn<T, P> X;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) X.R[r][c] = Pack<T, P>::all(R(r, c));
  X.p = V3<T, P>::all(p);
  return X;
}

/// (cos, sin) of one angle per lane.
template <typename T, typename P = typename Pack<T>::Packet> struct CS {
  Pack<T, P> c, s;
  CS inverse() const { return {c, -s}; }
};

/// The unit pair in the direction (x, y), or (1, 0) where x = y = 0 (atan2(0, 0) = 0).
template <typename T, typename P>
EIGEN_STRONG_INLINE CS<T, P> unit_pair(Pack<T, P> x, Pack<T, P> y) {
  const Pack<T, P> n2 = x * x + y * y;
  const Pack<T, P> zero = Pack<T, P>::all(T(0));
  const Pack<T, P> ok = less(zero, n2);
  const Pack<T, P> inv = T(1) / sqrt(select(ok, n2, Pack<T, P>::all(T(1))));
  return {select(ok, x * inv, Pack<T, P>::all(T(1))), select(ok, y * inv, zero)};
}

/// R(k, theta) v by Rodrigues' formula, k the same unit vector in every lane.
template <typename T, typename P>
EIGEN_STRONG_INLINE V3<T, P> rotate(const Vec3<T>& k, const CS<T, P>& a, const V3<T, P>& v) {
  const V3<T, P> kxv = cross(k, v);
  const Pack<T, P> w = (T(1) - a.c) * dot(k, v);
  return {madd(a.c, v.x, madd(a.s, kxv.x, w * k.x())), madd(a.c, v.y, madd(a.s, kxv.y, w * k.y())),
          madd(a.c, v.z, madd(a.s, kxv.z, w * k.z()))};
}
/// The same with a constant vector v.
template <typename T, typename P>
EIGEN_STRONG_INLINE V3<T, P> rotate(const Vec3<T>& k, const CS<T, P>& a, const Vec3<T>& v) {
  return rotate(k, a, V3<T, P>::all(v));
}

/// A mask's complement.
template <typename T, typename P> Pack<T, P> lnot(Pack<T, P> m) {
  return less(select(m, Pack<T, P>::all(T(1)), Pack<T, P>::all(T(0))), Pack<T, P>::all(T(0.5)));
}

}  // namespace lanes
}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
