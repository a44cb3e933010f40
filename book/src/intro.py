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
#
# * The H∞ design is on the fin-to-depth plant $G(s) = 4.16\,U/(s(s^2+0.82s+0.69))$ at
#   $U = 1$ m/s with the weights of eq. 18. Its integrator sits on the $j\omega$-axis, which the
#   Riccati solvers reject; the study shifts it to $-\varepsilon$ for synthesis and verifies every
#   controller on the exact plant.

# %% tags=hide-input
from IPython.display import Markdown


Markdown(headline_findings(paper_parameters()))

# %% [markdown]
# * With $W_2 = 0.001$ the paper's controller commands fin angles far beyond any stern plane, and
#   with a realistic fin limit it no longer tracks; the study adds a fin-aware design.
# * On a nonlinear model of the REMUS 100 (the vehicle Table 1 appears to come from: heave dynamics,
#   fin lift $\propto U^2$, a stern plane with angle and rate limits and servo lag, 200 Hz control), the
#   paper's controller does not complete a depth change at all. The hull is unstable in pitch; the
#   study's own H∞ autopilot, a cascade on a pitch-rate damper, is held to an overshoot, settling,
#   pitch and disturbance specification over its speed range, beside a PID baseline; the chapter
#   {doc}`beyond` gives the verdicts, requirement by requirement, for both.
# * Those runs fly Prestero's coefficients. Over a box as wide as published REMUS 100 models
#   disagree (fin effectiveness 0.5–1.2×, the Munk moment in or out, damping and added mass ±30 %,
#   servo lag, speed), the chapter {doc}`robust_vehicle` flies more than a thousand vehicles per case
#   and says, requirement by requirement and case by case, whether each autopilot meets the
#   specification and what binds; some of the box's vehicles reverse the stern plane's effect at low
#   speed, which no autopilot with integral action can serve together with the nominal vehicle.
#
# See the {doc}`reproduction report <reproduction>` for the number-by-number comparison and the
# errata, the {doc}`notation` page for the symbols (the paper's $C$ is the book's $K$; depth is
# positive down), and {doc}`reproduce` for how to rebuild and check the book and re-run it, one
# chapter or all of them, with other weights, speed or fin travel.
