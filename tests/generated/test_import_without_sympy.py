"""The generated package runs with NumPy only: SymPy, mpmath and jinja2 made unimportable."""

from __future__ import annotations

import subprocess
import sys

from tests.conftest import REPO

SCRIPT = r"""
import sys
class Block:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("sympy", "mpmath", "jinja2", "derive"):
            raise ImportError(f"{name} is blocked in this test")
        return None
sys.meta_path.insert(0, Block())
import numpy as np
import vmelastic as vm
x = np.linspace(-0.3, 0.3, 5)
results = [
    vm.perimeter(x, 0.2), vm.perimeter(x, 0.2, n=9, phi=0.1), vm.area(x, 0.9),
    vm.energy(x, 0.1, 3.6, 2.0, 0.95), vm.ground_state_size(np.array([3.0, 4.0]), 1.0),
    vm.ground_state_deficit(3.0, 1.0, n=5), vm.isoperimetric_quotient(7), vm.polygon_area(1.0, 6),
]
assert all(np.all(np.isfinite(r)) for r in results)
assert "sympy" not in sys.modules and "mpmath" not in sys.modules
print("ok", len(results))
"""


def test_generated_package_imports_and_runs_without_sympy():
    proc = subprocess.run([sys.executable, "-c", SCRIPT], cwd=REPO / "generated",
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "ok 8"


def test_generated_sources_never_mention_sympy_imports():
    for path in (REPO / "generated" / "vmelastic").glob("*.py"):
        text = path.read_text()
        assert "import sympy" not in text and "from sympy" not in text, path


def test_the_generated_folder_builds_a_wheel_that_needs_numpy_only(tmp_path):
    """`pip install ./generated`: the folder is a project of its own; its wheel holds the
    package and py.typed, requires NumPy alone, and runs with SymPy blocked."""
    import email
    import shutil
    import zipfile

    # a copy: setuptools writes its build/ and egg-info beside the project it builds
    project = tmp_path / "generated"
    shutil.copytree(REPO / "generated", project,
                    ignore=shutil.ignore_patterns("__pycache__", "*.egg-info", "build"))
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                           "--no-build-isolation", "--wheel-dir", str(tmp_path / "wheel"),
                           str(project)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    (wheel,) = (tmp_path / "wheel").glob("vmelastic-*.whl")
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        (meta,) = [n for n in names if n.endswith(".dist-info/METADATA")]
        metadata = email.message_from_bytes(archive.read(meta))
        archive.extractall(tmp_path / "site")
    modules = {p.name for p in (REPO / "generated" / "vmelastic").glob("*.py")}
    assert {f"vmelastic/{m}" for m in modules} | {"vmelastic/py.typed"} <= names
    required = [r for r in metadata.get_all("Requires-Dist") if "extra ==" not in r]
    assert [r.split(">")[0].strip() for r in required] == ["numpy"]
    run = subprocess.run([sys.executable, "-c", SCRIPT], cwd=tmp_path / "site",
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "ok 8"


def test_every_public_function_is_typed():
    """ArrayLike (or int for n, order) in, float | ndarray out: hints a type checker reads
    (py.typed marks the package as typed)."""
    import inspect
    import typing

    import vmelastic as vm

    assert (REPO / "generated" / "vmelastic" / "py.typed").is_file()
    for name in vm.__all__:
        fn = getattr(vm, name)
        if not inspect.isfunction(fn):
            continue
        hints = typing.get_type_hints(fn)
        params = inspect.signature(fn).parameters
        assert set(params) <= set(hints) and "return" in hints, name
        assert "ndarray" in str(hints["return"]), (name, hints["return"])
