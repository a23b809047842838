"""Pages and files generated from the chapters' records: the verification ledger,
the reproducibility appendix and ``results.json``.

The build driver calls :func:`write_pages` after every notebook has run and
before the HTML is built, and :func:`write_results` once the HTML is built;
both take the runs of the plan (objects with ``output``, ``template``,
``parameters``, ``records``, ``paper`` and ``variant``, see
:class:`ppps.book.plan.Run`).  Verdicts come from the paper's runs only: the
records of variant runs are ignored.
"""
from __future__ import annotations

import collections
import importlib.metadata
import json
import platform
import subprocess
import sys
from pathlib import Path

from .. import __version__
from ..paper import ITEMS, OUT_OF_SCOPE, VERDICT_DEFINITIONS, VERDICTS
from .record import (BUDGET_VERDICT, _escape_markdown, _latex_of, first_sentence, ledger_label, readable, reason_line,
                     verdict_class)
from ..typeset import break_tex
from .plan import book_runs

__all__ = ["collect", "collect_findings", "page_url", "findings_markdown", "write_pages", "write_results", "ledger_markdown", "key_results_markdown",
           "verdict_definitions_markdown", "RESULTS_SCHEMA", "KEY_PACKAGES", "NOT_CHECKED", "INPUT_LABEL", "slip"]

ROOT = Path(__file__).resolve().parents[2]
BOOK = ROOT / "book"
NOT_CHECKED = "not checked"
#: How the ledger and Key results mark an item that restates an input or a definition of the paper
#: (:attr:`ppps.paper.Item.role` ``"input"``): it is checked, but it is not counted among the results.
INPUT_LABEL = "restated as input"
#: the width (in :func:`ppps.typeset.tex_width` units) of a formula in a ledger row
LEDGER_TEX_WIDTH = 52
KEY_PACKAGES = ("jupyter-book", "sphinx", "myst-nb", "sympy", "numpy", "matplotlib", "pandas",
                "papermill", "python-flint", "sphinx-mathjax-offline")
RESULTS_SCHEMA = Path(__file__).with_name("results.schema.json")
#: the name of ``results.json``, written at the site's root next to its schema
RESULTS_FILE = "results.json"


def _load_records(runs) -> dict:
    """``{run output: sidecar dict}`` for every run that has a sidecar."""
    out = {}
    for run in runs:
        if run.records.exists():
            out[run.output] = json.loads(run.records.read_text(encoding="utf-8"))
    return out


def paper_runs(runs) -> list:
    """The runs of the plan that are the paper's chapters (the only source of verdicts)."""
    return [r for r in runs if r.paper]


def collect(runs) -> list[dict]:
    """One entry per registry item: the item, and its first record in the paper's runs (or none)."""
    runs = paper_runs(runs)
    sidecars = _load_records(runs)
    entries = []
    for it in ITEMS:
        found = None
        for run in runs:
            for rec in sidecars.get(run.output, {}).get("records", []):
                if rec["item"] == it.id:
                    found = dict(rec, run=run.output)
                    break
            if found:
                break
        entries.append({
            "id": it.id, "kind": it.kind, "location": it.location, "summary": it.summary,
            "printed": it.printed, "chapter": it.chapter, "role": it.role,
            "verdict": found["verdict"] if found else NOT_CHECKED,
            "constant": found.get("constant") if found else None,
            "derived": found.get("derived") if found else None,
            "remark": found.get("remark") if found else None,
            "reason": found.get("reason") if found else None,
            "anchor": found.get("anchor") if found else None,
            "run": found.get("run") if found else None,
            "evidence": found.get("evidence", {}) if found else {},
        })
    return entries


