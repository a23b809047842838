"""The build driver: run the notebooks with papermill, then build the book strictly.

Usage::

    python -m ppps.book                 # run what changed, build _build/html
    python -m ppps.book --force         # re-execute every notebook
    python -m ppps.book --only 01-geometry --set seed=7   # rerun one chapter with other parameters
    python -m ppps.book --no-html       # execute notebooks only

The run plan ``book/runs.yml`` lists runs: a template notebook, an output
name and papermill parameters.  Each run is executed from ``book/`` with the
repository on ``PYTHONPATH``; its executed notebook lands at
``book/<output>.ipynb`` and its verdicts at ``book/<output>.records.json``.
A run whose cache key (template, parameters, ``ppps`` sources, environment)
is unchanged is not executed again.

The HTML is built in a staging folder and replaces ``_build/html`` only when
every notebook ran and the strict build (``-W -n --keep-going``) passed; on
any failure ``_build/html`` is left exactly as the last good build.
"""
from __future__ import annotations

import argparse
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
from dataclasses import dataclass, field
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
BOOK = ROOT / "book"
BUILD = ROOT / "_build"
HTML = BUILD / "html"
STAGING = BUILD / ".staging"
FAILED = BUILD / "failed"
CACHE = BUILD / ".cache"
RUN_TOKEN = "@run@"
EXECUTION_TIMEOUT = 900

__all__ = ["Run", "load_plan", "cache_key", "execute_run", "build", "main"]


class PlanError(ValueError):
    """The run plan is malformed; the message is one line."""


@dataclass
class Run:
    """One execution of a template notebook with papermill parameters."""

    template: Path
    output: str
    parameters: dict = field(default_factory=dict)

    @property
    def executed(self) -> Path:
        return BOOK / f"{self.output}.ipynb"

    @property
    def records(self) -> Path:
        return BOOK / f"{self.output}.records.json"


def load_plan(path: Path | None = None) -> list[Run]:
    """Read and check the run plan (``book/runs.yml``)."""
    path = Path(path or BOOK / "runs.yml")
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    except FileNotFoundError:
        raise PlanError(f"no run plan at {path}") from None
    entries = data.get("runs")
    if not isinstance(entries, list) or not entries:
        raise PlanError(f"{path}: expected a non-empty list under 'runs'")
    runs, seen = [], set()
    for n, entry in enumerate(entries, start=1):
        if not isinstance(entry, dict) or "template" not in entry or "output" not in entry:
            raise PlanError(f"{path}: run {n} needs 'template' and 'output'")
        unknown = set(entry) - {"template", "output", "parameters"}
        if unknown:
            raise PlanError(f"{path}: run {n} has unknown keys {sorted(unknown)}")
        template = (ROOT / entry["template"]).resolve()
        if not template.is_file():
            raise PlanError(f"{path}: run {n}: template {entry['template']} does not exist")
        output = str(entry["output"])
        if output in seen or "/" in output:
            raise PlanError(f"{path}: run {n}: output name {output!r} is repeated or not a plain name")
        seen.add(output)
        params = entry.get("parameters") or {}
        if not isinstance(params, dict):
            raise PlanError(f"{path}: run {n}: 'parameters' must be a mapping")
        runs.append(Run(template, output, params))
    return runs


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
NOTEBOOK_MODULES = ("params.py", "record.py")


def notebook_sources() -> list[Path]:
    """The ``ppps`` sources a chapter can depend on: the mathematics, parameter checks and records."""
    pkg = ROOT / "ppps"
    return sorted(pkg.glob("*.py")) + [pkg / "book" / name for name in NOTEBOOK_MODULES]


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
    h.update(_finishing_code())
    return h.hexdigest()


def _finishing_code() -> bytes:
    """The driver code that shapes an executed notebook: a change to it re-executes the runs."""
    import inspect

    return "".join(inspect.getsource(f) for f in (_prepared_template, _finish_notebook, _clean_animations)).encode()


def _is_fresh(run: Run) -> bool:
    key_file = CACHE / f"{run.output}.key"
    return run.executed.exists() and key_file.exists() and key_file.read_text() == cache_key(run)


