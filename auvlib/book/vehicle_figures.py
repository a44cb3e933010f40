"""Figures of the vehicle chapters: runs on the nonlinear REMUS 100, the design space, the box.

Beyond the paper: depth changes of the autopilots on the nonlinear REMUS 100 model
(:class:`auvlib.vehicle.depth_run.DepthRun`), the rejection of a fin bias, and the
mixed-sensitivity designs over a grid of weights; Robust performance on the vehicle: the
REMUS box against the robust design's weights and the histograms of its Monte Carlo. They
follow the conventions of :mod:`auvlib.book.figures` and use its helpers.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from auvlib.book import vehicle_runs_figure
>>> from auvlib.vehicle import run_autopilot
>>> run, _ = run_autopilot("pid", speed=1.0, step=1.0, duration=20.0)
>>> fig = vehicle_runs_figure({"PID": run}, "1 m at 1 m/s")
>>> [ax.get_ylabel() for ax in fig.axes]
['depth z (m)', 'pitch θ (°)', 'fin δs (°)', 'fin rate (°/s)']
>>> plt.close(fig)
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from .figures import _figure, _legend_below, _unique_handles
from .uncertain_figures import _unit_line


def disturbance_figure(responses: dict, fin_bias_deg: float = 1.0):
    """Depth error after a constant fin bias (input disturbance), for ``{label: simulate_loop(...)}``.

    Parameters
    ----------
    responses : dict
        ``{label: response}``, each a dict with ``t`` (s) and ``z`` (m, the depth error for a
        zero reference), as :func:`auvlib.control.simulate.simulate_loop` returns with
        ``reference=0.0`` and an ``input_disturbance``.
    fin_bias_deg : float
        The bias (degrees), for the title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel with the zero reference dotted, legend below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import disturbance_figure
    >>> t = np.linspace(0.0, 100.0, 201)
    >>> fig = disturbance_figure(
    ...     {"integral action": {"t": t, "z": 0.05 * t * np.exp(-t / 10)}}, fin_bias_deg=1.0
    ... )
    >>> fig.axes[0].get_title()
    'Rejection of a 1° fin bias (input disturbance)'
    >>> plt.close(fig)
    """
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


def _power_of_ten(v: float) -> str:
    """``$10^{3}$`` for a power of ten, else the value with three digits."""
    k = np.log10(v)
    return f"$10^{{{int(round(k))}}}$" if abs(k - round(k)) < 1e-9 else f"{v:.3g}"


def design_space_figure(df, mark=None, mark_label: str = "this design", title: str = ""):
    """Contour maps of γ_opt, step overshoot and peak fin angle over a sweep's (W1 scale, W2) grid.

    Designs that failed or whose loop is unstable leave holes; the γ_opt = 1 contour (eq. 16)
    is drawn white where the panel crosses it, and the peak fin angle is on a log colour scale.
    Each panel's colour bar is below it; the legend is below the figure.

    Parameters
    ----------
    df : pandas.DataFrame
        A :func:`auvlib.study.sweep.run_sweep` table with one speed and one W3 scale: columns
        ``W1_scale``, ``W2``, ``gamma_opt``, ``overshoot`` (%), ``peak_fin_deg`` (positive) and
        ``closed_loop_stable``, at least two values of each axis.
    mark : (float, float), optional
        (W1 scale, W2) of a design to mark with a star.
    mark_label : str
        Its legend entry.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Three panels with their colour bars.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> import pandas as pd
    >>> from auvlib.book import design_space_figure
    >>> a, b = np.meshgrid([0.5, 1.0, 2.0], [5e-4, 1e-3, 2e-3])
    >>> df = pd.DataFrame({"W1_scale": a.ravel(), "W2": b.ravel()})
    >>> df["gamma_opt"] = 0.9 * np.sqrt(df["W1_scale"]) * (df["W2"] / 1e-3) ** 0.2
    >>> df["overshoot"], df["peak_fin_deg"] = 20.0 * df["W1_scale"], 3e4 * 1e-3 / df["W2"]
    >>> df["closed_loop_stable"] = True
    >>> fig = design_space_figure(df, mark=(1.0, 1e-3), mark_label="paper's design")
    >>> [ax.get_title() for ax in fig.axes[:3]]
    ['γ_opt', 'step overshoot (%)', 'peak fin angle (deg)']
    >>> plt.close(fig)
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
        if scale == "log":  # the decades inside the range, as powers of ten (not 3.08e+03)
            decades = 10.0 ** np.arange(np.ceil(np.log10(levels[0])), np.floor(np.log10(levels[-1])) + 1)
            if decades.size == 0:
                decades = levels[[0, -1]]
            cb.set_ticks(decades, labels=[_power_of_ten(v) for v in decades])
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


