"""Pose formats: UR's [x, y, z, rx, ry, rz] with a rotation vector, and 4x4 transforms."""

import numpy as np

from . import _validate as v


def _hat(w):
    z = np.zeros(w.shape[:-1])
    return np.stack([np.stack([z, -w[..., 2], w[..., 1]], -1),
                     np.stack([w[..., 2], z, -w[..., 0]], -1),
                     np.stack([-w[..., 1], w[..., 0], z], -1)], -2)


def rotvec_to_matrix(r):
    """Rotation matrices (..., 3, 3) from rotation vectors r (..., 3) (axis times angle, rad)."""
    r = np.asarray(r, dtype=float)
    theta = np.linalg.norm(r, axis=-1)[..., None, None]
    K = _hat(r)
    small = theta < 1e-4  # sin(t)/t and (1 - cos t)/t^2 by their series there
    t2 = theta * theta
    a = np.where(small, 1 - t2 / 6 + t2 * t2 / 120, np.sin(theta) / np.where(small, 1, theta))
    b = np.where(small, 0.5 - t2 / 24 + t2 * t2 / 720,
                 (1 - np.cos(theta)) / np.where(small, 1, t2))
    return np.eye(3) + a * K + b * (K @ K)


def matrix_to_rotvec(R):
    """Rotation vectors (..., 3), angle in [0, pi], of rotation matrices R (..., 3, 3).

    The angle comes from atan2 of the skew part's norm and the trace (accurate at 0 and pi);
    the axis from the skew part, or near pi (where that vanishes) from the column of
    R + R^T - (tr - 1) I with the largest norm, signed by the skew part."""
    R = np.asarray(R, dtype=float)
    w = 0.5 * np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0],
                        R[..., 1, 0] - R[..., 0, 1]], -1)
    s = np.linalg.norm(w, axis=-1)
    c = 0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1)
    theta = np.arctan2(s, c)
    # Away from pi: axis = w / sin(theta), so r = w theta / s (-> w as theta -> 0).
    scale = np.where(s > 1e-12, theta / np.where(s > 1e-12, s, 1), 1.0)
    r = w * scale[..., None]
    near_pi = c < -0.99
    if np.any(near_pi):
        B = R[near_pi] + np.swapaxes(R[near_pi], -1, -2) - \
            (2 * c[near_pi])[:, None, None] * np.eye(3)  # = 2 (1 - cos) k k^T
        cols = np.linalg.norm(B, axis=-2)
        j = np.argmax(cols, axis=-1)
        k = np.take_along_axis(B, j[:, None, None], axis=-1)[..., 0] / cols[np.arange(len(j)), j][:, None]
        sign = np.where(np.sum(k * w[near_pi], axis=-1) < 0, -1.0, 1.0)
        r[near_pi] = (sign * theta[near_pi])[:, None] * k
    return r


def pose_from_rotvec(x):
    """4x4 transforms (..., 4, 4) from UR poses x (..., 6) = [x, y, z, rx, ry, rz] (m, rad)."""
    a, leading = v.stacked(x, "x", (6,))
    T = np.zeros((len(a), 4, 4))
    T[:, :3, :3] = rotvec_to_matrix(a[:, 3:])
    T[:, :3, 3] = a[:, :3]
    T[:, 3, 3] = 1.0
    return T.reshape(leading + (4, 4))


def pose_to_rotvec(T):
    """UR poses (..., 6) = [x, y, z, rx, ry, rz] from transforms T (..., 4, 4); the rotation
    vector's angle is in [0, pi]."""
    a, leading = v.stacked(T, "T", (4, 4))
    v.rotations(np.ascontiguousarray(a[:, :3, :3]), "T[..., :3, :3]")
    out = np.concatenate([a[:, :3, 3], matrix_to_rotvec(a[:, :3, :3])], axis=-1)
    return out.reshape(leading + (6,))


def transform(R, p):
    """4x4 transforms from R (..., 3, 3) and p (..., 3)."""
    R, p = np.asarray(R, dtype=float), np.asarray(p, dtype=float)
    T = np.zeros(R.shape[:-2] + (4, 4))
    T[..., :3, :3], T[..., :3, 3], T[..., 3, 3] = R, p, 1.0
    return T


def rpy(roll, pitch, yaw):
    """URDF's fixed-axis rotation Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                              np.cos(yaw), np.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])
