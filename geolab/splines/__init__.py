"""The spline half of the course (lessons 1–6): knots and basis functions, B-spline and NURBS
curves and surfaces, knot insertion, tessellation, surfaces of revolution and subdivision
curves. numpy and scipy only; nothing here draws.

One module a concept, in the order of the lessons; this face gathers their ``__all__``.
"""

from typing import TYPE_CHECKING

from . import (basis, bspline_curve, bspline_surface, knot_insertion, knots, nurbs_curve,
               nurbs_surface, revolution, subdivision_curves, tessellation)
from .basis import *  # noqa: F403
from .bspline_curve import *  # noqa: F403
from .bspline_surface import *  # noqa: F403
from .knot_insertion import *  # noqa: F403
from .knots import *  # noqa: F403
from .nurbs_curve import *  # noqa: F403
from .nurbs_surface import *  # noqa: F403
from .revolution import *  # noqa: F403
from .subdivision_curves import *  # noqa: F403
from .tessellation import *  # noqa: F403

#: The modules in the order of the lessons.
MODULES = (knots, basis, bspline_curve, nurbs_curve, knot_insertion, bspline_surface, nurbs_surface,
           tessellation, revolution, subdivision_curves)

if not TYPE_CHECKING:  # computed: a type checker reads every public name of this module
    __all__ = [name for module in MODULES for name in module.__all__]
