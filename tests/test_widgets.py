"""Tests of geolab.viz.widgets, driven from code as a notebook user would drive them with the mouse.

Setting a slider's ``value`` runs the same callbacks as dragging it in JupyterLab, so these
tests check local control end to end: the curve held by the widget moves only on the support
[u_i, u_{i+p+1}] of the moved point, and exactly not at all elsewhere. The expected curves are
computed independently of the widget, from the readable recursion ``geolab.basis_function``.
"""

import json
import pathlib
import re

import numpy as np
import pytest

ipywidgets = pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")
from matplotlib.colors import to_rgba  # noqa: E402

from geolab import BSplineCurve, basis_function, uniform_knots  # noqa: E402
from geolab.viz import widgets  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
SANITIZE_CFG = ROOT / "tests" / "nbval_sanitize.cfg"


def notes_cubic():
    """The notes' cubic: 10 intervals, 7 control points (a seeded zig-zag)."""
    rng = np.random.default_rng(1)
    P = np.column_stack([np.arange(7.0), rng.uniform(-1, 1, 7)])
    return BSplineCurve(P, 3, uniform_knots(10))


def naive_curve(P, p, knots, u):
    """C(u) = sum_i N_{i,p}(u) P_i with the plain recursion (independent of the widget)."""
    return sum(basis_function(knots, i, p, u)[:, None] * P[i] for i in range(len(P)))


@pytest.fixture(scope="module")
def mover():
    """One widget for the module (building one renders a figure); each test resets it."""
    return widgets.control_point_mover(notes_cubic(), index=0)


@pytest.fixture
def fresh(mover):
    """The module's widget back at its start: P_0 chosen, the original points."""
    if mover.index != 0:
        mover.point.value = 0
    if mover.curve is not mover.original or mover.reference is not mover.original:
        mover.reset.click()
    return mover


def test_mover_holds_widgets_and_state(fresh):
    m = fresh
    assert isinstance(m.x, ipywidgets.FloatSlider) and isinstance(m.y, ipywidgets.FloatSlider)
    assert isinstance(m.point, ipywidgets.Dropdown)
    assert [label for label, _ in m.point.options] == [f"P_{i}" for i in range(7)]
    assert isinstance(m.widget, ipywidgets.VBox)
    np.testing.assert_array_equal(m.P, m.original.P)
    assert (m.x.value, m.y.value) == tuple(m.original.P[0])
    assert m.image_bytes().startswith(b"\x89PNG")


# first point (support clipped to [3, 4]), an inner one, the middle one (whole domain), last
@pytest.mark.parametrize("i", [0, 2, 3, 6])
def test_moving_a_slider_moves_the_curve_only_on_the_support(fresh, i):
    m = fresh
    m.point.value = i
    before = m.curve
    redraws = m.redraws
    dx = -0.5 * (before.P[i, 0] - m.x.min)  # half-way to the ends of the sliders' tracks
    dy = 0.5 * (m.y.max - before.P[i, 1])
    m.y.value = before.P[i, 1] + dy
    m.x.value = before.P[i, 0] + dx

    assert m.redraws == redraws + 2  # one redraw per slider change
    assert m.curve is not before
    expected_P = before.P.copy()
    expected_P[i] += (dx, dy)
    np.testing.assert_allclose(m.P, expected_P, atol=1e-12)

    # where the curve moved, compared with the naive formula on a dense grid
    knots, p = m.curve.knots, m.curve.p
    u = np.linspace(3.0, 7.0, 801)
    old = naive_curve(before.P, p, knots, u)
    new = naive_curve(m.P, p, knots, u)
    np.testing.assert_allclose(m.curve(u), new, atol=1e-12)
    a, b = max(knots[i], 3.0), min(knots[i + p + 1], 7.0)
    assert m.changed_interval == (a, b)
    outside = (u < a) | (u > b)
    inside = (u > a) & (u < b)
    # exactly unchanged outside: P_i does not enter the sum there at all
    assert np.array_equal(m.curve(u[outside]), before(u[outside]))
    assert np.max(np.abs(new[outside] - old[outside]), initial=0.0) < 1e-12
    assert np.all(np.linalg.norm(new[inside] - old[inside], axis=1) > 0)
    assert m.max_change_outside() == 0.0
    assert m.max_change_inside() > 0.05
    assert f"P_{i} = ({m.x.value:.2f}, {m.y.value:.2f})" in m.status.value
    assert "max change outside: 0.0" in m.status.value


def test_choosing_a_point_syncs_sliders_without_moving(fresh):
    m = fresh
    m.move(1.5, 2.0)
    moved = m.curve
    m.point.value = 4
    assert m.curve is moved  # selecting does not move anything
    assert (m.x.value, m.y.value) == tuple(moved.P[4])
    assert m.reference is moved  # the "before" of the figure is the curve at selection
    assert m.max_change_outside() == 0.0 and m.max_change_inside() == 0.0


def test_move_is_one_redraw_and_reset_restores(fresh):
    m = fresh
    m.point.value = 2
    r = m.redraws
    m.move(2.2, -0.5)
    assert m.redraws == r + 1
    np.testing.assert_allclose(m.P[2], (2.2, -0.5))
    m.reset.click()
    np.testing.assert_array_equal(m.P, m.original.P)
    assert (m.x.value, m.y.value) == tuple(m.original.P[2])


