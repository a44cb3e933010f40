"""Peaks of the sensitivity S = 1/(1 + G K) and of T = G K/(1 + G K) for N perturbed loops.

Figs 6–7 of the paper plot ``|S(jω)|`` of the uncertain loops and its worst case; here the
peaks ‖S‖∞ and ‖T‖∞ of every sample of a :class:`~auvlib.uncertain.loop_batch.ClosedLoopBatch`
are found at once, with the perturbed plant's response in closed form and the
controller's computed once on the sweep grid (:func:`sensitivity_peaks`).
"""

from __future__ import annotations

import math

import numpy as np

from ..control.frequency import frequency_response
from ..control.peak import maximise
from .loop_batch import (
    ClosedLoopBatch,
    ControllerModel,
    batch_poles,
    prepare_controller,
)

__all__ = [
    "GOLDEN_STEPS",
    "PARABOLIC_STEPS",
    "SWEEP_DECADES",
    "SWEEP_POINTS_PER_DECADE",
    "sensitivity_peaks",
]

#: Default log sweep grid for the sensitivity peaks: first and last decade (log10 of rad/s).
SWEEP_DECADES = (-6.0, 6.0)
#: Points per decade of the default sweep grid.
SWEEP_POINTS_PER_DECADE = 30
#: Golden-section steps of each peak's refinement; they shrink the bracket of two grid
#: ratios (0.15 in ln ω) by 2200, then PARABOLIC_STEPS parabolic steps finish it.
GOLDEN_STEPS = 16
#: Parabolic steps after the golden ones. 16 + 2 (20 evaluations) find the 20 016 peaks of
#: 10 000 samples and the vertices, for the paper's H∞ and H2 designs, within 1.5e-12
#: (relative) of a 64-step golden section, as close as 32 golden steps (34 evaluations)
#: came, 9.5e-13; 20 golden steps alone miss by 1.1e-11.
PARABOLIC_STEPS = 2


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


def sensitivity_peaks(K, batch: ClosedLoopBatch, poles=None, grid=None, check=True):
    """‖S‖∞, ‖T‖∞ and their frequencies for every sample (Figs 6–7).

    Parameters
    ----------
    K : ControllerModel, control.StateSpace, control.TransferFunction or Design
        The controller of ``batch`` (u = K e).
    batch : ClosedLoopBatch
        From :func:`~auvlib.uncertain.loop_batch.closed_loop_batch` with the same ``K``.
    poles : numpy.ndarray, optional
        (N, n) closed-loop poles (computed if omitted); unstable samples get
        ‖S‖∞ = ‖T‖∞ = ∞ and NaN frequencies.
    grid : numpy.ndarray, optional
        Sweep grid (rad/s); default ``SWEEP_POINTS_PER_DECADE`` points per decade
        over ``SWEEP_DECADES``.
    check : bool
        Cross-check ``|S|`` at the refined peak against a batched solve with the
        closed-loop state-space matrices.

    Returns
    -------
    dict
        ``S_peak, S_freq, T_peak, T_freq`` (N,) arrays (peaks dimensionless,
        frequencies in rad/s) and ``S_statespace_mismatch`` (max relative difference,
        NaN if not checked).

    Raises
    ------
    ParameterError
        For a controller that is not a continuous-time SISO system.

    Notes
    -----
    The sweep grid is completed, per sample, by the moduli and imaginary
    parts of the closed-loop poles.  The best of these points brackets the
    peak between its grid neighbours (or ± one grid ratio around a pole
    frequency), and a golden-section search in log ω with a parabolic finish refines it
    (``GOLDEN_STEPS``, ``PARABOLIC_STEPS``), for all samples at once
    (:func:`auvlib.control.peak.maximise`).  A peak at
    the upper end of the grid means the supremum is approached as ω → ∞.

    Examples
    --------
    The nominal loop of the paper's H∞ controller:

    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import closed_loop_batch, sensitivity_peaks
    >>> design = hinf_design_for(paper_parameters())
    >>> sp = sensitivity_peaks(design, closed_loop_batch(design))
    >>> float(sp["S_peak"][0]), float(sp["S_freq"][0])  # ‖S‖∞ and where (rad/s)
    (1.66, 11.7)
    >>> bool(sp["S_statespace_mismatch"] < 1e-8)
    True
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
        los.append(lo)
        his.append(hi)
    # refine S (first N entries) and T (last N) together
    gg, aa1, aa0 = (np.concatenate([v, v]) for v in (g, a1, a0))
    isS = np.concatenate([np.ones(N, bool), np.zeros(N, bool)])

    def fun(ww):
        Kw = Km.freqresp(ww)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            S2, T2 = _loop_mags2(Kw.real, Kw.imag, ww, gg, aa1, aa0)
        v = np.where(isS, S2, T2)
        return np.where(np.isfinite(v), v, -np.inf)

    freq, f2 = maximise(
        fun,
        np.concatenate(los),
        np.concatenate(his),
        method="golden",
        log=True,
        iters=GOLDEN_STEPS,
        parabolic=PARABOLIC_STEPS,
    )
    peak = np.sqrt(np.maximum(f2, 0.0))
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
