"""Joint limits, 2pi variants and nearest-to-seed: checked against brute-force enumeration,
independent counts, and the pairwise-comparison ik_all that all_variants replaced."""

import itertools

import numpy as np
import pytest

import geoik
from geoik.evaluation import posesets
from geoik import limits as lim
from geoik.metrics import wrapped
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
    (lambda r: geoik.URRobot(r.kin, limits=[[0, 1]] * 5 + [[np.inf, np.inf]]),
     r"joint 6: \[inf, inf\] holds no finite angle"),
    (lambda r: geoik.URRobot(r.kin, limits=[[-np.inf, -np.inf]] * 6),
     r"joint 1: \[-inf, -inf\] holds no finite angle"),
    (lambda r: lim.all_variants(np.zeros((2, 7)), [False] * 2, [0, 1], [[0, 1]] * 6),
     r"`limits` to have shape \(7, 2\)"),
    (lambda r: lim.all_variants(np.zeros((2, 6)), [False], [0, 1], r.limits),
     r"`is_ls` and `branch` to have shape \(2,\)"),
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


@pytest.mark.parametrize("metric", ["l1", "l2", "linf"])
def test_ik_closest_at_the_wrist_singularity_against_a_dense_sweep(metric):
    # Each wrist-singular family swept densely in q14 = q2 + q3 + q4 (20001 values around
    # the circle, every member's pose checked), the non-singular solutions' variants beside
    # them: ik_closest's answer is no farther from the seed than the sweep's best. The
    # search it replaced (golden sections within 0.5 rad of a start) answered farther on 45
    # to 70 of 200 such poses with seeds within the limits, by up to 3.3 rad.
    from geoik import ur_family, wrist
    robot = geoik.robot("ur5e")
    rng = np.random.default_rng(35)
    s = posesets.wrist(robot, 12, rng)
    seeds = rng.uniform(robot.limits[:, 0], robot.limits[:, 1], (12, 6))
    choice = robot.ik_closest(s.R, s.p, q_seed=seeds, metric=metric)
    sweep = np.linspace(-np.pi, np.pi, 20001)
    for i in range(12):
        sol = robot.ik(s.R[i], s.p[i])
        exact = sol.q[~sol.is_ls]
        singular = np.abs(ur_family.measures(robot.nominal, exact)[0]) <= 1e-6
        members = [exact[~singular]]
        for q_ref in exact[singular]:
            q, reached = wrist.family_members(robot.nominal, s.R[i:i + 1], s.p[i:i + 1],
                                              q_ref[None], sweep[None])
            R, p = robot.fk(q[reached])  # q5 is within 1e-12 of 0, so each is within 1e-11
            assert np.abs(p - s.p[i]).max() < 1e-11 and np.abs(R - s.R[i]).max() < 1e-11
            members.append(q[reached])
        members = np.vstack(members)
        assert singular.any()
        best = lim.nearest_distance(members, seeds[i], robot.limits, metric)[1].min()
        assert choice.distance[i] <= best + 1e-9, (metric, i, choice.distance[i], best)
    R, p = robot.fk(choice.q)
    assert np.abs(p - s.p).max() < 1e-12 and np.abs(R - s.R).max() < 1e-12
    assert not choice.is_ls.any() and lim.within(choice.q, robot.limits).all()


# all_variants: the product of per-joint shifts, checked against counts and enumerations made
# here, and ik_all against the algorithm it replaced.

def old_variants(q, limits):
    """lim.variants before all_variants (a continuous joint keeps q; no half-infinite limits)."""
    k_lo, k_hi = lim.shift_range(q, limits)
    if np.any(k_lo > k_hi):
        return np.zeros((0, 6))
    axes = [np.array([q[j]]) if np.isinf(limits[j]).all()
            else q[j] + TWO_PI * np.arange(k_lo[j], k_hi[j] + 1) for j in range(6)]
    return np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=-1)


