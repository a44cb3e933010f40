"""Block diagrams of the paper, drawn with Matplotlib patches and arrows.

* :func:`lft_diagram` — Fig. 1, the linear fractional interconnection of the
  generalised plant P (nominal plant G with the weights), the controller K
  and the structured uncertainty Δ = diag(Δ1, …, Δn).
* :func:`one_dof_loop_diagram` — Fig. 2, the one-degree-of-freedom loop with
  input and output disturbances d_i, d_o, measurement noise n_o, reference r,
  controller C and plant G, with the signals e, u, y used in eq. 15.
* :func:`autopilot_structure_diagram` — the study's autopilot for the REMUS 100 (chapter
  Beyond the paper): reference filter, depth loop, pitch-reference limit, pitch loop,
  pitch-rate damper, servo and vehicle, with the anti-windup.

The paper's figures are not reproduced pixel for pixel (they are not in the
text we have); these are drawn from the description in Sections 3 and 5.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from auvlib.book import one_dof_loop_diagram
>>> fig = one_dof_loop_diagram()
>>> fig.axes[0].get_title()
'Fig. 2: closed-loop control system with disturbances (one degree of freedom)'
>>> plt.close(fig)
"""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.patches import Circle, FancyArrowPatch, FancyBboxPatch

_LW = 1.4
_FS = 11


def _new(figsize, xlim, ylim):
    fig, ax = plt.subplots(figsize=figsize, layout="constrained")
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


def _block(ax, x, y, w, h, label, sub=None, color="#dbe9f6"):
    """Rectangle centred at (x, y) with a label (and an optional smaller second line)."""
    ax.add_patch(
        FancyBboxPatch(
            (x - w / 2, y - h / 2), w, h, boxstyle="round,pad=0.02,rounding_size=0.08", fc=color, ec="k", lw=_LW
        )
    )
    if sub:
        ax.text(x, y + 0.14 * h, label, ha="center", va="center", fontsize=_FS + 2)
        ax.text(x, y - 0.22 * h, sub, ha="center", va="center", fontsize=_FS - 2)
    else:
        ax.text(x, y, label, ha="center", va="center", fontsize=_FS + 2)


def _junction(ax, x, y, r=0.18):
    ax.add_patch(Circle((x, y), r, fc="white", ec="k", lw=_LW))


def _path(ax, pts, arrow=True):
    """Polyline through ``pts`` with an arrow head on the last segment."""
    xs, ys = zip(*pts, strict=True)
    if len(pts) > 2:
        ax.plot(xs[:-1], ys[:-1], "k-", lw=_LW, solid_capstyle="butt")
    ax.add_patch(
        FancyArrowPatch(
            pts[-2],
            pts[-1],
            arrowstyle="-|>" if arrow else "-",
            mutation_scale=12,
            lw=_LW,
            color="k",
            shrinkA=0,
            shrinkB=0,
        )
    )


def _label(ax, x, y, text, ha="center", va="bottom", fs=_FS):
    ax.text(x, y, text, ha=ha, va=va, fontsize=fs)


def lft_diagram(figsize=(6.0, 4.2)):
    """Fig. 1: the P–K–Δ linear fractional interconnection.

    P is the generalised plant (the nominal plant G with the weights); the
    uncertainty Δ closes the upper loop (z_Δ → w_Δ), the controller K the
    lower loop (y → u). The performance channel w → z is what eq. 12 measures.

    Parameters
    ----------
    figsize : (float, float)
        Figure size in inches.

    Returns
    -------
    matplotlib.figure.Figure
        One axes without frame, with equal aspect.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import lft_diagram
    >>> fig = lft_diagram()
    >>> len(fig.axes), fig.axes[0].get_title()
    (1, 'Fig. 1: linear fractional model of an uncertain system')
    >>> plt.close(fig)
    """
    fig, ax = _new(figsize, (-4.6, 4.6), (-3.4, 3.4))
    pw, ph = 3.0, 2.4
    _block(ax, 0, 0, pw, ph, "$P$", "generalised plant\n(nominal $G$ + weights)")
    _block(ax, 0, 2.45, 2.2, 0.9, r"$\Delta$", r"diag$(\Delta_1, \dots, \Delta_n)$", color="#f6e0db")
    _block(ax, 0, -2.45, 2.2, 0.9, "$K$", "controller", color="#dff0d8")
    xl, xr = -pw / 2, pw / 2
    yt, yb = 0.75, -0.75
    # signals flow right to left through P, left to right through Δ and K
    _path(ax, [(xl, yt), (-2.6, yt), (-2.6, 2.45), (-1.1, 2.45)])
    _label(ax, -2.1, yt + 0.05, r"$z_\Delta$")
    _path(ax, [(1.1, 2.45), (2.6, 2.45), (2.6, yt), (xr, yt)])
    _label(ax, 2.1, yt + 0.05, r"$w_\Delta$")
    _path(ax, [(xl, yb), (-2.6, yb), (-2.6, -2.45), (-1.1, -2.45)])
    _label(ax, -2.1, yb + 0.05, "$y$")
    _path(ax, [(1.1, -2.45), (2.6, -2.45), (2.6, yb), (xr, yb)])
    _label(ax, 2.1, yb + 0.05, "$u$")
    _path(ax, [(4.4, 0), (xr, 0)])
    _label(ax, 3.5, 0.07, "$w$ (exogenous:\nreference, disturbances)", fs=_FS - 2)
    _path(ax, [(xl, 0), (-4.4, 0)])
    _label(ax, -3.5, 0.07, "$z$ (weighted\nerrors)", fs=_FS - 2)
    ax.set_title("Fig. 1: linear fractional model of an uncertain system", fontsize=_FS)
    return fig


