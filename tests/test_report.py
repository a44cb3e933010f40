"""The reproduction report: one row per claim of Section 6, with units, status and links."""

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from auvlib import errata, reproduce
from auvlib.params import paper_values
from auvlib.study import paper_parameters
from auvlib.tables import math_html, styled

BOOK = Path(__file__).resolve().parents[1] / "book"


@pytest.fixture(scope="module")
def report():
    return reproduce.report_table(paper_parameters())


def test_a_row_for_every_claim_of_section_6(report):
    claims = reproduce.claims()
    numbered = [k for k in paper_values()]
    rows = reproduce.report_rows(paper_parameters())
    assert sorted(rows["key"]) == sorted(numbered + list(claims))
    assert len(report) == len(numbered) + len(claims)
    for key, claim in claims.items():
        assert f"“{claim['quote']}”" in set(report["Claim"]), key
    assert set(report["Status"]) <= {"✔ reproduced", "≈ explained", "✘ not reproduced"}
    assert report["Unit"].str.len().min() > 0


def test_rows_link_to_labels_that_exist(report):
    labels = {}
    for src in (BOOK / "src").glob("*.py"):
        labels[src.stem] = set(re.findall(r"^# \((sec-[\w-]+)\)=", src.read_text(), re.M))
    for page, label in report["Computed in"]:
        assert label in labels[page], (page, label)


def test_gamma_opt_row_and_values(report):
    row = report.set_index("Claim")
    first = report.iloc[0]
    assert first["Paper"] == "—" and first["Status"] == "≈ explained"
    gamma_opt = float(first["This study"])
    gamma = float(report.iloc[1]["This study"])
    assert gamma_opt < gamma < paper_values()["hinf_gamma"]["value"] * 1.005
    assert "(central)" in row.loc["Order of the H∞ controller", "This study"]


def test_qualitative_readings_measure_what_they_claim():
    q = reproduce.qualitative_results(paper_parameters())
    m = q["metrics"]
    # the H2 loop overshoots more than the H∞ loop (Fig. 9 reading), measured on the steps
    assert m["h2"].overshoot > m["hinf"].overshoot > 0
    # the paper's controller cancels the integrator: the depth is short of 1 m at 30 s
    assert 0.5 < m["hinf"].final_value < 0.98
    # the only σ(S) hump is near 10 rad/s, not between 30 and 300 rad/s
    assert q["humps"] == []
    assert q["w1s_norm"] < 1 and q["closed_loop_stable"]


def test_direction_reversals_and_local_maxima():
    t = np.linspace(0, 10, 2001)
    creep = 1 - np.exp(-t)
    assert reproduce.direction_reversals(creep, 0.01) == []
    ringing = 1 - np.exp(-0.3 * t) * np.cos(3 * t)
    assert len(reproduce.direction_reversals(ringing, 0.01)) >= 3
    w = np.logspace(-1, 3, 401)
    peak = 1 / np.abs(1 - (w / 10) ** 2 + 0.2j * w / 10)
    (found,) = reproduce.local_maxima(w, peak, 1, 100)
    assert found == pytest.approx(10, rel=0.05)
    assert reproduce.local_maxima(w, peak, 30, 300) == []


def test_styled_report_has_no_index_badges_and_links(report):
    html = reproduce.styled_report(report).to_html()
    assert 'href="mixed_sensitivity.html#sec-gamma"' in html
    assert "#d4edda" in html and "#f8d7da" in html
    assert "row_heading" not in html  # no index column
    assert "…" not in html


def test_explanations_are_prose_with_links():
    md = reproduce.report_explanations(paper_parameters())
    paragraphs = md.split("\n\n")
    assert len(paragraphs) == len(reproduce.ROW_ORDER)
    assert all(re.search(r"\{ref\}`[\w ]+ <sec-[\w-]+>`", p) for p in paragraphs)


def test_errata_in_one_form():
    t = errata.errata_table()
    assert list(t.columns) == ["No.", "Where", "Printed", "Should read", "Evidence"]
    assert list(t["No."]) == list(range(1, len(t) + 1)) and len(t) == 9
    fin = errata.erratum_fin_moment()
    assert f"{fin['Mdelta_printed']:g}" in t.loc[0, "Printed"]
    assert t.notna().all().all()


def test_headline_table_is_the_short_report():
    t = reproduce.headline_table(paper_parameters())
    assert t.iloc[0]["Claim"].startswith("Optimal level")
    assert list(t.columns) == ["Claim", "Paper", "This study", "Unit", "Difference", "Status", "Computed in"]
    assert (t["Status"].str[0].isin(["✔", "≈", "✘"])).all()


def test_math_in_tables_is_typeset():
    assert math_html("$M_q$ (kg m²)") == '<span class="math notranslate nohighlight">\\(M_q\\)</span> (kg m²)'
    html = styled(pd.DataFrame({"$\\gamma$": ["0.885"]})).to_html()
    assert "\\(\\gamma\\)" in html and "$" not in html
    a = styled(pd.DataFrame({"x": ["1"]})).to_html()
    b = styled(pd.DataFrame({"x": ["2"]})).to_html()
    assert re.search(r'id="(T_\w+)"', a).group(1) == re.search(r'id="(T_\w+)"', b).group(1)
