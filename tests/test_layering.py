"""The package's layering: the library never imports geoik.evaluation, and the evaluation
imports downward only, at module level, without cycles."""

import ast
import pathlib
import subprocess
import sys

import geoik

ROOT = pathlib.Path(geoik.__file__).parent
OPTIONAL = {"eaik", "ik_geo", "ssik", "ur_analytic_ik", "matplotlib"}  # may be imported where used


def _imports(path):
    """(module-level imports, imports inside functions) of a file, as (level, name) pairs:
    `from ..x import y` -> (2, "x"), `from . import y` -> (1, "y"), `import a.b` -> (0, "a.b")."""
    top, inner = [], []
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found = [(0, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            found = ([(node.level, node.module)] if node.module else
                     [(node.level, a.name) for a in node.names])
        else:
            continue
        (top if node in tree.body else inner).extend(found)
    return top, inner


def test_the_library_never_imports_the_evaluation():
    for path in ROOT.glob("*.py"):
        if path.name == "__main__.py":  # `python -m geoik`: the entry point, imported by nothing
            continue
        top, inner = _imports(path)
        for level, name in top + inner:
            assert "evaluation" not in (name or ""), f"{path.name} imports {name}"
    code = "import sys, geoik; print('geoik.evaluation' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_the_evaluation_imports_downward_without_cycles():
    graph = {}
    for path in (ROOT / "evaluation").glob("*.py"):
        top, inner = _imports(path)
        for level, name in inner:
            assert level == 0 and name.split(".")[0] in OPTIONAL, \
                f"{path.name}: import of {name} inside a function"
        graph[path.stem] = {name.split(".")[0] for level, name in top if level == 1}
    # Kahn's order: a module is placed once all it imports are; a cycle leaves some unplaced.
    placed = set()
    while len(placed) < len(graph):
        ready = {m for m, deps in graph.items() if m not in placed and deps <= placed}
        assert ready, f"import cycle among {sorted(set(graph) - placed)}"
        placed |= ready
