"""Joint limits and the 2pi variants of IK solutions: which shifts q + 2 pi k stay within the
limits, every variant of a solution, and the variant nearest a seed.

Limits are a (6, 2) array of [lower, upper] in rad; an infinite pair marks a continuous joint.
A revolute joint's angle q reaches the same pose as q + 2 pi k for every integer k, so a
solution in [-pi, pi] stands for every shift of each joint that stays within the limits.
"""

import numpy as np

from . import _validate as v

TWO_PI = 2 * np.pi
METRICS = ("l1", "l2", "linf")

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
    """limits as a (dof, 2) float array, lower <= upper, no NaN; else ValueError."""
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
    return a


def shift_range(q, limits):
    """Integers k_lo <= k <= k_hi with q + 2 pi k within the limits, per joint: q (..., 6) ->
    (k_lo, k_hi), each (..., 6); k_lo > k_hi where no shift fits; +-inf for a continuous
    joint. A margin of 1e-12 rad keeps a limit hit by rounding."""
    lo, hi = limits[:, 0], limits[:, 1]
    with np.errstate(invalid="ignore"):  # inf - inf does not occur: q is finite
        k_lo = np.ceil((lo - q) / TWO_PI - 1e-12)
        k_hi = np.floor((hi - q) / TWO_PI + 1e-12)
    return k_lo, k_hi


def within(q, limits):
    """(...) bool: every joint of q within the limits (1e-12 rad of slack)."""
    return np.all((q >= limits[:, 0] - 1e-12) & (q <= limits[:, 1] + 1e-12), axis=-1)


def variants(q, limits):
    """Every q + 2 pi k (k per joint) within the limits, for one q (6,): (M, 6), M = 0 when a
    joint has no shift that fits. A continuous joint keeps the given value."""
    k_lo, k_hi = shift_range(q, limits)
    if np.any(k_lo > k_hi):
        return np.zeros((0, 6))
    per_joint = []
    for j in range(6):
        if np.isinf(limits[j]).all():
            per_joint.append(np.array([q[j]]))
        else:
            per_joint.append(q[j] + TWO_PI * np.arange(k_lo[j], k_hi[j] + 1))
    grids = np.meshgrid(*per_joint, indexing="ij")
    return np.stack([g.ravel() for g in grids], axis=-1)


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


def distance(dq, metric="l2", weights=None):
    """Distance of joint moves dq (..., 6): "l1" sum, "l2" Euclidean, "linf" the largest
    move, each of |dq_j| times weights_j (default 1)."""
    if metric not in METRICS:
        raise ValueError(f"`metric` must be one of {', '.join(METRICS)}, got {metric!r}")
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
