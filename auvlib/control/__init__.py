"""General control tools.

Rational expressions and weights, the mixed-sensitivity generalised plant, H∞ / H2
synthesis with the γ search, LMI mixed H2/H∞ synthesis, frequency responses, norms, loop functions,
independent verification, step and frequency analysis (the step metrics and the peak search
that every batch of the study shares), loop simulation.

Modules:

- :mod:`auvlib.control.analysis`
- :mod:`auvlib.control.expr`
- :mod:`auvlib.control.frequency`
- :mod:`auvlib.control.lmi`
- :mod:`auvlib.control.loops`
- :mod:`auvlib.control.mixed`
- :mod:`auvlib.control.norms`
- :mod:`auvlib.control.peak`
- :mod:`auvlib.control.plant`
- :mod:`auvlib.control.simulate`
- :mod:`auvlib.control.step`
- :mod:`auvlib.control.synthesis`
- :mod:`auvlib.control.theory`
- :mod:`auvlib.control.verify`
- :mod:`auvlib.control.weights`

Every name below is importable from the package (``from auvlib.control import …``);
a name is loaded from its module on first use, so importing the package costs nothing.

Examples
--------
The paper's H∞ design (eq. 16–18, Section 5) with the eq. 18 weights, verified on the
exact plant, and its sensitivity peak (Figs 6–7):

>>> from auvlib.control import (
...     hinf_design,
...     make_weights,
...     sensitivity_peak,
...     verify_design,
... )
>>> d = hinf_design(weights=make_weights())
>>> d.gamma_opt, d.controller_order
(0.881, 5)
>>> v = verify_design(d)
>>> v.status, v.hinf_norm < 1.0
('verified', True)
>>> peak, w_peak = sensitivity_peak(d.plant, d.K)
>>> peak
1.66
"""

from .._lazy import exports

#: Public name → the module of this package that defines it.
_API = {
    "StepMetrics": "analysis",
    "REDUCTION_METHODS": "analysis",
    "closed_loop_step": "analysis",
    "hankel_singular_values": "analysis",
    "magnitude": "analysis",
    "reduce_controller": "analysis",
    "sensitivity_peak": "analysis",
    "singular_values": "analysis",
    "step_metrics": "analysis",
    "step_table": "analysis",
    "format_tf": "expr",
    "parse_rational": "expr",
    "parse_tf": "expr",
    "frequency_response": "frequency",
    "hessenberg_realisation": "frequency",
    "DEFAULT_POLE_BOUND": "lmi",
    "LMIResult": "lmi",
    "closed_loop_norms": "lmi",
    "has_df_structure": "lmi",
    "lmi_synthesis": "lmi",
    "LoopFunctions": "loops",
    "loop_functions": "loops",
    "dc_gain_regularised": "mixed",
    "lmi_validation": "mixed",
    "mixed_design": "mixed",
    "step_value": "mixed",
    "textbook_problem": "mixed",
    "freqresp_matrix": "norms",
    "h2_norm": "norms",
    "h2_norm_impulse": "norms",
    "hamiltonian": "norms",
    "hinf_norm": "norms",
    "hinf_norm_sweep": "norms",
    "sigma_max": "norms",
    "METHODS": "peak",
    "maximise": "peak",
    "DEFAULT_SHIFT": "plant",
    "mixed_sensitivity_plant": "plant",
    "regularise": "plant",
    "relative_degree": "plant",
    "simulate_loop": "simulate",
    "NONFINITE": "step",
    "SETTLING_BAND": "step",
    "finite_responses": "step",
    "overshoot": "step",
    "peak_magnitude": "step",
    "rise_time": "step",
    "settling_time": "step",
    "steady_error": "step",
    "step_response_metrics": "step",
    "DEFAULT_BACKOFF": "synthesis",
    "Design": "synthesis",
    "InfeasibleError": "synthesis",
    "SynthesisError": "synthesis",
    "central_controller": "synthesis",
    "gamma_versus_shift": "synthesis",
    "h2_design": "synthesis",
    "hinf_controller": "synthesis",
    "hinf_design": "synthesis",
    "hinf_gamma_opt": "synthesis",
    "prepare": "synthesis",
    "decade": "theory",
    "flat_band": "theory",
    "format_roots": "theory",
    "imaginary_axis_crossings": "theory",
    "output_injection_poles": "theory",
    "second_order": "theory",
    "second_order_h2": "theory",
    "second_order_peak": "theory",
    "sinusoid_energy_gain": "theory",
    "sinusoid_response": "theory",
    "worst_case_direction": "theory",
    "worst_case_input_gain": "theory",
    "NORM_ACCURACY": "verify",
    "Verification": "verify",
    "below_decision": "verify",
    "stability_decision": "verify",
    "verify_design": "verify",
    "with_norm": "verify",
    "Weights": "weights",
    "check_weights": "weights",
    "load_weights_file": "weights",
    "make_weights": "weights",
    "validate_weights": "weights",
}

__getattr__, __dir__, __all__ = exports(__name__, _API)
