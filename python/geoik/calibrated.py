"""Calibrated, nearly UR-structured arms: every branch of the nearest UR model's analytic
solution carried to the exact model by pose correction, then refined by Levenberg-Marquardt
(cpp/include/geoik/calibrated_ik.hpp).

A factory calibration turns UR's nominal DH into slightly different numbers: axes 2, 3, 4 off
parallel by tenths of a degree, offsets by millimetres, and for nearly parallel axes DH d
values of hundreds of metres (the common normal of two nearly parallel lines is far away).
"""

from typing import NamedTuple

import numpy as np

from . import _core
from . import _pose_input as pose_in
from . import _validate as v
from . import limits as lim
from .jacobian import jacobian
from .kinematics import Kinematics, dh_to_kin, fwdkin, rot
from .metrics import wrapped
from .results import IKSolutions
from .ur_robot import URRobot

REFINE_TOL = 1e-12      # m and rad
MAX_ITERATIONS = 50     # Levenberg-Marquardt evaluations per branch
CORRECTIONS = 3         # pose-correction steps of the nominal solver before refining
SINGULAR_BAND = 0.01    # within this of a singularity a branch's side is not checked
SAME_TOL = 1e-7         # rad: refined solutions closer than this are one solution
FOLD_NUDGE = 0.04       # rad between the starts of two branches that a fold merged
NEAR_UR_TOL = 0.05      # rad between the axes that should be parallel, m between lines
WRIST_NEAR = 0.1        # |sin q5| under which ik_all also searches a branch's wrist family
FAMILY_STARTS = 16      # starts along each such family


class IKRefined(NamedTuple):
    """Refined solutions of one pose or a stack: q (..., 8, 6); is_ls (..., 8): not converged,
    left its branch, or another branch's double; position_error (m) and orientation_error
    (rad) on the exact model, Levenberg-Marquardt iterations, converged (both errors within
    REFINE_TOL), each (..., 8). With branch=b the 8 axis is dropped."""
    q: np.ndarray
    is_ls: np.ndarray
    position_error: np.ndarray
    orientation_error: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray


def compact(kin):
    """The same kinematics with each joint origin slid along its axis to the point nearest
    the previous joint's origin: DH origins of nearly parallel axes lie hundreds of metres
    away, and the nearest-UR model must not inherit those lever arms (geoik::compact)."""
    return Kinematics(*_core.compact(kin.H, kin.P, kin.R_6T))


def nearest_ur_model(kin, tol=NEAR_UR_TOL):
    """A UR-form model near kin: axes 2, 3, 4 replaced by their mean direction, joint origins
    compacted, axes 1-2 and 5-6 made to meet where they nearly do (geoik::nearest_ur_model).
    ValueError if kin is not within tol of it."""
    return Kinematics(*_core.nearest_ur_model(kin.H, kin.P, kin.R_6T, tol))


