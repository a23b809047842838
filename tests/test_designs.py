"""Every chapter executed through papermill for four designs other than the paper's.

The designs: the U-shaped layout (0, 90, -90), a layout whose angles are not multiples of
15 degrees (0, 100, -130), the Delta rotated by 15 degrees (15, 135, -105) and a T-like layout
(0, 90, 180) with edge 1.5.  Chapter 4 also runs at legs 0, 95, -125 degrees (:data:`HARD`, a field of
degree 12), where steps can use up their CPU budgets.  Each run must finish; its own checks are the
notebook's asserts.
The notebooks are executed two at a time, each in its own process, into a temporary folder; the
results that hold for every layout are read from the driver's folder of shared results
(:mod:`ppps.memo`), as the book's own runs read them.

A chapter that the book's own plan executes at one of these designs (chapter 3 at the U-shaped layout, the
variant legs90) is checked in the session's build instead of being executed again (:func:`book_run_for`).

The runs take fewer samples than the book's (:data:`SAMPLING`): random test points, map and surface
grids, postures and animation frames.  Every cell still runs and every check still holds for each
design; only the number of numeric points a check or a figure draws on is smaller.
"""
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from ppps.book import ROOT
from ppps.book.driver import CACHE
from ppps.memo import SHARED_RESULTS_VARIABLE
from ppps.numberfield import STEP_SECONDS_VARIABLE
from ppps.book.record import BUDGET_VERDICT

pytestmark = pytest.mark.book

CHAPTERS = ["01-geometry", "02-direct-kinematics", "03-parallel-singularities", "04-self-motion-orientations"]
DESIGNS = {
    "u-shaped": {"leg_angles_deg": [0, 90, -90]},
    "not-15": {"leg_angles_deg": [0, 100, -130]},
    "rotated-delta": {"leg_angles_deg": [15, 135, -105]},
    "t-like-edge15": {"leg_angles_deg": [0, 90, 180], "edge": 1.5},
}

#: A layout whose field has the largest degree the exact routines take (12: legs 0, 95, -125 degrees),
#: for the self-motion chapter only: its Singular steps use up their CPU budgets, and the chapter must
#: then complete with what it has (each such step recorded as not computed within the budget).
HARD = {"degree-12": {"leg_angles_deg": [0, 95, -125]}}
HARD_CHAPTER = "04-self-motion-orientations"
#: The CPU budget of a symbolic step in that run (``PPPS_STEP_SECONDS``; the book's is 30 s): the step the book's
#: budget stops there (the check of the first component's basis, past 30 s) is stopped 27 s sooner, and so is the
#: elimination without the unit norm (about 5 s), whose page then says it was not computed.
HARD_STEP_SECONDS = 3

#: The sampling sizes of these runs, the smallest each chapter accepts or close to it (see
#: ppps.book.params.PARAMETERS); a chapter takes those of its template's parameters cell.
SAMPLING = {"n_random": 6, "map_resolution": 40, "n_postures": 2, "animation_frames": 3, "resolution": 16}


def book_run_for(chapter: str, design: str):
    """The run of the book's own plan that executes ``chapter`` at ``design`` (the same leg angles and edge), or None.

    The session's build executes it (with the book's sampling, every check of the notebook included), so it is not
    executed a second time here: its test reads the build's notebook (the variant legs90 is chapter 3 at the
    U-shaped layout)."""
    from ppps.book import load_plan

    want = {"edge": 1, **DESIGNS.get(design, HARD.get(design, {}))}
    for run in load_plan():
        if Path(run.template).stem == chapter and all(run.parameters.get(k, 1 if k == "edge" else None) == v
                                                      for k, v in want.items()):
            return run
    return None


def run_parameters(template: Path, design: str) -> dict:
    """The design's parameters, its name, and the sampling sizes the template has among its parameters."""
    import nbformat

    nb = nbformat.read(template, as_version=4)
    cell = next(c for c in nb.cells if "parameters" in c.metadata.get("tags", []))
    names = {line.split("=", 1)[0].strip() for line in cell.source.splitlines() if "=" in line}
    return dict({**DESIGNS, **HARD}[design], design_name=design, **{k: v for k, v in SAMPLING.items() if k in names})


