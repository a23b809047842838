"""``python -m ppps.book.pdf``: the whole book as one PDF, built offline (``make pdf``).

The book is built once more with Sphinx's ``singlehtml`` builder (every page in one HTML file,
strict, from the executed notebooks of the last ``python -m ppps.book``), opened in headless
Chromium (Debian's, driven by Playwright; every request that is not a local file is refused),
and printed once MathJax has typeset every formula.  Before printing, a title page (title,
authors, version, commit, date, repository) and a table of contents are put in front, each
chapter starts on a new page, and the API reference is left out (:data:`LEFT_OUT`: it is the
page ``api.html`` of the HTML book; links into it keep their text).  The book is printed twice:
poppler's ``pdfinfo -dests`` reads from the first printing the page of each heading of the
contents, and the second printing sets those page numbers in the contents.  The print rules of
``ppps-book.css`` (``@media print``) replace the 3-D views and animations by their static
images, keep tables within the page and keep each box (admonition, finding, verdict, ledger
row) whole when it fits on a page, its title never apart from its body; the header and footer
give the title and the page numbers; the PDF's bookmarks follow the headings.

The PDF is written to ``_build/pdf/<PDF_NAME>`` and copied to the site's root
(``_build/html/<PDF_NAME>``), where the header of every page links it.  When neither the book's
inputs nor this module changed since the last PDF, nothing is rebuilt.
"""
from __future__ import annotations

import argparse
import datetime as _dt
import hashlib
import html
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

from .driver import BUILD, HTML, ROOT, _source_date_epoch, html_key
from .plan import BOOK
from .site import PDF_NAME, PLOTLY_JS, authors, repository_url

__all__ = ["PDF", "PDF_NAME", "LEFT_OUT", "build_singlehtml", "book_facts", "destinations", "without_left_out", "print_pdf",
           "build_pdf", "main"]

PDF_DIR = BUILD / "pdf"
#: where ``make pdf`` writes the book as one PDF
PDF = PDF_DIR / PDF_NAME
STAGING = BUILD / ".pdf-staging"
CHROMIUM = Path(os.environ.get("PPPS_CHROMIUM", "/usr/bin/chromium"))
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]
TIMEOUT_MS = 180_000


class PdfError(RuntimeError):
    """The PDF could not be built (the message says why)."""


def _key() -> str:
    h = hashlib.sha256(html_key().encode())
    h.update(Path(__file__).read_bytes())
    for asset in sorted((Path(__file__).parent / "assets").iterdir()):  # the style sheet and the page script
        h.update(asset.read_bytes())
    h.update(book_facts()["commit"].encode())
    return h.hexdigest()


def build_singlehtml() -> Path:
    """The strict ``singlehtml`` build of the book (``-W -n --keep-going``); returns its ``index.html``."""
    if not (BOOK / "_toc.yml").exists():
        raise PdfError("book/_toc.yml is missing: run `python -m ppps.book` (make book) first")
    out = STAGING / "_build" / "singlehtml"
    if out.exists():
        shutil.rmtree(out)
    cmd = [str(Path(sys.executable).parent / "jupyter-book"), "build", str(BOOK), "--builder", "singlehtml",
           "--path-output", str(STAGING), "-W", "-n", "--keep-going"]
    env = dict(os.environ, PYTHONPATH=str(ROOT), SOURCE_DATE_EPOCH=_source_date_epoch())
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    log = proc.stdout + proc.stderr
    (BUILD / "sphinx-pdf.log").write_text(log, encoding="utf-8")
    if proc.returncode != 0 or not (out / "index.html").exists():
        problems = [ln for ln in log.splitlines() if "WARNING" in ln or "ERROR" in ln]
        raise PdfError("the strict singlehtml build failed (full log in _build/sphinx-pdf.log):\n"
                       + "\n".join(problems[:30] or log.splitlines()[-30:]))
    index = (out / "index.html").read_text(encoding="utf-8")
    redirect = re.search(r'url=([^"]+\.html)"', index)  # index.html only redirects to the root page
    return out / redirect.group(1) if redirect else out / "index.html"


