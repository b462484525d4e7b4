"""The headless settings for 3D views and figures, written down once.

Tests, saved notebooks and the grader render without a display: pyvista off screen with static
PNG images, VTK through EGL (so it never probes for an X server and prints nothing on stderr),
and matplotlib's non-interactive Agg backend. Everything that needs these settings reads them
from here: ``conftest.py`` (and so every notebook kernel nbval starts), ``course.py test`` and
the grading tools.

This file uses nothing but ``os`` (and ``collections.abc`` for its annotations), and nothing
imports it from ``geolab/__init__.py``.
``course.py`` runs before numpy is installed, so it loads this file by its path rather than
through ``import geolab``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, MutableMapping

#: Environment variables for rendering without a display, name -> value.
HEADLESS_3D: dict[str, str] = {
    "PYVISTA_OFF_SCREEN": "true",
    "PYVISTA_JUPYTER_BACKEND": "static",
    "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow",
    "MPLBACKEND": "Agg",
}


def headless_environ(base: Mapping[str, str] | None = None,
                     override: bool = True) -> dict[str, str]:
    """A copy of ``base`` (default ``os.environ``) with the settings of :data:`HEADLESS_3D`.

    With ``override=False`` a variable already set in ``base`` keeps its value.

    Examples
    --------
    >>> env = headless_environ({"MPLBACKEND": "svg"}, override=False)
    >>> env["MPLBACKEND"], env["PYVISTA_JUPYTER_BACKEND"]
    ('svg', 'static')
    """
    env = dict(os.environ if base is None else base)
    for key, value in HEADLESS_3D.items():
        if override or key not in env:
            env[key] = value
    return env


def apply_headless(environ: MutableMapping[str, str] | None = None) -> None:
    """Set in ``environ`` (default ``os.environ``) every headless variable not already set."""
    environ = os.environ if environ is None else environ
    for key, value in HEADLESS_3D.items():
        environ.setdefault(key, value)
