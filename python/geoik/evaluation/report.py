"""The evaluation's output: a Markdown report (also what the terminal shows) and PNG plots."""

import json
import os

import numpy as np

FLOOR = 1e-18  # errors of exactly 0 are drawn here on the log axes


def _e(x, digits=2):
    return "-" if x is None else f"{x:.{digits}e}"


def _ns(x):
    return "-" if x is None else f"{x:,.0f}"


def _table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines


def _accuracy_row(name, a):
    return [name, f"{a['success']:.2%}", f"{a['solutions_per_pose']:.2f}",
            _e(a["joint"]["median"]), _e(a["joint"]["p95"]), _e(a["joint"]["max"]),
            _e(a["position"]["median"]), _e(a["position"]["max"]),
            _e(a["orientation"]["median"]), _e(a["orientation"]["max"]), a["wrong"], a["nan"]]


def _header(res, title):
    """A preset report's opening lines: title, poses and machine, solvers, peers left out and
    the checked frame mappings."""
    m = res["machine"]
    out = [f"# {title}", "",
           f"{res['n']:,} random joint vectors within the joint limits (seed {res['seed']}); "
           f"{m['cpu']}, {m['cores']} cores, Python {m['python']}, NumPy {m['numpy']}.",
           "Solvers: " + ", ".join(f"{k} {v}" for k, v in res["solvers"].items()) + "."]
    for name, why in res["missing_peers"].items():
        out.append(f"Not compared: {name}, {why}.")
    if res["mapping_error"]:
        out.append("Frame mappings checked (peer forward kinematics against geoik's, 100 random "
                   "q, largest entry difference): " + ", ".join(
                       f"{k} {v:.1e}" for k, v in res["mapping_error"].items()) + ".")
    return out


def markdown(res, plots=()):
    out = _header(res, f"geoik evaluation: {res['robot']}")

    out += ["", "## Forward kinematics against the seed's UR simulator (UR5e)", ""]
    out += _table(["q (deg)", "geoik p (mm)", "simulator p (mm)"],
                  [[s["q_deg"], np.round(s["p_mm"], 2).tolist(), s["simulator_mm"]]
                   for s in res["simulator"]])

    fam = res.get("family")
    bits = (f"the bits of the solution's index choose, lowest first: "
            f"{', '.join(fam['bit_names'])}" if fam else "")
    out += ["", f"## The {len(res['zero_pose']['Q'])} solutions of the pose q = 0", "",
            (f"{res['robot']}: family {fam['name']} ({'exact' if fam['exact'] else 'near'}); "
             if fam else "") + bits + " (rad):", ""]
    out += _table(["#", "q1", "q2", "q3", "q4", "q5", "q6", "flag"],
                  [[i] + [f"{x:.4f}" for x in q] + ["least-squares" if ls else "exact"]
                   for i, (q, ls) in enumerate(zip(res["zero_pose"]["Q"],
                                                   res["zero_pose"]["is_ls"]))])

    tol = res["tolerances"]
    out += ["", "## Accuracy", "",
            f"Joint error: norm of the wrapped difference to the closest solution (success: "
            f"< {tol['success']:g} rad). Position and orientation error: every solution that "
            f"claims to be exact, by geoik's forward kinematics. Wrong: claims exact but misses "
            f"the pose by more than {tol['valid']:g}.", ""]
    header = ["solver", "success", "sol/pose", "joint med", "joint p95", "joint max",
              "pos med (m)", "pos max", "ori med (rad)", "ori max", "wrong", "NaN"]
    out += _table(header, [_accuracy_row(name, a) for name, a in res["accuracy"].items()])
    out += ["", "geoik on every preset (same joint vectors):", ""]
    out += _table(["robot"] + header[1:],
                  [_accuracy_row(name, a) for name, a in res["presets"].items()])
    for name, why in res.get("presets_without_family", {}).items():
        out.append(f"Not solved: {name}, {why}.")

    out += ["", "## Singular and unreachable poses", "",
            f"Valid: some solution reproduces the pose within {tol['valid']:g} m and rad. "
            f"Exact but flagged LS: flagged least-squares yet within {tol['exact']:g}. Beyond "
            "the reach, no solution that keeps the orientation can come closer than the gap, so "
            "best/gap >= 1 and 1 is the least-squares optimum.", ""]
    rows = []
    for set_name, by_solver in res["boundary"].items():
        for name, b in by_solver.items():
            extra = ""
            if "gap" in b:
                ratio = b["best_over_gap"]
                extra = f"{b['kept_orientation']} keep orientation"
                if ratio["median"] is not None:
                    extra += f", best/gap median {ratio['median']:.4f}, max {ratio['max']:.3f}"
            rows.append([set_name, name, b["poses"], b["answered"], b["valid"],
                         b["exact_flagged_ls"], b["wrong"], b["nan"], extra])
    out += _table(["poses", "solver", "n", "answered", "valid", "exact but flagged LS",
                   "wrong", "NaN", "least-squares answers"], rows)
    for set_name, why in res.get("boundary_not_made", {}).items():
        out.append(f"Not made: {set_name}: {why}.")

    if res.get("calibrated"):
        out += _calibrated(res["calibrated"])
    elif res.get("calibrated_skipped"):
        out += ["", f"Calibrated arm: not run ({res['calibrated_skipped']})."]

    out += _timing(res)
    for p in plots:
        out += ["", f"![{p}]({p})"]
    return "\n".join(out) + "\n"


