"""Optional dependencies: one clear message naming the extra to install.

``pip install geolab`` gives the mathematics (numpy and scipy). The figures, widgets and 3D
views need the ``plot`` extra, the grading tools the ``grade`` extra; a module of those layers
calls :func:`require` before importing them, so a missing package fails with an ImportError
that says what to install instead of a bare ``No module named 'matplotlib'``.
"""

from __future__ import annotations

import importlib
from types import ModuleType


def require(module: str, extra: str, feature: str) -> ModuleType:
    """Import and return ``module``; if it is missing, raise an ImportError naming ``extra``.

    Parameters
    ----------
    module : str
        The importable name, e.g. ``"matplotlib"``.
    extra : str
        The extra of geolab that installs it, e.g. ``"plot"``.
    feature : str
        What needs it, for the message, e.g. ``"geolab.viz.plot"``.

    Examples
    --------
    >>> require("math", "plot", "geolab.viz.plot").__name__
    'math'
    >>> require("no_such_package_xyz", "plot", "geolab.viz.plot")
    Traceback (most recent call last):
    ...
    ImportError: geolab.viz.plot needs no_such_package_xyz, which is not installed; install geolab with its 'plot' extra: pip install 'geolab[plot]'
    """
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as exc:
        if exc.name is not None and exc.name != module and not module.startswith(exc.name + "."):
            raise  # the package is there but something it imports is not: not ours to explain
        raise ImportError(
            f"{feature} needs {module}, which is not installed; install geolab with its "
            f"{extra!r} extra: pip install 'geolab[{extra}]'",
            name=module,
        ) from exc
