"""The Universal Robots presets: UR's nominal DH of every model, as URRobot."""

import numpy as np

from . import _core
from . import limits as lim
from .kinematics import Kinematics
from .ur_robot import URRobot


def _check_name(name):
    if name not in robots():
        raise ValueError(f"unknown robot {name!r}; the presets are {', '.join(robots())}")


def robots():
    """Names of the presets: the Universal Robots arms."""
    return list(_core.ur_models())


BASE_LINK = np.diag([-1.0, -1.0, 1.0, 1.0])  # ROS base_link <- UR Base: pi about z


def robot(name, base="ur"):
    """A preset URRobot by name (see robots()): UR's nominal DH, tool = the flange (DH frame
    6, ROS tool0), the ROS description's joint limits (+-2pi, the elbow +-pi, joint 6
    continuous on the UR3 and UR3e). base: "ur" (UR's Base frame, as the teach pendant and
    URScript use) or "ros" (ROS's base_link: UR's Base turned by pi about z)."""
    _check_name(name)
    if base not in ("ur", "ros"):
        raise ValueError(f"`base` must be 'ur' or 'ros', got {base!r}")
    (H, P, R_6T), _ = _core.ur_model(name)
    arm = URRobot(Kinematics(H, P, R_6T), name=name, limits=lim.preset_limits(name))
    return arm.with_base(BASE_LINK) if base == "ros" else arm


def ur_dh(name):
    """UR's published DH lengths of a preset: {"d1", "a2", "a3", "d4", "d5", "d6"} in metres."""
    _check_name(name)
    return _core.ur_model(name)[1]


__all__ = ["robot", "robots", "ur_dh"]
