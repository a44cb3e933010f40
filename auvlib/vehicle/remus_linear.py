"""Small-signal and steady-state properties of the nonlinear REMUS 100 (:mod:`auvlib.vehicle.remus`).

The analytic linearisation about level trim (:func:`linearise`, :func:`depth_tf`) and its
check against the nonlinear simulation (:func:`small_signal_check`); the steady states a
held fin or a constant pitch moment lead to (:func:`steady_pitch`, :func:`depth_hold_trim`);
and the sign of the steady depth rate per fin, whose change is control reversal
(:func:`depth_rate_per_fin`, :func:`control_reversed`).

Examples
--------
>>> import numpy as np
>>> from auvlib.vehicle import linearise
>>> sys = linearise(1.0)
>>> bool(np.linalg.eigvals(sys.A).real.max() > 0)  # the Munk moment: unstable in pitch
True
"""

from __future__ import annotations

import math

import numpy as np

from ..base.errors import ParameterError
from ..base.validate import _finite_float
from .depth_run import (
    simulate_depth_change,
)
from .remus import (
    Remus100,
)

__all__ = [
    "control_reversed",
    "depth_hold_trim",
    "depth_rate_per_fin",
    "depth_tf",
    "linearise",
    "small_signal_check",
    "steady_pitch",
]


def linearise(speed=1.0, fin_limit_deg=15.0, params=None, factors=None, actuator=False):
    """Small-signal model of the REMUS 100 about level trim (w = q = θ = 0, δs = 0), analytic.

    The Jacobian of the equations of motion at trim: the quadratic drags
    w|w|, q|q|, the m z_G terms and the net buoyancy have zero slope there, so
    ``M [ẇ, q̇]ᵀ = [Z_uw U, (Z_uq + m) U; M_uw U, M_uq U] [w, q]ᵀ + [0; −z_G W] θ
    + [Z_uuδs; M_uuδs] U² δs`` with the mass matrix M of
    :class:`~auvlib.vehicle.remus.Remus100`, and ``ż = w − U θ``, ``θ̇ = q`` (the
    counterpart of the paper's eq. 6–7 for this vehicle).

    Parameters
    ----------
    speed : float or Remus100
        Forward speed (m/s) or a vehicle.
    fin_limit_deg, params, factors
        As in :class:`~auvlib.vehicle.remus.Remus100` (the fin limit does not enter the
        linear model).
    actuator : bool
        If true, append the servo lag as a fifth state ``delta`` with input
        ``delta_cmd`` (no rate limit).  Default false: the input is the fin angle.

    Returns
    -------
    control.StateSpace
        States ``[w, q, z, theta]`` (``+ [delta]``), input ``delta_s`` (or
        ``delta_cmd``), outputs ``[z, theta, q, w]``.

    Notes
    -----
    Small signal means small: the cross-flow pitch damping M_qq q|q| (M_qq =
    −188 kg m²) exceeds the linear damping M_uq U q once ``|q| > |M_uq| U/|M_qq|``
    (0.011 rad/s at 1 m/s).  Against the nonlinear simulation of a 0.01° fin step
    at 1 m/s the depth and pitch agree to 2 % of their peak over 5 s, and the
    mismatch shrinks in proportion to the step (``tests/test_remus.py``).  The
    model is open-loop unstable (the Munk moment, see the module notes), so an
    open-loop comparison only holds for a few seconds.

    Raises
    ------
    ParameterError
        Bad speed or vehicle arguments; a vehicle with net buoyancy (level flight
        at zero fin is then no trim).

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.vehicle import linearise
    >>> sys = linearise(1.0)
    >>> sys.nstates, sys.output_labels
    (4, ['z', 'theta', 'q', 'w'])
    >>> bool(np.linalg.eigvals(sys.A).real.max() > 0)  # statically unstable in pitch
    True
    >>> linearise(1.0, actuator=True).input_labels
    ['delta_cmd']
    """
    import control as ct

    veh = speed if isinstance(speed, Remus100) else Remus100(speed, fin_limit_deg, params=params, factors=factors)
    if veh.net_buoyancy != 0:
        raise ParameterError("net_buoyancy: level flight at zero fin is a trim only for B = W")
    i11, i12, i21, i22, zw, zq, _zww, _zqq, _mzg, zd, _wmb, mw, mq, _mww, _mqq, bg, md, U = veh._c
    Minv = np.array([[i11, i12], [i21, i22]])
    A = np.zeros((4, 4))
    A[:2] = Minv @ np.array([[zw, zq, 0.0, 0.0], [mw, mq, 0.0, -bg]])
    A[2] = [1.0, 0.0, 0.0, -U]
    A[3] = [0.0, 1.0, 0.0, 0.0]
    B = np.zeros((4, 1))
    B[:2, 0] = Minv @ np.array([zd, md])
    C = np.zeros((4, 4))
    C[0, 2] = C[1, 3] = C[2, 1] = C[3, 0] = 1.0
    states, inp = ["w", "q", "z", "theta"], "delta_s"
    if actuator:
        if veh.servo_tau == 0:
            raise ParameterError("servo_tau: actuator=True needs a servo lag > 0")
        a = 1.0 / veh.servo_tau
        A = np.block([[A, B], [np.zeros((1, 4)), np.array([[-a]])]])
        B = np.vstack([np.zeros((4, 1)), [[a]]])
        C = np.hstack([C, np.zeros((4, 1))])
        states, inp = [*states, "delta"], "delta_cmd"
    return ct.ss(A, B, C, np.zeros((4, 1)), states=states, inputs=[inp], outputs=["z", "theta", "q", "w"])


