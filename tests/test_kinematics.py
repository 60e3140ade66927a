"""Kinematic models: the seed's UR simulator poses, DH conversion, axis relations, UR form."""

import re

import numpy as np
import pytest

import geoik
from geoik import reference as ref
from geoik.metrics import rotation_angle, wrapped
from helpers import ALL_ROBOTS, random_q

ex, ey, ez = np.eye(3)

# UR robot simulator readings printed in the seed (UR5e): q, tool position (mm), rotation.
rv = np.deg2rad([55.76, -153.20, 58.44])
SIMULATOR = [
    (np.zeros(6), [-817.2, -232.9, 62.8], ref.rot(ex, np.pi / 2)),
    (np.full(6, np.pi / 2), [133.3, 292.5, -162.9], ref.rot(ez, np.pi / 2)),
    (np.deg2rad([10, 20, 30, 40, 50, 60]), [-509.12, -290.14, -359.6],
     ref.rot(rv / np.linalg.norm(rv), np.linalg.norm(rv))),
]
UR5E_ALPHA = [np.pi / 2, 0, 0, np.pi / 2, -np.pi / 2, 0]
UR5E_A = [0, -0.425, -0.3922, 0, 0, 0]
UR5E_D = [0.1625, 0, 0, 0.1333, 0.0997, 0.0996]


@pytest.mark.parametrize("q, p_mm, R", SIMULATOR)
def test_fk_matches_ur_simulator(q, p_mm, R):
    # The simulator prints 0.1 mm / 0.01 mm and 0.01 degree: that is the tolerance.
    R_0T, p_0T = geoik.robot("ur5e").fk(q)
    assert np.abs(p_0T * 1000 - p_mm).max() < 0.06
    assert rotation_angle(R_0T, R) < np.deg2rad(0.02)


def test_seed_hand_written_H_is_the_slip():
    # The seed's hand-written kin.H = [ez ey ey ey -ez ey] misses the simulator by ~0.5 m;
    # dh_to_kin's H = [ez -ey -ey -ey -ez -ey] is the right one.
    kin = geoik.robot("ur5e").kin
    wrong = ref.Kinematics(np.column_stack([ez, ey, ey, ey, -ez, ey]), kin.P, kin.R_6T)
    q, p_mm, _ = SIMULATOR[1]
    assert np.linalg.norm(ref.fwdkin(wrong, q)[1] * 1000 - p_mm) > 100
    np.testing.assert_array_equal(kin.H, np.column_stack([ez, -ey, -ey, -ey, -ez, -ey]))


def test_dh_to_kin_matches_seed_printout():
    kin = geoik.dh_to_kin(UR5E_ALPHA, UR5E_A, UR5E_D)
    P_seed = np.array([[0, 0, -0.425, -0.3922, 0, 0, 0],
                       [0, 0, 0, 0, -0.1333, 0, -0.0996],
                       [0, 0.1625, 0, 0, 0, -0.0997, 0]])
    np.testing.assert_allclose(kin.P, P_seed, atol=1e-15)
    np.testing.assert_allclose(kin.H, np.column_stack([ez, -ey, -ey, -ey, -ez, -ey]), atol=1e-15)
    np.testing.assert_allclose(kin.R_6T, ref.rot(ex, np.pi / 2), atol=1e-15)
    ref_kin = ref.dh_to_kin(UR5E_ALPHA, UR5E_A, UR5E_D)
    np.testing.assert_allclose(kin.P, ref_kin.P, atol=1e-15)


def test_axis_pairs_match_seed_printout():
    pairs = geoik.axis_pairs(geoik.dh_to_kin(UR5E_ALPHA, UR5E_A, UR5E_D))
    consecutive = lambda ps: [(i, j) for i, j in ps if j == i + 1]
    assert consecutive(pairs["intersecting"]) == [(1, 2), (4, 5), (5, 6)]
    assert consecutive(pairs["parallel"]) == [(2, 3), (3, 4)]


