"""What the Python Robot shares between the families whose shoulder, elbow and wrist come
from separate subproblems (the UR and spherical-wrist families): the signed singular
measures (geoik::arm_measures), configuration names from their signs, and the starts that
search a near arm's wrist singularity for the solutions it splits into."""

import numpy as np

from . import _core
from .kinematics import rot
from .metrics import wrapped

WRIST_NEAR = 0.1     # |wrist measure| under which a near arm's ik_all searches a wrist family
FAMILY_STARTS = 16   # starts along each such family


def measures(family, kin, q):
    """(wrist, elbow, shoulder) signed measures of q (N, 6) on kin in the family's form, each
    (N,): zero at that singularity, changing sign across it (geoik::arm_measures)."""
    m = _core.measures(family, kin.H, kin.P, kin.R_6T, np.ascontiguousarray(q, dtype=float))
    return m[:, 0], m[:, 1], m[:, 2]


def named(family, kin, q, reference, words):
    """Configuration names of q (N, 6): for each measure (wrist, elbow, shoulder), words[k] =
    (part, same, other) gives "part same" where the measure has the sign of reference[k],
    "part other" where it has the other, "part singular" where it is 0; joined shoulder
    first: "shoulder front, elbow up, wrist down"."""
    parts = []
    for m, r, (part, same, other) in zip(measures(family, kin, q), reference, words):
        word = np.where(np.sign(m) == np.sign(r), same, other)
        parts.append(np.where(m == 0, f"{part} singular", np.char.add(part + " ", word)))
    wrist, elbow, shoulder = parts
    return np.char.add(np.char.add(np.char.add(shoulder, ", "), np.char.add(elbow, ", ")), wrist)


def near_starts(robot, q_sol):
    """Starts for a near arm's ik_all: where a solution's wrist measure is under WRIST_NEAR,
    the nominal model's wrist family through it (q4 and q6 turning against each other, which
    leaves the pose unchanged at the singularity, where axis 6 lies along +-axis w) at
    FAMILY_STARTS points. Returns (starts (K, 6), branch of each)."""
    family = robot.family.name
    wrist = measures(family, robot.nominal, q_sol)[0]
    near = [b for b in range(len(q_sol)) if abs(wrist[b]) < WRIST_NEAR]
    H = robot.nominal.H
    t = np.linspace(-np.pi, np.pi, FAMILY_STARTS, endpoint=False)
    starts, labels = [np.zeros((0, 6))], []
    for b in near:
        q = q_sol[b]
        # Axis 6 turned by q5, seen from frame 4, along +-h4: q4 + s t, q6 - t keep the pose.
        s = np.sign(H[:, 3] @ rot(H[:, 4], q[4]) @ H[:, 5])
        members = np.repeat(q[None], len(t), axis=0)
        members[:, 3] += s * t
        members[:, 5] -= t
        starts.append(members)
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
