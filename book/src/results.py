# %% [markdown]
# # Results
#
# This chapter regenerates the figures of the paper's Section 6 {cite}`nag_hinf_depth` with the controllers of
# the mixed-sensitivity
# chapter, and for each says what the paper claims and what the reproduction shows. Loop convention:
# $e = r - z$, $\delta_s = K e$; all steps are 1 m depth steps.

# %%
import numpy as np

from auvlib import analysis, figures, robust, simulate, uncertainty
from auvlib.better import better_design, disturbance_design, prefiltered_step
from auvlib.digits import shown
from auvlib.loops import loop_functions
from auvlib.model import depth_plane_ss
from auvlib.params import model_data, paper_values
from auvlib.reproduce import core_results
from auvlib.study import PAPER, StudyParameters
from auvlib.verify import verify_design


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

# %%
study = StudyParameters.from_values(
    W1=W1,
    W2=W2,
    W3=W3,
    speed=speed,
    backoff=backoff,
    fin_limit_deg=fin_limit_deg,
)
plant = depth_plane_ss(speed=study.speed)
res = core_results(study)
hinf, h2 = res["hinf"], res["h2"]
paper = {k: v["value"] for k, v in paper_values().items()}
samples = uncertainty.sample_factors(
    model_data()["random_samples"], seed=model_data()["seed"]
)
vertices = uncertainty.vertex_factors()
print(f"γ_opt = {hinf.gamma_opt:.4g}")
print(
    f"H∞ controller: γ = {hinf.gamma:.4g}, order {hinf.controller_order};  H2 controller: order {h2.controller_order}"
)
print(
    f"{len(samples)} random samples (seed {model_data()['seed']}) and {len(vertices)} vertices of the uncertainty box"
)

# %% [markdown]
# (sec-fig4)=
# ## Fig. 4 — nominal closed loop with the H∞ controller
# *Paper:* "very good set point tracking". The reproduction:

# %%
step = analysis.closed_loop_step(hinf.K, plant)
m = analysis.step_metrics(step["t"], step["z"], step["u"])
print(
    f"overshoot {m.overshoot:.3g} %, rise time {m.rise_time:.3g} s, z(30 s) = {m.final_value:.4g} m, "
    f"peak fin command {np.degrees(m.peak_control):.4g} deg"
)
fig = figures.closed_loop_step_figure(
    {"H∞ (γ = backoff·γ_opt)": step}, "Fig. 4 — nominal plant, H∞ controller"
)

# %% [markdown]
# The depth reaches the set point quickly, with an overshoot, but it does **not** settle at 1 m within 30 s:
# the optimal controller has a zero at $s \approx -\varepsilon$ that cancels the (shifted) integrator, so the
# loop behaves like a type-0 loop whose residual error decays with the time constant $1/\varepsilon$. The fin
# command peaks at thousands of degrees: with $W_2 = 0.001$ the design puts essentially no price on control,
# which a real stern plane (±25° or so) cannot deliver — see *Beyond the paper* below.
#
# (sec-fig5)=
# ## Fig. 5 — uncertain closed loop with the H∞ controller
# *Paper:* the system is stable and tracks well for all uncertain samples.

# %%
fig = figures.uncertain_closed_loop_steps(hinf.K, samples, vertices, speed=study.speed)

# %% [markdown]
# (sec-fig6)=
# ## Fig. 6 — sensitivity of the uncertain loops
# *Paper:* "a peak occurs near $10^2$ rad/s, indicating a singularity at that frequency".

# %%
peaks = [
    analysis.sensitivity_peak(uncertainty.perturbed_plant(f, speed=study.speed), hinf.K)
    for f in samples
]
worst_sample = int(np.argmax([p for p, _ in peaks]))
print(
    f"nominal ‖S‖∞ = {res['sensitivity_peak']:.4g} at {res['sensitivity_peak_frequency']:.4g} rad/s"
)
print(
    f"largest sampled ‖S‖∞ = {peaks[worst_sample][0]:.4g} at {peaks[worst_sample][1]:.4g} rad/s"
)
print(
    f"|S| at the paper's {paper['sensitivity_peak_frequency']:g} rad/s (nominal): {res['S_at_paper_frequency']:.4g}"
)
fig = figures.sensitivity_magnitudes(
    hinf.K,
    samples,
    vertices,
    mark=paper["sensitivity_peak_frequency"],
    speed=study.speed,
    title="Fig. 6 — |S(jω)| for the uncertain samples",
)

# %% [markdown]
# The peak of $|S|$ is near 10 rad/s for every sample, not near $10^2$ rad/s, and it is a modest resonance
# ($\|S\|_\infty$ below 2 for every sample), not a singularity. At $10^2$ rad/s $|S| \approx 1$. What does peak near
# $10^2$ rad/s is the control sensitivity $KS$ (printed in the reproduction report): the paper's plots were
# possibly of $KS$ or of the weighted closed loop.
#
# (sec-fig7)=
# ## Fig. 7 — worst-case sensitivity over the uncertainty box
# *Paper:* the worst-case $|S|$ has the same peak near $10^2$ rad/s.

