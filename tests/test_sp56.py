"""Subproblems 5 and 6: the compiled core against the NumPy reference, exact instances built
from known angles, least-squares optimality against dense grids, root counts from an
independent elimination, and the ill-posed and bad-input errors."""

import numpy as np
import pytest

from geoik import reference as ref
from geoik.subproblems import sp5, sp6
from helpers import random_unit

GRID = 2 * np.pi * np.arange(360) / 360  # 1 degree, for global optimality


def wrapped(x):
    return (x + np.pi) % (2 * np.pi) - np.pi


def rot_stack(k, thetas):
    """R(k, theta) for many theta: (M, 3, 3)."""
    c, s = np.cos(thetas)[:, None, None], np.sin(thetas)[:, None, None]
    return c * np.eye(3) + s * ref.hat(k) + (1 - c) * np.outer(k, k)


def random_sp6(rng):
    H, P = rng.normal(size=(3, 4)), rng.normal(size=(3, 4))
    K = rng.normal(size=(3, 4))
    return H, K / np.linalg.norm(K, axis=0), P


def sp6_lhs(H, K, P, t1, t2):
    """The two left-hand sides at one (t1, t2)."""
    term = lambda i, t: H[:, i] @ ref.rot(K[:, i], t) @ P[:, i]
    return np.array([term(0, t1) + term(1, t2), term(2, t1) + term(3, t2)])


def sp6_scale(H, P):
    n = np.linalg.norm(H, axis=0) * np.linalg.norm(P, axis=0)
    return n[0] + n[1] + n[2] + n[3]


def sp5_gap(args, t1, t2, t3):
    p0, p1, p2, p3, k1, k2, k3 = args
    return np.linalg.norm(p0 + ref.rot(k1, t1) @ p1 - ref.rot(k2, t2) @ (p2 + ref.rot(k3, t3) @ p3))


def random_sp5(rng, exact):
    p0, p1, p3 = rng.normal(size=(3, 3))
    k1, k2, k3 = random_unit(rng), random_unit(rng), random_unit(rng)
    t = rng.uniform(-np.pi, np.pi, 3)
    if exact:
        p2 = ref.rot(k2, -t[1]) @ (p0 + ref.rot(k1, t[0]) @ p1) - ref.rot(k3, t[2]) @ p3
    else:
        p2 = 2 * rng.normal(size=3)
    return (p0, p1, p2, p3, k1, k2, k3), t


def assert_same_sets(a, b, msg, tol=1e-8):
    """Solutions (arrays of angles, one per unknown) equal as sets, up to 2 pi."""
    A, B = np.column_stack(a), np.column_stack(b)
    assert A.shape == B.shape, f"{msg}: {A.shape[0]} vs {B.shape[0]} solutions"
    for row in A:
        assert np.abs(wrapped(B - row)).max(axis=1).min() < tol, f"{msg}: {row} not in {B}"


# Agreement with the reference ------------------------------------------------------------------

def test_sp6_matches_reference():
    rng = np.random.default_rng(601)
    kinds = set()
    for case in range(150):
        msg = f"seed 601 case {case}"
        H, K, P = random_sp6(rng)
        d1, d2 = 2 * rng.normal(size=2)
        t1, t2, ls = sp6(H, K, P, d1, d2)
        r1, r2, ls_ref = ref.sp6(H, K, P, d1, d2)
        assert np.array_equal(ls, ls_ref), msg
        kinds.add((len(t1), bool(ls[0])))
        if ls[0]:  # the same minimum value (the minimiser is unique but may be ill-conditioned)
            f = lambda a, b: np.sum((sp6_lhs(H, K, P, a, b) - [d1, d2]) ** 2)
            assert abs(f(t1[0], t2[0]) - f(r1[0], r2[0])) <= 1e-9 * (1 + f(r1[0], r2[0])), msg
        else:
            assert_same_sets((t1, t2), (r1, r2), msg)
        assert np.all(np.diff(t1) >= 0), f"{msg}: not sorted by theta1"
    assert {(2, False), (4, False), (1, True)} <= kinds


