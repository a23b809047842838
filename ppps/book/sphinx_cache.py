"""A Sphinx extension that keeps two costly products of a build for the next one (listed in ``_config.yml``).

Each strict build of the book reads every page from nothing, so two things are made again each time
although their inputs rarely change:

- **highlighted code blocks**: Pygments colours every code cell of the chapters and every module of
  the source pages (``sphinx.ext.viewcode``); the HTML of a block depends only on its source, its
  language, the highlighter's options and the versions of Sphinx and Pygments;
- **the API reference's reStructuredText**: each ``automodule`` directive of ``book/api.rst`` imports
  its module and turns every docstring into reST (``sphinx.ext.autodoc`` with ``napoleon``); that text
  depends only on the directive, the configuration of autodoc and napoleon, the versions of Python and
  of the installed packages (Sphinx among them), and the sources of the documented package.  Sphinx still parses the kept text at every build,
  so every object, reference and index entry of the page is made as before.

Each product is kept in a file named by a digest of its inputs, under ``_build/.cache/highlight`` and
``_build/.cache/autodoc`` next to the book's sources (the driver's cache folder, which the test copies
take along), and read back at the next build.  Paths inside the package are kept relative to it, so a
copy of the repository elsewhere finds the same files.  A product whose making made Sphinx warn is not
kept, so a strict build reports that warning every time.  The output is the same with and without the
kept files.

Examples
--------
>>> from sphinx.highlighting import PygmentsBridge
>>> import tempfile
>>> folder = Path(tempfile.mkdtemp())
>>> bridge = PygmentsBridge("html")
>>> plain = bridge.highlight_block("x = 1", "python")
>>> _cache_highlighting(bridge, folder, lambda: 0)
>>> bridge.highlight_block("x = 1", "python") == plain, len(list(folder.iterdir()))
(True, 1)
>>> bridge.highlight_block("x = 1", "python") == plain, len(list(folder.iterdir()))
(True, 1)
"""
from __future__ import annotations

import hashlib
import importlib.metadata
import importlib.util
import json
import os
import sys
from pathlib import Path

__all__ = ["setup", "prune_unused", "HIGHLIGHT_FOLDER", "AUTODOC_FOLDER", "UNUSED_DAYS"]

#: where the highlighted blocks are kept, relative to the folder that holds the book's sources
HIGHLIGHT_FOLDER = Path("_build") / ".cache" / "highlight"
#: where autodoc's generated text is kept, relative to the folder that holds the book's sources
AUTODOC_FOLDER = Path("_build") / ".cache" / "autodoc"


def _digest(*parts) -> str:
    h = hashlib.sha256()
    for part in parts:
        h.update(repr(part).encode())
        h.update(b"\0")
    return h.hexdigest()


#: a kept product that no build has read for this many days is removed after a good build (the driver's
#: ``python -m ppps.book``)
UNUSED_DAYS = 30


def _load(folder: Path, key: str) -> str | None:
    path = folder / key
    if not path.is_file():
        return None
    text = path.read_text(encoding="utf-8")
    try:
        os.utime(path)  # its time is that of its last use (see prune_unused)
    except OSError:  # another build replaced it meanwhile
        pass
    return text


def prune_unused(folder: Path, days: float = UNUSED_DAYS, now: float | None = None) -> int:
    """Remove the products of ``folder`` unused for ``days`` (made or read by no build since); return how many.

    Products of sources that changed are never read again, so without this the folder only grows.

    Examples
    --------
    >>> import tempfile, time
    >>> folder = Path(tempfile.mkdtemp())
    >>> _keep(folder, "old", "x"); _keep(folder, "new", "y")
    >>> os.utime(folder / "old", (time.time() - 40 * 86400,) * 2)
    >>> prune_unused(folder), sorted(p.name for p in folder.iterdir())
    (1, ['new'])
    """
    import time

    limit = (time.time() if now is None else now) - days * 86400
    removed = 0
    for path in (folder.iterdir() if folder.is_dir() else ()):
        try:
            if path.is_file() and path.stat().st_mtime < limit:
                path.unlink()
                removed += 1
        except FileNotFoundError:  # removed by another build
            pass
    return removed


