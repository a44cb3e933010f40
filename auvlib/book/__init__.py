r"""The book's tables, figures and diagrams.

Each builds what one chapter shows from the numbers the other packages compute.

Modules:

- :mod:`auvlib.book.run_tables`
- :mod:`auvlib.book.uncertain_figures`
- :mod:`auvlib.book.mixed_texts`
- :mod:`auvlib.book.box_texts`
- :mod:`auvlib.book.theory_tables`
- :mod:`auvlib.book.requirement_tables`
- :mod:`auvlib.book.design_figures`
- :mod:`auvlib.book.autopilot_tables`
- :mod:`auvlib.book.box_tables`
- :mod:`auvlib.book.chapter_tables`
- :mod:`auvlib.book.design_tables`
- :mod:`auvlib.book.diagrams`
- :mod:`auvlib.book.figures`
- :mod:`auvlib.book.mixed_figures`
- :mod:`auvlib.book.mixed_tables`
- :mod:`auvlib.book.mu_figures`
- :mod:`auvlib.book.report_tables`
- :mod:`auvlib.book.reproduce_tables`
- :mod:`auvlib.book.robustness_tables`
- :mod:`auvlib.book.tables`
- :mod:`auvlib.book.theory_figures`
- :mod:`auvlib.book.vehicle_figures`
- :mod:`auvlib.book.vehicle_tables`

Every name below is importable from the package (``from auvlib.book import …``);
a name is loaded from its module on first use, so importing the package costs nothing.

Examples
--------
A chapter builds a table from the numbers the other packages compute and presents it with
:func:`~auvlib.book.tables.styled`; a figure function returns the figure it drew:

>>> import matplotlib.pyplot as plt
>>> from auvlib.book import gamma_table, styled, weighted_closed_loop
>>> from auvlib.base import paper_values
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> design = hinf_design_for(paper_parameters())
>>> table = gamma_table(design, paper_gamma=paper_values()["hinf_gamma"]["value"])
>>> gammas = table["$\\gamma$"].tolist()  # γ_opt, γ, and the paper's γ from data/
>>> len(gammas), gammas[2] == f'{paper_values()["hinf_gamma"]["value"]:.4f}'
(3, True)
>>> 'class="study-table"' in styled(table).to_html()
True
>>> fig = weighted_closed_loop(design.P_exact.lft(design.K, 1, 1), design.gamma)
>>> len(fig.axes)
1
>>> plt.close(fig)
"""

from .._lazy import exports

#: Public name → the module of this package that defines it.
_API = {
    "binding_text": "box_texts",
    "box_parameter_table": "box_tables",
    "comparison_text": "box_texts",
    "design_table": "box_tables",
    "montecarlo_table": "box_tables",
    "reversal_table": "box_tables",
    "steady_error_text": "box_texts",
    "trim_table": "box_tables",
    "worst_table": "box_tables",
    "SYMBOLS": "chapter_tables",
    "channel_table": "theory_tables",
    "crossings_table": "theory_tables",
    "factor_table": "chapter_tables",
    "gamma_level_table": "theory_tables",
    "gamma_shift_table": "theory_tables",
    "h2_norm_table": "theory_tables",
    "hamiltonian_test_table": "theory_tables",
    "hinf_norm_table": "theory_tables",
    "output_injection_table": "theory_tables",
    "state_space_comparison": "chapter_tables",
    "table1": "chapter_tables",
    "uncertainty_table": "chapter_tables",
    "prose": "chapter_tables",
    "units": "chapter_tables",
    "worst_case_gain_table": "theory_tables",
    "condition_table": "design_tables",
    "controller_table": "design_tables",
    "gamma_table": "design_tables",
    "reduction_study": "design_tables",
    "verification_table": "design_tables",
    "weights_table": "design_tables",
    "lft_diagram": "diagrams",
    "one_dof_loop_diagram": "diagrams",
    "autopilot_structure_diagram": "diagrams",
    "bode_magnitude": "figures",
    "closed_loop_step_figure": "figures",
    "open_loop_responses": "figures",
    "reduced_controller_figure": "design_figures",
    "sensitivity_magnitudes": "uncertain_figures",
    "uncertain_closed_loop_steps": "uncertain_figures",
    "uncertain_open_loop_steps": "uncertain_figures",
    "use_retina": "figures",
    "weighted_closed_loop": "design_figures",
    "weights_versus_loops": "design_figures",
    "worst_case_input_figure": "design_figures",
    "long_time_step_figure": "mixed_figures",
    "mixed_step_figure": "mixed_figures",
    "pareto_figure": "mixed_figures",
    "channel_optima_table": "mixed_tables",
    "closest_designs_table": "mixed_tables",
    "long_time_table": "mixed_tables",
    "objective_text": "mixed_texts",
    "optimum_text": "mixed_texts",
    "pareto_verdict_table": "mixed_tables",
    "plain_lmi_table": "mixed_tables",
    "pure_optima": "mixed_tables",
    "search_counts": "mixed_tables",
    "step_metrics_table": "mixed_tables",
    "validation_table": "mixed_tables",
    "mu_features": "mu_figures",
    "mu_figure": "mu_figures",
    "headline_findings": "report_tables",
    "headline_table": "report_tables",
    "report_explanations": "report_tables",
    "report_table": "report_tables",
    "status_legend": "report_tables",
    "tolerance_table": "report_tables",
    "margin_table": "robustness_tables",
    "mu_feature_table": "robustness_tables",
    "robustness_checks": "robustness_tables",
    "stability_table": "robustness_tables",
    "worst_case_search_table": "robustness_tables",
    "worst_sensitivity_table": "robustness_tables",
    "math_html": "tables",
    "styled": "tables",
    "styled_report": "tables",
    "specification_table": "requirement_tables",
    "better_design_table": "autopilot_tables",
    "pid_gain_table": "autopilot_tables",
    "study_autopilot_table": "autopilot_tables",
    "tf_math": "autopilot_tables",
    "PARAMETER_ROUTES": "reproduce_tables",
    "parameter_table": "reproduce_tables",
    "sigma_level_sets": "theory_figures",
    "singular_value_plot": "theory_figures",
    "box_histograms": "vehicle_figures",
    "box_weight_figure": "vehicle_figures",
    "design_space_figure": "vehicle_figures",
    "disturbance_figure": "vehicle_figures",
    "plot_runs": "vehicle_figures",
    "vehicle_runs_figure": "vehicle_figures",
    "actuator_table": "vehicle_tables",
    "coefficient_table": "vehicle_tables",
    "disturbance_display": "run_tables",
    "mdelta_table": "vehicle_tables",
    "noise_display": "run_tables",
    "plant_comparison_tables": "vehicle_tables",
    "requirement_verdicts": "requirement_tables",
    "requirements": "requirement_tables",
    "requirements_measured": "requirement_tables",
    "requirements_summary": "requirement_tables",
    "requirements_table": "requirement_tables",
    "robust_display": "run_tables",
    "robust_nonlinear_display": "run_tables",
    "run_table": "vehicle_tables",
    "runs_table": "run_tables",
    "sample_time_display": "vehicle_tables",
}

__getattr__, __dir__, __all__ = exports(__name__, _API)
