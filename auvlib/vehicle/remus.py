"""Nonlinear depth-plane model of the REMUS 100 AUV (heave, pitch, depth, pitch angle).

The paper designs on a three-state linear model whose coefficients it takes from its
reference [3] (Table 1, eq. 7/9).  This module gives the study an independent plant:
the REMUS 100 of Prestero {cite}`prestero_2001` (the vehicle Fossen's handbook
{cite}`fossen_2011` also describes), with the coefficients of ``data/remus100.json``,
at a constant forward speed U held by the propeller.

Equations (origin at the centre of buoyancy, x_G = 0, NED: z down, θ nose up, a
positive stern-plane angle δs pitches the nose down and the vehicle dives)::

    (m − Z_ẇ) ẇ − Z_q̇ q̇ = Z_uw U w + (Z_uq + m) U q + Z_ww w|w| + Z_qq q|q|
                            + m z_G q² + Z_uuδs U² δs + (W − B) cos θ
    −M_ẇ ẇ + (I_yy − M_q̇) q̇ = M_uw U w + M_uq U q + M_ww w|w| + M_qq q|q|
                            − m z_G w q − z_G W sin θ + M_uuδs U² δs + M_d
    ż = −U sin θ + w cos θ,      θ̇ = q

(Prestero's equations of motion restricted to the vertical plane, u = U constant,
v = p = r = 0.)  M_d is an external pitch-moment disturbance (N m, e.g. a trim
error).  W − B is zero by default (neutrally buoyant); ``net_buoyancy`` sets it.

The stern plane is a servo: the command is clipped to the angle limit, then the
fin angle follows it with a first-order lag τ whose rate is limited.

Notes
-----
With Prestero's combined coefficients the hull is statically unstable in pitch
(M_uw = +24 kg: the Munk moment M_uwa = 34.6 kg outweighs the fins' and body's
restoring lift), and the linearised heave–pitch model has a pair of unstable
poles at every speed of the study (0.21 ± 0.44j rad/s at 1 m/s).  The paper's
three-state model (eq. 7) is stable; an autopilot for this vehicle must
stabilise pitch.  This is a property of the published coefficients, not of
the simulator (see :func:`linearise`).

The same Munk moment makes the fin far more effective in steady state than
the paper's Table 1 suggests: with a 15° fin the REMUS holds about 34° of
pitch at 1 m/s (:func:`steady_pitch`), and from about 1.5 m/s no steady pitch
below 90° exists (a held hard-over fin loops the vehicle).  The hard-over
bound of a 10 m change at 1 m/s is therefore about 23 s, not the ≈ 80 s that
Table 1's printed M_δs (9° of pitch) implies; see :func:`mdelta_evidence`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, replace
from functools import cache

import numpy as np

from ..base.errors import ParameterError
from ..base.params import DATA_DIR
from ..base.validate import _finite_float, _show, check_speed

__all__ = [
    "FACTOR_KEYS",
    "DepthRun",
    "Remus100",
    "RemusParams",
    "control_reversed",
    "depth_hold_trim",
    "depth_rate_per_fin",
    "depth_tf",
    "hard_over_bound",
    "linearise",
    "remus_data",
    "remus_params",
    "simulate_depth_change",
    "small_signal_check",
    "steady_pitch",
    "step_metrics",
]

#: Keys of the multiplicative uncertainty factors accepted by :class:`Remus100`.
#: ``Mdelta`` scales the fin moment M_uuδs, ``Mqdot`` the added inertia M_q̇,
#: ``Mtheta`` the hydrostatic moment z_G W (the three parameters of the paper's
#: Section 6 box, :data:`auvlib.uncertain.uncertainty.PARAMETER_NAMES`); ``Mq`` scales the
#: linear pitch damping M_uq.
FACTOR_KEYS = ("Mdelta", "Mqdot", "Mtheta", "Mq")

#: Band around the new depth for settling and for the hard-over bound (fraction of the step).
SETTLING_BAND = 0.02

#: Largest |θ| (rad) before a run is declared diverged: beyond 90° the depth-plane model
#: (pitch as an Euler angle, attached cross-flow) no longer describes the vehicle.
MAX_PITCH = 0.5 * math.pi

_MAX_STEP_M = 1.0e4
_MAX_DURATION = 1.0e5
_MAX_SAMPLES = 2.0e7


# --------------------------------------------------------------------------- data


@cache
def remus_data() -> dict:
    """Contents of ``data/remus100.json`` (coefficients with symbol, value, unit, source)."""
    with open(DATA_DIR / "remus100.json", encoding="utf-8") as f:
        return json.load(f)


@dataclass(frozen=True)
class RemusParams:
    """REMUS 100 depth-plane coefficients (SI units, see ``data/remus100.json``).

    Attributes are named as the keys of ``data/remus100.json`` (``Zuw`` is Z_uw,
    ``Muuds`` is M_uuδs, ...).  ``B_measured`` is only used with
    ``net_buoyancy="measured"``.
    """

    m: float
    W: float
    B_measured: float
    zG: float
    Iyy: float
    Zwdot: float
    Zqdot: float
    Mwdot: float
    Mqdot: float
    Xudot: float
    Zuw: float
    Zuq: float
    Muw: float
    Muq: float
    Zww: float
    Zqq: float
    Mww: float
    Mqq: float
    Zuuds: float
    Muuds: float
    Muwa: float
    g: float

    @property
    def Mtheta(self) -> float:
        """Hydrostatic pitch stiffness −z_G W (N m/rad), the paper's M_θ."""
        return -self.zG * self.W

    @property
    def pitch_inertia(self) -> float:
        """I_yy − M_q̇ (kg m²), the paper's effective pitch inertia."""
        return self.Iyy - self.Mqdot

    def scaled(self, **factors: float) -> RemusParams:
        """Copy with some coefficients multiplied by factors, e.g. ``scaled(Muuds=1.2)``."""
        return replace(self, **{k: getattr(self, k) * v for k, v in factors.items()})


@cache
def remus_params() -> RemusParams:
    """Prestero's REMUS 100 coefficients from ``data/remus100.json``.

    Examples
    --------
    >>> remus_params().Muuds
    -6.15
    """
    c = remus_data()["coefficients"]
    return RemusParams(**{f.name: float(c[f.name]["value"]) for f in fields(RemusParams)})


