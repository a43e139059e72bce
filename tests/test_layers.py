"""The layers of the tree, read from the imports (ast), not from a sentence in the README.

exactgrasp/core      the exact pipeline: may import only core (in CORE_ORDER: each module only
                     earlier ones), exactgrasp.errors and exactgrasp.structure; never numpy,
                     scipy, matplotlib or plotly, except the one named float-guess module
                     (floats there only propose; an exact check decides).
exactgrasp/floating  the float facade: no number code (nothing of core, no flint, sympy or
                     cdd); it shares structure only (exactgrasp.structure: which edges).
exactgrasp/outputs   inputs and outputs: may import everything above; only exactgrasp.cli, the
                     top package's re-exports and outputs itself import it.
cdd                  imported by the one cddlib adaptor module only.
proofs/              the machine-checked propositions: core only.
private names        no module imports another module's _private name: what two modules
                     share is public API of one of them.

The checker is a function of a directory, so the test below also plants bad imports in a copy
of the tree and sees each one reported.
"""

from __future__ import annotations

import ast
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: The core's modules in import order: a module may import only the ones before it.
#: ("limits" first: the size limits, integers only, read by the parsers and the analysis.)
CORE_ORDER = ["limits", "numbers", "linalg", "cddlib", "cone", "polygon", "friction",
              "hyperplanes", "regions", "volume", "balls", "stable", "ballsearch", "ballcert",
              "trueball", "icr", "epsilon", "workload", "analysis", "certify"]
#: The one core module allowed numpy (its floats only propose candidates, checked exactly).
FLOAT_GUESS = "exactgrasp.core.ballsearch"
#: The only importer of pycddlib.
CDD_ADAPTOR = "exactgrasp.core.cddlib"
#: Shared by every layer: errors, and structure (integers and names, no numbers).
SHARED = {"exactgrasp.errors", "exactgrasp.structure"}
FLOAT_LIBS = {"numpy", "scipy", "matplotlib", "mpl_toolkits", "plotly"}
NUMBER_LIBS = {"flint", "sympy", "cdd"}
OUTPUT_IMPORTERS = {"exactgrasp", "exactgrasp.cli"}


def module_name(root: Path, path: Path) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports(root: Path, path: Path) -> list[tuple[int, str]]:
    """(line, module) of every import in the file, at any depth (functions too); ``from a
    import b`` gives a.b when a.b is a module of the tree, else a."""
    me = module_name(root, path)
    tree = ast.parse(path.read_text(), str(path))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.extend((node.lineno, a.name) for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                pkg = me.split(".")[: len(me.split(".")) - node.level + (path.name == "__init__.py")]
                base = ".".join(pkg + ([base] if base else []))
            for a in node.names:
                sub = f"{base}.{a.name}"
                is_module = ((root / Path(*sub.split("."))).with_suffix(".py").exists()
                             or (root / Path(*sub.split(".")) / "__init__.py").exists())
                found.append((node.lineno, sub if is_module else base))
    return found


def private_names(path: Path) -> list[tuple[int, str]]:
    """(line, module.name) of every ``from module import _name`` in the file, at any depth."""
    tree = ast.parse(path.read_text(), str(path))
    return [(node.lineno, f"{node.module or '.'}.{a.name}") for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom)
            for a in node.names if a.name.startswith("_") and not a.name.startswith("__")]


def _within(name: str, package: str) -> bool:
    return name == package or name.startswith(package + ".")


def violations(root: Path) -> list[str]:
    """Every import that breaks a layer rule, as 'file:line: what'."""
    out = []
    files = sorted((root / "exactgrasp").rglob("*.py")) + sorted((root / "proofs").rglob("*.py"))
    for path in files:
        me = module_name(root, path)
        where = f"{path.relative_to(root)}"
        for line, name in imports(root, path):
            top = name.split(".")[0]

            def bad(why: str) -> None:
                out.append(f"{where}:{line}: {me} imports {name}: {why}")

            if top == "cdd" and me != CDD_ADAPTOR:
                bad(f"only {CDD_ADAPTOR} imports cdd")
            if _within(name, "exactgrasp.cli") and me != "exactgrasp.__main__":
                bad("nothing imports the command line")
            if _within(name, "exactgrasp.outputs") and not (
                    me in OUTPUT_IMPORTERS or _within(me, "exactgrasp.outputs")):
                bad("only exactgrasp.cli and the top package import outputs")
            if me in SHARED:
                if top == "exactgrasp" and name not in SHARED:
                    bad("errors and structure import nothing of the package")
                if top in FLOAT_LIBS | NUMBER_LIBS:
                    bad("errors and structure hold no numbers")
            elif _within(me, "exactgrasp.core") or _within(me, "proofs"):
                if top in FLOAT_LIBS and me != FLOAT_GUESS:
                    bad(f"the exact core uses no floats (only {FLOAT_GUESS} may propose)")
                if top == "exactgrasp" and name != "exactgrasp.core" and not (
                        _within(name, "exactgrasp.core") or name in SHARED):
                    bad("the core imports only the core, errors and structure")
                if _within(me, "exactgrasp.core") and _within(name, "exactgrasp.core"):
                    a = me.split(".")[2] if me.count(".") >= 2 else None
                    b = name.split(".")[2] if name.count(".") >= 2 else None
                    if a and b and a != b and (a not in CORE_ORDER or b not in CORE_ORDER
                                               or CORE_ORDER.index(b) > CORE_ORDER.index(a)):
                        bad("against the core's order (CORE_ORDER): imports point one way")
            elif _within(me, "exactgrasp.floating"):
                if top in NUMBER_LIBS:
                    bad("the float facade uses no exact number code")
                if top == "exactgrasp" and not (_within(name, "exactgrasp.floating")
                                                or name in SHARED):
                    bad("the float facade shares structure only (exactgrasp.structure)")
        for line, name in private_names(path):
            out.append(f"{where}:{line}: {me} imports {name}: a private name of another module")
    return out


