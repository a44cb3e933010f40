"""The mixed-sensitivity chapter is parameterised: rerunning it with other weights changes its γ.

Runs ``papermill book/mixed_sensitivity.ipynb <tmp>/out.ipynb -p W2 0.01`` (kernel python3, cwd book/)
and checks the γ it shows (the "γ used" row of its γ table) against the stored default run and
against ``python -m auvlib design --W2 0.01 --json``.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
CHAPTER = BOOK / "mixed_sensitivity.ipynb"
# the second row of the γ table (design_tables.gamma_table): "γ used = backoff γ_opt"
GAMMA_ROW = re.compile(r'class="data row1 col1" >([^<]+)</td>')
W2 = 0.01

papermill = pytest.importorskip("papermill")


def _printed_gamma(nb) -> str:
    """The γ used, as the chapter's γ table shows it (exactly one such table)."""
    found = []
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for out in cell.get("outputs", []):
            html = out.get("data", {}).get("text/html", "")
            if "Against the paper" in html:
                found += GAMMA_ROW.findall(html)
    assert len(found) == 1, f"expected one γ table, found {found}"
    return found[0]


def _digits(printed: str) -> int:
    """Significant digits of a printed number (e.g. '0.8855' -> 4, '1.592' -> 4)."""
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
def cli_gamma(design_json):
    return json.loads(design_json("--W2", str(W2)))["gamma"]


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
