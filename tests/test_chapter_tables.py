"""Tests of auvlib.book.chapter_tables: the tables of the modelling, uncertainty, H∞-theory and
robustness chapters (values, columns, and the digits they print)."""

import numpy as np
import pytest

from auvlib.base import model, params
from auvlib.book import chapter_tables as ct_tables
from auvlib.book import robustness_tables, theory_tables
from auvlib.book.tables import styled
from auvlib.control import theory
from auvlib.control.norms import hinf_norm
from auvlib.uncertain import uncertainty


def _no_code_names(df):
    """No column or cell names a parameter by its code name or writes units as ``^2``."""
    text = " ".join(map(str, df.columns)) + " " + " ".join(map(str, df.to_numpy().ravel()))
    for name in ("Mdelta", "Mqdot", "Mtheta", "M_qdot", "M_delta_s", "^2", "…"):
        assert name not in text, name


# ----------------------------------------------------------------------- modelling


def test_units_and_prose():
    assert ct_tables.units("kg m^2/s^2") == "kg m²/s²"
    text = ct_tables.prose('Printed as "M_q"; eq. 7\'s B = -4.16 needs M_delta_s/(Iyy - M_qdot) (see corrected_value)')
    assert text == ("Printed as “$M_q$”; eq. 7's $B_1$ = −4.16 needs $M_{\\delta_s}$/($I_{yy}$ − $M_{\\dot q}$)")


def test_table1_matches_data_and_names_symbols_as_the_paper():
    df = ct_tables.table1()
    assert list(df.columns) == ["Parameter", "Printed as", "Value", "Units", "Description", "Used here", "Note"]
    assert list(df["Parameter"]) == [r"$I_{yy}$", r"$M_{\dot q}$", "$M_q$", r"$M_\theta$", r"$M_{\delta_s}$"]
    # Table 1's duplicated label is kept in "Printed as"
    assert list(df["Printed as"]).count("$M_q$") == 2
    assert list(df["Value"]) == ["3.45", "−4.88", "−6.87", "−5.77", "−3.46"]
    assert list(df["Units"]) == ["kg m²", "kg m²", "kg m²/s", "kg m²/s²", "kg m²/s²"]
    used = dict(zip(df["Parameter"], df["Used here"], strict=True))
    assert used[r"$M_{\delta_s}$"] == "−34.6"
    assert df["Note"].iloc[0] == "" and "factor-10" in df["Note"].iloc[4]
    _no_code_names(df)
    styled(df).to_html()


def test_state_space_comparison():
    df = ct_tables.state_space_comparison(
        model.depth_plane_ss(params.table1_params(), speed=1.0), model.eq7_printed_ss()
    )
    assert list(df.columns) == ["Entry", "Table 1", "Eq. 7 (printed)"]
    rows = {r["Entry"]: (r["Table 1"], r["Eq. 7 (printed)"]) for _, r in df.iterrows()}
    assert rows["$A_{23}$"] == ("−1.000", "−1.54")
    assert rows["$B_1$"] == ("−4.154", "−4.16")
    assert rows["$A_{11}$"][1] == "−0.82"
    assert set(rows) == {"$A_{11}$", "$A_{13}$", "$A_{23}$", "$A_{31}$", "$B_1$"}


# ---------------------------------------------------------------------- uncertainty


def test_uncertainty_table():
    df = ct_tables.uncertainty_table()
    assert list(df.columns) == [
        "Parameter",
        "Description",
        "Nominal",
        "Units",
        "Range",
        "Lowest value",
        "Highest value",
    ]
    assert list(df["Range"]) == ["±20 %", "±25 %", "±25 %"]
    assert list(df["Nominal"]) == ["−34.6", "−4.88", "−5.77"]
    assert list(df["Lowest value"]) == ["−41.52", "−6.100", "−7.212"]
    assert list(df["Highest value"]) == ["−27.68", "−3.660", "−4.327"]
    assert list(df["Description"]) == ["fin lift moment", "added mass", "hydrostatic moment"]
    _no_code_names(df)


def test_factor_table_of_the_vertices():
    df = ct_tables.factor_table(uncertainty.vertex_factors())
    assert list(df.columns) == [
        "Vertex",
        r"$M_{\delta_s}$ (kg m²/s²)",
        r"$M_{\dot q}$ (kg m²)",
        r"$M_\theta$ (kg m²/s²)",
    ]
    assert list(df["Vertex"]) == list(range(1, 9))
    assert set(df[r"$M_{\delta_s}$ (kg m²/s²)"]) == {"−27.68", "−41.52"}
    one = ct_tables.factor_table([1.0, 1.0, 1.0], label="Sample")
    assert one.iloc[0].tolist() == [1, "−34.60", "−4.880", "−5.770"]


