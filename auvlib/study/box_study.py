"""Robust performance on the vehicle: the nonlinear Monte Carlo over the REMUS coefficient box.

Every sample of the box (:mod:`auvlib.vehicle.coefficient_box`: ``montecarlo.samples`` random
samples and the 512 corners) is flown by the study autopilot, by its version designed over
the box (``"robust"``) and by the PID baseline, each scheduled at the nominal speed of the
case, for the 10 m and 1 m depth changes at 1, 1.5, 2 and 2.5 m/s, and once more for the
10 m change under a constant 1 N m pitch moment.  The runs are batched
(:func:`~auvlib.vehicle.fleet.simulate_fleet`: one compiled loop over the vehicles of a
batch); batches run one after another, on local processes or on a Dask cluster.

The specification over the box (:func:`requirement_outcomes`) is the section-3 one of the
chapter Beyond the paper, per sample: overshoot ≤ 5 %, no windup (the fin spends less than
``max_fin_limit_after_arrival_s`` at its limit once the vehicle is in the 2 % band),
``max |θ|`` ≤ 30°, steady error under the moment < 1 cm, settling within the cap of the case
(:func:`~auvlib.vehicle.specification.settling_cap`) or 1.5 × the
sample's hard-over bound where that is larger, and no later than the PID on the same
sample.  Each verdict is ✔, ✘ or undecided with the band of
:func:`~auvlib.vehicle.specification.verdict_band` (1 % of the limit,
:func:`~auvlib.base.verdicts.verdict`), so that round-off cannot flip it.

Samples whose stern plane reverses the steady depth rate
(:func:`~auvlib.vehicle.remus_linear.control_reversed`) are counted apart: no controller
with integral action stabilises both them and the nominal vehicle (their hard-over descent,
a large-signal run, can still reach the new depth, slowly).  So are, for the steady error
alone, the samples that no fin within its limit holds at depth under the moment
(:func:`~auvlib.vehicle.remus_linear.depth_hold_trim`, column ``no trim under M_d``): there
the error grows whatever the controller does.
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
from ..base.validate import check_autopilot_speed, check_count, check_range
from ..vehicle.specification import settling_cap

__all__ = [
    "REQUIREMENTS",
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
    "settling no later than the PID",
)


@cache
def _data() -> dict:
    with open(DATA_DIR / "remus_box.json", encoding="utf-8") as f:
        return json.load(f)


def montecarlo_config() -> dict:
    """``montecarlo`` of ``data/remus_box.json``: samples, speeds, steps, durations, disturbance, batch size.

    Returns
    -------
    dict
        A copy of the section: ``samples``, ``speeds_m_s``, ``steps_m``, ``durations_s``
        (by step), ``disturbance_duration_s``, ``disturbance_step_m``,
        ``disturbance_N_m``, ``bound_factor``, ``fin_limit_deg``, ``dt_s``, ``batch`` (and
        the ``_comment`` that explains them).

    Examples
    --------
    >>> from auvlib.study import montecarlo_config
    >>> cfg = montecarlo_config()
    >>> cfg["samples"], cfg["speeds_m_s"], cfg["steps_m"]
    (1000, [1.0, 1.5, 2.0, 2.5], [10.0, 1.0])
    """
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
    """The batches of a Monte Carlo: a list of dicts, each one ``run_task`` call.

    Each batch holds up to ``montecarlo.batch`` vehicles of one (autopilot, speed, step,
    disturbance) case; the vehicles are named by their set (``"sample"``/``"vertex"``) and index.
    ``cases``: ``"all"``, ``"steps"`` (the depth changes only) or ``"disturbance"`` (the disturbed
    change only), so that a long Monte Carlo can be run in parts. The other arguments are
    those of :func:`run_box_montecarlo`.

    Raises
    ------
    auvlib.base.errors.ParameterError
        Unknown ``cases``, a sample count below 1, a bad seed, an empty or unknown
        ``kinds``, an empty ``speeds`` or ``steps``, a speed or step out of range.
    """
    if cases not in ("all", "steps", "disturbance"):
        raise ParameterError(f"cases: expected 'all', 'steps' or 'disturbance', got {cases!r}")
    from ..vehicle.coefficient_box import remus_box

    cfg = montecarlo_config()
    n = check_count(cfg["samples"] if samples is None else samples, "samples")
    box = remus_box()
    box.samples(1, seed)  # checks the seed before anything else
    speeds = tuple(cfg["speeds_m_s"]) if speeds is None else tuple(speeds)
    steps = tuple(cfg["steps_m"]) if steps is None else tuple(steps)
    kinds = tuple(kinds)
    from ..vehicle.autopilot import KINDS
    from ..vehicle.remus import _MAX_STEP_M

    for name, values in (("kinds", kinds), ("speeds", speeds), ("steps", steps)):
        if not values:
            raise ParameterError(f"{name}: must name at least one, got an empty sequence")
    unknown = [k for k in kinds if k not in KINDS]
    if unknown:
        raise ParameterError(f"kinds: expected autopilots among {', '.join(KINDS)}, got {unknown[0]!r}")
    speeds = tuple(check_autopilot_speed(U) for U in speeds)
    steps = tuple(check_range(s, "steps", "a depth change in m", -_MAX_STEP_M, _MAX_STEP_M) for s in steps)
    if 0.0 in steps:
        raise ParameterError("steps: a depth change of 0 m has no step response")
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
    """Run one batch (``tasks``) and return its metrics as lists (picklable, for processes and Dask)."""
    from ..vehicle import fleet
    from ..vehicle.autopilot import make_autopilot
    from ..vehicle.coefficient_box import remus_box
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
        ``"all"``, ``"steps"`` (the depth changes only) or ``"disturbance"`` (the disturbed
        change only), so that a long Monte Carlo can be run in parts.

    Returns
    -------
    pandas.DataFrame
        ``kind, speed, step, disturbance, set, index, reversed``, the depth-hold trim under
        the moment (``hold_pitch_deg``, ``hold_fin_deg``), the nine box parameters and the
        metrics of :class:`~auvlib.vehicle.fleet.FleetRun` (``overshoot_frac``,
        ``settling_time``, ``max_pitch_deg``, ``time_at_fin_limit_s``,
        ``fin_limit_after_band_s``, ``steady_state_error``, ``settling_lower_bound``,
        ``diverged``), one row per run, batch by batch in the order of the cases.

    Raises
    ------
    auvlib.base.errors.ParameterError
        Unknown ``cases``, a sample count below 1 or a bad seed (before anything runs).

    Examples
    --------
    >>> from auvlib.study import run_box_montecarlo
    >>> runs = run_box_montecarlo(
    ...     samples=2, kinds=("study", "pid"), speeds=(1.0,), steps=(1.0,), vertices=False
    ... )
    >>> runs[["kind", "step", "disturbance"]].drop_duplicates().values.tolist()
    [['study', 1.0, 0.0], ['study', 10.0, 1.0], ['pid', 1.0, 0.0], ['pid', 10.0, 1.0]]
    >>> len(runs), bool(runs["diverged"].any())
    (8, False)
    """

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
    """Whether no depth-hold trim lies within the fin limit of the Monte Carlo and the pitch requirement.

    The trim is :func:`~auvlib.vehicle.remus_linear.depth_hold_trim`, in degrees. It is
    compared with the limits with the verdict band: a trim beyond a limit by more than the
    band, or none at all (NaN), cannot be held by any controller.

    Parameters
    ----------
    hold_fin_deg, hold_pitch_deg : array_like of float
        Fin angle and pitch (deg) that hold the depth under the moment, per run (NaN: no
        trim exists).

    Returns
    -------
    numpy.ndarray of bool
        True where no trim within the limits exists.

    Examples
    --------
    >>> from auvlib.study import no_trim_within_limits
    >>> no_trim_within_limits([5.0, 20.0, float("nan")], [10.0, 10.0, 1.0]).tolist()
    [False, True, True]
    """
    from ..vehicle.specification import verdict_band

    band = verdict_band()
    fin, pitch = np.abs(np.asarray(hold_fin_deg, float)), np.abs(np.asarray(hold_pitch_deg, float))
    fin_lim = float(montecarlo_config()["fin_limit_deg"])
    pitch_lim = float(_requirements()["max_pitch_deg"])
    return np.isnan(fin) | np.isnan(pitch) | (fin > fin_lim * (1.0 + band)) | (pitch > pitch_lim * (1.0 + band))


