"""Every page of the built book as a reader's browser shows it, with the outside world cut off.

The HTML in ``_build/html`` is served on 127.0.0.1 and opened in headless Chromium (Debian's
package, driven by Playwright).  Any request to another host is aborted and counted as a failure,
so these tests also prove that the book works offline.  Each page is loaded once, at 1280 px, and
narrowed to 800 px after the checks made at 1280; a screenshot of the top of each page (:data:`SHOT_HEIGHT`) at each
width is saved under ``_build/screenshots/`` for a human to look at.
"""
from __future__ import annotations

import os
import re
import time
from pathlib import Path
from urllib.parse import urlparse

import pytest
from playwright.sync_api import Error as PlaywrightError

from ppps.book import BUILD, HTML

#: The browser: Debian's chromium unless PPPS_CHROMIUM names another executable (a forge runner's).
CHROMIUM = Path(os.environ.get("PPPS_CHROMIUM", "/usr/bin/chromium"))
SCREENSHOTS = BUILD / "screenshots"
#: Every host but 127.0.0.1 is unresolvable (``--host-resolver-rules``), so an outside request fails in the
#: browser itself; :class:`PageVisit` sees each request and counts any to another host.  (Intercepting
#: requests with Playwright's routing would do the same, but it turns the browser's cache off, and every
#: page would fetch and compile the theme's and MathJax's scripts again.)
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"]
TIMEOUT_MS = 120_000
#: Raw TeX that MathJax should have replaced: delimiters, environments, and $...$ holding TeX syntax.
RAW_MATH = re.compile(r"\\\(|\\\)|\\\[|\\\]|\$\$|\\begin\{|\$[^$\n]{0,80}?[\\^_{][^$\n]{0,80}?\$")

pytestmark = pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Chromium is not installed at {CHROMIUM} "
                                                                "(apt-get install chromium; .ci/run does it)")


def _pages():
    """Every page of the site: the top-level ones and the variants' opening pages (``variants/NAME.html``)."""
    if not HTML.exists():
        return []
    return sorted(p.relative_to(HTML).as_posix() for p in [*HTML.glob("*.html"), *HTML.glob("variants/*.html")])


@pytest.fixture(scope="module")
def server(built_book, tools):
    with tools.serve(HTML) as url:
        yield url


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=ARGS)
        yield b
        b.close()


#: The page a ``<meta http-equiv="refresh">`` sends the browser to (None without one).
_REFRESH_TARGET = """() => { const m = document.querySelector('meta[http-equiv="refresh" i]');
  const to = m && /url=([^;]+)/i.exec(m.content); return to ? to[1].trim() : null; }"""


class PageVisit:
    """One page opened with the outside world cut off (:data:`ARGS`), and what went wrong while loading it.

    The pages of one browser share one context (``_context``), hence its cache: the scripts and styles
    every page loads are fetched once.  The page is opened at 1280 x 900 px.
    """

    def __init__(self, browser, url):
        self.page = _context(browser).new_page()
        self.page.set_viewport_size({"width": 1280, "height": 900})
        self.problems: list[str] = []
        self.page.on("request", self._request)
        self.page.on("console", lambda m: m.type == "error" and self.problems.append(f"console error: {m.text}"))
        self.page.on("pageerror", lambda e: self.problems.append(f"page error: {e}"))
        self.page.on("requestfailed", lambda r: self.problems.append(f"request failed: {r.url} ({r.failure})"))
        self.page.on("response", lambda r: r.status >= 400 and self.problems.append(f"HTTP {r.status}: {r.url}"))
        self.page.goto(url, wait_until="load")
        self._arrive()

    def _arrive(self):
        """Wait until the page that stays is loaded, its fonts included: a page that sends the browser on
        (``index.html``'s refresh to the introduction) is followed to the page it names.  Polled, with
        :data:`TIMEOUT_MS` as the limit: a busy machine may take a while to start the next page."""
        deadline = time.monotonic() + TIMEOUT_MS / 1000
        while time.monotonic() < deadline:
            try:
                target = self.page.evaluate(_REFRESH_TARGET)
                if target:
                    self.page.wait_for_url(f"**/{target}", wait_until="load")
                    continue
                self.page.evaluate("() => document.fonts.ready.then(() => null)")
                return
            except PlaywrightError as exc:  # navigated away while asked: ask again once the next page is there
                if "context was destroyed" not in str(exc):
                    raise
                self.page.wait_for_timeout(100)
                self.page.wait_for_load_state("load")
        raise AssertionError(f"{self.page.url}: still navigating after {TIMEOUT_MS / 1000:.0f} s")

    def _request(self, request):
        if not request.url.startswith("data:") and urlparse(request.url).hostname != "127.0.0.1":
            self.problems.append(f"outside request blocked: {request.url}")

    def close(self):
        self.page.close()


