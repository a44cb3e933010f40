"""Parameters of the study, read from ``data/`` (the single source of truth).

``data/table1.csv``
    Table 1 of the paper as printed, with its errata recorded.
``data/model.json``
    Other paper inputs: the corrections applied to Table 1, the design speed,
    eq. 7 and eq. 9 as printed, the uncertainty ranges of Section 6.
``data/weights.json``
    Defaults of the parameters a reader may change: the eq. 18 weights, the speed,
    the back-off factor and the fin travel (see :mod:`auvlib.study.study`).
``data/paper_values.json``
    Numbers the paper reports as *results*; read only by the comparison code.
"""

from __future__ import annotations

import csv
import json
import re
from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path

#: The ``data/`` directory of the checkout, next to the ``auvlib`` package.
DATA_DIR = Path(__file__).resolve().parents[2] / "data"


def _read_json(name: str) -> dict:
    with open(DATA_DIR / name, encoding="utf-8") as f:
        return json.load(f)


@cache
def table1_rows() -> tuple[dict, ...]:
    """Rows of Table 1 exactly as printed (strings), with the erratum column.

    Read once from ``data/table1.csv`` and cached.

    Returns
    -------
    tuple of dict
        One dict per parameter, in the paper's order, with the keys ``symbol`` (the
        field name of :class:`~auvlib.base.params.HydroParams`), ``paper_label`` (as printed), ``value``
        (as printed, a string), ``units``, ``description`` and ``erratum`` (empty, or
        what is wrong with the printed row).

    Examples
    --------
    >>> from auvlib.base import table1_rows
    >>> [r["symbol"] for r in table1_rows()]
    ['Iyy', 'Mqdot', 'Mq', 'Mtheta', 'Mdelta']
    >>> table1_rows()[-1]["value"]
    '-3.46'
    """
    with open(DATA_DIR / "table1.csv", encoding="utf-8", newline="") as f:
        return tuple(csv.DictReader(f))


#: The code names of ``data/table1.csv`` and ``data/model.json`` with the symbol each means,
#: longest first (so that ``M_qdot`` is not read as ``M_q`` followed by "dot").
SYMBOL_MATH = (
    ("M_delta_s", r"$M_{\delta_s}$"),
    ("M_qdot", r"$M_{\dot q}$"),
    ("M_theta", r"$M_\theta$"),
    ("M_q", r"$M_q$"),
    ("Iyy", r"$I_{yy}$"),
    # the names of the uncertain parameters (data/model.json, "uncertainty")
    ("Mdelta", r"$M_{\delta_s}$"),
    ("Mqdot", r"$M_{\dot q}$"),
    ("Mtheta", r"$M_\theta$"),
)


def symbols_as_math(text: str) -> str:
    r"""``text`` with the data's code names (``M_qdot``, ``M_q``, …) written as inline math.

    Parameters
    ----------
    text : str
        A description or note of the data files.

    Returns
    -------
    str
        The same text, each name of :data:`SYMBOL_MATH` replaced by its symbol.

    Examples
    --------
    >>> from auvlib.base.params import symbols_as_math
    >>> symbols_as_math("Added-mass term M_qdot; damping term M_q")
    'Added-mass term $M_{\\dot q}$; damping term $M_q$'
    """
    for name, math in SYMBOL_MATH:
        text = re.sub(rf"(?<![\w$]){re.escape(name)}(?![\w])", lambda _m, s=math: s, text)
    return text


@cache
def model_data() -> dict:
    """Contents of ``data/model.json``: the paper's inputs other than Table 1.

    Read once and cached; do not modify the returned dict.

    Returns
    -------
    dict
        Keys ``table1_corrections`` (the corrected Table 1 values), ``speed_range``
        (m/s), ``eq7_printed`` (A, B and the state order of eq. 7 as printed),
        ``eq9_printed`` (numerator and denominator of eq. 9), ``uncertainty`` (relative
        ranges of Section 6), ``random_samples`` and ``seed`` (of the random samples of
        Fig. 3), and a ``_comment``.

    Examples
    --------
    >>> from auvlib.base import model_data
    >>> model_data()["eq9_printed"]
    {'num': [-4.16], 'den': [1.0, 0.82, 0.69]}
    >>> model_data()["uncertainty"]["Mdelta"]["relative_range"]
    0.2
    """
    return _read_json("model.json")


@cache
def study_defaults() -> dict:
    """Defaults of the study's parameters, ``data/weights.json`` without its comment.

    Read once and cached; do not modify the returned dict.

    Returns
    -------
    dict
        ``W1``, ``W2``, ``W3`` (the eq. 18 weights as expression strings), ``speed``
        (U in m/s, eq. 11), ``backoff`` (γ/γ_opt of the study's H∞ design) and
        ``fin_limit_deg`` (stern-plane travel in degrees, not from the paper).

    Examples
    --------
    >>> from auvlib.base import study_defaults
    >>> d = study_defaults()
    >>> d["speed"], d["backoff"], d["fin_limit_deg"]
    (1.0, 1.005, 25.0)
    """
    return {k: v for k, v in _read_json("weights.json").items() if not k.startswith("_")}


