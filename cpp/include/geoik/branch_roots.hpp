/// The roots of a 1-D search's error functions: a search that holds one joint (a 7R arm's end
/// joint for a SEW angle, families/sew_search.hpp) leaves, for each branch b of the rest, an
/// error e_b(theta) whose zeros are the solutions. Apart from the search, so that another
/// family's search can share it.
/// e_b is continuous but where its branch leaves the pose's reach (a fold: two branches meet
/// and end, their joints moving as the square root of the distance to it) and where it wraps
/// through pi. Given each branch sampled at increasing theta:
///   - a sign change between neighbours brackets a root where e steps by less than pi/2, else
///     it is halved until each part does or is too narrow to hold anything but a jump;
///   - a local minimum of |e| below `dip` with no sign change beside it (what two roots
///     between two samples leave) is searched by golden sections for a dip through zero (two
///     brackets) or a touch (a double root, kept);
///   - where a branch ends between samples, bisection finds the end, and the track up to there
///     is resampled graded towards it and scanned as above;
///   - a branch can be born and die between two samples (an island): there its least-squares
///     row's miss has a local minimum, searched for a point that reaches the pose;
/// then each bracket is refined by the Illinois method. Eval gives the branches:
///   T at(int b, T theta)            e_b(theta), NaN where branch b does not reach the pose;
///   T miss(int b, T theta, T& e)    0 (and e) where it reaches, else how far its
///                                   least-squares row misses (inf: no row).
/// No heap: the work lists are fixed arrays of `cap` entries.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "geoik/types.hpp"

