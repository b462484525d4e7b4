"""What the learner sees: every slider of every widget of lessons 2-5 and 10, driven through its
start, middle and end, checked against what the lesson states.

The widgets of lessons 2-5 are built from the lesson's own code: the code cells of the
notebook run, in order, up to the cell that makes the widget (a pyvista view is closed
instead of shown). Lesson 10's bar and ant are rebuilt as the lesson builds them.
(Lesson 1 has no widget, lessons 6, 7 and 9 are tested with their own lessons.)

Invariants, each from the lesson's text:

* the rest pose at the rest value (the original curve, weights, surface or mesh, exactly);
* local control (lessons 2-4): moving P_i changes the curve only on [u_i, u_{i+p+1}];
* a weight pulls (lessons 3, 5): the closest distance to P_i falls as w_i grows, and the curve
  changes only where N_{i,p} is nonzero;
* lesson 10: the volume kept where claimed (preserve volume), no inverted triangle at any
  slider end or any combination of ends (every deformed face normal agrees with Barr's
  transformed rest normal, and det J > 0 at every vertex), the taper and bend ranges accepted
  by the functions, rest values on each slider's grid, the mesh inside the drawn box;
* the course-wide rule: a refused value shows its message, keeps the last picture and the
  last geometry, puts the slider back, and the next move works.
"""

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

import geolab
from geolab import bar, check_mesh, face_normals, signed_volume
from geolab.meshes import deformation

widgets = pytest.importorskip("geolab.viz.widgets")

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
TOL = 1e-12


def lesson_objects(name, widget_cell):
    """The namespace of lesson ``name`` after its code cells up to ``widget_cell`` ran."""
    import matplotlib.pyplot as plt

    nb = json.loads((NOTEBOOKS / name).read_text())
    namespace = {}
    scene = None
    if any("scene." in "".join(c["source"]) for c in nb["cells"]):
        scene = pytest.importorskip("geolab.viz.scene")
    shown = {}
    if scene is not None:  # a 3D view is closed unseen: the widget is what is tested
        for attribute in ("show", "show_once"):
            shown[attribute] = getattr(scene, attribute)
            setattr(scene, attribute, lambda plotter, *args, **kwargs: plotter.close())
    try:
        for cell in nb["cells"]:
            if cell["cell_type"] != "code":
                continue
            source = "".join(cell["source"])
            code = "\n".join(line for line in source.splitlines() if not line.startswith("%"))
            exec(compile(code, f"{name}:{cell.get('id')}", "exec"), namespace)
            plt.close("all")
            if cell.get("id") == widget_cell:
                return namespace
    finally:
        for attribute, function in shown.items():
            setattr(scene, attribute, function)
    raise AssertionError(f"{name} has no cell {widget_cell!r}")


def resting_widget(name, widget_cell, variable):
    """A fixture: the widget ``variable`` of lesson ``name`` (its cells up to ``widget_cell``
    run once per module), put back to rest before and after each test."""
    built = {}

    @pytest.fixture
    def widget():
        if not built:
            built["widget"] = lesson_objects(name, widget_cell)[variable]
        w = built["widget"]
        w.reset.click()
        yield w
        w.reset.click()

    return widget


def refuse(monkeypatch, cls, method, what):
    """Make every call of ``cls.method`` raise ``ValueError("<what> refused for the test")``
    (undone by monkeypatch); return the real method, to put back within the test."""
    real = getattr(cls, method)

    def refused(self, *args, **kwargs):
        raise ValueError(f"{what} refused for the test")

    monkeypatch.setattr(cls, method, refused)
    return real


def three_positions(slider):
    """Start, middle and end of a slider's range (log sliders: the exponents' middle)."""
    lo, hi = slider.min, slider.max
    values = (lo, 0.5 * (lo + hi), hi)
    if isinstance(slider, widgets.nurbs.ipywidgets.FloatLogSlider):
        return tuple(slider.base**v for v in values)
    return values


# ------------------------------------------------------------- lessons 2-4: the point mover

