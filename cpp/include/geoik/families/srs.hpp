/// The SRS family of 7-joint arms (KUKA LBR iiwa, Rokae xMate Pro7): a spherical shoulder
/// (axes 1, 2, 3 meet in the shoulder point S), an elbow (axis 4) and a spherical wrist (axes
/// 5, 6, 7 meet in the wrist centre W). A pose leaves one degree of freedom, the elbow's turn
/// about the shoulder-wrist line, which the SEW angle psi of Elias and Wen fixes
/// (docs/seven_dof.md). For one psi there are up to 8 solutions, each from Subproblems 4 (the
/// elbow, in SP3's form) and the cone form of SP4 with SP1 (the shoulder and the wrist, as
/// spherical::Wrist solves a 6R wrist), all over the lane type. Not a 6R family: it is not in
/// the registry (families.hpp); the bindings bind it on its own.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "geoik/axes.hpp"
#include "geoik/branch_sweep.hpp"
#include "geoik/brent.hpp"
#include "geoik/closest.hpp"
#include "geoik/families/spherical_wrist.hpp"
#include "geoik/family.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/lane_io.hpp"
#include "geoik/lane_math.hpp"
#include "geoik/lane_sp.hpp"
#include "geoik/lanes.hpp"

namespace geoik {

/// The SEW angle's reference direction (Elias and Wen). With e the unit vector from the
/// shoulder point S to the wrist centre W, x(e) is a unit vector perpendicular to e and
/// psi is the angle, about e (right-handed), from x(e) to the elbow's direction (the elbow's
/// offset from the line SW, or where the elbow is straight the direction n x e, n the elbow
/// axis; docs/seven_dof.md). Two choices of x(e):
///   conventional   x = r - (r.e) e, normalised: psi measured from the half-plane of e and
///                  r. Singular on the whole line e = +-r (x vanishes); there x is taken as
///                  a fixed unit vector perpendicular to r.
///   stereographic  x = r - (e.r) / (1 + e.t) (e + t), normalised (r perpendicular to t):
///                  r carried from t to e along their great circle (the rotation taking t to
///                  e about t x e). Smooth for every e but the pole e = -t, a half-line from
///                  the shoulder that can be placed out of reach; there x = r is taken.
enum class SewKind { conventional, stereographic };

template <typename T> struct Sew {
  SewKind kind = SewKind::stereographic;
  Vec3<T> r = Vec3<T>::UnitX();  // the reference vector
  Vec3<T> t = Vec3<T>::UnitZ();  // stereographic: the pole is e = -t

  /// r and t made unit and, for the stereographic angle, r perpendicular to t. Throws
  /// std::invalid_argument on a zero vector or r parallel to t.
  Sew normalised() const {
    Sew s = *this;
    if (!(r.norm() > T(0)) || !std::isfinite(double(r.norm())))
      throw std::invalid_argument("the SEW reference vector r must be a finite non-zero 3-vector");
    s.r = r.normalized();
    if (kind == SewKind::stereographic) {
      if (!(t.norm() > T(0)) || !std::isfinite(double(t.norm())))
        throw std::invalid_argument("the SEW vector t must be a finite non-zero 3-vector");
      s.t = t.normalized();
      const Vec3<T> rp = s.r - s.r.dot(s.t) * s.t;
      if (!(rp.norm() > T(1e-6)))
        throw std::invalid_argument("the stereographic SEW vectors r and t must not be parallel");
      s.r = rp.normalized();
    }
    return s;
  }

  /// The fallback where x(e) is undefined (conventional: e on the line of r).
  Vec3<T> fallback() const { return kind == SewKind::conventional ? perpendicular(r) : r; }

  /// x(e) per lane for unit e, and the unit y(e) = e x x(e).
  template <typename P>
  void axes(const lanes::V3<T, P>& e, lanes::V3<T, P>& x, lanes::V3<T, P>& y) const {
    using Pk = lanes::Pack<T, P>;
    using V3 = lanes::V3<T, P>;
    const Pk zero = Pk::all(T(0)), one = Pk::all(T(1));
    V3 v;
    Pk bad;
    if (kind == SewKind::conventional) {
      v = V3::all(r) - lanes::dot(r, e) * e;
      bad = lanes::less_equal(lanes::squared_norm(v), Pk::all(tol<T>() * tol<T>()));
    } else {
      const Pk den = one + lanes::dot(t, e);
      bad = lanes::less_equal(den, Pk::all(tol<T>()));
      const Pk f = lanes::dot(r, e) / lanes::select(bad, one, den);
      v = V3::all(r) - f * (e + V3::all(t));
    }
    const V3 fb = V3::all(fallback());
    v = {lanes::select(bad, fb.x, v.x), lanes::select(bad, fb.y, v.y), lanes::select(bad, fb.z, v.z)};
    const Pk n2 = lanes::squared_norm(v);
    const Pk inv = one / lanes::sqrt(lanes::select(lanes::less(zero, n2), n2, one));
    x = inv * v;
    y = lanes::cross(e, x);
  }
};

/// Inverse kinematics of an SRS arm for a given SEW angle.
///
/// Preconditions (the form, SRSFamily::form): joint origins 1, 2, 3 at the shoulder point S
/// (p_01 = S, p_12 = p_23 = 0), joint origin 4 at E0, the point of axis 4 nearest S, and
/// joint origins 5, 6, 7 at the wrist centre W (p_56 = p_67 = 0); p_34 and p_45 are both
/// perpendicular to h4 (the family's condition: axis 4 is normal to the plane S, E, W).
/// With W = p_0T - R_07 p_7T and d = |W - S|, e = (W - S) / d:
///   q4       SP4 (SP3's form)  |p_34 + R(h4, q4) p_45| = d       (two roots, the elbow)
///   R_03     the shoulder's rotation that takes u = p_34 + R(h4, q4) p_45 to d e and h4 to
///            s (e x e_psi), e_psi = cos psi x(e) + sin psi y(e), s = +-1 the side of p_34
///            from u about h4: so the elbow S + R_03 p_34 lies on the half-plane of psi
///   q1, q2, q3  the spherical shoulder from R_03 (spherical::Wrist on h1, h2, h3)
///   q5, q6, q7  the spherical wrist from R_47 = (R_03 R(h4, q4))^T R_07
/// Output: always 8 rows, solution 4*b4 + 2*b2 + b6 taking root b4 of q4 (elbow), b2 of q2
/// (shoulder) and b6 of q6 (wrist). Where the elbow cannot bring W to its distance from S
/// (out of reach), q4's least-squares root fills both elbow branches, flagged is_ls; the arm
/// then points at the pose's wrist centre, as near as it reaches. Angles in [-pi, pi].
/// Singular cases: the elbow straight or folded (d = |L1 +- L2|): the two q4 roots meet;
/// the shoulder (q2 = 0, axes 1 and 3 in line) and the wrist (q6 = 0): only q1 + q3 (q5 +
/// q7) is fixed, q1 = 0 (q5 = 0) is taken; the SEW reference's own singularity (Sew). No
/// heap.
template <typename T> class SRSSolver {
 public:
  static constexpr int max_solutions = 8, dof = 7;
  using Scalar = T;
  using Q = Eigen::Matrix<T, 7, 1>;

  SRSSolver(const Kinematics<T, 7>& kin, const std::array<T, 7>& sign, const Sew<T>& sew)
      : kin_(kin), sign_(sign), sew_(sew.normalised()),
        shoulder_(Vec3<T>(kin.H.col(0)), Vec3<T>(kin.H.col(1)), Vec3<T>(kin.H.col(2))),
        wrist_(Vec3<T>(kin.H.col(4)), Vec3<T>(kin.H.col(5)), Vec3<T>(kin.H.col(6))) {
    h3_ = kin.H.col(2), h4_ = kin.H.col(3), h7_ = kin.H.col(6);
    x3_ = perpendicular(h3_), x7_ = perpendicular(h7_);
    S_ = kin.P.col(0), p_34_ = kin.P.col(3), p_45_ = kin.P.col(4), p_7T_ = kin.P.col(7);
    // q4: p_34^T R(h4, q4) p_45 = (d^2 - |p_34|^2 - |p_45|^2) / 2 as a_s sin + a_c cos = b.
    const Vec3<T> kxp = h4_.cross(p_45_);
    a4_s_ = p_34_.dot(kxp);
    a4_c_ = -p_34_.dot(h4_.cross(kxp));
    b4_ = p_34_.dot(h4_) * h4_.dot(p_45_);
    q4_centre_ = std::atan2(a4_s_, a4_c_);
    q2_centre_ = shoulder_.q5_centre();
    q6_centre_ = wrist_.q5_centre();
    half_l2_ = T(0.5) * (p_34_.squaredNorm() + p_45_.squaredNorm());
    t4_ = std::max(tol<T>(), T(1e-12)) * std::sqrt(p_34_.squaredNorm() * p_45_.squaredNorm());
    tiny_ = tol<T>() * arm_size(kin);
    straight_ = tol<T>() * p_34_.norm();
  }

  const Kinematics<T, 7>& kin() const { return kin_; }
  const std::array<T, 7>& sign() const { return sign_; }
  const Sew<T>& sew() const { return sew_; }

  /// Every solution of one pose per lane, each lane with its own psi (cos, sin).
  template <typename P>
  void solve_lanes(const lanes::PoseIn<T, P>& X, const lanes::CS<T, P>& psi,
                   lanes::SolutionsOut<T, P, 8, 7>& out) const {
    using Pk = lanes::Pack<T, P>;
    std::array<Pk, slots> y, x, a;
    std::array<Pk, 5> twin;
    chain<false>(X, psi, static_cast<const Pk*>(nullptr),
                 [&](int i, Pk yi, Pk xi) { y[i] = yi, x[i] = xi; },
                 [&](int i, Pk ls) { out.ls[i] = ls; }, [&](int i, Pk ls) { twin[i] = ls; });
    lanes::atan2_lanes(y, x, a);
    for (int i = 0; i < 8; ++i) {
      const int b4 = i >> 2, b2 = (i >> 1) & 1, b6 = i & 1, i42 = i >> 1;
      const Pk q4 = lanes::from_centre(q4_centre_, a[0], twin[0], b4);
      const Pk q2 = lanes::from_centre(q2_centre_, a[1 + b4], twin[1 + b4], b2);
      const Pk q6 = lanes::from_centre(q6_centre_, a[11 + b4], twin[3 + b4], b6);
      assemble(a[3 + i42], q2, a[7 + i42], q4, a[13 + i], q6, a[21 + i], out.q[i]);
    }
  }

  /// One solution per lane: lane l's branch is branch[l] in [0, 8).
  template <typename P>
  void solve_branch_lanes(const lanes::PoseIn<T, P>& X, const lanes::CS<T, P>& psi,
                          lanes::Pack<T, P> branch, lanes::SolutionsOut<T, P, 1, 7>& out) const {
    using Pk = lanes::Pack<T, P>;
    const std::array<Pk, 3> bits = lanes::branch_bits(branch);  // {b6, b2, b4}
    std::array<Pk, 7> y, x, a;
    std::array<Pk, 3> twin;
    // Branch 0's slots: q4's spread 0, q2's 1, q1 3, q3 7, q6's spread 11, q5 13, q7 21.
    const auto slot = [](int i) {
      return int(i >= 1) + int(i >= 3) + int(i >= 7) + int(i >= 11) + int(i >= 13) + int(i >= 21);
    };
    chain<true>(X, psi, bits.data(), [&](int i, Pk yi, Pk xi) { y[slot(i)] = yi, x[slot(i)] = xi; },
                [&](int, Pk ls) { out.ls[0] = ls; }, [&](int i, Pk ls) { twin[i == 0 ? 0 : i < 3 ? 1 : 2] = ls; });
    lanes::atan2_lanes(y, x, a);
    const Pk q4 = lanes::from_centre(q4_centre_, a[0], twin[0], bits[2]);
    const Pk q2 = lanes::from_centre(q2_centre_, a[1], twin[1], bits[1]);
    const Pk q6 = lanes::from_centre(q6_centre_, a[4], twin[2], bits[0]);
    assemble(a[2], q2, a[3], q4, a[5], q6, a[6], out.q[0]);
  }

  /// Two solutions per lane, both wrist roots of lane l's pair pair[l] in [0, 4) (branches
  /// 2 pair and 2 pair + 1): the elbow's and shoulder's work shared by the two.
  template <typename P>
  void solve_pair_lanes(const lanes::PoseIn<T, P>& X, const lanes::CS<T, P>& psi,
                        lanes::Pack<T, P> pair, lanes::SolutionsOut<T, P, 2, 7>& out) const {
    using Pk = lanes::Pack<T, P>;
    const std::array<Pk, 3> bits = lanes::branch_bits(T(2) * pair);  // {0, b2, b4}
    std::array<Pk, 9> y, x, a;
    std::array<Pk, 3> twin;
    // Slots: q4's spread 0, q2's 1, q1 2, q3 3, q6's spread 4, q5 5-6, q7 7-8 (by wrist root).
    const auto slot = [](int i) {
      return i < 1 ? 0 : i < 3 ? 1 : i < 7 ? 2 : i < 11 ? 3 : i < 13 ? 4 : i < 21 ? 5 + (i - 13) : 7 + (i - 21);
    };
    chain<true, true>(X, psi, bits.data(), [&](int i, Pk yi, Pk xi) { y[slot(i)] = yi, x[slot(i)] = xi; },
                      [&](int i, Pk ls) { out.ls[i] = ls; },
                      [&](int i, Pk ls) { twin[i == 0 ? 0 : i < 3 ? 1 : 2] = ls; });
    lanes::atan2_lanes(y, x, a);
    const Pk q4 = lanes::from_centre(q4_centre_, a[0], twin[0], bits[2]);
    const Pk q2 = lanes::from_centre(q2_centre_, a[1], twin[1], bits[1]);
    for (int b6 = 0; b6 < 2; ++b6)
      assemble(a[2], q2, a[3], q4, a[5 + b6], lanes::from_centre(q6_centre_, a[4], twin[2], b6), a[7 + b6],
               out.q[b6]);
  }

  /// The SEW angle of q (its inverse: ik(fk(q), sew_angle(q)) holds q among its solutions).
  /// The elbow's direction is its offset from the line SW, signed by the side of p_34 from
  /// u about h4 as the solve signs it, so a straight elbow has one too: n x e, n = R_03 h4
  /// (an offset within rounding of zero counts as side +1, in the solve too).
  T sew_angle(const Q& q_in) const {
    Q q;
    for (int j = 0; j < 7; ++j) q[j] = sign_[j] < T(0) ? -q_in[j] : q_in[j];
    Mat3<T> R_03 = Mat3<T>::Identity();
    for (int j = 0; j < 3; ++j) R_03 = R_03 * rot<T>(Vec3<T>(kin_.H.col(j)), q[j]);
    const Mat3<T> R_34 = rot<T>(h4_, q[3]);
    const Vec3<T> u = p_34_ + R_34 * p_45_;  // S to W in frame 3
    const T side = u.cross(p_34_).dot(h4_) < -straight_ * u.norm() ? T(-1) : T(1);
    lanes::V3<T, T> e, xs, ys;
    Vec3<T> ew = R_03 * u;
    const T d = ew.norm();
    ew = d > tiny_ ? Vec3<T>(ew / d) : sew_.fallback();
    e = lanes::V3<T, T>::all(ew);
    sew_.axes(e, xs, ys);
    const Vec3<T> n = R_03 * h4_;
    const Vec3<T> e_psi = side * n.cross(ew);
    const Vec3<T> x(xs.x.v, xs.y.v, xs.z.v), y(ys.x.v, ys.y.v, ys.z.v);
    return lanes::atan2(lanes::Pack<T, T>{e_psi.dot(y)}, lanes::Pack<T, T>{e_psi.dot(x)}).v;
  }

  /// Every solution of one pose R_0T, p_0T for the angle psi: Q (8, 7) row-major, is_ls (8,).
  /// The 8 branches side by side on Bytes-wide lanes: 32 (the default, as lanes::solve_pose
  /// runs a 6R family: 2 passes of 4 doubles, what a call from Python finds warm) or 64 (one
  /// pass of 8 doubles where the target has AVX-512: faster in a tight C++ loop).
  /// Pairs (the default): on 4 lanes or fewer each lane solves both wrist roots of one elbow
  /// and shoulder pair, one pass for the 8; else one branch a lane.
  template <int Bytes = 32, bool Pairs = true>
  void solve(const T* R, const T* p, T psi, T* Q_out, bool* is_ls) const {
    using SIMD = lanes::Pack<T, typename Eigen::internal::find_best_packet<T, Bytes / sizeof(T)>::type>;
    constexpr int W = SIMD::size;
    using Pk = SIMD;
    lanes::PoseIn<T, typename SIMD::Packet> X;
    bool good = std::isfinite(psi);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) X.R[r][c] = Pk::all(R[3 * r + c]), good &= std::isfinite(R[3 * r + c]);
    X.p = {Pk::all(p[0]), Pk::all(p[1]), Pk::all(p[2])};
    for (int k = 0; k < 3; ++k) good &= std::isfinite(p[k]);
    std::array<lanes::CS<T, typename SIMD::Packet>, 1> cs;
    lanes::sincos_lanes<T, typename SIMD::Packet, 1>({Pk::all(psi)}, cs);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    if (Pairs && W <= 4) {  // 4 lanes or fewer: both wrist roots in each lane, a pair a lane
      for (int first = 0; first < 4; first += W) {
        alignas(64) std::array<T, W> b;
        for (int l = 0; l < W; ++l) b[l] = T(std::min(first + l, 3));
        lanes::SolutionsOut<T, typename SIMD::Packet, 2, 7> out;
        solve_pair_lanes(X, cs[0], Pk::load(b.data()), out);
        for (int w = 0; w < 2; ++w) {
          alignas(64) std::array<std::array<T, W>, 7> q;
          alignas(64) std::array<T, W> ls;
          for (int k = 0; k < 7; ++k) out.q[w][k].store(q[k].data());
          out.ls[w].store(ls.data());
          for (int l = 0; l < W && first + l < 4; ++l) {
            const int row = 2 * (first + l) + w;
            for (int k = 0; k < 7; ++k) Q_out[7 * row + k] = good ? q[k][l] : nan;
            is_ls[row] = !good || ls[l] != T(0);
          }
        }
      }
      return;
    }
    for (int first = 0; first < 8; first += W) {
      alignas(64) std::array<T, W> b;
      for (int l = 0; l < W; ++l) b[l] = T(std::min(first + l, 7));
      lanes::SolutionsOut<T, typename SIMD::Packet, 1, 7> out;
      solve_branch_lanes(X, cs[0], Pk::load(b.data()), out);
      alignas(64) std::array<std::array<T, W>, 7> q;
      alignas(64) std::array<T, W> ls;
      for (int k = 0; k < 7; ++k) out.q[0][k].store(q[k].data());
      out.ls[0].store(ls.data());
      for (int l = 0; l < W && first + l < 8; ++l) {
        for (int k = 0; k < 7; ++k) Q_out[7 * (first + l) + k] = good ? q[k][l] : nan;
        is_ls[first + l] = !good || ls[l] != T(0);
      }
    }
  }

