"""`geoik evaluate` for the 7-joint presets: every solution for one value of the redundancy,
the solution nearest a seed, and their time, beside the peers that solve the same arm.

Every answer is judged with geoik's forward kinematics and rules.py's tolerances:
- psi: n joint vectors q within the limits, each solved from its own SEW angle (both kinds,
  robot.sew_angle -> robot.ik(R, p, psi=...)): the generating q among the rows (success), the
  rows claimed exact and their worst pose error, wrong and NaN rows. An arm psi is not solved
  for (neither SRS nor an end joint whose locking leaves a 6R family: the Gen3, the Rizon 4)
  says so.
- locked: the joint ik_closest searches held (LOCKED_ANGLE, the same for every pose, as EAIK
  fixes a joint when it builds its robot), the other six solved: geoik's
  ik(R, p, locked={j: angle}) and EAIK's calculate_IK on the robot built with that joint fixed.
- family: the self-motion sampled within the limits, geoik's ik_all(n=FAMILY_N) against
  ssik's solve(T, respect_limits=True), its own sampling of the family (on the iiwa 16 values
  of its parameter, 128 rows before the limits).
- closest: ik_closest from a seed q + N(0, SEED_SIGMA) clipped to the limits, against a sweep
  of SWEEP values of its parameter (psi on an SRS arm, else the locked joint over its
  limits): answers farther (l2) than the sweep's best by more than CLOSEST_TOL rad.
- timing: one pose per call, every call on inputs prepared beforehand, the calls taking turns
  within each run (timing.py's method), the UR5e's Robot.ik as the yardstick.
- C++: geoik_bench's 7-joint rows beside its UR and plain-FK yardsticks.
"""

import numpy as np

from .. import __version__, limits as lim, metrics
from ..presets import robot as preset, sample_q
from . import microbench, peers
from .evaluate import Solver, machine
from .rules import EXACT_TOL, SUCCESS_TOL, VALID_TOL, summary
from .timing import RUNS, _loop, interleaved

LOCKED_ANGLE = 0.3   # rad, within every preset's limits
FAMILY_N = 16        # ik_all's values of the redundancy: ssik's iiwa sampling has 16
SWEEP = 2001         # the closest check's sweep of the redundancy parameter
SEED_SIGMA = 0.4     # rad, the seeds' distance from the generating q
CLOSEST_TOL = 1e-9   # rad: an ik_closest answer farther than the sweep's best by more misses
TIMED = 200          # poses timed one per call
# The Gen3 and Rizon 4: ik_closest searches a locked joint in Python, through a 6R Robot per
# value (measured here: 3 to 4 s a pose), and the sweep about as much: a few poses.
SLOW_CLOSEST = 3     # poses checked against the sweep
SLOW_TIMED = 1       # poses of ik_closest timed
CPP_PATTERN = "BM_fk_plain|BM_ur_ik<double>$|BM_srs|BM_sew"


def _judge(robot, R, p, Q, claims):
    """Pose errors of the rows Q (N, M, 7) of the poses (R, p), and the counts of wrong
    (claimed exact, off by more than VALID_TOL) and NaN rows (returned, not finite)."""
    returned = ~np.isnan(Q).all(-1)
    finite = returned & np.isfinite(Q).all(-1)
    pos, ori = metrics.pose_errors(robot.fk, Q, R, p)
    exact = finite & claims
    return {"rows_per_pose": float(returned.sum() / len(p)),
            "exact_per_pose": float(exact.sum() / len(p)),
            "position": summary(pos[exact]), "orientation": summary(ori[exact]),
            "wrong": int(np.sum(exact & (np.fmax(pos, ori) > VALID_TOL))),
            "nan": int(np.sum(returned & ~finite))}


def _recovered(Q, q):
    """Each generating q's distance (rad, joints wrapped) from the nearest finite row."""
    _, joint = metrics.closest(Q, q)
    return joint


def psi_accuracy(robot, q):
    """Each SEW kind: q's own angle solved, judged; {kind: ...}, or {"not_solved": why}."""
    if robot.psi_method is None:
        return {"not_solved": "neither SRS nor an end joint whose locking leaves a 6R "
                "family: ik_closest searches a locked joint instead"}
    R, p = robot.fk(q)
    out = {}
    for kind in ("stereographic", "conventional"):
        psi = robot.sew_angle(q, sew=kind)
        Q, is_ls = robot.ik(R, p, psi=psi, sew=kind)
        joint = _recovered(Q, q)
        out[kind] = {"method": robot.psi_method, "rows": int(Q.shape[1]),
                     "success": float(np.mean(joint < SUCCESS_TOL)), "joint": summary(joint),
                     **_judge(robot, R, p, Q, ~is_ls)}
    return out


def _answers(solvers, R, p):
    """Each solver's one-pose answers padded into a stack (evaluate.Solver): {name: (Q (N, M,
    7), claims (N, M): returned and not flagged)}."""
    out = {}
    for s in solvers:
        Q, flagged, returned = s.solve(R, p)
        out[s.name] = (Q, returned & ~flagged)
    return out


