"""Depth autopilots for the nonlinear REMUS 100 model (:mod:`auvlib.vehicle.remus`), run step by step.

One interface for every controller::

    ap = make_autopilot("study", speed=1.0, dt=0.005, fin_limit_deg=15.0)
    ap.reset(depth=20.0, pitch=0.0)                        # trimmed at this depth
    delta = ap.step(depth_ref, depth, pitch, pitch_rate)   # stern-plane command (rad)

Sign conventions as in :mod:`auvlib.base.model`: depth positive down, pitch positive nose up, a
positive stern-plane angle pitches the nose down and dives.  Everything an autopilot needs
at run time (discretised matrices, its own fin clip, anti-windup, reference trajectory, pitch limit)
lives in the object: no global state, plain numpy, one call per sample.

The three autopilots
--------------------
``"paper"``
    The paper's H∞ controller (eq. 18 weights, designed on eq. 9 × eq. 11 at 1 m/s), a
    single-input controller of the depth error, run as it is: its output is clipped at the
    fin limit and nothing else (no anti-windup, no pitch feedback, no scheduling).  On the
    REMUS it never reaches the new depth (:func:`depth_error_loop_check`): it asks for about
    600 rad of fin per metre of error, so the 15° fin is saturated from the first
    millimetre and the saturated loop's effective gain is tiny; it has no integral action
    (a zero at −1e-4 rad/s cancels the regularised integrator of its design plant, so below
    1 rad/s it is a differentiator, K ≈ 2.3 s); and at 2.5 m/s, where fin lift and Munk
    moment have grown with U², even its small-signal loop is unstable.
``"pid"``
    A classical cascade: a PID pitch loop (proportional and integral on the pitch error,
    derivative from the measured pitch rate) under a PI depth loop that commands the pitch,
    clipped at the pitch limit.  Tuned by successive loop closure (see :func:`pid_gains` and
    ``data/autopilot.json``), gains scheduled with 1/U² (fin lift) and 1/U (kinematics).
    Anti-windup: back-calculation on the pitch integrator, conditional integration on the
    depth integrator (see :class:`PIDAutopilot`).
``"study"``
    The study's H∞ autopilot (:func:`study_design`): a pitch-rate damper under a cascade of
    two SISO mixed-sensitivity H∞ loops synthesised with :func:`auvlib.control.synthesis.hinf_design`
    on the REMUS linearisation at the vehicle's speed, a pitch-limited outer loop and a
    reference filter (:class:`ReferenceTrajectory`).  Anti-windup: conditional integration
    generalised to state space (:class:`DiscreteController`, ``"conditional"``): the slow
    modes of each controller (its integral action) are held while its output is limited;
    the inner loop's limit is the fin travel and rate, the outer loop's the pitch limit.
    The observer form ("the controller sees the saturated output") is implemented too, but
    when the proportional part alone is far beyond the limit, as in a 10 m dive, it drives
    the slow states to the opposite sign, and the dive ends in a slow tail.

Discretisation
--------------
State-space controllers are discretised at the call interval ``dt`` by Tustin (bilinear)
or zero-order hold (``method``).  Tustin for both: the study's controllers have their
fastest poles at 10–30 rad/s (|p| dt ≤ 0.15 at 200 Hz, both methods within 0.3 % below
1 rad/s); the paper's has a pole at −876 rad/s, where ZOH at 200 Hz misses its
low-frequency response by 50–75 % and Tustin keeps it to 1e-5 (with that pole mapped to
z = −0.37).  :func:`required_sample_time` gives the sample time a controller needs and
:func:`sample_time_table` measures both methods against the continuous controller.

Tables for the chapter
----------------------
:func:`compare_autopilots`, :func:`disturbance_table`, :func:`noise_table`,
:func:`sample_time_table`, :func:`robust_stability_table`, :func:`robust_nonlinear_table`
(pandas DataFrames, headers with units, no index).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np
import pandas as pd
import scipy.linalg as la

from ..base.errors import ParameterError
from ..base.params import DATA_DIR

#: Kinds accepted by :func:`make_autopilot` besides a Design or a controller file.
KINDS = ("paper", "study", "robust", "pid")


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


# --------------------------------------------------------------------------- discretisation


def discretise(A, B, C, D, dt: float, method: str = "tustin"):
    """Discrete matrices (Ad, Bd, Cd, Dd) of a continuous controller at sample time ``dt``.

    ``method`` is ``"tustin"`` (bilinear, s = 2/dt (z−1)/(z+1)) or ``"zoh"`` (exact for a
    piecewise-constant input).
    """
    A, B, C, D = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C, D))
    n, m = A.shape[0], B.shape[1]
    if n == 0:
        return A, B, C, D
    if method == "zoh":
        M = np.zeros((n + m, n + m))
        M[:n, :n], M[:n, n:] = A, B
        E = la.expm(M * dt)
        return E[:n, :n], E[:n, n:], C, D
    if method == "tustin":
        a = dt / 2.0
        Minv = np.linalg.inv(np.eye(n) - a * A)
        Ad = Minv @ (np.eye(n) + a * A)
        Bd = Minv @ B * dt  # scaled so that Cd, Dd below give the exact bilinear map
        Cd = C @ Minv
        Dd = D + C @ Minv @ B * a
        return Ad, Bd, Cd, Dd
    raise ParameterError(f"method: expected 'tustin' or 'zoh', got {method!r}")


def discrete_frequency_response(Ad, Bd, Cd, Dd, dt: float, omega) -> np.ndarray:
    """Response Kd(e^{jωdt}) of a discretised SISO (first input) controller at the frequencies ω (rad/s)."""
    omega = np.atleast_1d(np.asarray(omega, float))
    n = Ad.shape[0]
    out = np.empty(omega.size, complex)
    for k, w in enumerate(omega):
        zk = np.exp(1j * w * dt)
        out[k] = (Cd @ np.linalg.solve(zk * np.eye(n) - Ad, Bd[:, :1]))[0, 0] + Dd[0, 0] if n else Dd[0, 0]
    return out


def continuous_frequency_response(A, B, C, D, omega) -> np.ndarray:
    """Response K(jω) of a continuous SISO (first input) controller."""
    A, B, C, D = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C, D))
    omega = np.atleast_1d(np.asarray(omega, float))
    n = A.shape[0]
    return np.array(
        [(C @ np.linalg.solve(1j * w * np.eye(n) - A, B[:, :1]))[0, 0] + D[0, 0] if n else D[0, 0] for w in omega]
    )


def required_sample_time(A, pole_factor: float = 0.2) -> float:
    """Largest sample time (s) at which a controller with state matrix A is run faithfully.

    Rule: ``dt ≤ pole_factor / |p|max`` with ``|p|max`` the fastest controller pole.  At
    ``|p| dt = 0.2`` Tustin's frequency warping of that pole is 0.3 % and ZOH's pole is
    e^{−0.2}, both close to the continuous behaviour; above ``|p| dt = 2`` a Tustin pole
    lands on the negative real axis (a sign-alternating mode the continuous controller does
    not have).  Returns ``inf`` for a static controller.
    """
    A = np.atleast_2d(np.asarray(A, float))
    if A.size == 0:
        return math.inf
    fastest = float(np.max(np.abs(np.linalg.eigvals(A))))
    return math.inf if fastest == 0.0 else pole_factor / fastest


# --------------------------------------------------------------------------- run-time blocks


class DiscreteController:
    """A discretised LTI controller u = K y (one output), with optional anti-windup.

    Parameters
    ----------
    A, B, C, D : array_like
        Continuous-time realisation (``B`` may have several columns: several measurements).
    dt : float
        Sample time (s).
    method : str
        ``"tustin"`` or ``"zoh"``.
    anti_windup : None, "conditional" or "observer"
        ``None``: the controller as it is.  ``"conditional"`` (the study's scheme): the
        realisation is split, by a block-diagonalising similarity transform, into its slow
        modes (|p| < ``aw_speed``: the integrators and near-integrators of W1) and the rest;
        while the output is limited, the slow states are held whenever their update would
        push the output further into the limit (conditional integration, generalised to
        state space), and the fast part runs freely (it is stable and forgets in a few
        time constants).  ``"observer"``: x⁺ = Ad x + Bd y + L (u_applied − u) with the
        eigenvalues of Ad − L Cd at the controller's poles, the slow ones moved to about
        −aw_speed (Åström & Rundqwist's observer form, "the controller sees the saturated
        output"); kept for comparison: when the proportional part alone exceeds the limit
        it drives the slow states to the opposite sign, which then take 1/|p| to unwind.
    aw_speed : float
        Threshold (rad/s) between slow and fast modes, see ``anti_windup``.
    zone_speed : float, optional
        Modes slower than this (rad/s; below ``aw_speed``) are the ones :meth:`update`'s
        ``hold_slow`` holds (the integral action an integrator zone keeps out of a large
        manoeuvre); default: all slow modes.
    """

    def __init__(self, A, B, C, D, dt: float, method: str = "tustin", anti_windup=None, aw_speed=0.3, zone_speed=None):
        if anti_windup is True:
            anti_windup = "conditional"
        if anti_windup not in (None, False, "conditional", "observer"):
            raise ParameterError(f"anti_windup: expected None, 'conditional' or 'observer', got {anti_windup!r}")
        self.A_c, self.B_c, self.C_c, self.D_c = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C, D))
        if self.A_c.size == 0:
            self.A_c = np.zeros((0, 0))
            self.B_c = np.zeros((0, self.D_c.shape[1]))
            self.C_c = np.zeros((1, 0))
        self.dt, self.method, self.anti_windup = float(dt), method, anti_windup or None
        self.n = self.A_c.shape[0]
        self.n_slow = 0
        if self.anti_windup == "conditional" and self.n:
            A2, B2, C2, self.n_slow = split_slow_modes(self.A_c, self.B_c, self.C_c, aw_speed)
        else:
            A2, B2, C2 = self.A_c, self.B_c, self.C_c
        k = self.n_slow
        self.n_zone = k
        if k and zone_speed is not None and zone_speed < aw_speed:
            # the slowest modes (the integral action) first within the slow block: an integrator
            # zone holds only those, the saturation test all slow modes
            As, Bs, Cs, self.n_zone = split_slow_modes(A2[:k, :k], B2[:k], C2[:, :k], zone_speed)
            A2 = la.block_diag(As, A2[k:, k:])
            B2 = np.vstack([Bs, B2[k:]])
            C2 = np.hstack([Cs, C2[:, k:]])
        if k:
            # discretise the two parts separately (block-diagonal: the same as discretising the whole)
            s = discretise(A2[:k, :k], B2[:k], C2[:, :k], np.zeros_like(self.D_c), dt, method)
            f = discretise(A2[k:, k:], B2[k:], C2[:, k:], self.D_c, dt, method)
            self.Ad = la.block_diag(s[0], f[0])
            self.Bd = np.vstack([s[1], f[1]])
            self.Cd = np.hstack([s[2], f[2]])
            self.Dd = s[3] + f[3]
            self.Cd_slow = s[2][0]
        else:
            self.Ad, self.Bd, self.Cd, self.Dd = discretise(A2, B2, C2, self.D_c, dt, method)
        self.L = (
            observer_gain(self.Ad, self.Cd, self.A_c, dt, aw_speed)
            if self.anti_windup == "observer" and self.n
            else None
        )
        self._u = 0.0
        self.reset()

    def reset(self, x0=None):
        """Zero state (the trim: zero error gives zero output), or ``x0``."""
        n = self.n
        self._xy = np.zeros(n + self.Bd.shape[1])  # [x; y], so that each step is one product
        if x0 is not None:
            self._xy[:n] = np.asarray(x0, float)
        self._M = np.ascontiguousarray(np.hstack([self.Ad, self.Bd]))
        self._G = np.hstack([self.Cd, self.Dd])[0]
        self._buf = np.empty(n)

    @property
    def x(self) -> np.ndarray:
        """Controller state (in the realisation used at run time)."""
        return self._xy[: self.n].copy()

    def output(self, y) -> float:
        """Controller output for measurement ``y`` (scalar or vector), before any limit."""
        n = self.n
        if isinstance(y, float):
            self._xy[n] = y
        else:
            self._xy[n:] = np.ravel(y)
        self._u = float(self._G @ self._xy)
        return self._u

    def update(self, u_applied: float, hold_slow: bool = False) -> None:
        """Advance the state one sample, told the output that was actually applied.

        ``hold_slow`` (conditional scheme): hold the slow modes this sample regardless (an
        integrator zone: the caller knows the error is outside the loop's linear range).
        """
        n = self.n
        if not n:
            return
        xy = self._xy
        x = self._buf
        np.dot(self._M, xy, out=x)
        k = self.n_slow
        excess = self._u - u_applied
        if hold_slow and self.n_zone:
            x[: self.n_zone] = xy[: self.n_zone]
        if excess != 0.0 and k and self.L is None:
            push = float(self.Cd_slow @ (x[:k] - xy[:k]))
            if push * excess > 0.0:  # the slow part would drive the output further into the limit
                x[:k] = xy[:k]
        if excess != 0.0 and self.L is not None:
            x -= self.L * excess
        xy[:n] = x


def split_slow_modes(A, B, C, speed: float):
    """Similarity transform of (A, B, C) to block-diagonal form: modes with |p| < ``speed`` first.

    Returns ``(A', B', C', k)`` with ``A' = diag(A_slow (k×k), A_fast)``: ordered real Schur form,
    then the Sylvester equation that removes the coupling block.
    """
    T, Z, k = la.schur(A, output="real", sort=lambda re, im: np.hypot(re, im) < speed)
    if k == 0:
        return A, B, C, 0
    if k == A.shape[0]:
        return T, Z.T @ B, C @ Z, k
    X = la.solve_sylvester(T[:k, :k], -T[k:, k:], -T[:k, k:])
    n = A.shape[0]
    W = np.eye(n)
    W[:k, k:] = X
    Winv = np.eye(n)
    Winv[:k, k:] = -X
    A2 = Winv @ T @ W
    A2[:k, k:] = 0.0
    A2[k:, :k] = 0.0
    return A2, Winv @ Z.T @ B, C @ Z @ W, k


def observer_gain(Ad, Cd, A_cont, dt: float, aw_speed: float = 0.5) -> np.ndarray:
    """Gain L of the observer-form anti-windup: eigenvalues of Ad − L Cd at chosen stable places.

    The targets are the controller's continuous poles with every pole slower than
    ``aw_speed`` rad/s (integrators and the near-integrators of W1) replaced by distinct real
    poles near −aw_speed, mapped to z = e^{p dt}.  Falls back to a discrete Kalman-type gain
    if the pole placement fails (a controller realisation that is not observable).
    """
    from scipy.signal import place_poles

    poles = np.linalg.eigvals(np.atleast_2d(A_cont))
    target = []
    k = 0
    for p in poles:
        if abs(p) < aw_speed:
            target.append(-aw_speed * (1.0 + 0.15 * k))
            k += 1
        else:
            target.append(p)
    zt = np.exp(np.array(target) * dt)
    # make the set closed under conjugation and distinct (place_poles needs that for one output)
    zt = np.array(sorted(zt, key=lambda v: (round(v.real, 12), v.imag)))
    try:
        res = place_poles(Ad.T, Cd.T, zt)
        L = res.gain_matrix.T[:, 0]
    except (ValueError, np.linalg.LinAlgError):
        P = la.solve_discrete_are(Ad.T, Cd.T, np.eye(Ad.shape[0]), np.eye(1))
        L = (Ad @ P @ Cd.T @ np.linalg.inv(Cd @ P @ Cd.T + np.eye(1)))[:, 0]
    return np.real(L)


#: 15° in rad, the default fin limit.
_FIN_15 = math.radians(15.0)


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
    Returns (r_f, ṙ_f).
    """

    def __init__(self, tau: float, offset: float, dt: float):
        self.tau, self.offset, self.dt = float(tau), float(offset), float(dt)
        self.a = 1.0 if self.tau <= 0 else -math.expm1(-dt / self.tau)
        self.r = 0.0

    def reset(self, r0: float):
        self.r = float(r0)

    def __call__(self, r: float) -> tuple[float, float]:
        if self.tau <= 0:
            self.r = float(r)
            return self.r, 0.0
        r0 = self.r
        self.r = r - _clip(r - self.r, self.offset)
        self.r += self.a * (r - self.r)
        return self.r, (self.r - r0) / self.dt


# --------------------------------------------------------------------------- autopilots


class Autopilot:
    """Interface of every autopilot (see the module docstring)."""

    kind = "autopilot"
    dt: float
    fin_limit: float

    def reset(self, depth: float = 20.0, pitch: float = 0.0) -> None:  # pragma: no cover - interface
        raise NotImplementedError

    def step(self, depth_ref: float, depth: float, pitch: float, pitch_rate: float) -> float:  # pragma: no cover
        raise NotImplementedError

    def describe(self) -> dict:
        """Facts about the autopilot for tables (kind, sample time, method...)."""
        return {"kind": self.kind, "dt_s": self.dt, "fin_limit_deg": math.degrees(self.fin_limit)}


class DepthErrorAutopilot(Autopilot):
    """A single-input controller u = K (r − z) of the depth error, with a fin clip (the paper's loop).

    Parameters
    ----------
    K : control.StateSpace or (A, B, C, D)
        Continuous controller, the study's convention u = K e, e = r − z.
    dt, method : float, str
        Sample time and discretisation (see :func:`discretise`).
    fin_limit : float
        Clip of the command (rad).
    anti_windup : None, "conditional" or "observer"
        See :class:`DiscreteController`; ``None`` (the paper's controller "as it is").
    """

    kind = "depth-error"

    def __init__(self, K, dt=0.005, method="zoh", fin_limit=_FIN_15, anti_windup=None, kind=None):
        A, B, C, D = (K.A, K.B, K.C, K.D) if hasattr(K, "A") else K
        self.ctrl = DiscreteController(A, B, C, D, dt, method, anti_windup=anti_windup)
        self.dt, self.method, self.fin_limit = float(dt), method, float(fin_limit)
        if kind:
            self.kind = kind

    def reset(self, depth=20.0, pitch=0.0):
        self.ctrl.reset()

    def step(self, depth_ref, depth, pitch, pitch_rate):
        u = self.ctrl.output(depth_ref - depth)
        us = _clip(u, self.fin_limit)
        self.ctrl.update(us)
        return us

    def describe(self):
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
    error exceeds ``integral_zone`` (m).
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
        """Integrator zone: hold the depth loop's integral action while |e| exceeds the zone *and* the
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
    """Gains of the cascade PID autopilot at one speed (see :func:`pid_gains`).

    Inner: δ = kp (θ − θ_ref) + kd q + ki ∫(θ − θ_ref); outer: θ_ref = −sat(kz e + kzi ∫e).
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
    """

    kind = "pid"

    def __init__(self, gains: PIDGains, dt=0.005, fin_limit=_FIN_15, fin_rate=None):
        self.g, self.dt, self.fin_limit = gains, float(dt), float(fin_limit)
        self.fin_rate = None if fin_rate is None else float(fin_rate)
        self.reset()

    def reset(self, depth=20.0, pitch=0.0):
        self.iz = 0.0  # ∫ e dt (m s)
        self.ith = 0.0  # ∫ (θ − θ_ref) dt (rad s)
        self._ez = self._eth = None
        self._u = 0.0

    def step(self, depth_ref, depth, pitch, pitch_rate):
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
        d = super().describe()
        g = self.g
        d.update(method="trapezoidal integrators", kp=g.kp, ki=g.ki, kd=g.kd, kz=g.kz, kzi=g.kzi)
        d["pitch_limit_deg"] = math.degrees(g.pitch_limit)
        return d


# --------------------------------------------------------------------------- linear models


def _remus():
    from . import remus

    return remus


def vehicle_linear_model(speed: float, servo_tau: float = 0.1, factors=None, vehicle=None):
    """REMUS linearisation at ``speed`` with the servo lag in front (input: fin command).

    ``vehicle`` (a :class:`auvlib.vehicle.remus.Remus100`, e.g. a sample of the coefficient box) replaces
    Prestero's vehicle at ``speed``; its own speed and servo lag are then used and ``speed``,
    ``servo_tau`` and ``factors`` are ignored.

    Returns
    -------
    (A, B, C) : numpy arrays; C has the rows z, θ, q (states w, q, z, θ, then the lag's δ).
    """
    if vehicle is not None:
        servo_tau = vehicle.servo_tau
        lin = _remus().linearise(vehicle)
    else:
        lin = _remus().linearise(speed, factors=dict(factors) if factors else None)
    A, B, C = (np.asarray(M, float) for M in (lin.A, lin.B, lin.C))
    labels = list(lin.output_labels)
    C = C[[labels.index(k) for k in ("z", "theta", "q")]]
    n = A.shape[0]
    if not servo_tau:
        return A, B, C
    Aa = np.zeros((n + 1, n + 1))
    Aa[:n, :n], Aa[:n, n:], Aa[n, n] = A, B, -1.0 / servo_tau
    Ba = np.zeros((n + 1, 1))
    Ba[n, 0] = 1.0 / servo_tau
    return Aa, Ba, np.hstack([C, np.zeros((3, 1))])


def _trim_numerator(num, omega: float = 100.0, rtol: float = 0.01) -> np.ndarray:
    """Drop leading numerator terms that are below ``rtol`` of the rest up to ``omega`` rad/s.

    A realisation's transfer function carries rounding-level leading coefficients (and a
    reduced model tiny ones) that would lower the relative degree and make W3·G improper;
    a term that changes |G(jω)| by less than 1 % below 100 rad/s is not the plant's.
    """
    num = np.trim_zeros(np.asarray(num, float), "f")
    while num.size > 1:
        deg = num.size - 1
        lead = abs(num[0]) * omega**deg
        rest = sum(abs(c) * omega ** (deg - 1 - k) for k, c in enumerate(num[1:]))
        if lead >= rtol * rest:
            break
        num = num[1:]
    return num


def _tf_of(A, B, c, D=0.0):
    """Minimal SISO transfer function of (A, B, c, D), numerator cleaned by :func:`_trim_numerator`."""
    import control as ct

    sys = ct.minreal(ct.ss(A, B, np.atleast_2d(c), D), verbose=False)
    G = ct.tf(sys)
    return ct.tf(_trim_numerator(np.atleast_1d(G.num[0][0])), np.atleast_1d(G.den[0][0]))


def rate_damping_gain(speed: float) -> float:
    """Static pitch-rate gain kq (rad of fin per rad/s) of the study's inner loop: ``kq0 / U``."""
    return float(autopilot_data()["study"]["rate_gain_kq0"]) / float(speed)


def damped_vehicle(speed: float, servo_tau: float = 0.1, factors=None, kq: float | None = None):
    """(A, B, C) of the vehicle with the rate damper δ_cmd = u + kq q closed (input u)."""
    A, B, C = vehicle_linear_model(speed, servo_tau, factors)
    k = rate_damping_gain(speed) if kq is None else kq
    return A + B @ (k * C[2:3]), B, C


def pitch_plant(speed: float, servo_tau: float = 0.1, kq: float | None = None):
    """u → θ of the rate-damped vehicle (servo lag included), the inner H∞ design plant."""
    A, B, C = damped_vehicle(speed, servo_tau, kq=kq)
    return _tf_of(A, B, C[1])


def _close_inner(A, B, C, K):
    """θ_ref → (z, θ, q) with u = K (θ_ref − θ) closed around the (rate-damped) vehicle (A, B, C)."""
    Ak, Bk, Ck, Dk = (np.atleast_2d(np.asarray(M, float)) for M in (K.A, K.B, K.C, K.D))
    nk = Ak.shape[0]
    cth = C[1:2]
    Acl = np.block([[A - B @ Dk @ cth, B @ Ck], [-Bk @ cth, Ak]])
    Bcl = np.vstack([B @ Dk, Bk])
    Ccl = np.hstack([C, np.zeros((C.shape[0], nk))])
    return Acl, Bcl, Ccl


# --------------------------------------------------------------------------- PID tuning


def pid_inner_poles(speed: float, kp: float, kd: float, ki: float, servo_tau: float = 0.1, factors=None):
    """Closed-loop poles of the PID pitch loop δ = kp θ + kd q + ki ∫θ on the REMUS linearisation
    (heave coupling and servo lag included; the depth state, which does not feed back, left out)."""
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


def _state_index(C, row: int) -> int:
    """Index of the state measured by output row ``row`` of C (outputs are single states)."""
    return int(np.argmax(np.abs(C[row])))


# --------------------------------------------------------------------------- the study's H∞ cascade


def _weights(w: dict, plant_relative_degree: int, speed: float):
    """Mixed-sensitivity weights from one loop's entry of ``data/autopilot.json``.

    With ``ws = U`` (``speed_scaled``) or 1: W1 = (s/M + wb·ws)/(s + wb·ws·A),
    W2 = w2 (s/(wu·ws) + 1)/(s/(wu·ws·r) + 1), W3 = (s/(wt·ws) + 1/Mt)².
    """
    import control as ct

    from ..control.weights import validate_weights

    ws = float(speed) if w.get("speed_scaled", False) else 1.0
    M, wb, A = float(w["M"]), float(w["wb"]) * ws, float(w["A"])
    W1 = ct.tf([1.0 / M, wb], [1.0, wb * A])
    w2, wu, r = float(w["W2"]), float(w["wu"]) * ws, float(w["r"])
    W2 = ct.tf([w2 / wu, w2], [1.0 / (wu * r), 1.0])
    wt, Mt = float(w["wt"]) * ws, float(w["Mt"])
    W3 = ct.tf(np.polymul([1.0 / wt, 1.0 / Mt], [1.0 / wt, 1.0 / Mt]), [1.0])
    return validate_weights(W1, W2, W3, plant_relative_degree)


def _minimal(K, tol: float = 1e-7):
    """Controller with near pole–zero cancellations removed (the central controller copies the
    regularised plant's shifted poles, cancelled by zeros, into itself)."""
    import control as ct

    Km = ct.minreal(ct.ss(K), tol=tol, verbose=False)
    return ct.ss(Km.A, Km.B, Km.C, Km.D)


def outer_plant(speed: float, inner_K, servo_tau: float = 0.1, factors=None, reduce_to: int | None = 5, kq=None):
    """θ_ref → z with the inner loop (rate damper and pitch controller) closed (control.TransferFunction).

    The depth state is a pure integrator (ż = w cos θ − U sin θ does not feed back), so the
    map is (1/s)·H(s) with H = θ_ref → ż stable; H is reduced by balanced truncation to
    ``reduce_to`` states (None: not reduced), rescaled to the exact DC gain, before the
    integrator is put back.
    """
    import control as ct

    A, B, C = damped_vehicle(speed, servo_tau, factors, kq)
    Acl, Bcl, Ccl = _close_inner(A, B, C, inner_K)
    cz = Ccl[0]
    H = ct.minreal(ct.ss(Acl, Bcl, cz @ Acl, cz @ Bcl), verbose=False)
    if reduce_to is not None and H.nstates > reduce_to:
        dc = float(np.real(ct.dcgain(H)))
        H = ct.balred(H, reduce_to, method="truncate")  # keeps D = 0: θ_ref → ż has relative degree 2
        H = H * (dc / float(np.real(ct.dcgain(H))))  # and the exact velocity gain ż/θ_ref at DC
    G = ct.tf(H) * ct.tf([1.0], [1.0, 0.0])
    return ct.tf(_trim_numerator(np.atleast_1d(G.num[0][0])), np.atleast_1d(G.den[0][0]))


@dataclass
class StudyDesign:
    """The study autopilot's verified H∞ designs at one speed (see :func:`study_design`).

    Attributes
    ----------
    speed, kq : float
        Design speed (m/s) and the rate damper's gain (rad per rad/s).
    inner, outer : auvlib.control.synthesis.Design
        Pitch loop (θ_ref − θ → u) and depth loop (r − z → θ_ref); ``K`` minimal.
    inner_verification, outer_verification : auvlib.control.verify.Verification
        :func:`verify_loop` (:func:`auvlib.control.verify.verify_design`) on each loop's exact design plant.
    cascade : dict
        :func:`cascade_check` of the whole loop on the full REMUS linearisation.
    pitch_limit : float
        Clip of θ_ref (rad): ``study.pitch_limit_deg``, lowered to
        ``study.pitch_peak_deg / (1 + inner_overshoot)`` where the pitch loop overshoots more.
    inner_overshoot : float
        Overshoot of the closed pitch loop's linear step response θ_ref → θ (fraction), see
        :func:`inner_step_overshoot`.
    descent_gain : float
        ż/θ_ref of the closed inner loop at DC (m/s per rad, negative: nose down dives), from
        the unreduced linearisation; the pitch feedforward is θ_ff = v_f / descent_gain.
    trajectory_tau, trajectory_offset : float
        :class:`ReferenceTrajectory` time constant (s) and offset (m) at this speed.
    servo_tau : float
    pitch_ref_rate : float or None
        Rate limit of θ_ref (rad/s), None for none: ``study.pitch_ref_rate_deg_s``, or the box
        design's choice.
    """

    speed: float
    kq: float
    inner: object
    outer: object
    inner_verification: object
    outer_verification: object
    cascade: dict
    pitch_limit: float
    inner_overshoot: float
    descent_gain: float
    trajectory_tau: float
    trajectory_offset: float
    servo_tau: float
    box_abscissae: np.ndarray = field(default_factory=lambda: np.zeros(0))
    box_input_peaks: np.ndarray = field(default_factory=lambda: np.zeros(0))
    rate_gain_tried: tuple = ()
    box_margin: float = 0.0
    box_designed: bool = False
    pitch_ref_rate: float | None = None

    @property
    def box_robust(self) -> bool:
        """The linear cascade is stable, with ``box_margin`` (1/s) to spare, at every controllable box corner
        (computed for the box design, ``box=True``, only; false otherwise)."""
        return bool(self.box_abscissae.size and self.box_abscissae.max() < -self.box_margin)

    @property
    def linear_checks_passed(self) -> bool:
        """Both syntheses verified (stable, norm within γ) and the full cascade stable on the linearisation;
        for the box design also at every controllable corner of the coefficient box (:attr:`box_robust`)."""
        ok = self.inner_verification.ok and self.outer_verification.ok and self.cascade["stable"]
        return bool(ok and (self.box_robust or not self.box_designed))

    @property
    def within_specified_speed_range(self) -> bool:
        """Whether the design speed lies in :func:`specified_speed_range` (where the nonlinear runs meet the spec)."""
        lo, hi = specified_speed_range()
        return bool(lo <= self.speed <= hi)

    @property
    def verified(self) -> bool:
        """The linear checks passed *and* the speed is one at which the nonlinear runs meet the specification.

        Outside :func:`specified_speed_range` the linear checks can all pass while the
        nonlinear runs overshoot and pitch beyond the limits (4 m/s), so such a design is not
        called verified.
        """
        return self.linear_checks_passed and self.within_specified_speed_range


def specified_speed_range() -> tuple[float, float]:
    """Speeds (m/s) at which the study autopilot meets its specification on the nonlinear model.

    ``data/autopilot.json`` ``study.specified_speed_range_m_s``: established by the nonlinear
    runs of the chapter Beyond the paper (requirement runs and the across-speed table) and
    asserted by ``tests/test_autopilot.py``.
    """
    lo, hi = autopilot_data()["study"]["specified_speed_range_m_s"]
    return float(lo), float(hi)


def verify_loop(design):
    """:func:`auvlib.control.verify.verify_design`, with the norm taken on a minimal closed loop when needed.

    The exact generalised plant of a depth loop keeps, next to the plant's integrator, the
    integrator of its W3·G block; closed around the controller, one copy can be left
    uncontrollable from the reference at s = 0 to rounding, and the Hamiltonian norm test
    (which first checks stability of the whole realisation) then returns ∞ although S, T, KS,
    GS are all stable.  In that case (only) the norm is recomputed on ``control.minreal``
    of the closed loop, and if that still holds the marginal mode, by a dense frequency sweep
    from 1e-4 to 1e3 rad/s (a lower bound, so the check is then slightly optimistic); the
    stability verdict is always that of :func:`auvlib.control.loops.loop_functions`. (The generalised
    plant now keeps one copy of the integrator, :func:`auvlib.control.plant.mixed_sensitivity_plant`,
    so this fallback is kept only for plants given in another realisation.)
    """
    import control as ct

    from ..control.norms import hinf_norm, hinf_norm_sweep
    from ..control.verify import verify_design, with_norm

    v = verify_design(design)
    if v.closed_loop_stable and not math.isfinite(v.hinf_norm):
        cl = ct.minreal(design.P_exact.lft(design.K, 1, 1), verbose=False)
        n, w = hinf_norm(cl)
        if not math.isfinite(n):  # a marginal copy of the integrator survives: a dense sweep off s = 0
            n, w = hinf_norm_sweep(cl, np.logspace(-4, 3, 6000))
        v = with_norm(v, n, w)
    return v


def inner_step_overshoot(speed, inner_K, kq, servo_tau=0.1, duration=None) -> float:
    """Overshoot (fraction of the step, >= 0) of θ_ref → θ of the closed pitch loop, linear, unit step.

    The rate-damped REMUS linearisation with the servo lag and the inner controller, simulated
    exactly (ZOH of the step) for ``duration`` s (default 60/U: the slow tail of the loop's
    integral action, which holds the peak at speed, is over by then).
    """
    A, B, C = damped_vehicle(speed, servo_tau, None, kq)
    Acl, Bcl, Ccl = _close_inner(A, B, C, inner_K)
    T = 60.0 / float(speed) if duration is None else float(duration)
    n, h = Acl.shape[0], 0.01
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n:] = Acl, Bcl
    E = la.expm(M * h)
    Ad, Bd = E[:n, :n], E[:n, n]
    x, peak = np.zeros(n), 0.0
    c = Ccl[1]
    for _ in range(int(round(T / h))):
        x = Ad @ x + Bd
        peak = max(peak, float(c @ x))
    return max(0.0, peak - 1.0)


def descent_gain(speed, inner_K, kq, servo_tau=0.1, factors=None) -> float:
    """ż/θ_ref at DC of the closed inner loop on the (unreduced) REMUS linearisation (m/s per rad)."""
    A, B, C = damped_vehicle(speed, servo_tau, factors, kq)
    Acl, Bcl, Ccl = _close_inner(A, B, C, inner_K)
    cz = Ccl[0]
    # ż = cz·Acl·x; at steady state for a unit θ_ref the non-z states solve Acl x = −Bcl (z does not feed back)
    keep = [k for k in range(Acl.shape[0]) if abs(cz[k]) == 0.0]
    Ak = Acl[np.ix_(keep, keep)]
    xs = np.linalg.solve(Ak, -Bcl[keep, 0])
    return float((cz @ Acl)[keep] @ xs + cz @ Bcl[:, 0])


def cascade_closed_loop(speed, inner_K, outer_K, kq, servo_tau=0.1, factors=None, vehicle=None):
    """State matrix and (r → z, θ, q, δ_cmd) of the whole study loop on the REMUS linearisation.

    δ_cmd = kq q + Ki (θ_ref − θ), θ_ref = Ko (r − z): no limits (the small-signal loop).
    ``vehicle``: another REMUS (a box sample), see :func:`vehicle_linear_model`.
    Returns ``(A, B, C, D)`` with outputs z, θ, q, δ_cmd.
    """
    return _cascade_matrices(vehicle_linear_model(speed, servo_tau, factors, vehicle), inner_K, outer_K, kq)


def _cascade_matrices(model, inner_K, outer_K, kq):
    """:func:`cascade_closed_loop` on a vehicle model ``(A, B, C)`` of :func:`vehicle_linear_model`."""
    A, B, C = model
    Ki, Ko = ([np.atleast_2d(np.asarray(M, float)) for M in (K.A, K.B, K.C, K.D)] for K in (inner_K, outer_K))
    Ai, Bi, Ci, Di = Ki
    Ao, Bo, Co, Do = Ko
    n, ni, no = A.shape[0], Ai.shape[0], Ao.shape[0]
    cz, cth, cq = C[0:1], C[1:2], C[2:3]
    # θ_ref = Co xo + Do (r − z);  e_θ = θ_ref − θ;  δ = kq q + Ci xi + Di e_θ
    # write every signal as  F x + g r  with x = [xv, xi, xo]
    N = n + ni + no
    Z = np.zeros
    th_ref_F = np.hstack([-Do @ cz, Z((1, ni)), Co])
    th_ref_g = Do
    eth_F = th_ref_F - np.hstack([cth, Z((1, ni + no))])
    eth_g = th_ref_g
    d_F = np.hstack([kq * cq, Ci, Z((1, no))]) + Di @ eth_F
    d_g = Di @ eth_g
    Acl = Z((N, N))
    Acl[:n] = np.hstack([A, Z((n, ni + no))]) + B @ d_F
    Acl[n : n + ni] = Bi @ eth_F + np.hstack([Z((ni, n)), Ai, Z((ni, no))])
    Acl[n + ni :] = np.hstack([-Bo @ cz, Z((no, ni)), Ao])
    Bcl = np.vstack([B @ d_g, Bi @ eth_g, Bo])
    Ccl = np.vstack([np.hstack([C, Z((3, ni + no))]), d_F])
    Dcl = np.vstack([Z((3, 1)), d_g])
    return Acl, Bcl, Ccl, Dcl


def fin_loop_margins(speed, inner_K, outer_K, kq, servo_tau=0.1, factors=None, omega=None, vehicle=None) -> dict:
    """Loop broken at the fin command: gain and phase margins and the peak of the input sensitivity.

    The loop gain L(jω) = −(controller from [z, θ, q] to δ_cmd)·(vehicle from δ_cmd to [z, θ, q]).
    ``vehicle``: another REMUS (a box sample), see :func:`vehicle_linear_model`.
    """
    A, B, C = vehicle_linear_model(speed, servo_tau, factors, vehicle)
    omega = np.logspace(-3, 2.5, 1500) if omega is None else np.asarray(omega, float)
    Gv = continuous_mimo(A, B, C, np.zeros((3, 1)), omega)  # (w, 3, 1)
    Ai, Bi, Ci, Di = (np.atleast_2d(np.asarray(M, float)) for M in (inner_K.A, inner_K.B, inner_K.C, inner_K.D))
    Ao, Bo, Co, Do = (np.atleast_2d(np.asarray(M, float)) for M in (outer_K.A, outer_K.B, outer_K.C, outer_K.D))
    Ki = continuous_mimo(Ai, Bi, Ci, Di, omega)[:, 0, 0]
    Ko = continuous_mimo(Ao, Bo, Co, Do, omega)[:, 0, 0]
    # δ = kq q + Ki (Ko (0 − z) − θ)
    L = -(-Ki * Ko * Gv[:, 0, 0] - Ki * Gv[:, 1, 0] + kq * Gv[:, 2, 0])
    S = 1.0 / (1.0 + L)
    ph = np.unwrap(np.angle(L))
    mag = np.abs(L)
    pm = math.inf
    for k in np.nonzero(np.diff(np.sign(mag - 1.0)))[0]:
        p = math.degrees(math.pi - abs((ph[k] + math.pi) % (2 * math.pi) - math.pi))
        pm = min(pm, 180.0 - p if p > 180 else p)
    k = int(np.argmax(np.abs(S)))
    return {"input_sensitivity_peak": float(np.abs(S).max()), "peak_frequency": float(omega[k]), "phase_margin": pm}


def continuous_mimo(A, B, C, D, omega) -> np.ndarray:
    """C (jωI − A)⁻¹ B + D on a frequency grid, shape (len(ω), p, m)."""
    import control as ct

    from ..control.norms import freqresp_matrix

    return freqresp_matrix(ct.ss(A, B, C, D), omega)


def cascade_check(speed, inner_K, outer_K, kq, servo_tau=0.1, factors=None, vehicle=None) -> dict:
    """Closed-loop stability of the whole cascade on the REMUS linearisation (independent of the syntheses)."""
    Acl = cascade_closed_loop(speed, inner_K, outer_K, kq, servo_tau, factors, vehicle)[0]
    ev = np.linalg.eigvals(Acl)
    return {"stable": bool(np.max(ev.real) < 0), "spectral_abscissa": float(np.max(ev.real))}


def box_vehicles(speed: float, which: str = "vertices") -> list:
    """The REMUS 100 vehicles of the coefficient box (:mod:`auvlib.vehicle.remus_box`) at scheduled ``speed``.

    ``which``: ``"vertices"`` (the 512 corners) or ``"controllable"`` (the corners whose fin
    still dives the vehicle in steady state, :func:`auvlib.vehicle.remus.depth_rate_per_fin` > 0).
    """
    from .remus_box import remus_box

    box = remus_box()
    vehicles = [box.vehicle(s, speed) for s in box.vertices()]
    if which == "controllable":
        vehicles = [v for v in vehicles if not _remus().control_reversed(v)]
    return vehicles


@lru_cache(maxsize=16)
def _box_models(speed: float) -> tuple:
    """:func:`vehicle_linear_model` of every controllable box corner at ``speed`` (computed once)."""
    return tuple(vehicle_linear_model(speed, vehicle=v) for v in box_vehicles(speed, "controllable"))


def _models_of(speed, vehicles):
    if vehicles is None:
        return _box_models(float(speed))
    return [vehicle_linear_model(speed, vehicle=v) for v in vehicles]


def _abcd(K):
    return tuple(np.atleast_2d(np.asarray(M, float)) for M in (K.A, K.B, K.C, K.D))


def box_stability(speed, inner_K, outer_K, kq, servo_tau=0.1, vehicles=None) -> np.ndarray:
    """Spectral abscissa (1/s) of the linear cascade on each vehicle of the box (default: the controllable corners)."""
    models = (
        _box_models(float(speed)) if vehicles is None else [vehicle_linear_model(speed, vehicle=v) for v in vehicles]
    )
    return np.array(
        [float(np.linalg.eigvals(_cascade_matrices(m, inner_K, outer_K, kq)[0]).real.max()) for m in models]
    )


def box_input_sensitivity(speed, inner_K, outer_K, kq, servo_tau=0.1, vehicles=None, omega=None) -> np.ndarray:
    """Peak of the input sensitivity (loop broken at the fin command) on each vehicle of the box.

    The classical robustness measure of a loop: a peak M_s guarantees a gain margin of at least
    M_s/(M_s − 1) and a phase margin of at least 2 arcsin(1/(2 M_s)).  The loop gain is that of
    :func:`fin_loop_margins`.  Default vehicles: the controllable corners (:func:`box_vehicles`).
    """
    omega = np.logspace(-3, 2.5, 400) if omega is None else np.asarray(omega, float)
    models = (
        _box_models(float(speed)) if vehicles is None else [vehicle_linear_model(speed, vehicle=v) for v in vehicles]
    )
    Ki = continuous_mimo(
        *(np.atleast_2d(np.asarray(M, float)) for M in (inner_K.A, inner_K.B, inner_K.C, inner_K.D)), omega
    )
    Ko = continuous_mimo(
        *(np.atleast_2d(np.asarray(M, float)) for M in (outer_K.A, outer_K.B, outer_K.C, outer_K.D)), omega
    )
    ki, ko = Ki[:, 0, 0], Ko[:, 0, 0]
    peaks = []
    for A, B, C in models:
        G = continuous_mimo(A, B, C, np.zeros((3, 1)), omega)
        L = ki * ko * G[:, 0, 0] + ki * G[:, 1, 0] - kq * G[:, 2, 0]  # δ = kq q + Ki (Ko (0 − z) − θ), negated
        peaks.append(float(np.abs(1.0 / (1.0 + L)).max()))
    return np.array(peaks)


def _design_loops(speed: float, servo_tau: float, kq: float, outer_A: float | None = None):
    """The two H∞ loops at ``speed`` for rate-damper gain ``kq`` (nominal plant, ``data/autopilot.json`` weights).

    ``outer_A``: the depth loop's W1 low-frequency ratio A instead of ``study.outer.A`` (the
    depth controller's near-integrator sits at −ω_b U A, its DC gain grows as 1/A)."""

    from ..control.plant import relative_degree
    from ..control.synthesis import hinf_design

    st = autopilot_data()["study"]
    backoff = float(st["backoff"])
    Gi = pitch_plant(speed, servo_tau, kq)
    Wi = _weights(st["inner"], relative_degree(Gi), speed)
    inner = hinf_design(Gi, Wi, backoff=backoff, rtol=1e-5, input_disturbance=float(st["inner"]["input_disturbance"]))
    inner = replace(inner, K=_minimal(inner.K))
    Go = outer_plant(speed, inner.K, servo_tau, kq=kq, reduce_to=st["outer_plant_order"])
    Wo = _weights(st["outer"] if outer_A is None else {**st["outer"], "A": float(outer_A)}, relative_degree(Go), speed)
    outer = hinf_design(Go, Wo, backoff=backoff, rtol=1e-5, input_disturbance=float(st["outer"]["input_disturbance"]))
    outer = replace(outer, K=_minimal(outer.K))
    return inner, outer


def box_design_vehicles(speed: float) -> list:
    """The design set of the box design at scheduled ``speed``: the nominal vehicle, the corners of
    ``study.box_design.design_set.parameters`` (the other box parameters at their nominal values)
    and ``random_samples`` samples of the whole box drawn with the design set's own ``seed`` (not
    the Monte Carlo's: the design is then checked on samples it was not chosen on)."""
    import itertools

    from .remus_box import remus_box

    box = remus_box()
    ds = autopilot_data()["study"]["box_design"]["design_set"]
    names = ds["parameters"]
    nominal = box.nominal()
    ranges = [(box.parameter(n).low, box.parameter(n).high) for n in names]
    samples = [nominal] + [{**nominal, **dict(zip(names, c, strict=True))} for c in itertools.product(*ranges)]
    samples += box.samples(int(ds["random_samples"]), int(ds["seed"]))
    # a reversed fin is left out, as from the linear check: no controller with integral action flies it
    return [v for v in (box.vehicle(x, speed) for x in samples) if not _remus().control_reversed(v)]


def _design_set_score(design: StudyDesign, vehicles, bounds) -> float:
    """How far the nonlinear runs of ``design`` on ``vehicles`` miss the specification (0: all met).

    For each depth change of ``study.box_design.design_set`` every run adds, for each requirement,
    its relative excess over the limit capped at 1: overshoot, max |θ|, time at the fin limit after
    arrival (windup) and settling time (limit: :func:`settling_cap` or ``bound_factor`` × the
    run's hard-over bound from ``bounds``, whichever is larger; a run that does not settle adds
    1).  A sum of bounded excesses, not a count of failures: round-off in one run moves it by
    round-off only, and no single lost run outweighs the rest.
    """
    from .fleet import simulate_fleet

    cfg = autopilot_data()
    req, ds = cfg["requirements"], cfg["study"]["box_design"]["design_set"]
    dt = float(ds["dt_s"])
    fin = math.radians(float(cfg["fin_limit_deg"]))
    ap = _cascade_autopilot(design, dt, default_method("study"), None, fin, _default_fin_rate(), None, None)

    def excess(value, limit):
        return np.minimum(1.0, np.maximum(0.0, np.nan_to_num(np.asarray(value, float) / limit - 1.0, posinf=1.0)))

    score = 0.0
    for step, duration in zip(ds["steps_m"], ds["durations_s"], strict=True):
        run = simulate_fleet(ap, vehicles, step=float(step), duration=float(duration), dt=dt)
        limit = np.maximum(settling_cap(float(step), design.speed), float(ds["bound_factor"]) * bounds[float(step)])
        score += float(
            np.sum(
                excess(100.0 * np.asarray(run.overshoot), float(req["max_overshoot_pct"]))
                + excess(run.max_pitch_deg, float(req["max_pitch_deg"]))
                + excess(run.fin_limit_after_band_s, float(req["max_fin_limit_after_arrival_s"]))
                + excess(run.settling_time, limit)
            )
        )
    return score


@lru_cache(maxsize=64)
def _box_design(speed: float, servo_tau: float) -> StudyDesign:
    """The box design: rate damper and pitch-reference rate chosen over the coefficient box (multi-model).

    For every candidate kq = c/U, c in ``study.box_design.rate_gain_candidates``, both H∞ loops
    are designed on the nominal vehicle and the linear cascade is closed around every
    controllable corner of the box.  Among the candidates for which every corner is stable
    with the margin ``study.box_design.stability_margin_per_s``, each is flown with every
    pitch-reference rate limit of ``pitch_ref_rate_candidates_deg_s`` on the design set
    (:func:`box_design_vehicles`: the nominal vehicle, the corners of the most influential
    parameters and samples of the design set's own seed, with the fin's angle and rate limits),
    and the pair whose nonlinear runs miss the specification least (:func:`_design_set_score`)
    is taken; scores within ``score_tie`` (absolute) of the best count as equal, and then the
    smaller worst input-sensitivity peak over the corners (:func:`box_input_sensitivity`), then
    the order of the lists, decides.  The linear criterion alone chose gains whose fin demand the 20°/s rate
    limit cannot follow (a pitch limit cycle on the nominal vehicle at 2.5 m/s).  If no
    candidate keeps every corner stable, the one with the smallest worst abscissa is taken
    (``StudyDesign.box_robust`` is then false).
    """
    from .fleet import hard_over_bounds

    bd = autopilot_data()["study"]["box_design"]
    margin = float(bd["stability_margin_per_s"])
    vehicles = box_design_vehicles(speed)
    ds = bd["design_set"]
    bounds = {float(s): hard_over_bounds(vehicles, float(s), float(ds["dt_s"])) for s in ds["steps_m"]}
    rates = [None if r is None else math.radians(float(r)) for r in bd["pitch_ref_rate_candidates_deg_s"]]
    tried, options, order = [], [], 0
    for c in bd["rate_gain_candidates"]:
        kq = float(c) / speed
        inner, outer = _design_loops(speed, servo_tau, kq, float(bd["outer_A"]))
        ab = box_stability(speed, inner.K, outer.K, kq, servo_tau)
        worst = float(ab.max()) if ab.size else -math.inf
        stable = worst < -margin
        peaks = box_input_sensitivity(speed, inner.K, outer.K, kq, servo_tau) if stable else np.zeros(0)
        peak = float(peaks.max()) if peaks.size else math.inf
        base = _assemble_design(speed, servo_tau, kq, inner, outer, (ab, peaks, ()))
        for rate in rates if stable else rates[:1]:
            design = replace(base, pitch_ref_rate=rate)
            score = _design_set_score(design, vehicles, bounds) if stable else math.inf
            tried.append(
                {
                    "rate_gain_kq0": float(c),
                    "kq": kq,
                    "pitch_ref_rate_deg_s": None if rate is None else math.degrees(rate),
                    "worst_abscissa": worst,
                    "worst_peak": peak,
                    "score": score,
                }
            )
            options.append((stable, score, peak, order, worst, design))
            order += 1
    stable = [o for o in options if o[0]]
    if stable:
        best_score = min(o[1] for o in stable)
        tie = float(bd["score_tie"])
        near = [o for o in stable if o[1] <= best_score + tie]
        best = min(near, key=lambda o: (o[2], o[3]))
    else:
        best = min(options, key=lambda o: o[4])
    return replace(best[5], rate_gain_tried=tuple(tried))


def _assemble_design(speed: float, servo_tau: float, kq: float, inner, outer, box_info=None) -> StudyDesign:
    """The StudyDesign of two H∞ loops at ``speed``: pitch limit, reference filter, verifications.

    ``box_info``: ``(abscissae, peaks, tried)`` of the box design, or None (the nominal design)."""
    cfg = autopilot_data()
    st = cfg["study"]
    lim = math.radians(float(st.get("pitch_limit_deg", cfg["pitch_limit_deg"])))
    overshoot = inner_step_overshoot(speed, inner.K, kq, servo_tau)
    if st.get("pitch_peak_deg") is not None:
        # the pitch loop overshoots a held pitch reference by its own step overshoot: limit the
        # reference so that the peak stays at pitch_peak_deg (lower at speed, where the loop is less damped)
        lim = min(lim, math.radians(float(st["pitch_peak_deg"])) / (1.0 + overshoot))
    g = descent_gain(speed, inner.K, kq, servo_tau)
    tr = st["trajectory"]
    tau = float(tr["tau_s"]) / (speed if tr.get("tau_speed_scaled", False) else 1.0)
    box_abscissae, box_peaks, kq_tried = box_info if box_info is not None else (np.zeros(0), np.zeros(0), ())
    return StudyDesign(
        speed=speed,
        kq=kq,
        inner=inner,
        outer=outer,
        inner_verification=verify_loop(inner),
        outer_verification=verify_loop(outer),
        cascade=cascade_check(speed, inner.K, outer.K, kq, servo_tau),
        pitch_limit=lim,
        inner_overshoot=overshoot,
        descent_gain=g,
        trajectory_tau=tau,
        trajectory_offset=float(tr["offset_m"]) * (speed if tr.get("offset_speed_scaled", False) else 1.0),
        servo_tau=servo_tau,
        box_abscissae=box_abscissae,
        box_input_peaks=box_peaks,
        rate_gain_tried=kq_tried,
        box_margin=float(st["box_design"]["stability_margin_per_s"]),
        box_designed=box_info is not None,
        pitch_ref_rate=None if st.get("pitch_ref_rate_deg_s") is None else math.radians(st["pitch_ref_rate_deg_s"]),
    )


@lru_cache(maxsize=64)
def _study_design_cached(speed: float, servo_tau: float, box: bool = False) -> StudyDesign:
    if box:
        return _box_design(speed, servo_tau)
    kq = rate_damping_gain(speed)
    inner, outer = _design_loops(speed, servo_tau, kq)
    return _assemble_design(speed, servo_tau, kq, inner, outer)


def study_design(speed: float = 1.0, servo_tau: float = 0.1, box: bool = False) -> StudyDesign:
    """The study's H∞ autopilot designed at ``speed`` (cached; gain scheduling by design point).

    Structure (successive loop closure; each H∞ loop is a mixed-sensitivity problem of
    :func:`auvlib.control.synthesis.hinf_design` with a plant-input disturbance channel, so that no
    controller cancels the plant's slow poles, checked by :func:`auvlib.control.verify.verify_design`):

    1. rate damper δ_cmd = u + kq q (pitch rate is measured; the Munk moment makes the nominal
       hull statically unstable): kq = ``study.rate_gain_kq0``/U, tuned on Prestero's vehicle;
       with ``box=True`` (the ``"robust"`` autopilot) kq = c/U with c chosen over the
       coefficient box (:mod:`auvlib.vehicle.remus_box`, :func:`_box_design`): a multi-model choice,
       the box's controllable corners as design models;
    2. inner H∞ pitch loop u = Ki(s)(θ_ref − θ) on servo lag × damped vehicle, weights
       ``study.inner`` scaled with U (bandwidth ∝ U like the instability); its integral
       action rejects a pitch-moment disturbance at the pitch level;
    3. outer H∞ depth loop θ_ref = sat(Ko(s)(r_f − z)) on the closed inner loop × depth
       kinematics (balanced truncation to ``outer_plant_order`` states), weights
       ``study.outer``; θ_ref is clipped at the pitch limit, so |θ| stays within 30°;
       its integral action removes the depth offset of the disturbance's heave force.

    The whole loop is then checked on the full linearisation (:func:`cascade_check`).
    """
    from ..base.validate import check_autopilot_speed

    speed = check_autopilot_speed(speed)  # before any synthesis: the weights scale with U
    return _study_design_cached(round(float(speed), 6), float(servo_tau), bool(box))


# --------------------------------------------------------------------------- factory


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


@lru_cache(maxsize=1)
def paper_controller():
    """The paper's H∞ controller K (eq. 18 weights, eq. 9 × eq. 11 plant at 1 m/s), control.StateSpace.

    The design of Section 5 with the defaults of ``data/weights.json`` (weights, speed and
    back-off), made from the general tools so that the vehicle layer needs nothing of the
    study; a test checks it against the study's ``hinf_design_for(paper_parameters())``.
    """
    import warnings

    from ..base.model import depth_plant
    from ..base.params import study_defaults
    from ..control.synthesis import hinf_design
    from ..control.weights import make_weights

    d = study_defaults()
    weights = make_weights(d["W1"], d["W2"], d["W3"], plant_relative_degree=3)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return hinf_design(depth_plant(speed=d["speed"]), weights, backoff=d["backoff"]).K


def load_controller_file(path):
    """(A, B, C, D) of a controller file written by ``python -m auvlib design --export``.

    Raises
    ------
    ParameterError
        ``autopilot: ...`` when the file cannot be read or is not such a controller.
    """
    from ..base.validate import _show

    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError, RecursionError) as e:
        why = " ".join(str(e).split())[:120] or type(e).__name__
        raise ParameterError(f"autopilot: cannot read {_show(str(path))}: {why}") from None
    if not isinstance(data, dict) or not all(k in data for k in "ABCD"):
        raise ParameterError(f"autopilot: {_show(str(path))} is not a controller file (keys A, B, C, D)")
    try:
        A, B, C, D = (np.atleast_2d(np.asarray(data[k], float)) for k in "ABCD")
    except (TypeError, ValueError):
        raise ParameterError(f"autopilot: {_show(str(path))}: A, B, C, D must be numeric matrices") from None
    n = A.shape[0] if A.size else 0
    if A.size == 0:
        A, B, C = np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0))
    ok = A.shape == (n, n) and B.shape == (n, 1) and C.shape == (1, n) and D.shape == (1, 1)
    if not ok:
        raise ParameterError(f"autopilot: {_show(str(path))}: A, B, C, D do not form a SISO controller")
    if not all(np.all(np.isfinite(M)) for M in (A, B, C, D)):
        raise ParameterError(f"autopilot: {_show(str(path))}: matrices must be finite")
    if n > 200:
        raise ParameterError(f"autopilot: {_show(str(path))}: controller order {n} exceeds 200")
    return A, B, C, D


