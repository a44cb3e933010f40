"""Checks of user input that run before any solver (numpy only, fast to import).

Each check raises a :class:`~auvlib.base.errors.AuvlibInputError` subclass whose
one-line message names the argument and says what is wrong.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import ParameterError, WeightError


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
    auvlib.base.errors.ParameterError: speed: must be at most 20 m/s (the model is for a small AUV; ...), got 25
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

#: Measured cost of :func:`auvlib.uncertain.robust.robust_report` per Monte Carlo sample on the 2-core study
#: machine: 0.16 ms (200 000 samples in 32.1 s, idle machine) to 0.17 ms (10⁶ samples in 173 s, shared
#: with a notebook run).  The whole analysis (step responses, fine fin-command grid, ‖S‖∞/‖T‖∞ sweep and
#: refinement) runs at ~6 000 samples/s; the steps alone run at ~10 000 samples/s.
ROBUST_SECONDS_PER_SAMPLE = 1.7e-4

#: Fixed part of a robustness run (s): synthesis, vertices, optimised worst case and μ margin (measured 2–6 s).
ROBUST_FIXED_SECONDS = 6.0

#: Memory kept per sample (bytes): 17 float columns (factors and metrics) held up to ~4 times at once
#: (result arrays, the DataFrame, the stable-rows copy in the summary and the concatenated starts of
#: the worst-case optimisation); the resident size grew by 410 bytes per sample from 2·10⁴ to 10⁶ samples.
ROBUST_BYTES_PER_SAMPLE = 600

#: Fixed memory of a robustness run (bytes): interpreter, libraries and one 500-sample chunk (measured 250 MB).
ROBUST_FIXED_BYTES = 300e6

#: Longest run (s) started without ``force``.
ROBUST_MAX_SECONDS = 600.0

#: Largest share of the physical memory a run may need without ``force``.
ROBUST_MAX_MEMORY_FRACTION = 0.5


def physical_memory() -> float | None:
    """Physical memory of the machine in bytes (``os.sysconf``), or None where it cannot be read.

    Returns
    -------
    float or None
        Page size times the number of physical pages.
    """
    import os

    try:
        return float(os.sysconf("SC_PAGE_SIZE")) * float(os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, ValueError, OSError):
        return None


def estimate_robust_cost(samples: int) -> tuple[float, float]:
    """Estimated wall time (s) and peak memory (bytes) of ``robust_report(samples=samples)``.

    From the per-sample costs measured on the study machine
    (``ROBUST_SECONDS_PER_SAMPLE``, ``ROBUST_BYTES_PER_SAMPLE``)
    plus the fixed costs; linear in ``samples`` (the Monte Carlo works in
    chunks of 500 samples, so only the per-sample results grow with N).

    Parameters
    ----------
    samples : int
        Number of Monte Carlo samples.

    Returns
    -------
    (float, float)
        Seconds and bytes.
    """
    n = float(min(int(samples), 10**300))  # a count beyond the float range is "too many" all the same
    return ROBUST_FIXED_SECONDS + n * ROBUST_SECONDS_PER_SAMPLE, ROBUST_FIXED_BYTES + n * ROBUST_BYTES_PER_SAMPLE


def _count(n: int) -> str:
    """A whole number for a message: as it is up to 15 digits, else in the form 2.36e+309."""
    s = str(n)
    return s if len(s) <= 15 else f"{s[0]}.{s[1:3]}e+{len(s) - 1}"


def _duration(seconds: float) -> str:
    for unit, size in (("days", 86400.0), ("h", 3600.0), ("min", 60.0)):
        if seconds >= size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:.3g} s"


def check_robust_budget(samples: int, force: bool = False, memory: float | None = None) -> tuple[float, float]:
    """Refuse a robustness run that would take too long or need too much memory.

    The run is :func:`~auvlib.uncertain.robust.robust_report`; the estimate is
    ``estimate_robust_cost``, from costs measured on the study machine.

    Parameters
    ----------
    samples : int
        Number of Monte Carlo samples (already checked by :func:`~auvlib.base.validate.check_count`).
    force : bool, optional
        Run anyway when the estimate exceeds ``ROBUST_MAX_SECONDS`` or
        ``ROBUST_MAX_MEMORY_FRACTION`` of the memory; a run that needs
        more than all of the memory is refused even then (it cannot finish).
    memory : float, optional
        Physical memory in bytes; default ``physical_memory``.

    Returns
    -------
    (float, float)
        The estimate of ``estimate_robust_cost``: seconds and bytes.

    Raises
    ------
    ParameterError
        ``samples: ...`` with the estimate, the limit and what to do.

    Examples
    --------
    >>> from auvlib.base import check_robust_budget
    >>> check_robust_budget(2000, memory=16e9)
    (6.34, 301200000.0)
    >>> check_robust_budget(10**7, memory=16e9)
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: samples: 10000000 samples would take about 28.4 min and 6.3 GB of memory,
    more than 10 min; use fewer samples or pass --force
    """
    seconds, need = estimate_robust_cost(samples)
    ram = physical_memory() if memory is None else float(memory)
    est = f"{_count(samples)} samples would take about {_duration(seconds)} and {need / 1e9:.3g} GB of memory"
    if ram is not None and need > ram:
        raise ParameterError(f"samples: {est}, more than the machine's {ram / 1e9:.3g} GB, even with --force")
    if force:
        return seconds, need
    if seconds > ROBUST_MAX_SECONDS:
        raise ParameterError(
            f"samples: {est}, more than {_duration(ROBUST_MAX_SECONDS)}; use fewer samples or pass --force"
        )
    if ram is not None and need > ROBUST_MAX_MEMORY_FRACTION * ram:
        raise ParameterError(
            f"samples: {est}, more than half the machine's {ram / 1e9:.3g} GB; use fewer samples or pass --force"
        )
    return seconds, need


def _trim(c):
    c = np.trim_zeros(np.atleast_1d(np.asarray(c, float)), "f")
    return c


def polynomial_degrees(num, den):
    """(numerator degree, denominator degree); numerator degree −1 for the zero polynomial.

    Parameters
    ----------
    num, den : array_like
        Coefficients, highest power first (leading zeros are ignored).

    Returns
    -------
    (int, int)
        The two degrees.
    """
    n, d = _trim(num), _trim(den)
    return (n.size - 1 if n.size else -1), d.size - 1


#: Largest coefficient magnitude of a weight whose denominator is scaled to a leading 1.  SLICOT's
#: transfer-function to state-space conversion (TD04AD) overflows near 1e300 (``1e300*s^3`` as W3);
#: weights of this problem have coefficients of order 1e-3…1e2.
MAX_COEFFICIENT = 1e100


def check_weight_polynomials(polys: dict, plant_relative_degree: int | None = None) -> None:
    """Check the three weights given as ``{"W1": (num, den), ...}``.

    The assumptions of the mixed-sensitivity problem of eq. 16–17 on its weights
    (Section 5: "no imaginary axis poles"), checked on the coefficients alone (numpy
    only, before python-control or a solver is loaded).

    Parameters
    ----------
    polys : dict
        ``"W1"``, ``"W2"``, ``"W3"`` → ``(num, den)`` coefficient arrays, highest power
        first.
    plant_relative_degree : int, optional
        Relative degree of the plant G; if given, W3 may be improper by at most this
        much (W3·G must be proper).

    Returns
    -------
    None
        Returning at all means the weights are acceptable.

    Raises
    ------
    WeightError
        When a coefficient is not finite or above ``MAX_COEFFICIENT``, W1 or W2
        is improper, W1 = 0, W2 = 0 or strictly proper (D12 would lose rank,
        assumption A2), any weight has a pole on the jω-axis or in the right half
        plane, or W3·G is improper.

    Examples
    --------
    >>> from auvlib.base import check_weight_polynomials
    >>> eq18 = {"W1": ([40.0], [1.0, 4.0, 3.0]), "W2": ([0.001], [1.0]), "W3": ([1.0, 5.0, 8.0], [200.0])}
    >>> check_weight_polynomials(eq18, plant_relative_degree=3) is None
    True
    >>> check_weight_polynomials({**eq18, "W1": ([1.0], [1.0, 0.0])})
    Traceback (most recent call last):
    ...
    auvlib.base.errors.WeightError: W1: has a pole on the jω-axis at s = 0+0j; weights must be stable (...)
    """
    for name, (num, den) in polys.items():
        if not (np.all(np.isfinite(num)) and np.all(np.isfinite(den))):
            raise WeightError(f"{name}: coefficients must be finite")
        if _trim(den).size == 0:
            raise WeightError(f"{name}: denominator is zero")
        with np.errstate(all="ignore"):
            big = np.max(np.abs(np.concatenate([_trim(num), _trim(den)]) / _trim(den)[0]))
        if not big <= MAX_COEFFICIENT:
            raise WeightError(
                f"{name}: a coefficient of {big:.3g} (denominator scaled to a leading 1) is above "
                f"{MAX_COEFFICIENT:g}; the state-space conversion would overflow"
            )
    deg = {k: polynomial_degrees(*v) for k, v in polys.items()}
    for name in ("W1", "W2"):
        dn, dd = deg[name]
        if dn > dd:
            raise WeightError(f"{name}: must be proper (numerator degree {dn} > denominator degree {dd})")
    if deg["W1"][0] < 0:
        raise WeightError("W1: must be nonzero (it weights the sensitivity S)")
    dn, dd = deg["W2"]
    if dn < 0:
        raise WeightError("W2: must be nonzero (W2 = 0 leaves D12 rank deficient, assumption A2)")
    if dn < dd:
        raise WeightError(
            "W2: must have a nonzero high-frequency gain (a strictly proper W2 leaves D12 rank "
            "deficient, assumption A2)"
        )
    dn3, dd3 = deg["W3"]
    if plant_relative_degree is not None and dn3 - dd3 > plant_relative_degree:
        raise WeightError(
            f"W3: improper by {dn3 - dd3}, more than the plant's relative degree "
            f"{plant_relative_degree}, so W3·G is improper"
        )
    for name, (_num, den) in polys.items():
        if deg[name][0] < 0:
            continue
        poles = np.roots(_trim(den))
        tol = 1e-9 * np.maximum(1.0, np.abs(poles))
        axis = poles[np.abs(poles.real) <= tol]
        rhp = poles[poles.real > tol]
        if axis.size:
            raise WeightError(
                f"{name}: has a pole on the jω-axis at s = {complex(axis[0]):.4g}; weights must be "
                "stable (the controller cannot act on a weight's poles)"
            )
        if rhp.size:
            raise WeightError(
                f"{name}: has a pole in the right half plane at s = {complex(rhp[0]):.4g}; weights must be stable"
            )


# --------------------------------------------------------------------------- mixed H2/H∞ arguments

#: Names of the performance outputs of the generalised plant (eq. 17).
CHANNELS = ("z1", "z2", "z3")

#: Objectives accepted by :func:`auvlib.control.mixed.mixed_design`.
OBJECTIVES = ("weighted", "min_h2")

#: Formulations accepted by :func:`auvlib.control.mixed.mixed_design`.
FORMULATIONS = ("auto", "df", "full", "plain")

#: Largest ``gamma_bound``.  γ² enters the LMIs; the solver fails from ~1e8 on (status
#: ``solver_error``) and from 1e10, where γ² reaches Clarabel's 1e20 "infinite bound", Clarabel
#: panics (a Rust panic with a backtrace on stderr, not a Python exception).  Norms of the eq. 17
#: channels are of order 1…100.
MAX_GAMMA_BOUND = 1e6

#: Largest α and β of the weighted objective α γ² + β ν².  Only their ratio changes the optimum; from
#: ~1e6 on the LMI solver fails (``solver_error``), so a large ratio is asked for with a small other weight.
MAX_OBJECTIVE_WEIGHT = 1e3


def _check_channels(value, name) -> tuple:
    if isinstance(value, str):
        value = (value,)
    try:
        chans = tuple(value)
    except TypeError:
        raise ParameterError(
            f"{name}: expected a sequence of output names from {CHANNELS}, got {_show(value)}"
        ) from None
    bad = [c for c in chans if not isinstance(c, str) or c not in CHANNELS]
    if bad:
        raise ParameterError(f"{name}: unknown output name(s) {_show(bad)}; allowed {CHANNELS}")
    if len(set(chans)) != len(chans):
        raise ParameterError(f"{name}: repeated output names in {_show(chans)}")
    return tuple(c for c in CHANNELS if c in chans)


def _check_nonneg(value, name) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(f"{name}: expected a non-negative number, got {_show(value)}") from None
    if not math.isfinite(v) or v < 0:
        raise ParameterError(f"{name}: must be a finite non-negative number, got {_show(value)}")
    return v


def _check_positive_or_none(value, name):
    if value is None or (isinstance(value, str) and value == "auto" and name == "pole_bound"):
        return value
    try:
        v = float(value)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(f"{name}: expected a positive number or None, got {_show(value)}") from None
    if not math.isfinite(v) or v <= 0:
        raise ParameterError(f"{name}: must be a finite positive number, got {_show(value)}")
    return v


def check_mixed_arguments(
    hinf_channels=CHANNELS,
    h2_channels=CHANNELS,
    objective="weighted",
    alpha=1.0,
    beta=1.0,
    gamma_bound=None,
    formulation="auto",
    pole_bound="auto",
):
    """Validate the arguments of :func:`auvlib.control.mixed.mixed_design`; no solver runs.

    Lives here, below the solvers, so that the command line can refuse a bad request
    before cvxpy is imported.

    Parameters
    ----------
    hinf_channels, h2_channels : str or sequence of str, optional
        Names from :data:`~auvlib.base.validate.CHANNELS` (z1 = W1 S r, z2 = W2 KS r, z3 = W3 T r of eq. 17).
    objective : {"weighted", "min_h2"}, optional
        What :func:`~auvlib.control.mixed.mixed_design` minimises.
    alpha, beta : float, optional
        Weights of γ² and ν² in the ``"weighted"`` objective, in [0,
        ``MAX_OBJECTIVE_WEIGHT``].
    gamma_bound : float, optional
        Bound on ‖T∞‖∞, in (0, ``MAX_GAMMA_BOUND``].
    formulation : {"auto", "df", "full", "plain"}, optional
        LMI formulation (:func:`~auvlib.control.lmi.lmi_synthesis`).
    pole_bound : float, None or "auto", optional
        Radius (rad/s) of the closed-loop pole disk.

    Returns
    -------
    tuple
        ``(hinf_channels, h2_channels, objective, alpha, beta, gamma_bound,
        formulation, pole_bound)`` normalised (channels as tuples in
        z1, z2, z3 order, numbers as float).

    Raises
    ------
    ParameterError
        Unknown or repeated channel names; both channels empty; unknown
        objective or formulation; α or β negative, above
        ``MAX_OBJECTIVE_WEIGHT``, or zero for a non-empty channel of the
        weighted objective (γ or ν would be unbounded); ``gamma_bound <= 0``,
        above ``MAX_GAMMA_BOUND`` or given without an H∞ channel;
        ``objective="min_h2"`` without ``gamma_bound`` or without an H2
        channel; ``pole_bound`` not ``"auto"``, None or a positive number.

    Examples
    --------
    >>> from auvlib.base import check_mixed_arguments
    >>> check_mixed_arguments(("z3", "z1"), ())[:2]
    (('z1', 'z3'), ())
    >>> check_mixed_arguments("z1", ("z2", "z3"), "min_h2", gamma_bound=1.5)
    (('z1',), ('z2', 'z3'), 'min_h2', 1.0, 1.0, 1.5, 'auto', 'auto')
    >>> check_mixed_arguments(objective="min_h2")
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: gamma_bound: required for objective='min_h2'
    """
    hi = _check_channels(hinf_channels, "hinf_channels")
    h2 = _check_channels(h2_channels, "h2_channels")
    if not hi and not h2:
        raise ParameterError("hinf_channels, h2_channels: at least one channel must be non-empty")
    if not isinstance(objective, str) or objective not in OBJECTIVES:
        raise ParameterError(f"objective: must be one of {OBJECTIVES}, got {objective!r}")
    if not isinstance(formulation, str) or formulation not in FORMULATIONS:
        raise ParameterError(f"formulation: must be one of {FORMULATIONS}, got {formulation!r}")
    a = _check_nonneg(alpha, "alpha")
    b = _check_nonneg(beta, "beta")
    for v, n, other in ((a, "alpha", "beta"), (b, "beta", "alpha")):
        if v > MAX_OBJECTIVE_WEIGHT:
            raise ParameterError(
                f"{n}: must be at most {MAX_OBJECTIVE_WEIGHT:g} (only α/β matters: make {other} smaller instead), "
                f"got {_show(alpha if n == 'alpha' else beta)}"
            )
    gb = _check_positive_or_none(gamma_bound, "gamma_bound")
    if gb is not None and gb > MAX_GAMMA_BOUND:
        raise ParameterError(
            f"gamma_bound: must be at most {MAX_GAMMA_BOUND:g} (a larger bound constrains nothing and the LMI "
            f"solver cannot take it), got {_show(gamma_bound)}"
        )
    rho = _check_positive_or_none(pole_bound, "pole_bound")
    if gb is not None and not hi:
        raise ParameterError("gamma_bound: needs a non-empty hinf_channels")
    if objective == "weighted":
        if hi and a == 0 and gb is None:
            raise ParameterError(
                "alpha: must be > 0 when hinf_channels is non-empty and no gamma_bound is given (γ would be unbounded)"
            )
        if h2 and b == 0:
            raise ParameterError("beta: must be > 0 when h2_channels is non-empty (ν would be unbounded)")
    else:
        if gb is None:
            raise ParameterError("gamma_bound: required for objective='min_h2'")
        if not h2:
            raise ParameterError("h2_channels: must be non-empty for objective='min_h2'")
    return hi, h2, objective, a, b, gb, formulation, rho


# --------------------------------------------------------------------------- cost of a box Monte Carlo

#: Measured cost of one nonlinear run of :func:`auvlib.vehicle.fleet.simulate_fleet` per simulated second
#: (s/s) on the 2-core study machine, one process, averaged over the study and PID autopilots and
#: the box's vehicles (a 300-s run of the study autopilot at 200 Hz, hard-over bound included).
BOX_SECONDS_PER_SIMULATED_SECOND = 4.0e-5

#: Fixed part of a box Monte Carlo (s): the study designs at each speed (the multi-model choice
#: over the box's corners, about 3 s a speed) and the first compilation of the compiled loop.
BOX_FIXED_SECONDS = 40.0

#: Longest box Monte Carlo started without ``force`` (s).
BOX_MAX_SECONDS = 600.0


def estimate_box_cost(runs_seconds: float, workers: int = 1) -> float:
    """Estimated wall time (s) of a box Monte Carlo that simulates ``runs_seconds`` seconds in all.

    Parameters
    ----------
    runs_seconds : float
        Simulated time summed over all runs (s).
    workers : int, optional
        Worker processes sharing the runs.

    Returns
    -------
    float
        ``BOX_FIXED_SECONDS`` plus the runs at ``BOX_SECONDS_PER_SIMULATED_SECOND``.
    """
    return BOX_FIXED_SECONDS + float(runs_seconds) * BOX_SECONDS_PER_SIMULATED_SECOND / max(1, int(workers))


def check_box_budget(samples: int, runs_seconds: float, workers: int = 1, force: bool = False) -> float:
    """Refuse a box Monte Carlo whose estimate exceeds ``BOX_MAX_SECONDS`` (unless ``force``).

    The runs are those of :func:`~auvlib.vehicle.fleet.simulate_fleet`; the estimate is
    ``estimate_box_cost``.

    Parameters
    ----------
    samples : int
        Number of vehicles sampled from the box (for the message).
    runs_seconds : float
        Simulated time summed over all runs (s).
    workers : int, optional
        Worker processes.
    force : bool, optional
        Run whatever the estimate.

    Returns
    -------
    float
        The estimated wall time (s).

    Raises
    ------
    ParameterError
        ``samples: ...`` with the estimate, the limit and what to do.

    Examples
    --------
    >>> from auvlib.base import check_box_budget
    >>> check_box_budget(20, runs_seconds=20 * 300.0)
    40.24
    >>> check_box_budget(1000, runs_seconds=1e9)
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: samples: 1000 samples would take about 11.1 h on 1 worker(s), more than 10 min;
    use fewer samples, more --workers, or pass --force
    """
    seconds = estimate_box_cost(runs_seconds, workers)
    if not force and seconds > BOX_MAX_SECONDS:
        raise ParameterError(
            f"samples: {_count(samples)} samples would take about {_duration(seconds)} on {workers} worker(s), "
            f"more than {_duration(BOX_MAX_SECONDS)}; use fewer samples, more --workers, or pass --force"
        )
    return seconds
