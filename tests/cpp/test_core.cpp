// C++ tests of the geoik core, in float and double: exits non-zero on the first failure.
#include <geoik/branch_sweep.hpp>
#include <geoik/brent.hpp>
#include <geoik/geoik.hpp>
#include <geoik/quartic.hpp>
#include <geoik/sp5.hpp>
#include <geoik/sp6.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "check.hpp"

// This file names packet types itself (lanes::Pack<double>): see detail/warnings_push.hpp.
#pragma GCC diagnostic ignored "-Wignored-attributes"


using namespace geoik;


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
  const Vec3<T> kx(Vec3<T>::UnitX()), ky(Vec3<T>::UnitY());
  sink = sink + sp5(a, b, X.R.col(1).eval(), X.R.col(2).eval(), k, kx, ky)[0][0];
  sink = sink + sp5(a, b, Vec3<T>(T(9) * a), b, k, kx, ky)[0][0];  // least squares
  Mat34<T> H, K, P;
  H << X.R, X.p;
  K << X.R.transpose(), k;
  P << X.p, X.R;
  sink = sink + sp6(H, K, P, T(0.1), T(0.2))[0][0];
  sink = sink + sp6(H, K, P, T(9), T(-9))[0][0];  // least squares
  sink = sink + ur_ik(kin, X.R, X.p)[0][0];
  sink = sink + fwdkin(kin, q).p[0];
  sink = sink + refine(kin, X.R, X.p, q, T(1e-5), T(1e-5)).q[0];
  const URSolver<T> solver(kin);
  sink = sink + solver.solve_branch(X.R, X.p, 3).first[0];
  std::array<T, 9 * 5> R;
  std::array<T, 3 * 5> p;
  std::array<T, 48 * 5> Q;
  std::array<bool, 8 * 5> ls;
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 9; ++k) R[9 * i + k] = X.R(k / 3, k % 3), p[3 * i + k % 3] = X.p[k % 3];
  solver.solve(5, R.data(), p.data(), Q.data(), ls.data());  // a stack with a tail
  sink = sink + Q[47];
  const NearFamilySolver<URFamily, T> near(kin, kin);
  sink = sink + near.solve(X.R, X.p).sol[5].q[0];
  sink = sink + near.solve_branch(X.R, X.p, 2).first.q[0];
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

// The single-branch solve gives each solution of the full solve, bit for bit.
template <typename T> void test_branches() {
  const Kinematics<T> kin = robots::ur10e<T>();
  const URSolver<T> solver(kin);
  std::mt19937 rng(23);
  for (int c = 0; c < 500; ++c) {
    const Pose<T> X = fwdkin(kin, random_q<T>(rng));
    const Vec3<T> p = c % 5 == 0 ? Vec3<T>(T(3) * X.p) : X.p;  // some out of reach
    const auto Q = solver.solve(X.R, p);
    for (int b = 0; b < 8; ++b) {
      const auto one = solver.solve_branch(X.R, p, b);
      CHECK(one.first == Q[b] && one.second == Q.is_ls[b], "case %d branch %d differs", c, b);
    }
  }
}



// Levenberg-Marquardt from a start 0.01 rad off every joint converges to the pose.
void test_refine() {
  const Kinematics<double> kin = robots::ur10e<double>();
  std::mt19937 rng(31);
  std::normal_distribution<double> N(0.0, 0.01);
  int worst_it = 0;
  for (int c = 0; c < 500; ++c) {
    const Vec6d q = random_q<double>(rng);
    const Pose<double> X = fwdkin(kin, q);
    Vec6d start = q;
    for (int i = 0; i < 6; ++i) start[i] += N(rng);
    const auto r = refine(kin, X.R, X.p, start);
    CHECK(r.converged && r.position_error <= 1e-12 && r.orientation_error <= 1e-12,
          "case %d: %g m, %g rad after %d iterations", c, r.position_error,
          r.orientation_error, r.iterations);
    worst_it = std::max(worst_it, r.iterations);
  }
  std::printf("refine: at most %d iterations from 0.01 rad off\n", worst_it);
}

// A calibrated UR5e (DH perturbed by 0.2 deg in alpha, 2 mm in a and d, 0.1 deg offsets):
// every solution not flagged reproduces the pose on the exact model (to 1e-12 in double, to
// float's refine_tol 7.6e-6), no two of them coincide, and the generating q is among them for
// at least 99% (double) or 98% (float) of poses: the others lie near singularities, where
// the exact model's solutions need not follow the nominal branches. Measured: 99.5%, 99.0%.
template <typename T> void test_calibrated(double pose_tol, double joint_tol, double least) {
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0.0, 1.0);
  const double deg = 3.141592653589793 / 180, h = 90 * deg;
  Vec6d alpha, a, d, theta;
  alpha << h, 0, 0, h, -h, 0;
  a << 0, -0.425, -0.3922, 0, 0, 0;
  d << 0.1625, 0, 0, 0.1333, 0.0997, 0.0996;
  for (int j = 0; j < 6; ++j) {
    alpha[j] += 0.2 * deg * N(rng), a[j] += 2e-3 * N(rng), d[j] += 2e-3 * N(rng);
    theta[j] = 0.1 * deg * N(rng);
  }
  const Kinematics<double> exact_d = dh_to_kin(alpha, a, d, theta);
  Kinematics<T> exact;
  exact.H = exact_d.H.cast<T>(), exact.P = exact_d.P.cast<T>();
  exact.R_6T = exact_d.R_6T.cast<T>();
  const NearFamilySolver<URFamily, T> solver(exact);
  const double size = double(arm_size(exact));
  const int n = 1000;
  int found = 0;
  for (int c = 0; c < n; ++c) {
    const Vec6<T> q = random_q<T>(rng);
    const Pose<T> X = fwdkin(exact, q);
    const auto sol = solver.solve(X.R, X.p);
    bool hit = false;
    for (int i = 0; i < 8; ++i) {
      if (sol.is_ls[i]) continue;
      const double miss = double((fwdkin(exact, sol.sol[i].q).p - X.p).norm());
      CHECK(miss <= pose_tol * size && sol.sol[i].converged, "case %d branch %d: %g m", c, i,
            miss);
      double e = 0;
      for (int j = 0; j < 6; ++j)
        e = std::max(e, double(std::abs(wrap_to_pi(sol.sol[i].q[j] - q[j]))));
      hit = hit || e < joint_tol;
      for (int k = 0; k < i; ++k) {
        double gap = 0;
        for (int j = 0; j < 6; ++j)
          gap = std::max(gap, double(std::abs(wrap_to_pi(sol.sol[i].q[j] - sol.sol[k].q[j]))));
        CHECK(sol.is_ls[k] || gap >= double(solver.options().same_tol),
              "case %d: branches %d and %d coincide", c, k, i);
      }
    }
    found += hit;
  }
  CHECK(found >= least * n, "generating q found for %d of %d poses", found, n);
  std::printf("calibrated<%s>: generating q found for %d of %d poses\n",
              sizeof(T) == 8 ? "double" : "float", found, n);
}

