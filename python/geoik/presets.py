"""The presets: the Universal Robots arms from UR's nominal DH, and 40 makers' arms from the
URDF chains packaged in geoik/data/urdf (SOURCES.md there says where each comes from), as
Robot; UR's DH, nominal and as a factory calibration leaves it; and what each preset is
(preset_info: maker, family, exact or near, source, joints)."""

import functools
import os
import re
from typing import NamedTuple, Optional

import numpy as np

from . import _core
from . import limits as lim
from .families import GENERAL_6R, classify
from .kinematics import Kinematics
from .arm import Robot
from .urdf import load_chain
from .seven_dof import srs_fit

URDF_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "urdf")
# The 7-joint arms' chains (data/urdf7/SOURCES.md), listed by robots(kind="urdf7").
URDF7_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "urdf7")

# The maker of each URDF preset (the file names the model, its comment the source).
URDF_MAKERS = {
    "abb_irb120": "ABB", "abb_irb1600": "ABB", "abb_irb6700": "ABB",
    "kuka_kr6_r900": "KUKA", "kuka_kr210_r2700": "KUKA",
    "fanuc_lrmate200id": "FANUC", "fanuc_m710ic": "FANUC", "fanuc_r2000ic_210l": "FANUC",
    "yaskawa_gp8": "Yaskawa", "kawasaki_rs007n": "Kawasaki", "staubli_rx160": "Staubli",
    "denso_vs060": "Denso", "mitsubishi_rv4fr": "Mitsubishi Electric",
    "hyundai_hh020": "Hyundai Robotics", "puma560": "Unimation", "kinova_j2s6s300": "Kinova",
    "trossen_viperx300s": "Trossen Robotics", "trossen_widowx250s": "Trossen Robotics",
    "dobot_cr5": "Dobot", "dobot_nova5": "Dobot", "unitree_z1": "Unitree",
    "techman_tm5_900": "Techman Robot", "jaka_zu7": "JAKA", "elite_ec66": "Elite Robots",
    "aubo_i5": "AUBO", "doosan_m0609": "Doosan Robotics",
    "fanuc_crx5ia": "FANUC", "fanuc_crx10ia": "FANUC", "fanuc_crx10ia_l": "FANUC",
    "fanuc_crx20ia_l": "FANUC", "fanuc_crx30ia": "FANUC", "yaskawa_hc10": "Yaskawa",
    "ufactory_xarm6": "UFACTORY", "kinova_gen3_lite": "Kinova", "kinova_jaco2": "Kinova",
    "doosan_m1013": "Doosan Robotics", "abb_crb15000": "ABB", "rokae_xmate_cr7": "Rokae",
    "rokae_xmate_sr3": "Rokae", "agilex_piper": "AgileX Robotics",
    # 7-joint arms (data/urdf7)
    "kuka_iiwa7": "KUKA", "kuka_iiwa14": "KUKA", "franka_panda": "Franka Robotics",
    "franka_fr3": "Franka Robotics", "kinova_gen3": "Kinova", "ufactory_xarm7": "UFACTORY",
    "flexiv_rizon4": "Flexiv", "rokae_xmate_pro7": "Rokae",
}
UR_SOURCE = "UR's published DH parameters (cpp/include/geoik/presets.hpp)"


class PresetInfo(NamedTuple):
    """What a preset is. name; maker; kind: "dh" (a UR arm from UR's DH table) or "urdf" (a
    chain from geoik/data/urdf); family: the registered family that solves it (its name), or
    None when none does yet; exact: True (the family's closed form alone), False (near: refined
    on the exact model), None (no family); nearest: the family it is closest to and gap, its
    largest gap (rad, or a fraction of the arm's size; see geoik.classify); dof; limits
    (dof, 2) rad; base_link and tip_link (URDF presets: the chain's ends; DH presets: "Base"
    and "flange"); source repository ("owner/name" on GitHub, or UR_SOURCE), path (the file
    read there), commit (40 hex digits), variant and license, as the URDF's comment states
    them (None for the DH presets); file: the packaged URDF (None for DH presets)."""
    name: str
    maker: str
    kind: str
    family: Optional[str]
    exact: Optional[bool]
    nearest: str
    gap: float
    dof: int
    limits: np.ndarray
    base_link: str
    tip_link: str
    source: str
    path: Optional[str]
    commit: Optional[str]
    variant: Optional[str]
    license: Optional[str]
    file: Optional[str]


def _ur_names():
    return tuple(_core.ur_models())


@functools.lru_cache(maxsize=None)
def _urdf_names():
    return tuple(sorted(f[:-5] for f in os.listdir(URDF_DIR) if f.endswith(".urdf")))


