"""The book's notebook runs: IPC kernels, and the output notebook written once, when the run ends."""
from __future__ import annotations

import json

import nbformat
import papermill
import pytest

from ppps.book.kernel import execution_options


def _notebook(path, *sources):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("out = ''", metadata={"tags": ["parameters"]})]
    nb.cells += [nbformat.v4.new_code_cell(s) for s in sources]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)
    return path


def test_the_output_notebook_is_written_once_at_the_end(tmp_path):
    """While the run goes on, nothing is written (papermill's own engine writes at every cell's start and
    end); at its end the notebook holds every output."""
    out = tmp_path / "out.ipynb"
    template = _notebook(tmp_path / "in.ipynb", "import os\nwritten = os.path.exists(out)\nprint('written', written)",
                         "assert not written, f'{out} was written while the run went on'")
    papermill.execute_notebook(str(template), str(out), parameters={"out": str(out)}, kernel_name="python3",
                               progress_bar=False, **execution_options())
    cells = json.loads(out.read_text())["cells"]
    assert cells[-2]["outputs"][0]["text"] == ["written False\n"], cells[-2]["outputs"]


def test_a_failed_run_still_leaves_its_notebook_with_the_error(tmp_path):
    out = tmp_path / "out.ipynb"
    template = _notebook(tmp_path / "in.ipynb", "x = 1", "raise ValueError('a bad parameter')", "y = 2")
    with pytest.raises(papermill.PapermillExecutionError, match="a bad parameter"):
        papermill.execute_notebook(str(template), str(out), kernel_name="python3", progress_bar=False,
                                   **execution_options())
    text = out.read_text()
    assert "a bad parameter" in text and json.loads(text)["metadata"]["papermill"]["exception"] is True
