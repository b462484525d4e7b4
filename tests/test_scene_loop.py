"""Lesson 7's presentation helpers: stencil diagrams (geolab.viz.plot.stencils), 3D views and the
steps slider (geolab.viz.scene.loop)."""

import numpy as np
import pytest

pytest.importorskip("pyvista")

import geolab
from geolab import loop_subdivide, octahedron
from geolab.viz.plot import stencils
from geolab.viz.scene import loop as scene_loop


def test_stencil_diagrams_write_the_weights():
    import matplotlib.pyplot as plt

    for kind, n, expected in [
        ("edge", 6, ["3/8", "3/8", "1/8", "1/8"]),
        ("vertex", 6, ["1/16"] * 6 + ["5/8"]),
        ("vertex", 3, ["3/16"] * 3 + ["7/16"]),
        ("boundary vertex", 6, ["1/8", "3/4", "1/8"]),
        ("boundary edge", 6, ["1/2", "1/2"]),
    ]:
        fig, ax = stencils.plot_loop_stencil(kind, n=n)
        texts = [t.get_text() for t in ax.texts if "/" in t.get_text()]
        assert sorted(texts) == sorted(expected), (kind, n, texts)
        assert ax.get_facecolor()[:3] == (1.0, 1.0, 1.0)
        plt.close(fig)
    fig, ax = stencils.plot_loop_stencil("vertex", n=4, rule="loop")
    assert "0.1211" in [t.get_text() for t in ax.texts]
    plt.close(fig)
    with pytest.raises(ValueError, match="^kind"):
        stencils.plot_loop_stencil("face")
    with pytest.raises(ValueError, match="^n"):
        stencils.plot_loop_stencil("vertex", n=2)


def test_views_render_and_the_slider_reuses_the_matrices():
    V, F = octahedron()
    plotter = scene_loop.stencil_plotter(
        V, F, target=V[0], stencil={0: 5 / 8, 2: 3 / 32}, new_point=0.9 * V[0], off_screen=True
    )
    image = plotter.screenshot(return_img=True)
    plotter.close()
    assert image.shape[2] == 3 and image.std() > 0
    plotter = scene_loop.valence_plotter(V, F, off_screen=True)
    plotter.close()
    steps = scene_loop.SubdivisionSteps(V, F, max_steps=2)
    np.testing.assert_allclose(steps.levels[2], loop_subdivide(V, F, steps=2)[0], atol=1e-15)
    widget = steps.widget
    first = steps._image.value
    steps.slider.value = 2
    assert steps._image.value != first and steps._image.value[:4] == b"\x89PNG"
    assert steps.counts(2) == (66, 128)
    steps.set_vertices(2 * V)
    np.testing.assert_allclose(steps.levels[2], 2 * loop_subdivide(V, F, steps=2)[0], atol=1e-14)
    assert widget is not None
    with pytest.raises(ValueError, match="^max_steps"):
        scene_loop.SubdivisionSteps(V, F, max_steps=0)


def test_flat_exports():
    # (their doctests run once, in tests/test_doctests.py)
    assert "loop_subdivide" in geolab.__all__


def test_stencil_view_draws_the_stencil_edges_and_names_the_own_weight():
    V, F = octahedron()
    ring = [2, 3, 4, 5]  # the neighbours of the corner 0
    stencil = {0: 5 / 8, **{j: 3 / 32 for j in ring}}
    plotter = scene_loop.stencil_plotter(
        V,
        F,
        target=V[0],
        stencil=stencil,
        new_point=0.6 * V[0],
        start_label="the old vertex",
        new_label="v_i'",
        off_screen=True,
    )
    lines = plotter.actors["stencil"].mapper.dataset
    assert lines.n_cells == 8  # four spokes and the ring of four
    texts = [plotter.actors[f"legend {k}"].GetInput() for k in range(3)]
    assert "its own weight 5/8" in texts[1] and "v_i'" in texts[2], texts
    labelled = plotter.actors["labels 0-points"].mapper.dataset
    assert labelled.n_points == len(ring)  # the ring only: 0 is in the legend
    assert plotter.actors["surface"].prop.opacity < 1
    plotter.close()
    with pytest.raises(ValueError, match="^opacity"):
        scene_loop.points_plotter(V, F, opacity=0, off_screen=True)
