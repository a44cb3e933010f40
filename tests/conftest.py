import dataclasses
import json
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
from hypothesis import settings

#: Property tests draw the same examples on every machine and run (fixed seeds, no example
#: database carried between runs), and no per-example deadline (timing belongs in benchmarks;
#: a loaded machine exceeded the default 200 ms): a failure is reproducible, not a lottery.
settings.register_profile("reproducible", derandomize=True, database=None, deadline=None)
settings.load_profile("reproducible")

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


@pytest.fixture(scope="session")
def references():
    return json.loads((HERE / "references.json").read_text())


@pytest.fixture(scope="session")
def paper():
    from auvlib.base.params import paper_values

    return {k: v["value"] for k, v in paper_values().items()}


@pytest.fixture(scope="session")
def hinf():
    from auvlib.control.synthesis import hinf_design

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return hinf_design()


@pytest.fixture(scope="session")
def h2():
    from auvlib.control.synthesis import h2_design

    return h2_design()


@pytest.fixture(scope="session")
def nominal_run():
    """``run_autopilot(kind, speed=speed, step=step)``: a 300-s run on Prestero's REMUS 100, once per worker.

    The same nonlinear runs (0.3-1 s each) are read by the specification tests of
    tests/test_autopilot.py, by its wind-up comparison and by the one-by-one reference of the
    batched runs in tests/test_fleet.py. Each call gives a new DepthRun whose arrays are the
    shared ones made read-only, and a copy of the metrics, so that no test changes what
    another one reads.
    """
    import numpy as np

    from auvlib.vehicle.autopilot import run_autopilot

    done = {}

    def get(kind, speed, step):
        key = (kind, float(speed), float(step))
        if key not in done:
            run, metrics = run_autopilot(kind, speed=speed, step=step)
            for f in dataclasses.fields(run):
                value = getattr(run, f.name)
                if isinstance(value, np.ndarray):
                    value.flags.writeable = False
            done[key] = run, metrics
        run, metrics = done[key]
        return dataclasses.replace(run), dict(metrics)

    return get


@pytest.fixture(scope="session")
def design_json():
    """``design_json(*args)``: what ``python -m auvlib design *args --json`` prints, run once per worker.

    tests/test_papermill.py and tests/test_rerun.py compare their re-run chapters with the
    same variant (``--W2 0.01``); each parses its own copy of the text.
    """
    done = {}

    def get(*args):
        if args not in done:
            p = subprocess.run(
                [sys.executable, "-m", "auvlib", "design", *args, "--json"],
                cwd=ROOT,
                capture_output=True,
                text=True,
                timeout=120,
            )
            assert p.returncode == 0, p.stderr
            done[args] = p.stdout
        return done[args]

    return get


@pytest.fixture
def no_solver(monkeypatch):
    """Make reaching a solver, a design, a sweep or a vehicle run an internal error."""

    def reached(*args, **kwargs):
        raise AssertionError("validation let this input through to a solver")

    import auvlib.cli
    import auvlib.control.mixed
    import auvlib.control.synthesis
    import auvlib.study.report_data
    import auvlib.study.sweep
    import auvlib.uncertain.robust
    import auvlib.vehicle.autopilot
    import auvlib.vehicle.depth_run

    for mod, name in (
        (auvlib.control.synthesis, "hinf_design"),
        (auvlib.control.synthesis, "h2_design"),
        (auvlib.control.mixed, "mixed_design"),
        (auvlib.uncertain.robust, "robust_report"),
        (auvlib.study.report_data, "reproduction_table"),
        (auvlib.study.sweep, "run_sweep"),
        (auvlib.vehicle.autopilot, "make_autopilot"),
        (auvlib.vehicle.depth_run, "simulate_depth_change"),
        (auvlib.cli, "export_controller"),
    ):
        monkeypatch.setattr(mod, name, reached)
    monkeypatch.delenv("AUVLIB_TRACEBACK", raising=False)


#: The longest tests start first, so that the workers of `pytest -n` finish together
#: (with --dist worksteal the others are taken over by whichever worker is free).
SLOW_FIRST = ("test_rerun.py::test_rerun_variant", "test_cli.py::test_reproduce_json", "test_papermill.py::")

#: The tests that need the box designs of auvlib.vehicle.box_design (10-25 s per speed, cached
#: per process), then those that read the `nominal_run` fixture, open the share of the second
#: worker. worksteal hands each worker a contiguous share of the order (the first len/n tests to
#: the first worker) and steals from the end of the longest queue, so these stay on one worker
#: and each design is made once. In alphabetical order they fell into both halves of `make
#: unit`'s two workers (the 1.5 m/s design was made on both); placed behind the slow tests they
#: outlasted the other worker's share and were stolen (the 1 m/s design then was made on both).
SAME_WORKER = (
    "test_remus_box.py::",
    "test_box_vertices.py::",
    "test_fleet.py::test_robust_zone_release_is_the_one_by_one_run",
    "test_fleet.py::test_batched_runs_are_the_one_by_one_runs",
    "test_autopilot.py::",
)


def _same_worker(item):
    return next((k for k, s in enumerate(SAME_WORKER) if s in item.nodeid), None)


def pytest_collection_modifyitems(config, items):
    slow = [i for i in items if any(s in i.nodeid for s in SLOW_FIRST)]
    rest = [i for i in items if i not in slow]
    shared = sorted((i for i in rest if _same_worker(i) is not None), key=_same_worker)
    rest = [i for i in rest if _same_worker(i) is None]
    workers = getattr(config, "workerinput", {}).get("workercount", 1)
    cut = max(len(items) // workers - len(slow), 0)  # with one worker (no xdist) they come last
    items[:] = slow + rest[:cut] + shared + rest[cut:]


def sensor_noise_plant():
    """The paper's generalised plant with a second exogenous input: sensor noise of 0.1 on e."""
    import control as ct
    import numpy as np

    from auvlib.control.synthesis import prepare

    _, _, P, _ = prepare()
    A, B, C, D = (np.asarray(M, float) for M in (P.A, P.B, P.C, P.D))
    B = np.hstack([B[:, :1], np.zeros((A.shape[0], 1)), B[:, 1:]])
    D = np.hstack([D[:, :1], np.zeros((D.shape[0], 1)), D[:, 1:]])
    D[-1, 1] = 0.1
    return ct.ss(A, B, C, D)
