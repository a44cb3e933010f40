"""``python -m auvlib simulate``: the acceptance runs on the nonlinear REMUS 100, and bad input."""

import json
import subprocess
import sys

import pytest

from auvlib.cli import main

KEYS = (
    "max_fin_deg",
    "time_at_fin_limit_s",
    "max_pitch_deg",
    "overshoot",
    "settling_time",
    "settling_lower_bound",
    "depth_error_at_end",
    "steady_state_error",
    "diverged",
    "autopilot",
    "speed",
    "step",
    "fin_limit_deg",
    "disturbance",
    "noise",
    "duration",
)


def simulate(*args, timeout=120):
    p = subprocess.run(
        [sys.executable, "-m", "auvlib", "simulate", *args, "--json"], capture_output=True, text=True, timeout=timeout
    )
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""
    out = json.loads(p.stdout)
    for k in KEYS:
        assert k in out
    return out


@pytest.mark.parametrize("speed", ["1", "2.5"])
def test_study_acceptance(speed):
    from auvlib.vehicle.specification import autopilot_data

    data = autopilot_data()
    spec, band = data["requirements"], data["verdict_band"]["relative"]
    limit = next(
        x["limit_s"] for x in spec["settling_limits_s"] if (x["speed_m_s"], x["step_m"]) == (float(speed), 10.0)
    )
    out = simulate("--autopilot", "study", "--step", "10", "--speed", speed)
    pid = simulate("--autopilot", "pid", "--step", "10", "--speed", speed)  # the baseline, run here
    assert out["speed"] == float(speed) and out["step"] == 10.0 and out["fin_limit_deg"] == 15.0
    assert out["diverged"] is False
    assert out["overshoot"] <= 0.05
    assert out["settling_lower_bound"] <= out["settling_time"] <= limit
    assert out["settling_time"] < (1.0 - band) * pid["settling_time"]  # earlier than the PID, beyond the band
    assert out["max_pitch_deg"] <= 30.0
    assert out["max_fin_deg"] <= 15.0 + 1e-9 and out["time_at_fin_limit_s"] < 2.0
    assert abs(out["steady_state_error"]) < 0.01
    assert out["autopilot_details"]["verified"] is True
    assert out["within_specified_speed_range"] is True
    assert "within_specified_speed_range" not in pid


def test_study_outside_the_specified_speed_range():
    from auvlib.vehicle.specification import specified_speed_range

    lo, hi = specified_speed_range()
    assert hi < 4.0
    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "auvlib",
            "simulate",
            "--autopilot",
            "study",
            "--speed",
            "4",
            "--duration",
            "60",
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 0
    out = json.loads(p.stdout)
    assert out["within_specified_speed_range"] is False
    assert out["specified_speed_range_m_s"] == [lo, hi]
    assert out["autopilot_details"]["verified"] is False
    assert out["autopilot_details"]["linear_checks_passed"] is True
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("warning: speed:") and f"{hi:g}" in lines[0]


@pytest.mark.parametrize("speed", ["1", "2.5"])
def test_paper_fails(speed):
    out = simulate("--autopilot", "paper", "--step", "10", "--speed", speed)
    # it never settles: the vehicle stops far short of the new depth (less than 10 % of the step made good)
    assert out["settling_time"] is None  # inf in the library, null in strict JSON
    assert abs(out["depth_error_at_end"]) > 9.0
    assert out["max_fin_deg"] == pytest.approx(15.0, abs=0.01)


def test_study_rejects_a_pitch_moment():
    out = simulate("--autopilot", "study", "--step", "10", "--speed", "1", "--disturbance", "1.0")
    assert abs(out["steady_state_error"]) < 0.01
    assert out["disturbance"] == 1.0 and out["overshoot"] <= 0.05


def test_pid_and_plot(tmp_path):
    png = tmp_path / "run.png"
    out = simulate("--autopilot", "pid", "--step", "1", "--speed", "2.5", "--duration", "100", "--plot", str(png))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out["duration"] == 100.0 and out["overshoot"] < 0.15


def test_controller_file(tmp_path, capsys):
    K = tmp_path / "K.json"
    assert main(["design", "--export", str(K)]) == 0
    capsys.readouterr()
    assert main(["simulate", "--autopilot", str(K), "--step", "1", "--duration", "20", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["autopilot"] == str(K) and out["autopilot_details"]["kind"] == "file"


def test_human_readable(capsys):
    assert main(["simulate", "--autopilot", "pid", "--step", "1", "--duration", "10"]) == 0
    text = capsys.readouterr().out
    assert "settling_time" in text and "max_pitch_deg" in text


BAD = [
    (["--speed", "0"], "speed"),
    (["--speed", "9"], "speed"),
    (["--speed", "fast"], "speed"),
    (["--step", "1e9"], "step"),
    (["--step", "nan"], "step"),
    (["--fin-limit", "0"], "fin-limit"),
    (["--fin-limit", "91"], "fin-limit"),
    (["--disturbance", "inf"], "disturbance"),
    (["--disturbance", "1e3"], "disturbance"),
    (["--noise", "-0.1"], "noise"),
    (["--duration", "0"], "duration"),
    (["--duration", "1e6"], "duration"),
    (["--seed", "-1"], "seed"),
    (["--autopilot", "nonesuch"], "autopilot"),
    (["--autopilot", ""], "autopilot"),
    (["--plot", "x.jpg"], "plot"),
    (["--plot", "/no/such/folder/x.png"], "plot"),
]


@pytest.mark.parametrize("args, name", BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_input(capsys, args, name):
    assert main(["simulate", *args]) == 2
    cap = capsys.readouterr()
    assert cap.out == ""
    lines = cap.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {name}:"), cap.err


def test_bad_controller_files(tmp_path, capsys):
    for content in (
        "not json",
        "[1, 2]",
        '{"A": [[1]], "B": [[1]], "C": [[1]]}',
        '{"A": [[1, 2]], "B": [[1]], "C": [[1]], "D": [[0]]}',
    ):
        f = tmp_path / "k.json"
        f.write_text(content)
        assert main(["simulate", "--autopilot", str(f)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("error: autopilot:")


def test_bad_input_subprocess_is_one_line():
    p = subprocess.run(
        [sys.executable, "-m", "auvlib", "simulate", "--speed", "-1"], capture_output=True, text=True, timeout=60
    )
    assert p.returncode == 2 and p.stdout == ""
    assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr


def test_help_lists_simulate(capsys):
    assert main(["--help"]) == 0
    assert "simulate" in capsys.readouterr().out
