"""The section-3 requirements of the vehicle autopilots (``data/autopilot.json``) and their
verdicts on measured runs, as tables.
"""

from __future__ import annotations

import math

import pandas as pd

from ..base.digits import shown
from ..base.verdicts import verdict
from ..vehicle.specification import verdict_band
from .vehicle_tables import (
    _RUN,
    _seconds,
    _small,
)

#: The autopilots as the tables name them (the kinds are code names: "pid").
_READER_NAMES = {"pid": "PID", "study": "study"}


def _reader(kind: str) -> str:
    return _READER_NAMES.get(kind, kind)


def _requirement_text(requirement: str) -> str:
    # "settling no later than pid" -> "settling no later than the PID"
    head, sep, other = requirement.partition(" no later than ")
    return f"{head}{sep}the {_reader(other)}" if sep else requirement


def requirements() -> dict:
    """The specification of the study autopilot (``data/autopilot.json``, key ``requirements``).

    Design requirements, not results: the largest overshoot (%) and pitch (°), the settling-time
    limits of the specified runs, the largest steady error under the disturbance (cm) and the
    longest time at the fin limit after arrival (s).

    Returns
    -------
    dict
        ``max_overshoot_pct``, ``max_pitch_deg``, ``settling_limits_s`` (a list of
        ``{"step_m", "speed_m_s", "limit_s"}``), ``max_disturbance_error_cm``,
        ``max_fin_limit_after_arrival_s``, ``reasons`` (why each requirement) and their
        ``_comment`` entries.

    Examples
    --------
    >>> from auvlib.book import requirements
    >>> spec = requirements()
    >>> spec["max_overshoot_pct"], spec["max_pitch_deg"], spec["settling_limits_s"][0]
    (5.0, 30.0, {'step_m': 10.0, 'speed_m_s': 1.0, 'limit_s': 110.0})
    """
    from ..vehicle.specification import autopilot_data

    return autopilot_data()["requirements"]


