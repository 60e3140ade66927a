// Microbenchmark: each iteration solves the next of 1024 precomputed random problems (so the
// optimiser cannot fold them) into a local passed to DoNotOptimize; time is per item.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <geoik/geoik.hpp>
#include <geoik/families/srs.hpp>

#include "ring.hpp"

using namespace geoik;
using namespace geoik_bench;

namespace {

template <typename T> struct Problems {
  std::array<Vec3<T>, kRing> a, b, k;
  std::array<T, kRing> d;
  std::array<Pose<T>, kRing> pose;
  std::vector<T> R_rows, p_rows;  // the poses as NumPy lays out stacks: (n, 3, 3), (n, 3)
  Kinematics<T> kin = robots::ur5e<T>();

  Problems() : R_rows(9 * kRing), p_rows(3 * kRing) {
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
      Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R_rows.data() + 9 * i) = pose[i].R;
      Eigen::Map<Vec3<T>>(p_rows.data() + 3 * i) = pose[i].p;
    }
  }
};

template <typename T> const Problems<T>& problems() {
  static const Problems<T> p;
  return p;
}

/// The same joint vectors on a spherical-wrist arm (the KUKA KR 6 R900, the family's
/// example), for the industrial family beside the UR one in one run.
/// The UR ring's joint vectors on another arm: its poses, as problems<T>() holds the UR5e's.
template <typename T> Problems<T> problems_on(const Kinematics<T>& kin) {
  Problems<T> s;
  s.kin = kin;
  const Problems<T>& ur = problems<T>();
  for (int i = 0; i < kRing; ++i) {
    Vec6<T> q;
    q << ur.a[i], ur.b[i];
    s.pose[i] = fwdkin(s.kin, q);
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(s.R_rows.data() + 9 * i) = s.pose[i].R;
    Eigen::Map<Vec3<T>>(s.p_rows.data() + 3 * i) = s.pose[i].p;
  }
  return s;
}

template <typename T> const Problems<T>& spherical_problems() {
  static const Problems<T> p = problems_on(SphericalTwoParallelFamily::example<T>());
  return p;
}

template <typename T> void BM_sp1(benchmark::State& state) {
  const auto& P = problems<T>();
  ring(state, [&](int i) { return sp1(P.a[i], P.b[i], P.k[i]); });
}

template <typename T> void BM_sp3(benchmark::State& state) {
  const auto& P = problems<T>();
  ring(state, [&](int i) { return sp3(P.a[i], P.b[i], P.k[i], P.d[i] < 0 ? -P.d[i] : P.d[i]); });
}

template <typename T> void BM_sp4(benchmark::State& state) {
  const auto& P = problems<T>();
  ring(state, [&](int i) { return sp4(P.a[i], P.b[i], P.k[i], P.d[i]); });
}

template <typename T> void BM_fwdkin(benchmark::State& state) {
  const auto& P = problems<T>();
  ring(state, [&](int i) {
    Vec6<T> q;
    q << P.a[i], P.b[i];
    return fwdkin(P.kin, q);
  });
}

template <typename T> void BM_ur_ik(benchmark::State& state) {
  const auto& P = problems<T>();
  const URSolver<T> solver(P.kin);  // built once per arm, as a user would
  ring(state, [&](int i) { return solver.solve(P.pose[i].R, P.pose[i].p); });
}

template <typename T> void BM_ur_ik_branch(benchmark::State& state) {
  const auto& P = problems<T>();
  const URSolver<T> solver(P.kin);
  // Every branch in turn.
  ring(state, [&](int i) { return solver.solve_branch(P.pose[i].R, P.pose[i].p, i % 8); });
}

