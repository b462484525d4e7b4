"""Tests of geolab.viz.plot: the shared style, and that the figures draw what geolab computes.

The drawn data are compared with the readable recursion ``geolab.basis_function`` and with
direct curve evaluation, so a figure that shows the wrong function fails here.
"""

import subprocess
import sys

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402

import geolab  # noqa: E402
from geolab import BSplineCurve, basis_function, uniform_knots, valid_domain  # noqa: E402
from geolab.viz import plot  # noqa: E402

WHITE = (1.0, 1.0, 1.0, 1.0)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def notes_cubic():
    """The notes' cubic: 10 intervals, 7 control points (a seeded zig-zag)."""
    rng = np.random.default_rng(0)
    P = np.column_stack([np.arange(7.0), rng.uniform(-1, 1, 7)])
    return BSplineCurve(P, 3, uniform_knots(10))


def legend_texts(ax):
    return [t.get_text() for t in ax.get_legend().get_texts()]


def assert_styled(fig, ax):
    assert to_rgba(fig.get_facecolor()) == WHITE
    assert to_rgba(ax.get_facecolor()) == WHITE
    assert ax.get_xlabel() and ax.get_ylabel()


def test_import_geolab_does_not_load_matplotlib():
    code = "import sys, geolab; print('matplotlib' in sys.modules, 'ipywidgets' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


@pytest.mark.parametrize("managed", [True, False])
def test_new_figure_is_white_and_styled(managed):
    fig, axes = plot.new_figure(1, 2, managed=managed)
    assert to_rgba(fig.get_facecolor()) == WHITE
    assert len(axes) == 2
    for ax in axes:
        assert to_rgba(ax.get_facecolor()) == WHITE
    # un-managed figures are not tracked by pyplot
    assert (fig.number in plt.get_fignums()) if managed else not hasattr(fig, "number")


def test_labels_use_the_notes_notation():
    assert plot.basis_label(0, 2) == r"$N_{0,2}(u)$"
    assert plot.basis_label(12, 3) == r"$N_{12,3}(u)$"
    assert plot.point_label(3) == r"$P_{3}$"


@pytest.mark.parametrize("p", [0, 1, 2, 3])
def test_plot_basis_draws_every_function_of_the_recursion(p):
    knots = uniform_knots(8)
    fig, ax = plot.plot_basis(knots, p)
    assert_styled(fig, ax)
    assert ax.get_xlabel() == "$u$"
    assert f"p={p}" in ax.get_title()
    n_basis = len(knots) - p - 1
    a, b = valid_domain(knots, p)
    assert legend_texts(ax) == [rf"domain $[u_{{{p}}}, u_{{{8 - p}}}]$"] + [
        plot.basis_label(i, p) for i in range(n_basis)
    ]
    lines = [ln for ln in ax.get_lines() if ln.get_label().startswith("$N_")]
    assert len(lines) == n_basis
    for i, line in enumerate(lines):
        u, y = (np.asarray(v, dtype=float) for v in line.get_data())
        ok = np.isfinite(y)
        assert np.all(np.isnan(y[np.isnan(u)]))  # breaks between intervals, no vertical jumps
        np.testing.assert_allclose(y[ok], basis_function(knots, i, p, u[ok]), atol=1e-12)
    # the shaded domain is [u_p, u_{k-p}]
    (band,) = [patch for patch in ax.patches if patch.get_label().startswith("domain")]
    x0, x1 = band.get_x(), band.get_x() + band.get_width()
    assert (x0, x1) == (a, b)


def test_plot_basis_draws_each_function_on_its_support():
    knots = uniform_knots(6)
    for p in (0, 2):
        _fig, ax = plot.plot_basis(knots, p)
        for i, line in enumerate(ln for ln in ax.get_lines()):
            u, y = (np.asarray(v, dtype=float) for v in line.get_data())
            drawn = np.isfinite(y)
            assert u[drawn].min() >= i and u[drawn].max() <= i + p + 1
            assert u[drawn].max() - u[drawn].min() > (p + 1) * 0.99  # the whole support
            if p == 0:
                assert set(np.unique(y[drawn])) == {1.0}  # piecewise constant


