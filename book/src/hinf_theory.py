# %% [markdown]
# # H∞ and H2 norms: eq. 12–14 made concrete
#
# Sections 3 and 4 of the paper state the H∞ problem in three equations: the H∞ norm as the worst-case energy
# gain (eq. 12), the signal 2-norm it is measured in (eq. 13) and the bound $\gamma$ that makes the synthesis
# problem tractable (eq. 14). This chapter computes each of them for two systems, each quantity in two
# independent ways, and then shows why the paper's depth plant needs care before any of it can be applied:
# its integrator sits on the $j\omega$-axis. The state-space theory is that of Doyle, Glover, Khargonekar and
# Francis {cite}`doyle_glover_khargonekar_francis_1989`, as presented by Zhou, Doyle and Glover
# {cite}`zhou_doyle_glover_1996`.
#
# ## The interconnection (Fig. 1)
#
# The paper's Fig. 1 is the standard linear fractional model. The generalised plant $P$ collects the nominal
# plant and the weights; the controller $K$ closes the lower loop from the measurement $y$ to the control $u$,
# and the structured uncertainty $\Delta = \mathrm{diag}(\Delta_1, \dots, \Delta_n)$ closes the upper loop.
# With $\Delta = 0$ the map from the exogenous input $w$ to the weighted error $z$ is the lower linear
# fractional transformation $G_{zw} = \mathcal F_l(P, K)$, the closed loop whose norm eq. 12 measures.

# %%
import dataclasses

import numpy as np
import pandas as pd

from auvlib import diagrams, figures, theory
from auvlib.digits import shown
from auvlib.norms import h2_norm, h2_norm_impulse, hinf_norm, hinf_norm_sweep
from auvlib.synthesis import (
    DEFAULT_BACKOFF,
    InfeasibleError,
    central_controller,
    gamma_versus_shift,
    hinf_controller,
)
from auvlib.study import hinf_design_for, paper_parameters
from auvlib.verify import verify_design

fig = diagrams.lft_diagram()

# %% [markdown]
# ## Two systems
#
# * **A lightly damped oscillator** $G_0(s) = \omega_n^2/(s^2 + 2\zeta\omega_n s + \omega_n^2)$ with
#   $\omega_n = 1$ rad/s and $\zeta = 0.1$, whose norms have closed forms:
#   $\|G_0\|_\infty = 1/(2\zeta\sqrt{1-\zeta^2})$ at $\omega = \omega_n\sqrt{1-2\zeta^2}$ and
#   $\|G_0\|_2 = \sqrt{\omega_n/(4\zeta)}$.
# * **The paper's nominal closed loop** $G_{zw} = [W_1 S;\ W_2 KS;\ W_3 T]$ (eq. 17) with the eq. 18 weights and
#   the H∞ controller of `auvlib.synthesis.hinf_design` with the paper's parameters, closed around the *exact* depth plant (with its
#   integrator). It has one input (the depth reference $r$) and three outputs.

# %%
G0 = theory.second_order(wn=1.0, zeta=0.1)
design = hinf_design_for(paper_parameters())
CL = design.P_exact.lft(design.K, 1, 1)
systems = {"oscillator G0": G0, "closed loop [W1 S; W2 KS; W3 T]": CL}
print(f"closed loop: {CL.nstates} states, {CL.ninputs} input, {CL.noutputs} outputs")

# %% [markdown]
# ## The H∞ norm (eq. 12) two ways
#
# For a stable system the supremum in eq. 12 equals the peak over frequency of the largest singular value,
# $\|G\|_\infty = \sup_\omega \sigma_{\max}(G(j\omega))$. `auvlib.norms.hinf_norm` finds it with the
# Hamiltonian level-set iteration (Boyd–Balakrishnan / Bruinsma–Steinbuch, next section) and
# `auvlib.norms.hinf_norm_sweep` by evaluating $\sigma_{\max}$ on 24 001 log-spaced frequencies from
# $10^{-6}$ to $10^{6}$ rad/s. The sweep can only under-estimate the norm.

