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
import pandas as pd
from IPython.display import Markdown

from auvlib.base import shown
from auvlib.book import (
    actuator_table,
    autopilot_structure_diagram,
    better_design_table,
    closed_loop_step_figure,
    coefficient_table,
    disturbance_display,
    disturbance_figure,
    mdelta_table,
    noise_display,
    pid_gain_table,
    plant_comparison_tables,
    requirement_verdicts,
    requirements_measured,
    requirements_summary,
    requirements_table,
    robust_display,
    robust_nonlinear_display,
    run_table,
    runs_table,
    sample_time_display,
    specification_table,
    study_autopilot_table,
    styled,
    vehicle_runs_figure,
)
from auvlib.control import closed_loop_step, simulate_loop, step_table, verify_design
from auvlib.study import (
    PAPER,
    StudyParameters,
    better_design,
    compare_autopilots,
    core_results,
    disturbance_design,
    disturbance_table,
    mdelta_evidence,
    noise_table,
    prefiltered_step,
    robust_nonlinear_table,
    robust_stability_table,
    sample_time_table,
)
from auvlib.vehicle import (
    Remus100,
    depth_error_loop_check,
    linearise,
    make_autopilot,
    paper_controller,
    run_autopilot,
    simulate_depth_change,
    small_signal_check,
    specified_speed_range,
)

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
step = closed_loop_step(hinf.K, plant)

# %% [markdown]
# ## On the paper's plant
#
# (sec-fin-limits)=
# ### Fin limits
# A real stern plane saturates. The paper's H∞ controller with the fin limited to the fin travel of
# the study's parameters ({doc}`reproduce`), on the paper's plant, is {numref}`fig-fin-limited`.

# %%
#| name: fig-fin-limited
#| caption: Unit depth step of the paper's H∞ controller on the paper's plant, with the stern
#|   plane limited to the fin travel of the parameters (drawn dashed).
sat = simulate_loop(hinf.K, fin_limit=limit, plant_ss=plant)
fig = closed_loop_step_figure(
    {"H∞, fin limited": sat},
    f"H∞ controller, ±{study.fin_limit_deg:g}° stern plane",
    fin_limit=limit,
)

# %%
styled(step_table({"H∞, unlimited fin": step, "H∞, fin limited": sat}))

# %% [markdown]
# (sec-input-disturbance)=
# ### Input disturbance
# A constant fin trim error of 1° (a fin bias, or a pitching moment of the same size):

