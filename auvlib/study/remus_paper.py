"""The REMUS 100 against the paper's plant: poles, zeros, fin moment and the erratum's evidence.

What only this study needs of the vehicle model (:mod:`auvlib.vehicle.remus`): the
comparison of the REMUS linearisation with eq. 9 (the chapter Beyond the paper) and the
numbers behind the fin-moment erratum (:func:`mdelta_evidence`).
"""

from __future__ import annotations

import math

import numpy as np

from ..base.digits import shown
from ..vehicle.depth_run import hard_over_bound
from ..vehicle.remus import Remus100, _check_fin_limit, remus_params
from ..vehicle.remus_linear import depth_tf, linearise, steady_pitch

__all__ = ["compare_with_paper_plant", "mdelta_evidence"]


def _fmt_roots(r) -> str:
    r = np.asarray(r, complex)
    scale = max(1.0, float(np.abs(r).max())) if r.size else 1.0
    r = np.where(np.abs(r) < 1e-9 * scale, 0.0, r)  # the integrator comes out as ±1e-15
    r = sorted(r, key=lambda x: (x.real, abs(x.imag)))
    out, skip = [], False
    for i, x in enumerate(r):
        if skip:
            skip = False
            continue
        if abs(x.imag) < 1e-9:
            out.append(f"{x.real:.3g}")
        else:
            out.append(f"{x.real:.3g} ± {abs(x.imag):.3g}j")
            skip = i + 1 < len(r) and abs(r[i + 1] - x.conjugate()) < 1e-6 * max(1.0, abs(x))
    return ", ".join(out) if out else "none"


def _static_pitch_per_fin(veh: Remus100) -> float:
    """dθ/dδs of the linearised steady state (rad/rad); with heave: w = −Z_δ U δ/Z_uw."""
    c = veh._c
    zw, zd, mw, bg, md = c[4], c[9], c[11], c[15], c[16]
    return (mw * (-zd / zw) + md) / bg


def compare_with_paper_plant(speeds=(1.0, 1.5, 2.0, 2.5), fin_limit_deg: float = 15.0, step: float = 10.0):
    """REMUS 100 (Prestero's coefficients) against the paper's plant (eq. 7/9) at the same speeds.

    For each U: the fin effectiveness (q̇ per rad of fin at trim: the B entry of
    eq. 7 for the paper; for the REMUS the q̇ row of
    :func:`~auvlib.vehicle.remus_linear.linearise`'s B), the static pitch per fin and
    dive rate per fin (the DC gain of s·z/δs), the poles and zeros of z/δs, the steady
    pitch reachable with the fin at its limit (θ_max(U); the paper's model is linear, so
    its value is the DC gain times the limit) and, for the REMUS, the hard-over bound
    (:func:`~auvlib.vehicle.depth_run.hard_over_bound`) of a ``step`` change.

    Parameters
    ----------
    speeds : sequence of float
        Forward speeds (m/s).
    fin_limit_deg : float
        Fin limit (deg) for θ_max and the hard-over bound.
    step : float
        Depth change (m) of the hard-over bound.

    Returns
    -------
    pandas.DataFrame
        One row per speed, default integer index; headers with units. Poles and zeros
        are strings of three significant digits (an integrator shows as ``0``).

    Raises
    ------
    auvlib.base.errors.ParameterError
        A speed that is not a positive number of m/s, or a fin limit outside (0, 90]
        degrees.

    Examples
    --------
    >>> from auvlib.study import compare_with_paper_plant
    >>> t = compare_with_paper_plant(speeds=(1.0, 2.0))
    >>> t["U (m/s)"].tolist(), t.shape[1]
    ([1.0, 2.0], 14)
    >>> row = t.iloc[0]
    >>> (
    ...     float(row["paper B = q̇/δs (1/s² per rad)"]),
    ...     round(float(row["REMUS q̇/δs (1/s² per rad)"]), 2),
    ... )
    (-4.16, -0.71)
    >>> row["paper poles of z/δs (1/s)"], row["paper zeros of z/δs (1/s)"]
    ('-0.41 ± 0.722j, 0', 'none')
    """
    import control as ct
    import pandas as pd

    from ..base.model import depth_plane_ss, depth_plant, pitch_tf

    lim = _check_fin_limit(fin_limit_deg)
    rows = []
    paper_theta = float(ct.dcgain(pitch_tf()))  # rad/rad, the same at every U
    for U in speeds:
        veh = Remus100(speed=U, fin_limit_deg=lim)
        lin = linearise(veh)
        G = depth_tf(veh)
        Gp = depth_plant(veh.speed)
        k_pitch = _static_pitch_per_fin(veh)
        w_per = -veh._c[9] / veh._c[4]
        th_max = steady_pitch(veh)
        rows.append(
            {
                "U (m/s)": veh.speed,
                "REMUS q̇/δs (1/s² per rad)": float(lin.B[1, 0]),
                "paper B = q̇/δs (1/s² per rad)": float(depth_plane_ss(None, veh.speed).B[0, 0]),
                "REMUS θ/δs static (deg/deg)": k_pitch,
                "paper θ/δs static (deg/deg)": paper_theta,
                "REMUS dive rate (m/s per deg of fin)": math.radians(-veh.speed * k_pitch + w_per),
                "paper dive rate (m/s per deg of fin)": math.radians(-veh.speed * paper_theta),
                f"REMUS θ_max, {lim:g}° fin (deg)": math.degrees(abs(th_max)),
                f"paper θ_max, {lim:g}° fin (deg)": abs(paper_theta) * lim,
                "REMUS poles of z/δs (1/s)": _fmt_roots(ct.poles(G)),
                "REMUS zeros of z/δs (1/s)": _fmt_roots(ct.zeros(G)),
                "paper poles of z/δs (1/s)": _fmt_roots(ct.poles(Gp)),
                "paper zeros of z/δs (1/s)": _fmt_roots(ct.zeros(Gp)),
                f"REMUS hard-over bound, {step:g} m (s)": hard_over_bound(veh, step),
            }
        )
    return pd.DataFrame(rows)


