"""The evaluation of the seed, reproduced and extended: accuracy, singular and unreachable
poses, timing, and the same measures for other solvers, as one JSON-ready dict.

Rules (the same for every solver, all measured with geoik's forward kinematics):
- A solution "claims exact" unless its solver flags it least-squares (ur-analytic-ik flags
  nothing: all its solutions claim exact).
- Joint error: Euclidean norm of the wrapped difference between the generating q and the
  solver's closest solution. Success: that error is below SUCCESS_TOL.
- Pose error of a solution: position error (m) and orientation error (rad, the angle of
  R_ik^T R, from atan2) of its forward kinematics.
- Valid: a solution reproduces the pose within VALID_TOL (m and rad). Exact but flagged
  least-squares: flagged, yet within EXACT_TOL. Wrong: claims exact, but misses by more than
  VALID_TOL. NaN: a returned solution with a non-finite angle.
The tolerances are in rules.py, which the calibrated-arm part (calibrated.py) shares.
"""

import os
import platform
import time

import numpy as np

from .. import __version__, metrics
from ..paths import line
from ..poses import transform
from ..presets import preset_info, robot as preset, robots, sample_q
from . import microbench, peers, posesets
from .calibrated import calibrated
from .isa import isa_timing
from .rules import EXACT_TOL, SUCCESS_TOL, VALID_TOL, summary
from .timing import timing

SIMULATOR = [  # the seed's UR simulator readings (UR5e): q (deg), tool position (mm)
    ([0, 0, 0, 0, 0, 0], [-817.2, -232.9, 62.8]),
    ([90, 90, 90, 90, 90, 90], [133.3, 292.5, -162.9]),
    ([10, 20, 30, 40, 50, 60], [-509.12, -290.14, -359.6]),
]


class Solver:
    """A solver under evaluation: solve(R (N,3,3), p (N,3)) -> Q (N, M, dof) padded with NaN
    rows, flagged (N, M), returned (N, M) (False on padding)."""

    def __init__(self, name, version, solve_one=None, solve_stack=None, dof=6):
        self.name, self.version = name, version
        self.solve_one, self.solve_stack, self.dof = solve_one, solve_stack, dof

    def solve(self, R, p):
        if self.solve_stack is not None:
            Q, is_ls = self.solve_stack(R, p)
            # a row that holds no solution (NaN, flagged: the general 6R method's rows past
            # its count) is padding, not an answer
            return Q, is_ls, ~(np.isnan(Q).all(-1) & is_ls)
        sols = [self.solve_one(R[i], p[i]) for i in range(len(p))]
        m = max([len(Q) for Q, _ in sols] + [1])
        Q = np.full((len(p), m, self.dof), np.nan)
        flagged = np.zeros((len(p), m), dtype=bool)
        returned = np.zeros((len(p), m), dtype=bool)
        for i, (Q_i, ls_i) in enumerate(sols):
            k = len(Q_i)
            Q[i, :k], returned[i, :k] = Q_i, True
            if ls_i is not None:
                flagged[i, :k] = ls_i
        return Q, flagged, returned


def solvers(robot):
    """geoik and every importable peer, bound to robot; and {peer: why it is missing}."""
    found, missing = peers.available(robot)
    out = [Solver("geoik", __version__, solve_one=robot.ik, solve_stack=robot.ik)]
    out += [Solver(p.name, p.version, solve_one=p.ik) for p in found]
    return out, found, missing


def _errors(robot, R, p, Q, returned):
    pos, ori = metrics.pose_errors(robot.fk, Q, R, p)
    err = np.fmax(pos, ori)
    finite = returned & np.all(np.isfinite(Q), axis=-1)
    return pos, ori, err, finite


def accuracy(robot, solver, q):
    """Round trip on generating joint vectors q (N, 6). Returns (summary dict, raw arrays)."""
    R, p = robot.fk(q)
    Q, flagged, returned = solver.solve(R, p)
    pos, ori, err, finite = _errors(robot, R, p, Q, returned)
    _, joint = metrics.closest(np.where(finite[..., None], Q, np.nan), q)
    claims = finite & ~flagged
    raw = {"joint": joint, "position": pos[claims], "orientation": ori[claims]}
    return {
        "poses": int(len(q)),
        "success": float(np.mean(joint < SUCCESS_TOL)),
        "solutions_per_pose": float(returned.sum() / len(q)),
        "joint": summary(joint),
        "position": summary(raw["position"]),
        "orientation": summary(raw["orientation"]),
        "wrong": int(np.sum(claims & (err > VALID_TOL))),
        "nan": int(np.sum(returned & ~finite)),
    }, raw


