"""The build driver: run the notebooks with papermill, then build the book strictly.

Usage::

    python -m ppps.book                 # run what changed, build _build/html
    python -m ppps.book --force         # re-execute every notebook
    python -m ppps.book --only 01-geometry   # execute one run (if it changed), build the book
    python -m ppps.book --variant u-shaped --set 'leg_angles_deg=[0, 90, -90]'   # the chapters for another design
    python -m ppps.book --variant edge15 --only 01-geometry --set edge=1.5  # one chapter for another design
    python -m ppps.book --remove-variant u-shaped
    python -m ppps.book --no-html       # execute notebooks only

The run plan (:mod:`ppps.book.plan`) is ``book/runs.yml``, the paper's runs,
and ``book/variants.yml``, the variants: each run is a template notebook, an
output name and papermill parameters.  Each run is executed from ``book/``
with the repository on ``PYTHONPATH``; its executed notebook lands at
``book/<output>.ipynb`` and its verdicts at ``book/<output>.records.json``.
A run whose cache key (template, parameters, ``ppps`` sources, environment)
is unchanged is not executed again.  ``--variant`` executes only the
variant's runs: the paper's chapters and the ledger are left as they are.

The HTML is built in a staging folder and replaces ``_build/html`` only when
every notebook ran and the strict build (``-W -n --keep-going``) passed; on
any failure ``_build/html`` is left exactly as the last good build (and a
variant that failed is not added to the plan).
"""
from __future__ import annotations

import argparse
import base64
import concurrent.futures as cf
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

from ..memo import SHARED_RESULTS_VARIABLE
from . import package
from . import plan as _plan
from .plan import BOOK, ROOT, PlanError, Run, load_plan
from .kernel import execution_options
from ..numberfield import STEP_SECONDS_VARIABLE

BUILD = ROOT / "_build"
HTML = BUILD / "html"
STAGING = BUILD / ".staging"
FAILED = BUILD / "failed"
CACHE = BUILD / ".cache"
RUN_TOKEN = "@run@"
DESIGN_TOKEN = "@design_name@"
#: the variable naming the file an atlas profile run writes its profile to (see ppps.book.atlas_records)
PROFILE_FILE_VARIABLE = "PPPS_PROFILE_FILE"
EXECUTION_TIMEOUT = 900

__all__ = ["Run", "PlanError", "load_plan", "cache_key", "execute_run", "build", "add_variant",
           "remove_variant", "main"]


def check_parameter_names(run: Run) -> None:
    """Reject parameters that the template's ``parameters`` cell does not declare."""
    import papermill

    declared = papermill.inspect_notebook(str(run.template))
    unknown = sorted(set(run.parameters) - set(declared))
    if unknown:
        raise PlanError(
            f"{run.output}: unknown parameter(s) {', '.join(map(repr, unknown))}; "
            f"{run.template.name} accepts: {', '.join(sorted(declared))}")


def _environment_digest() -> str:
    h = hashlib.sha256()
    h.update(sys.version.encode())
    env = ROOT / "environment.txt"
    if env.exists():
        h.update(env.read_bytes())
    return h.hexdigest()


#: the modules of this subpackage that the chapters import (the rest is build tooling)
NOTEBOOK_MODULES = ("params.py", "record.py", "atlas_records.py")


def notebook_sources() -> list[Path]:
    """The ``ppps`` sources a chapter can depend on: the mathematics, parameter checks, records, and the
    chapters' wording (:mod:`ppps.book.chapters`)."""
    pkg = ROOT / "ppps"
    return (sorted(pkg.glob("*.py")) + [pkg / "book" / name for name in NOTEBOOK_MODULES]
            + sorted((pkg / "book" / "chapters").glob("*.py")))


def cache_key(run: Run) -> str:
    """Hash of everything a run's result depends on: template, parameters, ppps sources, environment."""
    h = hashlib.sha256()
    h.update(run.template.read_bytes())
    h.update(json.dumps(run.parameters, sort_keys=True, default=str).encode())
    h.update(run.output.encode())
    for src in notebook_sources():
        h.update(str(src.relative_to(ROOT / "ppps")).encode())
        h.update(src.read_bytes())
    h.update(_environment_digest().encode())
    h.update(os.environ.get(STEP_SECONDS_VARIABLE, "").encode())  # a budget set for the process changes results
    h.update(_finishing_code())
    for f in run.inputs:  # files the run reads (the atlas's summary: the profiles' records)
        h.update(_plan._relative(f).encode())
        h.update(f.read_bytes() if f.exists() else b"(missing)")
    return h.hexdigest()


