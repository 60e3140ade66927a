"""The contract every solver family keeps, checked with the same assertions on every registered
family (geoik.FAMILIES): each runs on the presets and the makers' URDF arms (geoik/data/urdf)
that classify into it, exactly or nearly, and on a calibrated copy of one of them. A family
added to the registry is picked up here once an arm of it exists.

- FK -> IK -> FK: the generating q among the solutions not flagged; every such solution
  reproduces its pose to 1e-12 (position relative to the arm's size).
- Least-squares rows: a pose far beyond reach gets every row flagged, finite, and the elbow's
  one least-squares root the same number in both of its rows.
- One pose alone, as a 4x4, inside stacks of any length at any position, and with any thread
  count: the same bits (on a near arm every pose takes one path, solve, so there this checks
  the plumbing; the lanes themselves are checked in tests/cpp).
- One branch alone: the same bits as that branch of all (exact arms; on a near arm a branch
  alone has no twin to be parted from, see NearFamilySolver).
- Bad input: a clear ValueError, or with on_invalid="nan" NaN rows flagged and the other poses'
  answers unchanged.
float is the C++ tests' part (tests/cpp: the stack contract on every registered family).
"""

import glob
import os

import numpy as np
import pytest

import geoik
from geoik.metrics import rotation_angle, wrapped
from helpers import perturbed_kin

import test_spherical_general as spherical_general
import test_spherical_intersecting as spherical_intersecting

URDF_DIR = os.path.join(os.path.dirname(geoik.__file__), "data", "urdf")
GENERAL_6R_ARMS = ("fanuc_crx10ia", "kinova_jaco2", "ufactory_xarm6", "yaskawa_hc10")


def _arms():
    """(label, Robot) of every preset and URDF arm a family solves, and one calibrated arm
    per family (a preset's DH perturbed as factories leave it, where the family has DH)."""
    arms = [(name, geoik.robot(name)) for name in ("ur3", "ur5e", "ur30")]
    for path in sorted(glob.glob(os.path.join(URDF_DIR, "*.urdf"))):
        name = os.path.basename(path)[:-5]
        robot = geoik.Robot.from_urdf(path)
        # The arms no family fits, solved by the general 6R method: one of each structure
        # (CRX: pairs meeting at both ends; JACO 2: 60-degree wrist; xArm 6 and HC10).
        if robot.family.name != "general_6r" or name in GENERAL_6R_ARMS:
            arms.append((name, robot))
    arms.append(("ur10e calibrated",
                 geoik.Robot.from_dh(*geoik.perturbed_dh("ur10e", np.random.default_rng(3)))))
    kuka = geoik.Robot.from_urdf(os.path.join(URDF_DIR, "kuka_kr6_r900.urdf")).kin
    arms.append(("kuka_kr6_r900 calibrated",
                 geoik.Robot(perturbed_kin(kuka, np.random.default_rng(4)))))
    # spherical_two_intersecting: no bundled arm has axes 2 and 3 apart, so a tilted IRB 120
    # and its calibrated copy (tests/test_spherical_intersecting.py).
    arms += spherical_intersecting.arms()
    arms += spherical_general.arms()  # spherical: a KR 6 with axis 3 tilted, axis 2 offset
    arms += __import__("test_three_parallel").arms()  # a UR5e with axes 5, 6 apart, and a calibrated copy
    return arms


ARMS = _arms()
IDS = [f"{r.family.name}:{label}" for label, r in ARMS]


def test_every_family_has_exact_and_near_arms():
    for family in geoik.FAMILIES:
        mine = [r for _, r in ARMS if r.family == family]
        assert any(r.exact for r in mine) and any(not r.exact for r in mine), family.name


def joints_within_limits(robot, rng, n):
    lo = np.maximum(robot.limits[:, 0], -np.pi)
    hi = np.minimum(robot.limits[:, 1], np.pi)
    return rng.uniform(lo, hi, size=(n, robot.dof))


def filled_rows_then_nan(robot, Q):
    """The families fill every row on an exact arm; on a near-family arm every branch row,
    then the rows of the solutions no branch holds; the general 6R method its count of rows
    (at least one: a least-squares row where nothing reaches the pose); the rest NaN."""
    rows = np.isfinite(Q).all(-1)
    if robot.exact and robot.family.name != "general_6r":
        return rows.all()
    first = 1 if robot.exact else robot.family.max_solutions
    return rows[..., :first].all() and np.isnan(Q[~rows]).all() and \
        (np.diff(rows[..., first - 1:].astype(int), axis=-1) <= 0).all()


