"""Adapters that put other inverse-kinematics packages onto geoik's frames and layout.

Each adapter solves poses given in geoik's frames (robot.fk's base and tool) and returns
joint vectors in geoik's joint convention, so every solver is measured by the same forward
kinematics. The mappings:
- eaik (EAIK, TU Munich), its binding `Robot(H, P, I, [], True)` (what `HPRobot(H, P)`
  builds), for every arm it finds a decomposition of (`has_known_decomposition()`; it
  decomposes general 6R arms itself): the same POE model; it has no tool rotation, so it
  solves for R_06 = R_0T R_6T^T and its joints are ours.
- ik-geo (the Rust IK-Geo package), the constructor of geoik's family (IK_GEO_FAMILIES:
  `Robot.three_parallel_two_intersecting(H, P)` for "ur", `spherical_two_parallel`,
  `spherical_two_intersecting`). Its solvers assume the structure exactly, and in its own
  form: the joint origins of each group of axes that meet moved to their common point (the
  wrist centre; the point where axes 1 and 2 meet), which changes no pose. So it is offered
  for arms exactly in the family only. As for eaik otherwise, except that ik-geo 1.0.3 reads
  and returns rotation matrices transposed (row-major NumPy taken as column-major): the
  adapter passes R_06^T and transposes what its FK returns. Without that, the mapping error
  is 1.9 and no solution reproduces its pose.
- ur-analytic-ik, one module per UR model: UR's DH frames, which are geoik's presets' frames
  (base = UR Base, tool = DH frame 6), so the 4x4 pose and the joints pass through unchanged.
  It has no least-squares answers and no flags.
- ssik, its prebuilt arms (`ssik.list_arms()`, one module each) for the presets SSIK_ARMS
  names: its base and tool frames are its source URDF's, so the adapter finds the fixed
  transforms B (its base in ours) and E (our tool in its tool frame) from both forward
  kinematics at ssik_fit_q (T_geoik = B T_ssik E, a hand-eye fit) and keeps the arm only when
  its mapping error on ssik_check_q is within SSIK_MATCH: the same joints and kinematics up
  to the frames. It solves `solve(T, respect_limits=False, enumerate_windings=False)`: every
  branch once, the joint limits ignored as geoik's ik does. No least-squares answers (an
  unreachable pose gets none) and no flags. On a 7-joint arm that call returns ssik's own
  sampling of the self-motion (128 rows on the iiwa); SSIK(robot, respect_limits=True) keeps
  the rows within the limits, as geoik's ik_all does.
- EAIKLocked, EAIK on a 7-joint arm with one joint fixed when its robot is built (its
  fixed_axes): the 6R arm left, decomposed by EAIK, for that one angle.
`Peer.mapping_error(q)` measures each mapping: the largest difference between the peer's own
forward kinematics, mapped back, and geoik's.

An adapter is three steps: inputs() maps the poses into the peer's frames and builds the
arguments of its native call, `native` is that call, results() converts its answer. The
evaluation judges the answers through all three (ik) and times `native` alone, on inputs
prepared beforehand (timing.py).

The packages are optional (`pip install geoik[compare]`); `available(robot)` lists those that
import and support the robot.
"""

import functools
import importlib
import importlib.metadata

import numpy as np

from ..kinematics import Kinematics
from ..poses import transform


