"""A near-family arm made whole: the solutions its nominal family's branches do not lead to.

A calibrated UR is exactly a general 6R. Away from its singularities its solutions are the
nominal model's 8 branches carried to the exact model (geoik::NearFamilySolver); next to the
wrist singularity the exact model's solutions need not follow the branches (a branch's
refinement ends flagged, or lands on another's solution) and it can have more than 8 (up to
12 measured on a calibrated UR5e at q5 = 0). There the general 6R method
(geoik::General6R) solves the exact model and its solutions that no branch row holds are
added after the branches.
"""

import numpy as np

from . import _general_6r
from .general_6r_solver import EXACT_TOL, CheckedPath
from .metrics import wrapped

ROWS = 16         # a general 6R has up to 16 solutions
SAME_TOL = 1e-7   # rad: a solution this close (every joint, modulo 2pi) to a branch row is it
WRIST_BAND = 0.05  # |wrist measure| (sin of the wrist's angle) below which a pose is also solved
NEARLY = 1e-3     # a flagged branch this close to its pose (position over the arm's size, or
                  # rad) nearly reaches it (NearFamilySolver's own test of out of reach)


class NearRobotSolver(CheckedPath):
    """Robot's solver for a near-family arm: rows 0 to M - 1 the family's branches on the exact
    model (the near solver's, unchanged: ik(..., branch=b) gives the same), rows M to 15 the
    exact solutions no branch row holds, sorted as the general method sorts them, then NaN
    rows, flagged. They are sought where they can exist:
    - a flagged branch nearly reaches its pose (within NEARLY, or the arm's gap to its family
      where that is larger: the calibration moves a branch's least-squares end about so far);
    - a branch row, exact or flagged, lies within WRIST_BAND of the wrist singularity (wrist(q)
      -> (K,), the family's wrist measure on the nominal model); a flagged one may be the side
      whose solutions went astray;
    - the exact rows are odd in number: a 6R arm's real solutions come in pairs but at a
      double root (the 16th-degree polynomial's complex roots pair up), so one is missing.
    A pose none of these holds for is not searched.
    No one-pose fast path (CheckedPath): a pose's answer must not depend on the call."""

    def __init__(self, near, kin, family_rows, wrist, gap):
        self._near = near
        self._nearly = max(NEARLY, gap)
        self._general = _general_6r.General6R(kin.H, kin.P, kin.R_6T)
        self._M = family_rows
        self._size = self._general.size
        self._wrist = wrist
        self.ik_refined = near.ik_refined

    def ik(self, R, p, valid, threads, branch):
        M = self._M
        if 0 <= branch < M:
            return self._near.ik(R, p, valid, threads, branch)
        Q_b, ls_b, pos, ori = self._near.ik_refined(R, p, valid, threads, -1)[:4]
        n = len(Q_b)
        Q = np.full((n, ROWS, 6), np.nan)
        is_ls = np.ones((n, ROWS), dtype=bool)
        Q[:, :M], is_ls[:, :M] = Q_b, ls_b
        exact = ~ls_b
        # A flagged branch that nearly reaches the pose stalled, left its branch or found
        # another's solution: a solution may be missing there. One far from it is beyond reach.
        near = ls_b & (np.maximum(pos / self._size, ori) < self._nearly)
        search = near.any(axis=1) | (exact.sum(axis=1) % 2 == 1)
        if self._wrist is not None:
            w = np.abs(self._wrist(np.nan_to_num(Q_b.reshape(-1, 6)))).reshape(n, M)
            search |= (np.isfinite(Q_b).all(axis=-1) & (w < WRIST_BAND)).any(axis=1)
        at = np.nonzero(search)[0]
        if at.size:
            G, g_ls = self._general.robot_ik(np.ascontiguousarray(R[at]),
                                             np.ascontiguousarray(p[at]), None, threads,
                                             EXACT_TOL)
            gap = np.abs(wrapped(G[:, :, None] - Q_b[at][:, None])).max(axis=-1)  # (k, 16, M)
            held = (np.where(exact[at][:, None], gap, np.inf) < SAME_TOL).any(axis=-1)
            new = ~g_ls & ~held
            row = M + np.cumsum(new, axis=1) - 1
            k, j = np.nonzero(new & (row < ROWS))
            Q[at[k], row[k, j]] = G[k, j]
            is_ls[at[k], row[k, j]] = False
        if branch >= M:
            return Q[:, branch], is_ls[:, branch]
        return Q, is_ls
