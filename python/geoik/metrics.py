"""Error measures for IK results: wrapped joint differences and orientation error."""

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