# %%
rows = []
for name, sys in systems.items():
    n_ham, w_ham = hinf_norm(sys)
    n_sw, w_sw = hinf_norm_sweep(sys)
    rel = (n_ham - n_sw) / n_ham
    rows.append(
        {
            "system": name,
            "Hamiltonian": f"{n_ham:.4g}",
            "sweep": f"{n_sw:.4g}",
            "relative difference": f"{rel:.1e}" if abs(rel) >= 1e-6 else "< 1e-6",
        }
    )
pd.DataFrame(rows).set_index("system")

# %%
peak0, w_peak0 = theory.second_order_peak(wn=1.0, zeta=0.1)
n0, w0 = hinf_norm(G0)
print(
    f"oscillator: closed form ‖G0‖∞ = {peak0:.4g} at ω = {w_peak0:.4g} rad/s; Hamiltonian at ω = {w0:.4g} rad/s"
)
print(
    f"oscillator: |Hamiltonian − closed form| / closed form < 1e-9: {abs(n0 - peak0) / peak0 < 1e-9}"
)
band = theory.flat_band(CL, rel=1e-3)
print(
    f"closed loop: σ_max is within 0.1 % of its peak from {band[0]:.2g} to {band[1]:.2g} rad/s"
)

# %% [markdown]
# The two methods agree for both systems. For the oscillator the peak is sharp and the Hamiltonian result
# matches the closed form; the sweep's small deficit is its grid. The closed loop is different: its
# $\sigma_{\max}$ is flat, within 0.1 % of the norm over the band printed above. That is typical of a
# near-optimal H∞ design, which pushes the weighted closed loop towards an all-pass shape at level $\gamma$;
# the norm is well defined but the "peak frequency" is not, so it is not quoted here.
#
# ## What the Hamiltonian test means (eq. 14)
#
# Eq. 14 replaces "minimise $\|G_{zw}\|_\infty$" by "achieve $\|G_{zw}\|_\infty < \gamma$". For a stable
# $G = (A, B, C, D)$ with $\|D\| < \gamma$, set $R = \gamma^2 I - D^TD$ and
#
# $$
# H(\gamma) = \begin{bmatrix} A + BR^{-1}D^TC & BR^{-1}B^T \\
# -C^T(I + DR^{-1}D^T)C & -(A + BR^{-1}D^TC)^T \end{bmatrix}.
# $$
#
# $\gamma$ is a singular value of $G(j\omega)$ **exactly when** $j\omega$ is an eigenvalue of $H(\gamma)$.
# So $\|G\|_\infty < \gamma$ if and only if $H(\gamma)$ has no imaginary eigenvalues: one eigenvalue problem
# answers the question "is the bound of eq. 14 met?" without any frequency grid. The norm itself follows by
# iterating on $\gamma$ (the midpoints between crossings give a better lower bound each step). In the figure
# the circles are the imaginary eigenvalues of $H(\gamma)$ computed by `auvlib.theory.imaginary_axis_crossings`;
# they land on the points where the $\sigma_{\max}$ curve crosses the level.

# %%
levels0 = {"γ = 0.9 ‖G0‖∞": 0.9 * n0, "γ = 1.05 ‖G0‖∞": 1.05 * n0}
n_cl, _ = hinf_norm(CL)
levels_cl = {
    f"γ = {DEFAULT_BACKOFF:g} γ_opt": design.gamma,
    "γ = γ_opt": design.gamma_opt,
}
fig = figures.sigma_level_sets(
    {
        "oscillator G0": {
            "sys": G0,
            "levels": levels0,
            "omega": np.logspace(-1, 1, 1500),
        },
        "paper's closed loop (eq. 17)": {
            "sys": CL,
            "levels": levels_cl,
            "omega": np.logspace(-2, 4, 1500),
            "ylim": (0.8 * n_cl, 1.02 * n_cl),
        },
    },
    title="Eq. 14: ‖G‖∞ < γ  ⇔  H(γ) has no eigenvalue jω (circles: crossings found from H(γ))",
)

# %%
for level, g in levels0.items():
    w = theory.imaginary_axis_crossings(G0, g)
    ratio = theory.sigma_max(G0, w) / g
    print(
        f"oscillator, {level}: crossings at ω = {np.round(w, 4)} rad/s;  σ_max(G0(jω))/γ there = {np.round(ratio, 6)}"
    )