def depth_rate_per_fin(vehicle) -> float:
    """Steady depth rate per fin angle ż/δs (m/s per rad) of the linearised vehicle, pitch free.

    With the fin held at a small δs the heave velocity w and pitch θ settle where heave
    force and pitch moment balance (q = 0): ``[Z_uw U, 0; M_uw U, −z_G W] [w; θ] =
    −[Z_uuδs; M_uuδs] U² δs`` (the mass matrix drops out at steady state), and ż = w − U θ.
    Positive for Prestero's vehicle: a positive stern plane pitches the nose down and dives.
    Where the hydrostatic restoring moment z_G W outweighs what the fin's moment can hold against
    it, the fin's own lift wins and the sign turns: *control reversal*, the classic stern-plane
    limit of slow submarines.  No depth controller with integral action stabilises both a
    vehicle with a positive and one with a negative ż/δs (the closed-loop characteristic
    polynomial's constant term is the product of the controller's and the plant's DC numerators,
    and changes sign with the plant's), see :func:`control_reversed`.

    Parameters
    ----------
    vehicle : Remus100 or float
        A vehicle, or a speed (Prestero's vehicle at that speed).

    Returns
    -------
    float
        ż/δs in m/s per rad.

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    >>> from auvlib.vehicle import depth_rate_per_fin
    >>> round(depth_rate_per_fin(1.0), 2)
    2.09
    """
    veh = _as_vehicle(vehicle)
    _i11, _i12, _i21, _i22, zw, zq, _zww, _zqq, _mzg, zd, _wmb, mw, _mq, _mww, _mqq, bg, md, U = veh._c
    # steady state with q = 0:  zw w + zd δ = 0,  mw w − bg θ + md δ = 0
    w = -zd / zw
    theta = (mw * w + md) / bg
    return float(w - U * theta)


def control_reversed(vehicle) -> bool:
    """Whether a positive stern plane makes the vehicle rise in steady state (:func:`depth_rate_per_fin` < 0).

    Parameters
    ----------
    vehicle : Remus100 or float
        A vehicle, or a speed (Prestero's vehicle at that speed).

    Returns
    -------
    bool

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    Slow, with a stiff hydrostatic moment (z_G = 3 cm) and half the fin moment, the fin
    no longer dives the vehicle:

    >>> from auvlib.vehicle import Remus100, control_reversed
    >>> control_reversed(1.0)
    False
    >>> control_reversed(Remus100(0.5, params={"zG": 0.03}, factors={"Mdelta": 0.5}))
    True
    """
    return depth_rate_per_fin(vehicle) < 0.0


