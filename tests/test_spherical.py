"""The spherical-wrist family on its singular sets and beyond reach, on every makers' arm it
solves: wrist (axis 6 along axis 4), elbow stretched and folded, shoulder (wrist centre on
axis 1), and poses a known distance beyond reach. The random round trips, stacks, branches
and bad input are the contract's (test_contract.py)."""

import glob
import os

import numpy as np
import pytest

import geoik
from geoik.metrics import rotation_angle, wrapped
from geoik.subproblems import sp1

URDF_DIR = os.path.join(os.path.dirname(geoik.__file__), "data", "urdf")
ARMS = [r for r in (geoik.Robot.from_urdf(path, name=os.path.basename(path)[:-5])
                    for path in sorted(glob.glob(os.path.join(URDF_DIR, "*.urdf"))))
        if r.family.name == "spherical_two_parallel" and r.exact]
IDS = [r.name for r in ARMS]


def random_q(robot, rng, n):
    lo = np.maximum(robot.limits[:, 0], -np.pi)
    hi = np.minimum(robot.limits[:, 1], np.pi)
    return rng.uniform(lo, hi, size=(n, 6))


def assert_exact_rows_reproduce(robot, R, p, sol):
    """Every row flagged exact reproduces its pose to 1e-12, and none is NaN."""
    R_ik, p_ik = robot.fk(sol.q)
    exact = ~sol.is_ls
    assert np.isfinite(sol.q).all()
    assert np.linalg.norm(p_ik - p[:, None], axis=-1)[exact].max() <= 1e-12 * robot.size
    assert rotation_angle(R_ik, R[:, None])[exact].max() <= 1e-12


def found(Q, is_ls, q, tol=1e-7):
    """Per pose: some exact row of Q within tol of q (each joint modulo 2pi)."""
    d = np.abs(wrapped(Q - q[:, None])).max(-1)
    return np.where(is_ls, np.inf, d).min(-1) <= tol


def others_regular(robot, q, skip, band=1e-3):
    """Per q: every singular measure but measure `skip` (0 wrist, 1 elbow, 2 shoulder, the
    shoulder over the arm's size) at least band from zero."""
    m = robot.singular_measures(q)
    scale = (1.0, 1.0, 1.0 / robot.size)
    return np.all([np.abs(m[k]) * scale[k] >= band for k in range(3) if k != skip], axis=0)


def stretched_q3(robot):
    """q3 with the elbow stretched (upper arm and forearm in line across axis 3, seen along
    it) on robot.kin, whose joint origin 4 is the wrist centre; folded is q3 + pi."""
    H, P = robot.kin.H, robot.kin.P
    q3, _ = sp1(P[:, 3], P[:, 2], H[:, 2])
    return q3


@pytest.mark.parametrize("robot", ARMS, ids=IDS)
def test_wrist_singular_poses_keep_every_solution_exact(robot):
    q = random_q(robot, np.random.default_rng(10), 200)
    q[:, 4] = 0.0  # axis 6 along axis 4 on every arm here (their wrists are orthogonal)
    assert (np.abs(robot.singular_measures(q)[0]) <= 1e-15).all()
    R, p = robot.fk(q)
    sol = robot.ik(R, p)
    assert_exact_rows_reproduce(robot, R, p, sol)
    # The generating q's arm joints and q6 + s q4 (all the pose fixes: h6 = s h4 at q5 = 0)
    # are found. Which q4 a row has is the pose's rounding's choice unless the wrist is
    # singular to within it (q4 = 0 then): here q5 came back as 1.2e-13 on some rows.
    s = np.sign(robot.kin.H[:, 3] @ robot.kin.H[:, 5])
    same = np.abs(wrapped(sol.q - q[:, None]))[..., [0, 1, 2, 4]].max(-1) <= 1e-7
    pair = np.abs(wrapped(sol.q[..., 5] + s * sol.q[..., 3] - (q[:, 5] + s * q[:, 3])[:, None]))
    assert (same & (pair <= 1e-7) & ~sol.is_ls).any(-1).all()
    # ik_closest finds the seed's own q4, q6 in that family, where the seed is within the
    # limits (q5 = 0 is outside a Kinova Jaco's).
    inside = ((q >= robot.limits[:, 0]) & (q <= robot.limits[:, 1])).all(-1)
    # and away from the other singularities (beside an elbow fold the arm's joints carry
    # sqrt of rounding, 2e-11 rad on an M-710iC 9e-6 from it, and the wrist family then
    # holds only to that: the seed's member is not exact to 1e-12).
    inside &= others_regular(robot, q, skip=0)
    pick = robot.ik_closest(R[inside], p[inside], q_seed=q[inside])
    assert (np.abs(wrapped(pick.q - q[inside])).max(-1) <= 1e-9).all()


