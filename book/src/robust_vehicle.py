# %% [markdown]
# # Robust performance on the vehicle
#
# The paper's subject is robustness to uncertain hydrodynamic coefficients, and the
# {doc}`robustness` chapter checks it on the paper's linear plant. The chapter {doc}`beyond` flies
# the REMUS 100 with Prestero's coefficients {cite}`prestero_2001` exactly. An AUV engineer knows
# those coefficients only roughly: published REMUS 100 models disagree by more than the paper's
# Section 6 box. This chapter takes the paper's theme to the vehicle: a box of how wrong the
# coefficients may be, a design that accounts for it, and a nonlinear Monte Carlo over it for the
# study autopilot and the PID baseline, against the specification of the chapter {doc}`beyond`.

# %% tags=hide-input
import math

import pandas as pd
from IPython.display import Markdown

from auvlib.book import (
    binding_text,
    box_histograms,
    box_parameter_table,
    box_weight_figure,
    comparison_text,
    design_table,
    montecarlo_table,
    reversal_table,
    steady_error_text,
    styled,
    trim_table,
    worst_table,
)
from auvlib.study import (
    box_summary,
    requirement_outcomes,
    run_box_montecarlo,
    specification_verdicts,
    weight_coverage,
)
from auvlib.vehicle import remus_box, steady_pitch

# %% tags=parameters
samples = 1000
seed = None

# %% [markdown]
# ## The coefficient box
#
# Nine parameters, each drawn uniformly between its bounds (`data/remus_box.json`, where every
# range has its reason):

# %%
styled(box_parameter_table())

# %% tags=hide-input
box = remus_box()
prestero = box.nominal()
no_munk = dict(prestero, munk=0.0)
held = {
    k: math.degrees(abs(steady_pitch(box.vehicle(s, 1.0), 15.0)))
    for k, s in (("with", prestero), ("without", no_munk))
}
Markdown(
    "The Munk moment alone changes what the fin can do: at 1 m/s a held 15° fin "
    f"holds {held['with']:.0f}° of pitch with it and {held['without']:.0f}° "
    "without it (the nonlinear steady state with the fin held)."
)

# %% [markdown]
# (sec-control-reversal)=
# ## Control reversal
#
# With the fin held at a small $\delta_s$, heave velocity and pitch settle where force and moment
# balance ($q = 0$): $Z_{uw} U w = -Z_{uu\delta_s} U^2 \delta_s$ and
# $M_{uw} U w - z_G W \theta + M_{uu\delta_s} U^2 \delta_s = 0$, and the depth rate is
# $\dot z = w - U\theta$. For Prestero's vehicle a positive stern plane pitches the nose down and
# the vehicle dives. Where the hydrostatic moment $z_G W$ is large, the Munk moment absent and the
# speed low, the fin's own lift wins and $\dot z/\delta_s$ changes sign: the stern plane's
# *control reversal*, the classic low-speed limit of submarines. No depth controller with integral
# action stabilises both such a vehicle and the nominal one: the constant term of the closed-loop
# characteristic polynomial is the product of the controller's and the plant's DC numerators, and
# it changes sign with the plant's, so one of the two loops has a real pole in the right half-plane.
# The reversal is a small-signal property (near the target, where the fin moves little); a fin
# held hard over is a large-signal run in which the cross-flow terms act, so such a vehicle may
# still reach a new depth, slowly. Those samples cannot meet the specification with an autopilot
# that also serves the nominal vehicle; they are counted apart, not hidden:

# %%
styled(reversal_table(samples=samples))

