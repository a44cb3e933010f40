"""Robustness of a depth controller under the parametric uncertainty of Section 6.

The paper (Section 6, Figs 3, 5, 6, 7) checks its H∞ controller on twenty
random plants with M_δs ±20 %, M_q̇ ±25 %, M_θ ±25 %.  This module goes
further, with four complementary views of the same uncertainty box:

(a) **Sampling** — the 8 vertices and N uniform samples through the batched
    code of :mod:`auvlib.uncertain.montecarlo` (stability, ‖S‖∞, ‖T‖∞, step metrics).
(b) **Worst case by optimisation** — multi-start L-BFGS-B over the box of
    ‖S‖∞, started from the worst vertices and samples.
(c) **Guaranteed robust-stability margin** — the loop written as an LFT in
    the normalised real parameters Δ = diag(δ1, δ2, δ3)
    (:func:`auvlib.uncertain.uncertainty.plant_lft`), closed with K into M(s), and an
    upper bound of the real structured singular value μ_Δ(M(jω)) from
    SLICOT ``AB13MD`` (via slycot) over a frequency grid that contains ω = 0,
    a dense band around the slow closed-loop pole (~1e-4 rad/s) and ω = ∞.
    k_m = 1/max_ω μ_ub: the loop is stable for every |δi| < k_m.
(d) **Destabilising perturbation** — because every δi enters the
    closed-loop characteristic polynomial *affinely* (after multiplying by
    the inertia factor 1 + c δ2), the smallest destabilising scaling is
    found exactly by zero exclusion, frequency by frequency (a small linear
    programme in δ), and confirmed by bisection on the closed-loop
    eigenvalues along the destabilising direction.  Together with (c) this
    brackets the true stability margin.

Slow pole.  The H∞ controller has a zero near −1e-4 rad/s (it cancels the
regularised integrator of the synthesis plant), so every closed loop has a
real pole ≈ −9e-5 rad/s.  It is the pole that reaches s = 0 first when the
fin effectiveness M_δs vanishes (δ1 = −1/r1): at ω = 0 the loop gain is
−U b K(0), and μ_Δ(M(0)) = r1 exactly.  The μ grid therefore starts at ω = 0
and is dense over 1e-8…1e-1 rad/s; instability at the slow pole is
certified by the sign of det(−A_cl) (a real eigenvalue has crossed 0),
which is exact where eigenvalue real parts of order 1e-10 are not.
"""

from __future__ import annotations

import math
import time

import control as ct
import numpy as np
import pandas as pd
import scipy.optimize as opt
import slycot

from ..base.model import check_speed
from ..base.params import design_speed, paper_values
from ..control.norms import freqresp_matrix
from .montecarlo import (
    ControllerModel,
    MonteCarloResult,
    batch_poles,
    closed_loop_batch,
    monte_carlo,
    prepare_controller,
    sensitivity_peaks,
)
from .uncertainty import (
    PARAMETER_NAMES,
    _printed,
    plant_lft,
    uncertainty_box,
)

# --------------------------------------------------------------------------
# helpers


def _controller(design_or_K) -> ControllerModel:
    if isinstance(design_or_K, ControllerModel):
        return design_or_K
    return prepare_controller(design_or_K)


def _speed(speed) -> float:
    return check_speed(design_speed() if speed is None else speed)


def _fdict(f) -> dict:
    return {k: float(v) for k, v in zip(PARAMETER_NAMES, np.asarray(f, float), strict=True)}


def _values(f) -> dict:
    box = uncertainty_box()
    return {p.name: float(p.nominal * fi) for p, fi in zip(box.parameters, np.asarray(f, float), strict=True)}


def spectral_abscissa(K, factors, speed=None) -> np.ndarray:
    """Largest real part of the closed-loop poles for each perturbation (N,)."""
    b = closed_loop_batch(_controller(K), np.atleast_2d(factors), _speed(speed))
    return np.max(batch_poles(b.A).real, axis=1)


def unstable_certificate(K, factors, speed=None) -> np.ndarray:
    """Boolean (N,): instability proven for each perturbation.

    True if some closed-loop eigenvalue has real part > 1e-9·(1 + |λ|), or if
    det(−A_cl) < 0 (the characteristic polynomial has a negative constant
    coefficient, hence a real positive root — exact also when that root is
    tiny, as for the slow pole near s = 0).
    """
    b = closed_loop_batch(_controller(K), np.atleast_2d(factors), _speed(speed))
    lam = batch_poles(b.A)
    big = np.any(lam.real > 1e-9 * (1.0 + np.abs(lam)), axis=1)
    sign, _ = np.linalg.slogdet(-b.A)
    return big | (sign < 0)


# --------------------------------------------------------------------------
# (a) sampling and vertices


