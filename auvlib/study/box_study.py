"""Robust performance on the vehicle: the nonlinear Monte Carlo over the REMUS coefficient box.

Every sample of the box (:mod:`auvlib.vehicle.remus_box`: ``montecarlo.samples`` random samples and
the 512 corners) is flown by the study autopilot and by the PID baseline, each scheduled at
the nominal speed of the case, for the 10 m and 1 m depth changes at 1, 1.5, 2 and 2.5 m/s,
and once more for the 10 m change under a constant 1 N m pitch moment.  The runs are
batched (:func:`auvlib.vehicle.fleet.simulate_fleet`: one compiled loop over the vehicles of a
batch); batches run one after another, on local processes or on a Dask cluster.

The specification over the box (:func:`requirement_outcomes`) is the section-3 one of the
chapter Beyond the paper, per sample: overshoot ≤ 5 %, no windup (the fin spends less than
``max_fin_limit_after_arrival_s`` at its limit once the vehicle is in the 2 % band), max |θ| ≤
30°, steady error under the moment < 1 cm, settling within the cap of the case
(:func:`~auvlib.vehicle.specification.settling_cap`) or 1.5 × the
sample's hard-over bound where that is larger, and no later than the PID on the same
sample.  Each verdict is ✔, ✘ or undecided with the band of ``verdict_band`` (1 % of the
limit), so that round-off cannot flip it.

Samples whose stern plane reverses the steady depth rate
(:func:`auvlib.vehicle.remus.control_reversed`) are counted apart: no controller with integral
action stabilises both them and the nominal vehicle (their hard-over descent, a large-signal
run, can still reach the new depth, slowly).  So are, for the steady error alone, the samples
that no fin within its limit holds at depth under the moment (:func:`auvlib.vehicle.remus.depth_hold_trim`,
column ``no trim under M_d``): there the error grows whatever the controller does.
"""

from __future__ import annotations

import json
import math
import os
from functools import cache

import numpy as np
import pandas as pd

from ..base.errors import ParameterError
from ..base.params import DATA_DIR
from ..base.validate import check_count
from ..control.frequency import frequency_response
from ..vehicle import box_design, cascade
from ..vehicle.specification import settling_cap

__all__ = [
    "REQUIREMENTS",
    "specification_verdicts",
    "box_summary",
    "montecarlo_config",
    "no_trim_within_limits",
    "requirement_outcomes",
    "run_box_montecarlo",
    "tasks",
]

#: Requirement columns of :func:`requirement_outcomes`, in the order the book lists them.
REQUIREMENTS = (
    "overshoot",
    "no windup",
    "max |θ|",
    "steady error under M_d",
    "settling",
    "settling no later than pid",
)


@cache
def _data() -> dict:
    with open(DATA_DIR / "remus_box.json", encoding="utf-8") as f:
        return json.load(f)


def montecarlo_config() -> dict:
    """``montecarlo`` of ``data/remus_box.json``: samples, speeds, steps, durations, disturbance, batch size."""
    return dict(_data()["montecarlo"])


def _requirements() -> dict:
    from ..vehicle.specification import autopilot_data

    return autopilot_data()["requirements"]