// The lanes arithmetic on SIMD lanes against the same code on one scalar lane: frames and the
// Levenberg-Marquardt result bit for bit, and NearFamilySolver::solve (the branches side by
// side) against solve_branch (one scalar lane) for every branch.
void test_lanes_match_scalar() {
  using P = lanes::Pack<double>;
  constexpr int W = P::size;
  std::mt19937 rng(29);
  std::normal_distribution<double> N(0.0, 1.0);
  Vec6d alpha, a, d, theta;
  alpha << 1.5711, 0.003, -0.002, 1.5699, -1.5702, 0.001;
  a << 0.001, -0.4251, -0.3921, 0.0005, -0.001, 0.0;
  d << 0.1626, 0.002, -0.001, 0.1332, 0.0996, 0.0998;
  theta << 0.001, -0.002, 0.0015, 0.0, 0.002, -0.001;
  const Kinematics<double> exact = dh_to_kin(alpha, a, d, theta);
  double frame_gap = 0, q_gap = 0;
  for (int c = 0; c < 200; ++c) {
    alignas(64) double buf[6][W];
    Vec6d q[W];
    for (int l = 0; l < W; ++l) {
      q[l] = random_q<double>(rng);
      for (int j = 0; j < 6; ++j) buf[j][l] = q[l][j];
    }
    lanes::Joints<double> ql;
    for (int j = 0; j < 6; ++j) ql[j] = P::load(buf[j]);
    const auto fl = lanes::frames(exact, ql);
    alignas(64) double px[W];
    fl.tool.p.x.store(px);
    for (int l = 0; l < W; ++l)
      frame_gap = std::max(frame_gap, std::abs(px[l] - frames(exact, q[l]).tool.p.x()));
    // Refine from starts 0.01 rad off, both ways.
    const Pose<double> X = fwdkin(exact, q[0]);
    for (int l = 0; l < W; ++l) {
      for (int j = 0; j < 6; ++j) buf[j][l] = q[0][j] + 0.01 * N(rng);
    }
    for (int j = 0; j < 6; ++j) ql[j] = P::load(buf[j]);
    const auto rl = lanes::refine(exact, X.R, X.p, ql, P::all(50.0), 1e-12, 1e-12);
    alignas(64) double out[6][W], conv[W];
    for (int j = 0; j < 6; ++j) rl.q[j].store(out[j]);
    lanes::select(rl.converged, P::all(1.0), P::all(0.0)).store(conv);
    for (int l = 0; l < W; ++l) {
      Vec6d start;
      for (int j = 0; j < 6; ++j) start[j] = buf[j][l];
      const auto r = refine(exact, X.R, X.p, start);
      CHECK(r.converged == (conv[l] != 0), "case %d lane %d: converged differs", c, l);
      for (int j = 0; j < 6; ++j) q_gap = std::max(q_gap, std::abs(wrap_to_pi(out[j][l]) - r.q[j]));
    }
  }
  CHECK(frame_gap == 0 && q_gap == 0, "lanes differ: frames %g m, refine %g rad", frame_gap,
        q_gap);
  const NearFamilySolver<URFamily, double> solver(exact);
  int compared = 0;
  for (int c = 0; c < 300; ++c) {
    const Pose<double> X = fwdkin(exact, random_q<double>(rng));
    const auto all = solver.solve(X.R, X.p);
    for (int b = 0; b < 8; ++b) {
      const auto one = solver.solve_branch(X.R, X.p, b);
      if (all.is_ls[b] || one.second) continue;
      double gap = 0;
      for (int j = 0; j < 6; ++j)
        gap = std::max(gap, std::abs(wrap_to_pi(all.sol[b].q[j] - one.first.q[j])));
      CHECK(gap <= 1e-9, "case %d branch %d: solve and solve_branch differ by %g", c, b, gap);
      ++compared;
    }
  }
  CHECK(compared > 1500, "only %d solutions compared", compared);
}