class Peer:
    """A peer solver bound to one robot. Subclasses set `name`, `package`, `call` (the native
    call, as the report names it), `inputs_note` (what inputs() prepares) and, in __init__,
    `native`: the package's own one-pose call, which inputs() feeds and results() reads."""

    name = package = call = inputs_note = ""

    def __init__(self, robot):
        self.robot = robot
        self.R_6T = robot.kin.R_6T
        self.version = importlib.metadata.version(self.package)

    def inputs(self, R, p):
        """Poses R (N, 3, 3), p (N, 3) in geoik's frames -> one argument tuple of `native` per
        pose, in the peer's frames, types and layout (prepared before any clock starts)."""
        raise NotImplementedError

    def results(self, out):
        """What `native` returned -> (Q (M, 6), is_ls (M,) or None when not flagged)."""
        raise NotImplementedError

    def ik(self, R, p):
        """The adapter: one pose in geoik's frames -> (Q (M, 6), is_ls (M,) or None)."""
        args = self.inputs(np.asarray(R, dtype=float)[None], np.asarray(p, dtype=float)[None])
        return self.results(self.native(*args[0]))

    def fk(self, q):
        """The peer's forward kinematics of one q (6,), mapped into geoik's frames: (R, p)."""
        raise NotImplementedError

    def mapping_error(self, q):
        """Largest entry of |R - R_geoik| and |p - p_geoik| over the rows of q (N, 6)."""
        R, p = self.robot.fk(q)
        worst = 0.0
        for i in range(len(q)):
            R_i, p_i = self.fk(q[i])
            worst = max(worst, np.abs(R_i - R[i]).max(), np.abs(p_i - p[i]).max())
        return worst


class EAIK(Peer):
    name, package = "EAIK", "eaik"
    call = "Robot.calculate_IK(T)"
    inputs_note = "T the 4x4 NumPy array of R_06 = R R_6T^T and p"
    batch_call = "Robot.calculate_IK_batched(list of T, threads)"

    def __init__(self, robot):
        super().__init__(robot)
        # optional package (geoik[compare]): imported only when this peer is used
        from eaik.pybindings.EAIK import Robot
        # EAIK's binding itself, built as HPRobot(H.T, P.T) builds it: no Python wrapper
        # between the clock and the C++ call.
        self._robot = Robot(robot.kin.H, robot.kin.P, np.eye(3), [], True)
        if not self._robot.has_known_decomposition():
            raise LookupError("EAIK finds no decomposition of this arm")
        self.native = self._robot.calculate_IK
        self.native_batch = self._robot.calculate_IK_batched

    def inputs(self, R, p):
        return [(T,) for T in transform(R @ self.R_6T.T, p)]

    def batch_inputs(self, R, p):
        """The list of 4x4 arrays native_batch(poses, threads) takes."""
        return [T for T, in self.inputs(R, p)]

    def results(self, s):
        return np.asarray(s.Q, dtype=float).reshape(-1, 6), np.asarray(s.is_LS, dtype=bool)

    def fk(self, q):
        T = self._robot.fwdkin(np.asarray(q, dtype=float))
        return T[:3, :3] @ self.R_6T, T[:3, 3]


class EAIKLocked(EAIK):
    """EAIK on a 7R arm: its robot built with one joint fixed (EAIK's fixed_axes, what
    `HPRobot(H, P, fixed_axes=[(joint, angle)])` builds), which it decomposes as a 6R arm; it
    returns 7 joints, the fixed one at its angle."""

    def __init__(self, robot, joint, angle):
        Peer.__init__(self, robot)
        from eaik.pybindings.EAIK import Robot
        self._robot = Robot(robot.kin.H, robot.kin.P, np.eye(3), [(int(joint), float(angle))],
                            True)
        if not self._robot.has_known_decomposition():
            raise LookupError(f"EAIK finds no decomposition of this arm with joint {joint} "
                              "fixed")
        self.native = self._robot.calculate_IK
        self.call = f"Robot(H, P, I, [({joint}, {angle})]).calculate_IK(T)"

    def results(self, s):
        return np.asarray(s.Q, dtype=float).reshape(-1, 7), np.asarray(s.is_LS, dtype=bool)


def _meet(kin, i, j):
    """The point where axes i and j of kin meet at q = 0 (the midpoint of their closest
    points)."""
    o = np.cumsum(kin.P[:, :-1], axis=1)  # joint origins
    h_i, h_j, d = kin.H[:, i], kin.H[:, j], o[:, j] - o[:, i]
    A = np.array([[h_i @ h_i, -(h_i @ h_j)], [h_i @ h_j, -(h_j @ h_j)]])
    s, t = np.linalg.lstsq(A, np.array([d @ h_i, d @ h_j]), rcond=None)[0]
    return 0.5 * (o[:, i] + s * h_i + o[:, j] + t * h_j)


