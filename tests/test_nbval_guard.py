"""nbval must catch a stored result that was edited by hand."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parent.parent / "book"

# (notebook, text that precedes the number to tamper with)
CASES = [
    ("modelling.ipynb", "natural frequency "),
    ("modelling.ipynb", "M_δs implied by eq. 7:"),
    ("reproduction.ipynb", "γ_opt = "),
    ("mixed_sensitivity.ipynb", "gamma = "),
    ("results.ipynb", "closed-loop H2 norm: "),
    ("results.ipynb", "worst case over the box (optimised): ‖S‖∞ = "),
    ("robustness.ipynb", "optimised ≥ sampled"),
]


def _tamper(nb, marker):
    """Edit the first digit after ``marker``; drop the cells after the edited one.

    nbval executes cells in order, so the cells after the edited one cannot affect
    whether it catches the edit; not running them keeps the test cheap.
    """
    for k, cell in enumerate(nb["cells"]):
        for out in cell.get("outputs", []):
            text = "".join(out.get("text", []))
            i = text.find(marker)
            if i < 0:
                continue
            m = re.compile(r"\d").search(text, i + len(marker))
            digit = text[m.start()]
            text = text[: m.start()] + str((int(digit) + 1) % 10) + text[m.start() + 1 :]
            out["text"] = text
            del nb["cells"][k + 1 :]
            return True
    return False


@pytest.mark.parametrize("name, marker", CASES)
def test_nbval_fails_on_edited_number(tmp_path, name, marker):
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
