"""The nonlinear REMUS 100 depth plane and its autopilots.

The vehicle model and its coefficient box, single and batched runs, the autopilot
interface (make_autopilot, reset, step) with its run-time controllers, and the PID and
cascaded H∞ designs.

Modules:

- ``auvlib.vehicle.fleet_blas``
- :mod:`auvlib.vehicle.pid_design`
- :mod:`auvlib.vehicle.discrete`
- :mod:`auvlib.vehicle.autopilot`
- :mod:`auvlib.vehicle.box_design`
- :mod:`auvlib.vehicle.cascade`
- :mod:`auvlib.vehicle.controllers`
- :mod:`auvlib.vehicle.depth_run`
- :mod:`auvlib.vehicle.fleet`
- :mod:`auvlib.vehicle.hinf_autopilot`
- :mod:`auvlib.vehicle.remus`
- :mod:`auvlib.vehicle.coefficient_box`
- :mod:`auvlib.vehicle.remus_linear`
- :mod:`auvlib.vehicle.specification`

Every name below is importable from the package (``from auvlib.vehicle import …``);
a name is loaded from its module on first use, so importing the package costs nothing.

Examples
--------
The study's H∞ autopilot flies a 10 m dive on Prestero's REMUS 100 at 1 m/s; no autopilot
with the same 15° fin can settle sooner than the hard-over bound.

>>> from auvlib.vehicle import (
...     Remus100,
...     make_autopilot,
...     simulate_depth_change,
...     step_metrics,
... )
>>> ap = make_autopilot("study", speed=1.0)
>>> run = simulate_depth_change(
...     ap, vehicle=Remus100(speed=1.0), step=10.0, duration=40.0
... )
>>> m = step_metrics(run)
>>> m["diverged"], bool(m["max_pitch_deg"] < 30.0)
(False, True)
>>> round(m["settling_lower_bound"])  # s
23
"""

from .._lazy import exports

#: Public name → the module of this package that defines it.
_API = {
    "BoxParameter": "coefficient_box",
    "RemusBox": "coefficient_box",
    "KINDS": "autopilot",
    "load_controller_file": "autopilot",
    "make_autopilot": "autopilot",
    "paper_controller": "autopilot",
    "run_autopilot": "autopilot",
    "box_design_vehicles": "box_design",
    "box_input_sensitivity": "box_design",
    "box_stability": "box_design",
    "box_vehicles": "box_design",
    "cascade_check": "cascade",
    "cascade_closed_loop": "cascade",
    "depth_error_loop_check": "cascade",
    "fin_loop_margins": "cascade",
    "pid_gains": "pid_design",
    "pid_inner_poles": "pid_design",
    "vehicle_linear_model": "cascade",
    "Autopilot": "controllers",
    "CascadeAutopilot": "controllers",
    "DepthErrorAutopilot": "controllers",
    "DiscreteController": "discrete",
    "PIDAutopilot": "controllers",
    "PIDGains": "controllers",
    "ReferenceTrajectory": "controllers",
    "discretisation_error": "discrete",
    "discretise": "discrete",
    "required_sample_time": "discrete",
    "DepthRun": "depth_run",
    "hard_over_bound": "depth_run",
    "simulate_depth_change": "depth_run",
    "step_metrics": "depth_run",
    "FleetRun": "fleet",
    "METRIC_KEYS": "fleet",
    "hard_over_bounds": "fleet",
    "matches_numpy_products": "fleet",
    "simulate_fleet": "fleet",
    "StudyDesign": "hinf_autopilot",
    "study_design": "hinf_autopilot",
    "verify_loop": "hinf_autopilot",
    "Remus100": "remus",
    "RemusParams": "remus",
    "remus_data": "remus",
    "remus_params": "remus",
    "remus_box": "coefficient_box",
    "control_reversed": "remus_linear",
    "depth_hold_trim": "remus_linear",
    "depth_rate_per_fin": "remus_linear",
    "depth_tf": "remus_linear",
    "linearise": "remus_linear",
    "small_signal_check": "remus_linear",
    "steady_pitch": "remus_linear",
    "autopilot_data": "specification",
    "default_method": "specification",
    "settling_cap": "specification",
    "specified_speed_range": "specification",
    "verdict_band": "specification",
}

__getattr__, __dir__, __all__ = exports(__name__, _API)
