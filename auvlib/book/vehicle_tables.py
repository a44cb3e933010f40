"""Tables of the chapter Beyond the paper: the REMUS 100 model against the paper's plant.

Each function returns a :class:`pandas.DataFrame` of display strings (digits from
:mod:`auvlib.base.digits`) for :func:`auvlib.book.tables.styled`; the numbers come from
:mod:`auvlib.vehicle.remus` and ``data/remus100.json``.
"""

from __future__ import annotations

import math
import re

import pandas as pd

from ..base.digits import shown
from ..base.verdicts import verdict
from ..vehicle.specification import verdict_band

_TEX = {
    "Iyy": "I_{yy}",
    "zG": "z_G",
    "Zwdot": "Z_{\\dot w}",
    "Zqdot": "Z_{\\dot q}",
    "Mwdot": "M_{\\dot w}",
    "Mqdot": "M_{\\dot q}",
    "Xudot": "X_{\\dot u}",
    "Zuw": "Z_{uw}",
    "Zuq": "Z_{uq}",
    "Muw": "M_{uw}",
    "Muq": "M_{uq}",
    "Zww": "Z_{w|w|}",
    "Zqq": "Z_{q|q|}",
    "Mww": "M_{w|w|}",
    "Mqq": "M_{q|q|}",
    "Zuuds": "Z_{uu\\delta_s}",
    "Muuds": "M_{uu\\delta_s}",
    "Muwa": "M_{uwa}",
}


def _unit(text: str) -> str:
    return re.sub(r"\^2", "²", text)


_CODE_NAME = re.compile(r"\b([XYZM])_([a-z]+(?:_delta_s)?|delta_s)\b")


def _tex_name(match) -> str:
    """``M_uwa`` → ``$M_{uwa}$``, ``Z_wdot`` → ``$Z_{\\dot w}$``, ``M_delta_s`` → ``$M_{\\delta_s}$``."""
    letter, sub = match.groups()
    sub = sub.replace("delta_s", "\\delta_s").replace("uuds", "uu\\delta_s")
    if sub.endswith("dot") and len(sub) == 4:
        sub = f"\\dot {sub[0]}"
    return f"${letter}_{{{sub}}}$"


def _prose(text: str) -> str:
    """Code names of coefficients in the data file's prose written as the paper writes them."""
    text = _CODE_NAME.sub(_tex_name, text)
    text = text.replace("U^2", "$U^2$").replace(" delta_s", " $\\delta_s$")
    return re.sub(r"\b([xyz])_G\b", r"$\1_G$", text)


def coefficient_table():
    """The REMUS 100 coefficients of ``data/remus100.json``: symbol, value, unit, meaning, source.

    Returns
    -------
    pandas.DataFrame
        ``Symbol`` (TeX), ``Value``, ``Unit``, ``Meaning``, ``Source``.
    """
    from ..vehicle.remus import remus_data

    rows = []
    for key, c in remus_data()["coefficients"].items():
        if key in ("g",):
            continue
        rows.append(
            {
                "Symbol": f"${_TEX.get(key, c['symbol'])}$",
                "Value": f"{c['value']:g}",
                "Unit": _unit(c["unit"]),
                "Meaning": _prose(c["description"]),
                "Source": _prose(c["source"]),
            }
        )
    return pd.DataFrame(rows)


def actuator_table():
    """Stern-plane limit, rate limit and servo lag of the model, with where each comes from."""
    from ..vehicle.remus import remus_data

    names = {
        "fin_limit_deg": "angle limit",
        "fin_rate_deg_s": "rate limit",
        "servo_tau": "servo time constant",
    }
    units = {"deg": "°", "deg/s": "°/s", "s": "s"}
    return pd.DataFrame(
        [
            {
                "Actuator": names.get(k, k),
                "Value": f"{v['value']:g}",
                "Unit": units.get(v["unit"], v["unit"]),
                "Source": v["source"],
            }
            for k, v in remus_data()["actuator"].items()
        ]
    )


