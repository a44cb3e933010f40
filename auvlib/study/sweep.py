"""The design space: many verified H∞ designs over a grid of weights, analysed in batches.

``python -m auvlib sweep --W1-scale LO:HI:N --W2 LO:HI:N`` (see :mod:`auvlib.cli`) builds,
for every grid point, the mixed-sensitivity design of Section 5 with W1 scaled by
``W1_scale`` and the constant W2, verifies it on the exact plant (the checks of
:func:`~auvlib.control.verify.verify_design`), and then analyses all designs of a chunk *together*:

* closed-loop poles of the exact loop (one batched eigenvalue call);
* the unit depth step over 30 s (exact zero-order-hold recursion of all loops at once);
* ‖S‖∞ (batched frequency response, vectorised golden-section refinement);
* the exact robust-stability margin over the uncertainty box of Section 6 by zero
  exclusion (:func:`auvlib.uncertain.margins.zero_exclusion_margins`, all designs at once).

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
#: Largest grid :func:`grid` builds (a typo in an axis should not start a week of designs).
MAX_DESIGNS = 100_000


def parse_axis(text, name: str) -> np.ndarray:
    """An axis ``LO:HI:N`` (linear) or ``LO:HI:N:log``; a single number is one point.

    The syntax of the ``sweep`` command's axes (``--W1-scale``, ``--W2``, ...).

    Parameters
    ----------
    text : str or float
        ``"LO:HI:N"`` (N points, evenly spaced), ``"LO:HI:N:log"`` (geometrically spaced)
        or a single number.
    name : str
        The axis, for the error message.

    Returns
    -------
    numpy.ndarray
        The N values, from LO to HI.

    Raises
    ------
    auvlib.base.errors.ParameterError
        ``name: ...`` for anything else (0 < LO ≤ HI finite, 1 ≤ N ≤ 10 000, LO < HI when
        N > 1).

    Examples
    --------
    >>> from auvlib.study import parse_axis
    >>> parse_axis("0.5:2:4", "W1-scale").tolist()
    [0.5, 1.0, 1.5, 2.0]
    >>> parse_axis("1e-3:1e-1:3:log", "W2").round(6).tolist()
    [0.001, 0.01, 0.1]
    >>> parse_axis("2", "speed").tolist()
    [2.0]
    >>> parse_axis("0:1:3", "W2")
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: W2: needs 0 < LO <= HI (finite), got '0:1:3'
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
    """One grid point: the weights of eq. 18 (or of a weights file) changed as named.

    The design of a point is the mixed-sensitivity H∞ design of Section 5 with the
    weights of :meth:`expressions` at the point's speed.

    Parameters
    ----------
    W1_scale : float
        Factor on the base W1.
    W2 : float
        The constant control weight W2 (it replaces the base W2).
    W3_scale : float
        Factor on the base W3.
    speed : float
        Forward speed U (m/s) of the plant (eq. 10).

    Attributes
    ----------
    W1_scale, W2, W3_scale, speed : float
        As given.

    Examples
    --------
    >>> from auvlib.study import SweepPoint
    >>> pt = SweepPoint(W1_scale=2.0, W2=0.01, W3_scale=1.0, speed=1.0)
    >>> pt.expressions({"W1": "40/(s^2+4*s+3)", "W3": "(s^2+5*s+8)/200"})["W1"]
    '2.0*(40/(s^2+4*s+3))'
    """

    W1_scale: float
    W2: float
    W3_scale: float
    speed: float

    def expressions(self, base: dict) -> dict:
        """The point's weights as expressions in ``s``.

        Parameters
        ----------
        base : dict
            Expressions ``W1`` and ``W3`` that the scales multiply.

        Returns
        -------
        dict
            ``{"W1": "scale*(base W1)", "W2": "W2", "W3": "scale*(base W3)"}`` (numbers as
            their ``repr``, so the expressions reproduce the floats exactly).

        Examples
        --------
        >>> from auvlib.study import SweepPoint
        >>> SweepPoint(1.5, 0.001, 1.0, 1.0).expressions(
        ...     {"W1": "40/(s^2+4*s+3)", "W3": "(s^2+5*s+8)/200"}
        ... )
        {'W1': '1.5*(40/(s^2+4*s+3))', 'W2': '0.001', 'W3': '1.0*((s^2+5*s+8)/200)'}
        """
        return {
            "W1": f"{self.W1_scale!r}*({base['W1']})",
            "W2": repr(self.W2),
            "W3": f"{self.W3_scale!r}*({base['W3']})",
        }


def grid(W1_scale, W2, W3_scale=(1.0,), speed=(1.0,)) -> list[SweepPoint]:
    """All combinations, W1 scale slowest.

    Parameters
    ----------
    W1_scale, W2, W3_scale, speed : float or sequence of float
        The axes (:func:`parse_axis` makes them from the command line's text).

    Returns
    -------
    list of SweepPoint
        One point per combination, in the order of nested loops over W1 scale, W2,
        W3 scale and speed (the last fastest).

    Raises
    ------
    auvlib.base.errors.ParameterError
        More than ``MAX_DESIGNS`` (100 000) points.

    Examples
    --------
    >>> from auvlib.study import grid
    >>> pts = grid([1.0, 2.0], [0.001, 0.01])
    >>> len(pts), pts[1]
    (4, SweepPoint(W1_scale=1.0, W2=0.01, W3_scale=1.0, speed=1.0))
    """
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


