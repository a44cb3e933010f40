"""The reproduction report: one row per claim of Section 6, with units, status and links."""

import copy
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from auvlib.base import verdicts
from auvlib.base.params import paper_values
from auvlib.book import report_tables
from auvlib.book.tables import math_html, styled, styled_report
from auvlib.study import errata, report_data, reproduce
from auvlib.study.study import paper_parameters

BOOK = Path(__file__).resolve().parents[1] / "book"


@pytest.fixture(scope="module")
def report():
    return report_tables.report_table(paper_parameters())


def test_a_row_for_every_claim_of_section_6(report):
    claims = reproduce.claims()
    numbered = [k for k in paper_values()]
    rows = report_data.report_rows(paper_parameters())
    assert sorted(rows["key"]) == sorted(numbered + list(claims))
    assert len(report) == len(numbered) + len(claims)
    for key, claim in claims.items():
        assert f"“{claim['quote']}”" in set(report["Claim"]), key
    assert set(report["Status"]) <= {s.badge for s in verdicts.Status}
    assert {s[0] for s in report["Status"]} <= {"✔", "≈", "✘"}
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
    core = reproduce.core_measurements(paper_parameters())
    assert first["Paper"] == "—" and first["Status"] == report_data.gamma_opt_row(core)["status"].badge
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
    # computed once, however the arguments are written (claim_measurements passes with_mixed)
    assert reproduce.qualitative_results(paper_parameters(), True) is q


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
    html = styled_report(report).to_html()
    assert 'href="mixed_sensitivity.html#sec-gamma"' in html
    assert "#d4edda" in html and "#f8d7da" in html
    assert "row_heading" not in html  # no index column
    assert "…" not in html


def test_explanations_are_prose_with_links():
    md = report_tables.report_explanations(paper_parameters())
    paragraphs = md.split("\n\n")
    assert len(paragraphs) == len(reproduce.ROW_ORDER)
    assert all(re.search(r"\{ref\}`[\w ]+ <sec-[\w-]+>`", p) for p in paragraphs)


def test_errata_in_one_form():
    t = errata.errata_table()
    assert list(t.columns) == ["No.", "Where", "Printed", "Should read", "Evidence"]
    assert list(t["No."]) == list(range(1, len(t) + 1)) and len(t) == 10
    # the slips the modelling chapter lists are rows, read the same way
    modelling = (BOOK / "src" / "modelling.py").read_text(encoding="utf-8")
    eq13 = t[t["Where"] == "Eq. 13"].iloc[0]
    assert "z^T z" in eq13["Should read"] and "z^Tz" in modelling.replace(" ", "")
    assert t["Printed"].str.contains("In equation (4)", regex=False).any() and "equation (4)" in modelling
    fin = errata.erratum_fin_moment()
    assert f"{fin['Mdelta_printed']:g}" in t.loc[0, "Printed"]
    assert t.notna().all().all()


def test_headline_table_is_the_short_report():
    t = report_tables.headline_table(paper_parameters())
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


# --------------------------------------------------------------------------- verdicts computed from numbers
# Each test below feeds rows_from_measurements made-up measurements (the paper's design's own
# measurements, measured in this process, with one number changed) and checks that the status
# and the sentence follow the number, by the rule and tolerance kept in data/.

Status = verdicts.Status


@pytest.fixture(scope="module")
def measured():
    return reproduce.measurements(paper_parameters())


def _rows(m):
    return {r["key"]: r for r in report_data.rows_from_measurements(m)}


def _with(m, path, value):
    out = copy.deepcopy(m)
    *head, last = path
    d = out
    for k in head:
        d = d[k]
    d[last] = value
    return out


def _says_as_the_paper_says_only_when_reproduced(rows):
    for key, r in rows.items():
        if "as the paper says" in r["explanation"]:
            assert r["status"] is Status.REPRODUCED, key
        if "against what the paper says" in r["explanation"]:
            assert r["status"] is Status.NOT_REPRODUCED, key


def test_every_verdict_of_the_paper_design_follows_its_rule(measured):
    rows = _rows(measured)
    _says_as_the_paper_says_only_when_reproduced(rows)
    # the pitch reading |θ| ≤ max_deg fails for the paper's design: ✘, whatever the explanation
    pitch = reproduce.claims()["fig11_pitch"]
    assert measured["claims"]["max_pitch_deg"] > pitch["max_deg"]
    assert rows["fig11_pitch"]["status"] is Status.NOT_REPRODUCED
    assert "outside the small-angle range" in rows["fig11_pitch"]["explanation"]


