"""The evaluation: its pose sets are what they claim, the peer adapters map frames exactly,
the benchmark JSON is read right, and `geoik evaluate` writes a report that parses.

Nothing here skips: the test extras install the peers and matplotlib, and scripts/setup.sh
builds the benchmark, so a missing one is a broken set-up and fails, saying how to mend it.
(tests/test_presets.py checks the peers on every preset.)"""

import importlib
import io
import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import geoik
import geoik.evaluation.isa
from geoik.evaluation import cli, microbench, peers, posesets
from helpers import ALL_ROBOTS


SETUP = "scripts/setup.sh installs it (or: .venv/bin/python -m pip install '.[test]')"


def _peers(robot):
    """Every peer that supports robot, bound to it; fails if any is not installed."""
    found, missing = peers.available(robot)
    missing = {name: why for name, why in missing.items() if why.startswith("not installed")}
    if missing:
        pytest.fail("peer solvers missing: " + "; ".join(
            f"{name}: {why}" for name, why in missing.items()) + f". {SETUP}", pytrace=False)
    return found


def _bench():
    """The geoik_bench executable; fails if it is not built."""
    exe = microbench.find()
    if exe is None:
        pytest.fail("geoik_bench not found (looked for $GEOIK_BENCH and build/bench/bench/"
                    "geoik_bench under the working directory): scripts/setup.sh builds it; run "
                    "the tests from the repository root", pytrace=False)
    return exe


def _matplotlib_image():
    try:
        return importlib.import_module("matplotlib.image")
    except ImportError as exc:
        pytest.fail(f"matplotlib missing ({exc}), needed to read the plots: {SETUP}",
                    pytrace=False)


def _perp(x, h):
    return x - np.outer(x @ h, h) if x.ndim == 2 else x - (x @ h) * h


def _geometry(robot):
    H, P = robot.kin.H, robot.kin.P
    h2 = H[:, 1]
    r_max = np.linalg.norm(_perp(P[:, 2], h2)) + np.linalg.norm(_perp(P[:, 3], h2))
    rho = r_max + np.linalg.norm(_perp(P[:, 4], h2))
    c = h2 @ (P[:, 2] + P[:, 3] + P[:, 4])
    return r_max, np.hypot(rho, c)


def _wrist_centres(robot, s):
    return s.p - np.einsum("nij,j->ni", s.R @ robot.kin.R_6T.T, robot.kin.P[:, 6])


@pytest.mark.parametrize("name", ALL_ROBOTS)
def test_pose_sets_are_what_they_claim(name):
    robot = geoik.robot(name)
    H, P = robot.kin.H, robot.kin.P
    h1, h2 = H[:, 0], H[:, 1]
    rng = np.random.default_rng(7)
    r_max, ball = _geometry(robot)

    s = posesets.wrist(robot, 50, rng)
    assert np.all(np.abs(np.sin(s.q[:, 4])) < 1e-15)

    s = posesets.elbow(robot, 50, rng)
    elbow = P[:, 2] + geoik.rot(h2, s.q[0, 2]) @ P[:, 3]
    assert abs(np.linalg.norm(_perp(elbow, h2)) - r_max) < 1e-15

    s = posesets.shoulder(robot, 50, rng)
    w = _wrist_centres(robot, s) - P[:, 0]
    for i in range(50):  # in the plane of axis 1 and axis 2 (turned by q1)
        normal = np.cross(h1, geoik.rot(h1, s.q[i, 0]) @ h2)
        assert abs(normal @ w[i]) < 1e-14

    for gap in (1e-3, 0.1):
        s = posesets.beyond(robot, 50, rng, gap)
        assert s.q is None and s.gap == gap
        out = np.linalg.norm(_wrist_centres(robot, s) - P[:, 0], axis=1) - ball
        np.testing.assert_allclose(out, gap, atol=1e-14)


