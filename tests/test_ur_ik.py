"""UR inverse kinematics: round trips on every preset, agreement with the reference, the
seed's singular pose, unreachable poses, and the documented shapes."""

import numpy as np
import pytest

import geoik
from geoik import reference as ref
from geoik.metrics import rotation_angle, wrapped
from helpers import ALL_ROBOTS, random_q, reference_kin

N_ROUND_TRIP = 10_000


@pytest.mark.parametrize("name", ALL_ROBOTS)
def test_round_trip(name):
    robot = geoik.robot(name)
    q = random_q(np.random.default_rng(1000 + ALL_ROBOTS.index(name)), N_ROUND_TRIP)
    R, p = robot.fk(q)
    Q, is_ls = robot.ik(R, p)
    assert Q.shape == (N_ROUND_TRIP, 8, 6) and is_ls.shape == (N_ROUND_TRIP, 8)
    joint_err = np.abs(wrapped(Q - q[:, None, :])).max(axis=2)  # (N, 8)
    best = joint_err.argmin(axis=1)
    best_err = joint_err[np.arange(N_ROUND_TRIP), best]
    worst = int(best_err.argmax())
    assert best_err.max() < 1e-6, f"{name}: q[{worst}] missed by {best_err.max():.3g} rad"
    assert np.median(best_err) < 5e-15, f"{name}: median joint error {np.median(best_err):.3g}"
    assert not is_ls[np.arange(N_ROUND_TRIP), best].any(), f"{name}: generating q flagged LS"
    # Every exact solution reproduces the pose.
    R_ik, p_ik = robot.fk(Q)
    exact = ~is_ls
    pos_err = np.linalg.norm(p_ik - p[:, None, :], axis=2)[exact]
    rot_err = rotation_angle(R_ik, R[:, None])[exact]
    assert pos_err.max() < 1e-12, f"{name}: position error {pos_err.max():.3g} m"
    assert rot_err.max() < 1e-12, f"{name}: orientation error {rot_err.max():.3g} rad"
    assert np.isfinite(Q).all()


def pose_distance(robot, Q, R, p):
    """Position error plus rotation angle of each row of Q (K, 6) from the pose (R, p)."""
    R_ik, p_ik = robot.fk(Q)
    return np.linalg.norm(p_ik - p, axis=-1) + rotation_angle(R_ik, R)


