"""The depth autopilots of auvlib.vehicle.autopilot on the nonlinear REMUS 100: designs, discretisation, runs."""

import math

import numpy as np
import pytest

from auvlib.base.errors import ParameterError
from auvlib.control.frequency import frequency_response
from auvlib.study import autopilot_study
from auvlib.vehicle import autopilot as ap
from auvlib.vehicle import cascade, controllers, discrete, pid_design, specification

# ----------------------------------------------------------------------------- designs


@pytest.mark.parametrize("U", [1.0, 2.5, 4.0])
def test_study_design_is_verified(U):
    d = ap.study_design(U)
    for v, des in ((d.inner_verification, d.inner), (d.outer_verification, d.outer)):
        assert v.closed_loop_stable and v.controller_stable
        assert v.hinf_norm <= des.gamma * (1 + 1e-3)
    assert d.cascade["stable"] and d.cascade["spectral_abscissa"] < -0.05
    assert d.linear_checks_passed
    lo, hi = specification.specified_speed_range()
    assert d.verified == (lo <= U <= hi)
    # scheduled: the rate damper and the weights follow U
    assert d.kq == pytest.approx(3.0 / U)


def test_study_robust_stability_over_the_box():
    t = autopilot_study.robust_stability_table(speeds=(1.0, 1.5, 2.0, 2.5, 3.0, 4.0))
    assert t["all 9 models stable"].all()
    assert t["syntheses verified"].all()
    assert (t["worst spectral abscissa over vertices (1/s)"] < -0.05).all()
    low = t[t["speed U (m/s)"] <= 2.5]
    # the fin-loop phase margin shrinks with speed (the Munk instability grows as U): > 20° up to 2.5 m/s
    assert (low["min fin-loop phase margin (deg)"] > 20.0).all()
    assert t["min fin-loop phase margin (deg)"].iloc[-1] > 10.0


def test_box_vertices_are_the_paper_box():
    v = autopilot_study.box_vertices()
    assert len(v) == 8
    f = np.array([[d["Mdelta"], d["Mqdot"], d["Mtheta"]] for d in v])
    assert sorted(set(np.round(f[:, 0], 6))) == [0.8, 1.2]
    assert sorted(set(np.round(f[:, 1], 6))) == [0.75, 1.25]
    assert sorted(set(np.round(f[:, 2], 6))) == [0.75, 1.25]


def test_pid_gains_place_the_inner_poles():
    g = ap.pid_gains(1.5)
    ev = pid_design.pid_inner_poles(1.5, g.kp, g.kd, g.ki)
    wn, z = 1.5, 0.8
    target = complex(-z * wn, wn * math.sqrt(1 - z * z))
    assert np.min(np.abs(ev - target)) < 0.01
    assert np.min(np.abs(ev + 0.15)) < 0.01
    assert np.max(ev.real) < 0
    # 1/U^2 schedule of the fin loop, 1/U of the depth loop
    g1 = ap.pid_gains(1.0)
    assert g1.kp == pytest.approx(g.kp * 2.25) and g1.kd == pytest.approx(g.kd * 2.25)
    assert g1.kz == pytest.approx(0.3) and ap.pid_gains(2.5).kz == pytest.approx(0.12)


# ----------------------------------------------------------------------------- discretisation


def test_tustin_and_zoh_against_the_continuous_controller():
    w = np.logspace(-3, 0, 40)
    d = ap.study_design(1.0)
    for K in (d.inner.K, d.outer.K):
        assert discrete.discretisation_error(K.A, K.B, K.C, K.D, 0.005, "tustin", w).max() < 1e-4
        assert discrete.discretisation_error(K.A, K.B, K.C, K.D, 0.005, "zoh", w).max() < 0.01
    Kp = ap.paper_controller()
    # the paper's controller: Tustin is exact to 1e-5 at low frequency, ZOH at 200 Hz is 50 % off,
    # because its -876 rad/s pole (|p| dt = 4.4) carries a large residue that cancels at low frequency
    assert discrete.discretisation_error(Kp.A, Kp.B, Kp.C, Kp.D, 0.005, "tustin", w).max() < 1e-5
    assert discrete.discretisation_error(Kp.A, Kp.B, Kp.C, Kp.D, 0.005, "zoh", w).max() > 0.3
    assert discrete.discretisation_error(Kp.A, Kp.B, Kp.C, Kp.D, 2e-4, "zoh", w).max() < 0.05
    assert discrete.required_sample_time(Kp.A) < 3e-4 < 0.005 < discrete.required_sample_time(d.inner.K.A)


