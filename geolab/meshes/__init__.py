"""The mesh half of the course (lessons 7–10): triangle-mesh connectivity and generated
meshes, Loop subdivision, Laplacians and differential coordinates, selection, Laplacian and
as-rigid-as-possible editing, and procedural deformation. numpy and scipy only; nothing here
draws.

One module a concept, in the order of the lessons; this face gathers their ``__all__``.

Validation, at one level and once
---------------------------------
Every public function here that takes a mesh checks it at :func:`geolab.check_mesh`'s level
before any work: V a finite (#V, 3) float array; F an (#F, 3) array of integer indices into V
(integral floats such as ``2.0`` are taken, ``2.7`` is refused, never truncated), no degenerate
or duplicate triangle, every vertex used, no edge of three or more faces, neighbours oriented
alike, no bowtie vertex. A function given F and ``n_vertices`` checks F over that many
vertices; one given F alone takes ``F.max() + 1``. Anything else raises a ``ValueError`` whose
message starts with the argument's name (``F``, ``V`` or ``n_vertices``).

The check sorts the edges once and returns the :class:`geolab.MeshTopology`
(:func:`geolab.check_mesh_topology`); every such function accepts it as ``topology=`` and then
neither checks nor sorts again. Inside geolab a chain of calls passes it down: one
:class:`LaplacianEditor` or one :func:`loop_subdivide` checks its mesh once.
"""

from . import (arap, connectivity, curvature, deformation, editing, laplacian, loop,
               loop_analysis, primitives, rotations, selection)
from .arap import *  # noqa: F403
from .connectivity import *  # noqa: F403
from .curvature import *  # noqa: F403
from .deformation import *  # noqa: F403
from .editing import *  # noqa: F403
from .laplacian import *  # noqa: F403
from .loop import *  # noqa: F403
from .loop_analysis import *  # noqa: F403
from .primitives import *  # noqa: F403
from .rotations import *  # noqa: F403
from .selection import *  # noqa: F403

#: The modules in the order of the lessons.
MODULES = (connectivity, primitives, loop, loop_analysis, laplacian, curvature, selection, rotations,
           editing, arap, deformation)

__all__ = list(dict.fromkeys(name for module in MODULES for name in module.__all__))
