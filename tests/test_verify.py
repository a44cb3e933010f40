"""Verification verdicts decided with a stated margin: yes, no, or undecided within rounding."""

import dataclasses

import control as ct
import numpy as np
import pytest

from auvlib.control.loops import loop_functions
from auvlib.control.verify import (
    NORM_ACCURACY,
    NORM_RTOL,
    below_decision,
    pole_roundoff,
    stability_decision,
    verify_design,
    with_norm,
)


def test_stability_is_decided_outside_the_rounding_band():
    assert stability_decision(np.diag([-1.0, -2.0])) == "yes"
    assert stability_decision(np.diag([-1.0, 1.0])) == "no"
    # a pole that is zero in exact arithmetic and off by rounding either way is never "yes" or "no"
    for tiny in (1e-17, -1e-17, 0.0):
        assert stability_decision(np.diag([-1.0, tiny])) == "undecided"
    lam, b = pole_roundoff(np.diag([-1.0, -2.0]))
    assert np.all(b > 0) and np.all(b < 1e-10)


def test_band_grows_with_eigenvalue_condition():
    # a non-normal matrix: the same eigenvalues, worse conditioned, wider bands
    normal = np.diag([-1.0, -1.001])
    skew = np.array([[-1.0, 1e6], [0.0, -1.001]])
    assert np.all(pole_roundoff(skew)[1] > 1e6 * pole_roundoff(normal)[1])


def test_below_decision_has_a_band_on_both_sides():
    assert below_decision(1.0 - 2 * NORM_ACCURACY, 1.0, NORM_ACCURACY) == "yes"
    assert below_decision(1.0 + 2 * NORM_ACCURACY, 1.0, NORM_ACCURACY) == "no"
    assert below_decision(1.0, 1.0, NORM_ACCURACY) == "undecided"
    assert below_decision(np.inf, 1.0, NORM_ACCURACY) == "no"


def test_the_paper_design_is_verified_with_margin(hinf):
    v = verify_design(hinf)
    assert v.stability == "yes" and v.norm_check == "yes" and v.ok and v.status == "verified"
    # the margins are real: the slowest pole clears its rounding band many times over
    lam, b = pole_roundoff(loop_functions(hinf.plant, hinf.K).A)
    k = np.argmax(lam.real)
    assert -lam[k].real > 5 * b[k]
    assert v.hinf_norm < v.gamma * (1 + NORM_RTOL) * (1 - 100 * NORM_ACCURACY)


def test_a_loop_left_on_the_integrator_is_undecided_not_stable(hinf):
    """With K = 0 the exact plant's integrator is a closed-loop pole at s = 0: neither stable nor unstable."""
    open_loop = dataclasses.replace(hinf, K=ct.ss([], [], [], [[0.0]]))
    v = verify_design(open_loop)
    assert v.stability == "undecided" and not v.closed_loop_stable
    assert not v.ok and v.status == "undecided"


def test_a_destabilising_controller_is_not_verified(hinf):
    v = verify_design(dataclasses.replace(hinf, K=-hinf.K))
    assert v.stability == "no" and v.status == "not verified" and not v.ok


def test_with_norm_decides_again(hinf):
    v = verify_design(hinf)
    over = with_norm(v, v.gamma * (1 + NORM_RTOL) * (1 + 10 * NORM_ACCURACY), 1.0)
    assert over.norm_check == "no" and not over.ok and over.norm_within_gamma is False
    edge = with_norm(v, v.gamma * (1 + NORM_RTOL), 1.0)
    assert edge.norm_check == "undecided" and edge.status == "undecided"
    assert with_norm(v, v.hinf_norm, v.hinf_frequency) == v


@pytest.mark.parametrize("backoff", [1.005, 1.1])
def test_verdict_does_not_depend_on_the_realisation(hinf, backoff):
    """An orthogonal change of the controller's coordinates (another rounding) gives the same verdicts."""
    from auvlib.control.synthesis import hinf_design

    d = hinf if backoff == 1.005 else hinf_design(backoff=backoff)
    T = np.linalg.qr(np.random.default_rng(3).standard_normal((d.K.nstates, d.K.nstates)))[0]
    Ti = np.linalg.inv(T)
    K2 = ct.ss(T @ d.K.A @ Ti, T @ d.K.B, d.K.C @ Ti, d.K.D)
    v1, v2 = verify_design(d), verify_design(dataclasses.replace(d, K=K2))
    assert (v1.stability, v1.norm_check) == (v2.stability, v2.norm_check) == ("yes", "yes")
    assert v2.hinf_norm == pytest.approx(v1.hinf_norm, rel=1e-6)
