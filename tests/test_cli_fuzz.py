"""Fuzz every command of ``python -m auvlib`` one argument at a time (in-process, hypothesis).

Each test starts from a valid command line (``design``, ``design --method mixed``,
``robust``, ``sweep``, ``simulate``, ``reproduce``) and replaces ONE option by a bad
value: a non-number, a negative number, zero, NaN, inf, a huge number, an empty string, a
malformed expression, a path that does not exist or cannot be written, a malformed file.
Every example must give

* exit code 2, nothing on stdout;
* one short line on stderr, ``error: NAME: ...`` with NAME the fuzzed option as the
  command line spells it (``speed``, ``fin-limit``, ``W1-scale``), or argparse's
  ``error: argument --method: ...`` for a choice;
* no traceback, no SLICOT routine or info code, no numerical warning;
* an answer within :data:`QUICK` seconds.

The solvers, the robustness report, the sweep, the autopilot designs and the vehicle
simulation are replaced by stand-ins that fail if reached (:func:`no_solver`), so a value
that validation lets through is reported as an internal error, not run.  Which values are
bad is decided here, by the documented ranges (``python -m auvlib CMD --help``), not by the
code under test; values whose validity the ranges leave open are not drawn.
:func:`test_valid_designs` runs a few real syntheses with random valid numbers.
"""

import json
import math
import os
import re
import time
import warnings
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import auvlib.cli as cli

FUZZ = settings(
    max_examples=30,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow, HealthCheck.filter_too_much],
)

#: Longest answer (s) to bad input, in-process: validation is numpy-only, no solver runs.
QUICK = 20.0  # a hang, not a speed test: the suite runs beside other work

#: What a solver's failure would print: SLICOT routine names and LAPACK-style info codes.
SOLVER_TEXT = re.compile(r"SLICOT|\bSB\d\d[A-Z]{2}\b|\bTD04AD\b|\bAB\d\d[A-Z]{2}\b|info\s*=\s*-?\d", re.IGNORECASE)

COMMANDS = ("design", "reproduce", "robust", "sweep", "simulate")

#: Strings that number parsers treat specially (Unicode digits, underscores, overflow, NUL, ...).
SPECIAL = [
    "",
    " ",
    "nan",
    "NaN",
    "-nan",
    "inf",
    "-inf",
    "Infinity",
    "1e999",
    "-1e999",
    "1e-400",
    "-0",
    "0",
    "0.0",
    "0x10",
    "1_000",
    "\u0663",  # Arabic-Indic three: float() accepts it
    "\uff11",  # full-width one
    "+1",
    "1.",
    ".5",
    "1e",
    "e1",
    "--",
    "-",
    "True",
    "None",
    "[]",
    "{}",
    "\x00",
    "\n",
    "1\n2",
    " 2 ",
    "1e308",
    "2e308",
    "9" * 5000,
    "1" + "0" * 400,
]

raw_numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(allow_nan=False, allow_infinity=False).map(lambda x: f"{x:g}"),
    st.integers().map(str),
    st.integers(min_value=-(10**400), max_value=10**400).map(str),
    st.sampled_from(SPECIAL),
    st.text(max_size=20),
)


def _as_float(text):
    """``float(text)`` if finite, else None: the parse every numeric option uses."""
    try:
        x = float(text)
    except (ValueError, OverflowError):
        return None
    return x if math.isfinite(x) else None


def _as_int(text):
    try:
        return int(text)
    except ValueError:
        return None


def bad_float(lo, hi, lo_open=False):
    """Strings that are no finite number in [lo, hi] (``(lo, hi]`` with ``lo_open``)."""

    def valid(t):
        x = _as_float(t)
        return x is not None and (lo < x if lo_open else lo <= x) and x <= hi

    return raw_numbers.filter(lambda t: not valid(t))


def bad_int(lo, hi=None):
    """Strings that are no whole number in [lo, hi]."""

    def valid(t):
        n = _as_int(t)
        return n is not None and n >= lo and (hi is None or n <= hi)

    return st.one_of(raw_numbers, st.integers(-(10**30), lo - 1).map(str)).filter(lambda t: not valid(t))


