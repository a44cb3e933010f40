"""Build a variant of the book for other parameters: ``make rerun NAME=mine W2=0.01 ...``.

Usage: python tools/rerun.py NAME [--W1 EXPR] [--W2 EXPR] [--W3 EXPR] [--speed U] [--backoff B]
                                  [--fin-limit DEG] [--params FILE.json] [--jobs N]

1. The parameters are checked first, with the checks and messages of ``python -m auvlib
   design`` (``auvlib.study.study.StudyParameters.from_values``): bad input exits 2 with one line
   naming the parameter, and nothing is written.
2. The chapters whose content depends on the design (``DESIGN_CHAPTERS``) and the
   comparison page are executed with papermill into ``_build/rerun/NAME/book/``, in
   parallel, one progress line per chapter with its time; the other chapters are copied
   with their stored outputs.
3. A second Jupyter Book is built from there into ``_build/rerun/NAME/html/`` (``-W``, with
   execution off), every page carrying a banner (:func:`page_banners`): the re-executed
   chapters and the comparison page name the parameters that differ; a chapter that was not
   re-run (``--chapters``, or one that does not depend on the design) says that it shows the
   paper's design.

The output folder gets a marker file (:data:`MARKER`) when it is created; an existing
``--out`` is deleted and rebuilt only if it holds that marker (or is empty), so that a
mistyped ``--out`` cannot delete a folder that is not an earlier re-run. The main book in
``_build/html`` is not touched.
"""

from __future__ import annotations

import argparse
import html
import re
import shutil
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
BUILD = ROOT / "_build" / "rerun"
#: Chapters with a ``parameters`` cell, re-executed for the variant; the rest are copied.
DESIGN_CHAPTERS = ("mixed_sensitivity", "results", "robustness", "mixed_h2hinf", "beyond", "reproduction")
COMPARISON = "comparison"
#: File that marks a folder as made by this script: only such a folder is deleted for a new run.
MARKER = ".auvlib-rerun-output"


def _parse(argv):
    p = argparse.ArgumentParser(prog="make rerun", description=__doc__.splitlines()[0])
    p.add_argument("name")
    for w in ("W1", "W2", "W3"):
        p.add_argument(f"--{w}", default=None)
    p.add_argument("--speed", default=None)
    p.add_argument("--backoff", default=None)
    p.add_argument("--fin-limit", dest="fin_limit_deg", default=None)
    p.add_argument("--params", default=None, help="JSON file with keys of data/weights.json")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--out", default=None, help="output folder (default _build/rerun/NAME)")
    p.add_argument(
        "--chapters",
        default=",".join(DESIGN_CHAPTERS),
        help="design chapters to re-execute (default all; the others keep the paper's outputs)",
    )
    return p.parse_args(argv)


