"""Synthesis checked against references not produced by the code under test."""

import dataclasses
import warnings

import control as ct
import numpy as np
import pytest
import slycot
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from auvlib.base.model import depth_plant
from auvlib.control.norms import h2_norm, h2_norm_impulse, hinf_norm, hinf_norm_sweep
from auvlib.control.plant import JomegaAxisWarning, mixed_sensitivity_plant, regularise
from auvlib.control.synthesis import (
    InfeasibleError,
    central_controller,
    h2_design,
    hinf_controller,
    hinf_design,
    hinf_gamma_opt,
    prepare,
)
from auvlib.control.verify import verify_design
from auvlib.control.weights import make_weights, validate_weights

warnings.simplefilter("ignore", JomegaAxisWarning)


def sb10ad_gamma(P):
    """SLICOT's own γ-iteration (a different routine from the bisection under test)."""
    n, m, p = P.nstates, P.ninputs, P.noutputs
    return slycot.sb10ad(n, m, p, 1, 1, 1e4, P.A, P.B, P.C, P.D, job=3, gtol=1e-10)[0]


def test_paper_gamma_and_backoff(hinf, paper):
    assert hinf.gamma_opt == pytest.approx(sb10ad_gamma(hinf.P), rel=1e-5)
    assert abs(hinf.gamma / paper["hinf_gamma"] - 1) < 5e-3
    # the paper's γ lies above the optimum, not below it
    assert hinf.gamma_opt < paper["hinf_gamma"]


def test_paper_controller_verified_on_exact_plant(hinf):
    v = verify_design(hinf)
    assert v.closed_loop_stable and v.controller_stable
    assert v.hinf_norm <= hinf.gamma * (1 + 1e-3)
    assert v.hinf_norm < 1.0  # eq. 16
    # norm measured two independent ways
    cl = hinf.P_exact.lft(hinf.K)
    assert v.hinf_norm == pytest.approx(hinf_norm_sweep(cl)[0], rel=1e-4)
    assert hinf.controller_order == 5 and hinf.P.nstates == 5


def test_gamma_converges_as_shift_goes_to_zero():
    from auvlib.control.synthesis import gamma_versus_shift

    g = dict(gamma_versus_shift(shifts=(1e-2, 1e-3, 1e-4)))
    vals = np.array(list(g.values()))
    assert np.ptp(vals) / vals.mean() < 1e-5


def test_unregularised_plant_is_rejected_by_slicot():
    _, W, _, P_exact = prepare()
    with pytest.raises(InfeasibleError):
        hinf_controller(P_exact, 2.0)


def test_at_optimum_controller_is_unusable(hinf):
    """Toward γ_opt the central controller has a pole racing to −∞, as 1/(γ/γ_opt − 1).

    Asserted where it holds on every machine: for γ = γ_opt (1 + δ) with δ = 1e-1 … 1e-3, well
    above the ~1e-5 to which γ_opt itself is known (see :func:`hinf_gamma_opt`), the fastest pole
    grows by about ten per decade of δ; what happens closer to γ_opt is decided by round-off
    (stable on one BLAS kernel, unstable on another), so it is not asserted.
    """
    from auvlib.control.loops import loop_functions

    deltas = (1e-1, 1e-2, 1e-3)
    fast = []
    for delta in deltas:
        K, _ = central_controller(hinf.P, hinf.gamma_opt * (1 + delta))
        fast.append(np.max(np.abs(np.linalg.eigvals(K.A))))
        assert loop_functions(hinf.plant, K).stable
    ratios = np.array(fast[1:]) / np.array(fast[:-1])
    assert np.all((ratios > 5) & (ratios < 20)), ratios  # ∝ 1/δ
    # the design's back-off (0.5 %) sits between: its pole is far slower than the one at δ = 1e-3
    design_pole = verify_design(hinf).controller_fastest_pole
    assert fast[1] < design_pole < fast[2]
    assert fast[2] > 4 * design_pole


def test_h2_matches_paper_and_python_control(h2, paper):
    v = verify_design(h2)
    assert v.closed_loop_stable
    assert abs(v.h2_norm / paper["h2_norm"] - 1) < 5e-3
    K2 = ct.h2syn(h2.P, 1, 1)
    assert h2_norm(h2.P.lft(K2)) == pytest.approx(h2.info["h2_norm_regularised"], rel=1e-6)


def test_h2_norm_two_ways(h2):
    cl = h2.P.lft(h2.K)
    assert h2_norm(cl) == pytest.approx(h2_norm_impulse(cl), rel=2e-3)


def test_h2_norm_impulse_resolves_the_stiff_hinf_loop(hinf):
    # poles from the regularised integrator (~ε) to the fast controller pole: no uniform grid resolves both
    cl = hinf.P.lft(hinf.K)
    mags = np.abs(np.linalg.eigvals(cl.A))
    assert mags.max() / mags.min() > 1e6
    assert h2_norm_impulse(cl) == pytest.approx(h2_norm(cl), rel=1e-5)