def _prepared_template(run: Run, workdir: Path) -> Path:
    """The template with ``@run@`` replaced by the output name (labels stay unique per page)."""
    nb = json.loads(run.template.read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        src = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        cell["source"] = src.replace(RUN_TOKEN, run.output)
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


def _finish_notebook(path: Path) -> None:
    """Hide the parameter cells from readers; drop volatile metadata (timings), random ids, CDN links."""
    nb = json.loads(path.read_text(encoding="utf-8"))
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
    with tempfile.TemporaryDirectory(prefix="ppps-run-") as tmp:
        tmp = Path(tmp)
        template = _prepared_template(run, tmp)
        out_nb = tmp / f"{run.output}.ipynb"
        records = tmp / f"{run.output}.records.json"
        os.environ["PPPS_RECORD_FILE"] = str(records)
        os.environ["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
        os.environ.setdefault("PYTHONHASHSEED", "0")
        os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
        try:
            papermill.execute_notebook(
                str(template), str(out_nb), parameters=run.parameters, kernel_name="python3",
                cwd=str(BOOK), execution_timeout=EXECUTION_TIMEOUT, progress_bar=False,
                log_output=False, report_mode=False)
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
        _finish_notebook(out_nb)
        seconds = time.perf_counter() - start
        shutil.copyfile(out_nb, run.executed)
        rec = json.loads(records.read_text()) if records.exists() else []
        run.records.write_text(json.dumps({
            "run": run.output, "template": str(run.template.relative_to(ROOT)),
            "parameters": run.parameters, "seconds": round(seconds, 2), "records": rec,
        }, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        CACHE.mkdir(parents=True, exist_ok=True)
        (CACHE / f"{run.output}.key").write_text(cache_key(run))
    return Outcome(run, True, seconds)


def _last_seconds(run: Run) -> float:
    try:
        return float(json.loads(run.records.read_text()).get("seconds") or 0.0)
    except (OSError, ValueError):
        return 0.0


def _execute_in_worker(run: Run) -> Outcome:
    return execute_run(run)


def execute_all(runs: list[Run], force: bool = False, jobs: int = 2) -> list[Outcome]:
    """Execute the runs whose cache key changed, ``jobs`` at a time; print one line per notebook."""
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
    order = {r.output: i for i, r in enumerate(runs)}
    return sorted(outcomes, key=lambda o: order[o.run.output])


def _generate_pages(runs: list[Run], outcomes: list[Outcome]) -> None:
    """Write the pages generated from the records (ledger, reproducibility), if the generator exists."""
    try:
        from . import ledger
    except ImportError:
        return
    ledger.write_pages(runs, outcomes)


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
    """Hash of every input of the HTML build: book sources, executed notebooks, configuration."""
    h = hashlib.sha256()
    files = [ROOT / "_config.yml", ROOT / "ppps" / "book" / "sphinx_offline.py"] + sorted(p for p in BOOK.rglob("*") if p.is_file() and ".ipynb_checkpoints" not in p.parts)
    for f in files:
        h.update(str(f.relative_to(ROOT)).encode())
        h.update(f.read_bytes())
    h.update(_environment_digest().encode())
    return h.hexdigest()


def build_html(force: bool = False) -> tuple[bool, str]:
    """Strict Sphinx build into the staging folder; on success replace ``_build/html``.

    Skipped when the HTML of the same inputs (see :func:`html_key`) is already in ``_build/html``.
    """
    key = html_key()
    key_file = HTML / ".ppps-html-key"
    if not force and key_file.exists() and key_file.read_text() == key and (HTML / "index.html").exists():
        return True, "unchanged"
    STAGING.mkdir(parents=True, exist_ok=True)
    cmd = [str(Path(sys.executable).parent / "jupyter-book"), "build", str(BOOK), "--path-output", str(STAGING),
           "-W", "-n", "--keep-going", "--all"]
    env = dict(os.environ, PYTHONPATH=str(ROOT), SOURCE_DATE_EPOCH=_source_date_epoch())
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    log = proc.stdout + proc.stderr
    (BUILD / "sphinx.log").write_text(log, encoding="utf-8")
    staged = STAGING / "_build" / "html"
    if proc.returncode != 0 or not (staged / "index.html").exists():
        problems = [ln for ln in log.splitlines() if "WARNING" in ln or "ERROR" in ln or "Error" in ln]
        return False, "\n".join(problems[:40]) or log[-3000:]
    tmp = BUILD / ".html-new"
    if tmp.exists():
        shutil.rmtree(tmp)
    shutil.copytree(staged, tmp)
    _after_html(tmp)
    (tmp / ".ppps-html-key").write_text(key)
    old = BUILD / ".html-old"
    if HTML.exists():
        HTML.rename(old)
    tmp.rename(HTML)
    if old.exists():
        shutil.rmtree(old)
    return True, ""


def _after_html(html: Path) -> None:
    """Files written next to the HTML after a good build (``results.json``), if the writer exists."""
    try:
        from . import ledger
    except ImportError:
        return
    ledger.write_results(html, load_plan())


def build(force: bool = False, html: bool = True, only: list[str] | None = None,
          overrides: dict | None = None, jobs: int = 2) -> int:
    """Run the plan and build the book; return the process exit code."""
    t0 = time.perf_counter()
    try:
        runs = load_plan()
        if overrides:
            if not only:
                raise PlanError("--set needs --only: say which run the parameters are for")
            for r in runs:
                if r.output in only:
                    r.parameters = {**r.parameters, **overrides}
        for r in runs:
            check_parameter_names(r)
    except PlanError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    selected = [r for r in runs if not only or r.output in only]
    if only and len(selected) != len(only):
        known = ", ".join(r.output for r in runs)
        print(f"error: unknown run name in --only; known runs: {known}", file=sys.stderr)
        return 2
    print(f"Executing {len(selected)} notebook(s):", flush=True)
    outcomes = execute_all(selected, force=force, jobs=jobs)
    failed = [o for o in outcomes if not o.ok]
    if failed:
        for o in failed:
            print(f"error: notebook {o.run.output} failed: {o.message}", file=sys.stderr)
        state = ("_build/html is left exactly as the last good build" if (HTML / "index.html").exists()
                 else "there is no _build/html")
        print(f"error: the book was NOT rebuilt ({len(failed)} notebook(s) failed); {state}.", file=sys.stderr)
        return 1
    if not html:
        return 0
    missing = [r.output for r in runs if not r.executed.exists()]
    if missing:
        print(f"error: executed notebooks missing for {', '.join(missing)}: run without --only first",
              file=sys.stderr)
        return 1
    _generate_pages(runs, outcomes)
    t1 = time.perf_counter()
    ok, problems = build_html(force=force)
    if ok and problems == "unchanged":
        print(f"HTML unchanged (same inputs as the last build); total {time.perf_counter() - t0:.1f}s: "
              f"{HTML.relative_to(ROOT)}/index.html", flush=True)
        return 0
    if not ok:
        print("error: the strict book build failed (warnings are errors):", file=sys.stderr)
        print(problems, file=sys.stderr)
        state = ("_build/html is left exactly as the last good build" if (HTML / "index.html").exists()
                 else "there is no _build/html")
        print(f"error: {state}; full log in _build/sphinx.log", file=sys.stderr)
        return 1
    print(f"HTML built in {time.perf_counter() - t1:.1f}s; total {time.perf_counter() - t0:.1f}s: "
          f"{HTML.relative_to(ROOT)}/index.html", flush=True)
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
    p.add_argument("--only", action="append", metavar="RUN", help="execute only this run (repeatable)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a parameter of the --only run(s), e.g. --set edge=1.5")
    p.add_argument("--jobs", type=int, default=2, help="notebooks executed at once (default 2)")
    a = p.parse_args(argv)
    overrides = {}
    for item in a.set:
        if "=" not in item:
            p.error(f"--set expects NAME=VALUE, got {item!r}")
        k, v = item.split("=", 1)
        overrides[k.strip()] = _parse_value(v)
    return build(force=a.force, html=not a.no_html, only=a.only, overrides=overrides or None, jobs=a.jobs)


if __name__ == "__main__":
    sys.exit(main())