def _actuator_default(name: str) -> float:
    return float(remus_data()["actuator"][name]["value"])


# --------------------------------------------------------------------------- validation


def _positive(value, name, what, upper=None, allow_zero=False):
    x = _finite_float(value, name, what)
    if x < 0 or (x == 0 and not allow_zero):
        raise ParameterError(f"{name}: must be {'>= 0' if allow_zero else '> 0'}, got {_show(value)}")
    if upper is not None and x > upper:
        raise ParameterError(f"{name}: must be at most {upper:g}, got {_show(value)}")
    return x


def _check_fin_limit(value) -> float:
    x = _finite_float(value, "fin_limit_deg", "a fin angle limit in degrees")
    if not 0 < x <= 90:
        raise ParameterError(f"fin_limit_deg: must be in (0, 90] degrees, got {_show(value)}")
    return x


def _check_factors(factors) -> dict:
    if factors is None:
        return {}
    if not isinstance(factors, Mapping):
        raise ParameterError(f"factors: expected a dict like {{'Mdelta': 1.1}}, got {_show(factors)}")
    out = {}
    for k, v in factors.items():
        if k not in FACTOR_KEYS:
            raise ParameterError(f"factors: unknown key {k!r}; allowed {FACTOR_KEYS}")
        f = _finite_float(v, f"factors[{k!r}]", "a positive factor")
        if f <= 0:
            raise ParameterError(f"factors[{k!r}]: must be > 0, got {_show(v)}")
        out[k] = f
    return out


def _check_params(params) -> RemusParams:
    if params is None:
        return remus_params()
    if isinstance(params, RemusParams):
        return params
    if isinstance(params, Mapping):
        names = {f.name for f in fields(RemusParams)}
        bad = [k for k in params if k not in names]
        if bad:
            raise ParameterError(f"params: unknown coefficient(s) {_show(bad)}")
        vals = {k: _finite_float(v, f"params[{k!r}]", "a number") for k, v in params.items()}
        return replace(remus_params(), **vals)
    raise ParameterError(f"params: expected None, a RemusParams or a dict of coefficients, got {_show(params)}")


# --------------------------------------------------------------------------- vehicle


@dataclass(frozen=True)
class Remus100:
    """The REMUS 100 in the depth plane at constant forward speed, with its stern-plane servo.

    Parameters
    ----------
    speed : float
        Forward speed U (m/s), 0 < U ≤ 20 (the REMUS 100 cruises at 1–2.5 m/s).
    fin_limit_deg : float
        Stern-plane angle limit (deg), in (0, 90]; default 15°.
    fin_rate_deg_s : float, optional
        Fin rate limit (deg/s); ``None`` (default) takes 20°/s from
        ``data/remus100.json`` (a typical small-AUV servo, not from Prestero);
        ``math.inf`` for no rate limit.
    servo_tau : float, optional
        First-order servo lag (s), >= 0 (0: none); ``None`` (default) takes 0.1 s
        from ``data/remus100.json`` (typical, not from Prestero).
    params : RemusParams or dict, optional
        Coefficients; ``None`` uses Prestero's (:func:`remus_params`); a dict overrides
        some of them, e.g. ``{"Muw": 10.0}``.
    factors : dict, optional
        Multiplicative uncertainty factors: ``"Mdelta"`` (fin moment M_uuδs),
        ``"Mqdot"`` (added inertia M_q̇), ``"Mtheta"`` (hydrostatic moment z_G W),
        the three parameters of the paper's Section 6 box
        (:mod:`auvlib.uncertain.uncertainty`), and ``"Mq"`` (pitch damping M_uq).
    net_buoyancy : float or "measured"
        B − W in N (positive: buoyant, the vehicle rises at zero fin); default 0
        (neutral).  ``"measured"`` uses Prestero's measured B − W = 7 N.

    Raises
    ------
    ParameterError
        (a ``ValueError``) for a bad speed, fin limit, rate, lag, factor or coefficient.

    Examples
    --------
    >>> veh = Remus100(speed=1.0)
    >>> round(veh.fin_limit, 4)
    0.2618
    """

    speed: float = 1.0
    fin_limit_deg: float = 15.0
    fin_rate_deg_s: float | None = None
    servo_tau: float | None = None
    params: RemusParams | Mapping | None = None
    factors: Mapping | None = None
    net_buoyancy: float | str = 0.0
    _c: tuple = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        set_ = object.__setattr__
        set_(self, "speed", check_speed(self.speed))
        set_(self, "fin_limit_deg", _check_fin_limit(self.fin_limit_deg))
        rate = _actuator_default("fin_rate_deg_s") if self.fin_rate_deg_s is None else self.fin_rate_deg_s
        if rate is not None and not (isinstance(rate, float) and math.isinf(rate) and rate > 0):
            rate = _positive(rate, "fin_rate_deg_s", "a fin rate limit in deg/s (or None)", upper=1e4)
        set_(self, "fin_rate_deg_s", float(rate))
        tau = _actuator_default("servo_tau") if self.servo_tau is None else self.servo_tau
        set_(self, "servo_tau", _positive(tau, "servo_tau", "a servo time constant in s", upper=10.0, allow_zero=True))
        p = _check_params(self.params)
        set_(self, "params", p)
        f = _check_factors(self.factors)
        set_(self, "factors", dict(f))
        if isinstance(self.net_buoyancy, str):
            if self.net_buoyancy != "measured":
                raise ParameterError(f"net_buoyancy: expected a number in N or 'measured', got {self.net_buoyancy!r}")
            nb = p.B_measured - p.W
        else:
            nb = _finite_float(self.net_buoyancy, "net_buoyancy", "B − W in N")
            if abs(nb) > p.W:
                raise ParameterError(f"net_buoyancy: must be at most the weight {p.W:g} N in size, got {nb:g}")
        set_(self, "net_buoyancy", nb)
        set_(self, "_c", self._coefficients())

    # ------------------------------------------------------------------ derived

    @property
    def fin_limit(self) -> float:
        """Fin angle limit (rad)."""
        return math.radians(self.fin_limit_deg)

    @property
    def fin_rate(self) -> float:
        """Fin rate limit (rad/s); ``inf`` for none."""
        return math.radians(self.fin_rate_deg_s)

    @property
    def effective(self) -> RemusParams:
        """Coefficients with the uncertainty factors applied."""
        f = self.factors
        return self.params.scaled(
            Muuds=f.get("Mdelta", 1.0), Mqdot=f.get("Mqdot", 1.0), zG=f.get("Mtheta", 1.0), Muq=f.get("Mq", 1.0)
        )

    @property
    def key(self) -> tuple:
        """Hashable description of the vehicle (for caches)."""
        return (
            self.speed,
            self.fin_limit_deg,
            self.fin_rate_deg_s,
            self.servo_tau,
            self.params,
            tuple(sorted(self.factors.items())),  # the dict itself is not hashable
            self.net_buoyancy,
        )

    def _coefficients(self) -> tuple:
        """Floats of the right-hand side at this speed (inner loop uses only these)."""
        p, U = self.effective, self.speed
        a11, a12 = p.m - p.Zwdot, -p.Zqdot
        a21, a22 = -p.Mwdot, p.Iyy - p.Mqdot
        det = a11 * a22 - a12 * a21
        i11, i12, i21, i22 = a22 / det, -a12 / det, -a21 / det, a11 / det
        mzg = p.m * p.zG
        return (
            i11,
            i12,
            i21,
            i22,
            p.Zuw * U,  # zw
            (p.Zuq + p.m) * U,  # zq (with the rigid-body m U q)
            p.Zww,
            p.Zqq,
            mzg,
            p.Zuuds * U * U,  # zd
            -self.net_buoyancy,  # W − B
            p.Muw * U,  # mw
            p.Muq * U,  # mq
            p.Mww,
            p.Mqq,
            p.zG * p.W,  # hydrostatic stiffness
            p.Muuds * U * U,  # md
            U,
        )

    def derivatives(self, w, q, z, theta, delta, moment=0.0) -> tuple[float, float, float, float]:
        """(ẇ, q̇, ż, θ̇) of the vehicle for fin angle ``delta`` (rad) and pitch disturbance ``moment`` (N m)."""
        return _rhs4(self._c, float(w), float(q), float(theta), float(delta), float(moment))


