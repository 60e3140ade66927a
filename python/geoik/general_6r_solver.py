"""Every IK solution of any revolute 6R arm, compiled (cpp/include/geoik/general_6r.hpp):
the general 6R method of docs/general_6r.md, whose plain NumPy twin is geoik.general_6r."""

from typing import NamedTuple

import numpy as np

from . import _general_6r
from . import _validate as v
from .kinematics import Kinematics


# A row of Robot's answer is flagged beyond this pose error (position over the arm's size, or
# rad): the solver keeps candidates to 1e-9 (a root next to a double one converges slowly).
EXACT_TOL = 1e-12

# The chains the eigenproblem can be set up on (geoik::General6R::Form): the arm as given,
# read from the tool back, and each with its loop closed the other way round (joints 6, 1,
# ..., 5: the pose becomes the link between the chain's joints 1 and 2).
FORMULATIONS = ("as_given", "from_tool", "loop", "loop_from_tool")


class General6RSolutions(NamedTuple):
    """The solutions of one pose: q (count, 6) rad, sorted; residual (count,) each one's pose
    error (position over the arm's size, or orientation), after refinement on the exact
    kinematics. degenerate: no formulation's eigenproblem was well conditioned with its
    roots told apart (Sigma(x3) nearly three null vectors at some root: next to a singular
    configuration, or on an arm within ~1e-5 of a special structure): q holds every exact
    solution the usable formulations gave and may miss some, so the count is not a complete
    count. reversed: the chain used reads from the tool back. cond: the condition
    estimate of the eigenproblem's leading matrix. formulation: the chain used (FORMULATIONS).
    least_squares: no solution reaches the pose, and q's one row is the least pose error
    found (Levenberg-Marquardt from every eigenvalue), residual its error."""
    q: np.ndarray
    residual: np.ndarray
    degenerate: bool
    reversed: bool
    cond: float
    formulation: str = "as_given"
    least_squares: bool = False

    @property
    def count(self):
        """The number of solutions (0 for a least-squares answer)."""
        return 0 if self.least_squares else len(self.q)


class General6RStack(NamedTuple):
    """The solutions of a stack of N poses: q (N, 16, 6), NaN past each pose's count;
    count (N,); degenerate (N,) as in General6RSolutions."""
    q: np.ndarray
    count: np.ndarray
    degenerate: np.ndarray


class General6RSolver:
    """The general 6R solver of one arm (its tables built once): ik(R, p) for one pose,
    ik_stack(R, p) for (N, 3, 3) and (N, 3)."""

    def __init__(self, kin):
        if not isinstance(kin, Kinematics):
            raise TypeError(f"`kin` must be a geoik.Kinematics, got {type(kin).__name__}")
        if kin.dof != 6:
            raise ValueError(f"`kin` must have 6 joints, got {kin.dof}")
        self.kin = kin
        self._solver = _general_6r.General6R(kin.H, kin.P, kin.R_6T)

    def ik(self, R, p):
        R = v.fixed(R, "R", (3, 3))
        v.check_finite(R, "R")
        v.rotations(R[None], "R")
        p = v.fixed(p, "p", (3,))
        v.check_finite(p, "p")
        q, residual, reversed_, degenerate, cond, form, ls = self._solver.ik(R, p)
        return General6RSolutions(q, residual, bool(degenerate), bool(reversed_), float(cond),
                                  FORMULATIONS[form], bool(ls))

    def ik_stack(self, R, p):
        R, _ = v.stacked(R, "R", (3, 3))
        p, _ = v.stacked(p, "p", (3,))
        if len(R) != len(p):
            raise ValueError(f"`R` and `p` must hold as many poses, got {len(R)} and {len(p)}")
        v.rotations(R, "R")
        return General6RStack(*self._solver.ik_stack(R, p))


class CheckedPath:
    """A Robot solver with no compiled one-pose call: Robot.ik checks every pose and calls
    the solver's ik."""

    @staticmethod
    def ik_one(R, p, branch):
        return None

    @staticmethod
    def fast_ik(robot, result_type):
        return robot._ik_checked


class RobotSolver:
    """Robot's solver (the calls Robot makes of a family's compiled solver) for a 6R arm no
    family covers: every pose's solutions in max_solutions = 16 rows, sorted, then NaN rows,
    flagged; where no solution reaches the pose, the least-squares one, flagged. Its rows are
    solutions, not branches (they reorder from pose to pose), so branch= is refused. One pose
    reaches C++ in one step (fast_ik: Robot.ik's builtin, bindings/fast_ik.hpp)."""

    def __init__(self, kin):
        self._solver = _general_6r.RobotGeneral6R(kin.H, kin.P, kin.R_6T, v.ROTATION_TOL,
                                                  EXACT_TOL)

    def ik_one(self, R, p, branch):
        if branch >= 0:
            raise ValueError(_NO_BRANCH)
        return self._solver.ik_one(R, p)

    def fast_ik(self, robot, result_type):
        return self._solver.fast_ik(robot, result_type)

    def ik(self, R, p, valid, threads, branch):
        if branch >= 0:
            raise ValueError(_NO_BRANCH)
        return self._solver.robot_ik(R, p, valid, threads)


_NO_BRANCH = ("`branch` is for arms a family solves; this arm is solved by the general 6R "
              "method, whose rows are its solutions sorted by angle (they are not branches): "
              "call ik(R, p)")


def general_6r_ik(kin, R, p):
    """Every IK solution of the revolute 6R arm kin at the tool pose (R (3, 3), p (3,)), by
    Raghavan and Roth's elimination as a 24x24 eigenproblem, each refined to the exact
    kinematics: General6RSolutions (q, residual, degenerate, reversed, cond). For many poses
    of one arm, General6RSolver(kin) builds the arm's tables once."""
    return General6RSolver(kin).ik(R, p)
