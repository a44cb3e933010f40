"""Tests of auvlib.vehicle.remus: the nonlinear REMUS 100 depth-plane model, its linearisation and the bounds."""

import math

import numpy as np
import pytest

from auvlib.base.errors import ParameterError
from auvlib.base.params import table1_params
from auvlib.study.remus_paper import compare_with_paper_plant, mdelta_evidence
from auvlib.vehicle.depth_run import hard_over_bound, simulate_depth_change, step_metrics
from auvlib.vehicle.remus import Remus100, remus_data, remus_params
from auvlib.vehicle.remus_linear import linearise, steady_pitch


class Const:
    """Autopilot returning a fixed command (rad)."""

    def __init__(self, cmd=0.0):
        self.cmd = cmd

    def reset(self, depth, pitch):
        self.seen = (depth, pitch)

    def step(self, depth_ref, depth, pitch, pitch_rate):
        return self.cmd


class PD:
    """Cascaded depth → pitch → fin autopilot that stabilises the (open-loop unstable) vehicle."""

    def __init__(self, k_depth=0.08, k_pitch=2.0, k_rate=1.5):
        self.k_depth, self.k_pitch, self.k_rate = k_depth, k_pitch, k_rate

    def reset(self, depth, pitch):
        self.measured = []

    def step(self, depth_ref, depth, pitch, pitch_rate):
        self.measured.append((depth, pitch))
        theta_ref = max(-0.5, min(0.5, -self.k_depth * (depth_ref - depth)))
        return -(self.k_pitch * (theta_ref - pitch) - self.k_rate * pitch_rate)


@pytest.fixture(scope="module")
def pd_run():
    return simulate_depth_change(PD(), vehicle=Remus100(1.0), step=10.0, duration=150.0)


# --------------------------------------------------------------------------- data


def test_every_coefficient_has_symbol_value_unit_source():
    for name, c in remus_data()["coefficients"].items():
        assert set(c) >= {"symbol", "value", "unit", "source"}, name
        assert "Prestero" in c["source"], name
        assert math.isfinite(c["value"])


def test_coefficients_are_consistent_with_each_other_and_with_table1():
    p = remus_params()
    assert p.m == pytest.approx(p.W / p.g, rel=1e-3)
    assert p.Mtheta == pytest.approx(-p.zG * p.W)
    # Munk moment coefficient −(Z_ẇ − X_u̇) of the added masses (Prestero's M_uwa)
    assert -(p.Zwdot - p.Xudot) == pytest.approx(p.Muwa, rel=2e-3)
    t1 = table1_params()
    assert (t1.Iyy, t1.Mqdot) == (p.Iyy, p.Mqdot)
    assert t1.Mtheta == pytest.approx(p.Mtheta, rel=0.02)  # −5.77 vs −z_G W = −5.86


# --------------------------------------------------------------------------- trim and physics


def test_zero_fin_level_flight_is_a_trim():
    run = simulate_depth_change(Const(0.0), step=0.0, duration=50.0, dt=0.01)
    assert np.all(run.depth == 20.0) and np.all(run.pitch == 0.0) and np.all(run.heave_velocity == 0.0)
    assert not run.diverged and run.t[-1] == pytest.approx(50.0)


def test_net_buoyancy_lifts_the_vehicle_first():
    run = simulate_depth_change(Const(0.0), vehicle=Remus100(1.0, net_buoyancy="measured"), step=0.0, duration=5.0)
    p = remus_params()
    assert run.depth[int(1.0 / run.dt)] < 20.0
    # then the Munk moment (M_uw U w < 0 for w < 0) noses it down: the unstable hull, not the buoyancy
    assert run.pitch[-1] < math.radians(-10)
    # initial heave acceleration (B − W)/(m − Z_ẇ) upwards (q̇ ≈ 0 at first)
    a0 = (run.heave_velocity[20] - run.heave_velocity[0]) / (run.t[20] - run.t[0])
    assert a0 == pytest.approx(-(p.B_measured - p.W) / (p.m - p.Zwdot), rel=0.05)


