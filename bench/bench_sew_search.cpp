// The search for psi on a 7R arm that is not SRS (families/sew_search.hpp): the Franka Panda,
// q7 held, every solution for one psi a call, and the nearest solution to a seed, on 1024
// precomputed poses within its limits.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include <geoik/families/sew_search.hpp>
#include <geoik/families/spherical_two_intersecting.hpp>
#include <geoik/presets.hpp>

#include "ring.hpp"

using namespace geoik;
using namespace geoik_bench;

namespace {

struct PandaProblems {
  Kinematics<double, 7> kin = robots::franka_panda<double>();
  SewSearch<SphericalTwoIntersectingSolver<double>, double> search =
      make_sew_search<SphericalTwoIntersectingFamily>(kin, 6, Sew<double>{});
  std::vector<double> R_rows, p_rows, psi;
  std::vector<Eigen::Matrix<double, 7, 1>> seed;
  PandaProblems() : R_rows(9 * kRing), p_rows(3 * kRing), psi(kRing), seed(kRing) {
    std::mt19937 rng(43);
    const std::array<double, 7> lo{-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973},
        hi{2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};  // the Panda's limits
    for (int i = 0; i < kRing; ++i) {
      Eigen::Matrix<double, 7, 1> q;
      for (int j = 0; j < 7; ++j) q[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
      const Pose<double> X = fwdkin(kin, q);
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R_rows.data() + 9 * i) = X.R;
      Eigen::Map<Vec3<double>>(p_rows.data() + 3 * i) = X.p;
      psi[i] = search.sew_angle(q.data());
      seed[i] = q.array() + 0.3;
    }
  }
};

void BM_sew_search_panda(benchmark::State& state) {
  static const PandaProblems P;
  struct Out {
    std::array<double, 7 * 16> Q;
    std::array<bool, 16> is_ls;
  };
  ring(state, [&](int i) {
    Out o;
    P.search.solve(P.R_rows.data() + 9 * i, P.p_rows.data() + 3 * i, P.psi[i], o.Q.data(), o.is_ls.data());
    return o;
  });
}
// ik_closest over the whole self-motion: q7 within its limits at 72 samples, bisected beside
// folds and fast turns, Brent's search on the 3 best minima, the dips and the seed's own q7;
// the seed each pose's generating q moved by 0.3 rad on every joint.
void BM_sew_closest_panda(benchmark::State& state) {
  static const PandaProblems P;
  Eigen::Matrix<double, 7, 2> limits;
  const std::array<double, 7> lo{-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973},
      hi{2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  for (int j = 0; j < 7; ++j) limits(j, 0) = lo[j], limits(j, 1) = hi[j];
  ring(state, [&](int i) {
    return P.search.closest(P.R_rows.data() + 9 * i, P.p_rows.data() + 3 * i, P.seed[i], limits,
                            Eigen::Matrix<double, 7, 1>::Ones(), JointMetric::l2);
  });
}
BENCHMARK(BM_sew_search_panda);
BENCHMARK(BM_sew_closest_panda);

}  // namespace
