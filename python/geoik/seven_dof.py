"""7-joint arms: the Robot of a 7R arm (SevenDofRobot, what geoik.Robot(kin) gives for 7
joints), its redundancy parameters and the searches over them.

A pose leaves a 7R arm one degree of freedom. Two ways to fix it:
- psi, the SEW angle of Elias and Wen (docs/seven_dof.md): the elbow's turn about the
  shoulder-wrist line, measured from a reference direction ("stereographic", the default,
  or "conventional"). Solved in closed form for SRS arms (spherical shoulder and wrist:
  geoik/families/srs.hpp): ik(R, p, psi=...) gives every solution, 8 rows.
- locked={j: angle}: joint j (0-based, q[j]) held at angle; the other six make a 6R arm,
  which geoik.classify gives to a registered 6R family. Where none fits, the chain is also
  tried reversed (tool to base): a 6R arm whose axes 1, 2, 3 meet (a spherical shoulder,
  as the Panda's) is a spherical-wrist arm seen from its tool.

ik_closest searches psi (SRS arms) or, on the other arms, the angle of one lockable joint for
the solution within the limits nearest a seed; ik_all samples the family.
"""

import functools
import math
from typing import NamedTuple

import numpy as np

from . import _core
from . import _pose_input as pose_in
from . import _sew_search
from . import _validate as v
from . import limits as lim
from .families import Classification, Condition, Family, Fit, NEAR_GAP, EXACT_GAP, classify
from .kinematics import Kinematics
from .results import IKSolution, IKSolutions
from .sew_search import EndLock, PsiSearch, SEARCH_FAMILIES

TWO_PI = 2 * np.pi
_new_tuple = tuple.__new__
SRS = Family("srs", "7R spherical shoulder, elbow, spherical wrist (SRS)", 7, 8,
             tuple(_core.srs_bit_names), ())
SEW_KINDS = ("stereographic", "conventional")
# The default reference vectors, in the arm's base frame (z up for a floor-mounted arm):
# stereographic: r = x, pole e_SW = -t = -z (the wrist straight below the shoulder, inside
# the base); conventional: r = z (psi = 0: the elbow in the vertical plane through the
# shoulder-wrist line, above it), singular where the wrist is straight above or below the
# shoulder.
DEFAULT_R = {"stereographic": (1.0, 0.0, 0.0), "conventional": (0.0, 0.0, 1.0)}
DEFAULT_T = (0.0, 0.0, 1.0)
PSI_SAMPLES = 72        # ik_closest's first sweep of psi (5 degree steps)
REFINE_ROUNDS = 12      # then rounds of REFINE_SAMPLES about the best candidates, each 1/8 as wide
REFINE_SAMPLES = 17
CANDIDATES = 3          # local minima refined side by side
LOCK_SAMPLES = 72       # the locked-joint search of ik_closest on non-SRS arms


class IKChoice7(NamedTuple):
    """ik_closest on a 7R arm: q (..., 7) rad within the limits, is_ls (...), branch (...)
    (-1 if none), distance (...) to the seed (inf if none), and the redundancy value of the
    answer: psi (...) (rad, its sew_angle; NaN where none) and, for the locked-joint
    search, locked_joint (the joint searched, -1 for psi)."""
    q: np.ndarray
    is_ls: np.ndarray
    branch: np.ndarray
    distance: np.ndarray
    psi: np.ndarray
    locked_joint: int


class IKFamily(NamedTuple):
    """ik_all on a 7R arm: every exact solution within the limits for n values of the
    redundancy parameter: q (K, 7), is_ls (K,), branch (K,), psi (K,) (or the locked joint's
    angle for an arm searched by a locked joint)."""
    q: np.ndarray
    is_ls: np.ndarray
    branch: np.ndarray
    psi: np.ndarray


def srs_fit(kin):
    """How a 7R arm fits the SRS family (a families.Fit)."""
    conditions = tuple(Condition(*c) for c in _core.srs_conditions(kin.H, kin.P))
    gap = max(c.gap for c in conditions)
    return Fit(SRS, conditions, gap, gap <= EXACT_GAP, gap <= NEAR_GAP)


def _origins(kin, q):
    """Joint origins o_1..o_n and the tool frame at q, as FK moves them: (O (n, 3),
    H (n, 3) axes, R_0T, p_0T). Plain NumPy, for the 6R arms locking and reversal build."""
    n = kin.dof
    R = np.eye(3)
    p = kin.P[:, 0].copy()
    O, H = np.zeros((n, 3)), np.zeros((n, 3))
    for i in range(n):
        O[i], H[i] = p, R @ kin.H[:, i]
        h = kin.H[:, i]
        K = np.array([[0, -h[2], h[1]], [h[2], 0, -h[0]], [-h[1], h[0], 0]])
        R = R @ (np.eye(3) + np.sin(q[i]) * K + (1 - np.cos(q[i])) * (K @ K))
        p = p + R @ kin.P[:, i + 1]
    return O, H, R @ kin.R_6T, p