def test_linearisation_matches_the_equations_of_motion():
    p, U = remus_params(), 1.3
    sys = linearise(U)
    Mm = np.array([[p.m - p.Zwdot, -p.Zqdot], [-p.Mwdot, p.Iyy - p.Mqdot]])
    F = np.array([[p.Zuw * U, (p.Zuq + p.m) * U, 0, 0], [p.Muw * U, p.Muq * U, 0, -p.zG * p.W]])
    np.testing.assert_allclose(sys.A[:2], np.linalg.solve(Mm, F), rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(sys.A[2:], [[1, 0, 0, -U], [0, 1, 0, 0]], atol=1e-9)
    Bf = np.linalg.solve(Mm, [p.Zuuds * U**2, p.Muuds * U**2])
    np.testing.assert_allclose(sys.B[:2, 0], Bf, rtol=1e-7)
    assert sys.output_labels == ["z", "theta", "q", "w"] and sys.state_labels == ["w", "q", "z", "theta"]
    # and against central differences of the nonlinear right-hand side (O(eps) at the w|w|, q|q| kinks)
    veh, eps = Remus100(U), 1e-7
    for j in range(4):
        xp, xm = [0.0] * 4, [0.0] * 4
        xp[j], xm[j] = eps, -eps
        col = (np.array(veh.derivatives(*xp, 0.0)) - np.array(veh.derivatives(*xm, 0.0))) / (2 * eps)
        np.testing.assert_allclose(col, sys.A[:, j], rtol=1e-4, atol=1e-4)


def test_fin_lift_grows_with_speed_squared():
    b1, b2 = linearise(1.0).B[:2, 0], linearise(2.0).B[:2, 0]
    np.testing.assert_allclose(b2 / b1, 4.0, rtol=1e-7)


def test_open_loop_is_unstable_with_prestero_coefficients():
    # the Munk moment (M_uw > 0) makes the heave–pitch mode unstable; the paper's eq. 7 model is stable
    for U in (1.0, 2.5):
        assert np.linalg.eigvals(linearise(U).A).real.max() > 0.1


def _small_step_mismatch(fin_deg, duration=5.0):
    from auvlib.vehicle.remus_linear import small_signal_check

    c = small_signal_check(fin_deg=fin_deg, speed=1.0, duration=duration)
    return c["depth_mismatch"], c["pitch_mismatch"]


def test_nonlinear_small_fin_step_matches_linearisation():
    """0.01° fin step at 1 m/s: depth and pitch within 2 % of their peak over 5 s (the docstring's tolerance)."""
    ez, et = _small_step_mismatch(0.01)
    assert ez <= 0.02 and et <= 0.02
    # the mismatch is the quadratic drag: it shrinks in proportion to the step, so the tangent is right
    ez5, et5 = _small_step_mismatch(0.05)
    assert 3.5 < ez5 / ez < 6.5 and 3.5 < et5 / et < 6.5


def test_servo_lag_rate_and_angle_limits_hold():
    veh = Remus100(1.0, fin_limit_deg=15.0, fin_rate_deg_s=20.0, servo_tau=0.1)
    # small step: lag only (1°/τ = 10°/s < 20°/s), 63.2 % after one τ
    run = simulate_depth_change(Const(math.radians(1.0)), vehicle=veh, step=0.0, duration=1.0)
    k = int(round(0.1 / run.dt))
    assert run.fin[k] == pytest.approx(math.radians(1.0) * (1 - math.exp(-1)), rel=1e-9)
    # big step: rate limited, then clipped at the limit; the command itself is not clipped
    run = simulate_depth_change(Const(1.0), vehicle=veh, step=0.0, duration=2.0)
    m = step_metrics(run)
    assert m["max_fin_rate_deg_s"] == pytest.approx(20.0, rel=1e-9)
    assert m["max_fin_deg"] == pytest.approx(15.0, rel=1e-5)  # the lag approaches the limit exponentially
    assert m["max_fin_deg"] <= 15.0
    assert run.fin_command.max() == 1.0
    assert run.fin[int(0.5 / run.dt)] == pytest.approx(math.radians(10.0), rel=1e-9)  # 20°/s for 0.5 s


def test_pd_autopilot_settles_no_faster_than_the_hard_over_bound(pd_run):
    m = step_metrics(pd_run)
    assert not m["diverged"]
    assert m["max_fin_deg"] <= 15.0 + 1e-9 and m["max_fin_rate_deg_s"] <= 20.0 + 1e-9
    assert math.isfinite(m["settling_time"])
    assert m["settling_time"] >= m["settling_lower_bound"] > 0
    assert abs(m["steady_state_error"]) < 0.02 and m["overshoot"] < 0.02


# --------------------------------------------------------------------------- hard-over bound


def _steady_dive_rate(U, fin_deg=15.0):
    """Dive rate of the steady state with the fin at +fin_deg, solved here from the equations (q = 0)."""
    from scipy.optimize import brentq

    p, d = remus_params(), math.radians(fin_deg)
    w = brentq(lambda w: p.Zuw * U * w + p.Zww * w * abs(w) + p.Zuuds * U * U * d, -5.0, 5.0, xtol=1e-14)
    th = math.asin((p.Muw * U * w + p.Mww * w * abs(w) + p.Muuds * U * U * d) / (p.zG * p.W))
    assert th == pytest.approx(steady_pitch(U, fin_limit_deg=fin_deg), rel=1e-9)
    return -U * math.sin(th) + w * math.cos(th)


def test_hard_over_bound_at_1ms_follows_from_the_steady_dive():
    bound = hard_over_bound(1.0, 10.0)
    v = _steady_dive_rate(1.0)
    assert 0.3 < v < 1.0
    # reach time ≈ distance / steady dive rate + the time to pitch down (a few s)
    assert 9.8 / v - 2.0 < bound < 9.8 / v + 10.0
    assert bound > 9.8 / 1.0  # kinematics: no dive faster than the forward speed
    assert hard_over_bound(1.0, -10.0) == pytest.approx(bound, abs=0.05)  # symmetric vehicle


def test_hard_over_bound_at_the_speed_where_the_remus_holds_9_degrees():
    """The issue's ≈ 80 s assumes ≈ 9° of pitch at 1 m/s; the REMUS holds that pitch near 0.5 m/s."""
    bound = hard_over_bound(0.5, 10.0, dt=0.02)
    th = abs(steady_pitch(0.5))
    assert 6.0 < math.degrees(th) < 11.0
    v = _steady_dive_rate(0.5)
    assert 9.8 / v - 5.0 < bound < 9.8 / v + 30.0
    assert bound > 110.0  # a 10 m change takes minutes at that pitch


def test_hard_over_bound_decreases_with_speed_and_grows_with_the_step():
    b = [hard_over_bound(U, 10.0, dt=0.01) for U in (1.0, 1.5, 2.5)]
    assert b[0] > b[1] > b[2] > 9.8 / 2.5
    assert hard_over_bound(1.0, 1.0) < b[0]


# --------------------------------------------------------------------------- comparison and erratum


def test_comparison_table_has_the_four_speeds():
    df = compare_with_paper_plant()
    assert list(df["U (m/s)"]) == [1.0, 1.5, 2.0, 2.5]
    assert list(df.index) == [0, 1, 2, 3]
    assert all("(" in c for c in df.columns)  # units in every header
    b = df["REMUS q̇/δs (1/s² per rad)"].to_numpy()
    np.testing.assert_allclose(b / b[0], np.array([1.0, 1.5, 2.0, 2.5]) ** 2, rtol=1e-6)
    assert (df["paper B = q̇/δs (1/s² per rad)"] == -4.16).all()
    th = df["REMUS θ_max, 15° fin (deg)"]
    assert 20 < th[0] < 45 and th[1:].isna().all()  # from 1.5 m/s a hard-over fin loops the vehicle
    assert df["REMUS poles of z/δs (1/s)"][0].count("0.211 ± 0.443j") == 1
    assert float(df["REMUS zeros of z/δs (1/s)"][0].split(", ")[-1]) > 0  # non-minimum phase (fin lift)
    assert df["paper zeros of z/δs (1/s)"][0] == "none"


def test_mdelta_evidence_is_computed_from_the_data():
    e = mdelta_evidence()
    p, t1 = remus_params(), table1_params(corrected=False)
    assert e["B_remus_1ms"] == pytest.approx(p.Muuds / (p.Iyy - p.Mqdot))
    assert e["Mdelta_eq7"] / e["Mdelta_table1"] == pytest.approx(10.0, rel=0.01)
    assert e["U_for_table1"] == pytest.approx(math.sqrt(t1.Mdelta / p.Muuds))
    assert p.Muuds * e["U_for_eq7"] ** 2 == pytest.approx(e["Mdelta_eq7"])
    assert e["Muuds_U4_at_U_eq7"] == pytest.approx(e["Mdelta_eq7"], rel=0.005)
    assert e["ratio_eq7_to_remus"] > 5  # the paper's fin is much stronger than the REMUS's at 1 m/s
    assert e["theta_max_table1_deg"] == pytest.approx(9.0, abs=0.1)  # the "about 9°"
    assert e["theta_max_remus_deg"] > 2 * e["theta_max_table1_deg"]
    assert 0.4 < e["U_remus_holds_table1_pitch"] < 0.7
    assert "Table 1" in e["verdict"]


# --------------------------------------------------------------------------- uncertainty factors


#: Slots of :meth:`Remus100._coefficients`: the fin moment M_uuδs U² and the fin heave force Z_uuδs U².
MD, ZD = 16, 9


@pytest.mark.parametrize("U", [1.0, 2.5])
def test_mdelta_factor_scales_the_fin_moment_the_model_uses(U):
    # the coefficient the equations of motion are integrated with, not a derived quantity
    # with room for a loose tolerance: a factor left out fails by 20 %, a factor applied to
    # the fin force as well fails on Z_uuδs
    base, veh = Remus100(U), Remus100(U, factors={"Mdelta": 1.2})
    assert veh.effective.Muuds == pytest.approx(1.2 * base.effective.Muuds, rel=1e-12)
    assert veh._c[MD] == pytest.approx(1.2 * base._c[MD], rel=1e-12)
    assert veh._c[ZD] == base._c[ZD]
    assert [c for k, c in enumerate(veh._c) if k != MD] == [c for k, c in enumerate(base._c) if k != MD]
    # and the linearisation takes it: B = M⁻¹ [Z_uuδs U², 1.2 M_uuδs U²]
    i11, i12, i21, i22 = base._c[:4]
    zd, md = base._c[ZD], 1.2 * base._c[MD]
    np.testing.assert_allclose(linearise(veh).B[:2, 0], [i11 * zd + i12 * md, i21 * zd + i22 * md], rtol=1e-12, atol=0)


def test_factors_scale_the_right_coefficients():
    base = linearise(1.0)
    p = remus_params()
    th = linearise(Remus100(1.0, factors={"Mtheta": 1.25})).A[1, 3] / base.A[1, 3]
    assert th == pytest.approx(1.25)
    v = Remus100(1.0, factors={"Mqdot": 0.75, "Mq": 2.0}).effective
    assert v.Mqdot == pytest.approx(0.75 * p.Mqdot) and v.Muq == pytest.approx(2 * p.Muq)


# --------------------------------------------------------------------------- validation, noise, divergence


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"speed": 0.0}, "speed"),
        ({"speed": -1.0}, "speed"),
        ({"speed": 25.0}, "speed"),
        ({"speed": float("nan")}, "speed"),
        ({"fin_limit_deg": 0.0}, "fin_limit_deg"),
        ({"fin_limit_deg": 95.0}, "fin_limit_deg"),
        ({"fin_rate_deg_s": -5.0}, "fin_rate_deg_s"),
        ({"servo_tau": -0.1}, "servo_tau"),
        ({"factors": {"Mfoo": 1.0}}, "factors"),
        ({"factors": {"Mdelta": 0.0}}, "factors"),
        ({"params": {"Muw": float("inf")}}, "params"),
    ],
)
def test_bad_vehicle_arguments_raise(kwargs, name):
    with pytest.raises(ParameterError, match=name):
        Remus100(**kwargs)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"step": float("nan")}, "step"),
        ({"duration": 0.0}, "duration"),
        ({"dt": -0.01}, "dt"),
        ({"noise_depth_sd": -0.1}, "noise_depth_sd"),
        ({"noise_pitch_sd": float("inf")}, "noise_pitch_sd"),
        ({"disturbance": float("nan")}, "disturbance"),
        ({"disturbance_time": -1.0}, "disturbance_time"),
        ({"seed": -3}, "seed"),
        ({"vehicle": "remus"}, "vehicle"),
    ],
)
def test_bad_run_arguments_raise(kwargs, name):
    with pytest.raises(ParameterError, match=name):
        simulate_depth_change(Const(), **kwargs)


