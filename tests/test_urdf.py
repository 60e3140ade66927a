"""geoik.urdf.load_chain: URDF chains as POE arrays, judged by urchin's forward kinematics
(a URDF implementation we did not write) and, for the UR5e, by the geoik preset."""

import pathlib

import numpy as np
import pytest
import urchin

import geoik
from geoik.kinematics import rot_stack
from geoik.poses import rpy
from geoik.urdf import URDFChain, load_chain

DATA = pathlib.Path(__file__).parent / "data" / "urdf"
N = 200
TOL = 1e-12  # rotations absolute; positions relative to the arm's size


def poe_fk(chain, q):
    """R_0T = R(h1, q1) ... R(hn, qn) R_nT and p_0T = p_01 + R_01 p_12 + ... + R_0n p_nT for
    q (N, n)."""
    R_0i = np.broadcast_to(np.eye(3), (len(q), 3, 3))
    p_0T = np.broadcast_to(chain.P[:, 0], (len(q), 3))
    for i in range(q.shape[1]):
        R_0i = R_0i @ rot_stack(chain.H[:, i], q[:, i])
        p_0T = p_0T + R_0i @ chain.P[:, i + 1]
    return R_0i @ chain.R_nT, p_0T


def random_q(chain, seed):
    """N configurations within the limits (continuous joints within +-2pi)."""
    lo, hi = np.clip(chain.limits, -2 * np.pi, 2 * np.pi).T
    return np.random.default_rng(seed).uniform(lo, hi, size=(N, len(lo)))


def size(chain):
    """The arm's size: the sum of its link lengths, a bound on its reach from p_01."""
    return np.linalg.norm(chain.P, axis=0).sum()


def urchin_fk(path, chain, q):
    """base_link -> tip_link by urchin, (N, 4, 4); the other joints at 0."""
    model = urchin.URDF.load(str(path), lazy_load_meshes=True)
    cfgs = {name: q[:, i] for i, name in enumerate(chain.joint_names)}
    T_base = model.link_fk_batch(cfgs, link=chain.base_link)
    T_tip = model.link_fk_batch(cfgs, link=chain.tip_link)
    return np.linalg.inv(T_base) @ T_tip


CHAINS = [  # file, base_link, tip_link (None: the default), number of joints
    ("ur5e.urdf", None, None, 6),
    ("ur5e.urdf", None, "flange", 6),
    ("ur5e.urdf", "base_link_inertia", "wrist_3_link", 6),
    ("ur5e.urdf", "upper_arm_link", "wrist_2_link", 3),
    ("arm7.urdf", None, None, 7),
    ("fixed_middle.urdf", None, None, 4),
    ("fixed_middle.urdf", "mount_2", "sensor", 2),
    ("fixed_middle.urdf", "pedestal", "link_d", 4),
    ("tree.urdf", None, "left_tip", 3),
    ("tree.urdf", "left_base", "left_3", 3),
    ("tree.urdf", None, "right_tip", 2),
    ("tree.urdf", None, "camera", 1),
    ("bad_mimic.urdf", None, "finger_left", 2),  # the mimic joint is on another branch
]


@pytest.mark.parametrize("file, base, tip, n", CHAINS)
def test_fk_agrees_with_urchin(file, base, tip, n):
    chain = load_chain(DATA / file, base_link=base, tip_link=tip)
    assert isinstance(chain, URDFChain) and len(chain.joint_names) == n
    for a, shape in ((chain.H, (3, n)), (chain.P, (3, n + 1)), (chain.R_nT, (3, 3)),
                     (chain.limits, (n, 2))):
        assert a.shape == shape and a.dtype == np.float64
    np.testing.assert_allclose(np.linalg.norm(chain.H, axis=0), 1, atol=1e-15)
    q = random_q(chain, seed=n)
    R, p = poe_fk(chain, q)
    T = urchin_fk(DATA / file, chain, q)
    np.testing.assert_allclose(R, T[:, :3, :3], rtol=0, atol=TOL)
    np.testing.assert_allclose(p, T[:, :3, 3], rtol=0, atol=TOL * size(chain))
    if n == 6:  # and geoik's own forward kinematics takes the arrays as they are
        R6, p6 = geoik.fwdkin(geoik.Kinematics(chain.H, chain.P, chain.R_nT), q)
        np.testing.assert_allclose(R6, R, rtol=0, atol=TOL)
        np.testing.assert_allclose(p6, p, rtol=0, atol=TOL * size(chain))


