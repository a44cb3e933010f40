"""The one right-hand side of the REMUS 100: derivatives(), the RK4 step of the runs and the fleet kernels.

``Remus100.derivatives``, the one-by-one stepper of ``simulate_depth_change`` and the
batched kernels all evaluate :func:`auvlib.vehicle.fleet_kernel._rhs`.  These tests hold
the stepper to the RK4 combination of ``derivatives()`` and the right-hand side to the
equations of the module notes of :mod:`auvlib.vehicle.remus`, written here from the named
coefficients; that the batched runs are the one-by-one runs, bit for bit, is
``tests/test_fleet.py``'s.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from auvlib.vehicle.coefficient_box import remus_box
from auvlib.vehicle.depth_run import simulate_depth_change
from auvlib.vehicle.fleet_kernel import _rhs
from auvlib.vehicle.remus import FACTOR_KEYS, Remus100, _make_stepper

#: Agreement asked of two evaluations of the same arithmetic in another order (relative).
RTOL = 1e-12

BOX = remus_box()


class Const:
    """Autopilot holding a fixed fin command (rad)."""

    def __init__(self, cmd):
        self.cmd = cmd

    def reset(self, depth, pitch):
        pass

    def step(self, depth_ref, depth, pitch, pitch_rate):
        return self.cmd


def _box_vehicle(rng, sample) -> Remus100:
    """The box sample's vehicle at a random speed, with random uncertainty factors and net buoyancy."""
    base = BOX.vehicle(sample, float(rng.uniform(0.5, 2.5)))
    factors = {k: float(rng.uniform(0.75, 1.25)) for k in FACTOR_KEYS}
    return Remus100(
        speed=base.speed,
        servo_tau=base.servo_tau,
        params=base.params,
        factors=factors,
        net_buoyancy=float(rng.uniform(-5.0, 5.0)),
    )


def _random_state(rng):
    """(w, q, z, θ, δs, M_d) well inside the envelope of the runs."""
    return (
        float(rng.uniform(-1.0, 1.0)),
        float(rng.uniform(-0.5, 0.5)),
        float(rng.uniform(0.0, 100.0)),
        float(rng.uniform(-1.2, 1.2)),
        float(rng.uniform(-0.26, 0.26)),
        float(rng.uniform(-5.0, 5.0)),
    )


def _rk4_of_derivatives(veh, h, x, d, md):
    """Classical RK4 over h from x = (w, q, z, θ), each stage an evaluation of ``veh.derivatives``."""
    x = np.array(x, dtype=float)

    def f(y):
        return np.array(veh.derivatives(*y, d, md))

    k1 = f(x)
    k2 = f(x + 0.5 * h * k1)
    k3 = f(x + 0.5 * h * k2)
    k4 = f(x + h * k3)
    return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def _documented_derivatives(veh, w, q, th, d, md):
    """(ẇ, q̇, ż, θ̇) of the module notes' equations, from the named coefficients (a mass-matrix solve).

    Returns the derivatives and, for the tolerance, the size of the largest term of each
    equation after the solve (the result cannot be known better than round-off of that).
    """
    p, U, m = veh.effective, veh.speed, veh.effective.m
    mass = np.array([[m - p.Zwdot, -p.Zqdot], [-p.Mwdot, p.Iyy - p.Mqdot]])
    heave = [
        p.Zuw * U * w,
        (p.Zuq + m) * U * q,
        p.Zww * w * abs(w),
        p.Zqq * q * abs(q),
        m * p.zG * q * q,
        p.Zuuds * U * U * d,
        -veh.net_buoyancy * math.cos(th),  # W − B
    ]
    pitch = [
        p.Muw * U * w,
        p.Muq * U * q,
        p.Mww * w * abs(w),
        p.Mqq * q * abs(q),
        -m * p.zG * w * q,
        -p.zG * p.W * math.sin(th),
        p.Muuds * U * U * d,
        md,
    ]
    wd, qd = np.linalg.solve(mass, [sum(heave), sum(pitch)])
    inv = np.abs(np.linalg.inv(mass))
    scale = inv @ [max(map(abs, heave)), max(map(abs, pitch))]
    zd = w * math.cos(th) - U * math.sin(th)
    return (wd, qd, zd, q), (scale[0], scale[1], abs(w) + U, abs(q))


# --------------------------------------------------------------------------- the RK4 step


@pytest.mark.parametrize("h", [0.005, 0.05])
def test_one_rk4_step_is_the_rk4_combination_of_derivatives(h):
    """The stepper of the runs over h from a state off trim is RK4 on derivatives() to 1e-12."""
    rng = np.random.default_rng(7)
    vehicles = [Remus100(1.0), _box_vehicle(rng, BOX.samples(1, seed=11)[0])]
    for veh in vehicles:
        x, d, md = (0.12, -0.03, 25.0, 0.2), 0.1, 2.0
        step = _make_stepper(veh._c, h)(*x, d, md)
        expected = _rk4_of_derivatives(veh, h, x, d, md)
        np.testing.assert_allclose(step, expected, rtol=RTOL, atol=0.0)
        # the tolerance tells RK4 from a cruder step: Euler from the same state misses by far more
        euler = np.array(x) + h * np.array(veh.derivatives(*x, d, md))
        assert np.max(np.abs(euler - expected) / np.abs(expected)) > 1e3 * RTOL


def test_a_run_takes_the_rk4_step_of_derivatives():
    """simulate_depth_change advances each sample by that step with the step's mean fin (servo lag and rate on)."""
    veh = Remus100(1.5, factors={"Mdelta": 1.1, "Mq": 0.9}, net_buoyancy=2.0)
    run = simulate_depth_change(Const(0.2), vehicle=veh, step=5.0, duration=0.05, disturbance=3.0)
    assert len(run.t) == 11 and not run.diverged
    for k in range(len(run.t) - 1):
        x = (run.heave_velocity[k], run.pitch_rate[k], run.depth[k], run.pitch[k])
        mean_fin = 0.5 * (run.fin[k] + run.fin[k + 1])
        expected = _rk4_of_derivatives(veh, run.dt, x, mean_fin, 3.0)
        got = (run.heave_velocity[k + 1], run.pitch_rate[k + 1], run.depth[k + 1], run.pitch[k + 1])
        np.testing.assert_allclose(got, expected, rtol=RTOL, atol=0.0)
    assert run.pitch[-1] != 0.0 and run.heave_velocity[-1] != 0.0  # the run left trim


# --------------------------------------------------------------------------- the right-hand side


def test_the_shared_right_hand_side_is_derivatives_over_the_box():
    """At random states of random box vehicles: the kernel's _rhs is derivatives() bit for bit, and both
    are the module notes' equations to round-off of their largest term."""
    rng = np.random.default_rng(2024)
    worst = 0.0
    for sample in BOX.samples(25, seed=5) + BOX.vertices()[::128]:
        veh = _box_vehicle(rng, sample)
        c = np.array(veh._c)
        for _ in range(8):
            w, q, z, th, d, md = _random_state(rng)
            got = veh.derivatives(w, q, z, th, d, md)
            assert _rhs(c, w, q, th, d, md) == got
            expected, scale = _documented_derivatives(veh, w, q, th, d, md)
            err = np.abs(np.array(got) - expected) / np.array(scale)
            worst = max(worst, float(err.max()))
    assert worst < RTOL
