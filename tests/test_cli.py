"""The command-line contract: JSON fields, export, and the bad-input table."""

import json
import shlex
import subprocess
import sys
import time

import numpy as np
import pytest

#: A refusal that takes longer is a hang: the bound is not a speed test (python's start-up and
#: imports take seconds on a loaded machine); that no solver runs is checked in-process below.
HANG_S = 20.0


def run(*args, timeout=120):
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "auvlib", *args], capture_output=True, text=True, timeout=timeout)
    return p, time.perf_counter() - t0


def test_design_json(paper):
    p, _ = run("design", "--json")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    for key in (
        "gamma_opt",
        "gamma",
        "controller_order",
        "closed_loop_stable",
        "hinf_norm",
        "sensitivity_peak",
        "sensitivity_peak_frequency",
        "h2_norm",
    ):
        assert key in out
    assert out["closed_loop_stable"] is True and out["verified"] is True
    assert (out["stability"], out["norm_check"], out["verification"]) == ("yes", "yes", "verified")
    from auvlib.control.synthesis import GAMMA_OPT_ACCURACY, hinf_design

    assert out["gamma_opt"] == pytest.approx(hinf_design().gamma_opt, rel=GAMMA_OPT_ACCURACY)
    assert abs(out["gamma"] / paper["hinf_gamma"] - 1) < 5e-3
    assert out["hinf_norm"] <= out["gamma"] * (1 + 1e-3)


def test_design_h2_json(paper):
    p, _ = run("design", "--method", "h2", "--json")
    out = json.loads(p.stdout)
    assert abs(out["h2_norm"] / paper["h2_norm"] - 1) < 5e-3 and out["closed_loop_stable"]


def test_changed_weights_change_gamma_consistently():
    from auvlib.control.synthesis import hinf_design
    from auvlib.control.weights import make_weights

    p, _ = run("design", "--W2", "0.01", "--speed", "2", "--json")
    out = json.loads(p.stdout)
    from auvlib.base.model import depth_plant

    d = hinf_design(depth_plant(speed=2.0), make_weights(W2="0.01"))
    assert out["gamma_opt"] == pytest.approx(d.gamma_opt, rel=1e-9)
    assert out["weights"]["W2"] == "0.01"


def test_weights_file_and_export(tmp_path):
    wf = tmp_path / "w.json"
    wf.write_text(json.dumps({"W1": "40/(s^2+4*s+3)", "W2": 0.01}))
    ex = tmp_path / "K.json"
    p, _ = run("design", "--weights", str(wf), "--export", str(ex), "--json")
    assert p.returncode == 0, p.stderr
    K = json.loads(ex.read_text())
    A, B, C, D = (np.array(K[m]) for m in "ABCD")
    assert A.shape == (5, 5) and B.shape == (5, 1) and C.shape == (1, 5) and D.shape == (1, 1)
    assert "e = r - z" in K["convention"]
    # the exported controller stabilises the exact plant (checked from the file alone)
    import control as ct

    from auvlib.base.model import depth_plant
    from auvlib.control.loops import loop_functions

    assert loop_functions(depth_plant(), ct.ss(A, B, C, D)).stable


BAD = [
    (["--W1", "s^3/(s+1)"], "W1", "proper"),
    (["--W2", "(s^2+1)/(s+1)"], "W2", "proper"),
    (["--W2", "0"], "W2", "nonzero"),
    (["--W2", "1/(s+1)"], "W2", "high-frequency gain"),
    (["--W1", "1/s"], "W1", "jω-axis"),
    (["--W1", "1/(s^2+1)"], "W1", "jω-axis"),
    (["--W3", "(s+1)/(s-2)"], "W3", "right half plane"),
    (["--W1", "40/(s^2+"], "W1", "cannot parse"),
    (["--W1", "sin(s)"], "W1", "cannot parse"),
    (["--W1", "__import__('os').system('echo hacked')"], "W1", "cannot parse"),
    (["--W3", "exec('1')"], "W3", "cannot parse"),
    (["--W1", "nan"], "W1", "finite"),
    (["--W2", "inf"], "W2", "finite"),
    (["--W1", "1e999/(s+1)"], "W1", "finite"),
    (["--speed", "0"], "speed", "positive"),
    (["--speed", "-1.5"], "speed", "positive"),
    (["--speed", "nan"], "speed", "finite"),
    (["--speed", "fast"], "speed", "m/s"),
    (["--backoff", "0.99"], "backoff", ">= 1"),
    (["--backoff", "inf"], "backoff", "finite"),
    (["--weights", "/does/not/exist.json"], "weights", "does not exist"),
    (["--W3", "s^5"], "W3", "improper"),
    (["--shift", "-1"], "shift", "positive"),
]