def _default_fin_rate() -> float:
    """The REMUS 100 servo's rate limit (rad/s, ``data/remus100.json``)."""
    return math.radians(float(_remus().remus_data()["actuator"]["fin_rate_deg_s"]["value"]))


def _cascade_autopilot(d: StudyDesign, dt, method, anti_windup, fin, rate, pitch_limit_deg, trajectory_tau):
    """The run-time :class:`CascadeAutopilot` of a StudyDesign (see :func:`make_autopilot`)."""
    speed = d.speed
    st = autopilot_data()["study"]
    aw_in = float(st.get("aw_speed_inner", 0.5))
    aw_out = float(st.get("aw_speed_outer", 0.1))
    aw = "conditional" if anti_windup is None else (anti_windup or None)
    inner = DiscreteController(d.inner.K.A, d.inner.K.B, d.inner.K.C, d.inner.K.D, dt, method, aw, aw_in)
    zs = st.get("integral_zone_speed")
    zs = None if zs is None else float(zs)
    outer = DiscreteController(d.outer.K.A, d.outer.K.B, d.outer.K.C, d.outer.K.D, dt, method, aw, aw_out, zs)
    lim = d.pitch_limit if pitch_limit_deg is None else math.radians(pitch_limit_deg)
    tau = d.trajectory_tau if trajectory_tau is None else float(trajectory_tau)
    traj = ReferenceTrajectory(tau, d.trajectory_offset, dt)
    lo, hi = specified_speed_range()
    info = {
        "inner_gamma": d.inner.gamma,
        "outer_gamma": d.outer.gamma,
        "verified": d.verified,
        "linear_checks_passed": d.linear_checks_passed,
        "within_specified_speed_range": d.within_specified_speed_range,
        "specified_speed_min_m_s": lo,
        "specified_speed_max_m_s": hi,
        "box_designed": d.box_designed,
    }
    ff = d.descent_gain if st["trajectory"].get("feedforward", False) else None
    prl = d.pitch_ref_rate
    iz = st.get("integral_zone_m")
    iz = None if iz is None else float(iz) * speed
    zc = float(st.get("integral_zone_closing", 0.0)) * speed
    bd = st["box_design"]
    cascade = CascadeAutopilot(
        outer,
        inner,
        lim,
        fin,
        rate,
        traj,
        ff,
        dt,
        d.kq,
        info,
        prl,
        iz,
        speed,
        zc,
        zone_rate_window=float(bd["zone_rate_window_s"]) if d.box_designed else None,
        zone_rate_fraction=float(bd["zone_rate_fraction"]),
    )
    cascade.kind = "robust" if d.box_designed else "study"
    return cascade