_CONTEXTS: dict = {}


def _context(browser):
    """The one browser context of ``browser`` (made on first use; closed with the browser)."""
    if id(browser) not in _CONTEXTS or _CONTEXTS[id(browser)][0] is not browser:
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        context.set_default_timeout(TIMEOUT_MS)  # generous: the machine may be busy
        _CONTEXTS[id(browser)] = (browser, context)
    return _CONTEXTS[id(browser)][1]


def _wait_for_mathjax(page):
    page.wait_for_function("() => !window.MathJax || (MathJax.startup && MathJax.startup.promise)")
    page.evaluate("() => window.MathJax ? MathJax.startup.promise : null")


_VISIBLE_TEXT = """() => {
  const skip = el => el.closest('pre, code, script, style, mjx-container, .highlight, noscript');
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  const parts = [];
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const el = n.parentElement;
    if (!el || skip(el) || !el.checkVisibility()) continue;
    parts.push(n.textContent);
  }
  return parts.join(' ');
}"""

#: The viewport widths at which nothing may be wider than the text column.
WIDTHS = (1280, 800)

#: Every visible element of the article that reaches past the text column ("cut": it overlaps the
#: margin or is clipped) or that holds more than it shows ("scroll": it only fits by scrolling
#: sideways, or clips its content).  Only the outermost offender of a nested group is reported;
#: MathJax's inner elements are judged through their container.  Code toggles stay closed.
_OVERFLOWING = """() => {
  const column = document.querySelector('#main-content article, main article, article.bd-article');
  if (!column) return {cut: [], scroll: []};
  const box = column.getBoundingClientRect();
  const left = box.left - 2, right = box.right + 2;
  const label = el => el.tagName.toLowerCase() + (el.className && typeof el.className === 'string'
                      ? '.' + el.className.trim().split(/\\s+/).slice(0, 2).join('.') : '') + ': '
                      + (el.textContent || el.getAttribute('src') || '').trim().replace(/\\s+/g, ' ').slice(0, 70);
  // the right edge of what an element shows (MathJax's hidden assistive MathML does not count)
  const contentRight = el => {
    let edge = -Infinity;
    for (const d of el.querySelectorAll('*')) {
      if (d.closest('mjx-assistive-mml')) continue;
      const b = d.getBoundingClientRect();
      if (b.width && b.height) edge = Math.max(edge, b.right);
    }
    return edge;
  };
  const cut = [], scroll = [];
  for (const el of column.querySelectorAll('*')) {
    const tag = el.tagName.toLowerCase();
    if (tag !== 'mjx-container' && el.closest('mjx-container')) continue;
    if (el.matches('a.headerlink')) continue;  // the permalink sign, shown only on hover
    if (!el.checkVisibility()) continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    if ((r.right > right || r.left < left) && !cut.some(c => c.contains(el))) cut.push(el);
    const style = getComputedStyle(el);
    if (style.display !== 'inline' && style.overflowX !== 'visible' && el.scrollWidth > el.clientWidth + 2
        && !scroll.some(c => c.contains(el)) && contentRight(el) > r.left + el.clientLeft + el.clientWidth + 2) {
      scroll.push(el);
    }
  }
  return {cut: cut.map(label), scroll: scroll.map(label)};
}"""

_MATH_SOURCES = "() => document.querySelectorAll('.math, .MathJax_Preview, span.math, div.math').length"


#: A screenshot's height at most: the top of each page, about two and a half screens (the page's opening,
#: its summary of results).  A whole chapter (up to 28 000 px at 1280 px) would take most
#: of the test's time to paint and encode, twice per page; the checks above read every element of the
#: whole page, not the screenshot.
SHOT_HEIGHT = 2_400


def _screenshot(page, stem: str) -> Path:
    """A screenshot of the page from its top, ``SHOT_HEIGHT`` px at most: JPEG, which Chromium encodes
    several times faster than PNG for a tall page."""
    width, height = page.evaluate("() => [document.documentElement.scrollWidth, document.documentElement.scrollHeight]")
    path = SCREENSHOTS / f"{stem}.jpg"
    page.screenshot(path=str(path), full_page=True, type="jpeg", quality=85,
                    clip={"x": 0, "y": 0, "width": width, "height": min(height, SHOT_HEIGHT)})
    return path