// The yardstick: the same arm's forward kinematics in plain C++ (arrays, glibc sin and cos,
// the POE chain written out), one joint vector of the ring per item.
template <typename T> void BM_fk_plain(benchmark::State& state) {
  const auto& P = problems<T>();
  T H[6][3], Pc[7][3], R6[3][3];
  for (int j = 0; j < 6; ++j)
    for (int r = 0; r < 3; ++r) H[j][r] = P.kin.H(r, j);
  for (int j = 0; j < 7; ++j)
    for (int r = 0; r < 3; ++r) Pc[j][r] = P.kin.P(r, j);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R6[r][c] = P.kin.R_6T(r, c);
  ring(state, [&](int i) {
    const T q[6] = {P.a[i][0], P.a[i][1], P.a[i][2], P.b[i][0], P.b[i][1], P.b[i][2]};
    std::array<T, 12> out;  // R (3, 3) then p
    T R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, p[3] = {Pc[0][0], Pc[0][1], Pc[0][2]};
    for (int j = 0; j < 6; ++j) {
      const T c = std::cos(q[j]), s = std::sin(q[j]), v = 1 - c, *k = H[j];
      // R(k, q) by Rodrigues, then R = R R(k, q) and p += R p_{j,j+1}.
      const T A[3][3] = {{c + v * k[0] * k[0], v * k[0] * k[1] - s * k[2], v * k[0] * k[2] + s * k[1]},
                         {v * k[1] * k[0] + s * k[2], c + v * k[1] * k[1], v * k[1] * k[2] - s * k[0]},
                         {v * k[2] * k[0] - s * k[1], v * k[2] * k[1] + s * k[0], c + v * k[2] * k[2]}};
      T N[3][3];
      for (int r = 0; r < 3; ++r)
        for (int cc = 0; cc < 3; ++cc) N[r][cc] = R[r][0] * A[0][cc] + R[r][1] * A[1][cc] + R[r][2] * A[2][cc];
      for (int r = 0; r < 3; ++r) {
        for (int cc = 0; cc < 3; ++cc) R[r][cc] = N[r][cc];
        p[r] += R[r][0] * Pc[j + 1][0] + R[r][1] * Pc[j + 1][1] + R[r][2] * Pc[j + 1][2];
      }
    }
    for (int r = 0; r < 3; ++r)
      for (int cc = 0; cc < 3; ++cc) out[3 * r + cc] = R[r][0] * R6[0][cc] + R[r][1] * R6[1][cc] + R[r][2] * R6[2][cc];
    out[9] = p[0], out[10] = p[1], out[11] = p[2];
    return out;
  });
}

// The spherical-wrist family: all 8 solutions of one pose, and of every pose of a stack.
template <typename T> void BM_spherical_ik(benchmark::State& state) {
  const auto& P = spherical_problems<T>();
  const auto solver = SphericalTwoParallelFamily::solver(P.kin);
  ring(state, [&](int i) { return solver.solve(P.pose[i].R, P.pose[i].p); });
}
template <typename T> void BM_spherical_ik_stack(benchmark::State& state) {
  const auto& P = spherical_problems<T>();
  const auto solver = SphericalTwoParallelFamily::solver(P.kin);
  stack<T>(state, 48 * kRing, [&](T* Q, bool* is_ls) {
    solver.solve(kRing, P.R_rows.data(), P.p_rows.data(), Q, is_ls);
  });
}

/// The same joint vectors on the three-parallel family's example (a UR5e with axes 5 and 6
/// 10 cm apart).
template <typename T> const Problems<T>& three_parallel_problems() {
  static const Problems<T> p = problems_on(ThreeParallelFamily::example<T>());
  return p;
}

// The three-parallel family: all 8 rows of one pose, and of every pose of a stack.
template <typename T> void BM_three_parallel_ik(benchmark::State& state) {
  const auto& P = three_parallel_problems<T>();
  const auto solver = ThreeParallelFamily::solver(P.kin);
  ring(state, [&](int i) { return solver.solve(P.pose[i].R, P.pose[i].p); });
}
template <typename T> void BM_three_parallel_ik_stack(benchmark::State& state) {
  const auto& P = three_parallel_problems<T>();
  const auto solver = ThreeParallelFamily::solver(P.kin);
  stack<T>(state, 48 * kRing, [&](T* Q, bool* is_ls) {
    solver.solve(kRing, P.R_rows.data(), P.p_rows.data(), Q, is_ls);
  });
}

