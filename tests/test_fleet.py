"""Tests of auvlib.vehicle.fleet: batched REMUS 100 runs against the one-by-one simulation and its metrics."""

import math

import numpy as np
import pytest

pytest.importorskip("numba")

from auvlib.base.errors import ParameterError  # noqa: E402
from auvlib.vehicle.autopilot import make_autopilot
from auvlib.vehicle.controllers import PIDAutopilot
from auvlib.vehicle.depth_run import hard_over_bound, simulate_depth_change, step_metrics
from auvlib.vehicle.fleet import METRIC_KEYS, hard_over_bounds, matches_numpy_products, simulate_fleet  # noqa: E402
from auvlib.vehicle.remus import SETTLING_BAND, Remus100

#: Largest difference asserted between a batched run and its one-by-one run: depth (m), pitch and
#: fin angle (rad), and every metric but the settling time, in its own unit.  The kernel repeats the
#: one-by-one arithmetic operation for operation, so where ``matches_numpy_products`` holds (numpy's
#: BLAS sums the controller products in the kernel's order) the two are in fact equal.
ATOL = 1e-9

#: Where numpy's BLAS sums in another order, the study autopilot's anti-windup takes other holds
#: (its hold test reads the sign of a rounding-level update; see the notes of auvlib.vehicle.fleet) and the
#: runs differ: by 13 cm in depth on the 10 m change at 2.5 m/s under OpenBLAS's Prescott kernel.
#: Only agreement to 2 % of the step (the settling band) is then asserted: the same manoeuvre.
LOOSE_DEPTH_FRACTION = 0.02

DT = 0.005


def vehicles(speed):
    """Three vehicles that differ in speed, servo, fin and hydrodynamic coefficients."""
    return [
        Remus100(speed),
        Remus100(speed, servo_tau=0.2, fin_rate_deg_s=15.0, params={"Muuds": -6.15 * 0.7}),
        Remus100(
            speed * 1.1, fin_limit_deg=12.0, params={"Muw": 30.0}, factors={"Mqdot": 1.2, "Mtheta": 0.9, "Mq": 1.2}
        ),
    ]


def one_by_one(kind, speed, vehicle, **run):
    """simulate_depth_change + step_metrics with a fresh autopilot of the same design."""
    res = simulate_depth_change(make_autopilot(kind, speed, DT), vehicle=vehicle, dt=DT, **run)
    return res, step_metrics(res)


def settling_close(a, b, res):
    """Equal, or one dt apart where the depth at the last band crossing is within ATOL of the band's edge."""
    if a == b or res.step == 0:
        return a == b
    if math.isinf(a) or math.isinf(b) or abs(a - b) > DT * (1 + 1e-9):
        return False
    edge = SETTLING_BAND * abs(res.step)
    err = np.abs(res.reference - res.depth)
    near = [int(round(t / DT)) - 1 for t in (a, b)]
    return any(0 <= i < len(err) and abs(err[i] - edge) <= ATOL for i in near)


def assert_same(fleet, j, res, m, loose=False):
    """Run j of a FleetRun (recorded every sample) is the one-by-one run ``res`` with metrics ``m``."""
    n = len(res.t)
    assert fleet.samples[j] == n
    assert bool(fleet.diverged[j]) == res.diverged
    if loose:
        assert np.abs(fleet.depth[j, :n] - res.depth).max() < LOOSE_DEPTH_FRACTION * max(abs(res.step), 1.0)
        return
    np.testing.assert_allclose(fleet.depth[j, :n], res.depth, rtol=0, atol=ATOL)
    np.testing.assert_allclose(fleet.pitch[j, :n], res.pitch, rtol=0, atol=ATOL)
    np.testing.assert_allclose(fleet.fin[j, :n], res.fin, rtol=0, atol=ATOL)
    assert np.isnan(fleet.depth[j, n:]).all()  # a diverged run's record ends where the one-by-one run's does
    row = fleet.metrics()[j]
    assert set(METRIC_KEYS) <= set(m)
    for key in METRIC_KEYS:
        a, b = row[key], m[key]
        if key == "diverged" or b is None or (isinstance(b, float) and math.isinf(b)):
            assert a == b, key
        elif key == "settling_time":
            assert settling_close(a, b, res), (key, a, b)
        else:
            assert abs(a - b) <= ATOL, (key, a, b)


