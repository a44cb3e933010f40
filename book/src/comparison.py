# %% [markdown]
# # This design against the paper's
#
# A re-run of the study (`make rerun`) replaces the paper's parameters by the reader's in every chapter that
# depends on the design. This page puts the two designs side by side: the H∞ design of the mixed-sensitivity
# chapter with the paper's parameters (eq. 18, $U = 1$ m/s) and with the parameters of this re-run. In the
# main book both columns are the paper's design. The design itself is in {doc}`mixed_sensitivity`, the
# paper's figures in {doc}`results`, the claim-by-claim verdicts in {doc}`reproduction`.

# %% tags=hide-input
from IPython.display import Markdown

from auvlib.base import model_data
from auvlib.book import closed_loop_step_figure, sensitivity_magnitudes, styled
from auvlib.study import (
    PAPER,
    StudyParameters,
    comparison_table,
    design_figures_of_merit,
    hinf_design_for,
    paper_parameters,
)
from auvlib.uncertain import sample_factors, vertex_factors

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
paper = paper_parameters()
Markdown(study.variant_note())

# %% [markdown]
# ## The numbers
#
# Step metrics are for a 1 m depth step on the exact plant over 30 s (settling "∞": not within 2 % by then);
# the worst cases are over the uncertainty box of Section 6; $k_m$ is the largest scaling of that box for
# which robust stability is guaranteed ({doc}`robustness chapter <robustness>`).

# %%
table = comparison_table({"paper's design": paper, "this design": study})
styled(table.rename(columns={"quantity": "Quantity", "unit": "Unit"}))

# %% [markdown]
# ## Fig. 4, both designs
#
# The nominal unit depth step of both designs, {numref}`fig-comparison-step`.

# %%
#| name: fig-comparison-step
#| caption: Unit depth step of the nominal loop with the paper's H∞ design and with the
#|   design of this re-run (the paper's Fig. 4): depth and fin angle.
fig = closed_loop_step_figure(
    {
        "paper's design": design_figures_of_merit(paper)["step"],
        "this design": design_figures_of_merit(study)["step"],
    },
    "Fig. 4 — unit depth step, both designs",
)

# %% [markdown]
# ## Fig. 6, both designs
#
# $|S(j\omega)|$ of this design for the uncertain samples and vertices of the box, with the nominal $|S|$ of
# the paper's design for comparison ({numref}`fig-comparison-sensitivity`).

# %%
#| name: fig-comparison-sensitivity
#| caption: Magnitude of the sensitivity $|S(j\omega)|$ of this design for the random
#|   samples and the vertices of the uncertainty box, with the nominal $|S|$ of the
#|   paper's design (the paper's Fig. 6).
samples = sample_factors(
    model_data()["random_samples"], seed=model_data()["seed"]
)
fig = sensitivity_magnitudes(
    hinf_design_for(study).K,
    samples,
    vertex_factors(),
    speed=study.speed,
    compare={"paper's design": hinf_design_for(paper).K},
    title="Fig. 6 — |S(jω)| of this design (samples, vertices) and of the paper's",
)
