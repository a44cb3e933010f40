"""Small tools that make eq. 12–14 concrete (the H∞ theory chapter).

* :func:`~auvlib.control.theory.second_order` and its closed-form peak and H2 norm — an example with
  known answers.
* :func:`~auvlib.control.norms.hamiltonian` / :func:`~auvlib.control.theory.imaginary_axis_crossings` — the test
  behind :func:`~auvlib.control.norms.hinf_norm`: γ is a singular value of G(jω) exactly
  when the Hamiltonian H(γ) has the eigenvalue jω.
* :func:`~auvlib.control.theory.worst_case_direction`, :func:`~auvlib.control.theory.sinusoid_energy_gain`,
  :func:`~auvlib.control.theory.worst_case_input_gain` — eq. 12 read literally: the ratio of output to
  input energy for the worst sinusoid, computed by exact propagation (no ODE
  solver, no frequency response).
* eq. 13 as the energy of the impulse response is
  :func:`auvlib.control.norms.h2_norm_impulse` (sampled exactly with a step that
  doubles as the fast modes die out, so stiff closed loops with poles from
  1e-4 to 1e3 rad/s are handled).

Nothing here calls the synthesis code.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import scipy.linalg as la

from .norms import freqresp_matrix, hamiltonian, sigma_max


def _abcd(sys):
    if not hasattr(sys, "A"):
        sys = ct.ss(sys)
    return tuple(np.atleast_2d(np.asarray(M, float)) for M in (sys.A, sys.B, sys.C, sys.D))


# ---------------------------------------------------------------- an example with known answers


def second_order(wn: float = 1.0, zeta: float = 0.1) -> ct.StateSpace:
    """The lightly damped oscillator ωn²/(s² + 2ζωn s + ωn²) as a state-space system.

    An example whose H∞ and H2 norms are known in closed form
    (:func:`~auvlib.control.theory.second_order_peak`,
    :func:`~auvlib.control.theory.second_order_h2`), to check the norm routines against.

    Parameters
    ----------
    wn : float, optional
        Natural frequency ωn (rad/s).
    zeta : float, optional
        Damping ratio ζ.

    Returns
    -------
    control.StateSpace
        Two states, unit DC gain.

    Examples
    --------
    >>> from auvlib.control import hinf_norm, second_order
    >>> G = second_order(wn=2.0, zeta=0.05)
    >>> G.nstates, hinf_norm(G)[0]
    (2, 10.01)
    """
    return ct.ss(ct.tf([wn * wn], [1.0, 2.0 * zeta * wn, wn * wn]))


def second_order_peak(wn: float = 1.0, zeta: float = 0.1):
    """Closed-form H∞ norm of :func:`~auvlib.control.theory.second_order` and its peak frequency.

    Parameters
    ----------
    wn : float, optional
        Natural frequency ωn (rad/s).
    zeta : float, optional
        Damping ratio, 0 < ζ < 1/√2 (a resonance peak above the DC gain).

    Returns
    -------
    (float, float)
        ``(1 / (2ζ√(1−ζ²)), ωn√(1−2ζ²))``: the peak gain and its frequency (rad/s).

    Raises
    ------
    ValueError
        If ζ is outside (0, 1/√2).

    Examples
    --------
    >>> from auvlib.control import second_order_peak
    >>> second_order_peak(wn=1.0, zeta=0.1)
    (5.0252, 0.98995)
    """
    if not 0 < zeta < 1 / math.sqrt(2):
        raise ValueError(f"zeta: the resonance peak exists for 0 < ζ < 1/√2, got {zeta!r}")
    return 1.0 / (2.0 * zeta * math.sqrt(1.0 - zeta * zeta)), wn * math.sqrt(1.0 - 2.0 * zeta * zeta)


def second_order_h2(wn: float = 1.0, zeta: float = 0.1) -> float:
    """Closed-form H2 norm of :func:`~auvlib.control.theory.second_order`: √(ωn / (4ζ)).

    Parameters
    ----------
    wn : float, optional
        Natural frequency ωn (rad/s).
    zeta : float, optional
        Damping ratio ζ > 0.

    Returns
    -------
    float
        The H2 norm (eq. 13 of the impulse response).

    Examples
    --------
    >>> from auvlib.control import h2_norm, second_order, second_order_h2
    >>> second_order_h2(wn=4.0, zeta=0.25), h2_norm(second_order(wn=4.0, zeta=0.25))
    (2.0, 2.0)
    """
    return math.sqrt(wn / (4.0 * zeta))


# ---------------------------------------------------------------- the Hamiltonian test (eq. 14)


def imaginary_axis_crossings(sys, gamma: float, atol: float = 1e-10, rtol: float = 1e-6) -> np.ndarray:
    """Frequencies ω >= 0 (rad/s) at which H(γ) has the eigenvalue jω.

    These are exactly the frequencies where a singular value of G(jω) equals
    γ: an empty result for a stable system means ‖G‖∞ < γ.  An eigenvalue
    counts as imaginary when ``abs(Re λ) <= atol·max|λ| + rtol·|λ|`` (the rule of
    :func:`~auvlib.control.norms.hinf_norm`), so a slow stable pole such as the
    regularised integrator's is not mistaken for a crossing.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    gamma : float
        Level γ > ‖D‖.
    atol, rtol : float, optional
        Absolute (relative to the largest eigenvalue) and relative tolerances of the
        rule above.

    Returns
    -------
    numpy.ndarray
        The crossing frequencies (rad/s), increasing, each once.

    Examples
    --------
    >>> from auvlib.control import imaginary_axis_crossings, second_order
    >>> G = second_order(wn=1.0, zeta=0.1)  # ‖G‖∞ ≈ 5.03
    >>> imaginary_axis_crossings(G, 4.0)  # σ(G(jω)) = 4 on either side of the peak
    array([0.9103, 1.0636])
    >>> imaginary_axis_crossings(G, 6.0).size
    0
    """
    lam = np.linalg.eigvals(hamiltonian(sys, gamma))
    scale = max(1.0, float(np.max(np.abs(lam))))
    on = np.abs(lam.real) <= atol * scale + rtol * np.abs(lam)
    w = np.sort(lam.imag[on & (lam.imag >= 0)])
    if w.size > 1:  # a double eigenvalue at a tangency appears twice
        keep = np.concatenate([[True], np.diff(w) > rtol * np.maximum(1.0, w[1:])])
        w = w[keep]
    return w


def flat_band(sys, rel: float = 1e-3, omega=None):
    """Frequency range (rad/s) over which σ_max(G(jω)) is within ``rel`` of its largest value on the grid.

    Near-optimal H∞ closed loops are almost all-pass: σ_max is flat at γ over
    decades, and this band says more than the peak frequency does.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    rel : float, optional
        Relative depth of the band below the largest value.
    omega : array_like, optional
        Frequency grid (rad/s); default 24001 points from 1e-6 to 1e6 rad/s.

    Returns
    -------
    (float, float)
        Lowest and highest grid frequency (rad/s) within the band.

    Examples
    --------
    >>> from auvlib.control import flat_band, second_order
    >>> lo, hi = flat_band(second_order(wn=1.0, zeta=0.1), rel=1e-2)
    >>> lo < 0.98995 < hi, hi - lo < 0.05  # a sharp resonance: a narrow band
    (True, True)
    """
    omega = np.logspace(-6, 6, 24001) if omega is None else np.asarray(omega, float)
    s = sigma_max(sys, omega)
    inside = omega[s >= (1.0 - rel) * np.max(s)]
    return float(inside[0]), float(inside[-1])


# ---------------------------------------------------------------- eq. 12 in the time domain


def worst_case_direction(sys, omega: float):
    """Largest singular value of G(jω) with its input and output directions.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system with m inputs and p outputs.
    omega : float
        Frequency ω (rad/s).

    Returns
    -------
    (float, numpy.ndarray, numpy.ndarray)
        ``(σ_max, v, u)`` with G(jω) v = σ_max u; v (length m) and u (length
        p) are complex unit vectors.

    Examples
    --------
    >>> from auvlib.control import second_order, worst_case_direction
    >>> s, v, u = worst_case_direction(second_order(wn=1.0, zeta=0.1), 1.0)
    >>> s, v.shape, u.shape
    (5.0, (1,), (1,))
    """
    G = freqresp_matrix(sys, [omega])[0]
    U, s, Vh = np.linalg.svd(G)
    return float(s[0]), Vh[0].conj(), U[:, 0]


def _exo(omega, v):
    """Exosystem generating w(t) = Re(v e^{jωt}) = |v| cos(ωt + ∠v) in each input channel."""
    S = np.array([[0.0, -omega], [omega, 0.0]])
    Hw = np.column_stack([v.real, -v.imag])  # w = Hw [cos ωt, sin ωt]
    return S, Hw, np.array([1.0, 0.0])


def _augmented(sys, omega, v):
    A, B, C, D = _abcd(sys)
    n = A.shape[0]
    S, Hw, xw0 = _exo(omega, np.asarray(v, complex))
    F = np.block([[A, B @ Hw], [np.zeros((2, n)), S]])
    Hz = np.hstack([C, D @ Hw])
    Hin = np.hstack([np.zeros((Hw.shape[0], n)), Hw])
    X0 = np.concatenate([np.zeros(n), xw0])
    return F, Hz, Hin, X0


def _step_gramian(F, H, dt):
    """(e^{F dt}, ∫₀^dt e^{Fᵀt} HᵀH e^{Ft} dt) by Van Loan's block exponential."""
    N = F.shape[0]
    M = np.block([[-F.T, H.T @ H], [np.zeros((N, N)), F]]) * dt
    E = la.expm(M)
    Phi = E[N:, N:]
    W = Phi.T @ E[:N, N:]
    return Phi, 0.5 * (W + W.T)


