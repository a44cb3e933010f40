"""The reproduction report: each number and claim of the paper's Section 6 against the study.

The report is built in two steps, so that every verdict is a function of numbers:

1. *Measurements* (:func:`measurements`): plain numbers measured on the design of the
   parameters ``study`` (the paper's in the main book, another set in a ``make rerun``
   variant). Nothing here reads the paper's default design.
2. *Rows* (:func:`rows_from_measurements`): each row's status and each sentence that
   states a conclusion are chosen from those numbers, the paper's value and the
   tolerance kept with it in ``data/paper_values.json`` or ``data/claims.json`` (each
   with its reason). A yes/no within the round-off margin of its threshold is
   *undecided* (:mod:`auvlib.base.verdict`), never guessed.

The tests feed step 2 made-up measurements and check that each verdict and sentence
follows them.
"""

from __future__ import annotations

import copy
import math
from functools import cache

from ..base.digits import shown
from ..base.params import _read_json, paper_values
from ..base.verdict import Status, below, both, frequency_factor, relative_difference, status_of
from .study import StudyParameters

# --------------------------------------------------------------------------- tolerances


def tolerance(key: str) -> dict:
    """The rule of the numbered row ``key`` (``data/paper_values.json``, its ``tolerance``)."""
    return paper_values()[key]["tolerance"]


def round_off(name: str) -> float:
    """A round-off margin of ``data/paper_values.json`` (``_round_off``): see its reason there."""
    return float(_read_json("paper_values.json")["_round_off"][name]["value"])


def claims() -> dict:
    """The qualitative claims of Section 6 with their readings (``data/claims.json``)."""
    return {k: v for k, v in _read_json("claims.json").items() if not k.startswith("_")}


def _margin(key: str) -> float:
    return float(claims()[key]["margin"]["value"])


def _stable(flag: bool, slowest_pole: float) -> bool | None:
    """Stability decided with the pole margin: a verdict that round-off cannot flip, or None."""
    decided = below(slowest_pole, 0.0, round_off("pole_abs"))
    return decided if decided is None or decided == bool(flag) else None


def _near(paper_frequency: float, frequency: float, near_factor: float) -> bool | None:
    """Whether ``frequency`` lies within ``near_factor`` of ``paper_frequency`` (log axis)."""
    factor = frequency_factor(paper_frequency, frequency)
    if math.isnan(factor):
        return None if math.isnan(float(frequency)) else False
    return below(math.log10(factor), math.log10(near_factor), math.log10(1 + round_off("frequency_rel")))


def _within_rtol(paper: float, measured: float, rtol: float, margin_rel: float) -> bool | None:
    return below(relative_difference(paper, measured), rtol, margin_rel)


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def decade(frequency: float) -> str:
    """The power of ten nearest to ``frequency`` on a log axis, e.g. ``'10¹'``."""
    return f"10{str(round(math.log10(frequency))).translate(_SUPERSCRIPT)}"


def _factor_words(paper: float, measured: float) -> str:
    """``'a factor 8.6 below'``: a frequency mismatch as a factor, never a percentage."""
    f = frequency_factor(paper, measured)
    return f"a factor {shown(f, 'fast')} {'below' if measured < paper else 'above'}"


def _pct(x: float) -> str:
    """A relative difference in percent, at the two digits every kernel computes."""
    return f"{shown(x * 100, 'fast')} %"


# --------------------------------------------------------------------------- measurements
@cache
def core_results(study: StudyParameters) -> dict:
    """Designs and measured numbers behind the H∞ and H2 rows, for the parameters ``study``.

    Computed once per parameter set and process. ``study`` is required: a chapter
    re-run with other weights must never fall back to the paper's design.
    """
    from ..control.analysis import magnitude, reduce_controller, sensitivity_peak
    from ..control.loops import loop_functions
    from ..control.norms import hinf_norm
    from ..control.verify import verify_design
    from .study import h2_design_for, hinf_design_for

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


@cache
def core_measurements(study: StudyParameters) -> dict:
    """The numbers of :func:`core_results` that the H∞ and H2 rows judge (plain floats)."""
    import control as ct

    from ..control.analysis import reduce_controller
    from ..control.verify import verify_design

    r = core_results(study)
    d, v, vh, vr = r["hinf"], r["hinf_verification"], r["h2_verification"], r["reduced_verification"]
    w_paper = paper_values()["sensitivity_peak_frequency"]["value"]
    loop_gain = abs(complex(ct.evalfr(ct.series(ct.ss(d.K), ct.ss(d.plant)), 1j * w_paper)))
    truncated_norm = float("nan")
    if v.controller_stable:  # balanced truncation needs a stable controller
        truncated = copy.copy(d)
        truncated.K = reduce_controller(d.K, d.controller_order - 1, "balanced-truncation")
        vt = verify_design(truncated)
        truncated_norm = vt.hinf_norm if vt.closed_loop_stable else math.inf
    den = ct.tf(d.plant).den[0][0]
    return {
        "gamma_opt": float(d.gamma_opt),
        "gamma": float(d.gamma),
        "shift": float(d.shift),
        "backoff": float(d.backoff),
        "hinf_norm": float(v.hinf_norm),
        "closed_loop_stable": bool(v.closed_loop_stable),
        "slowest_pole": float(v.slowest_pole),
        "controller_fastest_pole": float(v.controller_fastest_pole),
        "central_order": int(d.controller_order),
        "reduced_order": int(r["reduced"].K.nstates),
        "reduced_hinf_norm": float(vr.hinf_norm),
        "reduced_stable": bool(vr.closed_loop_stable),
        "reduced_slowest_pole": float(vr.slowest_pole),
        "truncated_hinf_norm": float(truncated_norm),
        "sensitivity_peak": float(r["sensitivity_peak"]),
        "sensitivity_peak_frequency": float(r["sensitivity_peak_frequency"]),
        "S_at_paper_frequency": float(r["S_at_paper_frequency"]),
        "loop_gain_at_paper_frequency": loop_gain,
        "ks_peak": float(r["ks_peak"]),
        "ks_peak_frequency": float(r["ks_peak_frequency"]),
        "h2_norm": float(vh.h2_norm),
        "h2_stable": bool(vh.closed_loop_stable),
        "h2_slowest_pole": float(vh.slowest_pole),
        "plant_integrates": bool(den[-1] == 0.0),
    }