def book_facts() -> dict:
    """What the title page states: title, authors, version, commit, date and repository."""
    import yaml

    import ppps

    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))

    def git(*args):
        try:
            p = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, timeout=30)
            return p.stdout.strip() if p.returncode == 0 else ""
        except (OSError, subprocess.SubprocessError):
            return ""

    commit = git("rev-parse", "--short=12", "HEAD") or "unknown"
    if git("status", "--porcelain", "--untracked-files=no"):
        commit += " with local changes"
    date = _dt.datetime.fromtimestamp(int(_source_date_epoch()), _dt.timezone.utc).strftime("%d %B %Y").lstrip("0")
    return {"title": str(config.get("title", "")), "authors": authors(ROOT / "CITATION.cff"),
            "version": ppps.__version__, "commit": commit, "date": date, "repository": repository_url()}


_PREPARE = r"""(facts) => {
  const main = document.querySelector('main') || document.body;
  const article = document.querySelector('article.bd-article') || main;
  // chapters: the opening page, then each page that singlehtml inlines (after its span#document-NAME)
  const first = article.querySelector('section');
  const sections = [first].concat(Array.from(article.querySelectorAll('span[id^="document-"] + section')));
  sections.forEach((sec, k) => { if (k > 0) sec.classList.add('ppps-new-page'); });
  const esc = s => s.replace(/[&<>"]/g, c => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c]));
  const heading = sec => sec.querySelector(':scope > h1, :scope > h2, :scope > h3, :scope > h4');
  const text = h => { const c = h.cloneNode(true); c.querySelectorAll('.headerlink').forEach(a => a.remove());
                      return c.textContent.trim(); };
  // the API reference is left out of the printed book (it is the page api.html of the HTML book): its
  // section was cut from the page before it was loaded (without_left_out), and every link into it keeps
  // its text but no longer links (the strict build leaves no other link to a missing element)
  const left = facts.left_out;
  if (left.length) {
    document.querySelectorAll('a[href^="#"]').forEach(a => {
      const id = decodeURIComponent(a.getAttribute('href').slice(1));
      if (id && !document.getElementById(id)) a.replaceWith(...a.childNodes);
    });
  }
  const kept = sections.filter(sec => sec.isConnected);
  // each contents line: the heading, then its page number (set by the second printing; the slot keeps its
  // width in the first, so that setting the numbers moves nothing)
  const line = (id, label) => `<a href="#${id}"><span class="ppps-toc-text">${esc(label)}</span>` +
                              `<span class="ppps-toc-page" data-target="${id}">000</span></a>`;
  // each contents line links its heading itself, not the heading's section: a section can begin at the foot of
  // one page while its heading is carried to the next (with the text it must stay beside), and the printing's
  // destination is where the linked element begins.  Every heading gets an id of its own (singlehtml repeats
  // section ids across pages, e.g. every chapter's "overview"), which the printing's destinations name.
  // A heading the print style hides (the opening page's title) has no place of its own: its section is linked.
  let n = 0;
  const target = h => { const el = h.getClientRects().length ? h : h.closest('section');
                        if (!el.id || document.getElementById(el.id) !== el) el.id = `ppps-toc-${++n}`; return el.id; };
  let toc = '';
  kept.forEach((sec, k) => {
    const h = heading(sec);
    if (!h) return;
    const subs = k === 0 ? [] : Array.from(sec.querySelectorAll(':scope > section')).map(heading).filter(x => x);
    toc += `<li>${line(target(h), k === 0 ? 'Introduction' : text(h))}` +
           (subs.length ? '<ul>' + subs.map(s => `<li>${line(target(s), text(s))}</li>`).join('') + '</ul>' : '') +
           '</li>';
  });
  const note = left.length ? `<p class="ppps-toc-note">${esc(facts.left_out_note)}</p>` : '';
  const chapters = kept;
  const front = document.createElement('div');
  front.className = 'ppps-front';
  front.innerHTML = `
    <div class="ppps-title-page">
      <p class="ppps-title">${esc(facts.title)}</p>
      <p class="ppps-subtitle">A re-derivation of D. Chablat, E. Ottaviano and S. Venkateswaran,
         “Self-Motion of the 3-PPPS Parallel Robot with Delta-Shaped Base” (arXiv:1806.03951)</p>
      <p class="ppps-authors">${esc(facts.authors.join(', '))}</p>
      <table class="ppps-facts">
        <tr><th>Version</th><td>${esc(facts.version)}</td></tr>
        <tr><th>Commit</th><td>${esc(facts.commit)}</td></tr>
        <tr><th>Date</th><td>${esc(facts.date)}</td></tr>
        <tr><th>Development home</th><td>${esc(facts.repository)}</td></tr>
      </table>
      <p class="ppps-built">Built by <code>make pdf</code> from the executed notebooks of the book; every result in it is
         computed by <code>ppps</code>. The interactive 3-D views and animations of the HTML book appear here as their
         static figures.</p>
    </div>
    <nav class="ppps-toc"><p class="ppps-toc-title">Contents</p><ol>${toc}</ol>${note}</nav>`;
  article.insertBefore(front, article.firstChild);
  const style = document.createElement('style');
  style.textContent = `
    .ppps-title-page { break-after: page; padding-top: 28vh; text-align: center; }
    .ppps-title { font-size: 22pt; font-weight: 700; margin-bottom: 0.6em; }
    .ppps-subtitle { font-size: 11pt; max-width: 32em; margin: 0 auto 2em auto; }
    .ppps-authors { font-size: 12pt; margin-bottom: 2em; }
    .ppps-facts { margin: 0 auto; font-size: 10pt; text-align: left; border: none; }
    .ppps-facts th { padding-right: 1em; font-weight: 600; border: none; }
    .ppps-facts td { border: none; }
    .ppps-built { font-size: 9pt; color: #555; max-width: 34em; margin: 3em auto 0 auto; }
    .ppps-toc { break-after: page; }
    .ppps-toc-title { font-size: 16pt; font-weight: 700; }
    .ppps-toc ol { list-style: none; padding-left: 0; font-size: 10.5pt; }
    .ppps-toc ol > li { margin-top: 0.5em; font-weight: 600; }
    .ppps-toc ul { list-style: none; padding-left: 1.5em; font-weight: 400; font-size: 9.5pt; }
    .ppps-toc a { display: flex; align-items: baseline; gap: 0.8em; }
    .ppps-toc-text { flex: 1 1 auto; }
    .ppps-toc-page { flex: 0 0 2.6em; text-align: right; white-space: nowrap; font-weight: 400; visibility: hidden; }
    .ppps-toc-page.ppps-set { visibility: visible; }
    .ppps-toc-note { font-size: 9.5pt; margin-top: 1.2em; }
    .ppps-new-page { break-before: page; }
    #jb-print-docs-body { display: none !important; }
    @page { size: A4; }`;
  document.head.appendChild(style);
  // the permalink signs (a.headerlink: '#' after headings and captions) are for the screen only
  document.querySelectorAll('a.headerlink').forEach(a => a.remove());
  // in a caption the sign can also stand as a bare text node after the caption's text
  document.querySelectorAll('caption, figcaption, figcaption > p').forEach(c => {
    const last = c.lastChild;
    if (last && last.nodeType === Node.TEXT_NODE && last.textContent.trim() === '#') last.remove();
  });
  // hidden code cells stay closed; every figure image is loaded before printing
  document.querySelectorAll('details').forEach(d => { d.open = false; });
  return {chapters: chapters.length, left_out: left,
          targets: Array.from(document.querySelectorAll('.ppps-toc-page')).map(e => e.dataset.target)};
}"""

