"""The general 6R solver (every solution of any revolute 6R arm): the NumPy method
(geoik.general_6r, through geoik.reference.general_6r_ik) and the compiled one
(geoik.general_6r_ik), on random arms, special arms, a 16-solution arm and tangent poses.

The independent count is `multistart`: damped Newton on the exact forward kinematics from
many random starts, no elimination and no polynomial; every distinct pose solution it
reaches is a solution, so it is a lower bound that the algebraic count must contain."""

import numpy as np
import pytest

from geoik import general_6r as g
from geoik import reference as ref


def random_arm(rng, scale=1.0):
    H = rng.normal(size=(3, 6))
    H /= np.linalg.norm(H, axis=0)
    return ref.Kinematics(H, scale * rng.uniform(-1.0, 1.0, (3, 7)),
                          ref.rot(H[:, 0], rng.uniform(-3, 3)) @ ref.rot(H[:, 2], rng.uniform(-3, 3)))


def arm_size(kin):
    return np.linalg.norm(kin.P[:, 1:6], axis=0).sum()


def wrap(x):
    return (x + np.pi) % (2 * np.pi) - np.pi


def contains(Q, q, tol=1e-7):
    return len(Q) > 0 and np.min(np.max(np.abs(wrap(Q - q)), axis=1)) < tol


def rot_batch(k, th):
    K = ref.hat(k)
    s, c = np.sin(th)[:, None, None], np.cos(th)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def multistart(kin, R, p, n_seeds=600, iters=40, seed=0, distinct=1e-6):
    """Every distinct solution damped Newton reaches from n_seeds random starts."""
    size = arm_size(kin)
    H, Ps, ps = kin.H, kin.P / size, p / size
    Q = np.random.default_rng(seed).uniform(-np.pi, np.pi, (n_seeds, 6))
    lam = np.full(n_seeds, 1e-2)

    def error_and_jacobian(Q):
        Rq, o = np.broadcast_to(np.eye(3), (len(Q), 3, 3)), np.broadcast_to(Ps[:, 0], (len(Q), 3))
        W, O = np.empty((len(Q), 3, 6)), np.empty((len(Q), 3, 6))
        for i in range(6):
            W[:, :, i], O[:, :, i] = Rq @ H[:, i], o
            Rq = Rq @ rot_batch(H[:, i], Q[:, i])
            o = o + Rq @ Ps[:, i + 1]
        M = R @ np.swapaxes(Rq @ kin.R_6T, 1, 2)
        w = 0.5 * np.stack([M[:, 2, 1] - M[:, 1, 2], M[:, 0, 2] - M[:, 2, 0],
                            M[:, 1, 0] - M[:, 0, 1]], 1)
        J = np.concatenate([W, np.cross(W, o[:, :, None] - O, axis=1)], 1)
        return np.concatenate([w, ps - o], 1), J

    for _ in range(iters):
        e, J = error_and_jacobian(Q)
        JT = np.swapaxes(J, 1, 2)
        dq = np.linalg.solve(JT @ J + lam[:, None, None] * np.eye(6), JT @ e[:, :, None])[:, :, 0]
        better = (np.linalg.norm(error_and_jacobian(Q + dq)[0], axis=1)
                  < np.linalg.norm(e, axis=1))
        Q = np.where(better[:, None], Q + dq, Q)
        lam = np.where(better, lam * 0.3, lam * 10.0).clip(1e-12, 1e6)
    e, _ = error_and_jacobian(Q)
    found = []
    for q in wrap(Q[np.max(np.abs(e), axis=1) < 1e-10]):
        if not contains(np.array(found).reshape(-1, 6), q, distinct):
            found.append(q)
    return np.array(found).reshape(-1, 6)


def check_solutions(kin, R, p, Q, tol=1e-12):
    """Every solution reproduces the pose within tol of the arm's size."""
    size = arm_size(kin)
    for q in Q:
        R_q, p_q = ref.fwdkin(kin, q)
        assert np.linalg.norm(p_q - p) <= tol * size
        assert np.linalg.norm(R_q - R) <= tol * 10