@pytest.mark.parametrize("name", ALL_ROBOTS)
def test_general_pose_sets_are_what_they_claim_on_the_ur_presets(name):
    # The sets `geoik evaluate` uses for any arm, checked where a closed form knows the answer.
    robot = geoik.robot(name)
    sets, not_made = posesets.boundary_sets(robot, 40, 5)
    assert not_made == {} and [s.name.split(" (")[0] for s in sets] == [
        "wrist", "elbow", "shoulder", "beyond reach by 0.001 m", "beyond reach by 0.1 m"]
    for k, s in enumerate(sets[:3]):
        assert len(s.q) == 40
        assert np.abs(robot.singular_measures(s.q)[k]).max() < 1e-12, s.name
        assert robot.singularities(s.q)[s.name.split(" ")[0]].all()
    # The farthest wrist point is the closed form's ball; beyond sets are gap outside it.
    _, ball = _geometry(robot)
    r_max, _ = posesets.farthest_reach(robot)
    assert abs(r_max - ball) < 1e-12
    for s in sets[3:]:
        out = np.linalg.norm(_wrist_centres(robot, s) - robot.kin.P[:, 0], axis=1) - ball
        np.testing.assert_allclose(out, s.gap, atol=1e-12)


def test_every_peer_is_installed_and_maps_exactly():
    # The test extras install all four; a mapping checked to 1e-12 on every preset each has,
    # but ssik's UR models, whose URDFs round pi/2 (their kinematics differ by up to 8e-10).
    q = np.random.default_rng(3).uniform(-np.pi, np.pi, (50, 6))
    for name in ALL_ROBOTS:
        for peer in _peers(geoik.robot(name)):
            tol = peers.SSIK_MATCH if peer.name == "ssik" else 1e-12
            assert peer.mapping_error(q) < tol, f"{peer.name} on {name}"
            Q, _ = peer.ik(*geoik.robot(name).fk(q[0]))
            assert Q.shape[1] == 6 and len(Q) >= 1


def test_the_timed_native_calls_answer_as_the_judged_adapters():
    # Timing calls peer.native on peer.inputs(), prepared beforehand; judging goes through
    # peer.ik. Both must be the same computation.
    robot = geoik.robot("ur5e")
    R, p = robot.fk(np.random.default_rng(4).uniform(-np.pi, np.pi, (5, 6)))
    for peer in _peers(robot):
        for i, args in enumerate(peer.inputs(R, p)):
            Q, is_ls = peer.results(peer.native(*args))
            Q_ik, is_ls_ik = peer.ik(R[i], p[i])
            np.testing.assert_array_equal(Q, Q_ik)
            np.testing.assert_array_equal(is_ls, is_ls_ik)
        if hasattr(peer, "native_batch"):
            batch = peer.native_batch(peer.batch_inputs(R, p), 1)
            for i, s in enumerate(batch):
                np.testing.assert_array_equal(peer.results(s)[0], peer.ik(R[i], p[i])[0])


def test_microbench_json_is_read_as_ns_per_item():
    data = {"benchmarks": [
        {"name": "BM_a<double>_mean", "run_name": "BM_a<double>", "run_type": "aggregate",
         "aggregate_name": "mean", "items_per_second": 1e6},
        {"name": "BM_a<double>_median", "run_name": "BM_a<double>", "run_type": "aggregate",
         "aggregate_name": "median", "items_per_second": 4e8},
        {"name": "BM_b<float>", "run_name": "BM_b<float>", "run_type": "iteration",
         "items_per_second": 2e7}]}
    assert microbench.parse(data) == {"BM_a<double>": 2.5, "BM_b<float>": 50.0}


def test_progress_writes_one_line_per_stage_off_a_terminal():
    stream = io.StringIO()
    progress = cli.Progress(stream)
    progress("first", 0, 2)
    progress("second", 1, 2)
    lines = stream.getvalue().splitlines()
    assert len(lines) == 2 and lines[1].endswith("second") and "1/2" in lines[1]
    assert lines[1].startswith("[" + "#" * 12 + "." * 12 + "]")


def _unwritable_places(tmp_path):
    """--out folders that cannot be made or written: under a file, a file, a read-only folder
    (chmod'ed for a user; root writes through permissions, so /sys, read-only even to root)."""
    a_file = tmp_path / "a_file"
    a_file.write_text("")
    read_only = pathlib.Path("/sys/kernel")
    if os.geteuid() != 0:
        read_only = tmp_path / "read_only"
        read_only.mkdir()
        read_only.chmod(0o500)
    return [a_file / "report", a_file, read_only]


