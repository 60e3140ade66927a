"""Calibrated (nearly UR-structured) arms: the nearest UR model's analytic branches carried to
the exact model by pose correction, then Levenberg-Marquardt; and every real-arms feature
(limits, nearest, paths, frames, branches, invalid poses, threads) on such an arm."""

import re

import numpy as np
import pytest

import geoik
from geoik import limits as lim
from geoik import paths
from geoik.evaluation import posesets
from geoik.presets import nominal_dh, perturbed_dh
from geoik.arm import SAME_TOL
from geoik.metrics import rotation_angle, wrapped
from geoik.poses import transform
from helpers import perturbed_kin, random_q

ALPHA, A, D = nominal_dh("ur5e")


def calibration(seed):
    """UR5e DH perturbed as factory calibrations are: 0.2 deg, 2 mm, 0.1 deg offsets."""
    return perturbed_dh("ur5e", np.random.default_rng(seed))


def check_exact(robot, R, p, Q, is_ls):
    """Every solution not flagged reproduces its pose on the exact model to 1e-12 (position
    relative to the arm's size)."""
    assert np.isfinite(Q[..., :robot.family.max_solutions, :]).all()  # every branch row
    exact = ~is_ls
    assert np.isfinite(Q[exact]).all()
    R_ik, p_ik = robot.fk(np.nan_to_num(Q))
    assert np.linalg.norm(p_ik - p[..., None, :], axis=-1)[exact].max() <= 1e-12 * robot.size
    assert rotation_angle(R_ik, R[..., None, :, :])[exact].max() <= 1e-12


def recovered(Q, is_ls, q, tol=1e-7):
    """Per pose: is the generating q among the solutions not flagged?"""
    return np.where(is_ls, np.inf, np.abs(wrapped(Q - q[:, None])).max(-1)).min(-1) < tol


def check_round_trip(robot, n, seed, min_recovered):
    q = random_q(np.random.default_rng(seed), n)
    R, p = robot.fk(q)
    Q, is_ls = robot.ik(R, p)
    check_exact(robot, R, p, Q, is_ls)
    found = recovered(Q, is_ls, q)
    assert found.mean() >= min_recovered, found.mean()


def test_exact_ur_dh_stays_analytic():
    robot = geoik.Robot.from_dh(ALPHA, A, D)
    assert robot.exact and robot.family.name == "ur" and robot.nominal is robot.kin


@pytest.mark.parametrize("seed", [0, 1])
def test_calibrated_round_trip(seed):
    robot = geoik.Robot.from_dh(*calibration(seed))
    assert not robot.exact and robot.family.name == "ur"
    # The nominal (nearest UR) model alone misses the exact one by millimetres.
    q = random_q(np.random.default_rng(60), 500)
    nominal = geoik.Robot(robot.nominal)
    assert nominal.exact
    assert np.linalg.norm(nominal.fk(q)[1] - robot.fk(q)[1], axis=-1).max() > 1e-3
    # Measured: 99.6-99.75% of generating q among the solutions not flagged (2,000 poses,
    # seeds 0-2); the rest lie near singularities (see calibrated_ik.hpp).
    check_round_trip(robot, 1000, 61 + seed, 0.99)


def test_near_parallel_axes_with_huge_dh_offsets():
    # alpha2 = 1e-5 rad with d2 = +300 m, d3 = -300 m: 3 mm between axes 2 and 3 far away.
    alpha, d = ALPHA.copy(), D.copy()
    alpha[1], d[1], d[2] = 1e-5, 300.0, -300.0
    robot = geoik.Robot.from_dh(alpha, A, d)
    assert not robot.exact
    assert np.abs(robot.nominal.P).max() < 1.0  # the nearest UR model has compact offsets
    check_round_trip(robot, 500, 62, 0.99)


def test_unreachable_poses_are_flagged():
    robot = geoik.Robot.from_dh(*calibration(3))
    R, p = robot.fk(random_q(np.random.default_rng(63), 20))
    sol = robot.ik(R, 3.0 * p / np.linalg.norm(p, axis=1)[:, None])
    assert sol.is_ls.all() and np.isfinite(sol.q[:, :8]).all() and np.isnan(sol.q[:, 8:]).all()
    info = robot.ik_refined(R[:3], p[:3])
    assert info.iterations.shape == (3, 8) and info.converged.dtype == bool


