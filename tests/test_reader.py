"""What a reader sees on every built page is prose or typeset mathematics, never program output.

The built HTML is read without a browser.  The text a reader sees is the article's text outside
mathematics, outside code cells' sources and closed toggles, outside code blocks written in the
pages (shell commands, the BibTeX of the citation page) and outside inline code in the prose;
the outputs of code cells are included, whatever their form.  That text must hold no bare
``True``/``False``, Python list, dict or tuple reprs, ``**``, ``sqrt(``, program operators, e-notation
(``2.4e-17``), ``array(``, raw LaTeX source (``\\frac``, ``_{``, ``^{``), timings (``(0.002 s)``;
allowed on the reproducibility appendix only), counts whose noun a program did not put in the right
number ("component(s)", "one component, one of them real"), rounded zeros ("−0.0000"), trailing
zeros ("2.000000"), a numerical zero printed as a value (10⁻²⁰ and below; for σ_min and |A t|, whose
name and value may sit in two formulas, 10⁻¹³ and below), "√(3)" or "None".  The
LaTeX of the mathematics itself must hold no e-notation, ``**``, ``sqrt(``, typeset booleans, rounded
zeros, numerical zeros as values, a word set as an italic subscript (``\\tau_{plus}``) or an
equation ``0 = 0``; no 3-D view has a trace named "None".
"""
from __future__ import annotations

import functools
import re

import pytest
from bs4 import BeautifulSoup

from ppps.book import HTML

#: Pages without content of their own (search, index) are not read.
#: pages with no prose of their own (the source pages under _modules/ are code by nature)
SKIPPED_PAGES = {"search.html", "genindex.html", "py-modindex.html"}
#: The page that documents Python values ("str or None"): the API reference.
PYTHON_VALUES_ALLOWED = {"api.html"}
#: The one page that may show timings: the reproducibility appendix.
TIMINGS_ALLOWED = {"reproducibility.html"}

