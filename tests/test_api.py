"""The public API: its docstrings, its pages in the book, and the layers between its packages.

* Every callable or class in a package's ``__all__`` has a numpydoc docstring with an
  "Examples" section holding a doctest (``>>>``), a "Parameters" section when it takes
  parameters and a "Returns" (or "Yields") section when it returns something (functions
  only). Every package docstring has an example. These examples run as doctests in
  ``make unit`` (``--doctest-modules auvlib``).
* Each name of ``__all__`` is the object its module defines (the lazy ``__getattr__`` of
  the package would otherwise hand out something else, e.g. a submodule of the same name).
* The appendix of the book (``book/api/<package>.rst``) lists exactly ``__all__`` and the
  modules that define it, so that every public name has its page.
* ``make lint``'s import-linter contract (``[tool.importlinter]`` in pyproject.toml) holds
  on the tree and fails on a copy of it with one import from a lower layer into a higher one.
"""

from __future__ import annotations

import ast
import enum
import importlib
import inspect
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from numpydoc.docscrape import NumpyDocString

ROOT = Path(__file__).resolve().parents[1]
#: The documented packages, lowest layer first (the order of the appendix).
PACKAGES = ("base", "control", "uncertain", "vehicle", "study", "book")


def _api(package: str) -> dict[str, str]:
    # importing a package is cheap: its names are loaded on first use
    return dict(importlib.import_module(f"auvlib.{package}")._API)


PUBLIC = [f"auvlib.{p}.{name}" for p in PACKAGES for name in sorted(_api(p))]


def _public_object(fullname: str):
    """The object behind ``auvlib.<package>.<name>``, from the module that defines it."""
    package, _, name = fullname.rpartition(".")
    module = importlib.import_module(package)._API[name]
    return getattr(importlib.import_module(f"{package}.{module}"), name)


def _takes_parameters(obj) -> bool:
    if inspect.isclass(obj):
        if issubclass(obj, enum.Enum):
            return False  # members, not a constructor with arguments
        # only a constructor written in Python (a dataclass's, a NamedTuple's, one of
        # auvlib's): an exception that keeps BaseException's takes "*args" untyped
        inits = [getattr(obj, "__init__", None), getattr(obj, "__new__", None)]
        if not any(inspect.isfunction(f) for f in inits):
            return False
    try:
        params = inspect.signature(obj).parameters
    except (TypeError, ValueError):
        return False
    return any(name not in ("self", "cls") for name in params)


def _own_nodes(func: ast.AST):
    """The nodes of a function's body, not of the functions, lambdas and classes inside it."""
    stack = list(ast.iter_child_nodes(func))
    while stack:
        node = stack.pop()
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda | ast.ClassDef):
            continue
        yield node
        stack.extend(ast.iter_child_nodes(node))


def _outputs(func) -> set[str]:
    """``{"return"}`` if the function returns a value, ``{"yield"}`` if it is a generator."""
    try:
        source = inspect.getsource(inspect.unwrap(func))
    except (OSError, TypeError):  # not written in Python here (a ufunc, a compiled kernel)
        return set()
    tree = ast.parse(textwrap.dedent(source))
    definition = next(n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef))
    kinds = set()
    for node in _own_nodes(definition):
        if isinstance(node, ast.Return) and node.value is not None:
            if not (isinstance(node.value, ast.Constant) and node.value.value is None):
                kinds.add("return")
        elif isinstance(node, ast.Yield | ast.YieldFrom):
            kinds.add("yield")
    return kinds


def _sections(fullname: str, obj) -> NumpyDocString:
    doc = inspect.getdoc(obj)
    assert doc, f"{fullname} has no docstring"
    try:
        return NumpyDocString(doc)
    except ValueError as exc:  # a section twice, a malformed section, ...
        pytest.fail(f"{fullname}: the docstring is not numpydoc: {exc}")


@pytest.mark.parametrize("fullname", PUBLIC)
def test_public_name_is_the_defined_object(fullname):
    package, _, name = fullname.rpartition(".")
    pkg = importlib.import_module(package)
    defined = _public_object(fullname)
    # after its module is imported too: a submodule of the same name must not shadow the name
    assert getattr(pkg, name) is defined, f"{fullname} is {getattr(pkg, name)!r}, not the object of its module"
    assert name in pkg.__all__


@pytest.mark.parametrize("fullname", PUBLIC)
def test_public_docstring_sections(fullname):
    obj = _public_object(fullname)
    if not (inspect.isclass(obj) or callable(obj)):
        pytest.skip("a constant: documented by its #: comment")
    doc = _sections(fullname, obj)
    missing = []
    if not any(line.lstrip().startswith(">>>") for line in doc["Examples"]):
        missing.append('"Examples" with a doctest (>>>)')
    # a dataclass documents its fields as "Attributes" (numpydoc), the parameters of its constructor
    if _takes_parameters(obj) and not (doc["Parameters"] or (inspect.isclass(obj) and doc["Attributes"])):
        missing.append('"Parameters"')
    if not inspect.isclass(obj):
        outputs = _outputs(obj)
        if "yield" in outputs and not (doc["Yields"] or doc["Returns"]):
            missing.append('"Yields"')
        elif "return" in outputs and not doc["Returns"]:
            missing.append('"Returns"')
    assert not missing, f"{fullname}: the docstring has no " + ", no ".join(missing)


@pytest.mark.parametrize("package", PACKAGES)
def test_package_docstring_has_an_example(package):
    doc = inspect.getdoc(importlib.import_module(f"auvlib.{package}")) or ""
    assert re.search(r"^\s*>>> ", doc, re.MULTILINE), f"the docstring of auvlib.{package} has no example (>>>)"