_SET_PAGES = r"""(pages) => {
  const missing = [];
  document.querySelectorAll('.ppps-toc-page').forEach(e => {
    const n = pages[e.dataset.target];
    if (n === undefined) { missing.push(e.dataset.target); return; }
    e.textContent = String(n);
    e.classList.add('ppps-set');
  });
  return missing;
}"""

#: the pages of the book that the PDF leaves out, and what its contents say instead
LEFT_OUT = ("api",)
LEFT_OUT_NOTE = ("The API reference (every public name of ppps, from its docstring) is not printed here: it is the "
                 "page api.html of the HTML book, next to this PDF.")


def destinations(pdf: Path) -> dict[str, int]:
    """The named destinations of ``pdf`` (an element's ``id`` to its page, from 1), read by poppler's ``pdfinfo -dests``.

    Chromium writes one for each element that a link of the document points to.
    """
    try:
        out = subprocess.run(["pdfinfo", "-dests", str(pdf)], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError) as exc:
        raise PdfError(f"poppler's pdfinfo could not read {pdf} (apt-get install poppler-utils): {exc}") from exc
    found = {}
    for m in re.finditer(r'^\s*(\d+)\s+\[.*\]\s+"(.*)"\s*$', out, re.M):
        found.setdefault(m.group(2), int(m.group(1)))
    return found