def collect_findings(runs) -> list[dict]:
    """The results beyond the paper recorded by the paper's runs and the atlas (not the variants),
    each once (the first record of an id): the paper's chapters in plan order, then the atlas's
    summary (the results for every layout), then the designs' pages.

    When ``runs`` hold no atlas run (the book's pages are written from the paper's runs and the
    variants), the atlas's runs of ``book/atlas.yml`` are added.
    """
    runs = list(runs)
    if not any(r.atlas for r in runs):
        from . import plan
        runs += plan.atlas_runs(plan.load_atlas())
    runs = ([r for r in runs if r.paper] + [r for r in runs if r.atlas == "summary"]
            + [r for r in runs if r.atlas == "profile"])
    sidecars = _load_records([r for r in runs if r.paper or r.atlas])
    out, seen = [], set()
    for run in runs:
        for rec in sidecars.get(run.output, {}).get("records", []):
            f = rec.get("finding")
            if f and f["id"] not in seen:
                seen.add(f["id"])
                out.append(dict(f, run=run.output))
    return out


def _finding_line(f, proofs: dict | None = None) -> str:
    """One finding's line; a method of ``proofs`` (method -> its letter) is named by its letter, not repeated."""
    label = (proofs or {}).get(f["method"])
    how = f"{f['standing']}, by proof {label} above" if label else f"{f['standing']}: {readable(f['method'])}"
    link = f" {{ref}}`Shown here <{f['anchor']}>`" if f.get("anchor") else f" {{doc}}`Shown here <{f['run']}>`"
    return (f"- {_escape_markdown(readable(f['statement']))} *Scope:* {_escape_markdown(readable(f['scope']))}. "
            f"*Standing:* {_escape_markdown(how)}.{link}")


def findings_markdown(findings: list[dict]) -> list[str]:
    """The "Beyond the paper" section of Key results: one line per finding."""
    if not findings:
        return []
    proved = sum(f["standing"] == "proved" for f in findings)
    lines = ["(key-beyond)=", "## Beyond the paper", "",
             f"Results the paper does not state, computed by the study for layouts other than the paper's as well: "
             f"{len(findings)} in all, {proved} proved exactly and {len(findings) - proved} observed by a stated "
             "sampling. Each line gives the scope and how it was established, and links to the section that "
             "shows it; the symbols are those of the [notation table](notation.md).", ""]
    proofs = _shared_proofs(findings)
    if proofs:
        lines += ["Findings stated for one design at a time share their proofs, written once here:", ""]
        lines += [f"- *Proof {label}:* {_escape_markdown(readable(method))}." for method, label in proofs.items()]
        lines += [""]
    return lines + [_finding_line(f, proofs) for f in findings] + [""]


def _shared_proofs(findings: list[dict], at_least: int = 3) -> dict:
    """``{method: letter}`` for the methods that ``at_least`` findings share (one per design, as the aspects)."""
    counts = collections.Counter(f["method"] for f in findings)
    shared = [m for m, n in counts.items() if n >= at_least]
    return {m: chr(ord("A") + k) for k, m in enumerate(shared)}


def _math(tex: str | None) -> str:
    """Inline math for a LaTeX string; plain words (no TeX markup) are shown as text."""
    if not tex:
        return "—"
    if not any(c in tex for c in "\\^_="):
        return _escape_markdown(tex)
    return "$" + tex.replace("\n", " ") + "$"


def _display(tex: str, indent: str) -> list[str]:
    """A displayed formula, broken over lines when it is wider than the ledger's column."""
    return [indent + "$$", indent + break_tex(tex.replace("\n", " "), LEDGER_TEX_WIDTH), indent + "$$", ""]


def _link(entry, text: str = "proof") -> str:
    if entry["anchor"]:
        return f"{{ref}}`{text} <{entry['anchor']}>`"
    if entry["run"]:
        return f"{{doc}}`{text} <{entry['run']}>`"
    # An item no chapter checked: this reference cannot resolve, so the strict build fails on it.
    return f"{{ref}}`not checked <unchecked-{entry['id']}>`"


def _row_link(entry, text: str = "ledger row") -> str:
    return f"{{ref}}`{text} <{ledger_label(entry['id'])}>`"


def _badge(verdict: str) -> str:
    """A verdict as a styled word (a span with the verdict's class)."""
    return f"[{verdict}]{{.ppps-badge .{verdict_class(verdict)}}}"


def _input_badge(entry) -> str:
    """The "restated as input" mark of an input item (empty for a result)."""
    return f" [{INPUT_LABEL}]{{.ppps-badge .ppps-input}}" if entry.get("role") == "input" else ""


