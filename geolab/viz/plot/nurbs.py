r"""Figures of lessons 3 and 4: NURBS curves, their weights, and knot insertion.

A NURBS curve is drawn like a B-spline curve, with each control point's weight w_i written
under it (:func:`plot_nurbs_curve`); :func:`plot_rational_basis` draws the functions
Ñ_{i,p}(u) = w_i N_{i,p}(u) / sum_i' w_i' N_{i',p}(u) on the domain, and
:func:`plot_weight_family` overlays the curves obtained for several values of one w_i.
:func:`plot_knot_insertion` shows a curve with its old control points P_i and the new ones
Q_i after inserting a knot (the curve itself does not change).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import matplotlib
import numpy as np

from ...checks import as_index
from .curves import plot_control_polygon, plot_curve
from .style import STYLE, _basis_axes, _figure_for, _legend, color, ring, sample_count, style_axes

if TYPE_CHECKING:
    from collections.abc import Sequence

    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ...splines._curve import Curve
    from ...splines.nurbs_curve import NurbsCurve


__all__ = [
    "weight_label",
    "rational_label",
    "plot_nurbs_curve",
    "plot_rational_basis",
    "plot_weight_family",
    "plot_knot_insertion",
]


def weight_label(i: int, j: int | None = None) -> str:
    r"""The notes' name of a weight in mathtext: ``'$w_{3}$'``, or ``'$w_{1,2}$'`` for a surface."""
    return rf"$w_{{{i}}}$" if j is None else rf"$w_{{{i},{j}}}$"


def rational_label(i: int, p: int) -> str:
    r"""The name of a rational basis function, ``'$\tilde N_{2,3}(u)$'`` (Ñ_{i,p} = w_i N_{i,p} /
    Σ_i' w_i' N_{i',p}; the course keeps R for rotations and ℓ for subdivision levels)."""
    return rf"$\tilde N_{{{i},{p}}}(u)$"


#: The rational formula of a NURBS curve, in mathtext, for titles.
NURBS_CURVE_FORMULA = r"$C(u)=\sum_i \frac{w_i\,N_{i,%d}(u)}{\sum_{i'} w_{i'}\,N_{i',%d}(u)}\,P_i$"


def _annotate_weights(ax, P, w, skip=()):
    """Write ``w_i = ...`` under each control point P_i (except the indices in ``skip``)."""
    for i, ((x, y), wi) in enumerate(zip(P, w)):
        if i in skip:
            continue
        ax.annotate(
            rf"$w_{{{i}}}={wi:.3g}$",
            (x, y),
            xytext=(6, -14),
            textcoords="offset points",
            color=STYLE["polygon_color"],
            fontsize=9,
        )


def plot_nurbs_curve(
    curve: NurbsCurve,
    ax: Axes | None = None,
    control_polygon: bool = True,
    weights: bool = True,
    n: int | None = None,
    label: str | None = None,
    **kwargs: Any,
) -> tuple[Figure, Axes]:
    r"""Draw a planar NURBS curve with its control polygon and the weight w_i of each P_i.

    Parameters
    ----------
    curve : NurbsCurve
        A curve with points of dimension 2 (anything with ``P``, ``w``, ``p``, ``domain``,
        ``n_segments`` and ``__call__``).
    ax : Axes, optional
    control_polygon : bool
        Draw the control polygon with its points labelled ``$P_i$``.
    weights : bool
        Write ``$w_i=…$`` under each control point.
    n : int, optional
        Number of sample points on the domain (as ``curve.sample(n)``); by default
        ``SAMPLES_PER_INTERVAL`` per segment.
    label : str, optional
        Legend text for the curve.
    **kwargs
        Passed to ``ax.plot`` for the curve.

    Returns
    -------
    fig, ax

    Examples
    --------
    >>> from geolab import NurbsCurve
    >>> curve = NurbsCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [1, 3, 1, 1], p=3)
    >>> fig, ax = plot_nurbs_curve(curve)
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('$x$', '$y$')
    """
    fig, ax = plot_curve(curve, ax=ax, control_polygon=control_polygon, n=n, label=label, **kwargs)
    if control_polygon and weights:
        _annotate_weights(ax, curve.P, curve.w)
    style_axes(ax, title=NURBS_CURVE_FORMULA % (curve.p, curve.p))
    return fig, ax