@functools.lru_cache(maxsize=None)
def _urdf7_names():
    return tuple(sorted(f[:-5] for f in os.listdir(URDF7_DIR) if f.endswith(".urdf")))


def robots(details=False, kind=None):
    """The presets' names: the UR arms (ur3 ... ur30), then the 6-joint URDF arms in
    alphabetical order. details=True: PresetInfo rows instead (see preset_info). kind: "dh"
    (the UR arms only), "urdf" (the 6-joint URDF arms only) or "urdf7" (the 7-joint URDF
    arms, data/urdf7: not in the default list while the evaluation covers 6-joint arms
    only); default the UR and 6-joint URDF arms."""
    if kind not in (None, "dh", "urdf", "urdf7"):
        raise ValueError(f"`kind` must be None, 'dh', 'urdf' or 'urdf7', got {kind!r}")
    if kind == "urdf7":
        names = _urdf7_names()
    else:
        names = (_ur_names() if kind != "urdf" else ()) + (_urdf_names() if kind != "dh" else ())
    return [preset_info(n) for n in names] if details else list(names)


def _check_name(name):
    if name not in _ur_names() and name not in _urdf_names() and name not in _urdf7_names():
        raise ValueError(f"unknown robot {name!r}; the presets are {', '.join(robots())}")


def _check_ur(name, what):
    _check_name(name)
    if name not in _ur_names():
        raise ValueError(f"{what} is for the UR presets ({', '.join(_ur_names())}); {name!r} "
                         "is a URDF preset")


def urdf_path(name):
    """The packaged URDF file of a URDF preset."""
    _check_name(name)
    if name in _urdf7_names():
        return os.path.join(URDF7_DIR, name + ".urdf")
    if name not in _urdf_names():
        raise ValueError(f"{name!r} is a UR preset from UR's DH table; it has no packaged URDF")
    return os.path.join(URDF_DIR, name + ".urdf")


_COMMENT_FIELDS = {"Source repository": "source", "File": "path", "Commit read": "commit",
                   "Variant": "variant", "License of the source": "license"}


def _urdf_comment(path):
    """source, path, commit, variant, license from the comment at the top of a packaged URDF
    (one line each: "  Source repository: GitHub owner/name", "  File: ...", ...)."""
    with open(path, encoding="utf-8") as f:
        text = f.read(8192)
    out = {}
    for label, key in _COMMENT_FIELDS.items():
        m = re.search(rf"^  {label}: (.+)$", text, re.MULTILINE)
        if m is None:
            raise ValueError(f"{path}: no '{label}:' line in its comment")
        out[key] = m.group(1).strip()
    out["source"] = out["source"].removeprefix("GitHub ").strip()
    out["path"] = out["path"].split(" (")[0]  # "path (expanded from ...)" -> path
    return out


def _classification(kin):
    """(family, exact, nearest, gap): a 6R arm no registered family fits is solved by the
    general 6R method, exactly (Robot's GENERAL_6R)."""
    found = classify(kin)
    if not found.fits:
        return None, None, "none", float("inf")
    best = min(found.fits, key=lambda f: f.gap)
    if found.family is None:
        return GENERAL_6R.name, True, best.family.name, float(best.gap)
    return found.family.name, found.exact, best.family.name, float(best.gap)


@functools.lru_cache(maxsize=None)
def _info(name):
    if name in _ur_names():
        (H, P, R_6T), _ = _core.ur_model(name)
        family, exact, nearest, gap = _classification(Kinematics(H, P, R_6T))
        return PresetInfo(name, "Universal Robots", "dh", family, exact, nearest, gap, 6,
                          lim.preset_limits(name), "Base", "flange", UR_SOURCE, None, None,
                          None, None, None)
    path = urdf_path(name)
    chain = load_chain(path)
    if name in _urdf7_names():  # 7 joints: the SRS family or none (seven_dof.srs_fit)
        fit = srs_fit(Kinematics(chain.H, chain.P, chain.R_nT))
        family, exact = ("srs", True) if fit.exact else (None, None)
        nearest, gap = "srs", float(fit.gap)
    else:
        family, exact, nearest, gap = _classification(Kinematics(chain.H, chain.P, chain.R_nT))
    c = _urdf_comment(path)
    return PresetInfo(name, URDF_MAKERS.get(name, "unknown"), "urdf", family, exact, nearest,
                      gap, int(chain.H.shape[1]), chain.limits, chain.base_link,
                      chain.tip_link, c["source"], c["path"], c["commit"], c["variant"],
                      c["license"], path)


