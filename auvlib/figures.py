"""Figures of the study (paper Figs 3–11 and the extra ones), drawn from ``auvlib`` results.

Each function takes the objects to plot, draws on a new or given Matplotlib
axes and returns the figure, so chapters stay one call per figure.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

plt.rcParams.update(
    {
        "figure.dpi": 110,
        "savefig.dpi": 110,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "figure.figsize": (7.0, 3.6),
        "legend.fontsize": 8,
    }
)


def _axes(ax, ncols=1, figsize=None):
    if ax is not None:
        return ax.figure, ax
    fig, ax = plt.subplots(1, ncols, figsize=figsize, layout="constrained")
    return fig, ax


def open_loop_responses(pitch_tf, depth_tf, t_final: float = 20.0, fin_deg: float = 1.0):
    """Open-loop fin-step responses (δs = ``fin_deg`` degrees): pitch θ (eq. 9) and depth z (eq. 9 × eq. 11)."""
    import control as ct

    t = np.linspace(0, t_final, 2001)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.5, 3.2), layout="constrained")
    u = np.radians(fin_deg)
    rp = ct.step_response(pitch_tf * u, t)
    rd = ct.step_response(depth_tf * u, t)
    a1.plot(t, np.degrees(np.squeeze(rp.outputs)), label=f"θ for δs = {fin_deg:g}°")
    a1.set(xlabel="time (s)", ylabel="pitch angle θ (deg)", title="Open loop: pitch (eq. 9)")
    a2.plot(t, np.squeeze(rd.outputs), color="C1", label=f"z for δs = {fin_deg:g}°")
    a2.set(xlabel="time (s)", ylabel="depth z (m, down)", title="Open loop: depth (eq. 9 × eq. 11)")
    for a in (a1, a2):
        a.legend()
    return fig


def bode_magnitude(systems: dict, omega=None, ax=None, title: str = "", ylabel: str = "magnitude (dB)"):
    """|G(jω)| in dB for a dict ``{label: system}``; dashed lines for labels starting with '1/'."""
    from .analysis import magnitude

    omega = np.logspace(-3, 3, 600) if omega is None else omega
    fig, ax = _axes(ax)
    for label, sys in systems.items():
        ls = "--" if label.startswith("1/") else "-"
        ax.semilogx(omega, 20 * np.log10(magnitude(sys, omega)), ls, label=label)
    ax.set(xlabel="frequency ω (rad/s)", ylabel=ylabel, title=title)
    ax.legend()
    return fig


# --- results (paper Figs 3-11) ---------------------------------------------------------------------


def uncertain_open_loop_steps(factors, vertices, t_final: float = 30.0, fin_deg: float = 1.0):
    """Fig. 3: open-loop depth response of the uncertain plant to a fin step."""
    import control as ct

    from .uncertainty import perturbed_plant

    t = np.linspace(0, t_final, 1501)
    u = np.radians(fin_deg)
    fig, ax = _axes(None)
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
        title=f"Fig. 3 — uncertain depth system, open loop, δs = {fin_deg:g}° step",
    )
    ax.legend()
    return fig


def closed_loop_step_figure(responses: dict, title: str, show_pitch: bool = False, fin_limit=None):
    """Closed-loop unit depth steps (Figs 4, 9, 10, 11): depth (or pitch) and fin angle.

    ``responses`` maps a label to a dict with ``t``, ``z``, ``theta``, ``u``.
    """
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.5, 3.3), layout="constrained")
    for i, (label, r) in enumerate(responses.items()):
        y = np.degrees(r["theta"]) if show_pitch else r["z"]
        a1.plot(r["t"], y, color=f"C{i}", label=label)
        a2.plot(r["t"], np.degrees(r["u"]), color=f"C{i}", label=label)
    if not show_pitch:
        a1.axhline(1.0, color="0.5", ls=":", lw=1, label="reference (1 m)")
    if fin_limit is not None:
        for sgn in (1, -1):
            a2.axhline(sgn * np.degrees(fin_limit), color="C3", ls="--", lw=1, label="fin limit" if sgn > 0 else None)
    a1.set(xlabel="time (s)", ylabel="pitch angle θ (deg)" if show_pitch else "depth z (m, down)", title=title)
    a2.set(xlabel="time (s)", ylabel="fin angle δs (deg)", title="stern-plane command")
    if max(np.max(np.abs(np.degrees(r["u"]))) for r in responses.values()) > 200:
        # unbounded designs command thousands of degrees: keep realistic angles readable too
        a2.set_yscale("symlog", linthresh=50)
        lo, hi = a2.get_ylim()
        ticks = [t for t in (-1e5, -1e4, -1e3, -1e2, -25, 0, 25, 1e2, 1e3, 1e4, 1e5) if lo <= t <= hi]
        a2.set_yticks(ticks, [f"{t:g}" for t in ticks])
        a2.set_ylabel("fin angle δs (deg, symlog)")
    a1.legend()
    a2.legend()
    return fig


def uncertain_closed_loop_steps(K, factors, vertices, t_final: float = 30.0, speed=None):
    """Fig. 5: closed-loop unit depth steps of the uncertain system with controller K at ``speed``."""
    from .analysis import closed_loop_step
    from .uncertainty import perturbed_state_space

    fig, ax = _axes(None)
    for i, f in enumerate(factors):
        r = closed_loop_step(K, perturbed_state_space(f, speed=speed), t_final=t_final)
        ax.plot(r["t"], r["z"], color="C0", alpha=0.45, lw=0.9, label="random samples" if i == 0 else None)
    for i, f in enumerate(vertices):
        r = closed_loop_step(K, perturbed_state_space(f, speed=speed), t_final=t_final)
        ax.plot(r["t"], r["z"], color="C3", ls="--", lw=0.9, label="vertices of the box" if i == 0 else None)
    r = closed_loop_step(K, perturbed_state_space(speed=speed), t_final=t_final)
    ax.plot(r["t"], r["z"], color="k", lw=1.6, label="nominal")
    ax.axhline(1.0, color="0.5", ls=":", lw=1)
    ax.set(
        xlabel="time (s)",
        ylabel="depth z (m, down)",
        title="Fig. 5 — uncertain depth system with the H∞ controller, unit step",
    )
    ax.legend()
    return fig


def sensitivity_magnitudes(
    K, factors, vertices=(), worst=None, omega=None, title: str = "", mark=None, speed=None, compare=None
):
    """Figs 6–7: |S(jω)| of the perturbed loops at ``speed`` (log-log), optionally the worst case in red.

    ``compare`` maps labels to other controllers whose nominal |S| is drawn too (a re-run
    of the study draws the paper's design beside its own).
    """
    from .analysis import magnitude
    from .loops import loop_functions
    from .uncertainty import perturbed_plant

    omega = np.logspace(-3, 3, 1200) if omega is None else omega
    fig, ax = _axes(None)
    for i, f in enumerate(factors):
        ax.loglog(
            omega,
            magnitude(loop_functions(perturbed_plant(f, speed=speed), K).S, omega),
            color="C0",
            alpha=0.4,
            lw=0.8,
            label="random samples" if i == 0 else None,
        )
    for i, f in enumerate(vertices):
        ax.loglog(
            omega,
            magnitude(loop_functions(perturbed_plant(f, speed=speed), K).S, omega),
            color="C2",
            ls="--",
            lw=0.8,
            label="vertices" if i == 0 else None,
        )
    ax.loglog(
        omega, magnitude(loop_functions(perturbed_plant(speed=speed), K).S, omega), color="k", lw=1.5, label="nominal"
    )
    for i, (label, Kc) in enumerate((compare or {}).items()):
        S = loop_functions(perturbed_plant(speed=speed), Kc).S
        ax.loglog(omega, magnitude(S, omega), color=f"C{4 + i}", lw=1.5, ls="-.", label=f"nominal, {label}")
    if worst is not None:
        ax.loglog(
            omega,
            magnitude(loop_functions(perturbed_plant(worst, speed=speed), K).S, omega),
            color="C3",
            lw=1.8,
            label="worst case over the box",
        )
    if mark is not None:
        ax.axvline(mark, color="0.4", ls=":", lw=1, label=f"paper's peak, {mark:g} rad/s")
    ax.set(xlabel="frequency ω (rad/s)", ylabel="|S(jω)|", title=title)
    ax.legend()
    return fig


def singular_value_plot(loops: dict, omega=None, title: str = "Fig. 8 — singular values of S and T"):
    """Fig. 8: σ(S(jω)) and σ(T(jω)) for ``{label: system}``, log-log like Figs 6–7."""
    from .analysis import singular_values

    omega = np.logspace(-3, 3, 1200) if omega is None else omega
    fig, ax = _axes(None)
    for label, sys in loops.items():
        sv = singular_values(sys, omega)
        ax.loglog(omega, sv[:, 0], label=label)
    ax.axhline(1.0, color="0.5", ls=":", lw=1)
    ax.set(xlabel="frequency ω (rad/s)", ylabel="singular value", title=title)
    ax.legend(loc="lower left")
    return fig


# --- H∞ theory and mixed-sensitivity chapters (eq. 12–18) ----------------------------------------------


def sigma_level_sets(panels: dict, title: str = ""):
    """σ_max(G(jω)) with γ levels and the Hamiltonian's imaginary-axis crossings (eq. 14).

    ``panels`` maps a panel title to a dict with ``sys``, ``levels`` (``{label:
    γ}``) and optionally ``omega`` and ``ylim``.  Each level is a horizontal
    line, and the frequencies in the plotted range where H(γ) has an
    eigenvalue jω (from :func:`auvlib.theory.imaginary_axis_crossings`) are
    circles on it.  Linear gain axis, so that nearby levels stay apart.
    """
    from .theory import imaginary_axis_crossings, sigma_max

    n = len(panels)
    fig, axes = plt.subplots(1, n, figsize=(7.4, 3.4), layout="constrained", squeeze=False)
    for ax, (label, p) in zip(axes[0], panels.items(), strict=True):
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
        ax.set(xlabel="frequency ω (rad/s)", ylabel="largest singular value (gain)", title=label)
        ax.legend(loc="lower left")
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def worst_case_input_figure(response: dict, curves: dict, title: str = ""):
    """Eq. 12 in the time domain: a worst-case sinusoid and output/input energy ratios.

    Parameters
    ----------
    response : dict
        From :func:`auvlib.theory.sinusoid_response` (``t``, ``w``, ``z``) for
        the left panel.
    curves : dict
        ``{label: (T, ratio)}``: energy gain over [0, T] divided by ‖G‖∞.
    """
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.4, 3.3), layout="constrained")
    a1.plot(response["t"], response["w"][:, 0], color="C0", lw=1.0, label="input w(t)")
    a1.plot(response["t"], response["z"][:, 0], color="C1", lw=1.2, label="output z(t)")
    a1.set(xlabel="time (s)", ylabel="signal (input units)", title="worst-case sinusoid, from rest")
    a1.legend(loc="lower left")
    for i, (label, (T, ratio)) in enumerate(curves.items()):
        a2.semilogx(T, ratio, "o-", color=f"C{i + 2}", ms=3.5, label=label)
    a2.axhline(1.0, color="k", ls=":", lw=1, label="‖G‖∞ (eq. 12 supremum)")
    a2.set(xlabel="horizon T (s)", ylabel="‖z‖₂ / ‖w‖₂ on [0, T]  ÷ ‖G‖∞", title="energy gain (eq. 12–13)")
    a2.set_ylim(0.0, 1.08)
    a2.legend(loc="lower right", bbox_to_anchor=(1.0, 0.3))
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def weights_versus_loops(loops, weights, gamma=None, omega=None, title: str = ""):
    """|S|, |KS|, |T| against 1/|W1|, 1/|W2|, 1/|W3| (and γ/|Wi| if γ is given), eq. 16–18.

    ``loops`` is a :class:`auvlib.loops.LoopFunctions`, ``weights`` a
    :class:`auvlib.weights.Weights`.
    """
    from .analysis import magnitude

    omega = np.logspace(-3, 4, 1400) if omega is None else omega
    fig, axes = plt.subplots(1, 3, figsize=(7.4, 3.2), layout="constrained", sharex=True)
    rows = (("S", loops.S, weights.W1, "W_1"), ("KS", loops.KS, weights.W2, "W_2"), ("T", loops.T, weights.W3, "W_3"))
    for ax, (name, sys, W, wname) in zip(axes, rows, strict=True):
        # evaluate the weight's polynomials directly: W3 is improper and has no state-space form
        jw = 1j * omega
        inv = np.abs(np.polyval(W.den[0][0], jw) / np.polyval(W.num[0][0], jw))
        ax.loglog(omega, magnitude(sys, omega), "C0", lw=1.5, label=f"$|{name}|$")
        ax.loglog(omega, inv, "C3--", lw=1.1, label=f"$1/|{wname}|$")
        if gamma is not None:
            ax.loglog(omega, gamma * inv, "C3:", lw=1.1, label=f"$\\gamma/|{wname}|$")
        # the inverse weights grow without bound; keep the loop function in view
        ax.set_ylim(top=30.0 * max(float(np.max(magnitude(sys, omega))), float(np.min(inv))))
        ax.set(xlabel="ω (rad/s)", title=f"${name}$ vs ${wname}$")
        ax.legend(loc="best")
    axes[0].set_ylabel("magnitude (gain)")
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def weighted_closed_loop(cl, gamma: float, levels: dict | None = None, omega=None, title: str = ""):
    """|W1 S|, |W2 KS|, |W3 T| and σ_max of the stack ``cl`` (outputs z1, z2, z3) against γ (eq. 16–17)."""
    from .norms import freqresp_matrix

    omega = np.logspace(-4, 4, 1600) if omega is None else omega
    F = freqresp_matrix(cl, omega)
    fig, ax = _axes(None)
    names = ("$|W_1 S|$", "$|W_2 KS|$", "$|W_3 T|$")
    for i in range(F.shape[1]):
        ax.loglog(omega, np.abs(F[:, i, 0]), color=f"C{i}", lw=1.1, label=names[i] if i < 3 else f"z{i + 1}")
    ax.loglog(omega, np.linalg.svd(F, compute_uv=False)[:, 0], "k", lw=1.8, label=r"$\sigma_{\max}$ of the stack")
    ax.axhline(gamma, color="C3", ls="--", lw=1.1, label=f"γ = {gamma:.4g}")
    for j, (lab, g) in enumerate((levels or {}).items()):
        ax.axhline(g, color=f"C{4 + j}", ls=":", lw=1.1, label=f"{lab} = {g:.4g}")
    ax.set(xlabel="frequency ω (rad/s)", ylabel="gain", title=title)
    ax.set_ylim(bottom=1e-3)
    ax.legend(loc="lower left", ncols=2)
    return fig


def reduced_controller_figure(K, reduced: dict, closed_loops: dict, gamma: float, omega=None, title: str = ""):
    """Controller reduction: |K(jω)| of the full and reduced controllers, and σ_max of their weighted closed loops.

    ``reduced`` maps a label to a reduced controller, ``closed_loops`` the same
    labels (plus the full one) to the weighted closed loop on the exact plant.
    """
    from .analysis import magnitude
    from .theory import sigma_max

    omega = np.logspace(-3, 4, 1400) if omega is None else omega
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.4, 3.4), layout="constrained", sharex=True)
    a1.loglog(omega, magnitude(K, omega), "k", lw=2.0, label=f"full, order {K.nstates}")
    for i, (label, Kr) in enumerate(reduced.items()):
        a1.loglog(omega, magnitude(Kr, omega), color=f"C{i}", lw=1.1, ls="--", label=label)
    a1.set(xlabel="frequency ω (rad/s)", ylabel="|K(jω)| (rad/m)", title="controllers")
    a1.legend(loc="lower right")
    for i, (label, cl) in enumerate(closed_loops.items()):
        color = "k" if i == 0 else f"C{i - 1}"
        a2.loglog(omega, sigma_max(cl, omega), color=color, lw=2.0 if i == 0 else 1.1, label=label)
    a2.axhline(gamma, color="C3", ls=":", lw=1, label=f"γ = {gamma:.4g}")
    a2.axhline(1.0, color="0.4", ls="-.", lw=1, label="1 (eq. 16)")
    a2.set(
        xlabel="frequency ω (rad/s)", ylabel=r"$\sigma_{\max}$ of $[W_1S; W_2KS; W_3T]$", title="weighted closed loops"
    )
    a2.legend(loc="lower left")
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


# --- mixed H2/H∞ chapter (Section 6, Fig. 10) ------------------------------------------------------


def mixed_step_figure(
    responses: dict,
    claimed: float | None = None,
    title: str = "",
    claimed_label: str = "",
    suptitle: str = "",
    fin_t_max: float | None = 5.0,
):
    """Fig. 10: unit depth steps of several controllers, with the paper's claimed settling value.

    ``responses`` maps a label to a dict with ``t``, ``z``, ``u`` (from
    :func:`auvlib.analysis.closed_loop_step`).  Left: depth with the 1 m
    reference and, if given, a dashed line at ``claimed`` (m).  Right: fin
    angle in degrees on a symmetric-log axis (the designs' initial fin kicks
    differ by orders of magnitude), over the first ``fin_t_max`` seconds.
    """
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.6, 3.6), layout="constrained")
    for i, (label, r) in enumerate(responses.items()):
        a1.plot(r["t"], r["z"], color=f"C{i}", lw=1.3 if i == 0 else 1.0, label=label)
        a2.plot(r["t"], np.degrees(r["u"]), color=f"C{i}", lw=1.3 if i == 0 else 1.0, label=label)
    a1.axhline(1.0, color="0.5", ls=":", lw=1, label="reference (1 m)")
    if claimed is not None:
        a1.axhline(
            claimed, color="C3", ls="--", lw=1.2, label=claimed_label or f"paper's settling value ({claimed:g} m)"
        )
    top = max(float(np.max(r["z"])) for r in responses.values())
    a1.set_ylim(0.0, 1.12 * max(top, claimed or 0.0))
    a1.set(xlabel="time (s)", ylabel="depth z (m, down)", title=title)
    a2.set_yscale("symlog", linthresh=1.0)
    a2_title = "stern-plane command"
    if fin_t_max is not None:
        a2.set_xlim(0.0, fin_t_max)
        a2_title += f" (first {fin_t_max:g} s)"
    a2.set(xlabel="time (s)", ylabel="fin angle δs (deg, symlog)", title=a2_title)
    a1.legend(loc="lower right")
    a2.legend(loc="upper right")
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
    return fig


def long_time_step_figure(curves: dict, claimed: float | None = None, title: str = ""):
    """Unit depth step on a logarithmic time axis, out to where the slow closed-loop mode has settled.

    ``curves`` maps a label to ``(t, z)`` arrays (e.g. from
    :func:`auvlib.mixed.step_value` on a log-spaced time grid).
    """
    fig, ax = _axes(None)
    for i, (label, (t, z)) in enumerate(curves.items()):
        ax.semilogx(t, z, color=f"C{i}", lw=1.3 if i == 0 else 1.0, label=label)
    ax.axhline(1.0, color="0.5", ls=":", lw=1, label="reference (1 m)")
    if claimed is not None:
        ax.axhline(claimed, color="C3", ls="--", lw=1.2, label=f"paper's settling value ({claimed:g} m)")
    ax.axvline(30.0, color="0.4", ls="-.", lw=0.9, label="end of Fig. 10 (30 s)")
    ax.set(xlabel="time (s, log scale)", ylabel="depth z (m, down)", title=title)
    ax.legend(loc="lower right")
    return fig


def pareto_figure(fronts: dict, paper_point=None, title: str = "", xlim=None, ylim=None):
    """H2-versus-H∞ trade-off curves (LMI fronts) with the paper's (γ, ν) point.

    Parameters
    ----------
    fronts : dict
        ``{label: entry}``; ``entry`` has ``front`` (a DataFrame from
        :func:`auvlib.mixed.pareto_front`) and optionally ``h2_floor`` (the
        pure-H2 optimum of the H2 channel, drawn as a dotted horizontal line)
        and ``gamma_floor`` (the pure-H∞ optimum of the H∞ channel, a dotted
        vertical line).  The front is the LMI bound ``h2_bound`` against the
        imposed ``gamma_limit`` (solid); the recomputed norms of the same
        controllers (``hinf_norm``, ``h2_norm``) are the small open circles.
    paper_point : (float, float), optional
        The paper's (‖T∞‖∞, ‖T2‖2), drawn as a star.
    """
    fig, ax = _axes(None, figsize=(7.4, 4.2))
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
    ax.legend(loc="lower left", fontsize=7)
    return fig


def mu_figure(analyses: dict, title: str = "Structured singular value of the uncertain loop"):
    """μ upper bound over frequency for ``{label: robust.mu_analysis(...)}``; 1/μ is the box scaling margin."""
    fig, ax = _axes(None)
    for i, (label, m) in enumerate(analyses.items()):
        g = m["grid"]
        w = np.asarray(g["omega"], float)
        keep = w > 0
        ax.semilogx(
            w[keep],
            np.asarray(g["bound"], float)[keep],
            color=f"C{i}",
            label=f"{label}: peak {m['mu_peak']:.3g} → margin {m['margin']:.3g}",
        )
    ax.axhline(1.0, color="0.4", ls=":", lw=1, label="μ = 1 (the paper's box itself)")
    ax.set(xlabel="frequency ω (rad/s)", ylabel="μ upper bound (real Δ, 3 blocks)", title=title)
    ax.legend()
    return fig


def disturbance_figure(responses: dict, fin_bias_deg: float = 1.0):
    """Depth error after a constant fin bias (input disturbance), for ``{label: simulate_loop(...)}``."""
    fig, ax = _axes(None)
    for i, (label, r) in enumerate(responses.items()):
        ax.plot(r["t"], r["z"], color=f"C{i}", label=label)
    ax.set(
        xlabel="time (s)",
        ylabel="depth error z − r (m)",
        title=f"Rejection of a {fin_bias_deg:g}° fin bias (input disturbance), r = 0",
    )
    ax.legend()
    return fig


def design_space_figure(df, mark=None, mark_label: str = "this design", title: str = ""):
    """Contour maps of γ_opt, step overshoot and peak fin angle over a sweep's (W1 scale, W2) grid.

    ``df`` is a :func:`auvlib.sweep.run_sweep` table with one speed and one W3 scale; designs that
    failed or are unstable leave holes. ``mark`` = (W1 scale, W2) is drawn as a star.
    """
    from matplotlib.colors import LogNorm

    a = np.unique(df["W1_scale"].to_numpy(float))
    b = np.unique(df["W2"].to_numpy(float))

    def surface(col):
        Z = np.full((b.size, a.size), np.nan)
        for _, r in df.iterrows():
            if r[col] is not None and np.isfinite(float(r[col])) and r["closed_loop_stable"]:
                Z[np.searchsorted(b, r["W2"]), np.searchsorted(a, r["W1_scale"])] = float(r[col])
        return Z

    fig, axes = plt.subplots(1, 3, figsize=(11.0, 3.6), layout="constrained", sharey=True)
    panels = (
        ("gamma_opt", "γ_opt", None),
        ("overshoot", "overshoot of a 1 m step (%)", None),
        ("peak_fin_deg", "peak fin angle, 1 m step (deg)", "log"),
    )
    from matplotlib.ticker import FixedLocator, NullLocator, ScalarFormatter

    for ax, (col, label, scale) in zip(axes, panels, strict=True):
        Z = surface(col)
        if scale == "log":
            levels = np.geomspace(np.nanmin(Z), np.nanmax(Z), 13)
            cs = ax.contourf(a, b, Z, levels=levels, norm=LogNorm(levels[0], levels[-1]), cmap="viridis")
        else:
            cs = ax.contourf(a, b, Z, levels=12, cmap="viridis")
        fig.colorbar(cs, ax=ax, label=label, shrink=0.9, format="%.3g")
        if col == "gamma_opt" and np.nanmin(Z) < 1.0 < np.nanmax(Z):
            ax.contour(a, b, Z, levels=[1.0], colors="w", linewidths=1.6)
            ax.plot([], [], color="w", lw=1.6, label="γ_opt = 1")
        if mark is not None:
            ax.plot(*mark, marker="*", ms=13, color="C3", mec="k", ls="none", label=mark_label)
        ax.set(xscale="log", yscale="log", xlabel="scale on W1")
        ticks = [x for x in (0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0) if a[0] <= x <= a[-1]]
        ax.xaxis.set_major_locator(FixedLocator(ticks))
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_locator(NullLocator())
        ax.grid(False)
    axes[0].set_ylabel("W2 (constant)")
    axes[0].legend(loc="lower right", framealpha=0.8)
    if title:
        fig.suptitle(title)
    return fig
