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

Most functions take the search of :func:`auvlib.study.mixed_search.paper_mixed_search` (about
110 LMI designs, too slow for an example): the examples below give them a few rows with the
columns they read.

Examples
--------
>>> from auvlib.book import objective_text, optimum_text
>>> (
...     optimum_text(2.7316),
...     objective_text({"objective": "weighted", "alpha": 1.0, "beta": 0.1}),
... )
('2.732', 'min 1·γ² + 0.1·ν²')
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.digits import bound, shown
from .mixed_texts import objective_text, optimum_text

#: Relative differences below this are solver tolerance, not information.
TOLERANCE = 1e-5


def plain_lmi_table(val: dict) -> pd.DataFrame:
    """The LMIs as published (``formulation="plain"``) against the Riccati optima.

    A stalled solve is not repeatable to the digit: its optimum is printed at two digits, its
    excess over the Riccati optimum and the condition number of its Lyapunov variable as decades.

    Parameters
    ----------
    val : dict
        :func:`auvlib.control.mixed.lmi_validation` (with ``include_plain=True``): ``val["plain"]``
        gives ``hinf_lmi``, ``h2_lmi``, ``*_rel_err`` and ``*_cond``, ``val["paper"]``
        ``hinf_riccati`` and ``h2_riccati``.

    Returns
    -------
    pandas.DataFrame
        One row each for pure H∞ (γ) and pure H2 (ν): ``Problem (paper's plant, all three
        outputs)``, ``Plain LMI``, ``Riccati``, ``Relative excess``, ``cond(Lyapunov)``.

    Examples
    --------
    >>> from auvlib.book import plain_lmi_table
    >>> plain = {"hinf_lmi": 0.93, "hinf_rel_err": 0.055, "hinf_cond": 4e9}
    >>> plain.update(h2_lmi=2.9, h2_rel_err=0.06, h2_cond=2e10)
    >>> val = {"plain": plain, "paper": {"hinf_riccati": 0.88108, "h2_riccati": 2.7316}}
    >>> plain_lmi_table(val).iloc[0, 1:].tolist()
    ['0.93', '0.8811', '~1e-01', '~1e+10']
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

    The paper's H2 row is shown twice, with the Riccati controller's norm on the exact and on
    the regularised plant (the one the LMI also uses); relative differences below
    ``TOLERANCE`` are solver tolerance and printed as a bound.

    Parameters
    ----------
    val : dict
        :func:`auvlib.control.mixed.lmi_validation`: per plant (``"paper"``, ``"textbook"``)
        ``hinf_lmi``, ``hinf_riccati``, ``hinf_rel_err``, ``h2_lmi``, ``h2_riccati``,
        ``h2_rel_err``, and for the paper's plant ``h2_riccati_regularised`` and
        ``h2_rel_err_regularised``.

    Returns
    -------
    pandas.DataFrame
        Five rows: ``Plant``, ``Problem``, ``LMI``, ``Riccati``, ``Relative difference``.

    Examples
    --------
    >>> from auvlib.book import validation_table
    >>> plant = {"hinf_lmi": 0.88109, "hinf_riccati": 0.88108, "hinf_rel_err": 1e-5}
    >>> plant.update(h2_lmi=2.7316, h2_riccati=2.7316, h2_rel_err=2e-6)
    >>> paper = dict(plant, h2_riccati_regularised=2.7316, h2_rel_err_regularised=1e-7)
    >>> t = validation_table({"paper": paper, "textbook": plant})
    >>> t.shape, t.loc[0, "Relative difference"], t.loc[1, "Relative difference"]
    ((5, 5), '~1e-05', '< 1e-05')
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
    """The single-objective optima of :func:`auvlib.study.mixed_search.paper_mixed_search`.

    Parameters
    ----------
    search : pandas.DataFrame
        The search: rows of ``kind`` ``"pure_hinf"`` (``hinf_channels``, ``gamma_bound``) and
        ``"pure_h2"`` (``h2_channels``, ``h2_bound``) are used.

    Returns
    -------
    pure_hinf : pandas.Series
        The pure-H∞ optimum γ per H∞ channel (indexed by channel, e.g. ``"z1+z3"``).
    pure_h2 : pandas.Series
        The pure-H2 optimum ν per H2 channel.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import pure_optima
    >>> search = pd.DataFrame(
    ...     {
    ...         "kind": ["pure_hinf", "pure_h2", "weighted"],
    ...         "hinf_channels": ["z1", "", "z1"],
    ...         "h2_channels": ["", "z1+z2", "z1+z2"],
    ...         "gamma_bound": [0.52, float("nan"), 0.9],
    ...         "h2_bound": [float("nan"), 2.73, 3.0],
    ...     }
    ... )
    >>> pure_hinf, pure_h2 = pure_optima(search)
    >>> pure_hinf.to_dict(), pure_h2.to_dict()
    ({'z1': 0.52}, {'z1+z2': 2.73})
    """
    pure_hinf = search[search["kind"] == "pure_hinf"].set_index("hinf_channels")
    pure_h2 = search[search["kind"] == "pure_h2"].set_index("h2_channels")
    return pure_hinf["gamma_bound"], pure_h2["h2_bound"]


def channel_optima_table(search: pd.DataFrame, unreachable) -> pd.DataFrame:
    r"""Pure-H∞ and pure-H2 optimum of every channel, and whether ν_p is reachable.

    Channels are ordered by size, then name.

    Parameters
    ----------
    search : pandas.DataFrame
        :func:`auvlib.study.mixed_search.paper_mixed_search` (the pure rows, as for
        :func:`pure_optima`).
    unreachable : collection of str
        The H2 channels whose pure-H2 optimum is above the paper's two norm
        (``summarise_paper_search(search)["unreachable_h2_channels"]``).

    Returns
    -------
    pandas.DataFrame
        ``Channel``, ``min $\|T\|_\infty$ (pure H∞)``, ``min $\|T\|_2$ (pure H2)``
        (:func:`optimum_text`; "—" where not searched) and ``H2 channel can reach $\nu_p$``.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import channel_optima_table
    >>> search = pd.DataFrame(
    ...     {
    ...         "kind": ["pure_hinf", "pure_hinf", "pure_h2", "pure_h2"],
    ...         "hinf_channels": ["z1+z2", "z1", "", ""],
    ...         "h2_channels": ["", "", "z1", "z1+z2"],
    ...         "gamma_bound": [0.88, 0.52, float("nan"), float("nan")],
    ...         "h2_bound": [float("nan"), float("nan"), 0.04, 2.73],
    ...     }
    ... )
    >>> channel_optima_table(search, ["z1+z2"]).to_numpy().tolist()
    [['z1', '0.5200', '< 0.1', 'yes'], ['z1+z2', '0.8800', '2.730', 'no']]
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
    """The mixed designs of the search (not the single-objective optima).

    Parameters
    ----------
    search : pandas.DataFrame
        :func:`auvlib.study.mixed_search.paper_mixed_search`.

    Returns
    -------
    pandas.DataFrame
        The rows whose ``kind`` is neither ``"pure_hinf"`` nor ``"pure_h2"``, in their order.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book.mixed_tables import mixed_rows
    >>> mixed_rows(pd.DataFrame({"kind": ["pure_h2", "weighted", "min_h2"]}))[
    ...     "kind"
    ... ].tolist()
    ['weighted', 'min_h2']
    """
    return search[~search["kind"].isin(["pure_hinf", "pure_h2"])]


