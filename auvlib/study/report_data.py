"""The rows of the reproduction report: statuses and sentences decided from measurements.

The second step of :mod:`auvlib.study.reproduce`: every row's status
(:class:`~auvlib.base.verdicts.Status`) and every sentence that states a conclusion is a
function of the measurements of :func:`~auvlib.study.reproduce.measurements`, the paper's
value and the tolerance kept with it in ``data/paper_values.json`` (numbered rows) or
``data/claims.json`` (qualitative rows, ``auvlib.study.claim_rows``).

* :func:`reproduction_table`: the numbered rows of Section 6;
* :func:`rows_from_measurements`, :func:`report_rows`: the whole report, in Section 6's order;
* :func:`rows_for`: the rows a chapter discusses, measuring only what they need.
"""

from __future__ import annotations

import math

from ..base.digits import shown
from ..base.params import paper_values, symbols_as_math
from ..base.verdicts import Status, below, both, relative_difference, status_of
from .claim_rows import claim_rows
from .reproduce import (
    ROW_ORDER,
    SECTIONS,
    _factor_words,
    _near,
    _pct,
    _stable,
    _within_rtol,
    claim_measurements,
    claims,
    decade,
    measurements,
    mixed_measurements,
    round_off,
    tolerance,
)
from .study import StudyParameters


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
    """γ_opt against the γ the paper calls optimal (rule: ``hinf_gamma_opt`` tolerance).

    Reproduced when γ_opt rounds to the paper's γ; explained when the paper's γ lies above
    γ_opt within the band at which MATLAB's γ-iteration stops by default.
    """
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
            + ", ".join(f"{symbols_as_math(k)} × {v:.3g}" for k, v in rob["worst_factors"].items())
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


# The objectives of the mixed search, as the mixed H2/H∞ chapter writes them.
_OBJECTIVE_WORDS = {"min_h2": "min ν subject to γ ≤ γ_p", "weighted": "min α·γ² + β·ν²"}


def _mixed_rows(mix):
    """Rows of the mixed H2/H∞ design (Section 6, Fig. 10)."""
    c = mix["closest"]
    pv = paper_values()
    objective = _OBJECTIVE_WORDS.get(c["objective"], c["objective"])
    chans = f"H∞ channel {c['hinf_channels']}, H2 channel {c['h2_channels']}, {objective}"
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
    """Rows of the numbers of Section 6 from measurements ``m`` (see :func:`~auvlib.study.reproduce.measurements`).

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
    """Build the table of Section 6: quantity, paper, measured, relative difference, status, explanation.

    The numbered rows of Section 6: γ, the controller order, ‖CL‖∞ < 1 (eq. 16), the
    frequency of the sensitivity peak and the H2 norm, then (when asked for) the
    uncertainty rows and the mixed H2/H∞ rows. The γ_opt row is the full report's
    (:func:`rows_from_measurements`).

    Parameters
    ----------
    study : auvlib.study.study.StudyParameters
        The parameters of the design that is compared with the paper's values (the
        paper's own, :func:`~auvlib.study.study.paper_parameters`, in the main book).
    include_mixed : bool
        Add the mixed H2/H∞ rows (they need the full search of
        :func:`~auvlib.study.mixed_search.paper_mixed_search`, tens of seconds).
    include_robust : bool
        Add the uncertainty rows (2000 samples of the Section 6 box, about a second).

    Returns
    -------
    pandas.DataFrame
        One row per number reported in Section 6 (columns ``key``, ``quantity``,
        ``where``, ``paper``, ``measured``, ``rel_difference``, ``status``,
        ``explanation``); ``status`` is a :class:`~auvlib.base.verdicts.Status` (a string)
        decided from the numbers.

    Examples
    --------
    >>> from auvlib.study import paper_parameters, reproduction_table
    >>> t = reproduction_table(
    ...     paper_parameters(), include_mixed=False, include_robust=False
    ... )
    >>> t["key"].tolist()
    ['hinf_gamma', 'hinf_controller_order', 'hinf_norm_below_one',
    'sensitivity_peak_frequency', 'h2_norm']
    >>> t["status"].map(str).tolist()
    ['reproduced', 'explained', 'reproduced', 'not reproduced', 'reproduced']
    """
    import pandas as pd

    m = measurements(study, robust=include_robust, mixed=include_mixed, qualitative=False)
    return pd.DataFrame(numbered_rows(m))


def rows_from_measurements(m: dict) -> list[dict]:
    """All rows of the report from measurements ``m``, in Section 6's order.

    The function of numbers behind the report: every status and every sentence that
    states a conclusion is decided here, from ``m``, the paper's values and the
    tolerances in ``data/``. The tests feed it made-up measurements and check that each
    verdict follows them.

    Parameters
    ----------
    m : dict
        Measurements of :func:`~auvlib.study.reproduce.measurements` with all four parts
        (``core``, ``robust``, ``mixed``, ``claims``).

    Returns
    -------
    list of dict
        One row per key of the report, in its order: ``key``, ``quantity``, ``where``,
        ``paper``, ``measured``, ``rel_difference``, ``status``, ``explanation``, ``unit``,
        ``reading`` and ``measured_text`` (qualitative rows), ``section`` (chapter and
        label of the section that computes the row).

    Examples
    --------
    The full measurements include the mixed search (tens of seconds), so this example is
    not run with the doctests:

    >>> from auvlib.study import measurements, paper_parameters, rows_from_measurements
    >>> rows = rows_from_measurements(measurements(paper_parameters()))  # doctest: +SKIP
    >>> rows[0]["key"], str(rows[0]["status"])  # doctest: +SKIP
    ('hinf_gamma_opt', 'explained')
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

    Parameters
    ----------
    study : StudyParameters
        The parameters of the design.
    keys : iterable of str
        Keys of the report's rows (``hinf_gamma_opt`` is the full report's alone).
    mixed_search : pandas.DataFrame, optional
        A search of :func:`~auvlib.study.mixed_search.paper_mixed_search` for the mixed
        rows (default: the full search, made once per parameter set).

    Returns
    -------
    dict
        ``key → row`` (``status``, ``explanation``, ``measured``, …).

    Raises
    ------
    KeyError
        A key that is not a row outside the full report.

    Examples
    --------
    >>> from auvlib.study import paper_parameters, rows_for
    >>> rows = rows_for(paper_parameters(), ["hinf_gamma", "h2_norm"])
    >>> {k: str(r["status"]) for k, r in rows.items()}
    {'hinf_gamma': 'reproduced', 'h2_norm': 'reproduced'}
    >>> rows["hinf_gamma"]["explanation"].startswith("The study designs at γ = 1.005·γ_opt")
    True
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

    :func:`rows_from_measurements` of the full :func:`~auvlib.study.reproduce.measurements`
    of ``study``.

    Parameters
    ----------
    study : StudyParameters
        The parameters of the design.

    Returns
    -------
    pandas.DataFrame
        The columns of :func:`reproduction_table`, plus ``unit``, ``reading`` (the
        measurable reading of a qualitative claim), ``measured_text`` and
        ``section`` (chapter and label of the section that computes the row).

    Examples
    --------
    The full report needs the mixed search (tens of seconds), so this example is not run
    with the doctests:

    >>> from auvlib.study import paper_parameters, report_rows
    >>> t = report_rows(paper_parameters())  # doctest: +SKIP
    >>> t.loc[t["key"] == "h2_norm", "status"].map(str).tolist()  # doctest: +SKIP
    ['reproduced']
    """
    import pandas as pd

    return pd.DataFrame(rows_from_measurements(measurements(study)))
