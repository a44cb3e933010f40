"""The tables of the mixed H2/H∞ chapter.

Each function returns a :class:`pandas.DataFrame` with the headers the book shows (the
paper's symbols in ``$...$``, units in the header) and every computed number already
formatted by :func:`auvlib.base.digits.shown` or :func:`auvlib.base.digits.bound`, so that the text
the chapter prints is the same under every OpenBLAS kernel. The chapter presents them
with :func:`auvlib.book.tables.styled`.

Digits: Riccati optima and LMI optima that agree with them to below 1e-5 are
well conditioned (``"robust"``, four digits). The norms and step values of the mixed
designs come out of a semidefinite program solved to the solver's tolerance and of
controllers whose fast poles are ill-conditioned, so they get three (``"controller"``).
Results of the stalled plain LMIs, condition numbers and pole decades are printed as
bounds or at two digits (``"fast"``).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.digits import bound, shown

#: Relative differences below this are solver tolerance, not information.
TOLERANCE = 1e-5


def optimum_text(x: float) -> str:
    """A single-objective optimum: ``"≈ 0"`` where K → 0 is optimal (below 1e-3),
    ``"< 0.1"`` where only the pole disk and the solver's tolerance set it.

    >>> optimum_text(2e-6), optimum_text(0.04), optimum_text(2.7316)
    ('≈ 0', '< 0.1', '2.732')
    """
    x = float(x)
    return "≈ 0" if x < 1e-3 else "< 0.1" if x < 0.1 else shown(x)


def objective_text(row) -> str:
    """The objective of one search row (a mapping with ``objective``, ``alpha``,
    ``beta``, ``gamma_limit``, ``kind``) as the chapter writes it.

    >>> objective_text({"objective": "weighted", "alpha": 1.0, "beta": 0.1})
    'min 1·γ² + 0.1·ν²'
    >>> objective_text({"objective": "min_h2", "gamma_limit": 1.5, "kind": "min_h2@paper"})
    'min ν, γ ≤ 1.5 (γ_p)'
    """
    if row["objective"] == "weighted":
        return f"min {row['alpha']:g}·γ² + {row['beta']:g}·ν²"
    paper = " (γ_p)" if row.get("kind") == "min_h2@paper" else ""
    # the bound is an input of the search (the paper's γ_p or a grid value), not a result
    return f"min ν, γ ≤ {row['gamma_limit']:g}{paper}"


def plain_lmi_table(val: dict) -> pd.DataFrame:
    """The LMIs as published (``formulation="plain"``) against the Riccati optima.

    ``val`` is :func:`auvlib.control.mixed.lmi_validation`. A stalled solve is not repeatable
    to the digit: its optimum is printed at two digits, its excess over the Riccati
    optimum and the condition number of its Lyapunov variable as decades.
    """
    plain, paper = val["plain"], val["paper"]
    rows = []
    for norm, key in (("pure H∞: $\\gamma$", "hinf"), ("pure H2: $\\nu$", "h2")):
        rows.append(
            {
                "Problem (paper's plant, all three outputs)": norm,
                "Plain LMI": shown(plain[f"{key}_lmi"], "fast"),
                "Riccati": shown(paper[f"{key}_riccati"]),
                "Relative excess": bound(plain[f"{key}_rel_err"]),
                "cond(Lyapunov)": bound(plain[f"{key}_cond"]),
            }
        )
    return pd.DataFrame(rows)


def validation_table(val: dict) -> pd.DataFrame:
    """Pure H∞ and pure H2 LMI optima against the Riccati routines, on both plants.

    ``val`` is :func:`auvlib.control.mixed.lmi_validation`; the paper's H2 row is shown twice,
    with the Riccati controller's norm on the exact and on the regularised plant.
    """
    rows = []
    for plant, label in (("paper", "paper, eq. 18"), ("textbook", "S&P Ex. 2.11")):
        v = val[plant]
        cases = [
            ("pure H∞: $\\gamma_\\mathrm{opt}$", "hinf_lmi", "hinf_riccati", "hinf_rel_err"),
            ("pure H2: $\\|T\\|_2$ (exact plant)", "h2_lmi", "h2_riccati", "h2_rel_err"),
        ]
        if plant == "paper":
            cases.append(
                (
                    "pure H2: $\\|T\\|_2$ (regularised plant)",
                    "h2_lmi",
                    "h2_riccati_regularised",
                    "h2_rel_err_regularised",
                )
            )
        for problem, lmi, riccati, err in cases:
            rows.append(
                {
                    "Plant": label,
                    "Problem": problem,
                    "LMI": shown(v[lmi]),
                    "Riccati": shown(v[riccati]),
                    "Relative difference": bound(v[err], floor=TOLERANCE),
                }
            )
    return pd.DataFrame(rows)


def pure_optima(search: pd.DataFrame) -> tuple[pd.Series, pd.Series]:
    """The single-objective optima of :func:`auvlib.control.mixed.paper_mixed_search`.

    Returns ``(pure_hinf, pure_h2)``: the pure-H∞ optimum γ per H∞ channel and the
    pure-H2 optimum ν per H2 channel (Series indexed by channel, e.g. ``"z1+z3"``).
    """
    pure_hinf = search[search["kind"] == "pure_hinf"].set_index("hinf_channels")
    pure_h2 = search[search["kind"] == "pure_h2"].set_index("h2_channels")
    return pure_hinf["gamma_bound"], pure_h2["h2_bound"]


def channel_optima_table(search: pd.DataFrame, unreachable) -> pd.DataFrame:
    """Pure-H∞ and pure-H2 optimum of every channel, and whether ν_p is reachable.

    ``unreachable`` lists the H2 channels whose pure-H2 optimum is above the paper's
    two norm (``summarise_paper_search(search)["unreachable_h2_channels"]``).
    Channels are ordered by size, then name.
    """
    pure_hinf, pure_h2 = pure_optima(search)
    chans = sorted(set(pure_hinf.index) | set(pure_h2.index), key=lambda c: (c.count("+"), c))
    return pd.DataFrame(
        {
            "Channel": chans,
            "min $\\|T\\|_\\infty$ (pure H∞)": [optimum_text(pure_hinf[c]) if c in pure_hinf else "—" for c in chans],
            "min $\\|T\\|_2$ (pure H2)": [optimum_text(pure_h2[c]) if c in pure_h2 else "—" for c in chans],
            "H2 channel can reach $\\nu_p$": ["no" if c in unreachable else "yes" for c in chans],
        }
    )


def mixed_rows(search: pd.DataFrame) -> pd.DataFrame:
    """The mixed designs of the search (not the single-objective optima)."""
    return search[~search["kind"].isin(["pure_hinf", "pure_h2"])]


def closest_designs_table(search: pd.DataFrame, n: int = 8) -> pd.DataFrame:
    """The ``n`` mixed designs nearest the paper's (γ_p, ν_p) by the distance d.

    ``search`` is :func:`auvlib.control.mixed.paper_mixed_search` (sorted by distance).
    Norms and the 30-s step value are recomputed for each controller.
    """
    rows = mixed_rows(search).head(n)
    return pd.DataFrame(
        {
            "H∞ channel": rows["hinf_channels"].to_numpy(),
            "H2 channel": rows["h2_channels"].to_numpy(),
            "Objective": [objective_text(r) for _, r in rows.iterrows()],
            "$\\|T_\\infty\\|_\\infty$": [shown(x, "controller") for x in rows["hinf_norm"]],
            "$\\|T_2\\|_2$": [shown(x, "controller") for x in rows["h2_norm"]],
            "$z$(30 s) (m)": [shown(x, "controller") for x in rows["step_30s"]],
            "Distance $d$": [shown(x, "controller") for x in rows["dist_measured"]],
        }
    )


def search_counts(search: pd.DataFrame, unreachable, nu_p: float) -> dict:
    """How the channel pairs tried at γ ≤ γ_p split.

    Returns a dict with ``designs``, ``mixed``, ``pairs`` (pairs tried at γ_p),
    ``unreachable`` (ν_p below the H2 channel's optimum), ``dominated`` (LMI front at
    γ_p below ν_p) and ``inconclusive`` (neither).
    """
    at_paper = search[search["kind"] == "min_h2@paper"]
    out = at_paper["h2_channels"].isin(list(unreachable))
    dominated = ~out & (at_paper["h2_bound"] < nu_p)
    return {
        "designs": len(search),
        "mixed": len(mixed_rows(search)),
        "pairs": len(at_paper),
        "unreachable": int(out.sum()),
        "dominated": int(dominated.sum()),
        "inconclusive": int((~out & ~dominated).sum()),
    }


def step_metrics_table(designs: dict, steps: dict) -> pd.DataFrame:
    """Step metrics of Fig. 10's controllers with their order and fastest pole.

    ``designs`` maps a label to a design (``K``, ``plant``), ``steps`` the same labels
    to :func:`auvlib.control.analysis.closed_loop_step` responses. The columns of
    :func:`auvlib.control.analysis.step_table`, then ``Order`` after the controller and the
    decade of the fastest closed-loop pole.
    """
    from ..control.analysis import step_table

    table = step_table(steps)
    table.insert(1, "Order", [designs[k].K.nstates for k in steps])
    table["Fastest closed-loop pole, decade (rad/s)"] = [_fastest_pole_text(designs[k]) for k in steps]
    return table


def _fastest_pole_text(design) -> str:
    """The fastest closed-loop pole as its decade; for an LMI design, the pole disk it lies in.

    The LMI optimum leaves the recovered controller's fast dynamics free inside the pole disk:
    the interior-point solution lands elsewhere under each BLAS kernel (the closest mixed design's
    fastest pole: 106 rad/s under Haswell, 806 under Sandybridge), so only the disk is portable.
    """
    from ..control.loops import loop_functions

    fastest = float(np.max(np.abs(loop_functions(design.plant, design.K).poles)))
    disk = getattr(design, "info", {}).get("pole_bound")
    if disk and fastest <= disk:
        return f"≤ {disk:.0e} (pole disk)"
    return bound(fastest)


def verdict(h2_optimum: float, h2_front: float, nu_p: float) -> str:
    """Where the paper's pair lies for one channel pair.

    >>> verdict(2.73, 3.09, 1.54)
    'unreachable: ν_p below the pure-H2 optimum'
    >>> verdict(0.0, 0.60, 1.54)
    'achievable, not optimal'
    """
    if h2_optimum > nu_p:
        return "unreachable: ν_p below the pure-H2 optimum"
    if h2_front < nu_p:
        return "achievable, not optimal"
    return "below the LMI front"


def pareto_verdict_table(search: pd.DataFrame, pairs, nu_p: float) -> pd.DataFrame:
    """For each (H∞ channels, H2 channels) pair of the Pareto figure: the LMI bound and
    recomputed two norm at γ ≤ γ_p, the channel's pure-H2 optimum, and the verdict.
    """
    _, pure_h2 = pure_optima(search)
    at_paper = search[search["kind"] == "min_h2@paper"].set_index(["hinf_channels", "h2_channels"])
    rows = []
    for hi_c, h2_c in pairs:
        key = ("+".join(hi_c), "+".join(h2_c))
        r = at_paper.loc[key]
        rows.append(
            {
                "H∞ channel | H2 channel": f"{key[0]} | {key[1]}",
                "LMI $\\nu$ at $\\gamma \\le \\gamma_p$": shown(r["h2_bound"], "controller"),
                "Recomputed $\\|T_2\\|_2$": shown(r["h2_norm"], "controller"),
                "Pure-H2 optimum": optimum_text(pure_h2[key[1]]),
                "Paper's pair": verdict(pure_h2[key[1]], r["h2_bound"], nu_p),
            }
        )
    return pd.DataFrame(rows)


def long_time_table(designs: dict) -> pd.DataFrame:
    """The step at 30 s and at 10⁷ s on the exact plant, the regularised T(0), the
    slowest closed-loop pole and whether the controller is stable."""
    from ..control.mixed import dc_gain_regularised, step_value
    from ..control.verify import verify_design

    rows = []
    for label, d in designs.items():
        v = verify_design(d)
        rows.append(
            {
                "Controller": label,
                "$z$(30 s) (m)": shown(step_value(d), "controller"),
                "Regularised $T(0)$": shown(dc_gain_regularised(d), "controller"),
                "$z$(10⁷ s) (m)": shown(step_value(d, 1e7)),
                "Slowest closed-loop pole (rad/s)": shown(v.slowest_pole, "fast"),
                "Controller stable": "yes" if v.controller_stable else "no",
            }
        )
    return pd.DataFrame(rows)
