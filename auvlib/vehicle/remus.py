"""Nonlinear depth-plane model of the REMUS 100 AUV (heave, pitch, depth, pitch angle).

The paper designs on a three-state linear model whose coefficients it takes from its
reference [3] (Table 1, eq. 7/9).  This module gives the study an independent plant:
the REMUS 100 of Prestero :cite:p:`prestero_2001` (the vehicle Fossen's handbook
:cite:p:`fossen_2011` also describes), with the coefficients of ``data/remus100.json``,
at a constant forward speed U held by the propeller.  Simulation, linearisation and
steady states live in :mod:`auvlib.vehicle.depth_run` and
:mod:`auvlib.vehicle.remus_linear`.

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
the simulator (see :func:`~auvlib.vehicle.remus_linear.linearise`).

The same Munk moment makes the fin far more effective in steady state than
the paper's Table 1 suggests: with a 15° fin the REMUS holds about 34° of
pitch at 1 m/s (:func:`~auvlib.vehicle.remus_linear.steady_pitch`), and from about
1.5 m/s no steady pitch below 90° exists (a held hard-over fin loops the vehicle).
The hard-over bound of a 10 m change at 1 m/s
(:func:`~auvlib.vehicle.depth_run.hard_over_bound`) is therefore about 23 s, not the
≈ 80 s that Table 1's printed M_δs (9° of pitch) implies; see
:func:`~auvlib.study.remus_paper.mdelta_evidence`.

Examples
--------
>>> import math
>>> from auvlib.vehicle import Remus100
>>> veh = Remus100(speed=1.0)
>>> w_dot, q_dot, z_dot, theta_dot = veh.derivatives(
...     0.0, 0.0, 0.0, 0.0, math.radians(5.0)
... )
>>> bool(q_dot < 0)  # a positive stern plane pitches the nose down
True
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, replace
from functools import cache, partial

import numpy as np

from ..base.errors import ParameterError
from ..base.params import DATA_DIR
from ..base.validate import _finite_float, _show, check_speed
from ..control.step import SETTLING_BAND as _STEP_BAND

__all__ = [
    "FACTOR_KEYS",
    "Remus100",
    "RemusParams",
    "remus_data",
    "remus_params",
]

#: Keys of the multiplicative uncertainty factors accepted by :class:`Remus100`.
#: ``Mdelta`` scales the fin moment M_uuδs, ``Mqdot`` the added inertia M_q̇,
#: ``Mtheta`` the hydrostatic moment z_G W (the three parameters of the paper's
#: Section 6 box, :data:`auvlib.uncertain.uncertainty.PARAMETER_NAMES`); ``Mq`` scales the
#: linear pitch damping M_uq.
FACTOR_KEYS = ("Mdelta", "Mqdot", "Mtheta", "Mq")

#: Band around the new depth for settling and for the hard-over bound (fraction of the step):
#: the band of every step response (:data:`auvlib.control.step.SETTLING_BAND`).
SETTLING_BAND = _STEP_BAND

#: Largest |θ| (rad) before a run is declared diverged: beyond 90° the depth-plane model
#: (pitch as an Euler angle, attached cross-flow) no longer describes the vehicle.
MAX_PITCH = 0.5 * math.pi

_MAX_STEP_M = 1.0e4
_MAX_DURATION = 1.0e5
_MAX_SAMPLES = 2.0e7


# --------------------------------------------------------------------------- data


@cache
def remus_data() -> dict:
    """Contents of ``data/remus100.json`` (cached).

    Returns
    -------
    dict
        ``"coefficients"`` (each with symbol, value, unit, source and description),
        ``"actuator"`` (default fin limit, fin rate and servo lag) and ``"noise"`` (the
        sensor-noise seed).

    Examples
    --------
    >>> from auvlib.vehicle import remus_data
    >>> fin = remus_data()["coefficients"]["Muuds"]
    >>> fin["value"], fin["unit"]
    (-6.15, 'kg/rad')
    """
    with open(DATA_DIR / "remus100.json", encoding="utf-8") as f:
        return json.load(f)


@dataclass(frozen=True)
class RemusParams:
    """REMUS 100 depth-plane coefficients (SI units, see ``data/remus100.json``).

    Fields are named as the keys of ``data/remus100.json`` (``Zuw`` is Z_uw,
    ``Muuds`` is M_uuδs, ...): mass ``m`` (kg), weight ``W`` and measured buoyancy
    ``B_measured`` (N), ``zG`` (m), ``Iyy`` (kg m²), the added masses, the linear,
    quadratic and fin coefficients of Prestero's equations (module docstring), the
    Munk moment ``Muwa`` and ``g`` (m/s²).  ``B_measured`` is only used with
    ``net_buoyancy="measured"``.  Made by :func:`remus_params`.

    Attributes
    ----------
    Mtheta : float
        Hydrostatic pitch stiffness −z_G W (N m/rad), the paper's M_θ.
    pitch_inertia : float
        I_yy − M_q̇ (kg m²), the paper's effective pitch inertia.

    Examples
    --------
    >>> from auvlib.vehicle import remus_params
    >>> p = remus_params()
    >>> p.Mtheta, p.pitch_inertia
    (-5.86, 8.33)
    >>> p.scaled(Muuds=0.5).Muuds  # half Prestero's fin moment
    -3.075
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
        """Copy with some coefficients multiplied by factors, e.g. ``scaled(Muuds=1.2)``.

        Parameters
        ----------
        **factors : float
            Field name → multiplicative factor.

        Returns
        -------
        RemusParams
        """
        return replace(self, **{k: getattr(self, k) * v for k, v in factors.items()})


