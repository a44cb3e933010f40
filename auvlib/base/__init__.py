"""Shared ground of every layer.

The data files, the paper's depth-plane model, argument checks, errors, the digits a
number is printed with and the verdict rules.

Modules:

- :mod:`auvlib.base.design_checks`
- :mod:`auvlib.base.budgets`
- :mod:`auvlib.base.digits`
- :mod:`auvlib.base.errors`
- :mod:`auvlib.base.model`
- :mod:`auvlib.base.params`
- :mod:`auvlib.base.result_cache`
- :mod:`auvlib.base.validate`
- :mod:`auvlib.base.verdicts`

Every name below is importable from the package (``from auvlib.base import …``);
a name is loaded from its module on first use, so importing the package costs nothing.

Examples
--------
The paper's design plant (eq. 9 × eq. 11) and the same plant built from Table 1,
after a check of the speed a user typed:

>>> from auvlib.base import check_speed, depth_plant, shown, table1_params
>>> U = check_speed("1.0")
>>> G = depth_plant(U)
>>> G.den[0][0]
array([1.  , 0.82, 0.69, 0.  ])
>>> shown(depth_plant(U, table1_params()).num[0][0][0])
'4.154'
"""

from .._lazy import exports

#: Public name → the module of this package that defines it.
_API = {
    "Accuracy": "digits",
    "bound": "digits",
    "shown": "digits",
    "sig": "digits",
    "AuvlibInputError": "errors",
    "ExpressionError": "errors",
    "ParameterError": "errors",
    "PlantError": "errors",
    "WeightError": "errors",
    "WeightsFileError": "errors",
    "depth_plane_ss": "model",
    "depth_plant": "model",
    "eq7_printed_ss": "model",
    "pitch_tf": "model",
    "DATA_DIR": "params",
    "HydroParams": "params",
    "default_weight_expressions": "params",
    "design_speed": "params",
    "model_data": "params",
    "paper_values": "params",
    "study_defaults": "params",
    "table1_params": "params",
    "table1_rows": "params",
    "CACHE_ENV": "result_cache",
    "cached_result": "result_cache",
    "fingerprint": "result_cache",
    "CHANNELS": "design_checks",
    "check_autopilot_speed": "validate",
    "check_backoff": "validate",
    "check_box_budget": "budgets",
    "check_count": "validate",
    "check_fin_limit_deg": "validate",
    "check_mixed_arguments": "design_checks",
    "check_range": "validate",
    "check_robust_budget": "budgets",
    "check_sample_time": "validate",
    "check_shift": "validate",
    "check_speed": "validate",
    "check_weight_polynomials": "design_checks",
    "Status": "verdicts",
    "below": "verdicts",
    "both": "verdicts",
    "frequency_factor": "verdicts",
    "relative_difference": "verdicts",
    "status_of": "verdicts",
    "verdict": "verdicts",
}

__getattr__, __dir__, __all__ = exports(__name__, _API)
