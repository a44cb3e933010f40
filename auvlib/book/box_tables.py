"""Tables of the chapter Robust performance on the vehicle (display strings, portable digits).

The numbers come from :mod:`auvlib.vehicle.coefficient_box`, :mod:`auvlib.vehicle.remus`,
:mod:`auvlib.vehicle.autopilot`
and :mod:`auvlib.study.box_study`; digits from :mod:`auvlib.base.digits`.  A verdict is computed with
its band (:func:`auvlib.book.vehicle_tables.verdict`), never typed.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..base.digits import shown

__all__ = [
    "box_parameter_table",
    "design_table",
    "fraction_text",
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
    """The nine parameters of ``data/remus_box.json``: range, Prestero's value and the reason."""
    from ..vehicle.coefficient_box import remus_box

    return pd.DataFrame(
        [
            {"Parameter": p.label, "Range": _range(p), "Prestero": _nominal(p), "Reason": p.reason}
            for p in remus_box().parameters
        ]
    )


def reversal_table(speeds=(1.0, 1.5, 2.0, 2.5), samples: int = 1000):
    """Per scheduled speed: how many corners and random samples of the box reverse the stern plane."""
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
    """Per scheduled speed: the fin that holds the depth under the Monte Carlo's moment
    (:func:`auvlib.vehicle.remus.depth_hold_trim`) for Prestero's vehicle, and how many corners and random
    samples need more than the fin limit (or more than the pitch limit) for it."""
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


def steady_error_text(outcomes, kind: str, near: float = 0.8) -> str:
    """Where the steady error under the moment is missed among the controllable random samples that have
    a trim: per speed, how many miss and how many of those need more than ``near`` of the fin limit to
    trim (measured: nonlinear runs)."""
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
    """In which cases ``kind`` meets every requirement in a larger share of the controllable samples than
    ``other``, and in which a smaller one (measured shares; a difference under one sample is equal)."""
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


def design_table(speeds=(1.0, 1.5, 2.0, 2.5)):
    """The multi-model choice of the rate damper at each speed (the ``"robust"`` autopilot), against
    the study autopilot's own gain: every candidate's verdict over the box's controllable corners."""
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
    """:func:`auvlib.study.box_study.box_summary` as percentages (measured: nonlinear-run digits, not portable).

    ``part`` 1: the first four requirements; 2: the settling requirements, all together and the
    failing corners (two tables that fit the page); None: everything.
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
    """Worst controllable run of each autopilot per requirement metric (measured values)."""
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


def fraction_text(x: float) -> str:
    """A share as the book prints it (one decimal of a percent)."""
    return _pct(x)


def binding_text(verdicts, summary, kind: str = "study") -> str:
    """Which requirement binds where, from the verdicts and the shares (no digits: the shares come from
    nonlinear runs, the sentence is compared by nbval)."""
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
