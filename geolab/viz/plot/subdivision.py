r"""Figures of subdivision curves (lesson 6): one step, several levels, the matrix of a step.

- :func:`plot_subdivision_step` draws the control polygon P_i, the new points put in the
  middle of every edge (the split), and where the step moves every point (arrows to Q_j);
- :func:`plot_subdivision_levels` draws the polygons of several steps over the limit curve;
- :func:`plot_subdivision_matrix` draws the sparse matrix S of one step (``Q = S @ P``) as a
  grid whose rows are the stencils, each weight written as a fraction.

They take arrays (from :func:`geolab.subdivide_curve` and
:func:`geolab.curve_subdivision_matrix`) and draw them; like the rest of :mod:`geolab.viz.plot`,
each takes an optional ``ax`` and returns ``(fig, ax)``.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ...checks import as_bool, as_points
from .style import STYLE, _figure_for, point_label

__all__ = ["plot_subdivision_step", "plot_subdivision_levels", "plot_subdivision_matrix"]


def _planar(P, name):
    pts = as_points(P, name)
    if pts.shape[1] != 2:
        raise ValueError(
            f"{name} must be planar (points of dimension 2) to be plotted, got "
            f"dimension {pts.shape[1]}"
        )
    return pts


def _ring(P, closed):
    """The polygon's points in drawing order, the first repeated at the end when closed."""
    return np.vstack([P, P[:1]]) if closed else P


def _plot_polygon(ax, P, closed, **style):
    """Draw the polygon through the points P (closed up if ``closed``), its points marked."""
    pts = _ring(P, closed)
    return ax.plot(pts[:, 0], pts[:, 1], marker="o", **style)


#: The look of the polygons before and after one step in :func:`plot_subdivision_step`:
#: line style, marker size, line width, colour (a key of STYLE), legend label, z-order.
_STEP_LOOKS = {
    "before": ("--", 7, 1.2, "polygon_color", r"control polygon $P_i$", 2),
    "after": ("-", 4, 1.6, "highlight_color", r"after the step: $Q_j$", 4),
}


def _plot_step_polygon(ax, P, closed, when):
    """Draw the polygon before or after the step (``when``) in its look of _STEP_LOOKS."""
    ls, ms, lw, color, label, zorder = _STEP_LOOKS[when]
    style = dict(ls=ls, ms=ms, lw=lw, color=STYLE[color], label=label, zorder=zorder)
    return _plot_polygon(ax, P, closed, **style)


def _split(P, closed):
    """P_0, P_1/2, P_1, P_3/2, ...: the polygon with every edge midpoint P_(i+1/2) inserted."""
    nxt = np.roll(P, -1, axis=0) if closed else P[1:]
    mids = (P[: len(nxt)] + nxt) / 2
    out = np.empty((len(P) + len(mids), P.shape[1]))
    out[0::2] = P
    out[1::2] = mids
    return out


def _outward(P, closed):
    """Unit directions pointing from each point away from the midpoint of its neighbours."""
    prv = np.roll(P, 1, axis=0)
    nxt = np.roll(P, -1, axis=0)
    if not closed:  # an end point has one neighbour: point away from it
        prv[0], nxt[-1] = 2 * P[0] - P[1], 2 * P[-1] - P[-2]
    away = P - (prv + nxt) / 2
    along = nxt - prv
    length = np.linalg.norm(away, axis=1)
    flat = length < 1e-9 * (1 + np.abs(P).max())  # a straight corner: turn off the line
    away[flat] = np.stack([-along[flat, 1], along[flat, 0]], axis=1)
    return away / np.maximum(np.linalg.norm(away, axis=1, keepdims=True), 1e-300)


def _finish_plane(ax, title, outside=False):
    """Equal axes labelled x, y, the title in the style's colour, and the legend (to the right
    of the axes when ``outside``, where it cannot cover a point or a label)."""
    ax.margins(0.12)  # room for the point labels inside the axes, clear of the title
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    if title is not None:
        ax.set_title(title, color=STYLE["textcolor"])
    if outside:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9)
    else:
        ax.legend(loc="best", fontsize=9)


