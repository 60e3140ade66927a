"""The kinematics file of the ROS UR description (config/<model>/default_kinematics.yaml, and
what ur_calibration writes from a robot's own calibration): one URDF joint origin per joint,

    kinematics:
      shoulder:  {x: ..., y: ..., z: ..., roll: ..., pitch: ..., yaw: ...}
      upper_arm: ...   forearm: ...   wrist_1: ...   wrist_2: ...   wrist_3: ...

each the pose of that joint's frame in its parent link's frame (metres; roll, pitch, yaw in
rad, R = Rz(yaw) Ry(pitch) Rx(roll) as URDF defines it); every joint turns about its own z.
The chain is base_link -> (Rz(pi)) base_link_inertia -> shoulder ... wrist_3 -> wrist_3_link,
and the description's tool0 coincides with wrist_3_link.
"""

import numpy as np

from .arm import Robot
from .kinematics import Kinematics
from .poses import rpy

JOINTS = ("shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3")
KEYS = ("x", "y", "z", "roll", "pitch", "yaw")
# The frames a robot can be expressed in: its base ("ur": the controller's Base, the
# description's base and base_link_inertia; "ros": base_link, turned by pi about z) and its
# tool ("tool0": the controller's tool flange, = wrist_3_link; "flange": ROS-Industrial's,
# x out of the flange).
BASES = ("ur", "ros")
TOOLS = ("tool0", "flange")


def _joint_origins(data):
    """The six (x, y, z, roll, pitch, yaw) rows of a parsed kinematics file, checked."""
    if not isinstance(data, dict) or not isinstance(data.get("kinematics"), dict):
        raise ValueError("a ROS kinematics file must hold a mapping `kinematics:` with one "
                         f"entry per joint ({', '.join(JOINTS)})")
    rows = []
    for joint in JOINTS:
        entry = data["kinematics"].get(joint)
        if not isinstance(entry, dict):
            raise ValueError(f"`kinematics.{joint}` is missing: it must map {', '.join(KEYS)} "
                             "to numbers")
        row = []
        for key in KEYS:
            value = entry.get(key)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"`kinematics.{joint}.{key}` must be a number, got "
                                 f"{value!r}")
            if not np.isfinite(value):
                raise ValueError(f"`kinematics.{joint}.{key}` must be finite, got {value!r}")
            row.append(float(value))
        rows.append(row)
    return np.array(rows)


def ros_kinematics(data, base="ur", tool="tool0"):
    """Kinematics (POE, exact) of a parsed ROS kinematics file (the mapping yaml.safe_load
    gives), in the frames base ("ur" or "ros") and tool ("tool0" or "flange")."""
    if base not in BASES:
        raise ValueError(f"`base` must be one of {BASES}, got {base!r}")
    if tool not in TOOLS:
        raise ValueError(f"`tool` must be one of {TOOLS}, got {tool!r}")
    origins = _joint_origins(data)
    R = rpy(0.0, 0.0, np.pi) if base == "ros" else np.eye(3)
    p = np.zeros(3)
    H, points = np.empty((3, 6)), np.empty((3, 6))
    for i, (x, y, z, roll, pitch, yaw) in enumerate(origins):  # at q = 0: origins alone
        p = p + R @ [x, y, z]
        R = R @ rpy(roll, pitch, yaw)
        H[:, i], points[:, i] = R[:, 2], p
    if tool == "flange":
        R = R @ rpy(0.0, -np.pi / 2, -np.pi / 2)
    P = np.zeros((3, 7))
    P[:, 0] = points[:, 0]
    P[:, 1:6] = np.diff(points, axis=1)
    return Kinematics(H, P, R)


def load_calibration(path, base="ur", tool="tool0", name=None, limits=None):
    """The Robot of a ROS kinematics file (read with PyYAML): solved exactly when the file is
    UR-structured to rounding, through the near-family path when nearly (a robot's own
    calibration, or a nominal file whose pi/2 is written 1.570796327). base, tool: the
    frames of fk and ik (see ros_kinematics); limits as for Robot (default +-2pi)."""
    try:
        import yaml
    except ImportError as e:  # pragma: no cover - the `ros` extra installs it
        raise ImportError("load_calibration reads YAML with PyYAML: pip install "
                          "'geoik[ros]' (or pyyaml)") from e
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    return Robot(ros_kinematics(data, base, tool), limits=limits, name=name)
