/// The solution nearest a seed within joint limits: each joint shifted by a multiple of 2 pi
/// to the value within its limits nearest the seed's joint, then the nearest solution, exact
/// ones before least-squares ones (Robot.ik_closest; the MoveIt contract).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "geoik/lanes.hpp"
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
  // (times 1 / 2pi, not divided by 2pi, and std::min and max, which inline where fmin and
  // fmax call libm: a 7R search takes this a thousand times a pose)
  const T two_pi = T(2) * pi<T>(), inv_two_pi = T(1) / two_pi, slack = T(1e-12);
  shifted = q;
  for (int j = 0; j < N; ++j) {
    const T k_lo = std::ceil((lower[j] - q[j]) * inv_two_pi - slack);  // -inf for an open side
    const T k_hi = std::floor((upper[j] - q[j]) * inv_two_pi + slack);
    if (!(k_lo <= k_hi)) {  // (NaN q too: the bounds below are numbers)
      shifted = q;
      return false;
    }
    const T k = std::min(std::max(std::nearbyint((seed[j] - q[j]) * inv_two_pi), k_lo), k_hi);
    shifted[j] = q[j] + two_pi * k;
  }
  return true;
}

/// How far q is outside the limits, each joint taken modulo 2 pi: the largest, over the
/// joints, of the angle from q_j to the nearest point of [lower_j, upper_j] + 2 pi k; zero
/// within them (up to nearest_shift's slack). A 7R search follows it along the redundancy
/// parameter to find where a branch comes into the limits between two samples.
template <typename T, int N>
T limit_violation(const VecN<T, N>& q, const VecN<T, N>& lower, const VecN<T, N>& upper) {
  const T two_pi = T(2) * pi<T>();
  T v = T(0);
  for (int j = 0; j < N; ++j) {
    const T width = upper[j] - lower[j];
    if (!(width < two_pi)) continue;  // a turn or more (or an open side): always within
    const T x = q[j] - lower[j] - two_pi * std::floor((q[j] - lower[j]) * (T(1) / two_pi));  // [0, 2 pi)
    const T slack = T(1e-12) * two_pi;  // nearest_shift's, either side
    if (x > width + slack && x < two_pi - slack) v = std::max(v, std::min(x - width, two_pi - x));
  }
  return v;
}

/// The signed angle from q to the edge of the limits (widened by limit_violation's slack):
/// the largest over the limited joints of -(q_j's margin to its nearer limit) within them,
/// +(its angle past the nearer limit) beyond; continuous through each edge, its sign made
/// that of `fits` (whether nearest_shift finds a shift: negative if so, else positive).
/// Brent's search closes on an edge with it; -inf where no joint is limited.
template <typename T, int N>
T limit_edge(const VecN<T, N>& q, const VecN<T, N>& lower, const VecN<T, N>& upper, bool fits) {
  const T two_pi = T(2) * pi<T>(), slack = T(1e-12) * two_pi;
  T g = -std::numeric_limits<T>::infinity();
  for (int j = 0; j < N; ++j) {
    const T width = upper[j] - lower[j];
    if (!(width < two_pi)) continue;
    const T x = (q[j] - lower[j]) - two_pi * std::floor((q[j] - lower[j]) * (T(1) / two_pi));  // [0, 2 pi)
    const bool out = width + slack < x && x < two_pi - slack;
    const T margin = two_pi - slack <= x ? x - (two_pi - slack) : std::min(x + slack, (width + slack) - x);
    g = std::max(g, out ? std::min(x - (width + slack), (two_pi - slack) - x) : -margin);
  }
  const T tiny = std::numeric_limits<T>::min();
  return fits ? std::min(g, -tiny) : std::max(g, tiny);
}

/// The largest joint turn between a and b, each difference taken within [-pi, pi] (by
/// rounding: std::remainder is exact but ten times as slow, and a sweep takes thousands);
/// NaN where a row is NaN.
template <typename T, int N> T largest_turn(const VecN<T, N>& a, const VecN<T, N>& b) {
  const T two_pi = T(2) * pi<T>(), inv_two_pi = T(1) / two_pi;
  T g = T(0), nan = T(0);  // (branch free: a branch a joint mispredicts, and a sweep takes
                           // this for every interval of every branch)
  for (int j = 0; j < N; ++j) {
    const T d = std::abs(a[j] - b[j] - two_pi * std::nearbyint((a[j] - b[j]) * inv_two_pi));
    g = std::max(g, d);
    nan += d - d;  // 0, or NaN once a d is
  }
  return g + nan;
}

/// largest_turn of one pair of rows a lane (a[j], b[j], j < N: joint j of each lane's
/// rows), lane by lane the scalar function's arithmetic, so its bits (NaN's aside).
template <typename T, int N, typename Pk> Pk largest_turn_lanes(const Pk* a, const Pk* b) {
  const T two_pi = T(2) * pi<T>(), inv_two_pi = T(1) / two_pi;
  Pk g = Pk::all(T(0)), nan = Pk::all(T(0));
  for (int j = 0; j < N; ++j) {
    const Pk d = lanes::abs(a[j] - b[j] - two_pi * lanes::rint((a[j] - b[j]) * inv_two_pi));
    g = lanes::max(g, d);
    nan = nan + (d - d);
  }
  return g + nan;
}

