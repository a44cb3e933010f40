"""The reproduction table: each number of the paper's Section 6 against the study.

Paper values are read from ``data/paper_values.json``; every reproduced value
is computed here when the table is built.
"""

from __future__ import annotations

import copy
from functools import cache

from .digits import shown
from .params import paper_values
from .study import StudyParameters

#: Relative difference up to which a number counts as reproduced.
REPRODUCED_RTOL = 5e-3


def _rel(paper, ours):
    return abs(ours - paper) / abs(paper) if paper else float("nan")


def _row(key, reproduced, status, explanation):
    pv = paper_values()[key]
    return {
        "key": key,
        "quantity": pv["quantity"],
        "where": pv["where"],
        "paper": pv["value"],
        "reproduced": reproduced,
        "rel_difference": _rel(pv["value"], reproduced),
        "status": status,
        "explanation": explanation,
    }


@cache
def core_results(study: StudyParameters) -> dict:
    """Designs and measured numbers behind the H∞ and H2 rows, for the parameters ``study``.

    Computed once per parameter set and process. ``study`` is required: a chapter
    re-run with other weights must never fall back to the paper's design.
    """
    from .analysis import magnitude, reduce_controller, sensitivity_peak
    from .loops import loop_functions
    from .norms import hinf_norm
    from .study import h2_design_for, hinf_design_for
    from .verify import verify_design

    d = hinf_design_for(study)
    v = verify_design(d)
    h = h2_design_for(study)
    vh = verify_design(h)
    reduced = copy.copy(d)
    reduced.K = reduce_controller(d.K, d.controller_order - 1, "modal-residualisation")
    vr = verify_design(reduced)
    ms, wms = sensitivity_peak(d.plant, d.K)
    L = loop_functions(d.plant, d.K)
    ks, wks = hinf_norm(L.KS)
    s100 = float(magnitude(L.S, [paper_values()["sensitivity_peak_frequency"]["value"]])[0])
    return {
        "ks_peak": ks,
        "ks_peak_frequency": wks,
        "S_at_paper_frequency": s100,
        "hinf": d,
        "hinf_verification": v,
        "h2": h,
        "h2_verification": vh,
        "reduced": reduced,
        "reduced_verification": vr,
        "sensitivity_peak": ms,
        "sensitivity_peak_frequency": wms,
    }


def _status(rel):
    return "reproduced" if rel <= REPRODUCED_RTOL else "not reproduced"


def reproduction_table(study: StudyParameters, include_mixed: bool = True, include_robust: bool = True):
    """Build the table ``quantity | paper | reproduced | rel. difference | status | explanation``.

    Parameters
    ----------
    study : auvlib.study.StudyParameters
        The parameters of the design that is compared with the paper's values (the
        paper's own, :func:`auvlib.study.paper_parameters`, in the main book).

    Returns
    -------
    pandas.DataFrame
        One row per number reported in Section 6.
    """
    import pandas as pd

    r = core_results(study)
    d, v, vh, vr = r["hinf"], r["hinf_verification"], r["h2_verification"], r["reduced_verification"]
    pv = paper_values()
    rows = []

    rel = _rel(pv["hinf_gamma"]["value"], d.gamma)
    rows.append(
        _row(
            "hinf_gamma",
            d.gamma,
            _status(rel),
            f"γ_opt = {d.gamma_opt:.5g} (bisection, ε = {d.shift:g}); the paper's γ is "
            f"{(pv['hinf_gamma']['value'] / d.gamma_opt - 1) * 100:.2f} % above it, as a γ-iteration stopped at "
            f"MATLAB's tolerance returns. Reproduced value: γ = {d.backoff:g}·γ_opt, verified ‖CL‖∞ = "
            f"{shown(v.hinf_norm)} on the exact plant.",
        )
    )
    rows.append(
        _row(
            "hinf_controller_order",
            float(r["reduced"].K.nstates),
            "explained",
            f"The central controller has {d.controller_order} states (= order of the generalised plant). "
            f"Removing its fastest pole ({shown(v.controller_fastest_pole, 'fast')} rad/s, which runs off to −∞ "
            "as γ → γ_opt) by "
            f"residualisation leaves {r['reduced'].K.nstates} states with ‖CL‖∞ = {vr.hinf_norm:.4g} "
            f"({'< 1, eq. 16 still met' if vr.hinf_norm < 1 else '≥ 1, eq. 16 violated'}); balanced truncation "
            "to the same order does not keep ‖CL‖∞ < 1 (see the mixed-sensitivity chapter).",
        )
    )
    rows.append(
        _row(
            "hinf_norm_below_one",
            v.hinf_norm,
            "reproduced" if v.hinf_norm < 1 and v.closed_loop_stable else "not reproduced",
            f"Measured ‖[W1 S; W2 KS; W3 T]‖∞ = {shown(v.hinf_norm)} < 1 with a stable loop on the exact plant "
            "(the paper states only that the norm is below one; the row compares with the bound 1).",
        )
    )
    rows[-1]["rel_difference"] = float("nan")
    ms, wms = r["sensitivity_peak"], r["sensitivity_peak_frequency"]
    rows.append(
        _row(
            "sensitivity_peak_frequency",
            wms,
            "not reproduced",
            f"The nominal |S| peaks at {wms:.3g} rad/s (‖S‖∞ = {ms:.3g}), not near 10² rad/s; at the paper's "
            f"frequency |S| = {r['S_at_paper_frequency']:.3g} (the loop gain has rolled off), so there is no "
            f"'singularity' there. The control sensitivity KS peaks at {r['ks_peak_frequency']:.3g} rad/s "
            f"(‖KS‖∞ = {r['ks_peak']:.3g}).",
        )
    )
    rel = _rel(pv["h2_norm"]["value"], vh.h2_norm)
    rows.append(
        _row(
            "h2_norm",
            vh.h2_norm,
            _status(rel),
            f"H2-optimal controller (SLICOT sb10hd) on the same generalised plant, closed-loop H2 norm measured by "
            f"a Lyapunov equation on the exact plant ({vh.h2_norm:.5g}).",
        )
    )
    if include_robust:
        rows.extend(_robust_rows(study))
    if include_mixed:
        rows.extend(_mixed_rows(study))
    return pd.DataFrame(rows)


