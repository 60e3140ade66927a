"""Kinematic models: rotations, POE parameters, forward kinematics, DH conversion."""

import numpy as np

from . import _core
from . import _validate as v


def rot(k, theta):
    """R(k, theta), rotation by theta (rad) about the unit vector k (3,): a (3, 3) array."""
    return _core.rot(v.unit(v.fixed(k, "k", (3,)), "k"), v.scalar(theta, "theta"))


def rot_stack(k, theta):
    """R(k, theta) in NumPy for one angle or a stack: theta (...,) -> (..., 3, 3), k a unit
    3-vector (Rodrigues' formula). For the evaluation's and the Python layer's own use; rot
    is the checked, compiled one."""
    k = np.asarray(k, dtype=float)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    s, c = np.sin(theta)[..., None, None], np.cos(theta)[..., None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


class Kinematics:
    """Product-of-exponentials kinematics of an n-joint revolute arm (n = 6 or 7), in the
    base frame at q = 0.

    H (3, n): unit joint axes h1..hn as columns. P (3, n + 1): p_01, p_12, ..., p_nT as
    columns (metres), p_{i,i+1} from joint origin i to joint origin i+1 (any point on each
    axis). R_6T (3, 3): tool orientation relative to the last joint frame (R_7T for 7
    joints; the 6R name is kept), identity by default.
    """

    def __init__(self, H, P, R_6T=None):
        H = v.as_float_array(H, "H")
        n = H.shape[1] if H.ndim == 2 and H.shape[1] in (6, 7) else 6
        H = v.fixed(H, "H", (3, n))
        P = v.fixed(P, "P", (3, n + 1))
        R_6T = np.eye(3) if R_6T is None else v.fixed(R_6T, "R_6T", (3, 3))
        for i in range(n):
            v.unit(H[:, i], f"H[:, {i}]")
        v.rotations(R_6T[None], "R_6T")
        for a in (H, P, R_6T):
            a.setflags(write=False)
        self.H, self.P, self.R_6T = H, P, R_6T

    @property
    def dof(self):
        """The number of joints, 6 or 7."""
        return self.H.shape[1]

    def __reduce__(self):  # pickles by its arrays (Dask ships robots to workers)
        return Kinematics, (np.array(self.H), np.array(self.P), np.array(self.R_6T))

    def __repr__(self):
        np_repr = lambda a: np.array2string(a, precision=6, suppress_small=True, separator=", ")
        return f"Kinematics(H={np_repr(self.H)},\n  P={np_repr(self.P)},\n  R_6T={np_repr(self.R_6T)})"


def dh_to_kin(alpha, a, d, theta=None):
    """Classic DH (Rz(theta + q) Tz(d) Tx(a) Rx(alpha) per link, as UR publishes) to POE.

    alpha, a, d, theta: (6,) each (rad, metres); theta holds joint offsets (default 0).
    Joint i's axis is z of DH frame i-1 and its origin DH origin i-1; the tool is DH frame 6.
    """
    theta = np.zeros(6) if theta is None else theta
    args = [v.fixed(x, name, (6,)) for x, name in ((alpha, "alpha"), (a, "a"), (d, "d"),
                                                   (theta, "theta"))]
    return Kinematics(*_core.dh_to_kin(*args))


def fwdkin(kin, q):
    """Forward kinematics: (R_0T, p_0T) for q of shape (n,) or (..., n), n = kin.dof.

    R_0T = R_01 R_12 ... R_{n-1,n} R_nT and p_0T = p_01 + R_01 p_12 + ... + R_0n p_nT, with
    R_{i-1,i} = R(h_i, q_i). Returns R (..., 3, 3) and p (..., 3).
    """
    q, leading = v.stacked(q, "q", (kin.dof,))
    R, p = _core.fwdkin(kin.H, kin.P, kin.R_6T, q)
    return R.reshape(leading + (3, 3)), p.reshape(leading + (3,))


def axis_pairs(kin, tol=1e-9):
    """Joint axis relations at q = 0, as joint numbers (1-based, as in the IK-Geo paper).

    Returns {"intersecting": [(i, j), ...], "parallel": [(i, j), ...]}: pairs whose axes are
    parallel within tol (sin of the angle), or not parallel and within tol metres.
    """
    sin_angle, distance = _core.axis_relations(kin.H, kin.P)
    pairs = {"intersecting": [], "parallel": []}
    for i in range(6):
        for j in range(i + 1, 6):
            if sin_angle[i, j] <= tol:
                pairs["parallel"].append((i + 1, j + 1))
            elif distance[i, j] <= tol:
                pairs["intersecting"].append((i + 1, j + 1))
    return pairs
