"""Parametric uncertainty of the paper's plant and what it does to a loop.

The box and its LFT, batched closed loops and Monte Carlo, worst-case search, μ bounds
and zero-exclusion margins.

Modules:

- :mod:`auvlib.uncertain.batched_step`
- :mod:`auvlib.uncertain.stability`
- :mod:`auvlib.uncertain.lft`
- :mod:`auvlib.uncertain.perturbed`
- :mod:`auvlib.uncertain.loop_batch`
- :mod:`auvlib.uncertain.margins`
- :mod:`auvlib.uncertain.montecarlo`
- :mod:`auvlib.uncertain.mu`
- :mod:`auvlib.uncertain.peaks`
- :mod:`auvlib.uncertain.robust`
- :mod:`auvlib.uncertain.uncertainty`

Every name below is importable from the package (``from auvlib.uncertain import …``);
a name is loaded from its module on first use, so importing the package costs nothing.

Examples
--------
The paper's H∞ controller over the Section-6 box: Monte Carlo samples, then the exact
margin (how far the box may be scaled before a closed-loop pole reaches the jω-axis).

>>> from auvlib.study import hinf_design_for, paper_parameters
>>> from auvlib.uncertain import monte_carlo, sample_factors, zero_exclusion_margin
>>> design = hinf_design_for(paper_parameters())
>>> res = monte_carlo(design, sample_factors(100))
>>> res.stable_fraction
1.0
>>> zero_exclusion_margin(design)["scale"]
4.34
"""

from .._lazy import exports

#: Public name → the module of this package that defines it.
_API = {
    "UncertaintyBox": "uncertainty",
    "UncertainParameter": "uncertainty",
    "PlantLFT": "lft",
    "ClosedLoopBatch": "loop_batch",
    "ControllerModel": "loop_batch",
    "ControllerStack": "loop_batch",
    "batch_poles": "loop_batch",
    "closed_loop_batch": "loop_batch",
    "prepare_controller": "loop_batch",
    "destabilising_scale": "stability",
    "spectral_abscissa": "margins",
    "stability_margin": "stability",
    "unstable_certificate": "margins",
    "vertex_destabilising_scale": "stability",
    "zero_exclusion_margin": "margins",
    "zero_exclusion_margins": "margins",
    "MonteCarloResult": "montecarlo",
    "batched_expm": "batched_step",
    "default_workers": "montecarlo",
    "monte_carlo": "montecarlo",
    "step_outputs": "batched_step",
    "step_time_grid": "batched_step",
    "closed_loop_lft": "mu",
    "mu_analysis": "mu",
    "mu_bounds": "mu",
    "mu_grid": "mu",
    "sensitivity_peaks": "peaks",
    "optimise_worst_sensitivity": "robust",
    "robust_report": "robust",
    "sample_analysis": "robust",
    "summarise": "robust",
    "vertex_analysis": "robust",
    "PARAMETER_NAMES": "uncertainty",
    "perturbed_plant": "perturbed",
    "perturbed_state_space": "perturbed",
    "plant_coefficients": "perturbed",
    "plant_lft": "lft",
    "sample_factors": "uncertainty",
    "uncertain_parameters": "uncertainty",
    "uncertainty_box": "uncertainty",
    "vertex_factors": "uncertainty",
}

__getattr__, __dir__, __all__ = exports(__name__, _API)
