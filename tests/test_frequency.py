"""The one frequency response of auvlib.control.frequency, and the Tustin map of auvlib.vehicle.controllers."""

import control as ct
import numpy as np
import pytest
import scipy.signal as sig

from auvlib.control.frequency import METHODS, frequency_response, hessenberg_realisation
from auvlib.control.norms import freqresp_matrix, hinf_norm, sigma_max
from auvlib.control.synthesis import hinf_design
from auvlib.uncertain.loop_batch import prepare_controller
from auvlib.vehicle import autopilot as ap
from auvlib.vehicle import discrete

#: Relative agreement of two evaluations of a well-conditioned system (a few hundred eps).
RTOL = 1e-12


def _random_system(rng, n, p, m, shift=3.0):
    """A stable random realisation (eigenvalues of A shifted left of −shift + spectral radius of noise)."""
    A = rng.standard_normal((n, n)) - (shift + np.sqrt(n)) * np.eye(n)
    return A, rng.standard_normal((n, m)), rng.standard_normal((p, n)), rng.standard_normal((p, m))


def _rel(x, ref):
    return float(np.max(np.abs(x - ref)) / np.max(np.abs(ref)))


@pytest.fixture(scope="module")
def rng():
    return np.random.default_rng(20240607)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize(("n", "p", "m"), [(1, 1, 1), (5, 1, 1), (12, 3, 2), (30, 2, 4)])
def test_one_system_matches_python_control(rng, n, p, m, method):
    A, B, C, D = _random_system(rng, n, p, m)
    w = np.concatenate([[0.0], np.logspace(-3, 3, 61)])
    G = frequency_response(A, B, C, D, w, method=method)
    assert G.shape == (w.size, p, m)
    ref = np.moveaxis(np.asarray(ct.ss(A, B, C, D)(1j * w)).reshape(p, m, w.size), -1, 0)
    assert _rel(G, ref) < RTOL


def test_freqresp_matrix_is_the_default_solver(rng):
    A, B, C, D = _random_system(rng, 9, 2, 2)
    w = np.logspace(-2, 2, 40)
    assert np.array_equal(freqresp_matrix(ct.ss(A, B, C, D), w), frequency_response(A, B, C, D, w))
    assert np.array_equal(frequency_response(A, B, C, D, w), frequency_response(A, B, C, D, w, method="hessenberg"))


@pytest.mark.parametrize("method", METHODS)
def test_frequencies_of_any_shape_and_one_by_one(rng, method):
    A, B, C, D = _random_system(rng, 6, 2, 1)
    w = np.logspace(-2, 2, 24).reshape(2, 3, 4)
    G = frequency_response(A, B, C, D, w, method=method)
    assert G.shape == (2, 3, 4, 2, 1)
    alone = np.array([frequency_response(A, B, C, D, [x], method=method)[0] for x in w.ravel()]).reshape(G.shape)
    assert _rel(G, alone) < RTOL


@pytest.mark.parametrize("method", ["hessenberg", "structured"])
def test_hessenberg_form_is_kept(rng, method):
    A, B, C, D = _random_system(rng, 8, 1, 1)
    H, Bh, Ch = hessenberg_realisation(A, B, C)
    assert np.all(np.tril(H, -2) == 0)
    w = np.logspace(-2, 2, 30)
    once = frequency_response(H, Bh, Ch, D, w, method=method, hessenberg=True)
    assert np.array_equal(once, frequency_response(A, B, C, D, w, method=method))


def test_batch_at_common_frequencies_matches_one_by_one(rng):
    systems = [_random_system(rng, 7, 2, 3) for _ in range(9)]
    A, B, C, D = (np.stack(M) for M in zip(*systems, strict=True))
    w = np.logspace(-3, 3, 50)
    G = frequency_response(A, B, C, D, w)
    assert G.shape == (9, 50, 2, 3)
    for i, sys_i in enumerate(systems):
        assert _rel(G[i], frequency_response(*sys_i, w)) < RTOL
        ref = np.moveaxis(np.asarray(ct.ss(*sys_i)(1j * w)).reshape(2, 3, w.size), -1, 0)
        assert _rel(G[i], ref) < RTOL


def test_batch_with_one_frequency_per_system(rng):
    systems = [_random_system(rng, 4, 1, 1) for _ in range(6)]
    A, B, C, D = (np.stack(M) for M in zip(*systems, strict=True))
    w = np.logspace(-1, 1, 6)
    G = frequency_response(A, B, C, D, w, paired=True)
    assert G.shape == (6, 1, 1)
    common = frequency_response(A, B, C, D, w)  # (N, F, 1, 1): system i at every w
    assert _rel(G, common[np.arange(6), np.arange(6)]) < RTOL
    for i, sys_i in enumerate(systems):
        assert _rel(G[i], frequency_response(*sys_i, w[i : i + 1])[0]) < RTOL
    # B, C, D shared by all the systems
    shared = frequency_response(A, B[0], C[0], D[0], w, paired=True)
    own = frequency_response(A, np.broadcast_to(B[0], B.shape), np.broadcast_to(C[0], C.shape), D[:1].repeat(6, 0), w)
    assert _rel(shared, own[np.arange(6), np.arange(6)]) < RTOL


