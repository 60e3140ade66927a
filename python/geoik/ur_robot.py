"""URRobot, a UR-style arm: the structure check, IK (all 8, one branch, every 2pi variant within
the limits, nearest to a seed), Jacobian and singularities, configurations, paths, frames."""

import numpy as np

from . import _core
from . import _pose_input as pose_in
from . import _validate as v
from . import limits as lim
from .jacobian import jacobian, singular_measures
from .kinematics import Kinematics, fwdkin
from .metrics import wrapped
from .results import IKAll, IKChoice, IKSolution, IKSolutions

UR_TOL = 1e-9  # rad between axes, metres between axis lines (geoik::ur_tol_angle)
READY_POSE = np.deg2rad([0.0, -90.0, 90.0, -90.0, -90.0, 0.0])  # UR's usual "ready" pose


_new_tuple = tuple.__new__


class URRobot:
    """A UR-style arm (axes 2, 3, 4 parallel; 1-2 and 5-6 intersecting) with its IK solver.

    URRobot(kin) checks the structure (ValueError naming the failed condition) and slides the
    joint origins into UR form (p_12 = p_56 = 0, same forward kinematics); robot.kin is that
    normalised Kinematics. tol: rad between axes and metres between axis lines.
    limits: (6, 2) [lower, upper] per joint, rad (+-inf: continuous); default +-2pi. ik
    ignores them (its angles are in [-pi, pi]); ik_all and ik_closest honour them.
    """

    def __init__(self, kin, tol=UR_TOL, name=None, limits=None):
        if not isinstance(kin, Kinematics):
            raise TypeError(f"`kin` must be a geoik.Kinematics, got {type(kin).__name__}")
        self.kin = Kinematics(*_core.to_ur_form(kin.H, kin.P, kin.R_6T, tol, tol))
        self.name = name
        self.limits = lim.check(np.array([[-2 * np.pi, 2 * np.pi]] * 6) if limits is None
                                else limits)
        self._solver = _core.URSolver(self.kin.H, self.kin.P, self.kin.R_6T, v.ROTATION_TOL)
        self._ik_one = self._solver.ik_one

    def __repr__(self):
        return f"URRobot({self.name!r})" if self.name else f"URRobot({self.kin!r})"

    def fk(self, q):
        """Tool pose (R (..., 3, 3), p (..., 3)) for joint angles q (6,) or (..., 6), rad."""
        return fwdkin(self.kin, q)

    @staticmethod
    def from_dh(alpha, a, d, theta=None, name=None, limits=None):
        """From DH parameters, nominal or calibrated: URRobot when exactly UR-structured,
        CalibratedURRobot (analytic start, refinement on the exact model) when nearly."""
        from .calibrated import from_dh
        return from_dh(alpha, a, d, theta, name, limits)

    def with_tool(self, T_flange_tcp):
        """The same arm with a tool: fk and ik then use the TCP frame T_flange_tcp (4, 4),
        given in the current tool frame. Exact: the TCP becomes part of the kinematics (R_6T
        and p_6T), so the closed-form solver still applies."""
        T = pose_in.transform(T_flange_tcp, "T_flange_tcp")
        kin = self.kin
        P = kin.P.copy()
        P[:, 6] = kin.P[:, 6] + kin.R_6T @ T[:3, 3]
        return self._like(Kinematics(kin.H, P, kin.R_6T @ T[:3, :3]))

    def with_base(self, T_world_base):
        """The same arm placed in a world frame: fk and ik then use world coordinates, with
        T_world_base (4, 4) the arm's base in the world. Exact: axes and offsets are rotated
        (H' = R H, P' = R P, p_01' = R p_01 + t, R_6T' = R R_6T)."""
        T = pose_in.transform(T_world_base, "T_world_base")
        R_wb, t = T[:3, :3], T[:3, 3]
        kin = self.kin
        P = R_wb @ kin.P
        P[:, 0] += t
        return self._like(Kinematics(R_wb @ kin.H, P, R_wb @ kin.R_6T))

    def _like(self, kin):
        return URRobot(kin, name=self.name, limits=self.limits)

    def ik_path(self, R, p, q_start, tol=1e-6):
        """Joint trajectory along a stack of poses (a Cartesian path, e.g. geoik.paths.line)
        that keeps the configuration of q_start and never jumps by 2pi: geoik.paths.follow.
        Returns IKPath (q (N, 6), is_ls, branch, and the indices of singular, unreachable and
        branch-change events)."""
        from .paths import follow
        return follow(self, R, p, q_start, tol)

    def _toward_seed(self, pose, sol, seed, metric, weights):
        """sol with each wrist-singular exact solution replaced by the member of its family
        nearest the seed (geoik.wrist), in the metric of ik_closest, 2pi shifts included."""
        from .wrist import nearest_member
        singular = self.singularities(sol.q)["wrist"] & ~sol.is_ls
        if not singular.any():
            return sol
        pose_R, pose_p, _, _ = pose_in.poses(pose, "raise", False)
        Q = sol.q.reshape(-1, 8, 6).copy()
        flat_seed = seed.reshape(-1, 6)
        for i, b in zip(*np.nonzero(singular.reshape(-1, 8))):
            def distance(q, s=flat_seed[i]):
                return lim.nearest_distance(q, s, self.limits, metric, weights)[1]
            Q[i, b] = nearest_member(self.kin, pose_R[i], pose_p[i], Q[i, b], flat_seed[i],
                                     distance)
        return IKSolutions(Q.reshape(sol.q.shape), sol.is_ls)

    def jacobian(self, q):
        """Geometric Jacobian (..., 6, 6) at q: rows [v; w] of the tool point in the base frame
        (see geoik.jacobian.jacobian)."""
        return jacobian(self.kin, q)

    def manipulability(self, q):
        """Yoshikawa's measure sqrt(det(J J^T)) (...): 0 at a singularity. J mixes metres and
        radians, so compare it only between poses of one arm."""
        return np.abs(np.linalg.det(self.jacobian(q)))

    def min_singular_value(self, q):
        """Smallest singular value of J (...): how far q is from losing a direction of motion
        (the seed prints 5.7e-17 at q = 0)."""
        return np.linalg.svd(self.jacobian(q), compute_uv=False)[..., -1]

    def singularities(self, q, tol=1e-6):
        """Which singularity each q (..., 6) is at, within tol: {"wrist": axes 2, 3, 4, 6
        parallel (sin of their angle <= tol), "elbow": the forearm and upper arm aligned
        (sin <= tol), "shoulder": the wrist centre within tol metres of the plane of axes 1
        and 2}, each a (...) bool array. is_singular is their union. The default tol allows
        for IK answers at a fold, whose joints move as the square root of the pose's rounding
        (q3 = +-3e-8 at the seed's q = 0)."""
        q, leading = v.stacked(q, "q", (6,))
        wrist, elbow, shoulder = (np.abs(m) <= tol for m in singular_measures(self.kin, q))
        shape = lambda a: a.reshape(leading)
        return {"wrist": shape(wrist), "elbow": shape(elbow), "shoulder": shape(shoulder)}

    def is_singular(self, q, tol=1e-6):
        """(...) bool: q at a wrist, elbow or shoulder singularity (see singularities). For
        IK results: robot.is_singular(sol.q) flags each of the 8 solutions."""
        s = self.singularities(q, tol)
        return s["wrist"] | s["elbow"] | s["shoulder"]

    def configuration(self, q):
        """Names of the configuration of q (6,) or (..., 6): "shoulder front|back, elbow
        up|down, wrist down|up", by the signs of the three singular measures
        (geoik.jacobian.singular_measures), named after UR's ready pose
        (0, -90, 90, -90, -90, 0) deg, which is "shoulder front, elbow up, wrist down".
        Exactly at a singularity that part is "singular". A (...) array of str."""
        q, leading = v.stacked(q, "q", (6,))
        ready = [m[0] for m in singular_measures(self.kin, READY_POSE[None])]
        parts = []
        for m, r, (same, other), name in zip(singular_measures(self.kin, q), ready,
                                             (("down", "up"), ("up", "down"),
                                              ("front", "back")),
                                             ("wrist", "elbow", "shoulder")):
            word = np.where(np.sign(m) == np.sign(r), same, other)
            parts.append(np.where(m == 0, f"{name} singular", np.char.add(name + " ", word)))
        wrist, elbow, shoulder = parts
        out = np.char.add(np.char.add(np.char.add(shoulder, ", "), np.char.add(elbow, ", ")),
                          wrist)
        return out.reshape(leading) if leading else str(out[0])

    def branch_of(self, q):
        """The ik branch (4*b1 + 2*b5 + b3) whose solution of q's own pose is nearest q (each
        joint compared modulo 2pi): (...) int. Several branches coincide at a singular pose;
        the first is returned."""
        q, leading = v.stacked(q, "q", (6,))
        sol = self.ik(*self.fk(q))
        d = np.linalg.norm(wrapped(sol.q - q[:, None, :]), axis=-1)
        b = d.argmin(axis=-1)
        return b.reshape(leading) if leading else int(b[0])

    def ik(self, *pose, on_invalid="raise", project_rotation=False, threads=None,
           branch=None):
        """All 8 IK solutions of ik(R, p) or ik(T).

        R (3, 3) and p (3,) give q (8, 6) and is_ls (8,); stacks R (..., 3, 3), p (..., 3)
        give q (..., 8, 6), is_ls (..., 8); T is a (..., 4, 4) homogeneous transform. Poses
        are in the frames fk returns. Angles are wrapped to [-pi, pi]. Unreachable poses get
        least-squares solutions flagged in is_ls, not an error.

        on_invalid: "raise" (default) raises ValueError at the first pose with a non-finite
        entry or a matrix that is not a rotation within 1e-6; "nan" solves the others and
        fills the bad poses' rows with NaN (flagged is_ls; result.valid is False there).
        project_rotation: replace each R by its nearest rotation (in the Frobenius norm, by
        SVD) before the check, for matrices that drifted from orthonormality; a matrix with
        det <= 0 is still rejected.
        threads: threads for a stack (default: all cores); each gets at least 4096 poses, so
        small stacks run on one. The GIL is released while solving.
        branch: an int in [0, 8) solves that branch alone and returns IKSolution, q (..., 6)
        and is_ls (...): the same numbers as ik(...).q[..., branch, :], in less time.
        """
        # One valid float64 pose with the defaults: all in C++ (ik_one returns None for
        # anything it does not take, which then gets the checks and their messages).
        if (branch is None and threads is None and on_invalid == "raise" and
                not project_rotation and len(pose) == 2):
            fast = self._ik_one(pose[0], pose[1], -1)
            if fast is not None:
                return _new_tuple(IKSolutions, fast)  # IKSolutions(*fast), 100 ns sooner
        if on_invalid not in ("raise", "nan"):
            raise ValueError(f"`on_invalid` must be 'raise' or 'nan', got {on_invalid!r}")
        if threads is not None:
            threads = pose_in.threads(threads)
        b = -1 if branch is None else pose_in.branch(branch)
        if len(pose) == 2 and not project_rotation:
            fast = self._ik_one(pose[0], pose[1], b)
            if fast is not None:
                return _new_tuple(IKSolutions if b < 0 else IKSolution, fast)
        return _solve(self._solver, pose, on_invalid, project_rotation, threads, b)


    def ik_all(self, *pose, least_squares=False):
        """Every solution of one pose (R, p) or T within self.limits, each joint's 2pi
        variants included (up to 8 x 2^5 on a UR with the ROS limits), without enumerating
        what the limits exclude. Exact solutions only unless least_squares. Solutions that
        coincide (merged branches at a singular pose) are listed once. Returns IKAll."""
        sol = self._one_pose_ik(pose)
        keep = [b for b in range(8) if least_squares or not sol.is_ls[b]]
        return self._variants(sol.q[keep], sol.is_ls[keep], keep)

    def _one_pose_ik(self, pose):
        sol = self.ik(*pose)
        if sol.q.ndim != 2:
            raise ValueError("ik_all takes one pose; use ik_closest or ik for stacks")
        return sol

    def _variants(self, Q, is_ls, branch):
        """IKAll of solutions Q (M, 6) with their flags and branches: every 2pi variant
        within the limits, each listed once (limits.all_variants)."""
        return IKAll(*lim.all_variants(Q, is_ls, branch, self.limits))

    def ik_closest(self, *pose, q_seed, metric="l2", weights=None):
        """The solution within self.limits nearest q_seed, for one pose or a stack.

        Each joint of each of the 8 solutions takes its 2pi shift within the limits nearest
        the seed's joint (joint by joint, which minimises every metric below at once); the
        solution with the least distance then wins, exact ones before least-squares ones.
        metric: "l1" (sum of |dq|), "l2" (Euclidean), "linf" (the largest joint move);
        weights (6,) scale each joint's |dq| (default 1). q_seed is (6,) or one per pose.
        At the wrist singularity (q5 = 0 or pi), where a one-parameter family of solutions
        reaches the pose, each singular branch's member nearest the seed is searched for
        (geoik.wrist): the seed's own joints are found there when they reach the pose.
        Where no solution fits the limits: q NaN, branch -1, distance inf. Returns IKChoice.
        """
        weights = lim.check_weights(weights)
        sol = self.ik(*pose)
        seed = v.as_float_array(q_seed, "q_seed")
        leading = sol.q.shape[:-2]
        if seed.shape[-1:] != (6,) or seed.shape[:-1] not in ((), leading):
            raise ValueError(f"Expected `q_seed` to have shape (6,) or {leading + (6,)}, got "
                             f"{seed.shape}")
        v.check_finite(seed, "q_seed")
        seed = np.broadcast_to(seed, leading + (6,))
        sol = self._toward_seed(pose, sol, seed, metric, weights)
        shifted, d = lim.nearest_distance(sol.q, seed[..., None, :], self.limits, metric,
                                          weights)
        exact = np.where(sol.is_ls, np.inf, d)
        use_exact = np.isfinite(exact.min(axis=-1))
        best = np.where(use_exact, exact.argmin(axis=-1), d.argmin(axis=-1))
        pick = lambda a: np.take_along_axis(a, best[..., None], axis=-1)[..., 0]
        dist = pick(d)
        q = np.take_along_axis(shifted, best[..., None, None], axis=-2)[..., 0, :]
        found = np.isfinite(dist)
        return IKChoice(np.where(found[..., None], q, np.nan), (pick(sol.is_ls) & found) | ~found,
                        np.where(found, best, -1), dist)