_NUMBER = r"-?\d+(?:\.\d*)?"
#: name -> pattern, on the text outside mathematics.
TEXT_PATTERNS = {
    # a capitalised True/False is English only when a lower-case word follows ("True, and more")
    "bare boolean": re.compile(r"\b(?:True|False)\b(?!,?\s+[a-z])"),
    "Python list": re.compile(rf"\[\s*{_NUMBER}(?:\s*,\s*{_NUMBER}){{2,}}\s*(?:,\s*(?:…|\.\.\.)\s*)?\]"
                              rf"|\[\s*['\"][^'\"\]]*['\"]\s*[,\]]|\[\s*{_NUMBER}\.(?:\s+{_NUMBER}\.?)+\s*\]|\[\s*\]"),
    "Python dict": re.compile(r"\{\s*['\"][^'\"]+['\"]\s*:|\{\s*[A-Za-z_]\w*\s*:\s*-?\d"),
    "Python tuple": re.compile(rf"\(\s*['\"][^'\"]*['\"]\s*,|\(\s*-?\d+\.\d+(?:\s*,\s*-?\d+\.\d+)+\s*,?\s*\)"
                               r"|\bnp\.\w+\("),
    "**": re.compile(r"\*\*"),
    "sqrt(": re.compile(r"\bsqrt\("),
    "program operator": re.compile(r"!=|==|(?<=[\w)])\^(?=[\w(])"),
    "e-notation": re.compile(r"(?<![\w.])\d+(?:\.\d+)?[eE][-+]?\d+\b"),
    "array(": re.compile(r"\barray\("),
    "raw LaTeX": re.compile(r"\\[a-zA-Z]{2,}|_\{|\^\{|\$[^$\s][^$]*\$"),
    "timing": re.compile(r"\(\s*\d+(?:\.\d+)?\s*(?:s|ms|sec|seconds)\s*\)|\b\d+\.\d+\s*(?:s|ms)\b(?![\w-])"),
    # counts a program wrote without choosing the number of the noun
    "count grammar": re.compile(r"\b(?!sqrt)[a-z]{4,}\(s\)|\b(?:[Oo]ne|1) [\w-]+(?: [\w-]+)?, (?:one|1) of them\b|\beach of the one\b"
                                r"|\b(?:sizes|sets of) \d+(?:, \d+)+(?! and)|\b[Ff]or the design paper\b|\b1 of them\b"),
    "rounded zero": re.compile(r"[−-]0\.0+(?![\d])"),
    "trailing zeros": re.compile(r"(?<![\w.])\d+\.0{4,}(?!\d)"),
    # a smallest singular value or residual below 10⁻²⁰ is a zero to working precision, not a value
    "numerical zero as a value": re.compile(r"(?:σ\s*min|σ_min|residual)\w*\s*(?:\([^)]*\))?\s*=\s*[\d.]+\s*×\s*"
                                            r"10⁻(?:[²³⁴⁵⁶⁷⁸⁹][⁰¹²³⁴⁵⁶⁷⁸⁹]|¹[⁰¹²³⁴⁵⁶⁷⁸⁹]{2})"),
    "√ of one term in parentheses": re.compile(r"√\(\w+\)"),
    "None": re.compile(r"\bNone\b(?! of\b)"),
    # a program's name for a result in the prose ("D_complex_form, D_side_forms"): two underscores or more
    "program identifier": re.compile(r"(?<![\w./-])[A-Za-z][A-Za-z0-9]*_[a-z0-9]+_[a-z0-9_]+\b"),
    # a sentence that announces what follows and ends there ("Factor f1 gives Σ1:" with nothing after it)
    "dangling colon": re.compile(r"\bgives\s*:\s*$"),
    # a hyphen where running text means a minus sign ("legs at 0, 120 and -120 degrees"): U+2212 is the sign
    "hyphen as minus sign": re.compile(r"(?:(?<=\s)|(?<=\()|^)-\d"),
}
#: name -> pattern, on the LaTeX source of the mathematics.
MATH_PATTERNS = {
    "e-notation": re.compile(r"(?<![\w.\\])\d+(?:\.\d+)?e-?\d+\b"),
    "**": re.compile(r"\*\*"),
    "sqrt(": re.compile(r"(?<!\\)\bsqrt\("),
    "typeset boolean": re.compile(r"\\text(?:rm|tt)?\{\s*(?:True|False)\s*\}|\\mathrm\{(?:True|False)\}"),
    "array(": re.compile(r"\barray\("),
    "rounded zero": re.compile(r"(?<![\d.])-0\.0+(?![\d])"),
    "trailing zeros": re.compile(r"(?<![\w.])\d+\.0{4,}(?!\d)"),
    "numerical zero as a value": re.compile(r"(?:\\sigma_\{\\min\}|\\text\{residual\})[^=]*=\s*[\d.]+\s*\\times\s*"
                                            r"10\^\{-(?:[2-9]\d|\d{3,})\}"),
    # a program name set in italics as a subscript word (tau_{plus}); \min, \text{...} are not caught
    "word as subscript": re.compile(r"_\{[a-z]{3,}\}"),
    "0 = 0": re.compile(r"(?:^|[,&{(]|\\ |\\\\)\s*0\s*=\s*0\s*(?:$|[,.}\\])"),
    # a cofactor of one written out, "= (1) g_3" or "\left(1\right) g_{3}"
    "cofactor 1": re.compile(r"(?:\\left)?\(\s*1\s*(?:\\right)?\)\s*(?:\\,\s*)?[a-zA-Z\\]"),
    # a subscript of two digits without braces ("R_33"), which sets only the first digit low
    "unbraced subscript": re.compile(r"_\d\d"),
    # a point of the robot in italic, where the notation page sets points bold ("$A_i$" for $\mathbf A_i$); C with
    # a digit is left out, as C_2 and C_4 also name Galois groups
    "point in italic": re.compile(r"(?<!mathbf )(?<!mathbf\{)(?<![\\\w{}])(?:[ACV]_i|[AV]_\{?[1-3]\}?)(?![\w{}])"),
    # a first power written with its exponent ("\rho_{1x}^{1}")
    "exponent one": re.compile(r"\^(?:\{1\}|1(?![\d./]))"),
}
#: name -> pattern, on a block's text with its mathematics kept as LaTeX (a value and its name may sit in
#: two formulas): a quantity that vanishes printed as a small value, "largest σ_min = 5.5 × 10⁻¹⁶".
MIXED_PATTERNS = {
    "numerical zero as a value": re.compile(r"(?:\\sigma_\{\\min\}|\|\\mathbf A\\mathbf t\|)[^=:;]{0,20}(?:=|:)\s*(?:\\\()?\s*"
                                            r"[\d.]+\s*\\times\s*10\^\{-(?:1[3-9]|[2-9]\d|\d{3,})\}"),
}
#: In the data of a 3-D view (plotly's JSON in a script): a trace named by a missing label.
UNNAMED_TRACE = re.compile(r'"name":\s*"None"')
_BLOCK = {"p", "li", "td", "th", "dt", "dd", "h1", "h2", "h3", "h4", "h5", "h6", "pre", "div", "figcaption",
          "caption", "blockquote", "summary", "table", "tr", "ul", "ol", "dl", "section", "figure", "br"}


