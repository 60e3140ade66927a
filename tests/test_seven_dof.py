"""7-joint arms: the presets against urchin and the makers' zero poses; the SRS family's round
trips from each q's own SEW angle, agreement with geoik.reference.srs_ik, sew_angle(ik(psi))
== psi, the singular cases (straight elbow, the stereographic pole, the conventional line,
shoulder and wrist), least squares beyond reach; ik_closest against a dense psi sweep; locked
joints (Panda, iiwa, Gen3); ik_all; bad input."""

import pickle
import re
import warnings

import numpy as np
import pytest

import geoik
from geoik import limits as lim
from geoik import reference as ref
from geoik.metrics import wrapped
from geoik import seven_dof as seven_dof_module
from geoik.presets import sample_q
from geoik.urdf import load_chain

SEVEN = ["flexiv_rizon4", "franka_fr3", "franka_panda", "kinova_gen3", "kuka_iiwa14",
         "kuka_iiwa7", "rokae_xmate_pro7", "ufactory_xarm7"]
SRS_ARMS = ["kuka_iiwa7", "kuka_iiwa14", "rokae_xmate_pro7"]
R_REF = {"stereographic": (1.0, 0.0, 0.0), "conventional": (0.0, 0.0, 1.0)}


def rot_angle(Ra, Rb):
    """Angle (rad) of Ra^T Rb, per stacked pair: 2 asin(|Ra - Rb|_F / sqrt 8), which keeps
    its digits near 0 (arccos of the trace does not)."""
    f = np.linalg.norm(Ra - Rb, axis=(-2, -1))
    return 2 * np.arcsin(np.clip(f / np.sqrt(8), 0.0, 1.0))


def pose_errors(robot, Q, R, p):
    """Position (m) and orientation (rad) error of each row of Q (..., M, 7) against its pose."""
    Rq, pq = robot.fk(Q)
    return np.linalg.norm(pq - p[..., None, :], axis=-1), rot_angle(Rq, R[..., None, :, :])


def joint_gap(Q, q):
    """Largest joint difference (mod 2pi) of each row of Q (..., M, 7) from q (..., 7)."""
    return np.abs(wrapped(Q - q[..., None, :])).max(-1)


# The presets ---------------------------------------------------------------------------------

def test_the_seven_joint_presets_are_listed_and_described():
    assert geoik.robots(kind="urdf7") == SEVEN
    assert not set(SEVEN) & set(geoik.robots())  # the default list stays 6-joint for now
    for name in SEVEN:
        info = geoik.preset_info(name)
        assert info.dof == 7 and info.kind == "urdf" and info.limits.shape == (7, 2)
        assert re.fullmatch(r"[0-9a-f]{40}", info.commit), name
        assert info.family == ("srs" if name in SRS_ARMS else None), name
        robot = geoik.robot(name)
        assert robot.dof == 7 and robot.name == name
        assert (robot.family is not None) == (name in SRS_ARMS)
        np.testing.assert_array_equal(robot.limits, info.limits)


def test_the_presets_forward_kinematics_against_urchin_and_the_makers_zero_poses():
    urchin = pytest.importorskip("urchin")
    rng = np.random.default_rng(70)
    for name in SEVEN:
        info = geoik.preset_info(name)
        robot = geoik.robot(name)
        names = load_chain(info.file).joint_names
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            u = urchin.URDF.load(info.file, lazy_load_meshes=True)
        q = np.vstack([np.zeros(7), sample_q(robot, 20, rng)])
        R, p = robot.fk(q)
        for i, qi in enumerate(q):
            T = {link.name: T for link, T in u.link_fk(cfg=dict(zip(names, qi))).items()}
            T_tip = np.linalg.inv(T[info.base_link]) @ T[info.tip_link]
            assert np.abs(T_tip[:3, 3] - p[i]).max() < 1e-14, name
            assert np.abs(T_tip[:3, :3] - R[i]).max() < 1e-14, name
    # The makers' published zero poses: the flange above the base by the link lengths.
    zero = lambda n: geoik.robot(n).fk(np.zeros(7))[1]
    np.testing.assert_allclose(zero("kuka_iiwa14"), [0, 0, 0.36 + 0.42 + 0.4 + 0.126], atol=1e-15)
    np.testing.assert_allclose(zero("kuka_iiwa7"), [0, 0, 0.34 + 0.4 + 0.4 + 0.126], atol=1e-15)
    for n in ("franka_panda", "franka_fr3"):
        np.testing.assert_allclose(zero(n), [0.088, 0, 0.333 + 0.316 + 0.384 - 0.107], atol=1e-15)


# The SRS family ------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["kuka_iiwa7", "kuka_iiwa14"])
def test_every_q_is_recovered_from_its_own_sew_angle(name):
    robot = geoik.robot(name)
    rng = np.random.default_rng(7 if name == "kuka_iiwa7" else 14)
    for sew, n in (("stereographic", 1000), ("conventional", 1000)):
        q = sample_q(robot, n, rng)
        R, p = robot.fk(q)
        sol = robot.ik(R, p, psi=robot.sew_angle(q, sew=sew), sew=sew)
        assert sol.q.shape == (n, 8, 7) and not sol.is_ls.any()
        e_p, e_R = pose_errors(robot, sol.q, R, p)
        assert e_p.max() < 1e-12 and e_R.max() < 1e-12
        # Joints: 1e-12 rad; where q2, q4 or q6 is near 0 (the shoulder, elbow and wrist
        # singularities) the joints of a pose are conditioned by 1/sin of it, so rounding of
        # the pose (1e-16 m and rad, carried through a few rotations) may grow by that: over
        # 10^5 q per arm and kind, gap * min|sin| stayed below 3.5e-14 (two joints near 0).
        s = np.abs(np.sin(q[:, [1, 3, 5]])).min(-1)
        gap = joint_gap(sol.q, q).min(-1)
        assert (gap <= 1e-12 + 5e-14 / s).all(), (gap.max(), s[gap.argmax()])
        assert np.mean(gap <= 1e-12) > 0.99


