"""Tables of the chapter Robust performance on the vehicle (display strings, portable digits).

The numbers come from :mod:`auvlib.vehicle.coefficient_box`, :mod:`auvlib.vehicle.remus_linear`,
:mod:`auvlib.vehicle.box_design`, :mod:`auvlib.vehicle.hinf_autopilot` and :mod:`auvlib.study.box_study`;
digits from :mod:`auvlib.base.digits`. A verdict is computed with its band
(:func:`auvlib.base.verdicts.verdict`), never typed.

The Monte Carlo tables and sentences (:func:`montecarlo_table`, :func:`worst_table`,
:func:`~auvlib.book.box_texts.steady_error_text`,
:func:`~auvlib.book.box_texts.comparison_text`, :func:`~auvlib.book.box_texts.binding_text`)
take the outcomes of
:func:`auvlib.study.box_study.requirement_outcomes` or their summary
(:func:`auvlib.study.box_study.box_summary`): shares of nonlinear runs, whose digits are not
portable, so the chapter marks their cells as not compared.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..base.digits import shown
from .vehicle_tables import _prose

__all__ = [
    "box_parameter_table",
    "design_table",
    "montecarlo_table",
    "reversal_table",
    "worst_table",
]


def _range(p) -> str:
    if p.kind == "factor":
        return f"{p.low:g}× – {p.high:g}×"
    if p.kind == "munk_fraction":
        return f"{100 * p.low:g} – {100 * p.high:g} %"
    if p.kind == "speed_factor":
        return f"{100 * (p.low - 1):+g} % – {100 * (p.high - 1):+g} %"
    if p.kind == "value" and p.coefficients == ("zG",):
        return f"{100 * p.low:g} – {100 * p.high:g} cm"
    return f"{p.low:g} – {p.high:g}"


def _nominal(p) -> str:
    if p.kind == "munk_fraction":
        return f"{100 * p.nominal:g} %"
    if p.kind == "value" and p.coefficients == ("zG",):
        return f"{100 * p.nominal:g} cm"
    if p.kind in ("factor", "speed_factor"):
        return f"{p.nominal:g}×"
    return f"{p.nominal:g}"


def box_parameter_table():
    """The nine parameters of ``data/remus_box.json``: range, Prestero's value and the reason.

    Returns
    -------
    pandas.DataFrame
        One row per parameter of :func:`auvlib.vehicle.coefficient_box.remus_box`, columns
        ``Parameter`` (label), ``Range`` (factors as "0.5× – 1.2×", the Munk fraction and the
        speed in %, :math:`z_G` in cm), ``Prestero`` (the nominal value in the same form) and
        ``Reason`` (why the range, from the data file); the data file's code names of the
        coefficients (``M_uuds``) are written as symbols.

    Examples
    --------
    >>> from auvlib.book import box_parameter_table
    >>> table = box_parameter_table()
    >>> table.shape
    (9, 4)
    >>> table.loc[0, ["Range", "Prestero"]].tolist()
    ['0.5× – 1.2×', '1×']
    """
    from ..vehicle.coefficient_box import remus_box

    return pd.DataFrame(
        [
            {"Parameter": _prose(p.label), "Range": _range(p), "Prestero": _nominal(p), "Reason": _prose(p.reason)}
            for p in remus_box().parameters
        ]
    )


def reversal_table(speeds=(1.0, 1.5, 2.0, 2.5), samples: int = 1000):
    """Per scheduled speed: how many corners and random samples of the box reverse the stern plane.

    A vehicle is reversed when its fin drives the depth the wrong way in steady state
    (:func:`auvlib.vehicle.remus_linear.control_reversed`): no controller designed for the nominal
    vehicle can control it, so the Monte Carlo leaves it out of the shares.

    Parameters
    ----------
    speeds : sequence of float
        Scheduled forward speeds U (m/s).
    samples : int
        Number of random samples of the box (``RemusBox.samples`` of :func:`auvlib.vehicle.coefficient_box.remus_box`);
        the 512 corners are always counted.

    Returns
    -------
    pandas.DataFrame
        One row per speed: ``U (m/s)``, ``ż/δs, Prestero (m/s per rad)`` (the steady dive rate
        per radian of fin of the nominal vehicle, :func:`auvlib.vehicle.remus_linear.depth_rate_per_fin`),
        ``reversed corners`` and ``reversed samples`` ("k of n").

    Raises
    ------
    ParameterError
        If a speed is not positive or ``samples`` is below 1 (:mod:`auvlib.base.errors`).

    Examples
    --------
    >>> from auvlib.book import reversal_table
    >>> table = reversal_table(speeds=(1.0,), samples=10)
    >>> table.columns.tolist()
    ['U (m/s)', 'ż/δs, Prestero (m/s per rad)', 'reversed corners', 'reversed samples']
    >>> table.loc[0, "ż/δs, Prestero (m/s per rad)"]
    '2.093'
    """
    from ..vehicle.coefficient_box import remus_box
    from ..vehicle.remus_linear import control_reversed, depth_rate_per_fin

    box = remus_box()
    corners, drawn = box.vertices(), box.samples(samples)
    rows = []
    for U in speeds:
        rc = sum(control_reversed(box.vehicle(s, U)) for s in corners)
        rs = sum(control_reversed(box.vehicle(s, U)) for s in drawn)
        rows.append(
            {
                "U (m/s)": f"{U:g}",
                "ż/δs, Prestero (m/s per rad)": shown(depth_rate_per_fin(U)),
                "reversed corners": f"{rc} of {len(corners)}",
                "reversed samples": f"{rs} of {len(drawn)}",
            }
        )
    return pd.DataFrame(rows)


def trim_table(speeds=(1.0, 1.5, 2.0, 2.5), samples: int = 1000, moment: float | None = None):
    """Per scheduled speed: the trim that holds the depth under the Monte Carlo's moment.

    For Prestero's vehicle the fin and pitch angles of the depth-hold trim
    (:func:`auvlib.vehicle.remus_linear.depth_hold_trim`) under the constant pitch moment of the
    Monte Carlo, and how many corners and random samples need more than the fin limit (or more
    than the pitch limit) for it (:func:`auvlib.study.box_study.no_trim_within_limits`, decided
    with the verdict band).

    Parameters
    ----------
    speeds : sequence of float
        Scheduled forward speeds U (m/s).
    samples : int
        Number of random samples of the box; the 512 corners are always counted.
    moment : float, optional
        Disturbing pitch moment :math:`M_d` (N m); default ``disturbance_N_m`` of the
        Monte Carlo (:func:`auvlib.study.box_study.montecarlo_config`).

    Returns
    -------
    pandas.DataFrame
        One row per speed: ``U (m/s)``, ``Prestero: fin, pitch (°)``, ``no trim: corners`` and
        ``no trim: samples`` ("k of n").

    Raises
    ------
    ParameterError
        If a speed is not positive or ``samples`` is below 1 (:mod:`auvlib.base.errors`).

    Examples
    --------
    >>> from auvlib.book import trim_table
    >>> table = trim_table(speeds=(1.0,), samples=10)
    >>> table.loc[0, "Prestero: fin, pitch (°)"]
    '4.922, -1.483'
    >>> table.loc[0, "no trim: samples"].endswith("of 10")
    True
    """
    from ..study.box_study import montecarlo_config, no_trim_within_limits
    from ..vehicle.coefficient_box import remus_box
    from ..vehicle.remus_linear import depth_hold_trim

    cfg = montecarlo_config()
    md = float(cfg["disturbance_N_m"]) if moment is None else float(moment)
    box = remus_box()
    corners, drawn = box.vertices(), box.samples(samples)

    def no_trim(s, U):
        th, d = depth_hold_trim(box.vehicle(s, U), md)
        return bool(no_trim_within_limits(math.degrees(d), math.degrees(th)))

    rows = []
    for U in speeds:
        th, d = depth_hold_trim(box.vehicle(box.nominal(), U), md)
        rows.append(
            {
                "U (m/s)": f"{U:g}",
                "Prestero: fin, pitch (°)": f"{shown(math.degrees(d))}, {shown(math.degrees(th))}",
                "no trim: corners": f"{sum(no_trim(s, U) for s in corners)} of {len(corners)}",
                "no trim: samples": f"{sum(no_trim(s, U) for s in drawn)} of {len(drawn)}",
            }
        )
    return pd.DataFrame(rows)


def design_table(speeds=(1.0, 1.5, 2.0, 2.5)):
    """The multi-model choice of the rate damper at each speed, against the study autopilot's gain.

    For the ``"robust"`` autopilot (:func:`auvlib.vehicle.hinf_autopilot.study_design` with
    ``box=True``) every candidate rate gain :math:`c` (:math:`k_q = c/U`) with its verdict over
    the box's controllable corners (stable when the worst closed-loop real part is left of
    ``-box_margin``), the gain and pitch-reference rate limit chosen, and whether the choice is
    stable with margin at every corner; beside it, how many corners the study autopilot's own
    gain leaves unstable (:func:`auvlib.vehicle.box_design.box_stability`).

    Parameters
    ----------
    speeds : sequence of float
        Scheduled forward speeds U (m/s).

    Returns
    -------
    pandas.DataFrame
        One row per speed: ``U (m/s)``, ``study: corners unstable`` ("k of n", with the
        undecided ones within ±margin of the axis), ``robust: candidates c (kq = c/U)``,
        ``chosen kq (rad per rad/s)``, ``chosen θ_ref rate limit (°/s)``, ``controllable
        corners``, ``all stable with margin`` and ``design verified`` (yes/no).

    Raises
    ------
    ParameterError
        If a speed is outside the scheduled range of the study autopilot, 0.5 to 4 m/s
        (:mod:`auvlib.base.errors`).

    Examples
    --------
    The multi-model design searches every candidate over the 512 corners of the box: about two
    minutes per speed, too long for a doctest.

    >>> from auvlib.book import design_table
    >>> table = design_table(speeds=(1.0,))  # doctest: +SKIP
    >>> table.loc[0, "all stable with margin"]  # doctest: +SKIP
    'yes'
    """
    from ..vehicle.box_design import box_stability
    from ..vehicle.hinf_autopilot import study_design

    rows = []
    for U in speeds:
        nominal = study_design(U)
        ab = box_stability(U, nominal.inner.K, nominal.outer.K, nominal.kq)
        d = study_design(U, box=True)
        seen, parts = set(), []
        for t in d.rate_gain_tried:  # one entry per c (each stable c is tried with several pitch-rate limits)
            if t["rate_gain_kq0"] not in seen:
                seen.add(t["rate_gain_kq0"])
                verdict = "stable" if t["worst_abscissa"] < -d.box_margin else "unstable"
                parts.append(f"{t['rate_gain_kq0']:g}: {verdict}")
        tried = ", ".join(parts)
        rate = "none" if d.pitch_ref_rate is None else f"{math.degrees(d.pitch_ref_rate):g}"
        rows.append(
            {
                "U (m/s)": f"{U:g}",
                "study: corners unstable": _unstable_count(ab, d.box_margin),
                "robust: candidates c (kq = c/U)": tried,
                "chosen kq (rad per rad/s)": shown(d.kq),
                "chosen θ_ref rate limit (°/s)": rate,
                "controllable corners": str(d.box_abscissae.size),
                "all stable with margin": "yes" if d.box_robust else "no",
                "design verified": "yes" if d.verified else "no",
            }
        )
    return pd.DataFrame(rows)


def _unstable_count(abscissae, margin: float) -> str:
    """Corners whose worst pole is right of +margin, and those within ±margin of the axis (undecided)."""
    ab = np.asarray(abscissae)
    unstable, undecided = int((ab > margin).sum()), int((np.abs(ab) <= margin).sum())
    text = f"{unstable} of {ab.size}"
    return text + (f" ({undecided} undecided)" if undecided else "")


def montecarlo_table(summary, part: int | None = None):
    """The Monte Carlo summary as percentages (measured: nonlinear-run digits, not portable).

    Parameters
    ----------
    summary : pandas.DataFrame
        :func:`auvlib.study.box_study.box_summary`: ``autopilot``, ``step (m)``,
        ``speed U (m/s)``, ``{requirement} met`` for each of
        :data:`auvlib.study.box_study.REQUIREMENTS`, and for ``part`` 2 or None also
        ``reversed samples``, ``no trim samples``, ``all met`` and ``corners failing``.
    part : {1, 2, None}
        1: the first four requirements; 2: the settling requirements, all together and the
        failing corners (two tables that fit the page); None: everything.

    Returns
    -------
    pandas.DataFrame
        ``Autopilot``, ``Case`` ("10 m at 1 m/s"), the shares of the requirements in percent at
        one decimal ("—" where a requirement does not apply), after the steady error the number of
        samples with ``no trim under M_d`` (left out of that share), and for parts 2 and None
        ``Reversed samples``, ``all`` and ``corners failing``.

    Raises
    ------
    KeyError
        If ``part`` is not 1, 2 or None, or ``summary`` lacks a column the part needs.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import montecarlo_table
    >>> from auvlib.study import REQUIREMENTS
    >>> summary = pd.DataFrame(
    ...     {
    ...         "autopilot": ["study"],
    ...         "step (m)": [10.0],
    ...         "speed U (m/s)": [1.0],
    ...         **{f"{r} met": [1.0] for r in REQUIREMENTS},
    ...         "steady error under M_d met": [0.987],
    ...         "no trim samples": [4],
    ...     }
    ... )
    >>> montecarlo_table(summary, part=1).iloc[0].tolist()
    ['study', '10 m at 1 m/s', '100.0 %', '100.0 %', '100.0 %', '98.7 %', '4']
    """
    from ..study.box_study import REQUIREMENTS

    out = pd.DataFrame(
        {
            "Autopilot": summary["autopilot"],
            "Case": [_case(s, u) for s, u in zip(summary["step (m)"], summary["speed U (m/s)"], strict=True)],
        }
    )
    reqs = {1: REQUIREMENTS[:4], 2: REQUIREMENTS[4:], None: REQUIREMENTS}[part]
    if part in (2, None):
        out["Reversed samples"] = [f"{n}" for n in summary["reversed samples"]]
    for req in reqs:
        out[req] = [_pct(x) for x in summary[f"{req} met"]]
        if req == "steady error under M_d":
            # the samples left out of that share: no fin within its limit holds the depth
            out["no trim under M_d"] = [
                "—" if math.isnan(x) else str(n)
                for n, x in zip(summary["no trim samples"], summary[f"{req} met"], strict=True)
            ]
    if part in (2, None):
        out["all"] = [_pct(x) for x in summary["all met"]]
        out["corners failing"] = [str(n) for n in summary["corners failing"]]
    return out


def _case(step, speed) -> str:
    return f"{step:g} m at {speed:g} m/s"


def _pct(x) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    return f"{100 * x:.1f} %"


def worst_table(outcomes):
    r"""Worst controllable run of each autopilot per requirement metric (measured values).

    For each autopilot, the run with the largest overshoot, the largest pitch and the largest
    settling time over its limit (a run that never settles is ∞), among the runs that are not
    reversed, with the sample's parameters.

    Parameters
    ----------
    outcomes : pandas.DataFrame
        :func:`auvlib.study.box_study.requirement_outcomes`: the columns ``kind``,
        ``reversed``, ``overshoot_frac``, ``max_pitch_deg``, ``settling_time``,
        ``settling limit (s)``, ``step``, ``speed``, ``set``, ``index`` and the sample's
        ``fin``, ``munk``, ``zG``, ``servo_tau`` (and ``speed_factor`` if present) are used.

    Returns
    -------
    pandas.DataFrame
        Three rows per autopilot: ``Autopilot``, ``Worst`` (overshoot, max \|θ\|, settling / its
        limit), ``Value``, ``Case``, ``Sample`` (set and index), ``fin``, ``Munk``, ``z_G``,
        ``τ`` and ``U`` (the sample's actual speed, if the box varies it).

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import worst_table
    >>> outcomes = pd.DataFrame(
    ...     {
    ...         "kind": ["study", "study"],
    ...         "reversed": [False, False],
    ...         "overshoot_frac": [0.01, 0.03],
    ...         "max_pitch_deg": [21.0, 18.0],
    ...         "settling_time": [40.0, float("inf")],
    ...         "settling limit (s)": [60.0, 60.0],
    ...         "step": [10.0, 10.0],
    ...         "speed": [1.0, 1.0],
    ...         "set": ["sample", "vertex"],
    ...         "index": [3, 17],
    ...         "fin": [0.8, 0.5],
    ...         "munk": [1.0, 0.0],
    ...         "zG": [0.0196, 0.01],
    ...         "servo_tau": [0.1, 0.2],
    ...     }
    ... )
    >>> for row in worst_table(outcomes)[["Worst", "Value", "Sample"]].to_numpy().tolist():
    ...     print(row)
    ['overshoot', '3.000%', 'vertex 17']
    ['max |θ|', '21.00°', 'sample 3']
    ['settling / its limit', '∞', 'vertex 17']
    """
    rows = []
    ok = outcomes[~outcomes["reversed"]]
    for kind, g in ok.groupby("kind", sort=False):
        for label, col, scale, unit in (
            ("overshoot", "overshoot_frac", 100.0, "%"),
            ("max |θ|", "max_pitch_deg", 1.0, "°"),
            ("settling / its limit", "settling ratio", 1.0, ""),
        ):
            vals = g[col] if col != "settling ratio" else g["settling_time"] / g["settling limit (s)"]
            i = int(np.nanargmax(np.where(np.isfinite(vals), vals, np.inf)))
            r = g.iloc[i]
            v = float(vals.iloc[i]) * scale
            rows.append(
                {
                    "Autopilot": kind,
                    "Worst": label,
                    "Value": ("∞" if math.isinf(v) else f"{shown(v)}{unit}"),
                    "Case": f"{r['step']:g} m at {r['speed']:g} m/s",
                    "Sample": f"{r['set']} {r['index']}",
                    "fin": f"{r['fin']:.2f}×",
                    "Munk": f"{100 * r['munk']:.0f} %",
                    "z_G": f"{100 * r['zG']:.2f} cm",
                    "τ": f"{r['servo_tau']:.3f} s",
                    "U": f"{r['speed'] * r['speed_factor']:.2f} m/s" if "speed_factor" in r else "",
                }
            )
    return pd.DataFrame(rows)
