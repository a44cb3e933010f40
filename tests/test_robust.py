"""Tests of auvlib.uncertain.montecarlo and auvlib.uncertain.robust (Section 6, Figs 3, 5–7)."""

import json
import math

import control as ct
import numpy as np
import pytest
import scipy.linalg as la

from auvlib.control.analysis import step_metrics
from auvlib.control.loops import loop_functions
from auvlib.control.norms import freqresp_matrix, hinf_norm
from auvlib.control.synthesis import hinf_design
from auvlib.uncertain.batched_step import FINE_WINDOW, batched_expm
from auvlib.uncertain.loop_batch import batch_poles, closed_loop_batch, prepare_controller
from auvlib.uncertain.margins import _affine_terms, _min_inf_norm, spectral_abscissa, unstable_certificate
from auvlib.uncertain.montecarlo import monte_carlo
from auvlib.uncertain.mu import _close_upper, closed_loop_lft, mu_bounds, mu_grid
from auvlib.uncertain.perturbed import perturbed_pitch_tf, perturbed_plant
from auvlib.uncertain.robust import optimise_worst_sensitivity, robust_report, summarise, vertex_analysis
from auvlib.uncertain.stability import stability_margin
from auvlib.uncertain.uncertainty import sample_factors, uncertainty_box


@pytest.fixture(scope="module")
def K():
    return hinf_design().K


@pytest.fixture(scope="module")
def Km(K):
    return prepare_controller(K)


@pytest.fixture(scope="module")
def margin(Km):
    return stability_margin(Km)


def test_controller_model_frequency_response(K, Km):
    w = np.logspace(-6, 6, 200)
    ref = freqresp_matrix(K, w)[:, 0, 0]
    # K(0) ~ 2e-4 results from cancellation (controller zero near -1e-4): both
    # evaluations are accurate to ~1e-6 there, to rounding above 1 rad/s
    low = w < 1.0
    assert np.allclose(Km.freqresp(w[low]), ref[low], rtol=1e-5, atol=0)
    assert np.allclose(Km.freqresp(w[~low]), ref[~low], rtol=1e-9, atol=0)
    assert Km.freqresp(np.zeros((2, 3))).shape == (2, 3)


def test_batched_expm_matches_scipy(K):
    b = closed_loop_batch(K, sample_factors(20, seed=1))
    for dt in (1e-4, 0.01, 1.0):
        M = np.zeros((20, b.n + 1, b.n + 1))
        M[:, : b.n, : b.n] = b.A * dt
        M[:, : b.n, b.n] = b.B * dt
        ref = np.array([la.expm(m) for m in M])
        assert np.max(np.abs(batched_expm(M) - ref)) <= 1e-9 * np.abs(ref).max()


def test_batched_matches_python_control_per_sample(K):
    f = sample_factors(20, seed=3)
    r = monte_carlo(K, f, store=True)
    t = r.t
    assert t[-1] == 30.0 and t.size == 3001
    tf_fine = np.linspace(0.0, FINE_WINDOW[0], FINE_WINDOW[1] + 1)
    for i in range(20):
        G = perturbed_plant(f[i])
        L = loop_functions(G, K)
        z = ct.step_response(ct.feedback(G * K, 1), T=t).outputs
        u = ct.step_response(ct.feedback(K, G), T=t).outputs
        th = ct.step_response(perturbed_pitch_tf(f[i]) * ct.feedback(K, G), T=t).outputs
        uf = ct.step_response(ct.feedback(K, G), T=tf_fine).outputs
        assert np.max(np.abs(r.trajectories["z"][i] - z)) < 1e-7
        assert np.max(np.abs(r.trajectories["theta"][i] - th)) < 1e-7
        assert np.max(np.abs(r.trajectories["u"][i] - u)) < 1e-9 * np.max(np.abs(u))
        s, ws = hinf_norm(L.S)
        tn, _ = hinf_norm(L.T)
        row = r.frame.iloc[i]
        assert row["S_peak"] == pytest.approx(s, rel=1e-8)
        assert row["S_freq"] == pytest.approx(ws, rel=1e-3)
        assert row["T_peak"] == pytest.approx(tn, rel=1e-8)
        assert bool(row["stable"]) == L.stable
        # the slow pole (~ -9e-5) is ill-conditioned: eigenvalue solvers agree to ~1e-7 only
        assert row["spectral_abscissa"] == pytest.approx(np.max(L.poles.real), abs=1e-6)
        m = step_metrics(t, z, u)
        assert row["overshoot"] == pytest.approx(m.overshoot, abs=1e-6)
        assert row["settling_time"] == m.settling_time
        assert row["rise_time"] == pytest.approx(m.rise_time, abs=1e-12)
        assert row["final_value"] == pytest.approx(m.final_value, abs=1e-7)
        assert row["peak_u"] == pytest.approx(max(np.max(np.abs(u)), np.max(np.abs(uf))), rel=1e-9)
        assert row["peak_theta"] == pytest.approx(np.max(np.abs(th)), abs=1e-7)
        ts_final = step_metrics(t, z, reference=z[-1]).settling_time
        assert row["settling_time_final"] == ts_final
    assert r.info["S_statespace_mismatch"] < 1e-8