def _maybe_valid_axis(t, lo, hi, lo_open=True):
    """Could ``t`` be an axis LO:HI:N[:log] with every point in (lo, hi)?  (Undecided counts as valid.)"""
    parts = str(t).strip().split(":")
    if len(parts) == 1:
        x = _as_float(parts[0])
        return x is not None and (lo < x if lo_open else lo <= x) and x <= hi
    if len(parts) not in (3, 4) or (len(parts) == 4 and parts[3] != "log"):
        return False
    a, b, n = _as_float(parts[0]), _as_float(parts[1]), _as_int(parts[2])
    if a is None or b is None or n is None or not 1 <= n <= 10_000 or b < a or (n > 1 and a == b):
        return False
    return (lo < a if lo_open else lo <= a) and b <= hi


def bad_axis(lo, hi, lo_open=True):
    """Axes that are malformed or leave (lo, hi]: non-numbers, N out of 1…10 000, HI < LO, ..."""
    part = st.one_of(raw_numbers, st.sampled_from(["1", "2", "0.5", "10"]))
    axes = st.one_of(
        raw_numbers,
        st.tuples(part, part, st.one_of(st.integers(-5, 20_000).map(str), raw_numbers)).map(":".join),
        st.tuples(part, part, st.integers(-5, 20_000).map(str), st.sampled_from(["log", "lin", "", "LOG"])).map(
            ":".join
        ),
        st.sampled_from(["1:2", "1:2:3:log:5", ":", "::", "1::3", "2:1:3", "1:1:2", "0:1:3", "1:2:0", "1:2:10001"]),
    )
    return axes.filter(lambda t: not _maybe_valid_axis(t, lo, hi, lo_open))


# --------------------------------------------------------------------------- expressions

coefficients = st.one_of(
    st.floats(-1e3, 1e3, allow_nan=False).map(lambda x: f"{x:g}"),
    st.sampled_from(["0", "1", "2.5", "1e-3"]),
)
rational = st.recursive(
    st.one_of(st.just("s"), coefficients),
    lambda e: st.one_of(
        st.tuples(e, st.sampled_from("+-*"), e).map(lambda t: f"({t[0]}{t[1]}{t[2]})"),
        st.tuples(e, st.integers(0, 4)).map(lambda t: f"{t[0]}^{t[1]}"),
    ),
    max_leaves=6,
)
#: Ways to make any expression unparseable: unbalanced, an operator left hanging, an unknown
#: name, a division by zero, a coefficient beyond the float range.
CORRUPT = [
    lambda e: f"({e}",
    lambda e: f"{e})",
    lambda e: f"{e}+",
    lambda e: f"*{e}",
    lambda e: f"{e}*x",
    lambda e: f"({e})/0",
    lambda e: f"{e}^",
    lambda e: f"{e}^-1",
    lambda e: f"{e}^0.5",
    lambda e: f"{e}**2**",
    lambda e: f"({e})*1e300*1e300+s",
]
malformed = st.one_of(
    st.tuples(rational, st.sampled_from(CORRUPT)).map(lambda t: t[1](t[0])),
    st.text(min_size=1, max_size=30).filter(lambda t: re.search(r"[^s0-9.eE+\-*/^() ]", t)),
    st.sampled_from(["", " ", "()", "nan", "inf", "-inf", "1e999", "s" * 2001, "(" * 3000 + "s", "1/0", "NaN*s"]),
)
#: Weights that parse but break an assumption of the mixed-sensitivity problem (eq. 17).
BAD_WEIGHT = {
    "W1": ["0", "0*s", "1/s", "1/(s-1)", "s", "s^2/(s+1)", "1/(s^2+1)", "1e300*s/(s+1)", "1e101/(s+1)"],
    "W2": ["0", "1/(s+1)", "s", "1/(s-2)", "1/s", "-0", "1e101"],
    "W3": ["1/s", "1/(s-1)", "s^4", "s^5/(s+1)", "1e300*s^3", "1e101*s"],
}


def bad_weight(name):
    return st.one_of(malformed, st.sampled_from(BAD_WEIGHT[name]))


# --------------------------------------------------------------------------- files and paths

#: A folder that does not exist (two levels, so that ``..`` cannot climb out of it).
MISSING = "/nonexistent-auvlib-fuzz/sub"
#: Paths that cannot be written even by root (os.access says yes to root for them).
UNWRITABLE = ["/proc/version", "/proc/auvlib-fuzz.json", "/sys/auvlib-fuzz.json"]


