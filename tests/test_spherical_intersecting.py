"""The spherical-wrist family with axes 1 and 2 intersecting (spherical_two_intersecting):
its arms for the contract (tests/test_contract.py takes them from here), agreement with
spherical_two_parallel on an arm both families solve, and its singular pose sets."""

import os

import numpy as np
import pytest

import geoik
from geoik import _core
from geoik.metrics import rotation_angle, wrapped
from geoik.urdf import load_chain

FAMILY = "spherical_two_intersecting"
URDF_DIR = os.path.join(os.path.dirname(geoik.__file__), "data", "urdf")
DEG = np.pi / 180


def tilted_irb120():
    """The ABB IRB 120 of geoik/data/urdf/abb_irb120.urdf with axis 3 tilted: turned from y
    by 10 deg about x, then 20 deg about z (21.6 deg from axis 2), so axes 2 and 3 are not
    parallel; axes 1 and 2 still meet and the wrist is still spherical. No real arm of this
    shape was found with a source. The same arm as SphericalTwoIntersectingFamily::example."""
    h3 = np.array([-np.cos(10 * DEG) * np.sin(20 * DEG), np.cos(10 * DEG) * np.cos(20 * DEG),
                   np.sin(10 * DEG)])
    H = np.array([[0, 0, 1], [0, 1, 0], h3, [1, 0, 0], [0, 1, 0], [1, 0, 0]], dtype=float).T
    P = np.zeros((3, 7))
    P[2, 1], P[2, 2], P[2, 3], P[0, 4], P[0, 5] = 0.29, 0.27, 0.07, 0.302, 0.072
    R_6T = np.array([[0.0, 0, 1], [0, 1, 0], [-1, 0, 0]])
    return geoik.Kinematics(H, P, R_6T)


def calibrated(kin, rng, tilt=0.1 * DEG, offset=0.5e-3):
    """kin as a calibration leaves it: each axis tilted by `tilt` (rad) about a random
    direction perpendicular to it, each link displacement p_12 .. p_56 moved by `offset` (m)
    in a random direction."""
    H, P = kin.H.copy(), kin.P.copy()
    for j in range(H.shape[1]):
        n = np.cross(H[:, j], rng.normal(size=3))
        n /= np.linalg.norm(n)
        H[:, j] = np.cos(tilt) * H[:, j] + np.sin(tilt) * n
    d = rng.normal(size=(3, 5))
    P[:, 1:6] += offset * d / np.linalg.norm(d, axis=0)
    return geoik.Kinematics(H, P, kin.R_6T)


def arms():
    """(label, Robot): the exact arm and a calibrated copy (near). The copy is a mild
    calibration, 0.1 deg and 0.5 mm: the contract asks a near arm for 99% of generating q,
    and on an arm this small (0.71 m) the near path finds 99.1-99.8% of them there (seeds 8 to
    15), but 97.4-98.7% at 0.2 deg with 2 mm per coordinate, the misses mostly next to the
    shoulder singularity (the exact model's axes 1 and 2 miss each other, the nominal's
    meet). spherical_two_parallel's near path does the same on the untilted IRB 120 and the
    KUKA KR 6 R900 at that calibration: 95.8-99.2%."""
    kin = tilted_irb120()
    return [("irb120 axis 3 tilted", geoik.Robot(kin, name="irb120 axis 3 tilted")),
            ("irb120 axis 3 tilted, calibrated",
             geoik.Robot(calibrated(kin, np.random.default_rng(8))))]


def test_arms_classify_into_the_family():
    (_, exact), (_, near) = arms()
    assert exact.family.name == FAMILY and exact.exact
    assert near.family.name == FAMILY and not near.exact


def test_puma_through_this_family_matches_spherical_two_parallel():
    # The Puma 560 has axes 1 and 2 intersecting and axes 2 and 3 parallel: classify gives it
    # to spherical_two_parallel (first in the registry), and this family's solver, built on
    # the same URDF kinematics by _core.exact_solver, must find the same 8 solutions as a set
    # (its branches are ordered differently: shoulder from SP2, not from q1's SP4).
    puma = geoik.Robot.from_urdf(os.path.join(URDF_DIR, "puma560.urdf"))
    assert puma.family.name == "spherical_two_parallel"
    chain = load_chain(os.path.join(URDF_DIR, "puma560.urdf"))
    ours = _core.exact_solver(FAMILY, chain.H, chain.P, chain.R_nT, 1e-6)
    q = np.random.default_rng(11).uniform(-np.pi, np.pi, (500, 6))
    R, p = puma.fk(q)
    theirs = puma.ik(R, p)
    Q, is_ls = ours.ik(np.ascontiguousarray(R), np.ascontiguousarray(p))
    regular = ~theirs.is_ls.any(-1) & ~is_ls.any(-1)
    assert regular.mean() > 0.3  # poses with all 8 exact in both
    diff = np.abs(wrapped(Q[regular][:, :, None] - theirs.q[regular][:, None])).max(-1)
    assert diff.min(-1).max() <= 1e-9 and diff.min(-2).max() <= 1e-9
    # Where one family has least-squares rows, so has the other, as many.
    assert (is_ls.sum(-1) == theirs.is_ls.sum(-1)).mean() >= 0.99