def tasks(
    samples: int | None = None,
    seed=None,
    kinds=("study", "robust", "pid"),
    speeds=None,
    steps=None,
    vertices=True,
    cases: str = "all",
):
    """The batches of a Monte Carlo: a list of dicts, each one :func:`run_task` call.

    Each batch holds up to ``montecarlo.batch`` vehicles of one (autopilot, speed, step,
    disturbance) case; the vehicles are named by their set (``"sample"``/``"vertex"``) and index.
    ``cases``: ``"all"``, ``"steps"`` (the depth changes only) or ``"disturbance"`` (the disturbed
    change only), so that a long Monte Carlo can be run in parts.
    """
    if cases not in ("all", "steps", "disturbance"):
        raise ParameterError(f"cases: expected 'all', 'steps' or 'disturbance', got {cases!r}")
    from ..vehicle.remus_box import remus_box

    cfg = montecarlo_config()
    n = check_count(cfg["samples"] if samples is None else samples, "samples")
    box = remus_box()
    box.samples(1, seed)  # checks the seed before anything else
    speeds = tuple(cfg["speeds_m_s"]) if speeds is None else tuple(speeds)
    steps = tuple(cfg["steps_m"]) if steps is None else tuple(steps)
    members = [("sample", i) for i in range(n)]
    if vertices:
        members += [("vertex", i) for i in range(len(box.vertices()))]
    size = int(cfg["batch"])
    out = []
    for kind in kinds:
        for U in speeds:
            todo = [(float(s), 0.0) for s in steps] if cases != "disturbance" else []
            if cases != "steps":
                todo.append((float(cfg["disturbance_step_m"]), float(cfg["disturbance_N_m"])))
            for step, md in todo:
                for k in range(0, len(members), size):
                    out.append(
                        {
                            "kind": kind,
                            "speed": float(U),
                            "step": step,
                            "disturbance": md,
                            "members": members[k : k + size],
                            "samples": n,
                            "seed": seed,
                        }
                    )
    return out


def _duration(step: float) -> float:
    """Run length (s) of a depth change: ``montecarlo.durations_s`` by step, 300 s for a step not listed."""
    return float(montecarlo_config()["durations_s"].get(f"{float(step):g}", 300.0))


def run_task(task: dict) -> dict:
    """Run one batch (:func:`tasks`) and return its metrics as lists (picklable, for processes and Dask)."""
    from ..vehicle import fleet
    from ..vehicle.autopilot import make_autopilot
    from ..vehicle.remus_box import remus_box
    from ..vehicle.remus_linear import control_reversed, depth_hold_trim

    cfg = montecarlo_config()
    box = remus_box()
    drawn = box.samples(task["samples"], task["seed"])
    corners = box.vertices()
    samples = [drawn[i] if s == "sample" else corners[i] for s, i in task["members"]]
    U, step = task["speed"], task["step"]
    vehicles = [box.vehicle(s, U, fin_limit_deg=float(cfg["fin_limit_deg"])) for s in samples]
    ap = make_autopilot(task["kind"], speed=U, dt=float(cfg["dt_s"]), fin_limit_deg=float(cfg["fin_limit_deg"]))
    duration = float(cfg["disturbance_duration_s"]) if task["disturbance"] else _duration(step)
    run = fleet.simulate_fleet(
        ap, vehicles, step=step, duration=duration, dt=float(cfg["dt_s"]), disturbance=task["disturbance"]
    )
    out = {
        "kind": [task["kind"]] * len(vehicles),
        "speed": [U] * len(vehicles),
        "step": [step] * len(vehicles),
        "disturbance": [task["disturbance"]] * len(vehicles),
        "set": [s for s, _ in task["members"]],
        "index": [i for _, i in task["members"]],
        "reversed": [bool(control_reversed(v)) for v in vehicles],
    }
    # the fin that holds the depth under the moment: beyond the fin limit no controller removes the error
    trims = [depth_hold_trim(v, task["disturbance"]) for v in vehicles]
    out["hold_pitch_deg"] = [math.degrees(t[0]) for t in trims]
    out["hold_fin_deg"] = [math.degrees(t[1]) for t in trims]
    for name in box.names:
        out[name] = [float(s[name]) for s in samples]
    out["overshoot_frac"] = np.asarray(run.overshoot).tolist()
    for key in (
        "settling_time",
        "max_pitch_deg",
        "time_at_fin_limit_s",
        "fin_limit_after_band_s",
        "steady_state_error",
        "settling_lower_bound",
        "diverged",
    ):
        out[key] = np.asarray(getattr(run, key)).tolist()
    return out


