"""LaTeX for readers: numbers in scientific notation and long sums broken over lines.

The chapters show every result as typeset mathematics; these helpers keep a
displayed formula narrower than the book's text column (about 55 characters
of rendered mathematics) and write small numbers as ``2.4 \\times 10^{-17}``
rather than in e-notation.
"""
from __future__ import annotations

import re

import sympy as sp

__all__ = ["sci", "signed", "angles_words", "largest_residual_words", "tex_width", "break_tex", "break_sum", "lines_aligned"]

#: The printed width (in :func:`tex_width` units) of a displayed formula that fits the text column at 800 px.
COLUMN = 58


#: The minus sign of running text (U+2212), not the hyphen.
MINUS = "\u2212"


def signed(text) -> str:
    """A number written for running text, outside mathematics: a leading hyphen becomes the minus sign.

    Examples
    --------
    >>> signed(-120), signed("-2/3"), signed(15)
    ('−120', '−2/3', '15')
    """
    text = str(text)
    return MINUS + text[1:] if text.startswith("-") else text


def angles_words(angles, last: str = ", ") -> str:
    """Leg angles for running text, each with its minus sign: ``0, 120, −120`` (``last`` before the last).

    Examples
    --------
    >>> angles_words([0, 100, -130], last=" and ")
    '0, 100 and −130'
    """
    words = [signed(a) for a in angles]
    return ", ".join(words[:-1]) + last + words[-1] if len(words) > 1 else "".join(words)


def largest_residual_words(values, tolerance: float = 1e-12) -> str:
    """The largest of numeric residuals for a sentence: "zero to working precision" when each is below
    ``tolerance``, else the largest as ``$...$``.

    Examples
    --------
    >>> largest_residual_words([4.4e-16, 1e-17])
    'zero to working precision, at most $4.4 \\\\times 10^{-16}$'
    >>> largest_residual_words([0.03])
    '$0.03$'
    """
    largest = max(abs(float(v)) for v in values)
    if largest < tolerance:
        # no bracket after the formula: a line may break between a formula and a closing bracket
        return f"zero to working precision, at most ${sci(largest)}$" if largest else "exactly zero"
    return f"${sci(largest)}$"


def sci(x, digits: int = 1) -> str:
    """A float as LaTeX (no dollars): plain for moderate sizes, else ``m \\times 10^{e}``.

    Examples
    --------
    >>> sci(2.4e-17)
    '2.4 \\\\times 10^{-17}'
    >>> sci(0.25), sci(1234.5)
    ('0.25', '1234')
    >>> sci(0)
    '0'
    """
    x = float(x)
    if x == 0:
        return "0"
    if 1e-3 <= abs(x) < 1e4:  # enough significant digits to keep every integer digit (no e-notation)
        plain = f"{x:.{max(digits, 3, len(str(int(abs(x)))))}g}"
        if "e" not in plain:  # 9999.9 rounds to 1e+04: written as a power of ten below
            return plain
    m, e = f"{x:.{digits}e}".split("e")
    return rf"{m} \times 10^{{{int(e)}}}"


def lines_aligned(lhs: str, pieces, rhs: str = "", width: int = COLUMN) -> str:
    """``lhs pieces... rhs`` set in an ``aligned`` block, each line at most ``width`` wide.

    ``pieces`` are LaTeX terms already carrying their leading sign (``"+ a"``,
    ``"- b"``) except the first.
    """
    lines, cur = [], ""
    for p in pieces:
        if cur and tex_width(cur + p) + (tex_width(lhs) if not lines else 4) > width:
            lines.append(cur)
            cur = p
        else:
            cur = f"{cur} {p}" if cur else p
    lines.append(cur)
    if len(lines) == 1:
        return f"{lhs} {lines[0]} {rhs}".strip()
    head = lhs.rstrip()
    head = f"{head[:-1]} &= {lines[0]}" if head.endswith("=") else f"{head} &{lines[0]}"
    body = head + "".join(rf" \\ &\quad {ln}" for ln in lines[1:])
    return r"\begin{aligned}" + body + f" {rhs}" + r"\end{aligned}"


