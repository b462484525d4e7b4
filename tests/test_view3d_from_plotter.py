"""geolab.viz.view3d.from_plotter: a pyvista scene read into a View3D's state.

The scene is built with pyvista's own calls (two subplots, a quad mesh with point scalars and
edges, a control net with its points, point labels and titles); the state is checked against
what the scene holds by construction (counts of triangles, segments and points, label texts and
anchors) and the colours against matplotlib's viridis (the colour map pyvista's lookup table is
made from). The picture in the display is compared with pyvista's static backend's.
"""

from __future__ import annotations

import base64
import io

import numpy as np
import pytest

pv = pytest.importorskip("pyvista")
pytest.importorskip("anywidget")

from geolab.viz import scene  # noqa: E402 (EGL before VTK renders)
from geolab.viz.view3d.from_plotter import PlotterView, from_plotter  # noqa: E402

NET = np.array(
    [[[0.0, 0, 1], [0, 1, 1.2], [0, 2, 1]], [[1, 0, 1.1], [1, 1, 1.4], [1, 2, 1.1]]]
)  # 2 x 3 control points: 1 * 3 segments along i, 2 * 2 along j
LABELS = ["3/8", "1/8", "P_0"]


def _arrays(item, key, dtype, width):
    return np.frombuffer(item[key], dtype=dtype).reshape(-1, width)


def _scene():
    plane = pv.Plane(i_resolution=3, j_resolution=2)  # 6 quads, 12 vertices, 17 edges
    plane.point_data["value"] = np.linspace(-1.0, 2.0, plane.n_points)
    plotter = pv.Plotter(shape=(1, 2), off_screen=True, window_size=[640, 320])
    plotter.subplot(0, 0)
    plotter.add_mesh(
        plane, scalars="value", cmap="viridis", clim=[-1.0, 2.0], show_edges=True, name="plane"
    )
    plotter.add_text("left: scalars", position=(0.02, 0.9), viewport=True, font_size=8)
    plotter.subplot(0, 1)
    plotter.add_mesh(scene.control_net(NET), color="#c0392b", line_width=2)
    plotter.add_points(NET.reshape(-1, 3), color="#c0392b", point_size=9)
    plotter.add_point_labels(NET.reshape(-1, 3)[:3], LABELS, font_size=14, always_visible=True)
    plotter.add_text("right: a net", position="upper_left", font_size=10)
    return plotter, plane


@pytest.fixture(scope="module")
def converted():
    plotter, plane = _scene()
    view = from_plotter(plotter)
    assert plotter.render_window is None  # closed: the view needs none of it
    return view, plane


def test_two_panels_side_by_side(converted):
    view, _ = converted
    assert isinstance(view, PlotterView)
    assert view.window == [640, 320]
    assert [p["viewport"] for p in view.panels] == [[0, 0, 0.5, 1], [0.5, 0, 1, 1]]
    for panel in view.panels:
        camera = panel["camera"]
        assert np.linalg.norm(np.subtract(camera["position"], camera["focal"])) > 0


def test_triangles_edges_net_and_points(converted):
    view, plane = converted
    left, right = (p["items"] for p in view.panels)
    kinds = [item["kind"] for item in left]
    assert kinds == ["mesh", "lines"]  # the surface, then its edges (show_edges)
    mesh, edges = left
    assert len(_arrays(mesh, "faces", "<u4", 3)) == 2 * plane.n_cells == 12  # quads split
    assert len(_arrays(mesh, "positions", "<f4", 3)) == plane.n_points
    assert len(_arrays(edges, "segments", "<u4", 2)) == 17
    kinds = sorted(item["kind"] for item in right)
    assert kinds == ["lines", "points", "points"]  # the net, its points, the labels' points
    net = next(item for item in right if item["kind"] == "lines")
    segments = _arrays(net, "segments", "<u4", 2)
    assert len(segments) == 7
    P = _arrays(net, "positions", "<f4", 3)
    np.testing.assert_allclose(P, NET.reshape(-1, 3), atol=1e-6)
    # every segment joins neighbours of the net: one step in i or in j
    ij = np.array(np.unravel_index(segments, NET.shape[:2])).transpose(1, 2, 0)
    assert np.all(np.abs(ij[:, 0] - ij[:, 1]).sum(axis=1) == 1)
    np.testing.assert_allclose(net["color"], [0xC0 / 255, 0x39 / 255, 0x2B / 255], atol=1e-6)
    dots = [item for item in right if item["kind"] == "points"]
    assert sorted(len(_arrays(d, "positions", "<f4", 3)) for d in dots) == [3, 6]


