"""Annotated public signatures of the mathematics, so that mypy checks what calls them.

Every function in the ``__all__`` of a module of :mod:`geolab.checks`, :mod:`geolab.splines`
and :mod:`geolab.meshes`, and every public method and property of a class there (with
``__init__`` and ``__call__``), annotates all its parameters and its return. mypy itself
(``python3 course.py lint``, configured in pyproject.toml) checks that the annotations are
right; this test checks that none is missing, read with :func:`inspect.signature` (the
annotations stay unevaluated strings, so names imported under ``if TYPE_CHECKING:`` are fine).
"""

import importlib
import inspect
import pkgutil
import types
from pathlib import Path

import pytest

import geolab

#: The packages of the mathematics whose public signatures must be annotated.
PACKAGES = ("geolab.checks", "geolab.splines", "geolab.meshes")

#: Methods checked besides the public ones.
DUNDERS = ("__init__", "__call__")


def _modules():
    for package_name in PACKAGES:
        package = importlib.import_module(package_name)
        yield package
        for info in pkgutil.walk_packages(package.__path__, package_name + "."):
            yield importlib.import_module(info.name)


def _missing_in(func, where):
    """The parameters (and ``return``) of ``func`` that have no annotation, as messages."""
    try:
        signature = inspect.signature(func)
    except (TypeError, ValueError):  # a builtin without a signature: not ours
        return []
    missing = [f"{where}: parameter {name!r}" for name, param in signature.parameters.items()
               if param.annotation is inspect.Parameter.empty and name not in ("self", "cls")]
    if signature.return_annotation is inspect.Signature.empty:
        missing.append(f"{where}: return")
    return missing


def _is_ours(obj, module):
    return getattr(obj, "__module__", None) == module.__name__


def _missing_in_class(cls, where):
    missing = []
    for klass in cls.__mro__:
        if not (klass.__module__ or "").startswith("geolab"):
            continue
        for name, member in vars(klass).items():
            if name.startswith("_") and name not in DUNDERS:
                continue
            label = f"{where}.{name}" if klass is cls else f"{where}.{name} (from {klass.__name__})"
            if isinstance(member, property):
                missing += _missing_in(member.fget, label)
            elif isinstance(member, (staticmethod, classmethod)):
                missing += _missing_in(member.__func__, label)
            elif isinstance(member, types.FunctionType):
                missing += _missing_in(member, label)
    return missing


def missing_annotations(module):
    """Every missing annotation of the public functions and classes of ``module``."""
    missing = []
    for name in getattr(module, "__all__", ()):
        obj = getattr(module, name)
        if not _is_ours(obj, module):
            continue  # a re-export: checked in the module defining it
        where = f"{module.__name__}.{name}"
        if inspect.isclass(obj):
            missing += _missing_in_class(obj, where)
        elif callable(obj):
            missing += _missing_in(obj, where)
    return missing


MODULES = list(dict.fromkeys(_modules()))


def test_the_modules_are_found():
    names = {module.__name__ for module in MODULES}
    assert {"geolab.checks", "geolab.splines.basis", "geolab.splines._curve",
            "geolab.meshes.connectivity", "geolab.meshes.editing"} <= names
    # and what they export is checked: functions, classes with their methods and properties
    checked = [name for module in MODULES for name in getattr(module, "__all__", ())
               if _is_ours(getattr(module, name), module) and callable(getattr(module, name))]
    assert {"basis_functions", "BSplineCurve", "Curve", "check_mesh"} <= set(checked)


@pytest.mark.parametrize("module", MODULES, ids=lambda m: m.__name__)
def test_public_signatures_are_annotated(module):
    missing = missing_annotations(module)
    assert not missing, "not annotated:\n" + "\n".join(missing)


def test_the_check_sees_a_missing_annotation():
    # a module with one unannotated parameter, one missing return, one bare method and one
    # bare property: each is reported, and the annotated ones are not
    fake = types.ModuleType("geolab._fake_typing_probe")
    source = '''
__all__ = ["good", "no_return", "no_param", "Shape", "helper_is_private"]

def good(x: int, *args: float, key: str = "a", **kw: object) -> int:
    return x

def no_return(x: int):
    return x

def no_param(x, y: int) -> int:
    return y

class Shape:
    def __init__(self, n: int) -> None:
        self.n = n

    def area(self, scale):
        return self.n * scale

    @property
    def size(self):
        return self.n

    @staticmethod
    def make(n: int) -> "Shape":
        return Shape(n)

    def _private(self, anything):
        return anything

helper_is_private = 3
'''
    exec(compile(source, "<probe>", "exec"), fake.__dict__)
    missing = missing_annotations(fake)
    assert sorted(missing) == sorted([
        "geolab._fake_typing_probe.no_return: return",
        "geolab._fake_typing_probe.no_param: parameter 'x'",
        "geolab._fake_typing_probe.Shape.area: parameter 'scale'",
        "geolab._fake_typing_probe.Shape.area: return",
        "geolab._fake_typing_probe.Shape.size: return",
    ])


def test_inherited_methods_are_checked_on_the_base():
    # Curve's methods are reported through the classes that inherit them, and BSplineCurve's
    # own annotations are seen: both are clean today
    assert missing_annotations(geolab.splines._curve) == []
    assert _missing_in_class(geolab.BSplineCurve, "BSplineCurve") == []


@pytest.mark.slow
def test_a_type_checker_sees_the_flat_names_and_their_annotations(tmp_path, monkeypatch):
    # The faces compute their __all__ from the modules' (hidden from type checkers by
    # ``if not TYPE_CHECKING``, so that mypy takes every public name instead of none): code
    # that uses ``geolab.X`` is checked against the annotations above.
    api = pytest.importorskip("mypy.api")
    root = Path(__file__).resolve().parents[1]
    probe = tmp_path / "probe.py"
    probe.write_text("import geolab\n"
                     "reveal_type(geolab.BSplineCurve)\n"
                     "reveal_type(geolab.loop_matrix)\n"
                     "reveal_type(geolab.check_mesh)\n"
                     "geolab.BSplineCurve([[0.0, 0.0], [1.0, 1.0]], 'one')\n", encoding="utf-8")
    monkeypatch.chdir(root)  # mypy finds geolab in the working directory
    out, err, _ = api.run([str(probe), "--config-file", str(root / "pyproject.toml"),
                           "--cache-dir", str(tmp_path / "cache"), "--no-error-summary"])
    lines = out.splitlines()
    revealed = [line for line in lines if "Revealed type" in line]
    assert len(revealed) == 3, out + err
    assert all('Revealed type is "def (' in line for line in revealed), out
    assert any('Argument 2 to "BSplineCurve" has incompatible type "str"; expected "int"' in line
               for line in lines), out
