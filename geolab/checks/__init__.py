"""Argument checks and named tolerances: the validation layer under the mathematics.

Every public function validates its input here, before doing any work, and raises a
:class:`ValueError` whose message starts with the argument's name. Keeping the checks in one
place keeps the messages uniform and keeps tolerances out of the algorithms. The layer imports
numpy and the standard library only, and nothing else of geolab.

- :mod:`~geolab.checks.tolerances`: the named tolerances, :func:`mesh_scale`,
  :func:`degeneracy_tolerance`;
- :mod:`~geolab.checks.arrays`: coercions of plain arguments (integers, flags, choices, float
  and index arrays);
- :mod:`~geolab.checks.splines`: degrees, knots, control points, weights, parameters;
- :mod:`~geolab.checks.topology`: the one sort of a mesh's edges, :class:`MeshTopology`;
- :mod:`~geolab.checks.meshes`: :func:`check_mesh`, :func:`check_mesh_topology`, the level
  every (V, F) function of :mod:`geolab.meshes` validates at.

The public part (``__all__``, re-exported by :mod:`geolab`): :func:`check_mesh`,
:func:`check_mesh_topology`, :class:`MeshTopology` and the tolerance constants; the ``as_*``
coercions are what the modules of :mod:`geolab.splines` and :mod:`geolab.meshes` call.

Examples
--------
>>> V = [[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
>>> check_mesh(V, [[0, 1, 2], [0, 3, 4]])        # two triangles touching at vertex 0
Traceback (most recent call last):
...
ValueError: F has a bowtie (non-manifold) vertex 0: 2 separate fans of faces meet there; every vertex needs one fan
"""

from __future__ import annotations

# what the modules of geolab.splines and geolab.meshes import from here (``from ..checks
# import as_faces``), gathered from the modules below
from .arrays import (
    as_bool,
    as_choice,
    as_float_array,
    as_index,
    as_int,
    as_integer_array,
    as_positive,
    show,
)
from .meshes import (
    as_faces,
    as_n_vertices,
    as_vertices,
    check_mesh,
    check_mesh_topology,
    checked_faces,
    checked_mesh,
)
from .splines import (
    as_degree,
    as_knots,
    as_parameters,
    as_points,
    as_spline_knots,
    as_weights,
    check_domain,
    check_enough_points,
    check_enough_polygon_points,
    check_knots_for_degree,
    check_multiplicity,
    check_point_count,
)
from .tolerances import (
    DEGENERATE_RTOL,
    DOMAIN_RTOL,
    DOMAIN_ULPS,
    KNOT_RTOL,
    MESH_RTOL,
    TOLERANCES,
    WELD_RTOL,
    degeneracy_tolerance,
    mesh_scale,
)
from .topology import MeshTopology, sort_edges

_show = show

__all__ = ["check_mesh", "check_mesh_topology", "MeshTopology", *TOLERANCES]
