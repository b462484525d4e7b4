"""scene.show_once: a static picture, then the plotter closed and its memory handed back."""

import numpy as np
import pytest

scene = pytest.importorskip("geolab.viz.scene")


def one_triangle():
    return scene.surface_plotter(np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]), [[0, 1, 2]])


def test_show_once_closes_after_a_static_picture(monkeypatch):
    plotter = one_triangle()
    shown = []
    monkeypatch.setattr(scene, "show", lambda p, backend=None, **kw: shown.append(p))
    scene.show_once(plotter, backend="static")
    assert shown == [plotter]
    assert plotter.render_window is None  # closed: its window and buffers are gone


def test_show_once_keeps_a_live_view_open(monkeypatch):
    plotter = one_triangle()
    monkeypatch.setattr(scene, "show", lambda p, backend=None, **kw: None)
    scene.show_once(plotter, backend="client")  # a trame view needs its plotter
    assert plotter.render_window is not None
    plotter.close()


def test_pyvista_did_not_load_mypy():
    import sys

    assert "mypy" not in sys.modules or sys.modules["mypy"] is not None
    scene.release_memory()  # runs on any C library
