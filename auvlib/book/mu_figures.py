"""The μ figure of the robustness chapter and the features of the μ curves it describes.

:func:`mu_figure` draws the structured singular value of the uncertain loop (the paper's box
of Section 6, three real parameters) over frequency; :func:`mu_features` finds, from the
same analyses, where the curves dive to zero, where they have corners and where the plotted
bound switches, for the text and for
:func:`~auvlib.book.robustness_tables.mu_feature_table`. The figure follows the
conventions of :mod:`auvlib.book.figures`.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> import numpy as np
>>> from auvlib.book import mu_figure
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> from auvlib.uncertain import mu_analysis
>>> K = hinf_design_for(paper_parameters()).K
>>> analysis = mu_analysis(K, speed=1.0, omega=np.geomspace(0.1, 100, 30), n_zoom=1)
>>> fig = mu_figure({"H∞": analysis})
>>> fig.axes[0].get_xlim() == (0.01, 1000.0), fig.mu_features["H∞"]["margin"] > 1
(True, True)
>>> plt.close(fig)
"""

from __future__ import annotations

import numpy as np

from ..uncertain import margins
from .figures import (
    MU_BAND,
    _figure,
    _legend_below,
)


def _switches(mask_or_pattern, w):
    """Geometric midpoints of the grid intervals where a per-frequency pattern changes."""
    p = list(mask_or_pattern)
    return [float(np.sqrt(w[k - 1] * w[k])) for k in range(1, len(p)) if p[k] != p[k - 1]]


def _re_k(x, Km):
    return float(np.real(np.asarray(Km.freqresp(np.array([x])), complex).ravel()[0]))