def test_sp5_matches_reference():
    rng = np.random.default_rng(501)
    kinds = set()
    for case in range(150):
        msg = f"seed 501 case {case}"
        args, _ = random_sp5(rng, exact=case % 2 == 0)
        *theta, ls = sp5(*args)
        *theta_ref, ls_ref = ref.sp5(*args)
        assert np.array_equal(ls, ls_ref), msg
        kinds.add((len(ls), bool(ls[0])))
        if ls[0]:
            here = sp5_gap(args, *(t[0] for t in theta))
            there = sp5_gap(args, *(t[0] for t in theta_ref))
            assert abs(here - there) <= 1e-9 * (1 + there), msg
        else:
            assert_same_sets(theta, theta_ref, msg)
        assert np.all(np.diff(theta[0]) >= 0), f"{msg}: not sorted by theta1"
    assert {(2, False), (4, False), (1, True)} <= kinds


# Exact instances from known angles ----------------------------------------------------------------

def test_sp6_exact_instances():
    rng = np.random.default_rng(602)
    worst = 0.0
    for case in range(1500):
        msg = f"seed 602 case {case}"
        H, K, P = random_sp6(rng)
        a, b = rng.uniform(-np.pi, np.pi, 2)
        d = sp6_lhs(H, K, P, a, b)
        t1, t2, ls = sp6(H, K, P, *d)
        assert not ls.any() and len(t1) in (2, 4), msg
        scale = sp6_scale(H, P)
        for x, y in zip(t1, t2):
            res = np.abs(sp6_lhs(H, K, P, x, y) - d).max() / scale
            worst = max(worst, res)
            assert res < 1e-12, f"{msg}: residual {res}"
        miss = np.max(np.abs(wrapped(np.column_stack([t1 - a, t2 - b]))), axis=1).min()
        assert miss < 1e-6, f"{msg}: known angles missed by {miss}"
    assert worst < 1e-14  # measured 1e-15 over 1e5 problems (C++)


def test_sp5_exact_instances():
    rng = np.random.default_rng(502)
    for case in range(1500):
        msg = f"seed 502 case {case}"
        args, t = random_sp5(rng, exact=True)
        t1, t2, t3, ls = sp5(*args)
        assert not ls.any() and len(t1) in (2, 4), msg
        scale = sum(np.linalg.norm(p) for p in args[:4])
        for x, y, z in zip(t1, t2, t3):
            assert sp5_gap(args, x, y, z) < 1e-12 * scale, msg
        miss = np.max(np.abs(wrapped(np.column_stack([t1, t2, t3]) - t)), axis=1).min()
        assert miss < 1e-6, f"{msg}: known angles missed by {miss}"


def test_decoupled_instances():
    # A and B both singular: SP6 with equation 2 = (2, -3) times the terms of equation 1,
    # and SP5 with k1 = k3 and p0, p2 in the plane of k2 and k1. Four exact solutions.
    rng = np.random.default_rng(603)
    for case in range(200):
        msg = f"seed 603 case {case}"
        H, K, P = random_sp6(rng)
        H[:, 2], K[:, 2], P[:, 2] = 2 * H[:, 0], K[:, 0], P[:, 0]
        H[:, 3], K[:, 3], P[:, 3] = -3 * H[:, 1], K[:, 1], P[:, 1]
        a, b = rng.uniform(-np.pi, np.pi, 2)
        t1, t2, ls = sp6(H, K, P, *sp6_lhs(H, K, P, a, b))
        assert len(t1) == 4 and not ls.any(), msg
        assert np.max(np.abs(wrapped(np.column_stack([t1 - a, t2 - b]))), axis=1).min() < 1e-8, msg

        ez, k2 = np.array([0.0, 0, 1]), random_unit(rng)
        p1, p3 = rng.normal(size=(2, 3))
        t = rng.uniform(-np.pi, np.pi, 3)
        rhs = ref.rot(k2, t[1]) @ ref.rot(ez, t[2]) @ p3 - ref.rot(ez, t[0]) @ p1
        u, v, w = np.linalg.solve(np.column_stack([k2, ez, -ref.rot(k2, t[1]) @ ez]), rhs)
        c = rng.normal()
        args = ((u + c) * k2 + v * ez, p1, c * k2 + w * ez, p3, ez, k2, ez)
        t1, t2, t3, ls = sp5(*args)
        assert len(t1) == 4 and not ls.any(), msg
        assert np.max(np.abs(wrapped(np.column_stack([t1, t2, t3]) - t)), axis=1).min() < 1e-7, msg


