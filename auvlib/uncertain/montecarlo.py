"""Batched closed-loop Monte Carlo analysis (paper Section 6, Figs 3, 5, 6, 7, 11).

One controller K (u = K e, e = r − z) and N perturbed plants
(:mod:`auvlib.uncertain.uncertainty`) are analysed *together*: every step below works
on arrays with the sample index as the leading axis, with no Python loop over
samples.

* Closed-loop state matrices: one ``(N, n, n)`` array, plant states
  ``[q, z, θ]`` first, then the controller states (as in
  :func:`auvlib.control.analysis.closed_loop_step`).
* Stability: batched ``numpy.linalg.eigvals``.
* Unit step in the depth reference on a fixed grid (default 0–30 s, dt = 0.01
  s): exact (zero-order-hold, exact for a step) discretisation by a batched
  matrix exponential of ``[[A, B], [0, 0]]·dt`` (:func:`batched_expm`, the
  Padé scaling-and-squaring algorithm of ``scipy.linalg.expm`` vectorised
  over the stack; ``scipy.linalg.expm`` accepts the stack too but loops
  over it in Python, 1.5–2× slower here).  The recursion ``x_{k+1} = Φ x_k + Γ`` is evaluated for all samples
  at once in blocks of ``m`` steps, ``y_{bm+j} = (C_a P^{bm}) (P^j e)``, where
  both factors are built by doubling; this is the same recursion with
  ~2 log2(m) batched matrix products instead of one per time step.
  The fin command ``u`` has a fast initial transient (the controller pole
  near −900 rad/s of the H∞ design), so its peak is also searched on a fine
  grid over the first ``fine_window`` seconds.
* ‖S‖∞ and ‖T‖∞: S = 1/(1 + G K) with the perturbed G(jω) evaluated in
  closed form and K(jω) from a Hessenberg form of K (the controller is
  the same for every sample, so its frequency response is computed once on
  the sweep grid; at other frequencies by a vectorised Hessenberg solve).
  The sweep uses a log grid plus, per sample, the moduli and imaginary
  parts of its closed-loop poles (where lightly damped peaks are); each
  sample's peak is then refined by golden-section search in
  log ω.  The refined value is cross-checked against a batched solve of
  ``(jω I − A_i)`` with the closed-loop state-space matrices
  (``info["S_statespace_mismatch"]``).  For unstable samples ‖S‖∞ = ∞.

The loop convention and step metrics follow :mod:`auvlib.control.loops` and
:mod:`auvlib.control.step` (overshoot and 2 % settling relative to
the reference, settling = ∞ if not settled within the horizon).  With the
paper's H∞ controller the depth settles within 1 s at about 0.93 m per m
and then creeps to 1 with the slow closed-loop pole (≈ −9e-5 rad/s), so the
2 % settling time to the reference is ∞ on a 30-s horizon;
``settling_time_final`` (±2 % of the 30-s value) describes the visible
transient of Figs 3–5.

Notes
-----
Accuracy: against per-sample python-control (``step_response`` of the
feedback loop, :func:`auvlib.control.norms.hinf_norm` of S) the step responses agree
to ~1e-9 and ‖S‖∞ to ~1e-10 relative (``benchmarks/bench_montecarlo.py``).
The slow pole itself is ill-conditioned: eigenvalue solvers place it only to
~1e-7 absolute, which never changes its sign inside the box.

Examples
--------
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> from auvlib.uncertain import monte_carlo, sample_factors
>>> res = monte_carlo(hinf_design_for(paper_parameters()), sample_factors(20))
>>> res.stable_fraction
1.0
>>> res.frame.shape
(20, 17)
"""

from __future__ import annotations

import math
import os
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..base.errors import ParameterError
from ..control.step import SETTLING_BAND, peak_magnitude, step_response_metrics
from .loop_batch import (
    ClosedLoopBatch,
    batch_poles,
    closed_loop_batch,
    prepare_controller,
)
from .peaks import sensitivity_peaks
from .uncertainty import (
    PARAMETER_NAMES,
    as_factor_array,
)