@pytest.mark.parametrize("method", ["tustin", "zoh"])
def test_discrete_response_matches_python_control(rng, method):
    A, B, C, D = _random_system(rng, 5, 2, 2)
    dt = 0.01
    w = np.logspace(-2, np.log10(0.9 * np.pi / dt), 40)
    Kd = ct.sample_system(ct.ss(A, B, C, D), dt, method=method)
    G = frequency_response(Kd.A, Kd.B, Kd.C, Kd.D, w, dt=dt)
    ref = np.moveaxis(np.asarray(Kd(np.exp(1j * w * dt))).reshape(2, 2, w.size), -1, 0)
    assert _rel(G, ref) < RTOL
    # and in a batch
    Gb = frequency_response(Kd.A[None], Kd.B[None], Kd.C[None], Kd.D[None], w, dt=dt)[0]
    assert _rel(Gb, ref) < RTOL


def test_the_study_controller_against_python_control():
    """The H∞ controller (entries up to 1e6, a zero near −1e-4): low frequencies lose digits to cancellation."""
    K = hinf_design().K
    abcd = (K.A, K.B, K.C, K.D)
    w = np.logspace(-4, 4, 81)
    ref = np.asarray(K(1j * w)).ravel()
    hi = w >= 1.0
    for method in METHODS:
        G = frequency_response(*abcd, w, method=method)[:, 0, 0]
        assert _rel(G[hi], ref[hi]) < 1e-9, method
        assert np.max(np.abs(G[~hi] - ref[~hi]) / np.abs(ref[~hi])) < 1e-4, method
    # the Monte Carlo's prepared controller is the structured solver on the stored Hessenberg form
    assert np.array_equal(prepare_controller(K).freqresp(w), frequency_response(*abcd, w, method="structured")[:, 0, 0])


def test_inf_at_exactly_singular_frequencies():
    # 1/s at s = 0 and the undamped oscillator 1/(s² + 1) at ω = 1: sI − A is singular to the last bit
    integ = (np.zeros((1, 1)), np.ones((1, 1)), np.ones((1, 1)), np.zeros((1, 1)))
    osc = (np.array([[0.0, 1.0], [-1.0, 0.0]]), np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]]), np.zeros((1, 1)))
    w = np.array([0.0, 0.5, 1.0, 2.0])
    for sysm, bad in ((integ, 0), (osc, 2)):
        ref = np.asarray(ct.ss(*sysm)(1j * np.delete(w, bad))).ravel()
        for method in METHODS:
            Gm = frequency_response(*sysm, w, method=method)[:, 0, 0]
            assert np.isinf(Gm[bad]) and np.all(np.isfinite(np.delete(Gm, bad))), method
            assert _rel(np.delete(Gm, bad), ref) < RTOL, method
        G = frequency_response(*sysm, w)[:, 0, 0]
        # the batched paths say the same
        Gb = frequency_response(*(M[None] for M in sysm), w)[0, :, 0, 0]
        assert np.isinf(Gb[bad]) and _rel(np.delete(Gb, bad), np.delete(G, bad)) < RTOL
        Gp = frequency_response(*(np.repeat(M[None], w.size, 0) for M in sysm), w, paired=True)[:, 0, 0]
        assert np.isinf(Gp[bad]) and _rel(np.delete(Gp, bad), np.delete(G, bad)) < RTOL
        # and the norms read it as unbounded
        assert np.isinf(sigma_max(ct.ss(*sysm), w)[bad])
        assert np.isinf(freqresp_matrix(ct.ss(*sysm), w)[bad]).all()
    # the discrete integrator z/(z − 1) at z = 1
    Gd = frequency_response([[1.0]], [[1.0]], [[1.0]], [[1.0]], [0.0, 1.0], dt=0.1)[:, 0, 0]
    assert np.isinf(Gd[0]) and np.isfinite(Gd[1])


