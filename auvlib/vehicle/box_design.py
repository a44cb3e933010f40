"""The box design of the study autopilot: its rate damper chosen over the REMUS coefficient box.

The ``"robust"`` autopilot (:func:`auvlib.vehicle.hinf_autopilot.study_design` with
``box=True``) keeps the two H∞ loops of the study design but picks the rate-damper gain and
the pitch-reference rate limit so that the linear cascade is stable, with a margin, at
every controllable corner of the coefficient box of :mod:`auvlib.vehicle.coefficient_box`
(:func:`box_stability`, :func:`box_input_sensitivity`), and the nonlinear runs on a design
set of vehicles (:func:`box_design_vehicles`) miss the specification least.

Examples
--------
>>> from auvlib.vehicle import box_vehicles
>>> len(box_vehicles(1.0)), len(box_vehicles(1.0, "controllable"))
(512, 384)
"""

from __future__ import annotations

import math
from dataclasses import replace
from functools import lru_cache

import numpy as np

from ..control.frequency import frequency_response
from . import remus_linear
from .cascade import (
    _cascade_matrices,
    vehicle_linear_model,
)
from .hinf_autopilot import (
    StudyDesign,
    _assemble_design,
    _cascade_autopilot,
    _design_loops,
)
from .specification import (
    _default_fin_rate,
    autopilot_data,
    default_method,
    settling_cap,
)


def box_vehicles(speed: float, which: str = "vertices") -> list:
    """The REMUS 100 vehicles of the coefficient box (:mod:`auvlib.vehicle.coefficient_box`) at scheduled ``speed``.

    Parameters
    ----------
    speed : float
        Speed (m/s) the autopilot is scheduled for (each corner flies at its own
        ``speed_factor`` times it).
    which : str
        ``"vertices"`` (the 512 corners) or ``"controllable"`` (the corners whose fin
        still dives the vehicle in steady state,
        :func:`auvlib.vehicle.remus_linear.depth_rate_per_fin` > 0).

    Returns
    -------
    list of Remus100
        In the order of ``RemusBox.vertices``.

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    >>> from auvlib.vehicle import box_vehicles
    >>> vehicles = box_vehicles(1.0, "controllable")
    >>> len(vehicles), type(vehicles[0]).__name__
    (384, 'Remus100')
    """
    from .coefficient_box import remus_box

    box = remus_box()
    vehicles = [box.vehicle(s, speed) for s in box.vertices()]
    if which == "controllable":
        vehicles = [v for v in vehicles if not remus_linear.control_reversed(v)]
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
    """Spectral abscissa (1/s) of the linear cascade on each vehicle of the box.

    Parameters
    ----------
    speed : float
        Scheduled speed (m/s).
    inner_K, outer_K : control.StateSpace
        Pitch and depth controllers.
    kq : float
        Rate-damper gain (rad per rad/s).
    servo_tau : float
        Unused: each vehicle brings its own servo lag.
    vehicles : sequence of Remus100, optional
        Default: the controllable corners (:func:`box_vehicles`), whose models are
        computed once per speed.

    Returns
    -------
    numpy.ndarray
        One abscissa per vehicle; negative: that loop is stable.

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    On Prestero's vehicle it is :func:`~auvlib.vehicle.cascade.cascade_check`'s:

    >>> from auvlib.vehicle import Remus100, box_stability, cascade_check, study_design
    >>> d = study_design(1.0)
    >>> ab = box_stability(1.0, d.inner.K, d.outer.K, d.kq, vehicles=[Remus100(1.0)])
    >>> bool(
    ...     abs(ab[0] - cascade_check(1.0, d.inner.K, d.outer.K, d.kq)["spectral_abscissa"])
    ...     < 1e-9
    ... )
    True
    """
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
    :func:`~auvlib.vehicle.cascade.fin_loop_margins`.

    Parameters
    ----------
    speed : float
        Scheduled speed (m/s).
    inner_K, outer_K : control.StateSpace
        Pitch and depth controllers.
    kq : float
        Rate-damper gain (rad per rad/s).
    servo_tau : float
        Unused: each vehicle brings its own servo lag.
    vehicles : sequence of Remus100, optional
        Default: the controllable corners (:func:`box_vehicles`).
    omega : array_like, optional
        Frequency grid (rad/s); default 400 points from 1e-3 to 10^2.5 rad/s.

    Returns
    -------
    numpy.ndarray
        The peak M_s on the grid, one per vehicle.

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    >>> from auvlib.vehicle import Remus100, box_input_sensitivity, study_design
    >>> d = study_design(1.0)
    >>> float(
    ...     box_input_sensitivity(
    ...         1.0, d.inner.K, d.outer.K, d.kq, vehicles=[Remus100(1.0)]
    ...     )[0]
    ... )
    1.28
    """
    omega = np.logspace(-3, 2.5, 400) if omega is None else np.asarray(omega, float)
    models = (
        _box_models(float(speed)) if vehicles is None else [vehicle_linear_model(speed, vehicle=v) for v in vehicles]
    )
    ki = frequency_response(inner_K.A, inner_K.B, inner_K.C, inner_K.D, omega)[:, 0, 0]
    ko = frequency_response(outer_K.A, outer_K.B, outer_K.C, outer_K.D, omega)[:, 0, 0]
    peaks = []
    for A, B, C in models:
        G = frequency_response(A, B, C, np.zeros((3, 1)), omega)
        L = ki * ko * G[:, 0, 0] + ki * G[:, 1, 0] - kq * G[:, 2, 0]  # δ = kq q + Ki (Ko (0 − z) − θ), negated
        peaks.append(float(np.abs(1.0 / (1.0 + L)).max()))
    return np.array(peaks)


def box_design_vehicles(speed: float) -> list:
    """The design set of the box design at scheduled ``speed``.

    The nominal vehicle, the corners of ``study.box_design.design_set.parameters`` (the other
    box parameters at their nominal values) and ``random_samples`` samples of the whole box
    drawn with the design set's own ``seed`` (not the Monte Carlo's: the design is then
    checked on samples it was not chosen on), all of ``data/autopilot.json``; vehicles whose
    fin is reversed are left out.

    Parameters
    ----------
    speed : float
        Scheduled speed (m/s).

    Returns
    -------
    list of Remus100
        The nominal vehicle first.

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    >>> from auvlib.vehicle import box_design_vehicles, control_reversed
    >>> vehicles = box_design_vehicles(1.0)
    >>> len(vehicles), any(control_reversed(v) for v in vehicles)
    (59, False)
    >>> vehicles[0].params.Muw  # Prestero's vehicle first
    24.0
    """
    import itertools

    from .coefficient_box import remus_box

    box = remus_box()
    ds = autopilot_data()["study"]["box_design"]["design_set"]
    names = ds["parameters"]
    nominal = box.nominal()
    ranges = [(box.parameter(n).low, box.parameter(n).high) for n in names]
    samples = [nominal] + [{**nominal, **dict(zip(names, c, strict=True))} for c in itertools.product(*ranges)]
    samples += box.samples(int(ds["random_samples"]), int(ds["seed"]))
    # a reversed fin is left out, as from the linear check: no controller with integral action flies it
    return [v for v in (box.vehicle(x, speed) for x in samples) if not remus_linear.control_reversed(v)]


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
