// The general 6R microbenchmark, in a file of its own: its 24x24 eigenproblem is most of the
// benchmark's compile time, so the two files build on two cores.
#include <benchmark/benchmark.h>

#include <array>
#include <random>

#include <geoik/general_6r.hpp>

#include "ring.hpp"

using namespace geoik;
using namespace geoik_bench;

namespace {

// Every solution of a general 6R arm (random axes and offsets, seeded): the 24x24
// eigenproblem, back-substitution and refinement of each root; the tables built once per arm.
void BM_general_6r_ik(benchmark::State& state) {
  struct Ring {
    Kinematics<double> kin;
    std::array<Pose<double>, kRing> pose;
    Ring() {
      std::mt19937 rng(7);
      std::normal_distribution<double> N(0.0, 1.0);
      std::uniform_real_distribution<double> U(-1.0, 1.0), Q(-3.141592653589793, 3.141592653589793);
      for (int i = 0; i < 6; ++i) kin.H.col(i) = Vec3d(N(rng), N(rng), N(rng)).normalized();
      for (int i = 0; i < 7; ++i) kin.P.col(i) = Vec3d(U(rng), U(rng), U(rng));
      for (auto& X : pose) {
        Vec6d q;
        for (int j = 0; j < 6; ++j) q[j] = Q(rng);
        X = fwdkin(kin, q);
      }
    }
  };
  static const Ring C;
  const General6R<double> solver(C.kin);
  ring(state, [&](int i) { return solver.solve(C.pose[i].R, C.pose[i].p).count; });
}

}  // namespace

BENCHMARK(BM_general_6r_ik);
