"""System norms, computed independently of the synthesis routines (eq. 12–14).

* :func:`hinf_norm` — Hamiltonian-based level-set iteration (Boyd–Balakrishnan,
  Bruinsma–Steinbuch): exact to a relative tolerance, with the peak frequency.
* :func:`hinf_norm_sweep` — dense frequency sweep; a cross-check only.
* :func:`h2_norm` — controllability Gramian from a Lyapunov equation (eq. 13).
* :func:`h2_norm_impulse` — energy of the impulse response, sampled exactly
  with a step that doubles as the fast modes die out (stiff loops included);
  a cross-check only.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as la

from .frequency import frequency_response


def _abcd(sys):
    if not hasattr(sys, "A"):  # a TransferFunction
        import control as ct

        sys = ct.ss(sys)
    return (np.asarray(sys.A, float), np.asarray(sys.B, float), np.asarray(sys.C, float), np.asarray(sys.D, float))


def is_stable(sys, margin: float = 0.0) -> bool:
    """True if every eigenvalue of ``sys.A`` has real part < −margin."""
    A = np.asarray(sys.A, float)
    return A.size == 0 or bool(np.max(np.linalg.eigvals(A).real) < -margin)


def freqresp_matrix(sys, omega) -> np.ndarray:
    """Frequency response ``G(jω)`` of a python-control system, shape (len(ω), p, m).

    The system's realisation (a transfer function is realised first) evaluated by
    :func:`auvlib.control.frequency.frequency_response`.  At a frequency where jωI − A is
    exactly singular to working precision (a pole on the jω-axis, or one that rounding
    puts there) every entry is ``inf``: the response is unbounded, which norm tests must
    read as "too large", never as "small".

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    omega : array_like
        Frequencies (rad/s), a scalar or 1-D.

    Returns
    -------
    numpy.ndarray
        Complex, shape (len(ω), p, m).

    Examples
    --------
    >>> import control as ct
    >>> G = freqresp_matrix(ct.tf([1.0], [1.0, 0.0]), [0.0, 2.0])  # 1/s
    >>> bool(np.isinf(G[0, 0, 0])), float(abs(G[1, 0, 0]))
    (True, 0.5)
    """
    return frequency_response(*_abcd(sys), np.atleast_1d(np.asarray(omega, float)))


def _on_axis(lam):
    # Candidates for imaginary-axis eigenvalues of a Hamiltonian.  Deliberately loose: near-cancelled
    # slow modes make the low-frequency eigenvalues ill-conditioned, so a true crossing can be pushed
    # well off the axis.  Every caller confirms a candidate by evaluating sigma_max at its frequency.
    scale = max(1.0, float(np.max(np.abs(lam))))
    return np.abs(lam.real) <= 1e-8 * scale + 1e-3 * np.abs(lam)


def _on_axis_strict(lam):
    # eigenvalues that are imaginary to rounding (slow real poles such as -1e-4 are not)
    scale = max(1.0, float(np.max(np.abs(lam))))
    return np.abs(lam.real) <= 1e-10 * scale + 1e-6 * np.abs(lam)


def _probe_grid(A):
    """Log grid spanning the system's pole magnitudes (two decades either side)."""
    mags = np.abs(np.linalg.eigvals(A))
    mags = mags[mags > 0]
    lo = np.log10(mags.min()) - 2 if mags.size else -4
    hi = np.log10(mags.max()) + 2 if mags.size else 4
    return np.concatenate([[0.0], np.logspace(lo, hi, 160)])


def sigma_max(sys, omega) -> np.ndarray:
    """Largest singular value of G(jω) on a frequency grid; ``inf`` where G(jω) is not finite."""
    G = freqresp_matrix(sys, omega)
    finite = np.all(np.isfinite(G), axis=(1, 2))
    out = np.full(G.shape[0], np.inf)
    if np.any(finite):
        out[finite] = np.linalg.svd(G[finite], compute_uv=False)[:, 0]
    return out


_sigma_max = sigma_max


