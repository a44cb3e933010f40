"""Independent verification of a synthesised controller.

Nothing here calls the synthesis routines: closed-loop stability is checked
on the *exact* plant (integrator at s = 0, not the regularised one used for
synthesis) through all four loop transfer functions S, T, KS, GS, and the
closed-loop norms are recomputed with :mod:`auvlib.control.norms`.

Every yes/no is decided with a stated margin, so that round-off cannot turn a yes into
a no between machines (BLAS kernels):

* stability: each closed-loop pole λ_i must lie left of −b_i, with b_i =
  ``ROUNDOFF_SAFETY`` · n · eps · ‖A‖₂ / s_i, a thousand times the first-order bound on the rounding
  error of an eigenvalue of A whose left and right eigenvectors meet at cosine s_i; a
  pole right of +b_i is unstable; a pole within ±b_i of the axis leaves the verdict
  *undecided* (a quantity that is zero in exact arithmetic, such as a mode cancelled
  only to rounding, lands there);
* the norm: ‖CL‖∞ ≤ γ(1 + ``NORM_RTOL``) is decided with the norm computation's
  own tolerance (:data:`~auvlib.control.verify.NORM_ACCURACY`) on either side.

An undecided check makes the design *not verified* (``Verification.ok`` is False and
``Verification.status`` says ``"undecided"``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as la

from ..base.verdicts import below
from .loops import loop_functions
from .norms import h2_norm, hinf_norm

#: Relative slack allowed between the measured ‖CL‖∞ and γ.
NORM_RTOL = 1e-3
#: Relative accuracy of the measured ‖CL‖∞ (:func:`auvlib.control.norms.hinf_norm` bisects to 1e-9;
#: the band is wider so that it also covers the realisation's rounding).
NORM_ACCURACY = 1e-6
#: Safety factor on the first-order eigenvalue error bound n·eps·‖A‖/s_i: the slow, near-cancelled
#: integrator pole of a design moves between BLAS kernels by up to about 100 such bounds (W1 × 4,
#: W2 = 1e-4: −2.2e-5 against −6.2e-5 rad/s), so a pole must clear a thousand.
ROUNDOFF_SAFETY = 1000.0

YES, NO, UNDECIDED = "yes", "no", "undecided"


def pole_roundoff(A) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of ``A`` and a bound on the rounding error of each.

    Returns ``(λ, b)`` with b_i = ``ROUNDOFF_SAFETY``·n·eps·‖A‖₂/s_i, where s_i is the
    cosine between the i-th left and right eigenvectors (Wilkinson's condition 1/s_i); a
    defective or nearly defective eigenvalue (s_i → 0) gets an infinite bound.

    Parameters
    ----------
    A : array_like
        Square state matrix.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        The eigenvalues (complex) and their bounds (non-negative, possibly ``inf``).
    """
    A = np.atleast_2d(np.asarray(A, float))
    if A.size == 0:
        return np.zeros(0, complex), np.zeros(0)
    lam, vl, vr = la.eig(A, left=True, right=True)
    s = np.abs(np.sum(vl.conj() * vr, axis=0)) / (np.linalg.norm(vl, axis=0) * np.linalg.norm(vr, axis=0))
    scale = ROUNDOFF_SAFETY * A.shape[0] * np.finfo(float).eps * np.linalg.norm(A, 2)
    with np.errstate(divide="ignore"):
        b = np.where(s > 0, scale / s, np.inf)
    return lam, b


def stability_decision(A) -> str:
    """Stability of ``A`` decided with a rounding margin: ``"yes"``, ``"no"`` or ``"undecided"``.

    ``"yes"`` when every eigenvalue lies left of its rounding band (:mod:`auvlib.control.verify`
    gives the band), ``"no"`` when one lies right of its band, ``"undecided"`` when an
    eigenvalue lies within its band of the jω-axis (e.g. a mode cancelled only to
    rounding).

    Parameters
    ----------
    A : array_like
        Closed-loop state matrix.

    Returns
    -------
    str
        ``"yes"``, ``"no"`` or ``"undecided"``; ``"yes"`` without states.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.control import stability_decision
    >>> [stability_decision(np.diag(d)) for d in ([-1.0, -2.0], [-1.0, 0.5], [-1.0, 0.0])]
    ['yes', 'no', 'undecided']
    """
    lam, b = pole_roundoff(A)
    if lam.size == 0 or np.all(lam.real < -b):
        return YES
    if np.any(lam.real > b):
        return NO
    return UNDECIDED


