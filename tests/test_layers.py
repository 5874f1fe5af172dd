"""The import contract of ``src/surmount``: the layers of ``docs/architecture.md``, checked over the
import graph, and the rule for imports inside functions.

``LAYERS`` is where the layer order is declared (the only place; ``docs/architecture.md``'s table is
checked against it). A module may import its own layer and the layers below it, never one above;
a family's modules (``envs/<family>/``) are imported only by the family and by ``envs/__init__.py``.
Every ``import`` counts: at the top of a module, under ``if TYPE_CHECKING:`` and inside functions.

An import inside a function is allowed only for an optional or heavy dependency
(``LAZY_DEPENDENCIES``), marked on its line with ``# lazy: <dependency>`` (the top-level package it
imports), or, for a ``surmount`` module whose import at the top would close a cycle,
``# lazy: cycle`` (prefer removing the cycle).

The checker reads source text only (``ast``): it imports nothing, so it runs in the fast default
``pytest`` run, without torch or a simulator. ``python tests/test_layers.py`` prints every
violation with no allowance (what ``ALLOWED_BREAKS`` and ``ALLOWED_LOCAL`` let through).
"""

from __future__ import annotations

import ast
import io
import re
import tokenize
from collections import Counter
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[1]
SRC = ROOT / "src"
PACKAGE = "surmount"

LAYERS: tuple[tuple[str, ...], ...] = (
    ("errors",),
    ("io", "registry", "seeds", "config", "plugins"),
    ("symbolic",),
    ("planning",),
    ("detection", "goals", "world"),
    ("executors",),
    ("agent",),
    ("novelties",),
    ("envs",),
    ("learning",),
    ("experiments",),
    ("cli", "__init__"),
)
"""Lowest first. Each name is a subpackage or a top-level module of ``surmount`` (``__init__`` is
the package's own ``__init__.py``: importing ``surmount`` registers the Gymnasium environments, so it
sits above ``envs``). A module may import any module of its own layer or of a lower one."""

LAZY_DEPENDENCIES = frozenset(
    {
        # torch, and what imports torch (seconds to import)
        "torch",
        "stable_baselines3",
        "sb3_contrib",
        "pink",
        # the simulators (`import surmount` imports none: see surmount/__init__.py)
        "robosuite",
        "mujoco",
        "numba",
        # the optional extras of pyproject.toml: driving, fast-downward, ray
        "metadrive",
        "panda3d",
        "cv2",
        "unified_planning",
        "up_fast_downward",
        "ray",
        # heavy (0.1-0.4 s) and needed by one command each, or (pddl, lark) by parsing only,
        # while `import surmount` imports symbolic.pddl_io
        "matplotlib",
        "optuna",
        "scipy",
        "pddl",
        "lark",
    }
)
"""Top-level packages that a function may import lazily, marked ``# lazy: <package>``."""

SEAM = "envs"
"""The subpackage whose subpackages are the families (``envs/pickplace``, ``envs/driving``): a
family's modules are imported only by the family itself and by ``envs/__init__.py``, which
registers it (architecture.md: a generic module never imports a family)."""

CYCLE = "cycle"
LAZY_MARK = re.compile(r"#\s*lazy:\s*([\w.]+)")

# The current violations in files whose owners are cleaning them (issue 34). Each count must match
# exactly: a file with fewer violations than allowed fails too, so the allowance only shrinks.
ALLOWED_BREAKS: Mapping[tuple[str, str], str] = {}
"""(file under src/surmount, imported module) -> why it is allowed for now."""

ALLOWED_LOCAL: Mapping[str, int] = {
    # files that other parts of issue 34 rewrite (the switches, the stages, the CLI): their
    # owners move these imports to the top or mark them; each count is exact
}
"""File under src/surmount -> how many imports inside functions it has now that break the rule."""


@dataclass(frozen=True)
class Import:
    """One imported module, where it is imported and how."""

    path: str  # relative to src, e.g. surmount/envs/family.py
    line: int
    importer: str  # dotted name of the importing module
    target: str  # dotted name of the imported module
    statement: str
    local: bool  # inside a function
    typing_only: bool  # under ``if TYPE_CHECKING:`` (not run)
    mark: str | None  # what ``# lazy: ...`` names on the statement's lines