def one_dof_loop_diagram(figsize=(7.0, 2.9)):
    """Fig. 2: one-degree-of-freedom loop with disturbances and noise.

    e = r − y_m, u = C e, y = G (u + d_i) + d_o, y_m = y + n_o. With
    d_i = d_o = n_o = 0 this is the loop of eq. 15 (e = r − y, u = C e).

    Parameters
    ----------
    figsize : (float, float)
        Figure size in inches.

    Returns
    -------
    matplotlib.figure.Figure
        One axes without frame, with equal aspect.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import one_dof_loop_diagram
    >>> fig = one_dof_loop_diagram(figsize=(7.0, 2.9))
    >>> len(fig.axes)
    1
    >>> plt.close(fig)
    """
    fig, ax = _new(figsize, (-0.3, 10.6), (-2.45, 1.75))
    y0 = 0.0
    s1, s2, s3, s4 = (1.3, y0), (4.6, y0), (7.6, y0), (7.6, -1.6)
    for s in (s1, s2, s3, s4):
        _junction(ax, *s)
    _block(ax, 3.0, y0, 1.4, 0.9, "$C(s)$", color="#dff0d8")
    _block(ax, 6.1, y0, 1.4, 0.9, "$G(s)$")
    r = 0.18
    _path(ax, [(0.0, y0), (s1[0] - r, y0)])
    _label(ax, 0.45, y0 + 0.08, "$r$")
    _label(ax, s1[0] - 0.42, y0 + 0.16, "+", fs=_FS - 1)
    _path(ax, [(s1[0] + r, y0), (2.3, y0)])
    _label(ax, 1.85, y0 + 0.08, "$e$")
    _path(ax, [(3.7, y0), (s2[0] - r, y0)])
    _label(ax, 4.05, y0 + 0.08, "$u$")
    _path(ax, [(s2[0], 1.3), (s2[0], y0 + r)])
    _label(ax, s2[0] + 0.12, 1.0, "$d_i$", ha="left", va="center")
    _path(ax, [(s2[0] + r, y0), (5.4, y0)])
    _path(ax, [(6.8, y0), (s3[0] - r, y0)])
    _path(ax, [(s3[0], 1.3), (s3[0], y0 + r)])
    _label(ax, s3[0] + 0.12, 1.0, "$d_o$", ha="left", va="center")
    _path(ax, [(s3[0] + r, y0), (10.3, y0)])
    _label(ax, 9.9, y0 + 0.08, "$y$")
    # measurement: y_m = y + n_o, fed back with a minus sign
    ax.plot([9.0], [y0], "ko", ms=4)
    _path(ax, [(9.0, y0), (9.0, s4[1]), (s4[0] + r, s4[1])])
    _path(ax, [(s4[0], -2.35), (s4[0], s4[1] - r)])
    _label(ax, s4[0] + 0.12, -2.15, "$n_o$", ha="left", va="center")
    _path(ax, [(s4[0] - r, s4[1]), (s1[0], s4[1]), (s1[0], y0 - r)])
    _label(ax, 4.5, s4[1] + 0.08, "$y_m = y + n_o$")
    _label(ax, s1[0] - 0.3, y0 - 0.55, "−", fs=_FS + 1)
    ax.set_title("Fig. 2: closed-loop control system with disturbances (one degree of freedom)", fontsize=_FS)
    return fig


