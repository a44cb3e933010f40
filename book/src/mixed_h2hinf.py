# %% [markdown]
# # Mixed H2/H∞ design
#
# Section 6 of the paper compares its H∞ controller with an LQG (H2) controller and with a "mixed H2-H∞"
# controller. For the mixed design it reports three numbers and one figure: the "optimal two norm and the
# infinity norm for the closed loop" and, in Fig. 10, a nominal unit depth step with no oscillation that
# "settles at a slightly higher value (1.5 m) than the desired value". It does not say which outputs of the
# weighted closed loop $[W_1 S;\ W_2 KS;\ W_3 T]$ (eq. 17) enter the H2 and which the H∞ criterion, nor what
# was minimised.
#
# This chapter builds a mixed H2/H∞ synthesis with those choices explicit, checks it against
# the Riccati solutions where the answer is known, searches the plausible readings of the paper's design for
# the one closest to its numbers, and draws Fig. 10 with that controller. The result, argued at the end: the
# paper's norms are not a Pareto-optimal pair for any reading, and its 1.5 m settling value is impossible for
# any stabilising controller in the paper's loop.

# %% tags=hide-input
import numpy as np
import pandas as pd
from IPython.display import Markdown

from auvlib.base import CHANNELS, Status, depth_plane_ss, paper_values, shown
from auvlib.book import (
    channel_optima_table,
    closest_designs_table,
    long_time_step_figure,
    long_time_table,
    mixed_step_figure,
    objective_text,
    optimum_text,
    pareto_figure,
    pareto_verdict_table,
    plain_lmi_table,
    pure_optima,
    search_counts,
    step_metrics_table,
    styled,
    validation_table,
)
from auvlib.control import (
    DEFAULT_POLE_BOUND,
    closed_loop_step,
    lmi_validation,
    mixed_design,
    step_value,
)
from auvlib.study import (
    PAPER,
    StudyParameters,
    h2_design_for,
    hinf_design_for,
    paper_mixed_search,
    pareto_front,
    rows_for,
    summarise_paper_search,
)

# %% tags=parameters
W1 = PAPER.W1
W2 = PAPER.W2
W3 = PAPER.W3
speed = PAPER.speed
backoff = PAPER.backoff
fin_limit_deg = PAPER.fin_limit_deg

# %%
study = StudyParameters.from_values(
    W1=W1,
    W2=W2,
    W3=W3,
    speed=speed,
    backoff=backoff,
    fin_limit_deg=fin_limit_deg,
)
G, W = study.plant(), study.weights()
pv = paper_values()
nu_p, gamma_p, step_p = (
    pv[k]["value"]
    for k in ("mixed_h2_norm", "mixed_hinf_norm", "mixed_step_final_value")
)
Markdown(
    f"The paper's numbers (Section 6): two norm $\\nu_p = {nu_p:g}$, infinity norm "
    f"$\\gamma_p = {gamma_p:g}$, and a step that settles at {step_p:g} m."
)

