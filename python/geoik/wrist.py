"""Solutions at the wrist singularity chosen near a seed.

With q5 = 0 or pi, axes 2, 3, 4 and 6 are parallel, and only q14 + s q6 is fixed
(q14 = q2 + q3 + q4, s = +-1 as h6 turned by q5 points along +-h2): a one-parameter family.
ik picks one member (see ur_ik.hpp); given a seed, this module solves the arm for chosen
values of q14 and lets ik_closest take the member nearest the seed. Every singular solution
of a stack and every value of a grid of q14 are solved at once.
"""

import numpy as np

from .kinematics import rot_stack
from .metrics import wrapped


def _sp1_angles(p1, p2, k):
    """Subproblem 1 for stacks: theta (...) with R(k, theta) p1 = p2 (least squares), p1 and
    p2 (..., 3), k a unit 3-vector. The angle between their projections on k's plane."""
    p1 = p1 - np.multiply.outer(p1 @ k, k)
    p2 = p2 - np.multiply.outer(p2 @ k, k)
    return np.arctan2(np.cross(p1, p2) @ k, np.sum(p1 * p2, axis=-1))


def _sp3_angles(p1, p2, k, d):
    """Subproblem 3 for stacks: the two theta with ||R(k, theta) p1 - p2|| = d, p1 and p2
    (..., 3), d (...), k a unit 3-vector: a cos theta + b sin theta = c on k's plane. Returns
    (theta_plus, theta_minus, exact (...)); where the circle misses the sphere (|c| > r) both
    are the least-squares angle."""
    p1_ = p1 - np.multiply.outer(p1 @ k, k)
    p2_ = p2 - np.multiply.outer(p2 @ k, k)
    a = np.sum(p2_ * p1_, axis=-1)
    b = np.sum(p2_ * np.cross(k, p1_), axis=-1)
    c = (np.sum(p1 * p1, axis=-1) + np.sum(p2 * p2, axis=-1) - d * d) / 2 - (p1 @ k) * (p2 @ k)
    r = np.hypot(a, b)
    phi, half = np.arctan2(b, a), np.arccos(np.clip(c / r, -1.0, 1.0))
    return phi + half, phi - half, np.abs(c) <= r


def family_members(kin, R_0T, p_0T, q_ref, q14):
    """The members of the wrist-singular families of q_ref (N, 6) at the poses R_0T (N, 3, 3),
    p_0T (N, 3) with q2 + q3 + q4 = q14 (N, K): q_ref's q1 and q5, the arm (q2, q3, q4)
    re-solved for each q14 (Subproblem 3 for q3, the root on q_ref's side of the elbow;
    Subproblem 1 for q2), q6 keeping the orientation. Returns q (N, K, 6) and reached (N, K):
    False where the elbow cannot reach with that q14 (Subproblem 3 has no exact root), the
    row NaN there."""
    H, P = kin.H, kin.P
    h1, h2, h5, h6 = H[:, 0], H[:, 1], H[:, 4], H[:, 5]
    q14 = np.asarray(q14, dtype=float)
    R_06 = R_0T @ kin.R_6T.T
    p_06 = p_0T - P[:, 0] - R_06 @ P[:, 6]
    R_10 = np.swapaxes(rot_stack(h1, q_ref[:, 0]), -1, -2)
    R_14 = rot_stack(h2, q14)                                          # (N, K, 3, 3)
    d = (R_10 @ p_06[..., None])[:, None, :, 0] - R_14 @ P[:, 4]        # joint 2 to 5, frame 1
    # Subproblem 3: ||R(h2, q3) p4 + p3|| = ||d||.
    p3, p4 = P[:, 2], P[:, 3]
    up, down, reached = _sp3_angles(p4, -p3, h2, np.linalg.norm(d, axis=-1))
    ref3 = q_ref[:, 2:3]
    q3 = np.where(np.abs(wrapped(up - ref3)) <= np.abs(wrapped(down - ref3)), up, down)
    q2 = _sp1_angles(p3 + rot_stack(h2, q3) @ p4, d, h2)
    x = np.cross(h6, [1.0, 0, 0]) if abs(h6[0]) < 0.9 else np.cross(h6, [0, 1.0, 0])
    R_15 = R_14 @ rot_stack(h5, q_ref[:, 4])[:, None]
    x_1 = (R_10 @ R_06 @ x)[:, None, :, None]                           # R_10 R_06 x, (N, 1, 3, 1)
    q6 = _sp1_angles(x, (np.swapaxes(R_15, -1, -2) @ x_1)[..., 0], h6)
    same = np.broadcast_to
    q = np.stack([same(q_ref[:, :1], q14.shape), q2, q3, wrapped(q14 - q2 - q3),
                  same(q_ref[:, 4:5], q14.shape), q6], axis=-1)
    q[~reached] = np.nan
    return q, reached


