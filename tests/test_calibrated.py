"""Calibrated (nearly UR-structured) arms: analytic start on the nearest UR model, then
Levenberg-Marquardt on the exact model. Work in progress (issue 5): the figures below are
what it achieves today, asserted so that a regression fails."""

import numpy as np
import pytest

import geoik
from geoik.calibrated import CalibratedURRobot
from geoik.metrics import rotation_angle, wrapped
from geoik.poses import transform
from helpers import random_q

H = np.pi / 2
ALPHA = np.array([H, 0, 0, H, -H, 0])
A = np.array([0, -0.425, -0.3922, 0, 0, 0])  # UR5e
D = np.array([0.1625, 0, 0, 0.1333, 0.0997, 0.0996])


def calibration(seed):
    """UR5e DH perturbed as factory calibrations are: 0.2 deg, 2 mm, 0.1 deg offsets."""
    rng = np.random.default_rng(seed)
    return (ALPHA + np.deg2rad(rng.normal(scale=0.2, size=6)), A + rng.normal(scale=2e-3, size=6),
            D + rng.normal(scale=2e-3, size=6), np.deg2rad(rng.normal(scale=0.1, size=6)))


def check_round_trip(robot, n, seed, min_recovered):
    q = random_q(np.random.default_rng(seed), n)
    R, p = robot.fk(q)
    Q, is_ls = robot.ik(R, p)
    assert np.isfinite(Q).all()
    R_ik, p_ik = robot.fk(Q)
    exact = ~is_ls
    # Every solution not flagged reproduces the pose on the exact model.
    assert np.linalg.norm(p_ik - p[:, None], axis=-1)[exact].max() < 1e-12
    assert rotation_angle(R_ik, R[:, None])[exact].max() < 1e-12
    found = np.where(is_ls, np.inf, np.abs(wrapped(Q - q[:, None])).max(-1)).min(-1) < 1e-9
    assert found.mean() >= min_recovered, found.mean()


def test_exact_ur_dh_stays_analytic():
    assert type(geoik.URRobot.from_dh(ALPHA, A, D)) is geoik.URRobot


@pytest.mark.parametrize("seed", [0, 1])
def test_calibrated_round_trip(seed):
    robot = geoik.URRobot.from_dh(*calibration(seed))
    assert isinstance(robot, CalibratedURRobot)
    # The nominal (nearest UR) model alone misses the exact one by millimetres.
    q = random_q(np.random.default_rng(60), 500)
    nominal = geoik.URRobot(robot.kin)
    assert np.linalg.norm(nominal.fk(q)[1] - robot.fk(q)[1], axis=-1).max() > 1e-3
    # Measured: 97.5-98.1% of generating q among the converged solutions (2,000 poses,
    # seeds 0-2); the rest sit near singularities, where LM stalls above 1e-12.
    check_round_trip(robot, 1000, 61 + seed, 0.97)


def test_near_parallel_axes_with_huge_dh_offsets():
    # alpha2 = 1e-5 rad with d2 = +300 m, d3 = -300 m: 3 mm between axes 2 and 3 far away.
    alpha, d = ALPHA.copy(), D.copy()
    alpha[1], d[1], d[2] = 1e-5, 300.0, -300.0
    robot = geoik.URRobot.from_dh(alpha, A, d)
    assert isinstance(robot, CalibratedURRobot)
    assert np.abs(robot.kin.P).max() < 1.0  # the nearest UR model has compact offsets
    check_round_trip(robot, 500, 62, 0.97)


def test_unreachable_poses_are_flagged():
    robot = geoik.URRobot.from_dh(*calibration(3))
    R, p = robot.fk(random_q(np.random.default_rng(63), 20))
    sol = robot.ik(R, 3.0 * p / np.linalg.norm(p, axis=1)[:, None])
    assert sol.is_ls.all() and np.isfinite(sol.q).all()
    info = robot.ik_refined(R[:3], p[:3])
    assert info.iterations.shape == (3, 8) and info.converged.dtype == bool


def test_tool_on_a_calibrated_arm():
    robot = geoik.URRobot.from_dh(*calibration(4))
    T_tool = transform(geoik.rot([0, 0, 1], 0.3), [0.01, 0.02, 0.15])
    tcp = robot.with_tool(T_tool)
    q = random_q(np.random.default_rng(64), 100)
    np.testing.assert_allclose(transform(*tcp.fk(q)), transform(*robot.fk(q)) @ T_tool, atol=1e-12)
    check_round_trip(tcp, 300, 65, 0.95)


def test_an_arm_far_from_ur_structure_is_refused():
    alpha = ALPHA.copy()
    alpha[1] = np.deg2rad(10)
    with pytest.raises(ValueError, match=r"not a nearly UR-style arm: axes 2, 3, 4 are"):
        geoik.URRobot.from_dh(alpha, A, D)
