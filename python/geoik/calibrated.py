"""Calibrated, nearly UR-structured arms: the analytic solution of the nearest UR model, then
Levenberg-Marquardt on the exact model (cpp/include/geoik/refine.hpp) for every branch.

A factory calibration turns UR's nominal DH into slightly different numbers: axes 2, 3, 4 off
parallel by tenths of a degree, offsets by millimetres, and for nearly parallel axes DH d
values of hundreds of metres (the common normal of two nearly parallel lines is far away).
"""

from typing import NamedTuple

import numpy as np

from . import _core
from . import _pose_input as pose_in
from .kinematics import Kinematics, fwdkin
from .jacobian import jacobian
from .metrics import wrapped
from .results import IKSolutions
from .ur_robot import URRobot

REFINE_TOL = 1e-12      # m and rad
MAX_ITERATIONS = 50
NEAR_UR_TOL = 0.05      # rad between the axes that should be parallel, m between lines
FOLD_NUDGE = 0.04       # rad between the two starts of a fold's branches (see _split_folds)
BIT_JOINT = {4: 0, 2: 4, 1: 2}  # branch bit -> the joint whose root it picks (q1, q5, q3)
REGULAR_POSE = np.array([0.3, -1.0, 1.0, -0.5, 1.0, 0.2])  # no singularity near it


class IKRefined(NamedTuple):
    """Refined solutions of one pose or a stack: q (..., 8, 6), is_ls (..., 8) (not
    converged to REFINE_TOL on the exact model, or left its branch), position_error and
    orientation_error (..., 8) on the exact model, iterations (..., 8), converged (..., 8)."""
    q: np.ndarray
    is_ls: np.ndarray
    position_error: np.ndarray
    orientation_error: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray


def compact(kin):
    """The same kinematics with each joint origin slid along its axis to the point nearest
    the previous joint's origin: DH origins of nearly parallel axes lie hundreds of metres
    away, and the nearest-UR model must not inherit those lever arms."""
    H, P = kin.H, kin.P.copy()
    origins = np.cumsum(P[:, :6], axis=1)  # joint origins at q = 0
    tool = origins[:, 5] + P[:, 6]
    new = origins.copy()
    for i in range(1, 6):
        h = H[:, i]
        new[:, i] = origins[:, i] + h * (h @ (new[:, i - 1] - origins[:, i]))
    P[:, 1:6] = np.diff(new, axis=1)
    P[:, 6] = tool - new[:, 5]
    return Kinematics(H, P, kin.R_6T)


def nearest_ur_model(kin, tol=NEAR_UR_TOL):
    """A UR-form model near kin: axes 2, 3, 4 replaced by their mean direction, axes 1-2
    and 5-6 made to meet where they nearly do. ValueError if kin is not within tol of it."""
    kin = compact(kin)
    H = kin.H.copy()
    for j in (2, 3):
        if H[:, j] @ H[:, 1] < 0:
            raise ValueError(f"axis {j + 1} is antiparallel to axis 2; flip that axis and the "
                             "sign of its joint angle")
    mean = H[:, 1:4].sum(axis=1)
    mean /= np.linalg.norm(mean)
    gaps = [np.linalg.norm(H[:, j] - mean) for j in (1, 2, 3)]
    if max(gaps) > tol:
        raise ValueError(f"not a nearly UR-style arm: axes 2, 3, 4 are {max(gaps):.3g} rad from "
                         f"parallel (tolerance {tol:g})")
    H[:, 1:4] = mean[:, None]
    H_, P_, R_ = _core.to_ur_form(H, kin.P, kin.R_6T, 1e-9, tol)
    return Kinematics(H_, P_, R_)


