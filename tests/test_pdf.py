"""The whole book as one PDF (``python -m ppps.book.pdf``, ``make pdf``), checked with poppler.

The PDF is built once per session from the book that :func:`built_book` built.  poppler's
``pdfinfo``, ``pdftotext`` and ``pdffonts`` read it: every chapter is in it, with its number, but
not the API reference; the contents give the page on which each heading is; the title page states
the version, the commit and the date; pages are numbered; no box ends a page with its title; no
formula is left as raw TeX; every font is embedded; no word runs past the page's edge; and the
site links it.
"""
from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from ppps.book import HTML, ROOT
from ppps.book.pdf import LEFT_OUT, PDF, STAGING, book_facts
from ppps.book.site import PDF_NAME
from tests.test_browser import CHROMIUM, RAW_MATH

pytestmark = [
    pytest.mark.skipif(shutil.which("pdftotext") is None, reason="poppler is not installed "
                                                                "(apt-get install poppler-utils; .ci/run does it)"),
    pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Chromium is not installed at {CHROMIUM}"),
]


@pytest.fixture(scope="module")
def built_pdf(built_book):
    proc = subprocess.run([sys.executable, "-m", "ppps.book.pdf"], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert PDF.exists()
    return PDF


def _run(*cmd) -> str:
    return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout


@pytest.fixture(scope="module")
def text(built_pdf):
    return _run("pdftotext", "-enc", "UTF-8", str(built_pdf), "-")


@pytest.fixture(scope="module")
def pages(text):
    return text.split("\f")


@pytest.fixture(scope="module")
def layout(built_pdf):
    """The pages' text as ``pdftotext -layout`` reads it (a contents line keeps its page number at its end)."""
    return _run("pdftotext", "-layout", "-enc", "UTF-8", str(built_pdf), "-").split("\f")


def _flat(s: str) -> str:
    return re.sub(r"\s+", " ", s).strip()


def _numbered_chapter_titles() -> list[str]:
    """The titles of the chapters of the numbered parts of the table of contents, in order."""
    toc = yaml.safe_load((ROOT / "book" / "_toc.yml").read_text(encoding="utf-8"))
    numbered = {c["file"] for part in toc.get("parts", []) if part.get("numbered") for c in part.get("chapters", [])}
    files = [toc["root"]] + [c["file"] for part in toc.get("parts", []) for c in part.get("chapters", [])]
    return [t for f, t in zip(files, _chapter_titles()) if f in numbered]


def _chapter_files() -> list[str]:
    """Every page of the table of contents (book/_toc.yml): the root, the chapters, then their sections."""
    toc = yaml.safe_load((ROOT / "book" / "_toc.yml").read_text(encoding="utf-8"))
    files = [toc["root"]] + [c["file"] for part in toc.get("parts", []) for c in part.get("chapters", [])]
    return files + [s["file"] for part in toc.get("parts", []) for c in part.get("chapters", [])
                    for s in c.get("sections", [])]


def _chapter_titles() -> list[str]:
    """The first heading of every page of the table of contents (book/_toc.yml)."""
    files = _chapter_files()
    titles = []
    for f in files:
        base = ROOT / "book" / f
        if base.with_suffix(".ipynb").exists():
            cells = json.loads(base.with_suffix(".ipynb").read_text(encoding="utf-8"))["cells"]
            src = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        elif base.with_suffix(".md").exists():
            src = base.with_suffix(".md").read_text(encoding="utf-8")
        else:
            src = base.with_suffix(".rst").read_text(encoding="utf-8")
            m = re.search(r"^(\S.*)\n=+\s*$", src, re.M)
            titles.append(m.group(1).strip())
            continue
        m = re.search(r"^# (.+)$", src, re.M)
        titles.append(re.sub(r"[`*]", "", m.group(1)).strip())
    return titles


def test_every_chapter_is_in_the_pdf(text):
    flat = _flat(text)
    titles = [t for f, t in zip(_chapter_files(), _chapter_titles()) if f not in LEFT_OUT]
    assert len(titles) >= 8, titles
    missing = [t for t in titles if _flat(t) not in flat]
    assert missing == [], f"chapters missing from the PDF: {missing}"


def test_the_api_reference_is_left_out(pages, layout, text):
    """The API reference (about 100 pages of docstrings) is the site's page, not printed; the contents say so."""
    assert "api" in LEFT_OUT and "api" in _chapter_files()
    api = (ROOT / "book" / "api.rst").read_text(encoding="utf-8")
    opening = _flat(re.split(r"\n\s*\n", api.split("=\n", 1)[1].strip())[0]).replace("``", "")
    flat = _flat(text)
    assert opening[:60] not in flat, "the API reference's opening paragraph is printed"
    assert "[source]" not in flat, "the API reference's signatures (with their [source] links) are printed"
    assert not [k for k, p in enumerate(pages, 1) if re.search(r"^API reference$", p, re.M)], "an API reference heading"
    contents = _flat(" ".join(layout[1:_first_chapter_page(layout) - 1]))
    assert "API reference" in contents and "api.html" in contents, "the contents do not say where the API reference is"


def _first_chapter_page(pages) -> int:
    """The first page after the contents (from 1): the first whose ``pdftotext -layout`` text has no contents line."""
    return next(k for k, p in enumerate(pages, 1) if k > 2 and "Contents" not in p and not _contents_lines([p]))


def _contents_lines(pages) -> list[tuple[str, int]]:
    """The contents' lines ``(heading, page)`` read from ``pdftotext -layout`` text: a heading, spaces, a number
    at the line's end (only a heading's first line has the number: that line is what must be found)."""
    lines = []
    for page in pages:
        for ln in page.splitlines():
            m = re.match(r"^\s*(\S.*?\S)\s{2,}(\d+)\s*$", ln)
            if m and not re.search(r"page \d+ of \d+", ln):
                lines.append((_flat(m.group(1)), int(m.group(2))))
    return lines


def test_the_contents_give_each_headings_page(layout, pages):
    """Each contents line's number is the page where ``pdftotext`` finds its heading (searched from the page of the
    heading before it, since a heading comes after the one above it in the contents)."""
    start = _first_chapter_page(layout)
    entries = _contents_lines(layout[1:start - 1])
    assert len(entries) >= 20, f"too few contents lines with a page number: {entries[:5]}"
    assert entries[0][1] == start, f"the first chapter is on page {start}, the contents say {entries[0][1]}"
    lines = [[_flat(ln) for ln in p.splitlines()] for p in pages]
    wrong, at = [], start
    def is_heading(ln, heading):
        # a long heading starts a line (its first 25 characters: it may wrap); a short one is the whole line,
        # after its section number (a sentence of the text may begin with the same word, e.g. "Checks")
        if len(heading) >= 25:
            return ln.startswith(heading[:25])
        return re.fullmatch(r"(?:\d+(?:\.\d+)*\.?\s+)?" + re.escape(heading), ln.strip()) is not None

    for heading, n in entries[1:]:
        found = next((k for k in range(at, len(pages) + 1) if any(is_heading(ln, heading) for ln in lines[k - 1])),
                     None)
        if found != n:
            wrong.append((heading, n, found))
        at = found or at
    assert wrong == [], f"contents lines (heading, page given, page found): {wrong[:8]}"


def _box_titles() -> set[str]:
    """The title lines of the boxes of the printed book (admonition titles, the first line of each ledger row and
    its labels, the "Rerun this page" title), from the singlehtml page that was printed."""
    page = max((STAGING / "_build" / "singlehtml").glob("*.html"), key=lambda p: p.stat().st_size)
    src = page.read_text(encoding="utf-8")
    found = re.findall(r'<p class="admonition-title">(.*?)</p>', src, re.S)
    found += re.findall(r'<div class="ppps-ledger-row[^"]*">\s*<p[^>]*>(.*?)</p>', src, re.S)
    found += re.findall(r'class="ppps-rerun-title[^"]*">(.*?)</', src, re.S)
    found += re.findall(r"<p>((?:Printed|Derived):)</p>", src)
    return {_flat(html.unescape(re.sub(r"<[^>]+>", "", t))) for t in found} - {""}


def test_no_box_title_ends_a_page(built_pdf, pages):
    """No page ends with a box's title (or the start of one) whose body is on the next page."""
    titles = _box_titles()
    assert len(titles) >= 20 and "Printed:" in titles, f"too few box titles found: {sorted(titles)[:5]}"
    facts = book_facts()
    bad = []
    for k, page in enumerate(pages[:-1], 1):
        lines = [_flat(ln) for ln in page.splitlines() if ln.strip()]
        lines = [ln for ln in lines if ln != _flat(facts["title"]) and not re.search(r"^version .*commit|^page \d+ of \d+$", ln)]
        if lines and (lines[-1] in titles or (len(lines[-1]) >= 15 and any(t.startswith(lines[-1]) for t in titles))):
            bad.append((k, lines[-1]))
    assert bad == [], f"pages ending with a box's title: {bad[:8]}"


def test_the_runs_table_follows_its_text(pages):
    """The reproducibility appendix's runs table, longer than a page, starts on the page of its text."""
    intro = [k for k, p in enumerate(pages) if "Each chapter is a papermill" in _flat(p)]
    caption = [k for k, p in enumerate(pages) if "Every run of the build" in _flat(p)]
    assert len(intro) == 1 and len(caption) == 1 and caption == intro, f"text on {intro}, table caption on {caption}"


def test_chapters_and_figures_are_numbered(text):
    flat = _flat(text)
    for n, title in enumerate(_numbered_chapter_titles()[:4], start=1):
        assert f"{n}. {_flat(title)}" in flat, f"chapter {n} ({title}) is not numbered in the PDF"
    assert re.search(r"Figure 1\.1 ", flat) and re.search(r"Figure 3\.1 ", flat), "figure numbers missing"


def test_no_permalink_sign_is_printed(text):
    """The '#' that follows each heading and caption on screen (a permalink) is not printed."""
    lines = [ln for ln in text.splitlines() if ln.rstrip().endswith("#")]
    assert lines == [], f"{len(lines)} printed line(s) end with the permalink sign: {lines[:5]}"


def test_title_page_states_version_commit_and_date(pages):
    facts = book_facts()
    first = _flat(pages[0])
    for key in ("title", "version", "date", "repository"):
        assert _flat(facts[key]) in first, f"title page lacks the {key} {facts[key]!r}: {first[:300]}"
    assert facts["commit"].split()[0] in first, f"title page lacks the commit {facts['commit']}"
    assert "Contents" in _flat(pages[1]), "the table of contents is not on page 2"


def test_pages_are_numbered(pages, built_pdf):
    info = _run("pdfinfo", str(built_pdf))
    n = int(re.search(r"^Pages:\s+(\d+)", info, re.M).group(1))
    assert n >= 20, f"only {n} pages"
    for k in (1, n // 2, n):
        assert f"page {k} of {n}" in _flat(pages[k - 1]), f"page {k} has no page number"


def test_bookmarks_and_internal_links(built_pdf):
    data = built_pdf.read_bytes()
    assert b"/Outlines" in data, "no PDF bookmarks"
    assert data.count(b"/Dest") >= 20, "too few internal links (cross-references, contents)"


def test_no_raw_tex(text):
    raw = sorted({m.group(0) for m in RAW_MATH.finditer(text)})
    macros = sorted(set(re.findall(r"\\(?:frac|begin|end|mathbf|left|right|sqrt|quad|cdot)\b", text)))
    assert raw == [] and macros == [], f"raw TeX in the PDF: {raw[:5]} {macros[:5]}"


def test_every_font_is_embedded(built_pdf):
    rows = _run("pdffonts", str(built_pdf)).splitlines()[2:]
    assert rows, "pdffonts lists no font"
    # columns: name type encoding emb sub uni object ID; read the three yes/no flags from the right
    not_embedded = [r for r in rows if r.split()[-5] != "yes"]
    assert not_embedded == [], f"fonts not embedded: {not_embedded[:5]}"


def test_nothing_runs_past_the_page(built_pdf):
    out = _run("pdftotext", "-bbox", str(built_pdf), "-")
    bad = []
    for page in re.finditer(r'<page width="([\d.]+)" height="([\d.]+)">(.*?)</page>', out, re.S):
        width = float(page.group(1))
        for w in re.finditer(r'<word xMin="([-\d.]+)" yMin="[-\d.]+" xMax="([-\d.]+)" yMax="[-\d.]+">([^<]*)</word>',
                             page.group(3)):
            if float(w.group(1)) < 0 or float(w.group(2)) > width + 0.5:
                bad.append(w.group(3))
    assert bad == [], f"words past the page's edge: {bad[:10]}"


def test_the_site_links_the_pdf(built_pdf):
    assert (HTML / PDF_NAME).read_bytes() == built_pdf.read_bytes()
    pages = [p for p in sorted(HTML.glob("*.html")) if "http-equiv=\"Refresh\"" not in p.read_text(encoding="utf-8")]
    assert pages
    missing = [p.name for p in pages if f'href="{PDF_NAME}"' not in p.read_text(encoding="utf-8")]
    assert missing == [], f"pages whose header does not link the PDF: {missing}"
