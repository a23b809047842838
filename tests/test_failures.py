"""Bad parameters and failing notebooks, through the build driver, in copies of the repository.

A bad parameter must stop its notebook before it computes anything, with one line naming the
parameter and what it accepts, printed by the driver and written at the top of the failed
notebook kept in ``_build/failed/``; the driver exits non-zero; and the book readers see
(``_build/html``) is either exactly the last good build or absent, never a mix.
"""
from __future__ import annotations

import json
import re

import papermill
import pytest
import yaml

from ppps.book import ROOT

#: Bad values for the geometry chapter: (run name, parameter, value, kind of error).
GEOMETRY_BAD = [
    ("bad-edge-zero", "edge", 0, "out of range (non-positive edge)"),
    ("bad-edge-text", "edge", "long", "wrong type"),
    ("bad-angles-two", "leg_angles_deg", [0, 120], "wrong length"),
    ("bad-angles-equal", "leg_angles_deg", [0, 360, 120], "two legs in one direction"),
    ("bad-seed-float", "seed", 1.5, "wrong type"),
    ("bad-n-random-zero", "n_random", 0, "out of range (zero sample count)"),
    ("bad-check-pose", "check_pose", [0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0], "non-unit quaternion"),
]
#: For every other chapter: the first of these parameters it declares gets this bad value.
GENERIC_BAD = [("edge", 0), ("seed", -1), ("n_random", 0)]


def _error_lines(proc, run):
    return [ln for ln in (proc.stdout + proc.stderr).splitlines() if f"notebook {run} failed" in ln]


def _failed_banner(root, run):
    nb = json.loads((root / "_build" / "failed" / f"{run}.ipynb").read_text(encoding="utf-8"))
    first = nb["cells"][0]
    return first["cell_type"], "".join(first["source"])


def _other_chapter_bad_runs():
    runs = []
    for template in sorted((ROOT / "notebooks").glob("*.ipynb")):
        if template.name == "01-geometry.ipynb":
            continue
        declared = papermill.inspect_notebook(str(template))
        for name, value in GENERIC_BAD:
            if name in declared:
                runs.append((f"bad-{template.stem}", template, name, value))
                break
    return runs


@pytest.fixture(scope="module")
def failing_plan(built_book, tmp_path_factory, tools):
    """One driver run over a plan with a fresh good run and many bad ones, in a copy with a last good build."""
    root = tools.copy_repository(tmp_path_factory.mktemp("failing") / "repo", with_html=True)
    before = tools.tree_digest(root / "_build" / "html")
    paper = yaml.safe_load((root / "book" / "runs.yml").read_text())
    plan_file = root / "book" / "variants.yml"
    plan = yaml.safe_load(plan_file.read_text())
    geometry = next(r for r in paper["runs"] if r["output"] == "01-geometry")
    role = {"variant": "failing"}
    plan["runs"].append({"template": geometry["template"], "output": "fresh-geometry", **role,
                         "parameters": {**geometry["parameters"], "seed": 7}})
    bad = []
    for run, name, value, _ in GEOMETRY_BAD:
        plan["runs"].append({"template": geometry["template"], "output": run, **role,
                             "parameters": {**geometry["parameters"], name: value}})
        bad.append((run, name))
    others = []
    for run, template, name, value in _other_chapter_bad_runs():
        plan["runs"].append({"template": str(template.relative_to(ROOT)), "output": run, **role,
                             "parameters": {name: value}})
        others.append((run, name))
    plan_file.write_text(yaml.safe_dump(plan, sort_keys=False))
    proc = tools.run_driver(root)
    return dict(root=root, proc=proc, bad=bad + others, others=others, before=before,
                after=tools.tree_digest(root / "_build" / "html"))


def test_driver_exits_non_zero(failing_plan):
    assert failing_plan["proc"].returncode != 0


def test_at_least_six_bad_inputs_were_tried(failing_plan):
    assert len(failing_plan["bad"]) >= 6


@pytest.mark.parametrize("run, name", [(r, n) for r, n, _, _ in GEOMETRY_BAD])
def test_geometry_bad_parameter_gives_one_line_naming_it(failing_plan, run, name):
    _check_bad_run(failing_plan, run, name)


def test_every_other_chapter_validates_its_parameters(failing_plan):
    for run, name in failing_plan["others"]:
        _check_bad_run(failing_plan, run, name)