@pytest.mark.parametrize("name", ALL_ROBOTS)
def test_agrees_with_reference(name):
    # The round trip's poses, solution by solution (same branch order): the first 3,000 on
    # the UR5e, 1,000 on the others (the plain-Python reference takes 3 ms a pose: all 10,000
    # on the UR5e made this the suite's slowest Python test; the round trip above covers all
    # 10,000 on every preset).
    robot = geoik.robot(name)
    kin = reference_kin(robot)
    n = 3 * N_ROUND_TRIP // 10 if name == "ur5e" else N_ROUND_TRIP // 10
    q = random_q(np.random.default_rng(1000 + ALL_ROBOTS.index(name)), n)
    R, p = robot.fk(q)
    Q, is_ls = robot.ik(R, p)
    polished = 0
    for i in range(n):
        Q_ref, is_ls_ref = ref.ur_ik(kin, R[i], p[i])
        np.testing.assert_array_equal(is_ls[i], is_ls_ref, err_msg=f"{name} case {i}")
        err = np.abs(wrapped(Q[i] - Q_ref)).max(-1)
        # A least-squares row next to the wrist singularity is refined on the arm (URSolver's
        # polish): it may leave the reference's closed-form answer, but only for a nearer one.
        moved = err >= 1e-9
        assert not (moved & ~is_ls[i]).any(), f"{name} case {i}: solutions differ by {err.max():.3g} rad"
        if moved.any():
            polished += 1
            near = lambda q: pose_distance(robot, q, R[i], p[i])
            assert (near(Q[i][moved]) <= near(Q_ref[moved]) * (1 + 1e-12) + 1e-15).all()
    assert polished <= max(1, n // 1000), polished  # rare: measured 1 of 10,000 on the ur30


def test_zero_pose_of_the_seed():
    # q = 0 is singular (wrist: q5 = 0; elbow: q3 = 0). The seed prints 5 distinct
    # solutions; geoik returns 8, with q = 0 among the exact ones and the seed's others.
    robot = geoik.robot("ur5e")
    R, p = robot.fk(np.zeros(6))
    Q, is_ls = robot.ik(R, p)
    assert Q.shape == (8, 6) and np.isfinite(Q).all()
    zero = np.abs(Q).max(axis=1) < 1e-7
    assert zero.any() and not is_ls[zero].any()
    seed_exact = np.array([-2.8182, -3.1416, 0, 3.1416, -2.8182, 0])
    seed_ls = np.array([-2.8182, 2.9023, 0, 0.2393, 2.8182, 3.1416])
    assert (np.abs(wrapped(Q[~is_ls] - seed_exact)).max(axis=1) < 1e-4).any()
    assert (np.abs(wrapped(Q[is_ls] - seed_ls)).max(axis=1) < 1e-4).any()
    R_ik, p_ik = robot.fk(Q[~is_ls])
    assert np.abs(p_ik - p).max() < 1e-12 and rotation_angle(R_ik, R).max() < 1e-12


def test_seed_simulator_pose_is_solved():
    # The simulator's third reading: IK recovers q = (10, 20, ..., 60) degrees to the
    # simulator's printed precision.
    rv = np.deg2rad([55.76, -153.20, 58.44])
    R = ref.rot(rv / np.linalg.norm(rv), np.linalg.norm(rv))
    R = np.linalg.svd(R)[0] @ np.linalg.svd(R)[2]  # exactly orthonormal
    Q, _ = geoik.robot("ur5e").ik(R, np.array([-509.12, -290.14, -359.6]) / 1000)
    best = np.abs(wrapped(Q - np.deg2rad([10, 20, 30, 40, 50, 60]))).max(axis=1).min()
    assert best < np.deg2rad(0.05)


def test_unreachable_poses_get_continuous_least_squares():
    robot = geoik.robot("ur5e")
    R, p = robot.fk(np.array([0.3, -1.0, 0.5, -0.8, 1.2, 0.4]))
    direction = p / np.linalg.norm(p)
    reach = 0.425 + 0.3922 + 0.1333 + 0.0997 + 0.0996 + 0.1625
    scales = np.linspace(0, 1.0, 2001)  # from this pose out to 1 m beyond any reach
    Q, is_ls = robot.ik(np.broadcast_to(R, (len(scales), 3, 3)), p + np.outer(scales, direction) * reach)
    assert np.isfinite(Q).all()
    assert is_ls[-1].all() and not is_ls[0].all()
    # Each branch moves by less than a bound proportional to the step, across the boundary.
    jumps = np.abs(wrapped(np.diff(Q, axis=0))).max(axis=(0, 2))
    assert jumps.max() < 0.2, f"largest joint jump between neighbouring poses: {jumps.max():.3g}"



@pytest.mark.parametrize("name", ALL_ROBOTS)
def test_folds_keep_their_exact_double_root(name):
    # Elbow stretched and wrist centre in the plane of axes 1, 2: q3's or q1's tangent case.
    # A solution that reproduces the pose to 1e-12 is not flagged least-squares (measured
    # before the fold tolerance: 0.1-0.3% of elbow poses were; after, at most 6 in 50,000,
    # all within 1e-13 to 1e-12 m). One pose in these 440,000 keeps only flagged solutions
    # (ur3e, best 3e-12 m): it is also 4e-12 m from the shoulder fold, where q1 is sqrt-
    # sensitive (error 4e-11 rad) and passes the error on to q3's fold.
    from geoik.evaluation import posesets
    from geoik.metrics import pose_errors
    robot = geoik.robot(name)
    rng = np.random.default_rng(11)
    for s in (posesets.elbow(robot, 20_000, rng), posesets.shoulder(robot, 20_000, rng)):
        Q, is_ls = robot.ik(s.R, s.p)
        pos, ori = pose_errors(robot.fk, Q, s.R, s.p)
        err = np.maximum(pos, ori)
        best_exact = np.where(is_ls, np.inf, err).min(axis=1)
        assert (best_exact < 1e-12).sum() >= len(s.p) - 1, s.name
        assert err.min(axis=1).max() < 1e-11, s.name
        assert ((err < 1e-12) & is_ls).sum() <= 4, s.name

def test_least_squares_keeps_orientation_exact():
    # Out of reach, only the position is given up: q14, q5 and q6 come from the orientation,
    # so every least-squares solution still reproduces R exactly, and its position error is
    # at least the distance from the target to the reachable sphere.
    robot = geoik.robot("ur5e")
    R, p = robot.fk(np.array([0.1, -0.4, 0.2, 0.3, 1.0, -0.5]))
    reach = 0.425 + 0.3922 + 0.1333 + 0.0997 + 0.0996 + 0.1625  # sum of all link lengths
    for scale in (1.5, 3.0):
        Q, is_ls = robot.ik(R, p * scale)
        assert is_ls.all(), f"scale {scale}"
        R_ik, p_ik = robot.fk(Q)
        assert rotation_angle(R_ik, R).max() < 1e-12, f"scale {scale}"
        gap = np.linalg.norm(p * scale) - reach
        assert gap > 0 and (np.linalg.norm(p_ik - p * scale, axis=1) >= gap).all()


def test_shapes_single_stack_and_transform():
    robot = geoik.robot("ur10e")
    q = random_q(np.random.default_rng(4), 6).reshape(2, 3, 6)
    R, p = robot.fk(q)
    assert R.shape == (2, 3, 3, 3) and p.shape == (2, 3, 3)
    sol = robot.ik(R, p)
    assert sol.q.shape == (2, 3, 8, 6) and sol.is_ls.shape == (2, 3, 8)
    single = robot.ik(R[0, 0], p[0, 0])
    assert single.q.shape == (8, 6) and single.is_ls.shape == (8,)
    np.testing.assert_array_equal(single.q, sol.q[0, 0])
    one = robot.ik(R[0, :1], p[0, :1])
    assert one.q.shape == (1, 8, 6)
    T = np.zeros((2, 3, 4, 4))
    T[..., :3, :3], T[..., :3, 3], T[..., 3, 3] = R, p, 1.0
    np.testing.assert_array_equal(robot.ik(T).q, sol.q)
    Q, is_ls = sol  # unpacks as a tuple
    R2, _ = robot.fk(Q)  # fk(ik(...).q) composes
    assert R2.shape == (2, 3, 8, 3, 3)


def test_ur_ik_function_needs_ur_form():
    robot = geoik.robot("ur5e")
    R, p = robot.fk(np.full(6, 0.3))
    np.testing.assert_array_equal(geoik.ur_ik(robot.kin, R, p).q, robot.ik(R, p).q)
    kin = geoik.dh_to_kin([np.pi / 2, 0, 0, np.pi / 2, -np.pi / 2, 0],
                          [0, -0.425, -0.3922, 0, 0, 0], [0.1625, 0, 0, 0.1333, 0.0997, 0.0996])
    with pytest.raises(ValueError, match="not in UR form"):
        geoik.ur_ik(kin, R, p)
    np.testing.assert_allclose(geoik.URRobot(kin).ik(R, p).q, robot.ik(R, p).q, atol=1e-12)


def test_one_branch_is_that_column_of_all_eight():
    robot = geoik.robot("ur16e")
    q = random_q(np.random.default_rng(16), 3000)
    R, p = robot.fk(q)
    p[::7] *= 2.5  # some unreachable: least-squares flags too
    full = robot.ik(R, p)
    for b in range(8):
        one = robot.ik(R, p, branch=b)
        assert one.q.shape == (3000, 6) and one.is_ls.shape == (3000,)
        np.testing.assert_allclose(one.q, full.q[:, b], rtol=0, atol=1e-12)
        np.testing.assert_array_equal(one.is_ls, full.is_ls[:, b])
        single = robot.ik(R[11], p[11], branch=b)
        np.testing.assert_allclose(single.q, full.q[11, b], rtol=0, atol=1e-12)
        assert single.is_ls == full.is_ls[11, b]
    with pytest.raises(ValueError, match=r"`branch` must be an integer in \[0, 8\)"):
        robot.ik(R, p, branch=8)
