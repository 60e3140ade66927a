/// Forward kinematics, joint frames, pose error and Levenberg-Marquardt with one joint vector
/// per SIMD lane: the calibrated solver carries and refines its 8 branches side by side. The
/// arithmetic is that of kinematics.hpp, frames.hpp and refine.hpp, lane by lane (the C++
/// tests compare them); forward kinematics costs a tenth per joint vector of the scalar one.
#pragma once

#include <array>

#include "geoik/atan2.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/lanes.hpp"
#include "geoik/sincos.hpp"

namespace geoik {
namespace lanes {

template <typename T> using Joints = std::array<Pack<T>, 6>;

/// A rotation per lane, stored by rows.
template <typename T> struct Rot {
  V3<T> row[3];
};

/// R v for a vector the same in every lane.
template <typename T> V3<T> apply(const Rot<T>& R, const Vec3<T>& v) {
  return {dot(v, R.row[0]), dot(v, R.row[1]), dot(v, R.row[2])};
}

template <typename T> struct PoseLanes {
  Rot<T> R;
  V3<T> p;
};

template <typename T> struct FramesLanes {
  V3<T> h[6], o[6];  // axis and origin of joint i+1, as geoik::Frames
  PoseLanes<T> tool;
};

/// geoik::frames per lane.
template <typename T> FramesLanes<T> frames(const Kinematics<T>& kin, const Joints<T>& q) {
  using P = Pack<T>;
  FramesLanes<T> f;
  const P zero = P::all(T(0)), one = P::all(T(1));
  Rot<T> R{{{one, zero, zero}, {zero, one, zero}, {zero, zero, one}}};
  V3<T> p = V3<T>::all(kin.P.col(0));
  for (int j = 0; j < 6; ++j) {
    const Vec3<T> k = kin.H.col(j);
    CS<T> cs;
    sincos_packet<T>(q[j].v, cs.s.v, cs.c.v);
    f.h[j] = apply(R, k);
    f.o[j] = p;
    // Each row r becomes r R(k, q) = c r + s (r x k) + (1 - c)(r.k) k: Rodrigues with -s.
    for (auto& r : R.row) r = rotate(k, cs.inverse(), r);
    p = p + apply(R, Vec3<T>(kin.P.col(j + 1)));
  }
  for (int i = 0; i < 3; ++i)  // R R_6T, row by row
    f.tool.R.row[i] = {dot(Vec3<T>(kin.R_6T.col(0)), R.row[i]),
                       dot(Vec3<T>(kin.R_6T.col(1)), R.row[i]),
                       dot(Vec3<T>(kin.R_6T.col(2)), R.row[i])};
  f.tool.p = p;
  return f;
}

/// detail::pose_error per lane: [p_0T - p; w], w the rotation vector of R_0T R^T.
template <typename T>
void pose_error(const PoseLanes<T>& X, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                std::array<Pack<T>, 6>& e) {
  using P = Pack<T>;
  // E(a, b) = R_0T.row(a) . X.R.row(b)
  const auto E = [&](int a, int b) { return dot(Vec3<T>(R_0T.row(a).transpose()), X.R.row[b]); };
  const V3<T> w{E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1)};
  const P s2 = T(0.25) * squared_norm(w);  // s^2, s = |w| / 2 = sin(angle)
  const P s = sqrt(s2), c = T(0.5) * (E(0, 0) + E(1, 1) + E(2, 2) - T(1));
  const P zero = P::all(T(0)), half = P::all(T(0.5));
  const P series = half + s2 * (T(1) / T(12) + s2 * (T(3) / T(80)));
  const P positive = less(zero, s);
  const P general = select(positive, P{atan2_packet<T>(s.v, c.v)} /
                                         (T(2) * select(positive, s, P::all(T(1)))), half);
  const P scale = select(less(zero, c) & less(s2, P::all(T(1e-8))), series, general);
  e[0] = p_0T.x() - X.p.x, e[1] = p_0T.y() - X.p.y, e[2] = p_0T.z() - X.p.z;
  e[3] = scale * w.x, e[4] = scale * w.y, e[5] = scale * w.z;
}

template <typename T> Pack<T> squared_norm6(const std::array<Pack<T>, 6>& e) {
  Pack<T> s = e[0] * e[0];
  for (int i = 1; i < 6; ++i) s = s + e[i] * e[i];
  return s;
}

/// A mask's complement.
template <typename T> Pack<T> lnot(Pack<T> m) {
  return less(select(m, Pack<T>::all(T(1)), Pack<T>::all(T(0))), Pack<T>::all(T(0.5)));
}

template <typename T> struct RefinementLanes {
  Joints<T> q;  // not wrapped
  Pack<T> position_error, orientation_error, iterations, converged;  // converged: a mask
};

/// geoik::refine per lane, each lane with its own iteration limit (max_iterations, as T).
/// Lanes that are done wait (their values kept by select) until every lane is.
template <typename T>
RefinementLanes<T> refine(const Kinematics<T>& kin, const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                          Joints<T> q, Pack<T> max_iterations, T tol_p, T tol_R) {
  using P = Pack<T>;
  using E6 = std::array<P, 6>;
  using J6 = std::array<std::array<P, 6>, 6>;  // J[row][column]
  const P zero = P::all(T(0)), one = P::all(T(1));
  const auto evaluate = [&](const Joints<T>& x, E6& e, J6& J) {
    const FramesLanes<T> f = frames(kin, x);
    pose_error(f.tool, R_0T, p_0T, e);
    for (int i = 0; i < 6; ++i) {
      const V3<T> v = cross(f.h[i], f.tool.p - f.o[i]);
      J[0][i] = v.x, J[1][i] = v.y, J[2][i] = v.z;
      J[3][i] = f.h[i].x, J[4][i] = f.h[i].y, J[5][i] = f.h[i].z;
    }
  };
  const auto done = [&](const E6& e) {
    const P p2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    const P r2 = e[3] * e[3] + e[4] * e[4] + e[5] * e[5];
    return less_equal(p2, P::all(tol_p * tol_p)) & less_equal(r2, P::all(tol_R * tol_R));
  };
  E6 e;
  J6 J;
  evaluate(q, e, J);
  P lambda = P::all(T(1e-6)), it = zero, slow = zero;
  P active = lnot(done(e)) & less(it, max_iterations);
  while (any(active)) {
    it = it + select(active, one, zero);
    // (J^T J + lambda diag(J^T J) + lambda 1e-12) dq = J^T e, by Cholesky (lower half).
    P A[6][6], g[6];
    for (int a = 0; a < 6; ++a) {
      g[a] = J[0][a] * e[0];
      for (int r = 1; r < 6; ++r) g[a] = g[a] + J[r][a] * e[r];
      for (int b = 0; b <= a; ++b) {
        A[a][b] = J[0][a] * J[0][b];
        for (int r = 1; r < 6; ++r) A[a][b] = A[a][b] + J[r][a] * J[r][b];
      }
      A[a][a] = A[a][a] + lambda * A[a][a] + lambda * T(1e-12);
    }
    P failed = less(one, zero);  // all false
    for (int j = 0; j < 6; ++j) {
      P d = A[j][j];
      for (int k = 0; k < j; ++k) d = d - A[j][k] * A[j][k];
      const P ok = less(zero, d);
      failed = failed | lnot(ok);
      const P l = sqrt(select(ok, d, one));
      A[j][j] = l;
      for (int i = j + 1; i < 6; ++i) {
        P x = A[i][j];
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
    Joints<T> q_new;
    for (int i = 0; i < 6; ++i) q_new[i] = q[i] + g[i];
    E6 e_new;
    J6 J_new;
    evaluate(q_new, e_new, J_new);
    const P ratio = squared_norm6(e_new) / squared_norm6(e);
    const P accept = active & lnot(failed) & less(ratio, one);
    slow = select(accept, select(less(ratio, P::all(T(0.5))), zero, slow + one), slow);
    for (int i = 0; i < 6; ++i) {
      q[i] = select(accept, q_new[i], q[i]);
      e[i] = select(accept, e_new[i], e[i]);
      for (int r = 0; r < 6; ++r) J[r][i] = select(accept, J_new[r][i], J[r][i]);
    }
    lambda = select(accept, max(lambda * T(0.1), P::all(T(1e-12))),
                    select(active, lambda * T(10), lambda));
    active = active & lnot(done(e)) & less(it, max_iterations) & less(slow, P::all(T(10))) &
             less_equal(lambda, P::all(T(1e10)));
  }
  return {q, sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]),
          sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5]), it, done(e)};
}

}  // namespace lanes
}  // namespace geoik
