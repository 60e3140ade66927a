/// Many poses of one UR-style arm at once: URSolver's subproblems on SIMD lanes, one pose per
/// lane, every branch of the scalar solver turned into a per-lane select.
#pragma once

#include <array>

#include "geoik/atan2.hpp"
#include "geoik/lanes.hpp"
#include "geoik/ur_ik.hpp"

namespace geoik {

/// Solves stacks of poses: the same answers as URSolver::solve (to rounding: the operations
/// are the same, in the same order, one pose per SIMD lane), with the same flags.
/// Layout, as NumPy's C order: R (n, 3, 3) row-major, p (n, 3), Q (n, 8, 6), is_ls (n, 8).
/// A pose with a non-finite entry gets NaN rows, as the scalar solver gives them.
/// No heap allocation.
template <typename T> class URStackSolver {
 public:
  using Pack = lanes::Pack<T>;
  static constexpr int W = Pack::size;  // poses per pass

  explicit URStackSolver(const Kinematics<T>& kin) : s_(kin) {}
  const URSolver<T>& scalar() const { return s_; }

  /// All 8 solutions of n poses.
  void solve(std::ptrdiff_t n, const T* R, const T* p, T* Q, bool* is_ls) const {
    const std::ptrdiff_t head = n - n % W;  // whole passes of W poses
    for (std::ptrdiff_t i = 0; i < head; i += W)
      solve_lanes(R + 9 * i, p + 3 * i, -1, Q + 48 * i, is_ls + 8 * i);
    for (std::ptrdiff_t i = head; i < n; ++i) {  // the last few poses, one at a time
      const auto sol = s_.solve(pose_R(R, i), pose_p(p, i));
      for (int j = 0; j < 8; ++j) {
        for (int k = 0; k < 6; ++k) Q[48 * i + 6 * j + k] = sol[j][k];
        is_ls[8 * i + j] = sol.is_ls[j];
      }
    }
  }

  /// Solution `branch` (4*b1 + 2*b5 + b3) of n poses alone: Q (n, 6), is_ls (n,).
  void solve_branch(std::ptrdiff_t n, const T* R, const T* p, int branch, T* Q,
                    bool* is_ls) const {
    const std::ptrdiff_t head = n - n % W;
    for (std::ptrdiff_t i = 0; i < head; i += W)
      solve_lanes(R + 9 * i, p + 3 * i, branch, Q + 6 * i, is_ls + i);
    for (std::ptrdiff_t i = head; i < n; ++i) {
      const auto sol = s_.solve_branch(pose_R(R, i), pose_p(p, i), branch);
      for (int k = 0; k < 6; ++k) Q[6 * i + k] = sol.first[k];
      is_ls[i] = sol.second;
    }
  }

 private:
  using V3 = lanes::V3<T>;

  static Mat3<T> pose_R(const T* R, std::ptrdiff_t i) {
    return Eigen::Map<const Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R + 9 * i);
  }
  static Vec3<T> pose_p(const T* p, std::ptrdiff_t i) {
    return Vec3<T>(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  }
  using CS = lanes::CS<T>;

  /// Subproblem 4's two roots (detail::sp4_case, detail::sp4_pairs_xi) per lane: a least-
  /// squares lane has xi = 0, where both roots are its one root, flagged in ls.
  struct Roots {
    CS r[2];
    Pack ls;
  };
  static Roots sp4_lanes(Pack a_s, Pack a_c, Pack b, Pack t) {
    const Pack zero = Pack::all(T(0));
    const Pack norm_A2 = a_s * a_s + a_c * a_c;
    const Pack excess = lanes::abs(b) - t;
    const Pack ls = lanes::less(zero, excess) & lanes::less(norm_A2, excess * excess);
    const Pack gap2 = norm_A2 - b * b;
    // A least-squares lane has b^2 > |A|^2, so its xi is 0 too: its one root, twice.
    const Pack xi = lanes::sqrt(lanes::max(gap2, zero));
    return roots_xi(a_s, a_c, b, xi, ls);
  }
  static Roots roots_xi(Pack a_s, Pack a_c, Pack b, Pack xi, Pack ls) {
    const Pack n2 = (b * b + xi * xi) * (a_s * a_s + a_c * a_c);
    const Pack ok = lanes::less(Pack::all(T(0)), n2);
    const Pack inv = T(1) / lanes::sqrt(lanes::select(ok, n2, Pack::all(T(1))));
    const auto unit = [&](Pack c, Pack s) {  // as from_xy: (1, 0) for a zero direction
      return CS{lanes::select(ok, c * inv, Pack::all(T(1))),
                lanes::select(ok, s * inv, Pack::all(T(0)))};
    };
    return {{unit(b * a_c - xi * a_s, b * a_s + xi * a_c),
             unit(b * a_c + xi * a_s, b * a_s - xi * a_c)},
            ls};
  }

  /// W poses: every branch (only = -1; Q (W, 8, 6), is_ls (W, 8)) or branch `only`
  /// (Q (W, 6), is_ls (W)).
  void solve_lanes(const T* R, const T* p, int only, T* Q, bool* is_ls) const {
    // Gather: entry k of every pose into one pack.
    std::array<T, W> tmp;
    const auto gather = [&](const T* base, int stride, int k) {
      for (int j = 0; j < W; ++j) tmp[j] = base[stride * j + k];
      return Pack::load(tmp.data());
    };
    Pack R_0T[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_0T[r][c] = gather(R, 9, 3 * r + c);
    const V3 p_0T{gather(p, 3, 0), gather(p, 3, 1), gather(p, 3, 2)};
    // A pose with a non-finite entry: NaN rows (the scalar solver's NaN propagates likewise).
    // x - x is NaN exactly where x is NaN or infinite.
    Pack sum = (p_0T.x - p_0T.x) + (p_0T.y - p_0T.y) + (p_0T.z - p_0T.z);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) sum = sum + (R_0T[r][c] - R_0T[r][c]);
    std::array<T, W> finite_check;
    sum.store(finite_check.data());
    const T nan = std::numeric_limits<T>::quiet_NaN();

    if (only >= 0) {
      const auto bit = [&](int k) {
        return lanes::less(Pack::all(T(0.5)), Pack::all(T((only >> k) & 1)));
      };
      const Branch one = solve_branches(R_0T, p_0T, bit(2), bit(1), bit(0));
      std::array<std::array<T, W>, 6> q;
      for (int k = 0; k < 6; ++k) one.q[k].store(q[k].data());
      std::array<T, W> ls;
      one.ls.store(ls.data());
      for (int j = 0; j < W; ++j) {
        const bool nan_pose = !(finite_check[j] == T(0));
        for (int k = 0; k < 6; ++k) Q[6 * j + k] = nan_pose ? nan : q[k][j];
        is_ls[j] = !(ls[j] == T(0));  // a mask lane is all ones (a NaN) or 0
      }
      return;
    }

    std::array<Pack, 30> y, x;
    std::array<Pack, 8> flags;
    chain<false>(R_0T, p_0T, nullptr, [&](int i, Pack yi, Pack xi) { y[i] = yi, x[i] = xi; },
          [&](int i, Pack ls) { flags[i] = ls; });
    std::array<std::array<T, W>, 30> a;
    for (int k = 0; k < 30; ++k) Pack{atan2_packet<T>(y[k].v, x[k].v)}.store(a[k].data());
    std::array<std::array<T, W>, 8> ls;
    for (int i = 0; i < 8; ++i) flags[i].store(ls[i].data());
    for (int j = 0; j < W; ++j) {
      const bool nan_pose = !(finite_check[j] == T(0));
      for (int i = 0; i < 8; ++i) {
        const int b1 = i >> 2, i15 = i >> 1;
        const T q2 = a[22 + i][j], q3 = a[14 + i][j];
        T* q = Q + 48 * j + 6 * i;
        q[0] = a[b1][j], q[1] = q2, q[2] = q3, q[3] = wrap_to_pi(a[6 + i15][j] - q2 - q3);
        q[4] = a[2 + i15][j], q[5] = a[10 + i15][j];
        if (nan_pose)
          for (int k = 0; k < 6; ++k) q[k] = nan;
        is_ls[8 * j + i] = !(ls[i][j] == T(0));
      }
    }
  }

 public:
  /// One solution per lane, of W poses given as packs: lane l's branch is 4*b1 + 2*b5 + b3
  /// with its bits in the lane masks b1, b5, b3. The calibrated solver's lanes are the 8
  /// branches of one pose. q in [-pi, pi]; ls the least-squares flag (a mask).
  struct Branch {
    std::array<Pack, 6> q;
    Pack ls;
  };
  Branch solve_branches(const Pack (&R_0T)[3][3], const V3& p_0T, Pack b1, Pack b5,
                        Pack b3) const {
    std::array<Pack, 30> y, x;  // the slots of branch 0, as URSolver::solve_branch uses
    Branch out;
    const Pack bits[3] = {b3, b5, b1};
    chain<true>(R_0T, p_0T, bits, [&](int i, Pack yi, Pack xi) { y[i] = yi, x[i] = xi; },
          [&](int, Pack ls) { out.ls = ls; });
    const auto angle = [&](int k) { return Pack{atan2_packet<T>(y[k].v, x[k].v)}; };
    const Pack q2 = angle(22), q3 = angle(14);
    out.q = {angle(0), q2, q3, lanes::wrap_to_pi(angle(6) - q2 - q3), angle(2), angle(10)};
    return out;
  }

 private:
  /// URSolver::atan2_arguments on lanes: the (y, x) of every returned angle to put(i, y, x)
  /// at the index layout of URSolver::solve, and each solution's flag to flag(i, ls). Every
  /// branch; or, per_lane, one branch per lane with bits = {b3, b5, b1} (lane masks), each
  /// subproblem's root chosen by the lane's bit, at the indices of branch 0.
  template <bool per_lane, typename Put, typename Flag>
  void chain(const Pack (&R_0T)[3][3], const V3& p_0T, const Pack* bits, Put put_xy,
             Flag flag) const {
    const URSolver<T>& s = s_;
    constexpr int roots = per_lane ? 1 : 2;
    const auto pick = [&](const Roots& r, int bit, int b) {
      if constexpr (per_lane)
        return CS{lanes::select(bits[bit], r.r[1].c, r.r[0].c),
                  lanes::select(bits[bit], r.r[1].s, r.r[0].s)};
      else
        return r.r[b];
    };
    const auto put = [&](int i, const CS& a) { put_xy(i, a.s, a.c); };

    // R_06 = R_0T R_6T^T, p_06 = p_0T - p_01 - R_06 p_6T, and R_06 h6, R_06 x6.
    const Mat3<T>& R_6T = s.kin_.R_6T;
    Pack R_06[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        R_06[r][c] = R_0T[r][0] * R_6T(c, 0) + R_0T[r][1] * R_6T(c, 1) + R_0T[r][2] * R_6T(c, 2);
    const auto times = [&](const Vec3<T>& v) {
      return V3{R_06[0][0] * v.x() + R_06[0][1] * v.y() + R_06[0][2] * v.z(),
                R_06[1][0] * v.x() + R_06[1][1] * v.y() + R_06[1][2] * v.z(),
                R_06[2][0] * v.x() + R_06[2][1] * v.y() + R_06[2][2] * v.z()};
    };
    const V3 p_06 = p_0T - V3::all(Vec3<T>(s.kin_.P.col(0))) - times(s.kin_.P.col(6));
    const V3 R_06_h6 = times(s.h6_), R_06_x6 = times(s.x6_);

    const Pack h1_p = lanes::dot(s.h1_, p_06);
    const Roots q1 = sp4_lanes(lanes::dot(s.g1_s_, p_06), lanes::dot(s.g1_c_, p_06),
                               s.b1_ - s.h12_ * h1_p,
                               s.fold_ * lanes::sqrt(lanes::squared_norm(p_06)));
    const Pack zero = Pack::all(T(0));
    const Vec3<T> h2xp45 = s.h2_.cross(s.p_45_);
    for (int b1 = 0; b1 < roots; ++b1) {
      const CS c1 = pick(q1, 2, b1), c1_inv = c1.inverse();
      put(b1, c1);
      const V3 p_16 = lanes::rotate(s.h1_, c1_inv, p_06);
      const V3 v = lanes::rotate(s.h1_, c1_inv, R_06_h6);
      const V3 u = lanes::rotate(s.h1_, c1_inv, R_06_x6);
      const Pack h2_v = lanes::dot(s.h2_, v);
      const Pack h2xv2 = lanes::squared_norm(lanes::cross(s.h2_, v));
      const Roots q5 =
          s.wrist_perpendicular_
              ? roots_xi(Pack::all(s.a5_s_), Pack::all(s.a5_c_), h2_v, lanes::sqrt(h2xv2), zero)
              : sp4_lanes(Pack::all(s.a5_s_), Pack::all(s.a5_c_), h2_v - s.b5_,
                          Pack::all(s.eps_));

      for (int b5 = 0; b5 < roots; ++b5) {
        const int i15 = 2 * b1 + b5;
        const CS c5 = pick(q5, 1, b5);
        put(2 + i15, c5);
        const V3 w = lanes::rotate(s.h5_, c5, s.h6_);
        const Pack singular = lanes::less_equal(
            lanes::min(lanes::squared_norm(lanes::cross(s.h2_, w)), h2xv2),
            Pack::all(s.eps_ * s.eps_));
        // q14 by SP1 (w onto v about h2), as a unit pair.
        const V3 kxw = lanes::cross(s.h2_, w);
        CS c14 = lanes::unit_pair(-lanes::dot(lanes::cross(s.h2_, kxw), v), lanes::dot(kxw, v));
        if (lanes::any(singular)) {  // rare: only then the wrist-singular rule's extra work
          const Roots reach = solve_q3(p_16 - V3::all(s.p_45_));
          const Pack a_s = lanes::dot(h2xp45, p_16);
          const Pack a_c = -lanes::dot(s.h2_.cross(h2xp45), p_16);
          const Pack p16_2 = lanes::squared_norm(p_16);
          const Pack b = T(0.5) * (p16_2 + s.p_45_.squaredNorm() - s.r_mid2_) -
                         lanes::dot(s.h2_, p_16) * s.h2_.dot(s.p_45_);
          const CS mid = pick(sp4_lanes(a_s, a_c, b, s.eps_ * lanes::sqrt(p16_2) * s.p_45_.norm()),
                              1, b5);
          const CS zero_angle{Pack::all(T(1)), zero};
          const CS alt{lanes::select(reach.ls, mid.c, zero_angle.c),
                       lanes::select(reach.ls, mid.s, zero_angle.s)};
          c14 = {lanes::select(singular, alt.c, c14.c), lanes::select(singular, alt.s, c14.s)};
        }
        put(6 + i15, c14);
        const V3 R_56_x6 = lanes::rotate(s.h5_, c5.inverse(), lanes::rotate(s.h2_, c14.inverse(), u));
        put_xy(10 + i15, lanes::dot(s.y6_, R_56_x6), lanes::dot(s.x6_, R_56_x6));
        const V3 d = p_16 - lanes::rotate(s.h2_, c14, s.p_45_);
        const Roots q3 = solve_q3(d);

        for (int b3 = 0; b3 < roots; ++b3) {
          const int i = 4 * b1 + 2 * b5 + b3;
          const CS c3 = pick(q3, 0, b3);
          put(14 + i, c3);
          const V3 p_24 = V3::all(s.p_23_) + lanes::rotate(s.h2_, c3, s.p_34_);
          const V3 kxp = lanes::cross(s.h2_, p_24);
          put_xy(22 + i, lanes::dot(kxp, d), -lanes::dot(lanes::cross(s.h2_, kxp), d));
          flag(i, q1.ls | q5.ls | q3.ls);
        }
      }
    }
  }

  Roots solve_q3(const V3& d) const {
    const URSolver<T>& s = s_;
    return sp4_lanes(Pack::all(s.a3_s_), Pack::all(s.a3_c_),
                     s.half_l2_ - T(0.5) * lanes::squared_norm(d) - s.b3_, Pack::all(s.t3_));
  }

  URSolver<T> s_;
};

}  // namespace geoik
