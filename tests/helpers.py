"""Shared test helpers: random cases and the reference twin of a robot."""

import numpy as np

import geoik
from geoik import reference as ref


def random_unit(rng, n=None):
    x = rng.normal(size=(3,) if n is None else (n, 3))
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def random_q(rng, n):
    return rng.uniform(-np.pi, np.pi, size=(n, 6))


def reference_kin(robot):
    return ref.Kinematics(robot.kin.H, robot.kin.P, robot.kin.R_6T)


ALL_ROBOTS = geoik.robots(kind="dh")  # the UR presets (UR-specific tests); tests/test_presets.py covers the rest


def perturbed_kin(kin, rng, angle_deg=0.2, length=2e-3):
    """kin as a factory calibration leaves it: each axis tilted by a Gaussian angle_deg
    about a random perpendicular, each displacement moved by Gaussian length (m)."""
    H, P = kin.H.copy(), kin.P + rng.normal(scale=length, size=kin.P.shape)
    for j in range(H.shape[1]):
        tilt = np.cross(H[:, j], random_unit(rng))
        tilt *= np.deg2rad(rng.normal(scale=angle_deg)) / np.linalg.norm(tilt)
        H[:, j] = geoik.kinematics.rot_stack(tilt / np.linalg.norm(tilt),
                                             np.linalg.norm(tilt)) @ H[:, j]
    return geoik.Kinematics(H, P, kin.R_6T)