def _solve(solver, pose, on_invalid="raise", project_rotation=False, threads=None, branch=-1):
    R, p, leading, valid = pose_in.poses(pose, on_invalid, project_rotation)
    Q, is_ls = solver.ik(R, p, valid, pose_in.threads(threads), branch)
    if branch >= 0:
        return IKSolution(Q.reshape(leading + (6,)), is_ls.reshape(leading))
    return IKSolutions(Q.reshape(leading + (8, 6)), is_ls.reshape(leading + (8,)))


def ur_ik(kin, R, p, on_invalid="raise", project_rotation=False, threads=None):
    """All 8 IK solutions for kinematics already in UR form (h2 = h3 = h4, p_12 = p_56 = 0).

    Same shapes, layout and options as URRobot.ik; use URRobot(kin) for kinematics in any
    other form.
    """
    if not _core.is_ur_form(kin.H, kin.P, kin.R_6T, UR_TOL, UR_TOL):
        raise ValueError("`kin` is not in UR form (h2 = h3 = h4, p_12 = p_56 = 0, axes 1-2 and "
                         "5-6 not parallel); use geoik.URRobot(kin), which converts it")
    solver = _core.URSolver(kin.H, kin.P, kin.R_6T, v.ROTATION_TOL)
    return _solve(solver, (R, p), on_invalid, project_rotation, threads)


__all__ = ["URRobot", "ur_ik"]
