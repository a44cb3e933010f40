"""python -m auvlib sweep: many verified designs, analysed in batches, locally or on Dask."""

import inspect
import json

import numpy as np
import pytest

from auvlib import cli
from auvlib.base.errors import AuvlibInputError
from auvlib.study.sweep import COLUMNS, grid, parse_axis, run_sweep

REQUIRED = (
    "W1_scale",
    "W2",
    "gamma_opt",
    "gamma",
    "verified",
    "closed_loop_stable",
    "overshoot",
    "settling_time",
    "final_value",
    "peak_fin_deg",
    "sensitivity_peak",
    "robust_margin",
    "error",
)


def in_process(capsys, *argv):
    capsys.readouterr()
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_axes():
    assert parse_axis("1:3:3", "x").tolist() == [1.0, 2.0, 3.0]
    assert parse_axis("0.001:0.1:3:log", "x") == pytest.approx([0.001, 0.01, 0.1])
    assert parse_axis("0.5", "x").tolist() == [0.5]
    for bad in ("0:1:3", "1:2", "2:1:3", "1:2:0", "1:2:3:lin", "a:b:c", "1:1:3", "inf:inf:1", "1:2:20000"):
        with pytest.raises(AuvlibInputError, match="^x: "):
            parse_axis(bad, "x")


@pytest.mark.parametrize(
    "args, name",
    [
        (["--W1-scale", "0:1:3"], "W1-scale"),
        (["--W2", "1:2:x"], "W2"),
        (["--W3-scale", "3:1:2"], "W3-scale"),
        (["--speed", "10:30:2"], "speed"),
        (["--workers", "0"], "workers"),
        (["--out", "/nonexistent-folder/x.csv"], "out"),
    ],
)
def test_bad_ranges_exit_2(capsys, args, name):
    code, out, err = in_process(capsys, "sweep", *args)
    assert code == 2 and out == ""
    assert err.strip().startswith(f"error: {name}:") and len(err.strip().splitlines()) == 1


@pytest.fixture(scope="module")
def small():
    return run_sweep(grid(parse_axis("0.5:2:2", "W1-scale"), parse_axis("0.001:0.01:2", "W2")), workers=1)


def test_two_by_two_matches_design_command(small, capsys):
    assert list(small.columns) == list(COLUMNS) and len(small) == 4
    for _, row in small.iterrows():
        code, out, _ = in_process(capsys, "design", "--W1", row["W1"], "--W2", repr(float(row["W2"])), "--json")
        assert code == 0
        d = json.loads(out)
        assert row["gamma_opt"] == pytest.approx(d["gamma_opt"], rel=1e-12)
        assert row["verified"] is True and row["error"] is None
        # the batched analysis agrees with the design command's own (one design at a time)
        assert row["overshoot"] == pytest.approx(d["step"]["overshoot"], rel=1e-3, abs=1e-6)
        assert row["final_value"] == pytest.approx(d["step"]["final_value"], rel=1e-4)
        assert row["sensitivity_peak"] == pytest.approx(d["sensitivity_peak"], rel=1e-6)


def test_margin_matches_zero_exclusion(small):
    from auvlib.base.model import depth_plant
    from auvlib.control.synthesis import hinf_design
    from auvlib.control.weights import make_weights
    from auvlib.uncertain.margins import zero_exclusion_margin

    row = small.iloc[3]
    d = hinf_design(depth_plant(), make_weights(row["W1"], repr(float(row["W2"]))))
    exact = zero_exclusion_margin(d.K)["scale"]
    # the same minimisation of α(ω), batched: the same margin to the refinement's tolerance
    assert row["robust_margin"] == pytest.approx(exact, rel=1e-6)


