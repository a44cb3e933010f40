# %% [markdown]
# # H∞ and H2 norms: eq. 12–14 made concrete
#
# Sections 3 and 4 of the paper state the H∞ problem in three equations: the H∞ norm
# as the worst-case energy gain (eq. 12), the signal 2-norm it is measured in (eq. 13)
# and the bound $\gamma$ that makes the synthesis problem tractable (eq. 14). This
# chapter computes each of them for two systems, each quantity in two independent ways,
# and then shows why the paper's depth plant (the {doc}`modelling chapter <modelling>`)
# needs care before any of it can be applied: its integrator sits on the $j\omega$-axis.
# The state-space theory is that of Doyle, Glover, Khargonekar and Francis
# {cite}`doyle_glover_khargonekar_francis_1989`, as presented by Zhou, Doyle and Glover
# {cite}`zhou_doyle_glover_1996`.
#
# ## The interconnection (Fig. 1)
#
# The paper's Fig. 1 is the standard linear fractional model
# ({numref}`fig-lft-interconnection`). The generalised plant $P$ collects the nominal
# plant and the weights; the controller $K$ closes the lower loop from the measurement
# $y$ to the control $u$, and the structured uncertainty
# $\Delta = \mathrm{diag}(\Delta_1, \dots, \Delta_n)$ closes the upper loop. With
# $\Delta = 0$ the map from the exogenous input $w$ to the weighted error $z$ is the
# lower linear fractional transformation $G_{zw} = \mathcal F_l(P, K)$, the closed loop
# whose norm eq. 12 measures. The uncertain loop, with $\Delta \ne 0$, is the subject of
# the {doc}`uncertainty <uncertainty>` and {doc}`robustness <robustness>` chapters.

# %% tags=hide-input
import numpy as np
from IPython.display import Markdown

from auvlib.base import shown
from auvlib.book import (
    channel_table,
    crossings_table,
    gamma_level_table,
    gamma_shift_table,
    h2_norm_table,
    hamiltonian_test_table,
    hinf_norm_table,
    lft_diagram,
    output_injection_table,
    sigma_level_sets,
    styled,
    tf_math,
    worst_case_gain_table,
    worst_case_input_figure,
)
from auvlib.control import (
    DEFAULT_BACKOFF,
    central_controller,
    flat_band,
    gamma_versus_shift,
    hinf_norm,
    second_order,
    second_order_h2,
    second_order_peak,
    sigma_max,
    sinusoid_energy_gain,
    sinusoid_response,
    worst_case_direction,
    worst_case_input_gain,
)
from auvlib.study import hinf_design_for, paper_parameters

# %%
#| name: fig-lft-interconnection
#| caption: The standard linear fractional model (the paper's Fig. 1). With $\Delta = 0$
#|   the map from $w$ to $z$ is the closed loop $\mathcal F_l(P, K)$ whose norm eq. 12
#|   measures.
fig = lft_diagram()

# %% [markdown]
# ## Two systems
#
# * **A lightly damped oscillator**
#   $G_0(s) = \omega_n^2/(s^2 + 2\zeta\omega_n s + \omega_n^2)$ with $\omega_n = 1$
#   rad/s and $\zeta = 0.1$, whose norms have closed forms:
#   $\|G_0\|_\infty = 1/(2\zeta\sqrt{1-\zeta^2})$ at
#   $\omega = \omega_n\sqrt{1-2\zeta^2}$ and $\|G_0\|_2 = \sqrt{\omega_n/(4\zeta)}$.
# * **The paper's nominal closed loop** $G_{zw} = [W_1 S;\ W_2 KS;\ W_3 T]$ (eq. 17)
#   with the eq. 18 weights and the study's H∞ controller for the paper's parameters (the
#   {doc}`mixed-sensitivity chapter <mixed_sensitivity>` designs it), closed around the *exact* depth plant (with its
#   integrator). It has one input (the depth reference $r$) and three outputs.