@pytest.mark.parametrize("name", ALL_ROBOTS)
def test_presets_are_the_dh_chain(name):
    # Preset FK = classic DH FK of UR's numbers, composed link by link with 4x4 matrices.
    dh = geoik.ur_dh(name)
    a = [0, dh["a2"], dh["a3"], 0, 0, 0]
    d = [dh["d1"], 0, 0, dh["d4"], dh["d5"], dh["d6"]]
    q = random_q(np.random.default_rng(7), 50)
    R, p = geoik.robot(name).fk(q)
    for i in range(len(q)):
        T = np.eye(4)
        for j in range(6):
            ct, st = np.cos(q[i, j]), np.sin(q[i, j])
            ca, sa = np.cos(UR5E_ALPHA[j]), np.sin(UR5E_ALPHA[j])
            T = T @ np.array([[ct, -st * ca, st * sa, a[j] * ct], [st, ct * ca, -ct * sa, a[j] * st],
                              [0, sa, ca, d[j]], [0, 0, 0, 1]])
        assert np.abs(T[:3, :3] - R[i]).max() < 1e-14, f"{name} case {i}"
        assert np.abs(T[:3, 3] - p[i]).max() < 1e-14, f"{name} case {i}"


def test_fk_agrees_with_reference_on_non_symmetric_R():
    rng = np.random.default_rng(8)
    H = rng.normal(size=(3, 6))
    kin = geoik.Kinematics(H / np.linalg.norm(H, axis=0), rng.normal(size=(3, 7)),
                           ref.rot(np.array([0.6, 0.8, 0]), 0.7))
    assert np.abs(kin.R_6T - kin.R_6T.T).max() > 0.1  # a transposed read would show
    q = random_q(rng, 20)
    R, p = geoik.fwdkin(kin, q)
    for i in range(20):
        R_ref, p_ref = ref.fwdkin(kin, q[i])
        np.testing.assert_allclose(R[i], R_ref, atol=1e-14)
        np.testing.assert_allclose(p[i], p_ref, atol=1e-14)


def test_ur_form_slides_origins_and_keeps_fk():
    kin = geoik.dh_to_kin(UR5E_ALPHA, UR5E_A, UR5E_D)
    robot = geoik.Robot(kin)
    assert np.abs(robot.kin.P[:, [1, 5]]).max() == 0
    q = random_q(np.random.default_rng(9), 100)
    R_a, p_a = geoik.fwdkin(kin, q)
    R_b, p_b = robot.fk(q)
    assert np.abs(R_a - R_b).max() < 1e-14 and np.abs(p_a - p_b).max() < 1e-14
    ref_kin = ref.to_ur_form(ref.Kinematics(kin.H, kin.P, kin.R_6T))
    np.testing.assert_allclose(robot.kin.P, ref_kin.P, atol=1e-15)


def _ur5e_dh_kin():
    return geoik.dh_to_kin(UR5E_ALPHA, UR5E_A, UR5E_D)


def _changed(change):
    kin = _ur5e_dh_kin()
    H, P = kin.H.copy(), kin.P.copy()
    change(H, P)
    return geoik.Kinematics(H, P, kin.R_6T)


def _size(kin):
    return geoik.Robot(kin).size