# %% [markdown]
# ## The multi-objective problem
#
# The generalised plant of the {doc}`mixed-sensitivity chapter <mixed_sensitivity>` has the depth
# reference $r$ as its exogenous input ($w = r$ in the general equations below), the weighted
# errors $z = [z_1;\ z_2;\ z_3] = [W_1 e;\ W_2 u;\ W_3 G u]$ as outputs ($Gu$ is the depth) and the
# tracking error $y = e = r - G u$ as measurement (symbols as in {doc}`notation`; in this section and
# the next $z$ is the weighted error, in the last sections the depth again):
#
# $$
# \dot x = A x + B_w w + B_u u, \qquad z = C_z x + D_{zw} w + D_{zu} u, \qquad y = C_y x + D_{yw} w .
# $$
#
# A mixed design picks two sub-vectors of $z$: the **H∞ channel** $z_\infty$ (rows $C_\infty$, …) and the
# **H2 channel** $z_{\mathrm{H2}}$ (rows $C_{\mathrm{H2}}$, …; not to be confused with $z_2 = W_2 u$);
# they may overlap. With the controller
# $\dot x_K = A_K x_K + B_K y$, $u = C_K x_K + D_K y$ the closed loop from $w$ is
# $(\mathbf A, \mathbf B, \mathbf C_\infty, \mathbf D_\infty)$ and $(\mathbf A, \mathbf B, \mathbf C_{\mathrm{H2}},
# \mathbf D_{\mathrm{H2}})$. The mixed problem is
#
# $$
# \min_K\ \alpha\, \|T_{z_\infty w}\|_\infty^2 + \beta\, \|T_{z_{\mathrm{H2}} w}\|_2^2
# \quad\text{or}\quad
# \min_K\ \|T_{z_{\mathrm{H2}} w}\|_2 \ \text{ subject to }\ \|T_{z_\infty w}\|_\infty \le \gamma .
# $$
#
# The first is what MATLAB's `h2hinfsyn` (formerly `hinfmix`) minimises; the second traces the
# **Pareto front** of the two norms as $\gamma$ varies.
#
# **LMIs (Scherer, Gahinet & Chilali {cite}`scherer_gahinet_chilali_1997`).** Both norm bounds are
# Lyapunov inequalities for the closed loop. They are bilinear in the controller and the Lyapunov
# matrix, but become linear after the change of variables of that paper: with one Lyapunov matrix for
# both channels, written through $\mathcal X = \begin{bmatrix} Y & I \\ I & X \end{bmatrix} \succ 0$,
# and new variables $(\hat K, \hat L, \hat M, N = D_K)$,
#
# $$
# \begin{aligned}
# \mathcal A &= \begin{bmatrix} AY + B_u\hat M & A + B_u N C_y \\
#   \hat K & XA + \hat L C_y \end{bmatrix}, &
# \mathcal B &= \begin{bmatrix} B_w + B_u N D_{yw} \\ X B_w + \hat L D_{yw} \end{bmatrix}, \\
# \mathcal C_j &= \begin{bmatrix} C_j Y + D_{ju}\hat M & C_j + D_{ju} N C_y \end{bmatrix}, &
# \mathcal D_j &= D_{jw} + D_{ju} N D_{yw} .
# \end{aligned}
# $$
#
# With $g = \gamma^2$ and $q = \nu^2$,
#
# $$
# \text{H∞:}\ \begin{bmatrix} \mathcal A + \mathcal A^T & \mathcal B & \mathcal C_\infty^T \\
# \mathcal B^T & -I & \mathcal D_\infty^T \\ \mathcal C_\infty & \mathcal D_\infty & -g I \end{bmatrix}
# \preceq 0
# \ \Rightarrow\ \|T_{z_\infty w}\|_\infty \le \gamma ,
# $$
#
# $$
# \begin{aligned}
# \text{H2:}\ &
# \begin{bmatrix} \mathcal A + \mathcal A^T & \mathcal B \\ \mathcal B^T & -I \end{bmatrix}
# \preceq 0, \quad
# \begin{bmatrix} \mathcal X & \mathcal C_{\mathrm{H2}}^T \\ \mathcal C_{\mathrm{H2}} & Q \end{bmatrix} \succeq 0, \\
# & \operatorname{tr} Q = q, \quad \mathcal D_{\mathrm{H2}} = 0
# \ \Rightarrow\ \|T_{z_{\mathrm{H2}} w}\|_2 \le \nu .
# \end{aligned}
# $$
#
# Both objectives are linear in $(g, q)$, so each design is one semidefinite program (solved here with
# cvxpy and Clarabel); the controller is recovered from $(X, Y, \hat K, \hat L, \hat M, N)$. For a single
# channel the LMIs are exact (their optimum is the Riccati optimum); for two channels the common Lyapunov
# matrix makes the front an **upper bound** on the true trade-off, and every controller's actual norms lie on
# or below its LMI bounds. The H2 condition $\mathcal D_{\mathrm{H2}} = 0$ is an equality on $N = D_K$: when $z_2$ (which
# has the feedthrough $W_2$) is in the H2 channel it forces a strictly proper controller, $D_K = 0$.
#
# ## What the implementation does differently, and why
#
# Solved exactly as published (`formulation="plain"`), these LMIs stall on the paper's plant. Below: the
# pure-H∞ and pure-H2 problems posed through the mixed LMIs, against the Riccati optima of the
# {doc}`H∞ theory chapter <hinf_theory>`, with the condition number of the Lyapunov variable at the
# solution (a stalled solve is not repeatable to the digit, so its optimum is shown at two digits and
# its excess and condition number as their order of magnitude).

