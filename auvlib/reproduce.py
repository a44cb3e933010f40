"""The reproduction table: each number of the paper's Section 6 against the study.

Paper values are read from ``data/paper_values.json``; every reproduced value
is computed here when the table is built.
"""

from __future__ import annotations

import copy
import math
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
            f"γ_opt = {shown(d.gamma_opt)} (bisection, ε = {d.shift:g}); the paper's γ is "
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
    """The intro's short version of the reproduction report: the core numbers of Section 6.

    Returns
    -------
    pandas.DataFrame
        The columns of :func:`report_table` without ``Reading`` and ``Where``, for
        γ_opt, γ, the controller order, the H2 norm and the frequency of the |S| peak
        (the rows that need neither the uncertainty analysis nor the mixed search).
    """
    import pandas as pd

    t = reproduction_table(study, include_mixed=False, include_robust=False)
    rows = {r["key"]: r for r in t.to_dict("records")}
    rows["hinf_gamma_opt"] = _gamma_opt_row(study)
    keys = ("hinf_gamma_opt", "hinf_gamma", "hinf_controller_order", "h2_norm", "sensitivity_peak_frequency")
    return pd.DataFrame([_display_row(study, {**rows[k], "reading": "", "section": SECTIONS[k]}) for k in keys]).drop(
        columns=["Reading", "Where"]
    )


# --------------------------------------------------------------------------- the report
#: Where the book computes each row: (chapter, MyST label of the section).
SECTIONS = {
    "hinf_gamma_opt": ("mixed_sensitivity", "sec-gamma"),
    "hinf_gamma": ("mixed_sensitivity", "sec-gamma"),
    "hinf_controller_order": ("mixed_sensitivity", "sec-reduction"),
    "hinf_norm_below_one": ("mixed_sensitivity", "sec-verification"),
    "disturbance_rejection": ("mixed_sensitivity", "sec-verification"),
    "input_disturbance": ("beyond", "sec-input-disturbance"),
    "set_point_tracking": ("results", "sec-fig4"),
    "uncertain_loops_stable": ("robustness", "sec-robust-stability"),
    "sensitivity_peak_frequency": ("results", "sec-fig6"),
    "worst_sensitivity_peak_frequency": ("results", "sec-fig7"),
    "fig8_hump": ("results", "sec-fig8"),
    "h2_norm": ("results", "sec-fig9"),
    "h2_overshoot": ("results", "sec-fig9"),
    "h2_oscillation": ("results", "sec-fig9"),
    "fig11_pitch": ("results", "sec-fig11"),
    "mixed_h2_norm": ("mixed_h2hinf", "sec-search"),
    "mixed_hinf_norm": ("mixed_h2hinf", "sec-search"),
    "mixed_step_final_value": ("mixed_h2hinf", "sec-fig10"),
    "mixed_no_oscillation": ("mixed_h2hinf", "sec-fig10"),
}

#: Order of the report's rows: Section 6 as the paper reads, claim by claim.
ROW_ORDER = tuple(SECTIONS)

#: Status → symbol of the report's badge.
STATUS_SYMBOL = {"reproduced": "✔", "explained": "≈", "not reproduced": "✘"}


def claims() -> dict:
    """The qualitative claims of Section 6 with their readings (``data/claims.json``)."""
    from .params import _read_json

    return {k: v for k, v in _read_json("claims.json").items() if not k.startswith("_")}


def direction_reversals(y, swing: float) -> list[float]:
    """Values at which ``y`` turns round, counting only swings larger than ``swing``.

    A response that creeps to its final value reverses zero times; one overshoot and
    return is one reversal; an oscillation before settling is two or more.
    """
    turns, extreme, direction = [], float(y[0]), 0
    for v in map(float, y):
        if direction >= 0 and v < extreme - swing:
            if direction > 0:
                turns.append(extreme)
            direction, extreme = -1, v
        elif direction <= 0 and v > extreme + swing:
            if direction < 0:
                turns.append(extreme)
            direction, extreme = 1, v
        elif (direction >= 0 and v > extreme) or (direction <= 0 and v < extreme):
            extreme = v
    return turns


def local_maxima(omega, mag, low: float, high: float) -> list[float]:
    """Frequencies in [low, high] at which ``mag`` has a strict local maximum."""
    import numpy as np

    w, m = np.asarray(omega, float), np.asarray(mag, float)
    i = np.nonzero((m[1:-1] > m[:-2]) & (m[1:-1] > m[2:]))[0] + 1
    return [float(w[k]) for k in i if low <= w[k] <= high]


