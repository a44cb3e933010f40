"""The LMI core of the mixed H2/H∞ synthesis (paper Section 6).

:func:`~auvlib.control.lmi.lmi_synthesis` solves the multi-objective LMIs of Scherer, Gahinet & Chilali
(1997) on a generalised plant, accepting a solve only after the closed-loop norms of
its controller are recomputed and found within the LMI bounds.  The method, the
disturbance-feedforward reduction and the measures that make the LMIs reach the
Riccati optima on this plant are described in :mod:`auvlib.control.mixed`; the cvxpy
problems of each pass are built in ``auvlib.control.lmi_passes``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import control as ct
import numpy as np
import scipy.linalg as la

from ..base.errors import ParameterError, WeightError
from .lmi_passes import (
    _df_controller,
    _df_pass,
    _full_controller,
    _full_pass,
    _psd_sqrt,
    _recentre_full,
)
from .norms import h2_norm, hinf_norm, is_stable
from .synthesis import InfeasibleError, SynthesisError

#: Allowed relative excess of a recomputed norm over its LMI bound.
BOUND_RTOL = 1e-3


#: Largest number of LMI solves (first solve plus re-centring passes).
MAX_PASSES = 4


#: Re-centring stops when a pass improves the objective by less than this (relative).
PASS_RTOL = 1e-7


#: Default radius ρ (rad/s) of the closed-loop pole disk ``|s| <= ρ``.  Ten times
#: the fastest controller pole of the Riccati H∞ design at 1.005 γ_opt; it
#: changes γ_opt and the H2 optimum by < 1e-6 relative (see :mod:`auvlib.control.mixed`).
DEFAULT_POLE_BOUND = 1e3


_INFEASIBLE = ("infeasible", "infeasible_inaccurate")


# --------------------------------------------------------------------------- #
# argument checks
# --------------------------------------------------------------------------- #
# --------------------------------------------------------------------------- #
# LMI core
# --------------------------------------------------------------------------- #
__all__ = [
    "BOUND_RTOL",
    "DEFAULT_POLE_BOUND",
    "LMIResult",
    "closed_loop_norms",
    "has_df_structure",
    "lmi_synthesis",
]


@dataclass
class LMIResult:
    """Outcome of :func:`~auvlib.control.lmi.lmi_synthesis`.

    Parameters
    ----------
    K, gamma, nu, hinf_norm, h2_norm, objective_value, formulation, status
        As the attributes.
    passes, solve_time, cond, pole_bound
        As the attributes.

    Attributes
    ----------
    K : control.StateSpace
        Controller u = K y in the original signals of P.
    gamma : float or None
        LMI bound γ on ‖T∞‖∞ (``sqrt(g)``); None without an H∞ channel.
    nu : float or None
        LMI bound ν on ‖T2‖2 (``sqrt(tr Q)``); None without an H2 channel.
    hinf_norm, h2_norm : float or None
        The same norms recomputed with :mod:`auvlib.control.norms` for K on P.
    objective_value : float
        Optimal value of the LMI objective (in g, q).
    formulation : str
        ``"df"``, ``"full"`` or ``"plain"`` (what was actually solved).
    status : str
        cvxpy status of the accepted solve.
    passes : list of dict
        Status, objective, acceptance and wall time of every solve.
    solve_time : float
        Total wall time of the solves and checks (s).
    cond : float
        Condition number of the Lyapunov variable(s) of the accepted solve,
        in the coordinates it was solved in (ill-conditioned: print only its decade).
    pole_bound : float or None
        Radius of the closed-loop pole disk actually imposed.

    Examples
    --------
    >>> from auvlib.control import lmi_synthesis, prepare
    >>> r = lmi_synthesis(prepare()[2], [0, 1, 2], [])  # pure H∞ on all of eq. 17
    >>> r.formulation, r.pole_bound, r.nu is None, r.K.nstates
    ('df', 1000.0, True, 5)
    >>> r.hinf_norm <= r.gamma * (1 + 1e-3)  # the bound holds for the recomputed norm
    True
    """

    K: ct.StateSpace
    gamma: float | None
    nu: float | None
    hinf_norm: float | None
    h2_norm: float | None
    objective_value: float
    formulation: str
    status: str
    passes: list = field(default_factory=list)
    solve_time: float = 0.0
    cond: float = float("nan")
    pole_bound: float | None = None


def _split(P, hinf_rows, h2_rows):
    A, B, C, D = (np.asarray(M, float) for M in (P.A, P.B, P.C, P.D))
    nw = B.shape[1] - 1
    hinf_rows, h2_rows = list(hinf_rows), list(h2_rows)
    d = {
        "A": A,
        "Bw": B[:, :nw],
        "Bu": B[:, nw:],
        "Cy": C[-1:],
        "Dyw": D[-1:, :nw],
        "Dyu": D[-1:, nw:],
        "Ci": C[hinf_rows],
        "Diw": D[hinf_rows][:, :nw],
        "Diu": D[hinf_rows][:, nw:],
        "Ch": C[h2_rows],
        "Dhw": D[h2_rows][:, :nw],
        "Dhu": D[h2_rows][:, nw:],
    }
    if np.any(d["Dyu"] != 0):
        raise SynthesisError("P: D_yu must be zero (strictly proper plant)")
    return d


def has_df_structure(P) -> bool:
    """True if P has the disturbance-feedforward structure (see :mod:`auvlib.control.mixed`).

    ``D_yw`` square and invertible and ``A − B_w D_yw⁻¹ C_y`` Hurwitz; then
    the output-feedback problem is equivalent to the full-information one.  The
    mixed-sensitivity plant of eq. 17 has it: ``e = r − G u`` gives ``D_yw = 1``, and
    ``A − B_w C_y`` has the (stable) poles of the regularised plant and of W1.

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant, control last input, measurement last output.

    Returns
    -------
    bool
        Whether the ``"df"`` formulation of :func:`~auvlib.control.lmi.lmi_synthesis`
        applies.

    Raises
    ------
    SynthesisError
        If ``D_yu`` is not zero (the plant is not strictly proper).

    Examples
    --------
    >>> from auvlib.control import has_df_structure, prepare
    >>> has_df_structure(prepare()[2])
    True
    """
    d = _split(P, [], [])
    Dyw = d["Dyw"]
    if Dyw.shape[0] != Dyw.shape[1] or np.linalg.cond(Dyw) > 1e8:
        return False
    Af = d["A"] - d["Bw"] @ np.linalg.solve(Dyw, d["Cy"])
    return bool(Af.size == 0 or np.max(np.linalg.eigvals(Af).real) < 0)


def _h2_feedthrough(d, h2_names):
    """How the H2 feedthrough constraint ``D_hw + D_hu F_w = 0`` restricts F_w = D_K D_yw.

    Returns ``("free", None, None)``, ``("fixed", F0, None)`` or
    ``("affine", F0, Z)`` with ``F_w = F0 + Z θ``.

    Raises
    ------
    WeightError
        If an H2 output has a feedthrough from w that no D_K can cancel
        (‖T2‖2 = ∞ for every controller, e.g. z1 with a biproper W1).
    """
    Dhw, Dhu = d["Dhw"], d["Dhu"]
    nu, nw = Dhu.shape[1], Dhw.shape[1]
    if not np.any(Dhu):
        bad = [n for n, row in zip(h2_names, Dhw, strict=True) if np.any(row)]
        if bad:
            raise WeightError(
                f"h2_channels: {bad} have a feedthrough from r that no controller "
                "can remove (‖T2‖2 = ∞); use a strictly proper weight or drop them"
            )
        return "free", None, None
    F0, *_ = np.linalg.lstsq(Dhu, -Dhw, rcond=None)
    if np.linalg.norm(Dhu @ F0 + Dhw) > 1e-12 * (1.0 + np.linalg.norm(Dhw)):
        raise WeightError(
            "h2_channels: the H2 channel has a feedthrough from r that no controller can remove (‖T2‖2 = ∞)"
        )
    if not np.any(Dhw):
        F0 = np.zeros((nu, nw))
    Z = la.null_space(Dhu)
    if Z.size == 0:
        return "fixed", F0, None
    return "affine", F0, Z


def _u_scale(d) -> float:
    Du = np.vstack([d["Diu"], d["Dhu"]])
    s = np.linalg.norm(Du, 2) if Du.size else 0.0
    return 1.0 / s if s > 0 else 1.0


def _transform(d, T, su):
    """Data of P in state coordinates x = T x̃ and with u = su·ũ."""
    Ti = np.linalg.inv(T)
    e = dict(d)
    e["A"] = Ti @ d["A"] @ T
    e["Bw"] = Ti @ d["Bw"]
    e["Bu"] = Ti @ d["Bu"] * su
    for k in ("Cy", "Ci", "Ch"):
        e[k] = d[k] @ T
    e["Diu"] = d["Diu"] * su
    e["Dhu"] = d["Dhu"] * su
    return e


def closed_loop_norms(P, K, hinf_rows, h2_rows):
    """H∞ norm of the H∞ channel and H2 norm of the H2 channel of ``lft(P, K)``.

    Feedthrough entries of the H2 channel below 1e-12 in magnitude (rounding
    in the LFT when D_K is forced to zero) are set to zero before
    :func:`auvlib.control.norms.h2_norm`, which returns ∞ for any nonzero D.

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant.
    K : control.StateSpace
        Controller.
    hinf_rows, h2_rows : sequence of int
        Output rows of P in each channel (may be empty).

    Returns
    -------
    (float or None, float or None, bool)
        ``(‖T∞‖∞, ‖T2‖2, closed loop stable)``; a norm is None for an empty
        channel and ∞ for an unstable loop.

    Examples
    --------
    The LQG controller's two norm on all of eq. 17, with its ∞-norm:

    >>> from auvlib.control import closed_loop_norms, h2_design
    >>> d = h2_design()
    >>> closed_loop_norms(d.P, d.K, [0, 1, 2], [0, 1, 2])
    (1.394, 2.732, True)
    """
    cl = P.lft(K, 1, 1)
    stable = bool(is_stable(cl))
    ninf = n2 = None
    if len(hinf_rows):
        ninf = hinf_norm(cl[list(hinf_rows), :])[0] if stable else math.inf
    if len(h2_rows):
        sub = cl[list(h2_rows), :]
        D = np.asarray(sub.D, float).copy()
        D[np.abs(D) < 1e-12] = 0.0
        n2 = h2_norm(ct.ss(sub.A, sub.B, sub.C, D)) if stable else math.inf
    return ninf, n2, stable


def _within(val, bound):
    return bound is None or (val is not None and val <= bound * (1.0 + BOUND_RTOL))


def _bound_infeasible(P, hinf_rows, gamma_bound, formulation, pole_bound) -> bool:
    """After a failed solve with a γ bound: is the bound below the channel's H∞ optimum?

    Clarabel sometimes reports a numerical error instead of infeasibility
    when the bound is below the optimum; the pure H∞ problem settles it.
    """
    if gamma_bound is None or not hinf_rows:
        return False
    try:
        r = lmi_synthesis(P, hinf_rows, [], "weighted", 1.0, 1.0, None, formulation, pole_bound)
    except SynthesisError:
        return False
    return r.gamma > gamma_bound


def _formulation(P, d, formulation, pole_bound):
    """The formulation, the pole bound and the pole disk ρ of a call (``"auto"`` resolved).

    The D_F form needs D_yw invertible and A − B_w D_yw⁻¹ C_y Hurwitz (:func:`has_df_structure`);
    its pole disk must contain those poles, which stay closed-loop poles.
    """
    df = has_df_structure(P)
    if formulation == "auto":
        formulation = "df" if df else "full"
    if formulation == "df" and not df:
        raise SynthesisError("formulation: 'df' needs D_yw invertible and A − B_w D_yw⁻¹ C_y Hurwitz")
    if pole_bound == "auto":
        pole_bound = DEFAULT_POLE_BOUND if formulation == "df" else None
    rho = None if formulation == "plain" else pole_bound
    if formulation == "df" and rho is not None:
        Af = d["A"] - d["Bw"] @ np.linalg.solve(d["Dyw"], d["Cy"])
        fastest = float(np.max(np.abs(np.linalg.eigvals(Af)))) if Af.size else 0.0
        if fastest >= rho:
            raise ParameterError(
                f"pole_bound: {rho:g} rad/s must exceed {fastest:.4g} rad/s, the "
                "fastest plant/W1 pole (these stay closed-loop poles)"
            )
    return formulation, pole_bound, rho


def _checked_candidate(P, e, sol, su, T, formulation, hinf_rows, h2_rows):
    """The controller of one LMI solve, kept only if its closed loop meets the solve's bounds.

    The loop is closed on ``P`` itself (not on the scaled plant the solve saw), so a
    controller whose back-substitution lost accuracy is refused here. ``None`` when the
    loop is unstable, a norm exceeds its bound, or the controller cannot be formed.
    """
    try:
        K = (_df_controller if formulation == "df" else _full_controller)(e, sol, su, T)
        gam = None if sol["g"] is None else math.sqrt(max(sol["g"], 0.0))
        nu = None if sol["q"] is None else math.sqrt(max(sol["q"], 0.0))
        ninf, n2, stable = closed_loop_norms(P, K, hinf_rows, h2_rows)
        ok = stable and _within(ninf, gam) and _within(n2, nu)
    except (np.linalg.LinAlgError, ValueError):
        return None
    if not ok:
        return None
    cond = np.linalg.cond(sol["Y"]) if formulation == "df" else max(np.linalg.cond(sol["X"]), np.linalg.cond(sol["Y"]))
    return {"obj": sol["obj"], "K": K, "gamma": gam, "nu": nu, "hinf": ninf, "h2": n2, "cond": float(cond)}


def lmi_synthesis(
    P,
    hinf_rows,
    h2_rows,
    objective="weighted",
    alpha=1.0,
    beta=1.0,
    gamma_bound=None,
    formulation="auto",
    pole_bound="auto",
    h2_names=None,
) -> LMIResult:
    """Solve the multi-objective LMI problem of SGC97 on a generalised plant.

    Scherer, Gahinet & Chilali (1997): one Lyapunov matrix for both channels, the H∞
    channel bounded by γ (bounded-real lemma), the H2 channel by ν; the LMIs, the
    disturbance-feedforward reduction, the pole disk, the scaling and the re-centring
    passes are described in :mod:`auvlib.control.mixed`.  Up to ``MAX_PASSES`` solves;
    each solve's controller is accepted only if its recomputed norms
    (:func:`~auvlib.control.lmi.closed_loop_norms`) lie within the LMI bounds (relative
    slack ``BOUND_RTOL``, 1e-3) with a stable loop, and the best accepted solve is
    returned.

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant; inputs ``[w…, u]`` (one control, last), outputs
        ``[z…, y]`` (one measurement, last), ``D_yu = 0``, no jω-axis poles.
    hinf_rows, h2_rows : sequence of int
        Rows of P's performance outputs forming the H∞ and H2 channels.
    objective : {"weighted", "min_h2"}, optional
        As in :func:`~auvlib.control.mixed.mixed_design` (validated by the caller,
        :func:`~auvlib.base.design_checks.check_mixed_arguments`).
    alpha, beta : float, optional
        As in :func:`~auvlib.control.mixed.mixed_design`.
    gamma_bound : float, optional
        As in :func:`~auvlib.control.mixed.mixed_design`.
    formulation : {"auto", "df", "full", "plain"}, optional
        ``"auto"``: ``"df"`` when :func:`~auvlib.control.lmi.has_df_structure` holds, else
        ``"full"``.  ``"plain"``: SGC97 as published — one solve, no
        scaling, no re-centring, no pole disk (to document the stall).
    pole_bound : float, None or "auto", optional
        As in :func:`~auvlib.control.mixed.mixed_design`; ignored by ``"plain"``.
    h2_names : sequence of str, optional
        Names of the H2 rows, for error messages.

    Returns
    -------
    LMIResult
        The controller, the LMI bounds and the recomputed norms.

    Raises
    ------
    ParameterError
        ``pole_bound`` not above the fastest plant/W1 pole (DF formulation).
    InfeasibleError
        The LMIs are infeasible (e.g. ``gamma_bound`` below the optimum).
    SynthesisError
        ``formulation="df"`` for a plant without that structure, ``D_yu ≠ 0``, a
        solver failure, or no solve produced a controller meeting its bounds.
    WeightError
        An H2 output has an irremovable feedthrough.

    Examples
    --------
    The pure H∞ problem reaches the Riccati optimum of Section 5:

    >>> from auvlib.control import hinf_gamma_opt, lmi_synthesis, prepare
    >>> P = prepare()[2]
    >>> r = lmi_synthesis(P, [0, 1, 2], [])
    >>> r.formulation, abs(r.gamma / hinf_gamma_opt(P) - 1) < 1e-3
    ('df', True)

    A bound below that optimum has no controller:

    >>> lmi_synthesis(P, [0, 1, 2], [1, 2], "min_h2", gamma_bound=0.8)
    Traceback (most recent call last):
    ...
    auvlib.control.synthesis.InfeasibleError: gamma_bound: no controller achieves ‖T∞‖∞ ≤
    0.8 (LMIs infeasible)
    """
    spec = (objective, alpha, beta, gamma_bound)
    hinf_rows, h2_rows = list(hinf_rows), list(h2_rows)
    d = _split(P, hinf_rows, h2_rows)
    hinf, h2 = bool(hinf_rows), bool(h2_rows)
    names = list(h2_names) if h2_names is not None else [f"row {r}" for r in h2_rows]
    ft = _h2_feedthrough(d, names) if h2 else ("free", None, None)
    formulation, pole_bound, rho = _formulation(P, d, formulation, pole_bound)
    plain = formulation == "plain"
    su = 1.0 if plain else _u_scale(d)
    n = d["A"].shape[0]
    T = np.eye(n)
    passes, best, prev = [], None, None
    t_all = time.perf_counter()
    for k in range(1 if plain else MAX_PASSES):
        e = _transform(d, T, su)
        t0 = time.perf_counter()
        if formulation == "df":
            status, sol = _df_pass(e, spec, hinf, h2, ft, rho)
        else:
            status, sol = _full_pass(e, spec, hinf, h2, ft, rho)
        rec = {"status": status, "objective": None if sol is None else sol["obj"], "accepted": False}
        passes.append(rec)
        if sol is None:
            rec["time"] = time.perf_counter() - t0
            if k == 0 and (
                status in _INFEASIBLE or _bound_infeasible(P, hinf_rows, gamma_bound, formulation, pole_bound)
            ):
                raise InfeasibleError(
                    f"gamma_bound: no controller achieves ‖T∞‖∞ ≤ {gamma_bound:.6g} (LMIs infeasible)"
                    if gamma_bound is not None
                    else "LMIs infeasible: no stabilising controller"
                )
            break
        candidate = _checked_candidate(P, e, sol, su, T, formulation, hinf_rows, h2_rows)
        rec["accepted"] = candidate is not None
        rec["time"] = time.perf_counter() - t0
        if candidate is not None and (best is None or sol["obj"] < best["obj"]):
            best = {**candidate, "status": status}
        if prev is not None and not sol["obj"] < prev * (1.0 - PASS_RTOL):
            break
        prev = sol["obj"] if prev is None else min(prev, sol["obj"])
        T = T @ (_psd_sqrt(sol["Y"]) if formulation == "df" else _recentre_full(sol))
    if best is None:
        raise SynthesisError(
            f"LMI synthesis: no solve gave a controller meeting its bounds (statuses {[p['status'] for p in passes]})"
        )
    return LMIResult(
        K=best["K"],
        gamma=best["gamma"],
        nu=best["nu"],
        hinf_norm=best["hinf"],
        h2_norm=best["h2"],
        objective_value=best["obj"],
        formulation=formulation,
        status=best["status"],
        passes=passes,
        solve_time=time.perf_counter() - t_all,
        cond=best["cond"],
        pole_bound=rho,
    )
