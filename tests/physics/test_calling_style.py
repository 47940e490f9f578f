"""One calling style across the package, checked from the declarations: the arguments in one
order, one name for one idea, and names that say what the function returns."""

from __future__ import annotations

import re

import pytest

from derive.core.ir import argument
from derive.core.registry import declarations, quantity
from derive.core.symbols import ARGUMENTS

DECLARATIONS = declarations()
ORDER = list(ARGUMENTS)


@pytest.mark.parametrize("name", sorted(DECLARATIONS))
def test_every_quantity_takes_its_arguments_in_the_symbol_tables_order(name):
    args = [a.name for a in DECLARATIONS[name].args]
    assert args == sorted(args, key=ORDER.index), (
        f"{name}{tuple(args)}: the arguments must come in the order of "
        "derive.core.symbols.ARGUMENTS")


def test_the_parameters_that_select_a_form_come_after_the_real_arguments():
    # the order itself puts n, phi and the series and moment orders last
    selecting = [k for k, x in ARGUMENTS.items() if x.parameter or x.domain.integer]
    assert ORDER[-len(selecting):] == selecting


def _strip(tex: str) -> str:
    return tex[1:-1] if tex.startswith("|") and tex.endswith("|") else tex


def _misnamed(arguments) -> list[tuple[str, str]]:
    """(name, base) of each argument written with another one's symbol (|eps|, ell_0, K_G A)
    whose name does not start with that argument's."""
    out = []
    for name, x in arguments.items():
        stripped = _strip(x.latex)
        for base, y in arguments.items():
            if x.latex == y.latex:  # itself; the orders of series and of moments are both m
                continue
            derived = stripped == y.latex or (
                stripped.startswith(y.latex) and len(stripped) > len(y.latex)
                and not stripped[len(y.latex)].isalpha())
            if derived and not name.startswith(base):
                out.append((name, base))
    return out


def test_an_argument_written_with_another_ones_symbol_is_named_after_it():
    """|eps| is eps_abs, ell_0 is ell0, K_G A is curvature_area: who knows one name finds the
    other."""
    assert _misnamed(ARGUMENTS) == []
    # the strain's magnitude under another name is caught
    renamed = {("strain" if k == "eps_abs" else k): v for k, v in ARGUMENTS.items()}
    assert _misnamed(renamed) == [("strain", "eps")]
    assert "strain" not in ARGUMENTS  # one name per idea: eps, and eps_abs for |eps|


def test_names_say_what_is_returned():
    shifts = [n for n in DECLARATIONS if n.endswith("_shift")]
    indices = [n for n in DECLARATIONS if n.endswith("shape_index")]
    assert "sphere_critical_shift" in shifts and "printed_pentagon_shape_index" in indices
    for name in shifts:
        assert DECLARATIONS[name].description.lower().startswith("shift"), name
    for name in indices:
        assert "shape index" in DECLARATIONS[name].description.lower(), name
        assert not DECLARATIONS[name].description.lower().startswith("shift"), name


def test_an_independent_argument_is_a_symbol_table_argument_the_quantity_does_not_take():
    jump = DECLARATIONS["bulk_modulus_jump"]
    assert jump.independent_of == ("s0", "ell")
    assert not set(jump.independent_of) & {a.name for a in jump.args}
    with pytest.raises(TypeError, match="independent_of names 'r', which is one of its"):
        quantity("a_test_quantity_never_registered", topic="elasticity",
                 args=(argument("r"),), description="x", paper_ref="x",
                 independent_of=("r",))(lambda: 0)
    with pytest.raises(TypeError, match=re.escape("'strain', which is not an argument")):
        quantity("a_test_quantity_never_registered", topic="elasticity",
                 args=(argument("r"),), description="x", paper_ref="x",
                 independent_of=("strain",))(lambda: 0)
    assert "a_test_quantity_never_registered" not in declarations()


#: the quantities measured in each unit (the Conventions page): a modulus or a stress is an
#: energy per area, an energy coefficient of the tilt an energy, a length or a tilt angle its own
UNIT_OF = {"stress": re.compile(r"modulus|stress|asymmetry|jump"),
           "energy": re.compile(r"energy|landau_(alpha|beta|gamma|cubic|quintic)"),
           "length": re.compile(r"perimeter|ground_state_size|^edge_length$"),
           "angle": re.compile(r"tilt|shear_axis|arc_angle$")}


@pytest.mark.parametrize("name", sorted(DECLARATIONS))
def test_every_summary_is_words_and_states_its_units(name):
    decl = DECLARATIONS[name]
    assert decl.description and not decl.description.endswith(".")
    assert not re.search(r"\^|=|\bd\w*/d|sqrt\(", decl.description), decl.description
    expected = next((u for u, pattern in UNIT_OF.items() if pattern.search(name)), None)
    if expected is None:
        return
    assert decl.units is not None and decl.units.startswith(expected), (name, decl.units)
    # the paper's bulk modulus (and what is in its convention) is per reference area; every
    # other modulus, per current area (the Conventions page)
    paper = name in {"bulk_modulus", "bulk_modulus_jump", "bulk_modulus_asymmetry",
                     "landau_bulk_modulus"}
    if expected == "stress":
        assert decl.units == ("stress per reference area" if paper else "stress"), name


def _declare(name, description, units=None):
    quantity(name, topic="geometry", args=(argument("r"),), description=description,
             paper_ref="x", units=units)(lambda: 0)


@pytest.mark.parametrize("description,units,words", [
    ("Bulk modulus K(eps) = d^2E/d eps^2", "stress", "formula"),
    ("The jump, r s0*^2/2", None, "formula"),
    ("A bulk modulus.", None, "full stop"),
    ("A bulk modulus of a very particular kind that needs many words to say it", "stress",
     "characters"),
    ("A bulk modulus", "pascal", "units"),
])
def test_a_summary_that_is_a_formula_or_too_long_is_refused(description, units, words):
    from derive.core.registry import DeclarationError

    with pytest.raises(DeclarationError, match=words):
        _declare("toy_refused_summary", description, units)