def test_the_tables_are_exact():
    """Each side's 14 scalars have degree one in each angle's (cos, sin): the 3-point grids
    reproduce them everywhere, not only on the grid."""
    rng = np.random.default_rng(1)
    kin = random_arm(rng)
    arm = g.General6R(kin.H, kin.P, kin.R_6T)
    H, Ps = arm.H, arm.Ps
    q = rng.uniform(-np.pi, np.pi, 6)
    R, p = ref.fwdkin(kin, q)
    C = arm.rhs(R, p)
    for _ in range(10):
        a = rng.uniform(-np.pi, np.pi, 5)
        R3, R4, R5 = (ref.rot(H[:, i], a[i]) for i in (2, 3, 4))
        lhs = g.eq14(Ps[:, 2] + R3 @ (Ps[:, 3] + R4 @ (Ps[:, 4] + R5 @ Ps[:, 5])),
                     R3 @ R4 @ R5 @ H[:, 5])
        fit = np.einsum("eabc,a,b,c->e", arm.L, *(g._basis(a[i]) for i in (2, 3, 4)))
        assert np.max(np.abs(lhs - fit)) < 1e-14
        R_06 = R @ kin.R_6T.T
        x = p / arm.size - R_06 @ Ps[:, 6] - Ps[:, 0]
        R1t, R2t = ref.rot(H[:, 0], -a[0]), ref.rot(H[:, 1], -a[1])
        rhs = g.eq14(R2t @ (R1t @ x - Ps[:, 1]), R2t @ R1t @ R_06 @ H[:, 5])
        assert np.max(np.abs(rhs - np.einsum("eab,a,b->e", C, g._basis(a[0]),
                                             g._basis(a[1])))) < 1e-14


def test_reversed_chain_is_the_inverse():
    rng = np.random.default_rng(2)
    kin = random_arm(rng)
    kin_r = ref.Kinematics(*g.reversed_kin(kin.H, kin.P, kin.R_6T))
    q = rng.uniform(-np.pi, np.pi, 6)
    R, p = ref.fwdkin(kin, q)
    R_r, p_r = ref.fwdkin(kin_r, q[::-1])
    assert np.allclose(R_r, R.T, atol=1e-14) and np.allclose(p_r, -R.T @ p, atol=1e-14)


def test_random_arms_numpy():
    """Random axes and offsets: the generating q among the solutions, every solution
    exact, the eigenproblem's 8 roots at x3 = +-i and up to 16 real ones."""
    rng = np.random.default_rng(3)
    counts = []
    for _ in range(150):
        kin = random_arm(rng, scale=rng.choice([1e-3, 1.0, 100.0]))
        q = rng.uniform(-np.pi, np.pi, 6)
        R, p = ref.fwdkin(kin, q)
        Q, info = ref.general_6r_ik(kin, R, p)
        assert not info["degenerate"] and contains(Q, q)
        check_solutions(kin, R, p, Q)
        counts.append(len(Q))
    assert max(counts) <= 16 and all(c % 2 == 0 for c in counts)


def test_counts_agree_with_multistart():
    rng = np.random.default_rng(4)
    for _ in range(24):
        kin = random_arm(rng)
        q = rng.uniform(-np.pi, np.pi, 6)
        R, p = ref.fwdkin(kin, q)
        Q, _ = ref.general_6r_ik(kin, R, p)
        M = multistart(kin, R, p)
        assert all(contains(Q, m, 1e-6) for m in M)  # nothing multistart finds is missed
        assert len(Q) == len(M)