def summarise(result: MonteCarloResult) -> dict:
    """Summary of a Monte Carlo or vertex run (Section 6, Figs 3, 5–7).

    Returns
    -------
    dict
        ``samples``, ``stable_fraction``, ``unstable_samples``,
        ``worst_sensitivity_peak`` / ``_frequency`` / ``worst_parameters``
        (factors) / ``worst_parameter_values``, ``worst_complementary_peak``
        (‖T‖∞) and frequency, ``nominal``-free step statistics over the stable
        samples (max overshoot %, max settling time to the 30-s value,
        range of the 30-s value, max |fin command|, max |pitch|).
    """
    df = result.frame
    n = len(df)
    st = df["stable"].to_numpy(bool)
    out = {
        "samples": int(n),
        "stable_fraction": float(st.mean()) if n else float("nan"),
        "unstable_samples": int((~st).sum()),
    }
    if n == 0:
        return out
    if (~st).any():
        i = int(np.argmax(df["spectral_abscissa"].to_numpy()))
        out.update(worst_sensitivity_peak=math.inf, worst_sensitivity_frequency=math.nan)
    else:
        i = int(np.argmax(df["S_peak"].to_numpy()))
        out.update(
            worst_sensitivity_peak=float(df["S_peak"].iloc[i]), worst_sensitivity_frequency=float(df["S_freq"].iloc[i])
        )
    f = result.factors[i]
    out["worst_parameters"] = _fdict(f)
    out["worst_parameter_values"] = _values(f)
    j = int(np.argmax(np.where(st, df["T_peak"].to_numpy(), np.inf)))
    out["worst_complementary_peak"] = float(df["T_peak"].iloc[j])
    out["worst_complementary_frequency"] = float(df["T_freq"].iloc[j])
    s = df[st]
    if len(s):
        out.update(
            max_overshoot=float(s["overshoot"].max()),
            max_settling_time_final=float(s["settling_time_final"].max()),
            max_settling_time=float(s["settling_time"].max()),
            final_value_min=float(s["final_value"].min()),
            final_value_max=float(s["final_value"].max()),
            max_peak_fin_command=float(s["peak_u"].max()),
            max_peak_pitch=float(s["peak_theta"].max()),
            max_spectral_abscissa=float(s["spectral_abscissa"].max()),
        )
    return out


def vertex_analysis(K, speed=None, **kw) -> MonteCarloResult:
    """Batched analysis of the 8 vertices of the box (:func:`auvlib.uncertain.montecarlo.monte_carlo`)."""
    return monte_carlo(_controller(K), uncertainty_box().vertices(), speed=speed, **kw)


def sample_analysis(K, samples: int = 2000, seed=None, speed=None, **kw) -> MonteCarloResult:
    """Batched analysis of ``samples`` uniform random plants (seeded, reproducible)."""
    f = uncertainty_box().sample(samples, seed)
    return monte_carlo(_controller(K), f, speed=speed, **kw)


# --------------------------------------------------------------------------
# (b) worst case by optimisation


def sensitivity_peak_at(K, factors, speed=None) -> np.ndarray:
    """‖S‖∞ for each perturbation (N,), ∞ where the loop is unstable."""
    Km = _controller(K)
    b = closed_loop_batch(Km, np.atleast_2d(factors), _speed(speed))
    return sensitivity_peaks(Km, b, check=False)["S_peak"]


def optimise_worst_sensitivity(
    K, starts=None, speed=None, n_starts: int = 6, fd_step: float = 1e-6, maxiter: int = 100
) -> dict:
    """Maximise ‖S‖∞ over the box by multi-start L-BFGS-B (bounds |δi| ≤ 1).

    Parameters
    ----------
    K : controller or Design
    starts : array (M, 3) of factors, optional
        Starting points, e.g. the worst vertices and samples (best first);
        default the 8 vertices and the nominal point.  The first
        ``n_starts`` distinct ones are used.
    fd_step : float
        Step of the central finite differences (in δ); the gradient of all
        starts' evaluation points is computed in one batched call.

    Returns
    -------
    dict
        ``peak``, ``frequency``, ``factors`` (dict), ``values`` (dict),
        ``delta`` (normalised coordinates), ``evaluations``, ``starts``; if
        an unstable point is met, ``peak`` is ∞ and ``factors`` is that point.
    """
    Km = _controller(K)
    U = _speed(speed)
    box = uncertainty_box()
    if starts is None:
        starts = np.vstack([box.vertices(), np.ones((1, 3))])
    d0 = np.clip(box.to_delta(np.atleast_2d(starts)), -1.0, 1.0)
    _, keep = np.unique(np.round(d0, 12), axis=0, return_index=True)
    d0 = d0[np.sort(keep)][: max(1, int(n_starts))]
    h = float(fd_step)
    n_eval = [0]
    unstable = []

    def peaks(D):
        n_eval[0] += len(D)
        return sensitivity_peak_at(Km, box.to_factors(D), U)

    def fun(d):
        pts = [d]
        for i in range(3):
            for sgn in (1.0, -1.0):
                e = d.copy()
                e[i] = np.clip(e[i] + sgn * h, -1.0, 1.0)
                pts.append(e)
        P = np.array(pts)
        v = peaks(P)
        if not np.all(np.isfinite(v)):
            unstable.append(P[int(np.argmax(~np.isfinite(v)))])
            return 0.0, np.zeros(3)
        grad = np.array(
            [
                (v[1 + 2 * i] - v[2 + 2 * i]) / (P[1 + 2 * i, i] - P[2 + 2 * i, i])
                if P[1 + 2 * i, i] != P[2 + 2 * i, i]
                else 0.0
                for i in range(3)
            ]
        )
        return -v[0], -grad

    best = None
    for x0 in d0:
        r = opt.minimize(
            fun,
            x0,
            jac=True,
            method="L-BFGS-B",
            bounds=[(-1.0, 1.0)] * 3,
            options={"maxiter": int(maxiter), "ftol": 1e-15, "gtol": 1e-12},
        )
        if unstable:
            break
        if best is None or -r.fun > best[0]:
            best = (-r.fun, r.x)
    if unstable:
        d = unstable[0]
        f = box.to_factors(d)
        return {
            "peak": math.inf,
            "frequency": math.nan,
            "factors": _fdict(f),
            "values": _values(f),
            "delta": d.tolist(),
            "evaluations": n_eval[0],
            "starts": len(d0),
        }
    d = best[1]
    f = box.to_factors(d)
    b = closed_loop_batch(Km, f[None], U)
    sp = sensitivity_peaks(Km, b, check=False)
    return {
        "peak": float(sp["S_peak"][0]),
        "frequency": float(sp["S_freq"][0]),
        "factors": _fdict(f),
        "values": _values(f),
        "delta": [float(x) for x in d],
        "evaluations": n_eval[0],
        "starts": len(d0),
    }


