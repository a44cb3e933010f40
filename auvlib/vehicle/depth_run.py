"""Depth changes of the nonlinear REMUS 100 under an autopilot, one run at a time.

:func:`simulate_depth_change` integrates the vehicle of :mod:`auvlib.vehicle.remus` with
its stern-plane servo under any object with ``reset``/``step`` (the autopilots of
:mod:`auvlib.vehicle.autopilot`); :func:`step_metrics` gives the figures of merit of a run
and :func:`hard_over_bound` the fastest any controller with the same fin could reach the
new depth.  :mod:`auvlib.vehicle.fleet` runs many vehicles at once.

Examples
--------
>>> from auvlib.vehicle import make_autopilot, simulate_depth_change, step_metrics
>>> run = simulate_depth_change(make_autopilot("study"), step=1.0, duration=30.0)
>>> m = step_metrics(run)
>>> m["diverged"], bool(m["overshoot"] < 0.05)  # overshoot: a fraction of the step
(False, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..base.errors import ParameterError
from ..base.validate import _finite_float, _show
from ..control.step import overshoot, peak_magnitude, settling_time, steady_error
from .remus import (
    _HARD_OVER_CACHE,
    _MAX_DURATION,
    _MAX_SAMPLES,
    _MAX_STEP_M,
    MAX_PITCH,
    SETTLING_BAND,
    Remus100,
    _make_stepper,
    _positive,
    _servo,
    remus_data,
)

__all__ = [
    "DepthRun",
    "hard_over_bound",
    "simulate_depth_change",
    "step_metrics",
]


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
        The run ended early: non-finite state or command, ``|θ| > 90°``, or the
        depth more than ``10·|step| + 100`` m from the reference.
    vehicle : Remus100
        The vehicle simulated (for :func:`step_metrics`'s hard-over bound).
    dt : float
        Step (s).

    Examples
    --------
    >>> from auvlib.vehicle import make_autopilot, simulate_depth_change
    >>> run = simulate_depth_change(make_autopilot("study"), step=1.0, duration=30.0)
    >>> run.t.shape == run.depth.shape == (6001,)
    True
    >>> float(run.reference[0]), bool(abs(run.depth[-1] - run.reference[-1]) < 0.1)
    (21.0, True)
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
    Any object with ``reset`` and ``step`` is an autopilot; a zero fin keeps the trim:

    >>> from auvlib.vehicle import make_autopilot, simulate_depth_change
    >>> class Hold:
    ...     def reset(self, depth, pitch): pass
    ...     def step(self, ref, z, th, q): return 0.0
    >>> run = simulate_depth_change(Hold(), step=0.0, duration=1.0)
    >>> float(abs(run.depth - 20.0).max())
    0.0

    The study's H∞ autopilot on a 1 m change:

    >>> run = simulate_depth_change(make_autopilot("study"), step=1.0, duration=30.0)
    >>> run.diverged, bool(abs(run.depth[-1] - 21.0) < 0.1)
    (False, True)
    >>> simulate_depth_change(object())
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: autopilot: needs methods reset(depth, pitch) and
    step(...), object has no reset()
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
        As in :class:`~auvlib.vehicle.remus.Remus100`.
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
    >>> from auvlib.vehicle import hard_over_bound
    >>> round(hard_over_bound(1.0, 10.0))  # s, a 10 m dive at 1 m/s with the 15° fin
    23
    >>> round(hard_over_bound(2.5, 10.0))
    6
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


def step_metrics(res: DepthRun) -> dict:
    """Figures of merit of a :class:`DepthRun`.

    Parameters
    ----------
    res : DepthRun
        A run of :func:`simulate_depth_change`.

    Returns
    -------
    dict
        ``max_fin_deg`` (largest fin angle in modulus), ``time_at_fin_limit_s`` (time
        with the fin within 0.1 % of its limit), ``max_fin_rate_deg_s``,
        ``max_pitch_deg`` (largest pitch in modulus), ``overshoot`` (largest excursion
        beyond the new depth, fraction of the step size, >= 0), ``settling_time`` (s;
        first time after which the depth stays within 2 % of the step size of the
        reference; ``inf`` if it never does or the run diverged),
        ``settling_lower_bound`` (:func:`hard_over_bound` of the same vehicle and step),
        ``depth_error_at_end`` (reference − depth at the end, m), ``steady_state_error``
        (mean of reference − depth over the last 10 % of the run, m), ``diverged``.
        With ``step == 0`` the step-relative entries (overshoot, settling, bound) are
        ``None``.

    Notes
    -----
    Overshoot, settling time and steady error are those of :mod:`auvlib.control.step`, relative
    to the depth change ``step`` (the reference is an absolute depth) and in its direction, with
    ``nonfinite="compare"``; ``auvlib.vehicle.fleet_kernel`` accumulates the same definitions
    on the fly and is tested against this function.

    Examples
    --------
    A 10 m dive at 1 m/s: the study autopilot settles within 10 s of the hard-over bound.

    >>> from auvlib.vehicle import make_autopilot, simulate_depth_change, step_metrics
    >>> m = step_metrics(
    ...     simulate_depth_change(make_autopilot("study"), step=10.0, duration=40.0)
    ... )
    >>> (
    ...     round(m["settling_lower_bound"]),
    ...     bool(m["settling_time"] < m["settling_lower_bound"] + 10.0),
    ... )
    (23, True)
    >>> bool(m["max_fin_deg"] <= 15.0)
    True
    """
    t, z, r = res.t, res.depth, res.reference
    n = len(t)
    dt = res.dt if n < 2 else float(t[1] - t[0])
    lim = res.fin_limit
    fin = np.abs(res.fin)
    out = {
        "max_fin_deg": float(np.degrees(fin.max())),
        "time_at_fin_limit_s": float(np.count_nonzero(fin >= lim * (1 - 1e-3)) * dt),
        "max_fin_rate_deg_s": float(np.degrees(np.abs(np.diff(res.fin)).max() / dt)) if n > 1 else 0.0,
        "max_pitch_deg": float(np.degrees(peak_magnitude(res.pitch))),
        "depth_error_at_end": float(r[-1] - z[-1]),
        "steady_state_error": float(steady_error(z, r)),
        "diverged": bool(res.diverged),
    }
    if res.step == 0:
        out.update(overshoot=None, settling_time=None, settling_lower_bound=None)
        return out
    # relative to the depth change, not to the reference (an absolute depth), in its direction
    s = abs(res.step)
    sgn = math.copysign(1.0, res.step)
    out["overshoot"] = float(overshoot(z, r, s, sgn, nonfinite="compare"))
    ts = float(settling_time(t, z, r, SETTLING_BAND * s, nonfinite="compare"))
    out["settling_time"] = math.inf if res.diverged else ts  # a diverged run never settles
    veh = res.vehicle if res.vehicle is not None else Remus100(speed=res.speed)
    out["settling_lower_bound"] = hard_over_bound(veh, res.step, dt=dt)
    return out
