"""The comparison of the paper's and the study's designs.

Figures of merit and the side-by-side table of the comparison chapter.
"""

from __future__ import annotations

from functools import cache

from .study import (
    COMPARISON_ROWS,
    StudyParameters,
    hinf_design_for,
)


@cache
def design_figures_of_merit(p: StudyParameters) -> dict:
    """The numbers a reader compares between two designs (the comparison page of a re-run).

    γ_opt and γ of the H∞ design, its controller order, the nominal unit-step metrics on the
    exact plant (overshoot, 10–90 % rise, 2 % settling, z(30 s), peak fin angle), ‖S‖∞ and its
    frequency, the sampled (2000 samples) and optimised worst-case ‖S‖∞ over the uncertainty
    box of Section 6, and the µ robust-stability margin k_m. Computed once per parameter set
    and process; the robustness part (:func:`~auvlib.uncertain.robust.robust_report`) takes
    a few seconds.

    Parameters
    ----------
    p : StudyParameters
        The parameters (the paper's: :func:`paper_parameters`).

    Returns
    -------
    dict
        ``gamma_opt``, ``gamma``, ``controller_order``, ``overshoot`` (fraction of the
        step), ``rise_time``, ``settling_time`` (s), ``final_value`` (m), ``peak_fin_deg``,
        ``sensitivity_peak``, ``sensitivity_peak_frequency`` (rad/s),
        ``sampled_worst_sensitivity_peak``, ``optimised_worst_sensitivity_peak``,
        ``robust_margin`` (k_m) and ``step`` (the response of
        :func:`~auvlib.control.analysis.closed_loop_step`).

    Examples
    --------
    >>> from auvlib.study import design_figures_of_merit, paper_parameters
    >>> m = design_figures_of_merit(paper_parameters())
    >>> m["controller_order"], round(m["final_value"], 2)
    (5, 1.0)
    >>> m["gamma_opt"] < m["gamma"] < 1
    True
    >>> m["sensitivity_peak"] < min(
    ...     m["sampled_worst_sensitivity_peak"], m["optimised_worst_sensitivity_peak"]
    ... )
    True
    """
    import numpy as np

    from ..base.model import depth_plane_ss
    from ..base.params import model_data
    from ..control.analysis import closed_loop_step, sensitivity_peak, step_metrics
    from ..uncertain.robust import robust_report

    d = hinf_design_for(p)
    step = closed_loop_step(d.K, depth_plane_ss(speed=p.speed))
    m = step_metrics(step["t"], step["z"], step["u"])
    ms, wms = sensitivity_peak(d.plant, d.K)
    rob = robust_report(d.K, samples=2000, seed=model_data()["seed"], speed=p.speed)
    return {
        "gamma_opt": d.gamma_opt,
        "gamma": d.gamma,
        "controller_order": d.controller_order,
        "overshoot": m.overshoot,
        "rise_time": m.rise_time,
        "settling_time": m.settling_time,
        "final_value": m.final_value,
        "peak_fin_deg": float(np.degrees(m.peak_control)),
        "sensitivity_peak": ms,
        "sensitivity_peak_frequency": wms,
        "sampled_worst_sensitivity_peak": rob["worst_sensitivity_peak"],
        "optimised_worst_sensitivity_peak": rob["optimised_worst_sensitivity_peak"],
        "robust_margin": rob["robust_stability_margin"],
        "step": step,
    }


def comparison_table(designs: dict):
    """This design against the paper's, side by side.

    Each column's numbers are :func:`design_figures_of_merit` of its parameters (computed
    once per set), printed with the digits their kind supports on every machine.

    Parameters
    ----------
    designs : dict
        ``{column label: StudyParameters}``, e.g. ``{"paper": paper_parameters(), "this design": p}``.

    Returns
    -------
    pandas.DataFrame
        One row per quantity of ``COMPARISON_ROWS`` (columns ``quantity``, ``unit`` and
        one per design, in the order given), values as strings formatted with
        :func:`~auvlib.base.digits.shown` (the controller order as an integer).

    Examples
    --------
    >>> from auvlib.study import comparison_table, paper_parameters
    >>> t = comparison_table({"paper": paper_parameters()})
    >>> list(t.columns), len(t)
    (['quantity', 'unit', 'paper'], 13)
    >>> t.set_index("quantity").loc["controller order", "paper"]
    '5'
    """
    import pandas as pd

    from ..base.digits import shown

    merit = {label: design_figures_of_merit(p) for label, p in designs.items()}
    rows = []
    for key, label, unit, kind in COMPARISON_ROWS:
        row = {"quantity": label, "unit": unit}
        for col, m in merit.items():
            x = m[key]
            row[col] = str(int(x)) if kind is None else shown(x, kind)
        rows.append(row)
    return pd.DataFrame(rows)