# --------------------------------------------------------------------------
# (c) μ analysis


def closed_loop_lft(K, speed=None) -> ct.StateSpace:
    """M(s): the uncertainty channels w → z_Δ of the loop closed with K (r = 0).

    The plant LFT is :func:`auvlib.uncertain.uncertainty.plant_lft`; with u = K(r − z),
    r = 0, the loop around Δ = diag(δ1, δ2, δ3) is w = Δ z_Δ and the
    perturbed closed loop is stable iff det(I − M(s)Δ) has no zeros in
    Re s ≥ 0 (M stable).  States: plant ``[q, z, θ]`` then controller.
    """
    Km = _controller(K)
    P = plant_lft(speed).P
    A, B, C, D = (np.asarray(X, float) for X in (P.A, P.B, P.C, P.D))
    nd = 3
    Bw, Bu = B[:, :nd], B[:, nd:]
    Cd, Cy = C[:nd], C[nd : nd + 1]  # measured depth z is output nd
    Dw, Du = D[:nd, :nd], D[:nd, nd:]
    Dyw, Dyu = D[nd : nd + 1, :nd], D[nd : nd + 1, nd:]
    if np.any(Dyu != 0):
        raise ValueError("closed_loop_lft: the depth output must not depend on δs directly")
    AK, BK, CK, DK = Km.A, Km.B[:, None], Km.C[None, :], np.array([[Km.D]])
    # e = −(Cy x + Dyw w);  u = CK xk + DK e
    Acl = np.block([[A - Bu @ DK @ Cy, Bu @ CK], [-BK @ Cy, AK]])
    Bcl = np.vstack([Bw - Bu @ DK @ Dyw, -BK @ Dyw])
    Ccl = np.hstack([Cd - Du @ DK @ Cy, Du @ CK])
    Dcl = Dw - Du @ DK @ Dyw
    return ct.ss(Acl, Bcl, Ccl, Dcl)


def _close_upper(M: ct.StateSpace, delta) -> np.ndarray:
    """State matrix of M closed with w = diag(δ) z (for checks)."""
    A, B, C, D = (np.asarray(X, float) for X in (M.A, M.B, M.C, M.D))
    Dl = np.diag(np.asarray(delta, float))
    E = np.linalg.solve(np.eye(D.shape[0]) - Dl @ D, Dl)
    return A + B @ E @ C


#: Upper end (rad/s) of the low-frequency band of the slow closed-loop pole.
SLOW_BAND = 1e-2


def mu_grid() -> np.ndarray:
    """Default μ frequency grid (rad/s): 0, then 1e-8…1e5 with 100 points per decade."""
    return np.concatenate([[0.0], np.logspace(-8.0, 5.0, 1301)])


def _ab13md(Z, real=True):
    n = Z.shape[0]
    it = np.full(n, 1 if real else 2)
    return float(slycot.ab13md(np.asarray(Z, complex), np.ones(n, int), it)[0])


