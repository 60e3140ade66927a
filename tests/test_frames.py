"""Tool and base frames, ROS base_link, and UR's rotation-vector pose format."""

import numpy as np
import pytest

import geoik
from geoik import reference as ref
from geoik.metrics import rotation_angle
from geoik.poses import matrix_to_rotvec, rotvec_to_matrix, transform
from helpers import random_q, random_unit

RNG = np.random.default_rng(50)


def random_transform(rng):
    return transform(ref.rot(random_unit(rng), rng.uniform(-np.pi, np.pi)), rng.normal(size=3))


def test_tool_and_base_compose_with_fk_and_ik_solves_them_exactly():
    robot = geoik.robot("ur10e")
    T_tool, T_base = random_transform(RNG), random_transform(RNG)
    placed = robot.with_tool(T_tool).with_base(T_base)
    q = random_q(RNG, 500)
    expected = T_base @ transform(*robot.fk(q)) @ T_tool
    np.testing.assert_allclose(transform(*placed.fk(q)), expected, atol=1e-12)
    R, p = placed.fk(q)
    Q, is_ls = placed.ik(R, p)
    R_ik, p_ik = placed.fk(Q)
    exact = ~is_ls
    assert np.abs(p_ik - p[:, None])[exact].max() < 1e-12
    assert rotation_angle(R_ik, R[:, None])[exact].max() < 1e-12
    assert np.abs(Q - q[:, None]).max(axis=2).min(axis=1).max() < 1e-9  # q recovered
    np.testing.assert_array_equal(placed.limits, robot.limits)


def test_ros_base_link_is_ur_base_turned_by_pi():
    ur, ros = geoik.robot("ur5e"), geoik.robot("ur5e", base="ros")
    q = random_q(RNG, 50)
    (R_u, p_u), (R_r, p_r) = ur.fk(q), ros.fk(q)
    np.testing.assert_allclose(p_r, p_u * [-1, -1, 1], atol=1e-15)
    np.testing.assert_allclose(R_r, np.diag([-1.0, -1, 1]) @ R_u, atol=1e-15)
    with pytest.raises(ValueError, match="`base` must be 'ur' or 'ros'"):
        geoik.robot("ur5e", base="world")


def test_rotvec_round_trips_everywhere_including_zero_and_pi():
    axes = random_unit(RNG, 2000)
    angles = np.concatenate([RNG.uniform(0, np.pi, 1700), np.full(100, np.pi),
                             np.pi - 10.0 ** -RNG.uniform(3, 12, 100), 10.0 ** -RNG.uniform(3, 12, 100)])
    r = axes * angles[:, None]
    R = rotvec_to_matrix(r)
    np.testing.assert_allclose(R, np.stack([ref.rot(k, t) for k, t in zip(axes, angles)]),
                               atol=1e-14)
    back = matrix_to_rotvec(R)
    assert rotation_angle(rotvec_to_matrix(back), R).max() < 1e-14
    assert np.all(np.linalg.norm(back, axis=1) <= np.pi + 1e-15)
    away = angles < np.pi - 1e-6  # a unique vector there: the same one back
    np.testing.assert_allclose(back[away], r[away], atol=1e-13)
    np.testing.assert_array_equal(matrix_to_rotvec(np.eye(3)), np.zeros(3))


def test_ur_pose_format_matches_the_simulator():
    # The seed's third simulator reading: q = (10, 20, 30, 40, 50, 60) deg shows
    # [-509.12, -290.14, -359.6] mm and rotation vector [55.76, -153.20, 58.44] deg.
    robot = geoik.robot("ur5e")
    x = geoik.pose_to_rotvec(transform(*robot.fk(np.deg2rad([10, 20, 30, 40, 50, 60]))))
    np.testing.assert_allclose(x[:3] * 1000, [-509.12, -290.14, -359.6], atol=0.06)
    np.testing.assert_allclose(np.rad2deg(x[3:]), [55.76, -153.20, 58.44], atol=0.02)
    T = geoik.pose_from_rotvec(np.stack([x, x]))
    assert T.shape == (2, 4, 4)
    np.testing.assert_allclose(T[0], transform(*robot.fk(np.deg2rad([10, 20, 30, 40, 50, 60]))),
                               atol=1e-12)
    np.testing.assert_allclose(geoik.pose_to_rotvec(T), np.stack([x, x]), atol=1e-12)


@pytest.mark.parametrize("call, error, message", [
    (lambda r: r.with_tool(np.eye(3)), ValueError, r"`T_flange_tcp` to have shape \(4, 4\)"),
    (lambda r: r.with_base(2 * np.eye(4)), ValueError, r"last row must be \[0, 0, 0, 1\]"),
    (lambda r: r.with_tool(np.diag([1.0, 1, -1, 1])), ValueError, r"not a rotation matrix"),
    (lambda r: geoik.pose_from_rotvec(np.zeros(5)), ValueError, r"`x` to have shape \(6,\)"),
    (lambda r: geoik.pose_to_rotvec(np.eye(3)), ValueError, r"`T` to have shape \(4, 4\)"),
])
def test_bad_frames(call, error, message):
    with pytest.raises(error, match=message):
        call(geoik.robot("ur5e"))