/// An upper bound on the distance (joint_distance, any metric) from seed of any q within the
/// limits shifted by nearest_shift: per joint the farther bound, or where a side is open
/// 3 pi beyond the other's (the shift nearest the seed is within pi of it, or clamped by
/// the closed side). Searches place least-squares and out-of-limits values above it.
template <typename T, int N>
T distance_bound(const VecN<T, N>& seed, const VecN<T, N>& lower, const VecN<T, N>& upper,
                 const VecN<T, N>& w) {
  T bound = T(1);
  for (int j = 0; j < N; ++j) {
    const bool lo = std::isfinite(lower[j]), hi = std::isfinite(upper[j]);
    const T reach = lo && hi ? std::fmax(std::abs(seed[j] - lower[j]), std::abs(upper[j] - seed[j]))
                             : T(3) * pi<T>() + (lo ? std::abs(seed[j] - lower[j]) : T(0)) +
                                   (hi ? std::abs(upper[j] - seed[j]) : T(0));
    bound += w[j] * reach;
  }
  return bound;
}

/// The distance of the joint move dq: sum, Euclidean norm or largest of |dq_j| w_j.
template <typename T, int N>
T joint_distance(const VecN<T, N>& dq, JointMetric metric, const VecN<T, N>& w) {
  T d = T(0);
  for (int j = 0; j < N; ++j) {
    const T m = std::abs(dq[j]) * w[j];
    d = metric == JointMetric::l1 ? d + m : metric == JointMetric::l2 ? d + m * m : std::max(d, m);
  }
  return metric == JointMetric::l2 ? std::sqrt(d) : d;
}

/// A 7R search's value of a finite row q: its distance from seed (joint_distance) with each
/// joint shifted into the limits (nearest_shift; the shifted row into *shifted), or where no
/// shift fits, outside (above every distance: distance_bound) plus its limit_violation, which
/// a search follows down into a window within the limits.
template <typename T, int N>
T limited_distance(const VecN<T, N>& q, const VecN<T, N>& seed, const VecN<T, N>& lower,
                   const VecN<T, N>& upper, JointMetric metric, const VecN<T, N>& w, T outside,
                   VecN<T, N>* shifted) {
  VecN<T, N> s;
  if (!nearest_shift<T, N>(q, seed, lower, upper, s)) return outside + limit_violation<T, N>(q, lower, upper);
  if (shifted) *shifted = s;
  return joint_distance<T, N>(s - seed, metric, w);
}

/// limited_distance of one row a lane (q[j], j < N: joint j of each lane's row), lane by
/// lane the scalar function's arithmetic in its order, so its bits: a search values a stack
/// of rows at once (a 7R sweep, the rows its lanes refine). With `edge`, also limit_edge
/// there (its bits).
template <typename T, int N, typename Pk>
Pk limited_distance_lanes(const Pk* q, const VecN<T, N>& seed, const VecN<T, N>& lower,
                          const VecN<T, N>& upper, JointMetric metric, const VecN<T, N>& w, T outside,
                          Pk* edge = nullptr) {
  const T two_pi = T(2) * pi<T>(), inv_two_pi = T(1) / two_pi, slack = T(1e-12);
  const T slack_x = T(1e-12) * two_pi;  // limit_violation's slack
  Pk d = Pk::all(T(0)), v = Pk::all(T(0)), g = Pk::all(-std::numeric_limits<T>::infinity());
  Pk fits = lanes::less_equal(Pk::all(T(0)), Pk::all(T(0)));  // nearest_shift finds a shift
  for (int j = 0; j < N; ++j) {
    const Pk k_lo = lanes::ceil((lower[j] - q[j]) * inv_two_pi - slack);
    const Pk k_hi = lanes::floor((upper[j] - q[j]) * inv_two_pi + slack);
    fits = fits & lanes::less_equal(k_lo, k_hi);
    const Pk k = lanes::min(lanes::max(lanes::rint((seed[j] - q[j]) * inv_two_pi), k_lo), k_hi);
    const Pk m = lanes::abs((q[j] + two_pi * k) - seed[j]) * w[j];
    d = metric == JointMetric::l1 ? d + m : metric == JointMetric::l2 ? d + m * m : lanes::max(d, m);
  }
  // The violation only where a row does not fit (mostly none of a pass's: the sweep values
  // every row), the edge's angle where asked for.
  for (int j = 0; j < N && (edge || !lanes::all(fits)); ++j) {
    const T width = upper[j] - lower[j];
    if (!(width < two_pi)) continue;
    const Pk x = (q[j] - lower[j]) - two_pi * lanes::floor((q[j] - lower[j]) * (T(1) / two_pi));
    const Pk out = lanes::less(Pk::all(width + slack_x), x) & lanes::less(x, Pk::all(two_pi - slack_x));
    v = lanes::select(out, lanes::max(v, lanes::min(x - width, two_pi - x)), v);
    if (edge) {  // (the limits widened by the slack, as `out` takes them)
      const Pk margin = lanes::select(lanes::less_equal(Pk::all(two_pi - slack_x), x), x - (two_pi - slack_x),
                                      lanes::min(x + slack_x, (width + slack_x) - x));
      g = lanes::max(g, lanes::select(out, lanes::min(x - (width + slack_x), (two_pi - slack_x) - x), -margin));
    }
  }
  if (edge) {  // its sign the row's: within the limits where a shift fits
    const Pk tiny = Pk::all(std::numeric_limits<T>::min());
    *edge = lanes::select(fits, lanes::min(g, -tiny), lanes::max(g, tiny));
  }
  if (metric == JointMetric::l2) d = lanes::sqrt(d);
  return lanes::select(fits, d, outside + v);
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