def break_sum(lhs: str, expr, rhs: str = "", width: int = COLUMN, gens=None) -> str:
    """LaTeX of ``lhs expr rhs`` with the terms of the expanded sum ``expr`` broken over lines.

    With ``gens`` the sum is written as a polynomial in those symbols, each
    coefficient (e.g. a polynomial in a design constant) kept together.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> break_sum("f =", x + y)
    'f = x + y'
    >>> "aligned" in break_sum("f =", sum(sp.Symbol(f"x{k}") ** 2 for k in range(40)), "= 0")
    True
    """
    expr = sp.expand(expr)
    if gens is None:
        terms = [sp.latex(t) for t in sp.Add.make_args(expr)]
        if expr.is_Add:
            terms = [sp.latex(t) for t in sp.Add.make_args(sp.Add(*sp.Add.make_args(expr)))]
            terms = [sp.latex(t) for t in expr.as_ordered_terms()]
    else:
        terms = []
        for monom, coeff in sp.Poly(expr, *gens).terms():
            m = sp.Mul(*(g ** e for g, e in zip(gens, monom)))
            c = coeff
            if m == 1 or c in (1, -1):
                terms.append(sp.latex(c * m))
            elif c.is_Add:
                terms.append(rf"\left({sp.latex(c)}\right) {sp.latex(m)}")
            else:
                terms.append(sp.latex(c) + r"\," + sp.latex(m))
    pieces = []
    for k, s in enumerate(terms):
        if k and s.startswith("-"):
            pieces.append("- " + s[1:].lstrip())
        else:
            pieces.append(s if k == 0 else "+ " + s)
    return lines_aligned(lhs, pieces, rhs, width)

_SIZING = re.compile(r"\\(?:left|right|[bB]ig{1,2}[lr]?)(?![a-zA-Z])")
_SPACES = {r"\qquad": 4.0, r"\quad": 2.0, r"\,": 0.5, r"\;": 0.8, r"\ ": 0.8, r"\!": 0.0}
_OPERATORS = set("+-=<>")
_WIDE_COMMANDS = {"sqrt": 1.5, "cdot": 1.5, "in": 2.0, "langle": 0.7, "rangle": 0.7, "det": 2.5,
                  "cos": 2.5, "sin": 2.5, "deg": 2.5, "mathrm": 0.0, "mathbf": 0.0, "boldsymbol": 0.0,
                  "bf": 0.0, "dot": 0.0, "bar": 0.0, "hat": 0.0}


def _group(s: str, i: int) -> tuple[str, int]:
    """The brace group (or single token) starting at ``s[i]``; return it and the index after it."""
    while i < len(s) and s[i] == " ":
        i += 1
    if i >= len(s):
        return "", i
    if s[i] == "{":
        depth = 0
        for j in range(i, len(s)):
            depth += {"{": 1, "}": -1}.get(s[j], 0)
            if depth == 0:
                return s[i + 1:j], j + 1
        return s[i + 1:], len(s)
    if s[i] == "\\":
        m = re.match(r"\\[a-zA-Z]+|\\.", s[i:])
        return m.group(0), i + len(m.group(0))
    return s[i], i + 1


def _matrix_width(body: str) -> float:
    rows = [r for r in re.split(r"\\\\", body) if r.strip()]
    columns: dict = {}
    for r in rows:
        for k, cell in enumerate(r.split("&")):
            columns[k] = max(columns.get(k, 0.0), tex_width(cell))
    return sum(columns.values()) + 2.0 * max(len(columns), 1)


def tex_width(tex: str) -> float:
    """A rough printed width of ``tex``, in units of about half an em (one italic letter).

    Fractions count their wider part, scripts 0.7 of their content, relations and binary
    operators their spacing, matrices the sum of their widest cells.

    Examples
    --------
    >>> tex_width("x+y") < tex_width(r"x + y + \\frac{a}{b}")
    True
    """
    s = _SIZING.sub("", tex)
    width, i = 0.0, 0
    while i < len(s):
        c = s[i]
        if s.startswith(r"\begin{", i):
            name, j = _group(s, i + 6)
            end = s.find(r"\end{" + name + "}", j)
            end = len(s) if end < 0 else end
            width += _matrix_width(s[j:end]) if "matrix" in name else tex_width(s[j:end])
            i = end + len(r"\end{" + name + "}")
            continue
        if c == "\\":
            space = next((k for k in _SPACES if s.startswith(k, i)
                          and not (k[-1].isalpha() and s[i + len(k):i + len(k) + 1].isalpha())), None)
            if space:
                width += _SPACES[space]
                i += len(space)
                continue
            m = re.match(r"\\([a-zA-Z]+)", s[i:])
            if not m:
                width += 1.0
                i += 2
                continue
            name = m.group(1)
            i += len(m.group(0))
            if name in ("frac", "dfrac", "tfrac"):
                num, i = _group(s, i)
                den, i = _group(s, i)
                width += max(tex_width(num), tex_width(den)) * 0.9 + 0.5
            elif name in ("text", "mathrm", "operatorname"):
                arg, i = _group(s, i)
                width += len(arg) * 0.9 if name == "text" else tex_width(arg)
            elif name == "sqrt":
                arg, i = _group(s, i)
                width += 1.5 + tex_width(arg)
            else:
                width += _WIDE_COMMANDS.get(name, 1.1)
            continue
        if c in "_^":
            arg, i = _group(s, i + 1)
            width += 0.7 * tex_width(arg)
            continue
        if c in "{} ":
            i += 1
            continue
        width += 2.2 if c in _OPERATORS else (0.6 if c in ",.;()[]|" else 1.0)
        i += 1
    return width