def module_name(path: Path, src: Path) -> str:
    """The dotted name of the module at ``path`` (a package's ``__init__.py``: the package)."""
    parts = list(path.relative_to(src).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _marks(text: str) -> dict[int, str]:
    found = {}
    for tok in tokenize.generate_tokens(io.StringIO(text).readline):
        if tok.type == tokenize.COMMENT and (m := LAZY_MARK.search(tok.string)):
            found[tok.start[0]] = m.group(1)
    return found


def _targets(node: ast.Import | ast.ImportFrom, importer: str, is_package: bool, src: Path) -> list[str]:
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    module = node.module or ""
    if node.level:
        base = importer.split(".")
        base = base[: len(base) - node.level + (1 if is_package else 0)]
        module = ".".join([*base, module] if module else base)
    folder = src.joinpath(*module.split("."))  # `from surmount.envs import family` imports a module
    return [f"{module}.{a.name}" if _is_module(folder / a.name) else module for a in node.names]


def _is_module(path: Path) -> bool:
    return path.is_dir() or path.with_suffix(".py").is_file()


def _is_type_checking(node: ast.AST) -> bool:
    return isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)


def imports(path: Path, src: Path) -> Iterator[Import]:
    """Every import of one file, with its scope (a function, TYPE_CHECKING) and its lazy mark."""
    text = path.read_text()
    tree = ast.parse(text, filename=str(path))
    marks = _marks(text)
    importer = module_name(path, src)
    rel = path.relative_to(src).as_posix()

    def walk(node: ast.AST, local: bool, typing_only: bool) -> Iterator[Import]:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.Import | ast.ImportFrom):
                lines = range(child.lineno, (child.end_lineno or child.lineno) + 1)
                mark = next((marks[n] for n in lines if n in marks), None)
                for target in dict.fromkeys(_targets(child, importer, path.name == "__init__.py", src)):
                    yield Import(
                        rel, child.lineno, importer, target, ast.unparse(child), local, typing_only, mark
                    )
            in_function = local or isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef)
            yield from walk(child, in_function, typing_only or _is_type_checking(child))

    yield from walk(tree, False, False)


def layer_of(module: str, layers: tuple[tuple[str, ...], ...], package: str) -> tuple[int, str] | None:
    """(index, unit) of a module of ``package``; None for a module outside it; (-1, unit) for a
    unit that ``layers`` does not declare."""
    parts = module.split(".")
    if parts[0] != package:
        return None
    unit = parts[1] if len(parts) > 1 else "__init__"
    for i, names in enumerate(layers):
        if unit in names:
            return i, unit
    return -1, unit


class Graph:
    """The imports of every module of a package, and what importing one of them runs."""

    def __init__(self, src: Path, package: str):
        self.package = package
        self.imports = [imp for path in sorted((src / package).rglob("*.py")) for imp in imports(path, src)]
        self._eager: dict[str, set[str]] = {}
        for imp in self.imports:
            self._eager.setdefault(imp.importer, set())
            if not (imp.local or imp.typing_only):
                self._eager[imp.importer].add(imp.target)
        self._brings: dict[str, frozenset[str]] = {}

    def brings(self, module: str) -> frozenset[str]:
        """The top-level packages outside ``package`` that ``import module`` imports, through its
        parent packages and every module it imports at its top."""
        if module.split(".")[0] != self.package:
            return frozenset({module.split(".")[0]})
        if module in self._brings:
            return self._brings[module]
        self._brings[module] = frozenset()  # a cycle adds nothing new
        parts = module.split(".")
        runs = {".".join(parts[:i]) for i in range(1, len(parts))} | self._eager.get(module, set())
        found = frozenset().union(*(self.brings(m) for m in runs if m != module))
        self._brings[module] = found
        return found


def check(
    src: Path,
    package: str = PACKAGE,
    layers: tuple[tuple[str, ...], ...] = LAYERS,
    lazy: frozenset[str] = LAZY_DEPENDENCIES,
    allowed_breaks: Mapping[tuple[str, str], str] = ALLOWED_BREAKS,
    allowed_local: Mapping[str, int] = ALLOWED_LOCAL,
) -> list[str]:
    """The violations of the contract in ``src/<package>``, one line each: ``file:line: what``."""
    graph = Graph(src, package)
    seam = src / package / SEAM
    families = {f"{package}.{SEAM}.{d.name}" for d in seam.glob("*/") if (d / "__init__.py").is_file()}
    errors: list[str] = []
    local_counts: Counter[str] = Counter()
    seen_breaks: set[tuple[str, str]] = set()
    reported: set[tuple[str, int]] = set()  # one report for each statement
    for imp in graph.imports:
        errors += _layer_errors(imp, package, layers, allowed_breaks, seen_breaks)
        errors += _family_errors(imp, package, families)
        problem = _local_problem(imp, package, lazy, graph)
        if problem is None or (imp.path, imp.line) in reported:
            continue
        reported.add((imp.path, imp.line))
        key = imp.path.removeprefix(f"{package}/")
        if key in allowed_local:
            local_counts[key] += 1
        else:
            errors.append(f"src/{imp.path}:{imp.line}: `{imp.statement}` inside a function: {problem}")
    for key, allowed in allowed_local.items():
        if local_counts[key] != allowed:
            errors.append(
                f"src/{package}/{key}: {local_counts[key]} imports inside functions break the lazy-import rule, "
                f"ALLOWED_LOCAL says {allowed}: set it to {local_counts[key]} (or remove the entry at 0)"
            )
    for stale in set(allowed_breaks) - seen_breaks:
        errors.append(f"src/{package}/{stale[0]} no longer imports {stale[1]}: remove it from ALLOWED_BREAKS")
    return errors


