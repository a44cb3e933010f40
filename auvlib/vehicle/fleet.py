"""Batched nonlinear runs of the REMUS 100 depth plane under one autopilot design (numba kernels).

:func:`simulate_fleet` runs N vehicles (each with its own coefficients, servo lag,
fin limit and fin rate: a Monte Carlo sample of :class:`auvlib.vehicle.remus.Remus100`)
under one autopilot design of :func:`auvlib.vehicle.autopilot.make_autopilot` (``"study"``
or ``"pid"``), and returns the figures of merit of :func:`auvlib.vehicle.depth_run.step_metrics`
for each.  It is :func:`auvlib.vehicle.depth_run.simulate_depth_change` (noise free, with the
optional pitch-moment disturbance), the autopilot's ``step`` and ``step_metrics``,
compiled: the same operations in the same order, on chunks of eight vehicles run in
lockstep (one chunk per parallel loop iteration, the time loop inside), the metrics
accumulated on the fly (running maxima, the last sample outside the settling band, a
ring buffer of the last 10 % of the depth error), so that 1 000 runs of 60 000 steps
need no 60 000-long arrays unless ``record_every`` asks for the trajectories.

:func:`hard_over_bounds` is :func:`auvlib.vehicle.depth_run.hard_over_bound` for many vehicles.

Notes
-----
**Why the kernel copies OpenBLAS's summation order.**  The study autopilot's
:class:`~auvlib.vehicle.controllers.DiscreteController` computes ``Cd x + Dd y`` and
``[Ad Bd] [x; y]`` with numpy, i.e. with OpenBLAS ``ddot`` and ``dgemv``.  Its
conditional anti-windup holds the slow states when ``excess = u − u_applied`` is
nonzero and the slow update pushes the same way.  The inner loop is told
``(u + kq q) − kq q``, which differs from ``u`` by a rounding error in 46 % of the
samples of a 10 m dive at 1 m/s (the fin is at its angle or rate limit in few of
them), so the hold is mostly decided by the sign of a rounding error.  A controller
that sums the same products in another order therefore takes other holds, and the
10 m dive at 1 m/s ends up 3 mm (0.6 mrad of pitch) away from the one-by-one run.
To agree to round-off the kernels use the order and the fused multiply-adds of
OpenBLAS's x86-64 kernels for these small products (``dgemv_t`` of
Haswell/Zen/SkylakeX: four interleaved partial sums with FMA in its 4×4 block, two
and four without FMA in its 4×2 and 4×1 blocks, the last 1–3 elements in C
contracted to FMAs; ``ddot`` below 16 elements: one FMA per element).
:func:`matches_numpy_products` says whether this machine's numpy computes exactly
that (with another BLAS the runs agree only to the millimetres that separate two
BLAS builds).  The PID autopilot is scalar Python arithmetic, reproduced as written.

The mean of the last 10 % of the depth error (``steady_state_error``) is summed
pairwise as numpy's ``mean`` does, so that it too is the same number.

The kernels are compiled on first use and cached by numba next to the source
(``cache=True``): the first call on a fresh checkout compiles for about a minute.

Examples
--------
A Monte Carlo of the coefficient box under the study autopilot:

>>> from auvlib.vehicle import make_autopilot, simulate_fleet
>>> from auvlib.vehicle.coefficient_box import remus_box
>>> box = remus_box()
>>> vehicles = [box.vehicle(s, speed=1.0) for s in box.samples(4)]
>>> run = simulate_fleet(make_autopilot("study"), vehicles, step=1.0, duration=30.0)
>>> len(run), run.diverged.tolist()
(4, [False, False, False, False])
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numba.core import config as numba_config

from ..base.errors import ParameterError
from ..base.validate import _show
from .controllers import CascadeAutopilot, PIDAutopilot, ReferenceTrajectory
from .depth_run import _check_run
from .discrete import DiscreteController
from .fleet_blas import _DDOT_SCALAR, _NBMAX, _dot_lanes, _gemv_lanes
from .fleet_kernel import (
    _C_N,
    _C_NB,
    _MAX_RECORD,
    _P_DT,
    _P_DU,
    _P_FLIM,
    _P_HAS_RATE,
    _P_KD,
    _P_KI,
    _P_KP,
    _P_KZ,
    _P_KZI,
    _P_PLIM,
    _P_TT,
    _PID,
    _S_DTH,
    _S_DU,
    _S_FF,
    _S_FIN_LIMIT,
    _S_HAS_PRL,
    _S_HAS_RATE,
    _S_HAS_ZONE,
    _S_KQ,
    _S_PITCH_LIMIT,
    _S_SPEED,
    _S_TA,
    _S_TDT,
    _S_TOFF,
    _S_TRAJ,
    _S_ZCLOSE,
    _S_ZONE,
    _S_ZRATE_N,
    _S_ZRATE_SPEED,
    _S_ZRATE_T,
    _STUDY,
    _hard_over_fleet,
    _run_fleet,
)
from .remus import _MAX_SAMPLES, _MAX_STEP_M, MAX_PITCH, SETTLING_BAND, Remus100, _finite_float, _positive

#: The metrics of :func:`auvlib.vehicle.depth_run.step_metrics`, in its order; FleetRun has one array per key.
METRIC_KEYS = tuple(
    "max_fin_deg time_at_fin_limit_s max_fin_rate_deg_s max_pitch_deg depth_error_at_end steady_state_error "
    "diverged overshoot settling_time settling_lower_bound".split()
)

__all__ = ["METRIC_KEYS", "FleetRun", "hard_over_bounds", "matches_numpy_products", "simulate_fleet"]

# --------------------------------------------------------------------------- inputs


def _check_vehicles(vehicles) -> list[Remus100]:
    if isinstance(vehicles, Remus100) or not isinstance(vehicles, Sequence) or isinstance(vehicles, (str, bytes)):
        raise ParameterError(f"vehicles: expected a sequence of Remus100 (one per run), got {_show(vehicles)}")
    if len(vehicles) == 0:
        raise ParameterError("vehicles: expected at least one Remus100, got an empty sequence")
    for j, v in enumerate(vehicles):
        if not isinstance(v, Remus100):
            raise ParameterError(f"vehicles[{j}]: expected a Remus100, got {_show(v)}")
    return list(vehicles)


def _vehicle_arrays(vehicles, dt):
    """Coefficients and servo constants of each vehicle, computed as simulate_depth_change does."""
    C = np.array([v._c for v in vehicles], dtype=float).reshape(len(vehicles), 18)
    lim = np.array([v.fin_limit for v in vehicles])
    alpha = np.array([1.0 if v.servo_tau == 0 else -math.expm1(-dt / v.servo_tau) for v in vehicles])
    dmax = np.array([v.fin_rate * dt for v in vehicles])
    return C, lim, alpha, dmax


def _unmodified(obj, cls, *names) -> bool:
    """obj's methods ``names`` are those of ``cls`` (neither a subclass nor the instance replaces them)."""
    return isinstance(obj, cls) and all(
        getattr(type(obj), nm) is getattr(cls, nm) and nm not in vars(obj) for nm in names
    )