def without_left_out(index: Path, names=LEFT_OUT) -> tuple[Path, list[str]]:
    """A copy of the singlehtml page ``index`` without the pages ``names`` (their ``span#document-NAME``
    and the section after it), written next to it, and the names found; the browser then neither
    typesets nor lays out what is not printed (the API reference is nearly half of the page).

    Examples
    --------
    >>> import tempfile
    >>> page = Path(tempfile.mkdtemp()) / "intro.html"
    >>> _ = page.write_text('<p>a</p><span id="document-api"></span><section id="x"><section>b</section></section><p>c</p>')
    >>> cut, found = without_left_out(page, ["api", "none"])
    >>> cut.read_text(), found
    ('<p>a</p><p>c</p>', ['api'])
    """
    text = index.resolve().read_text(encoding="utf-8")
    found = []
    for name in names:
        start = text.find(f'<span id="document-{name}"></span>')
        opened = text.find("<section", start)
        if start < 0 or opened < 0:
            continue
        depth, at = 0, opened
        for m in re.compile(r"<section\b|</section>").finditer(text, opened):
            depth += 1 if m.group(0) == "<section" else -1
            if depth == 0:
                at = m.end()
                break
        text = text[:start] + text[at:]
        found.append(name)
    cut = index.resolve().with_name("ppps-print.html")
    cut.write_text(text, encoding="utf-8")
    return cut, found