def run_box_montecarlo(
    samples: int | None = None,
    seed=None,
    kinds=("study", "robust", "pid"),
    speeds=None,
    steps=None,
    vertices: bool = True,
    workers: int | None = 1,
    scheduler=None,
    progress=None,
    cases: str = "all",
):
    """All runs of the Monte Carlo over the box, one row per run (pandas DataFrame).

    Parameters
    ----------
    samples : int, optional
        Random samples of the box (default ``montecarlo.samples`` of ``data/remus_box.json``).
    seed : int, optional
        Seed of the draw (default the box's).
    kinds, speeds, steps
        Autopilots, scheduled speeds (m/s) and depth changes (m); defaults from the data.
        The disturbance case (``montecarlo.disturbance_step_m`` with ``disturbance_N_m``) is
        always added.
    vertices : bool
        Also fly the 512 corners of the box.
    workers : int, optional
        Local processes (1: in this process; None: the machine's cores).  Ignored with ``scheduler``.
    scheduler : str, optional
        Address of a Dask scheduler: the batches run there.
    progress : callable, optional
        ``progress(done_runs, total_runs)`` after every batch.
    cases : str
        ``"all"``, ``"steps"`` or ``"disturbance"`` (:func:`tasks`).

    Returns
    -------
    pandas.DataFrame
        ``kind, speed, step, disturbance, set, index, reversed``, the nine box parameters and
        the metrics of :class:`auvlib.vehicle.fleet.FleetRun`.
    """
    import pandas as pd

    todo = tasks(samples, seed, kinds, speeds, steps, vertices, cases)
    total = sum(len(t["members"]) for t in todo)
    results: list = [None] * len(todo)
    done = 0

    def finished(i, r):
        nonlocal done
        results[i] = r
        done += len(r["set"])
        if progress:
            progress(done, total)

    workers = workers or os.cpu_count() or 1
    if scheduler is not None:
        from distributed import Client, as_completed

        with Client(scheduler) as client:
            futures = client.map(run_task, todo, pure=False)
            order = {f.key: i for i, f in enumerate(futures)}
            for f in as_completed(futures):
                finished(order[f.key], f.result())
    elif workers == 1 or len(todo) == 1:
        for i, t in enumerate(todo):
            finished(i, run_task(t))
    else:
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(workers) as pool:
            futs = {pool.submit(run_task, t): i for i, t in enumerate(todo)}
            for f in as_completed(futs):
                finished(futs[f], f.result())
    return pd.concat([pd.DataFrame(r) for r in results], ignore_index=True)


def no_trim_within_limits(hold_fin_deg, hold_pitch_deg) -> np.ndarray:
    """Whether no depth-hold trim (:func:`auvlib.vehicle.remus.depth_hold_trim`, in degrees) lies within the fin
    limit of the Monte Carlo and the pitch requirement, with the verdict band: a trim beyond a limit by
    more than the band, or none at all (NaN), cannot be held by any controller."""
    from ..vehicle.specification import verdict_band

    band = verdict_band()
    fin, pitch = np.abs(np.asarray(hold_fin_deg, float)), np.abs(np.asarray(hold_pitch_deg, float))
    fin_lim = float(montecarlo_config()["fin_limit_deg"])
    pitch_lim = float(_requirements()["max_pitch_deg"])
    return np.isnan(fin) | np.isnan(pitch) | (fin > fin_lim * (1.0 + band)) | (pitch > pitch_lim * (1.0 + band))


def _verdict(values, limits, band: float) -> np.ndarray:
    """✔ / ✘ / undecided per run (:func:`auvlib.book.vehicle_tables.verdict`), vectorised over runs."""
    from ..base.verdict import verdict

    return np.array([verdict(float(v), float(lim), band) for v, lim in zip(values, limits, strict=True)], dtype=object)


