/// IK of a calibrated arm: nearly, not exactly, UR-structured (axes 2, 3, 4 off parallel by
/// tenths of a degree, offsets off by millimetres). Each of the 8 branches of the nearest UR
/// model's analytic solution is carried over to the exact model, then refined on it.
#pragma once

#include <array>
#include <cmath>
#include <utility>

#include "geoik/nearest_ur.hpp"
#include "geoik/refine.hpp"
#include "geoik/singular.hpp"
#include "geoik/ur_ik.hpp"
#include "geoik/ur_ik_stack.hpp"

namespace geoik {

template <typename T> struct CalibratedOptions {
  T tol_p = refine_tol<T>();  // m, on the exact model
  T tol_R = refine_tol<T>();  // rad
  int max_iterations = 50;    // Levenberg-Marquardt evaluations per branch
  int corrections = 3;        // pose-correction steps of the nominal solver before refining
  T singular_band = T(0.01);  // within this of a singularity a branch's side is not checked
  // rad: refined solutions closer than this are one solution. An answer within tol of the
  // pose can be off by sqrt(tol) in q near a fold: 1e-7 in double, 2.8e-4 in float.
  T same_tol = std::sqrt(refine_tol<T>()) / T(10);
  T fold_nudge = T(0.04);     // rad between the starts of two branches that a fold merged
};

template <typename T> struct CalibratedSolutions {
  std::array<Refinement<T>, 8> sol;  // branch order 4*b1 + 2*b5 + b3, as URSolver
  std::array<bool, 8> is_ls;         // not converged, left its branch, or another's double
};

/// CalibratedURSolver(exact): exact any nearly UR-structured 6R kinematics; the nominal
/// model is nearest_ur_model(exact) (nearest_ur.hpp), or any UR-form model near exact given
/// as CalibratedURSolver(exact, nominal). For branch b:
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
///    norm of the position and rotation errors, m and rad) is out of reach, and gets 5
///    iterations to polish its least-squares answer;
/// 4. the branch check: each singular measure of the result (on the nominal model) has the
///    sign that branch b's solutions have, unless it lies within singular_band of zero, where
///    the exact and nominal models' singularities differ and the sides are not defined;
/// 5. two branches that reached one solution: the one that moved less keeps it.
/// A solution that fails 3, 4 or 5 is flagged is_ls (its figures say why). Near singularities
/// the exact model may have solutions no nominal branch leads to (a general 6R has up to 16);
/// those are not searched for: refine() from a seed or a previous solution finds them.
/// solve carries the 8 branches side by side, one per SIMD lane (refine_lanes.hpp, and
/// URStackSolver::solve_branches for the nominal solver); solve_branch is the scalar path
/// (the C++ tests compare the two). No heap allocation.
template <typename T> class CalibratedURSolver {
 public:
  CalibratedURSolver(const Kinematics<T>& exact, const Kinematics<T>& nominal_kin,
                     const CalibratedOptions<T>& options = {})
      : exact_(exact), nominal_(nominal_kin), opt_(options) {
    // The sides of each branch: fixed by the order in which the solver returns each
    // subproblem's two roots, so one regular pose tells them (tests/cpp checks this on
    // random poses).
    Vec6<T> q_regular;
    q_regular << T(0.3), T(-1.0), T(1.0), T(-0.5), T(1.0), T(0.2);
    const Pose<T> X = fwdkin(nominal_kin, q_regular);
    const SolutionSet<Vec6<T>, 8> Q = nominal().solve(X.R, X.p);
    for (int b = 0; b < 8; ++b) side_[b] = singular_measures(nominal_kin, Q[b]);
  }
  explicit CalibratedURSolver(const Kinematics<T>& exact, const CalibratedOptions<T>& options = {})
      : CalibratedURSolver(exact, nearest_ur_model(exact), options) {}

  const Kinematics<T>& exact() const { return exact_; }
  const URSolver<T>& nominal() const { return nominal_.scalar(); }
  const CalibratedOptions<T>& options() const { return opt_; }

  CalibratedSolutions<T> solve(const Mat3<T>& R_0T, const Vec3<T>& p_0T) const {
    const SolutionSet<Vec6<T>, 8> first = nominal().solve(R_0T, p_0T);
    std::array<Start, 8> start;
    for (int g = 0; g < groups; ++g) corrected_lanes(R_0T, p_0T, first, g, start);
    std::array<int, 8> twin;
    twin.fill(-1);
    for (const auto& [bit, joint] : {std::pair{4, 0}, {2, 4}, {1, 2}})
      for (int b = 0; b < 8; ++b)
        if (!(b & bit) && start[b].q == start[b | bit].q) {
          start[b].q[joint] += T(0.5) * opt_.fold_nudge;
          start[b | bit].q[joint] -= T(0.5) * opt_.fold_nudge;
          twin[b] = b | bit, twin[b | bit] = b;
        }
    CalibratedSolutions<T> out;
    std::array<bool, 8> ok;
    for (int g = 0; g < groups; ++g) refine_lanes(R_0T, p_0T, start, g, out, ok);
    for (int b = 0; b < 8; ++b) {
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
    for (int b = 0; b < 8; ++b) out.is_ls[b] = !ok[b];
    std::array<T, 8> moved;
    for (int b = 0; b < 8; ++b) moved[b] = distance(out.sol[b].q, start[b].q);
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j)
        if (!out.is_ls[i] && !out.is_ls[j] && distance(out.sol[i].q, out.sol[j].q) < opt_.same_tol)
          out.is_ls[moved[i] <= moved[j] ? j : i] = true;
    return out;
  }

  /// The measures of branch b's solution at a regular pose: their signs are branch b's sides.
  const SingularMeasures<T>& side(int branch) const { return side_[branch]; }

  /// Branch b alone (steps 1-4; no other branch to compare with, so no twin is parted and
  /// no double flagged), with its flag.
  std::pair<Refinement<T>, bool> solve_branch(const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                                              int branch) const {
    const auto first = nominal().solve_branch(R_0T, p_0T, branch);
    const Start start = corrected(R_0T, p_0T, first.first, first.second, branch);
    const Refinement<T> r = refine(exact_, R_0T, p_0T, start.q, opt_.tol_p, opt_.tol_R,
                                   start.max_iterations);
    return {r, !(r.converged && same_side(branch, r.q))};
  }

 private:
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

  using Pack = lanes::Pack<T>;
  static constexpr int W = Pack::size;
  static constexpr int groups = (8 + W - 1) / W;  // lanes past branch 7 repeat branch 7
  static int lane_branch(int group, int lane) { return std::min(group * W + lane, 7); }

  /// Step 2 for the W branches of one group, one per lane (corrected() lane by lane).
  void corrected_lanes(const Mat3<T>& R_0T, const Vec3<T>& p_0T,
                       const SolutionSet<Vec6<T>, 8>& first, int group,
                       std::array<Start, 8>& start) const {
    alignas(64) T buf[6][W];
    alignas(64) T ls_buf[W];
    for (int l = 0; l < W; ++l) {
      const int b = lane_branch(group, l);
      for (int j = 0; j < 6; ++j) buf[j][l] = first[b][j];
      ls_buf[l] = first.is_ls[b] ? T(1) : T(0);
    }
    lanes::Joints<T> q;
    for (int j = 0; j < 6; ++j) q[j] = Pack::load(buf[j]);
    const Pack half = Pack::all(T(0.5));
    Pack ls = lanes::less(half, Pack::load(ls_buf));
    alignas(64) T bit_buf[3][W];
    for (int l = 0; l < W; ++l)
      for (int k = 0; k < 3; ++k) bit_buf[k][l] = T((lane_branch(group, l) >> k) & 1);
    const Pack b3 = lanes::less(half, Pack::load(bit_buf[0])),
               b5 = lanes::less(half, Pack::load(bit_buf[1])),
               b1 = lanes::less(half, Pack::load(bit_buf[2]));
    std::array<Pack, 6> e;
    lanes::PoseLanes<T> X = lanes::frames(exact_, q).tool;
    lanes::pose_error(X, R_0T, p_0T, e);
    Pack err = lanes::squared_norm6(e);
    Pack active = lanes::less(Pack::all(T(0)), Pack::all(T(1)));
    for (int k = 0; k < opt_.corrections && lanes::any(active); ++k) {
      const lanes::PoseLanes<T> N = lanes::frames(nominal().kin(), q).tool;
      // C = N.R X.R^T; the nominal solver aims at C R_0T and C (p_0T - X.p) + N.p.
      Pack C[3][3], R_t[3][3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) C[a][b] = lanes::dot(N.R.row[a], X.R.row[b]);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          R_t[a][b] = C[a][0] * R_0T(0, b) + C[a][1] * R_0T(1, b) + C[a][2] * R_0T(2, b);
      const lanes::V3<T> d{p_0T.x() - X.p.x, p_0T.y() - X.p.y, p_0T.z() - X.p.z};
      const auto row = [&](int a) { return C[a][0] * d.x + C[a][1] * d.y + C[a][2] * d.z; };
      const lanes::V3<T> p_t{row(0) + N.p.x, row(1) + N.p.y, row(2) + N.p.z};
      const auto next = nominal_.solve_branches(R_t, p_t, b1, b5, b3);
      const lanes::PoseLanes<T> X_new = lanes::frames(exact_, next.q).tool;
      lanes::pose_error(X_new, R_0T, p_0T, e);
      const Pack err_new = lanes::squared_norm6(e);
      const Pack better = active & lanes::less(err_new, err);
      for (int j = 0; j < 6; ++j) q[j] = lanes::select(better, next.q[j], q[j]);
      for (int a = 0; a < 3; ++a) {
        X.R.row[a] = {lanes::select(better, X_new.R.row[a].x, X.R.row[a].x),
                      lanes::select(better, X_new.R.row[a].y, X.R.row[a].y),
                      lanes::select(better, X_new.R.row[a].z, X.R.row[a].z)};
      }
      X.p = {lanes::select(better, X_new.p.x, X.p.x), lanes::select(better, X_new.p.y, X.p.y),
             lanes::select(better, X_new.p.z, X.p.z)};
      err = lanes::select(better, err_new, err);
      ls = lanes::select(better, next.ls, ls);
      active = better;
    }
    for (int j = 0; j < 6; ++j) q[j].store(buf[j]);
    lanes::select(ls, Pack::all(T(1)), Pack::all(T(0))).store(ls_buf);
    alignas(64) T err_buf[W];
    err.store(err_buf);
    for (int l = 0; l < W && group * W + l < 8; ++l) {
      Start& s = start[group * W + l];
      for (int j = 0; j < 6; ++j) s.q[j] = buf[j][l];
      s.max_iterations = budget(ls_buf[l] != T(0), err_buf[l]);
    }
  }

  /// Steps 3 and 4 for the W branches of one group, one per lane.
  void refine_lanes(const Mat3<T>& R_0T, const Vec3<T>& p_0T, const std::array<Start, 8>& start,
                    int group, CalibratedSolutions<T>& out, std::array<bool, 8>& ok) const {
    alignas(64) T buf[6][W], it_buf[W], side[3][W];
    for (int l = 0; l < W; ++l) {
      const int b = lane_branch(group, l);
      for (int j = 0; j < 6; ++j) buf[j][l] = start[b].q[j];
      it_buf[l] = T(start[b].max_iterations);
      side[0][l] = side_[b].wrist, side[1][l] = side_[b].elbow, side[2][l] = side_[b].shoulder;
    }
    lanes::Joints<T> q;
    for (int j = 0; j < 6; ++j) q[j] = Pack::load(buf[j]);
    const lanes::RefinementLanes<T> r =
        lanes::refine(exact_, R_0T, p_0T, q, Pack::load(it_buf), opt_.tol_p, opt_.tol_R);
    const lanes::SingularMeasuresLanes<T> m = lanes::singular_measures(nominal().kin(), r.q);
    const Pack zero = Pack::all(T(0)), band = Pack::all(opt_.singular_band);
    const auto same = [&](Pack x, Pack y) {  // y within the band, or both of one sign
      const Pack px = lanes::less(zero, x), py = lanes::less(zero, y);
      return lanes::less(lanes::abs(y), band) | (px & py) | (lanes::lnot(px) & lanes::lnot(py));
    };
    const Pack good = r.converged & same(Pack::load(side[0]), m.wrist) &
                      same(Pack::load(side[1]), m.elbow) & same(Pack::load(side[2]), m.shoulder);
    alignas(64) T pos[W], ori[W], good_buf[W], conv_buf[W];
    for (int j = 0; j < 6; ++j) r.q[j].store(buf[j]);
    r.position_error.store(pos), r.orientation_error.store(ori), r.iterations.store(it_buf);
    lanes::select(good, Pack::all(T(1)), zero).store(good_buf);
    lanes::select(r.converged, Pack::all(T(1)), zero).store(conv_buf);
    for (int l = 0; l < W && group * W + l < 8; ++l) {
      Refinement<T>& sol = out.sol[group * W + l];
      for (int j = 0; j < 6; ++j) sol.q[j] = wrap_to_pi(buf[j][l]);
      sol.position_error = pos[l], sol.orientation_error = ori[l];
      sol.iterations = int(it_buf[l]), sol.converged = conv_buf[l] != T(0);
      ok[group * W + l] = good_buf[l] != T(0);
    }
  }

  /// Iterations for a start: where the nominal solver had only a least-squares answer and the
  /// exact model misses by more than 1e-3 (squared_error > 1e-6), out of reach by more than a
  /// refinement could close, a few to polish the least-squares answer.
  int budget(bool nominal_ls, T squared_error) const {
    return nominal_ls && squared_error > T(1e-6) ? std::min(opt_.max_iterations, 5)
                                                 : opt_.max_iterations;
  }

  /// Step 2: q0 moved by pose correction, branch b throughout (solve_branch's path; solve
  /// takes corrected_lanes, the same lane by lane).
  Start corrected(const Mat3<T>& R_0T, const Vec3<T>& p_0T, const Vec6<T>& q0, bool q0_ls,
                  int branch) const {
    Vec6<T> q = q0;
    bool is_ls = q0_ls;
    Pose<T> X = fwdkin(exact_, q);
    T err = detail::pose_error(X, R_0T, p_0T).squaredNorm();
    for (int k = 0; k < opt_.corrections; ++k) {
      const Pose<T> N = fwdkin(nominal().kin(), q);
      const Mat3<T> C_R = N.R * X.R.transpose();
      const Vec3<T> C_p = N.p - C_R * X.p;
      const auto next = nominal().solve_branch(C_R * R_0T, C_R * p_0T + C_p, branch);
      const Pose<T> X_new = fwdkin(exact_, next.first);
      const T err_new = detail::pose_error(X_new, R_0T, p_0T).squaredNorm();
      if (!(err_new < err)) break;
      q = next.first, is_ls = next.second, X = X_new, err = err_new;
    }
    return {q, budget(is_ls, err)};
  }

  bool same_side(int branch, const Vec6<T>& q) const {
    const SingularMeasures<T>& a = side_[branch];
    const SingularMeasures<T> b = singular_measures(nominal().kin(), q);
    const auto side = [&](T x, T y) {
      return std::abs(y) < opt_.singular_band || (x > T(0)) == (y > T(0));
    };
    return side(a.wrist, b.wrist) && side(a.elbow, b.elbow) && side(a.shoulder, b.shoulder);
  }

  Kinematics<T> exact_;
  URStackSolver<T> nominal_;  // its scalar() for one branch at a time
  CalibratedOptions<T> opt_;
  std::array<SingularMeasures<T>, 8> side_;  // signs of branch b's measures
};

}  // namespace geoik
