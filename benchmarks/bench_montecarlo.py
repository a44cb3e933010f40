"""Benchmark: batched Monte Carlo (auvlib.uncertain.montecarlo) versus a per-sample python-control loop.

Both analyse the same random plants of the Section-6 box with the paper's H∞
controller: a unit depth step on 0–30 s (dt = 0.01 s) and ‖S‖∞.

* batched: :func:`auvlib.uncertain.montecarlo.monte_carlo` on all ``--samples`` plants
  (also computes θ, u, ‖T‖∞, stability and the step metrics);
* loop: for each plant ``control.step_response(control.feedback(G*K, 1), T=t)``
  and ``auvlib.control.norms.hinf_norm`` of S from :func:`auvlib.control.loops.loop_functions`,
  on the first ``--subset`` plants only; its time is extrapolated linearly
  (per sample × ``--samples``), which the output says.

Prints both timings, the speed ratio and the largest disagreement (step
values on the whole grid, ‖S‖∞ relative), and exits with status 1 if the two
disagree beyond ``--step-tol`` / ``--norm-tol``.  With ``--strict-timing``
it also exits 1 if the goals (< 2 s for the batched run, ≥ 20× faster) are
missed; by default timings are only reported (the machine may be shared).

With ``--expm`` it only compares :func:`auvlib.uncertain.montecarlo.batched_expm` with
``scipy.linalg.expm`` on the stacks the Monte Carlo exponentiates (one
500-sample chunk of closed-loop matrices at both step sizes) and on 10 000
random 8×8 matrices: the measurement behind keeping ``batched_expm``.

Run from the repository root::

    PYTHONPATH=. python benchmarks/bench_montecarlo.py
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import control as ct
import numpy as np
import scipy.linalg as la

from auvlib.control.loops import loop_functions
from auvlib.control.norms import hinf_norm
from auvlib.control.synthesis import hinf_design
from auvlib.uncertain.batched_step import DT, FINE_WINDOW, batched_expm, step_time_grid
from auvlib.uncertain.loop_batch import closed_loop_batch
from auvlib.uncertain.montecarlo import default_workers, monte_carlo
from auvlib.uncertain.perturbed import perturbed_plant
from auvlib.uncertain.uncertainty import sample_factors

GOAL_SECONDS = 2.0
GOAL_RATIO = 20.0


def compare_expm(K, f, repeat: int = 15) -> int:
    """Time ``batched_expm`` against ``scipy.linalg.expm`` (interleaved runs) and print the agreement."""
    b = closed_loop_batch(K, f[:500])
    n = b.n
    stacks = {}
    for dt in (DT, FINE_WINDOW[0] / FINE_WINDOW[1]):
        M = np.zeros((b.size, n + 1, n + 1))
        M[:, :n, :n] = b.A * dt
        M[:, :n, n] = b.B * dt
        stacks[f"{b.size} closed loops, dt = {dt:g} s"] = M
    stacks["10000 random 8x8"] = np.random.default_rng(0).standard_normal((10000, 8, 8))
    print(f"{'stack':36s} {'batched min/median (ms)':>24s} {'scipy min/median (ms)':>22s} {'rel. diff':>10s}")
    for name, M in stacks.items():
        ts = {"batched": [], "scipy": []}
        for _ in range(max(1, repeat)):
            for key, fun in (("batched", batched_expm), ("scipy", la.expm)):
                t0 = time.perf_counter()
                fun(M)
                ts[key].append(time.perf_counter() - t0)
        ref = la.expm(M)
        diff = float(np.max(np.abs(batched_expm(M) - ref)) / np.max(np.abs(ref)))
        cells = [f"{min(v) * 1e3:.1f} / {statistics.median(v) * 1e3:.1f}" for v in (ts["batched"], ts["scipy"])]
        print(f"{name:36s} {cells[0]:>24s} {cells[1]:>22s} {diff:10.1e}")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=10000)
    ap.add_argument("--subset", type=int, default=200, help="plants analysed by the per-sample loop")
    ap.add_argument("--seed", type=int, default=None, help="default: the study seed (data/model.json)")
    ap.add_argument("--repeat", type=int, default=3, help="batched runs; the fastest is reported")
    ap.add_argument("--workers", type=int, default=None, help=f"threads (default {default_workers()})")
    ap.add_argument("--step-tol", type=float, default=1e-7, help="max |z_batched - z_loop| (m)")
    ap.add_argument("--norm-tol", type=float, default=1e-7, help="max relative ‖S‖∞ difference")
    ap.add_argument("--strict-timing", action="store_true")
    ap.add_argument("--expm", action="store_true", help="only compare batched_expm with scipy.linalg.expm")
    a = ap.parse_args(argv)

    print("designing the H-infinity controller (eq. 18 weights) ...", flush=True)
    K = hinf_design().K
    f = sample_factors(max(a.samples, 500) if a.expm else a.samples, a.seed)
    if a.expm:
        return compare_expm(K, f, a.repeat * 5)
    t = step_time_grid()
    m = min(a.subset, a.samples)

    monte_carlo(K, f[: min(200, a.samples)], workers=a.workers)  # warm-up
    runs = []
    for _ in range(max(1, a.repeat)):
        t0 = time.perf_counter()
        res = monte_carlo(K, f, workers=a.workers)
        runs.append(time.perf_counter() - t0)
    t_batch = min(runs)

    sub = monte_carlo(K, f[:m], store=True, workers=a.workers)
    same_rows = bool(
        np.allclose(sub.frame["S_peak"].to_numpy(), res.frame["S_peak"].to_numpy()[:m], rtol=1e-12, atol=0.0)
    )

    t0 = time.perf_counter()
    z_loop = np.empty((m, t.size))
    s_loop = np.empty(m)
    for i in range(m):
        G = perturbed_plant(f[i])
        z_loop[i] = ct.step_response(ct.feedback(G * K, 1), T=t).outputs
        s_loop[i] = hinf_norm(loop_functions(G, K).S)[0]
    t_loop_sub = time.perf_counter() - t0
    per_sample = t_loop_sub / m
    t_loop = per_sample * a.samples

    step_err = float(np.max(np.abs(sub.trajectories["z"] - z_loop)))
    s_b = sub.frame["S_peak"].to_numpy()
    norm_err = float(np.max(np.abs(s_b - s_loop) / s_loop))
    ratio = t_loop / t_batch

    tm = res.info["timings"]
    print(
        f"samples                 {a.samples} (seed {'study' if a.seed is None else a.seed}), "
        f"step grid 0-30 s, {t.size} points; workers {res.info['workers']}"
    )
    print(
        f"batched                 {t_batch:.3f} s  (fastest of {len(runs)}: "
        + ", ".join(f"{x:.3f}" for x in runs)
        + ")"
    )
    print("  time split (summed)   " + ", ".join(f"{k} {v:.3f}" for k, v in tm.items()))
    print(
        f"per-sample loop         {t_loop_sub:.3f} s for {m} samples = {per_sample * 1e3:.2f} ms/sample; "
        f"extrapolated to {a.samples}: {t_loop:.1f} s"
    )
    print(f"speed ratio             {ratio:.0f}x (loop extrapolated / batched)")
    print(f"max |z| disagreement    {step_err:.3e} m over {m} samples x {t.size} times (tol {a.step_tol:g})")
    print(f"max ‖S‖∞ rel. disagr.   {norm_err:.3e} (tol {a.norm_tol:g})")
    print(f"state-space check of ‖S‖∞ (batched): {res.info['S_statespace_mismatch']:.3e}")
    print(f"subset rows identical to the full run: {same_rows}")
    print(f"stable fraction         {res.stable_fraction:.4f}; worst ‖S‖∞ {res.frame['S_peak'].max():.6f}")
    goals = t_batch < GOAL_SECONDS and ratio >= GOAL_RATIO
    print(f"goals (< {GOAL_SECONDS:g} s, >= {GOAL_RATIO:g}x): {'met' if goals else 'NOT met'}")

    ok = step_err <= a.step_tol and norm_err <= a.norm_tol and same_rows
    if not ok:
        print("FAIL: batched and per-sample results disagree beyond tolerance", file=sys.stderr)
        return 1
    if a.strict_timing and not goals:
        print("FAIL: timing goals missed (--strict-timing)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
