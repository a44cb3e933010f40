"""Time one H∞ design of the paper's problem, including the γ search and the verification.

Run: ``.venv/bin/python benchmarks/bench_design.py``.  Prints the median of several runs;
not a test (no timing is asserted anywhere).
"""

import statistics
import time
import warnings

from auvlib.control.synthesis import hinf_design
from auvlib.control.verify import verify_design


def one():
    t0 = time.perf_counter()
    d = hinf_design()
    v = verify_design(d)
    return time.perf_counter() - t0, d, v


def main(repeats: int = 20):
    warnings.simplefilter("ignore")
    one()  # warm-up (imports, caches)
    times = []
    for _ in range(repeats):
        dt, d, v = one()
        times.append(dt)
    print(
        f"H-inf design + gamma search + verification: median {statistics.median(times) * 1e3:.1f} ms, "
        f"min {min(times) * 1e3:.1f} ms over {repeats} runs"
    )
    print(f"gamma_opt = {d.gamma_opt:.6g}, gamma = {d.gamma:.6g}, verified = {v.ok}")


if __name__ == "__main__":
    main()
