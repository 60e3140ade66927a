"""Cartesian paths: interpolation between poses, and joint trajectories that follow one
solution continuously along a stack of poses."""

from typing import NamedTuple

import numpy as np

from . import _pose_input as pose_in
from . import _validate as v
from .metrics import wrapped
from .poses import matrix_to_rotvec, rotvec_to_matrix, transform


def _slerp(R0, R1, s):
    """R0 exp(s log(R0^T R1)) for s (n,): the shortest rotation from R0 to R1."""
    r = matrix_to_rotvec(R0.T @ R1)
    return R0 @ rotvec_to_matrix(s[:, None] * r)


def line(T0, T1, n):
    """n poses (n, 4, 4) from T0 to T1: the position along the straight segment, the
    orientation along the shortest rotation, both at uniform steps."""
    T0, T1 = pose_in.transform(T0, "T0"), pose_in.transform(T1, "T1")
    if int(n) != n or n < 2:
        raise ValueError(f"`n` must be an integer >= 2, got {n!r}")
    s = np.linspace(0.0, 1.0, int(n))
    p = T0[:3, 3] + s[:, None] * (T1[:3, 3] - T0[:3, 3])
    return transform(_slerp(T0[:3, :3], T1[:3, :3], s), p)


def arc(T0, T1, via, n):
    """n poses (n, 4, 4) from T0 to T1 whose positions follow the circle through T0's
    position, `via` (3,) and T1's position, at uniform steps of angle; orientation as in
    line. ValueError if the three points are (nearly) on a line."""
    T0, T1 = pose_in.transform(T0, "T0"), pose_in.transform(T1, "T1")
    via = v.fixed(via, "via", (3,))
    if int(n) != n or n < 2:
        raise ValueError(f"`n` must be an integer >= 2, got {n!r}")
    a, b, c = T0[:3, 3], via, T1[:3, 3]
    u, w = b - a, c - a
    normal = np.cross(u, w)
    nn = normal @ normal
    if nn <= 1e-24 * (u @ u) * (w @ w):
        raise ValueError("`via` is on the line through the two positions: no circle")
    # Circumcentre of the triangle a, b, c.
    centre = a + ((u @ u) * np.cross(w, normal) + (w @ w) * np.cross(normal, u)) / (2 * nn)
    k = normal / np.sqrt(nn)
    e0 = a - centre
    e1 = np.cross(k, e0)
    angle_of = lambda x: np.arctan2((x - centre) @ e1, (x - centre) @ e0) % (2 * np.pi)
    total = angle_of(c)  # from a through b (b lies before c going this way round)
    s = np.linspace(0.0, 1.0, int(n))
    t = s * total
    p = centre + np.cos(t)[:, None] * e0 + np.sin(t)[:, None] * e1
    return transform(_slerp(T0[:3, :3], T1[:3, :3], s), p)


class IKPath(NamedTuple):
    """Joint trajectory along a path: q (N, 6) rad (unwrapped: no 2pi jumps), is_ls (N,),
    branch (N,) (ik's branch index at each pose), and event indices: singular (poses at or
    between which the path passes a singularity), unreachable (least-squares poses),
    branch_changes (where ik's branch index changes: roots that swap at a singularity)."""
    q: np.ndarray
    is_ls: np.ndarray
    branch: np.ndarray
    singular: np.ndarray
    unreachable: np.ndarray
    branch_changes: np.ndarray


def follow(robot, R, p, q_start, tol=1e-6):
    """IKPath along poses R (N, 3, 3), p (N, 3) from q_start (6,): at each pose the solution
    nearest the previous joint vector (each joint unwrapped to the 2pi shift nearest its
    previous value), starting with the one nearest q_start. So the trajectory keeps the
    configuration it starts in and is continuous wherever the path is."""
    sol = robot.ik(R, p)
    if sol.q.ndim != 3:
        raise ValueError("`R` and `p` must be stacks (N, 3, 3) and (N, 3) for a path")
    dof = robot.dof
    q_prev = v.fixed(q_start, "q_start", (dof,))
    # Each pose also continues from the previous joint vector, refined on the exact model:
    # at a wrist singularity a whole family reaches the pose and the branch's member may be
    # far from the path's, and a near-family arm has solutions no nominal branch leads to.
    refine_from = robot.refine_from
    n = len(sol.q)
    q = np.empty((n, dof))
    branch = np.empty(n, dtype=int)
    is_ls = sol.is_ls.copy()
    for i in range(n):
        # Each candidate shifted joint by joint towards q_prev, then the nearest one.
        cand = q_prev + wrapped(sol.q[i] - q_prev)
        step = np.linalg.norm(cand - q_prev, axis=1)
        step[np.isnan(step)] = np.inf  # rows that hold no solution
        b = int(np.argmin(step))
        q_c, ok = refine_from(R[i], p[i], q_prev)
        q_c = q_prev + wrapped(q_c - q_prev)
        if ok and np.linalg.norm(q_c - q_prev) < step[b]:
            gap = np.abs(cand - q_c).max(axis=1)
            b = int(np.nanargmin(gap))
            # The branch's closed form where it is that solution (machine precision, where
            # the refinement stops at its tolerance); the refined one where no branch is.
            if not gap[b] < 1e-7:
                cand[b], is_ls[i, b] = q_c, False
        q[i], branch[i], q_prev = cand[b], b, cand[b]
    is_ls = is_ls[np.arange(n), branch]
    at = np.zeros(n, dtype=bool)
    for m in robot.singular_measures(q):  # none for a family without measures
        at |= np.abs(m) <= tol
    crossing = np.zeros(n, dtype=bool)
    crossing[1:] = _sign_changes(robot, q)
    return IKPath(q, is_ls, branch, np.nonzero(at | crossing)[0], np.nonzero(is_ls)[0],
                  np.nonzero(np.diff(branch) != 0)[0] + 1)


def _sign_changes(robot, q):
    """(N - 1,) bool: between poses i - 1 and i a singular measure changes sign: the path
    passed through that singularity without landing on it."""
    change = lambda m: np.sign(m[1:]) * np.sign(m[:-1]) < 0
    out = np.zeros(len(q) - 1, dtype=bool)
    for m in robot.singular_measures(q):
        out |= change(m)
    return out