def test_sample_time_table():
    t = autopilot_study.sample_time_table()
    paper = t.iloc[0]
    assert paper["fastest pole |p| (rad/s)"] == pytest.approx(875.8, rel=1e-3)
    assert paper["Tustin image of fastest pole"] < 0  # sign-alternating mode at 200 Hz
    assert (t["needed dt (s)"].iloc[1:] > 0.005).all()
    assert (t["tustin error ≤ 1 rad/s (%)"] < 0.01).all()


def test_default_methods():
    assert ap.make_autopilot("paper").method == "tustin"
    assert ap.make_autopilot("study").inner.method == "tustin"


def test_split_slow_modes_keeps_the_transfer_function():
    d = ap.study_design(1.0)
    K = d.outer.K
    A, B, C = (np.asarray(M, float) for M in (K.A, K.B, K.C))
    A2, B2, C2, k = discrete.split_slow_modes(A, B, C, 0.05)
    assert k == 1 and np.allclose(A2[:k, k:], 0) and np.allclose(A2[k:, :k], 0)
    w = np.logspace(-3, 1, 20)
    D = np.asarray(K.D, float)
    assert np.allclose(frequency_response(A2, B2, C2, D, w), frequency_response(A, B, C, D, w))


# ----------------------------------------------------------------------------- anti-windup


def test_conditional_integration_holds_an_integrator_in_saturation():
    # K = 1/s + 1 with the output clipped: the integrator must not grow while the clip is active
    c = controllers.DiscreteController([[0.0]], [[1.0]], [[1.0]], [[1.0]], 0.01, "tustin", "conditional", 0.3)
    for _ in range(1000):
        u = c.output(5.0)
        c.update(min(u, 1.0))
    assert c.x[0] < 0.06  # held; without anti-windup it would be 50
    raw = controllers.DiscreteController([[0.0]], [[1.0]], [[1.0]], [[1.0]], 0.01, "tustin", None)
    for _ in range(1000):
        raw.output(5.0)
        raw.update(1.0)
    assert raw.x[0] == pytest.approx(50.0, rel=1e-6)


def test_no_windup_on_the_nonlinear_vehicle(nominal_run):
    for U in (1.0, 2.5):
        res, m = nominal_run("study", U, 10.0)
        e = np.abs(res.reference - res.depth)
        at_limit = np.abs(res.fin) >= res.fin_limit * (1 - 1e-3)
        # the fin leaves its limit once the error is small, and stays off it
        assert not at_limit[e < 2.0].any()
        assert m["time_at_fin_limit_s"] < 2.0
        res, m = nominal_run("pid", U, 10.0)
        e = np.abs(res.reference - res.depth)
        assert not (np.abs(res.fin) >= res.fin_limit * (1 - 1e-3))[e < 2.0].any()


# ----------------------------------------------------------------------------- the nonlinear runs


def _settling_limit(U, step):
    spec = specification.autopilot_data()["requirements"]
    return next((x["limit_s"] for x in spec["settling_limits_s"] if (x["speed_m_s"], x["step_m"]) == (U, step)), None)


#: The design margin the study autopilot keeps to every absolute requirement (10 %).
DESIGN_MARGIN = 0.9


@pytest.mark.parametrize("U, step", [(1.0, 10.0), (2.5, 10.0), (1.0, 1.0), (2.5, 1.0)])
def test_study_meets_the_specification(nominal_run, U, step):
    # every limit of data/autopilot.json with 10 % margin, and earlier than the PID run of this session
    spec = specification.autopilot_data()["requirements"]
    band = specification.autopilot_data()["verdict_band"]["relative"]
    _, m = nominal_run("study", U, step)
    _, mp = nominal_run("pid", U, step)
    assert not m["diverged"]
    assert 100.0 * m["overshoot"] <= DESIGN_MARGIN * spec["max_overshoot_pct"]
    assert m["max_pitch_deg"] <= DESIGN_MARGIN * spec["max_pitch_deg"]
    limit = _settling_limit(U, step)
    if limit is not None:
        assert m["settling_time"] <= DESIGN_MARGIN * limit
    # no later than the PID, by more than the verdict band (so the verdict cannot flip)
    assert m["settling_time"] < (1.0 - band) * mp["settling_time"]
    assert m["settling_time"] >= m["settling_lower_bound"]
    assert abs(m["steady_state_error"]) < 1e-3