def _layer_errors(
    imp: Import,
    package: str,
    layers: tuple[tuple[str, ...], ...],
    allowed_breaks: Mapping[tuple[str, str], str],
    seen_breaks: set[tuple[str, str]],
) -> list[str]:
    """The layer break of one import, unless it is allowed (then it is noted as seen)."""
    mine, theirs = layer_of(imp.importer, layers, package), layer_of(imp.target, layers, package)
    if mine is None or theirs is None:
        return []
    for i, unit in (mine, theirs):
        if i < 0:
            return [f"src/{imp.path}:{imp.line}: {package}.{unit} is in no layer: declare it in LAYERS"]
    if theirs[0] <= mine[0]:
        return []
    key = (imp.path.removeprefix(f"{package}/"), imp.target)
    if key in allowed_breaks:
        seen_breaks.add(key)
        return []
    return [
        f"src/{imp.path}:{imp.line}: layer break: {imp.importer} (layer {mine[0]}, {mine[1]}) imports "
        f"{imp.target} (layer {theirs[0]}, {theirs[1]}); a module may import only its own layer or a "
        "lower one (LAYERS in tests/test_layers.py)"
    ]


def _family_errors(imp: Import, package: str, families: set[str]) -> list[str]:
    """A generic module that imports a family's module."""
    family = next((f for f in families if imp.target == f or imp.target.startswith(f"{f}.")), None)
    if family is None or imp.importer == f"{package}.{SEAM}" or imp.importer.startswith(f"{family}."):
        return []
    if imp.importer == family:
        return []
    return [
        f"src/{imp.path}:{imp.line}: {imp.importer} imports the family {family}: a generic module never "
        f"imports a family; the family hands over what is specific through {package}.{SEAM}.family.EnvFamily"
    ]


def _local_problem(imp: Import, package: str, lazy: frozenset[str], graph: Graph) -> str | None:
    """Why an import inside a function breaks the lazy-import rule (None: it keeps it)."""
    if not imp.local:
        return None
    if imp.mark == CYCLE:
        return (
            None if imp.target.split(".")[0] == package else f"`# lazy: cycle` is for a {package} module only"
        )
    heavy = sorted(graph.brings(imp.target) & lazy)
    if imp.mark in heavy and imp.mark in graph.brings(imp.importer):
        return f"{imp.mark} is imported already when {imp.importer} is: move it to the top"
    if imp.mark in heavy:
        return None
    if heavy:
        return f"it brings {', '.join(heavy)}: mark the line `# lazy: {heavy[0]}`"
    if imp.mark is not None:
        return f"`# lazy: {imp.mark}` names no lazy dependency that this import brings"
    return (
        "move it to the top of the module (lazy imports are for LAZY_DEPENDENCIES, marked "
        "`# lazy: <dependency>`, or `# lazy: cycle`)"
    )


# --- the contract over src/surmount ------------------------------------------------------------


def test_the_package_keeps_the_import_contract():
    errors = check(SRC)
    assert not errors, "\n".join(errors)


def test_import_surmount_imports_no_lazy_dependency():
    """The package's promise (surmount/__init__.py): importing it registers the Gymnasium ids and
    imports no simulator and no torch."""
    assert not Graph(SRC, PACKAGE).brings(PACKAGE) & LAZY_DEPENDENCIES


def test_every_module_is_in_a_layer():
    units = {
        p.stem if p.is_file() else p.name
        for p in (SRC / PACKAGE).iterdir()
        if p.suffix == ".py" or p.is_dir()
    }
    units.discard("__pycache__")
    declared = {name for layer in LAYERS for name in layer}
    assert units <= declared, f"declare these in LAYERS: {sorted(units - declared)}"
    assert declared <= units, f"LAYERS names what src/surmount lacks: {sorted(declared - units)}"


def test_architecture_md_lists_the_layers_in_order():
    """The layer table of docs/architecture.md has one row per layer of LAYERS, lowest first."""
    text = (ROOT / "docs" / "architecture.md").read_text()
    table = text.split("## Layers", 1)[1].split("\n## ", 1)[0]
    rows = [line.split("|")[1].strip() for line in table.splitlines() if line.startswith("| `")]
    documented = [tuple(re.findall(r"`([\w.]+?)(?:/|\.py)?`", row)) for row in rows]
    assert documented == list(LAYERS), f"architecture.md: {documented}\nLAYERS:          {list(LAYERS)}"


