"""The REMUS box's spread against the H∞ weights of the study design, loop by loop and frequency
by frequency (the weight-coverage figure).
"""

from __future__ import annotations

import numpy as np

from ..control.frequency import frequency_response
from ..vehicle import box_design, cascade


def _loop_plants(design, vehicle=None):
    """(inner plant u → θ, outer plant θ_ref → z) of the study cascade on ``vehicle`` as (A, B, c) triples."""

    A, B, C = cascade.vehicle_linear_model(design.speed, design.servo_tau, vehicle=vehicle)
    Ad = A + B @ (design.kq * C[2:3])
    Acl, Bcl, Ccl = cascade._close_inner(Ad, B, C, design.inner.K)
    return (Ad, B, C[1:2], 0.0), (Acl, Bcl, Ccl[0:1], 0.0)


def weight_coverage(speed: float, samples: int = 200, omega=None, box: bool = True) -> dict:
    r"""The box's spread against what each H∞ loop of the study design tolerates, frequency by frequency.

    A mixed-sensitivity design with ‖[W1 S; W3 T]‖∞ = γ' < 1 keeps the loop stable for every
    plant

    .. math::

        G = G_0 \, (1 + W_3 \Delta_1)(1 + W_1 \Delta_2)^{-1},
        \qquad \lVert [\Delta_1 \; \Delta_2] \rVert_\infty \le 1/\gamma'

    (small gain: the perturbed loop's return difference is
    :math:`1 + T W_3 \Delta_1 + S W_1 \Delta_2`).  A plant G with :math:`r = G/G_0` lies in
    that set at ω when

    .. math::

        \lvert r - 1 \rvert \le \sqrt{\lvert W_3 \rvert^2 + \lvert r \rvert^2 \lvert W_1 \rvert^2} / \gamma'.

    The *coverage ratio* of the box at ω is the largest
    :math:`\lvert r - 1 \rvert \gamma' / \sqrt{\lvert W_3 \rvert^2 + \lvert r \rvert^2 \lvert W_1 \rvert^2}`
    over its controllable corners and ``samples`` random samples: ≤ 1 where the design's
    weights cover the box, > 1 where they do not.

    Parameters
    ----------
    speed : float
        Design and vehicle speed U (m/s).
    samples : int
        Random samples of the REMUS box, besides the controllable corners.
    omega : array_like of float, optional
        Frequencies (rad/s); default 400 points from 1e-3 to 1e2.
    box : bool
        Use the study design made over the box (``"robust"``; its first design takes
        minutes) rather than the nominal one.

    Returns
    -------
    dict
        ``omega``, ``vehicles`` (the number of vehicles compared); per loop (``"inner"``,
        ``"outer"``): ``spread`` (largest :math:`\lvert r - 1 \rvert`), ``W3``
        (:math:`\lvert W_3 \rvert / \gamma'`), ``W1`` (:math:`\lvert W_1 \rvert / \gamma'`),
        ``coverage`` (the ratio), ``gamma`` (γ').

    Examples
    --------
    The nominal study design at 1 m/s: its weights cover the box at low frequency, not
    near the crossover:

    >>> from auvlib.study import weight_coverage
    >>> c = weight_coverage(1.0, samples=5, omega=[0.01, 1.0], box=False)
    >>> sorted(c), c["inner"]["coverage"].shape
    (['inner', 'omega', 'outer', 'vehicles'], (2,))
    >>> (c["inner"]["coverage"] > 1).tolist(), (c["outer"]["coverage"] > 1).tolist()
    ([False, True], [False, True])
    """
    from ..vehicle import autopilot as ap
    from ..vehicle.coefficient_box import remus_box
    from ..vehicle.remus_linear import control_reversed

    omega = np.logspace(-3, 2, 400) if omega is None else np.asarray(omega, float)
    d = ap.study_design(speed, box=box)
    rbox = remus_box()
    vehicles = box_design.box_vehicles(speed, "controllable")
    vehicles += [v for v in (rbox.vehicle(s, speed) for s in rbox.samples(samples)) if not control_reversed(v)]
    nominal = _loop_plants(d)
    perturbed = [_loop_plants(d, v) for v in vehicles]
    out = {"omega": omega, "vehicles": len(vehicles)}
    for k, (name, loop) in enumerate((("inner", d.inner), ("outer", d.outer))):
        g0 = frequency_response(*nominal[k], omega)[:, 0, 0]
        K = loop.K
        kr = frequency_response(K.A, K.B, K.C, K.D, omega)[:, 0, 0]
        S = 1.0 / (1.0 + g0 * kr)
        T = 1.0 - S
        W1 = np.abs(loop.weights.W1(1j * omega)).ravel()
        W3 = np.abs(loop.weights.W3(1j * omega)).ravel()
        gamma = float(np.sqrt(np.abs(W1 * S) ** 2 + np.abs(W3 * T) ** 2).max())
        spread = np.zeros_like(omega)
        cover = np.zeros_like(omega)
        for p in perturbed:
            r = frequency_response(*p[k], omega)[:, 0, 0] / g0
            spread = np.maximum(spread, np.abs(r - 1.0))
            cover = np.maximum(cover, np.abs(r - 1.0) * gamma / np.sqrt(W3**2 + np.abs(r) ** 2 * W1**2))
        out[name] = {"spread": spread, "W3": W3 / gamma, "W1": W1 / gamma, "coverage": cover, "gamma": gamma}
    return out