#: After the viewport changed: two animation frames for the layout, then every plotly figure (in the page
#: or in a frame of it) resized to its new container, so what is measured is the page as laid out at the width.
_SETTLE = """async () => {
  const frame = () => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  await frame();
  const resize = w => { try { return w.Plotly ? [...w.document.querySelectorAll('.js-plotly-plot')]
                        .map(el => w.Plotly.Plots.resize(el)) : []; } catch (e) { return []; } };
  const waits = resize(window);
  for (const f of document.querySelectorAll('iframe')) { try { waits.push(...resize(f.contentWindow)); } catch (e) {} }
  await Promise.all(waits);
  await frame();
}"""


@pytest.fixture(scope="module")
def overflow(visits):
    """``{width: {page: {"cut": [...], "scroll": [...]}}}`` for every page at every width of WIDTHS,
    as :func:`visits` measured them."""
    return {w: {name: v["overflow"][w] for name, v in visits.items()} for w in WIDTHS}


@pytest.fixture(scope="module")
def visits(browser, server):
    """Open every page once and keep the results for the checks below.

    The page is loaded at 1280 px and measured there (code toggles closed), then narrowed to each
    other width of WIDTHS (the same page: CSS, MathJax's output and the figures lay out again, plotly's
    after its own resize) and measured again; a screenshot is saved at each width (:func:`_screenshot`),
    ``<page>.jpg`` at 1280 px and ``<page>-<width>.jpg`` at the others.
    """
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    results = {}
    for name in _pages():
        v = PageVisit(browser, f"{server}/{name}")
        page = v.page
        _wait_for_mathjax(page)
        overflowing = {1280: page.evaluate(_OVERFLOWING)}  # as loaded (code toggles closed)
        # load every image now, lazy ones included (as scrolling to each would)
        page.evaluate("() => document.querySelectorAll('img[loading=lazy]').forEach(i => { i.loading = 'eager'; })")
        page.wait_for_function("() => [...document.images].every(i => i.complete)")
        info = {
            "images": page.evaluate("() => [...document.images].map(i => [i.getAttribute('src').slice(0, 80), "
                                    "i.complete, i.naturalWidth])"),
            "math_sources": page.evaluate(_MATH_SOURCES),
            "typeset": page.locator("mjx-container").count(),
            "mathjax_errors": page.locator("mjx-merror, [data-mjx-error]").count(),
            "text": page.evaluate(_VISIBLE_TEXT),
            "animations": _play_animations(page),
            "dropdown_titles": {1280: page.evaluate(_DROPDOWN_TITLES)},
            "punctuation_starts_line": {1280: page.evaluate(_PUNCTUATION_STARTS_LINE)},
        }
        stem = name[:-len(".html")].replace("/", "-")  # variants/legs90.html: variants-legs90
        shots = [_screenshot(page, stem)]
        for width in (w for w in WIDTHS if w != 1280):
            page.set_viewport_size({"width": width, "height": 900})
            page.evaluate(_SETTLE)
            overflowing[width] = page.evaluate(_OVERFLOWING)
            info["dropdown_titles"][width] = page.evaluate(_DROPDOWN_TITLES)
            info["punctuation_starts_line"][width] = page.evaluate(_PUNCTUATION_STARTS_LINE)
            shots.append(_screenshot(page, f"{stem}-{width}"))
        info["overflow"] = overflowing
        info["screenshots"] = shots
        info["problems"] = list(v.problems)
        results[name] = info
        v.close()
    return results


#: Inline formulas whose punctuation (full stop, comma, ...) starts the next line, or whose opening bracket
#: ends the line before: [text around it, ...].
_PUNCTUATION_STARTS_LINE = """() => {
  const out = [];
  const rect = (node, start) => { const r = document.createRange(); r.setStart(node, start); r.setEnd(node, start + 1);
                                  return r.getBoundingClientRect(); };
  for (const t of document.querySelectorAll("mjx-container:not([display='true'])")) {
    const m = t.parentElement && t.parentElement.matches("span.math") ? t.parentElement : t;
    if (!m.getClientRects().length) continue;
    const wrap = m.parentElement.classList.contains("ppps-math-punctuation") ? m.parentElement : null;
    const b = m.getBoundingClientRect();
    const n = m.nextSibling || (wrap && wrap.nextSibling), v = m.previousSibling || (wrap && wrap.previousSibling);
    const after = n && n.nodeType === Node.TEXT_NODE && /^[.,;:)]/.test(n.data) ? rect(n, 0) : null;
    const before = v && v.nodeType === Node.TEXT_NODE && /[(]$/.test(v.data) ? rect(v, v.data.length - 1) : null;
    if ((after && after.height && (after.top + after.bottom) / 2 > b.bottom)
        || (before && before.height && (before.top + before.bottom) / 2 < b.top))
      out.push((m.parentElement.textContent || "").replace(/\\s+/g, " ").slice(0, 80));
  }
  return out;
}"""


