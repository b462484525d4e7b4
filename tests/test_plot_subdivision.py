"""Figures of subdivision curves: what they draw, and bad input."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import geolab  # noqa: E402
from geolab.viz import plot  # noqa: E402

P = np.array([[0.0, 0.0], [2.0, 0.0], [3.0, 1.5], [2.0, 3.0], [0.0, 3.0]])


@pytest.fixture(autouse=True)
def close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.mark.parametrize("scheme", geolab.CURVE_SCHEMES)
@pytest.mark.parametrize("closed", [True, False])
def test_step_draws_old_split_and_new_points(scheme, closed):
    Q = geolab.subdivide_curve(P, scheme, closed=closed)
    fig, ax = plot.plot_subdivision_step(P, Q, closed=closed, title=scheme)
    labels = [line.get_label() for line in ax.lines]
    assert labels == [r"control polygon $P_i$", r"split: edge midpoints $P_{i+1/2}$",
                      r"after the step: $Q_j$"]
    new = ax.lines[-1].get_xydata()
    assert np.allclose(new[: len(Q)], Q)
    assert len(new) == len(Q) + int(closed)  # a closed polygon is drawn back to Q_0
    assert fig.get_facecolor() == (1.0, 1.0, 1.0, 1.0)
    arrows = [t for t in ax.texts if getattr(t, "arrow_patch", None) is not None]
    if scheme == "four_point":  # only the edge points move off the split polygon
        assert len(arrows) == len(P) - int(not closed)


def test_levels_and_matrix():
    levels = [geolab.subdivide_curve(P, "cubic", k) for k in range(3)]
    curve = geolab.subdivision_limit_curve(P, "cubic")
    fig, ax = plot.plot_subdivision_levels(levels, limit=curve(np.linspace(*curve.domain, 50)))
    assert [len(line.get_xydata()) for line in ax.lines] == [50, 6, 11, 21]
    S = geolab.curve_subdivision_matrix(5, "four_point")
    fig, ax = plot.plot_subdivision_matrix(S)
    assert sorted({t.get_text() for t in ax.texts}) == ["-1/16", "1", "9/16"]
    assert len(ax.texts) == S.nnz


def test_bad_input():
    with pytest.raises(ValueError, match="^Q must be planar"):
        plot.plot_subdivision_step(P, np.zeros((4, 3)))
    with pytest.raises(ValueError, match="^closed"):
        plot.plot_subdivision_step(P, P, closed=1)
    with pytest.raises(ValueError, match="^S must be a 2-D"):
        plot.plot_subdivision_matrix(np.zeros(3))


def test_levels_legend_names_the_given_steps():
    # a widget draws the polygon and one level: the legend must name that level, not "l = 1"
    Q = geolab.subdivide_curve(P, "cubic", 4)
    fig, ax = plot.plot_subdivision_levels([P, Q], steps=[0, 4])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "$P_i$: 5 points", r"$\ell = 4$: 80 points"]
    fig, ax = plot.plot_subdivision_levels([P, P], steps=[0, 0])   # zero steps: still named
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "$P_i$: 5 points", r"$\ell = 0$: 5 points"]
    with pytest.raises(ValueError, match="^steps must give one level"):
        plot.plot_subdivision_levels([P, Q], steps=[0])
    with pytest.raises(ValueError, match="^steps must give one level"):
        plot.plot_subdivision_levels([P, Q], steps=[0, -1])


def test_step_labels_sit_away_from_the_neighbours():
    # each P_i label is offset away from the midpoint of its two neighbours (clear of the cut)
    fig, ax = plot.plot_subdivision_step(P, geolab.subdivide_curve(P, "chaikin"))
    labels = [t for t in ax.texts if t.get_text().startswith("$P_")]
    assert len(labels) == len(P)
    for i, text in enumerate(labels):
        offset = np.array(text.xyann)
        away = P[i] - (P[i - 1] + P[(i + 1) % len(P)]) / 2
        assert offset @ away > 0
