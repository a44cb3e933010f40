"""Robustness of a depth controller under the parametric uncertainty of Section 6.

The paper (Section 6, Figs 3, 5, 6, 7) checks its H∞ controller on twenty
random plants with M_δs ±20 %, M_q̇ ±25 %, M_θ ±25 %.  This module goes
further, with four complementary views of the same uncertainty box:

(a) **Sampling** — the 8 vertices and N uniform samples through the batched
    code of :mod:`auvlib.uncertain.montecarlo` (stability, ‖S‖∞, ‖T‖∞, step metrics).
(b) **Worst case by optimisation** — multi-start L-BFGS-B over the box of
    ‖S‖∞, started from the worst vertices and samples.
(c) **Guaranteed robust-stability margin** — the loop written as an LFT in
    the normalised real parameters Δ = diag(δ1, δ2, δ3)
    (:func:`~auvlib.uncertain.lft.plant_lft`), closed with K into M(s), and an
    upper bound of the real structured singular value μ_Δ(M(jω)) from
    SLICOT ``AB13MD`` (via slycot) over a frequency grid that contains ω = 0,
    a dense band around the slow closed-loop pole (~1e-4 rad/s) and ω = ∞.
    k_m = 1/max_ω μ_ub: the loop is stable for every ``|δi| < k_m``.
(d) **Destabilising perturbation** — because every δi enters the
    closed-loop characteristic polynomial *affinely* (after multiplying by
    the inertia factor 1 + c δ2), the smallest destabilising scaling is
    found exactly by zero exclusion, frequency by frequency (a small linear
    programme in δ), and confirmed by bisection on the closed-loop
    eigenvalues along the destabilising direction.  Together with (c) this
    brackets the true stability margin.

Slow pole.  The H∞ controller has a zero near −1e-4 rad/s (it cancels the
regularised integrator of the synthesis plant), so every closed loop has a
real pole ≈ −9e-5 rad/s.  It is the pole that reaches s = 0 first when the
fin effectiveness M_δs vanishes (δ1 = −1/r1): at ω = 0 the loop gain is
−U b K(0), and μ_Δ(M(0)) = r1 exactly.  The μ grid therefore starts at ω = 0
and is dense over 1e-8…1e-1 rad/s; instability at the slow pole is
certified by the sign of det(−A_cl) (a real eigenvalue has crossed 0),
which is exact where eigenvalue real parts of order 1e-10 are not.

Examples
--------
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> from auvlib.uncertain import robust_report
>>> rep = robust_report(
...     hinf_design_for(paper_parameters()), samples=20, optimise=False, margin=False
... )
>>> rep["stable_fraction"], rep["vertices_stable"]
(1.0, True)
>>> rep["vertex_worst_sensitivity_peak"]  # the worst ‖S‖∞ over the vertices
1.97
"""

from __future__ import annotations

import math
import time

import numpy as np
import pandas as pd
import scipy.optimize as opt

from ..base.params import paper_values
from .loop_batch import _controller, closed_loop_batch
from .margins import _fdict, _speed
from .montecarlo import MonteCarloResult, monte_carlo
from .peaks import sensitivity_peaks
from .stability import stability_margin
from .uncertainty import (
    PARAMETER_NAMES,
    uncertainty_box,
)

# --------------------------------------------------------------------------
# helpers


def _values(f) -> dict:
    box = uncertainty_box()
    return {p.name: float(p.nominal * fi) for p, fi in zip(box.parameters, np.asarray(f, float), strict=True)}


# --------------------------------------------------------------------------
# (a) sampling and vertices


