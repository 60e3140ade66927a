// The SRS family (families/srs.hpp, 7 joints) in float and double: round trips from each q's
// own SEW angle (both kinds), one pose alone and in a stack with a tail giving the same bits,
// NaN in giving NaN rows flagged, and no heap on any solve path.
#include <geoik/families/srs.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "check.hpp"

#pragma GCC diagnostic ignored "-Wignored-attributes"

namespace geoik {

template <typename T> void test_srs_kind(SewKind kind, double joint_tol, double pose_tol, int n) {
  using Q7 = Eigen::Matrix<T, 7, 1>;
  const Kinematics<T, 7> kin = SRSFamily::example<T>();
  Sew<T> sew;
  sew.kind = kind;
  if (kind == SewKind::conventional) sew.r = Vec3<T>::UnitZ();
  const SRSSolver<T> solver = SRSFamily::solver(kin, sew);
  std::mt19937 rng(kind == SewKind::conventional ? 71 : 72);
  std::uniform_real_distribution<double> U(-2.0, 2.0);  // within the iiwa's limits
  std::vector<T> R(9 * n), p(3 * n), psi(n), Q(56 * n);
  std::vector<char> ls(8 * n);
  std::vector<Q7> qs(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 7; ++j) qs[i][j] = T(U(rng));
    const Pose<T> X = fwdkin(kin, qs[i]);
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R.data() + 9 * i) = X.R;
    Eigen::Map<Vec3<T>>(p.data() + 3 * i) = X.p;
    psi[i] = solver.sew_angle(qs[i]);
  }
  Eigen::internal::set_is_malloc_allowed(false);
  solver.solve(n, R.data(), p.data(), psi.data(), Q.data(), reinterpret_cast<bool*>(ls.data()));
  std::array<T, 56> one;
  std::array<bool, 8> one_ls;
  solver.solve(R.data(), p.data(), psi[0], one.data(), one_ls.data());
  // The nearest solution to a seed that reaches the pose is the seed itself.
  Eigen::Matrix<T, 7, 2> limits;
  limits.col(0).setConstant(T(-2.9)), limits.col(1).setConstant(T(2.9));
  const auto near = solver.closest(R.data() + 9, p.data() + 3, qs[1], limits, Q7::Ones(), 0);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(near.distance <= T(joint_tol) && !near.is_ls, "SRS closest: the seed's own q missed by %g",
        double(near.distance));
  int own_missed = 0;  // seeds on the self-motion (closest tries the seed's own psi)
  const int n_own = std::min(n, 200);  // (a closest is a few hundred solves: the sanitizers')
  for (int i = 0; i < n_own; ++i)
    own_missed += !(solver.closest(R.data() + 9 * i, p.data() + 3 * i, qs[i], limits, Q7::Ones(), 0)
                        .distance <= T(joint_tol));
  CHECK(own_missed == 0, "SRS closest: %d of %d seeds on the self-motion missed", own_missed, n_own);
  int missed = 0, differ = 0, flagged = 0;
  double worst_pose = 0;
  for (int i = 0; i < n; ++i) {
    const Pose<T> X = fwdkin(kin, qs[i]);
    double best = 1e9;
    for (int b = 0; b < 8; ++b) {
      const Q7 q = Eigen::Map<const Q7>(Q.data() + 56 * i + 7 * b);
      const Pose<T> Y = fwdkin(kin, q);
      worst_pose = std::max(worst_pose, double((Y.p - X.p).norm() + (Y.R - X.R).norm()));
      double gap = 0;
      for (int j = 0; j < 7; ++j) gap = std::max(gap, std::abs(double(wrap_to_pi(q[j] - qs[i][j]))));
      best = std::min(best, gap);
      flagged += ls[8 * i + b] != 0;
    }
    missed += best > joint_tol;
  }
  // the first pose alone, its 8 rows and flags, against its place in the stack (a tail: n is
  // not a multiple of the SIMD width)
  for (int k = 0; k < 56; ++k) differ += one[k] != Q[k] && !(std::isnan(one[k]) && std::isnan(Q[k]));
  for (int b = 0; b < 8; ++b) differ += one_ls[b] != (ls[b] != 0);
  CHECK(worst_pose <= pose_tol, "SRS: pose error %g", worst_pose);
  CHECK(missed == 0, "SRS: %d of %d generating q missed by more than %g rad", missed, n, joint_tol);
  CHECK(flagged == 0, "SRS: %d solutions of reachable poses flagged", flagged);
  CHECK(differ == 0, "SRS: one pose alone and in a stack differ in %d values", differ);
  // NaN in: NaN rows, flagged.
  std::array<T, 9> Rn;
  std::copy(R.begin(), R.begin() + 9, Rn.begin());
  Rn[4] = std::numeric_limits<T>::quiet_NaN();
  solver.solve(Rn.data(), p.data(), psi[0], one.data(), one_ls.data());
  CHECK(std::isnan(one[0]) && one_ls[0] && one_ls[7], "SRS: NaN pose not NaN and flagged");
  solver.solve(R.data(), p.data(), std::numeric_limits<T>::quiet_NaN(), one.data(), one_ls.data());
  CHECK(std::isnan(one[0]) && one_ls[0], "SRS: NaN psi not NaN and flagged");
}

void test_srs() {
  test_srs_kind<double>(SewKind::stereographic, 1e-9, 1e-13, 1001);
  test_srs_kind<double>(SewKind::conventional, 1e-9, 1e-13, 1001);
  test_srs_kind<float>(SewKind::stereographic, 5e-2, 2e-5, 1001);
  test_srs_kind<float>(SewKind::conventional, 5e-2, 2e-5, 1001);
  bool threw = false;
  try {
    SRSFamily::form(Kinematics<double, 7>());  // every axis zero: no joint meets another
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  CHECK(threw, "SRS: form of a non-SRS arm did not throw");
}

}  // namespace geoik
