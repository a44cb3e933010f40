import json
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


#: The longest tests start first, so that the workers of `pytest -n` finish together
#: (with --dist worksteal the others are taken over by whichever worker is free).
SLOW_FIRST = ("test_rerun.py::test_rerun_variant", "test_cli.py::test_reproduce_json", "test_papermill.py::")


def pytest_collection_modifyitems(items):
    items.sort(key=lambda item: not any(s in item.nodeid for s in SLOW_FIRST))
