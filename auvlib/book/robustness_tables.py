r"""Tables of the robustness chapter: stability, worst sensitivity and margins over the paper's box.

The paper's uncertainty box of Section 6 (:math:`M_{\delta_s}` ±20 %, :math:`M_{\dot q}` and
:math:`M_\theta` ±25 %) is analysed per controller by :func:`auvlib.uncertain.robust.robust_report`;
these functions turn the reports into :class:`pandas.DataFrame` objects of display strings
(digits from :func:`auvlib.base.digits.shown`) for :func:`auvlib.book.tables.styled`. A
report takes seconds per controller, so the examples give the functions the keys they read.

Examples
--------
>>> from auvlib.book import stability_table
>>> report = {
...     "samples": 2000,
...     "stable_fraction": 1.0,
...     "vertices": [{"stable": True}] * 8,
... }
>>> report.update(nominal_sensitivity_peak=1.6612, vertex_worst_sensitivity_peak=1.9702)
>>> stability_table({"H∞": report}).iloc[0].tolist()
['H∞', '2000 of 2000', '8 of 8', '1.661', '1.970']
"""

from __future__ import annotations

import pandas as pd

from ..base.digits import shown
from .chapter_tables import (
    SYMBOLS,
    _minus,
)

__all__ = [
    "margin_table",
    "robustness_checks",
    "stability_table",
    "worst_case_search_table",
    "worst_sensitivity_table",
]


def _factors(d: dict, kind: str) -> list[str]:
    from ..uncertain.uncertainty import PARAMETER_NAMES

    return [_minus(shown(d[name], kind)) for name in PARAMETER_NAMES]


def _factor_headers(what: str) -> list[str]:
    from ..uncertain.uncertainty import PARAMETER_NAMES

    return [f"{SYMBOLS[name]} {what}" for name in PARAMETER_NAMES]


def stability_table(reports: dict) -> pd.DataFrame:
    r"""Stable samples and stable vertices of the box, per controller.

    Parameters
    ----------
    reports : dict
        ``{controller: auvlib.uncertain.robust.robust_report(...)}``; ``samples``,
        ``stable_fraction``, ``vertices`` (each with ``stable``), ``nominal_sensitivity_peak``
        and ``vertex_worst_sensitivity_peak`` are used.

    Returns
    -------
    pandas.DataFrame
        Columns ``Controller``, ``Stable samples``, ``Stable vertices`` ("k of n"),
        ``Nominal $\|S\|_\infty$``, ``Worst $\|S\|_\infty$ at a vertex``.

    Examples
    --------
    >>> from auvlib.book import stability_table
    >>> report = {
    ...     "samples": 20,
    ...     "stable_fraction": 0.95,
    ...     "vertices": [{"stable": True}] * 7 + [{"stable": False}],
    ... }
    >>> report.update(nominal_sensitivity_peak=1.6612, vertex_worst_sensitivity_peak=1.9702)
    >>> stability_table({"H∞": report}).iloc[0, :3].tolist()
    ['H∞', '19 of 20', '7 of 8']
    """
    rows = []
    for name, r in reports.items():
        n = int(r["samples"])
        stable = int(round(r["stable_fraction"] * n))
        vertices = r["vertices"]
        rows.append(
            (
                name,
                f"{stable} of {n}",
                f"{sum(bool(v['stable']) for v in vertices)} of {len(vertices)}",
                shown(r["nominal_sensitivity_peak"]),
                shown(r["vertex_worst_sensitivity_peak"]),
            )
        )
    return pd.DataFrame(
        rows,
        columns=[
            "Controller",
            "Stable samples",
            "Stable vertices",
            r"Nominal $\|S\|_\infty$",
            r"Worst $\|S\|_\infty$ at a vertex",
        ],
    )


