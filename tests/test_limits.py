"""Joint limits, 2pi variants and nearest-to-seed: checked against brute-force enumeration."""

import itertools

import numpy as np
import pytest

import geoik
from geoik import limits as lim
from helpers import random_q

TWO_PI = 2 * np.pi


K = np.array(list(itertools.product(range(-3, 4), repeat=6)), dtype=float)  # all |k_j| <= 3


def brute_variants(q, limits):
    """Every q + 2 pi k with |k_j| <= 3 that lies within the limits: the naive enumeration
    (|q_j| <= pi and finite limits within +-4 pi need no larger k)."""
    x = q + TWO_PI * K
    keep = np.all((x >= limits[:, 0] - 1e-12) & (x <= limits[:, 1] + 1e-12), axis=1)
    return x[keep]


def same_rows(a, b):
    key = lambda m: sorted(map(tuple, np.round(m, 9)))
    return len(a) == len(b) and key(a) == key(b)


@pytest.mark.parametrize("limits", [
    np.array([[-TWO_PI, TWO_PI]] * 6),
    geoik.robot("ur5e").limits,
    np.array([[-1.0, 5.0], [-7.0, 0.5], [-np.pi, np.pi], [-3.0, 10.0], [0.0, 0.1], [-9, 9]]),
])
def test_variants_are_the_naive_enumeration(limits):
    rng = np.random.default_rng(30)
    for q in random_q(rng, 40):
        assert same_rows(lim.variants(q, limits), brute_variants(q, limits))


def test_ik_all_is_every_variant_of_every_exact_solution():
    robot = geoik.robot("ur10e")
    for q in random_q(np.random.default_rng(31), 20):
        R, p = robot.fk(q)
        sol = robot.ik(R, p)
        everything = robot.ik_all(R, p)
        expected = [brute_variants(sol.q[b], robot.limits) for b in range(8) if not sol.is_ls[b]]
        assert same_rows(everything.q, np.unique(np.round(np.vstack(expected), 12), axis=0))
        assert not everything.is_ls.any()
        assert lim.within(everything.q, robot.limits).all()
        R_all, p_all = robot.fk(everything.q)
        assert np.abs(p_all - p).max() < 1e-12 and np.abs(R_all - R).max() < 1e-12
        # The generating q (within the limits) is among them.
        assert np.abs(everything.q - q).max(axis=1).min() < 1e-9


def test_ur3_joint_6_is_continuous():
    robot = geoik.robot("ur3")
    assert np.isinf(robot.limits[5]).all() and (robot.limits[2] == [-np.pi, np.pi]).all()
    R, p = robot.fk(np.full(6, 0.5))
    c = robot.ik_closest(R, p, q_seed=[0.5, 0.5, 0.5, 0.5, 0.5, 0.5 + 20 * TWO_PI])
    assert abs(c.q[5] - (0.5 + 20 * TWO_PI)) < 1e-9 and c.distance < 1e-9


@pytest.mark.parametrize("metric", ["l1", "l2", "linf"])
def test_ik_closest_against_exhaustive_search(metric):
    robot = geoik.robot("ur5e")
    rng = np.random.default_rng(32)
    weights = np.array([2.0, 1.0, 1.0, 0.5, 0.5, 0.1])
    q = random_q(rng, 30)
    seeds = rng.uniform(-TWO_PI, TWO_PI, (30, 6))
    R, p = robot.fk(q)
    for w in (None, weights):
        choice = robot.ik_closest(R, p, q_seed=seeds, metric=metric, weights=w)
        for i in range(30):
            sol = robot.ik(R[i], p[i])
            cands = np.vstack([brute_variants(sol.q[b], robot.limits)
                               for b in range(8) if not sol.is_ls[b]])
            d = lim.distance(cands - seeds[i], metric, w)
            assert abs(choice.distance[i] - d.min()) < 1e-9, (metric, i)
            assert abs(lim.distance(choice.q[i] - seeds[i], metric, w) - d.min()) < 1e-9
            assert not choice.is_ls[i] and lim.within(choice.q[i], robot.limits)


def test_ik_closest_shapes_and_fallbacks():
    robot = geoik.robot("ur5e")
    R, p = robot.fk(random_q(np.random.default_rng(33), 4).reshape(2, 2, 6))
    c = robot.ik_closest(R, p, q_seed=np.zeros(6))
    assert c.q.shape == (2, 2, 6) and c.branch.shape == (2, 2) and c.distance.shape == (2, 2)
    # Out of reach: the least-squares solution nearest the seed, flagged.
    far = robot.ik_closest(R[0, 0], 3.0 * p[0, 0] / np.linalg.norm(p[0, 0]), q_seed=np.zeros(6))
    assert far.is_ls and far.branch >= 0 and np.isfinite(far.distance)
    # Limits that no solution fits: NaN, branch -1, distance inf.
    tight = geoik.URRobot(robot.kin, limits=np.array([[2.0, 2.1]] * 6))
    none = tight.ik_closest(R[0, 0], p[0, 0], q_seed=np.zeros(6))
    assert np.isnan(none.q).all() and none.branch == -1 and np.isinf(none.distance)
    assert tight.ik_all(R[0, 0], p[0, 0]).q.shape == (0, 6)


@pytest.mark.parametrize("call, message", [
    (lambda r: geoik.URRobot(r.kin, limits=np.zeros((6, 3))), r"`limits` to have shape \(6, 2\)"),
    (lambda r: geoik.URRobot(r.kin, limits=[[1, 0]] * 6), r"joint 1: lower 1 > upper 0"),
    (lambda r: geoik.URRobot(r.kin, limits=[[np.nan, 0]] * 6), r"must not contain NaN"),
    (lambda r: r.ik_closest(*r.fk(np.zeros(6)), q_seed=np.zeros(5)), r"`q_seed` to have shape"),
    (lambda r: r.ik_closest(*r.fk(np.zeros(6)), q_seed=np.zeros(6), metric="l3"), r"`metric`"),
    (lambda r: r.ik_closest(*r.fk(np.zeros(6)), q_seed=np.zeros(6), weights=-np.ones(6)),
     r"`weights` must be >= 0"),
    (lambda r: r.ik_all(*r.fk(np.zeros((2, 6)))), r"ik_all takes one pose"),
])
def test_bad_limits_and_seeds(call, message):
    with pytest.raises(ValueError, match=message):
        call(geoik.robot("ur5e"))


def test_ik_closest_at_the_wrist_singularity_finds_the_seed_configuration():
    # q5 = 0 or pi: a family of solutions; ik returns one member, ik_closest the one aimed
    # at the seed (measured: median distance 1.8 rad, max 4.2, to the generating q without it).
    from geoik.evaluation import posesets
    robot = geoik.robot("ur5e")
    rng = np.random.default_rng(34)
    s = posesets.wrist(robot, 100, rng)
    exact = robot.ik_closest(s.R, s.p, q_seed=s.q)
    assert exact.distance.max() < 1e-9 and not exact.is_ls.any()
    nudged = s.q + rng.normal(scale=0.01, size=s.q.shape)
    near = robot.ik_closest(s.R, s.p, q_seed=nudged)
    assert np.all(near.distance <= np.linalg.norm(nudged - s.q, axis=1) + 1e-9)
    R, p = robot.fk(near.q)
    assert np.abs(p - s.p).max() < 1e-12 and np.abs(R - s.R).max() < 1e-12