@pytest.mark.parametrize("U", [1.0, 2.5])
def test_pid_baseline(nominal_run, U):
    _, m = nominal_run("pid", U, 10.0)
    assert m["settling_lower_bound"] < m["settling_time"] < math.inf
    assert m["overshoot"] <= 0.05 and m["max_pitch_deg"] <= 30.0
    _, m1 = nominal_run("pid", U, 1.0)
    # the PI depth loop (type 2 with the kinematic integrator) overshoots a small step by 8-11 %
    assert 0.05 < m1["overshoot"] < 0.15
    assert m1["settling_time"] > 60.0


@pytest.mark.parametrize("U", [1.0, 2.5])
def test_paper_controller_fails_on_the_vehicle(nominal_run, U):
    for st in (1.0, 10.0):
        _, m = nominal_run("paper", U, st)
        # no integral action and a fin five times weaker than its design plant: it stops short
        assert m["settling_time"] == math.inf
        assert abs(m["depth_error_at_end"]) > 0.8 * st
    _, m = nominal_run("paper", U, 10.0)
    assert m["max_fin_deg"] == pytest.approx(15.0, abs=0.01)


@pytest.mark.parametrize("U", [1.5, 2.0, 3.0])
def test_study_no_later_than_pid_between_and_above(U):
    # inside the specified speed range: the limits with 10 % margin, and earlier than the PID by the band
    spec = specification.autopilot_data()["requirements"]
    band = specification.autopilot_data()["verdict_band"]["relative"]
    lo, hi = specification.specified_speed_range()
    assert lo <= U <= hi
    for st in (1.0, 10.0):
        _, m = ap.run_autopilot("study", speed=U, step=st)
        _, mp = ap.run_autopilot("pid", speed=U, step=st)
        assert m["settling_time"] < (1.0 - band) * mp["settling_time"]
        assert 100.0 * m["overshoot"] <= DESIGN_MARGIN * spec["max_overshoot_pct"]
        assert m["max_pitch_deg"] <= DESIGN_MARGIN * spec["max_pitch_deg"]


def test_study_at_4_m_s_is_outside_the_specified_range():
    # the limit of the design: at 4 m/s every linear check passes, but the 10 m dive overshoots and
    # pitches beyond 30°, so 4 m/s lies outside the stated range and the design is not called verified
    spec = specification.autopilot_data()["requirements"]
    _, m = ap.run_autopilot("study", speed=4.0, step=10.0)
    assert not m["diverged"]
    assert 100.0 * m["overshoot"] > spec["max_overshoot_pct"] or m["max_pitch_deg"] > spec["max_pitch_deg"]
    lo, hi = specification.specified_speed_range()
    assert not lo <= 4.0 <= hi
    d = ap.study_design(4.0)
    assert d.linear_checks_passed and not d.within_specified_speed_range and not d.verified
    info = ap.make_autopilot("study", speed=4.0).describe()
    assert info["verified"] is False and info["within_specified_speed_range"] is False
    assert ap.make_autopilot("study", speed=2.5).describe()["verified"] is True


def test_disturbance_rejection():
    spec = specification.autopilot_data()["requirements"]
    for U in (1.0, 2.5):
        res, m = ap.run_autopilot("study", speed=U, step=10.0, disturbance=1.0)
        # the 1 cm requirement with 10 % margin, in m
        assert abs(m["steady_state_error"]) <= DESIGN_MARGIN * spec["max_disturbance_error_cm"] / 100.0
        assert m["max_pitch_deg"] <= 30.0 and m["overshoot"] <= 0.05
    _, m = ap.run_autopilot("paper", speed=1.0, step=10.0, disturbance=1.0)
    assert abs(m["steady_state_error"]) > 1.0


def test_noise_fin_rms():
    t = autopilot_study.noise_table(kinds=("study",), speeds=(1.0,), sd=0.01, duration=60.0)
    row = t.iloc[0]
    assert 0.01 < row["fin RMS (deg)"] < 1.0
    assert row["depth RMS (cm)"] < 1.0 and not row["diverged"]