def worst_sensitivity_table(reports: dict) -> pd.DataFrame:
    r"""Worst ‖S‖∞ over the box: the largest of the samples, and the optimised worst case with its factors.

    Parameters
    ----------
    reports : dict
        ``{controller: auvlib.uncertain.robust.robust_report(...)}``; ``worst_sensitivity_peak``,
        ``optimised_worst_sensitivity_peak``, ``optimised_worst_sensitivity_frequency`` (rad/s)
        and ``optimised_worst_parameters`` (factor per parameter name) are used.

    Returns
    -------
    pandas.DataFrame
        Columns ``Controller``, ``Sampled worst $\|S\|_\infty$``, ``Optimised worst
        $\|S\|_\infty$``, ``at ω (rad/s)`` and the factor on each uncertain parameter (three
        digits: the optimum moves along a flat ridge).

    Examples
    --------
    >>> from auvlib.book import worst_sensitivity_table
    >>> report = {
    ...     "worst_sensitivity_peak": 1.9501,
    ...     "optimised_worst_sensitivity_peak": 1.9702,
    ... }
    >>> report.update(optimised_worst_sensitivity_frequency=13.5)
    >>> report["optimised_worst_parameters"] = {
    ...     "Mdelta": 1.2,
    ...     "Mqdot": 0.75,
    ...     "Mtheta": 1.25,
    ... }
    >>> worst_sensitivity_table({"H∞": report}).iloc[0].tolist()
    ['H∞', '1.950', '1.970', '13.5', '1.20', '0.750', '1.25']
    """
    rows = []
    for name, r in reports.items():
        rows.append(
            (
                name,
                shown(r["worst_sensitivity_peak"]),
                shown(r["optimised_worst_sensitivity_peak"]),
                shown(r["optimised_worst_sensitivity_frequency"], "controller"),
                *_factors(r["optimised_worst_parameters"], "controller"),
            )
        )
    return pd.DataFrame(
        rows,
        columns=[
            "Controller",
            r"Sampled worst $\|S\|_\infty$",
            r"Optimised worst $\|S\|_\infty$",
            "at ω (rad/s)",
            *_factor_headers("factor"),
        ],
    )


def worst_case_search_table(sampled: dict, worst: dict):
    r"""The worst :math:`|S|` peak of one loop over the uncertainty box, sampled and optimised (Fig. 7).

    Parameters
    ----------
    sampled : dict
        :func:`auvlib.uncertain.robust.summarise` of a Monte Carlo run (``samples``,
        ``worst_sensitivity_peak``, ``worst_sensitivity_frequency``).
    worst : dict
        :func:`auvlib.uncertain.robust.optimise_worst_sensitivity` (``peak``, ``frequency``,
        ``factors``).

    Returns
    -------
    pandas.DataFrame
        ``Search``, ``$\|S\|_\infty$``, ``at ω (rad/s)`` and the factors on
        :math:`M_{\delta_s}`, :math:`M_{\dot q}`, :math:`M_\theta` where the optimum is reached
        ("—" for the sampled row).

    Examples
    --------
    >>> from auvlib.book import worst_case_search_table
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import sample_analysis, summarise
    >>> K = hinf_design_for(paper_parameters()).K
    >>> sampled = summarise(sample_analysis(K, samples=10, seed=1, speed=1.0))
    >>> worst = {
    ...     "peak": 1.9702,
    ...     "frequency": 13.5,
    ...     "factors": {"Mdelta": 1.2, "Mqdot": 0.75, "Mtheta": 1.25},
    ... }
    >>> worst_case_search_table(sampled, worst)["Search"].tolist()
    ['largest of 10 samples', 'optimised over the box']
    """
    factors = dict(zip(_factor_headers("factor"), _factors(worst["factors"], "controller"), strict=True))
    return pd.DataFrame(
        [
            {
                "Search": f"largest of {sampled['samples']} samples",
                "$\\|S\\|_\\infty$": shown(sampled["worst_sensitivity_peak"]),
                "at ω (rad/s)": shown(sampled["worst_sensitivity_frequency"]),
                **{k: "—" for k in factors},
            },
            {
                "Search": "optimised over the box",
                "$\\|S\\|_\\infty$": shown(worst["peak"]),
                "at ω (rad/s)": shown(worst["frequency"]),
                **factors,
            },
        ]
    )


def margin_table(reports: dict) -> pd.DataFrame:
    """Robust-stability margins (scalings of the box) and the destabilising perturbation.

    The μ margin :math:`k_m` = 1/max μ is a lower bound on the exact margin from zero exclusion;
    the destabilising scale is that of a perturbation found to destabilise the loop, an upper bound.

    Parameters
    ----------
    reports : dict
        ``{controller: auvlib.uncertain.robust.robust_report(...)}``; ``robust_stability_margin``,
        ``exact_stability_margin``, ``destabilising_scale`` and ``destabilising_parameters``
        (factor per parameter name) are used.

    Returns
    -------
    pandas.DataFrame
        Columns ``Controller``, ``μ margin $k_m$``, ``Exact margin``, ``Destabilising scale``
        and the destabilising factor on each uncertain parameter.

    Examples
    --------
    >>> from auvlib.book import margin_table
    >>> report = {
    ...     "robust_stability_margin": 4.3387,
    ...     "exact_stability_margin": 4.3391,
    ...     "destabilising_scale": 4.3391,
    ... }
    >>> report["destabilising_parameters"] = {
    ...     "Mdelta": 1.868,
    ...     "Mqdot": -0.085,
    ...     "Mtheta": 2.085,
    ... }
    >>> margin_table({"H∞": report}).iloc[0].tolist()
    ['H∞', '4.339', '4.339', '4.339', '1.87', '−0.0850', '2.08']
    """
    rows = []
    for name, r in reports.items():
        rows.append(
            (
                name,
                shown(r["robust_stability_margin"]),
                shown(r["exact_stability_margin"]),
                shown(r["destabilising_scale"]),
                *_factors(r["destabilising_parameters"], "controller"),
            )
        )
    return pd.DataFrame(
        rows,
        columns=["Controller", "μ margin $k_m$", "Exact margin", "Destabilising scale", *_factor_headers("factor")],
    )