def _speed_for_pitch(theta_deg: float, fin_limit_deg: float) -> float:
    """Speed (m/s) at which the REMUS holds ``theta_deg`` of steady pitch with the fin at its limit."""
    from scipy.optimize import brentq

    def f(U):
        th = steady_pitch(U, fin_limit_deg=fin_limit_deg)
        return (90.0 if math.isnan(th) else math.degrees(abs(th))) - theta_deg

    return float(brentq(f, 0.05, 1.5, xtol=1e-6))


def mdelta_evidence(fin_limit_deg: float = 15.0) -> dict:
    """What a REMUS 100 says about the paper's M_δs: Table 1's −3.46 or eq. 7's B = −4.16 (M_δs = −34.6)?

    The paper's model has B = M_δs/(I_yy − M_q̇) (eq. 6, :func:`~auvlib.base.model.depth_plane_ss`);
    Prestero's fin moment is M_δs = M_uuδs U² with M_uuδs = −6.15 kg/rad.  All
    numbers are computed from ``data/`` (the paper's side from
    :func:`~auvlib.study.errata.erratum_fin_moment` and
    :func:`~auvlib.study.errata.erratum_speed`).

    Parameters
    ----------
    fin_limit_deg : float
        Fin limit (deg) of the steady-pitch comparisons.

    Returns
    -------
    dict
        ``Mdelta_table1`` (−3.46), ``B_eq7`` (−4.16), ``Mdelta_eq7`` (B·(I_yy − M_q̇)),
        ``inertia`` (I_yy − M_q̇), ``Muuds``; the REMUS at 1 m/s: ``Mdelta_remus_1ms``,
        ``B_remus_1ms`` (eq. 6's formula) and ``B_remus_1ms_coupled`` (with the heave
        coupling of the mass matrix, :func:`~auvlib.vehicle.remus_linear.linearise`);
        ``ratio_eq7_to_remus`` and ``ratio_remus_to_table1`` (at 1 m/s); ``U_for_table1``
        and ``U_for_eq7`` (the speeds at which M_uuδs U² equals the two values);
        ``U_eq7_A23`` (1.54, eq. 7's own speed) with ``Mdelta_remus_at_U_eq7``,
        ``B_remus_at_U_eq7`` and ``Muuds_U4_at_U_eq7`` (M_uuδs U⁴, the U² applied twice);
        ``Muwa`` (Prestero's Munk-moment coefficient) and ``Munk_from_added_mass``
        (−(Z_ẇ − X_u̇)); the steady pitch with the fin at ``fin_limit_deg`` for Table 1
        (``theta_max_table1_deg``, M_δs/M_θ with the printed values), eq. 7
        (``theta_max_eq7_deg``, linear), the REMUS fin moment alone against z_G W
        (``theta_max_remus_fin_only_deg``) and the full nonlinear REMUS
        (``theta_max_remus_deg``), and ``U_remus_holds_table1_pitch``; ``Mtheta_table1``
        vs ``Mtheta_remus`` (−z_G W); ``fin_limit_deg``; ``verdict``, a sentence built
        from these numbers.

    Raises
    ------
    auvlib.base.errors.ParameterError
        A fin limit outside (0, 90] degrees.

    Examples
    --------
    >>> from auvlib.study import mdelta_evidence
    >>> e = mdelta_evidence()
    >>> e["Mdelta_table1"], e["B_eq7"], e["Muuds"]
    (-3.46, -4.16, -6.15)
    >>> round(e["ratio_eq7_to_remus"], 1), round(e["U_for_eq7"], 2)
    (5.6, 2.37)
    >>> e["verdict"].startswith("At 1 m/s a REMUS 100 has $M_{")
    True
    """
    import control as ct

    from ..base.model import pitch_tf
    from ..base.params import table1_params
    from ..study.errata import erratum_fin_moment, erratum_speed

    e = erratum_fin_moment()
    p = remus_params()
    inertia = p.pitch_inertia
    lim = math.radians(_check_fin_limit(fin_limit_deg))
    veh1 = Remus100(speed=1.0, fin_limit_deg=fin_limit_deg)
    md1 = p.Muuds * 1.0**2
    u_eq7 = erratum_speed()["U_implied_by_eq7"]
    t1 = table1_params(corrected=False)
    th_t1 = math.degrees(abs(t1.Mdelta / t1.Mtheta) * lim)  # eq. 8's DC gain with Table 1 as printed
    th_eq7 = math.degrees(abs(float(ct.dcgain(pitch_tf()))) * lim)  # eq. 9 as printed
    th_fin = math.degrees(math.asin(min(1.0, abs(p.Muuds) * lim / (p.zG * p.W))))
    th_remus = math.degrees(abs(steady_pitch(veh1)))
    md_u4 = p.Muuds * u_eq7**4
    out = {
        "Mdelta_table1": e["Mdelta_printed"],
        "B_eq7": e["B_eq7"],
        "Mdelta_eq7": e["Mdelta_implied_by_eq7"],
        "inertia": inertia,
        "Muuds": p.Muuds,
        "Mdelta_remus_1ms": md1,
        "B_remus_1ms": md1 / inertia,
        "B_remus_1ms_coupled": float(linearise(veh1).B[1, 0]),
        "ratio_eq7_to_remus": e["Mdelta_implied_by_eq7"] / md1,
        "ratio_remus_to_table1": md1 / e["Mdelta_printed"],
        "U_for_table1": math.sqrt(e["Mdelta_printed"] / p.Muuds),
        "U_for_eq7": math.sqrt(e["Mdelta_implied_by_eq7"] / p.Muuds),
        "U_eq7_A23": u_eq7,
        "Mdelta_remus_at_U_eq7": p.Muuds * u_eq7**2,
        "B_remus_at_U_eq7": p.Muuds * u_eq7**2 / inertia,
        "Muuds_U4_at_U_eq7": md_u4,
        "Muwa": p.Muwa,
        "Munk_from_added_mass": -(p.Zwdot - p.Xudot),
        "theta_max_table1_deg": th_t1,
        "theta_max_eq7_deg": th_eq7,
        "theta_max_remus_fin_only_deg": th_fin,
        "theta_max_remus_deg": th_remus,
        "U_remus_holds_table1_pitch": _speed_for_pitch(th_t1, fin_limit_deg),
        "Mtheta_table1": t1.Mtheta,
        "Mtheta_remus": p.Mtheta,
        "fin_limit_deg": float(fin_limit_deg),
    }
    # the numbers the chapter's table also shows are printed with the table's digits (shown)
    out["verdict"] = (
        f"At 1 m/s a REMUS 100 has $M_{{\\delta_s}}$ = {shown(md1)} N m/rad "
        f"(B = {shown(out['B_remus_1ms_coupled'])} 1/s² with the heave coupling), "
        f"{out['ratio_remus_to_table1']:.2g}× Table 1's {out['Mdelta_table1']:g} and "
        f"1/{shown(out['ratio_eq7_to_remus'])} of the {shown(out['Mdelta_eq7'])} that eq. 7 needs: neither is "
        f"the REMUS value. Table 1 and eq. 7 differ by a factor {out['Mdelta_eq7'] / out['Mdelta_table1']:.4g}, "
        f"so one is a decimal slip of the other. Of the two magnitudes only {shown(abs(out['Mdelta_eq7']))} "
        "coincides with numbers of Prestero's "
        f"($M_{{uu\\delta_s}} U^4$ at eq. 7's U = {u_eq7:g} m/s is {shown(md_u4)}; the "
        f"Munk coefficient $M_{{uwa}}$ is {shown(p.Muwa)}), and eq. 7 and eq. 9 agree with each other, so the likelier "
        f"slip is Table 1's (the study's erratum stands). Either way the paper's fin is "
        f"{shown(out['ratio_eq7_to_remus'])}× a REMUS 100's at 1 m/s, and Table 1's printed values give "
        f"{shown(th_t1)}° of steady pitch with a {fin_limit_deg:g}° fin where the REMUS holds "
        f"{shown(th_remus)}° (it holds {shown(th_t1)}° at {out['U_remus_holds_table1_pitch']:.2g} m/s)."
    )
    return out