def check(a):
    """The parameters as a StudyParameters, or one line on stderr and exit 2."""
    from auvlib.base.errors import AuvlibInputError
    from auvlib.study.study import StudyParameters, load_parameters_file

    try:
        if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,63}", a.name or ""):
            raise ValueError(f"NAME: letters, digits, '_', '-', '.' only (at most 64), not {a.name!r}")
        given = load_parameters_file(a.params) if a.params else {}
        for k in ("W1", "W2", "W3", "speed", "backoff", "fin_limit_deg"):
            if getattr(a, k) not in (None, ""):
                given[k] = getattr(a, k)
        return StudyParameters.from_values(**given)
    except (AuvlibInputError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        raise SystemExit(2) from None


def _execute(name: str, src: Path, out: Path, parameters: dict) -> float:
    import papermill

    t0 = time.perf_counter()
    papermill.execute_notebook(
        str(src),
        str(out),
        parameters=parameters,
        kernel_name="python3",
        cwd=str(ROOT / "book"),
        progress_bar=False,
        log_output=False,
    )
    dt = time.perf_counter() - t0
    print(f"rerun: {name:18s} {dt:6.1f} s", flush=True)
    return dt


def check_out_folder(out: Path) -> str | None:
    """Why ``out`` must not be deleted for a new run, as one line naming ``--out``; None if it may.

    It may if it does not exist, is an empty folder, or holds :data:`MARKER` (an earlier
    re-run made it). Anything else (a file, a folder of other content, the repository
    itself) is refused, since the run starts by deleting it.
    """
    shown = repr(str(out))
    if not out.exists() and not out.is_symlink():
        return None
    if out.is_symlink():  # shutil.rmtree refuses a link, and what it points to is not ours to delete
        return f"--out: {shown} is a symbolic link; nothing was deleted"
    if not out.is_dir():
        return f"--out: {shown} exists and is not a folder; nothing was deleted"
    if (out / MARKER).is_file() or not any(out.iterdir()):
        return None
    return (
        f"--out: {shown} is not empty and is no earlier re-run output (it has no {MARKER}); "
        "nothing was deleted: choose another folder"
    )


def _banner(study, name: str) -> str:
    """The banner of a page re-executed with the variant's parameters."""
    return (
        f'<b>Re-run "{html.escape(name)}":</b> not the paper\'s design. '
        + html.escape(study.describe_differences())
        + ". The paper's values are compared with this design."
    )


def _paper_banner(name: str, executed) -> str:
    """The banner of a chapter copied with its stored outputs: the paper's design, and where the variant is."""
    where = ", ".join(f'<a href="{html.escape(c)}.html">{html.escape(c)}</a>' for c in executed)
    return (
        f'<b>Re-run "{html.escape(name)}":</b> this chapter was not re-run; it shows the paper\'s design. '
        f"The re-run design is in: {where}."
    )


def page_banners(study, name: str, executed, pages) -> dict[str, str]:
    """The banner of every page of the variant, by Sphinx page name (``"book/results"``).

    Parameters
    ----------
    study : auvlib.study.study.StudyParameters
        The variant's parameters.
    name : str
        The variant's NAME.
    executed : sequence of str
        Chapter stems executed with the variant's parameters (``--chapters`` and the
        comparison page).
    pages : sequence of str
        Every page of the book, as ``book/STEM``.

    Returns
    -------
    dict
        ``{page: html}``: :func:`_banner` (the parameters that differ) for the executed
        pages, :func:`_paper_banner` (the paper's design) for every other page, which
        keeps the outputs of the main book.
    """
    executed = tuple(executed)
    variant, paper = _banner(study, name), _paper_banner(name, executed)
    return {p: variant if p.removeprefix("book/") in executed else paper for p in pages}


def setup(app):
    """Sphinx extension of the variant's book: the banner of each page from ``rerun_banners``.

    The theme shows ``html.announcement`` on every page alike; this replaces it per page
    (pages not in the mapping, such as the search page, keep the announcement).
    """
    app.add_config_value("rerun_banners", {}, "html", types=[dict])

    def banner(app, pagename, templatename, context, doctree):
        text = app.config.rerun_banners.get(pagename)
        if text is not None:
            context["theme_announcement"] = text

    app.connect("html-page-context", banner)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


def _write_book(out: Path, study, name: str, executed) -> None:
    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    cfg["title"] = f"{cfg['title']} — re-run “{name}”"
    cfg["execute"]["execute_notebooks"] = "off"
    cfg["html"]["announcement"] = _banner(study, name)
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    # the chapters are the first part; the appendix (the API reference) does not depend on the
    # design and stays the main book's
    if "parts" in toc:
        toc["parts"] = toc["parts"][:1]
    chapters = (toc["parts"][0] if "parts" in toc else toc)["chapters"]
    at = next((i for i, c in enumerate(chapters) if c.get("file") == "book/references"), len(chapters))
    chapters.insert(at, {"file": f"book/{COMPARISON}"})
    # this file is also the Sphinx extension that puts each page's own banner in place of the announcement
    pages = [toc["root"], *(c["file"] for c in chapters)]
    cfg["sphinx"].setdefault("local_extensions", {})[Path(__file__).stem] = str(Path(__file__).resolve().parent)
    cfg["sphinx"].setdefault("config", {})["rerun_banners"] = page_banners(study, name, executed, pages)
    (out / "_config.yml").write_text(yaml.safe_dump(cfg, allow_unicode=True, sort_keys=False))
    (out / "_toc.yml").write_text(yaml.safe_dump(toc, allow_unicode=True, sort_keys=False))
    shutil.copytree(ROOT / "_ext", out / "_ext", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "_static", out / "_static", ignore=shutil.ignore_patterns(".stamp"))


def main(argv=None) -> int:
    a = _parse(argv)
    study = check(a)
    chapters = tuple(c.strip() for c in a.chapters.split(",") if c.strip())
    if not set(chapters) <= set(DESIGN_CHAPTERS):
        print(f"error: chapters: one or more of {', '.join(DESIGN_CHAPTERS)}", file=sys.stderr)
        return 2
    out = Path(a.out) if a.out else BUILD / a.name
    refused = check_out_folder(out)
    if refused:
        print(f"error: {refused}", file=sys.stderr)
        return 2
    t_start = time.perf_counter()
    if out.exists():
        shutil.rmtree(out)
    try:
        (out / "book").mkdir(parents=True)
    except OSError as e:
        print(f"error: --out: cannot create {str(out)!r}: {e.strerror or e}", file=sys.stderr)
        return 2
    (out / MARKER).write_text("made by tools/rerun.py: deleted and rebuilt by the next re-run into this folder\n")
    print(f"rerun: {a.name}: {study.describe_differences() or 'the paper’s parameters'}", flush=True)
    for p in (ROOT / "book").iterdir():
        if p.suffix in (".md", ".ipynb", ".bib") and p.stem not in chapters + (COMPARISON,):
            shutil.copy(p, out / "book" / p.name)
    parameters = study.as_dict()
    jobs = [(n, ROOT / "book" / f"{n}.ipynb", out / "book" / f"{n}.ipynb") for n in (*chapters, COMPARISON)]
    # the longest chapters first, so that the workers finish together
    jobs.sort(key=lambda j: j[0] not in ("mixed_h2hinf", "robustness", "results"))
    with ProcessPoolExecutor(max(1, a.jobs)) as pool:
        list(pool.map(_execute, *zip(*jobs, strict=True), [parameters] * len(jobs)))
    _write_book(out, study, a.name, (*chapters, COMPARISON))
    t0 = time.perf_counter()
    build = subprocess.run(
        [str(Path(sys.executable).parent / "jupyter-book"), "build", str(out), "-W", "-n", "--keep-going", "-q"]
    )
    if build.returncode != 0:
        print(
            f"error: the book build of the variant failed (exit {build.returncode}; its warnings are above)",
            file=sys.stderr,
        )
        return 1
    shutil.move(str(out / "_build" / "html"), str(out / "html"))
    shutil.rmtree(out / "_build")
    print(f"rerun: {'book build':18s} {time.perf_counter() - t0:6.1f} s")
    print(f"rerun: {a.name} in {time.perf_counter() - t_start:.0f} s: {out / 'html' / 'index.html'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