def make_autopilot(
    kind="study",
    speed: float = 1.0,
    dt: float = 0.005,
    fin_limit_deg: float = 15.0,
    method: str | None = None,
    fin_rate_deg_s: float | None = None,
    servo_tau: float = 0.1,
    pitch_limit_deg: float | None = None,
    trajectory_tau: float | None = None,
    anti_windup: bool | None = None,
) -> Autopilot:
    """An autopilot ready for :func:`auvlib.vehicle.remus.simulate_depth_change`.

    Parameters
    ----------
    kind : str, Design or path
        ``"paper"``, ``"study"``, ``"pid"``, a :class:`auvlib.control.synthesis.Design`, or the path of
        a controller file (``design --export``); a Design or a file is run like the paper's
        controller (depth error in, clipped fin out).
    speed : float
        Forward speed U (m/s) the autopilot is scheduled for (the paper's ignores it).
    dt : float
        Call interval = sample time (s).
    fin_limit_deg : float
        The autopilot's own clip of the fin command (deg).
    method : str, optional
        ``"tustin"`` or ``"zoh"`` for the state-space controllers (default per kind:
        :func:`default_method`).
    fin_rate_deg_s : float, optional
        The servo's rate limit (deg/s) the study and PID autopilots respect; default the
        REMUS 100 servo's (``data/remus100.json``, 20 deg/s); ``inf`` for none.
    servo_tau : float
        Servo lag the study design includes (s).
    pitch_limit_deg, trajectory_tau : float, optional
        Override ``data/autopilot.json`` (pitch limit: study and pid; trajectory time
        constant: study, 0 = the raw step).
    anti_windup : None, False, "conditional" or "observer", optional
        Anti-windup scheme (:class:`DiscreteController`); ``None`` is the default per kind:
        none for a depth-error controller (paper, Design, file: "as it is"),
        ``"conditional"`` for the study's; ``False`` switches it off.
    """
    from ..base.validate import check_autopilot_speed, check_fin_limit_deg, check_sample_time

    # before any design, with the messages of ``simulate --speed`` and ``--fin-limit``
    speed = check_autopilot_speed(speed)
    dt = check_sample_time(dt)
    fin_limit_deg = check_fin_limit_deg(fin_limit_deg)
    fin = math.radians(float(fin_limit_deg))
    if fin_rate_deg_s is None:  # the REMUS 100 servo's default rate (data/remus100.json)
        rate = _default_fin_rate()
    else:
        rate = None if math.isinf(float(fin_rate_deg_s)) else math.radians(float(fin_rate_deg_s))
    if isinstance(kind, str) and kind in KINDS:
        m = method or default_method(kind)
        if kind == "paper":
            return DepthErrorAutopilot(paper_controller(), dt, m, fin, anti_windup, kind="paper")
        if kind == "pid":
            return PIDAutopilot(pid_gains(speed, pitch_limit_deg), dt, fin, rate)
        d = study_design(speed, servo_tau, box=kind == "robust")
        return _cascade_autopilot(d, dt, m, anti_windup, fin, rate, pitch_limit_deg, trajectory_tau)
    m = method or "zoh"
    if hasattr(kind, "K") and hasattr(kind, "method"):  # a Design
        return DepthErrorAutopilot(kind.K, dt, m, fin, anti_windup, kind=f"design:{kind.method}")
    if isinstance(kind, (str, bytes)) or hasattr(kind, "__fspath__"):
        K = load_controller_file(kind)
        return DepthErrorAutopilot(K, dt, m, fin, anti_windup, kind="file")
    raise ParameterError(f"autopilot: expected one of {', '.join(KINDS)}, a Design or a controller file, got {kind!r}")


