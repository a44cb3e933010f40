"""The autopilots on the nonlinear REMUS 100: the tables of the chapter Beyond the paper.

Each function runs the autopilots of :func:`~auvlib.vehicle.autopilot.make_autopilot`
(``"paper"``: the paper's H∞ controller of Section 5 on the depth error; ``"study"``: the
study's cascaded H∞ autopilot; ``"robust"``: the same designed over the REMUS box;
``"pid"``: the baseline) on the nonlinear vehicle
(:func:`~auvlib.vehicle.autopilot.run_autopilot`) or on its linearisation, and returns one
pandas DataFrame with units in the headers:

* :func:`compare_autopilots`: step metrics per autopilot, speed and depth change;
* :func:`disturbance_table`, :func:`noise_table`: a constant pitch moment, depth-sensor noise;
* :func:`sample_time_table`: what each controller needs of the 200 Hz sample time;
* :func:`robust_stability_table`, :func:`robust_nonlinear_table`: the nominal point and the
  8 corners of the Section 6 box (:func:`box_vertices`), linear and nonlinear.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..base.errors import ParameterError
from ..base.validate import check_autopilot_speed, check_sample_time
from ..vehicle import depth_run
from ..vehicle.autopilot import (
    paper_controller,
    run_autopilot,
)
from ..vehicle.cascade import (
    cascade_check,
    fin_loop_margins,
)
from ..vehicle.discrete import discretisation_error, required_sample_time
from ..vehicle.hinf_autopilot import (
    study_design,
)

#: Columns of :func:`compare_autopilots` besides the inputs: key of
#: :func:`~auvlib.vehicle.depth_run.step_metrics` → header with unit.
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

    Each run is :func:`~auvlib.vehicle.autopilot.run_autopilot`: the autopilot scheduled at
    the vehicle's speed, a depth change of ``step`` from t = 0, the fin limited to 15°.

    Parameters
    ----------
    kinds : sequence of str
        Autopilots: names of :data:`~auvlib.vehicle.autopilot.KINDS` or controller files
        (:func:`~auvlib.vehicle.autopilot.load_controller_file`).
    speeds : sequence of float
        Forward speeds U (m/s).
    steps : sequence of float
        Depth changes (m).
    duration : float
        Length of each run (s).

    Returns
    -------
    pandas.DataFrame
        Columns: autopilot, speed U (m/s), step (m), then the headers of ``METRIC_COLUMNS``
        (overshoot in % of the step; the hard-over bound is
        :func:`~auvlib.vehicle.depth_run.hard_over_bound`, the settling time no controller
        with the same fin can beat); rows by speed, then step, then autopilot.

    Raises
    ------
    auvlib.base.errors.ParameterError
        An autopilot that is neither a kind nor a readable controller file, a speed that
        is not a positive number of m/s, a duration that is not positive.

    Examples
    --------
    >>> from auvlib.study import compare_autopilots
    >>> t = compare_autopilots(
    ...     kinds=("study", "pid"), speeds=(1.0,), steps=(1.0,), duration=40.0
    ... )
    >>> t[["autopilot", "speed U (m/s)", "step (m)"]].values.tolist()
    [['study', 1.0, 1.0], ['pid', 1.0, 1.0]]
    >>> study = t.iloc[0]
    >>> (
    ...     bool(study["overshoot (%)"] < 5),
    ...     bool(study["max |δs| (deg)"] < 15),
    ...     bool(study["diverged"]),
    ... )
    (True, True, False)
    >>> bool(study["settling 2 % (s)"] > study["hard-over bound (s)"])
    True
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

    Parameters
    ----------
    kinds : sequence of str
        Autopilots (see :func:`compare_autopilots`).
    speeds : sequence of float
        Forward speeds U (m/s).
    moments : sequence of float
        Pitch moments M_d (N m).
    step : float
        Depth change (m).

    Returns
    -------
    pandas.DataFrame
        One row per speed, moment and autopilot: ``autopilot``, ``speed U (m/s)``,
        ``moment M_d (N m)``, ``steady-state error (cm)``, ``max |error|, last 100 s (cm)``,
        ``settling 2 % (s)``, ``max |θ| (deg)`` and ``final fin (deg)`` (the fin that
        holds the vehicle against the moment).

    Raises
    ------
    auvlib.base.errors.ParameterError
        As :func:`compare_autopilots`, or a moment that is not finite.

    Examples
    --------
    >>> from auvlib.study import disturbance_table
    >>> t = disturbance_table(kinds=("study",), speeds=(1.0,), moments=(1.0,), step=1.0)
    >>> t.loc[0, "autopilot"], bool(abs(t.loc[0, "steady-state error (cm)"]) < 1)
    ('study', True)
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
    """Fin activity caused by white depth-sensor noise of standard deviation ``sd`` (m), holding depth.

    Each autopilot holds its depth (no step) for ``duration`` seconds with noise added to
    the measured depth; the noise is drawn from ``seed``, so every autopilot sees the
    same sequence.

    Parameters
    ----------
    kinds : sequence of str
        Autopilots (see :func:`compare_autopilots`).
    speeds : sequence of float
        Forward speeds U (m/s).
    sd : float
        Standard deviation of the depth noise (m), one value per sample.
    duration : float
        Length of each run (s).
    seed : int
        Seed of the noise.

    Returns
    -------
    pandas.DataFrame
        One row per speed and autopilot: ``autopilot``, ``speed U (m/s)``,
        ``depth noise sd (cm)``, RMS of the fin, of the fin command (deg) and of the fin
        rate (deg/s), ``depth RMS (cm)`` and ``diverged``.

    Raises
    ------
    auvlib.base.errors.ParameterError
        As :func:`compare_autopilots`, or a negative ``sd``.

    Examples
    --------
    >>> from auvlib.study import noise_table
    >>> t = noise_table(kinds=("study", "pid"), speeds=(1.0,), duration=20.0)
    >>> t["autopilot"].tolist(), t["diverged"].tolist()
    (['study', 'pid'], [False, False])
    >>> bool(t.loc[0, "fin rate RMS (deg/s)"] < t.loc[1, "fin rate RMS (deg/s)"])
    True
    """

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


def sample_time_table(dt: float = 0.005, speeds=(1.0, 2.5)):
    """Sample time each controller needs, and the Tustin and ZOH errors at ``dt`` (DataFrame).

    The controllers are the paper's K (Section 5) and, at each speed, the inner and outer
    controllers of the study autopilot (:func:`~auvlib.vehicle.hinf_autopilot.study_design`).

    Parameters
    ----------
    dt : float
        Sample time (s) of the autopilots (200 Hz).
    speeds : sequence of float
        Speeds (m/s) of the study designs.

    Returns
    -------
    pandas.DataFrame
        One row per controller: its label and order, the fastest controller pole
        ``|p|max`` (rad/s), the sample time of
        :func:`~auvlib.vehicle.discrete.required_sample_time`, ``|p|max·dt``, and for
        both methods the largest relative frequency-response error (%) up to 1 rad/s and
        up to 10 rad/s (the loops cross over at 0.1–3 rad/s), and where the Tustin map sends
        the fastest pole (negative: a sign-alternating mode at 200 Hz).

    Raises
    ------
    auvlib.base.errors.ParameterError
        A sample time or a speed out of range, or no speed.

    Examples
    --------
    >>> from auvlib.study import sample_time_table
    >>> t = sample_time_table(speeds=(1.0,))
    >>> for label in t["controller"]:
    ...     print(label)
    paper K (depth error → fin)
    study inner Ki, U = 1 m/s
    study outer Ko, U = 1 m/s

    The paper's K needs a far shorter sample time than 5 ms, and at 5 ms Tustin's map
    sends its fastest pole to the negative real axis:

    >>> (t["needed dt (s)"] > 0.005).tolist()
    [False, True, True]
    >>> bool(t.loc[0, "Tustin image of fastest pole"] < 0)
    True
    """
    dt = check_sample_time(dt)
    speeds = tuple(check_autopilot_speed(U) for U in speeds)
    if not speeds:
        raise ParameterError("speeds: must name at least one speed, got an empty sequence")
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
    """The 8 corners of the Section 6 box as REMUS factor dicts (``{"Mdelta": 0.8, ...}``).

    The box is :func:`~auvlib.uncertain.uncertainty.uncertainty_box`: M_δs ±20 %,
    M_q̇ ±25 %, M_θ ±25 % (Section 6).

    Returns
    -------
    list of dict
        ``{"Mdelta": f1, "Mqdot": f2, "Mtheta": f3}`` per corner: the factors on the
        nominal coefficients, as :func:`~auvlib.vehicle.autopilot.run_autopilot` takes
        for ``factors``.

    Examples
    --------
    >>> from auvlib.study import box_vertices
    >>> v = box_vertices()
    >>> len(v), v[0]
    (8, {'Mdelta': 0.8, 'Mqdot': 0.75, 'Mtheta': 0.75})
    """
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

    Parameters
    ----------
    speeds : sequence of float
        Design and vehicle speeds (m/s).

    Returns
    -------
    pandas.DataFrame
        One row per speed: ``speed U (m/s)``, ``inner γ``, ``outer γ``,
        ``syntheses verified``, the nominal and worst-vertex spectral abscissa (1/s),
        ``all 9 models stable``, ``min fin-loop phase margin (deg)`` and
        ``max input-sensitivity peak``.

    Examples
    --------
    >>> from auvlib.study import robust_stability_table
    >>> row = robust_stability_table(speeds=(1.0,)).iloc[0]
    >>> bool(row["syntheses verified"]), bool(row["all 9 models stable"])
    (True, True)
    >>> bool(row["worst spectral abscissa over vertices (1/s)"] < 0)
    True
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
    """Nonlinear runs at the nominal point and the 8 box vertices: worst metrics per speed (DataFrame).

    Each autopilot flies a ``step``-m depth change (300 s) on the nonlinear REMUS 100 at
    the nominal coefficients and at the 8 corners of :func:`box_vertices`.

    Parameters
    ----------
    speeds : sequence of float
        Forward speeds U (m/s).
    step : float
        Depth change (m).
    kinds : sequence of str
        Autopilots (see :func:`compare_autopilots`).

    Returns
    -------
    pandas.DataFrame
        One row per speed and autopilot: ``autopilot``, ``speed U (m/s)``, ``step (m)``,
        ``any diverged``, the worst overshoot (%), settling time (s) and ``max |θ|`` (deg) over
        the 9 runs, and the nominal hard-over bound (s,
        :func:`~auvlib.vehicle.depth_run.hard_over_bound`).

    Raises
    ------
    auvlib.base.errors.ParameterError
        As :func:`compare_autopilots`.

    Examples
    --------
    Nine runs of 300 s take several seconds even for one speed, so this example is not
    run with the doctests:

    >>> from auvlib.study import robust_nonlinear_table
    >>> row = robust_nonlinear_table(speeds=(1.0,), step=1.0).iloc[0]  # doctest: +SKIP
    >>> bool(row["any diverged"])  # doctest: +SKIP
    False
    """

    rows = []
    for U in speeds:
        for k in kinds:
            ms = [run_autopilot(k, speed=U, step=step, factors=f)[1] for f in [None, *box_vertices()]]
            rows.append(
                {
                    "autopilot": k,
                    "speed U (m/s)": float(U),
                    "step (m)": float(step),
                    "any diverged": any(m["diverged"] for m in ms),
                    "worst overshoot (%)": 100.0 * max(m["overshoot"] for m in ms),
                    "worst settling 2 % (s)": max(m["settling_time"] for m in ms),
                    "worst max |θ| (deg)": max(m["max_pitch_deg"] for m in ms),
                    "nominal hard-over bound (s)": depth_run.hard_over_bound(U, step),
                }
            )
    return pd.DataFrame(rows)
