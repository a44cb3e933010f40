"""theory_figures."""

from __future__ import annotations

import numpy as np

from .figures import (
    _figure,
    _legend_below,
    _panel_legend,
    _panels,
    _unit_line,
)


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