  /// One branch b of one pose for the angle psi, on a scalar lane.
  void solve_branch(const T* R, const T* p, T psi, int b, Q& q, bool& is_ls) const {
    using One = lanes::Pack<T, T>;
    lanes::PoseIn<T, T> X;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) X.R[r][c] = One{R[3 * r + c]};
    X.p = {One{p[0]}, One{p[1]}, One{p[2]}};
    std::array<lanes::CS<T, T>, 1> cs;
    lanes::sincos_lanes<T, T, 1>({One{psi}}, cs);
    lanes::SolutionsOut<T, T, 1, 7> out;
    solve_branch_lanes(X, cs[0], One{T(b)}, out);
    for (int j = 0; j < 7; ++j) q[j] = out.q[0][j].v;
    is_ls = lanes::any(out.ls[0]);
  }

  /// ik_closest's answer: q shifted by 2pi per joint into the limits nearest the seed, its
  /// flag, branch (-1: none fits the limits), distance (inf: none) and psi.
  struct Closest {
    Q q;
    bool is_ls;
    int branch;
    T distance, psi;
  };

  /// The solution within the limits (rows [lower, upper]) nearest the seed over every psi:
  /// psi swept at K values over a turn, each branch's distance (metric 0 l2, 1 l1, 2 linf of
  /// weights times |dq|, each joint shifted by 2pi into the limits nearest the seed's; an
  /// exact solution always before a least-squares one), each branch's intervals bisected
  /// where its joints turn fast or its exact row ends (branch_sweep.hpp), then refined side
  /// by side on SIMD lanes by Brent's search on their branch between their neighbouring
  /// samples (at most `iterations` evaluations, to a bracket of 1.6e-11 rad): the best
  /// `candidates` (at most 64) local minima, every dip (a window within the limits may lie
  /// beside it), and the branch nearest the seed at the seed's own psi. The sweep's own best
  /// is kept should a refinement do worse. No heap.
  template <int K = 72>
  Closest closest(const T* R, const T* p, const Q& seed, const Eigen::Matrix<T, 7, 2>& limits,
                  const Q& weights, int metric, int candidates = 3, int iterations = 64) const {
    using One = lanes::Pack<T, T>;
    using Sample = BranchSample<T, 7>;
    const T inf = std::numeric_limits<T>::infinity(), two_pi = T(2) * pi<T>();
    const Q lower = limits.col(0), upper = limits.col(1);
    const JointMetric m = metric == 1 ? JointMetric::l1 : metric == 2 ? JointMetric::linf : JointMetric::l2;
    // The searches' value of a row: its distance from the seed, each joint shifted into the
    // limits; a least-squares row's above every exact one's; an exact row out of the limits
    // above both, by its limit_violation (which a search follows down into a window); inf
    // for no row.
    const T penalty = distance_bound<T, 7>(seed, lower, upper, weights), outside = T(2) * penalty;
    const auto value = [&](const Q& q, bool ls, Q* shifted) {
      if (!q.allFinite()) return inf;
      const T d = limited_distance<T, 7>(q, seed, lower, upper, m, weights, outside, shifted);
      return !ls ? d : d < outside ? d + penalty : inf;
    };
    Closest out{Q::Constant(std::numeric_limits<T>::quiet_NaN()), true, -1, inf, std::numeric_limits<T>::quiet_NaN()};
    const auto offer = [&](const Q& q, bool ls, int b, T psi) {  // the answer, if nearer; q's value
      Q s = q;  // (value writes it where a shift fits, and only then is it kept; GCC's -O3
                // cannot see that and warns)
      const T d = value(q, ls, &s);
      if (d < outside && d < out.distance) out = {s, ls, b, d, lanes::wrap_to_pi(One{psi}).v};
      return d;
    };
    for (int k = 0; k < 9; ++k)
      if (!std::isfinite(R[k]) || (k < 3 && !std::isfinite(p[k]))) return out;  // no solution
    using SIMD = lanes::Pack<T>;
    constexpr int W = SIMD::size;
    using Pkt = typename SIMD::Packet;
    lanes::PoseIn<T, Pkt> X;  // the pose in every lane
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) X.R[r][col] = SIMD::all(R[3 * r + col]);
    X.p = {SIMD::all(p[0]), SIMD::all(p[1]), SIMD::all(p[2])};
    // value on SIMD lanes, a row each (q: joint j of every lane's row; ls: nonzero for a
    // least-squares row): the same bits. With `edge`, an exact row's signed angle to the
    // edge of the limits (limited_distance_lanes), NaN for any other.
    const auto value_lanes = [&](const SIMD* q, SIMD ls_x, SIMD* edge = nullptr) {
      SIMD finite = lanes::less_equal(SIMD::all(T(0)), SIMD::all(T(0)));
      for (int j = 0; j < 7; ++j) finite = finite & lanes::less(lanes::abs(q[j]), SIMD::all(inf));
      const SIMD d = limited_distance_lanes<T, 7>(q, seed, lower, upper, m, weights, outside, edge);
      const SIMD d_ls = lanes::select(lanes::less(d, SIMD::all(outside)), d + penalty, SIMD::all(inf));
      const SIMD exact = lanes::less_equal(lanes::abs(ls_x), SIMD::all(T(0)));
      if (edge) *edge = lanes::select(finite & exact, *edge, SIMD::all(std::numeric_limits<T>::quiet_NaN()));
      return lanes::select(finite, lanes::select(exact, d, d_ls), SIMD::all(inf));
    };
    // The sweep, W angles a pass, every branch. Each branch's joints are kept along psi
    // (qs[b][j][k]; its flags ls[b][k]), so that the rows' values and their turns to the next
    // sample come W samples at a time, from loads (gathered from rows they took a sixth of a
    // closest).
    const T step = two_pi / T(K);
    alignas(64) std::array<T, K + W> psis;  // (a last pass padded with the last angle)
    for (int k = 0; k < K + W; ++k) psis[k] = -pi<T>() + step * T(std::min(k, K - 1));
    alignas(64) std::array<std::array<std::array<T, K + W>, 7>, 8> qs;  // (then sample 0 again at K)
    alignas(64) std::array<std::array<T, K + W>, 8> ls;
    for (int k0 = 0; k0 < K; k0 += W) {
      std::array<lanes::CS<T, Pkt>, 1> cs;
      lanes::sincos_lanes<T, Pkt, 1>({SIMD::load(psis.data() + k0)}, cs);
      lanes::SolutionsOut<T, Pkt, 8, 7> o;
      solve_lanes(X, cs[0], o);
      for (int b = 0; b < 8; ++b) {
        for (int j = 0; j < 7; ++j) o.q[b][j].store(qs[b][j].data() + k0);
        o.ls[b].store(ls[b].data() + k0);
      }
    }
    std::array<Sample, 8 * K> c;  // branch b's sample k: c[K b + k]
    std::array<T, 8 * K> turns;   // from c[K b + k] to the next sample (sweep_turns)
    for (int b = 0; b < 8; ++b) {
      for (int j = 0; j < 7; ++j) qs[b][j][K] = qs[b][j][0];
      for (int k0 = 0; k0 < K; k0 += W) {
        std::array<SIMD, 7> q, q_next;
        for (int j = 0; j < 7; ++j)
          q[j] = SIMD::load(qs[b][j].data() + k0), q_next[j] = SIMD::load(qs[b][j].data() + k0 + 1);
        alignas(64) std::array<T, W> f, turn;
        const SIMD ls_k = SIMD::load(ls[b].data() + k0);
        value_lanes(q.data(), ls_k).store(f.data());
        largest_turn_lanes<T, 7>(q.data(), q_next.data()).store(turn.data());
        SIMD row = lanes::less_equal(lanes::abs(ls_k), SIMD::all(T(0)));  // exact and finite
        for (int j = 0; j < 7; ++j) row = row & lanes::less(lanes::abs(q[j]), SIMD::all(inf));
        const unsigned rows = lanes::mask_bits(row);
        // Each lane's psi and joints, a sample's first 8 numbers, by transposes in registers
        // (from qs, 7 strided loads a sample, most missing the first-level cache).
        alignas(64) std::array<std::array<T, 8>, W> sample_of;
        const std::array<SIMD, 8> column{SIMD::load(psis.data() + k0), q[0], q[1], q[2], q[3], q[4], q[5], q[6]};
        if constexpr (8 % W == 0) {
          for (int c0 = 0; c0 < 8; c0 += W) {
            Eigen::internal::PacketBlock<Pkt, W> block;
            for (int i = 0; i < W; ++i) block.packet[i] = column[c0 + i].v;
            Eigen::internal::ptranspose(block);
            for (int l = 0; l < W; ++l) Eigen::internal::pstoreu(sample_of[l].data() + c0, block.packet[l]);
          }
        } else {
          for (int i = 0; i < 8; ++i) {
            alignas(64) std::array<T, W> lane;
            column[i].store(lane.data());
            for (int l = 0; l < W; ++l) sample_of[l][i] = lane[l];
          }
        }
        for (int l = 0; l < W && k0 + l < K; ++l) {
          Sample& s = c[K * b + k0 + l];
          s.x = sample_of[l][0], s.f = f[l];
          std::copy(sample_of[l].begin() + 1, sample_of[l].end(), s.q.data());  // (an Eigen copy went
                                                                                 // through the stack)
          s.row = (rows >> l) & 1u;
          turns[K * b + k0 + l] = turn[l];
        }
      }
    }
    int best = 0;
    for (int k = 0; k < K; ++k)  // (the first of equals in the order k, then b)
      for (int b = 0; b < 8; ++b)
        if (c[K * b + k].f < c[best].f) best = K * b + k;
    if (c[best].f < outside) offer(c[best].q, !c[best].row, best / K, c[best].x);
    // The fine samples each branch's bisection will take, a level at a time on SIMD lanes,
    // a sample a lane (about 33 a closest on the iiwa 14, one at a time a sixth of its time).
    // A lane's row is the bits of its branch alone, so the search starts below read them as
    // if each had been solved there (and offer them there, in their order).
    // Branch b[l] at psi x[l] in lane l (each lane the bits of its branch solved alone): the
    // fine samples' and the searches' solves.
    const auto branch_lanes = [&](const T* x, const int* b, lanes::SolutionsOut<T, Pkt, 1, 7>& o) {
      alignas(64) std::array<T, W> br;
      for (int l = 0; l < W; ++l) br[l] = T(b[l]);
      std::array<lanes::CS<T, Pkt>, 1> cs;
      lanes::sincos_lanes<T, Pkt, 1>({SIMD::load(x)}, cs);
      solve_branch_lanes(X, cs[0], SIMD::load(br.data()), o);
    };
    FineSamples<T, 7, 8, 256> fine;
    {
      const auto solve_level = [&](int n, const int* b, const T* x, Sample* f) {
        for (int i0 = 0; i0 < n; i0 += W) {
          const int m_i = std::min(W, n - i0);
          alignas(64) std::array<T, W> xs, fs, ls_l;
          std::array<int, W> bs;
          for (int l = 0; l < W; ++l) xs[l] = x[i0 + std::min(l, m_i - 1)], bs[l] = b[i0 + std::min(l, m_i - 1)];
          lanes::SolutionsOut<T, Pkt, 1, 7> o;
          branch_lanes(xs.data(), bs.data(), o);
          value_lanes(o.q[0], o.ls[0]).store(fs.data());
          o.ls[0].store(ls_l.data());
          alignas(64) std::array<std::array<T, W>, 7> q;
          for (int j = 0; j < 7; ++j) o.q[0][j].store(q[j].data());
          for (int l = 0; l < m_i; ++l) {
            Sample& s = f[i0 + l];
            s.x = xs[l], s.f = fs[l];
            for (int j = 0; j < 7; ++j) s.q[j] = q[j][l];
            s.row = std::abs(ls_l[l]) <= T(0) && s.q.allFinite();
          }
        }
      };
      fine.template fill<K>(c, turns, true, two_pi, T(sweep_turn), sweep_depth, solve_level);
    }
    // Each branch's search starts (every fine sample an answer as it is).
    SearchStarts<T, 64> minima, dips;
    int eval_b = 0;
    const auto eval = [&](T x, Sample& s) {
      if (const Sample* f = fine.find(eval_b, x)) {
        s = *f;
        if (s.f < outside && s.f < out.distance) offer(s.q, !s.row, eval_b, x);  // (as offer takes it)
        return;
      }
      Q q;
      bool ls_x;
      solve_branch(R, p, x, eval_b, q, ls_x);
      s = {x, q, !ls_x && q.allFinite(), offer(q, ls_x, eval_b, x)};
    };
    for (int b = 0; b < 8; ++b) {
      eval_b = b;
      if (fine.complete) {  // every sample at hand: in order, without the bisection's tests
        auto taken = [&](const Sample& s) {
          if (s.f < outside && s.f < out.distance) offer(s.q, !s.row, b, s.x);  // (as offer takes it)
        };
        auto between = fine.between(b, taken);
        branch_starts_between<sweep_depth>(c.data() + K * b, K, true, two_pi, outside, b, between, minima, dips);
      } else {
        branch_starts<sweep_depth>(c.data() + K * b, K, true, two_pi, T(sweep_turn), outside, b, eval, minima, dips,
                                   turns.data() + K * b);
      }
    }
    minima.keep_best(candidates);
    std::array<SearchStart<T>, 129> starts;
    int n_cand = 0;
    for (int i = 0; i < minima.n; ++i) starts[n_cand++] = minima.s[i];
    for (int i = 0; i < dips.n; ++i) starts[n_cand++] = dips.s[i];
    // The seed's own psi, every branch (a seed on the self-motion, the joints the arm is at,
    // is found there even where its branch is out of the limits or missing at the samples
    // either side), and the nearest branch refined there where psi_seed is a minimum between
    // its values a sweep step either side (each an answer as it is): where one is lower the
    // least is beyond it, and the search would creep to that end by golden sections alone.
    const T psi_seed = sew_angle(seed);
    if (std::isfinite(psi_seed)) {
      std::array<T, 56> Qo;
      std::array<bool, 8> lso;
      solve(1, R, p, &psi_seed, Qo.data(), lso.data());
      int b_seed = -1;
      T d_seed = inf;
      for (int b = 0; b < 8; ++b) {
        const T d = offer(Eigen::Map<const Q>(Qo.data() + 7 * b), lso[b], b, psi_seed);
        if (d < outside && d < d_seed) d_seed = d, b_seed = b;
      }
      bool bracketed = b_seed >= 0;
      for (const T end : {psi_seed - step, psi_seed + step}) {
        if (!bracketed) break;
        Q q;
        bool ls_end;
        solve_branch(R, p, end, b_seed, q, ls_end);
        bracketed = !(offer(q, ls_end, b_seed, end) < d_seed);
      }
      if (bracketed) starts[n_cand++] = {psi_seed - step, psi_seed + step, psi_seed, d_seed, inf, b_seed};
    }
    // Brent stops at a bracket of about 4 tol = 1.6e-11 rad, as 48 golden sections did, or
    // where a smooth minimum's values differ by rounding alone. l2's distance is smooth in
    // psi but where a joint leaves its limits (its least there is the edge, which psi to
    // 1e-8 would miss by 1e-8 rad): parabolas; l1 and linf have kinks, where parabolas only
    // slow golden sections down. At an edge each value comes with its row's signed angle
    // to the edge (limit_edge), on which the search closes by regula falsi: on the iiwa 14
    // (1024 poses, l2) a closest's rounds of SIMD evaluations went 33.6 -> 22.6 with the
    // rounding stop and -> 11.4 with the edges, a search at most 35 evaluations (was 51).
    const T tol = T(4e-12);
    // Brent's searches on the starts, side by side on SIMD lanes (search_lanes). Each
    // search's least is offered after them all, in the starts' order (so that of two
    // equally near the first stays, whichever lane ended first).
    const auto eval_lanes = [&](const T* x, const int* b, const bool*, T* fx, T* gx) {
      lanes::SolutionsOut<T, Pkt, 1, 7> o;
      branch_lanes(x, b, o);
      SIMD g;
      value_lanes(o.q[0], o.ls[0], &g).store(fx);
      g.store(gx);
    };
    std::array<T, 129> least;  // where each start's search ended (NaN: no window found)
    search_lanes<W>(starts.data(), n_cand, tol, metric == 0, iterations, outside, eval_lanes, least.data());
    for (int i = 0; i < n_cand; ++i) {
      if (std::isnan(least[i])) continue;
      Q q;
      bool ls_x;
      solve_branch(R, p, least[i], starts[i].b, q, ls_x);
      offer(q, ls_x, starts[i].b, least[i]);
    }
    if (out.is_ls) out.distance -= penalty;
    return out;
  }

  /// n poses R (n, 3, 3), p (n, 3) with one angle each, psi (n,): Q (n, 8, 7), is_ls (n, 8).
  /// W poses per pass on SIMD lanes, every branch of a pose in its lane; the last pass padded
  /// with copies of the last pose. A non-finite pose or angle gets NaN rows, flagged.
  void solve(std::ptrdiff_t n, const T* R, const T* p, const T* psi, T* Q_out, bool* is_ls) const {
    using SIMD = lanes::Pack<T>;
    constexpr int W = SIMD::size;
    using Pkt = typename SIMD::Packet;
    for (std::ptrdiff_t i0 = 0; i0 < n; i0 += W) {
      const int m = int(std::min<std::ptrdiff_t>(W, n - i0));
      const lanes::PoseIn<T, Pkt> X = lanes::gather_poses(R, p, i0, m);
      const SIMD a = lanes::gather(psi, 1, 0, i0, m);
      const SIMD ok = lanes::finite(X) & lanes::less_equal(a - a, SIMD::all(T(0)));
      std::array<lanes::CS<T, Pkt>, 1> cs;
      lanes::sincos_lanes<T, Pkt, 1>({a}, cs);
      lanes::SolutionsOut<T, Pkt, 8, 7> out;
      solve_lanes(X, cs[0], out);
      lanes::put_rows(out, ok, m, Q_out + i0 * 56, is_ls + i0 * 8);
    }
  }

 private:
  static constexpr int slots = 29;  // spreads of q4 1, q2 2, q6 2; q1 4, q3 4, q5 8, q7 8

  template <typename P>
  void assemble(lanes::Pack<T, P> q1, lanes::Pack<T, P> q2, lanes::Pack<T, P> q3,
                lanes::Pack<T, P> q4, lanes::Pack<T, P> q5, lanes::Pack<T, P> q6,
                lanes::Pack<T, P> q7, lanes::Pack<T, P> (&q)[7]) const {
    q[0] = q1, q[1] = q2, q[2] = q3, q[3] = q4, q[4] = q5, q[5] = q6, q[6] = q7;
    for (int j = 0; j < 7; ++j)
      if (sign_[j] < T(0)) q[j] = -q[j];
  }

  /// The subproblems, every branch (per_lane false: each angle to put(i, y, x) as atan2(y,
  /// x) at q4's spread 0, q2's [1, 3) (by b4), q1 [3, 7), q3 [7, 11), q6's spread [11, 13)
  /// (by b4), q5 [13, 21), q7 [21, 29), by branch (b4, b2, b6) within each; each solution's
  /// flag to flag(4*b4 + 2*b2 + b6, ls), the least-squares lanes of q4, q2 and q6 to
  /// twin(i, ls), i = 0, 1 + b4 and 3 + b4); or one branch per lane (per_lane: bits = {b6,
  /// b2, b4} lane masks). q4, q2 and q6 are their constant centres +- the spread.
  template <bool per_lane, bool wrist_both = false, typename P, typename Put, typename Flag, typename Twin>
  void chain(const lanes::PoseIn<T, P>& X, const lanes::CS<T, P>& psi, const lanes::Pack<T, P>* bits,
             Put put_xy, Flag flag, Twin twin) const {
    using Pk = lanes::Pack<T, P>;
    using V3 = lanes::V3<T, P>;
    using CS = lanes::CS<T, P>;
    constexpr int roots = per_lane ? 1 : 2;
    constexpr int wrist_roots = per_lane && !wrist_both ? 1 : 2;  // wrist_both: both q6 roots
    const auto put = [&](int i, const CS& c) { put_xy(i, c.s, c.c); };
    const Pk one = Pk::all(T(1));
    const auto times = [](const Pk (&M)[3][3], const V3& v) {  // M v
      return V3{lanes::madd(M[0][0], v.x, lanes::madd(M[0][1], v.y, M[0][2] * v.z)),
                lanes::madd(M[1][0], v.x, lanes::madd(M[1][1], v.y, M[1][2] * v.z)),
                lanes::madd(M[2][0], v.x, lanes::madd(M[2][1], v.y, M[2][2] * v.z))};
    };

    // R_07 = R_0T R_7T^T; the wrist centre W = p_0T - R_07 p_7T; p_SW = W - S.
    Pk R_07[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        R_07[r][c] = X.R[r][0] * kin_.R_6T(c, 0) + X.R[r][1] * kin_.R_6T(c, 1) + X.R[r][2] * kin_.R_6T(c, 2);
    const V3 p_SW = X.p - V3::all(S_) - times(R_07, V3::all(p_7T_));
    const Pk d2 = lanes::squared_norm(p_SW);
    const Pk d = lanes::sqrt(d2);
    const Pk at_shoulder = lanes::less_equal(d, Pk::all(tiny_));
    const Pk inv_d = one / lanes::select(at_shoulder, one, d);
    V3 e = inv_d * p_SW;
    const V3 fb = V3::all(sew_.fallback());
    e = {lanes::select(at_shoulder, fb.x, e.x), lanes::select(at_shoulder, fb.y, e.y),
         lanes::select(at_shoulder, fb.z, e.z)};
    V3 xs, ys;
    sew_.axes(e, xs, ys);
    const V3 e_psi = psi.c * xs + psi.s * ys;
    const V3 n_psi = lanes::cross(e, e_psi);  // the SEW plane's normal
    const V3 R_07_h7 = times(R_07, V3::all(h7_)), R_07_x7 = times(R_07, V3::all(x7_));

    const lanes::Roots<T, P> q4 = lanes::sp4(Pk::all(a4_s_), Pk::all(a4_c_), T(0.5) * d2 - half_l2_ - b4_,
                                             Pk::all(t4_));
    put(0, q4.spread);
    twin(0, q4.ls);
    for (int b4 = 0; b4 < roots; ++b4) {
      const CS c4 = lanes::pick_root<per_lane>(q4, bits, 2, b4);
      // Frame 3: u from S to W (the root's, so a least-squares elbow aims at W), its unit
      // direction, and w = h4 x u_hat, which completes the frame (u_hat, w, h4).
      const V3 u = V3::all(p_34_) + lanes::rotate(h4_, c4, p_45_);
      const Pk un2 = lanes::squared_norm(u);
      const Pk u_ok = lanes::less(Pk::all(tiny_ * tiny_), un2);
      const Pk inv_u = one / lanes::sqrt(lanes::select(u_ok, un2, one));
      V3 uh = inv_u * u;
      const V3 p34_fb = V3::all(Vec3<T>(p_34_.normalized()));
      uh = {lanes::select(u_ok, uh.x, p34_fb.x), lanes::select(u_ok, uh.y, p34_fb.y),
            lanes::select(u_ok, uh.z, p34_fb.z)};
      const V3 w = lanes::cross(h4_, uh);
      // The side of p_34 from u about h4: R_03 takes w to s e_psi and h4 to s n_psi.
      // A straight elbow (offset within rounding) takes side +1, as sew_angle does.
      const Pk side = lanes::select(lanes::less(lanes::dot(h4_, lanes::cross(uh, V3::all(p_34_))), Pk::all(-straight_)),
                                    -one, one);
      const V3 fy = side * e_psi, fz = side * n_psi;
      // R_03 = e uh^T + fy w^T + fz h4^T, applied to constants and inverted on lane vectors.
      const auto R03 = [&](const V3& v) { return lanes::dot(uh, v) * e + lanes::dot(w, v) * fy + lanes::dot(h4_, v) * fz; };
      const auto R03_t = [&](const V3& v) {
        const Pk a = lanes::dot(e, v), b = lanes::dot(fy, v), c = lanes::dot(fz, v);
        return a * uh + b * w + c * V3::all(h4_);
      };
      const V3 v3 = R03(V3::all(h3_)), u3 = R03(V3::all(x3_));
      const lanes::Roots<T, P> q2 = shoulder_.q5(v3);
      put(1 + b4, q2.spread);
      twin(1 + b4, q2.ls);
      // The pose's h7 and x7 seen from frame 4.
      const CS c4_inv = c4.inverse();
      const V3 v7 = lanes::rotate(h4_, c4_inv, R03_t(R_07_h7));
      const V3 u7 = lanes::rotate(h4_, c4_inv, R03_t(R_07_x7));
      const lanes::Roots<T, P> q6 = wrist_.q5(v7);
      put(11 + b4, q6.spread);
      twin(3 + b4, q6.ls);

      for (int b2 = 0; b2 < roots; ++b2) {
        const int i42 = 2 * b4 + b2;
        const CS c2 = lanes::pick_root<per_lane>(q2, bits, 1, b2);
        const CS c1 = shoulder_.q4(v3, c2);
        put(3 + i42, c1);
        Pk y3, x3;
        shoulder_.q6(u3, c1, c2, y3, x3);
        put_xy(7 + i42, y3, x3);

        for (int b6 = 0; b6 < wrist_roots; ++b6) {
          const int i = 4 * b4 + 2 * b2 + b6;
          const CS c6 = lanes::pick_root<per_lane && !wrist_both>(q6, bits, 0, b6);
          const CS c5 = wrist_.q4(v7, c6);
          put(13 + i, c5);
          Pk y7, x7;
          wrist_.q6(u7, c5, c6, y7, x7);
          put_xy(21 + i, y7, x7);
          flag(i, q4.ls | q2.ls | q6.ls);
        }
      }
    }
  }

  Kinematics<T, 7> kin_;
  std::array<T, 7> sign_;
  Sew<T> sew_;
  spherical::Wrist<T> shoulder_, wrist_;
  Vec3<T> h3_, h4_, h7_, x3_, x7_, S_, p_34_, p_45_, p_7T_;
  T a4_s_, a4_c_, b4_, q4_centre_, q2_centre_, q6_centre_, half_l2_, t4_, tiny_, straight_;
};