def closest_mixed_design(study: StudyParameters):
    """Recompute the searched mixed H2/H∞ design closest to the paper's norms (Fig. 10)."""
    import math

    from .mixed import mixed_design

    best = mixed_results(study)["closest_measured"]
    limit = best["gamma_limit"]
    return mixed_design(
        study.plant(),
        study.weights(),
        hinf_channels=tuple(best["hinf_channels"].split("+")),
        h2_channels=tuple(best["h2_channels"].split("+")),
        objective=best["objective"],
        alpha=best["alpha"],
        beta=best["beta"],
        gamma_bound=None if limit is None or math.isnan(limit) else limit,
    )


@cache
def qualitative_results(study: StudyParameters) -> dict:
    """The measurements behind the qualitative rows (nominal steps, W1 S, fin bias, σ(S), pitch)."""
    import control as ct
    import numpy as np

    from .analysis import closed_loop_step, magnitude, step_metrics
    from .loops import loop_functions
    from .norms import hinf_norm
    from .simulate import simulate_loop

    c = claims()
    r = core_results(study)
    plant = study.plant_ss()
    hinf, h2 = r["hinf"], r["h2"]
    steps = {
        "hinf": closed_loop_step(hinf.K, plant, t_final=c["set_point_tracking"]["horizon_s"]),
        "h2": closed_loop_step(h2.K, plant, t_final=c["h2_oscillation"]["horizon_s"]),
        "mixed": closed_loop_step(closest_mixed_design(study).K, plant, t_final=c["mixed_no_oscillation"]["horizon_s"]),
    }
    metrics = {k: step_metrics(s["t"], s["z"], s["u"]) for k, s in steps.items()}
    reversals = {
        "hinf": direction_reversals(steps["hinf"]["z"], c["h2_oscillation"]["swing_pct"] / 100),
        "h2": direction_reversals(steps["h2"]["z"], c["h2_oscillation"]["swing_pct"] / 100),
        "mixed": direction_reversals(steps["mixed"]["z"], c["mixed_no_oscillation"]["swing_pct"] / 100),
    }
    L = loop_functions(hinf.plant, hinf.K)
    w1s, w1s_freq = hinf_norm(ct.ss(study.weights().W1) * L.S)
    bias = c["input_disturbance"]
    dist = simulate_loop(
        hinf.K,
        reference=0.0,
        input_disturbance=np.radians(bias["bias_deg"]),
        t_final=bias["horizon_s"],
        plant_ss=plant,
    )
    hump = c["fig8_hump"]
    omega = np.logspace(np.log10(hump["low_rad_s"]) - 1, np.log10(hump["high_rad_s"]) + 1, 2001)
    humps = local_maxima(omega, magnitude(L.S, omega), hump["low_rad_s"], hump["high_rad_s"])
    theta = np.degrees(steps["hinf"]["theta"])
    return {
        "steps": steps,
        "metrics": metrics,
        "reversals": reversals,
        "w1s_norm": w1s,
        "w1s_frequency": w1s_freq,
        "closed_loop_stable": r["hinf_verification"].closed_loop_stable,
        "bias_error": float(abs(dist["z"][-1])),
        "humps": humps,
        "S_at_paper_frequency": r["S_at_paper_frequency"],
        "max_pitch_deg": float(np.max(np.abs(theta))),
        "final_pitch_deg": float(abs(theta[-1])),
    }


def _claim_row(key, reproduced, passed, text, explanation, status=None):
    c = claims()[key]
    reading = c["reading"].format(**{k: v for k, v in c.items() if not isinstance(v, str)})
    return {
        "key": key,
        "quantity": f"“{c['quote']}”",
        "where": c["where"],
        "paper": float("nan"),
        "reproduced": reproduced,
        "rel_difference": float("nan"),
        "status": status or ("reproduced" if passed else "not reproduced"),
        "explanation": explanation,
        "unit": "",
        "reading": reading,
        "reproduced_text": text,
    }


