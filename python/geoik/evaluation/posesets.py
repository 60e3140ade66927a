"""Pose sets for evaluating an arm: random, singular, and beyond the reach.

For any arm (what `geoik evaluate` uses, boundary_sets): joint vectors drawn within the
arm's limits (geoik.presets.sample_q), then
- singular(): one set per singular measure of the arm's family (Robot.singular_measures):
  one joint moved to a zero of the measure (found by a scan and bisection), the set named
  after the singularity Robot.singularities reports there;
- beyond_reach(): poses whose wrist point (where axes 5 and 6 meet) is `gap` metres beyond
  the farthest such point the arm reaches, seen from axis 1 (found by a search over joints
  2 to 4), orientation kept.
A set that cannot be made for an arm is not faked: boundary_sets says why.

The UR-form constructions below (wrist, elbow, shoulder, beyond) are closed forms for arms
in UR form (h2 = h3 = h4, p_12 = p_56 = 0); the calibrated-arm part and the UR tests use
them. Each takes a Robot, a count and a NumPy Generator, and returns a PoseSet. Joint
vectors are drawn uniformly from [-pi, pi]^6 and then constrained:
- wrist:    q5 = 0 or pi (half each): axes 2, 3, 4 and 6 parallel.
- elbow:    the elbow stretched, ||p_23 + R(h2, q3) p_34|| at its maximum (q3 = 0 on a UR).
- shoulder: q2 chosen so that the wrist centre (axes 5 and 6 meet there) lies in the plane of
            axes 1 and 2, where q1's two roots merge.
- beyond:   an elbow-stretched pose with its position pushed `gap` metres further out, along
            from the shoulder, orientation kept: no solution with that orientation comes closer
            than `gap` (see beyond()).
"""

from typing import NamedTuple, Optional

import numpy as np

from ..kinematics import rot_stack
from ..presets import sample_q
from ..subproblems import sp1, sp4


class PoseSet(NamedTuple):
    name: str
    R: np.ndarray            # (N, 3, 3)
    p: np.ndarray            # (N, 3)
    q: Optional[np.ndarray]  # (N, 6) joints that reach the pose exactly, or None if unreachable
    gap: float = 0.0         # metres beyond the reach (beyond sets only)


def _elbow_stretch(kin):
    """q3 at which ||p_23 + R(h2, q3) p_34|| is largest: p_34 turned towards p_23 about h2."""
    return sp1(kin.P[:, 3], kin.P[:, 2], kin.H[:, 1])[0]


def _uniform(rng, n):
    return rng.uniform(-np.pi, np.pi, (n, 6))


def _set(robot, name, q):
    R, p = robot.fk(q)
    return PoseSet(name, R, p, q)


def random(robot, n, rng):
    return _set(robot, "random", _uniform(rng, n))


def wrist(robot, n, rng):
    q = _uniform(rng, n)
    q[:, 4] = np.where(np.arange(n) % 2 == 0, 0.0, np.pi)
    return _set(robot, "wrist (q5 = 0, pi)", q)


def elbow(robot, n, rng):
    q = _uniform(rng, n)
    q[:, 2] = _elbow_stretch(robot.kin)
    return _set(robot, "elbow (stretched)", q)


def shoulder(robot, n, rng):
    """In UR form axis 2 passes through p_01, so the wrist centre seen from there is
    p_16 = R_12 u with u = p_23 + R_23 p_34 + R_24 p_45 (p_12 = p_56 = 0), and it lies in the
    plane of axes 1 and 2 when (h1 x h2)^T R(h2, q2) u = 0: Subproblem 4 for q2."""
    H, P = robot.kin.H, robot.kin.P
    h1, h2 = H[:, 0], H[:, 1]
    q = _uniform(rng, n)
    R_23, R_24 = rot_stack(h2, q[:, 2]), rot_stack(h2, q[:, 2] + q[:, 3])
    u = P[:, 2] + R_23 @ P[:, 3] + R_24 @ P[:, 4]
    normal = np.cross(h1, h2)
    normal /= np.linalg.norm(normal)
    for i in range(n):
        roots, _ = sp4(normal, u[i], h2, 0.0)  # exact whenever u is not along h2
        q[i, 1] = roots[i % len(roots)]
    return _set(robot, "shoulder (wrist centre in plane of axes 1, 2)", q)


