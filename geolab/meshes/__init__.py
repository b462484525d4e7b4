"""The mesh half of the course (lessons 7–10): triangle-mesh connectivity and generated
meshes, Loop subdivision, Laplacians and differential coordinates, selection, Laplacian and
as-rigid-as-possible editing, and procedural deformation. numpy and scipy only; nothing here
draws.

One module a concept, in the order of the lessons; this face gathers their ``__all__``.
"""

from . import (arap, connectivity, deformation, editing, laplacian, loop, primitives,
               rotations, selection)
from .arap import *  # noqa: F403
from .connectivity import *  # noqa: F403
from .deformation import *  # noqa: F403
from .editing import *  # noqa: F403
from .laplacian import *  # noqa: F403
from .loop import *  # noqa: F403
from .primitives import *  # noqa: F403
from .rotations import *  # noqa: F403
from .selection import *  # noqa: F403

#: The modules in the order of the lessons.
MODULES = (connectivity, primitives, loop, laplacian, selection, rotations, editing, arap,
           deformation)

__all__ = list(dict.fromkeys(name for module in MODULES for name in module.__all__))
