"""Tables of the autopilots of the chapter Beyond the paper: what each is made of.

The study autopilot's weights, levels, gains and limits come from its design at each speed
(:func:`auvlib.vehicle.hinf_autopilot.study_design`, built from ``data/autopilot.json``); the
PID baseline's gains from :func:`auvlib.vehicle.pid_design.pid_gains`. Weights are typeset as
transfer functions in s, with the coefficients the design uses at that speed.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..base.digits import shown

__all__ = ["better_design_table", "pid_gain_table", "study_autopilot_table", "tf_math"]


def _poly_math(c) -> str:
    c = np.trim_zeros(np.asarray(c, float), "f")
    n = c.size - 1
    terms = []
    for k, a in enumerate(c):
        p = n - k
        if a == 0.0:
            continue
        mag = f"{abs(a):.3g}"
        if "e" in mag:
            m, e = mag.split("e")
            mag = f"{m}\\cdot 10^{{{int(e)}}}"
        power = "" if p == 0 else ("s" if p == 1 else f"s^{p}")
        coef = "" if (mag == "1" and p > 0) else mag
        terms.append(("-" if a < 0 else "+", f"{coef}{power}"))
    if not terms:
        return "0"
    text = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    return text + "".join(f" {sign} {t}" for sign, t in terms[1:])


def tf_math(tf) -> str:
    r"""A SISO transfer function as inline LaTeX, coefficients to three digits.

    Parameters
    ----------
    tf : control.TransferFunction
        SISO, continuous time.

    Returns
    -------
    str
        ``$\dfrac{num}{den}$`` (``$num$`` for a denominator 1).

    Examples
    --------
    >>> import control as ct
    >>> from auvlib.book import tf_math
    >>> tf_math(ct.tf([0.5, 0.3], [1, 3e-4]))
    '$\\dfrac{0.5s + 0.3}{s + 0.0003}$'
    >>> tf_math(ct.tf([2.0], [1.0]))
    '$2$'
    """
    num, den = np.asarray(tf.num[0][0], float), np.asarray(tf.den[0][0], float)
    scale = den[np.nonzero(den)[0][0]]
    num, den = num / scale, den / scale
    if den.size == 1 or np.all(den[:-1] == 0):
        return f"${_poly_math(num / den[-1])}$"
    return f"$\\dfrac{{{_poly_math(num)}}}{{{_poly_math(den)}}}$"


def better_design_table(designs: dict) -> pd.DataFrame:
    """The study's designs on the paper's plant side by side: weights, extra channel, level, order.

    Parameters
    ----------
    designs : dict
        ``{name: Design}``, e.g. :func:`auvlib.study.better.better_design` and
        :func:`auvlib.study.better.disturbance_design`. A design with a fin-disturbance
        channel (an input ``d`` of ``P``) gets that channel's weight and the
        reference prefilter of ``data/better_weights.json``.

    Returns
    -------
    pandas.DataFrame
        ``Quantity`` and one column per design: W1, W2, W3 (typeset), the bound on ``|S|`` at high
        frequency (``1/|W1(j∞)|``), the fin-disturbance weight and the prefilter (— without the
        channel), γ_opt, γ and the controller order.

    Examples
    --------
    >>> from auvlib.book import better_design_table
    >>> from auvlib.study import better_design
    >>> t = better_design_table({"fin-aware": better_design()})
    >>> t["Quantity"].tolist()[:3]
    ['$W_1$', '$W_2$', '$W_3$']
    >>> t.loc[t["Quantity"] == "reference prefilter", "fin-aware"].tolist()
    ['—']
    """
    from ..study.better import disturbance_settings

    extra = disturbance_settings()
    cols = {}
    for name, d in designs.items():
        W1 = d.weights.W1
        num, den = np.asarray(W1.num[0][0], float), np.asarray(W1.den[0][0], float)
        # W1 is biproper here, so its high-frequency gain is the ratio of leading coefficients
        hf = num[0] / den[0] if num.size == den.size else math.inf
        channel = "d" in d.P.input_labels
        tau = extra["prefilter_time_constant"]
        cols[name] = [
            tf_math(d.weights.W1),
            tf_math(d.weights.W2),
            tf_math(d.weights.W3),
            shown(1.0 / abs(hf), "fast") if math.isfinite(hf) and hf != 0 else "none",
            shown(extra["input_disturbance"], "fast") if channel else "—",
            f"$\\dfrac{{1}}{{{shown(tau, 'fast')}s + 1}}$" if channel else "—",
            f"{shown(d.gamma_opt)}, {shown(d.gamma)}",
            str(d.K.nstates),
        ]
    quantities = [
        "$W_1$",
        "$W_2$",
        "$W_3$",
        "$\\lvert S\\rvert$ bound at high frequency",
        "fin-disturbance weight",
        "reference prefilter",
        "$\\gamma_\\mathrm{opt}$, $\\gamma$",
        "controller order",
    ]
    return pd.DataFrame({"Quantity": quantities, **cols})


def study_autopilot_table(speeds=(1.0, 2.5)) -> pd.DataFrame:
    """The study autopilot at each speed: weights, levels, gains, limits and filter.

    Parameters
    ----------
    speeds : sequence of float
        Speeds (m/s) of the designs shown, one column each.

    Returns
    -------
    pandas.DataFrame
        ``Part``, ``Quantity`` and one column ``U = … m/s`` per speed: the pitch loop's and
        the depth loop's weights W1, W2, W3 (typeset), γ_opt and γ and the controller order
        of each loop, the rate-damper gain k_q, the pitch-reference limit, the reference
        filter's time constant and offset and the servo's lag.

    Examples
    --------
    >>> from auvlib.book import study_autopilot_table
    >>> t = study_autopilot_table(speeds=(1.0,))
    >>> t.columns.tolist()
    ['Part', 'Quantity', 'U = 1 m/s']
    >>> t.loc[t["Quantity"] == "$k_q$ (rad of fin per rad/s)", "U = 1 m/s"].tolist()
    ['3.000']
    """
    from ..vehicle.hinf_autopilot import study_design

    designs = [study_design(float(U)) for U in speeds]
    rows = []
    for part, loop in (("pitch loop $K_\\theta$", "inner"), ("depth loop $K_z$", "outer")):
        for w in ("W1", "W2", "W3"):
            rows.append((part, f"${w[0]}_{w[1]}$", [tf_math(getattr(getattr(d, loop).weights, w)) for d in designs]))
        rows.append(
            (
                part,
                "$\\gamma_\\mathrm{opt}$, $\\gamma$",
                [f"{shown(getattr(d, loop).gamma_opt)}, {shown(getattr(d, loop).gamma)}" for d in designs],
            )
        )
        rows.append((part, "controller order", [str(getattr(d, loop).K.nstates) for d in designs]))
    rows += [
        ("rate damper", "$k_q$ (rad of fin per rad/s)", [shown(d.kq) for d in designs]),
        ("limits", "pitch reference (°)", [shown(math.degrees(d.pitch_limit), "fast") for d in designs]),
        ("reference filter", "time constant (s)", [shown(d.trajectory_tau) for d in designs]),
        ("reference filter", "offset (m)", [shown(d.trajectory_offset) for d in designs]),
        ("servo", "lag (s)", [shown(d.servo_tau) for d in designs]),
    ]
    cols = [f"U = {U:g} m/s" for U in speeds]
    return pd.DataFrame([(p, q, *v) for p, q, v in rows], columns=["Part", "Quantity", *cols])


def pid_gain_table(speeds=(1.0, 2.5)) -> pd.DataFrame:
    r"""The PID baseline's gains at each speed (successive loop closure).

    Parameters
    ----------
    speeds : sequence of float
        Speeds (m/s), one column each.

    Returns
    -------
    pandas.DataFrame
        ``Gain`` (with its law and unit) and one column ``U = … m/s`` per speed: the pitch
        loop's :math:`k_p, k_i, k_d` (δ = k_p θ_e + k_d q + k_i ∫θ_e), the depth loop's
        :math:`k_z, k_{zi}` (θ_ref = −sat(k_z e + k_{zi} ∫e)), the pitch-reference limit and
        the anti-windup tracking time.

    Examples
    --------
    >>> from auvlib.book import pid_gain_table
    >>> t = pid_gain_table(speeds=(1.0, 2.0))
    >>> t.iloc[3].tolist()
    ['$k_z$ (rad of pitch per m)', '0.3000', '0.1500']
    """
    from ..vehicle.pid_design import pid_gains

    gains = [pid_gains(float(U)) for U in speeds]
    rows = [
        ("$k_p$ (rad of fin per rad)", [shown(g.kp) for g in gains]),
        ("$k_i$ (rad of fin per rad s)", [shown(g.ki) for g in gains]),
        ("$k_d$ (rad of fin per rad/s)", [shown(g.kd) for g in gains]),
        ("$k_z$ (rad of pitch per m)", [shown(g.kz) for g in gains]),
        ("$k_{zi}$ (rad of pitch per m s)", [shown(g.kzi) for g in gains]),
        ("pitch reference limit (°)", [shown(math.degrees(g.pitch_limit)) for g in gains]),
        ("anti-windup tracking time (s)", [shown(g.tracking_time) for g in gains]),
    ]
    cols = [f"U = {U:g} m/s" for U in speeds]
    return pd.DataFrame([(q, *v) for q, v in rows], columns=["Gain", *cols])