def preset_info(name):
    """PresetInfo of the preset `name`: maker, family (None if no registered family solves it
    yet, with the nearest family and its gap), exact or near, source (repository, file,
    commit, variant, license for a URDF preset), dof, limits and the chain's ends."""
    _check_name(name)
    info = _info(name)
    return info._replace(limits=info.limits.copy())


BASE_LINK = np.diag([-1.0, -1.0, 1.0, 1.0])  # ROS base_link <- UR Base: pi about z


def robot(name, base=None):
    """A preset Robot by name (see robots()).

    UR presets: UR's nominal DH, tool = the flange (DH frame 6, ROS tool0), the ROS
    description's joint limits (+-2pi, the elbow +-pi, joint 6 continuous on the UR3 and
    UR3e). base: "ur" (the default: UR's Base frame, as the teach pendant and URScript use) or
    "ros" (ROS's base_link: UR's Base turned by pi about z).
    URDF presets: Robot.from_urdf of the packaged file (preset_info(name).file), the chain
    from its root (base_link, or base) to tool0 or its last link, its joint limits, named
    name; base must be left out (the URDF's own base frame is the base). A 6-joint preset no
    registered family fits is solved by the general 6R method (GENERAL_6R)."""
    _check_name(name)
    if name in _urdf_names() or name in _urdf7_names():
        if base is not None:
            raise ValueError(f"`base` applies to the UR presets only; {name!r} is a URDF "
                             "preset, posed in its URDF's base frame (move it with "
                             "Robot.with_base)")
        try:
            return Robot.from_urdf(urdf_path(name), name=name)
        except ValueError as exc:
            raise ValueError(f"preset {name!r}: {exc}") from None
    base = "ur" if base is None else base
    if base not in ("ur", "ros"):
        raise ValueError(f"`base` must be 'ur' or 'ros', got {base!r}")
    (H, P, R_6T), _ = _core.ur_model(name)
    arm = Robot(Kinematics(H, P, R_6T), limits=lim.preset_limits(name), name=name)
    return arm.with_base(BASE_LINK) if base == "ros" else arm


def ur_dh(name):
    """UR's published DH lengths of a UR preset: {"d1", "a2", "a3", "d4", "d5", "d6"} in
    metres."""
    _check_ur(name, "ur_dh")
    return _core.ur_model(name)[1]


UR_ALPHA = np.array([np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0])  # every UR's DH alpha


def nominal_dh(name):
    """UR's published DH of a UR preset: (alpha, a, d), each (6,), rad and metres."""
    _check_ur(name, "nominal_dh")
    dh = ur_dh(name)
    return (UR_ALPHA.copy(), np.array([0.0, dh["a2"], dh["a3"], 0.0, 0.0, 0.0]),
            np.array([dh["d1"], 0.0, 0.0, dh["d4"], dh["d5"], dh["d6"]]))


def perturbed_dh(name, rng, alpha_deg=0.2, length=2e-3, theta_deg=0.1):
    """A UR preset's DH as a factory calibration leaves it: Gaussian errors of alpha_deg in
    alpha, length (m) in a and d, theta_deg in the joint offsets. Returns (alpha, a, d,
    theta) for Robot.from_dh; tests and the evaluation make their calibrations with it."""
    _check_ur(name, "perturbed_dh")
    alpha, a, d = nominal_dh(name)
    return (alpha + np.deg2rad(rng.normal(scale=alpha_deg, size=6)),
            a + rng.normal(scale=length, size=6), d + rng.normal(scale=length, size=6),
            np.deg2rad(rng.normal(scale=theta_deg, size=6)))


def sample_q(name_or_robot, n, rng):
    """n joint vectors (n, dof) drawn uniformly within a preset's (or a Robot's) joint limits:
    a joint whose range spans 2pi or more is drawn from one turn within it, [lower, lower +
    2pi] ([-pi, pi] for a continuous joint), which holds every angle it can take modulo 2pi;
    the others from their [lower, upper]."""
    limits = (preset_info(name_or_robot).limits if isinstance(name_or_robot, str)
              else np.asarray(name_or_robot.limits, dtype=float))
    full = limits[:, 1] - limits[:, 0] >= 2 * np.pi
    start = np.where(np.isfinite(limits[:, 0]), limits[:, 0], -np.pi)
    lo, hi = np.where(full, start, limits[:, 0]), np.where(full, start + 2 * np.pi, limits[:, 1])
    return rng.uniform(lo, hi, (n, len(limits)))


__all__ = ["PresetInfo", "nominal_dh", "perturbed_dh", "preset_info", "robot", "robots",
           "sample_q", "ur_dh", "urdf_path"]