def _rhs(c, w, q, th, d, md):
    """(ẇ, q̇) from the coefficient tuple of :meth:`Remus100._coefficients`."""
    i11, i12, i21, i22, zw, zq, zww, zqq, mzg, zd, wmb, mw, mq, mww, mqq, bg, mdl, _U = c
    Z = zw * w + zq * q + zww * w * abs(w) + zqq * q * abs(q) + mzg * q * q + zd * d + wmb * math.cos(th)
    M = mw * w + mq * q + mww * w * abs(w) + mqq * q * abs(q) - mzg * w * q - bg * math.sin(th) + mdl * d + md
    return i11 * Z + i12 * M, i21 * Z + i22 * M


def _rhs4(c, w, q, th, d, md):
    wd, qd = _rhs(c, w, q, th, d, md)
    return wd, qd, -c[17] * math.sin(th) + w * math.cos(th), q


def _make_stepper(c, dt):
    """One RK4 step of (w, q, z, θ) over ``dt`` with the fin and disturbance held, in plain floats.

    Written out (no tuples, no numpy) because it runs 60 000 times per 300-s run.
    """
    i11, i12, i21, i22, zw, zq, zww, zqq, mzg, zd, wmb, mw, mq, mww, mqq, bg, mdl, U = c
    sin, cos = math.sin, math.cos
    h2, h6 = 0.5 * dt, dt / 6.0

    def step(w, q, z, th, d, md):
        zf = zd * d
        mf = mdl * d + md
        # stage 1
        s, co = sin(th), cos(th)
        Z = zw * w + zq * q + zww * w * abs(w) + zqq * q * abs(q) + mzg * q * q + zf + wmb * co
        M = mw * w + mq * q + mww * w * abs(w) + mqq * q * abs(q) - mzg * w * q - bg * s + mf
        k1w, k1q, k1z, k1t = i11 * Z + i12 * M, i21 * Z + i22 * M, w * co - U * s, q
        # stage 2
        w2, q2, t2 = w + h2 * k1w, q + h2 * k1q, th + h2 * k1t
        s, co = sin(t2), cos(t2)
        Z = zw * w2 + zq * q2 + zww * w2 * abs(w2) + zqq * q2 * abs(q2) + mzg * q2 * q2 + zf + wmb * co
        M = mw * w2 + mq * q2 + mww * w2 * abs(w2) + mqq * q2 * abs(q2) - mzg * w2 * q2 - bg * s + mf
        k2w, k2q, k2z, k2t = i11 * Z + i12 * M, i21 * Z + i22 * M, w2 * co - U * s, q2
        # stage 3
        w3, q3, t3 = w + h2 * k2w, q + h2 * k2q, th + h2 * k2t
        s, co = sin(t3), cos(t3)
        Z = zw * w3 + zq * q3 + zww * w3 * abs(w3) + zqq * q3 * abs(q3) + mzg * q3 * q3 + zf + wmb * co
        M = mw * w3 + mq * q3 + mww * w3 * abs(w3) + mqq * q3 * abs(q3) - mzg * w3 * q3 - bg * s + mf
        k3w, k3q, k3z, k3t = i11 * Z + i12 * M, i21 * Z + i22 * M, w3 * co - U * s, q3
        # stage 4
        w4, q4, t4 = w + dt * k3w, q + dt * k3q, th + dt * k3t
        s, co = sin(t4), cos(t4)
        Z = zw * w4 + zq * q4 + zww * w4 * abs(w4) + zqq * q4 * abs(q4) + mzg * q4 * q4 + zf + wmb * co
        M = mw * w4 + mq * q4 + mww * w4 * abs(w4) + mqq * q4 * abs(q4) - mzg * w4 * q4 - bg * s + mf
        k4w, k4q, k4z = i11 * Z + i12 * M, i21 * Z + i22 * M, w4 * co - U * s
        return (
            w + h6 * (k1w + 2.0 * (k2w + k3w) + k4w),
            q + h6 * (k1q + 2.0 * (k2q + k3q) + k4q),
            z + h6 * (k1z + 2.0 * (k2z + k3z) + k4z),
            th + h6 * (k1t + 2.0 * (k2t + k3t) + q4),
        )

    return step