def _step_size(F, omega, steps_per_period):
    fast = float(np.max(np.abs(np.linalg.eigvals(F))))
    return min(2.0 * math.pi / omega / steps_per_period, 8.0 / fast)


def sinusoid_energy_gain(sys, omega: float, v, t_final, steps_per_period: int = 64):
    """√(∫₀ᵀ|z|² dt / ∫₀ᵀ|w|² dt) for w(t) = Re(v e^{jωt}) applied from rest at t = 0.

    Energies are integrated exactly (the state of the system driven by a
    sinusoid generator is propagated with the matrix exponential, and each
    step's energy is Van Loan's integral of the output Gramian), so there is
    no time-discretisation error; the step size only bounds the exponentials.
    Horizons that are whole periods 2πk/ω avoid an O(1/(ωT)) ripple from
    the last partial period.

    Parameters
    ----------
    sys : control.StateSpace or TransferFunction
        Stable system.
    omega : float
        Frequency in rad/s (> 0).
    v : array_like
        Complex input direction (length = number of inputs).
    t_final : float or sequence of float
        Horizon(s) T in seconds.
    steps_per_period : int, optional
        Matrix-exponential steps per period 2π/ω (a bound on the step only).

    Returns
    -------
    float or numpy.ndarray
        The energy gain over [0, T] for each T.  It never exceeds ‖G‖∞
        (the zero-extended input is an L2 signal and truncating the output
        only removes energy) and tends to σ(G(jω)) along v as T grows.

    Raises
    ------
    ValueError
        If ω or a horizon is not positive.

    Examples
    --------
    The gain of eq. 12 for a resonant sinusoid grows with the horizon towards ‖G‖∞:

    >>> import numpy as np
    >>> from auvlib.control import second_order, second_order_peak, sinusoid_energy_gain
    >>> norm, w = second_order_peak(wn=1.0, zeta=0.1)
    >>> gains = sinusoid_energy_gain(
    ...     second_order(wn=1.0, zeta=0.1), w, [1.0], 2 * np.pi / w * np.array([5, 50])
    ... )
    >>> [round(float(g), 2) for g in gains], bool(np.all(gains < norm))
    ([3.73, 4.9], True)
    """
    F, Hz, Hin, X0 = _augmented(sys, omega, v)
    T = np.atleast_1d(np.asarray(t_final, float))
    if np.any(T <= 0) or omega <= 0:
        raise ValueError("t_final and omega must be positive")
    dt = _step_size(F, omega, steps_per_period)
    Phi, Wz = _step_gramian(F, Hz, dt)
    _, Ww = _step_gramian(F, Hin, dt)
    order = np.argsort(T)
    out = np.empty(T.size)
    x, t, ez, ew = X0.copy(), 0.0, 0.0, 0.0
    for i in order:
        k = int(round((T[i] - t) / dt))
        for _ in range(k):
            ez += x @ Wz @ x
            ew += x @ Ww @ x
            x = Phi @ x
        t += k * dt
        # exact remainder to land on T[i]
        rem = T[i] - t
        if rem > 1e-12 * max(1.0, T[i]):
            Pr, Wzr = _step_gramian(F, Hz, rem)
            _, Wwr = _step_gramian(F, Hin, rem)
            ez += x @ Wzr @ x
            ew += x @ Wwr @ x
            x = Pr @ x
            t = T[i]
        out[i] = math.sqrt(ez / ew)
    return out if np.ndim(t_final) else float(out[0])


