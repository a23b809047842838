"""A Sphinx extension for the site's own parts (listed in ``_config.yml``).

- the repository's address, one setting: ``repository: url:`` in ``_config.yml`` (Jupyter Book
  passes it to the theme as ``repository_url``); :func:`repository_url` reads it for the other
  tools (provenance links, the PDF's title page, tests against the citation files);
- the header of every page links the whole book as a PDF (``make pdf``) and the repository;
- the footer names the study's authors as ``CITATION.cff`` lists them;
- one copy of ``plotly.min.js`` (from the plotly wheel) served by the site from a folder that is
  not ``book/_static`` (Jupyter Book would add every script found there to every page), and
  loaded only by the pages that hold a 3-D view (:mod:`ppps.views3d`);
- the study's style sheet ``ppps-book.css`` (provenance lines, the rerun box, print rules).
"""
from __future__ import annotations

import html
import shutil
from pathlib import Path

import yaml

from .plan import ROOT

__all__ = ["PDF_NAME", "repository_url", "authors", "setup"]

#: the file name of the whole book as one PDF (``_build/pdf/`` and the site's root)
PDF_NAME = "3ppps-self-motion-study.pdf"
ASSETS = Path(__file__).parent / "assets"
PLOTLY_JS = "ppps/plotly.min.js"
CSS = "ppps/ppps-book.css"
MATH_PUNCTUATION_JS = "ppps/ppps-math-punctuation.js"


def repository_url(config: Path = ROOT / "_config.yml") -> str:
    """The repository's address: ``repository: url:`` of ``_config.yml`` (the one place it is set).

    Examples
    --------
    >>> repository_url().startswith("https://")
    True
    """
    data = yaml.safe_load(Path(config).read_text(encoding="utf-8")) or {}
    url = str((data.get("repository") or {}).get("url") or "").rstrip("/")
    if not url.startswith(("https://", "http://")):
        raise ValueError(f"{config}: set repository: url: to the repository's https address (got {url!r})")
    return url


def authors(citation: Path = ROOT / "CITATION.cff") -> list[str]:
    """The study's authors as ``CITATION.cff`` lists them (``name``, or ``given-names family-names``).

    Examples
    --------
    >>> len(authors()) >= 1
    True
    """
    data = yaml.safe_load(Path(citation).read_text(encoding="utf-8")) or {}
    names = []
    for a in data.get("authors") or []:
        name = a.get("name") or " ".join(p for p in (a.get("given-names"), a.get("name-particle"), a.get("family-names"))
                                         if p)
        if name:
            names.append(str(name))
    return names


