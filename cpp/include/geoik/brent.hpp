/// Brent's minimisation of a function of one variable on an interval, without derivatives:
/// a parabola through the three best points so far where its vertex falls inside the
/// interval and the step is less than half the step before last, a golden section otherwise
/// (R. P. Brent, Algorithms for Minimization without Derivatives, 1973, chapter 5). Near a
/// smooth minimum the parabola converges superlinearly; at a kink (an l1 or linf distance)
/// it does worse than golden sections alone, which the caller can ask for. Written as a state that proposes the next point and then takes its value,
/// so that a caller runs many searches side by side, one per SIMD lane, or one alone.
#pragma once

#include <cmath>
#include <limits>

namespace geoik {

template <typename T> struct Brent {
  T a, b;          // the bracket
  T x, w, v;       // the best point, the second best, the previous second best
  T fx, fw, fv;
  T d, e;          // the last step and the one before
  T u;             // the point proposed
  T tol;           // absolute tolerance on x
  bool parabolic;  // false: golden sections alone (a kink, where parabolas only slow them)

  Brent() = default;
  /// The search on [lo, hi] from x0 in it, f(x0) = f0 (a sample the caller has already).
  Brent(T lo, T hi, T x0, T f0, T tolerance, bool parabolic_steps = true)
      : a(lo), b(hi), x(x0), w(x0), v(x0), fx(f0), fw(f0), fv(f0), d(T(0)), e(T(0)), u(x0),
        tol(tolerance), parabolic(parabolic_steps) {}

  /// The next point to evaluate, into `next`; false once the bracket is within the
  /// tolerance of x (x is then the minimum found, fx its value), or, with parabolas, once
  /// the three best points lie within 8 sqrt(eps) (|x| + 1) of each other and their values
  /// within rounding, 8 eps (|fx| + 1): past sqrt(eps) a smooth f's rounding hides where
  /// its minimum is (Brent's own advice is a tolerance no finer), and further steps compare
  /// rounding errors (the iiwa 14's nearest-to-seed searches on a smooth minimum took 23
  /// evaluations on average, 10.6 with this stop). Where f is linear (a kink, an edge of where it is finite) values keep
  /// telling points apart down to the tolerance, so those searches go on to it.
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

  /// f at the point proposed.
  void take(T fu) {
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
};

}  // namespace geoik
