"""report_tables."""

from __future__ import annotations

import math

from ..base.digits import shown
from ..base.params import _read_json, paper_values
from ..base.verdicts import Status, frequency_factor
from ..study.report_data import (
    _h2_row,
    _sensitivity_peak_row,
    gamma_opt_row,
    numbered_rows,
    rows_from_measurements,
)
from ..study.reproduce import (
    ROW_ORDER,
    SECTIONS,
    _factor_words,
    _pct,
    claims,
    core_measurements,
    decade,
    measurements,
    tolerance,
)
from ..study.study import StudyParameters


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
