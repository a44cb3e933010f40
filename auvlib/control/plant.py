"""Generalised plant for the mixed-sensitivity problem (paper eq. 16–17, Fig. 2).

Signals: exogenous input ``w`` (the reference r), control ``u`` (fin angle
δs), tracking error ``e = w − G u``.  Performance outputs
``z1 = W1 e``, ``z2 = W2 u``, ``z3 = W3 G u`` (so that with ``u = K e`` the
map w → z is ``[W1 S; W2 K S; W3 T]``), measurement ``e``.
"""

from __future__ import annotations

import warnings

import control as ct
import numpy as np

from ..base.errors import ParameterError, PlantError
from .weights import Weights

#: Default jω-axis shift ε (rad/s) of the plant's integrator for synthesis: two decades
#: below the slowest weight pole and four below crossover, small enough that γ_opt has
#: converged (see :func:`~auvlib.control.synthesis.gamma_versus_shift`).
DEFAULT_SHIFT = 1e-4


class JomegaAxisWarning(UserWarning):
    """The plant had poles on the jω-axis that were shifted for synthesis.

    Emitted by :func:`~auvlib.control.plant.regularise` with ``warn=True``.
    """


def check_plant(G, name: str = "plant") -> ct.TransferFunction:
    """Return ``G`` as a SISO continuous-time proper TransferFunction or raise PlantError.

    Parameters
    ----------
    G : control.TransferFunction or control.StateSpace
        The plant.
    name : str, optional
        The argument's name in the message.

    Returns
    -------
    control.TransferFunction
        ``G`` with leading zeros trimmed and the denominator monic.

    Raises
    ------
    PlantError
        If ``G`` is discrete, not SISO, improper, zero or has non-finite coefficients.
    """
    if isinstance(G, ct.StateSpace):
        if not ct.isctime(G):
            raise PlantError(f"{name}: must be continuous-time (got a discrete system, dt = {G.dt})")
        G = ct.tf(G)
    if not isinstance(G, ct.TransferFunction):
        raise PlantError(f"{name}: expected a control.TransferFunction or StateSpace, got {type(G).__name__}")
    if not ct.isctime(G):
        raise PlantError(f"{name}: must be continuous-time (got a discrete system, dt = {G.dt})")
    if G.ninputs != 1 or G.noutputs != 1:
        raise PlantError(f"{name}: must be SISO, got {G.noutputs} outputs x {G.ninputs} inputs")
    num = np.trim_zeros(np.atleast_1d(np.asarray(G.num[0][0], float)), "f")
    den = np.trim_zeros(np.atleast_1d(np.asarray(G.den[0][0], float)), "f")
    if not (np.all(np.isfinite(num)) and np.all(np.isfinite(den))):
        raise PlantError(f"{name}: coefficients must be finite")
    if num.size == 0:
        raise PlantError(f"{name}: is identically zero")
    if num.size > den.size:
        raise PlantError(f"{name}: must be proper")
    return ct.tf(num / den[0], den / den[0])


def relative_degree(G: ct.TransferFunction) -> int:
    """Denominator degree minus numerator degree of a SISO transfer function.

    Parameters
    ----------
    G : control.TransferFunction
        SISO transfer function.

    Returns
    -------
    int
        The relative degree (negative for an improper ``G``); it bounds how improper
        W3 may be (W3·G must be proper).

    Examples
    --------
    >>> from auvlib.base import depth_plant
    >>> from auvlib.control import make_weights, relative_degree
    >>> relative_degree(depth_plant()), relative_degree(make_weights().W3)
    (3, -2)
    """
    num = np.trim_zeros(np.atleast_1d(G.num[0][0]), "f")
    return len(np.atleast_1d(G.den[0][0])) - len(num)


def jomega_axis_poles(G: ct.TransferFunction, tol: float = 1e-9) -> np.ndarray:
    """Poles of ``G`` on the jω-axis, where SLICOT's assumptions A3/A4 fail.

    Parameters
    ----------
    G : control.TransferFunction
        SISO transfer function.
    tol : float, optional
        A pole p counts when ``|Re p| <= tol·max(1, |p|)``.

    Returns
    -------
    numpy.ndarray
        Those poles (complex).
    """
    p = np.roots(np.atleast_1d(G.den[0][0]))
    return p[np.abs(p.real) <= tol * np.maximum(1.0, np.abs(p))]