// Roots as a constant centre +- the spread (lanes::from_centre, how the families take q3, q5
// and the SRS's q2, q4, q6 from one atan2): each angle within 4 ulp of pi of the atan2 of
// its (cos, sin) root, the per-lane choice the same bits as the fixed one, and a
// least-squares lane's two roots one number, on both sides of reach (b > |A|: delta 0;
// b < -|A|: delta pi, where centre - pi would be the same angle as centre + pi but not the
// same number). Subproblem 4 with constant A, and the cone.
void test_roots_from_centre() {
  using Pk = lanes::Pack<double>;
  constexpr int W = Pk::size;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0;
  int twins_differ = 0, masks_differ = 0, ls_lanes = 0;
  const Pk set = lanes::less_equal(Pk::all(0.0), Pk::all(0.0)), clear = lanes::less(Pk::all(1.0), Pk::all(0.0));
  const auto check_roots = [&](double centre, const lanes::Roots<double, Pk::Packet>& r) {
    std::array<Pk, 3> y{r.spread.s, r.r[0].s, r.r[1].s}, x{r.spread.c, r.r[0].c, r.r[1].c}, a;
    lanes::atan2_lanes(y, x, a);  // delta, and each root's own angle
    alignas(64) double lane[2][W], masked[2][W], want[2][W], ls[W];
    for (int k = 0; k < 2; ++k) {
      lanes::from_centre(centre, a[0], r.ls, k).store(lane[k]);
      lanes::from_centre(centre, a[0], r.ls, k ? set : clear).store(masked[k]);
      a[1 + k].store(want[k]);
    }
    r.ls.store(ls);
    for (int l = 0; l < W; ++l) {
      const bool is_ls = std::isnan(ls[l]);  // a mask lane: every bit set, or 0
      ls_lanes += is_ls;
      if (is_ls) twins_differ += lane[0][l] != lane[1][l];
      for (int k = 0; k < 2; ++k) {
        masks_differ += masked[k][l] != lane[k][l];
        worst = std::max(worst, std::abs(wrap_to_pi(lane[k][l] - want[k][l])));
      }
    }
  };
  for (int c = 0; c < 2000; ++c) {
    const double a_s = U(rng), a_c = U(rng), norm_A = std::hypot(a_s, a_c);
    alignas(64) double b[W];
    for (int l = 0; l < W; ++l) b[l] = norm_A * (l % 4 == 0 ? 1.5 * U(rng) : l % 4 == 1 ? -1.2 : U(rng));
    check_roots(std::atan2(a_s, a_c), lanes::sp4(Pk::all(a_s), Pk::all(a_c), Pk::load(b), Pk::all(1e-14)));
    const Vec3d k = Vec3d(U(rng), U(rng), U(rng)).normalized(), h = Vec3d(U(rng), U(rng), U(rng)).normalized();
    const Vec3d u = Vec3d(U(rng), U(rng), U(rng)).normalized();
    const lanes::Cone<double> cone(k, h, u);
    alignas(64) double cos_phi[W], sin2_phi[W];
    for (int l = 0; l < W; ++l) {
      cos_phi[l] = l % 4 == 1 ? -1.0 : l % 4 == 2 ? 1.0 : U(rng);  // the ends: least-squares or tangent
      sin2_phi[l] = 1 - cos_phi[l] * cos_phi[l];
    }
    check_roots(cone.centre(), cone.solve(Pk::load(cos_phi), Pk::load(sin2_phi)));
  }
  CHECK(worst <= 4 * 4.5e-16, "from_centre: an angle %g rad from its root's atan2", worst);
  CHECK(masks_differ == 0, "from_centre: %d per-lane choices differ from the fixed ones", masks_differ);
  CHECK(twins_differ == 0 && ls_lanes > 1000, "from_centre: %d of %d least-squares twins differ",
        twins_differ, ls_lanes);
}

// The calibrated solver's branch check takes each branch's sides (the signs of its singular
// measures) from one regular pose: they must hold at every pose, on every preset.
void test_branch_sides() {
  for (const auto& model : robots::ur_models) {
    const Kinematics<double> kin = robots::ur_kin<double>(model);
    const NearFamilySolver<URFamily, double> solver(kin, kin);
    std::mt19937 rng(23);
    int wrong = 0;
    for (int c = 0; c < 2000; ++c) {
      const Pose<double> X = fwdkin(kin, random_q<double>(rng));
      const auto Q = ur_ik(kin, X.R, X.p);
      for (int b = 0; b < 8; ++b) {
        if (Q.is_ls[b]) continue;
        const auto m = URFamily::measures(kin, lanes::one_lane(Q[b]), arm_size(kin));
        const auto& side = solver.side(b);
        const auto differs = [](double x, double y) { return std::abs(x) > 1e-9 && (x > 0) != (y > 0); };
        for (int k = 0; k < 3; ++k) wrong += differs(m[k].v, side[k]);
      }
    }
    CHECK(wrong == 0, "%s: %d solutions on the other side of their branch", model.name.data(),
          wrong);
  }
}

// The seed's singular pose q = 0 (UR5e): all 8 solutions, q = 0 among the exact ones. The
// elbow is at its fold there, where q3 moves as the square root of the rounding in the pose:
// 3e-8 rad in double, 7e-4 in float (sqrt of each epsilon, times the arm's lengths).
template <typename T> void test_zero_pose(double joint_tol, double pose_tol) {
  const Kinematics<T> kin = robots::ur5e<T>();
  const Pose<T> X = fwdkin(kin, Vec6<T>(Vec6<T>::Zero()));
  const auto Q = ur_ik(kin, X.R, X.p);
  double best = 1e9;
  for (int i = 0; i < 8; ++i)
    if (!Q.is_ls[i]) {
      best = std::min(best, double(Q[i].cwiseAbs().maxCoeff()));
      CHECK(pose_error(fwdkin(kin, Q[i]), X) <= pose_tol, "q = 0 solution %d: pose error %g",
            i, pose_error(fwdkin(kin, Q[i]), X));
    }
  CHECK(best <= joint_tol, "q = 0 missed by %g rad", best);
}

// atan2_array over the whole plane: its error against long double atan2 in ulp of the result,
// for 2^20 inputs of every magnitude and sign, and near the octant and reduction boundaries
// (|y| = |x|, |y| = tan(pi/8) |x|); then the special values it documents.
template <typename T> void test_atan2(double max_ulp) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> U(-1.0, 1.0), E(-30.0, 30.0);
  using A = Eigen::Array<T, 32, 1>;
  double worst = 0;
  for (int batch = 0; batch < (1 << 15); ++batch) {
    A y, x;
    for (int j = 0; j < 32; ++j) {
      double yy = U(rng), xx = U(rng);
      switch ((batch + j) % 4) {
        case 1: yy *= std::pow(10.0, E(rng)), xx *= std::pow(10.0, E(rng)); break;
        case 2: xx = (j % 2 ? 1 : -1) * yy * (1 + 1e-7 * U(rng)); break;
        case 3: xx = yy / (0.41421356237309505 * (1 + 1e-6 * U(rng))); break;
      }
      y[j] = T(yy), x[j] = T(xx);
    }
    const A a = atan2_array(y, x);
    for (int j = 0; j < 32; ++j) {
      const long double ref = std::atan2(static_cast<long double>(y[j]),
                                         static_cast<long double>(x[j]));
      const T r = T(ref);
      const double ulp = double(std::nextafter(std::abs(r), std::numeric_limits<T>::max()) -
                                std::abs(r));
      worst = std::max(worst, double(std::abs(static_cast<long double>(a[j]) - ref)) / ulp);
    }
  }
  CHECK(worst <= max_ulp, "atan2_array max error %.3f ulp", worst);
  std::printf("atan2_array<%s>: max error %.2f ulp\n", sizeof(T) == 8 ? "double" : "float",
              worst);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  A y = A::Constant(T(1)), x = A::Constant(T(1));
  y[0] = nan, x[1] = nan, y[2] = 0, x[2] = 0, y[3] = 0, x[3] = -1, y[4] = -1, x[4] = 0;
  const A a = atan2_array(y, x);
  CHECK(std::isnan(a[0]) && std::isnan(a[1]), "NaN in must give NaN: %g %g", double(a[0]),
        double(a[1]));
  CHECK(a[2] == T(0) && a[3] == pi<T>() && a[4] == -pi<T>() / 2, "special values %g %g %g",
        double(a[2]), double(a[3]), double(a[4]));
}

