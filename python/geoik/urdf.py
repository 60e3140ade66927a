"""URDF to POE: the serial chain between two links of a URDF as H, P, R_nT and joint limits.

A joint's child frame is, as the URDF spec defines it, parent frame * origin * Rot(axis, q):
origin = Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll) (both default to zero), the axis (default
(1, 0, 0)) given in the joint frame and normalised. At q = 0 every joint frame is therefore
the product of the origins above it, and joint i turns about h_i = R_0i axis_i through the
joint frame's origin p_0i, which is the point on the axis used for P. Fixed joints only add
their origin to the displacement to the next joint (to R_nT and p_nT at the tip).

Only <robot>'s <link> and <joint> elements are read, with the standard library's ElementTree:
a chain needs a few attributes of <joint>, while the URDF packages bring mesh and scene
handling (urchin, for one, requires trimesh, networkx, lxml, scipy and a renderer), too much
for a library whose only runtime dependency is NumPy. Xacro files must be expanded with xacro
first.

Limits: [lower, upper] of <limit>, a missing attribute 0 as the spec says; continuous joints,
and revolute joints without <limit> (which urdfdom rejects), are -inf, +inf.

Default links: base_link is the root of the tree. tip_link is the single leaf below
base_link; when there are several leaves and a link named "tool0" is below base_link (the
tool flange in ROS-Industrial's convention, REP 199), tool0; otherwise a ValueError lists the
leaves.
"""

import math
import os
import xml.etree.ElementTree as ET
from typing import NamedTuple

import numpy as np

from .poses import rpy

MOVING = ("revolute", "continuous")
UNSUPPORTED = ("prismatic", "planar", "floating")
TOOL0 = "tool0"


class URDFChain(NamedTuple):
    """The POE model of a chain: H (3, n) unit axes, P (3, n + 1) p_01, p_12, ..., p_nT and
    R_nT (3, 3), all in base_link's frame at q = 0 (metres); limits (n, 2) [lower, upper] in
    rad (+-inf: continuous or no <limit>); joint_names (n,) tuple of str, base to tip;
    base_link, tip_link and name (the robot's)."""
    H: np.ndarray
    P: np.ndarray
    R_nT: np.ndarray
    limits: np.ndarray
    joint_names: tuple
    base_link: str
    tip_link: str
    name: str


class _Joint(NamedTuple):
    name: str
    type: str
    parent: str
    child: str
    element: ET.Element


def load_chain(source, base_link=None, tip_link=None):
    """The revolute chain from base_link to tip_link of a URDF, as URDFChain (POE arrays).

    source: a path (str or os.PathLike) or a str holding the URDF XML (recognised by its
    first non-blank character, "<"). base_link defaults to the root link, tip_link to the
    single leaf below base_link, or "tool0" when there are several leaves (see the module
    docstring). Only the joints on the path between the two links matter; they must be
    revolute, continuous or fixed, without <mimic>. ValueError names the joint or link at
    fault; OSError if the file cannot be read.
    """
    root = _parse(source)
    name = root.get("name")
    if not name:
        raise ValueError("the <robot> element has no name attribute")
    links = [link.get("name") for link in root.findall("link")]
    if None in links:
        raise ValueError("a <link> has no name attribute")
    parent_joint = _joints(root, set(links))  # child link -> the joint above it
    children = {}
    for j in parent_joint.values():
        children.setdefault(j.parent, []).append(j.child)

    if base_link is None:
        roots = [link for link in links if link not in parent_joint]
        if len(roots) != 1:
            raise ValueError(f"the URDF has {len(roots)} root links ({', '.join(roots)}): "
                             "pass base_link")
        base_link = roots[0]
    elif base_link not in links:
        raise ValueError(f"unknown base_link {base_link!r}: no such link in {name!r}")
    if tip_link is None:
        tip_link = _default_tip(base_link, children)
    elif tip_link not in links:
        raise ValueError(f"unknown tip_link {tip_link!r}: no such link in {name!r}")

    path = _path(base_link, tip_link, parent_joint)
    return _poe(path, base_link, tip_link, name)


def _parse(source):
    """The <robot> element of a path or an XML string; ValueError for anything else."""
    if isinstance(source, str) and source.lstrip().startswith("<"):
        data, where = source, "the URDF string"
    elif isinstance(source, (str, os.PathLike)):
        with open(source, "rb") as f:  # bytes: the XML declaration names the encoding
            data, where = f.read(), os.fspath(source)
    else:
        raise TypeError(f"`source` must be a path or a URDF string, got {type(source).__name__}")
    # A pull parser reports namespace declarations, which the tree itself drops.
    parser = ET.XMLPullParser(events=("start-ns", "end"))
    try:
        parser.feed(data)
        parser.close()
    except ET.ParseError as e:
        text = data if isinstance(data, str) else data.decode("utf-8", "replace")
        if "xacro:" in text:  # xacro elements without a declared namespace
            raise ValueError(f"{where} is xacro, not URDF: run xacro on it first") from e
        raise ValueError(f"{where} is not valid XML: {e}") from e
    root = None
    for event, item in parser.read_events():
        if event == "start-ns" and "xacro" in item[1]:
            raise ValueError(f"{where} is xacro (namespace {item[1]}), not URDF: run xacro "
                             "on it first")
        root = item if event == "end" else root  # the root element ends last
    if root.tag != "robot":
        raise ValueError(f"{where} is not a URDF: its root element is <{root.tag}>, "
                         "not <robot>")
    return root


