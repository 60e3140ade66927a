"""Robot: one class for every arm. It classifies the arm's kinematics (geoik.classify), takes
the solver of its family from the C++ registry (exact: the closed form; near: the nearest
model's closed form carried to the exact model and refined), and offers every IK method on
top: one pose or stacks, one branch, every 2pi variant within the limits, nearest to a
seed, paths, frames, the Jacobian and singularities."""

from typing import NamedTuple

import numpy as np

from . import _core
from . import _pose_input as pose_in
from . import _validate as v
from . import general_6r_solver
from . import near_complete
from . import limits as lim
from . import paths
from . import spherical_family
from . import three_parallel_family
from . import ur_family
from .families import GENERAL_6R, classify
from .jacobian import jacobian
from .kinematics import Kinematics, dh_to_kin, fwdkin
from .metrics import wrapped
from .results import IKAll, IKChoice, IKSolution, IKSolutions
from .seven_dof import SevenDofRobot, lock_classify
from .urdf import load_chain

REFINE_TOL = 1e-12      # near-family answers: rad, and position relative to the arm's size
MAX_ITERATIONS = 50     # Levenberg-Marquardt evaluations per branch
CORRECTIONS = 3         # pose-correction steps of the nominal solver before refining
SINGULAR_BAND = 0.01    # within this of a singularity a branch's side is not checked
SAME_TOL = 1e-7         # rad: refined solutions closer than this are one solution
FOLD_NUDGE = 0.04       # rad between the starts of two branches that a fold merged

# The Python side of a family, where it has one: measures, names, seed searches.
_HOOKS = {"ur": ur_family,
          "spherical_two_parallel": spherical_family.Hooks("spherical_two_parallel"),
          "spherical_two_intersecting": spherical_family.Hooks("spherical_two_intersecting"),
          "three_parallel": three_parallel_family,
          "spherical": spherical_family.PositionHooks("spherical")}
_new_tuple = tuple.__new__
_UNIT_WEIGHTS = np.ones(6)


class IKRefined(NamedTuple):
    """A near-family arm's solutions with the figures of each refinement: q (..., M, 6);
    is_ls (..., M): not converged, left its branch, or another branch's double;
    position_error (m) and orientation_error (rad) on the exact model, Levenberg-Marquardt
    iterations, converged, each (..., M). With branch=b the M axis is dropped."""
    q: np.ndarray
    is_ls: np.ndarray
    position_error: np.ndarray
    orientation_error: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray


