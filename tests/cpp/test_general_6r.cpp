// geoik_test_general_6r: the general 6R solver (general_6r.hpp) in double: its eigenvalues
// and null vectors on matrices whose answers are known, random arms, the 16-solution arm of
// tests/test_general_6r.py, no heap, a UR arm by the loop formulation.
// Its float twin is test_general_6r_float.cpp (each instantiation of the 24x24 eigenproblem
// is minutes of compile time: two files build on two cores).
#include <geoik/general_6r.hpp>

#include <cstdlib>

#include "check.hpp"
#include "general_6r_check.hpp"

namespace geoik {
namespace {

using Mat24 = Eigen::Matrix<double, 24, 24>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

/// The largest distance from an eigenvalue of `want` to the nearest of `got`, each once.
template <int N>
double eigen_gap(std::array<std::complex<double>, N> want, std::array<std::complex<double>, N> got) {
  double worst = 0;
  for (int i = 0; i < N; ++i) {
    int k = 0;
    for (int j = 1; j < N; ++j)
      if (std::abs(got[j] - want[i]) < std::abs(got[k] - want[i])) k = j;
    worst = std::max(worst, std::abs(got[k] - want[i]));
    got[k] = std::complex<double>(1e300, 0);  // matched
  }
  return worst;
}

/// eigenvalues<24>: A = S D S^-1 with D of real entries and 2x2 blocks [[a, b], [-b, a]]
/// (eigenvalues a +- ib), S = L U with unit triangular factors (S^-1 by two triangular
/// solves); the 24th roots of unity (a cyclic shift, on which the plain double shift stalls
/// and the exceptional one is needed); the zero matrix. No heap.
void test_eigenvalues() {
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  double worst = 0;
  bool converged = true;
  for (int t = 0; t < 200; ++t) {
    Mat24 L = Mat24::Identity(), U = Mat24::Identity(), D = Mat24::Zero();
    for (int i = 0; i < 24; ++i)
      for (int j = 0; j < i; ++j) L(i, j) = 0.3 * N(rng), U(j, i) = 0.3 * N(rng);
    std::array<std::complex<double>, 24> want, got;
    const int n_real = t % 25;  // 0 to 24 real eigenvalues, the rest in pairs
    int i = 0;
    for (; i < n_real; ++i) want[i] = D(i, i) = N(rng);
    for (; i + 1 < 24; i += 2) {
      const double a = N(rng), b = N(rng);
      D(i, i) = D(i + 1, i + 1) = a, D(i, i + 1) = b, D(i + 1, i) = -b;
      want[i] = {a, b}, want[i + 1] = {a, -b};
    }
    for (; i < 24; ++i) want[i] = D(i, i) = N(rng);
    const Mat24 S = L * U;
    const Mat24 S_inv = U.triangularView<Eigen::UnitUpper>().solve(
        L.triangularView<Eigen::UnitLower>().solve(Mat24::Identity()));
    const Mat24 A = S * D * S_inv;
    Eigen::internal::set_is_malloc_allowed(false);
    converged = converged && eigenvalues<24>(A, got);
    Eigen::internal::set_is_malloc_allowed(true);
    worst = std::max(worst, eigen_gap<24>(want, got) / A.norm());
  }
  CHECK(converged, "QR iteration converged on every matrix");
  CHECK(worst < 1e-10, "eigenvalues within %g of the matrix norm", worst);
  Mat24 C = Mat24::Zero();
  std::array<std::complex<double>, 24> roots, got;
  for (int i = 0; i < 24; ++i) {
    C((i + 1) % 24, i) = 1;
    roots[i] = std::polar(1.0, 2 * 3.141592653589793 * i / 24);
  }
  CHECK(eigenvalues<24>(C, got) && eigen_gap<24>(roots, got) < 1e-12, "24th roots of unity");
  roots.fill(0.0);
  CHECK(eigenvalues<24>(Mat24::Zero(), got) && eigen_gap<24>(roots, got) == 0, "zero matrix");
}

/// full_pivot<12>: the null vector of a rank-11 matrix (A x = 0 to rounding, the 11th pivot
/// not small) and, for a rank-10 matrix, the 11th pivot small and both basis vectors of its
/// null space null.
void test_null_vector() {
  std::mt19937 rng(13);
  std::normal_distribution<double> N(0.0, 1.0);
  double worst = 0, worst_10 = 0, rank_11 = 1e300, rank_10 = 0;
  for (int t = 0; t < 200; ++t) {
    Mat12 A;
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) A(i, j) = N(rng);
    const int k = t % 12, m = (t + 1) % 12;  // columns made combinations of the others
    A.col(k) = A.col((t + 3) % 12) * N(rng) + A.col((t + 5) % 12) * N(rng);  // rank 11
    FullPivot<double, 12> f = full_pivot<12, double>(A);
    double x[12];
    f.null_vector(x);
    const Eigen::Matrix<double, 12, 1> v = Eigen::Map<Eigen::Matrix<double, 12, 1>>(x);
    worst = std::max(worst, (A * v).norm() / (A.norm() * v.norm()));
    rank_11 = std::min(rank_11, std::abs(f.pivot(10) / f.pivot(0)));
    A.col(m) = A.col((t + 7) % 12) * N(rng) + A.col((t + 9) % 12) * N(rng);  // rank 10
    f = full_pivot<12, double>(A);
    rank_10 = std::max(rank_10, std::abs(f.pivot(10) / f.pivot(0)));
    for (int j = 10; j < 12; ++j) {  // a basis of the two-dimensional null space
      f.null_vector(x, 10, j);
      const Eigen::Matrix<double, 12, 1> n = Eigen::Map<Eigen::Matrix<double, 12, 1>>(x);
      worst_10 = std::max(worst_10, (A * n).norm() / (A.norm() * n.norm()));
    }
  }
  CHECK(worst < 1e-14, "|A x| / (|A| |x|) = %g", worst);
  CHECK(worst_10 < 1e-14, "rank 10: |A n| / (|A| |n|) = %g", worst_10);
  CHECK(rank_11 > 1e-6 && rank_10 < 1e-14, "pivot 11 over pivot 1: rank 11 >= %g, rank 10 <= %g",
        rank_11, rank_10);
}

/// PivotedLU<12>: A x = b solved to rounding on random matrices; rcond exactly 1 / (||A||_1
/// ||A^-1||_1) on matrices whose inverse is known: a diagonal one (min |d| / max |d|), and the
/// upper bidiagonal one with 1 and -1 (its inverse the upper triangle of ones: 1 / (2 N)), its
/// rows shuffled (a row swap keeps both 1-norms, and makes the elimination pivot); a singular
/// one flagged, rcond zero.
void test_lu() {
  std::mt19937 rng(19);
  std::normal_distribution<double> N(0.0, 1.0);
  double worst = 0;
  for (int t = 0; t < 200; ++t) {
    Mat12 A;
    Eigen::Matrix<double, 12, 1> x, b, got;
    for (int i = 0; i < 12; ++i) {
      x[i] = N(rng);
      for (int j = 0; j < 12; ++j) A(i, j) = N(rng);
    }
    b = A * x;
    Eigen::internal::set_is_malloc_allowed(false);
    const PivotedLU<double, 12> lu(A);
    lu.solve(b, got);
    Eigen::internal::set_is_malloc_allowed(true);
    // |x - got| <= cond eps |x|, up to a modest factor
    worst = std::max(worst, lu.rcond() * (got - x).norm() / x.norm());
  }
  CHECK(worst < 1e-14, "rcond |x - A^-1 b| / |x| = %g", worst);
  Mat12 D = Mat12::Zero();
  for (int i = 0; i < 12; ++i) D(i, i) = (i % 2 ? -1.0 : 1.0) * std::pow(2.0, i - 4);
  const double rc_d = PivotedLU<double, 12>(D).rcond();
  CHECK(rc_d == std::pow(2.0, -11), "diagonal: rcond %.17g, want 2^-11", rc_d);
  Mat12 B = Mat12::Identity();
  for (int i = 0; i + 1 < 12; ++i) B(i, i + 1) = -1;
  std::array<int, 12> rows;
  for (int i = 0; i < 12; ++i) rows[i] = i;
  std::shuffle(rows.begin(), rows.end(), rng);
  Mat12 PB;
  for (int i = 0; i < 12; ++i) PB.row(i) = B.row(rows[i]);
  const double rc_b = PivotedLU<double, 12>(PB).rcond();
  CHECK(std::abs(rc_b * 24 - 1) < 1e-15, "bidiagonal, rows shuffled: rcond %.17g, want 1/24", rc_b);
  Mat12 S = PB;
  S.row(5) = S.row(2) + S.row(7);
  S.row(9) = S.row(2);
  const PivotedLU<double, 12> singular(S);
  CHECK(singular.rcond() < 1e-15, "a singular matrix: rcond %g", singular.rcond());
}

/// PivotedQR<14, 8>: Q^T A P is R (upper triangular, |R(k, k)| not increasing) to rounding;
/// the least-squares solution meets the normal equations A^T (A x - b) = 0; a column that is
/// a combination of two others leaves R(7, 7) at rounding level.
void test_pivoted_qr() {
  std::mt19937 rng(23);
  std::normal_distribution<double> N(0.0, 1.0);
  double worst_r = 0, worst_normal = 0, rank_7 = 0;
  bool ordered = true;
  for (int t = 0; t < 200; ++t) {
    Eigen::Matrix<double, 14, 8> A;
    Eigen::Matrix<double, 14, 1> b;
    for (int i = 0; i < 14; ++i) {
      b[i] = N(rng);
      for (int j = 0; j < 8; ++j) A(i, j) = N(rng) * std::pow(10.0, j % 3);
    }
    Eigen::internal::set_is_malloc_allowed(false);
    const PivotedQR<double, 14, 8> qr(A);
    double x[8];
    qr.solve(b, x);
    Eigen::internal::set_is_malloc_allowed(true);
    for (int k = 0; k < 8; ++k) {
      Eigen::Matrix<double, 14, 1> c = A.col(qr.col[k]);
      qr.apply_qt(c);
      for (int i = 0; i < 14; ++i)
        worst_r = std::max(worst_r, std::abs(c[i] - (i <= k ? qr.r[i][k] : 0.0)) / A.norm());
      ordered = ordered && (k == 0 || std::abs(qr.r[k][k]) <= std::abs(qr.r[k - 1][k - 1]));
    }
    const Eigen::Matrix<double, 8, 1> xv = Eigen::Map<Eigen::Matrix<double, 8, 1>>(x);
    worst_normal = std::max(worst_normal, (A.transpose() * (A * xv - b)).norm() /
                                              (A.norm() * A.norm() * xv.norm() + A.norm() * b.norm()));
    A.col(t % 8) = A.col((t + 3) % 8) * N(rng) - A.col((t + 5) % 8) * N(rng);
    const PivotedQR<double, 14, 8> deficient(A);
    rank_7 = std::max(rank_7, std::abs(deficient.r[7][7] / deficient.r[0][0]));
  }
  CHECK(worst_r < 1e-15, "Q^T A P - R: %g of |A|", worst_r);
  CHECK(ordered, "|R(k, k)| not increasing");
  CHECK(worst_normal < 1e-15, "normal equations: %g", worst_normal);
  CHECK(rank_7 < 1e-14, "rank 7: |R(7, 7) / R(0, 0)| = %g", rank_7);
}

/// monomial_members: two solutions' monomial vectors (x4^i x5^j) from a random basis of their
/// span, each recovered to rounding (the sine of its angle to the nearest member: 4e-10 at
/// worst, where two solutions are close); every third pair shares x4 and every third x5, as a
/// spherical wrist's flip shares q3 (rank-one tables alone fail those: sine 0.996).
void test_monomial_members() {
  std::mt19937 rng(17);
  std::normal_distribution<double> N(0.0, 1.0);
  double worst = 0;
  int two = 0;
  for (int t = 0; t < 200; ++t) {
    double v[2][12], n1[12], n2[12], w[2][12];
    double x4[2] = {N(rng), N(rng)}, x5[2] = {N(rng), N(rng)};
    if (t % 3 == 1) x4[1] = x4[0];
    if (t % 3 == 2) x5[1] = x5[0];
    for (int s = 0; s < 2; ++s)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) v[s][3 * i + j] = std::pow(x4[s], i) * std::pow(x5[s], j);
    const double a = N(rng), b = N(rng), c = N(rng), d = N(rng);
    for (int i = 0; i < 12; ++i) {
      n1[i] = a * v[0][i] + b * v[1][i];
      n2[i] = c * v[0][i] + d * v[1][i];
    }
    const int m = general_6r_detail::monomial_members(n1, n2, w);
    two += m == 2;
    for (const auto& vs : v) {
      const Eigen::Map<const Eigen::Matrix<double, 12, 1>> x(vs);
      double sine = 1;
      for (int r = 0; r < m; ++r) {
        const Eigen::Matrix<double, 12, 1> y =
            Eigen::Map<const Eigen::Matrix<double, 12, 1>>(w[r]).normalized();
        sine = std::min(sine, (x - x.dot(y) * y).norm() / x.norm());
      }
      worst = std::max(worst, sine);
    }
  }
  CHECK(two == 200 && worst < 1e-8, "two members on %d of 200 spans; worst sine %g", two, worst);
}