# %%
val = lmi_validation()
styled(plain_lmi_table(val))

# %% [markdown]
# Two properties of this plant cause the stall, and each has a remedy (details in the API
# reference of the appendix, the LMI synthesis):
#
# 1. **Disturbance feedforward.** The measurement is $y = r - Gu$: $D_{yw} = 1$ is invertible and
#    $A - B_w D_{yw}^{-1} C_y$ has the (stable) poles of the regularised plant and of $W_1$. This is the
#    *disturbance-feedforward* special problem (Zhou, Doyle & Glover {cite}`zhou_doyle_glover_1996`):
#    $w$ can be reconstructed exactly from $y$ and the controller's own state, so the output-feedback
#    optimum equals the full-information one.
#    In the LMIs that optimum is reached only as $X \to \infty$, and because the plant's near-integrator mode
#    at $-\varepsilon = -10^{-4}$ rad/s is one of the observer-error modes, a finite $X$ costs about
#    $1/(\varepsilon X)$: hence the ill-conditioned, stalled solution above. The implementation eliminates
#    $X$ analytically (`formulation="df"`, chosen automatically when the structure is present): it solves the
#    full-information LMIs in $(Y, \hat M, F_w)$, which are principal sub-matrices of the ones above, and
#    builds the $X \to \infty$ limit of the published controller reconstruction, the observer
#    $\dot{\hat x} = A\hat x + B_w \hat w + B_u u$, $\hat w = D_{yw}^{-1}(y - C_y\hat x)$,
#    $u = \hat M Y^{-1}\hat x + F_w \hat w$. Its closed loop from $w$ equals the full-information one, so no
#    large number appears anywhere.
# 2. **An infinite-gain optimum.** At $\gamma_\mathrm{opt}$ the optimal state feedback has unbounded gain
#    (the central controller's pole runs off to $-\infty$, {doc}`hinf_theory`), so $Y$ becomes singular.
#    The closed-loop poles are therefore confined to a disk $|s| \le \rho$, an LMI region of Chilali &
#    Gahinet {cite}`chilali_gahinet_1996`:
#    $\begin{bmatrix} -\mathcal X & \mathcal A/\rho \\ \mathcal A^T/\rho & -\mathcal X
#    \end{bmatrix} \preceq 0$. This bounds the bandwidth, makes the optimum regular and, for the $\rho$ used,
#    changes neither optimum measurably (next table).
#
# In addition the control input is rescaled to a unit control weight and the state coordinates are re-centred
# after each solve (at most a few solves). Every controller is accepted only after its closed-loop norms are
# recomputed independently of the LMIs and found within the LMI bounds with a stable loop.

# %%
Markdown(f"The pole disk has the radius $\\rho = {DEFAULT_POLE_BOUND:g}$ rad/s.")

# %% [markdown]
# ## Validation against the Riccati solutions
#
# Pure H∞ (empty H2 channel) and pure H2 (empty H∞ channel) designs by the LMI synthesis, against
# the SLICOT Riccati routines (`sb10fd` bisection for $\gamma_\mathrm{opt}$, `sb10hd` for the H2
# optimum), on the paper's plant with the eq. 18 weights and on the textbook S/KS problem of Skogestad &
# Postlethwaite ({cite}`skogestad_postlethwaite_2005`, Example 2.11; its $W_P$ is biproper, so for the
# H2 check its strictly proper part is used). The paper's H2 row is compared twice: with the Riccati
# controller's norm on the exact plant and on the regularised plant (integrator at $-\varepsilon$) that
# both syntheses use.

