"""Pages written when the documentation is built: the API reference (docs/api/), the equation
catalogue (docs/catalogue/) and the executed example notebooks (docs/examples/), none of them
committed, from the generated package, tex/ and examples/ as they are.
Nothing here derives anything: it lists what `make derive` wrote."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "docs"  # each kind of page in a folder of its own, ignored by git
LABEL = re.compile(r"\\label\{([^}]*)\}")


def _variant(quantity: str, stem: str) -> str:
    """What a file's suffix fixes: 'n6-phidefault' -> 'n = 6, phi omitted (its default)'."""
    suffix = stem[len(quantity):].lstrip("-")
    if not suffix:
        return "every case (general form)"
    parts = []
    for piece in suffix.split("-"):
        match = re.fullmatch(r"([a-z]+?)(\d+|default)", piece)
        if match is None:
            parts.append(piece)
        elif match.group(2) == "default":
            parts.append(f"{match.group(1)} omitted (its default)")
        else:
            parts.append(f"{match.group(1)} = {match.group(2)}")
    return ", ".join(parts)


def _body(tex: str) -> tuple[str, str, str, str]:
    """(label, description, environment, the display's body without its label) of an
    equation file: an ``equation``, or an ``align`` of rows for a long display."""
    comments = [line[1:].strip() for line in tex.splitlines() if line.startswith("%")]
    description = next((c for c in comments if "Paper:" in c), "")
    env = "align" if "\\begin{align}" in tex else "equation"
    start, end = tex.index(f"\\begin{{{env}}}"), tex.rindex(f"\\end{{{env}}}")
    body = tex[start + len(f"\\begin{{{env}}}"):end]
    label = LABEL.search(body).group(1)
    return label, description, env, LABEL.sub("", body).replace("\\notag", "").strip()


def _emptied(folder: Path) -> Path:
    """``folder``, without the pages an earlier build wrote there (a quantity renamed since
    would otherwise keep a page, and its macro, that no longer exist)."""
    folder.mkdir(parents=True, exist_ok=True)
    for page in folder.glob("*.md"):
        page.unlink()
    return folder


def catalogue(functions: set[str]) -> None:
    folder = _emptied(OUT / "catalogue")
    quantities = sorted(p.name for p in (ROOT / "tex" / "equations").iterdir() if p.is_dir())
    index = ["# Equation catalogue", "",
             "Every equation `make derive` writes into `tex/equations/`, rendered, with its "
             "label, the line that inputs it into a manuscript (after `\\input{tex/macros}`) "
             "and the function that computes it. By quantity:", "",
             "```{toctree}", ":maxdepth: 1", "", *quantities, "```", ""]
    (folder / "index.md").write_text("\n".join(index), encoding="utf-8")
    for quantity in quantities:
        lines = [f"# {quantity}", ""]
        if quantity in functions:
            lines += [f"Computed by {{func}}`vmelastic.{quantity}`.", ""]
        else:
            lines += ["An equation of the derivation, not a function of the package.", ""]
        files = sorted((ROOT / "tex" / "equations" / quantity).glob("*.tex"),
                       key=lambda p: (len(p.stem), p.stem))
        for path in files:
            label, description, env, body = _body(path.read_text(encoding="utf-8"))
            rel = path.relative_to(ROOT / "tex").with_suffix("").as_posix()
            lines += [f"## {path.stem}", "", description, "",
                      f"- label: `{label}`",
                      f"- input: `\\input{{tex/{rel}}}`",
                      f"- variant: {_variant(quantity, path.stem)}", "",
                      "```{math}", ":nowrap:", "", f"\\begin{{{env}*}}", body,
                      f"\\end{{{env}*}}", "```", ""]
        (folder / f"{quantity}.md").write_text("\n".join(lines), encoding="utf-8")


def _summary_table(names: list[str]) -> list[str]:
    """A table of functions, each with the first line of its docstring (autosummary)."""
    return ["```{eval-rst}", ".. autosummary::", "",
            *[f"   vmelastic.{name}" for name in names], "```", ""]