# An arm and pose with 16 real solutions, found by a random search over arms and poses that
# kept any change not lowering the count; its count checked by multistart (6000 starts).
H16 = np.array([[-0.2159, 0.4459, -0.0159, 0.5545, -0.8988, -0.4632],
                [0.7439, -0.5257, -0.2922, 0.4044, -0.3618, 0.8358],
                [-0.6324, -0.7244, 0.9562, 0.7273, 0.2476, -0.2947]])
P16 = np.array([[0.2845, -0.3981, 1.4092, 0.6257, -0.6858, 0.1698, -0.1881],
                [0.6283, 0.1759, 0.3019, 0.3548, 0.6914, -0.7511, -0.2471],
                [-0.2621, -0.2657, -0.8157, 0.7428, -0.46, 0.411, -0.683]])
Q16 = np.array([2.6923, -0.562, 0.0521, 1.9664, -0.8319, 3.0835])


def sixteen():
    kin = ref.Kinematics(H16 / np.linalg.norm(H16, axis=0), P16)
    return kin, *ref.fwdkin(kin, Q16)


def test_sixteen_real_solutions():
    kin, R, p = sixteen()
    Q, info = ref.general_6r_ik(kin, R, p)
    assert len(Q) == 16 and contains(Q, Q16)
    check_solutions(kin, R, p, Q)
    M = multistart(kin, R, p, n_seeds=1500, iters=50)
    assert len(M) == 16 and all(contains(Q, m, 1e-6) for m in M)


def special_arm(rng, kind):
    kin = random_arm(rng)
    H, P = kin.H.copy(), kin.P.copy()
    i, j = int(kind[-2]) - 1, int(kind[-1]) - 1
    if kind.startswith("par"):
        H[:, j] = H[:, i]
    else:  # axes i and j meet: joint origin j on axis i
        P[:, j] = 0.3 * H[:, i]
    return ref.Kinematics(H, P, kin.R_6T)


@pytest.mark.parametrize("kind", ["par12", "par23", "par56", "int12", "int34", "int56"])
def test_arms_with_a_special_pair(kind):
    """Two parallel or intersecting axes: all solutions found, counted as multistart counts;
    a special pair (1, 2) is solved on the chain read from the tool back."""
    rng = np.random.default_rng(5)
    kin = special_arm(rng, kind)
    for k in range(12):
        q = rng.uniform(-np.pi, np.pi, 6)
        R, p = ref.fwdkin(kin, q)
        Q, info = ref.general_6r_ik(kin, R, p)
        assert not info["degenerate"] and info["reversed"] == kind.endswith("12")
        assert contains(Q, q)
        check_solutions(kin, R, p, Q)
        if k < 3:
            assert len(Q) == len(multistart(kin, R, p))


def test_families_are_flagged_degenerate():
    """A UR arm (axes 2, 3, 4 parallel, 1-2 and 5-6 meeting) makes both formulations'
    matrix pencils singular: the answer says so instead of posing as complete."""
    kin = ref.ur_kin(0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996)
    R, p = ref.fwdkin(kin, np.array([0.3, -1.0, 1.2, 0.4, 0.9, -0.2]))
    Q, info = ref.general_6r_ik(kin, R, p)
    assert info["degenerate"]
    check_solutions(kin, R, p, Q)


def singular_q(kin, rng):
    """A q where the Jacobian is singular (its determinant's sign change on a random line,
    bisected): the pose there has a double solution."""
    def det(q):
        W, O, p_T = g._space_jacobian(kin.H, kin.P, q)
        return np.linalg.det(np.vstack([W, np.cross(W.T, (p_T[:, None] - O).T).T]))

    while True:
        q0, d = rng.uniform(-np.pi, np.pi, 6), rng.normal(size=6)
        ts = np.linspace(0, 1, 41)
        dets = [det(q0 + t * d) for t in ts]
        k = next((k for k in range(40) if dets[k] * dets[k + 1] < 0), None)
        if k is None:
            continue
        a, b = ts[k], ts[k + 1]
        for _ in range(60):
            m = 0.5 * (a + b)
            a, b = (m, b) if det(q0 + a * d) * det(q0 + m * d) > 0 else (a, m)
        return q0 + a * d


