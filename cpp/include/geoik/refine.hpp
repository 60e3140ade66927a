/// Damped Newton (Levenberg-Marquardt) refinement of an IK solution on exact kinematics,
/// written over the lane type: the near-family solver refines its branches side by side,
/// refine() is the one-lane form. For nearly structured arms (calibrated robots) the
/// analytic solution of the nearest structured model is the start.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <limits>

#include "geoik/family.hpp"
#include "geoik/frames.hpp"
#include "geoik/lane_math.hpp"

namespace geoik {

template <typename T> struct Refinement {
  Vec6<T> q;
  T position_error;     // ||p_0T - p(q)||, m
  T orientation_error;  // angle of R_0T R(q)^T, rad
  int iterations;
  bool converged;       // both errors within the tolerances
};

/// Default tolerance of a refinement, m and rad: 1e-12, or float's own tol<float>() = 7.6e-6.
template <typename T> constexpr T refine_tol() { return std::max(T(1e-12), tol<T>()); }

namespace lanes {
/// The pose error [p_0T - p; w] of the tool pose X per lane: w the rotation vector of
/// R_0T R^T, angle / (2 s) times its axis term; near zero, where a refinement spends its
/// last steps, by the series of asin(s) / (2 s), whose next term (5 s^6 / 224) is below 1e-25.
template <typename T, typename P>
void pose_error(const PoseLanes<T, P>& X, const PoseIn<T, P>& target, std::array<Pack<T, P>, 6>& e) {
  using Pk = Pack<T, P>;
  // E(a, b) = R_0T.row(a) . X.R.row(b)
  const auto E = [&](int a, int b) {
    return target.R[a][0] * X.R.row[b].x + target.R[a][1] * X.R.row[b].y +
           target.R[a][2] * X.R.row[b].z;
  };
  const V3<T, P> w{E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1)};
  const Pk s2 = T(0.25) * squared_norm(w);  // s^2, s = |w| / 2 = sin(angle)
  const Pk s = sqrt(s2), c = T(0.5) * (E(0, 0) + E(1, 1) + E(2, 2) - T(1));
  const Pk zero = Pk::all(T(0)), half = Pk::all(T(0.5));
  const Pk series = half + s2 * (T(1) / T(12) + s2 * (T(3) / T(80)));
  const Pk positive = less(zero, s);
  const Pk general = select(positive, atan2(s, c) /
                                         (T(2) * select(positive, s, Pk::all(T(1)))), half);
  const Pk scale = select(less(zero, c) & less(s2, Pk::all(T(1e-8))), series, general);
  e[0] = target.p.x - X.p.x, e[1] = target.p.y - X.p.y, e[2] = target.p.z - X.p.z;
  e[3] = scale * w.x, e[4] = scale * w.y, e[5] = scale * w.z;
  // A half-turn exactly (s = 0, c = -1) leaves w = 0 and no axis: report its angle, pi, about
  // x rather than an error of zero, so that nothing calls it converged.
  const Pk half_turn = less_equal(s, zero) & less(c, zero);
  if (any(half_turn)) e[3] = select(half_turn, Pk::all(pi<T>()), e[3]);
}

/// pose_error against one target pose in every lane.
template <typename T, typename P>
void pose_error(const PoseLanes<T, P>& X, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                std::array<Pack<T, P>, 6>& e) {
  pose_error(X, broadcast<T, P>(R_0T, p_0T), e);
}

template <typename T, typename P> Pack<T, P> squared_norm6(const std::array<Pack<T, P>, 6>& e) {
  Pack<T, P> s = e[0] * e[0];
  for (int i = 1; i < 6; ++i) s = s + e[i] * e[i];
  return s;
}

/// At x: the pose error e = [p_0T - p; w] (pose_error) and the geometric Jacobian
/// J = [h_i x (p - o_i); h_i] (J[row][column]), positions (e's and J's first three rows)
/// times unit, so that a refinement's steps are those of an arm of size one.
template <typename T, typename P>
void error_and_jacobian(const Kinematics<T>& kin, const PoseIn<T, P>& target,
                        const Joints<T, P>& x, T unit, std::array<Pack<T, P>, 6>& e,
                        std::array<std::array<Pack<T, P>, 6>, 6>& J) {
  const FramesLanes<T, P> f = frames(kin, x);
  pose_error(f.tool, target, e);
  for (int k = 0; k < 3; ++k) e[k] = e[k] * unit;
  for (int i = 0; i < 6; ++i) {
    const V3<T, P> v = cross(f.h[i], f.tool.p - f.o[i]);
    J[0][i] = unit * v.x, J[1][i] = unit * v.y, J[2][i] = unit * v.z;
    J[3][i] = f.h[i].x, J[4][i] = f.h[i].y, J[5][i] = f.h[i].z;
  }
}

template <typename T, typename P = typename Pack<T>::Packet> struct RefinementLanes {
  Joints<T, P> q;  // not wrapped
  Pack<T, P> position_error, orientation_error, iterations, converged;  // converged: a mask
};

/// Refines q towards fwdkin(kin, q) = (R_0T, p_0T) by Levenberg-Marquardt steps
/// (J^T J + lambda diag(J^T J)) dq = J^T e, e = [p_0T - p; w] (w the rotation vector of
/// R_0T R^T), J the geometric Jacobian [h_i x (p - o_i); h_i]; lambda shrinks after a step
/// that lowers |e| and grows (the step retried) after one that does not. A lane stops when
/// its position error is within tol_p (m) and its orientation error within tol_R (rad),
/// after max_iterations evaluations (its own, as T), after ten accepted steps in a row that
/// did not halve |e|^2 (a least-squares minimum, as on an unreachable pose), or once lambda
/// passes 1e10; converged says whether the tolerances were met. Lanes that are done wait
/// (their values kept by select) until every lane is. The start should be near: this keeps
/// its branch. 6 joints; no heap allocation.
template <typename T, typename P>
RefinementLanes<T, P> refine(const Kinematics<T>& kin, const PoseIn<T, P>& target,
                          Joints<T, P> q, Pack<T, P> max_iterations, T tol_p, T tol_R,
                          T size = T(0)) {
  using Pk = Pack<T, P>;
  using E6 = std::array<Pk, 6>;
  using J6 = std::array<std::array<Pk, 6>, 6>;  // J[row][column]
  const Pk zero = Pk::all(T(0)), one = Pk::all(T(1));
  // Positions in units of the arm's size (arm_size(kin) unless given), so that the steps, and
  // where the iteration stops, are the same for an arm in metres and in millimetres.
  const T unit = T(1) / (size > T(0) ? size : arm_size(kin)), tol_u = tol_p * unit;
  const auto evaluate = [&](const Joints<T, P>& x, E6& e, J6& J) {
    error_and_jacobian(kin, target, x, unit, e, J);
  };
  const auto done = [&](const E6& e) {
    const Pk p2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    const Pk r2 = e[3] * e[3] + e[4] * e[4] + e[5] * e[5];
    return less_equal(p2, Pk::all(tol_u * tol_u)) & less_equal(r2, Pk::all(tol_R * tol_R));
  };
  E6 e;
  J6 J;
  evaluate(q, e, J);
  Pk lambda = Pk::all(T(1e-6)), it = zero, slow = zero;
  Pk active = lnot(done(e)) & less(it, max_iterations);
  while (any(active)) {
    it = it + select(active, one, zero);
    // (J^T J + lambda diag(J^T J) + lambda 1e-12) dq = J^T e, by Cholesky (lower half).
    Pk A[6][6], g[6];
    for (int a = 0; a < 6; ++a) {
      g[a] = J[0][a] * e[0];
      for (int r = 1; r < 6; ++r) g[a] = g[a] + J[r][a] * e[r];
      for (int b = 0; b <= a; ++b) {
        A[a][b] = J[0][a] * J[0][b];
        for (int r = 1; r < 6; ++r) A[a][b] = A[a][b] + J[r][a] * J[r][b];
      }
      A[a][a] = A[a][a] + lambda * A[a][a] + lambda * T(1e-12);
    }
    Pk failed = less(one, zero);  // all false
    for (int j = 0; j < 6; ++j) {
      Pk d = A[j][j];
      for (int k = 0; k < j; ++k) d = d - A[j][k] * A[j][k];
      const Pk ok = less(zero, d);
      failed = failed | lnot(ok);
      const Pk l = sqrt(select(ok, d, one));
      A[j][j] = l;
      for (int i = j + 1; i < 6; ++i) {
        Pk x = A[i][j];
        for (int k = 0; k < j; ++k) x = x - A[i][k] * A[j][k];
        A[i][j] = x / l;
      }
    }
    for (int i = 0; i < 6; ++i) {
      for (int k = 0; k < i; ++k) g[i] = g[i] - A[i][k] * g[k];
      g[i] = g[i] / A[i][i];
    }
    for (int i = 5; i >= 0; --i) {
      for (int k = i + 1; k < 6; ++k) g[i] = g[i] - A[k][i] * g[k];
      g[i] = g[i] / A[i][i];
    }
    Joints<T, P> q_new;
    for (int i = 0; i < 6; ++i) q_new[i] = q[i] + g[i];
    E6 e_new;
    J6 J_new;
    evaluate(q_new, e_new, J_new);
    const Pk ratio = squared_norm6(e_new) / squared_norm6(e);
    const Pk accept = active & lnot(failed) & less(ratio, one);
    slow = select(accept, select(less(ratio, Pk::all(T(0.5))), zero, slow + one), slow);
    for (int i = 0; i < 6; ++i) {
      q[i] = select(accept, q_new[i], q[i]);
      e[i] = select(accept, e_new[i], e[i]);
      for (int r = 0; r < 6; ++r) J[r][i] = select(accept, J_new[r][i], J[r][i]);
    }
    lambda = select(accept, max(lambda * T(0.1), Pk::all(T(1e-12))),
                    select(active, lambda * T(10), lambda));
    active = active & lnot(done(e)) & less(it, max_iterations) & less(slow, Pk::all(T(10))) &
             less_equal(lambda, Pk::all(T(1e10)));
  }
  return {q, sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) * (T(1) / unit),
          sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5]), it, done(e)};
}

/// refine towards one target pose in every lane (the near-family solver's branches).
template <typename T, typename P>
RefinementLanes<T, P> refine(const Kinematics<T>& kin, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                             const Joints<T, P>& q, Pack<T, P> max_iterations, T tol_p, T tol_R,
                             T size = T(0)) {
  return refine(kin, broadcast<T, P>(R_0T, p_0T), q, max_iterations, tol_p, tol_R, size);
}

}  // namespace lanes

/// lanes::refine for one start q; the answer wrapped to [-pi, pi].
template <typename T>
Refinement<T> refine(const Kinematics<T>& kin, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                     const Vec6<T>& q, T tol_p = refine_tol<T>(), T tol_R = refine_tol<T>(),
                     int max_iterations = 50, T size = T(0)) {
  const lanes::RefinementLanes<T, T> r =
      lanes::refine(kin, R_0T, p_0T, lanes::one_lane(q), lanes::Pack<T, T>{T(max_iterations)},
                    tol_p, tol_R, size);
  Vec6<T> out;
  for (int j = 0; j < 6; ++j) out[j] = wrap_to_pi(r.q[j].v);
  return {out, r.position_error.v, r.orientation_error.v, int(r.iterations.v),
          r.converged.v != T(0)};
}

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
