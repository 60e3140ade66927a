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