def locked_kinematics(kin, joint, angle):
    """The 6R arm of kin with joint `joint` (0-based) held at `angle`: the FK of the other
    six joints equals kin's with q[joint] = angle."""
    q = np.zeros(kin.dof)
    q[joint] = angle
    O, H, R_T, p_T = _origins(kin, q)
    keep = [i for i in range(kin.dof) if i != joint]
    O, H = O[keep], H[keep]
    # The joints before `joint` see the locked rotation only through the frames after it,
    # which _origins has turned: at q = 0 elsewhere their axes and origins are as they are.
    P = np.zeros((3, 7))
    P[:, 0] = O[0]
    for k in range(1, 6):
        P[:, k] = O[k] - O[k - 1]
    P[:, 6] = p_T - O[5]
    return Kinematics(H.T, P, R_T)


def reversed_kinematics(kin):
    """The 6R chain seen from its tool: base <-> tool. Its FK at q[::-1] is the inverse of
    kin's at q (axes negated, so the angles keep their signs)."""
    O, H, R_T, p_T = _origins(kin, np.zeros(6))
    Rt = R_T.T
    O_r = (Rt @ (O[::-1] - p_T).T).T
    H_r = -(Rt @ H[::-1].T)
    P = np.zeros((3, 7))
    P[:, 0] = O_r[0]
    for k in range(1, 6):
        P[:, k] = O_r[k] - O_r[k - 1]
    P[:, 6] = -Rt @ p_T - O_r[5]
    return Kinematics(H_r, P, Rt)


# A locked joint's 6R arm takes a near family's path only this near it (rad, or of its size):
# the path refines the nominal branches on the arm and completes them where a branch nearly
# reaches the pose, which holds for a calibration's gap (the presets' near arms are 1e-5 to
# 2.2e-3 off) but loses solutions farther off (the Rizon 4 with q4 held, 4.2% off the spherical
# family: 88.5% of generating q; docs/seven_dof.md). Farther: the general 6R method.
LOCK_NEAR_GAP = 3e-3


def lock_classify(kin6):
    """classify(kin6) for a locked arm: a near family only within LOCK_NEAR_GAP (the first
    registered such), else none (the general 6R method)."""
    found = classify(kin6)
    if found.family is None or found.exact:
        return found
    close = [f.family for f in found.fits if f.near and f.gap <= LOCK_NEAR_GAP]
    return Classification(close[0] if close else None, False, found.fits)


class _EndLocked:
    """The first or last joint of a 7R arm held at `angle`: the 6R arm left is the same at every
    angle up to where the pose meets it, so one _Locked at angle 0 solves every angle and only
    the pose moves (families/sew_search.hpp's EndLock in NumPy). Last joint: T = A R7(a) G with
    G the tool [R_7T, p_7T], the arm at 0 reaches A G = T G^-1 R7(-a) G; first joint: T =
    R1(a) B about joint 1's origin o_1, the arm at 0 reaches B = R1(-a) T. Building a 6R Robot
    for each angle (classification, form, solver) took 1.2 to 6 ms a call."""

    def __init__(self, base, angle):
        self._base, self.angle = base, float(angle)
        self.joint, self.reversed = base.joint, base.reversed
        self.robot, self.family = base.robot, base.family
        M, m = self.maps(base, np.array([self.angle]))
        self._M, self._m = M, m  # (1, 3, 3), (1, 3): move()'s for every pose
        # for module.cpp's ik_one_locked: (M, m), m joint 1's origin for the first joint
        self._moved = (np.ascontiguousarray(M[0]),
                       np.ascontiguousarray(m[0] if self.joint == 6 else base.kin7.P[:, 0]))

    @staticmethod
    def maps(base, angles):
        """(M (K, 3, 3), m (K, 3)) of move() for the angles (K,): R(h, -a) = I - sin(a) K +
        (1 - cos(a)) K^2 (K = [h]x), two scalars on matrices fixed per joint (base.moves)."""
        s, c1 = np.sin(angles)[:, None], 1.0 - np.cos(angles)[:, None]
        A, B, u, w = base.moves
        M = np.eye(3)[None] - s[:, :, None] * A[None] + c1[:, :, None] * B[None]
        return M, -s * u[None] + c1 * w[None]

    @staticmethod
    def move(joint, o_1, R, p, M, m):
        """The poses R (N, 3, 3), p (N, 3) for the arm held at 0, by M (N or 1, 3, 3) and m
        (N or 1, 3) of maps: last joint R M, p + R m (M = R_7T^T R(h7, -a) R_7T, m = R_7T^T
        (R(h7, -a) - I) p_7T); first joint M R, M (p - o_1) + o_1 (M = R(h1, -a)).
        Elementwise, so that a pose moves to the same bits alone and in a stack (matmul may
        sum in another order for another N; module.cpp's ik_one_locked sums in this one)."""
        if joint == 6:
            return (R[:, :, :, None] * M[:, None]).sum(axis=2), p + (R * m[:, None]).sum(axis=2)
        return (M[:, :, :, None] * R[:, None]).sum(axis=2), \
            (M * (p - o_1)[:, None]).sum(axis=2) + o_1

    @staticmethod
    def stack(base, R, p, angles):
        """Every solution of one pose R (3, 3), p (3,) at each angle of angles (K,): (Q (K, M,
        7), is_ls (K, M)), by one stack solve of the arm held at 0."""
        M, m = _EndLocked.maps(base, angles)
        R0, p0 = _EndLocked.move(base.joint, base.kin7.P[:, 0], R[None], p[None], M, m)
        Q, is_ls = base.ik(np.ascontiguousarray(R0), np.ascontiguousarray(p0))
        Q[..., base.joint] = angles[:, None]
        return Q, is_ls

    def ik_one(self, R, p):
        base = self._base
        if base._one is not None:  # an exact family's arm: the move and the solve in C++
            out = base._one(R, p, self.joint, self.angle, self.reversed, self._moved)
            if out is not None:
                return out
        R = np.asarray(R, dtype=float)
        p = np.asarray(p, dtype=float)
        if R.shape == (3, 3) and p.shape == (3,):  # as in a stack (the same bits)
            R0, p0 = self.move(self.joint, base.kin7.P[:, 0], R[None], p[None], self._M, self._m)
            R, p = R0[0], p0[0]
        Q, is_ls = base.ik_one(R, p)  # (anything else: the 6R Robot's checks explain)
        Q[:, self.joint] = self.angle
        return Q, is_ls

    def ik(self, R, p):
        R0, p0 = self.move(self.joint, self._base.kin7.P[:, 0], R, p, self._M, self._m)
        Q, is_ls = self._base.ik(np.ascontiguousarray(R0), np.ascontiguousarray(p0))
        Q[..., self.joint] = self.angle
        return Q, is_ls