def boundary(robot, solver, s):
    """Behaviour on one PoseSet (singular, or beyond the reach when s.q is None)."""
    Q, flagged, returned = solver.solve(s.R, s.p)
    pos, ori, err, finite = _errors(robot, s.R, s.p, Q, returned)
    claims = finite & ~flagged
    out = {
        "poses": int(len(s.p)),
        "answered": int(np.sum(finite.any(axis=1))),
        "valid": int(np.sum((finite & (err <= VALID_TOL)).any(axis=1))),
        "exact_flagged_ls": int(np.sum(finite & flagged & (err <= EXACT_TOL))),
        "wrong": int(np.sum(claims & (err > VALID_TOL))),
        "nan": int(np.sum(returned & ~finite)),
    }
    if s.q is None:
        # Best answer among those that keep the orientation: no such solution can be
        # closer than the gap (posesets.beyond), so the ratio is >= 1 and 1 is optimal.
        keeps = finite & (ori <= VALID_TOL)
        best = np.where(keeps, pos, np.inf).min(axis=1)
        ratio = best[np.isfinite(best)] / s.gap
        out["gap"] = s.gap
        out["kept_orientation"] = int(np.isfinite(best).sum())
        out["best_over_gap"] = summary(ratio)
    return out


# The seed's path figure: a straight line between two poses of the UR5e.
PATH_ENDS = (np.array([0.2, -1.0, 1.4, -0.4, 1.2, 0.3]), np.array([1.6, -1.8, 0.6, -1.5, -0.8, 2.9]))


def straight_line_path(robot, n=300):
    """All 8 solutions along the straight line between the poses of PATH_ENDS: s (n,), the
    joints of each branch unwrapped along the path (n, 8, 6), their flags (n, 8)."""
    T0, T1 = (transform(*robot.fk(q)) for q in PATH_ENDS)
    P = line(T0, T1, n)
    Q, is_ls = robot.ik(P[:, :3, :3], P[:, :3, 3])
    return {"s": np.linspace(0, 1, n), "Q": np.unwrap(Q, axis=0), "is_ls": is_ls}


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            names = [line.split(":", 1)[1].strip() for line in f if line.startswith("model name")]
        cpu = names[0] if names else cpu
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "numpy": np.__version__, "system": platform.platform()}


