"""The package's layers (docs/architecture.md, "Layers"), held on its import graph: every ``import`` in the
package's modules, at module level, inside a function or under ``if TYPE_CHECKING:``, is an edge from
the importing module to the imported one, and no module reaches itself (a cycle is reported as the sorted
modules of its strongly connected component). An import inside a function (or a module-level
``__getattr__``, PEP 562) of one of the package's own modules is a deferral, allowed to keep a heavy
dependency (:data:`HEAVY`) off a path that does not need it: the test finds the heavy dependencies the
imported module loads that the importing module does not, and lists the deferrals that keep none off
(:data:`NOT_DEFERRING`, which may only shrink). A package's PEP 562 hook may also keep a higher layer
off the package's lower modules (:func:`lifting_hooks`: the package root's lazy API)."""

from __future__ import annotations

import ast
import functools
import tomllib
from pathlib import Path

import pytest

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


def imported_names(path: Path):
    """The absolute module names of the imports in ``path`` (relative ones left out)."""
    for node in ast.walk(_parse(path)):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            yield node.module


@functools.cache
def _parse(path: Path) -> ast.Module:
    return ast.parse(path.read_text(), str(path))


def _modules() -> dict[str, Path]:
    return {module_name(p): p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py")}


def _targets(mod: str, is_pkg: bool, node: ast.Import | ast.ImportFrom, files: dict[str, Path]) -> list[str]:
    """The modules an import names: the package's own (``from a import b`` is ``a.b`` when that is a
    module, else ``a``; a name inside a module is the module) and, for a third-party import, its top
    package."""
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names]
    else:
        base = node.module or ""
        if node.level:
            up = mod.split(".")[: len(mod.split(".")) - node.level + (1 if is_pkg else 0)]
            base = ".".join(up + ([base] if base else []))
        names = [f"{base}.{a.name}" if f"{base}.{a.name}" in files else base for a in node.names]
    out = []
    for name in names:
        own = name
        while own and own not in files:
            own = own.rpartition(".")[0]
        out.append(own or name.partition(".")[0])
    return out


def _is_type_checking(node: ast.AST) -> bool:
    return isinstance(node, ast.If) and getattr(node.test, "id", getattr(node.test, "attr", "")) == "TYPE_CHECKING"


def _imports(tree: ast.Module):
    """Every import statement of a module with where it is: ``"module"`` (runs on import),
    ``"function"`` (inside a function: a deferral) or ``"type_checking"`` (under ``if TYPE_CHECKING:`` at
    module level: never runs, but is a dependency all the same)."""
    todo = [(node, "module") for node in tree.body]
    while todo:
        node, where = todo.pop()
        if isinstance(node, ast.Import | ast.ImportFrom):
            yield node, where
        if where == "module" and isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda):
            where = "function"
        if where == "module" and _is_type_checking(node):
            todo.extend((child, "type_checking") for child in node.body)
            todo.extend((child, where) for child in node.orelse)
            continue
        todo.extend((child, where) for child in ast.iter_child_nodes(node))


def import_graph(where: str | None = None) -> dict[str, set[str]]:
    """Module -> the package's modules it imports: every import (``where`` None), or only those at
    ``where`` (:func:`_imports`)."""
    files = _modules()
    graph: dict[str, set[str]] = {}
    for mod, path in files.items():
        edges: set[str] = set()
        for node, at in _imports(_parse(path)):
            if where is None or at == where:
                edges.update(n for n in _targets(mod, path.name == "__init__.py", node, files) if n in files)
        edges.discard(mod)
        graph[mod] = edges
    return graph


#: The third-party packages heavy enough to defer (import time, a compiled extension, a server).
HEAVY = frozenset({"jsbsim", "scipy", "numba", "matplotlib", "ray", "foxglove"})


