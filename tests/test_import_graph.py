"""The modules of ``msdm_drake`` import each other without a circle.

Every ``import`` / ``from ... import`` of an ``msdm_drake`` module counts, wherever it is in
the file: at module level, inside ``if TYPE_CHECKING:`` and inside functions (an import
delayed into a function breaks a circle at run time only; each module should depend on the
modules below it alone).
"""

import ast
from pathlib import Path

import msdm_drake

PACKAGE = Path(msdm_drake.__file__).resolve().parent


def module_name(path: Path) -> str:
    """``msdm_drake.planning.policies`` of ``.../msdm_drake/planning/policies.py`` (a
    package's ``__init__.py`` is the package)."""
    parts = ("msdm_drake",) + path.relative_to(PACKAGE).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imported_modules(path: Path, name: str, modules: set[str]) -> set[str]:
    """The ``msdm_drake`` modules that the file ``path`` (module ``name``) imports."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()

    def add(target: str) -> None:
        # The module itself, else the package (or module) that holds the imported name.
        while target and target not in modules:
            target = target.rpartition(".")[0]
        if target and target != name:
            found.add(target)

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "msdm_drake":
                    add(alias.name)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            if source.split(".")[0] != "msdm_drake":
                continue
            for alias in node.names:
                candidate = f"{source}.{alias.name}"
                add(candidate if candidate in modules else source)
    return found


def import_graph() -> dict[str, set[str]]:
    """Module -> the ``msdm_drake`` modules it imports."""
    files = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}
    modules = set(files)
    return {name: imported_modules(path, name, modules) for name, path in files.items()}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import circle ``[a, b, ..., a]``, or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done.
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            if nxt not in state:
                cycle = visit(nxt)
                if cycle:
                    return cycle
        path.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            cycle = visit(node)
            if cycle:
                return cycle
    return None


def test_find_cycle_reports_a_circle():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b", "c"}, "b": {"c"}, "c": set()}) is None


def test_the_graph_sees_every_kind_of_import():
    graph = import_graph()
    assert "msdm_drake.planning.policies" in graph
    # A module-level "from msdm_drake.x import name" and "from msdm_drake.pkg import module".
    assert "msdm_drake.mapping.belief" in graph["msdm_drake.planning.policies"]
    assert "msdm_drake.errors" in graph["msdm_drake.planning.policy_config"]


def test_no_import_cycles():
    graph = import_graph()
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle)
