"""Adapters that put other UR inverse-kinematics packages onto geoik's frames and layout.

Each adapter solves poses given in geoik's frames (robot.fk's base and tool) and returns
joint vectors in geoik's joint convention, so every solver is measured by the same forward
kinematics. The mappings:
- eaik (EAIK, TU Munich), `HPRobot(H, P)`: the same POE model; it has no tool rotation, so it
  solves for R_06 = R_0T R_6T^T and its joints are ours.
- ik-geo (the Rust IK-Geo package), `Robot.three_parallel_two_intersecting(H, P)`: as eaik,
  except that ik-geo 1.0.3 reads and returns rotation matrices transposed (row-major NumPy
  taken as column-major): the adapter passes R_06^T and transposes what its FK returns. Without
  that, the mapping error is 1.9 and no solution reproduces its pose.
- ur-analytic-ik, one module per UR model: UR's DH frames, which are geoik's presets' frames
  (base = UR Base, tool = DH frame 6), so the 4x4 pose and the joints pass through unchanged.
  It has no least-squares answers and no flags.
`Peer.mapping_error(q)` measures each mapping: the largest difference between the peer's own
forward kinematics, mapped back, and geoik's.

The packages are optional (`pip install geoik[compare]`); `available(robot)` lists those that
import and support the robot.
"""

import importlib
import importlib.metadata

import numpy as np

from ..poses import transform


class Peer:
    """A peer solver bound to one robot. Subclasses set `name` and `package`."""

    name = ""
    package = ""

    def __init__(self, robot):
        self.robot = robot
        self.R_6T = robot.kin.R_6T
        self.version = importlib.metadata.version(self.package)

    def ik(self, R, p):
        """One pose in geoik's frames -> (Q (M, 6), is_ls (M,) or None when not flagged)."""
        raise NotImplementedError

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

    def __init__(self, robot):
        super().__init__(robot)
        # optional package (geoik[compare]): imported only when this peer is used
        from eaik.IK_HP import HPRobot
        self._robot = HPRobot(robot.kin.H.T, robot.kin.P.T)

    def ik(self, R, p):
        s = self._robot.IK(transform(R @ self.R_6T.T, p))
        return np.asarray(s.Q, dtype=float).reshape(-1, 6), np.asarray(s.is_LS, dtype=bool)

    def ik_batch(self, R, p, threads=1):
        """EAIK's own batched call (C++ threads); returns the list of its solutions."""
        return self._robot.IK_batched(transform(R @ self.R_6T.T, p), threads)

    def fk(self, q):
        T = self._robot.fwdKin(np.asarray(q, dtype=float))
        return T[:3, :3] @ self.R_6T, T[:3, 3]


class IKGeo(Peer):
    name, package = "ik-geo", "ik-geo"

    def __init__(self, robot):
        super().__init__(robot)
        # optional package (geoik[compare]): imported only when this peer is used
        import ik_geo
        self._robot = ik_geo.Robot.three_parallel_two_intersecting(robot.kin.H.T, robot.kin.P.T)

    def ik(self, R, p):
        sols = self._robot.get_ik((R @ self.R_6T.T).T, p)  # transposed: see the module note
        Q = np.array([q for q, _ in sols], dtype=float).reshape(-1, 6)
        return Q, np.array([ls for _, ls in sols], dtype=bool)

    def fk(self, q):
        R, p = self._robot.forward_kinematics(np.asarray(q, dtype=float))
        return np.asarray(R).T @ self.R_6T, np.asarray(p)


class URAnalyticIK(Peer):
    name, package = "ur-analytic-ik", "ur-analytic-ik"

    def __init__(self, robot):
        super().__init__(robot)
        # optional package (geoik[compare]): imported only when this peer is used
        import ur_analytic_ik
        model = getattr(ur_analytic_ik, robot.name or "", None)
        if model is None:
            raise LookupError(f"ur-analytic-ik has no model {robot.name!r}")
        self._model = model

    def ik(self, R, p):
        sols = self._model.inverse_kinematics(transform(R, p))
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