# --------------------------------------------------------------------------- plots


# --------------------------------------------------------------------------- tables for the chapter


#: Columns of :func:`compare_autopilots` besides the inputs: step_metrics key → header with unit.
METRIC_COLUMNS = {
    "overshoot": "overshoot (%)",
    "settling_time": "settling 2 % (s)",
    "settling_lower_bound": "hard-over bound (s)",
    "max_pitch_deg": "max |θ| (deg)",
    "max_fin_deg": "max |δs| (deg)",
    "time_at_fin_limit_s": "time at fin limit (s)",
    "max_fin_rate_deg_s": "max fin rate (deg/s)",
    "depth_error_at_end": "depth error at end (m)",
    "steady_state_error": "steady-state error (m)",
    "diverged": "diverged",
}


def run_autopilot(
    kind,
    speed: float = 1.0,
    step: float = 10.0,
    duration: float = 300.0,
    fin_limit_deg: float = 15.0,
    disturbance: float = 0.0,
    disturbance_time: float = 0.0,
    noise_depth_sd: float = 0.0,
    seed=0,
    factors=None,
    dt: float = 0.005,
    method: str | None = None,
):
    """One nonlinear run: ``(DepthRun, step_metrics dict)`` of an autopilot on the REMUS 100.

    The autopilot is built by :func:`make_autopilot` for the vehicle's speed, fin limit and fin
    rate (the study and PID autopilots respect the servo's rate limit); ``factors`` perturb
    the vehicle (keys of :data:`auvlib.vehicle.remus.FACTOR_KEYS`), not the autopilot.
    """
    remus = _remus()
    veh = remus.Remus100(speed=speed, fin_limit_deg=fin_limit_deg, factors=factors)
    ap = make_autopilot(
        kind, speed=speed, dt=dt, fin_limit_deg=fin_limit_deg, fin_rate_deg_s=veh.fin_rate_deg_s, method=method
    )
    res = remus.simulate_depth_change(
        ap,
        vehicle=veh,
        step=step,
        duration=duration,
        dt=dt,
        disturbance=disturbance,
        disturbance_time=disturbance_time,
        noise_depth_sd=noise_depth_sd,
        seed=seed,
    )
    return res, remus.step_metrics(res)


