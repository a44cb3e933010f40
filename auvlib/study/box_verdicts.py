"""Verdicts over the REMUS box.

Whether an autopilot meets each requirement in at least 99 % of the samples and at every
corner, and the JSON of ``simulate --samples``.
"""

from __future__ import annotations

import pandas as pd

from .box_study import (
    REQUIREMENTS,
    box_summary,
)

__all__ = [
    "specification_verdicts",
]


def box_json(outcomes, args: dict | None = None) -> dict:
    """The object ``simulate --samples --json`` prints: per autopilot and case, the fractions and worst cases.

    Parameters
    ----------
    outcomes : pandas.DataFrame
        The rows of :func:`requirement_outcomes`.
    args : dict, optional
        The command's arguments; ``samples``, ``seed``, ``speeds``, ``steps`` and ``kinds``
        are copied into the object, the others dropped.

    Returns
    -------
    dict
        The kept arguments, ``cases`` (one dict per row of :func:`box_summary`:
        ``autopilot``, ``speed_m_s``, ``step_m``, the sample and corner counts,
        ``fractions`` by requirement and ``all``, ``undecided_runs``,
        ``corners_failing`` and the ``worst`` overshoot, settling over limit and pitch)
        and, when the study autopilot was flown, ``study_meets_specification`` (the rows
        of :func:`specification_verdicts`).

    Examples
    --------
    >>> from auvlib.study import box_json, requirement_outcomes, run_box_montecarlo
    >>> runs = run_box_montecarlo(
    ...     samples=2, kinds=("study", "pid"), speeds=(1.0,), steps=(1.0,), vertices=False
    ... )
    >>> j = box_json(requirement_outcomes(runs), {"samples": 2, "workers": 1})
    >>> sorted(j), [c["autopilot"] for c in j["cases"]]
    (['cases', 'samples', 'study_meets_specification'], ['study', 'pid'])
    >>> j["cases"][0]["fractions"]["all"], j["study_meets_specification"][0]["Case"]
    (1.0, '1 m at 1 m/s')
    """

    summary = box_summary(outcomes)
    cases = []
    for r in summary.to_dict("records"):
        cases.append(
            {
                "autopilot": r["autopilot"],
                "speed_m_s": r["speed U (m/s)"],
                "step_m": r["step (m)"],
                "samples": r["samples"],
                "reversed_samples": r["reversed samples"],
                "reversed_corners": r["reversed corners"],
                "no_trim_samples": r["no trim samples"],
                "no_trim_corners": r["no trim corners"],
                "fractions": {**{req: r[f"{req} met"] for req in REQUIREMENTS}, "all": r["all met"]},
                "undecided_runs": r["undecided runs"],
                "corners_failing": r["corners failing"],
                "worst": {
                    "overshoot_pct": r["worst overshoot (%)"],
                    "settling_over_limit": r["worst settling / limit"],
                    "max_pitch_deg": r["worst max |θ| (deg)"],
                },
            }
        )
    out = {k: v for k, v in (args or {}).items() if k in ("samples", "seed", "speeds", "steps", "kinds")}
    out["cases"] = cases
    if "study" in set(outcomes["kind"]):
        verdicts = specification_verdicts(outcomes, "study")
        out["study_meets_specification"] = verdicts.to_dict(orient="records")
    return out


def specification_verdicts(outcomes, kind: str = "study", fraction: float = 0.99):
    """Point by point whether ``kind`` meets the specification over the box: per case and requirement.

    ✔ when, among the controllable random samples, the share of ✔ runs is at least ``fraction``
    even if every undecided run were ✘, and every controllable corner is ✔; ✘ when the share is
    below ``fraction`` even if every undecided run were ✔, or a corner is not ✔ (✘ or undecided:
    the corners are a finite set that must each be shown to meet the limit); undecided otherwise.

    Parameters
    ----------
    outcomes : pandas.DataFrame
        The rows of :func:`requirement_outcomes`.
    kind : str
        The autopilot judged.
    fraction : float
        Share of the controllable random samples that must meet a requirement.

    Returns
    -------
    pandas.DataFrame
        One row per case (``Case``: ``"<step> m at <speed> m/s"``) with one column per
        :data:`REQUIREMENTS`: ✔, ✘, ``undecided``, or ``—`` where it applies to no run.

    Examples
    --------
    >>> from auvlib.study import (
    ...     requirement_outcomes,
    ...     run_box_montecarlo,
    ...     specification_verdicts,
    ... )
    >>> runs = run_box_montecarlo(
    ...     samples=2, kinds=("study", "pid"), speeds=(1.0,), steps=(1.0,), vertices=False
    ... )
    >>> v = specification_verdicts(requirement_outcomes(runs))
    >>> v.iloc[0].tolist()
    ['1 m at 1 m/s', '✔', '✔', '✔', '—', '✔', '✔']
    >>> specification_verdicts(requirement_outcomes(runs), "pid").loc[0, "overshoot"]
    '✘'
    """
    from ..study.box_study import REQUIREMENTS

    rows = []
    g0 = outcomes[(outcomes["kind"] == kind) & ~outcomes["reversed"]]
    for (U, step), g in g0.groupby(["speed", "step"], sort=False):
        row = {"Case": f"{step:g} m at {U:g} m/s"}
        for req in REQUIREMENTS:
            s = g[(g["set"] == "sample") & (g[req] != "—")][req]
            v = g[(g["set"] == "vertex") & (g[req] != "—")][req]
            if s.empty and v.empty:
                row[req] = "—"
                continue
            n = len(s)
            yes, und = int((s == "✔").sum()), int((s == "undecided").sum())
            low, high = (yes / n, (yes + und) / n) if n else (1.0, 1.0)
            # every corner must clear the limit by the band: a corner inside the band (undecided) is
            # not shown to meet it and counts as failing, so a corner that rounding moves between ✘ and
            # undecided cannot move the case's verdict
            corners_fail = bool((v != "✔").any())
            if low >= fraction and not corners_fail:
                row[req] = "✔"
            elif high < fraction or corners_fail:
                row[req] = "✘"
            else:
                row[req] = "undecided"
        rows.append(row)
    return pd.DataFrame(rows)
