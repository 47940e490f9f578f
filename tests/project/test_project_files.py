"""The files that let a researcher reuse and cite the package: the licence, the citation
record, the changelog, and one version everywhere it is printed. Nothing here needs the
network or a build."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest
import yaml

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

REPO = Path(__file__).resolve().parents[2]
PROJECT = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["project"]
VERSION = PROJECT["version"]
PAPER = ("Finite Elasticity of the Vertex Model and its Role in Rigidity of Curved Cellular "
         "Tissues")

# the files that repeat the version, each written from pyproject.toml or checked here
REPEATS_THE_VERSION = {"pyproject.toml", "CITATION.cff", "CHANGELOG.md",
                       "generated/pyproject.toml", "generated/vmelastic/__init__.py"}


@pytest.fixture(scope="module")
def citation() -> dict:
    return yaml.safe_load((REPO / "CITATION.cff").read_text(encoding="utf-8"))


def test_the_licence_is_bsd_3_clause_in_the_file_the_metadata_and_the_readme(citation):
    text = (REPO / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("BSD 3-Clause License")
    assert re.search(r"^Copyright \(c\) \d{4}, \S", text, flags=re.M)
    assert PROJECT["license"] == "BSD-3-Clause" == citation["license"]
    assert PROJECT["license-files"] == ["LICENSE"]
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    assert "BSD 3-Clause" in readme and "(LICENSE)" in readme and "(CITATION.cff)" in readme


def test_the_citation_record_names_the_package_its_version_and_the_paper(citation):
    assert str(citation["cff-version"]).startswith("1.2")
    assert citation["title"].startswith("vmelastic")
    assert str(citation["version"]) == VERSION
    assert citation["authors"] and all(a.get("name") or a.get("family-names")
                                       for a in citation["authors"])
    paper = [ref for ref in citation["references"] if ref["title"] == PAPER]
    assert len(paper) == 1 and paper[0]["type"] == "article"
    assert [a["family-names"] for a in paper[0]["authors"]] == [
        "Hernandez", "Staddon", "Moshe", "Marchetti"]
    assert PAPER in (REPO / "README.md").read_text(encoding="utf-8")  # the same paper


def test_the_changelog_opens_with_the_current_version_and_cites_no_issue():
    text = (REPO / "CHANGELOG.md").read_text(encoding="utf-8")
    versions = re.findall(r"^## (\S+)", text, flags=re.M)
    assert versions and versions[0] == VERSION
    assert not re.search(r"#\d+|\bissue\b", text, flags=re.I)


def test_the_version_is_written_in_pyproject_only_and_repeated_where_it_is_derived():
    init = (REPO / "generated" / "vmelastic" / "__init__.py").read_text(encoding="utf-8")
    assert f'__version__ = "{VERSION}"' in init  # written by make derive from pyproject.toml
    standalone = tomllib.loads((REPO / "generated" / "pyproject.toml").read_text("utf-8"))
    assert standalone["project"]["version"] == VERSION
    conf = (REPO / "docs" / "conf.py").read_text(encoding="utf-8")
    assert re.search(r"^version = release = vmelastic\.__version__$", conf, flags=re.M)
    tracked = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"],
                             cwd=REPO, capture_output=True, text=True, check=True).stdout.split()
    quoted = re.compile(r"""(["'` ]|^)v?""" + re.escape(VERSION) + r"""(["'` ]|$)""", re.M)
    holders = set()
    for name in tracked:
        path = REPO / name
        if path.suffix in {".png", ".pdf", ".svg", ".ipynb", ".csv", ".json"} or \
                not path.is_file():
            continue
        if quoted.search(path.read_text(encoding="utf-8", errors="replace")):
            holders.add(name)
    assert holders == REPEATS_THE_VERSION


def test_the_generated_package_carries_the_repositorys_licence():
    standalone = tomllib.loads((REPO / "generated" / "pyproject.toml").read_text("utf-8"))
    assert standalone["project"]["license"] == PROJECT["license"] == "BSD-3-Clause"
    # an SPDX expression needs setuptools 77, in the build requirement and in the dev extras
    # (the test that builds generated/ into a wheel builds it without isolation)
    assert "setuptools>=77" in standalone["build-system"]["requires"][0]
    assert "setuptools>=77" in PROJECT["optional-dependencies"]["dev"]


def test_the_licence_of_the_generated_package_is_the_project_tables():
    from derive.emit.python.emitter import TEMPLATES, _emit_standalone_project
    from derive.emit.staging import Staging, environment

    table = {**PROJECT, "license": "MIT"}
    staging = Staging()
    _emit_standalone_project(environment(TEMPLATES), staging, "generated", "vmelastic", table)
    emitted = tomllib.loads(staging.files["generated/pyproject.toml"])
    assert emitted["project"]["license"] == "MIT"
    unlicensed = {k: v for k, v in PROJECT.items() if k != "license"}
    with pytest.raises(ValueError, match="licence as an SPDX expression"):
        _emit_standalone_project(environment(TEMPLATES), Staging(), "generated", "vmelastic",
                                 unlicensed)


def test_the_site_renders_the_errata_forms_as_mathematics_and_the_file_keeps_the_source():
    """ERRATA.md keeps each printed and derived form as LaTeX source (a code host shows it as
    written); the site's page draws each as mathematics, except a block quoting the prose."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("vmdocs", REPO / "docs" / "_ext" / "vmdocs.py")
    vmdocs = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(vmdocs)
    text = (REPO / "ERRATA.md").read_text(encoding="utf-8")
    blocks = vmdocs.LATEX_BLOCK.findall(text)
    assert len(blocks) > 20
    shown = vmdocs.errata_as_mathematics(text)
    kept = vmdocs.LATEX_BLOCK.findall(shown)
    assert shown.count("```{math}") == len(blocks) - len(kept)
    assert all("\\ref" in block for block in kept)
    for block in blocks:
        if "\\ref" not in block:
            assert f"```{{math}}\n{block}\n```" in shown
