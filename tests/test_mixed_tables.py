"""The tables of the mixed H2/H∞ chapter (auvlib.book.mixed_tables): columns and values.

The search and validation inputs are small hand-made stand-ins with the columns and keys
that :func:`auvlib.control.mixed.paper_mixed_search` and :func:`auvlib.control.mixed.lmi_validation`
return, so that the tests check the tables and not the (slow) synthesis. Their numbers are
made up (not the study's results); the paper's come from ``data/``.
"""

import numpy as np
import pandas as pd
import pytest

from auvlib.base.model import depth_plane_ss
from auvlib.base.params import paper_values
from auvlib.book import mixed_tables
from auvlib.control import analysis
from auvlib.study.study import PAPER, h2_design_for, hinf_design_for, paper_parameters

NU_P = paper_values()["mixed_h2_norm"]["value"]
GAMMA_P = paper_values()["mixed_hinf_norm"]["value"]


def _validation():
    side = {
        "hinf_lmi": 0.512345,
        "hinf_riccati": 0.512344,
        "hinf_rel_err": 3e-6,
        "h2_lmi": 3.14161,
        "h2_riccati": 3.14160,
        "h2_rel_err": 4e-6,
        "exact_stable": True,
    }
    paper = dict(side, h2_riccati_regularised=3.14161, h2_rel_err_regularised=2e-7)
    textbook = dict(side, hinf_lmi=1.23457, hinf_riccati=1.23456, hinf_published=1.37)
    plain = {
        "hinf_lmi": 0.97,
        "hinf_rel_err": 0.1,
        "hinf_cond": 7e8,
        "h2_lmi": 2.7334,
        "h2_rel_err": 1.1e-3,
        "h2_cond": 1.2e6,
    }
    return {"paper": paper, "textbook": textbook, "plain": plain}


def _row(kind, hinf, h2, **kw):
    row = {
        "kind": kind,
        "hinf_channels": hinf,
        "h2_channels": h2,
        "objective": "min_h2",
        "alpha": np.nan,
        "beta": np.nan,
        "gamma_limit": np.nan,
        "hinf_norm": np.nan,
        "h2_norm": np.nan,
        "step_30s": np.nan,
        "dist_measured": np.nan,
        "gamma_bound": np.nan,
        "h2_bound": np.nan,
    }
    row.update(kw)
    return row


def _search():
    rows = [
        _row("pure_hinf", "z1", "", gamma_bound=0.05),
        _row("pure_hinf", "z2+z3", "", gamma_bound=1e-7),
        _row("pure_hinf", "z1+z2+z3", "", gamma_bound=0.512345),
        _row("pure_h2", "", "z1", h2_bound=0.04),
        _row("pure_h2", "", "z1+z2+z3", h2_bound=3.14161),
        _row(
            "min_h2@paper",
            "z2+z3",
            "z1",
            gamma_limit=GAMMA_P,
            hinf_norm=1.77912,
            h2_norm=1.19288,
            step_30s=0.957123,
            dist_measured=0.22412,
            h2_bound=1.2701,
        ),
        _row(
            "min_h2@paper",
            "z1+z2+z3",
            "z1+z2+z3",
            gamma_limit=GAMMA_P,
            hinf_norm=1.8101,
            h2_norm=2.77812,
            step_30s=0.9334,
            dist_measured=0.8101,
            h2_bound=3.08912,
        ),
        _row(
            "weighted",
            "z1+z2+z3",
            "z1",
            objective="weighted",
            alpha=1.0,
            beta=0.1,
            hinf_norm=1.29123,
            h2_norm=1.36912,
            step_30s=0.94781,
            dist_measured=0.31234,
        ),
    ]
    return pd.DataFrame(rows)


def test_optimum_and_objective_text():
    assert mixed_tables.optimum_text(5e-4) == "≈ 0"
    assert mixed_tables.optimum_text(0.05) == "< 0.1"
    assert mixed_tables.optimum_text(0.745213) == "0.7452"
    weighted = {"objective": "weighted", "alpha": 1.0, "beta": 0.1}
    assert mixed_tables.objective_text(weighted) == "min 1·γ² + 0.1·ν²"
    row = {"objective": "min_h2", "gamma_limit": 1.5, "kind": "min_h2@grid"}
    assert mixed_tables.objective_text(row) == "min ν, γ ≤ 1.5"


def test_plain_lmi_table():
    t = mixed_tables.plain_lmi_table(_validation())
    assert list(t.columns) == [
        "Problem (paper's plant, all three outputs)",
        "Plain LMI",
        "Riccati",
        "Relative excess",
        "cond(Lyapunov)",
    ]
    assert t["Plain LMI"].tolist() == ["0.97", "2.7"]
    assert t["Riccati"].tolist() == ["0.5123", "3.142"]
    assert t["Relative excess"].tolist() == ["~1e-01", "~1e-03"]
    assert t["cond(Lyapunov)"].tolist() == ["~1e+09", "~1e+06"]