@pytest.mark.parametrize("args, name, fragment", BAD, ids=[" ".join(a) for a, _, _ in BAD])
def test_bad_input(args, name, fragment):
    p, dt = run("design", *args)
    assert p.returncode == 2
    assert p.stdout == ""
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert lines[0].startswith(f"error: {name}:") and fragment in lines[0]
    assert "Traceback" not in p.stderr
    assert dt < HANG_S


@pytest.mark.parametrize("args, name, fragment", BAD, ids=[" ".join(a) for a, _, _ in BAD])
def test_bad_input_is_refused_before_any_solver(no_solver, capsys, args, name, fragment):
    from auvlib import cli

    code = cli.main(["design", *args])
    err = capsys.readouterr().err
    assert code == cli.EXIT_BAD_INPUT and err.startswith(f"error: {name}:") and fragment in err, err


@pytest.mark.parametrize(
    "content, fragment",
    [
        ("{not json", "not valid JSON"),
        ("[1, 2]", "JSON object"),
        ('{"W4": "1"}', "unknown keys"),
        ('{"W1": [1, 2]}', "expression string"),
        ('{"W1": "40/(s^2+"}', "cannot parse"),
    ],
)
def test_bad_weights_file(tmp_path, content, fragment):
    f = tmp_path / "w.json"
    f.write_text(content)
    p, dt = run("design", "--weights", str(f))
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1
    assert fragment in p.stderr and dt < HANG_S


def test_library_raises_value_errors_with_same_messages():
    from auvlib.base.errors import AuvlibInputError
    from auvlib.control.synthesis import hinf_design
    from auvlib.control.weights import make_weights

    with pytest.raises(ValueError, match="^W2: must be nonzero"):
        make_weights(W2="0")
    with pytest.raises(AuvlibInputError, match="^backoff:"):
        hinf_design(backoff=0.5)


def test_discrete_plant_rejected():
    import control as ct

    from auvlib.base.errors import PlantError
    from auvlib.control.synthesis import hinf_design

    with pytest.raises(PlantError, match="^plant: must be continuous-time"):
        hinf_design(ct.tf([1], [1, 0.5], 0.1))


def test_reproduce_json():
    p, _ = run("reproduce", "--json")
    rows = json.loads(p.stdout)
    keys = {r["key"] for r in rows}
    assert {"hinf_gamma", "h2_norm", "sensitivity_peak_frequency"} <= keys
    assert all(r["status"] in ("reproduced", "explained", "not reproduced") for r in rows)


def _strict_json(text):
    def bad(c):
        raise ValueError(f"non-standard JSON constant {c}")

    return json.loads(text, parse_constant=bad)


def test_robust_json_all_stable_and_consistent_worst_case():
    p, _ = run("robust", "--samples", "2000", "--json", timeout=300)
    assert p.returncode == 0, p.stderr
    out = _strict_json(p.stdout)
    for key in (
        "samples",
        "stable_fraction",
        "worst_sensitivity_peak",
        "worst_sensitivity_frequency",
        "worst_parameters",
        "robust_stability_margin",
    ):
        assert key in out
    assert out["samples"] == 2000 and out["stable_fraction"] == 1.0
    # sampling can only find less than the optimised worst case, and not much less
    opt = out["optimised_worst_sensitivity_peak"]
    assert out["worst_sensitivity_peak"] <= opt * (1 + 1e-9)
    assert out["worst_sensitivity_peak"] >= 0.95 * opt
    assert out["robust_stability_margin"] > 1.0  # the paper's box is inside the guaranteed region