@cache
def robust_results(study: StudyParameters) -> dict:
    """Uncertainty analysis of the H∞ controller of ``study`` (2000 samples, vertices, optimised worst case).

    The box is analysed at the speed of ``study``, with its controller.
    """
    from ..base.params import model_data
    from ..uncertain.robust import optimise_worst_sensitivity, sample_analysis, summarise, vertex_analysis

    K = core_results(study)["hinf"].K
    sampled = sample_analysis(K, samples=2000, seed=model_data()["seed"], speed=study.speed)
    cornered = vertex_analysis(K, speed=study.speed)
    worst = optimise_worst_sensitivity(K, speed=study.speed)
    abscissa = max(float(r.frame["spectral_abscissa"].max()) for r in (sampled, cornered))
    return {
        "samples": summarise(sampled),
        "vertices": summarise(cornered),
        "worst": worst,
        "max_spectral_abscissa": abscissa,
    }


def robust_measurements(study: StudyParameters) -> dict:
    """The numbers of :func:`robust_results` that the uncertainty rows judge."""
    r = robust_results(study)
    s, vx, w = r["samples"], r["vertices"], r["worst"]
    return {
        "samples": int(s["samples"]),
        "stable_fraction": float(s["stable_fraction"]),
        "vertices": int(vx["samples"]),
        "vertex_stable_fraction": float(vx["stable_fraction"]),
        "max_spectral_abscissa": float(r["max_spectral_abscissa"]),
        "worst_peak": float(w["peak"]),
        "worst_frequency": float(w["frequency"]),
        "worst_factors": dict(w["factors"]),
        "sample_worst_peak": float(s["worst_sensitivity_peak"]),
        "sample_worst_frequency": float(s["worst_sensitivity_frequency"]),
    }


@cache
def mixed_results(study: StudyParameters) -> dict:
    """The systematic search for the paper's mixed H2/H∞ design (:func:`auvlib.control.mixed.paper_mixed_search`).

    The summary of :func:`auvlib.control.mixed.summarise_paper_search`, plus ``step_values``
    (30-s step values of the exactly stable searched designs) and ``front_pairs`` (the
    number of channel pairs whose trade-off front was computed at the paper's γ).
    """
    from ..control.mixed import paper_mixed_search

    return mixed_summary(paper_mixed_search(study.plant(), study.weights()))


def mixed_summary(search) -> dict:
    """:func:`mixed_results` of a search already made (:func:`auvlib.control.mixed.paper_mixed_search`)."""
    from ..control.mixed import summarise_paper_search

    out = summarise_paper_search(search)
    out["step_values"] = [float(x) for x in search[search["exact_stable"].astype(bool)]["step_30s"]]
    out["front_pairs"] = int((search["kind"] == "min_h2@paper").sum())
    return out


def mixed_measurements(study: StudyParameters, search=None) -> dict:
    """The numbers of :func:`mixed_results` (or of ``search``, when given) that the mixed rows judge."""
    m = mixed_results(study) if search is None else mixed_summary(search)
    c = m["closest_measured"]
    return {
        "closest": {k: c[k] for k in ("hinf_channels", "h2_channels", "objective", "h2_norm", "hinf_norm", "step_30s")},
        "unreachable_h2_channels": list(m["unreachable_h2_channels"]),
        "front_below_paper": list(m["front_below_paper"]),
        "front_pairs": int(m["front_pairs"]),
        "step_values": list(m["step_values"]),
    }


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
    from ..control.mixed import mixed_design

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
def qualitative_results(study: StudyParameters, with_mixed: bool = True) -> dict:
    """The measurements behind the qualitative rows (nominal steps, W1 S, fin bias, σ(S), pitch).

    ``with_mixed=False`` leaves out the step of the closest mixed design (it needs the
    mixed search of :func:`closest_mixed_design`), for a chapter that reads only the other rows.

    ``reversal_counts[name]`` counts the direction reversals of a step at the reading's
    swing minus, at and plus its margin (``data/claims.json``), so that a swing that
    round-off could count either way shows as two different counts.
    """
    import control as ct
    import numpy as np

    from ..control.analysis import closed_loop_step, magnitude, step_metrics
    from ..control.loops import loop_functions
    from ..control.norms import hinf_norm
    from ..control.simulate import simulate_loop

    c = claims()
    r = core_results(study)
    plant = study.plant_ss()
    hinf, h2 = r["hinf"], r["h2"]
    steps = {
        "hinf": closed_loop_step(hinf.K, plant, t_final=c["set_point_tracking"]["horizon_s"]),
        "h2": closed_loop_step(h2.K, plant, t_final=c["h2_oscillation"]["horizon_s"]),
    }
    if with_mixed:
        K = closest_mixed_design(study).K
        steps["mixed"] = closed_loop_step(K, plant, t_final=c["mixed_no_oscillation"]["horizon_s"])
    metrics = {k: step_metrics(s["t"], s["z"], s["u"]) for k, s in steps.items()}
    reading = {"hinf": "h2_oscillation", "h2": "h2_oscillation", "mixed": "mixed_no_oscillation"}
    reversals, counts = {}, {}
    for k, claim in ((k, v) for k, v in reading.items() if k in steps):
        swing, margin = c[claim]["swing_pct"], c[claim]["margin"]["value"]
        reversals[k] = direction_reversals(steps[k]["z"], swing / 100)
        counts[k] = tuple(
            len(direction_reversals(steps[k]["z"], s / 100)) for s in (swing - margin, swing, swing + margin)
        )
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
    maxima = local_maxima(omega, magnitude(L.S, omega), omega[0], omega[-1])
    theta = np.degrees(steps["hinf"]["theta"])
    return {
        "steps": steps,
        "metrics": metrics,
        "reversals": reversals,
        "reversal_counts": counts,
        "w1s_norm": w1s,
        "w1s_frequency": w1s_freq,
        "closed_loop_stable": r["hinf_verification"].closed_loop_stable,
        "bias_error": float(abs(dist["z"][-1])),
        "sigma_maxima": maxima,
        "sigma_grid": (float(omega[0]), float(omega[-1])),
        "humps": [w for w in maxima if hump["low_rad_s"] <= w <= hump["high_rad_s"]],
        "S_at_paper_frequency": r["S_at_paper_frequency"],
        "max_pitch_deg": float(np.max(np.abs(theta))),
        "final_pitch_deg": float(abs(theta[-1])),
    }


def claim_measurements(study: StudyParameters, with_mixed: bool = True) -> dict:
    """The numbers of :func:`qualitative_results` that the qualitative rows judge."""
    q = qualitative_results(study, with_mixed)
    m = q["metrics"]
    return {
        "overshoot": {k: float(v.overshoot) for k, v in m.items()},
        "final_value": {k: float(v.final_value) for k, v in m.items()},
        "peak_control": float(m["hinf"].peak_control),
        "reversal_counts": {k: tuple(v) for k, v in q["reversal_counts"].items()},
        "w1s_norm": float(q["w1s_norm"]),
        "w1s_frequency": float(q["w1s_frequency"]),
        "bias_error": float(q["bias_error"]),
        "sigma_maxima": list(q["sigma_maxima"]),
        "sigma_grid": tuple(q["sigma_grid"]),
        "max_pitch_deg": float(q["max_pitch_deg"]),
        "final_pitch_deg": float(q["final_pitch_deg"]),
    }


