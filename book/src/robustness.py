# %% [markdown]
# # Robustness under the parametric uncertainty
#
# The paper checks robustness with twenty random parameter sets (Figs 5–7, in the
# {doc}`results chapter <results>`). This chapter goes further for the three controllers
# of the study — the paper's H∞ design, the H2 (LQG) design and a mixed H2/H∞
# design (the plain reading "all | all" of the {doc}`mixed H2/H∞ chapter <mixed_h2hinf>`, both
# objectives on all three outputs with equal weights; not the design of that chapter that comes
# closest to the paper's numbers):
#
# * **exact vertices** of the uncertainty box and **Monte Carlo** over 2000 samples
#   (batched: every sample's closed loop, step response and sensitivity peak computed
#   together);
# * the **worst case by optimisation** over the box, not only by sampling;
# * a **guaranteed robust-stability margin** from the structured singular value: the
#   uncertain loop is written as an LFT $M$–$\Delta$ with
#   $\Delta = \mathrm{diag}(\delta_1, \delta_2, \delta_3)$ real, $|\delta_i| \le 1$
#   the paper's box, and $k_m = 1/\max_\omega \mu_\Delta(M(j\omega))$ is the largest
#   scaling of the box for which stability is guaranteed;
# * a **destabilising perturbation** just beyond $k_m$, found on the closed-loop
#   eigenvalues, which brackets the margin from above.
#
# The structured singular value and the zero-exclusion test are those of Zhou, Doyle &
# Glover {cite}`zhou_doyle_glover_1996` and Skogestad & Postlethwaite
# {cite}`skogestad_postlethwaite_2005`.

# %% tags=hide-input
from IPython.display import Markdown

from auvlib.base import model_data
from auvlib.book import (
    margin_table,
    mu_feature_table,
    mu_figure,
    robustness_checks,
    stability_table,
    styled,
    worst_sensitivity_table,
)
from auvlib.study import (
    PAPER,
    StudyParameters,
    h2_design_for,
    hinf_design_for,
    mixed_design_for,
)
from auvlib.uncertain import mu_analysis, robust_report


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
designs = {
    "H∞ (mixed sensitivity)": hinf_design_for(study).K,
    "H2 / LQG": h2_design_for(study).K,
    "mixed H2/H∞ (all | all, α = β = 1)": mixed_design_for(study).K,
}
seed = model_data()["seed"]
reports = {
    name: robust_report(K, samples=2000, seed=seed, speed=study.speed)
    for name, K in designs.items()
}

# %% [markdown]
# (sec-robust-stability)=
# ## Stability over the uncertainty box
#
# Each controller closed around the 2000 random plants and the eight vertices of the
# box of the {ref}`uncertainty chapter <sec-uncertain-parameters>`, with the peak of the
# sensitivity $|S|$ at the nominal plant and the largest at a vertex:

# %%
styled(stability_table(reports))

# %% tags=hide-input
checks = robustness_checks(reports)
Markdown(
    f"With every controller all {checks['samples']} samples and all "
    f"{checks['vertices']} vertices of the box are stable."
    if checks["all_stable"]
    else "Not every plant of the box is stabilised by every controller (table above)."
)

# %% [markdown]
# The closed-loop step responses of the paper's twenty samples are Fig. 5 of the
# {doc}`results chapter <results>` ({ref}`sec-fig5`).
#
# (sec-worst-sensitivity)=
# ## Worst-case sensitivity
#
# The largest $\|S\|_\infty$ of the 2000 samples, and the worst case found by
# optimisation over the box (started from the worst samples and vertices), with the
# factors on the three parameters where it occurs:

# %%
styled(worst_sensitivity_table(reports))

# %% [markdown]
# (sec-margins)=
# ## Robust-stability margins
#
# The guaranteed margin is the scaling of the box (±20 %, ±25 %, ±25 %) that can be
# tolerated: the μ bound $k_m$, the exact margin (zero exclusion: each parameter enters
# the closed-loop characteristic polynomial affinely) and the scaling of a
# destabilising perturbation found on the closed-loop eigenvalues, with the factors of
# that perturbation:

# %%
styled(margin_table(reports))

# %% tags=hide-input
Markdown(
    "For every controller the optimised worst case is "
    + ("never below" if checks["optimised_not_below_sampled"] else "not always above")
    + " the sampled one, and the μ margin is "
    + ("at most" if checks["margin_bracketed"] else "not always below")
    + " the destabilising scale."
)

# %% [markdown]
# Every controller is stable over the whole box and far beyond it. The μ bound, the
# exact margin and the destabilising sample agree, so the bound is tight. A negative
# factor means that the destabilising perturbation reverses the sign of that
# parameter: it lies far outside any plausible hydrodynamic uncertainty.
#
# (sec-mu)=
# ## μ over frequency
#
# {numref}`fig-mu` shows the upper bound of μ over frequency for the three loops; its
# peak is $1/k_m$.

# %%
#| name: fig-mu
#| caption: The structured singular value μΔ(M(jω)) of the uncertain loop,
#|   Δ = diag(δ1, δ2, δ3) the paper's box, for the three controllers between 10⁻² and
#|   10³ rad/s: the exact real μ (from zero exclusion), the complex-μ bound and the peak;
#|   the box can be scaled by 1/max μ before stability is lost.
mus = {name: mu_analysis(K, speed=study.speed) for name, K in designs.items()}
fig = mu_figure(mus, controllers=designs, speed=study.speed)

# %%
styled(mu_feature_table(fig.mu_features))

# %% [markdown]
# Real μ is not a smooth function of frequency, and the curves show why. The uncertain
# parameters enter the closed-loop characteristic equation affinely,
# $q(j\omega, \delta) = q_0 + \delta_1 q_1 + \delta_2 q_2 + \delta_3 q_3$, where only the
# fin-moment term $q_1 \propto K(j\omega)$ has a real part: the added-inertia term
# ($\propto (j\omega)^3$) and the hydrostatic term ($\propto j\omega$) are imaginary. Where
# $\operatorname{Re} K(j\omega) = 0$ no real $\delta$ can cancel $\operatorname{Re} q_0$, and μ
# drops to zero (the notches of the table); just above the upper notch it climbs to its peak
# within a few per cent of frequency, which on a coarse grid looks like a jump. μ also has
# corners where the worst-case $\delta$ changes which parameters sit at their bounds; the
# peak is such a corner. The complex-μ bound (dotted) is smooth but conservative.

# %% [markdown]
# The μ peaks lie near the crossover (tens of rad/s), where the fin-moment and inertia
# uncertainties change the loop gain and phase most. Destabilising any of the three
# loops needs a scaling of the paper's box well above one (the margins of
# {ref}`sec-margins`), with parameter values far outside any plausible hydrodynamic
# uncertainty: the paper's uncertainty is no threat to stability. The H∞ design has
# the largest margin and the smallest worst-case sensitivity. Performance is another
# matter: see {ref}`sec-fin-limits` and {ref}`sec-input-disturbance` in the chapter
# {doc}`beyond`.
