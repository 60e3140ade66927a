// The contract every registered family keeps, on its example arm, in float and double: the
// stack contract (identical bits alone, in stacks and one branch at a time) and round trips
// with each branch on its side of every measure. Its own translation unit: the families'
// lane code is most of the tests' compile time, and two files build on two cores.
#include <geoik/geoik.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "check.hpp"

// This file names packet types itself (lanes::Pack<double>): see detail/warnings_push.hpp.
#pragma GCC diagnostic ignored "-Wignored-attributes"

namespace geoik {

// The contract of a lane-generic solver: a pose alone (scalar lane), the same pose anywhere
// in a stack of any length (SIMD lanes, the last pass padded) and one branch alone give the
// same bits, with wrist-singular, unreachable, far and NaN poses mixed in (singular lanes
// beside regular ones take the select paths both ways).
// Run on every registered family (its example arm), in float and double.
template <typename F, typename T> void test_stack() {
  const Kinematics<T> kin = F::template example<T>();
  const auto solver = F::solver(kin);
  constexpr int W = lanes::Pack<T>::size, M = F::max_solutions, D = F::dof;
  const int n = 8 * W + 3;
  std::mt19937 rng(29);
  std::vector<T> R(9 * n), p(3 * n), Q(M * D * n), Q1(M * D), Qb(D * n);
  std::unique_ptr<bool[]> ls(new bool[M * n]), ls1(new bool[M]), lsb(new bool[n]);
  for (int i = 0; i < n; ++i) {
    Vec6<T> q = random_q<T>(rng);
    if (i % 5 == 1) q[4] = T(0);
    Pose<T> X = fwdkin(kin, q);
    if (i % 7 == 2) X.p *= T(2.5);
    if (i == 9) X.p *= T(1e30);
    if (i == 5) X.p[1] = std::numeric_limits<T>::quiet_NaN();
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R.data() + 9 * i) = X.R;
    Eigen::Map<Vec3<T>>(p.data() + 3 * i) = X.p;
  }
  const auto same = [](T a, T b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  for (int start : {0, 1, W - 1}) {
    for (int len : {1, 2, W, W + 1, 3 * W + 2, n - start}) {
      if (start + len > n) continue;
      lanes::solve_poses(solver, len, R.data() + 9 * start, p.data() + 3 * start, -1, Q.data(),
                         ls.get());
      int differ = 0;
      for (int i = 0; i < len; ++i) {
        lanes::solve_pose(solver, R.data() + 9 * (start + i), p.data() + 3 * (start + i), -1,
                          Q1.data(), ls1.get());
        for (int k = 0; k < M * D; ++k) differ += !same(Q1[k], Q[M * D * i + k]);
        for (int j = 0; j < M; ++j) differ += ls1[j] != ls[M * i + j];
      }
      CHECK(differ == 0, "%s stack [%d, %d): %d values differ from the poses alone", F::name,
            start, start + len, differ);
    }
  }
  lanes::solve_poses(solver, n, R.data(), p.data(), -1, Q.data(), ls.get());
  for (int b = 0; b < M; ++b) {
    lanes::solve_poses(solver, n, R.data(), p.data(), b, Qb.data(), lsb.get());
    int differ = 0;
    for (int i = 0; i < n; ++i) {
      differ += lsb[i] != ls[M * i + b];
      for (int k = 0; k < D; ++k) differ += !same(Qb[D * i + k], Q[M * D * i + D * b + k]);
      lanes::solve_pose(solver, R.data() + 9 * i, p.data() + 3 * i, b, Q1.data(), ls1.get());
      differ += ls1[0] != ls[M * i + b];
      for (int k = 0; k < D; ++k) differ += !same(Q1[k], Q[M * D * i + D * b + k]);
    }
    CHECK(differ == 0, "%s branch %d alone: %d values differ from the stack's solution", F::name,
          b, differ);
  }
  // A branch of its own for each pose (a search's points side by side): each row the one
  // branch alone gives.
  {
    std::vector<int> branch(n);
    for (int i = 0; i < n; ++i) branch[i] = int(rng() % M);
    lanes::solve_branches(solver, n, R.data(), p.data(), branch.data(), Qb.data(), lsb.get());
    int differ = 0;
    for (int i = 0; i < n; ++i) {
      differ += lsb[i] != ls[M * i + branch[i]];
      for (int k = 0; k < D; ++k) differ += !same(Qb[D * i + k], Q[M * D * i + D * branch[i] + k]);
    }
    CHECK(differ == 0, "%s: %d values of a branch each differ from the stack's solutions", F::name,
          differ);
  }
  for (int j = 0; j < M; ++j) {
    CHECK(std::isnan(Q[M * D * 5 + D * j]) && ls[M * 5 + j], "NaN pose: solution %d", j);
    bool finite = true;
    for (int k = 0; k < D; ++k) finite = finite && std::isfinite(Q[M * D * 9 + D * j + k]);
    CHECK(ls[M * 9 + j] && finite,
          "a pose 1e30 away: solution %d must be finite and flagged least-squares", j);
  }
}

// Round trips on every registered family's example arm, in float and double: exact
// solutions reproduce the pose, the generating q is among them (in float where every measure
// is above 0.05: away from the folds and the wrist singularity, where q moves as the square
// root of float's rounding), and each exact solution lies on its branch's side of every
// measure (the sides NearFamilySolver reads from regular poses), so each branch bit flips one
// measure's sign.
template <typename F, typename T> void test_family_round_trip(double joint_tol, double pose_tol) {
  const Kinematics<T> kin = F::template example<T>();
  const auto solver = F::solver(kin);
  const Kinematics<T> formed = F::form(kin).kin;
  const NearFamilySolver<F, double> sides(F::template example<double>(),
                                          F::form(F::template example<double>()).kin);
  const T size = arm_size(formed);
  std::mt19937 rng(41);
  double worst_pose = 0, worst_joint = 0;
  int wrong_side = 0;
  for (int c = 0; c < 2000; ++c) {
    const Vec6<T> q = random_q<T>(rng);
    const Pose<T> X = fwdkin(kin, q);
    const auto Q = solver.solve(X.R, X.p);
    double best = 1e9;
    for (int i = 0; i < Q.size(); ++i) {
      if (Q.is_ls[i]) continue;
      worst_pose = std::max(worst_pose, double(pose_error(fwdkin(kin, Q[i]), X)));
      double e = 0;
      for (int j = 0; j < 6; ++j) e = std::max(e, double(std::abs(wrap_to_pi(Q[i][j] - q[j]))));
      best = std::min(best, e);
      const auto m = F::measures(formed, lanes::one_lane(Q[i]), size);
      for (int k = 0; k < F::measure_count; ++k)
        wrong_side += std::abs(double(m[k].v)) > (sizeof(T) == 8 ? 1e-9 : 1e-3) &&
                      (m[k].v > 0) != (sides.side(i)[k] > 0);
    }
    const auto m = F::measures(formed, lanes::one_lane(q), size);
    bool conditioned = true;
    for (int k = 0; k < F::measure_count; ++k) conditioned = conditioned && std::abs(m[k].v) > T(0.05);
    if (sizeof(T) == sizeof(double) || conditioned) worst_joint = std::max(worst_joint, best);
  }
  CHECK(worst_pose <= pose_tol, "%s: an exact solution misses its pose by %g", F::name, worst_pose);
  CHECK(worst_joint <= joint_tol, "%s: the generating q missed by %g rad", F::name, worst_joint);
  CHECK(wrong_side == 0, "%s: %d solutions on the other side of their branch", F::name, wrong_side);
  std::printf("%s<%s> round trips: pose %.2g, generating q %.2g rad\n", F::name,
              sizeof(T) == 8 ? "double" : "float", worst_pose, worst_joint);
}

void test_families() {
  for_each_family([](auto family) {
    test_stack<decltype(family), double>();
    test_stack<decltype(family), float>();
    test_family_round_trip<decltype(family), double>(1e-6, 1e-12);
    test_family_round_trip<decltype(family), float>(2e-2, 1e-4);
  });
}

}  // namespace geoik
