"""What the Python Robot knows of the UR family beyond its C++ solver: the signed singular
measures and the configuration names they give, the wrist-singular family of solutions
(q5 = 0: q14 and q6 free up to their sum) searched near a seed, and on a nearly UR arm the
exact solutions that family splits into."""

import numpy as np

from . import _core
from .kinematics import rot
from .metrics import wrapped
from .wrist import nearest_member

READY_POSE = np.deg2rad([0.0, -90.0, 90.0, -90.0, -90.0, 0.0])  # UR's usual "ready" pose
WRIST_NEAR = 0.1     # |sin q5| under which a near arm's ik_all searches a branch's wrist family
FAMILY_STARTS = 16   # starts along each such family


def measures(kin, q):
    """(wrist, elbow, shoulder) signed measures of q (N, 6) on UR-form kin, each (N,): zero at
    that singularity, changing sign across it (geoik::ur_measures)."""
    m = _core.ur_measures(kin.H, kin.P, kin.R_6T, np.ascontiguousarray(q, dtype=float))
    return m[:, 0], m[:, 1], m[:, 2]


def configuration(kin, q):
    """Names "shoulder front|back, elbow up|down, wrist down|up" of q (N, 6), by the signs of
    the measures, named after UR's ready pose (0, -90, 90, -90, -90, 0) deg, which is
    "shoulder front, elbow up, wrist down"; "... singular" exactly at a singularity."""
    ready = [m[0] for m in measures(kin, READY_POSE[None])]
    parts = []
    for m, r, (same, other), name in zip(measures(kin, q), ready,
                                         (("down", "up"), ("up", "down"), ("front", "back")),
                                         ("wrist", "elbow", "shoulder")):
        word = np.where(np.sign(m) == np.sign(r), same, other)
        parts.append(np.where(m == 0, f"{name} singular", np.char.add(name + " ", word)))
    wrist, elbow, shoulder = parts
    return np.char.add(np.char.add(np.char.add(shoulder, ", "), np.char.add(elbow, ", ")), wrist)


def toward_seed(robot, poses, Q, is_ls, seed, distance):
    """Q (N, 8, 6) with each wrist-singular exact solution replaced by the member of its
    family nearest the seed (N, 6) by distance(q, i) (geoik.wrist); poses() gives the poses
    (R (N, 3, 3), p (N, 3)), asked for only when some solution is singular."""
    wrist = np.abs(measures(robot.nominal, Q.reshape(-1, 6))[0]).reshape(Q.shape[:2])
    singular = (wrist <= 1e-6) & ~is_ls
    if not singular.any():
        return Q
    R, p = poses()
    Q = Q.copy()
    for i, b in zip(*np.nonzero(singular)):
        Q[i, b] = nearest_member(robot.nominal, R[i], p[i], Q[i, b], seed[i],
                                 lambda q, i=i: distance(q, i))
    return Q


def near_starts(robot, q_sol):
    """Starts for a nearly UR arm's ik_all: where a solution has |sin q5| < WRIST_NEAR, the
    nominal model's wrist family through it (q4 and q6 turning against each other, the pose
    unchanged at q5 = 0) at FAMILY_STARTS points. Returns (starts (K, 6), branch of each)."""
    near = [b for b in range(len(q_sol)) if abs(np.sin(q_sol[b, 4])) < WRIST_NEAR]
    h4, h5, h6 = robot.nominal.H[:, 3], robot.nominal.H[:, 4], robot.nominal.H[:, 5]
    t = np.linspace(-np.pi, np.pi, FAMILY_STARTS, endpoint=False)
    starts, labels = [np.zeros((0, 6))], []
    for b in near:
        q = q_sol[b]
        # At q5 = 0 (or pi) axis 6 lies along +-axis 4: q4 + s t, q6 - t keep the pose.
        s = np.sign(h4 @ rot(h5, q[4]) @ h6)
        family = np.repeat(q[None], len(t), axis=0)
        family[:, 3] += s * t
        family[:, 5] -= t
        starts.append(family)
        labels += [b] * len(t)
    return np.concatenate(starts), labels


def distinct(candidates, known, tol):
    """The indices of the rows of candidates (K, 6) farther than tol (rad, any joint modulo
    2pi) from every row of known and from each other."""
    rows, index = list(known), []
    for k, q in enumerate(candidates):
        if all(np.abs(wrapped(q - r)).max() >= tol for r in rows):
            rows.append(q)
            index.append(k)
    return index