def test_double_roots_at_tangent_poses_are_kept():
    rng = np.random.default_rng(6)
    for _ in range(5):
        kin = random_arm(rng)
        q = singular_q(kin, rng)
        R, p = ref.fwdkin(kin, q)
        Q, info = ref.general_6r_ik(kin, R, p)
        assert contains(Q, q, 1e-6)
        check_solutions(kin, R, p, Q, tol=1e-11)


# The compiled solver (general_6r.hpp through geoik.general_6r_ik) --------------------------

def geoik_kin(kin):
    import geoik
    return geoik.Kinematics(kin.H, kin.P, kin.R_6T)


def test_compiled_recovers_every_generating_q():
    """1000 random arms and poses (sizes from millimetres to 100 m): the generating q among
    the solutions, every solution within 1e-12 of the arm's size."""
    import geoik
    rng = np.random.default_rng(7)
    for _ in range(1000):
        kin = random_arm(rng, scale=rng.choice([1e-3, 1.0, 100.0]))
        q = rng.uniform(-np.pi, np.pi, 6)
        R, p = ref.fwdkin(kin, q)
        s = geoik.general_6r_ik(geoik_kin(kin), R, p)
        assert not s.degenerate and s.count <= 16 and contains(s.q, q)
        assert np.all(s.residual <= 1e-12)
        check_solutions(kin, R, p, s.q)


def test_compiled_matches_numpy():
    import geoik
    rng = np.random.default_rng(8)
    arms = [random_arm(rng) for _ in range(40)] + [special_arm(rng, k) for k in
                                                   ("par12", "int12", "par45", "int34")]
    for kin in arms:
        R, p = ref.fwdkin(kin, rng.uniform(-np.pi, np.pi, 6))
        Q, info = ref.general_6r_ik(kin, R, p)
        s = geoik.general_6r_ik(geoik_kin(kin), R, p)
        assert s.count == len(Q) and s.reversed == info["reversed"]
        assert all(contains(s.q, x, 1e-9) for x in Q)


def test_compiled_sixteen_and_stack():
    import geoik
    kin, R, p = sixteen()
    solver = geoik.General6RSolver(geoik_kin(kin))
    s = solver.ik(R, p)
    assert s.count == 16 and not s.degenerate and contains(s.q, Q16)
    Q, _ = ref.general_6r_ik(kin, R, p)
    assert np.allclose(s.q, Q, atol=1e-9)
    rng = np.random.default_rng(9)
    qs = rng.uniform(-np.pi, np.pi, (20, 6))
    poses = [ref.fwdkin(kin, q) for q in qs]
    st = solver.ik_stack(np.array([x[0] for x in poses]), np.array([x[1] for x in poses]))
    assert st.q.shape == (20, 16, 6)
    for k, q in enumerate(qs):
        assert contains(st.q[k, :st.count[k]], q)
        assert np.all(np.isnan(st.q[k, st.count[k]:]))


def test_compiled_solves_a_ur_arm_by_closing_the_loop_the_other_way():
    """A UR arm's pairs (1, 2) and (5, 6) both meet, so the chain as given and from the tool
    back both make the pencil singular (the NumPy reference flags it degenerate, above); the
    loop closed the other way, joints (6, 1, ..., 5), has the pose-set pair (6, 1) first and
    is not. Every solution of the UR closed form is found, and nothing else."""
    import geoik
    kin = ref.ur_kin(0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996)
    robot = geoik.Robot(geoik_kin(kin))
    solver = geoik.General6RSolver(geoik_kin(kin))
    for q in np.random.default_rng(13).uniform(-np.pi, np.pi, (100, 6)):
        R, p = ref.fwdkin(kin, q)
        s = solver.ik(R, p)
        closed = robot.ik(R, p)
        ur = closed.q[~closed.is_ls]
        distinct = [x for i, x in enumerate(ur) if not contains(ur[:i], x, 1e-7)]
        assert not s.degenerate and s.formulation == "loop"
        assert s.count == len(distinct) and all(contains(s.q, x, 1e-9) for x in distinct)
        check_solutions(kin, R, p, s.q)


