"""The presets: every one listed, described (family, source) and loaded as the packaged chain;
IK round trips on each that a family solves; `geoik evaluate --robot all`; each peer's frame
mapping on every preset it supports."""

import importlib.util
import os
import re

import numpy as np
import pytest

import geoik
from geoik.evaluation import evaluate, peers, report
from geoik.kinematics import Kinematics, fwdkin
from geoik.metrics import wrapped
from geoik.presets import URDF_DIR, sample_q, urdf_path
from geoik.urdf import load_chain

UR = ["ur3", "ur5", "ur10", "ur3e", "ur5e", "ur7e", "ur10e", "ur12e", "ur16e", "ur20", "ur30"]
URDF = sorted([
    "abb_irb120", "abb_irb1600", "abb_irb6700", "kuka_kr6_r900", "kuka_kr210_r2700",
    "fanuc_lrmate200id", "fanuc_m710ic", "fanuc_r2000ic_210l", "yaskawa_gp8",
    "kawasaki_rs007n", "staubli_rx160", "denso_vs060", "mitsubishi_rv4fr", "hyundai_hh020",
    "puma560", "kinova_j2s6s300", "trossen_viperx300s", "trossen_widowx250s", "dobot_cr5",
    "dobot_nova5", "unitree_z1", "techman_tm5_900", "jaka_zu7", "elite_ec66", "aubo_i5",
    "doosan_m0609",
    # the non-Pieper cobots (issue 14): no closed-form family fits most of them
    "fanuc_crx5ia", "fanuc_crx10ia", "fanuc_crx10ia_l", "fanuc_crx20ia_l", "fanuc_crx30ia",
    "yaskawa_hc10", "ufactory_xarm6", "kinova_gen3_lite", "kinova_jaco2", "doosan_m1013",
    "abb_crb15000", "rokae_xmate_cr7", "rokae_xmate_sr3", "agilex_piper"])
UR_STYLE_EXACT = ["dobot_cr5", "dobot_nova5", "elite_ec66", "jaka_zu7", "techman_tm5_900",
                  "unitree_z1"]
SPHERICAL = ("spherical_two_parallel", "spherical_two_intersecting")


def solvable(name):
    """The preset's Robot: every preset classifies into a registered family."""
    assert geoik.preset_info(name).family is not None, name
    return geoik.robot(name)


def test_robots_lists_every_preset():
    assert geoik.robots() == UR + URDF
    assert all(type(n) is str for n in geoik.robots())
    assert geoik.robots(kind="dh") == UR and geoik.robots(kind="urdf") == URDF
    assert [r.name for r in geoik.robots(details=True)] == UR + URDF
    assert sorted(f[:-5] for f in os.listdir(URDF_DIR) if f.endswith(".urdf")) == URDF
    with pytest.raises(ValueError, match="`kind` must be"):
        geoik.robots(kind="xacro")


def test_the_urdfs_are_packaged_with_geoik():
    # Run against the installed package, this is the wheel's content.
    assert os.path.dirname(URDF_DIR) == os.path.join(os.path.dirname(geoik.__file__), "data")
    assert os.path.isfile(os.path.join(URDF_DIR, "SOURCES.md"))
    for name in URDF:
        assert os.path.isfile(urdf_path(name)) and geoik.preset_info(name).file == urdf_path(name)


def _sources_table():
    """SOURCES.md's table: arm -> (repository, path, short commit, license's first word)."""
    rows = {}
    with open(os.path.join(URDF_DIR, "SOURCES.md"), encoding="utf-8") as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split(" | ")]
            if len(cells) == 8 and cells[0] in URDF:
                repo, path = re.match(r"(\S+): `([^` ]+)", cells[1]).groups()
                rows[cells[0]] = (repo, path, cells[2].strip("`"), cells[4].split(" ")[0])
    return rows


def test_preset_info_sources_are_sources_md():
    table = _sources_table()
    assert sorted(table) == URDF
    for name in URDF:
        info = geoik.preset_info(name)
        repo, path, commit, license_ = table[name]
        assert (info.kind, info.source, info.path) == ("urdf", repo, path), name
        assert len(info.commit) == 40 and info.commit.startswith(commit), name
        assert info.license.split(" ")[0] == license_, name
        assert info.variant and info.maker and info.maker != "unknown"
    for name in UR:
        info = geoik.preset_info(name)
        assert info.kind == "dh" and info.maker == "Universal Robots" and info.file is None
        assert info.family == "ur" and info.exact is True


