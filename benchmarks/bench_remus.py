"""Benchmark: one 300-s depth change of the nonlinear REMUS 100 at 200 Hz (goal: <= 1 s).

Usage: .venv/bin/python benchmarks/bench_remus.py [--runs 5 --duration 300 --dt 0.005 --speed 1.0]
Prints the median wall time of simulate_depth_change with a simple PD autopilot
(a Python call every step, 60 000 steps), and the run's metrics once.
"""

import argparse
import statistics
import time

from auvlib.vehicle.depth_run import simulate_depth_change, step_metrics
from auvlib.vehicle.remus import Remus100


class PD:
    """Cascaded P (depth → pitch) and PD (pitch → fin); positive fin dives."""

    def __init__(self, k_depth=0.08, k_pitch=2.0, k_rate=1.5, max_pitch=0.5):
        self.k_depth, self.k_pitch, self.k_rate, self.max_pitch = k_depth, k_pitch, k_rate, max_pitch

    def reset(self, depth, pitch):
        pass

    def step(self, depth_ref, depth, pitch, pitch_rate):
        theta_ref = -self.k_depth * (depth_ref - depth)  # nose down to go deeper
        theta_ref = max(-self.max_pitch, min(self.max_pitch, theta_ref))
        return -(self.k_pitch * (theta_ref - pitch) - self.k_rate * pitch_rate)


ap = argparse.ArgumentParser()
ap.add_argument("--runs", type=int, default=5)
ap.add_argument("--duration", type=float, default=300.0)
ap.add_argument("--dt", type=float, default=0.005)
ap.add_argument("--speed", type=float, default=1.0)
a = ap.parse_args()
veh = Remus100(speed=a.speed)
times = []
for _ in range(a.runs):
    t0 = time.perf_counter()
    res = simulate_depth_change(PD(), vehicle=veh, step=10.0, duration=a.duration, dt=a.dt, noise_depth_sd=0.01)
    times.append(time.perf_counter() - t0)
m = step_metrics(res)
print(
    f"{len(res.t) - 1} steps ({a.duration:g} s at dt = {a.dt:g} s, U = {a.speed:g} m/s): "
    f"median {statistics.median(times):.3f} s over {a.runs} runs (min {min(times):.3f}, max {max(times):.3f})"
)
print(
    f"settling {m['settling_time']:.1f} s (hard-over bound {m['settling_lower_bound']:.1f} s), "
    f"max pitch {m['max_pitch_deg']:.1f} deg, max fin {m['max_fin_deg']:.1f} deg, diverged {m['diverged']}"
)
