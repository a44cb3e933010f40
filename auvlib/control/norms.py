"""System norms, computed independently of the synthesis routines (eq. 12–14).

None of these calls SLICOT or the LMI solver, so a norm a synthesis routine claims is
checked by other code.

* :func:`~auvlib.control.norms.hinf_norm` — Hamiltonian-based level-set iteration (Boyd–Balakrishnan,
  Bruinsma–Steinbuch): exact to a relative tolerance, with the peak frequency.
* :func:`~auvlib.control.norms.hinf_norm_sweep` — dense frequency sweep; a cross-check only.
* :func:`~auvlib.control.norms.h2_norm` — controllability Gramian from a Lyapunov equation (eq. 13).
* :func:`~auvlib.control.norms.h2_norm_impulse` — energy of the impulse response, sampled exactly
  with a step that doubles as the fast modes die out (stiff loops included);
  a cross-check only.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as la

from .frequency import frequency_response, hessenberg_realisation


def _as_ss(sys):
    """``sys`` itself, or a transfer function realised (python-control's ``ss``)."""
    if hasattr(sys, "A"):
        return sys
    import control as ct

    return ct.ss(sys)


def _abcd(sys):
    sys = _as_ss(sys)
    return (np.asarray(sys.A, float), np.asarray(sys.B, float), np.asarray(sys.C, float), np.asarray(sys.D, float))


def is_stable(sys, margin: float = 0.0) -> bool:
    """True if every eigenvalue of ``sys.A`` has real part < −margin.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system (a transfer function is realised first).
    margin : float, optional
        Required distance (rad/s) of the poles from the jω-axis.

    Returns
    -------
    bool
        True also for a system without states.
    """
    A = np.asarray(_as_ss(sys).A, float)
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


def _probe_grid(A, ev=None):
    """Log grid spanning the system's pole magnitudes (two decades either side); ``ev``: eig(A) if known."""
    mags = np.abs(np.linalg.eigvals(A) if ev is None else ev)
    mags = mags[mags > 0]
    lo = np.log10(mags.min()) - 2 if mags.size else -4
    hi = np.log10(mags.max()) + 2 if mags.size else 4
    return np.concatenate([[0.0], np.logspace(lo, hi, 160)])


def sigma_max(sys, omega) -> np.ndarray:
    """Largest singular value of G(jω) on a frequency grid; ``inf`` where G(jω) is not finite.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    omega : array_like
        Frequencies ω in rad/s.

    Returns
    -------
    numpy.ndarray
        σ_max(G(jω)) for each ω (the curve of Fig. 8 for the sensitivity).

    Examples
    --------
    >>> import control as ct
    >>> from auvlib.control import sigma_max
    >>> sigma_max(ct.tf([1.0], [1.0, 0.0]), [0.0, 2.0])  # an integrator: unbounded at ω = 0
    array([inf, 0.5])
    """
    return _largest_singular_value(freqresp_matrix(sys, omega))


def _largest_singular_value(G):
    finite = np.all(np.isfinite(G), axis=(1, 2))
    out = np.full(G.shape[0], np.inf)
    if np.any(finite):
        out[finite] = np.linalg.svd(G[finite], compute_uv=False)[:, 0]
    return out


class _Sigma:
    """σ_max of one system at any frequencies, its Hessenberg form computed once.

    The values are those of :func:`sigma_max` bit for bit (which reduces the same
    realisation to the same Hessenberg form on every call); the norms and the γ test
    evaluate one system at several sets of frequencies, and the reduction was a third of
    each evaluation's time.
    """

    def __init__(self, A, B, C, D):
        self.H, self.Bh, self.Ch = hessenberg_realisation(A, B, C)
        self.D = np.atleast_2d(np.asarray(D, float))

    def __call__(self, omega):
        w = np.atleast_1d(np.asarray(omega, float))
        return _largest_singular_value(frequency_response(self.H, self.Bh, self.Ch, self.D, w, hessenberg=True))


_sigma_max = sigma_max


def hamiltonian(sys, gamma: float) -> np.ndarray:
    """Hamiltonian matrix H(γ) of a system with ‖D‖ < γ (the test behind eq. 14).

    With R = γ²I − DᵀD,
    ``H = [[A + B R⁻¹DᵀC, B R⁻¹Bᵀ], [−Cᵀ(I + D R⁻¹Dᵀ)C, −(A + B R⁻¹DᵀC)ᵀ]]``.
    For a stable system, ‖G‖∞ < γ if and only if H(γ) has no eigenvalue on
    the imaginary axis.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system with n states.
    gamma : float
        Level γ > ‖D‖₂.

    Returns
    -------
    numpy.ndarray
        The real 2n × 2n matrix H(γ).

    Raises
    ------
    ValueError
        If γ <= ‖D‖ (a numerical precondition, not user input).

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.control import hamiltonian, second_order
    >>> G = second_order(wn=1.0, zeta=0.1)  # ‖G‖∞ ≈ 5.03
    >>> def on_axis(gamma):
    ...     lam = np.linalg.eigvals(hamiltonian(G, gamma))
    ...     return bool(np.any(np.abs(lam.real) < 1e-6))
    >>> on_axis(4.0), on_axis(6.0)
    (True, False)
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

    The norm of eq. 12/14: the peak over frequency of the largest singular value
    (Boyd–Balakrishnan / Bruinsma–Steinbuch level-set iteration on the Hamiltonian of
    :func:`~auvlib.control.norms.hamiltonian`, then a local polish of the peak).

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Asymptotically stable system.
    rtol : float, optional
        Relative tolerance on the norm.
    max_iter : int, optional
        Largest number of level-set iterations.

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

    Examples
    --------
    Against the closed form of a lightly damped oscillator:

    >>> from auvlib.control import hinf_norm, second_order, second_order_peak
    >>> hinf_norm(second_order(wn=1.0, zeta=0.1))
    (5.0252, 0.98995)
    >>> second_order_peak(wn=1.0, zeta=0.1)
    (5.0252, 0.98995)
    """
    sys = _as_ss(sys)
    A, B, C, D = _abcd(sys)
    n = A.shape[0]
    if n and not is_stable(sys):
        return float("inf"), float("nan")
    dmax = np.linalg.norm(D, 2) if D.size else 0.0
    if n == 0:
        return float(dmax), float("inf")
    ev = np.linalg.eigvals(A)
    sigma = _Sigma(A, B, C, D)
    cand = np.unique(np.concatenate([_probe_grid(A, ev), np.abs(ev.imag), np.abs(ev)]))
    s = sigma(cand)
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
            return _refine(sigma, lb, wpk)
        if im.size == 1:
            mids = im
        else:
            mids = 0.5 * (im[:-1] + im[1:])
        s = sigma(mids)
        k = int(np.argmax(s))
        if s[k] <= lb * (1.0 + rtol):
            return _refine(sigma, lb, wpk)
        lb, wpk = float(s[k]), float(mids[k])
        if not np.isfinite(lb):
            return float("inf"), wpk
    return float(lb), wpk


def _refine(sigma, lb, wpk):
    """Polish the peak locally: near a flat or tangent peak the Hamiltonian test can stop early.

    σ_max is maximised within ±0.05 in log ω of ``wpk`` (:func:`auvlib.control.peak.maximise`, Brent on
    log ω itself: see its ``normalise``).
    """
    if not np.isfinite(wpk):
        return float(lb), wpk
    from .peak import maximise

    x0 = np.log(max(wpk, 1e-12))
    x, s = maximise(lambda x: sigma([np.exp(x)])[0], x0 - 0.05, x0 + 0.05, log=False, xatol=1e-10, normalise=False)
    if s > lb:
        return float(s), float(np.exp(x))
    return float(lb), wpk


def hinf_norm_sweep(sys, omega=None):
    """H∞ norm by a dense log-spaced sweep (cross-check; a lower bound).

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    omega : array_like, optional
        Frequencies (rad/s); default 24001 points from 1e-6 to 1e6 rad/s.

    Returns
    -------
    (float, float)
        The largest σ_max on the grid and its frequency (rad/s); never above
        :func:`~auvlib.control.norms.hinf_norm`.

    Examples
    --------
    >>> from auvlib.control import hinf_norm, hinf_norm_sweep, second_order
    >>> G = second_order(wn=1.0, zeta=0.1)
    >>> peak, w = hinf_norm_sweep(G)
    >>> peak <= hinf_norm(G)[0], abs(peak / hinf_norm(G)[0] - 1) < 1e-5
    (True, True)
    """
    if omega is None:
        omega = np.logspace(-6, 6, 24001)
    s = _sigma_max(sys, omega)
    k = int(np.argmax(s))
    return float(s[k]), float(omega[k])


def h2_norm(sys) -> float:
    """H2 norm ``sqrt(trace(C Wc Cᵀ))`` with A Wc + Wc Aᵀ + B Bᵀ = 0 (eq. 13).

    The energy (eq. 13) of the impulse response, from the controllability Gramian Wc.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.

    Returns
    -------
    float
        ‖sys‖₂; ``inf`` when the system is unstable or has a nonzero D, 0 without
        states.

    Examples
    --------
    >>> from auvlib.control import h2_norm, second_order, second_order_h2
    >>> h2_norm(second_order(wn=1.0, zeta=0.1)), second_order_h2(wn=1.0, zeta=0.1)
    (1.5811, 1.5811)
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
    """H2 norm as the energy of the impulse response g(t) = C e^{At} B (eq. 13), a cross-check.

    It checks :func:`~auvlib.control.norms.h2_norm`, which solves a Lyapunov equation instead.

    g is sampled exactly (one matrix exponential per block) and integrated
    by Simpson's rule on blocks of ``steps_per_block`` equal steps; the step
    starts at ``rtol_step / max|λ|`` and doubles from block to block, until the
    slowest mode has decayed by ``exp(-decay)``.  A uniform grid cannot resolve a
    stiff loop (closed-loop poles from ~1e-4 to ~1e3 rad/s here) with any
    reasonable number of points; this one costs a few tens of thousands of
    matrix–vector products.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    rtol_step : float, optional
        First step times the largest pole modulus (resolution of the fastest mode).
    steps_per_block : int, optional
        Steps per block of constant step (rounded up to an even number for Simpson's rule).
    decay : float, optional
        The integration stops at ``decay / min|Re λ|`` (the slowest mode's time constants).

    Returns
    -------
    float
        ‖sys‖₂; ``inf`` for a nonzero D (the impulse response has a delta)
        or a system that is not asymptotically stable; 0 without states.

    Examples
    --------
    >>> import control as ct
    >>> from auvlib.control import h2_norm, h2_norm_impulse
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

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    gamma : float
        The level γ > 0.
    rtol : float, optional
        Slack of check (2).

    Returns
    -------
    bool
        True when both checks pass.
    """
    A, B, C, D = _abcd(sys)
    ev = np.linalg.eigvals(A) if A.size else None
    if A.size and not np.max(ev.real) < 0.0:
        return False
    if D.size and np.linalg.norm(D, 2) >= gamma:
        return False
    if A.size == 0:
        return True
    lam = np.linalg.eigvals(hamiltonian(sys, gamma))
    sigma = _Sigma(A, B, C, D)
    strict = np.abs(lam[_on_axis_strict(lam)].imag)
    if strict.size and np.max(sigma(strict)) >= gamma * (1.0 - 1e-6):
        return False
    probe = np.concatenate([np.abs(lam[_on_axis(lam)].imag), _probe_grid(A, ev)])
    return bool(np.max(sigma(probe)) < gamma * (1.0 + rtol))
