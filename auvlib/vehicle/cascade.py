"""Linear models and loops of the depth autopilots on the REMUS 100 linearisation.

The vehicle of :func:`auvlib.vehicle.remus_linear.linearise` with the servo lag in front
(:func:`vehicle_linear_model`), the rate damper and the design plants of the study's two H∞
loops (``pitch_plant``, ``outer_plant``), the whole cascade closed
(:func:`cascade_closed_loop`, :func:`cascade_check`, :func:`fin_loop_margins`), the paper's
depth-error loop on this vehicle (:func:`depth_error_loop_check`), and the PID tuning by
successive loop closure (:func:`~auvlib.vehicle.pid_design.pid_gains`,
:func:`~auvlib.vehicle.pid_design.pid_inner_poles`).

Examples
--------
>>> from auvlib.vehicle import cascade_check, study_design
>>> d = study_design(1.0)
>>> cascade_check(1.0, d.inner.K, d.outer.K, d.kq)["stable"]
True
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg as la

from ..control.frequency import frequency_response
from . import remus_linear
from .specification import (
    autopilot_data,
)


def vehicle_linear_model(speed: float, servo_tau: float = 0.1, factors=None, vehicle=None):
    """REMUS linearisation at ``speed`` with the servo lag in front (input: fin command).

    ``vehicle`` (a :class:`auvlib.vehicle.remus.Remus100`, e.g. a sample of the coefficient box) replaces
    Prestero's vehicle at ``speed``; its own speed and servo lag are then used and ``speed``,
    ``servo_tau`` and ``factors`` are ignored.

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    servo_tau : float
        Servo lag (s); 0 leaves it out (the input is then the fin angle).
    factors : dict, optional
        Uncertainty factors of :class:`~auvlib.vehicle.remus.Remus100`.
    vehicle : Remus100, optional
        Another vehicle, see above.

    Returns
    -------
    tuple of numpy.ndarray
        ``(A, B, C)``; C has the rows z, θ, q (states w, q, z, θ, then the lag's δ).

    Raises
    ------
    ParameterError
        For a bad speed or factors.

    Examples
    --------
    >>> from auvlib.vehicle import vehicle_linear_model
    >>> A, B, C = vehicle_linear_model(1.0)
    >>> A.shape, B.shape, C.shape  # w, q, z, θ and the servo's fin angle
    ((5, 5), (5, 1), (3, 5))
    """
    if vehicle is not None:
        servo_tau = vehicle.servo_tau
        lin = remus_linear.linearise(vehicle)
    else:
        lin = remus_linear.linearise(speed, factors=dict(factors) if factors else None)
    A, B, C = (np.asarray(M, float) for M in (lin.A, lin.B, lin.C))
    labels = list(lin.output_labels)
    C = C[[labels.index(k) for k in ("z", "theta", "q")]]
    n = A.shape[0]
    if not servo_tau:
        return A, B, C
    Aa = np.zeros((n + 1, n + 1))
    Aa[:n, :n], Aa[:n, n:], Aa[n, n] = A, B, -1.0 / servo_tau
    Ba = np.zeros((n + 1, 1))
    Ba[n, 0] = 1.0 / servo_tau
    return Aa, Ba, np.hstack([C, np.zeros((3, 1))])


def _trim_numerator(num, omega: float = 100.0, rtol: float = 0.01) -> np.ndarray:
    """Drop leading numerator terms that are below ``rtol`` of the rest up to ``omega`` rad/s.

    A realisation's transfer function carries rounding-level leading coefficients (and a
    reduced model tiny ones) that would lower the relative degree and make W3·G improper;
    a term that changes |G(jω)| by less than 1 % below 100 rad/s is not the plant's.
    """
    num = np.trim_zeros(np.asarray(num, float), "f")
    while num.size > 1:
        deg = num.size - 1
        lead = abs(num[0]) * omega**deg
        rest = sum(abs(c) * omega ** (deg - 1 - k) for k, c in enumerate(num[1:]))
        if lead >= rtol * rest:
            break
        num = num[1:]
    return num


def _tf_of(A, B, c, D=0.0):
    """Minimal SISO transfer function of (A, B, c, D), numerator cleaned by :func:`_trim_numerator`."""
    import control as ct

    sys = ct.minreal(ct.ss(A, B, np.atleast_2d(c), D), verbose=False)
    G = ct.tf(sys)
    return ct.tf(_trim_numerator(np.atleast_1d(G.num[0][0])), np.atleast_1d(G.den[0][0]))


def rate_damping_gain(speed: float) -> float:
    """Static pitch-rate gain kq (rad of fin per rad/s) of the study's inner loop: ``kq0 / U``.

    Parameters
    ----------
    speed : float
        Forward speed U (m/s).

    Returns
    -------
    float
        kq, with kq0 = ``study.rate_gain_kq0`` of ``data/autopilot.json``.
    """
    return float(autopilot_data()["study"]["rate_gain_kq0"]) / float(speed)


def damped_vehicle(speed: float, servo_tau: float = 0.1, factors=None, kq: float | None = None):
    """(A, B, C) of the vehicle with the rate damper δ_cmd = u + kq q closed (input u).

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    servo_tau : float
        Servo lag (s).
    factors : dict, optional
        Uncertainty factors of :class:`~auvlib.vehicle.remus.Remus100`.
    kq : float, optional
        Rate-damper gain; default :func:`rate_damping_gain`.

    Returns
    -------
    tuple of numpy.ndarray
        As :func:`vehicle_linear_model`.
    """
    A, B, C = vehicle_linear_model(speed, servo_tau, factors)
    k = rate_damping_gain(speed) if kq is None else kq
    return A + B @ (k * C[2:3]), B, C


def pitch_plant(speed: float, servo_tau: float = 0.1, kq: float | None = None):
    """u → θ of the rate-damped vehicle (servo lag included), the inner H∞ design plant.

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    servo_tau : float
        Servo lag (s).
    kq : float, optional
        Rate-damper gain; default :func:`rate_damping_gain`.

    Returns
    -------
    control.TransferFunction
        Minimal, rad per rad.
    """
    A, B, C = damped_vehicle(speed, servo_tau, kq=kq)
    return _tf_of(A, B, C[1])


def _close_inner(A, B, C, K):
    """θ_ref → (z, θ, q) with u = K (θ_ref − θ) closed around the (rate-damped) vehicle (A, B, C)."""
    Ak, Bk, Ck, Dk = (np.atleast_2d(np.asarray(M, float)) for M in (K.A, K.B, K.C, K.D))
    nk = Ak.shape[0]
    cth = C[1:2]
    Acl = np.block([[A - B @ Dk @ cth, B @ Ck], [-Bk @ cth, Ak]])
    Bcl = np.vstack([B @ Dk, Bk])
    Ccl = np.hstack([C, np.zeros((C.shape[0], nk))])
    return Acl, Bcl, Ccl


def _state_index(C, row: int) -> int:
    """Index of the state measured by output row ``row`` of C (outputs are single states)."""
    return int(np.argmax(np.abs(C[row])))


def outer_plant(speed: float, inner_K, servo_tau: float = 0.1, factors=None, reduce_to: int | None = 5, kq=None):
    """θ_ref → z with the inner loop (rate damper and pitch controller) closed (control.TransferFunction).

    The depth state is a pure integrator (ż = w cos θ − U sin θ does not feed back), so the
    map is (1/s)·H(s) with H = θ_ref → ż stable; H is reduced by balanced truncation to
    ``reduce_to`` states (None: not reduced), rescaled to the exact DC gain, before the
    integrator is put back.

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    inner_K : control.StateSpace
        Pitch controller (θ_ref − θ → u).
    servo_tau : float
        Servo lag (s).
    factors : dict, optional
        Uncertainty factors of :class:`~auvlib.vehicle.remus.Remus100`.
    reduce_to : int, optional
        States of the reduced H.
    kq : float, optional
        Rate-damper gain; default :func:`rate_damping_gain`.

    Returns
    -------
    control.TransferFunction
        θ_ref → z (m per rad).
    """
    import control as ct

    A, B, C = damped_vehicle(speed, servo_tau, factors, kq)
    Acl, Bcl, Ccl = _close_inner(A, B, C, inner_K)
    cz = Ccl[0]
    H = ct.minreal(ct.ss(Acl, Bcl, cz @ Acl, cz @ Bcl), verbose=False)
    if reduce_to is not None and H.nstates > reduce_to:
        dc = float(np.real(ct.dcgain(H)))
        H = ct.balred(H, reduce_to, method="truncate")  # keeps D = 0: θ_ref → ż has relative degree 2
        H = H * (dc / float(np.real(ct.dcgain(H))))  # and the exact velocity gain ż/θ_ref at DC
    G = ct.tf(H) * ct.tf([1.0], [1.0, 0.0])
    return ct.tf(_trim_numerator(np.atleast_1d(G.num[0][0])), np.atleast_1d(G.den[0][0]))


def inner_step_overshoot(speed, inner_K, kq, servo_tau=0.1, duration=None) -> float:
    """Overshoot (fraction of the step, >= 0) of θ_ref → θ of the closed pitch loop, linear, unit step.

    The rate-damped REMUS linearisation with the servo lag and the inner controller, simulated
    exactly (ZOH of the step) for ``duration`` s (default 60/U: the slow tail of the loop's
    integral action, which holds the peak at speed, is over by then).

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    inner_K : control.StateSpace
        Pitch controller.
    kq : float
        Rate-damper gain.
    servo_tau : float
        Servo lag (s).
    duration : float, optional
        Length of the step response (s).

    Returns
    -------
    float
        Overshoot, a fraction of the step.
    """
    A, B, C = damped_vehicle(speed, servo_tau, None, kq)
    Acl, Bcl, Ccl = _close_inner(A, B, C, inner_K)
    T = 60.0 / float(speed) if duration is None else float(duration)
    n, h = Acl.shape[0], 0.01
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n:] = Acl, Bcl
    E = la.expm(M * h)
    Ad, Bd = E[:n, :n], E[:n, n]
    x, peak = np.zeros(n), 0.0
    c = Ccl[1]
    for _ in range(int(round(T / h))):
        x = Ad @ x + Bd
        peak = max(peak, float(c @ x))
    return max(0.0, peak - 1.0)


def descent_gain(speed, inner_K, kq, servo_tau=0.1, factors=None) -> float:
    """ż/θ_ref at DC of the closed inner loop on the (unreduced) REMUS linearisation (m/s per rad).

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    inner_K : control.StateSpace
        Pitch controller.
    kq : float
        Rate-damper gain.
    servo_tau : float
        Servo lag (s).
    factors : dict, optional
        Uncertainty factors of :class:`~auvlib.vehicle.remus.Remus100`.

    Returns
    -------
    float
        Negative: nose down dives.
    """
    A, B, C = damped_vehicle(speed, servo_tau, factors, kq)
    Acl, Bcl, Ccl = _close_inner(A, B, C, inner_K)
    cz = Ccl[0]
    # ż = cz·Acl·x; at steady state for a unit θ_ref the non-z states solve Acl x = −Bcl (z does not feed back)
    keep = [k for k in range(Acl.shape[0]) if abs(cz[k]) == 0.0]
    Ak = Acl[np.ix_(keep, keep)]
    xs = np.linalg.solve(Ak, -Bcl[keep, 0])
    return float((cz @ Acl)[keep] @ xs + cz @ Bcl[:, 0])


def cascade_closed_loop(speed, inner_K, outer_K, kq, servo_tau=0.1, factors=None, vehicle=None):
    """State matrix and (r → z, θ, q, δ_cmd) of the whole study loop on the REMUS linearisation.

    δ_cmd = kq q + Ki (θ_ref − θ), θ_ref = Ko (r − z): no limits (the small-signal loop).

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    inner_K, outer_K : control.StateSpace
        Pitch controller (θ_ref − θ → u) and depth controller (r − z → θ_ref).
    kq : float
        Rate-damper gain (rad per rad/s).
    servo_tau : float
        Servo lag (s).
    factors : dict, optional
        Uncertainty factors of :class:`~auvlib.vehicle.remus.Remus100`.
    vehicle : Remus100, optional
        Another REMUS (a box sample), see :func:`vehicle_linear_model`.

    Returns
    -------
    tuple of numpy.ndarray
        ``(A, B, C, D)``, input r (m), outputs z (m), θ (rad), q (rad/s), δ_cmd (rad);
        states: vehicle, inner controller, outer controller.

    Raises
    ------
    ParameterError
        For a bad speed or factors.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.vehicle import cascade_closed_loop, study_design
    >>> d = study_design(1.0)
    >>> A, B, C, D = cascade_closed_loop(1.0, d.inner.K, d.outer.K, d.kq)
    >>> C.shape[0], bool(np.linalg.eigvals(A).real.max() < 0)
    (4, True)
    """
    return _cascade_matrices(vehicle_linear_model(speed, servo_tau, factors, vehicle), inner_K, outer_K, kq)


def _cascade_matrices(model, inner_K, outer_K, kq):
    """:func:`cascade_closed_loop` on a vehicle model ``(A, B, C)`` of :func:`vehicle_linear_model`."""
    A, B, C = model
    Ki, Ko = ([np.atleast_2d(np.asarray(M, float)) for M in (K.A, K.B, K.C, K.D)] for K in (inner_K, outer_K))
    Ai, Bi, Ci, Di = Ki
    Ao, Bo, Co, Do = Ko
    n, ni, no = A.shape[0], Ai.shape[0], Ao.shape[0]
    cz, cth, cq = C[0:1], C[1:2], C[2:3]
    # θ_ref = Co xo + Do (r − z);  e_θ = θ_ref − θ;  δ = kq q + Ci xi + Di e_θ
    # write every signal as  F x + g r  with x = [xv, xi, xo]
    N = n + ni + no
    Z = np.zeros
    th_ref_F = np.hstack([-Do @ cz, Z((1, ni)), Co])
    th_ref_g = Do
    eth_F = th_ref_F - np.hstack([cth, Z((1, ni + no))])
    eth_g = th_ref_g
    d_F = np.hstack([kq * cq, Ci, Z((1, no))]) + Di @ eth_F
    d_g = Di @ eth_g
    Acl = Z((N, N))
    Acl[:n] = np.hstack([A, Z((n, ni + no))]) + B @ d_F
    Acl[n : n + ni] = Bi @ eth_F + np.hstack([Z((ni, n)), Ai, Z((ni, no))])
    Acl[n + ni :] = np.hstack([-Bo @ cz, Z((no, ni)), Ao])
    Bcl = np.vstack([B @ d_g, Bi @ eth_g, Bo])
    Ccl = np.vstack([np.hstack([C, Z((3, ni + no))]), d_F])
    Dcl = np.vstack([Z((3, 1)), d_g])
    return Acl, Bcl, Ccl, Dcl


def fin_loop_margins(speed, inner_K, outer_K, kq, servo_tau=0.1, factors=None, omega=None, vehicle=None) -> dict:
    """Loop broken at the fin command: the phase margin and the peak of the input sensitivity.

    The loop gain L(jω) = −(controller from [z, θ, q] to δ_cmd)·(vehicle from δ_cmd to [z, θ, q]),
    evaluated on a frequency grid.

    Parameters
    ----------
    speed : float
        Forward speed (m/s).
    inner_K, outer_K : control.StateSpace
        Pitch and depth controllers.
    kq : float
        Rate-damper gain (rad per rad/s).
    servo_tau : float
        Servo lag (s).
    factors : dict, optional
        Uncertainty factors of :class:`~auvlib.vehicle.remus.Remus100`.
    omega : array_like, optional
        Frequency grid (rad/s); default 1500 points from 1e-3 to 10^2.5 rad/s.
    vehicle : Remus100, optional
        Another REMUS (a box sample), see :func:`vehicle_linear_model`.

    Returns
    -------
    dict
        ``input_sensitivity_peak`` (max of ``|1/(1 + L)|`` on the grid),
        ``peak_frequency`` (rad/s) and ``phase_margin`` (deg, smallest over the
        crossings of ``|L| = 1``; ``inf`` without a crossing).

    Raises
    ------
    ParameterError
        For a bad speed or factors.

    Examples
    --------
    >>> from auvlib.vehicle import fin_loop_margins, study_design
    >>> d = study_design(1.0)
    >>> m = fin_loop_margins(1.0, d.inner.K, d.outer.K, d.kq)
    >>> m["input_sensitivity_peak"], round(m["phase_margin"])
    (1.28, 48)
    """
    A, B, C = vehicle_linear_model(speed, servo_tau, factors, vehicle)
    omega = np.logspace(-3, 2.5, 1500) if omega is None else np.asarray(omega, float)
    Gv = frequency_response(A, B, C, np.zeros((3, 1)), omega)  # (w, 3, 1)
    Ki = frequency_response(inner_K.A, inner_K.B, inner_K.C, inner_K.D, omega)[:, 0, 0]
    Ko = frequency_response(outer_K.A, outer_K.B, outer_K.C, outer_K.D, omega)[:, 0, 0]
    # δ = kq q + Ki (Ko (0 − z) − θ)
    L = -(-Ki * Ko * Gv[:, 0, 0] - Ki * Gv[:, 1, 0] + kq * Gv[:, 2, 0])
    S = 1.0 / (1.0 + L)
    ph = np.unwrap(np.angle(L))
    mag = np.abs(L)
    pm = math.inf
    for k in np.nonzero(np.diff(np.sign(mag - 1.0)))[0]:
        p = math.degrees(math.pi - abs((ph[k] + math.pi) % (2 * math.pi) - math.pi))
        pm = min(pm, 180.0 - p if p > 180 else p)
    k = int(np.argmax(np.abs(S)))
    return {"input_sensitivity_peak": float(np.abs(S).max()), "peak_frequency": float(omega[k]), "phase_margin": pm}


def cascade_check(speed, inner_K, outer_K, kq, servo_tau=0.1, factors=None, vehicle=None) -> dict:
    """Closed-loop stability of the whole cascade on the REMUS linearisation (independent of the syntheses).

    Parameters
    ----------
    speed, inner_K, outer_K, kq, servo_tau, factors, vehicle
        As in :func:`cascade_closed_loop`.

    Returns
    -------
    dict
        ``stable`` (bool) and ``spectral_abscissa`` (1/s).

    Raises
    ------
    ParameterError
        For a bad speed or factors.

    Examples
    --------
    >>> from auvlib.vehicle import cascade_check, study_design
    >>> d = study_design(1.0)
    >>> res = cascade_check(1.0, d.inner.K, d.outer.K, d.kq)
    >>> res["stable"], bool(res["spectral_abscissa"] < 0)
    (True, True)
    """
    Acl = cascade_closed_loop(speed, inner_K, outer_K, kq, servo_tau, factors, vehicle)[0]
    ev = np.linalg.eigvals(Acl)
    return {"stable": bool(np.max(ev.real) < 0), "spectral_abscissa": float(np.max(ev.real))}


def depth_error_loop_check(K, speed: float, servo_tau: float = 0.1) -> dict:
    """A depth-error controller u = K (r − z) closed around the REMUS linearisation (with the servo lag).

    Parameters
    ----------
    K : control.StateSpace or control.TransferFunction
        Controller, e.g. :func:`~auvlib.vehicle.autopilot.paper_controller`.
    speed : float
        Forward speed (m/s).
    servo_tau : float
        Servo lag (s).

    Returns
    -------
    dict
        ``spectral_abscissa`` (1/s), ``stable`` (whether the small-signal loop is
        stable), and ``peak_fin_per_m_rad``, the largest fin command per metre of a
        reference step over the first 2 s (rad/m): the paper's controller asks for
        hundreds of radians, so on the real fin it runs saturated from the first
        millimetre.

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    >>> from auvlib.vehicle import depth_error_loop_check, paper_controller
    >>> res = depth_error_loop_check(paper_controller(), 1.0)
    >>> res["stable"], bool(res["peak_fin_per_m_rad"] > 100.0)
    (True, True)
    >>> depth_error_loop_check(paper_controller(), 2.5)[
    ...     "stable"
    ... ]  # fin lift and Munk moment ∝ U²
    False
    """
    import control as ct

    A, B, C = vehicle_linear_model(speed, servo_tau)
    G = ct.ss(A, B, C[0:1], 0)
    Ks = ct.ss(K)
    cl = ct.feedback(G * Ks, 1)
    ev = np.linalg.eigvals(cl.A)
    t = np.linspace(0.0, 2.0, 2001)
    u = np.squeeze(ct.step_response(ct.feedback(Ks, G), t).outputs)
    return {
        "spectral_abscissa": float(np.max(ev.real)),
        "stable": bool(np.max(ev.real) < 0),
        "peak_fin_per_m_rad": float(np.nanmax(np.abs(u))) if np.all(np.isfinite(u)) else math.inf,
    }
