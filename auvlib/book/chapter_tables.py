r"""The tables of the modelling, uncertainty, H∞-theory and robustness chapters.

Each function returns a :class:`pandas.DataFrame` with the headers the book shows (the
paper's symbols in ``$...$``, units in the header) and every computed number already
formatted by :func:`auvlib.base.digits.shown` or :func:`auvlib.base.digits.bound`, so that the text
a chapter prints is the same under every OpenBLAS kernel. The chapters present them with
:func:`auvlib.book.tables.styled`.

Values read from ``data/`` (Table 1 as printed, the uncertainty ranges, the γ ratios and
shifts a chapter chooses) are inputs, not computations: they are written as the data
give them (``g`` format).

Examples
--------
>>> from auvlib.book import table1
>>> table1()["Parameter"].tolist()
['$I_{yy}$', '$M_{\\dot q}$', '$M_q$', '$M_\\theta$', '$M_{\\delta_s}$']
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd

from ..base.digits import shown
from ..base.errors import ParameterError
from ..base.params import symbols_as_math

#: Table 1 symbol (``data/table1.csv``) -> the symbol as the paper means it.
SYMBOLS = {
    "Iyy": r"$I_{yy}$",
    "Mqdot": r"$M_{\dot q}$",
    "Mq": r"$M_q$",
    "Mtheta": r"$M_\theta$",
    "Mdelta": r"$M_{\delta_s}$",
}

#: Labels printed in Table 1 -> the same label in math.
_PRINTED_LABELS = {"Iyy": r"$I_{yy}$", "M_q": r"$M_q$", "M_theta": r"$M_\theta$", "M_delta_s": r"$M_{\delta_s}$"}

#: Code names in the notes of ``data/table1.csv`` -> math (longest first).


def _yes(flag) -> str:
    return "yes" if bool(flag) else "no"


def units(text: str) -> str:
    """Units as the book prints them: ``"kg m^2/s"`` -> ``"kg m²/s"``.

    Parameters
    ----------
    text : str
        Units as ``data/table1.csv`` writes them, with ``^2`` and ``^3``.

    Returns
    -------
    str
        The same units with superscript digits.

    Examples
    --------
    >>> from auvlib.book import units
    >>> units("kg m^2/s^2")
    'kg m²/s²'
    """
    return text.replace("^2", "²").replace("^3", "³")


def _minus(text: str) -> str:
    """Typographic minus signs before numbers and in `` - `` (prose only)."""
    text = re.sub(r"(?<![\w.])-(?=\d)", "−", text)
    return text.replace(" - ", " − ")


def prose(text: str) -> str:
    r"""A note of ``data/table1.csv`` with the code names written as the paper's symbols.

    Quotes become typographic, code names such as ``M_qdot`` become math, "B =" becomes the
    :math:`B_1` of eq. 6, and minus signs before numbers typographic minus signs.

    Parameters
    ----------
    text : str
        A note (erratum) of the data file.

    Returns
    -------
    str
        The note as the Table 1 of the book prints it.

    Examples
    --------
    >>> from auvlib.book.chapter_tables import prose
    >>> prose('Printed as "M_q"; the units (kg m^2) make it M_qdot')
    'Printed as “$M_q$”; the units (kg m²) make it $M_{\\dot q}$'
    """
    text = re.sub(r"\s*\(see corrected_value\)", "", text)
    text = re.sub(r'"([^"]*)"', r"“\1”", text)
    text = symbols_as_math(text)
    text = re.sub(r"\bB = ", "$B_1$ = ", text)
    return _minus(units(text))


# --------------------------------------------------------------------------- modelling


def table1() -> pd.DataFrame:
    r"""Table 1 of the paper as printed, with the symbol each row means and the study's notes.

    Returns
    -------
    pandas.DataFrame
        Columns ``Parameter`` (the symbol as eq. 5 uses it), ``Printed as`` (the paper's
        label), ``Value`` (as printed), ``Units``, ``Description``, ``Used here`` (the value
        the study uses, after the corrections of ``data/model.json``) and ``Note`` (the
        erratum, if any).

    Examples
    --------
    >>> from auvlib.book import table1
    >>> t = table1()
    >>> t.loc[4, ["Parameter", "Value", "Used here"]].tolist()  # the fin moment erratum
    ['$M_{\\delta_s}$', '−3.46', '−34.6']
    """
    from ..base.params import table1_params, table1_rows

    used = table1_params()
    rows = []
    for r in table1_rows():
        description = re.sub(r"\s+M_\w+$", "", r["description"])
        rows.append(
            {
                "Parameter": SYMBOLS[r["symbol"]],
                "Printed as": _PRINTED_LABELS.get(r["paper_label"], r["paper_label"]),
                "Value": _minus(r["value"]),
                "Units": units(r["units"]),
                "Description": description,
                "Used here": _minus(f"{getattr(used, r['symbol']):g}"),
                "Note": prose(r["erratum"]) if r["erratum"] else "",
            }
        )
    return pd.DataFrame(rows)


def state_space_comparison(table1_ss, eq7_ss) -> pd.DataFrame:
    """The non-zero entries of eq. 6's A and B from Table 1 next to those printed in eq. 7.

    Parameters
    ----------
    table1_ss : control.StateSpace
        Eq. 6 evaluated with Table 1 (:func:`auvlib.base.model.depth_plane_ss`).
    eq7_ss : control.StateSpace
        The matrices printed in eq. 7 (:func:`auvlib.base.model.eq7_printed_ss`).

    Returns
    -------
    pandas.DataFrame
        Columns ``Entry`` (:math:`A_{ij}` or :math:`B_i`), ``Table 1`` (computed, four
        digits) and ``Eq. 7 (printed)``; a row for every entry that is non-zero in either.

    Examples
    --------
    >>> from auvlib.base import depth_plane_ss, eq7_printed_ss, table1_params
    >>> from auvlib.book import state_space_comparison
    >>> t = state_space_comparison(
    ...     depth_plane_ss(table1_params(), speed=1.0), eq7_printed_ss()
    ... )
    >>> t.loc[
    ...     t["Entry"] == "$A_{23}$"
    ... ].to_numpy().tolist()  # U = 1 m/s, and the 1.54 m/s of eq. 7
    [['$A_{23}$', '−1.000', '−1.54']]
    """
    A1, A7 = np.asarray(table1_ss.A, float), np.asarray(eq7_ss.A, float)
    B1, B7 = np.asarray(table1_ss.B, float).ravel(), np.asarray(eq7_ss.B, float).ravel()
    rows = []
    for i, j in zip(*np.nonzero((A1 != 0) | (A7 != 0)), strict=True):
        rows.append((f"$A_{{{i + 1}{j + 1}}}$", A1[i, j], A7[i, j]))
    for i in np.flatnonzero((B1 != 0) | (B7 != 0)):
        rows.append((f"$B_{i + 1}$", B1[i], B7[i]))
    return pd.DataFrame(
        [(name, _minus(shown(a)), _minus(f"{b:g}")) for name, a, b in rows],
        columns=["Entry", "Table 1", "Eq. 7 (printed)"],
    )


# ------------------------------------------------------------------------- uncertainty


def uncertainty_table() -> pd.DataFrame:
    r"""The Section-6 uncertainty box: nominal value, relative range and the values it spans.

    Returns
    -------
    pandas.DataFrame
        One row per uncertain parameter (:math:`M_{\delta_s}`, :math:`M_{\dot q}`,
        :math:`M_\theta`, :func:`auvlib.uncertain.uncertainty.uncertain_parameters`), columns
        ``Parameter``, ``Description``, ``Nominal``, ``Units``, ``Range`` (±r %),
        ``Lowest value``, ``Highest value``.

    Examples
    --------
    >>> from auvlib.book import uncertainty_table
    >>> uncertainty_table()[["Range", "Lowest value", "Highest value"]].to_numpy().tolist()
    [['±20 %', '−41.52', '−27.68'], ['±25 %', '−6.100', '−3.660'], ['±25 %', '−7.212',
    '−4.327']]
    """
    from ..base.params import table1_rows
    from ..uncertain.uncertainty import uncertain_parameters

    unit = {r["symbol"]: units(r["units"]) for r in table1_rows()}
    rows = []
    for p in uncertain_parameters():
        lo, hi = sorted(p.value_range)
        rows.append(
            {
                "Parameter": SYMBOLS[p.name],
                "Description": re.sub(r"\s*(M_\w+)?,\s*\+/-.*$", "", p.description),
                "Nominal": _minus(f"{p.nominal:g}"),
                "Units": unit[p.name],
                "Range": f"±{100 * p.relative_range:g} %",
                "Lowest value": _minus(shown(lo)),
                "Highest value": _minus(shown(hi)),
            }
        )
    return pd.DataFrame(rows)


def factor_table(factors, label: str = "Vertex") -> pd.DataFrame:
    r"""Perturbations as the parameter values they give, one row each.

    Parameters
    ----------
    factors : array_like, shape (n, 3)
        Multiplicative factors on (:math:`M_{\delta_s}`, :math:`M_{\dot q}`, :math:`M_\theta`), as
        :func:`auvlib.uncertain.uncertainty.vertex_factors` or
        :func:`auvlib.uncertain.uncertainty.sample_factors` return them; one row of three is
        accepted too.
    label : str
        Header of the numbering column.

    Returns
    -------
    pandas.DataFrame
        Columns ``label`` (1…n) and one per parameter with its units, e.g.
        ``$M_{\delta_s}$ (kg m²/s²)``: the nominal value times the factor.

    Raises
    ------
    auvlib.base.errors.ParameterError
        ``factors`` not n ≥ 1 rows of three.

    Examples
    --------
    >>> from auvlib.book import factor_table
    >>> from auvlib.uncertain import vertex_factors
    >>> t = factor_table(vertex_factors())
    >>> t.shape
    (8, 4)
    >>> t.iloc[0, 1:].tolist()  # all three parameters at their lowest factor
    ['−27.68', '−3.660', '−4.327']
    """
    from ..base.params import table1_rows
    from ..uncertain.uncertainty import uncertain_parameters

    unit = {r["symbol"]: units(r["units"]) for r in table1_rows()}
    f = np.atleast_2d(np.asarray(factors, float))
    if f.ndim != 2 or f.shape[1] != 3 or f.shape[0] == 0:
        raise ParameterError(f"factors: must be n rows of 3 factors (Mδs, Mq̇, Mθ), got shape {np.shape(factors)}")
    table = {label: list(range(1, f.shape[0] + 1))}
    for k, p in enumerate(uncertain_parameters()):
        table[f"{SYMBOLS[p.name]} ({unit[p.name]})"] = [_minus(shown(p.nominal * x)) for x in f[:, k]]
    return pd.DataFrame(table)


# -------------------------------------------------------------------------- H∞ theory


#: The three weighted channels of eq. 17, and the digits their H2 norms support (KS
#: carries the controller's fast pole).
CHANNELS = ((r"$W_1 S$", "robust"), (r"$W_2 KS$", "controller"), (r"$W_3 T$", "robust"))


# ------------------------------------------------------------------------- robustness


__all__ = [
    "CHANNELS",
    "SYMBOLS",
    "factor_table",
    "prose",
    "state_space_comparison",
    "table1",
    "uncertainty_table",
    "units",
]