# %%
G0 = second_order(wn=1.0, zeta=0.1)
design = hinf_design_for(paper_parameters())
CL = design.P_exact.lft(design.K, 1, 1)
osc, loop = "oscillator $G_0$", r"closed loop $[W_1 S;\ W_2 KS;\ W_3 T]$"
systems = {osc: G0, loop: CL}
weights = design.weights
w_math = ", ".join(
    f"$W_{i} = {tf_math(getattr(weights, f'W{i}'))[1:-1]}$" for i in (1, 2, 3)
)
Markdown(
    f"The weights of eq. 18 are {w_math}. The controller is the central H∞ "
    "controller for these weights at a level $\\gamma$ just above the optimum "
    "$\\gamma_\\mathrm{opt}$, the smallest level for which some stabilising controller "
    "keeps the norm of this closed loop below it ({ref}`sec-gamma-bound` below "
    "defines and finds both; here the loop is only an example of a system to "
    f"measure). The closed loop has {CL.nstates} states, {CL.ninputs} input and "
    f"{CL.noutputs} outputs."
)

# %% [markdown]
# (sec-hinf-norm)=
# ## The H∞ norm (eq. 12) two ways
#
# For a stable system the supremum in eq. 12 equals the peak over frequency of the
# largest singular value, $\|G\|_\infty = \sup_\omega \sigma_{\max}(G(j\omega))$.
# The study finds it two ways: by the Hamiltonian level-set iteration
# (Boyd–Balakrishnan / Bruinsma–Steinbuch, next section), and by evaluating $\sigma_{\max}$ on 24 001 log-spaced
# frequencies from $10^{-6}$ to $10^{6}$ rad/s. The sweep can only under-estimate the
# norm.

# %%
styled(hinf_norm_table(systems))

# %% tags=hide-input
peak0, w_peak0 = second_order_peak(wn=1.0, zeta=0.1)
n0, w0 = hinf_norm(G0)
agree = (
    "agrees with the closed form to better than $10^{-9}$ (relative)"
    if abs(n0 - peak0) / peak0 < 1e-9
    else "differs from the closed form by more than $10^{-9}$ (relative)"
)
band = flat_band(CL, rel=1e-3)
Markdown(
    f"For the oscillator the closed form gives $\\|G_0\\|_\\infty = {shown(peak0)}$ "
    f"at $\\omega = {shown(w_peak0)}$ rad/s; the Hamiltonian iteration finds its peak "
    f"at $\\omega = {shown(w0)}$ rad/s and {agree}. "
    f"The closed loop's $\\sigma_{{\\max}}$ stays within 0.1 % of its peak from "
    f"{shown(band[0], 'fast')} to {shown(band[1], 'fast')} rad/s."
)

# %% [markdown]
# The two methods agree for both systems. For the oscillator the peak is sharp and the
# Hamiltonian result matches the closed form; the sweep's small deficit is its grid.
# The closed loop is different: its $\sigma_{\max}$ is flat, within 0.1 % of the norm
# over the band just given. That is typical of a near-optimal H∞ design, which pushes
# the weighted closed loop towards an all-pass shape at level $\gamma$; the norm is
# well defined but the "peak frequency" is not, so it is not quoted here.
#
# (sec-hamiltonian)=
# ## What the Hamiltonian test means (eq. 14)
#
# Eq. 14 replaces "minimise $\|G_{zw}\|_\infty$" by "achieve
# $\|G_{zw}\|_\infty < \gamma$". For a stable $G = (A, B, C, D)$ with $\|D\| < \gamma$,
# set $R = \gamma^2 I - D^TD$ and
#
# $$
# H(\gamma) = \begin{bmatrix} A + BR^{-1}D^TC & BR^{-1}B^T \\
# -C^T(I + DR^{-1}D^T)C & -(A + BR^{-1}D^TC)^T \end{bmatrix}.
# $$
#
# $\gamma$ is a singular value of $G(j\omega)$ **exactly when** $j\omega$ is an
# eigenvalue of $H(\gamma)$. So $\|G\|_\infty < \gamma$ if and only if $H(\gamma)$ has
# no imaginary eigenvalues: one eigenvalue problem answers the question "is the bound
# of eq. 14 met?" without any frequency grid. The norm itself follows by iterating on
# $\gamma$ (the midpoints between crossings give a better lower bound each step). In
# {numref}`fig-level-sets` the circles are the imaginary eigenvalues of $H(\gamma)$
# computed from the eigenvalues of the Hamiltonian; they land on the points where
# the $\sigma_{\max}$ curve crosses the level.