def requirement_verdicts(df, disturbed=None, kind: str = "study", baseline: str = "pid", box=None):
    """Every requirement on ``kind``, measured on its runs and on ``baseline``'s, with verdicts.

    Parameters
    ----------
    df : pandas.DataFrame
        :func:`auvlib.study.autopilot_study.compare_autopilots` output with runs of both autopilots.
    disturbed : pandas.DataFrame, optional
        :func:`auvlib.study.autopilot_study.disturbance_table` output (rows of the disturbance
        requirement).
    box : pandas.DataFrame, optional
        :func:`auvlib.study.autopilot_study.robust_nonlinear_table` output with runs of both
        autopilots (rows of the robustness requirement: the worst overshoot, pitch and, where
        the run is capped, settling time over the nominal vehicle and the 8 vertices of the
        Section 6 box). Only its speeds among the study runs of ``df`` are checked.
    kind, baseline : str
        The autopilot under test and the one it must settle no later than.

    Returns
    -------
    pandas.DataFrame
        Numbers, not strings: ``requirement``, ``run``, ``limit``, ``unit``, ``study``,
        ``baseline`` (measured values; NaN where the requirement has no baseline value) and
        ``study verdict``, ``baseline verdict`` (:func:`auvlib.base.verdicts.verdict` with
        :func:`auvlib.vehicle.specification.verdict_band`: ✔, ✘ or undecided; "—" where the
        requirement is not the baseline's: settling against itself). Settling limits apply to
        the runs named in ``requirements()["settling_limits_s"]``, the rest to every run.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import requirement_verdicts
    >>> df = pd.DataFrame(
    ...     {
    ...         "autopilot": ["study", "pid"],
    ...         "speed U (m/s)": [1.0, 1.0],
    ...         "step (m)": [10.0, 10.0],
    ...         "overshoot (%)": [0.0, 7.5],
    ...         "max |θ| (deg)": [27.0, 29.9],
    ...         "settling 2 % (s)": [62.0, 80.0],
    ...     }
    ... )
    >>> v = requirement_verdicts(df)
    >>> for row in (
    ...     v[["requirement", "limit", "study verdict", "baseline verdict"]]
    ...     .to_numpy()
    ...     .tolist()
    ... ):
    ...     print(row)
    ['overshoot', 5.0, '✔', '✘']
    ['max |θ|', 30.0, '✔', 'undecided']
    ['settling 2 %', 110.0, '✔', '✔']
    ['settling no later than pid', 80.0, '✔', '—']
    """
    spec = requirements()
    band = verdict_band()
    limits = {(x["step_m"], x["speed_m_s"]): x["limit_s"] for x in spec["settling_limits_s"]}
    over, pitch = spec["max_overshoot_pct"], spec["max_pitch_deg"]
    rows = []
    runs = df[df["autopilot"] == kind]
    base = df[df["autopilot"] == baseline].set_index(["speed U (m/s)", "step (m)"])

    def add(req, run, limit, unit, v, vb, base_applies=True):
        rows.append(
            {
                "requirement": req,
                "run": run,
                "limit": float(limit),
                "unit": unit,
                "study": float(v),
                "baseline": math.nan if vb is None else float(vb),
                "study verdict": verdict(float(v), float(limit), band),
                "baseline verdict": verdict(float(vb), float(limit), band) if base_applies and vb is not None else "—",
            }
        )

    for r in runs.to_dict("records"):
        U, step = r["speed U (m/s)"], r["step (m)"]
        run = f"{step:g} m at {U:g} m/s"
        b = base.loc[(U, step)] if (U, step) in base.index else None
        add("overshoot", run, over, "%", r["overshoot (%)"], None if b is None else b["overshoot (%)"])
        add("max |θ|", run, pitch, "°", r["max |θ| (deg)"], None if b is None else b["max |θ| (deg)"])
        ts = r["settling 2 % (s)"]
        if (step, U) in limits:
            tb = None if b is None else b["settling 2 % (s)"]
            add("settling 2 %", run, limits[(step, U)], "s", ts, tb)
        if b is not None:
            add(f"settling no later than {baseline}", run, b["settling 2 % (s)"], "s", ts, None, False)
    if disturbed is not None:
        lim = spec["max_disturbance_error_cm"]
        dis = disturbed.set_index(["autopilot", "speed U (m/s)", "moment M_d (N m)"])["steady-state error (cm)"]
        for r in disturbed[disturbed["autopilot"] == kind].to_dict("records"):
            U, md = r["speed U (m/s)"], r["moment M_d (N m)"]
            key = (baseline, U, md)
            vb = abs(dis[key]) if key in dis.index else None
            run = f"10 m at {U:g} m/s, $M_d$ = {md:g} N m"
            add("|steady-state error|", run, lim, "cm", abs(r["steady-state error (cm)"]), vb)
    if box is not None:
        speeds = set(runs["speed U (m/s)"])
        worst = box.set_index(["autopilot", "speed U (m/s)", "step (m)"])
        for r in box[(box["autopilot"] == kind) & box["speed U (m/s)"].isin(speeds)].to_dict("records"):
            U, step = r["speed U (m/s)"], r["step (m)"]
            key = (baseline, U, step)
            b = worst.loc[key] if key in worst.index else None
            run = f"{step:g} m at {U:g} m/s, nominal and 8 vertices"
            for req, col, limit, unit in (
                ("overshoot over the box", "worst overshoot (%)", over, "%"),
                ("max |θ| over the box", "worst max |θ| (deg)", pitch, "°"),
                ("settling 2 % over the box", "worst settling 2 % (s)", limits.get((step, U)), "s"),
            ):
                if limit is not None:
                    add(req, run, limit, unit, r[col], None if b is None else b[col])
    return pd.DataFrame(rows)