#: The title bar of each closed dropdown (a derivation step by step): its text and height in px.  A title too long
#: for one line beside the toggle's "Click to show" is drawn as an empty bar.
_DROPDOWN_TITLES = """() => [...document.querySelectorAll('div.dropdown.admonition > .admonition-title')]
  .map(t => [t.textContent.trim().slice(0, 70), t.getBoundingClientRect().height])"""
#: The height of a one-line title bar (39 px with the theme's padding), with room to spare.
ONE_LINE_TITLE_PX = 50


def _play_animations(page, timeout_ms=15000):
    """For each matplotlib animation (``div.animation``): did pressing Play change its frame?"""
    out = []
    for anim in page.locator("div.animation").all():
        img = anim.locator("img").first
        before = img.get_attribute("src")
        anim.locator("button[title='Play']").first.click()
        try:
            page.wait_for_function("([el, s]) => el.getAttribute('src') !== s", arg=[img.element_handle(), before],
                                   timeout=timeout_ms)
            changed = True
        except Exception:
            changed = False
        anim.locator("button[title='Pause']").first.click()
        out.append(changed)
    return out


def test_there_are_pages(visits):
    assert "index.html" in visits and len(visits) >= 3


def test_pages_load_without_failed_requests_or_console_errors(visits):
    bad = {n: v["problems"] for n, v in visits.items() if v["problems"]}
    assert bad == {}


def test_every_image_loaded(visits):
    bad = {n: [i for i in v["images"] if not (i[1] and i[2] > 0)] for n, v in visits.items()}
    assert {n: b for n, b in bad.items() if b} == {}
    assert any(v["images"] for v in visits.values())


def test_math_is_typeset(visits):
    bad = {}
    for n, v in visits.items():
        raw = [m.group(0) for m in RAW_MATH.finditer(v["text"])]
        if v["typeset"] < v["math_sources"] or v["mathjax_errors"] or raw:
            bad[n] = dict(typeset=v["typeset"], sources=v["math_sources"], errors=v["mathjax_errors"], raw=raw[:5])
    assert bad == {}


def test_chapters_have_typeset_math(visits):
    chapters = [n for n in visits if re.match(r"\d\d-", n)]
    assert chapters
    assert {n: visits[n]["typeset"] for n in chapters if visits[n]["typeset"] == 0} == {}


def test_nothing_is_wider_than_the_text_column(overflow):
    """At 1280 and 800 px, with code toggles closed, no element of any page reaches past the text
    column or needs sideways scrolling (formulas broken over lines, tables reflowed, code wrapped)."""
    bad = {}
    for width, pages in overflow.items():
        for name, found in pages.items():
            items = [f"cut: {c}" for c in found["cut"]] + [f"scroll: {c}" for c in found["scroll"]]
            if items:
                bad[f"{name} at {width} px"] = items
    report = "\n".join(f"{n}: {len(i)} element(s)\n  " + "\n  ".join(i[:15]) for n, i in bad.items())
    assert not bad, "elements wider than the text column:\n" + report


def test_no_line_starts_with_the_punctuation_after_a_formula(visits):
    """At 1280 and 800 px the full stop, comma, ... after an inline formula, and the bracket before it, stay on the
    formula's line."""
    bad = {f"{name} at {w} px": found for name, info in visits.items()
           for w, found in info["punctuation_starts_line"].items() if found}
    assert not bad, "a line starts with the punctuation after a formula:\n" + "\n".join(
        f"{n}: " + "; ".join(v[:4]) for n, v in bad.items())


def test_the_overflow_check_tells_a_wide_formula_from_a_fitting_one(browser, tmp_path, tools):
    """The check above on pages made here: a too-wide block is reported, a wrapped one is not."""
    wide = "<div style='width:2000px'>a very wide block</div>"
    fits = "<pre style='white-space:pre-wrap'>" + "word " * 400 + "</pre>"
    scrolls = "<div style='overflow-x:auto'><div style='width:2000px'>scrolled</div></div>"
    for name, body in (("wide.html", wide), ("fits.html", fits), ("scrolls.html", scrolls)):
        (tmp_path / name).write_text(f"<html><body><article class='bd-article' style='width:600px'>{body}"
                                     "</article></body></html>")
    with tools.serve(tmp_path) as url:
        results = {}
        for name in ("wide.html", "fits.html", "scrolls.html"):
            v = PageVisit(browser, f"{url}/{name}")
            results[name] = v.page.evaluate(_OVERFLOWING)
            v.close()
    assert results["wide.html"]["cut"] and not results["fits.html"]["cut"] and not results["fits.html"]["scroll"]
    assert results["scrolls.html"]["scroll"]