/// The family's description: its conditions, form and solver, as a 6R family has them.
struct SRSFamily {
  static constexpr const char* name = "srs";
  static constexpr const char* title = "7R spherical shoulder, elbow, spherical wrist (SRS)";
  static constexpr int dof = 7, max_solutions = 8;
  template <typename T> using Solver = SRSSolver<T>;
  /// Branch b = 4*b4 + 2*b2 + b6: bit 0 the wrist's root (q6), bit 1 the shoulder's (q2),
  /// bit 2 the elbow's (q4).
  static constexpr const char* bit_names[3] = {"wrist", "shoulder", "elbow"};

  /// Where axes i and i+1 meet (their closest points' midpoint) and whether they are not
  /// parallel.
  template <typename T> static Vec3<T> meet_point(const Kinematics<T, 7>& kin, int i) {
    const Vec3<T> o = joint_origin(kin, i);
    const CommonPoint<T> c = common_point(Vec3<T>(kin.H.col(i)), Vec3<T>(kin.H.col(i + 1)), Vec3<T>(kin.P.col(i + 1)));
    return o + T(0.5) * (c.t * Vec3<T>(kin.H.col(i)) + Vec3<T>(kin.P.col(i + 1)) + c.u * Vec3<T>(kin.H.col(i + 1)));
  }
  template <typename T> static T line_distance(const Kinematics<T, 7>& kin, int axis, const Vec3<T>& x) {
    return Vec3<T>(kin.H.col(axis)).cross(x - joint_origin(kin, axis)).norm();
  }