def hamiltonian(sys, gamma: float) -> np.ndarray:
    """Hamiltonian matrix H(γ) of a system with ‖D‖ < γ (the test behind eq. 14).

    With R = γ²I − DᵀD,
    ``H = [[A + B R⁻¹DᵀC, B R⁻¹Bᵀ], [−Cᵀ(I + D R⁻¹Dᵀ)C, −(A + B R⁻¹DᵀC)ᵀ]]``.
    For a stable system, ‖G‖∞ < γ if and only if H(γ) has no eigenvalue on
    the imaginary axis.

    Raises
    ------
    ValueError
        If γ <= ‖D‖.
    """
    A, B, C, D = (np.atleast_2d(M) for M in _abcd(sys))
    m, p = B.shape[1], C.shape[0]
    R = gamma * gamma * np.eye(m) - D.T @ D
    if np.min(np.linalg.eigvalsh(R)) <= 0:
        raise ValueError(f"gamma: must exceed ‖D‖ = {np.linalg.norm(D, 2):.6g}")
    Ri = np.linalg.inv(R)
    Ah = A + B @ Ri @ D.T @ C
    return np.block([[Ah, B @ Ri @ B.T], [-C.T @ (np.eye(p) + D @ Ri @ D.T) @ C, -Ah.T]])


def hinf_norm(sys, rtol: float = 1e-9, max_iter: int = 100):
    """H∞ norm of a stable continuous-time system and the frequency where it peaks.

    Parameters
    ----------
    sys : control.StateSpace
        Asymptotically stable system.
    rtol : float
        Relative tolerance on the norm.

    Returns
    -------
    (float, float)
        ``(‖sys‖∞, ω_peak)`` with ω_peak in rad/s (``inf`` if the peak is
        the high-frequency gain D).  ``(inf, nan)`` for an unstable system.

    Notes
    -----
    γ is a singular value of G(jω) iff the Hamiltonian H(γ) has the
    eigenvalue jω; between consecutive imaginary eigenvalues the midpoints
    give a better lower bound, which converges quadratically.
    """
    A, B, C, D = _abcd(sys)
    n = A.shape[0]
    if n and not is_stable(sys):
        return float("inf"), float("nan")
    dmax = np.linalg.norm(D, 2) if D.size else 0.0
    if n == 0:
        return float(dmax), float("inf")
    ev = np.linalg.eigvals(A)
    cand = np.unique(np.concatenate([_probe_grid(A), np.abs(ev.imag), np.abs(ev)]))
    s = _sigma_max(sys, cand)
    k = int(np.argmax(s))
    lb, wpk = float(s[k]), float(cand[k])
    if not np.isfinite(lb):  # a pole on the jω-axis to rounding
        return float("inf"), wpk
    if dmax >= lb:
        lb, wpk = dmax, float("inf")
    if lb == 0.0:
        return 0.0, 0.0
    for _ in range(max_iter):
        lam = np.linalg.eigvals(hamiltonian(sys, lb * (1.0 + 2.0 * rtol)))
        im = np.sort(lam.imag[_on_axis(lam) & (lam.imag >= 0)])
        if im.size == 0:
            return _refine(sys, lb, wpk)
        if im.size == 1:
            mids = im
        else:
            mids = 0.5 * (im[:-1] + im[1:])
        s = _sigma_max(sys, mids)
        k = int(np.argmax(s))
        if s[k] <= lb * (1.0 + rtol):
            return _refine(sys, lb, wpk)
        lb, wpk = float(s[k]), float(mids[k])
        if not np.isfinite(lb):
            return float("inf"), wpk
    return float(lb), wpk


def _refine(sys, lb, wpk):
    """Polish the peak locally: near a flat or tangent peak the Hamiltonian test can stop early."""
    if not np.isfinite(wpk):
        return float(lb), wpk
    from scipy.optimize import minimize_scalar

    x0 = np.log(max(wpk, 1e-12))
    r = minimize_scalar(
        lambda x: -_sigma_max(sys, [np.exp(x)])[0],
        bounds=(x0 - 0.05, x0 + 0.05),
        method="bounded",
        options={"xatol": 1e-10},
    )
    if -r.fun > lb:
        return float(-r.fun), float(np.exp(r.x))
    return float(lb), wpk


def hinf_norm_sweep(sys, omega=None):
    """H∞ norm by a dense log-spaced sweep (cross-check; a lower bound)."""
    if omega is None:
        omega = np.logspace(-6, 6, 24001)
    s = _sigma_max(sys, omega)
    k = int(np.argmax(s))
    return float(s[k]), float(omega[k])


