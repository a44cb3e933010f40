"""The study's own depth controllers: the paper's problem with fin-aware weights.

The weights live in ``data/better_weights.json``.  Same plant, same W3, same
synthesis and verification as the paper's design.

* :func:`better_design` — W1 with near-integral action and W2 pricing fin
  motion so that a 1 m step stays within the fin limit of ``data/model.json``.
* :func:`disturbance_design` — the same weights plus a fin-disturbance input in
  the generalised plant (so the controller cannot cancel the integrator and a
  fin bias is rejected in seconds, not hours), used with a first-order
  reference prefilter (a two-degree-of-freedom loop) to keep the step smooth.
"""

from __future__ import annotations

import json
import math

from ..base.params import DATA_DIR
from ..control.synthesis import Design, hinf_design
from ..control.weights import make_weights


def _data() -> dict:
    with open(DATA_DIR / "better_weights.json", encoding="utf-8") as f:
        return json.load(f)


def better_weight_expressions() -> dict:
    """``{"W1": ..., "W2": ..., "W3": ...}`` of the study's designs."""
    d = _data()
    return {k: d[k] for k in ("W1", "W2", "W3")}


def better_design(speed=None) -> Design:
    """H∞ design with the study's weights (1-DOF, no disturbance channel)."""
    from ..base.model import depth_plant

    return hinf_design(depth_plant(speed=speed), make_weights(**better_weight_expressions()))


def disturbance_design(speed=None) -> Design:
    """H∞ design with the study's weights and the fin-disturbance channel of ``data/better_weights.json``."""
    from ..base.model import depth_plant

    return hinf_design(
        depth_plant(speed=speed),
        make_weights(**better_weight_expressions()),
        input_disturbance=_data()["input_disturbance"],
    )


def prefiltered_step(amplitude: float = 1.0):
    """Reference r(t) = amplitude·(1 − e^{−t/τ}): a unit step through the first-order prefilter 1/(τs + 1)."""
    tau = float(_data()["prefilter_time_constant"])
    return lambda t: amplitude * (1.0 - math.exp(-t / tau))
