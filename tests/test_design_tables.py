"""Tables of the mixed-sensitivity, results and beyond chapters (auvlib.book.design_tables, analysis)."""

import numpy as np
import pytest

from auvlib.base.digits import shown
from auvlib.book import design_tables
from auvlib.control import analysis
from auvlib.control.analysis import REDUCTION_METHODS
from auvlib.control.loops import loop_functions
from auvlib.control.verify import verify_design
from auvlib.study.study import hinf_design_for, paper_parameters


@pytest.fixture(scope="module")
def design():
    return hinf_design_for(paper_parameters())


def test_weights_table_lists_the_three_weights_and_the_plant(design):
    p = paper_parameters()
    t = design_tables.weights_table(p.weights(), p.plant(), p.speed)
    assert list(t["Block"]) == ["$W_1$", "$W_2$", "$W_3$", "$G$ at U = 1 m/s"]
    assert "0" in t.loc[3, "Poles"]  # the integrator of G


def test_gamma_table_values(design, paper):
    t = design_tables.gamma_table(design, paper["hinf_gamma"])
    assert list(t["$\\gamma$"]) == [shown(design.gamma_opt), shown(design.gamma), shown(paper["hinf_gamma"])]
    assert t.iloc[0, 2].startswith("-") and t.iloc[1, 2].startswith("+") and t.iloc[2, 2] == "—"


def test_controller_and_verification_tables(design):
    t = dict(design_tables.controller_table(design).values)
    assert t["order"] == f"{design.controller_order} states"
    v = verify_design(design)
    vt = dict(design_tables.verification_table(design, v, loop_functions(design.plant, design.K)).values)
    assert vt["closed loop internally stable (S, T, KS, GS)"] == "yes"
    assert vt["$\\|[W_1S;\\ W_2KS;\\ W_3T]\\|_\\infty$"] == shown(v.hinf_norm)
    c = design_tables.condition_table(design)
    assert c["Reciprocal condition"].iloc[0] == shown(design.rcond[0])


def test_reduction_study_verifies_each_method(design):
    table, reduced, closed = design_tables.reduction_study(design, 4, REDUCTION_METHODS)
    assert list(table["Method"]) == list(REDUCTION_METHODS) == list(reduced)
    assert (table["Order"] == 4).all()
    modal = table.set_index("Method").loc["modal-residualisation"]
    assert modal["$< 1$"] == "yes" and modal["Loop stable"] == "yes"
    assert "full" in closed


def test_step_table_reads_the_metrics():
    t = np.linspace(0, 10, 1001)
    z = 1 - np.exp(-t) * np.cos(2 * t)
    table = analysis.step_table({"test": {"t": t, "z": z, "u": np.radians(5) * np.exp(-t)}})
    m = analysis.step_metrics(t, z)
    assert table.loc[0, "Overshoot (%)"] == shown(m.overshoot)
    assert table.loc[0, "Peak |δs| (°)"] == shown(5.0)
    never = analysis.step_table({"creep": {"t": t, "z": 0.5 * t / 10, "u": 0 * t}})
    assert never.loc[0, "2 % settling (s)"] == "not settled"
