# %% [markdown]
# # Robust H∞ depth control of an AUV — a reproducible study
#
# This book is a reproducible study of the paper {cite}`nag_hinf_depth`
#
# > A. Nag, S. S. Patel, K. Kishore and S. A. Akbar,
# > *A Robust H-infinity Based Depth Control of an Autonomous Underwater Vehicle*.
#
# The paper derives a reduced-order model of the depth-plane (heave–pitch) dynamics of an
# autonomous underwater vehicle, designs an H∞ controller by the mixed-sensitivity approach
# under uncertainty in the hydrodynamic coefficients, and compares it with an LQG and a mixed
# H2/H∞ controller in simulation.
#
# Every figure and number in the chapters is computed when the book is built, from the model
# data in `data/` and the code in `auvlib/`; the paper's reported values live in
# `data/paper_values.json` and are only compared against.
#
# ## The numbers, in short
#
# The paper's Section 6 against this study, computed when this page is built. The whole comparison,
# with a row for every claim of Section 6 and the errata, is the {doc}`reproduction report <reproduction>`:

# %% tags=hide-input
from auvlib.book import headline_findings, headline_table, styled_report
from auvlib.study import paper_parameters

styled_report(headline_table(paper_parameters()))

# %% [markdown]
# ## What the study finds, in short

# %% tags=hide-input
from IPython.display import Markdown

from auvlib.base.model import depth_plant
from auvlib.book import tf_math
from auvlib.study import hinf_design_for, montecarlo_config
from auvlib.vehicle.coefficient_box import remus_box

study = paper_parameters()
W2 = tf_math(hinf_design_for(study).weights.W2)
Markdown(
    "* The H∞ design is on the fin-to-depth plant "
    f"$G(s) = {tf_math(depth_plant(study.speed))[1:-1]}$ at $U = {study.speed:g}$ m/s "
    "with the weights of eq. 18. Its integrator sits on the $j\\omega$-axis, which the "
    "Riccati solvers reject; the study shifts it to $-\\varepsilon$ for synthesis and "
    "verifies every controller on the exact plant.\n"
    + headline_findings(study)
    + f"\n* With $W_2 = {W2[1:-1]}$ the paper's controller commands fin angles far "
    "beyond any stern plane, and with a realistic fin limit it no longer tracks; the "
    "study adds a fin-aware design."
)

# %% [markdown]
# * On a nonlinear model of the REMUS 100 (the vehicle Table 1 appears to come from: heave dynamics,
#   fin lift $\propto U^2$, a stern plane with angle and rate limits and servo lag, 200 Hz control), the
#   paper's controller does not complete a depth change at all. The hull is unstable in pitch; the
#   study's own H∞ autopilot, a cascade on a pitch-rate damper, is held to an overshoot, settling,
#   pitch, disturbance and coefficient-box specification over its speed range, beside a PID
#   baseline; the chapter {doc}`beyond` gives the verdicts, requirement by requirement, for both.

# %% tags=hide-input
drawn, corners = montecarlo_config()["samples"], len(remus_box().vertices())
Markdown(
    "* Those runs fly Prestero's coefficients. Over a box as wide as published "
    "REMUS 100 models disagree (fin effectiveness, the Munk moment in or out, "
    "damping, added mass, servo lag, speed: {doc}`robust_vehicle` gives each range "
    f"and its source), that chapter flies {drawn + corners} vehicles per case "
    f"({drawn} random ones and the {corners} corners) and says, requirement by "
    "requirement and case by case, whether each autopilot meets the specification "
    "and what binds; some of the box's vehicles reverse the stern plane's effect at "
    "low speed, which no autopilot with integral action can serve together with the "
    "nominal vehicle."
)

# %% [markdown]
# See the {doc}`reproduction report <reproduction>` for the number-by-number comparison and the
# errata, the {doc}`notation` page for the symbols (the paper's $C$ is the book's $K$; depth is
# positive down), and {doc}`reproduce` for how to rebuild and check the book and re-run it, one
# chapter or all of them, with other weights, speed or fin travel.
