"""Meshes to and from pyvista: the shipped example meshes and the PolyData round trip."""

import numpy as np
import pytest

pv = pytest.importorskip("pyvista")

from geolab.meshes import connectivity as gm  # noqa: E402
from geolab.meshes.primitives import icosphere  # noqa: E402
from geolab.viz.scene import EXAMPLE_MESHES, from_polydata, load_example_mesh, to_polydata  # noqa: E402


def test_polydata_round_trip_keeps_vertices_and_faces():
    V, F = icosphere(1)
    V1, F1 = from_polydata(to_polydata(V, F))
    np.testing.assert_array_equal(V1, V)
    np.testing.assert_array_equal(F1, F)


def test_quads_are_split_into_triangles():
    plane = pv.Plane(i_resolution=3, j_resolution=2)
    V, F = from_polydata(plane)
    assert F.shape == (2 * 3 * 2, 3)
    assert np.isclose(
        plane.area,
        0.5
        * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1).sum(),
    )


@pytest.mark.parametrize("name", EXAMPLE_MESHES)
def test_shipped_meshes_load_clean(name):
    V, F = load_example_mesh(name)
    assert V.shape[0] > 100 and F.shape[0] > 100
    # VTK's own count of edges agrees with geolab's connectivity
    edges = to_polydata(V, F).extract_all_edges()
    assert edges.n_cells == len(gm.edges(F))


def test_bad_arguments():
    with pytest.raises(ValueError, match="^name"):
        load_example_mesh("teapot")
    with pytest.raises(ValueError, match="^mesh"):
        from_polydata(np.zeros((3, 3)))