def heavy_loads() -> dict[str, frozenset[str]]:
    """Module -> the heavy packages importing it loads: its module-level imports, theirs, and those of
    the packages it sits in, transitively."""
    files = _modules()
    direct: dict[str, set[str]] = {}
    for mod, path in files.items():
        names = {
            n
            for node, where in _imports(_parse(path))
            if where == "module"
            for n in _targets(mod, path.name == "__init__.py", node, files)
        }
        parts = mod.split(".")
        names.update(".".join(parts[:k]) for k in range(1, len(parts)))  # its packages run first
        direct[mod] = names - {mod}
    out: dict[str, frozenset[str]] = {}
    for mod in files:
        seen, todo, found = set(), [mod], set()
        while todo:
            m = todo.pop()
            if m not in seen:
                seen.add(m)
                todo.extend(direct.get(m, ()))
                if m in HEAVY:
                    found.add(m)
        out[mod] = frozenset(found)
    return out


def deferrals() -> dict[tuple[str, str], frozenset[str]]:
    """(importing module, imported module) of each in-function import of the package's own modules ->
    the heavy packages it keeps off the importing module's import (empty: it keeps none off)."""
    heavy = heavy_loads()
    return {(mod, tgt): heavy[tgt] - heavy[mod] for mod, tgts in import_graph("function").items() for tgt in tgts}


def package_hooks() -> dict[tuple[str, str], frozenset[str]]:
    """(package, imported module) of each import of the package's own modules in a package ``__init__``'s
    module-level ``__getattr__`` (PEP 562) -> the package's modules. A package runs before each of its
    modules, so such an import moved to the package's module level would run on the import of every one
    of them (:func:`heavy_loads` follows the same rule)."""
    files = _modules()
    out: dict[tuple[str, str], frozenset[str]] = {}
    for pkg, path in files.items():
        if path.name != "__init__.py":
            continue
        held = frozenset(m for m in files if m.startswith(pkg + "."))
        for hook in _parse(path).body:
            if isinstance(hook, ast.FunctionDef) and hook.name == "__getattr__":
                for node in ast.walk(hook):
                    if isinstance(node, ast.Import | ast.ImportFrom):
                        out.update(((pkg, t), held) for t in _targets(pkg, True, node, files) if t in files)
    return out


def lifting_hooks() -> set[tuple[str, str]]:
    """The :func:`package_hooks` whose import keeps a higher layer off the package's lower modules: the
    imported module is in a layer above one of theirs, so at the package's module level it would be an
    upward import at run time (the package root's API, the top layer, on the import of
    ``flightsim.log.contract``)."""
    return {k for k, held in package_hooks().items() if any(layer_of(k[1]) > layer_of(m) for m in held)}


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