def mu_features(analyses: dict, controllers: dict | None = None, speed=None, band=MU_BAND, n: int = 1001) -> dict:
    """What makes the μ curves of :func:`mu_figure` jump, per label of ``analyses``.

    The uncertainty enters the loop affinely: 1 + G K = 0 ⇔ q(jω, δ) = q0 + δ1 q1 + δ2 q2 + δ3 q3 = 0
    (:func:`auvlib.uncertain.margins.zero_exclusion_margin`), with q1 ∝ K(jω) (fin moment) and
    q2 ∝ (jω)³ (added mass), q3 ∝ jω (hydrostatic moment) purely imaginary. For real δ both
    Re q = 0 and Im q = 0 must hold, and the exact real μ is 1/min ‖δ‖∞ over those solutions.
    Hence:

    * ``notches``: frequencies where Re K(jω) = 0. There only q0 has a real part, no real δ can
      cancel it, and μ = 0; nearby μ dives towards 0 and, on the high side, climbs steeply to
      its peak.
    * ``cusps``: frequencies where the smallest destabilising δ changes which parameters sit at
      their bound ±α (``before``/``after``, parameter names). μ is continuous there but not
      smooth; the μ peak is such a cusp (a corner of the box is the worst case).
    * ``bound_switches``: frequencies where the ``bound`` array of
      :func:`auvlib.uncertain.mu.mu_bounds` switches between the complex-μ bound (used where it
      already lies below the largest real bound found) and the real-μ bound: steps of the
      *bound array*, not of μ, and the jumps of the old figure.

    Parameters
    ----------
    analyses : dict
        ``{label: analysis}``, each :func:`auvlib.uncertain.mu.mu_analysis` (``mu_peak``,
        ``mu_peak_frequency``, ``margin`` and the ``grid`` of :func:`auvlib.uncertain.mu.mu_bounds`).
    controllers : dict, optional
        The same labels → controller; needed for ``notches``, ``cusps``, ``omega`` and
        ``mu_exact``.
    speed : float, optional
        Forward speed U (m/s) of the loops (with ``controllers``).
    band : (float, float)
        Frequency band (rad/s) searched; default ``auvlib.book.figures.MU_BAND``.
    n : int
        Number of log-spaced frequencies of the exact μ in ``band`` (the refined μ peak is added).

    Returns
    -------
    dict
        ``{label: features}`` with ``mu_peak``, ``mu_peak_frequency`` (rad/s), ``margin`` (the
        analysis's), ``bound_switches`` (rad/s), and ``notches`` (rad/s), ``cusps`` (dicts with
        ``frequency``, ``before``, ``after``, ``mu``), ``omega`` and ``mu_exact`` (arrays), which
        are None without a controller for the label.

    Raises
    ------
    ParameterError
        If ``speed`` is not positive (with ``controllers``; :mod:`auvlib.base.errors`).

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.book import mu_features
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import mu_analysis
    >>> K = hinf_design_for(paper_parameters()).K
    >>> analysis = mu_analysis(K, speed=1.0, omega=np.geomspace(0.1, 100, 30), n_zoom=1)
    >>> f = mu_features({"H∞": analysis}, {"H∞": K}, speed=1.0, n=101)["H∞"]
    >>> len(f["notches"]), f["omega"].shape == f["mu_exact"].shape
    (2, True)
    >>> mu_features({"H∞": analysis})["H∞"]["cusps"] is None  # no controller: no exact μ
    True
    """
    band = (float(band[0]), float(band[1]))
    out = {}
    for label, m in analyses.items():
        f = {
            "mu_peak": float(m["mu_peak"]),
            "mu_peak_frequency": float(m["mu_peak_frequency"]),
            "margin": float(m["margin"]),
            "bound_switches": [],
            "notches": None,
            "cusps": None,
            "omega": None,
            "mu_exact": None,
        }
        g = m.get("grid")
        if g is not None:
            w = np.asarray(g["omega"], float)
            keep = (w >= band[0]) & (w <= band[1])
            f["bound_switches"] = _switches(np.isnan(np.asarray(g["mu_real"], float)[keep]), w[keep])
        K = (controllers or {}).get(label)
        if K is not None:
            from scipy.optimize import brentq

            from ..uncertain import robust
            from ..uncertain.uncertainty import uncertainty_box

            Km = robust._controller(K)
            U = robust._speed(speed)
            w = np.geomspace(band[0], band[1], n)
            # real μ has cusp-like peaks that a grid only approaches: add the refined peak of the μ bound
            wp = float(m["mu_peak_frequency"])
            if np.isfinite(wp) and band[0] <= wp <= band[1]:
                w = np.unique(np.append(w, wp))
            q0, Q = margins._affine_terms(Km, U, w)
            alpha, delta = margins._min_inf_norm(q0, Q)
            with np.errstate(divide="ignore"):
                mu = np.where(np.isfinite(alpha), 1.0 / alpha, 0.0)
            reK = np.real(np.asarray(Km.freqresp(w), complex)).ravel()
            notches = []
            for k in np.nonzero(np.sign(reK[1:]) != np.sign(reK[:-1]))[0]:
                notches.append(float(brentq(_re_k, w[k], w[k + 1], args=(Km,), xtol=1e-12, rtol=1e-10)))
            names = uncertainty_box().names
            with np.errstate(invalid="ignore"):
                active = np.abs(delta) >= alpha[:, None] * (1 - 1e-6)
            pattern = [tuple(bool(a) for a in row) for row in active]
            cusps = []
            for k in range(1, w.size):
                if pattern[k] != pattern[k - 1] and np.isfinite(alpha[k]) and np.isfinite(alpha[k - 1]):
                    cusps.append(
                        {
                            "frequency": float(np.sqrt(w[k - 1] * w[k])),
                            "before": [nm for nm, a in zip(names, pattern[k - 1], strict=True) if a],
                            "after": [nm for nm, a in zip(names, pattern[k], strict=True) if a],
                            "mu": float(max(mu[k - 1], mu[k])),
                        }
                    )
            f.update(notches=notches, cusps=cusps, omega=w, mu_exact=mu)
        out[label] = f
    return out


