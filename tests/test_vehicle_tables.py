"""Tables of the chapter Beyond the paper (auvlib.book.vehicle_tables)."""

from auvlib.book import requirement_tables, vehicle_tables
from auvlib.vehicle import specification
from auvlib.vehicle.remus import remus_data


def test_coefficient_table_is_the_data_file():
    t = vehicle_tables.coefficient_table()
    data = remus_data()["coefficients"]
    assert len(t) == len(data) - 1  # g is not a vehicle coefficient
    row = t.set_index("Symbol").loc["$M_{uu\\delta_s}$"]
    assert row["Value"] == f"{data['Muuds']['value']:g}" and "Prestero" in row["Source"]
    assert not t["Unit"].str.contains(r"\^").any()


def test_plant_comparison_has_the_four_speeds():
    gains, roots = vehicle_tables.plant_comparison_tables()
    assert list(gains["U (m/s)"]) == ["1", "1.5", "2", "2.5"] == list(roots["U (m/s)"])
    remus = [float(x) for x in gains["$\\dot q/\\delta_s$ REMUS (1/s²)"]]
    assert remus[2] / remus[0] > 3.9  # fin lift ∝ U² (with a little heave coupling)
    assert all(float(x) > 0 for x in gains["hard-over bound, 10 m (s)"])


def test_mdelta_table_reads_the_evidence():
    from auvlib.base.digits import shown
    from auvlib.study.remus_paper import mdelta_evidence

    e = mdelta_evidence()
    t = vehicle_tables.mdelta_table(e)
    # Table 1's value as the paper prints it; the computed one with the digits the verdict uses too
    assert t.loc[0, "Value"] == f"{e['Mdelta_table1']:g}" and t.loc[1, "Value"] == shown(e["Mdelta_eq7"])
    assert f"the {shown(e['Mdelta_eq7'])} that eq. 7 needs" in e["verdict"]
    assert f"B = {shown(e['B_remus_1ms_coupled'])} 1/s²" in e["verdict"]
    assert t.loc[3, "Value"] == shown(e["B_remus_1ms_coupled"])
    assert abs(e["Mdelta_eq7"] / e["Mdelta_table1"] - 10) < 0.1  # the factor of ten of the erratum


def test_coefficient_prose_uses_the_paper_symbols():
    t = vehicle_tables.coefficient_table()
    text = " ".join(t["Meaning"]) + " ".join(t["Source"])
    assert "$M_{uu\\delta_s}$" in text and "$Z_{\\dot w}$" in text
    assert "M_uwa" not in text and "Z_wdot" not in text


def test_run_tables_and_requirements_read_the_runs():
    import math

    import pandas as pd

    df = pd.DataFrame(
        [
            {
                "autopilot": "study",
                "speed U (m/s)": 1.0,
                "step (m)": 10.0,
                "overshoot (%)": 1.0,
                "settling 2 % (s)": 30.0,
                "hard-over bound (s)": 23.4,
                "max |θ| (deg)": 26.0,
                "max |δs| (deg)": 15.0,
                "time at fin limit (s)": 0.2,
                "depth error at end (m)": 1e-6,
            },
            {
                "autopilot": "pid",
                "speed U (m/s)": 1.0,
                "step (m)": 10.0,
                "overshoot (%)": 0.5,
                "settling 2 % (s)": math.inf,
                "hard-over bound (s)": 23.4,
                "max |θ| (deg)": 31.0,
                "max |δs| (deg)": 15.0,
                "time at fin limit (s)": 0.0,
                "depth error at end (m)": 0.02,
            },
        ]
    )
    t = vehicle_tables.run_table(df)
    assert list(t["Settling 2 % (s)"]) == ["30", "never"]
    assert list(t["Error at end (cm)"]) == ["< 0.1", "2.0"]
    v = requirement_tables.requirement_verdicts(df)
    assert set(v["run"]) == {"10 m at 1 m/s"}
    req = requirement_tables.requirements_table(v)
    assert list(req.columns) == ["Requirement", "Run", "Limit", "study", "PID"]
    met = dict(zip(req["Requirement"], req["study"], strict=True))
    assert met["overshoot"] == "✔" and met["settling 2 %"] == "✔"
    assert met["settling no later than the PID"] == "✔"  # the PID never settles
    pid = dict(zip(req["Requirement"], req["PID"], strict=True))
    assert pid["max |θ|"] == "✘" and pid["settling 2 %"] == "✘" and pid["settling no later than the PID"] == "—"
    assert "meets its specification" in requirement_tables.requirements_summary(v)
    # within the band of its limit a verdict is undecided, beyond it ✘; the summary names what fails
    band = specification.verdict_band()
    edge = df.assign(**{"overshoot (%)": [5.0 * (1 + band / 2), 0.5]})
    assert (
        requirement_tables.requirements_table(requirement_tables.requirement_verdicts(edge))["study"].iloc[0]
        == "undecided"
    )
    bad = requirement_tables.requirement_verdicts(df.assign(**{"overshoot (%)": [6.0, 0.5]}))
    assert bad["study verdict"].iloc[0] == "✘"
    assert "does not meet" in requirement_tables.requirements_summary(
        bad
    ) and "overshoot" in requirement_tables.requirements_summary(bad)
    shown = requirement_tables.requirements_measured(v)
    assert shown["study measured"].iloc[0] == "1.0 %"