class CalibratedURRobot(URRobot):
    """A nearly UR-structured arm, solved on its exact kinematics (robot.exact): the analytic
    solution of robot.kin (the nearest UR model) starts a Levenberg-Marquardt refinement of
    each of the 8 branches to REFINE_TOL. fk, jacobian and every IK method use the exact
    model; a solution that did not converge, or that left its branch, is flagged is_ls."""

    def __init__(self, exact, name=None, limits=None):
        if not isinstance(exact, Kinematics):
            raise TypeError(f"`exact` must be a geoik.Kinematics, got {type(exact).__name__}")
        super().__init__(nearest_ur_model(exact), name=name, limits=limits)
        self.exact = exact
        self._ik_one = lambda R, p, branch: None  # no one-pose shortcut: always refine
        # Which way each branch bit turns its joint at a regular pose: root b of q1 (bit 4),
        # q5 (bit 2), q3 (bit 1) of the analytic solver, as the sign of row b minus row b^bit.
        sol = URRobot.ik(self, *URRobot.fk(self, REGULAR_POSE))
        self._bit_sign = {bit: np.sign(wrapped(sol.q[0, joint] - sol.q[bit, joint]))
                          for bit, joint in BIT_JOINT.items()}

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

    def ik_refined(self, *pose):
        """All 8 solutions refined on the exact model, with the per-solution figures
        (IKRefined). Poses as for ik (checked the same way)."""
        R, p, leading, _ = pose_in.poses(pose, "raise", False)
        start = URRobot.ik(self, R, p)
        return self._refine(R, p, start.q, leading)

    def _refine(self, R, p, Q, leading):
        """Starts Q (N, M, 6) refined for poses (R, p); the flag is ~converged: the nominal
        model's least-squares starts may well converge to exact answers."""
        k = self.exact
        Q = np.ascontiguousarray(Q.reshape(len(p), -1, 6))
        if Q.shape[1] == 8:
            Q = self._split_folds(Q)
        q, conv, it, pos, ori = _core.refine(k.H, k.P, k.R_6T, R, p, Q, REFINE_TOL,
                                             REFINE_TOL, MAX_ITERATIONS)
        # A refined solution must stay in its branch: same configuration as its start.
        same = self.configuration(q) == self.configuration(Q)
        conv = conv & same
        flags = ~conv
        m = Q.shape[1]
        shape = leading + (m,)
        return IKRefined(q.reshape(shape + (6,)), flags.reshape(shape), pos.reshape(shape),
                         ori.reshape(shape), it.reshape(shape), conv.reshape(shape))

    def _split_folds(self, Q):
        """Where a subproblem had only its least-squares root (the nominal model cannot
        reach), branches b and b^bit start from the same q, at the fold; the exact model may
        reach with two roots on either side of it. Those starts are moved FOLD_NUDGE apart
        along that bit's joint, each towards its own side, so that both roots are found."""
        Q = Q.copy()
        for bit, joint in BIT_JOINT.items():
            for b in range(8):
                if b & bit:
                    continue
                same = np.all(Q[:, b] == Q[:, b | bit], axis=-1)
                Q[same, b, joint] += 0.5 * FOLD_NUDGE * self._bit_sign[bit]
                Q[same, b | bit, joint] -= 0.5 * FOLD_NUDGE * self._bit_sign[bit]
        return Q

    def ik(self, *pose, on_invalid="raise", project_rotation=False, threads=None,
           branch=None):
        sol = URRobot.ik(self, *pose, on_invalid=on_invalid, project_rotation=project_rotation,
                         threads=threads, branch=branch)
        R, p, leading, valid = pose_in.poses(pose, on_invalid, project_rotation)
        Q = sol.q.reshape(len(p), -1, 6)
        flags = sol.is_ls.reshape(len(p), -1)
        ok = np.ones(len(p), dtype=bool) if valid is None else valid
        refined = self._refine(R[ok], p[ok], Q[ok], (int(ok.sum()),))
        Q, flags = Q.copy(), flags.copy()
        Q[ok], flags[ok] = refined.q, refined.is_ls
        out_q, out_ls = Q.reshape(sol.q.shape), flags.reshape(sol.is_ls.shape)
        return type(sol)(out_q, out_ls)

    def _seeded_wrist(self, pose, sol, seed, metric, weights):
        moved = URRobot._seeded_wrist(self, pose, sol, seed, metric, weights)
        if moved is sol:
            return sol
        R, p, leading, _ = pose_in.poses(pose, "raise", False)
        refined = self._refine(R, p, moved.q, leading)
        return IKSolutions(refined.q, refined.is_ls)


class _ExactHolder:
    """Enough of a URRobot for with_tool / with_base to move an exact, non-UR model."""

    def __init__(self, kin, limits):
        self.kin, self.limits, self.name = kin, limits, None

    def _like(self, kin):
        return _ExactHolder(kin, self.limits)


def from_dh(alpha, a, d, theta=None, name=None, limits=None):
    """A robot from DH parameters, nominal or calibrated (as the UR controller reports them):
    exactly UR-structured gives URRobot (the analytic solver alone), nearly gives
    CalibratedURRobot (analytic start, then refinement on the exact model)."""
    from .kinematics import dh_to_kin
    kin = dh_to_kin(alpha, a, d, theta)
    try:
        return URRobot(kin, name=name, limits=limits)
    except ValueError:
        return CalibratedURRobot(kin, name=name, limits=limits)
