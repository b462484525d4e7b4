"""What the learner sees in lessons 6 and 7: every control of every widget driven through its
start, middle and end, with the geometry checked against what the lesson says it shows.

Lesson 6, "Try it" (:class:`geolab.viz.widgets.subdivision.CurveSubdivisionSteps`): the point
counts the lesson states ((n+1)·2^ℓ closed; 2^ℓ·n + 1 open for the cubic and four-point rules,
2^ℓ·(n − 1) + 2 for Chaikin's), the legend naming the level shown, the four-point rule keeping
the old points, open polygons keeping their ends, and a picture that is not blank, changes with
the slider and keeps its axis label and legend inside the image.

Lesson 7, the steps slider (:class:`geolab.viz.scene.loop.SubdivisionSteps`): the vertex and face
counts per level (#V' = #V + #E, #F' = 4 #F), the levels equal to ``loop_subdivide``, and a
picture of the rendering's own size (720 × 540, never stretched) that is not blank and changes
with the slider.
"""

import io

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import geolab

pytest.importorskip("ipywidgets")

import itertools

from geolab.viz.widgets.subdivision import CurveSubdivisionSteps

# the lesson's polygons (lesson 6, cells "the idea" and "open polygons")
P = np.array([[0.0, 0.0], [3.0, -0.5], [5.0, 1.0], [4.5, 3.5], [2.5, 2.5], [1.0, 4.0], [-1.0, 2.0]])
P_OPEN = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0], [7.0, 3.0]])
MAX_STEPS = 6
POSITIONS = (0, MAX_STEPS // 2, MAX_STEPS)  # start, middle, end of the slider


def image(png):
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(float)


def assert_not_blank(pixels):
    # not one colour, and a real share of the picture drawn (not white)
    assert pixels.std() > 10
    drawn = np.any(pixels < 200, axis=2).mean()
    assert 0.005 < drawn < 0.9


def lesson6_count(scheme, closed, ell):
    """The counts lesson 6 states, written out (not from geolab)."""
    n = (len(P) if closed else len(P_OPEN)) - 1
    if closed:
        return (n + 1) * 2**ell
    if scheme == "chaikin":
        return 2**ell * (n - 1) + 2
    return 2**ell * n + 1


@pytest.fixture(scope="module")
def try_it():
    return CurveSubdivisionSteps(P, P_OPEN, max_steps=MAX_STEPS, scheme="cubic", steps=2)


def test_try_it_starts_as_the_lesson_says(try_it):
    assert try_it.steps.min == 0 and try_it.steps.max == MAX_STEPS
    assert try_it.legend_texts() == ["$P_i$: 7 points", r"$\ell = 2$: 28 points"]


@pytest.mark.parametrize("opened", [False, True])
@pytest.mark.parametrize("scheme", geolab.CURVE_SCHEMES)
def test_try_it_every_scheme_and_step(try_it, scheme, opened):
    try_it.open.value = opened
    try_it.scheme.value = scheme
    polygon = P_OPEN if opened else P
    pictures = []
    for ell in POSITIONS:
        try_it.steps.value = ell
        result = try_it.result
        count = lesson6_count(scheme, not opened, ell)
        assert (
            len(result)
            == count
            == geolab.subdivided_point_count(len(polygon), scheme, ell, closed=not opened)
        )
        # the legend names the level shown and its count (it used to say l = 1 always)
        assert try_it.legend_texts() == [
            f"$P_i$: {len(polygon)} points",
            rf"$\ell = {ell}$: {count} points",
        ]
        # the figure draws what was computed: the last line is the result (closed: back to start)
        drawn = try_it.view.axes.lines[-1].get_xydata()
        assert np.array_equal(drawn[: len(result)], result)
        assert len(drawn) == len(result) + (0 if opened else 1)
        if scheme == "four_point":  # interpolating: the old points are kept exactly
            kept = result[:: 2**ell]
            assert np.array_equal(kept[: len(polygon)], polygon)
        if opened:  # the end points are kept by every scheme
            assert np.array_equal(result[0], polygon[0])
            assert np.array_equal(result[-1], polygon[-1])
        pixels = image(try_it.view.image.value)
        assert_not_blank(pixels)
        pictures.append(pixels)
    assert all(np.abs(a - b).mean() > 0.05 for a, b in itertools.pairwise(pictures))


def test_try_it_keeps_labels_and_legend_inside_the_picture(try_it):
    # the y-axis label was cut off with "open polygon" ticked
    for opened in (False, True):
        try_it.open.value = opened
        for ell in POSITIONS:
            try_it.steps.value = ell
            fig, ax = try_it.view.figure, try_it.view.axes
            renderer = fig.canvas.get_renderer()
            width, height = fig.canvas.get_width_height()
            # the y label sits left of the tick labels: inside the picture, they are too
            for artist in (ax.yaxis.label, ax.xaxis.label, ax.title, ax.get_legend()):
                box = artist.get_window_extent(renderer)
                assert box.x0 >= -0.5 and box.y0 >= -0.5, artist
                assert box.x1 <= width + 0.5 and box.y1 <= height + 0.5, artist
            assert image(try_it.view.image.value).shape[:2] == (height, width)


def test_try_it_steps_never_offer_a_refused_value(try_it):
    # every slider value is accepted by subdivide_curve for both polygons and all schemes
    for opened in (False, True):
        try_it.open.value = opened
        for scheme in geolab.CURVE_SCHEMES:
            try_it.scheme.value = scheme
            for ell in range(try_it.steps.min, try_it.steps.max + 1):
                try_it.steps.value = ell
                assert np.isfinite(try_it.result).all()


# ---- lesson 7 ------------------------------------------------------------------------------


def lesson7_mesh():
    """The lesson mesh: the octahedron split once at its edge midpoints, then stretched."""
    V, F = geolab.octahedron()
    _, F0 = geolab.loop_matrix(F, len(V))
    V0 = np.vstack([V, V[geolab.edges(F)].mean(axis=1)]) * np.array([1.15, 1.0, 1.4])
    return V0, F0


@pytest.fixture(scope="module")
def steps_widget():
    pytest.importorskip("pyvista")
    from geolab.viz.scene.loop import SubdivisionSteps

    V0, F0 = lesson7_mesh()
    return SubdivisionSteps(V0, F0, max_steps=4, title="lesson mesh")


def test_steps_widget_counts_and_levels(steps_widget):
    V0, F0 = lesson7_mesh()
    assert (len(V0), len(F0)) == (18, 32)
    for ell in range(1, 5):
        before_V, before_F = steps_widget.levels[ell - 1], steps_widget.faces[ell - 1]
        # #V' = #V + #E and #F' = 4 #F, with #E counted from the faces directly
        n_edges = len(
            {tuple(sorted(e)) for f in before_F for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
        )
        assert steps_widget.counts(ell) == (len(before_V) + n_edges, 4 * len(before_F))
        V_ell, F_ell = geolab.loop_subdivide(V0, F0, steps=ell)
        assert np.abs(steps_widget.levels[ell] - V_ell).max() < 1e-13
        assert np.array_equal(steps_widget.faces[ell], F_ell)
    assert [steps_widget.counts(ell) for ell in range(5)] == [
        (18, 32),
        (66, 128),
        (258, 512),
        (1026, 2048),
        (4098, 8192),
    ]


def test_steps_widget_slider_start_middle_end(steps_widget):
    box = steps_widget.widget
    slider, picture = box.children
    assert (slider.min, slider.max) == (0, 4)
    width, height = steps_widget.window_size
    # shown at its own size at most, keeping its proportions: never stretched to the cell
    assert picture.layout.max_width == f"{width}px"
    assert picture.layout.height == "auto" and picture.layout.object_fit == "contain"
    shown = []
    for ell in (0, 2, 4):
        slider.value = ell
        assert picture.value == steps_widget.render(ell)
        pixels = image(picture.value)
        assert pixels.shape[:2] == (height, width)
        assert_not_blank(pixels)
        shown.append(pixels)
    assert all(np.abs(a - b).mean() > 0.05 for a, b in itertools.pairwise(shown))


# ------------------------------------------------------------- lesson 7: drag a control vertex
@pytest.mark.parametrize("out", [0.0, 0.25, 0.5])
def test_loop_drag_of_the_lesson_mesh_follows_s3_v0(out):
    """The lesson's drag: a corner of valence 4 pulled out by 0, 25 and 50 %; the view shows
    loop_subdivide of the moved mesh, only the rows of column i of S_3 travel, and no triangle
    of the surface turns over against the rest surface (trimesh's normals)."""
    import trimesh

    from geolab.viz.widgets.drag3d import LoopControlDrag

    V0, F0 = lesson7_mesh()
    control = LoopControlDrag(V0, F0, steps=3, picture=False)
    i = int(np.flatnonzero(geolab.valence(F0, len(V0)) == 4)[0])
    sent = control.view.simulate_drag(i, V0[i] * (1 + out), target="points")
    moved = V0.copy()
    moved[i] = V0[i] * (1 + out)
    V3, F3 = geolab.loop_subdivide(moved, F0, steps=3)
    rest3 = geolab.loop_subdivide(V0, F0, steps=3)[0]
    assert np.array_equal(control.F, F3)
    assert abs(control.view.vertices - V3).max() < 1e-13
    support = control.S[:, i].nnz
    assert sent["changed"] <= support + 1 < len(V3)  # the column's rows, and the point itself
    n = trimesh.Trimesh(control.view.vertices, F3, process=False).face_normals
    n0 = trimesh.Trimesh(rest3, F3, process=False).face_normals
    assert np.all(np.einsum("ij,ij->i", n, n0) > 0)
    assert f"column {i} of S_3 has {support} nonzeros" in control.text