def old_ik_all(robot, R, p, least_squares=False):
    """ik_all as it was: each solution's variants, those within 1e-12 of an earlier row
    dropped (every new row compared with every row so far)."""
    sol = robot.ik(R, p)
    rows, flags, branches = np.zeros((0, 6)), [], []
    for b in range(8):
        if sol.is_ls[b] and not least_squares:
            continue
        v = old_variants(sol.q[b], robot.limits)
        if len(rows):
            v = v[np.abs(v[:, None] - rows[None]).max(-1).min(-1) > 1e-12]
        rows = np.concatenate([rows, v])
        flags += [sol.is_ls[b]] * len(v)
        branches += [b] * len(v)
    return rows, np.array(flags, dtype=bool), np.array(branches, dtype=int)


def independent_count(q, limits):
    """Variants of one q with finite limits: per joint floor - ceil + 1 shifts, multiplied."""
    n = np.floor((limits[:, 1] - q) / TWO_PI) - np.ceil((limits[:, 0] - q) / TWO_PI) + 1
    return int(np.prod(np.maximum(n, 0)))


def check_rows(rows, flags, branches, Q, is_ls, branch, limits):
    """Every row within the limits, equal modulo 2pi to the base it is labelled with, bases
    in order, no row twice."""
    assert rows.shape[1] == Q.shape[1] and len(flags) == len(branches) == len(rows)
    assert lim.within(rows, limits).all()
    src = np.array([list(branch).index(b) for b in branches], dtype=int)
    assert np.all(np.diff(src) >= 0)                      # ordered by base
    assert (flags == np.asarray(is_ls)[src]).all()
    k = (rows - Q[src]) / TWO_PI
    assert np.abs(k - np.round(k)).max(initial=0) < 1e-12
    assert len(np.unique(np.round(rows, 9), axis=0)) == len(rows)


def random_limits(rng, dof):
    lo = rng.uniform(-4 * TWO_PI, 0.5, dof)
    return np.stack([lo, lo + rng.uniform(0.0, 5 * TWO_PI, dof)], axis=1)


@pytest.mark.parametrize("dof", [6, 7])
def test_all_variants_count_and_rows(dof):
    rng = np.random.default_rng(40)
    for _ in range(30):
        B = int(rng.integers(0, 17))
        Q = rng.uniform(-np.pi, np.pi, (B, dof))
        is_ls = rng.random(B) < 0.3
        branch = rng.permutation(100)[:B]
        limits = random_limits(rng, dof)
        rows, flags, branches = lim.all_variants(Q, is_ls, branch, limits)
        assert len(rows) == sum(independent_count(q, limits) for q in Q)
        check_rows(rows, flags, branches, Q, is_ls, branch, limits)
        assert rows.dtype == float and flags.dtype == bool and branches.dtype.kind == "i"


def test_duplicate_bases_are_merged():
    rng = np.random.default_rng(41)
    limits = np.array([[-TWO_PI, TWO_PI]] * 6)
    a, b = rng.uniform(-np.pi, np.pi, (2, 6))
    a_shift = a + TWO_PI * np.array([1, 0, -1, 0, 0, 1]) + 3e-13   # a modulo 2pi
    near_a = a + 1e-9                                                # a different solution
    Q = np.array([a, b, a_shift, near_a])
    rows, flags, branches = lim.all_variants(Q, [False] * 4, [0, 1, 2, 3], limits)
    assert list(np.unique(branches)) == [0, 1, 3]
    assert len(rows) == sum(independent_count(q, limits) for q in (a, b, near_a))
    check_rows(rows, flags, branches, Q, [False] * 4, [0, 1, 2, 3], limits)
    # The first exact one is kept (its branch and flag), wherever the least-squares one was.
    rows, flags, branches = lim.all_variants(np.array([a, b, a_shift]), [True, False, False],
                                             [5, 6, 7], limits)
    assert list(np.unique(branches)) == [6, 7] and not flags.any()
    assert list(branches[:1]) == [6]                   # order by base kept: b first, then a
    rows, flags, branches = lim.all_variants(np.array([a, a_shift]), [True, True], [5, 7],
                                             limits)
    assert list(np.unique(branches)) == [5] and flags.all()


