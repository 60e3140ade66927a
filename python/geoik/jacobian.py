"""The geometric Jacobian of a 6R or 7R arm (the UR family's singular measures:
geoik::ur_measures; the 7R search's polish: sew_search.py)."""

import numpy as np

from . import _validate as v
from .kinematics import rot_stack


def frames(kin, q):
    """Joint axes and origins in the base frame at q (..., n), n = kin.dof: h (..., n, 3) and
    p (..., n, 3), and the tool point p_0T (..., 3)."""
    q = np.asarray(q)
    R = np.broadcast_to(np.eye(3), q.shape[:-1] + (3, 3))
    p = np.broadcast_to(kin.P[:, 0], q.shape[:-1] + (3,))
    h_out, p_out = [], []
    for i in range(kin.dof):
        h_out.append(R @ kin.H[:, i])
        p_out.append(p)
        R = R @ rot_stack(kin.H[:, i], q[..., i])
        p = p + R @ kin.P[:, i + 1]
    return np.stack(h_out, axis=-2), np.stack(p_out, axis=-2), p


def jacobian(kin, q):
    """J (..., 6, n) at q (n,) or (..., n), n = kin.dof: rows 0-2 the tool point's linear
    velocity, rows 3-5 the angular velocity, both in the base frame, per unit joint rate;
    column i is [h_i x (p_0T - p_i); h_i]."""
    q, leading = v.stacked(q, "q", (kin.dof,))
    h, p, p_T = frames(kin, q)
    linear = np.cross(h, p_T[:, None, :] - p)
    J = np.concatenate([linear, h], axis=-1).swapaxes(-1, -2)
    return J.reshape(leading + (6, kin.dof))