def mu_bounds(M: ct.StateSpace, omega) -> dict:
    """Real-μ upper bound of M(jω) on a grid, and the complex-μ upper bound.

    The complex-μ upper bound (``AB13MD`` with complex blocks) bounds the
    real μ from above and is cheap; the real bound (``AB13MD`` with real
    blocks, the Fan–Tits–Doyle D,G-scaling bound) is computed only where the
    complex bound exceeds the largest real bound found so far, in decreasing
    order of the complex bound.  The returned ``peak`` is therefore a valid
    upper bound of max_ω μ over the grid (``AB13MD``'s real bound can take
    seconds per call where M(jω) is nearly real and rank one, e.g. above
    1e4 rad/s here, which this ordering avoids).

    Returns
    -------
    dict
        ``omega``, ``mu_complex`` (all ω), ``mu_real`` (NaN where not needed),
        ``bound`` (real where computed, else complex), ``peak``,
        ``peak_frequency``, ``mu_infinity`` (real μ of D = M(j∞), exact:
        largest |eigenvalue| of the rank-revealing real matrix, via AB13MD).
    """
    w = np.asarray(omega, float)
    Mj = freqresp_matrix(M, w)
    muc = np.array([_ab13md(Z, real=False) for Z in Mj])
    mur = np.full(w.size, np.nan)
    best, kbest = -1.0, -1
    for k in np.argsort(-muc, kind="stable"):
        if muc[k] <= best:
            break
        mur[k] = _ab13md(Mj[k], real=True)
        if mur[k] > best:
            best, kbest = mur[k], int(k)
    bound = np.where(np.isnan(mur), muc, mur)
    Dm = np.asarray(M.D, float)
    mu_inf = _ab13md(Dm.astype(complex), real=True) if np.any(Dm != 0) else 0.0
    return {
        "omega": w,
        "mu_complex": muc,
        "mu_real": mur,
        "bound": bound,
        "peak": float(best),
        "peak_frequency": float(w[kbest]),
        "mu_infinity": float(mu_inf),
    }


def _mu_at(M: ct.StateSpace, w: float) -> float:
    return _ab13md(freqresp_matrix(M, [w])[0], real=True)


def _bounded_max(f, lo: float, hi: float, xatol: float = 1e-12):
    """Maximise ``f(ω)`` on [lo, hi] by ``scipy.optimize.minimize_scalar(method="bounded")``, in log ω when lo > 0.

    The search runs on t ∈ [0, 1] (ω or log ω = a + t (b − a)): Brent's stopping test has a floor of
    √eps·|t| that would otherwise be √eps·|log ω| (up to 3e-7 in log ω at 1e-8 rad/s).  Against
    the 40-/60-step golden section used before, on the H∞ and H2 loops: the same μ peak to 1e-10 and
    the same zero-exclusion margins to 3e-9 (relative), with 35 % fewer evaluations of ``f``.

    Returns ``(ω, f(ω))`` at the point found.
    """
    use_log = lo > 0
    a, b = (math.log(lo), math.log(hi)) if use_log else (float(lo), float(hi))

    def omega(t):
        x = a + t * (b - a)
        return math.exp(x) if use_log else x

    r = opt.minimize_scalar(lambda t: -f(omega(t)), bounds=(0.0, 1.0), method="bounded", options={"xatol": xatol})
    return omega(float(r.x)), -float(r.fun)


def _zoom_peak(M, lo, hi):
    """Maximisation of the real μ upper bound on [lo, hi] (rad/s) (:func:`_bounded_max`)."""
    return _bounded_max(lambda w: _mu_at(M, w), lo, hi)


def mu_analysis(K, speed=None, omega=None, extra_frequencies=(), n_zoom: int = 3) -> dict:
    """Robust-stability margin k_m = 1/max_ω μ_ub(M(jω)) from the real-μ upper bound.

    Parameters
    ----------
    K : controller or Design
    speed : float, optional
    omega : array, optional
        Frequency grid; default :func:`mu_grid` (ω = 0, then 1e-8…1e5 rad/s).
    extra_frequencies : sequence of float
        Added to the grid, e.g. the frequency where the exact real μ peaks
        (:func:`zero_exclusion_margin`).
    n_zoom : int
        Number of largest local maxima of the grid refined by :func:`_bounded_max`
        between their grid neighbours (real μ has cusp-like peaks that a grid
        only approaches).

    Returns
    -------
    dict
        ``margin`` (k_m), ``mu_peak``, ``mu_peak_frequency`` (``inf`` if the
        peak is M(j∞)), ``mu_infinity``, ``mu_at_zero``, ``nominal_stable``,
        and the grid arrays of :func:`mu_bounds` under ``"grid"``.

    Notes
    -----
    The bound holds at the evaluated frequencies; between them it rests on
    the refinement.  :func:`stability_margin` checks k_m against the exact
    margin from zero exclusion, which bounds it from above.
    """
    M = closed_loop_lft(K, speed)
    nominal_stable = bool(np.max(np.linalg.eigvals(np.asarray(M.A)).real) < 0)
    if not nominal_stable:
        return {
            "margin": 0.0,
            "mu_peak": math.inf,
            "mu_peak_frequency": math.nan,
            "mu_infinity": math.nan,
            "mu_at_zero": math.nan,
            "nominal_stable": False,
            "grid": None,
        }
    w = mu_grid() if omega is None else np.asarray(omega, float)
    extra = [float(x) for x in extra_frequencies if np.isfinite(x) and x >= 0]
    w = np.unique(np.concatenate([w, extra]))
    res = mu_bounds(M, w)
    peak, wpk = res["peak"], res["peak_frequency"]
    mr = res["mu_real"]
    F = w.size
    known = np.nonzero(~np.isnan(mr))[0]
    locmax = [
        k
        for k in known
        if (k == 0 or np.isnan(mr[k - 1]) or mr[k] >= mr[k - 1])
        and (k == F - 1 or np.isnan(mr[k + 1]) or mr[k] >= mr[k + 1])
    ]
    locmax = sorted(locmax, key=lambda k: -mr[k])[: max(0, int(n_zoom))]
    for k in locmax:
        lo, hi = w[max(k - 1, 0)], w[min(k + 1, F - 1)]
        if hi <= lo:
            continue
        wz, vz = _zoom_peak(M, lo, hi)
        if vz > peak:
            peak, wpk = vz, wz
    peak_all = max(peak, res["mu_infinity"])
    if res["mu_infinity"] > peak:
        wpk = math.inf
    mu0 = float(res["bound"][0]) if w[0] == 0.0 else math.nan
    return {
        "margin": 1.0 / peak_all if peak_all > 0 else math.inf,
        "mu_peak": float(peak_all),
        "mu_peak_frequency": float(wpk),
        "mu_infinity": res["mu_infinity"],
        "mu_at_zero": mu0,
        "nominal_stable": True,
        "grid": res,
    }