def same_bits(a, b):
    """Equal, NaN where NaN: the arrays' bytes are the same."""
    return a.shape == b.shape and a.tobytes() == b.tobytes()


@pytest.mark.parametrize("label, robot", ARMS, ids=IDS)
def test_round_trip(label, robot):
    q = joints_within_limits(robot, np.random.default_rng(1), 1000)
    R, p = robot.fk(q)
    sol = robot.ik(R, p)
    assert sol.q.shape == (1000, robot.max_solutions, robot.dof)
    exact = ~sol.is_ls
    assert np.isfinite(sol.q[exact]).all() and filled_rows_then_nan(robot, sol.q)
    R_ik, p_ik = robot.fk(np.nan_to_num(sol.q))
    assert np.linalg.norm(p_ik - p[:, None], axis=-1)[exact].max() <= 1e-12 * robot.size
    assert rotation_angle(R_ik, R[:, None])[exact].max() <= 1e-12
    # Next to the wrist singularity the orientation pins q4 and q6 only to the rounding of
    # what reaches the wrist (1e-12 rad through the arm) over |sin q5|: the generating q's own
    # such band on those two joints (a denso_vs060 q with q5 = 9.5e-6 rad and the elbow 3e-4
    # from its fold came back 1.1e-7 rad off in q4 and q6, its pose to 1e-15).
    measures = robot.singular_measures(q)  # () for the general 6R method: no named wrist
    wrist = np.abs(measures[0]) if measures else np.full(len(q), np.inf)
    wrist_joints = np.isin(np.arange(robot.dof), (3, 5))
    tol = 1e-7 + np.outer(1e-12 / np.maximum(wrist, 1e-300), wrist_joints)
    found = (np.where(exact[..., None], np.abs(wrapped(sol.q - q[:, None])), np.inf) <= tol[:, None]).all(-1).any(-1)
    # Measured: 100% on every exact arm; on the near arms 99.9% (the calibrated KUKA) and
    # 100% (the others) with the solutions no branch holds added after the branches
    # (geoik.near_complete); 98.2% to 99.9% by the branches alone.
    assert found.mean() >= (1.0 if robot.exact else 0.998), found.mean()


@pytest.mark.parametrize("label, robot", ARMS, ids=IDS)
def test_least_squares_rows_beyond_reach(label, robot):
    q = joints_within_limits(robot, np.random.default_rng(2), 50)
    R, p = robot.fk(q)
    base = robot.kin.P[:, 0]
    far = base + 3 * robot.size * (p - base) / np.linalg.norm(p - base, axis=1)[:, None]
    sol = robot.ik(R, far)
    assert sol.is_ls.all() and filled_rows_then_nan(robot, sol.q)
    # A least-squares answer reaches out toward the pose: its best row misses the target by
    # no more than the nearest of 1000 random configurations does, plus twice the lever
    # after joint 4 (the pose's orientation fixes where that part points; the random ones
    # point it anywhere), plus 5% of the arm's size: each subproblem's least-squares root
    # is taken in turn, which is not the global least-squares position (a Puma 560, whose
    # shoulder root keeps its 0.15 m lateral offset exact, misses by 1 cm more than the
    # nearest configuration). One that does not aim at the target misses by its whole reach.
    _, p_any = robot.fk(joints_within_limits(robot, np.random.default_rng(1), 1000))
    best_any = np.linalg.norm(p_any[None] - far[:, None], axis=-1).min(-1)
    lever = np.linalg.norm(robot.kin.P[:, 4:], axis=0).sum()
    _, p_ik = robot.fk(np.nan_to_num(sol.q))
    miss = np.where(np.isnan(sol.q[..., 0]), np.inf,
                    np.linalg.norm(p_ik - far[:, None], axis=-1)).min(-1)
    assert (miss <= best_any + 2 * lever + 0.05 * robot.size).all(), (miss - best_any).max()
    # The elbow cannot reach: its one least-squares root is one number in both of its rows
    # (the two rows differing only in the elbow's bit have the same bits), on an exact arm;
    # a near arm refines each row on its own.
    if robot.exact and "elbow" in robot.family.bit_names:
        bit = 1 << robot.family.bit_names.index("elbow")
        low = [b for b in range(robot.family.max_solutions) if not b & bit]
        assert np.array_equal(sol.q[:, low], sol.q[:, [b | bit for b in low]])