def nearest_admissible(w, lo, hi):
    """The angle w + 2 pi k (|k| <= 5) within [lo, hi] nearest w: the rule for a joint with
    an infinite bound, by enumeration."""
    c = w + TWO_PI * np.arange(-5, 6)
    c = c[(c >= lo) & (c <= hi)]
    return c[np.abs(c - w).argmin()]


def test_infinite_bounds_give_one_value():
    rng = np.random.default_rng(42)
    limits = np.array([[-np.inf, 1.0], [2.0, np.inf], [-np.inf, np.inf], [-np.inf, 10.0],
                       [-10.0, np.inf], [-TWO_PI, TWO_PI]])
    Q = rng.uniform(-np.pi, np.pi, (8, 6))
    rows, flags, branches = lim.all_variants(Q, [False] * 8, range(8), limits)
    assert len(rows) == 8 * 2  # joint 6's two shifts; the others one value each
    check_rows(rows, flags, branches, Q, [False] * 8, list(range(8)), limits)
    for q, row in zip(np.repeat(Q, 2, axis=0), rows):
        for j in range(5):
            assert row[j] == nearest_admissible(q[j], *limits[j])
    # Inside the bounds the angle itself (not the shift next to a far bound: 0.5 + 2pi is
    # within [-inf, 10] too); outside, the one next to the finite bound.
    one = lim.variants(np.array([0.5, 2.5, 3.0, 0.5, -0.5, 0.0]), limits)
    assert (one[:, :5] == [0.5, 2.5, 3.0, 0.5, -0.5]).all() and len(one) == 3
    one = lim.variants(np.array([2.0, 1.0, -np.pi, np.pi, 0.0, 0.1]), limits)
    assert (one[:, :5] == [2.0 - TWO_PI, 1.0 + TWO_PI, -np.pi, np.pi, 0.0]).all()
    # An angle given outside [-pi, pi] is wrapped first.
    one = lim.variants(np.array([0.5 + 3 * TWO_PI, 0, 0.2 - 7 * TWO_PI, 0, 0, 0]), limits)
    assert np.allclose(one[0, [0, 2]], [0.5, 0.2])


def test_ik_all_with_half_infinite_limits():
    robot = geoik.robot("ur5e")
    limits = robot.limits.copy()
    limits[0] = [-np.inf, 1.0]
    limits[3] = [-0.5, np.inf]
    half = geoik.URRobot(robot.kin, limits=limits)
    finite = limits[[1, 2, 4, 5]]
    for q in random_q(np.random.default_rng(43), 20):
        R, p = robot.fk(q)
        sol, every = robot.ik(R, p), half.ik_all(R, p)
        exact = [b for b in range(8) if not sol.is_ls[b]]
        # Joints 1 and 4 one value each: the count is that of the other four joints.
        assert len(every.q) == sum(independent_count(sol.q[b, [1, 2, 4, 5]], finite)
                                   for b in exact)
        check_rows(every.q, every.is_ls, every.branch, sol.q[exact], sol.is_ls[exact], exact,
                   limits)
        for row, b in zip(every.q, every.branch):
            assert row[0] == nearest_admissible(sol.q[b, 0], *limits[0])
            assert row[3] == nearest_admissible(sol.q[b, 3], *limits[3])
        R_all, p_all = robot.fk(every.q)
        assert np.abs(p_all - p).max() < 1e-12 and np.abs(R_all - R).max() < 1e-12


