// Microbenchmark: each iteration solves the next of 1024 precomputed random problems (so the
// optimiser cannot fold them) into a local passed to DoNotOptimize; time is per item.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include <geoik/geoik.hpp>

using namespace geoik;

namespace {

constexpr int kRing = 1024;

template <typename T> struct Problems {
  std::array<Vec3<T>, kRing> a, b, k;
  std::array<T, kRing> d;
  std::array<Pose<T>, kRing> pose;
  Kinematics<T> kin = robots::ur5e<T>();

  Problems() {
    std::mt19937 rng(42);
    std::normal_distribution<double> N(0.0, 1.0);
    std::uniform_real_distribution<double> U(-3.141592653589793, 3.141592653589793);
    for (int i = 0; i < kRing; ++i) {
      a[i] = Vec3<T>(T(N(rng)), T(N(rng)), T(N(rng)));
      b[i] = Vec3<T>(T(N(rng)), T(N(rng)), T(N(rng)));
      k[i] = Vec3<T>(T(N(rng)), T(N(rng)), T(N(rng))).normalized();
      d[i] = T(0.5 * N(rng));
      Vec6<T> q;
      for (int j = 0; j < 6; ++j) q[j] = T(U(rng));
      pose[i] = fwdkin(kin, q);
    }
  }
};

template <typename T> const Problems<T>& problems() {
  static const Problems<T> p;
  return p;
}

template <typename T> void BM_sp1(benchmark::State& state) {
  const auto& P = problems<T>();
  int i = 0;
  for (auto _ : state) {
    auto s = sp1(P.a[i], P.b[i], P.k[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(state.iterations());
}

template <typename T> void BM_sp3(benchmark::State& state) {
  const auto& P = problems<T>();
  int i = 0;
  for (auto _ : state) {
    auto s = sp3(P.a[i], P.b[i], P.k[i], P.d[i] < 0 ? -P.d[i] : P.d[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(state.iterations());
}

template <typename T> void BM_sp4(benchmark::State& state) {
  const auto& P = problems<T>();
  int i = 0;
  for (auto _ : state) {
    auto s = sp4(P.a[i], P.b[i], P.k[i], P.d[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(state.iterations());
}

template <typename T> void BM_ur_ik(benchmark::State& state) {
  const auto& P = problems<T>();
  const URSolver<T> solver(P.kin);  // built once per arm, as a user would
  int i = 0;
  for (auto _ : state) {
    auto Q = solver.solve(P.pose[i].R, P.pose[i].p);
    benchmark::DoNotOptimize(Q);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(state.iterations());
}

// The SIMD stack solver on the whole ring of poses per iteration: time per pose, all 8.
template <typename T> void BM_ur_ik_stack(benchmark::State& state) {
  const auto& P = problems<T>();
  const URStackSolver<T> solver(P.kin);
  std::vector<T> R(9 * kRing), p(3 * kRing), Q(48 * kRing);
  std::vector<char> is_ls(8 * kRing);
  for (int i = 0; i < kRing; ++i) {
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R.data() + 9 * i) = P.pose[i].R;
    Eigen::Map<Vec3<T>>(p.data() + 3 * i) = P.pose[i].p;
  }
  for (auto _ : state) {
    solver.solve(kRing, R.data(), p.data(), Q.data(), reinterpret_cast<bool*>(is_ls.data()));
    benchmark::DoNotOptimize(Q.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kRing);
}

// One branch of every pose of the ring, in SIMD lanes: time per pose.
template <typename T> void BM_ur_ik_branch_stack(benchmark::State& state) {
  const auto& P = problems<T>();
  const URStackSolver<T> solver(P.kin);
  std::vector<T> R(9 * kRing), p(3 * kRing), Q(6 * kRing);
  std::vector<char> is_ls(kRing);
  for (int i = 0; i < kRing; ++i) {
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R.data() + 9 * i) = P.pose[i].R;
    Eigen::Map<Vec3<T>>(p.data() + 3 * i) = P.pose[i].p;
  }
  int branch = 0;
  for (auto _ : state) {
    solver.solve_branch(kRing, R.data(), p.data(), branch, Q.data(),
                        reinterpret_cast<bool*>(is_ls.data()));
    benchmark::DoNotOptimize(Q.data());
    benchmark::ClobberMemory();
    branch = (branch + 1) % 8;
  }
  state.SetItemsProcessed(state.iterations() * kRing);
}

template <typename T> void BM_ur_ik_branch(benchmark::State& state) {
  const auto& P = problems<T>();
  const URSolver<T> solver(P.kin);
  int i = 0;
  for (auto _ : state) {
    auto q = solver.solve_branch(P.pose[i].R, P.pose[i].p, i % 8);  // every branch in turn
    benchmark::DoNotOptimize(q);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(state.iterations());
}

template <typename T> void BM_fwdkin(benchmark::State& state) {
  const auto& P = problems<T>();
  int i = 0;
  Vec6<T> q;
  for (auto _ : state) {
    q << P.a[i], P.b[i];
    auto X = fwdkin(P.kin, q);
    benchmark::DoNotOptimize(X);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_sp1<double>);
BENCHMARK(BM_sp1<float>);
BENCHMARK(BM_sp3<double>);
BENCHMARK(BM_sp3<float>);
BENCHMARK(BM_sp4<double>);
BENCHMARK(BM_sp4<float>);
BENCHMARK(BM_fwdkin<double>);
BENCHMARK(BM_ur_ik<double>);
BENCHMARK(BM_ur_ik<float>);
BENCHMARK(BM_ur_ik_stack<double>);
BENCHMARK(BM_ur_ik_stack<float>);
BENCHMARK(BM_ur_ik_branch<double>);
BENCHMARK(BM_ur_ik_branch<float>);
BENCHMARK(BM_ur_ik_branch_stack<double>);
BENCHMARK(BM_ur_ik_branch_stack<float>);

BENCHMARK_MAIN();
