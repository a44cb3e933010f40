"""Mixed H2/H∞ output-feedback synthesis by LMIs (paper Section 6, Fig. 10).

The paper reports a "mixed H2-H∞ controller" (a two norm, an infinity norm
and a unit step that settles at 1.5 m; values in ``data/paper_values.json``)
without saying which outputs of ``T_y1u1 = [W1 S; W2 R; W3 T]`` (eq. 17) form
which channel or what was minimised.  This module provides the synthesis
with those choices explicit (:func:`mixed_design`), validates it against the
Riccati routines of :mod:`auvlib.control.synthesis` (:func:`lmi_validation`), and
searches the plausible choices (:func:`paper_mixed_search`,
:func:`pareto_front`).

Method
------
Scherer, Gahinet & Chilali (1997), "Multiobjective output-feedback control via
LMI optimization", IEEE Trans. Autom. Control 42(7), 896–911 (below: SGC97):
one Lyapunov matrix for all channels and the linearising change of controller
variables ``(X, Y, K̂, L̂, M̂, N)`` with ``𝒳 = [[Y, I], [I, X]]``,
``𝒜 = [[AY + B_u M̂, A + B_u N C_y], [K̂, XA + L̂ C_y]]``, … (full-order
controller, ``N = D_K``).  With ``g = γ²`` and ``q = ν²`` the constraints are
linear in ``(g, q)``:

* H∞ channel (bounded-real lemma)::

      [[𝒜+𝒜ᵀ, ℬ, 𝒞∞ᵀ], [ℬᵀ, −I, 𝒟∞ᵀ], [𝒞∞, 𝒟∞, −g I]] ≼ 0   ⇒ ‖T∞‖∞ ≤ γ

* H2 channel::

      [[𝒜+𝒜ᵀ, ℬ], [ℬᵀ, −I]] ≼ 0,  [[𝒳, 𝒞2ᵀ], [𝒞2, Q]] ≽ 0,  tr Q = q,  𝒟2 = 0
      ⇒ ‖T2‖2 ≤ ν

  ``𝒟2 = D_2w + D_2u D_K D_yw = 0`` is imposed as a linear equality on
  ``N = D_K``; it forces ``D_K = 0`` whenever z2 = W2 u is in the H2 channel
  (its D_2u = W2(∞) ≠ 0).  The H∞ channel alone leaves D_K free.

* Closed-loop poles in the disk ``|s| ≤ ρ`` (LMI region of Chilali &
  Gahinet 1996, IEEE TAC 41(3), used in SGC97):
  ``[[−𝒳, 𝒜/ρ], [𝒜ᵀ/ρ, −𝒳]] ≼ 0``, default ρ = :data:`DEFAULT_POLE_BOUND`.

Objectives: ``"weighted"`` minimises ``α g + β q`` (MATLAB ``h2hinfsyn`` /
``hinfmix``: ``α‖T∞‖∞² + β‖T2‖2²``); ``"min_h2"`` minimises ``q`` subject to
``g ≤ γ_bound²``.  An empty H2 channel gives the pure H∞ problem and an empty
H∞ channel the pure H2 problem.

Why the plain LMI stalls on this plant, and the fix
---------------------------------------------------
Measured with :func:`lmi_validation` (key ``"plain"``): SGC97's LMIs solved
as published (``formulation="plain"``) stop about 15 % above γ_opt for the
pure H∞ problem, with a Lyapunov condition number ~10⁹, and 3.5e-4 above
the H2 optimum.  Two distinct causes:

1. **X → ∞.**  The mixed-sensitivity plant has ``w = r`` and
   ``e = r − G u``: ``D_yw = 1`` is invertible and ``A − B_w D_yw⁻¹ C_y``
   has the poles of the regularised plant and of W1, all stable — the
   *disturbance-feedforward* (DF) special problem (Zhou, Doyle & Glover
   1996, *Robust and Optimal Control*, H2 and H∞ chapters).  The filter
   Riccati solution is zero, so the optimum of SGC97's LMIs is attained only
   as X (whose inverse plays that role) goes to infinity; since the
   near-integrator mode at ``−ε = −10⁻⁴`` is one of the observer-error modes,
   the cost of a finite X decays only like ``1/(ε X)``.
2. **Infinite-gain optimum.**  At γ_opt the state-feedback part of the
   optimal controller has unbounded gain (the Riccati solution X∞ blows up
   in one direction; the central controller's pole runs off to −∞, see
   :data:`auvlib.control.synthesis.DEFAULT_BACKOFF`), so Y becomes singular, while
   W2 = 0.001 makes the useful range of M̂ Y⁻¹ span many decades.

What is done — each measure is exact or changes the optimum by less than
1e-6 relative on both validation plants (see :func:`lmi_validation`):

* **DF reduction** (``formulation="df"``, chosen automatically when
  :func:`has_df_structure` holds).  The X-block is eliminated analytically.
  The full-information LMIs in ``(Y, M̂, F_w)`` are principal sub-matrices
  of SGC97's LMIs (so their optimum is never larger), and ``X = tX₀``,
  ``L̂ = −X B_w D_yw⁻¹``, ``K̂ = −(A + B_u N C_y)ᵀ`` with ``t → ∞`` (X₀ a
  Lyapunov matrix of ``A − B_w D_yw⁻¹ C_y``, whose eigenvalues must lie in
  the pole disk — checked) shows that SGC97's value tends to theirs.  The
  controller is the ``t → ∞`` limit of SGC97's reconstruction, the DF
  observer ``x̂' = A x̂ + B_w ŵ + B_u u``, ``ŵ = D_yw⁻¹(y − C_y x̂)``,
  ``u = F x̂ + F_w ŵ`` with ``F = M̂ Y⁻¹``; its closed loop w→z *equals* the
  full-information one (the observer error is uncontrollable from w), so
  the LMI bounds are met with no large parameter anywhere.  Plants without
  DF structure use the full SGC97 LMIs (``formulation="full"``) with the
  factorisation ``U Vᵀ = I − X Y`` taken from an SVD (equally scaled,
  well-conditioned factors).  On non-DF variants of the paper's plant
  (sensor noise σ·n added to e) it reaches the Riccati γ_opt to 1e-4 for
  σ = 1; for σ = 0.1 its controller is 0.4 % *better* than
  :func:`auvlib.control.synthesis.hinf_gamma_opt`, whose bisection is misled there by
  a spuriously rejected γ (sb10fd succeeds down to 0.996 of its answer).
* **Pole disk** ``|s| ≤ ρ``.  It bounds the gain and makes the singular
  optima regular.  Measured on the paper's plant: ρ = 10² … 10⁵ rad/s all
  give the Riccati γ_opt to 2e-7 and leave the H2 optimum unchanged (a
  bounded-bandwidth controller is as good as the infinite-gain limit).
  Without the disk the pure H∞ result ends 3e-5 … 2.4e-4 above γ_opt
  depending on the solver path, the weighted (all | z1+z3) design (no
  control weight in its H2 channel) gives no controller meeting its bounds,
  and the (z1 | z1) design a controller pole near −10⁶ rad/s.
* **Signal scaling**: u is rescaled by ``1/σ_max(D_zu)`` (unit control
  weight in the LMI; undone in the controller).
* **Re-centring**: after each solve the state coordinates are changed by
  ``x = T x̃`` with ``Y = T Tᵀ`` (full formulation: the transform that
  balances X and Y⁻¹), so the next solve starts from ``Y ≈ I``; repeated
  while the objective improves, at most :data:`MAX_PASSES` solves.  This
  takes the first solve's 3e-4 error in γ to ~1e-7.

The cvxpy problems of the DF formulation are parametrised (DPP) and cached
per problem structure, so a design costs ~0.1 s (``benchmarks/bench_mixed.py``).

Every solve's controller is checked before it is accepted: the closed-loop
norms are recomputed with :mod:`auvlib.control.norms` on the regularised plant and
must lie within the LMI bounds (relative slack :data:`BOUND_RTOL`) with a
stable loop; the best accepted pass is returned.  :func:`mixed_design` also
checks the loop on the exact plant with :func:`auvlib.control.verify.verify_design`.
"""

