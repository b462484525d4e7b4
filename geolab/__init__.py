"""geolab: the geometric-modeling course's package.

The mathematics (numpy and scipy only) is re-exported here, flat, in the order of the lessons.
Figures, 3D scenes and widgets live in :mod:`geolab.plot`, :mod:`geolab.scene` and
:mod:`geolab.widgets`, which ``import geolab`` does not load.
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
# lessons 8-9: differential coordinates and Laplacians
from .laplacian import (uniform_laplacian, differential_coordinates, cotangent_laplacian,
                        cotangent_weights, face_normals, vertex_normals)
from .selection import select_sphere, select_rings, region_boundary
from .editing import LaplacianEditor, best_rotations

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
]