def _row_kinds(nrow: int) -> np.ndarray:
    """Block kernel of each row in dgemv_t: 4×4 blocks first, then a 4×2 and a 4×1 block."""
    kinds = np.zeros(nrow, dtype=np.int64)
    j = 4 * (nrow >> 2)
    if nrow & 2:
        kinds[j : j + 2] = 1
        j += 2
    if nrow & 1:
        kinds[j] = 2
    return kinds


def _controller_arrays(ctrl, where: str):
    if not _unmodified(ctrl, DiscreteController, "output", "update", "reset"):
        raise ParameterError(f"autopilot: {where} must be an auvlib.vehicle.DiscreteController, got {_show(ctrl)}")
    M = np.ascontiguousarray(np.hstack([ctrl.Ad, ctrl.Bd]), dtype=float)
    G = np.ascontiguousarray(np.hstack([ctrl.Cd, ctrl.Dd])[0], dtype=float)
    n, cols = M.shape[0], G.shape[0]
    if cols >= _NBMAX:
        raise ParameterError(f"autopilot: {where} has {n} states, more than the fleet kernel's {_NBMAX - 2}")
    k = int(ctrl.n_slow)
    cds = np.ascontiguousarray(ctrl.Cd_slow, dtype=float) if k else np.zeros(1)
    has_L = ctrl.L is not None
    L = np.ascontiguousarray(ctrl.L, dtype=float) if has_L else np.zeros(1)
    ci = np.array([n, cols, cols - (cols & 3), k, int(ctrl.n_zone), int(has_L)], dtype=np.int64)
    if n == 0:
        M = np.zeros((0, cols))
    return M, G, _row_kinds(n), ci, cds, L


