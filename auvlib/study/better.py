"""The study's own depth controllers: the paper's problem with fin-aware weights.

The weights live in ``data/better_weights.json``.  Same plant, same W3, same
synthesis and verification as the paper's design.

* :func:`better_design` — W1 with near-integral action and W2 pricing fin
  motion so that a 1 m step stays within the study's fin limit (``fin_limit_deg`` of
  ``data/weights.json``).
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
    """``{"W1": ..., "W2": ..., "W3": ...}`` of the study's designs (``data/better_weights.json``).

    Returns
    -------
    dict
        The three weights as expressions in ``s`` (W3 is eq. 18's).
    """
    d = _data()
    return {k: d[k] for k in ("W1", "W2", "W3")}


def disturbance_settings() -> dict:
    """The two-degree-of-freedom settings of :func:`disturbance_design` (``data/better_weights.json``).

    Returns
    -------
    dict
        ``input_disturbance`` (the weight of the fin disturbance d, rad of fin per unit of d)
        and ``prefilter_time_constant`` (τ of the reference prefilter 1/(τs + 1), s).

    Examples
    --------
    >>> from auvlib.study.better import disturbance_settings
    >>> sorted(disturbance_settings())
    ['input_disturbance', 'prefilter_time_constant']
    """
    d = _data()
    return {k: float(d[k]) for k in ("input_disturbance", "prefilter_time_constant")}


def better_design(speed=None) -> Design:
    """H∞ design with the study's weights (1-DOF, no disturbance channel).

    The mixed-sensitivity problem of eq. 16–17 on the paper's plant (eq. 9–10) with the
    weights of ``data/better_weights.json`` in place of eq. 18: W1 with near-integral
    action (so the step settles at 1 m within the horizon) and W2 = 2 pricing fin motion
    (so a 1 m step keeps the fin inside the study's limit). The controller still cancels
    the plant's integrator, so a constant fin bias is rejected only over hours; see
    :func:`disturbance_design`.

    Parameters
    ----------
    speed : float, optional
        Forward speed U in m/s (eq. 10); default the design speed of eq. 11.

    Returns
    -------
    auvlib.control.synthesis.Design
        The design at the default back-off (γ = 1.005 γ_opt).

    Raises
    ------
    auvlib.base.errors.ParameterError
        A speed that is not positive or beyond the model's range.

    Examples
    --------
    >>> import math
    >>> from auvlib.base import depth_plane_ss
    >>> from auvlib.control import closed_loop_step, step_metrics, verify_design
    >>> from auvlib.study import better_design, paper_parameters
    >>> d = better_design()
    >>> verify_design(d).ok, d.controller_order
    (True, 4)
    >>> s = closed_loop_step(d.K, depth_plane_ss())
    >>> m = step_metrics(s["t"], s["z"], s["u"])
    >>> (
    ...     bool(m.overshoot < 1),
    ...     math.degrees(m.peak_control) < paper_parameters().fin_limit_deg,
    ... )
    (True, True)
    """
    from ..base.model import depth_plant

    return hinf_design(depth_plant(speed=speed), make_weights(**better_weight_expressions()))


def disturbance_design(speed=None) -> Design:
    """H∞ design with the study's weights and the fin-disturbance channel of ``data/better_weights.json``.

    The weights of :func:`better_design`, plus a fin disturbance d (scaled by
    ``input_disturbance``) as a second exogenous input of the generalised plant: it enters
    like u but is not weighted by W2, so GS joins the H∞ objective and cancelling the
    integrator is no longer optimal. A fin bias is then rejected in seconds. Tracking and
    disturbance rejection pull one loop two ways: the unit step overshoots, so the book
    feeds the reference through the prefilter of :func:`prefiltered_step` (a
    two-degree-of-freedom loop).

    Parameters
    ----------
    speed : float, optional
        Forward speed U in m/s (eq. 10); default the design speed of eq. 11.

    Returns
    -------
    auvlib.control.synthesis.Design
        The design at the default back-off (γ = 1.005 γ_opt).

    Raises
    ------
    auvlib.base.errors.ParameterError
        A speed that is not positive or beyond the model's range.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.base import depth_plane_ss
    >>> from auvlib.control import simulate_loop, verify_design
    >>> from auvlib.study import better_design, disturbance_design
    >>> d = disturbance_design()
    >>> verify_design(d).ok
    True

    A 1° fin bias after 30 s, with and without the disturbance channel (m of depth error):

    >>> def bias_error(K):
    ...     r = simulate_loop(
    ...         K,
    ...         reference=0.0,
    ...         input_disturbance=np.radians(1.0),
    ...         t_final=30.0,
    ...         dt=1e-3,
    ...         plant_ss=depth_plane_ss(),
    ...     )
    ...     return abs(r["z"][-1])
    >>> bool(bias_error(d.K) < 1e-3), bool(bias_error(better_design().K) > 0.1)
    (True, True)
    """
    from ..base.model import depth_plant

    return hinf_design(
        depth_plant(speed=speed),
        make_weights(**better_weight_expressions()),
        input_disturbance=_data()["input_disturbance"],
    )


def prefiltered_step(amplitude: float = 1.0):
    r"""Reference r(t) = amplitude·(1 − e^{−t/τ}): a unit step through the first-order prefilter 1/(τs + 1).

    The reference of the two-degree-of-freedom loop of :func:`disturbance_design`:

    .. math::

        r(t) = a \left(1 - e^{-t/\tau}\right),

    with τ = ``prefilter_time_constant`` of ``data/better_weights.json``.

    Parameters
    ----------
    amplitude : float
        The depth change a (m).

    Returns
    -------
    callable
        ``r(t)`` for a time ``t`` in s (a float), as
        :func:`~auvlib.control.simulate.simulate_loop` takes for ``reference``.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.base import depth_plane_ss
    >>> from auvlib.control import simulate_loop, step_metrics
    >>> from auvlib.study import disturbance_design, prefiltered_step
    >>> r = prefiltered_step(10.0)
    >>> r(0.0), round(r(1e3), 6)
    (0.0, 10.0)

    Through the prefilter the unit step of :func:`disturbance_design` overshoots by a few
    percent (without it, by tens of percent):

    >>> s = simulate_loop(disturbance_design().K, reference=prefiltered_step(), dt=1e-3,
    ...                   plant_ss=depth_plane_ss())
    >>> bool(step_metrics(s["t"], s["z"], s["u"]).overshoot < 5)
    True
    """
    tau = float(_data()["prefilter_time_constant"])
    return lambda t: amplitude * (1.0 - math.exp(-t / tau))