def slip(entry) -> str:
    """What a reader is told is wrong with the paper's text: the remark's first sentence.

    For a "holds with a remark" (and a figure redrawn with a remark) this is the slip itself, not the
    reason the content holds; an entry with no remark gives its reason line.

    Examples
    --------
    >>> slip({"id": "eq-20", "verdict": "holds with a remark", "constant": None, "reason": "It holds.",
    ...       "remark": "The paper gives no matrices (only the form). The rest holds."})
    'The paper gives no matrices (only the form).'
    """
    if entry.get("remark"):
        return first_sentence(readable(entry["remark"]))
    return readable(_reason(entry))


def _reason(entry) -> str:
    if entry["verdict"] == NOT_CHECKED:
        return "No chapter recorded a verdict."
    return reason_line({"item": entry["id"], "verdict": entry["verdict"], "constant": entry["constant"],
                        "remark": entry["remark"], "reason": entry.get("reason")})


def _results(entries: list[dict]) -> list[dict]:
    """The entries that are results of the paper (not inputs or definitions it restates)."""
    return [e for e in entries if e.get("role") != "input"]


def _inputs(entries: list[dict]) -> list[dict]:
    return [e for e in entries if e.get("role") == "input"]


def _counts(entries: list[dict]) -> dict:
    """Verdict counts over the results only: the inputs the paper restates are counted apart."""
    results = _results(entries)
    return {v: sum(e["verdict"] == v for e in results) for v in VERDICTS + (NOT_CHECKED,)}


def _inputs_sentence(entries: list[dict]) -> str:
    inputs = _inputs(entries)
    if not inputs:
        return ""
    verdicts = sorted({e["verdict"] for e in inputs})
    return (f" Besides these, {len(inputs)} items restate an input or a definition of the paper (the leg origins "
            "with the base radius taken from the print, the platform vertices, the joints of leg 1 and the "
            f"placement of Eq. (11)); they are checked (verdict: {', '.join(verdicts)}) but not counted as results.")


def _counts_sentence(entries: list[dict]) -> str:
    counts = _counts(entries)
    return ("Verdicts: " + ", ".join(f"**{v}** {n}" for v, n in counts.items() if n)
            + f" (of {len(_results(entries))} results)." + _inputs_sentence(entries))


def verdict_definitions_markdown(entries: list[dict] | None = None) -> str:
    """The verdict vocabulary as a definition list; with ``entries``, each verdict names its items."""
    lines = []
    for v, text in VERDICT_DEFINITIONS.items():
        lines += [f"[{v}]{{.ppps-badge .{verdict_class(v)}}}", f":  {text[0].upper()}{text[1:]}"]
        if entries is not None:
            mine = [e for e in _results(entries) if e["verdict"] == v]
            if 0 < len(mine) <= 6:
                lines[-1] += " In this book: " + ", ".join(_row_link(e, e["location"]) for e in mine) + "."
            elif mine:
                lines[-1] += f" In this book: {len(mine)} items."
            else:
                lines[-1] += " No item of this book has this verdict."
        lines.append("")
    return "\n".join(lines)


def _row(e, said: dict | None = None) -> list[str]:
    """One ledger row (a block of the column's width): the item, its verdict and proof; the claim,
    the printed and derived forms, the reason and the remark.

    ``said`` maps each remark already printed to the item that printed it (filled in here): a remark
    shared by several items is printed at the first, and the others link to it."""
    constant = f" with $c = {_latex_of(e['constant'])}$" if e["constant"] not in (None, "1") else ""
    lines = [f"::::{{container}} ppps-ledger-row {verdict_class(e['verdict'])}", f"({ledger_label(e['id'])})=",
             f"**{e['location']}** {_badge(e['verdict'])}{constant}{_input_badge(e)} · {_link(e)}", "",
             f"{_escape_markdown(readable(e['summary']))}.", ""]
    if e["printed"]:
        lines += ["Printed:", ""] + _display(e["printed"], "")
    if e["derived"]:
        lines += ["Derived:", ""] + _display(e["derived"], "")
    lines += [f"*Why:* {_escape_markdown(readable(_reason(e)))}", ""]
    if e["remark"] and readable(_reason(e)).rstrip(".") != readable(e["remark"]).strip().rstrip("."):
        said = {} if said is None else said
        kind = "Slip" if e["verdict"] == "holds with a remark" else "Remark"
        first = said.setdefault(e["remark"], e)
        text = (_escape_markdown(readable(e["remark"])) if first is e
                else f"the same as for {{ref}}`{first['location']} <{ledger_label(first['id'])}>` above.")
        lines += [f"*{kind}:* {text}", ""]
    return lines + ["::::", ""]


