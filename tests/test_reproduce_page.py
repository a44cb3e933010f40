"""The page Reproduce this study: every way of setting a parameter it names exists, and every
command it shows is one the Makefile or the command line has."""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import pytest

from auvlib.base import study_defaults
from auvlib.book import PARAMETER_ROUTES, parameter_table
from auvlib.cli import build_parser
from auvlib.study.study import PARAMETER_NAMES

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "book" / "src" / "reproduce.py"


def _subcommands() -> dict:
    parser = build_parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return sub.choices


def _code_blocks() -> list[str]:
    text = PAGE.read_text(encoding="utf-8")
    lines = [line[2:] if line.startswith("# ") else line.lstrip("#") for line in text.splitlines()]
    return re.findall(r"```sh\n(.*?)```", "\n".join(lines), flags=re.S)


def test_the_table_has_every_parameter_with_its_default():
    t = parameter_table()
    assert tuple(t["Parameter"]) == PARAMETER_NAMES == tuple(PARAMETER_ROUTES)
    d = study_defaults()
    for name, shown in zip(t["Parameter"], t["Default"], strict=True):
        assert shown == (d[name] if isinstance(d[name], str) else f"{d[name]:g}")


@pytest.mark.parametrize("name", PARAMETER_NAMES)
def test_each_route_exists(name):
    _, make_var, option = PARAMETER_ROUTES[name]
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    assert re.search(rf"\$\(if \$\({make_var}\),--[\w-]+ '\$\({make_var}\)'\)", makefile), make_var
    if option is not None:
        assert option in _subcommands()["design"]._option_string_actions


def test_every_design_chapter_has_every_parameter():
    import importlib.util

    spec = importlib.util.spec_from_file_location("rerun", ROOT / "tools" / "rerun.py")
    rerun = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(rerun)
    for chapter in rerun.DESIGN_CHAPTERS:
        nb = json.loads((ROOT / "book" / f"{chapter}.ipynb").read_text(encoding="utf-8"))
        (cell,) = [c for c in nb["cells"] if "parameters" in c.get("metadata", {}).get("tags", [])]
        assigned = {m.group(1) for m in re.finditer(r"^(\w+)\s*=", "".join(cell["source"]), flags=re.M)}
        assert assigned == set(PARAMETER_NAMES), chapter


def test_every_command_on_the_page_exists():
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    subcommands = _subcommands()
    seen = set()
    for block in _code_blocks():
        for line in block.splitlines():
            command = line.split("#")[0].strip()
            if command.startswith("make "):
                target = command.split()[1]
                assert re.search(rf"^{re.escape(target)}:", makefile, flags=re.M), target
                seen.add(target)
            elif "-m auvlib " in command:
                args = command.split("-m auvlib ")[1].split()
                sub = subcommands[args[0]]
                for a in args[1:]:
                    if a.startswith("--"):
                        assert a in sub._option_string_actions, (args[0], a)
                seen.add(args[0])
    assert {"book", "test", "test-portable", "rerun"} <= seen
    assert set(subcommands) <= seen