def _claim_rows(study):
    """One row per qualitative claim of Section 6, each with its measurable reading."""
    q = qualitative_results(study)
    c = claims()
    m, rev = q["metrics"], q["reversals"]
    track = c["set_point_tracking"]
    ok_track = (
        m["hinf"].overshoot <= track["max_overshoot_pct"] and abs(m["hinf"].final_value - 1) <= track["band_pct"] / 100
    )
    bias = c["input_disturbance"]
    hump = c["fig8_hump"]
    pitch = c["fig11_pitch"]
    levels = pitch["final_deg"] >= q["final_pitch_deg"]
    small = q["max_pitch_deg"] <= pitch["max_deg"]
    return {
        "set_point_tracking": _claim_row(
            "set_point_tracking",
            m["hinf"].final_value,
            ok_track,
            f"overshoot {shown(m['hinf'].overshoot)} %, z({track['horizon_s']:g} s) = {shown(m['hinf'].final_value)} m",
            "The depth rises fast and overshoots, then creeps: the controller's zero near −ε "
            "cancels the integrator, so the loop acts like a type-0 loop whose residual error "
            "decays with the time constant 1/ε. At the end of the paper's plot the depth is "
            f"still {shown(abs(1 - m['hinf'].final_value) * 100)} % short of the set point.",
        ),
        "disturbance_rejection": _claim_row(
            "disturbance_rejection",
            q["w1s_norm"],
            q["w1s_norm"] < 1 and q["closed_loop_stable"],
            f"‖W1 S‖∞ = {shown(q['w1s_norm'])}, loop stable",
            "The design requirement holds: |W1 S| stays below one at every frequency and all "
            "four loop transfer functions are stable. It is the only disturbance requirement "
            "the paper states.",
        ),
        "input_disturbance": _claim_row(
            "input_disturbance",
            q["bias_error"],
            q["bias_error"] < bias["tolerance_m"],
            f"{shown(q['bias_error'])} m after {bias['horizon_s']:g} s",
            "A disturbance entering with the fin is not rejected: the near-cancelled integrator "
            "leaves a closed-loop pole at about −ε that S and T do not see but GS does, so a "
            "constant fin bias is removed only over hours.",
        ),
        "h2_overshoot": _claim_row(
            "h2_overshoot",
            m["h2"].overshoot,
            m["h2"].overshoot > m["hinf"].overshoot,
            f"H2 {shown(m['h2'].overshoot)} %, H∞ {shown(m['hinf'].overshoot)} %",
            "The H2 (LQG) loop overshoots more than the H∞ loop, as the paper says.",
        ),
        "h2_oscillation": _claim_row(
            "h2_oscillation",
            float(len(rev["h2"])),
            len(rev["h2"]) > len(rev["hinf"]),
            f"H2 {len(rev['h2'])} reversals, H∞ {len(rev['hinf'])}",
            "The H2 step swings back and forth before it creeps towards 1 m; the H∞ step "
            "overshoots and returns once. Both creep afterwards (the cancelled integrator).",
        ),
        "fig8_hump": _claim_row(
            "fig8_hump",
            float(len(q["humps"])),
            bool(q["humps"]),
            f"{len(q['humps'])} local maxima of σ(S) in [{hump['low_rad_s']:g}, {hump['high_rad_s']:g}] rad/s",
            "σ(S) has its one hump near 10 rad/s (the |S| peak of Figs 6–7); between "
            f"{hump['low_rad_s']:g} and {hump['high_rad_s']:g} rad/s it tends monotonically to "
            f"one (|S| = {shown(q['S_at_paper_frequency'])} at 10² rad/s).",
        ),
        "fig11_pitch": _claim_row(
            "fig11_pitch",
            q["max_pitch_deg"],
            levels and small,
            f"max |θ| = {shown(q['max_pitch_deg'])}°, |θ({pitch['horizon_s']:g} s)| "
            f"{'<' if levels else '≥'} {pitch['final_deg']:g}°",
            "The pitch returns to level, as a depth change needs. Its excursion on the way is "
            "far outside the small-angle range of the linear model: it is driven by a fin "
            f"command of up to {shown(math.degrees(m['hinf'].peak_control))}°. What a "
            "real vehicle with a ±15° stern plane does is the subject of the chapter Beyond the paper.",
            status="explained" if levels and not small else None,
        ),
        "mixed_no_oscillation": _claim_row(
            "mixed_no_oscillation",
            float(len(rev["mixed"])),
            not rev["mixed"],
            f"{len(rev['mixed'])} reversal(s), overshoot {shown(m['mixed'].overshoot)} %",
            "The closest searched mixed design overshoots and returns, like the H∞ design. "
            "The paper's mixed design is not reproduced (rows above), so this reading is of "
            "the closest design found.",
        ),
    }


def _gamma_opt_row(study):
    d = core_results(study)["hinf"]
    row = _row(
        "hinf_gamma_opt",
        d.gamma_opt,
        "explained",
        f"Bisection on the Riccati conditions (ε = {d.shift:g}) gives γ_opt = "
        f"{shown(d.gamma_opt)}. The paper reports a single γ and calls it optimal; it lies "
        "above γ_opt, where a γ-iteration stopped by a tolerance ends.",
    )
    row["paper"] = float("nan")
    return row