MOVERS = [
    ("02_bspline_curves.ipynb", "cell-31", "mover"),
    ("03_nurbs_curves.ipynb", "cell-22", "mover"),
    ("04_knot_insertion.ipynb", "cell-14", "mover"),
]


@pytest.fixture(scope="module", params=MOVERS, ids=[m[0][:2] for m in MOVERS])
def lesson_mover(request):
    name, cell, variable = request.param
    return lesson_objects(name, cell)[variable]


def test_mover_sliders_keep_local_control_and_come_back_to_rest(lesson_mover):
    mover = lesson_mover
    mover.reset.click()
    original = mover.original
    u = np.linspace(*original.domain, 801)
    rest_x, rest_y = mover.x.value, mover.y.value
    np.testing.assert_array_equal(mover.P[mover.index], [rest_x, rest_y])
    for slider, column in ((mover.x, 0), (mover.y, 1)):
        for value in three_positions(slider):
            slider.value = value
            assert mover.P[mover.index, column] == pytest.approx(value, abs=1e-12)
            assert mover.max_change_outside() <= TOL  # the lesson's claim: local control
            others = np.delete(np.arange(len(mover.P)), mover.index)
            np.testing.assert_array_equal(mover.P[others], original.P[others])
            assert mover.message.value == ""
        slider.value = rest_x if column == 0 else rest_y
    np.testing.assert_allclose(mover.curve(u), original(u), rtol=0, atol=1e-13)
    # the rest values lie on the sliders' grids, so the browser shows them unchanged
    for slider, rest in ((mover.x, rest_x), (mover.y, rest_y)):
        k = (rest - slider.min) / slider.step
        assert abs(k - round(k)) < 1e-6


