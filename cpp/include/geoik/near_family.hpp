/// IK of an arm that is nearly, not exactly, in a family (a calibrated robot: axes off by
/// tenths of a degree, offsets by millimetres; a URDF whose rounded angles leave it a few
/// microradians off). Each branch of the nearest structured model's closed form is carried
/// to the exact model by pose correction, then refined on it. One implementation for every
/// family: the family gives its nearest model, its solver, its branch measures and folds.
#pragma once

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

#include <array>
#include <cmath>
#include <utility>

#include "geoik/family.hpp"
#include "geoik/lane_io.hpp"
#include "geoik/refine.hpp"

namespace geoik {

template <typename T> struct NearOptions {
  T tol_p = refine_tol<T>();  // on the exact model, relative to the arm's size (x size = m)
  T tol_R = refine_tol<T>();  // rad
  int max_iterations = 50;    // Levenberg-Marquardt evaluations per branch
  int corrections = 3;        // pose-correction steps of the nominal solver before refining
  T singular_band = T(0.01);  // within this of a singularity a branch's side is not checked
  // rad: refined solutions closer than this are one solution. An answer within tol of the
  // pose can be off by sqrt(tol) in q near a fold: 1e-7 in double, 2.8e-4 in float.
  T same_tol = std::sqrt(refine_tol<T>()) / T(10);
  T fold_nudge = T(0.04);     // rad between the starts of two branches that a fold merged
};

template <typename T, int M> struct NearSolutions {
  std::array<Refinement<T>, M> sol;  // the family's branch order
  std::array<bool, M> is_ls;         // not converged, left its branch, or another's double
};

/// NearFamilySolver<Family, T>(exact): exact any 6R kinematics within near_gap of Family;
/// the nominal model is Family::nearest(exact), or any model of the family near exact given
/// as NearFamilySolver(exact, nominal). For branch b:
/// 1. q = the nominal solver's branch b at the target;
/// 2. pose correction, a fixed point: at q the nominal model's tool pose is C(q) times the
///    exact model's, so the nominal branch b aimed at C(q) T_target gives a q whose exact pose
///    is nearer the target. Each step shrinks the error by about the models' relative
///    difference (1e-2 for a real calibration), and stays on branch b by construction; a step
///    that does not lower the exact model's error is not taken (near singularities, where
///    the nominal solution moves fast with the pose);
/// 3. Levenberg-Marquardt on the exact model (refine.hpp) to tol_p and tol_R; two branches
///    that a fold merged start fold_nudge apart, so that roots on both sides are found; a
///    branch whose nominal answer stayed least-squares and misses by more than 1e-3 (the
///    norm of the position error over the arm's size and the rotation error) is out of
///    reach, and gets 5 iterations to polish its least-squares answer;
/// 4. the branch check: each of the family's measures of the result (on the nominal model)
///    has the sign that branch b's solutions have, unless it lies within singular_band of
///    zero, where the exact and nominal models' singularities differ;
/// 5. two branches that reached one solution: the one that moved less keeps it.
/// A solution that fails 3, 4 or 5 is flagged is_ls. Near singularities the exact model may
/// have solutions no nominal branch leads to (a general 6R has up to 16); those are not
/// searched for here. solve carries the branches side by side, one per SIMD lane;
/// solve_branch runs one branch on a scalar lane, through the same code. No heap.
template <typename Family, typename T> class NearFamilySolver {
 public:
  static constexpr int M = Family::max_solutions;
  using Nominal = typename Family::template Solver<T>;

  NearFamilySolver(const Kinematics<T>& exact, const Kinematics<T>& nominal_kin,
                   const NearOptions<T>& options = {})
      : exact_(exact), nominal_kin_(nominal_kin), nominal_(Family::solver(nominal_kin)),
        opt_(options), size_(arm_size(exact)), nominal_size_(arm_size(nominal_kin)) {
    // The sides of each branch: fixed by the order in which the solver returns each
    // subproblem's roots, so regular poses tell them (tests/cpp checks this). One pose is not
    // enough: there a branch may sit at a fold (an elbow measure of 0 on an AUBO i5), so each
    // sign is taken from the exact solution, over a few poses, where the measure is largest.
    const T q_regular[4][6] = {{T(0.3), T(-1.0), T(1.0), T(-0.5), T(1.0), T(0.2)},
                               {T(-1.2), T(0.7), T(-1.9), T(2.1), T(-0.6), T(1.4)},
                               {T(2.2), T(-2.4), T(0.6), T(1.1), T(2.0), T(-2.7)},
                               {T(-0.4), T(1.8), T(2.3), T(-2.2), T(-1.7), T(0.8)}};
    for (auto& s : side_) s.fill(T(0));
    for (const auto& qr : q_regular) {
      const Pose<T> X = fwdkin(nominal_kin, Vec6<T>(Eigen::Map<const Vec6<T>>(qr)));
      const SolutionSet<Vec6<T>, M> Q = nominal_.solve(X.R, X.p);
      for (int b = 0; b < M; ++b) {
        if (Q.is_ls[b]) continue;
        const auto m = Family::measures(nominal_kin_, lanes::one_lane(Q[b]), nominal_size_);
        for (int k = 0; k < Family::measure_count; ++k)
          if (std::abs(m[k].v) > std::abs(side_[b][k])) side_[b][k] = m[k].v;
      }
    }
  }
  explicit NearFamilySolver(const Kinematics<T>& exact, const NearOptions<T>& options = {})
      : NearFamilySolver(exact, Family::nearest(exact), options) {}

  const Kinematics<T>& exact() const { return exact_; }
  const Kinematics<T>& nominal_kin() const { return nominal_kin_; }
  const Nominal& nominal() const { return nominal_; }
  const NearOptions<T>& options() const { return opt_; }
  /// The measures of branch b's solution at a regular pose: their signs are branch b's sides.
  const std::array<T, Family::measure_count>& side(int branch) const { return side_[branch]; }

  NearSolutions<T, M> solve(const Mat3<T>& R_0T, const Vec3<T>& p_0T) const {
    std::array<Start, M> start;
    for (int g = 0; g < groups; ++g) corrected_lanes<SIMD>(R_0T, p_0T, g * W, start);
    std::array<int, M> twin;
    twin.fill(-1);
    for (const auto& [bit, joint] : Family::folds)
      for (int b = 0; b < M; ++b)
        if (!(b & bit) && start[b].q == start[b | bit].q) {
          start[b].q[joint] += T(0.5) * opt_.fold_nudge;
          start[b | bit].q[joint] -= T(0.5) * opt_.fold_nudge;
          twin[b] = b | bit, twin[b | bit] = b;
        }
    NearSolutions<T, M> out;
    std::array<bool, M> ok;
    for (int g = 0; g < groups; ++g) refined_lanes<SIMD>(R_0T, p_0T, start, g * W, out, ok);
    for (int b = 0; b < M; ++b) {
      const int c = twin[b];
      if (c < b || (ok[b] && ok[c])) continue;  // not a twin, or both fine
      const bool swap_b = out.sol[c].converged && same_side(b, out.sol[c].q);
      const bool swap_c = out.sol[b].converged && same_side(c, out.sol[b].q);
      if (int(swap_b) + int(swap_c) > int(ok[b]) + int(ok[c])) {
        std::swap(out.sol[b], out.sol[c]);
        std::swap(start[b], start[c]);
        ok[b] = swap_b, ok[c] = swap_c;
      }
    }
    for (int b = 0; b < M; ++b) out.is_ls[b] = !ok[b];
    std::array<T, M> moved;
    for (int b = 0; b < M; ++b) moved[b] = distance(out.sol[b].q, start[b].q);
    for (int i = 0; i < M; ++i)
      for (int j = i + 1; j < M; ++j)
        if (!out.is_ls[i] && !out.is_ls[j] && distance(out.sol[i].q, out.sol[j].q) < opt_.same_tol)
          out.is_ls[moved[i] <= moved[j] ? j : i] = true;
    return out;
  }

  /// Branch b alone (steps 1-4; no other branch to compare with, so no twin is parted and
  /// no double flagged), with its flag: the lanes of solve, on one scalar lane.
  std::pair<Refinement<T>, bool> solve_branch(const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                                              int branch) const {
    std::array<Start, M> start;
    corrected_lanes<T>(R_0T, p_0T, branch, start);
    NearSolutions<T, M> out;
    std::array<bool, M> ok;
    refined_lanes<T>(R_0T, p_0T, start, branch, out, ok);
    return {out.sol[branch], !ok[branch]};
  }

 private:
  using SIMD = typename lanes::Pack<T>::Packet;
  static constexpr int W = lanes::Pack<T>::size;
  static constexpr int groups = (M + W - 1) / W;

  static T distance(const Vec6<T>& a, const Vec6<T>& b) {
    T d = T(0);
    for (int i = 0; i < 6; ++i) d = std::max(d, std::abs(wrap_to_pi(a[i] - b[i])));
    return d;
  }

  /// A start for step 3 and its iteration budget.
  struct Start {
    Vec6<T> q;
    int max_iterations;
  };

  /// Lanes past the last branch repeat it.
  static int lane_branch(int first, int lane) { return std::min(first + lane, M - 1); }
  template <typename P> static lanes::Pack<T, P> branch_pack(int first) {
    constexpr int L = lanes::Pack<T, P>::size;
    alignas(64) std::array<T, L> b;
    for (int l = 0; l < L; ++l) b[l] = T(lane_branch(first, l));
    return lanes::Pack<T, P>::load(b.data());
  }

  /// The pose error of X against the target, position relative to the arm's size.
  template <typename P>
  lanes::Pack<T, P> squared_error(const lanes::PoseLanes<T, P>& X, const Mat3<T>& R_0T,
                                  const Vec3<T>& p_0T) const {
    std::array<lanes::Pack<T, P>, 6> e;
    lanes::pose_error(X, R_0T, p_0T, e);
    for (int k = 0; k < 3; ++k) e[k] = e[k] / size_;
    return lanes::squared_norm6(e);
  }

  /// Steps 1 and 2 for the branches first, first + 1, ... one per lane.
  template <typename P>
  void corrected_lanes(const Mat3<T>& R_0T, const Vec3<T>& p_0T, int first,
                       std::array<Start, M>& start) const {
    using Pk = lanes::Pack<T, P>;
    constexpr int L = Pk::size;
    const Pk branch = branch_pack<P>(first);
    lanes::PoseIn<T, P> target;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) target.R[r][c] = Pk::all(R_0T(r, c));
    target.p = lanes::V3<T, P>::all(p_0T);
    lanes::SolutionsOut<T, P, 1, 6> first_sol;
    nominal_.solve_branch_lanes(target, branch, first_sol);
    lanes::Joints<T, P> q;
    for (int j = 0; j < 6; ++j) q[j] = first_sol.q[0][j];
    Pk ls = first_sol.ls[0];
    lanes::PoseLanes<T, P> X = lanes::frames(exact_, q).tool;
    Pk err = squared_error(X, R_0T, p_0T);
    Pk active = lanes::less(Pk::all(T(0)), Pk::all(T(1)));
    for (int k = 0; k < opt_.corrections && lanes::any(active); ++k) {
      const lanes::PoseLanes<T, P> N = lanes::frames(nominal_kin_, q).tool;
      // C = N.R X.R^T; the nominal solver aims at C R_0T and C (p_0T - X.p) + N.p.
      Pk C[3][3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) C[a][b] = lanes::dot(N.R.row[a], X.R.row[b]);
      lanes::PoseIn<T, P> aim;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          aim.R[a][b] = C[a][0] * R_0T(0, b) + C[a][1] * R_0T(1, b) + C[a][2] * R_0T(2, b);
      const lanes::V3<T, P> d{p_0T.x() - X.p.x, p_0T.y() - X.p.y, p_0T.z() - X.p.z};
      const auto row = [&](int a) { return C[a][0] * d.x + C[a][1] * d.y + C[a][2] * d.z; };
      aim.p = {row(0) + N.p.x, row(1) + N.p.y, row(2) + N.p.z};
      lanes::SolutionsOut<T, P, 1, 6> next;
      nominal_.solve_branch_lanes(aim, branch, next);
      lanes::Joints<T, P> q_next;
      for (int j = 0; j < 6; ++j) q_next[j] = next.q[0][j];
      const lanes::PoseLanes<T, P> X_new = lanes::frames(exact_, q_next).tool;
      const Pk err_new = squared_error(X_new, R_0T, p_0T);
      const Pk better = active & lanes::less(err_new, err);
      for (int j = 0; j < 6; ++j) q[j] = lanes::select(better, q_next[j], q[j]);
      for (int a = 0; a < 3; ++a)
        X.R.row[a] = {lanes::select(better, X_new.R.row[a].x, X.R.row[a].x),
                      lanes::select(better, X_new.R.row[a].y, X.R.row[a].y),
                      lanes::select(better, X_new.R.row[a].z, X.R.row[a].z)};
      X.p = {lanes::select(better, X_new.p.x, X.p.x), lanes::select(better, X_new.p.y, X.p.y),
             lanes::select(better, X_new.p.z, X.p.z)};
      err = lanes::select(better, err_new, err);
      ls = lanes::select(better, next.ls[0], ls);
      active = better;
    }
    alignas(64) T buf[6][L], ls_buf[L], err_buf[L];
    for (int j = 0; j < 6; ++j) q[j].store(buf[j]);
    ls.store(ls_buf), err.store(err_buf);
    for (int l = 0; l < L && first + l < M; ++l) {
      Start& s = start[first + l];
      for (int j = 0; j < 6; ++j) s.q[j] = buf[j][l];
      // A branch whose nominal answer stayed least-squares and misses by more than 1e-3 is
      // out of reach by more than a refinement could close: a few steps polish it.
      s.max_iterations = ls_buf[l] != T(0) && err_buf[l] > T(1e-6) ? std::min(opt_.max_iterations, 5)
                                                                     : opt_.max_iterations;
    }
  }

