"""Plain text (descriptions, paper references, errata notes) made safe for LaTeX."""

from __future__ import annotations

import re

_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
            "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
            "^": r"\textasciicircum{}", "<": r"\textless{}", ">": r"\textgreater{}",
            "|": r"\textbar{}"}
_PATTERN = re.compile("|".join(re.escape(k) for k in _SPECIAL))


def escape(text: str) -> str:
    """``text`` typeset verbatim in a LaTeX paragraph (every special character escaped)."""
    return _PATTERN.sub(lambda m: _SPECIAL[m.group(0)], str(text))
