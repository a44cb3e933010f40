"""Depth autopilots for the nonlinear REMUS 100 model (:mod:`auvlib.vehicle.remus`), run step by step.

One interface for every controller::

    ap = make_autopilot("study", speed=1.0, dt=0.005, fin_limit_deg=15.0)
    ap.reset(depth=20.0, pitch=0.0)                        # trimmed at this depth
    delta = ap.step(depth_ref, depth, pitch, pitch_rate)   # stern-plane command (rad)

Sign conventions as in :mod:`auvlib.base.model`: depth positive down, pitch positive nose up, a
positive stern-plane angle pitches the nose down and dives.  Everything an autopilot needs
at run time (discretised matrices, its own fin clip, anti-windup, reference trajectory, pitch limit)
lives in the object: no global state, plain numpy, one call per sample.

Notes
-----
**The three autopilots.**

``"paper"``
    The paper's H∞ controller (eq. 18 weights, designed on eq. 9 × eq. 11 at 1 m/s), a
    single-input controller of the depth error, run as it is: its output is clipped at the
    fin limit and nothing else (no anti-windup, no pitch feedback, no scheduling).  On the
    REMUS it never reaches the new depth (:func:`~auvlib.vehicle.cascade.depth_error_loop_check`):
    it asks for hundreds of radians of fin per metre of error, so the 15° fin is saturated from the first
    millimetre and the saturated loop's effective gain is tiny; it has no integral action
    (a zero at −1e-4 rad/s cancels the regularised integrator of its design plant, so below
    1 rad/s it is a differentiator, K ≈ 2.3 s); and at 2.5 m/s, where fin lift and Munk
    moment have grown with U², even its small-signal loop is unstable.
``"pid"``
    A classical cascade: a PID pitch loop (proportional and integral on the pitch error,
    derivative from the measured pitch rate) under a PI depth loop that commands the pitch,
    clipped at the pitch limit.  Tuned by successive loop closure (see
    :func:`~auvlib.vehicle.pid_design.pid_gains` and ``data/autopilot.json``), gains scheduled
    with 1/U² (fin lift) and 1/U (kinematics).  Anti-windup: back-calculation on the pitch
    integrator, conditional integration on the depth integrator (see
    :class:`~auvlib.vehicle.controllers.PIDAutopilot`).
``"study"``
    The study's H∞ autopilot (:func:`~auvlib.vehicle.hinf_autopilot.study_design`): a
    pitch-rate damper under a cascade of two SISO mixed-sensitivity H∞ loops (Section 5)
    synthesised with :func:`auvlib.control.synthesis.hinf_design` on the REMUS
    linearisation at the vehicle's speed, a pitch-limited outer loop and a reference filter
    (:class:`~auvlib.vehicle.controllers.ReferenceTrajectory`).  Anti-windup: conditional
    integration generalised to state space
    (:class:`~auvlib.vehicle.controllers.DiscreteController`, ``"conditional"``): the slow
    modes of each controller (its integral action) are held while its output is limited;
    the inner loop's limit is the fin travel and rate, the outer loop's the pitch limit.
    The observer form ("the controller sees the saturated output") is implemented too, but
    when the proportional part alone is far beyond the limit, as in a 10 m dive, it drives
    the slow states to the opposite sign, and the dive ends in a slow tail.
``"robust"``
    The study's autopilot with its rate damper chosen over the REMUS coefficient box
    (:mod:`auvlib.vehicle.box_design`).

**Discretisation.**
State-space controllers are discretised at the call interval ``dt`` by Tustin (bilinear)
or zero-order hold (``method``).  Tustin for both: the study's controllers have their
fastest poles at 10–30 rad/s (``|p| dt ≤ 0.15`` at 200 Hz, both methods within 0.3 % below
1 rad/s); the paper's has a pole at −876 rad/s, where ZOH at 200 Hz misses its
low-frequency response by 50–75 % and Tustin keeps it to 1e-5 (with that pole mapped to
z = −0.37).  :func:`~auvlib.vehicle.discrete.required_sample_time` gives the sample
time a controller needs and :func:`~auvlib.study.autopilot_study.sample_time_table`
measures both methods against the continuous controller.

**Tables for the chapter** (in :mod:`auvlib.study.autopilot_study`):
:func:`~auvlib.study.autopilot_study.compare_autopilots`,
:func:`~auvlib.study.autopilot_study.disturbance_table`,
:func:`~auvlib.study.autopilot_study.noise_table`,
:func:`~auvlib.study.autopilot_study.sample_time_table`,
:func:`~auvlib.study.autopilot_study.robust_stability_table`,
:func:`~auvlib.study.autopilot_study.robust_nonlinear_table`
(pandas DataFrames, headers with units, no index).

Examples
--------
>>> from auvlib.vehicle import make_autopilot, run_autopilot
>>> ap = make_autopilot("study", speed=1.0, dt=0.005, fin_limit_deg=15.0)
>>> ap.reset(depth=20.0, pitch=0.0)
>>> bool(ap.step(21.0, 20.0, 0.0, 0.0) > 0)  # 1 m too shallow: the fin dives
True
>>> run, metrics = run_autopilot("study", step=1.0, duration=30.0)
>>> metrics["diverged"]
False
"""