#: Outputs of the simulated closed loop, in row order.
OUTPUTS = ("z", "theta", "u")

#: Default step-response horizon (s): 0–30 s, the horizon of Figs 3–5.
T_FINAL = 30.0
#: Default step-response time step (s): with :data:`T_FINAL`, 3001 points.
DT = 0.01

#: Default fine grid for the initial fin-command transient: (window in s, steps).
FINE_WINDOW = (0.05, 1000)


#: Columns of the per-sample DataFrame, after the factor columns.
METRIC_COLUMNS = (
    "stable",
    "spectral_abscissa",
    "S_peak",
    "S_freq",
    "T_peak",
    "T_freq",
    "peak_z",
    "overshoot",
    "settling_time",
    "settling_time_final",
    "rise_time",
    "final_value",
    "peak_u",
    "peak_theta",
)


_PADE13 = (
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
)
_THETA13 = 5.371920351148152


def batched_expm(M) -> np.ndarray:
    """Matrix exponential of a stack of matrices (..., n, n).

    Parameters
    ----------
    M : array_like
        Real matrices, shape (..., n, n).

    Returns
    -------
    numpy.ndarray
        exp(M) of each matrix, same shape; NaN for a matrix whose norm is not finite.

    Notes
    -----
    Scaling and squaring with the degree-13 Padé approximant (Higham 2005;
    scaling chosen from norms of matrix powers as in Al-Mohy & Higham 2009,
    the algorithm behind ``scipy.linalg.expm``), vectorised over the stack; each
    matrix gets its own scaling, so a result does not depend on the stack.

    Kept instead of ``scipy.linalg.expm`` (scipy 1.17 accepts (..., n, n) but
    runs its Python loop per matrix) because it is faster on this problem,
    measured on the 2-core study machine (minimum of 15 interleaved runs;
    ``benchmarks/bench_montecarlo.py --expm`` repeats it): a 500-sample chunk
    of 9×9 closed-loop matrices takes 5.1 ms against 9.3 ms (dt = 0.01 s)
    and 5.1 ms against 7.5 ms (fine grid, dt = 5e-5 s); 10 000 random 8×8
    matrices 70 ms against 147 ms; :func:`monte_carlo` on 10 000 samples
    1.30 s against 1.57 s.  The two agree to 4e-13 relative at dt = 0.01 s
    (``tests/test_robust.py`` checks 1e-9).

    Examples
    --------
    >>> import numpy as np
    >>> import scipy.linalg as la
    >>> from auvlib.uncertain import batched_expm
    >>> A = np.random.default_rng(0).normal(size=(4, 3, 3))
    >>> E = batched_expm(A)
    >>> E.shape
    (4, 3, 3)
    >>> ref = np.array([la.expm(a) for a in A])
    >>> bool(np.max(np.abs(E - ref)) < 1e-12 * np.max(np.abs(ref)))
    True
    """
    A = np.asarray(M, float)
    n = A.shape[-1]
    if A.size == 0:
        return A.copy()

    # scaling from η = max(‖A⁸‖^(1/8), ‖A¹⁰‖^(1/10)) ≤ ‖A‖ (Al-Mohy & Higham 2009): avoids
    # over-scaling non-normal matrices (the H∞ controller realisation has entries ~1e6)
    def n1(X):
        return np.max(np.sum(np.abs(X), axis=-2), axis=-1)

    with np.errstate(over="ignore", invalid="ignore"):
        P2 = A @ A
        P4 = P2 @ P2
        P8 = P4 @ P4
        eta = np.maximum(n1(P8) ** (1 / 8), n1(P8 @ P2) ** (1 / 10))
    eta = np.minimum(eta, n1(A))
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(eta > _THETA13, np.ceil(np.log2(eta / _THETA13)), 0.0)
    if not np.all(np.isfinite(s)):
        bad = ~np.isfinite(s)
        s = np.where(bad, 0.0, s)
        A = np.where(bad[..., None, None], np.nan, A)
    s = s.astype(int)
    A = A / np.exp2(s)[..., None, None]
    b = _PADE13
    eye = np.broadcast_to(np.eye(n), A.shape)
    A2 = A @ A
    A4 = A2 @ A2
    A6 = A2 @ A4
    U = A @ (A6 @ (b[13] * A6 + b[11] * A4 + b[9] * A2) + b[7] * A6 + b[5] * A4 + b[3] * A2 + b[1] * eye)
    V = A6 @ (b[12] * A6 + b[10] * A4 + b[8] * A2) + b[6] * A6 + b[4] * A4 + b[2] * A2 + b[0] * eye
    R = np.linalg.solve(V - U, V + U)
    smax = int(np.max(s)) if s.size else 0
    for k in range(smax):
        more = s > k
        R = np.where(more[..., None, None], R @ R, R)
    return R


