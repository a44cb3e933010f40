"""Figures of the study (paper Figs 3–9 and 11 and the extra ones), drawn from ``auvlib`` results.

Each function takes the objects to plot, draws on a new figure and returns it, so
chapters stay one call per figure. Fig. 10 and the mixed-design figures are in
:mod:`auvlib.book.mixed_figures`, the μ figure in :mod:`auvlib.book.mu_figures`, Fig. 8
and the level sets of eq. 14 in :mod:`auvlib.book.theory_figures`, the vehicle figures in
:mod:`auvlib.book.vehicle_figures`; they share the conventions and helpers of this module.

Conventions (all figures):

* **Size and sharpness.** Figures are at most ``FIG_WIDTH`` inches wide at
  ``figure.dpi`` = ``DISPLAY_DPI``, i.e. at most 680 CSS pixels: the content
  column of the book is 688 px wide at a 1280-px viewport, so a figure is shown at
  its own size, never scaled down. In a Jupyter kernel the inline backend is
  switched to the ``retina`` format (:func:`use_retina`): the PNG is rendered at
  2 × ``figure.dpi`` and carries ``width``/``height`` metadata of half its pixel
  size, which MyST-NB writes into the ``<img>`` tag — same displayed size, twice
  the pixels. ``savefig`` uses 200 dpi.
* **Legends** are outside the axes (below the figure, or below each panel), so
  they never cover a curve or a limit line.
* **Magnitudes** (Figs 6–8) are absolute gains on log–log axes with the unit gain
  drawn; only the modelling chapter's Bode plot is in dB.
* **Step responses** (Figs 4, 5, 9–11) show the first ``ZOOM`` seconds
  beside the full 30 s; fin angles are in degrees on a linear axis with the
  stern-plane limit drawn, unless the command exceeds ``SYMLOG_ABOVE`` (ten) times
  the limit (the paper's unbounded designs), where the axis is symmetric-log with
  linear range ±limit.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from auvlib.base import depth_plant, pitch_tf
>>> from auvlib.book import open_loop_responses
>>> fig = open_loop_responses(pitch_tf(), depth_plant())
>>> [ax.get_title() for ax in fig.axes]
['pitch (eq. 9)', 'depth (eq. 9 × eq. 11)']
>>> plt.close(fig)
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

#: Largest figure width (in) at ``DISPLAY_DPI``: 660 px, about 680 px with the 0.1-in pad of a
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

    The PNG has ``figure.dpi`` × 2 pixels per inch and ``{"width": w/2, "height": h/2}``
    metadata, which MyST-NB copies to the ``<img>`` element, so the figure keeps its
    displayed size. Every figure function that uses the helpers of this module calls it
    (through the figure style), so a chapter needs no set-up cell; the block diagrams of
    :mod:`auvlib.book.diagrams` do not.

    Parameters
    ----------
    shell : IPython.core.interactiveshell.InteractiveShell, optional
        The shell whose display formatter is set; default the running IPython shell.

    Returns
    -------
    bool
        True if the format was set; False (and nothing happens) outside IPython or for a
        shell without a display formatter.

    Examples
    --------
    >>> from auvlib.book import use_retina
    >>> use_retina() in (True, False)  # True inside an IPython shell, False outside one
    True
    >>> use_retina(shell=object())
    False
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
    """Open-loop fin-step responses: pitch θ (eq. 9) and depth z (eq. 9 × eq. 11).

    Parameters
    ----------
    pitch_tf : control.TransferFunction
        Pitch per fin angle θ/δs (eq. 9), e.g. :func:`auvlib.base.model.pitch_tf`.
    depth_tf : control.TransferFunction
        Depth per fin angle z/δs (eq. 9 × eq. 11), e.g. :func:`auvlib.base.model.depth_plant`.
    t_final : float
        Horizon (s).
    fin_deg : float
        Size of the stern-plane step δs (degrees).

    Returns
    -------
    matplotlib.figure.Figure
        Two panels side by side (pitch in degrees, depth in m, positive down) and one legend
        below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.base import depth_plant, pitch_tf
    >>> from auvlib.book import open_loop_responses
    >>> fig = open_loop_responses(pitch_tf(), depth_plant(), t_final=10.0)
    >>> len(fig.axes), fig.axes[1].get_xlim() == (0.0, 10.0)
    (2, True)
    >>> plt.close(fig)
    """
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
    r""":math:`|G(j\omega)|` in dB for ``{label: system}``; dashed lines for labels starting with "1/".

    Parameters
    ----------
    systems : dict
        ``{label: SISO system}`` (state space or transfer function).
    omega : array_like, optional
        Frequencies (rad/s); default 600 points from 1e-3 to 1e3.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; default a new figure.
    title, ylabel : str
        Axes title and y label.

    Returns
    -------
    matplotlib.figure.Figure
        The figure of ``ax`` (or the new one), with a legend below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.base import depth_plant
    >>> from auvlib.book import bode_magnitude
    >>> fig = bode_magnitude({f"U = {U:g} m/s": depth_plant(speed=U) for U in (1.0, 4.0)})
    >>> len(fig.axes), len(fig.axes[0].lines)
    (1, 2)
    >>> plt.close(fig)
    """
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


def closed_loop_step_figure(
    responses: dict,
    title: str,
    show_pitch: bool = False,
    fin_limit=None,
    zoom: float | None = ZOOM,
    limit_deg: float | None = None,
):
    """Closed-loop unit depth steps (Figs 4, 9, 11 and the fin-limited loops): depth (or pitch) and fin angle.

    Top row depth (or pitch θ if ``show_pitch``), bottom row fin angle δs in degrees; left
    column the first ``zoom`` seconds, right column the whole response (``zoom=None``: one
    column). The fin axis is linear unless the command exceeds ten times the limit, then
    symmetric-log (linear within ±limit).

    Parameters
    ----------
    responses : dict
        ``{label: response}``, each a dict with ``t`` (s), ``z`` (m), ``theta`` (rad) and ``u``
        (rad), as :func:`auvlib.control.analysis.closed_loop_step` or
        :func:`auvlib.control.simulate.simulate_loop` return.
    title : str
        Figure title.
    show_pitch : bool
        Draw the pitch angle instead of the depth in the top row.
    fin_limit : float, optional
        The fin limit (rad) applied in the simulation, drawn as such.
    zoom : float or None
        Length (s) of the zoomed left column; None for one column.
    limit_deg : float, optional
        Without ``fin_limit``, the stern-plane limit drawn for reference (degrees); default
        ``fin_limit_deg`` of ``data/weights.json`` (25°).

    Returns
    -------
    matplotlib.figure.Figure
        Two rows of one or two panels, one legend below. The attribute ``fin_scale`` is
        ``"linear"`` or ``"symlog"``, the scale of the fin axis.

    Examples
    --------
    The paper's H∞ controller asks for hundreds of radians of fin per metre, so its fin axis is
    symmetric-log:

    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import closed_loop_step_figure
    >>> from auvlib.control import closed_loop_step
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> study = paper_parameters()
    >>> step = closed_loop_step(hinf_design_for(study).K, study.plant_ss())
    >>> fig = closed_loop_step_figure({"H∞": step}, "Nominal plant, H∞ controller")
    >>> len(fig.axes), fig.fin_scale
    (4, 'symlog')
    >>> plt.close(fig)
    """
    fig, axes = _step_panels(responses, show_pitch=show_pitch, fin_limit=fin_limit, limit_deg=limit_deg, zoom=zoom)
    fig.suptitle(title)
    _legend_below(fig, axes)
    return fig


# --- H∞ theory and mixed-sensitivity chapters (eq. 12–18) ----------------------------------------------


# --- shared with the other figure modules -----------------------------------------------------------
# (Fig. 10 and the Pareto fronts are in mixed_figures, μ in mu_figures: they import these helpers.)

#: Default frequency band (rad/s) of :func:`~auvlib.book.mu_figures.mu_figure`: two decades below the
#: slowest μ feature of the study's loops (≈ 0.2 rad/s) to two decades above crossover (≈ 10 rad/s)
#: and the μ peaks (10–25 rad/s).
MU_BAND = (1e-2, 1e3)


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
