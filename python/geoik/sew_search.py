"""psi (the SEW angle) on 7R arms that are not SRS: the search over an end joint
(geoik/families/sew_search.hpp, in geoik._sew_search; docs/seven_dof.md).

Holding q1 or q7 leaves one fixed 6R arm (joints 2..7 in joint 1's frame, or joints 1..6 up
to joint 7's origin) and moves only the pose it must reach. EndLock finds that arm and the
family that solves it (from its base or its tool; on a near-family arm, its family's nominal
arm, which the search's roots are polished from) and solves it at given held angles (the
locked-joint searches of seven_dof use it); PsiSearch is the compiled search for psi.
"""

import numpy as np

from . import _sew_search
from ._validate import ROTATION_TOL
from .families import classify
from .kinematics import Kinematics, rot_stack

TWO_PI = 2 * np.pi
SAMPLES = 128         # samples of the held angle round the circle (on the Panda, before the
#                       island search: 64 found 99.3% of generating q, 128 99.65%)
ROWS = 16             # rows of ik(R, p, psi=...) on these arms (sew_search.hpp)
NOMINAL_GAP = 1e-4    # of the arm's size: the most a near lock's nominal arm may be off
# The held arms' families geoik._sew_search is built for (bindings/sew_search.cpp says why).
SEARCH_FAMILIES = ("spherical_two_intersecting", "spherical")


def wrap(a):
    return (a + np.pi) % TWO_PI - np.pi


class EndLock:
    """A 7R arm with q[joint] held (joint 0 or 6): the fixed 6R arm of the other six and the
    map of a pose to the pose that arm must reach. ValueError where no registered 6R family
    solves that arm, from its base or its tool."""

    def __init__(self, kin7, joint):
        from .arm import Robot  # arm imports seven_dof, which imports this module
        H, P = kin7.H, kin7.P
        self.joint = joint
        if joint == 6:   # joints 1..6 up to joint 7's origin; then R(h7, theta), (R_7T, p_7T)
            kin6 = Kinematics(H[:, :6], P[:, :7])
            self.h, self.p_7T, self.R_7T = H[:, 6], P[:, 7], kin7.R_6T
        elif joint == 0:  # joints 2..7 from joint 1's origin, after R(h1, theta)
            kin6 = Kinematics(H[:, 1:], P[:, 1:], kin7.R_6T)
            self.h, self.p_01 = H[:, 0], P[:, 0]
        else:
            raise ValueError("an end lock holds joint 0 or 6")
        self.reversed = False
        found = classify(kin6)
        if found.family is None:
            kin_r = _reversed(kin6)
            found_r = classify(kin_r)
            if found_r.family is None:
                raise ValueError(f"holding q[{joint}] leaves a 6R arm no registered family "
                                 f"solves:\nfrom the base: {found}\nfrom the tool: {found_r}")
            kin6, self.reversed = kin_r, True
        # On a near-family arm (a URDF's pi/2 written 1.5708) the branches are those of the
        # family's nearest arm, robot.nominal: continuous in theta, where the refined ones can
        # fail; solve(exact=True) refines them on the arm, sew_search polishes on the 7R.
        self.exact_robot = Robot(kin6)
        self.near = not self.exact_robot.exact
        self.robot = Robot(self.exact_robot.nominal) if self.near else self.exact_robot
        if not self.robot.exact:
            raise ValueError(f"holding q[{joint}] leaves a 6R arm whose nominal arm is not "
                             f"solved exactly: {self.robot.classification}")
        if self.near:
            # Newton polishes from the nominal arm's roots only where they are near the arm's
            # (the xArm 7: 2e-6 m; not the Gen3, whose nominal arm is 1 to 2 cm off)
            q = np.random.default_rng(0).uniform(-np.pi, np.pi, (32, 6))
            gap = np.abs(self.robot.fk(q)[1] - self.exact_robot.fk(q)[1]).max()
            if gap > NOMINAL_GAP * self.exact_robot.size:
                raise ValueError(f"holding q[{joint}] leaves a 6R arm {gap:.2g} m from the "
                                 "nominal arm of its family: too far to polish from")
        self.M = self.robot.family.max_solutions

    def solve(self, R, p, theta, exact=False):
        """Every branch at the held angles theta (K,) for poses R (K, 3, 3), p (K, 3):
        (Q (K, M, 7), ok (K, M)), ok where the row reaches the pose. On a near lock, the
        nominal arm's rows, or with exact=True those refined on the arm (ok: converged)."""
        A = rot_stack(self.h, theta)
        if self.joint == 6:   # R_06 = R (A R_7T)^T, p_06 = p - R_06 A p_7T
            R6 = R @ np.swapaxes(A @ self.R_7T, -1, -2)
            p6 = p - np.einsum("kij,kj->ki", R6, A @ self.p_7T)
        else:                 # R_1T = A^T R, p_1T = A^T (p - p_01)
            At = np.swapaxes(A, -1, -2)
            R6, p6 = At @ R, np.einsum("kij,kj->ki", At, p - self.p_01)
        if self.reversed:     # the base's pose in the tool frame
            R6 = np.swapaxes(R6, -1, -2)
            p6 = -np.einsum("kij,kj->ki", R6, p6)
        R6, p6 = np.ascontiguousarray(R6), np.ascontiguousarray(p6)
        q6, ls = self.robot.ik(R6, p6)
        if exact and self.near:
            K, M = ls.shape
            start = np.where(np.isnan(q6), 0.0, q6).reshape(-1, 6)
            q6, conv = self.exact_robot._refine(np.repeat(R6, M, 0), np.repeat(p6, M, 0), start)
            q6, ls = q6.reshape(K, M, 6), ls | ~conv.reshape(K, M)
        if self.reversed:
            q6 = q6[..., ::-1]
        Q = np.insert(q6, self.joint, 0.0, axis=-1)
        Q[..., self.joint] = wrap(theta)[:, None]
        return Q, ~ls & ~np.isnan(q6[..., 0])