# %%
styled(validation_table(val))

# %%
tb, pp = val["textbook"], val["paper"]
errs = [
    val[p][k] for p in ("paper", "textbook") for k in ("hinf_rel_err", "h2_rel_err")
]
stable = pp["exact_stable"] and tb["exact_stable"]
Markdown(
    f"On the textbook plant the LMI gives $\\gamma_\\mathrm{{opt}} = "
    f"{shown(tb['hinf_lmi'])}$, which Skogestad & Postlethwaite print as "
    f"{tb['hinf_published']:g}. The four LMI controllers "
    f"{'all' if stable else 'do not all'} stabilise the exact plants, and the largest "
    f"relative difference between LMI and Riccati optima is "
    f"{'below' if max(errs) < 1e-4 else 'above'} $10^{{-4}}$. The pure-H2 optimum of "
    f"all three outputs is {shown(pp['h2_lmi'] / nu_p)} times the paper's $\\nu_p$."
)

# %% [markdown]
# The LMI optima agree with the Riccati optima on both plants. On the paper's plant the remaining H2
# difference is that between the regularised and the exact plant, not an error of the LMI. Note also that
# the H2 optimum of the full stack is well above the paper's mixed two norm $\nu_p$, a first hint that the
# paper's two norm is not that of all three outputs.
#
# (sec-search)=
# ## Which mixed design did the paper compute? A systematic search
#
# The search tries the readings that the paper leaves open, on the paper's plant and weights:
# every H∞ channel and H2 channel that are non-empty subsets of $\{z_1, z_2, z_3\}$ (with $z_1 = W_1 S r$ in at
# least one of them; otherwise nothing asks for tracking and the optimum is $K = 0$), each with the weighted
# objective $\gamma^2 + \nu^2$ and with "min $\nu$ subject to $\gamma \le \gamma_p$" (the point of its Pareto
# front at the paper's $\gamma$); and, for the four channel partitions `h2hinfsyn`/`hinfmix` users would
# write (the last outputs of `augw` form the H2 channel, plus "all | all"), other weights $\alpha, \beta$ and a
# grid of $\gamma$ bounds. Each candidate's norms are *recomputed* for its controller and compared with the
# paper's point by the relative distance
#
# $$
# d = \sqrt{\left(\frac{\|T_2\|_2 - \nu_p}{\nu_p}\right)^2
#   + \left(\frac{\|T_\infty\|_\infty - \gamma_p}{\gamma_p}\right)^2} .
# $$
#
# First, the single-objective optima of every channel: exact lower bounds for *any* controller.

# %%
search = paper_mixed_search(G, W)
summary = summarise_paper_search(search)
unreachable = summary["unreachable_h2_channels"]
pure_hinf, pure_h2 = pure_optima(search)
styled(channel_optima_table(search, unreachable))

# %% [markdown]
# Any H2 channel containing $z_1$ together with $z_2$ or $z_3$, and in particular the whole stack, has an H2
# optimum above $\nu_p$: no controller at all has the paper's two norm on those channels. The channels left are
# $z_1$ alone (whose optima are small: with no control penalty the loop can be made very fast, so only the
# pole disk and the solver's tolerance set them, and the table prints the bound "< 0.1") and channels
# without $z_1$, for which $K = 0$ is optimal ("≈ 0": the optimum is zero to the solver's accuracy). The
# designs closest to the paper's point:

# %%
styled(closest_designs_table(search))

