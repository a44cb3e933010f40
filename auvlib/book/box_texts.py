"""Sentences of the chapter Robust performance on the vehicle.

Where the steady error is missed, study against robust against PID, and what binds.
"""

from __future__ import annotations

from .box_tables import (
    _case,
    _pct,
)

__all__ = [
    "fraction_text",
]


def steady_error_text(outcomes, kind: str, near: float = 0.8) -> str:
    """Where an autopilot misses the steady error under the moment, as one sentence.

    Among the controllable random samples that have a trim (neither reversed nor
    "no trim under M_d"), per speed: how many miss the requirement on the steady depth error
    under the moment (✘ or undecided) and how many of those need more than ``near`` of the fin
    limit to trim. The counts come from nonlinear runs (measured: the chapter does not compare
    the sentence between machines).

    Parameters
    ----------
    outcomes : pandas.DataFrame
        :func:`auvlib.study.box_study.requirement_outcomes`: the columns ``kind``, ``set``,
        ``speed``, ``reversed``, ``no trim under M_d``, ``steady error under M_d`` (✔, ✘,
        undecided or —) and ``hold fin under M_d (deg)`` are used.
    kind : str
        The autopilot (``"study"``, ``"robust"`` or ``"pid"``).
    near : float
        Fraction of the Monte Carlo's fin limit above which a trim counts as close to it.

    Returns
    -------
    str
        "The {kind} autopilot misses the 1 cm under the moment, … at U m/s k of n, j of them
        trimming beyond x°; …."

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import steady_error_text
    >>> outcomes = pd.DataFrame(
    ...     {
    ...         "kind": ["robust"] * 3,
    ...         "set": ["sample"] * 3,
    ...         "speed": [1.0] * 3,
    ...         "reversed": [False] * 3,
    ...         "no trim under M_d": [False] * 3,
    ...         "steady error under M_d": ["✔", "✘", "undecided"],
    ...         "hold fin under M_d (deg)": [3.0, 13.5, 6.0],
    ...     }
    ... )
    >>> print(steady_error_text(outcomes, "robust"))
    The robust autopilot misses the 1 cm under the moment, among the controllable samples
    with a
    trim: at 1 m/s 2 of 3, 1 of them trimming beyond 12°.
    """
    from ..study.box_study import montecarlo_config

    fin_lim = float(montecarlo_config()["fin_limit_deg"])
    g = outcomes[
        (outcomes["kind"] == kind)
        & (outcomes["set"] == "sample")
        & ~outcomes["reversed"]
        & ~outcomes["no trim under M_d"]
        & outcomes["steady error under M_d"].isin(["✔", "✘", "undecided"])
    ]
    parts = []
    for U, h in g.groupby("speed", sort=True):
        miss = h[h["steady error under M_d"] != "✔"]
        close = int((miss["hold fin under M_d (deg)"] > near * fin_lim).sum())
        parts.append(f"at {U:g} m/s {len(miss)} of {len(h)}, {close} of them trimming beyond {near * fin_lim:g}°")
    return (
        f"The {kind} autopilot misses the 1 cm under the moment, among the controllable samples with a "
        "trim: " + "; ".join(parts) + "."
    )


def comparison_text(summary, kind: str = "robust", other: str = "study") -> str:
    """In which cases one autopilot meets every requirement in more of the samples than another.

    Case by case (step and speed), the share of the controllable samples meeting every
    requirement (``all met`` of the summary) of ``kind`` against ``other``; a difference of less
    than one sample counts as equal. The shares come from nonlinear runs (measured).

    Parameters
    ----------
    summary : pandas.DataFrame
        :func:`auvlib.study.box_study.box_summary`: the columns ``autopilot``,
        ``speed U (m/s)``, ``step (m)``, ``all met`` and ``samples`` are used.
    kind, other : str
        The autopilots compared.

    Returns
    -------
    str
        "The {kind} autopilot meets every requirement in a larger share of the samples than the
        {other} one in k of n cases that differ (…), and in a smaller share in …."

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import comparison_text
    >>> summary = pd.DataFrame(
    ...     {
    ...         "autopilot": ["robust", "study", "robust", "study"],
    ...         "speed U (m/s)": [1.0, 1.0, 2.5, 2.5],
    ...         "step (m)": [10.0] * 4,
    ...         "all met": [0.95, 0.90, 0.80, 0.80],
    ...         "samples": [100] * 4,
    ...     }
    ... )
    >>> print(comparison_text(summary))
    The robust autopilot meets every requirement in a larger share of the samples than the
    study
    one in 1 of 1 cases that differ (10 m at 1 m/s).
    """
    s = summary.set_index(["autopilot", "speed U (m/s)", "step (m)"])
    better, worse = [], []
    for (a, U, step), r in s.iterrows():
        if a != kind or (other, U, step) not in s.index:
            continue
        d = float(r["all met"]) - float(s.loc[(other, U, step), "all met"])
        if abs(d) * max(int(r["samples"]), 1) < 1.0:
            continue
        (better if d > 0 else worse).append(_case(step, U))
    text = f"The {kind} autopilot meets every requirement in a larger share of the samples than the {other} one"
    text += f" in {len(better)} of {len(better) + len(worse)} cases that differ"
    text += f" ({', '.join(better)})" if better else ""
    if worse:
        text += f", and in a smaller share in {', '.join(worse)}"
    return text + "."


