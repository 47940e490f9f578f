"""Sphinx configuration of the documentation site (`make docs`, into build/docs).

The source directory is the repository root, so that README.md, ERRATA.md, CONTRIBUTING.md
and docs/*.md are pages as they are and their relative links resolve. Two sets of pages are
written at build time into docs/api/ and docs/catalogue/ (not committed): the API reference,
from the generated package's docstrings (numpydoc), a table of every function with its
one-line summary and [source] links (viewcode), and the equation catalogue, every file of
tex/equations rendered offline by imgmath (LaTeX and dvisvgm, from TeX Live). The site's
entry point is build/docs/index.html, which leads to the front page, docs/index."""

from __future__ import annotations

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "generated"), str(Path(__file__).resolve().parent / "_ext")]

import vmelastic  # noqa: E402

project = "vmelastic"
# the footer's copyright is the licence's: "Copyright (c) <year>, <holder>"
copyright = re.search(r"^Copyright \(c\) (\d{4}, .+)$",  # noqa: A001 - Sphinx's name
                      (ROOT / "LICENSE").read_text(encoding="utf-8"), flags=re.M).group(1)
author = copyright.split(", ", 1)[1]
version = release = vmelastic.__version__
root_doc = "docs/index"
extensions = ["myst_parser", "numpydoc", "sphinx.ext.autodoc", "sphinx.ext.autosummary",
              "sphinx.ext.viewcode", "sphinx.ext.imgmath", "vmdocs"]
autosummary_generate = False  # the tables link to the functions' own entries
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
# everything that is not a page: the sources, the generated code, the build, the venv
include_patterns = ["README.md", "ERRATA.md", "CONTRIBUTING.md", "CHANGELOG.md", "docs/**",
                    "figures/*.png"]
# docs/_generated: where earlier builds wrote the generated pages, left in older clones
exclude_patterns = ["docs/_ext/**", "docs/conf.py", "docs/_templates/**", "docs/_static/**",
                    "docs/_generated/**"]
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
html_static_path = ["_static"]
html_css_files = ["vmdocs.css"]  # wide tables scroll inside the text column
templates_path = ["_templates"]
# build/docs/index.html: the entry point, leading to the front page (docs/index.html)
html_additional_pages = {"index": "entry.html"}
