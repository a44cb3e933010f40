"""The design space: many verified H∞ designs over a grid of weights, analysed in batches.

``python -m auvlib sweep --W1-scale LO:HI:N --W2 LO:HI:N`` (see :mod:`auvlib.cli`) builds,
for every grid point, the mixed-sensitivity design of Section 5 with W1 scaled by
``W1_scale`` and the constant W2, verifies it on the exact plant (the checks of
:func:`auvlib.control.verify.verify_design`), and then analyses all designs of a chunk *together*:

* closed-loop poles of the exact loop (one batched eigenvalue call);
* the unit depth step over 30 s (exact zero-order-hold recursion of all loops at once);
* ‖S‖∞ (batched frequency response, vectorised golden-section refinement);
* the exact robust-stability margin over the uncertainty box of Section 6 by zero
  exclusion (:func:`auvlib.uncertain.robust.zero_exclusion_margin`, here for all designs at once).

A chunk is one task: local processes by default, or a Dask cluster (``scheduler``). A
design that cannot be made or verified is a row with its ``error``; it never stops a sweep.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..base.errors import ParameterError
from ..control.frequency import frequency_response

#: Columns of a sweep row, in order.
COLUMNS = (
    "W1_scale",
    "W2",
    "W3_scale",
    "speed",
    "W1",
    "gamma_opt",
    "gamma",
    "verified",
    "closed_loop_stable",
    "overshoot",
    "settling_time",
    "final_value",
    "peak_fin_deg",
    "sensitivity_peak",
    "sensitivity_peak_frequency",
    "robust_margin",
    "error",
)
MAX_DESIGNS = 100_000


def parse_axis(text, name: str) -> np.ndarray:
    """An axis ``LO:HI:N`` (linear) or ``LO:HI:N:log``; a single number is one point.

    Raises
    ------
    ParameterError
        ``name: ...`` for anything else (0 < LO ≤ HI finite, 1 ≤ N ≤ 10 000).
    """
    parts = str(text).strip().split(":")
    try:
        if len(parts) == 1:
            lo = hi = float(parts[0])
            n, log = 1, False
        elif len(parts) in (3, 4):
            lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
            log = len(parts) == 4
            if log and parts[3] != "log":
                raise ValueError
        else:
            raise ValueError
    except ValueError:
        raise ParameterError(f"{name}: expected LO:HI:N or LO:HI:N:log, not {str(text)[:40]!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo <= 0 or hi < lo:
        raise ParameterError(f"{name}: needs 0 < LO <= HI (finite), got {str(text)[:40]!r}")
    if not 1 <= n <= 10_000:
        raise ParameterError(f"{name}: N must be between 1 and 10000, got {str(parts[2])[:40]!r}")
    if n > 1 and lo == hi:
        raise ParameterError(f"{name}: LO = HI with N = {n} repeats one point")
    return np.geomspace(lo, hi, n) if log else np.linspace(lo, hi, n)


@dataclass(frozen=True)
class SweepPoint:
    """One grid point: the weights of eq. 18 (or of a weights file) changed as named."""

    W1_scale: float
    W2: float
    W3_scale: float
    speed: float

    def expressions(self, base: dict) -> dict:
        return {
            "W1": f"{self.W1_scale!r}*({base['W1']})",
            "W2": repr(self.W2),
            "W3": f"{self.W3_scale!r}*({base['W3']})",
        }


def grid(W1_scale, W2, W3_scale=(1.0,), speed=(1.0,)) -> list[SweepPoint]:
    """All combinations, W1 scale slowest."""
    pts = [
        SweepPoint(float(a), float(b), float(c), float(u))
        for a in np.atleast_1d(W1_scale)
        for b in np.atleast_1d(W2)
        for c in np.atleast_1d(W3_scale)
        for u in np.atleast_1d(speed)
    ]
    if len(pts) > MAX_DESIGNS:
        raise ParameterError(f"grid: {len(pts)} designs, more than {MAX_DESIGNS}")
    return pts


# ------------------------------------------------------------------ one chunk of designs


def _design(point: SweepPoint, base: dict):
    """Synthesise and verify one design; returns (row, design or None)."""
    from ..base.errors import AuvlibInputError
    from ..base.model import depth_plant
    from ..control.synthesis import SynthesisError, hinf_design
    from ..control.verify import verify_design
    from ..control.weights import make_weights

    W = point.expressions(base)
    row = {
        "W1_scale": point.W1_scale,
        "W2": point.W2,
        "W3_scale": point.W3_scale,
        "speed": point.speed,
        "W1": W["W1"],
        "error": None,
    }
    try:
        d = hinf_design(depth_plant(speed=point.speed), make_weights(**W, plant_relative_degree=3))
        v = verify_design(d)
    except (SynthesisError, AuvlibInputError, np.linalg.LinAlgError, ValueError) as e:
        row.update(gamma_opt=None, gamma=None, verified=False, closed_loop_stable=False)
        row["error"] = " ".join(str(e).split())[:200] or type(e).__name__
        return row, None
    row.update(gamma_opt=d.gamma_opt, gamma=d.gamma, verified=bool(v.ok), closed_loop_stable=bool(v.closed_loop_stable))
    if not v.ok:
        failed = {"no": ["closed loop unstable"], "undecided": ["a closed-loop pole within rounding of the jω-axis"]}
        reasons = failed.get(v.stability, [])
        reasons += {"no": ["‖CL‖∞ above γ"], "undecided": ["‖CL‖∞ within rounding of γ"]}.get(v.norm_check, [])
        row["error"] = f"{v.status}: " + (", ".join(reasons) or "see verify_design")
    return row, d


def _closed_loops(designs, speed: float):
    """Stacked exact closed loops r → (z, θ, u) of designs with controllers of one order."""
    from ..base.model import depth_plane_ss

    G = depth_plane_ss(speed=speed)
    Ag, Bg, Cg = (np.asarray(M, float) for M in (G.A, G.B, G.C))
    cz = Cg[0:1]
    Ak = np.stack([np.asarray(d.K.A, float) for d in designs])
    Bk = np.stack([np.asarray(d.K.B, float) for d in designs])
    Ck = np.stack([np.asarray(d.K.C, float) for d in designs])
    Dk = np.stack([np.asarray(d.K.D, float) for d in designs])
    N, n = len(designs), Ak.shape[1]
    ng = Ag.shape[0]
    A = np.zeros((N, ng + n, ng + n))
    A[:, :ng, :ng] = Ag - Bg @ Dk @ cz
    A[:, :ng, ng:] = Bg @ Ck
    A[:, ng:, :ng] = -Bk @ cz
    A[:, ng:, ng:] = Ak
    B = np.concatenate([Bg @ Dk, Bk], axis=1)  # (N, ng + n, 1)
    C = np.zeros((N, 3, ng + n))
    C[:, 0:2, :ng] = Cg  # z, θ
    C[:, 2, :ng] = -(Dk @ cz)[:, 0]
    C[:, 2, ng:] = Ck[:, 0]
    D = np.zeros((N, 3, 1))
    D[:, 2] = Dk[:, 0]
    return A, B, C, D, (Ak, Bk, Ck, Dk)


def _steps(A, B, C, D, t_final: float = 30.0, dt: float = 0.01):
    """Unit steps of all loops by the exact zero-order-hold recursion (Y: (N, 3, T))."""
    from ..uncertain.montecarlo import batched_expm

    N, m = A.shape[0], A.shape[1]
    M = np.zeros((N, m + 1, m + 1))
    M[:, :m, :m] = A * dt
    M[:, :m, m:] = B * dt
    E = batched_expm(M)
    Phi, Gam = E[:, :m, :m], E[:, :m, m]
    t = np.arange(0.0, t_final + dt / 2, dt)
    x = np.zeros((N, m))
    Y = np.empty((N, 3, t.size))
    Ct, Dt = C, D[:, :, 0]
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(t.size):
            Y[:, :, k] = np.einsum("nij,nj->ni", Ct, x) + Dt
            x = np.einsum("nij,nj->ni", Phi, x) + Gam
    return t, Y


def _plant_realisation(speed: float):
    """(A, B, C, D) of the depth plant G(s) of eq. 9–11, the plant the designs are made on."""
    import control as ct

    from ..base.model import depth_plant

    G = ct.ss(depth_plant(speed=speed))
    return G.A, G.B, G.C, G.D


def _sensitivity_peaks(K, speed: float, grid_w):
    """‖S‖∞ and its frequency for all designs: grid maximum, then a golden-section refinement."""
    from ..uncertain.peaks import _golden_max

    Ak, Bk, Ck, Dk = K
    plant = _plant_realisation(speed)
    Kg = frequency_response(Ak, Bk, Ck, Dk, grid_w)[..., 0, 0]  # (N, F): every design at the common grid
    S = np.abs(1.0 / (1.0 + frequency_response(*plant, grid_w)[None, :, 0, 0] * Kg))
    k = np.argmax(S, axis=1)
    F, idx = grid_w.size, np.arange(Ak.shape[0])
    lo = np.log(grid_w[np.clip(k - 1, 0, F - 1)])
    hi = np.log(grid_w[np.clip(k + 1, 0, F - 1)])

    def fun(x):
        w = np.exp(x)
        Kw = frequency_response(Ak, Bk, Ck, Dk, w, paired=True)[:, 0, 0]  # design i at its own w[i]
        return np.abs(1.0 / (1.0 + frequency_response(*plant, w)[:, 0, 0] * Kw))

    x, peak = _golden_max(fun, lo, hi, iters=24)
    refined = peak >= S[idx, k]
    return np.where(refined, peak, S[idx, k]), np.where(refined, np.exp(x), grid_w[k])


def _robust_margins(K, speed: float, n_minima: int = 3):
    """Exact real stability margin (zero exclusion) of every design.

    As :func:`auvlib.uncertain.robust.zero_exclusion_margin`, for all designs at once: α(ω) on the μ
    grid, its ``n_minima`` smallest local minima per design refined together by golden
    section in log ω (the dips of α(ω) are narrower than the grid), and the inertia limit.
    """
    from ..uncertain.margins import _affine_terms_batch, _min_inf_norm
    from ..uncertain.mu import mu_grid
    from ..uncertain.peaks import _golden_max
    from ..uncertain.uncertainty import plant_lft

    Ak, Bk, Ck, Dk = K
    w = mu_grid()
    N, F = Ak.shape[0], w.size
    q0, Q = _affine_terms_batch(frequency_response(Ak, Bk, Ck, Dk, w)[..., 0, 0], speed, w)
    alpha = _min_inf_norm(q0.reshape(-1), Q.reshape(-1, 3))[0].reshape(N, F)
    best = alpha.min(axis=1)
    left = np.concatenate([np.full((N, 1), np.inf), alpha[:, :-1]], axis=1)
    right = np.concatenate([alpha[:, 1:], np.full((N, 1), np.inf)], axis=1)
    minima = np.where(np.isfinite(alpha) & (alpha <= left) & (alpha <= right), alpha, np.inf)
    ks = np.argsort(minima, axis=1, kind="stable")[:, :n_minima]
    rows = np.repeat(np.arange(N), ks.shape[1])
    ks = ks.reshape(-1)
    keep = np.isfinite(minima[rows, ks]) & (w[np.clip(ks - 1, 0, F - 1)] > 0)
    rows, ks = rows[keep], ks[keep]
    if rows.size:
        lo, hi = np.log(w[ks - 1]), np.log(w[np.clip(ks + 1, 0, F - 1)])

        def neg_alpha(x):
            wx = np.exp(x)
            Kj = frequency_response(Ak[rows], Bk[rows], Ck[rows], Dk[rows], wx, paired=True)[:, 0, 0]
            qq0, QQ = _affine_terms_batch(Kj, speed, wx)
            return -_min_inf_norm(qq0, QQ)[0]

        _, val = _golden_max(neg_alpha, lo, hi, iters=40)
        np.minimum.at(best, rows, -val)
    return np.minimum(best, 1.0 / plant_lft(speed).c)


def analyse_chunk(points, base: dict) -> list[dict]:
    """Rows for ``points``: designs one by one, their analysis in batches (one task of a sweep).

    Runs with one BLAS thread: the matrices are small, and several worker processes each
    with a pool of spinning OpenBLAS threads made a sweep about five times slower on 2 cores.
    """
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1):
        return _analyse_chunk(points, base)


def _analyse_chunk(points, base: dict) -> list[dict]:
    rows, designs = [], []
    for p in points:
        row, d = _design(p, base)
        rows.append(row)
        designs.append(d)
    for key in ("overshoot", "settling_time", "final_value", "peak_fin_deg", "sensitivity_peak"):
        for row in rows:
            row[key] = None
    for row in rows:
        row["sensitivity_peak_frequency"] = None
        row["robust_margin"] = None
    groups: dict = {}
    for i, d in enumerate(designs):
        if d is not None and rows[i]["closed_loop_stable"]:
            groups.setdefault((d.K.nstates, rows[i]["speed"]), []).append(i)
    from ..uncertain.montecarlo import _step_metrics

    grid_w = np.logspace(-4, 4, 401)
    for (_, speed), idx in groups.items():
        ds = [designs[i] for i in idx]
        A, B, C, D, K = _closed_loops(ds, speed)
        t, Y = _steps(A, B, C, D)
        m = _step_metrics(t, Y)
        ms, wm = _sensitivity_peaks(K, speed, grid_w)
        margin = _robust_margins(K, speed)
        for j, i in enumerate(idx):
            rows[i].update(
                overshoot=float(m["overshoot"][j]),
                settling_time=float(m["settling_time"][j]),
                final_value=float(m["final_value"][j]),
                peak_fin_deg=float(np.degrees(m["peak_u"][j])),
                sensitivity_peak=float(ms[j]),
                sensitivity_peak_frequency=float(wm[j]),
                robust_margin=float(margin[j]),
            )
    return rows


def run_sweep(points, base: dict | None = None, workers: int | None = None, scheduler=None, progress=None):
    """All rows of a sweep as a pandas DataFrame (columns :data:`COLUMNS`), in grid order.

    Parameters
    ----------
    points : list of SweepPoint
    base : dict, optional
        Expressions ``W1``, ``W3`` that the scales multiply (default eq. 18).
    workers : int, optional
        Local processes (default: the machine's cores). Ignored with ``scheduler``.
    scheduler : str, optional
        Address of a Dask scheduler (``tcp://host:port``) to run the chunks on.
    progress : callable, optional
        ``progress(done, total)`` after every chunk.
    """
    import os

    import pandas as pd

    from ..base.params import default_weight_expressions

    base = dict(default_weight_expressions()) if base is None else dict(base)
    workers = workers or os.cpu_count() or 1
    size = max(8, min(64, math.ceil(len(points) / (4 * workers))))
    chunks = [points[i : i + size] for i in range(0, len(points), size)]
    results: list = [None] * len(chunks)
    done = 0
    if scheduler is not None:
        from distributed import Client, as_completed

        with Client(scheduler) as client:
            futures = client.map(analyse_chunk, chunks, base=base, pure=False)
            order = {f.key: i for i, f in enumerate(futures)}
            for f in as_completed(futures):
                results[order[f.key]] = f.result()
                done += len(results[order[f.key]])
                if progress:
                    progress(done, len(points))
    elif workers == 1 or len(chunks) == 1:
        for i, c in enumerate(chunks):
            results[i] = analyse_chunk(c, base)
            done += len(c)
            if progress:
                progress(done, len(points))
    else:
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(workers) as pool:
            futs = {pool.submit(analyse_chunk, c, base): i for i, c in enumerate(chunks)}
            for f in as_completed(futs):
                results[futs[f]] = f.result()
                done += len(results[futs[f]])
                if progress:
                    progress(done, len(points))
    rows = [r for chunk in results for r in chunk]
    return pd.DataFrame(rows, columns=list(COLUMNS))