def test_mover_every_point_through_the_dropdown(lesson_mover):
    mover = lesson_mover
    mover.reset.click()
    for i in (0, len(mover.P) // 2, len(mover.P) - 1):
        mover.point.value = i
        mover.y.value = mover.y.max
        assert mover.max_change_outside() <= TOL
    mover.reset.click()
    np.testing.assert_array_equal(mover.P, mover.original.P)


def test_mover_refused_value_keeps_the_picture_and_recovers(lesson_mover, monkeypatch):
    mover = lesson_mover
    mover.reset.click()
    mover.y.value = 0.5 * (mover.y.min + mover.y.max)
    picture, P, before = mover.image_bytes(), mover.P.copy(), mover.y.value
    cls = type(mover.curve)
    real = refuse(monkeypatch, cls, "with_points", "P")
    mover.y.value = mover.y.max
    assert "P refused for the test" in mover.message.value
    assert mover.image_bytes() == picture
    np.testing.assert_array_equal(mover.P, P)
    assert mover.y.value == before  # put back
    monkeypatch.setattr(cls, "with_points", real)
    mover.y.value = mover.y.min
    assert mover.message.value == "" and mover.image_bytes() != picture
    assert mover.P[mover.index, 1] == pytest.approx(mover.y.min)
    mover.reset.click()


# ------------------------------------------------------------- lesson 3: the weight sliders


lesson3_weights = resting_widget("03_nurbs_curves.ipynb", "cell-18", "sliders")


def test_weight_sliders_pull_locally_and_come_back(lesson3_weights):
    ws = lesson3_weights
    original = ws.original
    u = np.linspace(*original.domain, 801)
    for i, slider in enumerate(ws.sliders):
        a, b = original.support_interval(i)
        outside = (u < a) | (u > b)
        distances = []
        for value in three_positions(slider):
            slider.value = value
            assert ws.curve.w[i] == pytest.approx(value, rel=1e-12)
            np.testing.assert_array_equal(np.delete(ws.curve.w, i), np.delete(original.w, i))
            if outside.any():  # R_j changes only where N_{i,p} is nonzero
                np.testing.assert_allclose(ws.curve(u[outside]), original(u[outside]), atol=1e-13)
            distances.append(ws.distance(i))
        assert distances[0] > distances[1] > distances[2]  # a larger weight pulls closer
        slider.value = float(original.w[i])  # the rest value
        np.testing.assert_allclose(ws.curve(u), original(u), rtol=0, atol=1e-13)
    assert ws.message.value == ""


def test_weight_slider_refusal(lesson3_weights, monkeypatch):
    ws = lesson3_weights
    picture, w = ws.image_bytes(), ws.curve.w.copy()
    cls = type(ws.curve)
    real = refuse(monkeypatch, cls, "with_weights", "w")
    ws.sliders[2].value = 5.0
    assert "w refused for the test" in ws.message.value
    assert ws.image_bytes() == picture and ws.sliders[2].value == pytest.approx(w[2])
    np.testing.assert_array_equal(ws.curve.w, w)
    monkeypatch.setattr(cls, "with_weights", real)
    ws.sliders[2].value = 5.0
    assert ws.message.value == "" and ws.curve.w[2] == 5.0


# ------------------------------------------------------------- lesson 5: the surface weight


lesson5_slider = resting_widget("05_nurbs_surfaces.ipynb", "cell-21", "slider")


def test_surface_weight_pulls_locally_and_comes_back(lesson5_slider):
    s = lesson5_slider
    original = s.original
    i, j = s.index
    uu = np.linspace(*original.domain_u, 41)
    vv = np.linspace(*original.domain_v, 41)
    ku, kv = original.knots_u, original.knots_v
    outside_u = (uu < ku[i]) | (uu > ku[i + original.p + 1])
    outside_v = (vv < kv[j]) | (vv > kv[j + original.q + 1])
    distances = []
    for value in three_positions(s.slider):
        s.slider.value = value
        assert s.surface.w[i, j] == pytest.approx(value, rel=1e-12)
        if outside_u.any():
            np.testing.assert_allclose(
                s.surface(uu[outside_u], vv), original(uu[outside_u], vv), atol=1e-13
            )
        if outside_v.any():
            np.testing.assert_allclose(
                s.surface(uu, vv[outside_v]), original(uu, vv[outside_v]), atol=1e-13
            )
        distances.append(s.distance())
    assert distances[0] > distances[1] > distances[2]
    s.slider.value = float(original.w[i, j])
    np.testing.assert_allclose(s.surface(uu, vv), original(uu, vv), rtol=0, atol=1e-13)
    assert s.message.value == ""


def test_surface_weight_refusal(lesson5_slider, monkeypatch):
    s = lesson5_slider
    picture = s.image_bytes()
    cls = type(s.surface)
    real = refuse(monkeypatch, cls, "with_weights", "w")
    s.slider.value = 4.0
    assert "w refused" in s.message.value and s.image_bytes() == picture
    assert s.slider.value == pytest.approx(float(s.original.w[s.index]))
    monkeypatch.setattr(cls, "with_weights", real)
    s.slider.value = 4.0
    assert s.message.value == "" and s.surface.w[s.index] == 4.0


# ------------------------------------------------------------- lesson 10: deformation sliders


@pytest.fixture(scope="module", params=["bar", "ant"])
def lesson10(request):
    if request.param == "bar":  # as the lesson builds it
        V, F = bar(size=(1.0, 1.0, 4.0), n=(4, 4, 24))
        d = widgets.deformation_sliders(V, F, title="bar, 1 x 1 x 4")
    else:
        scene = pytest.importorskip("geolab.viz.scene")
        V, F = scene.load_example_mesh("ant")
        d = widgets.deformation_sliders(V, F, axis="z", title="the ant")
    return d


def composed_jacobian(d, X):
    """J of the widget's composition at the points X (rest coordinates), by the chain rule."""
    o, keep, am = d.center, d.preserve_volume.value, d.amounts
    region = d._region_or_none()
    J = deformation.stretch_jacobian(X, am["stretch"], "z", o, keep)
    X = deformation.stretch(X, am["stretch"], "z", o, keep)
    J = deformation.taper_jacobian(X, am["taper"], "z", o) @ J
    X = deformation.taper(X, am["taper"], "z", o)
    J = deformation.twist_jacobian(X, am["twist"], "z", o) @ J
    X = deformation.twist(X, am["twist"], "z", o)
    return deformation.bend_jacobian(X, am["bend"], "z", o, region=region) @ J


def piece_volumes(V, F):
    """The signed volume of each connected piece of a closed mesh (the ant has 15)."""
    import scipy.sparse.csgraph

    _, label = scipy.sparse.csgraph.connected_components(geolab.adjacency_matrix(F, len(V)))
    tetra = np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])) / 6.0
    return np.bincount(label[F[:, 0]], tetra)


