"""Robot.ik's one-pose call (bindings/fast_ik.hpp): robot.ik is a builtin that solves a valid
float64 pose in C++ and hands everything else to the checked Python method, so both give the
same answers and the same errors."""

import gc
import weakref

import numpy as np
import pytest

import geoik
from geoik.results import IKSolutions


@pytest.fixture(scope="module", params=["ur5e", "kuka_kr6_r900", "aubo_i5", "fanuc_crx10ia"])
def robot(request):  # exact UR, exact spherical, near, general 6R
    return geoik.robot(request.param)


def _pose(robot, seed=0):
    q = np.random.default_rng(seed).uniform(-np.pi, np.pi, 6)
    R, p = robot.fk(q)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return q, R, p, T


def test_the_builtin_gives_the_checked_paths_bits(robot):
    assert type(robot).ik is geoik.Robot.ik and robot.ik is not geoik.Robot.ik
    for seed in range(20):
        _, R, p, T = _pose(robot, seed)
        fast, checked = robot.ik(R, p), geoik.Robot.ik(robot, R, p)
        assert type(fast) is IKSolutions and fast.q.shape == (robot.max_solutions, 6)
        np.testing.assert_array_equal(fast.q, checked.q)
        np.testing.assert_array_equal(fast.is_ls, checked.is_ls)
        np.testing.assert_array_equal(robot.ik(T).q, fast.q)
        np.testing.assert_array_equal(robot.ik(T).is_ls, fast.is_ls)


def test_options_and_other_inputs_take_the_checked_path(robot):
    q, R, p, T = _pose(robot)
    full = robot.ik(R, p)
    if robot.family.name == "general_6r":  # rows are solutions, not branches
        with pytest.raises(ValueError, match="branch"):
            robot.ik(R, p, branch=3)
    else:
        np.testing.assert_array_equal(robot.ik(R, p, branch=3).q, full.q[3])
    np.testing.assert_array_equal(robot.ik(R.tolist(), p.tolist()).q, full.q)  # lists
    np.testing.assert_allclose(robot.ik(R.astype(np.float32), p.astype(np.float32)).q.shape,
                               full.q.shape)
    stack = robot.ik(R[None], p[None])
    np.testing.assert_array_equal(stack.q[0], full.q)
    with pytest.raises(ValueError, match="finite"):
        robot.ik(R, np.array([np.nan, 0.0, 0.0]))
    with pytest.raises(ValueError, match="rotation"):
        robot.ik(2 * R, p)
    with pytest.raises(ValueError, match="on_invalid"):
        robot.ik(R, p, on_invalid="ignore")
    T_bad = T.copy()
    T_bad[3, 0] = 1.0
    with pytest.raises(ValueError):
        robot.ik(T_bad)
    with pytest.raises(TypeError):
        robot.ik()


def test_a_temporary_robot_lives_through_its_call_and_is_collected():
    kin = geoik.robot("ur5e").kin
    _, R, p, _ = _pose(geoik.robot("ur5e"))
    np.testing.assert_array_equal(geoik.Robot(kin).ik(R, p).q, geoik.robot("ur5e").ik(R, p).q)
    r = geoik.Robot(kin)
    alive = weakref.ref(r)
    del r
    gc.collect()  # the robot and its ik hold each other: the collector frees both
    assert alive() is None


@pytest.mark.parametrize("name", ["kuka_iiwa14", "franka_panda"])  # SRS, the search over q7
def test_ik_closest_of_one_pose_goes_to_cpp_in_one_step(monkeypatch, name):
    # One valid float64 pose and seed, the default metric and weights: closest_one (the SRS
    # solver's, the search's), with the checked path's bits, shapes and dtypes (the checked
    # path itself taken by weights=).
    robot = geoik.robot(name)
    rng = np.random.default_rng(3)
    lo, hi = robot.limits.T
    cases = []
    for _ in range(12):
        q = rng.uniform(lo, hi)
        R, p = robot.fk(q)
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, p
        cases.append((R, p, T, np.clip(q + rng.normal(0.0, 0.3, 7), lo, hi)))
    checked = [robot.ik_closest(R, p, q_seed=s, weights=np.ones(7)) for R, p, _, s in cases]
    import geoik.seven_dof as seven_dof

    def no_checks(*args, **kwargs):
        raise AssertionError("the one-step call ran the Python checks")

    monkeypatch.setattr(seven_dof.lim, "check_weights", no_checks)
    for (R, p, T, s), want in zip(cases, checked):
        for got in (robot.ik_closest(R, p, q_seed=s), robot.ik_closest(T, q_seed=s)):
            assert type(got) is type(want) and got.locked_joint == want.locked_joint
            assert want.locked_joint == (-1 if robot.family is not None else 6)
            for a, b in zip(got[:5], want[:5]):
                assert a.shape == b.shape and a.dtype == b.dtype
                np.testing.assert_array_equal(a, b)
    monkeypatch.undo()
    R, p, T, s = cases[0]
    np.testing.assert_array_equal(robot.ik_closest(R.tolist(), p.tolist(), q_seed=s.tolist()).q,
                                  checked[0].q)  # lists: the checked path
    with pytest.raises(ValueError, match="q_seed"):
        robot.ik_closest(R, p, q_seed=s[:6])
    with pytest.raises(ValueError, match="q_seed"):
        robot.ik_closest(R, p, q_seed=np.where(np.arange(7) == 2, np.nan, s))
    with pytest.raises(ValueError, match="rotation"):
        robot.ik_closest(2 * R, p, q_seed=s)
    with pytest.raises(ValueError, match="metric"):
        robot.ik_closest(R, p, q_seed=s, metric="max")