@pytest.mark.parametrize("kind", ["study", "pid"])
@pytest.mark.parametrize("speed", [1.0, 2.5])
@pytest.mark.parametrize(("step", "duration"), [(10.0, 300.0), (1.0, 120.0)])
def test_batched_runs_are_the_one_by_one_runs(nominal_run, kind, speed, step, duration):
    ap = make_autopilot(kind, speed, DT)
    vs = vehicles(speed)
    fleet = simulate_fleet(ap, vs, step=step, duration=duration, dt=DT, record_every=1)
    loose = kind == "study" and not matches_numpy_products(ap)
    np.testing.assert_array_equal(fleet.t, np.arange(fleet.depth.shape[1]) * DT)
    for j, v in enumerate(vs):
        if j == 0 and duration == 300.0:
            # Prestero's vehicle for 300 s: the one-by-one run is run_autopilot's, which
            # tests/test_autopilot.py reads as well (the same autopilot, vehicle, step and dt)
            res, m = nominal_run(kind, speed, step)
            assert res.vehicle == v and res.dt == DT
        else:
            res, m = one_by_one(kind, speed, v, step=step, duration=duration)
        assert not res.diverged
        assert_same(fleet, j, res, m, loose)


@pytest.mark.parametrize("kind", ["study", "pid"])
def test_diverging_run_stops_where_the_one_by_one_run_stops(kind):
    # Muw = 200 kg: the Munk moment overwhelms the fin; both autopilots lose the vehicle within seconds.
    # Its neighbours in the same chunk of lanes run on unaffected.
    vs = [Remus100(1.0), Remus100(1.0, params={"Muw": 200.0}), vehicles(1.0)[1]]
    ap = make_autopilot(kind, 1.0, DT)
    fleet = simulate_fleet(ap, vs, step=10.0, duration=40.0, dt=DT, record_every=1)
    assert fleet.diverged.tolist() == [False, True, False]
    assert fleet.samples[1] < fleet.samples[0] == 8001
    assert fleet.settling_time[1] == math.inf
    loose = kind == "study" and not matches_numpy_products(ap)
    for j, v in enumerate(vs):
        res, m = one_by_one(kind, 1.0, v, step=10.0, duration=40.0)
        assert_same(fleet, j, res, m, loose)


@pytest.mark.parametrize(
    ("kind", "step", "options"),
    [
        ("study", 1.0, {"anti_windup": "observer"}),
        ("study", 1.0, {"anti_windup": False}),
        ("study", 2.0, {"trajectory_tau": 0.0, "pitch_limit_deg": 20.0}),
        ("pid", -2.0, {"fin_rate_deg_s": math.inf}),
    ],
)
def test_other_autopilot_options(kind, step, options):
    """The observer anti-windup, no anti-windup, an unfiltered reference, no fin-rate limit."""
    ap = make_autopilot(kind, 1.0, DT, **options)
    v = vehicles(1.0)[1]
    fleet = simulate_fleet(ap, [v], step=step, duration=40.0, dt=DT, record_every=1)
    res = simulate_depth_change(make_autopilot(kind, 1.0, DT, **options), vehicle=v, step=step, duration=40.0)
    assert_same(fleet, 0, res, step_metrics(res), kind == "study" and not matches_numpy_products(ap))


@pytest.mark.parametrize("kind", ["study", "pid"])
def test_disturbance_from_a_start_time(kind):
    # 10.0025 s is no multiple of dt: the moment starts at the next step, as in simulate_depth_change
    vs = vehicles(1.0)[:2]
    run = {"step": 1.0, "duration": 40.0, "disturbance": 1.0, "disturbance_time": 10.0025}
    ap = make_autopilot(kind, 1.0, DT)
    fleet = simulate_fleet(ap, vs, dt=DT, record_every=1, **run)
    for j, v in enumerate(vs):
        res, m = one_by_one(kind, 1.0, v, **run)
        assert_same(fleet, j, res, m, kind == "study" and not matches_numpy_products(ap))