def worst_case_input_gain(sys, omega: float, t_final, steps_per_period: int = 64):
    """Energy gain of the worst-case sinusoid: frequency ω along the maximising right singular vector.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Stable system.
    omega : float
        Frequency ω (rad/s), e.g. the peak frequency of :func:`~auvlib.control.norms.hinf_norm`.
    t_final : float or sequence of float
        Horizon(s) T in seconds.
    steps_per_period : int, optional
        As :func:`~auvlib.control.theory.sinusoid_energy_gain`.

    Returns
    -------
    float or numpy.ndarray
        As :func:`~auvlib.control.theory.sinusoid_energy_gain` with ``v`` from
        :func:`~auvlib.control.theory.worst_case_direction`.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.control import hinf_norm, second_order, worst_case_input_gain
    >>> G = second_order(wn=1.0, zeta=0.1)
    >>> norm, w = hinf_norm(G)
    >>> g = worst_case_input_gain(G, w, 2 * np.pi / w * 200)  # 200 periods
    >>> bool(0.99 * norm < g < norm)
    True
    """
    _, v, _ = worst_case_direction(sys, omega)
    return sinusoid_energy_gain(sys, omega, v, t_final, steps_per_period)


def sinusoid_response(sys, omega: float, v, t_final: float, n: int = 2001):
    """Input w(t) and output z(t) for w = Re(v e^{jωt}) from rest, sampled exactly.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    omega : float
        Frequency ω (rad/s).
    v : array_like
        Complex input direction (length = number of inputs).
    t_final : float
        Horizon (s).
    n : int, optional
        Number of samples, evenly spaced from 0 to ``t_final``.

    Returns
    -------
    dict
        ``t`` (s), ``w`` (n × m), ``z`` (n × p).

    Examples
    --------
    >>> from auvlib.control import second_order, sinusoid_response
    >>> r = sinusoid_response(
    ...     second_order(wn=1.0, zeta=0.1), 1.0, [1.0], t_final=20.0, n=201
    ... )
    >>> r["w"].shape, r["z"].shape, float(r["w"][0, 0]), float(r["z"][0, 0])
    ((201, 1), (201, 1), 1.0, 0.0)
    """
    F, Hz, Hin, X0 = _augmented(sys, omega, v)
    t = np.linspace(0.0, t_final, n)
    Phi = la.expm(F * (t[1] - t[0]))
    X = np.empty((n, F.shape[0]))
    X[0] = X0
    for k in range(1, n):
        X[k] = Phi @ X[k - 1]
    return {"t": t, "w": X @ Hin.T, "z": X @ Hz.T}


