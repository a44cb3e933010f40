"""The REMUS coefficient box, control reversal and the multi-model design over the box."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auvlib.base.errors import ParameterError
from auvlib.book import box_tables, box_texts
from auvlib.study import box_study
from auvlib.vehicle import autopilot as ap
from auvlib.vehicle import box_design, cascade, depth_run, remus, remus_linear, specification
from auvlib.vehicle.coefficient_box import remus_box

BOX = remus_box()


def test_box_ranges_are_the_issue_s():
    """Each parameter's range and nominal as ``data/remus_box.json`` states them, nominal inside."""
    for p in BOX.parameters:
        assert p.low < p.high and p.low <= p.nominal <= p.high and p.reason
    nominal = BOX.vehicle(BOX.nominal(), 1.0)
    assert nominal.params == remus.remus_params()  # the nominal sample is Prestero's vehicle
    assert nominal.servo_tau == remus.Remus100().servo_tau and nominal.speed == 1.0


def test_sample_sets_the_coefficients():
    s = dict(BOX.nominal(), fin=0.5, munk=0.0, zG=0.03, heave_damping=1.3, servo_tau=0.2, speed_factor=1.1)
    v = BOX.vehicle(s, 2.0)
    base = remus.remus_params()
    assert v.params.Muuds == pytest.approx(0.5 * base.Muuds) and v.params.Zuuds == pytest.approx(0.5 * base.Zuuds)
    assert v.params.Muw == pytest.approx(base.Muw - base.Muwa)
    assert v.params.zG == 0.03 and v.params.Zuw == pytest.approx(1.3 * base.Zuw)
    assert v.params.Zww == pytest.approx(1.3 * base.Zww)
    assert v.servo_tau == 0.2 and v.speed == pytest.approx(2.2)


def test_vertices_and_samples():
    corners = BOX.vertices()
    assert len(corners) == 2 ** len(BOX.parameters)
    assert len({tuple(c.values()) for c in corners}) == len(corners)
    a, b = BOX.samples(50, seed=3), BOX.samples(50, seed=3)
    assert a == b and a != BOX.samples(50, seed=4)
    x = BOX.as_array(BOX.samples(2000))
    lo = np.array([p.low for p in BOX.parameters])
    hi = np.array([p.high for p in BOX.parameters])
    assert np.all(x >= lo) and np.all(x <= hi)
    # uniform: every parameter's mean is the middle of its range to a few standard errors
    assert np.all(np.abs(x.mean(axis=0) - (lo + hi) / 2) < 4 * (hi - lo) / math.sqrt(12 * 2000))


@pytest.mark.parametrize(
    ("sample", "message"),
    [
        ("fin", "sample: expected a dict"),
        ({"fin": 1.0}, "sample: missing"),
        ({**BOX.nominal(), "Muw": 3.0}, "sample: unknown box parameter"),
        ({**BOX.nominal(), "fin": 2.0}, "sample['fin']: must be in [0.5, 1.2]"),
        ({**BOX.nominal(), "servo_tau": float("nan")}, "sample['servo_tau']: must be finite"),
    ],
)
def test_bad_samples(sample, message):
    with pytest.raises(ParameterError, match=message.replace("[", r"\[").replace("]", r"\]").replace("(", r"\(")):
        BOX.vehicle(sample, 1.0)


@pytest.mark.parametrize("seed", [-1, 1.5, True, "x"])
def test_bad_seed(seed):
    with pytest.raises(ParameterError, match="seed"):
        BOX.samples(3, seed=seed)


def test_depth_rate_per_fin_is_the_linearisation_s_steady_state():
    """ż/δs in closed form against the steady state of the analytic linearisation (pitch free, z dropped)."""
    for s in [BOX.nominal(), *BOX.vertices()[::37]]:
        for U in (1.0, 2.5):
            v = BOX.vehicle(s, U)
            lin = remus_linear.linearise(v)
            A, B = np.asarray(lin.A), np.asarray(lin.B)
            keep = [0, 1, 3]  # w, q, θ (z does not feed back)
            x = np.linalg.solve(A[np.ix_(keep, keep)], -B[keep, 0])
            assert remus_linear.depth_rate_per_fin(v) == pytest.approx(x[0] - v.speed * x[2], rel=1e-9)


