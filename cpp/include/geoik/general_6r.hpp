/// Every IK solution of a general revolute 6R arm (up to 16): Raghavan and Roth's elimination
/// in Manocha and Canny's eigenvalue form, the same method as python/geoik/general_6r.py
/// (docs/general_6r.md has the derivation, the degenerate cases and the figures).
///
/// The pose fixes axis 6 (direction l, origin p; free of q6). In joint 2's frame,
///   p_L = p_23 + R3 (p_34 + R4 (p_45 + R5 p_56)),  l_L = R3 R4 R5 h6          (q3, q4, q5)
///   p_R = R2^T (R1^T (p_06 - p_01) - p_12),          l_R = R2^T R1^T l_0      (q1, q2)
/// and the 14 scalars (p, l, p.p, p.l, p x l, (p.p) l - 2 (p.l) p) of each side have degree
/// one in each angle's (cos, sin), so each side is a table over (1, c, s) products, read off
/// exactly from 3-point grids (27 values once per arm, 9 per pose). The (q1, q2) block's left
/// null space leaves 6 equations in the 9 (q4, q5) products, linear in (cos q3, sin q3); half
/// angles x = tan((q - t)/2) and the same equations times x4 give Sigma(x3) = S0 + S1 x3 +
/// S2 x3^2 (12x12), singular at each solution. Its 24x24 companion matrix's real eigenvalues
/// are the x3 (8 of the 24 are always +-i, dropped with the other non-real ones; eigenvalues.hpp),
/// Sigma(x3)'s null vector the (x4, x5) (null_vector.hpp; for two solutions with the same or
/// nearly the same x3, the monomial members of its two-dimensional null space), a least-squares
/// solve the (q1, q2), the orientation q6; `refine` takes each to the exact kinematics, Newton
/// (`polish`) where a singular configuration near by leaves it short.
/// A special pair (1, 2) (parallel or meeting axes) makes the pencil singular: the chain is
/// then read from the tool back, or its loop closed the other way (General6R). Fixed sizes
/// throughout: no heap.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include "geoik/eigenvalues.hpp"
#include "geoik/family.hpp"
#include "geoik/householder.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/lu.hpp"
#include "geoik/null_vector.hpp"
#include "geoik/refine.hpp"
#include "geoik/rot.hpp"