def test_evaluate_refuses_an_out_folder_it_cannot_write_before_evaluating(tmp_path, capsys,
                                                                          monkeypatch):
    def never(*args, **kwargs):
        raise AssertionError("evaluated before checking --out")
    monkeypatch.setattr(cli.evaluate, "evaluate", never)
    for out in _unwritable_places(tmp_path):
        assert cli.main(["evaluate", "--out", str(out)]) == 2
        captured = capsys.readouterr()
        assert captured.out == ""
        assert captured.err.startswith(f"geoik evaluate: cannot write to --out {out}: ")
        assert captured.err.count("\n") == 1, captured.err
    # The console script, as a user runs it: one line, a non-zero exit, no traceback.
    geoik_script = pathlib.Path(sys.executable).with_name("geoik")
    run = subprocess.run([str(geoik_script), "evaluate", "--out", str(tmp_path / "a_file" / "x")],
                         capture_output=True, text=True)
    assert run.returncode == 2 and run.stdout == ""
    assert run.stderr.count("\n") == 1 and "Not a directory" in run.stderr, run.stderr


def test_evaluate_writes_report_and_plots(tmp_path, capsys):
    _peers(geoik.robot("ur5e"))
    assert cli.main(["evaluate", "--n", "200", "--out", str(tmp_path), "--bench", _bench(),
                     "--bench-repetitions", "1", "--bench-min-time", "0.01"]) == 0
    printed = capsys.readouterr().out
    assert "## Accuracy" in printed and "| geoik | 100.00% | 8.00 |" in printed

    res = json.loads((tmp_path / "results.json").read_text())
    assert set(res["solvers"]) == {"geoik", "EAIK", "ik-geo", "ur-analytic-ik", "ssik"}
    acc = res["accuracy"]["geoik"]
    assert acc["success"] == 1.0 and acc["wrong"] == 0 and acc["nan"] == 0
    assert acc["position"]["max"] < 1e-12 and acc["orientation"]["max"] < 1e-12
    assert set(res["presets"]) | set(res["presets_without_family"]) == set(geoik.robots())
    assert all(a["success"] == 1.0 for name, a in res["presets"].items()
               if geoik.preset_info(name).exact)
    assert all(why.startswith("no family yet") for why in res["presets_without_family"].values())
    assert res["boundary_not_made"] == {} and len(res["boundary"]) == 5
    for set_name, by_solver in res["boundary"].items():
        ours = by_solver["geoik"]
        assert ours["answered"] == ours["poses"] and ours["wrong"] == 0 and ours["nan"] == 0
        if "gap" in ours:
            for name, b in by_solver.items():  # no orientation-keeping answer beats the gap
                if b["kept_orientation"]:
                    assert b["best_over_gap"]["min"] >= 1 - 1e-9, (set_name, name)
            assert ours["kept_orientation"] == ours["poses"]
        else:
            assert ours["valid"] == ours["poses"], set_name
    rows = res["timing_python"]["rows"]
    assert all(r["ns"] > 0 and r["measures"] for r in rows)
    single = {r["solver"]: r["poses"] for r in rows if r["mode"] == "single"}
    assert set(single) == {"geoik", "EAIK", "ik-geo", "ur-analytic-ik", "ssik",
                           "NumPy reference"}
    assert len({n for name, n in single.items() if name != "NumPy reference"}) == 1
    stacks = {(r["solver"], r["threads"]) for r in rows if r["mode"] == "stack"}
    assert {("geoik", 1), ("EAIK", 1)} <= stacks
    assert {r["solver"] for r in rows if r["mode"] == "adapter"} == single.keys() - {
        "geoik", "NumPy reference"}
    assert "the clock covers" in printed
    isa = res["timing_isa"]  # every build the CPU runs, each timed in its own process
    assert [r["isa"] for r in isa["rows"]] == geoik.evaluation.isa.builds()
    assert isa["chosen"] == geoik._core.isa and "Instruction sets" in printed
    assert all(r["single_ns"] > 0 and r["stack_ns"] > 0 for r in isa["rows"])
    assert res["timing_cpp"]["ns"]["BM_ur_ik<double>"] > 0
    assert res["timing_cpp"]["ns"]["BM_ur_ik_calibrated"] > 0

    cal = res["calibrated"]
    ours = cal["geoik"]
    assert ours["wrong"] == 0 and ours["nan"] == 0 and ours["found"] >= 0.95
    # The refinement's position tolerance is 1e-12 of each calibrated arm's size.
    size = max(cal["sizes_m"])
    assert ours["position"]["max"] <= 1e-12 * size and ours["orientation"]["max"] <= 1e-12
    # An analytic solver that ignores the calibration misses the real arm by millimetres.
    assert cal["nominal_analytic"]["position"]["median"] > 1e-4
    assert all(s["wrong"] == 0 and s["position"]["max"] <= 1e-12 * size for s in cal["sets"].values())
    wrist = next(s for name, s in cal["sets"].items() if name.startswith("wrist"))
    assert wrist["found_ik_all"] > wrist["found"]

    report = (tmp_path / "report.md").read_text()
    assert report.count("![") == 3 and "## Singular and unreachable poses" in report
    assert "## Calibrated arm" in report
    image_module = _matplotlib_image()
    for png in ("accuracy.png", "timing.png", "path.png"):
        image = image_module.imread(tmp_path / png)
        assert image.ndim == 3 and image.shape[0] > 200 and image.shape[1] > 400