def test_bad_autopilot_and_bound_arguments_raise():
    with pytest.raises(ParameterError, match="autopilot"):
        simulate_depth_change(object())
    with pytest.raises(ParameterError, match="step"):
        hard_over_bound(1.0, 0.0)
    with pytest.raises(ParameterError, match="speed"):
        hard_over_bound(0.0, 10.0)
    with pytest.raises(ValueError, match="fin_limit_deg"):
        compare_with_paper_plant(fin_limit_deg=-1.0)


def test_seeded_noise_is_deterministic_and_has_the_stated_size():
    kw = {"step": 0.0, "duration": 20.0, "noise_depth_sd": 0.05, "noise_pitch_sd": 0.01}
    a, b, c = PD(), PD(), PD()
    ra = simulate_depth_change(a, seed=7, **kw)
    rb = simulate_depth_change(b, seed=7, **kw)
    rc = simulate_depth_change(c, seed=8, **kw)
    assert np.array_equal(ra.depth, rb.depth) and np.array_equal(ra.fin_command, rb.fin_command)
    assert not np.array_equal(ra.depth, rc.depth)
    meas = np.array(a.measured)
    assert np.std(meas[:, 0] - ra.depth) == pytest.approx(0.05, rel=0.05)
    assert np.std(meas[:, 1] - ra.pitch) == pytest.approx(0.01, rel=0.05)