def specification_table(fin_limit_deg: float | None = None) -> pd.DataFrame:
    """The specification itself: each requirement, its limit and why, before any run.

    The settling caps are set beside the hard-over bound of their run on Prestero's vehicle
    (:func:`~auvlib.vehicle.depth_run.hard_over_bound`: fin hard over from the start, the
    fastest any autopilot with this fin can reach the band), so the reader sees how much
    slack each cap leaves.

    Parameters
    ----------
    fin_limit_deg : float, optional
        Fin travel of the hard-over runs (default ``fin_limit_deg`` of ``data/autopilot.json``).

    Returns
    -------
    pandas.DataFrame
        ``Requirement``, ``Limit`` and ``Why``: overshoot, largest pitch, one settling row per
        capped run (with its hard-over bound and the cap's multiple of it), settling against
        the PID, the steady error under the disturbance moment, and the same overshoot, pitch
        and settling limits at every vertex of the Section 6 box.

    Examples
    --------
    >>> from auvlib.book import specification_table
    >>> t = specification_table()
    >>> t["Requirement"].tolist()[:3]
    ['overshoot', 'max |θ|', 'settling 2 %, 10 m at 1 m/s']
    >>> t.loc[2, "Limit"]
    '≤ 110 s'
    """
    from ..vehicle.depth_run import hard_over_bound
    from ..vehicle.specification import autopilot_data

    spec = requirements()
    why = spec["reasons"]
    lim = float(autopilot_data()["fin_limit_deg"]) if fin_limit_deg is None else float(fin_limit_deg)
    rows = [
        ("overshoot", f"≤ {spec['max_overshoot_pct']:g} %", why["overshoot"]),
        ("max |θ|", f"≤ {spec['max_pitch_deg']:g}°", why["max |θ|"]),
    ]
    for x in spec["settling_limits_s"]:
        bound = hard_over_bound(float(x["speed_m_s"]), float(x["step_m"]), fin_limit_deg=lim)
        rows.append(
            (
                f"settling 2 %, {x['step_m']:g} m at {x['speed_m_s']:g} m/s",
                f"≤ {x['limit_s']:g} s",
                f"{why['settling 2 %']}: the hard-over bound of this run is {shown(bound, 'fast')} s, "
                f"the cap {shown(float(x['limit_s']) / bound, 'fast')} times that",
            )
        )
    rows += [
        ("settling no later than the PID", "≤ the PID's, same run", why["settling no later than"]),
        (
            "|steady-state error| under the moment",
            f"≤ {spec['max_disturbance_error_cm']:g} cm",
            why["|steady-state error|"],
        ),
        (
            "overshoot, max |θ| and settling 2 % over the box: the nominal vehicle and each of the 8 vertices",
            "the limits above",
            why["over the box"],
        ),
    ]
    return pd.DataFrame(rows, columns=["Requirement", "Limit", "Why"])


def _limit_text(r) -> str:
    if r["requirement"].startswith("settling no later"):
        return f"≤ {_seconds(r['limit'], ' s')}"
    return f"≤ {r['limit']:g} {r['unit']}".replace(" °", "°")


def requirements_table(verdicts, kind: str = "study", baseline: str = "pid"):
    """The verdicts of :func:`requirement_verdicts` as the book shows them (no measured digits).

    The settling time against the baseline's is listed without the baseline's number: its
    digits differ between machines, its verdict does not.

    Parameters
    ----------
    verdicts : pandas.DataFrame
        :func:`requirement_verdicts`.
    kind, baseline : str
        Headers of the two verdict columns.

    Returns
    -------
    pandas.DataFrame
        ``Requirement``, ``Run``, ``Limit``, and ``kind`` and ``baseline`` verdicts (✔, ✘,
        undecided, or — where the requirement is not the baseline's); the PID is headed "PID".

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import requirements_table
    >>> verdicts = pd.DataFrame(
    ...     {
    ...         "requirement": ["overshoot", "settling no later than pid"],
    ...         "run": ["10 m at 1 m/s"] * 2,
    ...         "limit": [5.0, 80.0],
    ...         "unit": ["%", "s"],
    ...         "study": [0.0, 62.0],
    ...         "baseline": [7.5, float("nan")],
    ...         "study verdict": ["✔", "✔"],
    ...         "baseline verdict": ["✘", "—"],
    ...     }
    ... )
    >>> for row in requirements_table(verdicts).to_numpy().tolist():
    ...     print(row)
    ['overshoot', '10 m at 1 m/s', '≤ 5 %', '✔', '✘']
    ['settling no later than the PID', '10 m at 1 m/s', "≤ the PID's", '✔', '—']
    """
    return pd.DataFrame(
        {
            "Requirement": [_requirement_text(r) for r in verdicts["requirement"]],
            "Run": verdicts["run"],
            "Limit": [
                f"≤ the {_reader(baseline)}'s" if r["requirement"].startswith("settling no later") else _limit_text(r)
                for r in verdicts.to_dict("records")
            ],
            _reader(kind): verdicts["study verdict"],
            _reader(baseline): verdicts["baseline verdict"],
        }
    )


