// C++ tests of the geoik core, in float and double: exits non-zero on the first failure.
#include <geoik/geoik.hpp>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

// Explicit instantiation compiles every template for both scalars, used or not.
namespace geoik {
template struct Kinematics<float>;
template struct Kinematics<double>;
template Sp1Solution<float> sp1(const Vec3f&, const Vec3f&, const Vec3f&);
template Sp1Solution<double> sp1(const Vec3d&, const Vec3d&, const Vec3d&);
template SolutionSet<Eigen::Vector2f, 2> sp2(const Vec3f&, const Vec3f&, const Vec3f&,
                                             const Vec3f&);
template SolutionSet<Eigen::Vector2d, 2> sp2(const Vec3d&, const Vec3d&, const Vec3d&,
                                             const Vec3d&);
template SolutionSet<float, 2> sp3(const Vec3f&, const Vec3f&, const Vec3f&, float);
template SolutionSet<double, 2> sp3(const Vec3d&, const Vec3d&, const Vec3d&, double);
template SolutionSet<float, 2> sp4(const Vec3f&, const Vec3f&, const Vec3f&, float);
template SolutionSet<double, 2> sp4(const Vec3d&, const Vec3d&, const Vec3d&, double);
template Pose<float> fwdkin(const Kinematics<float>&, const Vec6f&);
template Pose<double> fwdkin(const Kinematics<double>&, const Vec6d&);
template SolutionSet<Vec6f, 8> ur_ik(const Kinematics<float>&, const Mat3f&, const Vec3f&);
template SolutionSet<Vec6d, 8> ur_ik(const Kinematics<double>&, const Mat3d&, const Vec3d&);
template Kinematics<float> to_ur_form(const Kinematics<float>&, float, float);
template Kinematics<double> to_ur_form(const Kinematics<double>&, double, double);
template Kinematics<float> dh_to_kin(const Vec6f&, const Vec6f&, const Vec6f&, const Vec6f&);
template Kinematics<double> dh_to_kin(const Vec6d&, const Vec6d&, const Vec6d&, const Vec6d&);
}  // namespace geoik

using namespace geoik;

static int passes = 0, failures = 0;
#define CHECK(cond, ...)                                          \
  do {                                                            \
    if (cond) {                                                   \
      ++passes;                                                   \
    } else {                                                      \
      ++failures;                                                 \
      std::printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond); \
      std::printf(__VA_ARGS__);                                   \
      std::printf("\n");                                          \
    }                                                             \
  } while (0)

template <typename T> Vec6<T> random_q(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-3.141592653589793, 3.141592653589793);
  Vec6<T> q;
  for (int i = 0; i < 6; ++i) q[i] = T(U(rng));
  return q;
}

template <typename T> double pose_error(const Pose<T>& a, const Pose<T>& b) {
  return double((a.p - b.p).norm() + (a.R - b.R).norm());
}

// Nothing on a solve path may touch the heap: Eigen asserts on its own allocations (a
// std::vector or new would need a malloc hook; the core uses neither, see ur_ik.hpp).
template <typename T> void test_no_malloc() {
  const Kinematics<T> kin = robots::ur5e<T>();
  std::mt19937 rng(11);
  const Vec6<T> q = random_q<T>(rng);
  const Pose<T> X = fwdkin(kin, q);
  const Vec3<T> a = X.p, b = X.R.col(0), k = Vec3<T>::UnitZ();
  Eigen::internal::set_is_malloc_allowed(false);
  volatile T sink = 0;
  sink = sink + sp1(a, b, k).theta;
  sink = sink + sp2(a, b, k, Vec3<T>(Vec3<T>::UnitX()))[0][0];
  sink = sink + sp3(a, b, k, T(0.3))[0];
  sink = sink + sp4(a, b, k, T(0.1))[0];
  sink = sink + ur_ik(kin, X.R, X.p)[0][0];
  sink = sink + fwdkin(kin, q).p[0];
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(sink == sink, "a solve returned NaN");
}

