"""derive: the vertex model's mean-field theory, derived with SymPy and emitted.

The stages, one folder each, data flowing one way:

1. ``physics/`` derives each quantity from first definitions; one declaration per quantity.
2. ``core/`` holds the symbols and domains, the registry that turns declarations into the
   intermediate representation (``core/ir.py``: families of variants), numerical forms and
   decision procedures.
3. ``paper/`` holds the paper's expressions exactly as printed and the comparisons that
   decide them against the derivation and the independent references (``reference/``).
4. ``emit/<backend>/`` turns the IR into files: NumPy (``python``), numba, LaTeX, errata.
5. ``pipeline/`` reads a scene, derives what it needs (with a content cache) and writes the
   emitted tree whole or not at all.
"""