def _ratio(x):
    return "-" if x is None else f"{x:.2f}"


def _mode(r):
    if r["mode"] == "single":
        return "one pose per call"
    return f"stack, {r['threads']} thread" + ("s" if r["threads"] > 1 else "")


def _isa(t):
    """The instruction-set builds of the module, each in its own process, interleaved."""
    if not t:
        return []
    out = ["", f"Instruction sets: `Robot.ik` on {t['robot']} in one process per build of the "
           f"module (GEOIK_ISA), the processes taking turns over {t['rounds']} rounds on the "
           f"same poses ({t['single_poses']:,} one per call; a stack of {t['stack_poses']:,}, "
           f"one thread); medians. This run imported `{t['chosen']}`.", ""]
    out += _table(["build", "doubles per packet", "one pose (ns)", "times native's",
                   "stack (ns per pose)", "times native's"],
                  [[r["isa"], str(r["lanes"]), _ns(r["single_ns"]),
                    _ratio(r["single_over_native"]), _ns(r["stack_ns"]),
                    _ratio(r["stack_over_native"])] for r in t["rows"]])
    return out


def _timing(res):
    """The timing section: what each row measures is said in the row."""
    t = res["timing_python"]
    out = ["", "## Timing (ns per pose, all solutions)", "",
           f"Python rows ({t['runs']} runs). " + t["method"], ""]
    rows = [[r["solver"], _mode(r), f"{r['poses']:,}", _ns(r["ns"]),
             _ratio(r.get("over_geoik")), r["measures"]]
            for r in t["rows"] if r["mode"] != "adapter"]
    out += _table(["solver", "call", "poses", "ns per pose", "times geoik's",
                   "the clock covers"], rows)
    adapter = [r for r in t["rows"] if r["mode"] == "adapter"]
    if adapter:
        out += ["", "The adapters' cost, not part of the comparison above: one pose per call "
                "through each adapter (the path the accuracy rows judge), timed in the same runs.",
                ""]
        out += _table(["peer", "poses", "through the adapter (ns)", "adapter adds (ns)",
                       "the clock covers"],
                      [[r["solver"], f"{r['poses']:,}", _ns(r["ns"]), _ns(r["adapter_adds_ns"]),
                        r["measures"]] for r in adapter])
    out += _isa(res.get("timing_isa"))
    cpp = res.get("timing_cpp")
    out += [""]
    if cpp:
        ctx = cpp["context"]
        out += [f"C++ rows: `{cpp['executable']}` (Google Benchmark, median of its repetitions; "
                f"{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, "
                f"{ctx.get('library_build_type')} Google Benchmark library), ns per item.", ""]
        out += _table(["benchmark", "ns", "measures"],
                      [[name, _ns(ns), cpp["measures"][name]] for name, ns in cpp["ns"].items()])
    else:
        out += ["C++ microbenchmark: not built (scripts/setup.sh builds it)."]
    return out


