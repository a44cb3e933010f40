# %% [markdown]
# # Modelling the depth plane
#
# This chapter follows Section 2 of the paper {cite}`nag_hinf_depth`: from the
# six-degree-of-freedom equations of motion (in the notation of Fossen's handbook
# {cite}`fossen_2011`) to the reduced depth-plane model the controllers are designed on,
# with Table 1, eq. 7, 9 and 11 recomputed from `data/` and the paper's errata shown
# with their evidence. The {doc}`uncertainty chapter <uncertainty>` then makes three of
# the parameters uncertain.
#
# ## From six degrees of freedom to the depth plane
#
# With the earth-fixed pose $\eta = [x\,y\,z\,\phi\,\theta\,\psi]^T$ and the body-fixed
# velocities $\nu = [u\,v\,w\,p\,q\,r]^T$, the kinematics are
# $\dot\eta = J(\eta_2)\,\nu$ (eq. 1) and the rigid-body dynamics follow from
# Newton–Euler (eq. 2–4). Keeping only the pitch (depth-plane) motion at constant
# forward speed $U$ and neglecting all out-of-plane and nonlinear terms gives eq. 5:
#
# $$
# \begin{aligned}
# &\begin{bmatrix} I_{yy}-M_{\dot q} & 0 & 0\\ 0&1&0\\0&0&1\end{bmatrix}
# \begin{bmatrix}\dot q\\ \dot z\\ \dot\theta\end{bmatrix}
# + \begin{bmatrix} -M_q & 0 & -M_\theta\\ 0&0&U\\ -1&0&0\end{bmatrix}
# \begin{bmatrix} q\\ z\\ \theta\end{bmatrix} \\
# &\qquad = \begin{bmatrix} M_{\delta_s}\\0\\0\end{bmatrix}\delta_s ,
# \end{aligned}
# $$
#
# i.e. $\dot x = A x + B\,\delta_s$ with $x = [q, z, \theta]^T$ (eq. 6). Depth $z$ is
# positive downwards: a positive stern-plane angle $\delta_s$ pitches the nose down and
# the vehicle dives.
#
# ## Table 1
#
# The hydrodynamic parameters as printed, with the study's notes on them (from
# `data/table1.csv`). The paper takes them from its reference [3]; the inertia
# $I_{yy} = 3.45$ kg m² is that of the REMUS 100 vehicle modelled by Prestero
# {cite}`prestero_2001`. The last two columns are the study's: the value it uses and
# why it differs from the print (see {ref}`sec-model-errata`).

# %% tags=hide-input
import numpy as np
from IPython.display import Markdown

from auvlib.base import (
    depth_plane_ss,
    depth_plant,
    eq7_printed_ss,
    pitch_tf,
    shown,
    table1_params,
)
from auvlib.book import (
    bode_magnitude,
    open_loop_responses,
    prose,
    state_space_comparison,
    styled,
    table1,
    tf_math,
)
from auvlib.study import erratum_duplicate_labels, erratum_fin_moment, erratum_speed

styled(table1())

# %% [markdown]
# (sec-state-space)=
# ## The state-space model (eq. 6–7)
#
# Evaluating eq. 6 with Table 1 (with the fin-moment correction discussed below) at
# $U = 1$ m/s gives the non-zero entries of $A$ and $B$ next to those printed in eq. 7:

# %%
ss_table1 = depth_plane_ss(table1_params(), speed=1.0)
ss_eq7 = eq7_printed_ss()
styled(state_space_comparison(ss_table1, ss_eq7))

# %% [markdown]
# The first row agrees to the two decimals printed. The second row differs: eq. 7 has
# $A_{23} = -1.54$, which is $-U$ at $U = 1.54$ m/s, while eq. 11 and the rest of the
# paper use $U = 1$ m/s (see the errata below).
#
# ## Transfer functions (eq. 8–11)
#
# The pitch transfer function (eq. 9) and the depth kinematics (eq. 11) multiply to the
# fin-to-depth plant that the paper designs its controllers on, here with Table 1's
# coefficients:

# %%
G_pitch = pitch_tf()
G = depth_plant()
poles = np.roots(G_pitch.den[0][0])
wn = float(np.abs(poles[0]))
zeta = float(-poles[0].real / wn)
pitch_per_fin = float(G_pitch.dcgain())
pitch_math = tf_math(G_pitch)[1:-1].replace("\\dfrac", "\\frac")
Markdown(
    "$$\nG(s) = \\frac{z(s)}{\\delta_s(s)} = -\\frac{U}{s}\\cdot "
    f"{pitch_math}.\n$$\n\n"
    f"The pitch poles are ${shown(poles[0].real)} \\pm {shown(abs(poles[0].imag))}j$: "
    f"natural frequency {shown(wn)} rad/s, damping ratio {shown(zeta)}."
)

