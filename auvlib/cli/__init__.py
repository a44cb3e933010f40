"""Command-line interface: ``python -m auvlib {design,reproduce,robust,sweep,simulate}``.

``simulate`` runs one depth change of the nonlinear REMUS 100 (:mod:`auvlib.vehicle.remus`) under an
autopilot of :mod:`auvlib.vehicle.autopilot` (``paper``, ``study``, ``pid`` or an exported controller
file) and prints the step metrics (``--json``: one object with the inputs), optionally a
PNG of depth, pitch, fin angle and fin rate (``--plot``).

User input is checked with numpy-only code before python-control, slycot or
cvxpy are imported, so bad input fails in well under two seconds with exit
code 2 and one line on stderr naming the argument (the few checks that need a
design module's own constants, such as the mixed design's pole bound, run
after that import but still before any solver).  Expressions, numbers, the
robustness sample count (estimated time and memory, see
:func:`~auvlib.base.budgets.check_robust_budget`) and file paths are all bounded.

Exit codes
----------
0
    Success; for ``design``, the controller was synthesised and verified.
1
    ``design``: a controller was synthesised but failed verification on the
    exact plant (the report says which check failed, ``"verified": false``).
2
    Bad input, detected before any solver runs: one line
    ``error: NAME: what is wrong`` on stderr, NAME as typed on the command line.
3
    No controller meets the request (e.g. a mixed H2/H∞ ``--gamma-bound``
    below what any stabilising controller achieves): the question is valid
    and this is its answer, one line ``no controller meets the request: ...``
    on stderr.
4
    Internal error (a bug in auvlib): one line ``internal error: ...`` on
    stderr; set ``AUVLIB_TRACEBACK=1`` in the environment to see the
    traceback.
130
    Interrupted (Ctrl-C): one line ``interrupted`` on stderr.
141
    The reader closed standard output early (``... | head -1``): the rest of
    the output is dropped silently, and the status is 128 + SIGPIPE as for
    coreutils, so ``set -o pipefail`` scripts see that the output was cut.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

from ..base.errors import AuvlibInputError, ParameterError
from .checks import (
    SIM_MAX_DURATION,
    SIM_MAX_MOMENT,
    SIM_MAX_NOISE,
    SIM_MAX_STEP,
    SIM_SPEED,
    _check_box_args,
    _check_design_args,
    _check_mixed_pole_bound,
    _check_robust_args,
    _check_simulate_args,
    _check_sweep_args,
)
from .summaries import _fmt, _json_safe, _num, _print_summary, design_summary, simulate_summary

CONVENTION = "u = K e with e = r - z: depth reference minus measured depth (m) in, stern-plane angle (rad) out"

EXIT_OK = 0
EXIT_NOT_VERIFIED = 1
EXIT_BAD_INPUT = 2
EXIT_NO_CONTROLLER = 3
EXIT_INTERNAL = 4
EXIT_INTERRUPTED = 130
EXIT_BROKEN_PIPE = 141

#: Every exit status :func:`main` can return.
EXIT_CODES = (
    EXIT_OK,
    EXIT_NOT_VERIFIED,
    EXIT_BAD_INPUT,
    EXIT_NO_CONTROLLER,
    EXIT_INTERNAL,
    EXIT_INTERRUPTED,
    EXIT_BROKEN_PIPE,
)

EPILOG = """exit codes:
  0    success (design: synthesised and verified)
  1    design: synthesised but not verified on the exact plant (simulate: never)
  2    bad input: one line "error: NAME: what is wrong" on stderr, before any solver runs
  3    no controller meets the request (e.g. --gamma-bound below the achievable level)
  4    internal error (a bug; AUVLIB_TRACEBACK=1 shows the traceback)
  130  interrupted (Ctrl-C)
  141  standard output closed early (e.g. piped into head); the rest is dropped"""

#: Library argument names that the command line spells with a hyphen.
_OPTION_NAMES = {"hinf_channels": "hinf-channels", "h2_channels": "h2-channels", "gamma_bound": "gamma-bound"}


class _Parser(argparse.ArgumentParser):
    def __init__(self, *args, **kwargs):
        kwargs.setdefault("epilog", EPILOG)
        kwargs.setdefault("formatter_class", argparse.RawDescriptionHelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message):
        message = message.replace("\n", " ")
        if len(message) > 200:
            # argparse quotes the whole value ("invalid choice: '…' (choose from ...)"): keep the line short
            head, sep, tail = message.rpartition(" (choose from ")
            message = f"{head[:120]}…{sep}{tail}" if sep else f"{message[:200]}…"
        raise ParameterError(message)


def _add_design(sub) -> None:
    """``design``: one H∞, H2 or mixed H2/H∞ design (eq. 17–18) and its verification."""
    d = sub.add_parser("design", help="synthesise and verify a depth controller")
    d.add_argument("--method", choices=("hinf", "h2", "mixed"), default="hinf")
    d.add_argument("--speed", default=None, help="forward speed U in m/s, 0 < U <= 20 (default 1, eq. 11)")
    for w in ("W1", "W2", "W3"):
        d.add_argument(f"--{w}", default=None, metavar="EXPR", help=f"{w} as an expression in s (default eq. 18)")
    d.add_argument("--weights", default=None, metavar="FILE", help='JSON file {"W1": "...", "W2": ..., "W3": ...}')
    d.add_argument("--backoff", default=None, help="gamma = backoff * gamma_opt, 1 to 1e6 (H-inf only; default 1.005)")
    d.add_argument(
        "--shift", default=None, help="jw-axis shift epsilon in rad/s for synthesis, 1e-8 to 1 (default 1e-4)"
    )
    d.add_argument("--hinf-channels", default="z1,z2,z3", help="mixed: outputs of the H-inf channel")
    d.add_argument("--h2-channels", default="z1,z2,z3", help="mixed: outputs of the H2 channel")
    d.add_argument("--objective", choices=("weighted", "min-h2"), default="weighted", help="mixed: objective")
    d.add_argument("--alpha", default="1", help="mixed, weighted: weight on gamma^2, 0 to 1e3")
    d.add_argument("--beta", default="1", help="mixed, weighted: weight on nu^2 (H2), 0 to 1e3")
    d.add_argument("--gamma-bound", default=None, help="mixed, min-h2: bound on the H-inf channel, at most 1e6")
    d.add_argument("--json", action="store_true", help="print one JSON object")
    d.add_argument("--export", default=None, metavar="FILE", help="write the controller as JSON {A, B, C, D}")


def _add_reproduce(sub) -> None:
    """``reproduce``: the reproduction table."""
    r = sub.add_parser("reproduce", help="the reproduction table: paper value vs reproduced")
    r.add_argument("--json", action="store_true")


def _add_robust(sub) -> None:
    """``robust``: the Monte Carlo and margins over the Section 6 box."""
    b = sub.add_parser("robust", help="robustness under the parametric uncertainty of Section 6")
    b.add_argument("--method", choices=("hinf", "h2", "mixed"), default="hinf")
    b.add_argument("--samples", default="2000", help="number of Monte Carlo samples")
    b.add_argument("--seed", default=None, help="random seed (default from data/model.json)")
    b.add_argument(
        "--force",
        action="store_true",
        help="run even if the estimated time exceeds 10 min or the memory half the RAM",
    )
    b.add_argument("--json", action="store_true")


def _add_sweep(sub) -> None:
    """``sweep``: verified H∞ designs over a grid of weights and speeds."""
    w = sub.add_parser("sweep", help="many verified H-inf designs over a grid of weights (the design space)")
    w.add_argument("--W1-scale", dest="W1_scale", default="1", metavar="LO:HI:N[:log]", help="factor on W1")
    w.add_argument("--W2", default=None, metavar="LO:HI:N[:log]", help="the constant W2 (default: eq. 18's)")
    w.add_argument("--W3-scale", dest="W3_scale", default="1", metavar="LO:HI:N[:log]", help="factor on W3")
    w.add_argument("--speed", default=None, metavar="LO:HI:N[:log]", help="forward speed U in m/s (default 1)")
    w.add_argument("--weights", default=None, metavar="FILE", help="W1 and W3 to scale, as for design --weights")
    w.add_argument("--workers", default=None, help="local processes (default: the machine's cores)")
    w.add_argument("--scheduler", default=None, metavar="ADDRESS", help="run on a Dask cluster (tcp://host:port)")
    w.add_argument("--out", default=None, metavar="FILE.csv", help="write the table as CSV")
    w.add_argument("--json", action="store_true", help="print the rows as a JSON list of objects")


def _add_simulate(sub) -> None:
    """``simulate``: a depth change of the nonlinear REMUS 100, or the Monte Carlo over its box."""
    m = sub.add_parser("simulate", help="a depth change of the nonlinear REMUS 100 under an autopilot")
    m.add_argument(
        "--autopilot",
        default="study",
        metavar="KIND",
        help="paper, study, robust, pid, or a controller file from design --export (default study)",
    )
    m.add_argument(
        "--speed",
        default=None,
        help=f"forward speed U in m/s, {SIM_SPEED[0]:g} to {SIM_SPEED[1]:g} (default 1; with --samples: "
        "every speed of data/remus_box.json)",
    )
    m.add_argument(
        "--step",
        default=None,
        help=f"depth change in m, positive = deeper, |step| <= {SIM_MAX_STEP:g} (default 10; with --samples: "
        "every step of data/remus_box.json)",
    )
    m.add_argument("--fin-limit", dest="fin_limit", default="15", help="stern-plane limit in degrees, 0 < limit <= 45")
    m.add_argument(
        "--disturbance", default="0", help=f"constant pitch moment in N m from t = 0, |M| <= {SIM_MAX_MOMENT:g}"
    )
    m.add_argument("--noise", default="0", help=f"depth-sensor noise standard deviation in m, 0 to {SIM_MAX_NOISE:g}")
    m.add_argument("--duration", default="300", help=f"run length in s, 0 < duration <= {SIM_MAX_DURATION:g}")
    m.add_argument(
        "--seed", default=None, help="noise seed (whole number >= 0, default 0); with --samples: the box draw's seed"
    )
    m.add_argument("--json", action="store_true", help="print one JSON object")
    m.add_argument("--plot", default=None, metavar="FILE.png", help="write depth, pitch, fin and fin rate as a PNG")
    m.add_argument(
        "--samples",
        default=None,
        help="Monte Carlo over the REMUS coefficient box (data/remus_box.json): this many random samples "
        "plus the 512 corners, for the autopilot and the PID baseline; prints the fractions meeting each "
        "requirement and the worst cases (--seed: the draw's seed, default the box's)",
    )
    m.add_argument("--workers", default=None, help="with --samples: local processes (default 1)")
    m.add_argument(
        "--scheduler", default=None, metavar="ADDRESS", help="with --samples: a Dask cluster (tcp://host:port)"
    )
    m.add_argument("--force", action="store_true", help="with --samples: run even if the estimate exceeds 10 min")


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``python -m auvlib``: design, reproduce, robust, sweep and simulate."""
    p = _Parser(prog="python -m auvlib", description="AUV depth-control study (Nag, Patel, Kishore, Akbar).")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _add_design(sub)
    _add_reproduce(sub)
    _add_robust(sub)
    _add_sweep(sub)
    _add_simulate(sub)
    return p