#: Each autopilot's colour in every figure of the book, so that a run keeps its colour
#: from one figure to the next (other labels take the colours after these).
AUTOPILOT_COLOURS = {"paper": "C0", "study": "C1", "pid": "C2", "robust": "C3"}
#: The autopilots' names in the legends.
AUTOPILOT_NAMES = {
    "paper": "paper's H∞ controller",
    "study": "study H∞ autopilot",
    "pid": "PID baseline",
    "robust": "design for the box",
}


def run_colours(labels) -> dict:
    """``{label: colour}``: ``AUTOPILOT_COLOURS`` for the autopilots, the next colours for others.

    Parameters
    ----------
    labels : iterable of str
        The labels of the runs, in legend order.

    Returns
    -------
    dict
        A matplotlib colour per label.

    Examples
    --------
    >>> from auvlib.book.vehicle_figures import run_colours
    >>> run_colours(["study", "pid"]), run_colours(["pid", "study"])["study"]
    ({'study': 'C1', 'pid': 'C2'}, 'C1')
    >>> run_colours(["with anti-windup", "without anti-windup"])
    {'with anti-windup': 'C4', 'without anti-windup': 'C5'}
    """
    out, spare = {}, (f"C{k}" for k in range(len(AUTOPILOT_COLOURS), 10))
    for label in labels:
        out[label] = AUTOPILOT_COLOURS.get(label) or next(spare)
    return out