# %%
#| name: fig-level-sets
#| caption: σmax(G(jω)) against the levels γ of eq. 14, for the oscillator G0 (left)
#|   and the paper's closed loop (right); circles are the imaginary eigenvalues jω of
#|   the Hamiltonian H(γ).
levels0 = {"γ = 0.9 ‖G0‖∞": 0.9 * n0, "γ = 1.05 ‖G0‖∞": 1.05 * n0}
n_cl, _ = hinf_norm(CL)
levels_cl = {
    f"γ = {DEFAULT_BACKOFF:g} γ_opt": design.gamma,
    "γ = γ_opt": design.gamma_opt,
}
fig = sigma_level_sets(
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
    title="Eq. 14: ‖G‖∞ < γ  ⇔  H(γ) has no eigenvalue jω",
)

# %% [markdown]
# For the oscillator the level below the norm is crossed twice, and $\sigma_{\max}$
# equals $\gamma$ at both crossings; the level above it is not crossed:

# %%
styled(crossings_table(G0, levels0))

# %% [markdown]
# For the paper's closed loop the level $\gamma = 1.005\,\gamma_\mathrm{opt}$ used in
# synthesis is not crossed (the bound of eq. 14 holds), while the level
# $\gamma_\mathrm{opt}$ is: no controller gets below the optimum, and this one, designed
# for the higher level, does not either.
#
# The closed-loop panel starts at 0.01 rad/s. Below that the loop has a slow pole near
# $-10^{-4}$ rad/s (the plant's integrator, almost cancelled by the controller) and the
# Hamiltonian eigenvalues next to it are poorly conditioned as crossing *frequencies*.
# The test's yes/no answer is what synthesis and verification use, and that is reliable
# on either side of the norm:

# %%
ratios = (0.9, 0.99, 0.999, 1.001, 1.01, 1.1)
styled(hamiltonian_test_table(CL, n_cl, ratios))

# %% [markdown]
# (sec-worst-case-input)=
# ## The worst-case input (eq. 12 read in the time domain)
#
# The supremum in eq. 12 is approached, not attained: by a sinusoid at the peak
# frequency, applied along the maximising right singular vector $v$ of $G(j\omega)$
# (for the single-input closed loop $v$ is a unit scalar). Over a finite horizon
# $[0, T]$ the output/input energy ratio can never exceed $\|G\|_\infty$ (the truncated
# sinusoid is an $L_2$ signal), and it tends to $\|G\|_\infty$ as $T$ grows because the
# start-up transient becomes negligible against the steady state.
# The ratio is computed by exact propagation of the
# system driven by a sinusoid generator (matrix exponentials and Van Loan integrals: no
# ODE solver and no frequency response are involved), over horizons of whole periods.

# %% tags=hide-input
periods = np.array([3, 10, 30, 100, 300, 1000])
short = {osc: "G0", loop: "closed loop"}
curves = {}
for name, sys in systems.items():
    g, w = hinf_norm(sys)
    T = 2 * np.pi / w * periods
    gain = worst_case_input_gain(sys, w, T) / g
    curves[f"{short[name]}, worst case"] = (T, gain)
# a sinusoid at half the oscillator's peak frequency, for contrast
w_half = w0 / 2
T_half = 2 * np.pi / w_half * periods[:-1]
gain_half = sinusoid_energy_gain(G0, w_half, np.array([1.0]), T_half) / n0
curves["G0 at ω_peak/2"] = (T_half, gain_half)

styled(
    worst_case_gain_table(
        periods,
        {
            r"Oscillator: gain / $\|G_0\|_\infty$": (
                curves["G0, worst case"][1],
                "robust",
            ),
            r"Closed loop: gain / $\|CL\|_\infty$": (
                curves["closed loop, worst case"][1],
                "fast",
            ),
        },
    )
)

# %% [markdown]
# The ratios over $\|G\|_\infty$ are plotted in {numref}`fig-worst-case-input` (right),
# with the oscillator's worst-case response (left).

