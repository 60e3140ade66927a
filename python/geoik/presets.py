"""The presets: the Universal Robots arms from UR's nominal DH, as Robot; and UR's DH, nominal
and as a factory calibration leaves it."""

import numpy as np

from . import _core
from . import limits as lim
from .kinematics import Kinematics
from .arm import Robot


def _check_name(name):
    if name not in robots():
        raise ValueError(f"unknown robot {name!r}; the presets are {', '.join(robots())}")


def robots():
    """Names of the presets: the Universal Robots arms."""
    return list(_core.ur_models())


BASE_LINK = np.diag([-1.0, -1.0, 1.0, 1.0])  # ROS base_link <- UR Base: pi about z


def robot(name, base="ur"):
    """A preset Robot by name (see robots()): UR's nominal DH, tool = the flange (DH frame
    6, ROS tool0), the ROS description's joint limits (+-2pi, the elbow +-pi, joint 6
    continuous on the UR3 and UR3e). base: "ur" (UR's Base frame, as the teach pendant and
    URScript use) or "ros" (ROS's base_link: UR's Base turned by pi about z)."""
    _check_name(name)
    if base not in ("ur", "ros"):
        raise ValueError(f"`base` must be 'ur' or 'ros', got {base!r}")
    (H, P, R_6T), _ = _core.ur_model(name)
    arm = Robot(Kinematics(H, P, R_6T), limits=lim.preset_limits(name), name=name)
    return arm.with_base(BASE_LINK) if base == "ros" else arm


def ur_dh(name):
    """UR's published DH lengths of a preset: {"d1", "a2", "a3", "d4", "d5", "d6"} in metres."""
    _check_name(name)
    return _core.ur_model(name)[1]


UR_ALPHA = np.array([np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0])  # every UR's DH alpha


def nominal_dh(name):
    """UR's published DH of a preset: (alpha, a, d), each (6,), rad and metres."""
    dh = ur_dh(name)
    return (UR_ALPHA.copy(), np.array([0.0, dh["a2"], dh["a3"], 0.0, 0.0, 0.0]),
            np.array([dh["d1"], 0.0, 0.0, dh["d4"], dh["d5"], dh["d6"]]))


def perturbed_dh(name, rng, alpha_deg=0.2, length=2e-3, theta_deg=0.1):
    """A preset's DH as a factory calibration leaves it: Gaussian errors of alpha_deg in
    alpha, length (m) in a and d, theta_deg in the joint offsets. Returns (alpha, a, d,
    theta) for Robot.from_dh; tests and the evaluation make their calibrations with it."""
    alpha, a, d = nominal_dh(name)
    return (alpha + np.deg2rad(rng.normal(scale=alpha_deg, size=6)),
            a + rng.normal(scale=length, size=6), d + rng.normal(scale=length, size=6),
            np.deg2rad(rng.normal(scale=theta_deg, size=6)))


__all__ = ["nominal_dh", "perturbed_dh", "robot", "robots", "ur_dh"]