class Robot:
    """A robot arm with its IK solver, for any kinematics a registered family covers.

    Robot(kin) classifies kin (geoik.classify): exactly in a family, the family's closed form
    solves it; nearly in one (a calibrated arm, a URDF with rounded angles), the nearest
    exactly structured model's closed form gives each branch's start, carried to kin by pose
    correction and refined by Levenberg-Marquardt to REFINE_TOL (geoik::NearFamilySolver),
    and the exact solutions no branch leads to (next to the wrist singularity) are added
    after the branches by the general 6R method (geoik.near_complete: 16 rows);
    a 6R arm in none (the FANUC CRX, a Kinova JACO 2, any chain) is solved by the general 6R
    method (family GENERAL_6R, geoik.general_6r_ik: every solution, up to 16 rows, sorted;
    about 70 us a pose in C++; docs/general_6r.md).
    robot.kin: the arm's kinematics, what fk computes (for an exact arm its joint origins are
    slid along their axes into the family's form, which changes nothing else);
    robot.nominal: the exactly structured model the closed form solves (kin itself for an
    exact arm); robot.family: the Family; robot.exact: True for an exact arm.
    limits: (dof, 2) [lower, upper] per joint, rad (an infinite bound: unbounded that way);
    default +-2pi. ik
    ignores them (its angles are in [-pi, pi]); ik_all and ik_closest honour them.
    """

    _classify = staticmethod(classify)  # the family chosen for kin (a subclass may narrow it)

    def __new__(cls, kin=None, *args, **kwargs):
        # A 7-joint arm is a Robot7 (seven_dof.SevenDofRobot's methods on this class).
        if cls is Robot and isinstance(kin, Kinematics) and kin.dof == 7:
            return object.__new__(Robot7)
        return object.__new__(cls)

    def __init__(self, kin, limits=None, name=None):
        if not isinstance(kin, Kinematics):
            raise TypeError(f"`kin` must be a geoik.Kinematics, got {type(kin).__name__}")
        found = self._classify(kin)
        general = found.family is None  # no family fits: the general 6R method, exactly
        if general and kin.dof != 6:
            raise ValueError(f"no solver family covers {kin.dof}-joint arms yet")
        self.family = GENERAL_6R if general else found.family
        self.exact = general or found.exact
        self.classification = found
        self.name = name
        self._hooks = _HOOKS.get(self.family.name)
        f = self.family.name
        if general:
            self.kin = self.nominal = kin
            self._solver = general_6r_solver.RobotSolver(kin)
        elif self.exact:
            H, P, R_6T, sign = _core.form(f, kin.H, kin.P, kin.R_6T)
            self.kin = Kinematics(H * sign, P, R_6T)  # the form's origins, kin's joint senses
            self.nominal = self.kin
            self._solver = _core.exact_solver(f, *self._arrays(self.kin), v.ROTATION_TOL)
        else:
            self.kin = kin
            self.nominal = Kinematics(*_core.nearest(f, kin.H, kin.P, kin.R_6T))
            near = _core.near_solver(f, *self._arrays(kin), *self._arrays(self.nominal),
                                     v.ROTATION_TOL, REFINE_TOL, REFINE_TOL, MAX_ITERATIONS,
                                     CORRECTIONS, SINGULAR_BAND, SAME_TOL, FOLD_NUDGE)
            hooks, nominal = self._hooks, self.nominal
            wrist = None if hooks is None else (lambda q: hooks.measures(nominal, q)[0])
            gap = next(f.gap for f in found.fits if f.family == self.family)
            self._solver = near_complete.NearRobotSolver(near, kin, self.family.max_solutions,
                                                         wrist, gap)
        self._ik_one = self._solver.ik_one
        # robot.ik(R, p): straight to C++ where the solver has a one-pose call, else ik below
        self.ik = self._solver.fast_ik(self, IKSolutions)
        self._size = float(_core.arm_size(self.kin.H, self.kin.P))
        self.limits = lim.check(np.array([[-2 * np.pi, 2 * np.pi]] * kin.dof) if limits is None
                                else limits, dof=kin.dof)

    @staticmethod
    def _arrays(kin):
        return kin.H, kin.P, kin.R_6T

    @property
    def dof(self):
        return self.kin.dof

    @property
    def size(self):
        """The arm's size (m): its link lengths added up, joint origins compacted
        (geoik::arm_size). Every length tolerance is relative to it."""
        return self._size

    @property
    def max_solutions(self):
        """Rows of ik's answer per pose: the family's largest number of solutions on an arm
        its closed form solves exactly; 16 on a near-family arm (its branches, then the exact
        solutions no branch holds: geoik.near_complete) and on a general 6R."""
        return self.family.max_solutions if self.exact else near_complete.ROWS

    def __repr__(self):
        state = "exact" if self.exact else "near"
        what = repr(self.name) if self.name else f"{self.dof} joints"
        return f"Robot({what}, family={self.family.name!r} ({state}))"

    def __reduce__(self):  # pickles by its kinematics, limits and name
        return Robot, (self.kin, self.limits, self.name)

    @staticmethod
    def from_urdf(source, base_link=None, tip_link=None, name=None):
        """The arm of a URDF (a path, or the XML as a string): the serial chain from
        base_link to tip_link (defaults: the root, and the single leaf or tool0; see
        geoik.urdf), its joint limits read, classified and solved (a 6R chain no family fits
        by the general 6R method). Xacro files must be expanded with xacro first; prismatic
        joints, mimic joints and chains of other than 6 or 7 joints are refused with a
        ValueError naming what is wrong."""
        chain = load_chain(source, base_link, tip_link)
        n = chain.H.shape[1]
        if n not in (6, 7):
            raise ValueError(f"the chain from {chain.base_link!r} to {chain.tip_link!r} has {n} "
                             "revolute joints; geoik solves 6- and 7-joint arms")
        return Robot(Kinematics(chain.H, chain.P, chain.R_nT), limits=chain.limits,
                     name=name or chain.name)

    @staticmethod
    def from_dh(alpha, a, d, theta=None, name=None, limits=None):
        """From classic DH parameters (Rz(theta + q) Tz(d) Tx(a) Rx(alpha) per link), nominal
        or calibrated (as the UR controller reports them), in any length unit."""
        return Robot(dh_to_kin(alpha, a, d, theta), limits=limits, name=name)

    # Kinematics ---------------------------------------------------------------------------

    def fk(self, q):
        """Tool pose (R (..., 3, 3), p (..., 3)) for joint angles q (dof,) or (..., dof)."""
        return fwdkin(self.kin, q)

    def jacobian(self, q):
        """Geometric Jacobian (..., 6, 6) at q: rows [v; w] of the tool point in the base frame
        (see geoik.jacobian.jacobian)."""
        return jacobian(self.kin, q)

    def manipulability(self, q):
        """Yoshikawa's measure sqrt(det(J J^T)) (...): 0 at a singularity. J mixes metres and
        radians, so compare it only between poses of one arm."""
        J = self.jacobian(q)
        if self.dof == 6:  # |det J|, the same measure, without forming J J^T
            return np.abs(np.linalg.det(J))
        return np.sqrt(np.maximum(np.linalg.det(J @ np.swapaxes(J, -1, -2)), 0.0))

    def min_singular_value(self, q):
        """Smallest singular value of J (...): how far q is from losing a direction of motion."""
        return np.linalg.svd(self.jacobian(q), compute_uv=False)[..., -1]

    def with_tool(self, T_flange_tcp):
        """The same arm with a tool: fk and ik then use the TCP frame T_flange_tcp (4, 4),
        given in the current tool frame. Exact: the TCP becomes part of the kinematics (R_6T
        and p_6T), so the same solver still applies."""
        T = pose_in.transform(T_flange_tcp, "T_flange_tcp")
        kin = self.kin
        P = kin.P.copy()
        P[:, -1] = kin.P[:, -1] + kin.R_6T @ T[:3, 3]
        return Robot(Kinematics(kin.H, P, kin.R_6T @ T[:3, :3]), self.limits, self.name)

    def with_base(self, T_world_base):
        """The same arm placed in a world frame: fk and ik then use world coordinates, with
        T_world_base (4, 4) the arm's base in the world. Exact: axes and offsets are rotated
        (H' = R H, P' = R P, p_01' = R p_01 + t, R_6T' = R R_6T)."""
        T = pose_in.transform(T_world_base, "T_world_base")
        R_wb, t = T[:3, :3], T[:3, 3]
        kin = self.kin
        P = R_wb @ kin.P
        P[:, 0] += t
        return Robot(Kinematics(R_wb @ kin.H, P, R_wb @ kin.R_6T), self.limits, self.name)

    # IK -----------------------------------------------------------------------------------

    def ik(self, *pose, on_invalid="raise", project_rotation=False, threads=None,
           branch=None, psi=None, sew=None, locked=None):
        """Every IK solution of ik(R, p) or ik(T).

        R (3, 3) and p (3,) give q (M, dof) and is_ls (M,), M = robot.max_solutions (8 on a
        UR-style arm, every branch always filled; 16 on an arm the general 6R method solves,
        its solutions sorted, then NaN rows, flagged; 16 on a near-family arm, its family's
        branches always filled, then the exact solutions no branch holds, then NaN rows,
        flagged: geoik.near_complete); stacks R (..., 3, 3), p (..., 3) give
        q (..., M, dof), is_ls (..., M); T is a (..., 4, 4) homogeneous transform. Poses are
        in the frames fk returns. Angles are wrapped to [-pi, pi]. Unreachable poses get
        least-squares solutions flagged in is_ls, not an error; a row that holds no
        solution is NaN, flagged.

        on_invalid: "raise" (default) raises ValueError at the first pose with a non-finite
        entry or a matrix that is not a rotation within 1e-6; "nan" solves the others and
        fills the bad poses' rows with NaN (flagged; result.valid is False there).
        project_rotation: replace each R by its nearest rotation (in the Frobenius norm, by
        SVD) before the check, for matrices that drifted from orthonormality; a matrix with
        det <= 0 is still rejected.
        threads: threads for a stack (default: all cores); each gets at least 4096 poses, so
        small stacks run on one. The GIL is released while solving. Every pose's answer is
        the same bits whatever the stack around it and the thread count.
        branch: an int in [0, M) solves that branch alone and returns IKSolution, q (..., dof)
        and is_ls (...): the same numbers as ik(...).q[..., branch, :], in less time.
        psi, sew, locked: the redundancy of a 7-joint arm (seven_dof.SevenDofRobot.ik); a
        6-joint arm refuses them with a ValueError.
        """
        if psi is not None or sew is not None or locked is not None:
            raise ValueError("psi=, sew= and locked= are for 7-joint arms; this arm has 6 joints "
                             "and no redundancy: call ik(R, p)")
        # robot.ik is the builtin of bindings/fast_ik.hpp (set in __init__): one valid float64
        # pose with no options is solved there, and everything else comes here.
        if on_invalid not in ("raise", "nan"):
            raise ValueError(f"`on_invalid` must be 'raise' or 'nan', got {on_invalid!r}")
        if threads is not None:
            threads = pose_in.threads(threads)
        b = -1 if branch is None else pose_in.branch(branch, self.max_solutions)
        if len(pose) == 2 and not project_rotation:
            fast = self._ik_one(pose[0], pose[1], b)
            if fast is not None:
                return _new_tuple(IKSolutions if b < 0 else IKSolution, fast)
        R, p, leading, valid = pose_in.poses(pose, on_invalid, project_rotation)
        Q, is_ls = self._solver.ik(R, p, valid, pose_in.threads(threads), b)
        if b >= 0:
            return IKSolution(Q.reshape(leading + (self.dof,)), is_ls.reshape(leading))
        M = self.max_solutions
        return IKSolutions(Q.reshape(leading + (M, self.dof)), is_ls.reshape(leading + (M,)))

    _ik_checked = ik  # what the instance's builtin ik hands everything it does not take

    def ik_refined(self, *pose, on_invalid="raise", project_rotation=False, threads=None,
                   branch=None):
        """A near-family arm's branches with the figures of each refinement (IKRefined): the
        family's max_solutions rows, ik's first (without the solutions it adds after them).
        Poses and options as for ik. An exact arm is not refined: ValueError."""
        if self.exact:
            raise ValueError("ik_refined is for near-family arms; this arm is solved exactly "
                             "by its closed form (use ik)")
        R, p, leading, valid = pose_in.poses(pose, on_invalid, project_rotation)
        M = self.family.max_solutions
        b = -1 if branch is None else pose_in.branch(branch, M)
        out = self._solver.ik_refined(R, p, valid, pose_in.threads(threads), b)
        shape = leading + (() if b >= 0 else (M,))
        return IKRefined(out[0].reshape(shape + (6,)), *(a.reshape(shape) for a in out[1:]))

    def refine_from(self, R, p, q_start):
        """Levenberg-Marquardt on robot.kin from q_start (..., 6), one start per pose of
        R (..., 3, 3), p (..., 3): the exact solution nearest a seed or a previous joint
        vector. Returns (q, converged), q wrapped to [-pi, pi]; no branch check."""
        R, p, leading, _ = pose_in.poses((R, p), "raise", False)
        q_start = v.as_float_array(q_start, "q_start")
        if q_start.shape not in ((6,), leading + (6,)):
            wanted = "(6,)" + (f" or {leading + (6,)}" if leading else "")
            raise ValueError(f"Expected `q_start` to have shape {wanted}, got {q_start.shape}")
        v.check_finite(q_start, "q_start")
        q, conv = self._refine(R, p, np.broadcast_to(q_start, leading + (6,)).reshape(-1, 6))
        return q.reshape(leading + (6,)), conv.reshape(leading)

    def _refine(self, R, p, Q):
        """refine_from for poses R (N, 3, 3), p (N, 3) already checked, starts Q (N, 6)."""
        k = self.kin
        Q = np.ascontiguousarray(Q, dtype=float).reshape(-1, 1, 6)
        q, conv = _core.refine(k.H, k.P, k.R_6T, R, p, Q, REFINE_TOL * self.size, REFINE_TOL,
                               MAX_ITERATIONS)[:2]
        return q.reshape(-1, 6), conv.reshape(-1)

    def _one_pose_ik(self, pose):
        sol = self.ik(*pose)
        if sol.q.ndim != 2:
            raise ValueError("ik_all takes one pose; use ik_closest or ik for stacks")
        return sol

    def ik_all(self, *pose, least_squares=False):
        """Every solution of one pose (R, p) or T within self.limits, each joint's 2pi
        variants included (up to 8 x 2^5 on a UR with the ROS limits; a joint with an
        infinite bound contributes one value, and more than limits.MAX_VARIANTS rows is a
        ValueError), without enumerating what the limits exclude. Exact solutions only unless
        least_squares. Solutions that coincide (merged branches at a singular pose) are listed
        once. On a near-family arm the exact solutions that exist only next to the wrist
        singularity are searched for too (arm_measures.near_starts: each nominal wrist family
        started at 16 points and refined): a general 6R has up to 16. Returns IKAll."""
        sol = self._one_pose_ik(pose)
        rows = ~np.isnan(sol.q[:, 0])
        keep = [b for b in range(len(sol.q)) if rows[b] and (least_squares or not sol.is_ls[b])]
        Q, flags, branches = sol.q[keep], sol.is_ls[keep], keep
        if not self.exact and self._hooks is not None:
            starts, labels = self._hooks.near_starts(self, sol.q)
            if len(starts):
                R, p, _, _ = pose_in.poses(pose, "raise", False)
                q_r, conv = self._refine(np.repeat(R, len(starts), axis=0),
                                         np.repeat(p, len(starts), axis=0), starts)
                known = [q for q, ls in zip(sol.q, sol.is_ls) if not ls]
                new = self._hooks.distinct(q_r[conv], known, SAME_TOL)
                label = np.array(labels)[conv]
                Q = np.concatenate([Q, q_r[conv][new]])
                flags = np.concatenate([flags, np.zeros(len(new), bool)])
                branches = list(branches) + list(label[new])
        return IKAll(*lim.all_variants(Q, flags, branches, self.limits))

    def ik_closest(self, *pose, q_seed, metric="l2", weights=None):
        """The solution within self.limits nearest q_seed, for one pose or a stack.

        Each joint of each solution takes its 2pi shift within the limits nearest the seed's
        joint (joint by joint, which minimises every metric below at once); the solution
        with the least distance then wins, exact ones before least-squares ones.
        metric: "l1" (sum of |dq|), "l2" (Euclidean), "linf" (the largest joint move);
        weights (dof,) scale each joint's |dq| (default 1). q_seed is (dof,) or one per pose.
        Where a family of solutions reaches the pose (a UR arm's wrist singularity, q5 = 0),
        the member nearest the seed is searched for; on a near-family arm the seed itself is
        refined on the exact model, and its solution wins where it is nearer. So the seed's
        own joints are found whenever they reach the pose.
        Where no solution fits the limits: q NaN, branch -1, distance inf. Returns IKChoice.
        """
        dof = self.dof
        weights = lim.check_weights(weights, dof)
        lim.check_metric(metric)
        sol = self.ik(*pose)
        seed = v.as_float_array(q_seed, "q_seed")
        leading = sol.q.shape[:-2]
        if seed.shape[-1:] != (dof,) or seed.shape[:-1] not in ((), leading):
            wanted = f"({dof},)" + (f" or {leading + (dof,)}" if leading else "")
            raise ValueError(f"Expected `q_seed` to have shape {wanted}, got {seed.shape}")
        v.check_finite(seed, "q_seed")
        if leading:
            seed = np.broadcast_to(seed, leading + (dof,))
        Q = self._toward_seed(pose, sol, seed, metric, weights)
        M = self.max_solutions  # the choice itself in C++ (geoik::closest)
        q, is_ls, branch, dist = _core.closest(
            np.ascontiguousarray(Q.q).reshape(-1, M, 6), np.ascontiguousarray(Q.is_ls).reshape(-1, M),
            np.ascontiguousarray(seed).reshape(-1, 6), self.limits, metric,
            _UNIT_WEIGHTS if weights is None else weights)
        return IKChoice(q.reshape(leading + (6,)), is_ls.reshape(leading),
                        branch.reshape(leading), dist.reshape(leading))

    def _toward_seed(self, pose, sol, seed, metric, weights):
        """sol with the solutions nearest the seed that ik's branches do not give: on an exact
        arm each wrist-singular member nearest the seed (the family's toward_seed); on a near
        arm the seed refined on the exact model, where it converges and is nearer the seed
        than the solution it coincides with."""
        M, dof = self.max_solutions, self.dof
        Q = sol.q.reshape(-1, M, dof)
        flags = sol.is_ls.reshape(-1, M)
        flat_seed = seed.reshape(-1, dof)
        poses = lambda: pose_in.poses(pose, "raise", False)[:2]  # checked already by ik
        cost = lambda q, s: lim.nearest_distance(q, s, self.limits, metric, weights)[1]
        if self.exact:
            if self._hooks is None:
                return sol
            Q = self._hooks.toward_seed(self, poses, Q, flags, flat_seed,
                                      lambda q, i: cost(q, flat_seed[i]))
            return IKSolutions(Q.reshape(sol.q.shape), sol.is_ls)
        R, p = poses()
        q_s, conv = self._refine(R, p, flat_seed)
        Q, flags = Q.copy(), flags.copy()
        slot = np.nan_to_num(np.abs(wrapped(Q - q_s[:, None])).max(-1), nan=np.inf).argmin(-1)
        rows = np.arange(len(Q))
        better = conv & (cost(q_s[:, None], flat_seed[:, None])[:, 0] <
                         np.where(flags[rows, slot], np.inf,
                                  cost(Q, flat_seed[:, None])[rows, slot]))
        Q[rows[better], slot[better]] = q_s[better]
        flags[rows[better], slot[better]] = False
        return IKSolutions(Q.reshape(sol.q.shape), flags.reshape(sol.is_ls.shape))

    def ik_path(self, R, p, q_start, tol=1e-6):
        """Joint trajectory along a stack of poses (a Cartesian path, e.g. geoik.paths.line)
        that keeps the configuration of q_start and never jumps by 2pi: geoik.paths.follow.
        Returns IKPath (q (N, 6), is_ls, branch, and the indices of singular, unreachable and
        branch-change events)."""
        return paths.follow(self, R, p, q_start, tol)

    # Singularities and configurations (the family's measures) ------------------------------

    def _family_hooks(self, what):
        if self._hooks is None:
            raise ValueError(f"{what} is not defined for the {self.family.name!r} family")
        return self._hooks

    def singular_measures(self, q):
        """The family's signed singular measures of q (..., dof) on robot.nominal, each (...):
        (wrist, elbow, shoulder) for the UR and spherical-wrist families, zero at that
        singularity and changing sign across it (geoik::arm_measures); (wrist, elbow, fold)
        for three_parallel, the fold (two Subproblem 6 roots meeting) in the shoulder's place
        and reported as "shoulder" by singularities; () for a family that defines none."""
        q, leading = v.stacked(q, "q", (self.dof,))
        if self._hooks is None:
            return ()
        hooks = self._hooks
        return tuple(m.reshape(leading) for m in hooks.measures(self.nominal, q))

    def singularities(self, q, tol=1e-6):
        """Which singularity each q (..., 6) is at, within tol: {"wrist": axis 6 lined up with
        axis 4 (axes 2, 3, 4 on a UR arm; sin of their angle <= tol), "elbow": the forearm
        and upper arm aligned
        (sin <= tol), "shoulder": the wrist centre within tol metres of the plane of axes 1
        and 2}, each a (...) bool array. The default tol allows for IK answers at a fold,
        whose joints move as the square root of the pose's rounding."""
        self._family_hooks("singularities")
        wrist, elbow, shoulder = (np.abs(m) <= tol for m in self.singular_measures(q))
        return {"wrist": wrist, "elbow": elbow, "shoulder": shoulder}

    def is_singular(self, q, tol=1e-6):
        """(...) bool: q at a wrist, elbow or shoulder singularity (see singularities)."""
        s = self.singularities(q, tol)
        return s["wrist"] | s["elbow"] | s["shoulder"]

    def configuration(self, q):
        """Names of the configuration of q (6,) or (..., 6), by the signs of the singular
        measures: on a UR arm "shoulder front|back, elbow up|down, wrist down|up", named after
        UR's ready pose (0, -90, 90, -90, -90, 0) deg ("shoulder front, elbow up, wrist
        down"); on a spherical-wrist arm "shoulder front|back, elbow up|down, wrist no
        flip|flip" (spherical_family.reference_signs says which side is which); on a
        three_parallel arm within near_gap of the UR family (a UR with millimetre offsets)
        the UR's names, and ValueError on one farther away, whose Subproblem 6 roots have no
        named sides (three_parallel_family). Exactly at a singularity that part is
        "singular". A (...) array of str."""
        hooks = self._family_hooks("configuration")
        q, leading = v.stacked(q, "q", (self.dof,))
        out = hooks.configuration(self.nominal, q)
        return out.reshape(leading) if leading else str(out[0])

    def branch_of(self, q):
        """The ik branch whose solution of q's own pose is nearest q (each joint compared
        modulo 2pi): (...) int. Several branches coincide at a singular pose; the first is
        returned."""
        q, leading = v.stacked(q, "q", (self.dof,))
        sol = self.ik(*self.fk(q))
        d = np.linalg.norm(wrapped(sol.q - q[:, None, :]), axis=-1)
        b = np.nanargmin(np.where(np.isnan(d), np.inf, d), axis=-1)
        return b.reshape(leading) if leading else int(b[0])