# --------------------------------------------------------------------------- the book's appendix


def _autosummary_entries(text: str) -> list[list[str]]:
    """The entries of each ``.. autosummary::`` directive of an rst page, in order."""
    tables, lines = [], text.splitlines()
    for i, line in enumerate(lines):
        if line.strip() != ".. autosummary::":
            continue
        entries = []
        for entry in lines[i + 1 :]:
            if entry and not entry.startswith(" "):
                break
            stripped = entry.strip()
            if stripped and not stripped.startswith(":"):
                entries.append(stripped)
        tables.append(entries)
    return tables


@pytest.mark.parametrize("package", PACKAGES)
def test_api_page_lists_the_public_names(package):
    page = ROOT / "book" / "api" / f"{package}.rst"
    names, modules = _autosummary_entries(page.read_text(encoding="utf-8"))
    api = _api(package)
    stale = f"{page.name}: the names table differs from auvlib.{package}.__all__ (run tools/api_pages.py)"
    assert names == sorted(api), stale
    assert modules == sorted(set(api.values())), f"{page.name}: the modules table differs from the modules of _API"


@pytest.mark.parametrize("package", PACKAGES)
def test_api_page_is_in_the_book(package):
    assert f"file: book/api/{package}\n" in (ROOT / "_toc.yml").read_text(encoding="utf-8")
    excluded = re.findall(r"^\s*-\s*(\S+)\s*$", (ROOT / "_config.yml").read_text(encoding="utf-8"), re.M)
    assert not any(x.startswith("book/api") or x == "book" for x in excluded), excluded


# The code column of an API page holds 89 characters of a function's or a class's
# docstring and 85 of a method's (nested one level deeper); the browser check measures
# it, this test finds a too-wide example line without building the book.
EXAMPLE_WIDTH = {"top": 88, "method": 84}


def _docstring_nodes(tree: ast.Module):
    yield tree, "top"
    for node in ast.walk(tree):
        if isinstance(node, ast.ClassDef):
            yield node, "top"
            for member in node.body:
                if isinstance(member, ast.FunctionDef | ast.AsyncFunctionDef):
                    yield member, "method"
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            yield node, "top"


def _example_lines(doc: str):
    """The lines of the doctest blocks of a docstring: ``>>>`` lines and what follows them."""
    inside = False
    for line in doc.splitlines():
        if line.lstrip().startswith(">>>"):
            inside = True
        elif not line.strip():
            inside = False
        if inside:
            yield line


@pytest.mark.parametrize("path", sorted((ROOT / "auvlib").rglob("*.py")), ids=lambda p: p.relative_to(ROOT).as_posix())
def test_examples_fit_the_code_column(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    wide = []
    for node, where in _docstring_nodes(tree):
        doc = ast.get_docstring(node, clean=True) or ""
        wide += [
            f"{getattr(node, 'name', '<module>')}: {len(line)} > {EXAMPLE_WIDTH[where]}: {line[:60]}…"
            for line in _example_lines(doc)
            if len(line) > EXAMPLE_WIDTH[where]
        ]
    assert not wide, "\n".join(wide)


def test_example_width_check_finds_a_wide_line():
    src = 'def f():\n    """Doc.\n\n    >>> f()  # ' + "x" * 90 + '\n    """\n'
    node = ast.parse(src).body[0]
    assert max(len(line) for line in _example_lines(ast.get_docstring(node))) > EXAMPLE_WIDTH["top"]


# --------------------------------------------------------------------------- layers


def _lint_imports(tree: Path) -> subprocess.CompletedProcess:
    lint = Path(sys.executable).with_name("lint-imports")
    assert lint.exists(), f"{lint} missing (import-linter is pinned in requirements.lock)"
    return subprocess.run(
        [str(lint), "--config", str(tree / "pyproject.toml"), "--no-cache"],
        cwd=tree,
        env={**os.environ, "PYTHONPATH": str(tree)},
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.fixture
def tree_copy(tmp_path):
    shutil.copytree(ROOT / "auvlib", tmp_path / "auvlib", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    return tmp_path


def test_layers_contract_holds(tree_copy):
    result = _lint_imports(tree_copy)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "auvlib layers KEPT" in result.stdout


def test_layers_contract_breaks_on_a_wrong_way_import(tree_copy):
    module = tree_copy / "auvlib" / "control" / "weights.py"
    module.write_text(module.read_text(encoding="utf-8") + "\nfrom auvlib.study import sweep\n", encoding="utf-8")
    result = _lint_imports(tree_copy)
    assert result.returncode != 0, result.stdout
    assert "auvlib layers BROKEN" in result.stdout
    assert "auvlib.control.weights -> auvlib.study.sweep" in result.stdout


def test_appendix_has_one_page_per_module_and_a_directive_per_name():
    sys.path.insert(0, str(ROOT / "_ext"))
    try:
        api_reference = importlib.import_module("api_reference")
    finally:
        sys.path.remove(str(ROOT / "_ext"))
    api = api_reference.public_api()
    modules = {f"{package}.{module}" for package, names in api.items() for module in names.values()}
    assert api_reference.expected_pages(api) == modules
    kinds = {name: api_reference.directive_kind(_public_object(name)) for name in PUBLIC}
    assert set(kinds.values()) == {"function", "class", "exception", "data"}
    assert kinds["auvlib.control.hinf_design"] == "function"
    assert kinds["auvlib.control.Design"] == "class"
    assert kinds["auvlib.control.InfeasibleError"] == "exception"
    assert kinds["auvlib.control.DEFAULT_BACKOFF"] == "data"
    assert kinds["auvlib.base.Status"] == "class"  # an enumeration
