"""A Sphinx extension that keeps each highlighted code block between builds (listed in ``_config.yml``).

Pygments colours every code cell of the chapters and every module of the source pages
(``sphinx.ext.viewcode``) again at each build: about a fifth of a build's time.  The HTML of a block
depends only on its source, its language, the highlighter's options and the versions of Sphinx and
Pygments, so this extension keeps it in a file named by a digest of those, under
``_build/.cache/highlight`` next to the book's sources (the driver's cache folder), and reads it back
at the next build.  A block whose highlighting made Sphinx warn (a lexing error, an unknown
language) is not kept, so a strict build reports that warning every time.

Examples
--------
>>> from sphinx.highlighting import PygmentsBridge
>>> import tempfile
>>> folder = Path(tempfile.mkdtemp())
>>> bridge = PygmentsBridge("html")
>>> plain = bridge.highlight_block("x = 1", "python")
>>> _cache(bridge, folder, lambda: 0)
>>> bridge.highlight_block("x = 1", "python") == plain, len(list(folder.iterdir()))
(True, 1)
>>> bridge.highlight_block("x = 1", "python") == plain, len(list(folder.iterdir()))
(True, 1)
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

__all__ = ["setup", "CACHE_FOLDER"]

#: where the blocks are kept, relative to the folder that holds the book's sources
CACHE_FOLDER = Path("_build") / ".cache" / "highlight"


def _digest(bridge, source, lang, opts, force, kwargs) -> str:
    import pygments
    import sphinx
    from sphinx.highlighting import lexers

    h = hashlib.sha256()
    parts = (sphinx.__version__, pygments.__version__, bridge.dest, bridge.formatter.__name__,
             sorted((k, repr(v)) for k, v in bridge.formatter_args.items()), sorted(lexers),
             lang, sorted((opts or {}).items()), force, sorted(kwargs.items()), source)
    for part in parts:
        h.update(repr(part).encode())
        h.update(b"\0")
    return h.hexdigest()


def _cache(bridge, folder: Path, warnings) -> None:
    """Wrap ``bridge.highlight_block`` so that its results are kept in ``folder``; ``warnings()`` is the
    number of warnings logged so far (a result that raised it is not kept)."""
    highlight = bridge.highlight_block

    def cached(source, lang, opts=None, force=False, location=None, **kwargs):
        if not isinstance(source, str):
            source = source.decode()
        path = folder / _digest(bridge, source, lang, opts, force, kwargs)
        if path.is_file():
            return path.read_text(encoding="utf-8")
        before = warnings()
        out = highlight(source, lang, opts=opts, force=force, location=location, **kwargs)
        if warnings() == before:
            folder.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(out, encoding="utf-8")
            tmp.replace(path)  # atomic: two builds may share the folder
        return out

    bridge.highlight_block = cached


def _install(app) -> None:
    folder = Path(app.srcdir).parent / CACHE_FOLDER
    for name in ("highlighter", "dark_highlighter"):
        bridge = getattr(app.builder, name, None)
        if bridge is not None:
            _cache(bridge, folder, lambda: app._warncount)


def setup(app):
    app.connect("builder-inited", _install)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