def ledger_markdown(entries: list[dict]) -> str:
    """The verification chapter, as MyST markdown."""
    lines = [
        "(verification)=",
        "# Verification ledger",
        "",
        "Every equation, figure and claim of the paper {cite}`chablat2018selfmotion`, with the verdict of the",
        "chapter that checks it, the reason in one line and a link to the section holding the proof. This page",
        "is generated at build time from the records the chapters write; nothing in it is typed by hand. The",
        "{doc}`key-results` page gives the same findings one line each.",
        "",
        _counts_sentence(entries),
        "",
        "(verification-vocabulary)=",
        "## What the verdicts mean",
        "",
        verdict_definitions_markdown(entries),
    ]
    said: dict = {}
    for kind, title in (("equation", "Equations"), ("figure", "Figures"), ("claim", "Claims made in the text")):
        lines += [f"## {title}", ""]
        for e in (x for x in entries if x["kind"] == kind):
            lines += _row(e, said)
    lines += ["(verification-out-of-scope)=", "## Not judged: statements about other work", "",
              f"The paper also makes {len(OUT_OF_SCOPE)} statements that this ledger does not judge, each for the "
              "reason given; with them, every claim of the paper is listed on this page.", ""]
    lines += _out_of_scope_lines()
    return "\n".join(lines)


def _cites(keys) -> str:
    """A parenthetical citation of bibliography keys (empty for none)."""
    return f" {{cite:p}}`{','.join(keys)}`" if keys else ""


def _out_of_scope_lines() -> list[str]:
    return [f"- **{o.location}**: {_escape_markdown(o.claim)}{_cites(o.cites)}. *Not judged:* "
            f"{_escape_markdown(o.reason)}." for o in OUT_OF_SCOPE] + [""]


#: The groups of the key-results page, in order: title, the verdicts it holds, and what it says.
#: The items that restate an input (role "input") are in none of them: they have their own group, last.
KEY_GROUPS = (
    ("What holds exactly", ("exact",), "The study derives these and they agree with the paper as printed."),
    ("What holds up to normalisation", ("up to normalisation",),
     "The same equations as printed, multiplied by the constant $c$ given (printed $= c \\times$ derived)."),
    ("Figures redrawn from the computation", ("regenerated",),
     "The paper's source holds no image for these figures; each is drawn from the computation and judged "
     "against its caption."),
    ("Errata and remarks", ("holds with a remark",),
     "The content holds; the paper's text, notation or caption has a slip. Each line states the slip; the ledger "
     "row says why the content holds."),
    ("Where the paper differs", ("differs",), "The computation contradicts the paper."),
    ("Not reproduced", ("not reproduced", "not computed within the budget", NOT_CHECKED),
     "These checks could not be carried out (or not within the CPU budget of an exact step)."),
)


def _key_line(e) -> str:
    constant = f" ($c = {_latex_of(e['constant'])}$)" if e["verdict"] == "up to normalisation" and e["constant"] else ""
    what = readable(e["summary"])
    if e["verdict"] in ("holds with a remark", "regenerated") and e.get("remark"):
        what += " — " + ("Slip: " if e["verdict"] == "holds with a remark" else "Remark: ") + slip(e).rstrip(".")
    elif e["verdict"] in ("holds with a remark", "differs", "not reproduced", "regenerated"):
        what += " — " + readable(_reason(e)).rstrip(".")
    return (f"- **{e['location']}**{constant}: {_escape_markdown(what)}. "
            f"{_link(e, 'Proof')} · {_row_link(e, 'ledger row')}")