from __future__ import annotations

import functools
import itertools
import math
import time
import warnings
from dataclasses import dataclass, field

import control as ct
import cvxpy as cp
import numpy as np
import scipy.linalg as la

from ..base.errors import ParameterError, WeightError
from ..base.validate import CHANNELS, FORMULATIONS, OBJECTIVES, _check_positive_or_none, check_mixed_arguments
from .loops import loop_functions
from .norms import h2_norm, hinf_norm, is_stable
from .plant import DEFAULT_SHIFT, regularise
from .synthesis import Design, InfeasibleError, SynthesisError, prepare
from .verify import verify_design
from .weights import Weights, make_weights

#: Allowed relative excess of a recomputed norm over its LMI bound.
BOUND_RTOL = 1e-3

#: Largest number of LMI solves (first solve plus re-centring passes).
MAX_PASSES = 4

#: Re-centring stops when a pass improves the objective by less than this (relative).
PASS_RTOL = 1e-7

#: Default radius ρ (rad/s) of the closed-loop pole disk |s| ≤ ρ.  Ten times
#: the fastest controller pole of the Riccati H∞ design at 1.005 γ_opt; it
#: changes γ_opt and the H2 optimum by < 1e-6 relative (see module docstring).
DEFAULT_POLE_BOUND = 1e3

#: γ Skogestad & Postlethwaite (2005, *Multivariable Feedback Control*, 2nd
#: ed., Example 2.11) report for their S/KS design; a published reference
#: value (two digits) that :func:`lmi_validation` shows next to ours.
TEXTBOOK_GAMMA_PUBLISHED = 1.37

#: Time (s) at which :func:`step_value` reads the unit-step response (Fig. 10 spans 30 s).
STEP_TIME = 30.0

_OK = ("optimal", "optimal_inaccurate")
_INFEASIBLE = ("infeasible", "infeasible_inaccurate")


# --------------------------------------------------------------------------- #
# argument checks
# --------------------------------------------------------------------------- #
# --------------------------------------------------------------------------- #
# LMI core
# --------------------------------------------------------------------------- #
@dataclass
class LMIResult:
    """Outcome of :func:`lmi_synthesis`.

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
        in the coordinates it was solved in.
    pole_bound : float or None
        Radius of the closed-loop pole disk actually imposed.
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
    """True if P has the disturbance-feedforward structure (module docstring).

    ``D_yw`` square and invertible and ``A − B_w D_yw⁻¹ C_y`` Hurwitz; then
    the output-feedback problem is equivalent to the full-information one.

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant, control last input, measurement last output.

    Returns
    -------
    bool

    Examples
    --------
    >>> from auvlib.control.synthesis import prepare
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


def _objective(spec, g, q):
    kind, a, b, _ = spec
    if kind == "min_h2":
        return q
    terms = []
    if g is not None and a > 0:
        terms.append(a * g)
    if q is not None:
        terms.append(b * q)
    return sum(terms[1:], terms[0]) if terms else 0


def _psd_sqrt(Y):
    """R with R Rᵀ = Y (eigenvalues floored at 1e-14·max for a usable transform)."""
    Y = 0.5 * (Y + Y.T)
    ev, V = np.linalg.eigh(Y)
    ev = np.maximum(ev, max(ev.max(), 1e-300) * 1e-14)
    return V * np.sqrt(ev)


