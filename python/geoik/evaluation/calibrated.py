"""The evaluation's calibrated-arm part: a preset's DH perturbed as factory calibrations are
(geoik.perturbed_dh), solved by geoik on its exact kinematics, beside what an analytic
solver on the nominal model delivers there and what a numerical solver (Levenberg-Marquardt
from a random start, one solution a call) costs.

Rules as in evaluate.py, tolerances from rules.py; "found": the generating q is among the
solutions not flagged (wrapped difference below SUCCESS_TOL in every joint).
"""

import time

import numpy as np

from .. import metrics
from ..presets import perturbed_dh
from ..metrics import wrapped
from ..arm import Robot
from . import posesets
from .rules import SUCCESS_TOL, VALID_TOL, summary

CALIBRATIONS = 3
WRIST_IK_ALL = 100  # wrist-singular poses per calibration also solved by ik_all (~8 ms each)


def _found(Q, is_ls, q):
    d = np.where(is_ls, np.inf, np.abs(wrapped(Q - q[:, None])).max(-1))
    return d.min(-1) < SUCCESS_TOL


def _solve(robot, R, p, q):
    """geoik on the calibrated robot: found, counts and errors; (dict, seconds per pose)."""
    t = time.perf_counter()
    info = robot.ik_refined(R, p, threads=1)
    seconds = (time.perf_counter() - t) / len(p)
    pos, ori = metrics.pose_errors(robot.fk, info.q, R, p)
    claims = ~info.is_ls
    return {"found": _found(info.q, info.is_ls, q),
            "solutions": claims.sum(-1),
            "position": pos[claims], "orientation": ori[claims],
            "wrong": int(np.sum(claims & (np.fmax(pos, ori) > VALID_TOL))),
            "nan": int(np.sum(~np.isfinite(info.q).all(-1))),
            "iterations": info.iterations}, seconds


def calibrated(name="ur5e", n=2000, n_sets=300, seed=0):
    """geoik on CALIBRATIONS calibrated copies of the preset `name`, n random poses each (and
    n_sets per singular set): a JSON-ready dict."""
    rng = np.random.default_rng(seed)
    parts, sets, nominal_pos, nominal_ori, seconds, sizes = [], {}, [], [], [], []
    lm = {"converged": [], "seconds": [], "iterations": []}
    for _ in range(CALIBRATIONS):
        robot = Robot.from_dh(*perturbed_dh(name, rng))
        sizes.append(robot.size)  # the refinement's position tolerance is 1e-12 of it
        q = rng.uniform(-np.pi, np.pi, (n, 6))
        R, p = robot.fk(q)
        part, sec = _solve(robot, R, p, q)
        parts.append(part)
        seconds.append(sec)
        # The nominal model's analytic answer nearest q, judged on the exact arm: what an
        # analytic solver that ignores the calibration delivers.
        nominal = Robot(robot.nominal).ik(R, p)
        i = np.abs(wrapped(nominal.q - q[:, None])).max(-1).argmin(-1)
        q_nom = nominal.q[np.arange(n), i]
        pos, ori = metrics.pose_errors(robot.fk, q_nom[:, None], R, p)
        nominal_pos.append(pos[:, 0])
        nominal_ori.append(ori[:, 0])
        for make in (posesets.wrist, posesets.elbow, posesets.shoulder):
            s = make(robot, n_sets, rng)
            part = _solve(robot, s.R, s.p, s.q)[0]
            if make is posesets.wrist:  # ik_all also searches the split wrist families
                k = min(len(s.p), WRIST_IK_ALL)
                part["found_ik_all"] = np.array([
                    (np.abs(robot.ik_all(s.R[i], s.p[i]).q - s.q[i]).max(-1) < SUCCESS_TOL).any()
                    for i in range(k)])
            sets.setdefault(s.name, []).append(part)
        # A numerical solver's way: one solution per call, from a random start.
        starts = rng.uniform(-np.pi, np.pi, (min(n, 500), 6))
        t = time.perf_counter()
        _, conv = robot.refine_from(R[:len(starts)], p[:len(starts)], starts)
        lm["seconds"].append((time.perf_counter() - t) / len(starts))
        lm["converged"].append(conv.mean())

    def merged(rows):
        cat = lambda key: np.concatenate([r[key].ravel() for r in rows])
        return {"poses": int(sum(len(r["found"]) for r in rows)),
                "found": float(cat("found").mean()),
                "solutions_per_pose": float(cat("solutions").mean()),
                "position": summary(cat("position")),
                "orientation": summary(cat("orientation")),
                "wrong": int(sum(r["wrong"] for r in rows)),
                "nan": int(sum(r["nan"] for r in rows)),
                "iterations_mean": float(cat("iterations").mean()),
                **({"found_ik_all": float(cat("found_ik_all").mean()),
                    "poses_ik_all": int(sum(len(r["found_ik_all"]) for r in rows))}
                   if "found_ik_all" in rows[0] else {})}

    return {
        "robot": name, "calibrations": CALIBRATIONS,
        "perturbation": {"alpha_deg": 0.2, "length_m": 2e-3, "theta_deg": 0.1},
        "sizes_m": [float(x) for x in sizes],
        "geoik": {**merged(parts), "python_ns_per_pose": float(np.median(seconds) * 1e9)},
        "nominal_analytic": {"position": summary(np.concatenate(nominal_pos)),
                             "orientation": summary(np.concatenate(nominal_ori))},
        "sets": {k: merged(v) for k, v in sets.items()},
        "lm_random_start": {"converged": float(np.mean(lm["converged"])),
                            "python_ns_per_call": float(np.median(lm["seconds"]) * 1e9)},
    }
