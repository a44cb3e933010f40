"""The reproduction report: each number and claim of the paper's Section 6 against the study.

The report is built in two steps, so that every verdict is a function of numbers:

1. *Measurements* (:func:`measurements`): plain numbers measured on the design of the
   parameters ``study`` (the paper's in the main book, another set in a ``make rerun``
   variant). Nothing here reads the paper's default design.
2. *Rows* (:func:`~auvlib.study.report_data.rows_from_measurements`): each row's status and each sentence that
   states a conclusion are chosen from those numbers, the paper's value and the
   tolerance kept with it in ``data/paper_values.json`` or ``data/claims.json`` (each
   with its reason). A yes/no within the round-off margin of its threshold is
   *undecided* (:mod:`auvlib.base.verdicts`), never guessed.

The tests feed step 2 made-up measurements and check that each verdict and sentence
follows them.
"""

from __future__ import annotations

import copy
import math
from functools import cache

from ..base.digits import shown
from ..base.params import _read_json, paper_values
from ..base.verdicts import below, frequency_factor, relative_difference
from .study import StudyParameters

# --------------------------------------------------------------------------- tolerances


def tolerance(key: str) -> dict:
    """The rule of the numbered row ``key`` (``data/paper_values.json``, its ``tolerance``).

    Parameters
    ----------
    key : str
        A numbered row of the report (a key of
        :func:`~auvlib.base.params.paper_values`, e.g. ``"hinf_gamma"``).

    Returns
    -------
    dict
        The rule's numbers (``rtol``, ``near_factor``, ``atol``, ... as the row needs)
        and its ``reason``.

    Raises
    ------
    KeyError
        A key that is not a numbered row.

    Examples
    --------
    >>> from auvlib.study import tolerance
    >>> (
    ...     tolerance("hinf_gamma")["rtol"],
    ...     tolerance("sensitivity_peak_frequency")["near_factor"],
    ... )
    (0.005, 3.1623)
    """
    return paper_values()[key]["tolerance"]


def round_off(name: str) -> float:
    """A round-off margin of ``data/paper_values.json`` (``_round_off``): see its reason there."""
    return float(_read_json("paper_values.json")["_round_off"][name]["value"])


