"""Who is named is cited: every work or tool named on a built page has a citation on that page.

A page's reader text (:func:`tests.test_reader.reader_parts`: prose and outputs, not code) is searched
for the names below; wherever one occurs, the page must hold a citation link to the bibliography
(``references.html#...``) whose entry (the link's tooltip, the formatted reference) names it too.
The bibliography page itself is the list of entries and is not searched.  The tests of the
bibliography file need no build.
"""
from __future__ import annotations

import html as htmllib
import re

import pybtex.database
import pytest
from bs4 import BeautifulSoup

from ppps.book import BOOK, HTML
from ppps.paper import OUT_OF_SCOPE

from tests.test_reader import SKIPPED_PAGES, reader_parts

#: The works and tools the text may name; each must be cited where it is named.
NAMES = ("Bonev", "Wenger", "Briot", "Chen", "Caro", "Byun", "Husty", "Karger", "Wohlhart", "Siropa", "SymPy",
         "python-flint", "Singular", "papermill", "Jupyter Book", "CaPaMan", "NumPy", "Matplotlib", "pandas",
         "repo2docker", "BinderHub", "Plotly")
#: Names a page may write in lower or upper case ("numpy.roots", "Matplotlib's").
ANY_CASE = {"Siropa", "NumPy", "Matplotlib", "pandas", "CaPaMan", "BinderHub", "Plotly"}
#: Words that are also English: a name at the start of a sentence or block is the word ("Singular surfaces").
SENTENCE_WORDS = {"Singular"}
BIBLIOGRAPHY = BOOK / "references.bib"


def named(blocks: list[str]) -> set[str]:
    """The names of :data:`NAMES` that occur in the blocks of reader text."""
    found = set()
    for block in blocks:
        for name in NAMES:
            for m in re.finditer(rf"(?<![\w-]){re.escape(name)}(?![\w-])", block, flags=re.IGNORECASE
                                 if name in ANY_CASE else 0):
                before = block[:m.start()].rstrip()
                if name in SENTENCE_WORDS and (not before or before[-1] in ".:!?•–—-"):
                    continue
                found.add(name)
    return found


_LINK = re.compile(r"<a\b[^>]*>", re.S)
_HREF = re.compile(r"""\bhref=(["'])(?:[^"']*/)?references\.html#[^"']*\1""")
_TITLE = re.compile(r"""\btitle=(["'])(.*?)\1""", re.S)


def cited(html: str) -> list[str]:
    """The formatted entries (tooltips) of the citation links of a page (read from the links' tags: the page is
    parsed once, by :func:`tests.test_reader.reader_parts`)."""
    found = []
    for tag in _LINK.finditer(html):
        if _HREF.search(tag.group(0)):
            title = _TITLE.search(tag.group(0))
            found.append(htmllib.unescape(title.group(2)) if title else "")
    return found


def uncited(html: str) -> set[str]:
    """The names a page's reader text names without a citation of a work that names them."""
    blocks, _ = reader_parts(html)
    entries = cited(html)
    return {n for n in named(blocks) if not any(n.lower() in e.lower() for e in entries)}


def _pages():
    return sorted(p for p in HTML.glob("**/*.html") if p.name not in SKIPPED_PAGES | {"references.html"}
                  and not {"_static", "_sources", "_modules"} & set(p.parts))


def test_every_work_named_on_a_page_is_cited_there(built_book):
    bad = {}
    for page in _pages():
        missing = uncited(page.read_text(encoding="utf-8"))
        if missing:
            bad[str(page.relative_to(HTML))] = sorted(missing)
    assert not bad, f"names without a citation on the page: {bad}"


def _page(body: str) -> str:
    return f"<html><body><article class='bd-article'>{body}</article></body></html>"


_CITE = "<a class='reference internal' href='references.html#id3' title='Singular team. Singular: a computer algebra system.'>Singular team</a>"