def _verdict(values, limits, band: float) -> np.ndarray:
    """✔ / ✘ / undecided per run (:func:`~auvlib.base.verdicts.verdict`), vectorised over runs."""
    from ..base.verdicts import verdict

    return np.array([verdict(float(v), float(lim), band) for v, lim in zip(values, limits, strict=True)], dtype=object)


def requirement_outcomes(runs):
    """Per sample, case and autopilot: each requirement's verdict (✔, ✘, undecided), one row per sample.

    The 10 m rows get the steady error of the same sample's disturbed run; every row gets the
    PID's settling time on the same sample for the comparison (the PID's own rows compare
    with themselves and are ✔ there by definition: the requirement is the study's).

    Parameters
    ----------
    runs : pandas.DataFrame
        Runs of :func:`run_box_montecarlo` (with the PID among the autopilots for the
        comparison, and the disturbed case for the steady error).

    Returns
    -------
    pandas.DataFrame
        The undisturbed runs, with ``settling limit (s)``, ``steady error (cm)``,
        ``hold fin under M_d (deg)``, ``no trim under M_d``, ``pid settling (s)``, one
        column per :data:`REQUIREMENTS` (✔, ✘, ``undecided`` or ``—`` where the
        requirement does not apply) and ``all met``.

    Examples
    --------
    >>> from auvlib.study import REQUIREMENTS, requirement_outcomes, run_box_montecarlo
    >>> runs = run_box_montecarlo(
    ...     samples=2, kinds=("study", "pid"), speeds=(1.0,), steps=(1.0,), vertices=False
    ... )
    >>> out = requirement_outcomes(runs)
    >>> out["kind"].tolist(), out["all met"].tolist()
    (['study', 'study', 'pid', 'pid'], [True, True, False, False])
    >>> out.loc[2, list(REQUIREMENTS)].tolist()
    ['✘', '✔', '✔', '—', '✘', '—']
    """

    from ..base.verdicts import verdict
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
    rows["settling no later than the PID"] = [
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

    Parameters
    ----------
    outcomes : pandas.DataFrame
        The rows of :func:`requirement_outcomes`.

    Returns
    -------
    pandas.DataFrame
        Columns ``autopilot``, ``speed U (m/s)``, ``step (m)``, ``samples``, the reversed and
        no-trim counts of samples and corners, ``<requirement> met`` for each of
        :data:`REQUIREMENTS` (NaN where it applies to no sample), ``all met``,
        ``undecided runs``, ``corners all met`` (``None`` without corners),
        ``corners failing``, ``worst overshoot (%)``, ``worst settling / limit`` and
        ``worst max |θ| (deg)``.

    Examples
    --------
    >>> from auvlib.study import box_summary, requirement_outcomes, run_box_montecarlo
    >>> runs = run_box_montecarlo(
    ...     samples=2, kinds=("study", "pid"), speeds=(1.0,), steps=(1.0,), vertices=False
    ... )
    >>> s = box_summary(requirement_outcomes(runs))
    >>> s[["autopilot", "samples", "overshoot met", "all met"]].values.tolist()
    [['study', 2, 1.0, 1.0], ['pid', 2, 0.0, 0.0]]
    >>> bool(s.loc[0, "worst settling / limit"] < 1 < s.loc[1, "worst settling / limit"])
    True
    """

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