def bad_output_paths(suffix):
    """Files that cannot be written: in a missing folder, a folder itself, NUL, in /proc or /sys."""
    names = st.text(alphabet=st.characters(blacklist_characters="/\x00"), min_size=1, max_size=20).filter(
        lambda t: t not in (".", "..")
    )
    return st.one_of(
        names.map(lambda t: f"{MISSING}/{t}{suffix}"),
        st.sampled_from(
            ["", " ", ".", "/", "/tmp", f"K\x00{suffix}", MISSING, f"{MISSING}/", *[p + suffix for p in UNWRITABLE]]
        ),
    )


json_values = st.recursive(
    st.none() | st.booleans() | st.floats() | st.integers() | st.text(max_size=20),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=4), inner, max_size=3),
    max_leaves=8,
)


def _not_json(t):
    try:
        json.loads(t)
    except ValueError:
        return True
    return False


#: A weights file that is no weights file: not JSON, not an object, unknown keys, values that are
#: no expressions (a weight that parses but is bad names W1, W2 or W3 itself, not the file).
bad_weight_files = st.one_of(
    st.text(max_size=60).filter(_not_json),
    json_values.filter(lambda v: not isinstance(v, dict)).map(json.dumps),
    st.dictionaries(st.sampled_from(["W4", "w1", "", "W1 "]), st.just("1"), min_size=1, max_size=2).map(json.dumps),
    st.tuples(
        st.sampled_from(["W1", "W2", "W3"]), json_values.filter(lambda v: isinstance(v, (list, dict)) or v in (None,))
    ).map(lambda t: json.dumps({t[0]: t[1]})),
    st.sampled_from([json.dumps({"W1": True}), json.dumps({"W2": False}), '{"W2": 1' + "0" * 5000 + "}"]),
    st.integers(1, 200_000).map(lambda n: "[" * n + "]" * n),
)

#: A controller file that is none: not JSON, no matrices, wrong sizes, not SISO, not finite.
bad_controller_files = st.one_of(
    st.text(max_size=60).filter(_not_json),
    json_values.map(json.dumps).filter(lambda t: not t.startswith("{")),
    st.sampled_from(
        [
            "{}",
            '{"A": [[1]]}',
            '{"A": [[1, 2]], "B": [[1]], "C": [[1]], "D": [[0]]}',
            '{"A": [[-1]], "B": [[1], [1]], "C": [[1]], "D": [[0]]}',
            '{"A": [[-1]], "B": [[1]], "C": [[1], [1]], "D": [[0], [0]]}',
            '{"A": [["x"]], "B": [[1]], "C": [[1]], "D": [[0]]}',
            '{"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[NaN]]}',
            '{"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[Infinity]]}',
            '{"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[0, 0]]}',
            '{"A": [[-1]], "B": [[1]], "C": [[1]], "D": [["0", "x"]]}',
        ]
    ),
)


def _file(tmp_path, content, suffix=".json"):
    """A fresh file with ``content`` (each example its own, so none sees another's)."""
    fd, name = __import__("tempfile").mkstemp(suffix=suffix, dir=tmp_path)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(content)
    return name


# --------------------------------------------------------------------------- fixtures and the contract


def run(capsys, argv):
    """Run the CLI in-process: (exit code, stdout, stderr, seconds, numerical warnings)."""
    capsys.readouterr()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        t0 = time.perf_counter()
        code = cli.main(list(argv))
        dt = time.perf_counter() - t0
    out, err = capsys.readouterr()
    return code, out, err, dt, [str(w.message) for w in caught if issubclass(w.category, RuntimeWarning)]


def assert_refused(capsys, argv, option, name=None):
    """The contract for bad input: exit 2, one short line naming ``option``, fast, no solver text."""
    code, out, err, dt, numeric = run(capsys, argv)
    shown = f"argv={argv!r}\nexit={code}\nstdout={out[-300:]!r}\nstderr={err[-1000:]!r}"
    assert code == cli.EXIT_BAD_INPUT, shown
    assert out == "", shown
    lines = err.splitlines()
    assert len(lines) == 1 and len(lines[0]) <= 300, shown
    name = option.lstrip("-") if name is None else name
    assert lines[0].startswith(f"error: {name}: ") or lines[0].startswith(f"error: argument {option}: "), shown
    assert "Traceback" not in err and not SOLVER_TEXT.search(err), shown
    assert dt < QUICK, f"{shown}\n{dt:.2f} s"
    assert not numeric, f"{shown}\nwarnings={numeric}"  # on a terminal they would be more lines


