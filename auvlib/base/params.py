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
from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path

DATA_DIR = Path(__file__).resolve().parents[2] / "data"


def _read_json(name: str) -> dict:
    with open(DATA_DIR / name, encoding="utf-8") as f:
        return json.load(f)


@cache
def table1_rows() -> tuple[dict, ...]:
    """Rows of Table 1 exactly as printed (strings), with the erratum column."""
    with open(DATA_DIR / "table1.csv", encoding="utf-8", newline="") as f:
        return tuple(csv.DictReader(f))


@cache
def model_data() -> dict:
    """Contents of ``data/model.json``."""
    return _read_json("model.json")


@cache
def study_defaults() -> dict:
    """Defaults of the study's parameters, ``data/weights.json`` without its comment."""
    return {k: v for k, v in _read_json("weights.json").items() if not k.startswith("_")}


def default_weight_expressions() -> dict:
    """The eq. 18 weights as expression strings ``{"W1": ..., "W2": ..., "W3": ...}``."""
    w = study_defaults()
    return {k: w[k] for k in ("W1", "W2", "W3")}


@cache
def paper_values() -> dict:
    """Values the paper reports (Section 6), keyed by quantity; for comparison only."""
    return {k: v for k, v in _read_json("paper_values.json").items() if not k.startswith("_")}


@dataclass(frozen=True)
class HydroParams:
    """Depth-plane parameters of Table 1 (SNAME notation).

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
    """

    Iyy: float
    Mqdot: float
    Mq: float
    Mtheta: float
    Mdelta: float

    @property
    def inertia(self) -> float:
        """Effective pitch inertia I_yy − M_q̇, the (1,1) entry of the mass matrix in eq. 5."""
        return self.Iyy - self.Mqdot

    def scaled(self, **factors: float) -> HydroParams:
        """Copy with some parameters multiplied by factors, e.g. ``scaled(Mdelta=1.2)``."""
        return replace(self, **{k: getattr(self, k) * v for k, v in factors.items()})


def table1_params(corrected: bool = True) -> HydroParams:
    """Table 1 as :class:`HydroParams`.

    Parameters
    ----------
    corrected : bool
        If true (default), apply the corrections of ``data/model.json``
        (M_δs = −34.6 instead of the printed −3.46, see the erratum column).
    """
    vals = {r["symbol"]: float(r["value"]) for r in table1_rows()}
    if corrected:
        vals.update(model_data()["table1_corrections"])
    return HydroParams(**vals)


def design_speed() -> float:
    """Forward speed U (m/s) used by the paper's design (eq. 11)."""
    return float(study_defaults()["speed"])
