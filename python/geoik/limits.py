"""Joint limits and the 2pi variants of IK solutions: which shifts q + 2 pi k stay within the
limits, every variant of a solution, and the variant nearest a seed.

Limits are a (6, 2) array of [lower, upper] in rad (all_variants takes (dof, 2)). A revolute
joint's angle q reaches the same pose as q + 2 pi k for every integer k, so a solution in
[-pi, pi] stands for every shift of each joint that stays within the limits.

An infinite bound: [-inf, inf] marks a continuous joint, and [-inf, u] or [l, inf] a joint
bounded on one side. Such a joint would have infinitely many variants, so it contributes one
value to all_variants: the solution's angle wrapped to [-pi, pi] when that is within the limits,
else the angle within them nearest it (the one next to the finite bound). ik_closest shifts
such a joint toward the seed as any other (nearest).
"""

import numpy as np

from . import _validate as v

TWO_PI = 2 * np.pi
METRICS = ("l1", "l2", "linf")
SAME_TOL = 1e-12          # rad: solutions this close modulo 2pi on every joint are one
SLACK = 1e-12             # turns (6e-12 rad) a joint may pass its limit by: rounding (as C++'s
                          # nearest_shift)
MAX_VARIANTS = 1_000_000  # rows all_variants builds at most (48 MB of float64 for 6 joints)

# The ROS description's limits (ur_description): +-2pi, the elbow +-pi; joint 6 of the UR3
# and UR3e is continuous.
_DEFAULT = np.array([[-TWO_PI, TWO_PI]] * 6)
_DEFAULT[2] = [-np.pi, np.pi]
_CONTINUOUS_WRIST = {"ur3", "ur3e"}


def preset_limits(name):
    limits = _DEFAULT.copy()
    if name in _CONTINUOUS_WRIST:
        limits[5] = [-np.inf, np.inf]
    return limits


def check(limits, name="limits", dof=6):
    """limits as a (dof, 2) float array, lower <= upper, no NaN, some finite angle within
    each joint's (lower < inf, upper > -inf); else ValueError."""
    a = v.as_float_array(limits, name)
    if a.shape != (dof, 2):
        raise ValueError(f"Expected `{name}` to have shape ({dof}, 2) ([lower, upper] per "
                         f"joint), got {a.shape}")
    if np.isnan(a).any():
        raise ValueError(f"`{name}` must not contain NaN")
    bad = np.nonzero(a[:, 0] > a[:, 1])[0]
    if bad.size:
        j = int(bad[0])
        raise ValueError(f"`{name}` of joint {j + 1}: lower {a[j, 0]:g} > upper {a[j, 1]:g}")
    # [inf, inf] or [-inf, -inf] passes lower <= upper but holds no angle at all.
    bad = np.nonzero((a[:, 0] == np.inf) | (a[:, 1] == -np.inf))[0]
    if bad.size:
        j = int(bad[0])
        raise ValueError(f"`{name}` of joint {j + 1}: [{a[j, 0]:g}, {a[j, 1]:g}] holds no "
                         f"finite angle")
    return a


def shift_range(q, limits):
    """Integers k_lo <= k <= k_hi with q + 2 pi k within the limits, per joint: q (..., dof)
    -> (k_lo, k_hi), each (..., dof); k_lo > k_hi where no shift fits; -inf or inf on the
    side of an infinite bound. A margin of SLACK turns keeps a limit hit by rounding."""
    lo, hi = limits[:, 0], limits[:, 1]
    with np.errstate(invalid="ignore"):  # inf - inf does not occur: q is finite
        k_lo = np.ceil((lo - q) / TWO_PI - SLACK)
        k_hi = np.floor((hi - q) / TWO_PI + SLACK)
    return k_lo, k_hi


def within(q, limits):
    """(...) bool: every joint of q within the limits, with shift_range's slack (SLACK turns,
    6e-12 rad): a joint that a shift put on its limit up to rounding is within."""
    slack = TWO_PI * SLACK
    return np.all((q >= limits[:, 0] - slack) & (q <= limits[:, 1] + slack), axis=-1)


def variants(q, limits):
    """Every q + 2 pi k (k per joint) within the limits, for one q (dof,): (M, dof), M = 0
    when a joint has no shift that fits. A joint with an infinite bound gives one value (see
    the module docstring); ValueError beyond MAX_VARIANTS rows."""
    q = np.asarray(q, dtype=float)
    return all_variants(q[None], [False], [0], limits)[0]


