# %% [markdown]
# # Mixed-sensitivity H∞ design
#
# Section 5 of the paper shapes the depth loop (the method of Skogestad & Postlethwaite
# {cite}`skogestad_postlethwaite_2005`, ch. 2–3) with three weights, one on each of the sensitivity $S$, the
# control sensitivity $KS$ and the complementary sensitivity $T$ (eq. 15–18), and Section 6 reports the
# resulting $\gamma$ and controller. This chapter builds that design from the weights down: the generalised
# plant, $\gamma_\mathrm{opt}$ and the level actually used, the controller and its numerical condition, an
# independent check on the exact plant, and the reduction to the fourth-order controller the paper reports.
#
# The weights, the forward speed and the back-off are the parameters of this chapter
# ({ref}`sec-parameters` below); every number that follows is computed from them. To re-run the
# chapter, or the whole book, with other values, see {doc}`reproduce`.
#
# ## The loop (Fig. 2) and the three sensitivities (eq. 15)
#
# Fig. 2 is the one-degree-of-freedom loop: the controller $C$ (called $K$ below) acts on the error between
# the depth reference $r$ and the measured depth, the plant $G$ is the fin-to-depth transfer function of the
# modelling chapter, $d_i$ and $d_o$ are disturbances at the plant input and output, and $n_o$ is measurement
# noise. (The paper's figure also has gains $k_p$, $k_b$ and an input disturbance $n_i$; they are 1 and 0
# here.)

# %% tags=hide-input
from IPython.display import Markdown

from auvlib.base import paper_values, shown
from auvlib.book import (
    condition_table,
    controller_table,
    design_space_figure,
    gamma_table,
    one_dof_loop_diagram,
    reduced_controller_figure,
    reduction_study,
    styled,
    verification_table,
    weighted_closed_loop,
    weights_table,
    weights_versus_loops,
)
from auvlib.control import (
    REDUCTION_METHODS,
    hankel_singular_values,
    loop_functions,
    verify_design,
)
from auvlib.study import (
    PAPER,
    StudyParameters,
    grid,
    hinf_design_for,
    parse_axis,
    rows_for,
    run_sweep,
)

# %%
#| name: fig-loop
#| caption: The one-degree-of-freedom depth loop of the paper's Fig. 2, with the disturbances
#|   and the noise, as the study writes it ($K$ is the paper's $C$).
fig = one_dof_loop_diagram()

# %% [markdown]
# With $e = r - y_m$, $u = Ke$, $y = G(u + d_i) + d_o$ and $y_m = y + n_o$:
#
# \begin{gather}
# S = \frac{1}{1 + GK}, \qquad T = 1 - S = \frac{GK}{1 + GK}, \notag \\
# R = KS = \frac{K}{1 + GK}. \tag{15}
# \end{gather}
#
# $S$ maps $r \to e$ and $d_o \to y$; $T$ maps $r \to y$ and $n_o \to -y$; $KS$ maps $r \to u$ (and
# $-(n_o + d_o) \to u$). Small $|S|$ at low frequency means tracking and disturbance rejection, small $|T|$ at
# high frequency means noise rejection and robustness to unmodelled dynamics, and $|KS|$ bounds the fin
# activity. ($T$ is the *complementary* sensitivity; the paper calls it "transverse".) Since $S + T = 1$, the
# two cannot both be small at the same frequency: the weights say where each should be.
#
# The design requirement is eq. 16–17,
#
# $$
# \left\| \begin{bmatrix} W_1 S \\ W_2 KS \\ W_3 T \end{bmatrix} \right\|_\infty < \gamma \le 1 ,
# $$
#
# i.e. $|S(j\omega)| < \gamma/|W_1(j\omega)|$, $|KS(j\omega)| < \gamma/|W_2(j\omega)|$ and
# $|T(j\omega)| < \gamma/|W_3(j\omega)|$ at every frequency, jointly. In the linear-fractional form of Fig. 1
# the exogenous input is the reference $r$, the weighted errors are $z = [W_1 e;\ W_2 u;\ W_3 y]$ and the controller
# sees $e$.
#
# (sec-parameters)=
# ## Parameters
#
# The weights of eq. 18 (expression strings in $s$, or numbers), the forward speed $U$ in m/s (eq. 11), the
# back-off factor $\gamma/\gamma_\mathrm{opt}$ (see the H∞ theory chapter for why the optimum itself is not
# used) and the fin travel of the plots. The defaults are the paper's, from `data/weights.json`; every chapter
# that depends on the design has the same cell:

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
G, weights = study.plant(), study.weights()
design = hinf_design_for(study)
paper = {k: v["value"] for k, v in paper_values().items()}
styled(weights_table(weights, G, study.speed))

# %% [markdown]
# $W_1$ is a second-order low-pass filter on $S$ (large weight, i.e. small allowed $|S|$, at low frequency),
# $W_3$ an improper second-order high-pass on $T$, and $W_2$ a small constant on $KS$ (Section 5: it keeps
# $D_{12}$ of full rank, "to make the augmented plant full order"). None of the weights has a pole on the
# $j\omega$-axis (the weights' check rejects one). $W_3$ is improper by two, so $W_3T$ is proper only because the
# plant has relative degree three; the generalised plant forms $W_3G$ as one block.
#
# ## The generalised plant