def _finishing_code() -> bytes:
    """The driver code that shapes an executed notebook: a change to it re-executes the runs."""
    import inspect

    return "".join(inspect.getsource(f) for f in (_prepared_template, _finish_notebook, _clean_animations, _retitle, _variant_labels)).encode()


def _is_fresh(run: Run) -> bool:
    key_file = CACHE / f"{run.output}.key"
    return run.executed.exists() and key_file.exists() and key_file.read_text() == cache_key(run)


#: a label defined in a template: a MyST target ``(label)=`` or a directive's ``:name: label``
_LABEL_DEFINITION = re.compile(r"^\(([^)\s]+)\)=|^:name:\s*(\S+)", re.M)


def _variant_labels(cells: list, variant: str) -> None:
    """Give a variant's page its own labels: ``label`` becomes ``label--<variant>``.

    The labels a template defines without ``@run@`` would otherwise be defined twice in the book
    (once by the paper's page); they are renamed where they are defined and where they are referred
    to (``(label)=``, ``:name: label``, ``{ref}`label```, ``{ref}`text <label>```).
    """
    labels = set()
    for cell in cells:
        if cell.get("cell_type") == "markdown":
            labels |= {a or b for a, b in _LABEL_DEFINITION.findall(cell["source"])}
    labels = sorted((lab for lab in labels if run_token_free(lab)), key=len, reverse=True)
    if not labels:
        return
    names = "|".join(map(re.escape, labels))
    target = re.compile(rf"(?<=[(`<])({names})(?=[)`>])")
    named = re.compile(rf"^(:name:\s*)({names})\s*$", re.M)
    for cell in cells:
        src = target.sub(lambda m: f"{m.group(1)}--{variant}", cell["source"])
        cell["source"] = named.sub(lambda m: f"{m.group(1)}{m.group(2)}--{variant}", src)


def run_token_free(label: str) -> bool:
    """Whether a template label lacks ``@run@`` (so it is the same on every page of that template)."""
    return RUN_TOKEN not in label