def start_q14(kin, q_ref, q_seed):
    """q14 values (N, 2) aimed at each seed (N, 6): its q2 + q3 + q4, and the q14 that keeps
    its q6 (q14 + s q6 is fixed in the family, s = +-1 as h6 turned by q5 points along
    +-h2)."""
    h2, h5, h6 = kin.H[:, 1], kin.H[:, 4], kin.H[:, 5]
    s = np.sign((rot_stack(h5, q_ref[:, 4]) @ h6) @ h2)
    q14_ref = q_ref[:, 1] + q_ref[:, 2] + q_ref[:, 3]
    return np.stack([q_seed[:, 1] + q_seed[:, 2] + q_seed[:, 3],
                     q14_ref + s * (q_ref[:, 5] - q_seed[:, 5])], axis=-1)


def fold_q14(kin, R_0T, p_0T, q_ref):
    """q14 values (N, 4) where q_ref's family reaches its elbow's folds (q3 stretched or
    folded, the ends of the q14 intervals the elbow reaches), NaN where a fold is not met:
    ||R(h2, q14) p5 - R_10 p_06|| = D, D the largest or the smallest ||p3 + R(h2, q3) p4||.
    The distance to a seed can fall steeply there (q3 moves as the square root of q14's
    distance to the fold), too close to the fold for a grid to see."""
    H, P = kin.H, kin.P
    h1, h2 = H[:, 0], H[:, 1]
    R_06 = R_0T @ kin.R_6T.T
    p_06 = p_0T - P[:, 0] - R_06 @ P[:, 6]
    A = (np.swapaxes(rot_stack(h1, q_ref[:, 0]), -1, -2) @ p_06[..., None])[..., 0]
    p3, p4 = P[:, 2], P[:, 3]
    along = p3 @ p3 + p4 @ p4 + 2 * (p3 @ h2) * (p4 @ h2)
    across = 2 * np.linalg.norm(np.cross(h2, p3)) * np.linalg.norm(np.cross(h2, p4))
    roots = []
    for D2 in (along + across, max(along - across, 0.0)):
        plus, minus, met = _sp3_angles(P[:, 4], A, h2, np.full(len(A), np.sqrt(D2)))
        roots += [np.where(met, plus, np.nan), np.where(met, minus, np.nan)]
    return np.stack(roots, axis=-1)


def grid_search(cost, t, centre, best, best_q, width, points=33, rounds=8):
    """Each row's minimum of a one-parameter family: cost(t (K, L)) -> (cost (K, L), q (K, L,
    dof)), inf where a member does not count. The candidates t (K, L0) first; then `rounds`
    times a grid of `points` values within width of the best so far (centre (K,) until a
    candidate beats best (K,), the cost of best_q (K, dof)), each 16 times finer than the
    last. Returns best_q, each row replaced where something costs less."""
    n = np.arange(len(best))
    best, best_q, centre = best.copy(), best_q.copy(), np.array(centre, dtype=float)
    for _ in range(rounds + 1):
        c, q = cost(t)
        k = c.argmin(axis=1)
        better = c[n, k] < best
        best[better] = c[n, k][better]
        best_q[better] = q[n, k][better]
        centre[better] = t[n, k][better]
        t = centre[:, None] + np.linspace(-width, width, points)
        width *= 2 / (points - 1)
    return best_q


def nearest_members(kin, R_0T, p_0T, q_ref, q_seed, distance, coarse=64):
    """The member of each q_ref's (N, 6) family nearest its seed (N, 6) by distance(q) (q (N,
    K, 6) -> (N, K)). The candidates: q_ref, the start_q14 members, those beside the folds
    (fold_q14) and `coarse` values of q14 around the circle; then grid_search's finer grids
    around the best (steps of 2e-11 rad after 8). Members the elbow cannot reach count as
    infinitely far. Returns joint vectors (N, 6)."""
    def cost(q14):
        q, reached = family_members(kin, R_0T, p_0T, q_ref, q14)
        return np.where(reached, distance(np.where(reached[..., None], q, 0.0)), np.inf), q

    # Each fold is approached from both sides (the side the elbow reaches counts).
    folds = fold_q14(kin, R_0T, p_0T, q_ref)
    circle = np.broadcast_to(np.linspace(-np.pi, np.pi, coarse, endpoint=False),
                             (len(q_ref), coarse))
    q14 = np.concatenate([start_q14(kin, q_ref, q_seed), folds - 1e-9, folds + 1e-9, circle],
                         axis=1)
    return grid_search(cost, q14, q_ref[:, 1] + q_ref[:, 2] + q_ref[:, 3],
                       distance(q_ref[:, None])[:, 0], q_ref, 2 * np.pi / coarse)
