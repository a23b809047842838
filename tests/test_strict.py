"""The book build is strict: one broken reference, citation or figure fails it.

Each fault is injected alone into a copy of the repository (a markdown page or an executed
notebook, so nothing is re-executed), then the driver builds the copy.  It must exit non-zero,
name the fault, and leave the copy's last good ``_build/html`` untouched.
"""
from __future__ import annotations

import json

import pytest

from ppps.book import load_plan

MARKDOWN_FAULTS = {
    "reference": ("See {ref}`intro-no-such-label`.", "intro-no-such-label"),
    "figure-reference": ("As {numref}`fig-no-such-figure` shows.", "fig-no-such-figure"),
    "citation": ("As shown by {cite}`nobody1999`.", "nobody1999"),
    "figure-file": ("```{figure} no-such-image.png\n:name: fig-intro-missing\n\nA figure whose file is missing.\n```",
                    "no-such-image.png"),
}


def _strict_build(root, tools):
    before = tools.tree_digest(root / "_build" / "html")
    proc = tools.run_driver(root)
    return proc, before, tools.tree_digest(root / "_build" / "html")


def _assert_failed_naming(proc, before, after, needle):
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out
    assert "the strict book build failed" in proc.stderr
    assert any(needle in ln and "WARNING" in ln for ln in proc.stderr.splitlines()), out
    assert after == before, "a failed build changed _build/html"
    assert "_build/html is left exactly as the last good build" in proc.stderr


def test_the_unbroken_copy_builds(repo_copy, tools):
    root = repo_copy(with_html=True)
    proc = tools.run_driver(root)
    assert proc.returncode == 0, proc.stdout + proc.stderr


@pytest.mark.parametrize("fault", sorted(MARKDOWN_FAULTS))
def test_a_broken_item_in_a_page_fails_the_build(repo_copy, tools, fault):
    root = repo_copy(with_html=True)
    text, needle = MARKDOWN_FAULTS[fault]
    page = root / "book" / "intro.md"
    page.write_text(page.read_text(encoding="utf-8") + "\n\n" + text + "\n", encoding="utf-8")
    _assert_failed_naming(*_strict_build(root, tools), needle=needle)


def test_a_broken_figure_in_an_executed_notebook_fails_the_build(repo_copy, tools):
    """The same inside a chapter: a figure glued under a key that no cell defines."""
    root = repo_copy(with_html=True)
    run = load_plan()[0].output
    path = root / "book" / f"{run}.ipynb"
    nb = json.loads(path.read_text(encoding="utf-8"))
    text, needle = "```{glue:figure} no-such-glue-key\n:name: fig-no-such-glue\n\nMissing.\n```", "no-such-glue-key"
    nb["cells"].append({"cell_type": "markdown", "metadata": {}, "source": text})
    path.write_text(json.dumps(nb), encoding="utf-8")
    _assert_failed_naming(*_strict_build(root, tools), needle=needle)
