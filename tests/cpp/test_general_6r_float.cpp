// geoik_test_general_6r_float: the general 6R solver in float, compiled and run with no heap
// (random arms; a 24x24 eigenproblem in float finds most generating q, not all). Apart from
// test_general_6r.cpp for compile time (each builds on its own core).
#include <geoik/general_6r.hpp>

#include <cstdlib>

#include "check.hpp"
#include "general_6r_check.hpp"

namespace geoik {
namespace {

void test_float() {
  std::mt19937 rng(6);
  int found = 0, n = 50;
  for (int t = 0; t < n; ++t) {
    const Kinematics<float> kin = random_arm<float>(rng);
    const Vec6<float> q = random_q<float>(rng);
    const Pose<float> X = fwdkin(kin, q);
    Eigen::internal::set_is_malloc_allowed(false);
    const General6RSolutions<float> s = general_6r_ik(kin, X.R, X.p);
    Eigen::internal::set_is_malloc_allowed(true);
    found += contains(s, q, 1e-2);
  }
  CHECK(found >= 45, "float: generating q found %d of %d", found, n);
}

}  // namespace
}  // namespace geoik

int main() {
  geoik::test_float();
  std::printf("%d passed, %d failed\n", geoik::check::passes, geoik::check::failures);
  return geoik::check::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