// sin and cos of 2^20 angles against long double: uniform in [-2pi, 2pi], within 1e-9 of
// a multiple of pi/2 (where the reduction cancels most of x), and up to 100 rad.
template <typename T> void test_sincos(double max_ulp) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  using A = Eigen::Array<T, 32, 1>;
  const auto ulp_error = [](T value, long double ref) {
    const T r = T(ref);
    const double ulp = double(std::nextafter(std::abs(r), std::numeric_limits<T>::max()) -
                              std::abs(r));
    return double(std::abs(static_cast<long double>(value) - ref)) / ulp;
  };
  double worst = 0;
  for (int batch = 0; batch < (1 << 15); ++batch) {
    A x, s, c;
    for (int j = 0; j < 32; ++j) {
      double xx = 6.283185307179586 * U(rng);
      switch ((batch + j) % 3) {
        case 1: xx = std::round(4 * U(rng)) * 1.5707963267948966 + 1e-9 * U(rng); break;
        case 2: xx = 100 * U(rng); break;
      }
      x[j] = T(xx);
    }
    sincos_array(x, s, c);
    for (int j = 0; j < 32; ++j) {
      const long double xl = static_cast<long double>(x[j]);
      worst = std::max({worst, ulp_error(s[j], std::sin(xl)), ulp_error(c[j], std::cos(xl))});
    }
  }
  CHECK(worst <= max_ulp, "sincos_array max error %.3f ulp", worst);
  std::printf("sincos_array<%s>: max error %.2f ulp\n", sizeof(T) == 8 ? "double" : "float",
              worst);
  A x = A::Zero(), s, c;
  x[1] = std::numeric_limits<T>::quiet_NaN(), x[2] = -T(0);
  sincos_array(x, s, c);
  CHECK(s[0] == T(0) && c[0] == T(1) && std::isnan(s[1]) && std::isnan(c[1]) && c[2] == T(1),
        "special values: sin 0 = %g, cos 0 = %g", double(s[0]), double(c[0]));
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

// The presets are UR's DH chains: dh_to_kin + URFamily::form gives the same FK.
template <typename T> void test_presets_match_dh(double tol) {
  const T h = pi<T>() / 2;
  const Vec6<T> alpha = (Vec6<T>() << h, 0, 0, h, -h, 0).finished();
  for (const auto& m : robots::ur_models) {
    const Vec6<T> a = (Vec6<T>() << 0, T(m.a2), T(m.a3), 0, 0, 0).finished();
    const Vec6<T> d = (Vec6<T>() << T(m.d1), 0, 0, T(m.d4), T(m.d5), T(m.d6)).finished();
    const Kinematics<T> dh = URFamily::form(dh_to_kin(alpha, a, d, Vec6<T>(Vec6<T>::Zero()))).kin;
    const Kinematics<T> preset = robots::ur_kin<T>(m);
    std::mt19937 rng(5);
    for (int c = 0; c < 100; ++c) {
      const Vec6<T> q = random_q<T>(rng);
      CHECK(pose_error(fwdkin(dh, q), fwdkin(preset, q)) <= tol, "%s case %d", m.name.data(), c);
    }
  }
}

// ik_closest's choice: shifts toward the seed within the limits, open sides, infeasible rows,
// exact rows before least-squares ones.
void test_closest() {
  const double inf = std::numeric_limits<double>::infinity(), tp = 2 * 3.141592653589793;
  Vec6d q, seed, lo, hi, out;
  q << 0.5, -3.0, 1.0, 0.0, 2.0, -1.0;
  seed << 0.5 + 2 * tp, 3.0, 1.0, 0.1, 2.0, -1.0;
  lo << -inf, -tp, -10, -1, 1.9, -1.0;
  hi << 3 * tp, tp, 10, 1, inf, -1.0;
  const bool fits = nearest_shift<double, 6>(q, seed, lo, hi, out);
  CHECK(fits, "a shift fits every joint");
  CHECK(std::abs(out[0] - (0.5 + 2 * tp)) < 1e-12 && std::abs(out[1] - (-3.0 + tp)) < 1e-12 &&
            out[3] == 0.0 && out[5] == -1.0,
        "shifted %g %g %g %g", out[0], out[1], out[3], out[5]);
  hi[3] = -0.5;  // joint 4 at 0 has no shift within [-1, -0.5]
  const bool fits_now = nearest_shift<double, 6>(q, seed, lo, hi, out);
  CHECK(!fits_now && out == q, "an infeasible row");
  hi[3] = 1;
  double Q[12];
  for (int j = 0; j < 6; ++j) Q[j] = q[j], Q[6 + j] = seed[j];
  const bool ls[2] = {false, true};  // row 1 is the seed itself but least-squares
  const auto c = closest<double, 6>(Q, ls, 2, seed, lo, hi, JointMetric::l2, Vec6d::Ones());
  CHECK(c.branch == 0 && !c.is_ls, "the exact row wins: branch %d", c.branch);
  const bool all_ls[2] = {true, true};
  const auto d = closest<double, 6>(Q, all_ls, 2, seed, lo, hi, JointMetric::linf, Vec6d::Ones());
  CHECK(d.branch == 1 && d.is_ls && d.distance == 0.0, "the nearest least-squares row: %d", d.branch);
}