class LockedArm(Robot):
    """The 6R arm a 7R arm's held joint leaves (seven_dof's locked=): a Robot whose near
    family counts only within seven_dof.LOCK_NEAR_GAP (seven_dof.lock_classify)."""
    _classify = staticmethod(lock_classify)


def ur_ik(kin, R, p, on_invalid="raise", project_rotation=False, threads=None):
    """All 8 IK solutions for kinematics already in UR form (h2 = h3 = h4, p_12 = p_56 = 0).

    Same shapes, layout and options as Robot.ik; use geoik.Robot(kin) for kinematics in any
    other form.
    """
    if not isinstance(kin, Kinematics):
        raise TypeError(f"`kin` must be a geoik.Kinematics, got {type(kin).__name__}")
    try:
        H, P, _, sign = _core.form("ur", kin.H, kin.P, kin.R_6T)
    except ValueError as e:
        raise ValueError(f"`kin` is not in UR form: {e}; use geoik.Robot(kin)") from None
    if not (np.array_equal(P, kin.P) and (sign > 0).all()):
        raise ValueError("`kin` is not in UR form (h2 = h3 = h4, p_12 = p_56 = 0); use "
                         "geoik.Robot(kin), which converts it")
    return Robot(kin).ik(R, p, on_invalid=on_invalid, project_rotation=project_rotation,
                         threads=threads)


