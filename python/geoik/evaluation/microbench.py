"""Runs the C++ microbenchmark (bench/geoik_bench, Google Benchmark) and reads its JSON."""

import json
import os
import subprocess
import tempfile
from pathlib import Path

# Where scripts/setup.sh builds it, relative to the repository root (or the working directory).
DEFAULT_PATHS = ("build/bench/bench/geoik_bench",)

# What each benchmark of bench/bench.cpp times, per item (its template argument aside). Each
# cycles through 1024 precomputed random problems (the UR5e's; the spherical ones the same
# joint vectors on the KUKA KR 6 R900); no Python involved.
MEASURES = {
    "BM_sp1": "sp1, one subproblem",
    "BM_sp3": "sp3, one subproblem",
    "BM_sp4": "sp4, one subproblem",
    "BM_fwdkin": "fwdkin, one joint vector",
    "BM_fk_plain": "the yardstick: the same arm's FK in plain C++ (arrays, glibc sin and cos), "
                   "one joint vector",
    "BM_ur_ik": "URSolver::solve, one pose, all 8 solutions (its branches on SIMD lanes)",
    "BM_ur_ik_stack": "URSolver::solve(n, ...) (SIMD, one pose a lane) on a stack of 1024 poses, "
                      "all 8 solutions; per pose",
    "BM_ur_ik_branch": "URSolver::solve_branch, one pose, one branch",
    "BM_ur_ik_branch_stack": "URSolver::solve(n, ..., branch) (SIMD) on a stack of 1024 poses, "
                             "one branch; per pose",
    "BM_ur_ik_calibrated": "NearFamilySolver<URFamily, double>, one pose of a calibrated UR5e, "
                           "all 8 refined to 1e-12 of its size",
    "BM_spherical_ik": "SphericalTwoParallelSolver::solve, one KUKA KR 6 pose, all 8 solutions",
    "BM_spherical_ik_stack": "SphericalTwoParallelSolver::solve(n, ...) (SIMD) on a stack of "
                             "1024 KUKA KR 6 poses, all 8 solutions; per pose",
    "BM_three_parallel_ik": "ThreeParallelSolver::solve, one pose of a UR5e with axes 5 and 6 "
                            "apart (SP6), all 8 solutions",
    "BM_three_parallel_ik_stack": "ThreeParallelSolver::solve(n, ...) on a stack of 1024 "
                                  "poses, all 8 solutions; per pose",
    "BM_srs_ik": "SRSSolver::solve, one KUKA iiwa 14 pose and SEW angle, all 8 solutions "
                 "(256-bit lanes)",
    "BM_srs_ik_512": "SRSSolver::solve<64>, the same on one pass of 512-bit lanes",
    "BM_srs_ik_stack": "SRSSolver::solve(n, ...) on a stack of 1024 iiwa 14 poses; per pose",
    "BM_srs_closest": "SRSSolver::closest, the solution within limits nearest a seed over the "
                      "self-motion (psi sampled at K values, each branch bisected beside folds "
                      "and fast turns, then Brent's search); K",
    "BM_sew_search_panda": "SewSearch::solve, one Franka Panda pose and SEW angle: every "
                           "solution, by a search over q7",
    "BM_sew_closest_panda": "SewSearch::closest, the Panda's solution within limits nearest a "
                            "seed over q7 (72 samples, bisection, Brent's search)",
    "BM_general_6r_ik": "General6R::solve, every solution of a random 6R arm (24x24 "
                        "eigenproblem, back-substitution, refinement); per pose",
}


def measures(name):
    """What the benchmark `name` (e.g. "BM_ur_ik<float>") times, with its scalar type."""
    base, _, scalar = name.partition("<")
    text = MEASURES.get(base, "(not described)")
    return f"{text}, {scalar.rstrip('>')}" if scalar else text


def find(path=None):
    """The benchmark executable: `path`, else $GEOIK_BENCH, else the set-up script's build
    folder under the working directory or the source tree. None if there is none."""
    candidates = [path] if path else []
    if os.environ.get("GEOIK_BENCH"):
        candidates.append(os.environ["GEOIK_BENCH"])
    roots = [Path.cwd(), Path(__file__).resolve().parents[3]]
    candidates += [str(root / rel) for root in roots for rel in DEFAULT_PATHS]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    return None


def run(exe, repetitions=5, min_time=0.2, pattern="."):
    """Runs the benchmark; returns ({name: median ns per item}, context dict).

    Per-item time is 1e9 / items_per_second (each benchmark sets items processed), and the
    median is taken over `repetitions` runs of at least `min_time` seconds each.
    """
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "bench.json")
        subprocess.run([exe, f"--benchmark_repetitions={repetitions}",
                        f"--benchmark_min_time={min_time}", f"--benchmark_filter={pattern}",
                        "--benchmark_report_aggregates_only=true",
                        f"--benchmark_out={out}", "--benchmark_out_format=json"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        with open(out) as f:
            data = json.load(f)
    return parse(data), data.get("context", {})


def parse(data):
    """{benchmark name: ns per item} from Google Benchmark JSON, medians when aggregated."""
    times = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        times[name] = 1e9 / b["items_per_second"]
    return times
