"""Packaging: a light ``import geolab``, the layering of imports, extras and pinned versions.

* ``import geolab`` (the mathematics) loads no plotting, widget, 3D, symbolic or sparse/spatial
  package: it is measured in a fresh interpreter, whose ``sys.modules`` tells the truth.
* Every module of the mathematics layer imports only the standard library, numpy, scipy and
  geolab's own mathematics (read from the source with ``ast``, imports inside functions too),
  so the three layers of the design (mathematics, presentation, course tooling) stay in order.
* pyproject.toml's core dependencies are numpy and scipy only; every package an extra names is
  pinned in constraints.txt (so a package added without regenerating it is noticed).
* A missing optional package fails with a message naming the extra to install.
"""

import ast
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from geolab import _headless, _optional

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "geolab"

#: Packages ``import geolab`` must not load (nor anything under them).
HEAVY = (
    "matplotlib",
    "pyvista",
    "vtk",
    "ipywidgets",
    "sympy",
    "scipy.sparse",
    "scipy.spatial",
    "nbformat",
    "nbclient",
    "IPython",
)

#: The presentation layer and the course tooling, one folder each: everything else in geolab/
#: (the validation layer ``checks``, the two halves ``splines`` and ``meshes``, the package's
#: face and its private helpers) is mathematics.
NOT_MATHEMATICS = ("viz", "grading")


def _is_presentation(module):
    return module in NOT_MATHEMATICS


#: What a mathematics module may import: numpy, scipy and the standard library.
ALLOWED_THIRD_PARTY = ("numpy", "scipy")

#: Imports that are allowed only inside a function (they are slow to import, or optional:
#: sympy for exact pieces, pymetis for the editor's nested dissection ordering).
LAZY_ONLY = {"scipy.sparse", "scipy.spatial", "sympy", "pymetis"}


def _modules_after(code):
    out = subprocess.run(
        [sys.executable, "-c", code + "; import sys, json; print(json.dumps(sorted(sys.modules)))"],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    return json.loads(out.stdout.splitlines()[-1])


def _loaded(modules, name):
    return [m for m in modules if m == name or m.startswith(name + ".")]


def test_import_geolab_is_light():
    modules = _modules_after("import geolab")
    assert "geolab" in modules and "numpy" in modules
    loaded = {name: _loaded(modules, name)[:3] for name in HEAVY if _loaded(modules, name)}
    assert not loaded, f"import geolab loaded {loaded}"


def test_the_lazy_imports_still_work():
    # the lazily imported packages load when the function that needs them runs
    modules = _modules_after(
        "import numpy as np, geolab; geolab.weld_vertices(np.eye(3), [[0, 1, 2]])"
    )
    assert _loaded(modules, "scipy.spatial") and _loaded(modules, "scipy.sparse")


# -- the layering, read from the source --------------------------------------------------------
def _mathematics_modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        if _is_presentation(parts[0]) or "__pycache__" in parts:
            continue
        yield path


def _imports(path, package=None):
    """(imported module, line, inside a function?) for every import in a module's source.

    An import under ``if TYPE_CHECKING:`` (for annotations only, never run) counts as inside a
    function: it loads nothing when the module is imported.
    """
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    if package is None:
        package = ".".join(("geolab",) + path.relative_to(PACKAGE).parent.parts)
    found = []

    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            nested = in_function or isinstance(
                child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)
            )
            if _is_type_checking(child):  # its body is never run; its else branch is
                visit(ast.Module(body=child.body, type_ignores=[]), True)
                visit(ast.Module(body=child.orelse, type_ignores=[]), in_function)
                continue
            if isinstance(child, ast.Import):
                found.extend((alias.name, child.lineno, in_function) for alias in child.names)
            elif isinstance(child, ast.ImportFrom):
                if child.level:  # relative: resolve against the module's package
                    base = package.split(".")[: len(package.split(".")) - child.level + 1]
                    name = ".".join(base + ([child.module] if child.module else []))
                else:
                    name = child.module
                found.append((name, child.lineno, in_function))
                found.extend(
                    (f"{name}.{alias.name}", child.lineno, in_function)
                    for alias in child.names
                    if f"{name}.{alias.name}" in LAZY_ONLY
                )
            visit(child, nested)

    visit(tree, False)
    return found


