"""specification."""

from __future__ import annotations

import json
import math

import numpy as np

from ..base.errors import ParameterError
from ..base.params import DATA_DIR
from . import remus


def autopilot_data() -> dict:
    """Contents of ``data/autopilot.json``."""
    with open(DATA_DIR / "autopilot.json", encoding="utf-8") as f:
        return json.load(f)


def settling_cap(step: float, speed: float) -> float:
    """Settling-time cap (s) of a depth change at a speed, from ``requirements.settling_limits_s``.

    A listed (step, speed) has its own cap; between two listed speeds of the same step the cap
    is interpolated log-linearly in U (a settling time falls roughly geometrically with speed:
    110 s at 1 m/s and 25 s at 2.5 m/s for 10 m), outside them the nearest listed cap holds;
    a step listed at one speed only keeps that cap at every speed (a faster vehicle only makes
    it easier).  Raises ParameterError for a step with no cap.
    """
    rows = [r for r in autopilot_data()["requirements"]["settling_limits_s"] if float(r["step_m"]) == float(step)]
    if not rows:
        raise ParameterError(f"step: no settling cap for a {step:g} m change in data/autopilot.json")
    pts = sorted((float(r["speed_m_s"]), float(r["limit_s"])) for r in rows)
    us = np.array([p[0] for p in pts])
    ls = np.log([p[1] for p in pts])
    return float(np.exp(np.interp(float(speed), us, ls)))


def specified_speed_range() -> tuple[float, float]:
    """Speeds (m/s) at which the study autopilot meets its specification on the nonlinear model.

    ``data/autopilot.json`` ``study.specified_speed_range_m_s``: established by the nonlinear
    runs of the chapter Beyond the paper (requirement runs and the across-speed table) and
    asserted by ``tests/test_autopilot.py``.
    """
    lo, hi = autopilot_data()["study"]["specified_speed_range_m_s"]
    return float(lo), float(hi)


def default_method(kind) -> str:
    """Discretisation per controller: ZOH for the paper's (its −876 rad/s pole turns negative
    real under Tustin at 200 Hz), Tustin for the study's (stability- and low-frequency
    faithful, poles well below 2/dt)."""
    cfg = autopilot_data()
    if kind == "paper":
        return cfg["paper"]["method"]
    if kind in ("study", "robust"):
        return cfg["study"]["method"]
    return "tustin"


def _default_fin_rate() -> float:
    """The REMUS 100 servo's rate limit (rad/s, ``data/remus100.json``)."""
    return math.radians(float(remus.remus_data()["actuator"]["fin_rate_deg_s"]["value"]))


def verdict_band() -> float:
    """Relative band within which a requirement verdict is undecided (``data/autopilot.json``)."""

    return float(autopilot_data()["verdict_band"]["relative"])