@pytest.mark.parametrize("name", ["kuka_kr6_r900", "abb_irb120", "kinova_j2s6s300"])
def test_compiled_solves_spherical_wrists_whole(name):
    """A spherical wrist's flip keeps q1, q2 and q3, so every x3 the eigenproblem finds is
    shared by two solutions that share x4 as well: both come from Sigma(x3)'s two-dimensional
    null space, as its members that are monomial tables. The count against the spherical
    closed form (an independent method), every solution of it found."""
    import geoik
    robot = geoik.robot(name)
    solver = geoik.General6RSolver(robot.kin)
    for q in np.random.default_rng(15).uniform(-np.pi, np.pi, (60, 6)):
        R, p = robot.fk(q)
        s = solver.ik(R, p)
        closed = robot.ik(R, p)
        exact = closed.q[~closed.is_ls]
        distinct = [x for i, x in enumerate(exact) if not contains(exact[:i], x, 1e-7)]
        assert s.count == len(distinct) and contains(s.q, q, 1e-9)
        assert all(contains(s.q, x, 1e-9) for x in distinct)
        check_solutions(ref.Kinematics(robot.kin.H, robot.kin.P, robot.kin.R_6T), R, p, s.q)


def test_compiled_solves_the_crx_whose_pairs_meet_at_both_ends():
    """The FANUC CRX-10iA (axes 1-2, 4-5 and 5-6 meet, 2-3 parallel): no family, both plain
    formulations singular; the loop formulation finds every generating q, and as many
    solutions as multistart Newton finds (2000 starts)."""
    import geoik
    kin = geoik.robot("fanuc_crx10ia").kin
    ref_kin = ref.Kinematics(kin.H, kin.P, kin.R_6T)
    solver = geoik.General6RSolver(kin)
    rng = np.random.default_rng(14)
    for k, q in enumerate(rng.uniform(-np.pi, np.pi, (60, 6))):
        R, p = geoik.fwdkin(kin, q)
        s = solver.ik(R, p)
        assert not s.degenerate and contains(s.q, q, 1e-9)
        check_solutions(ref_kin, R, p, s.q)
        if k < 3:
            assert s.count == len(multistart(ref_kin, R, p, n_seeds=2000))


# FANUC CRX-10iA poses on which a C++ sweep of 10^5 uniform q once lost the generating q or
# one solution of a close pair (docs/general_6r.md, "Close and shared roots"), with the
# count of an independent method: plain Newton (least-squares steps, 80 of them) from 1500
# to 3000 random starts, distinct at 1e-7 rad.
CRX_HARD_POSES = [
    # next to a fold: J's smallest singular value 6e-8, a second solution 2e-3 rad away
    ((-1.4785512947757737, 1.3983081783665001, -1.5704290241164873, -0.25406025636354224,
      -1.3952076436757541, -0.50195507022442321), 12),
    # four pairs of solutions whose q2 (the loop formulation's x3) differ by 2e-7 to 2e-6
    ((-0.0040571763053220437, -0.39274928688806882, -2.598959252248433,
      0.20851981435639269, 1.4384013977946788, -0.44407816076733186), 8),
    # Sigma(x3) has three small pivots at every root, close pairs turn complex
    ((-1.1195319376962383, 2.2260028837875749, -1.1169673160114169, -1.6761830421318276,
      2.9256333606982734, 1.6961820944248127), 8),
    # a fold's pair 2e-5 apart, J's smallest singular value 8e-7: one solution, not two
    # refined points 1e-7 apart
    ((-1.5119978051707887, -1.4536054170594241, -1.2172519848662302, 2.5426360395250911,
      1.3426029411728051, 0.43964799097615093), 12),
]


