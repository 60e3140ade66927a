"""Scale and concurrency: a large stack costs little more memory than its output, and calls
from several Python threads at once give the serial results."""

import threading
import tracemalloc

import numpy as np

import geoik

ROBOT = geoik.robot("ur10e")


def test_a_large_stack_needs_little_more_than_its_output():
    # NumPy reports its allocations to tracemalloc, the module's outputs included.
    n = 200_000
    R, p = ROBOT.fk(np.random.default_rng(12).uniform(-np.pi, np.pi, (n, 6)))
    output = n * 8 * 6 * 8 + n * 8  # q float64 and is_ls bool
    for kwargs in ({}, {"on_invalid": "nan"}):
        tracemalloc.start()
        sol = ROBOT.ik(R, p, **kwargs)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        assert sol.q.shape == (n, 8, 6)
        # Measured: 1.00 x output plus the finiteness masks (~9 bytes a pose).
        assert peak < 1.1 * output, f"{kwargs}: peak {peak / output:.3f} x output"
        del sol


def test_threads_give_the_serial_results():
    rng = np.random.default_rng(13)
    stacks = [ROBOT.fk(rng.uniform(-np.pi, np.pi, (5_000, 6))) for _ in range(8)]
    serial = [ROBOT.ik(R, p) for R, p in stacks]
    results = [None] * len(stacks)

    def work(i):
        for _ in range(3):  # repeat so the calls overlap
            results[i] = ROBOT.ik(*stacks[i])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(stacks))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for mine, theirs in zip(results, serial):
        np.testing.assert_array_equal(mine.q, theirs.q)
        np.testing.assert_array_equal(mine.is_ls, theirs.is_ls)


def test_threads_argument_splits_a_stack_without_changing_it():
    R, p = ROBOT.fk(np.random.default_rng(14).uniform(-np.pi, np.pi, (20_000, 6)))
    one = ROBOT.ik(R, p, threads=1)
    for threads in (2, 3, None):
        sol = ROBOT.ik(R, p, threads=threads)
        np.testing.assert_array_equal(sol.q, one.q)
        np.testing.assert_array_equal(sol.is_ls, one.is_ls)


def test_one_pose_fast_path_is_the_stack_path():
    # A float64 (3, 3), (3,) pose is solved without the NumPy checks; same answer, and
    # anything it declines (bad values, other dtypes, views) still gets the full treatment.
    # The one-pose path runs the pose's 8 branches on SIMD lanes; the stack path one pose a
    # lane: the same bits, pose by pose.
    R, p = ROBOT.fk(np.random.default_rng(15).uniform(-np.pi, np.pi, (200, 6)))
    stacked = ROBOT.ik(R, p)
    for i in range(200):
        single = ROBOT.ik(R[i], p[i])
        assert single.q.tobytes() == stacked.q[i].tobytes()
        np.testing.assert_array_equal(single.is_ls, stacked.is_ls[i])
    wide = np.zeros((3, 6))
    wide[:, ::2] = R[0]
    np.testing.assert_array_equal(ROBOT.ik(wide[:, ::2], p[0]).q, ROBOT.ik(R[0], p[0]).q)