def all_variants(Q, is_ls, branch, limits):
    """Every 2pi variant within the limits of the solutions Q (B, dof) of one pose, each
    listed once: (rows (K, dof), flags (K,) bool, branches (K,) int), the flag and branch of
    the solution each row came from, ordered by solution, then by variant (the first joint's
    shift varying slowest).

    Solutions equal modulo 2pi on every joint (within SAME_TOL rad) have the same variants:
    the first exact one of them is kept, else the first. Those kept cannot share a variant,
    so each one's variants are the product of its joints' admissible shifts, with no
    comparison of rows. A joint with an infinite bound contributes one value: the angle
    wrapped to [-pi, pi] if within the limits, else the angle within them nearest it.
    More than MAX_VARIANTS rows is a ValueError, raised before any row is built.
    """
    Q = v.as_float_array(Q, "Q")
    if Q.ndim != 2:
        raise ValueError(f"Expected `Q` to have shape (B, dof), got {Q.shape}")
    v.check_finite(Q, "Q")
    limits = check(limits, dof=Q.shape[1])
    is_ls, branch = np.asarray(is_ls, dtype=bool), np.asarray(branch, dtype=int)
    if is_ls.shape != (len(Q),) or branch.shape != (len(Q),):
        raise ValueError(f"Expected `is_ls` and `branch` to have shape ({len(Q)},), got "
                         f"{is_ls.shape} and {branch.shape}")
    keep = _distinct(Q, is_ls)
    Q, is_ls, branch = Q[keep], is_ls[keep], branch[keep]

    unbounded = np.isinf(limits).any(axis=1)
    Q = np.where(unbounded, _wrap(Q), Q)
    k_lo, k_hi = shift_range(Q, limits)
    # The one shift of an unbounded joint: 0 if the wrapped angle fits, else the nearest.
    k0 = np.clip(0.0, k_lo, k_hi)
    k_lo, k_hi = np.where(unbounded, k0, k_lo), np.where(unbounded, k0, k_hi)

    per_joint = np.maximum(k_hi - k_lo + 1, 0)        # float: no overflow for huge limits
    counts = per_joint.prod(axis=1)
    total = counts.sum()
    if total > MAX_VARIANTS:
        raise ValueError(_too_many(total, len(Q), per_joint, limits))
    counts = counts.astype(int)

    rows = [np.zeros((0, Q.shape[1]))]
    for q, lo, hi, n in zip(Q, k_lo, k_hi, counts):
        if n:
            axes = [q[j] + TWO_PI * np.arange(lo[j], hi[j] + 1) for j in range(len(q))]
            rows.append(np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(n, -1))
    return np.concatenate(rows), np.repeat(is_ls, counts), np.repeat(branch, counts)


def _wrap(q):
    """q shifted by a multiple of 2pi into [-pi, pi]; q already there is left as it is."""
    return q - TWO_PI * np.round(q / TWO_PI)


def _distinct(Q, is_ls):
    """Indices, in order, of the rows of Q (B, dof) to keep: of rows equal modulo 2pi on every
    joint (within SAME_TOL), the first exact one, else the first. B is at most 16: the
    (B, B) comparison is cheap."""
    same = np.abs(_wrap(Q[:, None] - Q[None])).max(axis=-1, initial=0.0) <= SAME_TOL
    kept = []
    for i in sorted(range(len(Q)), key=lambda i: (is_ls[i], i)):  # exact ones first
        if not any(same[i, j] for j in kept):
            kept.append(i)
    return sorted(kept)


def _too_many(total, n_solutions, per_joint, limits):
    """The cap's message: the count, the cap, and the joints whose limits allow several
    shifts (the ones to narrow)."""
    wide = [f"joint {j + 1} [{limits[j, 0]:.4g}, {limits[j, 1]:.4g}] ({per_joint[:, j].max():.0f} "
            f"shifts)" for j in range(limits.shape[0]) if per_joint[:, j].max() > 1]
    return (f"The limits allow {total:,.0f} 2pi variants of {n_solutions} solutions, more "
            f"than geoik.limits.MAX_VARIANTS = {MAX_VARIANTS:,}; narrow the limits of "
            f"{', '.join(wide)}")


def nearest(Q, seed, limits):
    """Each joint of Q (..., 6) shifted by 2 pi k to the value within the limits nearest the
    seed (..., 6), joint by joint. Returns (shifted, feasible (...)): where some joint has no
    shift within the limits, feasible is False (and that row is left unshifted)."""
    k_lo, k_hi = shift_range(Q, limits)
    k = np.clip(np.round((seed - Q) / TWO_PI), k_lo, k_hi)
    feasible = np.all(k_lo <= k_hi, axis=-1)
    k = np.where(np.isfinite(k), k, 0.0)
    return Q + TWO_PI * np.where(feasible[..., None], k, 0.0), feasible


def nearest_distance(Q, seed, limits, metric="l2", weights=None):
    """nearest() and the distance of each shifted row from its seed: (shifted, distance
    (...)), the distance inf where no shift fits the limits. ik_closest's measure."""
    shifted, feasible = nearest(Q, seed, limits)
    return shifted, np.where(feasible, distance(shifted - seed, metric, weights), np.inf)


def check_metric(metric):
    """metric= of ik_closest: one of METRICS (True), else ValueError."""
    if metric not in METRICS:
        raise ValueError(f"`metric` must be one of {', '.join(METRICS)}, got {metric!r}")
    return True


def distance(dq, metric="l2", weights=None):
    """Distance of joint moves dq (..., 6): "l1" sum, "l2" Euclidean, "linf" the largest
    move, each of |dq_j| times weights_j (default 1)."""
    check_metric(metric)
    m = np.abs(dq) if weights is None else np.abs(dq) * weights
    if metric == "l1":
        return m.sum(axis=-1)
    if metric == "l2":
        return np.sqrt(np.sum(m * m, axis=-1))
    return m.max(axis=-1)


def check_weights(weights, dof=6):
    if weights is None:
        return None
    w = v.fixed(weights, "weights", (dof,))
    if np.any(w < 0):
        raise ValueError(f"`weights` must be >= 0, got {w}")
    return w
