"""The package layout: the mathematics (``ppps``) imports nothing from the publishing part (``ppps.book``)."""
from __future__ import annotations

import ast
import subprocess
import sys

from ppps.book import ROOT

PACKAGE = ROOT / "ppps"
MATH_MODULES = sorted(p.stem for p in PACKAGE.glob("*.py") if p.stem != "__init__")


def _imports(path):
    """``(level, module, names)`` of every import statement of a source file."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield 0, alias.name, []
        elif isinstance(node, ast.ImportFrom):
            yield node.level, node.module or "", [a.name for a in node.names]


def test_importing_the_mathematics_loads_nothing_of_ppps_book():
    code = ("import sys, importlib\n"
            f"for name in {['ppps'] + ['ppps.' + m for m in MATH_MODULES]!r}:\n"
            "    importlib.import_module(name)\n"
            "loaded = sorted(m for m in sys.modules if m == 'ppps.book' or m.startswith('ppps.book.'))\n"
            "print(','.join(loaded))\n")
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "", f"importing the mathematics loaded {proc.stdout.strip()}"


def _imports_book(level: int, module: str, names: list) -> bool:
    """Whether an import statement of a module directly under ``ppps/`` reaches ``ppps.book``."""
    absolute = module if level == 0 else ("ppps." + module if module else "ppps") if level == 1 else ""
    return (absolute == "ppps.book" or absolute.startswith("ppps.book.")
            or (absolute == "ppps" and "book" in names))


def test_no_math_module_imports_ppps_book():
    offenders = [f"{path.name}: {'.' * level}{module} {names}"
                 for path in sorted(PACKAGE.glob("*.py"))
                 for level, module, names in _imports(path) if _imports_book(level, module, names)]
    assert not offenders, offenders


def test_the_import_check_sees_each_spelling():
    assert all(_imports_book(*imp) for imp in [(1, "book", []), (1, "", ["book"]), (0, "ppps.book", []),
                                               (0, "ppps.book.ledger", []), (0, "ppps", ["book"]),
                                               (1, "book.record", ["verdict"])])
    assert not any(_imports_book(*imp) for imp in [(1, "design", ["Design"]), (0, "sympy", []),
                                                   (1, "", ["symbols"])])


def test_the_ledger_does_not_import_the_driver():
    """No import circle between the driver and the ledger: the driver passes the runs to the ledger."""
    for name in ("ledger.py", "record.py", "params.py", "plan.py"):
        for level, module, names in _imports(PACKAGE / "book" / name):
            assert module not in ("driver", "ppps.book.driver", "ppps.book") and "driver" not in names, \
                f"ppps/book/{name} imports the driver"
            assert not (level == 1 and not module and ("driver" in names or "bench" in names)), name
