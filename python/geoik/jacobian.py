"""The geometric Jacobian of a 6R arm and the measures of how close q is to a singularity."""

import numpy as np

from . import _validate as v
from .kinematics import rot_stack


def frames(kin, q):
    """Joint axes and origins in the base frame at q (..., 6): h (..., 6, 3) and p (..., 6, 3),
    and the tool point p_0T (..., 3)."""
    q = np.asarray(q)
    R = np.broadcast_to(np.eye(3), q.shape[:-1] + (3, 3))
    p = np.broadcast_to(kin.P[:, 0], q.shape[:-1] + (3,))
    h_out, p_out = [], []
    for i in range(6):
        h_out.append(R @ kin.H[:, i])
        p_out.append(p)
        R = R @ rot_stack(kin.H[:, i], q[..., i])
        p = p + R @ kin.P[:, i + 1]
    return np.stack(h_out, axis=-2), np.stack(p_out, axis=-2), p


def jacobian(kin, q):
    """J (..., 6, 6) at q (6,) or (..., 6): rows 0-2 the tool point's linear velocity, rows
    3-5 the angular velocity, both in the base frame, per unit joint rate; column i is
    [h_i x (p_0T - p_i); h_i]."""
    q, leading = v.stacked(q, "q", (6,))
    h, p, p_T = frames(kin, q)
    linear = np.cross(h, p_T[:, None, :] - p)
    J = np.concatenate([linear, h], axis=-1).swapaxes(-1, -2)
    return J.reshape(leading + (6, 6))


def singular_measures(kin, q):
    """Signed distances of q (N, 6) from the three singularities of a UR-style arm, each
    (N,), zero exactly there and changing sign across it:
    - wrist: (h2 x h6).h5, the sine of the angle between axes 2 and 6 (q5 = 0 or pi);
    - elbow: the sine of the angle from the upper arm to the forearm about axis 2 (the arm
      stretched or folded);
    - shoulder: the wrist centre's distance (m) from the plane of axes 1 and 2, signed.
    Their signs also tell the configuration apart: each pair of IK branches is separated by
    one of these singularities."""
    h, p, _ = frames(kin, q)
    h2 = h[:, 1]
    wrist = np.sum(np.cross(h2, h[:, 5]) * h[:, 4], axis=-1)
    perp = lambda x: x - np.sum(x * h2, axis=-1)[:, None] * h2
    upper, fore = perp(p[:, 2] - p[:, 1]), perp(p[:, 3] - p[:, 2])
    elbow = np.sum(np.cross(upper, fore) * h2, axis=-1) / np.maximum(
        np.linalg.norm(upper, axis=-1) * np.linalg.norm(fore, axis=-1), 1e-300)
    normal = np.cross(h[:, 0], h2)
    normal /= np.linalg.norm(normal, axis=-1)[:, None]
    shoulder = np.sum(normal * (p[:, 4] - p[:, 0]), axis=-1)
    return wrist, elbow, shoulder