def regularise(G: ct.TransferFunction, shift: float = DEFAULT_SHIFT, warn: bool = True):
    """Move jω-axis poles of ``G`` to Re s = −shift.

    The integrator of the depth plant (eq. 10) violates SLICOT's assumptions
    A3/A4, so H∞/H2 synthesis is run on G_ε with the pole at −ε and the
    resulting controller is verified on the exact plant
    (:func:`~auvlib.control.verify.verify_design`).  A pole jω₀ moves to −ε + jω₀;
    the numerator and the gain stay.

    Parameters
    ----------
    G : control.TransferFunction or control.StateSpace
        SISO continuous-time plant.
    shift : float, optional
        ε > 0 in rad/s (default :data:`~auvlib.control.plant.DEFAULT_SHIFT`).
    warn : bool, optional
        Emit a ``JomegaAxisWarning`` (a ``UserWarning``) when a pole is moved.

    Returns
    -------
    (control.TransferFunction, int)
        The regularised plant and the number of poles moved (``G`` itself, as a
        transfer function, and 0 when none is on the axis).

    Raises
    ------
    ParameterError
        If ``shift`` is not a finite positive number.
    PlantError
        If ``G`` is not a SISO continuous-time proper plant.

    Examples
    --------
    >>> from auvlib.base import depth_plant
    >>> from auvlib.control import regularise
    >>> G_eps, moved = regularise(depth_plant(), shift=1e-4, warn=False)
    >>> moved, float(max(G_eps.poles().real))
    (1, -0.0001)
    """
    if not (np.isfinite(shift) and shift > 0):
        raise ParameterError(f"shift: must be a finite positive number in rad/s, got {shift!r}")
    G = check_plant(G)
    den = np.atleast_1d(G.den[0][0])
    poles = np.roots(den)
    on_axis = np.abs(poles.real) <= 1e-9 * np.maximum(1.0, np.abs(poles))
    if not np.any(on_axis):
        return G, 0
    poles = np.where(on_axis, poles.imag * 1j - shift, poles)
    new_den = np.real_if_close(np.poly(poles)).real * den[0]
    if warn:
        warnings.warn(
            f"plant has {int(on_axis.sum())} pole(s) on the jω-axis; shifted to Re s = -{shift:g} "
            "for synthesis (the controller is verified on the exact plant)",
            JomegaAxisWarning,
            stacklevel=2,
        )
    return ct.tf(np.atleast_1d(G.num[0][0]), new_den), int(on_axis.sum())


def mixed_sensitivity_plant(G, weights: Weights, minimal: bool = True, input_disturbance: float = 0.0) -> ct.StateSpace:
    """Generalised plant P for ``‖[W1 S; W2 KS; W3 T]‖∞ < γ`` (eq. 16–17).

    W3 may be improper.  For a plant with jω-axis poles (the exact depth plant's
    integrator, eq. 10), z3 = W3·G u is read off the plant's own states: the polynomial
    part of W3 acts on y and its derivatives, y⁽ʲ⁾ = C Aʲ x + C Aʲ⁻¹ B u, which the
    plant's relative degree keeps free of derivatives of u, and the strictly proper rest
    of W3 is a block of its own driven by y.  The integrator then appears once, never as
    a second, marginal copy that only rounding cancels (whether ``minreal`` removes it
    depends on the BLAS kernel, and a copy left in makes the closed loop's H∞ norm
    infinite).  Otherwise (the regularised plant given to SLICOT) W3·G is formed as one
    proper block; a duplicated stable pole is harmless and ``minreal`` removes it.
    Either way the paper's plant and weights give 5 states.

    Parameters
    ----------
    G : control.TransferFunction or control.StateSpace
        SISO continuous-time plant (use :func:`~auvlib.control.plant.regularise` first
        if it has jω-axis poles and P is meant for SLICOT).
    weights : Weights
        From :func:`~auvlib.control.weights.make_weights`.
    minimal : bool, optional
        Return a minimal realisation (default).
    input_disturbance : float, optional
        If nonzero, a second exogenous input ``d`` (scaled by this factor)
        is added to the fin angle before the plant (a fin bias or pitching
        moment).  The map w → z then also contains GS and KS·G, so the
        controller can no longer cancel the plant's slow pole (beyond the
        paper, which uses ``0``).

    Returns
    -------
    control.StateSpace
        Inputs ``[w, u]`` (``[w, d, u]`` with an input disturbance), outputs
        ``[z1, z2, z3, e]`` (z3 omitted when W3 = 0); one measurement and one
        control, the last input/output.

    Raises
    ------
    PlantError
        If ``G`` is not a SISO continuous-time proper plant.
    WeightError
        If W3 is improper by more than the plant's relative degree.

    Examples
    --------
    >>> from auvlib.base import depth_plant
    >>> from auvlib.control import make_weights, mixed_sensitivity_plant, regularise
    >>> G_eps, _ = regularise(depth_plant(), warn=False)
    >>> P = mixed_sensitivity_plant(G_eps, make_weights())
    >>> P.nstates, P.input_labels, P.output_labels
    (5, ['w', 'u'], ['z1', 'z2', 'z3', 'e'])

    On the exact plant the integrator is shared, so the realisation is minimal
    without reduction:

    >>> mixed_sensitivity_plant(depth_plant(), make_weights(), minimal=False).nstates
    5
    """
    return _mixed_sensitivity_plant(G, weights, _weight_realisations(weights), minimal, input_disturbance)