def test_preset_info_family_is_the_classification():
    for name in URDF:
        info = geoik.preset_info(name)
        chain = load_chain(urdf_path(name))
        assert info.dof == 6 and (info.base_link, info.tip_link) == (chain.base_link,
                                                                     chain.tip_link)
        np.testing.assert_array_equal(info.limits, chain.limits)
        found = geoik.classify(Kinematics(chain.H, chain.P, chain.R_nT))
        assert info.family == (found.family.name if found.family else "general_6r"), name
        if found.family is None:  # solved by the general 6R method, on the exact arm
            assert info.exact is True and info.gap > geoik.families.NEAR_GAP
        else:
            assert info.exact == found.exact
    for name in UR_STYLE_EXACT:
        assert (geoik.preset_info(name).family, geoik.preset_info(name).exact) == ("ur", True)
    assert (geoik.preset_info("aubo_i5").family, geoik.preset_info("aubo_i5").exact) == \
        ("ur", False)
    for name in set(URDF) - set(UR_STYLE_EXACT) - {"aubo_i5"}:  # spherical wrists, or none
        assert geoik.preset_info(name).family in ("general_6r",) + SPHERICAL, name
    general = {n for n in URDF if geoik.preset_info(n).family == "general_6r"}
    assert {n for n in URDF if n.startswith("fanuc_crx")} | {"kinova_jaco2", "yaskawa_hc10"} <= general


def test_the_tip_is_tool0_or_the_last_link():
    for name in URDF:
        info = geoik.preset_info(name)
        with open(info.file, encoding="utf-8") as f:
            has_tool0 = 'link name="tool0"' in f.read()
        assert (info.tip_link == "tool0") == has_tool0, name


@pytest.mark.parametrize("name", UR + URDF)
def test_every_preset_loads_and_round_trips(name):
    robot = solvable(name)
    assert robot.name == name
    info = geoik.preset_info(name)
    np.testing.assert_array_equal(robot.limits, info.limits)
    q = sample_q(robot, 6, np.random.default_rng(UR.index(name) if name in UR else
                                                 100 + URDF.index(name)))
    assert np.all((q >= robot.limits[:, 0]) & (q <= robot.limits[:, 1]))
    R, p = robot.fk(q)
    if info.kind == "urdf":  # the packaged chain's own forward kinematics
        chain = load_chain(info.file)
        R_u, p_u = fwdkin(Kinematics(chain.H, chain.P, chain.R_nT), q)
        assert np.abs(R - R_u).max() < 1e-14 and np.abs(p - p_u).max() < 1e-14
    sol = robot.ik(R, p)
    for i in range(len(q)):
        exact = ~sol.is_ls[i]
        R_s, p_s = robot.fk(sol.q[i][exact])
        assert np.abs(R_s - R[i]).max() < 1e-9 and np.abs(p_s - p[i]).max() < 1e-9
        assert np.abs(wrapped(sol.q[i][exact] - q[i])).max(axis=1).min() < 1e-6, (name, i)


def test_bad_names_and_arguments():
    with pytest.raises(ValueError, match=r"unknown robot 'ur99'; the presets are ur3, .*, "
                       r"abb_crb15000, .*, yaskawa_hc10$"):
        geoik.robot("ur99")
    with pytest.raises(ValueError, match="unknown robot"):
        geoik.preset_info("irb120")
    with pytest.raises(ValueError, match="`base` applies to the UR presets only"):
        geoik.robot("dobot_cr5", base="ros")
    with pytest.raises(ValueError, match="`base` must be 'ur' or 'ros'"):
        geoik.robot("ur5e", base="world")
    for f in (geoik.ur_dh, geoik.nominal_dh):
        with pytest.raises(ValueError, match="for the UR presets"):
            f("dobot_cr5")
    with pytest.raises(ValueError, match="has no packaged URDF"):
        urdf_path("ur5e")
    q = np.random.default_rng(1).uniform(-3, 3, (4, 6))
    np.testing.assert_array_equal(geoik.robot("ur5e").fk(q)[1],
                                  geoik.robot("ur5e", base="ur").fk(q)[1])


def test_a_preset_no_family_fits_is_a_general_6r():
    general = [n for n in URDF if geoik.preset_info(n).family == "general_6r"]
    assert general  # the non-Pieper cobots (the FANUC CRX, Kinova's JACO 2, ...)
    for name in general:
        robot = geoik.robot(name)
        assert robot.family.name == "general_6r" and robot.classification.family is None