def _servo(vehicle: Remus100, dt: float):
    """Fin update over ``dt``: exact first-order lag towards the clipped command, rate limited."""
    lim = vehicle.fin_limit
    tau = vehicle.servo_tau
    alpha = 1.0 if tau == 0 else -math.expm1(-dt / tau)
    dmax = vehicle.fin_rate * dt

    def servo(delta, cmd):
        c = lim if cmd > lim else (-lim if cmd < -lim else cmd)
        move = (c - delta) * alpha
        if move > dmax:
            move = dmax
        elif move < -dmax:
            move = -dmax
        d = delta + move
        return lim if d > lim else (-lim if d < -lim else d)

    return servo


# --------------------------------------------------------------------------- simulation


@dataclass
class DepthRun:
    """Result of :func:`simulate_depth_change` (arrays sampled every ``dt``, SI units, angles in rad).

    Attributes
    ----------
    t, depth, pitch, pitch_rate, heave_velocity : numpy.ndarray
        Time (s), true depth z (m, down), pitch θ (rad, nose up), q (rad/s), w (m/s).
    fin, fin_command : numpy.ndarray
        Actual stern-plane angle (after lag, rate and angle limits) and the
        autopilot's command (rad), both at the start of each step.
    reference : numpy.ndarray
        Depth reference (m).
    step, speed, fin_limit, initial_depth : float
        Depth change (m), U (m/s), fin limit (rad), starting depth (m).
    diverged : bool
        The run ended early: non-finite state or command, |θ| > 90°, or the
        depth more than ``10·|step| + 100`` m from the reference.
    vehicle : Remus100
        The vehicle simulated (for :func:`step_metrics`'s hard-over bound).
    dt : float
        Step (s).
    """

    t: np.ndarray
    depth: np.ndarray
    pitch: np.ndarray
    pitch_rate: np.ndarray
    heave_velocity: np.ndarray
    fin: np.ndarray
    fin_command: np.ndarray
    reference: np.ndarray
    step: float
    speed: float
    fin_limit: float
    initial_depth: float
    diverged: bool
    vehicle: Remus100 | None = None
    dt: float = 0.005


def _check_autopilot(autopilot):
    for name in ("reset", "step"):
        if not callable(getattr(autopilot, name, None)):
            raise ParameterError(
                f"autopilot: needs methods reset(depth, pitch) and step(depth_ref, depth, pitch, pitch_rate), "
                f"{type(autopilot).__name__} has no {name}()"
            )


def _check_run(step, duration, dt, initial_depth, disturbance, disturbance_time, sds):
    step = _finite_float(step, "step", "a depth change in m")
    if abs(step) > _MAX_STEP_M:
        raise ParameterError(f"step: must be at most {_MAX_STEP_M:g} m in size, got {step:g}")
    duration = _positive(duration, "duration", "a run length in s", upper=_MAX_DURATION)
    dt = _positive(dt, "dt", "a time step in s", upper=1.0)
    if duration / dt > _MAX_SAMPLES:
        raise ParameterError(f"dt: {duration:g} s at dt = {dt:g} s is more than {_MAX_SAMPLES:g} steps")
    z0 = _finite_float(initial_depth, "initial_depth", "a depth in m")
    dist = _finite_float(disturbance, "disturbance", "a pitch moment in N m")
    t_d = _positive(disturbance_time, "disturbance_time", "a time in s", allow_zero=True)
    sds = {k: _positive(v, k, "a standard deviation", allow_zero=True) for k, v in sds.items()}
    return step, duration, dt, z0, dist, t_d, sds


def _rng(seed):
    if isinstance(seed, np.random.Generator):
        return seed
    if seed is None:
        return np.random.default_rng(int(remus_data()["noise"]["seed"]))
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError(f"seed: expected a whole number >= 0, None or a numpy Generator, got {_show(seed)}")
    return np.random.default_rng(int(seed))