def below_decision(value: float, limit: float, rtol: float) -> str:
    """``value <= limit`` decided with a relative band ``rtol`` of ``limit`` on either side.

    :func:`~auvlib.base.verdicts.below` (the study's one margin rule) in this module's words.

    Parameters
    ----------
    value : float
        The measured value (e.g. ‖CL‖∞).
    limit : float
        Its limit (e.g. γ(1 + ``NORM_RTOL``)).
    rtol : float
        Relative half-width of the undecided band (e.g.
        :data:`~auvlib.control.verify.NORM_ACCURACY`).

    Returns
    -------
    str
        ``"yes"``, ``"no"`` or ``"undecided"``.

    Examples
    --------
    >>> from auvlib.control import below_decision
    >>> below_decision(0.885, 1.0, 1e-3), below_decision(1.0000001, 1.0, 1e-6)
    ('yes', 'undecided')
    """
    return {True: YES, False: NO, None: UNDECIDED}[below(value, limit, rtol * abs(limit))]


@dataclass(frozen=True)
class Verification:
    """Result of :func:`~auvlib.control.verify.verify_design`.

    Parameters
    ----------
    closed_loop_stable, slowest_pole, hinf_norm, hinf_frequency, h2_norm, gamma
        As the attributes.
    norm_within_gamma, controller_fastest_pole, controller_stable, stability, norm_check
        As the attributes.

    Attributes
    ----------
    closed_loop_stable : bool
        S, T, KS and GS of the exact plant are all stable, decided with the rounding
        margin of :func:`~auvlib.control.verify.stability_decision` (``stability == "yes"``).
    stability : str
        ``"yes"``, ``"no"`` or ``"undecided"`` (a pole within rounding of the jω-axis).
    slowest_pole : float
        Largest real part of the closed-loop poles (rad/s).
    hinf_norm, hinf_frequency : float
        ‖[W1 S; W2 KS; W3 T]‖∞ of the exact closed loop and where it peaks.
    h2_norm : float
        H2 norm of the exact closed loop (inf if it has a feedthrough).
    gamma : float or None
        Level the design claims (H∞ designs).
    norm_within_gamma : bool or None
        ``hinf_norm <= gamma·(1 + NORM_RTOL)``, decided with
        :data:`~auvlib.control.verify.NORM_ACCURACY` (``norm_check == "yes"``); None
        where no γ is claimed.
    norm_check : str or None
        ``"yes"``, ``"no"``, ``"undecided"``, or None where no γ is claimed.
    controller_fastest_pole : float
        Largest modulus of the controller poles (rad/s): large means badly
        conditioned.
    controller_stable : bool
        All controller poles in the open left half plane (no margin).

    Examples
    --------
    >>> from auvlib.control import hinf_design, verify_design
    >>> v = verify_design(hinf_design())
    >>> v.status, v.stability, v.norm_check, v.controller_stable
    ('verified', 'yes', 'yes', True)
    """

    closed_loop_stable: bool
    slowest_pole: float
    hinf_norm: float
    hinf_frequency: float
    h2_norm: float
    gamma: float | None
    norm_within_gamma: bool | None
    controller_fastest_pole: float
    controller_stable: bool
    stability: str = YES
    norm_check: str | None = None

    @property
    def ok(self) -> bool:
        """Verified: stable, and within γ where a γ is claimed, both decided with their margins.

        Returns
        -------
        bool
            ``stability == "yes"`` and ``norm_check`` ``"yes"`` or None.
        """
        return self.stability == YES and self.norm_check in (YES, None)

    @property
    def status(self) -> str:
        """``"verified"``, ``"not verified"`` (a check decided no) or ``"undecided"`` (within rounding).

        Returns
        -------
        str
            The design's status as the book prints it.
        """
        if self.ok:
            return "verified"
        # the norm of a loop whose stability is undecided is that of a marginal realisation: no verdict
        if self.stability == NO or (self.stability == YES and self.norm_check == NO):
            return "not verified"
        return UNDECIDED