#: papermill through its Python API, with the driver's IPC kernels (no port race between the two at a time) and
#: its engine, which writes the output notebook once (ppps.book.kernel)
_EXECUTE = ("import json, sys, papermill; from ppps.book.kernel import execution_options; "
            "papermill.execute_notebook(sys.argv[1], sys.argv[2], parameters=json.loads(sys.argv[3]), "
            "kernel_name='python3', cwd=sys.argv[4], execution_timeout=600, progress_bar=False, "
            "**execution_options())")


def _command(template: Path, out: Path, params: dict) -> list:
    return [sys.executable, "-c", _EXECUTE, str(template), str(out), json.dumps(params), str(ROOT / "book")]


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """Run all chapter x design combinations, two processes at a time; map (chapter, design) -> result."""
    out_dir = tmp_path_factory.mktemp("designs")
    jobs = [(HARD_CHAPTER, d) for d in HARD] + [(c, d) for d in DESIGNS for c in CHAPTERS if book_run_for(c, d) is None]
    results, running = {}, []
    # the layout-independent results (the general det A, the layout theorems, ...) from the folder the
    # driver keeps them in: keyed by the mathematics' sources, the same result whichever run computes it
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="module://matplotlib_inline.backend_inline",
               **{SHARED_RESULTS_VARIABLE: str(CACHE / "shared-results")})
    while jobs or running:
        while jobs and len(running) < 2:
            chapter, design = jobs.pop(0)
            out = out_dir / f"{chapter}--{design}.ipynb"
            env_run = dict(env, PPPS_RECORD_FILE=str(out_dir / f"{chapter}--{design}.records.json"))
            if design in HARD:
                env_run[STEP_SECONDS_VARIABLE] = str(HARD_STEP_SECONDS)
            template = ROOT / "notebooks" / f"{chapter}.ipynb"
            proc = subprocess.Popen(_command(template, out, run_parameters(template, design)),
                                    env=env_run, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            running.append((chapter, design, proc, time.perf_counter()))
        time.sleep(0.5)
        for item in list(running):
            chapter, design, proc, start = item
            if proc.poll() is not None:
                output = proc.stdout.read()
                records = out_dir / f"{chapter}--{design}.records.json"
                stopped = [r["step"] for r in (json.loads(records.read_text()) if records.exists() else [])
                           if r.get("verdict") == BUDGET_VERDICT]
                results[(chapter, design)] = (proc.returncode, output[-3000:], time.perf_counter() - start, stopped)
                running.remove(item)
    return results


@pytest.mark.parametrize("design", list(DESIGNS))
@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapter_runs_for_design(executed, chapter, design, request):
    run = book_run_for(chapter, design)
    if run is not None:  # executed by the session's build, which succeeded only if every run of its plan did
        request.getfixturevalue("built_book")
        nb = json.loads((ROOT / "book" / f"{run.output}.ipynb").read_text(encoding="utf-8"))
        errors = [o.get("ename") for c in nb["cells"] for o in c.get("outputs", []) if o.get("output_type") == "error"]
        injected = "".join(next(c["source"] for c in nb["cells"] if "injected-parameters" in c["metadata"].get("tags", [])))
        assert not errors and f"leg_angles_deg = {DESIGNS[design]['leg_angles_deg']!r}" in injected, (run.output, errors)
        return
    code, output, seconds, _ = executed[(chapter, design)]
    assert code == 0, f"{chapter} for {design} ({DESIGNS[design]}) failed after {seconds:.0f} s:\n{output}"


@pytest.mark.parametrize("design", list(HARD))
def test_the_self_motion_chapter_completes_at_the_hardest_layout(executed, design):
    """Chapter 4 at a field of degree 12 finishes; a step past its CPU budget is recorded, not fatal (the
    run's budget is :data:`HARD_STEP_SECONDS`; at the book's 30 s the same step is stopped, see ``make bench``)."""
    code, output, seconds, stopped = executed[(HARD_CHAPTER, design)]
    assert code == 0, f"{HARD_CHAPTER} for {design} ({HARD[design]}) failed after {seconds:.0f} s:\n{output}"
    assert stopped, f"{HARD_CHAPTER} for {design}: no step was stopped by its budget of {HARD_STEP_SECONDS} s"
