"""Exact and certified robust-stability margins of the uncertain loop (Section 6 box).

Each δi enters the closed-loop characteristic polynomial affinely (after multiplying by
the inertia factor 1 + c δ2), so the smallest scaling α of the box at which a closed-loop
pole reaches the imaginary axis is found exactly, frequency by frequency, by zero
exclusion (:func:`zero_exclusion_margin`).  Bisection on the closed-loop eigenvalues along
a direction gives an explicit destabilising plant (:func:`~auvlib.uncertain.stability.destabilising_scale`), and
:func:`~auvlib.uncertain.stability.stability_margin` brackets the margin between the μ bound of
:func:`auvlib.uncertain.mu.mu_analysis` and that plant.

Examples
--------
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> from auvlib.uncertain import zero_exclusion_margin
>>> res = zero_exclusion_margin(hinf_design_for(paper_parameters()))
>>> res["scale"]  # the box may grow 4.34-fold before a pole reaches the jω-axis
4.34
"""

from __future__ import annotations

import math

import numpy as np

from ..base.errors import ParameterError
from ..base.model import check_speed
from ..base.params import design_speed
from ..control.peak import METHODS, maximise
from .lft import plant_lft
from .loop_batch import ControllerModel, ControllerStack, _controller, batch_poles, closed_loop_batch
from .mu import (
    mu_grid,
)
from .perturbed import _printed
from .uncertainty import PARAMETER_NAMES, uncertainty_box

__all__ = [
    "spectral_abscissa",
    "unstable_certificate",
    "zero_exclusion_margin",
    "zero_exclusion_margins",
]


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


class _OneController:
    """A :class:`ControllerModel` with the interface of :class:`ControllerStack` (N = 1)."""

    size = 1

    def __init__(self, Km: ControllerModel):
        self.Km = Km

    def freqresp(self, w):
        return self.Km.freqresp(w)[None]

    def at(self, rows, w):
        return self.Km.freqresp(w)


def _alpha(resp, U: float, w, rows=None):
    """α(ω) and the destabilising δ: on the grid ``w`` for every controller (rows None), else at one ω per row."""
    Kj = resp.freqresp(w) if rows is None else resp.at(rows, w)
    q0, Q = _affine_terms_batch(Kj, U, w)
    alpha, delta = _min_inf_norm(q0.reshape(-1), Q.reshape(-1, 3))
    return alpha.reshape(q0.shape), delta.reshape(q0.shape + (3,))


def _smallest_minima(alpha, n_minima: int, mask=None):
    """The ``n_minima`` smallest finite local minima of α(ω) per row (within ``mask``): (rows, grid indices).

    Row by row, in increasing α (ties: lower frequency first).
    """
    N = alpha.shape[0]
    inf = np.full((N, 1), np.inf)
    left = np.concatenate([inf, alpha[:, :-1]], axis=1)
    right = np.concatenate([alpha[:, 1:], inf], axis=1)
    ok = np.isfinite(alpha) & (alpha <= left) & (alpha <= right)
    if mask is not None:
        ok &= mask
    minima = np.where(ok, alpha, np.inf)
    ks = np.argsort(minima, axis=1, kind="stable")[:, : max(0, int(n_minima))]
    rows = np.repeat(np.arange(N), ks.shape[1])
    ks = ks.reshape(-1)
    keep = np.isfinite(minima[rows, ks])
    return rows[keep], ks[keep]


def _refine_minima(resp, U: float, w, alpha, delta, rows, ks, method: str):
    """Minimise α(ω) between the grid neighbours of each minimum (:func:`auvlib.control.peak.maximise` of −α).

    ``"brent"``: one search per minimum, in log ω (linear next to ω = 0).  ``"golden"``: all at
    once, in log ω, so a minimum next to ω = 0 keeps its grid value.  A refinement is kept only
    where it is lower.  Returns (ω, α, δ) per minimum.
    """
    F = w.size
    lo, hi = w[np.maximum(ks - 1, 0)], w[np.minimum(ks + 1, F - 1)]
    best_w, best_a, best_d = w[ks].copy(), alpha[rows, ks].copy(), delta[rows, ks].copy()
    if method == "brent":
        for j, r in enumerate(rows):
            row = np.array([r])

            def fa(x, row=row):
                al, de = _alpha(resp, U, np.array([x]), row)
                return float(al[0]), de[0]

            wx, _ = maximise(lambda x, fa=fa: -fa(x)[0], lo[j], hi[j], method="brent")
            ax, dx = fa(wx)
            if ax < best_a[j]:
                best_w[j], best_a[j], best_d[j] = wx, ax, dx
        return best_w, best_a, best_d
    sel = np.nonzero(lo > 0)[0]
    if sel.size:
        rr = rows[sel]
        wx, val = maximise(lambda x: -_alpha(resp, U, x, rr)[0], lo[sel], hi[sel], method="golden", log=True, iters=40)
        lower = -val < best_a[sel]
        j = sel[lower]
        if j.size:
            best_w[j], best_a[j] = wx[lower], -val[lower]
            best_d[j] = _alpha(resp, U, wx[lower], rows[j])[1]
    return best_w, best_a, best_d