def _is_type_checking(node):
    """Is ``node`` an ``if TYPE_CHECKING:`` (or ``typing.TYPE_CHECKING``) block?"""
    if not isinstance(node, ast.If):
        return False
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def test_the_mathematics_modules_are_found():
    names = {p.relative_to(PACKAGE).as_posix() for p in _mathematics_modules()}
    assert {
        "__init__.py",
        "checks/__init__.py",
        "splines/knots.py",
        "splines/basis.py",
        "meshes/loop.py",
        "meshes/editing.py",
    } <= names
    assert not {n for n in names if n.startswith(("viz/", "grading/"))}


@pytest.mark.parametrize(
    "path", list(_mathematics_modules()), ids=lambda p: p.relative_to(PACKAGE).as_posix()
)
def test_mathematics_imports_only_numpy_scipy_and_the_standard_library(path):
    stdlib = set(sys.stdlib_module_names)
    problems = []
    for name, line, in_function in _imports(path):
        top = name.split(".")[0]
        where = f"{path.relative_to(ROOT)}:{line} imports {name}"
        if top == "geolab":
            if name.split(".")[1:2] and _is_presentation(name.split(".")[1]):
                problems.append(f"{where}: the mathematics imports a layer above it")
        elif top in ALLOWED_THIRD_PARTY:
            if not in_function and any(name == m or name.startswith(m + ".") for m in LAZY_ONLY):
                problems.append(f"{where} at the top: import it inside the function using it")
        elif top not in stdlib and top != "__future__":
            if name in LAZY_ONLY and in_function:
                continue  # sympy, for exact pieces, is loaded only when asked for
            problems.append(f"{where}: not numpy, scipy or the standard library")
    assert not problems, "\n".join(problems)


def _checks_layer_problems(paths, package_of=None):
    """The imports of geolab modules by the validation layer's files, outside geolab.checks."""
    problems = []
    for path in paths:
        package = package_of or ".".join(("geolab",) + path.relative_to(PACKAGE).parent.parts)
        for name, line, _ in _imports(path, package=package):
            if name.split(".")[0] == "geolab" and name.split(".")[:2] != ["geolab", "checks"]:
                problems.append(f"{path.name}:{line} imports {name}")
    return problems


def test_the_checks_import_nothing_else_of_geolab():
    """The validation layer is the bottom of the stack: checks <- splines, meshes <- viz."""
    paths = sorted((PACKAGE / "checks").glob("*.py"))
    assert {p.name for p in paths} >= {"__init__.py", "meshes.py", "topology.py"}
    problems = _checks_layer_problems(paths)
    assert not problems, "\n".join(problems)


def test_the_checks_rule_can_fail(tmp_path):
    # the old layering: check_mesh_topology importing half_edge_topology from the meshes
    probe = tmp_path / "probe.py"
    probe.write_text(
        "from .arrays import as_int\n"
        "def check_mesh_topology(F, n):\n"
        "    from ..meshes.connectivity import half_edge_topology\n"
    )
    problems = _checks_layer_problems([probe], package_of="geolab.checks")
    assert problems == ["probe.py:3 imports geolab.meshes.connectivity"]


def test_the_layering_check_can_fail(tmp_path):
    # the scan above sees top-level and nested imports, relative ones resolved
    fake = tmp_path / "probe.py"
    fake.write_text(
        "import numpy as np\nfrom scipy.spatial import cKDTree\nfrom .viz.plot import STYLE\n"
        "from scipy import sparse\ndef f():\n    import sympy\n    import matplotlib\n"
        "if TYPE_CHECKING:\n    import pyvista\nelse:\n    import vtk\n"
    )
    found = {(name, inside) for name, _, inside in _imports(fake, package="geolab")}
    assert ("numpy", False) in found
    assert ("scipy.spatial", False) in found
    assert ("geolab.viz.plot", False) in found
    assert ("scipy.sparse", False) in found
    assert ("sympy", True) in found and ("matplotlib", True) in found
    assert ("pyvista", True) in found and ("vtk", False) in found  # annotations only; run