def plot_subdivision_step(P, Q, closed=True, ax=None, title=None, labels=True, split=True):
    """One step of a subdivision curve: the polygon P_i, its split and the moved points Q_j.

    Parameters
    ----------
    P : (n+1, 2) array_like
        The control polygon before the step.
    Q : (m, 2) array_like
        The points after the step, in the order :func:`geolab.subdivide_curve` returns them.
    closed : bool
    ax : Axes, optional
    title : str, optional
    labels : bool
        Write ``$P_i$`` beside the old points.
    split : bool
        Also draw the midpoints P_(i+1/2) of the edges and, when Q has one point per point of
        the split polygon P_0, P_1/2, P_1, P_3/2, … (the cubic and four-point rules), an arrow
        from each to where the step moves it.

    Returns
    -------
    fig, ax
    """
    P = _planar(P, "P")
    Q = _planar(Q, "Q")
    closed = as_bool(closed, "closed")
    fig, ax = _figure_for(ax)
    _plot_step_polygon(ax, P, closed, "before")
    if labels:
        for i, ((x, y), (dx, dy)) in enumerate(zip(P, _outward(P, closed))):
            # away from the corner's two neighbours: where the cut-off curve does not go
            ax.annotate(
                point_label(i),
                (x, y),
                xytext=(13 * dx, 13 * dy),
                textcoords="offset points",
                ha="center",
                va="center",
                color=STYLE["textcolor"],
                fontsize=11,
            )
    if split:
        S = _split(P, closed)
        ax.plot(
            S[1::2, 0],
            S[1::2, 1],
            ls="none",
            marker="s",
            ms=6,
            mfc="white",
            color=STYLE["curve_color"],
            label=r"split: edge midpoints $P_{i+1/2}$",
            zorder=3,
        )
        if len(S) == len(Q):
            moved = np.linalg.norm(Q - S, axis=1) > 1e-12 * (1 + np.abs(S).max())
            for start, end in zip(S[moved], Q[moved]):
                ax.annotate(
                    "",
                    end,
                    start,
                    arrowprops=dict(arrowstyle="->", lw=1.0, color=STYLE["highlight_color"]),
                )
    _plot_step_polygon(ax, Q, closed, "after")
    _finish_plane(ax, title, outside=True)
    return fig, ax


def plot_subdivision_levels(
    levels, closed=True, limit=None, ax=None, title=None, limit_label="limit curve", steps=None
):
    """The polygons of several subdivision steps, coarse to fine, over the limit curve.

    Parameters
    ----------
    levels : sequence of (m_k, 2) arrays
        The polygon after 0, 1, 2, … steps.
    closed : bool
    limit : (s, 2) array_like, optional
        Points of the limit curve (e.g. the B-spline sampled densely), drawn as a line.
    ax : Axes, optional
    title, limit_label : str, optional
    steps : sequence of int, optional
        The level ℓ of each polygon, for its legend entry (default 0, 1, 2, …); level 0 is
        the control polygon P_i.

    Returns
    -------
    fig, ax
    """
    closed = as_bool(closed, "closed")
    count = len(levels)
    if steps is None:
        steps = range(count)
    steps = [int(s) for s in steps]
    if len(steps) != count or any(s < 0 for s in steps):
        raise ValueError(
            f"steps must give one level >= 0 per polygon of levels ({count}), got {steps}"
        )
    fig, ax = _figure_for(ax)
    if limit is not None:
        C = _planar(limit, "limit")
        ax.plot(C[:, 0], C[:, 1], color="black", lw=3.0, alpha=0.25, label=limit_label, zorder=1)
    for k, (Pk, step) in enumerate(zip(levels, steps)):
        shade = k / max(count - 1, 1)
        _plot_polygon(
            ax,
            _planar(Pk, f"levels[{k}]"),
            closed,
            ms=max(6 - 1.2 * step, 1.5),
            lw=1.0 + 0.3 * min(step, 3),
            color=STYLE["colors"][k % len(STYLE["colors"])],
            alpha=0.5 + 0.5 * shade,
            ls="--" if k == 0 else "-",
            label=(
                rf"$\ell = {step}$: {len(Pk)} points" if step or k else rf"$P_i$: {len(Pk)} points"
            ),
            zorder=2 + k,
        )
    _finish_plane(ax, title)
    return fig, ax


def plot_subdivision_matrix(S, ax=None, title=None, fractions=True):
    """The matrix S of one step drawn as a grid: row j is the stencil of new point Q_j.

    Parameters
    ----------
    S : (m, n+1) sparse matrix or array
        From :func:`geolab.curve_subdivision_matrix`.
    ax : Axes, optional
    title : str, optional
    fractions : bool
        Write every nonzero weight in its cell as a fraction (e.g. ``9/16``).

    Returns
    -------
    fig, ax
    """
    A = S.toarray() if hasattr(S, "toarray") else np.asarray(S, dtype=float)
    if A.ndim != 2:
        raise ValueError(f"S must be a 2-D matrix, got shape {A.shape}")
    m, n = A.shape
    fig, ax = _figure_for(ax, figsize=(1.0 + 0.55 * n, 0.8 + 0.32 * m))
    bound = max(np.abs(A).max(), 1e-300)
    ax.imshow(A, cmap="RdBu_r", vmin=-bound, vmax=bound, aspect="auto", interpolation="nearest")
    if fractions:
        for j, i in zip(*np.nonzero(A)):
            text = str(Fraction(float(A[j, i])).limit_denominator(1 << 20))
            ax.text(
                i,
                j,
                text,
                ha="center",
                va="center",
                fontsize=8,
                color="white" if abs(A[j, i]) > 0.6 * bound else "black",
            )
    ax.set_xticks(range(n))
    ax.set_xticklabels([point_label(i) for i in range(n)])
    ax.set_yticks(range(m))
    ax.set_yticklabels([f"$Q_{{{j}}}$" for j in range(m)], fontsize=8)
    ax.set_xlabel("old point (column $i$)")
    ax.set_ylabel("new point (row $j$)")
    ax.grid(False)
    if title is not None:
        ax.set_title(title, color=STYLE["textcolor"])
    return fig, ax