  /// Steps 3 and 4 for the branches first, first + 1, ... one per lane.
  template <typename P>
  void refined_lanes(const Mat3<T>& R_0T, const Vec3<T>& p_0T, const std::array<Start, M>& start,
                     int first, NearSolutions<T, M>& out, std::array<bool, M>& ok) const {
    using Pk = lanes::Pack<T, P>;
    constexpr int L = Pk::size;
    constexpr int K = Family::measure_count;
    alignas(64) T buf[6][L], it_buf[L], side[K][L];
    for (int l = 0; l < L; ++l) {
      const int b = lane_branch(first, l);
      for (int j = 0; j < 6; ++j) buf[j][l] = start[b].q[j];
      it_buf[l] = T(start[b].max_iterations);
      for (int k = 0; k < K; ++k) side[k][l] = side_[b][k];
    }
    lanes::Joints<T, P> q;
    for (int j = 0; j < 6; ++j) q[j] = Pk::load(buf[j]);
    const lanes::RefinementLanes<T, P> r = lanes::refine(
        exact_, R_0T, p_0T, q, Pk::load(it_buf), opt_.tol_p * size_, opt_.tol_R, size_);
    const auto m = Family::measures(nominal_kin_, r.q, nominal_size_);
    const Pk zero = Pk::all(T(0)), band = Pk::all(opt_.singular_band);
    Pk good = r.converged;
    for (int k = 0; k < K; ++k) {  // the measure within the band, or of the branch's sign
      const Pk px = lanes::less(zero, Pk::load(side[k])), py = lanes::less(zero, m[k]);
      good = good & (lanes::less(lanes::abs(m[k]), band) | (px & py) |
                     (lanes::lnot(px) & lanes::lnot(py)));
    }
    alignas(64) T pos[L], ori[L], good_buf[L], conv_buf[L];
    for (int j = 0; j < 6; ++j) r.q[j].store(buf[j]);
    r.position_error.store(pos), r.orientation_error.store(ori), r.iterations.store(it_buf);
    lanes::select(good, Pk::all(T(1)), zero).store(good_buf);
    lanes::select(r.converged, Pk::all(T(1)), zero).store(conv_buf);
    for (int l = 0; l < L && first + l < M; ++l) {
      Refinement<T>& sol = out.sol[first + l];
      for (int j = 0; j < 6; ++j) sol.q[j] = wrap_to_pi(buf[j][l]);
      sol.position_error = pos[l], sol.orientation_error = ori[l];
      sol.iterations = int(it_buf[l]), sol.converged = conv_buf[l] != T(0);
      ok[first + l] = good_buf[l] != T(0);
    }
  }

  bool same_side(int branch, const Vec6<T>& q) const {
    const auto m = Family::measures(nominal_kin_, lanes::one_lane(q), nominal_size_);
    for (int k = 0; k < Family::measure_count; ++k) {
      const T y = m[k].v;
      if (!(std::abs(y) < opt_.singular_band || (side_[branch][k] > T(0)) == (y > T(0))))
        return false;
    }
    return true;
  }

  Kinematics<T> exact_, nominal_kin_;
  Nominal nominal_;
  NearOptions<T> opt_;
  T size_, nominal_size_;
  std::array<std::array<T, Family::measure_count>, M> side_;  // signs of branch b's measures
};

}  // namespace geoik

#include "geoik/detail/warnings_pop.hpp"
