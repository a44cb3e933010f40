"""The mixed-sensitivity chapter is parameterised: rerunning it with other weights changes its γ.

Runs ``papermill book/mixed_sensitivity.ipynb <tmp>/out.ipynb -p W2 0.01`` (kernel python3, cwd book/)
and checks the ``gamma = ...`` line it prints against the stored default run and against
``python -m auvlib design --W2 0.01 --json``.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
CHAPTER = BOOK / "mixed_sensitivity.ipynb"
GAMMA_LINE = re.compile(r"^gamma = (\S+)$", re.MULTILINE)
W2 = 0.01

papermill = pytest.importorskip("papermill")


def _printed_gamma(nb) -> str:
    """The value on the chapter's ``gamma = ...`` line (exactly one such line)."""
    found = []
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for out in cell.get("outputs", []):
            if out.get("output_type") == "stream" and out.get("name") == "stdout":
                found += GAMMA_LINE.findall(out["text"])
    assert len(found) == 1, f"expected one 'gamma = ...' line, found {found}"
    return found[0]


def _digits(printed: str) -> int:
    """Significant digits of a number printed with ``:.Ng`` (e.g. '0.8855' -> 4, '1.592' -> 4)."""
    mantissa = printed.lower().split("e")[0].lstrip("+-").replace(".", "").lstrip("0")
    return max(len(mantissa), 1)


@pytest.fixture(scope="module")
def rerun(tmp_path_factory):
    out = tmp_path_factory.mktemp("papermill") / "out.ipynb"
    papermill.execute_notebook(
        str(CHAPTER),
        str(out),
        parameters={"W2": W2},
        kernel_name="python3",
        cwd=str(BOOK),
        progress_bar=False,
        log_output=False,
    )
    return nbformat.read(out, as_version=4)


@pytest.fixture(scope="module")
def cli_gamma():
    res = subprocess.run(
        [sys.executable, "-m", "auvlib", "design", "--W2", str(W2), "--json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert res.returncode == 0, res.stderr
    return json.loads(res.stdout)["gamma"]


def test_parameter_cell_is_tagged():
    nb = nbformat.read(CHAPTER, as_version=4)
    tagged = [c for c in nb.cells if "parameters" in c.get("metadata", {}).get("tags", [])]
    assert len(tagged) == 1
    assert re.search(r"^W2\s*=", tagged[0].source, re.MULTILINE)


def test_rerun_changes_gamma_and_matches_cli(rerun, cli_gamma):
    # one test for the one papermill run: xdist may put two tests of a module on two workers
    default = _printed_gamma(nbformat.read(CHAPTER, as_version=4))
    printed = _printed_gamma(rerun)
    assert printed != default
    assert printed == f"{cli_gamma:.{_digits(printed)}g}"
