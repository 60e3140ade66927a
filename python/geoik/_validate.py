"""Input checks for the public API: clear TypeError/ValueError before anything reaches C++."""

import numpy as np

from . import _core

ROTATION_TOL = 1e-6  # max |R^T R - I| entry accepted as a rotation matrix


def as_float_array(x, name):
    """x as a C-contiguous float64 array; TypeError for complex, object, bool or text."""
    try:
        a = np.asarray(x)
    except Exception as exc:  # ragged lists and the like
        raise TypeError(f"`{name}` must be a numeric array, got {type(x).__name__}") from exc
    if a.dtype.kind not in "iuf":
        raise TypeError(f"`{name}` must be a real numeric array, got dtype {a.dtype}")
    return np.asarray(a, dtype=np.float64, order="C")


def _shape_text(shape):
    return "(" + ", ".join(str(n) for n in shape) + ("," if len(shape) == 1 else "") + ")"


def stacked(x, name, trailing, finite=True):
    """Promotes x of shape trailing or (..., *trailing) to (N, *trailing); with finite, every
    entry must be finite.

    Returns (array (N, *trailing), leading shape); leading is () for a single input.
    """
    a = as_float_array(x, name)
    k = len(trailing)
    if a.ndim < k or a.shape[a.ndim - k:] != tuple(trailing):
        raise ValueError(f"Expected `{name}` to have shape {_shape_text(trailing)} or "
                         f"(N, {', '.join(map(str, trailing))}), got {a.shape}")
    leading = a.shape[:a.ndim - k]
    if finite:
        check_finite(a, name)
    return a.reshape((-1,) + tuple(trailing)), leading


def fixed(x, name, shape):
    """x as a float64 array of exactly this shape, finite."""
    a = as_float_array(x, name)
    if a.shape != tuple(shape):
        raise ValueError(f"Expected `{name}` to have shape {_shape_text(shape)}, got {a.shape}")
    check_finite(a, name)
    return a


def scalar(x, name):
    a = as_float_array(x, name)
    if a.ndim != 0:
        raise ValueError(f"Expected `{name}` to be a scalar, got shape {a.shape}")
    check_finite(a, name)
    return float(a)


def check_finite(a, name):
    if not np.all(np.isfinite(a)):
        bad = np.argwhere(~np.isfinite(a))[0]
        where = f"{name}[{', '.join(map(str, bad))}]" if a.ndim else name
        raise ValueError(f"`{name}` must be finite, but {where} is {a[tuple(bad)]}")


def unit(a, name, tol=1e-9):
    n = np.linalg.norm(a)
    if abs(n - 1.0) > tol:
        raise ValueError(f"`{name}` must be a unit vector, but its norm is {n:.12g}")
    return a


def rotations(R, name):
    """R (N, 3, 3): each orthonormal within ROTATION_TOL with det > 0, else ValueError naming it."""
    i, err, det = _core.first_non_rotation(R, ROTATION_TOL)
    if i >= 0:
        where = f"{name}[{i}]" if R.shape[0] > 1 else name
        raise ValueError(f"{where} is not a rotation matrix: max |R^T R - I| = {err:.3g} "
                         f"(tolerance {ROTATION_TOL:g}), det = {det:.6g}")


def nearest_rotations(R, where=None):
    """Each R (N, 3, 3) (or those selected by the bool mask `where`) replaced by the rotation
    nearest it in the Frobenius norm, U V^T of its SVD. A matrix with det <= 0 is left as it is
    (the rotation check then rejects it): projecting a reflection would hide the error."""
    R = R.copy()
    pick = np.linalg.det(R) > 0 if where is None else where & (np.linalg.det(
        np.where(where[:, None, None], R, np.eye(3))) > 0)
    if pick.any():
        U, _, Vt = np.linalg.svd(R[pick])
        R[pick] = U @ Vt
    return R