class CalibratedURRobot(URRobot):
    """A nearly UR-structured arm, solved on its exact kinematics (robot.exact): each of the
    8 branches of the analytic solution of robot.kin (the nearest UR model) is carried over
    by pose correction and refined by Levenberg-Marquardt to REFINE_TOL, in C++
    (geoik::CalibratedURSolver, cpp/include/geoik/calibrated_ik.hpp). fk, jacobian and every
    IK method use the exact model; a solution that did not converge, left its branch, or is
    another branch's double is flagged is_ls."""

    def __init__(self, exact, name=None, limits=None):
        if not isinstance(exact, Kinematics):
            raise TypeError(f"`exact` must be a geoik.Kinematics, got {type(exact).__name__}")
        super().__init__(nearest_ur_model(exact), name=name, limits=limits)
        self.exact = exact
        n = self.kin
        self._solver = _core.CalibratedSolver(exact.H, exact.P, exact.R_6T, n.H, n.P, n.R_6T,
                                              v.ROTATION_TOL, REFINE_TOL, REFINE_TOL,
                                              MAX_ITERATIONS, CORRECTIONS, SINGULAR_BAND,
                                              SAME_TOL, FOLD_NUDGE)
        self._ik_one = self._solver.ik_one

    def __repr__(self):
        return f"CalibratedURRobot({self.name!r})" if self.name else "CalibratedURRobot(...)"

    def fk(self, q):
        return fwdkin(self.exact, q)

    def jacobian(self, q):
        return jacobian(self.exact, q)

    def with_tool(self, T_flange_tcp):
        return self._moved(URRobot.with_tool, T_flange_tcp)

    def with_base(self, T_world_base):
        return self._moved(URRobot.with_base, T_world_base)

    def _moved(self, method, T):
        """URRobot's frame change applied to the exact model; the nearest UR model follows."""
        moved = method(_ExactHolder(self.exact, self.limits), T)
        return CalibratedURRobot(moved.kin, name=self.name, limits=self.limits)

    def ik_refined(self, *pose, on_invalid="raise", project_rotation=False, threads=None,
                   branch=None):
        """ik's solutions with the figures of each refinement (IKRefined). Poses and options
        as for ik."""
        R, p, leading, valid = pose_in.poses(pose, on_invalid, project_rotation)
        b = -1 if branch is None else pose_in.branch(branch)
        out = self._solver.ik_refined(R, p, valid, pose_in.threads(threads), b)
        shape = leading + (() if b >= 0 else (8,))
        return IKRefined(out[0].reshape(shape + (6,)), *(a.reshape(shape) for a in out[1:]))

    def refine_from(self, R, p, q_start):
        """Levenberg-Marquardt on the exact model from q_start (..., 6), one start per pose
        of R (..., 3, 3), p (..., 3): the exact solution nearest a seed or a previous joint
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
        k = self.exact
        Q = np.ascontiguousarray(Q, dtype=float).reshape(-1, 1, 6)
        q, conv = _core.refine(k.H, k.P, k.R_6T, R, p, Q, REFINE_TOL, REFINE_TOL,
                               MAX_ITERATIONS)[:2]
        return q.reshape(-1, 6), conv.reshape(-1)

    def ik_all(self, *pose, least_squares=False):
        """URRobot.ik_all on the exact model, and with it the exact solutions that exist only
        next to the wrist singularity. Where a branch has |sin q5| < WRIST_NEAR, the nominal
        model's wrist family through it (q4 and q6 turning against each other, the pose
        unchanged at q5 = 0) is started at FAMILY_STARTS points and each refined on the exact
        model: the family splits into isolated exact solutions, more of them than branches
        (a general 6R has up to 16). Those found, distinct from the others (SAME_TOL), are
        listed with the branch whose family led to them."""
        sol = self._one_pose_ik(pose)
        keep = [b for b in range(8) if least_squares or not sol.is_ls[b]]
        extra_q, extra_b = self._wrist_family_solutions(pose, sol)
        return self._variants(np.concatenate([sol.q[keep], extra_q]),
                              np.concatenate([sol.is_ls[keep], np.zeros(len(extra_b), bool)]),
                              keep + extra_b)

    def _wrist_family_solutions(self, pose, sol):
        near = [b for b in range(8) if abs(np.sin(sol.q[b, 4])) < WRIST_NEAR]
        if not near:
            return np.zeros((0, 6)), []
        R, p, _, _ = pose_in.poses(pose, "raise", False)
        h4, h5, h6 = self.kin.H[:, 3], self.kin.H[:, 4], self.kin.H[:, 5]
        t = np.linspace(-np.pi, np.pi, FAMILY_STARTS, endpoint=False)
        starts, labels = [], []
        for b in near:
            q = sol.q[b]
            # At q5 = 0 (or pi) axis 6 lies along +-axis 4: q4 + s t, q6 - t keep the pose.
            s = np.sign(h4 @ rot(h5, q[4]) @ h6)
            family = np.repeat(q[None], len(t), axis=0)
            family[:, 3] += s * t
            family[:, 5] -= t
            starts.append(family)
            labels += [b] * len(t)
        starts = np.concatenate(starts)
        q_r, conv = self._refine(np.repeat(R, len(starts), axis=0),
                                 np.repeat(p, len(starts), axis=0), starts)
        known = [q for q, ls in zip(sol.q, sol.is_ls) if not ls]
        extra_q, extra_b = [], []
        for q, ok, b in zip(q_r, conv, labels):
            if ok and all(np.abs(wrapped(q - k)).max() >= SAME_TOL for k in known):
                known.append(q)
                extra_q.append(q)
                extra_b.append(b)
        return np.array(extra_q).reshape(-1, 6), extra_b

    def _toward_seed(self, pose, sol, seed, metric, weights):
        """The seed refined on the exact model replaces, where it converges, the solution
        nearest it when it is nearer the seed than that one: near singularities the exact arm
        has solutions that no branch of the nominal one leads to (its nominal wrist families
        split into isolated solutions, and a general 6R has up to 16), and the seed's own is
        the one a caller wants."""
        R, p, _, _ = pose_in.poses(pose, "raise", False)
        seed = seed.reshape(-1, 6)
        q_s, conv = self._refine(R, p, seed)
        Q = sol.q.reshape(-1, 8, 6).copy()
        flags = sol.is_ls.reshape(-1, 8).copy()
        cost = lambda q: lim.nearest_distance(q, seed[:, None], self.limits, metric,
                                              weights)[1]
        slot = np.abs(wrapped(Q - q_s[:, None])).max(-1).argmin(-1)
        rows = np.arange(len(Q))
        better = conv & (cost(q_s[:, None])[:, 0] < np.where(flags[rows, slot], np.inf,
                                                             cost(Q)[rows, slot]))
        Q[rows[better], slot[better]] = q_s[better]
        flags[rows[better], slot[better]] = False
        return IKSolutions(Q.reshape(sol.q.shape), flags.reshape(sol.is_ls.shape))


class _ExactHolder:
    """Enough of a URRobot for with_tool / with_base to move an exact, non-UR model."""

    def __init__(self, kin, limits):
        self.kin, self.limits, self.name = kin, limits, None

    def _like(self, kin):
        return _ExactHolder(kin, self.limits)


UR_ALPHA = np.array([np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0])  # every UR's DH alpha


def nominal_dh(name):
    """UR's published DH of a preset: (alpha, a, d), each (6,), rad and metres."""
    from .presets import ur_dh
    dh = ur_dh(name)
    return (UR_ALPHA.copy(), np.array([0.0, dh["a2"], dh["a3"], 0.0, 0.0, 0.0]),
            np.array([dh["d1"], 0.0, 0.0, dh["d4"], dh["d5"], dh["d6"]]))


