"""make rerun: a variant of the book for other parameters (tools/rerun.py).

A re-run with W2 = 0.01 (as ``make rerun NAME=w2 W2=0.01``, into a temporary folder) of
the results chapter and the comparison page (``--chapters results``, so that the test
stays cheap; the other design chapters go through the same papermill call): the banner on
every page, the comparison page, a results figure that differs from the main book's, the
chapters not re-run copied, and the browser check of the main book on the variant. One
test, so that the variant is built once whatever worker runs it.
"""

import importlib.util
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from auvlib.base.digits import shown

ROOT = Path(__file__).resolve().parents[1]
RERUN = [sys.executable, str(ROOT / "tools" / "rerun.py")]


def _rerun_module():
    spec = importlib.util.spec_from_file_location("rerun_tool", ROOT / "tools" / "rerun.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


rerun_tool = _rerun_module()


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


# --------------------------------------------------------------------------- --out: never delete a stranger's folder


def _other_folder(tmp_path):
    """A folder that no re-run made: one file of someone's work."""
    d = tmp_path / "mine"
    d.mkdir()
    (d / "thesis.tex").write_text("months of work")
    return d


def test_out_that_is_no_rerun_output_is_refused_and_kept(tmp_path):
    d = _other_folder(tmp_path)
    # valid parameters, so that only --out can stop the run (before any chapter runs)
    p = subprocess.run([*RERUN, "w2", "--W2", "0.01", "--out", str(d)], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: --out:") and "nothing was deleted" in lines[0], p.stderr
    assert p.stdout == ""
    assert sorted(q.name for q in d.iterdir()) == ["thesis.tex"]
    assert (d / "thesis.tex").read_text() == "months of work"


def test_which_out_folders_may_be_rebuilt(tmp_path):
    check = rerun_tool.check_out_folder
    assert check(tmp_path / "new") is None  # not there yet
    empty = tmp_path / "empty"
    empty.mkdir()
    assert check(empty) is None
    earlier = tmp_path / "earlier"
    (earlier / "book").mkdir(parents=True)
    (earlier / rerun_tool.MARKER).write_text("")
    assert check(earlier) is None
    a_file = tmp_path / "f.txt"
    a_file.write_text("x")
    link = tmp_path / "link"
    link.symlink_to(earlier)
    for refused in (_other_folder(tmp_path), a_file, link, ROOT, ROOT / "book"):
        msg = check(refused)
        assert msg is not None and msg.startswith("--out: ") and "\n" not in msg, refused
        assert "nothing was deleted" in msg
    # a folder like a re-run's but without the marker (its book/ could be anyone's) is refused too
    (tmp_path / "lookalike" / "book").mkdir(parents=True)
    assert check(tmp_path / "lookalike") is not None


def test_a_rerun_folder_is_marked_and_may_be_rebuilt(tmp_path, monkeypatch, capsys):
    """Two runs into one --out, with the chapter runs and the book build stubbed (no notebook runs)."""
    import subprocess as sp

    class NoPool:
        def __init__(self, *a):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *a):
            return False

        def map(self, *a):
            return []

    monkeypatch.setattr(rerun_tool, "ProcessPoolExecutor", NoPool)
    monkeypatch.setattr(rerun_tool.subprocess, "run", lambda *a, **k: sp.CompletedProcess(a, 1))
    out = tmp_path / "w2"
    argv = ["w2", "--W2", "0.01", "--out", str(out), "--chapters", "results"]
    assert rerun_tool.main(argv) == 1  # the stubbed book build "fails": the folder stays
    assert (out / rerun_tool.MARKER).is_file()
    (out / "stale.txt").write_text("from the first run")
    assert rerun_tool.check_out_folder(out) is None
    assert rerun_tool.main(argv) == 1
    assert (out / rerun_tool.MARKER).is_file() and not (out / "stale.txt").exists()
    capsys.readouterr()


# --------------------------------------------------------------------------- banners


def test_banners_of_a_partial_rerun():
    from auvlib.study.study import StudyParameters

    study = StudyParameters.from_values(W2="0.01")
    pages = ["book/intro", "book/modelling", "book/results", "book/beyond", "book/robustness", "book/comparison"]
    b = rerun_tool.page_banners(study, "w2", ("results", "comparison"), pages)
    assert set(b) == set(pages)
    differs = study.describe_differences()
    assert differs == "W2 = 0.01 (paper: 0.001)"
    for page in ("book/results", "book/comparison"):  # re-executed: the variant's design
        assert "not the paper&#x27;s design" in b[page] or "not the paper's design" in b[page], b[page]
        assert differs in b[page]
    for page in ("book/beyond", "book/robustness", "book/modelling", "book/intro"):  # copied: the paper's
        assert "shows the paper's design" in b[page], b[page]
        assert differs not in b[page] and "not the paper" not in b[page], b[page]
        assert 'href="results.html"' in b[page] and 'href="comparison.html"' in b[page]
    # a full re-run: every design chapter carries the variant's banner
    full = rerun_tool.page_banners(study, "w2", (*rerun_tool.DESIGN_CHAPTERS, "comparison"), pages)
    assert all(differs in full[p] for p in ("book/results", "book/beyond", "book/robustness"))
    assert differs not in full["book/modelling"]


def test_rerun_variant(tmp_path, design_json):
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

    # a banner on every page (the root index.html only redirects): the variant's on the pages
    # re-run, the paper's design on the chapters copied
    assert (out / rerun_tool.MARKER).is_file()
    pages = [q for q in (out / "html").rglob("*.html") if q.relative_to(out / "html").parts[0] != "_static"]
    assert len(pages) >= 10
    seen = set()
    for page in pages:
        text = page.read_text(encoding="utf-8")
        if 'http-equiv="refresh"' in text.lower():
            continue
        banner = re.search(r'bd-header-announcement__content">(.*?)</div>', text, re.DOTALL)
        assert banner, page
        banner = banner.group(1)
        if page.parent.name == "book" and page.stem in ("results", "comparison"):
            assert "not the paper&#39;s design" in banner or "not the paper's design" in banner, page
            assert "W2 = 0.01 (paper: 0.001)" in banner, page
        elif page.parent.name == "book":
            assert "shows the paper" in banner and "W2 = 0.01" not in banner, page
        seen.add(page.stem)
    assert {"results", "comparison", "beyond", "robustness", "modelling", "intro"} <= seen

    # the comparison page
    text = (out / "html" / "book" / "comparison.html").read_text(encoding="utf-8")
    for quantity in ("γ_opt", "overshoot", "µ margin", "worst ‖S‖∞, 2000 samples"):
        assert quantity in text

    # the results chapter, run by papermill with W2 = 0.01, prints the γ_opt and the nominal step
    # overshoot of `python -m auvlib design --W2 0.01` (and not the paper's)
    results = nbformat.read(out / "book" / "results.ipynb", as_version=4)
    stdout, stored = _stdout(results), _stdout(nbformat.read(ROOT / "book" / "results.ipynb", as_version=4))
    d = json.loads(design_json("--W2", "0.01"))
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