def test_the_solutions_agree_with_the_numpy_reference():
    rng = np.random.default_rng(11)
    for name in SRS_ARMS:
        robot = geoik.robot(name)
        k = robot.kin
        for sew in ("stereographic", "conventional"):
            q = sample_q(robot, 25, rng)
            R, p = robot.fk(q)
            psi = rng.uniform(-np.pi, np.pi, 25)
            sol = robot.ik(R, p, psi=psi, sew=sew)
            for i in range(25):
                Q_ref, ls_ref = ref.srs_ik(k.H, k.P, k.R_6T, R[i], p[i], psi[i], sew, R_REF[sew])
                D = np.abs(wrapped(Q_ref[:, None] - sol.q[i][None])).max(-1)
                # the same 8 solutions (the two solvers order the roots differently)
                assert D.min(0).max() < 1e-10 and D.min(1).max() < 1e-10, (name, sew, i)
                assert not ls_ref.any() and not sol.is_ls[i].any()
            for qi in q[:10]:
                assert abs(wrapped(ref.sew_angle(k.H, k.P, qi, sew, R_REF[sew]) -
                                   robot.sew_angle(qi, sew=sew))) < 1e-12


def test_the_sew_angle_of_every_solution_is_psi():
    rng = np.random.default_rng(12)
    for name in SRS_ARMS:
        robot = geoik.robot(name)
        for sew in ("stereographic", "conventional"):
            q = sample_q(robot, 200, rng)
            R, p = robot.fk(q)
            psi = rng.uniform(-np.pi, np.pi, 200)
            sol = robot.ik(R, p, psi=psi, sew=sew)
            got = robot.sew_angle(sol.q, sew=sew)
            assert got.shape == (200, 8)
            assert np.abs(wrapped(got - psi[:, None])).max() < 1e-10
            e_p, e_R = pose_errors(robot, sol.q, R, p)
            assert e_p.max() < 1e-12 and e_R.max() < 1e-12


def test_one_pose_alone_and_in_a_stack_give_the_same_bits():
    robot = geoik.robot("kuka_iiwa14")
    q = sample_q(robot, 13, np.random.default_rng(13))
    R, p = robot.fk(q)
    psi = np.linspace(-3, 3, 13)
    stack = robot.ik(R, p, psi=psi)
    for i in range(13):
        one = robot.ik(R[i], p[i], psi=psi[i])
        np.testing.assert_array_equal(one.q, stack.q[i])
        np.testing.assert_array_equal(one.is_ls, stack.is_ls[i])
        np.testing.assert_array_equal(robot.ik(R[i], p[i], psi=psi[i], branch=5).q, one.q[5])
    T = np.tile(np.eye(4), (13, 1, 1))
    T[:, :3, :3], T[:, :3, 3] = R, p
    np.testing.assert_array_equal(robot.ik(T, psi=psi).q, stack.q)
    # A (3, 4, ...) stack with one psi per pose, and on_invalid="nan" on a bad pose.
    grid = robot.ik(R[:12].reshape(3, 4, 3, 3), p[:12].reshape(3, 4, 3), psi=psi[:12].reshape(3, 4))
    assert grid.q.shape == (3, 4, 8, 7)
    np.testing.assert_array_equal(grid.q.reshape(12, 8, 7), stack.q[:12])
    Rb = R.copy()
    Rb[2, 0, 0] = np.nan
    bad = robot.ik(Rb, p, psi=psi, on_invalid="nan")
    assert np.isnan(bad.q[2]).all() and bad.is_ls[2].all() and not bad.valid[2]
    np.testing.assert_array_equal(np.delete(bad.q, 2, 0), np.delete(stack.q, 2, 0))


def test_the_singular_cases():
    robot = geoik.robot("kuka_iiwa14")
    k = robot.kin
    S = np.array([0.0, 0.0, 0.36])
    rng = np.random.default_rng(14)
    # The elbow straight (q4 = 0): W at full reach, the two elbow roots meet, the SEW angle
    # is the elbow axis's (n x e); q comes back (to the square root of rounding: a fold).
    for _ in range(5):
        q = sample_q(robot, 1, rng)[0]
        q[3] = 0.0
        R, p = robot.fk(q)
        psi = robot.sew_angle(q)
        assert abs(wrapped(psi - ref.sew_angle(k.H, k.P, q))) < 1e-12
        sol = robot.ik(R, p, psi=psi)
        e_p, e_R = pose_errors(robot, sol.q, R, p)
        exact = ~sol.is_ls
        assert e_p.max() < 1e-9 and e_R.max() < 1e-9  # least-squares rows too: at full reach
        # a fold: q4 moves as the square root of the pose's rounding (4e-8 rad seen), the
        # other joints by that times the arm's leverage (7e-7 rad seen with q2 = 0.03)
        assert joint_gap(sol.q, q).min() < 1e-5
        assert np.abs(wrapped(robot.sew_angle(sol.q[exact]) - psi)).max() < 1e-7
    # The stereographic pole (W straight below S, e = -t) and the conventional line (W
    # straight above S, e = r): the reference falls back to a fixed direction, every psi
    # still gives exact solutions, and sew_angle inverts ik there too.
    for sew, sign in (("stereographic", -1.0), ("conventional", 1.0), ("conventional", -1.0)):
        for _ in range(3):
            R = geoik.rot(np.array([0.0, 1.0, 0.0]), rng.uniform(-3, 3)) @ \
                geoik.rot(np.array([0.0, 0.0, 1.0]), rng.uniform(-3, 3))
            W = S + sign * rng.uniform(0.2, 0.8) * np.array([0.0, 0.0, 1.0])
            p = W + R @ np.array([0.0, 0.0, 0.126])
            for psi in (-2.0, 0.0, 1.0, 3.0):
                sol = robot.ik(R, p, psi=psi, sew=sew)
                assert not sol.is_ls.any()
                e_p, e_R = pose_errors(robot, sol.q, R, p)
                assert e_p.max() < 1e-12 and e_R.max() < 1e-12
                assert np.abs(wrapped(robot.sew_angle(sol.q, sew=sew) - psi)).max() < 1e-12
    # Shoulder and wrist singular (q2 = 0, q6 = 0): only q1 + q3 and q5 + q7 are fixed; the
    # pose is reached exactly and the SEW angle returns.
    for j in (1, 5):
        q = sample_q(robot, 1, rng)[0]
        q[j] = 0.0
        R, p = robot.fk(q)
        sol = robot.ik(R, p, psi=robot.sew_angle(q))
        e_p, e_R = pose_errors(robot, sol.q, R, p)
        assert e_p.max() < 1e-12 and e_R.max() < 1e-12
        ok = joint_gap(sol.q, q).argmin()
        free = (0, 2) if j == 1 else (4, 6)
        assert abs(wrapped(sol.q[ok, free[0]] + sol.q[ok, free[1]] - q[free[0]] - q[free[1]])) < 1e-12


