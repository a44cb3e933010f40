"""Frequency response of state-space systems, G(s) = C (sI − A)⁻¹ B + D, at s = jω or z = e^{jω dt}.

The one evaluation of a realisation on the imaginary axis (or the unit circle) that the
library uses: for the loop functions of eq. 15–17, the norms of eq. 12–14 and the γ
bisection behind eq. 14, the controllers of the Monte Carlo and of the sweep, the
discretised autopilots.  :func:`frequency_response` evaluates one system at frequencies of
any shape, a batch of N systems (stacked matrices) at common frequencies, or a batch at one
frequency per system.  Three solvers (``method``), each for the callers whose stored
results were computed with it:

* ``"hessenberg"`` (one system; the default): one orthogonal Hessenberg reduction
  ``H = Qᵀ A Q``, then LAPACK's LU (``numpy.linalg.solve``) of ``sI − H`` at every
  frequency.  :func:`auvlib.control.norms.freqresp_matrix`, so the H∞ norms and the
  feasibility test of the γ bisection (``hinf_norm_below``),
  which decides on σ_max values equal to γ to rounding: the book's designs depend on this
  path's rounding (measured: computing those norms with ``"structured"`` instead moved
  the γ of the paper design from 0.8854629259 to 0.8854626332 and its controller's fastest
  pole from 875.77 to 875.83 rad/s).  Against ``"dense"`` it is as fast within 8 % up to
  1302 frequencies (the LU does not use the structure; 1.3x faster at 20 000 frequencies
  for n = 12 and 30) and less accurate (see ``"structured"``): it is kept for those results.
* ``"structured"`` (one system): the same reduction, then an LU with partial pivoting
  written for the Hessenberg structure and vectorised over the frequencies (O(n²) per
  frequency instead of O(n³)); the Monte Carlo's
  (:class:`auvlib.uncertain.loop_batch.ControllerModel`), which evaluates one controller
  at 10⁴–10⁵ points.  Measured (one core of a shared 2-core machine, best of 5, against
  ``"dense"``): 1.7x faster at 400 frequencies, 2.5x at 1302 (the μ grid) and 3.4x at
  20 000 for the paper's H∞ controller (n = 5); 1.8–3.7x for random stable systems of
  order 12 and 30.  Its accuracy, against an exact rational evaluation on that controller
  (entries up to 1e6, a zero cancelling a pole near −1e-4): relative error 4e-6 below
  0.01 rad/s and 3e-10 above 1 rad/s, ``"hessenberg"`` 4e-6 and 1.5e-10, ``"dense"``
  1.5e-6 and 2e-11 (the reduction itself rounds at ‖A‖ eps).
* ``"dense"`` (one system or a batch; the only solver for a batch): LAPACK's LU of the
  stacked ``sI − A_i``, no reduction (a batch would need one per system).  The sweep's,
  the discretised controllers', the Monte Carlo's state-space check.  Measured against
  the ``"structured"`` solver called system by system (100 random systems of order 5):
  1.1–1.8x faster at 401 common frequencies, 200x faster at one frequency per system (the
  sweep's golden-section steps, 1000 systems), but 1.7x slower at the 1302 frequencies of
  the μ grid; the sweep keeps it there because its stored results were computed with it.

At a frequency where ``sI − A`` is exactly singular to working precision (a pole on the
axis, or one that rounding puts there) every entry of the response is ``inf``, whichever
the solver: the response is unbounded, which the norm tests must read as "too large",
never as "small".
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as la

__all__ = ["METHODS", "frequency_response", "hessenberg_realisation"]


def hessenberg_realisation(A, B, C):
    """Orthogonally similar realisation ``(H, Qᵀ B, C Q)`` with ``H = Qᵀ A Q`` upper Hessenberg.

    Computed once per system and passed to :func:`frequency_response` with
    ``hessenberg=True``, it spares the reduction on every later call (the ``"structured"``
    solver then costs O(n²) per frequency).

    Parameters
    ----------
    A, B, C : array_like
        Realisation, shapes (n, n), (n, m), (p, n).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        ``H`` (n, n), ``Qᵀ B`` (n, m), ``C Q`` (p, n).

    Examples
    --------
    >>> import numpy as np
    >>> H, Bh, Ch = hessenberg_realisation(
    ...     np.diag([-1.0, -2.0, -3.0]) + 1.0, np.ones((3, 1)), np.ones((1, 3))
    ... )
    >>> bool(np.all(np.tril(H, -2) == 0))
    True
    """
    A, B, C = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C))
    if A.shape[0] == 0:
        return A, B, C
    H, Q = la.hessenberg(A, calc_q=True)
    return H, Q.T @ B, C @ Q


def _points(omega, dt):
    """The points s = jω (continuous) or z = e^{jω dt} (discrete) of the frequencies ω (rad/s)."""
    w = np.asarray(omega, float)
    return 1j * w if dt is None else np.exp(1j * w * float(dt))


def _hessenberg_solve(H, Bh, Ch, D, s):
    """C (sI − H)⁻¹ B + D at the points ``s`` (P,) of one system in Hessenberg form: (P, p, m).

    The ``"structured"`` solver (speed and accuracy measured in the module docstring).
    Partial pivoting on a Hessenberg matrix only ever compares rows k and k + 1, so the
    elimination is n − 1 row operations applied to all the points at once; the points are
    the last axis so that each operation is one contiguous vector operation.  Each input
    column is a right-hand side of its own (the points of column j are j·P … j·P + P − 1),
    so that a single-input system runs on exactly the arrays of the Monte Carlo's earlier
    SISO evaluator and its stored results are kept to the last bit.  The result of a point
    can still differ in the last bits with the number of points evaluated with it (numpy
    picks vector loops by length): equal to rounding, not bit for bit.
    """
    n, P = H.shape[0], s.size
    p, m = D.shape
    sp = np.tile(s, m)
    M = np.empty((n, n, m * P), complex)
    M[:] = -H[:, :, None]
    M[np.arange(n), np.arange(n)] += sp
    r = np.empty((n, m * P), complex)
    r[:] = np.repeat(Bh, P, axis=1)
    singular = np.zeros(m * P, bool)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for k in range(n - 1):
            sw = np.abs(M[k + 1, k]) > np.abs(M[k, k])
            top, bot = M[k, k:].copy(), M[k + 1, k:]
            M[k, k:] = np.where(sw, bot, top)
            M[k + 1, k:] = np.where(sw, top, bot)
            rt = r[k].copy()
            r[k] = np.where(sw, r[k + 1], rt)
            r[k + 1] = np.where(sw, rt, r[k + 1])
            singular |= M[k, k] == 0
            f = M[k + 1, k] / M[k, k]
            M[k + 1, k + 1 :] -= f * M[k, k + 1 :]
            r[k + 1] -= f * r[k]
        singular |= M[n - 1, n - 1] == 0
        x = np.empty_like(r)
        for i in range(n - 1, -1, -1):
            acc = r[i].copy()
            for j in range(i + 1, n):  # fixed order
                acc -= M[i, j] * x[j]
            x[i] = acc / M[i, i]
        out = np.empty((p, m * P), complex)
        for q in range(p):
            out[q] = np.repeat(D[q], P)
            for i in range(n):
                out[q] += Ch[q, i] * x[i]
    out[:, singular] = np.inf
    return np.moveaxis(out.reshape(p, m, P), -1, 0)


def _dense_solve(A, B, C, D, s):
    """C_i (s I − A_i)⁻¹ B_i + D_i by LAPACK on stacked matrices: A (..., n, n), s (...,) → (..., p, m).

    The ``"dense"`` and ``"hessenberg"`` solvers.  The leading axes of ``A`` (and of B, C, D)
    and of ``s`` broadcast together: each system is solved at its own point.  A singular
    stack falls back to one solve per point (LAPACK reports an exactly zero pivot).
    """
    n = A.shape[-1]
    M = s[..., None, None] * np.eye(n) - A
    Bs = np.broadcast_to(B, M.shape[:-1] + (B.shape[-1],))
    try:
        return C @ np.linalg.solve(M, Bs) + D
    except np.linalg.LinAlgError:
        pass  # some point is singular: solve one by one
    lead = M.shape[:-2]
    C, D = np.broadcast_to(C, (*lead, *C.shape[-2:])), np.broadcast_to(D, (*lead, *D.shape[-2:]))
    G = np.empty((*lead, *D.shape[-2:]), complex)
    for idx in np.ndindex(*lead):
        try:
            G[idx] = C[idx] @ np.linalg.solve(M[idx], Bs[idx]) + D[idx]
        except np.linalg.LinAlgError:
            G[idx] = np.inf
    return G


#: The solvers of :func:`frequency_response` (see the module docstring).
METHODS = ("hessenberg", "structured", "dense")


def frequency_response(A, B, C, D, omega, *, dt=None, paired=False, method=None, hessenberg=False) -> np.ndarray:
    """Frequency response ``G = C (sI − A)⁻¹ B + D`` of one system or of a batch of systems.

    Evaluated at s = jω, or, with ``dt``, at z = e^{jω dt} (the response of a discrete
    system of sample time ``dt`` at the frequency ω, e.g. a discretised controller).

    Parameters
    ----------
    A, B, C, D : array_like
        One realisation, shapes (n, n), (n, m), (p, n), (p, m); or a batch of N
        realisations of one order, shapes (N, n, n), (N, n, m), (N, p, n), (N, p, m)
        (B, C or D of a batch may also be one matrix that all the systems share).
    omega : array_like
        Frequencies (rad/s).  One system: any shape W.  A batch: shape (F,), common to
        all the systems, or, with ``paired``, shape (N,), one per system.
    dt : float, optional
        Sample time (s) of a discrete system: evaluate at z = e^{jω dt}.
    paired : bool
        For a batch: ``omega[i]`` is the frequency of system i only.
    method : str, optional
        The solver, one of :data:`METHODS` (what each is for: the module docstring).
        Default ``"hessenberg"`` for one system, ``"dense"`` (the only one) for a batch.
    hessenberg : bool
        With ``"hessenberg"`` or ``"structured"``: ``A`` is already upper Hessenberg (from
        :func:`hessenberg_realisation`, kept by a caller that evaluates the same system
        many times), so no reduction.

    Returns
    -------
    numpy.ndarray
        Complex; one system: shape W + (p, m); a batch: (N, F, p, m), or (N, p, m) with
        ``paired``.  ``inf`` (every entry of that G) where sI − A is exactly singular.

    Raises
    ------
    ValueError
        If the shapes do not fit together, or ``method`` is unknown or not one for a batch.

    Examples
    --------
    >>> import numpy as np
    >>> G = frequency_response([[-1.0]], [[1.0]], [[1.0]], [[0.0]], [0.0, 1.0])  # 1/(s + 1)
    >>> G.shape
    (2, 1, 1)
    >>> [round(float(abs(g)), 4) for g in G[:, 0, 0]]
    [1.0, 0.7071]
    >>> bool(
    ...     np.isinf(frequency_response([[0.0]], [[1.0]], [[1.0]], [[0.0]], [0.0])[0, 0, 0])
    ... )  # 1/s at s = 0
    True
    """
    if method is not None and method not in METHODS:
        raise ValueError(f"method: expected one of {METHODS}, got {method!r}")
    A, B, C, D = (np.asarray(M, float) for M in (A, B, C, D))
    if A.ndim <= 2:
        A, B, C, D = (np.atleast_2d(M) for M in (A, B, C, D))
        s = _points(omega, dt)
        n, shape = A.shape[0], s.shape
        _check(A.shape[0], A.shape[1], B.shape, C.shape, D.shape)
        if n == 0:
            return np.broadcast_to(D, (*shape, *D.shape)).astype(complex)
        method = method or "hessenberg"
        if method != "dense" and not hessenberg:
            A, B, C = hessenberg_realisation(A, B, C)
        solve = _hessenberg_solve if method == "structured" else _dense_solve
        return solve(A, B, C, D, s.reshape(-1)).reshape(*shape, *D.shape)
    if A.ndim != 3:
        raise ValueError(f"A: expected shape (n, n) or (N, n, n), got {A.shape}")
    if method not in (None, "dense"):
        raise ValueError(f"method: a batch is solved by 'dense' only, got {method!r}")
    N, n = A.shape[0], A.shape[1]
    if any(M.ndim not in (2, 3) or (M.ndim == 3 and M.shape[0] != N) for M in (B, C, D)):
        raise ValueError(f"B, C, D: expected {N} stacked matrices or one shared, got {B.shape}, {C.shape}, {D.shape}")
    B, C, D = (np.broadcast_to(M, (N, *M.shape[-2:])) for M in (B, C, D))
    _check(n, A.shape[2], B.shape[1:], C.shape[1:], D.shape[1:])
    s = _points(omega, dt)
    if paired:
        if s.shape != (N,):
            raise ValueError(f"omega: expected one frequency per system, shape ({N},), got {s.shape}")
        if n == 0:
            return D.astype(complex)
        return _dense_solve(A, B, C, D, s)
    if s.ndim != 1:
        raise ValueError(f"omega: expected a 1-D array of common frequencies, got shape {s.shape}")
    if n == 0:
        return np.broadcast_to(D[:, None], (N, s.size, *D.shape[1:])).astype(complex)
    return _dense_solve(A[:, None], B[:, None], C[:, None], D[:, None], s[None, :])


def _check(n, n2, b, c, d):
    if n != n2 or b[0] != n or c[1] != n or d != (c[0], b[1]):
        raise ValueError(f"A, B, C, D: shapes ({n}, {n2}), {tuple(b)}, {tuple(c)}, {tuple(d)} do not fit together")