def requirement_outcomes(runs):
    """Per sample, case and autopilot: each requirement's verdict (✔, ✘, undecided), one row per sample.

    The 10 m rows get the steady error of the same sample's disturbed run; every row gets the
    PID's settling time on the same sample for the comparison (the PID's own rows compare
    with themselves and are ✔ there by definition: the requirement is the study's).
    """
    import pandas as pd

    from ..base.verdict import verdict
    from ..vehicle.specification import verdict_band

    spec = _requirements()
    band = verdict_band()
    cfg = montecarlo_config()
    key = ["kind", "speed", "set", "index"]
    plain = runs[runs["disturbance"] == 0].copy()
    disturbed = runs[runs["disturbance"] != 0].set_index(key)
    dist = disturbed["steady_state_error"]
    # no trim within the fin limit (or within the pitch limit): the error cannot be removed by any
    # controller; counted apart like a reversed fin, decided with the verdict band so that round-off
    # in the trim cannot move a sample across
    if "hold_fin_deg" in disturbed:
        no_trim = pd.Series(
            no_trim_within_limits(disturbed["hold_fin_deg"], disturbed["hold_pitch_deg"]), disturbed.index
        )
    else:
        no_trim = pd.Series(False, index=disturbed.index)
    pid = plain[plain["kind"] == "pid"].set_index(["speed", "step", "set", "index"])["settling_time"]
    rows = plain.reset_index(drop=True)
    caps = np.array([settling_cap(s, u) for s, u in zip(rows["step"], rows["speed"], strict=True)])
    bound = rows["settling_lower_bound"].to_numpy(float)
    limit = np.maximum(caps, float(cfg["bound_factor"]) * bound)
    rows["settling limit (s)"] = limit
    rows["overshoot"] = _verdict(100.0 * rows["overshoot_frac"], [spec["max_overshoot_pct"]] * len(rows), band)
    # a fin back at its limit after the vehicle reached the band is integral action that wound up
    rows["no windup"] = _verdict(
        rows["fin_limit_after_band_s"], [spec["max_fin_limit_after_arrival_s"]] * len(rows), band
    )
    rows["max |θ|"] = _verdict(rows["max_pitch_deg"], [spec["max_pitch_deg"]] * len(rows), band)
    e = []
    for r in rows[key + ["step"]].itertuples(index=False):
        k = (r.kind, r.speed, r.set, r.index)
        e.append(
            abs(100.0 * dist[k]) if float(r.step) == float(cfg["disturbance_step_m"]) and k in dist.index else None
        )
    rows["steady error (cm)"] = e
    # the disturbed run's trim, on the rows that have a steady error (the disturbed case's step)
    keys = pd.MultiIndex.from_frame(rows[key])
    has_error = np.array([x is not None for x in e])
    hold = disturbed["hold_fin_deg"].abs().reindex(keys).to_numpy(float) if "hold_fin_deg" in disturbed else math.nan
    rows["hold fin under M_d (deg)"] = np.where(has_error, hold, math.nan)
    rows["no trim under M_d"] = has_error & no_trim.reindex(keys, fill_value=False).to_numpy(bool)
    rows["steady error under M_d"] = [
        "—" if x is None or impossible else verdict(x, spec["max_disturbance_error_cm"], band)
        for x, impossible in zip(e, rows["no trim under M_d"], strict=True)
    ]
    settling = _verdict(rows["settling_time"], limit, band)
    # a run that has not settled by its end says nothing against a limit beyond its end
    durations = np.array([_duration(s) for s in rows["step"]])
    beyond = np.isinf(rows["settling_time"].to_numpy(float)) & (limit >= durations)
    settling[beyond] = "undecided"
    rows["settling"] = settling
    tp = [pid.get((r.speed, r.step, r.set, r.index), math.nan) for r in rows.itertuples(index=False)]
    rows["pid settling (s)"] = tp
    rows["settling no later than pid"] = [
        "—" if k == "pid" or math.isnan(t) else verdict(float(ts), float(t), band)
        for k, ts, t in zip(rows["kind"], rows["settling_time"], tp, strict=True)
    ]
    ok = np.ones(len(rows), bool)
    for req in REQUIREMENTS:
        ok &= rows[req].isin(["✔", "—"]).to_numpy()
    rows["all met"] = ok
    return pd.DataFrame(rows)


