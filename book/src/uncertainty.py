# %% [markdown]
# # Model uncertainty
#
# Section 3 of the paper {cite}`nag_hinf_depth` motivates robust control by the
# imperfect knowledge of the hydrodynamic coefficients; Section 6 fixes the uncertainty:
# the fin-lift moment $M_{\delta_s}$ within ±20 % of its nominal value, the added
# inertia $M_{\dot q}$ and the hydrostatic moment $M_\theta$ within ±25 %. The nominal
# values are those of Table 1 in the {doc}`modelling chapter <modelling>`.
#
# (sec-uncertain-parameters)=
# ## The uncertain parameters
# Each parameter is a multiplicative factor on its nominal value, uniform within its
# range (`data/model.json`). The perturbed plant keeps the paper's printed coefficients
# (eq. 7/9) at the nominal point and scales them by the ratio of the Table 1
# expressions, so that the nominal sample *is* the design plant.

# %% tags=hide-input
from IPython.display import Markdown

from auvlib.base import model_data, shown
from auvlib.book import (
    SYMBOLS,
    factor_table,
    lft_diagram,
    styled,
    uncertain_open_loop_steps,
    uncertainty_table,
)
from auvlib.uncertain import PARAMETER_NAMES, sample_factors, vertex_factors

styled(uncertainty_table())

# %% [markdown]
# ## How the parameters enter the plant
# With $m = I_{yy} - M_{\dot q}$ the pitch dynamics of eq. 8 are
#
# $$
# \frac{\theta}{\delta_s} = \frac{M_{\delta_s}/m}{s^2 - (M_q/m)\,s - M_\theta/m},
# $$
#
# $M_{\delta_s}$ and $M_\theta$ enter linearly, $M_{\dot q}$ through $1/m$, so every
# coefficient changes when the added mass does. The linear fractional model of the
# paper's Fig. 1 ({numref}`fig-lft-uncertainty`) pulls these real scalars out into
# $\Delta = \mathrm{diag}(\delta_1, \delta_2, \delta_3, \dots)$ with $|\delta_i| \le 1$
# the paper's box.

# %%
#| name: fig-lft-uncertainty
#| caption: The linear fractional model of an uncertain system (the paper's Fig. 1):
#|   the generalised plant P, the controller K and the structured uncertainty Δ.
fig = lft_diagram()

# %% [markdown]
# The {ref}`robustness chapter <sec-robust-stability>` closes this loop with each
# controller and asks how far the box can grow before it goes unstable.
#
# ## Samples and vertices
# Twenty random samples with a fixed seed (as many as the paper shows) and the eight
# vertices of the box, as the parameter values they give:

# %%
samples = sample_factors(
    model_data()["random_samples"], seed=model_data()["seed"]
)
vertices = vertex_factors()
styled(factor_table(vertices))

# %% tags=hide-input
names = [SYMBOLS[n] for n in PARAMETER_NAMES]
first = ", ".join(
    f"{n} by {shown(x)}" for n, x in zip(names, samples[0], strict=True)
)
Markdown(
    f"The {len(samples)} samples are drawn with seed {model_data()['seed']}; "
    f"the first scales {first}."
)

# %% [markdown]
# ## Fig. 3: step responses of the uncertain depth system
# Open loop the depth plant integrates, so a fin step gives a depth ramp whose slope
# varies with the parameters ({numref}`fig-uncertain-open-loop`): the spread the
# controller must cope with. The closed-loop counterparts are Figs 5–7 of the
# {doc}`results chapter <results>` ({ref}`sec-fig5`).

# %%
#| name: fig-uncertain-open-loop
#| caption: Open-loop depth response of the uncertain plant to a 1° stern-plane step,
#|   for the twenty samples and the eight vertices of the box (the paper's Fig. 3).
fig = uncertain_open_loop_steps(samples, vertices)