def test_beyond_reach_the_arm_points_at_the_wrist_centre():
    robot = geoik.robot("kuka_iiwa14")
    S = np.array([0.0, 0.0, 0.36])
    rng = np.random.default_rng(15)
    for _ in range(5):
        e = rng.normal(size=3)
        e /= np.linalg.norm(e)
        R = geoik.rot(e, 0.7)
        W = S + rng.uniform(0.9, 3.0) * e  # the reach is 0.42 + 0.4 = 0.82
        p = W + R @ np.array([0.0, 0.0, 0.126])
        sol = robot.ik(R, p, psi=0.4)
        assert sol.is_ls.all() and np.isfinite(sol.q).all()
        # Least squares: the wrist centre as near W as the arm reaches, S + 0.82 e, with the
        # orientation exact (the wrist solves it about the reached centre).
        Rq, pq = robot.fk(sol.q)
        W_q = pq - Rq @ np.array([0.0, 0.0, 0.126])
        assert np.abs(W_q - (S + 0.82 * e)).max() < 1e-12
        assert rot_angle(Rq, R[None]).max() < 1e-12


# ik_closest, ik_all --------------------------------------------------------------------------

def test_ik_closest_is_nearest_against_a_dense_sweep_of_psi():
    robot = geoik.robot("kuka_iiwa14")
    rng = np.random.default_rng(16)
    q = sample_q(robot, 8, rng)
    R, p = robot.fk(q)
    seed = np.clip(q + rng.normal(scale=0.4, size=q.shape), robot.limits[:, 0], robot.limits[:, 1])
    best = robot.ik_closest(R, p, q_seed=seed)
    psis = np.linspace(-np.pi, np.pi, 20001)
    for i in range(8):
        sweep = robot.ik(np.broadcast_to(R[i], (len(psis), 3, 3)),
                         np.broadcast_to(p[i], (len(psis), 3)), psi=psis)
        _, d = lim.nearest_distance(sweep.q, seed[i], robot.limits)
        d = np.where(sweep.is_ls | np.isnan(d), np.inf, d)
        assert best.distance[i] <= d.min() + 1e-12, (i, best.distance[i], d.min())
        assert best.distance[i] >= d.min() - 1e-3  # the sweep's spacing bounds the gain
        # within the limits to the 2pi.1e-12 rad margin limits.shift_range allows
        assert np.all((best.q[i] >= robot.limits[:, 0] - 1e-11) & (best.q[i] <= robot.limits[:, 1] + 1e-11))
        assert not best.is_ls[i]
        np.testing.assert_allclose(np.linalg.norm(best.q[i] - seed[i]), best.distance[i], atol=1e-12)
        e_p, e_R = pose_errors(robot, best.q[i][None], R[i], p[i])
        assert e_p.max() < 1e-12 and e_R.max() < 1e-12
        assert abs(wrapped(robot.sew_angle(best.q[i]) - best.psi[i])) < 1e-9
    # The seed itself, when it reaches the pose, is found.
    own = robot.ik_closest(R[0], p[0], q_seed=q[0])
    assert own.distance < 1e-9 and np.abs(own.q - q[0]).max() < 1e-9


def test_ik_all_samples_the_self_motion():
    robot = geoik.robot("kuka_iiwa14")
    q = sample_q(robot, 1, np.random.default_rng(17))[0]
    R, p = robot.fk(q)
    fam = robot.ik_all(R, p, n=24)
    assert len(fam.q) > 0 and not fam.is_ls.any()
    assert lim.within(fam.q, robot.limits).all()
    e_p, e_R = pose_errors(robot, fam.q[None], R, p)
    assert e_p.max() < 1e-12 and e_R.max() < 1e-12
    assert np.abs(wrapped(robot.sew_angle(fam.q) - fam.psi)).max() < 1e-10
    assert set(np.round(fam.psi, 12)) <= set(np.round(np.linspace(-np.pi, np.pi, 24, endpoint=False), 12))