class _Locked:
    """A 7R arm with one joint held: the 6R Robot that solves it, direct or reversed; where
    no registered family fits either (a near one within LOCK_NEAR_GAP), the general 6R method
    (unless families_only, which raises ValueError saying what was found)."""

    def __init__(self, robot7, joint, angle, families_only=False):
        self.kin7 = kin = robot7.kin
        if joint in (0, 6):  # what _EndLocked's pose maps are made of (its docstring)
            h = kin.H[:, joint]
            K = np.array([[0, -h[2], h[1]], [h[2], 0, -h[0]], [-h[1], h[0], 0]])
            if joint == 6:
                G_R, G_p = kin.R_6T, kin.P[:, 7]
                self.moves = (G_R.T @ K @ G_R, G_R.T @ K @ K @ G_R, G_R.T @ K @ G_p,
                              G_R.T @ K @ K @ G_p)
            else:
                self.moves = (K, K @ K, np.zeros(3), np.zeros(3))
        kin6 = locked_kinematics(robot7.kin, joint, angle)
        self.joint, self.angle, self.reversed = joint, float(angle), False
        found = lock_classify(kin6)
        if found.family is None:
            kin_r = reversed_kinematics(kin6)
            found_r = lock_classify(kin_r)
            if found_r.family is not None:
                kin6, found, self.reversed = kin_r, found_r, True
            elif families_only:
                raise ValueError(
                    f"locking joint {joint} (q[{joint}]) of this 7R arm leaves a 6R arm that no "
                    f"registered 6R family solves (a near one within {LOCK_NEAR_GAP:g}), from "
                    f"the base or from the tool:\nfrom the base: {found}\nfrom the tool: {found_r}")
        from .arm import LockedArm  # arm imports this module
        self.robot = LockedArm(kin6)
        self.family = self.robot.family
        # One float64 pose on an exact family's arm: all in C++ (module.cpp's ik_one_locked)
        self._one = getattr(self.robot._solver, "ik_one_locked", None)

    def ik_one(self, R, p):
        """Every solution of one pose (R (3, 3), p (3,)), checked by the 6R Robot.ik:
        (Q (M, 7), is_ls (M,))."""
        if self._one is not None:
            out = self._one(R, p, self.joint, self.angle, self.reversed)
            if out is not None:
                return out
        if self.reversed:
            Rt = np.asarray(R, dtype=float).T
            R, p = np.ascontiguousarray(Rt), -(Rt @ np.asarray(p, dtype=float))
        sol = self.robot.ik(R, p)
        q6 = sol.q[:, ::-1] if self.reversed else sol.q
        j = self.joint
        Q = np.empty((len(q6), 7))
        Q[:, :j], Q[:, j], Q[:, j + 1:] = q6[:, :j], self.angle, q6[:, j:]
        return Q, sol.is_ls

    def ik(self, R, p):
        """Every solution of the poses R (N, 3, 3), p (N, 3), checked: (Q (N, M, 7), ls)."""
        if self.reversed:  # the tool's pose in the base frame -> the base's in the tool frame
            Rt = np.swapaxes(R, -1, -2)
            R, p = np.ascontiguousarray(Rt), -np.einsum("nij,nj->ni", Rt, p)
        sol = self.robot.ik(R, p)
        q6 = sol.q[..., ::-1] if self.reversed else sol.q
        Q = np.insert(q6, self.joint, self.angle, axis=-1)
        return Q, sol.is_ls


