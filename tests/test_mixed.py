"""Tests of auvlib.control.mixed: LMI mixed H2/H∞ synthesis against the Riccati routines.

No number computed by the study is typed in here: every reference comes from
the SLICOT-based routines of auvlib.control.synthesis or from data/paper_values.json.
"""

from __future__ import annotations

import math
import warnings

import control as ct
import cvxpy as cp
import numpy as np
import pytest
import slycot
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from auvlib.base.errors import ParameterError, WeightError
from auvlib.base.params import paper_values
from auvlib.control import lmi, lmi_passes, mixed
from auvlib.control.lmi import BOUND_RTOL, closed_loop_norms, lmi_synthesis
from auvlib.control.mixed import CHANNELS, mixed_design, step_value, textbook_problem
from auvlib.control.synthesis import InfeasibleError, h2_design, hinf_design, hinf_gamma_opt, prepare
from auvlib.control.verify import verify_design
from auvlib.study.mixed_search import MATLAB_PARTITIONS, paper_mixed_search, pareto_front, summarise_paper_search

RTOL = 1e-4  # required agreement of LMI and Riccati optima


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        yield


@pytest.fixture(scope="module")
def riccati_paper():
    return {"gamma_opt": hinf_design().gamma_opt, "h2": verify_design(h2_design()).h2_norm}


@pytest.fixture(scope="module")
def tb():
    return textbook_problem()


@pytest.fixture(scope="module")
def pure_paper():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return {"hinf": mixed_design(h2_channels=()), "h2": mixed_design(hinf_channels=())}


def _rel(a, b):
    return abs(a - b) / abs(b)


def _assert_within_bounds(d):
    i = d.info
    if i["gamma_bound"] is not None:
        assert i["hinf_norm"] <= i["gamma_bound"] * (1 + BOUND_RTOL)
    if i["h2_bound"] is not None:
        assert i["h2_norm"] <= i["h2_bound"] * (1 + BOUND_RTOL)


def _recompute(d):
    """Norms of the design's channels recomputed from scratch on its plant."""
    labels = list(d.P.output_labels)
    hi = [labels.index(c) for c in d.info["hinf_channels"]]
    h2 = [labels.index(c) for c in d.info["h2_channels"]]
    return closed_loop_norms(d.P, d.K, hi, h2)


# --------------------------------------------------------------------------- #
# validation against Riccati
# --------------------------------------------------------------------------- #
def test_pure_hinf_matches_riccati_on_paper_plant(pure_paper, riccati_paper):
    d = pure_paper["hinf"]
    assert d.info["formulation"] == "df"
    assert _rel(d.info["gamma_bound"], riccati_paper["gamma_opt"]) < RTOL
    assert d.gamma_opt == d.info["gamma_bound"] and d.gamma == d.info["gamma_bound"]
    _assert_within_bounds(d)
    v = verify_design(d)
    assert v.closed_loop_stable and v.ok


def test_pure_h2_matches_riccati_on_paper_plant(pure_paper, riccati_paper):
    d = pure_paper["h2"]
    assert _rel(d.info["h2_bound"], riccati_paper["h2"]) < RTOL
    assert _rel(d.info["h2_norm"], riccati_paper["h2"]) < RTOL
    _assert_within_bounds(d)
    assert verify_design(d).closed_loop_stable
    # H2 channel contains z2 = W2 u, so D_K must be exactly zero
    assert np.all(np.asarray(d.K.D) == 0)


def test_textbook_hinf_matches_riccati(tb):
    g_ric = hinf_design(tb["G"], tb["weights_hinf"]).gamma_opt
    d = mixed_design(tb["G"], tb["weights_hinf"], hinf_channels=("z1", "z2"), h2_channels=())
    assert _rel(d.info["gamma_bound"], g_ric) < RTOL
    _assert_within_bounds(d)
    assert verify_design(d).closed_loop_stable
    # the published two-digit value agrees with both
    assert round(g_ric, 2) == mixed.TEXTBOOK_GAMMA_PUBLISHED