def test_plot_basis_into_given_axes_and_subset():
    fig, axes = plot.new_figure(1, 2)
    out_fig, out_ax = plot.plot_basis([0, 1, 2, 3, 4], 1, ax=axes[1], indices=[2], domain=False)
    assert out_fig is fig and out_ax is axes[1]
    assert legend_texts(out_ax) == [r"$N_{2,1}(u)$"]


def test_plot_basis_without_trimmed_domain_draws_no_band():
    _fig, ax = plot.plot_basis([0, 1, 2, 3], 2)  # a single N_{0,2}: k = 3 < 2p + 1
    assert legend_texts(ax) == [r"$N_{0,2}(u)$"]
    assert not ax.patches


@pytest.mark.parametrize(
    "kwargs, word",
    [
        (dict(knots=[0, 2, 1, 3], p=1), "knots"),
        (dict(knots=[0, 1, 2, 3], p=-1), "p"),
        (dict(knots=[0, 1, 2, 3], p=1, indices=[5]), "indices"),
        (dict(knots=[0, 1, 2], p=2), "knots"),
    ],
)
def test_plot_basis_bad_input(kwargs, word):
    with pytest.raises(ValueError, match=word):
        plot.plot_basis(**kwargs)


def test_plot_curve_draws_the_curve_and_labelled_polygon():
    curve = notes_cubic()
    fig, ax = plot.plot_curve(curve)
    assert_styled(fig, ax)
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("$x$", "$y$")
    assert r"N_{i,3}(u)" in ax.get_title() and "P_i" in ax.get_title()
    assert [t.get_text() for t in ax.texts] == [plot.point_label(i) for i in range(7)]
    for text, point in zip(ax.texts, curve.P):
        np.testing.assert_array_equal(text.xy, point)
    by_label = {ln.get_label(): ln for ln in ax.get_lines()}
    polygon = np.column_stack(by_label["control polygon"].get_data())
    np.testing.assert_array_equal(polygon, curve.P)
    C = np.column_stack(by_label["$C(u)$"].get_data())
    u = np.linspace(*curve.domain, len(C))
    np.testing.assert_allclose(C, curve(u), atol=1e-12)
    np.testing.assert_allclose(C[[0, -1]], curve([3.0, 7.0]), atol=1e-12)  # the domain's ends


def test_plot_curve_segments_follow_segment_intervals():
    curve = notes_cubic()
    _fig, ax = plot.plot_curve(curve, segments=True, control_polygon=False)
    assert not ax.texts
    labels = legend_texts(ax)
    assert labels == [rf"$s_{{{j}}}$: $u \in [{j + 3}, {j + 4}]$" for j in range(4)]
    for j, line in enumerate(ax.get_lines()):
        (a, b), _idx = curve.segment(j)
        C = np.column_stack(line.get_data())
        np.testing.assert_allclose(C, curve(np.linspace(a, b, len(C))), atol=1e-12)
    assert len({ln.get_color() for ln in ax.get_lines()}) == 4


def test_plot_curve_rejects_non_planar():
    curve = BSplineCurve(np.zeros((4, 3)), 1)
    with pytest.raises(ValueError, match="planar"):
        plot.plot_curve(curve)


def test_local_control_figure():
    before = notes_cubic()
    P = before.P.copy()
    P[5] += (0.3, 1.0)
    after = before.with_points(P)
    fig, (ax_c, ax_b) = plot.plot_local_control(before, after, 5)
    assert to_rgba(fig.get_facecolor()) == WHITE
    for ax in (ax_c, ax_b):
        assert_styled(fig, ax)
    assert "$P_{5}$" in ax_c.get_title()
    assert ax_b.get_title() == r"$N_{5,3}(u)$ is zero outside $[u_{5},u_{9}]$"
    assert legend_texts(ax_b) == [r"$N_{5,3}(u)$", r"support of $N_{5,3}(u)$"]
    # the highlighted part is the new curve on [u_5, u_9] clipped to the domain = [5, 7]
    (hl,) = [ln for ln in ax_c.get_lines() if ln.get_label().startswith(r"$u\in")]
    H = np.column_stack(hl.get_data())
    np.testing.assert_allclose(H, after(np.linspace(5.0, 7.0, len(H))), atol=1e-12)