def test_design_mixed_json():
    p, _ = run(
        "design",
        "--method",
        "mixed",
        "--hinf-channels",
        "z2,z3",
        "--h2-channels",
        "z1",
        "--objective",
        "min-h2",
        "--gamma-bound",
        "1.8",
        "--json",
        timeout=300,
    )
    assert p.returncode == 0, p.stderr
    out = _strict_json(p.stdout)
    assert out["method"] == "mixed" and out["closed_loop_stable"] is True
    m = out["mixed"]
    assert m["hinf_channels"] == ["z2", "z3"] and m["h2_channels"] == ["z1"]
    # the recomputed channel norms lie within the LMI bounds
    assert m["hinf_norm"] <= 1.8 * (1 + 1e-3) and m["h2_norm"] <= m["h2_bound"] * (1 + 1e-3)


@pytest.mark.parametrize(
    "args, name",
    [
        (["robust", "--samples", "0"], "samples"),
        (["robust", "--samples", "many"], "samples"),
        (["robust", "--seed", "-3"], "seed"),
        (["design", "--method", "mixed", "--hinf-channels", "z4"], "hinf-channels"),
        (["design", "--method", "mixed", "--objective", "min-h2"], "gamma-bound"),
        (["design", "--method", "mixed", "--alpha", "-1"], "alpha"),
        (["design", "--method", "h2", "--backoff", "1.1"], "backoff"),
    ],
)
def test_bad_input_other_commands(args, name):
    p, dt = run(*args)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1
    assert p.stderr.startswith(f"error: {name}:") and dt < HANG_S


# --------------------------------------------------------------------------- exit codes, pipes, limits


def in_process(capsys, *argv):
    """``auvlib.cli.main(argv)`` in this process: (exit code, stdout, stderr)."""
    from auvlib.cli import main

    capsys.readouterr()
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_piped_into_head_exits_quietly():
    cmd = f"{shlex.quote(sys.executable)} -m auvlib design --json | head -1"
    p = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True, timeout=120)
    assert p.stdout.strip() == "{"
    assert "Traceback" not in p.stderr and "BrokenPipeError" not in p.stderr and p.stderr == ""


def test_closed_stdout_gives_status_141():
    # the reader is gone before the report is written, so the write always fails
    cmd = f"{shlex.quote(sys.executable)} -m auvlib design --json | true; echo ${{PIPESTATUS[0]}}"
    p = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True, timeout=120)
    from auvlib.cli import EXIT_BROKEN_PIPE

    assert p.stdout.strip() == str(EXIT_BROKEN_PIPE)
    assert p.stderr == ""


def test_summary_rounds_the_sensitivity_row(capsys):
    code, out, _ = in_process(capsys, "design", "--json")
    s = json.loads(out)
    assert code == 0
    code, out, _ = in_process(capsys, "design")
    row = next(line for line in out.splitlines() if line.startswith("||S||_inf"))
    value = row[len("||S||_inf") :].strip()
    assert value == f"{s['sensitivity_peak']:.5g} at {s['sensitivity_peak_frequency']:.5g} rad/s"
    assert repr(s["sensitivity_peak"]) not in out and "None" not in out


def test_summary_rows_for_unstable_and_infinite_frequency():
    from auvlib.cli.summaries import _sensitivity_row

    assert _sensitivity_row({"sensitivity_peak": None, "sensitivity_peak_frequency": None}).startswith("inf")
    assert _sensitivity_row({"sensitivity_peak": 1.23456789, "sensitivity_peak_frequency": None}) == (
        f"{1.23456789:.5g} at inf rad/s"
    )


def _one_error_line(p, name, fragment=""):
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert lines[0].startswith(f"error: {name}:") and fragment in lines[0], lines[0]
    assert "Traceback" not in p.stderr and p.stdout == ""


@pytest.mark.parametrize(
    "expr, fragment",
    [
        ("(" * 5000 + "s+1" + ")" * 5000, "characters long"),
        ("(" * 150 + "s+1" + ")" * 150, "nested more than"),
        ("(((s^20)^20)^20)^20", "degree"),
    ],
    ids=["5000 deep", "150 deep", "degree bomb"],
)
def test_expression_limits(expr, fragment):
    p, dt = run("design", "--W1", expr)
    assert p.returncode == 2 and dt < HANG_S
    _one_error_line(p, "W1", fragment)