def _keep(folder: Path, key: str, text: str) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / key
    tmp = path.with_suffix(f".{os.getpid()}.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)  # atomic: two builds may share the folder


def _made_once(folder: Path, key: str, make, warnings) -> str:
    """The text kept under ``key``, or ``make()``'s, kept when it raised no warning (``warnings()``
    counts the warnings logged so far)."""
    kept = _load(folder, key)
    if kept is not None:
        return kept
    before = warnings()
    text = make()
    if warnings() == before:
        _keep(folder, key, text)
    return text


# ---------------------------------------------------------------------------------------------------
# highlighted code blocks
# ---------------------------------------------------------------------------------------------------
def _cache_highlighting(bridge, folder: Path, warnings) -> None:
    """Wrap ``bridge.highlight_block`` so that its results are kept in ``folder``."""
    import pygments
    import sphinx
    from sphinx.highlighting import lexers

    highlight = bridge.highlight_block

    def cached(source, lang, opts=None, force=False, location=None, **kwargs):
        if not isinstance(source, str):
            source = source.decode()
        key = _digest(sphinx.__version__, pygments.__version__, bridge.dest, bridge.formatter.__name__,
                      sorted((k, repr(v)) for k, v in bridge.formatter_args.items()), sorted(lexers),
                      lang, sorted((opts or {}).items()), force, sorted(kwargs.items()), source)
        return _made_once(folder, key, lambda: highlight(source, lang, opts=opts, force=force,
                                                         location=location, **kwargs), warnings)

    bridge.highlight_block = cached


# ---------------------------------------------------------------------------------------------------
# autodoc's generated reST
# ---------------------------------------------------------------------------------------------------
def _package_root(name: str) -> Path | None:
    """The folder of the top-level package of the dotted ``name`` (None if it is not a package)."""
    spec = importlib.util.find_spec(name.split(".", 1)[0])
    locations = list(spec.submodule_search_locations or []) if spec else []
    return Path(locations[0]).resolve() if locations else None


def _sources_digest(root: Path) -> str:
    h = hashlib.sha256()
    for f in sorted(root.rglob("*.py")):
        h.update(str(f.relative_to(root)).encode() + b"\0" + f.read_bytes())
    return h.hexdigest()


_PLACEHOLDER = "<package>"


def _stable(value) -> str:
    """A directive option's value as text that is the same in every process (autodoc's ``ALL`` and
    ``EMPTY`` are objects whose repr holds their address)."""
    from sphinx.ext.autodoc import ALL, EMPTY

    if value is ALL or value is EMPTY:
        return "ALL" if value is ALL else "EMPTY"
    if isinstance(value, (set, frozenset, list, tuple)):
        return repr(sorted(map(str, value)))
    return repr(value)


def _cache_autodoc(app, folder: Path) -> None:
    """Keep the reST each autodoc directive generates (its documenter's whole output, members included)."""
    import sphinx
    from sphinx.ext.autodoc import Documenter

    generate = Documenter.generate
    if getattr(generate, "_ppps_kept", False):
        return
    digests: dict = {}
    # the installed distributions and their versions: a documented object may come from another package
    installed = sorted((d.metadata["Name"] or "", d.version) for d in importlib.metadata.distributions())
    settings = sorted((k, repr(app.config[k])) for k in app.config.values
                      if k.startswith(("autodoc_", "autoclass_", "napoleon_")) or k == "add_module_names")

    def kept_generate(self, more_content=None, real_modname=None, check_module=False, all_members=False):
        bridge = self.directive
        if all_members or real_modname is not None or check_module or len(bridge.result):
            # a member's documenter, inside the generation of a directive's
            return generate(self, more_content, real_modname, check_module, all_members)
        root = _package_root(self.name)
        if root is None:
            return generate(self, more_content, real_modname, check_module, all_members)
        if root not in digests:
            digests[root] = _sources_digest(root)
        prefix = str(root.parent) + os.sep
        key = _digest(sphinx.__version__, sys.version, installed, self.objtype, self.name, settings, digests[root],
                      sorted((k, _stable(v)) for k, v in self.options.items()),
                      list(more_content or []))

        def make() -> str:
            generate(self, more_content, real_modname, check_module, all_members)
            items = [[source.replace(prefix, _PLACEHOLDER), offset, line] for source, offset, line
                     in bridge.result.xitems()]
            deps = sorted(str(d).replace(prefix, _PLACEHOLDER) for d in bridge.record_dependencies)
            return json.dumps({"lines": items, "dependencies": deps})

        generated = len(bridge.result)
        kept = json.loads(_made_once(folder, key, make, lambda: app._warncount))
        if len(bridge.result) == generated:  # read back: put the kept lines where generate would have
            for source, offset, line in kept["lines"]:
                bridge.result.append(line, source.replace(_PLACEHOLDER, prefix), offset)
            bridge.record_dependencies.update(d.replace(_PLACEHOLDER, prefix) for d in kept["dependencies"])

    kept_generate._ppps_kept = True
    Documenter.generate = kept_generate


def _install(app) -> None:
    root = Path(app.srcdir).parent
    for name in ("highlighter", "dark_highlighter"):
        bridge = getattr(app.builder, name, None)
        if bridge is not None:
            _cache_highlighting(bridge, root / HIGHLIGHT_FOLDER, lambda: app._warncount)
    _cache_autodoc(app, root / AUTODOC_FOLDER)


def setup(app):
    app.connect("builder-inited", _install)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