def robustness_checks(reports: dict) -> dict:
    """The two consistency checks of the robustness chapter, over all controllers.

    Parameters
    ----------
    reports : dict
        ``{controller: auvlib.uncertain.robust.robust_report(...)}``.

    Returns
    -------
    dict
        ``optimised_not_below_sampled`` (the optimised worst ‖S‖∞ is at least the sampled
        one, to 1e-9 relative) and ``margin_bracketed`` (μ margin ≤ destabilising scale, to
        1e-6 relative), each true only if it holds for every controller; ``all_stable``
        (every sample and every vertex stable with every controller), ``samples`` and
        ``vertices`` (the fewest of each over the reports).

    Examples
    --------
    >>> from auvlib.book import robustness_checks
    >>> report = {"optimised_worst_sensitivity_peak": 1.97, "worst_sensitivity_peak": 1.95}
    >>> report.update(robust_stability_margin=4.3387, destabilising_scale=4.3391)
    >>> report.update(
    ...     stable_fraction=1.0,
    ...     vertices_stable=True,
    ...     samples=2000,
    ...     vertices=[{"stable": True}] * 8,
    ... )
    >>> robustness_checks({"H∞": report})
    {'optimised_not_below_sampled': True, 'margin_bracketed': True, 'all_stable': True,
    'samples': 2000, 'vertices': 8}
    """
    opt = all(
        r["optimised_worst_sensitivity_peak"] >= r["worst_sensitivity_peak"] * (1 - 1e-9) for r in reports.values()
    )
    bracket = all(r["robust_stability_margin"] <= r["destabilising_scale"] * (1 + 1e-6) for r in reports.values())
    stable = all(r["stable_fraction"] == 1.0 and r["vertices_stable"] for r in reports.values())
    return {
        "optimised_not_below_sampled": bool(opt),
        "margin_bracketed": bool(bracket),
        "all_stable": bool(stable),
        "samples": min(int(r["samples"]) for r in reports.values()),
        "vertices": min(len(r["vertices"]) for r in reports.values()),
    }


def mu_feature_table(features: dict):
    """Where the real μ of each loop peaks, its notches and corners (:func:`~auvlib.book.mu_figures.mu_features`).

    Parameters
    ----------
    features : dict
        ``{controller: features}`` from :func:`~auvlib.book.mu_figures.mu_features` (or
        ``fig.mu_features`` of :func:`~auvlib.book.mu_figures.mu_figure`); without controllers
        its ``notches`` and ``cusps`` are None and shown as "—".

    Returns
    -------
    pandas.DataFrame
        ``Controller``, ``max μ``, ``at ω (rad/s)``, ``μ = 0 at ω (rad/s)`` (where
        Re K(jω) = 0), ``corners (rad/s)`` (where the worst-case parameter set changes)
        and ``bound switches (rad/s)`` (where the plotted bound changes from complex to real μ),
        at three digits.

    Examples
    --------
    >>> from auvlib.book import mu_feature_table
    >>> features = {
    ...     "mu_peak": 0.23048,
    ...     "mu_peak_frequency": 22.31,
    ...     "notches": [0.1987, 20.12],
    ... }
    >>> features.update(cusps=[{"frequency": 21.13}], bound_switches=[])
    >>> mu_feature_table({"H∞": features}).iloc[0].tolist()
    ['H∞', '0.230', '22.3', '0.199, 20.1', '21.1', '—']
    """
    import pandas as pd

    from ..base.digits import shown

    def freqs(values):
        return ", ".join(shown(w, "controller") for w in values) if values else "—"

    rows = []
    for label, f in features.items():
        rows.append(
            {
                "Controller": label,
                "max μ": shown(f["mu_peak"], "controller"),
                "at ω (rad/s)": shown(f["mu_peak_frequency"], "controller"),
                "μ = 0 at ω (rad/s)": freqs(f["notches"] or []),
                "corners (rad/s)": freqs([c["frequency"] for c in f["cusps"] or []]),
                "bound switches (rad/s)": freqs(f["bound_switches"]),
            }
        )
    return pd.DataFrame(rows)
