"""The verification ledger, results.json, the reproducibility appendix and the citation files."""
import json
import re
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest

from ppps.book import ledger
from ppps.book import BOOK, HTML, ROOT, load_plan
from ppps.paper import ITEMS, VERDICTS


@pytest.fixture(scope="module")
def book(built_book):
    return built_book


def test_every_registry_item_is_in_the_ledger_with_a_verdict(book):
    entries = ledger.collect(load_plan())
    assert [e["id"] for e in entries] == [it.id for it in ITEMS]
    unchecked = [e["id"] for e in entries if e["verdict"] == ledger.NOT_CHECKED]
    assert not unchecked, unchecked
    assert all(e["verdict"] in VERDICTS for e in entries)
    assert all(e["anchor"] for e in entries), [e["id"] for e in entries if not e["anchor"]]
    html = (HTML / "verification.html").read_text()
    for it in ITEMS:
        assert it.location.split(", ")[-1].replace("(", "").split()[0] in html


def test_ledger_links_resolve_to_sections(book):
    html = (HTML / "verification.html").read_text()
    assert html.count('class="reference internal"') >= len(ITEMS)
    assert "unchecked-" not in html


def test_an_unchecked_item_breaks_the_strict_build_reference():
    entry = dict(ledger.collect([])[0])
    assert entry["verdict"] == ledger.NOT_CHECKED
    text = ledger.ledger_markdown([entry])
    assert f"<unchecked-{entry['id']}>" in text and "[not checked]{.ppps-badge" in text


def test_results_json_validates_against_its_schema(book):
    data = json.loads((HTML / "results.json").read_text())
    schema = json.loads(ledger.RESULTS_SCHEMA.read_text())
    jsonschema.Draft7Validator.check_schema(schema)
    jsonschema.validate(data, schema)
    assert len(data["items"]) == len(ITEMS)
    assert {r["run"] for r in data["runs"]} == {r.output for r in load_plan()}
    assert {r["run"] for r in data["runs"] if r["role"] == "atlas"} == {a["run"] for a in data["atlas"]} | {"atlas"}
    assert all(r["seconds"] is not None for r in data["runs"])
    assert data["packages"]["sympy"] and data["git"]["commit"]


def test_results_json_urls_open_the_section_that_shows_each_result(book):
    """Every item's and finding's url is page.html#id of an element of the built site."""
    data = json.loads((HTML / "results.json").read_text())
    ids = {}
    for entry in data["items"] + data["findings"]:
        if entry["run"] is None:
            assert entry["url"] is None, entry["id"]
            continue
        page, _, target = entry["url"].partition("#")
        assert page == f"{entry['run']}.html" and (HTML / page).exists(), (entry["id"], entry["url"])
        if page not in ids:
            ids[page] = set(re.findall(r'\bid="([^"]+)"', (HTML / page).read_text()))
        assert target in ids[page], (entry["id"], entry["url"], entry["anchor"])
    assert sum("#" in e["url"] for e in data["findings"]) == len(data["findings"])


def test_reproducibility_appendix_lists_runs_and_versions(book):
    html = (HTML / "reproducibility.html").read_text()
    for r in load_plan():
        assert r.output in html
    assert "sympy" in html and "--only" in html and "git commit" in html


def test_citation_cff_is_valid():
    exe = Path(sys.executable).parent / "check-jsonschema"
    proc = subprocess.run([str(exe), "--builtin-schema", "vendor.citation-file-format", str(ROOT / "CITATION.cff")],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    text = (ROOT / "CITATION.cff").read_text()
    assert "Self-Motion of the 3-PPPS Parallel Robot with Delta-Shaped Base" in text
    assert "doi:" not in text.lower()


def test_how_to_cite_page_and_bibliography(book):
    html = (HTML / "cite.html").read_text()
    assert "1806.03951" in html and "CITATION.cff" in html
    bib = (BOOK / "references.bib").read_text()
    assert "chablat2018selfmotion" in bib


def test_every_item_has_a_ledger_row_and_a_key_result_line(book):
    import html as _html

    from ppps.paper import OUT_OF_SCOPE

    ledger_page = (HTML / "verification.html").read_text()
    key = (HTML / "key-results.html").read_text()
    for it in ITEMS:
        assert f'id="ledger-{it.id}"' in ledger_page, it.id
        assert f'verification.html#ledger-{it.id}' in key, it.id
    text = _html.unescape(key).replace("\u2019", "'")
    for o in OUT_OF_SCOPE:
        assert o.claim[:25] in text and o.reason[:25] in text, o.id
    for v in VERDICTS:
        assert f"ppps-verdict-{v.replace(' ', '-')}" in ledger_page, v


def test_key_results_come_right_after_the_introduction(book):
    intro = (HTML / "intro.html").read_text()
    nxt = intro[intro.index('class="right-next"'):][:300]
    assert 'href="key-results.html"' in nxt, nxt
    assert "key-results.html" in intro[:intro.index('class="right-next"')]  # named in the text too


def test_verdict_boxes_link_to_existing_ledger_rows(book):
    import re

    ledger_page = (HTML / "verification.html").read_text()
    boxes = 0
    for r in load_plan():
        page = (HTML / f"{r.output}.html").read_text()
        boxes += page.count('class="ppps-verdict ')
        for target in re.findall(r'href="verification\.html#(ledger-[^"]+)"', page):
            assert f'id="{target}"' in ledger_page, (r.output, target)
    assert boxes >= 1


def test_verdict_definitions_are_complete_and_shown_in_the_introduction(book):
    from ppps.paper import VERDICT_DEFINITIONS

    assert tuple(VERDICT_DEFINITIONS) == VERDICTS
    intro = (HTML / "intro.html").read_text()
    for v in VERDICTS:
        assert f"ppps-verdict-{v.replace(' ', '-')}" in intro, v


def test_a_remark_shared_by_several_items_is_printed_once(book):
    text = ledger.ledger_markdown(ledger.collect(load_plan()))
    remarks = re.findall(r"^\*(?:Remark|Slip):\* (.+)$", text, re.M)
    repeated = sorted({r for r in remarks if remarks.count(r) > 1 and not r.startswith("the same as for")})
    assert remarks and repeated == [], f"printed more than once: {repeated}"