from __future__ import annotations

import json
import math
from functools import lru_cache

import numpy as np

from ..base.errors import ParameterError
from . import depth_run, remus
from .controllers import (
    Autopilot,
    DepthErrorAutopilot,
    PIDAutopilot,
)
from .hinf_autopilot import (
    _cascade_autopilot,
    study_design,
)
from .pid_design import pid_gains
from .specification import (
    _default_fin_rate,
    default_method,
)

#: Kinds accepted by :func:`make_autopilot` besides a Design or a controller file.
KINDS = ("paper", "study", "robust", "pid")


# --------------------------------------------------------------------------- discretisation


# --------------------------------------------------------------------------- autopilots


# --------------------------------------------------------------------------- linear models


# --------------------------------------------------------------------------- PID tuning


# --------------------------------------------------------------------------- the study's H∞ cascade


# --------------------------------------------------------------------------- factory


@lru_cache(maxsize=1)
def paper_controller():
    """The paper's H∞ controller K (eq. 18 weights, eq. 9 × eq. 11 plant at 1 m/s), cached.

    The design of Section 5 with the defaults of ``data/weights.json`` (weights, speed and
    back-off), made from the general tools so that the vehicle layer needs nothing of the
    study; a test checks it against the study's ``hinf_design_for(paper_parameters())``.

    Returns
    -------
    control.StateSpace
        u = K (r − z), rad of fin per m of depth error.

    Examples
    --------
    >>> from auvlib.vehicle import paper_controller
    >>> K = paper_controller()
    >>> K.ninputs, K.noutputs, K.nstates
    (1, 1, 5)
    >>> paper_controller() is K
    True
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

    Parameters
    ----------
    path : str or os.PathLike
        A JSON file with the keys ``"A"``, ``"B"``, ``"C"``, ``"D"`` (numeric matrices of a
        SISO controller, order at most 200).

    Returns
    -------
    tuple of numpy.ndarray
        ``(A, B, C, D)`` with shapes (n, n), (n, 1), (1, n), (1, 1).

    Raises
    ------
    ParameterError
        ``autopilot: ...`` when the file cannot be read or is not such a controller.

    Examples
    --------
    >>> import json, os, tempfile
    >>> from auvlib.vehicle import load_controller_file
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = os.path.join(tmp, "K.json")
    ...     with open(path, "w") as f:
    ...         json.dump({"A": [[-1.0]], "B": [[1.0]], "C": [[2.0]], "D": [[0.5]]}, f)
    ...     A, B, C, D = load_controller_file(path)
    >>> A.shape, B.shape, C.shape, D.shape
    ((1, 1), (1, 1), (1, 1), (1, 1))
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = os.path.join(tmp, "K.json")
    ...     with open(path, "w") as f:
    ...         json.dump({"A": [[-1.0]]}, f)
    ...     load_controller_file(path)
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: autopilot: ... is not a controller file (keys A, B,
    C, D)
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
    """An autopilot ready for :func:`auvlib.vehicle.depth_run.simulate_depth_change`.

    The run-time objects are those of :mod:`auvlib.vehicle.controllers`; the designs are
    cached (:func:`paper_controller`, :func:`~auvlib.vehicle.hinf_autopilot.study_design`,
    :func:`~auvlib.vehicle.pid_design.pid_gains`), so a second autopilot of a kind costs only its
    discretisation.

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
        :func:`~auvlib.vehicle.specification.default_method`).
    fin_rate_deg_s : float, optional
        The servo's rate limit (deg/s) the study and PID autopilots respect; default the
        REMUS 100 servo's (``data/remus100.json``, 20 deg/s); ``inf`` for none.
    servo_tau : float
        Servo lag the study design includes (s).
    pitch_limit_deg, trajectory_tau : float, optional
        Override ``data/autopilot.json`` (pitch limit: study and pid; trajectory time
        constant: study, 0 = the raw step).
    anti_windup : None, False, "conditional" or "observer", optional
        Anti-windup scheme (:class:`~auvlib.vehicle.controllers.DiscreteController`);
        ``None`` is the default per kind: none for a depth-error controller (paper, Design,
        file: "as it is"), ``"conditional"`` for the study's; ``False`` switches it off.

    Returns
    -------
    Autopilot
        A :class:`~auvlib.vehicle.controllers.DepthErrorAutopilot` (paper, Design, file),
        :class:`~auvlib.vehicle.controllers.CascadeAutopilot` (study, robust) or
        :class:`~auvlib.vehicle.controllers.PIDAutopilot` (pid).

    Raises
    ------
    ParameterError
        For a speed outside the autopilots' range, a bad sample time or fin limit (before
        any design), an unknown kind, or a controller file that cannot be read.

    Examples
    --------
    >>> import math
    >>> from auvlib.vehicle import make_autopilot
    >>> ap = make_autopilot("paper", dt=0.005)
    >>> ap.kind, ap.describe()["method"], ap.describe()["anti_windup"]
    ('paper', 'tustin', 'none')
    >>> ap = make_autopilot("study", speed=1.0, fin_limit_deg=10.0)
    >>> type(ap).__name__, round(math.degrees(ap.fin_limit))
    ('CascadeAutopilot', 10)
    >>> make_autopilot("lqr")  # not a kind: read as the path of a controller file
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: autopilot: cannot read 'lqr': ...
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
    """One nonlinear run of an autopilot on the REMUS 100, and its figures of merit.

    The autopilot is built by :func:`make_autopilot` for the vehicle's speed, fin limit and fin
    rate (the study and PID autopilots respect the servo's rate limit); ``factors`` perturb
    the vehicle (keys of ``FACTOR_KEYS``), not the autopilot.

    Parameters
    ----------
    kind : str, Design or path
        As in :func:`make_autopilot`.
    speed : float
        Forward speed (m/s) of the vehicle and of the autopilot's schedule.
    step, duration : float
        Depth change (m) and run length (s).
    fin_limit_deg : float
        Fin limit of the vehicle and of the autopilot (deg).
    disturbance, disturbance_time : float
        Pitch-moment step (N m) and when it starts (s).
    noise_depth_sd : float
        Standard deviation of the depth-sensor noise (m).
    seed : int, numpy.random.Generator or None
        Noise seed.
    factors : dict, optional
        Uncertainty factors of the vehicle (:class:`~auvlib.vehicle.remus.Remus100`).
    dt : float
        Sample and integration step (s).
    method : str, optional
        Discretisation (see :func:`make_autopilot`).

    Returns
    -------
    (DepthRun, dict)
        The run of :func:`~auvlib.vehicle.depth_run.simulate_depth_change` and its
        :func:`~auvlib.vehicle.depth_run.step_metrics`.

    Raises
    ------
    ParameterError
        For bad autopilot, vehicle or run arguments, before the run.

    Examples
    --------
    The study autopilot on a vehicle with 20 % less fin moment than it was designed for:

    >>> from auvlib.vehicle import run_autopilot
    >>> run, m = run_autopilot("study", step=1.0, duration=30.0, factors={"Mdelta": 0.8})
    >>> m["diverged"], bool(m["max_fin_deg"] <= 15.0), bool(m["overshoot"] < 0.05)
    (False, True, True)
    """
    veh = remus.Remus100(speed=speed, fin_limit_deg=fin_limit_deg, factors=factors)
    ap = make_autopilot(
        kind, speed=speed, dt=dt, fin_limit_deg=fin_limit_deg, fin_rate_deg_s=veh.fin_rate_deg_s, method=method
    )
    res = depth_run.simulate_depth_change(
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
    return res, depth_run.step_metrics(res)
