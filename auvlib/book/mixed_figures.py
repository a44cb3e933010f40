"""mixed_figures."""

from __future__ import annotations

import numpy as np

from .figures import (
    ZOOM,
    _figure,
    _legend_below,
    _step_panels,
)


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
