"""Property tests (hypothesis): exact subproblem answers satisfy their equation, least-squares
answers are not beaten by any angle, is_ls tells which; IK round trips, and the least-squares
answer moves continuously across the workspace boundary."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import geoik
from geoik import reference as ref
from geoik.metrics import joint_distance, rotation_angle, wrapped

settings.register_profile("ci", max_examples=300, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci")

GRID = np.linspace(-np.pi, np.pi, 3601)
coord = st.floats(-2.0, 2.0, allow_nan=False, width=64)
vec = st.tuples(coord, coord, coord).map(np.array)
angle = st.floats(-np.pi, np.pi, allow_nan=False)
unit = vec.filter(lambda v: np.linalg.norm(v) > 1e-3).map(lambda v: v / np.linalg.norm(v))
joints = st.lists(angle, min_size=6, max_size=6).map(np.array)


def rots(k, thetas):
    K = ref.hat(k)
    c, s = np.cos(thetas)[:, None, None], np.sin(thetas)[:, None, None]
    return c * np.eye(3) + s * K + (1 - c) * np.outer(k, k)


def not_beaten(objective, thetas, scale):
    """No angle on the grid (or next to a root) does better than the best root."""
    here = min(objective(np.array([t]))[0] for t in thetas)
    near = objective(np.concatenate([np.asarray(thetas) + d for d in (-1e-6, 1e-6)])).min()
    return here <= min(objective(GRID).min(), near) + 1e-12 * scale


@given(vec, vec, unit)
def test_sp1(p1, p2, k):
    theta, is_ls = geoik.sp1(p1, p2, k)
    residual = lambda t: np.linalg.norm(rots(k, t) @ p1 - p2, axis=1)
    scale = 1 + np.linalg.norm(p1) + np.linalg.norm(p2)
    assert not_beaten(residual, [theta], scale)
    # is_ls compares the residual with 64 eps max(|p1|, |p2|) (reference.sp1); away from that
    # threshold by a factor 2 either way, the flag must say which side the residual is on.
    t = ref.TOL * max(np.linalg.norm(p1), np.linalg.norm(p2))
    r = residual(np.array([theta]))[0]
    assert (r > 0.5 * t) if is_ls else (r <= 2 * t)


@given(vec, unit, angle)
def test_sp1_exact(p1, k, theta0):
    p2 = ref.rot(k, theta0) @ p1
    theta, is_ls = geoik.sp1(p1, p2, k)
    assert not is_ls
    np.testing.assert_allclose(ref.rot(k, theta) @ p1, p2, atol=1e-13)


@given(vec, vec, unit, st.floats(0.0, 4.0))
def test_sp3(p1, p2, k, d):
    theta, is_ls = geoik.sp3(p1, p2, k, d)
    residual = lambda t: np.abs(np.linalg.norm(rots(k, t) @ p1 - p2, axis=1) - d)
    scale = 1 + np.linalg.norm(p1) + np.linalg.norm(p2) + d
    if is_ls:
        assert len(theta) == 1 and not_beaten(residual, theta, scale ** 2)
    else:  # each root solves it; the residual is in distance, sqrt-sensitive at a tangent
        assert residual(np.asarray(theta)).max() < 1e-6 * scale


@given(vec, vec, unit, st.floats(-4.0, 4.0))
def test_sp4(h, p, k, d):
    theta, is_ls = geoik.sp4(h, p, k, d)
    residual = lambda t: np.abs(np.einsum("i,nij,j->n", h, rots(k, t), p) - d)
    scale = (1 + np.linalg.norm(h)) * (1 + np.linalg.norm(p)) + abs(d)
    if is_ls:
        assert len(theta) == 1 and not_beaten(residual, theta, scale)
    else:
        assert residual(np.asarray(theta)).max() < 1e-12 * scale


ROBOT = geoik.robot("ur5e")


@given(joints)
def test_ik_round_trip(q):
    R, p = ROBOT.fk(q)
    Q, is_ls = ROBOT.ik(R, p)
    R_ik, p_ik = ROBOT.fk(Q)
    err = np.maximum(np.linalg.norm(p_ik - p, axis=1), rotation_angle(R_ik, R))
    assert np.isfinite(Q).all()
    assert (~is_ls).any() and err[~is_ls].max() < 1e-11  # every exact answer is exact
    # The generating q is among the exact answers; at the wrist singularity, where a whole
    # family reaches the pose, another member may stand for it; at a fold (elbow stretched
    # or folded, wrist centre on axis 1) a joint is fixed only to the square root of the
    # pose's rounding, amplified near the wrist singularity: 1.3e-6 rad at q3 = 0, q5 = 1e-5.
    exact = ~is_ls
    if abs(np.sin(q[4])) < 1e-6:
        return
    fold = ROBOT.is_singular(q, tol=1e-6)
    assert joint_distance(Q[exact], q).min() < (1e-4 if fold else 1e-6)


# The bound of the continuity test, from the arm's lengths. Beyond reach q1 turns the wrist
# centre, at least the shoulder offset r = |h2.(p_23 + p_34 + p_45)| from axis 1, toward the
# target: dq1 <= step / r, and q4, q5, q6 follow it through the wrist, amplified by at most
# 1 / |sin q5|. At an elbow fold ||d||^2 = l2^2 + l3^2 + 2 l2 l3 cos q3 moves q3 by at most
# sqrt(2 (l2 + l3) step / (l2 l3)), and q2 and q4 with it, l3 / ||d|| times as much (d turns
# about the shoulder): next to the folded elbow, ||d|| = |l2 - l3|, 12 times on the UR5e;
# d's own direction turns by step / ||d||. Twice the sum, per branch, is the bound.
_K = ROBOT.kin
_R_SHOULDER = abs(_K.H[:, 1] @ (_K.P[:, 2] + _K.P[:, 3] + _K.P[:, 4]))
_L2, _L3 = np.linalg.norm(_K.P[:, 2]), np.linalg.norm(_K.P[:, 3])
_FOLD = np.sqrt(2 * (_L2 + _L3) / (_L2 * _L3))


def _elbow_reach(q3):
    """||d|| = ||p_23 + R(h3, q3) p_34|| for each q3."""
    return np.linalg.norm(_K.P[:, 2] + rots(_K.H[:, 2], q3) @ _K.P[:, 3], axis=1)


@given(joints.filter(lambda q: abs(np.sin(q[4])) > 0.1), st.floats(1.0, 1.5),
       st.floats(1e-7, 1e-3))
def test_least_squares_is_continuous_beyond_the_boundary(q, scale, step):
    # Along a ray out of the workspace, every branch moves by O(step), or O(sqrt(step)) at a
    # fold: no jumps at the boundary.
    R, p = ROBOT.fk(q)
    direction = p / np.linalg.norm(p)
    Q0, _ = ROBOT.ik(R, p * scale)
    Q1, _ = ROBOT.ik(R, p * scale + step * direction)
    moved = np.abs(wrapped(Q1 - Q0)).max(axis=1)
    d = _elbow_reach(Q0[:, 2])
    bound = 2 * ((1 + 1 / abs(np.sin(q[4]))) * step / _R_SHOULDER
                 + _FOLD * np.sqrt(step) * np.maximum(1, _L3 / d) + step / d)
    assert np.all(moved < bound), (moved, bound)  # 1 mm: 0.24 rad, away from the folded elbow
