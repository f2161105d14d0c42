"""The package's import graph (issue 24, point 2): no module imports one that imports it back,
and neither does a wing (gl/, grading/, ...: one node for all its modules), so the wings stand in
layers and no import runs back up.

Every import counts, also one inside a function (lazy for speed, but an arrow all the same) and
one under TYPE_CHECKING.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from functools import cache
from pathlib import Path

from conftest import ROOT

PACKAGE = ROOT / "harness"
WINGS = {"gl", "grading", "diagnosis", "quality", "cache", "report", "batch", "authoring"}


def _module(path: Path) -> str:
    rel = path.relative_to(PACKAGE).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


@cache
def _tree(path: Path) -> ast.Module:
    """A module's syntax tree, parsed once for all the tests here (about 0.3 s for the package)."""
    return ast.parse(path.read_text(encoding="utf-8"))


def _imports(path: Path) -> set[str]:
    here = _module(path).split(".") if _module(path) else []
    package = here if path.name == "__init__.py" else here[:-1]
    out = set()
    for node in ast.walk(_tree(path)):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = package[:len(package) - node.level + 1] if node.level > 1 else package
            target = ".".join([*base, *(node.module.split(".") if node.module else [])])
            for alias in node.names:  # `from . import x` may name a module
                candidate = f"{target}.{alias.name}" if target else alias.name
                out.add(candidate if _exists(candidate) else target)
    return {m for m in out if m and _exists(m)}


def _exists(module: str) -> bool:
    p = PACKAGE.joinpath(*module.split("."))
    return p.with_suffix(".py").is_file() or (p / "__init__.py").is_file()


def _circles(graph: dict[str, set[str]]) -> list[set[str]]:
    """Tarjan's strongly connected components with more than one module."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[set[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(comp)

    for v in graph:
        if v not in index:
            visit(v)
    return out


@cache
def _graph() -> dict[str, set[str]]:
    """module -> the modules it imports; one for the tests here, which only read it."""
    return {_module(p): _imports(p) - {_module(p)} for p in PACKAGE.rglob("*.py")}


def _wing(module: str) -> str:
    top = module.split(".")[0]
    return top if top in WINGS else module


def test_no_module_imports_one_that_imports_it_back():
    graph = _graph()
    assert graph["batch.report"] and graph["report.github"]  # the graph is read at all
    assert _circles(graph) == [], sorted(sorted(c) for c in _circles(graph))


def test_no_wing_imports_one_that_imports_it_back():
    wings: dict[str, set[str]] = {}
    for module, targets in _graph().items():
        wings.setdefault(_wing(module), set()).update(_wing(t) for t in targets if _wing(t) != _wing(module))
    assert wings["grading"] and wings["report"]
    assert _circles(wings) == [], sorted(sorted(c) for c in _circles(wings))


def test_the_result_model_imports_nothing_above_the_ground():
    """results.py is what every layer speaks: it may use the source model and the JSON description
    (jsonshape, which imports nothing of ours), nothing that grades or words."""
    graph = _graph()
    assert graph["results"] <= {"glsl", "limits", "jsonshape"}
    assert graph["jsonshape"] == set()


def test_the_circle_finder_finds_a_circle():
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [{"a", "b", "c"}]


def _self_calling_nested(tree: ast.AST) -> list[str]:
    """The functions defined inside another function that name themselves: each call of the outer
    one makes a reference cycle (the function holds the cell that holds it)."""
    return [f"{inner.name} (line {inner.lineno})" for inner in _nested_defs(tree)
            if any(isinstance(n, ast.Name) and n.id == inner.name for n in ast.walk(inner))]


def _nested_defs(node: ast.AST, inside: bool = False) -> Iterator[ast.FunctionDef | ast.AsyncFunctionDef]:
    """The function definitions under `node` that lie inside a function or a lambda, each once."""
    for child in ast.iter_child_nodes(node):
        if inside and isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield child
        yield from _nested_defs(child, inside or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)))


def test_no_nested_function_calls_itself():
    """Such a closure is garbage only the cyclic collector frees; the phrase codec's made one per
    phrase of every row a batch wrote and a report read (tests/test_report_memory.py). Recursion
    lives in module functions."""
    found = {str(p.relative_to(PACKAGE)): f for p in sorted(PACKAGE.rglob("*.py"))
             if (f := _self_calling_nested(_tree(p)))}
    assert found == {}, found
    assert _self_calling_nested(ast.parse("def f():\n    def g(n):\n        return g(n - 1)\n    return g"))