def _ik_all_in_numpy(robot, R, p, n, least_squares, joint):
    """ik_all from its definition, in NumPy: every row of the n-value sweep (psi on an SRS
    arm, else the held joint), the kept ones shifted by geoik.limits.nearest."""
    values = np.linspace(-np.pi, np.pi, n, endpoint=False)
    if joint is None:
        Q, ls = robot._srs().ik(np.repeat(R[None], n, 0), np.repeat(p[None], n, 0), values)
    else:
        Q, ls = robot._locked_stack(R, p, joint, values)
    M = Q.shape[1]
    Q, ls = Q.reshape(-1, 7), ls.reshape(-1)
    keep = np.isfinite(Q).all(-1) & (least_squares | ~ls)
    shifted, ok = lim.nearest(Q[keep], lim._wrap(Q[keep]), robot.limits)
    sel = np.flatnonzero(keep)[ok]
    return shifted[ok], ls[sel], np.tile(np.arange(M), n)[sel], np.repeat(values, M)[sel]


@pytest.mark.parametrize("name,least_squares", [
    ("kuka_iiwa14", False), ("kuka_iiwa14", True), ("franka_panda", False),
    ("ufactory_xarm7", False)])
def test_ik_all_is_its_numpy_definition(name, least_squares):
    """ik_all's compiled assembly (bindings/family_rows.hpp) against the same sweep's rows
    shifted in NumPy: the same rows, branches and values, on poses within reach and beyond
    it (where the SRS rows are least-squares); every exact row reproduces the pose."""
    robot = geoik.robot(name)
    q = sample_q(robot, 3, np.random.default_rng(41))
    R, p = robot.fk(q)
    R, p = np.concatenate([R, R[:1]]), np.concatenate([p, p[:1] + [0.0, 0.0, 3 * robot.size]])
    joint = None if robot.family is not None else robot.end_lock.joint
    # The SRS rows are the same solver call's: the same bits. The search arms' held poses are
    # formed in C++ (EndLock::pose6) and in NumPy (sew_search.EndLock.solve): rounding apart.
    # The xArm 7's rows are polished, in C++ on the 7R arm (to 1e-16 m here), in NumPy on the
    # held 6R arm (1e-13 m): 4e-10 rad apart where a joint is conditioned by 1/sin q6.
    tol = {"kuka_iiwa14": 0.0, "franka_panda": 1e-12, "ufactory_xarm7": 1e-9}[name]
    for i in range(len(R)):
        fam = robot.ik_all(R[i], p[i], n=40, least_squares=least_squares)
        q_ref, ls_ref, b_ref, v_ref = _ik_all_in_numpy(robot, R[i], p[i], 40, least_squares, joint)
        assert fam.branch.tolist() == b_ref.tolist() and fam.psi.tolist() == v_ref.tolist(), i
        assert fam.is_ls.tolist() == ls_ref.tolist(), i
        assert np.abs(fam.q - q_ref).max(initial=0.0) <= tol, i
        e_p, e_R = pose_errors(robot, fam.q[None, ~fam.is_ls], R[i], p[i])
        assert e_p.max(initial=0.0) < 1e-12 * robot.size and e_R.max(initial=0.0) < 1e-12, i
    # the last pose is beyond reach: no exact row (on the SRS arm, least-squares rows)
    assert fam.is_ls.all() and (len(fam.q) > 0) == least_squares


@pytest.mark.parametrize("name", ["kuka_iiwa14", "franka_panda"])
def test_ik_all_fast_call_is_the_checked_call(name):
    """ik_all(R, p, n=...) with float64 arrays goes straight to C++; any other input goes
    through the checks first: the same bits either way, and the checks' messages for a pose
    the C++ check refuses."""
    robot = geoik.robot(name)
    q = sample_q(robot, 1, np.random.default_rng(43))[0]
    R, p = robot.fk(q)
    fast = robot.ik_all(R, p, n=24)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    for other in (robot.ik_all(R.tolist(), p.tolist(), n=24), robot.ik_all(T, n=24),
                  robot.ik_all(np.asfortranarray(R), p, n=np.int64(24))):
        for a, b in zip(fast, other):
            assert a.dtype == b.dtype and a.tobytes() == b.tobytes()
    with pytest.raises(ValueError, match="rotation"):
        robot.ik_all(2 * R, p, n=24)
    with pytest.raises(ValueError, match="finite|NaN"):
        robot.ik_all(R, np.array([np.nan, 0.0, 0.0]), n=24)
    with pytest.raises(ValueError, match="`n` must be a positive integer"):
        robot.ik_all(R, p, n=-3)


# Locked joints ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name,joint,family,near", [
    ("franka_panda", 6, "spherical_two_intersecting", False),  # reversed: a spherical shoulder
    ("franka_panda", 4, "spherical", False),
    ("kuka_iiwa14", 2, "spherical_two_intersecting", False),
    ("kuka_iiwa14", 6, "spherical_two_intersecting", False),
    # near (their pi/2 written 1.5708): the near-family path, refined to 1e-12 of the size
    ("kinova_gen3", 0, "spherical_two_intersecting", True),
    ("ufactory_xarm7", 6, "spherical_two_intersecting", True),
    # q7 held leaves the Gen3 a 6R arm 1.4% of its size off spherical_two_intersecting: past
    # LOCK_NEAR_GAP, so the general 6R method (the near path left 1 of these 6 poses with
    # every branch flagged)
    ("kinova_gen3", 6, "general_6r", False)])