def summarise(result: MonteCarloResult) -> dict:
    """Summary of a Monte Carlo or vertex run (Section 6, Figs 3, 5–7).

    Parameters
    ----------
    result : MonteCarloResult
        From :func:`~auvlib.uncertain.montecarlo.monte_carlo`, :func:`vertex_analysis`
        or :func:`sample_analysis`.

    Returns
    -------
    dict
        ``samples``, ``stable_fraction``, ``unstable_samples``,
        ``worst_sensitivity_peak`` / ``_frequency`` / ``worst_parameters``
        (factors) / ``worst_parameter_values``, ``worst_complementary_peak``
        (‖T‖∞) and frequency, ``nominal``-free step statistics over the stable
        samples (max overshoot %, max settling time to the 30-s value,
        range of the 30-s value, largest fin command and pitch in modulus, rad).
        With an unstable sample the worst peak is ∞ and the worst parameters are
        those of the least stable sample.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import monte_carlo, sample_factors, summarise
    >>> s = summarise(monte_carlo(hinf_design_for(paper_parameters()), sample_factors(20)))
    >>> s["samples"], s["stable_fraction"]
    (20, 1.0)
    >>> s["worst_sensitivity_peak"]
    1.91
    """
    df = result.frame
    n = len(df)
    st = df["stable"].to_numpy(bool)
    out = {
        "samples": int(n),
        "stable_fraction": float(st.mean()) if n else float("nan"),
        "unstable_samples": int((~st).sum()),
    }
    if n == 0:
        return out
    if (~st).any():
        i = int(np.argmax(df["spectral_abscissa"].to_numpy()))
        out.update(worst_sensitivity_peak=math.inf, worst_sensitivity_frequency=math.nan)
    else:
        i = int(np.argmax(df["S_peak"].to_numpy()))
        out.update(
            worst_sensitivity_peak=float(df["S_peak"].iloc[i]), worst_sensitivity_frequency=float(df["S_freq"].iloc[i])
        )
    f = result.factors[i]
    out["worst_parameters"] = _fdict(f)
    out["worst_parameter_values"] = _values(f)
    j = int(np.argmax(np.where(st, df["T_peak"].to_numpy(), np.inf)))
    out["worst_complementary_peak"] = float(df["T_peak"].iloc[j])
    out["worst_complementary_frequency"] = float(df["T_freq"].iloc[j])
    s = df[st]
    if len(s):
        out.update(
            max_overshoot=float(s["overshoot"].max()),
            max_settling_time_final=float(s["settling_time_final"].max()),
            max_settling_time=float(s["settling_time"].max()),
            final_value_min=float(s["final_value"].min()),
            final_value_max=float(s["final_value"].max()),
            max_peak_fin_command=float(s["peak_u"].max()),
            max_peak_pitch=float(s["peak_theta"].max()),
            max_spectral_abscissa=float(s["spectral_abscissa"].max()),
        )
    return out


def vertex_analysis(K, speed=None, **kw) -> MonteCarloResult:
    """Batched analysis of the 8 vertices of the box (:func:`auvlib.uncertain.montecarlo.monte_carlo`).

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    speed : float, optional
        Forward speed U (m/s); default the design speed.
    **kw
        Passed to :func:`~auvlib.uncertain.montecarlo.monte_carlo`.

    Returns
    -------
    MonteCarloResult
        One row per vertex, in the order of
        :func:`~auvlib.uncertain.uncertainty.vertex_factors`.

    Raises
    ------
    ParameterError
        For a bad controller, speed or grid.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import vertex_analysis
    >>> res = vertex_analysis(hinf_design_for(paper_parameters()))
    >>> len(res.frame), res.stable_fraction
    (8, 1.0)
    """
    return monte_carlo(_controller(K), uncertainty_box().vertices(), speed=speed, **kw)


def sample_analysis(K, samples: int = 2000, seed=None, speed=None, **kw) -> MonteCarloResult:
    """Batched analysis of ``samples`` uniform random plants of the box (seeded, reproducible).

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    samples : int
        Number of plants.
    seed : int, optional
        Seed of the sampling; ``None`` uses the study seed of ``data/model.json``.
    speed : float, optional
        Forward speed U (m/s); default the design speed.
    **kw
        Passed to :func:`~auvlib.uncertain.montecarlo.monte_carlo`.

    Returns
    -------
    MonteCarloResult

    Raises
    ------
    ParameterError
        For a bad controller, seed, speed or grid.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import sample_analysis
    >>> res = sample_analysis(hinf_design_for(paper_parameters()), samples=50)
    >>> len(res.frame), res.stable_fraction
    (50, 1.0)
    """
    f = uncertainty_box().sample(samples, seed)
    return monte_carlo(_controller(K), f, speed=speed, **kw)


# --------------------------------------------------------------------------
# (b) worst case by optimisation


