"""H∞ and H2 synthesis for the mixed-sensitivity problem (paper Sections 4–6, eq. 16–18).

Thin wrappers over SLICOT (via slycot): ``sb10fd`` gives the central H∞
controller for a given γ and ``sb10hd`` the H2 (LQG) controller.  γ_opt is
found by bisection on a feasibility test that checks the controller returned
for each γ (closed loop stable, ‖CL‖∞ < γ), because ``sb10fd`` alone does not
reject every γ below the optimum.  Every design is then verified on the exact,
unregularised plant by :func:`auvlib.control.verify.verify_design`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control as ct
import numpy as np
import slycot

from ..base.errors import PlantError, WeightError
from ..base.params import study_defaults
from ..base.validate import check_backoff, check_range, check_shift
from ._gamma_search import GammaTest, bisect_gamma, closed_loop_arrays, plant_arrays
from .norms import h2_norm, hinf_norm_below
from .plant import (
    DEFAULT_SHIFT,
    _mixed_sensitivity_plant,
    _weight_realisations,
    check_plant,
    regularise,
    relative_degree,
)
from .weights import Weights, make_weights

#: Default back-off factor γ = 1.005 γ_opt (``data/weights.json``).  At γ_opt the central controller
#: has a pole that runs off to −∞ (about −3e7 rad/s at 1 + 1e-7) and its
#: closed loop is numerically unstable; 0.5 % above the optimum the fastest
#: controller pole is about −900 rad/s and the loop is well conditioned.  0.5 %
#: is also the accuracy of a γ-iteration with MATLAB's default tolerance
#: (hinfsyn stops within 1 % and reports the last feasible γ), which is why the
#: paper's γ is about this much above γ_opt (see the reproduction chapter).
DEFAULT_BACKOFF = float(study_defaults()["backoff"])


class SynthesisError(RuntimeError):
    """A synthesis routine found no admissible controller.

    A ``RuntimeError``, not an input error: the request was well formed but the
    problem has no solution, or the solver failed (the command line reports "no
    controller meets the request").

    Parameters
    ----------
    message : str
        What was asked and why no controller was found.

    Examples
    --------
    >>> from auvlib.control import InfeasibleError, SynthesisError
    >>> (
    ...     issubclass(InfeasibleError, SynthesisError),
    ...     issubclass(SynthesisError, RuntimeError),
    ... )
    (True, True)
    """


class InfeasibleError(SynthesisError):
    """No stabilising controller achieves the requested γ.

    Parameters
    ----------
    message : str
        ``"γ = ...: ..."`` or, from the LMI routines, ``"gamma_bound: ..."``.

    Examples
    --------
    >>> from auvlib.control import InfeasibleError, hinf_controller, prepare
    >>> P = prepare()[2]
    >>> try:
    ...     hinf_controller(P, 0.5)  # far below γ_opt
    ... except InfeasibleError as e:
    ...     print(e)
    γ = 0.5: ...
    """


def _closed_loop(P, K):
    """w → z of the loop u = K e (one measurement, one control, D22 = 0); plain arrays, for speed."""
    A, B, C, D = (np.asarray(M, float) for M in (P.A, P.B, P.C, P.D))
    if D[-1, -1] != 0.0:
        return P.lft(K, 1, 1)
    return closed_loop_arrays(A, B, C, D, *(np.atleast_2d(np.asarray(M, float)) for M in (K.A, K.B, K.C, K.D)))


def central_controller(P: ct.StateSpace, gamma: float):
    """Raw SLICOT ``sb10fd`` central controller for γ, *without* the closed-loop check.

    Used to show what happens at γ_opt; use :func:`~auvlib.control.synthesis.hinf_controller`
    for design.  Below γ_opt ``sb10fd`` does not always fail: it may return a controller
    that does not stabilise the loop or misses γ, which only the check of
    :func:`~auvlib.control.synthesis.hinf_controller` rejects.

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant, one measurement and one control (last input and output),
        no jω-axis poles (e.g. ``prepare()[2]``).
    gamma : float
        Performance level γ > 0.

    Returns
    -------
    (control.StateSpace, numpy.ndarray)
        Controller K (u = K e) and SLICOT's four reciprocal condition numbers.

    Raises
    ------
    InfeasibleError
        If SLICOT reports no solution for this γ.

    Examples
    --------
    >>> from auvlib.control import central_controller, prepare
    >>> K, rcond = central_controller(prepare()[2], 1.0)
    >>> K.nstates, rcond.shape
    (5, (4,))
    """
    n, m, p, A, B, C, D = plant_arrays(P)
    try:
        Ak, Bk, Ck, Dk, rcond = slycot.sb10fd(n, m, p, 1, 1, float(gamma), A, B, C, D)
    except (slycot.exceptions.SlycotError, ValueError, ArithmeticError) as e:
        raise InfeasibleError(f"γ = {gamma:.6g}: no H∞ controller ({type(e).__name__})") from None
    return ct.ss(Ak, Bk, Ck, Dk), np.asarray(rcond, float)


def hinf_controller(P: ct.StateSpace, gamma: float):
    """Central H∞ controller of P for a given γ (SLICOT ``sb10fd``), checked.

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant, one measurement and one control (last input and
        output), no jω-axis poles.
    gamma : float
        Performance level γ > 0.

    Returns
    -------
    (control.StateSpace, numpy.ndarray)
        Controller K (u = K e) and SLICOT's reciprocal condition numbers
        (control transformation, measurement transformation, X- and
        Y-Riccati equations).

    Raises
    ------
    InfeasibleError
        If SLICOT finds no solution, or the returned controller does not
        stabilise P or does not achieve ‖CL‖∞ < γ (the test of
        ``auvlib.control.norms.hinf_norm_below``, with its 1 % slack on the
        frequency grid).

    Examples
    --------
    >>> from auvlib.control import hinf_controller, hinf_norm, prepare
    >>> P = prepare()[2]
    >>> K, _ = hinf_controller(P, 1.0)
    >>> hinf_norm(P.lft(K, 1, 1))[0] < 1.0
    True
    """
    K, rcond = central_controller(P, gamma)
    if not np.all(np.isfinite(K.A)) or not hinf_norm_below(_closed_loop(P, K), gamma):
        raise InfeasibleError(f"γ = {gamma:.6g}: controller does not achieve ‖CL‖∞ < γ with a stable loop")
    return K, rcond


def _feasible(P, g):
    return GammaTest(P)(g)


#: Relative accuracy of :func:`~auvlib.control.synthesis.hinf_gamma_opt` whatever its ``rtol``: the feasibility
#: test is decided by rounding near γ* (the central controller's fastest pole grows as 1/(γ/γ* − 1) and the
#: X-Riccati condition estimate reaches 1e-10), so the γ where it changes moves between BLAS
#: kernels and between equivalent realisations of P. Measured on the paper's problem: 2e-6 between
#: OpenBLAS kernels for the same realisation; under orthogonal changes of P's coordinates up to
#: 3.3e-5 with the Haswell, Prescott and Sandybridge kernels and 1.15e-4 with SkylakeX (an AMD EPYC
#: with AVX-512), so the stated accuracy is 3e-4, a margin of about 2.6 over the largest spread seen.
GAMMA_OPT_ACCURACY = 3e-4


def hinf_gamma_opt(
    P: ct.StateSpace,
    rtol: float = 1e-7,
    gamma_max: float = 1e8,
    window: bool = True,
    gamma_hint: float | None = None,
) -> float:
    """Optimal H∞ level γ_opt of P by bisection on :func:`~auvlib.control.synthesis.hinf_controller`.

    Returns the smallest γ found feasible.  ``rtol`` is the width of the bisection's final
    bracket around the γ at which the floating-point feasibility test changes; that γ lies
    above the infimum γ* (not attained by a usable controller) by rounding-dependent amounts,
    so the result is accurate only to ``GAMMA_OPT_ACCURACY`` (3e-4, relative), not to ``rtol``.
    It is never below γ* by more than the test's 1 % norm slack allows, since below γ* SLICOT
    finds no controller or the one it returns fails the closed-loop check.

    The search brackets γ_opt by factors of 4 from γ = 1, then bisects geometrically.  With
    ``window`` (the default) it first estimates γ*, as the zero of the inverse of the
    central controller's largest pole (which runs off to −∞ as γ ↓ γ*), at a fifth of a
    test's cost each step; bisection points farther than ``GAMMA_OPT_ACCURACY`` from the
    estimate take the outcome the test gives there without being tested.  The search so
    takes the bisection's own path and returns the same γ bit for bit, with 15–17 tests
    instead of 26–27 on the paper's and the sweep's problems (the last example).  If either end of
    the final bracket was not tested (the estimate was wrong), the search is repeated
    without the window.

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant without jω-axis poles (e.g. ``prepare()[2]``).
    rtol : float, optional
        Relative width of the final bracket.
    gamma_max : float, optional
        Largest γ tried before giving up.
    window : bool, optional
        Test only the bisection points near the estimated γ* (same result, fewer tests).
    gamma_hint : float, optional
        Where γ_opt is expected, e.g. a neighbouring design's (the sweep's continuation):
        the estimate of γ* starts from 1.05 × ``gamma_hint`` instead of γ = 1.  The result
        does not depend on it.

    Returns
    -------
    float
        γ_opt, the level the paper calls "the optimal value of γ" (Section 6).

    Raises
    ------
    ParameterError
        If ``gamma_hint`` is not a finite number > 0.
    SynthesisError
        If no γ up to ``gamma_max`` is feasible (no stabilising controller).

    Examples
    --------
    >>> from auvlib.control import hinf_gamma_opt, prepare
    >>> P = prepare()[2]
    >>> round(hinf_gamma_opt(P, rtol=1e-4), 3)
    0.881
    >>> hinf_gamma_opt(P) == hinf_gamma_opt(P, window=False)  # same bisection, fewer tests
    True
    """
    start = 1.0 if gamma_hint is None else 1.05 * check_range(gamma_hint, "gamma_hint", "a γ", 0.0, gamma_max, True)
    g = bisect_gamma(P, rtol, gamma_max, GAMMA_OPT_ACCURACY if window else None, start)
    if g is None:
        raise SynthesisError(f"no stabilising H∞ controller found for γ up to {gamma_max:g}")
    return g


@dataclass
class Design:
    """A synthesised controller with everything needed to check it.

    Returned by :func:`~auvlib.control.synthesis.hinf_design`,
    :func:`~auvlib.control.synthesis.h2_design` and
    :func:`~auvlib.control.mixed.mixed_design`; checked by
    :func:`~auvlib.control.verify.verify_design`.

    Parameters
    ----------
    method, plant, weights, shift, P, P_exact, K, gamma_opt, gamma, backoff, rcond, info
        As the attributes.

    Attributes
    ----------
    method : str
        ``"hinf"``, ``"h2"`` or ``"mixed"``.
    plant : control.TransferFunction
        Exact plant G (with its integrator), used for verification.
    weights : Weights
        The weights of eq. 17.
    shift : float
        jω-axis shift ε used for synthesis (rad/s).
    P : control.StateSpace
        Regularised generalised plant the controller was synthesised on.
    P_exact : control.StateSpace
        Generalised plant of the exact plant, for verification.
    K : control.StateSpace
        Controller, u = K e with e = r − z.
    gamma_opt, gamma, backoff : float or None
        H∞ designs: optimum, level used, and their ratio.
    rcond : numpy.ndarray or None
        SLICOT reciprocal condition numbers of the last synthesis step.
    info : dict
        Method-specific extras (e.g. LMI bounds).

    Examples
    --------
    >>> from auvlib.control import hinf_design
    >>> d = hinf_design()
    >>> d.method, d.controller_order, d.backoff, d.P.input_labels
    ('hinf', 5, 1.005, ['w', 'u'])
    """

    method: str
    plant: ct.TransferFunction
    weights: Weights
    shift: float
    P: ct.StateSpace
    P_exact: ct.StateSpace
    K: ct.StateSpace
    gamma_opt: float | None = None
    gamma: float | None = None
    backoff: float | None = None
    rcond: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    @property
    def controller_order(self) -> int:
        """Number of controller states (the generalised plant's order for a central controller).

        Returns
        -------
        int
            ``K.nstates``.
        """
        return self.K.nstates


def prepare(
    G=None,
    weights: Weights | None = None,
    shift: float = DEFAULT_SHIFT,
    warn: bool = False,
    input_disturbance: float = 0.0,
):
    """Validate inputs and build the regularised and exact generalised plants.

    Every synthesis routine starts here, so bad input is refused before a solver runs.

    Parameters
    ----------
    G : control.TransferFunction or control.StateSpace, optional
        Plant; default :func:`~auvlib.base.model.depth_plant` (eq. 9 × eq. 11).
    weights : Weights, optional
        Default eq. 18 (:func:`~auvlib.control.weights.make_weights`).
    shift : float, optional
        jω-axis shift ε (rad/s) of the regularised plant.
    warn : bool, optional
        Warn when a pole is shifted (:func:`~auvlib.control.plant.regularise`).
    input_disturbance : float, optional
        Weight of a fin-disturbance input (see
        :func:`~auvlib.control.plant.mixed_sensitivity_plant`); 0 is the paper's problem.

    Returns
    -------
    (control.TransferFunction, Weights, control.StateSpace, control.StateSpace)
        ``(G, weights, P, P_exact)``: the checked plant and weights, the generalised
        plant of eq. 17 on the regularised plant G_ε (for SLICOT and the LMIs) and on
        the exact plant (for verification).

    Raises
    ------
    ParameterError
        If ``shift`` is out of range (:func:`~auvlib.base.validate.check_shift`).
    PlantError
        If ``G`` is not a SISO, continuous-time, strictly proper plant.
    WeightError
        If ``weights`` is not a :class:`~auvlib.control.weights.Weights` or W3·G is
        improper.

    Examples
    --------
    >>> from auvlib.control import prepare
    >>> G, weights, P, P_exact = prepare()
    >>> P.nstates, P_exact.nstates, P.output_labels
    (5, 5, ['z1', 'z2', 'z3', 'e'])
    """
    from ..base.model import depth_plant

    shift = check_shift(shift)
    G = check_plant(depth_plant() if G is None else G)
    if relative_degree(G) < 1:
        raise PlantError("plant: must be strictly proper for synthesis (D22 = 0)")
    if weights is None:
        weights = make_weights(plant_relative_degree=relative_degree(G))
    if not isinstance(weights, Weights):
        raise WeightError(f"weights: expected an auvlib.control.weights.Weights, got {type(weights).__name__}")
    Greg, _ = regularise(G, shift, warn=warn)
    realised = _weight_realisations(weights)
    P = _mixed_sensitivity_plant(Greg, weights, realised, input_disturbance=input_disturbance)
    P_exact = _mixed_sensitivity_plant(G, weights, realised, input_disturbance=input_disturbance)
    return G, weights, P, P_exact


def hinf_design(
    G=None,
    weights: Weights | None = None,
    backoff: float = DEFAULT_BACKOFF,
    shift: float = DEFAULT_SHIFT,
    rtol: float = 1e-7,
    input_disturbance: float = 0.0,
    gamma_hint: float | None = None,
) -> Design:
    """Mixed-sensitivity H∞ design (eq. 16–18).

    Minimises ‖[W1 S; W2 KS; W3 T]‖∞ (eq. 16–17, Section 5): γ_opt by
    :func:`~auvlib.control.synthesis.hinf_gamma_opt` on the regularised plant, then the
    central controller at γ = backoff·γ_opt.  The paper's "optimal value of γ" (Section
    6) is compared with ``gamma_opt``; its eq. 16 (‖·‖∞ < 1) is checked on the exact plant
    by :func:`~auvlib.control.verify.verify_design`.

    Parameters
    ----------
    G : control.TransferFunction, optional
        Plant; default the paper's depth plant (eq. 9 × eq. 11, U = 1 m/s).
    weights : Weights, optional
        Default eq. 18.
    backoff : float, optional
        γ = backoff·γ_opt, >= 1; see :data:`~auvlib.control.synthesis.DEFAULT_BACKOFF`.
    shift : float, optional
        jω-axis shift ε for synthesis (rad/s).
    rtol : float, optional
        Relative tolerance of the γ_opt bisection.
    input_disturbance : float, optional
        Weight of an extra fin-disturbance input (see
        :func:`~auvlib.control.plant.mixed_sensitivity_plant`); 0 is the paper's problem.
    gamma_hint : float, optional
        Where γ_opt is expected (:func:`~auvlib.control.synthesis.hinf_gamma_opt`); the
        design does not depend on it.

    Returns
    -------
    Design
        ``method="hinf"``, with ``gamma_opt``, ``gamma``, ``backoff`` and SLICOT's
        ``rcond`` of the final synthesis.

    Raises
    ------
    ParameterError, WeightError, PlantError
        On bad input, before any solver runs.
    SynthesisError
        If no stabilising controller exists.

    Examples
    --------
    >>> from auvlib.control import hinf_design, verify_design
    >>> d = hinf_design()
    >>> round(d.gamma_opt, 3), d.controller_order
    (0.881, 5)
    >>> v = verify_design(d)
    >>> v.ok, v.hinf_norm < 1.0  # eq. 16 on the exact plant
    (True, True)
    """
    backoff = check_backoff(backoff)
    G, weights, P, P_exact = prepare(G, weights, shift, input_disturbance=input_disturbance)
    g_opt = hinf_gamma_opt(P, rtol=rtol, gamma_hint=gamma_hint)
    gamma = g_opt * backoff
    K, rcond = hinf_controller(P, gamma)
    return Design("hinf", G, weights, shift, P, P_exact, K, g_opt, gamma, backoff, rcond)


def h2_design(G=None, weights: Weights | None = None, shift: float = DEFAULT_SHIFT) -> Design:
    """H2 (LQG) design on the same generalised plant (SLICOT ``sb10hd``).

    Minimises the two norm of w → z of eq. 17 (the paper's "LQG (H2) controller" of
    Section 6).  The H2 norm of the closed loop is finite only if D11 = 0, i.e. W1 is
    strictly proper.

    Parameters
    ----------
    G : control.TransferFunction, optional
        Plant; default the paper's depth plant.
    weights : Weights, optional
        Default eq. 18.
    shift : float, optional
        jω-axis shift ε for synthesis (rad/s).

    Returns
    -------
    Design
        ``method="h2"``; ``info["h2_norm_regularised"]`` is the closed loop's H2 norm
        on the regularised plant.

    Raises
    ------
    ParameterError, PlantError
        On bad input (see :func:`~auvlib.control.synthesis.prepare`).
    WeightError
        If W1 is not strictly proper.
    SynthesisError
        If SLICOT finds no H2 controller.

    Examples
    --------
    >>> from auvlib.control import h2_design, verify_design
    >>> d = h2_design()
    >>> d.method, d.controller_order
    ('h2', 5)
    >>> verify_design(d).h2_norm
    2.73
    """
    G, weights, P, P_exact = prepare(G, weights, shift)
    n, m, p, A, B, C, D = plant_arrays(P)
    if np.any(np.abs(D[:-1, :1]) > 0):
        raise WeightError("W1: must be strictly proper for the H2 design (D11 ≠ 0 makes the H2 norm infinite)")
    try:
        Ak, Bk, Ck, Dk, rcond = slycot.sb10hd(n, m, p, 1, 1, A, B, C, D)
    except (slycot.exceptions.SlycotError, ValueError, ArithmeticError) as e:
        raise SynthesisError(f"no H2 controller ({type(e).__name__}: {e})") from None
    K = ct.ss(Ak, Bk, Ck, Dk)
    d = Design("h2", G, weights, shift, P, P_exact, K, rcond=np.asarray(rcond, float))
    d.info["h2_norm_regularised"] = h2_norm(_closed_loop(P, K))
    return d


def gamma_versus_shift(G=None, weights: Weights | None = None, shifts=(1e-1, 1e-2, 1e-3, 1e-4, 1e-5)):
    """γ_opt for a sequence of jω-axis shifts ε, showing convergence as ε → 0.

    The justification of :data:`~auvlib.control.plant.DEFAULT_SHIFT`: from some ε on,
    γ_opt of the regularised plant no longer changes.

    Parameters
    ----------
    G : control.TransferFunction, optional
        Plant; default the paper's depth plant.
    weights : Weights, optional
        Default eq. 18.
    shifts : sequence of float, optional
        The shifts ε (rad/s).

    Returns
    -------
    list of (float, float)
        ``(ε, γ_opt(ε))`` pairs.

    Raises
    ------
    ParameterError, PlantError, WeightError
        On bad input (see :func:`~auvlib.control.synthesis.prepare`).

    Examples
    --------
    >>> from auvlib.control import gamma_versus_shift
    >>> gamma_versus_shift(shifts=(1e-2, 1e-4))
    [(0.01, 0.881), (0.0001, 0.881)]
    """
    out = []
    for eps in shifts:
        _, _, P, _ = prepare(G, weights, eps)
        out.append((float(eps), hinf_gamma_opt(P)))
    return out


__all__ = [
    "Design",
    "hinf_design",
    "h2_design",
    "hinf_controller",
    "hinf_gamma_opt",
    "gamma_versus_shift",
    "SynthesisError",
    "InfeasibleError",
    "DEFAULT_BACKOFF",
]