def slid(kin, groups):
    """kin with the origins of each group of joints (a tuple of indices whose axes meet) moved
    along their axes to the point where the group's last two axes meet: the same forward
    kinematics, the joint origins of a solver that assumes them there."""
    o = np.cumsum(kin.P[:, :-1], axis=1)
    tip = o[:, -1] + kin.P[:, -1]
    moved = o.copy()
    for group in groups:
        x = _meet(kin, group[-2], group[-1])
        for i in group:
            h = kin.H[:, i]
            moved[:, i] = o[:, i] + ((x - o[:, i]) @ h) * h
    P = np.column_stack([moved[:, 0], np.diff(moved, axis=1), tip - moved[:, -1]])
    return Kinematics(kin.H, P, kin.R_6T)


# geoik family -> (ik-geo constructor, the groups of joints whose origins its form puts at
# one point). Checked on the packaged URDFs, by round trips: three_parallel_two_intersecting
# with axes 1, 2 and 5, 6 met; spherical_two_parallel with the wrist (4, 5, 6) met;
# spherical_two_intersecting with the wrist and axes 1, 2 met.
IK_GEO_FAMILIES = {
    "ur": ("three_parallel_two_intersecting", ((0, 1), (4, 5))),
    "spherical_two_parallel": ("spherical_two_parallel", ((3, 4, 5),)),
    "spherical_two_intersecting": ("spherical_two_intersecting", ((0, 1), (3, 4, 5))),
}


class IKGeo(Peer):
    name, package = "ik-geo", "ik-geo"
    call = "Robot.get_ik(R, t)"
    inputs_note = "R = R_06^T and t = p as Python lists"

    def __init__(self, robot):
        super().__init__(robot)
        family = robot.family.name
        if family not in IK_GEO_FAMILIES:
            raise LookupError(f"no ik-geo solver is mapped to the {family!r} family")
        if not robot.exact:
            raise LookupError(f"ik-geo's solvers assume the {family!r} structure exactly; "
                              "this arm is only near it")
        constructor, groups = IK_GEO_FAMILIES[family]
        # optional package (geoik[compare]): imported only when this peer is used
        import ik_geo
        kin = slid(robot.kin, groups)
        self._robot = getattr(ik_geo.Robot, constructor)(kin.H.T, kin.P.T)
        self.call = f"Robot.{constructor}(H, P).get_ik(R, t)"
        self.native = self._robot.get_ik

    def inputs(self, R, p):
        # Transposed (see the module note); lists, which its binding takes faster than NumPy
        # arrays (measured here: 5.6 against 6.5 us a call).
        Rt = np.swapaxes(R @ self.R_6T.T, -1, -2)
        return [(R_i.tolist(), p_i.tolist()) for R_i, p_i in zip(Rt, p)]

    def results(self, sols):
        Q = np.array([q for q, _ in sols], dtype=float).reshape(-1, 6)
        return Q, np.array([ls for _, ls in sols], dtype=bool)

    def fk(self, q):
        R, p = self._robot.forward_kinematics(np.asarray(q, dtype=float))
        return np.asarray(R).T @ self.R_6T, np.asarray(p)


class URAnalyticIK(Peer):
    name, package = "ur-analytic-ik", "ur-analytic-ik"
    inputs_note = "T the 4x4 NumPy array of R and p (row-major, its Matrix4x4)"

    def __init__(self, robot):
        super().__init__(robot)
        # optional package (geoik[compare]): imported only when this peer is used
        import ur_analytic_ik
        model = getattr(ur_analytic_ik, robot.name or "", None)
        if model is None:
            raise LookupError(f"ur-analytic-ik has no model {robot.name!r}")
        self._model = model
        self.native = model.inverse_kinematics
        self.call = f"{robot.name}.inverse_kinematics(T)"

    def inputs(self, R, p):
        return [(T,) for T in transform(R, p)]

    def results(self, sols):
        return np.array(sols, dtype=float).reshape(-1, 6), None

    def fk(self, q):
        T = self._model.forward_kinematics(*np.asarray(q, dtype=float))
        return T[:3, :3], T[:3, 3]


