/// Poses in, solutions out, for solvers written once over a lane type: one pose (a scalar
/// lane, P = T), or a stack of poses W at a time (a SIMD packet). Every family's solve runs
/// through these drivers, so one pose alone, a pose in a stack and a pose in a stack's tail
/// go through the same operations and give the same bits.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#include "geoik/lane_math.hpp"
#include "geoik/solution_set.hpp"
#include "geoik/types.hpp"

namespace geoik {
namespace lanes {

/// M solutions of N joints per lane, with their least-squares flags (masks).
template <typename T, typename P, int M, int N> struct SolutionsOut {
  Pack<T, P> q[M][N];
  Pack<T, P> ls[M];
};

/// Mask of the lanes whose pose is finite: x - x is 0 exactly where x is finite.
template <typename T, typename P> Pack<T, P> finite(const PoseIn<T, P>& X) {
  Pack<T, P> sum = (X.p.x - X.p.x) + (X.p.y - X.p.y) + (X.p.z - X.p.z);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) sum = sum + (X.R[r][c] - X.R[r][c]);
  const Pack<T, P> zero = Pack<T, P>::all(T(0));
  return less_equal(sum, zero) & less_equal(zero, sum);  // false for NaN
}

/// Entry k of rows i0 .. i0 + m of a stack (row i at base[stride i + k]) on W lanes, the
/// lanes past m padded with row i0 + m - 1: a stack's last pass is solved as the others.
template <typename T>
Pack<T> gather(const T* base, int stride, int k, std::ptrdiff_t i0, int m) {
  using SIMD = Pack<T>;
  if (m == SIMD::size)  // a full pass: one strided load (W scalar stores and a packet load
                        // of them stall on store forwarding)
    return {stride == 1 ? Eigen::internal::ploadu<typename SIMD::Packet>(base + i0 + k)
                        : Eigen::internal::pgather<T, typename SIMD::Packet>(base + stride * i0 + k, stride)};
  alignas(64) std::array<T, SIMD::size> lane;
  for (int j = 0; j < SIMD::size; ++j) lane[j] = base[stride * (i0 + std::min(j, m - 1)) + k];
  return SIMD::load(lane.data());
}

/// Rows i0 .. i0 + m of a stack of rows of K entries (row i at base + K i), entry k of each
/// on W lanes in x[k], padded as gather pads. A full pass loads W entries of each row at a
/// time and transposes them in registers, where K allows; gathers the rest (a gather of each
/// entry was 7% of a UR stack's solve on AVX-512).
template <int K, typename T> void gather_rows(const T* base, std::ptrdiff_t i0, int m, Pack<T> (&x)[K]) {
  using SIMD = Pack<T>;
  using P = typename SIMD::Packet;
  constexpr int W = SIMD::size;
  int k0 = 0;
  if constexpr (W > 1 && W <= K) {
    if (m == W)
      for (; k0 + W <= K; k0 += W) {
        Eigen::internal::PacketBlock<P, W> block;
        for (int j = 0; j < W; ++j) block.packet[j] = Eigen::internal::ploadu<P>(base + K * (i0 + j) + k0);
        Eigen::internal::ptranspose(block);
        for (int i = 0; i < W; ++i) x[k0 + i] = {block.packet[i]};
      }
  }
  for (int k = k0; k < K; ++k) x[k] = gather(base, K, k, i0, m);
}

/// Poses i0 .. i0 + m of a stack (R (n, 3, 3) row-major, p (n, 3)) on W lanes, padded so.
template <typename T> PoseIn<T> gather_poses(const T* R, const T* p, std::ptrdiff_t i0, int m) {
  Pack<T> r[9], t[3];
  gather_rows(R, i0, m, r);
  gather_rows(p, i0, m, t);
  PoseIn<T> X;
  for (int k = 0; k < 9; ++k) X.R[k / 3][k % 3] = r[k];
  X.p = {t[0], t[1], t[2]};
  return X;
}

/// The rows of a pass's first m lanes to a stack: lane j's M solutions (M N entries, in
/// the order solution, joint) at Q + M N j, their flags at is_ls + M j; a lane whose pose
/// is not finite (ok false) gets NaN rows, flagged. A full pass goes out W entries of every
/// lane at a time, by W x W transposes in registers (entry by entry it was a fifth of a UR
/// stack's solve); the rest entry by entry.
template <typename T, typename P, int M, int N>
void put_rows(const SolutionsOut<T, P, M, N>& out, Pack<T, P> ok, int m, T* Q, bool* is_ls) {
  using Pk = Pack<T, P>;
  constexpr int W = Pk::size, K = M * N;
  const Pk nan = Pk::all(std::numeric_limits<T>::quiet_NaN());
  std::array<Pk, K> v;
  for (int s = 0; s < M; ++s)
    for (int k = 0; k < N; ++k) v[N * s + k] = select(ok, out.q[s][k], nan);
  int done = 0;
  if constexpr (W > 1) {
    if (m == W)
      for (; done + W <= K; done += W) {
        Eigen::internal::PacketBlock<P, W> block;
        for (int i = 0; i < W; ++i) block.packet[i] = v[done + i].v;
        Eigen::internal::ptranspose(block);
        for (int j = 0; j < W; ++j) Eigen::internal::pstoreu(Q + K * j + done, block.packet[j]);
      }
  }
  for (int e = done; e < K; ++e) {
    alignas(64) std::array<T, W> lane;
    v[e].store(lane.data());
    for (int j = 0; j < m; ++j) Q[K * j + e] = lane[j];
  }
  // A row is flagged where its pose is not finite or its flag is not 0 (the flags as bits:
  // read back lane by lane from memory they cost a twentieth of a UR stack's solve).
  const Pk zero = Pk::all(T(0)), one = Pk::all(T(1));
  unsigned exact[M];
  for (int s = 0; s < M; ++s) exact[s] = mask_bits(less_equal(abs(select(ok, out.ls[s], one)), zero));
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  if constexpr (W <= 8 && M <= 8) {
    // Byte s of `flagged` holds solution s's flags, bit j lane j's: lane j's M bools are
    // bit j of its first M bytes, written at once.
    std::uint64_t flagged = 0;
    for (int s = 0; s < M; ++s) flagged |= std::uint64_t(~exact[s] & 0xffu) << (8 * s);
    for (int j = 0; j < m; ++j) {
      const std::uint64_t bools = (flagged >> j) & 0x0101010101010101ull;
      std::memcpy(is_ls + M * j, &bools, M);
    }
    return;
  }
#endif
  for (int s = 0; s < M; ++s)
    for (int j = 0; j < m; ++j) is_ls[M * j + s] = !((exact[s] >> j) & 1u);
}

/// Solves one pose (R_0T row-major (3, 3), p_0T (3,)) or n poses (R (n, 3, 3), p (n, 3),
/// NumPy's C order) with a family solver: Q (n, rows, N) and is_ls (n, rows), rows = M for
/// every solution (branch < 0) or 1 for solution `branch` alone. A pose with a non-finite
/// entry gets NaN rows flagged least-squares. The last pass of a stack is padded with copies
/// of its last pose, so the tail is solved as every other pose is. No heap allocation.
template <typename Solver, typename T>
void solve_poses(const Solver& solver, std::ptrdiff_t n, const T* R, const T* p, int branch,
                 T* Q, bool* is_ls) {
  using SIMD = Pack<T>;
  constexpr int W = SIMD::size;
  constexpr int M = Solver::max_solutions, N = Solver::dof;
  for (std::ptrdiff_t i0 = 0; i0 < n; i0 += W) {
    const int m = int(std::min<std::ptrdiff_t>(W, n - i0));
    const PoseIn<T> X = gather_poses(R, p, i0, m);
    const SIMD ok = finite(X);
    if (branch < 0) {
      SolutionsOut<T, typename SIMD::Packet, M, N> out;
      solver.solve_lanes(X, out);
      put_rows(out, ok, m, Q + i0 * M * N, is_ls + i0 * M);
    } else {
      SolutionsOut<T, typename SIMD::Packet, 1, N> out;
      solver.solve_branch_lanes(X, SIMD::all(T(branch)), out);
      put_rows(out, ok, m, Q + i0 * N, is_ls + i0);
    }
  }
}

/// n poses, each with its own branch (R (n, 3, 3), p (n, 3), branch (n,) in [0, M)): the
/// one solution q (n, N) and its least-squares flag, W poses a pass on SIMD lanes, the last
/// pass padded with copies of its last pose. A search's points on several branches at once;
/// each row has the bits solve_poses gives it (a pose in a stack, one branch alone). A pose
/// with a non-finite entry gets a NaN row, flagged. No heap allocation.
template <typename Solver, typename T>
void solve_branches(const Solver& solver, std::ptrdiff_t n, const T* R, const T* p,
                    const int* branch, T* q, bool* is_ls) {
  using SIMD = Pack<T>;
  constexpr int W = SIMD::size, N = Solver::dof;
  for (std::ptrdiff_t i0 = 0; i0 < n; i0 += W) {
    const int m = int(std::min<std::ptrdiff_t>(W, n - i0));
    const PoseIn<T> X = gather_poses(R, p, i0, m);
    alignas(64) std::array<T, W> lane;
    for (int j = 0; j < W; ++j) lane[j] = T(branch[i0 + std::min(j, m - 1)]);
    SolutionsOut<T, typename SIMD::Packet, 1, N> out;
    solver.solve_branch_lanes(X, SIMD::load(lane.data()), out);
    put_rows(out, finite(X), m, q + i0 * N, is_ls + i0);
  }
}

/// Whether Solver's lanes each run one scalar chain on their own pose (Solver::scalar_chain,
/// as the three-parallel family's): such a solver gives one pose all its rows in one lane.
template <typename S, typename = void> struct scalar_chain : std::false_type {};
template <typename S>
struct scalar_chain<S, std::void_t<decltype(S::scalar_chain)>>
    : std::integral_constant<bool, S::scalar_chain> {};

/// One pose. Every solution: the family's branches side by side on SIMD lanes, one branch a
/// lane (solve_branch_lanes), W at a time; one branch alone: the narrowest SIMD packet (a
/// scalar lane without SIMD). Both run the
/// lane code a stack runs, so each solution has the bits it has inside a stack (the branch
/// chosen per lane picks the same roots the all-branch chain takes, from the same values).
/// A scalar-chain solver's every solution: solve_lanes on one scalar lane, one chain (its
/// branches on lanes would run the chain once for each pass of W branches).
template <typename Solver, typename T>
void solve_pose(const Solver& solver, const T* R, const T* p, int branch, T* Q, bool* is_ls) {
  using One = Pack<T, T>;
  if constexpr (scalar_chain<Solver>::value) {
    if (branch < 0) {
      constexpr int M = Solver::max_solutions, N = Solver::dof;
      PoseIn<T, T> X;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) X.R[r][c] = One{R[3 * r + c]};
      X.p = {One{p[0]}, One{p[1]}, One{p[2]}};
      const bool good = finite(X).v != T(0);
      SolutionsOut<T, T, M, N> out;
      solver.solve_lanes(X, out);
      for (int s = 0; s < M; ++s) {
        for (int k = 0; k < N; ++k)
          Q[N * s + k] = good ? out.q[s][k].v : std::numeric_limits<T>::quiet_NaN();
        is_ls[s] = !good || out.ls[s].v != T(0);
      }
      return;
    }
  }
  // Every branch: 256-bit packets (4 doubles, 8 floats), two passes for the UR's 8. In a
  // tight C++ loop one 512-bit pass is faster (350 against 390 ns), but a one-pose call
  // from Python finds the 512-bit units cold: 1,136 ns a call against 759 with 256 bits.
  using SIMD = Pack<T, typename Eigen::internal::find_best_packet<T, 32 / sizeof(T)>::type>;
  constexpr int M = Solver::max_solutions, N = Solver::dof, W = SIMD::size;
  PoseIn<T, T> X;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) X.R[r][c] = One{R[3 * r + c]};
  X.p = {One{p[0]}, One{p[1]}, One{p[2]}};
  const bool good = finite(X).v != T(0);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  if (branch >= 0 || W == 1) {
    // One branch: the narrowest SIMD packet (its masks are native, where a scalar lane's are
    // emulated), the pose in every lane; a scalar lane where there is no SIMD.
    using Narrow = Pack<T, typename Eigen::internal::find_best_packet<T, 1>::type>;
    using Lane = std::conditional_t<(Narrow::size > 1), Narrow, One>;
    constexpr int L = Lane::size;
    PoseIn<T, typename Lane::Packet> Xl;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Xl.R[r][c] = Lane::all(R[3 * r + c]);
    Xl.p = {Lane::all(p[0]), Lane::all(p[1]), Lane::all(p[2])};
    for (int b = branch < 0 ? 0 : branch; b < (branch < 0 ? M : branch + 1); ++b) {
      SolutionsOut<T, typename Lane::Packet, 1, N> out;
      solver.solve_branch_lanes(Xl, Lane::all(T(b)), out);
      alignas(64) std::array<T, L> v;
      const int row = branch < 0 ? b : 0;
      for (int k = 0; k < N; ++k) out.q[0][k].store(v.data()), Q[N * row + k] = good ? v[0] : nan;
      out.ls[0].store(v.data());
      is_ls[row] = !good || v[0] != T(0);
    }
    return;
  }
  PoseIn<T, typename SIMD::Packet> Xs;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Xs.R[r][c] = SIMD::all(R[3 * r + c]);
  Xs.p = {SIMD::all(p[0]), SIMD::all(p[1]), SIMD::all(p[2])};
  for (int first = 0; first < M; first += W) {
    alignas(64) std::array<T, W> b;
    for (int l = 0; l < W; ++l) b[l] = T(std::min(first + l, M - 1));
    SolutionsOut<T, typename SIMD::Packet, 1, N> out;
    solver.solve_branch_lanes(Xs, SIMD::load(b.data()), out);
    alignas(64) std::array<std::array<T, W>, N> q;
    alignas(64) std::array<T, W> ls;
    for (int k = 0; k < N; ++k) out.q[0][k].store(q[k].data());
    out.ls[0].store(ls.data());
    for (int l = 0; l < W && first + l < M; ++l) {
      for (int k = 0; k < N; ++k) Q[N * (first + l) + k] = good ? q[k][l] : nan;
      is_ls[first + l] = !good || ls[l] != T(0);
    }
  }
}

