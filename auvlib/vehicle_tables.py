"""Tables of the chapter Beyond the paper: the REMUS 100 model against the paper's plant.

Each function returns a :class:`pandas.DataFrame` of display strings (digits from
:mod:`auvlib.digits`) for :func:`auvlib.tables.styled`; the numbers come from
:mod:`auvlib.remus` and ``data/remus100.json``.
"""

from __future__ import annotations

import re

import pandas as pd

from .digits import shown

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
    from .remus import remus_data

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
    from .remus import remus_data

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
    from .remus import compare_with_paper_plant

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
    """The M_δs evidence of :func:`auvlib.remus.mdelta_evidence` as a table.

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
