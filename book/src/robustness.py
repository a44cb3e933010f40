# %% [markdown]
# # Robustness under the parametric uncertainty
#
# The paper checks robustness with twenty random parameter sets (Figs 5–7). This chapter goes further for the
# three controllers of the study — the paper's H∞ design, the H2 (LQG) design and a mixed H2/H∞ design:
#
# * **exact vertices** of the uncertainty box and **Monte Carlo** over 2000 samples (batched: every sample's
#   closed loop, step response and sensitivity peak computed together, `auvlib.montecarlo`);
# * the **worst case by optimisation** over the box, not only by sampling;
# * a **guaranteed robust-stability margin** from the structured singular value: the uncertain loop is written
#   as an LFT $M$–$\Delta$ with $\Delta = \mathrm{diag}(\delta_1, \delta_2, \delta_3)$ real, $|\delta_i| \le 1$
#   the paper's box, and $k_m = 1/\max_\omega \mu_\Delta(M(j\omega))$ is the largest scaling of the box for
#   which stability is guaranteed;
# * a **destabilising perturbation** just beyond $k_m$, found on the closed-loop eigenvalues, which brackets
#   the margin from above.
#
# The structured singular value and the zero-exclusion test are those of Zhou, Doyle & Glover
# {cite}`zhou_doyle_glover_1996` and Skogestad & Postlethwaite {cite}`skogestad_postlethwaite_2005`.

# %%
import pandas as pd

from auvlib import figures, robust
from auvlib.digits import shown
from auvlib.params import model_data
from auvlib.study import (
    PAPER,
    StudyParameters,
    h2_design_for,
    hinf_design_for,
    mixed_design_for,
)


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
designs = {
    "H∞ (mixed sensitivity)": hinf_design_for(study).K,
    "H2 / LQG": h2_design_for(study).K,
    "mixed H2/H∞ (all | all, α = β = 1)": mixed_design_for(study).K,
}
seed = model_data()["seed"]
reports = {
    name: robust.robust_report(K, samples=2000, seed=seed, speed=study.speed)
    for name, K in designs.items()
}

# %%
rows = []
for name, r in reports.items():
    rows.append(
        {
            "controller": name,
            "stable fraction (2000 samples)": f"{r['stable_fraction']:.4g}",
            "vertices stable": r["vertices_stable"],
            "sampled worst ‖S‖∞": f"{r['worst_sensitivity_peak']:.4g}",
            "optimised worst ‖S‖∞": f"{r['optimised_worst_sensitivity_peak']:.4g}",
            "at ω (rad/s)": f"{r['optimised_worst_sensitivity_frequency']:.3g}",
            "μ margin k_m": f"{r['robust_stability_margin']:.4g}",
            "exact margin": f"{r['exact_stability_margin']:.4g}",
            "destabilising scale": f"{r['destabilising_scale']:.4g}",
        }
    )
pd.DataFrame(rows).set_index("controller").transpose()

# %% [markdown]
# Every controller is stable over the whole box and far beyond it: the guaranteed margin is the scaling of the
# box (±20 %, ±25 %, ±25 %) that can be tolerated. The µ bound, the exact margin (zero exclusion: each parameter
# enters the closed-loop characteristic polynomial affinely) and the destabilising sample agree, so the bound is
# tight. The optimised worst case is never below the sampled one:

# %%
for name, r in reports.items():
    ok = r["optimised_worst_sensitivity_peak"] >= r["worst_sensitivity_peak"] * (
        1 - 1e-9
    )
    bracket = r["robust_stability_margin"] <= r["destabilising_scale"] * (1 + 1e-6)
    print(
        f"{name}: optimised ≥ sampled: {ok};  μ margin ≤ destabilising scale: {bracket}"
    )
    print(
        "    worst-case factors:",
        ", ".join(f"{k} × {v:.3g}" for k, v in r["optimised_worst_parameters"].items()),
    )
    print(
        "    destabilising factors:",
        ", ".join(
            f"{k} × {shown(v, 'controller')}"
            for k, v in r["destabilising_parameters"].items()
        ),
    )

# %% [markdown]
# ## μ over frequency

# %%
mus = {name: robust.mu_analysis(K, speed=study.speed) for name, K in designs.items()}
fig = figures.mu_figure(mus)

# %% [markdown]
# The µ peaks lie near the crossover (tens of rad/s), where the fin-moment and inertia uncertainties change the
# loop gain and phase most. Destabilising any of the three loops needs a scaling of the paper's box well above
# one (the margins printed above), with parameter values far outside any plausible hydrodynamic uncertainty
# (the destabilising factors are printed above): the paper's uncertainty is no threat to stability. The H∞
# design has the largest margin and the smallest worst-case sensitivity. Performance is another matter: see
# the fin-limit and disturbance sections of the results chapter.