# %%
#| name: fig-worst-case-input
#| caption: Eq. 12 in the time domain. Left, the oscillator G0 driven by a sinusoid
#|   at its peak frequency; right, the output/input energy ratio over a horizon of
#|   whole periods, divided by ‖G‖∞, for the worst-case sinusoid of each system
#|   and for G0 at half its peak frequency.
resp = sinusoid_response(G0, w0, np.array([1.0]), t_final=60.0, n=3001)
fig = worst_case_input_figure(
    resp,
    curves,
    title=(
        "Eq. 12: the energy gain of a sinusoid at the peak frequency "
        "tends to ‖G‖∞"
    ),
)

# %% tags=hide-input
ratio_half = sigma_max(G0, [w_half])[0] / n0
Markdown(
    "After 300 periods at half the peak frequency the oscillator's gain over "
    f"$\\|G_0\\|_\\infty$ is {shown(gain_half[-1])}, against "
    f"$|G_0(j\\omega_\\mathrm{{peak}}/2)|/\\|G_0\\|_\\infty = {shown(ratio_half)}$."
)

# %% [markdown]
# Both worst-case ratios rise towards 1 (that is, towards $\|G\|_\infty$) and never
# pass it; the closed loop, which is well damped, gets there much faster than the
# oscillator, whose response needs about $1/(\zeta\omega_n) = 10$ s to build up (left
# panel). A sinusoid at another frequency converges to $|G(j\omega)|$ instead, which is
# smaller. The left singular vector $u$ at the closed loop's peak says how the
# worst-case output energy is split between the three weighted channels $W_1S$,
# $W_2KS$, $W_3T$ at that frequency (the table in {ref}`sec-h2-norm`); along the flat
# band the split changes while the total stays at $\gamma$.
#
# (sec-h2-norm)=
# ## The H2 norm (eq. 13) two ways
#
# Eq. 13 is the energy of a signal. (As printed it integrates $e^Te$ over the whole real
# line; for the output $z$ of a causal system it is $\int_0^\infty z^Tz\,dt$.) The H2
# norm of a system is the energy of its impulse response,
# $\|G\|_2^2 = \int_0^\infty \mathrm{tr}\,g(t)^Tg(t)\,dt$ with $g(t) = Ce^{At}B$, and
# equals $\mathrm{tr}(CW_cC^T)$ with the controllability Gramian from
# $AW_c + W_cA^T + BB^T = 0$. The impulse-response energy is
# computed by sampling $g$ exactly, doubling the
# step as the fast modes die out: the closed loop has poles from about $10^{-4}$ to
# $10^{3}$ rad/s, which no single uniform grid of reasonable size resolves.

# %%
h2_closed_form = {osc: second_order_h2(1.0, 0.1)}
styled(h2_norm_table(systems, h2_closed_form))

# %% [markdown]
# Channel by channel, the closed loop's share of the worst-case output energy at its
# peak frequency and the H2 norm of each channel:

# %%
_, _, u = worst_case_direction(CL, hinf_norm(CL)[1])
styled(channel_table(CL, np.abs(u) ** 2))

# %% [markdown]
# The two H2 computations agree. The H2 norm of the H∞ closed loop is much larger than
# its H∞ norm, and the per-channel values show where it comes from. The H∞ norm only
# bounds the *peak* gain of each channel; the H2 norm integrates the squared gain over
# all frequencies, so a channel that stays near its bound over a wide band (here
# $W_2 KS$, because the small control weight $W_2$ lets $KS$ stay large up to the fast
# controller pole) dominates it. Designing for the H2 norm instead is the subject of the
# {doc}`mixed H2/H∞ chapter <mixed_h2hinf>` (and Fig. 9 in {ref}`sec-fig9`).
#
# (sec-gamma-bound)=
# ## The γ-bound in synthesis (eq. 14)
#
# Synthesis asks eq. 14's question for the closed loop as a function of $K$: for which
# $\gamma$ does a stabilising controller with $\|\mathcal F_l(P, K)\|_\infty < \gamma$
# exist? SLICOT's `sb10fd` returns the *central* controller for a given $\gamma$;
# the study bisects on $\gamma$, checking each returned
# controller (closed loop stable and below $\gamma$, by the Hamiltonian test), because
# the raw routine also returns controllers for some $\gamma$ below the optimum. The
# table closes the raw central controller around the *exact* plant for levels around
# $\gamma_\mathrm{opt}$.

