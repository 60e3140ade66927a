"""The IK-Geo subproblems 1-6, each with its least-squares answer and an is_ls flag.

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


def sp5(p0, p1, p2, p3, k1, k2, k3):
    """Subproblem 5, three circles: (theta1, theta2, theta3) with
    p0 + R(k1, theta1) p1 = R(k2, theta2) (p2 + R(k3, theta3) p3).

    Least squares: minimises ||p0 + R1 p1 - R2 (p2 + R3 p3)||. Returns (theta1, theta2,
    theta3, is_ls), arrays of 0, 2 or 4 exact solutions or 1 least-squares one, sorted by
    theta1; is_ls has one flag per solution. ValueError if the problem is ill-posed (a
    continuum of solutions or none, e.g. p1 on k1, p3 on k3, k2 parallel to k1 and k3).
    """
    args = [_vec(x, n) for x, n in ((p0, "p0"), (p1, "p1"), (p2, "p2"), (p3, "p3"))]
    args += [v.unit(_vec(x, n), n) for x, n in ((k1, "k1"), (k2, "k2"), (k3, "k3"))]
    out = _core.sp5(*args)
    if len(out[0]) == 0:
        raise ValueError("sp5 is ill-posed for these inputs: an angle has no effect (p1 on "
                         "k1, p3 on k3) or an equation loses its angles (k2 parallel to k1 "
                         "and k3, p0 = p2 = 0); see cpp/include/geoik/sp5.hpp")
    return out


def _columns(x, name):
    return v.fixed(x, name, (3, 4))


def sp6(H, K, P, d1, d2):
    """Subproblem 6, four circles: (theta1, theta2) with
    h1^T R(k1, theta1) p1 + h2^T R(k2, theta2) p2 = d1 and
    h3^T R(k3, theta1) p3 + h4^T R(k4, theta2) p4 = d2,
    where h_i, k_i, p_i are the columns of the (3, 4) arrays H, K, P.

    Least squares: minimises the sum of the two equations' squared residuals. Returns
    (theta1, theta2, is_ls), arrays of 0, 2 or 4 exact solutions or 1 least-squares one,
    sorted by theta1; is_ls has one flag per solution. ValueError if the problem is
    ill-posed (an equation without angles, an angle in neither equation, the equations
    proportional: a continuum of solutions or none).
    """
    H, K, P = _columns(H, "H"), _columns(K, "K"), _columns(P, "P")
    for i in range(4):
        v.unit(K[:, i], f"K[:, {i}]")
    out = _core.sp6(H, K, P, v.scalar(d1, "d1"), v.scalar(d2, "d2"))
    if len(out[0]) == 0:
        raise ValueError("sp6 is ill-posed for these inputs: an equation has no angle in it, "
                         "an angle is in neither equation, or the two equations are "
                         "proportional; see cpp/include/geoik/sp6.hpp")
    return out