def test_a_locked_joint_is_solved_by_a_6r_family(name, joint, family, near):
    robot = geoik.robot(name)
    rng = np.random.default_rng(18 + joint)
    q = sample_q(robot, 6, rng)
    R, p = robot.fk(q)
    tol = 1e-12 * robot.size if near or family == "general_6r" else 1e-12
    found = 0
    for i in range(6):
        sol = robot.ik(R[i], p[i], locked={joint: q[i, joint]})
        assert robot._lock(joint, q[i, joint]).family.name == family
        assert robot._lock(joint, q[i, joint]).robot.exact == (not near)
        assert sol.q.shape[1] == 7 and np.all(sol.q[:, joint] == q[i, joint])
        exact = ~sol.is_ls
        if exact.any():
            e_p, e_R = pose_errors(robot, sol.q[exact], R[i], p[i])
            assert e_p.max() < tol and e_R.max() < 1e-12
            found += joint_gap(sol.q[exact], q[i]).min() < 1e-9
    # Every generating q comes back, but on the near path one pose of these 6 can be left
    # with every branch flagged (the xArm 7's, seed 24: its refinement did not converge)
    assert found >= (5 if near else 6)


def test_a_locked_arm_far_from_its_family_is_solved_by_the_general_method():
    """The Rizon 4 with q4 held is off the spherical family by 4.2% of its size, past
    near_gap and LOCK_NEAR_GAP: the near path (nominal branches refined on the arm) recovered
    88.5% of generating q there; the general 6R method, every one."""
    robot = geoik.robot("flexiv_rizon4")
    lock = robot._lock(3, 0.3)
    assert lock.family.name == "general_6r"
    kin = lock.robot.kin  # from the base: no family; from the tool: 4.2% off spherical
    fits = geoik.classify(kin).fits + geoik.classify(seven_dof_module.reversed_kinematics(kin)).fits
    nearest = min(f.gap for f in fits)
    assert geoik.families.NEAR_GAP < nearest < 0.05 and not any(f.near for f in fits)
    q = sample_q(robot, 60, np.random.default_rng(3))
    q[:, 3] = 0.3
    R, p = robot.fk(q)
    for i in range(len(q)):
        sol = robot.ik(R[i], p[i], locked={3: 0.3})
        assert joint_gap(sol.q[~sol.is_ls], q[i]).min() < 1e-9, i


@pytest.mark.parametrize("name,joint", [("kuka_iiwa14", 6), ("kuka_iiwa14", 0),
                                        ("franka_panda", 6), ("franka_panda", 0),  # 0: general 6R
                                        ("kinova_gen3", 0), ("ufactory_xarm7", 6)])  # near
def test_an_end_joint_lock_moves_the_pose_not_the_arm(name, joint):
    """An end joint held: one 6R solver for every angle, the pose moved to the arm held at 0
    (seven_dof._EndLocked). The same rows and flags as the 6R arm built for that angle
    (locked_kinematics, the per-angle path), within rounding; one pose and a stack of it
    alike within 1e-13 on an exact arm (as test_locked_one_pose_in_cpp_is_the_stack_in_numpy)."""
    robot = geoik.robot(name)
    q = sample_q(robot, 12, np.random.default_rng(51))
    R, p = robot.fk(q)
    for i in range(len(q)):
        angle = q[i, joint]
        lock = robot._lock(joint, angle)
        assert isinstance(lock, seven_dof_module._EndLocked)
        built = seven_dof_module._Locked(robot, joint, angle)  # a 6R Robot for this angle
        assert built.family.name == lock.family.name and built.reversed == lock.reversed
        Q, ls = lock.ik_one(R[i], p[i])
        Q_built, ls_built = built.ik_one(R[i], p[i])
        assert ls.tolist() == ls_built.tolist()
        rows = ~np.isnan(Q_built[:, 1])
        assert (np.isnan(Q[:, 1]) == ~rows).all()  # NaN rows alike
        assert np.abs(wrapped(Q[rows] - Q_built[rows])).max() < 1e-9
        # alone (the pose moved in C++ on an exact arm) and in a stack (in NumPy); a near
        # arm's rows are refined to 1e-12 of its pose from either, so they agree less closely
        Q_stack, ls_stack = lock.ik(R[i:i + 1], p[i:i + 1])
        assert ls.tolist() == ls_stack[0].tolist()
        np.testing.assert_allclose(Q, Q_stack[0], rtol=0, atol=1e-13 if lock.robot.exact else 1e-9)
        assert joint_gap(Q[~ls], q[i]).min() < 1e-9


@pytest.mark.parametrize("name,joint", [("kuka_iiwa14", 6), ("kuka_iiwa14", 2),
                                        ("franka_panda", 6), ("franka_panda", 0)])  # 0: general 6R
def test_locked_one_pose_in_cpp_is_the_stack_in_numpy(name, joint):
    """ik(R, p, locked=...) on one float64 pose runs in C++ (the pose reversed where the
    6R arm is seen from the tool, the held joint inserted); a stack in NumPy around the 6R
    solve. The same rows and flags within rounding, and the checks' messages for a pose
    the C++ check refuses."""
    robot = geoik.robot(name)
    q = sample_q(robot, 8, np.random.default_rng(47))
    q[:, joint] = 0.4
    R, p = robot.fk(q)
    lock = {joint: 0.4}
    stack = robot.ik(R, p, locked=lock)
    for i in range(len(q)):
        one = robot.ik(R[i], p[i], locked=lock)
        assert one.is_ls.tolist() == stack.is_ls[i].tolist()
        np.testing.assert_allclose(one.q, stack.q[i], rtol=0, atol=1e-13)  # NaN rows alike
        rows = ~np.isnan(one.q[:, 0])
        assert (one.q[rows, joint] == 0.4).all()
        assert joint_gap(one.q[~one.is_ls], q[i]).min() < 1e-10  # the generating q
    with pytest.raises(ValueError, match="rotation"):
        robot.ik(2 * R[0], p[0], locked=lock)