def test_results_do_not_depend_on_chunking(K):
    f = sample_factors(23, seed=4)
    a = monte_carlo(K, f).frame
    b = monte_carlo(K, f, chunk=5, workers=2).frame
    assert np.allclose(a.to_numpy(float), b.to_numpy(float), rtol=1e-12, atol=0, equal_nan=True)


def test_unstable_controller_is_flagged(K):
    r = monte_carlo(-K, sample_factors(5, seed=1), fine_window=None)
    assert not r.frame["stable"].any()
    assert np.all(np.isinf(r.frame["S_peak"]))
    assert unstable_certificate(-K, np.ones((1, 3)))[0]


def test_hinf_controller_stable_on_vertices_and_2000_samples(K):
    v = vertex_analysis(K, fine_window=None)
    assert v.frame["stable"].all() and len(v.frame) == 8
    s = monte_carlo(K, sample_factors(2000), fine_window=None)
    assert s.frame["stable"].all()
    assert np.all(spectral_abscissa(K, sample_factors(2000)) < 0)
    summ = summarise(s)
    assert summ["stable_fraction"] == 1.0 and summ["samples"] == 2000
    assert summ["worst_sensitivity_peak"] == s.frame["S_peak"].max()


def test_optimised_worst_case_not_below_sampled(K):
    s = monte_carlo(K, sample_factors(300, seed=9), fine_window=None)
    worst = s.frame["S_peak"].max()
    # start from interior samples only, so the optimiser has to find its way
    order = np.argsort(-s.frame["S_peak"].to_numpy())
    ow = optimise_worst_sensitivity(K, starts=s.factors[order[:3]])
    assert ow["peak"] >= worst - 1e-9
    assert uncertainty_box().contains(np.array(list(ow["factors"].values())))
    G = perturbed_plant(ow["factors"])
    assert hinf_norm(loop_functions(G, K).S)[0] == pytest.approx(ow["peak"], rel=1e-8)
    v = vertex_analysis(K, fine_window=None).frame["S_peak"].max()
    assert ow["peak"] >= v - 1e-9


def test_closed_loop_lft_matches_direct_closed_loop(Km):
    M = closed_loop_lft(Km)
    rng = np.random.default_rng(0)
    box = uncertainty_box()
    for _ in range(10):
        d = rng.uniform(-3, 3, 3)
        lam1 = np.sort_complex(np.linalg.eigvals(_close_upper(M, d)))
        lam2 = np.sort_complex(batch_poles(closed_loop_batch(Km, box.to_factors(d)[None]).A)[0])
        # atol: the slow pole (~ -9e-5) is ill-conditioned (solvers agree to ~1e-7)
        assert np.allclose(lam1, lam2, rtol=1e-7, atol=1e-7)


def test_mu_upper_bound_above_exact_real_mu(Km):
    w = mu_grid()[::5]
    res = mu_bounds(closed_loop_lft(Km), w)
    q0, Q = _affine_terms(Km, 1.0, w)
    alpha, _ = _min_inf_norm(q0, Q)
    with np.errstate(divide="ignore"):
        exact = 1.0 / alpha
    assert np.all(res["bound"] >= exact * (1 - 1e-6))
    # ω = 0: only the fin effectiveness matters, μ = r1 exactly
    assert alpha[0] == pytest.approx(1.0 / uncertainty_box().ranges[0], rel=1e-12)