# %%
mc = robust.sample_analysis(
    hinf.K, samples=2000, seed=model_data()["seed"], speed=study.speed
)
mc_summary = robust.summarise(mc)
wc = robust.optimise_worst_sensitivity(hinf.K, speed=study.speed)
print(
    f"2000 samples: largest ‖S‖∞ = {mc_summary['worst_sensitivity_peak']:.4g} at "
    f"{mc_summary['worst_sensitivity_frequency']:.4g} rad/s"
)
print(
    f"worst case over the box (optimised): ‖S‖∞ = {wc['peak']:.4g} at {wc['frequency']:.4g} rad/s"
)
print(
    "reached at factors:", ", ".join(f"{k} × {v:.4g}" for k, v in wc["factors"].items())
)
fig = figures.sensitivity_magnitudes(
    hinf.K,
    [],
    vertices,
    worst=list(wc["factors"].values()),
    speed=study.speed,
    mark=paper["sensitivity_peak_frequency"],
    title="Fig. 7 — worst-case |S(jω)| over the uncertainty box",
)

# %% [markdown]
# The worst case found by optimisation is at least the largest of 2000 samples (the factors it reaches are
# printed above); the peak is again near 10 rad/s, not near $10^2$ rad/s. At low frequency $|S|$ levels off
# instead of falling towards zero: the controller's zero at $-\varepsilon$ cancels the integrator, so the loop
# has integral action only below about $10^{-4}$ rad/s.
#
# %% [markdown]
# (sec-fig8)=
# ## Fig. 8 — singular values of S and T
# *Paper:* "a hump in the singular value plot of the sensitivity function at the same frequency" (10² rad/s).

# %%
L = loop_functions(hinf.plant, hinf.K)
fig = figures.singular_value_plot({"σ(S)": L.S, "σ(T)": L.T})

# %% [markdown]
# For a single-input single-output loop the singular values are the magnitudes; the hump of $\sigma(S)$ is the
# same one as in Fig. 6, near 10 rad/s, where $\sigma(T)$ rolls off.
#
# (sec-fig9)=
# ## Fig. 9 — the LQG (H2) controller
# *Paper:* the two norm is the value printed below; the H2 design overshoots more and oscillates slightly before settling.

# %%
vh = res["h2_verification"]
print(
    f"closed-loop H2 norm: {vh.h2_norm:.5g} (paper {paper['h2_norm']:g}, "
    f"difference {abs(vh.h2_norm / paper['h2_norm'] - 1) * 100:.2g} %)"
)
step2 = analysis.closed_loop_step(h2.K, plant)
m2 = analysis.step_metrics(step2["t"], step2["z"], step2["u"])
print(
    f"H2: overshoot {m2.overshoot:.3g} % (H∞: {m.overshoot:.3g} %), z(30 s) = {m2.final_value:.4g} m"
)
fig = figures.closed_loop_step_figure(
    {"H2 / LQG": step2, "H∞": step}, "Fig. 9 — nominal plant, H2 controller"
)

# %% [markdown]
# (sec-fig10-results)=
# ## Fig. 10 — the mixed H2/H∞ controller
# The mixed design needs its own LMI machinery and a search over the paper's unstated channel choices; Fig. 10
# and that search are in the chapter *Mixed H2/H∞ design*, and its rows in the reproduction report.
#
# (sec-fig11)=
# ## Fig. 11 — pitch angle
# *Paper:* the pitch response to a unit step with the H∞ controller.

# %%
fig = figures.closed_loop_step_figure(
    {"H∞": step}, "Fig. 11 — pitch angle, H∞ controller", show_pitch=True
)
print(f"largest pitch excursion: {np.degrees(np.max(np.abs(step['theta']))):.4g} deg")

# %% [markdown]
# The vehicle pitches nose-down to start the dive and back. The largest excursion printed above is several
# hundred degrees, reached within a fraction of a second: more than a full turn. That is the linear model's
# answer, not a vehicle's. Eq. 5 holds only for small angles ($\sin\theta \approx \theta$, $\cos\theta
# \approx 1$), and behind the excursion is a fin command of tens of thousands of degrees (Fig. 4). A real
# stern plane saturates at 15–25°, and the hydrostatic restoring moment (in $\sin\theta$) then keeps the
# pitch within tens of degrees. A 1 m depth change needs far less: at 1 m/s, 10° of pitch held for about 6 s
# ($1/\sin 10°$). The fin-limited loop below shows what the same controller does with a bounded fin.
#
# ## Beyond the paper
# ### Fin limits
# A stern plane saturates at about ±25° (the parameter `fin_limit_deg`). The same H∞ controller with the fin
# limited:

# %%
limit = np.radians(study.fin_limit_deg)
sat = simulate.simulate_loop(hinf.K, fin_limit=limit, plant_ss=plant)
print(
    f"with a ±{np.degrees(limit):.3g}° fin: z(30 s) = {sat['z'][-1]:.4g} m (unlimited: {m.final_value:.4g} m)"
)
fig = figures.closed_loop_step_figure(
    {"H∞, fin limited": sat},
    f"H∞ controller with a ±{study.fin_limit_deg:g}° stern plane",
    fin_limit=limit,
)