@cache
def robust_results(study: StudyParameters) -> dict:
    """Uncertainty analysis of the H∞ controller of ``study`` (2000 samples, vertices, optimised worst case)."""
    from .params import model_data
    from .robust import optimise_worst_sensitivity, sample_analysis, summarise, vertex_analysis

    K = core_results(study)["hinf"].K
    samples = summarise(sample_analysis(K, samples=2000, seed=model_data()["seed"]))
    vertices = summarise(vertex_analysis(K))
    worst = optimise_worst_sensitivity(K)
    return {"samples": samples, "vertices": vertices, "worst": worst}


def _robust_rows(study):
    """Rows of the uncertainty claims of Section 6 (Figs 5 and 7)."""
    r = robust_results(study)
    s, w = r["samples"], r["worst"]
    rows = [
        _row(
            "uncertain_loops_stable",
            s["stable_fraction"],
            "reproduced"
            if s["stable_fraction"] == 1.0 and r["vertices"]["stable_fraction"] == 1.0
            else "not reproduced",
            f"Stable fraction of 2000 random samples: {s['stable_fraction']:.4g}; of the 8 vertices: "
            f"{r['vertices']['stable_fraction']:.4g} (batched closed-loop eigenvalues).",
        ),
        _row(
            "worst_sensitivity_peak_frequency",
            w["frequency"],
            "not reproduced",
            f"Worst case over the box by multi-start optimisation: ‖S‖∞ = {w['peak']:.4g} at {w['frequency']:.3g} "
            f"rad/s (largest of 2000 samples: {s['worst_sensitivity_peak']:.4g} at "
            f"{s['worst_sensitivity_frequency']:.3g} rad/s), reached at factors "
            + ", ".join(f"{k} × {v:.3g}" for k, v in w["factors"].items())
            + ". The worst-case peak is near 10 rad/s, like the nominal one.",
        ),
    ]
    return rows


@cache
def mixed_results(study: StudyParameters) -> dict:
    """The systematic search for the paper's mixed H2/H∞ design (:func:`auvlib.mixed.paper_mixed_search`)."""
    from .mixed import paper_mixed_search, summarise_paper_search

    return summarise_paper_search(paper_mixed_search(study.plant(), study.weights()))


def _mixed_rows(study):
    """Rows of the mixed H2/H∞ design (Section 6, Fig. 10)."""
    m = mixed_results(study)
    c = m["closest_measured"]
    chans = f"H∞ channel {c['hinf_channels']}, H2 channel {c['h2_channels']}, objective {c['objective']}"
    unreachable = ", ".join(m["unreachable_h2_channels"])
    lo, hi = m["step_range"]
    return [
        _row(
            "mixed_h2_norm",
            c["h2_norm"],
            "not reproduced",
            f"Closest of the searched designs to the paper's (two norm, infinity norm) point: {chans}, "
            f"measured ‖T2‖2 = {c['h2_norm']:.4g}, ‖T∞‖∞ = {c['hinf_norm']:.4g}. With H2 channels {unreachable} "
            "the pure-H2 optimum alone is above the paper's two norm; with the others the paper's point is "
            "feasible but not optimal.",
        ),
        _row(
            "mixed_hinf_norm",
            c["hinf_norm"],
            "not reproduced",
            f"Same design as the previous row ({chans}); the paper names neither the channels nor the "
            "objective, and no reading tried puts its point on the H2-vs-H∞ trade-off curve.",
        ),
        _row(
            "mixed_step_final_value",
            c["step_30s"],
            "not reproduced",
            f"30-s step values of all stable searched designs lie in "
            f"[{'≈ 0' if lo < 1e-3 else shown(lo)}, {shown(hi)}]; none is within "
            "0.05 of the paper's. With unity feedback around an integrating plant every stable loop "
            "settles at exactly 1 m; 1.5 m would need a DC loop gain of −3, i.e. an unstable loop.",
        ),
    ]


def headline_table(study: StudyParameters):
    """The intro's short version of the reproduction table: the core numbers of Section 6.

    Returns
    -------
    pandas.DataFrame
        Columns ``quantity``, ``paper``, ``this study``, ``status`` (strings, digits from
        :mod:`auvlib.digits`), with γ_opt as its own row (the paper reports one γ).
    """
    import pandas as pd

    t = reproduction_table(study, include_mixed=False, include_robust=False)
    r = core_results(study)
    rows = [
        {"quantity": "optimal H∞ level γ_opt", "paper": "—", "this study": shown(r["hinf"].gamma_opt), "status": "—"}
    ]
    for _, row in t.iterrows():
        integer = row["key"] == "hinf_controller_order"
        rows.append(
            {
                "quantity": row["quantity"],
                "paper": f"{row['paper']:g}",
                "this study": f"{row['reproduced']:.0f}" if integer else shown(row["reproduced"]),
                "status": row["status"],
            }
        )
    return pd.DataFrame(rows)
