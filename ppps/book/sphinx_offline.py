"""A Sphinx extension that keeps the built book self-contained (listed in ``_config.yml``).

Jupyter Book 1.x always loads ``sphinx-thebe``, which adds to every page a script naming a
CDN copy of thebe, plus its loader.  The study has live code switched off (``launch_buttons:
thebe: false``) and must read without a network, so both scripts are dropped from each page.
(The configuration script is also added twice, which makes browsers report "Identifier
'THEBE_JS_URL' has already been declared" on every page.)

Nothing else is touched: any other external script, style or font is left in place for
``tests/test_offline.py`` to catch.
"""
from __future__ import annotations

__all__ = ["setup"]


def _is_thebe(js) -> bool:
    name = str(getattr(js, "filename", js) or "")
    body = str(getattr(js, "attributes", {}).get("body", ""))
    return "sphinx-thebe.js" in name or "THEBE_JS_URL" in body or "unpkg.com/thebe" in name


def _drop_thebe(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if scripts is not None:
        context["script_files"] = [js for js in scripts if not _is_thebe(js)]


def setup(app):
    app.connect("html-page-context", _drop_thebe, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
