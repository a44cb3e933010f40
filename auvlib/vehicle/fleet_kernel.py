"""The compiled kernels of :mod:`auvlib.vehicle.fleet`: the REMUS 100 depth plane and its autopilots.

Eight vehicles run in lockstep in each chunk.

The arithmetic follows the one-by-one run operation by operation (see the notes of
:mod:`auvlib.vehicle.fleet` for why the small matrix products copy OpenBLAS's order);
the vehicle's RK4 step, :func:`_rk4` on the right-hand side :func:`_rhs`, is the one the
one-by-one run itself takes.
Nothing here checks its input: :func:`auvlib.vehicle.fleet.simulate_fleet` does.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from .fleet_blas import _dot_lanes, _fma, _gemv_lanes, _pairwise_sum

#: Largest number of recorded samples per trajectory array (N × samples), about 0.4 GB each.
_MAX_RECORD = 5.0e7

# autopilot kinds of the kernel
_STUDY, _PID = 0, 1

# float parameters of the study autopilot (index into the kernel's `p`)
_S_PITCH_LIMIT, _S_FIN_LIMIT, _S_HAS_RATE, _S_DU, _S_KQ, _S_FF, _S_HAS_PRL, _S_DTH = range(8)
_S_TRAJ, _S_TOFF, _S_TA, _S_TDT, _S_HAS_ZONE, _S_ZONE, _S_SPEED, _S_ZCLOSE = range(8, 16)
_S_ZRATE_N, _S_ZRATE_T, _S_ZRATE_SPEED = range(16, 19)
# float parameters of the PID autopilot
_P_KZ, _P_KZI, _P_KP, _P_KD, _P_KI, _P_TT, _P_PLIM, _P_FLIM, _P_HAS_RATE, _P_DU, _P_DT = range(11)
# integer description of a DiscreteController (index into `io`/`ii`)
_C_N, _C_COLS, _C_NB, _C_SLOW, _C_ZONE, _C_HAS_L = range(6)

# vehicles per chunk, run in lockstep: one run alone is a chain of dependent operations (latency
# bound); eight independent chains keep the processor busy (measured 1.3x faster than one by one)
_LANES = 8


# --------------------------------------------------------------------------- compiled arithmetic


# --------------------------------------------------------------------------- equations of motion
#
# The one right-hand side of the REMUS 100 (Remus100.derivatives, the one-by-one stepper of
# remus._make_stepper and the kernels below all call these two).  They live in this file, not
# in remus.py, because numba's cache is invalidated only by a change to the file of the cached
# function: a kernel cached here that inlined equations written in another file would go on
# running the old ones after they were edited.  Both are inlined where they are called (numba's
# inline="always"): the row of coefficients a kernel passes is then a plain load, with no view
# to reference-count at every step.


@njit(cache=True, inline="always")
def _rhs(c, w, q, th, d, md):
    """(ẇ, q̇, ż, θ̇) of the REMUS 100 depth plane (the equations of :mod:`auvlib.vehicle.remus`).

    Heave force Z and pitch moment M of Prestero's depth-plane equations, then
    ``[ẇ, q̇] = A⁻¹ [Z, M]`` with the inverse of the mass matrix ``A = [[m − Z_ẇ, −Z_q̇],
    [−M_ẇ, I_yy − M_q̇]]``, ż = w cos θ − U sin θ and θ̇ = q: the heave and pitch rows of
    the paper's eq. (4) with u = U, v = p = r = 0, x_G = 0, whose linear three-state
    reduction without heave is the paper's eq. (5)–(6).  Plain float arithmetic in a fixed
    order and without fused multiply-adds, so that the one-by-one and the batched runs
    agree bit for bit.

    Parameters
    ----------
    c : numpy.ndarray
        The 18 coefficients of :meth:`auvlib.vehicle.remus.Remus100._coefficients` as a
        float64 array: ``A⁻¹`` (4, row by row), Z_uw U, (Z_uq + m) U, Z_ww, Z_qq, m z_G,
        Z_uuδs U², W − B, M_uw U, M_uq U, M_ww, M_qq, z_G W, M_uuδs U², U.
    w, q, th, d, md : float
        w, q, θ, δs and M_d as :meth:`~auvlib.vehicle.remus.Remus100.derivatives` takes them
        (ż does not depend on the depth z).

    Returns
    -------
    tuple of float
        ``(ẇ, q̇, ż, θ̇)``, the derivatives of :meth:`~auvlib.vehicle.remus.Remus100.derivatives`.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.vehicle.remus import Remus100
    >>> veh = Remus100(1.0)
    >>> _rhs(np.array(veh._c), 0.1, 0.0, 0.0, 0.0, 0.0) == veh.derivatives(
    ...     0.1, 0.0, 20.0, 0.0, 0.0
    ... )
    True
    """
    s, co = math.sin(th), math.cos(th)
    # Z_uw U w + (Z_uq + m) U q + Z_ww w|w| + Z_qq q|q| + m z_G q² + Z_uuδs U² δs + (W − B) cos θ
    Z = c[4] * w + c[5] * q + c[6] * w * abs(w) + c[7] * q * abs(q) + c[8] * q * q + c[9] * d + c[10] * co
    # M_uw U w + M_uq U q + M_ww w|w| + M_qq q|q| − m z_G w q − z_G W sin θ + (M_uuδs U² δs + M_d)
    M = c[11] * w + c[12] * q + c[13] * w * abs(w) + c[14] * q * abs(q) - c[8] * w * q - c[15] * s + (c[16] * d + md)
    return c[0] * Z + c[1] * M, c[2] * Z + c[3] * M, w * co - c[17] * s, q


@njit(cache=True, inline="always")
def _rk4(c, dt, w, q, z, th, d, md):
    """One classical RK4 step of (w, q, z, θ) over ``dt`` with the fin ``d`` and the moment ``md`` held.

    The step of :func:`auvlib.vehicle.depth_run.simulate_depth_change` (called from Python
    through :func:`auvlib.vehicle.remus._make_stepper`) and of the fleet kernels, four
    evaluations of :func:`_rhs`.

    Parameters
    ----------
    c : numpy.ndarray
        The 18 coefficients (see :func:`_rhs`).
    dt : float
        Step (s).
    w, q, z, th : float
        State at the start of the step.
    d, md : float
        Fin angle (rad) and pitch moment (N m) over the step.

    Returns
    -------
    tuple of float
        ``(w, q, z, θ)`` at the end of the step.
    """
    h2, h6 = 0.5 * dt, dt / 6.0
    k1w, k1q, k1z, k1t = _rhs(c, w, q, th, d, md)
    k2w, k2q, k2z, k2t = _rhs(c, w + h2 * k1w, q + h2 * k1q, th + h2 * k1t, d, md)
    k3w, k3q, k3z, k3t = _rhs(c, w + h2 * k2w, q + h2 * k2q, th + h2 * k2t, d, md)
    k4w, k4q, k4z, k4t = _rhs(c, w + dt * k3w, q + dt * k3q, th + dt * k3t, d, md)
    return (
        w + h6 * (k1w + 2.0 * (k2w + k3w) + k4w),
        q + h6 * (k1q + 2.0 * (k2q + k3q) + k4q),
        z + h6 * (k1z + 2.0 * (k2z + k3z) + k4z),
        th + h6 * (k1t + 2.0 * (k2t + k3t) + k4t),
    )


@njit(cache=True)
def _servo(delta, cmd, lim, alpha, dmax):
    """The servo of simulate_depth_change: clip, exact first-order lag, rate limit, clip."""
    c = lim if cmd > lim else (-lim if cmd < -lim else cmd)
    move = (c - delta) * alpha
    move = dmax if move > dmax else (-dmax if move < -dmax else move)
    d_new = delta + move
    return lim if d_new > lim else (-lim if d_new < -lim else d_new)


@njit(cache=True)
def _clip(x, lim):
    return lim if x > lim else (-lim if x < -lim else x)


@njit(cache=True)
def _rate(us, u_prev, du):
    """min(max(us, u_prev − du), u_prev + du) with Python's min/max (the first argument wins ties, NaN)."""
    lo = u_prev - du
    m = lo if lo > us else us
    hi = u_prev + du
    return hi if hi < m else m


