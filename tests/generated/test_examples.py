"""The example notebook runs, top to bottom, on the generated package: executed by a Jupyter
kernel (nbclient) with a clean namespace, every cell without an error, the figures drawn."""

from __future__ import annotations

import re

import pytest

from tests.conftest import REPO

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


@pytest.mark.xdist_group("notebook")
def test_the_notebooks_last_figure_has_no_overlapping_text_and_says_where_curves_coincide(
        monkeypatch):
    # the last cell drawn in this process (Agg): every tick label, axis label and title of
    # its figure apart from every other, with a tenth of its width to spare; two curves that
    # coincide over a stretch are said to
    nbformat = pytest.importorskip("nbformat")
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import itertools

    import matplotlib.pyplot as plt
    import numpy as np

    notebook = nbformat.read(NOTEBOOK, as_version=4)
    code = [cell.source for cell in notebook.cells if cell.cell_type == "code"]
    prose = [cell.source for cell in notebook.cells if cell.cell_type == "markdown"][-1]
    monkeypatch.setattr(plt, "show", lambda *args, **kwargs: None)
    plt.close("all")
    namespace: dict = {}
    exec(code[0] + "\n" + code[-1], namespace)  # the imports, then the last panel
    figure = plt.gcf()
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    texts = []
    for ax in figure.axes:
        for axis in (ax.xaxis, ax.yaxis):  # the labels of the ticks in view
            low, high = sorted(axis.get_view_interval())
            texts += [t for t, at in zip(axis.get_ticklabels(), axis.get_ticklocs(), strict=True)
                      if t.get_visible() and t.get_text() and low <= at <= high]
        texts += [t for t in (ax.xaxis.label, ax.yaxis.label, ax.title) if t.get_text()]
    boxes = [(t.get_text(), t.get_window_extent(renderer).expanded(1.1, 1.0)) for t in texts]
    overlapping = [(a, b) for (a, box_a), (b, box_b) in itertools.combinations(boxes, 2)
                   if box_a.overlaps(box_b)]
    assert overlapping == []
    for ax in figure.axes:
        curves = [line for line in ax.get_lines() if len(line.get_xdata()) > 2]
        assert len(curves) >= 2
        for a, b in itertools.combinations(curves, 2):
            same = np.isclose(a.get_ydata(), b.get_ydata(), rtol=1e-3, atol=1e-6).mean()
            assert same < 0.95, (a.get_label(), b.get_label())  # two curves, not one
            if same > 0.05:
                assert "coincide" in prose, (a.get_label(), b.get_label(), same)
    plt.close("all")


def test_the_docs_site_has_an_entry_point_source_links_summaries_and_the_licence_holder():
    conf = (REPO / "docs" / "conf.py").read_text(encoding="utf-8")
    for extension in ("sphinx.ext.viewcode", "sphinx.ext.autosummary"):
        assert f'"{extension}"' in conf
    assert 'html_additional_pages = {"index": "entry.html"}' in conf  # build/docs/index.html
    entry = (REPO / "docs" / "_templates" / "entry.html").read_text(encoding="utf-8")
    assert "pathto(master_doc)" in entry and 'http-equiv="refresh"' in entry
    assert "(ROOT / \"LICENSE\")" in conf and "copyright = " in conf
    index = (REPO / "docs" / "index.md").read_text(encoding="utf-8")
    tutorial = (REPO / "docs" / "tutorial.md").read_text(encoding="utf-8")
    vmdocs = (REPO / "docs" / "_ext" / "vmdocs.py").read_text(encoding="utf-8")
    assert "_generated" not in index + tutorial + vmdocs  # page URLs without it
    assert ".. autosummary::" in vmdocs
    css = (REPO / "docs" / "_static" / "vmdocs.css").read_text(encoding="utf-8")
    assert "overflow-x: auto" in css and "max-width: 100%" in css


def test_the_tutorials_code_prints_the_output_it_shows(capsys):
    # each Python block of docs/tutorial.md run in turn in one namespace; a text block right
    # after it is what it prints
    text = (REPO / "docs" / "tutorial.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```(python|text)\n(.*?)```", text, flags=re.S)
    assert sum(kind == "text" for kind, _ in blocks) >= 2
    namespace: dict = {}
    shown = 0
    for k, (kind, source) in enumerate(blocks):
        if kind == "python":
            capsys.readouterr()
            exec(source, namespace)
            printed = capsys.readouterr().out
            following = blocks[k + 1] if k + 1 < len(blocks) else ("", "")
            if following[0] == "text":
                assert printed == following[1]
                shown += 1
    assert shown >= 2
    assert "../figures/fig2A.png" in text and (REPO / "figures" / "fig2A.png").is_file()
