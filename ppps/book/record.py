"""Recording a chapter's verdict on an item of the paper.

A chapter calls :func:`verdict` once per registry item it checks.  Each call
shows the verdict in the page and appends it to a machine-readable sidecar,
``<executed notebook>.records.json``, whose path the build driver passes in
the environment variable ``PPPS_RECORD_FILE``.  Run interactively (no such
variable), the records are kept in :data:`RECORDS` only.
"""
from __future__ import annotations

import json
import os
import re

from ..paper import VERDICTS, item

__all__ = ["verdict", "table", "RECORDS", "RECORD_FILE_VARIABLE", "readable", "reason_line", "first_clause", "first_sentence",
           "verdict_box", "ledger_label", "verdict_class", "within_budget", "BUDGET_VERDICT", "finding",
           "finding_box"]

#: The verdict of a result whose exact step used up its CPU budget.
BUDGET_VERDICT = "not computed within the budget"

RECORD_FILE_VARIABLE = "PPPS_RECORD_FILE"
#: The records made so far in this process.
RECORDS: list = []


def _jsonable(value):
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (bool, int, float, str)) or value is None:
        return value
    return str(value)


def _latex_of(text: str) -> str:
    """LaTeX of a stored constant such as ``4*sqrt(3)/9`` (the text itself if it does not parse)."""
    import sympy as sp

    try:
        return sp.latex(sp.sympify(text))
    except (sp.SympifyError, TypeError, SyntaxError):
        return text


def _escape_markdown(text: str) -> str:
    """Escape Markdown emphasis outside ``$...$`` math (remarks often quote ``q2**2``)."""
    parts = text.split("$")
    for k in range(0, len(parts), 2):
        parts[k] = parts[k].replace("\\", "\\\\").replace("*", "\\*").replace("_", "\\_")
    return "$".join(parts)


