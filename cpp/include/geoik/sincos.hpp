/// sin and cos of whole arrays at once, in branch-free Eigen packet arithmetic: forward
/// kinematics needs both of all six joint angles, and glibc's scalar calls were most of its
/// time.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <array>

#include "geoik/types.hpp"

namespace geoik {

namespace detail {
/// Polynomials on |r| <= pi/4 (z = r^2 <= 0.6169): sin r ~ r S(z), cos r ~ C(z), Chebyshev
/// economisations of the Taylor series by scripts/fit_series.py (sin / cos 1e-18 for double,
/// 5e-9 for float). Truncation error 1.8e-21 and 3.0e-20 (double), 3.1e-9 and 4.8e-11 (float).
/// pi/2 = c1 + c2 + c3 (scripts/fit_series.py pio2): c1 and c2 carry 32 (double) or 14
/// (float) significant bits, so k c1 and k c2 are exact for |k| < 2^21 or 2^10.
template <typename T> struct SinCosSeries;
template <> struct SinCosSeries<double> {
  static constexpr std::array<double, 8> s = {
      1, -0.16666666666666666, 0.0083333333333333211, -0.00019841269841253475,
      2.7557319213560365e-06, -2.50521047785802e-08, 1.6058352359623683e-10,
      -7.5780865576558832e-13};
  static constexpr std::array<double, 8> c = {
      1, -0.5, 0.041666666666666449, -0.001388888888886109, 2.4801587283878292e-05,
      -2.7557313096986913e-07, 2.0875582271453537e-09, -1.1353373907596302e-11};
  static constexpr double pio2[3] = {1.5707963267341256, 6.077100506303966e-11,
                                     2.0222662487959506e-21};
  static constexpr double round_magic = 6755399441055744.0;  // 1.5 * 2^52
};
template <> struct SinCosSeries<float> {
  static constexpr std::array<float, 4> s = {0.99999999692103669f, -0.16666650682753953f,
                                             0.0083320361224273262f, -0.00019503936149151482f};
  static constexpr std::array<float, 5> c = {0.99999999995252586f, -0.49999999615021912f,
                                             0.041666616703840191f, -0.0013886618240840868f,
                                             2.4379846581027375e-05f};
  static constexpr float pio2[3] = {1.57080078f, -4.45451587e-06f, 6.07710063e-11f};
  static constexpr float round_magic = 12582912.0f;  // 1.5 * 2^23
};

/// c[1] + c[2] z + ... (the series without its constant term c[0], which is 1 or nearly).
template <typename Packet, typename Coefficients>
Packet horner_tail(const Packet& z, const Coefficients& c) {
  using namespace Eigen::internal;
  Packet acc = pset1<Packet>(c[c.size() - 1]);
  for (int k = int(c.size()) - 2; k >= 1; --k) acc = pmadd(acc, z, pset1<Packet>(c[k]));
  return acc;
}
}  // namespace detail

/// sin x and cos x elementwise, within about 1 ulp for |x| < 2^21 pi/2 (double) or
/// 2^10 pi/2 (float), where the reduction is exact (tests/cpp compares with long double).
/// Reduction: k = round(x / (pi/2)) by adding and subtracting 1.5 * 2^(mantissa bits), which
/// rounds to nearest in the FPU's own mode; r = x - k pi/2 by Cody-Waite in three parts, so
/// |r| <= pi/4 keeps its relative precision even next to a multiple of pi/2. Quadrant by
/// m = k mod 4 in [-2, 2]: odd m swaps sin and cos, and the signs follow from m.
/// NaN gives NaN; infinite inputs are not supported.
template <typename T, typename Packet = typename Eigen::internal::packet_traits<T>::type>
EIGEN_STRONG_INLINE void sincos_packet(const Packet& x, Packet& sin_x, Packet& cos_x) {
  using namespace Eigen::internal;
  using S = detail::SinCosSeries<T>;
  const Packet magic = pset1<Packet>(S::round_magic);
  const Packet k = psub(padd(pmul(x, pset1<Packet>(T(0.63661977236758134307553505349005745L))),
                             magic), magic);
  Packet r = psub(x, pmul(k, pset1<Packet>(S::pio2[0])));
  r = psub(r, pmul(k, pset1<Packet>(S::pio2[1])));
  r = psub(r, pmul(k, pset1<Packet>(S::pio2[2])));
  const Packet z = pmul(r, r);
  // The leading terms r and 1 added last, to the small rest: most of the rounding is then
  // that of the rest, a fraction of an ulp of the result.
  const Packet s = pmadd(pmul(r, z), detail::horner_tail(z, S::s), pmul(r, pset1<Packet>(S::s[0])));
  const Packet c = pmadd(z, detail::horner_tail(z, S::c), pset1<Packet>(S::c[0]));
  const Packet quarter = psub(padd(pmul(k, pset1<Packet>(T(0.25))), magic), magic);
  const Packet m = psub(k, pmul(quarter, pset1<Packet>(T(4))));  // k mod 4, in [-2, 2]
  const Packet one = pset1<Packet>(T(1)), half = pset1<Packet>(T(0.5));
  const Packet odd = pcmp_eq(pabs(m), one);
  const Packet three_half = pset1<Packet>(T(1.5));
  // sin x: +s, +c, -s, -c for m = 0, 1, 2, -1; cos x: +c, -s, -c, +s.
  const Packet sin_negative = por(pcmp_lt(m, pnegate(half)), pcmp_lt(three_half, m));
  const Packet cos_negative = por(pcmp_lt(half, m), pcmp_lt(m, pnegate(three_half)));
  const Packet sin_abs = pselect(odd, c, s), cos_abs = pselect(odd, s, c);
  sin_x = pselect(sin_negative, pnegate(sin_abs), sin_abs);
  cos_x = pselect(cos_negative, pnegate(cos_abs), cos_abs);
}

/// sincos_packet over arrays whose length is a multiple of the SIMD width.
template <typename T, int N>
void sincos_array(const Eigen::Array<T, N, 1>& x, Eigen::Array<T, N, 1>& sin_x,
                  Eigen::Array<T, N, 1>& cos_x) {
  using namespace Eigen::internal;
  using Packet = typename packet_traits<T>::type;
  constexpr int L = packet_traits<T>::size;
  static_assert(N % L == 0, "sincos_array: N must be a multiple of the SIMD width");
  for (int i = 0; i < N; i += L) {
    Packet s, c;
    sincos_packet<T>(ploadu<Packet>(x.data() + i), s, c);
    pstoreu(sin_x.data() + i, s);
    pstoreu(cos_x.data() + i, c);
  }
}

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