@pytest.mark.parametrize("metric", ["l1", "l2", "linf"])
@pytest.mark.parametrize("name", ["abb_irb120", "kuka_kr6_r900", "fanuc_m710ic"])
def test_ik_closest_at_the_wrist_singularity_against_a_dense_sweep(name, metric):
    # Each wrist-singular solution's family (q4 + s t, q6 - t at q5 = 0: axis 6 along s axis
    # 4) swept at 20001 values of t around the circle, each member's pose checked, the other
    # solutions' variants beside them: ik_closest's answer, for seeds anywhere within the
    # limits, is no farther than the sweep's best.
    from geoik import limits as lim
    robot = ARMS[IDS.index(name)]
    rng = np.random.default_rng(12)
    n = 30
    q = random_q(robot, rng, n)
    q[:, 4] = 0.0
    R, p = robot.fk(q)
    seeds = rng.uniform(np.maximum(robot.limits[:, 0], -7), np.minimum(robot.limits[:, 1], 7),
                        (n, 6))
    pick = robot.ik_closest(R, p, q_seed=seeds, metric=metric)
    s = np.sign(robot.kin.H[:, 3] @ robot.kin.H[:, 5])
    t = np.linspace(-np.pi, np.pi, 20001)
    for i in range(n):
        sol = robot.ik(R[i], p[i])
        exact = sol.q[~sol.is_ls]
        singular = np.abs(robot.singular_measures(exact)[0]) <= 1e-6
        members = [exact[~singular]]
        for q0 in exact[singular]:
            m = np.repeat(q0[None], len(t), axis=0)
            m[:, 3] += s * t
            m[:, 5] -= t
            R_m, p_m = robot.fk(m)
            assert np.abs(R_m - R[i]).max() < 1e-11 and np.abs(p_m - p[i]).max() < 1e-11
            members.append(m)
        members = np.vstack(members)
        best = lim.nearest_distance(members, seeds[i], robot.limits, metric)[1].min()
        assert pick.distance[i] <= best + 1e-9, (i, pick.distance[i], best)
    found = np.isfinite(pick.distance)
    R_k, p_k = robot.fk(pick.q[found])
    assert np.abs(R_k - R[found]).max() < 1e-12 and np.abs(p_k - p[found]).max() < 1e-12


@pytest.mark.parametrize("robot", ARMS, ids=IDS)
def test_elbow_stretched_and_folded_are_exact_double_roots(robot):
    q = random_q(robot, np.random.default_rng(11), 200)
    q[:100, 2] = stretched_q3(robot)
    q[100:, 2] = wrapped(stretched_q3(robot) + np.pi)
    assert (np.abs(robot.singular_measures(q)[1]) <= 1e-12).all()
    R, p = robot.fk(q)
    sol = robot.ik(R, p)
    assert_exact_rows_reproduce(robot, R, p, sol)
    # Folded, a Puma 560's wrist centre lands next to joint 2 (upper arm and forearm are both
    # 0.4318 m), at its shoulder singularity too: half the poses are doubly singular.
    regular = others_regular(robot, q, skip=1)
    assert regular.mean() >= 0.5
    # At the fold q3's two roots are one: both elbow branches of each shoulder, exact. The
    # joints are pinned only to the square root of the pose's rounding there, amplified by
    # the lever: an ABB IRB 6700 folded (wrist centre 3 cm from joint 2) came back 3.8e-7 rad
    # off in q2 and, through a wrist 0.086 rad from singular, 3.8e-6 in q4 and q6.
    assert found(sol.q[regular], sol.is_ls[regular], q[regular], tol=1e-4).all()
    assert (~sol.is_ls).sum(-1).min() >= 2