def test_sweep_analysis_is_the_library_analysis(small):
    """The margin and step metrics of a sweep row are those of the margins and step modules (to 1e-12)."""
    from auvlib.base.params import default_weight_expressions
    from auvlib.control.step import peak_magnitude, step_response_metrics
    from auvlib.study.sweep import SweepPoint, _closed_loops, _design, _steps
    from auvlib.uncertain.loop_batch import ControllerStack
    from auvlib.uncertain.margins import zero_exclusion_margins

    designs = []
    for _, row in small.iterrows():
        _, d = _design(
            SweepPoint(row["W1_scale"], row["W2"], row["W3_scale"], row["speed"]), default_weight_expressions()
        )
        designs.append(d)
    m = zero_exclusion_margins(ControllerStack.of([d.K for d in designs]), speed=small["speed"].iloc[0])
    # batched, the margins are those of each design alone (the sweep batches designs of one order)
    for i, d in enumerate(designs):
        alone = zero_exclusion_margins([d.K], speed=small["speed"].iloc[i])
        assert small["robust_margin"].iloc[i] == pytest.approx(m["scale"][i], rel=1e-12)
        assert alone["scale"][0] == pytest.approx(m["scale"][i], rel=1e-12)
        t, Y = _steps(*_closed_loops([d], small["speed"].iloc[i])[:4])
        step = step_response_metrics(t, Y[0, 0])
        assert small["overshoot"].iloc[i] == pytest.approx(step["overshoot"], rel=1e-12)
        assert small["settling_time"].iloc[i] == step["settling_time"]
        assert small["peak_fin_deg"].iloc[i] == pytest.approx(np.degrees(peak_magnitude(Y[0, 2])), rel=1e-12)


def test_failures_are_rows(capsys):
    """A request no controller can meet is a row with its error, never a stopped sweep.

    W1 and W3 both scaled by 1e14: since |S| + |T| >= 1 at every frequency,
    ‖[W1 S; W3 T]‖∞ >= max_ω |W1||W3|/(|W1| + |W3|), a bound of exact arithmetic that lies far
    above the largest γ the search tries, so the row fails on every machine (a scale that is merely
    large, such as 1e6 on W1, gives a design whose slow pole sits within round-off of zero).
    """
    from auvlib.base.params import study_defaults
    from auvlib.control.synthesis import hinf_gamma_opt
    from auvlib.control.weights import make_weights

    scale = 1e14
    base = study_defaults()
    W = make_weights(
        W1=f"{scale!r}*({base['W1']})", W2=base["W2"], W3=f"{scale!r}*({base['W3']})", plant_relative_degree=3
    )
    w = np.logspace(-3, 4, 400)
    m1, m3 = (np.abs(np.asarray(F(1j * w), complex)).ravel() for F in (W.W1, W.W3))
    lower_bound = np.max(m1 * m3 / (m1 + m3))
    gamma_max = inspect.signature(hinf_gamma_opt).parameters["gamma_max"].default
    assert lower_bound > 100 * gamma_max

    code, out, err = in_process(capsys, "sweep", "--W1-scale", "1:1e14:2:log", "--W3-scale", "1:1e14:2:log", "--json")
    assert code == 0
    rows = json.loads(out)
    assert len(rows) == 4 and all(set(REQUIRED) <= set(r) for r in rows)
    for r in rows:
        assert r["verified"] == (r["error"] is None), r
    failing = [r for r in rows if r["W1_scale"] == scale and r["W3_scale"] == scale]
    assert len(failing) == 1 and failing[0]["verified"] is False and failing[0]["error"]
    assert rows[0]["W1_scale"] == rows[0]["W3_scale"] == 1.0 and rows[0]["verified"] is True
    verified = sum(r["verified"] for r in rows)
    assert f"{verified} of 4 designs verified" in err


def test_every_row_is_verified_exactly_when_it_has_no_error(small):
    assert len(small) == 4
    assert (small["verified"] == small["error"].isna()).all()


def test_csv_and_json(capsys, tmp_path):
    out_csv = tmp_path / "s.csv"
    code, out, _ = in_process(capsys, "sweep", "--W2", "0.001:0.002:2", "--out", str(out_csv), "--json")
    assert code == 0
    rows = json.loads(out)
    import pandas as pd

    df = pd.read_csv(out_csv)
    assert len(rows) == len(df) == 2
    assert np.allclose(df["gamma_opt"], [r["gamma_opt"] for r in rows], rtol=1e-12)


def test_dask_cluster_gives_the_local_result(small):
    import distributed

    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as c:
        remote = run_sweep(
            grid(parse_axis("0.5:2:2", "W1-scale"), parse_axis("0.001:0.01:2", "W2")), scheduler=c.scheduler_address
        )
    cols = ["gamma_opt", "overshoot", "sensitivity_peak", "robust_margin"]
    assert np.allclose(remote[cols].to_numpy(float), small[cols].to_numpy(float), rtol=1e-12)


def test_a_huge_count_is_refused_in_one_short_line():
    with pytest.raises(AuvlibInputError) as e:
        parse_axis("1:2:" + "9" * 400, "W1-scale")
    assert str(e.value).startswith("W1-scale: N must be between 1 and 10000") and len(str(e.value)) < 120