# %% [markdown]
# For the paper's closed loop the level $\gamma = 1.005\,\gamma_\mathrm{opt}$ used in synthesis is not crossed
# (the bound of eq. 14 holds), while the level $\gamma_\mathrm{opt}$ is: no controller gets below the optimum,
# and this one, designed for the higher level, does not either.
#
# The closed-loop panel starts at 0.01 rad/s. Below that the loop has a slow pole near $-10^{-4}$
# rad/s (the plant's integrator, almost cancelled by the controller) and the Hamiltonian eigenvalues next to it
# are poorly conditioned as crossing *frequencies*. The test's yes/no answer is what synthesis and
# verification use, and that is reliable on either side of the norm:

# %%
rows = []
for r in (0.9, 0.99, 0.999, 1.001, 1.01, 1.1):
    has_jw = theory.imaginary_axis_crossings(CL, r * n_cl).size > 0
    rows.append(
        {
            "γ / ‖CL‖∞": r,
            "H(γ) has jω eigenvalues": has_jw,
            "‖CL‖∞ < γ": bool(n_cl < r * n_cl),
        }
    )
pd.DataFrame(rows).set_index("γ / ‖CL‖∞")

# %% [markdown]
# ## The worst-case input (eq. 12 read in the time domain)
#
# The supremum in eq. 12 is approached, not attained: by a sinusoid at the peak frequency, applied along the
# maximising right singular vector $v$ of $G(j\omega)$ (for the single-input closed loop $v$ is a unit
# scalar). Over a finite horizon $[0, T]$ the output/input energy ratio can never exceed $\|G\|_\infty$ (the
# truncated sinusoid is an $L_2$ signal), and it tends to $\|G\|_\infty$ as $T$ grows because the start-up
# transient becomes negligible against the steady state. `auvlib.theory.worst_case_input_gain` computes the
# ratio by exact propagation of the system driven by a sinusoid generator (matrix exponentials and Van Loan
# integrals: no ODE solver and no frequency response are involved), over horizons of whole periods.

# %%
short = {"oscillator G0": "G0", "closed loop [W1 S; W2 KS; W3 T]": "closed loop"}
curves = {}
for name, sys in systems.items():
    g, w = hinf_norm(sys)
    period = 2 * np.pi / w
    T = period * np.array([3, 10, 30, 100, 300, 1000])
    curves[f"{short[name]}, worst case"] = (
        T,
        theory.worst_case_input_gain(sys, w, T) / g,
    )
# a sinusoid at half the oscillator's peak frequency, for contrast
w_half = w0 / 2
T_half = 2 * np.pi / w_half * np.array([3, 10, 30, 100, 300])
curves["G0 at ω_peak/2"] = (
    T_half,
    theory.sinusoid_energy_gain(G0, w_half, np.array([1.0]), T_half) / n0,
)

pd.DataFrame(
    {
        "periods": [3, 10, 30, 100, 300, 1000],
        "oscillator: gain/‖G0‖∞": [shown(x) for x in curves["G0, worst case"][1]],
        "closed loop: gain/‖CL‖∞": [
            shown(x, "fast") for x in curves["closed loop, worst case"][1]
        ],
    }
).set_index("periods")

# %%
s_max, v, u = theory.worst_case_direction(CL, hinf_norm(CL)[1])
share = np.abs(u) ** 2
print(
    "closed loop at its peak: share of the output energy in W1 S, W2 KS, W3 T =",
    ", ".join(shown(x, "fast") for x in share),
)
print(
    f"oscillator at ω_peak/2 after 300 periods: gain/‖G0‖∞ = {curves['G0 at ω_peak/2'][1][-1]:.4g}"
)
print(f"|G0(j ω_peak/2)| / ‖G0‖∞ = {theory.sigma_max(G0, [w_half])[0] / n0:.4g}")

# %%
resp = theory.sinusoid_response(G0, w0, np.array([1.0]), t_final=60.0, n=3001)
fig = figures.worst_case_input_figure(
    resp,
    curves,
    title="Eq. 12: the energy gain of a sinusoid at the peak frequency tends to ‖G‖∞",
)