def test_static_gain_and_bad_shapes():
    G = frequency_response(np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((3, 0)), np.ones((3, 2)), [1.0, 2.0])
    assert G.shape == (2, 3, 2) and np.all(G == 1.0)
    with pytest.raises(ValueError, match="do not fit"):
        frequency_response(np.eye(2), np.ones((3, 1)), np.ones((1, 2)), np.zeros((1, 1)), [1.0])
    with pytest.raises(ValueError, match="method"):
        frequency_response(np.eye(2), np.ones((2, 1)), np.ones((1, 2)), np.zeros((1, 1)), [1.0], method="lu")
    with pytest.raises(ValueError, match="'dense' only"):
        frequency_response(
            -np.eye(2)[None], np.ones((1, 2, 1)), np.ones((1, 1, 2)), np.zeros((1, 1, 1)), [1.0], method="structured"
        )
    with pytest.raises(ValueError, match="one frequency per system"):
        frequency_response(
            -np.eye(2)[None].repeat(3, 0),
            np.ones((3, 2, 1)),
            np.ones((3, 1, 2)),
            np.zeros((3, 1, 1)),
            [1.0, 2.0],
            paired=True,
        )


def test_norm_of_a_system_with_a_pole_on_the_axis_is_inf():
    # the oscillator is not asymptotically stable; a lightly damped one has a finite, large peak
    assert hinf_norm(ct.ss([[0.0, 1.0], [-1.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0]], 0.0))[0] == np.inf
    zeta = 1e-3
    n, _ = hinf_norm(ct.ss(ct.tf([1.0], [1.0, 2 * zeta, 1.0])))
    assert n == pytest.approx(1.0 / (2 * zeta * np.sqrt(1 - zeta**2)), rel=1e-8)


# ----------------------------------------------------------------------------- the Tustin map


def _study_controllers():
    Kp = ap.paper_controller()
    out = [("paper", Kp)]
    for U in (1.0, 2.5):
        d = ap.study_design(U)
        out += [(f"inner {U}", d.inner.K), (f"outer {U}", d.outer.K)]
    return out


@pytest.mark.parametrize("dt", [0.005, 0.05])
def test_tustin_is_the_library_realisation_to_rounding(dt):
    """discretise's bilinear map is the realisation of scipy's and python-control's, to rounding.

    Not bit for bit (they solve where discretise inverts once), which is why discretise keeps
    its own: the stored nonlinear runs depend on the last bits through the anti-windup.
    "To rounding" is the error bound of the linear solve with I − A·dt/2, n·eps·cond, times
    10: the paper's K is badly scaled (cond 3e6 at 5 ms, 2e7 at 50 ms), and how many of the
    last bits two solves share depends on the BLAS kernel (2e-13 under one, 9e-14 under
    another, for a bound of 3e-7); the study's controllers (cond < 4) must agree to ~1e-14.
    """
    eps = np.finfo(float).eps
    for label, K in _study_controllers():
        A, B, C, D = (np.atleast_2d(np.asarray(X, float)) for X in (K.A, K.B, K.C, K.D))
        got = discrete.discretise(A, B, C, D, dt, "tustin")
        Kd = ct.sample_system(ct.ss(A, B, C, D), dt, method="tustin")
        scipy_map = sig.cont2discrete((A, B, C, D), dt, method="bilinear")[:4]
        n = A.shape[0]
        rounding = 10 * n * eps * np.linalg.cond(np.eye(n) - A * dt / 2)
        for name, x, pc, sp in zip("ABCD", got, (Kd.A, Kd.B, Kd.C, Kd.D), scipy_map, strict=True):
            assert _rel(x, pc) < rounding, (label, name, _rel(x, pc), rounding)
            assert _rel(x, sp) < rounding, (label, name, _rel(x, sp), rounding)
        # the transfer functions: the library's, and the bilinear image of the continuous one.  Norm-wise
        # (relative to the largest |K| on the grid): the paper controller's low-frequency gain is a
        # cancellation of entries ~1e6, where any two evaluations differ at ~1e-6 of that small gain
        w = np.logspace(-3, 1, 30)
        Gd = frequency_response(*got, w, dt=dt)[:, 0, 0]
        assert _rel(Gd, np.asarray(Kd(np.exp(1j * w * dt))).ravel()) < 1e-10, label
        s = 2.0 / dt * np.tanh(1j * w * dt / 2.0)  # s = (2/dt)(z − 1)/(z + 1) at z = e^{jω dt}
        assert _rel(Gd, np.asarray(K(s)).ravel()) < 1e-10, label


def test_zoh_is_the_library_map():
    for label, K in _study_controllers():
        A, B, C, D = (np.atleast_2d(np.asarray(X, float)) for X in (K.A, K.B, K.C, K.D))
        Kd = ct.sample_system(ct.ss(A, B, C, D), 0.005, method="zoh")
        for name, x, pc in zip(
            "ABCD", discrete.discretise(A, B, C, D, 0.005, "zoh"), (Kd.A, Kd.B, Kd.C, Kd.D), strict=True
        ):
            assert np.max(np.abs(x - pc)) <= 1e-13 * max(np.max(np.abs(pc)), 1.0), (label, name)
