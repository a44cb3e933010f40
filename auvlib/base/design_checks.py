"""Checks of the design arguments.

Weight polynomials (properness, degrees, coefficients) and the options of the mixed H2/H∞
synthesis.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import ParameterError, WeightError
from .validate import (
    _show,
)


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
    >>> eq18 = {
    ...     "W1": ([40.0], [1.0, 4.0, 3.0]),
    ...     "W2": ([0.001], [1.0]),
    ...     "W3": ([1.0, 5.0, 8.0], [200.0]),
    ... }
    >>> check_weight_polynomials(eq18, plant_relative_degree=3) is None
    True
    >>> check_weight_polynomials({**eq18, "W1": ([1.0], [1.0, 0.0])})
    Traceback (most recent call last):
    ...
    auvlib.base.errors.WeightError: W1: has a pole on the jω-axis at s = 0+0j; weights must
    be stable (...)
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
        Names from ``CHANNELS`` (z1 = W1 S r, z2 = W2 KS r, z3 = W3 T r of eq. 17).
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