def simulate_depth_change(
    autopilot,
    vehicle: Remus100 | None = None,
    step: float = 10.0,
    duration: float = 300.0,
    dt: float = 0.005,
    initial_depth: float = 20.0,
    disturbance: float = 0.0,
    disturbance_time: float = 0.0,
    noise_depth_sd: float = 0.0,
    noise_pitch_sd: float = 0.0,
    seed=0,
    noise_rate_sd: float = 0.0,
) -> DepthRun:
    """Depth change of the nonlinear REMUS 100 under an autopilot (fixed-step RK4).

    The vehicle starts in level trim (w = q = θ = 0, fin 0) at ``initial_depth``;
    the reference is ``initial_depth + step`` from t = 0.  Every ``dt`` the
    autopilot gets the measured (noisy) depth, pitch and pitch rate and returns a
    fin command (rad), held constant over the step (zero-order hold).  The command
    goes through the servo (angle limit, first-order lag, rate limit, exact for a
    constant command over the step); the vehicle is integrated by one RK4 step
    with the mean fin angle of the step.

    Parameters
    ----------
    autopilot : object
        With ``reset(depth, pitch)`` (called once with the initial measurements)
        and ``step(depth_ref, depth, pitch, pitch_rate) -> delta_cmd`` (rad).
    vehicle : Remus100, optional
        Default ``Remus100()`` (1 m/s, ±15°, 20°/s, τ = 0.1 s).
    step : float
        Depth change (m, positive = deeper); 0 for a regulation run.
    duration, dt : float
        Run length and step (s); the autopilot runs every ``dt`` (200 Hz by default).
    initial_depth : float
        Starting depth (m).
    disturbance : float
        Pitch-moment disturbance M_d (N m, positive nose up), a step at
        ``disturbance_time`` (s; 0: present from the start, e.g. a trim error).
    noise_depth_sd, noise_pitch_sd, noise_rate_sd : float
        Standard deviations of white sensor noise on depth (m), pitch and pitch
        rate (rad, rad/s), drawn from ``numpy.random.default_rng(seed)``.
    seed : int, numpy.random.Generator or None
        Noise seed; ``None`` uses the seed of ``data/remus100.json``.

    Returns
    -------
    DepthRun
        Sampled at ``t = k·dt``; shorter than ``duration`` if the run diverged.

    Raises
    ------
    ParameterError
        (a ``ValueError``) for a non-finite or out-of-range argument or an
        autopilot without ``reset``/``step``, before any simulation.

    Examples
    --------
    >>> class Hold:
    ...     def reset(self, depth, pitch): pass
    ...     def step(self, ref, z, th, q): return 0.0
    >>> run = simulate_depth_change(Hold(), step=0.0, duration=1.0)
    >>> float(abs(run.depth - 20.0).max())
    0.0
    """
    veh = Remus100() if vehicle is None else vehicle
    if not isinstance(veh, Remus100):
        raise ParameterError(f"vehicle: expected a Remus100, got {_show(veh)}")
    _check_autopilot(autopilot)
    step, duration, dt, z0, dist, t_d, sds = _check_run(
        step,
        duration,
        dt,
        initial_depth,
        disturbance,
        disturbance_time,
        {"noise_depth_sd": noise_depth_sd, "noise_pitch_sd": noise_pitch_sd, "noise_rate_sd": noise_rate_sd},
    )
    rng = _rng(seed)
    n = int(round(duration / dt))
    nz = (rng.normal(0.0, sds["noise_depth_sd"], n + 1) if sds["noise_depth_sd"] > 0 else np.zeros(n + 1)).tolist()
    nt = (rng.normal(0.0, sds["noise_pitch_sd"], n + 1) if sds["noise_pitch_sd"] > 0 else np.zeros(n + 1)).tolist()
    nq = (rng.normal(0.0, sds["noise_rate_sd"], n + 1) if sds["noise_rate_sd"] > 0 else np.zeros(n + 1)).tolist()
    k_dist = int(math.ceil(t_d / dt - 1e-9))  # first step with the disturbance on

    rk4 = _make_stepper(veh._c, dt)
    lim, dmax = veh.fin_limit, veh.fin_rate * dt
    alpha = 1.0 if veh.servo_tau == 0 else -math.expm1(-dt / veh.servo_tau)  # exact lag for a held command
    ref = z0 + step
    z_bound = 10.0 * abs(step) + 100.0
    isfinite = math.isfinite
    ap_step = autopilot.step

    w = q = th = delta = 0.0
    z = z0
    autopilot.reset(z0 + nz[0], nt[0])
    rec = []
    append = rec.append
    diverged = False
    for k in range(n + 1):
        cmd = float(ap_step(ref, z + nz[k], th + nt[k], q + nq[k]))
        append((z, th, q, w, delta, cmd))
        if not isfinite(cmd):
            diverged = True
            break
        if k == n:
            break
        # servo (same as _servo, inlined: this loop runs 60 000 times a run)
        c = lim if cmd > lim else (-lim if cmd < -lim else cmd)
        move = (c - delta) * alpha
        move = dmax if move > dmax else (-dmax if move < -dmax else move)
        d_new = delta + move
        d_new = lim if d_new > lim else (-lim if d_new < -lim else d_new)
        w, q, z, th = rk4(w, q, z, th, 0.5 * (delta + d_new), dist if k >= k_dist else 0.0)
        delta = d_new
        # NaN fails every comparison, so this also catches non-finite states
        if not (abs(th) < MAX_PITCH and abs(z - ref) < z_bound and abs(w) < 100.0 and abs(q) < 100.0):
            diverged = True
            break
    arr = np.array(rec, dtype=float).reshape(-1, 6)
    m = arr.shape[0]
    return DepthRun(
        t=np.arange(m) * dt,
        depth=arr[:, 0].copy(),
        pitch=arr[:, 1].copy(),
        pitch_rate=arr[:, 2].copy(),
        heave_velocity=arr[:, 3].copy(),
        fin=arr[:, 4].copy(),
        fin_command=arr[:, 5].copy(),
        reference=np.full(m, ref),
        step=step,
        speed=veh.speed,
        fin_limit=veh.fin_limit,
        initial_depth=z0,
        diverged=diverged,
        vehicle=veh,
        dt=dt,
    )


# --------------------------------------------------------------------------- hard-over bound


def _vehicle_from(speed, fin_limit_deg, fin_rate_deg_s, servo_tau, params, factors, net_buoyancy) -> Remus100:
    if isinstance(speed, Remus100):
        return speed
    return Remus100(
        speed=speed,
        fin_limit_deg=fin_limit_deg,
        fin_rate_deg_s=fin_rate_deg_s,
        servo_tau=servo_tau,
        params=params,
        factors=factors,
        net_buoyancy=net_buoyancy,
    )


