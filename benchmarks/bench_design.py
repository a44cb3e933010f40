"""Time one H∞ design of the paper's problem, including the γ search and the verification.

Run: ``.venv/bin/python benchmarks/bench_design.py``.  Prints the median of several runs of
the whole design (``hinf_design`` + ``verify_design``) and of its parts, and what the
windowed γ search buys: the plain bisection (``window=False``) and the windowed one, timed in
the same run, with their number of feasibility tests and the same γ_opt.  Not a test (no
timing is asserted anywhere).
"""

import statistics
import time
import warnings

from auvlib.control import _gamma_search
from auvlib.control.synthesis import hinf_controller, hinf_design, hinf_gamma_opt, prepare
from auvlib.control.verify import verify_design


def _median_ms(fun, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fun()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e3, min(times) * 1e3


def _tests(P, **kw):
    """γ_opt and the number of full feasibility tests the search made."""
    calls = []
    test = _gamma_search.GammaTest.__call__

    def counted(self, g):
        calls.append(g)
        return test(self, g)

    _gamma_search.GammaTest.__call__ = counted
    try:
        g = hinf_gamma_opt(P, **kw)
    finally:
        _gamma_search.GammaTest.__call__ = test
    return g, len(calls)


def main(repeats: int = 20):
    warnings.simplefilter("ignore")
    d = hinf_design()
    v = verify_design(d)
    P = d.P
    parts = {
        "design + verification (hinf_design, verify_design)": lambda: verify_design(hinf_design()),
        "  prepare (plant, weights, generalised plants)": prepare,
        "  gamma search, windowed (the default)": lambda: hinf_gamma_opt(P),
        "  gamma search, plain bisection (window=False)": lambda: hinf_gamma_opt(P, window=False),
        "  central controller at gamma (hinf_controller)": lambda: hinf_controller(P, d.gamma),
        "  verification (verify_design)": lambda: verify_design(d),
    }
    for name, fun in parts.items():
        fun()  # warm-up
        med, low = _median_ms(fun, repeats)
        print(f"{name:52s} median {med:6.1f} ms, min {low:6.1f} ms over {repeats} runs")
    (g_w, n_w), (g_p, n_p) = _tests(P), _tests(P, window=False)
    print(f"feasibility tests: windowed {n_w}, plain {n_p}; same gamma_opt bit for bit: {g_w == g_p}")
    print(f"gamma_opt = {d.gamma_opt:.6g}, gamma = {d.gamma:.6g}, verified = {v.ok}")


if __name__ == "__main__":
    main()