def _run_box(a) -> int:
    args = _check_box_args(a)
    from tqdm import tqdm

    from ..study.box_study import requirement_outcomes, run_box_montecarlo
    from ..study.box_verdicts import box_json

    with tqdm(total=1, file=sys.stderr, unit="run", disable=not sys.stderr.isatty(), leave=False) as bar:

        def progress(done, total):
            bar.total = total
            bar.update(done - bar.n)

        runs = run_box_montecarlo(
            samples=args["samples"],
            seed=args["seed"],
            kinds=tuple(args["kinds"]),
            speeds=args["speeds"],
            steps=args["steps"],
            workers=args["workers"],
            scheduler=a.scheduler,
            progress=progress,
        )
    summary = box_json(requirement_outcomes(runs), args)
    if a.json:
        print(json.dumps(_json_safe(summary), indent=1, allow_nan=False))
    else:
        for row in summary["cases"]:
            head = f"{row['autopilot']:6s} {row['step_m']:g} m at {row['speed_m_s']:g} m/s"
            print(f"{head:24s} all met {100 * row['fractions']['all']:.1f} %  corners failing {row['corners_failing']}")
    return EXIT_OK


def _run_simulate(a) -> int:
    if a.samples is not None:
        return _run_box(a)
    args = _check_simulate_args(a)
    from ..book.vehicle_figures import plot_runs
    from ..vehicle.autopilot import make_autopilot
    from ..vehicle.depth_run import simulate_depth_change, step_metrics
    from ..vehicle.remus import Remus100

    veh = Remus100(speed=args["speed"], fin_limit_deg=args["fin_limit_deg"])
    ap = make_autopilot(
        args["autopilot"], speed=args["speed"], fin_limit_deg=args["fin_limit_deg"], fin_rate_deg_s=veh.fin_rate_deg_s
    )
    res = simulate_depth_change(
        ap,
        vehicle=veh,
        step=args["step"],
        duration=args["duration"],
        disturbance=args["disturbance"],
        noise_depth_sd=args["noise_depth_sd"],
        seed=args["seed"],
    )
    summary = simulate_summary(args, step_metrics(res), ap.describe())
    if summary.get("within_specified_speed_range") is False:
        lo, hi = summary["specified_speed_range_m_s"]
        print(
            f"warning: speed: {args['speed']:g} m/s is outside {lo:g}-{hi:g} m/s, the range in which the study "
            "autopilot meets its specification on the nonlinear model ('verified' is false)",
            file=sys.stderr,
        )
    if a.plot:
        try:
            plot_runs({str(args["autopilot"]): res}, a.plot)
        except OSError as e:  # checked before the run, but the file system may have changed since
            raise ParameterError(f"plot: cannot write {a.plot!r}: {e.strerror or e}") from None
    if a.json:
        print(json.dumps(_json_safe(summary), indent=1, allow_nan=False))
    else:
        for k, v in summary.items():
            if k != "autopilot_details":
                print(f"{k:24s} {_fmt(v)}")
    return EXIT_OK