def argv_with(base, option, value):
    """``base`` with ``option=value`` last (the ``=`` form, so that a value like ``-inf`` stays a value)."""
    return [*base, f"{option}={value}"]


# --------------------------------------------------------------------------- the options, one at a time

DESIGN = ["design"]
MIXED = ["design", "--method=mixed"]
MIN_H2 = ["design", "--method=mixed", "--objective=min-h2", "--gamma-bound=10"]
ROBUST = ["robust"]
SWEEP = ["sweep"]
SIMULATE = ["simulate"]
BOX = ["simulate", "--samples=2", "--autopilot=pid", "--speed=2.5", "--step=1"]

CHANNELS_OK, CHANNELS_BAD = ["z1", "z2", "z3", " z1 ", "z3 "], ["z4", "Z1", "z", "x", "1", "z1 z2", "z0", "\x00"]


def _bad_channels(entries):
    names = [e.strip() for e in entries if e.strip()]
    return any(n not in ("z1", "z2", "z3") for n in names) or len(set(names)) != len(names)


channels = (
    st.lists(st.sampled_from(CHANNELS_OK + CHANNELS_BAD + [""]), min_size=1, max_size=5)
    .filter(_bad_channels)
    .map(",".join)
)

#: (command line, option, bad values)
NUMERIC = [
    (DESIGN, "--speed", bad_float(0.0, 20.0, lo_open=True)),
    (DESIGN, "--backoff", bad_float(1.0, 1e6)),
    (DESIGN, "--shift", bad_float(1e-8, 1.0)),
    (MIXED, "--alpha", bad_float(0.0, 1e3, lo_open=True)),  # 0: γ unbounded without a γ bound
    (MIXED, "--beta", bad_float(0.0, 1e3, lo_open=True)),
    (MIN_H2, "--gamma-bound", bad_float(0.0, 1e6, lo_open=True)),
    (ROBUST, "--samples", bad_int(1, 10**8)),  # from 10⁸ on, hours at the measured cost per sample
    (ROBUST, "--seed", bad_int(0)),
    (SWEEP, "--workers", bad_int(1, 64)),
    (SWEEP, "--W1-scale", bad_axis(0.0, 1e120)),  # 1e120 × W1 has coefficients beyond 1e100
    (SWEEP, "--W3-scale", bad_axis(0.0, 1e120)),
    (SWEEP, "--W2", bad_axis(0.0, 1e100)),
    (SWEEP, "--speed", bad_axis(0.0, 20.0)),
    (SIMULATE, "--speed", bad_float(0.5, 4.0)),
    (SIMULATE, "--step", bad_float(-100.0, 100.0)),
    (SIMULATE, "--fin-limit", bad_float(0.0, 45.0, lo_open=True)),
    (SIMULATE, "--disturbance", bad_float(-20.0, 20.0)),
    (SIMULATE, "--noise", bad_float(0.0, 1.0)),
    (SIMULATE, "--duration", bad_float(0.01, 3600.0)),
    (SIMULATE, "--seed", bad_int(0)),
    (SIMULATE, "--samples", bad_int(1, 10**7)),  # above, the estimate refuses it anyway
    (BOX, "--workers", bad_int(1, 64)),
]


@pytest.mark.parametrize(
    ("base", "option", "values"), NUMERIC, ids=[f"{b[0]}{'-mixed' if len(b) > 1 else ''}{o}" for b, o, _ in NUMERIC]
)
@FUZZ
@given(data=st.data())
def test_numbers(capsys, no_solver, base, option, values, data):
    assert_refused(capsys, argv_with(base, option, data.draw(values)), option)