_SUPERSCRIPT = str.maketrans("0123456789-+", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺")


def _scientific(m) -> str:
    """``2.4e-17`` as ``2.4 × 10⁻¹⁷`` (``1e-5`` as ``10⁻⁵``)."""
    mantissa, exponent = m.group(1), str(int(m.group(2)))
    power = "10" + exponent.translate(_SUPERSCRIPT)
    return power if mantissa in ("1", "1.0") else f"{mantissa} × {power}"


def readable(text: str) -> str:
    r"""A remark or evidence text for a reader: program notation outside ``$...$`` made typographic.

    ``q2**2`` becomes ``q2²``, ``sqrt(3)`` becomes ``√3`` (``sqrt(x + 1)`` becomes ``√(x + 1)``), a
    product star a middle dot, the booleans ``True``/``False`` the words yes/no, Python list brackets
    and quotes are dropped,
    ``>=``, ``<=``, ``!=`` and ``pi`` become ≥, ≤, ≠ and π, ``1e-5`` becomes 10⁻⁵, bare LaTeX
    fragments (``q_{1}^{2}``) are put in math mode, and so are the variables ``rho1y`` and ``q1``, the
    determinants ``det A``, ``det B`` (bold, as matrices) and the points ``A1``, ``C3``, ``V2`` (bold, as vectors).

    Examples
    --------
    >>> readable("q2**2 + 3*sqrt(3)/4 = 0 is reduced: False; ['p_1', 'p_2']")
    'q2² + 3·√3/4 = 0 is reduced: no; p_1, p_2'
    >>> readable("rho1y + rho2y != 0 within 2.4e-17, angles of 2pi/3, q1 >= 0")
    '$\\rho_{1y} + \\rho_{2y} \\ne 0$ within 2.4 × 10⁻¹⁷, angles of 2π/3, $q_{1} \\ge 0$'
    >>> readable("det B never vanishes; C3 from the joints of leg 3, and $\\det A$ as printed")
    '$\\det\\mathbf{B}$ never vanishes; $\\mathbf{C}_{3}$ from the joints of leg 3, and $\\det A$ as printed'
    """
    import re

    parts = str(text).split("$")
    for k in range(0, len(parts), 2):
        t = parts[k]
        t = re.sub(r"\*\*\(?(-?\d+)\)?", lambda m: m.group(1).translate(_SUPERSCRIPT), t)
        t = re.sub(r"(?<=[\w)])\^(-?\d+)\b", lambda m: m.group(1).translate(_SUPERSCRIPT), t)
        t = re.sub(r"sqrt\((\w+)\)", r"√\1", t.replace("**", "^")).replace("sqrt(", "√(")
        t = re.sub(r"(?<=[\w)])\*(?=[\w(√])", "·", t)
        t = re.sub(r"\bTrue\b(?!,?\s+[a-z])", "yes", t)
        t = re.sub(r"\bFalse\b", "no", t)
        t = t.replace(">=", "≥").replace("<=", "≤").replace("!=", "≠").replace(" ~ ", " ∼ ")
        t = re.sub(r"(?<![A-Za-z])eps(?![A-Za-z])", "ε", t)
        t = re.sub(r"(?<=\d)pi\b|\bpi\b", "π", t)
        t = re.sub(r"(?<![\w.])(\d+(?:\.\d+)?)[eE]([-+]?\d+)\b", _scientific, t)
        t = re.sub(r"\[((?:'[^']*'(?:, )?)+)\]", lambda m: m.group(1).replace("'", ""), t)
        t = re.sub(r"( *)([A-Za-z0-9(){}_^+\- ]*[_^]\{[^$]*\})",
                   lambda m: m.group(1) + "$" + m.group(2).strip() + "$", t)
        parts[k] = t
    text = "$".join(parts)
    parts = text.split("$")
    for k in range(0, len(parts), 2):
        parts[k] = re.sub(r"\brho_?([1-3i])([xyz])\b", r"$\\rho_{\1\2}$", parts[k])
        parts[k] = re.sub(r"\bq([1-4])\b", r"$q_{\1}$", parts[k])
        parts[k] = re.sub(r"\bdet ([A-Z])\b", r"$\\det\\mathbf{\1}$", parts[k])
        parts[k] = re.sub(r"\b([ACV])([1-3])\b", r"$\\mathbf{\1}_{\2}$", parts[k])
    return _joined_math("$".join(parts))


#: An operator between two formulas, or between a formula and a number, that joins them into one formula.
_OPERATOR_TEX = {" ": "", "+": "+", "-": "-", "−": "-", "=": "=", "≠": r"\ne", "≤": r"\le", "≥": r"\ge", "·": r"\cdot"}
_BETWEEN = re.compile(r"\$([^$]+)\$ ?([-+=≠≤≥·−]| ) ?\$([^$]+)\$")  # a space alone: a product, "q1 q4"
_THEN_NUMBER = re.compile(r"\$([^$]+)\$ ?([=≠≤≥]) ?(\d+(?:\.\d+)?)(?![\w.×])")


def _joined_math(text: str) -> str:
    r"""Formulas that one operator joins made one formula: ``$a$ + $b$ = 0`` becomes ``$a + b = 0$`` (mathematics set
    in pieces reads as words between symbols); two symbols side by side are a product.  A long formula that its
    writer split into pieces so that it can wrap (``$a + b$ $+\ c$``) is left as it is.

    Examples
    --------
    >>> _joined_math("$q_{1}$ $q_{4}$ = 0 and $a + b$ $+\\ c$")
    '$q_{1} q_{4} = 0$ and $a + b$ $+\\ c$'
    """
    def join(m):
        left, op, right = m.groups()
        if op == " " and any(c in left + right for c in "+-=\\"):  # a long formula split on purpose, to wrap
            return m.group(0)
        return f"${left} {_OPERATOR_TEX[op]} {right}$".replace("  ", " ")

    previous = None
    while previous != text:
        previous = text
        text = _BETWEEN.sub(join, text)
    return _THEN_NUMBER.sub(lambda m: f"${m.group(1)} {_OPERATOR_TEX[m.group(2)]} {m.group(3)}$", text)


#: What a reason line says when a chapter gave none and the remark gives no first clause.
_DEFAULT_REASONS = {
    ("exact", "equation"): "The derived equation is the printed one.",
    ("exact", "figure"): "The figure drawn from the computation shows what the paper's figure and caption show.",
    ("exact", "claim"): "The computation confirms the claim as stated.",
    ("regenerated", "figure"): "The paper's source has no image; the figure is redrawn from the computation and agrees "
                               "with its caption.",
    ("differs", None): "The computation contradicts what the paper states.",
    ("not reproduced", None): "The check could not be carried out.",
    ("holds with a remark", None): "The content holds; the remark states the slip.",
}


def first_clause(text: str, minimum: int = 20) -> str:
    """The first clause of a remark (up to ``.``, ``;`` or ``:`` outside brackets, at least ``minimum`` long).

    Examples
    --------
    >>> first_clause("Loosely worded: the circle lies on the ellipsoid (q4 = 0; q1 = 0). It misses the cylinder.")
    'Loosely worded: the circle lies on the ellipsoid (q4 = 0; q1 = 0)'
    """
    depth = 0
    text = text.strip()
    for i, c in enumerate(text):
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth = max(0, depth - 1)
        elif c in ".;:" and depth == 0 and i >= minimum and (i + 1 == len(text) or text[i + 1] == " "):
            if c == "." and text[max(0, i - 3):i + 1] in ("e.g.", "i.e."):
                continue
            return text[:i]
    return text.rstrip(".")


def first_sentence(text: str) -> str:
    """The first sentence of a remark: up to the first ``.`` followed by a space, outside brackets and math.

    Examples
    --------
    >>> first_sentence("The set is not reduced ($p_6 = q_2 p_3$. say). The rest holds.")
    'The set is not reduced ($p_6 = q_2 p_3$. say).'
    >>> first_sentence("One sentence, e.g. this one")
    'One sentence, e.g. this one.'
    """
    depth, math = 0, False
    text = text.strip()
    for i, c in enumerate(text):
        if c == "$":
            math = not math
        elif math:
            continue
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth = max(0, depth - 1)
        elif c == "." and depth == 0 and (i + 1 == len(text) or text[i + 1] == " "):
            if text[max(0, i - 3):i + 1] in ("e.g.", "i.e.") or text[max(0, i - 2):i + 1] == "cf.":
                continue
            return text[:i + 1]
    return text.rstrip(".") + "."


def reason_line(record: dict) -> str:
    """One line saying why a verdict holds: the chapter's ``reason``, else one made from the record.

    The line made from the record names the constant of an "up to normalisation", or takes the
    first clause of the remark, or says what the verdict means for this kind of item.
    """
    if record.get("reason"):
        return str(record["reason"]).strip()
    v, kind = record["verdict"], item(record["item"]).kind
    if v == "up to normalisation" and record.get("constant") is not None:
        return (f"The printed form is the derived one multiplied by the constant ${_latex_of(record['constant'])}$; "
                "nothing else differs.")
    if record.get("remark"):
        return first_clause(str(record["remark"])) + "."
    return _DEFAULT_REASONS.get((v, kind)) or _DEFAULT_REASONS.get((v, None)) or f"Verdict: {v}."


def ledger_label(item_id: str) -> str:
    """The label of an item's row in the verification ledger."""
    return f"ledger-{item_id}"


def verdict_class(verdict: str) -> str:
    """The CSS class of a verdict: ``ppps-verdict-up-to-normalisation``."""
    return "ppps-verdict-" + verdict.replace(" ", "-")


def verdict_box(record: dict) -> str:
    """A verdict as a MyST admonition: the claim judged, the verdict, one line of reason, the ledger row."""
    it = item(record["item"])
    lines = [f":::{{admonition}} Verdict: {record['verdict']}",
             f":class: ppps-verdict {verdict_class(record['verdict'])}", "",
             f"**Claim judged** ({it.location}): {_escape_markdown(readable(it.summary))}.", "",
             f"**Why:** {_escape_markdown(readable(reason_line(record)))}", ""]
    remark = record.get("remark")
    if remark and readable(reason_line(record)).rstrip(".") != readable(remark).strip().rstrip("."):
        label = "Slip" if record["verdict"] == "holds with a remark" else "Remark"  # as the ledger names it
        lines += [f"**{label}:** {_escape_markdown(readable(remark))}", ""]
    lines += [f"{{ref}}`See its row in the verification ledger <{ledger_label(it.id)}>`", ":::"]
    return "\n".join(lines)


class _Shown:
    """What :func:`verdict` returns: shows the verdict as a box in the page."""

    def __init__(self, record):
        self.record = record

    def _repr_markdown_(self):
        return verdict_box(self.record)

    def __repr__(self):
        r = self.record
        return f"verdict {r['item']}: {r['verdict']}"


def verdict(item_id: str, verdict: str, *, reason: str | None = None, evidence=None,
            derived: str | None = None, constant=None, remark: str | None = None,
            anchor: str | None = None):
    """Record and show the verdict of this chapter on one item of the paper.

    Parameters
    ----------
    item_id : str
        An id from :data:`ppps.paper.ITEMS`.
    verdict : str
        One of :data:`ppps.paper.VERDICTS`.
    reason : str, optional
        One line saying why the verdict holds (prose, inline ``$...$`` math allowed).
    evidence : dict, optional
        Numbers and expressions backing the verdict (JSON-friendly; other
        values are stored as strings).
    derived : str, optional
        The derived form, in LaTeX.
    constant : optional
        For "up to normalisation": the constant c with printed = c * derived.
    remark : str, optional
        A remark or erratum on the paper's text, notation, caption or figure.
    anchor : str, optional
        The label of the section of the page that proves it.

    Raises
    ------
    KeyError
        For an unknown item id.
    ValueError
        For an unknown verdict, or "up to normalisation" without the constant.
    """
    it = item(item_id)
    if verdict not in VERDICTS:
        raise ValueError(f"verdict must be one of {', '.join(map(repr, VERDICTS))}; got {verdict!r}")
    if verdict == "up to normalisation" and constant is None:
        raise ValueError("a verdict 'up to normalisation' must say which constant")
    if verdict == "holds with a remark" and not remark:
        raise ValueError("a verdict 'holds with a remark' must give the remark")
    if verdict == "regenerated" and remark:
        raise ValueError("a regenerated figure whose caption or text has a slip is graded 'holds with a remark' "
                         "(the definition of 'regenerated'); give that verdict with the remark")
    if remark and not remark.rstrip().endswith((".", "!", "?")):  # a remark is a sentence, with its full stop
        remark = remark.rstrip() + "."
    rec = _jsonable({
        "item": it.id, "verdict": verdict, "constant": None if constant is None else str(constant),
        "derived": derived, "reason": reason, "remark": remark, "anchor": anchor, "evidence": evidence or {},
    })
    _append(rec)
    return _Shown(rec)


def _append(rec: dict):
    RECORDS.append(rec)
    path = os.environ.get(RECORD_FILE_VARIABLE)
    if path:
        with open(path, "w", encoding="utf-8") as fh:
            json.dump(RECORDS, fh, indent=1, sort_keys=True)


def finding_box(f: dict) -> str:
    """A finding (the record of a :class:`ppps.findings.Finding`) as a MyST admonition."""
    checks = "; ".join(c.rstrip().rstrip(".;") for c in f.get("checks") or [])  # one stop, the box's
    lines = [f":::{{admonition}} Finding ({f['standing']})", ":class: ppps-finding", "",
             _escape_markdown(readable(f["statement"])), "",
             f"**Scope:** {_escape_markdown(readable(f['scope']))}.", "",
             f"**How:** {_escape_markdown(readable(f['method']))}" + (f"; checked: {_escape_markdown(readable(checks))}" if checks else "")
             + f" (`{f['function']}`).", ":::"]
    return "\n".join(lines)


class _FindingShown:
    def __init__(self, record):
        self.record = record

    def _repr_markdown_(self):
        return finding_box(self.record)

    def __repr__(self):
        return f"finding {self.record['id']} ({self.record['standing']})"


def finding(result, *, anchor: str | None = None):
    """Record and show one result beyond the paper: a :class:`ppps.findings.Finding`.

    The record (``{"item": None, "finding": {...}}``) goes to the run's sidecar, from which the
    build writes the "Beyond the paper" section of Key results and the ``findings`` list of
    ``results.json``.  ``anchor`` is the label of the section of the page that shows it.
    """
    from dataclasses import replace

    from ..findings import Finding

    if not isinstance(result, Finding):
        raise TypeError(f"finding() takes a ppps.findings.Finding, got {type(result).__name__}")
    if anchor:
        result = replace(result, anchor=anchor)
    rec = _jsonable({"item": None, "finding": result.record()})
    _append(rec)
    return _FindingShown(rec["finding"])


class _Unfinished:
    """What :func:`within_budget` shows when the step used up its budget: one sentence."""

    def __init__(self, record):
        self.record = record

    def _repr_markdown_(self):
        r = self.record
        return (f"*Not computed within the budget:* {r['step_text']} used up its budget of {r['limit']} for this "
                f"design; the page goes on without it{r['instead']}.")


def within_budget(step: str, function, *args, item_id: str | None = None, instead: str = "", **kwargs):
    """``function(*args, **kwargs)``, or ``None`` when an exact step inside it used up its CPU budget.

    A step past its budget (:class:`ppps.numberfield.ComputationLimitError`, raised by
    :func:`ppps.numberfield.time_budget`) does not stop the chapter: the page shows one sentence
    saying which result was not computed, a record with the verdict :data:`BUDGET_VERDICT` is
    written (for ``item_id``, an item of the paper, when given; for the step otherwise), and the
    chapter goes on with what it has.  ``instead`` says, after "goes on without it", what the page
    uses in its place (e.g. ", using the closed form of the components").  Any other error is
    raised as usual: a bad design still stops its chapter at once.

    Returns
    -------
    (result, shown)
        The function's value and ``None``; or ``None`` and the sentence to display.

    Examples
    --------
    >>> from ppps import numberfield
    >>> def spin():
    ...     with numberfield.time_budget(None, "a loop", 0.05):
    ...         while True:
    ...             pass
    >>> value, shown = within_budget("the loop", spin)
    >>> value is None, shown.record["verdict"]
    (True, 'not computed within the budget')
    >>> within_budget("a sum", sum, [1, 2])
    (3, None)
    """
    from ..numberfield import ComputationLimitError

    try:
        return function(*args, **kwargs), None
    except ComputationLimitError as exc:
        limit = str(exc.limit).removeprefix("of ")
        rec = _jsonable({"item": item_id, "step": step, "verdict": BUDGET_VERDICT, "limit": limit,
                         "engine_step": exc.step, "design": getattr(exc.design, "name", None),
                         "reason": f"{step[:1].upper()}{step[1:]} used up its budget of {limit}."})
        _append(rec)
        shown = _Unfinished(dict(rec, step_text=step, instead=instead))
        return None, shown


def table(caption: str, rows: str, label: str = "", css_class: str = ""):
    r"""A Markdown table of a page (``| a | b |`` lines) with its number and caption, for ``display``.

    The table goes into a MyST ``table`` directive, so Sphinx numbers it ("Table 3") as it numbers the
    figures; ``label`` (a page-unique name, ``@run@-...`` in a template) makes it a target of ``{numref}``,
    ``css_class`` gives the table a class of the book's style sheet.

    Examples
    --------
    >>> print(table("The two tilt branches.", "| branch | R33 |\n|---|---|\n| flipped | -1 |").data)
    ```{table} The two tilt branches.
    :align: left
    <BLANKLINE>
    | branch | R33 |
    |---|---|
    | flipped | -1 |
    ```
    """
    from IPython.display import Markdown

    head = ([f"```{{table}} {caption}", ":align: left"] + ([f":name: {label}"] if label else [])
            + ([f":class: {css_class}"] if css_class else []))
    return Markdown("\n".join(head + ["", rows.strip("\n"), "```"]))

