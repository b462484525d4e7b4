"""geolab: the geometric-modeling course's package.

The mathematics (numpy and scipy only) is re-exported here, flat, in the order of the lessons.
Figures, 3D scenes and widgets live in :mod:`geolab.plot`, :mod:`geolab.scene` and
:mod:`geolab.widgets`, which ``import geolab`` does not load.

Conventions of the spline classes
---------------------------------
:class:`BSplineCurve`, :class:`NurbsCurve` and :class:`NurbsSurface` share one API (the two
curves through :class:`geolab._curve.Curve`):

* evaluation ``curve(u, derivative=r)`` and ``surface(u, v, derivative=(k, l))``: derivatives
  are a keyword of the call, never a method;
* shapes: a scalar parameter gives one point ``(d,)``; an array of any shape gives
  ``u.shape + (d,)`` on a curve and ``u.shape + v.shape + (d,)`` (the grid u × v) on a surface;
* ``.basis(u, derivative=r)`` (``.basis(u, v, derivative=(k, l))``) is the dense polynomial
  basis ``N[..., i] = N^(r)_{i,p}(u)``, shape ``u.shape + (n+1,)`` (a pair ``(Nu, Nv)`` on a
  surface), checked like the call; ``NurbsCurve.rational_basis`` is the rational one;
* ``homogeneous_points`` is the array ``(w P, w)`` on both NURBS classes, the inverse of
  ``from_homogeneous``;
* read-only data (``P``, ``w``, ``p``, ``q``, ``knots``, ``domain``, ...) are documented
  properties; ``with_points`` / ``with_weights`` keep degree and knots and share the
  knot-only tables;
* ``curve.sample(n)`` takes n sample points in all (default 60 per segment + 1), as the plots
  count their ``n``;
  ``surface.sample(nu, nv)`` and ``tessellate(nu, nv)`` take an nu × nv grid;
* ``curve.normal(u)`` is the plane normal of a 2-D curve, ``curve.principal_normal(u)`` the
  principal normal in any dimension, ``surface.normal(u, v)`` the unit S_u × S_v;
* every degeneracy test (vanishing tangent, curvature, S_u × S_v) uses
  :data:`geolab._checks.DEGENERATE_RTOL` relative to the control points' size and the domain
  widths; parameters may stray past a domain end by ``DOMAIN_RTOL`` of its width (at least
  ``DOMAIN_ULPS`` units in the last place) and are otherwise refused, never extrapolated.
"""

from .knots import uniform_knots, clamped_knots, valid_domain, overlap_counts
from .basis import basis_function, basis_functions, basis_pieces
from .bspline_curve import BSplineCurve
from .nurbs_curve import NurbsCurve, nurbs_circle
from .knot_insertion import insert_knot, refine_knots, insertion_coefficients
from .nurbs_surface import NurbsSurface
from .tessellation import grid_quads, quads_to_triangles, weld_vertices
from .revolution import revolve, nurbs_cylinder, nurbs_sphere, nurbs_torus
# lessons 6-10: the mesh core (connectivity and generated meshes)
from .mesh import (edges, edge_topology, boundary_edges, boundary_vertices, boundary_loops,
                   valence, adjacency_matrix, one_rings, vertex_face_counts, euler_characteristic)
from .primitives import tetrahedron, octahedron, icosahedron, icosphere, grid_patch, torus
from ._checks import check_mesh
# lesson 6: subdivision curves
from .subdivision_curves import (CURVE_SCHEMES, curve_subdivision_matrix, subdivide_curve,
                                 subdivided_point_count, subdivision_limit_curve,
                                 subdivision_parameters)
# lessons 8-9: differential coordinates and Laplacians
from .laplacian import (uniform_laplacian, differential_coordinates, cotangent_laplacian,
                        cotangent_weights, face_normals, vertex_normals)
from .selection import select_sphere, select_rings, region_boundary
from .editing import LaplacianEditor, best_rotations
from ._rotations import rotation_about

__version__ = "0.1.0"

__all__ = [
    # lesson 1: basis functions
    "uniform_knots",
    "clamped_knots",
    "valid_domain",
    "overlap_counts",
    "basis_function",
    "basis_functions",
    "basis_pieces",
    # lesson 2: B-spline curves
    "BSplineCurve",
    # lesson 3: NURBS curves
    "NurbsCurve",
    "nurbs_circle",
    # lesson 4: knot insertion
    "insert_knot",
    "refine_knots",
    "insertion_coefficients",
    # lesson 5: NURBS surfaces and triangles
    "NurbsSurface",
    "grid_quads",
    "quads_to_triangles",
    "weld_vertices",
    "revolve",
    "nurbs_cylinder",
    "nurbs_sphere",
    "nurbs_torus",
    # lessons 6-10: the mesh core
    "check_mesh",
    "edges",
    "edge_topology",
    "boundary_edges",
    "boundary_vertices",
    "boundary_loops",
    "valence",
    "adjacency_matrix",
    "one_rings",
    "vertex_face_counts",
    "euler_characteristic",
    "tetrahedron",
    "octahedron",
    "icosahedron",
    "icosphere",
    "grid_patch",
    "torus",
    # lesson 6: subdivision curves
    "CURVE_SCHEMES",
    "subdivide_curve",
    "curve_subdivision_matrix",
    "subdivided_point_count",
    "subdivision_limit_curve",
    "subdivision_parameters",
    # lessons 8-9: differential coordinates and Laplacians
    "uniform_laplacian",
    "differential_coordinates",
    "cotangent_laplacian",
    "cotangent_weights",
    "face_normals",
    "vertex_normals",
    # lesson 9: Laplacian mesh editing
    "select_sphere",
    "select_rings",
    "region_boundary",
    "LaplacianEditor",
    "best_rotations",
    "rotation_about",
]
# lesson 10: procedural deformation (Barr 1984) and the bar they are shown on
from .deformation import twist, bend, taper, stretch, signed_volume
from .primitives import bar
__all__ += ["twist", "bend", "taper", "stretch", "signed_volume", "bar"]
# lesson 7: Loop subdivision
from .loop import (loop_beta, loop_matrix, loop_subdivide, loop_limit_positions,
                   loop_subdivided_creases)
from .mesh import half_edge_topology
__all__ += ["loop_beta", "loop_matrix", "loop_subdivide", "loop_limit_positions",
            "loop_subdivided_creases", "half_edge_topology"]
