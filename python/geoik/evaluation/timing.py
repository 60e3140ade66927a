"""Python timing of every solver through its own call, on inputs prepared beforehand (METHOD
says how; the report prints it)."""

import gc
import os
import time

import numpy as np

from .. import reference

RUNS = 9
SINGLE = 1000    # poses timed one per call, the same for every solver
REFERENCE = 50   # the NumPy reference takes ~0.6 ms a pose: timed once, on its own

METHOD = (
    "The clock covers each solver's native call and nothing else: geoik's Robot.ik(R, p) on "
    "NumPy slices, and each peer's own call on inputs its adapter built before the clock starts "
    "(frame mapping, 4x4 matrices, the Python types the call takes); answers are left as the "
    "call returns them. Stacks: geoik's stacked call and EAIK's batched one, on the same poses "
    "and thread counts. The solvers take turns within each run (A, B, C, ..., then again) on the "
    "same poses, so a busy machine slows all alike; a figure is the median over the runs of the "
    "run's time / poses, the garbage collector paused while the clock runs (as timeit does). "
    "What the adapters add (mapping, building the input, converting the answers: the path the "
    "accuracy rows judge) is timed in the same runs and reported apart.")


def _loop(call, args):
    return lambda: [call(*a) for a in args]


def _row(solver, mode, threads, poses, measures, fn):
    return {"solver": solver, "mode": mode, "threads": threads, "poses": poses,
            "measures": measures, "fn": fn}


def _rows(robot, found, R, p, single):
    """The timed cases: mode "single" (one pose per call), "stack" or "adapter"."""
    m, n = min(single, len(p)), len(p)
    one = [(R[i], p[i]) for i in range(m)]  # sliced beforehand: the time is the call's
    rows = [_row("geoik", "single", 1, m, "Robot.ik(R, p), R (3, 3) and p (3,) NumPy arrays",
                 _loop(robot.ik, one))]
    rows += [_row(peer.name, "single", 1, m, f"{peer.call}, {peer.inputs_note}",
                  _loop(peer.native, peer.inputs(R[:m], p[:m]))) for peer in found]
    cores = os.cpu_count() or 1
    for k in sorted({1, cores}):
        rows.append(_row("geoik", "stack", k, n, f"Robot.ik(R, p, threads={k}), R (N, 3, 3) "
                         "and p (N, 3) NumPy arrays",
                         lambda k=k: robot.ik(R, p, threads=k)))
        for peer in found:
            if hasattr(peer, "native_batch"):
                poses = peer.batch_inputs(R, p)
                rows.append(_row(peer.name, "stack", k, n, f"{peer.batch_call} with threads={k}, "
                                 f"{peer.inputs_note}",
                                 lambda f=peer.native_batch, poses=poses, k=k: f(poses, k)))
    rows += [_row(peer.name, "adapter", 1, m, "the adapter's ik(R, p) in geoik's frames: "
                  "inputs built and mapped, the native call, answers converted to (Q, is_ls)",
                  _loop(peer.ik, one)) for peer in found]
    return rows


def _seconds(fn):
    gc.disable()
    try:
        t = time.perf_counter()
        fn()
        return time.perf_counter() - t
    finally:
        gc.enable()


def interleaved(rows, runs):
    """Each row's fn (a call over its r["poses"] poses) timed in turn within each of `runs`
    runs, after one warm-up call each; sets r["ns"], the median run's time per pose, and
    drops fn."""
    for r in rows:
        r["fn"]()  # warm-up: first calls allocate and fill caches
    seconds = [[] for _ in rows]
    for _ in range(runs):
        for r, s in zip(rows, seconds):
            s.append(_seconds(r["fn"]))
    for r, s in zip(rows, seconds):
        del r["fn"]
        r["ns"] = float(np.median(s)) / r["poses"] * 1e9


def timing(robot, found, R, p, single=SINGLE, runs=RUNS):
    """Rows {solver, mode, threads, poses, measures, ns (per pose), ...} for geoik and the
    peers `found` on the poses R (N, 3, 3), p (N, 3), measured as METHOD says."""
    rows = _rows(robot, found, R, p, single)
    interleaved(rows, runs)
    ours = {(r["mode"], r["threads"]): r["ns"] for r in rows if r["solver"] == "geoik"}
    native = {r["solver"]: r["ns"] for r in rows if r["mode"] == "single"}
    for r in rows:
        if r["mode"] == "adapter":
            r["adapter_adds_ns"] = r["ns"] - native[r["solver"]]
        else:
            r["over_geoik"] = r["ns"] / ours[(r["mode"], r["threads"])]

    if not (robot.family.name == "ur" and robot.exact):  # the reference solves UR form only
        return {"runs": runs, "method": METHOD, "rows": rows}
    kin = reference.Kinematics(robot.kin.H, robot.kin.P, robot.kin.R_6T)
    k = min(REFERENCE, len(p))
    fn = _loop(lambda R_i, p_i: reference.ur_ik(kin, R_i, p_i), [(R[i], p[i]) for i in range(k)])
    ns = _seconds(fn) / k * 1e9
    rows.append({"solver": "NumPy reference", "mode": "single", "threads": 1, "poses": k,
                 "measures": "geoik.reference.ur_ik(kin, R, p), pure NumPy; one run, not "
                 "interleaved", "ns": ns, "over_geoik": ns / ours[("single", 1)]})
    return {"runs": runs, "method": METHOD, "rows": rows}