def key_results_markdown(entries: list[dict], findings: list[dict] | None = None) -> str:
    """The key-results page: every finding in one line, grouped by verdict, with the counts and the scope."""
    counts = _counts(entries)
    inputs = _inputs(entries)
    lines = ["(key-results)=", "# Key results", "",
             f"What the study finds, one line per item of the paper {{cite}}`chablat2018selfmotion`: "
             f"{len(entries) - len(inputs)} results (equations, figures and claims) and {len(inputs)} inputs the "
             "paper restates, each with a link to its proof in the chapters and to "
             "its row in the {doc}`verification` (where the printed and derived forms are shown side by side). "
             "The counts below are of the results; the inputs are listed apart at the end. "
             "This page is generated at build time from the chapters' records.", "",
             "```{list-table}", ":header-rows: 1", ":class: ppps-counts", "", "* - verdict", "  - results"]
    for v, n in counts.items():
        if n or v != NOT_CHECKED:
            lines += [f"* - {_badge(v)}", f"  - {n}"]
    lines += [f"* - all results", f"  - {len(entries) - len(inputs)}",
              f"* - [{INPUT_LABEL}]{{.ppps-badge .ppps-input}}", f"  - {len(inputs)}", "```", ""]
    for title, verdicts, what in KEY_GROUPS:
        mine = [e for e in _results(entries) if e["verdict"] in verdicts]
        if not mine:
            continue
        lines += [f"## {title}", "", what, ""] + [_key_line(e) for e in mine] + [""]
    if inputs:
        lines += ["(key-inputs)=", "## Restated as input", "",
                  "Data and definitions the paper restates rather than derives: the leg origins (the base radius is "
                  "taken from the print), the platform's vertices in its frame, the joints of leg 1 and the placement "
                  "of the platform. The study checks each against its own construction, but they are not results, "
                  "so they are not counted above.", ""]
        lines += [_key_line(e) + f" ({_badge(e['verdict'])})" for e in inputs] + [""]
    lines += findings_markdown(findings or [])
    lines += ["## Out of scope", "",
              "The paper's statements about other work are not judged; each is listed with the reason, so that "
              "together with the items above every claim of the paper is accounted for.", ""]
    lines += _out_of_scope_lines()
    lines += ["The verdicts are defined in the {ref}`verification ledger <verification-vocabulary>` and in the "
              "{ref}`introduction <intro-verdicts>`.", "",
              "## As data", "",
              f"Every verdict of this page, with the parameters of every run, the package versions and the commit, is "
              f'in <a href="{RESULTS_FILE}">{RESULTS_FILE}</a> at the root of this site, which '
              f'<a href="{RESULTS_SCHEMA.name}">{RESULTS_SCHEMA.name}</a> (JSON Schema) describes.', ""]
    return "\n".join(lines)


def _git_commit() -> dict:
    def git(*args):
        try:
            return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            return ""
    commit = git("rev-parse", "HEAD") or "unknown"
    dirty = bool(git("status", "--porcelain", "--untracked-files=no"))
    return {"commit": commit, "dirty": dirty}


def _versions() -> dict:
    out = {}
    for name in KEY_PACKAGES:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = None
    return out


def _run_table(runs, sidecars) -> list[dict]:
    rows = []
    for run in runs:
        sc = sidecars.get(run.output, {})
        rows.append({"run": run.output, "template": str(run.template.relative_to(ROOT)),
                     "role": run.role, "variant": run.variant,
                     "parameters": run.parameters, "seconds": sc.get("seconds"),
                     "not_computed": [{"step": r["step"], "item": r.get("item"), "limit": r["limit"]}
                                      for r in sc.get("records", []) if r.get("verdict") == BUDGET_VERDICT]})
    return rows


