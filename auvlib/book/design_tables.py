"""Tables of the mixed-sensitivity chapter: weights, γ, controller, verification, reduction.

Each function takes the objects the chapter already has (a :class:`~auvlib.control.synthesis.Design`,
its weights) and returns a :class:`pandas.DataFrame` of display strings, digits from
:mod:`auvlib.base.digits`, for :func:`auvlib.book.tables.styled`.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from ..base.digits import shown, sig
from ..control.norms import hinf_norm
from ..control.theory import decade, format_roots, output_injection_poles
from ..control.verify import NORM_ACCURACY, below_decision


def weights_table(weights, G, speed: float):
    """The eq. 18 weights and the plant: expression, poles and zeros.

    Returns
    -------
    pandas.DataFrame
        ``Block``, ``Transfer function``, ``Poles``, ``Zeros``.
    """
    rows = [
        {
            "Block": f"$W_{name[1]}$",
            "Transfer function": expr,
            "Poles": format_roots(getattr(weights, name).poles()) or "—",
            "Zeros": format_roots(getattr(weights, name).zeros()) or "—",
        }
        for name, expr in weights.expressions().items()
    ]
    rows.append(
        {
            "Block": f"$G$ at U = {speed:g} m/s",
            "Transfer function": "eq. 9–11",
            "Poles": format_roots(G.poles()),
            "Zeros": format_roots(G.zeros()) or "—",
        }
    )
    return pd.DataFrame(rows)


def gamma_table(design, paper_gamma: float):
    """γ_opt, the level used and the paper's γ, with the differences.

    Returns
    -------
    pandas.DataFrame
        ``Level``, ``γ``, ``Against the paper's γ``.
    """
    rows = [
        ("$\\gamma_{\\mathrm{opt}}$ (bisection on SLICOT sb10fd)", design.gamma_opt),
        (f"$\\gamma$ used $= {design.backoff:g}\\,\\gamma_{{\\mathrm{{opt}}}}$", design.gamma),
        ("paper's $\\gamma$ (Section 6)", paper_gamma),
    ]
    return pd.DataFrame(
        {
            "Level": [r[0] for r in rows],
            "$\\gamma$": [shown(r[1]) for r in rows],
            "Against the paper's $\\gamma$": [
                f"{(g - paper_gamma) / paper_gamma:+.2%}" if g != paper_gamma else "—" for _, g in rows
            ],
        }
    )


def controller_table(design):
    """Order, poles, zeros of the central controller and the filter eigenvalues.

    Returns
    -------
    pandas.DataFrame
        ``Property``, ``Value``; the fastest pole printed with the digits of kind ``fast``.
    """
    K = design.K
    poles = np.linalg.eigvals(np.asarray(K.A))
    fast = int(np.argmax(np.abs(poles)))
    rows = [
        ("order", f"{design.controller_order} states"),
        ("poles (rad/s)", format_roots(np.delete(poles, fast))),
        ("fastest pole (rad/s)", f"−{shown(abs(poles[fast]), 'fast')}"),
        ("zeros (rad/s)", format_roots(K.zeros(), sig=sig("controller"))),
        ("eigenvalues of $A - B_1 D_{21}^{-1} C_2$", format_roots(output_injection_poles(design.P))),
    ]
    return pd.DataFrame(rows, columns=["Property", "Value"])


def condition_table(design):
    """SLICOT sb10fd's reciprocal condition estimates; ill-posed ones as a decade bound."""
    names = ("control transformation", "measurement transformation", "X-Riccati", "Y-Riccati")
    return pd.DataFrame(
        {
            "SLICOT sb10fd estimate": names,
            "Reciprocal condition": [shown(x) if x > 1e-3 else decade(x) for x in design.rcond],
        }
    )


def verification_table(design, verification, loops):
    """The independent check on the exact plant (:func:`auvlib.control.verify.verify_design`).

    Returns
    -------
    pandas.DataFrame
        ``Check``, ``Result``.
    """
    v = verification
    rows = [
        ("closed loop internally stable (S, T, KS, GS)", v.stability),
        ("slowest closed-loop pole (rad/s)", f"−{shown(abs(v.slowest_pole), 'fast')}"),
        ("$\\|[W_1S;\\ W_2KS;\\ W_3T]\\|_\\infty$", shown(v.hinf_norm)),
        ("$\\|CL\\|_\\infty \\le \\gamma$ (to 0.1 %)", v.norm_check or "—"),
        ("$\\|CL\\|_\\infty < 1$ (eq. 16)", below_decision(v.hinf_norm, 1.0, NORM_ACCURACY)),
        ("$\\|S\\|_\\infty$", shown(hinf_norm(loops.S)[0])),
        ("$\\|T\\|_\\infty$", shown(hinf_norm(loops.T)[0])),
        ("$\\|KS\\|_\\infty$ (rad/m)", shown(hinf_norm(loops.KS)[0])),
    ]
    return pd.DataFrame(rows, columns=["Check", "Result"])


def reduction_study(design, order: int, methods):
    """Reduce the controller to ``order`` by each method and verify each on the exact plant.

    Returns
    -------
    table : pandas.DataFrame
        ``Method``, ``Order``, relative error, loop stable, ‖CL‖∞ and its two tests,
        the fastest pole, the feedthrough and the zeros of the reduced controller.
    reduced : dict
        Method → reduced controller.
    closed : dict
        ``"full"`` and each method whose loop is stable → weighted closed loop (eq. 17).
    """
    from ..control.analysis import reduce_controller
    from ..control.verify import verify_design

    K = design.K
    reduced, closed, rows = {}, {"full": design.P_exact.lft(K, 1, 1)}, []
    nK, _ = hinf_norm(K)
    for method in methods if design.controller_order > order else ():
        Kr = reduce_controller(K, order, method)
        vr = verify_design(dataclasses.replace(design, K=Kr))
        reduced[method] = Kr
        if vr.closed_loop_stable:
            closed[method] = design.P_exact.lft(Kr, 1, 1)
        rows.append(
            {
                "Method": method,
                "Order": Kr.nstates,
                "$\\|K - K_r\\|_\\infty / \\|K\\|_\\infty$": shown(hinf_norm(K - Kr)[0] / nK),
                "Loop stable": vr.stability,
                "$\\|CL\\|_\\infty$": shown(vr.hinf_norm),
                "$< 1$": "yes" if vr.hinf_norm < 1 else "no",
                "$\\le \\gamma$": "yes" if vr.hinf_norm <= design.gamma * (1 + 1e-3) else "no",
                "Fastest pole (rad/s)": shown(vr.controller_fastest_pole, "fast"),
                "$D_K$ (rad/m)": shown(float(np.asarray(Kr.D)[0, 0])),
                "Zeros (rad/s)": format_roots(Kr.zeros(), sig=sig("controller"), far=1e4),
            }
        )
    return pd.DataFrame(rows), reduced, closed