def test_textbook_h2_matches_riccati(tb):
    h_ric = verify_design(h2_design(tb["G"], tb["weights_h2"])).h2_norm
    d = mixed_design(tb["G"], tb["weights_h2"], hinf_channels=(), h2_channels=("z1", "z2"))
    assert _rel(d.info["h2_bound"], h_ric) < RTOL
    _assert_within_bounds(d)
    assert verify_design(d).closed_loop_stable


def test_h2_subchannel_matches_riccati_on_subplant():
    """H2 of (z1, z2) alone against SLICOT sb10hd on the plant restricted to those rows."""
    _, _, P, _ = prepare()
    Ps = P[[0, 1, P.noutputs - 1], :]
    A, B, C, D = (np.asarray(M, float) for M in (Ps.A, Ps.B, Ps.C, Ps.D))
    Ak, Bk, Ck, Dk, _ = slycot.sb10hd(A.shape[0], B.shape[1], C.shape[0], 1, 1, A, B, C, D)
    ref = closed_loop_norms(P, ct.ss(Ak, Bk, Ck, Dk), [], [0, 1])[1]
    d = mixed_design(hinf_channels=(), h2_channels=("z1", "z2"))
    assert _rel(d.info["h2_bound"], ref) < RTOL


def test_lmi_validation_report():
    v = mixed.lmi_validation(include_plain=False)
    for plant in ("paper", "textbook"):
        assert v[plant]["hinf_rel_err"] < RTOL and v[plant]["h2_rel_err"] < RTOL
        assert v[plant]["exact_stable"]


def _noisy_plant(sigma):
    """Paper's P with a sensor-noise input: D_yw = [1, σ] is not square (no DF structure)."""
    _, _, P, _ = prepare()
    A, B, C, D = (np.asarray(M, float) for M in (P.A, P.B, P.C, P.D))
    n = A.shape[0]
    B = np.hstack([B[:, :1], np.zeros((n, 1)), B[:, 1:]])
    D = np.hstack([D[:, :1], np.zeros((D.shape[0], 1)), D[:, 1:]])
    D[-1, 1] = sigma
    return ct.ss(A, B, C, D)


def test_full_formulation_on_non_df_plant():
    Pn = _noisy_plant(1.0)
    assert not lmi.has_df_structure(Pn)
    g_ric = hinf_gamma_opt(Pn)
    r = lmi_synthesis(Pn, [0, 1, 2], [])
    assert r.formulation == "full" and r.pole_bound is None
    assert _rel(r.gamma, g_ric) < 1e-3
    assert r.hinf_norm <= r.gamma * (1 + BOUND_RTOL)


def test_plain_formulation_is_a_valid_but_poor_bound(riccati_paper):
    d = mixed_design(h2_channels=(), formulation="plain")
    assert d.info["gamma_bound"] >= riccati_paper["gamma_opt"] * (1 - 1e-6)
    _assert_within_bounds(d)


# --------------------------------------------------------------------------- #
# mixed designs
# --------------------------------------------------------------------------- #
@pytest.mark.parametrize("hi, h2", [*MATLAB_PARTITIONS, (("z1",), ("z1",))])
def test_recovered_controller_within_lmi_bounds(hi, h2):
    d = mixed_design(hinf_channels=hi, h2_channels=h2)
    _assert_within_bounds(d)
    ninf, n2, stable = _recompute(d)
    assert stable
    assert ninf <= d.info["gamma_bound"] * (1 + BOUND_RTOL)
    assert n2 <= d.info["h2_bound"] * (1 + BOUND_RTOL)
    # the slow pole of some channel pairs sits at the regularised integrator (about -1e-4 rad/s),
    # within verify_design's thousand rounding bounds: it may be undecided, never decided unstable
    assert verify_design(d).stability in ("yes", "undecided")
    assert d.method == "mixed" and d.info["hinf_channels"] == hi and d.info["h2_channels"] == h2


def test_pure_cases_are_special_cases(pure_paper):
    dh, d2 = pure_paper["hinf"], pure_paper["h2"]
    assert dh.info["h2_bound"] is None and dh.info["h2_norm"] is None
    assert d2.info["gamma_bound"] is None and d2.gamma is None and d2.gamma_opt is None