def _prepared_template(run: Run, workdir: Path) -> Path:
    """The template with ``@run@`` replaced by the output name (labels stay unique per page) and
    ``@design_name@`` by the run's design name (the atlas's pages are titled by their design).

    A variant's page also gets its own copy of the template's other labels (:func:`_variant_labels`).
    """
    nb = json.loads(run.template.read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        src = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        cell["source"] = src
    if run.variant:
        _variant_labels(nb["cells"], run.variant)
    name = str(run.parameters.get("design_name", ""))
    for cell in nb["cells"]:
        cell["source"] = cell["source"].replace(RUN_TOKEN, run.output).replace(DESIGN_TOKEN, name)
    out = workdir / f"{run.output}.template.ipynb"
    out.write_text(json.dumps(nb), encoding="utf-8")
    return out


#: matplotlib's ``to_jshtml`` names each animation's elements by a random ``uuid4().hex``
_ANIMATION_ID = re.compile(r"_anim_img([0-9a-f]{32})")
#: ... and loads Font Awesome 4 from a CDN for its buttons' icons.
_ANIMATION_CDN_LINK = re.compile(r'<link rel="stylesheet"\s+href="https?://[^"]*font-awesome[^"]*">\s*')


def _clean_animations(cells: list) -> None:
    """Make ``to_jshtml`` animations reproducible and offline.

    Their random ids are replaced by their order in the notebook (otherwise two executions of
    one notebook differ), and the CDN stylesheet link is dropped: the book theme ships Font
    Awesome itself, which draws the buttons' ``fa`` icons.
    """
    ids: dict = {}
    for cell in cells:
        for out in cell.get("outputs", []):
            html = out.get("data", {}).get("text/html")
            if html is None:
                continue
            text = "".join(html) if isinstance(html, list) else html
            if "_anim_img" in text:
                text = _ANIMATION_CDN_LINK.sub("", text)
            for found in _ANIMATION_ID.findall(text):
                ids.setdefault(found, f"{len(ids) + 1:032x}")
            for old, new in ids.items():
                text = text.replace(old, new)
            out["data"]["text/html"] = text.splitlines(keepends=True) if isinstance(html, list) else text


def _retitle(cells: list, variant: str, output: str = "", parameters: dict | None = None) -> None:
    """Name the variant in the page title (the first level-1 heading) and introduce the page under it
    as its chapter executed for the variant's design (not the paper's: no verdicts, not its figures)."""
    from .params import RunParameters

    shown = [f"{k.replace('_deg', '').replace('_', ' ')} {RunParameters.shown_value(k, v)}"
             for k, v in (parameters or {}).items() if k in ("leg_angles_deg", "edge", "base_radius")]
    for cell in cells:
        if cell.get("cell_type") != "markdown":
            continue
        src = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        lines = src.split("\n")
        for i, line in enumerate(lines):
            if line.startswith("# "):
                chapter = line[2:].strip()
                lines[i] = f"{line.rstrip()} (variant {variant})"
                lines[i + 1:i + 1] = [
                    "", f":::{{admonition}} A variant of the chapter {chapter}", ":class: ppps-variant", "",
                    f"This page is the chapter {{doc}}`{chapter} <{output.split('--')[0]}>` executed for the design "
                    f"*{variant}*" + (f" ({'; '.join(shown)})" if shown else "") + " instead of the paper's. "
                    "Everything on it is computed for that design: its figures are drawn for it and are not the "
                    "paper's figures, and the {doc}`verification` takes no verdict from it. "
                    f"{{ref}}`variant-{variant}` lists what the design changes.", ":::", ""]
                cell["source"] = "\n".join(lines)
                return


def _finish_notebook(path: Path, variant: str | None = None, parameters: dict | None = None) -> None:
    """Hide the parameter cells from readers; drop volatile metadata (timings), random ids, CDN links.

    A variant's page gets the variant's name in its title and an introduction (:func:`_retitle`).
    """
    nb = json.loads(path.read_text(encoding="utf-8"))
    if variant:
        _retitle(nb["cells"], variant, path.stem, parameters)
    for n, cell in enumerate(nb["cells"]):
        if "id" in cell:  # nbformat gives cells of an id-less template random ids
            cell["id"] = f"cell-{n}"
        meta = cell.setdefault("metadata", {})
        tags = meta.setdefault("tags", [])
        if ("parameters" in tags or "injected-parameters" in tags) and "remove-cell" not in tags:
            tags.append("remove-cell")
        meta.pop("papermill", None)
        meta.pop("execution", None)
    _clean_animations(nb["cells"])
    nb.get("metadata", {}).pop("papermill", None)
    path.write_text(json.dumps(nb, indent=1, sort_keys=True, ensure_ascii=False) + "\n", encoding="utf-8")


def _keep_failed_notebook(executed: Path, kept: Path, message: str) -> None:
    """Copy a failed run's notebook to ``kept`` with the one-line error as its first cell."""
    nb = json.loads(executed.read_text(encoding="utf-8"))
    nb["cells"].insert(0, {"cell_type": "markdown", "id": "ppps-run-failed",
                           "metadata": {"tags": ["ppps-run-failed"]},
                           "source": f"**This run failed and is not part of the book.** {message}"})
    kept.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


@dataclass
class Outcome:
    run: Run
    ok: bool
    seconds: float
    message: str = ""
    skipped: bool = False


def execute_run(run: Run) -> Outcome:
    """Execute one run with papermill (in this process); keep a failed notebook in ``_build/failed``."""
    import papermill

    start = time.perf_counter()
    key = cache_key(run)  # of the inputs as executed: an edit during the run re-executes it next time
    with tempfile.TemporaryDirectory(prefix="ppps-run-") as tmp:
        tmp = Path(tmp)
        template = _prepared_template(run, tmp)
        out_nb = tmp / f"{run.output}.ipynb"
        records = tmp / f"{run.output}.records.json"
        os.environ["PPPS_RECORD_FILE"] = str(records)
        profile = tmp / f"{run.output}.profile.json"
        os.environ[PROFILE_FILE_VARIABLE] = str(profile)
        # results for a general layout, computed once per build and read by the other kernels (ppps.memo)
        os.environ[SHARED_RESULTS_VARIABLE] = str(CACHE / "shared-results")
        os.environ["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
        os.environ.setdefault("PYTHONHASHSEED", "0")
        os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
        try:
            papermill.execute_notebook(
                str(template), str(out_nb), parameters=run.parameters, kernel_name="python3",
                cwd=str(BOOK), execution_timeout=EXECUTION_TIMEOUT, progress_bar=False,
                log_output=False, report_mode=False, **execution_options())
        except papermill.PapermillExecutionError as exc:
            FAILED.mkdir(parents=True, exist_ok=True)
            kept = FAILED / f"{run.output}.ipynb"
            evalue = str(exc.evalue).strip().splitlines()
            first = evalue[0] if evalue else ""
            where = f"cell {exc.exec_count if exc.exec_count is not None else exc.cell_index}"
            _keep_failed_notebook(out_nb, kept, f"{where}: {exc.ename}: {first}")
            return Outcome(run, False, time.perf_counter() - start,
                           f"{where}: {exc.ename}: {first} (failed notebook kept at {kept.relative_to(ROOT)})")
        except Exception as exc:  # kernel death, timeout, bad notebook
            return Outcome(run, False, time.perf_counter() - start, f"{type(exc).__name__}: {exc}")
        _finish_notebook(out_nb, run.variant, run.parameters)
        seconds = time.perf_counter() - start
        if run.atlas == "profile":
            if not profile.exists():
                return Outcome(run, False, seconds, f"the notebook wrote no profile record ({PROFILE_FILE_VARIABLE})")
            shutil.copyfile(profile, run.profile)
        shutil.copyfile(out_nb, run.executed)
        rec = json.loads(records.read_text()) if records.exists() else []
        run.records.write_text(json.dumps({
            "run": run.output, "template": str(run.template.relative_to(ROOT)),
            "role": run.role, "variant": run.variant,
            "parameters": run.parameters, "seconds": round(seconds, 2), "records": rec,
        }, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        CACHE.mkdir(parents=True, exist_ok=True)
        (CACHE / f"{run.output}.key").write_text(key)
    return Outcome(run, True, seconds)


def _last_seconds(run: Run) -> float:
    try:
        return float(json.loads(run.records.read_text()).get("seconds") or 0.0)
    except (OSError, ValueError):
        return 0.0


def _execute_in_worker(run: Run) -> Outcome:
    return execute_run(run)


def execute_all(runs: list[Run], force: bool = False, jobs: int = 2) -> list[Outcome]:
    """Execute the runs whose cache key changed, ``jobs`` at a time; print one line per notebook.

    Runs go by stage (:attr:`Run.stage`): a stage's cache keys are read after the stages before it
    ran (the atlas's summary depends on the profiles' records); a failure stops later stages.
    """
    outcomes = []
    for stage in sorted({r.stage for r in runs}):
        outcomes += _execute_stage([r for r in runs if r.stage == stage], force, jobs)
        if any(not o.ok for o in outcomes):
            break
    order = {r.output: i for i, r in enumerate(runs)}
    return sorted(outcomes, key=lambda o: order[o.run.output])


def _execute_stage(runs: list[Run], force: bool, jobs: int) -> list[Outcome]:
    outcomes, todo = [], []
    for run in runs:
        if not force and _is_fresh(run):
            outcomes.append(Outcome(run, True, 0.0, "unchanged, not re-executed", skipped=True))
            print(f"  {run.output:<40} {'cached':>8}  ok (unchanged)", flush=True)
        else:
            todo.append(run)
    if todo:
        # longest first (by the last recorded execution time), so that two workers finish together
        todo.sort(key=lambda r: -_last_seconds(r))
        with cf.ProcessPoolExecutor(max_workers=max(1, min(jobs, len(todo)))) as pool:
            futures = {pool.submit(_execute_in_worker, r): r for r in todo}
            for fut in cf.as_completed(futures):
                o = fut.result()
                outcomes.append(o)
                status = "ok" if o.ok else f"FAILED — {o.message}"
                print(f"  {o.run.output:<40} {o.seconds:7.1f}s  {status}", flush=True)
    return outcomes


def _generate_pages(runs: list[Run]) -> None:
    """Write the generated sources: the table of contents, the variants' opening pages, the ledger,
    the reproducibility appendix and every run's parameters file (a download of its rerun box)."""
    from . import citation, ledger, rerun

    _plan.write_structure(runs)
    rerun.write_parameter_files(runs)
    rerun.write_examples(runs)
    ledger.write_pages(runs)
    citation.write_bibtex()  # the how-to-cite page includes the BibTeX derived from CITATION.cff


def _source_date_epoch() -> str:
    """The time of the checked-out commit, for the dates Sphinx prints (footer, copyright year).

    Two builds of one commit then print the same dates, and the dates are true.  Outside a git
    checkout the paper's date (2018-06-12) is used.
    """
    try:
        proc = subprocess.run(["git", "log", "-1", "--format=%ct"], cwd=ROOT, capture_output=True, text=True,
                              timeout=30)
        if proc.returncode == 0 and proc.stdout.strip().isdigit():
            return proc.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    return "1528761600"


def html_key() -> str:
    """Hash of every input of the HTML build: book sources, executed notebooks, configuration, ppps sources."""
    h = hashlib.sha256()
    # book/figures/ is left out: each SVG there is named by the digest of its content, and the executed
    # notebook that links it is an input; files of other runs (e.g. the tests' designs) change nothing
    files = [ROOT / "_config.yml", ROOT / "CITATION.cff"] + sorted((ROOT / "ppps").rglob("*.py")) + sorted(
        p for p in BOOK.rglob("*") if p.is_file() and ".ipynb_checkpoints" not in p.parts
        and p.relative_to(BOOK).parts[0] != "figures")
    for f in files:
        h.update(str(f.relative_to(ROOT)).encode())
        h.update(f.read_bytes())
    h.update(_environment_digest().encode())
    h.update(package.source_key(ROOT).encode())  # the wheel and the source distribution the site serves
    return h.hexdigest()


def build_html(runs: list[Run], force: bool = False) -> tuple[bool, str]:
    """Strict Sphinx build into the staging folder; on success replace ``_build/html``.

    Skipped when the HTML of the same inputs (see :func:`html_key`) is already in ``_build/html``.
    """
    key = html_key()
    if not force and _html_key_of(HTML) == key:
        return True, "unchanged"
    if not force and _html_key_of(PREVIOUS_HTML) == key:  # e.g. a variant added, then removed again
        _swap_in(PREVIOUS_HTML)
        return True, "restored"
    STAGING.mkdir(parents=True, exist_ok=True)
    staged = STAGING / "_build" / "html"
    if staged.exists():  # pages of runs no longer in the plan must not linger
        shutil.rmtree(staged)
    cmd = [str(Path(sys.executable).parent / "jupyter-book"), "build", str(BOOK), "--path-output", str(STAGING),
           "-W", "-n", "--keep-going", "--all"]
    env = dict(os.environ, PYTHONPATH=str(ROOT), SOURCE_DATE_EPOCH=_source_date_epoch())
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    log = proc.stdout + proc.stderr
    (BUILD / "sphinx.log").write_text(log, encoding="utf-8")
    if proc.returncode != 0 or not (staged / "index.html").exists():
        problems = [ln for ln in log.splitlines() if "WARNING" in ln or "ERROR" in ln or "Error" in ln]
        return False, "\n".join(problems[:40]) or log[-3000:]
    tmp = BUILD / ".html-new"
    if tmp.exists():
        shutil.rmtree(tmp)
    shutil.copytree(staged, tmp)
    try:
        _after_html(tmp, runs)
    except RuntimeError as exc:  # the package could not be built
        return False, str(exc)
    (tmp / ".ppps-html-key").write_text(key)
    _swap_in(tmp)
    return True, ""


#: the build that the last one replaced, kept whole: a build whose inputs are that one's again (a
#: variant removed after it was added) takes it back instead of running Sphinx
PREVIOUS_HTML = BUILD / ".html-previous"


def _html_key_of(folder: Path) -> str | None:
    """The :func:`html_key` a finished build in ``folder`` was made from (None: no finished build)."""
    key_file = folder / ".ppps-html-key"
    return key_file.read_text() if key_file.exists() and (folder / "index.html").exists() else None


def _swap_in(folder: Path) -> None:
    """Make the finished build ``folder`` the site; the site it replaces becomes :data:`PREVIOUS_HTML`."""
    old = BUILD / ".html-old"
    if old.exists():
        shutil.rmtree(old)
    if HTML.exists():
        HTML.rename(old)
    folder.rename(HTML)
    if PREVIOUS_HTML.exists():
        shutil.rmtree(PREVIOUS_HTML)
    if old.exists():
        old.rename(PREVIOUS_HTML)


#: files of the repository the site serves at its root, for rerunning a page from the site alone
SITE_FILES = ("environment.txt",)


def _prune_caches() -> None:
    """Remove the kept products no build has used for :data:`ppps.book.sphinx_cache.UNUSED_DAYS` days: the
    highlighted blocks, autodoc's text and the shared general results (each is read or made again on demand)."""
    from .sphinx_cache import AUTODOC_FOLDER, HIGHLIGHT_FOLDER, prune_unused

    for folder in (ROOT / HIGHLIGHT_FOLDER, ROOT / AUTODOC_FOLDER, CACHE / "shared-results"):
        prune_unused(folder)


def _after_html(html: Path, runs: list[Run]) -> None:
    """Files written next to the HTML after a good build: ``results.json`` and its JSON Schema,
    ``atlas.csv``, ``environment.txt``, the wheel and the source distribution of ``ppps``."""
    from . import atlas_records, ledger

    ledger.write_results(html, runs)
    _prune_caches()
    shutil.copyfile(ledger.RESULTS_SCHEMA, html / ledger.RESULTS_SCHEMA.name)
    atlas_records.write_csv(html, runs)
    for name in SITE_FILES:
        shutil.copyfile(ROOT / name, html / name)
    for built in package.build(ROOT):  # cached: built again only when the package's sources changed
        shutil.copyfile(built, html / built.name)
    _give_the_redirect_an_icon(html / "index.html")


def _give_the_redirect_an_icon(index: Path) -> None:
    """Jupyter Book's ``index.html`` only sends the browser on to the root page; without an icon of its own
    the browser asks the server for ``/favicon.ico``, which the site does not have (a 404 in the
    server's log and the browser's console).  The page gets the site's icon (``_static/favicon.png``,
    ``html_favicon`` of ``_config.yml``) inline, as a ``data:`` address: a linked icon would be a request
    that the refresh cuts off half-way (``net::ERR_ABORTED``) whenever the next page starts first."""
    text = index.read_text(encoding="utf-8") if index.exists() else ""
    icon = index.parent / "_static" / "favicon.png"
    if 'http-equiv="Refresh"' in text and "rel=\"icon\"" not in text and icon.exists():
        data = base64.b64encode(icon.read_bytes()).decode("ascii")
        index.write_text(f'<link rel="icon" type="image/png" href="data:image/png;base64,{data}" />\n' + text,
                         encoding="utf-8")


def _no_html_state() -> str:
    return ("_build/html is left exactly as the last good build" if (HTML / "index.html").exists()
            else "there is no _build/html")


def _report_failures(failed: list[Outcome]) -> None:
    for o in failed:
        print(f"error: notebook {o.run.output} failed: {o.message}", file=sys.stderr)
    print(f"error: the book was NOT rebuilt ({len(failed)} notebook(s) failed); {_no_html_state()}.",
          file=sys.stderr)


def _publish(runs: list[Run], force: bool, t0: float) -> int:
    """Generate the pages of the plan ``runs`` and build the HTML strictly; return the exit code."""
    missing = [r.output for r in runs if not r.executed.exists()]
    if missing:
        print(f"error: executed notebooks missing for {', '.join(missing)}: run `python -m ppps.book` (without --only or --variant) first",
              file=sys.stderr)
        return 1
    _generate_pages(runs)
    t1 = time.perf_counter()
    ok, problems = build_html(runs, force=force)
    if ok and problems in ("unchanged", "restored"):
        said = ("unchanged (same inputs as the last build)" if problems == "unchanged"
                else "restored from the build before the last one (the same inputs)")
        print(f"HTML {said}; total {time.perf_counter() - t0:.1f}s: {HTML.relative_to(ROOT)}/index.html", flush=True)
        return 0
    if not ok:
        print("error: the strict book build failed (warnings are errors):", file=sys.stderr)
        print(problems, file=sys.stderr)
        print(f"error: {_no_html_state()}; full log in _build/sphinx.log", file=sys.stderr)
        return 1
    print(f"HTML built in {time.perf_counter() - t1:.1f}s; total {time.perf_counter() - t0:.1f}s: "
          f"{HTML.relative_to(ROOT)}/index.html", flush=True)
    return 0


def build(force: bool = False, html: bool = True, only: list[str] | None = None, jobs: int = 2) -> int:
    """Run the plan (or the runs named by ``only``) and build the book; return the process exit code."""
    t0 = time.perf_counter()
    try:
        runs = load_plan()
        for r in runs:
            check_parameter_names(r)
    except PlanError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    selected = [r for r in runs if not only or r.output in only]
    if only and len(selected) != len(set(only)):
        known = ", ".join(r.output for r in runs)
        print(f"error: unknown run name in --only; known runs: {known}", file=sys.stderr)
        return 2
    print(f"Executing {len(selected)} notebook(s):", flush=True)
    outcomes = execute_all(selected, force=force, jobs=jobs)
    failed = [o for o in outcomes if not o.ok]
    if failed:
        _report_failures(failed)
        return 1
    return _publish(runs, force, t0) if html else 0


class _Snapshot:
    """The files a variant command may change, saved so that a failure puts them back.

    Holds the variants file, the executed notebook, records and cache key of each named output.
    """

    def __init__(self, outputs):
        self._dir = Path(tempfile.mkdtemp(prefix="ppps-variant-"))
        self._files = [_plan.VARIANTS]
        for out in sorted(set(outputs)):
            self._files += [BOOK / f"{out}.ipynb", BOOK / f"{out}.records.json", CACHE / f"{out}.key"]
        self._saved = {}
        for n, f in enumerate(self._files):
            if f.exists():
                self._saved[f] = self._dir / str(n)
                shutil.copy2(f, self._saved[f])

    def restore(self, runs: list[Run]) -> None:
        """Put every saved file back, delete the ones that did not exist, regenerate the book's sources."""
        for f in self._files:
            if f in self._saved:
                shutil.copy2(self._saved[f], f)
            elif f.exists():
                f.unlink()
        _generate_pages(runs)
        self.discard()

    def discard(self) -> None:
        shutil.rmtree(self._dir, ignore_errors=True)


def _delete_outputs(runs: list[Run]) -> None:
    for r in runs:
        for f in (r.executed, r.records, CACHE / f"{r.output}.key"):
            if f.exists():
                f.unlink()


def add_variant(name: str, overrides: dict, only: list[str] | None = None, force: bool = False,
                html: bool = True, jobs: int = 2) -> int:
    """Execute the chapters for variant ``name`` and add it to the plan and the book.

    The variant's runs are the chapter templates (or those named by ``only``, template stems) with
    their paper run's parameters, ``overrides`` and ``design_name: name``; they replace any earlier
    runs of that variant.  Only these runs are executed.  The variant is registered in
    ``book/variants.yml`` only when they all ran and (with ``html``) the book built; otherwise every
    file is put back as it was and ``_build/html`` is the last good build.
    """
    t0 = time.perf_counter()
    try:
        runs = load_plan()
        new = _plan.variant_runs(name, overrides, only, runs)
        for r in new:
            check_parameter_names(r)
        clash = [r.output for r in runs if r.variant != name and r.output in {n.output for n in new}]
        if clash:
            raise PlanError(f"output name {clash[0]!r} is already used by another run of the plan")
    except PlanError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    old = [r for r in runs if r.variant == name]
    position = next((i for i, r in enumerate(runs) if r.variant == name), len(runs))
    others = [r for r in runs if r.variant != name]
    updated = others[:position] + new + others[position:]
    snapshot = _Snapshot([r.output for r in old + new])
    print(f"Executing {len(new)} notebook(s) of variant {name}:", flush=True)
    failed = [o for o in execute_all(new, force=force, jobs=jobs) if not o.ok]
    if failed:
        snapshot.restore(runs)
        _report_failures(failed)
        print(f"error: variant {name} was not {'changed' if old else 'added'}: the run plan is as before.",
              file=sys.stderr)
        return 1
    _delete_outputs([r for r in old if r.output not in {n.output for n in new}])
    _plan.write_variants(updated)
    code = _publish(updated, force, t0) if html else 0
    if code:
        snapshot.restore(runs)
        print(f"error: variant {name} was not {'changed' if old else 'added'}: the run plan is as before.",
              file=sys.stderr)
        return code
    snapshot.discard()
    print(f"Variant {name}: {', '.join(r.output for r in new)} (in {_plan.VARIANTS.relative_to(ROOT)})", flush=True)
    return 0


def remove_variant(name: str, html: bool = True) -> int:
    """Remove variant ``name``: its runs from the plan, its executed notebooks and its pages."""
    t0 = time.perf_counter()
    try:
        runs = load_plan()
        _plan.check_variant_name(name)
    except PlanError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    mine = [r for r in runs if r.variant == name]
    if not mine:
        known = ", ".join(_plan.variants_of(runs)) or "none"
        print(f"error: the plan has no variant {name!r}; variants: {known}", file=sys.stderr)
        return 2
    remaining = [r for r in runs if r.variant != name]
    snapshot = _Snapshot([r.output for r in mine])
    _delete_outputs(mine)
    _plan.write_variants(remaining)
    code = _publish(remaining, False, t0) if html else 0
    if code:
        snapshot.restore(runs)
        print(f"error: variant {name} was not removed: the run plan is as before.", file=sys.stderr)
        return code
    snapshot.discard()
    if not html:
        _plan.write_structure(remaining)
    print(f"Variant {name} removed.", flush=True)
    return 0


def _parse_value(text: str):
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError:
        return text


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m ppps.book", description=__doc__.split("\n\n")[0])
    p.add_argument("--force", action="store_true", help="re-execute every notebook, ignoring the cache")
    p.add_argument("--no-html", action="store_true", help="execute notebooks only")
    p.add_argument("--only", action="append", metavar="NAME",
                   help="execute only this run (repeatable); with --variant, a chapter template's stem")
    p.add_argument("--variant", metavar="NAME",
                   help="execute the chapters for another design, under this name, and add them to the book")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="a parameter of the variant, e.g. --set 'leg_angles_deg=[0, 90, -90]' (needs --variant)")
    p.add_argument("--remove-variant", metavar="NAME", help="remove a variant's runs and pages from the book")
    p.add_argument("--jobs", type=int, default=2, help="notebooks executed at once (default 2)")
    p.add_argument("--cache-key", action="store_true", help="print one digest of every run's cache key and exit")
    a = p.parse_args(argv)
    if a.cache_key:  # a CI cache of executed notebooks keyed on this is valid exactly when no run changed
        print(hashlib.sha256("".join(cache_key(r) for r in load_plan()).encode()).hexdigest())
        return 0
    overrides = {}
    for item in a.set:
        if "=" not in item:
            p.error(f"--set expects NAME=VALUE, got {item!r}")
        k, v = item.split("=", 1)
        overrides[k.strip()] = _parse_value(v)
    if a.remove_variant is not None:
        if a.variant is not None or a.set or a.only:
            print("error: --remove-variant takes no --variant, --set or --only", file=sys.stderr)
            return 2
        return remove_variant(a.remove_variant, html=not a.no_html)
    if a.variant is not None:
        return add_variant(a.variant, overrides, only=a.only, force=a.force, html=not a.no_html, jobs=a.jobs)
    if overrides:
        print("error: --set needs --variant NAME: the paper's chapters keep the paper's parameters; "
              "e.g. --variant my-design --set " + a.set[0], file=sys.stderr)
        return 2
    return build(force=a.force, html=not a.no_html, only=a.only, jobs=a.jobs)