#: The layers, bottom first (docs/architecture.md, "Layers"): a module imports only modules of its own
#: layer or of a layer below (and none of its own layer's in a circle). A module is in the layer of the
#: longest name here that is it or a package holding it (:func:`_holds`; the package root holds nothing).
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    (
        "types and contracts",
        (
            "flightsim._version",
            "flightsim.errors",
            "flightsim.registry",
            "flightsim.resources",
            "flightsim.expressions",
            "flightsim.yaml_input",
            "flightsim.frames",
            "flightsim.geometry",
            "flightsim.atmosphere",
            "flightsim.airframe",
            "flightsim.aero",
            "flightsim.actuators",
            "flightsim.plants.base",
            "flightsim.plants.thrust",
            "flightsim.outcome",
            "flightsim.reference",
            "flightsim._reference_kernel",
            "flightsim.jsbsim_files",
            "flightsim.log",  # (the package: the sink interface)
            "flightsim.log.sink",
            "flightsim.log.derived",
            "flightsim.log.contract",
            "flightsim.log.clock",
            "flightsim.log.files",
            "flightsim.aircraft",  # (data)
            "flightsim.scenarios",
            "flightsim.sweeps",
        ),
    ),
    (
        "parts",
        (
            "flightsim.trim",
            "flightsim.control",
            "flightsim.controllers",
            "flightsim.plants",
            "flightsim.jsbsim_model",
            "flightsim.aircraft_interface",
            "flightsim.identify",
            "flightsim.faults",
            "flightsim.disturbances",
            "flightsim.network",
            "flightsim.margins",
            "flightsim.uncertainty",
            "flightsim.allocation",
            "flightsim.physical_checks",
            "flightsim.scaling",
        ),
    ),
    ("scenario", ("flightsim.scenario", "flightsim.events", "flightsim.distributions")),
    ("loop", ("flightsim.assembly", "flightsim.sim", "flightsim.multicore")),
    (
        "log writers, analysis, studies",
        (
            "flightsim.log.mcap_sink",
            "flightsim.log.mcap_writer",
            "flightsim.log.foxglove",
            "flightsim.log.foxglove_messages",
            "flightsim.log.live",
            "flightsim.log.reader",
            "flightsim.analysis",
            "flightsim.studies",
            "flightsim.campaigns",
            "flightsim.bench",
        ),
    ),
    (
        "CLI and API",
        (
            "flightsim",  # (the package itself only: its curated API, flightsim/__init__.py)
            "flightsim.api",
            "flightsim.cli",
            "flightsim.__main__",
            "flightsim.precompile",
        ),
    ),
)
#: The package: in :data:`LAYERS` it names only itself (its ``__init__``), not the modules it holds, so
#: that a new module is in no layer until it is placed in one.
ROOT_PACKAGE = "flightsim"


def _holds(name: str, mod: str) -> bool:
    """Whether the :data:`LAYERS` entry ``name`` is ``mod`` or a package holding it."""
    return mod == name or (name != ROOT_PACKAGE and mod.startswith(name + "."))


def layer_of(mod: str) -> int:
    """The index in :data:`LAYERS` of the layer that holds ``mod`` (KeyError: none does)."""
    best: tuple[int, int] | None = None
    for k, (_, names) in enumerate(LAYERS):
        for name in names:
            if _holds(name, mod) and (best is None or len(name) > best[0]):
                best = (len(name), k)
    if best is None:
        raise KeyError(f"{mod}: in no layer of LAYERS (add it to the layer it belongs in)")
    return best[1]


