# %% [markdown]
# # Reproduction report
#
# Every number of the paper's Section 6 against what this study computes when this page is built. The paper's
# values come from `data/paper_values.json`; nothing in the table is typed in. *Status*: **reproduced** — within
# 0.5 %; **explained** — differs, and the difference is understood and shown; **not reproduced** — the claim
# does not hold for the paper's own design.

# %%
import textwrap
import pandas as pd

from IPython.display import Markdown

from auvlib import errata
from auvlib.reproduce import reproduction_table
from auvlib.study import PAPER, StudyParameters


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

# %%
table = reproduction_table(study)
pd.set_option("display.max_colwidth", None)
table[["quantity", "paper", "reproduced", "rel_difference", "status"]].style.set_uuid(
    "repro"
).format(
    {"paper": "{:.5g}", "reproduced": "{:.4g}", "rel_difference": "{:.2%}"}, na_rep="—"
)

# %% [markdown]
# ## Why each row is what it is

# %%
for _, row in table.iterrows():
    print(f"[{row['status']}] {row['quantity']} ({row['where']}):")
    print(
        textwrap.fill(
            row["explanation"],
            width=88,
            initial_indent="    ",
            subsequent_indent="    ",
        ),
        "\n",
    )

# %% [markdown]
# ## Errata
# Each with its evidence, computed from `data/`:

# %%
e = errata.erratum_fin_moment()
print(
    f"1. Table 1 M_δs = {e['Mdelta_printed']:.4g} gives B1 = {e['B_from_table1']:.4g}; eq. 7 prints "
    f"{e['B_eq7']:.4g}, which needs M_δs = {e['Mdelta_implied_by_eq7']:.4g} (×{e['ratio']:.4g})."
)
e = errata.erratum_speed()
print(
    f"2. Eq. 7 A23 = {e['A23_eq7']:.4g} means U = {e['U_implied_by_eq7']:.4g} m/s; eq. 11 and the design "
    f"use U = {e['U_eq11']:.4g} m/s."
)
e = errata.erratum_duplicate_labels()
print(
    f"3. Table 1 labels two rows {e['duplicated_labels'][0]!r}: "
    + "; ".join(f"{r[0]} = {r[1]} {r[2]}" for r in e["rows"])
)
e = errata.erratum_eq7_vs_table1()
print(
    f"4. Eq. 7 first row rounds Table 1: A11 {e['A11_table1']:.4g} -> {e['A11_eq7']:.4g}, "
    f"A13 {e['A13_table1']:.4g} -> {e['A13_eq7']:.4g}."
)

# %% [markdown]
# 5. The velocity vector is printed as $[u\,v\,w\,\dot p\,\dot q\,\dot r]$; it is $[u\,v\,w\,p\,q\,r]$.
# 6. Eq. 13 defines $\|z\|_2$ with $e^T e$ inside the integral.
# 7. Section 4 calls the output-feedback problem solved here the "full information" problem.
# 8. "Transverse sensitivity" is the complementary sensitivity $T$.
# 9. The reported γ is called "optimal"; it lies above the optimum γ_opt (row 1), at the level where
#    a γ-iteration stopped.