def test_validation_table():
    t = mixed_tables.validation_table(_validation())
    assert list(t.columns) == ["Plant", "Problem", "LMI", "Riccati", "Relative difference"]
    assert t["Plant"].tolist() == ["paper, eq. 18"] * 3 + ["S&P Ex. 2.11"] * 2
    assert t["LMI"].tolist() == ["0.5123", "3.142", "3.142", "1.235", "3.142"]
    assert set(t["Relative difference"]) == {"< 1e-05"}
    assert "regularised" in t["Problem"].iloc[2]


def test_channel_optima_table():
    t = mixed_tables.channel_optima_table(_search(), unreachable=["z1+z2+z3"])
    assert t.columns[0] == "Channel"
    assert t["Channel"].tolist() == ["z1", "z2+z3", "z1+z2+z3"]
    assert t.iloc[:, 1].tolist() == ["< 0.1", "≈ 0", "0.5123"]
    assert t.iloc[:, 2].tolist() == ["< 0.1", "—", "3.142"]
    assert t.iloc[:, 3].tolist() == ["yes", "yes", "no"]


def test_closest_designs_table():
    t = mixed_tables.closest_designs_table(_search(), n=2)
    assert len(t) == 2
    assert list(t.columns) == [
        "H∞ channel",
        "H2 channel",
        "Objective",
        "$\\|T_\\infty\\|_\\infty$",
        "$\\|T_2\\|_2$",
        "$z$(30 s) (m)",
        "Distance $d$",
    ]
    first = t.iloc[0]
    assert first["Objective"] == f"min ν, γ ≤ {GAMMA_P:g} (γ_p)"
    assert (first["$\\|T_\\infty\\|_\\infty$"], first["$\\|T_2\\|_2$"]) == ("1.78", "1.19")
    assert (first["$z$(30 s) (m)"], first["Distance $d$"]) == ("0.957", "0.224")


def test_search_counts():
    c = mixed_tables.search_counts(_search(), ["z1+z2+z3"], NU_P)
    assert c == {"designs": 8, "mixed": 3, "pairs": 2, "unreachable": 1, "dominated": 1, "inconclusive": 0}


def test_pareto_verdict_table():
    pairs = [(("z2", "z3"), ("z1",)), (("z1", "z2", "z3"), ("z1", "z2", "z3"))]
    t = mixed_tables.pareto_verdict_table(_search(), pairs, NU_P)
    assert t["H∞ channel | H2 channel"].tolist() == ["z2+z3 | z1", "z1+z2+z3 | z1+z2+z3"]
    assert t.iloc[:, 1].tolist() == ["1.27", "3.09"]
    assert t["Pure-H2 optimum"].tolist() == ["< 0.1", "3.142"]
    assert t["Paper's pair"].tolist() == [
        "achievable, not optimal",
        "unreachable: ν_p below the pure-H2 optimum",
    ]
    assert mixed_tables.verdict(0.0, 1.6, NU_P) == "below the LMI front"


@pytest.fixture(scope="module")
def designs():
    p = paper_parameters()
    return {"H∞": hinf_design_for(p), "H2": h2_design_for(p)}


def test_step_metrics_table(designs):
    plant = depth_plane_ss(speed=PAPER.speed)
    steps = {k: analysis.closed_loop_step(d.K, plant) for k, d in designs.items()}
    t = mixed_tables.step_metrics_table(designs, steps)
    base = analysis.step_table(steps)
    assert list(t.columns[:2]) == ["Controller", "Order"]
    assert t.columns[-1] == "Fastest closed-loop pole, decade (rad/s)"
    pd.testing.assert_frame_equal(t[base.columns], base)
    assert t["Order"].tolist() == [d.K.nstates for d in designs.values()]
    assert all(v.startswith("~1e+") for v in t.iloc[:, -1])


def test_long_time_table(designs):
    t = mixed_tables.long_time_table(designs)
    assert t["Controller"].tolist() == ["H∞", "H2"]
    assert t["$z$(10⁷ s) (m)"].tolist() == ["1.000", "1.000"]
    assert set(t["Controller stable"]) <= {"yes", "no"}
    z30 = t["$z$(30 s) (m)"].astype(float)
    assert ((z30 > 0.8) & (z30 < 1.0)).all()
    assert (abs(z30 - t["Regularised $T(0)$"].astype(float)) < 2e-3).all()


def test_an_lmi_design_shows_its_pole_disk(designs):
    import dataclasses

    d = designs["H∞"]
    plant = depth_plane_ss(speed=PAPER.speed)
    steps = {"lmi": analysis.closed_loop_step(d.K, plant)}
    inside = {"lmi": dataclasses.replace(d, info={"pole_bound": 1e4})}
    outside = {"lmi": dataclasses.replace(d, info={"pole_bound": 1e2})}  # a disk the loop does not respect
    assert mixed_tables.step_metrics_table(inside, steps).iloc[0, -1] == "≤ 1e+04 (pole disk)"
    assert mixed_tables.step_metrics_table(outside, steps).iloc[0, -1].startswith("~1e+")
