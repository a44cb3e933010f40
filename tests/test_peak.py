"""Tests of auvlib.control.peak.maximise: the one peak search of the sweeps (norms, μ, margins, Monte Carlo)."""

import math

import numpy as np
import pytest
import scipy.optimize as opt

from auvlib.base.errors import ParameterError
from auvlib.control import norms
from auvlib.control.loops import loop_functions
from auvlib.control.peak import maximise
from auvlib.uncertain import mu, peaks
from auvlib.uncertain.loop_batch import closed_loop_batch, prepare_controller
from auvlib.uncertain.perturbed import perturbed_plant
from auvlib.uncertain.uncertainty import sample_factors


@pytest.fixture(scope="module")
def Km(hinf):
    return prepare_controller(hinf.K)


def test_brent_is_scipys_bounded_search(hinf):
    """The μ, zero-exclusion and H∞-norm refinements are scipy's bounded Brent search, as they were."""
    M = mu.closed_loop_lft(hinf.K)
    lo, hi = 1.0, 3.0
    a, b = math.log(lo), math.log(hi)
    r = opt.minimize_scalar(
        lambda t: -mu._mu_at(M, math.exp(a + t * (b - a))), bounds=(0, 1), method="bounded", options={"xatol": 1e-12}
    )
    assert mu._zoom_peak(M, lo, hi) == (math.exp(a + float(r.x) * (b - a)), -float(r.fun))
    # the H∞-norm polish searches log ω itself (normalise=False), on σ_max bit for bit
    S = loop_functions(hinf.plant, hinf.K).S
    x0 = math.log(2.0)
    r = opt.minimize_scalar(
        lambda x: -norms.sigma_max(S, [np.exp(x)])[0],
        bounds=(x0 - 0.05, x0 + 0.05),
        method="bounded",
        options={"xatol": 1e-10},
    )
    assert norms._refine(norms._Sigma(*norms._abcd(S)), 0.0, 2.0) == (-float(r.fun), float(np.exp(r.x)))


def test_golden_batch_is_each_interval_alone_and_agrees_with_brent(hinf, Km):
    """The Monte Carlo peaks of a batch are those of each sample alone, and Brent's to 1e-10."""
    f = sample_factors(6, seed=2)
    batch = closed_loop_batch(Km, f)
    together = peaks.sensitivity_peaks(Km, batch, check=False)
    for i in range(len(f)):
        alone = peaks.sensitivity_peaks(Km, batch[i : i + 1], check=False)
        for key in ("S_peak", "S_freq", "T_peak", "T_freq"):
            assert alone[key][0] == pytest.approx(together[key][i], rel=1e-12)
        # the same maximum of |S| by Brent's method, on the interval around the golden-section peak
        S = loop_functions(perturbed_plant(f[i]), hinf.K).S
        w0 = together["S_freq"][i]
        _, smax = maximise(lambda w, S=S: norms.sigma_max(S, [w])[0], w0 / 1.1, w0 * 1.1)
        assert together["S_peak"][i] == pytest.approx(smax, rel=1e-10)


def test_both_methods_find_an_analytic_peak():
    def f(w):
        return w / (1.0 + w * w)  # peak 1/2 at w = 1

    for lo, hi in ((0.1, 10.0), (0.5, 1.5), (1e-3, 4.0)):
        x, v = maximise(f, lo, hi)
        assert x == pytest.approx(1.0, abs=1e-6) and v == pytest.approx(0.5, rel=1e-12)
    xs, vs = maximise(f, np.array([0.1, 0.5, 1e-3, 0.0]), np.array([10.0, 1.5, 4.0, 3.0]), method="golden", log=None)
    # log ω needs lo > 0: with one interval from 0 the whole batch searches ω itself
    assert np.allclose(xs, 1.0, atol=1e-4) and np.allclose(vs, 0.5, rtol=1e-8)
    xs, vs = maximise(f, np.array([0.1, 0.5]), np.array([10.0, 1.5]), method="golden", iters=60)
    assert np.allclose(xs, 1.0, atol=1e-6) and np.allclose(vs, 0.5, rtol=1e-12)


def test_bad_arguments():
    with pytest.raises(ParameterError, match="^method: "):
        maximise(abs, 0.0, 1.0, method="newton")
    with pytest.raises(ParameterError, match="^lo: "):
        maximise(abs, 0.0, 1.0, log=True)


def test_the_parabolic_finish_reaches_round_off_and_never_loses():
    """16 golden + 2 parabolic steps find a smooth peak as 60 golden steps do; on a function
    rising to an end of its interval the finish is refused and the golden point stands."""

    def f(w):
        return w / (1.0 + w * w)

    lo, hi = np.array([0.1, 0.5, 1e-3, 0.7]), np.array([10.0, 1.5, 4.0, 1.3])
    x16, v16 = maximise(f, lo, hi, method="golden", iters=16)
    xp, vp = maximise(f, lo, hi, method="golden", iters=16, parabolic=2)
    _, v60 = maximise(f, lo, hi, method="golden", iters=60)
    assert np.all(vp >= v16)
    assert np.max(np.abs(vp - v60) / v60) < 1e-15 < np.max(np.abs(v16 - v60) / v60)
    # monotone on [2, 5] (maximum at the left end) and on [0.01, 0.5] (at the right end)
    lo, hi = np.array([2.0, 0.01]), np.array([5.0, 0.5])
    xg, vg = maximise(f, lo, hi, method="golden", iters=16)
    xq, vq = maximise(f, lo, hi, method="golden", iters=16, parabolic=2)
    assert np.array_equal(xq, xg) and np.array_equal(vq, vg)


def test_the_monte_carlo_peaks_are_those_of_a_long_golden_search(hinf, Km, monkeypatch):
    """The sensitivity peaks (GOLDEN_STEPS + PARABOLIC_STEPS) of 500 samples and the vertices
    lie within 1e-11 (relative) of a 64-step golden section, and the frequencies within 1e-5."""
    from auvlib.uncertain.uncertainty import vertex_factors

    f = np.vstack([sample_factors(500, seed=5), vertex_factors()])
    batch = closed_loop_batch(Km, f)
    ours = peaks.sensitivity_peaks(Km, batch, check=False)
    monkeypatch.setattr(peaks, "GOLDEN_STEPS", 64)
    monkeypatch.setattr(peaks, "PARABOLIC_STEPS", 0)
    long = peaks.sensitivity_peaks(Km, batch, check=False)
    for key, tol in (("S_peak", 1e-11), ("T_peak", 1e-11), ("S_freq", 1e-5), ("T_freq", 1e-5)):
        assert np.max(np.abs(ours[key] - long[key]) / long[key]) < tol, key
