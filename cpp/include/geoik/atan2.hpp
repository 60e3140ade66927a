/// atan2 of whole arrays at once, in branch-free Eigen array arithmetic that the compiler
/// turns into SIMD: the UR solver sends its 30 angles through one call.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <array>
#include <limits>

#include "geoik/types.hpp"

namespace geoik {

namespace detail {
/// pi as a sum hi + lo of two T, so that pi - r keeps the bits hi alone would drop.
template <typename T> struct PiParts {
  static constexpr long double pi_ld = 3.14159265358979323846264338327950288L;
  static constexpr T hi = T(pi_ld);
  static constexpr T lo = T(pi_ld - static_cast<long double>(hi));
};

/// atan(u) / u ~ P(u^2) for |u| <= tan(pi/8) (u^2 <= 0.1716): Chebyshev economisations of
/// the Taylor series, made in exact rational arithmetic by scripts/fit_series.py. Truncation
/// error 4.5e-20 (double, 13 terms) and 6.1e-10 (float, 6 terms), far below half an ulp.
template <typename T> struct AtanSeries;
template <> struct AtanSeries<double> {
  static constexpr int K = 13;
  static constexpr std::array<double, K> c = {
      1, -0.33333333333333326, 0.19999999999997084, -0.14285714285337389,
      0.11111111085750036, -0.090909080731028102, 0.076922813933558404,
      -0.066662092884696822, 0.058768709081945418, -0.052175359014887845,
      0.045003579256372675, -0.033406727765570569, 0.015132005115680898};
};
template <> struct AtanSeries<float> {
  static constexpr int K = 6;
  static constexpr std::array<float, K> c = {0.99999999939156436f, -0.33333307474701096f,
                                             0.19998209778839909f, -0.14239963920044416f,
                                             0.10572672116641742f, -0.060328729622538539f};
};
}  // namespace detail

/// atan2(y, x) elementwise, within a few ulp of the correctly rounded value for finite
/// inputs (tests/cpp: max error measured against long double over 10^6 inputs of all
/// magnitudes). Reduction: t = min(|x|, |y|) / max(|x|, |y|) in [0, 1]; above tan(pi/8) the
/// identity atan t = pi/4 + atan((t - 1) / (t + 1)) brings it back under tan(pi/8); the
/// polynomial AtanSeries does the rest. Octant and sign by reflection: |y| > |x| gives pi/2 - r,
/// x < 0 gives pi - r, y < 0 negates. NaN in either input gives NaN. Zeros: atan2(0, 0) = 0,
/// and the sign of a zero is ignored (atan2(-0, 1) = +0, atan2(0, -0) = 0, where glibc gives
/// -0 and pi); infinite inputs are not supported.
/// One packet of lanes, on Eigen's packet primitives (SSE2 by default, AVX with
/// -march=native): Eigen 3.4 evaluates Array::select one scalar at a time, with branches.
template <typename T, typename Packet = typename Eigen::internal::packet_traits<T>::type>
Packet atan2_packet(const Packet& py, const Packet& px) {
  using namespace Eigen::internal;
  using P = detail::PiParts<T>;
  using Series = detail::AtanSeries<T>;
  const Packet zero = pset1<Packet>(T(0));
  const Packet tan_pi_8 = pset1<Packet>(T(0.41421356237309504880168872420969808L));
  const Packet ax = pabs(px), ay = pabs(py);
  const Packet hi = pmax(ax, ay), lo = pmin(ax, ay);
  // u = t or (t - 1) / (t + 1) = (lo - hi) / (lo + hi): one division either way.
  const Packet big = pcmp_lt(pmul(tan_pi_8, hi), lo);
  const Packet num = pselect(big, psub(lo, hi), lo), den = pselect(big, padd(lo, hi), hi);
  const Packet u = pselect(pcmp_lt(zero, hi), pdiv(num, den), zero);
  const Packet z = pmul(u, u);
  Packet s = pset1<Packet>(Series::c[Series::K - 1]);  // Horner, highest term first
  for (int k = Series::K - 2; k >= 0; --k) s = pmadd(s, z, pset1<Packet>(Series::c[k]));
  const Packet us = pmul(u, s);
  // r = atan(t): pi/4 (as hi and lo quarters) + atan(u) for the reduced range.
  Packet r = pselect(big, padd(padd(pset1<Packet>(P::hi / T(4)), us), pset1<Packet>(P::lo / T(4))),
                     us);
  r = pselect(pcmp_lt(ax, ay),
              padd(psub(pset1<Packet>(P::hi / T(2)), r), pset1<Packet>(P::lo / T(2))), r);
  r = pselect(pcmp_lt(px, zero), padd(psub(pset1<Packet>(P::hi), r), pset1<Packet>(P::lo)), r);
  r = pselect(pcmp_lt(py, zero), pnegate(r), r);
  const Packet is_num = pand(pcmp_eq(px, px), pcmp_eq(py, py));
  return pselect(is_num, r, pset1<Packet>(std::numeric_limits<T>::quiet_NaN()));
}

/// atan2_packet over arrays whose length is a multiple of the SIMD width.
template <typename T, int N>
Eigen::Array<T, N, 1> atan2_array(const Eigen::Array<T, N, 1>& y,
                                  const Eigen::Array<T, N, 1>& x) {
  using namespace Eigen::internal;
  using Packet = typename packet_traits<T>::type;
  constexpr int L = packet_traits<T>::size;
  static_assert(N % L == 0, "atan2_array: N must be a multiple of the SIMD width");
  Eigen::Array<T, N, 1> out;
  for (int i = 0; i < N; i += L)
    pstoreu(out.data() + i,
            atan2_packet<T>(ploadu<Packet>(y.data() + i), ploadu<Packet>(x.data() + i)));
  return out;
}

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