# %% [markdown]
# (sec-hold-trim)=
# ## Holding depth under the moment
#
# The disturbance case adds a constant pitch moment $M_d$ = 1 N m. A controller with integral
# action can remove its depth error only if a steady state exists with the vehicle at constant
# depth: $q = 0$ and $\dot z = w\cos\theta - U\sin\theta = 0$, so $w = U\tan\theta$; the heave
# balance $Z_{uw} U w + Z_{ww} w|w| + Z_{uu\delta_s} U^2 \delta_s = 0$ fixes the fin, and the pitch
# balance $M_{uw} U w + M_{ww} w|w| - z_G W \sin\theta + M_{uu\delta_s} U^2 \delta_s + M_d = 0$ the
# pitch. Without the Munk moment the hull cannot trim its pitch against the moment, and the fin
# alone must hold it: at low speed that needs more than the ±15° the fin has. Such a sample's
# error grows whatever the controller does; it is a property of the vehicle, the disturbance's
# counterpart of the hard-over bound. Those samples are counted apart for the steady error (and
# only for it), as the reversed ones are for everything:

# %%
styled(trim_table(samples=samples))

# %% [markdown]
# (sec-box-design)=
# ## A design for the box
#
# The study autopilot is the cascade of the chapter {doc}`beyond`: a pitch-rate damper
# $\delta_s \mathrel{+}= k_q q$, an inner H∞ pitch loop and an outer H∞ depth loop, each a
# mixed-sensitivity design on the nominal vehicle at the scheduled speed. The box enters in two
# ways.
#
# **Can the weights cover the box?** A mixed-sensitivity design with
# $\|[W_1 S;\ W_3 T]\|_\infty = \gamma' < 1$ keeps the loop stable for every plant
# $G_0 (1 + W_3\Delta_1)(1 + W_1\Delta_2)^{-1}$ with $\|[\Delta_1\ \Delta_2]\|_\infty \le 1/\gamma'$
# (the perturbed loop's return difference is $1 + T W_3 \Delta_1 + S W_1 \Delta_2$, small gain).
# A box plant with $r = G/G_0$ lies in that set at $\omega$ when
# $|r - 1| \le \sqrt{|W_3|^2 + |r|^2 |W_1|^2}/\gamma'$. The ratio of the two sides, largest over
# the box's controllable corners and 200 random samples, is the coverage ratio of
# {numref}`fig-box-weights`: the weights cover the box where it is at most 1.

# %% tags=hide-input
coverage = weight_coverage(1.0)

# %%
#| name: fig-box-weights
#| caption: The REMUS box's spread against the weights of the robust design at 1 m/s, for the pitch loop
#|   (left) and the depth loop (right). Top, the largest relative deviation of the box's plants from
#|   the nominal with the design's |W3|/γ′ and |W1|/γ′; bottom, the coverage ratio, ≤ 1 where the
#|   small-gain bound of the design covers the box.
fig = box_weight_figure(coverage, "REMUS box against the robust design, 1 m/s")

# %% tags=hide-input
peak = {k: float(coverage[k]["coverage"].max()) for k in ("inner", "outer")}
Markdown(
    f"The ratio reaches {peak['inner']:.1f} in the pitch loop and "
    f"{peak['outer']:.1f} in the depth loop, between about 0.01 and 1 rad/s: there "
    "the box's fin effectiveness and Munk moment change the plant's gain by factors "
    "no complex disc around the nominal contains while $|T| \\approx 1$. No choice "
    "of $W_3$ can fix that without giving up integral action ($|T(0)| = 1$). The "
    "small-gain certificate is therefore "
    "too conservative for this box, and the design checks the box's corners directly."
)