def test_evaluate_a_seven_joint_arm(tmp_path, capsys):
    """geoik evaluate --robot kuka_iiwa14: every solution from each q's own SEW angle and
    with a joint locked, the sampled family and ik_closest against a dense sweep, all judged
    by geoik's FK, beside EAIK (the joint fixed) and ssik (its sampled family)."""
    robot = geoik.robot("kuka_iiwa14")
    assert cli.main(["evaluate", "--robot", "kuka_iiwa14", "--n", "300", "--out", str(tmp_path),
                     "--bench", _bench(), "--bench-repetitions", "1",
                     "--bench-min-time", "0.01"]) == 0
    printed = capsys.readouterr().out
    res = json.loads((tmp_path / "results.json").read_text())
    assert res["missing_peers"] == {}, f"{res['missing_peers']}: {SETUP}"
    assert set(res["solvers"]) == {"geoik", "EAIK", "ssik"}
    assert all(e < 1e-9 for e in res["mapping_error"].values()), res["mapping_error"]
    tol = 1e-12 * max(robot.size, 1.0)
    for kind in ("stereographic", "conventional"):
        a = res["psi"][kind]
        assert a["success"] == 1.0 and a["wrong"] == 0 and a["nan"] == 0, kind
        assert a["rows_per_pose"] == a["exact_per_pose"] == 8.0  # all 8, none flagged
        assert a["position"]["max"] < tol and a["orientation"]["max"] < 1e-12
    ours = res["locked"]["geoik"]
    assert ours["success"] == 1.0 and ours["wrong"] == 0 and ours["nan"] == 0
    assert ours["position"]["max"] < tol
    assert res["locked"]["EAIK"]["rows_per_pose"] > 0  # judged like ours
    family = res["family"]
    assert family["geoik"]["wrong"] == 0 and family["geoik"]["exact_per_pose"] > 0
    assert family["ssik"]["rows_per_pose"] > 0
    # The generating q's branch lies within the limits, so each pose has an answer; none is
    # farther from its seed than the sweep's best.
    c = res["closest"]
    assert c["poses"] == 10 and c["missed"] == 0 and c["none"] == 0 and c["least_squares"] == 0
    rows = res["timing_python"]["rows"]
    assert all(r["ns"] > 0 for r in rows) and rows[0]["call"].startswith("UR5e")
    peers_rows = {r["solver"]: r for r in rows if r["solver"] != "geoik"}
    assert set(peers_rows) == {"EAIK", "ssik"}
    assert all(r["over_geoik"] > 0 for r in peers_rows.values())
    assert res["timing_cpp"]["ns"]["BM_srs_ik"] > 0
    assert res["timing_cpp"]["ns"]["BM_ur_ik<double>"] > 0
    report = (tmp_path / "report.md").read_text()
    assert report == printed.split("Wrote ")[0].rstrip("\n") + "\n"
    for section in ("## Every solution for the SEW angle", "## Joint 7 locked at 0.3 rad",
                    "## The sampled self-motion", "## Nearest to a seed", "## Timing"):
        assert section in report, section
