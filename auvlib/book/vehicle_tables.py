"""Tables of the chapter Beyond the paper: the REMUS 100 model against the paper's plant.

Each function returns a :class:`pandas.DataFrame` of display strings (digits from
:mod:`auvlib.base.digits`) for :func:`auvlib.book.tables.styled`; the numbers come from
:mod:`auvlib.vehicle.remus`, :mod:`auvlib.study.autopilot_study`, :mod:`auvlib.study.remus_paper`
and ``data/remus100.json``. The run tables take the DataFrames of
:mod:`auvlib.study.autopilot_study` (minutes of nonlinear runs), so their examples give them a
row with the columns they read. Requirements are decided by :func:`auvlib.base.verdicts.verdict`
with the band :func:`auvlib.vehicle.specification.verdict_band`, never typed.

Examples
--------
>>> from auvlib.book import actuator_table
>>> actuator_table()[["Actuator", "Value", "Unit"]].to_numpy().tolist()
[['angle limit', '15', '°'], ['rate limit', '20', '°/s'], ['servo time constant', '0.1',
's']]
"""

from __future__ import annotations

import math
import re

import pandas as pd

from ..base.digits import shown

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

    Code names in the data file's prose (``M_uwa``, ``Z_wdot``, ``delta_s``) are written as the
    paper writes them.

    Returns
    -------
    pandas.DataFrame
        ``Symbol`` (TeX), ``Value``, ``Unit``, ``Meaning``, ``Source``; one row per coefficient
        (gravity is left out).

    Examples
    --------
    >>> from auvlib.book import coefficient_table
    >>> table = coefficient_table()
    >>> table.columns.tolist(), table.loc[0, "Symbol"]
    (['Symbol', 'Value', 'Unit', 'Meaning', 'Source'], '$m$')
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
    """Stern-plane limit, rate limit and servo lag of the model, with where each comes from.

    Returns
    -------
    pandas.DataFrame
        ``Actuator``, ``Value``, ``Unit``, ``Source`` (``actuator`` of ``data/remus100.json``).

    Examples
    --------
    >>> from auvlib.book import actuator_table
    >>> actuator_table()["Actuator"].tolist()
    ['angle limit', 'rate limit', 'servo time constant']
    """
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
    r"""The paper's plant (eq. 7/9) against the REMUS 100 linearisation at each speed.

    Parameters
    ----------
    speeds : sequence of float
        Forward speeds U (m/s).
    fin_limit_deg : float
        Fin angle (degrees) whose steady pitch is shown.

    Returns
    -------
    gains : pandas.DataFrame
        Per speed: fin effectiveness :math:`\dot q/\delta_s` (1/s²) of both models, dive rate
        per degree of fin of both, the steady pitch a ``fin_limit_deg`` fin holds on the REMUS
        ("none < 90°" if it holds none), and the hard-over bound of a 10 m change (s).
    roots : pandas.DataFrame
        Poles and zeros of :math:`z/\delta_s` of both models.

    Raises
    ------
    ParameterError
        If a speed is not a positive forward speed (:mod:`auvlib.base.errors`).

    Examples
    --------
    >>> from auvlib.book import plant_comparison_tables
    >>> gains, roots = plant_comparison_tables(speeds=(1.0,))
    >>> gains.iloc[0, 1:3].tolist()  # the paper's fin is about six times the REMUS fin
    ['-0.7093', '-4.160']
    >>> roots.loc[0, "poles, paper"]
    '-0.41 ± 0.722j, 0'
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
    r"""The :math:`M_{\delta_s}` evidence of :func:`auvlib.study.remus_paper.mdelta_evidence` as a table.

    What Table 1, eq. 7 and the REMUS 100 say about the fin moment, and the speeds and steady
    pitch angles they imply (the modelling chapter's erratum).

    Parameters
    ----------
    evidence : dict
        :func:`auvlib.study.remus_paper.mdelta_evidence`.

    Returns
    -------
    pandas.DataFrame
        ``Quantity``, ``Value``, ``Unit``.

    Examples
    --------
    >>> from auvlib.book import mdelta_table
    >>> from auvlib.study import mdelta_evidence
    >>> table = mdelta_table(mdelta_evidence())
    >>> table["Value"].tolist()[:2]  # Table 1's value, and the one eq. 7's B needs
    ['-3.46', '-34.65']
    """
    e = evidence
    rows = [
        ("Table 1's $M_{\\delta_s}$", f"{e['Mdelta_table1']:g}", "N m/rad"),  # as printed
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
    """:func:`auvlib.study.autopilot_study.compare_autopilots` as the book shows it.

    Nonlinear-run metrics have two digits (a saturated, rate-limited loop amplifies the last
    bits of its controller's matrices into differences of about 1 %); values that should be zero
    are printed as bounds.

    Parameters
    ----------
    df : pandas.DataFrame
        One row per run: ``autopilot``, ``speed U (m/s)``, ``step (m)``, ``overshoot (%)``,
        ``settling 2 % (s)``, ``hard-over bound (s)``, ``max |θ| (deg)``, ``max |δs| (deg)``,
        ``time at fin limit (s)`` and ``depth error at end (m)``.

    Returns
    -------
    pandas.DataFrame
        Autopilot, U, step, overshoot, settling time against the hard-over bound ("never" if it
        does not settle), largest pitch and fin, time at the fin limit, final depth error (cm;
        below 1 mm as "< 0.1", above 1 m as "> 100").

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import run_table
    >>> df = pd.DataFrame(
    ...     {
    ...         "autopilot": ["study"],
    ...         "speed U (m/s)": [1.0],
    ...         "step (m)": [10.0],
    ...         "overshoot (%)": [0.004],
    ...         "settling 2 % (s)": [float("inf")],
    ...         "hard-over bound (s)": [47.31],
    ...         "max |θ| (deg)": [27.9],
    ...         "max |δs| (deg)": [15.0],
    ...         "time at fin limit (s)": [0.0],
    ...         "depth error at end (m)": [2e-4],
    ...     }
    ... )
    >>> run_table(df).iloc[0].tolist()
    ['study', '1', '10', '< 0.01', 'never', '47', '28', '15', '0', '< 0.1']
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
    """:func:`auvlib.study.autopilot_study.sample_time_table` with portable digits.

    Parameters
    ----------
    df : pandas.DataFrame
        :func:`auvlib.study.autopilot_study.sample_time_table`.

    Returns
    -------
    pandas.DataFrame
        ``Controller``, ``Order``, ``Fastest pole (rad/s)``, ``Sample time needed (ms)``,
        ``|p| dt at 200 Hz``, ``Tustin image of that pole`` and the Tustin and ZOH errors (%)
        of the frequency response, all at two digits.

    Examples
    --------
    >>> from auvlib.book import sample_time_display
    >>> from auvlib.study import sample_time_table
    >>> table = sample_time_display(sample_time_table(dt=0.005, speeds=(1.0,)))
    >>> for label in table["Controller"]:
    ...     print(label)
    paper K (depth error → fin)
    study inner Ki, U = 1 m/s
    study outer Ko, U = 1 m/s
    """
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