class Robot7(SevenDofRobot, Robot):
    """geoik.Robot for 7 joints: Robot(kin) with kin.dof == 7 returns one. Its IK methods
    take the redundancy (psi, the SEW angle, or a locked joint): see seven_dof.SevenDofRobot.
    sew: the default SEW kind, "stereographic" or "conventional"; sew_r, sew_t: its reference
    vectors (defaults seven_dof.DEFAULT_R, DEFAULT_T; docs/seven_dof.md)."""

    def __init__(self, kin, limits=None, name=None, sew="stereographic", sew_r=None, sew_t=None):
        if not isinstance(kin, Kinematics):
            raise TypeError(f"`kin` must be a geoik.Kinematics, got {type(kin).__name__}")
        self._init_seven(kin, limits, name, sew, sew_r, sew_t)

    def __repr__(self):
        what = repr(self.name) if self.name else "7 joints"
        fam = f"family={self.family.name!r} (exact)" if self.family else \
            f"psi by a search over q[{self.end_lock.joint}]" if self.psi_method == "search" \
            else "locked= only"
        return f"Robot({what}, {fam})"

    def __reduce__(self):
        return Robot7, (self.kin, self.limits, self.name, self.sew, self.sew_r, self.sew_t)

    @property
    def max_solutions(self):
        """Rows of ik(..., psi=): 8 on an SRS arm, 16 where psi is searched."""
        from .sew_search import ROWS
        return ROWS if self.psi_method == "search" else 8

    def _seven_only(self, what):
        def refuse(*args, **kwargs):
            raise ValueError(f"{what} is not defined for 7-joint arms yet")
        return refuse

    ik_refined = property(lambda self: self._seven_only("ik_refined"))
    refine_from = property(lambda self: self._seven_only("refine_from"))
    ik_path = property(lambda self: self._seven_only("ik_path"))
    singular_measures = property(lambda self: self._seven_only("singular_measures"))
    singularities = property(lambda self: self._seven_only("singularities"))
    is_singular = property(lambda self: self._seven_only("is_singular"))
    configuration = property(lambda self: self._seven_only("configuration"))
    branch_of = property(lambda self: self._seven_only("branch_of"))

    def with_tool(self, T_flange_tcp):
        r = Robot.with_tool(self, T_flange_tcp)
        return Robot7(r.kin, self.limits, self.name, self.sew, self.sew_r, self.sew_t)

    def with_base(self, T_world_base):
        """As Robot.with_base; the SEW vectors stay in the arm's base frame's directions
        given, so pass sew_r/sew_t in world coordinates to Robot7 if they should turn."""
        r = Robot.with_base(self, T_world_base)
        return Robot7(r.kin, self.limits, self.name, self.sew, self.sew_r, self.sew_t)


# The names of the first release, kept for one release: every arm is a Robot now.
URRobot = Robot
CalibratedURRobot = Robot

__all__ = ["CalibratedURRobot", "IKRefined", "Robot", "Robot7", "URRobot", "ur_ik"]