def test_verdict_band():
    from auvlib.base.verdicts import verdict

    assert verdict(38.0, 40.0, 0.01) == "✔" and verdict(42.0, 40.0, 0.01) == "✘"
    assert verdict(40.3, 40.0, 0.01) == "undecided" and verdict(float("inf"), 40.0, 0.01) == "✘"


def test_specification_table_sets_each_cap_beside_its_hard_over_bound():
    from auvlib.base.digits import shown
    from auvlib.book import requirements, specification_table
    from auvlib.vehicle.depth_run import hard_over_bound

    t = specification_table()
    caps = requirements()["settling_limits_s"]
    rows = t[t["Requirement"].str.startswith("settling 2 %")]
    assert len(rows) == len(caps)
    for (_, row), cap in zip(rows.iterrows(), caps, strict=True):
        bound = hard_over_bound(cap["speed_m_s"], cap["step_m"], fin_limit_deg=15.0)
        assert row["Limit"] == f"≤ {cap['limit_s']:g} s"
        assert f"bound of this run is {shown(bound, 'fast')} s" in row["Why"]
        assert f"the cap {shown(cap['limit_s'] / bound, 'fast')} times" in row["Why"]
    assert t["Why"].str.len().min() > 20  # every requirement has its reason


def test_the_summary_reads_either_verdict_column():
    import pandas as pd

    from auvlib.book import requirements_summary

    v = pd.DataFrame(
        {
            "requirement": ["overshoot", "settling no later than pid"],
            "run": ["1 m at 1 m/s"] * 2,
            "study verdict": ["✔", "✔"],
            "baseline verdict": ["✘", "—"],
        }
    )
    assert requirements_summary(v).startswith("The study design meets its specification")
    pid = requirements_summary(v, kind="PID", column="baseline verdict")
    assert pid == "The PID design does not meet its specification: overshoot on 1 m at 1 m/s (✘)."


def test_the_autopilot_tables_read_the_designs():
    from auvlib.base.digits import shown
    from auvlib.book import pid_gain_table, study_autopilot_table
    from auvlib.vehicle import pid_gains
    from auvlib.vehicle.hinf_autopilot import study_design

    t = study_autopilot_table(speeds=(1.0, 2.5))
    kq = t.loc[t["Quantity"].str.startswith("$k_q$")].iloc[0]
    assert [kq["U = 1 m/s"], kq["U = 2.5 m/s"]] == [shown(study_design(U).kq) for U in (1.0, 2.5)]
    assert (t["Quantity"] == "$W_1$").sum() == 2 and t.loc[t["Quantity"] == "$W_1$", "U = 1 m/s"].str.contains(
        "frac"
    ).all()
    p = pid_gain_table(speeds=(2.0,))
    assert p.loc[0, "U = 2 m/s"] == shown(pid_gains(2.0).kp)


