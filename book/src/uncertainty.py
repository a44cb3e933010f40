# %% [markdown]
# # Model uncertainty
#
# Section 3 of the paper {cite}`nag_hinf_depth` motivates robust control by the imperfect knowledge of the hydrodynamic
# coefficients; Section 6 fixes the uncertainty: the fin-lift moment $M_{\delta s}$ within ±20 % of its
# nominal value, the added inertia $M_{\dot q}$ and the hydrostatic moment $M_\theta$ within ±25 %.
#
# ## The uncertain parameters
# Each parameter is a multiplicative factor on its nominal value, uniform within its range (`data/model.json`).
# The perturbed plant keeps the paper's printed coefficients (eq. 7/9) at the nominal point and scales them by
# the ratio of the Table 1 expressions, so that the nominal sample *is* the design plant.

# %%
import pandas as pd

from auvlib import diagrams, figures, uncertainty
from auvlib.params import model_data

box = uncertainty.uncertainty_box()
pd.DataFrame(
    [
        {
            "parameter": p.name,
            "nominal": p.nominal,
            "range (factor)": f"{lo:.3g} … {hi:.3g}",
            "range (value)": f"{p.value_range[0]:.4g} … {p.value_range[1]:.4g}",
        }
        for p, lo, hi in zip(
            uncertainty.uncertain_parameters(), box.lower, box.upper, strict=True
        )
    ]
)

# %% [markdown]
# ## How the parameters enter the plant
# With $m = I_{yy} - M_{\dot q}$ the pitch dynamics of eq. 8 are
# $\theta/\delta_s = (M_{\delta s}/m)/(s^2 - (M_q/m)\,s - M_\theta/m)$: $M_{\delta s}$ and $M_\theta$ enter
# linearly, $M_{\dot q}$ through $1/m$, so every coefficient changes when the added mass does. The linear
# fractional model of Fig. 1 pulls these real scalars out into $\Delta = \mathrm{diag}(\delta_1, \delta_2,
# \delta_3, \dots)$ with $|\delta_i| \le 1$ the paper's box:

# %%
fig = diagrams.lft_diagram()

# %% [markdown]
# ## Samples and vertices
# Twenty random samples with a fixed seed (as many as the paper shows) and the eight vertices of the box:

# %%
samples = uncertainty.sample_factors(
    model_data()["random_samples"], seed=model_data()["seed"]
)
vertices = uncertainty.vertex_factors()
pd.DataFrame(vertices, columns=box.names).round(3)

# %%
print(
    f"{len(samples)} samples, seed {model_data()['seed']}; first sample factors:",
    ", ".join(f"{x:.4f}" for x in samples[0]),
)

# %% [markdown]
# ## Fig. 3 — step responses of the uncertain depth system
# Open loop the depth plant integrates, so a fin step gives a depth ramp whose slope varies with the
# parameters — the spread the controller must cope with:

# %%
fig = figures.uncertain_open_loop_steps(samples, vertices)
