"""Time mixed H2/H∞ LMI designs of the paper's problem (auvlib.control.mixed.mixed_design).

Run: ``PYTHONPATH=. .venv/bin/python benchmarks/bench_mixed.py [repeats]``.  Each
design includes building the plant, all LMI passes (Clarabel via cvxpy), the
recomputation of the closed-loop norms and the exact-plant verification.  The
first design of each problem structure also compiles the cached cvxpy problem;
that cold time is printed separately.  Not a test: no timing is asserted.
"""

import statistics
import sys
import time
import warnings

from auvlib.control.lmi_passes import _df_problem
from auvlib.control.mixed import mixed_design
from auvlib.study.mixed_search import MATLAB_PARTITIONS

CASES = [
    ("pure H-inf, all outputs", {"h2_channels": ()}),
    ("pure H2, all outputs", {"hinf_channels": ()}),
    ("weighted, all | all", {}),
    *[
        (f"weighted, {'+'.join(hi)} | {'+'.join(h2)}", {"hinf_channels": hi, "h2_channels": h2})
        for hi, h2 in MATLAB_PARTITIONS[:3]
    ],
    (
        "min H2 s.t. gamma <= 1.5, z1 | z2+z3",
        {"hinf_channels": ("z1",), "h2_channels": ("z2", "z3"), "objective": "min_h2", "gamma_bound": 1.5},
    ),
]


def timed(kw):
    t0 = time.perf_counter()
    d = mixed_design(**kw)
    return time.perf_counter() - t0, d


def main(repeats: int = 7):
    warnings.simplefilter("ignore")
    _df_problem.cache_clear()
    all_warm = []
    print(f"{'case':42s} {'cold ms':>8s} {'median ms':>10s} {'min ms':>8s} {'passes':>6s}")
    for name, kw in CASES:
        cold, d = timed(kw)
        ts = [timed(kw)[0] for _ in range(repeats)]
        all_warm += ts
        print(
            f"{name:42s} {cold * 1e3:8.1f} {statistics.median(ts) * 1e3:10.1f} {min(ts) * 1e3:8.1f} "
            f"{len(d.info['passes']):6d}"
        )
    print(
        f"median over all warm designs: {statistics.median(all_warm) * 1e3:.1f} ms "
        f"({len(all_warm)} designs; goal < 500 ms)"
    )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 7)
