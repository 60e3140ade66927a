"""The pose arguments of the IK methods: (R, p) or T, single or stacked, checked once."""

import os

import numpy as np

from . import _core
from . import _validate as v


def _first(mask):
    return int(np.argmin(mask))


def poses(args, on_invalid, project_rotation):
    """(R, p) or (T,) -> R (N, 3, 3), p (N, 3), leading shape, and valid (N,) or None.

    on_invalid="raise": the first bad pose raises ValueError. "nan": shapes must still be
    right, but a pose with a non-finite entry, a T whose last row is not [0, 0, 0, 1], or an R
    that is not a rotation is only marked invalid.
    """
    if on_invalid not in ("raise", "nan"):  # also checked by Robot.ik
        raise ValueError(f"`on_invalid` must be 'raise' or 'nan', got {on_invalid!r}")
    strict = on_invalid == "raise"
    if len(args) == 1:
        T, leading = v.stacked(args[0], "T", (4, 4), finite=strict)
        R, p = np.ascontiguousarray(T[:, :3, :3]), np.ascontiguousarray(T[:, :3, 3])
        homogeneous = np.all(T[:, 3, :] == [0.0, 0.0, 0.0, 1.0], axis=1)
        if strict and not homogeneous.all():
            where = f"T[{_first(homogeneous)}]" if T.shape[0] > 1 else "T"
            raise ValueError(f"`{where}` must be homogeneous: its last row must be [0, 0, 0, 1]")
        R_name = "T[..., :3, :3]"
    elif len(args) == 2:
        R, leading_R = v.stacked(args[0], "R", (3, 3), finite=strict)
        p, leading_p = v.stacked(args[1], "p", (3,), finite=strict)
        if leading_R != leading_p:
            raise ValueError(f"`R` holds {R.shape[0]} poses of shape {leading_R} but `p` holds "
                             f"{p.shape[0]} of shape {leading_p}")
        leading, homogeneous, R_name = leading_R, True, "R"
    else:
        raise TypeError("ik takes (R, p) or a homogeneous transform T")
    if strict:
        if project_rotation:
            R = v.nearest_rotations(R)
        v.rotations(R, R_name)
        return R, p, leading, None
    valid = (np.isfinite(R).all(axis=(1, 2)) & np.isfinite(p).all(axis=1)) & homogeneous
    if project_rotation:
        R = v.nearest_rotations(R, valid)
    err, det = _core.rotation_errors(R)
    valid &= (err <= v.ROTATION_TOL) & (det > 0)
    return R, p, leading, None if valid.all() else valid


def transform(T, name):
    """A (4, 4) homogeneous transform argument, checked."""
    T = v.fixed(T, name, (4, 4))
    if np.any(T[3] != [0.0, 0.0, 0.0, 1.0]):
        raise ValueError(f"`{name}` must be homogeneous: its last row must be [0, 0, 0, 1]")
    v.rotations(np.ascontiguousarray(T[None, :3, :3]), f"{name}[:3, :3]")
    return T


def threads(value):
    """threads= of ik: a positive int, or None for all cores."""
    if value is None:
        return os.cpu_count() or 1
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise ValueError(f"`threads` must be a positive integer or None, got {value!r}")
    return int(value)


def branch(value, count=8):
    """branch= of ik: an int in [0, count)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or \
            not 0 <= value < count:
        raise ValueError(f"`branch` must be an integer in [0, {count}) or None, got {value!r}")
    return int(value)
