"""Figures of the H∞-theory and results chapters: singular values (Fig. 8) and the γ level sets of eq. 14.

They follow the conventions of :mod:`auvlib.book.figures` and use its helpers.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> import numpy as np
>>> from auvlib.book import singular_value_plot
>>> from auvlib.control import loop_functions
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> design = hinf_design_for(paper_parameters())
>>> loops = loop_functions(design.plant, design.K)
>>> fig = singular_value_plot(
...     {"σ(S)": loops.S, "σ(T)": loops.T}, omega=np.logspace(-2, 3, 200)
... )
>>> fig.axes[0].get_ylabel()
'σ(S(jω)), σ(T(jω)) (gain)'
>>> plt.close(fig)
"""

from __future__ import annotations

import numpy as np

from .figures import _figure, _legend_below, _panel_legend, _panels
from .uncertain_figures import _unit_line


def _jw_label(label: str) -> str:
    """'σ(S)' → 'σ(S(jω))'; other labels unchanged."""
    if label.endswith(")") and "(jω)" not in label and "(" in label:
        return label[:-1] + "(jω))"
    return label


def singular_value_plot(loops: dict, omega=None, title: str = "Fig. 8 — singular values of S and T"):
    """Fig. 8: σ(S(jω)) and σ(T(jω)) for ``{label: system}``, absolute gain on log–log axes like Figs 6–7.

    The largest singular value of each system is drawn, with σ = 1 dotted; a label "σ(S)"
    becomes "σ(S(jω))".

    Parameters
    ----------
    loops : dict
        ``{label: system}``, e.g. S and T of :func:`auvlib.control.loops.loop_functions`.
    omega : array_like, optional
        Frequencies (rad/s); default 1200 points from 1e-3 to 1e3.
    title : str
        Axes title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel, legend below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import singular_value_plot
    >>> from auvlib.control import second_order
    >>> fig = singular_value_plot(
    ...     {"σ(G0)": second_order(wn=1.0, zeta=0.1)}, omega=np.logspace(-1, 1, 100)
    ... )
    >>> [t.get_text() for t in fig.legends[0].get_texts()]  # the legend is below the axes
    ['σ(G0(jω))', 'σ = 1']
    >>> plt.close(fig)
    """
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


def sigma_level_sets(panels: dict, title: str = ""):
    """σ_max(G(jω)) with γ levels and the Hamiltonian's imaginary-axis crossings (eq. 14).

    Each level is a horizontal line, and the frequencies in the plotted range where H(γ) has
    an eigenvalue jω (from :func:`auvlib.control.theory.imaginary_axis_crossings`) are circles on
    it: they land where σ_max crosses the level. Linear gain axis, so that nearby levels stay
    apart.

    Parameters
    ----------
    panels : dict
        ``{panel title: panel}``; a panel is a dict with ``sys`` (a stable system), ``levels``
        (``{label: γ}``) and optionally ``omega`` (rad/s; default 1500 points from 1e-2 to 1e2)
        and ``ylim``.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel per entry, side by side, each in its own subfigure with its legend below
        (each level's entry says how many crossings it has).

    Raises
    ------
    ValueError
        If a level does not exceed the high-frequency gain ‖D‖ of its system.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import sigma_level_sets
    >>> from auvlib.control import hinf_norm, second_order
    >>> G0 = second_order(wn=1.0, zeta=0.1)
    >>> n0 = hinf_norm(G0)[0]
    >>> levels = {"0.9 ‖G0‖∞": 0.9 * n0, "1.05 ‖G0‖∞": 1.05 * n0}
    >>> fig = sigma_level_sets(
    ...     {"G0": {"sys": G0, "levels": levels, "omega": np.logspace(-1, 1, 200)}}
    ... )
    >>> [t.get_text() for t in fig.subfigs[0].legends[0].get_texts()][1:]
    ['0.9 ‖G0‖∞: 2 crossing(s)', '1.05 ‖G0‖∞: 0 crossing(s)']
    >>> plt.close(fig)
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
