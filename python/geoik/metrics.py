"""Error measures for IK results: wrapped joint differences, orientation error, closest solution.

Solution stacks may hold rows of NaN where a solver returned fewer solutions than the stack
has room for; every function here treats such rows as absent (infinitely far).
"""

import numpy as np


def wrapped(x):
    """Angle differences wrapped to [-pi, pi)."""
    return (np.asarray(x) + np.pi) % (2 * np.pi) - np.pi


def rotation_angle(R_a, R_b):
    """Angle (rad) of R_a^T R_b, stacked over leading axes. From atan2 of the sine (half the
    skew part's norm) and cosine (from the trace): accurate near 0, where acos is not."""
    M = np.swapaxes(R_a, -1, -2) @ R_b
    s = 0.5 * np.linalg.norm(np.stack([M[..., 2, 1] - M[..., 1, 2], M[..., 0, 2] - M[..., 2, 0],
                                       M[..., 1, 0] - M[..., 0, 1]], axis=-1), axis=-1)
    return np.arctan2(s, 0.5 * (np.trace(M, axis1=-2, axis2=-1) - 1.0))


def joint_distance(Q, q):
    """Euclidean norm of the wrapped difference Q - q over the last axis (rad); a 2pi shift
    of any joint counts as no move."""
    return np.linalg.norm(wrapped(np.asarray(Q) - np.asarray(q)), axis=-1)


def closest(Q, q):
    """The solution nearest q in joint_distance: Q (..., M, 6), q (..., 6) -> (index (...),
    distance (...)). Rows of NaN are skipped; with no finite row, index -1 and distance inf."""
    dist = joint_distance(Q, np.asarray(q)[..., None, :])
    dist = np.where(np.isnan(dist), np.inf, dist)
    index = np.argmin(dist, axis=-1)
    best = np.take_along_axis(dist, index[..., None], axis=-1)[..., 0]
    return np.where(np.isinf(best), -1, index), best


def pose_errors(fk, Q, R, p):
    """Position (m) and orientation (rad) error of every solution's pose against (R, p).

    fk maps q (K, 6) to (R (K, 3, 3), p (K, 3)); Q (N, M, 6), R (N, 3, 3), p (N, 3).
    Returns two (N, M) arrays, NaN where a solution row holds NaN.
    """
    Q = np.asarray(Q)
    n, m = Q.shape[:2]
    pos = np.full((n, m), np.nan)
    ori = np.full((n, m), np.nan)
    ok = np.all(np.isfinite(Q), axis=-1)
    if ok.any():
        R_ik, p_ik = fk(Q[ok])
        rows = np.nonzero(ok)[0]
        pos[ok] = np.linalg.norm(p_ik - p[rows], axis=-1)
        ori[ok] = rotation_angle(R_ik, R[rows])
    return pos, ori