def test_tool_on_a_calibrated_arm():
    robot = geoik.Robot.from_dh(*calibration(4))
    T_tool = transform(geoik.rot([0, 0, 1], 0.3), [0.01, 0.02, 0.15])
    tcp = robot.with_tool(T_tool)
    q = random_q(np.random.default_rng(64), 100)
    np.testing.assert_allclose(transform(*tcp.fk(q)), transform(*robot.fk(q)) @ T_tool, atol=1e-12)
    check_round_trip(tcp, 300, 65, 0.99)


def test_an_arm_far_from_ur_structure_is_solved_as_a_general_6r():
    alpha = ALPHA.copy()
    alpha[1] = np.deg2rad(10)
    robot = geoik.Robot.from_dh(alpha, A, D)
    assert robot.family.name == "general_6r" and robot.max_solutions == 16
    assert re.search(r"ur: no \(largest gap: axes 2 and 3 parallel, 0.175 rad\)",
                     str(robot.classification))
    q = random_q(np.random.default_rng(66), 20)
    sol = robot.ik(*robot.fk(q))
    d = np.abs(wrapped(sol.q - q[:, None])).max(-1)
    assert np.where(np.isnan(d) | sol.is_ls, np.inf, d).min(-1).max() < 1e-9


def test_an_arm_beyond_the_near_gap_is_solved_as_a_general_6r():
    # Axes tilted by 1 deg, offsets moved by 1 cm: 3.7e-2 off the UR family. The near path
    # (taken up to 5e-2 before near_gap was 1e-2) recovered 99.0% of these 2,000 q.
    kin = perturbed_kin(geoik.robot("ur5e").kin, np.random.default_rng(6), angle_deg=1.0,
                        length=1e-2)
    robot = geoik.Robot(kin)
    ur = next(f for f in robot.classification.fits if f.family.name == "ur")
    assert geoik.families.NEAR_GAP < ur.gap < 0.05 and robot.family.name == "general_6r"
    q = random_q(np.random.default_rng(1), 2000)
    R, p = robot.fk(q)
    Q, is_ls = robot.ik(R, p)
    assert recovered(Q, is_ls, q).all()


@pytest.mark.parametrize("name, seed", [("ur5e", 1), ("ur5e", 3), ("ur3e", 3)])
def test_ik_finds_the_solutions_the_branches_lose(name, seed):
    # Calibrations on which the general method's searches, run only where a flagged branch
    # nearly reached the pose or an exact row lay by the wrist singularity, left 1, 2 and 3
    # of these 20,000 q without their generating q: a flagged branch by the wrist (q5 up to
    # 0.13 rad from it, often with the elbow at a fold), its exact neighbours farther off, and
    # an odd count of exact rows (a 6R arm's real solutions come in pairs).
    robot = geoik.Robot.from_dh(*perturbed_dh(name, np.random.default_rng(seed)))
    q = random_q(np.random.default_rng(1), 20_000)
    R, p = robot.fk(q)
    Q, is_ls = robot.ik(R, p)
    # Within 1e-6 rad: next to a double root q moves as the square root of the pose's
    # rounding (a shoulder-singular pose here: a row reproducing it to 6e-13 m, 4.5e-7 rad off)
    found = recovered(Q, is_ls, q, tol=1e-6)
    assert found.all(), np.nonzero(~found)[0]
    # Every unflagged row exact; its flag was set by the C++ forward kinematics at 1e-12 of
    # the size, which numpy's rounds differently by 1e-16 m (a row at 1.00005e-12 here).
    R_ik, p_ik = robot.fk(np.nan_to_num(Q))
    exact = ~is_ls
    assert np.linalg.norm(p_ik - p[:, None], axis=-1)[exact].max() <= 1.001e-12 * robot.size
    assert rotation_angle(R_ik, R[:, None])[exact].max() <= 1.001e-12


