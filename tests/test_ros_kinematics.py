"""geoik.load_calibration: the ROS description's kinematics files, nominal and calibrated."""

import numpy as np
import pytest
import yaml

import geoik
from geoik.metrics import rotation_angle, wrapped
from geoik.poses import rpy
from geoik.ros_kinematics import JOINTS
from helpers import random_q
from test_calibrated import ALPHA, A, D, calibration


def rpy_of(R):
    """(roll, pitch, yaw) with rpy(roll, pitch, yaw) = R (pitch in [-pi/2, pi/2])."""
    return np.arctan2(R[2, 1], R[2, 2]), np.arcsin(-R[2, 0]), np.arctan2(R[1, 0], R[0, 0])


def kinematics_file(path, alpha, a, d, theta=None):
    """The ROS kinematics file of DH parameters, made the way the description's are: joint
    i+1's origin in link i's frame is Tx(a_i) Rx(alpha_i) Tz(d_{i+1}) Rz(theta_{i+1}), joint 1's
    Tz(d_1) Rz(theta_1); wrist_3_link is then DH frame 6 (a_6 = alpha_6 = 0)."""
    theta = np.zeros(6) if theta is None else theta
    Rx = lambda t: geoik.rot([1, 0, 0], t)
    Rz = lambda t: geoik.rot([0, 0, 1], t)
    entries = {}
    for i, joint in enumerate(JOINTS):
        a_prev, alpha_prev = (0.0, 0.0) if i == 0 else (a[i - 1], alpha[i - 1])
        xyz = np.array([a_prev, 0, 0]) + Rx(alpha_prev) @ [0, 0, d[i]]
        angles = rpy_of(Rx(alpha_prev) @ Rz(theta[i]))
        entries[joint] = dict(zip(("x", "y", "z", "roll", "pitch", "yaw"),
                                  map(float, (*xyz, *angles))))
    path.write_text(yaml.safe_dump({"kinematics": {**entries, "hash": "calib_test"}}))
    return path


def test_rpy_is_urdfs_convention():
    r, p, y = 0.3, -0.7, 1.1
    expected = geoik.rot([0, 0, 1], y) @ geoik.rot([0, 1, 0], p) @ geoik.rot([1, 0, 0], r)
    np.testing.assert_allclose(rpy(r, p, y), expected, atol=1e-15)
    np.testing.assert_allclose(rpy(*rpy_of(expected)), expected, atol=1e-15)


def test_nominal_file_is_the_preset(tmp_path):
    path = kinematics_file(tmp_path / "ur5e.yaml", ALPHA, A, D)
    robot = geoik.load_calibration(path)
    assert robot.exact
    q = random_q(np.random.default_rng(70), 200)
    for base in ("ur", "ros"):
        loaded, preset = geoik.load_calibration(path, base=base), geoik.robot("ur5e", base=base)
        for x, y in zip(loaded.fk(q), preset.fk(q)):
            np.testing.assert_allclose(x, y, atol=1e-15)


def test_the_description_values_of_a_ur5e(tmp_path):
    # Written out as ur_description lists them for a UR5e (pi/2 to 10 digits, as there).
    h = 1.570796327
    values = {"shoulder": (0, 0, 0.1625, 0, 0, 0), "upper_arm": (0, 0, 0, h, 0, 0),
              "forearm": (-0.425, 0, 0, 0, 0, 0), "wrist_1": (-0.3922, 0, 0.1333, 0, 0, 0),
              "wrist_2": (0, -0.0997, -2.044881182297852e-11, h, 0, 0),
              "wrist_3": (0, 0.0996, -2.042830148012698e-11, h, np.pi, np.pi)}
    data = {"kinematics": {j: dict(zip(("x", "y", "z", "roll", "pitch", "yaw"), map(float, v)))
                           for j, v in values.items()}}
    kin = geoik.ros_kinematics(data)
    q = random_q(np.random.default_rng(71), 200)
    R, p = geoik.fwdkin(kin, q)
    R_0, p_0 = geoik.robot("ur5e").fk(q)
    # Each of the three rolls is pi/2 + 2.05e-10: 6.2e-10 rad of disagreement at most, and
    # that times the arm's reach (< 1 m) in position.
    slip = 3 * (h - np.pi / 2)
    assert rotation_angle(R, R_0).max() <= slip * 1.01 and np.abs(p - p_0).max() <= slip
    # Those 2e-10 rad tilt axis 2 from axis 1's normal and axis 6 from axis 5's, but every UR
    # condition still holds (axes 2, 3, 4 parallel, 1-2 and 5-6 meet): the file's model is an
    # exact UR-style arm whose wrist is 2e-10 rad from perpendicular, and its solutions at
    # the wrist singularity (q5 = 0) must reproduce it (before: 3.3e-8 rad off).
    robot = geoik.Robot(kin)
    assert robot.family.name == "ur" and robot.exact
    q0 = q.copy()
    q0[:, 4] = 0.0
    R0, p0 = robot.fk(q0[:50])
    sol = robot.ik(R0, p0)
    R_ik, p_ik = robot.fk(sol.q)
    ok = ~sol.is_ls
    assert ok.any(axis=1).all()
    assert rotation_angle(R_ik, R0[:, None])[ok].max() <= 1e-12
    assert np.abs(p_ik - p0[:, None])[ok].max() <= 1e-12
    flange = geoik.ros_kinematics(data, tool="flange")
    np.testing.assert_allclose(geoik.fwdkin(flange, q)[0],
                               R @ rpy(0, -np.pi / 2, -np.pi / 2), atol=1e-15)


