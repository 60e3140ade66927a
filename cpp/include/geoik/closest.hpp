/// The solution nearest a seed within joint limits: each joint shifted by a multiple of 2 pi
/// to the value within its limits nearest the seed's joint, then the nearest solution, exact
/// ones before least-squares ones (Robot.ik_closest; the MoveIt contract).
#pragma once

#include <cmath>
#include <limits>

#include "geoik/types.hpp"

namespace geoik {

enum class JointMetric { l1, l2, linf };

/// q shifted joint by joint by 2 pi k, k = round((seed - q) / 2 pi) clamped to the shifts that
/// keep q + 2 pi k within [lower, upper], with 1e-12 of a turn (6e-12 rad) of slack, so that
/// a limit hit by rounding counts (as geoik.limits.shift_range); false, q unshifted, if some
/// joint has no such shift. Any number of joints; an infinite bound leaves that side open.
template <typename T, int N>
bool nearest_shift(const VecN<T, N>& q, const VecN<T, N>& seed, const VecN<T, N>& lower,
                   const VecN<T, N>& upper, VecN<T, N>& shifted) {
  const T two_pi = T(2) * pi<T>(), slack = T(1e-12);
  shifted = q;
  for (int j = 0; j < N; ++j) {
    const T k_lo = std::ceil((lower[j] - q[j]) / two_pi - slack);  // -inf for an open side
    const T k_hi = std::floor((upper[j] - q[j]) / two_pi + slack);
    if (!(k_lo <= k_hi)) {
      shifted = q;
      return false;
    }
    const T k = std::fmin(std::fmax(std::nearbyint((seed[j] - q[j]) / two_pi), k_lo), k_hi);
    shifted[j] = q[j] + two_pi * k;
  }
  return true;
}

/// The distance of the joint move dq: sum, Euclidean norm or largest of |dq_j| w_j.
template <typename T, int N>
T joint_distance(const VecN<T, N>& dq, JointMetric metric, const VecN<T, N>& w) {
  T d = T(0);
  for (int j = 0; j < N; ++j) {
    const T m = std::abs(dq[j]) * w[j];
    d = metric == JointMetric::l1 ? d + m : metric == JointMetric::l2 ? d + m * m : std::fmax(d, m);
  }
  return metric == JointMetric::l2 ? std::sqrt(d) : d;
}

/// The choice among M solutions Q (rows, NaN rows hold none) of one pose: each shifted
/// (nearest_shift), the one nearest the seed among the exact ones if any fits the limits,
/// else among all; branch -1 and distance inf if none fits.
template <typename T, int N> struct Closest {
  VecN<T, N> q;
  bool is_ls;
  int branch;
  T distance;
};

template <typename T, int N>
Closest<T, N> closest(const T* Q, const bool* is_ls, int M, const VecN<T, N>& seed,
                      const VecN<T, N>& lower, const VecN<T, N>& upper, JointMetric metric,
                      const VecN<T, N>& w) {
  const T inf = std::numeric_limits<T>::infinity();
  Closest<T, N> best{VecN<T, N>::Constant(std::numeric_limits<T>::quiet_NaN()), true, -1, inf};
  bool best_exact = false;
  for (int b = 0; b < M; ++b) {
    const VecN<T, N> q = Eigen::Map<const VecN<T, N>>(Q + N * b);
    VecN<T, N> shifted;
    if (!q.allFinite() || !nearest_shift(q, seed, lower, upper, shifted)) continue;
    const T d = joint_distance<T, N>(shifted - seed, metric, w);
    const bool exact = !is_ls[b];
    if ((exact && !best_exact) || (exact == best_exact && d < best.distance)) {
      best = {shifted, is_ls[b], b, d};
      best_exact = exact;
    }
  }
  return best;
}

}  // namespace geoik