def test_vertex_runs_stay_within_the_specification():
    t = autopilot_study.robust_nonlinear_table(speeds=(1.0,), step=10.0)
    row = t.iloc[0]
    assert not row["any diverged"]
    assert row["worst max |θ| (deg)"] <= 30.0
    assert row["worst settling 2 % (s)"] < 110.0


def test_compare_autopilots_table():
    t = autopilot_study.compare_autopilots(kinds=("pid",), speeds=(2.5,), steps=(1.0,), duration=100.0)
    assert list(t.columns[:3]) == ["autopilot", "speed U (m/s)", "step (m)"]
    assert "hard-over bound (s)" in t.columns and t.index.tolist() == [0]


# ----------------------------------------------------------------------------- interface


def test_interface_and_bad_input(tmp_path):
    a = ap.make_autopilot("pid", speed=1.0)
    a.reset(depth=20.0, pitch=0.0)
    assert a.step(20.0, 20.0, 0.0, 0.0) == 0.0
    assert a.step(30.0, 20.0, 0.0, 0.0) > 0  # deeper: positive fin, nose down
    s = ap.make_autopilot("study", speed=1.0)
    s.reset(20.0, 0.0)
    assert s.step(20.0, 20.0, 0.0, 0.0) == 0.0
    with pytest.raises(ParameterError, match="autopilot"):
        ap.make_autopilot("bogus")
    with pytest.raises(ParameterError, match="dt"):
        ap.make_autopilot("pid", dt=0.0)
    bad = tmp_path / "k.json"
    bad.write_text('{"A": [[1, 2]], "B": [[1]], "C": [[1]], "D": [[0]]}')
    with pytest.raises(ParameterError, match="SISO"):
        ap.make_autopilot(str(bad))


def test_design_and_file_autopilots_run(tmp_path):
    import json

    from auvlib.cli import export_controller
    from auvlib.study.study import hinf_design_for, paper_parameters

    d = hinf_design_for(paper_parameters())
    f = tmp_path / "K.json"
    export_controller(d, f)
    assert json.loads(f.read_text())["method"] == "hinf"
    from_file = ap.make_autopilot(str(f))
    from_design = ap.make_autopilot(d)
    for a in (from_file, from_design):
        a.reset(20.0, 0.0)
    u = [(a.step(21.0, 20.0, 0.0, 0.0), a.step(21.0, 20.01, 0.0, 0.0)) for a in (from_file, from_design)]
    assert u[0] == pytest.approx(u[1])


def test_why_the_paper_controller_fails():
    K = ap.paper_controller()
    c1 = cascade.depth_error_loop_check(K, 1.0)
    # small-signal loop stable at 1 m/s, but it commands ~600 rad of fin per metre of step:
    # the 15° fin saturates from 0.4 mm of error on
    assert c1["stable"] and c1["peak_fin_per_m_rad"] > 300
    # at 2.5 m/s (fin lift ∝ U², Munk moment ∝ U²) the small-signal loop is unstable
    assert not cascade.depth_error_loop_check(K, 2.5)["stable"]
    # no integral action: a zero at -1e-4 rad/s makes K a differentiator below 1 rad/s
    import control as ct

    assert abs(ct.dcgain(K)) < 1e-3


def test_the_same_controllers_wind_up_without_anti_windup(nominal_run):
    from auvlib.vehicle.depth_run import simulate_depth_change, step_metrics
    from auvlib.vehicle.remus import Remus100

    a = ap.make_autopilot("study", speed=1.0, anti_windup=False)
    m = step_metrics(simulate_depth_change(a, vehicle=Remus100(speed=1.0), step=10.0))
    assert m["overshoot"] > 0.3 and m["max_pitch_deg"] > 30.0
    a = ap.make_autopilot("study", speed=1.0, anti_windup="observer")
    m = step_metrics(simulate_depth_change(a, vehicle=Remus100(speed=1.0), step=10.0))
    # the default (conditional integration): the same autopilot on the same vehicle and step
    _, m0 = nominal_run("study", 1.0, 10.0)
    # the observer form drives the integral states the wrong way: with the slow modes held in
    # saturation it no longer overshoots, but its tail settles far later than conditional integration
    assert m["settling_time"] > 1.3 * m0["settling_time"]
