"""Pose sets for evaluating a UR-style arm: random, singular, and beyond the reach.

Each generator takes a Robot, a count and a NumPy Generator, and returns a PoseSet. Joint
vectors are drawn uniformly from [-pi, pi]^6 and then constrained:
- wrist:    q5 = 0 or pi (half each): axes 2, 3, 4 and 6 parallel.
- elbow:    the elbow stretched, ||p_23 + R(h2, q3) p_34|| at its maximum (q3 = 0 on a UR).
- shoulder: q2 chosen so that the wrist centre (axes 5 and 6 meet there) lies in the plane of
            axes 1 and 2, where q1's two roots merge.
- beyond:   an elbow-stretched pose with its position pushed `gap` metres further out, along
            from the shoulder, orientation kept: no solution with that orientation comes closer
            than `gap` (see beyond()).
"""

from typing import NamedTuple, Optional

import numpy as np

from ..kinematics import rot_stack
from ..subproblems import sp1, sp4


class PoseSet(NamedTuple):
    name: str
    R: np.ndarray            # (N, 3, 3)
    p: np.ndarray            # (N, 3)
    q: Optional[np.ndarray]  # (N, 6) joints that reach the pose exactly, or None if unreachable
    gap: float = 0.0         # metres beyond the reach (beyond sets only)


def _elbow_stretch(kin):
    """q3 at which ||p_23 + R(h2, q3) p_34|| is largest: p_34 turned towards p_23 about h2."""
    return sp1(kin.P[:, 3], kin.P[:, 2], kin.H[:, 1])[0]


def _uniform(rng, n):
    return rng.uniform(-np.pi, np.pi, (n, 6))


def _set(robot, name, q):
    R, p = robot.fk(q)
    return PoseSet(name, R, p, q)


def random(robot, n, rng):
    return _set(robot, "random", _uniform(rng, n))


def wrist(robot, n, rng):
    q = _uniform(rng, n)
    q[:, 4] = np.where(np.arange(n) % 2 == 0, 0.0, np.pi)
    return _set(robot, "wrist (q5 = 0, pi)", q)


def elbow(robot, n, rng):
    q = _uniform(rng, n)
    q[:, 2] = _elbow_stretch(robot.kin)
    return _set(robot, "elbow (stretched)", q)


def shoulder(robot, n, rng):
    """In UR form axis 2 passes through p_01, so the wrist centre seen from there is
    p_16 = R_12 u with u = p_23 + R_23 p_34 + R_24 p_45 (p_12 = p_56 = 0), and it lies in the
    plane of axes 1 and 2 when (h1 x h2)^T R(h2, q2) u = 0: Subproblem 4 for q2."""
    H, P = robot.kin.H, robot.kin.P
    h1, h2 = H[:, 0], H[:, 1]
    q = _uniform(rng, n)
    R_23, R_24 = rot_stack(h2, q[:, 2]), rot_stack(h2, q[:, 2] + q[:, 3])
    u = P[:, 2] + R_23 @ P[:, 3] + R_24 @ P[:, 4]
    normal = np.cross(h1, h2)
    normal /= np.linalg.norm(normal)
    for i in range(n):
        roots, _ = sp4(normal, u[i], h2, 0.0)  # exact whenever u is not along h2
        q[i, 1] = roots[i % len(roots)]
    return _set(robot, "shoulder (wrist centre in plane of axes 1, 2)", q)


def beyond(robot, n, rng, gap):
    """Poses whose wrist centre is `gap` metres outside every wrist centre the arm can reach.

    In UR form the wrist centre w (axes 5 and 6 meet there) lies, for each q1, in the plane
    normal to axis 2 at offset c = h2^T (p_23 + p_34 + p_45) from the shoulder s = p_01, within
    rho = max ||p_23 + R_23 p_34||_perp + ||p_45||_perp of the point s + c h2: the union over
    q1 is within the ball of radius sqrt(rho^2 + c^2) about s. An elbow-stretched arm whose
    wrist offset also points along the arm reaches that sphere; moving the pose gap further
    out from s (orientation kept) leaves every solution with exact orientation at least gap
    from the position, since the tool moves with w.
    """
    H, P = robot.kin.H, robot.kin.P
    h2 = H[:, 1]
    q = _uniform(rng, n)
    q[:, 2] = _elbow_stretch(robot.kin)
    arm = P[:, 2] + rot_stack(h2, q[0, 2]) @ P[:, 3]  # joint 2 -> joint 4, in frame 2
    q[:, 3] = sp1(P[:, 4], arm, h2)[0] - q[:, 2]               # p_45 turned along the arm
    R, p = robot.fk(q)
    w = p - np.einsum("nij,j->ni", R @ robot.kin.R_6T.T, P[:, 6])  # wrist centres
    out = w - P[:, 0]
    out /= np.linalg.norm(out, axis=1)[:, None]
    return PoseSet(f"beyond reach by {gap:g} m", R, p + gap * out, None, gap)


def standard_sets(robot, n, seed):
    """The evaluation's singular and boundary sets, n poses each, reproducible from seed."""
    rng = np.random.default_rng(seed)
    return [wrist(robot, n, rng), elbow(robot, n, rng), shoulder(robot, n, rng),
            beyond(robot, n, rng, 1e-3), beyond(robot, n, rng, 0.1)]