def measurements(study: StudyParameters, robust: bool = True, mixed: bool = True, qualitative: bool = True) -> dict:
    """Everything the report judges, measured on the design of ``study``.

    Returns
    -------
    dict
        ``core`` (:func:`core_measurements`) and, when asked for, ``robust``,
        ``mixed`` and ``claims`` (:func:`robust_measurements`,
        :func:`mixed_measurements`, :func:`claim_measurements`): plain numbers,
        the only input of :func:`rows_from_measurements`.
    """
    out = {"core": core_measurements(study)}
    if robust:
        out["robust"] = robust_measurements(study)
    if mixed:
        out["mixed"] = mixed_measurements(study)
    if qualitative:
        out["claims"] = claim_measurements(study)
    return out


# --------------------------------------------------------------------------- numbered rows
def _row(key, measured, status, explanation, **extra):
    pv = paper_values()[key]
    return {
        "key": key,
        "quantity": pv["quantity"],
        "where": pv["where"],
        "paper": pv["value"] if pv["value"] is not None else float("nan"),
        "measured": measured,
        "rel_difference": relative_difference(pv["value"], measured),
        "status": status,
        "explanation": explanation,
        **extra,
    }


def gamma_opt_row(core: dict) -> dict:
    """γ_opt against the γ the paper calls optimal (rule: ``hinf_gamma_opt`` tolerance)."""
    tol = tolerance("hinf_gamma_opt")
    paper = paper_values()[tol["compared_with"]]["value"]
    g = core["gamma_opt"]
    margin = round_off("norm_rel") * g
    gap = paper - g
    rounds = below(abs(gap), tol["printed_half_unit"], margin)
    explained = both(below(-gap, 0.0, margin), below(gap, tol["band_above_rel"] * g, margin))
    status = status_of(rounds, explained)
    head = f"Bisection on the Riccati conditions (ε = {core['shift']:g}) gives γ_opt = {shown(g)}."
    band = _pct(tol["band_above_rel"])
    if status is Status.REPRODUCED:
        why = f"It rounds to the paper's γ = {paper:g}: the paper's γ is the optimum, as the paper says."
    elif status is Status.EXPLAINED:
        why = (
            f"The paper calls its γ = {paper:g} optimal; it lies {_pct(gap / g)} above γ_opt, within the "
            f"{band} at which MATLAB's γ-iteration stops by default: where such an iteration ends, not the optimum."
        )
    elif status is Status.UNDECIDED:
        why = f"The paper's γ = {paper:g} lies within round-off of an edge of the rule; undecided."
    elif gap < 0:
        why = (
            f"The paper's γ = {paper:g} lies {_pct(-gap / g)} below γ_opt: no controller reaches a level "
            "below the optimum, so it is not a level of this design."
        )
    else:
        why = (
            f"The paper's γ = {paper:g} lies {_pct(gap / g)} above γ_opt, more than the {band} at which a "
            "γ-iteration stops: it is not the optimum of this design."
        )
    return _row("hinf_gamma_opt", g, status, f"{head} {why}")


def _gamma_row(core):
    tol = tolerance("hinf_gamma")
    paper = paper_values()["hinf_gamma"]["value"]
    holds = _within_rtol(paper, core["gamma"], tol["rtol"], round_off("norm_rel"))
    rel = relative_difference(paper, core["gamma"])
    verdict = {
        True: f"within the {_pct(tol['rtol'])} tolerance of the paper's γ",
        False: f"{_pct(rel)} from the paper's γ, outside the {_pct(tol['rtol'])} tolerance",
        None: f"within round-off of the {_pct(tol['rtol'])} tolerance of the paper's γ; undecided",
    }[holds]
    return _row(
        "hinf_gamma",
        core["gamma"],
        status_of(holds),
        f"The study designs at γ = {core['backoff']:g}·γ_opt = {shown(core['gamma'])}, {verdict}; verified "
        f"‖CL‖∞ = {shown(core['hinf_norm'])} on the exact plant. The γ_opt row says where the paper's γ lies.",
    )


def _order_row(core):
    tol = tolerance("hinf_controller_order")
    paper = int(paper_values()["hinf_controller_order"]["value"])
    central, reduced = core["central_order"], core["reduced_order"]
    norm = core["reduced_hinf_norm"]
    meets = both(below(norm, 1.0, round_off("norm_rel")), _stable(core["reduced_stable"], core["reduced_slowest_pole"]))
    in_band = 0 < central - paper <= tol["order_band"] and reduced == paper
    status = status_of(central == paper, both(in_band, meets) if in_band else False)
    text = f"The central controller has {central} states (= order of the generalised plant)"
    if central == paper:
        text += ", the paper's order."
    else:
        eq16 = {True: "< 1, eq. 16 still met", False: "≥ 1, eq. 16 violated", None: "within round-off of 1, undecided"}
        text += (
            f", the paper's has {paper}. Setting its fastest pole ({shown(core['controller_fastest_pole'], 'fast')} "
            f"rad/s) to steady state leaves {reduced} states with ‖CL‖∞ = {shown(norm)} ({eq16[meets]})"
        )
        t = core["truncated_hinf_norm"]
        if math.isfinite(t):
            kept = "also keeps" if t < 1 else "does not keep"
            text += f"; balanced truncation to the same order {kept} ‖CL‖∞ < 1 ({shown(t, 'controller')})"
        text += {
            Status.EXPLAINED: ": a controller of the paper's order that meets eq. 16 exists, which the paper "
            "may have reported.",
            Status.UNDECIDED: ".",
        }.get(status, ": no controller of the paper's order meeting eq. 16 is found this way.")
    return _row("hinf_controller_order", float(reduced), status, text)


def _norm_row(core):
    stable = _stable(core["closed_loop_stable"], core["slowest_pole"])
    below_one = below(core["hinf_norm"], 1.0, round_off("norm_rel"))
    holds = both(below_one, stable)
    relation = {True: "< 1", False: "≥ 1", None: "within round-off of 1"}[below_one]
    loop = {True: "a stable loop", False: "an unstable loop", None: "a loop whose stability round-off decides"}[stable]
    verdict = {True: "eq. 16 holds", False: "eq. 16 does not hold", None: "undecided"}[holds]
    row = _row(
        "hinf_norm_below_one",
        core["hinf_norm"],
        status_of(holds),
        f"Measured ‖[W1 S; W2 KS; W3 T]‖∞ = {shown(core['hinf_norm'])} {relation} with {loop} on the exact "
        f"plant: {verdict} (the paper states only that the norm is below one; the row compares with the bound 1).",
    )
    row["rel_difference"] = float("nan")
    return row


