"""The nonlinear Monte Carlo over the REMUS box: runner, requirement outcomes, CLI, Dask.

One small Monte Carlo (a few random samples and the 512 corners at one speed, the 1 m change) is
run once per test session and shared by the tests that read it.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from auvlib.base.errors import ParameterError
from auvlib.study import box_study, box_verdicts
from auvlib.vehicle import autopilot as ap
from auvlib.vehicle import depth_run, fleet, remus, remus_linear, specification
from auvlib.vehicle.coefficient_box import remus_box

SAMPLES = 6


@pytest.fixture(scope="module")
def runs():
    return box_study.run_box_montecarlo(samples=SAMPLES, kinds=("study", "pid"), speeds=[1.0], steps=[1.0])


@pytest.fixture(scope="module")
def outcomes(runs):
    return box_study.requirement_outcomes(runs)


def test_every_member_flown_once_per_case(runs):
    """Samples and corners for each autopilot, the step case and the disturbance case."""
    n = SAMPLES + len(remus_box().vertices())
    for kind in ("study", "pid"):
        for md in (0.0, 1.0):
            g = runs[(runs["kind"] == kind) & (runs["disturbance"] == md)]
            assert len(g) == n
            assert sorted(g[g["set"] == "sample"]["index"]) == list(range(SAMPLES))
    # the disturbance case is the 10 m change of data/remus_box.json
    assert set(runs[runs["disturbance"] == 1.0]["step"]) == {10.0}


def test_a_run_is_the_one_by_one_simulation(runs):
    """A random sample's metrics equal those of depth_run.simulate_depth_change on the same vehicle."""
    box = remus_box()
    s = box.samples(SAMPLES)[2]
    row = runs[(runs["kind"] == "study") & (runs["set"] == "sample") & (runs["index"] == 2) & (runs["step"] == 1.0)]
    v = box.vehicle(s, 1.0)
    a = ap.make_autopilot("study", speed=1.0)
    m = depth_run.step_metrics(depth_run.simulate_depth_change(a, v, step=1.0, duration=150.0))
    r = row.iloc[0]
    assert r["settling_lower_bound"] == pytest.approx(m["settling_lower_bound"], rel=1e-9)
    if not fleet.matches_numpy_products(a):
        # numpy's BLAS sums the controller products in another order than the kernel: the study
        # autopilot's anti-windup holds differ at rounding level (tests/test_fleet.py); the same
        # manoeuvre to within 2 % of the step is all that holds then
        assert abs(r["overshoot_frac"] - m["overshoot"]) < 0.02
        return
    assert r["overshoot_frac"] == pytest.approx(m["overshoot"], abs=1e-9)
    assert r["max_pitch_deg"] == pytest.approx(m["max_pitch_deg"], abs=1e-7)
    assert abs(r["settling_time"] - m["settling_time"]) <= 0.005 + 1e-9
    assert bool(r["reversed"]) == remus_linear.control_reversed(v)


def test_outcomes_follow_the_limits(outcomes):
    """Every verdict recomputed from its value, limit and the band; limits as the specification says."""
    spec = specification.autopilot_data()["requirements"]
    band = specification.autopilot_data()["verdict_band"]["relative"]
    cfg = box_study.montecarlo_config()
    for r in outcomes.to_dict("records"):
        limit = max(specification.settling_cap(r["step"], r["speed"]), cfg["bound_factor"] * r["settling_lower_bound"])
        assert r["settling limit (s)"] == pytest.approx(limit)
        ts = r["settling_time"]
        if math.isinf(limit):  # a sample that no fin held hard over brings to the new depth
            expect = "undecided" if math.isinf(ts) else "✔"
        elif math.isinf(ts) and limit >= cfg["durations_s"][f"{r['step']:g}"]:  # the limit lies beyond the run
            expect = "undecided"
        elif math.isinf(ts) or ts > limit * (1 + band):
            expect = "✘"
        else:
            expect = "✔" if ts < limit * (1 - band) else "undecided"
        assert r["settling"] == expect
        ov = 100 * r["overshoot_frac"]
        lim = spec["max_overshoot_pct"]
        expect = "✘" if ov > lim * (1 + band) else ("✔" if ov < lim * (1 - band) else "undecided")
        assert r["overshoot"] == expect
        w, wl = r["fin_limit_after_band_s"], spec["max_fin_limit_after_arrival_s"]
        expect = "✘" if w > wl * (1 + band) else ("✔" if w < wl * (1 - band) else "undecided")
        assert r["no windup"] == expect
        assert r["all met"] == all(r[q] in ("✔", "—") for q in box_study.REQUIREMENTS)


def test_pid_comparison_pairs_the_same_sample(outcomes):
    study = outcomes[outcomes["kind"] == "study"].set_index(["set", "index"])
    pid = outcomes[outcomes["kind"] == "pid"].set_index(["set", "index"])
    for key in list(study.index)[:50]:
        assert study.loc[key, "pid settling (s)"] == pid.loc[key, "settling_time"] or (
            math.isinf(study.loc[key, "pid settling (s)"]) and math.isinf(pid.loc[key, "settling_time"])
        )
    assert set(pid["settling no later than the PID"]) == {"—"}


