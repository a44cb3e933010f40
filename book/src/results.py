# %% [markdown]
# # Results
#
# This chapter regenerates the figures of the paper's Section 6 {cite}`nag_hinf_depth` with the
# controllers of the {doc}`mixed-sensitivity chapter <mixed_sensitivity>`, and for each says what the
# paper claims and what the reproduction shows. Loop convention ({doc}`notation`): $e = r - z$,
# $\delta_s = K e$; all steps are 1 m depth steps. Each claim has its row in the
# {doc}`reproduction report <reproduction>`. What happens on a real vehicle, with a bounded fin, is the
# subject of the chapter {doc}`beyond`.

# %% tags=hide-input
import numpy as np
from IPython.display import Markdown

from auvlib.base import model_data, paper_values, shown
from auvlib.book import (
    closed_loop_step_figure,
    sensitivity_magnitudes,
    singular_value_plot,
    styled,
    uncertain_closed_loop_steps,
    worst_case_search_table,
)
from auvlib.control import (
    closed_loop_step,
    loop_functions,
    sensitivity_peak,
    step_table,
)
from auvlib.study import PAPER, StudyParameters, core_results, rows_for
from auvlib.uncertain import (
    optimise_worst_sensitivity,
    perturbed_plant,
    sample_analysis,
    sample_factors,
    summarise,
    vertex_factors,
)


# %% [markdown]
# The parameters of the design (the same in every chapter that depends on it; re-run the chapter with
# other values with papermill, or the whole book with `make rerun`):

# %% tags=parameters
W1 = PAPER.W1
W2 = PAPER.W2
W3 = PAPER.W3
speed = PAPER.speed
backoff = PAPER.backoff
fin_limit_deg = PAPER.fin_limit_deg

# %% tags=hide-input
study = StudyParameters.from_values(
    W1=W1,
    W2=W2,
    W3=W3,
    speed=speed,
    backoff=backoff,
    fin_limit_deg=fin_limit_deg,
)
plant = study.plant_ss()
res = core_results(study)
hinf, h2 = res["hinf"], res["h2"]
paper = {k: v["value"] for k, v in paper_values().items()}
seed = model_data()["seed"]
samples = sample_factors(model_data()["random_samples"], seed=seed)
vertices = vertex_factors()
Markdown(
    f"The H∞ controller has $\\gamma = {shown(hinf.gamma)}$ "
    f"($\\gamma_{{\\mathrm{{opt}}}} = {shown(hinf.gamma_opt)}$) and order "
    f"{hinf.controller_order}; the H2 controller has order {h2.controller_order}. The "
    f"uncertain loops are {len(samples)} random samples (seed {seed}) and the "
    f"{len(vertices)} vertices of the uncertainty box."
)

# %% [markdown]
# (sec-fig4)=
# ## Fig. 4 — nominal closed loop with the H∞ controller
# *Paper:* "very good set point tracking". The reproduction, {numref}`fig-hinf-step`:

# %%
#| name: fig-hinf-step
#| caption: Unit depth step of the nominal loop with the H∞ controller (the paper's Fig. 4):
#|   depth, and the fin command it needs; the left column shows the first 5 s.
step = closed_loop_step(hinf.K, plant)
fig = closed_loop_step_figure(
    {"H∞ (γ = backoff·γ_opt)": step}, "Nominal plant, H∞ controller"
)

# %%
styled(step_table({"H∞": step}))

# %% [markdown]
# The depth reaches the set point quickly, with an overshoot, but it does **not** settle at 1 m within
# 30 s: the optimal controller has a zero at $s \approx -\varepsilon$ that cancels the (shifted)
# integrator, so the loop behaves like a type-0 loop whose residual error decays with the time constant
# $1/\varepsilon$. The fin command peaks at tens of thousands of degrees: with $W_2 = 0.001$ the design puts
# essentially no price on control, which a real stern plane, limited to a few tens of degrees (the
# dashed lines of the fin panels: the fin travel of the parameters), cannot deliver.
#
# (sec-fig5)=
# ## Fig. 5 — uncertain closed loop with the H∞ controller
# *Paper:* the system is stable and tracks well for all uncertain samples
# ({numref}`fig-uncertain-steps`).

# %%
#| name: fig-uncertain-steps
#| caption: Unit depth steps of the H∞ loop for the random samples and the vertices of the
#|   uncertainty box (the paper's Fig. 5).
fig = uncertain_closed_loop_steps(hinf.K, samples, vertices, speed=study.speed)

# %% [markdown]
# (sec-fig6)=
# ## Fig. 6 — sensitivity of the uncertain loops
# *Paper:* "a peak occurs near $10^2$ rad/s, indicating a singularity at that frequency".

# %%
#| name: fig-sensitivity-samples
#| caption: $|S(j\omega)|$ of the H∞ loop for the uncertain samples and vertices (the paper's
#|   Fig. 6). The dashed line marks the paper's 10² rad/s.
peaks = [
    sensitivity_peak(perturbed_plant(f, speed=study.speed), hinf.K)
    for f in samples
]
worst_sample = int(np.argmax([p for p, _ in peaks]))
fig = sensitivity_magnitudes(
    hinf.K,
    samples,
    vertices,
    mark=paper["sensitivity_peak_frequency"],
    speed=study.speed,
    title="|S(jω)|, uncertain samples",
)

# %% tags=hide-input
worst_peak, worst_frequency = peaks[worst_sample]
mark = paper["sensitivity_peak_frequency"]
Markdown(
    f"Nominally $\\|S\\|_\\infty = {shown(res['sensitivity_peak'])}$ at "
    f"{shown(res['sensitivity_peak_frequency'])} rad/s; the largest sampled peak is "
    f"{shown(worst_peak)} at {shown(worst_frequency)} rad/s. At the paper's "
    f"{mark:g} rad/s, $|S| = {shown(res['S_at_paper_frequency'])}$."
)