@pytest.mark.parametrize("label, robot", ARMS, ids=IDS)
def test_one_pose_stacks_and_tails_give_the_same_bits(label, robot):
    rng = np.random.default_rng(3)
    q = joints_within_limits(robot, rng, 60)
    q[::7, 4] = 0.0  # wrist-singular poses among regular ones
    R, p = robot.fk(q)
    p[::11] *= 2.5  # and unreachable ones
    one = [robot.ik(R[i], p[i]) for i in range(len(p))]
    T = np.zeros((len(p), 4, 4))
    T[:, :3, :3], T[:, :3, 3], T[:, 3, 3] = R, p, 1.0
    for i in (0, 7, 11, 59):
        alone = robot.ik(T[i])
        assert same_bits(alone.q, one[i].q) and same_bits(alone.is_ls, one[i].is_ls)
    for start in (0, 5):
        for length in (1, 2, 7, 8, 9, 17, 33):
            stack = robot.ik(R[start:start + length], p[start:start + length])
            for k in range(length):
                assert same_bits(stack.q[k], one[start + k].q), (start, length, k)
                assert same_bits(stack.is_ls[k], one[start + k].is_ls), (start, length, k)


@pytest.mark.parametrize("label, robot", ARMS, ids=IDS)
def test_threads_give_the_same_bits(label, robot):
    # an exact stack of n poses splits into n // 4096 parts; near (~5 us a pose) and general
    # 6R (~100 us) ones into parts of 16 and 4
    n = 13000 if robot.exact and robot.family.name != "general_6r" else 200
    R, p = robot.fk(joints_within_limits(robot, np.random.default_rng(4), n))
    base = robot.ik(R, p, threads=1)
    for threads in (2, 3):
        other = robot.ik(R, p, threads=threads)
        assert same_bits(other.q, base.q) and same_bits(other.is_ls, base.is_ls), threads


BRANCHED = [(i, a) for i, a in zip(IDS, ARMS) if a[1].exact and a[1].family.name != "general_6r"]


@pytest.mark.parametrize("label, robot", [a for _, a in BRANCHED], ids=[i for i, _ in BRANCHED])
def test_one_branch_is_that_branch_of_all(label, robot):
    R, p = robot.fk(joints_within_limits(robot, np.random.default_rng(5), 40))
    every = robot.ik(R, p)
    for b in range(robot.max_solutions):
        stack = robot.ik(R, p, branch=b)
        assert same_bits(stack.q, np.ascontiguousarray(every.q[:, b]))
        assert same_bits(stack.is_ls, np.ascontiguousarray(every.is_ls[:, b]))
        alone = robot.ik(R[3], p[3], branch=b)
        assert same_bits(alone.q, every.q[3, b]) and alone.is_ls == every.is_ls[3, b]


@pytest.mark.parametrize("label, robot", ARMS, ids=IDS)
def test_bad_input(label, robot):
    R, p = robot.fk(joints_within_limits(robot, np.random.default_rng(6), 10))
    sol = robot.ik(R, p)
    bent = R.copy()
    bent[4] *= 1.01
    with pytest.raises(ValueError, match=r"R\[4\] is not a rotation matrix: max \|R\^T R - I\| = 0.0201"):
        robot.ik(bent, p)
    holed = p.copy()
    holed[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"`p` must be finite, but p\[2, 1\] is nan"):
        robot.ik(R, holed)
    with pytest.raises(ValueError, match=r"`branch` must be an integer in \[0, "):
        robot.ik(R, p, branch=robot.max_solutions)
    if robot.family.name == "general_6r":  # its rows are solutions, not branches
        with pytest.raises(ValueError, match="rows are its solutions sorted by angle"):
            robot.ik(R, p, branch=0)
    out = robot.ik(bent, holed, on_invalid="nan")
    bad = np.isin(np.arange(10), [2, 4])
    assert np.isnan(out.q[bad]).all() and out.is_ls[bad].all() and (out.valid == ~bad).all()
    assert same_bits(out.q[~bad], sol.q[~bad]) and same_bits(out.is_ls[~bad], sol.is_ls[~bad])