def locked_accuracy(robot, q, eaik):
    """The locked joint held at LOCKED_ANGLE in q (n, 7): geoik's ik(locked=) one pose a call
    and EAIK's, judged alike; {solver: ...}."""
    R, p = robot.fk(q)
    locked = {robot._lock_joint(): LOCKED_ANGLE}
    solvers = [Solver("geoik", "", dof=7, solve_one=lambda R_i, p_i: robot.ik(R_i, p_i, locked=locked))]
    if eaik is not None:
        solvers.append(Solver("EAIK", "", dof=7, solve_one=eaik.ik))
    out = {}
    for name, (Q, claims) in _answers(solvers, R, p).items():
        joint_err = _recovered(Q, q)
        out[name] = {"success": float(np.mean(joint_err < SUCCESS_TOL)),
                     "joint": summary(joint_err), **_judge(robot, R, p, Q, claims)}
    return out


def family_accuracy(robot, q, ssik):
    """The sampled self-motion of each pose: geoik's ik_all(n=FAMILY_N) and ssik's solve,
    judged alike (no generating q to find: a sampling holds q only if it samples q's own
    parameter); {solver: ...}."""
    R, p = robot.fk(q)
    solvers = [Solver("geoik", "", dof=7,
                      solve_one=lambda R_i, p_i: robot.ik_all(R_i, p_i, n=FAMILY_N)[:2])]
    if ssik is not None:
        solvers.append(Solver("ssik", "", dof=7, solve_one=ssik.ik))
    return {name: _judge(robot, R, p, Q, claims)
            for name, (Q, claims) in _answers(solvers, R, p).items()}


def _sweep_best(robot, R, p, seed):
    """The nearest exact solution within the limits (l2, ik_closest's measure) over SWEEP
    values of the parameter ik_closest searches."""
    joint = -1 if robot.family is not None else robot._lock_joint()
    if joint < 0:
        values, Q, ls = robot._sweep(R, p, SWEEP, None, None, closed=True)
    else:
        lo, hi = np.clip(robot.limits[joint], -np.pi, np.pi)
        values = np.linspace(lo, hi, SWEEP)
        Q, ls = robot._locked_stack(R, p, joint, values)
    _, d = lim.nearest_distance(Q, seed, robot.limits)
    return float(np.where(ls | np.isnan(d), np.inf, d).min())


def closest_check(robot, q, rng):
    """ik_closest from seeds near q (n, 7) against the dense sweep: how many answers the
    sweep beats by more than CLOSEST_TOL, by how much, and how far the answers lie."""
    seed = np.clip(q + rng.normal(0.0, SEED_SIGMA, q.shape), robot.limits[:, 0],
                   robot.limits[:, 1])
    R, p = robot.fk(q)
    got = robot.ik_closest(R, p, q_seed=seed)
    best = np.array([_sweep_best(robot, R[i], p[i], seed[i]) for i in range(len(q))])
    excess = got.distance - best
    missed = excess > CLOSEST_TOL
    return {"poses": int(len(q)), "sweep": SWEEP, "seed_sigma": SEED_SIGMA,
            "missed": int(missed.sum()), "worst_excess": float(excess[missed].max())
            if missed.any() else 0.0, "distance": summary(got.distance),
            "least_squares": int(got.is_ls.sum()), "none": int(np.isinf(got.distance).sum())}


def _row(solver, call, poses, fn, versus=None):
    return {"solver": solver, "call": call, "poses": poses, "fn": fn, "versus": versus}