def test_pitch_disturbance_steps_in_at_its_time():
    run = simulate_depth_change(Const(0.0), step=0.0, duration=4.0, disturbance=2.0, disturbance_time=2.0)
    k = int(round(2.0 / run.dt))
    assert np.all(run.pitch[: k + 1] == 0.0) and run.pitch[-1] > 0  # nose-up moment, nose-up pitch


def test_divergence_ends_the_run_cleanly():
    run = simulate_depth_change(Const(1.0), vehicle=Remus100(2.5), step=10.0, duration=300.0)
    assert run.diverged and run.t[-1] < 30.0
    assert len(run.t) == len(run.depth) == len(run.fin)
    m = step_metrics(run)
    assert m["diverged"] and m["settling_time"] == math.inf

    class Bad(Const):
        def step(self, *a):
            return float("nan")

    run = simulate_depth_change(Bad(), duration=10.0)
    assert run.diverged and len(run.t) == 1


def test_small_signal_check_of_the_library_scales_with_the_step():
    from auvlib.vehicle.remus_linear import small_signal_check

    a, b = small_signal_check(0.01), small_signal_check(0.05)
    assert a["depth_mismatch"] <= 0.02 and a["pitch_mismatch"] <= 0.02
    assert 3.5 < b["pitch_mismatch"] / a["pitch_mismatch"] < 6.5
