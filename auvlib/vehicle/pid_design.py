"""The PID pitch-loop baseline.

Its inner poles and its gains tuned per speed from ``data/autopilot.json``.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from .cascade import (
    _state_index,
    vehicle_linear_model,
)
from .controllers import (
    PIDGains,
)
from .specification import (
    autopilot_data,
)


def pid_inner_poles(speed: float, kp: float, kd: float, ki: float, servo_tau: float = 0.1, factors=None):
    """Closed-loop poles of the PID pitch loop δ = kp θ + kd q + ki ∫θ on the REMUS linearisation.

    Heave coupling and servo lag are included; the depth state, which does not feed back,
    is left out.

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    kp, kd, ki : float
        Pitch-loop gains (see :class:`~auvlib.vehicle.controllers.PIDGains`).
    servo_tau : float
        Servo lag (s).
    factors : dict, optional
        Uncertainty factors of :class:`~auvlib.vehicle.remus.Remus100`.

    Returns
    -------
    numpy.ndarray
        Complex poles (1/s).

    Raises
    ------
    ParameterError
        For a bad speed or factors.

    Examples
    --------
    >>> from auvlib.vehicle import pid_gains, pid_inner_poles
    >>> g = pid_gains(1.0)
    >>> bool(pid_inner_poles(1.0, g.kp, g.kd, g.ki).real.max() < 0)
    True
    """
    A, B, C = vehicle_linear_model(speed, servo_tau, factors)
    n = A.shape[0]
    Acl = np.zeros((n + 1, n + 1))
    Acl[:n, :n] = A + B @ (kp * C[1:2] + kd * C[2:3])
    Acl[:n, n:] = B * ki
    Acl[n, :n] = C[1]
    iz = int(np.argmax(np.abs(C[0])))
    keep = [k for k in range(n + 1) if k != iz]
    return np.linalg.eigvals(Acl[np.ix_(keep, keep)])


@lru_cache(maxsize=8)
def _pid_inner_tuning(U0: float, wn: float, zeta: float, alpha: float, servo_tau: float):
    """(kp, kd, ki) at U0: analytic placement on the 2nd-order pitch model, then refined so that the
    full linear pitch loop has poles at −ζω ± jω√(1−ζ²) and −αω (least squares on the pole distance)."""
    from scipy.optimize import least_squares

    A, B, C = vehicle_linear_model(U0, servo_tau=0.0)
    iq, ith = _state_index(C, 2), _state_index(C, 1)
    a_qq, a_qth, b = A[iq, iq], A[iq, ith], B[iq, 0]
    x0 = np.array(
        [
            -(wn * wn * (1 + 2 * zeta * alpha) + a_qth) / b,
            -(2 * zeta * wn + alpha * wn + a_qq) / b,
            -alpha * wn**3 / b,
        ]
    )
    target = np.array([complex(-zeta * wn, wn * math.sqrt(1 - zeta * zeta)), -alpha * wn])

    def residual(x):
        ev = pid_inner_poles(U0, x[0], x[1], x[2], servo_tau)
        return np.array([np.min(np.abs(ev - t)) for t in target])

    sol = least_squares(residual, x0, x_scale=np.abs(x0))
    return tuple(float(v) for v in sol.x), tuple(float(v) for v in x0), float(np.max(residual(sol.x)))


def pid_gains(speed: float, pitch_limit_deg: float | None = None) -> PIDGains:
    """Gains of the cascade PID at ``speed``, by successive loop closure (``data/autopilot.json``).

    Inner loop, tuned once at the tuning speed U₀: δ = kp θ_e + kd q + ki ∫θ_e with
    θ_e = θ − θ_ref.  A first guess from the pitch equation alone, q̇ = a_qq q + a_qθ θ + b δ
    (characteristic polynomial s³ + (−a_qq − b kd) s² + (−a_qθ − b kp) s − b ki set to
    (s² + 2ζω s + ω²)(s + αω)), is refined on the full REMUS linearisation with the heave
    coupling and the 0.1 s servo lag so that the loop has its dominant pair at ω =
    ``inner_wn`` with damping ζ = ``inner_zeta`` and the integrator's pole at α ω: the
    pitch equation alone misses the Munk moment, which destabilises the hull, and gains
    placed on it give a loop that oscillates at 2.5 m/s.  The three gains are scheduled as
    (U₀/U)² (fin lift ∝ U²).  Outer loop: the depth kinematics ż ≈ −U θ with a perfect
    inner loop give the loop gain kz U/s, so kz = ω_o/U sets the crossover ω_o =
    ``outer_bandwidth`` (five times below the inner ω) and kzi = α_o ω_o kz puts the PI
    zero α_o = ``outer_integral_ratio`` times lower.  θ_ref is clipped at the pitch limit.

    Parameters
    ----------
    speed : float
        Forward speed (m/s) the gains are scheduled for.
    pitch_limit_deg : float, optional
        Clip of θ_ref (deg); default ``pitch_limit_deg`` of ``data/autopilot.json``.

    Returns
    -------
    PIDGains

    Raises
    ------
    ParameterError
        For a speed outside the autopilots' range (the gains scale as 1/U and 1/U²).

    Examples
    --------
    >>> from auvlib.vehicle import pid_gains
    >>> g1, g2 = pid_gains(1.0), pid_gains(2.0)
    >>> g1.kz, g2.kz  # ω_o/U
    (0.3, 0.15)
    >>> g2.kp / g1.kp  # (U₀/U)²: the fin lift grows as U²
    0.25
    """
    from ..base.validate import check_autopilot_speed

    speed = check_autopilot_speed(speed)  # the gains scale as 1/U and 1/U²: U <= 0 flips or divides by 0
    cfg = autopilot_data()
    p = cfg["pid"]
    lim = math.radians(cfg["pitch_limit_deg"] if pitch_limit_deg is None else pitch_limit_deg)
    U0 = float(p["tuning_speed"])
    (kp0, kd0, ki0), first, miss = _pid_inner_tuning(
        U0, float(p["inner_wn"]), float(p["inner_zeta"]), float(p["inner_integral_ratio"]), float(p["servo_tau"])
    )
    s = (U0 / float(speed)) ** 2
    wo = float(p["outer_bandwidth"])
    kz = wo / float(speed)
    kzi = float(p["outer_integral_ratio"]) * wo * kz
    return PIDGains(
        speed=float(speed),
        kp=kp0 * s,
        ki=ki0 * s,
        kd=kd0 * s,
        kz=kz,
        kzi=kzi,
        pitch_limit=lim,
        tracking_time=float(p["aw_tracking_time_s"]),
        notes={"tuning_speed": U0, "schedule": s, "pitch_model_gains": first, "pole_miss": miss},
    )
