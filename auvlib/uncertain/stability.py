"""Robust stability of a loop over the Section 6 box.

The destabilising scale of the box (vertices and random directions) and the stability margin.
"""

from __future__ import annotations

import math

import numpy as np

from .lft import plant_lft
from .loop_batch import _controller
from .margins import (
    _fdict,
    _speed,
    spectral_abscissa,
    unstable_certificate,
    zero_exclusion_margin,
)
from .mu import (
    mu_analysis,
)
from .uncertainty import uncertainty_box

__all__ = [
    "destabilising_scale",
    "stability_margin",
    "vertex_destabilising_scale",
]


def destabilising_scale(
    K, direction, speed=None, alpha_max: float = 20.0, rtol: float = 1e-6, n_scan: int = 400
) -> dict:
    """Smallest α > 0 at which δ = α·direction gives a provably unstable loop.

    Scans α on (0, alpha_max] and bisects the first change to instability
    (:func:`unstable_certificate`) down to relative width ``rtol``.  Along a direction
    that lowers the pitch inertia the scan stops short of the scale where it vanishes.

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    direction : array_like
        Normalised direction δ (3,), scaled so that its largest entry has modulus 1.
    speed : float, optional
        Forward speed U (m/s); default the design speed.
    alpha_max : float
        Largest scaling scanned.
    rtol : float
        Relative width of the final bracket.
    n_scan : int
        Points of the scan before the bisection.

    Returns
    -------
    dict
        ``scale`` (the unstable end of the final bracket; NaN if none found),
        ``stable_scale`` (the stable end), ``factors`` at ``scale``,
        ``spectral_abscissa`` there (1/s) and ``certified`` (instability proven).

    Raises
    ------
    ParameterError
        For a bad controller or speed.

    Examples
    --------
    Along the zero-exclusion direction the loop is lost at the exact margin:

    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import destabilising_scale
    >>> res = destabilising_scale(hinf_design_for(paper_parameters()), [1.0, -1.0, 1.0])
    >>> res["scale"], res["certified"]
    (4.34, True)
    """
    Km = _controller(K)
    U = _speed(speed)
    box = uncertainty_box()
    d = np.asarray(direction, float)
    d = d / np.max(np.abs(d))
    lim = 1.0 / plant_lft(U).c  # inertia must stay positive
    amax = float(alpha_max)
    if d[1] < 0:
        amax = min(amax, lim / abs(d[1]) * (1 - 1e-9))
    al = np.linspace(0.0, amax, int(n_scan) + 1)[1:]
    uns = unstable_certificate(Km, box.to_factors(al[:, None] * d[None]), U)
    if not np.any(uns):
        return {
            "scale": math.nan,
            "stable_scale": float(amax),
            "factors": None,
            "spectral_abscissa": math.nan,
            "certified": False,
        }
    j = int(np.argmax(uns))
    lo, hi = (al[j - 1] if j else 0.0), al[j]
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        if unstable_certificate(Km, box.to_factors(mid * d)[None], U)[0]:
            hi = mid
        else:
            lo = mid
    f = box.to_factors(hi * d)
    sa = float(spectral_abscissa(Km, f[None], U)[0])
    return {
        "scale": float(hi),
        "stable_scale": float(lo),
        "factors": _fdict(f),
        "spectral_abscissa": sa,
        "certified": True,
    }


def vertex_destabilising_scale(K, speed=None, alpha_max: float = 20.0, rtol: float = 1e-6) -> dict:
    """Smallest box scaling at which some *vertex* is unstable (bisection per vertex direction).

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    speed : float, optional
        Forward speed U (m/s); default the design speed.
    alpha_max, rtol : float
        As in :func:`destabilising_scale`.

    Returns
    -------
    dict
        The :func:`destabilising_scale` result of the vertex direction with the
        smallest scale; ``{"scale": nan, "certified": False, "factors": None}`` if no
        vertex direction is destabilised up to ``alpha_max``.

    Raises
    ------
    ParameterError
        For a bad controller or speed.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import vertex_destabilising_scale
    >>> res = vertex_destabilising_scale(hinf_design_for(paper_parameters()))
    >>> res["scale"]  # here the worst direction is a vertex: the exact margin again
    4.34
    """
    box = uncertainty_box()
    best = None
    for v in box.vertices():
        r = destabilising_scale(K, box.to_delta(v), speed, alpha_max, rtol)
        if np.isfinite(r["scale"]) and (best is None or r["scale"] < best["scale"]):
            best = r
    return best if best is not None else {"scale": math.nan, "certified": False, "factors": None}


def stability_margin(K, speed=None, omega=None) -> dict:
    """Bracket of the robust-stability margin (box scaling) of the loop.

    :func:`zero_exclusion_margin`, :func:`~auvlib.uncertain.mu.mu_analysis` (with the
    zero-exclusion frequency added to its grid) and :func:`destabilising_scale` along
    the zero-exclusion direction.

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    speed : float, optional
        Forward speed U (m/s); default the design speed.
    omega : array_like, optional
        Frequency grid (rad/s) of both analyses; default
        :func:`~auvlib.uncertain.mu.mu_grid` (seconds of computation).

    Returns
    -------
    dict
        ``mu_margin`` (k_m from the μ upper bound: guaranteed), ``exact_margin``
        (zero exclusion), ``destabilising_scale`` and ``destabilising_parameters``
        (bisection on the closed-loop eigenvalues along the zero-exclusion
        direction: an explicit unstable plant), the destabilising frequency,
        μ peak frequency, and ``bracket_ok`` = k_m ≤ exact ≤ destabilising
        (up to 1e-6 relative); the full results under ``"mu"`` and
        ``"zero_exclusion"``.

    Raises
    ------
    ParameterError
        For a bad controller or speed.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import stability_margin
    >>> res = stability_margin(
    ...     hinf_design_for(paper_parameters()), omega=np.logspace(0, 2, 21)
    ... )
    >>> res["mu_margin"], res["exact_margin"], res["destabilising_scale"]
    (4.34, 4.34, 4.34)
    >>> res["bracket_ok"]
    True
    """
    Km = _controller(K)
    ze = zero_exclusion_margin(Km, speed, omega)
    mu = mu_analysis(Km, speed, omega, extra_frequencies=[ze["frequency"]])
    ds = destabilising_scale(Km, ze["delta"], speed, alpha_max=2.0 * ze["scale"] + 1.0)
    km, ex, de = mu["margin"], ze["scale"], ds["scale"]
    ok = bool(km <= ex * (1 + 1e-6) and (not np.isfinite(de) or ex <= de * (1 + 1e-6)))
    return {
        "mu_margin": float(km),
        "mu_peak": mu["mu_peak"],
        "mu_peak_frequency": mu["mu_peak_frequency"],
        "mu_at_zero": mu["mu_at_zero"],
        "mu_infinity": mu["mu_infinity"],
        "exact_margin": float(ex),
        "exact_frequency": ze["frequency"],
        "exact_delta": ze["delta"],
        "slow_pole_margin": ze["slow_pole_scale"],
        "slow_pole_frequency": ze["slow_pole_frequency"],
        "fin_reversal_scale": ze["alpha_at_zero"],
        "inertia_limit_scale": ze["alpha_infinity"],
        "destabilising_scale": float(de),
        "destabilising_stable_scale": ds.get("stable_scale", math.nan),
        "destabilising_parameters": ds["factors"],
        "destabilising_certified": ds["certified"],
        "bracket_ok": ok,
        "mu": mu,
        "zero_exclusion": ze,
    }