def depth_hold_trim(vehicle, moment: float) -> tuple[float, float]:
    """Pitch and fin (rad) that hold the vehicle at constant depth under a constant pitch moment.

    The nonlinear steady state with q = 0 and ż = 0: ż = w cos θ − U sin θ = 0 gives
    w = U tan θ; the heave balance Z = 0 then fixes the fin, δs = −(Z_uw U w + Z_ww w|w|)/(Z_uuδs U²),
    and the pitch balance M = 0 leaves one equation in θ,
    ``M_uw U w + M_ww w|w| − z_G W sin θ + M_uuδs U² δs + moment = 0``, solved on (−80°, 80°)
    (the root nearest level flight).  A depth controller with integral action can only
    remove the depth error of that moment if ``|δs|`` is within the fin limit: this is the
    disturbance's counterpart of :func:`~auvlib.vehicle.depth_run.hard_over_bound`, a property
    of the vehicle that no controller changes.  The vehicle must be neutrally buoyant.

    Parameters
    ----------
    vehicle : Remus100 or float
        A vehicle, or a speed (Prestero's vehicle at that speed).
    moment : float
        Constant pitch-moment disturbance (N m), positive nose down as the fin's.

    Returns
    -------
    (float, float)
        ``(theta, delta)`` in rad; ``(nan, nan)`` when no steady pitch within ±80° balances
        the moment.

    Raises
    ------
    ParameterError
        For a bad speed or moment, or a vehicle that is not neutrally buoyant.

    Examples
    --------
    >>> import math
    >>> from auvlib.vehicle import depth_hold_trim
    >>> th, d = depth_hold_trim(1.0, 0.0)
    >>> th == 0.0 and d == 0.0
    True
    >>> th, d = depth_hold_trim(1.0, 5.0)  # 5 N m nose down: beyond the 15° fin at 1 m/s
    >>> round(math.degrees(d))
    28
    """
    veh = _as_vehicle(vehicle)
    if veh.net_buoyancy != 0:
        raise ParameterError("net_buoyancy: depth_hold_trim() needs a neutrally buoyant vehicle")
    m = _finite_float(moment, "moment", "a pitch moment in N m")
    c = veh._c
    zw, zww, zd, mw, mww, bg, md, U = c[4], c[6], c[9], c[11], c[13], c[15], c[16], c[17]

    def fin(w):
        return -(zw * w + zww * w * np.abs(w)) / zd

    def residual(th):
        w = U * np.tan(th)
        return mw * w + mww * w * np.abs(w) - bg * np.sin(th) + md * fin(w) + m

    if m == 0.0:
        return 0.0, 0.0
    grid = np.linspace(-math.radians(80.0), math.radians(80.0), 1601)  # 0.1° apart, 0 on the grid
    f = residual(grid)
    change = np.flatnonzero(np.sign(f[:-1]) * np.sign(f[1:]) <= 0)
    if not change.size:
        return math.nan, math.nan
    i = change[np.argmin(np.abs(grid[change]))]
    from scipy.optimize import brentq

    th = float(brentq(residual, grid[i], grid[i + 1], xtol=1e-14)) if f[i] * f[i + 1] < 0 else float(grid[i])
    return th, float(fin(U * math.tan(th)))


def _as_vehicle(speed, **kw) -> Remus100:
    return speed if isinstance(speed, Remus100) else Remus100(speed, **kw)


def steady_pitch(speed, fin_deg: float | None = None, moment: float = 0.0, **vehicle_kw) -> float:
    """Pitch (rad) of the nonlinear steady state (q = 0) with the fin held at ``fin_deg``.

    Solves Z = 0 for the heave velocity (closed form: Z_uw U w + Z_ww w|w| =
    −Z_uuδs U² δs) and then M = 0 for sin θ.  The vehicle must be neutrally
    buoyant.  This is the largest pitch a controller can *hold* with that fin
    (θ_max(U) with the fin at its limit): in a steady state q = 0 and the fin
    moment is at most the limit's.

    Parameters
    ----------
    speed : float or Remus100
        Forward speed (m/s) or a vehicle.
    fin_deg : float, optional
        Fin angle (deg); default the vehicle's fin limit.
    moment : float
        Constant pitch-moment disturbance (N m).
    **vehicle_kw
        Passed to :class:`~auvlib.vehicle.remus.Remus100` when ``speed`` is a number.

    Returns
    -------
    float
        θ in rad (negative for a positive, diving fin); ``nan`` when no steady
        pitch below 90° exists (fin moment and Munk moment exceed the
        hydrostatic moment z_G W: the vehicle loops).

    Raises
    ------
    ParameterError
        For bad vehicle arguments, fin angle or moment, or a vehicle that is not
        neutrally buoyant.

    Examples
    --------
    >>> import math
    >>> from auvlib.vehicle import steady_pitch
    >>> round(math.degrees(steady_pitch(0.5)))
    -8
    >>> math.isnan(steady_pitch(2.5))  # a held 15° fin loops the vehicle at 2.5 m/s
    True
    """
    veh = _as_vehicle(speed, **vehicle_kw)
    if veh.net_buoyancy != 0:
        raise ParameterError("net_buoyancy: steady_pitch() needs a neutrally buoyant vehicle")
    d = veh.fin_limit if fin_deg is None else math.radians(_finite_float(fin_deg, "fin_deg", "a fin angle in deg"))
    m = _finite_float(moment, "moment", "a pitch moment in N m")
    c = veh._c
    zw, zww, zd, mw, mww, bg, md = c[4], c[6], c[9], c[11], c[13], c[15], c[16]
    rhs = -zd * d  # zw w + zww w|w| = rhs, both coefficients < 0: unique w
    a, b = -abs(zww), zw
    w = 0.0 if rhs == 0 else math.copysign((-b - math.sqrt(b * b + 4 * a * -abs(rhs))) / (2 * a), -rhs)
    if zww == 0:
        w = rhs / zw
    s = (mw * w + mww * w * abs(w) + md * d + m) / bg
    return math.asin(s) if abs(s) <= 1 else math.nan


