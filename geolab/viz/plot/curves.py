r"""Figures of lessons 1 and 2: basis functions, B-spline curves and local control.

:func:`plot_basis` draws each N_{i,p}(u) on its support, knot interval by knot interval (so
jumps at repeated knots are not joined by vertical strokes); :func:`plot_control_polygon` and
:func:`plot_curve` draw P_0 ... P_n and C(u), optionally segment by segment. The local-control
figure (:func:`plot_local_control`) puts a curve before and after moving one P_i next to the
basis functions, with the support ``[u_i, u_{i+p+1}]`` of N_{i,p} marked on both sides;
:func:`draw_local_control` and :func:`update_local_control` split it into a first drawing and
cheap updates, for the control-point widget.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ...checks import as_degree, as_index, as_knots, check_knots_for_degree
from ...splines.basis import basis_functions
from ...splines.knots import valid_domain
from .style import (
    STYLE,
    _basis_axes,
    _figure_for,
    _legend,
    basis_label,
    color,
    new_figure,
    point_label,
    ring,
    sample_count,
    shade_interval,
    style_axes,
)

if TYPE_CHECKING:
    from collections.abc import Iterable, Sequence

    from matplotlib.axes import Axes
    from matplotlib.figure import Figure, SubFigure
    from numpy.typing import ArrayLike

    from ...splines._curve import Curve


__all__ = [
    "plot_basis",
    "plot_control_polygon",
    "plot_curve",
    "highlight_parameter_interval",
    "plot_local_control",
    "draw_local_control",
    "update_local_control",
]

#: Plots draw each knot interval on its interior, pulled in by this fraction of its length at
#: both ends, so a discontinuous function (degree 0, repeated knots) is drawn piece by piece,
#: with its value from inside the interval, instead of with vertical jumps.
_INSET = 1e-9


def _interval_samples(knots, n):
    """Parameters inside every non-empty knot interval, with NaN breaks between intervals.

    Returns ``u`` (with NaNs) and ``finite`` (the mask of real parameters).
    """
    a, b = knots[:-1], knots[1:]
    keep = b > a
    a, b = a[keep], b[keep]
    s = np.linspace(_INSET, 1 - _INSET, n)
    u = a[:, None] + (b - a)[:, None] * s[None, :]
    u = np.concatenate([u, np.full((u.shape[0], 1), np.nan)], axis=1).ravel()
    return u, np.isfinite(u)


def plot_basis(
    knots: ArrayLike,
    p: int,
    ax: Axes | None = None,
    domain: bool = True,
    indices: Iterable[int] | None = None,
    legend: bool = True,
    n: int | None = None,
) -> tuple[Figure, Axes]:
    r"""Draw the basis functions N_{i,p} over the whole knot range, each on its support.

    Parameters
    ----------
    knots : (k+1,) array_like
        Non-decreasing knots.
    p : int
        Degree (the notes' "order p").
    ax : Axes, optional
        Draw into this axes; a new styled figure by default.
    domain : bool
        Shade the trimmed domain ``[u_p, u_{k-p}]`` (when the knots leave one).
    indices : iterable of int, optional
        Which N_{i,p} to draw; all ``k - p`` by default.
    legend : bool
        Add a legend with the names ``$N_{i,p}(u)$``.
    n : int, optional
        Number of sample points over the knot range, shared out between the non-empty
        intervals (each gets at least 2); by default ``SAMPLES_PER_INTERVAL`` per interval.

    Returns
    -------
    fig, ax

    Examples
    --------
    >>> fig, ax = plot_basis([0, 1, 2, 3, 4, 5], 2)
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['domain $[u_{2}, u_{3}]$', '$N_{0,2}(u)$', '$N_{1,2}(u)$', '$N_{2,2}(u)$']
    """
    p = as_degree(p)
    t = as_knots(knots)
    check_knots_for_degree(t, p)
    n_basis = t.size - p - 1
    if indices is None:
        indices = range(n_basis)
    indices = [as_index(i, "indices", n_basis) for i in indices]
    intervals = int(np.count_nonzero(np.diff(t) > 0))
    n = sample_count(n, intervals)
    fig, ax = _figure_for(ax)

    u, finite = _interval_samples(t, max(2, -(-n // intervals)))
    N = np.full((u.size, n_basis), np.nan)
    N[finite] = basis_functions(t, p, u[finite])
    if domain:
        try:
            a, b = valid_domain(t, p)
        except ValueError:
            pass  # no trimmed domain for these knots: nothing to shade
        else:
            shade_interval(ax, a, b, label=rf"domain $[u_{{{p}}}, u_{{{t.size - 1 - p}}}]$")
    for i in indices:
        # each function on its support [u_i, u_{i+p+1}] only: outside it is zero, and drawing
        # all those zeros would pile the functions' colours up along the axis
        y = np.where((u >= t[i]) & (u <= t[i + p + 1]), N[:, i], np.nan)
        ax.plot(u, y, color=color(i), lw=STYLE["linewidth"], label=basis_label(i, p))
    distinct = np.unique(t)
    if distinct.size <= 16:
        ax.set_xticks(distinct)
    title = rf"basis functions $N_{{i,{p}}}(u)$ of degree $p={p}$"
    _basis_axes(ax, t[0], t[-1], 1.1, rf"$N_{{i,{p}}}(u)$", title, legend)
    return fig, ax


def _planar(P, what):
    if P.shape[1] != 2:
        raise ValueError(
            f"{what} must be planar (points of dimension 2) to be plotted, got "
            f"dimension {P.shape[1]}"
        )


def plot_control_polygon(
    P: ArrayLike,
    ax: Axes | None = None,
    labels: bool = True,
    color: str | None = None,
    **kwargs: Any,
) -> tuple[Figure, Axes]:
    """Draw the control polygon P_0 P_1 ... P_n, each vertex labelled ``$P_i$``.

    Parameters
    ----------
    P : (n+1, 2) array_like
        Control points as rows.
    ax : Axes, optional
    labels : bool
        Write ``$P_i$`` next to each point.
    color : optional
        Line and marker colour; ``STYLE["polygon_color"]`` by default.
    **kwargs
        Passed to ``ax.plot`` (e.g. ``alpha``, ``ls``).

    Returns
    -------
    fig, ax
    """
    P = np.asarray(P, dtype=float)
    if P.ndim != 2:
        raise ValueError(f"P must be a 2-D array of points as rows, got shape {P.shape}")
    _planar(P, "P")
    fig, ax = _figure_for(ax)
    c = STYLE["polygon_color"] if color is None else color
    style = dict(ls="--", marker="o", ms=6, lw=1.2, color=c, label="control polygon")
    style.update(kwargs)
    ax.plot(P[:, 0], P[:, 1], **style)
    if labels:
        for i, (x, y) in enumerate(P):
            ax.annotate(
                point_label(i),
                (x, y),
                xytext=(6, 6),
                textcoords="offset points",
                color=STYLE["textcolor"],
                fontsize=11,
            )
    return fig, ax


def plot_curve(
    curve: Curve,
    ax: Axes | None = None,
    control_polygon: bool = True,
    segments: bool = False,
    n: int | None = None,
    label: str | None = None,
    **kwargs: Any,
) -> tuple[Figure, Axes]:
    r"""Draw a planar curve C(u) on its domain, optionally its control polygon and segments.

    Parameters
    ----------
    curve : BSplineCurve (or any object with ``P``, ``p``, ``knots``, ``domain``,
        ``n_segments``, ``segment(j)`` and ``__call__``, such as a NURBS curve)
        A curve with points of dimension 2.
    ax : Axes, optional
    control_polygon : bool
        Draw the control polygon with its points labelled ``$P_i$``.
    segments : bool
        Colour each segment s_j (one non-empty knot interval of the domain) separately and
        list them in the legend as ``$s_j$: $u \in [a, b]$``.
    n : int, optional
        Number of sample points on the domain, as ``curve.sample(n)`` (shared out between
        the segments); by default ``SAMPLES_PER_INTERVAL`` per segment.
    label : str, optional
        Legend text for the curve (when ``segments`` is False).
    **kwargs
        Passed to ``ax.plot`` for the curve.

    Returns
    -------
    fig, ax

    Examples
    --------
    >>> from geolab import BSplineCurve
    >>> fig, ax = plot_curve(BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], 3))
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('$x$', '$y$')
    """
    _planar(curve.P, "curve")
    n = sample_count(n, curve.n_segments)
    fig, ax = _figure_for(ax)
    if control_polygon:
        plot_control_polygon(curve.P, ax=ax)
    u = np.linspace(*curve.domain, n)  # the n points of curve.sample(n)
    if segments:
        for j in range(curve.n_segments):
            (a, b), _ = curve.segment(j)
            # the samples on s_j, and its two ends, so that the segments meet
            C = curve(np.unique(np.concatenate([[a], u[(u >= a) & (u <= b)], [b]])))
            ax.plot(
                C[:, 0],
                C[:, 1],
                color=color(j),
                lw=STYLE["linewidth"] + 0.5,
                label=rf"$s_{{{j}}}$: $u \in [{a:g}, {b:g}]$",
                **kwargs,
            )
    else:
        C = curve(u)
        style = dict(
            color=STYLE["curve_color"],
            lw=STYLE["linewidth"],
            label=r"$C(u)$" if label is None else label,
        )
        style.update(kwargs)
        ax.plot(C[:, 0], C[:, 1], **style)
    ax.set_aspect("equal", adjustable="datalim")
    a, b = curve.domain
    style_axes(
        ax,
        xlabel=r"$x$",
        ylabel=r"$y$",
        title=rf"$C(u)=\sum_i N_{{i,{curve.p}}}(u)\,P_i$, $u\in[{a:g},{b:g}]$",
    )
    _legend(ax)
    return fig, ax


def highlight_parameter_interval(
    curve: Curve, a: float, b: float, ax: Axes | None = None, label: str | None = None, n: int = 200
) -> tuple[Figure, Axes]:
    """Draw the part of a planar curve with ``a <= u <= b`` as a wide translucent band."""
    fig, ax = _figure_for(ax)
    C = curve(np.linspace(a, b, n))
    ax.plot(
        C[:, 0],
        C[:, 1],
        color=STYLE["highlight_color"],
        alpha=STYLE["highlight_alpha"],
        lw=4 * STYLE["linewidth"],
        solid_capstyle="round",
        label=label,
        zorder=1,
    )
    return fig, ax


def plot_local_control(
    before: Curve,
    after: Curve,
    i: int,
    axes: Sequence[Axes] | None = None,
    fig: Figure | None = None,
) -> tuple[Figure | SubFigure, tuple[Axes, Axes]]:
    r"""Local control: the curve before and after moving P_i, and the support of N_{i,p}.

    Left: both curves, with the part of the new curve on ``u in [u_i, u_{i+p+1}]`` highlighted
    and both control polygons. Right: the basis functions on the domain, N_{i,p} in bold and
    its support shaded. Outside that interval the two curves coincide.

    Parameters
    ----------
    before, after : BSplineCurve
        The same knots and degree; ``after`` differs from ``before`` in P_i only (not checked:
        the figure is meant to show what happens).
    i : int
        The index of the moved point.
    axes : (Axes, Axes), optional
        Draw into these two axes (they are cleared first); otherwise a new figure.
    fig : Figure, optional
        The figure of ``axes`` (for un-managed figures).

    Returns
    -------
    fig, (ax_curve, ax_basis)

    Examples
    --------
    >>> import numpy as np
    >>> from geolab import BSplineCurve
    >>> before = BSplineCurve(np.array([[0, 0], [1, 2], [2, 0], [3, 2], [4, 0]], float), 2)
    >>> P = before.P.copy(); P[0] = (0, 1)
    >>> fig, (ax_c, ax_b) = plot_local_control(before, before.with_points(P), 0)
    >>> ax_b.get_title()
    '$N_{0,2}(u)$ is zero outside $[u_{0},u_{3}]$'
    """
    fig, axes, _ = draw_local_control(before, after, i, axes=axes, fig=fig)
    return fig, axes


def draw_local_control(
    before: Curve,
    after: Curve,
    i: int,
    axes: Sequence[Axes] | None = None,
    fig: Figure | None = None,
) -> tuple[Figure | SubFigure, tuple[Axes, Axes], dict[str, Any]]:
    """:func:`plot_local_control`, also returning the artists that depend on ``after.P``.

    Returns
    -------
    fig, (ax_curve, ax_basis), artists
        ``artists`` is a dict: ``"curve"`` and ``"highlight"`` (Line2D of the new curve and its
        highlighted part), ``"polygon"`` (Line2D), ``"labels"`` (list of the ``$P_j$``
        annotations), ``"ring"`` (Line2D marking P_i). :func:`update_local_control` moves them,
        which is much faster than drawing everything again.
    """
    i = as_index(i, "i", after.P.shape[0])
    if axes is None:
        fig, axes = new_figure(1, 2, gridspec_kw={"width_ratios": [1.25, 1]})
    else:
        for ax in axes:
            ax.clear()
        fig = axes[0].figure if fig is None else fig
    ax_c, ax_b = axes
    p, t = after.p, after.knots
    a, b = after.support_interval(i)
    u = _local_samples(after)
    C0 = before(u)
    ax_c.plot(
        C0[:, 0],
        C0[:, 1],
        color=STYLE["reference_color"],
        lw=STYLE["linewidth"],
        ls=":",
        label="before",
    )
    plot_control_polygon(
        before.P, ax=ax_c, labels=False, color=STYLE["reference_color"], alpha=0.6, label=None
    )
    _, ax_c = highlight_parameter_interval(
        after,
        a,
        b,
        ax=ax_c,
        label=rf"$u\in[u_{{{i}}},u_{{{i + p + 1}}}]\cap$domain = [{a:g}, {b:g}]",
    )
    artists: dict[str, Any] = {"highlight": ax_c.lines[-1]}
    C1 = after(u)
    (artists["curve"],) = ax_c.plot(
        C1[:, 0], C1[:, 1], color=STYLE["curve_color"], lw=STYLE["linewidth"], label="after"
    )
    plot_control_polygon(after.P, ax=ax_c)
    artists["polygon"] = ax_c.lines[-1]
    artists["labels"] = list(ax_c.texts[-after.P.shape[0] :])
    (artists["ring"],) = ax_c.plot(*after.P[i], **ring())
    ax_c.set_aspect("equal", adjustable="datalim")
    style_axes(
        ax_c,
        xlabel=r"$x$",
        ylabel=r"$y$",
        title=rf"moving {point_label(i)} changes $C(u)$ only on the support",
    )
    # A fixed place (where "best" lands for the lessons' curves): "best" is searched again on
    # every draw, slowly, and matplotlib may then warn on stderr.
    ax_c.legend(loc="upper right", fontsize=8, framealpha=0.9)

    plot_basis(t, p, ax=ax_b, domain=False, legend=False)
    band = shade_interval(
        ax_b,
        a,
        b,
        color=STYLE["highlight_color"],
        alpha=0.2,
        label=rf"support of {basis_label(i, p)}",
    )
    lo, hi = after.domain
    uu = np.linspace(lo, hi, 400)
    (line,) = ax_b.plot(
        uu, basis_functions(t, p, uu)[:, i], color="black", lw=3, label=basis_label(i, p)
    )
    ax_b.set_xlim(lo, hi)
    style_axes(
        ax_b,
        xlabel=r"$u$",
        ylabel=rf"$N_{{j,{p}}}(u)$",
        title=rf"{basis_label(i, p)} is zero outside $[u_{{{i}}},u_{{{i + p + 1}}}]$",
    )
    ax_b.legend(handles=[line, band], loc="upper right", fontsize=9, framealpha=0.9)
    return fig, (ax_c, ax_b), artists


def update_local_control(artists: dict[str, Any], after: Curve, i: int) -> dict[str, Any]:
    """Move the artists of :func:`draw_local_control` to a new curve ``after`` (same knots,
    degree and moved index ``i``) without drawing anything else again."""
    u = _local_samples(after)
    C1 = after(u)
    artists["curve"].set_data(C1[:, 0], C1[:, 1])
    a, b = after.support_interval(i)
    Ch = after(np.linspace(a, b, 200))
    artists["highlight"].set_data(Ch[:, 0], Ch[:, 1])
    artists["polygon"].set_data(after.P[:, 0], after.P[:, 1])
    for label, point in zip(artists["labels"], after.P):
        label.xy = tuple(point)
    artists["ring"].set_data([after.P[i, 0]], [after.P[i, 1]])
    return artists


def _local_samples(curve):
    return np.linspace(*curve.domain, sample_count(None, curve.n_segments))
