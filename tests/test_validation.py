"""Bad input gets a clear TypeError or ValueError naming the argument, never a crash or NaN."""

import numpy as np
import pytest

import geoik

ROBOT = geoik.robot("ur5e")
R_OK, P_OK = ROBOT.fk(np.full(6, 0.4))
T_OK = np.block([[R_OK, P_OK[:, None]], [np.zeros((1, 3)), np.ones((1, 1))]])


@pytest.mark.parametrize("call, error, message", [
    (lambda: ROBOT.ik(np.eye(3)[:2], P_OK), ValueError, r"Expected `R` to have shape \(3, 3\)"),
    (lambda: ROBOT.ik(R_OK, P_OK[:2]), ValueError, r"Expected `p` to have shape \(3,\)"),
    (lambda: ROBOT.ik(np.stack([R_OK] * 5), np.stack([P_OK] * 4)), ValueError,
     r"`R` holds 5 poses .* `p` holds 4"),
    (lambda: ROBOT.ik(R_OK * 1.1, P_OK), ValueError, r"R is not a rotation matrix: max \|R\^T R - I\|"),
    (lambda: ROBOT.ik(-R_OK, P_OK), ValueError, r"det = -1"),
    (lambda: ROBOT.ik(np.stack([R_OK, 2 * R_OK]), np.stack([P_OK] * 2)), ValueError,
     r"R\[1\] is not a rotation matrix"),
    (lambda: ROBOT.ik(R_OK, [np.nan, 0, 0]), ValueError, r"`p` must be finite, but p\[0\] is nan"),
    (lambda: ROBOT.ik(R_OK.astype(complex), P_OK), TypeError, r"`R` must be a real numeric array"),
    (lambda: ROBOT.ik(R_OK, ["a", "b", "c"]), TypeError, r"`p` must be a real numeric array"),
    (lambda: ROBOT.ik(np.eye(4)[:3]), ValueError, r"Expected `T` to have shape \(4, 4\)"),
    (lambda: ROBOT.ik(np.ones((4, 4))), ValueError, r"last row must be \[0, 0, 0, 1\]"),
    (lambda: ROBOT.ik(R_OK, P_OK, P_OK), TypeError, r"ik takes \(R, p\) or"),
    (lambda: ROBOT.fk(np.zeros(5)), ValueError, r"Expected `q` to have shape \(6,\)"),
    (lambda: ROBOT.fk([0, 0, 0, np.inf, 0, 0]), ValueError, r"`q` must be finite"),
    (lambda: geoik.robot("ur99"), ValueError, r"unknown robot 'ur99'; the presets are ur3,"),
    (lambda: geoik.URRobot("ur5e"), TypeError, r"`kin` must be a geoik.Kinematics"),
    (lambda: geoik.Kinematics(np.zeros((3, 6)), np.zeros((3, 7))), ValueError,
     r"`H\[:, 0\]` must be a unit vector, but its norm is 0"),
    (lambda: geoik.Kinematics(np.eye(3, 6), np.zeros((3, 6))), ValueError,
     r"Expected `P` to have shape \(3, 7\)"),
    (lambda: geoik.sp1([1, 0, 0], [0, 1, 0], [0, 0, 2]), ValueError, r"`k` must be a unit vector"),
    (lambda: geoik.sp3([1, 0, 0], [0, 1, 0], [0, 0, 1], -1.0), ValueError, r"`d` is a distance"),
    (lambda: geoik.sp4([1, 0, 0], [0, 1, 0], [0, 0, 1], [1.0, 2.0]), ValueError,
     r"Expected `d` to be a scalar"),
    (lambda: geoik.rot([0, 0, 1], np.nan), ValueError, r"`theta` must be finite"),
    (lambda: ROBOT.ik(np.float64(1.0), P_OK), ValueError, r"`R` to have shape .* got \(\)"),
    (lambda: ROBOT.ik(np.array(R_OK, dtype=object), P_OK), TypeError, r"dtype object"),
    (lambda: ROBOT.ik(R_OK > 0, P_OK), TypeError, r"`R` must be a real numeric array, got dtype bool"),
    (lambda: ROBOT.ik([[1, 0, 0], [0, 1]], P_OK), TypeError, r"`R` must be a numeric array"),
    (lambda: ROBOT.ik(np.zeros((0, 3, 3)), np.zeros((1, 3))), ValueError, r"holds 0 poses"),
    (lambda: ROBOT.ik(R_OK, P_OK, on_invalid="skip"), ValueError, r"`on_invalid` must be"),
    (lambda: ROBOT.ik(-R_OK, P_OK, project_rotation=True), ValueError, r"det = -1"),
    (lambda: ROBOT.ik(np.stack([T_OK, T_OK + np.eye(4)[3] * 0.5])), ValueError,
     r"`T\[1\]` must be homogeneous"),
    (lambda: ROBOT.ik(np.stack([R_OK] * 2), np.stack([P_OK, [0, np.inf, 0]])), ValueError,
     r"p\[1, 1\] is inf"),
    (lambda: geoik.Kinematics(2 * ROBOT.kin.H, ROBOT.kin.P), ValueError,
     r"`H\[:, 0\]` must be a unit vector, but its norm is 2"),
    (lambda: geoik.Kinematics(ROBOT.kin.H, ROBOT.kin.P * np.nan), ValueError, r"`P` must be finite"),
    (lambda: ROBOT.ik(R_OK, P_OK, threads=0), ValueError, r"`threads` must be a positive"),
    (lambda: ROBOT.ik(R_OK, P_OK, threads=1.5), ValueError, r"`threads` must be a positive"),
    (lambda: ROBOT.ik(R_OK * 1.1, np.array(P_OK)), ValueError, r"R is not a rotation matrix"),
    (lambda: ROBOT.ik(R_OK, np.array([np.nan, 0.0, 0.0])), ValueError, r"`p` must be finite"),
    (lambda: ROBOT.fk(np.zeros((4, 7))), ValueError, r"Expected `q` to have shape \(6,\) or \(N, 6\)"),
])
def test_bad_input(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_accepted_input_forms_give_the_same_answer():
    Q = ROBOT.ik(R_OK, P_OK).q
    np.testing.assert_array_equal(ROBOT.ik(R_OK.tolist(), tuple(P_OK)).q, Q)  # lists, tuples
    np.testing.assert_array_equal(ROBOT.ik(np.asfortranarray(R_OK), P_OK).q, Q)  # Fortran order
    wide = np.zeros((3, 6))
    wide[:, ::2] = R_OK
    np.testing.assert_array_equal(ROBOT.ik(wide[:, ::2], P_OK).q, Q)  # non-contiguous
    q_int = ROBOT.fk(np.array([0, 1, 0, 1, 0, 1]))  # integers are converted
    np.testing.assert_array_equal(q_int[1], ROBOT.fk(np.array([0.0, 1, 0, 1, 0, 1]))[1])
    # float32 is converted to float64: the same answer as float64 of the same values.
    R32, p32 = R_OK.astype(np.float32), P_OK.astype(np.float32)
    np.testing.assert_array_equal(ROBOT.ik(R32, p32, project_rotation=True).q,
                                  ROBOT.ik(R32.astype(float), p32.astype(float),
                                           project_rotation=True).q)


def test_empty_stacks_give_empty_results():
    sol = ROBOT.ik(np.zeros((0, 3, 3)), np.zeros((0, 3)))
    assert sol.q.shape == (0, 8, 6) and sol.is_ls.shape == (0, 8) and sol.valid.shape == (0,)
    R, p = ROBOT.fk(np.zeros((0, 6)))
    assert R.shape == (0, 3, 3) and p.shape == (0, 3)


def test_on_invalid_nan_loses_only_the_bad_poses():
    q = np.random.default_rng(8).uniform(-np.pi, np.pi, (6, 6))
    R, p = ROBOT.fk(q)
    good = ROBOT.ik(R, p)
    R_bad, p_bad = R.copy(), p.copy()
    R_bad[1, 2, 0] = np.nan          # non-finite rotation entry
    p_bad[3, 0] = -np.inf            # non-finite position
    R_bad[4] *= 1.001                # not a rotation
    sol = ROBOT.ik(R_bad, p_bad, on_invalid="nan")
    bad = [1, 3, 4]
    assert sol.valid.tolist() == [True, False, True, False, False, True]
    assert np.isnan(sol.q[bad]).all() and sol.is_ls[bad].all()
    ok = [0, 2, 5]
    np.testing.assert_array_equal(sol.q[ok], good.q[ok])
    np.testing.assert_array_equal(sol.is_ls[ok], good.is_ls[ok])
    with pytest.raises(ValueError, match=r"`R` must be finite, but R\[1, 2, 0\] is nan"):
        ROBOT.ik(R_bad, p_bad)
    # Homogeneous transforms: a bad last row marks only that pose.
    T = np.zeros((2, 4, 4))
    T[:, :3, :3], T[:, :3, 3], T[:, 3, 3] = R[:2], p[:2], 1.0
    T[0, 3, 1] = 0.1
    assert ROBOT.ik(T, on_invalid="nan").valid.tolist() == [False, True]
    # A single pose follows the same rule.
    assert not ROBOT.ik(R_bad[1], p_bad[1], on_invalid="nan").valid


def test_project_rotation_repairs_drift_only_on_request():
    rng = np.random.default_rng(9)
    R_drift = R_OK + 1e-4 * rng.normal(size=(3, 3))
    with pytest.raises(ValueError, match="not a rotation matrix"):
        ROBOT.ik(R_drift, P_OK)
    sol = ROBOT.ik(R_drift, P_OK, project_rotation=True)
    U, _, Vt = np.linalg.svd(R_drift)
    np.testing.assert_allclose(sol.q, ROBOT.ik(U @ Vt, P_OK).q, atol=1e-12)
    # The projection is the nearest rotation: close to the one that drifted.
    R_ik, _ = ROBOT.fk(sol.q[~sol.is_ls])
    assert np.abs(R_ik - R_OK).max() < 1e-3


def test_the_library_never_prints(capfd):
    q = np.random.default_rng(10).uniform(-np.pi, np.pi, (50, 6))
    R, p = ROBOT.fk(q)
    ROBOT.ik(R, p)
    ROBOT.ik(R * 2, p, on_invalid="nan")
    ROBOT.ik(R[0], p[0] * 10)
    geoik.sp3([1, 0, 0], [5, 0, 0], [0, 0, 1], 0.1)
    with pytest.raises(ValueError):
        ROBOT.ik(R * 2, p)
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    import pathlib
    for path in pathlib.Path(geoik.__file__).parent.glob("*.py"):  # evaluation/ may print
        assert "print(" not in path.read_text(), path.name