def depth_tf(speed=1.0, **vehicle_kw):
    """Fin-to-depth transfer function z/δs of the linearised REMUS 100 (minimal, SI units).

    The REMUS counterpart of the paper's eq. 9 × eq. 10.

    Parameters
    ----------
    speed : float or Remus100
        Forward speed (m/s) or a vehicle.
    **vehicle_kw
        Passed to :class:`~auvlib.vehicle.remus.Remus100` when ``speed`` is a number.

    Returns
    -------
    control.TransferFunction
        z/δs in m per rad, from :func:`linearise`.

    Raises
    ------
    ParameterError
        As :func:`linearise`.

    Examples
    --------
    >>> from auvlib.vehicle import depth_tf
    >>> depth_tf(1.0).den[0][0].size - 1
    4
    """
    import control as ct

    G = ct.ss2tf(linearise(_as_vehicle(speed, **vehicle_kw))[0, 0])
    return ct.minreal(G, tol=1e-9, verbose=False)


def small_signal_check(fin_deg: float = 0.01, speed: float = 1.0, duration: float = 5.0) -> dict:
    """The nonlinear model against its linearisation for a small fin step held from level trim.

    The actual (lagged) fin angle of the nonlinear run drives :func:`linearise`; the
    mismatch is the largest difference of depth and of pitch over ``duration``,
    relative to the linear response's peak. It shrinks in proportion to the step
    (the quadratic cross-flow drag), so a tangent that is right shows a mismatch
    that scales with ``fin_deg``.

    Parameters
    ----------
    fin_deg : float
        Fin step (deg).
    speed : float
        Forward speed (m/s).
    duration : float
        Length of the comparison (s); the open-loop vehicle is unstable, so a few seconds.

    Returns
    -------
    dict
        ``depth_mismatch``, ``pitch_mismatch`` (fractions of the peak), ``fin_deg``,
        ``speed``, ``duration``.

    Raises
    ------
    ParameterError
        For a bad speed or duration.

    Examples
    --------
    >>> from auvlib.vehicle import small_signal_check
    >>> small = small_signal_check(0.01)
    >>> bool(small["depth_mismatch"] < 0.02)
    True
    >>> round(
    ...     small_signal_check(0.1)["depth_mismatch"] / small["depth_mismatch"]
    ... )  # ∝ the step
    9
    """
    import control as ct

    class _Hold:
        def reset(self, depth, pitch):
            pass

        def step(self, depth_ref, depth, pitch, pitch_rate):
            return math.radians(fin_deg)

    veh = Remus100(speed)
    run = simulate_depth_change(_Hold(), vehicle=veh, step=0.0, duration=duration)
    out = np.asarray(ct.forced_response(linearise(veh), T=run.t, U=run.fin).outputs)
    dz = run.depth - run.initial_depth
    return {
        "depth_mismatch": float(np.abs(dz - out[0]).max() / np.abs(out[0]).max()),
        "pitch_mismatch": float(np.abs(run.pitch - out[1]).max() / np.abs(out[1]).max()),
        "fin_deg": fin_deg,
        "speed": speed,
        "duration": duration,
    }
