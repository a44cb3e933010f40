"""pytest plugin: keep the notebooks that nbval has just executed and validated.

nbval executes every code cell and compares the outputs with the stored ones, then throws
the fresh outputs away. This plugin writes them out instead, so that the book build can
show exactly what was validated without executing each notebook a second time
(``tools/fill_book_cache.py`` puts them into the Jupyter Book execution cache).

Only a notebook whose every code cell ran and passed is written, to
``$NBVAL_EXECUTED_DIR/<name>.ipynb`` (nothing is written when the variable is unset).
It works under pytest-xdist: each worker writes the notebooks it ran (``--dist loadfile``
keeps a notebook's cells on one worker, in order, in one kernel).

Load it with ``-p nbval_executed`` and ``tools/`` on ``PYTHONPATH``.
"""

from __future__ import annotations

import copy
import os
from pathlib import Path

import nbformat
import pytest

_runs: dict[str, dict] = {}


def _notebook_item(item) -> bool:
    return type(item).__name__ == "IPyNbCell"


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    if call.when != "call" or not _notebook_item(item):
        return
    report = outcome.get_result()
    path = str(item.parent.fspath)
    run = _runs.setdefault(path, {"nb": item.parent.nb, "outputs": {}, "failed": False})
    if report.passed:
        run["outputs"][item.cell_num] = item.test_outputs
    else:
        run["failed"] = True


def pytest_sessionfinish(session):
    out_dir = os.environ.get("NBVAL_EXECUTED_DIR")
    if not out_dir:
        return
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    for path, run in _runs.items():
        nb = copy.deepcopy(run["nb"])
        code = [c for c in nb.cells if c.cell_type == "code"]
        if run["failed"] or len(run["outputs"]) != len(code):
            continue
        for i, cell in enumerate(code):
            cell.outputs = [nbformat.from_dict(o) for o in run["outputs"][i]]
            cell.execution_count = i + 1
            for o in cell.outputs:
                if o.output_type == "execute_result":
                    o.execution_count = i + 1
        nbformat.write(nb, str(Path(out_dir) / Path(path).name))
