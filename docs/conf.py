"""Sphinx configuration of the documentation site (`make docs`, into build/docs).

The source directory is the repository root, so that README.md, ERRATA.md, CONTRIBUTING.md
and docs/*.md are pages as they are and their relative links resolve. Two sets of pages are
written at build time into docs/_generated/ (not committed): the API reference, from the
generated package's docstrings (numpydoc), and the equation catalogue, every file of
tex/equations rendered offline by imgmath (LaTeX and dvisvgm, from TeX Live)."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "generated"), str(Path(__file__).resolve().parent / "_ext")]

import vmelastic  # noqa: E402

project = "vmelastic"
author = "the vmelastic developers"
version = release = vmelastic.__version__
root_doc = "docs/index"
extensions = ["myst_parser", "numpydoc", "sphinx.ext.autodoc", "sphinx.ext.imgmath",
              "vmdocs"]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
# everything that is not a page: the sources, the generated code, the build, the venv
include_patterns = ["README.md", "ERRATA.md", "CONTRIBUTING.md", "docs/**",
                    "figures/*.png"]
exclude_patterns = ["docs/_ext/**", "docs/conf.py"]
myst_heading_anchors = 3
myst_enable_extensions = ["dollarmath"]
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
autodoc_typehints = "none"  # numpydoc lists the types; the signature shows the hints
imgmath_image_format = "svg"
imgmath_font_size = 11
imgmath_latex_preamble = ("\\usepackage{amsmath,amssymb}\n"
                          + (ROOT / "tex" / "macros.tex").read_text(encoding="utf-8"))
html_theme = "alabaster"
html_title = f"vmelastic {release}"
html_static_path: list[str] = []