def sensitivity_peak_at(K, factors, speed=None) -> np.ndarray:
    """‖S‖∞ for each perturbation, ∞ where the loop is unstable.

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    factors : array_like
        Perturbations, shape (3,) or (N, 3).
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    numpy.ndarray
        Shape (N,).
    """
    Km = _controller(K)
    b = closed_loop_batch(Km, np.atleast_2d(factors), _speed(speed))
    return sensitivity_peaks(Km, b, check=False)["S_peak"]


def optimise_worst_sensitivity(
    K, starts=None, speed=None, n_starts: int = 6, fd_step: float = 1e-6, maxiter: int = 100
) -> dict:
    """Maximise ‖S‖∞ over the box by multi-start L-BFGS-B (bounds ``|δi| ≤ 1``).

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    starts : array (M, 3) of factors, optional
        Starting points, e.g. the worst vertices and samples (best first);
        default the 8 vertices and the nominal point.  The first
        ``n_starts`` distinct ones are used.
    speed : float, optional
        Forward speed U (m/s); default the design speed.
    n_starts : int
        Number of starts.
    fd_step : float
        Step of the central finite differences (in δ); the gradient of all
        starts' evaluation points is computed in one batched call.
    maxiter : int
        Iterations per start.

    Returns
    -------
    dict
        ``peak``, ``frequency`` (rad/s), ``factors`` (dict), ``values`` (dict, Table-1
        units), ``delta`` (normalised coordinates), ``evaluations``, ``starts``; if
        an unstable point is met, ``peak`` is ∞ and ``factors`` is that point.

    Raises
    ------
    ParameterError
        For a bad controller, starts or speed.

    Examples
    --------
    From one start the search ends on the worst vertex:

    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import optimise_worst_sensitivity
    >>> res = optimise_worst_sensitivity(hinf_design_for(paper_parameters()), n_starts=1)
    >>> res["peak"], [round(d) for d in res["delta"]]
    (1.97, [1, -1, 1])
    """
    Km = _controller(K)
    U = _speed(speed)
    box = uncertainty_box()
    if starts is None:
        starts = np.vstack([box.vertices(), np.ones((1, 3))])
    d0 = np.clip(box.to_delta(np.atleast_2d(starts)), -1.0, 1.0)
    _, keep = np.unique(np.round(d0, 12), axis=0, return_index=True)
    d0 = d0[np.sort(keep)][: max(1, int(n_starts))]
    h = float(fd_step)
    n_eval = [0]
    unstable = []

    def peaks(D):
        n_eval[0] += len(D)
        return sensitivity_peak_at(Km, box.to_factors(D), U)

    def fun(d):
        pts = [d]
        for i in range(3):
            for sgn in (1.0, -1.0):
                e = d.copy()
                e[i] = np.clip(e[i] + sgn * h, -1.0, 1.0)
                pts.append(e)
        P = np.array(pts)
        v = peaks(P)
        if not np.all(np.isfinite(v)):
            unstable.append(P[int(np.argmax(~np.isfinite(v)))])
            return 0.0, np.zeros(3)
        grad = np.array(
            [
                (v[1 + 2 * i] - v[2 + 2 * i]) / (P[1 + 2 * i, i] - P[2 + 2 * i, i])
                if P[1 + 2 * i, i] != P[2 + 2 * i, i]
                else 0.0
                for i in range(3)
            ]
        )
        return -v[0], -grad

    best = None
    for x0 in d0:
        r = opt.minimize(
            fun,
            x0,
            jac=True,
            method="L-BFGS-B",
            bounds=[(-1.0, 1.0)] * 3,
            options={"maxiter": int(maxiter), "ftol": 1e-15, "gtol": 1e-12},
        )
        if unstable:
            break
        if best is None or -r.fun > best[0]:
            best = (-r.fun, r.x)
    if unstable:
        d = unstable[0]
        f = box.to_factors(d)
        return {
            "peak": math.inf,
            "frequency": math.nan,
            "factors": _fdict(f),
            "values": _values(f),
            "delta": d.tolist(),
            "evaluations": n_eval[0],
            "starts": len(d0),
        }
    d = best[1]
    f = box.to_factors(d)
    b = closed_loop_batch(Km, f[None], U)
    sp = sensitivity_peaks(Km, b, check=False)
    return {
        "peak": float(sp["S_peak"][0]),
        "frequency": float(sp["S_freq"][0]),
        "factors": _fdict(f),
        "values": _values(f),
        "delta": [float(x) for x in d],
        "evaluations": n_eval[0],
        "starts": len(d0),
    }


