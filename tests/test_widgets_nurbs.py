"""Tests of the NURBS widgets, driven from code as a student's drag would drive them.

Setting a slider's ``value`` is exactly what happens when a slider is dragged in JupyterLab, so
these tests check the behaviour a student sees: raising w_i pulls the curve (or surface)
towards P_i, lowering it releases it, the state holds the current shape, and the figure is
redrawn. The distances are compared with direct evaluation of the same shape, never with
hard-coded numbers.
"""

import numpy as np
import pytest

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

from geolab import BSplineCurve, NurbsCurve, nurbs_circle, uniform_knots
from geolab.viz import widgets


def notes_cubic(w=None):
    """A cubic on the notes' uniform knots 0..10: 7 planar control points (seeded)."""
    rng = np.random.default_rng(0)
    P = np.column_stack([np.arange(7.0), rng.uniform(-1, 1, 7)])
    return NurbsCurve(P, np.ones(7) if w is None else w, 3, uniform_knots(10))


def closest(curve, point, n=2000):
    """The smallest distance from a curve to a point, by direct dense evaluation."""
    _, C = curve.sample(n)
    return np.linalg.norm(C - point, axis=1).min()


@pytest.mark.parametrize("i", [0, 3])
def test_raising_a_weight_pulls_the_curve_and_lowering_releases_it(i):
    ws = widgets.weight_sliders(notes_cubic())
    start = ws.distance(i)
    raised = []
    for value in [2.0, 7.0]:  # raise
        ws.sliders[i].value = value
        raised.append(ws.distance(i))
    assert start > raised[0] > raised[1]
    released = []
    for value in [0.5, 0.2]:  # lower
        ws.sliders[i].value = value
        released.append(ws.distance(i))
    assert start < released[0] < released[1]  # below w_i = 1: farther than at the start


def test_the_widget_distance_matches_direct_evaluation():
    ws = widgets.weight_sliders(notes_cubic())
    ws.sliders[2].value = 4.0
    expected = closest(notes_cubic().with_weights([1, 1, 4, 1, 1, 1, 1]), ws.curve.P[2])
    assert ws.distance(2) == pytest.approx(expected, abs=1e-3)


def test_every_point_moves_towards_P_i_when_w_i_rises():
    ws = widgets.weight_sliders(notes_cubic())
    u = np.linspace(*ws.curve.domain, 301)
    before = ws.curve(u)
    ws.sliders[4].value = 3.0
    after = ws.curve(u)
    P4 = ws.curve.P[4]
    d0 = np.linalg.norm(before - P4, axis=1)
    d1 = np.linalg.norm(after - P4, axis=1)
    assert np.all(d1 <= d0 + 1e-12)
    # ... along the straight line to P_4: the move is parallel to P_4 - C(u).
    move, towards = after - before, P4 - before
    cross = move[:, 0] * towards[:, 1] - move[:, 1] * towards[:, 0]
    assert np.allclose(cross, 0.0, atol=1e-12)
    assert np.max(d0 - d1) > 0.05


def test_state_holds_the_current_curve_and_redraws_the_figure():
    ws = widgets.weight_sliders(notes_cubic())
    first_png, redraws = ws.image_bytes(), ws.redraws
    ws.sliders[1].value = 5.0
    assert isinstance(ws.curve, NurbsCurve)
    assert ws.curve.w.tolist() == pytest.approx([1, 5, 1, 1, 1, 1, 1])
    assert np.array_equal(ws.curve.P, ws.original.P)
    assert ws.index == 1
    assert ws.redraws == redraws + 1
    assert ws.image_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert ws.image_bytes() != first_png
    # The drawn curve is the state's curve.
    line = ws._artists["curve"]
    drawn = np.column_stack(line.get_data())
    u = np.linspace(*ws.curve.domain, len(drawn))
    assert np.allclose(drawn, ws.curve(u))
    assert "w_1 = 5" in ws.status.value
    assert "w_i = [1, 5, 1, 1, 1, 1, 1]" in repr(ws)


def test_equal_weights_draw_the_plain_bspline():
    ws = widgets.weight_sliders(notes_cubic(np.full(7, 2.5)))
    bspline = BSplineCurve(ws.curve.P, 3, uniform_knots(10))
    u = np.linspace(*ws.curve.domain, 200)
    assert np.max(np.abs(ws.curve(u) - bspline(u))) < 1e-12


def test_sliders_are_logarithmic_and_never_reach_zero():
    ws = widgets.weight_sliders(notes_cubic())
    slider = ws.sliders[0]
    lo, hi = widgets.WEIGHT_RANGE
    assert slider.base**slider.min == pytest.approx(lo)
    assert slider.base**slider.max == pytest.approx(hi)
    slider.value = 0.0  # clipped to the slider's minimum, never a zero weight
    assert ws.curve.w[0] == pytest.approx(lo)
    assert np.all(ws.curve.w > 0)
    # A weight outside the default range widens the slider instead of being clipped.
    wide = widgets.weight_sliders(notes_cubic([1, 1, 50, 1, 1, 1, 0.02]))
    assert wide.sliders[2].value == pytest.approx(50)
    assert wide.sliders[6].value == pytest.approx(0.02)