# %%
best = summary["closest_measured"]
counts = search_counts(search, unreachable, nu_p)
lo, hi = summary["step_range"]
near = summary["n_step_near_paper"]
Markdown(
    f"The search made {counts['designs']} designs, {counts['mixed']} of them mixed. "
    f"The closest to the paper has the H∞ channel {best['hinf_channels']} and the H2 "
    f"channel {best['h2_channels']}, objective "
    f"{objective_text(best)}: "
    f"$\\|T_\\infty\\|_\\infty = {shown(best['hinf_norm'], 'controller')}$, "
    f"$\\|T_2\\|_2 = {shown(best['h2_norm'], 'controller')}$, "
    f"$d = {shown(best['dist_measured'], 'controller')}$. Of the {counts['pairs']} "
    f"channel pairs (H∞ | H2) tried at $\\gamma \\le \\gamma_p$, "
    f"{counts['unreachable']} have $\\nu_p$ below the H2 channel's optimum (the "
    f"paper's pair is unreachable), for {counts['dominated']} the LMI front at "
    f"$\\gamma_p$ is below $\\nu_p$ (the paper's pair is achievable, not optimal) and "
    f"{counts['inconclusive']} are neither (the LMIs inconclusive). Over all designs "
    f"with a stable loop $z$(30 s) lies between {optimum_text(lo)} and "
    f"{shown(hi)} m; {near if near else 'no'} design{'' if near == 1 else 's'} "
    f"come{'s' if near == 1 else ''} within 0.05 m of the paper's {step_p:g} m."
)

# %% tags=hide-input
# the verdicts are the reproduction report's rows, judged on this chapter's search
verdicts = rows_for(
    study,
    ["mixed_h2_norm", "mixed_hinf_norm", "mixed_step_final_value"],
    mixed_search=search,
)
Markdown(
    verdicts["mixed_h2_norm"]["explanation"]
    + " "
    + verdicts["mixed_hinf_norm"]["explanation"]
    + " The LMI front is itself an upper bound on the best achievable trade-off. "
    "These are rows of the {doc}`reproduction report <reproduction>`."
)

# %% [markdown]
# (sec-fig10)=
# ## Fig. 10 — nominal step with the mixed H2/H∞ controller
#
# The closest design of the search is recomputed and its nominal unit depth step drawn next to those of the
# H∞ controller (Fig. 4) and the H2/LQG controller (Fig. 9) of the {doc}`results chapter <results>`, in
# {numref}`fig-mixed-step`. All three are closed around the exact plant, with the fin unbounded as in the
# paper.

# %%
design = mixed_design(
    G,
    W,
    hinf_channels=tuple(best["hinf_channels"].split("+")),
    h2_channels=tuple(best["h2_channels"].split("+")),
    objective=best["objective"],
    alpha=best["alpha"],
    beta=best["beta"],
    gamma_bound=None if pd.isna(best["gamma_limit"]) else best["gamma_limit"],
)
designs = {
    f"mixed: H∞ {best['hinf_channels']} | H2 {best['h2_channels']}": design,
    "H∞ (Fig. 4)": hinf_design_for(study),
    "H2 / LQG (Fig. 9)": h2_design_for(study),
}
steps = {
    label: closed_loop_step(d.K, depth_plane_ss(speed=study.speed))
    for label, d in designs.items()
}
Markdown(
    "The recomputed mixed design has "
    f"$\\|T_\\infty\\|_\\infty = {shown(design.info['hinf_norm'], 'controller')}$ and "
    f"$\\|T_2\\|_2 = {shown(design.info['h2_norm'], 'controller')}$."
)

# %%
#| name: fig-mixed-step
#| caption: Unit depth step of the nominal loop (exact plant, unbounded fin) with the
#|   mixed H2/H∞ controller closest to the paper's norms, next to the H∞ (Fig. 4) and
#|   H2/LQG (Fig. 9) controllers: the paper's Fig. 10. The dashed red line is the value
#|   at which the paper says its mixed design settles (1.5 m).
fig = mixed_step_figure(
    steps,
    claimed=step_p,
    title="Fig. 10 — nominal plant, unit depth step",
    suptitle="Mixed H2/H∞ controller closest to the paper's norms, "
    "with the H∞ and H2 controllers",
)

