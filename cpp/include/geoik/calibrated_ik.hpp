/// IK of a calibrated arm: nearly, not exactly, UR-structured (axes 2, 3, 4 off parallel by
/// tenths of a degree, offsets off by millimetres). Each of the 8 branches of the nearest UR
/// model's analytic solution is carried over to the exact model, then refined on it.
#pragma once

#include <array>
#include <utility>

#include "geoik/nearest_ur.hpp"
#include "geoik/refine.hpp"
#include "geoik/singular.hpp"
#include "geoik/ur_ik.hpp"

namespace geoik {

template <typename T> struct CalibratedOptions {
  T tol_p = refine_tol<T>();  // m, on the exact model
  T tol_R = refine_tol<T>();  // rad
  int max_iterations = 50;    // Levenberg-Marquardt evaluations per branch
  int corrections = 2;        // pose-correction steps of the nominal solver before refining
  T singular_band = T(0.01);  // within this of a singularity a branch's side is not checked
  T same_tol = T(1e-7);       // rad: refined solutions closer than this are one solution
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
///    that a fold merged start fold_nudge apart, so that roots on both sides are found;
/// 4. the branch check: each singular measure of the result (on the nominal model) has the
///    sign that branch b's solutions have, unless it lies within singular_band of zero, where
///    the exact and nominal models' singularities differ and the sides are not defined;
/// 5. two branches that reached one solution: the one that moved less keeps it.
/// For paths and seeds, refine.hpp also refines from any start (a previous solution).
/// A solution that fails 3, 4 or 5 is flagged is_ls (its figures say why). Near singularities
/// the exact model may have solutions no nominal branch leads to (a general 6R has up to 16);
/// those are not searched for. No heap allocation.
template <typename T> class CalibratedURSolver {
 public:
  CalibratedURSolver(const Kinematics<T>& exact, const Kinematics<T>& nominal,
                     const CalibratedOptions<T>& options = {})
      : exact_(exact), nominal_(nominal), opt_(options) {
    // The sides of each branch: fixed by the order in which the solver returns each
    // subproblem's two roots, so one regular pose tells them (tests/cpp checks this on
    // random poses).
    Vec6<T> q_regular;
    q_regular << T(0.3), T(-1.0), T(1.0), T(-0.5), T(1.0), T(0.2);
    const Pose<T> X = fwdkin(nominal, q_regular);
    const SolutionSet<Vec6<T>, 8> Q = nominal_.solve(X.R, X.p);
    for (int b = 0; b < 8; ++b) side_[b] = singular_measures(nominal, Q[b]);
  }
  explicit CalibratedURSolver(const Kinematics<T>& exact, const CalibratedOptions<T>& options = {})
      : CalibratedURSolver(exact, nearest_ur_model(exact), options) {}

  const Kinematics<T>& exact() const { return exact_; }
  const URSolver<T>& nominal() const { return nominal_; }
  const CalibratedOptions<T>& options() const { return opt_; }

  CalibratedSolutions<T> solve(const Mat3<T>& R_0T, const Vec3<T>& p_0T) const {
    const SolutionSet<Vec6<T>, 8> first = nominal_.solve(R_0T, p_0T);
    std::array<Start, 8> start;
    for (int b = 0; b < 8; ++b) start[b] = corrected(R_0T, p_0T, first[b], first.is_ls[b], b);
    // Twins: where a subproblem kept one root for two branches b and b ^ bit (at its fold:
    // q1 at the shoulder singularity, q5 at the wrist's, q3 at the elbow's) and the
    // corrections did not part them, they start at one q, while the exact model may have a
    // root on either side. Their starts are moved fold_nudge apart along that joint; which
    // result belongs to which branch is settled by the sides below.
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
    for (int b = 0; b < 8; ++b) {
      out.sol[b] = refine(exact_, R_0T, p_0T, start[b].q, opt_.tol_p, opt_.tol_R,
                          start[b].max_iterations);
      ok[b] = out.sol[b].converged && same_side(b, out.sol[b].q);
    }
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
    const auto first = nominal_.solve_branch(R_0T, p_0T, branch);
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

  /// A start for step 3: where the nominal solver had only a least-squares answer and the
  /// exact model misses by more than 1e-3 (m + rad), the branch is out of reach by more than
  /// a refinement could close: a few iterations polish the least-squares answer.
  struct Start {
    Vec6<T> q;
    int max_iterations;
  };

  /// Step 2: q0 moved by pose correction, branch b throughout.
  Start corrected(const Mat3<T>& R_0T, const Vec3<T>& p_0T, const Vec6<T>& q0, bool q0_ls,
                  int branch) const {
    Vec6<T> q = q0;
    bool is_ls = q0_ls;
    Pose<T> X = fwdkin(exact_, q);
    T err = detail::pose_error(X, R_0T, p_0T).squaredNorm();
    for (int k = 0; k < opt_.corrections; ++k) {
      const Pose<T> N = fwdkin(nominal_.kin(), q);
      const Mat3<T> C_R = N.R * X.R.transpose();
      const Vec3<T> C_p = N.p - C_R * X.p;
      const auto next = nominal_.solve_branch(C_R * R_0T, C_R * p_0T + C_p, branch);
      const Pose<T> X_new = fwdkin(exact_, next.first);
      const T err_new = detail::pose_error(X_new, R_0T, p_0T).squaredNorm();
      if (!(err_new < err)) break;
      q = next.first, is_ls = next.second, X = X_new, err = err_new;
    }
    const bool out_of_reach = is_ls && err > T(1e-6);
    return {q, out_of_reach ? std::min(opt_.max_iterations, 5) : opt_.max_iterations};
  }

  bool same_side(int branch, const Vec6<T>& q) const {
    const SingularMeasures<T>& a = side_[branch];
    const SingularMeasures<T> b = singular_measures(nominal_.kin(), q);
    const auto side = [&](T x, T y) {
      return std::abs(y) < opt_.singular_band || (x > T(0)) == (y > T(0));
    };
    return side(a.wrist, b.wrist) && side(a.elbow, b.elbow) && side(a.shoulder, b.shoulder);
  }

  Kinematics<T> exact_;
  URSolver<T> nominal_;
  CalibratedOptions<T> opt_;
  std::array<SingularMeasures<T>, 8> side_;  // signs of branch b's measures
};

}  // namespace geoik
