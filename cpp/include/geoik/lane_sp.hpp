/// The subproblems as the family solvers use them, over the lane type (lanes.hpp): angles
/// carried as (cos, sin) pairs, every root of every lane computed, least-squares lanes
/// flagged in a mask. Subproblem 4 (a circle and a plane) and its spherical form (a cone
/// about one axis seen from another, where a wrist's middle joint comes from).
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geoik/lanes.hpp"

namespace geoik {
namespace lanes {

/// The two roots of a subproblem per lane, and the lanes that have only a least-squares
/// root (both entries carry it then). The roots are a centre +- delta (Subproblem 4: the
/// angle of A; the cone: q_A), root 0 the +: `spread` is delta as a (cos, sin) pair, not
/// always of unit norm, so a family whose centre is a constant has both angles from one atan2.
template <typename T, typename P> struct Roots {
  CS<T, P> r[2];
  Pack<T, P> ls;
  CS<T, P> spread;
};

/// The three bits of a branch index in [0, 8) per lane, lowest first, as masks: {branch odd,
/// (branch mod 4) >= 2, branch >= 4}. Every 8-solution family names its branch 4 a + 2 b + c.
template <typename T, typename P> std::array<Pack<T, P>, 3> branch_bits(Pack<T, P> branch) {
  using Pk = Pack<T, P>;
  const Pk one = Pk::all(T(1)), zero = Pk::all(T(0));
  const Pk high = less(Pk::all(T(3.5)), branch);
  const Pk r = branch - T(4) * select(high, one, zero);
  const Pk middle = less(Pk::all(T(1.5)), r);
  const Pk low = less(Pk::all(T(0.5)), r - T(2) * select(middle, one, zero));
  return {low, middle, high};
}

/// Root b of r, or with per_lane the root each lane's bit mask chooses (bits[bit] set: the
/// second): how a family's chain runs every branch or one branch per lane with one code.
template <bool per_lane, typename T, typename P>
EIGEN_STRONG_INLINE CS<T, P> pick_root(const Roots<T, P>& r, const Pack<T, P>* bits, int bit, int b) {
  if constexpr (per_lane)
    return {select(bits[bit], r.r[1].c, r.r[0].c), select(bits[bit], r.r[1].s, r.r[0].s)};
  else
    return r.r[b];
}

/// The angle of root `second` (0 or 1; per lane, a mask) of a subproblem whose roots are a
/// constant centre +- delta (Roots::spread, delta in [0, pi]): centre + delta or centre -
/// delta, wrapped. A least-squares lane (twin: Roots::ls) has one root, centre + delta, in
/// both (delta may be pi there, and centre - pi is the same angle but not the same number).
template <typename T, typename P>
EIGEN_STRONG_INLINE Pack<T, P> from_centre(T centre, Pack<T, P> delta, Pack<T, P> twin, int second) {
  return wrap_near(centre + (second ? select(twin, delta, -delta) : delta));
}
template <typename T, typename P>
EIGEN_STRONG_INLINE Pack<T, P> from_centre(T centre, Pack<T, P> delta, Pack<T, P> twin, Pack<T, P> second) {
  return wrap_near(centre + select(second & lnot(twin), -delta, delta));
}

/// (sin, cos) = b (a_s, a_c) +- xi (a_c, -a_s), both of norm sqrt((b^2 + xi^2) |A|^2);
/// (1, 0) where that norm is zero, as atan2(0, 0) = 0.
template <typename T, typename P>
EIGEN_STRONG_INLINE Roots<T, P> roots_xi(Pack<T, P> a_s, Pack<T, P> a_c, Pack<T, P> b,
                                         Pack<T, P> xi, Pack<T, P> ls) {
  using Pk = Pack<T, P>;
  const Pk n2 = (b * b + xi * xi) * (a_s * a_s + a_c * a_c);
  const Pk ok = less(Pk::all(T(0)), n2);
  const Pk inv = T(1) / sqrt(select(ok, n2, Pk::all(T(1))));
  const auto unit = [&](Pk c, Pk s) {
    return CS<T, P>{select(ok, c * inv, Pk::all(T(1))), select(ok, s * inv, Pk::all(T(0)))};
  };
  return {{unit(b * a_c - xi * a_s, b * a_s + xi * a_c), unit(b * a_c + xi * a_s, b * a_s - xi * a_c)},
          ls, {b, xi}};
}

/// Subproblem 4, a_s sin + a_c cos = b with residual tolerance t, per lane: exact when
/// |b| <= |A| + t (the offset xi = sqrt(|A|^2 - b^2) clamped at 0, a double root at the
/// tangent), else least-squares, xi = 0: its one root, twice.
template <typename T, typename P>
EIGEN_STRONG_INLINE Roots<T, P> sp4(Pack<T, P> a_s, Pack<T, P> a_c, Pack<T, P> b, Pack<T, P> t) {
  using Pk = Pack<T, P>;
  const Pk zero = Pk::all(T(0));
  const Pk norm_A2 = a_s * a_s + a_c * a_c;
  const Pk excess = abs(b) - t;
  const Pk ls = less(zero, excess) & less(norm_A2, excess * excess);
  const Pk xi = sqrt(max(norm_A2 - b * b, zero));
  return roots_xi(a_s, a_c, b, xi, ls);
}

/// The two root pairs of Subproblem 2 per lane: (t1[i], t2[i]) is solution i, and the lanes
/// with only a least-squares pair (both entries carry it then).
template <typename T, typename P> struct Roots2 {
  CS<T, P> t1[2], t2[2];
  Pack<T, P> ls;
};

/// Subproblem 2, R(k1, theta1) p1 = R(k2, theta2) p2 for constant unit axes k1, k2 (not
/// parallel) and per-lane vectors p1, p2, on the unit-scaled vectors u1 = p1 / |p1|,
/// u2 = p2 / |p2| as IK-Geo does. Both sides are a point z of the unit sphere on the cone of
/// u1 about k1 (k1.z = k1.u1) and on that of u2 about k2 (k2.z = k2.u2):
///   z = alpha k1 + beta k2 + gamma (k1 x k2),  c = k1.k2,
///   alpha = (k1.u1 - c k2.u2) / (1 - c^2),  beta = (k2.u2 - c k1.u1) / (1 - c^2),
///   gamma = +-sqrt(1 - |alpha k1 + beta k2|^2) / s,  s^2 = 1 - c^2,
/// root 0 taking +, root 1 -; each angle then by Subproblem 1 onto z. 1 - |alpha k1 + beta
/// k2|^2 is taken as (rho1^2 s^2 - (d2 - c d1)^2) / s^2, with d_i = k_i.u_i and rho1 =
/// |k1 x u1| from a cross product (or the same with 1 and 2 swapped, whichever rho is
/// smaller): next to the shoulder singularity (u1 nearly on k1) 1 - d1^2 would give rho1 only
/// to the square root of the rounding, and z would miss u1's narrow circle by 1e-8 (seen on a
/// tilted IRB 120 with the wrist centre on axis 1: 1.8e-9 m). Least-squares where the cones
/// do not meet (1 - |alpha k1 + beta k2|^2 below -t: gamma = 0, the point between them), or
/// where |p1| and |p2| differ by more than t of the larger. A zero vector counts as itself
/// (u = 0), so nothing divides by zero.
template <typename T, typename P>
EIGEN_STRONG_INLINE Roots2<T, P> sp2(const Vec3<T>& k1, const V3<T, P>& p1, const Vec3<T>& k2,
                                     const V3<T, P>& p2, T t) {
  using Pk = Pack<T, P>;
  const Pk zero = Pk::all(T(0)), one = Pk::all(T(1));
  const Pk r1 = sqrt(squared_norm(p1)), r2 = sqrt(squared_norm(p2));
  const V3<T, P> u1 = (one / select(less(zero, r1), r1, one)) * p1;
  const V3<T, P> u2 = (one / select(less(zero, r2), r2, one)) * p2;
  const T c = k1.dot(k2), inv_s2 = T(1) / (T(1) - c * c);
  const Pk d1 = dot(k1, u1), d2 = dot(k2, u2);
  const Pk e1 = d2 - c * d1, e2 = d1 - c * d2;  // beta s^2, alpha s^2
  const Pk alpha = e2 * inv_s2, beta = e1 * inv_s2;
  // g2 = s^2 (1 - |alpha k1 + beta k2|^2) = s^4 gamma^2, from the narrower circle.
  const T s2 = T(1) - c * c;
  const Pk rho1_sq = squared_norm(cross(k1, u1)), rho2_sq = squared_norm(cross(k2, u2));
  const Pk g2 = select(less_equal(rho1_sq, rho2_sq), madd(rho1_sq, Pk::all(s2), -(e1 * e1)),
                       madd(rho2_sq, Pk::all(s2), -(e2 * e2)));
  const Pk ls = less(g2, Pk::all(-t * s2)) | less(Pk::all(t) * max(r1, r2), abs(r1 - r2));
  const Pk gamma = sqrt(max(g2, zero)) * inv_s2;
  const Vec3<T> k12 = k1.cross(k2);
  Roots2<T, P> out;
  out.ls = ls;
  for (int i = 0; i < 2; ++i) {
    const Pk g = i == 0 ? gamma : -gamma;
    const V3<T, P> z = {madd(k1.x(), alpha, madd(k2.x(), beta, g * k12.x())),
                        madd(k1.y(), alpha, madd(k2.y(), beta, g * k12.y())),
                        madd(k1.z(), alpha, madd(k2.z(), beta, g * k12.z()))};
    // Subproblem 1: R(k, theta) u = z by theta = atan2(k.(u x z), u.z - (k.u)(k.z)).
    const auto sp1 = [&](const Vec3<T>& k, const V3<T, P>& u) {
      const V3<T, P> kxu = cross(k, u);
      return unit_pair(-dot(cross(k, kxu), z), dot(kxu, z));
    };
    out.t1[i] = sp1(k1, u1), out.t2[i] = sp1(k2, u2);
  }
  return out;
}

/// Subproblem 4 in its spherical form: the angle q with k^T R(h, q) u = k^T v for unit
/// vectors k, h, u (the arm's constants) and v (the pose's). w = R(h, q) u runs on a cone
/// about h (half-angle beta) and k is gamma from h, so the angle phi between k and w obeys
/// the haversine law
///   hav(phi) = hav(gamma - beta) + sin(gamma) sin(beta) hav(delta),
/// delta the turn from q_A, where w is nearest k: the roots are q_A +- delta. hav(phi) comes
/// from ||k x v|| and k.v without cancellation, so q keeps its digits next to the
/// singularity w = +-k (the plain form |A|^2 - b^2 loses half of them there: a UR wrist
/// 2e-10 rad from perpendicular then missed its pose by 3e-8 rad).
template <typename T> class Cone {
 public:
  Cone() = default;
  Cone(const Vec3<T>& k, const Vec3<T>& h, const Vec3<T>& u) {
    // SP4 coefficients of k^T R(h, q) u: a_s = k.(h x u), a_c = -k.(h x (h x u)).
    const Vec3<T> hxu = h.cross(u);
    const T a_s = k.dot(hxu), a_c = -k.dot(h.cross(hxu));
    const T norm_A = std::max(std::sqrt(a_s * a_s + a_c * a_c), std::numeric_limits<T>::min());
    c_A_ = a_c / norm_A, s_A_ = a_s / norm_A;
    const T gamma = std::atan2(k.cross(h).norm(), k.dot(h));
    const T beta = std::atan2(h.cross(u).norm(), h.dot(u));
    hav_min_ = std::sin(T(0.5) * (gamma - beta)) * std::sin(T(0.5) * (gamma - beta));
    cos_max_ = std::cos(T(0.5) * (gamma + beta)) * std::cos(T(0.5) * (gamma + beta));
    scale_ = T(1) / norm_A;  // 1 / (sin(gamma) sin(beta)) = 1 / |A|
    tol_ = T(0.5) * tol<T>() * scale_;
  }

  /// q = q_A +- delta from cos phi = k.v and sin^2 phi = ||k x v||^2, by the half-angle
  /// sines and cosines of delta,
  ///   sin^2(delta / 2) = (hav(phi) - hav(gamma - beta)) / |A|,
  ///   cos^2(delta / 2) = (cos^2(phi / 2) - cos^2((gamma + beta) / 2)) / |A|,
  /// each written without cancellation: hav(phi) = sin^2 phi / (2 (1 + cos phi)) where
  /// cos phi >= 0, cos^2(phi / 2) = sin^2 phi / (2 (1 - cos phi)) where cos phi < 0, so q
  /// keeps its digits at both singularities (delta near 0 and near pi). Either square below
  /// zero by more than the tolerance: least-squares, w as near v as the cone allows.
  template <typename P> Roots<T, P> solve(Pack<T, P> cos_phi, Pack<T, P> sin2_phi) const {
    using Pk = Pack<T, P>;
    const Pk zero = Pk::all(T(0)), one = Pk::all(T(1));
    const Pk near = less_equal(zero, cos_phi);  // nearer k than -k
    const Pk t = sin2_phi / (T(2) * (one + abs(cos_phi)));  // the small one of the two
    const Pk hav_phi = select(near, t, T(0.5) * (one - cos_phi));
    const Pk cos2_phi = select(near, T(0.5) * (one + cos_phi), t);
    const Pk u = (hav_phi - hav_min_) * scale_;   // sin^2(delta / 2)
    const Pk w = (cos2_phi - cos_max_) * scale_;  // cos^2(delta / 2)
    const Pk tol = Pk::all(-tol_);
    const Pk ls = less(u, tol) | less(w, tol);
    const Pk su = max(u, zero), sw = max(w, zero);
    const Pk n = su + sw;  // 1 to rounding; dividing by it keeps (c, s) a unit pair
    const Pk inv = T(1) / select(less(zero, n), n, one);
    const Pk c = (sw - su) * inv, s = T(2) * sqrt(su * sw) * inv;
    return {{{c_A_ * c - s_A_ * s, s_A_ * c + c_A_ * s}, {c_A_ * c + s_A_ * s, s_A_ * c - c_A_ * s}},
            ls, {c, s}};
  }

  /// q_A, the centre of the roots (Roots::spread is delta).
  T centre() const { return std::atan2(s_A_, c_A_); }

 private:
  T c_A_ = 1, s_A_ = 0, hav_min_ = 0, cos_max_ = 0, scale_ = 1, tol_ = 0;
};

}  // namespace lanes
}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
