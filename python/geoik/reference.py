"""Plain NumPy reference of geoik: the test oracle and the version to read.

One pose at a time, straight-line NumPy that follows the IK-Geo derivation step by step
(Elias and Wen, "IK-Geo: Unified robot inverse kinematics using subproblem decomposition",
and the UR tutorial in the seed). It uses the same names, arguments, output layout and
tolerance rules as the compiled core, so the two can be compared solution by solution,
and it never imports the compiled module.
"""

from dataclasses import dataclass, field

import numpy as np

EPS = np.finfo(np.float64).eps
TOL = 64 * EPS  # geoik::tol<double>(): every threshold is TOL times the problem's lengths
FOLD_TOL = max(TOL, 1e-12)  # ur_ik's shoulder and elbow folds (q1, q3 tangents): ur_ik.hpp
UR_TOL = 1e-9  # geoik::ur_tol_angle / ur_tol_length: axes parallel, axes meeting


def cross(a, b):
    """a x b, written out: np.cross costs ten times more on 3-vectors."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def hat(k):
    """The cross-product matrix: hat(k) @ v == cross(k, v)."""
    return np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])


def rot(k, theta):
    """R(k, theta) = cos I + sin hat(k) + (1 - cos) k k^T, k a unit vector."""
    k = np.asarray(k, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    return c * np.eye(3) + s * hat(k) + (1.0 - c) * np.outer(k, k)


def wrap_to_pi(x):
    return x - 2.0 * np.pi * np.round(x / (2.0 * np.pi))


# Subproblems ---------------------------------------------------------------------------------

def _sp1_angle(p1, p2, k):
    """theta maximising p2 . R(k, theta) p1: atan2((k x p1).p2, p1_perp.p2)."""
    kxp1 = cross(k, p1)
    return np.arctan2(kxp1 @ p2, -cross(k, kxp1) @ p2)


def sp1(p1, p2, k):
    """Subproblem 1: theta with R(k, theta) p1 = p2, or minimising ||R p1 - p2||.

    Returns (theta, is_ls). is_ls compares the minimal residual with TOL * max(|p1|, |p2|);
    if p1 or p2 lies on the axis, theta = 0.
    """
    p1, p2, k = (np.asarray(x, dtype=float) for x in (p1, p2, k))
    t = TOL * max(np.linalg.norm(p1), np.linalg.norm(p2))
    r1, r2 = np.linalg.norm(cross(k, p1)), np.linalg.norm(cross(k, p2))
    is_ls = (k @ p1 - k @ p2) ** 2 + (r1 - r2) ** 2 > t * t
    theta = 0.0 if min(r1, r2) <= t else float(_sp1_angle(p1, p2, k))
    return theta, bool(is_ls)


def _sp4_roots_xi(a_s, a_c, b, xi):
    """Both roots of a_s sin + a_c cos = b given xi = sqrt(|A|^2 - b^2)."""
    return np.array([np.arctan2(b * a_s + xi * a_c, b * a_c - xi * a_s),
                     np.arctan2(b * a_s - xi * a_c, b * a_c + xi * a_s)])


def _sp4_roots(a_s, a_c, b, t):
    """a_s sin(theta) + a_c cos(theta) = b: two roots if |b| <= |A| + t, else one LS root."""
    norm_A2 = a_s * a_s + a_c * a_c
    if abs(b) > np.sqrt(norm_A2) + t:
        return np.array([np.arctan2(b * a_s, b * a_c)]), True
    gap2 = norm_A2 - b * b
    return _sp4_roots_xi(a_s, a_c, b, np.sqrt(gap2) if gap2 > 0 else 0.0), False


def _sp4(h, p, k, d, t):
    kxp = cross(k, p)
    return _sp4_roots(h @ kxp, -(h @ cross(k, kxp)), d - (h @ k) * (k @ p), t)


def sp4(h, p, k, d):
    """Subproblem 4: theta with h^T R(k, theta) p = d, or minimising |h^T R p - d|.

    Returns (theta, is_ls), theta an array of 2 roots (exact) or 1 (least squares).
    """
    h, p, k = (np.asarray(x, dtype=float) for x in (h, p, k))
    return _sp4(h, p, k, float(d), TOL * np.linalg.norm(h) * np.linalg.norm(p))


def sp3(p1, p2, k, d):
    """Subproblem 3: theta with ||R(k, theta) p1 - p2|| = d (d >= 0), via Subproblem 4."""
    p1, p2 = np.asarray(p1, dtype=float), np.asarray(p2, dtype=float)
    return sp4(p2, p1, k, 0.5 * (p1 @ p1 + p2 @ p2 - float(d) ** 2))


def sp2(p1, p2, k1, k2):
    """Subproblem 2: (theta1, theta2) with R(k1, theta1) p1 = R(k2, theta2) p2.

    theta1 by Subproblem 4 on the unit vectors (k2^T R(k1, theta1) p1_hat = k2.p2_hat), then
    theta2 = sp1(p2_hat, R(k1, theta1) p1_hat, k2) for each theta1. Returns (theta1, theta2,
    is_ls), arrays of 2 (exact) or 1 (least squares).
    """
    p1, p2, k1, k2 = (np.asarray(x, dtype=float) for x in (p1, p2, k1, k2))
    n1, n2 = np.linalg.norm(p1), np.linalg.norm(p2)
    p1_hat, p2_hat = p1 / n1, p2 / n2
    theta1, is_ls = _sp4(k2, p1_hat, k1, k2 @ p2_hat, TOL)
    theta2 = np.array([sp1(p2_hat, rot(k1, t1) @ p1_hat, k2)[0] for t1 in theta1])
    lengths_differ = abs(n1 - n2) > TOL * max(n1, n2)
    return theta1, theta2, bool(is_ls or lengths_differ)


# Kinematics ---------------------------------------------------------------------------------

@dataclass
class Kinematics:
    """POE kinematics: H (3, 6) joint axes, P (3, 7) = [p_01 .. p_6T], R_6T (3, 3)."""
    H: np.ndarray
    P: np.ndarray
    R_6T: np.ndarray = field(default_factory=lambda: np.eye(3))


def fwdkin(kin, q):
    """(R_0T, p_0T) for joint angles q (6,): R_0T = R_01 ... R_56 R_6T, p_0T = sum R_0i p_i,i+1."""
    R = np.eye(3)
    p = np.array(kin.P[:, 0], dtype=float)
    for i in range(6):
        R = R @ rot(kin.H[:, i], q[i])
        p = p + R @ kin.P[:, i + 1]
    return R @ kin.R_6T, p


def dh_to_kin(alpha, a, d, theta=None):
    """Classic DH (Rz(theta) Tz(d) Tx(a) Rx(alpha) per link) to POE; tool = DH frame 6."""
    theta = np.zeros(6) if theta is None else theta
    H, P = np.zeros((3, 6)), np.zeros((3, 7))
    R = np.eye(3)  # orientation of DH frame i-1
    for i in range(6):
        ct, st = np.cos(theta[i]), np.sin(theta[i])
        H[:, i] = R[:, 2]
        P[:, i + 1] = R @ np.array([a[i] * ct, a[i] * st, d[i]])
        R = R @ rot([0.0, 0.0, 1.0], theta[i]) @ rot([1.0, 0.0, 0.0], alpha[i])
    return Kinematics(H, P, R)


def common_point(h_a, h_b, p_ab):
    """(t, u, residual) with p_ab = t h_a - u h_b in least squares; residual = line distance."""
    c = h_a @ h_b
    u = (c * (h_a @ p_ab) - h_b @ p_ab) / (1.0 - c * c)
    t = h_a @ p_ab + c * u
    return t, u, np.linalg.norm(t * h_a - u * h_b - p_ab)


def to_ur_form(kin, tol_angle=UR_TOL, tol_length=UR_TOL):
    """Slide joint origins so p_12 = p_56 = 0; ValueError if the arm is not UR-style."""
    H, P = kin.H, np.array(kin.P, dtype=float)
    for j in (2, 3):
        if np.linalg.norm(H[:, j] - H[:, 1]) > tol_angle:
            raise ValueError(f"not a UR-style arm: axes 2 and {j + 1} are not parallel")
    for a in (0, 4):
        h_a, h_b = H[:, a], H[:, a + 1]
        if np.linalg.norm(cross(h_a, h_b)) <= tol_angle:
            raise ValueError(f"not a UR-style arm: axes {a + 1} and {a + 2} are parallel")
        t, u, residual = common_point(h_a, h_b, P[:, a + 1])
        if residual > tol_length:
            raise ValueError(f"not a UR-style arm: axes {a + 1} and {a + 2} do not intersect")
        P[:, a] += t * h_a
        P[:, a + 1] = 0.0
        P[:, a + 2] -= u * h_b
    return Kinematics(np.array(H, dtype=float), P, np.array(kin.R_6T, dtype=float))


# UR inverse kinematics ----------------------------------------------------------------------

def _perpendicular(h):
    i = int(np.argmin(np.abs(h)))
    x = cross(h, np.eye(3)[i])
    return x / np.linalg.norm(x)


def _pick(roots, b):
    return roots[min(b, len(roots) - 1)]


def ur_ik(kin, R_0T, p_0T):
    """All 8 IK solutions of a UR-style arm in UR form (h2 = h3 = h4, p_12 = p_56 = 0).

    Returns (Q (8, 6), is_ls (8,)); solution 4*b1 + 2*b5 + b3 takes root b1 of q1, b5 of q5,
    b3 of q3, a lone least-squares root filling both of its branches.
    """
    H, P = kin.H, kin.P
    h1, h2, h5, h6 = H[:, 0], H[:, 1], H[:, 4], H[:, 5]
    p_23, p_34, p_45 = P[:, 2], P[:, 3], P[:, 4]

    # q5's Subproblem 4 coefficients. With h5 perpendicular to h2 and h6 (every UR) |A| = 1
    # and xi = sqrt(1 - (h2.v)^2) = |h2 x v|, taken from the cross product to keep q5's digits.
    h5xh6 = cross(h5, h6)
    a5_s, a5_c = h2 @ h5xh6, -(h2 @ cross(h5, h5xh6))
    wrist_perpendicular = abs(h2 @ h5) <= TOL and abs(h6 @ h5) <= TOL
    r_mid2 = p_23 @ p_23 + p_34 @ p_34 + 2.0 * (h2 @ p_23) * (h2 @ p_34)  # elbow mid-range
    x6 = _perpendicular(h6)

    def solve_q3(d):  # Subproblem 3: ||R(h2, q3) p_34 + p_23|| = ||d||, in SP4 form
        return _sp4(p_23, -p_34, h2, 0.5 * (p_23 @ p_23 + p_34 @ p_34 - d @ d),
                    FOLD_TOL * np.linalg.norm(p_23) * np.linalg.norm(p_34))

    R_06 = R_0T @ kin.R_6T.T
    p_06 = p_0T - P[:, 0] - R_06 @ P[:, 6]

    # q1 by Subproblem 4: h2^T R_10 p_06 = h2^T (p_23 + p_34 + p_45)
    q1, q1_ls = _sp4(h2, p_06, -h1, h2 @ (p_23 + p_34 + p_45), FOLD_TOL * np.linalg.norm(p_06))

    Q, is_ls = np.zeros((8, 6)), np.zeros(8, dtype=bool)
    for b1 in range(2):
        q_1 = _pick(q1, b1)
        R_10 = rot(h1, q_1).T
        R_10_06 = R_10 @ R_06  # = R_14 R_45 R_56
        p_16 = R_10 @ p_06
        v = R_10_06 @ h6  # = R_14 R_45 h6

        # q5 by Subproblem 4: h2^T R_45 h6 = h2^T R_10 R_06 h6
        if wrist_perpendicular:
            q5, q5_ls = _sp4_roots_xi(a5_s, a5_c, h2 @ v, np.linalg.norm(cross(h2, v))), False
        else:
            q5, q5_ls = _sp4_roots(a5_s, a5_c, h2 @ v - (h2 @ h5) * (h5 @ h6), TOL)

        for b5 in range(2):
            q_5 = _pick(q5, b5)
            R_45 = rot(h5, q_5)
            w = R_45 @ h6

            # q14 = q2 + q3 + q4 by Subproblem 1: R_14 w = v. At the wrist singularity (w, v
            # on h2) q14 = 0 if the arm reaches, else elbow mid-range (Subproblem 3).
            singular = min(cross(h2, w) @ cross(h2, w),
                           cross(h2, v) @ cross(h2, v)) <= TOL * TOL
            if not singular:
                q14 = _sp1_angle(w, v, h2)
            elif not solve_q3(p_16 - p_45)[1]:
                q14 = 0.0
            else:
                roots, _ = _sp4(p_16, p_45, h2, 0.5 * (p_16 @ p_16 + p_45 @ p_45 - r_mid2),
                                TOL * np.linalg.norm(p_16) * np.linalg.norm(p_45))
                q14 = _pick(roots, b5)
            R_14 = rot(h2, q14)

            # q6 by Subproblem 1 on the whole rotation R_56 = (R_14 R_45)^T R_10 R_06
            q_6 = _sp1_angle(x6, (R_14 @ R_45).T @ R_10_06 @ x6, h6)

            # q3 by Subproblem 3, then q2 by Subproblem 1: R_12 (p_23 + R_23 p_34) = d
            d = p_16 - R_14 @ p_45
            q3, q3_ls = solve_q3(d)
            for b3 in range(2):
                q_3 = _pick(q3, b3)
                q_2 = _sp1_angle(p_23 + rot(h2, q_3) @ p_34, d, h2)
                i = 4 * b1 + 2 * b5 + b3
                Q[i] = [q_1, q_2, q_3, wrap_to_pi(q14 - q_2 - q_3), q_5, q_6]
                is_ls[i] = q1_ls or q5_ls or q3_ls
    return Q, is_ls


# Presets ----------------------------------------------------------------------------------

def ur_kin(d1, a2, a3, d4, d5, d6):
    """UR-form kinematics of a UR arm from its six DH lengths (geoik::robots::ur_kin)."""
    ex, ey, ez = np.eye(3)
    H = np.column_stack([ez, -ey, -ey, -ey, -ez, -ey])
    P = np.column_stack([d1 * ez, 0 * ez, a2 * ex, a3 * ex, -d4 * ey - d5 * ez, 0 * ez, -d6 * ey])
    R_6T = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # R(ex, pi/2)
    return Kinematics(H, P, R_6T)