  /// The structure test: axes 1-2 and 2-3 meet in one point S (neither pair parallel),
  /// axes 5-6 and 6-7 in one point W, axis 4 normal to the plane of S, W and axis 4 ((W -
  /// S).h4 = 0, so the elbow's triangle lies in that plane), and neither S nor W on axis 4.
  template <typename T> static std::array<Condition, 8> conditions(const Kinematics<T, 7>& kin) {
    const double size = double(arm_size(kin));
    const auto meets = [&](int i) {
      return axis_angle_sin(kin, i, i + 1) <= T(near_gap) ? 1.0 : double(axis_distance(kin, i, i + 1)) / size;
    };
    const bool s_ok = axis_angle_sin(kin, 0, 1) > T(near_gap), w_ok = axis_angle_sin(kin, 4, 5) > T(near_gap);
    const Vec3<T> S = s_ok ? meet_point(kin, 0) : Vec3<T>::Zero();
    const Vec3<T> W = w_ok ? meet_point(kin, 4) : Vec3<T>::Zero();
    const auto off4 = [&](const Vec3<T>& x) { return double(line_distance(kin, 3, x)) / size <= 1e-9 ? 1.0 : 0.0; };
    const bool both = s_ok && w_ok;
    return {{{"axes 1 and 2 intersect", meets(0), false},
             {"axes 2 and 3 intersect", meets(1), false},
             {"axes 1, 2, 3 meet in one point", s_ok ? double(line_distance(kin, 2, S)) / size : 1.0, false},
             {"axes 5 and 6 intersect", meets(4), false},
             {"axes 6 and 7 intersect", meets(5), false},
             {"axes 5, 6, 7 meet in one point", w_ok ? double(line_distance(kin, 6, W)) / size : 1.0, false},
             {"axis 4 normal to the shoulder-wrist plane", both ? double(std::abs(Vec3<T>(kin.H.col(3)).dot(W - S))) / size : 1.0, false},
             {"shoulder point and wrist centre off axis 4", both ? std::max(off4(S), off4(W)) : 1.0, false}}};
  }

