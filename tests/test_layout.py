"""The package layout's rules, read from the source with ``ast``.

glemu's modules form a graph: an edge for every ``import`` and ``from ... import``, at module
level or inside a function, relative imports resolved, ``from package import name`` an edge to
``package.name`` when that is a module and to ``package`` otherwise. Imports under
``if TYPE_CHECKING:`` count too. The implicit import of a module's parent packages is not an
edge (every module would otherwise be in a cycle with a package ``__init__`` that imports it).

- No cycle in that graph.
- The pipeline packages (``core``, ``vertex``, ``primitive``, ``raster``, ``fragment``,
  ``framebuffer``, ``jit``, ``pixels``) import none of the layers above them: ``glemu``
  itself, ``api``, ``GL``, ``GLU``, ``GLUT``, ``pyopengl``, ``pyopengl_hook``, ``cli``,
  ``reference``.
- No module takes another module's private name (one starting with ``_``): not by
  ``from module import _name``, nor as ``module._name`` of a module it imported. A private
  *module* (``GLUT/_api.py``) may be imported by the modules of its own package only;
  ``pyopengl/_bytes.py`` is PyOpenGL's ``OpenGL._bytes``, which PyOpenGL's own GL and GLUT
  packages import, so the PyOpenGL-facing packages may import it (``MIRRORED``).
- ``glemu.cli`` and ``glemu render`` do not import the Mesa reference harness.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "glemu"

PIPELINE = ("core", "vertex", "primitive", "raster", "fragment", "framebuffer", "jit", "pixels")
UPPER = ("api", "GL", "GLU", "GLUT", "pyopengl", "pyopengl_hook", "cli", "reference")

# Private modules named after PyOpenGL's, and the packages that may import them.
MIRRORED = {"glemu.pyopengl._bytes": ("glemu.GL", "glemu.GLU", "glemu.GLUT", "glemu.pyopengl")}
# (importer, private name): why it stays for now.


def module_names() -> dict[str, Path]:
    """Every module of glemu by dotted name (a package by its own name)."""
    names = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        names[".".join(parts)] = path
    return names


MODULES = module_names()


def _package_of(module: str) -> str:
    """The package a relative import in ``module`` is relative to."""
    is_package = MODULES[module].name == "__init__.py"
    return module if is_package else module.rpartition(".")[0]


def _resolve(module: str, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = _package_of(module).split(".")
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


class Import:
    """One imported glemu module, or one name taken from a glemu module."""

    def __init__(self, importer: str, target: str, name: str | None, line: int) -> None:
        self.importer, self.target, self.name, self.line = importer, target, name, line

    def __str__(self) -> str:
        what = f"{self.target}.{self.name}" if self.name else self.target
        return f"{self.importer} (line {self.line}) imports {what}"


def imports_of(module: str) -> tuple[list[Import], list[Import]]:
    """The imports of ``module`` (module targets; a name's module when the name is not a
    module), and the private attributes it reads from modules it imported."""
    tree = ast.parse(MODULES[module].read_text(), str(MODULES[module]))
    found: list[Import] = []
    aliases: dict[str, str] = {}  # local name -> glemu module it is bound to
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in MODULES:
                    found.append(Import(module, alias.name, None, node.lineno))
                    if alias.asname:
                        aliases[alias.asname] = alias.name
        elif isinstance(node, ast.ImportFrom):
            source = _resolve(module, node)
            if source.split(".")[0] != "glemu":
                continue
            for alias in node.names:
                submodule = f"{source}.{alias.name}"
                if submodule in MODULES:
                    found.append(Import(module, submodule, None, node.lineno))
                    aliases[alias.asname or alias.name] = submodule
                else:
                    found.append(Import(module, source, alias.name, node.lineno))
    private_reads = []
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in aliases
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
            and f"{aliases[node.value.id]}.{node.attr}" not in MODULES
        ):
            target = aliases[node.value.id]
            private_reads.append(Import(module, target, node.attr, node.lineno))
    return found, private_reads


def graph() -> dict[str, set[str]]:
    edges: dict[str, set[str]] = defaultdict(set)
    for module in MODULES:
        for found in imports_of(module)[0]:
            if found.target != module:
                edges[module].add(found.target)
    return edges


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan), sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in sorted(edges.get(node, ())):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                components.append(sorted(component))

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10 * len(MODULES)))
    for node in sorted(MODULES):
        if node not in index:
            visit(node)
    return components


def _cycle_through(component: list[str], edges: dict[str, set[str]]) -> list[str]:
    """A path from the component's first module back to itself, inside the component."""
    start, members = component[0], set(component)
    paths = {start: [start]}
    queue = [start]
    while queue:
        node = queue.pop(0)
        for target in sorted(edges.get(node, set()) & members):
            if target == start:
                return paths[node] + [start]
            if target not in paths:
                paths[target] = paths[node] + [target]
                queue.append(target)
    return component


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def test_every_module_is_seen():
    assert "glemu.GL" in MODULES and len(MODULES) > 50


def test_no_import_cycle():
    edges = graph()
    found = [
        f"{' -> '.join(_cycle_through(c, edges))} (modules in the cycles: {', '.join(c)})"
        for c in cycles(edges)
    ]
    assert not found, "import cycles:\n" + "\n".join(found)


def test_the_pipeline_imports_no_upper_layer():
    bad = [
        str(found)
        for module in MODULES
        if _layer(module) in PIPELINE
        for found in imports_of(module)[0]
        if found.target == "glemu" or _layer(found.target) in UPPER
    ]
    assert not bad, "the pipeline imports an upper layer:\n" + "\n".join(bad)


def _private_module(module: str) -> str | None:
    """The package a module is private to, when a part of its name starts with ``_``."""
    parts = module.split(".")
    for i, part in enumerate(parts):
        if part.startswith("_") and not part.startswith("__"):
            return ".".join(parts[:i])
    return None


def _inside(module: str, package: str | None) -> bool:
    return package is not None and (module == package or module.startswith(f"{package}."))


def test_no_private_name_is_imported_across_modules():
    bad = []
    for module in MODULES:
        taken, read = imports_of(module)
        for found in taken + read:
            if found.target == module:
                continue
            if found.name and found.name.startswith("_") and not found.name.startswith("__"):
                bad.append(str(found))
            owner = _private_module(found.target)
            allowed = (owner, *MIRRORED.get(found.target, ()))
            if owner is not None and not any(_inside(module, p) for p in allowed):
                bad.append(f"{found} (a module private to {owner})")
    assert not bad, "private names used across modules:\n" + "\n".join(bad)


def _modules_loaded(code: str) -> list[str]:
    probe = f"{code}\nimport sys\nprint('\\n'.join(sorted(sys.modules)))"
    result = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT, check=True
    )
    return result.stdout.split()


def _harness(modules: list[str]) -> list[str]:
    return [m for m in modules if m == "glemu.reference" or m.startswith("glemu.reference.")]


def test_the_command_line_does_not_import_the_mesa_harness():
    assert not _harness(_modules_loaded("import glemu.cli.main"))


def test_glemu_render_does_not_import_the_mesa_harness(tmp_path):
    output = tmp_path / "demo.png"
    code = (
        "import glemu.cli.main\n"
        f"assert glemu.cli.main.main(['render', '--size', '16x12', {str(output)!r}]) == 0"
    )
    loaded = _modules_loaded(code)
    assert output.is_file()
    assert "glemu.GL" in loaded and not _harness(loaded)
