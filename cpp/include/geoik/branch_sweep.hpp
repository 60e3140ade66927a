/// The sweep behind a 7R arm's ik_closest: a branch's solutions sampled along the redundancy
/// parameter x (psi, or a held joint's angle), then the points where a search for the nearest
/// solution within the limits must start.
///
/// A sweep step apart, samples can hide what lies between: next to a fold (where two branches
/// meet and the row ends) and next to a singularity of the held arm the joints turn fast, and
/// a branch can come into the limits and leave them again between two samples. So an
/// interval whose ends differ in having a row, or whose joints turn by more than `tau`
/// between them, is bisected, to `depth` levels (a fold is then placed within a step over
/// 2^depth). Among the samples, coarse and fine, each branch's
///   minima  samples within the limits no farther from the seed than their neighbours;
///   dips    samples outside the limits no farther outside than their neighbours, where the
///           joints turn enough to a neighbour to reach into the limits (the violation at
///           most twice the largest turn): a window within the limits may lie between;
/// become candidates: the search brackets each between its neighbours.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geoik/brent.hpp"
#include "geoik/closest.hpp"
#include "geoik/types.hpp"

namespace geoik {

/// The bisection's defaults: a joint turn of 0.25 rad between neighbouring samples (three
/// sweep steps of 72 a turn) splits an interval, to 6 levels (a step over 64).
constexpr int sweep_depth = 6;
constexpr double sweep_turn = 0.25;

/// One branch at one x: its joints, whether they are an exact solution (row), and the
/// searches' value there (a distance within the limits, at least `outside` for an exact row
/// beyond them, inf for none).
template <typename T, int N> struct BranchSample {
  T x;
  VecN<T, N> q;
  bool row;
  T f;
};

/// Where a search starts: on branch b from x with value f, bracketed by [lo, hi]; a dip's
/// search stops once its violation exceeds slope times its bracket (inf: never).
template <typename T> struct SearchStart {
  T lo, hi, x, f, slope;
  int b;
};

/// The candidate the sample `here` makes between its neighbours `before` and `after` (either
/// may be null: an end of a range that is not a turn): false if neither a minimum nor a dip.
template <typename T, int N>
bool search_start(const BranchSample<T, N>* before, const BranchSample<T, N>& here,
                  const BranchSample<T, N>* after, int b, T outside, SearchStart<T>& s) {
  const T inf = std::numeric_limits<T>::infinity();
  if (!(here.f < inf) || (before && here.f > before->f) || (after && here.f > after->f)) return false;
  s = {before ? before->x : here.x, after ? after->x : here.x, here.x, here.f, inf, b};
  if (here.f < outside) return true;
  T turn = T(0);  // the largest joint turn to a neighbour with a row
  if (before && before->row) turn = std::max(turn, largest_turn<T, N>(here.q, before->q));
  if (after && after->row) turn = std::max(turn, largest_turn<T, N>(here.q, after->q));
  const T gap = std::max(here.x - s.lo, s.hi - here.x);
  s.slope = T(2) * turn / gap;
  return here.f - outside <= T(2) * turn;
}

/// The fine samples between a and z (exclusive, in order) into out, their count returned:
/// `eval(x, sample)` gives a sample at x; an interval bisected while its ends differ in
/// having a row or its joints turn by more than tau, to `depth` levels (out holds
/// 2^depth - 1). `turn`: largest_turn(a.q, z.q) if the caller has it (NaN: not).
template <typename T, int N, class Eval>
int subdivide(const BranchSample<T, N>& a, const BranchSample<T, N>& z, T tau, int depth, Eval& eval,
              BranchSample<T, N>* out, T turn = std::numeric_limits<T>::quiet_NaN()) {
  const bool split = a.row != z.row || (a.row && (turn == turn ? turn : largest_turn<T, N>(a.q, z.q)) > tau);
  if (depth <= 0 || !split) return 0;
  BranchSample<T, N> m;
  eval(T(0.5) * (a.x + z.x), m);
  const int left = subdivide(a, m, tau, depth - 1, eval, out);
  out[left] = m;
  return left + 1 + subdivide(m, z, tau, depth - 1, eval, out + left + 1);
}

/// Whether a dip's search (slope: its SearchStart's) can stop: its least violation so far,
/// search.fx - outside, exceeds what the joints' turn rate allows over the bracket left, so
/// no window lies in it.
template <typename T> bool dip_exhausted(const Brent<T>& search, T slope, T outside) {
  return search.fx >= outside && search.fx - outside > slope * (search.b - search.a);
}

/// Brent's searches from starts[0, n), W side by side (brent.hpp), each on its branch within
/// its bracket from its sample's value, to the tolerance tol (parabolas where `parabolic`),
/// at most `iterations` evaluations, a dip's search stopped once dip_exhausted.
/// eval(x, b, busy, f, g) values the W points x[l] on branches b[l] at once: f[l] the
/// search's value, g[l] the row's signed angle to the edge of the limits (limit_edge; NaN
/// where it has none) for the lanes with busy[l] (idle lanes hold a busy lane's point).
/// A lane whose search ends takes the next start, so that lanes idle only once the starts
/// run out (the minima's searches take 10 to 35 evaluations, the dips' about 5). least[i]:
/// where start i's search ended, if below outside (NaN: no window found).
template <int W, typename T, class Eval>
void search_lanes(const SearchStart<T>* starts, int n, T tol, bool parabolic, int iterations, T outside, Eval& eval,
                  T* least) {
  std::array<Brent<T>, W> search;
  std::array<int, W> taken, job;  // the lane's evaluations so far, and its start
  std::array<bool, W> busy{};
  alignas(64) std::array<T, W> x, f, g;
  std::array<int, W> b;
  int next = 0;
  for (;;) {
    int first_busy = -1;
    for (int l = 0; l < W; ++l) {
      while (busy[l] || next < n) {
        if (!busy[l]) {
          const SearchStart<T>& st = starts[job[l] = next++];
          b[l] = st.b, taken[l] = 0, busy[l] = true;
          search[l] = Brent<T>(st.lo, st.hi, st.x, st.f, tol, parabolic);
        }
        if (taken[l] < iterations && !dip_exhausted(search[l], starts[job[l]].slope, outside) &&
            search[l].propose(x[l]))
          break;
        busy[l] = false;
        least[job[l]] = search[l].fx < outside ? search[l].x : std::numeric_limits<T>::quiet_NaN();
      }
      if (busy[l] && first_busy < 0) first_busy = l;
    }
    if (first_busy < 0) return;
    for (int l = 0; l < W; ++l)
      if (!busy[l]) x[l] = x[first_busy], b[l] = b[first_busy];
    eval(x.data(), b.data(), busy.data(), f.data(), g.data());
    for (int l = 0; l < W; ++l)
      if (busy[l]) search[l].take(f[l], g[l]), ++taken[l];
  }
}

/// Fixed room for search starts; once full, a start replaces the worst if it is better.
template <typename T, int C> struct SearchStarts {
  std::array<SearchStart<T>, C> s;
  int n = 0;
  void add(const SearchStart<T>& x) {
    if (n < C) {
      s[n++] = x;
      return;
    }
    const auto worst = std::max_element(s.begin(), s.end(), [](const auto& u, const auto& v) { return u.f < v.f; });
    if (x.f < worst->f) *worst = x;
  }
  void keep_best(int m) {  // the m lowest f first, the rest dropped
    m = std::min(m, n);
    std::partial_sort(s.begin(), s.begin() + m, s.begin() + n, [](const auto& u, const auto& v) { return u.f < v.f; });
    n = m;
  }
};

/// Every search start of branch b along a sweep: coarse[0..K-1] at increasing x (cyclic:
/// x + period follows the last), the samples between neighbours from between(k, a, z, out)
/// (interval k from coarse[k] to the next, K - 1 the cyclic one from the last round to the
/// first, asked for first: those between a and z in order into out, room for 2^depth - 1,
/// their count returned), each sample tested against its neighbours in the refined order
/// (search_start); minima into `minima`, dips into `dips`.
template <int depth, typename T, int N, class Between, class Minima, class Dips>
void branch_starts_between(const BranchSample<T, N>* coarse, int K, bool cyclic, T period, T outside, int b,
                           Between& between, Minima& minima, Dips& dips) {
  using S = BranchSample<T, N>;
  // Two buffers for the intervals' samples, taken in turn: the last of one interval may
  // still be `before` while the next is filled. The samples are referred to, not copied.
  std::array<std::array<S, (1 << depth) - 1>, 2> fine;
  std::array<S, (1 << depth) - 1> wrap_fine, wrap_after;
  S last, first_after;
  const S *before = nullptr, *here = nullptr;
  int seen = 0;
  const auto consider = [&](const S* after) {  // here, between before and after
    SearchStart<T> start;
    if (search_start<T, N>(seen > 1 ? before : nullptr, *here, after, b, outside, start))
      (start.f < outside ? minima : dips).add(start);
  };
  const auto next = [&](const S& s) {  // s follows here
    if (seen > 1 || (seen == 1 && !cyclic)) consider(&s);  // (cyclic: here precedes coarse[0])
    before = here, here = &s, ++seen;
  };
  int n_wrap = 0;
  if (cyclic) {  // the interval from the last sample round to the first, which precedes it
    last = coarse[K - 1];
    last.x -= period;
    n_wrap = between(K - 1, last, coarse[0], wrap_fine.data());
    here = n_wrap > 0 ? &wrap_fine[n_wrap - 1] : &last;
    seen = 1;
  }
  for (int k = 0; k < K; ++k) {
    next(coarse[k]);
    if (k + 1 < K) {
      S* buf = fine[k & 1].data();
      const int n_fine = between(k, coarse[k], coarse[k + 1], buf);
      for (int i = 0; i < n_fine; ++i) next(buf[i]);
    }
  }
  if (cyclic) {
    for (int i = 0; i < n_wrap; ++i) {
      wrap_after[i] = wrap_fine[i];
      wrap_after[i].x += period;
      next(wrap_after[i]);
    }
    first_after = coarse[0];
    first_after.x += period;
    next(first_after);
  } else {
    consider(nullptr);  // the last sample, an end of the range
  }
}

/// branch_starts_between with each interval subdivided (subdivide, into `depth` levels;
/// eval as subdivide's). turns, if given: turns[k] = largest_turn from coarse[k] to
/// coarse[(k + 1) % K] where both are rows (a sweep computes them for every branch at once,
/// largest_turn_lanes).
template <int depth, typename T, int N, class Eval, class Minima, class Dips>
void branch_starts(const BranchSample<T, N>* coarse, int K, bool cyclic, T period, T tau, T outside, int b,
                   Eval& eval, Minima& minima, Dips& dips, const T* turns = nullptr) {
  const auto between = [&](int k, const BranchSample<T, N>& a, const BranchSample<T, N>& z, BranchSample<T, N>* out) {
    return subdivide<T, N>(a, z, tau, depth, eval, out, turns ? turns[k] : std::numeric_limits<T>::quiet_NaN());
  };
  branch_starts_between<depth>(coarse, K, cyclic, period, outside, b, between, minima, dips);
}

/// Each of M branches' turns from coarse sample k to the next, turns[K b + k] (c and cyclic
/// as FineSamples::fill takes them): largest_turn where both are rows, else NaN.
template <typename T, int N, int M, int K>
void sweep_turns(const std::array<BranchSample<T, N>, M * K>& c, bool cyclic, std::array<T, M * K>& turns) {
  for (int i = 0; i < M * K; ++i) {
    const int k = i % K;
    const BranchSample<T, N>&a = c[i], &z = c[k + 1 < K ? i + 1 : i - k];
    turns[i] = a.row && z.row && (cyclic || k + 1 < K) ? largest_turn<T, N>(a.q, z.q)
                                                       : std::numeric_limits<T>::quiet_NaN();
  }
}

/// Every fine sample branch_starts' subdivide will take on M branches' sweeps, found breadth
/// first (the same intervals split at the same midpoints), so that a level's are solved
/// together: on SIMD lanes, or every branch at a midpoint in one stack solve. Where all are
/// held (complete), branch_starts_between takes them in order (between); else branch_starts
/// asks for them in its own (find), and solves one the room did not hold alone.
template <typename T, int N, int M, int Cap> struct FineSamples {
  std::array<BranchSample<T, N>, Cap> s;
  std::array<std::array<short, Cap>, M> of;  // each branch's, in s
  std::array<int, M> n_of{};
  int n = 0;
  bool complete = true;  // false: the room ran out before the last level's splits

  /// branch_starts_between's `between` for branch b from these samples (complete: the
  /// same samples in the same order as subdivide would take), each handed to taken(s) as
  /// it is given out, in that order.
  template <class Taken> struct Between {
    const FineSamples& f;
    Taken& taken;
    std::array<const BranchSample<T, N>*, Cap> sorted;  // branch b's, by x
    int n_sorted, next = 0;
    Between(const FineSamples& fine, int b, Taken& t) : f(fine), taken(t), n_sorted(fine.n_of[b]) {
      for (int i = 0; i < n_sorted; ++i) sorted[i] = &f.s[f.of[b][i]];
      std::sort(sorted.begin(), sorted.begin() + n_sorted, [](auto u, auto v) { return u->x < v->x; });
    }
    int operator()(int, const BranchSample<T, N>&, const BranchSample<T, N>& z, BranchSample<T, N>* out) {
      int m = 0;  // (intervals come in increasing x, the cyclic one first: one pass)
      for (; next < n_sorted && sorted[next]->x < z.x; ++next) taken(out[m++] = *sorted[next]);
      return m;
    }
  };
  template <class Taken> Between<Taken> between(int b, Taken& taken) const { return Between<Taken>(*this, b, taken); }

  /// Branch b's sample at x, or null.
  const BranchSample<T, N>* find(int b, T x) const {
    for (int i = 0; i < n_of[b]; ++i)
      if (s[of[b][i]].x == x) return &s[of[b][i]];
    return nullptr;
  }

  /// Fills the samples from c[K b + k], branch b's coarse sample k of K (cyclic: the last's
  /// interval runs to the first, a period on), split as subdivide splits (tau, depth levels;
  /// turns as sweep_turns gives them); solve(n, b, x, out) gives branch b[i]'s sample at x[i]
  /// into out[i], i < n, a level at a time.
  template <int K, class Solve>
  void fill(const std::array<BranchSample<T, N>, M * K>& c, const std::array<T, M * K>& turns, bool cyclic,
            T period, T tau, int depth, Solve& solve) {
    using S = BranchSample<T, N>;
    struct Part {
      int b, t;  // t: the interval's index in turns (-1: not a coarse interval)
      const S *a, *z;
    };
    const T nan = std::numeric_limits<T>::quiet_NaN();
    std::array<Part, M * K + 2 * Cap> part, split;  // (the top level's M K, then at most 2 Cap)
    std::array<S, M> wrap_last;  // the last sample a period back, before the first
    std::array<int, Cap> b_of;
    std::array<T, Cap> x_of;
    int n_part = 0;
    for (int b = 0; b < M; ++b) {  // the top level: every interval of every branch
      for (int k = 0; k + 1 < K; ++k) part[n_part++] = {b, K * b + k, &c[K * b + k], &c[K * b + k + 1]};
      if (cyclic) {
        wrap_last[b] = c[K * b + K - 1];
        wrap_last[b].x -= period;
        part[n_part++] = {b, K * b + K - 1, &wrap_last[b], &c[K * b]};
      }
    }
    for (int level = 0; level < depth; ++level) {
      int n_split = 0;
      for (int i = 0; i < n_part; ++i) {
        const Part& q = part[i];
        const T turn = !(q.a->row && q.z->row) ? nan : q.t >= 0 ? turns[q.t] : largest_turn<T, N>(q.a->q, q.z->q);
        if (q.a->row != q.z->row || turn > tau) split[n_split++] = q;
      }
      const int m = std::min(n_split, Cap - n);
      complete = complete && m == n_split;
      if (m == 0) break;
      for (int i = 0; i < m; ++i) b_of[i] = split[i].b, x_of[i] = T(0.5) * (split[i].a->x + split[i].z->x);
      solve(m, b_of.data(), x_of.data(), s.data() + n);
      n_part = 0;
      for (int i = 0; i < m; ++i) {
        const S* mid = &s[n + i];
        of[split[i].b][n_of[split[i].b]++] = short(n + i);
        part[n_part++] = {split[i].b, -1, split[i].a, mid};
        part[n_part++] = {split[i].b, -1, mid, split[i].z};
      }
      n += m;
    }
  }
};

}  // namespace geoik