def _lowest_per_row(N: int, rows, w_c, a_c, d_c):
    """The candidate of smallest α of each row (the first of equals); (nan, inf, nan) for a row without one."""
    scale, freq, delta = np.full(N, np.inf), np.full(N, np.nan), np.full((N, 3), np.nan)
    if rows.size:
        order = np.lexsort((np.arange(rows.size), a_c, rows))
        first = order[np.concatenate([[True], rows[order][1:] != rows[order][:-1]])]
        scale[rows[first]], freq[rows[first]], delta[rows[first]] = a_c[first], w_c[first], d_c[first]
    return scale, freq, delta


def _zero_exclusion(resp, U: float, w, n_minima: int, method: str, slow: bool) -> dict:
    """Zero exclusion for every controller of ``resp`` (the computation of :func:`zero_exclusion_margin`)."""
    if method not in METHODS:
        raise ParameterError(f"method: must be one of {METHODS}, got {method!r}")
    alpha, delta = _alpha(resp, U, w)
    N = alpha.shape[0]

    def lowest(mask):
        rows, ks = _smallest_minima(alpha, n_minima, mask)
        return _lowest_per_row(N, rows, *_refine_minima(resp, U, w, alpha, delta, rows, ks, method))

    scale, freq, dstar = lowest(None)
    a_inf = 1.0 / plant_lft(U).c
    inertia = a_inf < scale
    scale, freq = np.where(inertia, a_inf, scale), np.where(inertia, np.inf, freq)
    dstar[inertia] = [0.0, -a_inf, 0.0]
    out = {"scale": scale, "frequency": freq, "delta": dstar, "alpha_infinity": a_inf, "alpha": alpha}
    if slow:
        out["slow_pole_scale"], out["slow_pole_frequency"], _ = lowest((w <= SLOW_BAND)[None])
    return out


def zero_exclusion_margins(K, speed=None, omega=None, n_minima: int = 3, method: str = "golden") -> dict:
    """The exact real stability margin of :func:`zero_exclusion_margin` for N controllers at once.

    Parameters
    ----------
    K : ControllerStack or sequence of controllers
        Controllers of one order (StateSpace, TransferFunction or Design).
    speed : float, optional
        Forward speed U (m/s), default the design speed.
    omega : array_like, optional
        Frequency grid; default :func:`auvlib.uncertain.mu.mu_grid`.
    n_minima : int
        Smallest local minima of α(ω) on the grid refined per controller.
    method : {"golden", "brent"}
        Refinement (:func:`auvlib.control.peak.maximise`): ``"golden"`` refines all minima of all
        controllers together, in log ω (a minimum next to ω = 0 keeps its grid value); ``"brent"``
        one by one, as :func:`zero_exclusion_margin` does.

    Returns
    -------
    dict
        ``scale`` (N,) α*, ``frequency`` (N,) ω* (``inf`` for the inertia limit), ``delta`` (N, 3)
        normalised destabilising directions, ``alpha_infinity`` (the inertia limit 1/c) and ``alpha``
        (N, F) on the grid ``omega``.

    Examples
    --------
    >>> from auvlib.control.synthesis import hinf_design
    >>> K = hinf_design().K
    >>> m = zero_exclusion_margins([K, 2 * K])
    >>> m["scale"].shape, bool(m["scale"][0] > 1)
    ((2,), True)
    """
    resp = K if isinstance(K, ControllerStack) else ControllerStack.of(K)
    w = mu_grid() if omega is None else np.sort(np.asarray(omega, float))
    out = _zero_exclusion(resp, _speed(speed), w, n_minima, method, slow=False)
    out["omega"] = w
    return out


