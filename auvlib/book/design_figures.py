"""Figures of the design chapters.

The worst-case input, the weights against the loop functions, the weighted closed loop and the
reduced controller.
"""

from __future__ import annotations

import numpy as np

from .figures import (
    _figure,
    _legend_below,
    _panel_legend,
    _panels,
)


def worst_case_input_figure(response: dict, curves: dict, title: str = ""):
    """Eq. 12 in the time domain: a worst-case sinusoid and output/input energy ratios.

    Parameters
    ----------
    response : dict
        From :func:`auvlib.control.theory.sinusoid_response` (``t``, ``w``, ``z``) for
        the left panel.
    curves : dict
        ``{label: (T, ratio)}``: energy gain over [0, T] (T in s) divided by ‖G‖∞
        (:func:`auvlib.control.theory.worst_case_input_gain`), for the right panel.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels, each in its own subfigure with its legend below it.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import worst_case_input_figure
    >>> from auvlib.control import hinf_norm, second_order, sinusoid_response
    >>> G0 = second_order(wn=1.0, zeta=0.1)
    >>> w0 = hinf_norm(G0)[1]
    >>> response = sinusoid_response(G0, w0, np.array([1.0]), t_final=20.0, n=501)
    >>> fig = worst_case_input_figure(
    ...     response, {"G0": (np.array([10.0, 100.0]), np.array([0.5, 0.9]))}
    ... )
    >>> len(fig.axes)
    2
    >>> plt.close(fig)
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
    r""":math:`|S|`, :math:`|KS|`, :math:`|T|` against :math:`1/|W_i|` and :math:`\gamma/|W_i|`, eq. 16–18.

    With γ given, :math:`\gamma/|W_i|` is drawn too.
    Solid: the loop function; dashed: :math:`1/|W_i|`; dotted: :math:`\gamma/|W_i|` (one legend
    below the panels). The weights are evaluated from their polynomials, because :math:`W_3` is
    improper and has no state-space form.

    Parameters
    ----------
    loops : auvlib.control.loops.LoopFunctions
        S, KS and T of the loop (eq. 15).
    weights : auvlib.control.weights.Weights
        :math:`W_1`, :math:`W_2`, :math:`W_3` (eq. 18).
    gamma : float, optional
        The level γ of eq. 16.
    omega : array_like, optional
        Frequencies (rad/s); default 1400 points from 1e-3 to 1e4.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Three panels sharing the frequency axis.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import weights_versus_loops
    >>> from auvlib.control import loop_functions
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> study = paper_parameters()
    >>> design = hinf_design_for(study)
    >>> fig = weights_versus_loops(
    ...     loop_functions(design.plant, design.K), study.weights(), gamma=design.gamma
    ... )
    >>> [ax.get_title() for ax in fig.axes]
    ['$|S|$ vs $1/|W_1|$', '$|KS|$ (rad/m) vs $1/|W_2|$', '$|T|$ vs $1/|W_3|$']
    >>> plt.close(fig)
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
    """:math:`|W_1 S|`, :math:`|W_2 KS|`, :math:`|W_3 T|` and σ_max of the stack against γ (eq. 16–17).

    Parameters
    ----------
    cl : control.StateSpace
        The weighted closed loop with outputs z1, z2, z3 (eq. 17), e.g.
        ``design.P_exact.lft(design.K, 1, 1)``.
    gamma : float
        The level γ, drawn dashed.
    levels : dict, optional
        ``{label: level}`` drawn dotted (e.g. γ_opt and the paper's γ).
    omega : array_like, optional
        Frequencies (rad/s); default 1600 points from 1e-4 to 1e4.
    title : str
        Axes title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel, legend below.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import weighted_closed_loop
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> design = hinf_design_for(paper_parameters())
    >>> fig = weighted_closed_loop(
    ...     design.P_exact.lft(design.K, 1, 1), design.gamma, {"γ_opt": design.gamma_opt}
    ... )
    >>> len(fig.axes[0].lines)  # three channels, the stack, γ and γ_opt
    6
    >>> plt.close(fig)
    """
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
        ax.axhline(g, **_LEVEL_STYLES[j % len(_LEVEL_STYLES)], lw=1.1, label=f"{lab} = {g:.4g}")
    ax.set(xlabel="frequency ω (rad/s)", ylabel="gain", title=title, xlim=(omega[0], omega[-1]))
    ax.set_ylim(bottom=1e-3)
    if levels:
        _zoom_on_levels(ax, omega, np.linalg.svd(F, compute_uv=False)[:, 0], gamma, levels)
    _legend_below(fig, ax)
    return fig


# the levels other than γ (red, dashed): γ_opt, the paper's γ, ...
_LEVEL_STYLES = ({"color": "C4", "ls": ":"}, {"color": "0.3", "ls": "-."}, {"color": "C8", "ls": ":"})


def _zoom_on_levels(ax, omega, smax, gamma, levels):
    """An inset, on a linear gain axis, where σ_max comes within a per cent of the levels.

    γ_opt, γ and the paper's γ differ by half a per cent: on the log axis their lines are one.
    """
    values = [gamma, *levels.values()]
    lo, hi = min(values), max(values)
    pad = 0.6 * (hi - lo) if hi > lo else 0.01 * hi
    near = np.nonzero(smax >= lo - 4 * pad)[0]
    if near.size == 0:
        return
    sel = slice(max(near[0] - 1, 0), min(near[-1] + 2, omega.size))
    inset = ax.inset_axes([0.1, 0.06, 0.4, 0.3])
    inset.semilogx(omega[sel], smax[sel], "k", lw=1.6)
    inset.axhline(gamma, color="C3", ls="--", lw=1.1)
    for j, g in enumerate(levels.values()):
        inset.axhline(g, **_LEVEL_STYLES[j % len(_LEVEL_STYLES)], lw=1.3)
    inset.set_ylim(lo - pad, hi + pad)
    inset.tick_params(labelsize=7)
    inset.set_title(r"$\sigma_{\max}$ near γ, linear gain axis", fontsize=7)


def reduced_controller_figure(K, reduced: dict, closed_loops: dict, gamma: float, omega=None, title: str = ""):
    r"""Controller reduction: :math:`|K(j\omega)|` of the controllers and σ_max of their weighted closed loops.

    The full and the reduced controllers on the left, on the right the largest singular value of
    their weighted closed loops (eq. 17) against γ and 1 (eq. 16).

    Parameters
    ----------
    K : control.StateSpace
        The full controller.
    reduced : dict
        ``{label: reduced controller}``.
    closed_loops : dict
        The same labels (and the full one first) → weighted closed loop on the exact plant
        (eq. 17), as :func:`auvlib.book.design_tables.reduction_study` returns them.
    gamma : float
        The level γ, drawn dotted beside 1 (eq. 16).
    omega : array_like, optional
        Frequencies (rad/s); default 1400 points from 1e-3 to 1e4.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels (controllers, weighted loops), each with its legend below it.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import reduced_controller_figure, reduction_study
    >>> from auvlib.control import REDUCTION_METHODS
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> design = hinf_design_for(paper_parameters())
    >>> _, reduced, closed = reduction_study(design, 4, REDUCTION_METHODS)
    >>> fig = reduced_controller_figure(
    ...     design.K, reduced, closed, design.gamma, omega=np.logspace(-2, 3, 200)
    ... )
    >>> len(fig.axes)
    2
    >>> plt.close(fig)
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
