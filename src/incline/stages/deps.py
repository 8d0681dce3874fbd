"""The source files of the `incline` modules a stage imports, transitively, found by reading the
source (nothing is imported or run), so that a rule can list them as inputs and an edit to any of
them reruns exactly the jobs that use it.

Public: code_files, write_stamp.
An import counts wherever it is written (at the top, inside a function, lazily), together with the
packages it runs (each parent's __init__.py) and the data files shipped in those packages' folders
(a style sheet). A module named only at run time (importlib.import_module, an engine picked by name)
is invisible to this reading: the rule passes it as one more root.
"""
import ast
import functools
import hashlib
from pathlib import Path

from incline import output

PACKAGE = "incline"


def code_files(*roots, src="src"):
    """Sorted paths (under src, as given) of every file the modules `roots` depend on.

    roots: dotted module names, e.g. "incline.stages.simulate", "incline.dem3d".
    src: the folder holding the `incline` package, as the rules name it.
    """
    return sorted(_closure(tuple(roots), str(src)))


def write_stamp(files, path):
    """Write the SHA-256 of each file, one `digest  path` line per file in the order given, to path.

    A rule's code files reach its jobs through this one stamp instead of a list of inputs per job: the
    scheduler's work per pass grows with every ready job's inputs (tens of source files times hundreds of
    batches), and the stamp changes exactly when one of the files does.
    """
    lines = [f"{hashlib.sha256(Path(f).read_bytes()).hexdigest()}  {f}\n" for f in files]
    output.write_text(path, "".join(lines))


@functools.cache
def _closure(roots, src):
    src = Path(src)
    seen, files, todo = set(), set(), list(roots)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        path = _module_file(src, name)
        if path is None:
            raise ModuleNotFoundError(f"deps: {name} is not a module under {src}")
        files.add(str(path))
        if path.name == "__init__.py":
            files.update(str(p) for p in sorted(path.parent.iterdir()) if _is_data(p))
        todo.extend(_parents(name))
        todo.extend(_imports(src, name, path))
    return frozenset(files)


def _module_file(src, name):
    base = src.joinpath(*name.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _is_data(path):
    return path.is_file() and path.suffix not in (".py", ".pyc") and not path.name.startswith(".")


def _parents(name):
    parts = name.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts))]


# Each file is parsed once per process: a workflow asks for the closures of many stages, and they share
# most of their modules (parsing them again for each stage was half of planning the tiny workflow).
@functools.cache
def _imports(src, name, path):
    """The incline modules that the file of module `name` imports (a tuple)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            found += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = _absolute(node.module, node.level, package)
            found.append(base)
            # `from incline import beds` imports a module; `from incline.fit import model_L`, a name
            found += [f"{base}.{alias.name}" for alias in node.names
                      if _module_file(src, f"{base}.{alias.name}") is not None]
    return tuple(m for m in found if m == PACKAGE or m.startswith(PACKAGE + "."))


def _absolute(module, level, package):
    if level == 0:
        return module
    parts = package.split(".")
    base = ".".join(parts[: len(parts) - (level - 1)])
    return f"{base}.{module}" if module else base