def plot_rational_basis(
    curve: NurbsCurve,
    ax: Axes | None = None,
    n: int | None = None,
    legend: bool = True,
    highlight: int | None = None,
) -> tuple[Figure, Axes]:
    r"""Draw the rational basis functions Ñ_{i,p}(u) = w_i N_{i,p}(u) / Σ_i' w_i' N_{i',p}(u).

    They are drawn on the curve's trimmed domain, where they sum to one.

    Parameters
    ----------
    curve : NurbsCurve
    ax : Axes, optional
    n : int, optional
        Number of sample points on the domain (as ``curve.sample(n)``); by default
        ``SAMPLES_PER_INTERVAL`` per segment.
    legend : bool
    highlight : int, optional
        Draw Ñ_{i,p} for this i in bold.

    Returns
    -------
    fig, ax
    """
    n = sample_count(n, curve.n_segments)
    fig, ax = _figure_for(ax)
    u = np.linspace(*curve.domain, n)
    R = curve.rational_basis(u)
    p = curve.p
    for i in range(R.shape[1]):
        bold = highlight is not None and i == highlight
        ax.plot(
            u,
            R[:, i],
            color=color(i),
            lw=STYLE["linewidth"] * (2 if bold else 1),
            label=rational_label(i, p) + (rf" ($w_{{{i}}}={curve.w[i]:.3g}$)" if bold else ""),
        )
    title = rf"$\tilde N_{{i,{p}}}(u)=w_i N_{{i,{p}}}(u)\,/\,\sum_{{i'}} w_{{i'}} N_{{i',{p}}}(u)$"
    _basis_axes(ax, *curve.domain, 1.05, rf"$\tilde N_{{i,{p}}}(u)$", title, legend)
    return fig, ax


def plot_weight_family(
    curve: NurbsCurve,
    i: int,
    weights: Sequence[float],
    ax: Axes | None = None,
    n: int | None = None,
    cmap: str = "viridis",
) -> tuple[Figure, Axes]:
    r"""The same curve drawn for several values of one weight w_i, with P_i marked.

    Parameters
    ----------
    curve : NurbsCurve
        Planar; its other weights are kept.
    i : int
        The weight that varies.
    weights : sequence of float
        The values of w_i to draw (each > 0).
    ax : Axes, optional
    n : int, optional
        Number of sample points on the domain (as ``curve.sample(n)``); by default
        ``SAMPLES_PER_INTERVAL`` per segment.
    cmap : str
        Colour map running over ``weights``.

    Returns
    -------
    fig, ax
    """
    i = as_index(i, "i", curve.P.shape[0])
    fig, ax = _figure_for(ax)
    plot_control_polygon(curve.P, ax=ax)
    cm = matplotlib.colormaps[cmap]
    values = list(weights)
    for k, wi in enumerate(values):
        w = np.array(curve.w, dtype=float)
        w[i] = wi
        plot_curve(
            curve.with_weights(w),
            ax=ax,
            control_polygon=False,
            n=n,
            color=cm(k / max(len(values) - 1, 1)),
            label=rf"$w_{{{i}}}={wi:g}$",
        )
    ax.plot(*curve.P[i], **ring())
    style_axes(ax, title=rf"raising $w_{{{i}}}$ pulls $C(u)$ towards $P_{{{i}}}$")
    _legend(ax)
    return fig, ax


def plot_knot_insertion(
    before: Curve,
    after: Curve,
    u_new: float | None = None,
    ax: Axes | None = None,
    moved: int | None = None,
    reference: Curve | None = None,
    title: str | None = None,
) -> tuple[Figure, Axes]:
    r"""A curve before and after knot insertion: both control polygons, the curve, the new knot.

    The old points are labelled ``$P_i$`` (grey), the new ones ``$Q_i$``, a point in both
    polygons once, ``$P_i = Q_j$``. With ``reference``
    (the curve before a new point was moved) the figure shows the third picture of the notes:
    the refined curve after adjusting a control point, over the unchanged one.

    Parameters
    ----------
    before : BSplineCurve or NurbsCurve
        The original curve (its polygon is drawn dashed, grey).
    after : BSplineCurve or NurbsCurve
        The refined curve (its polygon is drawn in the highlight colour).
    u_new : float, optional
        The inserted knot: the curve point C(ū) is marked.
    ax : Axes, optional
    moved : int, optional
        Index of a moved new control point Q_i, circled.
    reference : curve, optional
        Drawn dotted under ``after`` (for example the curve before moving Q_i).
    title : str, optional

    Returns
    -------
    fig, ax
    """
    fig, ax = _figure_for(ax)
    from .insertion import label_polygons

    plot_control_polygon(
        before.P,
        ax=ax,
        labels=False,
        color=STYLE["reference_color"],
        label=r"original polygon $P_i$",
    )
    plot_control_polygon(
        after.P,
        ax=ax,
        labels=False,
        color=STYLE["highlight_color"],
        ls="-",
        lw=1.0,
        label=r"new polygon $Q_i$",
    )
    label_polygons(ax, before.P, after.P)  # one label per spot: a kept point reads P_i = Q_j
    if reference is not None:
        plot_curve(
            reference,
            ax=ax,
            control_polygon=False,
            color=STYLE["reference_color"],
            ls=":",
            label="before moving",
        )
    plot_curve(after, ax=ax, control_polygon=False, label=r"$C(u)$")
    if u_new is not None:
        ax.plot(*after(u_new), "s", ms=8, color="black", label=rf"$C(\bar u)$, $\bar u={u_new:g}$")
    if moved is not None:
        ax.plot(*after.P[moved], **ring("black"))
    style_axes(ax, title=title or "knot insertion: new control points, same curve")
    _legend(ax)
    return fig, ax