def test_reset_and_set_weights():
    ws = widgets.weight_sliders(notes_cubic())
    ws.sliders[3].value = 8.0
    ws.reset.click()
    assert ws.curve.w.tolist() == [1.0] * 7
    assert [s.value for s in ws.sliders] == pytest.approx([1.0] * 7)
    ws.set_weights([1, 2, 3, 4, 3, 2, 1])
    assert [s.value for s in ws.sliders] == pytest.approx([1, 2, 3, 4, 3, 2, 1])
    with pytest.raises(ValueError, match="w"):
        ws.set_weights([1, 1, 0, 1, 1, 1, 1])
    with pytest.raises(ValueError, match="w"):
        ws.set_weights([1, 1, 1])


def test_circle_weights_can_be_changed():
    ws = widgets.weight_sliders(nurbs_circle())
    ws.sliders[1].value = 3.0  # a corner of the square: the arc bulges towards it
    assert ws.distance(1) < closest(nurbs_circle(), nurbs_circle().P[1])


def test_bad_input():
    space = NurbsCurve(np.eye(4, 3), np.ones(4), 3)
    with pytest.raises(ValueError, match="curve"):
        widgets.weight_sliders(space)
    with pytest.raises(ValueError, match="weight_range"):
        widgets.weight_sliders(notes_cubic(), weight_range=(0.0, 10.0))
    with pytest.raises(ValueError, match="index"):
        widgets.weight_sliders(notes_cubic(), index=7)


def test_control_point_mover_works_on_nurbs_curves():
    curve = notes_cubic([1, 1, 4, 1, 1, 1, 1])
    mover = widgets.control_point_mover(curve, index=2)
    mover.y.value = 1.5
    assert isinstance(mover.curve, NurbsCurve)
    assert mover.curve.w.tolist() == [1, 1, 4, 1, 1, 1, 1]  # the weights stay
    assert mover.P[2].tolist() == pytest.approx([2.0, 1.5], abs=0.05)
    assert mover.max_change_outside() == 0.0  # local control: R_{2,3} has N_{2,3}'s support
    assert mover.max_change_inside() > 0.1


def bumpy_surface():
    """A biquadratic NURBS surface on the notes' uniform knots: a 6 x 5 net with one peak."""
    i, j = np.meshgrid(np.arange(6.0), np.arange(5.0), indexing="ij")
    P = np.stack([i, j, 0.6 * np.sin(i) * np.cos(0.8 * j)], axis=-1)
    P[3, 2, 2] = 2.0
    from geolab import NurbsSurface

    return NurbsSurface(P, np.ones((6, 5)), 2, 2)


def surface_distance(surface, point, n=120):
    _, _, S = surface.sample(n, n)
    return np.linalg.norm(S - point, axis=-1).min()


def test_surface_weight_slider_pulls_and_releases():
    s = widgets.surface_weight_slider(bumpy_surface(), 3, 2)
    P32 = s.surface.P[3, 2]
    start = s.distance()
    seen = []
    for value in [2.0, 5.0, 10.0]:
        s.slider.value = value
        seen.append(s.distance())
    assert start > seen[0] > seen[1] > seen[2]
    s.slider.value = 0.2
    assert s.distance() > start
    # The widget's measure agrees with a direct, denser evaluation of its state.
    assert s.distance() == pytest.approx(surface_distance(s.surface, P32), abs=0.02)
    assert s.surface.w[3, 2] == pytest.approx(0.2)
    others = np.delete(s.surface.w.ravel(), 3 * 5 + 2)
    assert np.all(others == 1.0)


def test_surface_weight_slider_state_and_figure():
    s = widgets.surface_weight_slider(bumpy_surface(), 3, 2)
    png, redraws = s.image_bytes(), s.redraws
    s.slider.value = 4.0
    assert s.redraws == redraws + 1 and s.image_bytes() != png
    drawn = np.concatenate(s._artists["mesh"].get_paths()[0].vertices[None], axis=0)
    assert drawn.size  # the redrawn mesh is there
    _V, F = s.surface.tessellate(16, 16)
    assert len(s._artists["mesh"].get_paths()) == len(F)
    assert "w_3,2 = 4" in s.status.value
    assert repr(s).startswith("SurfaceWeightSlider(w_3,2 = 4")
    s.reset.click()
    assert s.surface.w[3, 2] == 1.0
    assert np.isclose(s.slider.value, 1.0)