def test_the_overflow_check_sees_a_block_that_only_a_narrower_window_cuts(browser, tmp_path, tools):
    """The page narrowed as :func:`visits` narrows it: a 1000 px block fits at 1280 px and is cut at 800 px."""
    (tmp_path / "narrow.html").write_text("<html><body style='margin:0'><article class='bd-article'>"
                                          "<div style='width:1000px'>a block</div></article></body></html>")
    with tools.serve(tmp_path) as url:
        v = PageVisit(browser, f"{url}/narrow.html")
        wide = v.page.evaluate(_OVERFLOWING)
        v.page.set_viewport_size({"width": 800, "height": 900})
        v.page.evaluate(_SETTLE)
        narrow = v.page.evaluate(_OVERFLOWING)
        v.close()
    assert not wide["cut"] and narrow["cut"], (wide, narrow)


def test_animations_run(visits):
    """Pages need not have an animation; every animation a page has must play."""
    bad = {n: v["animations"] for n, v in visits.items() if not all(v["animations"])}
    assert bad == {}


def test_direct_kinematics_page_has_a_running_animation(visits):
    page = "02-direct-kinematics.html"
    if page not in visits:
        pytest.skip("chapter 02-direct-kinematics is not in the book yet")
    assert visits[page]["animations"] and all(visits[page]["animations"])


def test_every_dropdown_title_is_one_line(visits):
    """A closed dropdown's title stays on one line at every width (a longer one is hidden behind the toggle)."""
    bad = {f"{n} at {w} px": [t for t in titles if t[1] > ONE_LINE_TITLE_PX]
           for n, v in visits.items() for w, titles in v["dropdown_titles"].items()}
    assert any(t for v in visits.values() for t in v["dropdown_titles"][1280]), "no dropdown found on any page"
    assert {k: b for k, b in bad.items() if b} == {}


def test_screenshots_saved(visits):
    for n, v in visits.items():
        assert len(v["screenshots"]) == len(WIDTHS), (n, v["screenshots"])
        for shot in v["screenshots"]:
            assert shot.stat().st_size > 10_000, shot



def test_the_animation_check_tells_a_playing_animation_from_a_still(browser, tmp_path, tools):
    """The check above on a page made here: a matplotlib ``to_jshtml`` animation plays; a frozen copy does not."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation

    fig, ax = plt.subplots(figsize=(2, 2), dpi=40)
    (line,) = ax.plot([0, 1], [0, 0])
    anim = FuncAnimation(fig, lambda i: line.set_ydata([0, i]) or (line,), frames=4, interval=50)
    html = anim.to_jshtml()
    plt.close(fig)
    (tmp_path / "playing.html").write_text(f"<html><body>{html}</body></html>")
    frozen = re.sub(r"(anim\w+\.play_animation\(\))", "void 0", html)  # Play does nothing
    (tmp_path / "frozen.html").write_text(f"<html><body>{frozen}</body></html>")
    with tools.serve(tmp_path) as url:
        results = {}
        for name in ("playing.html", "frozen.html"):
            v = PageVisit(browser, f"{url}/{name}")
            results[name] = _play_animations(v.page, timeout_ms=3000)
            v.close()
    assert results == {"playing.html": [True], "frozen.html": [False]}


def test_a_request_to_another_host_is_cut_off_and_counted(browser, tmp_path, tools):
    """A page of the book that asked another host for anything would fail here: the request never leaves
    the machine (the host does not resolve) and the visit counts it."""
    (tmp_path / "outside.html").write_text("<html><body><img src='http://example.org/x.png'>"
                                           "<script src='https://cdn.example.org/lib.js'></script></body></html>")
    with tools.serve(tmp_path) as url:
        v = PageVisit(browser, f"{url}/outside.html")
        v.page.wait_for_function("() => [...document.images].every(i => i.complete)")
        problems = list(v.problems)
        v.close()
    assert any("outside request blocked: http://example.org/x.png" in p for p in problems), problems
    assert any("outside request blocked: https://cdn.example.org/lib.js" in p for p in problems), problems
    assert any(p.startswith("request failed: http://example.org/x.png") for p in problems), problems