def plant_comparison_tables(speeds=(1.0, 1.5, 2.0, 2.5), fin_limit_deg: float = 15.0):
    """The paper's plant (eq. 7/9) against the REMUS 100 linearisation at each speed.

    Returns
    -------
    gains : pandas.DataFrame
        Fin effectiveness q̇/δs, static pitch per fin, dive rate per degree of fin,
        the steady pitch a ``fin_limit_deg`` fin holds, and the hard-over bound.
    roots : pandas.DataFrame
        Poles and zeros of z/δs of both models.
    """
    from ..study.remus_paper import compare_with_paper_plant

    df = compare_with_paper_plant(speeds, fin_limit_deg=fin_limit_deg)

    def num(x):
        return "none < 90°" if pd.isna(x) else shown(x)

    gains = pd.DataFrame(
        {
            "U (m/s)": [f"{u:g}" for u in df["U (m/s)"]],
            "$\\dot q/\\delta_s$ REMUS (1/s²)": [shown(x) for x in df.iloc[:, 1]],
            "$\\dot q/\\delta_s$ paper (1/s²)": [shown(x) for x in df.iloc[:, 2]],
            "dive rate REMUS (m/s per °)": [shown(x) for x in df.iloc[:, 5]],
            "dive rate paper (m/s per °)": [shown(x) for x in df.iloc[:, 6]],
            f"steady θ, {fin_limit_deg:g}° fin, REMUS (°)": [num(x) for x in df.iloc[:, 7]],
            f"hard-over bound, {10:g} m (s)": [shown(x) for x in df.iloc[:, -1]],
        }
    )
    roots = pd.DataFrame(
        {
            "U (m/s)": [f"{u:g}" for u in df["U (m/s)"]],
            "poles of $z/\\delta_s$, REMUS": df.iloc[:, 9],
            "zeros, REMUS": df.iloc[:, 10],
            "poles, paper": df.iloc[:, 11],
            "zeros, paper": df.iloc[:, 12],
        }
    )
    return gains, roots


def mdelta_table(evidence: dict):
    """The M_δs evidence of :func:`auvlib.vehicle.remus.mdelta_evidence` as a table.

    Returns
    -------
    pandas.DataFrame
        ``Quantity``, ``Value``, ``Unit``.
    """
    e = evidence
    rows = [
        ("Table 1's $M_{\\delta_s}$", shown(e["Mdelta_table1"]), "N m/rad"),
        ("$M_{\\delta_s}$ that eq. 7's $B$ needs", shown(e["Mdelta_eq7"]), "N m/rad"),
        ("REMUS 100 $M_{uu\\delta_s} U^2$ at 1 m/s", shown(e["Mdelta_remus_1ms"]), "N m/rad"),
        ("REMUS $B$ at 1 m/s (with heave coupling)", shown(e["B_remus_1ms_coupled"]), "1/s²"),
        ("eq. 7's fin over the REMUS fin at 1 m/s", shown(e["ratio_eq7_to_remus"]), "—"),
        ("speed at which the REMUS fin gives Table 1's value", shown(e["U_for_table1"]), "m/s"),
        ("speed at which the REMUS fin gives eq. 7's value", shown(e["U_for_eq7"]), "m/s"),
        ("$U$ implied by eq. 7's $A_{23}$", shown(e["U_eq7_A23"]), "m/s"),
        ("$M_{uu\\delta_s} U^4$ at that $U$ (the $U^2$ applied twice)", shown(e["Muuds_U4_at_U_eq7"]), "N m/rad"),
        ("REMUS Munk coefficient $M_{uwa}$", shown(e["Muwa"]), "kg"),
        ("steady pitch, 15° fin, Table 1's values", shown(e["theta_max_table1_deg"]), "°"),
        ("steady pitch, 15° fin, REMUS at 1 m/s", shown(e["theta_max_remus_deg"]), "°"),
    ]
    return pd.DataFrame(rows, columns=["Quantity", "Value", "Unit"])


#: Digits of the nonlinear-run metrics. A saturated, rate-limited loop with conditional
#: integration amplifies the last bits of its controller's matrices (which LAPACK computes a
#: little differently under each OpenBLAS kernel) into differences of about 1 % in a 300-s
#: run, so two digits are printed. Settling times are worse: where a response grazes the 2 %
#: band they move by seconds (see the chapter Beyond the paper).
_RUN = "fast"


def _small(x: float, floor: float, scale: float = 1.0, ceiling: float | None = None) -> str:
    """A value that should be zero: its digits below ``floor`` are round-off, so a bound.

    Above ``ceiling`` (a failed run, whose size is set by chattering at the fin limits) the
    value is shown as a bound too.
    """
    if abs(x) < floor:
        return f"< {floor * scale:g}"
    if ceiling is not None and abs(x) > ceiling:
        return f"> {ceiling * scale:g}"
    return shown(x * scale, _RUN)


def _seconds(x: float, unit: str = "") -> str:
    return "never" if x is None or not math.isfinite(x) else shown(x, _RUN) + unit


