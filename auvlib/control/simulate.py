"""Time-domain simulation of the depth loop with fin saturation and disturbances.

The plant and the controller are each discretised exactly for piecewise-constant
inputs (zero-order hold) at step ``dt``; the fin command is clipped between
them, so the loop is the physical one: controller → fin limit → vehicle.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as la

from ..base.model import depth_plane_ss


def _zoh(A, B, dt):
    n, m = A.shape[0], B.shape[1]
    M = np.zeros((n + m, n + m))
    M[:n, :n], M[:n, n:] = A, B
    E = la.expm(M * dt)
    return E[:n, :n], E[:n, n:]


def simulate_loop(
    K,
    t_final: float = 30.0,
    dt: float = 2e-4,
    reference=1.0,
    input_disturbance=0.0,
    fin_limit: float | None = None,
    plant_ss=None,
):
    """Simulate the loop u = sat(K (r − z)) + d on the depth-plane model.

    The controller samples the error every ``dt`` and holds its output (zero-order
    hold), so ``dt`` must be well below the time constant of the controller's fastest
    pole (about 1 ms for the H∞ design at 1.005 γ_opt); the default is 0.2 ms.

    Parameters
    ----------
    K : control.StateSpace
        Controller (u = K e, e = r − z).
    t_final : float, optional
        Horizon (s).
    dt : float, optional
        Step (s).
    reference : float or callable, optional
        Depth reference r (m), constant or a function of time.
    input_disturbance : float or callable, optional
        Fin-angle disturbance d (rad) added after the limiter (e.g. a trim
        error), constant or a function of time.
    fin_limit : float, optional
        Stern-plane limit (rad); ``None`` for an unlimited fin.
    plant_ss : control.StateSpace, optional
        Model with outputs ``[z, θ]``; default :func:`~auvlib.base.model.depth_plane_ss`.

    Returns
    -------
    dict
        ``t`` (s), ``z`` (m), ``theta`` (rad), ``u`` (fin angle actually applied, rad),
        ``u_command`` (controller output before the limit, rad).

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.control import hinf_design, simulate_loop
    >>> limit = np.radians(25.0)
    >>> s = simulate_loop(hinf_design().K, t_final=2.0, fin_limit=limit)
    >>> (
    ...     s["t"].shape,
    ...     bool(np.max(np.abs(s["u"])) <= limit),
    ...     bool(np.max(np.abs(s["u_command"])) > limit),
    ... )
    ((10001,), True, True)
    """
    Gp = depth_plane_ss() if plant_ss is None else plant_ss
    A, B, C = (np.asarray(M, float) for M in (Gp.A, Gp.B, Gp.C))
    Ak, Bk, Ck, Dk = (np.atleast_2d(np.asarray(M, float)) for M in (K.A, K.B, K.C, K.D))
    Pd, Gd = _zoh(A, B, dt)
    Kd, Hd = _zoh(Ak, Bk, dt) if Ak.size else (np.zeros((0, 0)), np.zeros((0, 1)))
    n = int(round(t_final / dt)) + 1
    t = np.arange(n) * dt
    r = np.array([reference(x) for x in t]) if callable(reference) else np.full(n, float(reference))
    d = (
        np.array([input_disturbance(x) for x in t])
        if callable(input_disturbance)
        else np.full(n, float(input_disturbance))
    )
    if fin_limit is None and Ak.size:
        return _simulate_linear(t, r, d, Pd, Gd, C, Kd, Hd, Ck, Dk)
    x = np.zeros(A.shape[0])
    xk = np.zeros(Ak.shape[0])
    out = np.empty((4, n))
    for k in range(n):
        z, th = C @ x
        e = r[k] - z
        uc = float(Ck[0] @ xk + Dk[0, 0] * e) if Ak.size else float(Dk[0, 0] * e)
        u = uc if fin_limit is None else min(max(uc, -fin_limit), fin_limit)
        u += d[k]
        out[:, k] = (z, th, u, uc)
        x = Pd @ x + Gd[:, 0] * u
        if Ak.size:
            xk = Kd @ xk + Hd[:, 0] * e
    return {"t": t, "z": out[0], "theta": out[1], "u": out[2], "u_command": out[3]}


def _simulate_linear(t, r, d, Pd, Gd, C, Kd, Hd, Ck, Dk):
    """The same recursion without a fin limit, as one linear map of the stacked state.

    X = [x; x_K] evolves as X⁺ = F X + w_k with the inputs' contribution w_k computed for all
    steps at once, so each step is one matrix-vector product (about four times faster than
    the saturating loop; the two agree to rounding).
    """
    c0 = C[0:1]
    ng, nk = Pd.shape[0], Kd.shape[0]
    F = np.block([[Pd - Gd @ Dk @ c0, Gd @ Ck], [-Hd @ c0, Kd]])
    g_r = np.concatenate([Gd @ Dk, Hd])[:, 0]
    g_d = np.concatenate([Gd[:, 0], np.zeros(nk)])
    W = np.outer(r, g_r) + np.outer(d, g_d)
    X = np.empty((t.size, ng + nk))
    x = np.zeros(ng + nk)
    for k in range(t.size):
        X[k] = x
        x = F @ x + W[k]
    z, th = X[:, :ng] @ C[0], X[:, :ng] @ C[1]
    uc = X[:, ng:] @ Ck[0] + Dk[0, 0] * (r - z)
    return {"t": t, "z": z, "theta": th, "u": uc + d, "u_command": uc}
