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
Markdown(
    f"After 100 s the depth error is still {shown(abs(dist['z'][-1]))} m. The slowest "
    "closed-loop pole is at "
    f"{shown(res['hinf_verification'].slowest_pole, 'fast')} rad/s."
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
    f"With the fin-aware design ($\\gamma = {shown(bd.gamma)}$, verified on the exact plant: "
    f"{'yes' if vb.ok else 'no'}), a 1° fin bias still leaves "
    f"{shown(abs(db['z'][-1]))} m of depth error after 100 s; the slowest closed-loop pole is "
    f"at {shown(vb.slowest_pole, 'fast')} rad/s."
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
sdl = simulate.simulate_loop(dd.K, reference=ramp, dt=1e-3, fin_limit=limit, plant_ss=plant)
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
fig = figures.disturbance_figure(
    {"paper's H∞": dist, "fin-aware (1-DOF)": db, "with disturbance channel": dd_dist},
    fin_bias_deg=1.0,
)

# %%
Markdown(
    f"The design with a disturbance channel ($\\gamma = {shown(dd.gamma)}$, verified: "
    f"{'yes' if vd.ok else 'no'}; slowest closed-loop pole "
    f"{shown(vd.slowest_pole, 'fast')} rad/s) removes the fin bias: after 100 s the depth "
    f"error is {shown(abs(dd_dist['z'][-1]), 'fast')} m, with a peak of "
    f"{shown(np.max(np.abs(dd_dist['z'])))} m ({{numref}}`fig-fin-bias`)."
)