# %%
styled(step_metrics_table(designs, steps))

# %% [markdown]
# The recomputed controller is the one of the search table (same norms). Its step
# ({numref}`fig-mixed-step`) looks like the other two: a fast rise, an overshoot, then a slow creep
# towards 1 m that has not finished at 30 s. It does not settle near 1.5 m, and it does overshoot. The
# fin angles are physically meaningless: the initial kick is $D_K$ times the 1 m error, and with
# $W_2 = 0.001$ nothing in the H∞ channel keeps it small (a ±25° stern plane saturates at once; see the
# {doc}`results chapter <results>` for the H∞ controller with a limited fin).
#
# ## Pareto fronts
#
# min $\nu$ subject to $\gamma$ for a few channel choices: the three `h2hinfsyn`
# partitions, the plain reading "all | all" and the pair of the closest design
# ({numref}`fig-mixed-pareto`). Each solid curve is the LMI bound; the open circles are the recomputed
# norms of the same controllers, always on or below it. The dotted lines mark each channel's pure-H∞
# optimum (left limit) and the pure-H2 optimum of its H2 channel (lower limit), where they fall inside
# the axes. The γ grid runs from 1.1 times each H∞ channel's optimum (at least 0.5) to 4.

# %%
#| name: fig-mixed-pareto
#| caption: Two norm against infinity norm of the mixed designs (min ν subject to
#|   ‖T∞‖∞ ≤ γ) for five channel choices: LMI fronts (solid), the recomputed norms of
#|   the same controllers (open circles), the channels' pure-H∞ and pure-H2 optima
#|   (dotted) and the paper's pair (γ_p, ν_p) (star).
best_pair = (
    tuple(best["hinf_channels"].split("+")),
    tuple(best["h2_channels"].split("+")),
)
pairs = [
    (("z1", "z2"), ("z3",)),
    (("z1",), ("z2", "z3")),
    (("z1", "z3"), ("z2",)),
    (CHANNELS, CHANNELS),
    best_pair,
]
xlim, ylim = (0.4, 4.4), (0.08, 30.0)
fronts = {}
for hi_c, h2_c in pairs:
    hname, h2name = "+".join(hi_c), "+".join(h2_c)
    g0 = max(0.5, 1.1 * pure_hinf[hname])
    front = pareto_front(
        hi_c, h2_c, gammas=np.geomspace(g0, 4.0, 10), G=G, weights=W
    )
    fronts[f"H∞ {hname} | H2 {h2name}"] = {
        "front": front,
        "gamma_floor": pure_hinf[hname] if pure_hinf[hname] > xlim[0] else None,
        "h2_floor": pure_h2[h2name] if pure_h2[h2name] > ylim[0] else None,
    }
fig = pareto_figure(
    fronts,
    paper_point=(gamma_p, nu_p),
    title="H2 vs H∞ trade-off (LMI fronts) and the paper's mixed design",
    xlim=xlim,
    ylim=ylim,
)

# %%
styled(pareto_verdict_table(search, pairs, nu_p))