def _gamma_opt_cases():
    tol = reproduce.tolerance("hinf_gamma_opt")
    p = paper_values()[tol["compared_with"]]["value"]
    band = tol["band_above_rel"]
    return [
        (p, Status.REPRODUCED, "rounds to the paper's"),
        (p / (1 + band / 2), Status.EXPLAINED, "at which MATLAB's γ-iteration stops"),
        (p / (1 + 2 * band), Status.NOT_REPRODUCED, "more than the"),
        (p * (1 + band), Status.NOT_REPRODUCED, "below γ_opt"),
        (p - tol["printed_half_unit"], Status.UNDECIDED, "undecided"),
    ]


@pytest.mark.parametrize("gamma_opt, status, words", _gamma_opt_cases())
def test_gamma_opt_verdict_follows_the_measured_optimum(measured, gamma_opt, status, words):
    row = report_data.gamma_opt_row({**measured["core"], "gamma_opt": gamma_opt})
    assert row["status"] is status
    assert words in row["explanation"]
    assert reproduce.shown(gamma_opt) in row["explanation"]


def _rtol_cases():
    out = []
    for key, path in (
        ("hinf_gamma", ("core", "gamma")),
        ("h2_norm", ("core", "h2_norm")),
        ("mixed_h2_norm", ("mixed", "closest", "h2_norm")),
        ("mixed_hinf_norm", ("mixed", "closest", "hinf_norm")),
    ):
        p, rtol = paper_values()[key]["value"], reproduce.tolerance(key)["rtol"]
        out += [
            (key, path, p * (1 + rtol / 2), Status.REPRODUCED, "within"),
            (key, path, p * (1 - 2 * rtol), Status.NOT_REPRODUCED, "from the paper's"),
            (key, path, p * (1 + rtol), Status.UNDECIDED, "undecided"),
        ]
    return out


@pytest.mark.parametrize("key, path, value, status, words", _rtol_cases())
def test_numbered_rows_follow_the_relative_tolerance(measured, key, path, value, status, words):
    row = _rows(_with(measured, path, value))[key]
    assert row["status"] is status
    assert words in row["explanation"]
    shown_difference = report_tables.display_row(row)["Difference"]
    assert shown_difference == f"{reproduce.relative_difference(paper_values()[key]['value'], value):.2%}"


def test_controller_order_verdict(measured):
    paper = int(paper_values()["hinf_controller_order"]["value"])
    band = reproduce.tolerance("hinf_controller_order")["order_band"]
    core = measured["core"]
    same = _rows(_with(measured, ("core", "central_order"), paper))["hinf_controller_order"]
    assert same["status"] is Status.REPRODUCED and "the paper's order" in same["explanation"]
    reducible = {**core, "central_order": paper + band, "reduced_order": paper, "reduced_hinf_norm": 0.5}
    row = _rows({**measured, "core": reducible})["hinf_controller_order"]
    assert row["status"] is Status.EXPLAINED and "eq. 16 still met" in row["explanation"]
    violated = _rows({**measured, "core": {**reducible, "reduced_hinf_norm": 1.5}})["hinf_controller_order"]
    assert violated["status"] is Status.NOT_REPRODUCED and "eq. 16 violated" in violated["explanation"]
    far = _rows({**measured, "core": {**reducible, "central_order": paper + band + 1}})["hinf_controller_order"]
    assert far["status"] is Status.NOT_REPRODUCED
    assert report_tables.display_row(far)["Difference"].startswith(f"+{band + 1} (central)")


@pytest.mark.parametrize(
    "change, status, words",
    [
        ({"hinf_norm": 0.5}, Status.REPRODUCED, "eq. 16 holds"),
        ({"hinf_norm": 1.5}, Status.NOT_REPRODUCED, "≥ 1"),
        ({"hinf_norm": 1.0}, Status.UNDECIDED, "within round-off of 1"),
        ({"hinf_norm": 0.5, "closed_loop_stable": False, "slowest_pole": 0.1}, Status.NOT_REPRODUCED, "unstable loop"),
    ],
)
def test_norm_below_one_verdict(measured, change, status, words):
    row = _rows({**measured, "core": {**measured["core"], **change}})["hinf_norm_below_one"]
    assert row["status"] is status and words in row["explanation"]