// The 7R searches' values on SIMD lanes (limited_distance_lanes, largest_turn_lanes) give
// the scalar functions' bits, lane by lane, on rows inside, beyond and across the limits (a
// turn and more, an open side), NaN and infinite rows, for every metric.
template <typename T> void test_closest_lanes() {
  using Pk = lanes::Pack<T>;
  using Q = VecN<T, 7>;
  constexpr int W = Pk::size;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  std::mt19937 rng(23);
  std::uniform_real_distribution<T> U(T(-8), T(8)), u(T(0), T(1));
  Q seed, lower, upper, w;
  for (int j = 0; j < 7; ++j) seed[j] = U(rng), lower[j] = -T(0.5) - T(0.6) * T(j), upper[j] = T(0.4) * T(j);
  lower[2] = -inf, upper[4] = inf, upper[5] = lower[5] + T(7);  // open sides, a turn and more
  w << T(1), T(0.5), T(2), T(1), T(1.5), T(1), T(0.25);
  const T outside = T(2) * distance_bound<T, 7>(seed, lower, upper, w);
  int same = 0, total = 0, edges = 0, edges_right = 0;
  for (int pass = 0; pass < 200; ++pass) {
    std::array<Q, W> a, b;
    alignas(64) std::array<std::array<T, W>, 7> qa, qb;
    for (int l = 0; l < W; ++l) {
      for (int j = 0; j < 7; ++j) {
        const T span = u(rng) < T(0.5) ? upper[j] - lower[j] : T(16);
        a[l][j] = std::isfinite(span) ? lower[j] + span * u(rng) - T(0.1) : U(rng);
        b[l][j] = a[l][j] + (u(rng) - T(0.5)) * T(8);
      }
      for (int j = 0; j < 7; ++j)  // on a limit, a turn or so away, within the shifts' slack
        if (u(rng) < T(0.1) && std::isfinite(upper[j]))
          a[l][j] = upper[j] + T(2) * pi<T>() * T(int(3 * u(rng)) - 1) + T(2e-12) * (u(rng) - T(0.5));
      if (u(rng) < T(0.05)) a[l][int(7 * u(rng)) % 7] = nan;
      if (u(rng) < T(0.05)) b[l][int(7 * u(rng)) % 7] = inf;
      for (int j = 0; j < 7; ++j) qa[j][l] = a[l][j], qb[j][l] = b[l][j];
    }
    std::array<Pk, 7> pa, pb;
    for (int j = 0; j < 7; ++j) pa[j] = Pk::load(qa[j].data()), pb[j] = Pk::load(qb[j].data());
    alignas(64) std::array<T, W> turn, dist;
    largest_turn_lanes<T, 7>(pa.data(), pb.data()).store(turn.data());
    for (int l = 0; l < W; ++l) {
      const T t = largest_turn<T, 7>(a[l], b[l]);
      same += (t == turn[l]) || (t != t && turn[l] != turn[l]);
      ++total;
    }
    for (const JointMetric m : {JointMetric::l1, JointMetric::l2, JointMetric::linf}) {
      limited_distance_lanes<T, 7>(pa.data(), seed, lower, upper, m, w, outside).store(dist.data());
      for (int l = 0; l < W; ++l) {
        const T d = limited_distance<T, 7>(a[l], seed, lower, upper, m, w, outside, nullptr);
        same += (d == dist[l]) || (d != d && dist[l] != dist[l]);
        ++total;
      }
    }
    // The edge's signed angle: the same values beside it; negative exactly where a shift
    // fits; limit_edge's bits; moving one joint by dq moves it by at most |dq|.
    const int j_moved = pass % 7;
    const T dq = T(1e-3) * (u(rng) - T(0.5));
    std::array<Pk, 7> pc = pa;
    pc[j_moved] = pc[j_moved] + Pk::all(dq);
    alignas(64) std::array<T, W> with_edge, g, g_moved;
    Pk edge, edge_moved;
    const JointMetric l2 = JointMetric::l2;
    limited_distance_lanes<T, 7>(pa.data(), seed, lower, upper, l2, w, outside, &edge).store(with_edge.data());
    limited_distance_lanes<T, 7>(pc.data(), seed, lower, upper, l2, w, outside, &edge_moved);
    limited_distance_lanes<T, 7>(pa.data(), seed, lower, upper, l2, w, outside).store(dist.data());
    edge.store(g.data()), edge_moved.store(g_moved.data());
    for (int l = 0; l < W; ++l) {
      if (!a[l].allFinite()) continue;
      ++edges;
      const bool fits = with_edge[l] < outside;
      const T lipschitz = std::abs(dq) * T(1.0001) + T(64) * std::numeric_limits<T>::epsilon();
      edges_right += with_edge[l] == dist[l] && (g[l] < T(0)) == fits && g[l] != T(0) &&
                     g[l] == limit_edge<T, 7>(a[l], lower, upper, fits) && std::abs(g_moved[l] - g[l]) <= lipschitz;
    }
  }
  CHECK(same == total, "lanes against scalar: %d of %d values the same", same, total);
  CHECK(edges > 100 && edges_right == edges, "the edge's signed angle: %d of %d right", edges_right, edges);
}

