"""LaTeX emitter: one equation file per variant and one macros file for the notation.

``tex/<family>.tex`` holds the general form (label ``eq:vm:<family>``), and
``tex/<family>-<variant>.tex`` each specialisation (label ``eq:vm:<family>:<variant>``), so a
manuscript can ``\\input`` any single equation. ``tex/macros.tex`` defines the notation with
``\\providecommand``: define a macro before ``\\input{tex/macros}`` to restyle it.
"""

from __future__ import annotations

import os
from pathlib import Path

import sympy as sp

from ...registry import DEFAULT, Family, Registry, Variant
from ...scene import PAPER, REPO, Scene
from ...symbols import ARGUMENTS, QUANTITY_NOTATION
from ..staging import Staging, environment, header_lines
from .layout import Layout
from .printer import latex, notation_macros
from .text import escape

TEMPLATES = Path(__file__).parent / "templates"
TOPIC_TITLES = {"geometry": "Geometry of the deformed polygon",
                "energy": "Energy and ground state",
                "elasticity": "Nonlinear elasticity and the rigidity transition",
                "curvature": "Curvature",
                "printed": "Expressions as printed in the paper"}
TOPIC_ORDER = ("geometry", "energy", "elasticity", "curvature", "printed")
# the equation of the minimal example, if the scene has it (else its first equation)
MINIMAL = ("bulk_modulus", "n6")


def label(family: Family, variant: Variant) -> str:
    if not variant.fixed:
        return f"eq:vm:{family.name}"
    return f"eq:vm:{family.name}:{variant.suffix()}"


def filename(family: Family, variant: Variant) -> str:
    if not variant.fixed:
        return f"{family.name}.tex"
    return f"{family.name}-{variant.suffix().replace('_', '-')}.tex"


def _lhs(family: Family, variant: Variant) -> str:
    if family.lhs is not None:
        return latex(family.lhs)
    tex, macro = QUANTITY_NOTATION.get(family.name, (family.name, ""))
    args = [a for a in family.free_args(variant) if a.name not in ("n", "phi")]
    shown = ",".join("\\" + a.notation.macro for a in args)
    if not macro:  # notation without a macro of its own (1 - ell): write it out
        return tex
    return rf"\{macro}\left({shown}\right)"


def _condition(family: Family, variant: Variant) -> str:
    parts = []
    for k, v in variant.fixed:
        note = ARGUMENTS[k]
        value = next(a.default for a in family.args if a.name == k) if v == DEFAULT else v
        parts.append(rf"\{note.macro} = {latex(sp.sympify(value))}")
    return r",\ ".join(parts)


def shown(variant: Variant) -> sp.Expr:
    """The expression an equation file typesets: the compact display if there is one."""
    return variant.display if variant.display is not None else variant.expr


def equation(family: Family, variant: Variant, layout: Layout | None = None) -> dict:
    layout = layout or Layout()
    expr = shown(variant)
    if isinstance(expr, sp.Equality):
        lhs, rhs = latex(expr.lhs), expr.rhs
    else:
        lhs, rhs = _lhs(family, variant), expr
    body = layout.equation(lhs, rhs, _condition(family, variant))
    return {"label": label(family, variant), "body": body, "description": family.description,
            "paper_ref": family.paper_ref}


def equation_families(registry: Registry):
    """The families with equation files (one per variant), in registry order. Families that
    bundle several outputs for speed (perimeter_with_derivatives) have none: their members
    have their own."""
    for family in registry.families.values():
        if not any(isinstance(v.expr, sp.Tuple) for v in family.variants):
            yield family


def emit(registry: Registry, staging: Staging, root: str = "tex",
         scene: Scene | None = None) -> None:
    env = environment(TEMPLATES)
    env.filters["tex"] = escape
    staging.owned_dirs.add(root)
    template = env.get_template("equation.tex.jinja")
    index = []
    topics: dict[str, list[dict]] = {}
    layout = Layout()
    for family in equation_families(registry):
        entry = {"description": family.description, "paper_ref": family.paper_ref,
                 "files": [], "labels": []}
        for variant in family.variants:
            eq = equation(family, variant, layout)
            name = filename(family, variant)
            staging.add(f"{root}/{name}", template.render(
                header=header_lines("derive/emit/latex/templates/equation.tex.jinja",
                                    [family.source]), eq=eq))
            index.append((name, eq["label"], eq["description"]))
            entry["files"].append(name[:-4])
            entry["labels"].append(eq["label"])
        topics.setdefault(family.topic, []).append(entry)
    sources = sorted({f.source for f in registry.families.values()})
    staging.add(f"{root}/macros.tex", env.get_template("macros.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/macros.tex.jinja", ["derive.symbols"]),
        macros=notation_macros()))
    staging.add(f"{root}/index.tex", env.get_template("index.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/index.tex.jinja", sources),
        files=sorted(index)))
    _emit_manuscripts(env, staging, root, scene, topics, index, sources)


def _emit_manuscripts(env, staging: Staging, root: str, scene: Scene | None,
                      topics: dict[str, list[dict]], index: list, sources: list[str]) -> None:
    """tex/demo.tex (revtex4-2, everything) and tex/minimal.tex (article, one equation)."""
    if not index:
        return
    scene = scene if scene is not None else PAPER
    out_tex = scene.default_out() / root
    figures = []
    for path in scene.figures:
        stem = Path(path).stem
        figures.append({"path": Path(os.path.relpath(REPO / path, out_tex)).as_posix(),
                        "stem": stem})
    ordered = [{"name": t, "title": TOPIC_TITLES.get(t, t.capitalize()),
                "quantities": topics[t]} for t in TOPIC_ORDER if t in topics]
    ordered += [{"name": t, "title": t.capitalize(), "quantities": q}
                for t, q in sorted(topics.items()) if t not in TOPIC_ORDER]
    errata = "errata" in scene.outputs
    staging.add(f"{root}/demo.tex", env.get_template("demo.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/demo.tex.jinja", sources),
        scene=scene.name, package=scene.package,
        count=len(index), topics=ordered, errata=errata, figures=figures))
    by_label = {label: name for name, label, _ in index}
    want = f"eq:vm:{MINIMAL[0]}:{MINIMAL[1]}"
    label = want if want in by_label else index[0][1]
    staging.add(f"{root}/minimal.tex", env.get_template("minimal.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/minimal.tex.jinja", sources),
        label=label, name=by_label[label][:-4]))