# ---------------------------------------------------------------- SLICOT's assumptions on P


def output_injection_poles(P, ncon: int = 1, nmeas: int = 1) -> np.ndarray:
    """Eigenvalues of A − B1 D21⁻¹ C2 for a generalised plant with a square, invertible D21.

    With D21 invertible the rank condition on [A − jωI, B1; C2, D21] (SLICOT
    ``sb10fd`` assumption A4) holds for all ω exactly when this matrix has no
    eigenvalue on the jω-axis.  When the disturbance reaches the loop only
    through the measurement, as in the mixed-sensitivity plant (e = w − G u),
    Y = 0 solves the filter Riccati equation and is its stabilising solution
    exactly when all these eigenvalues are in the open left half plane.

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant.
    ncon, nmeas : int, optional
        Number of controls (last inputs) and measurements (last outputs).

    Returns
    -------
    numpy.ndarray
        The eigenvalues (complex).

    Raises
    ------
    ValueError
        If D21 is not square and invertible.

    Examples
    --------
    For eq. 17 they are the poles of the regularised plant and of W1, all stable:

    >>> import numpy as np
    >>> from auvlib.control import output_injection_poles, prepare
    >>> lam = output_injection_poles(prepare()[2])
    >>> lam.size, bool(np.all(lam.real < 0))
    (5, True)
    """
    A, B, C, D = _abcd(P)
    B1, C2, D21 = B[:, : B.shape[1] - ncon], C[C.shape[0] - nmeas :, :], D[D.shape[0] - nmeas :, : B.shape[1] - ncon]
    if D21.shape[0] != D21.shape[1] or abs(np.linalg.det(D21)) < 1e-12:
        raise ValueError(f"D21 must be square and invertible, got shape {D21.shape}")
    return np.linalg.eigvals(A - B1 @ np.linalg.solve(D21, C2))


