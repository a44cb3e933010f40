"""Benchmark: 1000 nonlinear 300-s depth changes at 200 Hz in one batched run (goal: <= 10 s on 2 cores).

Usage: .venv/bin/python benchmarks/bench_fleet.py [--runs 1000 --kind study|robust|pid --speed 1.0 --step 10
--duration 300 --dt 0.005 --serial 3 --threads 2 --cold --strict-timing]

The vehicles are REMUS 100s at ``--speed`` whose fin moment M_uuδs is Prestero's times a
factor drawn uniformly from [0.5, 1.2] (``--seed``).  Prints, in a table: the first call of
the compiled kernels (numba compiling them, or loading them from its cache; ``--cold``
forces a compile into a temporary cache), the batched run of all ``--runs`` vehicles
(:func:`auvlib.vehicle.fleet.simulate_fleet`, compile excluded), ``--serial`` one-by-one runs
(:func:`auvlib.vehicle.remus.simulate_depth_change` + ``step_metrics``) and their time scaled to
``--runs``, and the speed-up.  The one-by-one runs' metrics are compared with the batched
ones (exit status 1 if they differ beyond 1e-9); with ``--strict-timing`` the status is
also 1 if the batched run misses the goal (by default timings are only reported: the
machine may be shared, and the load average is printed).
"""

import argparse
import math
import os
import sys
import tempfile
import time

GOAL_SECONDS = 10.0

ap = argparse.ArgumentParser()
ap.add_argument("--runs", type=int, default=1000)
ap.add_argument("--kind", choices=("study", "robust", "pid"), default="study")
ap.add_argument("--speed", type=float, default=1.0)
ap.add_argument("--step", type=float, default=10.0)
ap.add_argument("--duration", type=float, default=300.0)
ap.add_argument("--dt", type=float, default=0.005)
ap.add_argument("--serial", type=int, default=3, help="one-by-one runs timed and compared")
ap.add_argument("--threads", type=int, default=None, help="numba threads (default: numba's, one per core)")
ap.add_argument("--seed", type=int, default=0)
ap.add_argument("--cold", action="store_true", help="compile into an empty cache instead of loading numba's")
ap.add_argument("--strict-timing", action="store_true")
a = ap.parse_args()

if a.cold:  # before numba is imported: its cache directory is read once
    os.environ["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="bench_fleet_numba_")

import numba  # noqa: E402
import numpy as np  # noqa: E402

from auvlib.vehicle.autopilot import make_autopilot  # noqa: E402
from auvlib.vehicle.depth_run import simulate_depth_change, step_metrics  # noqa: E402
from auvlib.vehicle.fleet import METRIC_KEYS, matches_numpy_products, simulate_fleet  # noqa: E402
from auvlib.vehicle.remus import Remus100, remus_params  # noqa: E402

if a.threads:
    numba.set_num_threads(a.threads)
rng = np.random.default_rng(a.seed)
muuds = remus_params().Muuds
vehicles = [Remus100(speed=a.speed, params={"Muuds": muuds * f}) for f in rng.uniform(0.5, 1.2, a.runs)]
autopilot = make_autopilot(a.kind, a.speed, a.dt)
run = {"step": a.step, "duration": a.duration, "dt": a.dt}

t0 = time.perf_counter()
simulate_fleet(autopilot, vehicles[:1], step=a.step, duration=10 * a.dt, dt=a.dt)
t_first = time.perf_counter() - t0

load = os.getloadavg()[0]
t0, c0 = time.perf_counter(), time.process_time()
fleet = simulate_fleet(autopilot, vehicles, **run)
t_batch, c_batch = time.perf_counter() - t0, time.process_time() - c0

k = max(0, min(a.serial, a.runs))
rows = fleet.metrics()
worst = 0.0
t0 = time.perf_counter()
serial = [
    step_metrics(simulate_depth_change(make_autopilot(a.kind, a.speed, a.dt), vehicle=v, **run)) for v in vehicles[:k]
]
t_serial = time.perf_counter() - t0
for m, row in zip(serial, rows, strict=False):
    for key in METRIC_KEYS:
        x, y = m[key], row[key]
        if x == y:
            continue
        worst = max(worst, math.inf if key == "diverged" or None in (x, y) else abs(float(x) - float(y)))
t_scaled = t_serial / k * a.runs if k else math.nan

steps = int(round(a.duration / a.dt))
print(
    f"{a.runs} runs of {a.duration:g} s at dt = {a.dt:g} s ({steps} steps each), {a.kind} autopilot, "
    f"U = {a.speed:g} m/s, {a.step:g} m step; {numba.get_num_threads()} numba threads; "
    f"load average {load:.2f} on {os.cpu_count()} cores before the batched run"
)
table = [
    ("first call (numba " + ("compile" if a.cold else "compile or cache load") + ")", t_first, ""),
    (f"batched, {a.runs} runs", t_batch, f"CPU {c_batch:.1f} s; {t_batch / (a.runs * steps) * 1e9:.0f} ns a step"),
    (f"one by one, {k} runs", t_serial, ""),
    (f"one by one, scaled to {a.runs}", t_scaled, ""),
]
width = max(len(r[0]) for r in table)
print(f"{'':{width}}  {'time (s)':>9}")
for name, t, note in table:
    print(f"{name:{width}}  {t:9.2f}  {note}")
print(f"{'speed-up':{width}}  {t_scaled / t_batch:8.0f}x")
print(
    f"diverged {int(fleet.diverged.sum())}; settling time median {np.median(fleet.settling_time):.2f} s, "
    f"max {np.max(fleet.settling_time):.2f} s (hard-over bound median {np.median(fleet.settling_lower_bound):.2f} s)"
)
exact = matches_numpy_products(autopilot)
print(
    f"one-by-one vs batched metrics ({k} runs): largest difference {worst:.3g}"
    + ("" if exact else " (numpy's BLAS sums the controller products in another order: see auvlib.vehicle.fleet)")
)
status = 0
if exact and worst > 1e-9:
    print("FAIL: the batched metrics differ from the one-by-one runs")
    status = 1
if a.strict_timing and t_batch > GOAL_SECONDS:
    print(f"FAIL: the batched run took {t_batch:.1f} s, goal {GOAL_SECONDS:g} s")
    status = 1
sys.exit(status)