def _solve(prob) -> str:
    """Solve with Clarabel; ``warm_start=False`` keeps cached problems stateless.

    With cvxpy's default ``warm_start=True`` a re-solved (cached) problem
    reuses the previous Clarabel solver through ``update()``, and results
    then depended on which designs had been run before (observed: solver
    errors for (z2 | z1) after other designs of the same structure).
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            prob.solve(solver=cp.CLARABEL, warm_start=False)
        except cp.error.SolverError:
            return "solver_error"
    return str(prob.status)


def _value(x, shape):
    v = x.value if isinstance(x, cp.Expression) else x
    return np.asarray(v, float).reshape(shape)


@functools.lru_cache(maxsize=64)
def _df_problem(n, nu, nw, nzi, nzh, mode, nth, kind, use_a, has_gb, has_rho):
    """Parametrised (DPP) cvxpy problem of the DF/FI LMIs, compiled once per structure.

    Plant data enter as cvxpy Parameters, so repeated solves (re-centring
    passes, Pareto fronts, searches) skip cvxpy's canonicalisation.
    """
    par = {}

    def P(name, shape, **kw):
        par[name] = cp.Parameter(shape, name=name, **kw)
        return par[name]

    Y = cp.Variable((n, n), symmetric=True)
    M = cp.Variable((nu, n))
    A, Bu = P("A", (n, n)), P("Bu", (n, nu))
    if mode == "free":
        Fw = cp.Variable((nu, nw))
        BB = P("Bw", (n, nw)) + Bu @ Fw
    elif mode == "affine":
        Fw = cp.Variable((nth, nw))  # θ; F_w = F0 + Z θ
        BB = P("BB0", (n, nw)) + P("BuZ", (n, nth)) @ Fw
    else:
        Fw = None
        BB = P("BB0", (n, nw))
    AY = A @ Y + Bu @ M
    He = AY + AY.T
    cons = [Y >> 0]
    if has_rho:
        AYr = P("Ar", (n, n)) @ Y + P("Bur", (n, nu)) @ M
        cons.append(cp.bmat([[-Y, AYr], [AYr.T, -Y]]) << 0)
    g = q = None
    if nzi:
        g = cp.Variable(nonneg=True)
        Diu = P("Diu", (nzi, nu))
        CC = P("Ci", (nzi, n)) @ Y + Diu @ M
        if mode == "free":
            DD = P("Diw", (nzi, nw)) + Diu @ Fw
        elif mode == "affine":
            DD = P("DD0", (nzi, nw)) + P("DiuZ", (nzi, nth)) @ Fw
        else:
            DD = P("DD0", (nzi, nw))
        cons.append(cp.bmat([[He, BB, CC.T], [BB.T, -np.eye(nw), DD.T], [CC, DD, -g * np.eye(nzi)]]) << 0)
        if has_gb:
            cons.append(g <= P("gb2", (), nonneg=True))
    if nzh:
        Q = cp.Variable((nzh, nzh), symmetric=True)
        CC = P("Ch", (nzh, n)) @ Y + P("Dhu", (nzh, nu)) @ M
        cons += [cp.bmat([[He, BB], [BB.T, -np.eye(nw)]]) << 0, cp.bmat([[Y, CC.T], [CC, Q]]) >> 0]
        q = cp.trace(Q)
    if kind == "min_h2":
        obj = q
    else:
        terms = []
        if g is not None and use_a:
            terms.append(P("alpha", (), nonneg=True) * g)
        if q is not None:
            terms.append(P("beta", (), nonneg=True) * q)
        obj = terms[0] if len(terms) == 1 else terms[0] + terms[1]
    prob = cp.Problem(cp.Minimize(obj), cons)
    return prob, par, {"Y": Y, "M": M, "Fw": Fw, "g": g, "q": q}


def _df_pass(e, spec, hinf, h2, ft, rho):
    """One solve of the full-information LMIs (DF reduction of SGC97)."""
    A, Bw, Bu = e["A"], e["Bw"], e["Bu"]
    n, nu, nw = A.shape[0], Bu.shape[1], Bw.shape[1]
    kind, a, b, gb = spec
    mode, F0, Z = ft
    nth = Z.shape[1] if mode == "affine" else 0
    nzi = e["Ci"].shape[0] if hinf else 0
    nzh = e["Ch"].shape[0] if h2 else 0
    use_a = bool(hinf and a > 0)
    prob, par, var = _df_problem(n, nu, nw, nzi, nzh, mode, nth, kind, use_a, gb is not None and hinf, rho is not None)
    vals = {"A": A, "Bu": Bu, "Bw": Bw}
    if mode != "free":
        vals["BB0"] = Bw + Bu @ F0
        vals["DD0"] = e["Diw"] + e["Diu"] @ F0
        if mode == "affine":
            vals["BuZ"], vals["DiuZ"] = Bu @ Z, e["Diu"] @ Z
    if rho is not None:
        vals["Ar"], vals["Bur"] = A / rho, Bu / rho
    vals.update(
        {
            "Ci": e["Ci"],
            "Diu": e["Diu"],
            "Diw": e["Diw"],
            "Ch": e["Ch"],
            "Dhu": e["Dhu"],
            "alpha": a,
            "beta": b,
            "gb2": None if gb is None else gb * gb,
        }
    )
    for k, p in par.items():
        p.value = vals[k]
    status = _solve(prob)
    Y = var["Y"]
    if status not in _OK or Y.value is None:
        return status, None
    if mode == "free":
        Fw = np.asarray(var["Fw"].value, float).reshape(nu, nw)
    elif mode == "affine":
        Fw = F0 + Z @ np.asarray(var["Fw"].value, float).reshape(nth, nw)
    else:
        Fw = np.asarray(F0, float)
    g, q = var["g"], var["q"]
    return status, {
        "obj": float(prob.value),
        "g": None if g is None else float(g.value),
        "q": None if q is None else float(q.value),
        "Y": np.asarray(Y.value),
        "M": np.asarray(var["M"].value),
        "Fw": Fw,
    }


def _df_controller(e, sol, su, T):
    """DF observer-based controller (the X → ∞ limit of SGC97's reconstruction)."""
    Y, M, Fw = sol["Y"], sol["M"], sol["Fw"]
    F = np.linalg.solve(0.5 * (Y + Y.T), M.T).T  # F = M̂ Y⁻¹
    Dinv = np.linalg.inv(e["Dyw"])
    A, Bw, Bu, Cy = e["A"], e["Bw"], e["Bu"], e["Cy"]
    Lw = Dinv @ Cy
    AK = A - Bw @ Lw + Bu @ (F - Fw @ Lw)
    BK = (Bw + Bu @ Fw) @ Dinv
    CK = (F - Fw @ Lw) * su
    DK = Fw @ Dinv * su
    Ti = np.linalg.inv(T)  # observer state back in P's coordinates
    return ct.ss(T @ AK @ Ti, T @ BK, CK @ Ti, DK)


def _full_pass(e, spec, hinf, h2, ft, rho):
    """One solve of SGC97's output-feedback LMIs (Thm. / eq. (29)–(30), γ²/ν² forms)."""
    A, Bw, Bu, Cy, Dyw = e["A"], e["Bw"], e["Bu"], e["Cy"], e["Dyw"]
    n, nu, nw, ny = A.shape[0], Bu.shape[1], Bw.shape[1], Cy.shape[0]
    X = cp.Variable((n, n), symmetric=True)
    Y = cp.Variable((n, n), symmetric=True)
    Kh = cp.Variable((n, n))
    Lh = cp.Variable((n, ny))
    Mh = cp.Variable((nu, n))
    cons = []
    mode = ft[0]
    if h2 and mode != "free":
        full_rank = np.linalg.matrix_rank(e["Dhu"]) == nu and np.linalg.matrix_rank(Dyw) == ny
        if mode == "fixed" and full_rank and not np.any(ft[1]):
            N = np.zeros((nu, ny))  # D_K = 0 exactly
        else:
            N = cp.Variable((nu, ny))
            cons.append(e["Dhw"] + e["Dhu"] @ N @ Dyw == 0)
    else:
        N = cp.Variable((nu, ny))
    eye = np.eye(n)
    AA = cp.bmat([[A @ Y + Bu @ Mh, A + Bu @ N @ Cy], [Kh, X @ A + Lh @ Cy]])
    He = AA + AA.T
    BB = cp.vstack([Bw + Bu @ N @ Dyw, X @ Bw + Lh @ Dyw])
    XX = cp.bmat([[Y, eye], [eye, X]])
    cons.append(XX >> 0)
    if rho is not None:
        cons.append(cp.bmat([[-XX, AA / rho], [AA.T / rho, -XX]]) << 0)
    g = q = None
    if hinf:
        g = cp.Variable(nonneg=True)
        CC = cp.hstack([e["Ci"] @ Y + e["Diu"] @ Mh, e["Ci"] + e["Diu"] @ N @ Cy])
        DD = e["Diw"] + e["Diu"] @ N @ Dyw
        nz = e["Ci"].shape[0]
        cons.append(cp.bmat([[He, BB, CC.T], [BB.T, -np.eye(nw), DD.T], [CC, DD, -g * np.eye(nz)]]) << 0)
        if spec[3] is not None:
            cons.append(g <= spec[3] ** 2)
    if h2:
        nz = e["Ch"].shape[0]
        Q = cp.Variable((nz, nz), symmetric=True)
        CC = cp.hstack([e["Ch"] @ Y + e["Dhu"] @ Mh, e["Ch"] + e["Dhu"] @ N @ Cy])
        cons += [cp.bmat([[He, BB], [BB.T, -np.eye(nw)]]) << 0, cp.bmat([[XX, CC.T], [CC, Q]]) >> 0]
        q = cp.trace(Q)
    prob = cp.Problem(cp.Minimize(_objective(spec, g, q)), cons)
    status = _solve(prob)
    if status not in _OK or X.value is None:
        return status, None
    return status, {
        "obj": float(prob.value),
        "g": None if g is None else float(g.value),
        "q": None if q is None else float(q.value),
        "X": np.asarray(X.value),
        "Y": np.asarray(Y.value),
        "K": np.asarray(Kh.value),
        "L": np.asarray(Lh.value),
        "M": np.asarray(Mh.value),
        "N": _value(N, (nu, ny)),
    }


def _full_controller(e, sol, su, T):
    """SGC97's controller reconstruction with U Vᵀ = I − X Y from a balanced SVD."""
    X, Y, Kh, Lh, Mh, DK = (sol[k] for k in ("X", "Y", "K", "L", "M", "N"))
    A, Bu, Cy = e["A"], e["Bu"], e["Cy"]
    W, s, Vt = np.linalg.svd(np.eye(X.shape[0]) - X @ Y)
    sq = np.sqrt(s)
    U, V = W * sq, Vt.T * sq  # U Vᵀ = I − X Y
    CK = np.linalg.solve(V, (Mh - DK @ Cy @ Y).T).T  # (M̂ − D_K C_y Y) V⁻ᵀ
    BK = np.linalg.solve(U, Lh - X @ Bu @ DK)  # U⁻¹ (L̂ − X B_u D_K)
    R = Kh - U @ BK @ Cy @ Y - X @ Bu @ CK @ V.T - X @ (A + Bu @ DK @ Cy) @ Y
    AK = np.linalg.solve(U, np.linalg.solve(V, R.T).T)  # U⁻¹ R V⁻ᵀ
    return ct.ss(AK, BK, CK * su, DK * su)


def _recentre_full(sol):
    """Transform x = T x̃ after which X and Y⁻¹ are equal and diagonal (balanced)."""
    R = _psd_sqrt(sol["Y"])  # Y = R Rᵀ
    Xs = R.T @ sol["X"] @ R
    ev, U = np.linalg.eigh(0.5 * (Xs + Xs.T))
    ev = np.maximum(ev, max(ev.max(), 1e-300) * 1e-14)
    return R @ U @ np.diag(ev**-0.25)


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

    Parameters
    ----------
    P : control.StateSpace
        Generalised plant; inputs ``[w…, u]`` (one control, last), outputs
        ``[z…, y]`` (one measurement, last), ``D_yu = 0``, no jω-axis poles.
    hinf_rows, h2_rows : sequence of int
        Rows of P's performance outputs forming the H∞ and H2 channels.
    objective, alpha, beta, gamma_bound
        As in :func:`mixed_design` (validated by the caller).
    pole_bound : float, None or "auto"
        As in :func:`mixed_design`; ignored by ``"plain"``.
    formulation : {"auto", "df", "full", "plain"}
        ``"auto"``: ``"df"`` when :func:`has_df_structure` holds, else
        ``"full"``.  ``"plain"``: SGC97 as published — one solve, no
        scaling, no re-centring, no pole disk (to document the stall).
    h2_names : sequence of str, optional
        Names of the H2 rows, for error messages.

    Returns
    -------
    LMIResult

    Raises
    ------
    InfeasibleError
        The LMIs are infeasible (e.g. ``gamma_bound`` below the optimum).
    SynthesisError
        Solver failure, or no solve produced a controller meeting its bounds.
    WeightError
        An H2 output has an irremovable feedthrough.

    Examples
    --------
    >>> from auvlib.control.synthesis import hinf_gamma_opt, prepare
    >>> P = prepare()[2]
    >>> r = lmi_synthesis(P, [0, 1, 2], [])
    >>> r.formulation, abs(r.gamma / hinf_gamma_opt(P) - 1) < 1e-4
    ('df', True)
    """
    spec = (objective, alpha, beta, gamma_bound)
    hinf_rows, h2_rows = list(hinf_rows), list(h2_rows)
    d = _split(P, hinf_rows, h2_rows)
    hinf, h2 = bool(hinf_rows), bool(h2_rows)
    names = list(h2_names) if h2_names is not None else [f"row {r}" for r in h2_rows]
    ft = _h2_feedthrough(d, names) if h2 else ("free", None, None)
    df = has_df_structure(P)
    if formulation == "auto":
        formulation = "df" if df else "full"
    if formulation == "df" and not df:
        raise SynthesisError("formulation: 'df' needs D_yw invertible and A − B_w D_yw⁻¹ C_y Hurwitz")
    plain = formulation == "plain"
    if pole_bound == "auto":
        pole_bound = DEFAULT_POLE_BOUND if formulation == "df" else None
    rho = None if plain else pole_bound
    if formulation == "df" and rho is not None:
        Af = d["A"] - d["Bw"] @ np.linalg.solve(d["Dyw"], d["Cy"])
        fastest = float(np.max(np.abs(np.linalg.eigvals(Af)))) if Af.size else 0.0
        if fastest >= rho:
            raise ParameterError(
                f"pole_bound: {rho:g} rad/s must exceed {fastest:.4g} rad/s, the "
                "fastest plant/W1 pole (these stay closed-loop poles)"
            )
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
        try:
            K = (_df_controller if formulation == "df" else _full_controller)(e, sol, su, T)
            gam = None if sol["g"] is None else math.sqrt(max(sol["g"], 0.0))
            nu = None if sol["q"] is None else math.sqrt(max(sol["q"], 0.0))
            ninf, n2, stable = closed_loop_norms(P, K, hinf_rows, h2_rows)
            ok = stable and _within(ninf, gam) and _within(n2, nu)
        except (np.linalg.LinAlgError, ValueError):
            ok = False
        rec["accepted"] = bool(ok)
        rec["time"] = time.perf_counter() - t0
        if ok and (best is None or sol["obj"] < best["obj"]):
            cond = (
                np.linalg.cond(sol["Y"])
                if formulation == "df"
                else max(np.linalg.cond(sol["X"]), np.linalg.cond(sol["Y"]))
            )
            best = {
                "obj": sol["obj"],
                "K": K,
                "gamma": gam,
                "nu": nu,
                "hinf": ninf,
                "h2": n2,
                "status": status,
                "cond": float(cond),
            }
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


# --------------------------------------------------------------------------- #
# public design routine
# --------------------------------------------------------------------------- #
def _rows(P, chans, name):
    labels = list(P.output_labels)[:-1]
    missing = [c for c in chans if c not in labels]
    if missing:
        raise ParameterError(
            f"{name}: output(s) {missing} not in this plant (performance outputs {labels}; z3 is absent when W3 = 0)"
        )
    return [labels.index(c) for c in chans]


def mixed_design(
    G=None,
    weights: Weights | None = None,
    hinf_channels=CHANNELS,
    h2_channels=CHANNELS,
    objective: str = "weighted",
    alpha: float = 1.0,
    beta: float = 1.0,
    gamma_bound: float | None = None,
    shift: float = DEFAULT_SHIFT,
    *,
    formulation: str = "auto",
    pole_bound: float | str | None = "auto",
) -> Design:
    """Mixed H2/H∞ output-feedback design on the mixed-sensitivity plant (eq. 16–18).

    Parameters
    ----------
    G : control.TransferFunction, optional
        Plant; default the paper's depth plant (eq. 9 × eq. 11, U = 1 m/s).
    weights : Weights, optional
        Default eq. 18.
    hinf_channels, h2_channels : sequence of {"z1", "z2", "z3"}
        Outputs of eq. 17 (z1 = W1 S r, z2 = W2 KS r, z3 = W3 T r) whose
        stacked map from r forms the H∞ channel T∞ and the H2 channel T2.
        They may overlap; either may be empty (pure H2 / pure H∞), not both.
    objective : {"weighted", "min_h2"}
        ``"weighted"``: minimise ``α γ² + β ν²`` (h2hinfsyn style; a
        ``gamma_bound`` adds ``γ ≤ gamma_bound``).  ``"min_h2"``: minimise ν
        subject to ``‖T∞‖∞ ≤ gamma_bound``.
    alpha, beta : float
        Non-negative weights of γ² and ν² in ``"weighted"``.
    gamma_bound : float, optional
        Bound on ‖T∞‖∞ (> 0).
    shift : float
        jω-axis shift ε of the integrator for synthesis (rad/s).
    formulation : {"auto", "df", "full", "plain"}, keyword-only
        LMI formulation (see :func:`lmi_synthesis` and the module docstring).
    pole_bound : float, None or "auto", keyword-only
        Radius ρ (rad/s) of the closed-loop pole disk |s| ≤ ρ; None for
        none.  ``"auto"``: :data:`DEFAULT_POLE_BOUND` for the DF
        formulation, none for the full one (there the disk applies to the
        observer poles too and, with the common Lyapunov matrix, costs
        measurably: 0.3 % in γ at ρ = 10³ on a noisy variant of the plant).

    Returns
    -------
    Design
        ``method="mixed"``.  ``gamma`` is the LMI γ when the H∞ channel is
        all of P's performance outputs (so :func:`verify_design` checks the
        full ‖[W1S; W2KS; W3T]‖∞ against it), else None; ``gamma_opt`` is the
        LMI γ for a pure H∞ design.  ``info`` holds ``gamma_bound`` (LMI γ),
        ``h2_bound`` (LMI ν), ``hinf_norm`` and ``h2_norm`` (recomputed on
        the regularised plant), ``hinf_channels``, ``h2_channels``,
        ``objective``, ``alpha``, ``beta``, ``gamma_limit`` (the requested
        bound), ``pole_bound``, ``formulation``, ``status``, ``passes``,
        ``solve_time``, ``cond``, ``exact_stable`` and
        ``exact_slowest_pole`` (loop on the exact plant).

    Raises
    ------
    ParameterError
        Bad arguments (see :func:`check_mixed_arguments`), before any solver
        runs; also a channel naming z3 when W3 = 0.
    WeightError, PlantError
        From :func:`auvlib.control.synthesis.prepare`, or an H2 output whose
        feedthrough no controller removes.
    InfeasibleError
        ``gamma_bound`` below the achievable H∞ level.
    SynthesisError
        Solver failure, or no solve produced a controller whose recomputed
        norms lie within the LMI bounds (slack :data:`BOUND_RTOL`) with a
        stable loop on the regularised plant.

    Examples
    --------
    Pure H∞ and pure H2 reproduce the Riccati optima:

    >>> from auvlib.control.synthesis import h2_design, hinf_design
    >>> d = mixed_design(hinf_channels=("z1", "z2", "z3"), h2_channels=())
    >>> abs(d.info["gamma_bound"] / hinf_design().gamma_opt - 1) < 1e-4
    True
    >>> d = mixed_design(hinf_channels=(), h2_channels=("z1", "z2", "z3"))
    >>> abs(d.info["h2_bound"] / verify_design(h2_design()).h2_norm - 1) < 1e-4
    True

    A mixed design, with its certified bounds and the recomputed norms:

    >>> d = mixed_design(hinf_channels=("z1",), h2_channels=("z2", "z3"),
    ...                  objective="min_h2", gamma_bound=1.5)
    >>> d.info["hinf_norm"] <= d.info["gamma_bound"] <= 1.5 * (1 + 1e-6)
    True
    >>> d.info["h2_norm"] <= d.info["h2_bound"] * (1 + BOUND_RTOL)
    True
    """
    hi, h2, objective, a, b, gb, formulation, rho = check_mixed_arguments(
        hinf_channels, h2_channels, objective, alpha, beta, gamma_bound, formulation, pole_bound
    )
    G, weights, P, P_exact = prepare(G, weights, shift)
    hrows, h2rows = _rows(P, hi, "hinf_channels"), _rows(P, h2, "h2_channels")
    res = lmi_synthesis(P, hrows, h2rows, objective, a, b, gb, formulation, rho, h2_names=h2)
    full = len(hi) == P.noutputs - 1
    d = Design(
        "mixed",
        G,
        weights,
        shift,
        P,
        P_exact,
        res.K,
        gamma_opt=res.gamma if not h2 else None,
        gamma=res.gamma if (full and res.gamma is not None) else None,
    )
    v = verify_design(d)
    d.info.update(
        {
            "gamma_bound": res.gamma,
            "h2_bound": res.nu,
            "hinf_norm": res.hinf_norm,
            "h2_norm": res.h2_norm,
            "hinf_channels": hi,
            "h2_channels": h2,
            "objective": objective,
            "alpha": a,
            "beta": b,
            "gamma_limit": gb,
            "pole_bound": res.pole_bound,
            "formulation": res.formulation,
            "status": res.status,
            "passes": res.passes,
            "solve_time": res.solve_time,
            "cond": res.cond,
            "exact_stable": v.closed_loop_stable,
            "exact_slowest_pole": v.slowest_pole,
        }
    )
    return d


# --------------------------------------------------------------------------- #
# validation against the Riccati routines
# --------------------------------------------------------------------------- #
def textbook_problem():
    """Skogestad & Postlethwaite (2005), Example 2.11: S/KS mixed sensitivity.

    ``G = 200/((10s+1)(0.05s+1)²)``, ``W_P = (s/M + ω_B)/(s + ω_B A)`` with
    M = 1.5, ω_B = 10, A = 1e-4, ``W_u = 1``, no W3.  W_P is biproper, so
    the H2 norm of W_P S is infinite for every controller; the H2 check uses
    W_P's strictly proper part ``W_P − 1/M`` as W1 instead.

    Returns
    -------
    dict
        ``G``, ``weights_hinf`` (W1 = W_P, W2 = 1, W3 = 0) and
        ``weights_h2`` (W1 = W_P − 1/M, W2 = 1, W3 = 0).
    """
    M, wB, A = 1.5, 10.0, 1e-4
    G = ct.tf([200.0], np.polymul([10.0, 1.0], np.polymul([0.05, 1.0], [0.05, 1.0])))
    WP = ct.tf([1.0 / M, wB], [1.0, wB * A])
    WP_sp = ct.tf([wB * (1.0 - A / M)], [1.0, wB * A])  # W_P − 1/M
    return {
        "G": G,
        "weights_hinf": make_weights(W1=WP, W2=1.0, W3=0.0, plant_relative_degree=3),
        "weights_h2": make_weights(W1=WP_sp, W2=1.0, W3=0.0, plant_relative_degree=3),
    }


def _rel(a, b):
    return abs(a - b) / abs(b)


def lmi_validation(include_plain: bool = True) -> dict:
    """LMI optima against the Riccati routines on two plants.

    Pure H∞ (all channels) and pure H2 (all channels) LMI designs are
    compared with ``hinf_design().gamma_opt`` (SLICOT sb10fd bisection) and
    ``verify_design(h2_design()).h2_norm`` (SLICOT sb10hd, norm on the exact
    plant), on the paper's plant (eq. 18 weights) and on the textbook plant
    of :func:`textbook_problem`.

    Parameters
    ----------
    include_plain : bool
        Also solve the paper's problems with ``formulation="plain"`` to
        document the stall.

    Returns
    -------
    dict
        ``{"paper": {...}, "textbook": {...}, "plain": {...}}``; per plant
        ``hinf_lmi``, ``hinf_riccati``, ``hinf_rel_err``, ``hinf_norm``
        (recomputed for the LMI controller), ``h2_lmi``, ``h2_riccati``,
        ``h2_rel_err``, ``h2_norm``, ``h2_riccati_regularised`` and
        ``h2_rel_err_regularised`` (the Riccati H2 norm on the regularised
        plant the LMI also uses), ``exact_stable`` and the wall times; the
        textbook entry adds ``hinf_published``.

    Examples
    --------
    >>> v = lmi_validation(include_plain=False)
    >>> v["paper"]["hinf_rel_err"] < 1e-4 and v["textbook"]["h2_rel_err"] < 1e-4
    True
    """
    from .synthesis import h2_design, hinf_design

    tb = textbook_problem()
    cases = {"paper": (None, None, None), "textbook": (tb["G"], tb["weights_hinf"], tb["weights_h2"])}
    out = {}
    for name, (G, w_inf, w_2) in cases.items():
        t0 = time.perf_counter()
        dh = mixed_design(G, w_inf, hinf_channels=CHANNELS if G is None else ("z1", "z2"), h2_channels=())
        t1 = time.perf_counter()
        d2 = mixed_design(G, w_2, hinf_channels=(), h2_channels=CHANNELS if G is None else ("z1", "z2"))
        t2 = time.perf_counter()
        g_ric = hinf_design(G, w_inf).gamma_opt
        d2_ric = h2_design(G, w_2)
        h_ric = verify_design(d2_ric).h2_norm
        out[name] = {
            "hinf_lmi": dh.info["gamma_bound"],
            "hinf_riccati": g_ric,
            "hinf_rel_err": _rel(dh.info["gamma_bound"], g_ric),
            "hinf_norm": dh.info["hinf_norm"],
            "h2_lmi": d2.info["h2_bound"],
            "h2_riccati": h_ric,
            "h2_rel_err": _rel(d2.info["h2_bound"], h_ric),
            "h2_norm": d2.info["h2_norm"],
            "h2_riccati_regularised": d2_ric.info["h2_norm_regularised"],
            "h2_rel_err_regularised": _rel(d2.info["h2_bound"], d2_ric.info["h2_norm_regularised"]),
            "exact_stable": bool(dh.info["exact_stable"] and d2.info["exact_stable"]),
            "hinf_time": t1 - t0,
            "h2_time": t2 - t1,
        }
    out["textbook"]["hinf_published"] = TEXTBOOK_GAMMA_PUBLISHED
    if include_plain:
        ph = mixed_design(h2_channels=(), formulation="plain")
        p2 = mixed_design(hinf_channels=(), formulation="plain")
        out["plain"] = {
            "hinf_lmi": ph.info["gamma_bound"],
            "hinf_cond": ph.info["cond"],
            "hinf_rel_err": _rel(ph.info["gamma_bound"], out["paper"]["hinf_riccati"]),
            "h2_lmi": p2.info["h2_bound"],
            "h2_cond": p2.info["cond"],
            "h2_rel_err": _rel(p2.info["h2_bound"], out["paper"]["h2_riccati"]),
        }
    return out


# --------------------------------------------------------------------------- #
# the paper's mixed result
# --------------------------------------------------------------------------- #
def step_value(design, t: float = STEP_TIME) -> float:
    """Unit-step response r → z of the loop on the exact plant at time t.

    Computed exactly from the matrix exponential of the closed loop T
    (``∫₀ᵗ C e^{Aτ} B dτ + D``), so slow modes are not missed.

    Parameters
    ----------
    design : Design
    t : float
        Time in s (default :data:`STEP_TIME`).

    Returns
    -------
    float
    """
    T = loop_functions(design.plant, design.K).T
    A, B, C, D = (np.asarray(M, float) for M in (T.A, T.B, T.C, T.D))
    n = A.shape[0]
    E = la.expm(np.block([[A, B], [np.zeros((1, n)), np.zeros((1, 1))]]) * t)
    return float((C @ E[:n, n:] + D)[0, 0])


def dc_gain_regularised(design) -> float:
    """DC gain T(0) of the loop on the regularised plant (integrator at −ε)."""
    Greg, _ = regularise(design.plant, design.shift, warn=False)
    T = loop_functions(Greg, design.K).T
    A, B, C, D = (np.asarray(M, float) for M in (T.A, T.B, T.C, T.D))
    return float((D - C @ np.linalg.solve(A, B))[0, 0])


def _paper_point():
    from ..base.params import paper_values

    pv = paper_values()
    return (pv["mixed_h2_norm"]["value"], pv["mixed_hinf_norm"]["value"], pv["mixed_step_final_value"]["value"])


def _dist(h2v, hiv, h2p, hip):
    if h2v is None or hiv is None or not (math.isfinite(h2v) and math.isfinite(hiv)):
        return math.inf
    return math.hypot((h2v - h2p) / h2p, (hiv - hip) / hip)


def _record(d, kind):
    info = d.info
    h2p, hip, _ = _paper_point()
    z = list(range(d.P.noutputs - 1))
    ninf_all, n2_all, _ = closed_loop_norms(d.P, d.K, z, z)
    return {
        "kind": kind,
        "hinf_channels": "+".join(info["hinf_channels"]) or "-",
        "h2_channels": "+".join(info["h2_channels"]) or "-",
        "objective": info["objective"],
        "alpha": info["alpha"],
        "beta": info["beta"],
        "gamma_limit": info["gamma_limit"],
        "gamma_bound": info["gamma_bound"],
        "h2_bound": info["h2_bound"],
        "hinf_norm": info["hinf_norm"],
        "h2_norm": info["h2_norm"],
        "hinf_norm_all": ninf_all,
        "h2_norm_all": n2_all,
        "step_30s": step_value(d),
        "dc_gain_regularised": dc_gain_regularised(d),
        "exact_stable": info["exact_stable"],
        "dist_measured": _dist(info["h2_norm"], info["hinf_norm"], h2p, hip),
        "dist_bounds": _dist(info["h2_bound"], info["gamma_bound"], h2p, hip),
        "time": info["solve_time"],
    }


def _subsets(chans):
    return [c for r in range(1, len(chans) + 1) for c in itertools.combinations(chans, r)]


#: MATLAB ``h2hinfsyn`` / ``hinfmix`` partitions of augw's outputs [z1; z2; z3]
#: (the last Nz2 outputs form the H2 channel), plus the plain reading "all | all".
MATLAB_PARTITIONS = ((("z1", "z2"), ("z3",)), (("z1",), ("z2", "z3")), (("z1", "z3"), ("z2",)), (CHANNELS, CHANNELS))


def paper_mixed_search(
    G=None,
    weights: Weights | None = None,
    alphas_betas=((1.0, 1.0), (1.0, 0.1), (0.1, 1.0)),
    gamma_grid=(1.0, 1.5, 2.0, 3.0),
    pairs=None,
    partitions=MATLAB_PARTITIONS,
):
    """Try the plausible readings of the paper's mixed design (Section 6).

    The paper's point (two norm ν_p, infinity norm γ_p, step settling value)
    is read from :func:`auvlib.base.params.paper_values`.  Candidates, on the
    eq. 18 plant (channel pairs in which no channel contains z1 = W1 S are
    left out: nothing then asks for tracking and the optimum is K → 0):

    * ``"pure_hinf"`` / ``"pure_h2"``: every non-empty channel alone (exact
      single-objective optima — lower bounds for *any* controller);
    * ``"weighted"``: every remaining (H∞, H2) channel pair (overlapping
      pairs included) with ``α, β = alphas_betas[0]``, and the
      :data:`MATLAB_PARTITIONS` with the other (α, β);
    * ``"min_h2@paper"``: every pair, min ‖T2‖2 subject to ‖T∞‖∞ ≤ γ_p —
      the point of the LMI Pareto front at the paper's γ;
    * ``"min_h2"``: the :data:`MATLAB_PARTITIONS` over ``gamma_grid``.

    Infeasible candidates or H2 channels with an infinite norm are skipped.
    About 110 designs, 10–20 s.

    Parameters
    ----------
    G, weights
        Plant and weights (default the paper's).
    alphas_betas : sequence of (float, float)
        (α, β) pairs for the weighted objective.
    gamma_grid : sequence of float
        γ bounds for the ``"min_h2"`` candidates.
    pairs : sequence of (hinf_channels, h2_channels), optional
        Channel pairs for the ``"weighted"`` and ``"min_h2@paper"``
        candidates; default all pairs with z1 in at least one channel.
    partitions : sequence of (hinf_channels, h2_channels)
        Pairs that also get the other (α, β) and the γ grid.

    Returns
    -------
    pandas.DataFrame
        One row per candidate: ``kind``, channels, objective, α, β,
        ``gamma_limit``, LMI bounds (``gamma_bound``, ``h2_bound``),
        recomputed norms of the design's channels (``hinf_norm``,
        ``h2_norm``) and of all three outputs (``hinf_norm_all``,
        ``h2_norm_all``), ``step_30s`` (unit step r → z on the exact plant
        at 30 s), ``dc_gain_regularised``, ``exact_stable``, the relative
        distances to the paper's point in the (ν, γ) plane for the measured
        norms and for the LMI bounds, and ``time``; sorted by
        ``dist_measured``.

    Notes
    -----
    What the search shows (see :func:`summarise_paper_search`; the numbers
    are in the book):

    * For every channel reading, either the LMI Pareto front at γ_p lies
      below ν_p — a controller with ‖T∞‖∞ ≤ γ_p and ‖T2‖2 < ν_p exists, so the
      paper's pair is not optimal — or the H2 channel alone cannot get down
      to ν_p (its pure-H2 optimum, an exact lower bound for every controller,
      is larger: z1+z2, z1+z3 and all three outputs).  No reading puts the
      paper's point on the front.
    * With unity feedback ``y(∞) = T(0) = L(0)/(1 + L(0))``.  On the exact
      plant L(0) = ∞, so every stable loop settles at exactly 1 (checked at
      t = 10⁷ s in the tests).  Over 30 s the loop behaves like the
      regularised one (the optimal controller nearly cancels the slow plant
      mode), and ``step_30s ≈ dc_gain_regularised < 1``.  A value of 1.5
      would need ``L(0) = −3``, a negative DC loop gain, which with the
      integrating plant and a stable controller gives a real closed-loop
      pole in the right half plane.  So Fig. 10's 1.5 m is not reachable by
      any stable 1-DOF design, mixed or not.

    Examples
    --------
    >>> df = paper_mixed_search()                        # doctest: +SKIP
    >>> summarise_paper_search(df)["n_step_near_paper"]  # doctest: +SKIP
    0
    """
    import pandas as pd

    h2p, hip, _ = _paper_point()
    rows = []

    def run(kind, **kw):
        try:
            d = mixed_design(G, weights, **kw)
        except (InfeasibleError, WeightError, SynthesisError):
            return
        rows.append(_record(d, kind))

    subsets = _subsets(CHANNELS)
    for c in subsets:
        run("pure_hinf", hinf_channels=c, h2_channels=())
        run("pure_h2", hinf_channels=(), h2_channels=c)
    if pairs is None:
        pairs = [(hi, h2) for hi in subsets for h2 in subsets if "z1" in hi + h2]
    a0, b0 = alphas_betas[0]
    for hi, h2 in pairs:
        run("weighted", hinf_channels=hi, h2_channels=h2, alpha=a0, beta=b0)
        run("min_h2@paper", hinf_channels=hi, h2_channels=h2, objective="min_h2", gamma_bound=hip)
    for hi, h2 in partitions:
        for a, b in alphas_betas[1:]:
            run("weighted", hinf_channels=hi, h2_channels=h2, alpha=a, beta=b)
        for g in gamma_grid:
            run("min_h2", hinf_channels=hi, h2_channels=h2, objective="min_h2", gamma_bound=g)
    df = pd.DataFrame(rows)
    return df.sort_values("dist_measured", kind="stable").reset_index(drop=True)


def summarise_paper_search(df) -> dict:
    """Condense :func:`paper_mixed_search` into the facts the book states.

    Returns
    -------
    dict
        ``paper`` (ν_p, γ_p, step value), ``closest_measured`` and
        ``closest_bounds`` (the rows nearest the paper's point, as dicts),
        ``h2_lower_bounds`` (pure-H2 optimum per H2 channel: any controller
        has ‖T2‖2 at least this, so channels above ν_p cannot give the
        paper's two norm), ``unreachable_h2_channels``,
        ``front_below_paper`` (channel pairs whose LMI front at γ_p is
        below ν_p: the paper's point is achievable there but not optimal),
        ``step_range`` (min/max of ``step_30s`` over exactly stable designs)
        and ``n_step_near_paper`` (designs whose 30-s step value is within
        0.05 of the paper's).
    """
    h2p, hip, stp = _paper_point()
    pure = df[df["kind"] == "pure_h2"]
    lb = {r.h2_channels: float(r.h2_bound) for r in pure.itertuples()}
    front = df[df["kind"] == "min_h2@paper"]
    stable = df[df["exact_stable"].astype(bool)]
    mixed = df[~df["kind"].isin(["pure_h2", "pure_hinf"])]
    return {
        "paper": {"h2": h2p, "hinf": hip, "step": stp},
        "closest_measured": mixed.sort_values("dist_measured").iloc[0].to_dict(),
        "closest_bounds": mixed.sort_values("dist_bounds").iloc[0].to_dict(),
        "h2_lower_bounds": lb,
        "unreachable_h2_channels": sorted(c for c, v in lb.items() if v > h2p),
        "front_below_paper": sorted(
            f"{r.hinf_channels} | {r.h2_channels}" for r in front.itertuples() if r.h2_bound < h2p
        ),
        "step_range": (float(stable["step_30s"].min()), float(stable["step_30s"].max())),
        "n_step_near_paper": int((abs(stable["step_30s"] - stp) < 0.05).sum()),
    }


def pareto_front(hinf_channels=CHANNELS, h2_channels=CHANNELS, gammas=None, G=None, weights: Weights | None = None):
    """H2-versus-H∞ trade-off: min ‖T2‖2 subject to ‖T∞‖∞ ≤ γ over a γ grid.

    Parameters
    ----------
    hinf_channels, h2_channels : sequence of {"z1", "z2", "z3"}
        Channels (both non-empty).
    gammas : sequence of float, optional
        γ bounds; default 12 values from 1.02·γ_opt (pure-H∞ LMI optimum of
        the H∞ channel) to 4·γ_opt, geometrically spaced.  When the H2
        channel contains z2 (D_K = 0 forced) the H2 cost grows without bound
        as γ → γ_opt and the solver can fail within ~1 % of γ_opt; such
        points get ``status="failed"``.
    G, weights
        Plant and weights (default the paper's).

    Returns
    -------
    pandas.DataFrame
        Columns ``gamma_limit``, ``gamma_bound``, ``h2_bound`` (LMI),
        ``hinf_norm``, ``h2_norm`` (recomputed), ``feasible`` and
        ``status`` (``"ok"``, ``"infeasible"`` or ``"failed"`` for a solver
        failure); rows that are not ``"ok"`` have NaN norms.  Draw ``h2_bound`` against ``gamma_limit`` (the
        front) with the paper's point from :func:`auvlib.base.params.paper_values`.

    Raises
    ------
    ParameterError
        Bad channels or γ values (before any solver runs).
    """
    import pandas as pd

    check_mixed_arguments(hinf_channels, h2_channels, "min_h2", 1.0, 1.0, 1.0)
    if gammas is None:
        g0 = mixed_design(G, weights, hinf_channels=hinf_channels, h2_channels=()).info["gamma_bound"]
        gammas = g0 * np.geomspace(1.02, 4.0, 12)
    gammas = [float(_check_positive_or_none(g, "gammas")) for g in np.atleast_1d(gammas)]
    rows = []
    for g in gammas:
        try:
            d = mixed_design(
                G, weights, hinf_channels=hinf_channels, h2_channels=h2_channels, objective="min_h2", gamma_bound=g
            )
            i = d.info
            rows.append(
                {
                    "gamma_limit": g,
                    "gamma_bound": i["gamma_bound"],
                    "h2_bound": i["h2_bound"],
                    "hinf_norm": i["hinf_norm"],
                    "h2_norm": i["h2_norm"],
                    "feasible": True,
                    "status": "ok",
                }
            )
        except (InfeasibleError, SynthesisError) as e:
            rows.append(
                {
                    "gamma_limit": g,
                    "gamma_bound": np.nan,
                    "h2_bound": np.nan,
                    "hinf_norm": np.nan,
                    "h2_norm": np.nan,
                    "feasible": False,
                    "status": "infeasible" if isinstance(e, InfeasibleError) else "failed",
                }
            )
    return pd.DataFrame(rows)


__all__ = [
    "mixed_design",
    "lmi_synthesis",
    "LMIResult",
    "has_df_structure",
    "check_mixed_arguments",
    "closed_loop_norms",
    "lmi_validation",
    "textbook_problem",
    "paper_mixed_search",
    "summarise_paper_search",
    "pareto_front",
    "MATLAB_PARTITIONS",
    "step_value",
    "dc_gain_regularised",
    "CHANNELS",
    "OBJECTIVES",
    "FORMULATIONS",
    "BOUND_RTOL",
    "DEFAULT_POLE_BOUND",
    "TEXTBOOK_GAMMA_PUBLISHED",
]
