"""Bad input to the autopilot factory and the autopilot designs fails before any design runs.

``make_autopilot("pid", speed=-1)`` used to return negative gains (the PID gains are
scheduled as (U₀/U)² and 1/U) and ``speed=0`` a ZeroDivisionError; the study's design
scales its weights with U.  Every entry point now checks speed, sample time and fin limit
with the checks of :mod:`auvlib.base.validate`, whose messages are those of ``python -m auvlib
simulate``.  The designs are replaced by stand-ins that fail if reached, so that a check
that comes too late (after a design) fails here too.
"""

import math

import pytest

import auvlib.base.validate as validate
import auvlib.cli as cli
import auvlib.control.synthesis
import auvlib.vehicle.autopilot as ap
from auvlib.base.errors import ParameterError
from auvlib.cli import checks
from auvlib.vehicle import hinf_autopilot, pid_design

BAD_SPEEDS = [-1.0, 0.0, -0.0, 0.49, 4.01, 25.0, float("nan"), float("inf"), -float("inf"), 10**400, "fast", None]
BAD_POSITIVE = [0.0, -0.005, float("nan"), float("inf"), "", None]


@pytest.fixture
def no_design(monkeypatch):
    """Make reaching a design an error: the checks must come first."""

    def reached(*args, **kwargs):
        raise AssertionError("a design ran before the arguments were checked")

    monkeypatch.setattr(pid_design, "_pid_inner_tuning", reached)
    monkeypatch.setattr(hinf_autopilot, "_study_design_cached", reached)
    monkeypatch.setattr(ap, "paper_controller", reached)
    monkeypatch.setattr(auvlib.control.synthesis, "hinf_design", reached)


def _message(call):
    with pytest.raises(ParameterError) as e:
        call()
    msg = str(e.value)
    assert "\n" not in msg and len(msg) < 200, msg
    return msg


ENTRIES = {
    "make_autopilot pid": lambda speed: ap.make_autopilot("pid", speed=speed),
    "make_autopilot study": lambda speed: ap.make_autopilot("study", speed=speed),
    "make_autopilot paper": lambda speed: ap.make_autopilot("paper", speed=speed),
    "pid_gains": lambda speed: ap.pid_gains(speed),
    "study_design": lambda speed: ap.study_design(speed),
}


@pytest.mark.parametrize("entry", list(ENTRIES))
@pytest.mark.parametrize("speed", BAD_SPEEDS, ids=repr)
def test_bad_speed_is_refused_before_any_design(no_design, entry, speed):
    msg = _message(lambda: ENTRIES[entry](speed))
    assert msg.startswith("speed: "), msg


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [({"dt": v}, "dt") for v in [*BAD_POSITIVE, 1.5]]
    + [({"fin_limit_deg": v}, "fin_limit_deg") for v in [*BAD_POSITIVE, -15.0, 46.0, 90.0]],
    ids=repr,
)
@pytest.mark.parametrize("kind", ["pid", "study", "paper"])
def test_bad_sample_time_and_fin_limit_are_refused_before_any_design(no_design, kind, kwargs, name):
    msg = _message(lambda: ap.make_autopilot(kind, speed=1.0, **kwargs))
    assert msg.startswith(f"{name}: "), msg


def test_speed_zero_is_no_zero_division(no_design):
    # the error a user meets, not the arithmetic one: ZeroDivisionError is no ParameterError
    with pytest.raises(ParameterError, match=r"^speed: must be in \[0\.5, 4\], got 0$"):
        ap.pid_gains(0)


def test_library_and_cli_use_the_same_words(capsys, no_design):
    """The library's message is that of ``simulate --speed`` / ``--fin-limit``, up to the option name."""
    for option, lib_name, value, call in (
        ("--speed", "speed", "-1", lambda v: ap.make_autopilot("pid", speed=float(v))),
        ("--fin-limit", "fin_limit_deg", "0", lambda v: ap.make_autopilot("pid", fin_limit_deg=float(v))),
        ("--fin-limit", "fin_limit_deg", "50", lambda v: ap.make_autopilot("pid", fin_limit_deg=float(v))),
    ):
        lib = _message(lambda call=call, value=value: call(value))
        assert cli.main(["simulate", option, value]) == cli.EXIT_BAD_INPUT
        err = capsys.readouterr().err.strip()
        cli_name = option.lstrip("-")
        assert err.startswith(f"error: {cli_name}: ")
        # the same range and words; only the name and the quoting of the typed value differ
        assert (
            lib.partition(", got")[0].replace(lib_name, cli_name, 1)
            == err.removeprefix("error: ").partition(", got")[0]
        )
    assert validate.AUTOPILOT_SPEED == cli.SIM_SPEED
    assert validate.MAX_FIN_LIMIT_DEG == checks.SIM_MAX_FIN


@pytest.mark.parametrize("speed", [validate.AUTOPILOT_SPEED[0], 1.0, validate.AUTOPILOT_SPEED[1]])
def test_valid_speeds_give_positive_scheduled_gains(speed):
    # the range's own ends are designs; the gains follow their schedules in U
    g, g1 = ap.pid_gains(speed), ap.pid_gains(1.0)
    for k in ("kp", "ki", "kd", "kz", "kzi"):
        assert math.copysign(1.0, getattr(g, k)) == math.copysign(1.0, getattr(g1, k)), k
    assert g.kp == pytest.approx(g1.kp / speed**2, rel=1e-12)
    assert g.kz == pytest.approx(g1.kz / speed, rel=1e-12)
    a = ap.make_autopilot("pid", speed=speed, dt=validate.MAX_SAMPLE_TIME, fin_limit_deg=validate.MAX_FIN_LIMIT_DEG)
    assert a.describe()["kp"] == g.kp and a.dt == validate.MAX_SAMPLE_TIME
    assert a.fin_limit == pytest.approx(math.radians(validate.MAX_FIN_LIMIT_DEG))
