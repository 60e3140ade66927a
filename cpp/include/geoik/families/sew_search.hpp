/// 7-joint arms that are not SRS, for a SEW angle psi: a 1-D search over an end joint
/// (docs/seven_dof.md). Holding q7 (or q1) leaves one fixed 6R arm that a registered family
/// solves (the Franka Panda and FR3, the UFACTORY xArm 7: their spherical shoulder makes the
/// other six a spherical-wrist arm seen from the tool) and moves only the pose it must reach,
/// so every sample of the held angle theta is one solve of that arm. Along each branch b of
/// it, e_b(theta) = wrap(psi(q(theta)) - psi) is continuous (but where two branches meet at a
/// fold and leave the arm's reach), and the solutions are its roots:
///   1. theta at `samples` points round the circle, every branch at each (one stack solve);
///   2. a sign change of e along a branch (not the jump where e wraps through pi) brackets a
///      root; a local minimum of |e| with no sign change beside it (what two roots between
///      two samples leave) is searched by golden sections for a dip through zero (two
///      brackets) or a touch (a double root, kept);
///   3. where a branch ends between samples, bisection finds the end, and the branch up to
///      there is resampled graded towards it (at a fold the joints move as the square root
///      of the distance) and scanned as in 2 (branch_roots.hpp: 2 to 4);
///   4. each bracket refined by the Illinois method on theta; on a near-family arm (a URDF's
///      pi/2 written 1.5708) the held arm is the family's nominal one and each root is then
///      polished by Newton on the 7R arm itself (6 pose equations and psi's);
///   5. roots within 1e-7 rad merged, sorted by the held joint; 16 rows, then NaN, flagged.
/// No heap. The root search's points are solved side by side on SIMD lanes, each on its own
/// branch; a pose's search depends on that pose alone, so its answer is the same bits alone
/// and in a stack.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geoik/branch_roots.hpp"
#include "geoik/branch_sweep.hpp"
#include "geoik/brent.hpp"
#include "geoik/closest.hpp"
#include "geoik/families/srs.hpp"
#include "geoik/family.hpp"
#include "geoik/frames.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/lane_io.hpp"
#include "geoik/lu.hpp"
#include "geoik/rot.hpp"

