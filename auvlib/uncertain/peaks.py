"""peaks."""

from __future__ import annotations

import math

import numpy as np

from ..control.frequency import frequency_response
from .loop_batch import (
    ClosedLoopBatch,
    ControllerModel,
    batch_poles,
    prepare_controller,
)

__all__ = [
    "SWEEP_DECADES",
    "SWEEP_POINTS_PER_DECADE",
    "sensitivity_peaks",
]

#: Default log sweep grid for the sensitivity peaks (rad/s): decades and points per decade.
SWEEP_DECADES = (-6.0, 6.0)
SWEEP_POINTS_PER_DECADE = 30

_GOLD = (math.sqrt(5.0) - 1.0) / 2.0


def _sweep_grid(decades=SWEEP_DECADES, ppd=SWEEP_POINTS_PER_DECADE):
    lo, hi = decades
    return np.logspace(lo, hi, int(round((hi - lo) * ppd)) + 1)


def _loop_mags2(Kr, Ki, w, g, a1, a0):
    """|S|² and |T|² of the loops with G = g/(s(s² + a1 s + a0)) at s = jω (broadcasting).

    With d(jω) = jω((jω)² + a1 jω + a0): S = d/(d + g K), T = g K/(d + g K).
    """
    w2 = w * w
    dr = -a1 * w2
    di = w * (a0 - w2)
    nr = dr + g * Kr
    ni = di + g * Ki
    den = nr * nr + ni * ni
    S2 = (dr * dr + di * di) / den
    T2 = (g * g) * (Kr * Kr + Ki * Ki) / den
    return S2, T2


def _golden_max(fun, lo, hi, iters=32):
    """Vectorised golden-section maximisation of ``fun`` on ``[lo, hi]`` (elementwise arrays).

    Returns the best point seen and its value.

    Kept instead of ``scipy.optimize.minimize_scalar(method="bounded")``, which is scalar: one
    search per sample and loop function (2 × 500 per chunk) took 2.2 s against 15 ms for this
    vectorised search (34 evaluations of ``fun`` on all 1000 intervals at once), 150× slower, for
    the same peaks (to 6e-13 relative, neither method higher throughout).
    """
    a, b = lo.copy(), hi.copy()
    c = b - _GOLD * (b - a)
    d = a + _GOLD * (b - a)
    fc, fd = fun(c), fun(d)
    for _ in range(iters):
        left = fc >= fd  # maximum in [a, d]: d <- c; else in [c, b]: c <- d
        a = np.where(left, a, c)
        b = np.where(left, d, b)
        xnew = np.where(left, b - _GOLD * (b - a), a + _GOLD * (b - a))
        fnew = fun(xnew)
        c, d, fc, fd = (
            np.where(left, xnew, d),
            np.where(left, c, xnew),
            np.where(left, fnew, fd),
            np.where(left, fc, fnew),
        )
    better = fc >= fd
    return np.where(better, c, d), np.where(better, fc, fd)


def sensitivity_peaks(K, batch: ClosedLoopBatch, poles=None, grid=None, check=True):
    """‖S‖∞, ‖T‖∞ and their frequencies for every sample (Figs 6–7).

    Parameters
    ----------
    K : ControllerModel, control.StateSpace or Design
    batch : ClosedLoopBatch
    poles : numpy.ndarray, optional
        (N, n) closed-loop poles (computed if omitted); unstable samples get
        ‖S‖∞ = ‖T‖∞ = ∞ and NaN frequencies.
    grid : numpy.ndarray, optional
        Sweep grid (rad/s); default 30 points per decade from 1e-6 to 1e6.
    check : bool
        Cross-check |S| at the refined peak against a batched solve with the
        closed-loop state-space matrices.

    Returns
    -------
    dict
        ``S_peak, S_freq, T_peak, T_freq`` (N,) arrays and ``S_statespace_mismatch``
        (max relative difference, NaN if not checked).

    Notes
    -----
    The sweep grid is completed, per sample, by the moduli and imaginary
    parts of the closed-loop poles.  The best of these points brackets the
    peak between its grid neighbours (or ± one grid ratio around a pole
    frequency), and a golden-section search in log ω refines it.  A peak at
    the upper end of the grid means the supremum is approached as ω → ∞.
    """
    Km = K if isinstance(K, ControllerModel) else prepare_controller(K)
    w = _sweep_grid() if grid is None else np.sort(np.asarray(grid, float))
    if poles is None:
        poles = batch_poles(batch.A)
    N = batch.b.shape[0]
    F = w.size
    idx = np.arange(N)
    stable = np.max(poles.real, axis=1) < 0
    g = -batch.speed * batch.b
    a1, a0 = batch.a1, batch.a0
    Kg = Km.freqresp(w)
    cand = np.concatenate([np.abs(poles), np.abs(poles.imag)], axis=1)
    cand = np.clip(cand, w[0], w[-1])
    Kc = Km.freqresp(cand)
    ratio = math.sqrt(w[-1] / w[0]) ** (2.0 / max(F - 1, 1))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        Sg, Tg = _loop_mags2(Kg.real[None], Kg.imag[None], w[None], g[:, None], a1[:, None], a0[:, None])
        Sc, Tc = _loop_mags2(Kc.real, Kc.imag, cand, g[:, None], a1[:, None], a0[:, None])
    los, his = [], []
    for mg, mc in ((Sg, Sc), (Tg, Tc)):
        mg = np.where(np.isfinite(mg), mg, -np.inf)
        mc = np.where(np.isfinite(mc), mc, -np.inf)
        k = np.argmax(mg, axis=1)
        j = np.argmax(mc, axis=1)
        use_c = mc[idx, j] > mg[idx, k]
        lo = np.where(use_c, cand[idx, j] / ratio, w[np.maximum(k - 1, 0)])
        hi = np.where(use_c, cand[idx, j] * ratio, w[np.minimum(k + 1, F - 1)])
        los.append(np.log(lo))
        his.append(np.log(hi))
    # refine S (first N entries) and T (last N) together
    gg, aa1, aa0 = (np.concatenate([v, v]) for v in (g, a1, a0))
    isS = np.concatenate([np.ones(N, bool), np.zeros(N, bool)])

    def fun(x):
        ww = np.exp(x)
        Kw = Km.freqresp(ww)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            S2, T2 = _loop_mags2(Kw.real, Kw.imag, ww, gg, aa1, aa0)
        v = np.where(isS, S2, T2)
        return np.where(np.isfinite(v), v, -np.inf)

    x, f2 = _golden_max(fun, np.concatenate(los), np.concatenate(his))
    peak = np.sqrt(np.maximum(f2, 0.0))
    freq = np.exp(x)
    out = {
        "S_peak": np.where(stable, peak[:N], np.inf),
        "S_freq": np.where(stable, freq[:N], np.nan),
        "T_peak": np.where(stable, peak[N:], np.inf),
        "T_freq": np.where(stable, freq[N:], np.nan),
        "S_statespace_mismatch": float("nan"),
    }
    if check and np.any(stable):
        sel = np.nonzero(stable)[0]
        ws = out["S_freq"][sel]
        z = frequency_response(batch.A[sel], batch.B[sel][:, :, None], batch.C[:1], batch.D[:1, None], ws, paired=True)
        S_ss = 1.0 - z[:, 0, 0]  # e = r − z
        ref = out["S_peak"][sel]
        out["S_statespace_mismatch"] = float(np.max(np.abs(np.abs(S_ss) - ref) / ref))
    return out