namespace geoik {

/// The solutions of one pose: q[0..count), sorted lexicographically, each within 1e-12 (m
/// per arm size, rad) of the pose after refinement, its error in residual (position over arm
/// size, or orientation, the larger). formulation: the chain the eigenproblem was set up on
/// (General6R::Form); reversed: that chain reads from the tool back. degenerate: no
/// formulation had a well-conditioned eigenproblem with its roots told apart (ill: Sigma(x3)
/// nearly three null vectors at some root): q holds what every usable formulation found
/// (each exact) and may miss solutions. cond: the
/// leading matrix's condition number estimate (1-norm) of the formulation used. Where no
/// solution reaches the pose, count is 1 and least_squares true: q[0] the best of Levenberg-
/// Marquardt runs from every eigenvalue's real part (a pose past the reach has its solutions'
/// x3 as complex pairs), residual[0] its error.
template <typename T> struct General6RSolutions {
  std::array<Vec6<T>, 16> q{};
  std::array<T, 16> residual{};
  int count = 0;
  int formulation = 0;
  bool least_squares = false;  // no exact solution: q[0] is the least-squares one found
  bool reversed = false;
  bool degenerate = false;
  T cond = std::numeric_limits<T>::infinity();
};

namespace general_6r_detail {

template <typename T> using Eq14 = Eigen::Matrix<T, 14, 1>;

/// The 14 scalars of the pair (p, l).
template <typename T> Eq14<T> eq14(const Vec3<T>& p, const Vec3<T>& l) {
  const T pp = p.dot(p), pl = p.dot(l);
  Eq14<T> e;
  e << p, l, pp, pl, p.cross(l), pp * l - T(2) * pl * p;
  return e;
}

/// Row a: weights turning values at q = 0, 2pi/3, 4pi/3 into the coefficient of (1, cos, sin)[a].
template <typename T> Mat3<T> fourier() {
  const T h = std::sqrt(T(3)) / T(3);
  Mat3<T> F;
  F << T(1) / T(3), T(1) / T(3), T(1) / T(3), T(2) / T(3), T(-1) / T(3), T(-1) / T(3), T(0), h,
      -h;
  return F;
}

/// Row k: x^k's coefficient of (1 + x^2)(1, cos q, sin q), q = t + 2 atan x.
template <typename T> Mat3<T> half_angle(T t) {
  const T c = std::cos(t), s = std::sin(t);
  Mat3<T> M;
  M << T(1), c, s, T(0), T(-2) * s, T(2) * c, T(1), -c, -s;
  return M;
}

/// The chain from the tool back to the base: joint k' = joint 7 - k, its axis negated, so
/// q' = q reversed and fwdkin'(q') = fwdkin(q)^-1.
template <typename T> Kinematics<T> reversed(const Kinematics<T>& kin) {
  Eigen::Matrix<T, 3, 7> o;  // joint origins 1..6, then the tool, at q = 0
  o.col(0) = kin.P.col(0);
  for (int i = 1; i < 7; ++i) o.col(i) = o.col(i - 1) + kin.P.col(i);
  const Mat3<T> Rt = kin.R_6T.transpose();
  Kinematics<T> r;
  Vec3<T> prev = Vec3<T>::Zero();
  for (int k = 0; k < 6; ++k) {
    r.H.col(k) = -(Rt * kin.H.col(5 - k));
    const Vec3<T> origin = Rt * (o.col(5 - k) - o.col(6));
    r.P.col(k) = origin - prev;
    prev = origin;
  }
  r.P.col(6) = -(Rt * o.col(6)) - prev;
  r.R_6T = Rt;
  return r;
}

template <typename T> Vec3<T> basis(T q) { return Vec3<T>(T(1), std::cos(q), std::sin(q)); }

/// t + 2 atan(num / den) from the homogeneous pair of largest weight among n pairs.
template <typename T> T ratio_angle(const T* num, const T* den, int n, T t) {
  int best = 0;
  T w = T(-1);
  for (int k = 0; k < n; ++k) {
    const T x = num[k] * num[k] + den[k] * den[k];
    if (x > w) w = x, best = k;
  }
  return t + T(2) * std::atan2(num[best], den[best]);
}

/// The members a n1 + b n2 of a two-dimensional null space that are, up to scale, tables of
/// monomials m[3 i + j] = x4^i x5^j (i < 4, j < 3), as a solution's null vector is. Each
/// binomial relation of such a table, m[A] m[B] = m[C] m[D] (its 2x2 minors, and m(i, j)
/// m(i+2, j) = m(i+1, j)^2 and the same along j, which tell two solutions apart that share
/// x4 or x5: a spherical wrist's flip shares q3), is a quadratic form in (a, b) vanishing at
/// both, and (a : b) are the roots of their dominant direction (power iteration on the sum of
/// their outer products, from the largest), in the homogeneous form that needs no division.
/// Returns how many: 2, or 1 (n1) where every relation vanishes.
template <typename T>
int monomial_members(const T (&n1)[12], const T (&n2)[12], T (&v)[2][12]) {
  T c[3] = {T(0), T(0), T(0)}, big = T(-1), M[3][3] = {};
  const auto relation = [&](int A, int B, int C, int D) {  // m[A] m[B] - m[C] m[D]
    const T d[3] = {n1[A] * n1[B] - n1[C] * n1[D],
                    n1[A] * n2[B] + n2[A] * n1[B] - n1[C] * n2[D] - n2[C] * n1[D],
                    n2[A] * n2[B] - n2[C] * n2[D]};  // of a^2, a b, b^2
    const T w = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (w > big) big = w, c[0] = d[0], c[1] = d[1], c[2] = d[2];
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y) M[x][y] += d[x] * d[y];
  };
  const auto m = [](int i, int j) { return 3 * i + j; };
  for (int i = 0; i < 4; ++i)
    for (int k = i + 1; k < 4; ++k)
      for (int j = 0; j < 3; ++j)
        for (int l = j + 1; l < 3; ++l) relation(m(i, j), m(k, l), m(i, l), m(k, j));
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) relation(m(i, j), m(i + 2, j), m(i + 1, j), m(i + 1, j));
  for (int i = 0; i < 4; ++i) relation(m(i, 0), m(i, 2), m(i, 1), m(i, 1));
  if (!(big > T(0))) {
    for (int i = 0; i < 12; ++i) v[0][i] = n1[i];
    return 1;
  }
  for (int it = 0; it < 30; ++it) {  // c: the minors' dominant direction
    T u[3], norm = T(0);
    for (int a = 0; a < 3; ++a) {
      u[a] = M[a][0] * c[0] + M[a][1] * c[1] + M[a][2] * c[2];
      norm += u[a] * u[a];
    }
    norm = std::sqrt(norm);
    if (!(norm > T(0))) break;
    for (int a = 0; a < 3; ++a) c[a] = u[a] / norm;
  }
  // c0 a^2 + c1 a b + c2 b^2 = 0 at (a, b) = (h, c0) and (c2, h), h = -(c1 + sign(c1) sqrt(D)) / 2
  // (a negative discriminant D is rounding: the two meet)
  const T D = std::sqrt(std::max(T(0), c[1] * c[1] - T(4) * c[0] * c[2]));
  const T h = -(c[1] + (c[1] < T(0) ? -D : D)) / T(2);
  const T ab[2][2] = {{h, c[0]}, {c[2], h}};
  int count = 0;
  for (int r = 0; r < 2; ++r) {
    if (ab[r][0] == T(0) && ab[r][1] == T(0)) continue;
    for (int i = 0; i < 12; ++i) v[count][i] = ab[r][0] * n1[i] + ab[r][1] * n2[i];
    ++count;
  }
  return count;
}

