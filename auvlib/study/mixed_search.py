"""The search for the paper's mixed H2/H∞ design (Section 6, Fig. 10).

The paper reports the two norm and the infinity norm of its mixed design and the value at
which its step settles (``mixed_h2_norm``, ``mixed_hinf_norm`` and
``mixed_step_final_value`` of ``data/paper_values.json``), but names neither the channels of the two
objectives nor the objective. :func:`paper_mixed_search` designs every plausible reading
(:func:`~auvlib.control.mixed.mixed_design`, LMI synthesis),
:func:`summarise_paper_search` condenses it into the facts the book states, and
:func:`pareto_front` traces the H2-versus-H∞ trade-off of one reading.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from ..base.design_checks import CHANNELS, _check_positive_or_none, check_mixed_arguments
from ..base.errors import WeightError
from ..base.result_cache import cached_result
from ..control.lmi import (
    closed_loop_norms,
)
from ..control.mixed import (
    dc_gain_regularised,
    mixed_design,
    step_value,
)
from ..control.synthesis import InfeasibleError, SynthesisError
from ..control.weights import Weights

__all__ = [
    "MATLAB_PARTITIONS",
    "paper_mixed_search",
    "pareto_front",
    "summarise_paper_search",
]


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
    is read from :func:`~auvlib.base.params.paper_values`.  Candidates, on the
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
    About 110 designs, 10–20 s. Within one ``make test`` it is computed once per input
    and the other processes read it (:func:`~auvlib.base.result_cache.cached_result`).

    Parameters
    ----------
    G : control.TransferFunction, optional
        Plant (default the paper's, eq. 9–11).
    weights : auvlib.control.weights.Weights, optional
        Weights (default eq. 18).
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

    Raises
    ------
    auvlib.base.errors.ParameterError
        A channel pair, (α, β) or γ bound that :func:`~auvlib.control.mixed.mixed_design`
        refuses for a reason other than infeasibility (such candidates are not skipped).

    Examples
    --------
    The full search takes some seconds; one channel pair and no partitions keep the
    example short (the 14 single-objective optima are always designed):

    >>> from auvlib.study import paper_mixed_search, summarise_paper_search
    >>> df = paper_mixed_search(pairs=[(("z1",), ("z2", "z3"))], partitions=[])
    >>> sorted(df["kind"].unique())
    ['min_h2@paper', 'pure_h2', 'pure_hinf', 'weighted']
    >>> from auvlib.base import paper_values
    >>> s = summarise_paper_search(df)
    >>> pv = paper_values()
    >>> s["paper"] == {
    ...     "h2": pv["mixed_h2_norm"]["value"],
    ...     "hinf": pv["mixed_hinf_norm"]["value"],
    ...     "step": pv["mixed_step_final_value"]["value"],
    ... }
    True
    >>> s["unreachable_h2_channels"], s["front_below_paper"]
    (['z1+z2', 'z1+z2+z3', 'z1+z3'], ['z1 | z2+z3'])
    >>> s["n_step_near_paper"]
    0
    """
    inputs = (G, weights, alphas_betas, gamma_grid, pairs, partitions)
    return cached_result("paper_mixed_search", inputs, lambda: _paper_mixed_search(*inputs))


def _paper_mixed_search(G, weights, alphas_betas, gamma_grid, pairs, partitions):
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

    Parameters
    ----------
    df : pandas.DataFrame
        A search of :func:`paper_mixed_search` (its columns ``kind``,
        ``hinf_channels``, ``h2_channels``, ``h2_bound``, ``exact_stable``,
        ``step_30s``, ``dist_measured`` and ``dist_bounds`` are read), with at least one
        candidate that is not a single-objective optimum.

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

    Examples
    --------
    A made-up search of four candidates, with two norms set against the paper's ν_p:

    >>> import math
    >>> import pandas as pd
    >>> from auvlib.base import paper_values
    >>> from auvlib.study import summarise_paper_search
    >>> nu = paper_values()["mixed_h2_norm"]["value"]
    >>> df = pd.DataFrame({
    ...     "kind": ["pure_h2", "pure_h2", "min_h2@paper", "weighted"],
    ...     "hinf_channels": ["-", "-", "z1", "z1"],
    ...     "h2_channels": ["z1+z2", "z2+z3", "z2+z3", "z2+z3"],
    ...     "h2_bound": [2 * nu, nu / 100, nu / 2, nu],
    ...     "exact_stable": [True, True, True, True],
    ...     "step_30s": [0.91, 0.04, 0.86, 0.88],
    ...     "dist_measured": [math.inf, math.inf, 0.5, 0.3],
    ...     "dist_bounds": [math.inf, math.inf, 0.4, 0.6],
    ... })
    >>> s = summarise_paper_search(df)
    >>> s["unreachable_h2_channels"], s["front_below_paper"], s["n_step_near_paper"]
    (['z1+z2'], ['z1 | z2+z3'], 0)
    >>> s["closest_measured"]["kind"], s["closest_bounds"]["kind"], s["step_range"]
    ('weighted', 'min_h2@paper', (0.04, 0.91))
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
        Channels (both non-empty) of augw's outputs z1 = W1 S, z2 = W2 KS, z3 = W3 T (eq. 17).
    gammas : sequence of float, optional
        γ bounds; default 12 values from 1.02·γ_opt (pure-H∞ LMI optimum of
        the H∞ channel) to 4·γ_opt, geometrically spaced.  When the H2
        channel contains z2 (D_K = 0 forced) the H2 cost grows without bound
        as γ → γ_opt and the solver can fail within ~1 % of γ_opt; such
        points get ``status="failed"``.
    G : control.TransferFunction, optional
        Plant (default the paper's, eq. 9–11).
    weights : auvlib.control.weights.Weights, optional
        Weights (default eq. 18).

    Returns
    -------
    pandas.DataFrame
        Columns ``gamma_limit``, ``gamma_bound``, ``h2_bound`` (LMI),
        ``hinf_norm``, ``h2_norm`` (recomputed), ``feasible`` and
        ``status`` (``"ok"``, ``"infeasible"`` or ``"failed"`` for a solver
        failure); rows that are not ``"ok"`` have NaN norms.  Draw ``h2_bound``
        against ``gamma_limit`` (the front) with the paper's point from
        :func:`~auvlib.base.params.paper_values`.

    Raises
    ------
    auvlib.base.errors.ParameterError
        Bad channels or γ values (before any solver runs).

    Examples
    --------
    >>> from auvlib.study import pareto_front
    >>> f = pareto_front(("z1",), ("z2", "z3"), gammas=[1.5, 2.0, 3.0])
    >>> f["status"].tolist()
    ['ok', 'ok', 'ok']

    A looser H∞ bound buys a smaller two norm, and each design meets its bound:

    >>> bool(f["h2_bound"].is_monotonic_decreasing)
    True
    >>> bool((f["hinf_norm"] <= f["gamma_limit"] * (1 + 1e-6)).all())
    True
    >>> pareto_front(("z4",), ("z2",))
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: hinf_channels: unknown output name(s) ['z4']; allowed
    ('z1', 'z2', 'z3')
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
