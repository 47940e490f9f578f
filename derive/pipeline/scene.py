"""Scenes: what one figure or one use needs, and nothing else.

A scene is a small TOML file in ``derive/scenes/``::

    description = "Fig. 2 A: bulk modulus against compression, hexagons"
    quantities = ["bulk_modulus", "critical_strain"]   # or "all"
    sides = [6]                    # explicit n to emit closed forms for; or "paper"
    symbolic = false               # also emit the symbolic-n (general) forms
    orientations = ["default"]     # "default" (main-text phi = pi/2) and/or "free" (phi argument)
    series_orders = [1]            # curvature series orders; or "paper"
    outputs = ["python", "latex"]  # any of "python", "latex", "errata"
    package = "vmelastic"          # name of the generated Python package
    compiled = ["bulk_modulus"]    # numba loops for these (vmelastic.compiled); or true: all
                                   # the scene's quantities declared compiled
    figures = ["figures/fig2A.pdf"]  # figures (repository paths) the demo manuscript shows
    example = "bulk_modulus-n6"    # the equation file tex/minimal.tex shows (default: first)

The registry's dependency graph pulls in what the quantities need; the scene's choices become
a :class:`~derive.core.registry.Selection` that the registry intersects with each quantity's
declared variant axes, so a scene derives only what it emits. Physics never sees the scene.
"""

from __future__ import annotations

import difflib
import importlib.util
import keyword
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

from ..core import registry
from ..core.registry import ORIENTATIONS, Selection
from ..emit import output_kinds

REPO = Path(__file__).resolve().parent.parent.parent
SCENES_DIR = REPO / "derive" / "scenes"
#: a scene's outputs unless it names them (any registered output kind may be named)
OUTPUTS = ("python", "latex", "errata")


class SceneError(ValueError):
    """A scene that cannot be derived: names the file, the key and the problem."""


@dataclass(frozen=True)
class Scene:
    name: str
    description: str = ""
    quantities: tuple[str, ...] | None = None  # None: every registered quantity
    sides: tuple[int, ...] | None = None  # None: each topic's paper set
    symbolic: bool = True
    orientations: tuple[str, ...] = ORIENTATIONS
    series_orders: tuple[int, ...] | None = None
    outputs: tuple[str, ...] = OUTPUTS
    package: str = "vmelastic"
    #: families that also get a compiled (numba) kernel, in vmelastic.compiled
    compiled: tuple[str, ...] = ()
    #: figures shown in the demo manuscript tex/demo.tex, as paths in the repository
    figures: tuple[str, ...] = ()
    #: the equation file (stem) the minimal manuscript shows; "" for the first one
    example: str = ""
    path: str = ""

    def selection(self) -> Selection:
        """What the registry builds: the scene's variant choices."""
        return Selection(sides=self.sides, symbolic=self.symbolic,
                         orientations=self.orientations, series_orders=self.series_orders)

    def default_out(self) -> Path:
        """Where the scene's outputs go unless told: the repository for the paper scene,
        build/scenes/<name> for the others."""
        return REPO if self.name == "paper" else REPO / "build" / "scenes" / self.name

    def fingerprint(self) -> dict:
        """What a derivation depends on (not the description or the file's location)."""
        out = asdict(self)
        for key in ("name", "description", "path", "outputs", "package", "quantities",
                    "compiled", "figures", "example"):
            out.pop(key)
        return out


PAPER = Scene(name="paper", description="everything, as committed in generated/ and tex/")
# --- loading -----------------------------------------------------------------------------

_KEYS = {"description", "quantities", "sides", "symbolic", "orientations", "series_orders",
         "outputs", "package", "compiled", "figures", "example"}


def available() -> dict[str, Path]:
    return {p.stem: p for p in sorted(SCENES_DIR.glob("*.toml"))}


def load(name_or_path: str) -> Scene:
    """A scene by name (from derive/scenes/) or by path to a TOML file."""
    path = Path(name_or_path)
    if path.suffix != ".toml":
        known = available()
        if name_or_path not in known:
            raise SceneError(f"unknown scene {name_or_path!r}; available scenes: "
                             f"{', '.join(known)}")
        path = known[name_or_path]
    if path.is_dir():
        raise SceneError(f"{path}: is a directory, not a scene file")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise SceneError(f"{path}: no such scene file") from None
    except UnicodeDecodeError as err:
        raise SceneError(f"{path}: not UTF-8 text (byte {err.start}): not a scene file") \
            from None
    except OSError as err:
        raise SceneError(f"{path}: cannot be read: {err.strerror}") from None
    except tomllib.TOMLDecodeError as err:
        raise SceneError(f"{path}: not valid TOML: {err}") from None
    return parse(data, path)


def _fail(path: Path, key: str, problem: str) -> SceneError:
    return SceneError(f"{path}: key {key!r}: {problem}")