def test_singular_sets_converge_or_are_flagged():
    # Poses made at the nominal model's singular joints, on the exact model: next to the exact
    # arm's singularities, where the solutions move fast with the pose. Never silently wrong.
    robot = geoik.Robot.from_dh(*calibration(5))
    rng = np.random.default_rng(66)
    for make, least in ((posesets.wrist, 0.3), (posesets.elbow, 0.98),
                        (posesets.shoulder, 0.95)):
        s = make(robot, 300, rng)
        info = robot.ik_refined(s.R, s.p)
        check_exact(robot, s.R, s.p, info.q, info.is_ls)
        # Every solution not flagged converged, and the solver's own error figures are the
        # errors our forward kinematics measures.
        exact = ~info.is_ls
        assert info.converged[exact].all()
        R_ik, p_ik = robot.fk(info.q)
        measured = np.linalg.norm(p_ik - s.p[:, None], axis=-1)
        np.testing.assert_allclose(info.position_error[exact], measured[exact], rtol=0,
                                   atol=1e-15)
        # Measured (generating q among the solutions, 1,000 poses, three calibrations): 99.0%
        # elbow, 97.0% shoulder, and 49.4% wrist (here, 300 poses: 99.3%, 96.3%, 34%): at
        # q5 = 0 on the exact arm many q are among the solutions that exist only as the nominal
        # wrist families split (up to 16 for a general 6R), which no branch leads to. A seed
        # or a path finds them (test_nearest_to_a_seed, test_path_through_the_wrist_...).
        assert recovered(info.q, info.is_ls, s.q).mean() >= least, make.__name__


def test_no_two_unflagged_solutions_coincide():
    robot = geoik.Robot.from_dh(*calibration(6))
    q = random_q(np.random.default_rng(67), 1000)
    Q, is_ls = robot.ik(*robot.fk(q))
    gap = np.abs(wrapped(Q[:, :, None] - Q[:, None])).max(-1)
    both = ~is_ls[:, :, None] & ~is_ls[:, None] & ~np.eye(robot.max_solutions, dtype=bool)
    assert gap[both].min() >= 1e-7


def test_branches_threads_and_invalid_poses():
    robot = geoik.Robot.from_dh(*calibration(7))
    q = random_q(np.random.default_rng(68), 300)
    R, p = robot.fk(q)
    sol = robot.ik(R, p)
    for b in range(8):
        # Alone, a branch has no twin to be parted from at a fold nor another to be a double
        # of, and it is solved by the scalar code (all 8 on SIMD lanes); where both answers
        # are exact they are the same solution.
        one = robot.ik(R, p, branch=b)
        check_exact(robot, R, p, one.q[:, None], one.is_ls[:, None])
        both = ~one.is_ls & ~sol.is_ls[:, b]
        assert both.mean() > 0.8
        assert np.abs(wrapped(one.q[both] - sol.q[both, b])).max() < 1e-9
    two = robot.ik(R, p, threads=2)
    np.testing.assert_array_equal(two.q, sol.q)
    np.testing.assert_array_equal(two.is_ls, sol.is_ls)
    np.testing.assert_array_equal(robot.ik(R[0], p[0]).q, sol.q[0])  # the one-pose path
    bad = p.copy()
    bad[3] = np.nan
    out = robot.ik(R, bad, on_invalid="nan")
    assert np.isnan(out.q[3]).all() and out.is_ls[3].all() and not out.valid[3]
    keep = np.arange(len(p)) != 3
    np.testing.assert_array_equal(out.q[keep], sol.q[keep])
    with pytest.raises(ValueError, match=r"`p` must be finite, but p\[3, 0\] is nan"):
        robot.ik(R, bad)


def test_limits_and_every_variant():
    limits = lim.preset_limits("ur5e")
    robot = geoik.Robot.from_dh(*calibration(9), limits=limits)
    q = random_q(np.random.default_rng(69), 20)
    for q_i in q:
        R, p = robot.fk(q_i)
        every = robot.ik_all(R, p)
        assert lim.within(every.q, limits).all()
        check_exact(robot, R, p, every.q[None], every.is_ls[None])
        sol = robot.ik(R, p)
        assert len(every.q) == sum(len(lim.variants(sol.q[b], limits))
                                   for b in range(8) if not sol.is_ls[b])