@pytest.mark.parametrize("change, what, gap, family", [
    (lambda H, P: H.__setitem__((slice(None), 2), ref.rot(ex, 0.01) @ H[:, 2]),
     "axes 2 and 3 parallel", lambda kin: 0.01, "ur"),
    # Tilted in the plane of axes 2 and 3: nearly parallel lines that meet far away.
    (lambda H, P: H.__setitem__((slice(None), 2), ref.rot(ez, 0.003) @ H[:, 2]),
     "axes 2 and 3 parallel", lambda kin: 0.003, "ur"),
    # Axes 1-2 or 5-6 a few mm apart, axes 2, 3, 4 still parallel: near the UR family, and
    # exactly in three_parallel, whose closed form takes it (classify: exact before near).
    (lambda H, P: P.__setitem__((slice(None), 1), P[:, 1] + 0.002 * ex),
     "axes 1 and 2 intersect", lambda kin: 0.002 / _size(kin), "three_parallel"),
    (lambda H, P: P.__setitem__((slice(None), 5), P[:, 5] + 0.003 * ex),
     "axes 5 and 6 intersect", lambda kin: 0.003 / _size(kin), "three_parallel"),
])
def test_structure_gaps_are_measured_and_solved(change, what, gap, family):
    # Off the UR structure by a calibration's amount: classify names the condition and its
    # gap. A tilted axis leaves only the UR family near: the arm is solved through the
    # near-family path, exactly on its own model. An offset leaves axes 2, 3, 4 parallel:
    # the three_parallel closed form solves it exactly, every generating q found.
    kin = _changed(change)
    found = geoik.classify(kin)
    assert found.fits[0].family.name == "ur"
    gaps = {c.what: c.gap for c in found.fits[0].conditions}
    np.testing.assert_allclose(gaps[what], gap(kin), rtol=1e-6)
    assert found.fits[0].near and not found.fits[0].exact
    assert max(g for w, g in gaps.items() if w != what) <= 1e-14
    assert found.family.name == family and found.exact == (family == "three_parallel")
    robot = geoik.Robot(kin)
    q = random_q(np.random.default_rng(10), 500)
    R, p = robot.fk(q)
    sol = robot.ik(R, p)
    R_ik, p_ik = robot.fk(np.nan_to_num(sol.q))  # a near arm's empty rows are NaN
    ok = ~sol.is_ls
    assert np.abs(p_ik - p[:, None])[ok].max() <= 1e-12 * _size(kin)
    # Measured: 98.6%, 100% of generating q found through the near path (the misses next to
    # singularities, where the exact arm has solutions no nominal branch leads to: the
    # every-6R issue); 100% by three_parallel's closed form.
    hit = np.where(ok, np.abs(wrapped(sol.q - q[:, None])).max(-1), np.inf).min(-1) < 1e-7
    assert hit.mean() >= (1.0 if found.exact else 0.97)


@pytest.mark.parametrize("joint", [2, 3])
def test_an_antiparallel_axis_is_a_joint_sign(joint):
    # DH with alpha = pi between axes: the same arm with one joint counted the other way.
    kin = _changed(lambda H, P: H.__setitem__((slice(None), joint), -H[:, joint]))
    robot = geoik.Robot(kin)
    assert robot.exact
    q = random_q(np.random.default_rng(11), 200)
    for x, y in zip(robot.fk(q), geoik.fwdkin(kin, q)):
        np.testing.assert_allclose(x, y, atol=1e-14)
    sol = robot.ik(*geoik.fwdkin(kin, q))
    found = np.where(sol.is_ls, np.inf, np.abs(wrapped(sol.q - q[:, None])).max(-1)).min(-1)
    assert (found < 1e-9).all()
    # The same arm with the joint counted the usual way: the same solutions, that joint
    # negated, with the same flags.
    plain = geoik.Robot(_ur5e_dh_kin())
    q_plain = q.copy()
    q_plain[:, joint] *= -1
    other = plain.ik(*plain.fk(q_plain))
    np.testing.assert_array_equal(other.is_ls, sol.is_ls)
    flipped = sol.q.copy()
    flipped[..., joint] *= -1
    np.testing.assert_allclose(wrapped(flipped - other.q), 0, atol=1e-9)


@pytest.mark.parametrize("change, message", [
    (lambda H, P: H.__setitem__((slice(None), 0), H[:, 1]), r"ur: no \(largest gap: axes 1 and 2 intersect"),
    (lambda H, P: H.__setitem__((slice(None), 2), ref.rot(ex, 0.2) @ H[:, 2]),
     r"ur: no \(largest gap: axes 2 and 3 parallel, 0.2 rad\)"),
    # a3 = 0: axes 3 and 4 on one line, so joints 3 and 4 are one joint's worth of motion.
    (lambda H, P: (P.__setitem__((slice(None), 4), P[:, 4] + P[:, 3]),
                   P.__setitem__((slice(None), 3), 0 * P[:, 3])),
     r"ur: no \(largest gap: axes 3 and 4 on different lines"),
    # Axis 5 along axis 2: four parallel axes, so q5 drops out of Subproblem 6 and the
    # three_parallel family refuses the arm too, by name.
    (lambda H, P: H.__setitem__((slice(None), 4), H[:, 1]),
     r"three_parallel: no \(largest gap: axes 2 and 5 not parallel"),
])
def test_no_family_is_named(change, message):
    """classify names each family's largest gap; Robot then solves the arm as a general 6R."""
    kin = _changed(change)
    found = geoik.classify(kin)
    assert found.family is None and re.search(message, str(found))
    assert geoik.Robot(kin).family.name == "general_6r"

