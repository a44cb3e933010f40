r"""Tables of the mixed-sensitivity chapter: weights, γ, controller, verification, reduction.

Each function takes the objects the chapter already has (a :class:`~auvlib.control.synthesis.Design`,
its weights) and returns a :class:`pandas.DataFrame` of display strings, digits from
:mod:`auvlib.base.digits`, for :func:`auvlib.book.tables.styled`.

Examples
--------
>>> from auvlib.book import gamma_table
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> from auvlib.base import paper_values
>>> paper_gamma = paper_values()["hinf_gamma"]["value"]
>>> table = gamma_table(hinf_design_for(paper_parameters()), paper_gamma)
>>> col = table["$\\gamma$"].tolist()
>>> len(col), float(col[0]) < float(col[1]), float(col[2]) == round(paper_gamma, 4)
(3, True, True)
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
    """The eq. 18 weights and the plant (eq. 9–11): expression, poles and zeros.

    Parameters
    ----------
    weights : auvlib.control.weights.Weights
        :math:`W_1`, :math:`W_2`, :math:`W_3` of eq. 17, with the expressions they were made from.
    G : control.TransferFunction
        The fin-to-depth plant z/δs (eq. 9 × eq. 10).
    speed : float
        Forward speed U (m/s) of ``G``, for the label.

    Returns
    -------
    pandas.DataFrame
        ``Block``, ``Transfer function``, ``Poles``, ``Zeros`` (rad/s; "—" where there are none).

    Examples
    --------
    >>> from auvlib.book import weights_table
    >>> from auvlib.study import paper_parameters
    >>> study = paper_parameters()
    >>> t = weights_table(study.weights(), study.plant(), study.speed)
    >>> for block, poles in t[["Block", "Poles"]].to_numpy():
    ...     print(f"{block:18} {poles}")
    $W_1$              -1, -3
    $W_2$              —
    $W_3$              —
    $G$ at U = 1 m/s   0, -0.41 ± 0.7224j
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
    r"""γ_opt, the level used and the paper's γ (Section 6), with the differences.

    Parameters
    ----------
    design : auvlib.control.synthesis.Design
        The H∞ design (``gamma_opt``, ``gamma`` and ``backoff`` are used).
    paper_gamma : float
        The γ the paper reports (``hinf_gamma`` of ``data/paper_values.json``).

    Returns
    -------
    pandas.DataFrame
        ``Level``, ``γ``, ``Against the paper's γ`` (relative difference in %).

    Examples
    --------
    >>> from auvlib.book import gamma_table
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.base import paper_values, shown
    >>> design = hinf_design_for(paper_parameters())
    >>> paper = paper_values()["hinf_gamma"]["value"]
    >>> t = gamma_table(design, paper)
    >>> levels = [design.gamma_opt, design.gamma, paper]
    >>> t["$\\gamma$"].tolist() == [shown(g) for g in levels]
    True
    >>> t["Against the paper's $\\gamma$"].iloc[-1]
    '—'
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

    The fastest pole is set apart: it depends on how close γ is to γ_opt and is an eigenvalue
    of an ill-conditioned matrix, so it is printed with the digits of kind ``"fast"``; the
    zeros with those of kind ``"controller"``.

    Parameters
    ----------
    design : auvlib.control.synthesis.Design
        The H∞ design.

    Returns
    -------
    pandas.DataFrame
        ``Property``, ``Value``: order, the other poles, the fastest pole, the zeros (rad/s) and
        the eigenvalues of :math:`A - B_1 D_{21}^{-1} C_2` of the regularised generalised plant.

    Examples
    --------
    >>> from auvlib.book import controller_table
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> t = controller_table(hinf_design_for(paper_parameters()))
    >>> t.loc[0].tolist()
    ['order', '5 states']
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
    """SLICOT sb10fd's reciprocal condition estimates; ill-posed ones as a decade bound.

    Estimates of 1e-3 or less are printed as their decade (:func:`auvlib.control.theory.decade`),
    whose digits differ between machines; a zero (the filter Riccati equation solved by Y = 0) is
    printed as 0.

    Parameters
    ----------
    design : auvlib.control.synthesis.Design
        The H∞ design (``rcond``: four estimates).

    Returns
    -------
    pandas.DataFrame
        ``SLICOT sb10fd estimate`` (control and measurement transformations, X- and
        Y-Riccati equations) and ``Reciprocal condition``.

    Examples
    --------
    >>> from auvlib.book import condition_table
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> t = condition_table(hinf_design_for(paper_parameters()))
    >>> t["Reciprocal condition"].tolist()[
    ...     :2
    ... ]  # the two transformations are perfectly conditioned
    ['1.000', '1.000']
    """
    names = ("control transformation", "measurement transformation", "X-Riccati", "Y-Riccati")
    return pd.DataFrame(
        {
            "SLICOT sb10fd estimate": names,
            "Reciprocal condition": [shown(x) if x > 1e-3 else decade(x) for x in design.rcond],
        }
    )


def verification_table(design, verification, loops):
    """The independent check on the exact plant (:func:`auvlib.control.verify.verify_design`).

    Internal stability through S, T, KS and GS, the slowest closed-loop pole, the weighted norm
    of eq. 17 and its two tests (against γ, and against 1 as eq. 16 asks, decided with
    :data:`auvlib.control.verify.NORM_ACCURACY`), and the peaks of the loop functions (eq. 15).

    Parameters
    ----------
    design : auvlib.control.synthesis.Design
        The H∞ design.
    verification : auvlib.control.verify.Verification
        ``verify_design(design)``.
    loops : auvlib.control.loops.LoopFunctions
        ``loop_functions(design.plant, design.K)``.

    Returns
    -------
    pandas.DataFrame
        ``Check``, ``Result``.

    Examples
    --------
    >>> from auvlib.book import verification_table
    >>> from auvlib.control import loop_functions, verify_design
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> design = hinf_design_for(paper_parameters())
    >>> t = verification_table(
    ...     design, verify_design(design), loop_functions(design.plant, design.K)
    ... )
    >>> t["Result"].tolist()[:5]
    ['yes', '−9.3e-05', '0.8855', 'yes', 'yes']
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
    r"""Reduce the controller to ``order`` by each method and verify each on the exact plant.

    Each reduced controller (:func:`auvlib.control.analysis.reduce_controller`) is closed around
    the exact plant and the weighted norm of eq. 17 recomputed
    (:func:`auvlib.control.verify.verify_design`); nothing is reduced when the controller is
    not above ``order``.

    Parameters
    ----------
    design : auvlib.control.synthesis.Design
        The H∞ design whose controller is reduced.
    order : int
        Target number of states (the paper reports four).
    methods : sequence of str
        Names of :data:`auvlib.control.analysis.REDUCTION_METHODS`.

    Returns
    -------
    table : pandas.DataFrame
        ``Method``, ``Order``, relative error :math:`\|K - K_r\|_\infty / \|K\|_\infty`, loop
        stable, ‖CL‖∞ and its two tests (``< 1``, eq. 16, and ``≤ γ``), the fastest pole, the
        feedthrough :math:`D_K` (rad/m) and the zeros of the reduced controller.
    reduced : dict
        Method → reduced controller.
    closed : dict
        ``"full"`` and each method whose loop is stable → weighted closed loop (eq. 17).

    Raises
    ------
    ValueError
        If a method is not one of :data:`auvlib.control.analysis.REDUCTION_METHODS`.

    Examples
    --------
    >>> from auvlib.book import reduction_study
    >>> from auvlib.control import REDUCTION_METHODS
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> table, reduced, closed = reduction_study(
    ...     hinf_design_for(paper_parameters()), 4, REDUCTION_METHODS
    ... )
    >>> table[["Method", "Order", "$< 1$"]].to_numpy().tolist()
    [['balanced-truncation', 4, 'no'], ['balanced-residualisation', 4, 'no'],
    ['modal-residualisation', 4, 'yes']]
    >>> sorted(closed)
    ['balanced-residualisation', 'balanced-truncation', 'full', 'modal-residualisation']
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
