"""The interactive 3-D views (Figures 1, 3 and 4) draw in a browser with the outside world cut off.

Every page of the built book that holds a view (``div.ppps-view3d``, made by :mod:`ppps.views3d`)
is opened with the helpers of ``tests/test_browser.py`` (outside requests blocked and counted).
Each view must draw its WebGL canvas with content, the page must load the one plotly.min.js of
the site (not an inlined or CDN copy), and the slider of Figure 1 must move the robot.
"""
from __future__ import annotations

import io
import re
import time

import pytest

from ppps.book import HTML
from tests.test_browser import CHROMIUM, PageVisit, browser, server  # noqa: F401  (fixtures)

pytestmark = pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Chromium is not installed at {CHROMIUM}")

PLOTLY_SRC = "_static/ppps/plotly.min.js"


def _view_pages():
    return sorted(p.name for p in HTML.glob("*.html") if 'class="ppps-view3d"' in p.read_text(encoding="utf-8")) \
        if HTML.exists() else []


def _colours(png: bytes) -> tuple[int, float]:
    """Distinct colours and the share of non-white pixels of a screenshot."""
    from PIL import Image

    im = Image.open(io.BytesIO(png)).convert("RGB").resize((200, 150))
    px = list(im.get_flattened_data()) if hasattr(im, "get_flattened_data") else list(im.getdata())
    return len(set(px)), sum(1 for p in px if sum(p) < 720) / len(px)


#: How long a view may take to draw or to move on a busy machine: conditions are polled up to this.
LIMIT_S = 30.0
#: A drawn WebGL canvas shows at least this many colours and this share of non-white pixels.
DRAWN = (20, 0.02)


def _poll(page, probe, done, limit_s=LIMIT_S):
    """``probe()`` again and again (every 100 ms, up to ``limit_s``) until ``done(value)``; the last value."""
    deadline = time.monotonic() + limit_s
    value = probe()
    while not done(value) and time.monotonic() < deadline:
        page.wait_for_timeout(100)
        value = probe()
    return value


#: The coordinates a plotly view draws (every trace's x, y, z), as one string.
_PLOTTED = "(id) => JSON.stringify(document.getElementById(id).data.map(t => [t.x, t.y, t.z]))"


#: Move a view at once to a frame (``[id, frame name]``); "moved" when plotly applied it, else the reason it gave.
_MOVE = ("([id, f]) => Plotly.animate(id, [f], {mode: 'immediate', frame: {duration: 0, redraw: true}, "
         "transition: {duration: 0}}).then(() => 'moved', e => 'rejected: ' + e)")
#: The frames a move goes to, in turn: two, so that a view found already at one still moves.
_TARGETS = ("f6", "f12")


def _drawn(colours) -> bool:
    return colours[0] >= DRAWN[0] and colours[1] >= DRAWN[1]


@pytest.fixture(scope="module")
def drawn(browser, server, built_book):  # noqa: F811
    out = {}
    for name in _view_pages():
        v = PageVisit(browser, f"{server}/{name}")
        page = v.page
        page.wait_for_function("() => [...document.querySelectorAll('.ppps-view3d .plotly-graph-div')]"
                               ".every(d => d.querySelector('canvas'))")
        views = []
        for view in page.locator(".ppps-view3d").all():
            view.scroll_into_view_if_needed()
            canvas = view.locator(".gl-container canvas").first
            # WebGL draws after the canvas exists: wait until the canvas shows content (or the limit)
            colours = _poll(page, lambda: _colours(canvas.screenshot()), _drawn)
            views.append({"name": view.get_attribute("data-view"), "canvases": view.locator("canvas").count(),
                          "colours": colours, "svg": view.locator(".main-svg").count(), "element": view})
        scripts = page.evaluate("() => [...document.scripts].map(s => s.getAttribute('src')).filter(s => s)")
        problems = list(v.problems)  # on loading and drawing (plotly reports an interrupted animation as an error)
        moved, tries = None, []
        robot = [w for w in views if w["name"].endswith("-robot")]
        if robot:
            view_id = f"ppps-view-{robot[0]['name']}"
            before = page.evaluate(_PLOTTED, view_id)
            # moved along its frames: Plotly.animate's promise resolves once the frame is applied, or rejects
            # when plotly interrupts it (e.g. by its own redraw of a view still settling on a busy machine);
            # so the move is asked for again at each poll, to one of two frames in turn, until the plotted
            # robot (the traces' coordinates) is another than before, up to the limit

            def move():
                tries.append(page.evaluate(_MOVE, [view_id, _TARGETS[len(tries) % len(_TARGETS)]]))
                return page.evaluate(_PLOTTED, view_id) != before
            moved = _poll(page, move, bool)
        for w in views:
            w.pop("element")
        out[name] = {"views": views, "scripts": scripts, "moved": moved, "move_tries": tries, "problems": problems,
                     "html": (HTML / name).read_text(encoding="utf-8")}
        v.close()
    return out


def test_figures_1_3_4_have_views(drawn):
    names = {w["name"] for page in drawn.values() for w in page["views"]}
    assert any(n.endswith("-robot") for n in names), f"no view of Figure 1: {sorted(names)}"
    assert any(n.endswith("-surfaces") for n in names), f"no view of Figure 3: {sorted(names)}"
    assert any(n.endswith("-locus") for n in names), f"no view of Figure 4: {sorted(names)}"


def test_every_view_draws(drawn):
    bad = {}
    for page, info in drawn.items():
        for w in info["views"]:
            n_colours, inked = w["colours"]
            if w["canvases"] == 0 or w["svg"] == 0 or not _drawn((n_colours, inked)):
                bad[f"{page}:{w['name']}"] = w
    assert bad == {}, f"views that did not draw: {bad}"


def test_pages_with_views_load_cleanly_offline(drawn):
    assert {p: i["problems"] for p, i in drawn.items() if i["problems"]} == {}


def test_plotly_is_served_once_by_the_site(drawn):
    for page, info in drawn.items():
        plotly = [s.split("?")[0] for s in info["scripts"] if "plotly" in s]
        assert plotly == [PLOTLY_SRC], f"{page}: plotly scripts {plotly}"
        assert not re.search(r"plotly\.js v\d|cdn\.plot\.ly", info["html"]), f"{page}: plotly.js inlined or from a CDN"
    assert (HTML / PLOTLY_SRC).stat().st_size > 1_000_000


def test_pages_without_views_do_not_load_plotly():
    for page in sorted(HTML.glob("*.html")):
        text = page.read_text(encoding="utf-8")
        if 'class="ppps-view3d"' not in text:
            assert not re.search(r"<script[^>]+plotly\.min\.js", text), f"{page.name} loads plotly.js without a view"


def test_the_robot_moves_with_the_slider(drawn):
    moved = [i["moved"] for i in drawn.values() if i["moved"] is not None]
    tries = {p: (len(i["move_tries"]), sorted(set(i["move_tries"]))) for p, i in drawn.items() if i["moved"] is False}
    assert moved and all(moved), f"the robot view did not change when moved along its frames (tries, answers): {tries}"
