"""Analysis of a designed loop: sensitivity peaks, step metrics, reduction.

All functions take the plant ``G`` and controller ``K`` as python-control
objects, with the loop convention of :mod:`auvlib.control.loops` (e = r − z, u = K e).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import control as ct
import numpy as np
import scipy.linalg as la

from ..base.model import depth_plane_ss
from .loops import loop_functions
from .norms import freqresp_matrix, hinf_norm
from .step import SETTLING_BAND, peak_magnitude, step_response_metrics


def sensitivity_peak(G, K):
    """‖S‖∞, the peak of the sensitivity over frequency, and where it occurs (Figs 6–7).

    S = 1/(1 + G K) of eq. 15, its norm by :func:`~auvlib.control.norms.hinf_norm`.

    Parameters
    ----------
    G : control.TransferFunction or control.StateSpace
        SISO plant.
    K : control.TransferFunction or control.StateSpace
        SISO controller, u = K (r − z).

    Returns
    -------
    (float, float)
        ``(‖S‖∞, ω_peak)``, ω_peak in rad/s; ``(inf, nan)`` for an unstable loop.

    Examples
    --------
    >>> import control as ct
    >>> from auvlib.base import depth_plant
    >>> from auvlib.control import sensitivity_peak
    >>> sensitivity_peak(depth_plant(), ct.tf([0.1], [1.0]))  # a proportional controller
    (4.82, 0.776)
    """
    return hinf_norm(loop_functions(G, K).S)


def loop_peaks(G, K) -> dict:
    """H∞ norms and peak frequencies of S, T, KS and GS.

    Parameters
    ----------
    G, K : control.TransferFunction or control.StateSpace
        SISO plant and controller.

    Returns
    -------
    dict
        ``"S"``, ``"T"``, ``"KS"``, ``"GS"`` → ``(norm, ω_peak)``.
    """
    L = loop_functions(G, K)
    out = {}
    for name in ("S", "T", "KS", "GS"):
        v, w = hinf_norm(getattr(L, name))
        out[name] = (v, w)
    return out


def singular_values(sys, omega) -> np.ndarray:
    """Singular values of ``sys(jω)``, shape (len(ω), min(p, m)) (Fig. 8).

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous-time system.
    omega : array_like
        Frequencies (rad/s).

    Returns
    -------
    numpy.ndarray
        Singular values, largest first in each row.

    Examples
    --------
    >>> from auvlib.control import second_order, singular_values
    >>> singular_values(second_order(wn=1.0, zeta=0.1), [0.0, 1.0])
    array([[1.],
           [5.]])
    """
    return np.linalg.svd(freqresp_matrix(sys, omega), compute_uv=False)


def magnitude(sys, omega) -> np.ndarray:
    """Magnitude ``abs(sys(jω))`` of a SISO system on a frequency grid (a Bode plot's curve).

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        SISO continuous-time system.
    omega : array_like
        Frequencies (rad/s).

    Returns
    -------
    numpy.ndarray
        The magnitudes (absolute, not in dB).

    Examples
    --------
    >>> from auvlib.control import magnitude, second_order
    >>> magnitude(second_order(wn=1.0, zeta=0.1), [0.0, 1.0])
    array([1., 5.])
    """
    return np.abs(freqresp_matrix(sys, omega)[:, 0, 0])


@dataclass(frozen=True)
class StepMetrics:
    """Unit-step metrics of the depth loop.

    Returned by :func:`~auvlib.control.analysis.step_metrics`.

    Parameters
    ----------
    overshoot, settling_time, rise_time, final_value, peak_control : float
        As the attributes.

    Attributes
    ----------
    overshoot : float
        Percent above the final reference (0 if none).
    settling_time : float
        Last time (s) the response is outside ±2 % of the reference
        (``inf`` if it has not settled by the end of the horizon).
    rise_time : float
        10 %–90 % rise time (s), ``nan`` if 90 % is never reached.
    final_value : float
        Response at the end of the horizon (e.g. 30 s), in m per m.
    peak_control : float
        Largest ``abs(u)`` over the horizon (fin angle, rad per m of step).

    Examples
    --------
    >>> from auvlib.control import StepMetrics
    >>> StepMetrics(2.0, 4.5, 1.2, 1.0, 0.3).asdict()["settling_time"]
    4.5
    """

    overshoot: float
    settling_time: float
    rise_time: float
    final_value: float
    peak_control: float

    def asdict(self) -> dict:
        """The metrics as a dict, field name → value."""
        return asdict(self)


def step_metrics(t, y, u=None, reference: float = 1.0, band: float = SETTLING_BAND) -> StepMetrics:
    """Metrics of a step response ``y(t)`` (and control ``u(t)``) to ``reference``.

    The definitions of :func:`auvlib.control.step.step_response_metrics` (a step from rest at 0:
    overshoot above r in percent of ``|r|``, settling to ±``band``·``|r|``, 10–90 % rise time), with
    ``nonfinite="compare"``: a NaN sample is compared as it is (it never counts as outside the band).

    Parameters
    ----------
    t, y : array_like (T,)
        Time grid (s) and response.
    u : array_like (T,), optional
        Control signal; ``peak_control`` is NaN without it.
    reference : float
        Final reference r (e.g. 1 m for a unit step).
    band : float
        Settling band, a fraction of ``|r|``.

    Returns
    -------
    StepMetrics
        Overshoot (%), settling time (s), 10–90 % rise time (s), final value and
        peak control.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.control import step_metrics
    >>> t = np.linspace(0.0, 10.0, 1001)
    >>> m = step_metrics(t, 1.0 - np.exp(-t))  # first order, time constant 1 s
    >>> m.overshoot, m.settling_time, m.rise_time
    (0.0, 3.92, 2.2)
    """
    m = step_response_metrics(np.asarray(t, float), np.asarray(y, float), float(reference), band, "compare")
    pu = float(peak_magnitude(u)) if u is not None else float("nan")
    return StepMetrics(
        float(m["overshoot"]), float(m["settling_time"]), float(m["rise_time"]), float(m["final_value"]), pu
    )


def closed_loop_step(
    K, plant_ss: ct.StateSpace | None = None, t_final: float = 30.0, n: int = 3001, amplitude: float = 1.0
):
    """Step in the depth reference through the loop of eq. 15.

    Parameters
    ----------
    K : control.StateSpace
        Controller, u = K (r − z).
    plant_ss : control.StateSpace, optional
        Depth-plane model with outputs ``[z, θ]``; default
        :func:`auvlib.base.model.depth_plane_ss` (the design plant).
    t_final : float, optional
        Horizon (s).
    n : int, optional
        Number of samples; the response is exact at the samples (zero-order hold of a
        constant reference).
    amplitude : float, optional
        Step size in metres.

    Returns
    -------
    dict
        ``t`` (s), ``z`` (m), ``theta`` (rad), ``u`` (rad, fin angle).

    Examples
    --------
    >>> from auvlib.control import closed_loop_step, hinf_design
    >>> s = closed_loop_step(hinf_design().K, n=301)
    >>> sorted(s), s["z"].shape
    (['t', 'theta', 'u', 'z'], (301,))
    >>> float(s["z"][-1])  # depth after 30 s, per m of step (Fig. 4)
    0.93
    """
    Gp = depth_plane_ss() if plant_ss is None else plant_ss
    A, B, C = np.asarray(Gp.A), np.asarray(Gp.B), np.asarray(Gp.C)
    Ak, Bk, Ck, Dk = (np.atleast_2d(np.asarray(M, float)) for M in (K.A, K.B, K.C, K.D))
    cz, cth = C[0:1], C[1:2]
    nk = Ak.shape[0]
    # x = [plant, controller]; u = Ck xk + Dk (r - cz x)
    Acl = np.block([[A - B @ Dk @ cz, B @ Ck], [-Bk @ cz, Ak]])
    Bcl = np.vstack([B @ Dk, Bk])
    Ccl = np.vstack(
        [np.hstack([cz, np.zeros((1, nk))]), np.hstack([cth, np.zeros((1, nk))]), np.hstack([-Dk @ cz, Ck])]
    )
    Dcl = np.vstack([[0.0], [0.0], Dk])
    t = np.linspace(0.0, t_final, n)
    resp = ct.forced_response(ct.ss(Acl, Bcl, Ccl, Dcl), t, amplitude * np.ones_like(t))
    y = np.atleast_2d(resp.outputs)
    return {"t": t, "z": y[0], "theta": y[1], "u": y[2]}


#: Methods of :func:`~auvlib.control.analysis.reduce_controller`.
REDUCTION_METHODS = ("balanced-truncation", "balanced-residualisation", "modal-residualisation")


def reduce_controller(K: ct.StateSpace, order: int, method: str = "balanced-truncation") -> ct.StateSpace:
    """Reduce a stable controller to ``order`` states.

    The paper reports a fourth-order H∞ controller (Section 6) where the central
    controller has five states; this reduces the central one to compare.

    Parameters
    ----------
    K : control.StateSpace
        Stable controller.
    order : int
        Number of states kept.
    method : str, optional
        ``"balanced-truncation"`` (error ‖K − K_r‖∞ at most twice the sum of
        the discarded Hankel singular values), ``"balanced-residualisation"``
        (singular perturbation in balanced coordinates: the DC gain is kept) or
        ``"modal-residualisation"`` (the fastest modes are set to steady
        state: what remains of the paper's "fourth-order controller" once the
        fast pole of a near-optimal γ (it moves out as γ → γ_opt) is removed).

    Returns
    -------
    control.StateSpace
        The reduced controller.

    Raises
    ------
    ValueError
        For an unknown ``method``; for ``"modal-residualisation"`` also an ``order``
        outside 0 … n − 1 or one that would split a complex pole pair.

    Examples
    --------
    >>> from auvlib.control import (
    ...     hinf_design,
    ...     loop_functions,
    ...     reduce_controller,
    ...     stability_decision,
    ... )
    >>> d = hinf_design()
    >>> K4 = reduce_controller(d.K, 4, "modal-residualisation")
    >>> K4.nstates, stability_decision(loop_functions(d.plant, K4).A)
    (4, 'yes')
    """
    if method not in REDUCTION_METHODS:
        raise ValueError(f"method: must be one of {REDUCTION_METHODS}, got {method!r}")
    if method == "balanced-truncation":
        return ct.balred(K, order, method="truncate")
    if method == "balanced-residualisation":
        return ct.balred(K, order, method="matchdc")
    A, B, C, D = (np.asarray(M, float) for M in (K.A, K.B, K.C, K.D))
    mags = np.sort(np.abs(np.linalg.eigvals(A)))
    if not 0 <= order < A.shape[0]:
        raise ValueError(f"order: must be between 0 and {A.shape[0] - 1}, got {order}")
    if order and np.isclose(mags[order - 1], mags[order]):
        raise ValueError(f"order: {order} would split a complex pole pair")
    cut = 0.5 * (mags[order - 1] + mags[order]) if order else 0.0
    T, Z, k = la.schur(A, output="real", sort=lambda x, y: abs(x + 1j * y) < cut)
    A2, B2, C2 = Z.T @ A @ Z, Z.T @ B, C @ Z
    # decouple slow and fast blocks (A2 is block upper triangular)
    X = la.solve_sylvester(A2[:k, :k], -A2[k:, k:], -A2[:k, k:])
    Tm = np.eye(A.shape[0])
    Tm[:k, k:] = X
    Ti = np.linalg.inv(Tm)
    A3, B3, C3 = Ti @ A2 @ Tm, Ti @ B2, C2 @ Tm
    a22, b2, c2 = A3[k:, k:], B3[k:], C3[:, k:]
    return ct.ss(A3[:k, :k], B3[:k], C3[:, :k], D - c2 @ np.linalg.solve(a22, b2))


def hankel_singular_values(K: ct.StateSpace) -> np.ndarray:
    """Hankel singular values of a stable system, largest first.

    The error bound of balanced truncation: discarding states of Hankel singular values
    σ_k+1, … changes the system by at most twice their sum in the H∞ norm.

    Parameters
    ----------
    K : control.StateSpace
        Stable system (e.g. a controller).

    Returns
    -------
    numpy.ndarray
        One value per state, in decreasing order.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.control import hankel_singular_values, hinf_design
    >>> hsv = hankel_singular_values(hinf_design().K)
    >>> hsv.shape, bool(np.all(np.diff(hsv) < 0))
    ((5,), True)
    """
    return np.asarray(ct.hsvd(K), float)


def step_table(steps: dict, reference: float = 1.0):
    """Step metrics of several loops as the book shows them (Figs 4, 9, 10 and the designs).

    Parameters
    ----------
    steps : dict
        Label → response as returned by :func:`~auvlib.control.analysis.closed_loop_step` or
        :func:`auvlib.control.simulate.simulate_loop` (keys ``t``, ``z``, ``u``).
    reference : float, optional
        Step size (m).

    Returns
    -------
    pandas.DataFrame
        ``Controller``, ``Overshoot (%)``, ``2 % settling (s)`` ("not settled" when the
        response leaves the band at the end), ``z at the end (m)``, ``Peak |δs| (°)``;
        digits from :func:`~auvlib.base.digits.shown`.

    Examples
    --------
    >>> from auvlib.control import closed_loop_step, hinf_design, step_table
    >>> table = step_table({"H∞": closed_loop_step(hinf_design().K, n=301)})
    >>> table.loc[0, "z at the end (m)"], table.loc[0, "2 % settling (s)"]
    ('0.9338', 'not settled')
    """
    import pandas as pd

    from ..base.digits import shown

    rows = []
    for label, s in steps.items():
        m = step_metrics(s["t"], s["z"], s["u"], reference=reference)
        rows.append(
            {
                "Controller": label,
                "Overshoot (%)": shown(m.overshoot),
                "2 % settling (s)": "not settled" if np.isinf(m.settling_time) else shown(m.settling_time),
                "z at the end (m)": shown(m.final_value),
                "Peak |δs| (°)": shown(np.degrees(m.peak_control)),
            }
        )
    return pd.DataFrame(rows)
