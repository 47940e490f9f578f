"""LaTeX emitter: one equation file per variant, the notation macros, an index, two manuscripts.

``tex/equations/<family>/<family>.tex`` holds the general form (label ``eq:vm:<family>``), and
``tex/equations/<family>/<family>-<variant>.tex`` each specialisation (label
``eq:vm:<family>:<variant>``), so a manuscript can ``\\input`` any single equation from any
folder by its path. ``tex/macros.tex`` defines the notation with ``\\providecommand``: define
a macro before ``\\input{tex/macros}`` to restyle it. ``tex/index.tex`` inputs every equation,
general forms first and n in natural order, through ``\\vmtexdir`` (the folder of index.tex
unless the manuscript defines it). Topic titles, the example equation and the notation come
from the IR; nothing here knows the physics.
"""

from __future__ import annotations

import re
from pathlib import Path

import sympy as sp

from ...core.ir import DEFAULT, Family, Variant
from ...core.registry import Registry
from ...core.symbols import ARGUMENTS
from .. import EmitInputs
from ..staging import Staging, environment, header_lines
from .layout import Layout
from .printer import latex, notation_macros
from .text import escape

TEMPLATES = Path(__file__).parent / "templates"
EQUATIONS = "equations"  # the sub-folder of tex/ that holds the equation files


def stem(family: Family, variant: Variant) -> str:
    """The equation file's name without folder or extension."""
    if not variant.fixed:
        return family.name
    return f"{family.name}-{variant.suffix().replace('_', '-')}"


def filename(family: Family, variant: Variant) -> str:
    """The equation file's path relative to tex/."""
    return f"{EQUATIONS}/{family.name}/{stem(family, variant)}.tex"


def natural_key(text: str) -> tuple:
    """Sort key with numbers compared as numbers (n3 < n10)."""
    return tuple(int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text))


def ordered_variants(family: Family) -> list[Variant]:
    """General form first, then the specialisations in natural order."""
    return sorted(family.variants, key=lambda v: (bool(v.fixed), natural_key(v.suffix())))


def _lhs(family: Family, variant: Variant) -> str:
    if family.lhs is not None:
        return latex(family.lhs)
    tex, macro = family.notation if family.declared_notation else (family.name, "")
    args = [a for a in family.free_args(variant) if not a.notation.parameter]
    shown = ",".join("\\" + a.notation.macro for a in args)
    if not macro:  # notation without a macro of its own: written out
        return tex
    return rf"\{macro}\left({shown}\right)"


def _condition(family: Family, variant: Variant) -> str:
    parts = []
    for k, v in variant.fixed:
        note = ARGUMENTS[k]
        value = next(a.default for a in family.args if a.name == k) if v == DEFAULT else v
        parts.append(rf"\{note.macro} = {latex(sp.sympify(value))}")
    return r",\ ".join(parts)


def equation(family: Family, variant: Variant, layout: Layout | None = None) -> dict:
    layout = layout or Layout()
    expr = variant.shown  # the compact display if there is one
    if isinstance(expr, sp.Equality):
        lhs, rhs = latex(expr.lhs), expr.rhs
    else:
        lhs, rhs = _lhs(family, variant), expr
    rows = layout.rows(lhs, rhs, _condition(family, variant))
    # several rows: an align, whose rows a page may break between (a split is one box)
    several = len(rows) > 1
    return {"label": family.label(variant), "rows": rows if several else [],
            "body": "" if several else Layout.body(rows),
            "description": _comment(family), "paper_ref": family.paper_ref}


def _comment(family) -> str:
    """What an equation file's header says the quantity is: its summary and definition."""
    out = family.summary.rstrip(".")
    return f"{out}; {family.defined_as.rstrip('.')}" if family.defined_as else out


def equation_families(registry: Registry):
    """The families with equation files (one per variant), by topic. Bundles of several
    outputs have none: their members have their own."""
    for families in registry.by_topic().values():
        for family in families:
            if not family.bundle:
                yield family


class LatexEmitter:
    """tex/: equations, macros, index, the demo and minimal manuscripts.

    Its parts (the equations of each topic, and the documents) can be emitted separately, in
    any order or process: each part's files depend on the IR alone."""

    name = "latex"
    root = "tex"

    def parts(self, inputs: EmitInputs) -> list[str]:
        topics = {f.topic: None for f in equation_families(inputs.registry)}
        return [f"equations:{t}" for t in topics] + ["documents"]

    def emit(self, inputs: EmitInputs, staging: Staging, part: str | None = None) -> None:
        staging.owned_dirs.add(self.root)
        for name in [part] if part is not None else self.parts(inputs):
            if name == "documents":
                emit_documents(inputs, staging, self.root)
            else:
                emit_equations(inputs.registry, name.split(":", 1)[1], staging, self.root)


EMITTER = LatexEmitter()


def emit_equations(registry: Registry, topic: str, staging: Staging, root: str = "tex") -> None:
    """One file per variant of the topic's families."""
    env = _environment()
    template = env.get_template("equation.tex.jinja")
    layout = Layout()
    for family in equation_families(registry):
        if family.topic != topic:
            continue
        for variant in ordered_variants(family):
            eq = equation(family, variant, layout)
            staging.add(f"{root}/{filename(family, variant)}", template.render(
                header=header_lines("derive/emit/latex/templates/equation.tex.jinja",
                                    [family.source]), eq=eq))


def emit_documents(inputs: EmitInputs, staging: Staging, root: str = "tex") -> None:
    """macros.tex, index.tex and the manuscripts: what lists the equations, not the equations."""
    registry = inputs.registry
    env = _environment()
    index = []
    topics: dict[str, list[dict]] = {}
    for family in equation_families(registry):
        entry = {"description": family.description, "paper_ref": family.paper_ref,
                 "files": [], "labels": []}
        for variant in ordered_variants(family):
            name = filename(family, variant)[:-4]
            index.append((name, family.label(variant), family.description))
            entry["files"].append(name)
            entry["labels"].append(family.label(variant))
        topics.setdefault(family.topic, []).append(entry)
    sources = sorted({f.source for f in registry.families.values()})
    staging.add(f"{root}/macros.tex", env.get_template("macros.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/macros.tex.jinja",
                            ["derive.core.symbols"]),
        macros=notation_macros()))
    staging.add(f"{root}/index.tex", env.get_template("index.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/index.tex.jinja", sources),
        files=index))
    _emit_manuscripts(env, staging, root, inputs, topics, index, sources)


def _environment():
    env = environment(TEMPLATES)
    env.filters["tex"] = escape
    return env


def _emit_manuscripts(env, staging: Staging, root: str, inputs: EmitInputs,
                      topics: dict[str, list[dict]], index: list, sources: list[str]) -> None:
    """tex/demo.tex (revtex4-2, everything) and tex/minimal.tex (article, one equation)."""
    if not index:
        return
    known = inputs.registry.topics
    ordered = [{"name": t, "title": known[t].title if t in known else t.capitalize(),
                "quantities": quantities} for t, quantities in topics.items()]
    staging.add(f"{root}/demo.tex", env.get_template("demo.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/demo.tex.jinja", sources),
        scene=inputs.scene, package=inputs.package, count=len(index), topics=ordered,
        title=inputs.title[:1].upper() + inputs.title[1:],
        errata=inputs.errata, figures=inputs.figures))
    by_stem = {Path(name).name: (name, label) for name, label, _ in index}
    name, label = by_stem.get(inputs.example, (index[0][0], index[0][1]))
    staging.add(f"{root}/minimal.tex", env.get_template("minimal.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/minimal.tex.jinja", sources),
        label=label, name=name))
