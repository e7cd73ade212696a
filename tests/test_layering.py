"""The house's layering, read off the source with ``ast`` (nothing is imported): the modules of
``shail_sumo`` and ``converters`` import one another in one direction only (no circle), no source
file of the packages and benchmarks is over 800 lines, and ``converters`` stands below
``shail_sumo`` (imports nothing of it).

Every import counts: ``import x``, ``from x import y`` (``y`` a module of ``x`` or a name in it),
relative ones, and those inside functions, which the CLI and the sweep use to import lazily.
Importing ``a.b.c`` also runs ``a`` and ``a.b``; those edges are left out, so that a package's
``__init__`` may re-export its modules' names.
"""

from __future__ import annotations

import ast
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PACKAGES = ("shail_sumo", "converters")
#: the folders whose source files are held to MAX_LINES (tests aside)
SIZED = ("shail_sumo", "converters", "benchmarks")
MAX_LINES = 800
SKIPPED_DIRS = {"__pycache__", ".pytest_cache"}

#: files over MAX_LINES that are being split (none now: every source file is within MAX_LINES)
KNOWN_LONG: tuple[str, ...] = ()
#: the shail_sumo modules converters imports: none (it is the lower layer)
KNOWN_CONVERTERS_IMPORTS: tuple[str, ...] = ()


def _sources(folder: str) -> list[Path]:
    return sorted(p for p in (REPO / folder).rglob("*.py") if not SKIPPED_DIRS & set(p.relative_to(REPO).parts))


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(REPO).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for pkg in PACKAGES for p in _sources(pkg)}


def _imported(name: str, path: Path, modules: dict[str, Path]) -> dict[str, int]:
    """The package modules ``name`` imports, each with the line of its first import."""
    is_package = path.name == "__init__.py"
    out: dict[str, int] = {}

    def add(target: str, line: int) -> None:
        # the module itself, else the deepest package module it lies in ('a.b.f' of a function f in a.b)
        while target and target not in modules:
            target = target.rpartition(".")[0]
        if target and target != name:
            out.setdefault(target, line)

    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                add(alias.name, node.lineno)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the module's package (a package's __init__ is its own)
                base = name.split(".") if is_package else name.split(".")[:-1]
                base = base[:len(base) - (node.level - 1)]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            for alias in node.names:
                full = f"{source}.{alias.name}"
                add(full if full in modules else source, node.lineno)
    return out


def _graph() -> dict[str, dict[str, int]]:
    modules = _modules()
    return {name: _imported(name, path, modules) for name, path in modules.items()}


def _cycle(graph: dict[str, dict[str, int]]) -> list[str] | None:
    """One circle of imports (its modules in order, the first again at the end), or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph.get(node, {})):
            if state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        path.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def _describe(cycle: list[str], graph: dict[str, dict[str, int]]) -> str:
    modules = _modules()
    return " -> ".join(f"{a} ({modules[a].relative_to(REPO)}:{graph[a][b]})" for a, b in zip(cycle, cycle[1:])) \
        + f" -> {cycle[-1]}"


def test_the_graph_sees_the_imports() -> None:
    """A check of the reader itself: the imports it must find, in every form, are there."""
    graph = _graph()
    assert "shail_sumo.commands" in graph["shail_sumo.cli"]  # from x import (a, b) at the top
    assert "shail_sumo.training.sweep" in graph["shail_sumo.cli"]  # inside cmd_sweep
    assert "shail_sumo.training.sweep.driver" in graph["shail_sumo.training.sweep"]  # a package re-exporting
    assert "converters.errors" in graph["converters.synthetic_scene.geometry"]
    assert "converters.errors" in graph["shail_sumo.errors"]  # the re-export
    assert "shail_sumo.evaluation.table" in graph["shail_sumo.training.sweep.report"]  # inside a function


def test_no_import_circle() -> None:
    graph = _graph()
    cycle = _cycle(graph)
    assert cycle is None, f"modules that import one another in a circle: {_describe(cycle, graph)}"


def test_the_circle_check_finds_one() -> None:
    graph = {"a": {"b": 1}, "b": {"c": 2}, "c": {"a": 3}, "d": {"a": 4}}
    assert _cycle(graph) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b": 1}, "b": {}}) is None


def _long_files() -> dict[str, int]:
    out = {}
    for folder in SIZED:
        for p in _sources(folder):
            n = len(p.read_text(encoding="utf-8").splitlines())
            if n > MAX_LINES:
                out[str(p.relative_to(REPO))] = n
    return out


def test_no_long_file_beyond_those_being_split() -> None:
    long = {f: n for f, n in _long_files().items() if f not in KNOWN_LONG}
    assert not long, f"source files over {MAX_LINES} lines (split them by what they do): {long}"


def test_no_source_file_over_800_lines() -> None:
    long = _long_files()
    assert not long, f"source files over {MAX_LINES} lines (split them by what they do): {long}"


def test_converters_import_no_more_of_shail_sumo() -> None:
    """What converters imports of shail_sumo shrinks only, toward nothing."""
    used = {t for name, targets in _graph().items() if name.split(".")[0] == "converters"
            for t in targets if t.split(".")[0] == "shail_sumo"}
    assert used <= set(KNOWN_CONVERTERS_IMPORTS), f"converters imports more of shail_sumo: {sorted(used)}"


def test_converters_import_nothing_of_shail_sumo() -> None:
    graph = _graph()
    modules = _modules()
    found = [f"{modules[name].relative_to(REPO)}:{line} imports {target}"
             for name, targets in sorted(graph.items()) if name.split(".")[0] == "converters"
             for target, line in sorted(targets.items()) if target.split(".")[0] == "shail_sumo"]
    assert not found, "converters stands below shail_sumo, yet: " + "; ".join(found)