# ------------------------------------------------------------------------ H∞ theory


@pytest.fixture(scope="module")
def G0():
    return theory.second_order(wn=1.0, zeta=0.1)


def test_hinf_norm_table(G0):
    df = theory_tables.hinf_norm_table({"G0": G0})
    assert list(df.columns) == [
        "System",
        r"$\|G\|_\infty$ (Hamiltonian)",
        r"$\|G\|_\infty$ (sweep)",
        "Relative difference",
    ]
    peak, _ = theory.second_order_peak(wn=1.0, zeta=0.1)
    assert df.iloc[0].tolist()[:3] == ["G0", f"{peak:.4g}", f"{peak:.4g}"]


def test_crossings_table(G0):
    n0, _ = hinf_norm(G0)
    df = theory_tables.crossings_table(G0, {"below": 0.9 * n0, "above": 1.05 * n0})
    assert list(df.columns) == ["Level", "γ", "Crossings ω (rad/s)", r"$\sigma_{\max}/\gamma$ there"]
    below, above = df.iloc[0], df.iloc[1]
    assert below["Crossings ω (rad/s)"] == "0.9400, 1.037"
    assert below[r"$\sigma_{\max}/\gamma$ there"] == "1.000, 1.000"
    assert above["Crossings ω (rad/s)"] == "none"


def test_hamiltonian_test_table(G0):
    n0, _ = hinf_norm(G0)
    df = theory_tables.hamiltonian_test_table(G0, n0, (0.9, 0.999, 1.001, 1.1))
    assert df.iloc[:, 0].tolist() == ["0.9", "0.999", "1.001", "1.1"]
    assert df.iloc[:, 1].tolist() == ["yes", "yes", "no", "no"]
    assert df.iloc[:, 2].tolist() == ["no", "no", "yes", "yes"]


def test_worst_case_gain_table():
    df = theory_tables.worst_case_gain_table([3, 10], {"a": ([0.5985, 0.87331], "robust"), "b": ([0.96, 0.99], "fast")})
    assert list(df.columns) == ["Horizon (periods)", "a", "b"]
    assert df.to_numpy().tolist() == [[3, "0.5985", "0.96"], [10, "0.8733", "0.99"]]
    with pytest.raises(ValueError):
        theory_tables.worst_case_gain_table([3], {"a": ([1.0, 2.0], "robust")})


def test_h2_norm_table(G0):
    df = theory_tables.h2_norm_table({"G0": G0}, {"G0": theory.second_order_h2(1.0, 0.1)})
    assert list(df.columns) == ["System", "Closed form", "Lyapunov", "Impulse energy"]
    assert df.iloc[0].tolist() == ["G0", "1.581", "1.581", "1.581"]
    assert theory_tables.h2_norm_table({"G0": G0})["Closed form"].iloc[0] == "—"


def test_gamma_shift_table():
    df = theory_tables.gamma_shift_table([(1.0, 0.8813), (1e-2, 0.88110001), (1e-4, 0.8811)])
    assert list(df.columns) == ["Shift ε (rad/s)", r"$\gamma_\mathrm{opt}$", "Relative change from ε = 1e-04"]
    assert df["Shift ε (rad/s)"].tolist() == ["1", "0.01", "0.0001"]
    assert df.iloc[:, 2].tolist() == ["0.00023", "< 1e-04", "< 1e-04"]


def test_hinf_design_tables(hinf):
    CL = hinf.P_exact.lft(hinf.K, 1, 1)
    _, _, u = theory.worst_case_direction(CL, hinf_norm(CL)[1])
    share = np.abs(u) ** 2
    df = theory_tables.channel_table(CL, share)
    assert df["Channel"].tolist() == ["$W_1 S$", "$W_2 KS$", "$W_3 T$"]
    assert df.iloc[:, 1].tolist() == ["0.80", "0.019", "0.18"]
    with pytest.raises(ValueError):
        theory_tables.channel_table(CL, share[:2])

    g = theory_tables.gamma_level_table(hinf, (0.99, 1.05))
    assert g.iloc[:, 0].tolist() == ["0.99", "1.05"]
    assert g["Loop stable"].tolist() == ["no", "yes"]
    assert g.iloc[0, -1] == "∞"

    e = theory_tables.output_injection_table({"exact": hinf.P_exact, "regularised": hinf.P})
    assert e.iloc[0, 1].startswith("0, ") and e.iloc[1, 1].startswith("−0.0001, ")