# ---------------------------------------------------------------- printing ill-conditioned numbers


def decade(x: float) -> str:
    """An upper bound of a positive number by its decade, e.g. ``"< 1e-07"``; ``"0"`` for zero.

    For quantities (SLICOT condition estimates) whose digits are not reproducible from
    machine to machine: only the decade is, so only that is printed.  (The study's
    general rule is :func:`~auvlib.base.digits.bound`.)

    Parameters
    ----------
    x : float
        A non-negative number.

    Returns
    -------
    str
        ``"< 1e+NN"`` with 10^NN the smallest power of ten above ``x``; ``"0"`` for zero;
        ``repr(x)`` for a negative or non-finite ``x``.

    Examples
    --------
    >>> from auvlib.control import decade
    >>> decade(3e-8), decade(2.5e6), decade(0.0)
    ('< 1e-07', '< 1e+07', '0')
    """
    x = float(x)
    if x == 0.0:
        return "0"
    if not math.isfinite(x) or x < 0:
        return repr(x)
    return f"< 1e{math.floor(math.log10(x)) + 1:+03d}"


def format_roots(roots, sig: int = 4, atol: float = 1e-9, far: float | None = None) -> str:
    """Poles or zeros as a short string, fastest last, complex pairs as ``a ± bj``.

    Parts smaller than ``atol`` (relative to ``max(1, abs(root))``) print as 0, so
    round-off such as −9e-17 does not make the output machine dependent.
    Roots of modulus above ``far`` (far outside the bandwidth, ill-conditioned)
    print with the digits of kind ``"fast"`` in :mod:`auvlib.base.digits`.

    Parameters
    ----------
    roots : array_like
        Complex or real roots (rad/s).
    sig : int, optional
        Significant digits of each part.
    atol : float, optional
        Relative size below which a real or imaginary part prints as 0.
    far : float, optional
        Modulus (rad/s) above which a root prints with the ``"fast"`` digits.

    Returns
    -------
    str
        The roots in order of increasing modulus, separated by commas.

    Examples
    --------
    >>> from auvlib.control import format_roots
    >>> format_roots([-875.4, -0.41 + 0.7224j, -0.41 - 0.7224j, -9e-17], far=100.0)
    '0, -0.41 ± 0.7224j, -8.8e+02'
    """
    from ..base.digits import sig as kind_digits

    sig_far = min(sig, kind_digits("fast"))
    r = np.asarray(roots, complex)
    r = r[np.argsort(np.abs(r), kind="stable")]
    out, used = [], np.zeros(r.size, bool)
    for i, z in enumerate(r):
        if used[i]:
            continue
        used[i] = True
        tol = atol * max(1.0, abs(z))
        if far is not None and abs(z) > far:
            pair = [k for k in range(i + 1, r.size) if not used[k] and abs(r[k] - np.conj(z)) <= 1e-6 * abs(z)][:1]
            used[pair] = True
            out.append(format_roots(r[[i, *pair]], sig=sig_far, atol=atol))
            continue
        re = 0.0 if abs(z.real) <= tol else z.real
        im = 0.0 if abs(z.imag) <= tol else z.imag
        if im == 0.0:
            out.append(f"{re:.{sig}g}")
            continue
        j = next((k for k in range(i + 1, r.size) if not used[k] and abs(r[k] - np.conj(z)) <= 1e-6 * abs(z)), None)
        if j is not None:
            used[j] = True
            out.append(f"{re:.{sig}g} ± {abs(im):.{sig}g}j")
        else:
            out.append(f"{re:.{sig}g}{im:+.{sig}g}j")
    return ", ".join(out)


__all__ = [
    "format_roots",
    "second_order",
    "second_order_peak",
    "second_order_h2",
    "hamiltonian",
    "imaginary_axis_crossings",
    "sigma_max",
    "flat_band",
    "worst_case_direction",
    "sinusoid_energy_gain",
    "worst_case_input_gain",
    "sinusoid_response",
    "output_injection_poles",
    "decade",
]
