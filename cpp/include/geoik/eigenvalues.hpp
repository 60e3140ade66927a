/// Every eigenvalue of a small real matrix of fixed size, complex pairs included: Householder
/// reduction to upper Hessenberg form, then Francis' implicit double-shift QR iteration
/// (Golub and Van Loan, Matrix Computations, 4th ed., Algorithms 7.4.2 and 7.5.2). Only the
/// eigenvalues are wanted, so each QR sweep updates the unreduced diagonal block alone, not
/// the whole Schur form as Eigen's RealSchur does, in plain loops over a fixed array (the
/// general 6R solver's timing program compiled in 92 s of CPU with it, 136 s with Eigen's
/// EigenSolver and FullPivLU). No heap.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include "geoik/householder.hpp"

namespace geoik {

namespace detail {

/// a <- P a on rows r0..r0+len-1, columns c0..c1; then a <- a P on those columns, rows
/// i0..i1 (P = I - beta w w^T, w's first len entries).
template <typename T, int N, int K>
void reflect(T (&a)[N][N], const T (&w)[K], T beta, int r0, int c0, int c1, int i0, int i1,
             int len = K) {
  for (int j = c0; j <= c1; ++j) {
    T f = T(0);
    for (int i = 0; i < len; ++i) f += w[i] * a[r0 + i][j];
    f *= beta;
    for (int i = 0; i < len; ++i) a[r0 + i][j] -= f * w[i];
  }
  for (int i = i0; i <= i1; ++i) {
    T f = T(0);
    for (int j = 0; j < len; ++j) f += a[i][r0 + j] * w[j];
    f *= beta;
    for (int j = 0; j < len; ++j) a[i][r0 + j] -= f * w[j];
  }
}

/// The eigenvalues of [[a, b], [c, d]], the real ones without cancellation.
template <typename T>
void eigenvalues_2x2(T a, T b, T c, T d, std::complex<T>& l1, std::complex<T>& l2) {
  const T p = T(0.5) * (a - d), disc = p * p + b * c;
  if (disc >= T(0)) {
    const T z = p + std::copysign(std::sqrt(disc), p);  // d + z is the eigenvalue away from d
    l1 = d + z;
    l2 = z != T(0) ? d - b * c / z : d;
  } else {
    const T im = std::sqrt(-disc);
    l1 = std::complex<T>(d + p, im);
    l2 = std::complex<T>(d + p, -im);
  }
}

}  // namespace detail

/// The N eigenvalues of the real matrix A (any order; a complex pair as two adjacent
/// entries). A is read through A(i, j) (an Eigen matrix, or anything so indexed). Returns
/// false if the QR iteration did not converge within 40 N sweeps (eigenvalues then unset).
template <int N, typename T, typename Matrix>
bool eigenvalues(const Matrix& A, std::array<std::complex<T>, N>& lambda) {
  using std::abs;
  T a[N][N];
  T norm = T(0);  // Frobenius norm, the scale of the negligible
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) a[i][j] = A(i, j), norm += a[i][j] * a[i][j];
  norm = std::sqrt(norm);
  if (!std::isfinite(norm)) return false;
  // Hessenberg form: the reflector of column k's entries below the subdiagonal, both sides.
  for (int k = 0; k + 2 < N; ++k) {
    T x[N - 1], w[N - 1], beta = T(0);
    const int m = N - 1 - k;  // entries k+1..N-1
    for (int i = 0; i < N - 1; ++i) x[i] = i < m ? a[k + 1 + i][k] : T(0);
    if (!detail::reflector(x, w, beta)) continue;
    detail::reflect(a, w, beta, k + 1, k, N - 1, 0, N - 1, m);  // rows, then columns k+1..N-1
    for (int i = k + 2; i < N; ++i) a[i][k] = T(0);
  }
  const T eps = std::numeric_limits<T>::epsilon();
  const T tiny = std::max(norm * eps * eps, std::numeric_limits<T>::min());
  int hi = N - 1, iter = 0, sweeps = 0;
  while (hi >= 0) {
    // lo: where the unreduced block ending at hi starts (a negligible subdiagonal entry,
    // relative to its two diagonal neighbours, is set to zero and splits the matrix).
    int lo = hi;
    for (; lo > 0; --lo) {
      const T s = abs(a[lo - 1][lo - 1]) + abs(a[lo][lo]);
      if (abs(a[lo][lo - 1]) <= std::max(eps * s, tiny)) {
        a[lo][lo - 1] = T(0);
        break;
      }
    }
    if (lo == hi) {  // a 1x1 block: a real eigenvalue
      lambda[hi] = a[hi][hi];
      hi -= 1, iter = 0;
      continue;
    }
    if (lo == hi - 1) {  // a 2x2 block: a real or a complex pair
      detail::eigenvalues_2x2(a[lo][lo], a[lo][hi], a[hi][lo], a[hi][hi], lambda[lo], lambda[hi]);
      hi -= 2, iter = 0;
      continue;
    }
    if (++sweeps > 40 * N) return false;
    // The double shift: the trailing 2x2 block's eigenvalues, through their sum s and product
    // t; at the 10th and 20th sweep without a split, Wilkinson's exceptional shift breaks a
    // cycle.
    ++iter;
    T s, t;
    if (iter == 10 || iter == 20) {
      const T e = abs(a[hi][hi - 1]) + abs(a[hi - 1][hi - 2]);
      s = T(1.5) * e, t = e * e;
    } else {
      s = a[hi - 1][hi - 1] + a[hi][hi];
      t = a[hi - 1][hi - 1] * a[hi][hi] - a[hi - 1][hi] * a[hi][hi - 1];
    }
    // The first column of (H - s1 I)(H - s2 I) = H^2 - s H + t I: three entries.
    T x[3] = {a[lo][lo] * a[lo][lo] + a[lo][lo + 1] * a[lo + 1][lo] - s * a[lo][lo] + t,
              a[lo + 1][lo] * (a[lo][lo] + a[lo + 1][lo + 1] - s),
              a[lo + 1][lo] * a[lo + 2][lo + 1]};
    // Chase the bulge down the block: a reflector on rows and columns k..k+2 each step.
    for (int k = lo; k + 2 <= hi; ++k) {
      T w[3], beta = T(0);
      if (detail::reflector(x, w, beta)) {
        detail::reflect(a, w, beta, k, std::max(lo, k - 1), hi, lo, std::min(k + 3, hi));
        if (k > lo) a[k + 1][k - 1] = a[k + 2][k - 1] = T(0);
      }
      x[0] = a[k + 1][k];
      x[1] = a[k + 2][k];
      if (k + 3 <= hi) x[2] = a[k + 3][k];
    }
    T y[2] = {x[0], x[1]}, w[2], beta = T(0);  // the last step: rows and columns hi-1, hi
    if (detail::reflector(y, w, beta)) {
      detail::reflect(a, w, beta, hi - 1, hi - 2, hi, lo, hi);
      a[hi][hi - 2] = T(0);
    }
  }
  return true;
}

}  // namespace geoik