# ----------------------------------------------------------------------- robustness


def _report(scale, optimised=2.0, negative=False):
    f = {"Mdelta": 1.2, "Mqdot": 0.75, "Mtheta": 1.25}
    d = {"Mdelta": 1.87, "Mqdot": -0.0847 if negative else 0.393, "Mtheta": 2.08}
    return {
        "samples": 2000,
        "stable_fraction": 1.0,
        "vertices": [{"stable": True}] * 7 + [{"stable": False}],
        "vertices_stable": False,
        "nominal_sensitivity_peak": 1.5,
        "vertex_worst_sensitivity_peak": 1.9,
        "worst_sensitivity_peak": 1.957,
        "optimised_worst_sensitivity_peak": optimised,
        "optimised_worst_sensitivity_frequency": 13.52,
        "optimised_worst_parameters": f,
        "robust_stability_margin": scale,
        "exact_stability_margin": scale,
        "destabilising_scale": scale * (1 + 1e-9),
        "destabilising_parameters": d,
    }


def test_robustness_tables():
    reports = {"H∞": _report(4.3391, negative=True), "H2": _report(2.4286)}
    s = robustness_tables.stability_table(reports)
    assert s.columns[:3].tolist() == ["Controller", "Stable samples", "Stable vertices"]
    assert s.iloc[0].tolist() == ["H∞", "2000 of 2000", "7 of 8", "1.500", "1.900"]

    w = robustness_tables.worst_sensitivity_table(reports)
    assert w.columns.tolist() == [
        "Controller",
        r"Sampled worst $\|S\|_\infty$",
        r"Optimised worst $\|S\|_\infty$",
        "at ω (rad/s)",
        r"$M_{\delta_s}$ factor",
        r"$M_{\dot q}$ factor",
        r"$M_\theta$ factor",
    ]
    assert w.iloc[0].tolist() == ["H∞", "1.957", "2.000", "13.5", "1.20", "0.750", "1.25"]

    m = robustness_tables.margin_table(reports)
    assert m.columns[:4].tolist() == ["Controller", "μ margin $k_m$", "Exact margin", "Destabilising scale"]
    assert m.iloc[0].tolist() == ["H∞", "4.339", "4.339", "4.339", "1.87", "−0.0847", "2.08"]
    assert m.iloc[1, 1] == "2.429"
    for df in (s, w, m):
        _no_code_names(df)
        styled(df).to_html()


def test_robustness_checks():
    good = {"a": _report(2.0)}
    assert robustness_tables.robustness_checks(good) == {
        "optimised_not_below_sampled": True,
        "margin_bracketed": True,
        "all_stable": False,  # one vertex of _report is unstable
        "samples": 2000,
        "vertices": 8,
    }
    bad = {"a": _report(2.0), "b": _report(2.0, optimised=1.0)}
    bad["b"]["destabilising_scale"] = 1.0
    checks = robustness_tables.robustness_checks(bad)
    assert not checks["optimised_not_below_sampled"] and not checks["margin_bracketed"]
    stable = _report(2.0)
    stable["vertices"] = [{"stable": True}] * 8
    stable["vertices_stable"] = True
    assert robustness_tables.robustness_checks({"a": stable})["all_stable"]


def test_mu_feature_table_lists_notches_and_corners():
    from auvlib.book.robustness_tables import mu_feature_table

    features = {
        "K": {
            "mu_peak": 0.25,
            "mu_peak_frequency": 22.0,
            "notches": [0.2, 20.0],
            "cusps": [{"frequency": 22.1}],
            "bound_switches": [],
        }
    }
    row = mu_feature_table(features).iloc[0]
    assert row["max μ"] == "0.250" and row["μ = 0 at ω (rad/s)"] == "0.200, 20.0"
    assert row["corners (rad/s)"] == "22.1" and row["bound switches (rad/s)"] == "—"


def test_worst_case_search_table_reads_both_searches():
    from auvlib.base.digits import shown
    from auvlib.book.robustness_tables import worst_case_search_table

    sampled = {"samples": 2000, "worst_sensitivity_peak": 1.957, "worst_sensitivity_frequency": 13.44}
    worst = {"peak": 1.970, "frequency": 13.5, "factors": {"Mdelta": 1.2, "Mqdot": 0.75, "Mtheta": 1.25}}
    t = worst_case_search_table(sampled, worst)
    assert list(t["Search"]) == ["largest of 2000 samples", "optimised over the box"]
    assert t.iloc[1, 1] == shown(1.970) and t.iloc[0, 3] == "—"
    assert t.iloc[1, 3:].tolist() == ["1.20", "0.750", "1.25"]