def reproducibility_markdown(runs) -> str:
    """The reproducibility appendix, as MyST markdown."""
    sidecars = _load_records(runs)
    git = _git_commit()
    versions = _versions()
    lines = [
        "(reproducibility)=",
        "# Reproducibility",
        "",
        "This appendix is generated at build time. It records what produced the pages of this book.",
        "",
        "## Source and environment",
        "",
        f"- `ppps` version: {__version__}",
        f"- git commit: `{git['commit']}`" + (" (with uncommitted changes)" if git["dirty"] else ""),
        f"- Python: {platform.python_version()} ({platform.python_implementation()}, {platform.system()} {platform.machine()})",
        '- Pinned environment: <a href="environment.txt">environment.txt</a> (every package, transitive ones included).',
        "",
        "```{list-table} Key packages",
        ":header-rows: 1",
        "",
        "* - package",
        "  - version",
    ]
    for k, v in versions.items():
        lines += [f"* - `{k}`", f"  - {v or 'not installed'}"]
    lines += ["```", "", "## Runs", "",
              "Each chapter is a papermill {cite:p}`papermill` template executed with the parameters below; the time is the",
              "execution time of the notebook when it was last executed. The paper's runs give the verdicts",
              "of the ledger; a variant runs the templates for another design; the atlas runs one profile per design",
              "and then the page that compares them.", "",
              "```{list-table} Every run of the build: its page, role and template, its parameters, and how long its "
              "notebook took to execute", ":header-rows: 1", ":widths: 40 48 12", ":class: ppps-runs", "",
              "* - run", "  - parameters", "  - seconds"]
    for row in _run_table(runs, sidecars):
        role = {"paper": "paper", "atlas": "atlas"}.get(row["role"], f"variant {row['variant']}")
        cells = [f"`{k}={json.dumps(v, ensure_ascii=False)}`" for k, v in row["parameters"].items()] or ["defaults"]
        lines += [f"* - {{doc}}`{row['run']}`", "", f"    {role}, template `{row['template']}`",
                  "  - " + " \\\n    ".join(cells)]
        lines += [f"  - {row['seconds'] if row['seconds'] is not None else '—'}"]
    lines += ["```", ""] + _rerunning_lines(runs)
    if (BOOK / "_generated" / "benchmark.md").exists():
        lines += ["## Build times", "", (BOOK / "_generated" / "benchmark.md").read_text(encoding="utf-8"), ""]
    return "\n".join(lines)


def _rerunning_lines(runs) -> list[str]:
    """The appendix's section "Rerunning": the commands that need only the site or the archive."""
    from . import rerun
    from .package import sdist_name, wheel_name
    from .rerun import archive_name
    from .site import repository_url

    first = next((r for r in runs if r.paper), runs[0] if runs else None)
    if first is None:
        return []
    env, argv = rerun.papermill_command(first, rerun.example_change(first))
    variant = rerun.variant_example(first, runs)
    try:
        home = f" The study is developed in its repository, <{repository_url()}>, its development home; nothing here needs it."
    except (OSError, ValueError):
        home = ""
    lines = [f"({rerun.SETUP_LABEL})=", "## Rerunning", "",
             "Each page ends with a box, *Rerun this page*, that gives its commands, its parameters with what each "
             "one means and accepts, and its downloads. They need only what this site serves, or only the archive "
             f"of the book (`{archive_name()}.zip`, made by `make dist`): the pinned environment "
             '<a href="environment.txt">environment.txt</a>, the study\'s package '
             f'<a href="{wheel_name()}">{wheel_name()}</a> (its source distribution: '
             f'<a href="{sdist_name()}">{sdist_name()}</a>), and each page\'s template and parameters file.' + home,
             "", "Set up the folder of the downloads, or the unpacked archive, once: with Python 3.11 (and Debian's "
             "`singular` package, which some computations use), create a virtual environment, install the pinned "
             "packages, then ppps from the wheel. The folder then serves every page:",
             "", "```{code-block} bash", ":class: ppps-rerun-setup", ""] + [rerun.shell(c, width=rerun.COMMAND_WIDTH) for c in rerun.setup_commands()] + ["```", "",
             f"Then, in the folder of the downloads, papermill executes a page's template with its parameters file and, "
             f"here, one parameter changed (the page {{doc}}`{first.output}` with another seed); its verdicts are written "
             f"to `{env[rerun.RECORD_FILE]}`:", "",
             "```bash", rerun.shell(argv, env, rerun.COMMAND_WIDTH), "```", "",
             f"In the unpacked archive, its folder `{rerun.SOURCE}/` holds the study's sources, where the build driver "
             "executes a page again, or a chapter for another design (a variant, listed under *Variants*), or the "
             "whole book:", "",
             "```bash", rerun.shell(["cd", rerun.SOURCE]), rerun.shell(rerun.driver_command(first, runs), width=rerun.COMMAND_WIDTH)]
    if variant:
        lines.append(rerun.shell(variant, width=rerun.COMMAND_WIDTH))
    lines += [rerun.shell([f"../{rerun.VENV}/bin/python", "-m", "ppps.book"]), "```", "",
              "Every run's parameters are checked by `ppps.book.params.validate`; a bad value stops the run with one "
              "line naming the parameter and what it accepts.", ""]
    return lines


