"""Subproblems 1-4: the compiled core against the NumPy reference, on exact and least-squares
cases; exact roots satisfy their equation, least-squares roots are global minimisers."""

import numpy as np
import pytest

import geoik
from geoik import reference as ref
from geoik.metrics import wrapped
from helpers import random_unit

N = 1000
GRID = np.linspace(-np.pi, np.pi, 7201)  # 0.05 degree steps, for global optimality


def rotated(k, thetas, p):
    """R(k, theta) p for many theta: (M, 3), by Rodrigues' formula."""
    c, s = np.cos(thetas)[:, None], np.sin(thetas)[:, None]
    return c * p + s * np.cross(k, p) + (1 - c) * (k @ p) * k


def agreement_tol(theta):
    """C++ and reference differ by rounding, amplified near a double root by 1 / separation."""
    if len(theta) < 2:
        return 1e-12
    return 1e-12 / max(1e-4, abs(np.sin(0.5 * (theta[0] - theta[1]))))


def assert_global_min(objective, theta, case, slack=1e-12):
    """objective(theta) is not beaten anywhere on the grid nor at theta +- 1e-7."""
    best = objective(GRID).min()
    here = objective(np.array([theta]))[0]
    near = objective(np.array([theta - 1e-7, theta + 1e-7])).min()
    assert here <= best + slack, f"{case}: {here} > grid minimum {best}"
    assert here <= near + slack, f"{case}: {here} > nearby {near}"


# Subproblem 1 ---------------------------------------------------------------------------------

@pytest.mark.parametrize("regime", ["exact", "ls"])
def test_sp1(regime):
    rng = np.random.default_rng(101)
    for case in range(N):
        msg = f"seed 101 {regime} case {case}"
        p1, k = rng.normal(size=3), random_unit(rng)
        theta0 = rng.uniform(-np.pi, np.pi)
        p2 = ref.rot(k, theta0) @ p1 if regime == "exact" else rng.normal(size=3)
        theta, is_ls = geoik.sp1(p1, p2, k)
        theta_ref, is_ls_ref = ref.sp1(p1, p2, k)
        assert is_ls == is_ls_ref == (regime == "ls"), msg
        assert abs(wrapped(theta - theta_ref)) < 1e-12, msg
        if regime == "exact":
            assert np.linalg.norm(ref.rot(k, theta) @ p1 - p2) < 1e-12, msg
        else:
            assert_global_min(lambda t: np.linalg.norm(rotated(k, t, p1) - p2, axis=1),
                              theta, msg)


# Subproblem 4 ---------------------------------------------------------------------------------

def sp4_residual(h, p, k, d):
    return lambda t: np.abs(rotated(k, t, p) @ h - d)


@pytest.mark.parametrize("regime", ["exact", "ls"])
def test_sp4(regime):
    rng = np.random.default_rng(104)
    for case in range(N):
        msg = f"seed 104 {regime} case {case}"
        h, p, k = rng.normal(size=3), rng.normal(size=3), random_unit(rng)
        theta0 = rng.uniform(-np.pi, np.pi)
        d = h @ ref.rot(k, theta0) @ p
        if regime == "ls":  # beyond the largest |h^T R p| on the circle
            span = np.abs(rotated(k, GRID, p) @ h).max()
            d = np.sign(d) * (span + rng.uniform(0.01, 1.0))
        theta, is_ls = geoik.sp4(h, p, k, d)
        theta_ref, is_ls_ref = ref.sp4(h, p, k, d)
        assert is_ls == is_ls_ref == (regime == "ls"), msg
        assert theta.shape == theta_ref.shape == ((1,) if is_ls else (2,)), msg
        assert np.all(np.abs(wrapped(theta - theta_ref)) < agreement_tol(theta)), msg
        if regime == "exact":
            scale = np.linalg.norm(h) * np.linalg.norm(p)
            assert np.all(sp4_residual(h, p, k, d)(theta) < 1e-12 * scale), msg
            assert np.abs(wrapped(theta - theta0)).min() < 1e-6, msg
        else:
            assert_global_min(sp4_residual(h, p, k, d), theta[0], msg)


def test_sp4_tangent_is_one_exact_double_root():
    # h^T R(ez, theta) ex = cos(theta) = 1 has the double root 0.
    theta, is_ls = geoik.sp4([1, 0, 0], [1, 0, 0], [0, 0, 1], 1.0)
    assert not is_ls and np.allclose(theta, [0, 0], atol=1e-15)
    theta, is_ls = geoik.sp4([1, 0, 0], [1, 0, 0], [0, 0, 1], 1.0 + 1e-15)  # rounding
    assert not is_ls and np.allclose(theta, [0, 0], atol=1e-15)
    theta, is_ls = geoik.sp4([1, 0, 0], [1, 0, 0], [0, 0, 1], 1.0 + 1e-9)
    assert is_ls and np.allclose(theta, [0], atol=1e-15)


