"""The package's import graph has no cycle: every ``import`` in the package's modules (at module level
or inside a function; not those under ``if TYPE_CHECKING:``, which never run) is an edge from the
importing module to the imported one, and no module reaches itself. A cycle is reported as the sorted
modules of its strongly connected component."""

from __future__ import annotations

import ast
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: The repository folders that hold the package's modules -> the package each installs as
#: (pyproject.toml package-dir: controllers/ is flightsim.controllers, ...).
FOLDERS = {
    "flightsim": "flightsim",
    **{
        folder: pkg
        for pkg, folder in tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"][
            "package-dir"
        ].items()
    },
}
PACKAGES = tuple(FOLDERS)


def module_name(path: Path) -> str:
    folder, *rest = path.relative_to(ROOT).with_suffix("").parts
    parts = [*FOLDERS[folder].split("."), *rest]
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _runtime_nodes(tree: ast.AST):
    """Every node of ``tree`` except the bodies of ``if TYPE_CHECKING:`` blocks."""
    todo = [tree]
    while todo:
        node = todo.pop()
        yield node
        if isinstance(node, ast.If) and getattr(node.test, "id", getattr(node.test, "attr", "")) == "TYPE_CHECKING":
            todo.extend(node.orelse)
            continue
        todo.extend(ast.iter_child_nodes(node))


def imported_names(path: Path):
    """The absolute module names of the imports in ``path`` that run (relative ones left out)."""
    for node in _runtime_nodes(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            yield node.module


def import_graph() -> dict[str, set[str]]:
    """Module -> the package's modules it imports (a ``from a import b`` counts ``a.b`` when that is a
    module, else ``a``)."""
    files = {module_name(p): p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for mod, path in files.items():
        is_pkg = path.name == "__init__.py"
        edges: set[str] = set()
        for node in _runtime_nodes(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = mod.split(".")[: len(mod.split(".")) - node.level + (1 if is_pkg else 0)]
                    base = ".".join(up + ([base] if base else []))
                names = [f"{base}.{a.name}" if f"{base}.{a.name}" in files else base for a in node.names]
            else:
                continue
            for name in names:
                while name and name not in files:  # a name inside a module: the module
                    name = name.rpartition(".")[0]
                if name and name != mod:
                    edges.add(name)
        graph[mod] = edges
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The graph's strongly connected components of more than one module (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_cycles_are_found():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_the_package_has_no_import_cycle():
    graph = import_graph()
    assert "flightsim.sim" in graph and "flightsim.events" in graph["flightsim.sim"]
    assert "flightsim.controllers" in graph["flightsim.controllers.pid"]
    assert "flightsim.controllers._backstepping" in graph["flightsim.controllers.nonlinear"]
    assert "flightsim.controllers" in graph["flightsim.assembly"]
    assert cycles(graph) == []


def test_nothing_imports_a_repository_folder_by_its_folder_name():
    """``controllers``, ``aircraft``, ... exist only inside flightsim once installed: an import of the bare
    name would fail there (and be missing from the graph above)."""
    bare = set(FOLDERS) - {"flightsim"}
    found = [
        (p.relative_to(ROOT).as_posix(), name)
        for folder in (*FOLDERS, "tests")
        for p in (ROOT / folder).rglob("*.py")
        for name in imported_names(p)
        if name.split(".")[0] in bare
    ]
    assert found == []


def test_the_loop_does_not_import_the_mcap_backend():
    assert "flightsim.log.mcap_sink" not in import_graph()["flightsim.sim"]


if __name__ == "__main__":  # python tests/test_import_graph.py: the cycles and the edge count
    g = import_graph()
    print(sum(map(len, g.values())), "edges;", len(g), "modules")
    for c in cycles(g):
        print("cycle:", " ".join(c))