# %% [markdown]
# The pitch dynamics are a lightly damped oscillator; the depth plant adds a pole at the
# origin (eq. 10). That integrator lies on the $j\omega$-axis, which the standard H∞
# and H2 Riccati solvers do not accept: {ref}`sec-jw-integrator` of the H∞ chapter
# shows why, and how the synthesis deals with it.
#
# ## Open-loop responses
#
# %% tags=hide-input
Markdown(
    "A 1° fin step gives a steady nose-down pitch of "
    f"{shown(pitch_per_fin, 'fast')} degrees per degree of fin (the static gain of "
    "eq. 9), reached after one overshoot, and a depth that grows without bound at "
    "$-U\\theta$ ({numref}`fig-open-loop`)."
)

# %%
#| name: fig-open-loop
#| caption: Open-loop pitch θ (eq. 9) and depth z (eq. 9 × eq. 11) after a 1° step of
#|   the stern plane δs, at U = 1 m/s.
fig = open_loop_responses(G_pitch, G)

# %% [markdown]
# The forward speed scales the plant ({numref}`fig-plant-speeds`).

# %%
#| name: fig-plant-speeds
#| caption: Magnitude of the fin-to-depth plant G(s) = z/δs at the design speed
#|   U = 1 m/s, at the 1.54 m/s of eq. 7 and at 4 m/s.
fig = bode_magnitude(
    {f"G(s), U = {U:g} m/s": depth_plant(speed=U) for U in (1.0, 1.54, 4.0)},
    title="Fin-to-depth plant for several forward speeds",
)

# %% [markdown]
# The speed enters only through the kinematic gain $U$ of eq. 10 (the paper keeps the
# hydrodynamic coefficients fixed), so the magnitude shifts by $20\log_{10}U$ dB.
# The model, and the command line's `design --speed U` ({doc}`reproduce`), take any
# $0 < U \le 20$ m/s (above that the model, and the numbers, mean nothing for an AUV);
# the study uses $U = 1$ m/s as the paper does (the speed is one of the parameters of
# {ref}`sec-parameters`).
#
# (sec-model-errata)=
# ## Errata
#
# The {ref}`reproduction report <sec-errata>` collects every erratum in one table;
# here is the evidence for the three that concern the model.
#
# ### Fin-lift moment: a factor of ten
# Table 1 prints $M_{\delta_s} = -3.46$, but eq. 7's input matrix needs
# $B_1 = M_{\delta_s}/(I_{yy}-M_{\dot q})$:

# %% tags=hide-input
e = erratum_fin_moment()
Markdown(
    f"With the printed value, Table 1 gives $B_1 = {shown(e['B_from_table1'])}$; "
    f"eq. 7 prints $B_1 = {e['B_eq7']:g}$, which needs "
    f"$M_{{\\delta_s}} = {shown(e['Mdelta_implied_by_eq7'])}$, "
    f"{shown(e['ratio'])} times the printed value. "
    f"The study uses $M_{{\\delta_s}} = {e['Mdelta_used']:g}$."
)

# %% [markdown]
# The ratio is ten to three digits: Table 1 lost a factor of ten, and ten times its value is what
# the study uses.
# Only eq. 7/9 enter the paper's design, so the design is unaffected; models built from
# Table 1 use the corrected value.
#
# ### Forward speed: 1 m/s or 1.54 m/s?

# %% tags=hide-input
e = erratum_speed()
Markdown(
    f"Eq. 7 prints $A_{{23}} = {e['A23_eq7']:g}$, i.e. "
    f"$U = {e['U_implied_by_eq7']:g}$ m/s; eq. 11 uses $U = {e['U_eq11']:g}$ m/s."
)

# %% [markdown]
# Eq. 10 gives $A_{23} = -U$, so eq. 7 was evaluated at 1.54 m/s while eq. 11 and the
# design use 1 m/s. The study takes $U$ as a parameter, designs at 1 m/s (the value
# that reproduces the paper's γ, see {ref}`sec-gamma` in the mixed-sensitivity chapter)
# and shows $U = 1.54$ m/s where it matters.
#
# ### Two rows called $M_q$

# %% tags=hide-input
inertia, damping = erratum_duplicate_labels()["rows"]
Markdown(
    "Table 1 prints the label $M_q$ twice (the column \"Printed as\" above): for "
    f"{prose(' '.join(inertia[1:3]))} and for {prose(' '.join(damping[1:3]))}. "
    "The first is the added inertia $M_{\\dot q}$ (its units are those of an "
    "inertia), as eq. 5 requires; the second is the damping $M_q$."
)

# %% [markdown]
# ### Smaller slips
# * Section 2 writes the body velocities as $[u\,v\,w\,\dot p\,\dot q\,\dot r]$; the
#   angular velocities are $p, q, r$, not their derivatives.
# * "In equation (4) $I_{yy}$ is …" refers to eq. 5.
# * Eq. 13 integrates $e^T e$ for the norm of $z$; it should read $z^T z$, over
#   $t \ge 0$.
# * $T$ is the *complementary* sensitivity, not "transverse".
