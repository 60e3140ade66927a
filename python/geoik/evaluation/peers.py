"""Adapters that put other UR inverse-kinematics packages onto geoik's frames and layout.

Each adapter solves poses given in geoik's frames (robot.fk's base and tool) and returns
joint vectors in geoik's joint convention, so every solver is measured by the same forward
kinematics. The mappings:
- eaik (EAIK, TU Munich), its binding `Robot(H, P, I, [], True)` (what `HPRobot(H, P)`
  builds): the same POE model; it has no tool rotation, so it solves for R_06 = R_0T R_6T^T
  and its joints are ours.
- ik-geo (the Rust IK-Geo package), `Robot.three_parallel_two_intersecting(H, P)`: as eaik,
  except that ik-geo 1.0.3 reads and returns rotation matrices transposed (row-major NumPy
  taken as column-major): the adapter passes R_06^T and transposes what its FK returns. Without
  that, the mapping error is 1.9 and no solution reproduces its pose.
- ur-analytic-ik, one module per UR model: UR's DH frames, which are geoik's presets' frames
  (base = UR Base, tool = DH frame 6), so the 4x4 pose and the joints pass through unchanged.
  It has no least-squares answers and no flags.
`Peer.mapping_error(q)` measures each mapping: the largest difference between the peer's own
forward kinematics, mapped back, and geoik's.

An adapter is three steps: inputs() maps the poses into the peer's frames and builds the
arguments of its native call, `native` is that call, results() converts its answer. The
evaluation judges the answers through all three (ik) and times `native` alone, on inputs
prepared beforehand (timing.py).

The packages are optional (`pip install geoik[compare]`); `available(robot)` lists those that
import and support the robot.
"""

import importlib
import importlib.metadata

import numpy as np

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


class IKGeo(Peer):
    name, package = "ik-geo", "ik-geo"
    call = "Robot.get_ik(R, t)"
    inputs_note = "R = R_06^T and t = p as Python lists"

    def __init__(self, robot):
        super().__init__(robot)
        # optional package (geoik[compare]): imported only when this peer is used
        import ik_geo
        self._robot = ik_geo.Robot.three_parallel_two_intersecting(robot.kin.H.T, robot.kin.P.T)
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


ALL = (EAIK, IKGeo, URAnalyticIK)
MODULES = {EAIK: "eaik", IKGeo: "ik_geo", URAnalyticIK: "ur_analytic_ik"}


def available(robot):
    """(peers bound to robot, {name: reason} for those left out)."""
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