  /// The form: joint origins 1, 2, 3 at S, 4 at axis 4's point nearest S, 5, 6, 7 at W; the
  /// tool's offset from W. No axis is turned around. Throws std::invalid_argument naming the
  /// first condition that fails by more than max_gap.
  template <typename T>
  static Formed<T, 7> form(const Kinematics<T, 7>& kin, double max_gap = exact_gap) {
    require_conditions(conditions(kin), max_gap, "not an SRS arm: ");
    const Vec3<T> S = meet_point(kin, 0), W = meet_point(kin, 4);
    const Vec3<T> h4 = kin.H.col(3), o4 = joint_origin(kin, 3);
    const Vec3<T> E0 = o4 + h4 * h4.dot(S - o4);
    const Vec3<T> tool = joint_origin(kin, 6) + Vec3<T>(kin.P.col(7));
    Formed<T, 7> f{kin, {1, 1, 1, 1, 1, 1, 1}};
    f.kin.P.setZero();
    f.kin.P.col(0) = S;
    f.kin.P.col(3) = E0 - S;
    f.kin.P.col(4) = W - E0;
    f.kin.P.col(7) = tool - W;
    return f;
  }

  template <typename T> static Solver<T> solver(const Kinematics<T, 7>& kin, const Sew<T>& sew) {
    const Formed<T, 7> f = form(kin);
    return Solver<T>(f.kin, f.sign, sew);
  }

  /// An arm of the family for the tests: the KUKA LBR iiwa 14 R820 as
  /// geoik/data/urdf/kuka_iiwa14.urdf gives it (axes z, y, z, -y, z, y, z; S 0.36 m above
  /// the base, the elbow 0.42 m above S, W 0.4 m above the elbow, the flange 0.126 m on).
  template <typename T> static Kinematics<T, 7> example() {
    Kinematics<T, 7> kin;
    kin.H << 0, 0, 0, 0, 0, 0, 0,
             0, 1, 0, -1, 0, 1, 0,
             1, 0, 1, 0, 1, 0, 1;
    kin.P.setZero();
    kin.P(2, 0) = T(0.36);
    kin.P(2, 3) = T(0.42);
    kin.P(2, 4) = T(0.4);
    kin.P(2, 7) = T(0.126);
    return kin;
  }
};

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