def test_the_tree_keeps_its_layers():
    assert violations(ROOT) == []


def test_every_core_module_is_in_the_order():
    core = sorted(p.stem for p in (ROOT / "exactgrasp" / "core").glob("*.py")
                  if p.stem != "__init__")
    assert sorted(CORE_ORDER) == core


PLANTED = [
    ("exactgrasp/core/numbers.py", "import numpy as np",
     "exactgrasp.core.numbers imports numpy: the exact core uses no floats"),
    ("exactgrasp/core/regions.py", "from scipy.optimize import linprog",
     "exactgrasp.core.regions imports scipy.optimize: the exact core uses no floats"),
    ("exactgrasp/core/analysis.py", "from exactgrasp.outputs import report",
     "exactgrasp.core.analysis imports exactgrasp.outputs.report: only exactgrasp.cli"),
    ("exactgrasp/core/linalg.py", "from exactgrasp.core.analysis import analyze",
     "exactgrasp.core.linalg imports exactgrasp.core.analysis: against the core's order"),
    ("exactgrasp/floating/facade.py", "from exactgrasp.core.numbers import Radical",
     "exactgrasp.floating.facade imports exactgrasp.core.numbers: the float facade shares"),
    ("exactgrasp/floating/facade.py", "import flint",
     "exactgrasp.floating.facade imports flint: the float facade uses no exact number code"),
    ("exactgrasp/core/balls.py", "import cdd",
     "exactgrasp.core.balls imports cdd: only"),
    ("proofs/prop3.py", "from exactgrasp.outputs.report import analysis_table",
     "proofs.prop3 imports exactgrasp.outputs.report: only exactgrasp.cli"),
    ("exactgrasp/core/polygon.py", "    from exactgrasp.floating import facade",
     "exactgrasp.core.polygon imports exactgrasp.floating.facade: the core imports only"),
    # the true-ball search: numpy only in its float module, which comes before the driver
    ("exactgrasp/core/trueball.py", "    import numpy",
     "exactgrasp.core.trueball imports numpy: the exact core uses no floats (only "
     "exactgrasp.core.ballsearch may propose)"),
    ("exactgrasp/core/ballsearch.py", "from exactgrasp.core.trueball import true_ball",
     "exactgrasp.core.ballsearch imports exactgrasp.core.trueball: against the core's order"),
    # cone's span vectors go through the adaptor too
    ("exactgrasp/core/cone.py", "import cdd.gmp as cddg",
     "exactgrasp.core.cone imports cdd.gmp: only"),
    ("exactgrasp/outputs/html.py", "from exactgrasp.outputs.plot.geometry import _planted",
     "exactgrasp.outputs.html imports exactgrasp.outputs.plot.geometry._planted: a private"),
]


@pytest.mark.parametrize("rel, line, expect", PLANTED, ids=[p[1].strip() for p in PLANTED])
def test_a_planted_bad_import_is_reported(tmp_path, rel, line, expect):
    for d in ("exactgrasp", "proofs"):
        shutil.copytree(ROOT / d, tmp_path / d, ignore=shutil.ignore_patterns("__pycache__"))
    target = tmp_path / rel
    text = target.read_text()
    if line.startswith(" "):  # inside a function: the checker reads every depth
        text += f"\n\ndef _planted():\n{line}\n"
    else:
        text = f"{line}\n{text}"
    target.write_text(text)
    found = violations(tmp_path)
    # one planted line, reported (maybe by more than one rule) and nothing else
    assert found and any(expect in f for f in found), found
    assert len({f.split(": ")[0] for f in found}) == 1, found
    assert found[0].startswith(rel + ":")


def test_one_all_per_module():
    """Each module says its public names once: one ``__all__ = [...]``, never extended."""
    bad = []
    for path in sorted((ROOT / "exactgrasp").rglob("*.py")) + sorted((ROOT / "proofs").rglob("*.py")):
        tree = ast.parse(path.read_text())
        assigns = [n for n in ast.walk(tree) if isinstance(n, ast.Assign)
                   and any(isinstance(t, ast.Name) and t.id == "__all__" for t in n.targets)]
        grown = [n for n in ast.walk(tree) if isinstance(n, ast.AugAssign)
                 and isinstance(n.target, ast.Name) and n.target.id == "__all__"]
        grown += [n for n in ast.walk(tree) if isinstance(n, ast.Call)
                  and isinstance(n.func, ast.Attribute) and n.func.attr in ("append", "extend")
                  and isinstance(n.func.value, ast.Name) and n.func.value.id == "__all__"]
        if len(assigns) > 1 or grown:
            bad.append(str(path.relative_to(ROOT)))
    assert bad == []
