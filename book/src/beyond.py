# %% [markdown]
# # Beyond the paper
#
# Every result so far comes from the paper's linear third-order plant, with an unbounded fin. That
# plant leaves out what decides whether a depth autopilot works on a real vehicle: a stern plane that
# saturates, a fin bias, and (in the second part of this chapter) the heave dynamics, fin lift that
# grows with $U^2$, the servo's lag and rate limit, the sample rate, windup and large pitch angles.
# Symbols are those of the {doc}`notation` page.

# %% tags=hide-input
import numpy as np
from IPython.display import Markdown

from auvlib import analysis, figures, simulate
from auvlib.better import better_design, disturbance_design, prefiltered_step
from auvlib.digits import shown
from auvlib.reproduce import core_results
from auvlib.study import PAPER, StudyParameters
from auvlib.tables import styled
from auvlib.verify import verify_design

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
hinf = res["hinf"]
limit = np.radians(study.fin_limit_deg)
step = analysis.closed_loop_step(hinf.K, plant)

# %% [markdown]
# ## On the paper's plant
#
# (sec-fin-limits)=
# ### Fin limits
# A stern plane saturates at about ±25° (the parameter `fin_limit_deg`). The paper's H∞ controller
# with the fin limited, on the paper's plant, is {numref}`fig-fin-limited`.

# %%
#| name: fig-fin-limited
#| caption: Unit depth step of the paper's H∞ controller on the paper's plant, with the stern
#|   plane limited to ±`fin_limit_deg`.
sat = simulate.simulate_loop(hinf.K, fin_limit=limit, plant_ss=plant)
fig = figures.closed_loop_step_figure(
    {"H∞, fin limited": sat},
    f"H∞ controller, ±{study.fin_limit_deg:g}° stern plane",
    fin_limit=limit,
)

# %%
styled(analysis.step_table({"H∞, unlimited fin": step, "H∞, fin limited": sat}))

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
slowest = res["hinf_verification"].slowest_pole
Markdown(
    f"After 100 s the depth error is still {shown(abs(dist['z'][-1]))} m. "
    f"The slowest closed-loop pole is at {shown(slowest, 'fast')} rad/s."
)

# %% [markdown]
# The near-cancellation of the integrator leaves a closed-loop pole at about $-\varepsilon$: $S$ and
# $T$ do not see it, but $GS$ (input disturbance to depth) does, so a fin bias is rejected only over
# hours.
#
# (sec-better-design)=
# ### A better design
# Weights chosen by the study (`data/better_weights.json`): $W_1$ with near-integral action and a
# 1.5 bound on $|S|$, $W_2 = 2$ to price fin motion ({numref}`fig-better-design`).

# %%
#| name: fig-better-design
#| caption: Unit depth step of the study's fin-aware H∞ design against the paper's, on the paper's
#|   plant, with the fin limit drawn.
bd = better_design(speed=study.speed)
vb = verify_design(bd)
sb = analysis.closed_loop_step(bd.K, plant)
satb = simulate.simulate_loop(bd.K, fin_limit=limit, plant_ss=plant)
fig = figures.closed_loop_step_figure(
    {"study's design": sb, "paper's H∞": step},
    "A fin-aware design against the paper's",
    fin_limit=limit,
)

# %%
styled(analysis.step_table({"fin-aware": sb, "fin-aware, fin limited": satb}))

# %% [markdown]
# The fin now stays inside its limit and the step settles at 1 m. But the controller still cancels
# the integrator, so a fin bias is still rejected only over hours:

# %%
db = simulate.simulate_loop(
    bd.K,
    reference=0.0,
    input_disturbance=np.radians(1.0),
    t_final=100.0,
    dt=1e-3,
    plant_ss=plant,
)
Markdown(
    f"With the fin-aware design ($\\gamma = {shown(bd.gamma)}$, verified on the "
    f"exact plant: {'yes' if vb.ok else 'no'}), a 1° fin bias still leaves "
    f"{shown(abs(db['z'][-1]))} m of depth error after 100 s; the slowest "
    f"closed-loop pole is at {shown(vb.slowest_pole, 'fast')} rad/s."
)