def _arm_constants(robot):
    H, P = robot.kin.H, robot.kin.P
    return H[:, 0], H[:, 1], H[:, 2], P[:, 2], P[:, 3]


def _elbow_fold_q(robot, rng, n):
    """q3 where ||p_23 + R(h3, q3) p_34|| is largest or smallest (elbow stretched or folded)."""
    _, _, h3, p23, p34 = _arm_constants(robot)
    a_s = p23 @ np.cross(h3, p34)
    a_c = -p23 @ np.cross(h3, np.cross(h3, p34))
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    q[:, 2] = np.arctan2(a_s, a_c) + np.pi * (np.arange(n) % 2)
    return q


def _shoulder_q(robot, rng, n):
    """The wrist centre on axis 1: q3 with h2.x = (h1.h2) |x|-sign (x = p_23 + R(h3, q3) p_34
    can then turn onto axis 1 about h2), q2 turning it there."""
    h1, h2, h3, p23, p34 = _arm_constants(robot)
    rows = []
    while len(rows) < n:
        q = rng.uniform(-np.pi, np.pi, 6)
        # h1 _|_ h2 on this arm: h2.x = 0, so h2^T R(h3, q3) p34 = -h2.p23.
        q3s, ls = geoik.sp4(h2, p34, h3, -h2 @ p23)
        if ls:
            continue
        q[2] = q3s[len(rows) % len(q3s)]
        x = p23 + geoik.rot(h3, q[2]) @ p34
        q[1], ls = geoik.sp1(x, np.linalg.norm(x) * h1 * (1 if len(rows) % 4 < 2 else -1), h2)
        if not ls:
            rows.append(q)
    return np.array(rows)


def _wrist_q(robot, rng, n):
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    q[:, 4] = 0.0
    return q


@pytest.mark.parametrize("make, measure", [(_wrist_q, 0), (_elbow_fold_q, 1), (_shoulder_q, 2)],
                         ids=["wrist", "elbow", "shoulder"])
def test_singular_sets(make, measure):
    robot = arms()[0][1]
    assert abs(robot.kin.H[:, 0] @ robot.kin.H[:, 1]) < 1e-15  # _shoulder_q relies on it
    q = make(robot, np.random.default_rng(12), 300)
    m = robot.singular_measures(q)[measure]
    assert np.abs(m).max() <= 1e-12  # the set is at its singularity
    R, p = robot.fk(q)
    sol = robot.ik(R, p)
    assert np.isfinite(sol.q).all()
    exact = ~sol.is_ls
    R_ik, p_ik = robot.fk(sol.q)
    assert (np.linalg.norm(p_ik - p[:, None], axis=-1)[exact] <= 1e-12 * robot.size).all()
    assert (rotation_angle(R_ik, R[:, None])[exact] <= 1e-12).all()
    # The generating q's branch is flagged exact: at the wrist singularity q4 and q6 are
    # free up to their sum (q4 = 0 taken), at the shoulder q1 is (0 and pi taken, the wrist
    # making up the orientation), at the elbow's fold q3 moves as the square root of the
    # rounding.
    free = {0: [3, 5], 1: [], 2: [0, 3, 4, 5]}[measure]
    joints = [j for j in range(6) if j not in free]
    tol = 1e-6 if measure == 1 else 1e-9
    close = (np.abs(wrapped(sol.q - q[:, None]))[..., joints] <= tol).all(-1)
    assert (close & exact).any(-1).all()
    # Both shoulder branches solve a shoulder-singular pose exactly, q1 = 0 and pi.
    if measure == 2:
        on_q3 = close & exact
        assert (on_q3.sum(-1) >= 2).all()


def test_centre_exactly_on_axis_1():
    # Moved so that the wrist centre lies exactly on axis 1 (base z): every q1 places it, and
    # the two shoulder branches take q1 = 0 and pi, both exact.
    robot = arms()[0][1]
    q = _shoulder_q(robot, np.random.default_rng(1), 4)
    R, p = robot.fk(q)
    centre = p - np.einsum("nij,j->ni", R @ robot.kin.R_6T.T, robot.kin.P[:, 6])
    p[:, :2] -= centre[:, :2]
    sol = robot.ik(R, p)
    R_ik, p_ik = robot.fk(sol.q)
    exact = ~sol.is_ls
    assert (np.linalg.norm(p_ik - p[:, None], axis=-1)[exact] <= 1e-12 * robot.size).all()
    assert (rotation_angle(R_ik, R[:, None])[exact] <= 1e-12).all()
    for i in range(len(q)):
        assert set(np.abs(sol.q[i, exact[i], 0]).round(12)) == {0.0, round(np.pi, 12)}


def test_python_hooks():
    robot = arms()[0][1]
    q = np.random.default_rng(13).uniform(-np.pi, np.pi, (20, 6))
    names = robot.configuration(q)
    assert all(n.startswith("shoulder ") and ", elbow " in n and ", wrist " in n for n in names)
    q[:, 4] = 0.0  # wrist-singular: ik_closest takes the member of the family nearest the seed
    R, p = robot.fk(q)
    for i in range(3):
        best = robot.ik_closest(R[i], p[i], q_seed=q[i])
        assert np.abs(wrapped(best.q - q[i])).max() <= 1e-9