// Brent's search: a smooth minimum inside the bracket in a few evaluations (parabolas), a kink
// by golden sections alone, a function that falls to an end of the bracket, and one whose
// least is where it turns infinite (a joint leaving its limits): each found to the tolerance.
void test_brent() {
  const double inf = std::numeric_limits<double>::infinity(), tol = 4e-12;
  const auto run = [&](auto f, double lo, double hi, double x0, bool parabolic, int& evals) {
    Brent<double> s(lo, hi, x0, f(x0), tol, parabolic);
    double x;
    for (evals = 0; evals < 200 && s.propose(x); ++evals) s.take(f(x));
    return s.x;
  };
  int n_smooth, n_golden, n_kink, n_end, n_edge;
  const auto smooth = [](double x) { return 1 + (x - 0.3) * (x - 0.3) + 0.1 * std::pow(x - 0.3, 3); };
  const double x_smooth = run(smooth, -1.0, 1.0, 0.0, true, n_smooth);
  const double x_golden = run(smooth, -1.0, 1.0, 0.0, false, n_golden);
  // (x to 1e-7: past sqrt(eps) the function's rounding hides the minimum from both; the
  // parabolas stop there, where three points and the best differ by rounding alone)
  CHECK(std::abs(x_smooth - 0.3) < 1e-7 && std::abs(x_golden - 0.3) < 1e-7 && n_smooth <= 12 &&
            4 * n_smooth < n_golden && smooth(x_smooth) - 1 <= 4e-16,
        "smooth: x %.17g in %d evaluations (golden sections %d)", x_smooth, n_smooth, n_golden);
  // A shallow minimum (curvature 1e-6): rounding hides it within 1.5e-5, and the search must
  // not stop short of that by taking values that differ by rounding for a minimum.
  int n_flat;
  const auto flat = [](double x) { return 1 + 1e-6 * (x - 0.3) * (x - 0.3); };
  const double x_flat = run(flat, -1.0, 1.0, 0.0, true, n_flat);
  CHECK(std::abs(x_flat - 0.3) < 1e-4 && flat(x_flat) - 1 <= 4e-16, "shallow: x - 0.3 = %g in %d",
        x_flat - 0.3, n_flat);
  const double x_kink = run([](double x) { return std::abs(x - 0.3); }, -1.0, 1.0, 0.0, false, n_kink);
  CHECK(std::abs(x_kink - 0.3) <= 4 * tol && n_kink <= 60, "kink: x - 0.3 = %g in %d", x_kink - 0.3, n_kink);
  const double x_end = run([](double x) { return x; }, -1.0, 1.0, 0.0, true, n_end);
  CHECK(x_end + 1 <= 4 * tol, "falling to the end: x + 1 = %g in %d", x_end + 1, n_end);
  const double x_edge = run([&](double x) { return x < 0.2 ? inf : (x - 0.1) * (x - 0.1); }, -1.0, 1.0,
                            0.5, true, n_edge);
  CHECK(x_edge >= 0.2 && x_edge - 0.2 <= 4 * tol, "least at the edge of the finite: x - 0.2 = %g in %d",
        x_edge - 0.2, n_edge);
  // An edge with its signed angle g (a joint past its limit at 0.2 + 0.1 sin: beyond it f
  // jumps to 10 plus the violation): regula falsi closes on it, with parabolas or golden
  // sections; without g the same search takes golden sections to it. And a minimum inside,
  // next to the edge, is not taken for it.
  const auto g = [](double x) { return 0.2 + 0.1 * std::sin(x) - x; };  // edge at 0.2222...
  for (const bool parabolic : {true, false}) {
    int n_g, n_plain;
    const auto near_edge = [&](double x0, double x_min, bool with_g, int& evals) {
      const auto f = [&](double x) { return g(x) > 0 ? 10 + g(x) : (x - x_min) * (x - x_min); };
      Brent<double> s(-1.0, 1.0, x0, f(x0), tol, parabolic);
      double x;
      for (evals = 0; evals < 200 && s.propose(x); ++evals) s.take(f(x), with_g ? g(x) : std::nan(""));
      return s;
    };
    const Brent<double> s_g = near_edge(0.6, 0.0, true, n_g), s_plain = near_edge(0.6, 0.0, false, n_plain);
    CHECK(g(s_g.x) <= 0 && s_g.x - s_g.a <= 4 * tol && std::abs(s_g.x - s_plain.x) <= 4 * tol && n_g <= 20 &&
              n_plain >= 40,
          "an edge (parabolas %d): x %.17g in %d evaluations, %.17g in %d without g", int(parabolic), s_g.x, n_g,
          s_plain.x, n_plain);
    int n_inside;  // (f falls from x0 toward the edge, then rises again 0.03 before it)
    const Brent<double> s_in = near_edge(0.6, 0.25, true, n_inside);
    CHECK(std::abs(s_in.x - 0.25) < 1e-7, "a minimum beside the edge (parabolas %d): x - 0.25 = %g in %d",
          int(parabolic), s_in.x - 0.25, n_inside);
  }
}

// The 7R searches' sweep (branch_sweep.hpp) on one-joint branches: a fold placed within the
// interval over 2^depth, a fast turn split until each part turns by at most tau, and a window
// within the limits a tenth of the step wide, between two samples, found by a dip's search.
void test_branch_sweep() {
  using Vec1d = VecN<double, 1>;
  using S = BranchSample<double, 1>;
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  std::array<S, 63> fine;
  auto fold = [&](double x, S& s) { s = {x, Vec1d::Constant(x < 0.3 ? x : nan), x < 0.3, x < 0.3 ? x : inf}; };
  const int n_fold = subdivide<double, 1>(S{0, Vec1d::Zero(), true, 0}, S{1, Vec1d::Constant(nan), false, inf},
                                          10.0, 6, fold, fine.data());
  double last_row = 0, first_none = 1;  // the samples either side of the fold
  for (int i = 0; i < n_fold; ++i) {
    if (fine[i].row) last_row = std::max(last_row, fine[i].x);
    else first_none = std::min(first_none, fine[i].x);
  }
  CHECK(n_fold == 6 && last_row < 0.3 && first_none > 0.3 && first_none - last_row == 1.0 / 64,
        "a fold: %d samples, bracketed by [%g, %g]", n_fold, last_row, first_none);
  auto fast = [&](double x, S& s) { s = {x, Vec1d::Constant(10 * x), true, 0}; };
  const int n_fast = subdivide<double, 1>(S{0, Vec1d::Zero(), true, 0}, S{1, Vec1d::Constant(10), true, 0}, 1.0, 6,
                                          fast, fine.data());
  bool even = true;  // 16 parts of 1/16, each turning 0.625 rad
  for (int i = 0; i < n_fast; ++i) even = even && fine[i].x == (i + 1) / 16.0;
  CHECK(n_fast == 15 && even, "a fast turn: %d samples", n_fast);
  // q = x within [0.52, 0.53], samples 0.1 apart (0.5 and 0.6 either side, out of it).
  const double outside = 10, seed = 0.9;
  const Vec1d lower = Vec1d::Constant(0.52), upper = Vec1d::Constant(0.53);
  const auto value = [&](double x) {
    const Vec1d q = Vec1d::Constant(x);
    const double v = limit_violation<double, 1>(q, lower, upper);
    return v > 0 ? outside + v : std::abs(x - seed);
  };
  std::array<S, 11> coarse;
  for (int k = 0; k <= 10; ++k) coarse[k] = {k / 10.0, Vec1d::Constant(k / 10.0), true, value(k / 10.0)};
  auto line = [&](double x, S& s) { s = {x, Vec1d::Constant(x), true, value(x)}; };
  SearchStarts<double, 64> minima, dips;
  branch_starts<6>(coarse.data(), 11, false, 0.0, 0.25, outside, 0, line, minima, dips);
  CHECK(minima.n == 0 && dips.n == 1 && dips.s[0].x == 0.5 && dips.s[0].lo == 0.4 && dips.s[0].hi == 0.6,
        "the window's dip: %d minima, %d dips", minima.n, dips.n);
  if (dips.n != 1) return;
  const SearchStart<double> st = dips.s[0];
  Brent<double> search(st.lo, st.hi, st.x, st.f, 4e-12, false);
  double x;
  for (int it = 0; it < 64 && !dip_exhausted(search, st.slope, outside) && search.propose(x); ++it)
    search.take(value(x));
  CHECK(std::abs(search.x - 0.53) <= 2e-11, "the window's nearest point to the seed: x - 0.53 = %g",
        search.x - 0.53);
}

