// geoik_test_general_6r_float: the general 6R solver in float, compiled and run with no heap
// (random arms; a 24x24 eigenproblem in float finds most generating q, not all). Apart from
// test_general_6r.cpp for compile time (each builds on its own core).
#include <geoik/general_6r.hpp>

#include <cstdlib>

#include "check.hpp"

namespace geoik {
namespace {

template <typename T> Kinematics<T> random_arm(std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Kinematics<T> kin;
  for (int i = 0; i < 6; ++i) {
    Vec3<double> h(N(rng), N(rng), N(rng));
    kin.H.col(i) = (h / h.norm()).cast<T>();
  }
  for (int i = 0; i < 7; ++i) kin.P.col(i) = Vec3<double>(U(rng), U(rng), U(rng)).cast<T>();
  kin.R_6T = rot<T>(kin.H.col(0), T(U(rng) * 3));
  return kin;
}

template <typename T> bool contains(const General6RSolutions<T>& s, const Vec6<T>& q, double tol) {
  for (int i = 0; i < s.count; ++i) {
    double d = 0;
    for (int j = 0; j < 6; ++j) d = std::max(d, double(std::abs(wrap_to_pi(s.q[i][j] - q[j]))));
    if (d < tol) return true;
  }
  return false;
}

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