def test_the_box_rows_check_the_worst_vertex_of_both_autopilots():
    import math

    import pandas as pd

    from auvlib.book import requirement_verdicts, requirements, requirements_summary

    spec = requirements()
    cap = next(x for x in spec["settling_limits_s"] if x["step_m"] == 10.0 and x["speed_m_s"] == 1.0)
    runs = pd.DataFrame(
        {
            "autopilot": ["study", "pid"],
            "speed U (m/s)": [1.0, 1.0],
            "step (m)": [10.0, 10.0],
            "overshoot (%)": [0.0, 0.0],
            "max |θ| (deg)": [20.0, 20.0],
            "settling 2 % (s)": [30.0, 30.0],
        }
    )

    def box(study_overshoot, pid_settling):
        return pd.DataFrame(
            {
                "autopilot": ["study", "pid", "study", "pid"],
                "speed U (m/s)": [1.0, 1.0, 4.0, 4.0],  # 4 m/s has no run of its own: not checked
                "step (m)": [10.0] * 4,
                "worst overshoot (%)": [study_overshoot, 0.0, 50.0, 50.0],
                "worst max |θ| (deg)": [20.0, 20.0, 40.0, 40.0],
                "worst settling 2 % (s)": [30.0, pid_settling, math.inf, math.inf],
            }
        )

    v = requirement_verdicts(runs, box=box(0.0, 30.0))
    rows = v[v["requirement"].str.endswith("over the box")]
    assert list(rows["requirement"]) == ["overshoot over the box", "max |θ| over the box", "settling 2 % over the box"]
    assert set(rows["run"]) == {"10 m at 1 m/s, nominal and 8 vertices"}
    assert list(rows["limit"]) == [spec["max_overshoot_pct"], spec["max_pitch_deg"], cap["limit_s"]]
    assert set(rows["study verdict"]) == set(rows["baseline verdict"]) == {"✔"}
    # one vertex beyond a limit fails that autopilot, and the summary names the box row
    bad = requirement_verdicts(runs, box=box(2 * spec["max_overshoot_pct"], math.inf))
    failed = bad.set_index("requirement")
    assert failed.loc["overshoot over the box", "study verdict"] == "✘"
    assert failed.loc["settling 2 % over the box", "baseline verdict"] == "✘"
    assert "overshoot over the box" in requirements_summary(bad)
    assert "settling 2 % over the box" in requirements_summary(bad, kind="PID", column="baseline verdict")


def test_the_better_design_table_reads_both_designs():
    from auvlib.base.digits import shown
    from auvlib.book import better_design_table, tf_math
    from auvlib.study import better_design, disturbance_design
    from auvlib.study.better import disturbance_settings

    designs = {"fin-aware": better_design(), "with disturbance channel": disturbance_design()}
    t = better_design_table(designs).set_index("Quantity")
    extra = disturbance_settings()
    for name, d in designs.items():
        col = t[name]
        assert col["$W_1$"] == tf_math(d.weights.W1) and col["$W_3$"] == tf_math(d.weights.W3)
        assert col["$\\gamma_\\mathrm{opt}$, $\\gamma$"] == f"{shown(d.gamma_opt)}, {shown(d.gamma)}"
        assert col["controller order"] == str(d.K.nstates)
        # the |S| bound is what W1 gives far above every corner frequency
        w1_far = abs(d.weights.W1(1e9j))
        assert col["$\\lvert S\\rvert$ bound at high frequency"] == shown(1.0 / w1_far, "fast")
    assert t.loc["fin-disturbance weight", "fin-aware"] == "—"
    assert t.loc["fin-disturbance weight", "with disturbance channel"] == shown(extra["input_disturbance"], "fast")
    assert shown(extra["prefilter_time_constant"], "fast") in t.loc["reference prefilter", "with disturbance channel"]
