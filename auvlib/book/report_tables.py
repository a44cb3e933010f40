"""The reproduction report as the book shows it: tables, legend and prose.

The rows, their statuses and their explanations are decided in :mod:`auvlib.study.report_data`
and :mod:`auvlib.study.reproduce` from the measured values, the paper's values and the
tolerances of ``data/``; this module only turns them into display strings (digits from
:func:`auvlib.base.digits.shown`, badges from :class:`auvlib.base.verdicts.Status`) and
Markdown. :func:`auvlib.book.tables.styled_report` presents the tables.

Examples
--------
>>> from auvlib.book import headline_table
>>> from auvlib.study import paper_parameters
>>> headline_table(paper_parameters()).columns.tolist()
['Claim', 'Paper', 'This study', 'Unit', 'Difference', 'Status', 'Computed in']
"""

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

    γ_opt, γ, the controller order, the H2 norm and the frequency of the :math:`|S|` peak: the
    rows that need neither the uncertainty analysis nor the mixed search
    (:func:`auvlib.study.reproduce.core_measurements`), so that the intro is fast.

    Parameters
    ----------
    study : auvlib.study.study.StudyParameters
        The weights, speed and back-off of the design (the paper's by default in the book).

    Returns
    -------
    pandas.DataFrame
        The columns of :func:`report_table` without ``Reading`` and ``Where``, one row per
        core number.

    Examples
    --------
    >>> from auvlib.book import headline_table
    >>> from auvlib.study import paper_parameters
    >>> table = headline_table(paper_parameters())
    >>> table["Status"].tolist()
    ['≈ explained', '✔ reproduced', '≈ explained', '✔ reproduced', '✘ not reproduced']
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
    r"""The intro's findings on the core numbers, as Markdown bullets chosen by the computed verdicts.

    The first bullet says whether γ_opt reproduces the paper's γ (or why not) and whether the
    H2 (LQG) two norm reproduces, the second whether the sensitivity peak lies "near 10² rad/s";
    each sentence is chosen by the status of its row, never typed.

    Parameters
    ----------
    study : auvlib.study.study.StudyParameters
        The design's parameters.

    Returns
    -------
    str
        Two Markdown bullets.

    Examples
    --------
    >>> from auvlib.book import headline_findings
    >>> from auvlib.study import paper_parameters
    >>> text = headline_findings(paper_parameters())
    >>> text.count("\n* "), "does not reproduce: |S| peaks near 10¹ rad/s" in text
    (1, True)
    """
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
    """One row of :func:`report_table` (display strings) from a row of the report.

    Parameters
    ----------
    r : dict
        A row of :func:`auvlib.study.report_data.rows_from_measurements`: ``key``, ``quantity``,
        ``reading`` (empty for a printed number), ``paper``, ``measured`` (and optionally
        ``measured_text`` and ``unit``), ``rel_difference``, ``status``, ``where`` and ``section``
        (page, label).

    Returns
    -------
    dict
        ``Claim``, ``Reading``, ``Paper``, ``This study``, ``Unit``, ``Difference`` (a factor
        for a frequency, a count of states for the order, a percentage otherwise), ``Status``
        (badge), ``Where`` and ``Computed in``.

    Examples
    --------
    >>> from auvlib.book.report_tables import display_row
    >>> from auvlib.study import paper_parameters, rows_for
    >>> row = rows_for(paper_parameters(), ["hinf_gamma"])["hinf_gamma"]
    >>> shown = display_row(
    ...     {**row, "reading": "", "section": ("mixed_sensitivity", "sec-gamma")}
    ... )
    >>> shown["This study"], shown["Status"]
    ('0.8855', '✔ reproduced')
    """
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

    Every number is measured for ``study`` (:func:`auvlib.study.reproduce.measurements`: the
    designs, the uncertainty analysis and the mixed search) and every status decided from it.

    Parameters
    ----------
    study : auvlib.study.study.StudyParameters
        The design's parameters.

    Returns
    -------
    pandas.DataFrame
        Display strings: ``Claim``, ``Reading``, ``Paper``, ``This study``, ``Unit``,
        ``Difference``, ``Status`` (symbol and word), ``Where`` (the paper's
        section or figure), ``Computed in`` (chapter and section label), in the
        order of Section 6. Styled for the book by :func:`auvlib.book.tables.styled_report`.

    Examples
    --------
    The report measures every claim, including the uncertainty analysis and the mixed search
    (about a minute), too long for a doctest; :func:`headline_table` shows the same columns for
    the core numbers.

    >>> from auvlib.book import report_table, styled_report
    >>> from auvlib.study import paper_parameters
    >>> table = report_table(paper_parameters())  # doctest: +SKIP
    >>> html = styled_report(table.drop(columns=["Reading"])).to_html()  # doctest: +SKIP
    """
    import pandas as pd

    return pd.DataFrame([display_row(r) for r in rows_from_measurements(measurements(study))])


def explanations_from_rows(rows: list[dict]) -> str:
    """The report's explanations as Markdown prose: one paragraph per row, in the rows' order.

    Parameters
    ----------
    rows : list of dict
        Rows of :func:`auvlib.study.report_data.rows_from_measurements` (``section``, ``reading``,
        ``quantity`` or ``key``, ``status``, ``where`` and ``explanation``).

    Returns
    -------
    str
        Paragraphs "**badge name** (where; computed in {ref}`…`). explanation", separated by
        blank lines.

    Examples
    --------
    >>> from auvlib.book.report_tables import explanations_from_rows
    >>> row = {
    ...     "section": ("results", "sec-fig8"),
    ...     "reading": "a hump",
    ...     "quantity": "Fig. 8 hump",
    ... }
    >>> row.update(status="reproduced", where="Fig. 8", explanation="There is one.")
    >>> print(explanations_from_rows([row]))
    **✔ Fig. 8 hump** (Fig. 8; computed in {ref}`results <sec-fig8>`). There is one.
    """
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
    """The report's explanations as Markdown prose: one paragraph per row, in the table's order.

    Parameters
    ----------
    study : auvlib.study.study.StudyParameters
        The design's parameters.

    Returns
    -------
    str
        ``explanations_from_rows`` of all the report's rows.

    Examples
    --------
    Like :func:`report_table` this measures every claim (about a minute):

    >>> from auvlib.book import report_explanations
    >>> from auvlib.study import paper_parameters
    >>> text = report_explanations(paper_parameters())  # doctest: +SKIP
    """
    return explanations_from_rows(rows_from_measurements(measurements(study)))


def status_legend() -> str:
    """The report's legend as Markdown: what each badge means, with the tolerances of ``data/``.

    Returns
    -------
    str
        One paragraph; the relative tolerances of the printed numbers are read from
        ``data/paper_values.json``, not typed.

    Examples
    --------
    >>> from auvlib.book import status_legend
    >>> legend = status_legend()
    >>> legend.startswith("*Status*: ✔ **reproduced**"), "never typed" in legend
    (True, True)
    """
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


#: A tolerance's key in ``data/paper_values.json`` as the table words it.
_TOLERANCE_WORDS = {
    "rtol": "relative",
    "atol": "absolute",
    "near_factor": "within a factor",
    "printed_half_unit": "half a printed unit",
    "band_above_rel": "band above it, relative",
    "order_band": "states more, at most",
}


def tolerance_table():
    """The rules of the report, one row per claim: tolerance or margin, and the reason kept with it.

    The rows are those of the report in its order, then the round-off margins of
    ``data/paper_values.json``.

    Returns
    -------
    pandas.DataFrame
        ``Claim``, ``Tolerance`` (the numbers of the rule, e.g. "rtol = 0.005") and ``Reason``.

    Examples
    --------
    >>> from auvlib.book import tolerance_table
    >>> table = tolerance_table()
    >>> table.columns.tolist(), bool(table["Tolerance"].str.len().min() > 0)
    (['Claim', 'Tolerance', 'Reason'], True)
    """
    import pandas as pd

    rows = []
    for key in ROW_ORDER:
        if key in paper_values():
            t = paper_values()[key]["tolerance"]
            label = paper_values()[key]["label"]
            values = ", ".join(
                f"{_TOLERANCE_WORDS.get(k, k.replace('_', ' '))} {v:g}"
                for k, v in t.items()
                if isinstance(v, (int, float))
            )
        else:
            t = claims()[key]["margin"]
            label = f"“{claims()[key]['quote']}”"
            values = f"margin = {t['value']:g} {t['unit']}"
        rows.append({"Claim": label[0].upper() + label[1:], "Tolerance": values or "—", "Reason": t["reason"]})
    for name, r in _read_json("paper_values.json")["_round_off"].items():
        claim = r.get("label", f"round-off margin: {name.replace('_', ' ')}")
        value = f"{r['value']:g}" + (f" {r['unit']}" if r.get("unit") else "")
        rows.append({"Claim": claim[0].upper() + claim[1:], "Tolerance": value, "Reason": r["reason"]})
    return pd.DataFrame(rows)