def export_controller(design, path) -> None:
    """Write the controller to ``path`` as JSON with nested-list matrices."""
    import numpy as np

    K = design.K
    data = {m: np.asarray(getattr(K, m), float).tolist() for m in ("A", "B", "C", "D")}
    data["convention"] = CONVENTION
    data["method"] = design.method
    data["gamma"] = _num(design.gamma)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1)


def _run_design(a) -> int:
    speed, backoff, shift, exprs, mixed = _check_design_args(a)
    from ..base.model import depth_plant
    from ..base.params import design_speed
    from ..control.plant import DEFAULT_SHIFT
    from ..control.synthesis import DEFAULT_BACKOFF, h2_design, hinf_design
    from ..control.weights import make_weights

    U = design_speed() if speed is None else speed
    G = depth_plant(speed=U)
    W = make_weights(**exprs, plant_relative_degree=3)
    eps = DEFAULT_SHIFT if shift is None else shift
    if a.method == "hinf":
        design = hinf_design(G, W, backoff=DEFAULT_BACKOFF if backoff is None else backoff, shift=eps)
    elif a.method == "h2":
        design = h2_design(G, W, shift=eps)
    else:
        from ..control.lmi import DEFAULT_POLE_BOUND
        from ..control.mixed import mixed_design

        _check_mixed_pole_bound(exprs["W1"], DEFAULT_POLE_BOUND)
        design = mixed_design(G, W, shift=eps, **mixed)
    summary = design_summary(design, U)
    if a.export:
        try:
            export_controller(design, a.export)
        except OSError as e:  # checked before the synthesis, but the file system may have changed since
            raise ParameterError(f"export: cannot write {a.export!r}: {e.strerror or e}") from None
    if a.json:
        print(json.dumps(_json_safe(summary), indent=1, allow_nan=False))
    else:
        _print_summary(summary)
    return EXIT_OK if summary["verified"] else EXIT_NOT_VERIFIED