def box_summary(outcomes):
    """Fractions of the controllable samples meeting each requirement, per autopilot and case (DataFrame).

    One row per (autopilot, speed, step): the number of random samples, how many are reversed
    (left out of the fractions), the fraction ✔ of each requirement and of all together among
    the rest, the undecided count, whether every controllable corner meets all, and the worst
    overshoot, settling time (as a multiple of its limit) and pitch.
    """
    import pandas as pd

    rows = []
    for (kind, U, step), g in outcomes.groupby(["kind", "speed", "step"], sort=False):
        s = g[g["set"] == "sample"]
        v = g[g["set"] == "vertex"]
        sc, vc = s[~s["reversed"]], v[~v["reversed"]]
        row = {
            "autopilot": kind,
            "speed U (m/s)": float(U),
            "step (m)": float(step),
            "samples": len(s),
            "reversed samples": int(s["reversed"].sum()),
            "reversed corners": int(v["reversed"].sum()),
            "no trim samples": int((sc["no trim under M_d"]).sum()),
            "no trim corners": int((vc["no trim under M_d"]).sum()),
        }
        for req in REQUIREMENTS:
            vals = sc[req]
            applies = vals != "—"
            row[f"{req} met"] = float((vals[applies] == "✔").mean()) if applies.any() else math.nan
        row["all met"] = float(sc["all met"].mean()) if len(sc) else math.nan
        und = np.zeros(len(g), bool)
        for req in REQUIREMENTS:
            und |= (g[req] == "undecided").to_numpy()
        row["undecided runs"] = int(und.sum())
        row["corners all met"] = bool(vc["all met"].all()) if len(vc) else None
        row["corners failing"] = int((~vc["all met"]).sum())
        c = g[~g["reversed"]]
        row["worst overshoot (%)"] = float(100.0 * c["overshoot_frac"].max())
        row["worst settling / limit"] = float((c["settling_time"] / c["settling limit (s)"]).max())
        row["worst max |θ| (deg)"] = float(c["max_pitch_deg"].max())
        rows.append(row)
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- the box against the design's weights


def _loop_plants(design, vehicle=None):
    """(inner plant u → θ, outer plant θ_ref → z) of the study cascade on ``vehicle`` as (A, B, C, D) realisations."""

    A, B, C = cascade.vehicle_linear_model(design.speed, design.servo_tau, vehicle=vehicle)
    Ad = A + B @ (design.kq * C[2:3])
    Acl, Bcl, Ccl = cascade._close_inner(Ad, B, C, design.inner.K)
    return (Ad, B, C[1:2], 0.0), (Acl, Bcl, Ccl[0:1], 0.0)


def weight_coverage(speed: float, samples: int = 200, omega=None, box: bool = True) -> dict:
    """The box's spread against what each H∞ loop of the study design tolerates, frequency by frequency.

    A mixed-sensitivity design with ‖[W1 S; W3 T]‖∞ = γ' < 1 keeps the loop stable for every
    plant G0 (1 + W3 Δ1)(1 + W1 Δ2)⁻¹ with ‖[Δ1 Δ2]‖∞ ≤ 1/γ' (small gain: the perturbed loop's
    return difference is 1 + T W3 Δ1 + S W1 Δ2).  A plant G with r = G/G0 lies in that set at ω
    when |r − 1| ≤ √(|W3|² + |r|²|W1|²)/γ'.  The *coverage ratio* of the box at ω is the largest
    |r − 1| γ' / √(|W3|² + |r|²|W1|²) over its controllable corners and ``samples`` random samples:
    ≤ 1 where the design's weights cover the box, > 1 where they do not.

    Returns
    -------
    dict
        ``omega``; per loop (``"inner"``, ``"outer"``): ``spread`` (largest |r − 1|), ``W3``
        (|W3|/γ'), ``W1`` (|W1|/γ'), ``coverage`` (the ratio), ``gamma`` (γ').
    """
    from ..vehicle import autopilot as ap
    from ..vehicle.remus_box import remus_box
    from ..vehicle.remus_linear import control_reversed

    omega = np.logspace(-3, 2, 400) if omega is None else np.asarray(omega, float)
    d = ap.study_design(speed, box=box)
    rbox = remus_box()
    vehicles = box_design.box_vehicles(speed, "controllable")
    vehicles += [v for v in (rbox.vehicle(s, speed) for s in rbox.samples(samples)) if not control_reversed(v)]
    nominal = _loop_plants(d)
    perturbed = [_loop_plants(d, v) for v in vehicles]
    out = {"omega": omega, "vehicles": len(vehicles)}
    for k, (name, loop) in enumerate((("inner", d.inner), ("outer", d.outer))):
        g0 = frequency_response(*nominal[k], omega)[:, 0, 0]
        K = loop.K
        kr = frequency_response(K.A, K.B, K.C, K.D, omega)[:, 0, 0]
        S = 1.0 / (1.0 + g0 * kr)
        T = 1.0 - S
        W1 = np.abs(loop.weights.W1(1j * omega)).ravel()
        W3 = np.abs(loop.weights.W3(1j * omega)).ravel()
        gamma = float(np.sqrt(np.abs(W1 * S) ** 2 + np.abs(W3 * T) ** 2).max())
        spread = np.zeros_like(omega)
        cover = np.zeros_like(omega)
        for p in perturbed:
            r = frequency_response(*p[k], omega)[:, 0, 0] / g0
            spread = np.maximum(spread, np.abs(r - 1.0))
            cover = np.maximum(cover, np.abs(r - 1.0) * gamma / np.sqrt(W3**2 + np.abs(r) ** 2 * W1**2))
        out[name] = {"spread": spread, "W3": W3 / gamma, "W1": W1 / gamma, "coverage": cover, "gamma": gamma}
    return out