def _metric_row(m: dict) -> dict:
    row = {}
    for k, label in METRIC_COLUMNS.items():
        v = m.get(k)
        if k == "overshoot" and v is not None:
            v = 100.0 * v
        row[label] = v
    return row


def compare_autopilots(kinds=("paper", "study", "pid"), speeds=(1.0, 2.5), steps=(1.0, 10.0), duration=300.0):
    """Step metrics of the autopilots on the nonlinear REMUS 100 (a DataFrame, one row per run).

    Columns: autopilot, speed U (m/s), step (m), then :data:`METRIC_COLUMNS` (overshoot in %
    of the step; the hard-over bound is :func:`auvlib.vehicle.remus.hard_over_bound`, the settling
    time no controller with the same fin can beat).
    """

    rows = []
    for U in speeds:
        for st in steps:
            for k in kinds:
                _, m = run_autopilot(k, speed=U, step=st, duration=duration)
                rows.append({"autopilot": str(k), "speed U (m/s)": float(U), "step (m)": float(st), **_metric_row(m)})
    return pd.DataFrame(rows)


def disturbance_table(kinds=("study", "pid", "paper"), speeds=(1.0, 2.5), moments=(0.5, 1.0), step=10.0):
    """Steady-state depth error under a constant pitch-moment disturbance present from t = 0 (DataFrame).

    ``steady-state error (cm)`` is the mean of r − z over the last 30 s of a 300-s run with a
    ``step``-m depth change (the disturbance acts during the manoeuvre and after it).
    """

    rows = []
    for U in speeds:
        for md in moments:
            for k in kinds:
                res, m = run_autopilot(k, speed=U, step=step, disturbance=md)
                e = res.reference - res.depth
                rows.append(
                    {
                        "autopilot": str(k),
                        "speed U (m/s)": float(U),
                        "moment M_d (N m)": float(md),
                        "steady-state error (cm)": 100.0 * m["steady_state_error"],
                        "max |error|, last 100 s (cm)": 100.0 * float(np.abs(e[-int(100 / res.dt) :]).max()),
                        "settling 2 % (s)": m["settling_time"],
                        "max |θ| (deg)": m["max_pitch_deg"],
                        "final fin (deg)": math.degrees(float(res.fin[-1])),
                    }
                )
    return pd.DataFrame(rows)