def h2_norm(sys) -> float:
    """H2 norm ``sqrt(trace(C Wc Cᵀ))`` with A Wc + Wc Aᵀ + B Bᵀ = 0 (eq. 13).

    Returns ``inf`` when the system is unstable or has a nonzero D.
    """
    A, B, C, D = _abcd(sys)
    if D.size and np.any(np.abs(D) > 0):
        return float("inf")
    if A.size == 0:
        return 0.0
    if not is_stable(sys):
        return float("inf")
    Wc = la.solve_continuous_lyapunov(A, -B @ B.T)
    return float(np.sqrt(max(np.trace(C @ Wc @ C.T), 0.0)))


def h2_norm_impulse(sys, rtol_step: float = 0.05, steps_per_block: int = 1000, decay: float = 40.0) -> float:
    """H2 norm as the energy of the impulse response g(t) = C e^{At} B (eq. 13); a cross-check of :func:`h2_norm`.

    g is sampled exactly (one matrix exponential per block) and integrated
    by Simpson's rule on blocks of ``steps_per_block`` equal steps; the step
    starts at ``rtol_step``/|λ|max and doubles from block to block, until the
    slowest mode has decayed by e^{-decay}.  A uniform grid cannot resolve a
    stiff loop (closed-loop poles from ~1e-4 to ~1e3 rad/s here) with any
    reasonable number of points; this one costs a few tens of thousands of
    matrix–vector products.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    rtol_step : float
        First step times the largest pole modulus (resolution of the fastest mode).
    steps_per_block : int
        Steps per block of constant step (rounded up to an even number for Simpson's rule).
    decay : float
        The integration stops at ``decay``/|Re λ|slowest.

    Returns
    -------
    float
        ‖sys‖₂; ``inf`` for a nonzero D (the impulse response has a delta)
        or a system that is not asymptotically stable; 0 without states.

    Examples
    --------
    >>> import control as ct
    >>> G = ct.ss(ct.tf([1.0], [1.0, 1.0]))
    >>> abs(h2_norm_impulse(G) / h2_norm(G) - 1) < 1e-6
    True
    """
    A, B, C, D = (np.atleast_2d(M) for M in _abcd(sys))
    if D.size and np.any(np.abs(D) > 0):
        return float("inf")
    if A.size == 0:
        return 0.0
    lam = np.linalg.eigvals(A)
    if np.max(lam.real) >= 0:
        return float("inf")
    dt = rtol_step / float(np.max(np.abs(lam)))
    t_end = decay / float(-np.max(lam.real))
    X = B.copy()
    t, energy = 0.0, 0.0
    nb = int(steps_per_block) + (int(steps_per_block) % 2)
    wts = np.ones(nb + 1)
    wts[1:-1:2], wts[2:-1:2] = 4.0, 2.0
    while t < t_end:
        Phi = la.expm(A * dt)
        e = np.empty(nb + 1)
        for k in range(nb + 1):
            y = C @ X
            e[k] = float(np.sum(y * y))
            if k < nb:
                X = Phi @ X
        energy += dt / 3.0 * float(wts @ e)
        t += nb * dt
        dt *= 2.0  # the fast modes have died out over this block
    return float(np.sqrt(energy))


def hinf_norm_below(sys, gamma: float, rtol: float = 1e-2) -> bool:
    """True if ``sys`` is stable and ‖sys‖∞ < γ: the feasibility test of the γ bisection.

    Two checks.  (1) The Hamiltonian H(γ) has no eigenvalue on the jω-axis
    (to rounding); an eigenvalue that only lies close to the axis is
    confirmed by evaluating σ_max(G(jω)) at its frequency, so a lightly damped
    pole is not taken for a crossing.  (2) σ_max on a probe grid (and at
    looser Hamiltonian candidates) stays below γ(1 + rtol): this catches peaks
    the eigenvalue test misses when near-cancelled slow modes make the
    Hamiltonian ill-conditioned.  The slack in (2) is needed because near
    γ_opt the central controller makes σ_max flat and equal to γ over decades
    of frequency, and rounding puts it a little above γ.
    """
    A, B, C, D = _abcd(sys)
    if A.size and not is_stable(sys):
        return False
    if D.size and np.linalg.norm(D, 2) >= gamma:
        return False
    if A.size == 0:
        return True
    lam = np.linalg.eigvals(hamiltonian(sys, gamma))
    strict = np.abs(lam[_on_axis_strict(lam)].imag)
    if strict.size and np.max(_sigma_max(sys, strict)) >= gamma * (1.0 - 1e-6):
        return False
    probe = np.concatenate([np.abs(lam[_on_axis(lam)].imag), _probe_grid(A)])
    return bool(np.max(_sigma_max(sys, probe)) < gamma * (1.0 + rtol))
