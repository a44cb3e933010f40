"""Fuzz every command of ``python -m auvlib`` in-process (``auvlib.cli.main``) with hypothesis.

Every example must end with a documented exit code other than "internal
error", no traceback on either stream, and, for bad input, exactly one line
``error: NAME: ...`` on stderr with nothing on stdout.

The examples are kept to inputs that validation rejects, so the module runs
in seconds and never synthesises by accident:

* ``design`` always gets an ``--export`` path in a folder that does not
  exist; it is checked after every other argument, so an example whose other
  arguments are all valid still stops at validation;
* ``robust`` sees a machine with one byte of memory
  (:func:`auvlib.validate.physical_memory`), so a valid sample count is
  refused by the cost estimate, even with ``--force``;
* ``reproduce`` gets at least one argument it does not accept.

As a safety net the synthesis routines, the robustness report and the
reproduction table raise if they are reached, which the test reports as an
internal error.  :func:`test_valid_designs` runs a few real syntheses with
random valid numbers.
"""

import json
import os
import warnings

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import auvlib.cli as cli

FUZZ = settings(
    max_examples=60,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)

COMMANDS = ("design", "reproduce", "robust")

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
    "20",
    "20.000000001",
    "1e-8",
    "9.9e-9",
    "1000000",
    "1000000.0001",
    "1000",
    "1000.0001",
    "9" * 5000,
    "1" + "0" * 400,
]

numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(allow_nan=False, allow_infinity=False).map(lambda x: f"{x:g}"),
    st.integers().map(str),
    st.integers(min_value=-(10**400), max_value=10**400).map(str),
    st.sampled_from(SPECIAL),
)
junk = st.text(max_size=30)
coefficients = st.one_of(
    st.floats(-1e3, 1e3, allow_nan=False).map(lambda x: f"{x:g}"),
    st.sampled_from(["0", "1e300", "1e-300", "1e99", "1e101", "1e308"]),
)
#: Well-formed rational expressions (proper or not, stable or not, any degree), so that the weight checks
#: behind the parser are reached too.
rational = st.recursive(
    st.one_of(st.just("s"), coefficients),
    lambda e: st.one_of(
        st.tuples(e, st.sampled_from("+-*/"), e).map(lambda t: f"({t[0]}{t[1]}{t[2]})"),
        st.tuples(e, st.integers(0, 25)).map(lambda t: f"{t[0]}^{t[1]}"),
        e.map(lambda x: f"-{x}"),
    ),
    max_leaves=10,
)
expressions = st.one_of(st.text(alphabet="s0123456789.eE+-*/^() ", max_size=40), rational)
values = st.one_of(numbers, junk, expressions)
channels = st.one_of(
    st.lists(st.sampled_from(["z1", "z2", "z3", "z4", "", " z1 ", "Z1", "z1,z1"]), max_size=4).map(",".join),
    junk,
)

#: An export file in a folder that does not exist (two levels, so that ``..`` cannot climb out of it),
#: or a path that cannot be a file.
MISSING = "/nonexistent-auvlib-fuzz/sub"
bad_exports = st.one_of(
    st.text(alphabet=st.characters(blacklist_characters="/"), min_size=1, max_size=20)
    .filter(lambda t: t not in (".", ".."))
    .map(lambda t: f"{MISSING}/{t}"),
    st.sampled_from([".", "/", "/tmp", "K\x00.json", MISSING, f"{MISSING}/"]),
)

DESIGN_OPTIONS = ("--speed", "--backoff", "--shift", "--W1", "--W2", "--W3", "--alpha", "--beta", "--gamma-bound")


@pytest.fixture
def no_solver(monkeypatch):
    """Make reaching a solver an internal error, and the machine too small for any robustness run."""

    def reached(*args, **kwargs):
        raise AssertionError("validation let this input through to a solver")

    import auvlib.mixed
    import auvlib.reproduce
    import auvlib.robust
    import auvlib.synthesis
    import auvlib.validate

    for mod, name in (
        (auvlib.synthesis, "hinf_design"),
        (auvlib.synthesis, "h2_design"),
        (auvlib.mixed, "mixed_design"),
        (auvlib.robust, "robust_report"),
        (auvlib.reproduce, "reproduction_table"),
        (cli, "export_controller"),
    ):
        monkeypatch.setattr(mod, name, reached)
    monkeypatch.setattr(auvlib.validate, "physical_memory", lambda: 1.0)
    monkeypatch.delenv("AUVLIB_TRACEBACK", raising=False)


def call(capsys, argv):
    """Run the CLI in-process and check the contract that holds for every outcome."""
    capsys.readouterr()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        code = cli.main(list(argv))
    out, err = capsys.readouterr()
    shown = f"argv={argv!r}\nstdout={out[-500:]!r}\nstderr={err[-2000:]!r}"
    assert "Traceback" not in err and "Traceback" not in out, shown
    assert code in cli.EXIT_CODES, shown
    assert code != cli.EXIT_INTERNAL, shown
    if code in (cli.EXIT_BAD_INPUT, cli.EXIT_NO_CONTROLLER):
        lines = err.splitlines()
        assert out == "" and len(lines) == 1, shown
        prefix = "error: " if code == cli.EXIT_BAD_INPUT else "no controller meets the request: "
        assert lines[0].startswith(prefix), shown
        # a warning would have printed more lines on a real terminal
        numeric = [w for w in caught if issubclass(w.category, RuntimeWarning)]
        assert not numeric, f"{shown}\nwarnings={[str(w.message) for w in numeric]}"
    return code, out, err