namespace geoik {

/// The SEW points of a 7R arm that is not SRS: S, the point of axis 1 nearest axis 2 (fixed
/// in the base); E, the point of axis 4 nearest axis 3 (carried by links 3 and 4); W, the
/// point of axis 7 nearest axis 6 (fixed in the tool, so the pose fixes it). psi is the angle
/// about e = (W - S)/|W - S| from the Sew reference x(e) to E - S (NaN where W is at S).
template <typename T> class SewPoints {
 public:
  explicit SewPoints(const Kinematics<T, 7>& kin) {
    Eigen::Matrix<T, 3, 7> O;  // joint origins at q = 0
    O.col(0) = kin.P.col(0);
    for (int i = 1; i < 7; ++i) O.col(i) = O.col(i - 1) + kin.P.col(i);
    S_ = nearest_on(O.col(0), kin.H.col(0), O.col(1), kin.H.col(1));
    const Vec3<T> E = nearest_on(O.col(3), kin.H.col(3), O.col(2), kin.H.col(2));
    const Vec3<T> W = nearest_on(O.col(6), kin.H.col(6), O.col(5), kin.H.col(5));
    w_T_ = kin.R_6T.transpose() * (W - (O.col(6) + kin.P.col(7)));
    // E through the chain cut at it: p_01 + R_01 (p_12 + R_12 (p_23 + R_23 p_3E))
    H_ = kin.H.template leftCols<3>();
    P_ = kin.P.template leftCols<4>();
    P_.col(3) += kin.H.col(3) * kin.H.col(3).dot(E - O.col(3));
  }

  const Vec3<T>& S() const { return S_; }
  const Vec3<T>& w_T() const { return w_T_; }

  /// The frame psi is measured in at a tool pose: the Sew reference axes x, y about
  /// e = (W - S)/|W - S|; ok false where W is at S. Fixed by the pose alone, so a search
  /// takes it once for all its rows.
  struct Frame {
    Vec3<T> x, y;
    bool ok;
  };
  Frame frame(const Mat3<T>& R_0T, const Vec3<T>& p_0T, const Sew<T>& sew) const {
    const Vec3<T> d = p_0T + R_0T * w_T_ - S_;
    const T n = d.norm();
    if (!(n > tiny())) return {Vec3<T>::Zero(), Vec3<T>::Zero(), false};
    lanes::V3<T, T> e = lanes::V3<T, T>::all(Vec3<T>(d / n)), xs, ys;
    sew.axes(e, xs, ys);
    return {Vec3<T>(xs.x.v, xs.y.v, xs.z.v), Vec3<T>(ys.x.v, ys.y.v, ys.z.v), true};
  }

  /// psi in a pose's frame per lane, q joints 1 to 3 of each lane's row (E through them):
  /// the scalar psi is its one-lane form, so a row's psi has the same bits alone and beside
  /// others (a search's points side by side).
  template <typename P>
  lanes::Pack<T, P> psi_lanes(const std::array<lanes::Pack<T, P>, 3>& q, const Frame& f) const {
    using V = lanes::V3<T, P>;
    std::array<lanes::CS<T, P>, 3> cs;
    lanes::sincos_lanes<T, P, 3>(q, cs);
    V E = V::all(Vec3<T>(P_.col(3)));  // p_01 + R_01 (p_12 + R_12 (p_23 + R_23 p_3E))
    for (int j = 2; j >= 0; --j) E = V::all(Vec3<T>(P_.col(j))) + lanes::rotate(Vec3<T>(H_.col(j)), cs[j], E);
    const V u = E - V::all(S_);
    return lanes::atan2(lanes::dot(f.y, u), lanes::dot(f.x, u));
  }

  /// psi of q (7) in its pose's frame.
  T psi(const T* q, const Frame& f) const {
    using One = lanes::Pack<T, T>;
    return f.ok ? psi_lanes<T>({One{q[0]}, One{q[1]}, One{q[2]}}, f).v : std::numeric_limits<T>::quiet_NaN();
  }

  /// psi of q (7) whose tool pose is R_0T, p_0T.
  T psi(const T* q, const Mat3<T>& R_0T, const Vec3<T>& p_0T, const Sew<T>& sew) const {
    return psi(q, frame(R_0T, p_0T, sew));
  }

 private:
  static T tiny() { return T(1e-12); }
  /// The point of line a nearest line b; o_a where they are parallel.
  static Vec3<T> nearest_on(const Vec3<T>& o_a, const Vec3<T>& h_a, const Vec3<T>& o_b,
                            const Vec3<T>& h_b) {
    const T c = h_a.dot(h_b), den = T(1) - c * c;
    if (den < T(1e-12)) return o_a;
    const Vec3<T> d = o_b - o_a;
    return o_a + (d.dot(h_a) - c * d.dot(h_b)) / den * h_a;
  }
  Vec3<T> S_, w_T_;
  Eigen::Matrix<T, 3, 3> H_;
  Eigen::Matrix<T, 3, 4> P_;
};

/// Which end joint is held and how a pose maps to the held arm's: joint 6 (q7): R_06 =
/// R_0T (R(h7, theta) R_7T)^T, p_06 = p_0T - R_06 R(h7, theta) p_7T; joint 0 (q1): R_1T =
/// R(h1, theta)^T R_0T, p_1T = R(h1, theta)^T (p_0T - p_01). reversed: the held arm is
/// solved from its tool (base and tool swapped, its joints in reverse order).
template <typename T> struct EndLock {
  int joint = 6;
  bool reversed = false;
  Vec3<T> h = Vec3<T>::UnitZ();
  Vec3<T> p = Vec3<T>::Zero();  // p_7T (joint 6) or p_01 (joint 0)
  Mat3<T> R_7T = Mat3<T>::Identity();

  /// The held arm's pose per lane, theta per lane (R6 by rows): the search's points side by
  /// side. pose6 is its one-lane form, so a row's pose has the same bits alone and beside
  /// others.
  template <typename P>
  void pose6_lanes(const Mat3<T>& R, const Vec3<T>& p_0T, lanes::Pack<T, P> theta, lanes::V3<T, P> (&R6)[3],
                   lanes::V3<T, P>& p6) const {
    using V = lanes::V3<T, P>;
    using Pk = lanes::Pack<T, P>;
    std::array<lanes::CS<T, P>, 1> cs;
    lanes::sincos_lanes<T, P, 1>({theta}, cs);
    if (joint == 6) {  // R6 = (R R_7T^T) A^T: its row i is A applied to row i of R R_7T^T
      const Mat3<T> C = R * R_7T.transpose();
      for (int i = 0; i < 3; ++i) R6[i] = lanes::rotate(h, cs[0], Vec3<T>(C.row(i).transpose()));
      const V Ap = lanes::rotate(h, cs[0], p);
      p6 = {Pk::all(p_0T.x()) - lanes::dot(R6[0], Ap), Pk::all(p_0T.y()) - lanes::dot(R6[1], Ap),
            Pk::all(p_0T.z()) - lanes::dot(R6[2], Ap)};
    } else {  // R6 = A^T R: its column j is A^T applied to column j of R
      V col[3];
      for (int j = 0; j < 3; ++j) col[j] = lanes::rotate(h, cs[0].inverse(), Vec3<T>(R.col(j)));
      R6[0] = {col[0].x, col[1].x, col[2].x}, R6[1] = {col[0].y, col[1].y, col[2].y};
      R6[2] = {col[0].z, col[1].z, col[2].z};
      p6 = lanes::rotate(h, cs[0].inverse(), Vec3<T>(p_0T - p));
    }
    if (reversed) {  // the base's pose in the tool frame: R6^T, -R6^T p6
      const V c0 = R6[0], c1 = R6[1], c2 = R6[2];
      R6[0] = {c0.x, c1.x, c2.x}, R6[1] = {c0.y, c1.y, c2.y}, R6[2] = {c0.z, c1.z, c2.z};
      p6 = {-lanes::dot(R6[0], p6), -lanes::dot(R6[1], p6), -lanes::dot(R6[2], p6)};
    }
  }

  void pose6(const Mat3<T>& R, const Vec3<T>& p_0T, T theta, Mat3<T>& R6, Vec3<T>& p6) const {
    lanes::V3<T, T> r[3], q;
    pose6_lanes<T>(R, p_0T, lanes::Pack<T, T>{theta}, r, q);
    for (int i = 0; i < 3; ++i) R6(i, 0) = r[i].x.v, R6(i, 1) = r[i].y.v, R6(i, 2) = r[i].z.v;
    p6 = Vec3<T>(q.x.v, q.y.v, q.z.v);
  }
};

/// The search's settings: the root search's (branch_roots.hpp; tol is |e| of a root, rad)
/// and its own.
struct SewSearchOptions : RootSearchOptions {
  int samples = 128;        // of theta round the circle
  double same_tol = 1e-7;   // rad: roots this close are one
  int polish_steps = 4;     // Newton steps on a near-family arm
  double polish_dq = 1e-6;  // rad: psi's gradient by central differences
  double polish_tol = 1e-12;  // of the arm's size (m) and rad: a polished root's pose
};

/// ik(R, p, psi) of a 7R arm by the search over an end joint. Solver: the held arm's family
/// solver (lanes::solve_pose drives it); kin: the 7R arm itself (FK, the SEW points and, if
/// near, the polish). T = double: the tolerances (SewSearchOptions) are double's.
template <typename Solver, typename T> class SewSearch {
 public:
  static constexpr int M = Solver::max_solutions, rows = 16;
  static constexpr int max_samples = 128, cap = 512;  // samples at most; the work lists
  using Q7 = Eigen::Matrix<T, 7, 1>;

  SewSearch(Solver solver, const EndLock<T>& lock, const Kinematics<T, 7>& kin,
            const Sew<T>& sew, bool near, SewSearchOptions options = {})
      : solver_(std::move(solver)), lock_(lock), kin_(kin), points_(kin), sew_(sew.normalised()),
        near_(near), o_(options), size_(arm_size(kin)) {
    o_.samples = std::max(4, std::min(o_.samples, max_samples));
  }

  const SewPoints<T>& points() const { return points_; }

  /// psi of q (7,) (its own FK's pose).
  T sew_angle(const T* q) const {
    const Pose<T> X = fwdkin(kin_, Q7(Eigen::Map<const Q7>(q)));
    return points_.psi(q, X.R, X.p, sew_);
  }

  /// Every branch of one pose R (row-major 3x3), p with the held joint at theta[0..K), K at
  /// most max_samples: Q (K, M, 7) row-major, the held joint at wrap(theta); ok (K, M) where
  /// the row reaches the pose (on a near-family held arm: polished on the arm, polish_held),
  /// else NaN. One stack solve of the held arm: ik_all's sampling of the self-motion.
  void held(const T* R_in, const T* p_in, const T* theta, int K, T* Q_out, bool* ok) const {
    assert(K >= 0 && K <= max_samples);
    const Job job{Eigen::Map<const Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R_in), Vec3<T>(p_in), T(0)};
    std::array<T, 6 * M * max_samples> Q6;
    std::array<bool, M * max_samples> ls;
    rows6(job, theta, K, Q6.data(), ls.data());
    for (int i = 0; i < M * K; ++i) {
      Q7 q;
      ok[i] = assemble(Q6.data() + 6 * i, ls[i], theta[i / M], q) && (!near_ || polish_held(job, q));
      Eigen::Map<Q7>(Q_out + 7 * i) = ok[i] ? q : Q7::Constant(std::numeric_limits<T>::quiet_NaN());
    }
  }

