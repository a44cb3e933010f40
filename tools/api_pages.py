"""Rewrite the two autosummary tables of each page of the API appendix (book/api/PACKAGE.rst).

The names table is the package's ``__all__``; the modules table is the modules of the
package that define a public name (the values of its ``_API``).  Run after a public name
is added, removed or moved; ``tests/test_api.py`` fails while a page is stale.

Usage: python tools/api_pages.py
"""

import importlib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("base", "control", "uncertain", "vehicle", "study", "book")


def _rewrite(text: str, tables: list[list[str]]) -> str:
    lines, out, t, i = text.splitlines(), [], 0, 0
    while i < len(lines):
        out.append(lines[i])
        if lines[i].strip() == ".. autosummary::":
            i += 1
            while i < len(lines) and lines[i].strip().startswith(":"):  # the directive's options
                out.append(lines[i])
                i += 1
            while i < len(lines) and (not lines[i] or lines[i].startswith(" ")):
                i += 1  # the old entries
            out += [""] + [f"   {e}" for e in tables[t]] + [""]
            t += 1
            continue
        i += 1
    return "\n".join(out).rstrip("\n") + "\n"


for package in PACKAGES:
    api = importlib.import_module(f"auvlib.{package}")._API
    page = ROOT / "book" / "api" / f"{package}.rst"
    names, modules = sorted(api), sorted(set(api.values()))
    page.write_text(_rewrite(page.read_text(encoding="utf-8"), [names, modules]), encoding="utf-8")