void test_random_arms() {
  std::mt19937 rng(5);
  int found = 0, n = 300;
  double worst = 0;
  for (int t = 0; t < n; ++t) {
    const Kinematics<double> kin = random_arm<double>(rng);
    const Vec6<double> q = random_q<double>(rng);
    const Pose<double> X = fwdkin(kin, q);
    const General6R<double> solver(kin);
    const General6RSolutions<double> s = solver.solve(X.R, X.p);
    found += contains(s, q, 1e-7);
    CHECK(!s.degenerate && s.count <= 16 && s.count % 2 == 0, "count %d", s.count);
    for (int i = 0; i < s.count; ++i)
      worst = std::max(worst, pose_error(fwdkin(kin, s.q[i]), X) / solver.size());
  }
  CHECK(found == n, "generating q found %d of %d", found, n);
  CHECK(worst < 1e-12, "worst pose error %g of the arm's size", worst);
}

void test_sixteen() {
  Kinematics<double> kin;
  kin.H << -0.2159, 0.4459, -0.0159, 0.5545, -0.8988, -0.4632, 0.7439, -0.5257, -0.2922,
      0.4044, -0.3618, 0.8358, -0.6324, -0.7244, 0.9562, 0.7273, 0.2476, -0.2947;
  kin.H.colwise().normalize();
  kin.P << 0.2845, -0.3981, 1.4092, 0.6257, -0.6858, 0.1698, -0.1881, 0.6283, 0.1759, 0.3019,
      0.3548, 0.6914, -0.7511, -0.2471, -0.2621, -0.2657, -0.8157, 0.7428, -0.46, 0.411, -0.683;
  Vec6<double> q;
  q << 2.6923, -0.562, 0.0521, 1.9664, -0.8319, 3.0835;
  const Pose<double> X = fwdkin(kin, q);
  const General6R<double> solver(kin);
  Eigen::internal::set_is_malloc_allowed(false);
  const General6RSolutions<double> s = solver.solve(X.R, X.p);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(s.count == 16 && contains(s, q, 1e-7), "16-solution arm: %d", s.count);
}

