"""autopilot_study."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..vehicle import depth_run
from ..vehicle.autopilot import (
    paper_controller,
    run_autopilot,
)
from ..vehicle.cascade import (
    cascade_check,
    fin_loop_margins,
)
from ..vehicle.controllers import (
    discretisation_error,
    required_sample_time,
)
from ..vehicle.hinf_autopilot import (
    study_design,
)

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
                    "nominal hard-over bound (s)": depth_run.hard_over_bound(U, step),
                }
            )
    return pd.DataFrame(rows)