def test_weighted_design_lies_between_pure_ones(pure_paper):
    dw = mixed_design()
    g_opt, h_opt = pure_paper["hinf"].info["gamma_bound"], pure_paper["h2"].info["h2_bound"]
    w = dw.info
    # bounds and true norms cannot beat the single-objective optima
    assert w["gamma_bound"] >= g_opt * (1 - 1e-6) and w["hinf_norm"] >= g_opt * (1 - 1e-6)
    assert w["h2_bound"] >= h_opt * (1 - 1e-6) and w["h2_norm"] >= h_opt * (1 - 1e-6)
    # and the trade-off improves on each pure design in the other norm
    h2_of_hinf = _recompute_all(pure_paper["hinf"])[1]
    hinf_of_h2 = _recompute_all(pure_paper["h2"])[0]
    assert w["h2_norm"] <= h2_of_hinf
    assert w["hinf_norm"] <= hinf_of_h2


def _recompute_all(d):
    z = list(range(d.P.noutputs - 1))
    return closed_loop_norms(d.P, d.K, z, z)


def test_weighted_tradeoff_is_monotone():
    hi, h2 = ("z1",), ("z2", "z3")
    res = [mixed_design(hinf_channels=hi, h2_channels=h2, alpha=1.0, beta=b).info for b in (0.1, 1.0, 10.0)]
    g = [r["gamma_bound"] for r in res]
    nu = [r["h2_bound"] for r in res]
    assert g[0] <= g[1] * (1 + 1e-6) <= g[2] * (1 + 1e-6)
    assert nu[0] >= nu[1] * (1 - 1e-6) >= nu[2] * (1 - 1e-6)


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(alpha=st.floats(0.05, 20.0), beta=st.floats(0.05, 20.0))
def test_weighted_designs_property(pure_paper, alpha, beta):
    d = mixed_design(alpha=alpha, beta=beta)
    _assert_within_bounds(d)
    assert d.info["gamma_bound"] >= pure_paper["hinf"].info["gamma_bound"] * (1 - 1e-6)
    assert d.info["h2_bound"] >= pure_paper["h2"].info["h2_bound"] * (1 - 1e-6)


def test_min_h2_respects_gamma_bound(pure_paper):
    g_opt = pure_paper["hinf"].info["gamma_bound"]
    gb = 1.5 * g_opt
    d = mixed_design(objective="min_h2", gamma_bound=gb)
    assert d.info["gamma_bound"] <= gb * (1 + 1e-6)
    assert d.info["hinf_norm"] <= gb * (1 + BOUND_RTOL)
    _assert_within_bounds(d)
    with pytest.raises(InfeasibleError):
        mixed_design(objective="min_h2", gamma_bound=0.9 * g_opt)


def test_pareto_front_is_monotone(pure_paper):
    g_opt = pure_paper["hinf"].info["gamma_bound"]
    df = pareto_front(CHANNELS, CHANNELS, gammas=[0.95 * g_opt, 1.2 * g_opt, 2.0 * g_opt, 4.0 * g_opt])
    assert list(df["feasible"]) == [False, True, True, True]
    h = df.loc[df["feasible"], "h2_bound"].to_numpy()
    assert np.all(np.diff(h) <= 1e-6 * h[:-1])
    assert np.all(df.loc[df["feasible"], "h2_bound"] >= pure_paper["h2"].info["h2_bound"] * (1 - 1e-6))


def test_problems_are_dpp_and_cached():
    mixed_design(hinf_channels=("z1",), h2_channels=("z3",))
    before = lmi_passes._df_problem.cache_info().hits
    mixed_design(hinf_channels=("z1",), h2_channels=("z3",), alpha=2.0)
    assert lmi_passes._df_problem.cache_info().hits > before
    # (n, nu, nw, nz∞, nz2, F_w mode, nθ, objective, α term, γ bound, pole disk)
    for key in [
        (5, 1, 1, 1, 1, "free", 0, "weighted", True, False, True),
        (5, 1, 1, 3, 3, "fixed", 0, "min_h2", False, True, True),
    ]:
        assert lmi_passes._df_problem(*key)[0].is_dcp(dpp=True)