#: Placeholder controller arrays for the PID autopilot (the kernel's arguments have fixed types).
_EMPTY_CTRL = (
    np.zeros((0, 1)),
    np.zeros(1),
    np.zeros(0, dtype=np.int64),
    np.zeros(6, dtype=np.int64),
    np.zeros(1),
    np.zeros(1),
)


def _design(autopilot, dt):
    """(kind, float parameters, outer controller arrays, inner controller arrays) of an autopilot object."""
    if _unmodified(autopilot, CascadeAutopilot, "step", "reset", "_in_manoeuvre"):
        ap = autopilot
        tr = ap.trajectory
        if tr is None:
            mode, toff, ta, tdt = 0.0, 0.0, 0.0, 1.0
        elif _unmodified(tr, ReferenceTrajectory, "__call__", "reset"):
            mode, toff, ta, tdt = (1.0 if tr.tau <= 0 else 2.0), tr.offset, tr.a, tr.dt
        else:
            raise ParameterError(
                f"autopilot: trajectory must be an auvlib.vehicle.ReferenceTrajectory, got {_show(tr)}"
            )
        p = np.zeros(19)
        p[_S_PITCH_LIMIT], p[_S_FIN_LIMIT] = ap.pitch_limit, ap.fin_limit
        if ap.fin_rate is not None:
            p[_S_HAS_RATE], p[_S_DU] = 1.0, ap.fin_rate * ap.dt
        p[_S_KQ], p[_S_FF] = ap.kq, ap.ff
        if ap.pitch_rate_limit is not None:
            p[_S_HAS_PRL], p[_S_DTH] = 1.0, ap.pitch_rate_limit * ap.dt
        p[_S_TRAJ], p[_S_TOFF], p[_S_TA], p[_S_TDT] = mode, toff, ta, tdt
        if ap.integral_zone is not None:
            p[_S_HAS_ZONE], p[_S_ZONE] = 1.0, ap.integral_zone
        p[_S_SPEED], p[_S_ZCLOSE] = ap.speed, ap.zone_closing_speed
        if ap.zone_rate_samples is not None:
            p[_S_ZRATE_N], p[_S_ZRATE_T] = ap.zone_rate_samples, ap.zone_rate_time
            p[_S_ZRATE_SPEED] = ap.zone_rate_speed
        return _STUDY, p, _controller_arrays(ap.outer, "outer"), _controller_arrays(ap.inner, "inner")
    if _unmodified(autopilot, PIDAutopilot, "step", "reset"):
        g = autopilot.g
        p = np.zeros(11)
        p[_P_KZ], p[_P_KZI], p[_P_KP], p[_P_KD], p[_P_KI] = g.kz, g.kzi, g.kp, g.kd, g.ki
        p[_P_TT], p[_P_PLIM] = g.tracking_time, g.pitch_limit
        p[_P_FLIM], p[_P_DT] = autopilot.fin_limit, autopilot.dt
        if autopilot.fin_rate is not None:
            p[_P_HAS_RATE], p[_P_DU] = 1.0, autopilot.fin_rate * autopilot.dt
        return _PID, p, _EMPTY_CTRL, _EMPTY_CTRL
    raise ParameterError(
        "autopilot: expected a study (CascadeAutopilot) or pid (PIDAutopilot) autopilot of "
        f"auvlib.vehicle.autopilot.make_autopilot, got {_show(autopilot)}"
    )


