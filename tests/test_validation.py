"""Bad input gets a clear TypeError or ValueError naming the argument, never a crash or NaN."""

import numpy as np
import pytest

import geoik

ROBOT = geoik.robot("ur5e")
R_OK, P_OK = ROBOT.fk(np.full(6, 0.4))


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
