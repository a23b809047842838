"""The notation page keeps its promise: each symbol listed once, and the retired letters gone from the pages.

The page ``book/notation.md`` lists each symbol of the book once.  Where a letter had two meanings,
one of them was renamed; :data:`RETIRED` holds the old spellings (as their LaTeX), which no built page
(chapters, variants, atlas) may show again, in its mathematics or its prose.
"""
from __future__ import annotations

import re

import pytest

from ppps.book import BOOK, HTML

#: LaTeX of a retired spelling -> what replaced it.
RETIRED = {
    r"c_\psi": r"\cos\vartheta (the horizontal family's parameter is \vartheta)",
    r"s_\psi": r"\sin\vartheta",
    r"\operatorname{Res}_r": r"\operatorname{Res}_T (f = T^2 + mT + l)",
    r"Br + C": r"mT + l",
    r"\alpha_i": r"a_i = n_i \cdot w_i",
    r"\beta_i": r"b_i = n_i \cdot Jw_i (\beta is the tilt)",
    r"\tau e": r"\mathrm{tol}\cdot e (\tau is the torsion)",
    r"\mathbf d": r"\boldsymbol\ell, the displacement of the twist's reference point",
    r"u^T M u + c": r"u^T M u + \Gamma",
    r"u^T M u + H": r"u^T M u + \Gamma (H is the vertical actuators' block of A)",
    r"c_{ij}": r"\Omega_{ij}",
    r"\tau_{plus}": r"\xi_+",
    r"\beta e^{-i\varphi}": r"\Xi e^{-i\varphi} (the Cardanic derivation)",
    r"\delta_{jk}": r"\Delta_{jk}",
    r"\varepsilon z_2": r"\mathrm{e}^{2\pi\mathrm{i}/3} z_2",
    r"\zeta_3": r"\mathrm{e}^{2\pi\mathrm{i}/3} (\zeta is a coordinate of the proof of the aspects)",
    r"\delta_1": r"\arg\kappa_1 (\delta names a component's square root)",
    r"\det Y": r"\det\mathbf Y (bold: the block of A; Y_1, Y_2 are coefficients of L)",
    r"\det H": r"\det\mathbf H",
    r"h(\zeta)": r"\Theta(\zeta) (h is the common height)",
    r"\bar z_1": r"\bar\mu (z_i = e^{2i\theta_i} are the passive axes as lines)",
    r"F_{1}": r"f_1, the factors of det A as chapter 3 names them",
    r"u^T M u + \Gamma": r"\mathbf u^T \mathbf M \mathbf u + \Gamma (bold: u_j, u_k are the Cardanic directions)",
}


def _symbols(text: str) -> list[str]:
    """The first cells of the notation tables (the symbols), each split at its top-level commas."""
    out = []
    for line in text.splitlines():
        m = re.match(r"^\| (\$.*?\$(?:[^|]*?)) \|", line)
        if m and not line.startswith("| symbol"):
            out += [s.strip() for s in re.findall(r"\$[^$]+\$", m.group(1))]
    return out


def test_each_symbol_is_listed_once():
    symbols = _symbols((BOOK / "notation.md").read_text(encoding="utf-8"))
    assert len(symbols) > 40, symbols
    twice = sorted({s for s in symbols if symbols.count(s) > 1})
    assert twice == [], f"listed more than once on the notation page: {twice}"


def test_the_symbols_of_chapter_3_and_the_atlas_are_listed():
    text = (BOOK / "notation.md").read_text(encoding="utf-8")
    for symbol in (r"\beta", r"\tau", r"\psi", r"\kappa_1", r"\xi_+", r"\mathbf E(q)", r"\chi", r"\Xi",
                   r"\mathrm{tol}", r"\vartheta", r"\boldsymbol\ell", r"\Omega_{ij}", r"\gamma_N", r"\mathbf Y", r"\mathbf H",
                   r"\tilde L", r"$w$", r"\zeta$", r"\Theta(\zeta)", r"c_h, s_h"):
        assert symbol in text, f"the notation page does not list {symbol}"


def _pages():
    return sorted(p for p in HTML.glob("*.html") if p.name not in {"notation.html", "api.html", "genindex.html",
                                                                    "search.html", "py-modindex.html"})


@pytest.mark.book
def test_no_page_uses_a_retired_spelling(built_book):
    found = {}
    for page in _pages():
        text = page.read_text(encoding="utf-8")
        hits = [old for old in RETIRED if re.search(re.escape(old) + r"(?![A-Za-z])", text)]
        if hits:
            found[page.name] = {old: RETIRED[old] for old in hits}
    assert found == {}, f"retired notation on the pages (old: new): {found}"


#: The imaginary unit or Euler's number set in italics in a page's mathematics: ``e^{i...}``, ``+ ib``,
#: ``\frac{2i}{e}`` (the notation page sets them upright, so that ``i`` numbers a leg and ``e`` is the edge).
ITALIC_UNIT = re.compile(r"(?<![\\A-Za-z])e\^\{-?\d*(?:\\pi\s*)?i(?![a-zA-Z])|(?<=[+\-=(])\s?i(?=\s?(?:[A-Za-z(]|\\[a-zA-Z,]))"
                         r"(?!n\b)|\\frac\{\d*\s?i\}|(?<![\\A-Za-z])\d\s?i(?![A-Za-z_{])")


def _math(html: str) -> list[str]:
    return re.findall(r"\\\(.*?\\\)|\\\[.*?\\\]", html, flags=re.S)


@pytest.mark.book
def test_the_imaginary_unit_and_eulers_number_are_upright(built_book):
    found = {}
    for page in _pages() + [HTML / "notation.html"] + sorted(HTML.glob("variants/*.html")):
        hits = [m.group(0) for tex in _math(page.read_text(encoding="utf-8")) for m in [ITALIC_UNIT.search(tex)] if m]
        if hits:
            found[page.name] = hits[:5]
    assert found == {}, f"an italic imaginary unit or e in the mathematics: {found}"


@pytest.mark.parametrize("tex, italic", [
    (r"\(e^{i\varphi}\)", True), (r"\(a + ib\)", True), (r"\(\frac{2i}{e} K_1\)", True), (r"\(\frac{3 i}{2}\)", True),
    (r"\(e^{2\pi i/3}\)", True), (r"\(\mathrm{e}^{\mathrm{i}\varphi} + \mathrm{i}b\)", False),
    (r"\(\rho_{iy} + \theta_i,\ \sum_i \lambda_i n_i,\ e^{2}\lambda_1\)", False),
])
def test_the_italic_unit_scanner(tex, italic):
    assert bool(ITALIC_UNIT.search(tex)) is italic, tex
