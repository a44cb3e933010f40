"""What only this study needs.

The paper's parameters and designs, its mixed-design search, the reproduction report and
its claims, errata, the weight sweep, the vehicle comparisons and the Monte Carlo over
the REMUS box.

A chapter starts from a parameter set (the paper's, or a reader's variant), gets its
designs, cached per set, and judges them against the paper's numbers:

>>> from auvlib.study import (
...     StudyParameters,
...     hinf_design_for,
...     paper_parameters,
...     reproduction_table,
... )
>>> p = paper_parameters()
>>> round(hinf_design_for(p).gamma_opt, 3)
0.881
>>> rows = reproduction_table(p, include_mixed=False, include_robust=False)
>>> str(rows.set_index("key").loc["hinf_gamma", "status"])
'reproduced'
>>> variant = StudyParameters.from_values(W2=0.01)
>>> variant.describe_differences()
'W2 = 0.01 (paper: 0.001)'
>>> str(
...     reproduction_table(variant, include_mixed=False, include_robust=False).loc[
...         0, "status"
...     ]
... )
'not reproduced'

Modules:

- :mod:`auvlib.study.comparison`
- :mod:`auvlib.study.box_verdicts`
- :mod:`auvlib.study.box_weights`
- :mod:`auvlib.study.autopilot_study`
- :mod:`auvlib.study.better`
- :mod:`auvlib.study.box_study`
- ``auvlib.study.claim_rows`` (the qualitative rows of the report; no public names)
- :mod:`auvlib.study.errata`
- :mod:`auvlib.study.mixed_search`
- :mod:`auvlib.study.remus_paper`
- :mod:`auvlib.study.report_data`
- :mod:`auvlib.study.reproduce`
- :mod:`auvlib.study.study`
- :mod:`auvlib.study.sweep`

Every name below is importable from the package (``from auvlib.study import …``);
a name is loaded from its module on first use, so importing the package costs nothing.
"""

from .._lazy import exports

#: Public name → the module of this package that defines it.
_API = {
    "box_vertices": "autopilot_study",
    "compare_autopilots": "autopilot_study",
    "disturbance_table": "autopilot_study",
    "noise_table": "autopilot_study",
    "robust_nonlinear_table": "autopilot_study",
    "robust_stability_table": "autopilot_study",
    "sample_time_table": "autopilot_study",
    "better_design": "better",
    "disturbance_design": "better",
    "prefiltered_step": "better",
    "REQUIREMENTS": "box_study",
    "box_json": "box_verdicts",
    "box_summary": "box_study",
    "montecarlo_config": "box_study",
    "no_trim_within_limits": "box_study",
    "requirement_outcomes": "box_study",
    "run_box_montecarlo": "box_study",
    "specification_verdicts": "box_verdicts",
    "weight_coverage": "box_weights",
    "errata_table": "errata",
    "erratum_duplicate_labels": "errata",
    "erratum_fin_moment": "errata",
    "erratum_speed": "errata",
    "MATLAB_PARTITIONS": "mixed_search",
    "paper_mixed_search": "mixed_search",
    "pareto_front": "mixed_search",
    "summarise_paper_search": "mixed_search",
    "compare_with_paper_plant": "remus_paper",
    "mdelta_evidence": "remus_paper",
    "report_rows": "report_data",
    "reproduction_table": "report_data",
    "rows_for": "report_data",
    "rows_from_measurements": "report_data",
    "claims": "reproduce",
    "core_measurements": "reproduce",
    "core_results": "reproduce",
    "measurements": "reproduce",
    "tolerance": "reproduce",
    "PAPER": "study",
    "PARAMETER_NAMES": "study",
    "StudyParameters": "study",
    "comparison_table": "comparison",
    "design_figures_of_merit": "comparison",
    "h2_design_for": "study",
    "hinf_design_for": "study",
    "load_parameters_file": "study",
    "mixed_design_for": "study",
    "paper_parameters": "study",
    "SweepPoint": "sweep",
    "grid": "sweep",
    "parse_axis": "sweep",
    "run_sweep": "sweep",
}

__getattr__, __dir__, __all__ = exports(__name__, _API)