# %% [markdown]
# **A multi-model choice over the corners.** The free parameter of the cascade that the
# H∞ loops cannot choose for themselves is the rate damper's gain $k_q$: it decides how unstable
# the plant the pitch loop sees is. For each candidate $k_q = c/U$ both H∞ loops are designed on
# the nominal vehicle and the linear cascade is closed around every controllable corner of the
# box; only the candidates that keep every corner stable (every pole left of −0.005 1/s) go on.
# Each of them is then flown, with each of three limits of the pitch reference's rate (none,
# 15°/s, 10°/s), on a design set of the nonlinear vehicle with the fin's angle and rate limits:
# Prestero's vehicle, the 32 corners of the five parameters that change the loop most (fin
# effectiveness, Munk moment, $z_G$, servo lag, speed; the others nominal) and 32 random samples
# of the whole box drawn with a seed of their own, for the 10 m and the 1 m change. Each run adds
# its excess over each limit of the specification (overshoot, $|\theta|$, windup, settling),
# relative and capped at 1; the pair with the smallest sum is taken, and pairs within 4 of it
# (four requirements of one run: the most round-off in one run can move the sum) count as equal,
# in which case the smaller worst input-sensitivity peak over the corners decides (a peak $M_s$
# guarantees a gain margin of at least $M_s/(M_s - 1)$ and a phase margin of at least
# $2\arcsin(1/(2M_s))$). The linear criterion alone had chosen gains at 2.5 m/s whose fin demand
# the 20°/s servo cannot follow: the pitch of Prestero's own vehicle then cycled on the 10 m change,
# beyond the 30° limit.
#
# Two further changes serve the steady error. The depth loop's $W_1$ has $A$ = 0.001 instead of
# 0.01, so that the depth controller's DC gain $K(0)$ exceeds $30°$ of pitch per centimetre of
# depth error: any trim pitch within the pitch limit is then held with less than the 1 cm. And the integrator
# zone, which holds the depth loop's integral action while the vehicle closes on its target,
# judged closing from the pitch alone ($-U\sin\theta$ towards the target); a vehicle trimmed
# nose down against the moment shows that rate while its heave velocity cancels it, and stood
# still outside the zone with its integral action held for ever. A hold that has lasted 5 s now
# goes on only while the measured depth closes too (faster than half the zone's closing speed
# over the last 5 s). The loops, the anti-windup and the reference filter are otherwise as before;
# the autopilot interface is unchanged.

# %%
styled(design_table())

# %% [markdown]
# (sec-box-montecarlo)=
# ## Monte Carlo over the box
#
# The random samples of the box (as many as the chapter's parameter `samples`) and all its corners,
# flown by the study autopilot (tuned on Prestero's vehicle), the design for the box above
# (“robust” in the tables) and the PID at each scheduled speed of `data/remus_box.json` (each
# autopilot scheduled at that speed, the vehicle's own speed off it by up to the box's speed range),
# for each depth change of the cases below, and for a 10 m change under a constant pitch moment
# (the same moment as in {ref}`the trim table <sec-hold-trim>`). The runs are batched: the vehicles of a batch run together in one compiled loop, and the
# test suite checks that each of its runs is the one-by-one simulation of that vehicle. The same runs
# are on the command line:
# `python -m auvlib simulate --samples 1000 --json` (with `--workers N` or `--scheduler ADDRESS`).
# Two cells per speed (the depth changes, then the disturbed change):

# %% tags=hide-input
parts = []


def run(speed, cases):
    return run_box_montecarlo(samples, seed, speeds=[speed], cases=cases)

# %%
parts.append(run(1.0, "steps"))

# %%
parts.append(run(1.0, "disturbance"))

# %%
parts.append(run(1.5, "steps"))

# %%
parts.append(run(1.5, "disturbance"))

# %%
parts.append(run(2.0, "steps"))

# %%
parts.append(run(2.0, "disturbance"))

# %%
parts.append(run(2.5, "steps"))

# %%
parts.append(run(2.5, "disturbance"))

# %% tags=hide-input
runs = pd.concat(parts, ignore_index=True)
outcomes = requirement_outcomes(runs)
summary = box_summary(outcomes)

