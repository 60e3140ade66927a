"""The SEW angle of any 7R arm, in NumPy for stacks (docs/seven_dof.md).

S is a point fixed in the base, W one fixed in the tool, E one that the elbow carries, so the
pose fixes S and W and psi measures the elbow's turn about the line SW:
- S: the point of axis 1 nearest axis 2 (their meeting point where they meet);
- W: the point of axis 7 nearest axis 6;
- E: the point of axis 4 nearest axis 3, fixed in links 3 and 4.
On an SRS arm these are its shoulder, wrist and elbow points, but geoik's SRS solver measures
psi its own way (the elbow's offset from SW, the elbow axis where it vanishes: srs.hpp);
this module is for the arms that solver does not take.
"""

import numpy as np

from . import _core

TINY = 1e-12


def _nearest_on(o_a, h_a, o_b, h_b):
    """The point of line a (o_a + s h_a) nearest line b; o_a itself where they are parallel."""
    c = h_a @ h_b
    den = 1.0 - c * c
    if den < 1e-12:
        return o_a.copy()
    d = o_b - o_a
    s = (d @ h_a - c * (d @ h_b)) / den
    return o_a + s * h_a


class SewPoints:
    """S (3,) in the base frame, E's offset along axis 4 from joint 4's origin (a float),
    w_T (3,): W in the tool frame. Computed at q = 0 from kin (H (3, 7), P (3, 8), R_6T)."""

    def __init__(self, kin):
        H, P = kin.H, kin.P
        O = np.cumsum(P[:, :7], axis=1).T  # joint origins at q = 0
        self.S = _nearest_on(O[0], H[:, 0], O[1], H[:, 1])
        E = _nearest_on(O[3], H[:, 3], O[2], H[:, 2])
        self.e4 = float(H[:, 3] @ (E - O[3]))
        W = _nearest_on(O[6], H[:, 6], O[5], H[:, 5])
        p_T = O[6] + P[:, 7]
        self.w_T = kin.R_6T.T @ (W - p_T)
        # E by the compiled FK of the chain cut at E: p_34 ends there, nothing after it
        self._H = np.ascontiguousarray(H)
        self._P_E = np.zeros((3, 8))
        self._P_E[:, :4] = P[:, :4]
        self._P_E[:, 3] += self.e4 * H[:, 3]

    def points(self, q, R_0T, p_0T):
        """S (3,), E (N, 3), W (N, 3) at q (N, 7) whose tool poses are R_0T, p_0T."""
        E = _core.fwdkin(self._H, self._P_E, np.eye(3), np.ascontiguousarray(q))[1]
        W = p_0T + np.einsum("nij,j->ni", R_0T, self.w_T)
        return self.S, E, W


def sew_frame(e, kind, r, t):
    """x(e), y(e) = e x x(e) for unit e (N, 3): the SEW reference directions (as
    geoik::Sew and reference.sew_reference, with their fallbacks at the singular e)."""
    r = np.asarray(r, dtype=float) / np.linalg.norm(r)
    if kind == "conventional":
        x = r - (e @ r)[:, None] * e
        bad = np.linalg.norm(x, axis=1) <= TINY
        if bad.any():
            x[bad] = _perpendicular(r)
    else:
        t = np.asarray(t, dtype=float) / np.linalg.norm(t)
        r = r - (r @ t) * t
        r = r / np.linalg.norm(r)
        c = 1.0 + e @ t
        safe = np.where(c <= TINY, 1.0, c)
        # r carried from t to e by the rotation about t x e: r - (e.r)/(1 + e.t) (e + t)
        x = r - ((e @ r) / safe)[:, None] * (e + t)
        x[c <= TINY] = r
    x /= np.sqrt(np.einsum("ni,ni->n", x, x))[:, None]
    return x, _cross(e, x)


def _cross(a, b):  # np.cross costs 50 us a call here; the components, a fifth of it
    a0, a1, a2 = a.T
    b0, b1, b2 = b.T
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=1)


def _perpendicular(r):
    a = np.zeros(3)
    a[np.argmin(np.abs(r))] = 1.0
    x = np.cross(r, a)
    return x / np.linalg.norm(x)


def sew_angle(points, q, R_0T, p_0T, kind, r, t):
    """psi (N,) of q (N, 7) at its tool poses: the angle about e = (W - S)/|W - S| from x(e)
    to the elbow's offset from the line SW. NaN where W is at S."""
    S, E, W = points.points(q, R_0T, p_0T)
    d = W - S
    n = np.sqrt(np.einsum("ni,ni->n", d, d))
    far = n > TINY
    e = d / np.where(far, n, 1.0)[:, None]
    x, y = sew_frame(e, kind, r, t)
    u = E - S
    return np.where(far, np.arctan2(np.einsum("ni,ni->n", u, y), np.einsum("ni,ni->n", u, x)),
                    np.nan)