def noise_table(kinds=("study", "pid", "paper"), speeds=(1.0, 2.5), sd=0.01, duration=120.0, seed=1):
    """Fin activity caused by white depth-sensor noise of standard deviation ``sd`` (m), holding depth."""

    rows = []
    for U in speeds:
        for k in kinds:
            res, _ = run_autopilot(k, speed=U, step=0.0, duration=duration, noise_depth_sd=sd, seed=seed)
            rows.append(
                {
                    "autopilot": str(k),
                    "speed U (m/s)": float(U),
                    "depth noise sd (cm)": 100.0 * sd,
                    "fin RMS (deg)": math.degrees(float(np.sqrt(np.mean(res.fin**2)))),
                    "fin command RMS (deg)": math.degrees(float(np.sqrt(np.mean(res.fin_command**2)))),
                    "fin rate RMS (deg/s)": math.degrees(float(np.sqrt(np.mean(np.diff(res.fin) ** 2)))) / res.dt,
                    "depth RMS (cm)": 100.0 * float(np.std(res.depth)),
                    "diverged": bool(res.diverged),
                }
            )
    return pd.DataFrame(rows)


def _controllers(kind, speed, dt):
    """(label, A, B, C, D) of every state-space controller of ``kind`` (paper: one; study: two)."""
    if kind == "paper":
        K = paper_controller()
        return [("paper K (depth error → fin)", K.A, K.B, K.C, K.D)]
    d = study_design(speed)
    return [
        (f"study inner Ki, U = {speed:g} m/s", d.inner.K.A, d.inner.K.B, d.inner.K.C, d.inner.K.D),
        (f"study outer Ko, U = {speed:g} m/s", d.outer.K.A, d.outer.K.B, d.outer.K.C, d.outer.K.D),
    ]