def beyond(robot, n, rng, gap):
    """Poses whose wrist centre is `gap` metres outside every wrist centre the arm can reach.

    In UR form the wrist centre w (axes 5 and 6 meet there) lies, for each q1, in the plane
    normal to axis 2 at offset c = h2^T (p_23 + p_34 + p_45) from the shoulder s = p_01, within
    rho = max ||p_23 + R_23 p_34||_perp + ||p_45||_perp of the point s + c h2: the union over
    q1 is within the ball of radius sqrt(rho^2 + c^2) about s. An elbow-stretched arm whose
    wrist offset also points along the arm reaches that sphere; moving the pose gap further
    out from s (orientation kept) leaves every solution with exact orientation at least gap
    from the position, since the tool moves with w.
    """
    H, P = robot.kin.H, robot.kin.P
    h2 = H[:, 1]
    q = _uniform(rng, n)
    q[:, 2] = _elbow_stretch(robot.kin)
    arm = P[:, 2] + rot_stack(h2, q[0, 2]) @ P[:, 3]  # joint 2 -> joint 4, in frame 2
    q[:, 3] = sp1(P[:, 4], arm, h2)[0] - q[:, 2]               # p_45 turned along the arm
    R, p = robot.fk(q)
    w = p - np.einsum("nij,j->ni", R @ robot.kin.R_6T.T, P[:, 6])  # wrist centres
    out = w - P[:, 0]
    out /= np.linalg.norm(out, axis=1)[:, None]
    return PoseSet(f"beyond reach by {gap:g} m", R, p + gap * out, None, gap)


def standard_sets(robot, n, seed):
    """The evaluation's singular and boundary sets, n poses each, reproducible from seed."""
    rng = np.random.default_rng(seed)
    return [wrist(robot, n, rng), elbow(robot, n, rng), shoulder(robot, n, rng),
            beyond(robot, n, rng, 1e-3), beyond(robot, n, rng, 0.1)]


# Any arm ---------------------------------------------------------------------------------

SCAN = 64           # grid points over [-pi, pi] when looking for a measure's zeros
BISECTIONS = 64     # halvings of a bracket: far below the rounding of the angle
REACH_GRID = 20     # grid points per joint (2, 3, 4) in the search for the farthest reach
REACH_STARTS = 4    # best grid points refined
REACH_STEPS = 60    # pattern-search steps, each halving the step size


def _measure(robot, k, q):
    return robot.singular_measures(q)[k]


def _pick_joint(robot, k, rng):
    """The joint along which measure k changes sign for the most random q (lowest index on a
    tie), and for how many of 16; None if the measure never changes sign."""
    q = sample_q(robot, 16, rng)
    grid = np.linspace(-np.pi, np.pi, SCAN)
    best, count = None, 0
    for j in range(robot.dof):
        Q = np.repeat(q[:, None], SCAN, axis=1)
        Q[:, :, j] = grid
        m = _measure(robot, k, Q.reshape(-1, robot.dof)).reshape(16, SCAN)
        changes = int(np.sum(np.any(m[:, :-1] * m[:, 1:] <= 0, axis=1)))
        if changes > count:
            best, count = j, changes
    return best, count


def _zeros(robot, k, j, q):
    """q (n, dof) with joint j moved to a zero of measure k (the zeros along j taken in turn,
    row i the i-th modulo their number); rows without a zero are dropped."""
    n = len(q)
    grid = np.linspace(-np.pi, np.pi, SCAN)
    Q = np.repeat(q[:, None], SCAN, axis=1)
    Q[:, :, j] = grid
    m = _measure(robot, k, Q.reshape(-1, robot.dof)).reshape(n, SCAN)
    brackets = m[:, :-1] * m[:, 1:] <= 0
    keep, lo, hi = [], [], []
    for i in range(n):
        found = np.flatnonzero(brackets[i])
        if len(found):
            b = found[i % len(found)]
            keep.append(i)
            lo.append(grid[b])
            hi.append(grid[b + 1])
    q = q[keep].copy()
    lo, hi = np.array(lo), np.array(hi)
    q_lo = q.copy()
    q_lo[:, j] = lo
    m_lo = _measure(robot, k, q_lo)
    for _ in range(BISECTIONS):
        q[:, j] = 0.5 * (lo + hi)
        m_mid = _measure(robot, k, q)
        left = m_lo * m_mid <= 0
        hi = np.where(left, q[:, j], hi)
        lo = np.where(left, lo, q[:, j])
        m_lo = np.where(left, m_lo, m_mid)
    q[:, j] = 0.5 * (lo + hi)
    return q


def _singularity_name(robot, q, k):
    """The singularity Robot.singularities reports at every row of q, or "measure k"."""
    try:
        flags = robot.singularities(q)
    except ValueError:
        return f"measure {k + 1}"
    names = [name for name, at in flags.items() if np.all(at)]
    return names[0] if len(names) == 1 else f"measure {k + 1}"


def singular(robot, n, rng):
    """One PoseSet per singular measure of robot's family, n poses each (fewer where some
    random joint vectors have no zero along the chosen joint), and {name: why} for the
    measures no set could be made for. Each set's joint vectors are exactly singular on
    robot.nominal (on a near arm the real arm's singularity lies next to it)."""
    measures = robot.singular_measures(np.zeros(robot.dof))
    if not measures:
        return [], {"singular": f"the {robot.family.name!r} family defines no singular "
                                "measures"}
    sets, not_made = [], {}
    for k in range(len(measures)):
        j, _ = _pick_joint(robot, k, rng)
        if j is None:
            not_made[f"measure {k + 1}"] = "changes sign along no joint"
            continue
        q = _zeros(robot, k, j, sample_q(robot, n, rng))
        if len(q) == 0:
            not_made[f"measure {k + 1}"] = f"no zero along joint {j + 1}"
            continue
        name = _singularity_name(robot, q, k)
        label = f"{name} (q{j + 1} put on it" + (", nominal model)" if not robot.exact else ")")
        R, p = robot.fk(q)
        sets.append(PoseSet(label, R, p, q))
    return sets, not_made