def _sensitivity_peak_row(core):
    paper = paper_values()["sensitivity_peak_frequency"]["value"]
    w, ms = core["sensitivity_peak_frequency"], core["sensitivity_peak"]
    near = _near(paper, w, tolerance("sensitivity_peak_frequency")["near_factor"])
    text = f"The nominal |S| peaks at {shown(w)} rad/s (‖S‖∞ = {shown(ms)})"
    if near is True:
        text += f", near {decade(paper)} rad/s, as the paper says."
    elif near is None:
        text += f", within round-off of half a decade from {decade(paper)} rad/s; undecided."
    else:
        text += f", near {decade(w)} rad/s: {_factor_words(paper, w)} the paper's {decade(paper)} rad/s."
    s, gain = core["S_at_paper_frequency"], core["loop_gain_at_paper_frequency"]
    text += f" At the paper's frequency |S| = {shown(s)}"
    if near is not True and gain < 1:
        text += f" (the loop gain has rolled off to |L| = {shown(gain, 'controller')}), so there is no peak there"
    text += (
        f". The control sensitivity KS peaks at {shown(core['ks_peak_frequency'], 'controller')} rad/s "
        f"(‖KS‖∞ = {shown(core['ks_peak'], 'controller')})."
    )
    return _row("sensitivity_peak_frequency", w, status_of(near), text)


def _h2_row(core):
    paper = paper_values()["h2_norm"]["value"]
    tol = tolerance("h2_norm")
    holds = both(_within_rtol(paper, core["h2_norm"], tol["rtol"], round_off("norm_rel")), core["h2_stable"])
    verdict = {
        True: f"within {_pct(tol['rtol'])} of the paper's",
        False: f"{_pct(relative_difference(paper, core['h2_norm']))} from the paper's, outside the "
        f"{_pct(tol['rtol'])} tolerance",
        None: f"within round-off of the {_pct(tol['rtol'])} tolerance; undecided",
    }[holds]
    return _row(
        "h2_norm",
        core["h2_norm"],
        status_of(holds),
        "H2-optimal controller (SLICOT sb10hd) on the same generalised plant; closed-loop H2 norm measured by "
        f"a Lyapunov equation on the exact plant: {shown(core['h2_norm'])}, {verdict}.",
    )


def _robust_rows(rob, core):
    """Rows of the uncertainty claims of Section 6 (Figs 5 and 7)."""
    all_stable = rob["stable_fraction"] == 1.0 and rob["vertex_stable_fraction"] == 1.0
    abscissa = rob["max_spectral_abscissa"]
    stable = _stable(all_stable, abscissa)
    n_unstable = round((1 - rob["stable_fraction"]) * rob["samples"])
    verdict = {
        True: "every loop is stable, as the paper says",
        False: f"{n_unstable} of the samples give an unstable loop: the claim does not hold for this design",
        None: "the least stable pole lies within round-off of the imaginary axis: undecided",
    }[stable]
    stable_row = _row(
        "uncertain_loops_stable",
        rob["stable_fraction"],
        status_of(stable),
        f"Stable fraction of {rob['samples']} random samples: {rob['stable_fraction']:.4g}; of the "
        f"{rob['vertices']} vertices: {rob['vertex_stable_fraction']:.4g} (batched closed-loop eigenvalues); the "
        f"largest real part of a closed-loop pole is {shown(abscissa, 'fast')} rad/s: {verdict}.",
    )
    paper = paper_values()["worst_sensitivity_peak_frequency"]["value"]
    near_factor = tolerance("worst_sensitivity_peak_frequency")["near_factor"]
    w = rob["worst_frequency"]
    finite = math.isfinite(rob["worst_peak"]) and math.isfinite(w)
    near = _near(paper, w, near_factor) if finite else False
    text = f"Worst case over the box by multi-start optimisation: ‖S‖∞ = {shown(rob['worst_peak'])}"
    if finite:
        text += (
            f" at {shown(w, 'controller')} rad/s (largest of {rob['samples']} samples: "
            f"{shown(rob['sample_worst_peak'])} at "
            f"{shown(rob['sample_worst_frequency'], 'controller')} rad/s), reached at factors "
            + ", ".join(f"{k} × {v:.3g}" for k, v in rob["worst_factors"].items())
            + ". "
        )
        nominal = core["sensitivity_peak_frequency"]
        like = _near(nominal, w, near_factor)
        where = {
            True: f"like the nominal one ({shown(nominal)} rad/s)",
            False: f"where the nominal one is at {shown(nominal)} rad/s",
            None: f"about half a decade from the nominal one ({shown(nominal)} rad/s)",
        }[like]
        if near is True:
            text += f"The worst-case peak is near {decade(paper)} rad/s, as the paper says, {where}."
        elif near is None:
            text += f"The worst-case peak is within round-off of half a decade from {decade(paper)} rad/s; undecided."
        else:
            text += (
                f"The worst-case peak is near {decade(w)} rad/s, {_factor_words(paper, w)} the paper's "
                f"{decade(paper)} rad/s, {where}."
            )
    else:
        text += ": a loop in the box is unstable, so the worst-case peak has no frequency."
    return [stable_row, _row("worst_sensitivity_peak_frequency", w, status_of(near), text)]


def _mixed_norms_hold(mix) -> tuple[bool | None, bool | None]:
    """Whether the closest searched design reproduces the paper's two norm and infinity norm."""
    c, margin = mix["closest"], round_off("lmi_rel")
    return tuple(
        _within_rtol(paper_values()[k]["value"], c[n], tolerance(k)["rtol"], margin)
        for k, n in (("mixed_h2_norm", "h2_norm"), ("mixed_hinf_norm", "hinf_norm"))
    )