@pytest.mark.parametrize(
    "key, path", [("sensitivity_peak_frequency", ("core",)), ("worst_sensitivity_peak_frequency", ("robust",))]
)
def test_frequency_rows_say_where_the_peak_is(measured, key, path):
    paper = paper_values()[key]["value"]
    near = reproduce.tolerance(key)["near_factor"]
    name = "sensitivity_peak_frequency" if path == ("core",) else "worst_frequency"

    def row(w):
        return _rows(_with(measured, (*path, name), w))[key]

    at_paper, far_below, far_above, edge = row(paper), row(paper / near**2), row(paper * near**2), row(paper * near)
    assert at_paper["status"] is Status.REPRODUCED and "as the paper says" in at_paper["explanation"]
    for r, w, side in ((far_below, paper / near**2, "below"), (far_above, paper * near**2, "above")):
        assert r["status"] is Status.NOT_REPRODUCED
        assert f"near {reproduce.decade(w)} rad/s" in r["explanation"] and side in r["explanation"]
        difference = report_tables.display_row(r)["Difference"]
        assert "%" not in difference
        assert difference == ("÷" if side == "below" else "×") + reproduce.shown(near**2, "fast")
    assert edge["status"] is Status.UNDECIDED and "undecided" in edge["explanation"]


def test_worst_case_sentence_compares_with_the_nominal_peak(measured):
    w = measured["robust"]["worst_frequency"]
    near = reproduce.tolerance("worst_sensitivity_peak_frequency")["near_factor"]
    like = _rows(_with(measured, ("core", "sensitivity_peak_frequency"), w))["worst_sensitivity_peak_frequency"]
    apart = _rows(_with(measured, ("core", "sensitivity_peak_frequency"), w * near**2))
    assert "like the nominal one" in like["explanation"]
    assert "where the nominal one is at" in apart["worst_sensitivity_peak_frequency"]["explanation"]


def test_uncertain_stability_verdict(measured):
    rob = measured["robust"]
    margin = reproduce.round_off("pole_abs")
    unstable = {**rob, "stable_fraction": 1 - 1 / rob["samples"], "max_spectral_abscissa": 10 * margin}
    row = _rows({**measured, "robust": unstable})["uncertain_loops_stable"]
    assert row["status"] is Status.NOT_REPRODUCED and "1 of the samples" in row["explanation"]
    marginal = {**rob, "max_spectral_abscissa": -margin / 2}
    row = _rows({**measured, "robust": marginal})["uncertain_loops_stable"]
    assert row["status"] is Status.UNDECIDED and "undecided" in row["explanation"]


def test_mixed_step_verdict_counts_the_designs_near_the_paper(measured):
    paper = paper_values()["mixed_step_final_value"]["value"]
    atol = reproduce.tolerance("mixed_step_final_value")["atol"]
    base = _rows(measured)["mixed_step_final_value"]
    assert base["status"] is Status.NOT_REPRODUCED and "none is within" in base["explanation"]
    mix = {**measured["mixed"], "step_values": [*measured["mixed"]["step_values"], paper + atol / 2]}
    mix["closest"] = {**mix["closest"], "step_30s": paper + atol / 2}
    row = _rows({**measured, "mixed": mix})["mixed_step_final_value"]
    assert row["status"] is Status.REPRODUCED and "1 within" in row["explanation"]


def _claim_cases():
    c = reproduce.claims()
    t, b, hump, pitch = c["set_point_tracking"], c["input_disturbance"], c["fig8_hump"], c["fig11_pitch"]
    return [
        (
            "set_point_tracking",
            {"overshoot": {"hinf": t["max_overshoot_pct"] / 2}, "final_value": {"hinf": 1.0}},
            Status.REPRODUCED,
            "within the reading's",
        ),
        (
            "set_point_tracking",
            {"overshoot": {"hinf": t["max_overshoot_pct"]}, "final_value": {"hinf": 1.0}},
            Status.UNDECIDED,
            "within round-off of the reading's",
        ),
        ("disturbance_rejection", {"w1s_norm": 1.5}, Status.NOT_REPRODUCED, "does not hold"),
        ("input_disturbance", {"bias_error": b["tolerance_m"] / 2}, Status.REPRODUCED, "is rejected"),
        ("h2_overshoot", {"overshoot": {"h2": 1.0, "hinf": 2.0}}, Status.NOT_REPRODUCED, "does not overshoot more"),
        ("h2_overshoot", {"overshoot": {"h2": 2.0, "hinf": 2.0}}, Status.UNDECIDED, "undecided"),
        (
            "h2_oscillation",
            {"reversal_counts": {"h2": (1, 1, 1), "hinf": (2, 2, 2)}},
            Status.NOT_REPRODUCED,
            "does not oscillate more",
        ),
        ("h2_oscillation", {"reversal_counts": {"h2": (3, 2, 2), "hinf": (2, 2, 2)}}, Status.UNDECIDED, "undecided"),
        (
            "fig8_hump",
            {"sigma_maxima": [(hump["low_rad_s"] * hump["high_rad_s"]) ** 0.5]},
            Status.REPRODUCED,
            "as the paper says",
        ),
        ("fig8_hump", {"sigma_maxima": [hump["high_rad_s"]]}, Status.UNDECIDED, "undecided"),
        (
            "fig11_pitch",
            {"max_pitch_deg": pitch["max_deg"] / 3},
            Status.REPRODUCED,
            "stays within the small-angle range",
        ),
        (
            "fig11_pitch",
            {"final_pitch_deg": 10 * pitch["final_deg"], "max_pitch_deg": pitch["max_deg"] / 3},
            Status.NOT_REPRODUCED,
            "does not return to level",
        ),
        ("mixed_no_oscillation", {"reversal_counts": {"mixed": (0, 0, 0)}}, Status.REPRODUCED, "never reverses"),
        ("mixed_no_oscillation", {"reversal_counts": {"mixed": (1, 0, 0)}}, Status.UNDECIDED, "undecided"),
    ]


