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
/// then each bracket is refined by the Illinois method. The ends, dips and brackets are
/// searched side by side: each round takes one point of every search still running, in one
/// call that can put them on SIMD lanes, the same steps each search takes alone. Eval gives
/// the branches:
///   T at(int b, T theta)            e_b(theta), NaN where branch b does not reach the pose;
///   void at_batch(const int* b, const T* theta, int n, T* e)
///                                   e_b[i](theta[i]) for i < n, each as at() gives it;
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

  /// The ends followed, the dips searched, then every bracket refined: the roots into out
  /// (at most max), their number returned.
  int roots(BranchRoot<T>* out, int max) {
    ends();
    crossings();
    dips();
    int n = 0;
    for (int i = 0; i < n_roots_ && n < max; ++i) out[n++] = roots_[i];
    return n + illinois(out + n, max - n);
  }

  /// Whether a work list filled up (something may have been dropped).
  bool overflowed() const {
    return n_brackets_ >= cap || n_dips_ >= cap || n_roots_ >= cap || n_ends_ >= cap || n_parts_ >= cap;
  }

 private:
  struct Bracket { int b; T a, c, fa, fc; };
  struct Dip { int b; T a, m, c, ea, em, ec; };
  struct End { int b; T start, step, e0; };  // the branch from (start, e0) ends within step
  struct Part { int b; T a, c, ea, ec; };     // a sign change of e_b between a and c

  void bracket(const Bracket& x) { if (n_brackets_ < cap) brackets_[n_brackets_++] = x; }
  void root(const BranchRoot<T>& x) { if (n_roots_ < cap) roots_[n_roots_++] = x; }
  void end(int b, T start, T step, T e0) { if (n_ends_ < cap) ends_[n_ends_++] = {b, start, step, e0}; }

  /// A sign change of e between a and c, for crossings().
  void crossing(int b, T a, T c, T ea, T ec) { if (n_parts_ < cap) parts_[n_parts_++] = {b, a, c, ea, ec}; }

  /// Each sign change a bracket where e steps by less than pi/2, else halved until each part
  /// does, or is too narrow to hold anything but a jump (e wrapping through pi): every
  /// part's midpoint in one call a round.
  void crossings() {
    std::array<Part, cap> next;
    std::array<T, cap> x, ex;
    std::array<int, cap> bs;
    while (n_parts_ > 0) {
      int m = 0;
      for (int i = 0; i < n_parts_; ++i) {
        const Part& s = parts_[i];
        if (std::abs(s.ea - s.ec) <= pi<T>() / T(2)) {
          bracket({s.b, s.a, s.c, s.ea, s.ec});
        } else if (std::abs(s.c - s.a) > T(o_.narrow)) {
          parts_[m] = s, bs[m] = s.b, x[m++] = T(0.5) * (s.a + s.c);
        }
      }
      eval_.at_batch(bs.data(), x.data(), m, ex.data());
      int n = 0;
      for (int i = 0; i < m; ++i) {
        const Part& s = parts_[i];
        const T em = ex[i];
        if (!std::isfinite(em)) continue;
        if (s.ea * em <= T(0) && n < cap) next[n++] = {s.b, s.a, x[i], s.ea, em};
        if (em * s.ec <= T(0) && n < cap) next[n++] = {s.b, x[i], s.c, em, s.ec};
      }
      std::copy(next.begin(), next.begin() + n, parts_.begin());
      n_parts_ = n;
    }
  }

  /// Where each branch ends within its step, by bisection (end_coarse steps, and to
  /// end_steps where e is within `dip` of zero there, so a root may lie next to the end);
  /// then each track from its start to there resampled (end_samples + 1 points graded as
  /// (1 - u)^2 towards the end) and scanned. The ends side by side, `group` at a time.
  void ends() {
    constexpr int group = 64;
    const int J = std::min(o_.end_samples, 63) + 1;
    for (int g0 = 0; g0 < n_ends_; g0 += group) {
      const int n = std::min(group, n_ends_ - g0);
      std::array<T, group> lo, hi, e_lo, x, ex;
      std::array<int, group> bs, at;
      std::array<bool, group> fine;  // bisected on to end_steps
      for (int i = 0; i < n; ++i) {
        const End& d = ends_[g0 + i];
        lo[i] = d.start, hi[i] = d.start + d.step, e_lo[i] = d.e0, fine[i] = true;
      }
      for (int r = 0; r < o_.end_steps; ++r) {
        int m = 0;
        for (int i = 0; i < n; ++i) {
          if (r == o_.end_coarse) fine[i] = std::abs(e_lo[i]) < T(o_.dip);
          if (fine[i]) at[m] = i, bs[m] = ends_[g0 + i].b, x[m++] = T(0.5) * (lo[i] + hi[i]);
        }
        if (m == 0) break;
        eval_.at_batch(bs.data(), x.data(), m, ex.data());
        for (int k = 0; k < m; ++k) {
          const int i = at[k];
          if (std::isfinite(ex[k])) {
            lo[i] = x[k], e_lo[i] = ex[k];
          } else {
            hi[i] = x[k];
          }
        }
      }
      // The tracks' inner points (u = 1 - (1 - j / (J - 1))^2), as many tracks' as fit in
      // one call at a time; each track then scanned.
      constexpr int room = 1024;
      std::array<T, room> th_in, e_in;
      std::array<int, room> b_in;
      for (int first = 0, last = 0; first < n; first = last) {
        int m = 0;
        for (; last < n; ++last) {
          const End& d = ends_[g0 + last];
          if (lo[last] == d.start) continue;
          if (m + J - 2 > room) break;
          for (int j = 1; j + 1 < J; ++j) {
            const T u = T(1) - (T(1) - T(j) / T(J - 1)) * (T(1) - T(j) / T(J - 1));
            th_in[m] = d.start + (lo[last] - d.start) * u, b_in[m++] = d.b;
          }
        }
        eval_.at_batch(b_in.data(), th_in.data(), m, e_in.data());
        m = 0;
        for (int i = first; i < last; ++i) {
          const End& d = ends_[g0 + i];
          if (lo[i] == d.start) continue;
          std::array<T, 64> th, e;
          for (int j = 0; j < J; ++j) {
            const int k = d.step > 0 ? j : J - 1 - j;  // in increasing theta
            if (j == 0) {
              th[k] = d.start, e[k] = d.e0;
            } else if (j == J - 1) {
              th[k] = lo[i], e[k] = e_lo[i];
            } else {
              th[k] = th_in[m], e[k] = e_in[m], ++m;
            }
          }
          scan(d.b, th.data(), e.data(), J, false);
        }
      }
    }
  }

  /// Each dip's least s e over [a, c] (s the sign of e at the end nearer zero) by golden
  /// sections from m, the dips side by side. A touch is a root; a dip through zero two
  /// brackets.
  void dips() {
    const T g = T(0.6180339887498949);
    for (int g0 = 0; g0 < n_dips_; g0 += 64) {
      const int n = std::min(64, n_dips_ - g0);
      std::array<T, 64> s, lo, hi, x1, x2, f1, f2, x, fx;
      std::array<int, 64> bs;
      std::array<bool, 64> left;  // this round's point is x1 (else x2)
      const auto f = [&](int i, T e) { return std::isfinite(e) ? s[i] * e : std::numeric_limits<T>::infinity(); };
      for (int i = 0; i < n; ++i) {
        const Dip& d = dips_[g0 + i];
        s[i] = std::abs(d.ea) < std::abs(d.ec) ? (d.ea < 0 ? T(-1) : T(1)) : (d.ec < 0 ? T(-1) : T(1));
        lo[i] = d.a, hi[i] = d.c, bs[i] = d.b;
        x1[i] = hi[i] - g * (hi[i] - lo[i]), x2[i] = lo[i] + g * (hi[i] - lo[i]);
      }
      eval_.at_batch(bs.data(), x1.data(), n, fx.data());
      for (int i = 0; i < n; ++i) f1[i] = f(i, fx[i]);
      eval_.at_batch(bs.data(), x2.data(), n, fx.data());
      for (int i = 0; i < n; ++i) f2[i] = f(i, fx[i]);
      for (int r = 0; r < o_.dip_steps; ++r) {
        for (int i = 0; i < n; ++i) {
          left[i] = f1[i] < f2[i];
          if (left[i]) {
            hi[i] = x2[i], x2[i] = x1[i], f2[i] = f1[i], x[i] = x1[i] = hi[i] - g * (hi[i] - lo[i]);
          } else {
            lo[i] = x1[i], x1[i] = x2[i], f1[i] = f2[i], x[i] = x2[i] = lo[i] + g * (hi[i] - lo[i]);
          }
        }
        eval_.at_batch(bs.data(), x.data(), n, fx.data());
        for (int i = 0; i < n; ++i) (left[i] ? f1[i] : f2[i]) = f(i, fx[i]);
      }
      for (int i = 0; i < n; ++i) {
        const Dip& d = dips_[g0 + i];
        T x_best = d.m, f_best = s[i] * d.em;
        if (f1[i] < f_best) f_best = f1[i], x_best = x1[i];
        if (f2[i] < f_best) f_best = f2[i], x_best = x2[i];
        if (std::abs(f_best) <= T(o_.tol)) {
          root({d.b, x_best, false});
        } else if (f_best < -T(o_.tol)) {
          bracket({d.b, d.a, x_best, d.ea, s[i] * f_best});
          bracket({d.b, x_best, d.c, s[i] * f_best, d.ec});
        }
      }
    }
  }

  /// A root of e in each bracket (fa fc <= 0) by the Illinois method, the brackets side by
  /// side: the roots into out (at most max), their number returned.
  int illinois(BranchRoot<T>* out, int max) {
    const T tol = T(o_.iter_tol);
    int found = 0;
    for (int g0 = 0; g0 < n_brackets_; g0 += 64) {
      const int n = std::min(64, n_brackets_ - g0);
      std::array<T, 64> a, c, fa, fc, ea, x, fx;
      std::array<int, 64> bs, at;
      std::array<bool, 64> done, failed;
      for (int i = 0; i < n; ++i) {
        const Bracket& br = brackets_[g0 + i];
        a[i] = br.a, c[i] = br.c, fa[i] = br.fa, fc[i] = br.fc, ea[i] = br.fa;
        done[i] = failed[i] = false;
      }
      for (int it = 0; it < o_.illinois_steps; ++it) {
        int m = 0;
        for (int i = 0; i < n; ++i) {
          if (done[i]) continue;
          if (!(std::abs(ea[i]) > tol) || !(std::abs(fc[i]) > tol) || !(std::abs(c[i] - a[i]) > T(1e-15))) {
            done[i] = true;
            continue;
          }
          const T den = fc[i] - fa[i];
          T xi = den != T(0) ? c[i] - fc[i] * (c[i] - a[i]) / den : T(0.5) * (a[i] + c[i]);
          if (!((xi - a[i]) * (xi - c[i]) < T(0))) xi = T(0.5) * (a[i] + c[i]);
          at[m] = i, bs[m] = brackets_[g0 + i].b, x[m++] = xi;
        }
        if (m == 0) break;
        eval_.at_batch(bs.data(), x.data(), m, fx.data());
        for (int k = 0; k < m; ++k) {
          const int i = at[k];
          if (!std::isfinite(fx[k])) {  // the track reached no solution
            done[i] = failed[i] = true;
            continue;
          }
          if (fx[k] * fc[i] < T(0)) {
            a[i] = c[i], fa[i] = fc[i], ea[i] = fc[i];
          } else {
            fa[i] = T(0.5) * fa[i];  // Illinois: the kept end's value halved
          }
          c[i] = x[k], fc[i] = fx[k];
        }
      }
      for (int i = 0; i < n && found < max; ++i) {
        if (failed[i]) continue;
        const bool use_c = std::abs(fc[i]) <= std::abs(ea[i]);
        const T f = use_c ? fc[i] : ea[i];
        // Next to a fold e moves as the square root of theta's distance to it, and the last
        // ulp of theta can move it by more than tol: such a root, its bracket collapsed, is
        // left to the caller's polish on the arm (where the arm is not singular, Newton
        // resolves it).
        const bool collapsed = !(std::abs(c[i] - a[i]) > T(4) * std::numeric_limits<T>::epsilon() * (T(1) + std::abs(c[i])));
        const int b = brackets_[g0 + i].b;
        if (std::abs(f) <= T(o_.tol)) {
          out[found++] = {b, use_c ? c[i] : a[i], false};
        } else if (collapsed && std::abs(f) <= T(o_.unresolved)) {
          out[found++] = {b, use_c ? c[i] : a[i], true};
        }
      }
    }
    return found;
  }

  const Eval& eval_;
  RootSearchOptions o_;
  std::array<Bracket, cap> brackets_;
  std::array<Dip, cap> dips_;
  std::array<BranchRoot<T>, cap> roots_;
  std::array<End, cap> ends_;
  std::array<Part, cap> parts_;
  int n_brackets_ = 0, n_dips_ = 0, n_roots_ = 0, n_ends_ = 0, n_parts_ = 0;
};

}  // namespace geoik