def test_reversed_corners_exist_and_are_far_from_the_knife_edge():
    """Prestero's vehicle is not reversed, some corners at 1 m/s are, and every corner's hard-over
    descent (a large-signal run, where the cross-flow terms act) is no faster than the nominal's."""
    assert not remus_linear.control_reversed(1.0)
    reversed_ = [s for s in BOX.vertices() if remus_linear.control_reversed(BOX.vehicle(s, 1.0))]
    assert reversed_
    # far from the knife edge: no corner has |ż/δs| within 1 % of the nominal's of zero
    gains = [abs(remus_linear.depth_rate_per_fin(BOX.vehicle(s, 1.0))) for s in BOX.vertices()]
    assert min(gains) > 0.01 * remus_linear.depth_rate_per_fin(1.0)
    nominal = depth_run.hard_over_bound(1.0, 10.0)
    assert all(depth_run.hard_over_bound(BOX.vehicle(s, 1.0), 10.0) > nominal for s in reversed_[::16])


def test_multi_model_design_keeps_every_controllable_corner_stable():
    """The chosen rate damper keeps the linear cascade stable at every controllable corner, checked
    here independently of the choice (eigenvalues of the closed loop on each corner's linearisation)."""
    d = ap.study_design(1.0, box=True)
    assert d.box_robust and d.verified
    corners = box_design.box_vehicles(1.0, "controllable")
    ab = [cascade.cascade_check(1.0, d.inner.K, d.outer.K, d.kq, vehicle=v)["spectral_abscissa"] for v in corners]
    assert max(ab) < -d.box_margin
    rate = None if d.pitch_ref_rate is None else math.degrees(d.pitch_ref_rate)
    chosen = [t for t in d.rate_gain_tried if t["kq"] == d.kq and t["pitch_ref_rate_deg_s"] == rate]
    assert len(chosen) == 1
    chosen = chosen[0]
    stable = [t for t in d.rate_gain_tried if t["worst_abscissa"] < -d.box_margin]
    # the rule of _box_design, recomputed from what it tried: the smallest peak among the scores
    # within the tie of the best
    tie = specification.autopilot_data()["study"]["box_design"]["score_tie"]
    best = min(t["score"] for t in stable)
    near = [t for t in stable if t["score"] <= best * (1 + tie) + tie]
    assert chosen in near
    assert chosen["worst_peak"] == min(t["worst_peak"] for t in near)
    # the nominal-only gain of the earlier design (c = 3) leaves corners unstable: the box changed the design
    assert any(t["rate_gain_kq0"] == 3.0 and t["worst_abscissa"] > 0 for t in d.rate_gain_tried)


def test_nominal_study_design_is_not_box_robust():
    """The study autopilot tuned on Prestero's vehicle leaves controllable corners unstable at 1 m/s."""
    d = ap.study_design(1.0)
    assert not d.box_designed and d.verified
    ab = box_design.box_stability(1.0, d.inner.K, d.outer.K, d.kq)
    assert ab.max() > 0.01


def test_reversed_corner_is_unstable_with_the_study_loop():
    """The proof's consequence, checked on one reversed corner: the cascade has a real unstable pole."""
    d = ap.study_design(1.0, box=True)
    rev = [v for v in box_design.box_vehicles(1.0) if remus_linear.control_reversed(v)][0]
    A = cascade.cascade_closed_loop(1.0, d.inner.K, d.outer.K, d.kq, vehicle=rev)[0]
    ev = np.linalg.eigvals(A)
    real_unstable = ev[(ev.real > 1e-6) & (np.abs(ev.imag) < 1e-9)]
    assert real_unstable.size >= 1


def test_depth_hold_trim_is_a_steady_state_of_the_model():
    """The trim zeroes every derivative of the nonlinear model, with the fin and pitch it returns."""
    box = remus_box()
    for s in box.samples(20)[:20:4] + box.vertices()[::128]:
        for U in (1.0, 2.5):
            v = box.vehicle(s, U)
            th, d = remus_linear.depth_hold_trim(v, 1.0)
            if math.isnan(th):
                continue
            w = v.speed * math.tan(th)  # the sample flies at its own speed (speed_factor)
            assert np.max(np.abs(v.derivatives(w, 0.0, 0.0, th, d, 1.0))) < 1e-10


