"""The solver families (the C++ registry, cpp/include/geoik/families.hpp) and the structure test
that picks one for an arm: geoik.classify(kin) says which family an arm belongs to and, for
every family, how far the arm is from it."""

from typing import NamedTuple

from . import _core

EXACT_GAP = _core.exact_gap  # rounding of the arm's own numbers (geoik::exact_gap)
NEAR_GAP = _core.near_gap    # rad, or a fraction of the arm's size (geoik::near_gap)


class Family(NamedTuple):
    """A registered family: name ("ur"), title, dof, max_solutions, bit_names (what each bit
    of a branch index chooses, lowest bit first), and measure_axes: the 0-based axes its
    wrist and elbow measures turn about (geoik::arm_measures)."""
    name: str
    title: str
    dof: int
    max_solutions: int
    bit_names: tuple
    measure_axes: tuple


class Condition(NamedTuple):
    """One structural condition of a family and the arm's gap to it: an angle (rad) between
    axes meant parallel, or a distance between axes meant to meet, over the arm's size."""
    what: str
    gap: float
    is_angle: bool


class Fit(NamedTuple):
    """How an arm fits one family: its conditions, the largest gap, and whether the arm is
    exactly in it (every gap within EXACT_GAP) or nearly (within NEAR_GAP)."""
    family: Family
    conditions: tuple
    gap: float
    exact: bool
    near: bool

    def __str__(self):
        units = lambda c: f"{c.gap:.3g} rad" if c.is_angle else f"{c.gap:.3g} of the arm's size"
        worst = max(self.conditions, key=lambda c: c.gap)
        state = "exact" if self.exact else "near" if self.near else "no"
        return f"{self.family.name}: {state} (largest gap: {worst.what}, {units(worst)})"


class Classification(NamedTuple):
    """geoik.classify's answer: the family that solves the arm (exact before near, registry
    order within each) or None, whether it applies exactly, and every family's Fit."""
    family: object
    exact: bool
    fits: tuple

    def __str__(self):
        lines = [f"family: {self.family.name if self.family else 'none'}"
                 f"{' (exact)' if self.exact else ' (near: refined on the exact model)' if self.family else ''}"]
        lines += [f"  {fit}" for fit in self.fits]
        return "\n".join(lines)


FAMILIES = tuple(Family(f["name"], f["title"], f["dof"], f["max_solutions"],
                        tuple(f["bit_names"]), tuple(f["measure_axes"])) for f in _core.families())
# What Robot solves a 6R arm with when no family fits it (geoik.general_6r_ik): no structure
# asked of the arm, so it is not in the registry and classify never names it.
GENERAL_6R = Family("general_6r", "Any revolute 6R arm: every solution (up to 16) of the "
                    "Raghavan-Roth eigenproblem, refined on the exact model", 6, 16, (), ())


def family(name):
    """The registered Family called name."""
    for f in FAMILIES + (GENERAL_6R,):
        if f.name == name:
            return f
    raise ValueError(f"unknown family {name!r}; the families are "
                     f"{', '.join(f.name for f in FAMILIES + (GENERAL_6R,))}")


def fit(kin, fam):
    """How kin fits the Family fam (Fit)."""
    conditions = tuple(Condition(*c) for c in _core.conditions(fam.name, kin.H, kin.P))
    gap = max(c.gap for c in conditions)
    return Fit(fam, conditions, gap, gap <= EXACT_GAP, gap <= NEAR_GAP)


def classify(kin):
    """The family an arm belongs to, and how far it is from every family (Classification).

    A family applies exactly when every one of its conditions holds to rounding (EXACT_GAP:
    the closed form alone), nearly when every gap is within NEAR_GAP (the nearest exactly
    structured model's closed form, carried to the exact model by pose correction and
    refined on it). Gaps are angles in rad, or lengths over the arm's size, so the test is
    the same for an arm in metres and in millimetres.

    The preference: the first family (registry order) the arm is exactly in, else the first
    it is near. A closed form beats a near path: a UR with axes 5-6 or 1-2 a millimetre to a
    centimetre apart is exactly three_parallel and near UR, and three_parallel recovered every
    generating q (1e4 random, errors 3e-15 of the size) where the near UR path missed up to
    0.17% (1e-12). Among near fits the first registered: a calibrated UR, near both UR and
    three_parallel, stays UR (99.5% of generating q against 99.1%; docs/architecture.md)."""
    fits = tuple(fit(kin, f) for f in FAMILIES if f.dof == kin.H.shape[1])
    for want in ("exact", "near"):
        for f in fits:
            if getattr(f, want):
                return Classification(f.family, want == "exact", fits)
    return Classification(None, False, fits)


__all__ = ["Classification", "Condition", "FAMILIES", "Family", "Fit", "GENERAL_6R", "classify",
           "family"]
