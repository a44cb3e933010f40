"""nbval must catch a stored result that was edited by hand.

Every case edits one digit of a stored number and asks nbval's own output comparison
(``IPyNbCell.compare_outputs``, with ``book/sanitize.cfg``) whether the edited notebook
still matches what the chapter prints. What the chapter prints is the stored output:
``make nbval`` checks, in the same ``make test``, that a fresh execution equals it. So
the two together show that a fresh run would fail on the edit, without executing every
chapter once more here. One case runs the whole pipeline end to end (nbval in a
subprocess on the edited notebook), so that the wiring itself is tested too.
"""

import copy
import json
import re
import subprocess
import sys
from collections import OrderedDict
from pathlib import Path
from types import SimpleNamespace

import nbformat
import pytest
from nbval.plugin import IPyNbCell, coalesce_streams, get_sanitize_patterns, nocolors

BOOK = Path(__file__).resolve().parent.parent / "book"

# (notebook, text that precedes the number to tamper with), or (notebook, (text of the cell's
# output, text that precedes the number)) where the number's own marker, such as a pandas Styler
# cell class ('class="data row0 col1"', the same at every execution, unlike the table's id), is
# not unique in the chapter
CASES = [
    ("modelling.ipynb", "natural frequency "),
    ("modelling.ipynb", "which needs $M_{\\delta_s} = "),
    ("reproduction.ipynb", "γ_opt = "),
    ("mixed_sensitivity.ipynb", "Against the paper"),
    ("results.ipynb", "The closed-loop H2 norm is "),
    ("results.ipynb", "optimised over the box"),
    ("beyond.ipynb", "After 100 s the depth error is still "),
    # beyond: the REMUS 100 model (coefficient table, small-signal check against the nonlinear model)
    ("beyond.ipynb", "\\(z_G\\)"),
    ("beyond.ipynb", "For a 0.01° fin step at 1 m/s the depth and pitch of the two models differ by at most "),
    # beyond: the REMUS against the paper's plant (fin effectiveness by speed, the M_δs verdict)
    ("beyond.ipynb", ("dive rate REMUS (m/s per °)", 'class="data row0 col1"')),
    ("beyond.ipynb", "At 1 m/s a REMUS 100 has $M_{\\delta_s}$ = "),
    # beyond: the sample time (fastest controller pole), and the linear robustness over the factor box
    ("beyond.ipynb", ("Sample time needed (ms)", 'class="data row0 col2"')),
    ("beyond.ipynb", ("Worst real part", 'class="data row0 col4"')),
    ("robustness.ipynb", "With every controller all "),
]

#: Cell tags under which nbval does not compare a cell's outputs: a case there would prove nothing.
NOT_COMPARED = ("nbval-ignore-output", "nbval-skip")


def _fields(cell):
    """(holder, key) of every output text of a cell: printed text, a Markdown sentence or an HTML table."""
    for out in cell.get("outputs", []):
        if "text" in out:
            yield out, "text"
        for key in ("text/markdown", "text/html"):
            if key in out.get("data", {}):
                yield out["data"], key


def _tamper(nb, marker):
    """Edit the first digit after ``marker``; drop the cells after the edited one.

    ``marker`` is a string, or a pair (text in the cell's output, text before the number
    in that cell's output): the first cell whose output holds the first text is edited.
    nbval executes cells in order, so the cells after the edited one cannot affect
    whether it catches the edit; not running them keeps the test cheap.
    """
    cell_marker, marker = (marker, marker) if isinstance(marker, str) else marker
    for k, cell in enumerate(nb["cells"]):
        if not any(cell_marker in "".join(holder[key]) for holder, key in _fields(cell)):
            continue
        for holder, key in _fields(cell):
            text = "".join(holder[key])
            i = text.find(marker)
            if i < 0:
                continue
            # in HTML, the first digit of the text after the marker, not of a tag's id
            pattern = r">[^<\d]*(\d)" if key == "text/html" else r"(\d)"
            m = re.compile(pattern).search(text, i + len(marker))
            at = m.start(1)
            holder[key] = text[:at] + str((int(text[at]) + 1) % 10) + text[at + 1 :]
            del nb["cells"][k + 1 :]
            return True
        return False
    return False


def _nbval_comparison():
    """A stand-in for an nbval cell item: the parts ``compare_outputs`` reads."""
    skip = ("metadata", "traceback", "prompt_number", "output_type", "name", "execution_count")
    skip += ("application/vnd.jupyter.widget-view+json", "image/png", "image/jpeg")  # nbval's defaults
    parent = SimpleNamespace(
        skip_compare=skip,
        sanitize_patterns=OrderedDict(get_sanitize_patterns((BOOK / "sanitize.cfg").read_text())),
    )
    item = SimpleNamespace(parent=parent, colors=nocolors, config=None)
    item.ihook = SimpleNamespace(pytest_assertrepr_compare=lambda **kw: [])
    item.sanitize = lambda text: IPyNbCell.sanitize(item, text)
    item.format_output_compare = lambda *a: IPyNbCell.format_output_compare(item, *a)
    return lambda test, ref: IPyNbCell.compare_outputs(item, test, ref)


@pytest.mark.parametrize("name, marker", CASES, ids=[f"{n}:{m if isinstance(m, str) else m[0]}"[:60] for n, m in CASES])
def test_nbval_comparison_fails_on_edited_number(name, marker):
    nb = nbformat.read(BOOK / name, as_version=4)
    edited = copy.deepcopy(nb)
    assert _tamper(edited, marker), f"{marker!r} not found in the stored outputs of {name}"
    compare = _nbval_comparison()
    k = len(edited.cells) - 1  # _tamper keeps the cells up to the edited one
    tags = nb.cells[k].metadata.get("tags", [])
    assert not set(tags) & set(NOT_COMPARED), f"cell {k} of {name} is not compared by nbval ({tags})"
    assert edited.cells[k].outputs != nb.cells[k].outputs  # a number was edited
    printed = coalesce_streams(nb.cells[k].outputs)
    assert compare(printed, coalesce_streams(nb.cells[k].outputs))  # unedited: nbval passes
    assert not compare(printed, coalesce_streams(edited.cells[k].outputs))  # edited: nbval fails


@pytest.mark.parametrize("name, marker", CASES[:1])
def test_nbval_fails_on_edited_number_end_to_end(tmp_path, name, marker):
    nb = json.loads((BOOK / name).read_text())
    assert _tamper(nb, marker), f"{marker!r} not found in the stored outputs of {name}"
    copy = tmp_path / name
    copy.write_text(json.dumps(nb))
    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-q",
            "-p",
            "no:cacheprovider",
            "--nbval",
            str(copy),
            "--nbval-sanitize-with",
            str(BOOK / "sanitize.cfg"),
        ],
        capture_output=True,
        text=True,
        cwd=BOOK,
        timeout=300,
    )
    assert p.returncode == 1, p.stdout[-2000:]
    assert "Cell outputs differ" in p.stdout or "mismatch" in p.stdout