def discretisation_error(A, B, C, D, dt: float, method: str, omega) -> np.ndarray:
    """|Kd(e^{jω dt}) − K(jω)| / |K(jω)| on the frequencies ω (rad/s)."""
    Kc = continuous_frequency_response(A, B, C, D, omega)
    Kd = discrete_frequency_response(*discretise(A, B, C, D, dt, method), dt, omega)
    return np.abs(Kd - Kc) / np.abs(Kc)


def sample_time_table(dt: float = 0.005, speeds=(1.0, 2.5)):
    """Sample time each controller needs, and the Tustin and ZOH errors at ``dt`` (DataFrame).

    Columns: the fastest controller pole, the sample time of :func:`required_sample_time`,
    |p|max·dt, and for both methods the largest relative frequency-response error up to
    1 rad/s and up to 10 rad/s (the loops cross over at 0.1–3 rad/s), and where the Tustin
    map sends the fastest pole (negative: a sign-alternating mode at 200 Hz).
    """

    rows = []
    lo, hi = np.logspace(-3, 0, 60), np.logspace(-3, 1, 80)
    items = _controllers("paper", 1.0, dt) + [c for U in speeds for c in _controllers("study", U, dt)]
    for label, A, B, C, D in items:
        A = np.atleast_2d(np.asarray(A, float))
        p = np.linalg.eigvals(A)
        fast = float(np.max(np.abs(p)))
        pf = p[np.argmax(np.abs(p))]
        row = {
            "controller": label,
            "order": A.shape[0],
            "fastest pole |p| (rad/s)": fast,
            "needed dt (s)": required_sample_time(A),
            "|p| dt at 200 Hz": fast * dt,
            "Tustin image of fastest pole": float(((1 + pf * dt / 2) / (1 - pf * dt / 2)).real),
        }
        for m in ("tustin", "zoh"):
            row[f"{m} error ≤ 1 rad/s (%)"] = 100.0 * float(discretisation_error(A, B, C, D, dt, m, lo).max())
            row[f"{m} error ≤ 10 rad/s (%)"] = 100.0 * float(discretisation_error(A, B, C, D, dt, m, hi).max())
        rows.append(row)
    return pd.DataFrame(rows)