def _weight_realisations(weights: Weights):
    """``(ss(W1), ss(W2))``: computed once by a caller that builds P on two plants (``prepare``)."""
    return ct.ss(weights.W1), ct.ss(weights.W2)


def _mixed_sensitivity_plant(G, weights: Weights, realised, minimal: bool = True, input_disturbance: float = 0.0):
    G = check_plant(G)
    rd = relative_degree(G)
    W3num = np.trim_zeros(np.atleast_1d(weights.W3.num[0][0]), "f")
    W3den = np.atleast_1d(weights.W3.den[0][0])
    if len(W3num) - len(W3den) > rd:
        from ..base.errors import WeightError

        raise WeightError(
            f"W3: improper by {len(W3num) - len(W3den)}, more than the plant's relative degree {rd}, "
            "so W3·G is improper"
        )
    use_w3 = W3num.size > 0
    Gs = ct.ss(G)
    W1s, W2s = realised
    blocks = [Gs, W1s, W2s]
    if use_w3:
        shared = jomega_axis_poles(G).size > 0
        if shared:
            q, rem = np.polydiv(W3num, W3den)  # W3 = q(s) + rem(s)/W3den(s)
            rem = np.trim_zeros(np.atleast_1d(rem), "f")
            if rem.size and np.any(rem != 0):
                blocks.append(ct.ss(ct.tf(rem, W3den)))
        else:
            blocks.append(ct.ss(ct.tf(np.polymul(W3num, G.num[0][0]), np.polymul(W3den, G.den[0][0]))))
    n = [b.nstates for b in blocks]
    N = sum(n)
    off = np.cumsum([0, *n])
    A = np.zeros((N, N))
    B = np.zeros((N, 2))
    nz = 3 if use_w3 else 2
    C = np.zeros((nz + 1, N))
    D = np.zeros((nz + 1, 2))
    for i, b in enumerate(blocks):
        A[off[i] : off[i + 1], off[i] : off[i + 1]] = b.A
    iG, i1, i2 = slice(off[0], off[1]), slice(off[1], off[2]), slice(off[2], off[3])
    # plant and W2 are driven by u; W1 by e = w - G u
    B[iG, 1:2] = Gs.B
    B[i2, 1:2] = W2s.B
    A[i1, iG] = -W1s.B @ Gs.C
    B[i1, 0:1] = W1s.B
    B[i1, 1:2] = -W1s.B @ Gs.D
    C[0, iG] = (-W1s.D @ Gs.C).ravel()
    C[0, i1] = W1s.C.ravel()
    D[0] = [W1s.D[0, 0], -W1s.D[0, 0] * Gs.D[0, 0]]
    C[1, i2] = W2s.C.ravel()
    D[1, 1] = W2s.D[0, 0]
    if use_w3 and not shared:
        i3 = slice(off[3], off[4])
        B[i3, 1:2] = blocks[3].B
        C[2, i3] = blocks[3].C.ravel()
        D[2, 1] = blocks[3].D[0, 0]
    elif use_w3:
        Ag, Bg, Cg, Dg = (np.asarray(M, float) for M in (Gs.A, Gs.B, Gs.C, Gs.D))
        # polynomial part: sum_j q_j y^(j), y^(j) = Cg Ag^j x + Cg Ag^(j-1) Bg u (j >= 1)
        row, CAj = Dg[0, 0] * q[-1], Cg.copy()
        c3 = q[-1] * Cg
        for j in range(1, q.size):
            row += q[-1 - j] * (CAj @ Bg).item()
            CAj = CAj @ Ag
            c3 = c3 + q[-1 - j] * CAj
        C[2, iG] = c3.ravel()
        D[2, 1] = row
        if len(blocks) > 3:  # strictly proper rest of W3, driven by y = Cg x + Dg u
            R, i3 = blocks[3], slice(off[3], off[4])
            A[i3, iG] = R.B @ Cg
            B[i3, 1:2] = R.B @ Dg
            C[2, i3] = R.C.ravel()
    C[-1, iG] = -Gs.C.ravel()
    D[-1] = [1.0, -Gs.D[0, 0]]
    outputs = ["z1", "z2", "z3", "e"] if use_w3 else ["z1", "z2", "e"]
    inputs = ["w", "u"]
    if input_disturbance:
        # d acts like u on everything except the control weight W2
        bd, dd = B[:, 1:2].copy(), D[:, 1:2].copy()
        bd[i2], dd[1] = 0.0, 0.0
        B = np.hstack([B[:, :1], float(input_disturbance) * bd, B[:, 1:]])
        D = np.hstack([D[:, :1], float(input_disturbance) * dd, D[:, 1:]])
        inputs = ["w", "d", "u"]
    P = ct.ss(A, B, C, D, inputs=inputs, outputs=outputs)
    if minimal:
        P = ct.minreal(P, verbose=False)
        P = ct.ss(P.A, P.B, P.C, P.D, inputs=inputs, outputs=outputs)
    return P
