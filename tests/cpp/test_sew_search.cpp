// The search for psi on a 7R arm that is not SRS (families/sew_search.hpp), on the Franka
// Panda: every q within its limits recovered from its own SEW angle (all but a few next to
// the held arm's folds), every row reproducing its pose and psi, one pose alone and in a
// stack giving the same bits, NaN in giving NaN rows flagged, the nearest solution to a seed
// that reaches the pose the seed itself, and no heap on the solve paths.
#include <geoik/families/sew_search.hpp>
#include <geoik/families/spherical_two_intersecting.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "check.hpp"

#pragma GCC diagnostic ignored "-Wignored-attributes"

namespace geoik {

void test_sew_search() {
  using Q7 = Eigen::Matrix<double, 7, 1>;
  const Kinematics<double, 7> kin = robots::franka_panda<double>();
  const auto search = make_sew_search<SphericalTwoIntersectingFamily>(kin, 6, Sew<double>{});
  const int n = 201, rows = 16;
  std::mt19937 rng(73);
  const std::array<double, 7> lo{-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973},
      hi{2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  std::vector<double> R(9 * n), p(3 * n), psi(n), Q(7 * rows * n);
  std::vector<char> ls(rows * n);
  std::vector<Q7> qs(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 7; ++j) qs[i][j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
    const Pose<double> X = fwdkin(kin, qs[i]);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data() + 9 * i) = X.R;
    Eigen::Map<Vec3<double>>(p.data() + 3 * i) = X.p;
    psi[i] = search.sew_angle(qs[i].data());
  }
  std::array<double, 7 * 16> one;
  std::array<bool, 16> one_ls;
  Eigen::internal::set_is_malloc_allowed(false);
  search.solve(n, R.data(), p.data(), psi.data(), Q.data(), reinterpret_cast<bool*>(ls.data()));
  search.solve(R.data() + 9 * 7, p.data() + 3 * 7, psi[7], one.data(), one_ls.data());
  // The nearest solution to a seed that reaches the pose is the seed itself.
  Eigen::Matrix<double, 7, 2> limits;
  for (int j = 0; j < 7; ++j) limits(j, 0) = lo[j], limits(j, 1) = hi[j];
  const auto near = search.closest(R.data() + 9, p.data() + 3, qs[1], limits, Q7::Ones(), JointMetric::l2);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(near.distance <= 1e-9 && near.branch >= 0, "sew search closest: the seed's own q missed by %g",
        near.distance);
  int own_missed = 0;  // every seed on the self-motion (closest tries the seed's own q7)
  for (int i = 0; i < n; ++i)
    own_missed += !(search.closest(R.data() + 9 * i, p.data() + 3 * i, qs[i], limits, Q7::Ones(),
                                   JointMetric::l2).distance <= 1e-9);
  CHECK(own_missed == 0, "sew search closest: %d of %d seeds on the self-motion missed", own_missed, n);
  int missed = 0, differ = 0, shown = 0;
  double worst_pose = 0, worst_psi = 0;
  for (int i = 0; i < n; ++i) {
    const Pose<double> X = fwdkin(kin, qs[i]);
    double best = 1e9;
    for (int b = 0; b < rows; ++b) {
      if (ls[rows * i + b]) continue;
      const Q7 q = Eigen::Map<const Q7>(Q.data() + 7 * rows * i + 7 * b);
      worst_pose = std::max(worst_pose, pose_error(fwdkin(kin, q), X));
      worst_psi = std::max(worst_psi, std::abs(wrap_to_pi(search.sew_angle(q.data()) - psi[i])));
      double gap = 0;
      for (int j = 0; j < 7; ++j) gap = std::max(gap, std::abs(wrap_to_pi(q[j] - qs[i][j])));
      best = std::min(best, gap);
      ++shown;
    }
    missed += best > 1e-9;
  }
  for (int k = 0; k < 7 * rows; ++k)
    differ += one[k] != Q[7 * rows * 7 + k] && !(std::isnan(one[k]) && std::isnan(Q[7 * rows * 7 + k]));
  for (int b = 0; b < rows; ++b) differ += one_ls[b] != (ls[rows * 7 + b] != 0);
  CHECK(missed <= 2, "sew search: %d of %d generating q missed", missed, n);
  CHECK(shown >= 4 * n, "sew search: %d solutions for %d poses", shown, n);
  CHECK(worst_pose <= 1e-13, "sew search: pose error %g", worst_pose);
  CHECK(worst_psi <= 1e-11, "sew search: psi error %g", worst_psi);
  CHECK(differ == 0, "sew search: one pose alone and in a stack differ in %d values", differ);
  std::array<double, 9> Rn;
  std::copy(R.begin(), R.begin() + 9, Rn.begin());
  Rn[4] = std::numeric_limits<double>::quiet_NaN();
  search.solve(Rn.data(), p.data(), psi[0], one.data(), one_ls.data());
  CHECK(std::isnan(one[0]) && one_ls[0] && one_ls[15], "sew search: NaN pose not NaN and flagged");
  bool threw = false;
  try {  // q1 held leaves the Panda's joints 2..7: no spherical_two_intersecting arm
    make_sew_search<SphericalTwoIntersectingFamily>(kin, 0, Sew<double>{});
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  CHECK(threw, "sew search: a held arm the family does not solve did not throw");

  // held: every branch at given q7 (ik_all's sampling). At each pose's own q7 (and two other
  // angles) its generating q is among the rows; every row marked ok reproduces the pose.
  constexpr int M = decltype(search)::M;
  std::array<double, 7 * M * 3> H;
  std::array<bool, M * 3> ok;
  int held_missed = 0, held_rows = 0;
  double held_worst = 0;
  for (int i = 0; i < 50; ++i) {
    const std::array<double, 3> theta{qs[i][6], -2.0, 1.0};
    Eigen::internal::set_is_malloc_allowed(false);
    search.held(R.data() + 9 * i, p.data() + 3 * i, theta.data(), 3, H.data(), ok.data());
    Eigen::internal::set_is_malloc_allowed(true);
    const Pose<double> X = fwdkin(kin, qs[i]);
    double best = 1e9;
    for (int r = 0; r < 3 * M; ++r) {
      const Q7 q = Eigen::Map<const Q7>(H.data() + 7 * r);
      CHECK(ok[r] == q.allFinite(), "sew search held: row %d ok %d but finite %d", r, ok[r], q.allFinite());
      if (!ok[r]) continue;
      ++held_rows;
      held_worst = std::max(held_worst, pose_error(fwdkin(kin, q), X));
      CHECK(std::abs(wrap_to_pi(q[6] - theta[r / M])) <= 1e-15, "sew search held: q7 %.17g at theta %.17g",
            q[6], theta[r / M]);
      if (r < M) {
        double gap = 0;
        for (int j = 0; j < 7; ++j) gap = std::max(gap, std::abs(wrap_to_pi(q[j] - qs[i][j])));
        best = std::min(best, gap);
      }
    }
    held_missed += best > 1e-10;
  }
  CHECK(held_missed == 0, "sew search held: %d of 50 generating q missed at their own q7", held_missed);
  CHECK(held_rows >= 50 && held_worst <= 1e-13, "sew search held: %d rows, pose error %g", held_rows,
        held_worst);
}

}  // namespace geoik
