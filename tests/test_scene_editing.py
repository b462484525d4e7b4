"""The editing scenes (geolab.viz.scene.editing) and the live handle slider (geolab.viz.widgets.editing)."""

import numpy as np
import pytest

from geolab import region_boundary, select_sphere
from geolab.meshes.primitives import grid_patch

scene_editing = pytest.importorskip("geolab.viz.scene.editing")
widgets_editing = pytest.importorskip("geolab.viz.widgets.editing")


def patch():
    V, F = grid_patch(10, 10)
    handles = select_sphere(V, [0.5, 0.5, 0.0], 0.12)
    roi = select_sphere(V, [0.5, 0.5, 0.0], 0.4)
    return V, F, handles, roi, region_boundary(F, roi)


def test_selection_plotter_draws_handle_region_and_ring():
    V, F, handles, roi, ring = patch()
    plotter = scene_editing.selection_plotter(V, F, handles, roi, ring, title="t", off_screen=True)
    sizes = sorted(mesh.n_points for mesh in plotter.meshes)
    plotter.close()
    assert len(handles) in sizes and len(ring) in sizes and len(V) in sizes


def test_side_by_side_needs_a_title_per_mesh_and_renders_png():
    V, F, handles, _roi, _ring = patch()
    with pytest.raises(ValueError, match="titles"):
        scene_editing.side_by_side([V, V], F, ["one"])
    plotter = scene_editing.side_by_side(
        [V, V + [0, 0, 0.1]],
        F,
        ["a", "b"],
        handles=handles,
        scalars=[np.zeros(len(V)), np.ones(len(V))],
        scalar_name="s",
        off_screen=True,
    )
    png = scene_editing.png_bytes(plotter)
    plotter.close()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_rotation_about_is_rodrigues():
    from scipy.spatial.transform import Rotation

    R = widgets_editing.rotation_about([1.0, 2.0, 2.0], 0.7)
    ref = Rotation.from_rotvec(0.7 * np.array([1.0, 2.0, 2.0]) / 3.0).as_matrix()
    assert abs(R - ref).max() < 1e-14


def test_selection_plotter_draws_the_handle_sphere():
    V, F, handles, roi, ring = patch()
    plain = scene_editing.selection_plotter(V, F, handles, roi, ring, off_screen=True)
    with_sphere = scene_editing.selection_plotter(
        V, F, handles, roi, ring, off_screen=True, sphere=([0.5, 0.5, 0.0], 0.12)
    )
    extra = [m for m in with_sphere.meshes if m.n_points not in {x.n_points for x in plain.meshes}]
    plain.close()
    with_sphere.close()
    assert len(extra) == 1
    radius = np.linalg.norm(np.asarray(extra[0].points) - [0.5, 0.5, 0.0], axis=1)
    assert abs(radius - 0.12).max() < 1e-6, "the sphere drawn must be the selecting sphere"


def test_side_by_side_scalar_bar_follows_clim():
    V, F, _handles, _roi, _ring = patch()
    plotter = scene_editing.side_by_side(
        [V, V],
        F,
        ["a", "b"],
        off_screen=True,
        scalars=[V[:, 0], 2 * V[:, 0]],
        scalar_name="s",
        clim=(0.0, 0.4),
    )
    bar = plotter.scalar_bars["s"]
    low, high = bar.GetLookupTable().GetRange()
    plotter.close()
    assert (low, high) == (0.0, 0.4)
