"""The package's import graph has no circle (the layer order itself is ``lint-imports``'s contract)."""

from __future__ import annotations

import grimp


def _cycles(graph: grimp.ImportGraph, package: str) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan's algorithm)."""
    modules = sorted(m for m in graph.modules if m == package or m.startswith(package + "."))
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[list[str]] = []

    def visit(module: str) -> None:
        index[module] = low[module] = len(index)
        stack.append(module)
        on_stack.add(module)
        for imported in sorted(graph.find_modules_directly_imported_by(module)):
            if imported not in index:
                if not imported.startswith(package):
                    continue
                visit(imported)
                low[module] = min(low[module], low[imported])
            elif imported in on_stack:
                low[module] = min(low[module], index[imported])
        if low[module] == index[module]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == module:
                    break
            if len(component) > 1:
                components.append(sorted(component))

    for module in modules:
        if module not in index:
            visit(module)
    return components


def test_gaitlab_imports_have_no_circle():
    graph = grimp.build_graph("gaitlab", include_external_packages=False)
    assert _cycles(graph, "gaitlab") == []


def test_a_circle_is_found():
    """The check itself: an added edge back from a low module to a high one is a circle."""
    graph = grimp.build_graph("gaitlab", include_external_packages=False)
    graph.add_import(importer="gaitlab.learn.policy", imported="gaitlab.learn.train")
    cycles = _cycles(graph, "gaitlab")
    assert any({"gaitlab.learn.policy", "gaitlab.learn.train"} <= set(c) for c in cycles)
