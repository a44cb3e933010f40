"""The γ search of the H∞ synthesis: feasibility test, estimate of γ*, windowed bisection.

:func:`auvlib.control.synthesis.hinf_gamma_opt` is the public entry.  The search is the
geometric bisection on the checked central controller that the study has always used;
what this module adds is where it spends its tests.  Far from γ* the test's outcome is
known (feasible above, infeasible below), so only the bisection points near an estimate
of γ* are tested.  The estimate comes from the central controller's largest pole, which
runs off to −∞ as γ ↓ γ* (:meth:`GammaTest.inverse_pole`), at a fifth of a test's cost.
The bisection's path, and so its result, is unchanged bit for bit
(``tests/test_gamma_search.py`` compares the two on the paper's, the textbook's and the
sweep's problems).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import control as ct
import numpy as np
import slycot

from .norms import hinf_norm_below


def plant_arrays(P: ct.StateSpace):
    A, B, C, D = (np.asarray(M, float) for M in (P.A, P.B, P.C, P.D))
    return P.nstates, B.shape[1], C.shape[0], A, B, C, D


class Realisation(NamedTuple):
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray


def closed_loop_arrays(A, B, C, D, Ak, Bk, Ck, Dk):
    B1, B2, C1, C2 = B[:, :-1], B[:, -1:], C[:-1], C[-1:]
    D11, D12, D21 = D[:-1, :-1], D[:-1, -1:], D[-1:, :-1]
    Acl = np.block([[A + B2 @ Dk @ C2, B2 @ Ck], [Bk @ C2, Ak]])
    Bcl = np.vstack([B1 + B2 @ Dk @ D21, Bk @ D21])
    Ccl = np.hstack([C1 + D12 @ Dk @ C2, D12 @ Ck])
    return Realisation(Acl, Bcl, Ccl, D11 + D12 @ Dk @ D21)


class GammaTest:
    """The test of :func:`~auvlib.control.synthesis.hinf_controller` on one plant, arrays extracted once.

    Calling it with γ gives the same answer as ``synthesis.hinf_controller(P, γ)`` succeeding, from the
    same arithmetic (SLICOT's arrays go straight into the closed loop instead of through a
    ``StateSpace``).  ``tested`` records every γ actually tested and its outcome.
    """

    def __init__(self, P):
        self.P = P
        self.n, self.m, self.p, self.A, self.B, self.C, self.D = plant_arrays(P)
        self.direct = self.D[-1, -1] != 0.0  # D22 ≠ 0: the closed loop through python-control's lft
        self.tested: dict[float, bool] = {}

    def controller(self, g):
        """SLICOT's central controller arrays for γ = g, or None where ``sb10fd`` finds none."""
        try:
            return slycot.sb10fd(self.n, self.m, self.p, 1, 1, float(g), self.A, self.B, self.C, self.D)[:4]
        except (slycot.exceptions.SlycotError, ValueError, ArithmeticError):
            return None

    def __call__(self, g) -> bool:
        K = self.controller(g)
        ok = K is not None and bool(np.all(np.isfinite(K[0])))
        if ok:
            K = [np.atleast_2d(np.asarray(M, float)) for M in K]
            if self.direct:
                cl = self.P.lft(ct.ss(*K), 1, 1)
            else:
                cl = closed_loop_arrays(self.A, self.B, self.C, self.D, *K)
            ok = hinf_norm_below(cl, g)
        self.tested[g] = ok
        return ok

    def inverse_pole(self, g):
        """1/λ for the central controller's largest pole λ at γ = g, if it is real; else None.

        As γ decreases to γ* that pole runs off to −∞ and comes back from +∞ below it (the
        controller's descriptor matrix is singular at γ*), so 1/λ is a smooth function of γ
        with a simple zero at γ*: negative above, positive below.
        """
        K = self.controller(g)
        if K is None or np.asarray(K[0]).size == 0 or not np.all(np.isfinite(K[0])):
            return None
        lam = np.linalg.eigvals(np.atleast_2d(K[0]))
        big = lam[np.argmax(np.abs(lam))]
        if abs(big.imag) > 1e-9 * abs(big):
            return None
        return 1.0 / float(big.real)


