"""Figures of the study (paper Figs 3–11 and the extra ones), drawn from ``auvlib`` results.

Each function takes the objects to plot, draws on a new figure and returns it, so
chapters stay one call per figure.

Conventions (all figures):

* **Size and sharpness.** Figures are at most :data:`FIG_WIDTH` inches wide at
  ``figure.dpi`` = :data:`DISPLAY_DPI`, i.e. at most 680 CSS pixels: the content
  column of the book is 688 px wide at a 1280-px viewport, so a figure is shown at
  its own size, never scaled down.  In a Jupyter kernel the inline backend is
  switched to the ``retina`` format (:func:`use_retina`): the PNG is rendered at
  2 × ``figure.dpi`` and carries ``width``/``height`` metadata of half its pixel
  size, which MyST-NB writes into the ``<img>`` tag — same displayed size, twice
  the pixels.  ``savefig`` uses 200 dpi.
* **Legends** are outside the axes (below the figure, or below each panel), so
  they never cover a curve or a limit line.
* **Magnitudes** (Figs 6–8) are absolute gains on log–log axes with the unit gain
  drawn; only the modelling chapter's Bode plot is in dB.
* **Step responses** (Figs 4, 5, 9–11) show the first :data:`ZOOM` seconds
  beside the full 30 s; fin angles are in degrees on a linear axis with the
  stern-plane limit drawn, unless the command exceeds ten times the limit (the
  paper's unbounded designs), where the axis is symmetric-log with linear range
  ±limit.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

#: Largest figure width (in) at :data:`DISPLAY_DPI`: 660 px, about 680 px with the 0.1-in pad of a
#: tight bounding box, within the 688-px content column of the book at a 1280-px viewport.
FIG_WIDTH = 6.6
#: ``figure.dpi``: inches to CSS pixels of the displayed figure.
DISPLAY_DPI = 100
#: Pixels rendered per displayed pixel (retina PNGs, ``savefig.dpi``).
RENDER_SCALE = 2
#: Default zoomed time window (s) of the step figures.
ZOOM = 5.0
#: A fin panel switches to a symmetric-log axis above this multiple of the fin limit.
SYMLOG_ABOVE = 10.0

_RC = {
    "figure.dpi": DISPLAY_DPI,
    "savefig.dpi": DISPLAY_DPI * RENDER_SCALE,
    "figure.figsize": (FIG_WIDTH, 3.6),
    "figure.constrained_layout.use": True,
    "font.size": 9.5,
    "axes.titlesize": 9.5,
    "axes.labelsize": 9.5,
    "xtick.labelsize": 8.5,
    "ytick.labelsize": 8.5,
    "legend.fontsize": 8.5,
    "figure.titlesize": 10.5,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.framealpha": 0.9,
}


def use_retina(shell=None) -> bool:
    """Make the IPython display of a Matplotlib figure a 2× PNG with half-size width metadata.

    ``shell`` defaults to the running IPython shell; nothing happens (and ``False``
    is returned) outside IPython.  The PNG has ``figure.dpi`` × 2 pixels per inch
    and ``{"width": w/2, "height": h/2}`` metadata, which MyST-NB copies to the
    ``<img>`` element, so the figure keeps its displayed size.
    """
    if shell is None:
        try:
            from IPython import get_ipython
        except ImportError:  # pragma: no cover - IPython is a dependency of the book
            return False
        shell = get_ipython()
    if shell is None or not hasattr(shell, "display_formatter"):
        return False
    from IPython.core.pylabtools import select_figure_formats

    try:
        from matplotlib_inline.backend_inline import InlineBackend

        kwargs = dict(InlineBackend.instance().print_figure_kwargs)
    except ImportError:  # pragma: no cover
        kwargs = {"bbox_inches": "tight"}
    select_figure_formats(shell, {"retina"}, **kwargs)
    return True


def _style():
    """Apply the figure style (rcParams) and the retina display format; called by every figure function."""
    plt.rcParams.update(_RC)
    use_retina()


_style()


def _figure(nrows=1, ncols=1, height=3.4, width=FIG_WIDTH, **kw):
    _style()
    return plt.subplots(nrows, ncols, figsize=(min(width, FIG_WIDTH), height), layout="constrained", **kw)


def _unique_handles(axes):
    handles, labels = [], []
    for ax in np.atleast_1d(axes).ravel():
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab and not lab.startswith("_") and lab not in labels:
                handles.append(h)
                labels.append(lab)
    return handles, labels


def _legend_below(fig, axes, ncols=None, **kw):
    """One legend for ``axes`` below the figure (constrained layout makes room; it covers no data)."""
    handles, labels = _unique_handles(axes)
    if not handles:
        return None
    if ncols is None:
        longest = max(len(s) for s in labels)
        ncols = max(1, min(len(labels), 3 if longest <= 28 else 2 if longest <= 45 else 1))
    return fig.legend(handles, labels, loc="outside lower center", ncols=ncols, **kw)


def _fin_limit_deg(fin_limit, limit_deg):
    """(limit in degrees, applied?) from an applied limit in rad or a reference limit in degrees."""
    if fin_limit is not None:
        return float(np.degrees(fin_limit)), True
    if limit_deg is None:
        from ..base.params import study_defaults

        limit_deg = float(study_defaults()["fin_limit_deg"])
    return float(limit_deg), False


def _fin_axes(axes, u_deg, limit_deg: float, applied: bool):
    """Fin-angle axes: limit lines, linear unless the command exceeds :data:`SYMLOG_ABOVE` × the limit.

    Returns ``"linear"`` or ``"symlog"``.
    """
    lo = min(float(np.min(u)) for u in u_deg)
    hi = max(float(np.max(u)) for u in u_deg)
    peak = max(abs(lo), abs(hi))
    label = f"fin limit ±{limit_deg:g}°" + (" (applied)" if applied else " (not applied in this loop)")
    for ax in axes:
        for sgn in (1, -1):
            ax.axhline(sgn * limit_deg, color="C3", ls="--", lw=1.0, label=label if sgn > 0 else None, zorder=1.5)
    if peak <= SYMLOG_ABOVE * limit_deg:
        top = 1.15 * max(hi, limit_deg)
        bottom = 1.15 * min(lo, -limit_deg)
        for ax in axes:
            ax.set_ylim(bottom, top)
            ax.set_ylabel("fin angle δs (deg)")
        return "linear"
    from matplotlib.ticker import FixedLocator, NullLocator

    # the first labelled decade at least ~0.8 decade above the limit, so that its label clears "±limit"
    k_lo = math.ceil(math.log10(6.0 * limit_deg))
    k_hi = math.ceil(math.log10(peak))
    decades = list(range(k_lo, k_hi + 1))
    if len(decades) > 3:  # at most three labelled decades per sign, the largest included
        decades = decades[::-1][::2][::-1]
    ticks = [0.0, limit_deg, -limit_deg]
    for k in decades:
        for sgn in (1, -1):
            v = sgn * 10.0**k
            if (sgn > 0 and hi > limit_deg) or (sgn < 0 and lo < -limit_deg) or abs(v) <= 10 * limit_deg:
                ticks.append(v)
    ticks = sorted(set(ticks))

    def fmt(v):
        if v == 0 or abs(v) == limit_deg:
            return f"{v:+g}".replace("-", "−") if v else "0"
        k = round(math.log10(abs(v)))
        return ("−" if v < 0 else "") + f"$10^{{{k}}}$"

    top = max(hi, limit_deg) * (3.0 if hi > limit_deg else 1.4)
    bottom = min(lo, -limit_deg) * (3.0 if lo < -limit_deg else 1.4)
    for ax in axes:
        ax.set_yscale("symlog", linthresh=limit_deg, linscale=1.0)
        ax.set_ylim(bottom, top)
        ax.yaxis.set_major_locator(FixedLocator(ticks))
        ax.set_yticklabels([fmt(v) for v in ticks])
        ax.yaxis.set_minor_locator(NullLocator())
        ax.set_ylabel("fin angle δs (deg, symlog)")
    return "symlog"


def _time_columns(axes_row, t_end, zoom):
    """x-limits of a (zoom, full) pair of step panels; shades the zoomed window on the full one."""
    if zoom is None:
        axes_row[0].set_xlim(0.0, t_end)
        return
    axes_row[0].set_xlim(0.0, zoom)
    axes_row[1].set_xlim(0.0, t_end)
    axes_row[1].axvspan(0.0, zoom, color="0.5", alpha=0.12, lw=0)


def _step_panels(
    responses: dict,
    *,
    show_pitch: bool,
    fin_limit,
    limit_deg,
    zoom,
    extra_depth_lines=(),
    depth_ylim=None,
    lw_first=1.4,
):
    """2 rows (depth or pitch; fin) × 2 columns (first ``zoom`` s; all), shared y per row."""
    ncols = 1 if zoom is None else 2
    fig, axes = _figure(2, ncols, height=5.0, sharey="row", squeeze=False)
    t_end = max(float(r["t"][-1]) for r in responses.values())
    for i, (label, r) in enumerate(responses.items()):
        y = np.degrees(r["theta"]) if show_pitch else r["z"]
        lw = lw_first if i == 0 else 1.1
        for ax in axes[0]:
            ax.plot(r["t"], y, color=f"C{i}", lw=lw, label=label)
        for ax in axes[1]:
            ax.plot(r["t"], np.degrees(r["u"]), color=f"C{i}", lw=lw, label=label)
    if not show_pitch:
        for ax in axes[0]:
            ax.axhline(1.0, color="0.35", ls=":", lw=1.1, label="reference 1 m")
            for y, style in extra_depth_lines:
                ax.axhline(y, **style)
        if depth_ylim is not None:
            axes[0, 0].set_ylim(*depth_ylim)
    limit, applied = _fin_limit_deg(fin_limit, limit_deg)
    scale = _fin_axes(axes[1], [np.degrees(r["u"]) for r in responses.values()], limit, applied)
    for row in axes:
        _time_columns(row, t_end, zoom)
    axes[0, 0].set_ylabel("pitch angle θ (deg)" if show_pitch else "depth z (m, down)")
    for ax in axes[1]:
        ax.set_xlabel("time (s)")
    if ncols == 2:
        axes[0, 0].set_title(f"first {zoom:g} s")
        axes[0, 1].set_title(f"0–{t_end:g} s (grey: the first {zoom:g} s)")
        for ax in axes[:, 1]:
            ax.set_ylabel("")
    fig.fin_scale = scale
    return fig, axes


def open_loop_responses(pitch_tf, depth_tf, t_final: float = 20.0, fin_deg: float = 1.0):
    """Open-loop fin-step responses (δs = ``fin_deg`` degrees): pitch θ (eq. 9) and depth z (eq. 9 × eq. 11)."""
    import control as ct

    t = np.linspace(0, t_final, 2001)
    fig, (a1, a2) = _figure(1, 2, height=3.3)
    u = np.radians(fin_deg)
    rp = ct.step_response(pitch_tf * u, t)
    rd = ct.step_response(depth_tf * u, t)
    a1.plot(t, np.degrees(np.squeeze(rp.outputs)), label=f"pitch θ, δs = {fin_deg:g}° step")
    a1.set(xlabel="time (s)", ylabel="pitch angle θ (deg)", title="pitch (eq. 9)", xlim=(0, t_final))
    a2.plot(t, np.squeeze(rd.outputs), color="C1", label=f"depth z, δs = {fin_deg:g}° step")
    a2.set(xlabel="time (s)", ylabel="depth z (m, down)", title="depth (eq. 9 × eq. 11)", xlim=(0, t_final))
    _legend_below(fig, (a1, a2), ncols=2)
    return fig


def bode_magnitude(systems: dict, omega=None, ax=None, title: str = "", ylabel: str = "|G(jω)| (dB)"):
    """|G(jω)| in dB for a dict ``{label: system}``; dashed lines for labels starting with '1/'."""
    from ..control.analysis import magnitude

    omega = np.logspace(-3, 3, 600) if omega is None else omega
    if ax is None:
        fig, ax = _figure(height=3.6)
    else:
        fig = ax.figure
    for label, sys in systems.items():
        ls = "--" if label.startswith("1/") else "-"
        ax.semilogx(omega, 20 * np.log10(magnitude(sys, omega)), ls, label=label)
    ax.set(xlabel="frequency ω (rad/s)", ylabel=ylabel, title=title, xlim=(omega[0], omega[-1]))
    _legend_below(fig, ax)
    return fig


# --- results (paper Figs 3-11) ---------------------------------------------------------------------


def uncertain_open_loop_steps(factors, vertices, t_final: float = 30.0, fin_deg: float = 1.0):
    """Fig. 3: open-loop depth response of the uncertain plant to a fin step."""
    import control as ct

    from ..uncertain.uncertainty import perturbed_plant

    t = np.linspace(0, t_final, 1501)
    u = np.radians(fin_deg)
    fig, ax = _figure(height=3.6)
    for i, f in enumerate(factors):
        y = np.squeeze(ct.step_response(perturbed_plant(f) * u, t).outputs)
        ax.plot(t, y, color="C0", alpha=0.45, lw=0.9, label="random samples" if i == 0 else None)
    for i, f in enumerate(vertices):
        y = np.squeeze(ct.step_response(perturbed_plant(f) * u, t).outputs)
        ax.plot(t, y, color="C3", ls="--", lw=0.9, label="vertices of the box" if i == 0 else None)
    y = np.squeeze(ct.step_response(perturbed_plant() * u, t).outputs)
    ax.plot(t, y, color="k", lw=1.8, label="nominal")
    ax.set(
        xlabel="time (s)",
        ylabel="depth z (m, down)",
        title=f"Fig. 3 — open-loop depth, δs = {fin_deg:g}° step",
        xlim=(0, t_final),
    )
    _legend_below(fig, ax)
    return fig


def closed_loop_step_figure(
    responses: dict,
    title: str,
    show_pitch: bool = False,
    fin_limit=None,
    zoom: float | None = ZOOM,
    limit_deg: float | None = None,
):
    """Closed-loop unit depth steps (Figs 4, 9, 11 and the fin-limited loops): depth (or pitch) and fin angle.

    ``responses`` maps a label to a dict with ``t``, ``z``, ``theta``, ``u`` (rad).
    Top row depth (or pitch θ if ``show_pitch``), bottom row fin angle δs in
    degrees; left column the first ``zoom`` seconds, right column the whole
    response (``zoom=None``: one column).  ``fin_limit`` (rad) is the limit
    applied in the simulation; without it the stern-plane limit ``limit_deg``
    (default ``fin_limit_deg`` of ``data/weights.json``, 25°) is drawn for
    reference.  The fin axis is linear unless the command exceeds ten times
    the limit, then symmetric-log (linear within ±limit).
    """
    fig, axes = _step_panels(responses, show_pitch=show_pitch, fin_limit=fin_limit, limit_deg=limit_deg, zoom=zoom)
    fig.suptitle(title)
    _legend_below(fig, axes)
    return fig


def uncertain_closed_loop_steps(K, factors, vertices, t_final: float = 30.0, speed=None, zoom: float | None = ZOOM):
    """Fig. 5: closed-loop unit depth steps of the uncertain system with controller K at ``speed``.

    Left the first ``zoom`` seconds, right the whole ``t_final`` (``zoom=None``: one panel).
    """
    from ..control.analysis import closed_loop_step
    from ..uncertain.uncertainty import perturbed_state_space

    ncols = 1 if zoom is None else 2
    fig, axes = _figure(1, ncols, height=3.4, sharey=True, squeeze=False)
    axes = axes[0]

    def draw(r, **kw):
        for ax in axes:
            ax.plot(r["t"], r["z"], **kw)

    for i, f in enumerate(factors):
        r = closed_loop_step(K, perturbed_state_space(f, speed=speed), t_final=t_final)
        draw(r, color="C0", alpha=0.45, lw=0.9, label="random samples" if i == 0 else None)
    for i, f in enumerate(vertices):
        r = closed_loop_step(K, perturbed_state_space(f, speed=speed), t_final=t_final)
        draw(r, color="C3", ls="--", lw=0.9, label="vertices of the box" if i == 0 else None)
    r = closed_loop_step(K, perturbed_state_space(speed=speed), t_final=t_final)
    draw(r, color="k", lw=1.6, label="nominal")
    for ax in axes:
        ax.axhline(1.0, color="0.35", ls=":", lw=1.1, label="reference 1 m")
        ax.set_xlabel("time (s)")
    _time_columns(axes, t_final, zoom)
    axes[0].set_ylabel("depth z (m, down)")
    if ncols == 2:
        axes[0].set_title(f"first {zoom:g} s")
        axes[1].set_title(f"0–{t_final:g} s (grey: the first {zoom:g} s)")
    fig.suptitle("Fig. 5 — uncertain closed loop, H∞ controller, unit step")
    _legend_below(fig, axes, ncols=4)
    return fig


def _unit_line(ax, label="gain 1 (0 dB)"):
    ax.axhline(1.0, color="0.35", ls=":", lw=1.1, label=label)


def sensitivity_magnitudes(
    K, factors, vertices=(), worst=None, omega=None, title: str = "", mark=None, speed=None, compare=None
):
    """Figs 6–7: |S(jω)| of the perturbed loops at ``speed`` (absolute gain, log-log), optionally the worst case in red.

    ``compare`` maps labels to other controllers whose nominal |S| is drawn too (a re-run
    of the study draws the paper's design beside its own).  The unit gain is dotted.
    """
    from ..control.analysis import magnitude
    from ..control.loops import loop_functions
    from ..uncertain.uncertainty import perturbed_plant

    omega = np.logspace(-3, 3, 1200) if omega is None else omega
    fig, ax = _figure(height=3.9)

    def mag(f=None, Kc=K):
        P = perturbed_plant(speed=speed) if f is None else perturbed_plant(f, speed=speed)
        return magnitude(loop_functions(P, Kc).S, omega)

    for i, f in enumerate(factors):
        ax.loglog(omega, mag(f), color="C0", alpha=0.4, lw=0.8, label="random samples" if i == 0 else None)
    for i, f in enumerate(vertices):
        ax.loglog(omega, mag(f), color="C2", ls="--", lw=0.8, label="vertices of the box" if i == 0 else None)
    ax.loglog(omega, mag(), color="k", lw=1.5, label="nominal")
    for i, (label, Kc) in enumerate((compare or {}).items()):
        ax.loglog(omega, mag(Kc=Kc), color=f"C{4 + i}", lw=1.5, ls="-.", label=f"nominal, {label}")
    if worst is not None:
        ax.loglog(omega, mag(worst), color="C3", lw=1.8, label="worst case over the box")
    _unit_line(ax, "|S| = 1")
    if mark is not None:
        ax.axvline(mark, color="C1", ls="--", lw=1.1, label=f"paper's peak, {mark:g} rad/s")
    ax.set(xlabel="frequency ω (rad/s)", ylabel="|S(jω)| (gain, log scale)", title=title, xlim=(omega[0], omega[-1]))
    _legend_below(fig, ax)
    return fig


def _jw_label(label: str) -> str:
    """'σ(S)' → 'σ(S(jω))'; other labels unchanged."""
    if label.endswith(")") and "(jω)" not in label and "(" in label:
        return label[:-1] + "(jω))"
    return label


def singular_value_plot(loops: dict, omega=None, title: str = "Fig. 8 — singular values of S and T"):
    """Fig. 8: σ(S(jω)) and σ(T(jω)) for ``{label: system}``, absolute gain on log-log axes like Figs 6–7."""
    from ..control.analysis import singular_values

    omega = np.logspace(-3, 3, 1200) if omega is None else omega
    fig, ax = _figure(height=3.6)
    labels = [_jw_label(lab) for lab in loops]
    for label, sys in zip(labels, loops.values(), strict=True):
        sv = singular_values(sys, omega)
        ax.loglog(omega, sv[:, 0], lw=1.4, label=label)
    _unit_line(ax, "σ = 1")
    ax.set(
        xlabel="frequency ω (rad/s)",
        ylabel=", ".join(labels) + " (gain)",
        title=title,
        xlim=(omega[0], omega[-1]),
    )
    _legend_below(fig, ax)
    return fig


# --- H∞ theory and mixed-sensitivity chapters (eq. 12–18) ----------------------------------------------


def _panels(n: int, height: float = 3.6, width: float = FIG_WIDTH, sharex: bool = False):
    """``n`` side-by-side panels, each in its own subfigure so that each can have its own legend below it."""
    _style()
    fig = plt.figure(figsize=(min(width, FIG_WIDTH), height), layout="constrained")
    subfigs = fig.subfigures(1, n, squeeze=False)[0]
    axes = [sf.subplots() for sf in subfigs]
    if sharex:
        for ax in axes[1:]:
            ax.sharex(axes[0])
    return fig, list(subfigs), axes


def _panel_legend(subfig, ax, ncols=1):
    handles, labels = _unique_handles(ax)
    if handles:
        subfig.legend(handles, labels, loc="outside lower center", ncols=ncols)


def sigma_level_sets(panels: dict, title: str = ""):
    """σ_max(G(jω)) with γ levels and the Hamiltonian's imaginary-axis crossings (eq. 14).

    ``panels`` maps a panel title to a dict with ``sys``, ``levels`` (``{label:
    γ}``) and optionally ``omega`` and ``ylim``.  Each level is a horizontal
    line, and the frequencies in the plotted range where H(γ) has an
    eigenvalue jω (from :func:`auvlib.control.theory.imaginary_axis_crossings`) are
    circles on it.  Linear gain axis, so that nearby levels stay apart.
    """
    from ..control.theory import imaginary_axis_crossings, sigma_max

    fig, subfigs, axes = _panels(len(panels), height=3.9)
    for sf, ax, (label, p) in zip(subfigs, axes, panels.items(), strict=True):
        omega = p.get("omega", np.logspace(-2, 2, 1500))
        sys = p["sys"]
        ax.semilogx(omega, sigma_max(sys, omega), "k", lw=1.5, label=r"$\sigma_{\max}(G(j\omega))$")
        for i, (lev_label, g) in enumerate(p["levels"].items()):
            w = imaginary_axis_crossings(sys, g)
            w = w[(w >= omega[0]) & (w <= omega[-1])]
            ax.axhline(g, color=f"C{i}", ls="--", lw=1.1, label=f"{lev_label}: {w.size} crossing(s)")
            if w.size:
                ax.plot(w, np.full(w.size, g), "o", color=f"C{i}", ms=7, mfc="none", mew=1.5)
        if "ylim" in p:
            ax.set_ylim(*p["ylim"])
        ax.set(xlabel="frequency ω (rad/s)", ylabel="σ_max (gain)", title=label, xlim=(omega[0], omega[-1]))
        _panel_legend(sf, ax)
    if title:
        fig.suptitle(title)
    return fig


def worst_case_input_figure(response: dict, curves: dict, title: str = ""):
    """Eq. 12 in the time domain: a worst-case sinusoid and output/input energy ratios.

    Parameters
    ----------
    response : dict
        From :func:`auvlib.control.theory.sinusoid_response` (``t``, ``w``, ``z``) for
        the left panel.
    curves : dict
        ``{label: (T, ratio)}``: energy gain over [0, T] divided by ‖G‖∞.
    """
    fig, subfigs, (a1, a2) = _panels(2, height=3.8)
    a1.plot(response["t"], response["w"][:, 0], color="C0", lw=1.0, label="input w(t)")
    a1.plot(response["t"], response["z"][:, 0], color="C1", lw=1.2, label="output z(t)")
    a1.set(xlabel="time (s)", ylabel="signal (input units)", title="worst-case sinusoid, from rest")
    a1.set_xlim(response["t"][0], response["t"][-1])
    _panel_legend(subfigs[0], a1, ncols=2)
    for i, (label, (T, ratio)) in enumerate(curves.items()):
        a2.semilogx(T, ratio, "o-", color=f"C{i + 2}", ms=3.5, label=label)
    a2.axhline(1.0, color="k", ls=":", lw=1, label="‖G‖∞ (eq. 12 supremum)")
    a2.set(xlabel="horizon T (s)", ylabel="‖z‖₂/‖w‖₂ on [0, T], ÷ ‖G‖∞", title="energy gain (eq. 12–13)")
    a2.set_ylim(0.0, 1.08)
    _panel_legend(subfigs[1], a2)
    if title:
        fig.suptitle(title)
    return fig


def weights_versus_loops(loops, weights, gamma=None, omega=None, title: str = ""):
    """|S|, |KS|, |T| against 1/|W1|, 1/|W2|, 1/|W3| (and γ/|Wi| if γ is given), eq. 16–18.

    ``loops`` is a :class:`auvlib.control.loops.LoopFunctions`, ``weights`` a
    :class:`auvlib.control.weights.Weights`.  Solid: the loop function; dashed: 1/|Wi|;
    dotted: γ/|Wi| (one legend below the panels).
    """
    from ..control.analysis import magnitude

    omega = np.logspace(-3, 4, 1400) if omega is None else omega
    fig, axes = _figure(1, 3, height=3.4, sharex=True)
    rows = (("S", loops.S, weights.W1, "W_1"), ("KS", loops.KS, weights.W2, "W_2"), ("T", loops.T, weights.W3, "W_3"))
    for ax, (name, sys, W, wname) in zip(axes, rows, strict=True):
        # evaluate the weight's polynomials directly: W3 is improper and has no state-space form
        jw = 1j * omega
        inv = np.abs(np.polyval(W.den[0][0], jw) / np.polyval(W.num[0][0], jw))
        ax.loglog(omega, magnitude(sys, omega), "C0", lw=1.5, label="loop function (solid)")
        ax.loglog(omega, inv, "C3--", lw=1.1, label="$1/|W_i|$ (dashed)")
        if gamma is not None:
            ax.loglog(omega, gamma * inv, "C3:", lw=1.1, label=r"$\gamma/|W_i|$ (dotted)")
        # the inverse weights grow without bound; keep the loop function in view
        ax.set_ylim(top=30.0 * max(float(np.max(magnitude(sys, omega))), float(np.min(inv))))
        ax.set(xlabel="ω (rad/s)", title=f"$|{name}|$ vs $1/|{wname}|$", xlim=(omega[0], omega[-1]))
    axes[0].set_ylabel("magnitude (gain)")
    axes[1].set_title("$|KS|$ (rad/m) vs $1/|W_2|$")
    _legend_below(fig, axes)
    if title:
        fig.suptitle(title)
    return fig


def weighted_closed_loop(cl, gamma: float, levels: dict | None = None, omega=None, title: str = ""):
    """|W1 S|, |W2 KS|, |W3 T| and σ_max of the stack ``cl`` (outputs z1, z2, z3) against γ (eq. 16–17)."""
    from ..control.norms import freqresp_matrix

    omega = np.logspace(-4, 4, 1600) if omega is None else omega
    F = freqresp_matrix(cl, omega)
    fig, ax = _figure(height=4.0)
    names = ("$|W_1 S|$", "$|W_2 KS|$", "$|W_3 T|$")
    for i in range(F.shape[1]):
        ax.loglog(omega, np.abs(F[:, i, 0]), color=f"C{i}", lw=1.1, label=names[i] if i < 3 else f"z{i + 1}")
    ax.loglog(omega, np.linalg.svd(F, compute_uv=False)[:, 0], "k", lw=1.8, label=r"$\sigma_{\max}$ of the stack")
    ax.axhline(gamma, color="C3", ls="--", lw=1.1, label=f"γ = {gamma:.4g}")
    for j, (lab, g) in enumerate((levels or {}).items()):
        ax.axhline(g, color=f"C{4 + j}", ls=":", lw=1.1, label=f"{lab} = {g:.4g}")
    ax.set(xlabel="frequency ω (rad/s)", ylabel="gain", title=title, xlim=(omega[0], omega[-1]))
    ax.set_ylim(bottom=1e-3)
    _legend_below(fig, ax)
    return fig


def reduced_controller_figure(K, reduced: dict, closed_loops: dict, gamma: float, omega=None, title: str = ""):
    """Controller reduction: |K(jω)| of the full and reduced controllers, and σ_max of their weighted closed loops.

    ``reduced`` maps a label to a reduced controller, ``closed_loops`` the same
    labels (plus the full one) to the weighted closed loop on the exact plant.
    """
    from ..control.analysis import magnitude
    from ..control.theory import sigma_max

    omega = np.logspace(-3, 4, 1400) if omega is None else omega
    fig, subfigs, (a1, a2) = _panels(2, height=4.6, sharex=True)
    a1.loglog(omega, magnitude(K, omega), "k", lw=2.0, label=f"full, order {K.nstates}")
    for i, (label, Kr) in enumerate(reduced.items()):
        a1.loglog(omega, magnitude(Kr, omega), color=f"C{i}", lw=1.1, ls="--", label=label)
    a1.set(xlabel="frequency ω (rad/s)", ylabel="|K(jω)| (rad/m)", title="controllers", xlim=(omega[0], omega[-1]))
    _panel_legend(subfigs[0], a1)
    for i, (label, cl) in enumerate(closed_loops.items()):
        color = "k" if i == 0 else f"C{i - 1}"
        a2.loglog(omega, sigma_max(cl, omega), color=color, lw=2.0 if i == 0 else 1.1, label=label)
    a2.axhline(gamma, color="C3", ls=":", lw=1, label=f"γ = {gamma:.4g}")
    a2.axhline(1.0, color="0.4", ls="-.", lw=1, label="1 (eq. 16)")
    a2.set(xlabel="frequency ω (rad/s)", ylabel=r"$\sigma_{\max}$ of $[W_1S; W_2KS; W_3T]$", title="weighted loops")
    _panel_legend(subfigs[1], a2)
    if title:
        fig.suptitle(title)
    return fig


# --- mixed H2/H∞ chapter (Section 6, Fig. 10) ------------------------------------------------------


def mixed_step_figure(
    responses: dict,
    claimed: float | None = None,
    title: str = "",
    claimed_label: str = "",
    suptitle: str = "",
    fin_t_max: float | None = None,
    zoom: float | None = ZOOM,
    limit_deg: float | None = None,
):
    """Fig. 10: unit depth steps of several controllers, with the paper's claimed settling value.

    ``responses`` maps a label to a dict with ``t``, ``z``, ``u`` (from
    :func:`auvlib.control.analysis.closed_loop_step`).  Layout as
    :func:`closed_loop_step_figure`: depth (top) with the 1 m reference and,
    if given, a dashed line at ``claimed`` (m); fin angle in degrees (bottom)
    with the stern-plane limit ``limit_deg`` (default 25°, not applied);
    first ``zoom`` seconds left, all right.  ``fin_t_max`` is the old name of
    ``zoom`` (used if given).  ``title`` and ``suptitle`` are joined into the
    figure title.
    """
    if fin_t_max is not None:
        zoom = fin_t_max
    top = max(float(np.max(r["z"])) for r in responses.values())
    extra = []
    if claimed is not None:
        extra.append(
            (
                claimed,
                {
                    "color": "C3",
                    "ls": "--",
                    "lw": 1.6,
                    "label": claimed_label or f"paper's settling value ({claimed:g} m)",
                },
            )
        )
    fig, axes = _step_panels(
        responses,
        show_pitch=False,
        fin_limit=None,
        limit_deg=limit_deg,
        zoom=zoom,
        extra_depth_lines=extra,
        depth_ylim=(0.0, 1.12 * max(top, claimed or 0.0)),
    )
    heading = "\n".join(s for s in (title, suptitle) if s)
    if heading:
        fig.suptitle(heading)
    _legend_below(fig, axes, ncols=2)
    return fig


def long_time_step_figure(curves: dict, claimed: float | None = None, title: str = ""):
    """Unit depth step on a logarithmic time axis, out to where the slow closed-loop mode has settled.

    ``curves`` maps a label to ``(t, z)`` arrays (e.g. from
    :func:`auvlib.control.mixed.step_value` on a log-spaced time grid).
    """
    fig, ax = _figure(height=3.9)
    for i, (label, (t, z)) in enumerate(curves.items()):
        ax.semilogx(t, z, color=f"C{i}", lw=1.3 if i == 0 else 1.0, label=label)
    ax.axhline(1.0, color="0.35", ls=":", lw=1.1, label="reference 1 m")
    if claimed is not None:
        ax.axhline(claimed, color="C3", ls="--", lw=1.2, label=f"paper's settling value ({claimed:g} m)")
    ax.axvline(30.0, color="0.4", ls="-.", lw=0.9, label="end of Fig. 10 (30 s)")
    t_all = np.concatenate([np.asarray(t, float) for t, _ in curves.values()])
    ax.set(xlabel="time (s, log scale)", ylabel="depth z (m, down)", title=title, xlim=(t_all.min(), t_all.max()))
    _legend_below(fig, ax, ncols=2)
    return fig


def pareto_figure(fronts: dict, paper_point=None, title: str = "", xlim=None, ylim=None):
    """H2-versus-H∞ trade-off curves (LMI fronts) with the paper's (γ, ν) point.

    Parameters
    ----------
    fronts : dict
        ``{label: entry}``; ``entry`` has ``front`` (a DataFrame from
        :func:`auvlib.control.mixed.pareto_front`) and optionally ``h2_floor`` (the
        pure-H2 optimum of the H2 channel, drawn as a dotted horizontal line)
        and ``gamma_floor`` (the pure-H∞ optimum of the H∞ channel, a dotted
        vertical line).  The front is the LMI bound ``h2_bound`` against the
        imposed ``gamma_limit`` (solid); the recomputed norms of the same
        controllers (``hinf_norm``, ``h2_norm``) are the small open circles.
    paper_point : (float, float), optional
        The paper's (‖T∞‖∞, ‖T2‖2), drawn as a star.
    """
    fig, ax = _figure(height=4.9)
    for i, (label, e) in enumerate(fronts.items()):
        f = e["front"]
        ok = f[f["status"] == "ok"]
        c = f"C{i}"
        ax.loglog(ok["gamma_limit"], ok["h2_bound"], "-", color=c, lw=1.5, marker=".", ms=5, label=label)
        ax.loglog(ok["hinf_norm"], ok["h2_norm"], "o", color=c, ms=3.5, mfc="none", mew=0.8)
        if e.get("h2_floor") is not None:
            ax.axhline(e["h2_floor"], color=c, ls=":", lw=1.0)
        if e.get("gamma_floor") is not None:
            ax.axvline(e["gamma_floor"], color=c, ls=":", lw=1.0)
    ax.plot([], [], "o", color="0.3", ms=3.5, mfc="none", mew=0.8, label="recomputed norms of those controllers")
    ax.plot([], [], ":", color="0.3", lw=1.0, label="pure-H∞ / pure-H2 optimum of the channel")
    if paper_point is not None:
        ax.plot(*paper_point, "*", color="k", ms=13, label=f"paper (γ = {paper_point[0]:g}, ν = {paper_point[1]:g})")
    if xlim is not None:
        ax.set_xlim(*xlim)
    if ylim is not None:
        ax.set_ylim(*ylim)
    from matplotlib.ticker import FixedLocator, FormatStrFormatter, NullFormatter

    for axis, (lo, hi) in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        decades = 10.0 ** np.arange(np.floor(np.log10(lo)), np.ceil(np.log10(hi)) + 1)
        ticks = [t for t in np.outer(decades, (1.0, 2.0, 3.0, 5.0)).ravel() if lo <= t <= hi]
        axis.set_major_locator(FixedLocator(ticks))
        axis.set_major_formatter(FormatStrFormatter("%g"))
        axis.set_minor_formatter(NullFormatter())
    ax.set(
        xlabel="H∞ bound γ on ‖T∞‖∞ (gain)",
        ylabel="H2 norm ν of T2 (LMI bound)",
        title=title,
    )
    _legend_below(fig, ax, ncols=2)
    return fig


# --- robustness chapter: μ over frequency -------------------------------------------------------------

#: Default frequency band (rad/s) of :func:`mu_figure`: two decades below the slowest μ feature of the
#: study's loops (≈ 0.2 rad/s) to two decades above crossover (≈ 10 rad/s) and the μ peaks (10–25 rad/s).
MU_BAND = (1e-2, 1e3)


def _switches(mask_or_pattern, w):
    """Geometric midpoints of the grid intervals where a per-frequency pattern changes."""
    p = list(mask_or_pattern)
    return [float(np.sqrt(w[k - 1] * w[k])) for k in range(1, len(p)) if p[k] != p[k - 1]]


def _re_k(x, Km):
    return float(np.real(np.asarray(Km.freqresp(np.array([x])), complex).ravel()[0]))


def mu_features(analyses: dict, controllers: dict | None = None, speed=None, band=MU_BAND, n: int = 1001) -> dict:
    """What makes the μ curves of :func:`mu_figure` jump, per label of ``analyses``.

    The uncertainty enters the loop affinely: 1 + G K = 0 ⇔ q(jω, δ) = q0 + δ1 q1 + δ2 q2 + δ3 q3 = 0
    (:func:`auvlib.uncertain.robust.zero_exclusion_margin`), with q1 ∝ K(jω) (fin moment) and q2 ∝ (jω)³ (added
    mass), q3 ∝ jω (hydrostatic moment) purely imaginary.  For real δ both Re q = 0 and Im q = 0 must
    hold, and the exact real μ is 1/min ‖δ‖∞ over those solutions.  Hence:

    * ``notches``: frequencies where Re K(jω) = 0.  There only q0 has a real part, no real δ can cancel
      it, and μ = 0; nearby μ dives towards 0 and, on the high side, climbs steeply to its peak.
    * ``cusps``: frequencies where the smallest destabilising δ changes which parameters sit at their
      bound ±α (``before``/``after``, parameter names).  μ is continuous there but not smooth; the
      μ peak is such a cusp (a corner of the box is the worst case).
    * ``bound_switches``: frequencies where :func:`auvlib.uncertain.robust.mu_bounds`' ``bound`` array switches
      between the complex-μ bound (used where it already lies below the largest real bound found) and
      the real-μ bound: steps of the *bound array*, not of μ, and the jumps of the old figure.

    ``notches``, ``cusps``, ``omega`` and ``mu_exact`` need ``controllers`` (same labels as
    ``analyses``) and ``speed``; without them they are ``None``.
    """
    band = (float(band[0]), float(band[1]))
    out = {}
    for label, m in analyses.items():
        f = {
            "mu_peak": float(m["mu_peak"]),
            "mu_peak_frequency": float(m["mu_peak_frequency"]),
            "margin": float(m["margin"]),
            "bound_switches": [],
            "notches": None,
            "cusps": None,
            "omega": None,
            "mu_exact": None,
        }
        g = m.get("grid")
        if g is not None:
            w = np.asarray(g["omega"], float)
            keep = (w >= band[0]) & (w <= band[1])
            f["bound_switches"] = _switches(np.isnan(np.asarray(g["mu_real"], float)[keep]), w[keep])
        K = (controllers or {}).get(label)
        if K is not None:
            from scipy.optimize import brentq

            from ..uncertain import robust
            from ..uncertain.uncertainty import uncertainty_box

            Km = robust._controller(K)
            U = robust._speed(speed)
            w = np.geomspace(band[0], band[1], n)
            # real μ has cusp-like peaks that a grid only approaches: add the refined peak of the μ bound
            wp = float(m["mu_peak_frequency"])
            if np.isfinite(wp) and band[0] <= wp <= band[1]:
                w = np.unique(np.append(w, wp))
            q0, Q = robust._affine_terms(Km, U, w)
            alpha, delta = robust._min_inf_norm(q0, Q)
            with np.errstate(divide="ignore"):
                mu = np.where(np.isfinite(alpha), 1.0 / alpha, 0.0)
            reK = np.real(np.asarray(Km.freqresp(w), complex)).ravel()
            notches = []
            for k in np.nonzero(np.sign(reK[1:]) != np.sign(reK[:-1]))[0]:
                notches.append(float(brentq(_re_k, w[k], w[k + 1], args=(Km,), xtol=1e-12, rtol=1e-10)))
            names = uncertainty_box().names
            with np.errstate(invalid="ignore"):
                active = np.abs(delta) >= alpha[:, None] * (1 - 1e-6)
            pattern = [tuple(bool(a) for a in row) for row in active]
            cusps = []
            for k in range(1, w.size):
                if pattern[k] != pattern[k - 1] and np.isfinite(alpha[k]) and np.isfinite(alpha[k - 1]):
                    cusps.append(
                        {
                            "frequency": float(np.sqrt(w[k - 1] * w[k])),
                            "before": [nm for nm, a in zip(names, pattern[k - 1], strict=True) if a],
                            "after": [nm for nm, a in zip(names, pattern[k], strict=True) if a],
                            "mu": float(max(mu[k - 1], mu[k])),
                        }
                    )
            f.update(notches=notches, cusps=cusps, omega=w, mu_exact=mu)
        out[label] = f
    return out


def mu_figure(
    analyses: dict,
    title: str = "Structured singular value of the uncertain loop",
    controllers: dict | None = None,
    speed=None,
    band=MU_BAND,
):
    """μ of the uncertain loop over ``band`` (rad/s) for ``{label: robust.mu_analysis(...)}``; 1/μ is the box margin.

    Drawn per loop: the real-μ upper bound (D,G scalings) where :func:`auvlib.uncertain.robust.mu_bounds`
    computed it (near the peaks; open circles if ``controllers`` is given, else a solid line) and the
    complex-μ upper bound (dotted), as separate curves.  With ``controllers`` (the same labels →
    controller, and ``speed``) also the exact real μ from zero exclusion (solid) and its notches to 0
    (triangles).  ``fig.mu_features`` holds :func:`mu_features` (notch, cusp and bound-switch
    frequencies) for the text.
    """
    feats = mu_features(analyses, controllers, speed, band)
    fig, ax = _figure(height=4.9 if controllers else 4.4)
    lo, hi = band
    ymax = 1.05
    flags = {"real": False, "complex": False, "notch": False}
    for i, (label, m) in enumerate(analyses.items()):
        c = f"C{i}"
        fe = feats[label]
        g = m["grid"]
        if g is None:
            continue
        w = np.asarray(g["omega"], float)
        keep = (w >= lo) & (w <= hi)
        w = w[keep]
        mur = np.asarray(g["mu_real"], float)[keep]
        muc = np.asarray(g["mu_complex"], float)[keep]
        ax.semilogx(w, muc, color=c, ls=":", lw=1.0)
        flags["complex"] = True
        peak_label = f"{label}: peak {m['mu_peak']:.3g} → margin {m['margin']:.3g}"
        if fe["mu_exact"] is not None:
            ax.semilogx(fe["omega"], fe["mu_exact"], color=c, lw=1.5, label=peak_label)
            ax.semilogx(w, mur, "o", color=c, ms=3, mfc="none", mew=0.7)
            for wn in fe["notches"]:
                ax.plot([wn], [0.0], "^", color=c, ms=6, clip_on=False, zorder=3)
            flags["notch"] = flags["notch"] or bool(fe["notches"])
        else:
            ax.semilogx(w, mur, color=c, lw=1.5, label=peak_label)
        flags["real"] = True
        wp = m["mu_peak_frequency"]
        if np.isfinite(wp) and lo <= wp <= hi:
            ax.plot([wp], [m["mu_peak"]], "*", color=c, ms=9, mec="k", mew=0.5)
        ymax = max(ymax, 1.1 * float(np.nanmax(muc)), 1.1 * float(m["mu_peak"]))
    ax.axhline(1.0, color="k", ls="--", lw=0.9, label="μ = 1 (the paper's box itself)")
    if controllers:
        ax.plot([], [], color="0.3", lw=1.5, label="solid: exact real μ (zero exclusion)")
        ax.plot([], [], "o", color="0.3", ms=3, mfc="none", mew=0.7, label="circles: real-μ upper bound (D,G)")
    else:
        ax.plot([], [], color="0.3", lw=1.5, label="solid: real-μ upper bound (D,G), where computed")
    if flags["complex"]:
        ax.plot([], [], color="0.3", ls=":", lw=1.0, label="dotted: complex-μ upper bound")
    ax.plot([], [], "*", color="0.3", ms=9, mec="k", mew=0.5, ls="none", label="star: μ peak (refined)")
    if flags["notch"]:
        ax.plot([], [], "^", color="0.3", ms=6, ls="none", label="triangles: Re K(jω) = 0, μ = 0")
    ax.set(
        xlabel="frequency ω (rad/s)",
        ylabel="μ (real Δ, 3 parameters)",
        title=title,
        xlim=(lo, hi),
        ylim=(0.0, ymax),
    )
    _legend_below(fig, ax, ncols=1 if len(analyses) > 1 else 2)
    fig.mu_features = feats
    return fig


def disturbance_figure(responses: dict, fin_bias_deg: float = 1.0):
    """Depth error after a constant fin bias (input disturbance), for ``{label: simulate_loop(...)}``."""
    fig, ax = _figure(height=3.7)
    t_end = 0.0
    for i, (label, r) in enumerate(responses.items()):
        ax.plot(r["t"], r["z"], color=f"C{i}", label=label)
        t_end = max(t_end, float(r["t"][-1]))
    ax.axhline(0.0, color="0.35", ls=":", lw=1.1, label="reference r = 0")
    ax.set(
        xlabel="time (s)",
        ylabel="depth error z − r (m)",
        title=f"Rejection of a {fin_bias_deg:g}° fin bias (input disturbance)",
        xlim=(0.0, t_end),
    )
    _legend_below(fig, ax)
    return fig


def design_space_figure(df, mark=None, mark_label: str = "this design", title: str = ""):
    """Contour maps of γ_opt, step overshoot and peak fin angle over a sweep's (W1 scale, W2) grid.

    ``df`` is a :func:`auvlib.study.sweep.run_sweep` table with one speed and one W3 scale; designs that
    failed or are unstable leave holes. ``mark`` = (W1 scale, W2) is drawn as a star.  Each panel's
    colour bar is below it; the legend is below the figure.
    """
    from matplotlib.colors import LogNorm
    from matplotlib.ticker import FixedLocator, FormatStrFormatter, NullLocator

    a = np.unique(df["W1_scale"].to_numpy(float))
    b = np.unique(df["W2"].to_numpy(float))

    def surface(col):
        Z = np.full((b.size, a.size), np.nan)
        for _, r in df.iterrows():
            if r[col] is not None and np.isfinite(float(r[col])) and r["closed_loop_stable"]:
                Z[np.searchsorted(b, r["W2"]), np.searchsorted(a, r["W1_scale"])] = float(r[col])
        return Z

    fig, axes = _figure(1, 3, height=3.8, sharey=True)
    panels = (
        ("gamma_opt", "γ_opt", "γ_opt", None),
        ("overshoot", "overshoot (%)", "step overshoot (%)", None),
        ("peak_fin_deg", "peak |δs| (deg)", "peak fin angle (deg)", "log"),
    )
    for ax, (col, cbar_label, panel_title, scale) in zip(axes, panels, strict=True):
        Z = surface(col)
        if scale == "log":
            levels = np.geomspace(np.nanmin(Z), np.nanmax(Z), 13)
            cs = ax.contourf(a, b, Z, levels=levels, norm=LogNorm(levels[0], levels[-1]), cmap="viridis")
        else:
            cs = ax.contourf(a, b, Z, levels=12, cmap="viridis")
        cb = fig.colorbar(cs, ax=ax, location="bottom", label=cbar_label, shrink=0.95, format="%.3g", aspect=15)
        if scale == "log":  # three labelled levels: the thirteen would overlap
            cb.set_ticks(levels[::6], labels=[f"{v:.3g}" for v in levels[::6]])
            cb.ax.xaxis.set_minor_locator(NullLocator())
        if col == "gamma_opt" and np.nanmin(Z) < 1.0 < np.nanmax(Z):
            ax.contour(a, b, Z, levels=[1.0], colors="w", linewidths=1.6)
            ax.plot([], [], color="w", lw=1.6, label="γ_opt = 1 (white)")
        if mark is not None:
            ax.plot(*mark, marker="*", ms=12, color="C3", mec="k", ls="none", label=mark_label)
        ax.set(xscale="log", yscale="log", xlabel="scale on W1", title=panel_title)
        ticks = [x for x in (0.25, 1.0, 4.0) if a[0] <= x <= a[-1]] or [float(a[0]), float(a[-1])]
        ax.xaxis.set_major_locator(FixedLocator(ticks))
        ax.xaxis.set_major_formatter(FormatStrFormatter("%g"))
        ax.xaxis.set_minor_locator(NullLocator())
        ax.grid(False)
    axes[0].set_ylabel("W2 (constant)")
    handles, labels = _unique_handles(axes)
    if handles:
        # the white contour needs a dark key background
        leg = fig.legend(handles, labels, loc="outside lower center", ncols=len(labels), facecolor="0.55")
        for text in leg.get_texts():
            text.set_color("w")
    if title:
        fig.suptitle(title)
    return fig


def vehicle_runs_figure(runs: dict, title: str = "", t_max: float | None = None):
    """Depth, pitch, fin angle and fin rate of runs on the REMUS 100 model (chapter Beyond the paper).

    Parameters
    ----------
    runs : dict
        Label → :class:`auvlib.vehicle.remus.DepthRun`.
    title : str
        Figure title.
    t_max : float, optional
        End of the time axis (s); default the longest run.

    Returns
    -------
    matplotlib.figure.Figure
        Four panels sharing the time axis: depth (with the reference), pitch, the
        actual fin angle with the stern-plane limit, and the fin rate with the
        servo's rate limit; one legend below.
    """
    fig, axes = _figure(4, 1, height=6.4, sharex=True)
    first = next(iter(runs.values()))
    for label, r in runs.items():
        t = np.asarray(r.t)
        (line,) = axes[0].plot(t, r.depth, label=label)
        axes[1].plot(t, np.degrees(r.pitch), color=line.get_color())
        axes[2].plot(t, np.degrees(r.fin), color=line.get_color())
        rate = np.gradient(np.degrees(np.asarray(r.fin)), t)
        axes[3].plot(t, rate, color=line.get_color(), lw=0.8)
    axes[0].plot(first.t, first.reference, "k--", lw=0.8, label="reference")
    axes[0].invert_yaxis()  # depth is positive down: deeper is lower on the page
    lim = math.degrees(first.fin_limit)
    for s in (1, -1):
        axes[2].axhline(s * lim, color="r", ls=":", lw=1, label=f"fin limit ±{lim:g}°" if s > 0 else None)
    rate_limit = getattr(getattr(first, "vehicle", None), "fin_rate", None)
    if rate_limit is not None and math.isfinite(rate_limit):
        for s in (1, -1):
            axes[3].axhline(
                s * math.degrees(rate_limit),
                color="m",
                ls=":",
                lw=1,
                label=f"rate limit ±{math.degrees(rate_limit):g}°/s" if s > 0 else None,
            )
    axes[0].set_ylabel("depth z (m)")
    axes[1].set_ylabel("pitch θ (°)")
    axes[2].set_ylabel("fin δs (°)")
    axes[3].set_ylabel("fin rate (°/s)")
    axes[3].set_xlabel("time (s)")
    axes[3].set_xlim(0, t_max if t_max is not None else max(float(r.t[-1]) for r in runs.values()))
    if title:
        fig.suptitle(title)
    _legend_below(fig, axes)
    return fig


def box_weight_figure(coverage: dict, title: str = ""):
    """The REMUS box spread against the study weights, per loop (:func:`~auvlib.study.box_study.weight_coverage`).

    Top row: the largest relative deviation |G/G0 − 1| of the box's plants from the nominal and
    the design's |W3|/γ' (the multiplicative uncertainty the loop tolerates where |S| is small)
    and |W1|/γ'.  Bottom row: the coverage ratio; the weights cover the box where it is ≤ 1.
    """
    w = coverage["omega"]
    fig, axes = _figure(2, 2, height=5.6, sharex=True)
    for j, (name, label) in enumerate((("inner", "pitch loop u → θ"), ("outer", "depth loop θ_ref → z"))):
        c = coverage[name]
        top, bottom = axes[0, j], axes[1, j]
        top.loglog(w, c["spread"], color="C3", lw=1.6, label="box spread max |G/G₀ − 1|")
        top.loglog(w, c["W3"], color="C0", lw=1.3, label="|W3|/γ′ (tolerated multiplicative)")
        top.loglog(w, c["W1"], color="C2", lw=1.1, ls="--", label="|W1|/γ′")
        top.set(title=f"{label} (γ′ = {c['gamma']:.2f})", ylabel="gain")
        bottom.loglog(w, c["coverage"], color="k", lw=1.4, label="coverage ratio (≤ 1: covered)")
        bottom.fill_between(
            w, 1.0, c["coverage"], where=c["coverage"] > 1.0, color="C3", alpha=0.25, label="not covered by the weights"
        )
        _unit_line(bottom, "ratio 1")
        bottom.set(xlabel="frequency ω (rad/s)", ylabel="ratio", xlim=(w[0], w[-1]))
    if title:
        fig.suptitle(title)
    _legend_below(fig, axes)
    return fig


def box_histograms(outcomes, metric: str, xlabel: str, limit=None, title: str = "", bins: int = 40):
    """Histograms of one metric of the box Monte Carlo: one panel per case (speed, step), every autopilot.

    ``outcomes``: :func:`auvlib.study.box_study.requirement_outcomes` rows (controllable samples are drawn;
    reversed ones are left out).  ``limit``: a number, or a column name of per-run limits whose
    smallest value is drawn.
    """
    cases = list(dict.fromkeys(zip(outcomes["speed"], outcomes["step"], strict=True)))
    steps = sorted({s for _, s in cases}, reverse=True)
    speeds = sorted({u for u, _ in cases})
    fig, axes = _figure(len(steps), len(speeds), height=2.3 * len(steps) + 1.2, sharey="row", squeeze=False)
    data = outcomes[~outcomes["reversed"] & (outcomes["set"] == "sample")]
    for i, step in enumerate(steps):
        for j, U in enumerate(speeds):
            ax = axes[i, j]
            g = data[(data["speed"] == U) & (data["step"] == step)]
            kinds = [k for k in ("study", "robust", "pid") if (g["kind"] == k).any()]
            vals = {k: np.asarray(g[g["kind"] == k][metric], float) for k in kinds}
            finite = np.concatenate([v[np.isfinite(v)] for v in vals.values()] or [np.zeros(1)])
            edges = np.histogram_bin_edges(finite if finite.size else np.zeros(1), bins=bins)
            colors = {"study": "C0", "robust": "C2", "pid": "C1"}
            for k in kinds:
                v = vals[k]
                ax.hist(np.clip(v, edges[0], edges[-1]), bins=edges, histtype="step", lw=1.4, color=colors[k], label=k)
            if limit is not None:
                lim = float(g[limit].min()) if isinstance(limit, str) else float(limit)
                ax.axvline(lim, color="C3", ls="--", lw=1.2, label="limit")
            ax.set_title(f"{step:g} m at {U:g} m/s", fontsize=9)
            if i == len(steps) - 1:
                ax.set_xlabel(xlabel)
            if j == 0:
                ax.set_ylabel("samples")
    if title:
        fig.suptitle(title)
    _legend_below(fig, axes)
    return fig


def plot_runs(runs: dict, path=None):
    """Depth, pitch, fin angle and fin rate of runs (:func:`vehicle_runs_figure`).

    ``runs`` maps a label to a :class:`auvlib.vehicle.remus.DepthRun`; with ``path`` the figure is
    written there (PNG, Agg backend) and closed.
    """
    import matplotlib

    if path is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = vehicle_runs_figure(runs)
    if path is not None:
        fig.savefig(path)
        plt.close(fig)
    return fig