def box_json(outcomes, args: dict | None = None) -> dict:
    """The object ``simulate --samples --json`` prints: per autopilot and case, the fractions and worst cases."""

    summary = box_summary(outcomes)
    cases = []
    for r in summary.to_dict("records"):
        cases.append(
            {
                "autopilot": r["autopilot"],
                "speed_m_s": r["speed U (m/s)"],
                "step_m": r["step (m)"],
                "samples": r["samples"],
                "reversed_samples": r["reversed samples"],
                "reversed_corners": r["reversed corners"],
                "no_trim_samples": r["no trim samples"],
                "no_trim_corners": r["no trim corners"],
                "fractions": {**{req: r[f"{req} met"] for req in REQUIREMENTS}, "all": r["all met"]},
                "undecided_runs": r["undecided runs"],
                "corners_failing": r["corners failing"],
                "worst": {
                    "overshoot_pct": r["worst overshoot (%)"],
                    "settling_over_limit": r["worst settling / limit"],
                    "max_pitch_deg": r["worst max |θ| (deg)"],
                },
            }
        )
    out = {k: v for k, v in (args or {}).items() if k in ("samples", "seed", "speeds", "steps", "kinds")}
    out["cases"] = cases
    if "study" in set(outcomes["kind"]):
        verdicts = specification_verdicts(outcomes, "study")
        out["study_meets_specification"] = verdicts.to_dict(orient="records")
    return out


def specification_verdicts(outcomes, kind: str = "study", fraction: float = 0.99):
    """Point by point whether ``kind`` meets the specification over the box: per case and requirement.

    ✔ when, among the controllable random samples, the share of ✔ runs is at least ``fraction``
    even if every undecided run were ✘, and every controllable corner is ✔; ✘ when the share is
    below ``fraction`` even if every undecided run were ✔, or a corner is not ✔ (✘ or undecided:
    the corners are a finite set that must each be shown to meet the limit); undecided otherwise.
    """
    from ..study.box_study import REQUIREMENTS

    rows = []
    g0 = outcomes[(outcomes["kind"] == kind) & ~outcomes["reversed"]]
    for (U, step), g in g0.groupby(["speed", "step"], sort=False):
        row = {"Case": f"{step:g} m at {U:g} m/s"}
        for req in REQUIREMENTS:
            s = g[(g["set"] == "sample") & (g[req] != "—")][req]
            v = g[(g["set"] == "vertex") & (g[req] != "—")][req]
            if s.empty and v.empty:
                row[req] = "—"
                continue
            n = len(s)
            yes, und = int((s == "✔").sum()), int((s == "undecided").sum())
            low, high = (yes / n, (yes + und) / n) if n else (1.0, 1.0)
            # every corner must clear the limit by the band: a corner inside the band (undecided) is
            # not shown to meet it and counts as failing, so a corner that rounding moves between ✘ and
            # undecided cannot move the case's verdict
            corners_fail = bool((v != "✔").any())
            if low >= fraction and not corners_fail:
                row[req] = "✔"
            elif high < fraction or corners_fail:
                row[req] = "✘"
            else:
                row[req] = "undecided"
        rows.append(row)
    return pd.DataFrame(rows)