def _is_code_block(el) -> bool:
    classes = el.get("class") or []
    return el.name == "div" and any(c.startswith("highlight-") for c in classes)


#: Stands for the n-th formula in a block of :func:`_parts` (a character no page holds).
_FORMULA = re.compile("\x00(\\d+)\x00")


@functools.lru_cache(maxsize=64)  # every page of the book: test_references reads the same parts (one test process)
def _parts(html: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """One parse of a page: its reader blocks with each formula marked by its number, and the formulas."""
    soup = BeautifulSoup(html, "html.parser")
    article = soup.select_one("article.bd-article") or soup.body or soup
    # the rerun box (ppps.book.provenance) holds commands and parameters to copy, and the API page's
    # signatures (dt.sig) are Python: code, not results
    for el in article.select("script, style, noscript, template, details, .toggle-hidden, div.cell_input, "
                             "a.headerlink, .copybtn, .ppps-rerun, dt.sig"):
        el.decompose()
    math = []
    for el in article.select("span.math, div.math, mjx-container, .MathJax_Preview"):
        math.append(el.get_text())
        el.replace_with(f" \x00{len(math) - 1}\x00 ")
    for el in article.find_all(True):
        if el.decomposed:
            continue
        in_output = el.find_parent(class_="cell_output") is not None
        # inline code written as code (a parameter's name in a table a cell prints) is code wherever it is
        literal = el.name == "code" and "literal" in (el.get("class") or [])
        if literal or (not in_output and (_is_code_block(el) or el.name == "code")):
            el.replace_with(" ")
    for el in article.find_all(_BLOCK):
        el.insert_before("\n")
        el.insert_after("\n")
    text = article.get_text()
    blocks = [re.sub(r"\s+", " ", b).strip() for b in text.split("\n")]
    return tuple(b for b in blocks if b), tuple(math)


def reader_parts(html: str, keep_math: bool = False) -> tuple[list[str], list[str]]:
    """The blocks of text a reader sees outside mathematics, and the LaTeX sources of the mathematics;
    with ``keep_math``, the blocks keep their mathematics as LaTeX in place."""
    marked, math = _parts(html)
    put = (lambda m: " " + math[int(m.group(1))] + " ") if keep_math else (lambda m: " ")
    blocks = [re.sub(r"\s+", " ", _FORMULA.sub(put, b)).strip() for b in marked]
    return [b for b in blocks if b], list(math)


def findings(name: str, html: str) -> list[str]:
    """``pattern: text`` for every program-output pattern on page ``name``."""
    blocks, math = reader_parts(html)
    found = []
    for block in blocks:
        for what, pattern in TEXT_PATTERNS.items():
            if what == "timing" and name in TIMINGS_ALLOWED:
                continue
            if what in ("None", "program identifier", "hyphen as minus sign") and name in PYTHON_VALUES_ALLOWED:
                continue
            m = pattern.search(block)
            if m:
                a = max(0, m.start() - 40)
                found.append(f"{what}: …{block[a:m.end() + 40]}…")
    for m in UNNAMED_TRACE.finditer(html):
        found.append(f"3-D view trace named None: …{html[max(0, m.start() - 80):m.end()]}…")
    for block in reader_parts(html, keep_math=True)[0]:
        for what, pattern in MIXED_PATTERNS.items():
            m = pattern.search(block)
            if m:
                found.append(f"{what} (text and math): …{block[max(0, m.start() - 40):m.end() + 20]}…")
    for tex in math:
        for what, pattern in MATH_PATTERNS.items():
            m = pattern.search(tex)
            if m:
                found.append(f"{what} in math: {tex[max(0, m.start() - 40):m.end() + 40]}")
    return found


def _pages():
    return sorted(p for p in HTML.glob("**/*.html") if p.name not in SKIPPED_PAGES
                  and "_static" not in p.parts and "_sources" not in p.parts and "_modules" not in p.parts)


def test_no_page_shows_program_output(built_book):
    bad = {}
    for page in _pages():
        name = str(page.relative_to(HTML))
        found = findings(name, page.read_text(encoding="utf-8"))
        if found:
            bad[name] = found
    report = "\n".join(f"{n}: {len(f)} finding(s)\n  " + "\n  ".join(f[:12]) for n, f in bad.items())
    assert not bad, "pages that show program output or raw source:\n" + report


# --- the scanner itself, on pages made here --------------------------------------------------------

def _page(body: str) -> str:
    return f"<html><body><article class='bd-article'>{body}</article></body></html>"


@pytest.mark.parametrize("body, expected", [
    ("<p>The remark: is reduced: False; done.</p>", "bare boolean"),
    ("<div class='cell_output'><div class='highlight-myst-ansi'><pre>True</pre></div></div>", "bare boolean"),
    ("<p>counts [4, 4, 4, 0]</p>", "Python list"),
    ("<p>names ['p_1', 'p_2']</p>", "Python list"),
    ("<div class='cell_output'><pre>[0. 0.]</pre></div>", "Python list"),
    ("<p>{'x': 1}</p>", "Python dict"),
    ("<p>at (0.0, 0.6, 0.8, 0.0)</p>", "Python tuple"),
    ("<p>q2**2 + 1</p>", "**"),
    ("<p>sqrt(3)/2</p>", "sqrt("),
    ("<p>rho1y + rho2y != 0</p>", "program operator"),
    ("<p>cond ~ 1/eps^2</p>", "program operator"),
    ("<p>error 2.4e-17 only</p>", "e-notation"),
    ("<div class='cell_output'><pre>array([1, 2])</pre></div>", "array("),
    ("<p>Derived: q_{1}^{2} + 1</p>", "raw LaTeX"),
    ("<p>the \\frac{1}{2} factor</p>", "raw LaTeX"),
    ("<td>solved on (0.002 s)</td>", "timing"),
    ("<p><span class='math'>\\(2.4e-17\\)</span></p>", "e-notation in math"),
    ("<p>One component(s), of which one with real points.</p>", "count grammar"),
    ("<p>form 1 component, 1 of them real</p>", "count grammar"),
    ("<p>One self-motion component, one of them real.</p>", "count grammar"),
    ("<p>for each of the one elimination</p>", "count grammar"),
    ("<p>finite solution sets of sizes 2, 4.</p>", "count grammar"),
    ("<p>a solver sees finite sets of 2, 4 modes</p>", "count grammar"),
    ("<p>For the design paper the map</p>", "count grammar"),
    ("<p>this design’s −0.0000 tilt</p>", "rounded zero"),
    ("<p>fitted radius 0.5774, ratio 2.000000).</p>", "trailing zeros"),
    ("<p>σmin = 6.5 × 10⁻³⁴</p>", "numerical zero as a value"),
    ("<p>x = 1/√(3), y = 0</p>", "√ of one term in parentheses"),
    ("<div class='cell_output'><pre>None</pre></div>", "None"),
    ("<p><span class='math'>\\(R_{33} = -0.0000\\)</span></p>", "rounded zero in math"),
    ("<p><span class='math'>\\(\\sigma_{\\min}(\\mathbf A) = 6.5 \\times 10^{-34}\\)</span></p>", "numerical zero as a value in math"),
    ("<p><span class='math'>\\(\\frac{9 \\delta \\tau_{plus}}{8}\\)</span></p>", "word as subscript in math"),
    ("<p><span class='math'>\\(q_{4} = 0,\\ 0 = 0\\)</span></p>", "0 = 0 in math"),
    ("<script>Plotly.newPlot('v', [{\"mode\": \"markers\", \"name\": \"None\"}])</script>", "3-D view trace named None"),
    ("<li>on <span class='math'>\\(\\Sigma_{1}\\)</span>: 3600 points, largest <span class='math'>\\(\\sigma_{\\min}\\)</span> = "
     "<span class='math'>\\(5.5 \\times 10^{-16}\\)</span></li>", "numerical zero as a value (text and math)"),
    ("<p>The identities D_complex_form, D_side_forms hold.</p>", "program identifier"),
    ("<p>A skew layout, legs at 0, 100 and -130 degrees.</p>", "hyphen as minus sign"),
    ("<p>turn the base by -15°, reverse the passive axis</p>", "hyphen as minus sign"),
    ("<p>Factor <span class='math'>\\(f_1\\)</span> gives <span class='math'>\\(\\Sigma_1\\)</span>:</p>", "dangling colon"),
    ("<p><span class='math'>\\(p_6 = \\left(1\\right) g_{3}\\)</span></p>", "cofactor 1 in math"),
    ("<p>It changes the sign of <span class='math'>\\(R_33\\)</span>.</p>", "unbraced subscript in math"),
    ("<p>the leg origin <span class='math'>\\(A_i\\)</span></p>", "point in italic in math"),
    ("<p>the cofactor of <span class='math'>\\(\\rho_{1x}^{1}\\)</span></p>", "exponent one in math"),
    ("<li>direction (1, 0, 0); <span class='math'>\\(|\\mathbf A\\mathbf t| = 7.9 \\times 10^{-17}\\)</span>.</li>",
     "numerical zero as a value (text and math)"),
])
def test_the_scanner_finds_program_output(body, expected):
    found = findings("page.html", _page(body))
    assert any(f.startswith(expected + ":") for f in found), found


@pytest.mark.parametrize("body", [
    "<p>True, and more: there is a self-motion through every position.</p>",
    "<p>The set <span class='math'>\\(\\{q_1 : q_1^2 = 1\\}\\)</span> and the interval [60, 120].</p>",
    "<details class='hide above-input'><summary>Show code cell source</summary>"
    "<div class='cell_input'><pre>x = [0, 1, 2]; print(x**2 == True)</pre></div></details>",
    "<div class='highlight-bibtex notranslate'><pre>@misc{x, title = {A_{1}}, note = {2.4e-17}}</pre></div>",
    "<div class='highlight-bash notranslate'><pre>python -m ppps.book --set leg_angles_deg=[0,90,-90]</pre></div>",
    "<p>Run <code class='literal'>--set leg_angles_deg=[0,90,-90]</code> to add it.</p>",
    "<p>The pose <span class='math'>\\(q = (1, 0, 0, 0)\\)</span> is the home position, q1 ≥ 0.</p>",
    "<p>Within 120 s and at 2.4 × 10⁻¹⁷; a coefficient of 1.5 × 10⁻²⁷ at ε = 10⁻⁷. None of them moves.</p>",
    "<p>The circle q(s) = cos(s) a + sin(s) b.</p>",
    "<p>Pages 56-61 and chapters 1–4; legs at 0, 100 and −130 degrees, a 3-RPR robot.</p>",
    "<p>Four components, two of them real; two components, one of them real; one component, which is real.</p>",
    "<p>a tilt of −0.05 and 0.0001, radius 1.0154, ratio 2 to six decimals; x = 1/√3 and √(x + 1)</p>",
    "<p><span class='math'>\\(1.5 \\times 10^{-27}\\)</span></p>",
    "<p><span class='math'>\\(\\mathbf A_i,\\ \\mathbf{C}_{1},\\ \\mathbf V_{2},\\ x^{12},\\ x^{1/2}\\)</span>; the Galois group "
    "<span class='math'>\\(C_2\\)</span> or <span class='math'>\\(A_4\\)</span></p>",
    "<p><span class='math'>\\(K_1\\bar\\eta_0 = 0,\\ \\sigma_{\\min} = 10^{-16},\\ x_{1} - 0.05 = 0,\\ \\xi_{+}\\)</span></p>",
    "<p><span class='math'>\\(\\begin{aligned} 0 &= \\rho_{1z} \\end{aligned}\\)</span></p>",
    "<li><span class='math'>\\(\\sigma_{\\min}\\)</span> is zero to working precision, at most "
    "<span class='math'>\\(5.5 \\times 10^{-16}\\)</span></li>",
])
def test_the_scanner_accepts_prose_code_and_mathematics(body):
    assert findings("page.html", _page(body)) == []


def test_timings_are_allowed_on_the_reproducibility_page_only():
    body = "<td>executed in (0.002 s)</td>"
    assert findings("reproducibility.html", _page(body)) == []
    assert findings("01-geometry.html", _page(body))
