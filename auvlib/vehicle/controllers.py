"""Run-time controllers of the autopilots: discretisation, anti-windup, reference filter, loops.

Everything an autopilot of :func:`auvlib.vehicle.autopilot.make_autopilot` runs, sample by
sample, in plain numpy: :func:`discretise` (Tustin or ZOH) and :class:`DiscreteController`
(with conditional-integration or observer anti-windup), the study's depth reference filter
:class:`ReferenceTrajectory`, and the three autopilots behind the common interface
:class:`Autopilot`: :class:`DepthErrorAutopilot` (the paper's loop, u = K (r − z)),
:class:`CascadeAutopilot` (the study's H∞ cascade) and :class:`PIDAutopilot` (the classical
cascade, gains :class:`PIDGains`).

Examples
--------
>>> from auvlib.vehicle import Autopilot, make_autopilot
>>> ap = make_autopilot("study", speed=1.0, dt=0.005)
>>> isinstance(ap, Autopilot), type(ap).__name__
(True, 'CascadeAutopilot')
>>> ap.reset(depth=20.0, pitch=0.0)
>>> delta = ap.step(30.0, 20.0, 0.0, 0.0)  # 10 m above the new depth: dive
>>> bool(0.0 < delta <= ap.fin_limit)
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la

from ..base.errors import ParameterError
from ..control.frequency import frequency_response

#: 15° in rad, the default fin limit.
_FIN_15 = math.radians(15.0)


def discretise(A, B, C, D, dt: float, method: str = "tustin"):
    """Discrete matrices (Ad, Bd, Cd, Dd) of a continuous controller at sample time ``dt``.

    ``"zoh"`` (exact for a piecewise-constant input) is :func:`scipy.signal.cont2discrete`'s:
    the exponential of [[A, B], [0, 0]] dt, ``Cd = C``, ``Dd = D``.

    ``"tustin"`` (bilinear, s = 2/dt (z−1)/(z+1)) is written out here, with a = dt/2 and
    M = (I − a A)⁻¹ formed once: ``Ad = M (I + a A)``, ``Bd = M B dt`` (scaled so that
    ``Cd = C M`` and ``Dd = D + a C M B`` give the exact bilinear map).  The library maps,
    ``scipy.signal.cont2discrete(method="bilinear")`` and ``control.sample_system(method=
    "tustin")`` (which calls it), give this same realisation in exact arithmetic but
    compute it by solves instead of the inverse, so their matrices differ from these by
    up to 9e-15 relative (the paper's controller; 2e-16–4e-16 for the study's).  The
    realisation and its rounding matter, not only the transfer function: the run-time
    controller's anti-windup (:class:`DiscreteController`) holds *states* on sign tests,
    and the stored nonlinear runs (``run_autopilot``, the book's tables) depend on them.
    Measured with the library map instead: the 10-m step of the study autopilot at
    2.5 m/s changed its overshoot by 3 % and its steady-state error by 15 % (relative), at
    1 m/s by 0.3 % and 1.5 %, far beyond round-off.  The transfer functions agree (tests).

    Parameters
    ----------
    A, B, C, D : array_like
        Continuous realisation.
    dt : float
        Sample time (s).
    method : str
        ``"tustin"`` or ``"zoh"``.

    Returns
    -------
    tuple of numpy.ndarray
        ``(Ad, Bd, Cd, Dd)`` with x[k+1] = Ad x[k] + Bd y[k], u[k] = Cd x[k] + Dd y[k]; a
        static controller is returned as it is.

    Raises
    ------
    ParameterError
        For an unknown ``method``.

    Examples
    --------
    The lag 1/(s + 1) at dt = 0.1 s: ZOH maps its pole to e^(−0.1).

    >>> import math
    >>> from auvlib.vehicle import discretise
    >>> Ad, Bd, Cd, Dd = discretise([[-1.0]], [[1.0]], [[1.0]], [[0.0]], 0.1, "zoh")
    >>> bool(abs(Ad[0, 0] - math.exp(-0.1)) < 1e-15)
    True
    >>> float(discretise([[-1.0]], [[1.0]], [[1.0]], [[0.0]], 0.1, "tustin")[0][0, 0])
    0.905
    >>> discretise([[-1.0]], [[1.0]], [[1.0]], [[0.0]], 0.1, "euler")
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: method: expected 'tustin' or 'zoh', got 'euler'
    """
    A, B, C, D = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C, D))
    n = A.shape[0]
    if n == 0:
        return A, B, C, D
    if method == "zoh":
        from scipy.signal import cont2discrete

        Ad, Bd, Cd, Dd, _ = cont2discrete((A, B, C, D), dt, method="zoh")
        return Ad, Bd, Cd, Dd
    if method == "tustin":
        a = dt / 2.0
        Minv = np.linalg.inv(np.eye(n) - a * A)
        Ad = Minv @ (np.eye(n) + a * A)
        Bd = Minv @ B * dt
        Cd = C @ Minv
        Dd = D + C @ Minv @ B * a
        return Ad, Bd, Cd, Dd
    raise ParameterError(f"method: expected 'tustin' or 'zoh', got {method!r}")


def required_sample_time(A, pole_factor: float = 0.2) -> float:
    """Largest sample time (s) at which a controller with state matrix A is run faithfully.

    Rule: ``dt ≤ pole_factor / |p|max`` with ``|p|max`` the fastest controller pole.  At
    ``|p| dt = 0.2`` Tustin's frequency warping of that pole is 0.3 % and ZOH's pole is
    e^{−0.2}, both close to the continuous behaviour; above ``|p| dt = 2`` a Tustin pole
    lands on the negative real axis (a sign-alternating mode the continuous controller does
    not have).

    Parameters
    ----------
    A : array_like
        State matrix of the continuous controller (n, n).
    pole_factor : float
        Largest ``|p| dt`` accepted.

    Returns
    -------
    float
        The sample time (s); ``inf`` for a static controller or one whose poles are all at 0.

    Examples
    --------
    >>> from auvlib.vehicle import paper_controller, required_sample_time
    >>> required_sample_time([[-10.0]])
    0.02
    >>> bool(required_sample_time(paper_controller().A) < 0.005)  # its pole near −900 rad/s
    True
    """
    A = np.atleast_2d(np.asarray(A, float))
    if A.size == 0:
        return math.inf
    fastest = float(np.max(np.abs(np.linalg.eigvals(A))))
    return math.inf if fastest == 0.0 else pole_factor / fastest


class DiscreteController:
    """A discretised LTI controller u = K y (one output), with optional anti-windup.

    Each sample: :meth:`output` gives u for the measurement y, the caller limits it, and
    :meth:`update` advances the state told the output that was actually applied.

    Parameters
    ----------
    A, B, C, D : array_like
        Continuous-time realisation (``B`` may have several columns: several measurements).
    dt : float
        Sample time (s).
    method : str
        ``"tustin"`` or ``"zoh"``.
    anti_windup : None, "conditional" or "observer"
        ``None``: the controller as it is.  ``"conditional"`` (the study's scheme): the
        realisation is split, by a block-diagonalising similarity transform, into its slow
        modes (``|p| < aw_speed``: the integrators and near-integrators of W1) and the rest;
        while the output is limited, the slow states are held whenever their update would
        push the output further into the limit (conditional integration, generalised to
        state space), and the fast part runs freely (it is stable and forgets in a few
        time constants).  ``"observer"``: x⁺ = Ad x + Bd y + L (u_applied − u) with the
        eigenvalues of Ad − L Cd at the controller's poles, the slow ones moved to about
        −aw_speed (Åström & Rundqwist's observer form, "the controller sees the saturated
        output"); kept for comparison: when the proportional part alone exceeds the limit
        it drives the slow states to the opposite sign, which then take ``1/|p|`` to unwind.
    aw_speed : float
        Threshold (rad/s) between slow and fast modes, see ``anti_windup``.
    zone_speed : float, optional
        Modes slower than this (rad/s; below ``aw_speed``) are the ones :meth:`update`'s
        ``hold_slow`` holds (the integral action an integrator zone keeps out of a large
        manoeuvre); default: all slow modes.

    Attributes
    ----------
    Ad, Bd, Cd, Dd : numpy.ndarray
        The discrete realisation run (slow modes first with ``"conditional"``).
    n, n_slow, n_zone : int
        Order, number of slow modes and of modes held by ``hold_slow``.
    L : numpy.ndarray or None
        Observer gain (``"observer"`` only).
    x : numpy.ndarray
        Current state.

    Raises
    ------
    ParameterError
        For an unknown ``anti_windup`` or ``method``.

    Examples
    --------
    An integrator with a proportional part, u = (2 + 1/s) y, under conditional
    integration: its state is held while the output is limited.

    >>> from auvlib.vehicle import DiscreteController
    >>> ctrl = DiscreteController([[0.0]], [[1.0]], [[1.0]], [[2.0]], 0.1, "tustin", anti_windup="conditional")
    >>> ctrl.n_slow
    1
    >>> u = ctrl.output(1.0)
    >>> ctrl.update(1.0)  # limited to 1: the integrator would push further, so it holds
    >>> ctrl.x.tolist()
    [0.0]
    >>> ctrl.update(ctrl.output(1.0))  # not limited: it integrates
    >>> ctrl.x.tolist()
    [0.1]
    """

    def __init__(self, A, B, C, D, dt: float, method: str = "tustin", anti_windup=None, aw_speed=0.3, zone_speed=None):
        if anti_windup is True:
            anti_windup = "conditional"
        if anti_windup not in (None, False, "conditional", "observer"):
            raise ParameterError(f"anti_windup: expected None, 'conditional' or 'observer', got {anti_windup!r}")
        self.A_c, self.B_c, self.C_c, self.D_c = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C, D))
        if self.A_c.size == 0:
            self.A_c = np.zeros((0, 0))
            self.B_c = np.zeros((0, self.D_c.shape[1]))
            self.C_c = np.zeros((1, 0))
        self.dt, self.method, self.anti_windup = float(dt), method, anti_windup or None
        self.n = self.A_c.shape[0]
        self.n_slow = 0
        if self.anti_windup == "conditional" and self.n:
            A2, B2, C2, self.n_slow = split_slow_modes(self.A_c, self.B_c, self.C_c, aw_speed)
        else:
            A2, B2, C2 = self.A_c, self.B_c, self.C_c
        k = self.n_slow
        self.n_zone = k
        if k and zone_speed is not None and zone_speed < aw_speed:
            # the slowest modes (the integral action) first within the slow block: an integrator
            # zone holds only those, the saturation test all slow modes
            As, Bs, Cs, self.n_zone = split_slow_modes(A2[:k, :k], B2[:k], C2[:, :k], zone_speed)
            A2 = la.block_diag(As, A2[k:, k:])
            B2 = np.vstack([Bs, B2[k:]])
            C2 = np.hstack([Cs, C2[:, k:]])
        if k:
            # discretise the two parts separately (block-diagonal: the same as discretising the whole)
            s = discretise(A2[:k, :k], B2[:k], C2[:, :k], np.zeros_like(self.D_c), dt, method)
            f = discretise(A2[k:, k:], B2[k:], C2[:, k:], self.D_c, dt, method)
            self.Ad = la.block_diag(s[0], f[0])
            self.Bd = np.vstack([s[1], f[1]])
            self.Cd = np.hstack([s[2], f[2]])
            self.Dd = s[3] + f[3]
            self.Cd_slow = s[2][0]
        else:
            self.Ad, self.Bd, self.Cd, self.Dd = discretise(A2, B2, C2, self.D_c, dt, method)
        self.L = (
            observer_gain(self.Ad, self.Cd, self.A_c, dt, aw_speed)
            if self.anti_windup == "observer" and self.n
            else None
        )
        self._u = 0.0
        self.reset()

    def reset(self, x0=None):
        """Set the state to zero (the trim: zero error gives zero output), or to ``x0``.

        Parameters
        ----------
        x0 : array_like, optional
            State in the run-time realisation (:attr:`x`).
        """
        n = self.n
        self._xy = np.zeros(n + self.Bd.shape[1])  # [x; y], so that each step is one product
        if x0 is not None:
            self._xy[:n] = np.asarray(x0, float)
        self._M = np.ascontiguousarray(np.hstack([self.Ad, self.Bd]))
        self._G = np.hstack([self.Cd, self.Dd])[0]
        self._buf = np.empty(n)

    @property
    def x(self) -> np.ndarray:
        """Controller state (numpy.ndarray, a copy, in the realisation used at run time)."""
        return self._xy[: self.n].copy()

    def output(self, y) -> float:
        """Controller output for a measurement, before any limit.

        Parameters
        ----------
        y : float or array_like
            Measurement(s), one per column of B.

        Returns
        -------
        float
            u = Cd x + Dd y.
        """
        n = self.n
        if isinstance(y, float):
            self._xy[n] = y
        else:
            self._xy[n:] = np.ravel(y)
        self._u = float(self._G @ self._xy)
        return self._u

    def update(self, u_applied: float, hold_slow: bool = False) -> None:
        """Advance the state one sample, told the output that was actually applied.

        Parameters
        ----------
        u_applied : float
            The output after the caller's limits (equal to the last :meth:`output` when
            nothing limited it).
        hold_slow : bool
            Conditional scheme: hold the slow modes this sample regardless (an integrator
            zone: the caller knows the error is outside the loop's linear range).
        """
        n = self.n
        if not n:
            return
        xy = self._xy
        x = self._buf
        np.dot(self._M, xy, out=x)
        k = self.n_slow
        excess = self._u - u_applied
        if hold_slow and self.n_zone:
            x[: self.n_zone] = xy[: self.n_zone]
        if excess != 0.0 and k and self.L is None:
            push = float(self.Cd_slow @ (x[:k] - xy[:k]))
            if push * excess > 0.0:  # the slow part would drive the output further into the limit
                x[:k] = xy[:k]
        if excess != 0.0 and self.L is not None:
            x -= self.L * excess
        xy[:n] = x


def split_slow_modes(A, B, C, speed: float):
    """Similarity transform of (A, B, C) to block-diagonal form: modes with ``|p| < speed`` first.

    Ordered real Schur form, then the Sylvester equation that removes the coupling block.

    Parameters
    ----------
    A, B, C : numpy.ndarray
        Realisation.
    speed : float
        Threshold (rad/s) on the modulus of a pole.

    Returns
    -------
    tuple
        ``(A', B', C', k)`` with ``A' = diag(A_slow (k×k), A_fast)``.
    """
    T, Z, k = la.schur(A, output="real", sort=lambda re, im: np.hypot(re, im) < speed)
    if k == 0:
        return A, B, C, 0
    if k == A.shape[0]:
        return T, Z.T @ B, C @ Z, k
    X = la.solve_sylvester(T[:k, :k], -T[k:, k:], -T[:k, k:])
    n = A.shape[0]
    W = np.eye(n)
    W[:k, k:] = X
    Winv = np.eye(n)
    Winv[:k, k:] = -X
    A2 = Winv @ T @ W
    A2[:k, k:] = 0.0
    A2[k:, :k] = 0.0
    return A2, Winv @ Z.T @ B, C @ Z @ W, k


def observer_gain(Ad, Cd, A_cont, dt: float, aw_speed: float = 0.5) -> np.ndarray:
    """Gain L of the observer-form anti-windup: eigenvalues of Ad − L Cd at chosen stable places.

    The targets are the controller's continuous poles with every pole slower than
    ``aw_speed`` rad/s (integrators and the near-integrators of W1) replaced by distinct real
    poles near −aw_speed, mapped to z = e^{p dt}.  Falls back to a discrete Kalman-type gain
    if the pole placement fails (a controller realisation that is not observable).

    Parameters
    ----------
    Ad, Cd : numpy.ndarray
        Discrete state and output matrices.
    A_cont : numpy.ndarray
        Continuous state matrix (its poles are the targets).
    dt : float
        Sample time (s).
    aw_speed : float
        Threshold (rad/s) of the slow poles that are moved.

    Returns
    -------
    numpy.ndarray
        L, shape (n,).
    """
    from scipy.signal import place_poles

    poles = np.linalg.eigvals(np.atleast_2d(A_cont))
    target = []
    k = 0
    for p in poles:
        if abs(p) < aw_speed:
            target.append(-aw_speed * (1.0 + 0.15 * k))
            k += 1
        else:
            target.append(p)
    zt = np.exp(np.array(target) * dt)
    # make the set closed under conjugation and distinct (place_poles needs that for one output)
    zt = np.array(sorted(zt, key=lambda v: (round(v.real, 12), v.imag)))
    try:
        res = place_poles(Ad.T, Cd.T, zt)
        L = res.gain_matrix.T[:, 0]
    except (ValueError, np.linalg.LinAlgError):
        P = la.solve_discrete_are(Ad.T, Cd.T, np.eye(Ad.shape[0]), np.eye(1))
        L = (Ad @ P @ Cd.T @ np.linalg.inv(Cd @ P @ Cd.T + np.eye(1)))[:, 0]
    return np.real(L)


def _clip(x: float, lim: float) -> float:
    return lim if x > lim else (-lim if x < -lim else x)


class ReferenceTrajectory:
    """Depth reference filter of the study autopilot: first order near the target, no lag far from it.

    Each sample, r_f is first brought to within ``offset`` of the reference r (so a large
    step is not slowed down: the pitch limit already shapes it and the anti-windup keeps the
    integral action out of it), then moved by the exact ZOH step of 1/(τ s + 1).  Within
    ``offset`` of the target this is the plain first-order prefilter, whose lag cancels
    the overshoot the integral action of a type-2 depth loop (plant and controller each with
    an integrator) otherwise gives on a small step (∫e dt = 0 for the unfiltered loop).
    Calling it with the reference r returns (r_f, ṙ_f).

    Parameters
    ----------
    tau : float
        Time constant (s) of the first-order filter; 0 or less: no filter (r_f = r).
    offset : float
        Largest distance (m) between r_f and r.
    dt : float
        Sample time (s).

    Examples
    --------
    >>> from auvlib.vehicle import ReferenceTrajectory
    >>> traj = ReferenceTrajectory(6.0, 2.0, 0.005)
    >>> traj.reset(20.0)
    >>> rf, rate = traj(30.0)  # a 10 m step: at once to 2 m from the target, then the lag
    >>> rf
    28.0
    """

    def __init__(self, tau: float, offset: float, dt: float):
        self.tau, self.offset, self.dt = float(tau), float(offset), float(dt)
        self.a = 1.0 if self.tau <= 0 else -math.expm1(-dt / self.tau)
        self.r = 0.0

    def reset(self, r0: float):
        """Start the filter at ``r0`` (m), e.g. the depth at the start of a run."""
        self.r = float(r0)

    def __call__(self, r: float) -> tuple[float, float]:
        """One sample of the filter.

        Parameters
        ----------
        r : float
            Reference (m).

        Returns
        -------
        (float, float)
            Filtered reference r_f (m) and its rate over the sample (m/s).
        """
        if self.tau <= 0:
            self.r = float(r)
            return self.r, 0.0
        r0 = self.r
        self.r = r - _clip(r - self.r, self.offset)
        self.r += self.a * (r - self.r)
        return self.r, (self.r - r0) / self.dt


class Autopilot:
    """Interface of every autopilot (see :mod:`auvlib.vehicle.autopilot`).

    :func:`~auvlib.vehicle.depth_run.simulate_depth_change` calls :meth:`reset` once and
    :meth:`step` every ``dt``.  Signs: depth positive down, pitch positive nose up, a
    positive fin pitches the nose down.

    Attributes
    ----------
    kind : str
        Name of the autopilot for tables (``"paper"``, ``"study"``, ``"pid"`` …).
    dt : float
        Call interval = sample time (s).
    fin_limit : float
        The autopilot's own clip of the fin command (rad).

    Examples
    --------
    >>> from auvlib.vehicle import Autopilot, make_autopilot
    >>> ap = make_autopilot("paper")
    >>> isinstance(ap, Autopilot), ap.describe()["kind"]
    (True, 'paper')
    """

    kind = "autopilot"
    dt: float
    fin_limit: float

    def reset(self, depth: float = 20.0, pitch: float = 0.0) -> None:  # pragma: no cover - interface
        """Start a run trimmed at ``depth`` (m) and ``pitch`` (rad): controller states to the trim.

        Parameters
        ----------
        depth, pitch : float
            The first measurements of the run.
        """
        raise NotImplementedError

    def step(self, depth_ref: float, depth: float, pitch: float, pitch_rate: float) -> float:  # pragma: no cover
        """One sample: the stern-plane command for the measurements.

        Parameters
        ----------
        depth_ref : float
            Depth reference (m).
        depth, pitch, pitch_rate : float
            Measured depth (m), pitch (rad) and pitch rate (rad/s).

        Returns
        -------
        float
            Fin command (rad), within the autopilot's own limits.
        """
        raise NotImplementedError

    def describe(self) -> dict:
        """Facts about the autopilot for tables (kind, sample time, method...).

        Returns
        -------
        dict
            At least ``kind``, ``dt_s`` (s) and ``fin_limit_deg`` (deg).
        """
        return {"kind": self.kind, "dt_s": self.dt, "fin_limit_deg": math.degrees(self.fin_limit)}


class DepthErrorAutopilot(Autopilot):
    """A single-input controller u = K (r − z) of the depth error, with a fin clip (the paper's loop).

    Parameters
    ----------
    K : control.StateSpace or (A, B, C, D)
        Continuous controller, the study's convention u = K e, e = r − z.
    dt, method : float, str
        Sample time and discretisation (see :func:`discretise`).
    fin_limit : float
        Clip of the command (rad).
    anti_windup : None, "conditional" or "observer"
        See :class:`DiscreteController`; ``None`` (the paper's controller "as it is").
    kind : str, optional
        Name for tables (default ``"depth-error"``).

    Raises
    ------
    ParameterError
        For an unknown ``method`` or ``anti_windup``.

    Examples
    --------
    The paper's controller asks for hundreds of radians per metre: one metre of error
    saturates the fin at once.

    >>> from auvlib.vehicle import DepthErrorAutopilot, paper_controller
    >>> ap = DepthErrorAutopilot(paper_controller(), dt=0.005, method="tustin")
    >>> ap.reset()
    >>> ap.step(21.0, 20.0, 0.0, 0.0) == ap.fin_limit
    True
    """

    kind = "depth-error"

    def __init__(self, K, dt=0.005, method="zoh", fin_limit=_FIN_15, anti_windup=None, kind=None):
        A, B, C, D = (K.A, K.B, K.C, K.D) if hasattr(K, "A") else K
        self.ctrl = DiscreteController(A, B, C, D, dt, method, anti_windup=anti_windup)
        self.dt, self.method, self.fin_limit = float(dt), method, float(fin_limit)
        if kind:
            self.kind = kind

    def reset(self, depth=20.0, pitch=0.0):
        """Zero the controller state (see :meth:`Autopilot.reset`)."""
        self.ctrl.reset()

    def step(self, depth_ref, depth, pitch, pitch_rate):
        """Fin command K (r − z), clipped at the fin limit (rad); see :meth:`Autopilot.step`."""
        u = self.ctrl.output(depth_ref - depth)
        us = _clip(u, self.fin_limit)
        self.ctrl.update(us)
        return us

    def describe(self):
        """:meth:`Autopilot.describe` with ``method``, ``controller_order`` and ``anti_windup``."""
        d = super().describe()
        d.update(method=self.method, controller_order=self.ctrl.n, anti_windup=self.ctrl.anti_windup or "none")
        return d


class CascadeAutopilot(Autopilot):
    """Depth controller → pitch reference (clipped) → pitch controller + rate damper → fin (clipped).

    Both controllers are :class:`DiscreteController` objects with anti-windup; the outer
    one is told the clipped pitch reference (minus any feedforward), the inner one the fin
    command after the autopilot's own fin clip and rate limit minus the rate damper's share
    (so its states match what the servo can do).  The reference goes through ``trajectory``
    (:class:`ReferenceTrajectory`); the depth loop's slow modes are held while the filtered
    error exceeds ``integral_zone`` (m).  Built from a
    :class:`~auvlib.vehicle.hinf_autopilot.StudyDesign` by
    :func:`~auvlib.vehicle.autopilot.make_autopilot` (``"study"``, ``"robust"``).

    Parameters
    ----------
    outer, inner : DiscreteController
        Depth controller (r_f − z → θ_ref) and pitch controller (θ_ref − θ → u).
    pitch_limit, fin_limit : float
        Clips of θ_ref and of the fin command (rad).
    fin_rate : float, optional
        Rate limit of the fin command (rad/s); ``None`` for none.
    trajectory : ReferenceTrajectory, optional
        Depth reference filter; ``None``: the raw reference.
    descent_gain : float, optional
        ż/θ_ref at DC (m/s per rad) for the pitch feedforward θ_ff = ṙ_f/descent_gain;
        ``None``: no feedforward.
    dt : float
        Sample time (s).
    kq : float
        Rate-damper gain (rad of fin per rad/s of pitch rate).
    info : dict, optional
        Facts added to :meth:`describe`.
    pitch_rate_limit : float, optional
        Rate limit of θ_ref (rad/s).
    integral_zone : float, optional
        Depth error (m) beyond which the depth loop's integral action is held while the
        vehicle closes on the target.
    speed : float
        Forward speed (m/s) of the kinematic closing rate.
    zone_closing_speed : float
        Closing rate (m/s) above which the zone holds.
    zone_rate_window : float, optional
        Window (s) of the measured closing rate that a long hold must also show.
    zone_rate_fraction : float
        Share of ``zone_closing_speed`` that the measured rate must exceed.

    Examples
    --------
    >>> from auvlib.vehicle import make_autopilot
    >>> ap = make_autopilot("study")
    >>> ap.kind, type(ap.inner).__name__
    ('study', 'DiscreteController')
    >>> ap.reset(depth=20.0, pitch=0.0)
    >>> bool(abs(ap.step(30.0, 20.0, 0.0, 0.0)) <= ap.fin_limit)
    True
    """

    kind = "study"

    def __init__(
        self,
        outer,
        inner,
        pitch_limit,
        fin_limit,
        fin_rate=None,
        trajectory=None,
        descent_gain=None,
        dt=0.005,
        kq=0.0,
        info=None,
        pitch_rate_limit=None,
        integral_zone=None,
        speed=1.0,
        zone_closing_speed=0.0,
        zone_rate_window=None,
        zone_rate_fraction=1.0,
    ):
        self.outer, self.inner, self.kq = outer, inner, float(kq)
        self.speed, self.zone_closing_speed = float(speed), float(zone_closing_speed)
        # measured closing: the depth change over the last zone_rate_window s (None: pitch only)
        self.zone_rate_samples = None if zone_rate_window is None else max(1, round(float(zone_rate_window) / dt))
        self.zone_rate_time = None if zone_rate_window is None else self.zone_rate_samples * float(dt)
        self.zone_rate_speed = float(zone_rate_fraction) * self.zone_closing_speed
        self.integral_zone = None if integral_zone is None else float(integral_zone)
        self.pitch_rate_limit = None if pitch_rate_limit is None else float(pitch_rate_limit)
        self._th_ref = 0.0
        self.pitch_limit, self.fin_limit = float(pitch_limit), float(fin_limit)
        self.fin_rate = None if fin_rate is None else float(fin_rate)
        self.dt = float(dt)
        self.trajectory = trajectory
        # pitch feedforward θ_ff = v_f / (ż/θ_ref at DC); None: no feedforward
        self.ff = 0.0 if not descent_gain else 1.0 / float(descent_gain)
        self.info = dict(info or {})
        self._u = 0.0

    def reset(self, depth=20.0, pitch=0.0):
        """Zero both controllers and start the reference filter at ``depth`` (see :meth:`Autopilot.reset`)."""
        self.outer.reset()
        self.inner.reset()
        if self.trajectory is not None:
            self.trajectory.reset(depth)
        self._u = 0.0
        self._th_ref = 0.0
        if self.zone_rate_samples is not None:
            self._depths = [float(depth)] * self.zone_rate_samples  # the last window of measured depths
            self._k_depth = 0
        self._depth_rate = 0.0
        self._held_for = 0  # samples the zone has held the integral action without a break

    def step(self, depth_ref, depth, pitch, pitch_rate):
        """Fin command of the cascade (rad), clipped and rate limited; see :meth:`Autopilot.step`."""
        if self.zone_rate_samples is not None:
            old = self._depths[self._k_depth]
            self._depths[self._k_depth] = depth
            self._k_depth = self._k_depth + 1 if self._k_depth + 1 < self.zone_rate_samples else 0
            self._depth_rate = (depth - old) / self.zone_rate_time
        if self.trajectory is not None:
            r, v = self.trajectory(depth_ref)
        else:
            r, v = depth_ref, 0.0
        th_ff = self.ff * v
        th_fb = self.outer.output(r - depth)
        th_ref = _clip(th_ff + th_fb, self.pitch_limit)
        if self.pitch_rate_limit is not None:
            dth = self.pitch_rate_limit * self.dt
            th_ref = min(max(th_ref, self._th_ref - dth), self._th_ref + dth)
        self._th_ref = th_ref
        self.outer.update(th_ref - th_ff, self._in_manoeuvre(r - depth, pitch))
        damp = self.kq * pitch_rate
        u = self.inner.output(th_ref - pitch) + damp
        us = _clip(u, self.fin_limit)
        if self.fin_rate is not None:
            du = self.fin_rate * self.dt
            us = min(max(us, self._u - du), self._u + du)
        self.inner.update(us - damp)
        self._u = us
        return us

    def _in_manoeuvre(self, e: float, pitch: float) -> bool:
        """Integrator zone: hold the depth loop's integral action while ``|e|`` exceeds the zone *and* the
        vehicle is closing on the target (kinematic depth rate −U sin θ towards it above ``zone_speed``).

        A standing error outside the zone (a disturbance the proportional part cannot remove) is
        therefore still integrated away: only the manoeuvre itself is kept out of the integrator.
        With ``zone_rate_window``, a hold that has lasted longer than that window goes on only
        while the measured depth closes too (its change over the window faster than
        ``zone_rate_fraction`` × ``zone_speed``): a vehicle trimmed nose down against a moment
        shows a kinematic rate −U sin θ that its heave velocity cancels, and would otherwise hold
        the integral action, and its depth error, for ever.  The first window of a hold is the
        kinematic test's alone (the depth answers the fin first the wrong way, and late).
        """
        if self.integral_zone is None or abs(e) <= self.integral_zone:
            self._held_for = 0
            return False
        closing = -math.copysign(1.0, e) * self.speed * math.sin(pitch)
        if closing <= self.zone_closing_speed:
            self._held_for = 0
            return False
        self._held_for += 1
        if self.zone_rate_samples is None or self._held_for <= self.zone_rate_samples:
            return True
        return math.copysign(1.0, e) * self._depth_rate > self.zone_rate_speed

    def describe(self):
        """:meth:`Autopilot.describe` with the method, pitch limit, controller orders, filter and ``info``."""
        d = super().describe()
        d.update(
            method=self.inner.method,
            pitch_limit_deg=math.degrees(self.pitch_limit),
            inner_order=self.inner.n,
            outer_order=self.outer.n,
            trajectory_tau_s=None if self.trajectory is None else self.trajectory.tau,
            trajectory_offset_m=None if self.trajectory is None else self.trajectory.offset,
            **self.info,
        )
        return d


@dataclass
class PIDGains:
    """Gains of the cascade PID autopilot at one speed (see :func:`~auvlib.vehicle.cascade.pid_gains`).

    Inner: δ = kp (θ − θ_ref) + kd q + ki ∫(θ − θ_ref); outer: θ_ref = −sat(kz e + kzi ∫e).

    Parameters
    ----------
    speed : float
        Speed (m/s) the gains are scheduled for.
    kp, ki, kd : float
        Pitch-loop gains (rad of fin per rad, per rad s, per rad/s).
    kz, kzi : float
        Depth-loop gains (rad of pitch per m, per m s).
    pitch_limit : float
        Clip of θ_ref (rad).
    tracking_time : float
        Back-calculation time constant T_t of the pitch integrator (s).
    notes : dict
        How the gains were found (tuning speed, schedule, first guess, pole miss).

    Examples
    --------
    >>> from auvlib.vehicle import pid_gains
    >>> g = pid_gains(1.0)
    >>> g.speed, g.kz
    (1.0, 0.3)
    """

    speed: float
    kp: float
    ki: float
    kd: float
    kz: float
    kzi: float
    pitch_limit: float
    tracking_time: float
    notes: dict = field(default_factory=dict)


class PIDAutopilot(Autopilot):
    """The classical cascade depth autopilot (PID pitch loop under a PI depth loop).

    Integrators by the trapezoidal rule.  Anti-windup: back-calculation on the pitch
    integrator (corrected by (applied − unclipped fin)/(ki · T_t) per second, so it tracks
    the fin actually available); conditional integration (clamping) on the depth
    integrator, which is held while the pitch reference is at its limit and the error
    pushes it further: during a long dive the proportional term alone is far beyond the
    pitch limit, and back-calculation would then drive that integrator to the opposite
    sign and leave a slow tail once the limit is left.

    Parameters
    ----------
    gains : PIDGains
        From :func:`~auvlib.vehicle.cascade.pid_gains`.
    dt : float
        Sample time (s).
    fin_limit : float
        Clip of the fin command (rad).
    fin_rate : float, optional
        Rate limit of the fin command (rad/s); ``None`` for none.

    Examples
    --------
    >>> from auvlib.vehicle import PIDAutopilot, pid_gains
    >>> ap = PIDAutopilot(pid_gains(1.0))
    >>> ap.reset(20.0)
    >>> ap.step(30.0, 20.0, 0.0, 0.0) == ap.fin_limit  # 10 m to go, no rate limit: hard over
    True
    """

    kind = "pid"

    def __init__(self, gains: PIDGains, dt=0.005, fin_limit=_FIN_15, fin_rate=None):
        self.g, self.dt, self.fin_limit = gains, float(dt), float(fin_limit)
        self.fin_rate = None if fin_rate is None else float(fin_rate)
        self.reset()

    def reset(self, depth=20.0, pitch=0.0):
        """Zero both integrators (see :meth:`Autopilot.reset`)."""
        self.iz = 0.0  # ∫ e dt (m s)
        self.ith = 0.0  # ∫ (θ − θ_ref) dt (rad s)
        self._ez = self._eth = None
        self._u = 0.0

    def step(self, depth_ref, depth, pitch, pitch_rate):
        """Fin command of the PID cascade (rad), clipped and rate limited; see :meth:`Autopilot.step`."""
        g, dt = self.g, self.dt
        e = depth_ref - depth
        v = g.kz * e + g.kzi * self.iz
        vs = _clip(v, g.pitch_limit)
        th_ref = -vs
        eth = pitch - th_ref
        u = g.kp * eth + g.kd * pitch_rate + g.ki * self.ith
        us = _clip(u, self.fin_limit)
        if self.fin_rate is not None:
            du = self.fin_rate * dt
            us = min(max(us, self._u - du), self._u + du)
        # trapezoidal integrators with back-calculation
        ez0 = e if self._ez is None else self._ez
        et0 = eth if self._eth is None else self._eth
        if g.kzi and not (vs != v and (v - vs) * e > 0):  # conditional integration (clamping)
            self.iz += 0.5 * dt * (e + ez0)
        if g.ki:
            self.ith += 0.5 * dt * (eth + et0) + dt * (us - u) / (g.ki * g.tracking_time)
        self._ez, self._eth, self._u = e, eth, us
        return us

    def describe(self):
        """:meth:`Autopilot.describe` with the gains and the pitch limit."""
        d = super().describe()
        g = self.g
        d.update(method="trapezoidal integrators", kp=g.kp, ki=g.ki, kd=g.kd, kz=g.kz, kzi=g.kzi)
        d["pitch_limit_deg"] = math.degrees(g.pitch_limit)
        return d


def discretisation_error(A, B, C, D, dt: float, method: str, omega) -> np.ndarray:
    """Relative error ``|Kd(e^{jω dt}) − K(jω)| / |K(jω)|`` of a discretised controller.

    Parameters
    ----------
    A, B, C, D : array_like
        Continuous realisation.
    dt : float
        Sample time (s).
    method : str
        ``"tustin"`` or ``"zoh"`` (see :func:`discretise`).
    omega : array_like
        Frequencies (rad/s).

    Returns
    -------
    numpy.ndarray
        One relative error per frequency.

    Raises
    ------
    ParameterError
        For an unknown ``method``.

    Examples
    --------
    The paper's controller at 200 Hz: Tustin keeps its low-frequency response, ZOH does not.

    >>> from auvlib.vehicle import discretisation_error, paper_controller
    >>> K = paper_controller()
    >>> w = [0.01, 0.1, 1.0]
    >>> bool(discretisation_error(K.A, K.B, K.C, K.D, 0.005, "tustin", w).max() < 1e-4)
    True
    >>> bool(discretisation_error(K.A, K.B, K.C, K.D, 0.005, "zoh", w).min() > 0.5)
    True
    """
    A, B, C, D = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C, D))
    omega = np.atleast_1d(np.asarray(omega, float))
    B, D = B[:, :1], D[:, :1]
    Kc = frequency_response(A, B, C, D, omega, method="dense")[:, 0, 0]
    Kd = frequency_response(*discretise(A, B, C, D, dt, method), omega, dt=dt, method="dense")[:, 0, 0]
    return np.abs(Kd - Kc) / np.abs(Kc)
