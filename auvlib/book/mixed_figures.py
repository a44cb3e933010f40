"""Figures of the mixed H2/H∞ chapter (Section 6): Fig. 10, its long-time view and the Pareto fronts.

They follow the conventions of :mod:`auvlib.book.figures` and use its helpers.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> import numpy as np
>>> from auvlib.book import long_time_step_figure
>>> t = np.geomspace(0.01, 1e3, 50)
>>> fig = long_time_step_figure({"first order": (t, 1 - np.exp(-t))}, claimed=1.5)
>>> fig.axes[0].get_xscale()
'log'
>>> plt.close(fig)
"""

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

    Layout as :func:`auvlib.book.figures.closed_loop_step_figure`: depth (top) with the 1 m
    reference and, if given, a dashed line at ``claimed``; fin angle in degrees (bottom) with the
    stern-plane limit ``limit_deg`` (not applied); first ``zoom`` seconds left, all right.

    Parameters
    ----------
    responses : dict
        ``{label: response}``, each a dict with ``t`` (s), ``z`` (m), ``theta`` (rad) and ``u``
        (rad), from :func:`auvlib.control.analysis.closed_loop_step`.
    claimed : float, optional
        The value (m) at which the paper says its mixed design settles.
    title : str
        First line of the figure title.
    claimed_label : str
        Legend entry of the claimed value; default "paper's settling value (… m)".
    suptitle : str
        Second line of the figure title.
    fin_t_max : float, optional
        The old name of ``zoom`` (used if given).
    zoom : float or None
        Length (s) of the zoomed left column; None for one column.
    limit_deg : float, optional
        The stern-plane limit drawn for reference (degrees); default 25° (``data/weights.json``).

    Returns
    -------
    matplotlib.figure.Figure
        Two rows of one or two panels, legend below; ``fin_scale`` as for
        :func:`~auvlib.book.figures.closed_loop_step_figure`.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import mixed_step_figure
    >>> from auvlib.control import closed_loop_step
    >>> from auvlib.study import h2_design_for, paper_parameters
    >>> study = paper_parameters()
    >>> step = closed_loop_step(h2_design_for(study).K, study.plant_ss())
    >>> fig = mixed_step_figure({"H2 / LQG": step}, claimed=1.5, title="Fig. 10")
    >>> (
    ...     len(fig.axes),
    ...     bool(fig.axes[0].get_ylim()[1] > 1.5),
    ... )  # the depth axis shows the claimed value
    (4, True)
    >>> plt.close(fig)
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
    r"""Unit depth step on a logarithmic time axis, out to where the slow closed-loop mode has settled.

    The end of Fig. 10 (30 s) is marked; the near-cancelled integrator of the loops creeps to
    1 m over about :math:`1/\varepsilon` seconds.

    Parameters
    ----------
    curves : dict
        ``{label: (t, z)}``: times (s, positive, for the log axis) and depths (m), e.g. from
        :func:`auvlib.control.mixed.step_value` on a log-spaced time grid.
    claimed : float, optional
        The value (m) at which the paper says its mixed design settles, drawn dashed.
    title : str
        Axes title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel with a log time axis, legend below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import long_time_step_figure
    >>> from auvlib.control import step_value
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> design = hinf_design_for(paper_parameters())
    >>> t = np.geomspace(0.01, 1e7, 20)
    >>> fig = long_time_step_figure(
    ...     {"H∞": (t, [step_value(design, x) for x in t])}, claimed=1.5
    ... )
    >>> fig.axes[0].get_xlim() == (0.01, 1e7)
    True
    >>> plt.close(fig)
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

    Log–log axes with ticks at 1, 2, 3 and 5 per decade.

    Parameters
    ----------
    fronts : dict
        ``{label: entry}``; ``entry`` has ``front`` (a DataFrame from
        :func:`auvlib.study.mixed_search.pareto_front`) and optionally ``h2_floor`` (the
        pure-H2 optimum of the H2 channel, drawn as a dotted horizontal line)
        and ``gamma_floor`` (the pure-H∞ optimum of the H∞ channel, a dotted
        vertical line). The front is the LMI bound ``h2_bound`` against the
        imposed ``gamma_limit`` (solid), for the rows with ``status`` "ok"; the recomputed
        norms of the same controllers (``hinf_norm``, ``h2_norm``) are the small open circles.
    paper_point : (float, float), optional
        The paper's (‖T∞‖∞, ‖T2‖2), drawn as a star.
    title : str
        Axes title.
    xlim, ylim : (float, float), optional
        Axis limits (positive: log axes).

    Returns
    -------
    matplotlib.figure.Figure
        One panel, legend below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import pandas as pd
    >>> from auvlib.book import pareto_figure
    >>> front = pd.DataFrame(
    ...     {
    ...         "status": ["ok", "ok", "failed"],
    ...         "gamma_limit": [1.0, 2.0, 4.0],
    ...         "h2_bound": [3.0, 2.0, float("nan")],
    ...         "hinf_norm": [0.99, 1.98, float("nan")],
    ...         "h2_norm": [2.9, 1.9, float("nan")],
    ...     }
    ... )
    >>> fig = pareto_figure(
    ...     {"all | all": {"front": front, "h2_floor": 1.5}}, paper_point=(0.94, 1.54)
    ... )
    >>> fig.axes[0].get_xscale(), len(fig.axes[0].get_legend_handles_labels()[1])
    ('log', 4)
    >>> plt.close(fig)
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