def timing7(robot, q, eaik, ssik, runs=RUNS, closest_poses=None):
    """ns per call, one pose a call, for geoik's calls and the peers' native calls on their
    own prepared inputs, interleaved (timing.METHOD), beside the UR5e's Robot.ik; ik_closest
    on the first closest_poses poses (default all)."""
    R, p = robot.fk(q)
    one = [(R[i], p[i]) for i in range(len(q))]
    joint = robot._lock_joint()
    seed = np.clip(q + np.random.default_rng(5).normal(0.0, SEED_SIGMA, q.shape),
                   robot.limits[:, 0], robot.limits[:, 1])
    ur = preset("ur5e")
    R_ur, p_ur = ur.fk(sample_q(ur, len(q), np.random.default_rng(6)))
    rows = [_row("geoik", "UR5e Robot.ik(R, p), the yardstick (8 rows)", len(q),
                 _loop(ur.ik, [(R_ur[i], p_ur[i]) for i in range(len(q))]))]
    if robot.psi_method is not None:
        psi = robot.sew_angle(q)
        rows.append(_row("geoik", f"Robot.ik(R, p, psi=float) (by {robot.psi_method})", len(q),
                         _loop(lambda R_i, p_i, a: robot.ik(R_i, p_i, psi=a),
                               [(R[i], p[i], float(psi[i])) for i in range(len(q))])))
    locked = {joint: LOCKED_ANGLE}
    rows.append(_row("geoik", f"Robot.ik(R, p, locked={{{joint}: {LOCKED_ANGLE}}})", len(q),
                     _loop(lambda R_i, p_i: robot.ik(R_i, p_i, locked=locked), one)))
    if eaik is not None:
        rows.append(_row("EAIK", f"{eaik.call}, {eaik.inputs_note}", len(q),
                         _loop(eaik.native, eaik.inputs(R, p)), versus=len(rows) - 1))
    rows.append(_row("geoik", f"Robot.ik_all(R, p, n={FAMILY_N}) (the sampled family)", len(q),
                     _loop(lambda R_i, p_i: robot.ik_all(R_i, p_i, n=FAMILY_N), one)))
    if ssik is not None:
        rows.append(_row("ssik", f"{ssik.call} (its sampled family), {ssik.inputs_note}",
                         len(q), _loop(ssik.native, ssik.inputs(R, p)), versus=len(rows) - 1))
    k = len(q) if closest_poses is None else min(closest_poses, len(q))
    rows.append(_row("geoik", "Robot.ik_closest(R, p, q_seed=q_seed)", k,
                     _loop(lambda R_i, p_i, s: robot.ik_closest(R_i, p_i, q_seed=s),
                           [(R[i], p[i], seed[i]) for i in range(k)])))
    interleaved(rows, runs)
    for r in rows:
        r["over_ur"] = r["ns"] / rows[0]["ns"]
        if r["versus"] is not None:
            r["over_geoik"] = r["ns"] / rows[r["versus"]]["ns"]
    return {"runs": runs, "rows": rows}


def _peer(cls, robot, *args):
    """A peer bound to robot, or (None, why not)."""
    try:
        return cls(robot, *args), None
    except ImportError:
        return None, f"not installed (pip install {cls.package})"
    except LookupError as exc:
        return None, str(exc)


def evaluate7(name, n=10_000, seed=0, bench=None, bench_repetitions=5, bench_min_time=0.2,
              progress=lambda stage, done, total: None):
    """The 7-joint evaluation of the preset `name` (the module's note says what it measures).
    Returns the results dict."""
    robot = preset(name)
    stages = iter(range(6))

    def stage(text):
        progress(text, next(stages), 6)

    rng = np.random.default_rng(seed)
    res = {"robot": name, "dof": 7, "n": n, "seed": seed, "machine": machine(),
           "tolerances": {"success": SUCCESS_TOL, "valid": VALID_TOL, "exact": EXACT_TOL},
           "psi_method": robot.psi_method, "locked_joint": int(robot._lock_joint()),
           "locked_angle": LOCKED_ANGLE}
    eaik, why_eaik = _peer(peers.EAIKLocked, robot, robot._lock_joint(), LOCKED_ANGLE)
    ssik, why_ssik = _peer(peers.SSIK, robot, True)  # within the limits, as ik_all
    found = [x for x in (eaik, ssik) if x is not None]
    res["solvers"] = {"geoik": __version__, **{x.name: x.version for x in found}}
    res["missing_peers"] = {k: v for k, v in (("EAIK", why_eaik), ("ssik", why_ssik)) if v}
    q_map = sample_q(robot, 100, np.random.default_rng(seed + 1))
    res["mapping_error"] = {x.name: float(x.mapping_error(q_map)) for x in found}

    stage("psi: every solution for the SEW angle")
    q = sample_q(robot, n, rng)
    res["psi"] = psi_accuracy(robot, q)

    stage("locked joint")
    q_lock = sample_q(robot, max(n // 10, 10), rng)
    q_lock[:, robot._lock_joint()] = LOCKED_ANGLE
    res["locked"] = locked_accuracy(robot, q_lock, eaik)

    stage("the sampled family")
    res["family"] = family_accuracy(robot, q[:max(n // 50, 10)], ssik)
    res["family_n"] = FAMILY_N

    stage("nearest to a seed")
    slow = robot.psi_method is None  # searched in Python (SLOW_CLOSEST says why)
    k = SLOW_CLOSEST if slow else max(n // 100, 10)
    res["closest"] = closest_check(robot, q[:k], np.random.default_rng(seed + 2))

    stage("timing: Python")
    timed = q_lock[:TIMED]  # the locked joint at LOCKED_ANGLE, as EAIK's robot holds it
    res["timing_python"] = timing7(robot, timed, eaik, ssik,
                                   closest_poses=SLOW_TIMED if slow else None)

    exe = microbench.find(bench)
    stage("timing: C++ microbenchmark" if exe else "timing: C++ microbenchmark not built")
    res["timing_cpp"] = None
    if exe:
        times, context = microbench.run(exe, bench_repetitions, bench_min_time, CPP_PATTERN)
        res["timing_cpp"] = {"ns": times, "measures": {k: microbench.measures(k) for k in times},
                             "context": {k: context.get(k) for k in (
                                 "host_name", "num_cpus", "mhz_per_cpu", "date")}}
    return res