# Our preset -> ssik's prebuilt arm (ssik.list_arms() names) where both name the same model;
# each is used only when its kinematics agree (SSIK_MATCH). Measured with ssik 8.2.0: the URDF
# arms within 1e-14 (kuka_kr210_r2700: 9e-15), the UR arms 2e-11 (ur5) to 7e-10 (ssik's UR
# URDFs round pi/2 to 1.570796327).
SSIK_ARMS = {
    "abb_irb120": "irb120_ik", "abb_irb1600": "irb1600_ik", "abb_irb6700": "irb6700_ik",
    "denso_vs060": "vs060_ik", "dobot_cr5": "cr5_ik", "dobot_nova5": "nova5_ik",
    "doosan_m0609": "m0609_ik", "fanuc_lrmate200id": "lrmate200id_ik",
    "fanuc_m710ic": "fanuc_m710ic_ik", "fanuc_r2000ic_210l": "r2000ic210l_ik",
    "hyundai_hh020": "hh020_ik", "kawasaki_rs007n": "rs007n_ik",
    "kinova_j2s6s300": "j2s6s300_ik", "kuka_kr210_r2700": "kr210_r2700_ik",
    "kuka_kr6_r900": "kr6_r900_ik", "mitsubishi_rv4fr": "rv4fr_ik", "puma560": "puma560_ik",
    "staubli_rx160": "rx160_ik", "trossen_viperx300s": "viperx300s_ik",
    "trossen_widowx250s": "widowx250s_ik", "unitree_z1": "z1_ik", "yaskawa_gp8": "gp8_ik",
    "ur5": "ur5_ik", "ur3e": "ur3e_ik", "ur5e": "ur5e_ik", "ur7e": "ur7e_ik",
    "ur10e": "ur10e_ik", "ur12e": "ur12e_ik", "ur16e": "ur16e_ik", "ur20": "ur20_ik",
    "ur30": "ur30_ik",
    # the cobots no closed-form family fits (and the two near spherical ones)
    "fanuc_crx5ia": "fanuc_crx5ia_ik", "fanuc_crx10ia": "fanuc_crx10ia_ik",
    "fanuc_crx10ia_l": "fanuc_crx10ial_ik", "fanuc_crx20ia_l": "fanuc_crx20ial_ik",
    "fanuc_crx30ia": "fanuc_crx30ia_ik", "yaskawa_hc10": "hc10_ik", "ufactory_xarm6": "xarm6_ik",
    "kinova_gen3_lite": "gen3_lite_ik",  # (ssik's jaco2_ik is 8.1e-7 m off kinova_jaco2)
    "rokae_xmate_cr7": "xmatecr7_ik", "rokae_xmate_sr3": "xmatesr3_ik",
    "doosan_m1013": "m1013_ik",  # (ssik's piper_ik is another PiPER model than agilex_piper)
    # 7-joint arms (its rizon4_ik is 5.5e-3 off flexiv_rizon4 after the best frame fit)
    "kuka_iiwa7": "iiwa7_ik", "kuka_iiwa14": "iiwa14_ik", "franka_panda": "franka_panda_ik",
    "franka_fr3": "fr3_ik", "kinova_gen3": "gen3_ik", "ufactory_xarm7": "xarm7_ik",
    "rokae_xmate_pro7": "xmatepro7_ik",
}
SSIK_MATCH = 1e-9  # largest |T_geoik - B T_ssik E| entry (m, or rotation entries) accepted


def ssik_fit_q(dof):
    """The joint vectors (24, dof) the frames are fitted on (the first q = 0)."""
    q = np.random.default_rng(20240601).uniform(-np.pi, np.pi, (24, dof))
    q[0] = 0.0
    return q


def ssik_check_q(dof):
    """The joint vectors (64, dof) the fitted mapping is checked on."""
    return np.random.default_rng(20240602).uniform(-np.pi, np.pi, (64, dof))


def _rotvec(R):
    """Rotation vector (axis times angle) of R (3, 3), angle in (0, pi)."""
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    angle = np.arctan2(np.linalg.norm(w) / 2, (np.trace(R) - 1) / 2)
    return w / np.linalg.norm(w) * angle


