"""The mesh half of the course (lessons 7–10): triangle-mesh connectivity and generated
meshes, Loop subdivision, Laplacians and differential coordinates, selection, Laplacian and
as-rigid-as-possible editing, and procedural deformation. numpy and scipy only; nothing here
draws.

One module a concept, in the order of the lessons; this face gathers their ``__all__``.
"""

from . import (connectivity, deformation, editing, laplacian, loop, loop_analysis, primitives,
               rotations, selection)
from .connectivity import *  # noqa: F403
from .deformation import *  # noqa: F403
from .editing import *  # noqa: F403
from .laplacian import *  # noqa: F403
from .loop import *  # noqa: F403
from .loop_analysis import *  # noqa: F403
from .primitives import *  # noqa: F403
from .rotations import *  # noqa: F403
from .selection import *  # noqa: F403

#: The modules in the order of the lessons.
MODULES = (connectivity, primitives, loop, loop_analysis, laplacian, selection, rotations, editing,
           deformation)

__all__ = list(dict.fromkeys(name for module in MODULES for name in module.__all__))
