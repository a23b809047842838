"""The built book needs no network: no page loads a script, style, font or image from elsewhere.

Every HTML page of ``_build/html`` is scanned, and so is every stylesheet the pages load (fonts
come in through CSS ``url()`` and ``@import``).  Links that a reader may follow (``<a href>``)
are not resources and may point anywhere.  The browser test (``tests/test_browser.py``) checks
the same at run time, with every request to another host aborted.
"""
from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import urlparse

from bs4 import BeautifulSoup

from ppps.book import HTML

#: Tag -> attributes whose URL the browser fetches by itself.
RESOURCE_ATTRIBUTES = {
    "script": ("src",), "link": ("href",), "img": ("src", "srcset"), "source": ("src", "srcset"),
    "video": ("src", "poster"), "audio": ("src",), "iframe": ("src",), "embed": ("src",),
    "object": ("data",), "input": ("src",), "image": ("href", "xlink:href"), "use": ("href", "xlink:href"),
}
#: <link rel=...> values that are not fetched as part of the page (navigation, metadata).
NAVIGATION_RELS = {"index", "search", "next", "prev", "canonical", "author", "license", "help", "alternate"}
CSS_URL = re.compile(r"""url\(\s*(['"]?)(.*?)\1\s*\)|@import\s+(?:url\()?\s*['"]([^'"]+)['"]""", re.S)
ANY_URL = re.compile(r"""(?:https?:)?//[A-Za-z0-9.-]+\.[A-Za-z]{2,}[^\s'"<>)]*""")


def is_external(url: str) -> bool:
    url = url.strip()
    if not url or url.startswith(("data:", "#", "blob:", "about:", "javascript:")):
        return False
    parsed = urlparse(url)
    return bool(parsed.scheme in ("http", "https", "ftp", "ws", "wss") or url.startswith("//"))


def css_references(text: str) -> list[str]:
    return [m.group(2) or m.group(3) for m in CSS_URL.finditer(text) if (m.group(2) or m.group(3))]


def external_resources(html_text: str) -> list[str]:
    """External URLs a page would fetch: resource attributes, inline scripts and inline styles."""
    soup = BeautifulSoup(html_text, "html.parser")
    found = []
    for tag, attrs in RESOURCE_ATTRIBUTES.items():
        for el in soup.find_all(tag):
            if tag == "link" and NAVIGATION_RELS & set(el.get("rel") or []):
                continue
            for attr in attrs:
                value = el.get(attr)
                if not value:
                    continue
                urls = [part.strip().split(" ")[0] for part in value.split(",")] if "srcset" in attr else [value]
                found += [f"<{tag} {attr}={u}>" for u in urls if is_external(u)]
    for el in soup.find_all("script"):
        if not el.get("src") and el.string:
            found += [f"<script> body: {u}" for u in ANY_URL.findall(el.string)]
    for el in soup.find_all("style"):
        found += [f"<style> {u}" for u in css_references(el.string or "") if is_external(u)]
    for el in soup.find_all(style=True):
        found += [f"style attribute: {u}" for u in css_references(el["style"]) if is_external(u)]
    return found


def local_stylesheets(page: Path, html_text: str) -> list[Path]:
    soup = BeautifulSoup(html_text, "html.parser")
    out = []
    for el in soup.find_all("link", href=True):
        if "stylesheet" in (el.get("rel") or []) and not is_external(el["href"]):
            out.append((page.parent / urlparse(el["href"]).path).resolve())
    return out


def _pages():
    return sorted(p for p in HTML.rglob("*.html") if not {"_static", "_sources"} & set(p.relative_to(HTML).parts))


def test_scanner_finds_planted_external_resources():
    planted = """<html><head>
      <script src="https://cdn.example.org/lib.js"></script>
      <link rel="stylesheet" href="//fonts.example.com/css?family=X">
      <link rel="next" href="https://example.org/next.html">
      <script>const U = "https://unpkg.com/thing@1/index.js";</script>
      <style>@font-face { src: url("https://fonts.example.net/a.woff2"); }</style>
      </head><body><img src="data:image/png;base64,AAAA"><a href="https://example.org">a link is fine</a>
      <div style="background: url(http://example.org/bg.png)"></div></body></html>"""
    found = external_resources(planted)
    assert len(found) == 5, found
    assert external_resources("<html><script src='_static/x.js'></script><a href='https://x.org'>x</a></html>") == []


def test_no_page_references_an_external_script_style_or_font(built_book):
    pages = _pages()
    assert any(p.name == "index.html" for p in pages)
    bad = {}
    for page in pages:
        found = external_resources(page.read_text(encoding="utf-8"))
        if found:
            bad[str(page.relative_to(HTML))] = found
    assert bad == {}


def test_stylesheets_load_no_external_font_or_import(built_book):
    seen, bad = set(), {}
    todo = [css for page in _pages() for css in local_stylesheets(page, page.read_text(encoding="utf-8"))]
    while todo:
        css = todo.pop()
        if css in seen:
            continue
        seen.add(css)
        assert css.is_file(), f"a page links the missing stylesheet {css}"
        refs = css_references(css.read_text(encoding="utf-8", errors="replace"))
        external = [u for u in refs if is_external(u)]
        if external:
            bad[str(css.relative_to(HTML))] = external
        todo += [(css.parent / urlparse(u).path).resolve() for u in refs
                 if not is_external(u) and not u.startswith("data:") and urlparse(u).path.endswith(".css")]
    assert seen, "no stylesheet found"
    assert bad == {}


def test_mathjax_is_served_from_the_book(built_book):
    chapters = [p for p in _pages() if re.match(r"\d\d-", p.name)]
    assert chapters
    for page in chapters:
        soup = BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser")
        srcs = [s["src"] for s in soup.find_all("script", src=True) if "mathjax" in s["src"].lower()]
        assert srcs and all(not is_external(s) for s in srcs), page.name
        assert all((page.parent / urlparse(s).path).is_file() for s in srcs), page.name
