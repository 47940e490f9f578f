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


@quantity("printed_pentagon_shift", notation=(r"s_0^{\mathrm{printed}}", "vmprintedshift"),
          topic="printed", args=(argument("cells"),),
          description=f"The paper's {eq('pentagon_shift')} for pentagons on a sphere of N "
          "cells, AS PRINTED (its shift is four times the first-order result: see ERRATA.md)",
          paper_ref=paper.PENTAGON_SHIFT.where,
          notes="For comparison only; use sphere_critical_shape_index for the derived value.")
def printed_pentagon_shift():
    return paper.PENTAGON_SHIFT.expr.subs(paper.PENTAGON_SYMBOL, cells)
