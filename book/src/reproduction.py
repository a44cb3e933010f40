# %% [markdown]
# # Reproduction report
#
# Every claim of the paper's Section 6 {cite}`nag_hinf_depth`, numbered or in words, against what this
# study computes when this page is built. The paper's numbers come from `data/paper_values.json`; its
# qualitative claims, quoted, and the measurable reading applied to each, from `data/claims.json`.
# Nothing in the table is typed in: each status is decided from the measured value, the paper's value
# and a tolerance kept in `data/` with its reason ({ref}`sec-report-rules`), and each sentence that states
# a conclusion is chosen by that verdict. The last column links to the section that computes the row.
# Symbols are those of the {doc}`notation` page.

# %% tags=hide-input
from IPython.display import Markdown

from auvlib.book import (
    report_explanations,
    report_table,
    status_legend,
    styled,
    styled_report,
    tolerance_table,
)
from auvlib.study import PAPER, StudyParameters, errata_table

Markdown(status_legend())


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
Markdown(study.variant_note())

# %% [markdown]
# (sec-report-table)=
# ## The claims of Section 6

# %%
table = report_table(study)
styled_report(table.drop(columns=["Reading"]))

# %% [markdown]
# Each qualitative claim is read as a measurable statement:

# %%
readings = table[table["Reading"] != "the number as printed"]
styled(readings[["Claim", "Reading"]])

# %% [markdown]
# (sec-report-why)=
# ## Why each row is what it is

# %%
Markdown(report_explanations(study))

# %% [markdown]
# (sec-report-rules)=
# ## The rules behind the statuses
#
# Each row's tolerance, and the round-off margins within which a measured value is too close to a
# threshold to decide (`data/paper_values.json`, `data/claims.json`):

# %%
styled(tolerance_table())

# %% [markdown]
# (sec-errata)=
# ## Errata
#
# The slips found in the paper, each with its evidence; the numbers are computed from `data/`. The
# {doc}`modelling` chapter discusses the first four.

# %%
styled(errata_table(), wrap=("Printed", "Should read", "Evidence"))