# --------------------------------------------------------------------------
# (d) destabilising perturbation: zero exclusion and bisection


def _affine_terms(Km: ControllerModel, U: float, w):
    """q(jω, δ) = q0 + Σ δi qi, the return difference times s(s²/ρ + ...) (affine in δ).

    1 + G K = 0  ⇔  jω((1 + c δ2)(jω)² + a1 jω + a0 (1 + r3 δ3)) − U b (1 + r1 δ1) K(jω) = 0
    with the printed coefficients b, a1, a0 (see :mod:`auvlib.uncertain.uncertainty`).
    """
    return _affine_terms_batch(Km.freqresp(w), U, w)


def _affine_terms_batch(Kj, U: float, w):
    """:func:`_affine_terms` from the controller's response ``Kj`` at ``w`` (any leading axes)."""
    b, a1, a0 = _printed()
    r1, _, r3 = uncertainty_box().ranges
    c = plant_lft(U).c
    s = 1j * np.asarray(w, float)
    Kj = np.asarray(Kj, complex)
    s = np.broadcast_to(s, Kj.shape)
    q0 = s * (s * s + a1 * s + a0) - U * b * Kj
    q1 = -U * b * r1 * Kj
    q2 = c * s**3
    q3 = s * a0 * r3
    return q0, np.stack([q1, q2, q3], axis=-1)


def _min_inf_norm(q0, Q):
    """min ‖δ‖∞ over real δ with q0 + Q δ = 0 (complex scalar equation), vectorised.

    Returns (alpha, delta) with alpha = inf where no real solution exists.
    """
    F = q0.shape[0]
    R = np.stack([Q.real, Q.imag], axis=1)  # (F, 2, 3)
    t = -np.stack([q0.real, q0.imag], axis=1)  # (F, 2)
    alpha = np.full(F, np.inf)
    delta = np.full((F, 3), np.nan)
    scale = np.max(np.abs(R), axis=(1, 2))
    rank2 = np.abs(np.linalg.det(R @ np.swapaxes(R, 1, 2))) > (1e-20 * scale**4)
    # rank 2: δ = δp + λ n
    if np.any(rank2):
        Rr, tr = R[rank2], t[rank2]
        dp = np.einsum("fij,fi->fj", Rr, np.linalg.solve(Rr @ np.swapaxes(Rr, 1, 2), tr[..., None])[..., 0])
        nv = np.cross(Rr[:, 0], Rr[:, 1])
        cands = []
        for i in range(3):
            with np.errstate(divide="ignore", invalid="ignore"):
                cands.append(-dp[:, i] / nv[:, i])
            for j in range(i + 1, 3):
                for sg in (1.0, -1.0):
                    with np.errstate(divide="ignore", invalid="ignore"):
                        cands.append(-(dp[:, i] - sg * dp[:, j]) / (nv[:, i] - sg * nv[:, j]))
        lam = np.stack(cands, axis=1)  # (f, 9)
        lam = np.where(np.isfinite(lam), lam, 0.0)
        D = dp[:, None, :] + lam[:, :, None] * nv[:, None, :]
        val = np.max(np.abs(D), axis=2)
        k = np.argmin(val, axis=1)
        ii = np.arange(len(k))
        alpha[rank2] = val[ii, k]
        delta[rank2] = D[ii, k]
    # rank ≤ 1 (e.g. ω = 0, where every term is real): one real equation a·δ = τ
    for f in np.nonzero(~rank2)[0]:
        Rf, tf = R[f], t[f]
        row = int(np.argmax(np.abs(Rf).sum(axis=1)))
        a, tau = Rf[row], tf[row]
        if np.abs(a).sum() == 0:
            continue  # q0 ≠ 0 cannot be cancelled
        # the other equation must be a multiple of this one (rank 1)
        o, to = Rf[1 - row], tf[1 - row]
        k = (o @ a) / (a @ a)
        if abs(to - k * tau) > 1e-9 * (abs(to) + abs(tau) + 1e-300):
            continue
        al = abs(tau) / np.abs(a).sum()
        alpha[f] = al
        delta[f] = np.sign(a) * np.sign(tau) * al
    return alpha, delta


