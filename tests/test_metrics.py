"""The evaluation's error measures on hand-made cases."""

import numpy as np

import geoik
from geoik import reference as ref
from geoik.metrics import closest, joint_distance, pose_errors, rotation_angle, wrapped

ex, ey, ez = np.eye(3)


def test_wrapped():
    np.testing.assert_allclose(wrapped([3 * np.pi / 2, -3 * np.pi / 2, 0.1, 2 * np.pi]),
                               [-np.pi / 2, np.pi / 2, 0.1, 0.0], atol=1e-15)


def test_rotation_angle():
    assert abs(rotation_angle(np.eye(3), ref.rot(ez, 1e-9)) - 1e-9) < 1e-20  # acos gives 0 here
    assert abs(rotation_angle(ref.rot(ex, 0.2), ref.rot(ex, -0.5)) - 0.7) < 1e-15
    assert abs(rotation_angle(np.eye(3), ref.rot(ey, np.pi)) - np.pi) < 1e-15
    R = np.stack([ref.rot(ez, 0.3), ref.rot(ex, 1.0)])
    # Stacked, against acos of the trace (well conditioned at this angle).
    expected = np.arccos((np.trace(R[0].T @ R[1]) - 1) / 2)
    np.testing.assert_allclose(rotation_angle(R, R[::-1]), [expected, expected], rtol=1e-12)


def test_joint_distance_ignores_two_pi_shifts():
    q = np.array([0.0, 1.0, -1.0, 3.0, 0.0, 0.5])
    assert joint_distance(q + 2 * np.pi * np.array([1, -1, 0, 2, 0, 1]), q) < 1e-14
    assert abs(joint_distance(q + [0.3, 0, 0, 0, -0.4, 0], q) - 0.5) < 1e-15


def test_closest_skips_nan_rows():
    q = np.zeros(6)
    Q = np.array([[np.nan] * 6, [0.2] * 6, [0.1, 0, 0, 0, 0, 0], [np.nan] * 6])
    index, dist = closest(Q, q)
    assert index == 2 and abs(dist - 0.1) < 1e-15
    index, dist = closest(np.full((2, 3, 6), np.nan), np.zeros((2, 6)))
    assert (index == -1).all() and np.isinf(dist).all()
    # Stacked: the nearest of each pose.
    Q = np.stack([np.eye(6)[:2], np.eye(6)[2:4]]) * 0.5
    index, dist = closest(Q, np.stack([np.eye(6)[1] * 0.5, np.eye(6)[2] * 0.4]))
    assert index.tolist() == [1, 0] and np.allclose(dist, [0.0, 0.1])


def test_pose_errors_on_a_known_offset():
    robot = geoik.robot("ur5e")
    q = np.array([0.1, -1.0, 1.2, 0.3, 0.9, -0.4])
    R, p = robot.fk(q)
    Q = np.stack([q, q + [0, 0, 0, 0, 0, 0.25], np.full(6, np.nan)])[None]
    pos, ori = pose_errors(robot.fk, Q, R[None], p[None])
    assert pos[0, 0] < 1e-15 and ori[0, 0] < 1e-15
    # Turning joint 6 moves no point of its axis (the flange origin) and turns the tool 0.25.
    assert pos[0, 1] < 1e-15 and abs(ori[0, 1] - 0.25) < 1e-14
    assert np.isnan(pos[0, 2]) and np.isnan(ori[0, 2])