def test_pole_bound_must_contain_open_loop_modes():
    with pytest.raises(ParameterError, match="pole_bound"):
        mixed_design(pole_bound=1.0)


# --------------------------------------------------------------------------- #
# step response: a stable 1-DOF loop on the integrating plant settles at 1
# --------------------------------------------------------------------------- #
def test_step_settles_at_one_on_exact_plant(pure_paper):
    for d in (mixed_design(hinf_channels=("z1",), h2_channels=("z2", "z3")), pure_paper["h2"]):
        assert verify_design(d).closed_loop_stable
        assert abs(step_value(d, 1e7) - 1.0) < 1e-6
        assert step_value(d) < 1.0  # at 30 s the near-cancelled slow mode has not settled


def test_small_paper_search_and_summary():
    pv = paper_values()
    df = paper_mixed_search(
        pairs=MATLAB_PARTITIONS[:2],
        alphas_betas=((1.0, 1.0),),
        gamma_grid=(pv["mixed_hinf_norm"]["value"],),
        partitions=MATLAB_PARTITIONS[:1],
    )
    assert {"kind", "h2_norm", "hinf_norm", "step_30s", "dist_measured"} <= set(df.columns)
    assert df["dist_measured"].is_monotonic_increasing
    s = summarise_paper_search(df)
    assert s["paper"]["h2"] == pv["mixed_h2_norm"]["value"]
    # the pure-H2 optimum of all three outputs exceeds the paper's two norm
    assert "z1+z2+z3" in s["unreachable_h2_channels"]
    assert s["h2_lower_bounds"]["z1+z2+z3"] > pv["mixed_h2_norm"]["value"]


# --------------------------------------------------------------------------- #
# argument validation: before any solver runs
# --------------------------------------------------------------------------- #
BAD = [
    ({"hinf_channels": ("z4",)}, "hinf_channels"),
    ({"h2_channels": ("z1", "z1")}, "h2_channels"),
    ({"h2_channels": 3}, "h2_channels"),
    ({"hinf_channels": (), "h2_channels": ()}, "hinf_channels"),
    ({"alpha": -1.0}, "alpha"),
    ({"beta": -0.5}, "beta"),
    ({"beta": 0.0}, "beta"),
    ({"alpha": 0.0, "h2_channels": ()}, "alpha"),
    ({"alpha": "x"}, "alpha"),
    ({"gamma_bound": 0.0}, "gamma_bound"),
    ({"gamma_bound": -1.0}, "gamma_bound"),
    ({"gamma_bound": math.inf}, "gamma_bound"),
    ({"objective": "min_h2"}, "gamma_bound"),
    ({"objective": "h3"}, "objective"),
    ({"objective": "min_h2", "gamma_bound": 1.0, "h2_channels": ()}, "h2_channels"),
    ({"gamma_bound": 1.0, "hinf_channels": ()}, "gamma_bound"),
    ({"formulation": "magic"}, "formulation"),
    ({"pole_bound": 0.0}, "pole_bound"),
    ({"shift": -1.0}, "shift"),
]


@pytest.mark.parametrize("kwargs, name", BAD)
def test_bad_arguments_raise_before_solving(monkeypatch, kwargs, name):
    def boom(*a, **k):
        raise AssertionError("solver called")

    monkeypatch.setattr(cp.Problem, "solve", boom)
    with pytest.raises(ParameterError) as exc:
        mixed_design(**kwargs)
    msg = str(exc.value)
    assert name in msg.split(":")[0] and "\n" not in msg


def test_missing_z3_and_infinite_h2_channel(monkeypatch, tb):
    def boom(*a, **k):
        raise AssertionError("solver called")

    monkeypatch.setattr(cp.Problem, "solve", boom)
    with pytest.raises(ParameterError, match="hinf_channels"):
        mixed_design(tb["G"], tb["weights_hinf"], h2_channels=())
    # W_P is biproper: ‖W_P S‖2 = ∞ for every controller
    with pytest.raises(WeightError, match="h2_channels"):
        mixed_design(tb["G"], tb["weights_hinf"], hinf_channels=(), h2_channels=("z1",))