# Least squares ----------------------------------------------------------------------------------

def test_sp6_least_squares_is_optimal():
    rng = np.random.default_rng(604)
    n_ls = 0
    for case in range(120):
        msg = f"seed 604 case {case}"
        H, K, P = random_sp6(rng)
        d = 3 * rng.normal(size=2)
        t1, t2, ls = sp6(H, K, P, *d)
        if not ls[0]:
            continue
        n_ls += 1
        assert len(t1) == 1, msg
        rows = [lambda t, i=i: (rot_stack(K[:, i], t) @ P[:, i]) @ H[:, i] for i in range(4)]
        e1 = rows[0](GRID)[:, None] + rows[1](GRID)[None, :] - d[0]
        e2 = rows[2](GRID)[:, None] + rows[3](GRID)[None, :] - d[1]
        f = lambda a, b: np.sum((sp6_lhs(H, K, P, a, b) - d) ** 2)
        here = f(t1[0], t2[0])
        assert here <= (e1 ** 2 + e2 ** 2).min() + 1e-12, f"{msg}: above the grid minimum"
        for da, db in [(1e-5, 0), (-1e-5, 0), (0, 1e-5), (0, -1e-5), (1e-5, 1e-5), (1e-5, -1e-5)]:
            assert here <= f(t1[0] + da, t2[0] + db) + 1e-13, f"{msg}: step ({da}, {db}) lowers it"
    assert n_ls > 40


def test_sp5_least_squares_is_optimal():
    rng = np.random.default_rng(504)
    n_ls = 0
    for case in range(120):
        msg = f"seed 504 case {case}"
        args, _ = random_sp5(rng, exact=False)
        p0, p1, p2, p3, k1, k2, k3 = args
        t1, t2, t3, ls = sp5(*args)
        if not ls[0]:
            continue
        n_ls += 1
        assert len(t1) == 1, msg
        # With theta2 at its best the gap is the distance of x's (axial, radial) parts from
        # y's about k2 (Subproblem 1's residual): a dense grid over (theta1, theta3).
        X, Y = rot_stack(k1, GRID) @ p1 + p0, rot_stack(k3, GRID) @ p3 + p2
        parts = lambda V: np.column_stack([V @ k2, np.linalg.norm(np.cross(k2, V), axis=1)])
        grid_min = np.linalg.norm(parts(X)[:, None, :] - parts(Y)[None, :, :], axis=2).min()
        here = sp5_gap(args, t1[0], t2[0], t3[0])
        assert here <= grid_min + 1e-12, f"{msg}: {here} above the grid minimum {grid_min}"
        for step in np.vstack([np.eye(3), -np.eye(3), [[1, 1, 1], [1, -1, 1]]]) * 1e-5:
            there = sp5_gap(args, t1[0] + step[0], t2[0] + step[1], t3[0] + step[2])
            assert here <= there + 1e-13, f"{msg}: step {step} lowers it"
    assert n_ls > 40


# Counts from an independent elimination -------------------------------------------------------

def unit_circle_roots(A, B, b):
    """Roots of ||adj(A)(b - B x2)||^2 = det(A)^2 on the unit circle z = exp(i theta2), by
    numpy.roots; None if some root is too close to the circle to call."""
    det = np.linalg.det(A)
    adj = np.array([[A[1, 1], -A[0, 1]], [-A[1, 0], A[0, 0]]])
    v, W = adj @ b, adj @ B
    alpha = 0.5 * (W[:, 0] - 1j * W[:, 1])
    beta = np.conj(alpha)
    gap = np.abs(np.abs(np.roots([alpha @ alpha, -2 * (v @ alpha),
                                  v @ v + 2 * (alpha @ beta) - det ** 2,
                                  -2 * (v @ beta), beta @ beta])) - 1)
    if np.any((gap > 1e-7) & (gap < 1e-3)):
        return None
    return int(np.sum(gap <= 1e-7))