def test_update_local_control_matches_a_fresh_drawing():
    before = notes_cubic()
    _fig, _axes, artists = plot.draw_local_control(before, before, 2)
    P = before.P.copy()
    P[2] = (2.5, 1.5)
    after = before.with_points(P)
    plot.update_local_control(artists, after, 2)
    _, _, fresh = plot.draw_local_control(before, after, 2, axes=plot.new_figure(1, 2)[1])
    for key in ("curve", "highlight", "polygon", "ring"):
        np.testing.assert_allclose(
            np.column_stack(artists[key].get_data()), np.column_stack(fresh[key].get_data())
        )
    assert [t.xy for t in artists["labels"]] == [t.xy for t in fresh["labels"]]


def test_plot_basis_and_curve_on_clamped_knots():
    knots = geolab.clamped_knots(6, 3)  # repeated end knots: zero-length intervals are skipped
    _, ax = plot.plot_basis(knots, 3)
    (band,) = ax.patches
    assert (band.get_x(), band.get_x() + band.get_width()) == (0.0, 1.0)
    for i, line in enumerate(ln for ln in ax.get_lines()):
        u, y = (np.asarray(v, dtype=float) for v in line.get_data())
        ok = np.isfinite(y)
        np.testing.assert_allclose(y[ok], basis_function(knots, i, 3, u[ok]), atol=1e-12)
    curve = BSplineCurve(np.column_stack([np.arange(6.0), np.sin(np.arange(6.0))]), 3, knots)
    _fig, ax = plot.plot_curve(curve, segments=True)
    assert legend_texts(ax)[1:] == [
        rf"$s_{{{j}}}$: $u \in [{a:g}, {b:g}]$"
        for j, ((a, b), _) in enumerate(curve.segment(j) for j in range(curve.n_segments))
    ]


def test_plot_functions_count_samples_as_sample_does():
    from geolab import NurbsCurve

    curve = BSplineCurve(np.array([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0.0]]), 3)
    _u, C = curve.sample(37)
    _, ax = plot.plot_curve(curve, n=37, control_polygon=False)
    line = ax.get_lines()[0]
    assert np.allclose(np.column_stack([line.get_xdata(), line.get_ydata()]), C)
    rational = NurbsCurve(curve.P, [1, 2, 1, 1, 1], 3)
    _, ax = plot.plot_rational_basis(rational, n=25)
    assert all(len(line.get_xdata()) == 25 for line in ax.get_lines())
    assert np.allclose(ax.get_lines()[0].get_xdata(), rational.sample(25)[0])
    # the default: SAMPLES_PER_INTERVAL per segment, plus the end point
    _, ax = plot.plot_curve(curve, control_polygon=False)
    assert len(ax.get_lines()[0].get_xdata()) == plot.SAMPLES_PER_INTERVAL * curve.n_segments + 1
    # segments share the same samples (and each has its two ends)
    _fig, ax = plot.plot_curve(curve, n=37, segments=True, control_polygon=False)
    total = sum(len(line.get_xdata()) for line in ax.get_lines())
    assert 37 <= total <= 37 + 2 * curve.n_segments


def test_plot_basis_spreads_its_sample_count_over_the_intervals():
    knots = [0, 0, 1, 2, 2, 3]  # 3 non-empty intervals
    _fig, ax = plot.plot_basis(knots, 1, n=30, domain=False)
    u = ax.get_lines()[0].get_xdata()
    assert np.count_nonzero(np.isfinite(u)) == 30


