"""What IK returns: named tuples of arrays, so results unpack as (q, is_ls, ...) and also
read by name."""

from typing import NamedTuple

import numpy as np


class IKSolutions(NamedTuple):
    """All IK solutions of one pose or a stack: q (..., 8, 6) in rad, is_ls (..., 8).

    Solution 4*b1 + 2*b5 + b3 takes root b1 of q1, b5 of q5 and b3 of q3. A subproblem with
    only a least-squares root fills both of its branches with it, and those solutions have
    is_ls = True: they minimise the subproblem's residual but do not reach the pose.
    With on_invalid="nan", an invalid pose's 8 rows are NaN and flagged; `valid` says which.
    """
    q: np.ndarray
    is_ls: np.ndarray

    @property
    def valid(self):
        """(...) bool: False where the pose was invalid and not solved (on_invalid="nan")."""
        return ~np.isnan(self.q[..., 0, 0])


class IKChoice(NamedTuple):
    """The solution chosen for each pose: q (..., 6) rad (2pi-shifted within the limits),
    is_ls (...), branch (...) (-1 if none), distance (...) to the seed (inf if none)."""
    q: np.ndarray
    is_ls: np.ndarray
    branch: np.ndarray
    distance: np.ndarray


class IKAll(NamedTuple):
    """Every solution of one pose within the limits, 2pi variants included: q (M, 6),
    is_ls (M,), branch (M,) (the ik branch each came from)."""
    q: np.ndarray
    is_ls: np.ndarray
    branch: np.ndarray


class IKSolution(NamedTuple):
    """One branch's IK solution of one pose or a stack: q (..., 6) rad, is_ls (...)."""
    q: np.ndarray
    is_ls: np.ndarray

    @property
    def valid(self):
        """(...) bool: False where the pose was invalid and not solved (on_invalid="nan")."""
        return ~np.isnan(self.q[..., 0])