def _names(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _config_inited(app, config):
    opts = config.html_theme_options
    url = repository_url(Path(app.confdir).parent / "_config.yml") if (Path(app.confdir).parent / "_config.yml").exists() \
        else opts.get("repository_url", "")
    opts["repository_url"] = url
    who = authors(Path(app.confdir).parent / "CITATION.cff")
    if who:
        line = (f'<span class="ppps-footer-authors">Study by {html.escape(_names(who))} '
                f'(as in <a href="{html.escape(url)}/blob/main/CITATION.cff">CITATION.cff</a>).</span>')
        opts["extra_footer"] = (opts.get("extra_footer") or "") + line


def _builder_inited(app):
    """Copy the style sheet, the script that keeps a formula with its punctuation, and plotly.min.js to a
    static folder outside ``book/`` and serve them."""
    import plotly

    folder = Path(app.doctreedir).parent / "ppps-assets"
    (folder / "ppps").mkdir(parents=True, exist_ok=True)
    for src, dest in ((Path(plotly.__file__).parent / "package_data" / "plotly.min.js", folder / PLOTLY_JS),
                      (ASSETS / "ppps-book.css", folder / CSS),
                      (ASSETS / "ppps-math-punctuation.js", folder / MATH_PUNCTUATION_JS)):
        if not dest.exists() or dest.read_bytes() != src.read_bytes():
            shutil.copyfile(src, dest)
    app.config.html_static_path.append(str(folder))
    app.add_css_file(CSS)
    app.add_js_file(MATH_PUNCTUATION_JS)


def _page_context(app, pagename, templatename, context, doctree):
    if "plotly-graph-div" in (context.get("body") or ""):
        app.add_js_file(PLOTLY_JS, priority=100)
    buttons = context.get("header_buttons")
    if buttons is None:
        return
    pathto = context["pathto"]
    url = app.config.html_theme_options.get("repository_url", "")
    ours = [{"type": "link", "url": pathto(PDF_NAME, 1), "text": "PDF", "icon": "fas fa-file-pdf",
             "tooltip": "The whole book as one PDF", "label": "ppps-pdf-button"}]
    if url:
        ours.append({"type": "link", "url": url, "icon": "fab fa-github", "text": "Source",
                     "tooltip": "The study's development home, its repository", "label": "ppps-repository-button"})
    buttons[0:0] = ours


_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def readable_docstring_line(line: str) -> str:
    """One prose line of a docstring as the API page shows it: program notation made typographic.

    Outside ``literal`` spans, ``q1**2`` and ``q1^2`` become ``q1²``, ``1e-9`` becomes ``10⁻⁹``,
    ``sqrt(3)`` becomes ``√3`` and ``sqrt(`` otherwise ``√(``, and the words
    True and False are set as code (they name Python values).  Doctests and literal blocks are
    left alone by :func:`_process_docstring`.

    Examples
    --------
    >>> readable_docstring_line("True when q1**2 + s^2 + sqrt(3) ``x**2`` is below 1e-9")
    '``True`` when q1² + s² + √3 ``x**2`` is below 10⁻⁹'
    """
    import re

    parts = line.split("``")
    for k in range(0, len(parts), 2):
        t = re.sub(r"\*\*\(?(-?\d+)\)?", lambda m: m.group(1).translate(_SUPERSCRIPTS), parts[k])
        t = re.sub(r"sqrt\((\w+)\)", r"√\1", t.replace("**", "^")).replace("sqrt(", "√(")
        t = re.sub(r"\^\(?(-?\d+)\)?", lambda m: m.group(1).translate(_SUPERSCRIPTS), t)
        t = re.sub(r"\^T\b", "ᵀ", t)
        t = re.sub(r"\be\^\{([^}]*)\}", r"exp(\1)", t)
        t = re.sub(r"\b1e(-?\d+)\b", lambda m: "10" + str(int(m.group(1))).translate(_SUPERSCRIPTS), t)
        t = re.sub(r"\b(\d(?:\.\d+)?)e(-?\d+)\b",
                   lambda m: f"{m.group(1)}·10" + str(int(m.group(2))).translate(_SUPERSCRIPTS), t)
        parts[k] = re.sub(r"(?<![`\w])(True|False)(?![`\w])", r"``\1``", t)
    return "``".join(parts)


def _process_docstring(app, what, name, obj, options, lines):
    """autodoc hook: prose lines made readable; doctests, literal blocks and directives untouched."""
    mode, indent = None, 0  # "doctest" ends at a blank line; "block" (literal, directive) on dedent
    for k, line in enumerate(lines):
        stripped = line.lstrip()
        depth = len(line) - len(stripped)
        if mode == "doctest" and not stripped:
            mode = None
        elif mode == "block" and stripped and depth <= indent:
            mode = None
        if mode:
            continue
        if stripped.startswith(">>>"):
            mode = "doctest"
            continue
        if stripped.startswith(".. "):
            mode, indent = "block", depth
            continue
        lines[k] = readable_docstring_line(line)
        if stripped.endswith("::"):
            mode, indent = "block", depth


def setup(app):
    app.connect("config-inited", _config_inited)
    app.connect("builder-inited", _builder_inited)
    app.connect("html-page-context", _page_context, priority=800)
    app.connect("autodoc-process-docstring", _process_docstring, priority=600)  # after napoleon  # before sphinx_offline replaces the script list
    return {"parallel_read_safe": True, "parallel_write_safe": True}