def wrist_point(robot):
    """Where axes 5 and 6 of robot.kin meet at q = 0, as the offset d (3,) in the tool frame
    (the point is p - R d at any q), and the point s on axis 1 nearest axis 2; or None with
    why when axes 5 and 6 do not meet (to 1e-9 of the arm's size)."""
    kin = robot.kin
    o = np.cumsum(kin.P[:, :-1], axis=1)  # joint origins at q = 0
    closest = []
    for i, j in ((4, 5), (0, 1)):
        h_i, h_j, r = kin.H[:, i], kin.H[:, j], o[:, j] - o[:, i]
        A = np.array([[1.0, -(h_i @ h_j)], [h_i @ h_j, -1.0]])
        if abs(np.linalg.det(A)) < 1e-12:  # parallel: o_i, and the point of axis j nearest it
            closest.append((o[:, i], o[:, j] + ((o[:, i] - o[:, j]) @ h_j) * h_j))
            continue
        a, b = np.linalg.solve(A, np.array([r @ h_i, r @ h_j]))
        closest.append((o[:, i] + a * kin.H[:, i], o[:, j] + b * kin.H[:, j]))
    (w5, w6), (s, _) = closest
    if np.linalg.norm(w5 - w6) > 1e-9 * robot.size:
        return None, None, (f"axes 5 and 6 do not meet (they miss by "
                            f"{np.linalg.norm(w5 - w6):.2g} m): no wrist point")
    R0, p0 = robot.fk(np.zeros(robot.dof))
    return R0.T @ (p0 - 0.5 * (w5 + w6)), s, None


def farthest_reach(robot):
    """(r_max, q (dof,)): the largest distance from s (wrist_point) to the wrist point over
    every q, and a q that reaches it. q1 turns about axis 1, through s, and q5, q6 turn
    about axes through the point: only joints 2 to 4 matter, searched on a grid and then by
    a pattern search from its best points. None if there is no wrist point."""
    d, s, why = wrist_point(robot)
    if why:
        return None, None

    def reach(q234):
        q = np.zeros((len(q234), robot.dof))
        q[:, 1:4] = q234
        R, p = robot.fk(q)
        return np.linalg.norm(p - R @ d - s, axis=1)

    g = np.linspace(-np.pi, np.pi, REACH_GRID, endpoint=False)
    grid = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    r = reach(grid)
    moves = np.stack(np.meshgrid(*[[-1.0, 0.0, 1.0]] * 3, indexing="ij"), -1).reshape(-1, 3)
    best_r, best_q = -np.inf, None
    for x in grid[np.argsort(r)[-REACH_STARTS:]]:
        step = 2 * np.pi / REACH_GRID
        for _ in range(REACH_STEPS):
            cand = x + step * moves
            rc = reach(cand)
            x = cand[np.argmax(rc)]
            step *= 0.5
        rx = reach(x[None])[0]
        if rx > best_r:
            best_r, best_q = rx, x
    q = np.zeros(robot.dof)
    q[1:4] = best_q
    return float(best_r), q


def beyond_reach(robot, n, rng, gap, reach=None):
    """Poses whose wrist point is `gap` metres farther from s than the farthest it reaches
    (farthest_reach), the orientation of a pose that reaches the farthest kept: every
    solution with that orientation has its wrist point within r_max of s, and the tool moves
    with the wrist point, so none comes closer to the position than gap. Returns the PoseSet,
    or (None, why) when it cannot be made."""
    d, s, why = wrist_point(robot)
    if why:
        return None, why
    r_max, q_far = reach if reach is not None else farthest_reach(robot)
    q = sample_q(robot, n, rng)
    q[:, 1:4] = q_far[1:4]
    R, p = robot.fk(q)
    w = p - np.einsum("nij,j->ni", R, d)
    out = (w - s) / np.linalg.norm(w - s, axis=1)[:, None]
    return PoseSet(f"beyond reach by {gap:g} m", R, p + gap * out, None, gap), None


def boundary_sets(robot, n, seed):
    """The evaluation's singular and beyond-reach sets for any arm, n poses each,
    reproducible from seed: (list of PoseSet, {set: why it was not made})."""
    rng = np.random.default_rng(seed)
    sets, not_made = singular(robot, n, rng)
    reach = farthest_reach(robot)
    for gap in (1e-3, 0.1):
        s, why = beyond_reach(robot, n, rng, gap, reach)
        if s is None:
            not_made[f"beyond reach by {gap:g} m"] = why
        else:
            sets.append(s)
    return sets, not_made