/// Newton steps J dq = e on the exact kinematics (J's LU with partial pivoting) from r, at most
/// `steps`, the best iterate kept, until one meets the tolerances (or all `steps` with
/// past_tolerance, to sharpen a point next to a fold). refine's normal equations
/// square J's condition number and damp by at least 1e-12, so next to a fold (two solutions
/// about to meet: J's smallest singular value 6e-8 on a CRX-10iA pose, the pair 2e-3 rad
/// apart) its steps stall 1e-4 rad short at a pose error of 5e-12; plain Newton on J itself
/// keeps the last digits, though its first step there may not lower the error (so no step is
/// refused for that).
template <typename T>
Refinement<T> polish(const Kinematics<T>& kin, const Mat3<T>& R, const Vec3<T>& p,
                     Refinement<T> r, T tol_p, T tol_R, T size, int steps,
                     bool past_tolerance = false) {
  const lanes::PoseIn<T, T> target = lanes::broadcast<T, T>(R, p);
  Eigen::Matrix<T, 6, 1> e;  // refine's error and Jacobian, positions over the size
  Eigen::Matrix<T, 6, 6> J;
  const auto evaluate = [&](const Vec6<T>& x) {
    std::array<lanes::Pack<T, T>, 6> e1;
    std::array<std::array<lanes::Pack<T, T>, 6>, 6> J1;
    lanes::error_and_jacobian(kin, target, lanes::one_lane(x), T(1) / size, e1, J1);
    for (int r = 0; r < 6; ++r) {
      e[r] = e1[r].v;
      for (int c = 0; c < 6; ++c) J(r, c) = J1[r][c].v;
    }
  };
  Vec6<T> q = r.q;
  evaluate(q);
  for (int k = 1; k <= steps && (past_tolerance || !r.converged); ++k) {
    Vec6<T> dq;
    PivotedLU<T, 6>(J).solve(e, dq);
    q += dq;
    evaluate(q);
    const T pe = e.template head<3>().norm() * size, oe = e.template tail<3>().norm();
    if (!std::isfinite(pe + oe)) break;
    if (std::max(pe, oe * size) < std::max(r.position_error, r.orientation_error * size)) {
      r.q = q.unaryExpr([](T x) { return wrap_to_pi(x); });
      r.position_error = pe, r.orientation_error = oe;
      r.converged = pe <= tol_p && oe <= tol_R;
    }
    ++r.iterations;
  }
  return r;
}

}  // namespace general_6r_detail

