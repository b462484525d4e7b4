"""Tests of geolab.viz.scene: meshes handed to pyvista keep their counts, scenes render off screen."""

import subprocess
import sys

import numpy as np
import pytest

pv = pytest.importorskip("pyvista")

from geolab.viz import scene  # noqa: E402


def grid_mesh(n=6):
    """A small height field over [0, 1]^2: n*n vertices, 2 (n-1)^2 triangles."""
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    V = np.column_stack([u.ravel(), v.ravel(), 0.2 * np.sin(3 * u.ravel()) * v.ravel()])
    idx = np.arange(n * n).reshape(n, n)
    a, b = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel()
    c, d = idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    F = np.vstack([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    return V, F


def test_import_geolab_does_not_load_pyvista():
    code = "import sys, geolab; print('pyvista' in sys.modules, 'vtk' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


def test_polydata_keeps_vertices_and_faces_in_order():
    V, F = grid_mesh(5)
    mesh = scene.to_polydata(V, F)
    assert (mesh.n_points, mesh.n_cells) == (len(V), len(F))
    np.testing.assert_array_equal(mesh.points, V)
    np.testing.assert_array_equal(mesh.regular_faces, F)
    assert mesh.is_all_triangles


def test_polydata_normals_are_the_active_normals():
    V, F = grid_mesh(4)
    N = np.tile([0.0, 0.0, 1.0], (len(V), 1))
    mesh = scene.to_polydata(V, F, normals=N)
    np.testing.assert_array_equal(mesh.point_data.active_normals, N)


def test_polydata_against_vtk_edge_count():
    # Euler's formula on an open grid: E = V + F - 1; VTK's own edge extraction must agree.
    V, F = grid_mesh(7)
    edges = scene.to_polydata(V, F).extract_all_edges()
    assert edges.n_cells == len(V) + len(F) - 1


@pytest.mark.parametrize(
    "V, F, match",
    [
        (np.zeros((3, 2)), [[0, 1, 2]], "V must"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, np.nan]], [[0, 1, 2]], "V must contain only finite"),
        (np.eye(3), [[0, 1, 2, 0]], "F must be triangles"),
        (np.eye(3), [[0, 1, 3]], "missing vertex"),
        (np.eye(3), [[0, 1, -1]], "missing vertex"),
        (np.eye(3), [[0, 1, 1]], "degenerate"),
        (np.eye(3), [[0.5, 1, 2]], "integer"),
        (np.eye(3), np.zeros((0, 3), dtype=int), "at least one triangle"),
    ],
)
def test_bad_meshes_are_refused_by_name(V, F, match):
    with pytest.raises(ValueError, match=match):
        scene.to_polydata(V, F)


def test_bad_normals_and_nets_are_refused():
    V, F = grid_mesh(3)
    with pytest.raises(ValueError, match="normals must have the shape"):
        scene.to_polydata(V, F, normals=np.ones((2, 3)))
    with pytest.raises(ValueError, match="P must be control points"):
        scene.control_net(np.ones((4, 2)))


def test_control_net_segments():
    P = np.random.default_rng(0).normal(size=(4, 5, 3))
    net = scene.control_net(P)
    assert net.n_points == 20
    assert net.n_lines == 3 * 5 + 4 * 4
    polygon = scene.control_net(P[:, 0])
    assert (polygon.n_points, polygon.n_lines) == (4, 3)


def test_off_screen_screenshot_is_not_blank():
    V, F = grid_mesh(8)
    P = np.random.default_rng(0).uniform(size=(3, 3, 3))
    plotter = scene.surface_plotter(
        V, F, control_points=P, title="S(u,v)", off_screen=True, window_size=(320, 240)
    )
    try:
        image = plotter.screenshot(return_img=True)
    finally:
        plotter.close()
    assert image.shape == (240, 320, 3)
    # white background at the corner, and a good share of the picture is something else
    np.testing.assert_array_equal(image[-1, -1], [255, 255, 255])
    drawn = np.any(image < 240, axis=2).mean()
    assert drawn > 0.05
    # the surface colour and the control net's red are both in the picture
    assert np.any(np.all(np.abs(image.astype(int) - [192, 57, 43]) < 40, axis=2))


def test_scalars_need_one_value_per_vertex():
    V, F = grid_mesh(3)
    with pytest.raises(ValueError, match="scalars must hold one value per vertex"):
        scene.surface_plotter(V, F, scalars=np.ones(2), off_screen=True)


def test_backend_choice(monkeypatch):
    assert scene.choose_backend("html") == "html"
    monkeypatch.setenv("PYVISTA_JUPYTER_BACKEND", "static")
    assert scene.choose_backend() == "static"
    monkeypatch.delenv("PYVISTA_JUPYTER_BACKEND")
    # pytest is not a Jupyter kernel: pyvista's own window (or off-screen rendering)
    assert scene.choose_backend() is None
    monkeypatch.setattr(scene, "_in_jupyter_kernel", lambda: True)
    # a live kernel: geolab's own view (anywidget comes with the plot extra)
    assert scene.choose_backend() == "view3d" == scene.INTERACTIVE_BACKEND
    monkeypatch.setattr(scene, "_view3d_available", lambda: False)
    expected = scene.TRAME_INTERACTIVE_BACKEND if scene._trame_available() else "static"
    assert scene.choose_backend() == expected


@pytest.mark.parametrize(
    "new_package, old_module, expected",
    [
        (True, True, "client"),  # pyvista >= 0.49 with trame-pyvista (and its shim)
        (False, True, "client"),  # pyvista < 0.49: the integration is pyvista.trame
        (False, False, "static"),  # no trame at all: static pictures
    ],
)
def test_live_backend_with_every_pyvista_layout(monkeypatch, new_package, old_module, expected):
    # A module set to None in sys.modules fails to import, as a missing package does; a bare
    # module object imports. So every layout of pyvista's trame support can be tried here.
    import types

    for name, present in (("trame_pyvista", new_package), ("pyvista.trame", old_module)):
        monkeypatch.setitem(sys.modules, name, types.ModuleType(name) if present else None)
    monkeypatch.delenv("PYVISTA_JUPYTER_BACKEND", raising=False)
    monkeypatch.setattr(scene, "_in_jupyter_kernel", lambda: True)
    monkeypatch.setattr(scene, "_view3d_available", lambda: False)  # the trame fallback
    assert scene.TRAME_INTERACTIVE_BACKEND == "client"
    assert scene.choose_backend() == expected


def test_trame_server_starts_without_the_wasm_views():
    # pyvista enables trame-vtklocal when it can import it, which downloads VTK.wasm; while
    # geolab.viz.scene starts a live view the import fails as for a missing package, and after
    # it the module is back, the very same object.
    widgets = pytest.importorskip("trame.widgets")
    # trame-vtklocal comes with pyvista[jupyter] from pyvista 0.44 on; without it there is
    # nothing to hide
    before = pytest.importorskip("trame.widgets.vtklocal")
    from importlib import import_module

    with scene._without_wasm_views():
        with pytest.raises(ImportError):
            from trame.widgets import vtklocal  # noqa: F401
    assert import_module("trame.widgets.vtklocal") is before
    assert widgets.vtklocal is before