def report_rows(study: StudyParameters):
    """All rows of the reproduction report, numbered and qualitative, in Section 6's order.

    Returns
    -------
    pandas.DataFrame
        The columns of :func:`reproduction_table`, plus ``unit``, ``reading`` (the
        measurable reading of a qualitative claim), ``reproduced_text`` and
        ``section`` (chapter and label of the section that computes the row).
    """
    import pandas as pd

    numbered = {r["key"]: r for r in reproduction_table(study).to_dict("records")}
    numbered["hinf_gamma_opt"] = _gamma_opt_row(study)
    rows = {**numbered, **_claim_rows(study)}
    out = []
    for key in ROW_ORDER:
        row = dict(rows[key])
        pv = paper_values().get(key, {})
        row["unit"] = pv.get("unit", row.get("unit", ""))
        row.setdefault("reading", "")
        row.setdefault("reproduced_text", "")
        row["section"] = SECTIONS[key]
        out.append(row)
    return pd.DataFrame(out)


def _number(key, value):
    import math

    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    if key == "hinf_controller_order":
        return f"{value:.0f}"
    if key == "uncertain_loops_stable":
        return f"{value:.0%}"
    return shown(value)


def _paper_number(key, value):
    """The paper's value as the paper prints it (data, not a computed number)."""
    import math

    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    return f"{value:.0%}" if key == "uncertain_loops_stable" else f"{value:g}"


def _display_row(study, r):
    import math

    qualitative = bool(r["reading"])
    if r["key"] == "hinf_controller_order":
        order = core_results(study)["hinf"].controller_order
        ours = f"{order} (central), {_number(r['key'], r['reproduced'])} reduced"
    else:
        ours = r.get("reproduced_text") or _number(r["key"], r["reproduced"])
    rel = r["rel_difference"]
    label = r["quantity"] if qualitative else paper_values()[r["key"]]["label"]
    return {
        "Claim": label[0].upper() + label[1:] if label[0].islower() else label,
        "Reading": r["reading"] or "the number as printed",
        "Paper": "—" if qualitative else _paper_number(r["key"], r["paper"]),
        "This study": ours,
        "Unit": r.get("unit") or paper_values().get(r["key"], {}).get("unit") or "—",
        "Difference": "—" if math.isnan(rel) or r["status"] == "explained" else f"{rel:.2%}",
        "Status": f"{STATUS_SYMBOL[r['status']]} {r['status']}",
        "Where": r["where"],
        "Computed in": r["section"],
    }


def report_table(study: StudyParameters):
    """The reproduction report as a reader sees it: one row per claim of Section 6.

    Returns
    -------
    pandas.DataFrame
        Display strings: ``Claim``, ``Paper``, ``This study``, ``Unit``,
        ``Difference``, ``Status`` (symbol and word), ``Where`` (the paper's
        section or figure), ``Computed in`` (chapter and section label), in the
        order of Section 6. Styled for the book by :func:`styled_report`.
    """
    import pandas as pd

    return pd.DataFrame([_display_row(study, r) for r in report_rows(study).to_dict("records")])


def styled_report(table):
    """Style :func:`report_table` for HTML: no index, status badges, links to the sections."""
    from .tables import styled

    colours = {"✔": "#d4edda", "≈": "#fff3cd", "✘": "#f8d7da"}
    links = [f'<a href="{page}.html#{label}">{page.replace("_", " ")}</a>' for page, label in table["Computed in"]]
    shown_table = table.assign(**{"Computed in": links})
    if "Where" in shown_table:  # the paper's place under the claim, to keep the table narrow
        shown_table["Claim"] = [
            f'{c}<br><span style="font-size: 85%; color: #555">{w}</span>'
            for c, w in zip(shown_table["Claim"], shown_table.pop("Where"), strict=True)
        ]
    return styled(shown_table).map(lambda s: f"background-color: {colours[s[0]]}", subset=["Status"])


def report_explanations(study: StudyParameters) -> str:
    """The report's explanations as Markdown prose: one paragraph per row, in the table's order."""
    paragraphs = []
    for r in report_rows(study).to_dict("records"):
        page, label = r["section"]
        name = r["quantity"] if r["reading"] else paper_values()[r["key"]]["label"]
        paragraphs.append(
            f"**{STATUS_SYMBOL[r['status']]} {name}** ({r['where']}; computed in "
            f"{{ref}}`{page.replace('_', ' ')} <{label}>`). {r['explanation']}"
        )
    return "\n\n".join(paragraphs)