def default_weight_expressions() -> dict:
    """The eq. 18 weights as expression strings ``{"W1": ..., "W2": ..., "W3": ...}``.

    Returns
    -------
    dict of str
        The expressions of :func:`~auvlib.base.params.study_defaults`, to be parsed by
        :func:`~auvlib.control.weights.make_weights`.

    Examples
    --------
    >>> from auvlib.base import default_weight_expressions
    >>> default_weight_expressions()
    {'W1': '40/(s^2+4*s+3)', 'W2': '0.001', 'W3': '(s^2+5*s+8)/200'}
    """
    w = study_defaults()
    return {k: w[k] for k in ("W1", "W2", "W3")}


@cache
def paper_values() -> dict:
    """Values the paper reports (Section 6), keyed by quantity; for comparison only.

    Read once from ``data/paper_values.json`` and cached.  No computation uses these as
    inputs: only the comparison with the paper (:mod:`auvlib.study.reproduce`) reads them.

    Returns
    -------
    dict
        Quantity → ``{"value", "where", "quantity", "unit", "label", "tolerance"}``;
        ``value`` is None where the paper reports no number, ``tolerance`` holds the
        study's rule for calling the measured value reproduced, with its reason.

    Examples
    --------
    >>> from auvlib.base import paper_values
    >>> sorted(paper_values()["hinf_gamma"])
    ['label', 'quantity', 'tolerance', 'unit', 'value', 'where']
    """
    return {k: v for k, v in _read_json("paper_values.json").items() if not k.startswith("_")}


@dataclass(frozen=True)
class HydroParams:
    """Depth-plane parameters of Table 1 (SNAME notation).

    The coefficients of the pitch equation of eq. 5; eq. 6 divides them by the
    effective inertia :attr:`~auvlib.base.params.HydroParams.inertia`.

    Parameters
    ----------
    Iyy, Mqdot, Mq, Mtheta, Mdelta : float
        As the attributes below.

    Attributes
    ----------
    Iyy : float
        Pitch moment of inertia (kg m^2).
    Mqdot : float
        Added inertia M_q̇ (kg m^2); printed as "M_q" in Table 1.
    Mq : float
        Pitch damping M_q (kg m^2/s).
    Mtheta : float
        Hydrostatic moment M_θ (kg m^2/s^2).
    Mdelta : float
        Fin lift moment M_δs (kg m^2/s^2).

    Examples
    --------
    >>> from auvlib.base import table1_params
    >>> p = table1_params()
    >>> p.inertia
    8.33
    >>> p.scaled(Mdelta=1.2).Mdelta
    -41.52
    """

    Iyy: float
    Mqdot: float
    Mq: float
    Mtheta: float
    Mdelta: float

    @property
    def inertia(self) -> float:
        """Effective pitch inertia I_yy − M_q̇ (kg m^2), the (1,1) entry of the mass matrix in eq. 5."""
        return self.Iyy - self.Mqdot

    def scaled(self, **factors: float) -> HydroParams:
        """Copy with some parameters multiplied by factors, e.g. ``scaled(Mdelta=1.2)``.

        Parameters
        ----------
        **factors : float
            Field name → factor (1.2 is +20 %), e.g. a sample of the uncertainty box
            of Section 6.

        Returns
        -------
        HydroParams
            A new instance; the others keep their values.

        Raises
        ------
        TypeError
            For a name that is not a field.
        """
        return replace(self, **{k: getattr(self, k) * v for k, v in factors.items()})


def table1_params(corrected: bool = True) -> HydroParams:
    """Table 1 as :class:`~auvlib.base.params.HydroParams`.

    Parameters
    ----------
    corrected : bool, optional
        If true (default), apply the corrections of ``data/model.json``
        (M_δs = −34.6 instead of the printed −3.46, see the erratum column): only
        the corrected value gives eq. 7's B(1) = M_δs/(I_yy − M_q̇) = −4.16.

    Returns
    -------
    HydroParams
        The five parameters in SI units.

    Examples
    --------
    >>> from auvlib.base import table1_params
    >>> table1_params()
    HydroParams(Iyy=3.45, Mqdot=-4.88, Mq=-6.87, Mtheta=-5.77, Mdelta=-34.6)
    >>> [
    ...     round(p.Mdelta / p.inertia, 3)
    ...     for p in (table1_params(), table1_params(corrected=False))
    ... ]
    [-4.154, -0.415]
    """
    vals = {r["symbol"]: float(r["value"]) for r in table1_rows()}
    if corrected:
        vals.update(model_data()["table1_corrections"])
    return HydroParams(**vals)


def design_speed() -> float:
    """Forward speed U (m/s) used by the paper's design (eq. 11).

    Returns
    -------
    float
        ``study_defaults()["speed"]``, 1 m/s.

    Examples
    --------
    >>> from auvlib.base import design_speed
    >>> design_speed()
    1.0
    """
    return float(study_defaults()["speed"])