def assert_not_inverted(d):
    """Nothing turned over: det J > 0 at every vertex and face centroid; every closed piece
    keeps a positive volume; and on the bar (fine triangles) every deformed face normal lies on
    the side of Barr's transformed rest normal. (On the ant's long, thin triangles a flat chord
    under a strong twist can lean past 90 degrees from the smooth normal at its centroid
    without any fold, so that test is for the bar only.)"""
    centroids = d.original[d.F].mean(axis=1)
    assert np.linalg.det(composed_jacobian(d, d.original)).min() > 0
    J = composed_jacobian(d, centroids)
    assert np.linalg.det(J).min() > 0
    assert piece_volumes(d.V, d.F).min() > 0
    if len(d.original) == 418:  # the bar
        barr = geolab.transform_normals(J, face_normals(d.original, d.F))
        assert np.einsum("ij,ij->i", barr, face_normals(d.V, d.F)).min() > 0
    check_mesh(d.V, d.F)


def assert_inside_the_box(d):
    ax = d.view.axes
    for k, lim in enumerate((ax.get_xlim(), ax.get_ylim(), ax.get_zlim())):
        assert lim[0] < d.V[:, k].min() and d.V[:, k].max() < lim[1]


def test_each_slider_start_middle_end(lesson10):
    d = lesson10
    d.reset.click()
    np.testing.assert_array_equal(d.V, d.original)  # the rest pose
    volume = signed_volume(d.original, d.F)
    for name, slider in d.sliders.items():
        for value in three_positions(slider):
            slider.value = value
            assert d.message.value == ""
            np.testing.assert_allclose(d.V, d.deformed(), rtol=0, atol=0)
            assert_not_inverted(d)
            assert_inside_the_box(d)
            if name == "stretch":
                assert signed_volume(d.V, d.F) == pytest.approx((1 + value) * volume, rel=1e-12)
        slider.value = 0.0
        np.testing.assert_array_equal(d.V, d.original)
    d.preserve_volume.value = True
    for value in three_positions(d.sliders["stretch"]):  # the volume kept, as the lesson says
        d.sliders["stretch"].value = value
        assert signed_volume(d.V, d.F) == pytest.approx(volume, rel=1e-12)
    d.reset.click()
    np.testing.assert_array_equal(d.V, d.original)


def test_every_combination_of_ends_stays_valid(lesson10):
    d = lesson10
    ends = {name: (s.min, s.max) for name, s in d.sliders.items()}
    for keep, combination in itertools.product(
        (False, True), itertools.product(*(ends[n] for n in deformation_order()))
    ):
        d.reset.click()
        d.preserve_volume.value = keep
        for name, value in zip(deformation_order(), combination):
            slider = d.sliders[name]
            slider.value = slider.min if value < 0 else slider.max  # its end after fitting
        assert d.message.value == "" and d.refusals == 0
        assert_not_inverted(d)
        lo, hi = deformation.taper_limits(
            deformation.stretch(d.original, d.amounts["stretch"], "z", d.center, keep),
            "z",
            d.center,
        )
        assert lo < d.sliders["taper"].min and d.sliders["taper"].max < hi
    d.reset.click()


