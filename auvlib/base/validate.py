"""Checks of user input that run before any solver (numpy only, fast to import).

Each check raises a :class:`~auvlib.base.errors.AuvlibInputError` subclass whose
one-line message names the argument and says what is wrong.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import ParameterError


def _show(value, limit: int = 60) -> str:
    """``repr(value)``, shortened so that an error message stays one readable line."""
    r = repr(value)
    return r if len(r) <= limit else r[: limit - 1] + "…"


def _finite_float(value, name, what):
    if isinstance(value, bool):
        raise ParameterError(f"{name}: expected {what}, got {_show(value)}")
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):  # OverflowError: an int beyond the float range
        raise ParameterError(f"{name}: expected {what}, got {_show(value)}") from None
    if not math.isfinite(x):
        raise ParameterError(f"{name}: must be finite, got {_show(value)}")
    return x


#: Largest forward speed accepted (m/s).  The paper designs at 1 m/s and discusses 1–4 m/s; the
#: model keeps the hydrodynamic coefficients of Table 1 fixed and only scales the kinematic gain U
#: (eq. 10), which is no description of a small AUV at tens of m/s.  20 m/s (≈ 39 knots) is above
#: the top speed of any AUV of this class, so a larger value is a typing error, not a question.
MAX_SPEED = 20.0


def check_speed(speed) -> float:
    """Forward speed U in m/s: finite, > 0 and at most ``MAX_SPEED``.

    Parameters
    ----------
    speed : float or str
        The speed, or a string of one (as typed on the command line).

    Returns
    -------
    float
        The speed.

    Raises
    ------
    ParameterError
        If ``speed`` is no number (a bool included), not finite, not positive or above
        ``MAX_SPEED``.

    Examples
    --------
    >>> from auvlib.base import check_speed
    >>> check_speed("1.5")
    1.5
    >>> check_speed(25)
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: speed: must be at most 20 m/s (the model is for a
    small AUV; ...), got 25
    """
    u = _finite_float(speed, "speed", "a forward speed in m/s")
    if u <= 0:
        raise ParameterError(f"speed: must be a positive forward speed in m/s, got {_show(speed)}")
    if u > MAX_SPEED:
        raise ParameterError(
            f"speed: must be at most {MAX_SPEED:g} m/s (the model is for a small AUV; the paper studies 1–4 m/s), "
            f"got {_show(speed)}"
        )
    return u


def check_range(value, name: str, what: str, lo: float, hi: float, lo_open: bool = False) -> float:
    """A finite number in [lo, hi] (``(lo, hi]`` with ``lo_open``), as a float.

    The common form of the range checks of this module; the message says which
    argument is wrong, in the words of the command line.

    Parameters
    ----------
    value : float or str
        The number, or a string of one (as typed on the command line).
    name : str
        The argument's name, the start of the message.
    what : str
        What the number is, for a value that is no number (``"a forward speed in m/s"``).
    lo, hi : float
        The bounds.
    lo_open : bool, optional
        Exclude ``lo`` itself (a positive quantity).

    Returns
    -------
    float
        ``value`` as a float.

    Raises
    ------
    ParameterError
        ``name: must be in [lo, hi], got value`` (or ``expected WHAT``, ``must be finite``).

    Examples
    --------
    >>> from auvlib.base import check_range
    >>> check_range("0.3", "ratio", "a number", 0.0, 1.0)
    0.3
    >>> check_range(0.0, "dt", "a sample time in s", 0.0, 1.0, lo_open=True)
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: dt: must be in (0, 1], got 0.0
    """
    x = _finite_float(value, name, what)
    if x < lo or (lo_open and x == lo) or x > hi:
        left = "(" if lo_open else "["
        raise ParameterError(f"{name}: must be in {left}{lo:g}, {hi:g}], got {_show(value)}")
    return x


#: Speeds (m/s) the REMUS 100 autopilots of :mod:`auvlib.vehicle.autopilot` are designed for: the paper's
#: 1–4 m/s with a margin below.  The PID gains are scheduled as 1/U² and the study's weights scale
#: with U, so U <= 0 gives negative gains or a division by zero, and much faster than the REMUS's
#: top speed is no design question.  ``simulate --speed`` accepts the same range.
AUTOPILOT_SPEED = (0.5, 4.0)

#: Largest fin limit (deg) of an autopilot's own clip: beyond about 45° a stern plane stalls, and
#: ``simulate --fin-limit`` accepts the same.
MAX_FIN_LIMIT_DEG = 45.0

#: Longest autopilot sample time (s): the study's loops cross over near 1 rad/s.
MAX_SAMPLE_TIME = 1.0


def check_autopilot_speed(speed) -> float:
    """Forward speed (m/s) an autopilot is designed for: finite, in ``AUTOPILOT_SPEED``.

    Parameters
    ----------
    speed : float or str
        The design speed U in m/s.

    Returns
    -------
    float
        The speed.

    Raises
    ------
    ParameterError
        If ``speed`` is no number, not finite or outside ``AUTOPILOT_SPEED``.

    Examples
    --------
    >>> from auvlib.base import check_autopilot_speed
    >>> check_autopilot_speed(2)
    2.0
    """
    return check_range(speed, "speed", "a forward speed in m/s", *AUTOPILOT_SPEED)


def check_fin_limit_deg(value, name: str = "fin_limit_deg") -> float:
    """Fin angle limit in degrees: finite, > 0 and at most ``MAX_FIN_LIMIT_DEG``.

    Parameters
    ----------
    value : float or str
        The limit in degrees.
    name : str, optional
        The argument's name in the message.

    Returns
    -------
    float
        The limit in degrees.

    Raises
    ------
    ParameterError
        If ``value`` is no number, not finite, <= 0 or above ``MAX_FIN_LIMIT_DEG``.

    Examples
    --------
    >>> from auvlib.base import check_fin_limit_deg
    >>> check_fin_limit_deg(25)
    25.0
    """
    return check_range(value, name, "a fin limit in degrees", 0.0, MAX_FIN_LIMIT_DEG, lo_open=True)


def check_sample_time(dt, name: str = "dt") -> float:
    """Sample time in s: finite, > 0 and at most ``MAX_SAMPLE_TIME``.

    Parameters
    ----------
    dt : float or str
        The sample time in s.
    name : str, optional
        The argument's name in the message.

    Returns
    -------
    float
        The sample time in s.

    Raises
    ------
    ParameterError
        If ``dt`` is no number, not finite, <= 0 or above ``MAX_SAMPLE_TIME``.

    Examples
    --------
    >>> from auvlib.base import check_sample_time
    >>> check_sample_time(0.005)
    0.005
    """
    return check_range(dt, name, "a sample time in s", 0.0, MAX_SAMPLE_TIME, lo_open=True)


#: Largest back-off γ/γ_opt accepted.  From about 10³ on the central controller is that of γ → ∞
#: (the ‖S‖∞ of the design no longer changes in its fifth digit), and near 10²⁰⁰ SLICOT's Riccati
#: solver overflows, which would read as "no controller" although one exists.
MAX_BACKOFF = 1e6

#: Range of the jω-axis shift ε (rad/s).  ε regularises the integrator for synthesis and must stay
#: well below the plant's own poles (the study explores 1e-5…1 rad/s); at 1e-9 the shifted pole is
#: still on the jω-axis for the pole test of :func:`auvlib.control.plant.regularise` (tolerance 1e-9).
MIN_SHIFT, MAX_SHIFT = 1e-8, 1.0


def check_backoff(backoff) -> float:
    """Back-off factor γ/γ_opt: finite, >= 1 and at most ``MAX_BACKOFF``.

    Parameters
    ----------
    backoff : float or str
        The factor by which the H∞ level γ exceeds γ_opt (Section 5).

    Returns
    -------
    float
        The factor.

    Raises
    ------
    ParameterError
        If ``backoff`` is no number, not finite, below 1 or above ``MAX_BACKOFF``.

    Examples
    --------
    >>> from auvlib.base import check_backoff
    >>> check_backoff("1.005")
    1.005
    """
    b = _finite_float(backoff, "backoff", "a number >= 1")
    if b < 1.0:
        raise ParameterError(f"backoff: must be >= 1 (γ = backoff·γ_opt), got {_show(backoff)}")
    if b > MAX_BACKOFF:
        raise ParameterError(
            f"backoff: must be at most {MAX_BACKOFF:g} (beyond that the controller is that of γ → ∞), "
            f"got {_show(backoff)}"
        )
    return b


def check_shift(shift) -> float:
    """jω-axis shift ε in rad/s: finite and between ``MIN_SHIFT`` and ``MAX_SHIFT``.

    Parameters
    ----------
    shift : float or str
        The shift ε of the plant's integrator for synthesis (see
        :func:`~auvlib.control.plant.regularise`).

    Returns
    -------
    float
        The shift in rad/s.

    Raises
    ------
    ParameterError
        If ``shift`` is no number, not finite, not positive or outside
        [``MIN_SHIFT``, ``MAX_SHIFT``].

    Examples
    --------
    >>> from auvlib.base import check_shift
    >>> check_shift(1e-4)
    0.0001
    """
    e = _finite_float(shift, "shift", "a positive number in rad/s")
    if e <= 0:
        raise ParameterError(f"shift: must be a positive number in rad/s, got {_show(shift)}")
    if not MIN_SHIFT <= e <= MAX_SHIFT:
        raise ParameterError(
            f"shift: must be between {MIN_SHIFT:g} and {MAX_SHIFT:g} rad/s (a small regularisation of the "
            f"integrator, below the plant's own poles), got {_show(shift)}"
        )
    return e


def check_count(value, name: str, minimum: int = 1) -> int:
    """A whole number >= ``minimum`` (sample counts, orders).

    Parameters
    ----------
    value : int or str
        The count; a float (even 3.0) or a bool is refused, so that a typing error is
        not silently truncated.
    name : str
        The argument's name in the message.
    minimum : int, optional
        Smallest value accepted.

    Returns
    -------
    int
        The count.

    Raises
    ------
    ParameterError
        If ``value`` is not a whole number or is below ``minimum``.

    Examples
    --------
    >>> from auvlib.base import check_count
    >>> check_count("12", "samples")
    12
    >>> check_count(2.5, "samples")
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: samples: expected a whole number >= 1, got 2.5
    """
    if isinstance(value, bool) or not isinstance(value, (int, np.integer, str)):
        raise ParameterError(f"{name}: expected a whole number >= {minimum}, got {_show(value)}")
    try:
        n = int(value)
    except ValueError:  # also a string of more than 4300 digits
        raise ParameterError(f"{name}: expected a whole number >= {minimum}, got {_show(value)}") from None
    if n < minimum:
        raise ParameterError(f"{name}: must be >= {minimum}, got {_show(value)}")
    return n


# --------------------------------------------------------------------------- cost of a robustness run


# --------------------------------------------------------------------------- mixed H2/H∞ arguments


# --------------------------------------------------------------------------- cost of a box Monte Carlo