def test_scalar_colours_are_the_lookup_tables(converted):
    matplotlib = pytest.importorskip("matplotlib")
    view, plane = converted
    mesh = view.panels[0]["items"][0]
    colors = _arrays(mesh, "colors", "<f4", 3)
    positions = _arrays(mesh, "positions", "<f4", 3)
    np.testing.assert_allclose(positions, plane.points, atol=1e-6)  # same vertex order
    values = plane.point_data["value"]
    # pyvista's table: 256 colours of matplotlib's viridis over clim; VTK rounds to bytes
    t = (values + 1.0) / 3.0
    index = np.clip(np.floor(t * 256), 0, 255).astype(int)
    expected = matplotlib.colormaps["viridis"].resampled(256)(index)[:, :3]
    for i in (0, 5, len(values) - 1):
        np.testing.assert_allclose(colors[i], expected[i], atol=1.5 / 255, err_msg=f"vertex {i}")
    assert np.ptp(colors, axis=0).max() > 0.5  # the ramp, not one colour


def test_cell_scalars_colour_each_triangle():
    plane = pv.Plane(i_resolution=2, j_resolution=1)  # 2 quads
    plane.cell_data["side"] = np.array([0.0, 1.0])
    plotter = pv.Plotter(off_screen=True, window_size=[200, 200])
    plotter.add_mesh(plane, scalars="side", cmap="viridis", clim=[0, 1], show_scalar_bar=False)
    mesh = from_plotter(plotter).panels[0]["items"][0]
    colors = _arrays(mesh, "colors", "<f4", 3)
    assert len(colors) == 3 * 4  # four triangles, corners of their own
    per_triangle = colors.reshape(4, 3, 3)
    assert np.allclose(per_triangle, per_triangle[:, :1])  # one colour per triangle
    assert len({tuple(np.round(c[0], 3)) for c in per_triangle}) == 2  # one per quad


def test_labels_and_titles(converted):
    view, _ = converted
    left, right = view.panels
    texts = [t for t in left["texts"] if t["kind"] == "text"]
    assert [t["text"] for t in texts] == ["left: scalars"]
    x, y = texts[0]["at"]
    assert abs(x - 0.02) < 0.01 and abs(y - 0.9) < 0.01  # fractions of its own panel
    assert [t["text"] for t in right["texts"]] == ["right: a net"]
    assert (right["texts"][0]["h"], right["texts"][0]["v"]) == ("left", "top")
    # the scalar bar: a ramp of the table's colours with its title and range
    (bar,) = [t for t in left["texts"] if t["kind"] == "colorbar"]
    assert bar["text"] == "value" and float(bar["ticks"][0]) == -1 and float(bar["ticks"][-1]) == 2
    assert [label["text"] for label in right["labels"]] == LABELS
    np.testing.assert_allclose(
        [label["at"] for label in right["labels"]], NET.reshape(-1, 3)[:3], atol=1e-12
    )


def test_the_display_keeps_the_static_picture():
    from PIL import Image

    plotter, _ = _scene()
    bundle, _ = from_plotter(plotter)._repr_mimebundle_()
    assert {"application/vnd.jupyter.widget-view+json", "image/png", "text/plain"} <= set(bundle)
    live = np.asarray(Image.open(io.BytesIO(base64.b64decode(bundle["image/png"]))))
    # pyvista's static backend on the same scene (a plotter that believes it is in a notebook)
    static_plotter, _ = _scene()
    static_plotter.notebook = True
    image = static_plotter.show(jupyter_backend="static", return_viewer=True)
    static_plotter.close()
    np.testing.assert_array_equal(live, np.asarray(image))
    # and the same scene again gives the same bytes (a saved lesson stays clean in git)
    again, _ = from_plotter(_scene()[0])._repr_mimebundle_()
    assert again["image/png"] == bundle["image/png"]


def test_show_in_a_live_kernel_gives_the_view(monkeypatch):
    monkeypatch.delenv("PYVISTA_JUPYTER_BACKEND", raising=False)
    monkeypatch.setattr(scene, "_in_jupyter_kernel", lambda: True)
    plotter, _ = _scene()
    view = scene.show_once(plotter)
    assert isinstance(view, PlotterView) and len(view.panels) == 2
    assert plotter.render_window is None


def test_a_closed_plotter_is_refused():
    plotter, _ = _scene()
    plotter.close()
    with pytest.raises(ValueError, match="plotter has been closed"):
        from_plotter(plotter)
    with pytest.raises(ValueError, match="plotter must be a pyvista.Plotter"):
        from_plotter("not a plotter")