def _factor_ranges() -> dict:
    """Relative ranges of the Section 6 box, by REMUS factor key (Mdelta, Mqdot, Mtheta)."""
    from ..uncertain.uncertainty import uncertainty_box

    box = uncertainty_box()
    return dict(zip(box.names, map(float, box.ranges), strict=True))


def box_vertices() -> list[dict]:
    """The 8 corners of the Section 6 box as REMUS factor dicts (``{"Mdelta": 0.8, ...}``)."""
    from ..uncertain.uncertainty import uncertainty_box

    box = uncertainty_box()
    return box.as_dicts(box.vertices())


def robust_stability_table(speeds=(1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 3.5, 4.0)):
    """Robust stability of the study autopilot over the uncertainty box, speed by speed (DataFrame).

    At each speed the autopilot designed for that speed is closed around the REMUS
    linearisation at the nominal point and at the 8 vertices of the Section 6 box
    (M_δs ±20 %, M_q̇ ±25 %, M_θ ±25 %): the largest closed-loop real part over the 9
    models (negative: all stable), the smallest fin-loop phase margin and the largest
    input-sensitivity peak; plus the verification of both syntheses.
    """

    rows = []
    for U in speeds:
        d = study_design(U)
        models = [None, *box_vertices()]
        absc, pms, sins = [], [], []
        for f in models:
            c = cascade_check(U, d.inner.K, d.outer.K, d.kq, d.servo_tau, f)
            absc.append(c["spectral_abscissa"])
            fm = fin_loop_margins(U, d.inner.K, d.outer.K, d.kq, d.servo_tau, f)
            pms.append(fm["phase_margin"])
            sins.append(fm["input_sensitivity_peak"])
        rows.append(
            {
                "speed U (m/s)": float(U),
                "inner γ": d.inner.gamma,
                "outer γ": d.outer.gamma,
                "syntheses verified": bool(d.inner_verification.ok and d.outer_verification.ok),
                "nominal spectral abscissa (1/s)": absc[0],
                "worst spectral abscissa over vertices (1/s)": max(absc[1:]),
                "all 9 models stable": bool(max(absc) < 0),
                "min fin-loop phase margin (deg)": min(pms),
                "max input-sensitivity peak": max(sins),
            }
        )
    return pd.DataFrame(rows)


def robust_nonlinear_table(speeds=(1.0, 2.5), step=10.0, kinds=("study",)):
    """Nonlinear runs at the nominal point and the 8 box vertices: worst metrics per speed (DataFrame)."""

    remus = _remus()
    rows = []
    for U in speeds:
        for k in kinds:
            ms = [run_autopilot(k, speed=U, step=step, factors=f)[1] for f in [None, *box_vertices()]]
            ms = [m for m in ms]
            rows.append(
                {
                    "autopilot": k,
                    "speed U (m/s)": float(U),
                    "step (m)": float(step),
                    "any diverged": any(m["diverged"] for m in ms),
                    "worst overshoot (%)": 100.0 * max(m["overshoot"] for m in ms),
                    "worst settling 2 % (s)": max(m["settling_time"] for m in ms),
                    "worst max |θ| (deg)": max(m["max_pitch_deg"] for m in ms),
                    "nominal hard-over bound (s)": remus.hard_over_bound(U, step),
                }
            )
    return pd.DataFrame(rows)


def depth_error_loop_check(K, speed: float, servo_tau: float = 0.1) -> dict:
    """A depth-error controller u = K (r − z) closed around the REMUS linearisation (with the servo lag).

    Returns the spectral abscissa (1/s), whether the small-signal loop is stable, and the
    fin command per metre of a reference step at t = 0⁺ (rad/m): the paper's controller asks
    for hundreds of radians, so on the real fin it runs saturated from the first millimetre.
    """
    import control as ct

    A, B, C = vehicle_linear_model(speed, servo_tau)
    G = ct.ss(A, B, C[0:1], 0)
    Ks = ct.ss(K)
    cl = ct.feedback(G * Ks, 1)
    ev = np.linalg.eigvals(cl.A)
    t = np.linspace(0.0, 2.0, 2001)
    u = np.squeeze(ct.step_response(ct.feedback(Ks, G), t).outputs)
    return {
        "spectral_abscissa": float(np.max(ev.real)),
        "stable": bool(np.max(ev.real) < 0),
        "peak_fin_per_m_rad": float(np.nanmax(np.abs(u))) if np.all(np.isfinite(u)) else math.inf,
    }


def verdict_band() -> float:
    """Relative band within which a requirement verdict is undecided (``data/autopilot.json``)."""
    from ..vehicle.autopilot import autopilot_data

    return float(autopilot_data()["verdict_band"]["relative"])
