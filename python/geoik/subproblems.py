"""The IK-Geo subproblems 1-4, each with its least-squares answer and an is_ls flag.

Every function follows its C++ twin in cpp/include/geoik/spN.hpp, where the problem, the
fallback, the root order and the ill-posed cases are documented.
"""

from . import _core
from . import _validate as v


def _vec(x, name):
    return v.fixed(x, name, (3,))


def sp1(p1, p2, k):
    """Subproblem 1, circle and point: theta with R(k, theta) p1 = p2.

    Least squares: minimises ||R(k, theta) p1 - p2||. Returns (theta: float, is_ls: bool).
    """
    return _core.sp1(_vec(p1, "p1"), _vec(p2, "p2"), v.unit(_vec(k, "k"), "k"))


def sp2(p1, p2, k1, k2):
    """Subproblem 2, two circles: (theta1, theta2) with R(k1, theta1) p1 = R(k2, theta2) p2.

    Least squares on unit-scaled p1, p2. Returns (theta1, theta2, is_ls); theta1, theta2 are
    arrays of 2 paired roots (exact) or 1 (least squares).
    """
    return _core.sp2(_vec(p1, "p1"), _vec(p2, "p2"), v.unit(_vec(k1, "k1"), "k1"),
                     v.unit(_vec(k2, "k2"), "k2"))


def sp3(p1, p2, k, d):
    """Subproblem 3, circle and sphere: theta with ||R(k, theta) p1 - p2|| = d, d >= 0.

    Least squares: minimises | ||R(k, theta) p1 - p2|| - d |. Returns (theta, is_ls), theta an
    array of 2 roots (exact) or 1 (least squares).
    """
    d = v.scalar(d, "d")
    if d < 0:
        raise ValueError(f"`d` is a distance and must be >= 0, got {d}")
    return _core.sp3(_vec(p1, "p1"), _vec(p2, "p2"), v.unit(_vec(k, "k"), "k"), d)


def sp4(h, p, k, d):
    """Subproblem 4, circle and plane: theta with h^T R(k, theta) p = d.

    Least squares: minimises |h^T R(k, theta) p - d|. Returns (theta, is_ls), theta an array
    of 2 roots (exact) or 1 (least squares).
    """
    return _core.sp4(_vec(h, "h"), _vec(p, "p"), v.unit(_vec(k, "k"), "k"), v.scalar(d, "d"))
