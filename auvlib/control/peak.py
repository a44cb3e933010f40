"""One-dimensional peak search on an interval: the refinement step of every frequency sweep.

A sweep on a grid brackets a peak (of ``|S|``, σ_max, the real μ bound) or a dip (of the
zero-exclusion scale α(ω)) between two grid points; :func:`maximise` finds it between them.
Two algorithms behind one interface:

* ``method="golden"`` — a golden-section search on arrays of independent intervals at once
  (``fun`` is evaluated elementwise on all of them in one call), for many peaks of a
  vectorised function: the sensitivity peaks of Monte Carlo samples
  (:mod:`auvlib.uncertain.peaks`) and of a sweep's designs, the zero-exclusion dips of a
  sweep's designs (:mod:`auvlib.study.sweep`, :func:`auvlib.uncertain.margins.zero_exclusion_margins`).
* ``method="brent"`` — ``scipy.optimize.minimize_scalar(method="bounded")`` (Brent's
  parabolic interpolation with golden-section steps) for the few peaks of one scalar
  function: the real μ upper bound (one SLICOT ``AB13MD`` call per point,
  :mod:`auvlib.uncertain.mu`), α(ω) of one controller (:mod:`auvlib.uncertain.margins`),
  σ_max of one system (:mod:`auvlib.control.norms`).

Why both (``benchmarks/bench_peak.py``; two runs on the study machine, 2 cores shared with
other work): the 1000 sensitivity peaks of a 500-sample Monte Carlo chunk take 0.13–0.20 s by
the vectorised golden section and 29–33 s by one Brent search per interval (150–250×:
``minimize_scalar`` is scalar, so its Python overhead is paid for every evaluation of every
interval), for the same peaks (2e-12 relative, neither method higher throughout).  On the
scalar searches the two cost about the same: for the μ peaks of the H∞ and H2 loops Brent used
68 and 91 ``AB13MD`` calls against 84 for a 40-step golden section, for their zero-exclusion
dips 143 and 123 evaluations of α against 168, and the values agree to 3e-9 relative (neither
method finds the better point throughout).  Brent stays there because the book prints what it
finds (the μ and exact margins): a change of algorithm would move those numbers beyond
round-off for no measurable gain.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.optimize as opt

from ..base.errors import ParameterError

#: Values of ``method`` in :func:`maximise`.
METHODS = ("brent", "golden")

_GOLD = (math.sqrt(5.0) - 1.0) / 2.0


def _brent(fun, lo, hi, log, xatol, normalise):
    a, b = (math.log(lo), math.log(hi)) if log else (float(lo), float(hi))

    def point(x):
        return math.exp(x) if log else x

    if not normalise:
        r = opt.minimize_scalar(lambda x: -fun(point(x)), bounds=(a, b), method="bounded", options={"xatol": xatol})
        return point(float(r.x)), -float(r.fun)

    # τ ∈ [0, 1], x = a + τ (b − a): Brent's stopping test has a floor of √eps·|x| that, in log ω,
    # would be up to 3e-7 at 1e-8 rad/s; on τ it scales with the interval
    def at(tau):
        return point(a + tau * (b - a))

    r = opt.minimize_scalar(lambda tau: -fun(at(tau)), bounds=(0.0, 1.0), method="bounded", options={"xatol": xatol})
    return at(float(r.x)), -float(r.fun)


def _golden(fun, lo, hi, log, iters, parabolic=0):
    a = np.log(lo) if log else np.array(lo, float)
    b = np.log(hi) if log else np.array(hi, float)

    def f(x):
        return fun(np.exp(x) if log else x)

    c = b - _GOLD * (b - a)
    d = a + _GOLD * (b - a)
    fc, fd = f(c), f(d)
    # the values at the bracket's ends, once an end is a point that was evaluated
    fa = np.full(np.shape(fc), -np.inf)
    fb = fa.copy()
    for _ in range(iters):
        left = fc >= fd  # maximum in [a, d]: d <- c; else in [c, b]: c <- d
        fa, fb = np.where(left, fa, fc), np.where(left, fd, fb)
        a = np.where(left, a, c)
        b = np.where(left, d, b)
        xnew = np.where(left, b - _GOLD * (b - a), a + _GOLD * (b - a))
        fnew = f(xnew)
        c, d, fc, fd = (
            np.where(left, xnew, d),
            np.where(left, c, xnew),
            np.where(left, fnew, fd),
            np.where(left, fc, fnew),
        )
    if parabolic:
        return _parabolic_finish(f, np.stack([a, c, d, b], -1), np.stack([fa, fc, fd, fb], -1), parabolic, log)
    better = fc >= fd
    x = np.where(better, c, d)
    return (np.exp(x) if log else x), np.where(better, fc, fd)


def _parabolic_finish(f, xs, fs, steps, log):
    """Safeguarded parabolic steps through the best point and its two neighbours.

    ``xs`` (..., 4) are the bracket ends and the two interior points of the golden section
    in increasing order, ``fs`` their values (−∞ where an end was never evaluated). Each step
    evaluates the vertex of the parabola through the best point and its neighbours when
    it lies strictly between them (a smooth peak), and the answer is the best point
    evaluated: never worse than the golden section's.
    """
    for _ in range(steps):
        j = np.clip(np.argmax(fs, axis=-1), 1, xs.shape[-1] - 2)[..., None]
        x1, x2, x3 = (np.take_along_axis(xs, j + k, -1)[..., 0] for k in (-1, 0, 1))
        f1, f2, f3 = (np.take_along_axis(fs, j + k, -1)[..., 0] for k in (-1, 0, 1))
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            p, q = (x2 - x1) * (f2 - f3), (x2 - x3) * (f2 - f1)
            xv = x2 - 0.5 * ((x2 - x1) * p - (x2 - x3) * q) / (p - q)
        ok = np.isfinite(xv) & np.isfinite(f1) & np.isfinite(f3) & (xv > x1) & (xv < x3) & (xv != x2)
        xv = np.where(ok, xv, x2)
        fv = np.where(ok, f(xv), -np.inf)
        xs = np.concatenate([xs, xv[..., None]], -1)
        fs = np.concatenate([fs, fv[..., None]], -1)
        order = np.argsort(xs, axis=-1, kind="stable")
        xs, fs = np.take_along_axis(xs, order, -1), np.take_along_axis(fs, order, -1)
    k = np.argmax(fs, axis=-1)[..., None]
    x, fx = np.take_along_axis(xs, k, -1)[..., 0], np.take_along_axis(fs, k, -1)[..., 0]
    return (np.exp(x) if log else x), fx


def maximise(
    fun,
    lo,
    hi,
    *,
    method: str = "brent",
    log: bool | None = None,
    xatol: float = 1e-12,
    normalise: bool = True,
    iters: int = 32,
    parabolic: int = 0,
):
    """Maximise ``fun`` on ``[lo, hi]``; a minimum is the maximum of ``−fun``.

    Parameters
    ----------
    fun : callable
        ``fun(x) -> float`` for ``"brent"``; for ``"golden"``, ``fun(x) -> array`` evaluated
        elementwise on an array of points, one per interval (shape of ``lo``).
    lo, hi : float or array_like
        Interval ends: floats for ``"brent"``, arrays (any shape, one interval per element)
        for ``"golden"``.
    method : {"brent", "golden"}
        Algorithm (see the module notes for which serves where).
    log : bool, optional
        Search in log x (for frequencies: the peaks of a Bode plot are symmetric in log ω);
        needs lo > 0.  Default: where lo > 0 (everywhere, for arrays).
    xatol : float
        ``"brent"``: absolute tolerance on the position, as a fraction of the interval (of
        log x in log) with ``normalise``, else in x (log x) itself.
    normalise : bool
        ``"brent"``: search on τ ∈ [0, 1] (x = lo + τ (hi − lo)), so that Brent's relative
        stopping floor √eps·``|τ|`` scales with the interval and not with ``|x|`` (default).  ``False``
        searches x itself; :func:`auvlib.control.norms.hinf_norm` polishes its peak so, because on
        a flat peak (σ_max equal to γ over decades for a near-optimal loop) the point found, a
        frequency the book prints and simulates at, moves with the stopping test.
    iters : int
        ``"golden"``: number of shrinking steps; each divides the interval by 1.618 (32 steps:
        by 5e6), for ``iters + 2`` evaluations of ``fun``.
    parabolic : int
        ``"golden"``: safeguarded parabolic-interpolation steps after the golden ones, one
        evaluation each, through the best point and its two neighbours; the result is the
        best point evaluated, so never worse than the golden section alone. On a smooth
        peak the error of the golden section (quadratic in the last interval) drops to
        round-off in one or two steps: 16 golden plus 2 parabolic steps find the sensitivity
        peaks of the Monte Carlo as 32 golden steps do, in 20 evaluations instead of 34.

    Returns
    -------
    (x, f)
        The point found and ``fun`` there (for ``"golden"`` the better of the last two points,
        arrays of the shape of ``lo``).

    Raises
    ------
    ParameterError
        Unknown ``method``, or ``log=True`` with lo <= 0.

    Examples
    --------
    >>> x, f = maximise(lambda w: w / (1 + w * w), 0.1, 10.0)
    >>> round(x, 9), round(f, 12)
    (1.0, 0.5)
    >>> x, f = maximise(
    ...     lambda w: w / (1 + w * w),
    ...     np.array([0.1, 1.0]),
    ...     np.array([10.0, 20.0]),
    ...     method="golden",
    ... )
    >>> x.round(6).tolist()
    [1.0, 1.0]
    """
    if method not in METHODS:
        raise ParameterError(f"method: must be one of {METHODS}, got {method!r}")
    with np.errstate(invalid="ignore"):
        positive = not np.any(np.asarray(lo, float) <= 0)  # NaN ends (from unstable samples) pass through
    if log is None:
        log = positive
    elif log and not positive:
        raise ParameterError("lo: a search in log x needs lo > 0")
    if method == "brent":
        return _brent(fun, lo, hi, log, xatol, normalise)
    return _golden(fun, lo, hi, log, int(iters), int(parabolic))


__all__ = ["METHODS", "maximise"]