def zero_exclusion_margin(K, speed=None, omega=None) -> dict:
    """Exact real stability margin of the box by zero exclusion.

    The smallest scaling α of the box at which some perturbation puts a
    closed-loop pole on the imaginary axis: min over ω ≥ 0 of the least
    ‖δ‖∞ solving q(jω, δ) = 0 (see :func:`_affine_terms`), together with
    α = 1/c, where the pitch inertia I_yy − M_q̇ f2 vanishes and closed-loop
    poles leave through infinity.  Because δ enters q affinely this is the
    exact real μ of the rank-one LFT (1/α(ω) = μ(M(jω))), and a lower bound of
    every μ upper bound.

    Returns
    -------
    dict
        ``scale`` (α*), ``frequency`` (ω*, ``inf`` for the inertia limit),
        ``delta`` (normalised destabilising direction at α*), ``factors``,
        ``alpha_at_zero`` (= 1/r1: the fin effectiveness vanishes and the
        slow pole reaches s = 0), ``slow_pole_scale`` / ``slow_pole_frequency``
        (the smallest α for ω ≤ :data:`SLOW_BAND`, where the slow closed-loop
        pole crosses), ``alpha_infinity``, and the per-frequency ``omega``,
        ``alpha`` arrays.
    """
    Km = _controller(K)
    U = _speed(speed)
    w = mu_grid() if omega is None else np.sort(np.asarray(omega, float))
    q0, Q = _affine_terms(Km, U, w)
    alpha, delta = _min_inf_norm(q0, Q)
    F = w.size

    def fa(x):
        qq0, QQ = _affine_terms(Km, U, np.array([x]))
        al, de = _min_inf_norm(qq0, QQ)
        return float(al[0]), de[0]

    def refine(k):
        """Minimisation of α(ω) between the grid neighbours of k (:func:`_bounded_max` of −α)."""
        best = (float(w[k]), float(alpha[k]), delta[k])
        if not np.isfinite(alpha[k]):
            return best
        lo, hi = w[max(k - 1, 0)], w[min(k + 1, F - 1)]
        wx, _ = _bounded_max(lambda x: -fa(x)[0], lo, hi)
        ax, dx = fa(wx)
        return (wx, ax, dx) if ax < best[1] else best

    def local_minima(mask):
        ks = [
            k
            for k in np.nonzero(mask & np.isfinite(alpha))[0]
            if (k == 0 or alpha[k] <= alpha[k - 1]) and (k == F - 1 or alpha[k] <= alpha[k + 1])
        ]
        return sorted(ks, key=lambda k: alpha[k])[:3]

    cands = [refine(k) for k in local_minima(np.ones(F, bool))] or [(math.nan, math.inf, np.full(3, np.nan))]
    w_star, a_star, d_star = min(cands, key=lambda t: t[1])
    slow = w <= SLOW_BAND
    slow_c = [refine(k) for k in local_minima(slow)]
    w_slow, a_slow, _ = min(slow_c, key=lambda t: t[1]) if slow_c else (math.nan, math.inf, None)
    c = plant_lft(U).c
    a_inf = 1.0 / c
    if a_inf < a_star:
        w_star, a_star, d_star = math.inf, a_inf, np.array([0.0, -a_inf, 0.0])
    box = uncertainty_box()
    return {
        "scale": float(a_star),
        "frequency": float(w_star),
        "delta": [float(x) for x in d_star],
        "factors": _fdict(box.to_factors(d_star)),
        "alpha_at_zero": float(alpha[0]) if w[0] == 0.0 else math.nan,
        "slow_pole_scale": float(a_slow),
        "slow_pole_frequency": float(w_slow),
        "alpha_infinity": float(a_inf),
        "omega": w,
        "alpha": alpha,
    }


def destabilising_scale(
    K, direction, speed=None, alpha_max: float = 20.0, rtol: float = 1e-6, n_scan: int = 400
) -> dict:
    """Smallest α > 0 at which δ = α·direction gives a provably unstable loop.

    Scans α on (0, alpha_max] and bisects the first change to instability
    (:func:`unstable_certificate`) down to relative width ``rtol``.

    Returns
    -------
    dict
        ``scale`` (the unstable end of the final bracket; NaN if none found),
        ``stable_scale`` (the stable end), ``factors`` at ``scale``,
        ``spectral_abscissa`` there and ``certified`` (instability proven).
    """
    Km = _controller(K)
    U = _speed(speed)
    box = uncertainty_box()
    d = np.asarray(direction, float)
    d = d / np.max(np.abs(d))
    lim = 1.0 / plant_lft(U).c  # inertia must stay positive
    amax = float(alpha_max)
    if d[1] < 0:
        amax = min(amax, lim / abs(d[1]) * (1 - 1e-9))
    al = np.linspace(0.0, amax, int(n_scan) + 1)[1:]
    uns = unstable_certificate(Km, box.to_factors(al[:, None] * d[None]), U)
    if not np.any(uns):
        return {
            "scale": math.nan,
            "stable_scale": float(amax),
            "factors": None,
            "spectral_abscissa": math.nan,
            "certified": False,
        }
    j = int(np.argmax(uns))
    lo, hi = (al[j - 1] if j else 0.0), al[j]
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        if unstable_certificate(Km, box.to_factors(mid * d)[None], U)[0]:
            hi = mid
        else:
            lo = mid
    f = box.to_factors(hi * d)
    sa = float(spectral_abscissa(Km, f[None], U)[0])
    return {
        "scale": float(hi),
        "stable_scale": float(lo),
        "factors": _fdict(f),
        "spectral_abscissa": sa,
        "certified": True,
    }