OTHER = [
    *[(DESIGN, f"--{w}", bad_weight(w)) for w in ("W1", "W2", "W3")],
    *[(MIXED, f"--{w}", bad_weight(w)) for w in ("W1", "W2", "W3")],
    (MIXED, "--hinf-channels", channels),
    (MIXED, "--h2-channels", channels),
    (DESIGN, "--export", bad_output_paths(".json")),
    (MIXED, "--export", bad_output_paths(".json")),
    (SWEEP, "--out", bad_output_paths(".csv")),
    (
        SIMULATE,
        "--plot",
        st.one_of(bad_output_paths(".png"), st.text(max_size=20).filter(lambda t: not t.lower().endswith(".png"))),
    ),
    *[
        (
            base,
            "--scheduler",
            st.one_of(
                st.text(max_size=30).filter(lambda t: ":" not in t),  # no port
                st.tuples(
                    st.sampled_from(["tcp://", "", "tls://"]),
                    st.sampled_from(["h", "10.0.0.1", "a.b"]),
                    st.one_of(st.integers(65536, 10**9).map(str), st.sampled_from(["0", "", "x", "-1", "80/x", " 80"])),
                ).map("{0[0]}{0[1]}:{0[2]}".format),
                st.sampled_from(
                    [
                        "http://h:80",
                        "://h:80",
                        "tcp:/h:80",
                        "tcp://:80",
                        "tcp://ho st:80",
                        "tcp://h:80/path",
                        " ",
                        "\x00",
                    ]
                ),
            ),
        )
        for base in (SWEEP, BOX)
    ],
    (
        SIMULATE,
        "--autopilot",
        st.one_of(st.sampled_from(["", " ", "\x00", "Paper", "PID", "studyy", "/", "."]), st.text(max_size=20)).filter(
            lambda t: t not in ("paper", "study", "pid") and not os.path.isfile(t)
        ),
    ),
]


@pytest.mark.parametrize(
    ("base", "option", "values"), OTHER, ids=[f"{b[0]}{'-mixed' if len(b) > 1 else ''}{o}" for b, o, _ in OTHER]
)
@FUZZ
@given(data=st.data())
def test_expressions_channels_paths(capsys, no_solver, base, option, values, data):
    assert_refused(capsys, argv_with(base, option, data.draw(values)), option)


@pytest.mark.parametrize(("base", "option"), [(DESIGN, "--weights"), (MIXED, "--weights"), (SWEEP, "--weights")])
@FUZZ
@given(content=bad_weight_files)
def test_weights_files(capsys, no_solver, tmp_path, base, option, content):
    assert_refused(capsys, argv_with(base, option, _file(tmp_path, content)), option)


@pytest.mark.parametrize(("base", "option"), [(DESIGN, "--weights"), (SWEEP, "--weights"), (SIMULATE, "--autopilot")])
def test_missing_and_folder_paths(capsys, no_solver, tmp_path, base, option):
    for path in (f"{MISSING}/w.json", str(tmp_path), "", "\x00"):
        assert_refused(capsys, argv_with(base, option, path), option)


@FUZZ
@given(content=bad_controller_files)
def test_controller_files(capsys, no_solver, tmp_path, content):
    assert_refused(capsys, argv_with(SIMULATE, "--autopilot", _file(tmp_path, content)), "--autopilot")


CHOICES = [
    (DESIGN, "--method", ("hinf", "h2", "mixed")),
    (MIXED, "--objective", ("weighted", "min-h2")),
    (ROBUST, "--method", ("hinf", "h2", "mixed")),
]


@pytest.mark.parametrize(("base", "option", "allowed"), CHOICES, ids=[f"{b[0]}{o}" for b, o, _ in CHOICES])
@FUZZ
@given(
    value=st.one_of(
        st.text(max_size=30), st.text(min_size=100, max_size=400), st.sampled_from(["", "HINF", "h-inf", "min_h2"])
    )
)
def test_choices(capsys, no_solver, base, option, allowed, value):
    if value in allowed:
        value += "x"
    assert_refused(capsys, argv_with(base, option, value), option)


def _reproduce_token(t):
    """A token ``reproduce`` refuses: not --json, --help or an abbreviation of them, not the bare ``--``."""
    if t == "--" or "=" in t:
        return bool(t) and t != "--"
    return not (len(t) >= 3 and ("--json".startswith(t) or "--help".startswith(t)))


@FUZZ
@given(
    token=st.one_of(
        st.from_regex(r"\A--[a-z][a-z0-9-]{0,12}\Z"),
        st.from_regex(r"\A[a-z0-9][a-z0-9_.]{0,12}\Z"),
        st.sampled_from(["--json=1", "--json=", "--speed=1", "design"]),
    ).filter(_reproduce_token)
)
def test_reproduce(capsys, no_solver, token):
    # reproduce takes no option but --json: any other token is refused and named
    code, out, err, dt, _ = run(capsys, ["reproduce", token])
    shown = f"token={token!r} exit={code} stderr={err!r}"
    assert code == cli.EXIT_BAD_INPUT and out == "" and len(err.splitlines()) == 1, shown
    assert token.split("=")[0] in err and dt < QUICK and "Traceback" not in err, shown


