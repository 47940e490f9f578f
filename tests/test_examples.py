"""The example notebook runs, top to bottom, on the generated package: executed by a Jupyter
kernel (nbclient) with a clean namespace, every cell without an error, the figures drawn."""

from __future__ import annotations

import pytest

from .conftest import REPO

NOTEBOOK = REPO / "examples" / "fig2.ipynb"


@pytest.mark.xdist_group("notebook")
def test_the_example_notebook_runs_and_draws_its_figures():
    nbformat = pytest.importorskip("nbformat")
    from nbclient import NotebookClient

    notebook = nbformat.read(NOTEBOOK, as_version=4)
    assert not any(cell.get("outputs") for cell in notebook.cells if cell.cell_type == "code")
    NotebookClient(notebook, timeout=120, kernel_name="python3",
                   resources={"metadata": {"path": str(REPO)}}).execute()
    images = [out for cell in notebook.cells if cell.cell_type == "code"
              for out in cell.outputs if "image/png" in out.get("data", {})]
    assert len(images) == 5  # Fig. 2 A-D and the shear moduli
    errors = [out for cell in notebook.cells if cell.cell_type == "code"
              for out in cell.outputs if out.output_type == "error"]
    assert not errors
