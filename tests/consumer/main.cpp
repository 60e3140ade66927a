// Round trips through the installed headers, in float and double; exits 1 on failure.
#include <geoik/geoik.hpp>

#include <cstdio>
#include <random>

template <typename T> int round_trips(const char* type, double pose_tol) {
  const geoik::Kinematics<T> kin = geoik::robots::ur5e<T>();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3.14159, 3.14159);
  int bad = 0;
  for (int c = 0; c < 1000; ++c) {
    geoik::Vec6<T> q;
    for (int i = 0; i < 6; ++i) q[i] = T(U(rng));
    const geoik::Pose<T> X = geoik::fwdkin(kin, q);
    const auto Q = geoik::ur_ik(kin, X.R, X.p);
    double best = 1e9;
    for (int i = 0; i < Q.size(); ++i) {
      if (Q.is_ls[i]) continue;
      const geoik::Pose<T> Y = geoik::fwdkin(kin, Q[i]);
      best = std::min(best, double((Y.p - X.p).norm() + (Y.R - X.R).norm()));
    }
    if (!(best <= pose_tol)) ++bad;
  }
  std::printf("%s: %d of 1000 poses without an exact solution\n", type, bad);
  return bad;
}

int main() {
  const int bad = round_trips<double>("double", 1e-12) + round_trips<float>("float", 1e-4);
  return bad == 0 ? 0 : 1;
}