def vertex_destabilising_scale(K, speed=None, alpha_max: float = 20.0, rtol: float = 1e-6) -> dict:
    """Smallest box scaling at which some *vertex* is unstable (bisection per vertex direction)."""
    box = uncertainty_box()
    best = None
    for v in box.vertices():
        r = destabilising_scale(K, box.to_delta(v), speed, alpha_max, rtol)
        if np.isfinite(r["scale"]) and (best is None or r["scale"] < best["scale"]):
            best = r
    return best if best is not None else {"scale": math.nan, "certified": False, "factors": None}


def stability_margin(K, speed=None, omega=None) -> dict:
    """Bracket of the robust-stability margin (box scaling) of the loop.

    Returns
    -------
    dict
        ``mu_margin`` (k_m from the μ upper bound: guaranteed), ``exact_margin``
        (zero exclusion), ``destabilising_scale`` and ``destabilising_parameters``
        (bisection on the closed-loop eigenvalues along the zero-exclusion
        direction: an explicit unstable plant), the destabilising frequency,
        μ peak frequency, and ``bracket_ok`` = k_m ≤ exact ≤ destabilising
        (up to 1e-6 relative).
    """
    Km = _controller(K)
    ze = zero_exclusion_margin(Km, speed, omega)
    mu = mu_analysis(Km, speed, omega, extra_frequencies=[ze["frequency"]])
    ds = destabilising_scale(Km, ze["delta"], speed, alpha_max=2.0 * ze["scale"] + 1.0)
    km, ex, de = mu["margin"], ze["scale"], ds["scale"]
    ok = bool(km <= ex * (1 + 1e-6) and (not np.isfinite(de) or ex <= de * (1 + 1e-6)))
    return {
        "mu_margin": float(km),
        "mu_peak": mu["mu_peak"],
        "mu_peak_frequency": mu["mu_peak_frequency"],
        "mu_at_zero": mu["mu_at_zero"],
        "mu_infinity": mu["mu_infinity"],
        "exact_margin": float(ex),
        "exact_frequency": ze["frequency"],
        "exact_delta": ze["delta"],
        "slow_pole_margin": ze["slow_pole_scale"],
        "slow_pole_frequency": ze["slow_pole_frequency"],
        "fin_reversal_scale": ze["alpha_at_zero"],
        "inertia_limit_scale": ze["alpha_infinity"],
        "destabilising_scale": float(de),
        "destabilising_stable_scale": ds.get("stable_scale", math.nan),
        "destabilising_parameters": ds["factors"],
        "destabilising_certified": ds["certified"],
        "bracket_ok": ok,
        "mu": mu,
        "zero_exclusion": ze,
    }


# --------------------------------------------------------------------------
# (e) report