def hard_over_bound(
    speed,
    step: float,
    fin_limit_deg: float = 15.0,
    fin_rate_deg_s: float | None = None,
    servo_tau: float | None = None,
    params=None,
    factors=None,
    net_buoyancy=0.0,
    dt: float = 0.005,
    max_time: float | None = None,
) -> float:
    """Time (s) for the vehicle, fin hard over from t = 0, to first reach the 2 % band of the new depth.

    The fin is commanded to ``sign(step)·fin_limit`` at t = 0 and held; the servo
    lag and rate limit act as in :func:`simulate_depth_change`.  No controller
    that respects the same fin limit reaches the band sooner, so no controller
    *settles* sooner: this is the ``settling_lower_bound`` of :func:`step_metrics`.
    (Hard-over from t = 0 is the fastest way down when the depth response to fin
    is monotone; with the fin's initial lift opposing the dive, the REMUS's
    non-minimum-phase start, it still is: any smaller fin dives more slowly.)

    Parameters
    ----------
    speed : float or Remus100
        Forward speed (m/s), or a vehicle (the fin and servo arguments are then ignored).
    step : float
        Depth change (m), nonzero.
    fin_limit_deg, fin_rate_deg_s, servo_tau, params, factors, net_buoyancy
        As in :class:`Remus100`.
    dt : float
        Integration step (s).
    max_time : float, optional
        Give up after this time (s); default ``60 + 50·|step|/U``.

    Returns
    -------
    float
        The time in s, linearly interpolated between steps; ``inf`` if the band is
        not reached within ``max_time``.  Where hard over would pitch the vehicle
        past 90° (it loops, from about 1.5 m/s with a 15° fin), the run holds the
        pitch at ∓90° from then on with q = 0: a vertical dive, the fastest descent
        possible, so the result stays a lower bound.

    Raises
    ------
    ParameterError
        Bad speed, fin arguments, a zero or non-finite step, or bad ``dt``.

    Examples
    --------
    >>> round(hard_over_bound(1.0, 10.0))
    23
    """
    veh = _vehicle_from(speed, fin_limit_deg, fin_rate_deg_s, servo_tau, params, factors, net_buoyancy)
    step = _finite_float(step, "step", "a depth change in m")
    if step == 0 or abs(step) > _MAX_STEP_M:
        raise ParameterError(f"step: must be nonzero and at most {_MAX_STEP_M:g} m in size, got {step:g}")
    dt = _positive(dt, "dt", "a time step in s", upper=1.0)
    t_max = 60.0 + 50.0 * abs(step) / veh.speed if max_time is None else _positive(max_time, "max_time", "a time in s")
    if t_max / dt > _MAX_SAMPLES:
        raise ParameterError(f"max_time: {t_max:g} s at dt = {dt:g} s is more than {_MAX_SAMPLES:g} steps")
    key = (veh.key, step, dt, t_max)
    if key not in _HARD_OVER_CACHE:
        if len(_HARD_OVER_CACHE) > 512:
            _HARD_OVER_CACHE.clear()
        _HARD_OVER_CACHE[key] = _hard_over(veh, step, dt, t_max)
    return _HARD_OVER_CACHE[key]


_HARD_OVER_CACHE: dict = {}


def _hard_over(veh, step, dt, t_max):
    rk4 = _make_stepper(veh._c, dt)
    servo = _servo(veh, dt)
    cmd = math.copysign(veh.fin_limit, step)
    band = SETTLING_BAND * abs(step)
    sgn = 1.0 if step > 0 else -1.0
    w = q = th = z = delta = 0.0
    n = int(math.ceil(t_max / dt))
    e_prev = sgn * (step - z)
    for k in range(n):
        d_new = servo(delta, cmd)
        w, q, z, th = rk4(w, q, z, th, 0.5 * (delta + d_new), 0.0)
        delta = d_new
        e = sgn * (step - z)  # distance still to go
        if e <= band:
            return (k + (e_prev - band) / (e_prev - e)) * dt
        if not abs(th) < MAX_PITCH:
            # hard over loops the vehicle; no descent is faster than a vertical dive, so hold θ = ∓90°
            th, q = math.copysign(MAX_PITCH, th), 0.0
        e_prev = e
    return math.inf


# --------------------------------------------------------------------------- metrics