// The SIMD stack solver, all 8 solutions of every pose of the ring.
template <typename T> void BM_ur_ik_stack(benchmark::State& state) {
  const auto& P = problems<T>();
  const URSolver<T> solver(P.kin);
  stack<T>(state, 48 * kRing, [&](T* Q, bool* is_ls) {
    solver.solve(kRing, P.R_rows.data(), P.p_rows.data(), Q, is_ls);
  });
}

// One branch of every pose of the ring, in SIMD lanes, the branch changing each iteration.
template <typename T> void BM_ur_ik_branch_stack(benchmark::State& state) {
  const auto& P = problems<T>();
  const URSolver<T> solver(P.kin);
  int branch = 0;
  stack<T>(state, 6 * kRing, [&](T* Q, bool* is_ls) {
    solver.solve(kRing, P.R_rows.data(), P.p_rows.data(), Q, is_ls, branch);
    branch = (branch + 1) % 8;
  });
}

/// A UR5e as a factory calibration leaves it: its DH perturbed by 0.2 deg in alpha, 2 mm in
/// a and d, 0.1 deg in the joint offsets (random, fixed seed), and poses of that exact model.
struct Calibrated {
  Kinematics<double> exact;
  std::array<Pose<double>, kRing> pose;

  Calibrated() {
    std::mt19937 rng(7);
    std::normal_distribution<double> N(0.0, 1.0);
    const double deg = 3.141592653589793 / 180, h = 90 * deg;
    const robots::URDH& ur = *robots::find_ur("ur5e");
    Vec6d alpha, a, d, theta;
    alpha << h, 0, 0, h, -h, 0;
    a << 0, ur.a2, ur.a3, 0, 0, 0;
    d << ur.d1, 0, 0, ur.d4, ur.d5, ur.d6;
    for (int j = 0; j < 6; ++j) {
      alpha[j] += 0.2 * deg * N(rng), a[j] += 2e-3 * N(rng), d[j] += 2e-3 * N(rng);
      theta[j] = 0.1 * deg * N(rng);
    }
    exact = dh_to_kin(alpha, a, d, theta);
    std::uniform_real_distribution<double> U(-3.141592653589793, 3.141592653589793);
    for (auto& X : pose) {
      Vec6d q;
      for (int j = 0; j < 6; ++j) q[j] = U(rng);
      X = fwdkin(exact, q);
    }
  }
};

// All 8 solutions of a calibrated arm, each refined on its exact model to 1e-12.
void BM_ur_ik_calibrated(benchmark::State& state) {
  static const Calibrated C;
  const NearFamilySolver<URFamily, double> solver(C.exact);
  ring(state, [&](int i) { return solver.solve(C.pose[i].R, C.pose[i].p); });
}

// The SRS family (7 joints, the KUKA LBR iiwa 14, SRSFamily::example): all 8 solutions for
// one SEW angle, one pose per item (the 8 branches side by side on SIMD lanes), and a stack
// (W poses per pass, every branch of a pose in its lane). Joint vectors from the same ring
// (a[i], b[i] and d[i] for q7), the psi of each its own (stereographic SEW angle).
struct SRSProblems {
  std::vector<double> R_rows, p_rows, psi;
  Kinematics<double, 7> kin = SRSFamily::example<double>();
  SRSSolver<double> solver = SRSFamily::solver(kin, Sew<double>{});
  SRSProblems() : R_rows(9 * kRing), p_rows(3 * kRing), psi(kRing) {
    const Problems<double>& ur = problems<double>();
    for (int i = 0; i < kRing; ++i) {
      Eigen::Matrix<double, 7, 1> q;
      q << ur.a[i], ur.b[i], ur.d[i];
      const Pose<double> X = fwdkin(kin, q);
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R_rows.data() + 9 * i) = X.R;
      Eigen::Map<Vec3<double>>(p_rows.data() + 3 * i) = X.p;
      psi[i] = solver.sew_angle(q);
    }
  }
};
const SRSProblems& srs_problems() {
  static const SRSProblems p;
  return p;
}

