"""What the command line prints: one-line numbers of a design or a run, and JSON-safe values."""

from __future__ import annotations

import math


def simulate_summary(args: dict, metrics: dict, description: dict) -> dict:
    """The JSON object printed by ``simulate --json``: the inputs, the step metrics, the autopilot."""
    out = {
        "autopilot": args["autopilot"],
        "speed": args["speed"],
        "step": args["step"],
        "fin_limit_deg": args["fin_limit_deg"],
        "disturbance": args["disturbance"],
        "noise": args["noise_depth_sd"],
        "duration": args["duration"],
        "seed": args["seed"],
    }
    for k in (
        "max_fin_deg",
        "time_at_fin_limit_s",
        "max_fin_rate_deg_s",
        "max_pitch_deg",
        "overshoot",
        "settling_time",
        "settling_lower_bound",
        "depth_error_at_end",
        "steady_state_error",
        "diverged",
    ):
        out[k] = metrics.get(k)
    out["autopilot_details"] = {
        k: v for k, v in description.items() if isinstance(v, (int, float, str, bool)) or v is None
    }
    if "within_specified_speed_range" in description:  # the study autopilot: its specification's speed range
        out["within_specified_speed_range"] = bool(description["within_specified_speed_range"])
        out["specified_speed_range_m_s"] = [
            description["specified_speed_min_m_s"],
            description["specified_speed_max_m_s"],
        ]
    return out


def design_summary(design, speed: float) -> dict:
    """The JSON object printed by ``design --json``."""
    from ..base.model import depth_plane_ss
    from ..control.analysis import closed_loop_step, sensitivity_peak, step_metrics
    from ..control.verify import verify_design

    v = verify_design(design)
    ms, wm = sensitivity_peak(design.plant, design.K) if v.closed_loop_stable else (float("inf"), float("nan"))
    out = {
        "method": design.method,
        "speed": speed,
        "weights": design.weights.expressions(),
        "shift": design.shift,
        "gamma_opt": _num(design.gamma_opt),
        "gamma": _num(design.gamma),
        "backoff": _num(design.backoff),
        "controller_order": design.controller_order,
        "closed_loop_stable": v.closed_loop_stable,
        "stability": v.stability,
        "norm_check": v.norm_check,
        "verification": v.status,
        "slowest_closed_loop_pole": _num(v.slowest_pole),
        "hinf_norm": _num(v.hinf_norm),
        "hinf_norm_frequency": _num(v.hinf_frequency),
        "norm_within_gamma": v.norm_within_gamma,
        "h2_norm": _num(v.h2_norm),
        "sensitivity_peak": _num(ms),
        "sensitivity_peak_frequency": _num(wm),
        "controller_stable": v.controller_stable,
        "controller_fastest_pole": _num(v.controller_fastest_pole),
        "rcond": None if design.rcond is None else [_num(x) for x in design.rcond],
        "verified": v.ok,
    }
    if v.closed_loop_stable:
        s = closed_loop_step(design.K, depth_plane_ss(speed=speed))
        out["step"] = {k: _num(x) for k, x in step_metrics(s["t"], s["z"], s["u"]).asdict().items()}
    extras = {k: x for k, x in design.info.items() if isinstance(x, (int, float, str, bool, list, tuple)) or x is None}
    if design.method == "mixed":
        # channel norms (T∞, T2) and the LMI bounds, next to the whole-loop norms above
        out["mixed"] = _json_safe(extras)
    else:
        for k, x in extras.items():
            out.setdefault(k, _json_safe(x))
    return out


def _fmt(v) -> str:
    """One value of the human-readable summary: floats to 5 significant digits, None (not finite) as n/a."""
    if v is None:
        return "n/a"
    if isinstance(v, float):
        return f"{v:.5g}"
    return str(v)


def _sensitivity_row(s: dict) -> str:
    """‖S‖∞ with its frequency and unit; ∞ for an unstable loop (the summary holds None for both)."""
    peak, freq = s["sensitivity_peak"], s["sensitivity_peak_frequency"]
    if peak is None:
        return "inf (closed loop unstable)"
    # a stable loop with no finite peak frequency peaks as ω → ∞ (hinf_norm returns ω = inf)
    return f"{peak:.5g} at {'inf' if freq is None else f'{freq:.5g}'} rad/s"


def _print_summary(s: dict) -> None:
    rows = [
        ("method", s["method"]),
        ("speed U (m/s)", s["speed"]),
        ("W1, W2, W3", ", ".join(s["weights"].values())),
        ("gamma_opt", s["gamma_opt"]),
        ("gamma", s["gamma"]),
        ("controller order", s["controller_order"]),
        ("closed loop stable (exact plant)", s["closed_loop_stable"]),
        ("measured ||CL||_inf", s["hinf_norm"]),
        ("measured ||CL||_2", s["h2_norm"]),
        ("||S||_inf", _sensitivity_row(s)),
        ("verified", s["verified"]),
    ]
    for k, v in rows:
        print(f"{k:34s} {_fmt(v)}")


def _num(x):
    """JSON-safe float: non-finite values (unstable, never settled) become null."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def _json_safe(obj):
    """Recursively replace non-finite floats (and numpy scalars) so the output is strict JSON."""
    if isinstance(obj, dict):
        return {str(k): _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):
        obj = obj.item()
    if isinstance(obj, float):
        return _num(obj)
    return obj