def test_ur5e_is_the_preset():
    # The preset works in UR's Base frame; the description's base_link is that frame turned
    # by pi about z (the fixed joint base_link -> base_link_inertia), and tool0 is the
    # preset's tool (the flange, DH frame 6). Found at q = 0, then checked at random q.
    chain = load_chain(DATA / "ur5e.urdf")
    preset = geoik.robot("ur5e")
    R0, p0 = poe_fk(chain, np.zeros((1, 6)))
    R0_preset, p0_preset = preset.fk(np.zeros(6))
    R_fix = R0[0] @ R0_preset.T  # base_link <- UR Base, assuming the same tool frame
    p_fix = p0[0] - R_fix @ p0_preset
    np.testing.assert_allclose(R_fix, rpy(0, 0, np.pi), atol=1e-15)
    np.testing.assert_allclose(p_fix, 0, atol=1e-15)

    q = random_q(chain, seed=1)
    R, p = poe_fk(chain, q)
    R_preset, p_preset = preset.fk(q)
    np.testing.assert_allclose(R, R_fix @ R_preset, atol=TOL)  # tool: the same frame
    np.testing.assert_allclose(p, p_preset @ R_fix.T, atol=TOL * size(chain))
    R_ros, p_ros = geoik.robot("ur5e", base="ros").fk(q)  # the preset in base_link itself
    np.testing.assert_allclose(R, R_ros, atol=TOL)
    np.testing.assert_allclose(p, p_ros, atol=TOL * size(chain))
    np.testing.assert_array_equal(chain.limits, preset.limits)