def test_region_slider_keeps_bend_valid_and_its_readout_whole(lesson10):
    d = lesson10
    d.reset.click()
    d.sliders["twist"].value = d.sliders["twist"].max
    d.sliders["bend"].value = d.sliders["bend"].max
    lo, hi = d.region.min, d.region.max
    for region in ((lo, hi), (lo, 0.5 * (lo + hi)), (0.5 * (lo + hi), hi), (lo, lo)):
        d.region.value = region
        assert d.message.value == ""
        assert_not_inverted(d)
        shown = d.region_readout.value
        assert f"{d.region.value[0]:.4g}" in shown and f"{d.region.value[1]:.4g}" in shown
    d.reset.click()


def test_rest_values_lie_on_the_slider_grids(lesson10):
    d = lesson10
    for slider in d.sliders.values():
        k = (0.0 - slider.min) / slider.step
        assert abs(k - round(k)) < 1e-9  # 0 is a grid point: the browser shows 0, not -0.001
    stretch = d.sliders["stretch"]
    k = (0.3 - stretch.min) / stretch.step
    assert abs(k - round(k)) < 1e-9  # and 0.3 is shown as 0.3


def test_a_refused_value_shows_its_message_and_keeps_the_picture(lesson10):
    d = lesson10
    d.reset.click()
    d.sliders["stretch"].value = d.sliders["stretch"].max
    picture, V = d.image_bytes(), d.V.copy()
    taper = d.sliders["taper"]
    limit = deformation.taper_limits(
        deformation.stretch(d.original, d.amounts["stretch"], "z", d.center), "z", d.center
    )[1]
    taper.max = 3 * limit  # a stale range, as a browser could send
    taper.value = 2 * limit  # refused by taper()
    assert "refused" in d.message.value and "amount" in d.message.value
    assert d.image_bytes() == picture
    np.testing.assert_array_equal(d.V, V)
    assert taper.value == 0.0  # put back to its last accepted value
    d.sliders["twist"].value = d.sliders["twist"].max  # and the widget keeps working
    assert d.message.value == ""
    assert d.image_bytes() != picture
    assert taper.max < limit  # its range fitted again
    assert_not_inverted(d)
    d.reset.click()
    np.testing.assert_array_equal(d.V, d.original)


def deformation_order():
    return widgets.deformation.DEFORMATION_ORDER


# ------------------------------------------------------------- lesson 5: drag a control point
@pytest.fixture(scope="module")
def lesson5_drag():
    return lesson_objects("05_nurbs_surfaces.ipynb", "drag-point")


@pytest.mark.parametrize("lift", [0.0, 0.5, 1.0])
def test_surface_drag_shows_the_nurbs_of_the_moved_net(lesson5_drag, lift):
    """The lesson's drag of P_3,2 at three heights: the view holds the rational sum of scipy's
    B-spline basis at the tessellation's (u_r, v_s), and nothing moved outside the support."""
    from scipy.interpolate import BSpline

    drag, surface = lesson5_drag["point_drag"], lesson5_drag["surface"]
    P = np.array(surface.P)
    P[3, 2] += [0.0, 0.0, lift]
    drag.view.simulate_drag(3 * 5 + 2, P[3, 2], target="points")
    Nu = BSpline.design_matrix(drag.u, surface.knots_u, 2).toarray()
    Nv = BSpline.design_matrix(drag.v, surface.knots_v, 2).toarray()
    w = surface.w
    expected = np.stack([Nu @ (w * P[..., c]) @ Nv.T for c in range(3)], axis=-1)
    expected = (expected / (Nu @ w @ Nv.T)[..., None]).reshape(-1, 3)
    assert abs(drag.view.vertices - expected).max() < 1e-12
    rest = surface.tessellate(30, 30)[0]
    inside_u = (drag.u >= 3) & (drag.u <= 6)  # [u_3, u_6] on the uniform knots 0, 1, ...
    inside_v = (drag.v >= 2) & (drag.v <= 5)
    outside = ~(inside_u[:, None] & inside_v[None, :]).ravel()
    assert abs(drag.view.vertices[outside] - rest[outside]).max() == 0.0
    if lift == 0.0:
        assert abs(drag.view.vertices - rest).max() < 1e-12