# %% [markdown]
# (sec-input-disturbance)=
# ### Input disturbance
# A constant fin trim error of 1° (a fin bias, or a pitching moment of the same size):

# %%
dist = simulate.simulate_loop(
    hinf.K,
    reference=0.0,
    input_disturbance=np.radians(1.0),
    t_final=100.0,
    plant_ss=plant,
)
print(
    f"depth error after 100 s: {dist['z'][-1]:.4g} m;  slowest closed-loop pole "
    f"{shown(res['hinf_verification'].slowest_pole, 'fast')} rad/s"
)

# %% [markdown]
# The near-cancellation of the integrator leaves a closed-loop pole at about $-\varepsilon$: $S$ and $T$ do
# not see it, but $GS$ (input disturbance to depth) does, so a fin bias is rejected only over hours.
#
# ### A better design
# Weights chosen by the study (`data/better_weights.json`): $W_1$ with near-integral action and a 1.5 bound on
# $|S|$, $W_2 = 2$ to price fin motion.

# %%
bd = better_design(speed=study.speed)
vb = verify_design(bd)
sb = analysis.closed_loop_step(bd.K, plant)
mb = analysis.step_metrics(sb["t"], sb["z"], sb["u"])
satb = simulate.simulate_loop(bd.K, fin_limit=limit, plant_ss=plant)
print(f"γ = {bd.gamma:.4g}, verified on the exact plant: {vb.ok}")
print(
    f"overshoot {mb.overshoot:.3g} %, 2 % settling {mb.settling_time:.3g} s, z(30 s) = {mb.final_value:.4g} m, "
    f"peak fin {np.degrees(mb.peak_control):.3g} deg;  with the fin limit z(30 s) = {satb['z'][-1]:.4g} m"
)
fig = figures.closed_loop_step_figure(
    {"study's design": sb, "paper's H∞": step},
    "A fin-aware design against the paper's",
    fin_limit=limit,
)

# %% [markdown]
# The fin now stays inside its limit and the step settles at 1 m. But the controller still cancels the
# integrator, so a fin bias is still rejected only over hours:

# %%
db = simulate.simulate_loop(
    bd.K,
    reference=0.0,
    input_disturbance=np.radians(1.0),
    t_final=100.0,
    dt=1e-3,
    plant_ss=plant,
)
print(
    f"1° fin bias, depth error after 100 s: {db['z'][-1]:.3g} m;  slowest closed-loop pole "
    f"{shown(vb.slowest_pole, 'fast')} rad/s"
)

# %% [markdown]
# ### A better design, with disturbance rejection
# Adding the fin disturbance $d$ as a second exogenous input of the generalised plant (it enters like $u$ but
# is not weighted by $W_2$) puts $GS$ into the H∞ objective, so cancelling the integrator is no longer optimal.
# Tracking and disturbance rejection then pull one loop in two directions; a first-order reference prefilter
# $1/(\tau s + 1)$ (a two-degree-of-freedom loop) keeps the step smooth. Weights, disturbance scaling and
# $\tau$ are in `data/better_weights.json`.

# %%
dd = disturbance_design(speed=study.speed)
vd = verify_design(dd)
ramp = prefiltered_step()
sd = simulate.simulate_loop(dd.K, reference=ramp, dt=1e-3, plant_ss=plant)
md = analysis.step_metrics(sd["t"], sd["z"], sd["u"])
sdl = simulate.simulate_loop(
    dd.K, reference=ramp, dt=1e-3, fin_limit=limit, plant_ss=plant
)
dd_dist = simulate.simulate_loop(
    dd.K,
    reference=0.0,
    input_disturbance=np.radians(1.0),
    t_final=100.0,
    dt=1e-3,
    plant_ss=plant,
)
print(
    f"γ = {dd.gamma:.4g}, verified on the exact plant: {vd.ok}, slowest closed-loop pole {shown(vd.slowest_pole, 'fast')} rad/s"
)
print(
    f"prefiltered step: overshoot {md.overshoot:.3g} %, 2 % settling {md.settling_time:.3g} s, "
    f"z(30 s) = {md.final_value:.4g} m, peak fin {np.degrees(md.peak_control):.3g} deg; "
    f"with the fin limit z(30 s) = {sdl['z'][-1]:.4g} m"
)
print(
    f"1° fin bias, depth error after 100 s: {dd_dist['z'][-1]:.2e} m (peak {np.max(np.abs(dd_dist['z'])):.3g} m)"
)
fig = figures.closed_loop_step_figure(
    {"with disturbance channel + prefilter": sd, "fin-aware (1-DOF)": sb},
    "The study's designs, unit depth step",
    fin_limit=limit,
)

# %%
fig = figures.disturbance_figure(
    {"paper's H∞": dist, "fin-aware (1-DOF)": db, "with disturbance channel": dd_dist},
    fin_bias_deg=1.0,
)
