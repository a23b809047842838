"""The study's package as a wheel and a source distribution, for the site and the archive.

``python -m ppps.book`` calls :func:`build` before the HTML: it builds, with the pinned ``build``
front end and ``setuptools`` back end of ``environment.txt`` (no build isolation, so nothing is
fetched), ``ppps-<version>-py3-none-any.whl`` and ``ppps-<version>.tar.gz`` into
``_build/package/``; the site serves both next to ``environment.txt`` and ``make dist`` packs them.
The wheel holds the package ``ppps`` (the notebooks' only import from the study); the source
distribution holds the study's sources (:data:`SOURCES`): the package, the notebook templates, the
book's hand-written pages and run plan, ``_config.yml``, ``environment.txt`` and the ``Makefile``,
so that ``python -m ppps.book`` runs in its unpacked folder.

The build reads a copy of exactly these files, so the source tree gets no ``build/`` or
``*.egg-info`` folder, and it is skipped when they, the environment and this module are unchanged
(:func:`source_key`).  Both files are functions of those inputs alone: every entry is dated
:data:`EPOCH` (the wheel's through ``SOURCE_DATE_EPOCH``; the source distribution's tar entries and
gzip header are rewritten with that date, owner root and fixed modes), so a cached build is the
build of the current sources, whatever the commit.
"""
from __future__ import annotations

import gzip
import hashlib
import io
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

from .. import __version__
from .plan import ROOT

__all__ = ["SOURCES", "GENERATED", "PACKAGE", "EPOCH", "wheel_name", "sdist_name", "source_files", "source_key", "build",
           "main"]

#: where the wheel and the source distribution are built
PACKAGE = ROOT / "_build" / "package"
#: the files of the source distribution, as globs relative to the repository's root
SOURCES = ("pyproject.toml", "README.md", "LICENSE", "CITATION.cff", ".zenodo.json", "Makefile", "_config.yml",
           "environment.txt", "binder/*", "ppps/*.py", "ppps/book/*.py", "ppps/book/chapters/*.py",
           "ppps/book/*.json", "ppps/book/assets/*",
           "notebooks/*.ipynb", "book/*.md", "book/*.rst", "book/*.yml", "book/*.bib", "book/_static/*")
#: files matched by :data:`SOURCES` that the build writes (pages generated from the records, the toc)
GENERATED = ("book/_toc.yml", "book/verification.md", "book/key-results.md", "book/reproducibility.md")
_KEY = ".ppps-package-key"
#: the date of every entry of the two files: 1980-01-01, the earliest a zip (the wheel) can hold
EPOCH = 315532800


def wheel_name(version: str = __version__) -> str:
    """The wheel's file name: ``ppps-0.1.0-py3-none-any.whl``."""
    return f"ppps-{version}-py3-none-any.whl"


def sdist_name(version: str = __version__) -> str:
    """The source distribution's file name: ``ppps-0.1.0.tar.gz``."""
    return f"ppps-{version}.tar.gz"


def source_files(root: Path = ROOT) -> list[str]:
    """The files of the source distribution (paths relative to ``root``, sorted).

    Examples
    --------
    >>> files = source_files()
    >>> "ppps/book/package.py" in files and "notebooks/01-geometry.ipynb" in files
    True
    >>> "book/verification.md" in files or any(f.startswith("tests/") for f in files)
    False
    """
    root = Path(root)
    found = {p.relative_to(root).as_posix() for pattern in SOURCES for p in root.glob(pattern) if p.is_file()}
    return sorted(found - set(GENERATED))


def source_key(root: Path = ROOT) -> str:
    """Hash of what the two files are made of: the source files, the Python, this module."""
    h = hashlib.sha256(sys.version.encode())
    h.update(Path(__file__).read_bytes())
    for name in source_files(root):
        h.update(name.encode() + b"\0")
        h.update(hashlib.sha256((Path(root) / name).read_bytes()).digest())
    return h.hexdigest()


def _normalise_sdist(path: Path, epoch: int) -> None:
    """Rewrite the source distribution with every entry dated ``epoch``, owned by root, fixed modes."""
    with tarfile.open(path, "r:gz") as src:
        members = [(m, src.extractfile(m).read() if m.isfile() else None) for m in src.getmembers()]
    raw = io.BytesIO()
    with tarfile.open(fileobj=raw, mode="w", format=tarfile.PAX_FORMAT) as dst:
        for m, data in sorted(members, key=lambda x: x[0].name):
            m.mtime, m.uid, m.gid, m.uname, m.gname = epoch, 0, 0, "root", "root"
            m.mode = 0o755 if m.isdir() or m.mode & 0o100 else 0o644
            m.pax_headers = {}
            dst.addfile(m, io.BytesIO(data) if data is not None else None)
    with open(path, "wb") as out, gzip.GzipFile(filename="", mode="wb", fileobj=out, mtime=epoch, compresslevel=9) as gz:
        gz.write(raw.getvalue())


def build(root: Path = ROOT, out: Path | None = None, force: bool = False) -> list[Path]:
    """Build the wheel and the source distribution into ``out`` (default ``_build/package``).

    Returns their paths.  Nothing is built when ``out`` holds them for the same :func:`source_key`.
    Raises ``RuntimeError`` with the front end's last lines when the build fails (for example
    when ``build`` is missing: install ``environment.txt``).
    """
    root = Path(root)
    out = Path(out) if out else root / "_build" / "package"
    targets = [out / wheel_name(), out / sdist_name()]
    key = source_key(root)
    if not force and (out / _KEY).exists() and (out / _KEY).read_text() == key and all(t.exists() for t in targets):
        return targets
    epoch = EPOCH
    with tempfile.TemporaryDirectory(prefix="ppps-package-") as tmp:
        src, made = Path(tmp) / "src", Path(tmp) / "dist"
        for name in source_files(root):
            (src / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(root / name, src / name)
            shutil.copymode(root / name, src / name)
        # the source distribution takes exactly the files copied above
        (src / "MANIFEST.in").write_text("".join(f"include {name}\n" for name in source_files(root)), encoding="utf-8")
        env = dict(os.environ, SOURCE_DATE_EPOCH=str(epoch), PYTHONDONTWRITEBYTECODE="1")
        proc = subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--outdir", str(made), str(src)],
                              capture_output=True, text=True, env=env, cwd=tmp)
        if proc.returncode != 0:
            tail = "\n".join((proc.stdout + proc.stderr).strip().splitlines()[-8:])
            raise RuntimeError(f"the ppps wheel and source distribution could not be built "
                               f"({sys.executable} -m build --no-isolation):\n{tail}")
        _normalise_sdist(made / sdist_name(), epoch)
        out.mkdir(parents=True, exist_ok=True)
        for t in targets:
            shutil.copyfile(made / t.name, t)
    (out / _KEY).write_text(key)
    return targets


def main(argv=None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="python -m ppps.book.package", description=__doc__.split("\n\n")[0])
    p.add_argument("--output", type=Path, default=None, help="folder for the two files (default _build/package)")
    p.add_argument("--force", action="store_true", help="build even when nothing changed")
    a = p.parse_args(argv)
    try:
        for path in build(out=a.output, force=a.force):
            print(path)
    except RuntimeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