def api(package) -> set[str]:
    """The index (every function with its one-line summary, by topic) and one page per topic
    module, every public function by autodoc (numpydoc sections), [source] by viewcode."""
    folder = _emptied(OUT / "api")
    topics: dict[str, list[str]] = {}
    for name in package.__all__:
        module = getattr(package, name).__module__
        topics.setdefault(module, []).append(name)
    index = ["# API reference", "",
             "Every public function of `vmelastic`, with its formula, domain, variants and "
             "paper reference, from its generated docstring. `import vmelastic as vm`; the "
             "functions are also in their topic modules.", "",
             "```{toctree}", ":hidden:", "", *sorted(topics), "```", ""]
    for module, names in sorted(topics.items()):
        index += [f"## [{module}]({module}.md)", "", *_summary_table(sorted(names))]
    (folder / "index.md").write_text("\n".join(index), encoding="utf-8")
    for module, names in sorted(topics.items()):
        lines = [f"# {module}", "", *_summary_table(sorted(names)), "```{eval-rst}"]
        lines += [f".. autofunction:: vmelastic.{name}" for name in sorted(names)]
        lines += ["```", ""]
        (folder / f"{module}.md").write_text("\n".join(lines), encoding="utf-8")
    return set(package.__all__)


def _plain_bars(app, what, name, obj, options, lines) -> None:
    """The docstrings' prose writes |x| for a norm, which reStructuredText reads as a
    substitution: escape it outside the math blocks (help() shows the docstrings as they are)."""
    in_math = False
    for k, line in enumerate(lines):
        stripped = line.strip()
        if stripped.startswith(".. math::"):
            in_math = True
            continue
        if in_math and stripped and not line.startswith((" ", "\t")):
            in_math = False
        if not in_math and "|" in line:
            lines[k] = line.replace("|", "\\|")


def examples() -> None:
    """Each notebook of examples/, executed afresh (nbclient, a Jupyter kernel) and written as
    a page: its Markdown, its code, and what the code printed and drew. A cell that fails
    fails the build."""
    import base64

    import nbformat
    from nbclient import NotebookClient

    folder = OUT / "examples"
    folder.mkdir(parents=True, exist_ok=True)
    for path in sorted((ROOT / "examples").glob("*.ipynb")):
        notebook = nbformat.read(path, as_version=4)
        NotebookClient(notebook, timeout=300, kernel_name="python3",
                       resources={"metadata": {"path": str(ROOT)}}).execute()
        lines = []
        for k, cell in enumerate(notebook.cells):
            if cell.cell_type == "markdown":
                lines += [cell.source, ""]
                continue
            lines += ["```python", cell.source, "```", ""]
            for j, out in enumerate(cell.outputs):
                if out.output_type == "stream":
                    lines += ["```text", out.text.rstrip(), "```", ""]
                elif "image/png" in out.get("data", {}):
                    name = f"{path.stem}-{k}-{j}.png"
                    (folder / name).write_bytes(base64.b64decode(out["data"]["image/png"]))
                    lines += [f"![output of the cell above]({name})", ""]
                elif "text/plain" in out.get("data", {}):
                    lines += ["```text", out["data"]["text/plain"], "```", ""]
        lines += [f"(The notebook: `examples/{path.name}`; the test suite runs it too.)", ""]
        (folder / f"{path.stem}.md").write_text("\n".join(lines), encoding="utf-8")


def _generate(app) -> None:
    import vmelastic

    catalogue(api(vmelastic))
    examples()


#: a fenced LaTeX block of ERRATA.md (the printed and the derived forms)
LATEX_BLOCK = re.compile(r"^```latex\n(.*?)\n```$", re.M | re.S)


def errata_as_mathematics(text: str) -> str:
    """ERRATA.md as the site shows it: each printed or derived form rendered as mathematics
    (a math block: imgmath draws it offline) instead of LaTeX source. The file itself keeps
    the source, which a code host shows as it is. A block that quotes the paper's prose
    (it cites with \\ref) stays source."""
    def render(match: re.Match) -> str:
        body = match.group(1)
        if "\\ref" in body:
            return match.group(0)
        return "```{math}\n" + body + "\n```"

    return LATEX_BLOCK.sub(render, text)


def _render_errata(app, docname: str, source: list[str]) -> None:
    if docname == "ERRATA":
        source[0] = errata_as_mathematics(source[0])


def setup(app):
    app.connect("builder-inited", _generate)
    app.connect("source-read", _render_errata)
    app.connect("autodoc-process-docstring", _plain_bars, priority=400)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