def test_regulation_run_has_no_step_metrics():
    v = Remus100(1.0)
    run = {"step": 0.0, "duration": 30.0, "disturbance": -2.0}
    fleet = simulate_fleet(make_autopilot("pid", 1.0, DT), [v], dt=DT, record_every=1, **run)
    res, m = one_by_one("pid", 1.0, v, **run)
    assert m["settling_time"] is None and fleet.metrics()[0]["settling_time"] is None
    assert np.isnan(fleet.settling_lower_bound).all()
    assert_same(fleet, 0, res, m)


def test_many_chunks_and_recording_every_k():
    """Eleven vehicles (two chunks of lanes, the second partly filled); a record every 7 samples."""
    rng = np.random.default_rng(3)
    vs = [Remus100(1.0, params={"Muuds": -6.15 * f}) for f in rng.uniform(0.5, 1.2, 11)]
    ap = make_autopilot("pid", 1.0, DT)
    full = simulate_fleet(ap, vs, step=1.0, duration=15.0, dt=DT, record_every=1)
    every7 = simulate_fleet(ap, vs, step=1.0, duration=15.0, dt=DT, record_every=7)
    bare = simulate_fleet(ap, vs, step=1.0, duration=15.0, dt=DT)
    assert bare.depth is None and bare.t is None
    assert full.metrics() == every7.metrics() == bare.metrics()
    np.testing.assert_array_equal(every7.depth, full.depth[:, ::7])
    np.testing.assert_array_equal(every7.fin, full.fin[:, ::7])
    np.testing.assert_array_equal(every7.t, full.t[::7])
    for j, v in enumerate(vs):
        res, m = one_by_one("pid", 1.0, v, step=1.0, duration=15.0)
        assert_same(full, j, res, m)


def test_autopilot_object_is_not_changed():
    ap = make_autopilot("study", 1.0, DT)
    simulate_depth_change(ap, vehicle=Remus100(1.0), step=10.0, duration=5.0)  # leaves state in the object
    before = (ap.outer.x, ap.inner.x, ap.trajectory.r, ap._u)
    simulate_fleet(ap, [Remus100(1.0)], step=10.0, duration=5.0, dt=DT)
    after = (ap.outer.x, ap.inner.x, ap.trajectory.r, ap._u)
    np.testing.assert_array_equal(before[0], after[0])
    np.testing.assert_array_equal(before[1], after[1])
    assert before[2:] == after[2:]


def test_hard_over_bounds_are_hard_over_bound():
    vs = [
        Remus100(1.0),
        Remus100(2.5),  # loops when held hard over: the ∓90° pitch hold
        Remus100(1.5, servo_tau=0.0, fin_rate_deg_s=math.inf),
        Remus100(1.0, fin_limit_deg=8.0, params={"Muuds": -4.0}, factors={"Mtheta": 1.3}),
    ]
    for step in (10.0, -3.0, 1.0):
        got = hard_over_bounds(vs, step)
        want = [hard_over_bound(v, step) for v in vs]
        np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(hard_over_bounds(vs[:2], 10.0, max_time=5.0), [math.inf, math.inf])
    np.testing.assert_array_equal(hard_over_bounds(vs, 10.0, dt=0.01), [hard_over_bound(v, 10.0, dt=0.01) for v in vs])


class _OwnStep(PIDAutopilot):
    def step(self, depth_ref, depth, pitch, pitch_rate):
        return 0.0