def perturbed_dh(name, rng, alpha_deg=0.2, length=2e-3, theta_deg=0.1):
    """A preset's DH as a factory calibration leaves it: Gaussian errors of alpha_deg in
    alpha, length (m) in a and d, theta_deg in the joint offsets. Returns (alpha, a, d,
    theta) for URRobot.from_dh; tests and the evaluation make their calibrations with it."""
    alpha, a, d = nominal_dh(name)
    return (alpha + np.deg2rad(rng.normal(scale=alpha_deg, size=6)),
            a + rng.normal(scale=length, size=6), d + rng.normal(scale=length, size=6),
            np.deg2rad(rng.normal(scale=theta_deg, size=6)))


def robot_from_kinematics(kin, name=None, limits=None):
    """URRobot when kin is exactly UR-structured (the analytic solver alone), else
    CalibratedURRobot when nearly (analytic start, then refinement on the exact model);
    ValueError naming the failed condition when neither."""
    try:
        return URRobot(kin, name=name, limits=limits)
    except ValueError:
        return CalibratedURRobot(kin, name=name, limits=limits)


def from_dh(alpha, a, d, theta=None, name=None, limits=None):
    """A robot from DH parameters, nominal or calibrated (as the UR controller reports them):
    see robot_from_kinematics."""
    return robot_from_kinematics(dh_to_kin(alpha, a, d, theta), name=name, limits=limits)