def test_calibrated_file_round_trips(tmp_path):
    alpha, a, d, theta = calibration(8)
    # A ROS description ends at wrist_3_link: the last link's a and alpha stay nominal.
    alpha[5], a[5] = 0.0, 0.0
    path = kinematics_file(tmp_path / "calibrated.yaml", alpha, a, d, theta)
    robot = geoik.load_calibration(path, name="my_ur5e")
    assert not robot.exact and robot.name == "my_ur5e"
    q = random_q(np.random.default_rng(72), 500)
    for x, y in zip(robot.fk(q), geoik.Robot.from_dh(alpha, a, d, theta).fk(q)):
        np.testing.assert_allclose(x, y, atol=1e-14)
    R, p = robot.fk(q)
    sol = robot.ik(R, p)
    R_ik, p_ik = robot.fk(np.nan_to_num(sol.q))  # a near arm's empty rows are NaN
    exact = ~sol.is_ls
    size = robot.size  # tolerances are relative to it
    assert np.linalg.norm(p_ik - p[:, None], axis=-1)[exact].max() <= 1e-12 * size
    assert rotation_angle(R_ik, R[:, None])[exact].max() <= 1e-12
    found = np.where(sol.is_ls, np.inf, np.abs(wrapped(sol.q - q[:, None])).max(-1)).min(-1)
    assert (found < 1e-7).mean() >= 0.99


@pytest.mark.parametrize("text, message", [
    ("[1, 2]", r"must hold a mapping `kinematics:`"),
    ("kinematics: {}", r"`kinematics.shoulder` is missing"),
    ("kinematics:\n  shoulder: {x: 0, y: 0, z: 0.1, roll: 0, pitch: 0}",
     r"`kinematics.shoulder.yaw` must be a number, got None"),
    ("kinematics:\n  shoulder: {x: 0, y: 0, z: abc, roll: 0, pitch: 0, yaw: 0}",
     r"`kinematics.shoulder.z` must be a number, got 'abc'"),
    ("kinematics:\n  shoulder: {x: 0, y: 0, z: .nan, roll: 0, pitch: 0, yaw: 0}",
     r"`kinematics.shoulder.z` must be finite"),
])
def test_bad_files_are_named(tmp_path, text, message):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ValueError, match=message):
        geoik.load_calibration(path)


def test_bad_frames_and_non_ur_files(tmp_path):
    path = kinematics_file(tmp_path / "ur5e.yaml", ALPHA, A, D)
    with pytest.raises(ValueError, match=r"`base` must be one of \('ur', 'ros'\)"):
        geoik.load_calibration(path, base="world")
    with pytest.raises(ValueError, match=r"`tool` must be one of \('tool0', 'flange'\)"):
        geoik.load_calibration(path, tool="tcp")
    alpha = ALPHA.copy()
    alpha[1] = np.deg2rad(10)
    bent = kinematics_file(tmp_path / "bent.yaml", alpha, A, D)
    # no family fits it (axes 2 and 3 10 degrees apart): solved as a general 6R
    robot = geoik.load_calibration(bent)
    assert robot.family.name == "general_6r"
    assert "axes 2 and 3 parallel" in str(robot.classification)
    with pytest.raises(FileNotFoundError):
        geoik.load_calibration(tmp_path / "missing.yaml")