def _suggest(word: str, choices) -> str:
    """ " (did you mean 'x'?)" for the closest of ``choices`` (difflib), or ""."""
    close = difflib.get_close_matches(word, sorted(choices), n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _unknown_quantity(q: str, names) -> str | None:
    if q in names:
        return None
    return (f"unknown quantity {q!r}{_suggest(q, names)}; python -m derive --list names "
            f"all {len(names)}")


#: the largest explicit n and series order a scene may ask for: a closed form costs more
#: with n and a series with its order (measured on a loaded 2-core machine: bulk_modulus at
#: n = 24 in 57 s, area_element to order 8 in 14 s; n = 10^6 or order 60 ran for minutes
#: without an end in sight); the symbolic-n forms serve every n
MAX_SIDES = 24
MAX_SERIES_ORDER = 8


def _package_problem(package: str) -> str | None:
    """Why ``package`` cannot be the generated package's name: not an identifier, a
    keyword, or a module that Python would import instead of it (the standard library, an
    installed package, a folder of the repository)."""
    if not package.isidentifier() or keyword.iskeyword(package):
        return f"{package!r} is not a valid Python package name"
    if package in sys.stdlib_module_names or package in sys.builtin_module_names:
        return (f"{package!r} is a module of Python's standard library: `import {package}` "
                "would not import the generated package")
    if package == "vmelastic":
        return None
    try:
        found = importlib.util.find_spec(package)
    except (ImportError, ValueError):
        found = None
    if found is not None:
        where = found.origin or ", ".join(found.submodule_search_locations or ()) or "?"
        return (f"{package!r} is already importable here ({where}): `import {package}` "
                "could import that instead of the generated package; choose another name")
    return None


def _list_of(path, data, key, kind, check=None, allow_paper=False, allow_all=False):
    if key not in data:
        return None
    value = data[key]
    if (allow_paper and value == "paper") or (allow_all and value == "all"):
        return None
    if not isinstance(value, list) or not all(isinstance(v, kind) and not isinstance(v, bool)
                                              for v in value):
        also = ' or "paper"' if allow_paper else (' or "all"' if allow_all else "")
        raise _fail(path, key, f"must be a list of {kind.__name__}{also}; got {value!r}")
    for v in value:
        if check is not None:
            problem = check(v)
            if problem:
                raise _fail(path, key, problem)
    return tuple(sorted(set(value))) if kind is int else tuple(dict.fromkeys(value))


def _figure_problem(figure: str) -> str | None:
    """Why a figure path cannot be used (outside the repository, or not drawn), or None."""
    target = (REPO / figure).resolve()
    if not target.is_relative_to(REPO) or Path(figure).is_absolute():
        return f"figure {figure!r} lies outside the repository; figures are repository paths"
    if not target.is_file():
        return f"no figure {figure!r} in the repository (draw it with `make figures`)"
    return None


def parse(data: dict, path: Path) -> Scene:
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise _fail(path, unknown[0], f"unknown key{_suggest(unknown[0], _KEYS)}; allowed "
                    f"keys: {', '.join(sorted(_KEYS))}")
    names = registry.declarations()
    quantities = _list_of(path, data, "quantities", str, allow_all=True,
                          check=lambda q: _unknown_quantity(q, names))
    if quantities is not None:
        try:
            registry.closure(quantities)
        except (KeyError, ValueError) as err:
            raise _fail(path, "quantities", str(err).strip("'\"")) from None
    wanted = set(registry.closure(quantities)) if quantities is not None else set(names)
    if data.get("compiled") is True:
        compiled = tuple(q for q in sorted(wanted) if names[q].compiled)
    elif data.get("compiled") is False:
        compiled = ()
    else:
        compiled = _list_of(path, data, "compiled", str,
                            check=lambda q: _unknown_quantity(q, names)) or ()
    missing = [q for q in compiled if q not in wanted]
    if missing:
        raise _fail(path, "compiled", f"{missing[0]!r} is not among the scene's quantities")
    plain = [q for q in compiled if not names[q].compiled]
    if plain:
        able = sorted(q for q in wanted if names[q].compiled)
        raise _fail(path, "compiled", f"{plain[0]!r} has no compiled kernel (only quantities "
                    "declared compiled do); of the scene's quantities: "
                    f"{', '.join(able) or 'none'}")
    sides_ = _list_of(path, data, "sides", int, allow_paper=True,
                      check=lambda k: f"n = {k} < 3: a polygon has n >= 3" if k < 3 else
                      f"n = {k} > {MAX_SIDES}: explicit closed forms are derived up to "
                      f"n = {MAX_SIDES} (symbolic = true gives the form for every n)"
                      if k > MAX_SIDES else None)
    orders_ = _list_of(path, data, "series_orders", int, allow_paper=True,
                       check=lambda k: f"order {k} < 1" if k < 1 else
                       f"order {k} > {MAX_SERIES_ORDER}: series are derived up to order "
                       f"{MAX_SERIES_ORDER} (omit the order for the exact form)"
                       if k > MAX_SERIES_ORDER else None)
    orientations = _list_of(path, data, "orientations", str,
                            check=lambda o: None if o in ORIENTATIONS else
                            f"unknown orientation {o!r}; allowed: {', '.join(ORIENTATIONS)}")
    outputs = _list_of(path, data, "outputs", str,
                       check=lambda o: None if o in output_kinds() else
                       f"unknown output {o!r}; allowed: {', '.join(output_kinds())}")
    figures = _list_of(path, data, "figures", str, check=_figure_problem) or ()
    for key, kind in (("symbolic", bool), ("description", str), ("package", str),
                      ("example", str)):
        if key in data and not isinstance(data[key], kind):
            raise _fail(path, key, f"must be a {kind.__name__}; got {data[key]!r}")
    package = data.get("package", "vmelastic")
    problem = _package_problem(package)
    if problem:
        raise _fail(path, "package", problem)
    if orientations is not None and not orientations:
        raise _fail(path, "orientations", "must name at least one orientation")
    for key, value in (("quantities", quantities), ("outputs", outputs), ("sides", sides_),
                       ("series_orders", orders_)):
        if value is not None and not value:
            raise _fail(path, key, "is empty: name at least one (or leave the key out)")
    return Scene(
        name=path.stem, description=data.get("description", ""), quantities=quantities,
        sides=sides_, symbolic=data.get("symbolic", True),
        orientations=orientations if orientations is not None else ORIENTATIONS,
        series_orders=orders_, outputs=outputs if outputs is not None else OUTPUTS,
        package=package, compiled=compiled, figures=figures,
        example=data.get("example", ""), path=str(path))