def test_the_cap_is_checked_before_building_rows(monkeypatch):
    Q = np.random.default_rng(44).uniform(-np.pi, np.pi, (8, 6))
    wide = np.array([[-20 * np.pi, 20 * np.pi]] * 6)
    wide[2] = [-np.pi, np.pi]  # one shift
    with pytest.raises(ValueError, match=r"allow 25,600,000 2pi variants of 8 solutions, more "
                       r"than geoik.limits.MAX_VARIANTS = 1,000,000; narrow the limits of "
                       r"joint 1 \[-62.83, 62.83\] \(20 shifts\), joint 2 .*joint 6"):
        lim.all_variants(Q, [False] * 8, range(8), wide)
    # 1e70 rows: a ValueError, not an attempt at allocating them.
    with pytest.raises(ValueError, match=r"MAX_VARIANTS"):
        lim.all_variants(Q, [False] * 8, range(8), np.array([[-1e12, 1e12]] * 6))
    # The cap itself is allowed, one row more is not.
    limits = np.array([[-TWO_PI, TWO_PI]] * 6)
    n = sum(independent_count(q, limits) for q in Q)
    monkeypatch.setattr(lim, "MAX_VARIANTS", n)
    assert len(lim.all_variants(Q, [False] * 8, range(8), limits)[0]) == n
    monkeypatch.setattr(lim, "MAX_VARIANTS", n - 1)
    with pytest.raises(ValueError, match=f"allow {n:,} 2pi variants"):
        lim.all_variants(Q, [False] * 8, range(8), limits)


@pytest.mark.parametrize("turns, rows_per_solution", [(1.75, None), (3.0, 6 ** 6)])
def test_ik_all_with_wide_limits(turns, rows_per_solution):
    # +-3.5pi took 17 s and 2.4 GB with the pairwise comparison; +-6pi asked for 97 GiB.
    robot = geoik.robot("ur5e")
    limits = np.array([[-turns * TWO_PI, turns * TWO_PI]] * 6)
    wide = geoik.URRobot(robot.kin, limits=limits)
    R, p = robot.fk(np.deg2rad([10, 20, 30, 40, 50, 60]))
    sol, every = robot.ik(R, p), wide.ik_all(R, p)
    exact = [b for b in range(8) if not sol.is_ls[b]]
    assert len(exact) == 8
    n = [independent_count(sol.q[b], limits) for b in exact]
    if rows_per_solution:  # +-6pi: 6 shifts per joint whenever q_j != 0
        assert n == [rows_per_solution] * 8
    assert every.q.shape == (sum(n), 6) and every.is_ls.shape == every.branch.shape == (sum(n),)
    assert (np.bincount(every.branch, minlength=8) == n).all()
    check_rows(every.q, every.is_ls, every.branch, sol.q, sol.is_ls, list(range(8)), limits)


@pytest.mark.parametrize("name, limits", [
    ("ur5e", None),
    ("ur3", None),  # joint 6 continuous
    ("ur10e", np.array([[-1.0, 5.0], [-7.0, 0.5], [-np.pi, np.pi], [-3.0, 10.0], [0.0, 0.1],
                        [-9.0, 9.0]])),
])
def test_ik_all_is_what_the_pairwise_algorithm_gave(name, limits):
    robot = geoik.robot(name)
    if limits is not None:
        robot = geoik.URRobot(robot.kin, limits=limits)
    rng = np.random.default_rng(45)
    sets = [posesets.random(robot, 200, rng), posesets.wrist(robot, 30, rng),
            posesets.shoulder(robot, 30, rng), posesets.elbow(robot, 30, rng),
            posesets.beyond(robot, 30, rng, 0.1)]
    merged = 0
    for s in sets:
        for R, p in zip(s.R, s.p):
            for ls in (False, True):
                new, old = robot.ik_all(R, p, least_squares=ls), old_ik_all(robot, R, p, ls)
                assert np.array_equal(new.q, old[0]), s.name
                assert np.array_equal(new.is_ls, old[1]) and np.array_equal(new.branch, old[2])
            sol = robot.ik(R, p)
            gap = np.abs(wrapped(sol.q[:, None] - sol.q[None])).max(-1) + np.eye(8)
            merged += (gap <= 1e-12).any()
    assert merged > 0  # singular poses where two branches coincide were among them