@pytest.mark.parametrize("body, missing", [
    ("<p>The bases are checked with Singular's normal forms.</p>", {"Singular"}),
    (f"<p>The bases are checked with Singular's normal forms ({_CITE}).</p>", set()),
    ("<p>Singular surfaces in quaternion space.</p><p>x. Singular: it vanishes.</p>", set()),
    ("<p>The Agile Eye (Bonev et al.) and the quartic of Chen et al.</p>", {"Bonev", "Chen"}),
    ("<div class='cell_output'><p>Checked with python-flint and SymPy.</p></div>", {"python-flint", "SymPy"}),
    ("<div class='cell_input'><pre>import sympy  # SymPy</pre></div>", set()),
])
def test_the_scanner_finds_names_without_a_citation(body, missing):
    assert uncited(_page(body)) == missing


def _entries():
    return pybtex.database.parse_file(str(BIBLIOGRAPHY)).entries


def test_every_out_of_scope_citation_has_an_entry():
    keys = set(_entries())
    cites = {k for o in OUT_OF_SCOPE for k in o.cites}
    assert cites and cites <= keys, cites - keys


def test_the_papers_entry_gives_its_arxiv_id_once():
    paper = _entries()["chablat2018selfmotion"]
    values = [v for k, v in paper.fields.items()]
    assert paper.fields["eprint"] == "1806.03951"
    assert sum("1806.03951" in v for v in values) == 1, paper.fields


def test_an_entry_without_its_venue_says_so():
    """An entry built from the paper's citation key alone, or without venue, pages or year, says what is unchecked."""
    for key, entry in _entries().items():
        f = entry.fields
        complete = ("journal" in f and "volume" in f) or "doi" in f or "eprint" in f or "url" in f
        if not complete:
            assert "could not be checked" in f.get("note", ""), key


def _rendered_entries() -> list[str]:
    """The text of each entry of the built list of references, in the order printed."""
    soup = BeautifulSoup((HTML / "references.html").read_text(encoding="utf-8"), "html.parser")
    return [" ".join(div.get_text(" ").split()) for div in soup.find_all(attrs={"role": "doc-biblioentry"})]


def _plain(text: str) -> str:
    return " ".join(re.sub(r"[{}]", "", text).split())


def test_the_list_of_references_is_in_the_order_of_the_authors_names(built_book):
    """Sorted by the first author's name as printed: an organisation in braces ("The Singular team") takes
    its place in the alphabet, not after every person (ppps.book.sphinx_bibstyle.Sorting)."""
    from ppps.book.sphinx_bibstyle import Sorting

    rendered = _rendered_entries()
    entries = _entries()
    assert len(rendered) == len(entries), (len(rendered), len(entries))
    position = {}
    for key, entry in entries.items():
        title = _plain(entry.fields["title"])[:40]
        where = [i for i, text in enumerate(rendered) if title in text]
        assert len(where) == 1, (key, title, where)
        position[key] = where[0]
    expected = sorted(entries, key=lambda k: Sorting().sorting_key(entries[k]))
    assert sorted(entries, key=position.get) == expected, [rendered[position[k]][:40] for k in expected]


#: A citation link of the text and its label (the link's content up to its end).
_CITATION_LINK = re.compile(r'<a [^>]*href="(?:[^"]*/)?references\.html#[^"]*"[^>]*>(.*?)</a>', re.S)


def test_no_citation_in_the_text_says_and_others(built_book):
    """A work whose co-authors could not be checked is cited as "Caro et al., 2012", not "Caro and others"."""
    bad = {}
    for page in HTML.glob("**/*.html"):
        labels = [re.sub(r"<[^>]+>", "", m.group(1)) for m in _CITATION_LINK.finditer(page.read_text(encoding="utf-8"))]
        if any("and others" in label for label in labels):
            bad[page.name] = [label for label in labels if "and others" in label]
    assert not bad, bad
    assert _CITATION_LINK.search((HTML / "cite.html").read_text(encoding="utf-8")), "no citation link found on cite.html"