// FineSamples: breadth first, every sample subdivide takes on each branch of a cyclic sweep
// and no other, a level's asked for together; branch_starts reading them, or taking them in
// order without the bisection (Between), finds what it finds solving each sample itself.
// Branch 0 turns fast (q = 3 sin x), branch 1 has a row on [1, 4] only (two folds).
void test_fine_samples() {
  using Vec1d = VecN<double, 1>;
  using S = BranchSample<double, 1>;
  constexpr int M = 2, K = 8;
  const double two_pi = 2 * 3.141592653589793, tau = 0.25, outside = 100, nan = std::nan("");
  const auto at = [&](int b, double x, S& s) {
    const double r = std::remainder(x, two_pi), u = r < 0 ? r + two_pi : r;  // x in [0, 2 pi)
    const bool row = b == 0 || (u >= 1 && u <= 4);
    const double q = b == 0 ? 3 * std::sin(x) : row ? u : nan;
    s = {x, Vec1d::Constant(q), row, row ? std::abs(q - 0.5) : std::numeric_limits<double>::infinity()};
  };
  std::array<S, M * K> c;
  for (int k = 0; k < K; ++k)
    for (int b = 0; b < M; ++b) at(b, two_pi * k / K, c[K * b + k]);
  std::array<double, M * K> turns;
  sweep_turns<double, 1, M, K>(c, true, turns);
  FineSamples<double, 1, M, 512> fine;
  int levels = 0, asked = 0;
  const auto solve = [&](int n, const int* b, const double* x, S* out) {
    ++levels, asked += n;
    for (int i = 0; i < n; ++i) at(b[i], x[i], out[i]);
  };
  fine.fill<K>(c, turns, true, two_pi, tau, 6, solve);
  int direct = 0, found = 0, missed = 0, given = 0;
  bool same_starts = true;
  for (int b = 0; b < M; ++b) {
    const auto solved = [&](double x, S& s) { ++direct, at(b, x, s); };
    const auto looked_up = [&](double x, S& s) {
      const S* f = fine.find(b, x);
      if (f) ++found, s = *f;
      else ++missed, at(b, x, s);
    };
    // and given out in order, without the bisection (FineSamples::Between)
    double last_x = -1e9;
    bool in_order = true;
    auto taken = [&](const S& s) { in_order = in_order && s.x > last_x, last_x = s.x, ++given; };
    auto between = fine.between(b, taken);
    SearchStarts<double, 64> m1, d1, m2, d2, m3, d3;
    branch_starts<6>(c.data() + K * b, K, true, two_pi, tau, outside, b, solved, m1, d1, turns.data() + K * b);
    branch_starts<6>(c.data() + K * b, K, true, two_pi, tau, outside, b, looked_up, m2, d2, turns.data() + K * b);
    branch_starts_between<6>(c.data() + K * b, K, true, two_pi, outside, b, between, m3, d3);
    for (const auto* mx : {&m2, &m3}) {
      same_starts = same_starts && m1.n == mx->n;
      for (int i = 0; same_starts && i < m1.n; ++i) same_starts = m1.s[i].x == mx->s[i].x && m1.s[i].f == mx->s[i].f;
    }
    for (const auto* dx : {&d2, &d3}) {
      same_starts = same_starts && d1.n == dx->n;
      for (int i = 0; same_starts && i < d1.n; ++i) same_starts = d1.s[i].x == dx->s[i].x && d1.s[i].f == dx->s[i].f;
    }
    same_starts = same_starts && in_order;
  }
  CHECK(direct > 20 && found == direct && missed == 0 && fine.n == direct && given == direct && asked == direct &&
            levels <= 6 && fine.complete && same_starts,
        "fine samples: %d solved alone, %d found (%d missed), %d given out, of %d in %d levels, same starts %d",
        direct, found, missed, given, fine.n, levels, int(same_starts));
  FineSamples<double, 1, M, 32> little;  // room for less than the sweep needs: not complete
  little.fill<K>(c, turns, true, two_pi, tau, 6, solve);
  CHECK(little.n == 32 && !little.complete, "fine samples with room for 32: %d, complete %d", little.n,
        int(little.complete));
}

// A pose a half-turn away has no rotation axis in R_0T R^T - (R_0T R^T)^T: its error is pi,
// never zero (a refinement would have called it converged).
void test_half_turn_error() {
  const Kinematics<double> kin = robots::ur5e<double>();
  Vec6d q;
  q << 0.3, -1.0, 1.0, -0.5, 1.0, 0.2;
  const Pose<double> X = fwdkin(kin, q);
  const Mat3d flipped = X.R * rot<double>(Vec3d::UnitX(), 3.141592653589793);
  Mat3d exact_flip = X.R;
  exact_flip.col(1) = -X.R.col(1), exact_flip.col(2) = -X.R.col(2);  // exactly a half-turn
  for (const Mat3d& target : {flipped, exact_flip}) {
    const auto r = refine(kin, target, X.p, q, 1e-12, 1e-12, 0);  // no step: the start's error
    CHECK(!r.converged && r.orientation_error > 3.0, "a half-turn: error %g, converged %d",
          r.orientation_error, int(r.converged));
  }
}

// The quartic's real roots against roots known in long double: the error of each, in units
// of eps times its condition number sum |a_i| |r|^i / |p'(r)|, stays a small constant.
template <typename T> void test_quartic(double max_units) {
  std::mt19937 rng(41);
  std::normal_distribution<double> N(0, 1);
  double worst = 0;
  int wrong_count = 0;
  for (int c = 0; c < 20000; ++c) {
    std::array<long double, 4> r;
    for (auto& x : r) x = N(rng);
    std::sort(r.begin(), r.end());
    const long double s = N(rng);
    // s (x - r0)(x - r1)(x - r2)(x - r3), coefficients rounded to T
    std::array<long double, 5> a = {s, 0, 0, 0, 0};  // descending, built up root by root
    for (int k = 0; k < 4; ++k)
      for (int i = k + 1; i >= 1; --i) a[i] -= r[k] * a[i - 1];
    const auto roots = quartic_real_roots<T>(T(a[0]), T(a[1]), T(a[2]), T(a[3]), T(a[4]));
    if (roots.size() != 4) {
      ++wrong_count;
      continue;
    }
    for (int i = 0; i < 4; ++i) {
      long double dp = s, scale = 0, ar = std::fabs(r[i]);
      for (int j = 0; j < 4; ++j)
        if (j != i) dp *= r[i] - r[j];
      for (int k = 0; k < 5; ++k) scale = scale * ar + std::fabs(T(a[k]));
      const double cond = double(scale / std::fabs(dp));
      worst = std::max(worst, double(std::fabs(roots[i] - r[i])) /
                                  (cond * double(std::numeric_limits<T>::epsilon())));
    }
  }
  // Four simple real roots rounded into T may turn into a close complex pair: rare.
  CHECK(wrong_count <= 20, "quartic: %d of 20000 lost real roots", wrong_count);
  CHECK(worst <= max_units, "quartic: error %g eps times the condition number", worst);
}

