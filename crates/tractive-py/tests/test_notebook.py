"""examples/notebook.ipynb runs from top to bottom: fig. 7 and the gear-ratio sweep."""

import nbformat
from nbclient import NotebookClient


def test_the_example_notebook_runs_and_its_sweep_has_nine_ok_cases(repo):
    notebook = nbformat.read(repo / "examples" / "notebook.ipynb", as_version=4)
    NotebookClient(
        notebook, kernel_name="python3", resources={"metadata": {"path": str(repo / "examples")}}
    ).execute()
    last = notebook.cells[-1].outputs[0]["data"]["text/plain"]
    assert last == "9"
    outputs = [o for cell in notebook.cells for o in cell.get("outputs", [])]
    assert sum("image/png" in o.get("data", {}) for o in outputs) == 2, "both figures drawn"
