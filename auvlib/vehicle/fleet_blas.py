"""Small matrix products of the fleet kernels in OpenBLAS's summation order (see the notes of
:mod:`auvlib.vehicle.fleet`), so that batched and one-by-one runs agree bit for bit.
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import njit
from numba.core import cgutils, types
from numba.extending import intrinsic

# OpenBLAS dgemv_t processes at most this many elements of a dot product per block
_NBMAX = 2048


# OpenBLAS ddot sums element by element (one FMA each) below this length
_DDOT_SCALAR = 16


@intrinsic
def _fma(typingctx, a, b, c):
    """a·b + c with one rounding (llvm.fma: the vfmadd instruction where the CPU has it)."""
    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        dbl = ir.DoubleType()
        fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(dbl, [dbl, dbl, dbl]), "llvm.fma.f64")
        return builder.call(fn, args)

    return sig, codegen


@njit(cache=True)
def _dot_lanes(G, XY, out):
    """out = G @ XY, lane by lane (a column of XY each), as OpenBLAS ddot below 16 elements: one FMA per element."""
    nl = out.shape[0]
    for ln in range(nl):
        out[ln] = 0.0
    for j in range(G.shape[0]):
        g = G[j]
        for ln in range(nl):
            out[ln] = _fma(g, XY[j, ln], out[ln])


@njit(cache=True)
def _gemv_lanes(M, XY, X, kinds, nb):
    """X = M @ XY, lane by lane (a column each), in the order of OpenBLAS dgemv_t (numpy's M @ v, M row-major).

    Each row is one dot product: its first ``nb`` (a multiple of 4) elements by the row's
    block kernel (``kinds``: 0 the 4×4 AVX2 block, four FMA lanes; 1 the 4×2 SSE2 block,
    two lanes; 2 the 4×1 block, four lanes in two registers), then the 1–3 remaining
    elements as the C tail compiles them (with FMA contraction).
    """
    nrow, ncol = M.shape
    nl = X.shape[1]
    m3 = ncol - nb
    for j in range(nrow):
        kind = kinds[j]
        for ln in range(nl):
            a0 = a1 = a2 = a3 = 0.0
            i = 0
            while i < nb:
                if kind == 0:
                    a0 = _fma(M[j, i], XY[i, ln], a0)
                    a1 = _fma(M[j, i + 1], XY[i + 1, ln], a1)
                    a2 = _fma(M[j, i + 2], XY[i + 2, ln], a2)
                    a3 = _fma(M[j, i + 3], XY[i + 3, ln], a3)
                elif kind == 1:
                    a0 += M[j, i] * XY[i, ln]
                    a1 += M[j, i + 1] * XY[i + 1, ln]
                    a0 += M[j, i + 2] * XY[i + 2, ln]
                    a1 += M[j, i + 3] * XY[i + 3, ln]
                else:
                    a0 += M[j, i] * XY[i, ln]
                    a1 += M[j, i + 1] * XY[i + 1, ln]
                    a2 += M[j, i + 2] * XY[i + 2, ln]
                    a3 += M[j, i + 3] * XY[i + 3, ln]
                i += 4
            res = a0 + a1 if kind == 1 else (a0 + a2) + (a1 + a3)
            y = 0.0 + res  # the kernels add into y, which gemv first sets to 0 (beta = 0)
            if m3 == 1:
                y = _fma(M[j, nb], XY[nb, ln], y)
            elif m3 == 2:
                y = y + _fma(M[j, nb], XY[nb, ln], M[j, nb + 1] * XY[nb + 1, ln])
            elif m3 == 3:
                y = y + _fma(M[j, nb + 2], XY[nb + 2, ln], _fma(M[j, nb], XY[nb, ln], M[j, nb + 1] * XY[nb + 1, ln]))
            X[j, ln] = y


@njit(cache=True)
def _pairwise_block(a, lo, n):
    """numpy's pairwise summation of a[lo:lo+n] for n <= 128 (8 accumulators, then the rest in order)."""
    if n < 8:
        s = 0.0
        for i in range(lo, lo + n):
            s += a[i]
        return s
    r0, r1, r2, r3 = a[lo], a[lo + 1], a[lo + 2], a[lo + 3]
    r4, r5, r6, r7 = a[lo + 4], a[lo + 5], a[lo + 6], a[lo + 7]
    i = 8
    while i < n - (n % 8):
        r0 += a[lo + i]
        r1 += a[lo + i + 1]
        r2 += a[lo + i + 2]
        r3 += a[lo + i + 3]
        r4 += a[lo + i + 4]
        r5 += a[lo + i + 5]
        r6 += a[lo + i + 6]
        r7 += a[lo + i + 7]
        i += 8
    s = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        s += a[lo + i]
        i += 1
    return s


@njit(cache=True)
def _pairwise_sum(a, n):
    """numpy's pairwise sum of a[:n]: halves (the first a multiple of 8) down to blocks of <= 128.

    numpy recurses; this walks the same tree with an explicit stack (a self-recursive
    function does not survive numba's cache: the reloaded kernel crashes).
    """
    if n <= 128:
        return _pairwise_block(a, 0, n)
    depth = 64  # each level halves n, so 64 levels cover any array
    los = np.empty(depth, dtype=np.int64)
    ns = np.empty(depth, dtype=np.int64)
    stage = np.zeros(depth, dtype=np.int64)  # 0: not split yet, 1: left half pending, 2: right half pending
    left = np.empty(depth)
    top = 0
    los[0], ns[0] = 0, n
    while True:
        if ns[top] > 128 and stage[top] == 0:
            h = ns[top] // 2
            h -= h % 8
            stage[top] = 1
            los[top + 1], ns[top + 1], stage[top + 1] = los[top], h, 0
            top += 1
            continue
        v = _pairwise_block(a, los[top], ns[top])
        top -= 1
        # hand the finished sum up: a left half waits for its right half, a right half completes its parent
        while top >= 0 and stage[top] == 2:
            v = left[top] + v
            top -= 1
        if top < 0:
            return v
        left[top] = v
        stage[top] = 2
        h = ns[top] // 2
        h -= h % 8
        los[top + 1], ns[top + 1], stage[top + 1] = los[top] + h, ns[top] - h, 0
        top += 1
