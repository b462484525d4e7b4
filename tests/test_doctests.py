"""The examples in the docstrings run: doctest on every module of the mathematics layer.

``pytest --doctest-modules`` over the package would import the presentation layer too; here
the modules are found with ``pkgutil`` instead, the mathematics layer always (every module
directly under ``geolab`` except the course tooling), and the presentation modules
(``geolab.viz.plot``, ``geolab.viz.widgets``, ``geolab.viz.scene``) only if they import cleanly in this
headless environment. Each module must have examples, and none may fail.
"""

import doctest
import importlib
import pkgutil

import numpy as np
import pytest

import geolab

#: course tooling: graders and exercise helpers, not part of the two documented layers
TOOLING = ("geolab.grading",)
PRESENTATION = ("geolab.viz",)  # everything that draws, its private helpers (viz._image) too


def _modules():
    names = []
    for info in pkgutil.walk_packages(geolab.__path__, "geolab."):
        if info.name.startswith(TOOLING):
            continue
        names.append(info.name)
    return sorted(names)


MATHEMATICS = [m for m in _modules() if not m.startswith(PRESENTATION)]
PRESENTATION_MODULES = [m for m in _modules() if m.startswith(PRESENTATION)]


def _run(module):
    result = doctest.testmod(
        module,
        optionflags=doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS,
        extraglobs={"np": np},
        report=True,
        verbose=False,
    )
    return result


@pytest.mark.parametrize("name", MATHEMATICS)
def test_doctests_of_the_mathematics_layer(name):
    module = importlib.import_module(name)
    result = _run(module)
    assert result.failed == 0, f"{name}: {result.failed} of {result.attempted} examples failed"
    # every public module documents itself with runnable examples (a package face that only
    # re-exports its modules is exempt)
    if not hasattr(module, "__path__") or name == "geolab.checks":
        assert result.attempted > 0, f"{name} has no examples in its docstrings"


@pytest.mark.parametrize("name", PRESENTATION_MODULES)
def test_doctests_of_the_presentation_layer_where_it_imports(name):
    try:
        module = importlib.import_module(name)
    except Exception as exc:  # pragma: no cover - depends on the optional display stack
        pytest.skip(f"{name} does not import headless here: {exc}")
    result = _run(module)
    assert result.failed == 0, f"{name}: {result.failed} of {result.attempted} examples failed"


def test_the_mathematics_layer_was_found():
    for expected in (
        "geolab.splines.basis",
        "geolab.splines.bspline_curve",
        "geolab.splines.nurbs_surface",
    ):
        assert expected in MATHEMATICS