@pytest.mark.parametrize("name", ["franka_panda", "ufactory_xarm7"])
def test_ik_closest_of_a_non_srs_arm_searches_a_locked_joint(name):
    """Seeded at the generating q, the answer is that q (the xArm 7's held arm is near its
    family: every row the search takes is polished on the arm), its pose exact; psi its SEW
    angle."""
    robot = geoik.robot(name)
    q = sample_q(robot, 1, np.random.default_rng(19))[0]
    R, p = robot.fk(q)
    c = robot.ik_closest(R, p, q_seed=q)
    assert c.locked_joint == 6 and abs(c.psi - robot.sew_angle(c.q)) == 0
    assert c.distance < 1e-9 and np.abs(c.q - q).max() < 1e-9
    R_c, p_c = robot.fk(c.q)
    assert np.abs(p_c - p).max() < 1e-12 * robot.size and np.abs(R_c - R).max() < 1e-12


@pytest.mark.parametrize("name,found", [("kuka_iiwa14", 100), ("rokae_xmate_pro7", 100),
                                        ("franka_panda", 100), ("franka_fr3", 100),
                                        ("ufactory_xarm7", 99)])
def test_ik_closest_seeded_on_the_self_motion_returns_the_seed(name, found):
    """A seed that reaches the pose (the joints the arm is at) is its own nearest solution:
    returned on 100 random q, exact. Before closest tried the seed's own psi (SRS) or q7, of
    300 q seeded at themselves the iiwa 14 missed 4, the Panda 12 (the seed's branch out of
    the limits or past a fold at the samples either side; answers up to 4.9 rad away). The
    xArm 7 misses 1 of 300 (rng 8): there the nominal held arm's row at the seed's q7 is
    least-squares, 8e-3 rad from the arm's own, beside a fold."""
    robot = geoik.robot(name)
    q = sample_q(robot, 100, np.random.default_rng(35))
    R, p = robot.fk(q)
    c = robot.ik_closest(R, p, q_seed=q)
    back = joint_gap(c.q[:, None], q)[:, 0] < 1e-9
    assert back.sum() >= found, np.flatnonzero(~back)
    assert (c.distance[back] < 1e-9).all() and not c.is_ls.any()
    e_p, e_R = pose_errors(robot, c.q[:, None], R, p)
    assert e_p.max() <= 1e-12 * robot.size and e_R.max() <= 1e-12


def test_a_locked_arm_no_family_solves_is_a_general_6r():
    """Panda with joint 0 held: no family fits the other six from the base or the tool, so
    the general 6R method solves them: 16 rows, the generating q among them, every exact
    row reproducing the pose with q[0] held; held elsewhere, every exact row still does."""
    robot = geoik.robot("franka_panda")
    q = np.full(7, 0.3) - np.array([0, 0, 0, 2, 0, -1.5, 0])
    R, p = robot.fk(q)
    for angle in (0.3, 0.1):
        sol = robot.ik(R, p, locked={0: angle})
        assert sol.q.shape == (16, 7)
        exact = sol.q[~sol.is_ls]
        assert len(exact) and np.all(exact[:, 0] == angle)
        R_s, p_s = robot.fk(exact)
        assert np.abs(p_s - p).max() < 1e-12 * robot.size and np.abs(R_s - R).max() < 1e-12
        if angle == 0.3:
            assert np.abs(wrapped(exact - q)).max(-1).min() < 1e-9


# psi by a search over an end joint (sew_search.hpp) --------------------------------------------

SEARCH_ARMS = ["franka_panda", "franka_fr3", "ufactory_xarm7"]  # the xArm 7: near, polished


@pytest.mark.parametrize("name", SEARCH_ARMS)
def test_psi_search_recovers_each_q_from_its_own_sew_angle(name):
    """300 q within the limits, each solved from its own psi: the generating q among the
    rows for at least 99% (measured: 99.7% on the Panda, 100% on the FR3 and xArm 7; what
    the search can miss: docs/seven_dof.md), and every row flagged exact reproduces the pose
    and psi."""
    robot = geoik.robot(name)
    assert robot.psi_method == "search" and robot.end_lock.joint == 6
    q = sample_q(robot, 300, np.random.default_rng(31))
    R, p = robot.fk(q)
    psi = robot.sew_angle(q)
    sol = robot.ik(R, p, psi=psi)
    assert sol.q.shape == (300, 16, 7)
    exact = ~sol.is_ls
    assert np.all(np.isnan(sol.q[~exact])) and np.all(np.isfinite(sol.q[exact]))
    gap = np.where(exact, joint_gap(sol.q, q), np.inf).min(1)
    assert np.mean(gap < 1e-9) >= 0.99
    e_p, e_R = pose_errors(robot, np.where(exact[..., None], sol.q, 0.0), R, p)
    assert e_p[exact].max() < 1e-12 * robot.size and e_R[exact].max() < 1e-12
    e_psi = wrapped(robot.sew_angle(sol.q[exact]) - np.repeat(psi, 16)[exact.ravel()])
    # measured 1.3e-12 at most (psi is ill-conditioned where E nears the line SW)
    assert np.abs(e_psi).max() < 1e-11
    # rows sorted by the held joint's angle, none twice (the search merges within 1e-7 rad)
    held = np.where(exact, sol.q[..., 6], np.inf)
    assert np.all((held[:, 1:] >= held[:, :-1])[exact[:, 1:]])
    i, j = np.triu_indices(16, 1)
    both = exact[:, i] & exact[:, j]
    assert np.abs(wrapped(sol.q[:, i] - sol.q[:, j])).max(-1)[both].min() > 1e-7