def closest_designs_table(search: pd.DataFrame, n: int = 8) -> pd.DataFrame:
    r"""The ``n`` mixed designs nearest the paper's (γ_p, ν_p) by the distance d.

    Norms and the 30-s step value are those recomputed for each controller, at three digits
    (``"controller"``).

    Parameters
    ----------
    search : pandas.DataFrame
        :func:`auvlib.study.mixed_search.paper_mixed_search` (sorted by distance): ``kind``,
        ``hinf_channels``, ``h2_channels``, the objective's columns (:func:`objective_text`),
        ``hinf_norm``, ``h2_norm``, ``step_30s`` and ``dist_measured``.
    n : int
        Number of designs.

    Returns
    -------
    pandas.DataFrame
        ``H∞ channel``, ``H2 channel``, ``Objective``, ``$\|T_\infty\|_\infty$``,
        ``$\|T_2\|_2$``, ``$z$(30 s) (m)``, ``Distance $d$``.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import closest_designs_table
    >>> search = pd.DataFrame(
    ...     {
    ...         "kind": ["pure_h2", "weighted"],
    ...         "hinf_channels": ["", "z1"],
    ...         "h2_channels": ["z1", "z2+z3"],
    ...         "objective": ["min_h2", "weighted"],
    ...         "alpha": [float("nan"), 1.0],
    ...         "beta": [float("nan"), 1.0],
    ...         "gamma_limit": [float("nan"), float("nan")],
    ...         "hinf_norm": [float("nan"), 0.9412],
    ...         "h2_norm": [0.04, 1.6012],
    ...         "step_30s": [0.0, 0.9331],
    ...         "dist_measured": [float("nan"), 0.071],
    ...     }
    ... )
    >>> closest_designs_table(search).iloc[0].tolist()  # the pure rows are left out
    ['z1', 'z2+z3', 'min 1·γ² + 1·ν²', '0.941', '1.60', '0.933', '0.0710']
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


def step_metrics_table(designs: dict, steps: dict) -> pd.DataFrame:
    """Step metrics of Fig. 10's controllers with their order and fastest pole.

    The columns of :func:`auvlib.control.analysis.step_table`, then ``Order`` after the
    controller and the decade of the fastest closed-loop pole; for an LMI design whose fastest
    pole lies in its pole disk, the disk (the interior-point solution puts it elsewhere under
    each BLAS kernel, so only the disk is portable).

    Parameters
    ----------
    designs : dict
        ``{label: design}``, each with ``K`` and ``plant`` (and ``info["pole_bound"]`` for an
        LMI design).
    steps : dict
        The same labels → :func:`auvlib.control.analysis.closed_loop_step` responses.

    Returns
    -------
    pandas.DataFrame
        ``Controller``, ``Order``, the step metrics and ``Fastest closed-loop pole, decade (rad/s)``.

    Raises
    ------
    KeyError
        If a label of ``steps`` is not in ``designs``.

    Examples
    --------
    >>> from auvlib.book import step_metrics_table
    >>> from auvlib.control import closed_loop_step
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> study = paper_parameters()
    >>> designs = {"H∞": hinf_design_for(study)}
    >>> steps = {"H∞": closed_loop_step(designs["H∞"].K, study.plant_ss())}
    >>> t = step_metrics_table(designs, steps)
    >>> (
    ...     t.loc[0, ["Controller", "Fastest closed-loop pole, decade (rad/s)"]].tolist(),
    ...     int(t.loc[0, "Order"]),
    ... )
    (['H∞', '~1e+03'], 5)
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

    Parameters
    ----------
    h2_optimum : float
        The pure-H2 optimum of the H2 channel (a lower bound for any controller).
    h2_front : float
        The LMI front's ν at γ ≤ γ_p (an upper bound on the best achievable).
    nu_p : float
        The paper's two norm ν_p.

    Returns
    -------
    str
        "unreachable: …" when ν_p is below the optimum, "achievable, not optimal" when the
        front is below ν_p, "below the LMI front" otherwise.

    Examples
    --------
    >>> from auvlib.book.mixed_tables import verdict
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
    r"""Per channel pair of the Pareto figure: the LMI bound at γ ≤ γ_p, the pure-H2 optimum, the verdict.

    For each (H∞ channels, H2 channels) pair: the LMI bound and the recomputed two norm at
    γ ≤ γ_p, the H2 channel's pure-H2 optimum, and where the paper's pair lies (``auvlib.book.mixed_tables.verdict``).

    Parameters
    ----------
    search : pandas.DataFrame
        :func:`auvlib.study.mixed_search.paper_mixed_search`: the ``"pure_h2"`` rows and the
        ``"min_h2@paper"`` rows (``h2_bound``, ``h2_norm``) of the pairs are used.
    pairs : sequence of (tuple of str, tuple of str)
        Channel pairs, e.g. ``(("z1", "z2"), ("z3",))``.
    nu_p : float
        The paper's two norm ν_p.

    Returns
    -------
    pandas.DataFrame
        ``H∞ channel | H2 channel``, ``LMI $\nu$ at $\gamma \le \gamma_p$``,
        ``Recomputed $\|T_2\|_2$``, ``Pure-H2 optimum``, ``Paper's pair``.

    Raises
    ------
    KeyError
        If a pair was not searched at γ_p, or its H2 channel has no pure-H2 row.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import pareto_verdict_table
    >>> search = pd.DataFrame(
    ...     {
    ...         "kind": ["pure_h2", "min_h2@paper"],
    ...         "hinf_channels": ["", "z1"],
    ...         "h2_channels": ["z2+z3", "z2+z3"],
    ...         "gamma_bound": [float("nan"), 0.94],
    ...         "h2_bound": [2.73, 3.09],
    ...         "h2_norm": [2.73, 3.0912],
    ...     }
    ... )
    >>> pareto_verdict_table(search, [(("z1",), ("z2", "z3"))], nu_p=1.54).iloc[0].tolist()
    ['z1 | z2+z3', '3.09', '3.09', '2.730', 'unreachable: ν_p below the pure-H2 optimum']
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
    """The step at 30 s and at 10⁷ s on the exact plant, the regularised T(0), the slowest pole.

    The step values are exact (:func:`auvlib.control.mixed.step_value`, matrix exponential), the
    regularised DC gain is that of the loop on the plant with the integrator at −ε
    (:func:`auvlib.control.mixed.dc_gain_regularised`), and the slowest closed-loop pole and the
    controller's stability come from :func:`auvlib.control.verify.verify_design`: together they
    show that every loop creeps to 1 m, on the time scale of its near-cancelled integrator.

    Parameters
    ----------
    designs : dict
        ``{label: design}`` (H∞, H2 or mixed designs with ``K``, ``plant`` and ``shift``).

    Returns
    -------
    pandas.DataFrame
        ``Controller``, ``$z$(30 s) (m)``, ``Regularised $T(0)$``, ``$z$(10⁷ s) (m)``,
        ``Slowest closed-loop pole (rad/s)``, ``Controller stable``.

    Examples
    --------
    >>> from auvlib.book import long_time_table
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> t = long_time_table({"H∞": hinf_design_for(paper_parameters())})
    >>> t.loc[0, ["$z$(30 s) (m)", "$z$(10⁷ s) (m)", "Controller stable"]].tolist()
    ['0.934', '1.000', 'yes']
    """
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


def search_counts(search: pd.DataFrame, unreachable, nu_p: float) -> dict:
    """How the channel pairs tried at γ ≤ γ_p split.

    Parameters
    ----------
    search : pandas.DataFrame
        :func:`auvlib.study.mixed_search.paper_mixed_search` (``kind``, ``h2_channels``,
        ``h2_bound``).
    unreachable : collection of str
        The H2 channels whose pure-H2 optimum is above ν_p.
    nu_p : float
        The paper's two norm ν_p.

    Returns
    -------
    dict
        ``designs``, ``mixed``, ``pairs`` (pairs tried at γ_p), ``unreachable`` (ν_p below the
        H2 channel's optimum), ``dominated`` (LMI front at γ_p below ν_p: the paper's pair is
        achievable, not optimal) and ``inconclusive`` (neither).

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import search_counts
    >>> search = pd.DataFrame(
    ...     {
    ...         "kind": ["pure_h2", "min_h2@paper", "min_h2@paper", "min_h2@paper"],
    ...         "h2_channels": ["z1+z2", "z1+z2", "z1", "z3"],
    ...         "h2_bound": [2.73, 3.09, 0.6, 1.9],
    ...     }
    ... )
    >>> search_counts(search, ["z1+z2"], nu_p=1.54)
    {'designs': 4, 'mixed': 3, 'pairs': 3, 'unreachable': 1, 'dominated': 1, 'inconclusive':
    1}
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
