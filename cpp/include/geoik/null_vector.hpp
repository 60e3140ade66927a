/// The null vector of a (numerically) singular square matrix of fixed size: Gaussian
/// elimination with complete pivoting takes each pivot as the largest entry left, so the last
/// pivot is the one the singularity makes small, and the one before it says whether the null
/// space has a second dimension. No heap.
#pragma once

#include <cmath>
#include <utility>

namespace geoik {

/// A = P^-1 U Q^-1 (L dropped): u the upper triangle, col[i] the column of A at position i.
template <typename T, int N> struct FullPivot {
  T u[N][N];
  int col[N];

  /// Pivot k of U.
  T pivot(int k) const { return u[k][k]; }

  /// The vector x = Q w with the first `rank` rows of U w zero, w's entry j (>= rank) one and
  /// its other entries past rank zero: back substitution through the first `rank` pivots (a
  /// zero pivot gives a zero entry). The defaults give the null vector of a rank N - 1 matrix;
  /// rank N - 2 and j = N - 1, N - 2 a basis of a two-dimensional null space.
  void null_vector(T (&x)[N], int rank = N - 1, int j = N - 1) const {
    T w[N];
    for (int i = rank; i < N; ++i) w[i] = T(i == j);
    for (int i = rank - 1; i >= 0; --i) {
      T acc = T(0);
      for (int k = i + 1; k < N; ++k) acc += u[i][k] * w[k];
      w[i] = u[i][i] != T(0) ? -acc / u[i][i] : T(0);
    }
    for (int i = 0; i < N; ++i) x[col[i]] = w[i];
  }
};

/// Complete pivoting of A (read through A(i, j)): each step takes the largest remaining entry.
template <int N, typename T, typename Matrix> FullPivot<T, N> full_pivot(const Matrix& A) {
  using std::abs;
  FullPivot<T, N> f;
  auto& u = f.u;
  for (int i = 0; i < N; ++i) {
    f.col[i] = i;
    for (int j = 0; j < N; ++j) u[i][j] = A(i, j);
  }
  for (int k = 0; k < N; ++k) {
    int pi = k, pj = k;
    T big = T(-1);
    for (int i = k; i < N; ++i)
      for (int j = k; j < N; ++j)
        if (abs(u[i][j]) > big) big = abs(u[i][j]), pi = i, pj = j;
    if (pi != k)
      for (int j = 0; j < N; ++j) std::swap(u[k][j], u[pi][j]);
    if (pj != k) {
      for (int i = 0; i < N; ++i) std::swap(u[i][k], u[i][pj]);
      std::swap(f.col[k], f.col[pj]);
    }
    if (big == T(0)) break;  // the rest is zero
    for (int i = k + 1; i < N; ++i) {
      const T m = u[i][k] / u[k][k];
      for (int j = k + 1; j < N; ++j) u[i][j] -= m * u[k][j];
      u[i][k] = T(0);
    }
  }
  return f;
}

}  // namespace geoik