def autopilot_structure_diagram(fin_limit_deg: float | None = None, figsize=(9.6, 3.9)):
    """The study autopilot: a cascade of two H∞ loops on a pitch-rate damper.

    The depth reference passes a first-order filter that is first brought to within an
    offset of the reference; the depth loop K_z turns the depth error into a pitch
    reference, which is limited; the pitch loop K_θ turns the pitch error into a fin
    command, to which the rate damper adds k_q q; the servo lags, rate-limits and limits
    the fin. While the fin (or the pitch reference) is limited and would be pushed further,
    the slow modes of K_θ (or K_z) are held: the anti-windup.

    Parameters
    ----------
    fin_limit_deg : float, optional
        The stern plane's travel written on the servo (default ``fin_limit_deg`` of
        ``data/autopilot.json``).
    figsize : (float, float)
        Figure size in inches.

    Returns
    -------
    matplotlib.figure.Figure
        One axes without frame, with equal aspect.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import autopilot_structure_diagram
    >>> fig = autopilot_structure_diagram()
    >>> fig.axes[0].get_title()
    'The study autopilot: two H∞ loops in cascade on a pitch-rate damper'
    >>> plt.close(fig)
    """
    if fin_limit_deg is None:
        from ..vehicle.specification import autopilot_data

        fin_limit_deg = float(autopilot_data()["fin_limit_deg"])
    fig, ax = _new(figsize, (-0.2, 17.4), (-3.2, 2.3))
    r = 0.18
    j1, j2, j3 = (3.1, 0.0), (8.1, 0.0), (11.4, 0.0)
    for j in (j1, j2, j3):
        _junction(ax, *j)
    _block(ax, 1.45, 0.0, 1.9, 1.0, "$F(s)$", "reference filter", color="#f5f5f5")
    _block(ax, 4.75, 0.0, 2.0, 1.0, "$K_z(s)$", "depth loop, H∞", color="#dff0d8")
    _block(ax, 6.7, 0.0, 1.2, 1.0, "limit", "$\\theta_\\mathrm{ref}$", color="#f5f5f5")
    _block(ax, 9.75, 0.0, 2.0, 1.0, "$K_\\theta(s)$", "pitch loop, H∞", color="#dff0d8")
    _block(ax, 13.05, 0.0, 2.0, 1.0, "servo", f"lag, rate, ±{fin_limit_deg:g}°", color="#f5f5f5")
    _block(ax, 15.65, 0.0, 2.0, 1.0, "vehicle", "REMUS 100")
    _block(ax, 11.4, -1.45, 1.0, 0.7, "$k_q$", color="#dff0d8")
    _path(ax, [(-0.1, 0.0), (0.5, 0.0)])
    _label(ax, 0.15, 0.08, "$r$")
    _path(ax, [(2.4, 0.0), (j1[0] - r, 0.0)])
    _label(ax, 2.7, 0.08, "$r_f$")
    _path(ax, [(j1[0] + r, 0.0), (3.75, 0.0)])
    _path(ax, [(5.75, 0.0), (6.1, 0.0)])
    _path(ax, [(7.3, 0.0), (j2[0] - r, 0.0)])
    _path(ax, [(j2[0] + r, 0.0), (8.75, 0.0)])
    _path(ax, [(10.75, 0.0), (j3[0] - r, 0.0)])
    _path(ax, [(j3[0] + r, 0.0), (12.05, 0.0)])
    _label(ax, 11.8, 0.08, "$\\delta_c$")
    _path(ax, [(14.05, 0.0), (14.65, 0.0)])
    _label(ax, 14.35, 0.08, "$\\delta_s$")
    # the measurements fed back: q to the rate damper, θ to the pitch loop, z to the depth loop
    out = 16.65
    ax.plot([out, 17.1], [0.0, 0.0], "k-", lw=_LW)
    ax.plot([17.1, 17.1], [0.0, -2.85], "k-", lw=_LW)
    _label(ax, 16.75, 0.62, "$z, \\theta, q$", ha="left")
    _path(ax, [(17.1, -1.45), (11.9, -1.45)])
    _path(ax, [(11.4, -1.1), (j3[0], -r)])
    _label(ax, 14.5, -1.4, "$q$")
    _path(ax, [(17.1, -2.15), (j2[0], -2.15), (j2[0], -r)])
    _label(ax, 14.5, -2.1, "$\\theta$")
    _path(ax, [(17.1, -2.85), (j1[0], -2.85), (j1[0], -r)])
    _label(ax, 14.5, -2.8, "$z$")
    for j in (j1, j2):
        _label(ax, j[0] - 0.3, -0.62, "−", fs=_FS + 1)
    _label(ax, j3[0] + 0.22, -0.55, "+", fs=_FS - 1)
    # anti-windup: the limits hold the slow modes of the loops upstream
    ax.plot([13.05, 13.05, 4.75], [0.5, 1.55, 1.55], color="0.35", ls="--", lw=1.1)
    ax.plot([6.7, 6.7], [0.5, 1.55], color="0.35", ls="--", lw=1.1)
    for x in (4.75, 9.75):
        ax.add_patch(
            FancyArrowPatch((x, 1.55), (x, 0.52), arrowstyle="-|>", mutation_scale=10, lw=1.1, color="0.35", ls="--")
        )
    _label(ax, 8.9, 1.65, "anti-windup: slow modes held while a limit is active", fs=_FS - 2)
    ax.set_title("The study autopilot: two H∞ loops in cascade on a pitch-rate damper", fontsize=_FS)
    return fig


__all__ = ["autopilot_structure_diagram", "lft_diagram", "one_dof_loop_diagram"]