def _mixed_rows(mix):
    """Rows of the mixed H2/H∞ design (Section 6, Fig. 10)."""
    c = mix["closest"]
    pv = paper_values()
    chans = f"H∞ channel {c['hinf_channels']}, H2 channel {c['h2_channels']}, objective {c['objective']}"
    h2_holds, hinf_holds = _mixed_norms_hold(mix)

    def verdict(key, holds, measured):
        rtol = _pct(tolerance(key)["rtol"])
        return {
            True: f"within {rtol} of the paper's",
            False: f"{_pct(relative_difference(pv[key]['value'], measured))} from the paper's",
            None: f"within round-off of the {rtol} tolerance; undecided",
        }[holds]

    h2_text = (
        f"Closest of the searched designs to the paper's (two norm, infinity norm) point: {chans}, measured "
        f"‖T2‖2 = {shown(c['h2_norm'])}, {verdict('mixed_h2_norm', h2_holds, c['h2_norm'])}."
    )
    unreachable, front = mix["unreachable_h2_channels"], mix["front_below_paper"]
    if unreachable:
        h2_text += (
            f" With H2 channels {', '.join(unreachable)} the pure-H2 optimum alone is above the paper's two norm, "
            "so no design reaches it."
        )
    if front:
        h2_text += (
            f" For {len(front)} of the {mix['front_pairs']} channel pairs the optimal trade-off at the paper's γ "
            "has a smaller two norm than the paper's: there its point is feasible but not optimal."
        )
    hinf_text = (
        f"Same design as the previous row ({chans}): ‖T∞‖∞ = {shown(c['hinf_norm'])}, "
        f"{verdict('mixed_hinf_norm', hinf_holds, c['hinf_norm'])}. The paper names neither the channels nor the "
        "objective; "
        + (
            "this reading reproduces both of its norms."
            if both(h2_holds, hinf_holds)
            else "no searched reading reproduces both of its norms."
        )
    )
    paper_step, atol = pv["mixed_step_final_value"]["value"], tolerance("mixed_step_final_value")["atol"]
    margin = round_off("lmi_rel") * abs(paper_step)
    step_holds = below(abs(c["step_30s"] - paper_step), atol, margin)
    values = mix["step_values"]
    near = [v for v in values if below(abs(v - paper_step), atol, margin) is not False]
    # only the largest value is printed: the smallest belongs to a design whose slow pole sits at
    # the regularised integrator, and its 30-s value moves in the second digit between BLAS kernels
    step_text = (
        f"The closest design's step is at {shown(c['step_30s'], 'controller')} m after 30 s. Of the "
        f"30-s step values of all {len(values)} stable searched designs the largest is "
        f"{shown(max(values))} m; "
        + (f"{len(near)} within" if near else "none is within")
        + f" {atol:g} m of the paper's {paper_step:g} m."
    )
    if mix.get("plant_integrates", True) and paper_step != 1:
        dc = paper_step / (1 - paper_step)
        step_text += (
            " With unity feedback around an integrating plant every stable loop settles at exactly 1 m; "
            f"{paper_step:g} m would need a DC loop gain of {dc:g}" + (", i.e. an unstable loop." if dc < 0 else ".")
        )
    return [
        _row("mixed_h2_norm", c["h2_norm"], status_of(h2_holds), h2_text),
        _row("mixed_hinf_norm", c["hinf_norm"], status_of(hinf_holds), hinf_text),
        _row("mixed_step_final_value", c["step_30s"], status_of(step_holds), step_text),
    ]


def numbered_rows(m: dict) -> list[dict]:
    """Rows of the numbers of Section 6 from measurements ``m`` (see :func:`measurements`).

    The uncertainty rows come only when ``m`` has ``robust``, the mixed rows only with ``mixed``.
    """
    core = m["core"]
    rows = [_gamma_row(core), _order_row(core), _norm_row(core), _sensitivity_peak_row(core), _h2_row(core)]
    if "robust" in m:
        rows.extend(_robust_rows(m["robust"], core))
    if "mixed" in m:
        rows.extend(_mixed_rows({**m["mixed"], "plant_integrates": core["plant_integrates"]}))
    return rows


def reproduction_table(study: StudyParameters, include_mixed: bool = True, include_robust: bool = True):
    """Build the table ``quantity | paper | measured | rel. difference | status | explanation``.

    Parameters
    ----------
    study : auvlib.study.study.StudyParameters
        The parameters of the design that is compared with the paper's values (the
        paper's own, :func:`auvlib.study.study.paper_parameters`, in the main book).

    Returns
    -------
    pandas.DataFrame
        One row per number reported in Section 6; ``status`` is a
        :class:`auvlib.base.verdict.Status` (a string) decided from the numbers.
    """
    import pandas as pd

    m = measurements(study, robust=include_robust, mixed=include_mixed, qualitative=False)
    return pd.DataFrame(numbered_rows(m))


# --------------------------------------------------------------------------- qualitative rows
def _claim_row(key, measured, holds, text, explanation):
    c = claims()[key]
    reading = c["reading"].format(**{k: v for k, v in c.items() if not isinstance(v, str)})
    return {
        "key": key,
        "quantity": f"“{c['quote']}”",
        "where": c["where"],
        "paper": float("nan"),
        "measured": measured,
        "rel_difference": float("nan"),
        "status": status_of(holds),
        "explanation": explanation,
        "unit": "",
        "reading": reading,
        "measured_text": text,
    }


def _agreeing(counts_a, counts_b, relation) -> bool | None:
    """``relation`` of two reversal counts, decided only when it holds alike at swing ± margin."""
    answers = {relation(a, b) for a, b in zip(counts_a, counts_b, strict=True)}
    return answers.pop() if len(answers) == 1 else None


def _slow_mode(core, horizon_s):
    """A sentence on the slowest closed-loop pole when it is slower than ``horizon_s``, else ''."""
    p = core["slowest_pole"]
    if not p < 0 or -1 / p <= horizon_s:
        return ""
    return (
        f" The slowest closed-loop pole is at {shown(p, 'fast')} rad/s (the synthesis shifts the integrator to "
        f"−ε = −{core['shift']:g}), a time constant of {shown(-1 / p, 'fast')} s, far beyond the {horizon_s:g}-s "
        "horizon: what remains of the error decays at that rate."
    )