namespace geoik {

struct RootSearchOptions {
  int dip_steps = 32;       // golden sections for a dip: to 0.618^32 = 2e-7 of its interval
  int end_coarse = 12;      // bisections for a track's end: to 2^-12 of a sample step, and
  int end_steps = 45;       // to 2^-45 where e is within `dip` of zero there
  int end_samples = 16;     // the resampling up to an end
  int illinois_steps = 60;
  double dip = 0.5;         // rad: minima of |e| below this are searched
  double tol = 1e-12;       // rad: |e| of a root (beside a fold theta's last ulp moves e 1e-13)
  double iter_tol = 1e-15;  // rad: the Illinois target
  double unresolved = 1e-6;  // rad: |e| of a collapsed bracket, left to a polish on the arm
  double island = 0.05;     // a local minimum of a row's miss below this is searched
  int island_steps = 40;    // golden sections for an island: to 0.618^40 = 4e-9 of 2 steps
  double narrow = 1e-13;    // rad: a sign change narrower than this with e stepping by more
                            // than pi/2 is a jump (e wrapping through pi)
};

/// A root on branch b at theta; polish: theta alone cannot resolve it (its bracket collapsed
/// with |e| up to `unresolved`), so the caller's Newton on the whole arm must.
template <typename T> struct BranchRoot {
  int b;
  T theta;
  bool polish;
};

template <typename T, class Eval, int cap = 512> class BranchRoots {
 public:
  BranchRoots(const Eval& eval, const RootSearchOptions& o) : eval_(eval), o_(o) {}

  /// Brackets and dips of branch b's track th[0..J), e[0..J) (NaN: off the pose's reach);
  /// with ends, the track's ends between samples too.
  void scan(int b, const T* th, const T* e, int J, bool ends) {
    const auto fin = [&](int j) { return j >= 0 && j < J && std::isfinite(e[j]); };
    for (int j = 0; j + 1 < J; ++j)
      if (fin(j) && fin(j + 1) && e[j] * e[j + 1] <= T(0)) crossing(b, th[j], th[j + 1], e[j], e[j + 1]);
    for (int j = 0; j < J; ++j) {
      if (!fin(j) || !(std::abs(e[j]) < T(o_.dip))) continue;
      const bool prv = fin(j - 1), nxt = fin(j + 1);
      if (!prv && !nxt) continue;
      if (prv && !(e[j] * e[j - 1] > T(0) && std::abs(e[j]) <= std::abs(e[j - 1]))) continue;
      if (nxt && !(e[j] * e[j + 1] > T(0) && std::abs(e[j]) <= std::abs(e[j + 1]))) continue;
      const int jp = prv ? j - 1 : j, jn = nxt ? j + 1 : j;
      if (n_dips_ < cap) dips_[n_dips_++] = {b, th[jp], th[j], th[jn], e[jp], e[j], e[jn]};
    }
    if (!ends) return;
    for (int j = 0; j < J; ++j) {
      if (!fin(j)) continue;
      if (j + 1 < J && !fin(j + 1)) end(b, th[j], th[j + 1] - th[j], e[j]);
      if (j > 0 && !fin(j - 1)) end(b, th[j], th[j - 1] - th[j], e[j]);
    }
  }

  /// An island of branch b between a and c (neither reaches the pose): golden sections on the
  /// least-squares row's miss until a point reaches it, then the island's two ends followed
  /// from there.
  void island(int b, T a, T c) {
    const T g = T(0.6180339887498949);
    T lo = a, hi = c, found = std::numeric_limits<T>::quiet_NaN(), e_found = found;
    const auto f = [&](T x) {
      T e = T(0);
      const T m = eval_.miss(b, x, e);
      if (m == T(0)) found = x, e_found = e;
      return m;
    };
    T x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
    for (int r = 0; r < o_.island_steps && !std::isfinite(found); ++r) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
      }
    }
    if (!std::isfinite(found) || !std::isfinite(e_found)) return;
    end(b, found, c - found, e_found);
    end(b, found, a - found, e_found);
  }

  /// The dips searched, then every bracket refined: the roots into out (at most max), their
  /// number returned.
  int roots(BranchRoot<T>* out, int max) {
    for (int i = 0; i < n_dips_; ++i) dip(dips_[i]);
    int n = 0;
    for (int i = 0; i < n_roots_ && n < max; ++i) out[n++] = roots_[i];
    for (int i = 0; i < n_brackets_ && n < max; ++i)
      if (illinois(brackets_[i], out[n])) ++n;
    return n;
  }

  /// Whether a work list filled up (something may have been dropped).
  bool overflowed() const { return n_brackets_ >= cap || n_dips_ >= cap || n_roots_ >= cap; }

 private:
  struct Bracket { int b; T a, c, fa, fc; };
  struct Dip { int b; T a, m, c, ea, em, ec; };

  void bracket(const Bracket& x) { if (n_brackets_ < cap) brackets_[n_brackets_++] = x; }
  void root(const BranchRoot<T>& x) { if (n_roots_ < cap) roots_[n_roots_++] = x; }

  /// A sign change of e between a and c: a bracket where e steps by less than pi/2, else
  /// halved until each part does, or is too narrow to hold anything but a jump.
  void crossing(int b, T a, T c, T ea, T ec) {
    struct Part { T a, c, ea, ec; };
    std::array<Part, 48> stack;
    int n = 0;
    stack[n++] = {a, c, ea, ec};
    while (n > 0) {
      const Part x = stack[--n];
      if (std::abs(x.ea - x.ec) <= pi<T>() / T(2)) {
        bracket({b, x.a, x.c, x.ea, x.ec});
        continue;
      }
      const T m = T(0.5) * (x.a + x.c);
      if (!(std::abs(x.c - x.a) > T(o_.narrow)) || n + 2 > int(stack.size())) continue;
      const T em = eval_.at(b, m);
      if (!std::isfinite(em)) continue;
      if (x.ea * em <= T(0)) stack[n++] = {x.a, m, x.ea, em};
      if (em * x.ec <= T(0)) stack[n++] = {m, x.c, em, x.ec};
    }
  }

  /// The least s e over [a, c] (s the sign of e at the end nearer zero) by golden sections
  /// from m. A touch is a root; a dip through zero two brackets.
  void dip(const Dip& d) {
    const T s = std::abs(d.ea) < std::abs(d.ec) ? (d.ea < 0 ? T(-1) : T(1)) : (d.ec < 0 ? T(-1) : T(1));
    const T g = T(0.6180339887498949);
    const auto f = [&](T x) {
      const T e = eval_.at(d.b, x);
      return std::isfinite(e) ? s * e : std::numeric_limits<T>::infinity();
    };
    T lo = d.a, hi = d.c, x_best = d.m, f_best = s * d.em;
    T x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
    for (int r = 0; r < o_.dip_steps; ++r) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
      }
    }
    for (const auto& [x, fx] : {std::pair<T, T>{x1, f1}, std::pair<T, T>{x2, f2}})
      if (fx < f_best) f_best = fx, x_best = x;
    if (std::abs(f_best) <= T(o_.tol)) {
      root({d.b, x_best, false});
    } else if (f_best < -T(o_.tol)) {
      bracket({d.b, d.a, x_best, d.ea, s * f_best});
      bracket({d.b, x_best, d.c, s * f_best, d.ec});
    }
  }

  /// Where the branch from (start, e0) ends within step, by bisection (end_coarse steps, and
  /// to end_steps where e is within `dip` of zero there, so a root may lie next to the end);
  /// then the track from start to there resampled (end_samples + 1 points graded as
  /// (1 - u)^2 towards the end) and scanned.
  void end(int b, T start, T step, T e0) {
    T lo = start, hi = start + step, e_lo = e0;
    for (int r = 0; r < o_.end_steps; ++r) {
      if (r == o_.end_coarse && !(std::abs(e_lo) < T(o_.dip))) break;
      const T mid = T(0.5) * (lo + hi), e = eval_.at(b, mid);
      if (std::isfinite(e)) {
        lo = mid, e_lo = e;
      } else {
        hi = mid;
      }
    }
    if (lo == start) return;
    const int J = std::min(o_.end_samples, 63) + 1;
    std::array<T, 64> th, e;
    for (int j = 0; j < J; ++j) {
      const T u = T(1) - (T(1) - T(j) / T(J - 1)) * (T(1) - T(j) / T(J - 1));
      const int k = step > 0 ? j : J - 1 - j;  // in increasing theta
      th[k] = start + (lo - start) * u;
      e[k] = j == 0 ? e0 : j == J - 1 ? e_lo : eval_.at(b, th[k]);
    }
    scan(b, th.data(), e.data(), J, false);
  }

  /// A root of e in a bracket (fa fc <= 0) by the Illinois method.
  bool illinois(const Bracket& br, BranchRoot<T>& out) const {
    T a = br.a, c = br.c, fa = br.fa, fc = br.fc, ea = br.fa;
    const T tol = T(o_.iter_tol);
    for (int it = 0; it < o_.illinois_steps; ++it) {
      if (!(std::abs(ea) > tol) || !(std::abs(fc) > tol) || !(std::abs(c - a) > T(1e-15))) break;
      const T den = fc - fa;
      T x = den != T(0) ? c - fc * (c - a) / den : T(0.5) * (a + c);
      if (!((x - a) * (x - c) < T(0))) x = T(0.5) * (a + c);
      const T fx = eval_.at(br.b, x);
      if (!std::isfinite(fx)) return false;  // the track reached no solution
      if (fx * fc < T(0)) {
        a = c, fa = fc, ea = fc;
      } else {
        fa = T(0.5) * fa;  // Illinois: the kept end's value halved
      }
      c = x, fc = fx;
    }
    const bool use_c = std::abs(fc) <= std::abs(ea);
    const T f = use_c ? fc : ea;
    // Next to a fold e moves as the square root of theta's distance to it, and the last ulp
    // of theta can move it by more than tol: such a root, its bracket collapsed, is left to
    // the caller's polish on the arm (where the arm is not singular, Newton resolves it).
    const bool collapsed = !(std::abs(c - a) > T(4) * std::numeric_limits<T>::epsilon() * (T(1) + std::abs(c)));
    if (std::abs(f) <= T(o_.tol)) {
      out = {br.b, use_c ? c : a, false};
      return true;
    }
    if (collapsed && std::abs(f) <= T(o_.unresolved)) {
      out = {br.b, use_c ? c : a, true};
      return true;
    }
    return false;
  }

  const Eval& eval_;
  RootSearchOptions o_;
  std::array<Bracket, cap> brackets_;
  std::array<Dip, cap> dips_;
  std::array<BranchRoot<T>, cap> roots_;
  int n_brackets_ = 0, n_dips_ = 0, n_roots_ = 0;
};

}  // namespace geoik