@cache
def remus_params() -> RemusParams:
    """Prestero's REMUS 100 coefficients from ``data/remus100.json`` (cached).

    Returns
    -------
    RemusParams
        SI units; e.g. ``Muuds`` is M_uuδs in N m per rad at 1 m/s (kg/rad).

    Examples
    --------
    >>> from auvlib.vehicle import remus_params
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

    Attributes
    ----------
    fin_limit, fin_rate : float
        Fin angle limit (rad) and rate limit (rad/s, ``inf`` for none).
    effective : RemusParams
        Coefficients with the uncertainty factors applied.
    key : tuple
        Hashable description of the vehicle (for caches).

    Raises
    ------
    ParameterError
        (a ``ValueError``) for a bad speed, fin limit, rate, lag, factor or coefficient.

    Examples
    --------
    >>> from auvlib.vehicle import Remus100
    >>> veh = Remus100(speed=1.0)
    >>> round(veh.fin_limit, 4)
    0.2618
    >>> veh.fin_rate_deg_s, veh.servo_tau  # the servo of data/remus100.json
    (20.0, 0.1)
    >>> Remus100(1.0, factors={"Mdelta": 1.2}).effective.Muuds
    -7.38
    >>> Remus100(speed=0.0)
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: speed: must be a positive forward speed in m/s, got
    0.0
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
        """(ẇ, q̇, ż, θ̇) of the vehicle: the depth-plane equations of motion of the module notes.

        The one right-hand side of the model (``_rhs``),
        the one the RK4 step of :func:`auvlib.vehicle.depth_run.simulate_depth_change`
        and of :func:`auvlib.vehicle.fleet.simulate_fleet` evaluates: the heave and pitch
        rows of the paper's eq. (4) in the depth plane, whose linear reduction without heave
        is the paper's eq. (5)–(6).

        Parameters
        ----------
        w, q, z, theta : float
            Heave velocity (m/s), pitch rate (rad/s), depth (m, unused: nothing depends
            on it) and pitch angle (rad).
        delta : float
            Stern-plane angle δs (rad).
        moment : float
            Pitch-moment disturbance M_d (N m).

        Returns
        -------
        tuple of float
            ``(ẇ, q̇, ż, θ̇)`` in m/s², rad/s², m/s, rad/s.

        Examples
        --------
        >>> veh = Remus100(speed=1.0)
        >>> veh.derivatives(0.0, 0.0, 20.0, 0.0, 0.0)
        (0.0, 0.0, 0.0, 0.0)
        >>> wd, qd, zd, thd = veh.derivatives(0.0, 0.0, 20.0, 0.0, 0.1)
        >>> qd < 0  # a positive stern plane pitches the nose down
        True
        """
        from .fleet_kernel import _rhs  # numba: loaded with the first evaluation, not with the model

        return _rhs(np.array(self._c), float(w), float(q), float(theta), float(delta), float(moment))


def _make_stepper(c, dt):
    """One RK4 step of (w, q, z, θ) over ``dt`` with the fin and disturbance held: ``step(w, q, z, th, d, md)``.

    The compiled step of the fleet kernels (:func:`auvlib.vehicle.fleet_kernel._rk4`), bound
    to the coefficients ``c`` (:meth:`Remus100._coefficients`) and ``dt``: the one-by-one and
    the batched runs take the same step, bit for bit.  Called from Python once a step, it is
    also faster than the step written out in Python floats that it replaced (measured on
    60 000 steps: about 1 µs a step against 4 µs).
    """
    from .fleet_kernel import _rk4

    return partial(_rk4, np.array(c, dtype=float), float(dt))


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


# --------------------------------------------------------------------------- hard-over bound


_HARD_OVER_CACHE: dict = {}


# --------------------------------------------------------------------------- metrics


# --------------------------------------------------------------------------- linearisation


# --------------------------------------------------------------------------- steady state, comparison, evidence