def fraction_text(x: float) -> str:
    """A share as the book prints it (one decimal of a percent).

    Parameters
    ----------
    x : float or None
        A fraction between 0 and 1; None or NaN when it does not apply.

    Returns
    -------
    str
        "98.7 %", or "—".

    Examples
    --------
    >>> from auvlib.book.box_texts import fraction_text
    >>> fraction_text(0.98712), fraction_text(float("nan"))
    ('98.7 %', '—')
    """
    return _pct(x)


def binding_text(verdicts, summary, kind: str = "study") -> str:
    """Which requirement binds where, from the verdicts and the shares, as one or two sentences.

    If ``kind`` meets every requirement in every case, says so; otherwise which cases it meets
    in full, how many requirement–case pairs it meets (and which), and case by case the failing
    requirement met by the fewest samples. There are no digits in the text: the shares come from
    nonlinear runs and only decide which requirement is named, so the sentence is the same on
    every machine where the verdicts are.

    Parameters
    ----------
    verdicts : pandas.DataFrame
        :func:`~auvlib.study.box_verdicts.specification_verdicts` for ``kind``: ``Case`` and one
        column per requirement of :data:`auvlib.study.box_study.REQUIREMENTS` (✔, ✘,
        undecided, or — where it does not apply).
    summary : pandas.DataFrame
        :func:`auvlib.study.box_study.box_summary` (``autopilot``, ``step (m)``,
        ``speed U (m/s)`` and ``{requirement} met``).
    kind : str
        The autopilot of ``verdicts``.

    Returns
    -------
    str
        Markdown-free prose for the chapter.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import binding_text
    >>> from auvlib.study import REQUIREMENTS
    >>> verdicts = pd.DataFrame(
    ...     [{"Case": "10 m at 1 m/s", **{r: "✔" for r in REQUIREMENTS}, "settling": "✘"}]
    ... )
    >>> shares = {f"{r} met": [1.0] for r in REQUIREMENTS}
    >>> summary = pd.DataFrame(
    ...     {"autopilot": ["study"], "step (m)": [10.0], "speed U (m/s)": [1.0], **shares}
    ... )
    >>> text = binding_text(verdicts, summary)
    >>> text.startswith(
    ...     "The study autopilot meets the specification over the box in 0 of 1 cases"
    ... )
    True
    >>> text.endswith("case by case: 10 m at 1 m/s: settling.")
    True
    """
    from ..study.box_study import REQUIREMENTS

    s = summary[summary["autopilot"] == kind]
    met, pairs, smallest = [], 0, []
    for row in verdicts.to_dict("records"):
        case = s[[_case(a, b) == row["Case"] for a, b in zip(s["step (m)"], s["speed U (m/s)"], strict=True)]]
        applies = [r for r in REQUIREMENTS if row.get(r) != "—"]
        pairs += len(applies)
        met += [f"{r} at {row['Case']}" for r in applies if row[r] == "✔"]
        failing = [r for r in applies if row[r] != "✔"]
        if failing and len(case):
            worst = min(failing, key=lambda r: float(case[f"{r} met"].iloc[0]))
            smallest.append(f"{row['Case']}: {worst}")
    if len(met) == pairs:
        return (
            f"The {kind} autopilot meets every requirement over the box in every case: in at least 99 % "
            "of the controllable samples and at every controllable corner."
        )
    cases_ok = [row["Case"] for row in verdicts.to_dict("records") if all(row[r] in ("✔", "—") for r in REQUIREMENTS)]
    head = f"The {kind} autopilot meets the specification over the box in "
    head += f"{len(cases_ok)} of {len(verdicts)} cases" + (f" ({', '.join(cases_ok)})" if cases_ok else "")
    head += f"; of the {pairs} requirement–case pairs it meets {len(met)}"
    head += f" ({'; '.join(met)})" if met else ""
    return head + ". The requirement met by the fewest samples, case by case: " + "; ".join(smallest) + "."