# %% [markdown]
# Both worst-case ratios rise towards 1 (that is, towards $\|G\|_\infty$) and never pass it; the closed loop,
# which is well damped, gets there much faster than the oscillator, whose response needs about
# $1/(\zeta\omega_n) = 10$ s to build up (left panel). A sinusoid at another frequency converges to
# $|G(j\omega)|$ instead, which is smaller. The left singular vector $u$ at the closed loop's peak says how
# the worst-case output energy is split between the three weighted channels $W_1S$, $W_2KS$, $W_3T$ at that
# frequency (printed above); along the flat band the split changes while the total stays at $\gamma$.
#
# ## The H2 norm (eq. 13) two ways
#
# Eq. 13 is the energy of a signal. (As printed it integrates $e^Te$ over the whole real line; for the output
# $z$ of a causal system it is $\int_0^\infty z^Tz\,dt$.) The H2 norm of a system is the energy of its impulse
# response, $\|G\|_2^2 = \int_0^\infty \mathrm{tr}\,g(t)^Tg(t)\,dt$ with $g(t) = Ce^{At}B$, and equals
# $\mathrm{tr}(CW_cC^T)$ with the controllability Gramian from $AW_c + W_cA^T + BB^T = 0$
# (`auvlib.norms.h2_norm`). The impulse-response energy is computed by `auvlib.norms.h2_norm_impulse`, which
# samples $g$ exactly and doubles its step as the fast modes die out: the closed loop has poles from about
# $10^{-4}$ to $10^{3}$ rad/s, which no single uniform grid of reasonable size resolves.

# %%
h2_rows = [
    {
        "system": "oscillator G0",
        "closed form": f"{theory.second_order_h2(1.0, 0.1):.4g}",
        "Lyapunov": f"{h2_norm(G0):.4g}",
        "impulse energy": f"{h2_norm_impulse(G0):.4g}",
    },
    {
        "system": "closed loop [W1 S; W2 KS; W3 T]",
        "closed form": "—",
        "Lyapunov": f"{h2_norm(CL):.4g}",
        "impulse energy": f"{h2_norm_impulse(CL):.4g}",
    },
]
pd.DataFrame(h2_rows).set_index("system").transpose().rename_axis("H2 norm")

# %%
l2, i2 = h2_norm(CL), h2_norm_impulse(CL)
print(
    f"closed loop: |Lyapunov − impulse energy| / Lyapunov < 1e-5: {abs(l2 - i2) / l2 < 1e-5}"
)
for i, name in enumerate(("W1 S", "W2 KS", "W3 T")):
    # KS carries the controller's fast pole: fewer digits hold there
    kind = "controller" if name == "W2 KS" else "robust"
    print(f"  H2 norm of the channel r → {name}: {shown(h2_norm(CL[i, 0]), kind)}")

# %% [markdown]
# The two H2 computations agree. The H2 norm of the H∞ closed loop is much larger than its H∞ norm, and the
# per-channel values show where it comes from. The H∞ norm only bounds the *peak* gain of each channel;
# the H2 norm integrates the squared gain over all frequencies, so a channel that stays near its bound over
# a wide band (here $W_2 KS$, because the small control weight $W_2$ lets $KS$ stay large up to the fast
# controller pole) dominates it. Designing for the H2 norm instead is the subject of a later chapter.
#
# ## The γ-bound in synthesis (eq. 14)
#
# Synthesis asks eq. 14's question for the closed loop as a function of $K$: for which $\gamma$ does a
# stabilising controller with $\|\mathcal F_l(P, K)\|_\infty < \gamma$ exist? SLICOT's `sb10fd` returns the
# *central* controller for a given $\gamma$; `auvlib.synthesis.hinf_gamma_opt` bisects on $\gamma$, checking
# each returned controller (closed loop stable and below $\gamma$, by the Hamiltonian test), because the raw
# routine also returns controllers for some $\gamma$ below the optimum. The table closes the raw central
# controller around the *exact* plant for levels around $\gamma_\mathrm{opt}$.

# %%
print(
    f"γ_opt = {design.gamma_opt:.4g};  default back-off γ = {DEFAULT_BACKOFF:g} γ_opt = {design.gamma:.4g}"
)
rows = []
for r in (0.99, 1.001, DEFAULT_BACKOFF, 1.05, 1.5):
    g = r * design.gamma_opt
    K, _ = central_controller(design.P, g)
    v = verify_design(dataclasses.replace(design, K=K, gamma=g))
    try:
        hinf_controller(design.P, g)
        accepted = True
    except InfeasibleError:
        accepted = False
    rows.append(
        {
            "γ / γ_opt": r,
            "hinf_controller accepts": accepted,
            "fastest K pole (rad/s)": shown(v.controller_fastest_pole, "fast"),
            "loop stable": v.closed_loop_stable,
            "‖CL‖∞ / γ": f"{v.hinf_norm / g:.4f}" if v.closed_loop_stable else "∞",
        }
    )