def test_depth_hold_trim_is_where_an_integrating_autopilot_ends():
    """The PID's pure integrators hold a trimmable vehicle at depth at the trim's fin and pitch;
    a vehicle whose trim needs more fin than the limit is not held (its depth error grows)."""
    box = remus_box()
    nominal = box.vehicle(box.nominal(), 1.0)
    th, d = remus_linear.depth_hold_trim(nominal, 1.0)
    assert abs(math.degrees(d)) < 15.0
    run = depth_run.simulate_depth_change(
        ap.make_autopilot("pid", speed=1.0), nominal, step=0.0, duration=600.0, disturbance=1.0
    )
    assert run.fin[-1] == pytest.approx(d, abs=math.radians(0.05))
    assert run.pitch[-1] == pytest.approx(th, abs=math.radians(0.05))
    assert abs(run.depth[-1] - run.reference[-1]) < 1e-3
    weak = box.vehicle({**box.nominal(), "fin": 0.5, "munk": 0.0}, 1.0)
    th_w, d_w = remus_linear.depth_hold_trim(weak, 1.0)
    assert abs(math.degrees(d_w)) > 1.5 * 15.0  # far beyond the limit: no knife edge
    run = depth_run.simulate_depth_change(
        ap.make_autopilot("pid", speed=1.0), weak, step=0.0, duration=600.0, disturbance=1.0
    )
    assert abs(run.depth[-1] - run.reference[-1]) > 0.5


def test_no_trim_samples_are_counted_apart_from_the_steady_error_share():
    """In the disturbed case, a sample with no trim within the fin limit has no steady-error verdict,
    is counted in the summary, and does miss the 1 cm by far in its own run (the bound is right)."""
    runs = box_study.run_box_montecarlo(samples=40, kinds=("study",), speeds=[1.0], steps=[10.0], vertices=False)
    out = box_study.requirement_outcomes(runs)
    band = specification.autopilot_data()["verdict_band"]["relative"]
    dist = runs[runs["disturbance"] != 0].set_index("index")
    expect = (dist["hold_fin_deg"].abs() > 15.0 * (1 + band)) | dist["hold_fin_deg"].isna()
    expect |= dist["hold_pitch_deg"].abs() > 30.0 * (1 + band)
    got = out.set_index("index")["no trim under M_d"]
    assert (got == expect.reindex(got.index)).all()
    assert 0 < int(got.sum()) < len(got)  # both kinds among the 40 at 1 m/s
    assert set(out[out["no trim under M_d"]]["steady error under M_d"]) == {"—"}
    assert (out[out["no trim under M_d"]]["steady error (cm)"] > 1.0).all()
    s = box_study.box_summary(out)
    controllable = ~out.set_index("index")["reversed"]
    n_no_trim = int((got & controllable).sum())
    assert int(s["no trim samples"].iloc[0]) == n_no_trim
    table = box_tables.montecarlo_table(s, part=1)
    assert table["no trim under M_d"].iloc[0] == str(n_no_trim)


def test_robust_autopilot_holds_the_depth_wherever_a_trim_exists():
    """Under the 1 N m moment, every sample whose trim needs at most 90 % of the fin limit ends within
    the 1 cm of the specification (the depth loop's DC gain and the measured-closing zone)."""
    from auvlib.vehicle import fleet

    box = remus_box()
    spec = specification.autopilot_data()["requirements"]
    band = specification.autopilot_data()["verdict_band"]["relative"]
    vehicles = []
    for s in box.samples(80):
        v = box.vehicle(s, 1.0)
        th, d = remus_linear.depth_hold_trim(v, 1.0)
        if not remus_linear.control_reversed(v) and abs(math.degrees(d)) < 0.9 * 15.0:
            vehicles.append(v)
    assert len(vehicles) > 30
    a = ap.make_autopilot("robust", speed=1.0)
    run = fleet.simulate_fleet(a, vehicles, step=10.0, duration=600.0, disturbance=1.0)
    err_cm = 100.0 * np.abs(run.steady_state_error)
    assert np.all(err_cm < spec["max_disturbance_error_cm"] * (1 - band)), np.sort(err_cm)[-5:]


def test_robust_depth_loop_dc_gain_holds_the_largest_trim_within_a_centimetre():
    """K(0) of the box design's depth loop is at least (30° in rad) / 1 cm at every scheduled speed."""
    import control as ct

    need = math.radians(specification.autopilot_data()["requirements"]["max_pitch_deg"]) / 0.01
    for U in (1.0, 1.5, 2.0, 2.5):
        d = ap.study_design(U, box=True)
        assert abs(float(ct.dcgain(d.outer.K))) > need
        assert d.outer_verification.norm_within_gamma