def print_pdf(index: Path, out: Path, facts: dict) -> dict:
    """Print the singlehtml ``index`` to the PDF ``out`` in headless Chromium; return what was printed.

    Printed twice: the first printing only tells on which page each heading of the contents is (untagged,
    without bookmarks: neither changes the layout), the second sets those numbers and is the book's PDF.
    """
    from playwright.sync_api import sync_playwright

    if not CHROMIUM.exists():
        raise PdfError(f"Chromium is not installed at {CHROMIUM} (apt-get install chromium; .ci/run does it)")
    refused = []

    def route(r):
        if r.request.url.endswith(PLOTLY_JS):  # the 3-D views are not printed (their static figures are)
            r.abort()
        elif r.request.url.startswith(("file:", "data:", "blob:")):
            r.continue_()
        else:
            refused.append(r.request.url)
            r.abort()

    header = (f'<div style="font-size:7pt;width:100%;padding:0 14mm;color:#666;font-family:sans-serif">'
              f'{html.escape(facts["title"])}</div>')
    footer = ('<div style="font-size:7pt;width:100%;padding:0 14mm;color:#666;font-family:sans-serif;'
              'display:flex;justify-content:space-between">'
              f'<span>version {html.escape(facts["version"])}, commit {html.escape(facts["commit"])}</span>'
              '<span>page <span class="pageNumber"></span> of <span class="totalPages"></span></span></div>')
    options = dict(format="A4", print_background=True, outline=True, tagged=True, display_header_footer=True,
                   header_template=header, footer_template=footer,
                   margin={"top": "16mm", "bottom": "16mm", "left": "14mm", "right": "14mm"})
    out.parent.mkdir(parents=True, exist_ok=True)
    page_file, left_out = without_left_out(index)
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=ARGS)
        try:
            context = browser.new_context(viewport={"width": 1000, "height": 1400})
            context.set_default_timeout(TIMEOUT_MS)
            context.route("**/*", route)

            def prepared():
                """A fresh page of the book, typeset, prepared for printing (each printing gets its own: a page
                once printed does not lay out the same again)."""
                page = context.new_page()
                page.goto(page_file.as_uri(), wait_until="load")
                page.wait_for_function("() => !window.MathJax || (MathJax.startup && MathJax.startup.promise)")
                page.evaluate("() => window.MathJax ? MathJax.startup.promise : null")
                page.emulate_media(media="print")
                info = page.evaluate(_PREPARE, dict(facts, left_out=left_out, left_out_note=LEFT_OUT_NOTE))
                page.wait_for_function("() => Array.from(document.images).every(i => i.complete)")
                return page, info

            # printed twice: the first printing tells on which page each heading of the contents is, the
            # second sets those numbers (their slots keep their width, so no page changes)
            first = out.with_suffix(".first.pdf")
            t0 = time.perf_counter()
            page, info = prepared()
            page.pdf(path=str(first), **dict(options, tagged=False, outline=False))
            page.close()
            where = destinations(first)
            first.unlink()
            page, info = prepared()
            missing = page.evaluate(_SET_PAGES, {t: where[t] for t in info["targets"] if t in where})
            if missing:
                raise PdfError("the first printing has no page for the headings " + ", ".join(missing[:5]))
            page.pdf(path=str(out), **options)
            final = destinations(out)
            moved = sorted((t, where[t], final.get(t)) for t in info["targets"] if final.get(t) != where[t])
            if moved:
                raise PdfError("the second printing moved headings (heading, first page, second page): "
                               + ", ".join(map(str, moved[:6])))
            info["print_seconds"] = round(time.perf_counter() - t0, 1)
        finally:
            browser.close()
    if refused:
        raise PdfError("the book asked for outside resources while printing: " + ", ".join(sorted(set(refused))[:5]))
    return info


def build_pdf(force: bool = False) -> tuple[Path, str]:
    """Build the PDF unless it is up to date; copy it to the site; return its path and what was done."""
    key = _key()
    key_file = PDF_DIR / ".ppps-pdf-key"
    if not force and PDF.exists() and key_file.exists() and key_file.read_text() == key:
        done = "unchanged"
    else:
        facts = book_facts()
        index = build_singlehtml()
        tmp = PDF.with_suffix(".part.pdf")
        info = print_pdf(index, tmp, facts)
        tmp.replace(PDF)
        key_file.write_text(key)
        done = f"{info['chapters']} chapters, printed twice in {info['print_seconds']}s"
    if (HTML / "index.html").exists():
        shutil.copyfile(PDF, HTML / PDF_NAME)
    return PDF, done


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m ppps.book.pdf", description=__doc__.split("\n\n")[0])
    p.add_argument("--force", action="store_true", help="rebuild the PDF even if its inputs did not change")
    a = p.parse_args(argv)
    t0 = time.perf_counter()
    try:
        path, done = build_pdf(force=a.force)
    except PdfError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print(f"PDF {done} in {time.perf_counter() - t0:.1f}s: {path.relative_to(ROOT)} "
          f"(also {(HTML / PDF_NAME).relative_to(ROOT)})", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