def test_surface_weight_slider_bad_input():
    with pytest.raises(ValueError, match="i"):
        widgets.surface_weight_slider(bumpy_surface(), 6, 0)
    with pytest.raises(ValueError, match="j"):
        widgets.surface_weight_slider(bumpy_surface(), 0, -1)


# -- the NURBS figures of geolab.viz.plot (what the widgets and lessons 3-5 draw) -----------------


def test_plot_nurbs_curve_draws_the_curve_and_names_the_weights():
    import matplotlib.pyplot as plt

    from geolab.viz import plot

    curve = notes_cubic([1, 1, 1, 3, 1, 1, 1])
    fig, ax = plot.plot_nurbs_curve(curve)
    try:
        assert fig.get_facecolor() == (1.0, 1.0, 1.0, 1.0)
        assert ax.get_xlabel() == "$x$" and ax.get_ylabel() == "$y$"
        line = next(ln for ln in ax.lines if ln.get_label() == "$C(u)$")
        drawn = np.column_stack(line.get_data())
        u = np.linspace(*curve.domain, len(drawn))
        assert np.allclose(drawn, curve(u))
        texts = [t.get_text() for t in ax.texts]
        assert "$w_{3}=3$" in texts and "$P_{3}$" in texts
        assert "w_i" in ax.get_title()
    finally:
        plt.close(fig)


def test_plot_rational_basis_draws_a_partition_of_unity():
    import matplotlib.pyplot as plt

    from geolab.viz import plot

    curve = notes_cubic([0.5, 1, 2, 3, 1, 1, 4])
    fig, ax = plot.plot_rational_basis(curve, highlight=3)
    try:
        ys = np.array([ln.get_ydata() for ln in ax.lines])
        assert ys.shape[0] == 7
        assert np.allclose(ys.sum(axis=0), 1.0) and ys.min() >= 0
        u = ax.lines[0].get_xdata()
        assert np.allclose(ys.T, curve.rational_basis(u))
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert labels[0] == r"$\tilde N_{0,3}(u)$" and "$w_{3}=3$" in labels[3]
    finally:
        plt.close(fig)