# Subproblem 3 ---------------------------------------------------------------------------------

@pytest.mark.parametrize("regime", ["exact", "ls"])
def test_sp3(regime):
    rng = np.random.default_rng(103)
    for case in range(N):
        msg = f"seed 103 {regime} case {case}"
        p1, p2, k = rng.normal(size=3), rng.normal(size=3), random_unit(rng)
        dist = np.linalg.norm(rotated(k, GRID, p1) - p2, axis=1)
        if regime == "exact":
            d = np.linalg.norm(ref.rot(k, rng.uniform(-np.pi, np.pi)) @ p1 - p2)
        else:  # outside [min, max] of the distance over the circle
            d = dist.max() + rng.uniform(0.01, 1) if case % 2 else dist.min() * rng.uniform(0, 0.9)
        theta, is_ls = geoik.sp3(p1, p2, k, d)
        theta_ref, is_ls_ref = ref.sp3(p1, p2, k, d)
        assert is_ls == is_ls_ref == (regime == "ls"), msg
        assert np.all(np.abs(wrapped(theta - theta_ref)) < agreement_tol(theta)), msg
        residual = lambda t: np.abs(np.linalg.norm(rotated(k, t, p1) - p2, axis=1) - d)
        if regime == "exact":
            assert np.all(residual(theta) < 1e-12 * (1 + d)), msg
        else:
            assert_global_min(residual, theta[0], msg)


# Subproblem 2 ---------------------------------------------------------------------------------

def sp2_residual(p1, p2, k1, k2, t1, t2):
    return np.linalg.norm(ref.rot(k1, t1) @ p1 - ref.rot(k2, t2) @ p2)


@pytest.mark.parametrize("regime", ["exact", "ls"])
def test_sp2(regime):
    rng = np.random.default_rng(102)
    for case in range(N):
        msg = f"seed 102 {regime} case {case}"
        p1, k1, k2 = rng.normal(size=3), random_unit(rng), random_unit(rng)
        t1, t2 = rng.uniform(-np.pi, np.pi, 2)
        p2 = ref.rot(k2, -t2) @ ref.rot(k1, t1) @ p1
        if regime == "ls":  # rotate p2 off every meeting point: keep it on a circle far away
            p2 = np.linalg.norm(p1) * random_unit(rng)
        theta1, theta2, is_ls = geoik.sp2(p1, p2, k1, k2)
        r1, r2, is_ls_ref = ref.sp2(p1, p2, k1, k2)
        assert is_ls == is_ls_ref, msg
        assert np.all(np.abs(wrapped(theta1 - r1)) < agreement_tol(theta1)), msg
        assert np.all(np.abs(wrapped(theta2 - r2)) < agreement_tol(theta1)), msg
        p1_hat, p2_hat = p1 / np.linalg.norm(p1), p2 / np.linalg.norm(p2)
        if not is_ls:
            assert theta1.shape == (2,), msg
            for a, b in zip(theta1, theta2):
                assert sp2_residual(p1, p2, k1, k2, a, b) < 1e-12 * np.linalg.norm(p1), msg
            if regime == "exact":
                assert np.abs(wrapped(theta1 - t1)).min() < 1e-6, msg
        else:
            assert regime == "ls", msg
            here = sp2_residual(p1_hat, p2_hat, k1, k2, theta1[0], theta2[0])
            for dt1, dt2 in [(1e-6, 0), (-1e-6, 0), (0, 1e-6), (0, -1e-6), (1e-6, 1e-6),
                             (1e-6, -1e-6), (-1e-6, 1e-6), (-1e-6, -1e-6)]:
                there = sp2_residual(p1_hat, p2_hat, k1, k2, theta1[0] + dt1, theta2[0] + dt2)
                assert here <= there + 1e-13, f"{msg}: step ({dt1}, {dt2}) lowers {here}"
            # ... and globally, on a coarse grid
            g = np.linspace(-np.pi, np.pi, 181)
            A = rotated(k1, g, p1_hat)
            B = rotated(k2, g, p2_hat)
            grid_min = np.linalg.norm(A[:, None, :] - B[None, :, :], axis=2).min()
            assert here <= grid_min + 1e-12, f"{msg}: {here} > grid minimum {grid_min}"


def test_sp2_ls_regime_is_mostly_ls():
    # The ls regime must exercise the least-squares path, not pass on exact cases only.
    rng = np.random.default_rng(102)
    count = 0
    for _ in range(200):
        p1, k1, k2 = rng.normal(size=3), random_unit(rng), random_unit(rng)
        p2 = np.linalg.norm(p1) * random_unit(rng)
        count += geoik.sp2(p1, p2, k1, k2)[2]
    assert count > 50