@pytest.mark.parametrize("wn, zeta", [(1.0, 0.1), (30.0, 0.05), (0.01, 0.7)])
def test_h2_norm_impulse_closed_form(wn, zeta):
    from auvlib.control import theory

    assert h2_norm_impulse(theory.second_order(wn, zeta)) == pytest.approx(theory.second_order_h2(wn, zeta), rel=1e-6)


def test_h2_norm_impulse_infinite_cases():
    assert h2_norm_impulse(ct.ss(ct.tf([1.0, 0.0], [1.0, 1.0]))) == np.inf  # D = 1: the impulse response has a delta
    assert h2_norm_impulse(ct.ss(ct.tf([1.0], [1.0, -1.0]))) == np.inf  # unstable
    assert h2_norm_impulse(ct.ss(ct.tf([1.0], [1.0, 0.0]))) == np.inf  # integrator: not asymptotically stable


@pytest.mark.parametrize("speed", [1.0, 2.0, 4.0])
@pytest.mark.parametrize("W2", ["0.001", "0.01", "0.1"])
def test_changed_speed_and_weights_match_sb10ad(speed, W2):
    G = depth_plant(speed=speed)
    W = make_weights(W2=W2)
    d = hinf_design(G, W)
    assert d.gamma_opt == pytest.approx(sb10ad_gamma(d.P), rel=1e-4)
    assert verify_design(d).ok


def test_proper_weights_match_python_control_mixsyn():
    """Fully independent construction: python-control's augw + hinfsyn."""
    G = depth_plant()
    W = validate_weights("40/(s^2+4*s+3)", "0.01", "(s+2)/(0.1*s+20)")
    d = hinf_design(G, W)
    Greg, _ = regularise(G, d.shift, warn=False)
    _, _, info = ct.mixsyn(Greg, W.W1, W.W2, W.W3)
    assert d.gamma_opt == pytest.approx(info[0], rel=1e-3)


def test_skogestad_postlethwaite_reference(references):
    ref = references["skogestad_postlethwaite_2_11"]
    from auvlib.control.expr import parse_tf

    G = parse_tf(ref["plant"])
    W = validate_weights(ref["W1"], ref["W2"], ref["W3"])
    d = hinf_design(G, W)
    assert round(d.gamma_opt, ref["gamma_digits_published"] - 1) == pytest.approx(ref["gamma"], abs=1e-12)
    assert verify_design(d).ok


def test_generalised_plant_blocks():
    G = depth_plant()
    W = make_weights()
    Greg, _ = regularise(G, 1e-3, warn=False)
    P = mixed_sensitivity_plant(Greg, W)
    assert P.nstates == 5
    for w in (0.01, 0.3, 2.0, 50.0):
        s = 1j * w
        g = Greg(s)
        Pw = P(s)
        w1, w2, w3 = W.W1(s), W.W2(s), W.W3(s)
        expected = np.array([[w1, -w1 * g], [0, w2], [0, w3 * g], [1, -g]])
        np.testing.assert_allclose(Pw, expected, rtol=1e-8, atol=1e-12)


def test_regularise_warns():
    with pytest.warns(JomegaAxisWarning, match="jω-axis"):
        regularise(depth_plant(), 1e-4)


# --- property tests on random stable plants and weights --------------------------------------------

pole = st.floats(min_value=0.2, max_value=5.0)
gain = st.floats(min_value=0.5, max_value=20.0)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    p1=pole, p2=pole, k=gain, wb=st.floats(min_value=0.1, max_value=2.0), w2=st.floats(min_value=1e-3, max_value=0.5)
)
def test_random_plants_are_verified_and_below_optimum_is_infeasible(p1, p2, k, wb, w2):
    G = ct.tf([k], np.polymul([1, p1], [1, p2]))
    W = validate_weights(f"{wb * 10}/(s+{wb * 1e-2})", w2, f"(s+{wb})/(100*{wb})")
    d = hinf_design(G, W)
    v = verify_design(d)
    assert v.closed_loop_stable
    assert v.hinf_norm <= d.gamma * (1 + 1e-3)
    assert d.gamma_opt == pytest.approx(sb10ad_gamma(d.P), rel=1e-3)
    with pytest.raises(InfeasibleError):
        hinf_controller(d.P, d.gamma_opt * 0.99)


@settings(max_examples=25, deadline=None)
@given(
    a=st.floats(min_value=0.1, max_value=3.0),
    b=st.floats(min_value=0.2, max_value=4.0),
    c=st.floats(min_value=-2, max_value=2),
)
def test_hinf_norm_agrees_with_sweep(a, b, c):
    sys = ct.ss(ct.tf([1, c], [1, a, b]))
    grid = np.concatenate([[0.0], np.logspace(-3, 3, 20001)])
    exact, _ = hinf_norm(sys)
    swept, _ = hinf_norm_sweep(sys, grid)
    # the sweep is a lower bound that the exact value must meet closely
    assert exact >= swept * (1 - 1e-9)
    assert exact == pytest.approx(swept, rel=1e-3)