def _calibrated(c):
    """The calibrated-arm section (calibrated.calibrated)."""
    pert = c["perturbation"]
    g, nom, lm = c["geoik"], c["nominal_analytic"], c["lm_random_start"]
    out = ["", f"## Calibrated arm ({c['robot']} DH perturbed: {pert['alpha_deg']} deg in "
           f"alpha, {pert['length_m'] * 1000:g} mm in a and d, {pert['theta_deg']} deg offsets; "
           f"{c['calibrations']} calibrations)", "",
           "geoik solves the exact (calibrated) kinematics: analytic start on the nearest UR "
           "model, pose correction, Levenberg-Marquardt to 1e-12. Found: the generating q is "
           "among the solutions not flagged. An analytic solver that ignores the calibration "
           "returns the nominal model's solutions, whose error on the real arm is shown. A "
           "numerical solver returns one solution per call, from a start.", ""]
    err = lambda a: [_e(a["position"][k]) for k in ("median", "p95", "max")] + \
        [_e(a["orientation"][k]) for k in ("median", "max")]
    out += _table(["solver", "poses", "found", "sol/pose", "pos med (m)", "pos p95", "pos max",
                   "ori med (rad)", "ori max", "wrong", "ns per pose"],
                  [["geoik (exact model, all 8)", g["poses"], f"{g['found']:.2%}",
                    f"{g['solutions_per_pose']:.2f}", *err(g), g["wrong"],
                    _ns(g["python_ns_per_pose"])],
                   ["analytic on the nominal model (closest solution)", g["poses"], "-", "8",
                    *err(nom), "-", "-"],
                   ["Levenberg-Marquardt from a random start (one solution)", "-",
                    f"{lm['converged']:.2%} converge", "1", "-", "-", "-", "-", "-", "-",
                    _ns(lm["python_ns_per_call"])]])
    out += ["", "Next to the singularities (poses made at the nominal model's singular "
            "joints, on the exact arm):", ""]
    out += _table(["poses", "n", "found", "sol/pose", "pos max (m)", "ori max (rad)", "wrong",
                   "found by ik_all"],
                  [[name, s["poses"], f"{s['found']:.2%}", f"{s['solutions_per_pose']:.2f}",
                    _e(s["position"]["max"]), _e(s["orientation"]["max"]), s["wrong"],
                    f"{s['found_ik_all']:.2%} of {s['poses_ik_all']}" if "found_ik_all" in s
                    else "-"]
                   for name, s in c["sets"].items()])
    return out


def _log_errors(x):
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    return np.log10(np.maximum(x, FLOOR))