def test_indicator_basis_marks_closed_and_open_ends():
    _fig, ax = plot.plot_indicator_basis([0, 1, 2, 2])  # last interval empty
    # an end marker is filled where the value is taken: at u_i for every N_{i,0}; at the
    # right end only for the last non-empty interval [1, 2]
    filled_at_one, open_at_one = [], []
    for line in ax.get_lines():
        if line.get_marker() != "o":
            continue
        x, y = line.get_xdata()[0], line.get_ydata()[0]
        if y % 1.6 == 1.0 or np.isclose(y % 1.6, 1.0):
            (open_at_one if line.get_markerfacecolor() == "white" else filled_at_one).append(x)
    assert sorted(filled_at_one) == [0, 1, 2] and sorted(open_at_one) == [1]


def test_counting_figure_draws_k_minus_p_functions():
    _fig, ax = plot.plot_counting(6, 3)
    names = [t.get_text() for t in ax.get_legend().get_texts()]
    assert names == [f"$N_{{{i},3}}(u)$" for i in range(3)]
    with pytest.raises(ValueError, match="k"):
        plot.plot_counting(3, 3)


def test_untrimmed_sum_is_the_basis_times_the_points():
    P = np.array([[0, 0], [1, 2], [2, -1], [3, 2.0]])
    knots = uniform_knots(6)
    u = np.linspace(0, 6, 13)
    expected = np.array(
        [
            [sum(basis_function(knots, i, 2, [x])[0] * P[i, d] for i in range(4)) for d in range(2)]
            for x in u
        ]
    )
    assert np.allclose(plot.untrimmed_points(P, 2, knots, u), expected, atol=1e-12)


def test_basis_pieces_figure_draws_each_piece_where_it_is_the_basis_function():
    _fig, ax = plot.plot_basis_pieces([0, 1, 2, 3], 0, 2, n=90)
    solid = [line for line in ax.get_lines() if line.get_linestyle() == "-"]
    assert len(solid) == 3
    for j, line in enumerate(solid):
        x, y = line.get_xdata(), line.get_ydata()
        assert x.min() == pytest.approx(j) and x.max() == pytest.approx(j + 1)
        inner = (x > j) & (x < j + 1)
        assert np.allclose(y[inner], basis_function([0, 1, 2, 3], 0, 2, x[inner]), atol=1e-12)


def test_insertion_detail_counts_removed_and_new_points():
    from geolab import insert_knot

    P = np.array([[0, 0], [1, 1.5], [2.5, 2.2], [4, 2.4], [5.5, 2.2], [7, 1.5], [8, 0]])
    curve = BSplineCurve(P, 3, uniform_knots(10))
    refined = insert_knot(curve, 5.5)
    _fig, (whole, zoom) = plot.plot_insertion_detail(curve, refined, 5.5)
    assert zoom.get_title() == "close-up: 2 old points replaced by 3 new ones"
    assert whole.get_legend() is None and zoom.get_legend() is not None
    removed = next(line for line in zoom.get_lines() if line.get_marker() == "X")
    assert np.allclose(np.column_stack(removed.get_data()), P[[3, 4]])
    x0, x1 = zoom.get_xlim()
    assert x0 < 3.75 and x1 > 5.75 and x1 - x0 < 8  # a close-up around the change


def test_tessellation_views_show_the_grid_as_quads_and_triangles():
    pytest.importorskip("pyvista")
    from geolab import grid_quads, quads_to_triangles
    from geolab.viz import scene

    u, v = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 3), indexing="ij")
    V = np.column_stack([u.ravel(), v.ravel(), (u * v).ravel()])
    Q = grid_quads(4, 3)
    F = quads_to_triangles(Q)
    plotter = scene.quads_view(V, Q, F)
    try:
        quads = plotter.actors["quads"].mapper.dataset
        assert quads.n_cells == len(Q) == 6 and "surface" not in plotter.actors
        assert all(quads.get_cell(c).n_points == 4 for c in range(quads.n_cells))
    finally:
        plotter.close()
    plotter = scene.grid_points_view(V, F)
    try:
        assert plotter.actors["samples"].mapper.dataset.n_points == len(V)
    finally:
        plotter.close()