def test_limits_and_joint_names():
    arm7 = load_chain(DATA / "arm7.urdf")
    assert arm7.joint_names == tuple(f"joint{i}" for i in range(1, 8))
    np.testing.assert_array_equal(arm7.limits, [[-2.9, 2.9], [-1.76, 1.76], [-2.9, 2.9],
                                                [-3.07, -0.07], [-2.9, 2.9], [-0.02, 3.75],
                                                [-np.inf, np.inf]])  # joint7: continuous
    fixed = load_chain(DATA / "fixed_middle.urdf")
    assert fixed.joint_names == ("joint_a", "joint_b", "joint_c", "joint_d")
    np.testing.assert_array_equal(fixed.limits, [[-3, 3], [-2, 2.5], [-2.8, 2.8],
                                                 [-np.inf, np.inf]])
    right = load_chain(DATA / "tree.urdf", tip_link="right_tip")
    assert right.joint_names == ("right_j1", "right_j2")
    np.testing.assert_array_equal(right.limits, [[-1.5, 1.5], [-np.inf, np.inf]])
    ur5e = load_chain(DATA / "ur5e.urdf")
    assert ur5e.joint_names == ("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                "wrist_1_joint", "wrist_2_joint", "wrist_3_joint")
    assert ur5e.name == "ur5e" and load_chain(DATA / "tree.urdf", tip_link="camera").name == \
        "two_arms"


def test_limits_a_file_leaves_out():
    # A revolute joint without <limit> (which urdfdom and urchin reject) is read as unlimited;
    # a missing lower or upper attribute is 0, as the URDF spec says.
    chain = load_chain(robot(*TWO, link("c"), joint("j", "revolute", "a", "b"),
                             joint("k", "revolute", "b", "c", '<limit upper="1.5"/>')))
    np.testing.assert_array_equal(chain.limits, [[-np.inf, np.inf], [0, 1.5]])


def test_default_links():
    # A chain: its root and its single leaf.
    arm7 = load_chain(DATA / "arm7.urdf")
    assert (arm7.base_link, arm7.tip_link) == ("link0", "tcp")
    fixed = load_chain(DATA / "fixed_middle.urdf")
    assert (fixed.base_link, fixed.tip_link) == ("world", "ee")
    # Two leaves (base and tool0), one of them tool0: tool0.
    ur5e = load_chain(DATA / "ur5e.urdf")
    assert (ur5e.base_link, ur5e.tip_link) == ("base_link", "tool0")
    # The leaves below a base_link other than the root: here a single one.
    right = load_chain(DATA / "tree.urdf", base_link="right_1")
    assert (right.tip_link, right.joint_names) == ("right_tip", ("right_j2",))
    left = load_chain(DATA / "tree.urdf", base_link="left_1", tip_link="left_tip")
    assert left.joint_names == ("left_j2", "left_j3")
    with pytest.raises(ValueError, match=r"base_link 'torso' has 4 leaf links below it "
                       r"\(left_tip, left_finger, right_tip, camera\) and none is 'tool0': "
                       r"pass tip_link"):
        load_chain(DATA / "tree.urdf")
    with pytest.raises(ValueError, match=r"'left_2' has 2 leaf links below it "
                       r"\(left_tip, left_finger\)"):
        load_chain(DATA / "tree.urdf", base_link="left_2")


def test_default_base_is_the_root_and_the_tip_may_be_inside_the_chain():
    chain = load_chain(DATA / "ur5e.urdf", tip_link="wrist_2_link")
    assert chain.base_link == "base_link" and len(chain.joint_names) == 5


def test_sources_path_str_and_xml_text():
    path = DATA / "fixed_middle.urdf"
    text = path.read_text()
    chains = [load_chain(path), load_chain(str(path)), load_chain(text),
              load_chain("\n  " + text.split("?>", 1)[1])]  # no declaration, leading blanks
    for c in chains[1:]:
        for a, b in zip(c, chains[0]):
            np.testing.assert_array_equal(a, b)
    with pytest.raises(TypeError, match="`source` must be a path or a URDF string"):
        load_chain(text.encode())
    with pytest.raises(FileNotFoundError):
        load_chain(DATA / "no_such.urdf")


# Small URDFs written inline for the errors the files do not cover.
def robot(*body, name="r"):
    return f'<robot name="{name}">' + "".join(body) + "</robot>"


def link(name):
    return f'<link name="{name}"/>'


def joint(name, type_, parent, child, extra=""):
    return (f'<joint name="{name}" type="{type_}"><parent link="{parent}"/>'
            f'<child link="{child}"/>{extra}</joint>')


TWO = (link("a"), link("b"))

ERRORS = [
    (DATA / "bad_broken.urdf", {}, r"bad_broken.urdf is not valid XML: unclosed token"),
    ("<robot name='r'><link name='a'></robot>", {}, r"the URDF string is not valid XML"),
    ("<html><body/></html>", {}, r"not a URDF: its root element is <html>, not <robot>"),
    (DATA / "bad_xacro.urdf.xacro", {},
     r"bad_xacro.urdf.xacro is xacro \(namespace http://www.ros.org/wiki/xacro\), not URDF: "
     r"run xacro on it first"),
    (robot(*TWO, '<xacro:include filename="arm.xacro"/>'), {},
     r"the URDF string is xacro, not URDF: run xacro on it first"),
    (robot(*TWO, joint("j", "revolute", "a", "b", '<origin xyz="0 0 ${d1}"/>')), {},
     r"joint 'j': origin xyz='0 0 \$\{d1\}' must be three finite numbers \(a xacro "
     r"expression: run xacro first\)"),
    (robot(*TWO, joint("j", "revolute", "a", "b", '<axis xyz="0 1"/>')), {},
     r"joint 'j': axis xyz='0 1' must be three finite numbers$"),
    (DATA / "bad_prismatic.urdf", {},
     r"joint 'slide' is prismatic: only revolute, continuous and fixed joints"),
    (robot(*TWO, joint("j", "planar", "a", "b")), {}, r"joint 'j' is planar"),
    (robot(*TWO, joint("j", "floating", "a", "b")), {}, r"joint 'j' is floating"),
    (robot(*TWO, joint("j", "screw", "a", "b")), {}, r"joint 'j' has unknown type 'screw'"),
    (DATA / "bad_mimic.urdf", {"tip_link": "finger_right"},
     r"joint 'right_finger_joint' is a mimic joint \(of 'finger_joint'\): mimic joints in "
     r"the chain are not supported"),
    (DATA / "bad_zero_axis.urdf", {}, r"joint 'bad_axis' has a zero axis"),
    (DATA / "ur5e.urdf", {"base_link": "world"}, r"unknown base_link 'world': no such link "
     r"in 'ur5e'"),
    (DATA / "ur5e.urdf", {"tip_link": "tcp"}, r"unknown tip_link 'tcp': no such link in "
     r"'ur5e'"),
    (DATA / "ur5e.urdf", {"base_link": "wrist_1_link", "tip_link": "shoulder_link"},
     r"tip_link 'shoulder_link' is not below base_link 'wrist_1_link': walking up from it "
     r"ends at the root 'base_link'"),
    (DATA / "tree.urdf", {"base_link": "left_base", "tip_link": "right_tip"},
     r"tip_link 'right_tip' is not below base_link 'left_base'"),
    (DATA / "ur5e.urdf", {"tip_link": "base_link"},
     r"no revolute or continuous joint between 'base_link' and 'base_link'"),
    (DATA / "ur5e.urdf", {"tip_link": "base"},
     r"no revolute or continuous joint between 'base_link' and 'base'"),
    (robot(*TWO), {}, r"the URDF has 2 root links \(a, b\): pass base_link"),
    (robot(*TWO, joint("j", "revolute", "a", "b"), name=""), {},
     r"the <robot> element has no name attribute"),
    (robot(*TWO, joint("j", "revolute", "a", "ghost")), {},
     r"joint 'j' refers to link 'ghost', which is not defined"),
    (robot(*TWO, link("c"), joint("j", "revolute", "a", "b"), joint("k", "revolute", "c", "b")),
     {}, r"link 'b' is the child of two joints, 'j' and 'k': not a tree"),
    (robot(*TWO, joint("j", "revolute", "a", "b", '<limit lower="2" upper="1"/>')), {},
     r"joint 'j': limit lower 2.0 is above upper 1.0"),
    (robot(*TWO, '<joint name="j"><parent link="a"/><child link="b"/></joint>'), {},
     r"joint 'j' has no type attribute"),
    (robot(*TWO, '<joint name="j" type="revolute"><parent link="a"/></joint>'), {},
     r"joint 'j' needs <parent link=...> and <child link=...>"),
]


@pytest.mark.parametrize("source, kwargs, match", ERRORS)
def test_errors(source, kwargs, match):
    with pytest.raises(ValueError, match=match):
        load_chain(source, **kwargs)


def test_a_loop_is_an_error_not_a_hang():
    loop = robot(*TWO, link("c"), joint("j", "revolute", "a", "b"),
                 joint("k", "revolute", "b", "c"), joint("l", "revolute", "c", "b"))
    with pytest.raises(ValueError, match="child of two joints"):
        load_chain(loop)
    ring = robot(*TWO, link("root"), link("tip"), joint("j", "revolute", "a", "b"),
                 joint("k", "revolute", "b", "a"), joint("m", "revolute", "root", "tip"))
    with pytest.raises(ValueError, match=r"the joints below base_link 'a' form a loop at "
                       r"link 'a'"):
        load_chain(ring, base_link="a")
    with pytest.raises(ValueError, match=r"the joints above link 'b' form a loop"):
        load_chain(ring, base_link="root", tip_link="b")