def _joints(root, links):
    """{child link: _Joint} of every <joint>, checked to form a tree over the links."""
    parent_joint = {}
    for e in root.findall("joint"):
        name, type_ = e.get("name"), e.get("type")
        parent, child = e.find("parent"), e.find("child")
        if not name:
            raise ValueError("a <joint> has no name attribute")
        if not type_:
            raise ValueError(f"joint {name!r} has no type attribute")
        if parent is None or child is None or not parent.get("link") or not child.get("link"):
            raise ValueError(f"joint {name!r} needs <parent link=...> and <child link=...>")
        j = _Joint(name, type_, parent.get("link"), child.get("link"), e)
        for link in (j.parent, j.child):
            if link not in links:
                raise ValueError(f"joint {name!r} refers to link {link!r}, which is not "
                                 "defined")
        if j.child in parent_joint:
            raise ValueError(f"link {j.child!r} is the child of two joints, "
                             f"{parent_joint[j.child].name!r} and {name!r}: not a tree")
        parent_joint[j.child] = j
    return parent_joint


def _default_tip(base_link, children):
    """The single leaf below base_link, else tool0 if below it, else ValueError."""
    below, stack = [], [base_link]
    while stack:  # depth first; one parent per link, so a link seen twice means a loop
        link = stack.pop()
        if link in below:
            raise ValueError(f"the joints below base_link {base_link!r} form a loop at link "
                             f"{link!r}")
        below.append(link)
        stack.extend(reversed(children.get(link, [])))
    leaves = [link for link in below if link not in children]
    if len(leaves) == 1:
        return leaves[0]
    if TOOL0 in below:
        return TOOL0
    raise ValueError(f"base_link {base_link!r} has {len(leaves)} leaf links below it "
                     f"({', '.join(leaves)}) and none is {TOOL0!r}: pass tip_link")


def _path(base_link, tip_link, parent_joint):
    """The joints from base_link down to tip_link; ValueError if tip_link is not below."""
    path, link = [], tip_link
    while link != base_link:
        j = parent_joint.get(link)
        if j is None:
            raise ValueError(f"tip_link {tip_link!r} is not below base_link {base_link!r}: "
                             f"walking up from it ends at the root {link!r}")
        if len(path) > len(parent_joint):
            raise ValueError(f"the joints above link {tip_link!r} form a loop")
        path.append(j)
        link = j.parent
    return path[::-1]


def _poe(path, base_link, tip_link, name):
    """H, P, R_nT, limits of a path of joints: the joint frames at q = 0 (frame i = frame
    i-1 * origin_i), each moving joint's axis and origin taken from its frame."""
    R_0i, p_0i = np.eye(3), np.zeros(3)  # joint frame i in the base frame, at q = 0
    H, points, limits, names = [], [], [], []
    for j in path:
        xyz, (roll, pitch, yaw) = _origin(j)
        p_0i = p_0i + R_0i @ xyz
        R_0i = R_0i @ rpy(roll, pitch, yaw)
        if j.type == "fixed":
            continue
        if j.type in UNSUPPORTED:
            raise ValueError(f"joint {j.name!r} is {j.type}: only revolute, continuous and "
                             "fixed joints are supported in the chain")
        if j.type not in MOVING:
            raise ValueError(f"joint {j.name!r} has unknown type {j.type!r}")
        if j.element.find("mimic") is not None:
            raise ValueError(f"joint {j.name!r} is a mimic joint (of "
                             f"{j.element.find('mimic').get('joint')!r}): mimic joints in "
                             "the chain are not supported")
        H.append(R_0i @ _axis(j))
        points.append(p_0i)
        limits.append(_limits(j))
        names.append(j.name)
    if not H:
        raise ValueError(f"there is no revolute or continuous joint between {base_link!r} "
                         f"and {tip_link!r}")
    # P: p_01 = the first joint origin, p_{i,i+1} the differences, p_nT to the tip frame.
    points = np.array(points + [p_0i]).T
    P = np.column_stack([points[:, 0], np.diff(points, axis=1)])
    return URDFChain(np.array(H).T, P, R_0i, np.array(limits, dtype=float), tuple(names),
                     base_link, tip_link, name)


def _numbers(j, element, attribute, default):
    """Three finite floats from a space-separated attribute."""
    text = element.get(attribute) if element is not None else None
    if text is None:
        return np.array(default, dtype=float)
    try:
        values = [float(x) for x in text.split()]
    except ValueError:
        values = []
    if len(values) != 3 or not all(map(math.isfinite, values)):
        hint = " (a xacro expression: run xacro first)" if "${" in text else ""
        raise ValueError(f"joint {j.name!r}: {element.tag} {attribute}={text!r} must be three "
                         f"finite numbers{hint}")
    return np.array(values)


def _origin(j):
    e = j.element.find("origin")
    return _numbers(j, e, "xyz", (0, 0, 0)), _numbers(j, e, "rpy", (0, 0, 0))


def _axis(j):
    h = _numbers(j, j.element.find("axis"), "xyz", (1, 0, 0))
    norm = np.linalg.norm(h)
    if norm < 1e-12:
        raise ValueError(f"joint {j.name!r} has a zero axis ({' '.join(map(str, h))})")
    return h / norm


def _limits(j):
    """[lower, upper] in rad: +-inf for a continuous joint or a revolute one without
    <limit>; a missing lower or upper attribute is 0, as in the URDF spec."""
    e = j.element.find("limit")
    if j.type == "continuous" or e is None:
        return [-math.inf, math.inf]
    try:
        lower, upper = float(e.get("lower", 0.0)), float(e.get("upper", 0.0))
    except ValueError:
        raise ValueError(f"joint {j.name!r}: limit lower={e.get('lower')!r} "
                         f"upper={e.get('upper')!r} must be numbers") from None
    if not lower <= upper:
        raise ValueError(f"joint {j.name!r}: limit lower {lower} is above upper {upper}")
    return [lower, upper]
