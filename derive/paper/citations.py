"""Citations of the paper's equations, from the numbers TeX Live compiles its source to.

Every "eq. (N)" the package prints (paper references of the quantities, the errata, their
tables) is made here from ``equation_numbers`` (written by ``python -m derive.paper.numbering``
and checked against a fresh compile by tests/paper/test_numbering.py), never typed: a display is
named by what it states, and :func:`eq` gives its number. Each name also lists words that a
sentence citing it by number uses, so that a hand-written citation (README, docs, figures) can
be checked against the table too.
"""

from __future__ import annotations

from .equation_numbers import FIGURES, ROWS

#: name -> (line of the display's \begin in the source, the row's index in it, words a
#: sentence citing it uses: any one of them, case-insensitive)
NAMES: dict[str, tuple[int, int, tuple[str, ...]]] = {
    "isoperimetric": (67, 0, ("isoperimetric", "s0*", "s_0^*", "quotient")),
    "energy_rescaled": (91, 0, ("energy",)),
    "energy": (113, 0, ("energy", "area term", "cell area")),
    "perimeter": (118, 1, ("perimeter", "prefactor", "edge")),
    "minimised_energy": (130, 0, ("minimis", "min_theta", "min over", "tilt")),
    "stationarity": (134, 0, ("stationar", "minimis", "dp/d", "tilt")),
    "bulk_modulus": (142, 0, ("bulk modulus", "bulk", "K =", "a_cell", "K ")),
    "bulk_modulus_explicit": (157, 0, ("bulk modulus", "explicit", "K ")),
    "landau_expansion": (166, 0, ("landau", "quartic", "theta^4")),
    "landau_alpha": (170, 0, ("alpha", "landau")),
    "landau_beta": (170, 1, ("beta", "landau", "quartic")),
    "critical_strain": (178, 0, ("critical strain", "eps*", "epsilon_*")),
    "strain_expansion": (185, 2, ("harmonic", "expan", "strain")),
    "critical_shape_index": (211, 1, ("critical shape index", "s0crit", "alpha = 0")),
    "area_integral": (231, 0, ("area", "sqrt(det g)")),
    "metric_determinant": (240, 0, ("det g", "det(g)", "determinant")),
    "area_expansion": (260, 1, ("area expansion", "area")),
    "curved_area": (269, 0, ("area",)),
    "induced_strain": (278, 1, ("strain", "eps_r", "epsilon_r")),
    "shifted_critical_shape_index": (287, 0, ("critical shape index", "s0crit", "shift")),
    "pentagon_shift_radius": (300, 0, ("pentagon", "shift")),
    "pentagon_shift": (306, 0, ("pentagon", "sphere", "shift", "n cells")),
    "line_element": (329, 0, ("line element", "ds^2")),
    "geodesic_equation": (336, 0, ("geodesic",)),
    "differential_constraint": (341, 0, ("constraint",)),
    "riemann_definition": (346, 0, ("riemann",)),
    "christoffel_derivative": (350, 0, ("christoffel", "gamma")),
    "metric_second_derivative": (355, 0, ("second derivative", "d^2 g", "d_kl")),
    "metric_expansion": (359, 0, ("metric", "expansion")),
    "riemann_2d": (365, 0, ("riemann",)),
    "riemann_lowest_order": (370, 0, ("riemann",)),
    "ricci_lowest_order": (370, 1, ("ricci",)),
    "metric_2d": (377, 0, ("metric",)),
    "metric_2d_empty_row": (377, 1, ("empty row", "trailing")),
    "metric_determinant_appendix": (381, 0, ("det g", "det(g)", "determinant")),
}

_BY_KEY = {(row[0], row[1]): row for row in ROWS}


def number(name: str) -> int:
    """The number the compiled paper gives the display row ``name``."""
    if name not in NAMES:
        raise ValueError(f"name = {name!r} is no display of the paper; one of {sorted(NAMES)}")
    display, index, _ = NAMES[name]
    row = _BY_KEY.get((display, index))
    if row is None or not row[4]:
        raise ValueError(f"the display {name!r} (line {display}, row {index}) has no number")
    return row[4]


def eq(*names: str) -> str:
    """'eq. (N)' for one name, 'eqs. (N)-(M)' for consecutive ones, 'eqs. (N), (M)' else."""
    if not names:
        raise ValueError("eq() needs at least one display name")
    numbers = [number(name) for name in names]
    if len(numbers) == 1:
        return f"eq. ({numbers[0]})"
    if numbers == list(range(numbers[0], numbers[0] + len(numbers))):
        return f"eqs. ({numbers[0]})-({numbers[-1]})"
    return "eqs. " + ", ".join(f"({k})" for k in numbers)


def display_numbers(line: int) -> tuple[int, ...]:
    """The numbers of the display that begins at source line ``line`` (() where none)."""
    rows = [row for row in ROWS if row[0] == line]
    if not rows:
        raise ValueError(f"line = {line}: no display of the paper begins there")
    return tuple(row[4] for row in rows if row[4])


def figure_number(line: int) -> int:
    """The number of the figure that begins at source line ``line``."""
    for fig_line, _label, value in FIGURES:
        if fig_line == line:
            return value
    raise ValueError(f"line = {line}: no figure of the paper begins there")


def names_of(value: int) -> list[str]:
    """The names whose display row has number ``value``."""
    return [name for name, (display, index, _) in NAMES.items()
            if _BY_KEY.get((display, index), (0, 0, 0, "", 0))[4] == value]
