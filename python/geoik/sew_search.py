"""psi (the SEW angle) on 7R arms with no closed form for it: a 1-D search over an end joint
(docs/seven_dof.md).

Holding q1 or q7 leaves one fixed 6R arm (joints 2..7 in joint 1's frame, or joints 1..6 up
to joint 7's origin) and moves only the pose it must reach, so one stack solve of that arm
gives every solution at every sample of the held angle theta. Along each solution the SEW
angle is a function psi(theta), and the solutions for a target psi are the roots of
e(theta) = wrap(psi(theta) - psi_target):
1. theta sampled at SAMPLES points round the circle, every branch of the 6R arm at each; a
   track is one branch from sample to sample (continuous in theta but where two branches
   meet at a fold and leave the arm's reach; a wrist-flip pair can swap, but shares e);
2. a sign change of e along a track (not the jump where e wraps through pi) brackets a root;
   a local minimum of |e|, which two roots between two samples leave, is searched by golden
   sections for a dip through zero (two brackets) or a touch (a double root, kept);
3. a track that ends between samples is bisected to its end and resampled there, graded
   towards the fold, and scanned as in 2;
4. each bracket refined by the Illinois method on theta to |e| <= PSI_TOL;
5. solutions within SAME_TOL rad merged, sorted by theta.
Every step runs on all poses of a stack at once, each pose's numbers its own.
"""

import numpy as np

from .families import classify
from .kinematics import Kinematics, rot_stack
from .sew import sew_angle

TWO_PI = 2 * np.pi
SAMPLES = 128         # samples of the held angle round the circle (64 missed 0.6% of
#                       generating q on the Panda, 128 0.3%, at the same cost: the refinements
#                       dominate)
ROWS = 16             # rows of ik(R, p, psi=...) on these arms
DIP = 0.5             # rad: local minima of |e| below this are searched for a dip
GOLDEN_STEPS = 32     # golden sections for a dip: the interval to 0.618^32 = 2e-7 of itself
ILLINOIS_STEPS = 60
END_STEPS = 44        # bisections for where a track ends: to 2^-44 of a sample step
END_SAMPLES = 16      # the track's resampling up to its end
PSI_TOL = 1e-12       # rad: |e| of a root (next to a fold e moves as the root of theta's
#                       distance to it, so the last ulp of theta can move it by 1e-13)
ITER_TOL = 1e-15      # rad: the Illinois iteration's target
SAME_TOL = 1e-7       # rad: two roots this close are one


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
        self.robot = Robot(kin6)
        if not self.robot.exact:
            # A near-family arm's branches come from refinement, which can fail where the
            # tracks need them; the search waits for the nominal-then-polish form.
            raise ValueError(f"holding q[{joint}] leaves a 6R arm only near a family: "
                             f"{self.robot.classification}")
        self.M = self.robot.family.max_solutions

    def solve(self, R, p, theta):
        """Every branch at the held angles theta (K,) for poses R (K, 3, 3), p (K, 3):
        (Q (K, M, 7), ok (K, M)), ok where the row reaches the pose (exact)."""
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
        if self.reversed:
            q6 = q6[..., ::-1]
        Q = np.insert(q6, self.joint, 0.0, axis=-1)
        Q[..., self.joint] = wrap(theta)[:, None]
        return Q, ~ls & ~np.isnan(q6[..., 0])


def _reversed(kin6):
    from .seven_dof import reversed_kinematics
    return reversed_kinematics(kin6)


def _gap(a, b):
    """max |wrap(a - b)| over the last axis."""
    return np.abs(wrap(a - b)).max(-1)