/// The calls every family solver offers on top of its lane code (Derived has max_solutions,
/// dof, solve_lanes and solve_branch_lanes): all solutions of one pose, one branch of one
/// pose, and stacks. Inherited by each solver (CRTP), so each family writes only its chain.
template <typename Derived, typename T, int M, int N> class PoseCalls {
 public:
  using Q = Eigen::Matrix<T, N, 1>;

  /// Every solution of one pose, in the family's branch order.
  SolutionSet<Q, M> solve(const Mat3<T>& R_0T, const Vec3<T>& p_0T) const {
    const Eigen::Matrix<T, 3, 3, Eigen::RowMajor> R = R_0T;
    std::array<T, M * N> q;
    std::array<bool, M> is_ls;
    solve_pose(self(), R.data(), p_0T.data(), -1, q.data(), is_ls.data());
    SolutionSet<Q, M> out;
    for (int b = 0; b < M; ++b) out.push_back(Eigen::Map<const Q>(q.data() + N * b), is_ls[b]);
    return out;
  }

  /// Solution `branch` (in [0, M)) alone, as solve()[branch] gives it, with its
  /// least-squares flag: only that branch's subproblems are solved.
  std::pair<Q, bool> solve_branch(const Mat3<T>& R_0T, const Vec3<T>& p_0T, int branch) const {
    const Eigen::Matrix<T, 3, 3, Eigen::RowMajor> R = R_0T;
    Q q;
    bool is_ls;
    solve_pose(self(), R.data(), p_0T.data(), branch, q.data(), &is_ls);
    return {q, is_ls};
  }

  /// n poses, R (n, 3, 3) row-major and p (n, 3): Q (n, M, N) and is_ls (n, M), or for a
  /// branch in [0, M) that solution alone, Q (n, N) and is_ls (n,).
  void solve(std::ptrdiff_t n, const T* R, const T* p, T* Q_out, bool* is_ls,
             int branch = -1) const {
    solve_poses(self(), n, R, p, branch, Q_out, is_ls);
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

}  // namespace lanes
}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
