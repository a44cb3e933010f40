"""Run-time controllers of the autopilots: discretisation, anti-windup, reference filter, loops.

Everything an autopilot of :func:`auvlib.vehicle.autopilot.make_autopilot` runs, sample by
sample, in plain numpy: :func:`~auvlib.vehicle.discrete.discretise` (Tustin or ZOH) and :class:`DiscreteController`
(with conditional-integration or observer anti-windup), the study's depth reference filter
:class:`ReferenceTrajectory`, and the three autopilots behind the common interface
:class:`Autopilot`: :class:`DepthErrorAutopilot` (the paper's loop, u = K (r − z)),
:class:`CascadeAutopilot` (the study's H∞ cascade) and :class:`PIDAutopilot` (the classical
cascade, gains :class:`PIDGains`).

Examples
--------
>>> from auvlib.vehicle import Autopilot, make_autopilot
>>> ap = make_autopilot("study", speed=1.0, dt=0.005)
>>> isinstance(ap, Autopilot), type(ap).__name__
(True, 'CascadeAutopilot')
>>> ap.reset(depth=20.0, pitch=0.0)
>>> delta = ap.step(30.0, 20.0, 0.0, 0.0)  # 10 m above the new depth: dive
>>> bool(0.0 < delta <= ap.fin_limit)
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .discrete import (
    _FIN_15,
    DiscreteController,
)


def _clip(x: float, lim: float) -> float:
    return lim if x > lim else (-lim if x < -lim else x)


class ReferenceTrajectory:
    """Depth reference filter of the study autopilot: first order near the target, no lag far from it.

    Each sample, r_f is first brought to within ``offset`` of the reference r (so a large
    step is not slowed down: the pitch limit already shapes it and the anti-windup keeps the
    integral action out of it), then moved by the exact ZOH step of 1/(τ s + 1).  Within
    ``offset`` of the target this is the plain first-order prefilter, whose lag cancels
    the overshoot the integral action of a type-2 depth loop (plant and controller each with
    an integrator) otherwise gives on a small step (∫e dt = 0 for the unfiltered loop).
    Calling it with the reference r returns (r_f, ṙ_f).

    Parameters
    ----------
    tau : float
        Time constant (s) of the first-order filter; 0 or less: no filter (r_f = r).
    offset : float
        Largest distance (m) between r_f and r.
    dt : float
        Sample time (s).

    Examples
    --------
    >>> from auvlib.vehicle import ReferenceTrajectory
    >>> traj = ReferenceTrajectory(6.0, 2.0, 0.005)
    >>> traj.reset(20.0)
    >>> rf, rate = traj(30.0)  # a 10 m step: at once to 2 m from the target, then the lag
    >>> rf
    28.0
    """

    def __init__(self, tau: float, offset: float, dt: float):
        self.tau, self.offset, self.dt = float(tau), float(offset), float(dt)
        self.a = 1.0 if self.tau <= 0 else -math.expm1(-dt / self.tau)
        self.r = 0.0

    def reset(self, r0: float):
        """Start the filter at ``r0`` (m), e.g. the depth at the start of a run."""
        self.r = float(r0)

    def __call__(self, r: float) -> tuple[float, float]:
        """One sample of the filter.

        Parameters
        ----------
        r : float
            Reference (m).

        Returns
        -------
        (float, float)
            Filtered reference r_f (m) and its rate over the sample (m/s).
        """
        if self.tau <= 0:
            self.r = float(r)
            return self.r, 0.0
        r0 = self.r
        self.r = r - _clip(r - self.r, self.offset)
        self.r += self.a * (r - self.r)
        return self.r, (self.r - r0) / self.dt


class Autopilot:
    """Interface of every autopilot (see :mod:`auvlib.vehicle.autopilot`).

    :func:`~auvlib.vehicle.depth_run.simulate_depth_change` calls :meth:`reset` once and
    :meth:`step` every ``dt``.  Signs: depth positive down, pitch positive nose up, a
    positive fin pitches the nose down.

    Attributes
    ----------
    kind : str
        Name of the autopilot for tables (``"paper"``, ``"study"``, ``"pid"`` …).
    dt : float
        Call interval = sample time (s).
    fin_limit : float
        The autopilot's own clip of the fin command (rad).

    Examples
    --------
    >>> from auvlib.vehicle import Autopilot, make_autopilot
    >>> ap = make_autopilot("paper")
    >>> isinstance(ap, Autopilot), ap.describe()["kind"]
    (True, 'paper')
    """

    kind = "autopilot"
    dt: float
    fin_limit: float

    def reset(self, depth: float = 20.0, pitch: float = 0.0) -> None:  # pragma: no cover - interface
        """Start a run trimmed at ``depth`` (m) and ``pitch`` (rad): controller states to the trim.

        Parameters
        ----------
        depth, pitch : float
            The first measurements of the run.
        """
        raise NotImplementedError

    def step(self, depth_ref: float, depth: float, pitch: float, pitch_rate: float) -> float:  # pragma: no cover
        """One sample: the stern-plane command for the measurements.

        Parameters
        ----------
        depth_ref : float
            Depth reference (m).
        depth, pitch, pitch_rate : float
            Measured depth (m), pitch (rad) and pitch rate (rad/s).

        Returns
        -------
        float
            Fin command (rad), within the autopilot's own limits.
        """
        raise NotImplementedError

    def describe(self) -> dict:
        """Facts about the autopilot for tables (kind, sample time, method...).

        Returns
        -------
        dict
            At least ``kind``, ``dt_s`` (s) and ``fin_limit_deg`` (deg).
        """
        return {"kind": self.kind, "dt_s": self.dt, "fin_limit_deg": math.degrees(self.fin_limit)}


class DepthErrorAutopilot(Autopilot):
    """A single-input controller u = K (r − z) of the depth error, with a fin clip (the paper's loop).

    Parameters
    ----------
    K : control.StateSpace or (A, B, C, D)
        Continuous controller, the study's convention u = K e, e = r − z.
    dt, method : float, str
        Sample time and discretisation (see :func:`~auvlib.vehicle.discrete.discretise`).
    fin_limit : float
        Clip of the command (rad).
    anti_windup : None, "conditional" or "observer"
        See :class:`DiscreteController`; ``None`` (the paper's controller "as it is").
    kind : str, optional
        Name for tables (default ``"depth-error"``).

    Raises
    ------
    ParameterError
        For an unknown ``method`` or ``anti_windup``.

    Examples
    --------
    The paper's controller asks for hundreds of radians per metre: one metre of error
    saturates the fin at once.

    >>> from auvlib.vehicle import DepthErrorAutopilot, paper_controller
    >>> ap = DepthErrorAutopilot(paper_controller(), dt=0.005, method="tustin")
    >>> ap.reset()
    >>> ap.step(21.0, 20.0, 0.0, 0.0) == ap.fin_limit
    True
    """

    kind = "depth-error"

    def __init__(self, K, dt=0.005, method="zoh", fin_limit=_FIN_15, anti_windup=None, kind=None):
        A, B, C, D = (K.A, K.B, K.C, K.D) if hasattr(K, "A") else K
        self.ctrl = DiscreteController(A, B, C, D, dt, method, anti_windup=anti_windup)
        self.dt, self.method, self.fin_limit = float(dt), method, float(fin_limit)
        if kind:
            self.kind = kind

    def reset(self, depth=20.0, pitch=0.0):
        """Zero the controller state (see :meth:`Autopilot.reset`)."""
        self.ctrl.reset()

    def step(self, depth_ref, depth, pitch, pitch_rate):
        """Fin command K (r − z), clipped at the fin limit (rad); see :meth:`Autopilot.step`."""
        u = self.ctrl.output(depth_ref - depth)
        us = _clip(u, self.fin_limit)
        self.ctrl.update(us)
        return us

    def describe(self):
        """:meth:`Autopilot.describe` with ``method``, ``controller_order`` and ``anti_windup``."""
        d = super().describe()
        d.update(method=self.method, controller_order=self.ctrl.n, anti_windup=self.ctrl.anti_windup or "none")
        return d


class CascadeAutopilot(Autopilot):
    """Depth controller → pitch reference (clipped) → pitch controller + rate damper → fin (clipped).

    Both controllers are :class:`DiscreteController` objects with anti-windup; the outer
    one is told the clipped pitch reference (minus any feedforward), the inner one the fin
    command after the autopilot's own fin clip and rate limit minus the rate damper's share
    (so its states match what the servo can do).  The reference goes through ``trajectory``
    (:class:`ReferenceTrajectory`); the depth loop's slow modes are held while the filtered
    error exceeds ``integral_zone`` (m).  Built from a
    :class:`~auvlib.vehicle.hinf_autopilot.StudyDesign` by
    :func:`~auvlib.vehicle.autopilot.make_autopilot` (``"study"``, ``"robust"``).

    Parameters
    ----------
    outer, inner : DiscreteController
        Depth controller (r_f − z → θ_ref) and pitch controller (θ_ref − θ → u).
    pitch_limit, fin_limit : float
        Clips of θ_ref and of the fin command (rad).
    fin_rate : float, optional
        Rate limit of the fin command (rad/s); ``None`` for none.
    trajectory : ReferenceTrajectory, optional
        Depth reference filter; ``None``: the raw reference.
    descent_gain : float, optional
        ż/θ_ref at DC (m/s per rad) for the pitch feedforward θ_ff = ṙ_f/descent_gain;
        ``None``: no feedforward.
    dt : float
        Sample time (s).
    kq : float
        Rate-damper gain (rad of fin per rad/s of pitch rate).
    info : dict, optional
        Facts added to :meth:`describe`.
    pitch_rate_limit : float, optional
        Rate limit of θ_ref (rad/s).
    integral_zone : float, optional
        Depth error (m) beyond which the depth loop's integral action is held while the
        vehicle closes on the target.
    speed : float
        Forward speed (m/s) of the kinematic closing rate.
    zone_closing_speed : float
        Closing rate (m/s) above which the zone holds.
    zone_rate_window : float, optional
        Window (s) of the measured closing rate that a long hold must also show.
    zone_rate_fraction : float
        Share of ``zone_closing_speed`` that the measured rate must exceed.

    Examples
    --------
    >>> from auvlib.vehicle import make_autopilot
    >>> ap = make_autopilot("study")
    >>> ap.kind, type(ap.inner).__name__
    ('study', 'DiscreteController')
    >>> ap.reset(depth=20.0, pitch=0.0)
    >>> bool(abs(ap.step(30.0, 20.0, 0.0, 0.0)) <= ap.fin_limit)
    True
    """

    kind = "study"

    def __init__(
        self,
        outer,
        inner,
        pitch_limit,
        fin_limit,
        fin_rate=None,
        trajectory=None,
        descent_gain=None,
        dt=0.005,
        kq=0.0,
        info=None,
        pitch_rate_limit=None,
        integral_zone=None,
        speed=1.0,
        zone_closing_speed=0.0,
        zone_rate_window=None,
        zone_rate_fraction=1.0,
    ):
        self.outer, self.inner, self.kq = outer, inner, float(kq)
        self.speed, self.zone_closing_speed = float(speed), float(zone_closing_speed)
        # measured closing: the depth change over the last zone_rate_window s (None: pitch only)
        self.zone_rate_samples = None if zone_rate_window is None else max(1, round(float(zone_rate_window) / dt))
        self.zone_rate_time = None if zone_rate_window is None else self.zone_rate_samples * float(dt)
        self.zone_rate_speed = float(zone_rate_fraction) * self.zone_closing_speed
        self.integral_zone = None if integral_zone is None else float(integral_zone)
        self.pitch_rate_limit = None if pitch_rate_limit is None else float(pitch_rate_limit)
        self._th_ref = 0.0
        self.pitch_limit, self.fin_limit = float(pitch_limit), float(fin_limit)
        self.fin_rate = None if fin_rate is None else float(fin_rate)
        self.dt = float(dt)
        self.trajectory = trajectory
        # pitch feedforward θ_ff = v_f / (ż/θ_ref at DC); None: no feedforward
        self.ff = 0.0 if not descent_gain else 1.0 / float(descent_gain)
        self.info = dict(info or {})
        self._u = 0.0

    def reset(self, depth=20.0, pitch=0.0):
        """Zero both controllers and start the reference filter at ``depth`` (see :meth:`Autopilot.reset`)."""
        self.outer.reset()
        self.inner.reset()
        if self.trajectory is not None:
            self.trajectory.reset(depth)
        self._u = 0.0
        self._th_ref = 0.0
        if self.zone_rate_samples is not None:
            self._depths = [float(depth)] * self.zone_rate_samples  # the last window of measured depths
            self._k_depth = 0
        self._depth_rate = 0.0
        self._held_for = 0  # samples the zone has held the integral action without a break

    def step(self, depth_ref, depth, pitch, pitch_rate):
        """Fin command of the cascade (rad), clipped and rate limited; see :meth:`Autopilot.step`."""
        if self.zone_rate_samples is not None:
            old = self._depths[self._k_depth]
            self._depths[self._k_depth] = depth
            self._k_depth = self._k_depth + 1 if self._k_depth + 1 < self.zone_rate_samples else 0
            self._depth_rate = (depth - old) / self.zone_rate_time
        if self.trajectory is not None:
            r, v = self.trajectory(depth_ref)
        else:
            r, v = depth_ref, 0.0
        th_ff = self.ff * v
        th_fb = self.outer.output(r - depth)
        th_ref = _clip(th_ff + th_fb, self.pitch_limit)
        if self.pitch_rate_limit is not None:
            dth = self.pitch_rate_limit * self.dt
            th_ref = min(max(th_ref, self._th_ref - dth), self._th_ref + dth)
        self._th_ref = th_ref
        self.outer.update(th_ref - th_ff, self._in_manoeuvre(r - depth, pitch))
        damp = self.kq * pitch_rate
        u = self.inner.output(th_ref - pitch) + damp
        us = _clip(u, self.fin_limit)
        if self.fin_rate is not None:
            du = self.fin_rate * self.dt
            us = min(max(us, self._u - du), self._u + du)
        self.inner.update(us - damp)
        self._u = us
        return us

    def _in_manoeuvre(self, e: float, pitch: float) -> bool:
        """Integrator zone: hold the depth loop's integral action while ``|e|`` exceeds the zone *and* the
        vehicle is closing on the target (kinematic depth rate −U sin θ towards it above ``zone_speed``).

        A standing error outside the zone (a disturbance the proportional part cannot remove) is
        therefore still integrated away: only the manoeuvre itself is kept out of the integrator.
        With ``zone_rate_window``, a hold that has lasted longer than that window goes on only
        while the measured depth closes too (its change over the window faster than
        ``zone_rate_fraction`` × ``zone_speed``): a vehicle trimmed nose down against a moment
        shows a kinematic rate −U sin θ that its heave velocity cancels, and would otherwise hold
        the integral action, and its depth error, for ever.  The first window of a hold is the
        kinematic test's alone (the depth answers the fin first the wrong way, and late).
        """
        if self.integral_zone is None or abs(e) <= self.integral_zone:
            self._held_for = 0
            return False
        closing = -math.copysign(1.0, e) * self.speed * math.sin(pitch)
        if closing <= self.zone_closing_speed:
            self._held_for = 0
            return False
        self._held_for += 1
        if self.zone_rate_samples is None or self._held_for <= self.zone_rate_samples:
            return True
        return math.copysign(1.0, e) * self._depth_rate > self.zone_rate_speed

    def describe(self):
        """:meth:`Autopilot.describe` with the method, pitch limit, controller orders, filter and ``info``."""
        d = super().describe()
        d.update(
            method=self.inner.method,
            pitch_limit_deg=math.degrees(self.pitch_limit),
            inner_order=self.inner.n,
            outer_order=self.outer.n,
            trajectory_tau_s=None if self.trajectory is None else self.trajectory.tau,
            trajectory_offset_m=None if self.trajectory is None else self.trajectory.offset,
            **self.info,
        )
        return d


@dataclass
class PIDGains:
    """Gains of the cascade PID autopilot at one speed (see :func:`~auvlib.vehicle.pid_design.pid_gains`).

    Inner: δ = kp (θ − θ_ref) + kd q + ki ∫(θ − θ_ref); outer: θ_ref = −sat(kz e + kzi ∫e).

    Parameters
    ----------
    speed : float
        Speed (m/s) the gains are scheduled for.
    kp, ki, kd : float
        Pitch-loop gains (rad of fin per rad, per rad s, per rad/s).
    kz, kzi : float
        Depth-loop gains (rad of pitch per m, per m s).
    pitch_limit : float
        Clip of θ_ref (rad).
    tracking_time : float
        Back-calculation time constant T_t of the pitch integrator (s).
    notes : dict
        How the gains were found (tuning speed, schedule, first guess, pole miss).

    Examples
    --------
    >>> from auvlib.vehicle import pid_gains
    >>> g = pid_gains(1.0)
    >>> g.speed, g.kz
    (1.0, 0.3)
    """

    speed: float
    kp: float
    ki: float
    kd: float
    kz: float
    kzi: float
    pitch_limit: float
    tracking_time: float
    notes: dict = field(default_factory=dict)


class PIDAutopilot(Autopilot):
    """The classical cascade depth autopilot (PID pitch loop under a PI depth loop).

    Integrators by the trapezoidal rule.  Anti-windup: back-calculation on the pitch
    integrator (corrected by (applied − unclipped fin)/(ki · T_t) per second, so it tracks
    the fin actually available); conditional integration (clamping) on the depth
    integrator, which is held while the pitch reference is at its limit and the error
    pushes it further: during a long dive the proportional term alone is far beyond the
    pitch limit, and back-calculation would then drive that integrator to the opposite
    sign and leave a slow tail once the limit is left.

    Parameters
    ----------
    gains : PIDGains
        From :func:`~auvlib.vehicle.pid_design.pid_gains`.
    dt : float
        Sample time (s).
    fin_limit : float
        Clip of the fin command (rad).
    fin_rate : float, optional
        Rate limit of the fin command (rad/s); ``None`` for none.

    Examples
    --------
    >>> from auvlib.vehicle import PIDAutopilot, pid_gains
    >>> ap = PIDAutopilot(pid_gains(1.0))
    >>> ap.reset(20.0)
    >>> ap.step(
    ...     30.0, 20.0, 0.0, 0.0
    ... ) == ap.fin_limit  # 10 m to go, no rate limit: hard over
    True
    """

    kind = "pid"

    def __init__(self, gains: PIDGains, dt=0.005, fin_limit=_FIN_15, fin_rate=None):
        self.g, self.dt, self.fin_limit = gains, float(dt), float(fin_limit)
        self.fin_rate = None if fin_rate is None else float(fin_rate)
        self.reset()

    def reset(self, depth=20.0, pitch=0.0):
        """Zero both integrators (see :meth:`Autopilot.reset`)."""
        self.iz = 0.0  # ∫ e dt (m s)
        self.ith = 0.0  # ∫ (θ − θ_ref) dt (rad s)
        self._ez = self._eth = None
        self._u = 0.0

    def step(self, depth_ref, depth, pitch, pitch_rate):
        """Fin command of the PID cascade (rad), clipped and rate limited; see :meth:`Autopilot.step`."""
        g, dt = self.g, self.dt
        e = depth_ref - depth
        v = g.kz * e + g.kzi * self.iz
        vs = _clip(v, g.pitch_limit)
        th_ref = -vs
        eth = pitch - th_ref
        u = g.kp * eth + g.kd * pitch_rate + g.ki * self.ith
        us = _clip(u, self.fin_limit)
        if self.fin_rate is not None:
            du = self.fin_rate * dt
            us = min(max(us, self._u - du), self._u + du)
        # trapezoidal integrators with back-calculation
        ez0 = e if self._ez is None else self._ez
        et0 = eth if self._eth is None else self._eth
        if g.kzi and not (vs != v and (v - vs) * e > 0):  # conditional integration (clamping)
            self.iz += 0.5 * dt * (e + ez0)
        if g.ki:
            self.ith += 0.5 * dt * (eth + et0) + dt * (us - u) / (g.ki * g.tracking_time)
        self._ez, self._eth, self._u = e, eth, us
        return us

    def describe(self):
        """:meth:`Autopilot.describe` with the gains and the pitch limit."""
        d = super().describe()
        g = self.g
        d.update(method="trapezoidal integrators", kp=g.kp, ki=g.ki, kd=g.kd, kz=g.kz, kzi=g.kzi)
        d["pitch_limit_deg"] = math.degrees(g.pitch_limit)
        return d