def estimate_gamma_star(test, lo, hi, xtol: float = 1e-7, max_iter: int = 60, max_step: float = 0.1):
    """γ* as the zero of 1/λ (:meth:`GammaTest.inverse_pole`) in (lo, hi), or None.

    Each evaluation is a bare ``sb10fd`` (no closed-loop check, a fifth of a feasibility
    test).  Secant steps down from ``hi``, none longer than ``max_step`` (relative), until
    1/λ changes sign, then the Illinois variant of regula falsi on the bracket.  Short steps
    because far below γ* SLICOT still returns controllers whose largest pole may again be
    negative or cross infinity: the first sign change met walking down is the one at γ*.
    A γ where SLICOT gives no controller, or a complex largest pole, counts as below γ*
    (the lower end moves up to it); if the two ends meet there, that end is γ* (the plant's
    Riccati solutions, not the controller's pole, set γ* then).  None when nothing is found.
    """
    a, fa = hi, test.inverse_pole(hi)
    if fa is None or not fa < 0.0:
        return None
    floor, prev = lo, None
    b = fb = None
    for _ in range(max_iter):  # find a point below γ* with 1/λ > 0
        g = a * (1.0 - 0.01)
        if prev is not None and prev[1] != fa:
            g = a - fa * (a - prev[0]) / (fa - prev[1])
        g = max(g, a * (1.0 - max_step))
        if not floor < g < a:
            g = 0.5 * (floor + a)
        fg = test.inverse_pole(g)
        if fg is None:
            floor = g
        elif fg < 0.0:
            prev, a, fa = (a, fa), g, fg
        else:
            b, fb = g, fg
            break
        if a - floor < xtol * a:
            return a if floor > lo else None
    if b is None:
        return None
    side = 0
    for _ in range(max_iter):  # Illinois on [b, a], fb > 0 > fa
        if a - b < xtol * a:
            break
        g = a - fa * (a - b) / (fa - fb)
        if not b < g < a:
            g = 0.5 * (a + b)
        fg = test.inverse_pole(g)
        if fg is None or fg > 0.0:
            b, fb = g, (fb if fg is None else fg)
            if side == 1:
                fa *= 0.5
            side = 1
        else:
            a, fa = g, fg
            if side == -1:
                fb *= 0.5
            side = -1
        if fg == 0.0:
            return g
    return 0.5 * (a + b)


def _estimate_from(test, start: float, gamma_max: float):
    """γ* by :func:`estimate_gamma_star` from the first of start, 4·start, … that the test finds feasible.

    The start must be tested: below γ* SLICOT may still return a controller whose largest
    pole is negative, and a walk down from there finds a false zero.
    """
    g = float(start)
    while not test(g):
        g *= 4.0
        if g > gamma_max:
            return None
    return estimate_gamma_star(test, 0.0, g)


def _bisection(feasible, rtol: float, gamma_max: float):
    """The geometric bisection itself: its final bracket (lo, hi), or None if nothing is feasible."""
    hi = 1.0
    while not feasible(hi):
        hi *= 4.0
        if hi > gamma_max:
            return None
    lo = hi / 4.0
    while feasible(lo):
        hi, lo = lo, lo / 4.0
        if lo < 1e-12:
            return 0.0, hi
    while hi / lo - 1.0 > rtol:
        mid = math.sqrt(lo * hi)
        if feasible(mid):
            hi = mid
        else:
            lo = mid
    return lo, hi


def bisect_gamma(P, rtol: float, gamma_max: float, half_width: float | None, start: float = 1.0):
    """The bisection of :func:`~auvlib.control.synthesis.hinf_gamma_opt`; None if no γ ≤ ``gamma_max`` is feasible.

    With ``half_width``, γ* is first estimated (:func:`estimate_gamma_star`, from ``start``
    up: a neighbouring design's γ_opt saves steps), and bisection points farther than
    ``half_width`` (relative) from the estimate take the outcome the test gives away from γ*
    without being tested, the bracketing steps included.  If either end of the final
    bracket was not tested (the estimate was wrong), the bisection is run again without the
    window.
    """
    test = GammaTest(P)
    est = _estimate_from(test, start, gamma_max) if half_width else None
    if est is None:
        found = _bisection(test, rtol, gamma_max)
        return None if found is None else found[1]
    lo_w, hi_w = est * (1.0 - half_width), est * (1.0 + half_width)

    def feasible(g):
        return g > hi_w if not lo_w <= g <= hi_w else test(g)

    found = _bisection(feasible, rtol, gamma_max)
    if found is None or found[1] not in test.tested or not (found[0] == 0.0 or found[0] in test.tested):
        return bisect_gamma(P, rtol, gamma_max, None)
    return found[1]
