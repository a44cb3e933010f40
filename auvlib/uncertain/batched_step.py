"""Step responses of many closed loops at once.

A batched matrix exponential and the step outputs on a common time grid (the Monte Carlo's
step).
"""

from __future__ import annotations

import math

import numpy as np

from ..base.errors import ParameterError
from ..control.step import SETTLING_BAND, peak_magnitude, step_response_metrics
from .loop_batch import (
    ClosedLoopBatch,
)

#: Default step-response horizon (s): 0–30 s, the horizon of Figs 3–5.
T_FINAL = 30.0


#: Default step-response time step (s): with :data:`T_FINAL`, 3001 points.
DT = 0.01


#: Default fine grid for the initial fin-command transient: (window in s, steps).
FINE_WINDOW = (0.05, 1000)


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


__all__ = [
    "DT",
    "T_FINAL",
    "batched_expm",
    "step_outputs",
    "step_time_grid",
]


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
    auvlib.base.errors.ParameterError: t_final: must be a whole number of steps dt=0.3, got
    1.0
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
        Time grid (T,) in s and outputs (N, 3, T) in ``OUTPUTS`` order: depth z (m)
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
    >>> from auvlib.uncertain import (
    ...     closed_loop_batch,
    ...     perturbed_plant,
    ...     step_outputs,
    ...     vertex_factors,
    ... )
    >>> design = hinf_design_for(paper_parameters())
    >>> f = vertex_factors()
    >>> t, Y = step_outputs(closed_loop_batch(design, f), t_final=5.0)
    >>> t.shape, Y.shape
    ((501,), (8, 3, 501))
    >>> ref = ct.step_response(
    ...     ct.feedback(perturbed_plant(f[0]) * design.K, 1), T=t
    ... ).outputs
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