# %% tags=hide-input
# the conclusions are the reproduction report's, decided by the same numbers and tolerances
why = rows_for(
    study,
    [
        "sensitivity_peak_frequency",
        "worst_sensitivity_peak_frequency",
        "fig8_hump",
        "h2_overshoot",
        "h2_oscillation",
    ],
)
why = {k: r["explanation"] for k, r in why.items()}
Markdown(why["sensitivity_peak_frequency"])

# %% [markdown]
# (sec-fig7)=
# ## Fig. 7 — worst-case sensitivity over the uncertainty box
# *Paper:* the worst-case $|S|$ has the same peak near $10^2$ rad/s.

# %%
#| name: fig-sensitivity-worst
#| caption: $|S(j\omega)|$ at the vertices and at the worst case over the uncertainty box, found by
#|   optimisation (the paper's Fig. 7).
mc = summarise(
    sample_analysis(hinf.K, samples=2000, seed=seed, speed=study.speed)
)
wc = optimise_worst_sensitivity(hinf.K, speed=study.speed)
fig = sensitivity_magnitudes(
    hinf.K,
    [],
    vertices,
    worst=list(wc["factors"].values()),
    speed=study.speed,
    mark=paper["sensitivity_peak_frequency"],
    title="Worst-case |S(jω)| over the box",
)

# %%
styled(worst_case_search_table(mc, wc))

# %% tags=hide-input
Markdown(
    why["worst_sensitivity_peak_frequency"]
    + " At low frequency $|S|$ levels off instead of falling towards zero: the "
    "controller's zero at $-\\varepsilon$ cancels the integrator, so the loop has "
    f"integral action only below about $\\varepsilon = {hinf.shift:g}$ rad/s."
)

# %% [markdown]
# (sec-fig8)=
# ## Fig. 8 — singular values of S and T
# *Paper:* "a hump in the singular value plot of the sensitivity function at the same frequency"
# (10² rad/s).

# %%
#| name: fig-singular-values
#| caption: Singular values of $S$ and $T$ of the nominal H∞ loop (the paper's Fig. 8), on the
#|   same log-magnitude axes as Figs 6–7.
L = loop_functions(hinf.plant, hinf.K)
fig = singular_value_plot({"σ(S)": L.S, "σ(T)": L.T})

# %% tags=hide-input
Markdown(
    "For a single-input single-output loop the singular values of "
    "{numref}`fig-singular-values` are the magnitudes. " + why["fig8_hump"]
)

# %% [markdown]
# (sec-fig9)=
# ## Fig. 9 — the LQG (H2) controller

# %% tags=hide-input
Markdown(
    f"*Paper:* the two norm is {paper['h2_norm']:g}; the H2 design overshoots more and "
    "oscillates slightly before settling ({numref}`fig-h2-step`)."
)

# %%
#| name: fig-h2-step
#| caption: Unit depth step of the nominal loop with the H2 (LQG) controller, against the H∞
#|   loop (the paper's Fig. 9).
step2 = closed_loop_step(h2.K, plant)
fig = closed_loop_step_figure(
    {"H2 / LQG": step2, "H∞": step}, "Nominal plant, H2 controller"
)

# %% tags=hide-input
vh = res["h2_verification"]
difference = shown(abs(vh.h2_norm / paper["h2_norm"] - 1) * 100, "fast")
Markdown(
    f"The closed-loop H2 norm is {shown(vh.h2_norm)} (paper {paper['h2_norm']:g}, "
    f"difference {difference} %). The steps:"
)

# %%
styled(step_table({"H2 / LQG": step2, "H∞": step}))

# %% tags=hide-input
Markdown(why["h2_overshoot"] + " " + why["h2_oscillation"])

# %% [markdown]
# (sec-fig10-results)=
# ## Fig. 10 — the mixed H2/H∞ controller
# The mixed design needs its own LMI machinery and a search over the paper's unstated channel
# choices; Fig. 10 and that search are in the chapter {doc}`mixed_h2hinf` ({ref}`sec-fig10`), and its
# rows in the {doc}`reproduction report <reproduction>`.
#
# (sec-fig11)=
# ## Fig. 11 — pitch angle
# *Paper:* the pitch response to a unit step with the H∞ controller ({numref}`fig-pitch`).

# %%
#| name: fig-pitch
#| caption: Pitch angle during the unit depth step of the nominal H∞ loop (the paper's Fig. 11),
#|   on the linear model.
fig = closed_loop_step_figure(
    {"H∞": step}, "Pitch angle, H∞ controller", show_pitch=True
)

# %% tags=hide-input
Markdown(
    "The largest pitch excursion of the linear model is "
    f"{shown(np.degrees(np.max(np.abs(step['theta']))))}°, reached "
    f"{shown(step['t'][np.argmax(np.abs(step['theta']))], 'fast')} s after the step."
)

# %% [markdown]
# The vehicle pitches nose-down to start the dive and back. An excursion of several hundred degrees
# is more than a full turn: that is the linear model's answer, not a vehicle's. Eq. 5 holds only for
# small angles ($\sin\theta \approx \theta$, $\cos\theta \approx 1$), and behind the excursion is a fin
# command of tens of thousands of degrees ({numref}`fig-hinf-step`). A real stern plane saturates at a few tens of degrees,
# and the hydrostatic restoring moment (in $\sin\theta$) then keeps the pitch within tens of degrees.
# A 1 m depth change needs far less: at 1 m/s, 10° of pitch held for about 6 s ($1/\sin 10°$). The
# chapter {doc}`beyond` runs the same controller on a nonlinear model of a real vehicle with a bounded
# fin.
