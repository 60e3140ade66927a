"""The compiled spherical-wrist solver against the NumPy reference (geoik.reference), which
derives the wrist by Subproblem 2 where the solver uses the cone form of Subproblem 4: on
random poses of three makers' arms and beyond reach, the same solutions as sets and the same
least-squares flags."""

import os

import numpy as np
import pytest

import geoik
from geoik import reference as ref
from geoik.metrics import wrapped

URDF_DIR = os.path.join(os.path.dirname(geoik.__file__), "data", "urdf")


@pytest.mark.parametrize("name", ["kuka_kr6_r900", "abb_irb120", "puma560"])
def test_agrees_with_the_reference(name):
    robot = geoik.Robot.from_urdf(os.path.join(URDF_DIR, name + ".urdf"))
    kin = ref.Kinematics(robot.kin.H, robot.kin.P, robot.kin.R_6T)
    rng = np.random.default_rng(50)
    q = rng.uniform(-np.pi, np.pi, size=(300, 6))
    R, p = robot.fk(q)
    p[::3] *= 3.0  # every third pose beyond reach
    sol = robot.ik(R, p)
    for i in range(len(q)):
        Q_ref, ls_ref = ref.spherical_two_parallel_ik(kin, R[i], p[i])
        assert (sol.is_ls[i] == ls_ref).all(), i
        # Every reference solution is one of the solver's in the same shoulder and elbow
        # group (4 b1 + 2 b3 + {0, 1}), and the other way round.
        for b in range(8):
            group = slice(b - b % 2, b - b % 2 + 2)
            d = np.abs(wrapped(sol.q[i, group] - Q_ref[b])).max(-1)
            e = np.abs(wrapped(Q_ref[group] - sol.q[i, b])).max(-1)
            assert d.min() <= 1e-9 and e.min() <= 1e-9, (i, b, d, e)