def _check_bad_run(failing_plan, run, name):
    proc, root = failing_plan["proc"], failing_plan["root"]
    lines = _error_lines(proc, run)
    assert len(lines) == 1, proc.stdout + proc.stderr
    line = lines[0]
    assert "ParameterError" in line and f"parameter '{name}'" in line and "expected" in line, line
    kind, banner = _failed_banner(root, run)
    assert kind == "markdown" and "\n" not in banner.strip()
    assert "This run failed" in banner and f"parameter '{name}'" in banner and "expected" in banner
    # stopped before computing: no output of the chapter's computation cells
    nb = json.loads((root / "_build" / "failed" / f"{run}.ipynb").read_text(encoding="utf-8"))
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    failed_at = next(i for i, c in enumerate(code) if any(o.get("output_type") == "error" for o in c.get("outputs", [])))
    assert all(not c.get("outputs") for c in code[failed_at + 1:])
    assert not (root / "book" / f"{run}.ipynb").exists()


def test_html_is_left_exactly_as_the_last_good_build(failing_plan):
    assert failing_plan["after"] == failing_plan["before"]
    assert not (failing_plan["root"] / "_build" / "html" / "fresh-geometry.html").exists()
    assert "_build/html is left exactly as the last good build" in failing_plan["proc"].stderr


def test_the_good_run_alone_succeeded(failing_plan):
    lines = [ln for ln in failing_plan["proc"].stdout.splitlines() if ln.strip().startswith("fresh-geometry ")]
    assert len(lines) == 1 and lines[0].rstrip().endswith("ok"), failing_plan["proc"].stdout


def test_unknown_parameter_name_is_rejected_before_running(repo_copy, tools):
    root = repo_copy(with_html=True)
    before = tools.tree_digest(root / "_build" / "html")
    plan = (root / "book" / "variants.yml").read_bytes()
    proc = tools.run_driver(root, "--variant", "probe", "--only", "01-geometry", "--set", "edg=2")
    assert proc.returncode == 2
    lines = [ln for ln in proc.stderr.splitlines() if "'edg'" in ln]
    assert len(lines) == 1 and "accepts:" in lines[0] and "edge" in lines[0], proc.stderr
    assert tools.tree_digest(root / "_build" / "html") == before
    assert not (root / "_build" / "failed").exists()
    assert (root / "book" / "variants.yml").read_bytes() == plan


def test_set_on_the_paper_chapters_is_refused_in_one_line(repo_copy, tools):
    root = repo_copy(with_html=False)
    proc = tools.run_driver(root, "--only", "01-geometry", "--set", "edge=1.5")
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "--variant" in lines[0] and "paper" in lines[0], proc.stderr
    assert not (root / "_build" / "failed").exists()


@pytest.mark.parametrize("name", ["U-shaped", "u_shaped", "-u", "paper", "a/b"])
def test_a_bad_variant_name_is_refused_in_one_line(repo_copy, tools, name):
    root = repo_copy(with_html=False)
    proc = tools.run_driver(root, f"--variant={name}", "--set", "seed=7")
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "variant name" in lines[0] and "lowercase letters, digits and '-'" in lines[0]


def test_bad_value_through_set_without_a_previous_build(repo_copy, tools):
    """``--variant ... --set`` with a bad value and no last good build: no HTML appears, and the message says so."""
    root = repo_copy(with_html=False)
    plan = (root / "book" / "variants.yml").read_bytes()
    proc = tools.run_driver(root, "--variant", "probe", "--only", "01-geometry", "--set", "edge=-1.5")
    assert proc.returncode != 0
    lines = _error_lines(proc, "01-geometry--probe")
    assert len(lines) == 1 and "parameter 'edge' = -1.5" in lines[0] and "positive" in lines[0]
    assert "there is no _build/html" in proc.stderr
    assert not (root / "_build" / "html").exists()
    # the variant is not registered, and leaves no executed notebook behind
    assert (root / "book" / "variants.yml").read_bytes() == plan
    assert not (root / "book" / "01-geometry--probe.ipynb").exists()
    kind, banner = _failed_banner(root, "01-geometry--probe")
    assert kind == "markdown" and re.search(r"parameter 'edge' = -1\.5 is not accepted", banner)
    # the executed notebook of the last good run is kept as it was
    assert (root / "book" / "01-geometry.ipynb").read_bytes() == (ROOT / "book" / "01-geometry.ipynb").read_bytes()