// Round trips on every preset: the generating q is among the 8, exact solutions reproduce
// the pose. Float accuracy is judged where the configuration is well-conditioned
// (|sin q3|, |sin q5| > 0.05); double everywhere.
template <typename T> void test_round_trips(double joint_tol, double pose_tol, int n) {
  for (const auto& model : robots::ur_models) {
    const Kinematics<T> kin = robots::ur_kin<T>(model);
    std::mt19937 rng(2024);
    for (int c = 0; c < n; ++c) {
      const Vec6<T> q = random_q<T>(rng);
      const Pose<T> X = fwdkin(kin, q);
      const auto Q = ur_ik(kin, X.R, X.p);
      CHECK(Q.size() == 8, "%s case %d: %d solutions", model.name.data(), c, Q.size());
      double best = 1e9;
      for (int i = 0; i < Q.size(); ++i) {
        double e = 0;
        for (int j = 0; j < 6; ++j) e = std::max(e, double(std::abs(wrap_to_pi(Q[i][j] - q[j]))));
        best = std::min(best, e);
        if (!Q.is_ls[i])
          CHECK(pose_error(fwdkin(kin, Q[i]), X) <= pose_tol, "%s case %d solution %d: %g",
                model.name.data(), c, i, pose_error(fwdkin(kin, Q[i]), X));
      }
      const bool conditioned = std::abs(std::sin(double(q[2]))) > 0.05 &&
                               std::abs(std::sin(double(q[4]))) > 0.05;
      if (sizeof(T) == sizeof(double) || conditioned)
        CHECK(best <= joint_tol, "%s case %d: generating q missed by %g rad", model.name.data(),
              c, best);
    }
  }
}

// The seed's singular pose q = 0 (UR5e): all 8 solutions, q = 0 among the exact ones.
template <typename T> void test_zero_pose() {
  const Kinematics<T> kin = robots::ur5e<T>();
  const Pose<T> X = fwdkin(kin, Vec6<T>(Vec6<T>::Zero()));
  const auto Q = ur_ik(kin, X.R, X.p);
  double best = 1e9;
  for (int i = 0; i < 8; ++i)
    if (!Q.is_ls[i]) best = std::min(best, double(Q[i].cwiseAbs().maxCoeff()));
  CHECK(best <= 1e-6, "q = 0 missed by %g rad", best);
}

// NaN in gives NaN out, never a number passed off as an answer.
template <typename T> void test_nan() {
  const Kinematics<T> kin = robots::ur5e<T>();
  const Pose<T> X = fwdkin(kin, Vec6<T>(Vec6<T>::Zero()));
  Vec3<T> p = X.p;
  p[1] = std::numeric_limits<T>::quiet_NaN();
  const auto Q = ur_ik(kin, X.R, p);
  for (int i = 0; i < 8; ++i) CHECK(Q[i].hasNaN(), "solution %d has no NaN", i);
}

// The presets are UR's DH chains: dh_to_kin + to_ur_form gives the same FK.
template <typename T> void test_presets_match_dh(double tol) {
  const T h = pi<T>() / 2;
  const Vec6<T> alpha = (Vec6<T>() << h, 0, 0, h, -h, 0).finished();
  for (const auto& m : robots::ur_models) {
    const Vec6<T> a = (Vec6<T>() << 0, T(m.a2), T(m.a3), 0, 0, 0).finished();
    const Vec6<T> d = (Vec6<T>() << T(m.d1), 0, 0, T(m.d4), T(m.d5), T(m.d6)).finished();
    const Kinematics<T> dh = to_ur_form(dh_to_kin(alpha, a, d, Vec6<T>(Vec6<T>::Zero())));
    const Kinematics<T> preset = robots::ur_kin<T>(m);
    std::mt19937 rng(5);
    for (int c = 0; c < 100; ++c) {
      const Vec6<T> q = random_q<T>(rng);
      CHECK(pose_error(fwdkin(dh, q), fwdkin(preset, q)) <= tol, "%s case %d", m.name.data(), c);
    }
  }
}

int main() {
  test_no_malloc<float>();
  test_no_malloc<double>();
  test_round_trips<double>(1e-6, 1e-12, 2000);
  test_round_trips<float>(2e-2, 1e-4, 2000);
  test_zero_pose<double>();
  test_zero_pose<float>();
  test_nan<double>();
  test_nan<float>();
  test_presets_match_dh<double>(1e-14);
  test_presets_match_dh<float>(1e-5);
  std::printf("%d passed, %d failed\n", passes, failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
