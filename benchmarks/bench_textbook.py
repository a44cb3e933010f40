"""Benchmark: an H∞ mixed-sensitivity design of Skogestad & Postlethwaite's Example 2.11, ours and python-control's.

G = 200/((10s+1)(0.05s+1)²), W1 = (s/1.5 + 10)/(s + 10⁻³), W2 = 1 (no W3), the problem of
:func:`auvlib.control.mixed.textbook_problem`, where python-control's ``mixsyn`` (augw +
SLICOT's own γ-iteration ``sb10ad``) also works.  Both are timed in the same run,
interleaved, after a warm-up:

* ours: :func:`auvlib.control.synthesis.hinf_design` (γ search to rtol 1e-7, central
  controller at 1.005 γ_opt) and :func:`auvlib.control.verify.verify_design`;
* python-control: ``control.mixsyn(G, W1, W2, None)``, which returns the controller at its
  γ estimate and verifies nothing.

Prints the median and minimum of each, their ratio, and both γ.  Not a test (no timing is
asserted anywhere).

Run from the repository root::

    .venv/bin/python benchmarks/bench_textbook.py [--repeat 30]
"""

from __future__ import annotations

import argparse
import statistics
import time
import warnings

import control as ct

from auvlib.control.mixed import textbook_problem
from auvlib.control.synthesis import hinf_design
from auvlib.control.verify import verify_design


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=30)
    a = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    tb = textbook_problem()
    G, W = tb["G"], tb["weights_hinf"]

    def ours():
        d = hinf_design(G, W)
        return d.gamma_opt, verify_design(d).ok

    def theirs():
        return ct.mixsyn(G, W.W1, W.W2, None)[2][0], None

    runs = {"auvlib hinf_design + verify_design": ours, "python-control mixsyn": theirs}
    times = {k: [] for k in runs}
    result = {k: f() for k, f in runs.items()}  # warm-up
    for _ in range(a.repeat):
        for k, f in runs.items():
            t0 = time.perf_counter()
            result[k] = f()
            times[k].append(time.perf_counter() - t0)
    med = {k: statistics.median(v) for k, v in times.items()}
    for k, v in times.items():
        g, ok = result[k]
        tail = "" if ok is None else f", verified {ok}"
        print(f"{k:36s} median {med[k] * 1e3:6.1f} ms, min {min(v) * 1e3:6.1f} ms; gamma {g:.6f}{tail}")
    ours_k, theirs_k = list(runs)
    print(f"ratio (ours / python-control, medians): {med[ours_k] / med[theirs_k]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