# --------------------------------------------------------------------------
# (c) μ analysis


# --------------------------------------------------------------------------
# (d) destabilising perturbation: zero exclusion and bisection


# --------------------------------------------------------------------------
# (e) report


#: Report key → key of :func:`~auvlib.uncertain.stability.stability_margin`'s result.
_MARGIN_KEYS = {
    "robust_stability_margin": "mu_margin",
    "mu_peak": "mu_peak",
    "mu_peak_frequency": "mu_peak_frequency",
    "mu_at_zero_frequency": "mu_at_zero",
    "mu_at_infinite_frequency": "mu_infinity",
    "exact_stability_margin": "exact_margin",
    "exact_margin_frequency": "exact_frequency",
    "slow_pole_margin": "slow_pole_margin",
    "slow_pole_margin_frequency": "slow_pole_frequency",
    "fin_reversal_scale": "fin_reversal_scale",
    "inertia_limit_scale": "inertia_limit_scale",
    "destabilising_scale": "destabilising_scale",
    "destabilising_parameters": "destabilising_parameters",
    "margin_bracket_ok": "bracket_ok",
}


def _vertex_rows(vx, vs, nom) -> dict:
    """The report's nominal and vertex entries: the nominal |S| peak, the worst vertex, each vertex."""
    f = vx.frame
    return {
        "nominal_sensitivity_peak": float(nom.frame["S_peak"].iloc[0]),
        "nominal_sensitivity_frequency": float(nom.frame["S_freq"].iloc[0]),
        "vertices_stable": bool(vs["stable_fraction"] == 1.0),
        "vertex_worst_sensitivity_peak": vs["worst_sensitivity_peak"],
        "vertex_worst_sensitivity_frequency": vs["worst_sensitivity_frequency"],
        "vertex_worst_parameters": vs["worst_parameters"],
        "vertices": [
            {
                **_fdict(vx.factors[i]),
                "stable": bool(f["stable"].iloc[i]),
                **{key: float(f[key].iloc[i]) for key in ("S_peak", "S_freq", "T_peak", "overshoot", "final_value")},
            }
            for i in range(len(f))
        ],
    }


def _optimised_rows(ow, sampled_worst) -> dict:
    """The report's entries of the optimised worst case, and its gain over the sampled worst."""
    return {
        "optimised_worst_sensitivity_peak": ow["peak"],
        "optimised_worst_sensitivity_frequency": ow["frequency"],
        "optimised_worst_parameters": ow["factors"],
        "optimised_worst_parameter_values": ow["values"],
        "optimised_minus_sampled": ow["peak"] - sampled_worst if math.isfinite(ow["peak"]) else math.nan,
    }