def _run_reproduce(a) -> int:
    from ..study.report_data import reproduction_table
    from ..study.study import paper_parameters

    df = reproduction_table(paper_parameters())
    if a.json:
        print(df.to_json(orient="records", indent=1))
    else:
        import pandas as pd

        with pd.option_context("display.max_colwidth", 60, "display.width", 200):
            print(df.drop(columns=["explanation"]).to_string(index=False))
    return EXIT_OK


def _progress_bar(total: int):
    """A tqdm bar on stderr, drawn only when stderr is a terminal (disabled otherwise: logs stay clean)."""
    from tqdm import tqdm

    # robust_report counts its later stages (vertices, optimisation, margin) in sample-sized shares
    return tqdm(total=total, file=sys.stderr, unit="sample", disable=not sys.stderr.isatty(), leave=False)


def _run_robust(a) -> int:
    n, seed = _check_robust_args(a)
    from ..control.synthesis import h2_design, hinf_design
    from ..uncertain.robust import robust_report

    if a.method == "hinf":
        design = hinf_design()
    elif a.method == "h2":
        design = h2_design()
    else:
        from ..control.mixed import mixed_design

        design = mixed_design()
    with _progress_bar(n) as bar:

        def progress(done, total):
            bar.total = total
            bar.update(done - bar.n)

        rep = robust_report(design, samples=n, seed=seed, progress=None if bar.disable else progress)
    if a.json:
        print(json.dumps(_json_safe(rep), indent=1, allow_nan=False))
    else:
        for k, v in rep.items():
            print(f"{k:32s} {v}")
    return EXIT_OK