def plot_accuracy(raw, path):
    import matplotlib  # optional (geoik[report]): only --out draws
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8), sharey=False)
    bins = np.linspace(np.log10(FLOOR), 0, 73)
    for ax, key, label in zip(axes, ("joint", "position", "orientation"),
                              ("joint error (rad)", "position error (m)",
                               "orientation error (rad)")):
        for name, arrays in raw.items():
            ax.hist(_log_errors(arrays[key]), bins=bins, histtype="step", label=name,
                    linewidth=1.4)
        ax.set_xlabel(f"log10 {label}")
        ax.set_yscale("log")
        ax.axvline(np.log10(np.finfo(float).eps), color="grey", linestyle=":", linewidth=1)
    axes[0].set_ylabel("count")
    axes[0].legend(fontsize=8)
    fig.suptitle("IK accuracy: closest solution (joint), every claimed-exact solution (pose); "
                 f"zeros drawn at 1e{int(np.log10(FLOOR))}; dotted: machine epsilon", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_timing(res, path):
    import matplotlib  # optional (geoik[report]): only --out draws
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels, values = [], []
    cpp = res.get("timing_cpp")
    if cpp:
        for bench, ns in cpp["ns"].items():
            if bench.startswith("BM_ur_ik"):
                labels.append(f"geoik C++ {bench[3:]}")
                values.append(ns)
    t = res["timing_python"]
    for r in t["rows"]:
        if r["mode"] != "adapter":
            call = r["measures"].split(",")[0].split("(")[0]  # e.g. "Robot.calculate_IK"
            labels.append(f"{r['solver']} Python {call}, {_mode(r)}")
            values.append(r["ns"])
    fig, ax = plt.subplots(figsize=(9, 0.4 * len(labels) + 1.6))
    y = np.arange(len(labels))
    ax.barh(y, values, color=["C0" if l.startswith("geoik") else "C7" for l in labels])
    ax.set_yticks(y, labels, fontsize=8)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.set_xlabel("ns per pose, all solutions (log scale)")
    fig.suptitle(f"Python: each solver's own call on inputs prepared beforehand (no adapter),\n"
                 f"the solvers interleaved, median of {t['runs']} runs. C++: geoik_bench, median "
                 "of its repetitions.\nreport.md says what each row measures.", fontsize=8)
    for yi, v in zip(y, values):
        ax.text(v, yi, f" {v:,.0f}", va="center", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_path(path, path_png):
    """The joints of all 8 branches along a straight Cartesian line (the seed's figure);
    least-squares stretches dotted."""
    import matplotlib  # optional (geoik[report]): only --out draws
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 3, figsize=(13, 6), sharex=True)
    s, Q, is_ls = path["s"], path["Q"], path["is_ls"]
    for j, ax in enumerate(axes.flat):
        for b in range(Q.shape[1]):
            exact = np.where(is_ls[:, b], np.nan, Q[:, b, j])
            ls = np.where(is_ls[:, b], Q[:, b, j], np.nan)
            line, = ax.plot(s, exact, linewidth=1.3, label=f"branch {b}")
            ax.plot(s, ls, linestyle=":", color=line.get_color(), linewidth=1.3)
        ax.set_title(f"q{j + 1} (rad)", fontsize=9)
        ax.set_xlabel("path parameter")
    axes.flat[0].legend(fontsize=7, ncol=2)
    fig.suptitle("All 8 IK branches along a straight line (dotted: least-squares, beyond the "
                 "branch's reach)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path_png, dpi=110)
    plt.close(fig)


def write(res, raw, out_dir):
    """report.md, results.json, accuracy.png, timing.png and path.png in out_dir. Returns
    the paths."""
    os.makedirs(out_dir, exist_ok=True)
    plot_accuracy({k: a for k, a in raw.items() if k != "path"},
                  os.path.join(out_dir, "accuracy.png"))
    plot_timing(res, os.path.join(out_dir, "timing.png"))
    plot_path(raw["path"], os.path.join(out_dir, "path.png"))
    paths = {name: os.path.join(out_dir, name) for name in
             ("report.md", "results.json", "accuracy.png", "timing.png", "path.png")}
    with open(paths["report.md"], "w") as f:
        f.write(markdown(res, plots=("accuracy.png", "timing.png", "path.png")))
    with open(paths["results.json"], "w") as f:
        json.dump(res, f, indent=1)
    return paths


def _cells(solvers, fmt):
    return "; ".join(f"{name} {fmt(r)}" for name, r in solvers.items())


def markdown_all(res):
    """The `--robot all` report: one row per preset."""
    m, tol = res["machine"], res["tolerances"]
    out = [f"# geoik evaluation: every preset", "",
           f"{res['n']:,} random joint vectors per arm within its joint limits (seed "
           f"{res['seed']}), {res['n'] // 10 if res['n'] >= 100 else 10:,} per singular or "
           f"beyond-reach set; {m['cpu']}, {m['cores']} cores, Python {m['python']}. "
           f"Wall time {res['seconds']:.0f} s.", "",
           f"Recovered: the generating q is within {tol['success']:g} rad of a solution. "
           "Worst exact: the largest position (m) or orientation (rad) error of a solution "
           "not flagged least-squares. Singular sets: exact solutions flagged least-squares "
           f"(within {tol['exact']:g}) / NaN / wrong (claimed exact, off by more than "
           f"{tol['valid']:g}), summed over the sets listed. Time: Python, one pose per call, "
           "the solver's own call (us per pose).", ""]
    rows = []
    for r in res["rows"]:
        if r.get("note"):
            rows.append([r["robot"], "none", "-", "-", "-", "-", "-",
                         f"{r['note']} (nearest {r['nearest']}, gap {r['gap']:.3g})"])
            continue
        sv = r["solvers"]
        notes = [f"not made: {k} ({v})" for k, v in r["sets_not_made"].items()]
        notes += [f"{k}: {v}" for k, v in r["missing_peers"].items()
                  if not v.startswith("not installed") and k != "ur-analytic-ik"]
        rows.append([r["robot"], r["family"], "exact" if r["exact"] else "near",
                     _cells(sv, lambda x: f"{x['success']:.2%}"),
                     _cells(sv, lambda x: _e(x["worst_exact"], 1)),
                     _cells(sv, lambda x: f"{x['exact_flagged_ls']}/{x['singular_nan']}/"
                                          f"{x['singular_wrong']}"),
                     _cells(sv, lambda x: f"{x['ns_per_pose'] / 1000:.1f}"
                            if "ns_per_pose" in x else "-"),
                     "; ".join(notes)])
    out += _table(["robot", "family", "fit", "recovered", "worst exact", "singular sets: "
                   "flagged-LS exact / NaN / wrong", "us per pose", "notes"], rows)
    sets = {tuple(r["sets"]) for r in res["rows"] if "sets" in r}
    if sets:
        out += ["", "Singular and beyond-reach sets: " + " | ".join(", ".join(s) for s in sets)
                + "."]
    return "\n".join(out) + "\n"


def _write_report(text, res, out_dir):
    """report.md (text) and results.json (res) in out_dir. Returns the paths."""
    os.makedirs(out_dir, exist_ok=True)
    paths = {name: os.path.join(out_dir, name) for name in ("report.md", "results.json")}
    with open(paths["report.md"], "w") as f:
        f.write(text)
    with open(paths["results.json"], "w") as f:
        json.dump(res, f, indent=1)
    return paths


def write_all(res, out_dir):
    """report.md and results.json of evaluate_all in out_dir. Returns the paths."""
    return _write_report(markdown_all(res), res, out_dir)


def _judged_row(name, a):
    """A row of the 7-joint tables: rows and exact rows per pose, worst errors, wrong, NaN."""
    return [name, f"{a['rows_per_pose']:.1f}", f"{a['exact_per_pose']:.1f}",
            _e(a["position"]["max"]), _e(a["orientation"]["max"]), a["wrong"], a["nan"]]


def markdown7(res):
    """The report of a 7-joint preset's evaluation (seven.evaluate7)."""
    j, angle = res["locked_joint"], res["locked_angle"]
    out = _header(res, f"geoik evaluation: {res['robot']} (7 joints)")
    header = ["solver", "rows per pose", "exact per pose", "worst position (m)",
              "worst orientation (rad)", "wrong", "NaN"]

    out += ["", "## Every solution for the SEW angle", ""]
    psi = res["psi"]
    if "not_solved" in psi:
        out.append(f"psi is not solved on this arm: {psi['not_solved']}.")
    else:
        out += [f"Each q solved from its own SEW angle (psi by {res['psi_method']}); success: "
                "the generating q among the rows within 1e-6 rad.", ""]
        out += _table(["SEW angle", "rows", "success", "joint error median", "max"]
                      + header[1:],
                      [[kind, a["rows"], f"{a['success']:.2%}", _e(a["joint"]["median"]),
                        _e(a["joint"]["max"])] + _judged_row(kind, a)[1:]
                       for kind, a in psi.items()])

    out += ["", f"## Joint {j + 1} locked at {angle} rad", "",
            f"Joint {j + 1} (q[{j}]) held at {angle} in every generating q, the other six "
            "solved; success: the generating q among the rows.", ""]
    out += _table(["solver", "success"] + header[1:],
                  [[name, f"{a['success']:.2%}"] + _judged_row(name, a)[1:]
                   for name, a in res["locked"].items()])

    out += ["", "## The sampled self-motion", "",
            f"geoik's ik_all(n={res['family_n']}) and ssik's solve (its own sampling), both "
            "within the joint limits; every row judged.", ""]
    out += _table(header, [_judged_row(name, a) for name, a in res["family"].items()])

    c = res["closest"]
    out += ["", "## Nearest to a seed", "",
            f"ik_closest on {c['poses']} poses, the seed the generating q plus N(0, "
            f"{c['seed_sigma']}) rad per joint (clipped to the limits), against the nearest "
            f"exact solution within the limits over a sweep of {c['sweep']:,} values of the "
            f"parameter it searches: {c['missed']} farther than the sweep's best"
            + (f" (by up to {c['worst_excess']:.3g} rad)" if c["missed"] else "")
            + f"; distance to the seed median {_e(c['distance']['median'])} rad, "
            f"{c['least_squares']} least-squares answers, {c['none']} without an answer."]

    t = res["timing_python"]
    out += ["", "## Timing (ns per call, one pose a call)", "",
            f"Python, {t['runs']} interleaved runs, medians; each call on inputs prepared "
            "before the clock starts; 'times geoik's' against the geoik row that answers the "
            "same question just above it.", ""]
    out += _table(["solver", "call", "poses", "ns per call", "times the UR5e's ik",
                   "times geoik's"],
                  [[r["solver"], r["call"], f"{r['poses']:,}", _ns(r["ns"]),
                    _ratio(r["over_ur"]), _ratio(r.get("over_geoik"))] for r in t["rows"]])
    cpp = res.get("timing_cpp")
    out += [""]
    if cpp:
        ctx = cpp["context"]
        out += [f"C++ (geoik_bench, Google Benchmark, median of its repetitions; "
                f"{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz), ns per item:", ""]
        out += _table(["benchmark", "ns", "measures"],
                      [[name, _ns(ns), cpp["measures"][name]] for name, ns in cpp["ns"].items()])
    else:
        out += ["C++ microbenchmark: not built (scripts/setup.sh builds it)."]
    return "\n".join(out) + "\n"


def write7(res, out_dir):
    """report.md and results.json of a 7-joint evaluation in out_dir. Returns the paths."""
    return _write_report(markdown7(res), res, out_dir)
