"""bench/'s import graph, read with ast (every import statement, also those
inside functions: a lazy import closes a cycle as well), and its cycles."""

import ast
from pathlib import Path


def module_files(bench):
    """{module name: file} of bench/*.py and its packages' modules (peers3d.x)."""
    mods = {p.stem: p for p in Path(bench).glob("*.py")}
    for init in Path(bench).glob("*/__init__.py"):
        pkg = init.parent.name
        mods[pkg] = init
        mods.update({f"{pkg}.{p.stem}": p for p in init.parent.glob("*.py") if p.stem != "__init__"})
    return mods


def import_graph(bench):
    """{module: set of bench modules it imports}."""
    mods = module_files(bench)
    graph = {}
    for name, path in mods.items():
        pkg = name if path.name == "__init__.py" else name.rpartition(".")[0]
        deps = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                deps.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:  # from . import x, from .x import y
                    up = pkg.split(".")[:len(pkg.split(".")) - node.level + 1] if pkg else []
                    base = ".".join(up + ([base] if base else []))
                deps.add(base)
                deps.update(f"{base}.{a.name}" for a in node.names)  # from pkg import module
        graph[name] = {d for d in deps if d in mods and d != name}
    return graph


def find_cycles(graph):
    """Cycles of a graph {node: successors}, each as [a, b, ..., a]; [] if acyclic."""
    cycles, state, stack = [], {}, []

    def visit(n):
        state[n] = "open"
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == "open":
                cycles.append(stack[stack.index(m):] + [m])
            elif m not in state:
                visit(m)
        stack.pop()
        state[n] = "done"
    for n in sorted(graph):
        if n not in state:
            visit(n)
    return cycles


def import_cycles(bench):
    return find_cycles(import_graph(bench))