  /// Every solution found of one pose R (row-major 3x3), p for the angle psi: Q (16, 7)
  /// row-major, is_ls (16,): the solutions sorted by the held joint, then NaN rows, flagged.
  void solve(const T* R_in, const T* p_in, T psi, T* Q_out, bool* is_ls) const {
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    std::fill(Q_out, Q_out + 7 * rows, nan);
    std::fill(is_ls, is_ls + rows, true);
    Job job{Eigen::Map<const Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R_in), Vec3<T>(p_in), psi};
    if (!job.R.allFinite() || !job.p.allFinite() || !std::isfinite(psi)) return;
    job.frame = points_.frame(job.R, job.p, sew_);
    const int N = o_.samples;
    const T h = T(2) * pi<T>() / T(N);
    // 1. every branch at every sample (sample N is sample 0 a turn on)
    std::array<std::array<T, max_samples + 1>, M> e{}, res{};  // res: how far a row misses the pose
    std::array<T, max_samples + 1> th{};
    {
      for (int k = 0; k < N; ++k) th[k] = -pi<T>() + h * T(k);
      th[N] = th[0] + T(2) * pi<T>();
      std::array<T, 6 * M * max_samples> Q6;
      std::array<bool, M * max_samples> ls;
      rows6(job, th.data(), N, Q6.data(), ls.data());
      // How far each row that misses the pose misses it: W rows at a time on SIMD lanes
      // (602 of a Panda solve's 652 residuals were these, each a scalar 7R fwdkin).
      using SIMD = lanes::Pack<T>;
      constexpr int W = SIMD::size;
      alignas(64) std::array<std::array<T, W>, 7> q_miss;
      alignas(64) std::array<T, W> r_miss;
      std::array<T*, W> to;
      int n_miss = 0;
      const auto flush = [&] {
        if (n_miss == 0) return;
        std::array<SIMD, 7> q;
        for (int j = 0; j < 7; ++j) {
          for (int l = n_miss; l < W; ++l) q_miss[j][l] = q_miss[j][0];
          q[j] = SIMD::load(q_miss[j].data());
        }
        residual_lanes(job, q).store(r_miss.data());
        for (int l = 0; l < n_miss; ++l) *to[l] = r_miss[l];
        n_miss = 0;
      };
      // And e of each row that reaches it, W rows at a time (psi_lanes: err's bits).
      alignas(64) std::array<std::array<T, W>, 3> q_e{};
      alignas(64) std::array<T, W> psi_e;
      std::array<T*, W> to_e;
      int n_e = 0;
      const auto flush_e = [&] {
        if (n_e == 0) return;
        points_.psi_lanes(std::array<SIMD, 3>{SIMD::load(q_e[0].data()), SIMD::load(q_e[1].data()),
                                              SIMD::load(q_e[2].data())}, job.frame)
            .store(psi_e.data());
        for (int l = 0; l < n_e; ++l) *to_e[l] = job.frame.ok ? wrap(psi_e[l] - job.psi) : nan;
        n_e = 0;
      };
      for (int k = 0; k < N; ++k)
        for (int b = 0; b < M; ++b) {
          Q7 q;
          const T* q6 = Q6.data() + 6 * (M * k + b);
          const bool ok = assemble(q6, ls[M * k + b], th[k], q);
          e[b][k] = nan;
          res[b][k] = ok ? T(0) : inf;
          if (ok) {
            for (int j = 0; j < 3; ++j) q_e[j][n_e] = q[j];
            to_e[n_e++] = &e[b][k];
            if (n_e == W) flush_e();
          }
          if (ok || !assemble(q6, false, th[k], q)) continue;
          for (int j = 0; j < 7; ++j) q_miss[j][n_miss] = q[j];
          to[n_miss++] = &res[b][k];
          if (n_miss == W) flush();
        }
      flush();
      flush_e();
      for (int b = 0; b < M; ++b) e[b][N] = e[b][0], res[b][N] = res[b][0];
    }
    // A branch whose e equals another's at every sample (a wrist-flip pair: the flip leaves
    // R_03, so E and psi; on a near arm within its gap from the family) shares its roots:
    // searched once, both rows taken at each root.
    std::array<int, M> twin;
    for (int b = 0; b < M; ++b) {
      twin[b] = -1;
      for (int c = 0; c < b && twin[b] < 0; ++c) {
        bool same = twin[c] < 0;
        for (int k = 0; k < N && same; ++k)
          same = std::isfinite(e[b][k]) == std::isfinite(e[c][k]) &&
                 !(std::abs(e[b][k] - e[c][k]) > T(near_ ? 1e-5 : 1e-12));
        if (same) twin[b] = c;
      }
    }
    // 2, 3. brackets, dips and ends along each branch (branch_roots.hpp)
    const Branches branches{*this, job};
    BranchRoots<T, Branches, cap> search(branches, o_);
    for (int b = 0; b < M; ++b)
      if (twin[b] < 0) search.scan(b, th.data(), e[b].data(), N + 1, true);
    // A branch can be born and die between two samples (an island of theta where it reaches
    // the pose): there its least-squares row's miss has a local minimum between misses.
    for (int b = 0; b < M; ++b) {
      if (twin[b] >= 0) continue;
      for (int k = 1; k <= N; ++k) {
        const T r = res[b][k], rp = res[b][k - 1], rn = res[b][k == N ? 1 : k + 1];
        if (r > T(0) && r < T(o_.island) && rp > T(0) && rn > T(0) && r <= rp && r <= rn)
          search.island(b, th[k] - h, th[k] + h);
      }
    }
    // 4. the roots, each with its twins' rows
    std::array<Root, cap> roots;
    const int n_roots = search.roots(roots.data(), cap);
    std::array<Q7, cap> found;
    int n_found = 0;
    for (int i = 0; i < n_roots; ++i) {
      const Root& r = roots[i];
      for (int b = 0; b < M && n_found < cap; ++b) {
        if (b != r.b && twin[b] != r.b) continue;
        Q7 q;
        if (root_row(job, {b, r.theta, r.polish}, q)) found[n_found++] = q;
      }
    }
    // 5. merged, sorted by the held joint
    std::array<int, cap> order;
    for (int i = 0; i < n_found; ++i) order[i] = i;
    const int j = lock_.joint;
    std::sort(order.begin(), order.begin() + n_found, [&](int a, int b) {
      return found[a][j] < found[b][j] || (found[a][j] == found[b][j] && a < b);
    });
    int n = 0;
    for (int i = 0; i < n_found && n < rows; ++i) {
      const Q7& q = found[order[i]];
      bool same = false;
      for (int k = 0; k < n && !same; ++k) same = largest_turn<T, 7>(q, Eigen::Map<const Q7>(Q_out + 7 * k)) <= T(o_.same_tol);
      if (same) continue;
      Eigen::Map<Q7>(Q_out + 7 * n) = q;
      is_ls[n++] = false;
    }
  }

  /// n poses: R (n, 3, 3), p (n, 3), psi (n,) -> Q (n, 16, 7), is_ls (n, 16).
  void solve(std::ptrdiff_t n, const T* R, const T* p, const T* psi, T* Q, bool* is_ls) const {
    for (std::ptrdiff_t i = 0; i < n; ++i)
      solve(R + 9 * i, p + 3 * i, psi[i], Q + 7 * rows * i, is_ls + rows * i);
  }

  /// ik_closest's answer: q shifted by 2 pi per joint into the limits nearest the seed,
  /// branch of the held arm (-1: none fits), distance (inf: none) and the held joint's angle.
  struct Choice {
    Q7 q;
    int branch;
    T distance, theta;
  };

  /// The solution within the limits (rows [lower, upper]) nearest the seed over the whole
  /// self-motion, searched over the held joint within its limits: K samples (one stack
  /// solve), every exact row's distance (closest.hpp: each joint shifted into the limits
  /// nearest the seed's), each branch's intervals bisected where its joints turn fast or its
  /// row ends (branch_sweep.hpp), then Brent's search (at most `iterations` evaluations) on
  /// its branch between its neighbouring samples from: the best `candidates` (at most 64)
  /// local minima, every dip (a window within the limits may lie beside it), and the branch
  /// nearest the seed at the seed's own held angle. The sweep's own best is kept should a
  /// refinement do worse. On a near-family held arm the sweep ranks the nominal arm's rows
  /// (within the arm's gap of its own: enough to choose where to look) and every row the
  /// searches take is polished on the arm (polish_held) before its distance counts, so the
  /// answer is the arm's own solution. No heap.
  template <int K = 72>
  Choice closest(const T* R_in, const T* p_in, const Q7& seed, const Eigen::Matrix<T, 7, 2>& limits,
                 const Q7& weights, JointMetric metric, int candidates = 3, int iterations = 64) const {
    static_assert(K <= max_samples, "closest: at most max_samples samples");
    using Sample = BranchSample<T, 7>;
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    Choice out{Q7::Constant(nan), -1, inf, nan};
    const Job job{Eigen::Map<const Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(R_in), Vec3<T>(p_in), T(0)};
    if (!job.R.allFinite() || !job.p.allFinite() || !seed.allFinite()) return out;
    const Q7 lower = limits.col(0), upper = limits.col(1);
    const int j = lock_.joint;
    const T lo = std::max(lower[j], -pi<T>()), hi = std::min(upper[j], pi<T>());
    const bool cyclic = hi - lo >= T(2) * pi<T>() - T(1e-12);
    const T step = (hi - lo) / T(cyclic ? K : K - 1);
    // The searches' value of a row (closest.hpp's limited_distance); inf for no row.
    const T outside = distance_bound<T, 7>(seed, lower, upper, weights);
    const auto value = [&](const Q7& q, Q7* shifted) {
      return limited_distance<T, 7>(q, seed, lower, upper, metric, weights, outside, shifted);
    };
    std::array<T, K> th;
    for (int k = 0; k < K; ++k) th[k] = lo + step * T(k);
    std::array<T, 6 * M * K> Q6;
    std::array<bool, M * K> ls;
    rows6(job, th.data(), K, Q6.data(), ls.data());
    std::array<Sample, M * K> c;  // branch b's sample k: c[K b + k]
    int best = 0;
    for (int i = 0; i < M * K; ++i) {  // (the rows in the solve's order, k then b)
      const int k = i / M, b = i % M;
      Sample& s = c[K * b + k];
      s.x = th[k];
      s.row = assemble(Q6.data() + 6 * i, ls[i], th[k], s.q);
      if (!s.row) s.q = Q7::Constant(nan);
      s.f = s.row ? value(s.q, nullptr) : inf;
      if (s.f < c[best].f) best = K * b + k;
    }
    // Branch b's sample at x from its held-arm row (q6, ls): polished on a near arm, its
    // value (inf: the row does not reach the pose); with offer, the answer if nearer.
    const auto sample = [&](int b, T x, const T* q6, bool ls, bool offer, Sample& s) {
      Q7 q, shifted;
      const bool row = assemble(q6, ls, x, q) && (!near_ || polish_held(job, q));
      s.x = x, s.q = row ? q : Q7::Constant(nan), s.row = s.q.allFinite();
      s.f = row ? value(q, &shifted) : inf;
      if (offer && s.f < outside && s.f < out.distance) out = {shifted, b, s.f, x};
    };
    const auto take = [&](int b, T x, Q7* q_out = nullptr) {  // branch b at x, the answer if nearer; its value
      T q6[6];
      bool ls_x;
      row6(job, b, x, q6, ls_x);
      Sample s;
      sample(b, x, q6, ls_x, true, s);
      if (q_out) *q_out = s.q;
      return s.f;
    };
    if (c[best].f < outside) take(best / K, c[best].x);  // else only the seed's own q7 may fit
    // The fine samples each branch's bisection will take, a level at a time, every branch at
    // each distinct midpoint of a level in one stack solve: the Panda's 170 one-branch solves
    // a closest fall at about 48 distinct q7. A stack's row is the bits of its branch alone,
    // so the search starts below read them as if each had been solved there (and offer them
    // there, in their order).
    std::array<T, M * K> turns;  // from branch b's sample k to the next: turns[K b + k]
    FineSamples<T, 7, M, 256> fine;
    {
      const auto solve_level = [&](int n, const int* b, const T* x, Sample* f) {
        std::array<T, K> mid;
        std::array<int, K> at;  // each of a chunk's samples' midpoint in mid
        for (int i0 = 0, i1 = 0; i0 < n; i0 = i1) {  // at most K distinct midpoints a solve
          int n_mid = 0;
          for (; i1 < n && i1 - i0 < K; ++i1) {
            int k = 0;
            while (k < n_mid && mid[k] != x[i1]) ++k;
            if (k == n_mid) mid[n_mid++] = x[i1];
            at[i1 - i0] = k;
          }
          rows6(job, mid.data(), n_mid, Q6.data(), ls.data());
          for (int i = i0; i < i1; ++i)
            sample(b[i], x[i], Q6.data() + 6 * (M * at[i - i0] + b[i]), ls[M * at[i - i0] + b[i]], false, f[i]);
        }
      };
      sweep_turns<T, 7, M, K>(c, cyclic, turns);
      fine.template fill<K>(c, turns, cyclic, T(2) * pi<T>(), T(sweep_turn), sweep_depth, solve_level);
    }
    // Each branch's search starts, its intervals bisected where needed (every fine sample an
    // answer as it is).
    SearchStarts<T, 64> minima, dips;
    int eval_b = 0;
    const auto eval = [&](T x, Sample& s) {
      if (const Sample* f = fine.find(eval_b, x)) {
        s = *f;
        if (s.f < outside && s.f < out.distance) {  // (as take offers it)
          Q7 shifted;
          value(s.q, &shifted);
          out = {shifted, eval_b, s.f, x};
        }
        return;
      }
      s.x = x;
      s.f = take(eval_b, x, &s.q);
      s.row = s.q.allFinite();
    };
    for (int b = 0; b < M; ++b) {
      eval_b = b;
      if (fine.complete) {  // every sample at hand: in order, without the bisection's tests
        auto taken = [&](const Sample& s) {
          if (s.f < outside && s.f < out.distance) {  // (as take offers it)
            Q7 shifted;
            value(s.q, &shifted);
            out = {shifted, b, s.f, s.x};
          }
        };
        auto between = fine.between(b, taken);
        branch_starts_between<sweep_depth>(c.data() + K * b, K, cyclic, T(2) * pi<T>(), outside, b, between, minima,
                                           dips);
      } else {
        branch_starts<sweep_depth>(c.data() + K * b, K, cyclic, T(2) * pi<T>(), T(sweep_turn), outside, b, eval,
                                   minima, dips, turns.data() + K * b);
      }
    }
    minima.keep_best(candidates);
    std::array<SearchStart<T>, 129> starts;
    int n_starts = 0;
    for (int i = 0; i < minima.n; ++i) starts[n_starts++] = minima.s[i];
    for (int i = 0; i < dips.n; ++i) starts[n_starts++] = dips.s[i];
    // The seed's own held angle, every branch: a seed on the self-motion (the joints the arm
    // is at) is found there, even where its branch is out of the limits or missing at the
    // samples either side (beside a limit or a fold). The branch nearest there refined too,
    // where the own angle is a minimum between its branch's values a step either side (each
    // an answer as it is); where one is lower the least is beyond it.
    const T own = std::min(std::max(wrap(seed[j]), lo), hi);
    int own_b = -1;
    T own_d = inf;
    for (int b = 0; b < M; ++b) {
      const T d = take(b, own);
      if (d < outside && d < own_d) own_d = d, own_b = b;
    }
    bool bracketed = own_b >= 0;
    for (const T end : {own - step, own + step})
      if (bracketed && (cyclic || (end >= lo && end <= hi))) bracketed = !(take(own_b, end) < own_d);
    if (bracketed) {
      T a = own - step, z = own + step;
      if (!cyclic) a = std::max(a, lo), z = std::min(z, hi);
      starts[n_starts++] = {a, z, own, own_d, inf, own_b};
    }
    if (near_)  // a near arm's starts from their polished rows
      for (int i = 0; i < n_starts; ++i) starts[i].f = take(starts[i].b, starts[i].x);
    // Brent between the start's neighbours, to a bracket of 1.6e-11 rad; parabolas for l2
    // alone, and at an edge of the limits regula falsi on the row's angle to it (srs.hpp's
    // closest says why), side by side on SIMD lanes (search_lanes). Every point a search
    // values is an answer as it is.
    using SIMD = lanes::Pack<T>;
    constexpr int W = SIMD::size;
    const auto take_lanes = [&](const T* x, const int* b, const bool* busy, T* f, T* g) {
      std::array<T, 9 * W> R6;
      std::array<T, 3 * W> p6;
      std::array<T, 6 * W> Q6w;
      std::array<bool, W> ls_w;
      poses6(job, x, W, R6.data(), p6.data());
      lanes::solve_branches(solver_, W, R6.data(), p6.data(), b, Q6w.data(), ls_w.data());  // (row6's bits)
      for (int l = 0; l < W; ++l) {
        if (!busy[l]) continue;
        Sample s;
        sample(b[l], x[l], Q6w.data() + 6 * l, ls_w[l], true, s);
        f[l] = s.f;
        g[l] = s.row ? limit_edge<T, 7>(s.q, lower, upper, s.f < outside) : nan;
      }
    };
    std::array<T, 129> least;
    search_lanes<W>(starts.data(), n_starts, T(4e-12), metric == JointMetric::l2, iterations, outside, take_lanes,
                    least.data());
    return out;
  }

 private:
  struct Job {
    Mat3<T> R;
    Vec3<T> p;
    T psi;
    typename SewPoints<T>::Frame frame{};  // psi's at this pose (solve's rows' e)
  };
  using Root = BranchRoot<T>;
  /// The held arm's branches at theta for the root search (branch_roots.hpp's Eval).
  struct Branches {
    const SewSearch& s;
    const Job& job;
    T at(int b, T theta) const { return s.at(job, b, theta); }
    void at_batch(const int* b, const T* theta, int n, T* e) const { s.at_batch(job, b, theta, n, e); }
    T miss(int b, T theta, T& e) const {
      T q6[6];
      bool ls;
      s.row6(job, b, theta, q6, ls);
      Q7 q;
      if (s.assemble(q6, ls, theta, q)) {
        e = s.err(job, q);
        return T(0);
      }
      return s.assemble(q6, false, theta, q) ? s.residual(job, q) : std::numeric_limits<T>::infinity();
    }
  };

  static T wrap(T a) {
    a = std::fmod(a + pi<T>(), T(2) * pi<T>());
    return (a < T(0) ? a + T(2) * pi<T>() : a) - pi<T>();
  }

  /// The 7R joint vector of a held-arm row q6 at theta; false where it does not reach.
  bool assemble(const T* q6, bool ls, T theta, Q7& q) const {
    if (ls || !std::isfinite(q6[0])) return false;
    int k = 0;
    for (int i = 0; i < 7; ++i)
      q[i] = i == lock_.joint ? wrap(theta) : q6[lock_.reversed ? 5 - k++ : k++];
    return true;
  }

  /// How far q misses the pose: position over the arm's size plus the largest entry of the
  /// rotation error.
  T residual(const Job& job, const Q7& q) const {
    const Pose<T> X = fwdkin(kin_, q);
    return (X.p - job.p).norm() / size_ + (X.R - job.R).cwiseAbs().maxCoeff();
  }

  /// residual of one row a lane (fwdkin_lanes: to rounding the scalar's).
  lanes::Pack<T> residual_lanes(const Job& job, const std::array<lanes::Pack<T>, 7>& q) const {
    using SIMD = lanes::Pack<T>;
    const lanes::PoseLanes<T, typename SIMD::Packet> X = lanes::fwdkin_lanes(kin_, q);
    const lanes::V3<T, typename SIMD::Packet> d = X.p - lanes::V3<T, typename SIMD::Packet>::all(job.p);
    SIMD worst = SIMD::all(T(0));
    for (int r = 0; r < 3; ++r) {
      const lanes::V3<T, typename SIMD::Packet>& row = X.R.row[r];
      worst = lanes::max(worst, lanes::abs(row.x - job.R(r, 0)));
      worst = lanes::max(worst, lanes::abs(row.y - job.R(r, 1)));
      worst = lanes::max(worst, lanes::abs(row.z - job.R(r, 2)));
    }
    return lanes::sqrt(lanes::dot(d, d)) / size_ + worst;
  }

  T err(const Job& job, const Q7& q) const { return wrap(points_.psi(q.data(), job.frame) - job.psi); }

  /// The held arm's poses at theta[0..n): R6 (n, 3, 3) row-major, p6 (n, 3), W at a time on
  /// SIMD lanes (pose6_lanes: row6's bits).
  void poses6(const Job& job, const T* theta, int n, T* R6, T* p6) const {
    using SIMD = lanes::Pack<T>;
    constexpr int W = SIMD::size;
    for (int i0 = 0; i0 < n; i0 += W) {
      const int m = std::min(W, n - i0);
      alignas(64) std::array<T, W> th;
      for (int l = 0; l < W; ++l) th[l] = theta[i0 + std::min(l, m - 1)];
      lanes::V3<T, typename SIMD::Packet> R[3], p;
      lock_.pose6_lanes(job.R, job.p, SIMD::load(th.data()), R, p);
      alignas(64) std::array<std::array<T, W>, 12> v;
      for (int r = 0; r < 3; ++r) R[r].x.store(v[3 * r].data()), R[r].y.store(v[3 * r + 1].data()), R[r].z.store(v[3 * r + 2].data());
      p.x.store(v[9].data()), p.y.store(v[10].data()), p.z.store(v[11].data());
      for (int l = 0; l < m; ++l) {
        for (int k = 0; k < 9; ++k) R6[9 * (i0 + l) + k] = v[k][l];
        for (int k = 0; k < 3; ++k) p6[3 * (i0 + l) + k] = v[9 + k][l];
      }
    }
  }

  /// Every branch of the held arm at theta[0..K): Q6 (K, M, 6), ls (K, M), one stack solve.
  void rows6(const Job& job, const T* theta, int K, T* Q6, bool* ls) const {
    std::array<T, 9 * max_samples> R6{};  // ({}: GCC's -O3 cannot see that the K rows read are set)
    std::array<T, 3 * max_samples> p6{};
    poses6(job, theta, K, R6.data(), p6.data());
    lanes::solve_poses(solver_, K, R6.data(), p6.data(), -1, Q6, ls);
  }

  /// Branch b of the held arm at theta: its 6 angles and least-squares flag.
  void row6(const Job& job, int b, T theta, T* q6, bool& ls) const {
    Mat3<T> R6;
    Vec3<T> p6;
    lock_.pose6(job.R, job.p, theta, R6, p6);
    const Eigen::Matrix<T, 3, 3, Eigen::RowMajor> Rr = R6;
    lanes::solve_pose(solver_, Rr.data(), p6.data(), b, q6, &ls);
  }

  /// Branch b at theta and its e (NaN where it does not reach the pose).
  T at(const Job& job, int b, T theta, Q7& q) const {
    T q6[6];
    bool ls;
    row6(job, b, theta, q6, ls);
    return assemble(q6, ls, theta, q) ? err(job, q) : std::numeric_limits<T>::quiet_NaN();
  }
  T at(const Job& job, int b, T theta) const {
    Q7 q;
    return at(job, b, theta, q);
  }

  /// at() of n (branch, theta) pairs: the held arm's rows W at a time on SIMD lanes, each
  /// with its own branch (lane_io.hpp's solve_branches: the bits row6 gives it), so that
  /// the root search's ends, dips and brackets advance side by side.
  void at_batch(const Job& job, const int* b, const T* theta, int n, T* e) const {
    constexpr int chunk = 64;
    std::array<T, 9 * chunk> R6{};  // ({}: GCC's -O3 cannot see that the m rows read are set)
    std::array<T, 3 * chunk> p6{};
    std::array<T, 6 * chunk> Q6;
    std::array<bool, chunk> ls;
    for (int i0 = 0; i0 < n; i0 += chunk) {
      const int m = std::min(chunk, n - i0);
      poses6(job, theta + i0, m, R6.data(), p6.data());
      lanes::solve_branches(solver_, m, R6.data(), p6.data(), b + i0, Q6.data(), ls.data());
      // e = wrap(psi - job.psi) of each row that reaches the pose, psi W rows at a time.
      using SIMD = lanes::Pack<T>;
      constexpr int W = SIMD::size;
      alignas(64) std::array<std::array<T, chunk + W>, 3> q3{};
      alignas(64) std::array<T, chunk + W> psi;
      std::array<bool, chunk> reach;
      for (int i = 0; i < m; ++i) {
        Q7 q;
        reach[i] = assemble(Q6.data() + 6 * i, ls[i], theta[i0 + i], q);
        if (reach[i])
          for (int j = 0; j < 3; ++j) q3[j][i] = q[j];
      }
      if (job.frame.ok)
        for (int i = 0; i < m; i += W)
          points_.psi_lanes(std::array<SIMD, 3>{SIMD::load(q3[0].data() + i), SIMD::load(q3[1].data() + i),
                                                SIMD::load(q3[2].data() + i)}, job.frame)
              .store(psi.data() + i);
      for (int i = 0; i < m; ++i)
        e[i0 + i] = reach[i] && job.frame.ok ? wrap(psi[i] - job.psi) : std::numeric_limits<T>::quiet_NaN();
    }
  }

  /// The solution of a root: its row (|e| within tol: a twin's too), polished on the 7R
  /// arm where the held arm is nominal.
  bool root_row(const Job& job, const Root& r, Q7& q) const {
    const T e = at(job, r.b, r.theta, q);
    return near_ || r.polish ? std::isfinite(e) && polish(job, q) : std::abs(e) <= T(o_.tol);
  }

  /// The pose's miss as Newton's right-hand side: the tool point's, then the rotation vector
  /// of R R(q)^T (to first order).
  Vec6<T> pose_rhs(const Job& job, const Pose<T>& X) const {
    const Mat3<T> D = job.R * X.R.transpose();
    Vec6<T> rhs;
    rhs << job.p - X.p, T(0.5) * Vec3<T>(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
    return rhs;
  }

  bool reaches(const Job& job, const Pose<T>& X) const {
    return (X.p - job.p).norm() <= T(o_.polish_tol) * size_ &&
           (X.R - job.R).cwiseAbs().maxCoeff() <= T(o_.polish_tol);
  }

  /// Newton on the 7R arm from q with the held joint fixed: the pose's 6 equations in the
  /// other six joints. closest's rows on a near-family held arm: the nominal arm's row at
  /// the held angle is within the arm's gap of the arm's own, so a few steps make it exact.
  bool polish_held(const Job& job, Q7& q) const {
    Eigen::Matrix<T, 7, 7> A;
    Eigen::Matrix<T, 6, 6> J;
    for (int it = 0; it < o_.polish_steps; ++it) {
      const Pose<T> X = jacobian(q, A);
      for (int i = 0, c = 0; i < 7; ++i)
        if (i != lock_.joint) J.col(c++) = A.template block<6, 1>(0, i);
      Vec6<T> dq;
      PivotedLU<T, 6>(J).solve(pose_rhs(job, X), dq);
      for (int i = 0, c = 0; i < 7; ++i)
        if (i != lock_.joint) q[i] += dq[c++];
      if (!q.allFinite()) return false;
    }
    for (int k = 0; k < 7; ++k) q[k] = wrap(q[k]);
    return reaches(job, fwdkin(kin_, q));
  }

  /// Newton on the 7R arm from q: the pose's 6 equations and psi's.
  bool polish(const Job& job, Q7& q) const {
    using M7 = Eigen::Matrix<T, 7, 7>;
    const T dq = T(o_.polish_dq);
    for (int it = 0; it < o_.polish_steps; ++it) {
      M7 A;
      const Pose<T> X = jacobian(q, A);
      Q7 rhs;
      rhs.template head<6>() = pose_rhs(job, X);
      rhs[6] = -wrap(points_.psi(q.data(), X.R, X.p, sew_) - job.psi);
      for (int k = 0; k < 7; ++k) {
        Q7 qp = q, qm = q;
        qp[k] += dq, qm[k] -= dq;
        const Pose<T> Xp = fwdkin(kin_, qp), Xm = fwdkin(kin_, qm);
        A(6, k) = wrap(points_.psi(qp.data(), Xp.R, Xp.p, sew_) - points_.psi(qm.data(), Xm.R, Xm.p, sew_)) / (T(2) * dq);
      }
      Q7 step;
      PivotedLU<T, 7>(A).solve(rhs, step);
      q += step;
      if (!q.allFinite()) return false;
    }
    for (int k = 0; k < 7; ++k) q[k] = wrap(q[k]);
    const Pose<T> X = fwdkin(kin_, q);
    return reaches(job, X) && std::abs(wrap(points_.psi(q.data(), X.R, X.p, sew_) - job.psi)) <= T(o_.tol);
  }

  /// The geometric Jacobian's 6 rows (tool point velocity, angular velocity) into A's top,
  /// and the pose at q: one walk down the chain, in fwdkin's arithmetic (the same bits as
  /// fwdkin(kin_, q)), where a Newton step needs both.
  Pose<T> jacobian(const Q7& q, Eigen::Matrix<T, 7, 7>& A) const {
    const detail::JointCosSin<T, 7> cs(q);
    Mat3<T> R = Mat3<T>::Identity();
    Vec3<T> o = kin_.P.col(0);
    std::array<Vec3<T>, 7> h, p;
    for (int i = 0; i < 7; ++i) {
      h[i] = R * kin_.H.col(i), p[i] = o;
      rotate_right<T>(R, kin_.H.col(i), cs.c[i], cs.s[i]);
      o += R * kin_.P.col(i + 1);
    }
    for (int i = 0; i < 7; ++i) {
      A.template block<3, 1>(0, i) = h[i].cross(o - p[i]);
      A.template block<3, 1>(3, i) = h[i];
    }
    return {R * kin_.R_6T, o};
  }

  Solver solver_;
  EndLock<T> lock_;
  Kinematics<T, 7> kin_;
  SewPoints<T> points_;
  Sew<T> sew_;
  bool near_;
  SewSearchOptions o_;
  T size_;
};