def test_evaluate_all_gives_a_row_per_preset():
    # Timing 10 poses once: the rows are what is checked here (timed in full, the peers made
    # this test 38 s, 23 of them ssik's calls).
    res = evaluate.evaluate_all(n=50, seed=3, timed=10, runs=1)
    rows = {r["robot"]: r for r in res["rows"]}
    assert list(rows) == UR + URDF
    for name, r in rows.items():
        info = geoik.preset_info(name)
        assert (r["family"], r["exact"]) == (info.family, info.exact)
        if info.family is None:
            assert r["note"] == "no family yet" and "solvers" not in r
            continue
        ours = r["solvers"]["geoik"]
        assert ours["ns_per_pose"] > 0 and ours["nan"] == 0 and ours["wrong"] == 0
        if info.exact:
            assert ours["success"] == 1.0 and ours["worst_exact"] < 1e-12, name
            assert ours["exact_flagged_ls"] == 0 and ours["singular_nan"] == 0, name
        found, _ = peers.available(geoik.robot(name))
        assert set(r["solvers"]) == {"geoik"} | {p.name for p in found}
        assert len(r["sets"]) + len(r["sets_not_made"]) >= 3 and all(r["sets_not_made"].values())
        if info.family == "ur":
            assert r["sets_not_made"] == {} and len(r["sets"]) == 5
    text = report.markdown_all(res)
    lines = [line for line in text.splitlines() if line.startswith("| ") and
             line.split(" | ")[0][2:] in rows]
    assert [line.split(" | ")[0][2:] for line in lines] == UR + URDF
    assert all("no family yet" in line for line in lines if
               geoik.preset_info(line.split(" | ")[0][2:]).family is None)


def _installed(module):
    # The test extras install every peer (geoik[compare]); a missing one is a failure.
    assert importlib.util.find_spec(module) is not None, \
        f"{module} is not installed (pip install geoik[compare])"


PEERS = [(cls, name) for cls in peers.ALL for name in UR + URDF]


@pytest.mark.parametrize("cls,name", PEERS, ids=[f"{c.name}-{n}" for c, n in PEERS])
def test_each_peer_maps_exactly_on_the_presets_it_supports(cls, name):
    _installed(peers.MODULES[cls])
    robot = solvable(name)
    found, missing = peers.available(robot)
    peer = next((p for p in found if isinstance(p, cls)), None)
    if peer is None:
        assert cls.name in missing and not missing[cls.name].startswith("not installed")
        return
    q = sample_q(robot, 50, np.random.default_rng(8))
    assert peer.mapping_error(q) < 1e-9
    # The inputs' mapping as well: its solutions of a pose include the generating q.
    R, p = robot.fk(q[:5])
    for i in range(5):
        Q, _ = peer.ik(R[i], p[i])
        assert np.abs(wrapped(Q - q[i])).max(axis=1).min() < 1e-6, (peer.name, name, i)


class _Chain:
    """What a peer needs of a Robot (name, kin, fk), for arms no family solves yet."""

    def __init__(self, name):
        chain = load_chain(urdf_path(name))
        self.name, self.kin = name, Kinematics(chain.H, chain.P, chain.R_nT)
        self.dof = self.kin.H.shape[1]

    def fk(self, q):
        return fwdkin(self.kin, q)


def test_ssik_names_are_the_same_arms():
    # Every mapped name, today, also for the arms no geoik family solves yet: the fitted frames
    # leave the kinematics within 1e-9 (measured: 1e-14 on the URDF arms, 7e-10 on the URs).
    _installed("ssik")
    assert set(peers.SSIK_ARMS) <= set(UR + URDF + geoik.robots(kind="urdf7"))
    rng = np.random.default_rng(9)
    for name in peers.SSIK_ARMS:
        robot = geoik.robot(name) if name in UR or name not in URDF else _Chain(name)
        peer = peers.SSIK(robot)
        assert peer.mapping_error(rng.uniform(-np.pi, np.pi, (50, robot.dof))) < 1e-9, name
    with pytest.raises(LookupError, match="ssik ships no arm"):
        peers.SSIK(_Chain("jaka_zu7"))
    other = _Chain("abb_irb120")
    other.name = "abb_irb1600"  # a name mapped to another arm's kinematics: refused
    with pytest.raises(LookupError, match="is not this arm"):
        peers.SSIK(other)


def test_eaik_decomposes_the_exactly_structured_urdf_arms():
    _installed("eaik")
    for name in URDF:
        chain = _Chain(name)
        try:
            peer = peers.EAIK(chain)
        except LookupError:  # near (not exactly structured), or no family (general 6R)
            assert name in ("aubo_i5", "doosan_m0609", "doosan_m1013", "agilex_piper") or \
                geoik.preset_info(name).family == "general_6r", name
            continue
        assert peer.mapping_error(np.random.default_rng(10).uniform(-3, 3, (20, 6))) < 1e-12