def run_table(df):
    """:func:`auvlib.vehicle.autopilot.compare_autopilots` as the book shows it.

    Returns
    -------
    pandas.DataFrame
        Autopilot, U, step, overshoot, settling time against the hard-over bound,
        largest pitch and fin, time at the fin limit, final depth error (cm; below
        1 mm as "< 0.1").
    """
    return pd.DataFrame(
        {
            "Autopilot": df["autopilot"],
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "Step (m)": [f"{s:g}" for s in df["step (m)"]],
            "Overshoot (%)": [_small(x, 0.01) for x in df["overshoot (%)"]],
            "Settling 2 % (s)": [_seconds(x) for x in df["settling 2 % (s)"]],
            "Hard-over bound (s)": [shown(x, _RUN) for x in df["hard-over bound (s)"]],
            "max |θ| (°)": [shown(x, _RUN) for x in df["max |θ| (deg)"]],
            "max |δs| (°)": [shown(x, _RUN) for x in df["max |δs| (deg)"]],
            "At fin limit (s)": [shown(x, _RUN) if x else "0" for x in df["time at fin limit (s)"]],
            "Error at end (cm)": [_small(x, 1e-3, 100, ceiling=1.0) for x in df["depth error at end (m)"]],
        }
    )


def sample_time_display(df):
    """:func:`auvlib.vehicle.autopilot.sample_time_table` with portable digits."""
    return pd.DataFrame(
        {
            "Controller": df["controller"],
            "Order": df["order"],
            "Fastest pole (rad/s)": [shown(x, "fast") for x in df["fastest pole |p| (rad/s)"]],
            "Sample time needed (ms)": [shown(1e3 * x, "fast") for x in df["needed dt (s)"]],
            "|p| dt at 200 Hz": [shown(x, "fast") for x in df["|p| dt at 200 Hz"]],
            "Tustin image of that pole": [shown(x, "fast") for x in df["Tustin image of fastest pole"]],
            "Tustin error ≤ 10 rad/s (%)": [_small(x, 0.1) for x in df["tustin error ≤ 10 rad/s (%)"]],
            "ZOH error ≤ 1 rad/s (%)": [shown(x, "fast") for x in df["zoh error ≤ 1 rad/s (%)"]],
            "ZOH error ≤ 10 rad/s (%)": [shown(x, "fast") for x in df["zoh error ≤ 10 rad/s (%)"]],
        }
    )


def robust_display(df):
    """:func:`auvlib.vehicle.autopilot.robust_stability_table` with portable digits."""
    return pd.DataFrame(
        {
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "Inner γ": [shown(x, _RUN) for x in df["inner γ"]],
            "Outer γ": [shown(x, _RUN) for x in df["outer γ"]],
            "Verified": ["yes" if v else "no" for v in df["syntheses verified"]],
            "Worst real part, 9 models (1/s)": [
                shown(x, _RUN) for x in df["worst spectral abscissa over vertices (1/s)"]
            ],
            "All stable": ["yes" if v else "no" for v in df["all 9 models stable"]],
            "Min phase margin (°)": [shown(x, _RUN) for x in df["min fin-loop phase margin (deg)"]],
            "Max input sensitivity": [shown(x, _RUN) for x in df["max input-sensitivity peak"]],
        }
    )


def noise_display(df):
    """:func:`auvlib.vehicle.autopilot.noise_table` with portable digits."""
    return pd.DataFrame(
        {
            "Autopilot": df["autopilot"],
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "Fin RMS (°)": [shown(x, _RUN) for x in df["fin RMS (deg)"]],
            "Fin command RMS (°)": [shown(x, _RUN) for x in df["fin command RMS (deg)"]],
            "Fin rate RMS (°/s)": [shown(x, _RUN) for x in df["fin rate RMS (deg/s)"]],
            "Depth RMS (cm)": [shown(x, _RUN) for x in df["depth RMS (cm)"]],
        }
    )


def disturbance_display(df):
    """:func:`auvlib.vehicle.autopilot.disturbance_table` with portable digits (errors below 0.01 cm as a bound)."""
    return pd.DataFrame(
        {
            "Autopilot": df["autopilot"],
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "$M_d$ (N m)": [f"{x:g}" for x in df["moment M_d (N m)"]],
            "Steady-state error (cm)": [_small(x, 0.01, ceiling=100.0) for x in df["steady-state error (cm)"]],
            "Settling 2 % (s)": [_seconds(x) for x in df["settling 2 % (s)"]],
            "max |θ| (°)": [shown(x, _RUN) for x in df["max |θ| (deg)"]],
            "Final fin (°)": [shown(x, _RUN) for x in df["final fin (deg)"]],
        }
    )


def runs_table(runs: dict):
    """Metrics of runs on the REMUS 100 (label → :class:`auvlib.vehicle.remus.DepthRun`), as :func:`run_table`."""
    from ..vehicle.depth_run import step_metrics

    rows = []
    for label, r in runs.items():
        m = step_metrics(r)
        rows.append(
            {
                "autopilot": label,
                "speed U (m/s)": r.speed,
                "step (m)": r.step,
                "overshoot (%)": 100.0 * m["overshoot"],
                "settling 2 % (s)": m["settling_time"],
                "hard-over bound (s)": m["settling_lower_bound"],
                "max |θ| (deg)": m["max_pitch_deg"],
                "max |δs| (deg)": m["max_fin_deg"],
                "time at fin limit (s)": m["time_at_fin_limit_s"],
                "depth error at end (m)": m["depth_error_at_end"],
            }
        )
    return run_table(pd.DataFrame(rows))