def test_expression_limits_leave_ordinary_expressions():
    from auvlib.control.expr import MAX_DEGREE, MAX_NESTING, parse_rational

    deep = "(" * MAX_NESTING + "s+1" + ")" * MAX_NESTING
    assert np.array_equal(parse_rational(deep)[0], parse_rational("s+1")[0])
    # a long chain of signs is a loop, not a recursion
    assert np.array_equal(parse_rational("-" * 1999 + "s")[0], parse_rational("-s")[0])
    assert len(parse_rational(f"(s+1)^{MAX_DEGREE}")[0]) == MAX_DEGREE + 1


def test_infeasible_gamma_bound_is_an_answer_not_a_crash():
    from auvlib.cli import EXIT_NO_CONTROLLER

    p, _ = run("design", "--method", "mixed", "--objective", "min-h2", "--gamma-bound", "0.01", timeout=300)
    assert p.returncode == EXIT_NO_CONTROLLER and p.stdout == ""
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("no controller meets the request: gamma-bound:"), p.stderr


@pytest.mark.parametrize("speed", ["1e300", "1e6", "20.5"])
def test_absurd_speed_rejected(speed):
    p, dt = run("design", "--speed", speed)
    assert p.returncode == 2 and dt < HANG_S
    _one_error_line(p, "speed", "at most")


def test_speed_bound_is_inclusive():
    from auvlib.base.errors import ParameterError
    from auvlib.base.validate import MAX_SPEED, check_speed

    assert check_speed(MAX_SPEED) == MAX_SPEED
    with pytest.raises(ParameterError, match="^speed: must be at most"):
        check_speed(np.nextafter(MAX_SPEED, np.inf))


@pytest.mark.parametrize(
    "args, name, fragment",
    [
        (["design", "--backoff", "1e300"], "backoff", "at most"),
        (["design", "--shift", "1e300"], "shift", "between"),
        (["design", "--shift", "1e-300"], "shift", "between"),
        (["design", "--W3", "1e300*s^3"], "W3", "overflow"),
        (["design", "--W1", "1e300*1e300/(s+1)"], "W1", "finite"),
        (["design", "--method", "mixed", "--gamma-bound", "1e10"], "gamma-bound", "at most"),
        (["design", "--method", "mixed", "--alpha", "1e6"], "alpha", "at most"),
        (["design", "--method", "mixed", "--beta", "1e6"], "beta", "at most"),
        (["design", "--export", "/does/not/exist/K.json"], "export", "does not exist"),
        (["design", "--export", "."], "export", "directory"),
        (["design", "--export", "K\x00.json"], "export", "NUL"),
        (["design", "--speed", str(10**400)], "speed", "finite"),
        (["robust", "--samples", "9" * 5000], "samples", "whole number"),
        (["robust", "--samples", "100000000"], "samples", "would take about"),
        (["robust", "--samples", str(10**13), "--force"], "samples", "even with --force"),
        (["design", "--bogus"], "unrecognized arguments", "--bogus"),
    ],
)
def test_other_bad_input_in_process(capsys, args, name, fragment):
    code, out, err = in_process(capsys, *args)
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {name}") and fragment in lines[0], err


@pytest.mark.parametrize(
    "content, fragment",
    [
        ('{"W2": 1' + "0" * 5000 + "}", "cannot read"),
        ("[" * 100000 + "]" * 100000, "cannot read"),
        ('{"W2": 1' + "0" * 400 + "}", "too large"),
    ],
    ids=["5000-digit integer", "nested 1e5 deep", "400-digit integer"],
)
def test_weights_file_decoder_limits(capsys, tmp_path, content, fragment):
    f = tmp_path / "w.json"
    f.write_text(content)
    code, out, err = in_process(capsys, "design", "--weights", str(f))
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert err.startswith("error: W2:" if "too large" in fragment else "error: weights:") and fragment in err