def write_pages(runs, outcomes=None) -> list[str]:
    """Write ``book/verification.md``, ``book/key-results.md``, ``book/reproducibility.md`` and the
    verdict vocabulary ``book/_generated/verdicts.md`` (included by the introduction); return the ids
    not checked.  ``runs`` is the whole plan: the ledger, Key results and the findings describe its
    :func:`~ppps.book.plan.book_runs` (the atlas's findings come from its own records), and the
    appendix's table lists every run."""
    entries = collect(book_runs(runs))
    (BOOK / "verification.md").write_text(ledger_markdown(entries), encoding="utf-8")
    (BOOK / "key-results.md").write_text(key_results_markdown(entries, collect_findings(book_runs(runs))),
                                         encoding="utf-8")
    (BOOK / "_generated").mkdir(exist_ok=True)
    (BOOK / "_generated" / "verdicts.md").write_text(verdict_definitions_markdown(), encoding="utf-8")
    (BOOK / "reproducibility.md").write_text(reproducibility_markdown(runs), encoding="utf-8")
    missing = [e["id"] for e in entries if e["verdict"] == NOT_CHECKED]
    if missing:
        print(f"error: no chapter checked {', '.join(missing)}: the ledger marks them 'not checked' "
              "and the strict build fails on them", file=sys.stderr)
    return missing


def page_url(run: str | None, anchor: str | None) -> str | None:
    """Where a result is shown, relative to the site's root: ``page.html#id``.

    ``anchor`` is a Sphinx label; the HTML id is the label as docutils writes ids (a label that
    starts with digits loses them: ``03-parallel-singularities-aspects`` is the id
    ``parallel-singularities-aspects``).

    Examples
    --------
    >>> page_url("03-parallel-singularities", "03-parallel-singularities-aspects")
    '03-parallel-singularities.html#parallel-singularities-aspects'
    >>> page_url("atlas", None), page_url(None, None)
    ('atlas.html', None)
    """
    from docutils.nodes import make_id
    if not run:
        return None
    return f"{run}.html" + (f"#{make_id(anchor)}" if anchor else "")


def results(runs) -> dict:
    """The content of ``results.json`` (see ``ppps/book/results.schema.json``)."""
    sidecars = _load_records(runs)
    return {
        "schema_version": 1,
        "study": "Self-motion of the 3-PPPS robot: a reproducible study",
        "paper": {"title": "Self-Motion of the 3-PPPS Parallel Robot with Delta-Shaped Base",
                  "authors": ["Damien Chablat", "Erika Ottaviano", "Swaminath Venkateswaran"],
                  "arxiv": "1806.03951"},
        "ppps_version": __version__,
        "git": _git_commit(),
        "python": platform.python_version(),
        "packages": _versions(),
        "runs": _run_table(runs, sidecars),
        "items": [dict(it, url=page_url(it["run"], it["anchor"])) for it in collect(book_runs(runs))],
        "findings": [dict({k: f[k] for k in ("id", "statement", "scope", "standing", "method", "function", "checks",
                                             "anchor", "run")}, url=page_url(f["run"], f["anchor"]))
                     for f in collect_findings(book_runs(runs))],
        "atlas": importlib.import_module(".atlas_records", __package__).atlas_entries(book_runs(runs)),
    }


def write_results(html_dir: Path, runs) -> Path:
    """Write ``results.json`` (for the given runs) into the built HTML folder."""
    path = Path(html_dir) / RESULTS_FILE
    path.write_text(json.dumps(results(runs), indent=1, sort_keys=True, default=str) + "\n", encoding="utf-8")
    return path