// SP5 and SP6 on exact problems built from known angles: every solution exact (no is_ls;
// in float, where building the problem already rounds at the tolerance's scale, at most
// max_flagged), its residual within res_tol of the problem's lengths, the known angles
// among them.
template <typename T> void test_sp56(double res_tol, double angle_tol, int max_flagged, int n) {
  std::mt19937 rng(43);
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(-3.141592653589793, 3.141592653589793);
  auto vec = [&] { return Vec3<T>(T(N(rng)), T(N(rng)), T(N(rng))); };
  int flagged = 0, far = 0;
  double worst5 = 0, worst6 = 0;
  for (int c = 0; c < n; ++c) {
    const Vec3<T> p0 = vec(), p1 = vec(), p3 = vec();
    const Vec3<T> k1 = vec().normalized(), k2 = vec().normalized(), k3 = vec().normalized();
    const Vec3<T> t(T(U(rng)), T(U(rng)), T(U(rng)));
    const Vec3<T> p2 = rot(k2, -t[1]) * (p0 + rot(k1, t[0]) * p1) - rot(k3, t[2]) * p3;
    const auto s5 = sp5(p0, p1, p2, p3, k1, k2, k3);
    const double scale5 = double(p0.norm() + p1.norm() + p2.norm() + p3.norm());
    double miss = 1e9;
    for (int i = 0; i < s5.size(); ++i) {
      flagged += s5.is_ls[i];
      const Vec3<T> u =
          p0 + rot(k1, s5[i][0]) * p1 - rot(k2, s5[i][1]) * (p2 + rot(k3, s5[i][2]) * p3);
      worst5 = std::max(worst5, double(u.norm()) / scale5);
      double e = 0;
      for (int j = 0; j < 3; ++j) e = std::max(e, double(std::abs(wrap_to_pi(s5[i][j] - t[j]))));
      miss = std::min(miss, e);
    }
    far += s5.size() == 0 || miss > angle_tol;

    Mat34<T> H, K, P;
    for (int i = 0; i < 4; ++i) H.col(i) = vec(), K.col(i) = vec().normalized(), P.col(i) = vec();
    auto term = [&](int i, T theta) {
      return H.col(i).dot(rot(Vec3<T>(K.col(i)), theta) * P.col(i));
    };
    const T d1 = term(0, t[0]) + term(1, t[1]), d2 = term(2, t[0]) + term(3, t[1]);
    const auto s6 = sp6(H, K, P, d1, d2);
    double scale6 = 0;
    for (int i = 0; i < 4; ++i) scale6 += double(H.col(i).norm() * P.col(i).norm());
    miss = 1e9;
    for (int i = 0; i < s6.size(); ++i) {
      flagged += s6.is_ls[i];
      const double r1 = double(term(0, s6[i][0]) + term(1, s6[i][1]) - d1);
      const double r2 = double(term(2, s6[i][0]) + term(3, s6[i][1]) - d2);
      worst6 = std::max(worst6, std::hypot(r1, r2) / scale6);
      miss = std::min(miss, std::max(double(std::abs(wrap_to_pi(s6[i][0] - t[0]))),
                                     double(std::abs(wrap_to_pi(s6[i][1] - t[1])))));
    }
    far += s6.size() == 0 || miss > angle_tol;
  }
  CHECK(flagged <= max_flagged, "sp5/sp6 exact problems: %d solutions flagged least-squares",
        flagged);
  CHECK(worst5 <= res_tol && worst6 <= res_tol, "sp5/sp6 residual %g / %g of the lengths",
        worst5, worst6);
  CHECK(far <= n / 500, "sp5/sp6: known angles missed in %d of %d problems", far, 2 * n);
}

namespace geoik { void test_srs(); }  // test_srs.cpp
namespace geoik { void test_sew_search(); }  // test_sew_search.cpp

int main() {
  test_closest();
  test_closest_lanes<double>();
  test_closest_lanes<float>();
  test_branch_sweep();
  test_fine_samples();
  test_brent();
  test_half_turn_error();
  test_no_malloc<float>();
  test_no_malloc<double>();
  test_round_trips<double>(1e-6, 1e-12, 2000);
  test_round_trips<float>(2e-2, 1e-4, 2000);
  test_zero_pose<double>(1e-6, 1e-14);
  test_zero_pose<float>(5e-3, 1e-5);
  test_nan<double>();
  test_nan<float>();
  test_families();  // test_families.cpp: the contract of every registered family
  test_srs();       // test_srs.cpp: the 7-joint SRS family
  test_sew_search();  // test_sew_search.cpp: psi on a 7R arm by the search over q7
  test_refine();
  test_calibrated<double>(1e-12, 1e-9, 0.99);
  test_calibrated<float>(8e-6, 1e-3, 0.98);
  test_branch_sides();
  test_lanes_match_scalar();
  test_roots_from_centre();
  test_branches<double>();
  test_branches<float>();
  test_atan2<double>(3.0);
  test_atan2<float>(3.0);
  test_sincos<double>(2.0);
  test_sincos<float>(2.0);
  test_presets_match_dh<double>(1e-14);
  test_presets_match_dh<float>(1e-5);
  test_quartic<double>(4.0);
  test_quartic<float>(4.0);
  test_sp56<double>(1e-14, 1e-6, 0, 20000);
  test_sp56<float>(1e-5, 2e-2, 8, 20000);
  std::printf("%d passed, %d failed\n", check::passes, check::failures);
  return check::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