def _design(point: SweepPoint, base: dict, gamma_hint: float | None = None):
    """Synthesise and verify one design; returns (row, design or None).

    ``gamma_hint``: the previous point's γ_opt (the continuation of the sweep: the γ search
    starts its estimate of γ* there, and returns the same γ_opt as without it).
    """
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
        d = hinf_design(
            depth_plant(speed=point.speed), make_weights(**W, plant_relative_degree=3), gamma_hint=gamma_hint
        )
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
    """Stacked exact closed loops r → (z, θ, u) of designs with controllers of one order, and the controllers."""
    from ..base.model import depth_plane_ss
    from ..uncertain.loop_batch import ControllerStack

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
    return A, B, C, D, ControllerStack(Ak, Bk, Ck, Dk)


def _steps(A, B, C, D, t_final: float = 30.0, dt: float = 0.01):
    """Unit steps of all loops by the exact zero-order-hold recursion (Y: (N, 3, T))."""
    from ..uncertain.batched_step import batched_expm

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


def _plant_response(speed: float, w):
    """G(jω) of the depth plant (eq. 9–11) at any array of frequencies (its state-space form)."""

    return frequency_response(*_plant_realisation(speed), np.asarray(w, float))[..., 0, 0]


def _sensitivity_peaks(K, speed: float, grid_w):
    """‖S‖∞ and its frequency for all designs: grid maximum, then a golden-section refinement.

    ``K`` is the :class:`~auvlib.uncertain.loop_batch.ControllerStack` of the designs.
    """
    from ..control.peak import maximise

    S = np.abs(1.0 / (1.0 + _plant_response(speed, grid_w)[None] * K.freqresp(grid_w)))
    k = np.argmax(S, axis=1)
    F, idx = grid_w.size, np.arange(K.size)
    lo, hi = grid_w[np.clip(k - 1, 0, F - 1)], grid_w[np.clip(k + 1, 0, F - 1)]

    def fun(w):
        return np.abs(1.0 / (1.0 + _plant_response(speed, w) * K.at(idx, w)))

    w, peak = maximise(fun, lo, hi, method="golden", log=True, iters=24)
    refined = peak >= S[idx, k]
    return np.where(refined, peak, S[idx, k]), np.where(refined, w, grid_w[k])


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
    hint = None
    for p in points:  # neighbours on the grid: each design's γ_opt is the next one's hint
        row, d = _design(p, base, hint)
        rows.append(row)
        designs.append(d)
        hint = d.gamma_opt if d is not None else None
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
    from ..control.step import peak_magnitude, step_response_metrics
    from ..uncertain.margins import zero_exclusion_margins

    grid_w = np.logspace(-4, 4, 401)
    for (_, speed), idx in groups.items():
        ds = [designs[i] for i in idx]
        A, B, C, D, K = _closed_loops(ds, speed)
        t, Y = _steps(A, B, C, D)
        m = step_response_metrics(t, Y[:, 0], nonfinite="nan")
        m["peak_u"] = peak_magnitude(Y[:, 2])
        ms, wm = _sensitivity_peaks(K, speed, grid_w)
        margin = zero_exclusion_margins(K, speed, method="golden")["scale"]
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
    """All rows of a sweep as a pandas DataFrame (columns ``COLUMNS``), in grid order.

    The points are cut into chunks of 8 to 64 designs; each chunk is one task
    (``analyse_chunk``): the designs are made and verified one by one, then analysed in
    batches (closed-loop poles, the unit step, ‖S‖∞, the zero-exclusion margin over the
    Section 6 box). A design that cannot be made or verified is a row with its ``error``.

    Parameters
    ----------
    points : list of SweepPoint
        The grid (:func:`grid`).
    base : dict, optional
        Expressions ``W1``, ``W3`` that the scales multiply (default eq. 18).
    workers : int, optional
        Local processes (default: the machine's cores; 1: in this process). Ignored with
        ``scheduler``.
    scheduler : str, optional
        Address of a Dask scheduler (``tcp://host:port``) to run the chunks on.
    progress : callable, optional
        ``progress(done, total)`` after every chunk.

    Returns
    -------
    pandas.DataFrame
        One row per point: the point, ``W1`` (its expression), ``gamma_opt``, ``gamma``,
        ``verified``, ``closed_loop_stable``, the step's ``overshoot`` (%),
        ``settling_time`` (s), ``final_value`` (z at 30 s, m) and ``peak_fin_deg``,
        ``sensitivity_peak`` with its frequency (rad/s), ``robust_margin`` (the smallest
        scaling of the box that destabilises the loop; > 1: stable over the whole box) and ``error``
        (``None``, or why the design failed).

    Raises
    ------
    auvlib.base.errors.ParameterError
        ``base`` without the expressions W1 and W3 (before any design runs).

    Examples
    --------
    >>> from auvlib.study import grid, parse_axis, run_sweep
    >>> rows = run_sweep(grid(parse_axis("1:2:2", "W1-scale"), 0.001), workers=1)
    >>> rows["W1_scale"].tolist(), rows["verified"].tolist(), rows["error"].tolist()
    ([1.0, 2.0], [True, True], [None, None])
    >>> rows["gamma_opt"].round(2).tolist()
    [0.88, 1.35]
    >>> bool((rows["robust_margin"] > 1).all())
    True
    """
    import os

    import pandas as pd

    from ..base.params import default_weight_expressions

    base = dict(default_weight_expressions()) if base is None else dict(base)
    missing = [w for w in ("W1", "W3") if not isinstance(base.get(w), str)]
    if missing:
        raise ParameterError(f"base: needs the weight expressions W1 and W3 as strings, {missing[0]} is not")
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