def evaluate(name="ur5e", n=10_000, seed=0, bench=None, bench_repetitions=5,
             bench_min_time=0.2, progress=lambda stage, done, total: None):
    """Runs the evaluation for the preset `name`. Returns (results dict, raw error arrays).

    progress(stage, done, total) is called as each stage starts."""
    robot = preset(name)
    solver_list, found, missing = solvers(robot)
    sets, not_made = posesets.boundary_sets(robot, max(n // 10, 10), seed + 2)
    total = len(solver_list) + len(sets) + 6  # seed checks, presets, sets, calibrated, 3 timings
    count = iter(range(total))

    def stage(text):
        progress(text, next(count), total)

    results = {"robot": name, "n": n, "seed": seed, "machine": machine(),
               "tolerances": {"success": SUCCESS_TOL, "valid": VALID_TOL, "exact": EXACT_TOL}}

    stage("seed checks")
    ur5e = preset("ur5e")
    results["simulator"] = [{"q_deg": q, "p_mm": (ur5e.fk(np.deg2rad(q))[1] * 1000).tolist(),
                             "simulator_mm": p_mm} for q, p_mm in SIMULATOR]
    results["family"] = {"name": robot.family.name, "exact": bool(robot.exact),
                         "bit_names": list(robot.family.bit_names)}
    Q0, ls0 = robot.ik(*robot.fk(np.zeros(6)))
    results["zero_pose"] = {"Q": Q0.tolist(), "is_ls": ls0.tolist()}

    results["solvers"] = {s.name: s.version for s in solver_list}
    results["missing_peers"] = missing
    q_mapping = sample_q(robot, 100, np.random.default_rng(seed + 1))
    results["mapping_error"] = {p.name: float(p.mapping_error(q_mapping)) for p in found}

    q = sample_q(robot, n, np.random.default_rng(seed))  # within the joint limits
    results["accuracy"], raw = {}, {}
    for s in solver_list:
        stage(f"accuracy: {s.name}")
        results["accuracy"][s.name], raw[s.name] = accuracy(robot, s, q)

    stage("accuracy: every preset")
    geoik_only, no_family = {}, {}
    for other in robots():
        try:
            r = preset(other)
        except ValueError:
            info = preset_info(other)
            no_family[other] = f"no family yet (nearest {info.nearest}, gap {info.gap:.3g})"
            continue
        q_other = sample_q(r, n, np.random.default_rng(seed))
        geoik_only[other], _ = accuracy(r, Solver("geoik", "", solve_stack=r.ik), q_other)
    results["presets"] = geoik_only
    results["presets_without_family"] = no_family

    results["boundary"] = {}
    results["boundary_not_made"] = not_made
    for s_set in sets:
        stage(f"boundary: {s_set.name}")
        results["boundary"][s_set.name] = {s.name: boundary(robot, s, s_set)
                                           for s in solver_list}

    stage("calibrated arm")
    if preset_info(name).kind == "dh":
        results["calibrated"] = calibrated(name, n=max(n // 5, 10), n_sets=max(n // 30, 10),
                                           seed=seed + 3)
    else:
        results["calibrated"] = None
        results["calibrated_skipped"] = ("a URDF preset: the calibrated-arm part perturbs "
                                         "UR's DH table")

    raw["path"] = straight_line_path(robot)
    stage("timing: Python")
    R, p = robot.fk(q)
    results["timing_python"] = timing(robot, found, R, p)
    stage("timing: instruction sets")
    results["timing_isa"] = isa_timing(name, seed)

    exe = microbench.find(bench)
    stage("timing: C++ microbenchmark" if exe else "timing: C++ microbenchmark not built")
    if exe:
        times, context = microbench.run(exe, bench_repetitions, bench_min_time)
        results["timing_cpp"] = {"executable": os.path.relpath(exe), "ns": times,
                                 "measures": {k: microbench.measures(k) for k in times},
                                 "context": {k: context.get(k) for k in (
                                     "host_name", "num_cpus", "mhz_per_cpu",
                                     "library_build_type", "date")}}
    else:
        results["timing_cpp"] = None
    return results, raw


ALL_N = 2000         # `--robot all`: random joint vectors per arm
ALL_TIMED = 200      # poses timed one per call, per solver and arm
ALL_RUNS = 3


def _preset_row(name, n, seed, timed, runs):
    """One preset's row of evaluate_all."""
    info = preset_info(name)
    row = {"robot": name, "maker": info.maker, "kind": info.kind, "family": info.family,
           "exact": info.exact, "nearest": info.nearest, "gap": info.gap}
    if info.family is None:
        row["note"] = "no family yet"
        return row
    robot = preset(name)
    solver_list, found, missing = solvers(robot)
    row["missing_peers"] = missing
    q = sample_q(robot, n, np.random.default_rng(seed))
    row["mapping_error"] = {p.name: float(p.mapping_error(q[:100])) for p in found}
    row["solvers"] = {}
    for s in solver_list:
        a, _ = accuracy(robot, s, q)
        worst = [a[k]["max"] for k in ("position", "orientation") if a[k]["max"] is not None]
        row["solvers"][s.name] = {"success": a["success"], "worst_exact": max(worst, default=None),
                                  "wrong": a["wrong"], "nan": a["nan"],
                                  "exact_flagged_ls": 0, "singular_nan": 0,
                                  "singular_wrong": 0}
    sets, row["sets_not_made"] = posesets.boundary_sets(robot, max(n // 10, 10), seed + 2)
    row["sets"] = [s.name for s in sets]
    for s_set in sets:
        for s in solver_list:
            b = boundary(robot, s, s_set)
            r = row["solvers"][s.name]
            r["exact_flagged_ls"] += b["exact_flagged_ls"]
            r["singular_nan"] += b["nan"]
            r["singular_wrong"] += b["wrong"]
    R, p = robot.fk(q[:timed])
    for t in timing(robot, found, R, p, single=timed, runs=runs)["rows"]:
        if t["mode"] == "single" and t["solver"] in row["solvers"]:
            row["solvers"][t["solver"]]["ns_per_pose"] = t["ns"]
    return row


def evaluate_all(n=ALL_N, seed=0, progress=lambda stage, done, total: None, timed=ALL_TIMED,
                 runs=ALL_RUNS):
    """Every preset, one row each (evaluate's measures, condensed): family and fit; per
    solver (geoik and each peer that solves the arm) the share of generating q recovered,
    the worst pose error of a solution claimed exact, wrong and NaN answers; on the arm's
    singular and beyond-reach sets (posesets.boundary_sets) exact solutions flagged
    least-squares, NaN and wrong; Python time per pose, one pose per call (the first `timed`
    poses, median of `runs` interleaved runs). A preset no family solves gets a row saying so.
    Returns the results dict."""
    names = robots()
    t0 = time.perf_counter()
    rows = []
    for i, name in enumerate(names):
        progress(name, i, len(names))
        rows.append(_preset_row(name, n, seed, timed, runs))
    return {"robot": "all", "n": n, "seed": seed, "machine": machine(),
            "tolerances": {"success": SUCCESS_TOL, "valid": VALID_TOL, "exact": EXACT_TOL},
            "seconds": time.perf_counter() - t0, "rows": rows}