def _design(method, objective, options, export):
    argv = ["design", f"--method={method}", *([f"--objective={objective}"] if objective else [])]
    return argv + [f"{k}={v}" for k, v in options.items()] + [f"--export={export}"]


# one option at a time, so that every check is reached (they run in order, speed first)


@FUZZ
@given(
    method=st.sampled_from(["hinf", "h2", "mixed"]),
    option=st.sampled_from(["--W1", "--W2", "--W3"]),
    value=st.one_of(rational, expressions, values),
    export=bad_exports,
)
def test_design_weight_expressions(capsys, no_solver, method, option, value, export):
    code, _, _ = call(capsys, _design(method, None, {option: value}, export))
    assert code == cli.EXIT_BAD_INPUT


@FUZZ
@given(
    objective=st.sampled_from([None, "weighted", "min-h2"]),
    option=st.sampled_from(["--speed", "--backoff", "--shift", "--alpha", "--beta", "--gamma-bound"]),
    value=values,
    chans=st.dictionaries(st.sampled_from(["--hinf-channels", "--h2-channels"]), channels, max_size=2),
    export=bad_exports,
)
def test_design_numbers_and_channels(capsys, no_solver, objective, option, value, chans, export):
    # --method mixed, so that the mixed H2/H∞ options are checked too (--backoff is refused for it)
    code, _, _ = call(capsys, _design("mixed", objective, {option: value, **chans}, export))
    assert code == cli.EXIT_BAD_INPUT


@FUZZ
@given(
    method=st.sampled_from(["hinf", "h2", "mixed"]),
    objective=st.sampled_from([None, "weighted", "min-h2"]),
    options=st.dictionaries(st.sampled_from(DESIGN_OPTIONS), values, max_size=5),
    chans=st.dictionaries(st.sampled_from(["--hinf-channels", "--h2-channels"]), channels, max_size=2),
    export=bad_exports,
    as_json=st.booleans(),
)
def test_design_options(capsys, no_solver, method, objective, options, chans, export, as_json):
    argv = _design(method, objective, {**options, **chans}, export)
    code, _, _ = call(capsys, argv[:1] + ["--json"] * as_json + argv[1:])
    assert code == cli.EXIT_BAD_INPUT


json_values = st.recursive(
    st.none() | st.booleans() | st.floats() | st.integers() | st.text(max_size=20),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=4), inner, max_size=3),
    max_leaves=8,
)
weight_files = st.one_of(
    st.text(max_size=60),
    st.dictionaries(st.sampled_from(["W1", "W2", "W3", "W4", "w1"]), values | json_values, max_size=3).map(json.dumps),
    json_values.map(json.dumps),
    st.integers(1, 6000).map(lambda n: '{"W2": 1' + "0" * n + "}"),
    st.integers(1, 200000).map(lambda n: "[" * n + "]" * n),
)


@FUZZ
@given(content=weight_files)
def test_design_weights_file(capsys, no_solver, tmp_path, content):
    f = tmp_path / "w.json"
    f.write_text(content, encoding="utf-8")
    code, _, _ = call(capsys, ["design", f"--weights={f}", f"--export={MISSING}/K.json"])
    assert code == cli.EXIT_BAD_INPUT


@FUZZ
@given(
    method=st.sampled_from(["hinf", "h2", "mixed"]),
    samples=st.one_of(values, st.integers(-5, 10**30).map(str)),
    seed=st.one_of(st.none(), values, st.integers(-5, 10**30).map(str)),
    force=st.booleans(),
    as_json=st.booleans(),
)
def test_robust(capsys, no_solver, method, samples, seed, force, as_json):
    argv = ["robust", f"--method={method}", f"--samples={samples}"]
    argv += [] if seed is None else [f"--seed={seed}"]
    argv += ["--force"] * force + ["--json"] * as_json
    code, _, _ = call(capsys, argv)
    assert code == cli.EXIT_BAD_INPUT


def _not_json_flag(t):
    # tokens that would make ``reproduce`` valid: --json and its abbreviations, and the bare "--"
    return t != "--" and not (len(t) >= 3 and "--json".startswith(t))


tokens = st.one_of(
    st.text(max_size=20),
    st.sampled_from(["--json", "--speed", "--W1", "--samples", "-h", "--he", "--force", "--export", "=", "--", "-"]),
    values,
)


@FUZZ
@given(command=st.sampled_from(COMMANDS), rest=st.lists(tokens, max_size=6))
def test_raw_arguments(capsys, no_solver, command, rest):
    if command == "reproduce":
        rest = [t for t in rest if _not_json_flag(t)] or ["--unknown"]
    argv = [command, *rest]
    if command == "design":
        argv.append(f"--export={MISSING}/K.json")  # last, so it wins over an --export among the tokens
    call(capsys, argv)


@FUZZ
@given(argv=st.lists(tokens, min_size=0, max_size=4).filter(lambda a: not a or a[0] not in COMMANDS))
def test_no_command(capsys, no_solver, argv):
    code, _, _ = call(capsys, argv)
    assert code in (cli.EXIT_OK, cli.EXIT_BAD_INPUT)  # --help, or an error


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


def test_fuzz_guards_are_really_missing():
    # the guards above rely on this folder being absent
    assert not os.path.exists(MISSING.rsplit("/", 1)[0])
