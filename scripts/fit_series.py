"""Coefficients of the polynomials behind geoik's vectorised elementary functions, by
Chebyshev economisation of their Taylor series in exact rational arithmetic (so no digits are
lost converting between bases), then rounded to the target type:

  atan   atan(u) ~ u P(z), z = u^2 <= tan(pi/8)^2          cpp/include/geoik/atan2.hpp
  sin    sin(r) ~ r P(z), z = r^2 <= (pi/4)^2              cpp/include/geoik/sincos.hpp
  cos    cos(r) ~ P(z), z = r^2 <= (pi/4)^2                cpp/include/geoik/sincos.hpp
  pio2   pi/2 split into three parts for Cody-Waite reduction (no bound argument)

Run: python3 scripts/fit_series.py atan 1e-18 (double: 13 terms), atan 5e-9 (float: 6);
sin 1e-18 and cos 1e-18 (double), sin 5e-9 and cos 5e-9 (float); pio2.
"""

import sys
from fractions import Fraction
from math import comb, factorial

import numpy as np

# pi to 60 digits: enough for three-part splits of pi/2 in double.
PI = Fraction("3.14159265358979323846264338327950288419716939937510582097494459")
TERMS = 40  # Taylor terms: truncation below 1e-31 on each range


def chebyshev_exact(n):
    """Coefficients of T_n in the monomial basis (exact integers)."""
    T = [[1], [0, 1]]
    for k in range(2, n + 1):
        nxt = [0] + [2 * c for c in T[k - 1]]
        prev = T[k - 2] + [0] * (len(nxt) - len(T[k - 2]))
        T.append([x - y for x, y in zip(nxt, prev)])
    return T[n]


def economise(taylor, z_max, bound):
    """The polynomial in z in [0, z_max] within bound of the series taylor (coefficients of
    z^k), with as few terms as economisation allows; returns (coefficients, error bound)."""
    # In s with z = z_max (s + 1) / 2, s in [-1, 1].
    half = z_max / 2
    s_poly = [Fraction(0)] * len(taylor)
    for k, c in enumerate(taylor):  # c (half (s + 1))^k
        for j in range(k + 1):
            s_poly[j] += c * half ** k * comb(k, j)
    # Drop the top term c s^n by subtracting c 2^(1-n) T_n(s) (|T_n| <= 1).
    error = Fraction(0)
    while True:
        n = len(s_poly) - 1
        c = s_poly[n]
        step = abs(c) / 2 ** (n - 1)
        if error + step > Fraction(bound):
            break
        error += step
        for j, t in enumerate(chebyshev_exact(n)):
            s_poly[j] -= c * Fraction(t, 2 ** (n - 1))
        s_poly.pop()
    # Back to z: s = 2 z / z_max - 1.
    z_poly = [Fraction(0)] * len(s_poly)
    for k, c in enumerate(s_poly):
        for j in range(k + 1):
            z_poly[j] += c * comb(k, j) * (2 / z_max) ** j * (-1) ** (k - j)
    return z_poly, error


SERIES = {
    # atan(u) / u = sum (-1)^k z^k / (2k + 1), on z <= 0.1716 > tan(pi/8)^2 = 3 - 2 sqrt(2).
    "atan": (lambda k: Fraction((-1) ** k, 2 * k + 1), Fraction(1716, 10000)),
    # sin(r) / r = sum (-1)^k z^k / (2k + 1)!, cos(r) = sum (-1)^k z^k / (2k)!, on
    # z <= 0.6169 > (pi/4)^2 = 0.61685.
    "sin": (lambda k: Fraction((-1) ** k, factorial(2 * k + 1)), Fraction(6169, 10000)),
    "cos": (lambda k: Fraction((-1) ** k, factorial(2 * k)), Fraction(6169, 10000)),
}


def split_pio2():
    """pi/2 = c1 + c2 + c3 per type: c1 and c2 with few enough significant bits that k c1
    and k c2 are exact for |k| < 2^21 (double) or 2^10 (float), c3 the rounded rest."""
    for name, dtype, bits, digits in (("double", np.float64, 32, 17), ("float", np.float32, 14, 9)):
        rest, parts = PI / 2, []
        for _ in range(2):
            _, e = np.frexp(float(rest))
            scale = Fraction(2) ** (bits - int(e))
            part = Fraction(round(rest * scale)) / scale
            parts.append(part)
            rest -= part
        parts.append(Fraction(float(dtype(rest))))
        print(f"// {name}: pi/2 - c1 - c2 - c3 = {float(rest - parts[2]):.2e}")
        print(", ".join(f"{float(dtype(float(p))):.{digits}g}" for p in parts))


def main(name, bound=None):
    if name == "pio2":
        return split_pio2()
    term, z_max = SERIES[name]
    poly, error = economise([term(k) for k in range(TERMS)], z_max, Fraction(float(bound)))
    print(f"// {name}: {len(poly)} terms, economisation error <= {float(error):.2e}")
    for c in poly:
        print(f"{float(c):.17g},")


if __name__ == "__main__":
    main(*sys.argv[1:])
