"""geoik command line.

geoik evaluate: the seed's evaluation for a preset (accuracy, singular and unreachable poses,
timing) beside the other solvers that are installed and solve it; --out DIR writes a Markdown
report, results.json and plots. --robot all: one row per 6-joint preset (default 2,000 poses
each). A 7-joint preset (kuka_iiwa14, franka_panda, ...): every solution for the SEW angle and
for a locked joint, the sampled self-motion, the nearest to a seed against a dense sweep, and
their time (evaluation/seven.py; --out writes report.md and results.json).
geoik reach, geoik place: a reachability map and a placement study (geoik.reach, on Dask).
"""

import argparse
import os
import sys
import tempfile
import time

from ..presets import robots
from ..reach import cli as reach_cli
from . import evaluate, report, seven


class Progress:
    """Stage-by-stage progress on stderr: a bar on a terminal, one line per stage elsewhere."""

    def __init__(self, stream=sys.stderr):
        self.stream, self.t0 = stream, time.perf_counter()
        self.tty = getattr(stream, "isatty", lambda: False)()

    def __call__(self, stage, done, total):
        """Stage `stage` starts, `done` of `total` being finished."""
        filled = 24 * done // total
        bar = "#" * filled + "." * (24 - filled)
        text = f"[{bar}] {done}/{total} {time.perf_counter() - self.t0:5.1f} s  {stage}"
        if self.tty:
            self.stream.write("\r\x1b[K" + text)
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def close(self):
        if self.tty:
            self.stream.write("\n")


def _positive(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _seconds(text):
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {value}")
    return value


def _unwritable(folder):
    """Why `folder` cannot hold the report (created if missing), or None if it can."""
    if os.path.exists(folder) and not os.path.isdir(folder):
        return "it is a file, not a folder"
    try:
        os.makedirs(folder, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):  # a real write: permissions alone can lie
            pass
    except OSError as exc:
        return exc.strerror or str(exc)
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(prog="geoik", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    e = sub.add_parser("evaluate", help="accuracy, singularities, timing, peers")
    e.add_argument("--robot", default="ur5e", choices=robots() + robots(kind="urdf7") + ["all"],
                   metavar="NAME", help="a preset (geoik.robots(), or a 7-joint one: "
                   "geoik.robots(kind='urdf7')), or all: one row per 6-joint preset (default "
                   "ur5e)")
    e.add_argument("--n", type=_positive, default=None, help="random joint vectors (default "
                   f"10,000; {evaluate.ALL_N:,} per arm with --robot all)")
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--out", metavar="DIR", help="write report.md, results.json and plots here")
    e.add_argument("--bench", metavar="PATH", help="geoik_bench executable (default: found "
                   "under build/bench, or $GEOIK_BENCH)")
    e.add_argument("--bench-repetitions", type=_positive, default=5)
    e.add_argument("--bench-min-time", type=_seconds, default=0.2, metavar="SECONDS")
    reach_cli.add_commands(sub, _positive)
    args = parser.parse_args(argv)
    if args.command in ("reach", "place"):
        return reach_cli.run(args, Progress())

    # Checked before the evaluation, not after it has run for half a minute.
    why = args.out and _unwritable(args.out)
    if why:
        print(f"geoik evaluate: cannot write to --out {args.out}: {why}", file=sys.stderr)
        return 2
    progress = Progress()
    if args.robot == "all":
        results = evaluate.evaluate_all(args.n or evaluate.ALL_N, args.seed, progress)
        progress.close()
        print(report.markdown_all(results))
        if args.out:
            print("Wrote " + ", ".join(report.write_all(results, args.out).values()))
        return 0
    args.n = args.n or 10_000
    if args.robot in robots(kind="urdf7"):
        results = seven.evaluate7(args.robot, args.n, args.seed, args.bench,
                                  args.bench_repetitions, args.bench_min_time, progress)
        progress.close()
        print(report.markdown7(results))
        if args.out:
            print("Wrote " + ", ".join(report.write7(results, args.out).values()))
        return 0
    results, raw = evaluate.evaluate(args.robot, args.n, args.seed, args.bench,
                                     args.bench_repetitions, args.bench_min_time, progress)
    progress.close()
    print(report.markdown(results))
    if args.out:
        paths = report.write(results, raw, args.out)
        print("Wrote " + ", ".join(paths.values()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