def _check_record_every(record_every, n: int, runs: int):
    if record_every is None:
        return None
    if isinstance(record_every, bool) or not isinstance(record_every, (int, np.integer)) or record_every < 1:
        raise ParameterError(f"record_every: expected None or a whole number >= 1, got {_show(record_every)}")
    k = int(record_every)
    if runs * (n // k + 1) > _MAX_RECORD:
        raise ParameterError(
            f"record_every: {runs} runs × {n // k + 1} samples is more than {_MAX_RECORD:g}; record less often"
        )
    return k


def _hard_over_steps(vehicles, step, dt, max_time):
    """Steps of the hard-over run of each vehicle (hard_over_bound's default max_time 60 + 50·|step|/U)."""
    if max_time is None:
        t_max = [60.0 + 50.0 * abs(step) / v.speed for v in vehicles]
    else:
        t_max = [_positive(max_time, "max_time", "a time in s")] * len(vehicles)
    if max(t_max) / dt > _MAX_SAMPLES:
        raise ParameterError(f"max_time: {max(t_max):g} s at dt = {dt:g} s is more than {_MAX_SAMPLES:g} steps")
    return np.array([int(math.ceil(t / dt)) for t in t_max], dtype=np.int64)


# --------------------------------------------------------------------------- public


def hard_over_bounds(vehicles, step: float, dt: float = 0.005, max_time: float | None = None) -> np.ndarray:
    """:func:`auvlib.vehicle.depth_run.hard_over_bound` of each vehicle for one depth change, in one compiled pass.

    Parameters
    ----------
    vehicles : sequence of Remus100
        The vehicles (each with its own coefficients, fin limit, servo lag and rate).
    step : float
        Depth change (m), nonzero.
    dt : float
        Integration step (s).
    max_time : float, optional
        Give up after this time (s); default ``60 + 50·|step|/U`` per vehicle, as
        :func:`~auvlib.vehicle.depth_run.hard_over_bound`.

    Returns
    -------
    numpy.ndarray
        Time (s) to first reach the 2 % band with the fin hard over, one per vehicle;
        ``inf`` where the band is not reached within ``max_time``.  The same numbers
        as ``hard_over_bound(vehicle, step, dt=dt, max_time=max_time)``.

    Raises
    ------
    ParameterError
        An empty or non-Remus100 ``vehicles``, a zero or non-finite ``step``, a bad
        ``dt`` or ``max_time``.

    Examples
    --------
    >>> from auvlib.vehicle import Remus100, hard_over_bound, hard_over_bounds
    >>> bounds = hard_over_bounds([Remus100(1.0), Remus100(2.5)], 10.0)
    >>> [round(t) for t in bounds]
    [23, 6]
    >>> bool(abs(bounds[0] - hard_over_bound(1.0, 10.0)) < 1e-9)
    True
    """
    vehicles = _check_vehicles(vehicles)
    step = _finite_float(step, "step", "a depth change in m")
    if step == 0 or abs(step) > _MAX_STEP_M:
        raise ParameterError(f"step: must be nonzero and at most {_MAX_STEP_M:g} m in size, got {step:g}")
    dt = _positive(dt, "dt", "a time step in s", upper=1.0)
    n_v = _hard_over_steps(vehicles, step, dt, max_time)
    out = np.empty(len(vehicles))
    # the band and the pitch hold are passed, not read as globals, so a cached kernel cannot keep stale values
    _hard_over_fleet(_vehicle_arrays(vehicles, dt), n_v, step, dt, SETTLING_BAND * abs(step), MAX_PITCH, out)
    return out


@dataclass
class FleetRun:
    """Result of :func:`simulate_fleet`: one entry per vehicle in every array (SI units).

    Attributes
    ----------
    overshoot, settling_time, settling_lower_bound : numpy.ndarray
        As in :func:`auvlib.vehicle.depth_run.step_metrics` (fraction of the step size; s,
        ``inf`` if not settled or diverged; the hard-over bound, s); ``nan`` for
        ``step == 0``.
    max_pitch_deg, max_fin_deg, max_fin_rate_deg_s, time_at_fin_limit_s : numpy.ndarray
        Largest pitch and fin angle in modulus (deg), largest fin rate (deg/s), time with
        the fin within 0.1 % of the vehicle's fin limit (s).
    fin_limit_after_band_s : numpy.ndarray
        Time at the fin limit after the depth first entered the 2 % band (s): a fin driven back
        to its limit once the vehicle has arrived is wound-up integral action (``nan`` for
        ``step == 0``).  Not a metric of :func:`auvlib.vehicle.depth_run.step_metrics`.
    steady_state_error, depth_error_at_end : numpy.ndarray
        Mean of reference − depth over the last 10 % of the recorded samples, and its
        last value (m).
    diverged : numpy.ndarray of bool
        The run stopped early (its metrics are those of the shortened record).
    samples : numpy.ndarray of int
        Recorded samples of each run (``n_steps + 1`` unless it diverged).
    step, duration, dt, initial_depth : float
        The run's arguments.
    t : numpy.ndarray or None
        Times (s) of the recorded trajectories (with ``record_every``).
    depth, pitch, fin : numpy.ndarray or None
        (N, len(t)) depth (m), pitch and fin angle (rad) every ``record_every`` samples;
        ``nan`` after a diverged run's end.
    record_every : int or None
        The recording interval in samples (``None``: no trajectories).

    Examples
    --------
    >>> from auvlib.vehicle import Remus100, make_autopilot, simulate_fleet
    >>> vehicles = [Remus100(1.0), Remus100(1.0, factors={"Mdelta": 0.8})]
    >>> run = simulate_fleet(
    ...     make_autopilot("study"), vehicles, step=1.0, duration=30.0, record_every=200
    ... )
    >>> run.t.shape, run.depth.shape  # every 200 samples: once a second
    ((31,), (2, 31))
    >>> bool(run.overshoot.max() < 0.05)
    True
    >>> sorted(run.metrics()[0]) == sorted(run.metrics()[1])
    True
    """

    overshoot: np.ndarray
    settling_time: np.ndarray
    settling_lower_bound: np.ndarray
    max_pitch_deg: np.ndarray
    max_fin_deg: np.ndarray
    max_fin_rate_deg_s: np.ndarray
    time_at_fin_limit_s: np.ndarray
    fin_limit_after_band_s: np.ndarray
    steady_state_error: np.ndarray
    depth_error_at_end: np.ndarray
    diverged: np.ndarray
    samples: np.ndarray
    step: float
    duration: float
    dt: float
    initial_depth: float
    t: np.ndarray | None = None
    depth: np.ndarray | None = None
    pitch: np.ndarray | None = None
    fin: np.ndarray | None = None
    record_every: int | None = None

    def __len__(self) -> int:
        """Number of runs N."""
        return int(self.diverged.shape[0])

    def metrics(self) -> list[dict]:
        """One dict per run with the keys and types of :func:`auvlib.vehicle.depth_run.step_metrics`.

        With ``step == 0`` the step-relative entries are ``None``, as there.

        Returns
        -------
        list of dict
            Keys :data:`~auvlib.vehicle.fleet.METRIC_KEYS`.
        """
        rows = []
        for j in range(len(self)):
            row = {}
            for key in METRIC_KEYS:
                v = getattr(self, key)[j]
                if key == "diverged":
                    row[key] = bool(v)
                elif self.step == 0 and key in ("overshoot", "settling_time", "settling_lower_bound"):
                    row[key] = None
                else:
                    row[key] = float(v)
            rows.append(row)
        return rows


def simulate_fleet(
    autopilot,
    vehicles,
    step: float = 10.0,
    duration: float = 300.0,
    dt: float = 0.005,
    initial_depth: float = 20.0,
    disturbance: float = 0.0,
    disturbance_time: float = 0.0,
    record_every: int | None = None,
) -> FleetRun:
    """Depth change of many REMUS 100 vehicles under one autopilot design, compiled and in parallel.

    Each run is :func:`auvlib.vehicle.depth_run.simulate_depth_change` with that vehicle, a fresh
    copy of ``autopilot`` (reset at the initial depth) and no sensor noise, followed
    by :func:`auvlib.vehicle.depth_run.step_metrics`; the results agree with those one-by-one
    runs to round-off (see the module notes for the one condition).

    Parameters
    ----------
    autopilot : CascadeAutopilot or PIDAutopilot
        A ``"study"`` or ``"pid"`` autopilot of :func:`auvlib.vehicle.autopilot.make_autopilot`;
        its matrices, gains and limits are read from it (it is not modified), and its
        ``dt`` must be ``dt``.
    vehicles : sequence of Remus100
        One vehicle per run; each its own coefficients, fin limit, servo lag and rate.
    step, duration, dt, initial_depth, disturbance, disturbance_time : float
        As in :func:`auvlib.vehicle.depth_run.simulate_depth_change` (m, s, s, m, N m, s).
    record_every : int, optional
        Also keep depth, pitch and fin every ``record_every`` samples (1: all).

    Returns
    -------
    FleetRun
        Per-run metrics (and trajectories); :meth:`FleetRun.metrics` gives the dicts of
        ``step_metrics``.

    Raises
    ------
    ParameterError
        (a ``ValueError``) before any simulation, for an unsupported autopilot or one
        built for another ``dt``, an empty ``vehicles`` or an entry that is no
        Remus100, a bad step, duration, dt, depth, disturbance or ``record_every``.

    Examples
    --------
    The fleet's runs are the one-by-one runs:

    >>> from auvlib.vehicle import (
    ...     Remus100,
    ...     make_autopilot,
    ...     simulate_depth_change,
    ...     simulate_fleet,
    ...     step_metrics,
    ... )
    >>> ap = make_autopilot("pid", speed=1.0, dt=0.005)
    >>> run = simulate_fleet(
    ...     ap, [Remus100(1.0), Remus100(1.0, servo_tau=0.2)], step=1.0, duration=60.0
    ... )
    >>> run.diverged.tolist()
    [False, False]
    >>> one = step_metrics(
    ...     simulate_depth_change(ap, Remus100(1.0), step=1.0, duration=60.0)
    ... )
    >>> bool(abs(run.max_pitch_deg[0] - one["max_pitch_deg"]) < 1e-3)
    True
    """
    vehicles = _check_vehicles(vehicles)
    step, duration, dt, z0, dist, t_d, _ = _check_run(
        step, duration, dt, initial_depth, disturbance, disturbance_time, {}
    )
    ap_dt = getattr(autopilot, "dt", None)
    kind, p, outer, inner = _design(autopilot, dt)
    if ap_dt != dt:
        raise ParameterError(f"dt: the autopilot was built for dt = {_show(ap_dt)} s, the run has dt = {dt:g} s")
    n = int(round(duration / dt))
    every = _check_record_every(record_every, n, len(vehicles))
    bounds = hard_over_bounds(vehicles, step, dt=dt) if step != 0 else np.full(len(vehicles), np.nan)

    N = len(vehicles)
    C, lim, alpha, dmax = _vehicle_arrays(vehicles, dt)
    veh = (C, lim, alpha, dmax, lim * (1 - 1e-3))  # the last: step_metrics's "at the fin limit"
    k_dist = int(math.ceil(t_d / dt - 1e-9))  # first step with the disturbance on
    s = abs(step)
    rs = np.array(
        [z0, z0 + step, dt, dist, 10.0 * abs(step) + 100.0, math.copysign(1.0, step), SETTLING_BAND * s, MAX_PITCH]
    )
    ri = np.array([n, k_dist, 1 if every is None else every], dtype=np.int64)
    m_rec = 0 if every is None else n // every + 1
    rec = (np.full((N, m_rec), np.nan), np.full((N, m_rec), np.nan), np.full((N, m_rec), np.nan))
    out_f = np.empty((N, 7))
    out_i = np.empty((N, 4), dtype=np.int64)
    _run_fleet(kind, p, outer, inner, veh, rs, ri, rec, out_f, out_i)
    with np.errstate(invalid="ignore", divide="ignore"):
        overshoot = np.maximum(0.0, out_f[:, 5] / s) if step != 0 else np.full(N, np.nan)
    return FleetRun(
        overshoot=overshoot,
        settling_time=out_f[:, 6].copy() if step != 0 else np.full(N, np.nan),
        settling_lower_bound=bounds,
        max_pitch_deg=np.degrees(out_f[:, 2]),
        max_fin_deg=np.degrees(out_f[:, 0]),
        max_fin_rate_deg_s=np.where(out_i[:, 1] > 1, np.degrees(out_f[:, 1] / dt), 0.0),
        time_at_fin_limit_s=out_i[:, 0] * dt,
        fin_limit_after_band_s=out_i[:, 3] * dt if step != 0 else np.full(N, np.nan),
        steady_state_error=out_f[:, 4].copy(),
        depth_error_at_end=out_f[:, 3].copy(),
        diverged=out_i[:, 2].astype(bool),
        samples=out_i[:, 1].copy(),
        step=step,
        duration=duration,
        dt=dt,
        initial_depth=z0,
        t=None if every is None else np.arange(0, n + 1, every) * dt,
        depth=rec[0] if every is not None else None,
        pitch=rec[1] if every is not None else None,
        fin=rec[2] if every is not None else None,
        record_every=every,
    )


def matches_numpy_products(autopilot=None, trials: int = 200, seed: int = 0) -> bool:
    """Whether the fleet kernel's arithmetic is the one-by-one run's on this machine.

    The study autopilot's runs agree with the one-by-one runs to round-off only if
    ``G @ xy`` and ``M @ xy`` (OpenBLAS ``ddot``/``dgemv``) sum in the kernel's order
    (see the module notes).  This compares both on random vectors with the autopilot's
    own matrices.  It is also false where numba uses Intel SVML, whose vectorised sine
    and cosine are not libm's.

    Parameters
    ----------
    autopilot : CascadeAutopilot, optional
        Default: ``make_autopilot("study", 1.0)``.  A PID autopilot has no products.
    trials : int
        Random vectors per product.
    seed : int
        Seed of the random vectors.

    Returns
    -------
    bool
        True where the study autopilot's fleet runs are the one-by-one runs to round-off;
        it depends on the BLAS and the CPU, not on the autopilot's numbers.

    Raises
    ------
    ParameterError
        For an autopilot that is neither a study nor a PID autopilot.

    Examples
    --------
    >>> from auvlib.vehicle import matches_numpy_products
    >>> isinstance(matches_numpy_products(), bool)  # True or False depends on the machine
    True
    """
    if autopilot is None:
        from .autopilot import make_autopilot

        autopilot = make_autopilot("study", 1.0)
    kind, _p, outer, inner = _design(autopilot, getattr(autopilot, "dt", 0.005))
    if numba_config.USING_SVML:
        return False
    if kind == _PID:
        return True
    rng = np.random.default_rng(seed)
    for M, G, kinds, ci, _cds, _L in (outer, inner):
        n, cols = int(ci[_C_N]), G.shape[0]
        if cols >= _DDOT_SCALAR:
            return False
        # the random vectors as the lanes of the kernel's products, each against numpy's own product
        XY = rng.normal(size=(cols, trials)) * 10.0 ** rng.integers(-6, 3, size=(cols, trials))
        dots = np.empty(trials)
        _dot_lanes(G, XY, dots)
        X = np.empty((max(n, 1), trials))
        if n:
            _gemv_lanes(M, XY, X, kinds, ci[_C_NB])
        out = np.empty(n)
        for t in range(trials):
            xy = np.ascontiguousarray(XY[:, t])
            if float(G @ xy) != dots[t]:
                return False
            if n:
                np.dot(M, xy, out=out)
                if not np.array_equal(out, X[:n, t]):
                    return False
    return True