def test_psi_search_counts_agree_with_a_dense_sampling():
    """The number of solutions for psi against an independent count: e(theta) =
    wrap(psi(theta) - psi) along every branch of the held arm at 40000 values of q7, its
    sign changes (not the jumps through pi) counted, poses whose e comes within 1e-4 of a
    tangent without crossing left out."""
    robot = geoik.robot("franka_panda")
    lock = robot.end_lock
    q = sample_q(robot, 12, np.random.default_rng(32))
    R, p = robot.fk(q)
    psi = robot.sew_angle(q)
    sol = robot.ik(R, p, psi=psi)
    theta = np.linspace(-np.pi, np.pi, 40000, endpoint=False)
    compared = 0
    for i in range(len(q)):
        K = len(theta)
        Q, ok = lock.solve(np.broadcast_to(R[i], (K, 3, 3)), np.broadcast_to(p[i], (K, 3)), theta)
        e = np.full(ok.shape, np.nan)
        e[ok] = wrapped(robot.sew_angle(Q[ok]) - psi[i])
        e0, e1 = e, np.roll(e, -1, axis=0)
        both = np.isfinite(e0) & np.isfinite(e1)
        with np.errstate(invalid="ignore"):
            crossings = both & (e0 * e1 <= 0) & (np.abs(e0 - e1) < np.pi)
            # a local minimum of |e| under 1e-4 without a crossing: too close to call
            e_n, e_p = np.roll(e, -1, 0), np.roll(e, 1, 0)
            touch = (np.abs(e) < 1e-4) & (np.abs(e) <= np.abs(e_n)) & (np.abs(e) <= np.abs(e_p)) & \
                ~crossings & ~np.roll(crossings, 1, 0)
        if touch.any():
            continue
        compared += 1
        assert (~sol.is_ls[i]).sum() == crossings.sum(), i
    assert compared >= 10


@pytest.mark.parametrize("name,poses,values", [("franka_panda", 6, 20001),
                                               ("ufactory_xarm7", 3, 5001)])
def test_ik_closest_of_a_search_arm_is_nearest_against_a_dense_sweep_of_q7(name, poses, values):
    """ik_closest (sew_search.hpp's closest over q7 within its limits) against every exact
    row at `values` values of q7: never farther than the sweep's best. The xArm 7's rows,
    nominal in the search, are the arm's own (refined) in the sweep."""
    robot = geoik.robot(name)
    rng = np.random.default_rng(34)
    q = sample_q(robot, poses, rng)
    R, p = robot.fk(q)
    seed = np.clip(q + rng.normal(scale=0.4, size=q.shape), robot.limits[:, 0], robot.limits[:, 1])
    best = robot.ik_closest(R, p, q_seed=seed)
    assert best.locked_joint == 6
    lo, hi = np.clip(robot.limits[6], -np.pi, np.pi)
    values = np.linspace(lo, hi, values)
    for i in range(poses):
        Q, ok = robot.end_lock.solve(np.broadcast_to(R[i], (len(values), 3, 3)),
                                     np.broadcast_to(p[i], (len(values), 3)), values, exact=True)
        _, d = lim.nearest_distance(Q, seed[i], robot.limits)
        d = np.where(~ok | np.isnan(d), np.inf, d)
        assert best.distance[i] <= d.min() + 1e-12, (i, best.distance[i], d.min())
        assert best.distance[i] >= d.min() - 1e-3  # the sweep's spacing bounds the gain
        assert not best.is_ls[i]
        assert np.all((best.q[i] >= robot.limits[:, 0] - 1e-11) & (best.q[i] <= robot.limits[:, 1] + 1e-11))
        np.testing.assert_allclose(np.linalg.norm(best.q[i] - seed[i]), best.distance[i], atol=1e-12)
        e_p, e_R = pose_errors(robot, best.q[i][None], R[i], p[i])
        assert e_p.max() < 1e-12 and e_R.max() < 1e-12


def _window_arm(robot, q, width):
    """robot with joint 1's limits cut to what the branch through q sweeps over a window of
    `width` rad of its redundancy parameter (psi on an SRS arm, q7 on the others) centred on
    q's own: between two of ik_closest's 72 samples, none of which falls in it."""
    if robot.family is not None:
        centre = robot.sew_angle(q)
        values = centre + np.linspace(-width / 2, width / 2, 101)
        sol = robot.ik(np.broadcast_to(robot.fk(q)[0], (101, 3, 3)),
                       np.broadcast_to(robot.fk(q)[1], (101, 3)), psi=values)
        Q = sol.q
    else:
        R, p = robot.fk(q)
        values = q[6] + np.linspace(-width / 2, width / 2, 101)
        Q, _ = robot.end_lock.solve(np.broadcast_to(R, (101, 3, 3)), np.broadcast_to(p, (101, 3)), values,
                                    exact=True)
    b = np.nanargmax(-joint_gap(Q[50], q))  # the branch through q
    q1 = Q[:, b, 0]
    limits = robot.limits.copy()
    limits[0] = [q1.min(), q1.max()]
    return geoik.Robot(robot.kin, limits=limits, name=robot.name)


def _sweep_distance(robot, R, p, seed, values):
    """The nearest exact solution within the limits over a dense sweep of the redundancy
    parameter (psi on an SRS arm, q7 on the others)."""
    n = len(values)
    if robot.family is not None:
        sol = robot.ik(np.broadcast_to(R, (n, 3, 3)), np.broadcast_to(p, (n, 3)), psi=values)
        Q, ok = sol.q, ~sol.is_ls
    else:
        Q, ok = robot.end_lock.solve(np.broadcast_to(R, (n, 3, 3)), np.broadcast_to(p, (n, 3)), values,
                                     exact=True)
    _, d = lim.nearest_distance(Q, seed, robot.limits)
    return np.where(~ok | np.isnan(d), np.inf, d).min()


