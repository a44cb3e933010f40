"""The structured singular value μ of the uncertain loop (Section 6, paper's box as Δ).

The plant LFT of :func:`~auvlib.uncertain.lft.plant_lft` closed with the
controller gives M(s), the map w → z_Δ seen by Δ = diag(δ1, δ2, δ3)
(:func:`closed_loop_lft`).  The loop is stable for every ``|δi| < k_m`` with
k_m = 1/max_ω μ_Δ(M(jω)); an upper bound of the real μ from SLICOT ``AB13MD`` on a
frequency grid (:func:`mu_bounds`), refined near its peaks, gives a guaranteed k_m
(:func:`mu_analysis`).  :func:`~auvlib.uncertain.stability.stability_margin` checks it
against the exact margin of zero exclusion.

Examples
--------
>>> import numpy as np
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> from auvlib.uncertain import mu_analysis
>>> res = mu_analysis(hinf_design_for(paper_parameters()), omega=np.logspace(0, 2, 41))
>>> res["margin"]  # the box may grow 4.3-fold before stability is lost
4.34
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import slycot

from ..control.norms import freqresp_matrix
from ..control.peak import maximise
from .lft import plant_lft
from .loop_batch import _controller

__all__ = [
    "closed_loop_lft",
    "mu_analysis",
    "mu_bounds",
    "mu_grid",
]


def closed_loop_lft(K, speed=None) -> ct.StateSpace:
    """M(s): the uncertainty channels w → z_Δ of the loop closed with K (r = 0).

    The plant LFT is :func:`~auvlib.uncertain.lft.plant_lft`; with u = K(r − z),
    r = 0, the loop around Δ = diag(δ1, δ2, δ3) is w = Δ z_Δ and the
    perturbed closed loop is stable iff det(I − M(s)Δ) has no zeros in
    Re s ≥ 0 (M stable).

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    control.StateSpace
        3 inputs w, 3 outputs z_Δ; states: plant ``[q, z, θ]`` then controller.

    Raises
    ------
    ParameterError
        For a bad controller or speed.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import closed_loop_lft
    >>> M = closed_loop_lft(hinf_design_for(paper_parameters()))
    >>> M.nstates, M.ninputs, M.noutputs
    (8, 3, 3)
    >>> bool(np.linalg.eigvals(M.A).real.max() < 0)  # M is stable: the nominal loop is
    True
    """
    Km = _controller(K)
    P = plant_lft(speed).P
    A, B, C, D = (np.asarray(X, float) for X in (P.A, P.B, P.C, P.D))
    nd = 3
    Bw, Bu = B[:, :nd], B[:, nd:]
    Cd, Cy = C[:nd], C[nd : nd + 1]  # measured depth z is output nd
    Dw, Du = D[:nd, :nd], D[:nd, nd:]
    Dyw, Dyu = D[nd : nd + 1, :nd], D[nd : nd + 1, nd:]
    if np.any(Dyu != 0):
        raise ValueError("closed_loop_lft: the depth output must not depend on δs directly")
    AK, BK, CK, DK = Km.A, Km.B[:, None], Km.C[None, :], np.array([[Km.D]])
    # e = −(Cy x + Dyw w);  u = CK xk + DK e
    Acl = np.block([[A - Bu @ DK @ Cy, Bu @ CK], [-BK @ Cy, AK]])
    Bcl = np.vstack([Bw - Bu @ DK @ Dyw, -BK @ Dyw])
    Ccl = np.hstack([Cd - Du @ DK @ Cy, Du @ CK])
    Dcl = Dw - Du @ DK @ Dyw
    return ct.ss(Acl, Bcl, Ccl, Dcl)


def _close_upper(M: ct.StateSpace, delta) -> np.ndarray:
    """State matrix of M closed with w = diag(δ) z (for checks)."""
    A, B, C, D = (np.asarray(X, float) for X in (M.A, M.B, M.C, M.D))
    Dl = np.diag(np.asarray(delta, float))
    E = np.linalg.solve(np.eye(D.shape[0]) - Dl @ D, Dl)
    return A + B @ E @ C


def mu_grid() -> np.ndarray:
    """Default μ frequency grid: ω = 0, then 1e-8…1e5 rad/s with 100 points per decade.

    The grid starts at ω = 0 and is dense at low frequency for the slow closed-loop pole
    (see :mod:`auvlib.uncertain.robust`).

    Returns
    -------
    numpy.ndarray
        Frequencies (rad/s), increasing.

    Examples
    --------
    >>> from auvlib.uncertain import mu_grid
    >>> w = mu_grid()
    >>> w.size, float(w[0]), float(w[-1])
    (1302, 0.0, 100000.0)
    """
    return np.concatenate([[0.0], np.logspace(-8.0, 5.0, 1301)])


def _ab13md(Z, real=True):
    n = Z.shape[0]
    it = np.full(n, 1 if real else 2)
    return float(slycot.ab13md(np.asarray(Z, complex), np.ones(n, int), it)[0])


def mu_bounds(M: ct.StateSpace, omega) -> dict:
    """Real-μ upper bound of M(jω) on a grid, and the complex-μ upper bound.

    Parameters
    ----------
    M : control.StateSpace
        The uncertainty channels, e.g. :func:`closed_loop_lft`; Δ is taken as three
        real scalars.
    omega : array_like
        Frequencies (rad/s).

    Returns
    -------
    dict
        ``omega``, ``mu_complex`` (all ω), ``mu_real`` (NaN where not needed),
        ``bound`` (real where computed, else complex), ``peak``,
        ``peak_frequency`` (rad/s), ``mu_infinity`` (real μ of D = M(j∞), exact:
        largest modulus of an eigenvalue of the rank-revealing real matrix, via
        AB13MD).

    Notes
    -----
    The complex-μ upper bound (``AB13MD`` with complex blocks) bounds the
    real μ from above and is cheap; the real bound (``AB13MD`` with real
    blocks, the Fan–Tits–Doyle D,G-scaling bound) is computed only where the
    complex bound exceeds the largest real bound found so far, in decreasing
    order of the complex bound.  The returned ``peak`` is therefore a valid
    upper bound of max_ω μ over the grid (``AB13MD``'s real bound can take
    seconds per call where M(jω) is nearly real and rank one, e.g. above
    1e4 rad/s here, which this ordering avoids).

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import closed_loop_lft, mu_bounds
    >>> M = closed_loop_lft(hinf_design_for(paper_parameters()))
    >>> res = mu_bounds(M, np.logspace(0, 2, 41))
    >>> res["peak"]  # largest real-μ bound on the grid
    0.22
    >>> bool(np.all(res["mu_complex"] >= res["bound"]))  # complex μ bounds real μ
    True
    """
    w = np.asarray(omega, float)
    Mj = freqresp_matrix(M, w)
    muc = np.array([_ab13md(Z, real=False) for Z in Mj])
    mur = np.full(w.size, np.nan)
    best, kbest = -1.0, -1
    for k in np.argsort(-muc, kind="stable"):
        if muc[k] <= best:
            break
        mur[k] = _ab13md(Mj[k], real=True)
        if mur[k] > best:
            best, kbest = mur[k], int(k)
    bound = np.where(np.isnan(mur), muc, mur)
    Dm = np.asarray(M.D, float)
    mu_inf = _ab13md(Dm.astype(complex), real=True) if np.any(Dm != 0) else 0.0
    return {
        "omega": w,
        "mu_complex": muc,
        "mu_real": mur,
        "bound": bound,
        "peak": float(best),
        "peak_frequency": float(w[kbest]),
        "mu_infinity": float(mu_inf),
    }


def _mu_at(M: ct.StateSpace, w: float) -> float:
    return _ab13md(freqresp_matrix(M, [w])[0], real=True)


def _zoom_peak(M, lo, hi):
    """Maximisation of the real μ upper bound on [lo, hi] (rad/s), in log ω when lo > 0.

    Brent's method (:func:`auvlib.control.peak.maximise`; its notes say why Brent's here).
    """
    return maximise(lambda w: _mu_at(M, w), lo, hi, method="brent")


def mu_analysis(K, speed=None, omega=None, extra_frequencies=(), n_zoom: int = 3) -> dict:
    """Robust-stability margin k_m = 1/max_ω μ_ub(M(jω)) from the real-μ upper bound.

    The loop is stable for every perturbation with ``|δi| < k_m`` (the paper's box
    scaled by k_m).

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    speed : float, optional
        Forward speed U (m/s); default the design speed.
    omega : array, optional
        Frequency grid (rad/s); default :func:`mu_grid` (ω = 0, then 1e-8…1e5 rad/s).
    extra_frequencies : sequence of float
        Added to the grid, e.g. the frequency where the exact real μ peaks
        (:func:`~auvlib.uncertain.margins.zero_exclusion_margin`).
    n_zoom : int
        Number of largest local maxima of the grid refined by ``_zoom_peak``
        between their grid neighbours (real μ has cusp-like peaks that a grid
        only approaches).

    Returns
    -------
    dict
        ``margin`` (k_m), ``mu_peak``, ``mu_peak_frequency`` (``inf`` if the
        peak is M(j∞)), ``mu_infinity``, ``mu_at_zero``, ``nominal_stable``,
        and the grid arrays of :func:`mu_bounds` under ``"grid"``.

    Raises
    ------
    ParameterError
        For a bad controller or speed.

    Notes
    -----
    The bound holds at the evaluated frequencies; between them it rests on
    the refinement.  :func:`~auvlib.uncertain.stability.stability_margin` checks k_m
    against the exact margin from zero exclusion, which bounds it from above.
    The default grid takes seconds (1302 frequencies); a grid around the
    crossover gives the same peak for the paper's loop.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import mu_analysis
    >>> res = mu_analysis(hinf_design_for(paper_parameters()), omega=np.logspace(0, 2, 41))
    >>> res["margin"], round(res["mu_peak_frequency"])  # k_m and the μ peak (rad/s)
    (4.34, 22)
    >>> res["nominal_stable"]
    True
    """
    M = closed_loop_lft(K, speed)
    nominal_stable = bool(np.max(np.linalg.eigvals(np.asarray(M.A)).real) < 0)
    if not nominal_stable:
        return {
            "margin": 0.0,
            "mu_peak": math.inf,
            "mu_peak_frequency": math.nan,
            "mu_infinity": math.nan,
            "mu_at_zero": math.nan,
            "nominal_stable": False,
            "grid": None,
        }
    w = mu_grid() if omega is None else np.asarray(omega, float)
    extra = [float(x) for x in extra_frequencies if np.isfinite(x) and x >= 0]
    w = np.unique(np.concatenate([w, extra]))
    res = mu_bounds(M, w)
    peak, wpk = res["peak"], res["peak_frequency"]
    mr = res["mu_real"]
    F = w.size
    known = np.nonzero(~np.isnan(mr))[0]
    locmax = [
        k
        for k in known
        if (k == 0 or np.isnan(mr[k - 1]) or mr[k] >= mr[k - 1])
        and (k == F - 1 or np.isnan(mr[k + 1]) or mr[k] >= mr[k + 1])
    ]
    locmax = sorted(locmax, key=lambda k: -mr[k])[: max(0, int(n_zoom))]
    for k in locmax:
        lo, hi = w[max(k - 1, 0)], w[min(k + 1, F - 1)]
        if hi <= lo:
            continue
        wz, vz = _zoom_peak(M, lo, hi)
        if vz > peak:
            peak, wpk = vz, wz
    peak_all = max(peak, res["mu_infinity"])
    if res["mu_infinity"] > peak:
        wpk = math.inf
    mu0 = float(res["bound"][0]) if w[0] == 0.0 else math.nan
    return {
        "margin": 1.0 / peak_all if peak_all > 0 else math.inf,
        "mu_peak": float(peak_all),
        "mu_peak_frequency": float(wpk),
        "mu_infinity": res["mu_infinity"],
        "mu_at_zero": mu0,
        "nominal_stable": True,
        "grid": res,
    }