/// The arm's half of the elimination, built once per arm; solve() per pose.
///
/// Four formulations (Form): the chain as given and read from the tool back, each also with
/// its loop closed the other way round, joints (6, 1, 2, 3, 4, 5), so that the pose becomes
/// the link between its joints 1 and 2. The elimination fails where the chain's joints 1 and
/// 2 are a special pair (parallel or meeting axes); an arm with special pairs at both ends
/// (the UR family, the FANUC CRX, a spherical wrist) has some formulation free of both: its
/// old pair (6, 1), which the pose sets, is general. A root x3 shared by two solutions (a
/// spherical wrist's flip keeps q1, q2, q3) is resolved in place; a pose whose Sigma(x3) has
/// three small pivots at some root is ill for that formulation. The constructor ranks the four
/// on poses of the arm itself; solve() takes the first clean one for each pose.
template <typename T> class General6R {
 public:
  using Mat14x27 = Eigen::Matrix<T, 14, 27>;
  /// Which chain the eigenproblem is set up on.
  enum Form { as_given = 0, from_tool = 1, loop = 2, loop_from_tool = 3 };
  static constexpr T t4 = T(0.5772156649), t5 = T(-1.2020569032);  // half-angle offsets
  static constexpr int n_t3 = 4;
  static constexpr int max_starts = 48;  // a formulation's: two from each of 24 eigenvalues
  static constexpr T eps = std::numeric_limits<T>::epsilon();
  // Past it the next formulation is tried, and past it in all the answer is flagged: random
  // arms stay below 3e6 (3000 tried); arms 1e-5 rad from a family reach 1e8 and lose roots.
  static constexpr T cond_limit = T(1e7);
  // |Im x3| / (1 + |x3|) kept (a double root's pair is sqrt(eps) off the axis): Newton decides
  static constexpr T imag_tol = std::max(T(1e-5), T(3e4) * eps);
  static constexpr T accept = std::max(T(1e-9), T(1e4) * eps);      // a refined candidate's error
  static constexpr T distinct = std::max(T(1e-7), T(3e4) * eps);    // rad: one solution
  // Sigma(x3)'s 11th pivot over its first below this: two solutions' x3 equal (a spherical
  // wrist's flip keeps q1, q2, q3) or so close that one null vector would mix them (a CRX-10iA
  // pose had four pairs 2e-7 to 2e-6 apart), so both come from its two-dimensional null space.
  // Its 10th pivot too: nearly three null vectors, the formulation ill for the pose.
  static constexpr T near_shared = T(1e-4);

  explicit General6R(const Kinematics<T>& kin)
      : kin_(kin), size_(arm_size(kin)),
        forms_{Formulation(kin, size_, false, false),
               Formulation(general_6r_detail::reversed(kin), size_, true, false),
               Formulation(kin, size_, false, true),
               Formulation(general_6r_detail::reversed(kin), size_, true, true)} {
    rank_forms();
  }

  const Kinematics<T>& kin() const { return kin_; }
  T size() const { return size_; }
  /// The formulations in the order solve() tries them (Form values).
  const std::array<int, 4>& order() const { return order_; }

  General6RSolutions<T> solve(const Mat3<T>& R, const Vec3<T>& p) const {
    General6RSolutions<T> out;
    std::array<Vec6<T>, 4 * max_starts> start;
    int n = 0;
    bool clean = false;
    T best = std::numeric_limits<T>::infinity();
    for (int i = 0; i < 4 && !clean; ++i) {
      const int f = order_[i];
      T cond = T(0);
      bool ill = false;
      const int m = starts(forms_[f], R, p, start.data() + n, cond, ill);
      clean = cond <= cond_limit && !ill;
      if (clean) {  // this formulation alone: drop what less usable ones gave
        for (int k = 0; k < m; ++k) start[k] = start[n + k];
        n = m;
      } else if (cond < T(1) / (T(100) * eps)) {
        n += m;  // usable, so kept in case no formulation is clean
      }
      if (clean || cond < best) {
        best = cond, out.cond = cond, out.formulation = f;
        out.reversed = forms_[f].reversed;
      }
    }
    out.degenerate = !clean;
    const T tol_R = std::max(T(1e-13), T(4) * eps), tol_p = tol_R * size_;
    for (int k = 0; k < n; ++k) {
      Refinement<T> r = refine(kin_, R, p, start[k], tol_p, tol_R, 30, size_);
      T err = std::max(r.position_error / size_, r.orientation_error);
      if (!r.converged && err <= T(1e-6)) {  // near a solution, short of its last digits
        r = general_6r_detail::polish(kin_, R, p, r, tol_p, tol_R, size_, 8);
        err = std::max(r.position_error / size_, r.orientation_error);
      }
      if (!(err <= accept)) continue;
      int seen = -1;  // a solution found before: the more accurate of the two is kept
      for (int i = 0; i < out.count && seen < 0; ++i) {
        const auto gap = [&] {
          return (out.q[i] - r.q).unaryExpr([](T x) { return std::abs(wrap_to_pi(x)); }).maxCoeff();
        };
        T d = gap();
        if (d >= distinct && d < T(1e-4)) {
          // Next to a fold each refined point is as far from its solution as its error over
          // J's smallest singular value (1e-13 / 8e-7 on a CRX-10iA pose): two Newton steps
          // more on both tell one solution from two.
          Refinement<T> o{out.q[i], out.residual[i] * size_, out.residual[i], 0, false};
          o = general_6r_detail::polish(kin_, R, p, o, tol_p, tol_R, size_, 2, true);
          out.q[i] = o.q, out.residual[i] = std::max(o.position_error / size_, o.orientation_error);
          r = general_6r_detail::polish(kin_, R, p, r, tol_p, tol_R, size_, 2, true);
          err = std::max(r.position_error / size_, r.orientation_error);
          d = gap();
        }
        if (d < distinct) seen = i;
      }
      const int slot = seen >= 0 ? seen : out.count;
      if (slot == 16 || (seen >= 0 && !(err < out.residual[slot]))) continue;
      out.q[slot] = r.q;
      out.residual[slot] = err;
      out.count += seen < 0;
    }
    if (out.count == 0) least_squares(R, p, out);
    sort(out);
    return out;
  }

 private:
  struct Formulation {
    Kinematics<T> kin;  // the chain as given or from the tool back, lengths over the arm's size
    bool reversed;      // kin is the chain read from the tool back
    bool loop;          // the eigenproblem's chain is kin's joints (6, 1, 2, 3, 4, 5)
    Mat14x27 L;         // L(e, 9a + 3b + c): (1, c, s) basis a of q3, b of q4, c of q5

    Formulation(const Kinematics<T>& k, T size, bool from_tool, bool closed_loop)
        : kin(k), reversed(from_tool), loop(closed_loop) {
      using namespace general_6r_detail;
      kin.P /= size;
      const Mat3<T> F = fourier<T>();
      // The eigenproblem chain's axes 3..6 and links p_23..p_56: kin's own, or with the loop
      // closed the other way, kin's axes 2..5 and links p_12..p_45 (independent of the pose).
      const int o = loop ? 1 : 0;
      const auto& H = kin.H;
      const auto& P = kin.P;
      Mat14x27 S;  // S(e, 9i + 3j + k): values at the grid point (i, j, k)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int m = 0; m < 3; ++m) {
            const T g = T(2) * pi<T>() / T(3);
            const Mat3<T> R3 = rot<T>(H.col(2 - o), g * T(i)), R4 = rot<T>(H.col(3 - o), g * T(j)),
                          R5 = rot<T>(H.col(4 - o), g * T(m));
            const Vec3<T> u = P.col(3 - o) + R4 * (P.col(4 - o) + R5 * P.col(5 - o));
            S.col(9 * i + 3 * j + m) =
                eq14<T>(P.col(2 - o) + R3 * u, R3 * (R4 * (R5 * H.col(5 - o))));
          }
      L.setZero();
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c)
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j)
                for (int m = 0; m < 3; ++m)
                  L.col(9 * a + 3 * b + c) += F(a, i) * F(b, j) * F(c, m) * S.col(9 * i + 3 * j + m);
    }
  };

  /// No exact solution: the least pose error reached from every eigenvalue of the formulation
  /// used (its real part as x3), ranked as geoik's least-squares answers are (position over
  /// the arm's size and orientation, the larger).
  void least_squares(const Mat3<T>& R, const Vec3<T>& p, General6RSolutions<T>& out) const {
    std::array<Vec6<T>, max_starts> start;
    T cond = T(0);
    bool ill = false;
    const int n = starts(forms_[out.formulation], R, p, start.data(), cond, ill, true);
    const T tol_R = std::max(T(1e-13), T(4) * eps), tol_p = tol_R * size_;
    T best = std::numeric_limits<T>::infinity();
    // Unreachable, each start takes about 25 steps to its least-squares minimum (16 starts a
    // pose on the CRX-10iA): they run side by side, one per SIMD lane.
    using Pk = lanes::Pack<T>;
    constexpr int L = Pk::size;
    for (int k0 = 0; k0 < n; k0 += L) {
      alignas(64) T buf[6][L], pe[L], oe[L];
      for (int l = 0; l < L; ++l)
        for (int j = 0; j < 6; ++j) buf[j][l] = start[std::min(k0 + l, n - 1)][j];
      lanes::Joints<T> q;
      for (int j = 0; j < 6; ++j) q[j] = Pk::load(buf[j]);
      const lanes::RefinementLanes<T, typename Pk::Packet> r =
          lanes::refine(kin_, R, p, q, Pk::all(T(30)), tol_p, tol_R, size_);
      for (int j = 0; j < 6; ++j) r.q[j].store(buf[j]);
      r.position_error.store(pe), r.orientation_error.store(oe);
      for (int l = 0; l < L && k0 + l < n; ++l) {
        const T err = std::max(pe[l] / size_, oe[l]);
        if (!(err < best)) continue;
        best = err, out.residual[0] = err;
        for (int j = 0; j < 6; ++j) out.q[0][j] = wrap_to_pi(buf[j][l]);
      }
    }
    out.count = n > 0 && std::isfinite(best);
    out.least_squares = out.count > 0;
  }

  /// The order solve() tries the formulations in: by how many of 6 poses of the arm (fixed,
  /// spread q) each solves cleanly with the generating q among its starts; ties keep Form
  /// order, so a general arm is solved as given.
  void rank_forms() {
    int score[4] = {0, 0, 0, 0};
    std::array<Vec6<T>, max_starts> start;
    for (int t = 0; t < 6; ++t) {
      Vec6<T> q;
      for (int j = 0; j < 6; ++j) {  // a low-discrepancy spread over [-pi, pi)
        const T u = std::fmod(T(0.5) + T(t * 6 + j + 1) * T(0.6180339887), T(1));
        q[j] = pi<T>() * (T(2) * u - T(1));
      }
      const Pose<T> X = fwdkin(kin_, q);
      for (int f = 0; f < 4; ++f) {
        T cond = T(0);
        bool ill = false;
        const int n = starts(forms_[f], X.R, X.p, start.data(), cond, ill);
        bool hit = false;
        for (int k = 0; k < n && !hit; ++k)
          hit = (start[k] - q).unaryExpr([](T x) { return std::abs(wrap_to_pi(x)); }).maxCoeff() <
                T(1e-4);
        score[f] += cond <= cond_limit && !ill && hit;
      }
    }
    order_ = {0, 1, 2, 3};
    std::stable_sort(order_.begin(), order_.end(),
                     [&](int a, int b) { return score[a] > score[b]; });
  }

  /// The eigenproblem's candidate joint vectors (in the arm's own joint order) for the pose
  /// from formulation f; cond its leading matrix's condition estimate (inf when the
  /// elimination is unusable); ill: some root's Sigma(x3) has three small pivots.
  /// relaxed: every eigenvalue but +-i, its real part as x3 (starts for least squares).
  int starts(const Formulation& f, const Mat3<T>& R_in, const Vec3<T>& p_in, Vec6<T>* out,
             T& cond, bool& ill, bool relaxed = false) const {
    cond = std::numeric_limits<T>::infinity();
    ill = false;
    // The pose for f.kin (inverted for the chain from the tool back), lengths over the size.
    Mat3<T> R = R_in;
    Vec3<T> p = p_in / size_;
    if (f.reversed) R.transposeInPlace(), p = -(R * p);
    Kinematics<T> k = f.kin;
    if (f.loop) {
      // Closing the loop the other way: R1 G1 ... R5 G5 R6 G6 = I with G6 = Tr(p_6T) R_6T
      // X^-1 Tr(p_01) = Tr(t) R_c; from joint 6 on and turned by R_c, the chain
      // R(R_c^T h6) Tr(R_c^T t) R1 Tr(p_12) ... R5 Tr(p_56) R_c reaches the identity.
      const Mat3<T> R_c = f.kin.R_6T * R.transpose();
      const Vec3<T> t = f.kin.P.col(6) + R_c * (f.kin.P.col(0) - p);
      k.H.col(0) = R_c.transpose() * f.kin.H.col(5);
      for (int i = 1; i < 6; ++i) k.H.col(i) = f.kin.H.col(i - 1);
      k.P.col(0).setZero();
      k.P.col(1) = R_c.transpose() * t;
      for (int i = 2; i < 7; ++i) k.P.col(i) = f.kin.P.col(i - 1);
      k.R_6T = R_c;
      R.setIdentity();
      p.setZero();
    }
    const int n = eigen_starts(f, k, R, p, out, cond, ill, relaxed);
    for (int i = 0; i < n; ++i) {
      if (f.loop) out[i] = (Vec6<T>() << out[i].template tail<5>(), out[i][0]).finished();
      if (f.reversed) out[i] = out[i].reverse().eval();
    }
    return n;
  }

  /// The eigenproblem's starts on the chain k at the pose (R, p), k's lengths and p over the
  /// arm's size; f.L its left half's table.
  int eigen_starts(const Formulation& f, const Kinematics<T>& k, const Mat3<T>& R,
                   const Vec3<T>& p, Vec6<T>* out, T& cond, bool& ill, bool relaxed) const {
    using namespace general_6r_detail;
    using Mat12 = Eigen::Matrix<T, 12, 12>;
    using Mat24 = Eigen::Matrix<T, 24, 24>;
    const T inf = std::numeric_limits<T>::infinity();
    const Mat3<T> F = fourier<T>();
    const auto& H = k.H;
    const auto& P = k.P;
    const Mat3<T> R_06 = R * k.R_6T.transpose();
    const Vec3<T> a = (p - R_06 * P.col(6)) - P.col(0), l_0 = R_06 * H.col(5);
    // The pose's (q1, q2) table C(e, 3a + b), from the 3x3 grid.
    Eigen::Matrix<T, 14, 9> S, C;
    for (int i = 0; i < 3; ++i) {
      const Mat3<T> R1t = rot<T>(H.col(0), -T(2) * pi<T>() / T(3) * T(i));
      for (int j = 0; j < 3; ++j) {
        const Mat3<T> R2t = rot<T>(H.col(1), -T(2) * pi<T>() / T(3) * T(j));
        S.col(3 * i + j) = eq14<T>(R2t * (R1t * a - P.col(1)), R2t * (R1t * l_0));
      }
    }
    C.setZero();
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) C.col(3 * x + y) += F(x, i) * F(y, j) * S.col(3 * i + j);
    // (q1, q2)'s 8 products: B = C's last 8 columns, A P = Q R; Q's last 6 columns span
    // B's left null space, and E (6x27) is the (q3, q4, q5) side's table on them.
    const PivotedQR<T, 14, 8> qr(C.template rightCols<8>());
    if (!(std::abs(qr.r[7][7]) > std::max(T(1e-10), T(100) * eps) * std::abs(qr.r[0][0])))
      return 0;
    Eigen::Matrix<T, 6, 27> E;
    for (int c = 0; c < 27; ++c) {
      Eq14<T> x = f.L.col(c);
      if (c == 0) x -= C.col(0);
      qr.apply_qt(x);
      E.col(c) = x.template tail<6>();
    }
    // G(n, 9 a + 3 y + z): (1, c3, s3) basis a, x4^y x5^z
    Eigen::Matrix<T, 6, 27> G = Eigen::Matrix<T, 6, 27>::Zero();
    const Mat3<T> T4 = half_angle<T>(t4), T5 = half_angle<T>(t5);
    for (int a3 = 0; a3 < 3; ++a3)
      for (int y = 0; y < 3; ++y)
        for (int z = 0; z < 3; ++z)
          for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c)
              G.col(9 * a3 + 3 * y + z) += T4(y, b) * T5(z, c) * E.col(9 * a3 + 3 * b + c);
    static constexpr T t3s[n_t3] = {T(0.3183098862), T(2.2214414691), T(-1.6180339887),
                                    T(-2.7182818285)};
    std::array<Mat12, 3> Sg, best;
    PivotedLU<T, 12> lu, best_lu;
    T best_rcond = T(0), t3 = t3s[0];
    for (int c = 0; c < n_t3; ++c) {
      const Mat3<T> T3 = half_angle<T>(t3s[c]);
      for (int x = 0; x < 3; ++x) {
        Eigen::Matrix<T, 6, 9> D = Eigen::Matrix<T, 6, 9>::Zero();
        for (int a3 = 0; a3 < 3; ++a3) D += T3(x, a3) * G.template middleCols<9>(9 * a3);
        Sg[x].setZero();
        Sg[x].template block<6, 9>(0, 0) = D;
        Sg[x].template block<6, 9>(6, 3) = D;
      }
      lu.compute(Sg[2]);
      const T rc = lu.rcond();
      if (rc > best_rcond) best_rcond = rc, best = Sg, best_lu = lu, t3 = t3s[c];
      if (best_rcond > T(1e-4)) break;  // well enough conditioned: no need to look further
    }
    if (!(best_rcond > T(100) * eps)) return 0;
    cond = T(1) / best_rcond;
    Mat24 M = Mat24::Zero();
    M.template block<12, 12>(0, 12).setIdentity();
    for (int j = 0; j < 12; ++j) {  // the bottom blocks -S2^-1 S0, -S2^-1 S1
      T x[12];
      best_lu.solve(best[0].col(j), x);
      for (int i = 0; i < 12; ++i) M(12 + i, j) = -x[i];
      best_lu.solve(best[1].col(j), x);
      for (int i = 0; i < 12; ++i) M(12 + i, 12 + j) = -x[i];
    }
    // Its eigenvalues: the 16 solutions' x3 and, on every arm, the 8 non-real +-i (dropped
    // below with every other non-real pair). Deflating +-i first (a 16x16 Schur) measured no
    // faster (69 against 71 us) and cost two more fixed-size decompositions to compile.
    std::array<std::complex<T>, 24> lams;
    if (!eigenvalues<24>(M, lams)) {
      cond = inf;
      return 0;
    }
    const Vec3<T> v6 = perpendicular(H.col(5));
    int n = 0;
    // The start from x3 and Sigma(x3)'s null vector v (v[3 i + j] = x4^i x5^j, up to scale).
    const auto start = [&](T x3, const T (&v)[12]) {
      int big = 0;
      for (int i = 1; i < 12; ++i)
        if (std::abs(v[i]) > std::abs(v[big])) big = i;
      T m[12];
      for (int i = 0; i < 12; ++i) m[i] = v[i] / v[big];
      if (!std::isfinite(m[0] + m[11])) return;
      T n4[9], d4[9], n5[8], d5[8];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) n4[3 * i + j] = m[3 * i + 3 + j], d4[3 * i + j] = m[3 * i + j];
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 2; ++j) n5[2 * i + j] = m[3 * i + j + 1], d5[2 * i + j] = m[3 * i + j];
      const T q3 = t3 + T(2) * std::atan(x3);
      const T q4 = ratio_angle<T>(n4, d4, 9, t4), q5 = ratio_angle<T>(n5, d5, 8, t5);
      const Vec3<T> b3 = basis(q3), b4 = basis(q4), b5 = basis(q5);
      Eigen::Matrix<T, 27, 1> x45;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int c = 0; c < 3; ++c) x45[9 * i + 3 * j + c] = b3[i] * b4[j] * b5[c];
      const Eq14<T> rhs = f.L * x45 - C.col(0);
      T x[8];  // (c2, s2, c1, c1c2, c1s2, s1, ...)
      qr.solve(rhs, x);
      const T q1 = std::atan2(x[5], x[2]), q2 = std::atan2(x[1], x[0]);
      Mat3<T> R_05 = Mat3<T>::Identity();
      const T qs[5] = {q1, q2, q3, q4, q5};
      for (int i = 0; i < 5; ++i) R_05 = R_05 * rot<T>(H.col(i), qs[i]);
      const Vec3<T> w = R_05.transpose() * (R_06 * v6);
      out[n++] << q1, q2, q3, q4, q5, std::atan2(H.col(5).dot(v6.cross(w)), v6.dot(w));
    };
    for (int k = 0; k < 24; ++k) {
      const std::complex<T> lam = lams[k];
      if (relaxed ? std::abs(std::abs(lam.imag()) - T(1)) + std::abs(lam.real()) < T(1e-6)
                  : !(std::abs(lam.imag()) <= imag_tol * (T(1) + std::abs(lam))))
        continue;  // relaxed: all but the eigenvalues +-i every arm has
      const T x3 = lam.real(), w3 = T(1) / (T(1) + x3 * x3);
      const Mat12 Sx = (best[0] * w3 + best[1] * (x3 * w3) + best[2] * (x3 * x3 * w3)).eval();
      const FullPivot<T, 12> U = full_pivot<12, T>(Sx);
      const T big = std::abs(U.pivot(0));
      if (std::abs(U.pivot(9)) <= near_shared * big) ill = true;
      T v[2][12];
      if (std::abs(U.pivot(10)) <= near_shared * big) {
        // Two solutions with this x3, or nearly: each from the two-dimensional null space,
        // as a member that is a table of monomials.
        U.null_vector(v[0], 10, 11);
        U.null_vector(v[1], 10, 10);
        T w[2][12];
        const int m = monomial_members(v[0], v[1], w);
        for (int i = 0; i < m; ++i) start(x3, w[i]);
      } else {
        U.null_vector(v[0]);  // U w = 0, w's last entry 1
        start(x3, v[0]);
      }
    }
    return n;
  }

  static Vec3<T> perpendicular(const Vec3<T>& h) {
    int i = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(h[k]) < std::abs(h[i])) i = k;
    const Vec3<T> v = h.cross(Vec3<T>::Unit(i));
    return v / v.norm();
  }

  static void sort(General6RSolutions<T>& s) {
    std::array<int, 16> idx;
    for (int i = 0; i < s.count; ++i) idx[i] = i;
    std::sort(idx.begin(), idx.begin() + s.count, [&](int a, int b) {
      for (int j = 0; j < 6; ++j)
        if (s.q[a][j] != s.q[b][j]) return s.q[a][j] < s.q[b][j];
      return false;
    });
    General6RSolutions<T> t = s;
    for (int i = 0; i < s.count; ++i) s.q[i] = t.q[idx[i]], s.residual[i] = t.residual[idx[i]];
  }

  Kinematics<T> kin_;
  T size_;
  std::array<Formulation, 4> forms_;
  std::array<int, 4> order_{};
};

/// Every solution of one pose, the arm's tables built on the way (General6R to reuse them).
template <typename T>
General6RSolutions<T> general_6r_ik(const Kinematics<T>& kin, const Mat3<T>& R, const Vec3<T>& p) {
  return General6R<T>(kin).solve(R, p);
}

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