@pytest.mark.parametrize("q, count", CRX_HARD_POSES)
def test_compiled_crx_close_roots_and_folds(q, count):
    import geoik
    kin = geoik.robot("fanuc_crx10ia").kin
    q = np.array(q)
    R, p = geoik.fwdkin(kin, q)
    s = geoik.General6RSolver(kin).ik(R, p)
    assert s.count == count and contains(s.q, q, 1e-9)
    check_solutions(ref.Kinematics(kin.H, kin.P, kin.R_6T), R, p, s.q)


def test_compiled_least_squares_beyond_reach():
    """A pose past the reach has no solution: one least-squares row whose residual is its
    own pose error, no worse than the best that Levenberg-Marquardt reaches from 200 random
    starts; within reach again, solutions."""
    import geoik
    from geoik.metrics import rotation_angle
    robot = geoik.robot("fanuc_crx10ia")
    solver = geoik.General6RSolver(robot.kin)
    R, p = robot.fk(np.array([0.3, 0.2, -0.4, 0.5, 0.6, 0.1]))
    far = 1.3 * p / np.linalg.norm(p) * robot.size
    error = lambda q: np.maximum(np.linalg.norm(robot.fk(q)[1] - far, axis=-1) / robot.size,
                                 rotation_angle(robot.fk(q)[0], R))
    s = solver.ik(R, far)
    assert s.least_squares and s.count == 0 and len(s.q) == 1 and s.residual[0] > 1e-2
    assert np.isclose(error(s.q[0]), s.residual[0], rtol=1e-9)
    starts = np.random.default_rng(15).uniform(-np.pi, np.pi, (200, 6))
    q_lm, _ = robot.refine_from(np.broadcast_to(R, (200, 3, 3)), np.broadcast_to(far, (200, 3)),
                                starts)
    assert s.residual[0] <= 1.001 * error(q_lm).min()
    sol = robot.ik(R, far)  # Robot's row: the same answer, flagged
    assert sol.is_ls.all() and np.allclose(sol.q[0], s.q[0]) and np.isnan(sol.q[1:]).all()
    assert not solver.ik(R, p).least_squares


def test_compiled_bad_input():
    import geoik
    kin = geoik_kin(random_arm(np.random.default_rng(10)))
    with pytest.raises(TypeError, match="kin"):
        geoik.general_6r_ik(kin.H, np.eye(3), np.zeros(3))
    with pytest.raises(ValueError, match="`p`"):
        geoik.general_6r_ik(kin, np.eye(3), np.zeros(4))
    with pytest.raises(ValueError, match="R is not a rotation"):
        geoik.general_6r_ik(kin, 2 * np.eye(3), np.zeros(3))
    with pytest.raises(ValueError, match="`p`"):
        geoik.general_6r_ik(kin, np.eye(3), [0.0, np.nan, 0.0])


def test_near_family_arm_is_solved_whole():
    """The AUBO i5's URDF is 1e-5 rad off the UR family: the plain formulations are
    ill-conditioned there (cond 1e8 and up) and lose roots; the loop formulation is not
    (cond ~1e2) and finds every generating q, each solution exact."""
    import os
    import geoik
    from geoik.urdf import load_chain
    c = load_chain(os.path.join(os.path.dirname(geoik.__file__), "data", "urdf", "aubo_i5.urdf"))
    kin = geoik.Kinematics(c.H, c.P, c.R_nT)
    solver = geoik.General6RSolver(kin)
    for q in np.random.default_rng(12).uniform(-np.pi, np.pi, (100, 6)):
        R, p = geoik.fwdkin(kin, q)
        s = solver.ik(R, p)
        assert not s.degenerate and s.cond < 1e7 and np.all(s.residual <= 1e-12)
        assert contains(s.q, q, 1e-9)