def _augmented_power_tables(A, B, Ca, Da, dt, nsteps, block):
    """Outputs ``y_k = C x_k + D`` for k = 0..nsteps of the ZOH-exact step recursion.

    Returns an array (N, p, nsteps + 1).
    """
    N, n = B.shape
    p = Ca.shape[0]
    M = np.zeros((N, n + 1, n + 1))
    M[:, :n, :n] = A * dt
    M[:, :n, n] = B * dt
    with np.errstate(over="ignore", invalid="ignore"):
        P = batched_expm(M)  # [[Φ, Γ], [0, 1]]
        m = 1
        while m < block and m < nsteps + 1:
            m *= 2
        # X0[:, :, j] = P^j e, j < m (doubling)
        X0 = np.zeros((N, n + 1, m))
        X0[:, n, 0] = 1.0
        Pk, k = P, 1
        while k < m:
            X0[:, :, k : 2 * k] = Pk @ X0[:, :, :k]
            Pk = Pk @ Pk
            k *= 2
        Pm = Pk  # P^m
        nb = -(-(nsteps + 1) // m)
        # Q[:, :, b] = C_a P^(b m), b < nb (doubling); layout (N, p, nb, n+1) so that
        # the product below is already in time order
        Q = np.empty((N, p, nb, n + 1))
        Q[:, :, 0, :n] = Ca
        Q[:, :, 0, n] = Da
        Pb, k = Pm, 1
        while k < nb:
            kk = min(k, nb - k)
            Q[:, :, k : k + kk] = Q[:, :, :kk] @ Pb[:, None]
            Pb = Pb @ Pb
            k *= 2
        Y = (Q.reshape(N, p * nb, n + 1) @ X0).reshape(N, p, nb * m)
    return Y[:, :, : nsteps + 1]


def step_time_grid(t_final: float = T_FINAL, dt: float = DT) -> np.ndarray:
    """The fixed time grid ``0, dt, ..., t_final`` of the step responses.

    Parameters
    ----------
    t_final : float
        Horizon (s), a whole number of steps ``dt``.
    dt : float
        Time step (s).

    Returns
    -------
    numpy.ndarray
        ``k·dt`` for k = 0 … t_final/dt (s).

    Raises
    ------
    ParameterError
        If ``t_final`` or ``dt`` is not finite and positive, or ``t_final`` is not a
        whole number of steps.

    Examples
    --------
    >>> from auvlib.uncertain import step_time_grid
    >>> step_time_grid(1.0, 0.25).tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    >>> step_time_grid(1.0, 0.3)
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: t_final: must be a whole number of steps dt=0.3, got 1.0
    """
    t_final, dt = float(t_final), float(dt)
    if not (math.isfinite(t_final) and math.isfinite(dt) and t_final > 0 and dt > 0):
        raise ParameterError("t_final, dt: must be finite and > 0")
    nsteps = int(round(t_final / dt))
    if abs(nsteps * dt - t_final) > 1e-9 * t_final:
        raise ParameterError(f"t_final: must be a whole number of steps dt={dt}, got {t_final}")
    return np.arange(nsteps + 1) * dt


def step_outputs(
    batch: ClosedLoopBatch, t_final: float = T_FINAL, dt: float = DT, block: int = 64
) -> tuple[np.ndarray, np.ndarray]:
    """Unit-step responses ``z``, ``θ``, ``u`` of all samples on the fixed grid.

    Exact for a step (zero-order-hold discretisation by :func:`batched_expm`), see the
    module docstring for the blocked recursion.

    Parameters
    ----------
    batch : ClosedLoopBatch
        From :func:`auvlib.uncertain.loop_batch.closed_loop_batch`.
    t_final, dt : float
        Grid (s), see :func:`step_time_grid`.
    block : int
        Steps per block of the recursion (rounded up to a power of 2); results do not
        depend on it beyond rounding.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Time grid (T,) in s and outputs (N, 3, T) in :data:`OUTPUTS` order: depth z (m)
        and pitch θ (rad) per metre of reference step, fin command u (rad per m).

    Raises
    ------
    ParameterError
        For a bad grid (:func:`step_time_grid`).

    Examples
    --------
    The same response as python-control's, for a vertex of the box:

    >>> import numpy as np
    >>> import control as ct
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import closed_loop_batch, perturbed_plant, step_outputs, vertex_factors
    >>> design = hinf_design_for(paper_parameters())
    >>> f = vertex_factors()
    >>> t, Y = step_outputs(closed_loop_batch(design, f), t_final=5.0)
    >>> t.shape, Y.shape
    ((501,), (8, 3, 501))
    >>> ref = ct.step_response(ct.feedback(perturbed_plant(f[0]) * design.K, 1), T=t).outputs
    >>> bool(np.max(np.abs(Y[0, 0] - ref)) < 1e-8)
    True
    """
    t = step_time_grid(t_final, dt)
    Y = _augmented_power_tables(batch.A, batch.B, batch.C, batch.D, dt, t.size - 1, block)
    return t, Y


def _step_metrics(t, Y, reference=1.0, band=SETTLING_BAND):
    """Step metrics of :func:`auvlib.control.step.step_response_metrics` for all rows of ``Y`` (N, 3, T).

    A row whose depth is not finite (an unstable sample that overflowed) has NaN settling
    times (``nonfinite="nan"``).  Also the settling time to ±``band`` of the value at the end
    of the horizon (``settling_time_final``), ``peak_z`` and the peaks of |u| and |θ|.
    """
    m = step_response_metrics(t, Y[:, 0], reference, band, nonfinite="nan", final=True)
    return {
        "peak_z": m["peak"],
        **{k: m[k] for k in ("overshoot", "settling_time", "settling_time_final", "rise_time", "final_value")},
        "peak_u": peak_magnitude(Y[:, 2]),
        "peak_theta": peak_magnitude(Y[:, 1]),
    }


@dataclass
class MonteCarloResult:
    """Per-sample results of :func:`monte_carlo`.

    The metric columns of ``frame`` are :data:`METRIC_COLUMNS`: ``stable``,
    ``spectral_abscissa`` (1/s), ``S_peak``, ``T_peak`` (‖S‖∞, ‖T‖∞) and their frequencies
    ``S_freq``, ``T_freq`` (rad/s), and the unit-step figures ``peak_z`` (m),
    ``overshoot`` (%), ``settling_time``, ``settling_time_final``, ``rise_time`` (s),
    ``final_value`` (m), ``peak_u`` (rad) and ``peak_theta`` (rad).

    Parameters
    ----------
    factors : numpy.ndarray
        (N, 3) multiplicative factors, columns :data:`~auvlib.uncertain.uncertainty.PARAMETER_NAMES`.
    frame : pandas.DataFrame
        One row per sample: factor columns then :data:`METRIC_COLUMNS`.
    t : numpy.ndarray
        Step-response time grid (s).
    trajectories : dict or None
        ``{"z", "theta", "u"}`` arrays (N, T) if ``store=True``.
    info : dict
        Timings (s) and numerical cross-checks (``"S_statespace_mismatch"``: largest
        relative difference of ‖S‖∞ against a state-space solve).

    Attributes
    ----------
    stable_fraction : float
        Share of stable samples (NaN for none).

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import monte_carlo, sample_factors
    >>> res = monte_carlo(hinf_design_for(paper_parameters()), sample_factors(20), store=True)
    >>> res.trajectories["z"].shape, float(res.t[-1])
    ((20, 3001), 30.0)
    >>> bool(res.info["S_statespace_mismatch"] < 1e-8)
    True
    """

    factors: np.ndarray
    frame: pd.DataFrame
    t: np.ndarray
    trajectories: dict | None = None
    info: dict = field(default_factory=dict)

    @property
    def stable_fraction(self) -> float:
        """Share of stable samples (float; NaN for an empty result)."""
        return float(self.frame["stable"].mean()) if len(self.frame) else float("nan")


def _analyse_chunk(Km, f, speed, t, dt, fine_window, check, store):
    tm = {}
    t0 = time.perf_counter()
    batch = closed_loop_batch(Km, f, speed)
    t1 = time.perf_counter()
    poles = batch_poles(batch.A)
    t2 = time.perf_counter()
    Y = _augmented_power_tables(batch.A, batch.B, batch.C, batch.D, dt, t.size - 1, 64)
    met = _step_metrics(t, Y)
    t3 = time.perf_counter()
    if fine_window is not None:
        tw, nf = fine_window
        Yf = _augmented_power_tables(batch.A, batch.B, batch.C[2:3], batch.D[2:3], float(tw) / int(nf), int(nf), 64)
        with np.errstate(invalid="ignore"):
            met["peak_u"] = np.fmax(met["peak_u"], np.max(np.abs(Yf[:, 0]), axis=1))
    t4 = time.perf_counter()
    sp = sensitivity_peaks(Km, batch, poles=poles, check=check)
    t5 = time.perf_counter()
    sa = np.max(poles.real, axis=1)
    res = {
        "stable": sa < 0,
        "spectral_abscissa": sa,
        **met,
        **{k: sp[k] for k in ("S_peak", "S_freq", "T_peak", "T_freq")},
    }
    for k, v in zip(
        ("build", "poles", "step", "fine", "sweep"), (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4), strict=True
    ):
        tm[k] = v
    return res, sp["S_statespace_mismatch"], (Y if store else None), tm


def default_workers() -> int:
    """Threads used by :func:`monte_carlo` by default.

    2 (on a machine with ≥ 2 CPUs) only if OpenBLAS is limited to one thread
    (``OPENBLAS_NUM_THREADS=1`` or ``OMP_NUM_THREADS=1`` in the environment),
    otherwise 1: the stacked matrix products call OpenBLAS, whose own threads
    oversubscribe the cores when two chunks run at once, which measured
    slower than one thread on the 2-core study machine.

    Returns
    -------
    int
        1 or 2.

    Examples
    --------
    >>> from auvlib.uncertain import default_workers
    >>> default_workers() in (1, 2)
    True
    """
    one_blas = "1" in (os.environ.get("OPENBLAS_NUM_THREADS"), os.environ.get("OMP_NUM_THREADS"))
    return max(1, min(2, os.cpu_count() or 1)) if one_blas else 1


def monte_carlo(
    K,
    factors=None,
    speed=None,
    t_final: float = T_FINAL,
    dt: float = DT,
    fine_window=FINE_WINDOW,
    store: bool = False,
    chunk: int = 500,
    progress=None,
    check: bool = True,
    workers: int | None = None,
) -> MonteCarloResult:
    """Batched step response, ‖S‖∞/‖T‖∞ and stability of N perturbed loops (Section 6, Figs 3, 5–7).

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction or Design
        Controller, u = K (r − z).
    factors : array (N, 3) or list of dicts, optional
        Perturbations (e.g. :func:`auvlib.uncertain.uncertainty.sample_factors`); ``None``
        is the nominal plant only.
    speed : float, optional
        Forward speed U (m/s).
    t_final, dt : float
        Step-response grid (default 0–30 s in 0.01 s steps, Figs 3–5).
    fine_window : (float, int) or None
        Window (s) and number of steps of the fine grid on which the initial
        fin-command peak is also searched; ``None`` to skip.
    store : bool
        Keep the trajectories ``z, θ, u`` (N × T × 3 floats: use for tens or
        hundreds of samples, e.g. the 20 of Fig. 3).
    chunk : int
        Samples processed together (bounds memory: chunk·3·T floats).
    progress : callable, optional
        ``progress(done, total)`` after each chunk (called from the calling thread).
    check : bool
        Cross-check ‖S‖∞ against a state-space solve (see :func:`~auvlib.uncertain.peaks.sensitivity_peaks`).
    workers : int, optional
        Threads working on chunks concurrently (numpy releases the GIL in the
        heavy kernels); default :func:`default_workers`.  Results do not
        depend on it (nor on ``chunk``: every kernel works sample by sample).

    Returns
    -------
    MonteCarloResult
        One row per perturbation (the nominal plant alone for ``factors=None``).

    Raises
    ------
    ParameterError
        For a bad controller, factors, speed or time grid, before any computation.

    Examples
    --------
    The eight vertices of the box with the paper's H∞ controller:

    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import monte_carlo, vertex_factors
    >>> res = monte_carlo(hinf_design_for(paper_parameters()), vertex_factors())
    >>> res.stable_fraction
    1.0
    >>> float(res.frame["S_peak"].max())  # the worst ‖S‖∞ at a vertex
    1.97
    """
    Km = prepare_controller(K)
    f = np.atleast_2d(as_factor_array(factors))
    N = f.shape[0]
    t = step_time_grid(t_final, dt)
    chunk = max(1, int(chunk))
    workers = default_workers() if workers is None else max(1, int(workers))
    cols = {c: np.empty(N) for c in METRIC_COLUMNS}
    cols["stable"] = np.empty(N, bool)
    traj = {k: np.empty((N, t.size)) for k in OUTPUTS} if store else None
    timings = {"build": 0.0, "poles": 0.0, "step": 0.0, "fine": 0.0, "sweep": 0.0}
    mismatch = 0.0
    slices = [slice(s0, min(N, s0 + chunk)) for s0 in range(0, N, chunk)]
    t_start = time.perf_counter()

    def run(sl):
        return sl, _analyse_chunk(Km, f[sl], speed, t, dt, fine_window, check, store)

    def collect(sl, out, done):
        nonlocal mismatch
        res, mm, Y, tm = out
        if np.isfinite(mm):
            mismatch = max(mismatch, mm)
        for k, v in res.items():
            cols[k][sl] = v
        if store:
            for i, k in enumerate(OUTPUTS):
                traj[k][sl] = Y[:, i]
        for k, v in tm.items():
            timings[k] += v
        if progress is not None:
            progress(done, N)

    done = 0
    if workers == 1 or len(slices) == 1:
        for sl in slices:
            _, out = run(sl)
            done += sl.stop - sl.start
            collect(sl, out, done)
    else:
        with ThreadPoolExecutor(max_workers=workers) as ex:
            futures = [ex.submit(run, sl) for sl in slices]
            for fut in as_completed(futures):
                sl, out = fut.result()
                done += sl.stop - sl.start
                collect(sl, out, done)
    frame = pd.DataFrame({**{n: f[:, i] for i, n in enumerate(PARAMETER_NAMES)}, **cols})
    info = {
        "timings": timings,
        "wall_time": time.perf_counter() - t_start,
        "workers": workers,
        "S_statespace_mismatch": mismatch if check else float("nan"),
        "controller_states": Km.nstates,
        "dt": float(dt),
        "t_final": float(t_final),
        "fine_window": fine_window,
    }
    return MonteCarloResult(f, frame, t, traj, info)


__all__ = [
    "step_time_grid",
    "step_outputs",
    "MonteCarloResult",
    "monte_carlo",
    "batched_expm",
    "default_workers",
    "OUTPUTS",
    "METRIC_COLUMNS",
    "T_FINAL",
    "DT",
]