# %% tags=hide-input
dist = simulate_loop(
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
# bound on $|S|$ at high frequency, a constant $W_2$ large enough to price fin motion, and eq. 18's
# $W_3$. The table gives them with this design's level and order, beside those of the design of
# {ref}`the next section <sec-disturbance-design>`, which adds a fin-disturbance channel and a
# reference prefilter:

# %%
bd = better_design(speed=study.speed)
dd = disturbance_design(speed=study.speed)
styled(
    better_design_table({"fin-aware": bd, "with disturbance channel": dd})
)

# %% [markdown]
# Its unit step, on the paper's plant with the fin limit ({numref}`fig-better-design`):

# %%
#| name: fig-better-design
#| caption: Unit depth step of the study's fin-aware H∞ design against the paper's, on the paper's
#|   plant, with the fin limit drawn.
vb = verify_design(bd)
sb = closed_loop_step(bd.K, plant)
satb = simulate_loop(bd.K, fin_limit=limit, plant_ss=plant)
fig = closed_loop_step_figure(
    {"study's design": sb, "paper's H∞": step},
    "A fin-aware design against the paper's",
    fin_limit=limit,
)

# %%
styled(step_table({"fin-aware": sb, "fin-aware, fin limited": satb}))

# %% [markdown]
# The fin now stays inside its limit and the step settles at 1 m. But the controller still cancels
# the integrator, so a fin bias is still rejected only over hours:

# %% tags=hide-input
db = simulate_loop(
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
# smooth ({numref}`fig-disturbance-design`). The disturbance's weight and $\tau$ are in the
# table of {ref}`sec-better-design`.

# %%
#| name: fig-disturbance-design
#| caption: Prefiltered unit depth step of the design with a disturbance channel, against the
#|   fin-aware design, on the paper's plant.
vd = verify_design(dd)
ramp = prefiltered_step()
sd = simulate_loop(dd.K, reference=ramp, dt=1e-3, plant_ss=plant)
sdl = simulate_loop(
    dd.K, reference=ramp, dt=1e-3, fin_limit=limit, plant_ss=plant
)
fig = closed_loop_step_figure(
    {"with disturbance channel + prefilter": sd, "fin-aware (1-DOF)": sb},
    "The study's designs, unit depth step",
    fin_limit=limit,
)

# %%
styled(
    step_table(
        {"disturbance channel": sd, "disturbance channel, fin limited": sdl}
    )
)

# %%
#| name: fig-fin-bias
#| caption: Depth error after a constant 1° fin bias, for the paper's H∞ controller and the
#|   study's two designs, on the paper's plant.
dd_dist = simulate_loop(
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
fig = disturbance_figure(biased, fin_bias_deg=1.0)

# %% tags=hide-input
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
# The study's model of the vehicle has its depth plane at a constant forward speed $U$: heave velocity $w$, pitch rate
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

# %%
styled(coefficient_table())

# %%
styled(actuator_table())

# %% [markdown]
# The model is checked against its own small-signal linearisation (`linearise`, the analytic
# Jacobian at level trim): a small fin step held from trim, with the nonlinear model's actual fin angle
# driving the linear one.

# %% tags=hide-input
small = small_signal_check(fin_deg=0.01)
larger = small_signal_check(fin_deg=0.05)
dz = shown(100 * small["depth_mismatch"], "fast")
dtheta = shown(100 * small["pitch_mismatch"], "fast")
Markdown(
    f"For a {small['fin_deg']:g}° fin step at {small['speed']:g} m/s the depth "
    f"and pitch of the two models differ by at most {dz} % and {dtheta} % of "
    f"their peaks over {small['duration']:g} s (tolerance 2 %). The mismatch "
    "grows in proportion to the step "
    f"({shown(100 * larger['pitch_mismatch'], 'fast')} % for "
    f"{larger['fin_deg']:g}°): it is the quadratic cross-flow damping, so the "
    "tangent is right."
)

# %% [markdown]
# (sec-remus-vs-paper)=
# ### How far the paper's plant is from this vehicle
#
# The paper's eq. 7 at the same speed against the REMUS linearisation, at four speeds:

# %%
speeds = (1.0, 1.5, 2.0, 2.5)
gains, roots = plant_comparison_tables(speeds=speeds)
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

# %% tags=hide-input
evidence = mdelta_evidence()
Markdown(
    f"Table 1 prints $M_{{\\delta_s}} = {evidence['Mdelta_table1']:g}$; eq. 7's "
    f"$B = {evidence['B_eq7']:g}$ needs ${shown(evidence['Mdelta_eq7'])}$ (the "
    "{ref}`errata <sec-errata>` of the reproduction report). Which one is the slip? "
    "The REMUS 100 gives evidence:"
)

# %%
styled(mdelta_table(evidence))

# %% tags=hide-input
Markdown(evidence["verdict"])

# %% [markdown]
# (sec-autopilots)=
# ## Depth autopilots for the vehicle
#
# The library gives every controller one small interface, so that any simulator can drive
# it step by step (pure numpy, no global state):
#
# ```python
# ap = make_autopilot(kind, speed=1.0, dt=0.005, fin_limit_deg=15.0)
# ap.reset(depth=20.0, pitch=0.0)                        # trimmed at this depth
# delta = ap.step(depth_ref, depth, pitch, pitch_rate)   # stern-plane command, rad
# ```
#
# with `kind` one of `"paper"` (the paper's H∞ controller, on the depth error only), `"pid"`,
# `"study"`, a `Design` or a controller file written by `python -m auvlib design --export`. Each
# holds its discretised controller, its saturation and anti-windup, and its schedule on $U$. The
# same runs are on the command line:
# `python -m auvlib simulate --autopilot study --speed 1 --step 10 --json`.
#
# * **`"pid"`** is the classical cascade a practitioner would pick: a PID pitch loop with rate
#   feedback, tuned by successive loop closure (inner loop at $\omega_n = 1.5$ rad/s, $\zeta = 0.8$,
#   on the REMUS linearisation with heave coupling and servo lag), and a PI depth loop a few times
#   slower that commands a limited pitch angle; gains scheduled with $1/U^2$ for the fin lift;
#   back-calculation anti-windup on the pitch integrator, clamping on the depth integrator.
# * **`"study"`** is an H∞ design for this vehicle. The hull is statically unstable, so a pitch-rate
#   damper $\delta_s \mathrel{+}= k_q q$ comes first. On it sit two mixed-sensitivity H∞ loops,
#   each synthesised with the book's own routines at the vehicle's speed (gain scheduling by
#   design point) with a plant-input disturbance channel, so that no controller cancels the plant's
#   slow poles (the paper's defect): an inner loop from pitch error to fin, and an outer loop from
#   depth error to a limited pitch reference: the limit is lowered at speed by the pitch loop's own
#   step overshoot, so that the pitch peak stays at a design value inside 30°. A first-order reference
#   filter kept within 2 m of the target keeps a large step from being slowed; an integrator zone
#   keeps the integral action of the double-integrating depth loop out of a manoeuvre (so a small
#   step does not overshoot), but not out of a standing offset. Anti-windup holds the controllers'
#   slow modes while their output is limited and pushed further in. The reason for each value is
#   in `data/autopilot.json`; the structure, the weights and gains follow.
#
# (sec-autopilot-structure)=
# ### The two autopilots, drawn and tabulated
#
# {numref}`fig-autopilot-structure` is the study autopilot. The weights of its two loops are
# mixed-sensitivity weights of the kind of eq. 18, with near-integral action in $W_1$, a fin (or
# pitch-reference) price in $W_2$ that stiffens above the loop's bandwidth, and a roll-off in $W_3$,
# all scaled with the speed; the table gives them as the design uses them at two speeds.

# %%
#| name: fig-autopilot-structure
#| caption: The study autopilot for the REMUS 100: reference filter, depth loop, limited pitch
#|   reference, pitch loop, pitch-rate damper and servo, with the anti-windup that holds the loops'
#|   slow modes while a limit is active.
fig = autopilot_structure_diagram()

# %%
styled(study_autopilot_table(speeds=(1.0, 2.5)), wrap=("Part", "Quantity"))

# %% [markdown]
# The PID baseline's gains at the same speeds, from its successive loop closure (the law of each
# gain is in its row):

# %%
styled(pid_gain_table(speeds=(1.0, 2.5)))

# %% [markdown]
# (sec-paper-on-vehicle)=
# ### The paper's controller on the vehicle
#
# {numref}`fig-vehicle-10m` runs the three autopilots for a 10 m depth change at 1 m/s on the
# nonlinear vehicle with the stern plane's angle limit, rate limit and lag of the actuator table
# above, at 200 Hz.

# %%
#| name: fig-vehicle-10m
#| caption: A 10 m depth change at 1 m/s on the nonlinear REMUS 100 model with the paper's
#|   controller, the study's H∞ autopilot and the PID baseline: depth, pitch, fin angle and fin
#|   rate, with the stern plane's angle and rate limits.
runs_1 = {
    kind: run_autopilot(kind, speed=1.0, step=10.0, duration=120.0)[0]
    for kind in ("paper", "study", "pid")
}
fig = vehicle_runs_figure(runs_1, "10 m depth change at U = 1 m/s")

# %% tags=nbval-ignore-output
styled(runs_table(runs_1))

# %% tags=hide-input
paper_K = paper_controller()
loop_1 = depth_error_loop_check(paper_K, speed=1.0)
loop_25 = depth_error_loop_check(paper_K, speed=2.5)
fin_per_m = shown(loop_1["peak_fin_per_m_rad"], "fast")
paper_run = runs_1["paper"]
# still more than half the step away from the reference when the run ends
step_size = abs(paper_run.reference[-1] - paper_run.depth[0])
stays_far = abs(paper_run.depth[-1] - paper_run.reference[-1]) > 0.5 * step_size
ending = (
    "the depth stays far from the reference"
    if stays_far
    else "the depth creeps towards the reference"
)
Markdown(
    f"The paper's controller asks for {fin_per_m} rad of fin per metre of depth "
    "error in the first instants of a step (the peak of its fin command per metre, "
    "a time-domain figure; the frequency-domain peak of $KS$ is in the "
    "{doc}`mixed-sensitivity chapter <mixed_sensitivity>`). So the fin hits its "
    "limits in the first seconds (the time at the fin limit in the table above), "
    "and then the controller, whose gain at low frequency is small, commands "
    f"almost no fin: {ending}. Its small-signal loop on the vehicle is "
    f"{'stable' if loop_1['stable'] else 'unstable'} at 1 m/s and "
    f"{'stable' if loop_25['stable'] else 'unstable'} at 2.5 m/s (largest "
    f"closed-loop real part {shown(loop_25['spectral_abscissa'], 'fast')} 1/s)."
)

# %% [markdown]
# The paper's controller fails on the vehicle for the reasons the earlier chapters found on the
# paper's plant, made worse by the vehicle: the fin it needs is thousands of times larger than the
# stern plane, it cancels the integrator (so no integral action is left to finish the manoeuvre),
# and it was designed for a fin several times more effective and a hull that is stable in pitch.
#
# (sec-sampling)=
# ### Sample rate and discretisation
#
# Each controller is run as a discrete-time system at the autopilot's call interval. The sample time
# a controller needs follows from its fastest pole; at 200 Hz:

# %%
styled(sample_time_display(sample_time_table(dt=0.005)))

# %% [markdown]
# The study's controllers are slow (their fastest poles are a few to tens of rad/s) and either
# method is accurate at 200 Hz; they are run with Tustin's method. The paper's controller has a pole
# near $-900$ rad/s: at 200 Hz ($|p|\,\Delta t > 4$) the zero-order-hold discretisation is wrong by
# tens of per cent even at low frequency, because that fast mode carries a large residue. Tustin's
# method keeps the low-frequency response but maps the pole to a negative real $z$, a mode that
# flips sign every sample. The paper's controller would need a sample time of a fraction of a
# millisecond to be run as designed.
#
# (sec-windup)=
# ### Windup
#
# A 10 m change at 1 m/s keeps the fin or the pitch reference at its limit for seconds. The study
# autopilot with and without its anti-windup ({numref}`fig-windup`):

# %%
#| name: fig-windup
#| caption: The study autopilot with and without anti-windup, 10 m at 1 m/s on the nonlinear
#|   vehicle.
veh = Remus100(1.0)
windup_runs = {
    label: simulate_depth_change(
        make_autopilot("study", speed=1.0, anti_windup=aw),
        vehicle=veh,
        step=10.0,
        duration=150.0,
    )
    for label, aw in (("with anti-windup", True), ("without anti-windup", False))
}
fig = vehicle_runs_figure(windup_runs, "Study autopilot, 10 m at 1 m/s")

# %% tags=nbval-ignore-output
styled(runs_table(windup_runs))

# %% [markdown]
# Without anti-windup the integral modes of both loops keep charging while the pitch reference is
# limited, and the vehicle overshoots the new depth by metres before they discharge. With it the fin
# leaves its limit as soon as the error is small. The observer form of anti-windup (the controller
# sees the saturated output) was tried and is worse here: in a 10 m dive the proportional part is
# far beyond the limit, which drives the slow states to the wrong sign.
#
# (sec-study-vs-pid)=
# ### The study design against the PID baseline, across speeds
#
# Both autopilots, and the paper's controller, for 1 m and 10 m changes at 1 and 2.5 m/s, 300 s each.
# Each settling time is read against the hard-over bound of the same vehicle, speed and step.

# %% tags=nbval-ignore-output
compared = compare_autopilots(
    kinds=("paper", "study", "pid"), speeds=(1.0, 2.5), steps=(1.0, 10.0)
)
styled(run_table(compared))

# %% tags=nbval-ignore-output
between = compare_autopilots(
    kinds=("study", "pid"), speeds=(1.5, 2.0, 3.0), steps=(1.0, 10.0)
)
outside = compare_autopilots(
    kinds=("study", "pid"), speeds=(3.5, 4.0), steps=(10.0,)
)
styled(run_table(pd.concat([between, outside])))

# %% [markdown]
# These runs are sensitive to the last bits of the arithmetic: the loop saturates, its servo is
# rate limited and its anti-windup switches, so a difference in the 16th digit of a controller
# matrix (linear algebra libraries round a little differently on different processors) changes
# a switching instant, and where a response grazes the 2 % band its settling time moves by
# seconds. The design keeps its responses away from that edge (overshoots well below the 2 %
# band, see `data/autopilot.json`), but the printed digits of these tables may differ in the
# last place from one machine to another. The book's checks therefore do not compare these
# digits, nor those of the two run tables above; they assert the requirements on the same runs.
# The model, the evidence, the sampling and the linear robustness tables do not switch, and their
# digits are compared on every machine.
#
# The specification the study autopilot must meet (`data/autopilot.json`), set before any run,
# with the reason for each limit:

# %%
styled(specification_table(), wrap=("Requirement", "Why"))

# %% [markdown]
# It is checked on these runs, on the disturbance runs below and on runs at the nominal vehicle
# and the 8 vertices of the Section 6 box (the table of
# {ref}`sec-disturbance-noise-robust`), for the study autopilot and for the PID. A verdict is decided with a stated band (the verdict band of `data/autopilot.json`): ✔
# when the value clears its limit by more than the band, ✘ when it exceeds it by more,
# "undecided" in between, so no verdict depends on round-off. The verdicts (the same on every
# machine):

# %%
disturbed = disturbance_table(moments=(0.5, 1.0))
box = robust_nonlinear_table(speeds=(1.0, 2.5, 4.0), kinds=("study", "pid"))
verdicts = requirement_verdicts(
    pd.concat([compared, between]), disturbed=disturbed, box=box
)
styled(requirements_table(verdicts))

# %% [markdown]
# and the measured values behind them (not compared: their last digits are the kernel's):

# %% tags=nbval-ignore-output
styled(requirements_measured(verdicts))

# %% tags=hide-input
speed_lo, speed_hi = specified_speed_range()
Markdown(
    requirements_summary(verdicts)
    + " "
    + requirements_summary(verdicts, kind="PID", column="baseline verdict")
    + " The speed range in which the study design meets its specification on the "
    f"nonlinear model is {speed_lo:g} to "
    f"{speed_hi:g} m/s (`data/autopilot.json`, from the runs above); outside it, at "
    + " and ".join(f"{u:g}" for u in outside["speed U (m/s)"].unique())
    + " m/s, the study design is not called verified, although its linear checks pass."
)

# %%
#| name: fig-vehicle-25
#| caption: A 10 m depth change at 2.5 m/s on the nonlinear vehicle, study autopilot against the
#|   PID baseline.
runs_25 = {
    kind: run_autopilot(kind, speed=2.5, step=10.0, duration=60.0)[0]
    for kind in ("study", "pid")
}
fig = vehicle_runs_figure(runs_25, "10 m depth change at U = 2.5 m/s")

# %% [markdown]
# On the 1 m steps the study design settles much earlier than the PID, because the PID's depth
# integrator overshoots a small step (its ✘ on overshoot above).
#
# The hard-over bound here is far below the "about 80 s" one might expect from Table 1: on the REMUS
# the Munk moment adds to the fin's, so a 15° fin holds about 34° of pitch at 1 m/s instead of
# Table 1's 9° ({ref}`the fin-moment erratum, revisited <sec-mdelta-revisited>`). Neither autopilot comes near the bound: both limit the
# pitch to stay within 30°, which a hard-over fin does not.
#
# (sec-disturbance-noise-robust)=
# ### Disturbance, noise and robustness
#
# A constant pitch moment (a trim or buoyancy error) present from the start of a 10 m change:

# %% tags=nbval-ignore-output
styled(disturbance_display(disturbed))

# %% [markdown]
# Holding depth with white depth-sensor noise of 1 cm standard deviation at 200 Hz, 120 s:

# %% tags=nbval-ignore-output
noise = noise_table(sd=0.01)
styled(noise_display(noise))

# %% tags=hide-input
fin_rms = noise.set_index(["autopilot", "speed U (m/s)"])["fin RMS (deg)"]
ratio_1 = shown(fin_rms["study", 1.0] / fin_rms["pid", 1.0], "fast")
ratio_25 = shown(fin_rms["study", 2.5] / fin_rms["pid", 2.5], "fast")
Markdown(
    f"The fin RMS of the study autopilot is {ratio_1} times the PID's at 1 m/s and "
    f"{ratio_25} times at 2.5 m/s; the paper's controller swings its command from "
    "limit to limit and lets the depth wander."
)

# %% [markdown]
# Robust stability of the study autopilot over the uncertainty box of the {doc}`robustness` chapter
# ($M_{\delta_s}$ ±20 %, $M_{\dot q}$ ±25 %, $M_\theta$ ±25 %), on the REMUS linearisation at the
# nominal point and the 8 vertices, from 1 to 4 m/s (the autopilot designed for each
# speed):

# %%
styled(robust_display(robust_stability_table()))

# %% [markdown]
# The same coefficients, on the nonlinear vehicle: a 10 m change at the nominal point and at
# the 8 vertices, the worst of the 9 runs for each autopilot (the rows "over the box" of the
# requirements table):

# %% tags=nbval-ignore-output
styled(robust_nonlinear_display(box))

# %% [markdown]
# Where the H∞ design loses, honestly:
#
# * The PID rejects a constant moment exactly; the study design leaves a few millimetres (its
#   integral action is a near-integrator, a pole at a small negative frequency, as the synthesis
#   needs), well inside the 1 cm requirement.
# * With depth noise at 2.5 m/s the study autopilot moves the fin far more than the PID (the ratio
#   above): its loops are faster there.
# * Its phase margin falls with speed as the Munk instability grows; above 3 m/s it leaves its
#   margins, and at 4 m/s it overshoots and pitches beyond 30° on a 10 m change, while the PID,
#   slower, still meets those two limits. A design for 3–4 m/s would need more pitch-rate damping
#   or a lower depth bandwidth at speed.
# * The outer loop's γ is above 1: its weights are not all met, and each design is verified against
#   the γ it reached, not against 1.
# * Every run of this chapter flies Prestero's coefficients. How the autopilots do when those
#   coefficients are wrong, over a box as wide as published REMUS 100 models disagree, is the
#   subject of the chapter {doc}`robust_vehicle`.
