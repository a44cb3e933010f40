"""Print the OpenBLAS kernel numpy uses here (for make test-portable).

With ``--check``, exercise the kernel first (a matrix product, an LU solve and an
eigenvalue problem): a kernel the CPU cannot execute (OPENBLAS_CORETYPE=SkylakeX on a
CPU without AVX-512) kills the process with SIGILL, so the exit status tells the
Makefile whether to skip it.
"""

import sys

import numpy as np
from threadpoolctl import threadpool_info

if "--check" in sys.argv:
    a = np.random.default_rng(0).standard_normal((64, 64))
    np.linalg.eigvals(a @ a.T + np.linalg.solve(a, a))

print(", ".join(f"{i['internal_api']} {i.get('architecture')}" for i in threadpool_info()) or "unknown")
