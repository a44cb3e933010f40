"""make rerun: a variant of the book for other parameters (tools/rerun.py).

A re-run with W2 = 0.01 (as ``make rerun NAME=w2 W2=0.01``, into a temporary folder) of
the results chapter and the comparison page (``--chapters results``, so that the test
stays cheap; the other design chapters go through the same papermill call): the banner on
every page, the comparison page, a results figure that differs from the main book's, the
chapters not re-run copied, and the browser check of the main book on the variant. One
test, so that the variant is built once whatever worker runs it.
"""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from auvlib.digits import shown

ROOT = Path(__file__).resolve().parents[1]
RERUN = [sys.executable, str(ROOT / "tools" / "rerun.py")]


def _stdout(nb) -> str:
    """What the chapter shows as text: printed output, Markdown sentences and HTML tables."""
    parts = []
    for c in nb.cells:
        for o in c.get("outputs", []) if c.cell_type == "code" else []:
            if o.get("output_type") == "stream" and o.get("name") == "stdout":
                parts.append(o["text"])
            data = o.get("data", {})
            parts.append(data.get("text/markdown", "") or data.get("text/html", ""))
    return "\n".join(parts)


def _images(nb):
    return [
        o["data"]["image/png"]
        for c in nb.cells
        if c.cell_type == "code"
        for o in c.outputs
        if "image/png" in o.get("data", {})
    ]


@pytest.mark.parametrize(
    "args, name",
    [
        (["--W2", "0"], "W2"),
        (["--W1", "((s"], "W1"),
        (["--speed", "0"], "speed"),
        (["--fin-limit", "-3"], "fin_limit_deg"),
    ],
)
def test_bad_parameters_exit_2_and_write_nothing(tmp_path, args, name):
    out = tmp_path / "bad"
    p = subprocess.run([*RERUN, "bad", *args, "--out", str(out)], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {name}:"), p.stderr
    assert not out.exists() and p.stdout == ""


def test_bad_name(tmp_path):
    p = subprocess.run([*RERUN, "../x", "--out", str(tmp_path / "x")], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and p.stderr.startswith("error: NAME:")


def test_rerun_variant(tmp_path):
    out = tmp_path / "w2"
    p = subprocess.run(
        [*RERUN, "w2", "--W2", "0.01", "--out", str(out), "--chapters", "results"],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert p.returncode == 0, p.stderr[-3000:]
    # one progress line per executed chapter, with its time
    for chapter in ("results", "comparison"):
        assert re.search(rf"^rerun: {chapter}\s+\d+\.\d s$", p.stdout, re.MULTILINE), p.stdout

    # the banner on every page (the root index.html only redirects)
    pages = [q for q in (out / "html").rglob("*.html") if q.relative_to(out / "html").parts[0] != "_static"]
    assert len(pages) >= 10
    for page in pages:
        text = page.read_text(encoding="utf-8")
        if 'http-equiv="refresh"' in text.lower():
            continue
        assert "not the paper&#39;s design" in text or "not the paper's design" in text, page
        assert "W2 = 0.01 (paper: 0.001)" in text, page

    # the comparison page
    text = (out / "html" / "book" / "comparison.html").read_text(encoding="utf-8")
    for quantity in ("γ_opt", "overshoot", "µ margin", "worst ‖S‖∞, 2000 samples"):
        assert quantity in text

    # the results chapter, run by papermill with W2 = 0.01, prints the γ_opt and the nominal step
    # overshoot of `python -m auvlib design --W2 0.01` (and not the paper's)
    results = nbformat.read(out / "book" / "results.ipynb", as_version=4)
    stdout, stored = _stdout(results), _stdout(nbformat.read(ROOT / "book" / "results.ipynb", as_version=4))
    cli = subprocess.run(
        [sys.executable, "-m", "auvlib", "design", "--W2", "0.01", "--json"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    d = json.loads(cli.stdout)
    opt = re.compile(r"\\gamma_\{\\mathrm\{opt\}\} = ([^$]+)\$")
    gamma_opt = opt.search(stdout).group(1)
    assert gamma_opt == shown(d["gamma_opt"])
    # the first step table of the chapter is Fig. 4's: controller, overshoot, ...
    overshoot = re.search(r'class="data row0 col1" >([^<]+)<', stdout).group(1)
    assert overshoot == shown(d["step"]["overshoot"])
    assert opt.search(stored).group(1) != gamma_opt

    # a results figure differs from the main book's; a chapter not re-run is a copy
    main = _images(nbformat.read(ROOT / "book" / "results.ipynb", as_version=4))
    rerun = _images(results)
    assert len(main) == len(rerun) > 0
    assert main[0] != rerun[0]  # Fig. 4, the nominal step
    assert (out / "book" / "modelling.ipynb").read_bytes() == (ROOT / "book" / "modelling.ipynb").read_bytes()

    # the browser check of the main book, on the pages the re-run made (the others are the main
    # book's pages with the banner; `make rerun` checks every page)
    pages = "index.html,book/intro.html,book/results.html,book/comparison.html"
    env = {**os.environ, "BOOK_HTML_DIR": str(out / "html"), "BOOK_PAGES": pages}
    b = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-q",
            "-p",
            "no:cacheprovider",
            str(ROOT / "tests_browser" / "test_html_offline.py"),
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    assert b.returncode == 0, b.stdout[-3000:]
    assert re.search(r"\b5 passed\b", b.stdout), b.stdout[-500:]  # the 4 pages and the build check
