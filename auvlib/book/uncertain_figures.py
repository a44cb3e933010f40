"""Figures of the uncertain plant.

Open- and closed-loop steps over the Section 6 box and the sensitivity magnitudes (Figs 6–9).
"""

from __future__ import annotations

import numpy as np

from .figures import (
    ZOOM,
    _figure,
    _legend_below,
    _time_columns,
)


def uncertain_open_loop_steps(factors, vertices, t_final: float = 30.0, fin_deg: float = 1.0):
    r"""Fig. 3: open-loop depth response of the uncertain plant to a fin step.

    Parameters
    ----------
    factors : sequence of array_like
        Random samples of the uncertainty box: factors on (:math:`M_{\delta_s}`,
        :math:`M_{\dot q}`, :math:`M_\theta`) (:func:`auvlib.uncertain.uncertainty.sample_factors`).
    vertices : sequence of array_like
        The vertices of the box (:func:`auvlib.uncertain.uncertainty.vertex_factors`), dashed.
    t_final : float
        Horizon (s).
    fin_deg : float
        Size of the stern-plane step (degrees).

    Returns
    -------
    matplotlib.figure.Figure
        One panel: samples (blue), vertices (red, dashed) and the nominal plant (black).

    Raises
    ------
    ParameterError
        If a perturbation is not three factors (:mod:`auvlib.base.errors`).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import uncertain_open_loop_steps
    >>> from auvlib.uncertain import sample_factors, vertex_factors
    >>> fig = uncertain_open_loop_steps(
    ...     sample_factors(3, seed=1), vertex_factors()[:2], t_final=10.0
    ... )
    >>> len(fig.axes[0].lines)  # three samples, two vertices, the nominal
    6
    >>> plt.close(fig)
    """
    import control as ct

    from ..uncertain.perturbed import perturbed_plant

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


def uncertain_closed_loop_steps(K, factors, vertices, t_final: float = 30.0, speed=None, zoom: float | None = ZOOM):
    r"""Fig. 5: closed-loop unit depth steps of the uncertain system with controller K at ``speed``.

    Parameters
    ----------
    K : control.StateSpace
        The controller, u = K (r − z).
    factors, vertices : sequence of array_like
        Random samples and vertices of the uncertainty box (factors on :math:`M_{\delta_s}`,
        :math:`M_{\dot q}`, :math:`M_\theta`).
    t_final : float
        Horizon (s).
    speed : float, optional
        Forward speed U (m/s) of the perturbed plants; default the study's.
    zoom : float or None
        Left panel: the first ``zoom`` seconds; right panel the whole ``t_final`` (None: one panel).

    Returns
    -------
    matplotlib.figure.Figure
        One or two panels of depth (m), with the 1 m reference and a legend below.

    Raises
    ------
    ParameterError
        If a perturbation is not three factors, or ``speed`` is not positive
        (:mod:`auvlib.base.errors`).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from auvlib.book import uncertain_closed_loop_steps
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import sample_factors, vertex_factors
    >>> K = hinf_design_for(paper_parameters()).K
    >>> fig = uncertain_closed_loop_steps(
    ...     K, sample_factors(2, seed=1), vertex_factors()[:2], t_final=10.0, speed=1.0
    ... )
    >>> len(fig.axes)
    2
    >>> plt.close(fig)
    """
    from ..control.analysis import closed_loop_step
    from ..uncertain.perturbed import perturbed_state_space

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
    r"""Figs 6–7: :math:`|S(j\omega)|` of the perturbed loops at ``speed``, optionally the worst case in red.

    Absolute gain on log–log axes with :math:`|S| = 1` dotted (eq. 15).

    Parameters
    ----------
    K : control.StateSpace
        The controller.
    factors : sequence of array_like
        Random samples of the uncertainty box (blue).
    vertices : sequence of array_like
        Vertices of the box (green, dashed).
    worst : array_like, optional
        Factors of the worst case over the box
        (:func:`auvlib.uncertain.robust.optimise_worst_sensitivity`), drawn in red.
    omega : array_like, optional
        Frequencies (rad/s); default 1200 points from 1e-3 to 1e3.
    title : str
        Axes title.
    mark : float, optional
        A frequency (rad/s) to mark, e.g. the paper's 10² rad/s.
    speed : float, optional
        Forward speed U (m/s) of the perturbed plants.
    compare : dict, optional
        ``{label: controller}`` whose nominal :math:`|S|` is drawn too (a re-run of the study
        draws the paper's design beside its own).

    Returns
    -------
    matplotlib.figure.Figure
        One panel, legend below.

    Raises
    ------
    ParameterError
        If a perturbation is not three factors, or ``speed`` is not positive
        (:mod:`auvlib.base.errors`).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from auvlib.book import sensitivity_magnitudes
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import sample_factors, vertex_factors
    >>> K = hinf_design_for(paper_parameters()).K
    >>> omega = np.logspace(-2, 3, 200)
    >>> fig = sensitivity_magnitudes(
    ...     K, sample_factors(2, seed=1), vertex_factors()[:2], omega=omega, mark=100.0
    ... )
    >>> fig.axes[0].get_xscale(), fig.axes[0].get_yscale()
    ('log', 'log')
    >>> plt.close(fig)
    """
    from ..control.analysis import magnitude
    from ..control.loops import loop_functions
    from ..uncertain.perturbed import perturbed_plant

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
