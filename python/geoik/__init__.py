"""geoik: closed-form robot inverse kinematics by IK-Geo subproblem decomposition.

All inverse-kinematics solutions of UR-style arms, exact to machine precision, with
least-squares answers where no exact one exists. See README.md.
"""

from .kinematics import Kinematics, axis_pairs, dh_to_kin, fwdkin, rot
from .poses import pose_from_rotvec, pose_to_rotvec
from . import paths
from .presets import robot, robots, ur_dh
from .ros_kinematics import load_calibration, ros_kinematics
from .results import IKAll, IKChoice, IKSolution, IKSolutions
from .ur_robot import URRobot, ur_ik
from .calibrated import CalibratedURRobot
from .subproblems import sp1, sp2, sp3, sp4

__version__ = "0.1.0"

__all__ = ["CalibratedURRobot", "IKAll", "IKChoice", "IKSolution", "IKSolutions", "Kinematics",
           "URRobot", "axis_pairs", "dh_to_kin", "fwdkin", "load_calibration", "paths",
           "pose_from_rotvec", "pose_to_rotvec", "robot", "robots", "ros_kinematics", "rot",
           "sp1", "sp2", "sp3", "sp4", "ur_dh", "ur_ik"]