# %% [markdown]
# (sec-disturbance-design)=
# ### A better design, with disturbance rejection
# Adding the fin disturbance $d$ as a second exogenous input of the generalised plant (it enters like
# $u$ but is not weighted by $W_2$) puts $GS$ into the H∞ objective, so cancelling the integrator is
# no longer optimal. Tracking and disturbance rejection then pull one loop in two directions; a
# first-order reference prefilter $1/(\tau s + 1)$ (a two-degree-of-freedom loop) keeps the step
# smooth ({numref}`fig-disturbance-design`). Weights, disturbance scaling and $\tau$ are in
# `data/better_weights.json`.

# %%
#| name: fig-disturbance-design
#| caption: Prefiltered unit depth step of the design with a disturbance channel, against the
#|   fin-aware design, on the paper's plant.
dd = disturbance_design(speed=study.speed)
vd = verify_design(dd)
ramp = prefiltered_step()
sd = simulate.simulate_loop(dd.K, reference=ramp, dt=1e-3, plant_ss=plant)
sdl = simulate.simulate_loop(
    dd.K, reference=ramp, dt=1e-3, fin_limit=limit, plant_ss=plant
)
fig = figures.closed_loop_step_figure(
    {"with disturbance channel + prefilter": sd, "fin-aware (1-DOF)": sb},
    "The study's designs, unit depth step",
    fin_limit=limit,
)

# %%
styled(
    analysis.step_table(
        {"disturbance channel": sd, "disturbance channel, fin limited": sdl}
    )
)

# %%
#| name: fig-fin-bias
#| caption: Depth error after a constant 1° fin bias, for the paper's H∞ controller and the
#|   study's two designs, on the paper's plant.
dd_dist = simulate.simulate_loop(
    dd.K,
    reference=0.0,
    input_disturbance=np.radians(1.0),
    t_final=100.0,
    dt=1e-3,
    plant_ss=plant,
)
biased = {
    "paper's H∞": dist,
    "fin-aware (1-DOF)": db,
    "with disturbance channel": dd_dist,
}
fig = figures.disturbance_figure(biased, fin_bias_deg=1.0)

# %%
Markdown(
    f"The design with a disturbance channel ($\\gamma = {shown(dd.gamma)}$, "
    f"verified: {'yes' if vd.ok else 'no'}; slowest closed-loop pole "
    f"{shown(vd.slowest_pole, 'fast')} rad/s) removes the fin bias: after 100 s "
    f"the depth error is {shown(abs(dd_dist['z'][-1]), 'fast')} m, with a peak of "
    f"{shown(np.max(np.abs(dd_dist['z'])))} m ({{numref}}`fig-fin-bias`)."
)

# %% [markdown]
# (sec-remus-model)=
# ## A real vehicle: the REMUS 100
#
# The paper's Table 1 ($I_{yy} = 3.45$ kg m², $M_{\dot q} = -4.88$ kg m²) matches the REMUS 100 of
# Prestero {cite}`prestero_2001`, the vehicle Fossen's handbook {cite}`fossen_2011` also describes.
# `auvlib.remus` models its depth plane at a constant forward speed $U$: heave velocity $w$, pitch rate
# $q$, depth $z$ (positive down) and pitch $\theta$ (positive nose up), with the origin at the centre of
# buoyancy and $x_G = 0$:
#
# $$
# \begin{aligned}
# (m - Z_{\dot w})\,\dot w - Z_{\dot q}\,\dot q &= Z_{uw} U w + (Z_{uq} + m)\,U q
#   + Z_{w|w|}\, w|w| + Z_{q|q|}\, q|q| \\
# &\quad + m z_G q^2 + Z_{uu\delta_s} U^2 \delta_s + (W - B)\cos\theta, \\
# -M_{\dot w}\,\dot w + (I_{yy} - M_{\dot q})\,\dot q &= M_{uw} U w + M_{uq} U q
#   + M_{w|w|}\, w|w| + M_{q|q|}\, q|q| \\
# &\quad - m z_G w q - z_G W \sin\theta + M_{uu\delta_s} U^2 \delta_s + M_d, \\
# \dot z &= -U\sin\theta + w\cos\theta, \qquad \dot\theta = q .
# \end{aligned}
# $$
#
# The fin lift grows with $U^2$, the hydrostatic moment is in $\sin\theta$, and $M_d$ is a pitch-moment
# disturbance (a trim error). The stern plane is a servo: the command is clipped to the angle limit,
# then the fin follows it with a first-order lag whose rate is limited. The coefficients, from
# `data/remus100.json`:

