"""The autopilots' specification and settings from ``data/autopilot.json``.

The requirements of a depth change (settling caps per step and speed), the speed range in
which the study autopilot meets them on the nonlinear model, the discretisation of each
autopilot and the band within which a requirement verdict is undecided.

Examples
--------
>>> from auvlib.vehicle import settling_cap, specified_speed_range
>>> specified_speed_range()
(1.0, 3.0)
>>> settling_cap(10.0, 1.0)  # s, a 10 m change at 1 m/s
110.0
"""

from __future__ import annotations

import json
import math

import numpy as np

from ..base.errors import ParameterError
from ..base.params import DATA_DIR
from . import remus


def autopilot_data() -> dict:
    """Contents of ``data/autopilot.json`` (read on every call).

    Returns
    -------
    dict
        The settings of the ``"paper"``, ``"pid"`` and ``"study"`` autopilots, the
        ``"requirements"``, ``"fin_limit_deg"``, ``"pitch_limit_deg"`` and
        ``"verdict_band"``.

    Examples
    --------
    >>> from auvlib.vehicle import autopilot_data
    >>> autopilot_data()["fin_limit_deg"]
    15.0
    """
    with open(DATA_DIR / "autopilot.json", encoding="utf-8") as f:
        return json.load(f)


def settling_cap(step: float, speed: float) -> float:
    """Settling-time cap (s) of a depth change at a speed, from ``requirements.settling_limits_s``.

    A listed (step, speed) has its own cap; between two listed speeds of the same step the cap
    is interpolated log-linearly in U (a settling time falls roughly geometrically with speed:
    110 s at 1 m/s and 25 s at 2.5 m/s for 10 m), outside them the nearest listed cap holds;
    a step listed at one speed only keeps that cap at every speed (a faster vehicle only makes
    it easier).

    Parameters
    ----------
    step : float
        Depth change (m), one of the listed steps.
    speed : float
        Forward speed (m/s).

    Returns
    -------
    float
        The cap (s).

    Raises
    ------
    ParameterError
        For a step with no cap.

    Examples
    --------
    >>> from auvlib.vehicle import settling_cap
    >>> settling_cap(10.0, 1.0), settling_cap(10.0, 2.5)
    (110.0, 25.0)
    >>> round(settling_cap(10.0, 1.5))  # log-linear in U between the listed speeds
    67
    >>> settling_cap(3.0, 1.0)
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: step: no settling cap for a 3 m change in
    data/autopilot.json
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

    Returns
    -------
    (float, float)
        Lowest and highest speed (m/s).

    Examples
    --------
    >>> from auvlib.vehicle import specified_speed_range
    >>> specified_speed_range()
    (1.0, 3.0)
    """
    lo, hi = autopilot_data()["study"]["specified_speed_range_m_s"]
    return float(lo), float(hi)


def default_method(kind) -> str:
    """Discretisation method of an autopilot kind, from ``data/autopilot.json``.

    ``paper.method`` for the paper's controller, ``study.method`` for the study's and the
    robust autopilot, Tustin otherwise.  The data file gives Tustin for both: the study's
    controllers have their poles well below 2/dt, and for the paper's, whose −876 rad/s
    pole has ``|p| dt`` = 4.4 at 200 Hz, ZOH misses the low-frequency response by
    50–75 % while Tustin keeps it to 1e-5 (mapping that pole to a negative real z).

    Parameters
    ----------
    kind : str
        ``"paper"``, ``"study"``, ``"robust"`` or another kind.

    Returns
    -------
    str
        ``"tustin"`` or ``"zoh"``.

    Examples
    --------
    >>> from auvlib.vehicle import default_method
    >>> default_method("paper"), default_method("study")
    ('tustin', 'tustin')
    """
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
    """Relative band within which a requirement verdict is undecided (``data/autopilot.json``).

    A measured value within this fraction of its limit is neither a pass nor a fail: the
    runs differ by that much between BLAS builds.

    Returns
    -------
    float
        The band, a fraction of the limit.

    Examples
    --------
    >>> from auvlib.vehicle import verdict_band
    >>> verdict_band()
    0.01
    """

    return float(autopilot_data()["verdict_band"]["relative"])
