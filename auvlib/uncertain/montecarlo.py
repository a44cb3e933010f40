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
  matrix exponential of ``[[A, B], [0, 0]]·dt`` (:func:`~auvlib.uncertain.batched_step.batched_expm`, the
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

import os
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .batched_step import (
    DT,
    FINE_WINDOW,
    T_FINAL,
    _augmented_power_tables,
    _step_metrics,
    step_time_grid,
)
from .loop_batch import (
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


@dataclass
class MonteCarloResult:
    """Per-sample results of :func:`monte_carlo`.

    The metric columns of ``frame`` are ``METRIC_COLUMNS``: ``stable``,
    ``spectral_abscissa`` (1/s), ``S_peak``, ``T_peak`` (‖S‖∞, ‖T‖∞) and their frequencies
    ``S_freq``, ``T_freq`` (rad/s), and the unit-step figures ``peak_z`` (m),
    ``overshoot`` (%), ``settling_time``, ``settling_time_final``, ``rise_time`` (s),
    ``final_value`` (m), ``peak_u`` (rad) and ``peak_theta`` (rad).

    Parameters
    ----------
    factors : numpy.ndarray
        (N, 3) multiplicative factors, columns :data:`~auvlib.uncertain.uncertainty.PARAMETER_NAMES`.
    frame : pandas.DataFrame
        One row per sample: factor columns then ``METRIC_COLUMNS``.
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
    >>> res = monte_carlo(
    ...     hinf_design_for(paper_parameters()), sample_factors(20), store=True
    ... )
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
    "MonteCarloResult",
    "monte_carlo",
    "default_workers",
    "OUTPUTS",
    "METRIC_COLUMNS",
]