# %% tags=hide-input
parts = {"G": G, "W_1": weights.W1, "W_2": weights.W2, "W_3": weights.W3}
Markdown(
    f"The generalised plant $P$ has {design.P.nstates} states (orders of the parts: "
    + ", ".join(f"${k}$ {v.poles().size}" for k, v in parts.items())
    + f"), inputs {', '.join(design.P.input_labels)} and outputs "
    f"{', '.join(design.P.output_labels)}. The synthesis uses $G$ with the integrator "
    f"moved to $s = -{design.shift:g}$ rad/s; the verification uses the exact $G$."
)

# %% [markdown]
# (sec-gamma)=
# ## γ: optimum, level used, and the paper's value

# %%
g_paper = paper["hinf_gamma"]
styled(gamma_table(design, g_paper))

# %% [markdown]
# With the eq. 18 weights at $U = 1$ m/s the paper's $\gamma$ is slightly above the computed optimum and close
# to the backed-off level. A value a little above $\gamma_\mathrm{opt}$ is what a γ-iteration that stops at a
# tolerance reports (the last feasible $\gamma$); the reproduction chapter goes into this. Both are below 1,
# so eq. 16 is met.
#
# ## The controller

# %%
K = design.K
styled(controller_table(design), wrap=("Value",))

# %%
styled(condition_table(design))

# %% [markdown]
# The controller has the order of the generalised plant. Its zeros include the plant's pitch poles and
# (approximately) the regularised integrator at $-\varepsilon$, which it cancels: the familiar pole–zero
# cancellation of mixed-sensitivity designs. How fast its fastest pole is depends on how close $\gamma$ is to
# $\gamma_\mathrm{opt}$ (see the H∞ theory chapter).
#
# On the condition numbers: the two transformations are perfectly conditioned (reciprocal condition 1). The
# Y (filter) Riccati estimate is printed as a decade bound or 0. Here the exogenous input $r$ reaches the loop only
# through the measurement ($D_{21} = 1$), so the filter Riccati equation is solved by $Y = 0$, and that is its
# stabilising solution when all eigenvalues of $A - B_1 D_{21}^{-1} C_2$ (printed above) are in the left half
# plane; a zero solution has no meaningful condition number. The X (control) Riccati estimate is small; its
# digits are not reproducible from machine to machine, so only its decade is shown ("< 1e-07").
#
# (sec-verification)=
# ## Verification on the exact plant
#
# The verification closes the controller around the *exact* plant (integrator at $s = 0$),
# checks internal stability through $S$, $T$, $KS$ and $GS$, and recomputes the weighted norm with the
# Hamiltonian method — nothing from the synthesis is reused.

# %%
v = verify_design(design)
loops = loop_functions(design.plant, K)
styled(verification_table(design, v, loops))

# %% tags=hide-input
# the paper's disturbance requirement, as the reproduction report judges it
requirement = rows_for(study, ["disturbance_rejection"])["disturbance_rejection"]
Markdown(requirement["explanation"])

# %% [markdown]
# The slowest closed-loop pole is the exact plant's integrator, moved only slightly into the left half plane
# because the controller zero near $-\varepsilon$ almost cancels it.
#
# The weights are inverse bounds: each closed-loop magnitude must stay below $\gamma/|W_i|$, which is below
# the dashed $1/|W_i|$ when $\gamma < 1$. $|S|$ follows its bound closely at low frequency down to about
# $\varepsilon$, where the near-cancelled integrator finally takes $S$ to zero (below the plotted range), and
# $|KS|$ approaches $1/|W_2|$ between crossover and the fastest controller pole.

# %%
#| name: fig-weights-loops
#| caption: Closed-loop $|S|$, $|KS|$ and $|T|$ against the inverse weights $1/|W_i|$
#|   (eq. 16–18), on the exact plant.
fig = weights_versus_loops(
    loops,
    weights,
    title="Eq. 16–18: closed-loop |S|, |KS|, |T| against the inverse weights",
)

# %%
#| name: fig-weighted-loop
#| caption: Largest singular value of the weighted closed loop of eq. 17 on the exact plant,
#|   against $\gamma$, $\gamma_{\mathrm{opt}}$ and the paper's $\gamma$.
CL = design.P_exact.lft(K, 1, 1)
fig = weighted_closed_loop(
    CL,
    design.gamma,
    levels={"γ_opt": design.gamma_opt, "paper's γ": g_paper},
    title="Eq. 17: weighted closed loop (exact plant) against γ",
)

# %% [markdown]
# The stacked $\sigma_{\max}$ is flat at $\gamma$ over a wide band: the near-optimal design uses the whole
# budget of eq. 16 wherever one of the weighted channels can reach it.
#
# (sec-reduction)=
# ## Reduction to the paper's fourth order
#
# The paper reports a fourth-order controller, one state fewer than the generalised plant. The Hankel
# singular values of the controller measure how much each balanced state contributes to its input–output
# behaviour:

# %% tags=hide-input
hsv = hankel_singular_values(K)
order = int(paper["hinf_controller_order"])
Markdown(
    "The Hankel singular values of $K$ are "
    + ", ".join(shown(x, "controller") for x in hsv)
    + f". The balanced-truncation error bound for order {order} is "
    f"$2\sum_{{i > {order}}} \sigma_i = {shown(2 * hsv[order:].sum(), 'controller')}$."
)

# %% [markdown]
# Each method of the table (balanced truncation, balanced and modal residualisation) reduces $K$ to that order; the reduced controller is then
# closed around the exact plant and the weighted norm of eq. 17 recomputed.

# %%
table, reduced, closed = reduction_study(design, order, REDUCTION_METHODS)
styled(table.drop(columns=["$D_K$ (rad/m)", "Zeros (rad/s)"]))

# %%
#| name: fig-reduction
#| caption: The controller reduced to the paper's order by three methods: the controllers'
#|   magnitudes (left) and the weighted closed loops on the exact plant (right).
fig = reduced_controller_figure(
    K,
    reduced,
    closed,
    design.gamma,
    title=f"Controller reduction to order {order}: controllers and weighted loops",
)

# %% [markdown]
# The table is what the three methods give for these weights; with the eq. 18 weights:
#
# * **balanced truncation** (like balanced residualisation) has a small error relative to $\|K\|_\infty$, which
#   is set by the controller's large gain above crossover; but it loses the zero near $-\varepsilon$: its
#   low-frequency gain no longer goes to zero (left panel), its remaining zeros are lightly damped, and the
#   weighted closed loop has a resonant peak far above 1 below 1 rad/s (right panel);
# * **balanced residualisation** keeps the DC gain of $K$ but the weighted loop exceeds 1 at low frequency;
# * **modal residualisation** removes the fastest pole and keeps its steady-state gain. The weighted closed
#   loop stays below 1 (eq. 16) though not below $\gamma$; the price is a controller that is biproper — its
#   direct feedthrough (below) means it no longer rolls off above the removed pole, which is why its error
#   relative to $\|K\|_\infty$ is large.
#
# So a fourth-order controller meeting eq. 16 exists, consistent with the paper's report, but it is not the
# balanced truncation of this controller.

# %%
styled(table[["Method", "$D_K$ (rad/m)", "Zeros (rad/s)"]], wrap=("Zeros (rad/s)",))

# %% [markdown]
# ## The design space: trading W1 against W2
#
# The same design, verified on the exact plant, for a grid of weights around this chapter's: $W_1$ multiplied
# by a factor from 1/4 to 4 and the constant $W_2$ from a tenth to ten times its value (also on
# the command line, {doc}`reproduce`). The steps, $\|S\|_\infty$ and robust margins of all the
# designs are analysed together.

# %%
W2_value = float(weights.W2.dcgain())
space = run_sweep(
    grid(
        parse_axis("0.25:4:7:log", "W1-scale"),
        parse_axis(f"{W2_value / 10}:{W2_value * 10}:5:log", "W2"),
        speed=[study.speed],
    ),
    base={"W1": study.W1, "W3": study.W3},
    workers=1,  # 35 designs take about 3 s: less than starting worker processes
)

# %%
#| name: fig-design-space
#| caption: The mixed-sensitivity designs over a grid of ($W_1$ scale, $W_2$): $\gamma_{\mathrm{opt}}$,
#|   overshoot and fin angle of a 1 m step; the white line is $\gamma_{\mathrm{opt}} = 1$.
fig = design_space_figure(
    space,
    mark=(1.0, W2_value),
    mark_label="paper's design" if study.is_paper else "this design",
    title="Mixed-sensitivity designs over (W1 scale, W2)",
)

# %% tags=hide-input
verified = int(space["verified"].sum())
below_one = int((space["gamma_opt"] < 1).sum())
undecided = space[space["error"].fillna("").str.startswith("undecided")]
W2_lo, W2_hi = (shown(x) for x in (undecided["W2"].min(), undecided["W2"].max()))
undecided_text = (
    f"; {len(undecided)} have a closed-loop pole within a thousand rounding "
    f"bounds of the jω-axis ($W_2$ from {W2_lo} to {W2_hi}), so their "
    "stability is undecided and they are not verified"
    if len(undecided)
    else ""
)
Markdown(
    f"{verified} of the {len(space)} designs are verified on the exact plant"
    f"{undecided_text}; "
    f"$\\gamma_{{\\mathrm{{opt}}}} < 1$ for {below_one} of them."
)

# %% [markdown]
# Raising $W_1$ asks for a smaller $|S|$ up to a higher frequency and raising $W_2$ penalises the fin: both
# raise $\gamma_\mathrm{opt}$, and eq. 16 ($\gamma < 1$) holds only on the side of the white line where $W_1$
# is weak enough or $W_2$ small enough. The fin angle of a 1 m step falls as $W_2$ grows, by almost the
# factor by which $W_2$ grows, while the overshoot changes much less: with this $W_1$, no design of the grid
# both commands a realistic fin (tens of degrees) and meets eq. 16.