def claim_rows(m: dict, mixed_reproduced: bool | None = None) -> dict:
    """One row per qualitative claim of Section 6, from measurements ``m`` (``core`` and ``claims``).

    ``mixed_reproduced`` says whether the paper's mixed design is reproduced (the
    mixed rows), which decides how the last row's sentence speaks of the design it reads.
    """
    core, q = m["core"], m["claims"]
    c = claims()
    over, final, counts = q["overshoot"], q["final_value"], q["reversal_counts"]
    rows = {}

    track = c["set_point_tracking"]
    mg = _margin("set_point_tracking")
    ok_over = below(over["hinf"], track["max_overshoot_pct"], mg)
    error_pct = abs(1 - final["hinf"]) * 100
    ok_band = below(error_pct, track["band_pct"], mg)
    side = "short of" if final["hinf"] < 1 else "past"
    words = {True: "within", False: "outside", None: "within round-off of"}
    expl = (
        (f"The depth overshoots by {shown(over['hinf'])} %" if over["hinf"] > 0 else "The depth does not overshoot")
        + f" ({words[ok_over]} the reading's {track['max_overshoot_pct']:g} %); at the end of the paper's "
        f"{track['horizon_s']:g}-s plot it is {shown(error_pct)} % {side} the set point ({words[ok_band]} the "
        f"{track['band_pct']:g} % band)." + (_slow_mode(core, track["horizon_s"]) if ok_band is False else "")
    )
    rows["set_point_tracking"] = _claim_row(
        "set_point_tracking",
        final["hinf"],
        both(ok_over, ok_band),
        f"overshoot {shown(over['hinf'])} %, z({track['horizon_s']:g} s) = {shown(final['hinf'])} m",
        expl,
    )

    dist = c["disturbance_rejection"]
    stable = _stable(core["closed_loop_stable"], core["slowest_pole"])
    holds = both(below(q["w1s_norm"], dist["bound"], _margin("disturbance_rejection") * dist["bound"]), stable)
    expl = {
        True: f"The design requirement holds: |W1 S| stays below {dist['bound']:g} at every frequency (its peak, "
        f"{shown(q['w1s_norm'])}, is near {decade(q['w1s_frequency'])} rad/s) and all four loop transfer "
        "functions are stable.",
        False: f"The design requirement does not hold: ‖W1 S‖∞ = {shown(q['w1s_norm'])}"
        + (" with an unstable loop." if stable is False else f", not below {dist['bound']:g}."),
        None: f"‖W1 S‖∞ = {shown(q['w1s_norm'])} or the loop's stability lies within round-off of its threshold: "
        "undecided.",
    }[holds] + " It is the only disturbance requirement the paper states."
    rows["disturbance_rejection"] = _claim_row(
        "disturbance_rejection",
        q["w1s_norm"],
        holds,
        f"‖W1 S‖∞ = {shown(q['w1s_norm'])}, loop {'stable' if stable else 'not stable'}",
        expl,
    )

    bias = c["input_disturbance"]
    holds = below(q["bias_error"], bias["tolerance_m"], _margin("input_disturbance"))
    expl = {
        True: f"A constant {bias['bias_deg']:g}° fin bias is rejected: {shown(q['bias_error'])} m of depth error "
        f"remain after {bias['horizon_s']:g} s, as the paper says.",
        False: f"A disturbance entering with the fin is not rejected within the reading's horizon: a constant "
        f"{bias['bias_deg']:g}° fin bias leaves {shown(q['bias_error'])} m after {bias['horizon_s']:g} s."
        + _slow_mode(core, bias["horizon_s"]),
        None: f"The depth error left by the bias, {shown(q['bias_error'])} m, is within round-off of the "
        f"{bias['tolerance_m']:g} m of the reading: undecided.",
    }[holds]
    rows["input_disturbance"] = _claim_row(
        "input_disturbance",
        q["bias_error"],
        holds,
        f"{shown(q['bias_error'])} m after {bias['horizon_s']:g} s",
        expl,
    )

    holds = below(over["hinf"], over["h2"], _margin("h2_overshoot"))
    expl = (
        f"The H2 (LQG) loop overshoots by {shown(over['h2'])} %, the H∞ loop by {shown(over['hinf'])} %: "
        + {
            True: "the H2 loop overshoots more, as the paper says.",
            False: "the H2 loop does not overshoot more, against what the paper says.",
            None: "alike within round-off, undecided.",
        }[holds]
    )
    rows["h2_overshoot"] = _claim_row(
        "h2_overshoot", over["h2"], holds, f"H2 {shown(over['h2'])} %, H∞ {shown(over['hinf'])} %", expl
    )

    n_h2, n_hinf = counts["h2"][1], counts["hinf"][1]
    holds = _agreeing(counts["h2"], counts["hinf"], lambda a, b: a > b)
    expl = (
        f"The H2 step reverses direction {n_h2} times, the H∞ step {n_hinf} times: "
        + {
            True: "the H2 step swings back and forth before settling, as the paper says.",
            False: "the H2 step does not oscillate more than the H∞ step, against what the paper says.",
            None: "a swing within round-off of the reading's threshold changes the count: undecided.",
        }[holds]
    )
    rows["h2_oscillation"] = _claim_row("h2_oscillation", float(n_h2), holds, f"H2 {n_h2} reversals, H∞ {n_hinf}", expl)

    hump = c["fig8_hump"]
    mg = _margin("fig8_hump")
    lo, hi = hump["low_rad_s"], hump["high_rad_s"]
    maxima = q["sigma_maxima"]
    inside = [w for w in maxima if lo * (1 + mg) <= w <= hi * (1 - mg)]
    edge = [w for w in maxima if lo * (1 - mg) <= w <= hi * (1 + mg) and w not in inside]
    holds = True if inside else (None if edge else False)
    g0, g1 = q["sigma_grid"]
    at_paper = decade(paper_values()["sensitivity_peak_frequency"]["value"])
    listed = ", ".join(f"{shown(w, 'controller')} rad/s" for w in maxima)
    expl = (
        f"Between {g0:g} and {g1:g} rad/s σ(S) has "
        + (
            f"local maxima at {listed}"
            if len(maxima) > 1
            else f"one local maximum, at {listed}"
            if maxima
            else "no local maximum"
        )
        + f" (the |S| peak of Figs 6–7 is at {shown(core['sensitivity_peak_frequency'])} rad/s). "
        + {
            True: f"So it has a hump between {lo:g} and {hi:g} rad/s, as the paper says.",
            False: f"Between {lo:g} and {hi:g} rad/s it has none: there is no hump at the paper's frequency "
            f"(|S| = {shown(core['S_at_paper_frequency'])} at {at_paper} rad/s).",
            None: f"A maximum lies within round-off of an edge of [{lo:g}, {hi:g}] rad/s: undecided.",
        }[holds]
    )
    n_in = len(inside) + len(edge)
    rows["fig8_hump"] = _claim_row(
        "fig8_hump",
        float(n_in),
        holds,
        f"{n_in} local maxima of σ(S) in [{lo:g}, {hi:g}] rad/s",
        expl,
    )

    pitch = c["fig11_pitch"]
    mg = _margin("fig11_pitch")
    levels = below(q["final_pitch_deg"], pitch["final_deg"], mg)
    small = below(q["max_pitch_deg"], pitch["max_deg"], mg)
    expl = {
        True: f"The pitch returns to level (|θ({pitch['horizon_s']:g} s)| = {shown(q['final_pitch_deg'], 'fast')}°).",
        False: f"The pitch does not return to level: |θ({pitch['horizon_s']:g} s)| = {shown(q['final_pitch_deg'])}°.",
        None: "Whether the pitch is level at the end lies within round-off of the reading: undecided.",
    }[levels] + {
        True: f" It stays within the small-angle range of the linear model (max |θ| = {shown(q['max_pitch_deg'])}°).",
        False: f" Its excursion on the way, max |θ| = {shown(q['max_pitch_deg'])}°, is outside the small-angle range "
        f"of the linear model (|θ| ≤ {pitch['max_deg']:g}°): the reading fails, and the linear model's pitch is not "
        f"a vehicle's. It is driven by a fin command of up to {shown(math.degrees(q['peak_control']))}°. What a real "
        "vehicle with a limited stern plane does is the subject of the chapter Beyond the paper.",
        None: f" Its largest excursion, {shown(q['max_pitch_deg'])}°, lies within round-off of the small-angle "
        "range: undecided.",
    }[small]
    level_word = {True: "<", False: "≥", None: "≈"}[levels]
    rows["fig11_pitch"] = _claim_row(
        "fig11_pitch",
        q["max_pitch_deg"],
        both(levels, small),
        f"max |θ| = {shown(q['max_pitch_deg'])}°, |θ({pitch['horizon_s']:g} s)| {level_word} {pitch['final_deg']:g}°",
        expl,
    )

    if "mixed" not in counts:  # measured without the mixed search (claim_measurements(with_mixed=False))
        return rows
    n_mixed = counts["mixed"][1]
    holds = _agreeing(counts["mixed"], counts["mixed"], lambda a, _: a == 0)
    closest = "The closest searched mixed design"
    expl = {
        True: f"{closest} never reverses direction: no oscillation, as the paper says.",
        False: f"{closest} reverses direction {n_mixed} time(s) (overshoot {shown(over['mixed'])} %)"
        + (
            ", like the H∞ design." if n_mixed == counts["hinf"][1] else f", the H∞ design {counts['hinf'][1]} time(s)."
        ),
        None: f"{closest}: a swing within round-off of the reading's threshold changes the count: undecided.",
    }[holds]
    expl += {
        True: " The paper's mixed design is reproduced (rows above): this reading is of it.",
        None: " Whether the paper's mixed design is reproduced is undecided (rows above).",
    }.get(
        mixed_reproduced,
        " The paper's mixed design is not reproduced (rows above), so this reading is of the closest design found.",
    )
    rows["mixed_no_oscillation"] = _claim_row(
        "mixed_no_oscillation",
        float(n_mixed),
        holds,
        f"{n_mixed} reversal(s), overshoot {shown(over['mixed'])} %",
        expl,
    )
    return rows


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


