"""The strict book build, end to end, through the build driver."""
import json

from ppps.book import HTML, ROOT, load_plan
from ppps.paper import items_for


def test_book_builds_strictly(built_book):
    assert (HTML / "index.html").exists()
    assert "-W" in (ROOT / "ppps" / "book" / "driver.py").read_text()
    for r in load_plan():
        assert (HTML / f"{r.output}.html").exists(), r.output


def test_driver_prints_one_line_per_notebook(built_book):
    for r in load_plan():
        lines = [ln for ln in built_book.stdout.splitlines() if ln.strip().startswith(r.output + " ")]
        assert len(lines) == 1 and lines[0].rstrip().endswith(("ok", "ok (unchanged)")), built_book.stdout


def test_each_paper_run_recorded_its_items(built_book):
    for r in load_plan():
        if not r.paper:
            continue
        data = json.loads(r.records.read_text())
        recorded = {rec["item"] for rec in data["records"]}
        chapter = r.output
        expected = {it.id for it in items_for(chapter)}
        assert expected <= recorded, f"{chapter} did not record {sorted(expected - recorded)}"


def test_geometry_page_shows_figure_1_and_verdicts(built_book):
    html = (HTML / "01-geometry.html").read_text()
    assert 'id="fig-geo-robot"' in html
    assert "Figure 1" in html
    assert html.count("Verdict") >= 1
    assert "injected-parameters" not in html


def test_injected_parameters_are_hidden_but_shown_as_a_table(built_book):
    for r in load_plan():
        html = (HTML / f"{r.output}.html").read_text()
        assert "ppps-parameters" in html