def _measured(x: float, unit: str) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    if unit == "s":
        return _seconds(x, " s")
    if unit == "cm":
        return _small(x, 0.01, ceiling=100.0) + " cm"
    return f"{shown(x, _RUN)} {unit}".replace(" °", "°")


def requirements_measured(verdicts, kind: str = "study", baseline: str = "pid"):
    """The measured values behind :func:`requirements_table` (digits of nonlinear runs: not portable).

    Parameters
    ----------
    verdicts : pandas.DataFrame
        :func:`requirement_verdicts`.
    kind, baseline : str
        Prefixes of the two measured columns.

    Returns
    -------
    pandas.DataFrame
        ``Requirement``, ``Run``, ``Limit``, ``{kind} measured`` and ``{baseline} measured``
        (two digits with the unit; "—" where there is no value).

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import requirements_measured
    >>> verdicts = pd.DataFrame(
    ...     {
    ...         "requirement": ["max |θ|"],
    ...         "run": ["10 m at 1 m/s"],
    ...         "limit": [30.0],
    ...         "unit": ["°"],
    ...         "study": [27.04],
    ...         "baseline": [29.91],
    ...     }
    ... )
    >>> requirements_measured(verdicts).iloc[0].tolist()
    ['max |θ|', '10 m at 1 m/s', '≤ 30°', '27°', '30°']
    """
    return pd.DataFrame(
        {
            "Requirement": [_requirement_text(r) for r in verdicts["requirement"]],
            "Run": verdicts["run"],
            "Limit": [_limit_text(r) for r in verdicts.to_dict("records")],
            f"{_reader(kind)} measured": [_measured(r["study"], r["unit"]) for r in verdicts.to_dict("records")],
            f"{_reader(baseline)} measured": [_measured(r["baseline"], r["unit"]) for r in verdicts.to_dict("records")],
        }
    )


def requirements_summary(verdicts, kind: str = "study", column: str = "study verdict") -> str:
    """One sentence from the verdicts: whether ``kind`` meets its specification, and what fails if not.

    Parameters
    ----------
    verdicts : pandas.DataFrame
        :func:`requirement_verdicts` (``requirement``, ``run`` and ``study verdict`` are used).
    kind : str
        The autopilot, for the sentence.
    column : str
        The verdict column read: ``"study verdict"`` or ``"baseline verdict"`` (the rows
        marked "—", requirements that are not the baseline's, are left out).

    Returns
    -------
    str
        "The {kind} design meets its specification: …" or "… does not meet its specification:
        requirement on run (verdict); …."

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import requirements_summary
    >>> verdicts = pd.DataFrame(
    ...     {"requirement": ["overshoot", "max |θ|"], "run": ["10 m at 1 m/s"] * 2}
    ... )
    >>> verdicts["study verdict"] = ["✔", "undecided"]
    >>> print(requirements_summary(verdicts))
    The study design does not meet its specification: max |θ| on 10 m at 1 m/s
    (undecided).
    """
    rows = verdicts[verdicts[column] != "—"]
    bad = rows[rows[column] != "✔"]
    if bad.empty:
        return (
            f"The {kind} design meets its specification: every requirement holds on every run with "
            f"more than the stated band of {100 * verdict_band():g} % of its limit."
        )
    items = [f"{_requirement_text(r['requirement'])} on {r['run']} ({r[column]})" for r in bad.to_dict("records")]
    return f"The {kind} design does not meet its specification: " + "; ".join(items) + "."