def vehicle_runs_figure(runs: dict, title: str = "", t_max: float | None = None):
    """Depth, pitch, fin angle and fin rate of runs on the REMUS 100 model (chapter Beyond the paper).

    Parameters
    ----------
    runs : dict
        Label → :class:`auvlib.vehicle.depth_run.DepthRun`.
    title : str
        Figure title.
    t_max : float, optional
        End of the time axis (s); default the longest run.

    Returns
    -------
    matplotlib.figure.Figure
        Four panels sharing the time axis: depth (with the reference, deeper lower on the
        page), pitch, the actual fin angle with the stern-plane limit, and the fin rate with the
        servo's rate limit (if the vehicle has one); one legend below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import vehicle_runs_figure
    >>> from auvlib.vehicle import run_autopilot
    >>> run, _ = run_autopilot("pid", speed=1.0, step=1.0, duration=20.0)
    >>> fig = vehicle_runs_figure({"PID": run}, t_max=10.0)
    >>> len(fig.axes), fig.axes[3].get_xlim() == (0.0, 10.0)
    (4, True)
    >>> plt.close(fig)
    """
    fig, axes = _figure(4, 1, height=6.4, sharex=True)
    first = next(iter(runs.values()))
    colours = run_colours(runs)
    for label, r in runs.items():
        t = np.asarray(r.t)
        colour = colours[label]
        axes[0].plot(t, r.depth, color=colour, label=AUTOPILOT_NAMES.get(label, label))
        axes[1].plot(t, np.degrees(r.pitch), color=colour)
        axes[2].plot(t, np.degrees(r.fin), color=colour)
        rate = np.gradient(np.degrees(np.asarray(r.fin)), t)
        axes[3].plot(t, rate, color=colour, lw=0.8)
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
    r"""The REMUS box spread against the study weights, per loop (:func:`~auvlib.study.box_weights.weight_coverage`).

    Top row: the largest relative deviation :math:`|G/G_0 - 1|` of the box's plants from the
    nominal and the design's :math:`|W_3|/\gamma'` (the multiplicative uncertainty the loop
    tolerates where :math:`|S|` is small) and :math:`|W_1|/\gamma'`. Bottom row: the coverage
    ratio; the weights cover the box where it is ≤ 1 (shaded where it is not).

    Parameters
    ----------
    coverage : dict
        ``omega`` (rad/s) and, for ``"inner"`` (pitch loop u → θ) and ``"outer"`` (depth loop
        θ_ref → z), a dict with the arrays ``spread``, ``W3``, ``W1``, ``coverage`` and the
        scalar ``gamma`` (γ′ of the loop's design).
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Two rows by two columns (pitch loop, depth loop), legend below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import box_weight_figure
    >>> w = np.logspace(-2, 2, 50)
    >>> loop = {"spread": 0.3 + 0 * w, "W3": w / (1 + w), "W1": 1 / (1 + w), "gamma": 0.9}
    >>> loop["coverage"] = loop["spread"] / loop["W3"]
    >>> fig = box_weight_figure({"omega": w, "inner": loop, "outer": loop})
    >>> [ax.get_title() for ax in fig.axes[:2]]
    ['pitch loop u → θ (γ′ = 0.90)', 'depth loop θ_ref → z (γ′ = 0.90)']
    >>> plt.close(fig)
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

    Only the controllable random samples are drawn (reversed ones and the corners are left out);
    values beyond the bins are drawn in the edge bins.

    Parameters
    ----------
    outcomes : pandas.DataFrame
        :func:`auvlib.study.box_study.requirement_outcomes` rows: ``speed``, ``step``,
        ``reversed``, ``set``, ``kind`` (``"study"``, ``"robust"``, ``"pid"``) and ``metric``.
    metric : str
        The column to histogram.
    xlabel : str
        Its axis label.
    limit : float or str, optional
        A limit drawn dashed: a number, or a column name of per-run limits whose smallest value
        in the case is drawn.
    title : str
        Figure title.
    bins : int
        Number of bins.

    Returns
    -------
    matplotlib.figure.Figure
        One row per step (largest first), one column per speed, shared y per row.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import pandas as pd
    >>> from auvlib.book import box_histograms
    >>> outcomes = pd.DataFrame(
    ...     {
    ...         "speed": [1.0, 1.0, 2.5, 2.5],
    ...         "step": [10.0] * 4,
    ...         "reversed": [False] * 4,
    ...         "set": ["sample"] * 4,
    ...         "kind": ["study", "pid", "study", "pid"],
    ...         "max_pitch_deg": [18.0, 25.0, 12.0, 31.0],
    ...     }
    ... )
    >>> fig = box_histograms(outcomes, "max_pitch_deg", "max |θ| (°)", limit=30.0, bins=5)
    >>> [ax.get_title() for ax in fig.axes]
    ['10 m at 1 m/s', '10 m at 2.5 m/s']
    >>> plt.close(fig)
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
            for k in kinds:
                v = vals[k]
                ax.hist(
                    np.clip(v, edges[0], edges[-1]),
                    bins=edges,
                    histtype="step",
                    lw=1.4,
                    color=AUTOPILOT_COLOURS[k],
                    label=AUTOPILOT_NAMES[k],
                )
            if limit is not None:
                lim = float(g[limit].min()) if isinstance(limit, str) else float(limit)
                ax.axvline(lim, color="k", ls="--", lw=1.2, label="limit")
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
    """Depth, pitch, fin angle and fin rate of runs (:func:`vehicle_runs_figure`), optionally to a file.

    With ``path`` the Matplotlib backend is switched to Agg, the figure written there (PNG) and
    closed: for the command line, which has no display.

    Parameters
    ----------
    runs : dict
        Label → :class:`auvlib.vehicle.depth_run.DepthRun`.
    path : str or os.PathLike, optional
        Where to write the figure.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (closed if it was written).

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from auvlib.book import plot_runs
    >>> from auvlib.vehicle import run_autopilot
    >>> run, _ = run_autopilot("pid", speed=1.0, step=1.0, duration=20.0)
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     fig = plot_runs({"PID": run}, Path(tmp) / "runs.png")
    ...     (Path(tmp) / "runs.png").stat().st_size > 0
    True
    """
    import matplotlib

    if path is not None:
        matplotlib.use("Agg")

    fig = vehicle_runs_figure(runs)
    if path is not None:
        fig.savefig(path)
        plt.close(fig)
    return fig
