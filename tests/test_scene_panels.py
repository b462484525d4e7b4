"""Several meshes in one pyvista scene (geolab.viz.scene.panels), rendered off screen."""

import numpy as np
import pytest

pytest.importorskip("pyvista")

from geolab import bar, bend, twist
from geolab.viz.scene.panels import panels_plotter


def test_one_panel_per_mesh_each_drawn():
    V, F = bar()
    plotter = panels_plotter(
        [(V, F), (twist(V, 0.5), F), (bend(V, 0.5), F)],
        ["bar", "twist", "bend"],
        panel_size=(120, 160),
        off_screen=True,
    )
    try:
        assert plotter.shape == (1, 3)
        image = plotter.screenshot(return_img=True)
        assert image.shape == (160, 360, 3)
        for j in range(3):  # every panel has something darker than its white background
            panel = image[:, 120 * j : 120 * (j + 1)]
            assert np.count_nonzero(panel.min(axis=-1) < 200) > 100, f"panel {j} is empty"
    finally:
        plotter.close()


def test_bad_arguments():
    V, F = bar()
    with pytest.raises(ValueError, match="^meshes"):
        panels_plotter([])
    with pytest.raises(ValueError, match=r"^meshes\[0\]"):
        panels_plotter([V])
    with pytest.raises(ValueError, match="^titles"):
        panels_plotter([(V, F)], ["a", "b"])
    with pytest.raises(ValueError, match="^shape"):
        panels_plotter([(V, F), (V, F)], shape=(1, 1))


def test_titles_share_one_font_size():
    # short and long titles at the same size (a corner annotation would scale each to its length)
    V, F = bar()
    plotter = panels_plotter(
        [(V, F), (twist(V, 0.5), F)],
        ["bar", "a much longer title"],
        panel_size=(120, 160),
        off_screen=True,
    )
    try:
        sizes = []
        for j in range(2):
            plotter.subplot(0, j)
            texts = [a for a in plotter.renderer.actors.values() if a.IsA("vtkTextActor")]
            assert len(texts) == 1, f"panel {j}: expected one title, got {len(texts)}"
            sizes.append(texts[0].GetTextProperty().GetFontSize())
        assert sizes[0] == sizes[1], f"title font sizes differ: {sizes}"
    finally:
        plotter.close()
