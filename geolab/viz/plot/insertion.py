r"""The knot-insertion figures of lesson 4: which control points go, which come, which stay.

:func:`label_polygons` names the points of a polygon before (P_i) and after (Q_i) an insertion
without writing two labels on one spot: a point that survives gets one label ``P_i = Q_j``.
:func:`plot_insertion_detail` draws one Boehm step twice, the whole curve and a close-up of the
part of the polygon that changed: the removed points P_i crossed out, the new points Q_i filled.
"""

from __future__ import annotations

import numpy as np

from .style import STYLE, _figure_for, new_figure, style_axes


def _matches(before, after):
    """For each point of ``after``, the index of an equal point of ``before`` (or -1)."""
    before, after = np.asarray(before, float), np.asarray(after, float)
    scale = max(float(np.ptp(before, axis=0).max()), 1.0)
    d = np.linalg.norm(after[:, None, :] - before[None, :, :], axis=2)
    best = d.argmin(axis=1)
    return np.where(d[np.arange(len(after)), best] <= 1e-12 * scale, best, -1)


def label_polygons(ax, before, after, fontsize=10):
    r"""Label old points ``$P_i$`` (grey, above) and new ones ``$Q_j$`` (below), once each.

    A point present in both polygons (a control point that the insertion kept) gets the one
    label ``$P_i = Q_j$``.

    Returns
    -------
    kept : list of (i, j)
        The pairs with P_i = Q_j.
    """
    match = _matches(before, after)
    kept = [(int(i), j) for j, i in enumerate(match) if i >= 0]
    kept_old = {i for i, _ in kept}
    for i, (x, y) in enumerate(np.asarray(before, float)):
        if i not in kept_old:
            ax.annotate(
                rf"$P_{{{i}}}$",
                (x, y),
                xytext=(-6, 8),
                textcoords="offset points",
                ha="right",
                color=STYLE["reference_color"],
                fontsize=fontsize,
            )
    for j, (x, y) in enumerate(np.asarray(after, float)):
        text = rf"$P_{{{match[j]}}} = Q_{{{j}}}$" if match[j] >= 0 else rf"$Q_{{{j}}}$"
        ax.annotate(
            text,
            (x, y),
            xytext=(6, -16),
            textcoords="offset points",
            color=STYLE["highlight_color"],
            fontsize=fontsize,
        )
    return kept


def _draw_step(ax, before, after, u_bar, fontsize):
    from .curves import plot_curve

    P, Q = np.asarray(before.P, float), np.asarray(after.P, float)
    match = _matches(P, Q)
    kept_old = set(int(i) for i in match if i >= 0)
    removed = [i for i in range(len(P)) if i not in kept_old]
    new = [j for j in range(len(Q)) if match[j] < 0]
    ax.plot(
        P[:, 0], P[:, 1], "--", color=STYLE["reference_color"], lw=1.2, label=r"old polygon $P_i$"
    )
    ax.plot(
        Q[:, 0], Q[:, 1], "-", color=STYLE["highlight_color"], lw=1.2, label=r"new polygon $Q_j$"
    )
    keep = sorted(kept_old)
    ax.plot(
        P[keep, 0], P[keep, 1], "o", color=STYLE["polygon_color"], ms=6, label=r"kept: $P_i = Q_j$"
    )
    ax.plot(
        P[removed, 0],
        P[removed, 1],
        "X",
        color="black",
        ms=10,
        label=f"removed: {len(removed)} old points",
    )
    ax.plot(
        Q[new, 0],
        Q[new, 1],
        "D",
        color=STYLE["highlight_color"],
        ms=7,
        label=f"new: {len(new)} points $Q_j$",
    )
    plot_curve(after, ax=ax, control_polygon=False, label=r"$C(u)$ (unchanged)")
    ax.plot(
        *after(u_bar),
        "s",
        ms=8,
        color="black",
        mfc="white",
        mew=1.5,
        label=rf"$C(\bar u)$, $\bar u={u_bar:g}$",
    )
    label_polygons(ax, P, Q, fontsize=fontsize)
    return removed, new


def plot_insertion_detail(before, after, u_bar, axes=None, margin=0.35):
    r"""One knot insertion: the whole curve (left) and a close-up of what changed (right).

    Removed old control points are crossed out, new ones drawn as filled diamonds, kept points
    labelled ``P_i = Q_j``; the curve (the same before and after) and C(ū) are drawn in both.

    Parameters
    ----------
    before, after : BSplineCurve or NurbsCurve
        The curve before and after inserting ū (planar).
    u_bar : float
        The inserted knot.
    axes : (Axes, Axes), optional
    margin : float
        Space around the changed points in the close-up, as a fraction of their extent.

    Returns
    -------
    fig, (ax_whole, ax_zoom)

    Examples
    --------
    >>> import numpy as np
    >>> from geolab import BSplineCurve, insert_knot
    >>> c = BSplineCurve(np.array([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1.]]), 3)
    >>> fig, (a, b) = plot_insertion_detail(c, insert_knot(c, 4.5), 4.5)
    >>> b.get_title()
    'close-up: 2 old points replaced by 3 new ones'
    """
    if axes is None:
        fig, axes = new_figure(
            1, 2, figsize=STYLE["wide_figsize"], gridspec_kw={"width_ratios": [1, 1.2]}
        )
    else:
        fig, _ = _figure_for(axes[0])
    ax_whole, ax_zoom = axes
    removed, new = _draw_step(ax_whole, before, after, u_bar, fontsize=9)
    ax_whole.set_aspect("equal", adjustable="datalim")
    style_axes(
        ax_whole,
        xlabel=r"$x$",
        ylabel=r"$y$",
        title=rf"knot $\bar u = {u_bar:g}$ inserted: {len(before.P)} $\to$ "
        rf"{len(after.P)} control points",
    )
    if ax_whole.get_legend() is not None:  # one legend, beside the close-up
        ax_whole.get_legend().remove()
    _draw_step(ax_zoom, before, after, u_bar, fontsize=11)
    changed = np.vstack([np.asarray(before.P, float)[removed], np.asarray(after.P, float)[new]])
    lo, hi = changed.min(axis=0), changed.max(axis=0)
    pad = margin * np.maximum(hi - lo, 0.2 * max(float((hi - lo).max()), 1e-9))
    ax_zoom.set_xlim(lo[0] - pad[0], hi[0] + pad[0])
    ax_zoom.set_ylim(lo[1] - 1.5 * pad[1], hi[1] + 1.5 * pad[1])
    ax_zoom.set_aspect("auto")
    # no equal aspect here: the close-up is stretched to fill its axes (an affine stretch
    # keeps the new points on the legs of the old polygon)
    style_axes(
        ax_zoom,
        xlabel=r"$x$",
        ylabel=r"$y$",
        title=f"close-up: {len(removed)} old points replaced by {len(new)} new ones",
    )
    ax_zoom.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=9)
    return fig, axes


__all__ = ["label_polygons", "plot_insertion_detail"]
