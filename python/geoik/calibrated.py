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
from . import _validate as v
from .kinematics import Kinematics, fwdkin
from .jacobian import jacobian
from .results import IKSolutions
from .ur_robot import URRobot

REFINE_TOL = 1e-12      # m and rad
MAX_ITERATIONS = 50     # Levenberg-Marquardt evaluations per branch
CORRECTIONS = 2         # pose-correction steps of the nominal solver before refining
SINGULAR_BAND = 0.01    # within this of a singularity a branch's side is not checked
SAME_TOL = 1e-7         # rad: refined solutions closer than this are one solution
NEAR_UR_TOL = 0.05      # rad between the axes that should be parallel, m between lines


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
                                              SAME_TOL)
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

    def _seeded_wrist(self, pose, sol, seed, metric, weights):
        """Near q5 = 0 the nominal model's family member nearest the seed, refined on the
        exact model, replaces a solution where it converges."""
        moved = URRobot._seeded_wrist(self, pose, sol, seed, metric, weights)
        if moved is sol:
            return sol
        R, p, _, _ = pose_in.poses(pose, "raise", False)
        Q = moved.q.reshape(len(p), 8, 6)
        k = self.exact
        q, conv = _core.refine(k.H, k.P, k.R_6T, R, p, Q, REFINE_TOL, REFINE_TOL,
                               MAX_ITERATIONS)[:2]
        keep = conv & ~sol.is_ls.reshape(len(p), 8)
        out = np.where(keep[..., None], q, sol.q.reshape(len(p), 8, 6))
        return IKSolutions(out.reshape(sol.q.shape), sol.is_ls)


class _ExactHolder:
    """Enough of a URRobot for with_tool / with_base to move an exact, non-UR model."""

    def __init__(self, kin, limits):
        self.kin, self.limits, self.name = kin, limits, None

    def _like(self, kin):
        return _ExactHolder(kin, self.limits)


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
    from .kinematics import dh_to_kin
    return robot_from_kinematics(dh_to_kin(alpha, a, d, theta), name=name, limits=limits)
