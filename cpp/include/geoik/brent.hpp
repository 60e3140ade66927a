/// Brent's minimisation of a function of one variable on an interval, without derivatives:
/// a parabola through the three best points so far where its vertex falls inside the
/// interval and the step is less than half the step before last, a golden section otherwise
/// (R. P. Brent, Algorithms for Minimization without Derivatives, 1973, chapter 5). Near a
/// smooth minimum the parabola converges superlinearly; at a kink (an l1 or linf distance)
/// it does worse than golden sections alone, which the caller can ask for.
/// An edge: where f falls toward an end of the bracket beyond which it jumps up (a joint
/// leaving its limits), golden sections take 48 steps to close on the jump. A caller that
/// knows a signed distance g to the edge (negative on the low side, positive beyond, as a
/// joint's margin to its limit and its violation are) passes it with each value, and the
/// search then closes on g = 0 by regula falsi (the Illinois rule's weights for an end that
/// stays), each step at least the tolerance, in about 8 steps.
/// Written as a state that proposes the next point and then takes its value, so that a
/// caller runs many searches side by side, one per SIMD lane, or one alone.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace geoik {

template <typename T> struct Brent {
  static constexpr T nan() { return std::numeric_limits<T>::quiet_NaN(); }
  T a, b;          // the bracket
  T x, w, v;       // the best point, the second best, the previous second best
  T fx, fw, fv;
  T d, e;          // the last step and the one before
  T u;             // the point proposed
  T tol;           // absolute tolerance on x
  bool parabolic;  // false: golden sections alone (a kink, where parabolas only slow them)
  T gx, ga, gb;    // g at x and at the ends (NaN: not known)
  T wx, we;        // regula falsi's weights on g at x and at the edge's end (Illinois: halved
                   // each further step that keeps that end)
  int kept;        // edge steps in a row that kept x (> 0) or the edge's end (< 0)
  bool edge_step;  // whether u came from regula falsi

  Brent() = default;
  /// The search on [lo, hi] from x0 in it, f(x0) = f0 (a sample the caller has already).
  Brent(T lo, T hi, T x0, T f0, T tolerance, bool parabolic_steps = true)
      : a(lo), b(hi), x(x0), w(x0), v(x0), fx(f0), fw(f0), fv(f0), d(T(0)), e(T(0)), u(x0),
        tol(tolerance), parabolic(parabolic_steps), gx(nan()), ga(nan()), gb(nan()), wx(T(1)), we(T(1)),
        kept(0), edge_step(false) {}

  /// The next point to evaluate, into `next`; false once the bracket is within the
  /// tolerance of x (x is then the minimum found, fx its value), or, with parabolas, once
  /// the three best points lie within 8 sqrt(eps) (|x| + 1) of each other and their values
  /// within rounding, 8 eps (|fx| + 1): past sqrt(eps) a smooth f's rounding hides where
  /// its minimum is (Brent's own advice is a tolerance no finer), and further steps compare
  /// rounding errors (the iiwa 14's nearest-to-seed searches on a smooth minimum took 23
  /// evaluations on average, 10.6 with this stop). Where f is linear (a kink, an edge)
  /// values keep telling points apart down to the tolerance, so those searches go on to
  /// it; at an edge with g given, until x is within 4 tol of the end beyond it.
  bool propose(T& next) {
    const T golden = T(0.3819660112501051);  // (3 - sqrt 5) / 2
    const T m = T(0.5) * (a + b);
    const T tol1 = tol + T(4) * std::numeric_limits<T>::epsilon() * std::abs(x), tol2 = T(2) * tol1;
    if (std::abs(x - m) <= tol2 - T(0.5) * (b - a)) return false;
    if (parabolic && w != x && v != x && v != w) {
      const T eps = std::numeric_limits<T>::epsilon(), noise = T(8) * eps * (std::abs(fx) + T(1));
      const T span = T(8) * std::sqrt(eps) * (std::abs(x) + T(1));
      if (fw - fx <= noise && fv - fx <= noise && std::abs(w - x) <= span && std::abs(v - x) <= span) return false;
    }
    // An edge: x on the low side (g < 0), an end beyond it (g > 0), and f falling from the
    // second best point w, on x's other side, to x. Regula falsi on g between x and that end.
    const bool edge_b = gb > T(0) && w < x, edge_a = ga > T(0) && w > x;
    if (gx < T(0) && (edge_a || edge_b)) {
      const T end = edge_b ? b : a, g_end = edge_b ? gb : ga, gap = std::abs(end - x);
      if (gap <= T(2) * tol2) return false;  // x within 4 tol of the edge
      T t = x - wx * gx * (end - x) / (we * g_end - wx * gx);
      const T lo = std::min(x, end) + tol1, hi = std::max(x, end) - tol1;  // not on either
      t = std::min(std::max(t, lo), hi);
      if (!(t == t)) t = T(0.5) * (x + end);
      d = t - x, e = d;
      u = t, edge_step = true;
      next = u;
      return true;
    }
    edge_step = false, kept = 0, wx = we = T(1);
    bool parabola = false;
    if (parabolic && std::abs(e) > tol1) {  // the parabola through (v, w, x): x + p / q its vertex
      T r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = T(2) * (q - r);
      if (q > T(0)) p = -p; else q = -q;
      r = e;
      // Inside the bracket and shorter than half the step before last (else it may cycle);
      // false too where an infinite value (no solution in the limits) made p or q NaN.
      if (std::abs(p) < std::abs(T(0.5) * q * r) && p > q * (a - x) && p < q * (b - x)) {
        e = d, d = p / q, parabola = true;
        const T t = x + d;
        if (t - a < tol2 || b - t < tol2) d = x < m ? tol1 : -tol1;  // not next to an end
      }
    }
    if (!parabola) e = (x < m ? b : a) - x, d = golden * e;
    u = std::abs(d) >= tol1 ? x + d : x + (d > T(0) ? tol1 : -tol1);
    next = u;
    return true;
  }

  /// f at the point proposed, and g there if the caller has it.
  void take(T fu, T gu = nan()) {
    if (edge_step && fu <= fx) {  // x moves toward the edge; its end stays
      kept = kept < 0 ? kept - 1 : -1, wx = T(1);
      if (kept <= -2) we *= T(0.5);
    } else if (edge_step && gu > T(0)) {  // the end moves toward x; x stays
      kept = kept > 0 ? kept + 1 : 1, we = T(1);
      if (kept >= 2) wx *= T(0.5);
    }
    if (fu <= fx) {
      (u < x ? b : a) = x;
      (u < x ? gb : ga) = gx;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu, gx = gu;
    } else {
      (u < x ? a : b) = u;
      (u < x ? ga : gb) = gu;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
};

}  // namespace geoik
