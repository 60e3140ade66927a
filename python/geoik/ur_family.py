"""What the Python Robot knows of the UR family beyond its C++ solver and the shared measures
(arm_measures): the configuration names, and the wrist-singular family of solutions (q5 = 0:
q14 and q6 free up to their sum) searched near a seed."""

import numpy as np

from . import arm_measures
from .arm_measures import distinct, near_starts  # noqa: F401  (the hooks Robot calls)
from .wrist import nearest_members

READY_POSE = np.deg2rad([0.0, -90.0, 90.0, -90.0, -90.0, 0.0])  # UR's usual "ready" pose
WORDS = (("wrist", "down", "up"), ("elbow", "up", "down"), ("shoulder", "front", "back"))


def measures(kin, q):
    """(wrist, elbow, shoulder) signed measures of q (N, 6) on UR-form kin, each (N,)."""
    return arm_measures.measures("ur", kin, q)


def configuration(kin, q):
    """Names "shoulder front|back, elbow up|down, wrist down|up" of q (N, 6), by the signs of
    the measures, named after UR's ready pose (0, -90, 90, -90, -90, 0) deg, which is
    "shoulder front, elbow up, wrist down"; "... singular" exactly at a singularity."""
    reference = [m[0] for m in measures(kin, READY_POSE[None])]
    return arm_measures.named("ur", kin, q, reference, WORDS)


def toward_seed(robot, poses, Q, is_ls, seed, distance):
    """Q (N, 8, 6) with each wrist-singular exact solution replaced by the member of its
    family nearest the seed (N, 6) by distance(q, i) (q (K, L, 6) and poses i (K, 1): (K, L);
    geoik.wrist), all at once; poses() gives the poses (R (N, 3, 3), p (N, 3)), asked for
    only when some solution is singular."""
    wrist = np.abs(measures(robot.nominal, Q.reshape(-1, 6))[0]).reshape(Q.shape[:2])
    singular = (wrist <= 1e-6) & ~is_ls
    if not singular.any():
        return Q
    R, p = poses()
    i, b = np.nonzero(singular)
    Q = Q.copy()
    member = nearest_members(robot.nominal, R[i], p[i], Q[i, b], seed[i],
                             lambda q: distance(q, i[:, None]))
    # The family is exact where q5 is 0 exactly; beside it (|sin q5| up to 1e-6 counts as
    # singular) a member is off the pose by about sin q5 times its move, so it is refined on
    # the arm (a few Newton steps) and kept where that converges.
    q, converged = robot._refine(R[i], p[i], member)
    Q[i[converged], b[converged]] = q[converged]
    return Q
