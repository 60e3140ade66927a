"""Where real use goes: next to the wrist singularity, poses rounded as controllers print them,
arms in millimetres, and absurd input. Each case measured before the fix, in the comments."""

import numpy as np
import pytest

import geoik
from geoik.metrics import rotation_angle, wrapped
from geoik.poses import transform

UR5E = geoik.robot("ur5e")


def pose_miss(robot, Q, R, p):
    """Position error over the arm's size plus rotation angle, per solution (..., M)."""
    R_ik, p_ik = robot.fk(np.nan_to_num(Q))  # NaN rows: no solution there (flagged)
    return (np.linalg.norm(p_ik - p[..., None, :], axis=-1) / robot.size
            + rotation_angle(R_ik, R[..., None, :, :]))


@pytest.mark.parametrize("q5", [1e-13, 1e-11, 1e-9])
def test_tiny_q5_with_the_elbow_nearly_stretched(q5):
    # Before: 3% (q5 = 1e-13) to 0.3% of these poses had every row flagged, their best row
    # 1e-4 m off; the orientation fixes q14 only to eps / q5 there.
    rng = np.random.default_rng(10)
    q = rng.uniform(-np.pi, np.pi, (2000, 6))
    q[:, 4], q[:, 2] = q5, rng.uniform(-0.05, 0.05, 2000)
    R, p = UR5E.fk(q)
    sol = UR5E.ik(R, p)
    assert (~sol.is_ls).any(axis=1).all()
    miss = pose_miss(UR5E, sol.q, R, p)
    assert miss[~sol.is_ls].max() <= 2e-12


def test_the_issues_tiny_q5_pose():
    q = np.array([2.4060941198543846, 2.6380605203755056, 2.3114213560879726e-3,
                  -0.67324606192277914, -1e-12, 0.42729663213436719])
    R, p = UR5E.fk(q)
    sol = UR5E.ik(R, p)
    assert (~sol.is_ls).any()
    assert pose_miss(UR5E, sol.q[~sol.is_ls], R, p).max() <= 2e-12


@pytest.mark.parametrize("elbow", [np.pi, 0.05])
def test_poses_rounded_to_six_decimals_at_the_wrist_singularity(elbow):
    # A pose at q5 = 0 printed as a controller prints it (position and rotation vector to 6
    # decimals) is about 1e-6 from the arm's own. Where no exact solution remains the answer
    # must still be that close. Before: 2.7% (19% with |q3| < 0.05) of poses had only
    # least-squares rows, missing by 1.8e-2 m median and 9.7e-2 m worst.
    rng = np.random.default_rng(11)
    q = rng.uniform(-np.pi, np.pi, (2000, 6))
    q[:, 4], q[:, 2] = 0.0, rng.uniform(-elbow, elbow, 2000)
    T = geoik.pose_from_rotvec(np.round(geoik.pose_to_rotvec(transform(*UR5E.fk(q))), 6))
    R, p = T[:, :3, :3], T[:, :3, 3]
    sol = UR5E.ik(R, p)
    R_ik, p_ik = UR5E.fk(sol.q)
    miss = np.linalg.norm(p_ik - p[:, None], axis=-1) + rotation_angle(R_ik, R[:, None])
    # Measured: at most 1.1e-6 (the rounding itself is up to 5e-7 in each of 6 numbers).
    assert miss.min(axis=1).max() <= 2e-6


@pytest.mark.parametrize("scale", [1e-3, 1e3])
def test_a_calibrated_arm_in_other_units(scale):
    # The same calibrated arm in millimetres (scale 1e3) or scaled down: every tolerance is
    # relative to the arm's size. Before: millimetres were refused by an absolute 5 cm test.
    alpha, a, d, theta = geoik.perturbed_dh("ur5e", np.random.default_rng(12))
    metres = geoik.Robot.from_dh(alpha, a, d, theta)
    other = geoik.Robot.from_dh(alpha, a * scale, d * scale, theta)
    assert not other.exact and np.isclose(other.size, metres.size * scale)
    q = np.random.default_rng(13).uniform(-np.pi, np.pi, (500, 6))
    R, p = other.fk(q)
    sol = other.ik(R, p)
    ok = ~sol.is_ls
    assert pose_miss(other, sol.q, R, p)[ok].max() <= 2e-12
    base = metres.ik(R, p / scale)
    np.testing.assert_array_equal(sol.is_ls, base.is_ls)


@pytest.mark.parametrize("distance", [1e10, 1.6e77, 1e100, 1e300])
def test_absurdly_far_poses_are_least_squares(distance):
    # Before: from 1.6e77 m the 8 answers were finite garbage flagged exact (NaN flagged exact
    # from 1e100 in stacks).
    R, p = UR5E.fk(np.array([0.3, -1.0, 1.0, -0.5, 1.0, 0.2]))
    far = p / np.linalg.norm(p) * distance
    for sol in (UR5E.ik(R, far), UR5E.ik(R[None].repeat(9, 0), far[None].repeat(9, 0))):
        assert sol.is_ls.all() and np.isfinite(sol.q).all()
    # The answer points the arm at the target: as it does for a target 1e6 sizes away.
    near = UR5E.ik(R, p / np.linalg.norm(p) * 1e6 * UR5E.size)
    assert np.abs(wrapped(UR5E.ik(R, far).q - near.q)).max() < 1e-5
