/// Gaussian elimination with partial pivoting on a small square matrix of fixed size,
/// P A = L U (Golub and Van Loan, Matrix Computations, 4th ed., Algorithm 3.4.1): its solves
/// and its reciprocal condition number in the 1-norm. Plain loops over a fixed array: Eigen's
/// PartialPivLU is the same algorithm, but each fixed size of it instantiates its blocked
/// kernels and its condition estimator, seconds of compile time apiece. Measured here, the
/// general 6R solver (Eigen's LU 12x12 and 6x6, and its pivoted QR 14x8, against these):
/// 36 against 8 CPU-s of template instantiation, 51 against 19 s for its benchmark's -O3
/// compile; 3% fewer instructions a solve (callgrind, 200 poses of 4 random arms). No heap.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace geoik {

template <typename T, int N> struct PivotedLU {
  T lu[N][N];    // U on and above the diagonal, L's multipliers below (L's diagonal is one)
  int perm[N];   // row i of P A is row perm[i] of A
  T norm1;       // ||A||_1, the largest column sum
  bool singular; // a pivot is zero (solve then gives inf or NaN)

  PivotedLU() = default;
  /// A read through A(i, j) (an Eigen matrix, or anything so indexed).
  template <typename Matrix> explicit PivotedLU(const Matrix& A) { compute(A); }

  template <typename Matrix> void compute(const Matrix& A) {
    using std::abs;
    norm1 = T(0);
    for (int j = 0; j < N; ++j) {
      T s = T(0);
      for (int i = 0; i < N; ++i) lu[i][j] = A(i, j), s += abs(lu[i][j]);
      norm1 = std::max(norm1, s);
    }
    singular = false;
    for (int i = 0; i < N; ++i) perm[i] = i;
    for (int k = 0; k < N; ++k) {
      int p = k;
      for (int i = k + 1; i < N; ++i)
        if (abs(lu[i][k]) > abs(lu[p][k])) p = i;
      if (p != k) {
        for (int j = 0; j < N; ++j) std::swap(lu[k][j], lu[p][j]);
        std::swap(perm[k], perm[p]);
      }
      if (lu[k][k] == T(0)) {  // the column is zero below the diagonal already
        singular = true;
        continue;
      }
      for (int i = k + 1; i < N; ++i) {
        const T m = lu[i][k] /= lu[k][k];
        for (int j = k + 1; j < N; ++j) lu[i][j] -= m * lu[k][j];
      }
    }
  }

  /// x = A^-1 b; b and x indexed b[i] (an Eigen vector or column, a plain array), x may be b.
  template <typename In, typename Out> void solve(const In& b, Out&& x) const {
    T y[N];
    for (int i = 0; i < N; ++i) {  // L y = P b
      T acc = b[perm[i]];
      for (int k = 0; k < i; ++k) acc -= lu[i][k] * y[k];
      y[i] = acc;
    }
    for (int i = N - 1; i >= 0; --i) {  // U x = y
      T acc = y[i];
      for (int k = i + 1; k < N; ++k) acc -= lu[i][k] * y[k];
      y[i] = acc / lu[i][i];
    }
    for (int i = 0; i < N; ++i) x[i] = y[i];
  }

  /// 1 / (||A||_1 ||A^-1||_1), exactly: A^-1 a column at a time (N solves; LAPACK and Eigen
  /// estimate ||A^-1||_1 instead, which at these sizes saves little). Zero if A is singular.
  T rcond() const {
    using std::abs;
    if (singular || !(norm1 > T(0))) return T(0);
    T inv_norm1 = T(0);
    for (int j = 0; j < N; ++j) {
      T e[N], x[N];
      for (int i = 0; i < N; ++i) e[i] = T(i == j);
      solve(e, x);
      T s = T(0);
      for (int i = 0; i < N; ++i) s += abs(x[i]);
      inv_norm1 = std::max(inv_norm1, s);
    }
    return std::isfinite(inv_norm1) ? T(1) / (norm1 * inv_norm1) : T(0);
  }
};

}  // namespace geoik