def test_sliders_reach_past_the_points_and_clip(fresh):
    m = fresh
    lo, hi = m.original.P.min(axis=0), m.original.P.max(axis=0)
    assert m.x.min < lo[0] and m.x.max > hi[0]
    assert m.y.min < lo[1] and m.y.max > hi[1]
    m.move(1e6, -1e6)  # a slider clips to its range, like a mouse at the end of the track
    np.testing.assert_allclose(m.P[0], (m.x.max, m.y.min))


def test_last_figure_is_white_labelled_and_uses_the_notation(fresh):
    m = fresh
    m.point.value = 3
    m.move(3.0, 1.0)
    ax_c, ax_b = m.figure.axes
    assert to_rgba(m.figure.get_facecolor()) == (1, 1, 1, 1)
    for ax in (ax_c, ax_b):
        assert to_rgba(ax.get_facecolor()) == (1, 1, 1, 1)
        assert ax.get_xlabel() and ax.get_ylabel()
    assert "$P_{3}$" in ax_c.get_title()
    assert ax_b.get_title() == r"$N_{3,3}(u)$ is zero outside $[u_{3},u_{7}]$"
    # the drawn new curve is the widget's current curve
    line = next(ln for ln in ax_c.get_lines() if ln.get_label() == "after")
    C = np.column_stack(line.get_data())
    np.testing.assert_allclose(C, m.curve(np.linspace(3, 7, len(C))), atol=1e-12)
    assert [t.get_text() for t in ax_c.texts] == [f"$P_{{{j}}}$" for j in range(7)]
    np.testing.assert_allclose(ax_c.texts[3].xy, (3.0, 1.0))


@pytest.mark.parametrize(
    "kwargs, word",
    [
        (dict(index=7), "index"),
        (dict(index=-1), "index"),
        (dict(index=1.5), "index"),
        (dict(slider_margin=-1), "slider_margin"),
    ],
)
def test_bad_input(kwargs, word):
    with pytest.raises(ValueError, match=word):
        widgets.control_point_mover(notes_cubic(), **kwargs)


def test_rejects_a_space_curve():
    curve = BSplineCurve(np.zeros((4, 3)), 1)
    with pytest.raises(ValueError, match="planar"):
        widgets.control_point_mover(curve)


# -- saved notebooks: the widget output and the sanitizer ------------------------------------


def sanitize_patterns():
    """The (regex, replace) pairs of tests/nbval_sanitize.cfg, read as nbval reads them."""
    from nbval.plugin import get_sanitize_patterns

    return get_sanitize_patterns(SANITIZE_CFG.read_text())


def sanitize(text):
    for regex, replace in sanitize_patterns():
        text = re.sub(regex, replace, text)
    return text


def saved_output(bundle):
    """A display output as nbformat writes it into an .ipynb file."""
    output = {"data": bundle, "metadata": {}, "output_type": "display_data"}
    return json.dumps(output, indent=1, sort_keys=True)


def test_display_bundle_has_a_short_stable_text(fresh):
    bundle = fresh._repr_mimebundle_()
    assert bundle["text/plain"] == repr(fresh)
    assert bundle["text/plain"].startswith("ControlPointMover(moving P_0 of 7")
    view = bundle["application/vnd.jupyter.widget-view+json"]
    assert view["model_id"] == fresh.widget.model_id


def test_sanitizer_covers_widget_model_ids(fresh):
    bundle = fresh._repr_mimebundle_()
    # the same output as another run would save it: only the (random) model id differs
    other = ipywidgets.VBox()
    rerun = dict(bundle)
    rerun["application/vnd.jupyter.widget-view+json"] = other._repr_mimebundle_()[
        "application/vnd.jupyter.widget-view+json"
    ]
    raw_a, raw_b = saved_output(bundle), saved_output(rerun)
    assert fresh.widget.model_id != other.model_id
    assert raw_a != raw_b and fresh.widget.model_id in raw_a
    assert sanitize(raw_a) == sanitize(raw_b)
    assert not re.search(r"[0-9a-f]{32}", sanitize(raw_a))
    # references between widget models, and an id printed as text
    ref = "IPY_MODEL_" + fresh.x.model_id
    assert sanitize(ref) == sanitize("IPY_MODEL_" + other.model_id)
    assert sanitize(f"model {fresh.x.model_id}") == "model MODEL_ID"


def test_saved_lesson_widget_output_is_sanitized():
    path = ROOT / "notebooks" / "02_bspline_curves.ipynb"
    nb = json.loads(path.read_text())
    outputs = [
        out
        for cell in nb["cells"]
        if cell["cell_type"] == "code"
        for out in cell.get("outputs", [])
        if "application/vnd.jupyter.widget-view+json" in out.get("data", {})
    ]
    assert outputs, "lesson 2 shows the control-point widget"
    for out in outputs:
        text = sanitize(json.dumps(out, indent=1))
        assert '"model_id": "MODEL_ID"' in text
        assert not re.search(r"[0-9a-f]{32}", text)
        assert "".join(out["data"]["text/plain"]).startswith("ControlPointMover(")


@pytest.mark.parametrize("name", ["curve", "original", "reference", "index", "redraws"])
def test_mover_state_is_read_only(mover, name):
    with pytest.raises(AttributeError):
        setattr(mover, name, getattr(mover, name))
