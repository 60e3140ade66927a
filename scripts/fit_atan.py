"""Coefficients of the polynomial P with atan(u) ~ u P(u^2) for |u| <= tan(pi/8), used by
cpp/include/geoik/atan2.hpp. Chebyshev economisation of the Taylor series, in exact rational
arithmetic (so no digits are lost converting between bases), then rounded to double.

Run: python3 scripts/fit_atan.py 1e-18 (double: 13 terms); 5e-9 (float: 6 terms).
"""

import sys
from fractions import Fraction
from math import comb

Z_MAX = Fraction(1716, 10000)  # > tan(pi/8)^2 = 3 - 2 sqrt(2) = 0.171573
TAYLOR = 40                    # terms of sum (-1)^k z^k / (2k + 1): truncation < 1e-31


def chebyshev_exact(n):
    """Coefficients of T_n in the monomial basis (exact integers)."""
    T = [[1], [0, 1]]
    for k in range(2, n + 1):
        nxt = [0] + [2 * c for c in T[k - 1]]
        prev = T[k - 2] + [0] * (len(nxt) - len(T[k - 2]))
        T.append([x - y for x, y in zip(nxt, prev)])
    return T[n]


def main(bound=1e-18):
    # Taylor in z, then in s with z = Z_MAX (s + 1) / 2, s in [-1, 1].
    a = [Fraction((-1) ** k, 2 * k + 1) for k in range(TAYLOR)]
    half = Z_MAX / 2
    s_poly = [Fraction(0)] * TAYLOR
    for k, c in enumerate(a):  # c (half (s + 1))^k
        for j in range(k + 1):
            s_poly[j] += c * half ** k * comb(k, j)
    # Economise: drop the top term c s^n by subtracting c 2^(1-n) T_n(s) (|T_n| <= 1).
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
    # Back to z: s = 2 z / Z_MAX - 1.
    z_poly = [Fraction(0)] * len(s_poly)
    for k, c in enumerate(s_poly):
        for j in range(k + 1):
            z_poly[j] += c * comb(k, j) * (2 / Z_MAX) ** j * (-1) ** (k - j)
    print(f"// {len(z_poly)} terms, economisation error <= {float(error):.2e}")
    for c in z_poly:
        print(f"{float(c):.17g},")


if __name__ == "__main__":
    main(*(float(x) for x in sys.argv[1:]))