# --------------------------------------------------------------------------- whole command lines, and valid ones

tokens = st.one_of(
    st.text(max_size=20),
    st.sampled_from(["--json", "--speed", "--W1", "--samples", "-h", "--he", "--force", "--export", "=", "--", "-"]),
    raw_numbers,
)
#: The check each command makes last, so that a command line of random tokens still stops at validation.
LAST = {
    "design": f"--export={MISSING}/K.json",
    "sweep": f"--out={MISSING}/s.csv",
    "simulate": f"--plot={MISSING}/p.png",
    "robust": "--samples=" + "9" * 30,
    "reproduce": "--unknown",
}


@FUZZ
@given(command=st.sampled_from(COMMANDS), rest=st.lists(tokens, max_size=6))
def test_raw_arguments(capsys, no_solver, command, rest):
    # any outcome but a crash: a documented code, no traceback, at most one line for an error
    code, out, err, dt, _ = run(capsys, [command, *rest, LAST[command]])
    shown = f"argv={[command, *rest]!r} exit={code} stderr={err[-1000:]!r}"
    assert code in (cli.EXIT_OK, cli.EXIT_BAD_INPUT), shown  # --help, or an error
    assert "Traceback" not in err and "Traceback" not in out and dt < QUICK, shown
    if code == cli.EXIT_BAD_INPUT:
        assert out == "" and len(err.splitlines()) == 1 and err.startswith("error: "), shown


@FUZZ
@given(argv=st.lists(tokens, min_size=0, max_size=4).filter(lambda a: not a or a[0] not in COMMANDS))
def test_no_command(capsys, no_solver, argv):
    code, out, err, _, _ = run(capsys, argv)
    assert code in (cli.EXIT_OK, cli.EXIT_BAD_INPUT), (argv, err)  # --help, or an error
    assert "Traceback" not in err


@settings(max_examples=5, deadline=None, derandomize=True, database=None)
@given(
    speed=st.floats(0.05, 20.0),
    backoff=st.floats(1.0, 1e6),
    shift=st.floats(1e-8, 1.0),
    W2=st.floats(1e-4, 1.0),
)
def test_valid_designs(speed, backoff, shift, W2):
    """A few real syntheses with random valid numbers: an answer (0, 1 or 3), never a crash."""
    import contextlib
    import io

    out, err = io.StringIO(), io.StringIO()
    argv = ["design", f"--speed={speed!r}", f"--backoff={backoff!r}", f"--shift={shift!r}", f"--W2={W2!r}"]
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        code = cli.main(argv)
    shown = f"argv={argv!r}\nstderr={err.getvalue()!r}"
    assert code in (cli.EXIT_OK, cli.EXIT_NOT_VERIFIED, cli.EXIT_NO_CONTROLLER), shown
    assert "Traceback" not in err.getvalue(), shown
    if code != cli.EXIT_NO_CONTROLLER:
        assert "||S||_inf" in out.getvalue(), shown


def test_every_command_and_option_is_fuzzed():
    """The tables above cover every option of every command ``--help`` lists (a new option must be added)."""
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    fuzzed = {(b[0], o) for b, o, _ in NUMERIC + OTHER} | {(b[0], o) for b, o, _ in CHOICES}
    fuzzed |= {("design", "--weights"), ("sweep", "--weights"), ("simulate", "--autopilot")}
    flags = {"--json", "--force", "--help"}  # switches: no value to make bad
    listed = {
        (cmd, opt)
        for cmd, p in sub.choices.items()
        for a in p._actions
        for opt in a.option_strings[:1]
        if opt.startswith("--") and opt not in flags
    }
    assert set(sub.choices) == set(COMMANDS)
    assert listed <= fuzzed, sorted(listed - fuzzed)


def test_fuzz_guards_are_really_missing():
    # the paths above rely on this folder being absent, and the unwritable ones on /proc and /sys
    assert not os.path.exists(MISSING.rsplit("/", 1)[0])
    assert Path("/proc/version").is_file() and Path("/sys").is_dir()