def verify_design(design, rtol: float = NORM_RTOL) -> Verification:
    """Verify a :class:`~auvlib.control.synthesis.Design` on the exact plant.

    Stability of the loop on the exact plant (integrator at s = 0), through the shared
    state matrix of S, T, KS and GS, decided with a rounding margin; then ‖·‖∞ and ‖·‖₂
    of the closed loop w → z of eq. 17 (``design.P_exact`` closed with K), recomputed by
    :mod:`auvlib.control.norms`, and for an H∞ design the claim ‖CL‖∞ ≤ γ (eq. 16 when
    γ < 1).  No synthesis routine is called.

    Parameters
    ----------
    design : Design
        The design, with its exact plant and generalised plant.
    rtol : float, optional
        Allowed relative excess of the measured H∞ norm over γ.

    Returns
    -------
    Verification
        The checks and the measured norms; norms are ``inf`` when the loop is unstable.

    Examples
    --------
    >>> from auvlib.control import h2_design, hinf_design, verify_design
    >>> v = verify_design(hinf_design())
    >>> v.ok, v.hinf_norm, v.hinf_norm <= v.gamma * (1 + 1e-3)
    (True, 0.885, True)
    >>> verify_design(h2_design()).status  # no γ claimed: stability only
    'verified'
    """
    K = design.K
    loops = loop_functions(design.plant, K)
    stability = stability_decision(loops.A)
    poles = loops.poles
    if stability != NO:
        cl = design.P_exact.lft(K, 1, 1)
        ninf, winf = hinf_norm(cl)
        n2 = h2_norm(cl)
    else:
        ninf, winf, n2 = float("inf"), float("nan"), float("inf")
    kp = np.linalg.eigvals(np.asarray(K.A, float)) if K.nstates else np.zeros(0)
    gamma = design.gamma
    check = None if gamma is None else below_decision(ninf, gamma * (1.0 + rtol), NORM_ACCURACY)
    return Verification(
        closed_loop_stable=stability == YES,
        slowest_pole=float(np.max(poles.real)) if poles.size else float("-inf"),
        hinf_norm=float(ninf),
        hinf_frequency=float(winf),
        h2_norm=float(n2),
        gamma=gamma,
        norm_within_gamma=None if check is None else check == YES,
        controller_fastest_pole=float(np.max(np.abs(kp))) if kp.size else 0.0,
        controller_stable=bool(kp.size == 0 or np.max(kp.real) < 0),
        stability=stability,
        norm_check=check,
    )


def with_norm(v: Verification, norm: float, frequency: float, rtol: float = NORM_RTOL) -> Verification:
    """``v`` with ‖CL‖∞ measured another way (e.g. on a minimal closed loop) and the γ check decided again.

    Parameters
    ----------
    v : Verification
        A result of :func:`~auvlib.control.verify.verify_design`.
    norm : float
        The new ‖CL‖∞.
    frequency : float
        Where it peaks (rad/s).
    rtol : float, optional
        Allowed relative excess over γ.

    Returns
    -------
    Verification
        A copy; the stability checks are kept.

    Examples
    --------
    >>> from auvlib.control import hinf_design, verify_design, with_norm
    >>> v = verify_design(hinf_design())
    >>> w = with_norm(v, norm=0.9, frequency=7.4)  # clearly above γ ≈ 0.885
    >>> w.norm_check, w.status
    ('no', 'not verified')
    """
    from dataclasses import replace

    check = None if v.gamma is None else below_decision(norm, v.gamma * (1.0 + rtol), NORM_ACCURACY)
    return replace(
        v,
        hinf_norm=float(norm),
        hinf_frequency=float(frequency),
        norm_within_gamma=None if check is None else check == YES,
        norm_check=check,
    )
