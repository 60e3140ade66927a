/// atan2, sin and cos on any lane type. The scalar lane (P = T) borrows the SIMD kernels
/// (atan2_packet, sincos_packet), so a value gets the same bits whether it travels alone or
/// in a stack: the kernels are lane-wise, and their fused multiply-adds exist only there.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <array>
#include <cstddef>

#include "geoik/atan2.hpp"
#include "geoik/lanes.hpp"
#include "geoik/sincos.hpp"

namespace geoik {
namespace lanes {

/// atan2 of K (y, x) pairs per lane, always on full SIMD packets (atan2_packet): the one-pose
/// path packs its K scalars side by side, a stack runs one packet per pair. Either way each
/// value meets the same lane-wise arithmetic.
template <typename T, typename P, std::size_t K>
void atan2_lanes(const std::array<Pack<T, P>, K>& y, const std::array<Pack<T, P>, K>& x,
                 std::array<Pack<T, P>, K>& a) {
  using SIMD = Pack<T>;
  if constexpr (Pack<T, P>::size == 1 && SIMD::size > 1) {
    constexpr int W = SIMD::size;
    constexpr int padded = int((K + W - 1) / W) * W;
    alignas(64) std::array<T, padded> ys{}, xs{}, out{};
    for (std::size_t k = 0; k < K; ++k) ys[k] = y[k].v, xs[k] = x[k].v;
    for (std::size_t k = K; k < std::size_t(padded); ++k) xs[k] = T(1);
    for (int i = 0; i < padded; i += W)
      SIMD{atan2_packet<T>(SIMD::load(ys.data() + i).v, SIMD::load(xs.data() + i).v)}.store(
          out.data() + i);
    for (std::size_t k = 0; k < K; ++k) a[k] = Pack<T, P>{out[k]};
  } else {
    for (std::size_t k = 0; k < K; ++k) a[k] = Pack<T, P>{atan2_packet<T>(y[k].v, x[k].v)};
  }
}

/// atan2(y, x) of one lane type value.
template <typename T, typename P> Pack<T, P> atan2(Pack<T, P> y, Pack<T, P> x) {
  std::array<Pack<T, P>, 1> a;
  atan2_lanes<T, P, 1>({y}, {x}, a);
  return a[0];
}

/// (cos, sin) of K angles per lane, on full SIMD packets as atan2_lanes.
template <typename T, typename P, std::size_t K>
void sincos_lanes(const std::array<Pack<T, P>, K>& x, std::array<CS<T, P>, K>& cs) {
  using SIMD = Pack<T>;
  if constexpr (Pack<T, P>::size == 1 && SIMD::size > 1) {
    constexpr int W = SIMD::size;
    constexpr int padded = int((K + W - 1) / W) * W;
    alignas(64) std::array<T, padded> xs{}, s{}, c{};
    for (std::size_t k = 0; k < K; ++k) xs[k] = x[k].v;
    for (int i = 0; i < padded; i += W) {
      typename SIMD::Packet sv, cv;
      sincos_packet<T>(SIMD::load(xs.data() + i).v, sv, cv);
      SIMD{sv}.store(s.data() + i), SIMD{cv}.store(c.data() + i);
    }
    for (std::size_t k = 0; k < K; ++k) cs[k] = {Pack<T, P>{c[k]}, Pack<T, P>{s[k]}};
  } else {
    for (std::size_t k = 0; k < K; ++k) sincos_packet<T>(x[k].v, cs[k].s.v, cs[k].c.v);
  }
}

}  // namespace lanes
}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