class PsiSearch:
    """ik(R, p, psi) of one end lock and SEW definition: solve(R (n, 3, 3), p (n, 3),
    psi (n,)) -> (Q (n, ROWS, 7), is_ls (n, ROWS))."""

    def __init__(self, lock, points, kind, r, t):
        self.lock, self.points, self.kind, self.r, self.t = lock, points, kind, r, t

    def _e(self, q, R, p, target):
        return wrap(sew_angle(self.points, q, R, p, self.kind, self.r, self.t) - target)

    def _follow(self, R, p, target, theta, branch):
        """Branch `branch` (K,) at theta (K,) for poses R, p (K, ...), and its e: NaN where
        the row does not reach the pose."""
        Q, ok = self.lock.solve(R, p, theta)
        k = np.arange(len(theta))
        q = Q[k, branch]
        on = ok[k, branch]
        e = np.full(len(theta), np.nan)
        if on.any():
            e[on] = self._e(q[on], R[on], p[on], target[on])
        return q, e

    def solve(self, R, p, psi):
        n = len(R)
        N, M = SAMPLES, self.lock.M
        h = TWO_PI / N
        grid = -np.pi + h * np.arange(N + 1)   # sample N is sample 0 a turn on
        idx = np.repeat(np.arange(n), N)
        Q, ok = self.lock.solve(R[idx], p[idx], np.tile(grid[:N], n))     # (n N, M, 7)
        e = np.full(ok.shape, np.nan)
        rows = np.nonzero(ok)
        at = idx[rows[0]]
        e[rows] = self._e(Q[rows], R[at], p[at], psi[at])
        # A track is one branch of the 6R family along theta, (pose, branch) -> N + 1
        # samples: the branches are continuous in theta but where two meet (a fold, beyond
        # which both leave the arm's reach; a wrist-flip pair can swap, but shares e).
        Q = np.moveaxis(Q.reshape(n, N, M, 7), 2, 1).reshape(n * M, N, 7)
        e = np.moveaxis(e.reshape(n, N, M), 2, 1).reshape(n * M, N)
        Q, e = np.concatenate([Q, Q[:, :1]], 1), np.concatenate([e, e[:, :1]], 1)
        pose, branch = np.repeat(np.arange(n), M), np.tile(np.arange(M), n)
        th = np.broadcast_to(grid, e.shape)
        brackets, dips, (ends_fwd, ends_bwd) = self._scan(pose, branch, th, Q, e)
        # A track that ends between samples is followed to its end and scanned again there.
        for (k, j), step in ((ends_fwd, h), (ends_bwd, -h)):
            if len(k):
                more_brackets, more_dips, _ = self._scan(
                    *self._end(R, p, psi, pose[k], branch[k], th[k, j], step, Q[k, j], e[k, j]))
                brackets += more_brackets
                dips += more_dips
        found, more = self._dips(R, p, psi, *(np.concatenate(x) for x in zip(*dips)))
        brackets.append(more)
        roots = [found, self._illinois(R, p, psi, *(np.concatenate(x) for x in zip(*brackets)))]
        return self._rows(n, *(np.concatenate(x) for x in zip(*roots)))

    @staticmethod
    def _scan(pose, branch, th, q, e):
        """Brackets, dip searches and track ends of tracks th (K, J) increasing, q (K, J, 7),
        e (K, J) (NaN where the branch does not reach the pose)."""
        step = np.isfinite(e[:, :-1]) & np.isfinite(e[:, 1:])
        e0, e1 = e[:, :-1], e[:, 1:]
        k, j = np.nonzero(step & (e0 * e1 <= 0) & (np.abs(e0 - e1) < np.pi))
        brackets = [(pose[k], branch[k], th[k, j], th[k, j + 1], q[k, j], q[k, j + 1],
                     e[k, j], e[k, j + 1])]
        # Two roots between samples leave a local minimum of |e| along the track and no
        # sign change: each such minimum is searched on the sides the track covers.
        no = np.zeros((len(e), 1), dtype=bool)
        nxt, prv = np.hstack([step, no]), np.hstack([no, step])
        e_n, e_p = np.roll(e, -1, 1), np.roll(e, 1, 1)
        with np.errstate(invalid="ignore"):
            near = np.isfinite(e) & (np.abs(e) < DIP) & (nxt | prv) & \
                (~nxt | ((e * e_n > 0) & (np.abs(e) <= np.abs(e_n)))) & \
                (~prv | ((e * e_p > 0) & (np.abs(e) <= np.abs(e_p))))
        k, j = np.nonzero(near)
        pv, nx = prv[k, j], nxt[k, j]
        jp, jn = np.where(pv, j - 1, j), np.where(nx, j + 1, j)
        dips = [(pose[k], branch[k], th[k, jp], th[k, j], th[k, jn], q[k, jp], q[k, j], q[k, jn],
                 e[k, jp], e[k, jn])]
        last = e.shape[1] - 1
        ends_fwd = np.nonzero(np.isfinite(e) & ~nxt & (np.arange(e.shape[1]) < last))
        ends_bwd = np.nonzero(np.isfinite(e) & ~prv & (np.arange(e.shape[1]) > 0))
        return brackets, dips, (ends_fwd, ends_bwd)

    def _dips(self, R, p, psi, pose, branch, a, m, b, qa, qm, qb, ea, eb):
        """Golden sections for the least s e over [a, b] (s the sign of e at m, a <= m <= b),
        the solution followed through the knots' rows (qa, qm, qb). Returns the touches
        (roots: pose, theta, q, e) and the brackets of dips through zero."""
        g = (np.sqrt(5) - 1) / 2
        s = np.sign(np.where(np.abs(ea) < np.abs(eb), ea, eb))

        def at(x):
            q, e = self._follow(R[pose], p[pose], psi[pose], x, branch)
            return q, s * np.where(np.isnan(e), np.inf, e)

        lo, hi = a.copy(), b.copy()
        c, d = hi - g * (hi - lo), lo + g * (hi - lo)
        (qc, fc), (qd, fd) = at(c), at(d)
        for _ in range(GOLDEN_STEPS):
            left = fc < fd                       # the least in [lo, d]: d <- c, a new c
            lo, hi = np.where(left, lo, c), np.where(left, d, hi)
            x = np.where(left, hi - g * (hi - lo), lo + g * (hi - lo))
            qx, fx = at(x)
            L = left[:, None]
            c, d, qc, qd, fc, fd = (np.where(left, x, d), np.where(left, c, x),
                                    np.where(L, qx, qd), np.where(L, qc, qx),
                                    np.where(left, fx, fd), np.where(left, fc, fx))
        use_c = fc < fd
        x, qx, fx = np.where(use_c, c, d), np.where(use_c[:, None], qc, qd), np.minimum(fc, fd)
        touch, t = np.abs(fx) <= PSI_TOL, fx < -PSI_TOL
        roots = (pose[touch], x[touch], qx[touch], s[touch] * fx[touch])
        e_x = s[t] * fx[t]
        brackets = (np.concatenate([pose[t], pose[t]]), np.concatenate([branch[t], branch[t]]),
                    np.concatenate([a[t], x[t]]), np.concatenate([x[t], b[t]]),
                    np.concatenate([qa[t], qx[t]]), np.concatenate([qx[t], qb[t]]),
                    np.concatenate([ea[t], e_x]), np.concatenate([e_x, eb[t]]))
        return roots, brackets

    def _end(self, R, p, psi, pose, branch, start, step, q0, e0):
        """Where the track from (start, q0) ends within step (bisection: the last point that
        still reaches the pose), and the track from start to there resampled for _scan
        (END_SAMPLES + 1 points, graded as (1 - u)^2 towards the end, where a fold moves
        the joints as the square root of the distance to it)."""
        lo, hi, q_lo = start.copy(), start + step, q0.copy()
        for _ in range(END_STEPS):
            mid = 0.5 * (lo + hi)
            q, e = self._follow(R[pose], p[pose], psi[pose], mid, branch)
            on = np.isfinite(e)
            lo, q_lo, hi = np.where(on, mid, lo), np.where(on[:, None], q, q_lo), np.where(on, hi, mid)
        u = 1.0 - (1.0 - np.linspace(0.0, 1.0, END_SAMPLES + 1)) ** 2
        K, J = len(pose), len(u)
        th = start[:, None] + (lo - start)[:, None] * u
        rep = np.repeat(np.arange(K), J)
        q, e = self._follow(R[pose[rep]], p[pose[rep]], psi[pose[rep]], th.ravel(), branch[rep])
        q, e = q.reshape(K, J, 7), e.reshape(K, J)
        if step < 0:
            th, q, e = th[:, ::-1], q[:, ::-1], e[:, ::-1]
        return pose, branch, np.ascontiguousarray(th), q, e

    def _illinois(self, R, p, psi, pose, branch, a, b, qa, qb, fa, fb):
        """Roots of e between a and b (fa fb <= 0) by the Illinois method, the solution
        followed between the ends' rows. Returns (pose, theta, q, e) of the converged ones."""
        ea = fa.copy()  # e at a (fa is halved by Illinois' rule)
        for _ in range(ILLINOIS_STEPS):
            live = (np.abs(ea) > ITER_TOL) & (np.abs(fb) > ITER_TOL) & (np.abs(b - a) > 1e-15)
            L = np.flatnonzero(live)
            if not len(L):
                break
            A, B, FA, FB = a[L], b[L], fa[L], fb[L]
            den = FB - FA
            with np.errstate(invalid="ignore", divide="ignore"):
                c = B - FB * (B - A) / np.where(den == 0, 1.0, den)
            inside = (c - A) * (c - B) < 0
            c = np.where(inside, c, 0.5 * (A + B))
            qc, fc = self._follow(R[pose[L]], p[pose[L]], psi[pose[L]], c, branch[L])
            swap = fc * FB < 0                   # the root between c and b: a <- b
            a[L] = np.where(swap, B, A)
            qa[L] = np.where(swap[:, None], qb[L], qa[L])
            ea[L] = np.where(swap, FB, ea[L])
            fa[L] = np.where(swap, FB, 0.5 * FA)
            b[L], qb[L], fb[L] = c, qc, fc
            lost = L[np.isnan(fc)]               # the track reached no solution: dropped
            fb[lost] = ea[lost] = np.nan
        use_b = np.abs(fb) <= np.abs(ea)
        f = np.where(use_b, fb, ea)
        good = np.abs(f) <= PSI_TOL
        q, x = np.where(use_b[:, None], qb, qa), np.where(use_b, b, a)
        return pose[good], x[good], q[good], f[good]

    def _rows(self, n, pose, theta, q, e):
        """ROWS rows a pose: its roots merged and sorted by theta, then NaN, flagged."""
        Q = np.full((n, ROWS, 7), np.nan)
        for i in range(n):
            mine = np.flatnonzero(pose == i)
            mine = mine[np.argsort(wrap(theta[mine]))]
            kept = []
            for k in mine:
                if all(_gap(q[k], q[j]) > SAME_TOL for j in kept):
                    kept.append(k)
            kept = kept[:ROWS]
            Q[i, :len(kept)] = wrap(q[kept])
        return Q, np.isnan(Q[..., 0])