def rows_from_measurements(m: dict) -> list[dict]:
    """All rows of the report from measurements ``m`` (:func:`measurements`), in Section 6's order.

    The function of numbers behind the report: every status and every sentence that
    states a conclusion is decided here, from ``m``, the paper's values and the
    tolerances in ``data/``.
    """
    numbered = {r["key"]: r for r in numbered_rows(m)}
    numbered["hinf_gamma_opt"] = gamma_opt_row(m["core"])
    mixed_reproduced = both(*_mixed_norms_hold(m["mixed"]))
    rows = {**numbered, **claim_rows(m, mixed_reproduced)}
    out = []
    for key in ROW_ORDER:
        row = dict(rows[key])
        pv = paper_values().get(key, {})
        row["unit"] = pv.get("unit", row.get("unit", ""))
        row.setdefault("reading", "")
        row.setdefault("measured_text", "")
        row["section"] = SECTIONS[key]
        if key == "hinf_controller_order":
            row["central_order"] = m["core"]["central_order"]
        out.append(row)
    return out


def rows_for(study: StudyParameters, keys, mixed_search=None) -> dict:
    """The report's rows ``keys``, measuring only what those rows need.

    For the chapters that discuss a claim where they compute it: the status and the
    sentence that states the conclusion are the report's, decided by the same numbers and
    tolerances. The mixed rows take the chapter's own search (``mixed_search``) when given,
    so that it is not made twice; ``mixed_no_oscillation`` is the report's alone (it needs
    the closest mixed design recomputed).

    Returns
    -------
    dict
        ``key → row`` (``status``, ``explanation``, ``measured``, …).
    """
    keys = list(keys)
    robust_keys = {"uncertain_loops_stable", "worst_sensitivity_peak_frequency"}
    mixed_keys = {"mixed_h2_norm", "mixed_hinf_norm", "mixed_step_final_value"}
    m = measurements(study, robust=bool(robust_keys & set(keys)), mixed=False, qualitative=False)
    if mixed_keys & set(keys):
        m["mixed"] = mixed_measurements(study, mixed_search)
    rows = {r["key"]: r for r in numbered_rows(m)}
    if (set(keys) & set(claims())) - {"mixed_no_oscillation"}:
        m["claims"] = claim_measurements(study, with_mixed=False)
        rows.update(claim_rows(m))
    missing = [k for k in keys if k not in rows]
    if missing:
        raise KeyError(f"rows_for: no row {missing} outside the full report (report_rows)")
    return {k: rows[k] for k in keys}


def report_rows(study: StudyParameters):
    """All rows of the reproduction report, numbered and qualitative, in Section 6's order.

    Returns
    -------
    pandas.DataFrame
        The columns of :func:`reproduction_table`, plus ``unit``, ``reading`` (the
        measurable reading of a qualitative claim), ``measured_text`` and
        ``section`` (chapter and label of the section that computes the row).
    """
    import pandas as pd

    return pd.DataFrame(rows_from_measurements(measurements(study)))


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

    core = core_measurements(study)
    rows = {r["key"]: r for r in numbered_rows({"core": core})}
    rows["hinf_gamma_opt"] = gamma_opt_row(core)
    rows["hinf_controller_order"]["central_order"] = core["central_order"]
    keys = ("hinf_gamma_opt", "hinf_gamma", "hinf_controller_order", "h2_norm", "sensitivity_peak_frequency")
    return pd.DataFrame([display_row({**rows[k], "reading": "", "section": SECTIONS[k]}) for k in keys]).drop(
        columns=["Reading", "Where"]
    )


