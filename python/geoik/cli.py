"""geoik command line. `geoik demo`: the seed's checks, the 8 solutions of its singular pose,
and round-trip accuracy and Python timing for every preset."""

import argparse
import platform
import sys
import time

import numpy as np

from . import reference
from .metrics import rotation_angle, wrapped
from .robot import robot, robots

SIMULATOR = [  # the seed's UR simulator readings (UR5e): q (deg), tool position (mm)
    ([0, 0, 0, 0, 0, 0], [-817.2, -232.9, 62.8]),
    ([90, 90, 90, 90, 90, 90], [133.3, 292.5, -162.9]),
    ([10, 20, 30, 40, 50, 60], [-509.12, -290.14, -359.6]),
]


def _round_trip(r, n, seed):
    q = np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, 6))
    R, p = r.fk(q)
    Q, is_ls = r.ik(R, p)
    joint = np.abs(wrapped(Q - q[:, None])).max(axis=2).min(axis=1)
    R_ik, p_ik = r.fk(Q)
    exact = ~is_ls
    pos = np.linalg.norm(p_ik - p[:, None], axis=2)[exact]
    ori = rotation_angle(R_ik, R[:, None])[exact]
    return joint, pos, ori, np.mean(joint < 1e-6)


def _time_per_pose(fn, n_poses, repeat=5):
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best / n_poses * 1e9


def demo(n, seed, out=sys.stdout):
    say = lambda *a: print(*a, file=out)
    ur5e = robot("ur5e")
    say("Forward kinematics of the UR5e against the seed's UR simulator readings")
    for q_deg, p_mm in SIMULATOR:
        _, p = ur5e.fk(np.deg2rad(q_deg))
        say(f"  q = {q_deg} deg: p = {np.round(p * 1000, 2)} mm, simulator {p_mm} mm")

    say("\nAll 8 solutions of the singular pose q = 0 (UR5e), branch 4*b1 + 2*b5 + b3")
    R, p = ur5e.fk(np.zeros(6))
    Q, is_ls = ur5e.ik(R, p)
    for i in range(8):
        say(f"  {i}: {np.array2string(Q[i], precision=4, suppress_small=True, sign=' ')}"
            f"  {'least-squares' if is_ls[i] else 'exact'}")

    say(f"\nRound trips FK -> IK -> FK, {n} random q per robot (seed {seed}): joint error of the "
        "closest solution,\nposition and orientation error of every exact solution")
    say(f"  {'robot':7} {'success':>8} {'joint med':>10} {'joint max':>10} "
        f"{'pos med m':>10} {'pos max m':>10} {'ori med':>9} {'ori max':>9}")
    for name in robots():
        joint, pos, ori, success = _round_trip(robot(name), n, seed)
        say(f"  {name:7} {success:8.2%} {np.median(joint):10.2e} {joint.max():10.2e} "
            f"{np.median(pos):10.2e} {pos.max():10.2e} {np.median(ori):9.2e} {ori.max():9.2e}")

    q = np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, 6))
    R, p = ur5e.fk(q)
    kin = reference.Kinematics(ur5e.kin.H, ur5e.kin.P, ur5e.kin.R_6T)
    m = min(n, 200)
    t_stack = _time_per_pose(lambda: ur5e.ik(R, p), n)
    t_single = _time_per_pose(lambda: [ur5e.ik(R[i], p[i]) for i in range(m)], m)
    t_ref = _time_per_pose(lambda: [reference.ur_ik(kin, R[i], p[i]) for i in range(m)], m, 1)
    say(f"\nTiming, UR5e, all 8 solutions, ns per pose ({platform.processor() or platform.machine()},"
        f" Python {platform.python_version()}):")
    say(f"  stacked call ({n} poses)  {t_stack:10.0f}")
    say(f"  one pose per call          {t_single:10.0f}")
    say(f"  NumPy reference            {t_ref:10.0f}")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="geoik", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    d = sub.add_parser("demo", help="seed checks, singular pose, accuracy and timing")
    d.add_argument("--n", type=int, default=10_000, help="random joint vectors per robot")
    d.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    if args.n < 1:
        parser.error("--n must be at least 1")
    demo(args.n, args.seed)
    return 0


if __name__ == "__main__":
    sys.exit(main())