#: The in-function imports of the package's own modules that keep no heavy dependency off their path
#: (importing module -> imported modules), as found when the layers were first enforced (issue 29): most
#: keep the CLI's start and ``flightsim --help`` off numpy, pydantic and mcap, or go back to import
#: cycles since broken; none is a reason the layers accept. Each is to be moved to module level (which
#: the layers allow: none of them closes a cycle) and taken off this list; nothing may be added to it but
#: what cannot move without a change of behaviour, with the reason beside it (two CLI entries, int2).
NOT_DEFERRING: dict[str, set[str]] = {
    "flightsim.aircraft_interface": {"flightsim.plants.thrust"},
    "flightsim.airframe": {"flightsim.plants.thrust", "flightsim.resources"},
    "flightsim.analysis.bands": {"flightsim.scenario", "flightsim.yaml_input"},
    "flightsim.analysis.compare": {
        "flightsim.airframe",
        "flightsim.analysis.plots",
        "flightsim.errors",
        "flightsim.log.clock",
        "flightsim.log.foxglove",
        "flightsim.log.reader",
        "flightsim.log.sink",
        "flightsim.scenario",
    },
    "flightsim.analysis.plots": {"flightsim.aero", "flightsim.airframe", "flightsim.atmosphere", "flightsim.errors"},
    "flightsim.assembly": {"flightsim.aircraft_interface"},
    "flightsim.bench": {
        "flightsim.airframe",
        "flightsim.atmosphere",
        "flightsim.log.contract",
        "flightsim.log.foxglove",
        "flightsim.log.live",
        "flightsim.log.sink",
        "flightsim.plants.base",
        "flightsim.scenario",
    },
    "flightsim.campaigns.plots": {"flightsim.campaigns.runner"},
    "flightsim.campaigns.runner": {
        "flightsim.analysis.metrics",
        "flightsim.log.clock",
        "flightsim.log.foxglove",
        "flightsim.log.reader",
        "flightsim.log.sink",
        "flightsim.scenario",
    },
    "flightsim.cli": {
        "flightsim.analysis.bands",
        "flightsim.analysis.compare",
        "flightsim.analysis.metrics",
        "flightsim.analysis.plots",
        "flightsim.analysis.report",
        "flightsim.bench",
        "flightsim.campaigns.plots",
        "flightsim.campaigns.runner",
        "flightsim.campaigns.spec",
        "flightsim.log.foxglove",
        "flightsim.log.live",
        "flightsim.log.mcap_sink",
        "flightsim.log.reader",
        "flightsim.scenario",
        # Added when the branches of issues 29-30 met (int2), the two that cannot move: build_parser loads
        # the verbs' parsers and cmd_compare the API inside main()'s handling, so that a Ctrl-C while
        # they load (scenario, pydantic, numpy, mcap: a few tenths of a second) is one line and exit
        # 130, not a traceback (issue 30, tests/test_hostile_input.py
        # test_ctrl_c_while_the_verbs_load_is_one_line_and_130); at module level they would load before
        # main() runs. They go with the CLI's other entries here.
        "flightsim.api",
        "flightsim.studies.benchmark",
    },
    "flightsim.log.foxglove": {"flightsim.airframe", "flightsim.log.live"},
    "flightsim.log.reader": {"flightsim.errors", "flightsim.scenario"},
    "flightsim.plants": {"flightsim.aircraft_interface", "flightsim.plants.analytic"},
    "flightsim.scenario": {
        "flightsim.airframe",
        "flightsim.errors",
        "flightsim.uncertainty",
    },
    "flightsim.studies.claims": {"flightsim.analysis.compare", "flightsim.log.reader", "flightsim.scenario"},
    "flightsim.studies.fig5": {"flightsim.analysis.bands", "flightsim.analysis.compare", "flightsim.scenario"},
}


def test_cycles_are_found():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_the_package_has_no_import_cycle():
    graph = import_graph()
    assert "flightsim.sim" in graph and "flightsim.events" in graph["flightsim.sim"]
    assert "flightsim.controllers" in graph["flightsim.controllers.pid"]
    assert "flightsim.controllers._backstepping" in graph["flightsim.controllers.nonlinear"]
    assert "flightsim.controllers" in graph["flightsim.assembly"]
    # the three kinds of import are all edges: a type-check-only one, an in-function one
    assert "flightsim.scenario" in graph["flightsim.log.foxglove"]  # (if TYPE_CHECKING)
    assert "flightsim.controllers" in graph["flightsim.scenario"]  # (in _check_controller)
    assert cycles(graph) == []


def upward_imports(graph: dict[str, set[str]]) -> list[str]:
    """The edges of ``graph`` from a module to one of a higher layer, as text."""
    return sorted(
        f"{a} ({LAYERS[layer_of(a)][0]}) -> {b} ({LAYERS[layer_of(b)][0]})"
        for a, targets in graph.items()
        for b in targets
        if layer_of(b) > layer_of(a)
    )


def test_every_import_goes_to_its_own_layer_or_below():
    graph = import_graph()
    unplaced = [m for m in graph if not any(_holds(n, m) for _, ns in LAYERS for n in ns)]
    assert unplaced == [], "modules in no layer of LAYERS"
    assert upward_imports(graph) == []
    assert layer_of("flightsim.controllers.pid") == layer_of("flightsim.control") < layer_of("flightsim.scenario")
    assert layer_of("flightsim.log.sink") < layer_of("flightsim.sim") < layer_of("flightsim.log.mcap_sink")


