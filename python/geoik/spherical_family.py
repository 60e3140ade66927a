"""What the Python Robot knows of the spherical-wrist families beyond their C++ solvers and
the shared measures (arm_measures): the configuration names an industrial arm's user
recognises (front/back, elbow up/down, flip/no flip), and the wrist-singular family of
solutions (q5 at the singularity: q4 and q6 free up to their sum, the position untouched)
searched near a seed."""

import numpy as np

from . import arm_measures
from . import families
from .arm_measures import distinct, near_starts  # noqa: F401  (the hooks Robot calls)
from . import wrist
from .kinematics import fwdkin, rot_stack

WORDS = (("wrist", "no flip", "flip"), ("elbow", "up", "down"), ("shoulder", "front", "back"))
UP = np.array([0.0, 0.0, 1.0])  # the base frame's z: "up" for an arm on the floor
EXACT_TOL = 1e-12  # rad: a wrist-singular member chosen for a seed reproduces the pose to this


def reference_signs(family, kin):
    """The measures' signs that name a configuration "shoulder front, elbow up, wrist no flip",
    from kin's geometry at q = 0 (joint zeros differ from maker to maker, so no one joint
    vector names the same configuration on every arm):
      front     the wrist centre on the side of axis 1 it is on at q = 0 (an industrial arm
                reaches forward at its zero), or where the plane of axes 1 and 2 faces;
      elbow up  the elbow's bend of an upper arm pointing up (base z) with the forearm
                reaching forward, horizontally, seen along the elbow's axis;
      no flip   the wrist's side at q5 = +0.5 rad."""
    H, P = kin.H, kin.P
    h1, h2 = H[:, 0], H[:, 1]
    h_elbow = H[:, families.family(family).measure_axes[1]]
    o = np.cumsum(P[:, :6], axis=1)
    forward = o[:, 4] - o[:, 0]
    forward = forward - h1 * (h1 @ forward)
    normal = np.cross(h1, h2)
    if np.linalg.norm(forward) < 1e-9 * max(np.linalg.norm(P), 1e-300):
        forward = normal
    forward = forward - UP * (UP @ forward)  # horizontal, as the forearm of "elbow up"
    q_flip = np.array([0.0, 0.0, 0.0, 0.0, 0.5, 0.0])
    wrist = arm_measures.measures(family, kin, q_flip[None])[0][0]
    return (wrist, np.cross(UP, forward) @ h_elbow,
            normal @ (o[:, 4] - o[:, 0]) or normal @ forward)


class Hooks:
    """The hooks Robot calls (as ur_family's module functions) for the spherical-wrist
    family called `family`."""

    def __init__(self, family):
        self.family = family

    def measures(self, kin, q):
        """(wrist, elbow, shoulder) signed measures of q (N, 6) on kin in the family's form."""
        return arm_measures.measures(self.family, kin, q)

    def configuration(self, kin, q):
        """Names "shoulder front|back, elbow up|down, wrist no flip|flip" of q (N, 6) by the
        signs of the measures (reference_signs); "... singular" exactly at a singularity."""
        return arm_measures.named(self.family, kin, q, reference_signs(self.family, kin), WORDS)

    @staticmethod
    def toward_seed(robot, poses, Q, is_ls, seed, distance):
        return toward_seed(robot, poses, Q, is_ls, seed, distance)

    near_starts = staticmethod(near_starts)
    distinct = staticmethod(distinct)