class SevenDofRobot:
    """The IK methods of a 7R arm (mixed into geoik.Robot for 7 joints; see geoik.Robot).

    robot.family: the SRS Family where the arm is an exact SRS arm, else None (psi is then
    refused; locked= works wherever locking gives a 6R family). robot.sew: the default SEW
    angle ("stereographic" or "conventional") and its vectors robot.sew_r, robot.sew_t."""

    def _init_seven(self, kin, limits, name, sew="stereographic", sew_r=None, sew_t=None):
        self.kin, self.name = kin, name
        self.limits = lim.check(np.array([[-2 * np.pi, 2 * np.pi]] * 7) if limits is None
                                else limits, dof=7)
        self.classification = srs_fit(kin)
        self.exact = bool(self.classification.exact)
        self.family = SRS if self.exact else None
        self.nominal = kin
        self._size = float(_core.arm_size(kin.H, kin.P))
        self._hooks = None
        self.sew = _check_sew(sew)
        self.sew_r = None if sew_r is None else v.fixed(sew_r, "sew_r", (3,))
        self.sew_t = None if sew_t is None else v.fixed(sew_t, "sew_t", (3,))
        self._solvers = {}
        self._locked = {}
        self._end_bases = {}  # end joint -> its _Locked at 0, which serves every angle
        self.end_lock = None if self.exact else _end_lock(kin)
        searched = self.end_lock is not None and \
            self.end_lock.robot.family.name in SEARCH_FAMILIES
        self.psi_method = "srs" if self.exact else "search" if searched else None

    # The SEW angle -------------------------------------------------------------------------

    def _sew_vectors(self, kind):
        r = np.array(DEFAULT_R[kind] if self.sew_r is None else self.sew_r, dtype=float)
        t = np.array(DEFAULT_T if self.sew_t is None else self.sew_t, dtype=float)
        return r, t

    def _psi_solver(self, sew=None):
        """The solver of ik(..., psi=) for the SEW kind sew (default robot.sew): the C++ SRS
        solver, or the search over an end joint (sew_search.PsiSearch)."""
        if self.psi_method != "search":
            return self._srs(sew)
        kind = self.sew if sew is None else _check_sew(sew)
        if ("search", kind) not in self._solvers:
            self._solvers["search", kind] = PsiSearch(self.end_lock, self.kin, kind,
                                                      *self._sew_vectors(kind))
        return self._solvers["search", kind]

    def _srs(self, sew=None):
        """The C++ SRS solver for the SEW kind sew (default: robot.sew)."""
        kind = self.sew if sew is None else _check_sew(sew)
        if self.family is None:
            worst = max(self.classification.conditions, key=lambda c: c.gap)
            raise ValueError(
                "psi (the SEW angle) is solved for SRS arms (axes 1, 2, 3 meeting in the "
                "shoulder, 5, 6, 7 in the wrist, axis 4 normal to their plane) and, by a "
                "search, for arms whose first or last joint held leaves a 6R family; this arm "
                f"is neither: SRS's '{worst.what}' fails by {worst.gap:.3g} of its size. Use "
                "locked={joint: angle}, or ik_closest, which searches a locked joint")
        if kind not in self._solvers:
            self._solvers[kind] = _core.srs_solver(self.kin.H, self.kin.P, self.kin.R_6T, kind,
                                                   *self._sew_vectors(kind), v.ROTATION_TOL)
        return self._solvers[kind]

    def sew_angle(self, q, sew=None):
        """The SEW angle (rad, [-pi, pi]) of q (7,) or (..., 7), for the SEW kind sew (default
        robot.sew): ik(fk(q), psi=sew_angle(q)) holds q among its rows. On an SRS arm, its
        solver's (srs.hpp); on any other, from sew_search.hpp's SewPoints (NaN where W is
        at S)."""
        q, leading = v.stacked(q, "q", (7,))
        if self.family is not None:
            out = self._srs(sew).sew_angle(q)
        elif self.psi_method == "search":
            out = self._psi_solver(sew).sew_angle(q)
        else:  # the same points and angle as the search's, for the arms it does not take
            kind = self.sew if sew is None else _check_sew(sew)
            if ("sew", kind) not in self._solvers:
                k = self.kin
                self._solvers["sew", kind] = _sew_search.Sew7(k.H, k.P, k.R_6T, kind,
                                                              *self._sew_vectors(kind))
            out = self._solvers["sew", kind].sew_angle(q)
        return out.reshape(leading) if leading else float(out[0])

    # IK ------------------------------------------------------------------------------------

    def ik(self, *pose, psi=None, sew=None, locked=None, on_invalid="raise",
           project_rotation=False, threads=None, branch=None):
        """Every IK solution of a 7R arm for one value of its redundancy: ik(R, p, psi=...)
        or ik(T, psi=...), or ik(R, p, locked={joint: angle}).

        psi: the SEW angle (rad), a float or one per pose (an array of the poses' leading
        shape); sew: "stereographic" (default robot.sew) or "conventional". Returns
        IKSolutions, q (..., 8, 7) and is_ls (..., 8) on an SRS arm (robot.psi_method "srs"):
        solution 4*b_elbow + 2*b_shoulder + b_wrist, every row filled for a pose within
        reach; beyond it, least-squares rows (the arm aimed at the wrist centre), flagged. A
        row that holds no solution is NaN, flagged. On an arm whose first or last joint held
        leaves a 6R family (psi_method "search": Panda, FR3, xArm 7), a search over that
        joint (sew_search.hpp): q (..., 16, 7), the solutions found sorted by the held joint's
        angle, then NaN rows, flagged (no least-squares rows).
        locked: {j: angle}, joint j (0-based) held at angle (rad): the other six joints by
        the 6R family that solves them (Robot.ik's rows: (..., M, 7), M that family's
        max_solutions, q[..., j] = angle); where no registered 6R family solves the locked
        arm from the base or the tool, the general 6R method (16 rows).
        Poses, on_invalid and project_rotation as for the 6R Robot.ik; branch=b returns
        IKSolution (row b alone). threads: the search's threads for a stack (default all
        cores, at least 16 poses each); the SRS and locked solves take it for the 6R
        signature and run on one.
        """
        # One float64 pose and a float psi with the defaults: all in C++ (ik_one returns None
        # for anything it does not take, which then gets the checks and their messages).
        if locked is None and sew is None and branch is None and len(pose) == 2 and \
                on_invalid == "raise" and not project_rotation and self.family is not None and \
                type(psi) in (float, np.float64):
            fast = self._srs().ik_one(pose[0], pose[1], psi)
            if fast is not None:
                return _new_tuple(IKSolutions, fast)
        if locked is not None and psi is None and sew is None and branch is None and \
                len(pose) == 2 and on_invalid == "raise" and not project_rotation and \
                np.ndim(pose[0]) == 2 and np.ndim(pose[1]) == 1:
            joint, angle = _check_locked(locked)
            return _new_tuple(IKSolutions, self._lock(joint, angle).ik_one(pose[0], pose[1]))
        if (psi is None) == (locked is None):
            raise ValueError("a 7-joint arm has one redundant degree of freedom: give ik "
                             "psi= (the SEW angle, rad) or locked={joint: angle}, one of them")
        if threads is not None:
            pose_in.threads(threads)
        R, p, leading, valid = pose_in.poses(pose, on_invalid, project_rotation)
        if locked is not None:
            if sew is not None:
                raise ValueError("`sew` applies to psi=, not to locked=")
            joint, angle = _check_locked(locked)
            Q, is_ls = self._lock(joint, angle).ik(R, p)
        else:
            solver = self._psi_solver(sew)
            a = v.as_float_array(psi, "psi")
            if a.shape not in ((),) + ((leading,) if leading else ()):
                wanted = "a float" + (f" or shape {leading}" if leading else "")
                raise ValueError(f"Expected `psi` to be {wanted}, got shape {a.shape}")
            v.check_finite(a, "psi")
            a = np.ascontiguousarray(np.broadcast_to(a, leading).reshape(-1), dtype=float)
            Q, is_ls = solver.ik(R, p, a) if self.family is not None else \
                solver.solve(R, p, a, pose_in.threads(threads))
        if valid is not None:
            Q[~valid], is_ls[~valid] = np.nan, True
        M = Q.shape[1]
        if branch is not None:
            b = pose_in.branch(branch, M)
            return IKSolution(Q[:, b].reshape(leading + (7,)), is_ls[:, b].reshape(leading))
        return IKSolutions(Q.reshape(leading + (M, 7)), is_ls.reshape(leading + (M,)))

    def _end_base(self, joint):
        """The _Locked of end joint `joint` (0 or 6) held at 0, which serves every angle."""
        if joint not in self._end_bases:
            self._end_bases[joint] = _Locked(self, joint, 0.0)
        return self._end_bases[joint]

    def _lock(self, joint, angle):
        key = (joint, float(angle))
        if joint in (0, 6):  # one 6R solver for every angle, the pose moved to it
            if key not in self._locked:
                if len(self._locked) > 64:
                    self._locked.clear()
                self._locked[key] = _EndLocked(self._end_base(joint), angle)
            return self._locked[key]
        if key not in self._locked:
            if len(self._locked) > 64:
                self._locked.clear()
            self._locked[key] = _Locked(self, joint, angle)
        return self._locked[key]

    def ik_all(self, *pose, n=36, least_squares=False, sew=None, locked_joint=None):
        """Every exact solution within the limits for n values of the redundancy spread over a
        turn: psi = -pi + 2 pi k / n on an SRS arm, else the angle of locked_joint (default:
        the lockable joint ik_closest uses) over its range. One pose. Each solution is shifted
        by 2 pi per joint into the limits (nearest its wrapped value; dropped if no shift
        fits). Compiled (one stack solve, then the shifts) on SRS arms and, exact rows, on the
        arms with psi by search; a locked_joint other than robot.end_lock's, or least-squares
        rows there, through the locked 6R Robot. Returns IKFamily (q, is_ls, branch, psi)."""
        # ik_all(R, p, n=...) with float64 arrays: straight to C++, which checks the pose
        # (None for anything it does not take, which then gets the checks and messages)
        if len(pose) == 2 and sew is None and locked_joint is None and type(n) is int and \
                n >= 1 and type(least_squares) is bool:
            fast = self._family(pose[0], pose[1], _turn(n), least_squares, None)
            if fast is not None:
                return _new_tuple(IKFamily, fast)
        n = v.scalar(n, "n")
        if n != int(n) or n < 1:
            raise ValueError(f"`n` must be a positive integer, got {n}")
        n = int(n)
        R, p, leading, _ = pose_in.poses(pose, "raise", False)
        if leading:
            raise ValueError("ik_all takes one pose; use ik with a stack of psi values")
        joint = None if locked_joint is None else _check_joint(locked_joint)
        out = self._family(R[0], p[0], _turn(n), bool(least_squares), sew, joint)
        if out is not None:
            return IKFamily(*out)
        values, Q, is_ls = self._sweep(R[0], p[0], n, sew, joint)
        K = Q.shape[1]
        psi = np.repeat(values, K)
        branch = np.tile(np.arange(K), n)
        Q, is_ls = Q.reshape(-1, 7), is_ls.reshape(-1)
        keep = ~np.isnan(Q[:, 0]) & (least_squares | ~is_ls)
        shifted, feasible = lim.nearest(Q[keep], _wrap(Q[keep]), self.limits)
        sel = np.flatnonzero(keep)[feasible]
        return IKFamily(shifted[feasible], is_ls[sel], branch[sel], psi[sel])

    def _family(self, R, p, values, least_squares, sew, joint=None):
        """ik_all in C++ (bindings/family_rows.hpp) where it runs: psi on an SRS arm, the held
        end joint's exact rows on a search arm; (q, is_ls, branch, values) or None (not
        compiled for these options, or a pose the C++ check does not take)."""
        if self.family is not None and joint is None:
            return self._srs(sew).family(R, p, values, self.limits, least_squares)
        if self.psi_method == "search" and joint in (None, self.end_lock.joint) and \
                not least_squares:
            return self._psi_solver(sew).family(R, p, values, self.limits)
        return None

    def _sweep(self, R, p, n, sew, locked_joint, lo=-np.pi, hi=np.pi, closed=False):
        """The solutions of one pose at n redundancy values in [lo, hi): (values, Q (n, M,
        7), is_ls (n, M))."""
        values = np.linspace(lo, hi, n, endpoint=closed)
        if self.family is not None and locked_joint is None:
            Rs, ps = np.broadcast_to(R, (n, 3, 3)), np.broadcast_to(p, (n, 3))
            Q, ls = self._srs(sew).ik(np.ascontiguousarray(Rs), np.ascontiguousarray(ps), values)
            return values, Q, ls
        joint = self._lock_joint() if locked_joint is None else _check_joint(locked_joint)
        return (values,) + self._locked_stack(R, p, joint, values)

    @functools.lru_cache(maxsize=None)
    def _lock_joint(self):
        """The joint whose locking leaves a 6R arm some family solves (the last joint first,
        then the first, then the others), for the searches of non-SRS arms; where none does,
        the last, solved by the general 6R method."""
        if self.end_lock is not None:
            return self.end_lock.joint
        for j in (6, 0, 1, 2, 3, 4, 5):
            try:
                _Locked(self, j, 0.3, families_only=True)
                return j
            except ValueError:
                pass
        return 6

    def ik_closest(self, *pose, q_seed, metric="l2", weights=None, sew=None):
        """The solution within the limits nearest q_seed, over the whole self-motion: one pose
        or a stack, q_seed (7,) or one per pose.

        SRS arms (in C++, geoik::SRSSolver::closest): psi is swept at 72 values, every
        branch's distance (each joint shifted by 2 pi into the limits nearest the seed's,
        metric and weights as for the 6R ik_closest) computed, each branch's intervals
        bisected where its joints turn fast or its exact row ends (geoik/branch_sweep.hpp),
        and the best 3 local minima, every dip out of the limits where a window within them
        may lie, and the branch nearest the seed at the seed's own psi refined by Brent's
        search (geoik/brent.hpp) on their branch between their neighbouring samples;
        the nearest exact solution wins, least-squares ones only where there is no exact one.
        Other 7R arms: the same over the angle of a lockable joint (ik_closest(...).
        locked_joint) within its limits: in C++ on the arms with psi by search (the Panda,
        FR3 and xArm 7: sew_search.hpp's closest, 72 samples, the same bisection and
        searches, on the xArm 7 each row they take polished on the arm; a pose it finds no exact
        solution for goes to the Python search), else in Python (the Gen3 and Rizon 4): sweep
        then REFINE_ROUNDS rounds of REFINE_SAMPLES values about the CANDIDATES best, each
        round 1/8 as wide. Returns IKChoice7 (q, is_ls, branch, distance, psi, locked_joint); where no
        solution fits the limits: q NaN, branch -1, distance inf. On the arms searched in C++
        one float64 pose and seed with the default metric, weights and SEW angle go to C++ in
        one step (the checks below are for everything else; the same answer)."""
        if metric == "l2" and weights is None and sew is None and (
                self.family is not None or self.psi_method == "search"):
            # one valid float64 pose and seed straight to C++ (the checks below otherwise)
            out = (self._srs(None) if self.family is not None else self._psi_solver(None)).closest_one(
                pose, q_seed, self.limits)
            if out is not None:
                return IKChoice7(*out, -1 if self.family is not None else self._lock_joint())
        weights = lim.check_weights(weights, 7)
        lim.check_metric(metric)
        R, p, leading, _ = pose_in.poses(pose, "raise", False)
        seed = v.as_float_array(q_seed, "q_seed")
        if seed.shape[-1:] != (7,) or seed.shape[:-1] not in ((), leading):
            wanted = "(7,)" + (f" or {leading + (7,)}" if leading else "")
            raise ValueError(f"Expected `q_seed` to have shape {wanted}, got {seed.shape}")
        v.check_finite(seed, "q_seed")
        seeds = np.broadcast_to(seed, leading + (7,)).reshape(-1, 7)
        srs = self.family is not None
        if srs:  # the search in C++ (SRSSolver::closest)
            w = np.ones(7) if weights is None else np.asarray(weights, dtype=float)
            q, ls, br, dist, psi = self._srs(sew).closest(R, p, np.ascontiguousarray(seeds),
                                                          np.ascontiguousarray(self.limits), w, metric)
            shape = lambda a, extra=(): a.reshape(leading + extra)
            return IKChoice7(shape(q, (7,)), shape(ls), shape(br.astype(int)), shape(dist), shape(psi), -1)
        joint = -1 if srs else self._lock_joint()
        if self.psi_method == "search":
            # in C++ over the held joint; the poses it finds no exact solution for (beyond
            # reach: least-squares rows) by the search below
            w = np.ones(7) if weights is None else np.asarray(weights, dtype=float)
            q, br, dist, val = self._psi_solver(sew).closest(R, p, seeds, self.limits, w, metric)
            ls = ~np.isfinite(dist)
            for i in np.flatnonzero(ls):
                q[i], ls[i], br[i], dist[i], val[i] = self._closest_one(
                    R[i], p[i], seeds[i], metric, weights, sew, joint)
        else:
            out = [self._closest_one(R[i], p[i], seeds[i], metric, weights, sew, joint)
                   for i in range(len(R))]
            q, ls, br, dist, val = (np.array(x) for x in zip(*out))
        shape = lambda a, extra=(): a.reshape(leading + extra)
        psi = val if srs else np.full_like(val, np.nan)
        if not srs:  # the answer's SEW angle (sew_search.hpp's points)
            found = np.isfinite(q[:, 0])
            if found.any():
                psi[found] = self.sew_angle(q[found], sew)
        return IKChoice7(shape(q, (7,)), shape(ls), shape(np.asarray(br, dtype=int)), shape(dist), shape(psi),
                         joint)

    def _closest_one(self, R, p, seed, metric, weights, sew, joint):
        cost = lambda Q: lim.nearest_distance(Q, seed, self.limits, metric, weights)
        if joint < 0:
            lo, hi, period = -np.pi, np.pi, True
            solve = lambda a: self._srs(sew).ik(np.ascontiguousarray(np.broadcast_to(R, (len(a), 3, 3))),
                                                np.ascontiguousarray(np.broadcast_to(p, (len(a), 3))), a)
        else:
            lo, hi = np.clip(self.limits[joint], -np.pi, np.pi) if np.isinf(self.limits[joint]).any() \
                else self.limits[joint]
            period = hi - lo >= TWO_PI
            solve = lambda a: self._locked_stack(R, p, joint, a)

        def score(a):
            Q, ls = solve(a)
            shifted, d = cost(Q)
            d = np.where(np.isnan(d), np.inf, d)
            return shifted, ls, d + np.where(ls, 1e6, 0.0)  # exact before least-squares

        values = np.linspace(lo, hi, PSI_SAMPLES, endpoint=not period)
        shifted, ls, d = score(values)
        step = (hi - lo) / (PSI_SAMPLES if period else PSI_SAMPLES - 1)
        # Local minima of each branch along the sweep (cyclic where the parameter is an angle).
        nb = np.roll(d, 1, 0) if period else np.vstack([np.full((1, d.shape[1]), np.inf), d[:-1]])
        na = np.roll(d, -1, 0) if period else np.vstack([d[1:], np.full((1, d.shape[1]), np.inf)])
        is_min = np.isfinite(d) & (d <= nb) & (d <= na)
        k, b = np.nonzero(is_min)
        best = None
        if len(k):
            order = np.argsort(d[k, b])[:CANDIDATES]
            centres, branches = values[k[order]], b[order]
            width = step
            for _ in range(REFINE_ROUNDS):
                grid = centres[:, None] + np.linspace(-width, width, REFINE_SAMPLES)
                if not period:
                    grid = np.clip(grid, lo, hi)
                s, l, dd = score(grid.reshape(-1))
                dd = dd.reshape(len(centres), REFINE_SAMPLES, -1)
                pick = dd[np.arange(len(centres)), :, branches].argmin(1)
                centres = grid[np.arange(len(centres)), pick]
                width /= 8
            s, l, dd = score(centres)
            i = np.arange(len(centres))
            j = dd[i, branches].argmin()
            best = (s[j, branches[j]], l[j, branches[j]], branches[j], dd[j, branches[j]], centres[j])
        # The sweep's own best, should a refinement have left its basin.
        ks, bs = np.unravel_index(np.argmin(d), d.shape)
        if best is None or d[ks, bs] < best[3]:
            best = (shifted[ks, bs], ls[ks, bs], bs, d[ks, bs], values[ks])
        q, is_ls, branch, dist, value = best
        if not np.isfinite(dist):
            return np.full(7, np.nan), True, -1, np.inf, np.nan
        dist = dist - 1e6 if is_ls else dist
        return q, bool(is_ls), int(branch), float(dist), float(wrap_angle(value) if period else value)

    def _locked_stack(self, R, p, joint, values):
        """Every solution of one pose at the locked angles values (K,): (Q (K, M, 7),
        is_ls (K, M)); by one stack solve where the joint is robot.end_lock's or another end
        joint (_EndLocked.stack), else one 6R Robot per value."""
        lock = self.end_lock
        if lock is not None and joint == lock.joint:
            K = len(values)
            Q, ok = lock.solve(np.broadcast_to(R, (K, 3, 3)), np.broadcast_to(p, (K, 3)),
                               np.asarray(values, dtype=float), exact=True)
            return Q, ~ok
        if joint in (0, 6):  # one stack solve of the arm held at 0, the poses moved to it
            R1, p1 = np.asarray(R, dtype=float).reshape(3, 3), np.asarray(p, dtype=float).reshape(3)
            return _EndLocked.stack(self._end_base(joint), R1, p1,
                                    np.atleast_1d(np.asarray(values, dtype=float)))
        Qs, Ls = [], []
        for a in values:
            Q, ls = self._lock(joint, a).ik(R[None], p[None])
            Qs.append(Q[0]), Ls.append(ls[0])
        return np.array(Qs), np.array(Ls)