# %% tags=hide-input
Markdown(
    f"Here $\\gamma_\\mathrm{{opt}} = {shown(design.gamma_opt)}$; the default back-off "
    f"is $\\gamma = {DEFAULT_BACKOFF:g}\\,\\gamma_\\mathrm{{opt}} = "
    f"{shown(design.gamma)}$."
)

# %%
gamma_ratios = (0.99, 1.001, DEFAULT_BACKOFF, 1.05, 1.5)
styled(gamma_level_table(design, gamma_ratios))

# %% [markdown]
# Below $\gamma_\mathrm{opt}$ SLICOT still hands back a controller, but it does not
# stabilise the loop: the check is needed. Above the optimum the bound is met, and the
# further above, the more slack ($\|CL\|_\infty/\gamma < 1$) and the slower the
# controller: as $\gamma \downarrow \gamma_\mathrm{opt}$ one controller pole runs off
# towards $-\infty$ (last section).
#
# (sec-jw-integrator)=
# ## The jω-axis integrator
#
# The depth plant $G(s) = -U/s \cdot \theta/\delta_s$ has a pole at $s = 0$. With the
# measurement $e = w - Gu$ the disturbance $w$ reaches the plant's states only through
# $u$, and SLICOT's assumption A4 fails at $\omega = 0$: it asks for
#
# $$
# \operatorname{rank}
# \begin{bmatrix} A - j\omega I & B_1 \\ C_2 & D_{21}\end{bmatrix}
# \text{ full for all } \omega,
# $$
#
# that is (with $D_{21} = 1$ invertible), no imaginary eigenvalue of
# $A - B_1D_{21}^{-1}C_2$. The eigenvalues of that matrix are the poles of the plant and
# of $W_1$:

# %%
plants = {"exact": design.P_exact, "regularised (ε = 1e-4)": design.P}
styled(output_injection_table(plants))

# %% [markdown]
# The study therefore moves the integrator to $s = -\varepsilon$ for
# synthesis, and every controller is verified on the exact plant
# ({ref}`sec-verification` in the mixed-sensitivity chapter). The shift must not
# matter; $\gamma_\mathrm{opt}$ as a function of $\varepsilon$:

# %%
shifts = (1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5)
gv = gamma_versus_shift(shifts=shifts)
styled(gamma_shift_table(gv, reference=1e-4))

# %% [markdown]
# The optimum has converged to the digits shown long before ε reaches the default
# $10^{-4}$ rad/s (two decades below the slowest weight pole, four below crossover).
# What does depend on how close to the optimum one goes is the controller. At
# $\gamma = \gamma_\mathrm{opt}(1 + 10^{-9})$, i.e. at the optimum within the
# bisection's tolerance, and at the default back-off:

# %% tags=hide-input
K_opt, _ = central_controller(design.P, design.gamma_opt * (1 + 1e-9))
fast_opt = float(np.max(np.abs(np.linalg.eigvals(K_opt.A))))
fast_def = float(np.max(np.abs(np.linalg.eigvals(design.K.A))))
beyond = "beyond" if fast_opt > 1e6 else "below"
slower = "more than" if fast_opt / fast_def > 1e3 else "less than"
Markdown(
    "At $\\gamma = \\gamma_\\mathrm{opt}(1 + 10^{-9})$ the fastest controller "
    f"pole lies {beyond} $10^6$ rad/s; at "
    f"$\\gamma = {DEFAULT_BACKOFF:g}\\,\\gamma_\\mathrm{{opt}}$ it is at "
    f"{shown(fast_def, 'fast')} rad/s, {slower} a thousand times slower."
)

# %% [markdown]
# At the optimum the central controller degenerates: a pole escapes to (numerically)
# millions of rad/s, its digits are not reproducible, and such a controller is unusable
# in a sampled implementation. Half a percent above the optimum the fastest pole is
# three to four decades slower and the loop is well conditioned; this is the study's
# default back-off, $\gamma = $ back-off $\cdot\,\gamma_\mathrm{opt}$. The mixed-sensitivity chapter
# uses it and compares the resulting $\gamma$ with the paper's ({ref}`sec-gamma`).
