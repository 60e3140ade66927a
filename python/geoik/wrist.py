"""Solutions at the wrist singularity chosen near a seed.

With q5 = 0 or pi, axes 2, 3, 4 and 6 are parallel, and only q14 + s q6 is fixed
(q14 = q2 + q3 + q4, s = +-1 as h6 turned by q5 points along +-h2): a one-parameter family.
ik picks one member (see ur_ik.hpp); given a seed, this module solves the arm for chosen
values of q14 and lets ik_closest take the member nearest the seed.
"""

import numpy as np

from .kinematics import rot_stack
from .metrics import wrapped
from .subproblems import sp1, sp3


def family_member(kin, R_0T, p_0T, q_ref, q14):
    """The member of q_ref's wrist-singular family with q2 + q3 + q4 = q14: q_ref's q1 and
    q5, the arm (q2, q3, q4) re-solved for q14 (q3 on q_ref's side of the elbow), q6 keeping
    the orientation. Returns q (6,), or None if the elbow cannot reach with that q14."""
    H, P = kin.H, kin.P
    h1, h2, h5, h6 = H[:, 0], H[:, 1], H[:, 4], H[:, 5]
    R_06 = R_0T @ kin.R_6T.T
    p_06 = p_0T - P[:, 0] - R_06 @ P[:, 6]
    R_10 = rot_stack(h1, q_ref[0]).T
    d = R_10 @ p_06 - rot_stack(h2, q14) @ P[:, 4]
    roots, is_ls = sp3(-P[:, 3], P[:, 2], h2, float(np.linalg.norm(d)))
    if is_ls:
        return None
    q3 = roots[int(np.argmin(np.abs(wrapped(roots - q_ref[2]))))]
    q2, _ = sp1(P[:, 2] + rot_stack(h2, q3) @ P[:, 3], d, h2)
    R_15 = rot_stack(h2, q14) @ rot_stack(h5, q_ref[4])
    x = np.cross(h6, [1.0, 0, 0]) if abs(h6[0]) < 0.9 else np.cross(h6, [0, 1.0, 0])
    q6, _ = sp1(x, R_15.T @ R_10 @ R_06 @ x, h6)
    return np.array([q_ref[0], q2, q3, wrapped(q14 - q2 - q3), q_ref[4], q6])


def start_q14(kin, q_ref, q_seed):
    """q14 values aimed at the seed: its q2 + q3 + q4, and the q14 that keeps its q6
    (q14 + s q6 is fixed in the family, s = +-1 as h6 turned by q5 points along +-h2)."""
    h2, h5, h6 = kin.H[:, 1], kin.H[:, 4], kin.H[:, 5]
    s = np.sign(h2 @ (rot_stack(h5, q_ref[4]) @ h6))
    q14_ref = q_ref[1] + q_ref[2] + q_ref[3]
    return [q_seed[1] + q_seed[2] + q_seed[3], q14_ref + s * (q_ref[5] - q_seed[5])]


def nearest_member(kin, R_0T, p_0T, q_ref, q_seed, distance, span=0.5, steps=40):
    """The member of q_ref's family nearest the seed by distance(q): the best of q_ref and the
    start_q14 members, refined by a golden-section search over q14 within span rad of it.
    Members the elbow cannot reach count as infinitely far. Returns a joint vector (6,)."""
    def cost(q14):
        q = family_member(kin, R_0T, p_0T, q_ref, q14)
        return (np.inf, None) if q is None else (distance(q), q)

    best, best_q, best_q14 = distance(q_ref), q_ref, q_ref[1] + q_ref[2] + q_ref[3]
    for t in start_q14(kin, q_ref, q_seed):
        c, q = cost(t)
        if c < best:
            best, best_q, best_q14 = c, q, t
    g = (np.sqrt(5) - 1) / 2
    a, b = best_q14 - span, best_q14 + span
    x1, x2 = b - g * (b - a), a + g * (b - a)
    (f1, q1), (f2, q2) = cost(x1), cost(x2)
    for _ in range(steps):
        if f1 < f2:
            b, x2, f2, q2 = x2, x1, f1, q1
            x1 = b - g * (b - a)
            f1, q1 = cost(x1)
        else:
            a, x1, f1, q1 = x1, x2, f2, q2
            x2 = a + g * (b - a)
            f2, q2 = cost(x2)
    for f, q in ((f1, q1), (f2, q2)):
        if f < best:
            best, best_q = f, q
    return best_q