# %% [markdown]
# Each run is judged against the specification of the chapter {doc}`beyond`: overshoot ≤ 5 %, no
# windup (the fin spends less than 1 s at its limit once the vehicle has first entered the 2 %
# band: wound-up integral action drives it back there), max $|\theta|$ ≤ 30°, steady error under the
# 1 N m moment < 1 cm (the mean over the last 60 s of a 600-s run with the 10 m change), settling
# within the cap of the case or 1.5 × that sample's hard-over bound where that is larger, and no
# later than the PID on the same sample. A run that has not settled by its end against a limit
# beyond its end is undecided. The caps: 110 s for 10 m at 1 m/s and 25 s at 2.5 m/s (log-linear in $U$ between),
# 40 s for 1 m at every speed. Each verdict has the 1 % band of the
# chapter {doc}`beyond`. The share of the controllable random samples that meet each requirement
# (measured: these digits come from nonlinear runs and may differ in the last place between
# machines):

# %% tags=nbval-ignore-output
styled(montecarlo_table(summary, part=1))

# %% tags=nbval-ignore-output
styled(montecarlo_table(summary, part=2))

# %% [markdown]
# The study autopilot against the specification over the box, case by case: ✔ where at least
# 99 % of the controllable samples (counting undecided runs as failures) and every controllable
# corner meet the requirement, ✘ where fewer do even counting undecided runs as met, or a corner
# is not shown to meet it (a corner inside the 1 % band counts as failing):

# %%
verdicts = specification_verdicts(outcomes, "study")
styled(verdicts)

# %% tags=hide-input
Markdown(binding_text(verdicts, summary))

# %% [markdown]
# The same for the design for the box (“robust” in the tables):

# %%
robust_verdicts = specification_verdicts(outcomes, "robust")
styled(robust_verdicts)

# %% tags=hide-input
Markdown(binding_text(robust_verdicts, summary, "robust"))

# %% [markdown]
# Where the steady error is missed although a trim exists (measured, nonlinear runs):

# %% tags=hide-input,nbval-ignore-output
Markdown(
    steady_error_text(outcomes, "robust")
    + " "
    + steady_error_text(outcomes, "study")
    + " "
    + comparison_text(summary)
)

# %% [markdown]
# At 1 m/s most of the misses need nearly the whole fin to trim: the moment leaves little of it for
# the 10 m change that precedes the hold. At the higher speeds the trim is small, and a miss is a
# run that never settles at all (the limit cycles counted under windup and overshoot). There the
# design set chose the 10°/s pitch-reference limit at 2.5 m/s: it removes most pitch and windup
# failures of the statically unstable corners, but a pitch reference that may turn only 10°/s
# cannot level the vehicle off in time after a 10 m dive at that speed, and it overshoots. The
# design set weighs the corners' failures against the interior's overshoots differently from the
# random samples of the Monte Carlo; neither choice meets the specification there.

# %% [markdown]
# The distributions behind the table, for the controllable random samples (reversed samples left
# out): settling time as a multiple of its limit, overshoot and peak pitch.

# %%
#| name: fig-box-settling
#| caption: Settling time over its limit (the case's cap or 1.5 × the sample's hard-over bound),
#|   study, robust and PID autopilots, per case; the dashed line is the limit (1). Runs that never
#|   settle are drawn at the right edge.
ratio = outcomes["settling_time"] / outcomes["settling limit (s)"]
outcomes["settling / limit"] = ratio
fig = box_histograms(outcomes, "settling / limit", "settling / limit", 1.0)

# %%
#| name: fig-box-overshoot
#| caption: Overshoot (% of the step) over the box, study, robust and PID autopilots, per case; the
#|   dashed line is the 5 % limit. Larger values are drawn at the right edge.
outcomes["overshoot (%)"] = 100.0 * outcomes["overshoot_frac"]
fig = box_histograms(outcomes, "overshoot (%)", "overshoot (%)", limit=5.0)

# %%
#| name: fig-box-pitch
#| caption: Peak |θ| over the box, study, robust and PID autopilots, per case; the dashed line is
#|   the 30° limit.
fig = box_histograms(outcomes, "max_pitch_deg", "max |θ| (°)", limit=30.0)

# %% [markdown]
# The worst controllable run of each autopilot, per metric, and the sample it came from:

# %% tags=nbval-ignore-output
styled(worst_table(outcomes))
