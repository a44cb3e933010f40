"""Benchmark: 1000 verified designs of the design-space sweep (goal: 20 s on 2 cores).

Usage: .venv/bin/python benchmarks/bench_sweep.py [--n1 40 --n2 25 --workers 2]
Prints the wall time of run_sweep, the time per design, and what share of the designs
were verified.
"""

import argparse
import time

from auvlib.study.sweep import grid, parse_axis, run_sweep

ap = argparse.ArgumentParser()
ap.add_argument("--n1", type=int, default=40)
ap.add_argument("--n2", type=int, default=25)
ap.add_argument("--workers", type=int, default=2)
a = ap.parse_args()
points = grid(parse_axis(f"0.25:4:{a.n1}:log", "W1-scale"), parse_axis(f"0.0003:0.03:{a.n2}:log", "W2"))
t0 = time.perf_counter()
df = run_sweep(points, workers=a.workers)
dt = time.perf_counter() - t0
print(
    f"{len(df)} designs in {dt:.1f} s ({dt / len(df) * 1e3:.1f} ms a design, {a.workers} workers); "
    f"verified {int(df['verified'].sum())}, with an error {int(df['error'].notna().sum())}"
)