def test_nearest_to_a_seed():
    robot = geoik.Robot.from_dh(*calibration(10), limits=lim.preset_limits("ur5e"))
    q = random_q(np.random.default_rng(70), 500)
    R, p = robot.fk(q)
    seed = q + np.random.default_rng(71).normal(scale=1e-3, size=q.shape)
    choice = robot.ik_closest(R, p, q_seed=seed)
    check_exact(robot, R, p, choice.q[:, None], choice.is_ls[:, None])
    # Measured 100%: the seed's own solution, refined, wins.
    assert (np.abs(wrapped(choice.q - q)).max(-1) < 1e-7).mean() >= 0.99
    # Next to the singularities too, where no nominal branch may lead to the seed's own
    # solution (measured: 99.0% wrist, 99.3% elbow, 100% shoulder of 300 poses each, the
    # seed 1e-3 rad off every joint).
    for make in (posesets.wrist, posesets.elbow, posesets.shoulder):
        s = make(robot, 300, np.random.default_rng(72))
        near = robot.ik_closest(s.R, s.p, q_seed=s.q + 1e-3)
        check_exact(robot, s.R, s.p, near.q[:, None], near.is_ls[:, None])
        assert (np.abs(wrapped(near.q - s.q)).max(-1) < 1e-7).mean() >= 0.98, make.__name__


def test_path_on_a_calibrated_arm():
    robot = geoik.Robot.from_dh(*calibration(11))
    q0 = np.array([0.4, -1.2, 1.4, -1.6, -1.5, 0.3])
    q1 = np.array([1.4, -0.8, 0.9, -1.0, -1.2, 1.0])
    T0, T1 = transform(*robot.fk(q0)), transform(*robot.fk(q1))
    T = paths.line(T0, T1, 200)
    R, p = T[:, :3, :3], T[:, :3, 3]
    path = robot.ik_path(R, p, q0)
    assert not path.is_ls.any() and len(path.branch_changes) == 0
    check_exact(robot, R, p, path.q[:, None], path.is_ls[:, None])
    np.testing.assert_allclose(path.q[0], q0, atol=1e-9)
    # Continuous: a 200-step line moves no joint by more than a few hundredths of a radian.
    assert np.abs(np.diff(path.q, axis=0)).max() < 0.05


def test_base_on_a_calibrated_arm():
    robot = geoik.Robot.from_dh(*calibration(12))
    T_base = transform(geoik.rot([1, 1, 0] / np.sqrt(2), 0.4), [0.5, -0.2, 0.8])
    placed = robot.with_base(T_base)
    q = random_q(np.random.default_rng(73), 100)
    np.testing.assert_allclose(transform(*placed.fk(q)), T_base @ transform(*robot.fk(q)),
                               atol=1e-12)
    check_round_trip(placed, 300, 74, 0.99)


def test_path_through_the_wrist_singularity_of_a_calibrated_arm():
    # A joint-space line through q5 = 0: the path's poses are reached by the q that made
    # them, and following them recovers those q (by continuation from the previous one).
    robot = geoik.Robot.from_dh(*calibration(13))
    s = np.linspace(0, 1, 201)[:, None]
    q_a = np.array([0.5, -1.1, 1.2, -0.8, 0.4, 0.3])
    q_b = np.array([0.9, -0.9, 1.0, -0.5, -0.4, 1.1])
    q = (1 - s) * q_a + s * q_b
    R, p = robot.fk(q)
    path = robot.ik_path(R, p, q_a)
    assert not path.is_ls.any()
    np.testing.assert_allclose(path.q, q, atol=1e-7)


@pytest.mark.parametrize("name", geoik.robots(kind="dh"))
def test_every_preset_calibrated(name):
    # Measured, 500 poses x 3 calibrations per preset: 99.2-100% found, all within 1e-12.
    robot = geoik.Robot.from_dh(*perturbed_dh(name, np.random.default_rng(75)))
    assert not robot.exact
    check_round_trip(robot, 300, 76, 0.98)