def mu_figure(
    analyses: dict,
    title: str = "Structured singular value of the uncertain loop",
    controllers: dict | None = None,
    speed=None,
    band=MU_BAND,
):
    """μ of the uncertain loop over ``band`` (rad/s) for ``{label: mu_analysis(...)}``; 1/μ is the box margin.

    Drawn per loop: the real-μ upper bound (D,G scalings) where :func:`auvlib.uncertain.mu.mu_bounds`
    computed it (near the peaks; open circles if ``controllers`` is given, else a solid line) and
    the complex-μ upper bound (dotted), as separate curves. With ``controllers`` (the same
    labels → controller, and ``speed``) also the exact real μ from zero exclusion (solid) and its
    notches to 0 (triangles). μ = 1 is the paper's box itself.

    Parameters
    ----------
    analyses : dict
        ``{label: auvlib.uncertain.mu.mu_analysis(...)}``; a label whose ``grid`` is None (a
        nominally unstable loop) is not drawn.
    title : str
        Axes title.
    controllers : dict, optional
        The same labels → controller, for the exact real μ.
    speed : float, optional
        Forward speed U (m/s) of the loops.
    band : (float, float)
        Frequency band (rad/s); default ``auvlib.book.figures.MU_BAND``.

    Returns
    -------
    matplotlib.figure.Figure
        One panel, legend below. The attribute ``mu_features`` holds :func:`mu_features` (notch,
        cusp and bound-switch frequencies) for the text.

    Raises
    ------
    ParameterError
        If ``speed`` is not positive (with ``controllers``; :mod:`auvlib.base.errors`).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import mu_figure
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import mu_analysis
    >>> K = hinf_design_for(paper_parameters()).K
    >>> analysis = mu_analysis(K, speed=1.0, omega=np.geomspace(0.1, 100, 30), n_zoom=1)
    >>> fig = mu_figure({"H∞": analysis}, controllers={"H∞": K}, speed=1.0)
    >>> len(fig.mu_features["H∞"]["notches"])
    2
    >>> plt.close(fig)
    """
    feats = mu_features(analyses, controllers, speed, band)
    fig, ax = _figure(height=4.9 if controllers else 4.4)
    lo, hi = band
    ymax = 1.05
    flags = {"real": False, "complex": False, "notch": False}
    for i, (label, m) in enumerate(analyses.items()):
        c = f"C{i}"
        fe = feats[label]
        g = m["grid"]
        if g is None:
            continue
        w = np.asarray(g["omega"], float)
        keep = (w >= lo) & (w <= hi)
        w = w[keep]
        mur = np.asarray(g["mu_real"], float)[keep]
        muc = np.asarray(g["mu_complex"], float)[keep]
        ax.semilogx(w, muc, color=c, ls=":", lw=1.0)
        flags["complex"] = True
        peak_label = f"{label}: peak {m['mu_peak']:.3g} → margin {m['margin']:.3g}"
        if fe["mu_exact"] is not None:
            ax.semilogx(fe["omega"], fe["mu_exact"], color=c, lw=1.5, label=peak_label)
            ax.semilogx(w, mur, "o", color=c, ms=3, mfc="none", mew=0.7)
            for wn in fe["notches"]:
                ax.plot([wn], [0.0], "^", color=c, ms=6, clip_on=False, zorder=3)
            flags["notch"] = flags["notch"] or bool(fe["notches"])
        else:
            ax.semilogx(w, mur, color=c, lw=1.5, label=peak_label)
        flags["real"] = True
        wp = m["mu_peak_frequency"]
        if np.isfinite(wp) and lo <= wp <= hi:
            ax.plot([wp], [m["mu_peak"]], "*", color=c, ms=9, mec="k", mew=0.5)
        ymax = max(ymax, 1.1 * float(np.nanmax(muc)), 1.1 * float(m["mu_peak"]))
    ax.axhline(1.0, color="k", ls="--", lw=0.9, label="μ = 1 (the paper's box itself)")
    if controllers:
        ax.plot([], [], color="0.3", lw=1.5, label="solid: exact real μ (zero exclusion)")
        ax.plot([], [], "o", color="0.3", ms=3, mfc="none", mew=0.7, label="circles: real-μ upper bound (D,G)")
    else:
        ax.plot([], [], color="0.3", lw=1.5, label="solid: real-μ upper bound (D,G), where computed")
    if flags["complex"]:
        ax.plot([], [], color="0.3", ls=":", lw=1.0, label="dotted: complex-μ upper bound")
    ax.plot([], [], "*", color="0.3", ms=9, mec="k", mew=0.5, ls="none", label="star: μ peak (refined)")
    if flags["notch"]:
        ax.plot([], [], "^", color="0.3", ms=6, ls="none", label="triangles: Re K(jω) = 0, μ = 0")
    ax.set(
        xlabel="frequency ω (rad/s)",
        ylabel="μ (real Δ, 3 parameters)",
        title=title,
        xlim=(lo, hi),
        ylim=(0.0, ymax),
    )
    _legend_below(fig, ax, ncols=1 if len(analyses) > 1 else 2)
    fig.mu_features = feats
    return fig
