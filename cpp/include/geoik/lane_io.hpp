/// Poses in, solutions out, for solvers written once over a lane type: one pose (a scalar
/// lane, P = T), or a stack of poses W at a time (a SIMD packet). Every family's solve runs
/// through these drivers, so one pose alone, a pose in a stack and a pose in a stack's tail
/// go through the same operations and give the same bits.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

#include "geoik/lane_math.hpp"

namespace geoik {
namespace lanes {

/// A tool pose per lane: R_0T by rows, p_0T.
template <typename T, typename P = typename Pack<T>::Packet> struct PoseIn {
  Pack<T, P> R[3][3];
  V3<T, P> p;
};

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
  const int rows = branch < 0 ? M : 1;
  for (std::ptrdiff_t i0 = 0; i0 < n; i0 += W) {
    const int m = int(std::min<std::ptrdiff_t>(W, n - i0));
    alignas(64) std::array<T, W> lane;
    const auto gather = [&](const T* base, int stride, int k) {
      for (int j = 0; j < W; ++j) lane[j] = base[stride * (i0 + std::min(j, m - 1)) + k];
      return SIMD::load(lane.data());
    };
    PoseIn<T> X;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) X.R[r][c] = gather(R, 9, 3 * r + c);
    X.p = {gather(p, 3, 0), gather(p, 3, 1), gather(p, 3, 2)};
    alignas(64) std::array<T, W> ok;
    finite(X).store(ok.data());
    alignas(64) std::array<std::array<T, W>, M * N> q;
    alignas(64) std::array<std::array<T, W>, M> ls;
    if (branch < 0) {
      SolutionsOut<T, typename SIMD::Packet, M, N> out;
      solver.solve_lanes(X, out);
      for (int s = 0; s < M; ++s) {
        for (int k = 0; k < N; ++k) out.q[s][k].store(q[N * s + k].data());
        out.ls[s].store(ls[s].data());
      }
    } else {
      SolutionsOut<T, typename SIMD::Packet, 1, N> out;
      solver.solve_branch_lanes(X, SIMD::all(T(branch)), out);
      for (int k = 0; k < N; ++k) out.q[0][k].store(q[k].data());
      out.ls[0].store(ls[0].data());
    }
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (int j = 0; j < m; ++j) {
      const bool good = ok[j] != T(0);
      for (int s = 0; s < rows; ++s) {
        T* row = Q + (rows * (i0 + j) + s) * N;
        for (int k = 0; k < N; ++k) row[k] = good ? q[N * s + k][j] : nan;
        is_ls[rows * (i0 + j) + s] = !good || ls[s][j] != T(0);  // a mask lane: NaN or 0
      }
    }
  }
}

/// One pose on a scalar lane: the same operations as the pose inside a stack.
template <typename Solver, typename T>
void solve_pose(const Solver& solver, const T* R, const T* p, int branch, T* Q, bool* is_ls) {
  using One = Pack<T, T>;
  constexpr int M = Solver::max_solutions, N = Solver::dof;
  PoseIn<T, T> X;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) X.R[r][c] = One{R[3 * r + c]};
  X.p = {One{p[0]}, One{p[1]}, One{p[2]}};
  const bool good = finite(X).v != T(0);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const auto put = [&](int s, const One* q, One ls) {
    for (int k = 0; k < N; ++k) Q[N * s + k] = good ? q[k].v : nan;
    is_ls[s] = !good || ls.v != T(0);
  };
  if (branch < 0) {
    SolutionsOut<T, T, M, N> out;
    solver.solve_lanes(X, out);
    for (int s = 0; s < M; ++s) put(s, out.q[s], out.ls[s]);
  } else {
    SolutionsOut<T, T, 1, N> out;
    solver.solve_branch_lanes(X, One{T(branch)}, out);
    put(0, out.q[0], out.ls[0]);
  }
}

}  // namespace lanes
}  // namespace geoik