pd.DataFrame(rows).set_index("γ / γ_opt")

# %% [markdown]
# Below $\gamma_\mathrm{opt}$ SLICOT still hands back a controller, but it does not stabilise the loop:
# the check is needed. Above the optimum the bound is met, and the further above, the more slack
# ($\|CL\|_\infty/\gamma < 1$) and the slower the controller: as $\gamma \downarrow \gamma_\mathrm{opt}$ one
# controller pole runs off towards $-\infty$ (last section).
#
# ## The jω-axis integrator
#
# The depth plant $G(s) = -U/s \cdot \theta/\delta_s$ has a pole at $s = 0$. With the measurement
# $e = w - Gu$ the disturbance $w$ reaches the plant's states only through $u$, and SLICOT's assumption A4
# (rank of $[A - j\omega I,\ B_1;\ C_2,\ D_{21}]$ for all $\omega$; with $D_{21} = 1$ invertible, no
# imaginary eigenvalue of $A - B_1D_{21}^{-1}C_2$) fails at $\omega = 0$. The eigenvalues of that matrix are
# the poles of the plant and of $W_1$:

# %%
for label, P in (
    ("exact generalised plant", design.P_exact),
    ("regularised plant (ε = 1e-4)", design.P),
):
    print(
        f"eigenvalues of A − B1 C2, {label}: {theory.format_roots(theory.output_injection_poles(P))}"
    )

# %% [markdown]
# `auvlib.plant.regularise` therefore moves the integrator to $s = -\varepsilon$ for synthesis, and every
# controller is verified on the exact plant. The shift must not matter; $\gamma_\mathrm{opt}$ as a function of
# $\varepsilon$ (`auvlib.synthesis.gamma_versus_shift`):

# %%
shifts = (1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5)
gv = gamma_versus_shift(shifts=shifts)
g_ref = dict(gv)[1e-4]
pd.DataFrame(
    [
        {
            "shift ε (rad/s)": f"{eps:g}",
            "γ_opt": f"{g:.4g}",
            "relative change vs ε = 1e-4": f"{(g - g_ref) / g_ref:.1e}"
            if abs(g - g_ref) >= 1e-4 * g_ref
            else "< 1e-4",
        }
        for eps, g in gv
    ]
).set_index("shift ε (rad/s)")

# %% [markdown]
# The optimum has converged to the printed digits long before ε reaches the default $10^{-4}$ rad/s (two
# decades below the slowest weight pole, four below crossover). What does depend on how close to the optimum
# one goes is the controller. At $\gamma = \gamma_\mathrm{opt}(1 + 10^{-9})$, i.e. at the optimum within the
# bisection's tolerance, and at the default back-off:

# %%
K_opt, _ = central_controller(design.P, design.gamma_opt * (1 + 1e-9))
fast_opt = float(np.max(np.abs(np.linalg.eigvals(K_opt.A))))
fast_def = float(np.max(np.abs(np.linalg.eigvals(design.K.A))))
print(
    f"γ = γ_opt (1 + 1e-9):  fastest controller pole |p| > 1e6 rad/s: {fast_opt > 1e6}"
)
print(
    f"γ = {DEFAULT_BACKOFF:g} γ_opt:         fastest controller pole |p| = {shown(fast_def, 'fast')} rad/s"
)
print(f"ratio of the two > 1e3: {fast_opt / fast_def > 1e3}")

# %% [markdown]
# At the optimum the central controller degenerates: a pole escapes to (numerically) millions of rad/s, its
# digits are not reproducible, and such a controller is unusable in a sampled implementation. Half a percent
# above the optimum the fastest pole is three to four decades slower and the loop is well conditioned; this is
# the study's default back-off (`auvlib.synthesis.DEFAULT_BACKOFF`). The mixed-sensitivity chapter uses it and
# compares the resulting $\gamma$ with the paper's.
