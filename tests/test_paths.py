"""Cartesian paths: interpolation, and trajectories that stay continuous and report events."""

import numpy as np
import pytest

import geoik
from geoik import paths
from geoik.metrics import rotation_angle
from geoik.poses import transform

ROBOT = geoik.robot("ur5e")
QA = np.array([0.2, -1.0, 1.4, -0.4, 1.2, 0.3])


def test_line_and_arc_interpolate():
    T0, T1 = transform(*ROBOT.fk(QA)), transform(*ROBOT.fk(QA + 0.3))
    L = paths.line(T0, T1, 11)
    np.testing.assert_allclose(L[[0, -1]], [T0, T1], atol=1e-12)
    steps = np.linalg.norm(np.diff(L[:, :3, 3], axis=0), axis=1)
    np.testing.assert_allclose(steps, steps[0], rtol=1e-12)  # uniform, straight
    turns = rotation_angle(L[:-1, :3, :3], L[1:, :3, :3])
    np.testing.assert_allclose(turns, turns[0], rtol=1e-9)
    via = (T0[:3, 3] + T1[:3, 3]) / 2 + [0, 0, 0.05]
    A = paths.arc(T0, T1, via, 201)
    np.testing.assert_allclose(A[[0, -1]], [T0, T1], atol=1e-12)
    a, c = T0[:3, 3], T1[:3, 3]  # the circumcentre, by its three defining equations
    normal = np.cross(via - a, c - a)
    centre = np.linalg.solve(np.array([2 * (via - a), 2 * (c - a), normal]),
                             [via @ via - a @ a, c @ c - a @ a, normal @ a])
    radius = np.linalg.norm(A[:, :3, 3] - centre, axis=1)
    np.testing.assert_allclose(radius, np.linalg.norm(a - centre), rtol=1e-12)
    step = np.linalg.norm(np.diff(A[:, :3, 3], axis=0), axis=1)
    np.testing.assert_allclose(step, step[0], rtol=1e-9)  # uniform steps of angle
    assert np.linalg.norm(A[:, :3, 3] - via, axis=1).min() < step[0]  # through the via point
    with pytest.raises(ValueError, match="on the line"):
        paths.arc(T0, T1, (T0[:3, 3] + T1[:3, 3]) / 2, 10)
    with pytest.raises(ValueError, match="`n` must be an integer >= 2"):
        paths.line(T0, T1, 1)


def test_path_is_continuous_and_halves_its_steps_when_sampled_twice_as_finely():
    T0, T1 = transform(*ROBOT.fk(QA)), transform(*ROBOT.fk(QA + [0.2, 0.1, -0.2, 0.1, 0.2, 0.3]))
    steps = []
    for n in (200, 400):
        P = paths.line(T0, T1, n)
        res = ROBOT.ik_path(P[:, :3, :3], P[:, :3, 3], QA)
        assert not res.is_ls.any() and res.singular.size == 0
        np.testing.assert_allclose(res.q[0], QA, atol=1e-9)
        R, p = ROBOT.fk(res.q)
        assert np.abs(p - P[:, :3, 3]).max() < 1e-12
        steps.append(np.abs(np.diff(res.q, axis=0)).max())
    assert 0.45 < steps[1] / steps[0] < 0.55  # a jump would not halve


def test_path_through_the_wrist_singularity_is_followed_and_reported():
    q_a, q_b = QA.copy(), QA.copy()
    q_a[4], q_b[4] = 0.3, -0.3
    q_b[5] += 6.0  # joint 6 turns past +-pi: the trajectory must unwrap it
    t = np.linspace(0, 1, 301)[:, None]
    q_path = q_a + t * (q_b - q_a)  # q5 = 0 (to rounding) at sample 150
    R, p = ROBOT.fk(q_path)
    res = ROBOT.ik_path(R, p, q_a)
    # At sample 150 a whole family reaches the pose (q2 + q3 + q4 and q6 free up to their
    # sum); the path takes the member nearest the previous sample, so it reaches the pose
    # and moves no joint further than the generating path does. Everywhere else the
    # generating q is the one solution near the previous one.
    other = np.arange(len(t)) != 150
    np.testing.assert_allclose(res.q[other], q_path[other], atol=1e-7)
    R_ik, p_ik = ROBOT.fk(res.q)
    assert np.abs(p_ik - p).max() < 1e-12 and rotation_angle(R_ik, R).max() < 1e-12
    # The member nearest the previous sample is at most one generating step from it (both
    # reach the pose), and the way back onto the line at most that again: 2 steps (L2).
    generating_step = np.linalg.norm(np.diff(q_path, axis=0), axis=1).max()
    assert np.linalg.norm(np.diff(res.q, axis=0), axis=1).max() <= 2 * generating_step
    assert np.any(np.abs(res.singular - 150) <= 1)
    assert res.unreachable.size == 0


@pytest.mark.parametrize("q5", [0.0, 1e-9])
def test_path_starting_at_the_wrist_singularity_keeps_its_start(q5):
    # A UR5e at q5 = 0 along a 5 cm line: the first sample is q_start itself, one of the
    # family that reaches it (before: 1.2 rad away from it). Leaving the singularity along
    # this line needs another member of that family (q4 and q6 1.2 rad away): the wrist
    # turns there in the first step, and the path reports that step as singular.
    q_start = np.array([0.2, -1.0, 1.2, 1.0, q5, -0.5])
    T0 = transform(*ROBOT.fk(q_start))
    T1 = T0.copy()
    T1[:3, 3] += [0.03, -0.03, 0.0283]
    P = paths.line(T0, T1, 100)
    res = ROBOT.ik_path(P[:, :3, :3], P[:, :3, 3], q_start)
    np.testing.assert_allclose(res.q[0], q_start, atol=1e-9)
    assert not res.is_ls.any()
    R_ik, p_ik = ROBOT.fk(res.q)
    assert np.abs(p_ik - P[:, :3, 3]).max() < 1e-12
    assert 0 in res.singular or 1 in res.singular
    # 0.5 mm per sample: after the first step no joint moves a few hundredths of a radian.
    assert np.abs(np.diff(res.q[1:], axis=0)).max() < 0.05


def test_leaving_the_workspace_is_reported():
    T0 = transform(*ROBOT.fk(QA))
    T1 = T0.copy()
    T1[:3, 3] *= 3  # far out of reach
    P = paths.line(T0, T1, 100)
    res = ROBOT.ik_path(P[:, :3, :3], P[:, :3, 3], QA)
    assert res.unreachable.size > 0 and res.unreachable[-1] == 99
    assert not res.is_ls[0]
    assert np.isfinite(res.q).all()