def test_robust_budget_estimate():
    from auvlib.base.budgets import (
        ROBUST_MAX_SECONDS,
        ROBUST_SECONDS_PER_SAMPLE,
        check_robust_budget,
        estimate_robust_cost,
    )
    from auvlib.base.errors import ParameterError

    seconds, need = estimate_robust_cost(2000)
    assert seconds < 60 and need < 1e9  # the default run is cheap
    n_slow = int(ROBUST_MAX_SECONDS / ROBUST_SECONDS_PER_SAMPLE) + 1
    with pytest.raises(ParameterError, match="^samples: .* would take about .*--force"):
        check_robust_budget(n_slow, memory=1e15)
    assert check_robust_budget(n_slow, force=True, memory=1e15) == estimate_robust_cost(n_slow)
    # memory: refused above half the RAM without --force, above all of it even with --force
    _, need = estimate_robust_cost(1000)
    with pytest.raises(ParameterError, match="more than half the machine's"):
        check_robust_budget(1000, memory=1.5 * need)
    assert check_robust_budget(1000, force=True, memory=1.5 * need)[1] == need
    with pytest.raises(ParameterError, match="even with --force"):
        check_robust_budget(1000, force=True, memory=0.5 * need)


def test_robust_budget_from_the_command_line_before_synthesis():
    p, dt = run("robust", "--samples", "50000000")
    assert p.returncode == 2 and dt < HANG_S
    _one_error_line(p, "samples", "--force")


def test_exit_codes_documented(capsys):
    import auvlib.cli as cli

    for argv in (["--help"], ["design", "--help"], ["robust", "--help"]):
        code, out, err = in_process(capsys, *argv)
        assert code == 0 and err == ""
        epilog = out[out.index("exit codes:") :]
        for c in cli.EXIT_CODES:
            assert f"\n  {c} " in epilog
    for c in cli.EXIT_CODES:
        assert f"\n{c}\n" in cli.__doc__
    code, out, _ = in_process(capsys, "robust", "--help")
    assert "--force" in out


@pytest.mark.parametrize(
    "exc, code_name, prefix",
    [
        (ZeroDivisionError("boom"), "EXIT_INTERNAL", "internal error: ZeroDivisionError: boom"),
        (KeyboardInterrupt(), "EXIT_INTERRUPTED", "interrupted"),
        (type("PanicException", (BaseException,), {})("rust"), "EXIT_INTERNAL", "internal error: PanicException"),
    ],
)
def test_unexpected_exceptions_give_one_line(capsys, monkeypatch, exc, code_name, prefix):
    import auvlib.cli as cli

    def fail(a):
        raise exc

    monkeypatch.delenv("AUVLIB_TRACEBACK", raising=False)
    monkeypatch.setattr(cli, "_run_reproduce", fail)
    code, out, err = in_process(capsys, "reproduce")
    assert code == getattr(cli, code_name) and out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith(prefix), err


def test_traceback_on_request(capsys, monkeypatch):
    import auvlib.cli as cli

    def fail(a):
        raise ZeroDivisionError("boom")

    monkeypatch.setenv("AUVLIB_TRACEBACK", "1")
    monkeypatch.setattr(cli, "_run_reproduce", fail)
    with pytest.raises(ZeroDivisionError):
        cli.main(["reproduce"])


def test_synthesis_error_is_no_controller(capsys, monkeypatch):
    import auvlib.cli as cli
    from auvlib.control.synthesis import InfeasibleError

    def fail(a):
        raise InfeasibleError("gamma_bound: no controller achieves it")

    monkeypatch.setattr(cli, "_run_design", fail)
    code, out, err = in_process(capsys, "design")
    assert code == cli.EXIT_NO_CONTROLLER and out == ""
    assert err.strip() == "no controller meets the request: gamma-bound: no controller achieves it"


def test_progress_bar_only_on_a_terminal(capsys, monkeypatch):
    import io

    import auvlib.cli as cli

    with cli._progress_bar(10) as bar:  # stderr is captured: not a terminal
        assert bar.disable
    assert capsys.readouterr().err == ""

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    term = Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    with cli._progress_bar(10) as bar:
        assert not bar.disable
        bar.update(10)
        bar.refresh()  # tqdm redraws at most every 0.1 s
        assert "10/10" in term.getvalue()


def test_robust_without_terminal_prints_no_progress(capsys):
    code, out, err = in_process(capsys, "robust", "--samples", "20", "--seed", "3", "--json")
    assert code == 0 and err == ""
    rep = _strict_json(out)
    assert rep["samples"] == 20 and rep["seed"] == 3