@pytest.mark.parametrize("robot", ARMS, ids=IDS)
def test_shoulder_singular_poses_are_solved(robot):
    """Wrist centre on axis 1: on an arm without lateral offset every q1 places it, and the
    two shoulder branches take q1 half a turn apart (0 and pi where the centre is on the axis
    exactly; the direction rounding gives otherwise); with an offset no pose has it."""
    H, P = robot.kin.H, robot.kin.P
    rng = np.random.default_rng(12)
    lateral = H[:, 1] @ (P[:, 1] + P[:, 2] + P[:, 3])
    R = geoik.kinematics.rot_stack(np.array([0.0, 0.0, 1.0]), rng.uniform(-3, 3, 50)) @ \
        geoik.kinematics.rot_stack(np.array([1.0, 0.0, 0.0]), rng.uniform(-3, 3, 50))
    # Centres on axis 1 at heights the arm reaches: 0.1 to 0.6 of its size above joint 1.
    t = rng.uniform(0.1, 0.6, 50) * robot.size
    centre = P[:, 0] + t[:, None] * H[:, 0]
    p = centre + R @ robot.kin.R_6T.T @ P[:, 6]
    sol = robot.ik(R, p)
    assert np.isfinite(sol.q).all()
    if abs(lateral) > 1e-9 * robot.size:
        assert sol.is_ls.all()
        return
    reached = (~sol.is_ls).any(-1)
    assert reached.mean() > 0.5
    assert_exact_rows_reproduce(robot, R, p, sol)
    both = ~sol.is_ls[:, 0] & ~sol.is_ls[:, 4]
    assert both.mean() > 0.5
    turn = np.abs(wrapped(sol.q[both, 4, 0] - sol.q[both, 0, 0]))
    np.testing.assert_allclose(turn, np.pi, atol=1e-9)


@pytest.mark.parametrize("robot", ARMS, ids=IDS)
def test_beyond_reach_by_a_known_gap(robot):
    """The stretched arm's pose moved out by gap along the arm (in the plane of the arm, away
    from joint 2): the rows of the generating q's shoulder root are least-squares, and the
    best misses by the gap exactly, as the stretched configuration it returns reaches as near
    as the arm can from that shoulder. (With a shoulder offset, the other root's shoulder may
    reach the moved pose: those rows are not checked here.)"""
    q = random_q(robot, np.random.default_rng(13), 100)
    q[:, 2] = stretched_q3(robot)
    R, p = robot.fk(q)
    H, P = robot.kin.H, robot.kin.P
    R_01 = geoik.kinematics.rot_stack(H[:, 0], q[:, 0])
    R_02 = R_01 @ geoik.kinematics.rot_stack(H[:, 1], q[:, 1])
    h2 = R_01 @ H[:, 1]
    o2 = P[:, 0] + R_01 @ P[:, 1]
    p_24 = P[:, 2] + geoik.kinematics.rot_stack(H[:, 2], q[:, 2]) @ P[:, 3]
    centre = o2 + np.einsum("nij,nj->ni", R_02, p_24)
    out = centre - o2
    out -= h2 * np.einsum("ij,ij->i", out, h2)[:, None]
    out /= np.linalg.norm(out, axis=1)[:, None]
    gap = 0.01 * robot.size
    sol = robot.ik(R, p + gap * out)
    assert np.isfinite(sol.q).all()
    mine = np.abs(wrapped(sol.q[..., 0] - q[:, :1])) <= 1e-9
    assert (mine.sum(-1) == 4).all() and sol.is_ls[mine].all()
    _, p_ik = robot.fk(sol.q)
    miss = np.where(mine, np.linalg.norm(p_ik - (p + gap * out)[:, None], axis=-1), np.inf).min(-1)
    np.testing.assert_allclose(miss, gap, rtol=1e-9)


@pytest.mark.parametrize("name, q_deg", [
    ("kuka_kr6_r900", [0, -90, 90, 0, 30, 0]),   # KUKA's zero has the upper arm forward
    ("fanuc_lrmate200id", [0, 0, 0, 0, 30, 0]),  # FANUC's zero: upper arm up, forearm forward
    ("abb_irb120", [0, 0, 0, 0, 30, 0]),
    ("yaskawa_gp8", [0, 0, 0, 0, 30, 0]),
])
def test_the_working_posture_is_front_elbow_up_no_flip(name, q_deg):
    """Each maker's usual working posture (upper arm up, forearm reaching forward, wrist bent
    by +30 deg) has the names its users give it, and the 8 solutions of its pose have 8
    different names."""
    robot = geoik.robot(name)
    q = np.deg2rad(q_deg)
    assert robot.configuration(q) == "shoulder front, elbow up, wrist no flip"
    sol = robot.ik(*robot.fk(q))
    assert len(set(robot.configuration(sol.q))) == 8