@pytest.mark.parametrize("name", ["kuka_iiwa14", "franka_panda"])
def test_ik_closest_finds_a_window_within_the_limits_narrower_than_its_sweep_step(name):
    """Joint 1's limits cut to a 0.01 rad window of the redundancy parameter (a tenth of
    the sweep's step): no sample of the sweep fits the limits, yet ik_closest finds the
    window (its search follows the limit violation down into it) and is as near as a sweep of
    20001 values, far from the seed's own parameter."""
    base = geoik.robot(name)
    rng = np.random.default_rng(35)
    q = sample_q(base, 4, rng)
    for i in range(4):
        robot = _window_arm(base, q[i], 0.01)
        R, p = robot.fk(q[i])
        seed = q[i] + rng.choice([-1, 1], size=7) * 0.5  # its own parameter outside the window
        seed[0] = q[i, 0]
        best = robot.ik_closest(R, p, q_seed=seed)
        lo, hi = (-np.pi, np.pi) if robot.family is not None else np.clip(robot.limits[6], -np.pi, np.pi)
        d = _sweep_distance(robot, R, p, seed, np.linspace(lo, hi, 20001))
        assert np.isfinite(d)  # the window holds solutions
        assert best.distance <= d + 1e-12, (i, best.distance, d)
        assert not best.is_ls
        assert np.all((best.q >= robot.limits[:, 0] - 1e-11) & (best.q <= robot.limits[:, 1] + 1e-11))
        e_p, e_R = pose_errors(robot, best.q[None], R, p)
        assert e_p.max() < 1e-12 and e_R.max() < 1e-12


def test_psi_search_one_pose_alone_and_in_a_stack_give_the_same_bits():
    robot = geoik.robot("franka_panda")
    q = sample_q(robot, 6, np.random.default_rng(33))
    R, p = robot.fk(q)
    psi = robot.sew_angle(q)
    stack = robot.ik(R, p, psi=psi)
    for i in range(6):
        one = robot.ik(R[i], p[i], psi=float(psi[i]))
        assert one.q.tobytes() == stack.q[i].tobytes()
        assert one.is_ls.tobytes() == stack.is_ls[i].tobytes()


def test_psi_search_beyond_reach_returns_flagged_nan_rows():
    robot = geoik.robot("franka_panda")
    R, p = robot.fk(np.full(7, 0.3))
    sol = robot.ik(R, p + np.array([2.0, 0.0, 0.0]), psi=0.0)
    assert sol.q.shape == (16, 7) and sol.is_ls.all() and np.isnan(sol.q).all()


# Bad input -------------------------------------------------------------------------------------

def test_bad_input_errors():
    six, seven, panda = geoik.robot("ur5e"), geoik.robot("kuka_iiwa14"), geoik.robot("franka_panda")
    R6, p6 = six.fk(np.full(6, 0.3))
    R, p = seven.fk(np.full(7, 0.3))
    with pytest.raises(ValueError, match="for 7-joint arms; this arm has 6 joints"):
        six.ik(R6, p6, psi=0.2)
    with pytest.raises(ValueError, match="for 7-joint arms"):
        six.ik(R6, p6, locked={0: 0.2})
    with pytest.raises(ValueError, match=r"give ik psi= \(the SEW angle, rad\) or locked"):
        seven.ik(R, p)
    with pytest.raises(ValueError, match="one of them"):
        seven.ik(R, p, psi=0.1, locked={2: 0.0})
    with pytest.raises(ValueError, match="`psi`"):
        seven.ik(R, p, psi=np.zeros(3))
    with pytest.raises(ValueError, match="psi"):
        seven.ik(R, p, psi=np.nan)
    with pytest.raises(ValueError, match="`sew` must be 'stereographic' or 'conventional'"):
        seven.ik(R, p, psi=0.0, sew="polar")
    for bad in ({7: 0.0}, {-1: 0.0}, {1.5: 0.0}, {"q3": 0.0}, {True: 0.0}):
        with pytest.raises(ValueError, match=r"a locked joint must be an int in 0..6"):
            seven.ik(R, p, locked=bad)
    with pytest.raises(ValueError, match="dict of one joint"):
        seven.ik(R, p, locked={1: 0.0, 2: 0.0})
    with pytest.raises(ValueError, match="must be finite"):
        seven.ik(R, p, locked={2: np.inf})
    rizon = geoik.robot("flexiv_rizon4")  # neither SRS nor an end joint that leaves a family
    with pytest.raises(ValueError, match=r"solved for SRS arms .* this arm is neither"):
        rizon.ik(*rizon.fk(np.full(7, 0.3)), psi=0.0)
    assert np.isfinite(rizon.sew_angle(np.zeros(7)))  # defined on every arm (sew_search.hpp's SewPoints)
    gen3 = geoik.robot("kinova_gen3")  # q7 held leaves a 6R arm 1-2 cm from its family's
    assert gen3.psi_method is None and gen3.end_lock is None
    with pytest.raises(ValueError, match="this arm is neither"):
        gen3.ik(*gen3.fk(np.full(7, 0.3)), psi=0.0)
    with pytest.raises(ValueError, match=r"Expected `q` to have shape \(7,\)"):
        panda.sew_angle(np.zeros(6))
    with pytest.raises(ValueError, match=r"Expected `q` to have shape \(7,\)"):
        seven.sew_angle(np.zeros(6))
    with pytest.raises(ValueError, match="`n` must be a positive integer"):
        seven.ik_all(R, p, n=0)
    with pytest.raises(ValueError, match=r"Expected `q_seed` to have shape \(7,\)"):
        seven.ik_closest(R, p, q_seed=np.zeros(6))
    with pytest.raises(ValueError, match="not a rotation|rotation"):
        seven.ik(2 * R, p, psi=0.0)
    with pytest.raises(ValueError, match="not defined for 7-joint arms"):
        seven.configuration(np.zeros(7))
    assert pickle.loads(pickle.dumps(seven)).ik(R, p, psi=0.3).q.tobytes() == seven.ik(R, p, psi=0.3).q.tobytes()
