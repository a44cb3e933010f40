"""The command line's argument checks.

Each bad input is one line naming the option, raised before any solver runs.
"""

from __future__ import annotations

import os

from ..base.errors import AuvlibInputError, ParameterError, WeightsFileError


def _check_simulate_args(a) -> dict:
    """Every ``simulate`` argument, checked before the vehicle is built or a controller designed."""
    from ..base.validate import _show, check_count
    from ..base.validate import check_range as ranged

    for name in ("workers", "scheduler", "force"):
        if getattr(a, name) not in (None, False):
            raise ParameterError(f"{name}: applies with --samples only (the Monte Carlo over the box)")
    out = {
        "speed": ranged("1" if a.speed is None else a.speed, "speed", "a forward speed in m/s", *SIM_SPEED),
        "step": ranged("10" if a.step is None else a.step, "step", "a depth change in m", -SIM_MAX_STEP, SIM_MAX_STEP),
        "fin_limit_deg": ranged(a.fin_limit, "fin-limit", "a fin limit in degrees", 0.0, SIM_MAX_FIN, lo_open=True),
        "disturbance": ranged(a.disturbance, "disturbance", "a pitch moment in N m", -SIM_MAX_MOMENT, SIM_MAX_MOMENT),
        "noise_depth_sd": ranged(a.noise, "noise", "a standard deviation in m", 0.0, SIM_MAX_NOISE),
        "duration": ranged(a.duration, "duration", "a run length in s", 0.0, SIM_MAX_DURATION, lo_open=True),
        "seed": check_count("0" if a.seed is None else a.seed, "seed", 0),
    }
    if out["duration"] < 0.01:
        raise ParameterError(f"duration: must be at least 0.01 s (two samples), got {_show(a.duration)}")
    kind = a.autopilot
    if kind not in ("paper", "study", "robust", "pid"):
        if not kind.strip():
            raise ParameterError("autopilot: expected paper, study, pid or a controller file, got an empty name")
        if "\x00" in kind:
            raise ParameterError("autopilot: the file name contains a NUL character")
        if not os.path.isfile(kind):
            raise ParameterError(f"autopilot: expected paper, study, pid or a controller file; {_show(kind)} is none")
        from ..vehicle.autopilot import load_controller_file

        load_controller_file(kind)  # a malformed file is bad input too, found before any run
    out["autopilot"] = kind
    if a.plot is not None:
        if not a.plot.lower().endswith(".png"):
            raise ParameterError(f"plot: the file name must end in .png, got {_show(a.plot)}")
        _check_export_path(a.plot, "plot")
    return out


def _check_box_args(a) -> dict:
    """Every ``simulate --samples`` argument, and the cost estimate, before any design or run."""
    from ..base.budgets import check_box_budget
    from ..base.validate import _show, check_count
    from ..base.validate import check_range as ranged

    defaults = {"plot": None, "noise": "0", "duration": "300", "disturbance": "0", "fin_limit": "15"}
    for name in _SINGLE_RUN_ONLY:
        if getattr(a, name) != defaults[name]:
            flag = name.replace("_", "-")
            raise ParameterError(f"{flag}: not with --samples (the Monte Carlo flies the cases of data/remus_box.json)")
    n = check_count(a.samples, "samples", 1)
    if n > 10**7:
        raise ParameterError(f"samples: at most 10000000, got {_show(a.samples)}")
    seed = None if a.seed is None else check_count(a.seed, "seed", 0)
    if a.autopilot not in ("study", "robust", "pid"):
        raise ParameterError(
            f"autopilot: the Monte Carlo over the box flies study, robust or pid, got {_show(a.autopilot)}"
        )
    from ..study.box_study import montecarlo_config

    cfg = montecarlo_config()
    speeds = list(cfg["speeds_m_s"]) if a.speed is None else [ranged(a.speed, "speed", "a speed in m/s", *SIM_SPEED)]
    steps = (
        list(cfg["steps_m"])
        if a.step is None
        else [ranged(a.step, "step", "a depth change in m", -SIM_MAX_STEP, SIM_MAX_STEP)]
    )
    if any(s == 0 for s in steps):
        raise ParameterError("step: must be nonzero for the Monte Carlo (it measures a depth change)")
    workers = 1 if a.workers is None else check_count(a.workers, "workers", 1)
    if workers > 64:
        raise ParameterError(f"workers: at most 64, got {_show(a.workers)}")
    if a.scheduler is not None:
        _check_scheduler(a.scheduler)
    kinds = [a.autopilot, "pid"] if a.autopilot != "pid" else ["pid"]
    runs = n + 512
    per_case = sum(float(cfg["durations_s"].get(f"{s:g}", 300.0)) for s in steps) + float(cfg["disturbance_duration_s"])
    check_box_budget(n, runs * per_case * len(speeds) * len(kinds), workers, a.force)
    return {"samples": n, "seed": seed, "speeds": speeds, "steps": steps, "workers": workers, "kinds": kinds}