def headline_findings(study: StudyParameters) -> str:
    """The intro's findings on the core numbers, as Markdown bullets chosen by the computed verdicts."""
    core = core_measurements(study)
    g = gamma_opt_row(core)
    paper_gamma = paper_values()[tolerance("hinf_gamma_opt")["compared_with"]]["value"]
    gap = paper_gamma / core["gamma_opt"] - 1
    if g["status"] is Status.REPRODUCED:
        first = "The optimum $\\gamma_\\mathrm{opt}$ rounds to the paper's γ, which the paper calls optimal."
    elif g["status"] is Status.EXPLAINED:
        first = (
            f"The optimum $\\gamma_\\mathrm{{opt}}$ is {_pct(gap)} below the paper's γ; the paper's value is what a "
            "γ-iteration returns when it stops at MATLAB's default tolerance."
        )
    else:
        first = f"The optimum $\\gamma_\\mathrm{{opt}}$ is not the paper's γ ({g['status'].value}: see the report)."
    h2 = _h2_row(core)["status"]
    first += " The H2 (LQG) two norm " + {
        Status.REPRODUCED: "reproduces.",
        Status.NOT_REPRODUCED: "does not reproduce.",
    }.get(h2, "is undecided.")
    paper_w = paper_values()["sensitivity_peak_frequency"]["value"]
    w = core["sensitivity_peak_frequency"]
    peak = _sensitivity_peak_row(core)["status"]
    second = {
        Status.REPRODUCED: f"The paper's sensitivity peak “near 10² rad/s” reproduces: |S| peaks at {shown(w)} rad/s.",
        Status.NOT_REPRODUCED: f"The paper's sensitivity peak “near 10² rad/s” does not reproduce: |S| peaks near "
        f"{decade(w)} rad/s ({shown(w)} rad/s, {_factor_words(paper_w, w)} the paper's).",
    }.get(peak, f"Whether |S| peaks near 10² rad/s is undecided: it peaks at {shown(w)} rad/s.")
    return f"* {first}\n* {second}"


def _number(key, value):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    if key == "hinf_controller_order":
        return f"{value:.0f}"
    if key == "uncertain_loops_stable":
        return f"{value:.0%}"
    return shown(value)


def _paper_number(key, value):
    """The paper's value as the paper prints it (data, not a computed number)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    return f"{value:.0%}" if key == "uncertain_loops_stable" else f"{value:g}"


def _difference(r) -> str:
    """The Difference column: a factor for a frequency, a count of states, a percentage otherwise."""
    paper, ours = r["paper"], r["measured"]
    if paper is None or (isinstance(paper, float) and math.isnan(paper)) or math.isnan(r["rel_difference"]):
        return "—"
    unit = paper_values().get(r["key"], {}).get("unit")
    if unit == "rad/s":  # a frequency off by a factor 8.6 is ÷8.6, not 88 %
        f = frequency_factor(paper, ours)
        return "—" if math.isnan(f) else f"{'÷' if ours < paper else '×'}{shown(f, 'fast')}"
    if r["key"] == "hinf_controller_order":

        def signed(n):
            return f"{n:+.0f}" if n else "0"

        return f"{signed(r.get('central_order', ours) - paper)} (central), {signed(ours - paper)} (reduced)"
    return f"{r['rel_difference']:.2%}"


def display_row(r: dict) -> dict:
    """One row of :func:`report_table` (display strings) from a row of :func:`rows_from_measurements`."""
    qualitative = bool(r["reading"])
    if r["key"] == "hinf_controller_order":
        ours = f"{r['central_order']} (central), {_number(r['key'], r['measured'])} reduced"
    else:
        ours = r.get("measured_text") or _number(r["key"], r["measured"])
    label = r["quantity"] if qualitative else paper_values()[r["key"]]["label"]
    return {
        "Claim": label[0].upper() + label[1:] if label[0].islower() else label,
        "Reading": r["reading"] or "the number as printed",
        "Paper": "—" if qualitative else _paper_number(r["key"], r["paper"]),
        "This study": ours,
        "Unit": r.get("unit") or paper_values().get(r["key"], {}).get("unit") or "—",
        "Difference": _difference(r),
        "Status": Status(r["status"]).badge,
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

    return pd.DataFrame([display_row(r) for r in rows_from_measurements(measurements(study))])


def explanations_from_rows(rows: list[dict]) -> str:
    """The report's explanations as Markdown prose: one paragraph per row, in the rows' order."""
    paragraphs = []
    for r in rows:
        page, label = r["section"]
        name = r["quantity"] if r["reading"] else paper_values()[r["key"]]["label"]
        paragraphs.append(
            f"**{Status(r['status']).symbol} {name}** ({r['where']}; computed in "
            f"{{ref}}`{page.replace('_', ' ')} <{label}>`). {r['explanation']}"
        )
    return "\n\n".join(paragraphs)


def report_explanations(study: StudyParameters) -> str:
    """The report's explanations as Markdown prose: one paragraph per row, in the table's order."""
    return explanations_from_rows(rows_from_measurements(measurements(study)))


def status_legend() -> str:
    """The report's legend as Markdown: what each badge means, with the tolerances of ``data/``."""
    rtol = {tolerance(k)["rtol"] for k in paper_values() if "rtol" in paper_values()[k].get("tolerance", {})}
    rtol_text = " or ".join(_pct(x) for x in sorted(rtol))
    return (
        f"*Status*: {Status.REPRODUCED.symbol} **{Status.REPRODUCED}**: within the row's tolerance (a relative "
        f"{rtol_text} for a printed number), or the reading of the claim holds; {Status.EXPLAINED.symbol} "
        f"**{Status.EXPLAINED}**: differs, but within an explained band stated in `data/` with its reason; "
        f"{Status.UNDECIDED.symbol} **{Status.UNDECIDED}**: the measured value lies within round-off of a threshold, "
        f"so the verdict is not guessed; {Status.NOT_REPRODUCED.symbol} **{Status.NOT_REPRODUCED}**: the claim does "
        "not hold for the design of this page. Every status is computed from the measured value, the paper's value "
        "and the tolerance, never typed."
    )


def tolerance_table():
    """The rules of the report, one row per claim: tolerance or margin, and the reason kept with it in ``data/``."""
    import pandas as pd

    rows = []
    for key in ROW_ORDER:
        if key in paper_values():
            t = paper_values()[key]["tolerance"]
            label = paper_values()[key]["label"]
            values = ", ".join(f"{k.replace('_', ' ')} = {v:g}" for k, v in t.items() if isinstance(v, (int, float)))
        else:
            t = claims()[key]["margin"]
            label = f"“{claims()[key]['quote']}”"
            values = f"margin = {t['value']:g} {t['unit']}"
        rows.append({"Claim": label[0].upper() + label[1:], "Tolerance": values or "—", "Reason": t["reason"]})
    for name, r in _read_json("paper_values.json")["_round_off"].items():
        claim = f"round-off margin: {name.replace('_', ' ')}"
        rows.append({"Claim": claim, "Tolerance": f"{r['value']:g}", "Reason": r["reason"]})
    return pd.DataFrame(rows)