def fit_frames(T_ours, T_theirs):
    """B, E (4, 4) with T_ours[i] = B T_theirs[i] E for poses (N, 4, 4) of the same q, q[0]
    any: the relative motions A_i = T_ours[0]^-1 T_ours[i], C_i = T_theirs[0]^-1 T_theirs[i]
    satisfy C_i E = E A_i, so R_E turns the rotation vectors of A_i into those of C_i (a
    Kabsch fit) and t_E solves (R_Ci - I) t_E = R_E t_Ai - t_Ci in least squares."""
    inv = np.linalg.inv
    A = [inv(T_ours[0]) @ T for T in T_ours[1:]]
    C = [inv(T_theirs[0]) @ T for T in T_theirs[1:]]
    a = np.array([_rotvec(x[:3, :3]) for x in A])
    c = np.array([_rotvec(x[:3, :3]) for x in C])
    U, _, Vt = np.linalg.svd(c.T @ a)
    R_E = U @ np.diag([1.0, 1.0, np.linalg.det(U @ Vt)]) @ Vt
    M = np.concatenate([x[:3, :3] - np.eye(3) for x in C])
    b = np.concatenate([R_E @ y[:3, 3] - x[:3, 3] for x, y in zip(C, A)])
    E = np.eye(4)
    E[:3, :3], E[:3, 3] = R_E, np.linalg.lstsq(M, b, rcond=None)[0]
    return T_ours[0] @ inv(E) @ inv(T_theirs[0]), E


class SSIK(Peer):
    name, package = "ssik", "ssik"
    inputs_note = "T the 4x4 NumPy array of B^-1 [R p] E^-1 (ssik's base and tool frames)"

    def __init__(self, robot, respect_limits=False):
        super().__init__(robot)
        arm = SSIK_ARMS.get(robot.name or "")
        if arm is None:
            raise LookupError(f"ssik ships no arm mapped to {robot.name!r}")
        # optional package (geoik[compare]): imported only when this peer is used
        import ssik
        path = {a.name: a.import_path for a in ssik.list_arms()}.get(arm)
        if path is None:
            raise LookupError(f"this ssik has no prebuilt arm {arm!r}")
        module = importlib.import_module(path)
        self._fk = module.fk
        self.native = functools.partial(module.solve, respect_limits=respect_limits,
                                        enumerate_windings=False)
        self.call = f"{arm}.solve(T, respect_limits={respect_limits}, enumerate_windings=False)"
        self.arm = arm
        fit_q = ssik_fit_q(robot.dof)
        self._B, self._E = fit_frames(transform(*robot.fk(fit_q)),
                                      np.array([module.fk(q) for q in fit_q]))
        self._B_inv, self._E_inv = np.linalg.inv(self._B), np.linalg.inv(self._E)
        error = self.mapping_error(ssik_check_q(robot.dof))
        if not error <= SSIK_MATCH:
            raise LookupError(f"ssik's {arm} is not this arm: its kinematics differ by "
                              f"{error:.1e} after the best frame fit")

    def inputs(self, R, p):
        return [(self._B_inv @ T @ self._E_inv,) for T in transform(R, p)]

    def results(self, sols):
        return np.array([s.q for s in sols], dtype=float).reshape(-1, self.robot.dof), None

    def fk(self, q):
        T = self._B @ self._fk(np.asarray(q, dtype=float)) @ self._E
        return T[:3, :3], T[:3, 3]


ALL = (EAIK, IKGeo, URAnalyticIK, SSIK)
MODULES = {EAIK: "eaik", IKGeo: "ik_geo", URAnalyticIK: "ur_analytic_ik", SSIK: "ssik"}


def available(robot):
    """(peers bound to robot, {name: reason} for those left out: not installed, or not
    supporting this arm)."""
    peers, missing = [], {}
    for cls in ALL:
        try:
            importlib.import_module(MODULES[cls])
        except ImportError:
            missing[cls.name] = f"not installed (pip install {cls.package})"
            continue
        try:
            peers.append(cls(robot))
        except LookupError as exc:
            missing[cls.name] = str(exc)
    return peers, missing