def test_summary_fractions_are_the_counts(outcomes):
    s = box_study.box_summary(outcomes)
    for r in s.to_dict("records"):
        g = outcomes[(outcomes["kind"] == r["autopilot"]) & (outcomes["step"] == r["step (m)"])]
        g = g[(g["set"] == "sample") & ~g["reversed"]]
        assert r["overshoot met"] == pytest.approx((g["overshoot"] == "✔").mean())
        assert r["all met"] == pytest.approx(g["all met"].mean())


def test_specification_verdict_rules():
    """✔ needs 99 % of the samples even with every undecided run failed, and every corner; a failed corner is ✘."""
    import pandas as pd

    def table(samples, corners):
        rows = [{"kind": "study", "speed": 1.0, "step": 1.0, "set": "sample", "reversed": False, **r} for r in samples]
        rows += [{"kind": "study", "speed": 1.0, "step": 1.0, "set": "vertex", "reversed": False, **r} for r in corners]
        full = []
        for r in rows:
            full.append({q: r.get(q, "✔") for q in box_study.REQUIREMENTS} | r)
        return pd.DataFrame(full)

    ok = [{"overshoot": "✔"}] * 995
    assert box_verdicts.specification_verdicts(table(ok + [{"overshoot": "✘"}] * 5, []))["overshoot"][0] == "✔"
    assert box_verdicts.specification_verdicts(table(ok + [{"overshoot": "✘"}] * 15, []))["overshoot"][0] == "✘"
    und = box_verdicts.specification_verdicts(table(ok[:985] + [{"overshoot": "undecided"}] * 15, []))
    assert und["overshoot"][0] == "undecided"
    bad_corner = box_verdicts.specification_verdicts(table(ok, [{"overshoot": "✘"}]))
    assert bad_corner["overshoot"][0] == "✘"
    # a corner inside the band is not shown to meet the limit: the same verdict as a failing one
    edge_corner = box_verdicts.specification_verdicts(table(ok, [{"overshoot": "undecided"}]))
    assert edge_corner["overshoot"][0] == "✘"


def test_dask_cluster_gives_the_local_result():
    """Batches on a LocalCluster of processes (more than one batch) give the in-process rows."""
    import distributed

    kw = {"samples": 3, "kinds": ("pid",), "speeds": [2.5], "steps": [1.0]}
    assert len(box_study.tasks(**kw)) > 2
    local = box_study.run_box_montecarlo(**kw)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        remote = box_study.run_box_montecarlo(**kw, scheduler=c.scheduler_address)
    cols = ["overshoot_frac", "settling_time", "max_pitch_deg", "steady_state_error"]
    assert list(remote["index"]) == list(local["index"])
    assert np.array_equal(remote[cols].to_numpy(float), local[cols].to_numpy(float))


def _cli(*args, timeout=600):
    return subprocess.run(
        [sys.executable, "-m", "auvlib", "simulate", *args], capture_output=True, text=True, timeout=timeout
    )


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--samples", "0"], "error: samples: must be >= 1"),
        (["--samples", "x"], "error: samples: expected a whole number"),
        (["--samples", "2", "--plot", "a.png"], "error: plot: not with --samples"),
        (["--samples", "2", "--autopilot", "paper"], "error: autopilot: the Monte Carlo over the box flies"),
        (["--samples", "2", "--step", "0"], "error: step: must be nonzero"),
        (["--samples", "2", "--workers", "0"], "error: workers: must be >= 1"),
        (["--samples", "2", "--scheduler", "nonsense"], "error: scheduler: expected an address"),
        (["--samples", "2000000"], "error: samples: 2000000 samples would take about"),
        (["--workers", "2"], "error: workers: applies with --samples only"),
    ],
)
def test_cli_bad_input_is_one_line(args, message):
    r = _cli(*args, timeout=60)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(message) and r.stderr.count("\n") == 1, r.stderr


def test_cli_prints_fractions_and_worst_cases():
    r = _cli("--samples", "2", "--autopilot", "pid", "--speed", "2.5", "--step", "1", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["samples"] == 2 and out["kinds"] == ["pid"]
    (case,) = [c for c in out["cases"] if c["step_m"] == 1.0]
    assert set(case["fractions"]) == {*box_study.REQUIREMENTS, "all"}
    assert 0.0 <= case["fractions"]["all"] <= 1.0
    assert case["worst"]["max_pitch_deg"] > 0


def test_fleet_refuses_an_unsupported_autopilot():
    with pytest.raises(ParameterError, match="autopilot"):
        fleet.simulate_fleet(ap.make_autopilot("paper"), [remus.Remus100()], step=1.0, duration=1.0)
