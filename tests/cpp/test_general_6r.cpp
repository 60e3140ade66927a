// geoik_test_general_6r: the general 6R solver (general_6r.hpp) in double: random arms, the
// 16-solution arm of tests/test_general_6r.py, no heap, a UR arm by the loop formulation.
// Its float twin is test_general_6r_float.cpp (each instantiation of the 24x24 eigenproblem
// is minutes of compile time: two files build on two cores).
#include <geoik/general_6r.hpp>

#include <cstdlib>

#include "check.hpp"
#include "general_6r_check.hpp"

namespace geoik {
namespace {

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
  geoik::test_random_arms();
  geoik::test_sixteen();
  geoik::test_ur_by_the_loop();
  std::printf("%d passed, %d failed\n", geoik::check::passes, geoik::check::failures);
  return geoik::check::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