def requirements() -> dict:
    """The specification of the study autopilot (``data/autopilot.json``, key ``requirements``)."""
    from ..vehicle.specification import autopilot_data

    return autopilot_data()["requirements"]


def requirement_verdicts(df, disturbed=None, kind: str = "study", baseline: str = "pid"):
    """Every requirement on ``kind``, measured on its runs and on ``baseline``'s, with verdicts.

    Parameters
    ----------
    df : pandas.DataFrame
        :func:`auvlib.vehicle.autopilot.compare_autopilots` output with runs of both autopilots.
    disturbed : pandas.DataFrame, optional
        :func:`auvlib.vehicle.autopilot.disturbance_table` output (rows of the disturbance requirement).
    kind, baseline : str
        The autopilot under test and the one it must settle no later than.

    Returns
    -------
    pandas.DataFrame
        Numbers, not strings: ``requirement``, ``run``, ``limit``, ``unit``, ``study``,
        ``baseline`` (measured values; NaN where the requirement has no baseline value) and
        ``study verdict``, ``baseline verdict`` (:func:`verdict` with :func:`verdict_band`;
        "—" where the requirement is not the baseline's: settling against itself).
        Settling limits apply to the runs named in ``requirements()["settling_limits_s"]``,
        the rest to every run.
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
            run = f"10 m at {U:g} m/s, M_d = {md:g} N m"
            add("|steady-state error|", run, lim, "cm", abs(r["steady-state error (cm)"]), vb)
    return pd.DataFrame(rows)


def _limit_text(r) -> str:
    if r["requirement"].startswith("settling no later"):
        return f"≤ {_seconds(r['limit'], ' s')}"
    return f"≤ {r['limit']:g} {r['unit']}".replace(" °", "°")


def requirements_table(verdicts, kind: str = "study", baseline: str = "pid"):
    """The verdicts of :func:`requirement_verdicts` as the book shows them (no measured digits).

    Returns
    -------
    pandas.DataFrame
        ``Requirement``, ``Run``, ``Limit``, and ``kind`` and ``baseline`` verdicts (✔, ✘,
        undecided, or — where the requirement is not the baseline's). The settling time
        against the baseline's is listed without the baseline's number: its digits differ
        between machines, its verdict does not.
    """
    return pd.DataFrame(
        {
            "Requirement": verdicts["requirement"],
            "Run": verdicts["run"],
            "Limit": [
                f"≤ {baseline}'s" if r["requirement"].startswith("settling no later") else _limit_text(r)
                for r in verdicts.to_dict("records")
            ],
            kind: verdicts["study verdict"],
            baseline: verdicts["baseline verdict"],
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
    """The measured values behind :func:`requirements_table` (digits of nonlinear runs: not portable)."""
    return pd.DataFrame(
        {
            "Requirement": verdicts["requirement"],
            "Run": verdicts["run"],
            "Limit": [_limit_text(r) for r in verdicts.to_dict("records")],
            f"{kind} measured": [_measured(r["study"], r["unit"]) for r in verdicts.to_dict("records")],
            f"{baseline} measured": [_measured(r["baseline"], r["unit"]) for r in verdicts.to_dict("records")],
        }
    )


def requirements_summary(verdicts, kind: str = "study") -> str:
    """One sentence from the verdicts: whether ``kind`` meets its specification, and what fails if not."""
    bad = verdicts[verdicts["study verdict"] != "✔"]
    if bad.empty:
        return (
            f"The {kind} design meets its specification: every requirement holds on every run with "
            f"more than the stated band of {100 * verdict_band():g} % of its limit."
        )
    items = [f"{r['requirement']} on {r['run']} ({r['study verdict']})" for r in bad.to_dict("records")]
    return f"The {kind} design does not meet its specification: " + "; ".join(items) + "."


def robust_nonlinear_display(df):
    """:func:`~auvlib.vehicle.autopilot.robust_nonlinear_table` (worst of nominal and 8 vertices), portable digits."""
    return pd.DataFrame(
        {
            "Autopilot": df["autopilot"],
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "Step (m)": [f"{s:g}" for s in df["step (m)"]],
            "Worst overshoot (%)": [_small(x, 0.01) for x in df["worst overshoot (%)"]],
            "Worst settling 2 % (s)": [_seconds(x) for x in df["worst settling 2 % (s)"]],
            "Worst max |θ| (°)": [shown(x, _RUN) for x in df["worst max |θ| (deg)"]],
            "Hard-over bound (s)": [shown(x, _RUN) for x in df["nominal hard-over bound (s)"]],
            "Any diverged": ["yes" if v else "no" for v in df["any diverged"]],
        }
    )
