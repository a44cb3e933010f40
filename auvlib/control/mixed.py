"""Mixed H2/H∞ output-feedback synthesis by LMIs (paper Section 6, Fig. 10).

The paper reports a "mixed H2-H∞ controller" (a two norm, an infinity norm
and a unit step that settles at 1.5 m; values in ``data/paper_values.json``)
without saying which outputs of ``T_y1u1 = [W1 S; W2 R; W3 T]`` (eq. 17) form
which channel or what was minimised.  This module provides the synthesis
with those choices explicit (:func:`~auvlib.control.mixed.mixed_design`) and validates it against the
Riccati routines of :mod:`auvlib.control.synthesis` (:func:`~auvlib.control.mixed.lmi_validation`); the
study searches the plausible choices
(:func:`~auvlib.study.mixed_search.paper_mixed_search`,
:func:`~auvlib.study.mixed_search.pareto_front`).  The LMI solves themselves are
:func:`~auvlib.control.lmi.lmi_synthesis`.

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
  ``[[−𝒳, 𝒜/ρ], [𝒜ᵀ/ρ, −𝒳]] ≼ 0``, default ρ = :data:`~auvlib.control.lmi.DEFAULT_POLE_BOUND`.

Objectives: ``"weighted"`` minimises ``α g + β q`` (MATLAB ``h2hinfsyn`` /
``hinfmix``: ``α‖T∞‖∞² + β‖T2‖2²``); ``"min_h2"`` minimises ``q`` subject to
``g ≤ γ_bound²``.  An empty H2 channel gives the pure H∞ problem and an empty
H∞ channel the pure H2 problem.

Why the plain LMI stalls on this plant, and the fix
---------------------------------------------------
Measured with :func:`~auvlib.control.mixed.lmi_validation` (key ``"plain"``): SGC97's LMIs solved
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
   :data:`~auvlib.control.synthesis.DEFAULT_BACKOFF`), so Y becomes singular, while
   W2 = 0.001 makes the useful range of M̂ Y⁻¹ span many decades.

What is done — each measure is exact or changes the optimum by less than
1e-6 relative on both validation plants (see :func:`~auvlib.control.mixed.lmi_validation`):

* **DF reduction** (``formulation="df"``, chosen automatically when
  :func:`~auvlib.control.lmi.has_df_structure` holds).  The X-block is eliminated analytically.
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
  :func:`~auvlib.control.synthesis.hinf_gamma_opt`, whose bisection is misled there by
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
  while the objective improves, at most ``MAX_PASSES`` solves.  This
  takes the first solve's 3e-4 error in γ to ~1e-7.

The cvxpy problems of the DF formulation are parametrised (DPP) and cached
per problem structure, so a design costs ~0.1 s (``benchmarks/bench_mixed.py``).

Every solve's controller is checked before it is accepted: the closed-loop
norms are recomputed with :mod:`auvlib.control.norms` on the regularised plant and
must lie within the LMI bounds (relative slack ``BOUND_RTOL`` of
``auvlib.control.lmi``) with a stable loop; the best accepted pass is returned.
:func:`~auvlib.control.mixed.mixed_design` also checks the loop on the exact plant with
:func:`~auvlib.control.verify.verify_design`.
"""

from __future__ import annotations

import time

import control as ct
import numpy as np
import scipy.linalg as la

from ..base.design_checks import CHANNELS, FORMULATIONS, OBJECTIVES, check_mixed_arguments
from ..base.errors import ParameterError
from .lmi import (
    lmi_synthesis,
)
from .loops import loop_functions
from .plant import DEFAULT_SHIFT, regularise
from .synthesis import Design, prepare
from .verify import verify_design
from .weights import Weights, make_weights

#: γ Skogestad & Postlethwaite (2005, *Multivariable Feedback Control*, 2nd
#: ed., Example 2.11) report for their S/KS design; a published reference
#: value (two digits) that :func:`~auvlib.control.mixed.lmi_validation` shows next to ours.
TEXTBOOK_GAMMA_PUBLISHED = 1.37