# --- the checker fails where it should -------------------------------------------------------------


def _tree(root: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        path = root / "pkg" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return root


LOW_HIGH = (("low",), ("high",))


def test_a_deliberate_layer_break_names_the_file_the_line_and_the_rule(tmp_path):
    src = _tree(
        tmp_path,
        {
            "__init__.py": "",
            "high.py": "X = 1\n",
            "low/__init__.py": "",
            "low/a.py": '"""A low module."""\n\nfrom pkg.high import X\n',
        },
    )
    errors = check(src, "pkg", LOW_HIGH + (("__init__",),), frozenset(), {}, {})
    assert errors == [
        "src/pkg/low/a.py:3: layer break: pkg.low.a (layer 0, low) imports pkg.high (layer 1, high); "
        "a module may import only its own layer or a lower one (LAYERS in tests/test_layers.py)"
    ]


@pytest.mark.parametrize(
    "body",
    [
        "if TYPE_CHECKING:\n    from pkg.high import X\n",
        "def f():\n    from pkg import high  # lazy: cycle\n",
        "def f():\n    from ..high import X  # lazy: cycle\n",
    ],
)
def test_a_break_is_found_under_type_checking_inside_a_function_and_relative(tmp_path, body):
    src = _tree(tmp_path, {"__init__.py": "", "high.py": "X = 1\n", "low/__init__.py": "", "low/a.py": body})
    errors = check(src, "pkg", LOW_HIGH + (("__init__",),), frozenset(), {}, {})
    assert len(errors) == 1 and errors[0].startswith("src/pkg/low/a.py:2: layer break: pkg.low.a (layer 0")


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("import json", "move it to the top of the module"),
        ("import torch", "it brings torch: mark the line `# lazy: torch`"),
        ("from pkg.low import heavy", "it brings torch: mark the line `# lazy: torch`"),
        ("import json  # lazy: torch", "`# lazy: torch` names no lazy dependency that this import brings"),
        ("import json  # lazy: cycle", "`# lazy: cycle` is for a pkg module only"),
        ("from pkg.low import b", "move it to the top of the module"),
        ("import torch  # lazy: torch", None),
        ("from torch import nn  # lazy: torch", None),
        ("from pkg.low import b  # lazy: cycle", None),
        ("from pkg.low.heavy import X  # lazy: torch", None),
    ],
)
def test_an_import_inside_a_function_must_be_a_marked_lazy_one(tmp_path, line, expected):
    body = f"def f():\n    {line}\n"
    files = {"__init__.py": "", "low/__init__.py": "", "low/b.py": "", "low/a.py": body}
    src = _tree(tmp_path, files | {"low/heavy.py": "from pkg.low import b\nimport torch.nn\nX = 1\n"})
    errors = check(src, "pkg", (("low", "__init__"),), frozenset({"torch"}), {}, {})
    if expected is None:
        assert errors == []
    else:
        assert len(errors) == 1 and errors[0].startswith(f"src/pkg/low/a.py:2: `{line.split('  #')[0]}`")
        assert expected in errors[0]


def test_a_generic_module_that_imports_a_family_is_named(tmp_path):
    files = {"__init__.py": "", "envs/__init__.py": "from pkg.envs.cans import world\n"}
    files |= {"envs/cans/__init__.py": "", "envs/cans/world.py": "from pkg.envs.cans import detector\n"}
    files |= {"envs/cans/detector.py": "", "envs/operator_mdp.py": "import pkg.envs.cans.world\n"}
    src = _tree(tmp_path, files)
    assert check(src, "pkg", (("envs", "__init__"),), frozenset(), {}, {}) == [
        "src/pkg/envs/operator_mdp.py:1: pkg.envs.operator_mdp imports the family pkg.envs.cans: a generic "
        "module never imports a family; the family hands over what is specific through pkg.envs.family.EnvFamily"
    ]


def test_an_allowance_must_match_the_violations_exactly(tmp_path):
    src = _tree(tmp_path, {"__init__.py": "", "a.py": "def f():\n    import json\n    import os\n"})
    layers = (("a", "__init__"),)
    assert check(src, "pkg", layers, frozenset(), {}, {"a.py": 2}) == []
    (message,) = check(src, "pkg", layers, frozenset(), {}, {"a.py": 3})
    assert "2 imports inside functions break the lazy-import rule, ALLOWED_LOCAL says 3" in message
    (message,) = check(src, "pkg", layers, frozenset(), {("a.py", "pkg.b"): "gone"}, {"a.py": 2})
    assert "no longer imports pkg.b" in message


if __name__ == "__main__":  # every violation, with no allowance: `python tests/test_layers.py`
    for line in check(SRC, allowed_breaks={}, allowed_local={}):
        print(line)