def test_the_layer_check_finds_an_upward_import():
    assert layer_of("flightsim.plants.analytic") == 1 and layer_of("flightsim.plants.base") == 0
    top = len(LAYERS) - 1
    assert layer_of("flightsim") == layer_of("flightsim.api") == layer_of("flightsim.cli") == top
    with pytest.raises(KeyError, match="flightsim.unplaced: in no layer"):  # the package root holds nothing
        layer_of("flightsim.unplaced")
    assert upward_imports({"flightsim.scenario": {"flightsim.api"}}) == [
        "flightsim.scenario (scenario) -> flightsim.api (CLI and API)"
    ]
    assert upward_imports({"flightsim.plants.analytic": {"flightsim.plants.base"}}) == []
    assert upward_imports({"flightsim.reference": {"flightsim.scenario"}}) == [
        "flightsim.reference (types and contracts) -> flightsim.scenario (scenario)"
    ]


def test_imports_are_sorted_by_where_they_run():
    tree = ast.parse(
        "import a\nif TYPE_CHECKING:\n    import b\nelse:\n    import c\n"
        "def f():\n    import d\n    if TYPE_CHECKING:\n        import e\n"
        "class K:\n    import g\n    def m(self):\n        import h\n"
    )
    found = {node.names[0].name: where for node, where in _imports(tree)}
    assert found == {
        "a": "module",
        "b": "type_checking",
        "c": "module",
        "d": "function",
        "e": "function",
        "g": "module",
        "h": "function",
    }


def test_the_heavy_packages_are_found_through_the_module_level_imports():
    heavy = heavy_loads()
    assert heavy["flightsim.plants.jsbsim_plant"] >= {"jsbsim"}
    assert "scipy" in heavy["flightsim.trim"] and "scipy" in heavy["flightsim.sim"]  # (sim -> assembly -> trim)
    assert "numba" in heavy["flightsim.controllers._ftc_kernel"]
    assert heavy["flightsim.log.contract"] == frozenset()
    assert "matplotlib" not in heavy["flightsim.analysis.plots"]  # it imports matplotlib in its functions


def test_every_in_function_import_of_the_package_keeps_a_heavy_dependency_off_its_path():
    """An in-function import of one of the package's modules is there to keep a heavy package off the
    importing module's import (flightsim.reference's of its numba kernel, the CLI's of the loop and
    its scipy), or is a package's PEP 562 hook that keeps a higher layer off the package's lower modules
    (:func:`lifting_hooks`); the others are the list :data:`NOT_DEFERRING`, which may only shrink."""
    found: dict[str, set[str]] = {}
    lifting = lifting_hooks()
    for (mod, tgt), keeps_off in deferrals().items():
        if not keeps_off and (mod, tgt) not in lifting:
            found.setdefault(mod, set()).add(tgt)
    assert deferrals()[("flightsim.reference", "flightsim._reference_kernel")] >= {"numba"}
    # flightsim's PEP 562 hook keeps the API (the top layer) off every module's import; it keeps no heavy
    # package off (flightsim.api defers the loop and the controllers itself, tests/test_api.py)
    assert ("flightsim", "flightsim.api") in lifting and deferrals()[("flightsim", "flightsim.api")] == frozenset()
    assert deferrals()[("flightsim.api", "flightsim.sim")] >= {"scipy"}
    new = {m: sorted(t - NOT_DEFERRING.get(m, set())) for m, t in found.items() if t - NOT_DEFERRING.get(m, set())}
    assert new == {}, "in-function imports that keep no heavy package off (import them at module level)"
    gone = {m: sorted(t - found.get(m, set())) for m, t in NOT_DEFERRING.items() if t - found.get(m, set())}
    assert gone == {}, "moved to module level or deferring for a reason now: take them off NOT_DEFERRING"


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
    for (mod, tgt), keeps_off in sorted(deferrals().items()):
        print("deferred:", mod, "->", tgt, "keeps off", ", ".join(sorted(keeps_off)) or "nothing")