@pytest.fixture(scope="module")
def pid():
    return make_autopilot("pid", 1.0, DT)


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda ap: simulate_fleet(ap, []), "vehicles"),
        (lambda ap: simulate_fleet(ap, Remus100(1.0)), "vehicles"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0), "remus"]), r"vehicles\[1\]"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], step=math.nan), "step"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], duration=-1.0), "duration"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], dt=0.0), "dt"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], dt=0.01), "dt"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], initial_depth="deep"), "initial_depth"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], disturbance=math.inf), "disturbance"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], record_every=0), "record_every"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], record_every=True), "record_every"),
        (lambda ap: simulate_fleet(ap, [Remus100(1.0)], record_every=2.5), "record_every"),
        (lambda ap: simulate_fleet("study", [Remus100(1.0)]), "autopilot"),
        (lambda ap: simulate_fleet(object(), [Remus100(1.0)]), "autopilot"),
        (lambda ap: simulate_fleet(make_autopilot("paper", 1.0, DT), [Remus100(1.0)]), "autopilot"),
        (lambda ap: simulate_fleet(_OwnStep(ap.g, ap.dt, ap.fin_limit), [Remus100(1.0)]), "autopilot"),
        (lambda ap: hard_over_bounds([Remus100(1.0)], 0.0), "step"),
        (lambda ap: hard_over_bounds([Remus100(1.0)], 1.0, max_time=-1.0), "max_time"),
        (lambda ap: hard_over_bounds([], 1.0), "vehicles"),
    ],
)
def test_bad_input_raises_parameter_error_naming_the_argument(pid, call, name):
    with pytest.raises(ParameterError, match=rf"^{name}: ") as info:
        call(pid)
    assert "\n" not in str(info.value)


def test_instance_with_replaced_step_is_refused(pid):
    ap = make_autopilot("pid", 1.0, DT)
    ap.step = lambda depth_ref, depth, pitch, pitch_rate: 0.0
    with pytest.raises(ParameterError, match="^autopilot: "):
        simulate_fleet(ap, [Remus100(1.0)])


def test_product_check_is_a_plain_answer():
    # which way it goes depends on numpy's BLAS build; the batched runs are exact where it holds
    assert matches_numpy_products(make_autopilot("study", 1.0, DT)) in (True, False)
    assert isinstance(matches_numpy_products(make_autopilot("pid", 1.0, DT)), bool)


def test_fin_limit_after_band_counts_only_after_arrival():
    """The windup metric from a recorded run: samples at the fin limit after the first entry into the band."""
    import math as _m

    from auvlib.vehicle import autopilot as _ap
    from auvlib.vehicle import fleet as _fleet
    from auvlib.vehicle.remus import SETTLING_BAND, Remus100

    vehicles = [Remus100(1.0), Remus100(2.5, servo_tau=0.2, params={"Muuds": -3.0})]
    for kind in ("study", "pid"):
        a = _ap.make_autopilot(kind, speed=1.0)
        r = _fleet.simulate_fleet(a, vehicles, step=10.0, duration=120.0, record_every=1)
        for j, v in enumerate(vehicles):
            e = r.depth[j] - (20.0 + 10.0)
            inside = np.abs(e) <= SETTLING_BAND * 10.0
            first = int(np.argmax(inside)) if inside.any() else len(e)
            at = np.abs(r.fin[j]) >= v.fin_limit * (1 - 1e-3)
            assert r.fin_limit_after_band_s[j] == _m.fsum(at[first:]) * r.dt


def test_robust_zone_release_is_the_one_by_one_run():
    """The box design's measured-closing test of the integrator zone, batched as one by one, on samples
    trimmed nose down beyond the kinematic test's threshold under the moment (where it releases the hold)."""
    from auvlib.vehicle.coefficient_box import remus_box
    from auvlib.vehicle.remus_linear import depth_hold_trim

    box = remus_box()
    vs = []
    for s in box.samples(200):
        v = box.vehicle(s, 1.0)
        th, d = depth_hold_trim(v, 1.0)
        if math.degrees(th) < -3.5 and abs(math.degrees(d)) < 12.0:
            vs.append(v)
        if len(vs) == 2:
            break
    assert len(vs) == 2
    run = {"step": 10.0, "duration": 200.0, "disturbance": 1.0}
    ap = make_autopilot("robust", 1.0, DT)
    assert ap.zone_rate_samples is not None
    fleet = simulate_fleet(ap, vs, dt=DT, record_every=1, **run)
    for j, v in enumerate(vs):
        res, m = one_by_one("robust", 1.0, v, **run)
        assert_same(fleet, j, res, m, not matches_numpy_products(ap))