def _one_line(e: BaseException) -> str:
    """The exception's message on one line, with library argument names spelled as on the command line."""
    msg = " ".join(str(e).split()) or type(e).__name__
    name, sep, rest = msg.partition(":")
    if sep and name in _OPTION_NAMES:
        msg = _OPTION_NAMES[name] + sep + rest
    return msg


def _no_controller_error(e: BaseException) -> bool:
    """True for the synthesis modules' "no admissible controller" errors (only if those modules were loaded)."""
    syn = sys.modules.get("auvlib.control.synthesis")
    return syn is not None and isinstance(e, syn.SynthesisError)


def _silence_stdout() -> None:
    """Point the stdout file descriptor at /dev/null so that the interpreter's final flush cannot fail again."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):
        return  # not a real file (captured in tests): nothing will be flushed to a pipe
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def _run_sweep(a) -> int:
    points, base, workers = _check_sweep_args(a)
    from tqdm import tqdm

    from ..study.sweep import run_sweep

    with tqdm(total=len(points), file=sys.stderr, unit="design", disable=not sys.stderr.isatty(), leave=False) as bar:
        df = run_sweep(
            points, base, workers=workers, scheduler=a.scheduler, progress=lambda d, t: bar.update(d - bar.n)
        )
    if a.out:
        df.to_csv(a.out, index=False)
    if a.json:
        print(json.dumps(_json_safe(df.to_dict(orient="records")), indent=1, allow_nan=False))
    elif not a.out:
        print(df.drop(columns=["W1"]).to_string(index=False))
    ok = int(df["verified"].sum())
    print(f"{ok} of {len(df)} designs verified", file=sys.stderr)
    return EXIT_OK


def _dispatch(argv) -> int:
    try:
        a = build_parser().parse_args(argv)
    except SystemExit as e:  # --help: argparse has printed it and exits 0
        return e.code if isinstance(e.code, int) else EXIT_OK
    if a.command == "design":
        return _run_design(a)
    if a.command == "reproduce":
        return _run_reproduce(a)
    if a.command == "sweep":
        return _run_sweep(a)
    if a.command == "simulate":
        return _run_simulate(a)
    return _run_robust(a)


def main(argv=None) -> int:
    """Entry point; returns the process exit code (see the module docstring and :data:`EXIT_CODES`).

    Every outcome is one of the documented codes with at most one line on
    stderr: no traceback reaches the user (``AUVLIB_TRACEBACK=1`` re-raises
    unexpected exceptions, for debugging).
    """
    try:
        code = _dispatch(argv)
        sys.stdout.flush()  # here, not at interpreter exit, so that a closed pipe is caught below
        return code
    except BrokenPipeError:
        _silence_stdout()
        return EXIT_BROKEN_PIPE
    except AuvlibInputError as e:
        print(f"error: {_one_line(e)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except (SystemExit, GeneratorExit):
        raise
    except BaseException as e:  # BaseException: a Rust panic in a solver arrives as pyo3's PanicException
        if _no_controller_error(e):
            print(f"no controller meets the request: {_one_line(e)}", file=sys.stderr)
            return EXIT_NO_CONTROLLER
        if os.environ.get("AUVLIB_TRACEBACK"):
            raise
        why = f"{type(e).__name__}: {_one_line(e)[:200]}"
        print(f"internal error: {why} (a bug in auvlib; AUVLIB_TRACEBACK=1 shows where)", file=sys.stderr)
        return EXIT_INTERNAL
