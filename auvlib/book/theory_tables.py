"""Tables of the H∞ theory chapter.

Norms, imaginary-axis crossings, the Hamiltonian test, worst-case gains, H2 norms, channels and
the γ levels.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.digits import bound, shown
from ..base.errors import ParameterError
from ..base.validate import check_range
from .chapter_tables import (
    CHANNELS,
    _minus,
    _yes,
)

__all__ = [
    "channel_table",
    "crossings_table",
    "gamma_level_table",
    "gamma_shift_table",
    "h2_norm_table",
    "hamiltonian_test_table",
    "hinf_norm_table",
    "output_injection_table",
]


def hinf_norm_table(systems: dict) -> pd.DataFrame:
    r"""‖G‖∞ (eq. 12) by the Hamiltonian iteration and by a frequency sweep, for ``{label: system}``.

    The Hamiltonian level-set iteration is :func:`auvlib.control.norms.hinf_norm`, the sweep
    :func:`auvlib.control.norms.hinf_norm_sweep` (which can only under-estimate the norm).

    Parameters
    ----------
    systems : dict
        ``{label: control.StateSpace}``, each asymptotically stable.

    Returns
    -------
    pandas.DataFrame
        Columns ``System``, ``$\|G\|_\infty$ (Hamiltonian)``, ``$\|G\|_\infty$ (sweep)``,
        ``Relative difference`` (below 1e-6 shown as a bound).

    Examples
    --------
    >>> from auvlib.book import hinf_norm_table
    >>> from auvlib.control import second_order
    >>> t = hinf_norm_table({"oscillator": second_order(wn=1.0, zeta=0.1)})
    >>> t.iloc[0, :3].tolist()  # 1/(2ζ√(1 − ζ²))
    ['oscillator', '5.025', '5.025']
    """
    from ..control.norms import hinf_norm, hinf_norm_sweep

    rows = []
    for name, sys in systems.items():
        n_ham, n_sw = hinf_norm(sys)[0], hinf_norm_sweep(sys)[0]
        rel = abs(n_ham - n_sw) / n_ham
        rows.append((name, shown(n_ham), shown(n_sw), shown(rel, "fast") if rel >= 1e-6 else bound(rel, 1e-6)))
    return pd.DataFrame(
        rows,
        columns=["System", r"$\|G\|_\infty$ (Hamiltonian)", r"$\|G\|_\infty$ (sweep)", "Relative difference"],
    )


def crossings_table(sys, levels: dict) -> pd.DataFrame:
    r"""The imaginary eigenvalues jω of H(γ) for each level, and σ_max(G(jω))/γ there (eq. 14).

    :math:`j\omega` is an eigenvalue of the Hamiltonian :math:`H(\gamma)` exactly when γ is a
    singular value of :math:`G(j\omega)` (:func:`auvlib.control.theory.imaginary_axis_crossings`),
    so the ratio column is 1 wherever there are crossings.

    Parameters
    ----------
    sys : control.StateSpace
        A stable system.
    levels : dict
        ``{label: γ}``, each γ above the high-frequency gain ‖D‖.

    Returns
    -------
    pandas.DataFrame
        Columns ``Level``, ``γ``, ``Crossings ω (rad/s)``, ``$\sigma_{\max}/\gamma$ there``
        ("none" and "—" when H(γ) has no imaginary eigenvalue).

    Raises
    ------
    ValueError
        If a level γ does not exceed ‖D‖ (:func:`auvlib.control.norms.hamiltonian`).

    Examples
    --------
    >>> from auvlib.book import crossings_table
    >>> from auvlib.control import hinf_norm, second_order
    >>> G0 = second_order(wn=1.0, zeta=0.1)
    >>> n0 = hinf_norm(G0)[0]
    >>> crossings_table(G0, {"below": 0.9 * n0, "above": 1.05 * n0}).iloc[
    ...     :, 2:
    ... ].to_numpy().tolist()
    [['0.9400, 1.037', '1.000, 1.000'], ['none', '—']]
    """
    from ..control.theory import imaginary_axis_crossings, sigma_max

    rows = []
    for label, g in levels.items():
        w = imaginary_axis_crossings(sys, g)
        ratio = sigma_max(sys, w) / g if w.size else []
        rows.append(
            (
                label,
                shown(g),
                ", ".join(shown(x) for x in w) or "none",
                ", ".join(shown(x) for x in ratio) or "—",
            )
        )
    return pd.DataFrame(rows, columns=["Level", "γ", "Crossings ω (rad/s)", r"$\sigma_{\max}/\gamma$ there"])


def hamiltonian_test_table(sys, norm: float, ratios) -> pd.DataFrame:
    r"""The yes/no answer of the Hamiltonian test (eq. 14) on both sides of ``norm`` = ‖sys‖∞.

    Parameters
    ----------
    sys : control.StateSpace
        A stable system.
    norm : float
        Its H∞ norm (:func:`auvlib.control.norms.hinf_norm`).
    ratios : sequence of float
        Levels γ/‖G‖∞ to test.

    Returns
    -------
    pandas.DataFrame
        Columns ``$\gamma/\|G\|_\infty$``, ``$H(\gamma)$ has $j\omega$ eigenvalues``,
        ``$\|G\|_\infty < \gamma$`` (yes/no): the two answers agree, which is the point of the test.

    Raises
    ------
    ValueError
        If a level does not exceed ‖D‖ (:func:`auvlib.control.norms.hamiltonian`).

    Examples
    --------
    >>> from auvlib.book import hamiltonian_test_table
    >>> from auvlib.control import hinf_norm, second_order
    >>> G0 = second_order(wn=1.0, zeta=0.1)
    >>> hamiltonian_test_table(G0, hinf_norm(G0)[0], (0.9, 1.1)).to_numpy().tolist()
    [['0.9', 'yes', 'no'], ['1.1', 'no', 'yes']]
    """
    from ..control.theory import imaginary_axis_crossings

    rows = [(f"{r:g}", _yes(imaginary_axis_crossings(sys, r * norm).size > 0), _yes(norm < r * norm)) for r in ratios]
    return pd.DataFrame(
        rows,
        columns=[r"$\gamma/\|G\|_\infty$", r"$H(\gamma)$ has $j\omega$ eigenvalues", r"$\|G\|_\infty < \gamma$"],
    )


def worst_case_gain_table(periods, columns: dict) -> pd.DataFrame:
    """Finite-horizon energy gains over ‖G‖∞ (eq. 12 in the time domain), one column per system.

    Parameters
    ----------
    periods : sequence of int
        Horizon in periods of the peak frequency.
    columns : dict
        ``{header: (ratios, kind)}``: the gains over [0, T] divided by ‖G‖∞, one per horizon
        (:func:`auvlib.control.theory.worst_case_input_gain`), and a key of
        ``auvlib.base.digits.ACCURACY`` for their digits.

    Returns
    -------
    pandas.DataFrame
        ``Horizon (periods)`` and one column per header.

    Raises
    ------
    ValueError
        If a column does not have one ratio per horizon, or its kind is not a key of
        ``auvlib.base.digits.ACCURACY``.

    Examples
    --------
    >>> from auvlib.book import worst_case_gain_table
    >>> worst_case_gain_table(
    ...     [3, 30], {"G0": ([0.61234, 0.99312], "robust")}
    ... ).to_numpy().tolist()
    [[3, '0.6123'], [30, '0.9931']]
    """
    table = {"Horizon (periods)": [int(p) for p in periods]}
    for header, (ratios, kind) in columns.items():
        if len(ratios) != len(periods):
            raise ValueError(f"{header}: {len(ratios)} values for {len(periods)} horizons")
        table[header] = [shown(x, kind) for x in ratios]
    return pd.DataFrame(table)


def h2_norm_table(systems: dict, closed_forms: dict | None = None) -> pd.DataFrame:
    """‖G‖₂ three ways: closed form (where known), Lyapunov (Gramian) and impulse energy.

    The Gramian is :func:`auvlib.control.norms.h2_norm`, the energy of the sampled impulse
    response :func:`auvlib.control.norms.h2_norm_impulse` (eq. 13 applied to the impulse response).

    Parameters
    ----------
    systems : dict
        ``{label: control.StateSpace}``, each stable and strictly proper (otherwise the norm is ∞).
    closed_forms : dict, optional
        ``{label: ‖G‖₂}`` for the systems whose norm is known in closed form.

    Returns
    -------
    pandas.DataFrame
        Columns ``System``, ``Closed form`` ("—" where not given), ``Lyapunov``, ``Impulse energy``.

    Examples
    --------
    >>> from auvlib.book import h2_norm_table
    >>> from auvlib.control import second_order, second_order_h2
    >>> G0 = second_order(wn=1.0, zeta=0.1)
    >>> h2_norm_table(
    ...     {"G0": G0}, {"G0": second_order_h2(1.0, 0.1)}
    ... ).to_numpy().tolist()  # √(ωn/(4ζ))
    [['G0', '1.581', '1.581', '1.581']]
    """
    from ..control.norms import h2_norm, h2_norm_impulse

    closed_forms = closed_forms or {}
    rows = []
    for name, sys in systems.items():
        cf = closed_forms.get(name)
        rows.append((name, "—" if cf is None else shown(cf), shown(h2_norm(sys)), shown(h2_norm_impulse(sys))))
    return pd.DataFrame(rows, columns=["System", "Closed form", "Lyapunov", "Impulse energy"])


def channel_table(CL, share) -> pd.DataFrame:
    r"""Per channel of the closed loop r → [W1 S; W2 KS; W3 T] (eq. 17): worst-case energy share and H2 norm.

    The H2 norm of :math:`W_2 KS` carries the controller's fast pole and is printed with the
    ``"controller"`` digits, the other two with ``"robust"`` ones (``CHANNELS``).

    Parameters
    ----------
    CL : control.StateSpace
        The closed loop with one input and the three outputs of eq. 17.
    share : array_like
        ``|u_i|²`` of the left singular vector at the peak frequency (sums to one), e.g. from
        :func:`auvlib.control.theory.worst_case_direction`.

    Returns
    -------
    pandas.DataFrame
        Columns ``Channel``, ``Share of the worst-case output energy``, ``$\|\cdot\|_2$``.

    Raises
    ------
    ValueError
        If ``CL`` does not have three outputs or ``share`` three entries.

    Examples
    --------
    >>> from auvlib.book import channel_table
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> design = hinf_design_for(paper_parameters())
    >>> CL = design.P_exact.lft(design.K, 1, 1)
    >>> channel_table(CL, [0.5, 0.3, 0.2]).to_numpy().tolist()
    [['$W_1 S$', '0.50', '1.605'], ['$W_2 KS$', '0.30', '18.3'], ['$W_3 T$', '0.20',
    '2.382']]
    """
    from ..control.norms import h2_norm

    share = np.asarray(share, float)
    if share.size != CL.noutputs or CL.noutputs != len(CHANNELS):
        raise ValueError(f"expected {len(CHANNELS)} outputs and shares, got {CL.noutputs} and {share.size}")
    rows = [
        (name, shown(s, "fast"), shown(h2_norm(CL[i, 0]), kind))
        for i, ((name, kind), s) in enumerate(zip(CHANNELS, share, strict=True))
    ]
    return pd.DataFrame(rows, columns=["Channel", "Share of the worst-case output energy", r"$\|\cdot\|_2$"])


def gamma_level_table(design, ratios) -> pd.DataFrame:
    r"""The raw central controller for γ around γ_opt, closed around the exact plant (Section 5).

    For each ratio the SLICOT central controller at γ = ratio × γ_opt
    (:func:`auvlib.control.synthesis.central_controller`) is verified on the exact plant
    (:func:`auvlib.control.verify.verify_design`), and :func:`auvlib.control.synthesis.hinf_controller`
    says whether it accepts that γ (it checks what the raw routine does not).

    Parameters
    ----------
    design : auvlib.control.synthesis.Design
        The H∞ design whose plant and γ_opt are used.
    ratios : sequence of float
        Levels γ/γ_opt.

    Returns
    -------
    pandas.DataFrame
        Columns ``$\gamma/\gamma_\mathrm{opt}$``, ``Passes the synthesis check``,
        ``Fastest pole of $K$ (rad/s)``, ``Loop stable``, ``$\|CL\|_\infty/\gamma$`` (∞ for an
        unstable loop).

    Raises
    ------
    auvlib.base.errors.ParameterError
        No level, or a level that is not a positive number (before any synthesis).

    Examples
    --------
    Below the optimum SLICOT still returns a controller, but it does not stabilise the loop:

    >>> from auvlib.book import gamma_level_table
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> t = gamma_level_table(hinf_design_for(paper_parameters()), (0.99, 1.05))
    >>> t[["Passes the synthesis check", "Loop stable"]].to_numpy().tolist()
    [['no', 'no'], ['yes', 'yes']]
    """
    import dataclasses

    from ..control.synthesis import InfeasibleError, central_controller, hinf_controller
    from ..control.verify import verify_design

    levels = [check_range(r, "ratios", "a level γ/γ_opt", 0.0, 1e6, lo_open=True) for r in ratios]
    if not levels:
        raise ParameterError("ratios: must hold at least one level γ/γ_opt, got an empty sequence")
    rows = []
    for r in levels:
        g = r * design.gamma_opt
        K, _ = central_controller(design.P, g)
        v = verify_design(dataclasses.replace(design, K=K, gamma=g))
        try:
            hinf_controller(design.P, g)
            accepted = True
        except InfeasibleError:
            accepted = False
        rows.append(
            (
                f"{r:g}",
                _yes(accepted),
                shown(v.controller_fastest_pole, "fast"),
                _yes(v.closed_loop_stable),
                shown(v.hinf_norm / g) if v.closed_loop_stable else "∞",
            )
        )
    return pd.DataFrame(
        rows,
        columns=[
            r"$\gamma/\gamma_\mathrm{opt}$",
            "Passes the synthesis check",
            "Fastest pole of $K$ (rad/s)",
            "Loop stable",
            r"$\|CL\|_\infty/\gamma$",
        ],
    )


def output_injection_table(plants: dict) -> pd.DataFrame:
    r"""Eigenvalues of A − B1 D21⁻¹ C2 (SLICOT's assumption A4) for ``{label: generalised plant}``.

    An eigenvalue on the imaginary axis (the depth plant's integrator) violates the assumption;
    :func:`auvlib.control.plant.regularise` moves it to :math:`-\varepsilon`.

    Parameters
    ----------
    plants : dict
        ``{label: control.StateSpace}``: generalised plants with one control input and one
        measurement (:func:`auvlib.control.theory.output_injection_poles`).

    Returns
    -------
    pandas.DataFrame
        Columns ``Generalised plant`` and ``Eigenvalues of $A - B_1 D_{21}^{-1} C_2$`` (rad/s).

    Raises
    ------
    ValueError
        If :math:`D_{21}` of a plant is not square and invertible.

    Examples
    --------
    >>> from auvlib.book import output_injection_table
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> design = hinf_design_for(paper_parameters())
    >>> t = output_injection_table({"exact": design.P_exact, "regularised": design.P})
    >>> [roots.split(", ")[0] for roots in t.iloc[:, 1]]  # the integrator, and its shift ε
    ['0', '−0.0001']
    """
    from ..control.theory import format_roots, output_injection_poles

    rows = [(label, _minus(format_roots(output_injection_poles(P)))) for label, P in plants.items()]
    return pd.DataFrame(rows, columns=["Generalised plant", r"Eigenvalues of $A - B_1 D_{21}^{-1} C_2$"])


def gamma_shift_table(gamma_by_shift, reference: float = 1e-4) -> pd.DataFrame:
    r"""γ_opt against the shift ε of the integrator, relative to γ_opt at ``reference``.

    Parameters
    ----------
    gamma_by_shift : sequence of (ε, γ_opt)
        As :func:`auvlib.control.synthesis.gamma_versus_shift` returns; ε in rad/s.
    reference : float
        The ε the changes are relative to (one of the shifts).

    Returns
    -------
    pandas.DataFrame
        Columns ``Shift ε (rad/s)``, ``$\gamma_\mathrm{opt}$`` and ``Relative change from ε =
        …`` (below 1e-4, the bisection's resolution here, as a bound).

    Raises
    ------
    KeyError
        If ``reference`` is not one of the shifts.

    Examples
    --------
    >>> from auvlib.book import gamma_shift_table
    >>> gamma_shift_table([(1.0, 0.9012), (1e-4, 0.88545)]).to_numpy().tolist()
    [['1', '0.9012', '0.018'], ['0.0001', '0.8855', '< 1e-04']]
    """
    gv = [(float(e), float(g)) for e, g in gamma_by_shift]
    g_ref = dict(gv)[reference]
    rows = []
    for eps, g in gv:
        rel = abs(g - g_ref) / g_ref
        rows.append((f"{eps:g}", shown(g), shown(rel, "fast") if rel >= 1e-4 else bound(rel, 1e-4)))
    return pd.DataFrame(
        rows,
        columns=["Shift ε (rad/s)", r"$\gamma_\mathrm{opt}$", f"Relative change from ε = {reference:.0e}"],
    )