# %% tags=hide-input
from auvlib import remus, vehicle_tables

styled(vehicle_tables.coefficient_table(), wrap=("Meaning", "Source"))

# %%
styled(vehicle_tables.actuator_table(), wrap=("Source",))

# %% [markdown]
# The model is checked against its own small-signal linearisation (`remus.linearise`, the analytic
# Jacobian at level trim): a small fin step held from trim, with the nonlinear model's actual fin angle
# driving the linear one.

# %%
small = remus.small_signal_check(fin_deg=0.01)
larger = remus.small_signal_check(fin_deg=0.05)
dz = shown(100 * small["depth_mismatch"], "fast")
dtheta = shown(100 * small["pitch_mismatch"], "fast")
Markdown(
    f"For a {small['fin_deg']:g}° fin step at {small['speed']:g} m/s the depth and "
    f"pitch of the two models differ by at most {dz} % and {dtheta} % of their peaks "
    f"over {small['duration']:g} s (tolerance 2 %). The mismatch grows in proportion "
    f"to the step ({shown(100 * larger['pitch_mismatch'], 'fast')} % for "
    f"{larger['fin_deg']:g}°): it is the quadratic cross-flow damping, so the tangent "
    "is right."
)

# %% [markdown]
# (sec-remus-vs-paper)=
# ### How far the paper's plant is from this vehicle
#
# The paper's eq. 7 at the same speed against the REMUS linearisation, at four speeds:

# %%
speeds = (1.0, 1.5, 2.0, 2.5)
gains, roots = vehicle_tables.plant_comparison_tables(speeds=speeds)
styled(gains)

# %%
styled(roots)

# %% [markdown]
# Three differences matter for a depth autopilot.
#
# * **Fin effectiveness.** The paper's $B = \dot q/\delta_s$ is the same at every speed; on the vehicle
#   it grows with $U^2$. At 1 m/s the paper's fin is several times stronger than the REMUS fin; near
#   2.5 m/s they are alike.
# * **The heave dynamics and their zeros.** The paper's plant has no heave state. On the REMUS, the
#   Munk moment ($M_{uw} > 0$) outweighs the restoring lift of body and fins: the open-loop vehicle is
#   unstable in pitch at every speed, and depth over fin has a right-half-plane zero (the vehicle first
#   rises when the fin dives it). An autopilot for this vehicle must stabilise pitch.
# * **Steady pitch.** With the fin held, the Munk moment adds to the fin's: a REMUS holds far more
#   pitch per degree of fin than Table 1 implies, and from about 1.5 m/s a held hard-over fin would loop
#   the vehicle. The *hard-over bound* (fin hard over from $t = 0$, with the servo's lag and rate limit,
#   until the depth first reaches the 2 % band; pitch held at 90° at most) is the physical limit
#   against which the settling times below are read.
#
# (sec-mdelta-revisited)=
# ### The $M_{\delta_s}$ erratum, revisited
#
# Table 1 prints $M_{\delta_s} = -3.46$; eq. 7's $B = -4.16$ needs $-34.6$ (the {ref}`errata
# <sec-errata>` of the reproduction report). Which one is the slip? The REMUS 100 gives evidence:

# %%
evidence = remus.mdelta_evidence()
styled(vehicle_tables.mdelta_table(evidence), wrap=("Quantity",))

# %%
Markdown(evidence["verdict"])