def _split_top(s: str, at) -> list[str]:
    """Split ``s`` before every position where ``at(s, i)`` is true, at brace depth 0 and outside ``\\left..\\right``."""
    parts, depth, start, i = [], 0, 0, 0
    while i < len(s):
        if s.startswith(r"\left", i) and not s[i + 5:i + 6].isalpha():
            depth += 1
            i += 5
            continue
        if s.startswith(r"\right", i) and not s[i + 6:i + 7].isalpha():
            depth -= 1
            i += 6
            continue
        if s.startswith(r"\begin{", i):
            depth += 1
        elif s.startswith(r"\end{", i):
            depth -= 1
        c = s[i]
        if c == "\\":
            i += 2 if i + 1 < len(s) and not s[i + 1].isalpha() else len(re.match(r"\\[a-zA-Z]*", s[i:]).group(0)) or 1
            continue
        if c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
        elif depth == 0 and i > start and at(s, i):
            parts.append(s[start:i])
            start = i
        i += 1
    parts.append(s[start:])
    return [p for p in parts if p.strip()]


def _is_binary_sign(s: str, i: int) -> bool:
    if s[i] not in "+-=":
        return False
    before = s[:i].rstrip()
    return bool(before) and before[-1] not in "+-=(,{&[" and not before.endswith((r"\left(", r"\ ", r"\quad"))


def _list_items(s: str) -> list[str]:
    """``a,\\ b,\\ c`` as ``['a,', 'b,', 'c']`` (top-level separators ``,\\ ``, ``,\\;``, ``,\\quad``)."""
    sep = re.compile(r",\s*(?:\\ |\\;|\\quad|\\qquad)\s*")
    items, start = [], 0
    for piece in _split_top(s, lambda t, i: t[i] == "," and sep.match(t, i) is not None):
        items.append(piece)
    out = []
    for k, piece in enumerate(items):
        if k > 0:
            piece = sep.sub("", piece, count=1) if sep.match(piece) else piece
        out.append(piece.strip() + ("," if k < len(items) - 1 else ""))
    return out


def _pack(tokens: list[str], width: float) -> list[str]:
    lines, line = [], ""
    for t in tokens:
        if line and tex_width(line + t) > width:
            lines.append(line.rstrip())
            line = t.lstrip()
        else:
            line += t
    if line:
        lines.append(line.rstrip())
    return lines


def _break_piece(piece: str, width: float) -> list[str]:
    if tex_width(piece) <= width:
        return [piece]
    tokens = _split_top(piece, _is_binary_sign)
    if max(tex_width(t) for t in tokens) > width:
        # the width is inside \left( ... \right): make the delimiters unpaired so lines may break inside
        loose = re.sub(r"\\left(?=[(\[.|])", r"\\bigl", re.sub(r"\\right(?=[)\].|])", r"\\bigr", piece))
        loose = re.sub(r"\\bigl\[(\s*\\begin\{matrix\})", r"\\left[\1", loose)
        loose = re.sub(r"(\\end\{matrix\}\s*)\\bigr\]", r"\1\\right]", loose)
        tokens = _split_top(loose, _is_binary_sign)
    return _pack(tokens, width)


def break_tex(tex: str, width: float) -> str:
    r"""``tex`` unchanged if it fits ``width`` units, else the lines of an ``aligned`` environment.

    The lines are the top-level items of a list (``a,\ b``) and, within a too wide item, the
    terms of its sums packed greedily; continuation lines are indented by a ``\quad``.
    """
    if tex_width(tex) <= width or r"\\" in tex or r"\begin{aligned}" in tex:
        return tex
    lines = []
    for item in _list_items(tex):
        broken = _break_piece(item, width)
        lines += [broken[0]] + [r"\quad " + b for b in broken[1:]]
    if len(lines) == 1:
        return tex
    return r"\begin{aligned}&" + r"\\&".join(lines) + r"\end{aligned}"
