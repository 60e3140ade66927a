/// Householder reflectors, and the QR factorisation with column pivoting they give on a small
/// matrix of fixed size, A P = Q R (Businger and Golub; Golub and Van Loan, Matrix
/// Computations, 4th ed., Algorithm 5.4.1): its rank read off R's diagonal, Q^T applied to a
/// vector, the least-squares solve. Plain loops over fixed arrays, for the reason lu.hpp
/// gives. No heap.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace geoik {

namespace detail {

/// The Householder reflector P = I - beta w w^T with P x = -sigma e_0 (sigma = +-|x|, the sign
/// of x_0, so that w_0 = x_0 + sigma does not cancel). Returns false for x = 0 (P = I).
template <typename T, int K> bool reflector(const T (&x)[K], T (&w)[K], T& beta) {
  T scale = T(0);
  for (int i = 0; i < K; ++i) scale = std::max(scale, std::abs(x[i]));
  if (scale == T(0)) return false;
  T norm2 = T(0);
  for (int i = 0; i < K; ++i) w[i] = x[i] / scale, norm2 += w[i] * w[i];
  const T sigma = std::copysign(std::sqrt(norm2), w[0]);
  w[0] += sigma;
  beta = T(1) / (sigma * w[0]);  // w^T w = 2 sigma w_0
  return true;
}

}  // namespace detail

/// A P = Q R of an M x N matrix, M >= N. Q = H_0 H_1 ... H_(N-1), H_k = I - beta_k w_k w_k^T
/// acting on rows k..M-1, chosen at step k for the column of largest norm left (rows k..M-1),
/// so that |R(0, 0)| >= |R(1, 1)| >= ... and a small last diagonal entry says the rank is
/// short. Column k of A P is column col[k] of A.
template <typename T, int M, int N> struct PivotedQR {
  static_assert(M >= N, "PivotedQR: more columns than rows");
  T r[M][N];    // R on and above the diagonal, zero below
  T w[N][M];    // w_k: its entries 0..M-k-1 act on rows k..M-1, the rest are zero
  T beta[N];    // zero: H_k = I (the column left was zero)
  int col[N];

  /// A read through A(i, j) (an Eigen matrix, or anything so indexed).
  template <typename Matrix> explicit PivotedQR(const Matrix& A) {
    for (int i = 0; i < M; ++i)
      for (int j = 0; j < N; ++j) r[i][j] = A(i, j);
    for (int j = 0; j < N; ++j) col[j] = j;
    for (int k = 0; k < N; ++k) {
      // The pivot: the largest norm of a column's rows k..M-1, recomputed (no downdating to
      // lose digits to).
      int p = k;
      T big = T(-1);
      for (int j = k; j < N; ++j) {
        T s = T(0);
        for (int i = k; i < M; ++i) s += r[i][j] * r[i][j];
        if (s > big) big = s, p = j;
      }
      if (p != k) {
        for (int i = 0; i < M; ++i) std::swap(r[i][k], r[i][p]);
        std::swap(col[k], col[p]);
      }
      T x[M];
      for (int i = 0; i < M; ++i) x[i] = k + i < M ? r[k + i][k] : T(0);
      beta[k] = T(0);
      if (!detail::reflector(x, w[k], beta[k])) {
        for (int i = 0; i < M; ++i) w[k][i] = T(0);
        continue;
      }
      for (int j = k; j < N; ++j) {
        T f = T(0);
        for (int i = 0; k + i < M; ++i) f += w[k][i] * r[k + i][j];
        f *= beta[k];
        for (int i = 0; k + i < M; ++i) r[k + i][j] -= f * w[k][i];
      }
      for (int i = k + 1; i < M; ++i) r[i][k] = T(0);
    }
  }

  /// x <- Q^T x = H_(N-1) ... H_0 x, x indexed x[i] (M entries).
  template <typename Vector> void apply_qt(Vector&& x) const {
    for (int k = 0; k < N; ++k) {
      T f = T(0);
      for (int i = 0; k + i < M; ++i) f += w[k][i] * x[k + i];
      f *= beta[k];
      for (int i = 0; k + i < M; ++i) x[k + i] -= f * w[k][i];
    }
  }

  /// The least-squares solution x of A x = b, A of full column rank: R z = (Q^T b)'s first
  /// N entries by back substitution, x = P z.
  template <typename In, typename Out> void solve(const In& b, Out&& x) const {
    T y[M];
    for (int i = 0; i < M; ++i) y[i] = b[i];
    apply_qt(y);
    for (int i = N - 1; i >= 0; --i) {
      T acc = y[i];
      for (int j = i + 1; j < N; ++j) acc -= r[i][j] * y[j];
      y[i] = acc / r[i][i];
    }
    for (int i = 0; i < N; ++i) x[col[i]] = y[i];
  }
};

}  // namespace geoik