def zero_exclusion_margin(K, speed=None, omega=None) -> dict:
    r"""Exact real stability margin of the box by zero exclusion.

    The smallest scaling α of the box at which some perturbation puts a
    closed-loop pole on the imaginary axis: min over ω ≥ 0 of the least
    ‖δ‖∞ solving q(jω, δ) = 0, together with
    α = 1/c, where the pitch inertia I_yy − M_q̇ f2 vanishes and closed-loop
    poles leave through infinity.  Because δ enters q affinely this is the
    exact real μ of the rank-one LFT (1/α(ω) = μ(M(jω))), and a lower bound of
    every μ upper bound.

    Here q is the return difference 1 + G K times the perturbed denominator,

    .. math::

        q(j\omega, \delta) = j\omega\big((1 + c\,\delta_2)(j\omega)^2 + a_1 j\omega
        + a_0 (1 + r_3 \delta_3)\big) - U b\,(1 + r_1 \delta_1)\,K(j\omega),

    with the printed coefficients b, a1, a0 of eq. 9 (see
    :mod:`auvlib.uncertain.uncertainty`); each frequency is a small linear programme
    in δ.

    α(ω) is evaluated on the grid; its three smallest local minima are refined between their
    grid neighbours by Brent's method (:func:`auvlib.control.peak.maximise` of −α; the dips
    of α(ω) are narrower than the grid).  :func:`zero_exclusion_margins` is the same for
    many controllers at once.

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    speed : float, optional
        Forward speed U (m/s); default the design speed.
    omega : array_like, optional
        Frequency grid (rad/s); default :func:`~auvlib.uncertain.mu.mu_grid`.

    Returns
    -------
    dict
        ``scale`` (α*), ``frequency`` (ω* in rad/s, ``inf`` for the inertia limit),
        ``delta`` (normalised destabilising direction at α*), ``factors``,
        ``alpha_at_zero`` (= 1/r1: the fin effectiveness vanishes and the
        slow pole reaches s = 0; NaN if the grid has no ω = 0),
        ``slow_pole_scale`` / ``slow_pole_frequency`` (the smallest α for ω up to
        ``SLOW_BAND`` of this module, where the slow closed-loop pole crosses),
        ``alpha_infinity``, and the per-frequency ``omega``, ``alpha`` arrays.

    Raises
    ------
    ParameterError
        For a bad controller or speed.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import zero_exclusion_margin
    >>> res = zero_exclusion_margin(hinf_design_for(paper_parameters()))
    >>> res["scale"], round(res["frequency"])  # α* and ω* (rad/s)
    (4.34, 22)
    >>> res["alpha_at_zero"]  # 1/r1: the fin moment M_δs vanishes
    5.0
    """
    Km = _controller(K)
    U = _speed(speed)
    w = mu_grid() if omega is None else np.sort(np.asarray(omega, float))
    r = _zero_exclusion(_OneController(Km), U, w, 3, "brent", slow=True)
    alpha, d_star = r["alpha"][0], r["delta"][0]
    box = uncertainty_box()
    return {
        "scale": float(r["scale"][0]),
        "frequency": float(r["frequency"][0]),
        "delta": [float(x) for x in d_star],
        "factors": _fdict(box.to_factors(d_star)),
        "alpha_at_zero": float(alpha[0]) if w[0] == 0.0 else math.nan,
        "slow_pole_scale": float(r["slow_pole_scale"][0]),
        "slow_pole_frequency": float(r["slow_pole_frequency"][0]),
        "alpha_infinity": float(r["alpha_infinity"]),
        "omega": w,
        "alpha": alpha,
    }


def _speed(speed) -> float:
    return check_speed(design_speed() if speed is None else speed)


def _fdict(f) -> dict:
    return {k: float(v) for k, v in zip(PARAMETER_NAMES, np.asarray(f, float), strict=True)}


def spectral_abscissa(K, factors, speed=None) -> np.ndarray:
    """Largest real part of the closed-loop poles for each perturbation.

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    factors : array_like
        Perturbations, shape (3,) or (N, 3) (factors, not normalised).
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    numpy.ndarray
        Shape (N,), in 1/s; negative for a stable loop.

    Raises
    ------
    ParameterError
        For a bad controller, factors or speed.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import spectral_abscissa, vertex_factors
    >>> sa = spectral_abscissa(hinf_design_for(paper_parameters()), vertex_factors())
    >>> sa.shape, bool(sa.max() < 0)
    ((8,), True)
    """
    b = closed_loop_batch(_controller(K), np.atleast_2d(factors), _speed(speed))
    return np.max(batch_poles(b.A).real, axis=1)


def unstable_certificate(K, factors, speed=None) -> np.ndarray:
    """Whether instability is proven, for each perturbation.

    True if some closed-loop eigenvalue λ has real part > 1e-9·(1 + ``|λ|``), or if
    det(−A_cl) < 0 (the characteristic polynomial has a negative constant
    coefficient, hence a real positive root — exact also when that root is
    tiny, as for the slow pole near s = 0).

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    factors : array_like
        Perturbations, shape (3,) or (N, 3).
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    numpy.ndarray of bool
        Shape (N,).

    Raises
    ------
    ParameterError
        For a bad controller, factors or speed.

    Examples
    --------
    A reversed fin (factor −0.1 on M_δs) is certainly unstable:

    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import unstable_certificate
    >>> unstable_certificate(
    ...     hinf_design_for(paper_parameters()), [[1.0, 1.0, 1.0], [-0.1, 1.0, 1.0]]
    ... ).tolist()
    [False, True]
    """
    b = closed_loop_batch(_controller(K), np.atleast_2d(factors), _speed(speed))
    lam = batch_poles(b.A)
    big = np.any(lam.real > 1e-9 * (1.0 + np.abs(lam)), axis=1)
    sign, _ = np.linalg.slogdet(-b.A)
    return big | (sign < 0)


#: Upper end (rad/s) of the low-frequency band of the slow closed-loop pole.
SLOW_BAND = 1e-2
