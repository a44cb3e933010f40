"""The size rules of auvlib: no module over 600 lines, no function over 80 lines of code.

A function's code is its body without the docstring, blank lines and comment lines. The
one exception is named here with the place where its docstring says why.
"""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MODULES = sorted((ROOT / "auvlib").rglob("*.py"))
MAX_MODULE_LINES = 600
MAX_FUNCTION_CODE_LINES = 80
# function → the sentence its docstring gives for the exception
LONG_FUNCTIONS = {"auvlib/vehicle/fleet_kernel.py::_run_chunk": "longer than 80 lines of code"}


def code_lines(node: ast.AST, lines: list[str]) -> int:
    body = node.body
    if (
        isinstance(body[0], ast.Expr)
        and isinstance(body[0].value, ast.Constant)
        and isinstance(body[0].value.value, str)
    ):
        body = body[1:]
    if not body:
        return 0
    text = lines[body[0].lineno - 1 : node.end_lineno]
    return sum(1 for line in text if line.strip() and not line.strip().startswith("#"))


def functions(path: Path):
    lines = path.read_text(encoding="utf-8").splitlines()
    for node in ast.walk(ast.parse("\n".join(lines))):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            yield node, code_lines(node, lines)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_module_is_at_most_600_lines(path):
    n = len(path.read_text(encoding="utf-8").splitlines())
    assert n <= MAX_MODULE_LINES, f"{path.relative_to(ROOT)}: {n} lines"


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_functions_are_at_most_80_lines_of_code(path):
    rel = path.relative_to(ROOT).as_posix()
    long = {f"{rel}::{node.name}": n for node, n in functions(path) if n > MAX_FUNCTION_CODE_LINES}
    assert set(long) <= set(LONG_FUNCTIONS), f"over {MAX_FUNCTION_CODE_LINES} lines of code: {long}"


@pytest.mark.parametrize("name", sorted(LONG_FUNCTIONS))
def test_each_long_function_says_why(name):
    rel, func = name.split("::")
    tree = ast.parse((ROOT / rel).read_text(encoding="utf-8"))
    node = next(n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and n.name == func)
    assert code_lines(node, (ROOT / rel).read_text(encoding="utf-8").splitlines()) > MAX_FUNCTION_CODE_LINES
    assert LONG_FUNCTIONS[name] in " ".join(ast.get_docstring(node).split())


def test_the_rule_counts_code_lines():
    src = 'def f():\n    """Doc."""\n    # a comment\n\n' + "    x = 1\n" * 81
    (node,) = ast.parse(src).body
    assert code_lines(node, src.splitlines()) == 81