def test_margin_brackets(Km, margin):
    km, ex, de = margin["mu_margin"], margin["exact_margin"], margin["destabilising_scale"]
    assert margin["bracket_ok"]
    assert km <= ex * (1 + 1e-9) and ex <= de * (1 + 1e-9)
    assert de / km - 1 < 1e-3  # the bounds are tight
    assert km > 1  # the paper's box is robustly stable
    f = np.array(list(margin["destabilising_parameters"].values()))
    assert unstable_certificate(Km, f[None])[0]
    # inside the μ-scaled box, vertices and samples are stable
    box = uncertainty_box()
    inner = np.vstack([box.vertices(0.999 * km), box.sample(500, seed=1, scale=0.999 * km)])
    assert not unstable_certificate(Km, inner).any()
    assert np.all(spectral_abscissa(Km, inner) < 0)
    # the slow pole (fin effectiveness → 0) is covered and is not the binding limit
    # ω = 0: the loop gain is −U b K(0), lost only when M_δs vanishes (δ1 = −1/r1)
    assert margin["fin_reversal_scale"] == pytest.approx(1 / box.ranges[0], rel=1e-12)
    # M(0) is rank one (only δ1 acts at ω = 0), so its exact real μ is Σ|M_ii|; the bound must not
    # fall below the exact μ of the *computed* M(0). M(0) itself comes from a solve against the
    # closed-loop state matrix (condition ≈ 1e11): its δ1 entry differs from r1 by ~1e-6 with a
    # sign that depends on the BLAS kernel, so r1 is compared with a tolerance 100 times that.
    M0 = freqresp_matrix(closed_loop_lft(Km), [0.0])[0]
    assert np.linalg.svd(M0, compute_uv=False)[1] <= 1e-12 * np.abs(M0).max()  # rank one
    exact_mu0 = float(np.abs(np.diag(M0)).sum())
    assert margin["mu_at_zero"] >= exact_mu0 * (1 - 1e-9)
    assert margin["mu_at_zero"] <= exact_mu0 * (1 + 1e-6)  # and the D,G scaling is tight there
    assert exact_mu0 == pytest.approx(box.ranges[0], rel=1e-4)
    assert ex <= margin["slow_pole_margin"] <= margin["fin_reversal_scale"]
    assert margin["slow_pole_frequency"] <= 1e-2


def test_robust_report(K):
    calls = []
    rep = robust_report(K, samples=300, seed=5, progress=lambda d, t: calls.append((d, t)))
    for key in (
        "samples",
        "stable_fraction",
        "worst_sensitivity_peak",
        "worst_sensitivity_frequency",
        "worst_parameters",
        "robust_stability_margin",
        "optimised_worst_sensitivity_peak",
        "optimised_worst_parameters",
        "vertices",
        "vertices_stable",
        "destabilising_scale",
    ):
        assert key in rep
    assert rep["samples"] == 300 and rep["stable_fraction"] == 1.0 and rep["vertices_stable"]
    assert len(rep["vertices"]) == 8
    assert rep["optimised_worst_sensitivity_peak"] >= rep["worst_sensitivity_peak"] - 1e-9
    assert rep["optimised_worst_sensitivity_peak"] >= rep["vertex_worst_sensitivity_peak"] - 1e-9
    assert rep["robust_stability_margin"] <= rep["destabilising_scale"]
    assert calls and calls[-1][0] == calls[-1][1]
    assert all(a <= b for (a, _), (b, _) in zip(calls, calls[1:], strict=False))
    json.dumps(rep)
    rep2 = robust_report(K, samples=300, seed=5, optimise=False, margin=False)
    assert rep2["worst_sensitivity_peak"] == rep["worst_sensitivity_peak"]


def test_robust_report_unstable_controller(K):
    rep = robust_report(-K, samples=20, seed=1)
    assert rep["stable_fraction"] == 0.0
    assert math.isinf(rep["worst_sensitivity_peak"])
    assert rep["robust_stability_margin"] == 0.0


def test_batched_zero_exclusion_is_the_one_by_one_margin(K):
    """zero_exclusion_margins (a sweep's designs at once) against zero_exclusion_margin one by one."""
    from auvlib.uncertain.margins import zero_exclusion_margin, zero_exclusion_margins

    Ks = [K, 0.7 * K, 1.4 * K]
    one = [zero_exclusion_margin(k) for k in Ks]
    brent = zero_exclusion_margins(Ks, method="brent")
    golden = zero_exclusion_margins(Ks)
    for i, o in enumerate(one):
        # the same search, with K(jω) from a solve per frequency instead of the Hessenberg form: equal
        # to the conditioning of K(jω) below 1 rad/s (1e-6, test_controller_model_frequency_response)
        assert brent["scale"][i] == pytest.approx(o["scale"], rel=1e-6)
        assert brent["frequency"][i] == pytest.approx(o["frequency"], rel=1e-3)
        # 40 golden-section steps instead of Brent's method: the same dip
        assert golden["scale"][i] == pytest.approx(o["scale"], rel=1e-6)
        for m in (brent, golden):
            assert np.max(np.abs(m["delta"][i])) == pytest.approx(m["scale"][i], rel=1e-12)
        # each controller's margin does not depend on the others in the batch
        alone = zero_exclusion_margins([Ks[i]])
        assert alone["scale"][0] == pytest.approx(golden["scale"][i], rel=1e-12)
        assert alone["frequency"][0] == pytest.approx(golden["frequency"][i], rel=1e-12)