def test_plot_knot_insertion_and_grid_figures():
    import matplotlib.pyplot as plt

    from geolab import grid_quads, insert_knot, quads_to_triangles
    from geolab.viz import plot

    curve = notes_cubic()
    refined = insert_knot(curve, 5.5)
    fig, ax = plot.plot_knot_insertion(curve, refined, u_new=5.5)
    texts = [t.get_text() for t in ax.texts]
    # every point named exactly once; a kept point (P_i = Q_j) gets one label with both names
    for j in range(8):
        assert sum(f"Q_{{{j}}}$" in t for t in texts) == 1, (j, texts)
    for i in range(7):
        assert sum(f"$P_{{{i}}}" in t for t in texts) == 1, (i, texts)
    kept = {
        (i, j)
        for i in range(7)
        for j in range(8)
        if np.allclose(curve.P[i], refined.P[j], atol=1e-12)
    }
    assert kept == {(0, 0), (1, 1), (2, 2), (5, 6), (6, 7)}  # P_3, P_4 removed (p - 1 = 2)
    assert {f"$P_{{{i}}} = Q_{{{j}}}$" for i, j in kept} <= set(texts)
    assert len(texts) == 7 + 8 - len(kept)
    plt.close(fig)

    u, v = np.linspace(0, 1, 4), np.linspace(2, 3, 3)
    F = quads_to_triangles(grid_quads(4, 3))
    fig, ax = plot.plot_parameter_grid(u, v, faces=F)
    polys = ax.collections[0].get_paths()
    assert len(polys) == len(F) == 2 * 3 * 2
    # Triangle 0 is drawn at the (u_i, v_j) of its vertices i * nv + j.
    corners = polys[0].vertices[:3]
    expected = np.array([[u[k // 3], v[k % 3]] for k in F[0]])
    assert np.allclose(corners, expected)
    assert ax.get_xlabel() == "$u$" and ax.get_ylabel() == "$v$"
    plt.close(fig)

    V = np.column_stack([np.repeat(u, 3), np.tile(v, 4), np.zeros(12)])
    fig, ax = plot.plot_mesh3d(V, F)
    fig.canvas.draw()  # 3D polygons are projected when drawn
    assert len(ax.collections[0].get_paths()) == len(F)
    assert ax.get_zlim()[1] > ax.get_zlim()[0]  # a flat mesh still gets a z range
    plt.close(fig)


def test_weight_slider_refuses_a_weight_it_cannot_show():
    for bad in [0.0, -1.0, float("nan"), float("inf")]:
        with pytest.raises(ValueError, match="value"):
            widgets.weight_slider("w_0", bad)
    assert widgets.weight_slider("w_0", 1.0).value == pytest.approx(1.0)


def _pixels(png):
    import io

    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


@pytest.mark.parametrize("kind", ["curve", "surface"])
def test_a_slider_step_redraws_the_same_picture_as_a_full_rendering(kind):
    # A slider step only redraws the moving artists over a kept background; the result must
    # be the picture a full rendering of the same state gives.
    if kind == "curve":
        control = widgets.weight_sliders(notes_cubic(), index=3)
        control.sliders[3].value = 6.0
        control.sliders[1].value = 0.3
    else:
        control = widgets.surface_weight_slider(bumpy_surface(), 3, 2)
        control.slider.value = 6.0
    blitted = _pixels(control.image_bytes())
    control.view.render()
    full = _pixels(control.image_bytes())
    assert blitted.shape == full.shape
    differing = np.mean(np.any(blitted != full, axis=-1))
    assert differing < 0.01, f"{differing:.1%} of the pixels differ"
    # ... and the picture did change with the weight.
    control.set_weights(control.original.w) if kind == "curve" else control.reset.click()
    assert np.mean(np.any(_pixels(control.image_bytes()) != full, axis=-1)) > 0.001


def test_set_weights_outside_the_range_widens_the_sliders_so_they_agree_with_the_curve():
    ws = widgets.weight_sliders(notes_cubic())
    lo, hi = widgets.WEIGHT_RANGE
    w = np.array([1.0, 0.3 * lo, 1.0, 70.0 * hi, 1.0, 1.0, 2.0])
    ws.set_weights(w)
    shown = np.array([s.value for s in ws.sliders])
    assert np.allclose(shown, w, rtol=1e-12, atol=0), (shown, w)
    assert np.array_equal(ws.curve.w, w)
    for s, wi in zip(ws.sliders, w):  # the value lies inside the (logarithmic) range
        assert s.base**s.min <= wi * (1 + 1e-12) and wi <= s.base**s.max * (1 + 1e-12)
    # the widened slider still drives the curve, and the two still agree
    ws.sliders[3].value = 0.5 * w[3]
    assert ws.curve.w[3] == pytest.approx(ws.sliders[3].value, rel=1e-12)
    assert closest(ws.curve, ws.curve.P[3]) > closest(notes_cubic(w), ws.curve.P[3])


def test_a_slider_cannot_hold_a_weight_the_curve_does_not_have():
    ws = widgets.weight_sliders(notes_cubic())
    s = ws.sliders[2]
    s.value = 10 * s.base**s.max  # beyond the slider's end: the slider clamps it
    assert ws.curve.w[2] == pytest.approx(s.value, rel=1e-12)
    assert s.value <= s.base**s.max * (1 + 1e-12)


@pytest.mark.parametrize("name", ["curve", "original", "index", "redraws", "view", "w"])
def test_weight_sliders_state_is_read_only(name):
    ws = widgets.weight_sliders(notes_cubic())
    before = getattr(ws, name)
    with pytest.raises(AttributeError):
        setattr(ws, name, before)


@pytest.mark.parametrize("name", ["curve", "surface", "original", "index", "redraws"])
def test_surface_slider_state_is_read_only(name):
    from geolab import NurbsSurface

    u, v = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    P = np.stack([u, v, np.zeros_like(u)], axis=-1)
    s = widgets.surface_weight_slider(NurbsSurface(P, np.ones((4, 4)), 2, 2), 1, 2)
    with pytest.raises(AttributeError):
        setattr(s, name, getattr(s, name))


def test_one_update_serves_every_control():
    # the blitting redraw is written once, in the base class
    from geolab.viz.widgets.base import CurveControl

    for cls in (widgets.WeightSliders, widgets.SurfaceWeightSlider, widgets.ControlPointMover):
        assert cls.update is CurveControl.update, cls


def test_widget_lays_sliders_above_a_figure_that_shrinks_to_the_cell():
    ws = widgets.weight_sliders(notes_cubic())
    box = ws.widget
    controls, image, _status, message = box.children
    assert message is ws.message and message.value == ""  # the refusal line, empty
    assert set(ws.sliders) <= set(controls.children)
    assert controls.layout.flex_flow == "row wrap"  # sliders wrap, never clipped
    assert image.layout.width == "100%" and image.layout.height == "auto"
    width = round(ws.figure.get_figwidth() * ws.figure.dpi)
    assert image.layout.max_width == f"{width}px"


def test_the_shared_png_picture_fills_the_cell_up_to_its_own_width():
    # the one picture widget of the matplotlib widgets, the drag control and the Loop steps
    from geolab.viz._image import png_image

    image = png_image(321, value=b"\x89PNG")
    assert image.format == "png" and image.value == b"\x89PNG"
    layout = image.layout
    assert (layout.width, layout.max_width, layout.height) == ("100%", "321px", "auto")
    assert (layout.object_fit, layout.margin) == ("contain", "0")