def _check_design_args(a):
    """Everything that can be checked without python-control."""
    from ..base.validate import check_backoff, check_shift, check_speed
    from ..control.weights import _with_defaults, check_weights

    speed = None if a.speed is None else check_speed(a.speed)
    backoff = None if a.backoff is None else check_backoff(a.backoff)
    shift = None if a.shift is None else check_shift(a.shift)
    base = _load_weights(a.weights) if a.weights is not None else {}  # "" is a file name that does not exist
    given = {w: getattr(a, w) if getattr(a, w) is not None else base.get(w) for w in ("W1", "W2", "W3")}
    exprs = dict(zip(("W1", "W2", "W3"), _with_defaults(given["W1"], given["W2"], given["W3"]), strict=True))
    check_weights(exprs["W1"], exprs["W2"], exprs["W3"], plant_relative_degree=3)
    if backoff is not None and a.method != "hinf":
        raise ParameterError(f"backoff: applies to --method hinf only, not {a.method}")
    mixed = None
    if a.method == "mixed":
        mixed = _check_mixed_args(a)
    if a.export is not None:  # also "", which would otherwise be taken as no export
        _check_export_path(a.export)
    return speed, backoff, shift, exprs, mixed


def _load_weights(path) -> dict:
    """:func:`~auvlib.control.weights.load_weights_file`, its I/O and decoder errors as one line."""
    from ..control.weights import load_weights_file

    try:
        return load_weights_file(path)
    except AuvlibInputError:
        raise
    except (OSError, ValueError, RecursionError) as e:
        # unreadable file, a JSON integer of more than 4300 digits, nesting too deep for the decoder
        why = " ".join(str(e).split()) or type(e).__name__
        raise WeightsFileError(f"weights: cannot read {str(path)!r}: {why[:120]}") from None


def _check_export_path(path, option: str = "export") -> None:
    """Refuse an export file that cannot be written, before the synthesis rather than after it."""
    from ..base.validate import _show

    if not path.strip():
        raise ParameterError(f"{option}: empty file name")
    if "\x00" in path:
        raise ParameterError(f"{option}: the file name contains a NUL character")
    target = os.path.abspath(path)
    folder = os.path.dirname(target)
    if os.path.isdir(target):
        raise ParameterError(f"{option}: {_show(path)} is a directory, not a file")
    if not os.path.isdir(folder):
        raise ParameterError(f"{option}: folder {_show(folder)} does not exist")
    if not os.access(folder, os.W_OK) or (os.path.exists(target) and not os.access(target, os.W_OK)):
        raise ParameterError(f"{option}: {_show(path)} is not writable")
    # os.access says yes to root for every path (also /proc/version, /sys/x): try to open it for
    # appending, which neither truncates an existing file nor leaves a new one behind
    existed = os.path.exists(target)
    try:
        with open(target, "a", encoding="utf-8"):
            pass
    except OSError as e:
        raise ParameterError(f"{option}: {_show(path)} is not writable ({e.strerror or type(e).__name__})") from None
    if not existed:
        os.remove(target)


def _check_mixed_args(a):
    """The library's own checks (numpy only), with option names as typed on the command line."""
    from ..base.design_checks import check_mixed_arguments

    def chans(raw):
        return tuple(c.strip() for c in raw.split(",") if c.strip())

    try:
        hi, h2, objective, alpha, beta, gb, _, _ = check_mixed_arguments(
            chans(a.hinf_channels),
            chans(a.h2_channels),
            a.objective.replace("-", "_"),
            a.alpha,
            a.beta,
            a.gamma_bound,
        )
    except ParameterError as e:
        name, _, rest = str(e).partition(":")
        raise ParameterError(f"{name.replace('_', '-')}:{rest.replace(repr('min_h2'), 'min-h2')}") from None
    return {
        "hinf_channels": hi,
        "h2_channels": h2,
        "objective": objective,
        "alpha": alpha,
        "beta": beta,
        "gamma_bound": gb,
    }


