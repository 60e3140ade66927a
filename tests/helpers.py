"""Shared test helpers: wrapped angle differences, orientation error, random cases."""

import numpy as np

import geoik
from geoik import reference as ref


def wrapped(x):
    """Angle differences wrapped to [-pi, pi]."""
    return (np.asarray(x) + np.pi) % (2 * np.pi) - np.pi


def rotation_angle(R_a, R_b):
    """Angle (rad) of R_a^T R_b, from atan2 (accurate near 0, unlike acos)."""
    M = np.swapaxes(R_a, -1, -2) @ R_b
    s = 0.5 * np.linalg.norm(np.stack([M[..., 2, 1] - M[..., 1, 2], M[..., 0, 2] - M[..., 2, 0],
                                       M[..., 1, 0] - M[..., 0, 1]], axis=-1), axis=-1)
    c = 0.5 * (np.trace(M, axis1=-2, axis2=-1) - 1.0)
    return np.arctan2(s, c)


def random_unit(rng, n=None):
    x = rng.normal(size=(3,) if n is None else (n, 3))
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def random_q(rng, n):
    return rng.uniform(-np.pi, np.pi, size=(n, 6))


def reference_kin(robot):
    return ref.Kinematics(robot.kin.H, robot.kin.P, robot.kin.R_6T)


ALL_ROBOTS = geoik.robots()