def test_sp6_counts_from_both_eliminations():
    # Eliminating theta1 or theta2 gives different quartics with the same number of roots on
    # the unit circle; the solver (which eliminates one) must agree with both.
    rng = np.random.default_rng(605)
    counts = []
    for case in range(400):
        H, K, P = random_sp6(rng)
        d = 2 * rng.normal(size=2)
        rows = [ref._circle_row(H[:, i], P[:, i], K[:, i]) for i in range(4)]
        A = np.array([rows[0][0], rows[2][0]])
        B = np.array([rows[1][0], rows[3][0]])
        b = d - np.array([rows[0][1] + rows[1][1], rows[2][1] + rows[3][1]])
        n_a, n_b = unit_circle_roots(A, B, b), unit_circle_roots(B, A, b)
        if n_a is None or n_b is None:
            continue
        t1, _, ls = sp6(H, K, P, *d)
        n = 0 if ls[0] else len(t1)
        assert n == n_a == n_b, f"seed 605 case {case}: {n} solutions, counts {n_a}, {n_b}"
        counts.append(n)
    assert {0, 2, 4} <= set(counts) and len(counts) > 300


# Ill-posed and bad input ------------------------------------------------------------------------

def test_ill_posed_raise():
    rng = np.random.default_rng(606)
    H, K, P = random_sp6(rng)
    H0 = H.copy()
    H0[:, [0, 2]] = 0  # theta1 in neither equation
    with pytest.raises(ValueError, match="ill-posed"):
        sp6(H0, K, P, 0.1, 0.2)
    Hp, Kp, Pp = H.copy(), K.copy(), P.copy()
    Hp[:, 2:], Kp[:, 2:], Pp[:, 2:] = 2 * H[:, :2], K[:, :2], P[:, :2]  # proportional
    with pytest.raises(ValueError, match="ill-posed"):
        sp6(Hp, Kp, Pp, 0.1, 0.2)
    P0 = P.copy()
    P0[:, 0], P0[:, 2] = K[:, 0], 3 * K[:, 2]  # p on its axis: theta1 has no effect
    with pytest.raises(ValueError, match="ill-posed"):
        sp6(H, K, P0, 0.1, 0.2)

    p0, p1, p2, p3 = rng.normal(size=(4, 3))
    k1, k2, k3 = random_unit(rng), random_unit(rng), random_unit(rng)
    with pytest.raises(ValueError, match="ill-posed"):
        sp5(p0, 2 * k1, p2, p3, k1, k2, k3)  # p1 on k1
    with pytest.raises(ValueError, match="ill-posed"):
        sp5(p0, p1, p2, -k3, k1, k2, k3)  # p3 on k3
    with pytest.raises(ValueError, match="ill-posed"):
        sp5(p0, p1, p2, p3, k2, k2, k2)  # all axes parallel
    with pytest.raises(ValueError, match="ill-posed"):
        sp5(np.zeros(3), p1, np.zeros(3), p3, k1, k2, k3)


def test_bad_input_names_the_argument():
    rng = np.random.default_rng(607)
    H, K, P = random_sp6(rng)
    p = rng.normal(size=(4, 3))
    k = [random_unit(rng) for _ in range(3)]
    with pytest.raises(ValueError, match="`H`"):
        sp6(H.T, K, P, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"K\[:, 2\]"):
        sp6(H, K * np.array([1, 1, 2, 1]), P, 0.0, 0.0)
    with pytest.raises(ValueError, match="`d2`"):
        sp6(H, K, P, 0.0, [1.0, 2.0])
    with pytest.raises(ValueError, match="`P`"):
        sp6(H, K, np.where(np.eye(3, 4) > 0, np.nan, P), 0.0, 0.0)
    with pytest.raises(TypeError, match="`d1`"):
        sp6(H, K, P, 1j, 0.0)
    with pytest.raises(ValueError, match="`p2`"):
        sp5(p[0], p[1], p[2][:2], p[3], *k)
    with pytest.raises(ValueError, match="`k2`"):
        sp5(*p, k[0], 2 * k[1], k[2])
    with pytest.raises(ValueError, match="`p0`"):
        sp5(np.array([np.inf, 0, 0]), *p[1:], *k)
    with pytest.raises(TypeError, match="`k3`"):
        sp5(*p, k[0], k[1], "z")