def _check_mixed_pole_bound(W1, bound: float) -> None:
    """Refuse a W1 pole beyond the mixed design's pole disk, naming W1 rather than the library's pole_bound.

    The LMI design keeps the closed-loop poles in |s| <= bound (rad/s); W1's poles stay closed-loop
    poles, so a faster W1 pole makes the problem infeasible (the command line has no --pole-bound).
    """
    import numpy as np

    from ..base.errors import WeightError
    from ..control.expr import parse_rational

    _, den = parse_rational(W1, "W1")
    poles = np.roots(den) if den.size > 1 else np.zeros(0)
    fastest = float(np.max(np.abs(poles))) if poles.size else 0.0
    if fastest >= bound:
        raise WeightError(
            f"W1: has a pole of modulus {fastest:.6g} rad/s, not below {bound:g} rad/s, the bound on the "
            "closed-loop poles of the mixed design (W1's poles stay closed-loop poles); use a slower W1"
        )


def _check_robust_args(a):
    """Sample count, seed and the cost estimate, before any synthesis."""
    from ..base.budgets import check_robust_budget
    from ..base.validate import check_count

    n = check_count(a.samples, "samples", 1)
    seed = None if a.seed is None else check_count(a.seed, "seed", 0)
    check_robust_budget(n, force=a.force)
    return n, seed


def _check_sweep_args(a):
    """The grid, the base weights and the execution options, before any synthesis."""
    from ..base.errors import WeightError
    from ..base.params import default_weight_expressions
    from ..base.validate import check_count, check_speed
    from ..control.weights import check_weights
    from ..study.sweep import SweepPoint, grid, parse_axis

    base = dict(default_weight_expressions())
    if a.weights is not None:
        base.update({k: v for k, v in _load_weights(a.weights).items() if k in ("W1", "W3") and v is not None})
    W2 = parse_axis(a.W2 if a.W2 is not None else base["W2"], "W2")
    speeds = parse_axis(a.speed, "speed") if a.speed is not None else [1.0]
    for U in (speeds[0], speeds[-1]):
        check_speed(U)
    points = grid(parse_axis(a.W1_scale, "W1-scale"), W2, parse_axis(a.W3_scale, "W3-scale"), speeds)
    for p in (points[0], points[-1]):
        try:
            check_weights(**p.expressions(base), plant_relative_degree=3)
        except WeightError as e:
            # a scale factor that spoils a valid weight (1e200 × W1 overflows) is the scale's fault
            name = str(e).partition(":")[0]
            scale = {"W1": p.W1_scale, "W3": p.W3_scale}.get(name)
            if scale is None or scale == 1.0:
                raise
            check_weights(**SweepPoint(1.0, p.W2, 1.0, p.speed).expressions(base), plant_relative_degree=3)
            raise WeightError(f"{name}-scale: {scale:g} × {name} gives {e}") from None
    workers = None if a.workers is None else check_count(a.workers, "workers", 1)
    if workers is not None and workers > 64:
        from ..base.validate import _show

        raise ParameterError(f"workers: at most 64, got {_show(a.workers)}")
    if a.scheduler is not None:
        _check_scheduler(a.scheduler)
    if a.out is not None:
        _check_export_path(a.out, "out")
    return points, base, workers


def _check_scheduler(address: str) -> None:
    """Refuse a scheduler address that cannot be one, before Dask tries (and fails, or waits 30 s) to connect."""
    import re

    from ..base.validate import _show

    if not address.strip():
        raise ParameterError("scheduler: empty address")
    m = re.fullmatch(_SCHEDULER, address)
    if m is None or not 1 <= int(m.group(1)) <= 65535:
        raise ParameterError(f"scheduler: expected an address tcp://HOST:PORT (port 1-65535), got {_show(address)}")


#: Ranges of the ``simulate`` arguments: the speeds the study's designs are made for (and a
#: margin; the library's own range, :data:`auvlib.base.validate.AUTOPILOT_SPEED`), depth changes and
#: disturbances a small AUV meets, runs of at most an hour.
SIM_SPEED = (0.5, 4.0)


SIM_MAX_STEP = 100.0


SIM_MAX_MOMENT = 20.0


SIM_MAX_NOISE = 1.0


SIM_MAX_DURATION = 3600.0


SIM_MAX_FIN = 45.0


#: Options of ``simulate`` that a box Monte Carlo does not take (it flies fixed cases, noise-free).
_SINGLE_RUN_ONLY = ("plot", "noise", "duration", "disturbance", "fin_limit")


#: A Dask scheduler address: ``[SCHEME://]HOST:PORT`` (host name, IPv4 or bracketed IPv6).
_SCHEDULER = r"(?:(?:tcp|tls|ucx|ws|wss)://)?(?:[A-Za-z0-9](?:[A-Za-z0-9.-]{0,252})|\[[0-9A-Fa-f:.]+\]):([0-9]{1,5})"
