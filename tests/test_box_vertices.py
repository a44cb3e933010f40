"""The specification on the nonlinear REMUS 100 at the corners of the coefficient box.

Each verdict is the tri-state one of the study (✔ only when the value clears its limit by the
1 % band), so that a property asserted here holds on every machine, not at a knife edge.  The
chapter Robust performance on the vehicle shows the whole Monte Carlo; these tests pin the cases
it reports as met, and one it reports as failed, at the box's corners.
"""

from __future__ import annotations

import numpy as np
import pytest

from auvlib.study import box_study
from auvlib.vehicle import autopilot as ap
from auvlib.vehicle import box_design, depth_run, specification
from auvlib.vehicle.coefficient_box import remus_box


@pytest.fixture(scope="module")
def corners_1m_at_1p5():
    runs = box_study.run_box_montecarlo(samples=1, kinds=("robust", "pid"), speeds=[1.5], steps=[1.0], cases="steps")
    o = box_study.requirement_outcomes(runs)
    return o[(o["set"] == "vertex") & ~o["reversed"]]


@pytest.mark.parametrize("requirement", ["no windup", "max |θ|", "settling no later than the PID"])
def test_robust_autopilot_meets_at_every_controllable_corner(corners_1m_at_1p5, requirement):
    """1 m at 1.5 m/s: every controllable corner meets the requirement with the band to spare."""
    g = corners_1m_at_1p5[corners_1m_at_1p5["kind"] == "robust"]
    assert len(g) == len(box_design.box_vehicles(1.5, "controllable"))
    assert (g[requirement] == "✔").all(), g[g[requirement] != "✔"][["index", requirement]].head()


def test_pid_overshoots_a_small_step_at_every_corner(corners_1m_at_1p5):
    """The PID's 1 m change overshoots by more than 5 % at every controllable corner (its known defect)."""
    g = corners_1m_at_1p5[corners_1m_at_1p5["kind"] == "pid"]
    assert (g["overshoot"] == "✘").all()
    assert (100 * g["overshoot_frac"]).min() > 5.0 * 1.01


def test_study_autopilot_loses_a_linearly_unstable_corner_that_the_robust_one_keeps():
    """At 1 m/s the study autopilot (tuned on Prestero's vehicle) leaves controllable corners linearly
    unstable; on the worst of them the nonlinear 10 m change does not settle within its limit, while the
    robust autopilot, designed over the corners, settles there within it."""
    box = remus_box()
    d = ap.study_design(1.0)
    corners = box_design.box_vehicles(1.0, "controllable")
    ab = box_design.box_stability(1.0, d.inner.K, d.outer.K, d.kq)
    worst = corners[int(np.argmax(ab))]
    assert ab.max() > 0.01  # unstable with margin
    spec_cap = specification.settling_cap(10.0, 1.0)
    limit = max(spec_cap, 1.5 * depth_run.hard_over_bound(worst, 10.0))
    results = {}
    for kind in ("study", "robust"):
        a = ap.make_autopilot(kind, speed=1.0)
        results[kind] = depth_run.step_metrics(depth_run.simulate_depth_change(a, worst, step=10.0, duration=300.0))
    assert results["study"]["settling_time"] > 1.01 * limit
    assert results["robust"]["settling_time"] < 0.99 * limit
    assert box.check_sample(box.nominal())  # the box itself unchanged by the runs