void BM_srs_ik(benchmark::State& state) {
  const SRSProblems& P = srs_problems();
  struct Out {
    std::array<double, 56> Q;
    std::array<bool, 8> is_ls;
  };
  ring(state, [&](int i) {
    Out o;
    P.solver.solve(P.R_rows.data() + 9 * i, P.p_rows.data() + 3 * i, P.psi[i], o.Q.data(), o.is_ls.data());
    return o;
  });
}
void BM_srs_ik_512(benchmark::State& state) {  // one pass of 8 lanes where AVX-512 has them
  const SRSProblems& P = srs_problems();
  struct Out {
    std::array<double, 56> Q;
    std::array<bool, 8> is_ls;
  };
  ring(state, [&](int i) {
    Out o;
    P.solver.solve<64>(P.R_rows.data() + 9 * i, P.p_rows.data() + 3 * i, P.psi[i], o.Q.data(), o.is_ls.data());
    return o;
  });
}
// The nearest solution within the limits to a seed over the whole self-motion (SRSSolver::
// closest: a 72-value psi sweep, bisected where it turns fast, then Brent's search on 3 local
// minima, the dips and the seed's own psi), the seed
// each pose's generating q moved by 0.3 rad on every joint.
template <int K> void BM_srs_closest(benchmark::State& state) {
  const SRSProblems& P = srs_problems();
  Eigen::Matrix<double, 7, 2> limits;
  for (int j = 0; j < 7; ++j) limits(j, 0) = -2.9, limits(j, 1) = 2.9;
  const Eigen::Matrix<double, 7, 1> w = Eigen::Matrix<double, 7, 1>::Ones();
  const Problems<double>& ur = problems<double>();
  ring(state, [&](int i) {
    Eigen::Matrix<double, 7, 1> seed;
    seed << ur.a[i], ur.b[i], ur.d[i];
    seed.array() += 0.3;
    return P.solver.closest<K>(P.R_rows.data() + 9 * i, P.p_rows.data() + 3 * i, seed, limits, w, 0);
  });
}
void BM_srs_ik_stack(benchmark::State& state) {
  const SRSProblems& P = srs_problems();
  stack<double>(state, 56 * kRing, [&](double* Q, bool* is_ls) {
    P.solver.solve(kRing, P.R_rows.data(), P.p_rows.data(), P.psi.data(), Q, is_ls);
  });
}
}  // namespace

BENCHMARK(BM_sp1<double>);
BENCHMARK(BM_sp1<float>);
BENCHMARK(BM_sp3<double>);
BENCHMARK(BM_sp3<float>);
BENCHMARK(BM_sp4<double>);
BENCHMARK(BM_sp4<float>);
BENCHMARK(BM_fwdkin<double>);
BENCHMARK(BM_fk_plain<double>);
BENCHMARK(BM_ur_ik<double>);
BENCHMARK(BM_ur_ik<float>);
BENCHMARK(BM_ur_ik_stack<double>);
BENCHMARK(BM_ur_ik_stack<float>);
BENCHMARK(BM_ur_ik_branch<double>);
BENCHMARK(BM_ur_ik_branch<float>);
BENCHMARK(BM_ur_ik_branch_stack<double>);
BENCHMARK(BM_ur_ik_branch_stack<float>);
BENCHMARK(BM_ur_ik_calibrated);
BENCHMARK(BM_spherical_ik<double>);
BENCHMARK(BM_spherical_ik<float>);
BENCHMARK(BM_spherical_ik_stack<double>);
BENCHMARK(BM_spherical_ik_stack<float>);

BENCHMARK(BM_three_parallel_ik<double>);
BENCHMARK(BM_three_parallel_ik<float>);
BENCHMARK(BM_three_parallel_ik_stack<double>);
BENCHMARK(BM_srs_ik);
BENCHMARK(BM_srs_ik_512);
BENCHMARK(BM_srs_ik_stack);
BENCHMARK(BM_srs_closest<72>);
BENCHMARK(BM_srs_closest<36>);

BENCHMARK_MAIN();