# %% [markdown]
# Where the star of {numref}`fig-mixed-pareto` lies above a front, the paper's pair is achievable but
# dominated: at the same $\gamma$, a smaller two norm is possible. Where it lies below the pure-H2
# optimum of the H2 channel (the whole stack), no controller reaches it. Below an LMI front but above the
# channel's H2 optimum the LMIs would be inconclusive (their front is an upper bound); none of these
# channel choices is in that case.
#
# ## Why no stable loop settles at 1.5 m
#
# From here on $z$ is the depth, as in {doc}`notation`. The loop is one-degree-of-freedom with unity feedback (Fig. 2): $u = K(r - z)$, so the step settles at
# $z(\infty) = T(0)$ with $T = L/(1 + L)$, $L = GK$. Write $L = N/D$ with $D = D_G D_K$ the product of the
# monic denominators, so that the closed-loop characteristic polynomial is $\varphi = D + N$ and
# $T(0) = N(0)/(D(0) + N(0))$.
#
# * **The exact plant integrates** (the depth is the integral of the vertical speed): $D_G(0) = 0$, so
#   $D(0) = 0$ and $T(0) = N(0)/N(0) = 1$, unless $N(0) = 0$. But $N(0) = 0$ means a controller zero at $s = 0$
#   cancelling the plant's integrator, which leaves the integrator as a hidden closed-loop pole at $s = 0$:
#   the loop is not internally stable. **Every internally stabilising controller, mixed or not, stable or
#   unstable, gives $z(\infty) = 1$ m exactly.**
# * **Over a finite horizon**, the designs nearly cancel the slow plant mode, so at 30 s the loop behaves like
#   the regularised one (integrator at $-\varepsilon$), whose $T(0) = L(0)/(1 + L(0))$ is finite. A value of
#   1.5 would need $L(0) = -3$, i.e. $\varphi(0) = D(0) + N(0) = -2D(0)$. With the regularised plant and a
#   stable controller, $D$ has all roots in the open left half-plane, so $D(0) > 0$ and $\varphi(0) < 0$; since
#   $\varphi(s) \to +\infty$ as $s \to +\infty$, $\varphi$ has a real root in $(0, \infty)$, an unstable
#   closed-loop pole.
#
# So the 1.5 m of Fig. 10 is not a property of a mixed H2/H∞ design. It needs something outside the paper's
# loop: a reference prefilter or feedforward of gain 1.5, a different output in the plot, or a plotting error.
# The numbers agree: the step of every designed loop tends to 1 ({numref}`fig-mixed-long-step`), and its
# 30-s value equals the regularised $T(0)$ closely (table below).

# %%
#| name: fig-mixed-long-step
#| caption: The unit depth steps of the paper's Fig. 10 (mixed, H∞ and H2/LQG
#|   controllers) on a logarithmic time axis out to 10⁷ s (exact plant): every
#|   loop creeps to 1 m, none to the paper's 1.5 m (dashed red).
t_long = np.geomspace(0.01, 1e7, 300)
curves = {
    label: (t_long, np.array([step_value(d, t) for t in t_long]))
    for label, d in designs.items()
}
fig = long_time_step_figure(
    curves,
    claimed=step_p,
    title="Fig. 10 continued: unit depth step on a long time scale (exact plant)",
)

# %%
styled(long_time_table(designs))

# %% [markdown]
# ## Conclusion
#
# * The LMI synthesis is validated: for pure H∞ and pure H2 problems it reproduces the Riccati optima on the
#   paper's plant and on a textbook plant (table above). That needed the disturbance-feedforward reduction
#   and a pole disk: the LMIs as published stall well above the optimum on this plant.

# %% tags=hide-input
norms = {verdicts[k]["status"] for k in ("mixed_h2_norm", "mixed_hinf_norm")}
norm_words = (
    "reproduce"
    if norms == {Status.REPRODUCED}
    else "do not reproduce"
    if Status.NOT_REPRODUCED in norms
    else "reproduce only within round-off of the tolerance (undecided)"
)
step_status = verdicts["mixed_step_final_value"]["status"]
step_words = {
    Status.REPRODUCED: "reproduces",
    Status.NOT_REPRODUCED: "does not reproduce",
}.get(step_status, "is undecided")
Markdown(
    f"* **The paper's mixed norms {norm_words}.** "
    + verdicts["mixed_h2_norm"]["explanation"]
    + " Readings outside the search (norms of unweighted loop functions, other "
    "weights, a reduced-order controller) were not tried "
    "({numref}`fig-mixed-pareto`).\n"
    f"* **Fig. 10 {step_words}.** "
    + verdicts["mixed_step_final_value"]["explanation"]
    + " The closest mixed controller is drawn beside the H∞ and H2 ones in "
    "{numref}`fig-mixed-step` and {numref}`fig-mixed-long-step`. Both verdicts are "
    "rows of the {doc}`reproduction report <reproduction>`."
)
