"""Tests of auvlib.control.step: one set of step-metric definitions for one response, a batch and a REMUS run.

The reference values are the definitions written out sample by sample (plain Python loops), so
they share no code with the vectorised implementation; every comparison is exact, since both do the
same floating-point operations on each sample.
"""

import math

import numpy as np
import pytest

from auvlib.base.errors import ParameterError
from auvlib.control import analysis, step
from auvlib.uncertain.batched_step import _step_metrics
from auvlib.vehicle.depth_run import simulate_depth_change
from auvlib.vehicle.depth_run import step_metrics as run_metrics
from auvlib.vehicle.remus import SETTLING_BAND, Remus100

T = np.linspace(0.0, 10.0, 201)


def responses():
    """Step responses from 0 towards 1, a few of them with non-finite samples (overflowed samples)."""
    rng = np.random.default_rng(7)
    rows = []
    for _ in range(12):
        zeta, wn, gain = rng.uniform(0.05, 1.2), rng.uniform(0.3, 3.0), rng.uniform(0.9, 1.1)
        wd = wn * math.sqrt(abs(1 - zeta**2)) + 1e-9
        rows.append(gain * (1 - np.exp(-zeta * wn * T) * np.cos(wd * T)))
    rows.append(np.ones_like(T))  # never outside the band
    rows.append(np.zeros_like(T))  # never inside, never reaches 10 %
    nan_mid, inf_end, nan_end = rows[0].copy(), rows[1].copy(), rows[2].copy()
    nan_mid[50:60] = np.nan
    inf_end[-1] = np.inf
    nan_end[-1] = np.nan
    return np.array(rows + [nan_mid, inf_end, nan_end])


def by_the_definitions(t, y, r, s, d, band, nonfinite):
    """Overshoot (fraction of s), settling time, rise time of one response, sample by sample."""
    finite = all(math.isfinite(v) for v in y)
    excess = [d * (v - r) for v in y]
    over = (math.nan if any(v != v for v in excess) else max(excess)) / s
    if over != over:
        over = 0.0 if nonfinite == "compare" else math.nan  # a NaN peak: no overshoot, or NaN
    else:
        over = max(0.0, over)
    outside = [k for k, v in enumerate(y) if abs(v - r) > band * s]
    if not outside:
        ts = 0.0
    elif outside[-1] == len(y) - 1:
        ts = math.inf
    else:
        ts = t[outside[-1] + 1]
    if nonfinite == "nan" and not finite:
        ts = math.nan
    i_lo = next((k for k, v in enumerate(y) if v >= 0.1 * r), None)
    i_hi = next((k for k, v in enumerate(y) if v >= 0.9 * r), None)
    tr = t[i_hi] - t[i_lo] if i_lo is not None and i_hi is not None else math.nan
    return over, ts, tr


def same(a, b):
    return (a == b) or (a != a and b != b)


@pytest.mark.parametrize("nonfinite", step.NONFINITE)
def test_batch_and_one_response_follow_the_definitions(nonfinite):
    Y = responses()
    m = step.step_response_metrics(T, Y, 1.0, nonfinite=nonfinite)
    for i, y in enumerate(Y):
        over, ts, tr = by_the_definitions(T, y.tolist(), 1.0, 1.0, 1.0, step.SETTLING_BAND, nonfinite)
        one = step.step_response_metrics(T, y, 1.0, nonfinite=nonfinite)
        for key, ref in (("overshoot", over * 100.0), ("settling_time", ts)):
            assert same(float(m[key][i]), ref), (i, key)
            assert same(float(one[key]), ref), (i, key)
        assert same(float(m["rise_time"][i]), tr) and same(float(one["rise_time"]), tr)
        assert same(float(m["final_value"][i]), y[-1])