def test_design_set_is_nominal_corners_and_its_own_samples():
    """The box design's nonlinear design set: Prestero's vehicle first, then the 32 corners of the five
    parameters (the others nominal) and the design set's own random samples, less the reversed ones;
    none of its samples is a sample of the Monte Carlo (another seed)."""
    import itertools

    box = remus_box()
    ds = specification.autopilot_data()["study"]["box_design"]["design_set"]
    names = ds["parameters"]
    for U in (1.0, 2.5):
        vs = box_design.box_design_vehicles(U)
        assert vs[0].key == box.vehicle(box.nominal(), U).key
        assert not any(remus_linear.control_reversed(v) for v in vs)
        corners = [
            {**box.nominal(), **dict(zip(names, c, strict=True))}
            for c in itertools.product(*[(box.parameter(n).low, box.parameter(n).high) for n in names])
        ]
        own = box.samples(ds["random_samples"], ds["seed"])
        expect = [box.vehicle(s, U) for s in [box.nominal(), *corners, *own]]
        assert [v.key for v in vs] == [v.key for v in expect if not remus_linear.control_reversed(v)]
    mc = {tuple(sorted(s.items())) for s in box.samples(1000)}
    assert not any(tuple(sorted(s.items())) in mc for s in box.samples(ds["random_samples"], ds["seed"]))


def test_design_set_score_is_zero_only_when_every_run_meets_the_specification():
    """The score of a design is the sum of bounded excesses: the box design's own score on the nominal
    vehicle alone is zero exactly when its two nominal runs meet every requirement."""
    d = ap.study_design(1.5, box=True)
    ds = specification.autopilot_data()["study"]["box_design"]["design_set"]
    v = [remus_box().vehicle(remus_box().nominal(), 1.5)]
    from auvlib.vehicle.fleet import hard_over_bounds

    bounds = {float(s): hard_over_bounds(v, float(s), float(ds["dt_s"])) for s in ds["steps_m"]}
    score = box_design._design_set_score(d, v, bounds)
    spec = specification.autopilot_data()["requirements"]
    a = ap.make_autopilot("robust", speed=1.5)
    met = True
    for step, duration in zip(ds["steps_m"], ds["durations_s"], strict=True):
        m = depth_run.step_metrics(depth_run.simulate_depth_change(a, v[0], step=step, duration=duration))
        met &= 100 * m["overshoot"] <= spec["max_overshoot_pct"] and m["max_pitch_deg"] <= spec["max_pitch_deg"]
        met &= m["settling_time"] <= max(
            specification.settling_cap(step, 1.5), ds["bound_factor"] * bounds[float(step)][0]
        )
    assert (score == 0.0) == met


def test_steady_error_and_comparison_texts_count_what_the_outcomes_say():
    """The chapter's sentences: the misses among the trimmable samples, and the cases where one
    autopilot meets every requirement in a larger share than the other (a synthetic summary)."""
    import pandas as pd

    runs = box_study.run_box_montecarlo(samples=24, kinds=("study",), speeds=[1.0], steps=[10.0], vertices=False)
    out = box_study.requirement_outcomes(runs)
    g = out[~out["reversed"] & ~out["no trim under M_d"]]
    miss = int((g["steady error under M_d"] != "✔").sum())
    text = box_texts.steady_error_text(out, "study")
    assert f"at 1 m/s {miss} of {len(g)}," in text
    rows = [
        {"autopilot": k, "speed U (m/s)": 1.0, "step (m)": st, "samples": 100, "all met": v}
        for k, st, v in (("robust", 10.0, 0.5), ("study", 10.0, 0.4), ("robust", 1.0, 0.2), ("study", 1.0, 0.3))
    ]
    rows += [
        {"autopilot": k, "speed U (m/s)": 2.0, "step (m)": 1.0, "samples": 100, "all met": v}
        for k, v in (("robust", 0.501), ("study", 0.5))  # less than one sample apart: equal
    ]
    c = box_texts.comparison_text(pd.DataFrame(rows))
    assert "in 1 of 2 cases that differ (10 m at 1 m/s)" in c
    assert "smaller share in 1 m at 1 m/s." in c