def claims() -> dict:
    """The qualitative claims of Section 6 with their readings (``data/claims.json``).

    Each claim is the paper's sentence (``quote``, ``where``) with the measurable reading
    the study gives it (``reading``, a template filled from the claim's numbers), those
    numbers, and the round-off ``margin`` within which a reading is left undecided.

    Returns
    -------
    dict
        ``{key: claim}`` in the order of the file (the ``_comment`` left out).

    Examples
    --------
    >>> from auvlib.study import claims
    >>> c = claims()
    >>> list(c)[:3]
    ['set_point_tracking', 'disturbance_rejection', 'input_disturbance']
    >>> c["h2_oscillation"]["where"], c["h2_oscillation"]["swing_pct"]
    ('Section 6, Fig. 9', 1)
    """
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

    The H∞ design of Section 5 (:func:`~auvlib.study.study.hinf_design_for`) and the H2
    design of Section 6 (:func:`~auvlib.study.study.h2_design_for`), each verified on the
    exact plant (:func:`~auvlib.control.verify.verify_design`); the H∞ controller reduced
    by one state (modal residualisation of its fastest pole, the paper's order); the
    sensitivity and control-sensitivity peaks (eq. 15).

    Parameters
    ----------
    study : StudyParameters
        The parameters of the design.

    Returns
    -------
    dict
        ``hinf``, ``h2``, ``reduced`` (designs), ``hinf_verification``,
        ``h2_verification``, ``reduced_verification``
        (:class:`~auvlib.control.verify.Verification`), ``sensitivity_peak`` and
        ``sensitivity_peak_frequency`` (‖S‖∞ and rad/s), ``ks_peak`` and
        ``ks_peak_frequency`` (‖KS‖∞), ``S_at_paper_frequency`` (``|S|`` at the paper's
        10² rad/s).

    Examples
    --------
    >>> from auvlib.study import core_results, hinf_design_for, paper_parameters
    >>> r = core_results(paper_parameters())
    >>> r["hinf"] is hinf_design_for(paper_parameters())
    True
    >>> r["hinf_verification"].ok, r["h2_verification"].ok, r["reduced"].K.nstates
    (True, True, 4)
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
    """The numbers of :func:`core_results` that the H∞ and H2 rows judge (plain floats).

    Besides those of :func:`core_results`: the loop gain at the paper's frequency and the
    ‖CL‖∞ of a balanced truncation to the paper's order (NaN when the controller is
    unstable, ∞ when the truncated loop is).

    Parameters
    ----------
    study : StudyParameters
        The parameters of the design.

    Returns
    -------
    dict
        ``gamma_opt``, ``gamma``, ``shift`` (ε), ``backoff``, ``hinf_norm``,
        ``closed_loop_stable``, ``slowest_pole``, ``controller_fastest_pole``,
        ``central_order``, ``reduced_order``, ``reduced_hinf_norm``, ``reduced_stable``,
        ``reduced_slowest_pole``, ``truncated_hinf_norm``, ``sensitivity_peak``,
        ``sensitivity_peak_frequency``, ``S_at_paper_frequency``,
        ``loop_gain_at_paper_frequency``, ``ks_peak``, ``ks_peak_frequency``, ``h2_norm``,
        ``h2_stable``, ``h2_slowest_pole``, ``plant_integrates``: floats, ints and bools,
        the ``core`` of :func:`measurements`.

    Examples
    --------
    >>> from auvlib.study import core_measurements, paper_parameters
    >>> m = core_measurements(paper_parameters())
    >>> m["central_order"], m["reduced_order"], m["plant_integrates"]
    (5, 4, True)
    >>> round(m["gamma_opt"], 3), round(m["h2_norm"], 2)
    (0.881, 2.73)
    >>> m["hinf_norm"] < m["gamma"] < 1
    True
    """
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
    """The numbers of ``robust_results`` that the uncertainty rows judge."""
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
    """The systematic search for the paper's mixed H2/H∞ design (:func:`~auvlib.study.mixed_search.paper_mixed_search`).

    The summary of :func:`~auvlib.study.mixed_search.summarise_paper_search`, plus ``step_values``
    (30-s step values of the exactly stable searched designs) and ``front_pairs`` (the
    number of channel pairs whose trade-off front was computed at the paper's γ).
    """
    from .mixed_search import paper_mixed_search

    return mixed_summary(paper_mixed_search(study.plant(), study.weights()))


def mixed_summary(search) -> dict:
    """``mixed_results`` of a search already made (:func:`~auvlib.study.mixed_search.paper_mixed_search`)."""
    from .mixed_search import summarise_paper_search

    out = summarise_paper_search(search)
    out["step_values"] = [float(x) for x in search[search["exact_stable"].astype(bool)]["step_30s"]]
    out["front_pairs"] = int((search["kind"] == "min_h2@paper").sum())
    return out


def mixed_measurements(study: StudyParameters, search=None) -> dict:
    """The numbers of ``mixed_results`` (or of ``search``, when given) that the mixed rows judge."""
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
    """Recompute the searched mixed H2/H∞ design closest to the paper's norms (Fig. 10).

    Needs the full search of ``mixed_results`` (computed once per parameter set).
    """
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


def qualitative_results(study: StudyParameters, with_mixed: bool = True) -> dict:
    """The measurements behind the qualitative rows (nominal steps, W1 S, fin bias, σ(S), pitch).

    ``with_mixed=False`` leaves out the step of the closest mixed design (it needs the
    mixed search of ``closest_mixed_design``), for a chapter that reads only the other rows.

    ``reversal_counts[name]`` counts the direction reversals of a step at the reading's
    swing minus, at and plus its margin (``data/claims.json``), so that a swing that
    round-off could count either way shows as two different counts.

    Computed once per parameter set, ``with_mixed`` and process.
    """
    # functools.cache keys on the arguments as they are written: qualitative_results(s) and
    # qualitative_results(s, True) were two entries, and the steps were simulated twice
    return _qualitative_results(study, bool(with_mixed))


@cache
def _qualitative_results(study: StudyParameters, with_mixed: bool) -> dict:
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
    """The numbers of ``qualitative_results`` that the qualitative rows judge."""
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

    Each part is computed once per parameter set and process. The robustness part
    analyses 2000 random samples and the vertices of the Section 6 box and optimises the
    worst case (about a second); the mixed part is the full search of
    :func:`~auvlib.study.mixed_search.paper_mixed_search` (about a hundred LMI designs,
    tens of seconds), which the qualitative part also needs for its mixed step.

    Parameters
    ----------
    study : StudyParameters
        The parameters of the design.
    robust, mixed, qualitative : bool
        Measure the uncertainty rows, the mixed rows and the qualitative claims.

    Returns
    -------
    dict
        ``core`` (:func:`core_measurements`) and, when asked for, ``robust``,
        ``mixed`` and ``claims`` (``robust_measurements``, ``mixed_measurements``,
        ``claim_measurements``): plain numbers, the only input of
        :func:`~auvlib.study.report_data.rows_from_measurements`.

    Examples
    --------
    >>> from auvlib.study import measurements, paper_parameters
    >>> m = measurements(paper_parameters(), robust=True, mixed=False, qualitative=False)
    >>> sorted(m)
    ['core', 'robust']
    >>> m["robust"]["samples"], m["robust"]["vertices"], m["robust"]["stable_fraction"]
    (2000, 8, 1.0)
    """
    out = {"core": core_measurements(study)}
    if robust:
        out["robust"] = robust_measurements(study)
    if mixed:
        out["mixed"] = mixed_measurements(study)
    if qualitative:
        out["claims"] = claim_measurements(study)
    return out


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