def step_metrics(res: DepthRun) -> dict:
    """Figures of merit of a :class:`DepthRun`.

    Returns
    -------
    dict
        ``max_fin_deg`` (max |fin|), ``time_at_fin_limit_s`` (time with |fin| within
        0.1 % of the limit), ``max_fin_rate_deg_s``, ``max_pitch_deg`` (max |θ|),
        ``overshoot`` (largest excursion beyond the new depth, fraction of |step|,
        >= 0), ``settling_time`` (s; first time after which the depth stays within
        2 % of |step| of the reference; ``inf`` if it never does or the run
        diverged), ``settling_lower_bound`` (:func:`hard_over_bound` of the same
        vehicle and step), ``depth_error_at_end`` (reference − depth at the end, m),
        ``steady_state_error`` (mean of reference − depth over the last 10 % of the
        run, m), ``diverged``.  With ``step == 0`` the step-relative entries
        (overshoot, settling, bound) are ``None``.
    """
    t, z, r = res.t, res.depth, res.reference
    e = r - z
    n = len(t)
    dt = res.dt if n < 2 else float(t[1] - t[0])
    lim = res.fin_limit
    fin = np.abs(res.fin)
    out = {
        "max_fin_deg": float(np.degrees(fin.max())),
        "time_at_fin_limit_s": float(np.count_nonzero(fin >= lim * (1 - 1e-3)) * dt),
        "max_fin_rate_deg_s": float(np.degrees(np.abs(np.diff(res.fin)).max() / dt)) if n > 1 else 0.0,
        "max_pitch_deg": float(np.degrees(np.abs(res.pitch).max())),
        "depth_error_at_end": float(e[-1]),
        "steady_state_error": float(e[-max(1, n // 10) :].mean()),
        "diverged": bool(res.diverged),
    }
    if res.step == 0:
        out.update(overshoot=None, settling_time=None, settling_lower_bound=None)
        return out
    s = abs(res.step)
    sgn = math.copysign(1.0, res.step)
    out["overshoot"] = float(max(0.0, (sgn * (z - r)).max() / s))
    outside = np.nonzero(np.abs(e) > SETTLING_BAND * s)[0]
    if res.diverged or (outside.size and outside[-1] == n - 1):
        out["settling_time"] = math.inf
    else:
        out["settling_time"] = 0.0 if outside.size == 0 else float(t[outside[-1] + 1])
    veh = res.vehicle if res.vehicle is not None else Remus100(speed=res.speed)
    out["settling_lower_bound"] = hard_over_bound(veh, res.step, dt=dt)
    return out


# --------------------------------------------------------------------------- linearisation


def linearise(speed=1.0, fin_limit_deg=15.0, params=None, factors=None, actuator=False):
    """Small-signal model of the REMUS 100 about level trim (w = q = θ = 0, δs = 0), analytic.

    The Jacobian of the equations of motion at trim: the quadratic drags
    w|w|, q|q|, the m z_G terms and the net buoyancy have zero slope there, so
    ``M [ẇ, q̇]ᵀ = [Z_uw U, (Z_uq + m) U; M_uw U, M_uq U] [w, q]ᵀ + [0; −z_G W] θ
    + [Z_uuδs; M_uuδs] U² δs`` with the mass matrix M of :class:`Remus100`, and
    ``ż = w − U θ``, ``θ̇ = q``.

    Parameters
    ----------
    speed : float or Remus100
        Forward speed (m/s) or a vehicle.
    fin_limit_deg, params, factors
        As in :class:`Remus100` (the fin limit does not enter the linear model).
    actuator : bool
        If true, append the servo lag as a fifth state ``delta`` with input
        ``delta_cmd`` (no rate limit).  Default false: the input is the fin angle.

    Returns
    -------
    control.StateSpace
        States ``[w, q, z, theta]`` (``+ [delta]``), input ``delta_s`` (or
        ``delta_cmd``), outputs ``[z, theta, q, w]``.

    Notes
    -----
    Small signal means small: the cross-flow pitch damping M_qq q|q| (M_qq =
    −188 kg m²) exceeds the linear damping M_uq U q once |q| > |M_uq| U/|M_qq|
    (0.011 rad/s at 1 m/s).  Against the nonlinear simulation of a 0.01° fin step
    at 1 m/s the depth and pitch agree to 2 % of their peak over 5 s, and the
    mismatch shrinks in proportion to the step (``tests/test_remus.py``).  The
    model is open-loop unstable (the Munk moment, see the module notes), so an
    open-loop comparison only holds for a few seconds.

    Raises
    ------
    ParameterError
        Bad speed or vehicle arguments; a vehicle with net buoyancy (level flight
        at zero fin is then no trim).

    Examples
    --------
    >>> sys = linearise(1.0)
    >>> sys.nstates, sys.output_labels
    (4, ['z', 'theta', 'q', 'w'])
    """
    import control as ct

    veh = speed if isinstance(speed, Remus100) else Remus100(speed, fin_limit_deg, params=params, factors=factors)
    if veh.net_buoyancy != 0:
        raise ParameterError("net_buoyancy: level flight at zero fin is a trim only for B = W")
    i11, i12, i21, i22, zw, zq, _zww, _zqq, _mzg, zd, _wmb, mw, mq, _mww, _mqq, bg, md, U = veh._c
    Minv = np.array([[i11, i12], [i21, i22]])
    A = np.zeros((4, 4))
    A[:2] = Minv @ np.array([[zw, zq, 0.0, 0.0], [mw, mq, 0.0, -bg]])
    A[2] = [1.0, 0.0, 0.0, -U]
    A[3] = [0.0, 1.0, 0.0, 0.0]
    B = np.zeros((4, 1))
    B[:2, 0] = Minv @ np.array([zd, md])
    C = np.zeros((4, 4))
    C[0, 2] = C[1, 3] = C[2, 1] = C[3, 0] = 1.0
    states, inp = ["w", "q", "z", "theta"], "delta_s"
    if actuator:
        if veh.servo_tau == 0:
            raise ParameterError("servo_tau: actuator=True needs a servo lag > 0")
        a = 1.0 / veh.servo_tau
        A = np.block([[A, B], [np.zeros((1, 4)), np.array([[-a]])]])
        B = np.vstack([np.zeros((4, 1)), [[a]]])
        C = np.hstack([C, np.zeros((4, 1))])
        states, inp = [*states, "delta"], "delta_cmd"
    return ct.ss(A, B, C, np.zeros((4, 1)), states=states, inputs=[inp], outputs=["z", "theta", "q", "w"])


def depth_rate_per_fin(vehicle) -> float:
    """Steady depth rate per fin angle ż/δs (m/s per rad) of the linearised vehicle, pitch free.

    With the fin held at a small δs the heave velocity w and pitch θ settle where heave
    force and pitch moment balance (q = 0): ``[Z_uw U, 0; M_uw U, −z_G W] [w; θ] =
    −[Z_uuδs; M_uuδs] U² δs`` (the mass matrix drops out at steady state), and ż = w − U θ.
    Positive for Prestero's vehicle: a positive stern plane pitches the nose down and dives.
    Where the hydrostatic restoring moment z_G W outweighs what the fin's moment can hold against
    it, the fin's own lift wins and the sign turns: *control reversal*, the classic stern-plane
    limit of slow submarines.  No depth controller with integral action stabilises both a
    vehicle with a positive and one with a negative ż/δs (the closed-loop characteristic
    polynomial's constant term is the product of the controller's and the plant's DC numerators,
    and changes sign with the plant's), see :func:`control_reversed`.

    Parameters
    ----------
    vehicle : Remus100 or float
        A vehicle, or a speed (Prestero's vehicle at that speed).

    Examples
    --------
    >>> round(depth_rate_per_fin(1.0), 2)
    2.09
    """
    veh = _as_vehicle(vehicle)
    _i11, _i12, _i21, _i22, zw, zq, _zww, _zqq, _mzg, zd, _wmb, mw, _mq, _mww, _mqq, bg, md, U = veh._c
    # steady state with q = 0:  zw w + zd δ = 0,  mw w − bg θ + md δ = 0
    w = -zd / zw
    theta = (mw * w + md) / bg
    return float(w - U * theta)


def control_reversed(vehicle) -> bool:
    """Whether a positive stern plane makes the vehicle rise in steady state (:func:`depth_rate_per_fin` < 0)."""
    return depth_rate_per_fin(vehicle) < 0.0


def depth_hold_trim(vehicle, moment: float) -> tuple[float, float]:
    """Pitch and fin (rad) that hold the vehicle at constant depth under a constant pitch moment.

    The nonlinear steady state with q = 0 and ż = 0: ż = w cos θ − U sin θ = 0 gives
    w = U tan θ; the heave balance Z = 0 then fixes the fin, δs = −(Z_uw U w + Z_ww w|w|)/(Z_uuδs U²),
    and the pitch balance M = 0 leaves one equation in θ,
    ``M_uw U w + M_ww w|w| − z_G W sin θ + M_uuδs U² δs + moment = 0``, solved on (−80°, 80°)
    (the root nearest level flight).  A depth controller with integral action can only
    remove the depth error of that moment if ``|δs|`` is within the fin limit: this is the
    disturbance's counterpart of :func:`hard_over_bound`, a property of the vehicle that no
    controller changes.  The vehicle must be neutrally buoyant.

    Parameters
    ----------
    vehicle : Remus100 or float
        A vehicle, or a speed (Prestero's vehicle at that speed).
    moment : float
        Constant pitch-moment disturbance (N m), positive nose down as the fin's.

    Returns
    -------
    (float, float)
        ``(theta, delta)`` in rad; ``(nan, nan)`` when no steady pitch within ±80° balances
        the moment.

    Examples
    --------
    >>> th, d = depth_hold_trim(1.0, 0.0)
    >>> th == 0.0 and d == 0.0
    True
    """
    veh = _as_vehicle(vehicle)
    if veh.net_buoyancy != 0:
        raise ParameterError("net_buoyancy: depth_hold_trim() needs a neutrally buoyant vehicle")
    m = _finite_float(moment, "moment", "a pitch moment in N m")
    c = veh._c
    zw, zww, zd, mw, mww, bg, md, U = c[4], c[6], c[9], c[11], c[13], c[15], c[16], c[17]

    def fin(w):
        return -(zw * w + zww * w * np.abs(w)) / zd

    def residual(th):
        w = U * np.tan(th)
        return mw * w + mww * w * np.abs(w) - bg * np.sin(th) + md * fin(w) + m

    if m == 0.0:
        return 0.0, 0.0
    grid = np.linspace(-math.radians(80.0), math.radians(80.0), 1601)  # 0.1° apart, 0 on the grid
    f = residual(grid)
    change = np.flatnonzero(np.sign(f[:-1]) * np.sign(f[1:]) <= 0)
    if not change.size:
        return math.nan, math.nan
    i = change[np.argmin(np.abs(grid[change]))]
    from scipy.optimize import brentq

    th = float(brentq(residual, grid[i], grid[i + 1], xtol=1e-14)) if f[i] * f[i + 1] < 0 else float(grid[i])
    return th, float(fin(U * math.tan(th)))


# --------------------------------------------------------------------------- steady state, comparison, evidence


def _as_vehicle(speed, **kw) -> Remus100:
    return speed if isinstance(speed, Remus100) else Remus100(speed, **kw)


def steady_pitch(speed, fin_deg: float | None = None, moment: float = 0.0, **vehicle_kw) -> float:
    """Pitch (rad) of the nonlinear steady state (q = 0) with the fin held at ``fin_deg``.

    Solves Z = 0 for the heave velocity (closed form: Z_uw U w + Z_ww w|w| =
    −Z_uuδs U² δs) and then M = 0 for sin θ.  The vehicle must be neutrally
    buoyant.  This is the largest pitch a controller can *hold* with that fin
    (θ_max(U) with the fin at its limit): in a steady state q = 0 and the fin
    moment is at most the limit's.

    Parameters
    ----------
    speed : float or Remus100
        Forward speed (m/s) or a vehicle.
    fin_deg : float, optional
        Fin angle (deg); default the vehicle's fin limit.
    moment : float
        Constant pitch-moment disturbance (N m).
    **vehicle_kw
        Passed to :class:`Remus100` when ``speed`` is a number.

    Returns
    -------
    float
        θ in rad (negative for a positive, diving fin); ``nan`` when no steady
        pitch below 90° exists (fin moment and Munk moment exceed the
        hydrostatic moment z_G W: the vehicle loops).

    Examples
    --------
    >>> round(math.degrees(steady_pitch(0.5)))
    -8
    """
    veh = _as_vehicle(speed, **vehicle_kw)
    if veh.net_buoyancy != 0:
        raise ParameterError("net_buoyancy: steady_pitch() needs a neutrally buoyant vehicle")
    d = veh.fin_limit if fin_deg is None else math.radians(_finite_float(fin_deg, "fin_deg", "a fin angle in deg"))
    m = _finite_float(moment, "moment", "a pitch moment in N m")
    c = veh._c
    zw, zww, zd, mw, mww, bg, md = c[4], c[6], c[9], c[11], c[13], c[15], c[16]
    rhs = -zd * d  # zw w + zww w|w| = rhs, both coefficients < 0: unique w
    a, b = -abs(zww), zw
    w = 0.0 if rhs == 0 else math.copysign((-b - math.sqrt(b * b + 4 * a * -abs(rhs))) / (2 * a), -rhs)
    if zww == 0:
        w = rhs / zw
    s = (mw * w + mww * w * abs(w) + md * d + m) / bg
    return math.asin(s) if abs(s) <= 1 else math.nan


def depth_tf(speed=1.0, **vehicle_kw):
    """Fin-to-depth transfer function z/δs of the linearised REMUS 100 (minimal, SI units).

    Examples
    --------
    >>> depth_tf(1.0).den[0][0].size - 1
    4
    """
    import control as ct

    G = ct.ss2tf(linearise(_as_vehicle(speed, **vehicle_kw))[0, 0])
    return ct.minreal(G, tol=1e-9, verbose=False)


def small_signal_check(fin_deg: float = 0.01, speed: float = 1.0, duration: float = 5.0) -> dict:
    """The nonlinear model against its linearisation for a small fin step held from level trim.

    The actual (lagged) fin angle of the nonlinear run drives :func:`linearise`; the
    mismatch is the largest difference of depth and of pitch over ``duration``,
    relative to the linear response's peak. It shrinks in proportion to the step
    (the quadratic cross-flow drag), so a tangent that is right shows a mismatch
    that scales with ``fin_deg``.

    Returns
    -------
    dict
        ``depth_mismatch``, ``pitch_mismatch`` (fractions of the peak), ``fin_deg``,
        ``speed``, ``duration``.
    """
    import control as ct

    class _Hold:
        def reset(self, depth, pitch):
            pass

        def step(self, depth_ref, depth, pitch, pitch_rate):
            return math.radians(fin_deg)

    veh = Remus100(speed)
    run = simulate_depth_change(_Hold(), vehicle=veh, step=0.0, duration=duration)
    out = np.asarray(ct.forced_response(linearise(veh), T=run.t, U=run.fin).outputs)
    dz = run.depth - run.initial_depth
    return {
        "depth_mismatch": float(np.abs(dz - out[0]).max() / np.abs(out[0]).max()),
        "pitch_mismatch": float(np.abs(run.pitch - out[1]).max() / np.abs(out[1]).max()),
        "fin_deg": fin_deg,
        "speed": speed,
        "duration": duration,
    }