#: Time (s) at which :func:`~auvlib.control.mixed.step_value` reads the unit-step response (Fig. 10 spans 30 s).
STEP_TIME = 30.0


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

    The paper's "mixed H2-H∞ controller" (Section 6, Fig. 10) with the choices it does
    not state made explicit: which outputs of eq. 17 form the H∞ and the H2 channel,
    and what is minimised.  The LMIs are solved by
    :func:`~auvlib.control.lmi.lmi_synthesis` on the regularised plant; the loop is then
    checked on the exact plant.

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
    alpha, beta : float, optional
        Non-negative weights of γ² and ν² in ``"weighted"``.
    gamma_bound : float, optional
        Bound on ‖T∞‖∞ (> 0).
    shift : float, optional
        jω-axis shift ε of the integrator for synthesis (rad/s).
    formulation : {"auto", "df", "full", "plain"}, optional
        Keyword-only.  LMI formulation (see :func:`~auvlib.control.lmi.lmi_synthesis`
        and :mod:`auvlib.control.mixed`).
    pole_bound : float, None or "auto", optional
        Keyword-only.  Radius ρ (rad/s) of the closed-loop pole disk ``|s| <= ρ``; None
        for none.  ``"auto"``: :data:`~auvlib.control.lmi.DEFAULT_POLE_BOUND` for the DF
        formulation, none for the full one (there the disk applies to the
        observer poles too and, with the common Lyapunov matrix, costs
        measurably: 0.3 % in γ at ρ = 10³ on a noisy variant of the plant).

    Returns
    -------
    Design
        ``method="mixed"``.  ``gamma`` is the LMI γ when the H∞ channel is
        all of P's performance outputs (so :func:`~auvlib.control.verify.verify_design` checks the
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
        Bad arguments (see :func:`~auvlib.base.design_checks.check_mixed_arguments`), before
        any solver runs; also a channel naming z3 when W3 = 0.
    WeightError, PlantError
        From :func:`~auvlib.control.synthesis.prepare`, or an H2 output whose
        feedthrough no controller removes.
    InfeasibleError
        ``gamma_bound`` below the achievable H∞ level.
    SynthesisError
        Solver failure, or no solve produced a controller whose recomputed
        norms lie within the LMI bounds (slack ``BOUND_RTOL``, 1e-3) with a
        stable loop on the regularised plant.

    Examples
    --------
    Pure H∞ and pure H2 reproduce the Riccati optima (to the accuracy of γ_opt's
    bisection, 3e-4):

    >>> from auvlib.control import h2_design, hinf_design, mixed_design, verify_design
    >>> d = mixed_design(hinf_channels=("z1", "z2", "z3"), h2_channels=())
    >>> abs(d.info["gamma_bound"] / hinf_design().gamma_opt - 1) < 1e-3
    True
    >>> d = mixed_design(hinf_channels=(), h2_channels=("z1", "z2", "z3"))
    >>> abs(d.info["h2_bound"] / verify_design(h2_design()).h2_norm - 1) < 1e-4
    True

    A mixed design, with its certified bounds and the recomputed norms:

    >>> d = mixed_design(hinf_channels=("z1",), h2_channels=("z2", "z3"),
    ...                  objective="min_h2", gamma_bound=1.5)
    >>> d.info["hinf_norm"] <= d.info["gamma_bound"] <= 1.5 * (1 + 1e-6)
    True
    >>> d.info["h2_norm"] <= d.info["h2_bound"] * (1 + 1e-3)
    True
    >>> d.info["formulation"], d.info["exact_stable"]
    ('df', True)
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

    Examples
    --------
    Our γ_opt against the book's published 1.37 (``TEXTBOOK_GAMMA_PUBLISHED``):

    >>> from auvlib.control import hinf_design, textbook_problem
    >>> tb = textbook_problem()
    >>> hinf_design(tb["G"], tb["weights_hinf"]).gamma_opt
    1.366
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
    of :func:`~auvlib.control.mixed.textbook_problem`.

    Parameters
    ----------
    include_plain : bool, optional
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
    >>> from auvlib.control import lmi_validation
    >>> v = lmi_validation(include_plain=False)
    >>> v["paper"]["hinf_rel_err"] < 1e-3 and v["textbook"]["h2_rel_err"] < 1e-4
    True
    >>> v["paper"]["exact_stable"], v["textbook"]["hinf_published"]
    (True, 1.37)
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

    The paper reads the mixed design's step off Fig. 10 ("settles at 1.5 m"); this is
    the value the study compares with it.

    Parameters
    ----------
    design : Design
        A design (its exact plant and controller are used).
    t : float, optional
        Time in s (default ``STEP_TIME``, 30 s, the span of Fig. 10).

    Returns
    -------
    float
        z(t) for a unit step of the depth reference (m per m).

    Examples
    --------
    The exact plant's integrator takes the step to 1, slowly (a near-cancelled pole
    at about −1e-4 rad/s):

    >>> from auvlib.control import hinf_design, step_value
    >>> d = hinf_design()
    >>> step_value(d), step_value(d, t=1e5)
    (0.93, 1.0)
    """
    T = loop_functions(design.plant, design.K).T
    A, B, C, D = (np.asarray(M, float) for M in (T.A, T.B, T.C, T.D))
    n = A.shape[0]
    E = la.expm(np.block([[A, B], [np.zeros((1, n)), np.zeros((1, 1))]]) * t)
    return float((C @ E[:n, n:] + D)[0, 0])


def dc_gain_regularised(design) -> float:
    """DC gain T(0) of the loop on the regularised plant (integrator at −ε).

    Below 1, because the regularised plant has no integrator; on the exact plant
    T(0) = 1.

    Parameters
    ----------
    design : Design
        A design with its ``plant`` and ``shift``.

    Returns
    -------
    float
        T_ε(0).

    Examples
    --------
    >>> from auvlib.control import dc_gain_regularised, hinf_design
    >>> dc_gain_regularised(hinf_design())
    0.93
    """
    Greg, _ = regularise(design.plant, design.shift, warn=False)
    T = loop_functions(Greg, design.K).T
    A, B, C, D = (np.asarray(M, float) for M in (T.A, T.B, T.C, T.D))
    return float((D - C @ np.linalg.solve(A, B))[0, 0])


__all__ = [
    "mixed_design",
    "check_mixed_arguments",
    "lmi_validation",
    "textbook_problem",
    "step_value",
    "dc_gain_regularised",
    "CHANNELS",
    "OBJECTIVES",
    "FORMULATIONS",
    "TEXTBOOK_GAMMA_PUBLISHED",
]