@pytest.mark.parametrize("key, change, status, words", _claim_cases())
def test_claim_verdicts_and_sentences_follow_the_measurements(measured, key, change, status, words):
    q = copy.deepcopy(measured["claims"])
    for name, value in change.items():
        if isinstance(value, dict):
            q[name] = {**q[name], **value}
        else:
            q[name] = value
    rows = _rows({**measured, "claims": q})
    base = _rows(measured)
    assert rows[key]["status"] is status
    assert words in rows[key]["explanation"]
    assert rows[key]["explanation"] != base[key]["explanation"]
    _says_as_the_paper_says_only_when_reproduced(rows)


def test_headline_findings_follow_the_core_numbers(monkeypatch, measured):
    paper_w = paper_values()["sensitivity_peak_frequency"]["value"]
    study = paper_parameters()
    found = report_tables.headline_findings(study)
    assert f"near {reproduce.decade(measured['core']['sensitivity_peak_frequency'])} rad/s" in found
    moved = {**measured["core"], "sensitivity_peak_frequency": paper_w}
    monkeypatch.setattr(report_tables, "core_measurements", lambda s: moved)
    assert "“near 10² rad/s” reproduces" in report_tables.headline_findings(study)


def test_a_variant_is_judged_on_its_own_design(monkeypatch):
    from auvlib.study.study import StudyParameters
    from auvlib.uncertain import robust

    study = StudyParameters.from_values(backoff=1.02, speed=1.5)
    core = reproduce.core_measurements(study)
    assert core["gamma"] == pytest.approx(study.backoff * core["gamma_opt"])
    row = {r["key"]: r for r in report_data.numbered_rows({"core": core})}["hinf_gamma"]
    assert row["measured"] == core["gamma"]
    assert f"{study.backoff:g}·γ_opt" in row["explanation"]
    # the uncertainty analysis runs at the variant's speed, with the variant's controller
    seen = []

    class Frame:
        frame = pd.DataFrame({"spectral_abscissa": [-1.0], "stable": [True]})

    def analysis(K, *a, speed=None, **kw):
        seen.append((K, speed))
        return Frame()

    monkeypatch.setattr(robust, "sample_analysis", analysis)
    monkeypatch.setattr(robust, "vertex_analysis", analysis)
    monkeypatch.setattr(robust, "optimise_worst_sensitivity", analysis)
    monkeypatch.setattr(robust, "summarise", lambda r: {})
    reproduce.robust_results.__wrapped__(study)
    K = reproduce.core_results(study)["hinf"].K
    assert seen == [(K, study.speed)] * 3


def test_rows_for_a_chapter_are_the_reports_rows():
    """The chapters' conclusion sentences (rows_for) are the report's, measured on less."""
    from auvlib.study.report_data import rows_for

    keys = [
        "sensitivity_peak_frequency",
        "worst_sensitivity_peak_frequency",
        "fig8_hump",
        "h2_overshoot",
        "h2_oscillation",
        "mixed_h2_norm",
        "mixed_step_final_value",
    ]
    study = paper_parameters()
    rows = rows_for(study, keys)
    full = report_data.report_rows(study).set_index("key")
    for k in keys:
        assert rows[k]["status"] == full.loc[k, "status"], k
        assert rows[k]["explanation"] == full.loc[k, "explanation"], k
    with pytest.raises(KeyError, match="mixed_no_oscillation"):
        rows_for(study, ["mixed_no_oscillation"])