def toward_seed(robot, poses, Q, is_ls, seed, distance):
    """Q (N, 8, 6) with each wrist-singular exact solution replaced by the member of its
    family nearest the seed (N, 6) by distance(q, i) (q (K, L, 6) and poses i (K, 1): (K, L)),
    all at once. At the singularity axis 6 lies along +-axis 4, so q4 + s t with q6
    re-solved for the orientation (s = +-1: q6 = q6_0 - t at the singularity itself) reach
    the pose for every t, and the position does not depend on them. t is searched by
    wrist.grid_search from 64 values around the circle, with the members that line q4 up
    with the seed's and the solution itself as candidates; a member counts only where it
    reproduces the pose's orientation to EXACT_TOL, or as well as the solution it replaces
    (beside the singularity the family holds only to |sin q5|)."""
    kin = robot.nominal
    m = np.abs(arm_measures.measures(robot.family.name, kin, Q.reshape(-1, 6))[0])
    singular = (m.reshape(Q.shape[:2]) <= 1e-6) & ~is_ls
    if not singular.any():
        return Q
    R, p = poses()
    i, b = np.nonzero(singular)
    q0, R_0T = Q[i, b], R[i]
    H = kin.H
    x6 = np.cross(H[:, 5], np.eye(3)[np.argmin(np.abs(H[:, 5]))])
    x6 /= np.linalg.norm(x6)
    R_5 = rot_stack(H[:, 4], q0[:, 4])
    s = np.sign((R_5 @ H[:, 5]) @ H[:, 3])
    R_03 = rot_stack(H[:, 0], q0[:, 0]) @ rot_stack(H[:, 1], q0[:, 1])
    R_03 = R_03 @ rot_stack(H[:, 2], q0[:, 2])
    y = (R_0T @ kin.R_6T.T @ x6)[:, None, :, None]                 # R_06 x6, (K, 1, 3, 1)
    tol = np.maximum(_orientation_error(robot, q0, R_0T), EXACT_TOL)

    def cost(t):
        q = np.repeat(q0[:, None], t.shape[1], axis=1)
        q[..., 3] += s[:, None] * t
        # q6 by Subproblem 1: turn x6 onto R_05^T R_06 x6 about h6.
        R_05 = R_03[:, None] @ rot_stack(H[:, 3], q[..., 3]) @ R_5[:, None]
        target = (np.swapaxes(R_05, -1, -2) @ y)[..., 0]
        q[..., 5] = np.arctan2(target @ np.cross(H[:, 5], x6), target @ x6)
        ok = _orientation_error(robot, q, R_0T[:, None]) <= tol[:, None]
        return np.where(ok, distance(q, i[:, None]), np.inf), q

    circle = np.broadcast_to(np.linspace(-np.pi, np.pi, 64, endpoint=False), (len(q0), 64))
    t = np.concatenate([(s * (seed[i, 3] - q0[:, 3]))[:, None], circle], axis=1)
    Q = Q.copy()
    Q[i, b] = wrist.grid_search(cost, t, np.zeros(len(q0)), distance(q0[:, None], i[:, None])[:, 0],
                                q0, 2 * np.pi / 64)
    return Q


def _orientation_error(robot, q, R):
    """max |R_0T(q) - R| per row of q (K, 6) on the nominal model."""
    R_q, _ = fwdkin(robot.nominal, q)
    return np.abs(R_q - R).max(axis=(-1, -2))


def position_measure(kin, q):
    """The "spherical" family's one position singularity, signed, of q (N, 6) on kin in its
    form (joint origin 4 at the wrist centre): det [h1 x (c - o1), h2 x (c - o2), h3 x (c - o3)]
    over the product of the columns' lengths, c the wrist centre and h_i, o_i axis i and its
    origin at q. Zero where the centre's Jacobian in q1, q2, q3 is singular (two Subproblem 5
    roots meet), changing sign across it; scale-free."""
    q = np.asarray(q, dtype=float)
    H, P = kin.H, kin.P
    R = np.broadcast_to(np.eye(3), (len(q), 3, 3))
    o = P[:, 0] + np.zeros((len(q), 3))
    axes, origins = [], []
    for j in range(3):
        axes.append(R @ H[:, j])
        origins.append(o)
        R = R @ rot_stack(H[:, j], q[:, j])
        o = o + R @ P[:, j + 1]
    cols = np.stack([np.cross(h, o - oi) for h, oi in zip(axes, origins)], axis=-1)
    scale = np.prod(np.linalg.norm(cols, axis=1), axis=-1)
    return np.linalg.det(cols) / np.maximum(scale, np.finfo(float).tiny)


class PositionHooks(Hooks):
    """The hooks of the "spherical" family (a spherical wrist on a general positioning arm,
    positioned by Subproblem 5). Its arm has one position singularity, not a shoulder and an
    elbow apart: measures gives (wrist, position, position), the position measure standing in
    both the elbow's and the shoulder's place (Robot.singularities reports it under both).
    Its branches are Subproblem 5 roots ordered by q1, no named sides: configuration raises
    ValueError."""

    def measures(self, kin, q):
        """(wrist, position, position) signed measures of q (N, 6) on kin in the form."""
        position = position_measure(kin, q)
        return arm_measures.measures(self.family, kin, q)[0], position, position

    def configuration(self, kin, q):
        raise ValueError("configuration is not defined for the 'spherical' family: its "
                         "branches are Subproblem 5 roots ordered by q1, not named sides")
