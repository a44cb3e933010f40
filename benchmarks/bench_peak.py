"""Benchmark: the two algorithms of auvlib.control.peak.maximise, each where the other could serve.

* sensitivity peaks of a Monte Carlo chunk (``--samples`` loops, |S| and |T|, the brackets of
  :func:`auvlib.uncertain.peaks.sensitivity_peaks`): the vectorised golden section on all
  intervals at once against one Brent search (``scipy.optimize.minimize_scalar``) per interval;
* the μ refinement of :func:`auvlib.uncertain.mu.mu_analysis` and the α(ω) refinement of
  :func:`auvlib.uncertain.margins.zero_exclusion_margin` (H∞ and H2 loops): Brent against a
  40-step golden section on the same intervals, counting evaluations of the function (one
  ``AB13MD`` call each for μ).

Prints the times, the evaluation counts and the largest relative difference of the values
found.  Timings are only reported (the machine may be shared).

Run from the repository root::

    PYTHONPATH=. python benchmarks/bench_peak.py
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np

from auvlib.control import peak
from auvlib.control.synthesis import h2_design, hinf_design
from auvlib.uncertain import margins, mu, peaks
from auvlib.uncertain.loop_batch import batch_poles, closed_loop_batch, prepare_controller
from auvlib.uncertain.uncertainty import sample_factors


def recorded(module, call):
    """The (fun, lo, hi, options) of every ``maximise`` call that ``call()`` makes in ``module``."""
    calls, original = [], module.maximise

    def spy(fun, lo, hi, **kw):
        calls.append((fun, lo, hi, kw))
        return original(fun, lo, hi, **kw)

    module.maximise = spy
    try:
        call()
    finally:
        module.maximise = original
    return calls


def counted(fun):
    n = [0]

    def f(x):
        n[0] += np.size(x)
        return fun(x)

    return f, n


def sensitivity(K, samples):
    Km = prepare_controller(K)
    batch = closed_loop_batch(Km, sample_factors(samples, seed=1))
    poles = batch_poles(batch.A)
    (fun, lo, hi, kw), *_ = recorded(peaks, lambda: peaks.sensitivity_peaks(Km, batch, poles=poles, check=False))
    t0 = time.perf_counter()
    wg, fg = peak.maximise(fun, lo, hi, **kw)
    t1 = time.perf_counter()
    # one interval at a time: the loop function of sample i alone (S for i < N, T after)
    N = samples
    g, a1, a0 = (np.concatenate([v, v]) for v in (-batch.speed * batch.b, batch.a1, batch.a0))
    fb = np.empty(2 * N)
    for i in range(2 * N):

        def one(w, i=i):
            Kw = Km.freqresp(np.array([w]))
            S2, T2 = peaks._loop_mags2(Kw.real, Kw.imag, np.array([w]), g[i], a1[i], a0[i])
            return float((S2 if i < N else T2)[0])

        fb[i] = peak.maximise(one, lo[i], hi[i], method="brent", log=True)[1]
    t2 = time.perf_counter()
    ok = np.isfinite(fg) & np.isfinite(fb)
    print(
        f"sensitivity peaks, {2 * N} intervals: golden (vectorised) {1e3 * (t1 - t0):.1f} ms, "
        f"Brent one by one {1e3 * (t2 - t1):.0f} ms ({(t2 - t1) / (t1 - t0):.0f}x); "
        f"largest |S|^2, |T|^2 difference {np.max(np.abs(fg[ok] / fb[ok] - 1)):.1e} relative, "
        f"golden higher for {int(np.sum(fg[ok] > fb[ok]))}, Brent for {int(np.sum(fb[ok] > fg[ok]))}"
    )


def scalar_refinements(name, module, call):
    calls = recorded(module, call)
    nb = ng = 0
    tb = tg = 0.0
    worst = 0.0
    for fun, lo, hi, kw in calls:
        f, n = counted(fun)
        t0 = time.perf_counter()
        _, vb = peak.maximise(f, lo, hi, **kw)
        t1 = time.perf_counter()
        nb += n[0]
        fv, n = counted(lambda w, fun=fun: np.array([fun(float(x)) for x in np.atleast_1d(w)]))
        t2 = time.perf_counter()
        _, vg = peak.maximise(fv, np.array([lo]), np.array([hi]), method="golden", iters=40, log=kw.get("log"))
        t3 = time.perf_counter()
        ng += n[0]
        tb, tg = tb + t1 - t0, tg + t3 - t2
        worst = max(worst, abs(float(vg[0]) / vb - 1))
        if float(vg[0]) > vb:
            print(f"  {name}: the golden section found the better point on [{lo:.3g}, {hi:.3g}]")
    if calls:
        print(
            f"{name}: {len(calls)} intervals; Brent {nb} evaluations, {tb:.2f} s; golden (40 steps) "
            f"{ng} evaluations, {tg:.2f} s; values differ by at most {worst:.1e} relative"
        )


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=500)
    a = ap.parse_args(argv)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        designs = {"H-infinity": hinf_design(), "H2": h2_design()}
    sensitivity(designs["H-infinity"].K, a.samples)
    for label, d in designs.items():
        scalar_refinements(f"mu peak, {label} loop", mu, lambda d=d: mu.mu_analysis(d.K))
        scalar_refinements(
            f"zero-exclusion dips, {label} loop", margins, lambda d=d: margins.zero_exclusion_margin(d.K)
        )


if __name__ == "__main__":
    main()