/// A UR arm: pairs (1, 2) and (5, 6) both meet, so only the loop closed the other way is
/// usable; every solution of the UR closed form, and nothing else.
void test_ur_by_the_loop() {
  std::mt19937 rng(7);
  const Kinematics<double> kin = robots::ur5e<double>();
  const General6R<double> solver(kin);
  int same = 0, n = 100;
  for (int t = 0; t < n; ++t) {
    const Pose<double> X = fwdkin(kin, random_q<double>(rng));
    const General6RSolutions<double> s = solver.solve(X.R, X.p);
    const SolutionSet<Vec6<double>, 8> closed = ur_ik(kin, X.R, X.p);
    int distinct = 0;
    bool all_found = true;
    for (int b = 0; b < 8; ++b) {
      if (closed.is_ls[b]) continue;
      bool repeat = false;
      for (int c = 0; c < b && !repeat; ++c) {
        double d = 0;
        for (int j = 0; j < 6; ++j)
          d = std::max(d, std::abs(wrap_to_pi(closed.value[b][j] - closed.value[c][j])));
        repeat = !closed.is_ls[c] && d < 1e-7;
      }
      distinct += !repeat;
      all_found = all_found && contains(s, closed.value[b], 1e-9);
    }
    same += !s.degenerate && s.formulation == General6R<double>::loop && all_found &&
            s.count == distinct;
  }
  CHECK(same == n, "UR5e by the loop formulation: %d of %d poses", same, n);
}

}  // namespace
}  // namespace geoik

int main() {
  geoik::test_eigenvalues();
  geoik::test_null_vector();
  geoik::test_lu();
  geoik::test_pivoted_qr();
  geoik::test_monomial_members();
  geoik::test_random_arms();
  geoik::test_sixteen();
  geoik::test_ur_by_the_loop();
  std::printf("%d passed, %d failed\n", geoik::check::passes, geoik::check::failures);
  return geoik::check::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