def robust_report(
    design_or_K, samples: int = 2000, seed=None, progress=None, speed=None, optimise: bool = True, margin: bool = True
) -> dict:
    """Robustness report of a controller over the Section-6 box (Figs 3, 5, 6, 7).

    Runs :func:`~auvlib.uncertain.montecarlo.monte_carlo` on ``samples`` plants, the
    vertices and the nominal plant, then (optionally) :func:`optimise_worst_sensitivity`
    and :func:`~auvlib.uncertain.stability.stability_margin` (seconds each).

    Parameters
    ----------
    design_or_K : Design, control.StateSpace or control.TransferFunction
        Controller u = K (r − z) (a :class:`~auvlib.control.synthesis.Design` uses ``.K``).
    samples : int
        Uniform random plants (≥ 1).
    seed : int, optional
        Seed of the sampling; ``None`` uses the study seed of ``data/model.json``.
    progress : callable, optional
        ``progress(done, total)`` in work units (samples, plus one sample-sized
        share per later stage), for a progress bar.
    speed : float, optional
        Forward speed U (m/s).
    optimise, margin : bool
        Run the optimised worst case / the μ and destabilisation analysis.

    Returns
    -------
    dict
        JSON-friendly values: ``samples``, ``seed``, ``stable_fraction``,
        ``worst_sensitivity_peak`` / ``_frequency`` / ``worst_parameters``
        (factors) / ``worst_parameter_values``, ``worst_complementary_peak``,
        step statistics, ``vertices_stable``, ``vertex_worst_sensitivity_peak``
        and parameters, ``vertices`` (list of per-vertex dicts),
        ``optimised_worst_sensitivity_peak`` / ``_frequency`` / ``_parameters``,
        ``robust_stability_margin`` (k_m, μ upper bound), ``mu_peak`` and its
        frequency, ``exact_stability_margin`` (zero exclusion),
        ``slow_pole_margin`` (smallest destabilising scale for ω ≤ 1e-2 rad/s,
        where the slow pole crosses), ``fin_reversal_scale`` (1/r1: M_δs = 0)
        and ``inertia_limit_scale`` (I_yy − M_q̇ = 0), ``destabilising_scale``
        and ``destabilising_parameters``, ``paper_sensitivity_peak_frequency``
        (the paper's "near 10^2 rad/sec", for comparison), ``timings``.

    Raises
    ------
    ParameterError
        For a bad controller, ``samples``, ``seed`` or speed, before any computation.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import robust_report
    >>> rep = robust_report(
    ...     hinf_design_for(paper_parameters()), samples=20, optimise=False, margin=False
    ... )
    >>> rep["samples"], rep["stable_fraction"], len(rep["vertices"])
    (20, 1.0, 8)
    >>> rep["nominal_sensitivity_peak"]
    1.66
    """
    from ..base.validate import check_count

    n = check_count(samples, "samples", 1)
    seed_used = None if seed is None else check_count(seed, "seed", 0)
    Km = _controller(design_or_K)
    U = _speed(speed)
    box = uncertainty_box()
    from ..base.params import model_data

    seed_used = int(model_data()["seed"]) if seed_used is None else seed_used
    stage = max(1, n // 10)
    total = n + stage * (1 + int(optimise) + int(margin))
    done = [0]

    def tick(k):
        done[0] += k
        if progress is not None:
            progress(min(done[0], total), total)

    tm = {}
    t0 = time.perf_counter()
    last = [0]

    def mc_progress(d, _tot):
        tick(d - last[0])
        last[0] = d

    mc = monte_carlo(Km, box.sample(n, seed_used), speed=U, progress=mc_progress)
    tm["monte_carlo"] = time.perf_counter() - t0
    rep = {"samples": n, "seed": seed_used, "speed": U, "controller_states": Km.nstates}
    rep.update(summarise(mc))
    t1 = time.perf_counter()
    vx = monte_carlo(Km, box.vertices(), speed=U, workers=1)
    vs = summarise(vx)
    nom = monte_carlo(Km, np.ones((1, 3)), speed=U, workers=1)
    tick(stage)
    tm["vertices"] = time.perf_counter() - t1
    rep.update(_vertex_rows(vx, vs, nom))
    if optimise:
        t2 = time.perf_counter()
        cand = pd.concat([vx.frame.assign(src="v"), mc.frame.assign(src="s")], ignore_index=True)
        order = np.argsort(-cand["S_peak"].to_numpy(), kind="stable")
        starts = cand[list(PARAMETER_NAMES)].to_numpy()[order]
        ow = optimise_worst_sensitivity(Km, starts=starts, speed=U)
        tick(stage)
        tm["optimisation"] = time.perf_counter() - t2
        rep.update(_optimised_rows(ow, rep["worst_sensitivity_peak"]))
    if margin:
        t3 = time.perf_counter()
        sm = stability_margin(Km, U)
        tick(stage)
        tm["margin"] = time.perf_counter() - t3
        rep.update({key: sm[name] for key, name in _MARGIN_KEYS.items()})
    pv = paper_values().get("sensitivity_peak_frequency")
    if pv is not None:
        rep["paper_sensitivity_peak_frequency"] = float(pv["value"])
    tm["total"] = time.perf_counter() - t0
    rep["timings"] = tm
    if progress is not None and done[0] < total:
        progress(total, total)
    return rep


__all__ = [
    "summarise",
    "vertex_analysis",
    "sample_analysis",
    "sensitivity_peak_at",
    "optimise_worst_sensitivity",
    "robust_report",
]
