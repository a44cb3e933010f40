"""robustness_tables."""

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
    """Stable samples and stable vertices of the box, per controller.

    Parameters
    ----------
    reports : dict
        ``{controller: auvlib.uncertain.robust.robust_report(...)}``.

    Returns
    -------
    pandas.DataFrame
        Columns ``Controller``, ``Stable samples``, ``Stable vertices``, ``Nominal $\\|S\\|_\\infty$``,
        ``Worst $\\|S\\|_\\infty$ at a vertex``.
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
    """Worst ‖S‖∞ over the box: the largest of the samples, and the optimised worst case with its factors.

    Returns
    -------
    pandas.DataFrame
        Columns ``Controller``, ``Sampled worst $\\|S\\|_\\infty$``, ``Optimised worst
        $\\|S\\|_\\infty$``, ``at ω (rad/s)`` and the factor on each uncertain parameter.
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
    """The worst |S| peak of one loop over the uncertainty box, sampled and optimised (Fig. 7).

    Parameters
    ----------
    sampled : dict
        :func:`auvlib.uncertain.robust.summarise` of a Monte Carlo run.
    worst : dict
        :func:`auvlib.uncertain.robust.optimise_worst_sensitivity` (``peak``, ``frequency``,
        ``factors``).

    Returns
    -------
    pandas.DataFrame
        ``Search``, ``$\\|S\\|_\\infty$``, ``at ω (rad/s)`` and the factors on
        $M_{\\delta_s}$, $M_q$, $M_\\theta$ where the optimum is reached.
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

    Returns
    -------
    pandas.DataFrame
        Columns ``Controller``, ``μ margin $k_m$``, ``Exact margin``, ``Destabilising scale``
        and the destabilising factor on each uncertain parameter.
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

    Returns
    -------
    dict
        ``optimised_not_below_sampled`` (the optimised worst ‖S‖∞ is at least the sampled
        one, to 1e-9 relative) and ``margin_bracketed`` (μ margin ≤ destabilising scale, to
        1e-6 relative), each true only if it holds for every controller; ``all_stable``
        (every sample and every vertex stable with every controller), ``samples`` and
        ``vertices`` (the fewest of each over the reports).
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
    """Where the real μ of each loop peaks, its notches and corners (:func:`~auvlib.book.figures.mu_features`).

    Returns
    -------
    pandas.DataFrame
        ``Controller``, ``max μ``, ``at ω (rad/s)``, ``μ = 0 at ω (rad/s)`` (where
        Re K(jω) = 0), ``corners (rad/s)`` (where the worst-case parameter set changes)
        and ``bound switches (rad/s)`` (where the plotted bound changes from complex to real μ).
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
