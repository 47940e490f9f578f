"""The paper's printed formulas that a figure plots beside the corrected ones.

They are emitted exactly as printed (from :mod:`derive.paper.printed`, the one place they are
transcribed) into ``vmelastic.printed``, labelled as such, so that Fig. 2 D can show the
printed curve from the generated package alone. ERRATA.md says why they are wrong.
"""

from __future__ import annotations

from ..core.ir import argument
from ..core.registry import quantity
from ..core.symbols import cells
from ..paper import printed as paper
from ..paper.citations import eq


@quantity("printed_pentagon_shape_index",
          notation=(r"s_0^{\mathrm{printed}}", "vmprintedcrit"),
          topic="printed", args=(argument("cells"),),
          description="Pentagons' critical shape index on a sphere of N cells, AS PRINTED",
          defined_as=f"By the paper's {eq('pentagon_shift')}, as printed: its shift is four "
          "times the first-order result (see ERRATA.md)",
          paper_ref=paper.PENTAGON_SHIFT.where,
          notes="For comparison only: a shape index (about 3.8), not the shift itself. The "
          "derived values: sphere_critical_shape_index (the paper's straight-edged model, "
          "corrected), sphere_critical_shift (its shift from s0*(5)) and "
          "sphere_geodesic_shape_index (the regular geodesic pentagon, which the vertex model "
          "on the sphere attains).")
def printed_pentagon_shape_index():
    return paper.PENTAGON_SHIFT.expr.subs(paper.PENTAGON_SYMBOL, cells)