# -- pyproject.toml and constraints.txt -------------------------------------------------------
def _normalize(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def _requirement_name(spec):
    return _normalize(re.match(r"[A-Za-z0-9._-]+", spec).group(0))


@pytest.fixture(scope="module")
def project():
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11 reads TOML
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def test_core_dependencies_are_numpy_and_scipy(project):
    assert sorted(_requirement_name(s) for s in project["dependencies"]) == ["numpy", "scipy"]


def test_the_extras(project):
    extras = project["optional-dependencies"]
    names = {extra: {_requirement_name(s) for s in specs} for extra, specs in extras.items()}
    assert {"matplotlib", "ipywidgets", "pyvista", "sympy"} <= names["plot"]
    assert {"nbformat", "nbclient", "jupyter-client", "ipykernel"} <= names["grade"]
    assert {"jupyterlab", "pyvista", "nbgrader"} <= names["course"]
    # the course holds plot and grade, the tests hold everything
    assert re.search(r"geolab\[.*plot.*\]", " ".join(extras["course"]))
    test_spec = " ".join(extras["test"])
    for extra in ("plot", "grade", "course"):
        assert re.search(rf"geolab\[[^\]]*\b{extra}\b", test_spec), extra


def _pins():
    pins = {}
    for line in (ROOT / "constraints.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        match = re.fullmatch(r'([A-Za-z0-9._-]+)==(\S+) ; python_version == "(\d+\.\d+)"', line)
        assert match, f"constraints.txt: {line!r} is not 'name==version ; python_version == ...'"
        pins[_normalize(match.group(1))] = match.group(2)
    return pins


def test_constraints_pin_every_package_pyproject_names(project):
    pins = _pins()
    assert "geolab" not in pins

    def applies(spec):  # a requirement for other Pythons (tomli before 3.11) is not pinned here
        marker = spec.partition(";")[2].strip()
        match = re.fullmatch(r"python_version\s*<\s*['\"](\d+)\.(\d+)['\"]", marker)
        return not match or sys.version_info[:2] < (int(match.group(1)), int(match.group(2)))

    wanted = {_requirement_name(s) for s in project["dependencies"] if applies(s)}
    for specs in project["optional-dependencies"].values():
        wanted |= {_requirement_name(s) for s in specs if applies(s)}
    missing = sorted(wanted - {"geolab"} - set(pins))
    assert not missing, (
        f"not in constraints.txt: {missing}; regenerate it with 'python3 course.py freeze'"
    )


def test_binder_installs_with_the_constraints():
    lines = [
        line.strip()
        for line in (ROOT / "binder" / "requirements.txt").read_text().splitlines()
        if line.strip() and not line.startswith("#")
    ]
    assert ".[course]" in lines
    constraint = [line for line in lines if line.startswith("-c ")]
    assert len(constraint) == 1
    # pip reads a nested -c path relative to the requirements file
    assert (ROOT / "binder" / constraint[0][3:].strip()).resolve() == ROOT / "constraints.txt"


# -- optional packages and the headless settings -------------------------------------------------
def test_a_missing_extra_is_named(monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # as if it were not installed
    with pytest.raises(ImportError, match=r"pip install 'geolab\[plot\]'"):
        _optional.require("matplotlib", "plot", "geolab.viz.plot")


def test_a_missing_extra_is_named_when_importing_the_presentation_layer():
    code = (
        "import sys; sys.modules['pyvista'] = None\n"
        "try:\n    import geolab.viz.scene\n"
        "except ImportError as exc:\n    print(exc)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    )
    assert "geolab.viz.scene needs pyvista" in out.stdout
    assert "pip install 'geolab[plot]'" in out.stdout


def test_a_broken_dependency_is_not_mistaken_for_a_missing_extra(monkeypatch, tmp_path):
    # the package is there but fails importing something of its own: that error shows as it is
    (tmp_path / "_geolab_probe_pkg").mkdir()
    (tmp_path / "_geolab_probe_pkg" / "__init__.py").write_text("import _geolab_absent_dep\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(ModuleNotFoundError) as info:
        _optional.require("_geolab_probe_pkg", "plot", "geolab.viz.plot")
    assert info.value.name == "_geolab_absent_dep"
    assert "geolab[plot]" not in str(info.value)
    sys.modules.pop("_geolab_probe_pkg", None)


def test_headless_settings():
    env = _headless.headless_environ({"MPLBACKEND": "svg"}, override=False)
    assert env["MPLBACKEND"] == "svg"
    assert env["VTK_DEFAULT_OPENGL_WINDOW"] == "vtkEGLRenderWindow"
    assert _headless.headless_environ({"MPLBACKEND": "svg"})["MPLBACKEND"] == "Agg"
    target = {}
    _headless.apply_headless(target)
    assert target == _headless.HEADLESS_3D
    # course.py reads this file before anything is installed: the standard library only (os,
    # and collections.abc for the annotations)
    assert {name for name, _, _ in _imports(PACKAGE / "_headless.py")} == {
        "__future__",
        "os",
        "collections.abc",
    }


def test_hypothesis_profiles():
    hypothesis = pytest.importorskip("hypothesis")
    default = hypothesis.settings.get_profile("geolab")
    thorough = hypothesis.settings.get_profile("thorough")
    assert default.derandomize and not thorough.derandomize
    assert thorough.max_examples >= 10 * default.max_examples


def test_the_version_is_written_once(project):
    # pyproject.toml reads it from geolab.__version__; nothing else writes a version down
    import geolab

    assert "version" not in project and "version" in project.get("dynamic", [])
    pyproject = (ROOT / "pyproject.toml").read_text()
    assert 'version = { attr = "geolab.__version__" }' in pyproject
    assert re.fullmatch(r"\d+\.\d+\.\d+", geolab.__version__)
    written = [
        p
        for p in PACKAGE.rglob("*.py")
        if re.search(r"^__version__\s*=", p.read_text(encoding="utf-8"), re.M)
    ]
    assert written == [PACKAGE / "__init__.py"]


#: (module to import, package hidden as if not installed, extra the message must name)
MISSING_EXTRAS = [
    ("geolab.viz.plot", "matplotlib", "plot"),
    ("geolab.viz.scene", "pyvista", "plot"),
    ("geolab.viz.scene.editing", "pyvista", "plot"),
    ("geolab.viz.scene.loop", "pyvista", "plot"),
    ("geolab.viz.scene.panels", "pyvista", "plot"),
    ("geolab.viz.widgets", "ipywidgets", "plot"),
    ("geolab.viz.widgets.editing", "ipywidgets", "plot"),
    ("geolab.viz.widgets.drag3d", "anywidget", "plot"),
    ("geolab.viz.view3d", "anywidget", "plot"),
    ("geolab.grading.grade", "nbformat", "grade"),
    ("geolab.grading.exercises", "nbformat", "grade"),
    ("geolab.grading.kernel", "jupyter_client", "grade"),
]


@pytest.mark.slow  # seconds of its own: full suite only
def test_every_missing_extra_is_named_on_import():
    # one interpreter per case would take seconds: one child imports each with its package
    # hidden, forgetting geolab's modules in between
    code = """
import importlib, json, sys
cases = json.loads(sys.argv[1])
out = []
for module, hidden, extra in cases:
    for name in [m for m in sys.modules if m.startswith(("geolab", hidden))]:
        del sys.modules[name]
    sys.modules[hidden] = None
    try:
        importlib.import_module(module)
        out.append("imported")
    except ImportError as exc:
        out.append(f"{type(exc).__name__}: {exc}")
    del sys.modules[hidden]
print(json.dumps(out))
"""
    done = subprocess.run(
        [sys.executable, "-c", code, json.dumps(MISSING_EXTRAS)],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    messages = json.loads(done.stdout.splitlines()[-1])
    for (module, hidden, extra), message in zip(MISSING_EXTRAS, messages, strict=True):
        assert f"needs {hidden}, which is not installed" in message, (module, hidden, message)
        assert f"pip install 'geolab[{extra}]'" in message, (module, hidden, message)


def test_the_matplotlib_layers_do_not_load_pyvista():
    # figures and sliders work where VTK cannot be installed; the 3D views load it on use
    modules = _modules_after("import geolab.viz.plot, geolab.viz.widgets")
    assert _loaded(modules, "matplotlib") and _loaded(modules, "ipywidgets")
    assert not _loaded(modules, "pyvista") and not _loaded(modules, "vtk")