def _end_lock(kin):
    """The EndLock of q[6] or else q[0] (the first whose held arm a 6R family solves), or
    None."""
    for joint in (6, 0):
        try:
            return EndLock(kin, joint)
        except ValueError:
            pass
    return None


def _turn(n):
    """ik_all's n values over a turn, [-pi, pi), read-only; the usual counts (up to 4096)
    made once and shared between calls."""
    return _turn_cached(n) if n <= 4096 else np.linspace(-np.pi, np.pi, n, endpoint=False)


@functools.lru_cache(maxsize=32)
def _turn_cached(n):
    values = np.linspace(-np.pi, np.pi, n, endpoint=False)
    values.flags.writeable = False
    return values


def wrap_angle(a):
    return (a + np.pi) % TWO_PI - np.pi


def _wrap(q):
    return (q + np.pi) % TWO_PI - np.pi


def _check_sew(sew):
    if sew not in SEW_KINDS:
        raise ValueError(f"`sew` must be 'stereographic' or 'conventional', got {sew!r}")
    return sew


def _check_joint(j):
    if isinstance(j, (bool, np.bool_)) or not isinstance(j, (int, np.integer)) or not 0 <= j < 7:
        raise ValueError(f"a locked joint must be an int in 0..6 (the index into q), got {j!r}")
    return int(j)


def _check_locked(locked):
    if not isinstance(locked, dict) or len(locked) != 1:
        raise ValueError("`locked` must be a dict of one joint: {j: angle}, j in 0..6 (the "
                         f"index into q), angle in rad; got {locked!r}")
    (j, a), = locked.items()
    if type(j) is int and 0 <= j < 7 and type(a) is float and math.isfinite(a):
        return j, a  # the common case, without the checks' NumPy calls
    j = _check_joint(j)
    a = v.scalar(a, f"locked[{j}]")
    if not np.isfinite(a):
        raise ValueError(f"the locked angle `locked[{j}]` must be finite, got {a}")
    return j, float(a)


__all__ = ["IKChoice7", "IKFamily", "SRS", "SevenDofRobot", "locked_kinematics",
           "reversed_kinematics", "srs_fit"]