/// The 6R arm left by holding q[joint] (0 or 6) of kin at zero, and the lock that maps a
/// pose to the pose that arm must reach.
template <typename T>
Kinematics<T, 6> held_arm(const Kinematics<T, 7>& kin, int joint, EndLock<T>& lock) {
  Kinematics<T, 6> k;
  lock.joint = joint;
  if (joint == 6) {  // joints 1..6 up to joint 7's origin
    k.H = kin.H.template leftCols<6>(), k.P = kin.P.template leftCols<7>();
    lock.h = kin.H.col(6), lock.p = kin.P.col(7), lock.R_7T = kin.R_6T;
  } else if (joint == 0) {  // joints 2..7 from joint 1's origin
    k.H = kin.H.template rightCols<6>(), k.P = kin.P.template rightCols<7>(), k.R_6T = kin.R_6T;
    lock.h = kin.H.col(0), lock.p = kin.P.col(0);
  } else {
    throw std::invalid_argument("the search holds joint 0 or 6");
  }
  return k;
}

/// A 6R chain seen from its tool (base and tool swapped, joints in reverse order, axes
/// negated so the angles keep their signs): its FK at q reversed is the inverse of kin's.
template <typename T> Kinematics<T, 6> reversed_chain(const Kinematics<T, 6>& kin) {
  Eigen::Matrix<T, 3, 6> O;  // joint origins at q = 0
  O.col(0) = kin.P.col(0);
  for (int i = 1; i < 6; ++i) O.col(i) = O.col(i - 1) + kin.P.col(i);
  const Vec3<T> p_T = O.col(5) + kin.P.col(6);
  const Mat3<T> Rt = kin.R_6T.transpose();
  Kinematics<T, 6> r;
  Eigen::Matrix<T, 3, 6> Or;
  for (int i = 0; i < 6; ++i) Or.col(i) = Rt * (O.col(5 - i) - p_T), r.H.col(i) = -(Rt * kin.H.col(5 - i));
  r.P.col(0) = Or.col(0);
  for (int i = 1; i < 6; ++i) r.P.col(i) = Or.col(i) - Or.col(i - 1);
  r.P.col(6) = -(Rt * p_T) - Or.col(5);
  r.R_6T = Rt;
  return r;
}

/// The search of an arm whose held arm (q[joint] held) Family solves exactly, from its base
/// or its tool. Throws std::invalid_argument where it does neither. (A near-family held
/// arm, nominal then polished, is what geoik.Robot builds from Python.)
template <typename Family, typename T>
SewSearch<typename Family::template Solver<T>, T> make_sew_search(
    const Kinematics<T, 7>& kin, int joint, const Sew<T>& sew, SewSearchOptions options = {}) {
  EndLock<T> lock;
  const Kinematics<T, 6> k = held_arm(kin, joint, lock);
  try {
    return {Family::solver(k), lock, kin, sew, false, options};
  } catch (const std::invalid_argument&) {
    lock.reversed = true;
    return {Family::solver(reversed_chain(k)), lock, kin, sew, false, options};
  }
}

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