def test_ik_and_ik_all_find_the_solutions_next_to_the_wrist_singularity():
    # At q5 = 0 the generating q is often none of the 8 branches' solutions (the nominal
    # wrist families split into more exact solutions than branches, up to 12 here): ik adds
    # those no branch holds (the general 6R method on the exact arm: geoik.near_complete),
    # and ik_all lists every one with its 2pi variants. Measured on these 300 poses: 34%
    # among the 8 branch rows, 92.7% by ik_all before ik added them, 100% by ik now; every
    # row exact, none listed twice.
    robot = geoik.Robot.from_dh(*calibration(5))
    s = posesets.wrist(robot, 300, np.random.default_rng(66))
    sol = robot.ik(s.R, s.p)
    check_exact(robot, s.R, s.p, sol.q, sol.is_ls)
    in_branches = recovered(sol.q[:, :8], sol.is_ls[:, :8], s.q).sum()
    in_ik = recovered(sol.q, sol.is_ls, s.q).sum()
    assert (~sol.is_ls).sum(-1).max() > 8  # more solutions than branches
    in_all = 0
    for R, p, q in zip(s.R, s.p, s.q):
        every = robot.ik_all(R, p)
        check_exact(robot, R[None], p[None], every.q[None], every.is_ls[None])
        gap = np.abs(every.q[:, None] - every.q[None]).max(-1)  # 2pi variants differ
        assert (gap + np.eye(len(gap)) * 9 > SAME_TOL).all()
        in_all += (np.abs(every.q - q).max(-1) < 1e-7).any()
    n = len(s.p)
    assert in_ik >= 0.99 * n and in_all >= in_ik and in_branches < in_ik - 0.4 * n, \
        (in_branches, in_ik, in_all)
    # Away from the wrist singularity nothing is added.
    q = random_q(np.random.default_rng(77), 50)
    q = q[np.abs(np.sin(q[:, 4])) > 0.3]
    for R, p in zip(*robot.fk(q)):
        sol = robot.ik(R, p)
        assert len(robot.ik_all(R, p).q) == sum(
            len(lim.variants(sol.q[b], robot.limits)) for b in range(robot.max_solutions)
            if not sol.is_ls[b])


def test_ik_counts_agree_with_multistart_next_to_the_wrist_singularity():
    # The independent count (test_general_6r.multistart: damped Newton on the exact arm from
    # 600 random starts, no elimination) on poses at and beside q5 = 0 of a calibrated UR5e:
    # every solution it reaches is one of ik's exact rows, and so is the generating q. It is
    # a lower bound: at q5 = 0 J's smallest singular value is 4e-5 at the generating q
    # itself, whose basin 3000 starts missed on one pose here, which ik finds.
    from test_general_6r import multistart
    robot = geoik.Robot.from_dh(*calibration(0))
    rng = np.random.default_rng(78)
    q = random_q(rng, 12)
    q[:, 4] = [0.0, 1e-3, -1e-2, 0.03] * 3
    R, p = robot.fk(q)
    sol = robot.ik(R, p)
    check_exact(robot, R, p, sol.q, sol.is_ls)
    counts = []
    for i in range(12):
        mine = sol.q[i][~sol.is_ls[i]]
        theirs = multistart(robot.kin, R[i], p[i], seed=i)
        gap = np.abs(wrapped(theirs[:, None] - mine[None])).max(-1)
        assert (gap.min(axis=1) < 1e-6).all() and len(mine) >= len(theirs), \
            (i, len(mine), len(theirs))
        counts.append((len(mine), len(theirs)))
    assert recovered(sol.q, sol.is_ls, q).all()
    assert max(c for c, _ in counts) > 8  # more solutions than branches: rows 8 and on


def test_refine_from_checks_its_start():
    robot = geoik.Robot.from_dh(*calibration(14))
    R, p = robot.fk(np.array([0.3, -1.0, 1.0, -0.5, 1.0, 0.2]))
    q, ok = robot.refine_from(R, p, [0.31, -1.0, 1.0, -0.5, 1.0, 0.2])
    assert ok and np.abs(wrapped(q - [0.3, -1.0, 1.0, -0.5, 1.0, 0.2])).max() < 1e-9
    with pytest.raises(ValueError, match=r"Expected `q_start` to have shape \(6,\), got \(5,\)"):
        robot.refine_from(R, p, np.zeros(5))
    with pytest.raises(ValueError, match=r"`q_start` must be finite"):
        robot.refine_from(R, p, [np.nan] * 6)