@njit(cache=True)
def _reset_lane(ln, z0, w, q, th, z, delta, cmd, tr, thp, up, iz, ith, ez, eth, XYo, XYi):
    """Trim state for lane ``ln`` once its run has ended, so that it goes on computing harmless numbers."""
    w[ln] = q[ln] = th[ln] = delta[ln] = cmd[ln] = 0.0
    z[ln] = tr[ln] = z0
    thp[ln] = up[ln] = iz[ln] = ith[ln] = ez[ln] = eth[ln] = 0.0
    for j in range(XYo.shape[0]):
        XYo[j, ln] = 0.0
    for j in range(XYi.shape[0]):
        XYi[j, ln] = 0.0


@njit(cache=True)
def _run_chunk(c0, kind, p, outer, inner, veh, rs, ri, rec, out_f, out_i):
    """Vehicles c0 … c0 + _LANES − 1: simulate_depth_change with the autopilot's step inlined, metrics on the fly.

    The lanes run in lockstep, each stage of a time step as a loop over the lanes: the
    runs are independent, so the processor overlaps their long chains of dependent
    operations (one run alone is latency bound).  Every lane performs exactly the
    operations of its one-by-one run.  A lane whose run
    ends early (diverged) keeps its metrics and goes on from trim, unrecorded; lanes past
    the last vehicle repeat the chunk's first vehicle and are not stored.

    It is the one function of auvlib longer than 80 lines of code (about 200), on
    purpose: the stages of a time step (reference, outer and inner controller, fin
    servo, RK4 of :func:`_rhs`, metrics) share some forty per-lane arrays, and every lane
    must perform the operations of its one-by-one run in the same order
    (``tests/test_fleet.py`` compares the two). Kept in one loop nest, that order can be
    read against :func:`auvlib.vehicle.depth_run.simulate_depth_change` in one place.
    """
    Mo, Go, ko, io, cdo, Lo = outer
    Mi, Gi, ki, ii, cdi, Li = inner
    C, lim_v, alpha_v, dmax_v, thr_v = veh
    rec_z, rec_th, rec_d = rec
    z0, ref, dt, dist, z_bound, sgn, band, pitch_bound = rs[0], rs[1], rs[2], rs[3], rs[4], rs[5], rs[6], rs[7]
    n, k_dist, every = ri[0], ri[1], ri[2]
    nl = _LANES
    nv = min(nl, C.shape[0] - c0)
    recording = rec_z.shape[1] > 0

    cf = np.empty((nl, 18))
    lim, alpha, dmax, thr = np.empty(nl), np.empty(nl), np.empty(nl), np.empty(nl)
    for ln in range(nl):
        v = c0 + ln if ln < nv else c0
        for j in range(18):
            cf[ln, j] = C[v, j]
        lim[ln], alpha[ln], dmax[ln], thr[ln] = lim_v[v], alpha_v[v], dmax_v[v], thr_v[v]

    # vehicle and autopilot state after reset(z0, 0)
    w, q, th, delta = np.zeros(nl), np.zeros(nl), np.zeros(nl), np.zeros(nl)
    z = np.full(nl, z0)
    no, ni = io[_C_N], ii[_C_N]
    XYo, XYi = np.zeros((Go.shape[0], nl)), np.zeros((Gi.shape[0], nl))
    Xo, Xi = np.zeros((max(no, 1), nl)), np.zeros((max(ni, 1), nl))
    tr = np.full(nl, z0)  # ReferenceTrajectory.r
    thp, up = np.zeros(nl), np.zeros(nl)  # previous pitch reference and fin command
    iz, ith, ez, eth = np.zeros(nl), np.zeros(nl), np.zeros(nl), np.zeros(nl)  # PID integrators, last errors
    zm, thm, qm = np.empty(nl), np.empty(nl), np.empty(nl)
    th_ff, th_fb, th_ref, u_in, damp = np.empty(nl), np.empty(nl), np.empty(nl), np.empty(nl), np.empty(nl)
    ua_o, ua_i, cmd, d_new = np.empty(nl), np.empty(nl), np.zeros(nl), np.empty(nl)
    hold = np.zeros(nl, dtype=np.bool_)
    no_hold = np.zeros(nl, dtype=np.bool_)
    # the last window of measured depths of the integrator zone's closing test (CascadeAutopilot.step)
    n_zr = int(p[_S_ZRATE_N]) if kind == _STUDY else 0
    depths = np.full((max(n_zr, 1), nl), z0)
    k_zr = 0
    z_rate = np.zeros(nl)
    held_for = np.zeros(nl, dtype=np.int64)

    # metrics
    W = max(1, (n + 1) // 10)
    ring = np.empty((W, nl))
    max_fin, max_dfin, max_pitch = np.zeros(nl), np.zeros(nl), np.zeros(nl)
    max_over = np.full(nl, -np.inf)
    n_at_lim = np.zeros(nl, dtype=np.int64)
    n_at_lim_after = np.zeros(nl, dtype=np.int64)  # at the fin limit after the first entry into the band
    in_band_once = np.zeros(nl, dtype=np.bool_)
    last_out = np.full(nl, -1, dtype=np.int64)
    m = np.zeros(nl, dtype=np.int64)
    e_end, d_prev = np.zeros(nl), np.zeros(nl)
    alive = np.ones(nl, dtype=np.bool_)
    diverged = np.zeros(nl, dtype=np.bool_)
    kr = 0  # row of the ring buffer for sample k

    for k in range(n + 1):
        for ln in range(nl):
            # measurements as simulate_depth_change passes them (with zero noise: x + 0.0)
            zm[ln], thm[ln], qm[ln] = z[ln] + 0.0, th[ln] + 0.0, q[ln] + 0.0
        if kind == _STUDY:
            mode = p[_S_TRAJ]
            if n_zr:
                for ln in range(nl):
                    z_old = depths[k_zr, ln]
                    depths[k_zr, ln] = zm[ln]
                    z_rate[ln] = (zm[ln] - z_old) / p[_S_ZRATE_T]
                k_zr = k_zr + 1 if k_zr + 1 < n_zr else 0
            for ln in range(nl):
                if mode == 2.0:
                    r0 = tr[ln]
                    r = ref - _clip(ref - r0, p[_S_TOFF])
                    r += p[_S_TA] * (ref - r)
                    tr[ln] = r
                    v = (r - r0) / p[_S_TDT]
                elif mode == 1.0:
                    tr[ln] = ref
                    r, v = ref, 0.0
                else:
                    r, v = ref, 0.0
                th_ff[ln] = p[_S_FF] * v
                e_r = r - zm[ln]
                XYo[no, ln] = e_r
                hold[ln] = False
                if p[_S_HAS_ZONE] != 0.0 and not abs(e_r) <= p[_S_ZONE]:
                    closing = -math.copysign(1.0, e_r) * p[_S_SPEED] * math.sin(thm[ln])
                    hold[ln] = closing > p[_S_ZCLOSE]
                if not hold[ln]:
                    held_for[ln] = 0
                else:
                    held_for[ln] += 1
                    if n_zr and held_for[ln] > n_zr:
                        hold[ln] = math.copysign(1.0, e_r) * z_rate[ln] > p[_S_ZRATE_SPEED]
            _dot_lanes(Go, XYo, th_fb)
            for ln in range(nl):
                t_r = _clip(th_ff[ln] + th_fb[ln], p[_S_PITCH_LIMIT])
                if p[_S_HAS_PRL] != 0.0:
                    t_r = _rate(t_r, thp[ln], p[_S_DTH])
                thp[ln] = th_ref[ln] = t_r
                ua_o[ln] = t_r - th_ff[ln]
            _update_lanes(Mo, XYo, Xo, ko, io, cdo, Lo, th_fb, ua_o, hold)
            for ln in range(nl):
                damp[ln] = p[_S_KQ] * qm[ln]
                XYi[ni, ln] = th_ref[ln] - thm[ln]
            _dot_lanes(Gi, XYi, u_in)
            for ln in range(nl):
                us = _clip(u_in[ln] + damp[ln], p[_S_FIN_LIMIT])
                if p[_S_HAS_RATE] != 0.0:
                    us = _rate(us, up[ln], p[_S_DU])
                ua_i[ln] = us - damp[ln]
                up[ln] = cmd[ln] = us
            _update_lanes(Mi, XYi, Xi, ki, ii, cdi, Li, u_in, ua_i, no_hold)
        else:
            pdt = p[_P_DT]
            for ln in range(nl):
                e = ref - zm[ln]
                vz = p[_P_KZ] * e + p[_P_KZI] * iz[ln]
                vs = _clip(vz, p[_P_PLIM])
                et = thm[ln] - -vs
                u = p[_P_KP] * et + p[_P_KD] * qm[ln] + p[_P_KI] * ith[ln]
                us = _clip(u, p[_P_FLIM])
                if p[_P_HAS_RATE] != 0.0:
                    us = _rate(us, up[ln], p[_P_DU])
                ez0 = e if k == 0 else ez[ln]
                et0 = et if k == 0 else eth[ln]
                if p[_P_KZI] != 0.0 and not (vs != vz and (vz - vs) * e > 0):  # conditional integration
                    iz[ln] += 0.5 * pdt * (e + ez0)
                if p[_P_KI] != 0.0:
                    ith[ln] += 0.5 * pdt * (et + et0) + pdt * (us - u) / (p[_P_KI] * p[_P_TT])
                ez[ln], eth[ln] = e, et
                up[ln] = cmd[ln] = us

        # the recorded sample k: (z, θ, δ) and the metrics of step_metrics on it
        rec_now = recording and k % every == 0
        for ln in range(nl):
            if not alive[ln]:
                continue
            m[ln] = k + 1
            if rec_now and ln < nv:
                j = k // every
                rec_z[c0 + ln, j], rec_th[c0 + ln, j], rec_d[c0 + ln, j] = z[ln], th[ln], delta[ln]
            a = abs(delta[ln])
            if a > max_fin[ln]:
                max_fin[ln] = a
            at_limit = a >= thr[ln]
            if at_limit:
                n_at_lim[ln] += 1
            if k > 0:
                a = abs(delta[ln] - d_prev[ln])
                if a > max_dfin[ln]:
                    max_dfin[ln] = a
            d_prev[ln] = delta[ln]
            a = abs(th[ln])
            if a > max_pitch[ln]:
                max_pitch[ln] = a
            a = sgn * (z[ln] - ref)
            if a > max_over[ln]:
                max_over[ln] = a
            e = ref - z[ln]
            e_end[ln] = e
            if abs(e) > band:
                last_out[ln] = k
            else:
                in_band_once[ln] = True
            if at_limit and in_band_once[ln]:
                n_at_lim_after[ln] += 1
            ring[kr, ln] = e
        kr = kr + 1 if kr + 1 < W else 0

        for ln in range(nl):
            if not math.isfinite(cmd[ln]):
                if alive[ln]:
                    alive[ln], diverged[ln] = False, True
                _reset_lane(ln, z0, w, q, th, z, delta, cmd, tr, thp, up, iz, ith, ez, eth, XYo, XYi)
        if k == n:
            break
        md = dist if k >= k_dist else 0.0
        for ln in range(nl):
            d_new[ln] = _servo(delta[ln], cmd[ln], lim[ln], alpha[ln], dmax[ln])
        for ln in range(nl):
            w[ln], q[ln], z[ln], th[ln] = _rk4(
                cf[ln], dt, w[ln], q[ln], z[ln], th[ln], 0.5 * (delta[ln] + d_new[ln]), md
            )
            delta[ln] = d_new[ln]
        for ln in range(nl):
            # NaN fails every comparison, so this also catches non-finite states
            if not (
                abs(th[ln]) < pitch_bound and abs(z[ln] - ref) < z_bound and abs(w[ln]) < 100.0 and abs(q[ln]) < 100.0
            ):
                if alive[ln]:
                    alive[ln], diverged[ln] = False, True
                _reset_lane(ln, z0, w, q, th, z, delta, cmd, tr, thp, up, iz, ith, ez, eth, XYo, XYi)

    win = np.empty(W)
    for ln in range(nv):
        i = c0 + ln
        # mean of the last max(1, m // 10) recorded errors, summed as numpy's mean
        ml = m[ln]
        nw = max(1, ml // 10)
        for j in range(nw):
            win[j] = ring[(ml - nw + j) % W, ln]
        out_f[i, 0] = max_fin[ln]
        out_f[i, 1] = max_dfin[ln]
        out_f[i, 2] = max_pitch[ln]
        out_f[i, 3] = e_end[ln]
        out_f[i, 4] = _pairwise_sum(win, nw) / nw
        out_f[i, 5] = max_over[ln]
        if diverged[ln] or last_out[ln] == ml - 1:
            out_f[i, 6] = np.inf
        elif last_out[ln] < 0:
            out_f[i, 6] = 0.0
        else:
            out_f[i, 6] = (last_out[ln] + 1) * dt
        out_i[i, 0] = n_at_lim[ln]
        out_i[i, 1] = ml
        out_i[i, 2] = 1 if diverged[ln] else 0
        out_i[i, 3] = n_at_lim_after[ln]


@njit(cache=True, parallel=True)
def _run_fleet(kind, p, outer, inner, veh, rs, ri, rec, out_f, out_i):
    # chunks of _LANES vehicles are independent: one per iteration, its time loop inside
    for c in prange((veh[0].shape[0] + _LANES - 1) // _LANES):
        _run_chunk(c * _LANES, kind, p, outer, inner, veh, rs, ri, rec, out_f, out_i)


@njit(cache=True, parallel=True)
def _hard_over_fleet(veh, n_v, step, dt, band, max_pitch, out):
    """remus._hard_over for each vehicle (fin hard over from t = 0, first entry into the 2 % band)."""
    C, lim_v, alpha_v, dmax_v = veh
    sgn = 1.0 if step > 0 else -1.0
    for i in prange(C.shape[0]):
        lim, alpha, dmax = lim_v[i], alpha_v[i], dmax_v[i]
        cmd = math.copysign(lim, step)
        w = q = th = z = delta = 0.0
        e_prev = sgn * (step - z)
        res = np.inf
        for k in range(n_v[i]):
            d_new = _servo(delta, cmd, lim, alpha, dmax)
            w, q, z, th = _rk4(C[i], dt, w, q, z, th, 0.5 * (delta + d_new), 0.0)
            delta = d_new
            e = sgn * (step - z)  # distance still to go
            if e <= band:
                res = (k + (e_prev - band) / (e_prev - e)) * dt
                break
            if not abs(th) < max_pitch:
                # hard over loops the vehicle; no descent is faster than a vertical dive, so hold θ = ∓90°
                th, q = math.copysign(max_pitch, th), 0.0
            e_prev = e
        out[i] = res


@njit(cache=True)
def _update_lanes(M, XY, X, kinds, ci, cds, Lg, u_out, u_applied, hold_slow):
    """DiscreteController.update on every lane: advance [x; y] one sample, conditional (or observer) anti-windup."""
    n = ci[_C_N]
    if n == 0:
        return
    _gemv_lanes(M, XY, X, kinds, ci[_C_NB])
    k = ci[_C_SLOW]
    nz = ci[_C_ZONE]
    for ln in range(X.shape[1]):
        excess = u_out[ln] - u_applied[ln]
        if hold_slow[ln] and nz:
            for j in range(nz):
                X[j, ln] = XY[j, ln]
        if excess != 0.0 and k and ci[_C_HAS_L] == 0:
            push = 0.0
            for j in range(k):
                push = _fma(cds[j], X[j, ln] - XY[j, ln], push)
            if push * excess > 0.0:  # the slow part would drive the output further into the limit
                for j in range(k):
                    X[j, ln] = XY[j, ln]
        if excess != 0.0 and ci[_C_HAS_L]:
            for j in range(n):
                X[j, ln] = X[j, ln] - Lg[j] * excess
        for j in range(n):
            XY[j, ln] = X[j, ln]