def _reversed(kin6):
    from .seven_dof import reversed_kinematics
    return reversed_kinematics(kin6)


class PsiSearch:
    """ik(R, p, psi) of one arm, end lock and SEW choice, compiled: solve(R (n, 3, 3),
    p (n, 3), psi (n,)) -> (Q (n, ROWS, 7), is_ls (n, ROWS)); sew_angle(q (n, 7)) -> (n,)."""

    def __init__(self, lock, kin7, kind, r, t):
        k6 = lock.robot.kin
        p = lock.p_7T if lock.joint == 6 else lock.p_01
        R_7T = lock.R_7T if lock.joint == 6 else np.eye(3)
        self._search = _sew_search.sew_search(
            lock.robot.family.name, k6.H, k6.P, k6.R_6T, lock.joint, lock.reversed, lock.h, p,
            R_7T, kin7.H, kin7.P, kin7.R_6T, kind, r, t, lock.near, SAMPLES)

    def solve(self, R, p, psi, threads=1):
        return self._search.ik(R, p, psi, threads)

    def sew_angle(self, q):
        return self._search.sew_angle(np.ascontiguousarray(q, dtype=float))

    def family(self, R, p, theta, limits):
        """ik_all's rows of one pose R (3, 3), p (3,) with the held joint at theta (K,):
        (q (L, 7), is_ls (L,), branch (L,), theta (L,)), exact rows within the limits; None
        unless R and p are float64 arrays of a pose (rotation within ROTATION_TOL)."""
        return self._search.family(R, p, theta, limits, ROTATION_TOL)

    def closest_one(self, pose, seed, limits):
        """ik_closest of one pose in one step (l2, unit weights): IKChoice7's first five
        fields, or None unless pose is a float64 (R, p) or (T,) within ROTATION_TOL and seed
        a finite float64 (7,) array, or where no exact solution fits the limits."""
        return self._search.closest_one(pose, seed, limits, ROTATION_TOL)

    def closest(self, R, p, seeds, limits, weights, metric):
        """ik_closest over the held joint (sew_search.hpp's closest; exact held arms):
        (q (n, 7), branch (n,), distance (n,), held angle (n,)); distance inf where no exact
        solution fits the limits."""
        c = np.ascontiguousarray
        return self._search.closest(c(R), c(p), c(seeds), c(limits), c(weights), metric)
