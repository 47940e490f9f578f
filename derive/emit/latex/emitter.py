"""LaTeX emitter: one equation file per variant and one macros file for the notation.

``tex/<family>.tex`` holds the general form (label ``eq:vm:<family>``), and
``tex/<family>-<variant>.tex`` each specialisation (label ``eq:vm:<family>:<variant>``), so a
manuscript can ``\\input`` any single equation. ``tex/macros.tex`` defines the notation with
``\\providecommand``: define a macro before ``\\input{tex/macros}`` to restyle it.
"""

from __future__ import annotations

from pathlib import Path

import sympy as sp

from ...registry import DEFAULT, Family, Registry, Variant
from ...symbols import ARGUMENTS, QUANTITY_NOTATION
from ..staging import Staging, environment, header_lines
from .printer import latex

TEMPLATES = Path(__file__).parent / "templates"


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


def equation(family: Family, variant: Variant) -> dict:
    expr = variant.expr
    if isinstance(expr, sp.Equality):
        body = rf"{latex(expr.lhs)} = {latex(expr.rhs)}"
    else:
        shown = variant.display if variant.display is not None else variant.expr
        rhs = latex(shown)
        body = rf"{_lhs(family, variant)} = {rhs}"
    return {"label": label(family, variant), "body": body,
            "condition": _condition(family, variant), "description": family.description,
            "paper_ref": family.paper_ref}


def emit(registry: Registry, staging: Staging, root: str = "tex") -> None:
    env = environment(TEMPLATES)
    staging.owned_dirs.add(root)
    template = env.get_template("equation.tex.jinja")
    index = []
    for family in registry.families.values():
        if any(isinstance(v.expr, sp.Tuple) for v in family.variants):
            continue  # several outputs bundled for speed: their equations are emitted singly
        for variant in family.variants:
            eq = equation(family, variant)
            name = filename(family, variant)
            staging.add(f"{root}/{name}", template.render(
                header=header_lines("derive/emit/latex/templates/equation.tex.jinja",
                                    [family.source]), eq=eq))
            index.append((name, eq["label"], eq["description"]))
    macros = [(x.macro, x.latex, x.description) for x in ARGUMENTS.values()]
    seen = {m for m, _, _ in macros}
    for name, (tex, macro) in QUANTITY_NOTATION.items():
        if macro and macro not in seen:
            macros.append((macro, tex, name.replace("_", " ")))
            seen.add(macro)
    staging.add(f"{root}/macros.tex", env.get_template("macros.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/macros.tex.jinja", ["derive.symbols"]),
        macros=macros))
    staging.add(f"{root}/index.tex", env.get_template("index.tex.jinja").render(
        header=header_lines("derive/emit/latex/templates/index.tex.jinja",
                            [f.source for f in registry.families.values()]),
        files=sorted(index)))