def test_h2_design_rejects_biproper_W1():
    from auvlib.base.errors import WeightError

    with pytest.raises(WeightError, match="^W1:"):
        h2_design(weights=make_weights(W1="(s+1)/(s+2)"))


def test_feasibility_is_monotone_on_a_plant_with_sensor_noise():
    """A lightly damped closed-loop pole near the axis must not be taken for a Hamiltonian crossing."""
    from conftest import sensor_noise_plant

    from auvlib.control.synthesis import _feasible

    Pn = sensor_noise_plant()
    g = hinf_gamma_opt(Pn)
    # (sb10ad's own iteration stops at a worse γ on this plant; the LMI of tests/test_mixed.py agrees)
    assert not _feasible(Pn, g * 0.999)
    assert all(_feasible(Pn, x) for x in np.linspace(g * 1.0001, g * 1.05, 60))


@pytest.mark.parametrize("method", ["balanced-truncation", "balanced-residualisation", "modal-residualisation"])
def test_reduced_controller_norm_matches_dense_sweep(hinf, method):
    """Regression: a low-frequency peak (near-cancelled slow modes) once escaped the Hamiltonian test."""
    import copy

    from auvlib.control.analysis import reduce_controller

    d = copy.copy(hinf)
    d.K = reduce_controller(hinf.K, 4, method)
    v = verify_design(d)
    swept, _ = hinf_norm_sweep(d.P_exact.lft(d.K), np.logspace(-5, 4, 90001))
    assert v.hinf_norm >= swept * (1 - 1e-9)
    assert v.hinf_norm == pytest.approx(swept, rel=1e-4)


def test_input_disturbance_channel():
    """d enters like u except through W2; with it the controller no longer cancels the integrator."""
    W = make_weights()
    Greg, _ = regularise(depth_plant(), 1e-3, warn=False)
    P = mixed_sensitivity_plant(Greg, W, input_disturbance=0.5)
    assert P.ninputs == 3
    for w in (0.05, 1.0, 20.0):
        s = 1j * w
        g, w1, w3 = Greg(s), W.W1(s), W.W3(s)
        np.testing.assert_allclose(P(s)[:, 1], 0.5 * np.array([-w1 * g, 0, w3 * g, -g]), rtol=1e-8, atol=1e-12)
    from auvlib.study.better import disturbance_design

    d = disturbance_design()
    v = verify_design(d)
    assert v.ok and v.slowest_pole < -0.1


def test_linear_simulation_path_matches_the_saturating_loop(hinf):
    """Without a fin limit simulate_loop takes a one-matrix recursion; it must equal the general loop."""
    from auvlib.control.simulate import simulate_loop

    kw = {"reference": 1.0, "input_disturbance": 0.01, "t_final": 10.0}
    fast = simulate_loop(hinf.K, **kw)
    loop = simulate_loop(hinf.K, fin_limit=1e300, **kw)  # a limit that never acts: the general loop
    for k in ("z", "theta", "u", "u_command"):
        assert np.allclose(fast[k], loop[k], rtol=1e-7, atol=1e-9 * np.max(np.abs(loop[k])))


def test_gamma_opt_is_reproducible_to_its_stated_accuracy(hinf):
    """Equivalent realisations of P round differently: γ_opt agrees to GAMMA_OPT_ACCURACY."""
    from auvlib.control.synthesis import GAMMA_OPT_ACCURACY, hinf_gamma_opt

    P = hinf.P
    found = []
    for seed in range(3):
        Q = np.linalg.qr(np.random.default_rng(seed).standard_normal((P.nstates, P.nstates)))[0]
        found.append(hinf_gamma_opt(ct.ss(Q.T @ P.A @ Q, Q.T @ P.B, P.C @ Q, P.D)))
    spread = (max(found) - min(found)) / min(found)
    assert spread < GAMMA_OPT_ACCURACY
    assert abs(hinf.gamma_opt / np.median(found) - 1) < GAMMA_OPT_ACCURACY
    # and a controller a decade of that accuracy above any of them is a verified controller of P
    K, _ = central_controller(P, max(found) * (1 + 10 * GAMMA_OPT_ACCURACY))
    v = verify_design(dataclasses.replace(hinf, K=K, gamma=max(found) * (1 + 10 * GAMMA_OPT_ACCURACY)))
    assert v.ok


def test_hinf_norm_takes_a_transfer_function_as_its_docstring_says():
    G = ct.tf([1, 0.5], [1, 0.3, 2])
    assert hinf_norm(G) == hinf_norm(ct.ss(G))
    from auvlib.control.norms import is_stable

    assert is_stable(G) and not is_stable(ct.tf([1], [1, -1]))