def robust_report(
    design_or_K, samples: int = 2000, seed=None, progress=None, speed=None, optimise: bool = True, margin: bool = True
) -> dict:
    """Robustness report of a controller over the Section-6 box (Figs 3, 5, 6, 7).

    Parameters
    ----------
    design_or_K : Design, control.StateSpace or control.TransferFunction
        Controller u = K (r − z) (a :class:`~auvlib.control.synthesis.Design` uses ``.K``).
    samples : int
        Uniform random plants (≥ 1).
    seed : int, optional
        Seed of the sampling; ``None`` uses the study seed of ``data/model.json``.
    progress : callable, optional
        ``progress(done, total)`` in work units (samples, plus one sample-sized
        share per later stage), for a progress bar.
    speed : float, optional
        Forward speed U (m/s).
    optimise, margin : bool
        Run the optimised worst case / the μ and destabilisation analysis.

    Returns
    -------
    dict
        JSON-friendly values: ``samples``, ``seed``, ``stable_fraction``,
        ``worst_sensitivity_peak`` / ``_frequency`` / ``worst_parameters``
        (factors) / ``worst_parameter_values``, ``worst_complementary_peak``,
        step statistics, ``vertices_stable``, ``vertex_worst_sensitivity_peak``
        and parameters, ``vertices`` (list of per-vertex dicts),
        ``optimised_worst_sensitivity_peak`` / ``_frequency`` / ``_parameters``,
        ``robust_stability_margin`` (k_m, μ upper bound), ``mu_peak`` and its
        frequency, ``exact_stability_margin`` (zero exclusion),
        ``slow_pole_margin`` (smallest destabilising scale for ω ≤ 1e-2 rad/s,
        where the slow pole crosses), ``fin_reversal_scale`` (1/r1: M_δs = 0)
        and ``inertia_limit_scale`` (I_yy − M_q̇ = 0), ``destabilising_scale``
        and ``destabilising_parameters``, ``paper_sensitivity_peak_frequency``
        (the paper's "near 10^2 rad/sec", for comparison), ``timings``.
    """
    from ..base.validate import check_count

    n = check_count(samples, "samples", 1)
    seed_used = None if seed is None else check_count(seed, "seed", 0)
    Km = _controller(design_or_K)
    U = _speed(speed)
    box = uncertainty_box()
    from ..base.params import model_data

    seed_used = int(model_data()["seed"]) if seed_used is None else seed_used
    stage = max(1, n // 10)
    total = n + stage * (1 + int(optimise) + int(margin))
    done = [0]

    def tick(k):
        done[0] += k
        if progress is not None:
            progress(min(done[0], total), total)

    tm = {}
    t0 = time.perf_counter()
    last = [0]

    def mc_progress(d, _tot):
        tick(d - last[0])
        last[0] = d

    mc = monte_carlo(Km, box.sample(n, seed_used), speed=U, progress=mc_progress)
    tm["monte_carlo"] = time.perf_counter() - t0
    rep = {"samples": n, "seed": seed_used, "speed": U, "controller_states": Km.nstates}
    rep.update(summarise(mc))
    t1 = time.perf_counter()
    vx = monte_carlo(Km, box.vertices(), speed=U, workers=1)
    vs = summarise(vx)
    nom = monte_carlo(Km, np.ones((1, 3)), speed=U, workers=1)
    tick(stage)
    tm["vertices"] = time.perf_counter() - t1
    rep["nominal_sensitivity_peak"] = float(nom.frame["S_peak"].iloc[0])
    rep["nominal_sensitivity_frequency"] = float(nom.frame["S_freq"].iloc[0])
    rep["vertices_stable"] = bool(vs["stable_fraction"] == 1.0)
    rep["vertex_worst_sensitivity_peak"] = vs["worst_sensitivity_peak"]
    rep["vertex_worst_sensitivity_frequency"] = vs["worst_sensitivity_frequency"]
    rep["vertex_worst_parameters"] = vs["worst_parameters"]
    rep["vertices"] = [
        {
            **_fdict(vx.factors[i]),
            "stable": bool(vx.frame["stable"].iloc[i]),
            "S_peak": float(vx.frame["S_peak"].iloc[i]),
            "S_freq": float(vx.frame["S_freq"].iloc[i]),
            "T_peak": float(vx.frame["T_peak"].iloc[i]),
            "overshoot": float(vx.frame["overshoot"].iloc[i]),
            "final_value": float(vx.frame["final_value"].iloc[i]),
        }
        for i in range(len(vx.frame))
    ]
    if optimise:
        t2 = time.perf_counter()
        cand = pd.concat([vx.frame.assign(src="v"), mc.frame.assign(src="s")], ignore_index=True)
        order = np.argsort(-cand["S_peak"].to_numpy(), kind="stable")
        starts = cand[list(PARAMETER_NAMES)].to_numpy()[order]
        ow = optimise_worst_sensitivity(Km, starts=starts, speed=U)
        tick(stage)
        tm["optimisation"] = time.perf_counter() - t2
        rep["optimised_worst_sensitivity_peak"] = ow["peak"]
        rep["optimised_worst_sensitivity_frequency"] = ow["frequency"]
        rep["optimised_worst_parameters"] = ow["factors"]
        rep["optimised_worst_parameter_values"] = ow["values"]
        rep["optimised_minus_sampled"] = (
            ow["peak"] - rep["worst_sensitivity_peak"] if math.isfinite(ow["peak"]) else math.nan
        )
    if margin:
        t3 = time.perf_counter()
        sm = stability_margin(Km, U)
        tick(stage)
        tm["margin"] = time.perf_counter() - t3
        rep["robust_stability_margin"] = sm["mu_margin"]
        rep["mu_peak"] = sm["mu_peak"]
        rep["mu_peak_frequency"] = sm["mu_peak_frequency"]
        rep["mu_at_zero_frequency"] = sm["mu_at_zero"]
        rep["mu_at_infinite_frequency"] = sm["mu_infinity"]
        rep["exact_stability_margin"] = sm["exact_margin"]
        rep["exact_margin_frequency"] = sm["exact_frequency"]
        rep["slow_pole_margin"] = sm["slow_pole_margin"]
        rep["slow_pole_margin_frequency"] = sm["slow_pole_frequency"]
        rep["fin_reversal_scale"] = sm["fin_reversal_scale"]
        rep["inertia_limit_scale"] = sm["inertia_limit_scale"]
        rep["destabilising_scale"] = sm["destabilising_scale"]
        rep["destabilising_parameters"] = sm["destabilising_parameters"]
        rep["margin_bracket_ok"] = sm["bracket_ok"]
    pv = paper_values().get("sensitivity_peak_frequency")
    if pv is not None:
        rep["paper_sensitivity_peak_frequency"] = float(pv["value"])
    tm["total"] = time.perf_counter() - t0
    rep["timings"] = tm
    if progress is not None and done[0] < total:
        progress(total, total)
    return rep


__all__ = [
    "spectral_abscissa",
    "unstable_certificate",
    "summarise",
    "vertex_analysis",
    "sample_analysis",
    "sensitivity_peak_at",
    "optimise_worst_sensitivity",
    "closed_loop_lft",
    "mu_grid",
    "mu_bounds",
    "mu_analysis",
    "zero_exclusion_margin",
    "destabilising_scale",
    "vertex_destabilising_scale",
    "stability_margin",
    "robust_report",
]
