"""Discretised controllers.

Tustin and ZOH maps, the sample time a controller needs, the run-time
:class:`DiscreteController` with its anti-windup, and the discretisation error.
"""

from __future__ import annotations

import math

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
    >>> ctrl = DiscreteController(
    ...     [[0.0]], [[1.0]], [[1.0]], [[2.0]], 0.1, "tustin", anti_windup="conditional"
    ... )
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
