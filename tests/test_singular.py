"""Jacobian, manipulability and the singularity flags."""

import numpy as np
import pytest

import geoik
from geoik.evaluation import posesets
from helpers import ALL_ROBOTS, random_q


@pytest.mark.parametrize("name", ["ur3", "ur5e", "ur30"])
def test_jacobian_is_the_derivative_of_fk(name):
    robot = geoik.robot(name)
    h = 1e-6
    for q in random_q(np.random.default_rng(40), 20):
        J = robot.jacobian(q)
        for i in range(6):
            dq = np.zeros(6)
            dq[i] = h
            (R1, p1), (R0, p0) = robot.fk(q + dq), robot.fk(q - dq)
            W = (R1 - R0) @ robot.fk(q)[0].T / (2 * h)  # skew(w)
            np.testing.assert_allclose(J[:3, i], (p1 - p0) / (2 * h), atol=1e-8)
            np.testing.assert_allclose(J[3:, i], [W[2, 1], W[0, 2], W[1, 0]], atol=1e-8)
    assert robot.jacobian(random_q(np.random.default_rng(41), 6).reshape(2, 3, 6)).shape == \
        (2, 3, 6, 6)


@pytest.mark.parametrize("name", ALL_ROBOTS)
def test_singular_sets_are_flagged_and_random_poses_are_not(name):
    robot = geoik.robot(name)
    rng = np.random.default_rng(42)
    for make, kind in ((posesets.wrist, "wrist"), (posesets.elbow, "elbow"),
                       (posesets.shoulder, "shoulder")):
        s = make(robot, 300, rng)
        assert robot.singularities(s.q)[kind].all(), kind
        assert (robot.min_singular_value(s.q) < 1e-12).all(), kind
        # Every exact IK answer of a singular pose: at least one singular solution is found.
        sol = robot.ik(s.R, s.p)
        flagged = robot.is_singular(sol.q) & ~sol.is_ls
        assert flagged.any(axis=1).all(), kind
    q = random_q(rng, 2000)
    assert robot.is_singular(q).mean() < 0.001
    assert (robot.min_singular_value(q) > 0).all()


def test_seed_zero_pose():
    robot = geoik.robot("ur5e")
    assert robot.min_singular_value(np.zeros(6)) < 1e-15  # the seed prints 5.7e-17
    assert robot.manipulability(np.zeros(6)) < 1e-15
    sol = robot.ik(*robot.fk(np.zeros(6)))
    assert robot.is_singular(sol.q).all()  # wrist (q5 = 0) or elbow (q3 = 0) in all 8


def test_the_eight_branches_are_the_eight_configurations():
    robot = geoik.robot("ur10e")
    assert robot.configuration(np.deg2rad([0, -90, 90, -90, -90, 0])) == \
        "shoulder front, elbow up, wrist down"
    q = random_q(np.random.default_rng(43), 300)
    sol = robot.ik(*robot.fk(q))
    names = robot.configuration(sol.q)
    assert names.shape == (300, 8)
    regular = ~sol.is_ls.any(axis=1) & ~robot.is_singular(sol.q).any(axis=1)
    assert regular.mean() > 0.3
    for i in np.nonzero(regular)[0]:
        assert len(set(names[i])) == 8, names[i]  # one configuration per branch
        assert (robot.branch_of(sol.q[i]) == np.arange(8)).all()
    # The generating q is the branch branch_of names, with its configuration.
    b = robot.branch_of(q)
    np.testing.assert_array_equal(names[np.arange(300), b], robot.configuration(q))


@pytest.mark.parametrize("name", ALL_ROBOTS)
def test_every_reachable_wrist_singular_pose_gets_a_valid_solution(name):
    # The free angle q14 is chosen so that the arm reaches whenever it can (ur_ik.hpp):
    # every wrist-singular pose made from a joint vector is reproduced by an exact solution.
    robot = geoik.robot(name)
    s = posesets.wrist(robot, 2000, np.random.default_rng(44))
    Q, is_ls = robot.ik(s.R, s.p)
    R_ik, p_ik = robot.fk(Q)
    err = np.maximum(np.linalg.norm(p_ik - s.p[:, None], axis=-1),
                     np.abs(R_ik - s.R[:, None]).max(axis=(-1, -2)))
    assert (np.where(is_ls, np.inf, err).min(axis=1) < 1e-12).all()