def test_the_three_call_sites_agree():
    """analysis.step_metrics one by one, the Monte Carlo rows and the REMUS-style relative form."""
    Y = responses()
    u = np.sin(3 * T)[None] * np.linspace(1, 2, len(Y))[:, None]
    mc = _step_metrics(T, np.stack([Y, 0.5 * Y, u], axis=1))
    for i, y in enumerate(Y):
        one = analysis.step_metrics(T, y, u[i])
        final = analysis.step_metrics(T, y, reference=y[-1])
        assert one.peak_control == mc["peak_u"][i] == np.max(np.abs(u[i]))
        assert same(mc["peak_theta"][i], np.max(np.abs(0.5 * y)))
        assert same(mc["rise_time"][i], one.rise_time) and same(mc["final_value"][i], one.final_value)
        if np.all(np.isfinite(y)):
            # the Monte Carlo and the one-response definitions differ only for non-finite samples
            assert (mc["overshoot"][i], mc["settling_time"][i]) == (one.overshoot, one.settling_time)
            assert mc["settling_time_final"][i] == final.settling_time
        else:
            assert np.isnan(mc["settling_time"][i]) and np.isnan(mc["settling_time_final"][i])
            if np.isnan(y).any():
                assert np.isnan(mc["overshoot"][i]) and one.overshoot == 0.0
    # a step from 20 m to 30 m is the unit step scaled by 10 and moved by 20, in fractions of the step
    y = 20.0 + 10.0 * Y[3]
    rel = step.overshoot(y, 30.0, 10.0, 1.0, nonfinite="compare")
    assert rel == pytest.approx(analysis.step_metrics(T, Y[3]).overshoot / 100.0, rel=1e-12)
    assert float(step.settling_time(T, y, 30.0, SETTLING_BAND * 10.0)) == analysis.step_metrics(T, Y[3]).settling_time


def run_by_the_definitions(res):
    z, r, t = res.depth.tolist(), res.reference.tolist(), res.t.tolist()
    s, d = abs(res.step), math.copysign(1.0, res.step)
    over = max(0.0, max(d * (zk - rk) for zk, rk in zip(z, r, strict=True)) / s)
    outside = [k for k in range(len(z)) if abs(r[k] - z[k]) > SETTLING_BAND * s]
    if res.diverged or (outside and outside[-1] == len(z) - 1):
        ts = math.inf
    else:
        ts = t[outside[-1] + 1] if outside else 0.0
    tail = len(z) - max(1, len(z) // 10)
    return over, ts, float(np.mean(np.subtract(r[tail:], z[tail:]))), max(abs(p) for p in res.pitch.tolist())


class PD:
    """Depth → pitch → fin cascade that stabilises the vehicle (as in tests/test_remus.py)."""

    def __init__(self, k_depth=0.08):
        self.k_depth = k_depth

    def reset(self, depth, pitch):
        pass

    def step(self, depth_ref, depth, pitch, pitch_rate):
        theta_ref = max(-0.5, min(0.5, -self.k_depth * (depth_ref - depth)))
        return -(2.0 * (theta_ref - pitch) - 1.5 * pitch_rate)


class Hold:
    def __init__(self, cmd):
        self.cmd = cmd

    def reset(self, depth, pitch):
        pass

    def step(self, *measured):
        return self.cmd


@pytest.mark.parametrize(
    "autopilot, speed, change, duration",
    [
        (PD(), 1.0, 10.0, 120.0),  # settles
        (PD(0.3), 1.5, -5.0, 60.0),  # a step up (shallower), with overshoot
        (PD(), 1.0, 10.0, 15.0),  # not settled at the end
        (Hold(0.3), 1.0, 1.0, 400.0),  # diverges
    ],
)
def test_remus_metrics_follow_the_definitions(autopilot, speed, change, duration):
    res = simulate_depth_change(autopilot, Remus100(speed), step=change, duration=duration)
    m = run_metrics(res)
    over, ts, sse, pitch = run_by_the_definitions(res)
    assert (m["overshoot"], m["settling_time"]) == (over, ts)
    # a mean: numpy's pairwise sum may group the terms by the alignment of the data
    assert m["steady_state_error"] == pytest.approx(sse, rel=1e-12, abs=1e-15)
    assert m["max_pitch_deg"] == np.degrees(pitch)
    assert m["depth_error_at_end"] == res.reference[-1] - res.depth[-1]
    assert m["diverged"] == res.diverged


def test_arguments_are_checked():
    with pytest.raises(ParameterError, match="^nonfinite: "):
        step.settling_time(T, T, 1.0, 0.02, nonfinite="skip")
    with pytest.raises(ParameterError, match="^scale: "):
        step.overshoot(T, np.ones_like(T))
