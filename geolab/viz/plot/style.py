r"""The one look shared by every geolab figure, and the small helpers that give it.

:data:`STYLE` holds the colours, sizes and line widths; :func:`new_figure` makes a figure
(tracked by pyplot, or bare for a widget that redraws it) and :func:`style_axes` dresses an
axes: white face and white figure (legible on a projector and in JupyterLab's dark theme),
black text, axis labels, a light grid. The label helpers spell the notes' names in mathtext,
``$N_{i,p}(u)$`` and ``$P_i$``, so titles and legends read like the notes.

The other modules of :mod:`geolab.viz.plot` draw through these helpers instead of choosing colours
or sizes themselves.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import matplotlib
import numpy as np

from ...checks import as_int

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.legend import Legend


__all__ = [
    "STYLE",
    "new_figure",
    "style_axes",
    "basis_label",
    "point_label",
    "color",
    "shade_interval",
    "legend_outside",
    "sample_count",
    "ring",
]

#: The shared look of every geolab figure. Later modules read (and may extend) this dict
#: rather than hard-coding colours.
STYLE: dict[str, Any] = {
    "facecolor": "white",
    "textcolor": "black",
    "figsize": (7.0, 4.0),
    "dpi": 100,
    "grid_alpha": 0.3,
    "colors": tuple(matplotlib.color_sequences["tab10"]),
    "curve_color": "#1f3b73",
    "polygon_color": "0.45",
    "domain_color": "#ffe08a",
    "domain_alpha": 0.35,
    "highlight_color": "#e4572e",
    "highlight_alpha": 0.35,
    "reference_color": "0.6",
    "linewidth": 2.0,
    "surface_color": "#8fb3de",
    "box_color": "#e08a00",
    # the ring that marks the control point being moved or weighted
    "ring": {"marker": "o", "ms": 12, "mfc": "none", "mew": 2},
    # a figure of two panels side by side (e.g. a curve and a close-up)
    "wide_figsize": (12.5, 4.6),
    # the widgets' figures: two panels side by side (curve and basis), one 3D panel
    "widget_figsize": (9.6, 3.9),
    "widget_figsize_3d": (6.5, 5.0),
}

#: Samples per knot interval in the default sample count of a figure. A figure function's
#: ``n`` is the number of sample points, as in ``curve.sample(n)``; by default it is this many
#: per interval (segment) of what is drawn.
SAMPLES_PER_INTERVAL = 60


def sample_count(n: int | None, intervals: int) -> int:
    """The number of sample points a figure uses: ``n`` (at least 2), or by default
    :data:`SAMPLES_PER_INTERVAL` per interval, for ``intervals`` intervals."""
    if n is None:
        return SAMPLES_PER_INTERVAL * max(int(intervals), 1) + 1
    return as_int(n, "n", minimum=2)


def ring(color: str | None = None) -> dict[str, Any]:
    """Keyword arguments for ``ax.plot`` that draw :data:`STYLE`'s ring around a point."""
    style = dict(STYLE["ring"], ls="none")
    style["mec"] = STYLE["highlight_color"] if color is None else color
    return style


def color(i: int) -> Any:
    """The i-th colour of the shared cycle (wraps around)."""
    colors = STYLE["colors"]
    return colors[int(i) % len(colors)]


def basis_label(i: int, p: int) -> str:
    r"""The notes' name of a basis function in mathtext, e.g. ``basis_label(0, 2)`` gives
    ``'$N_{0,2}(u)$'``."""
    return rf"$N_{{{i},{p}}}(u)$"


def point_label(i: int) -> str:
    r"""The notes' name of a control point in mathtext: ``'$P_{3}$'``."""
    return rf"$P_{{{i}}}$"


def style_axes(
    ax: Axes,
    xlabel: str | None = None,
    ylabel: str | None = None,
    title: str | None = None,
    grid: bool = True,
) -> Axes:
    """Apply the shared style to ``ax``: white face, black text, labels, title, light grid."""
    ax.set_facecolor(STYLE["facecolor"])
    tc = STYLE["textcolor"]
    if xlabel is not None:
        ax.set_xlabel(xlabel, color=tc)
    if ylabel is not None:
        ax.set_ylabel(ylabel, color=tc)
    if title is not None:
        ax.set_title(title, color=tc)
    ax.tick_params(colors=tc)
    for spine in ax.spines.values():
        spine.set_edgecolor(tc)
    if grid:
        ax.grid(True, alpha=STYLE["grid_alpha"])
    return ax


def new_figure(
    nrows: int = 1,
    ncols: int = 1,
    figsize: tuple[float, float] | None = None,
    managed: bool = True,
    **subplot_kw: Any,
) -> tuple[Figure, Any]:
    """A figure in the shared style and its axes, like ``plt.subplots``.

    Parameters
    ----------
    nrows, ncols : int
        Grid of axes.
    figsize : (float, float), optional
        Inches; the default is ``STYLE["figsize"]`` scaled by the grid.
    managed : bool
        True: made through pyplot (shown inline in a notebook). False: a bare
        :class:`~matplotlib.figure.Figure` that pyplot does not track, for widgets that redraw
        one figure again and again.
    **subplot_kw
        Passed on to ``subplots`` (e.g. ``sharex=True``, ``gridspec_kw=...``).

    Returns
    -------
    fig : Figure
    ax : Axes, or array of Axes for a grid

    Examples
    --------
    >>> fig, ax = new_figure()
    >>> fig.get_facecolor()
    (1.0, 1.0, 1.0, 1.0)
    """
    nrows = as_int(nrows, "nrows", minimum=1)
    ncols = as_int(ncols, "ncols", minimum=1)
    if figsize is None:
        w, h = STYLE["figsize"]
        figsize = (w * (1 + 0.6 * (ncols - 1)), h * (1 + 0.6 * (nrows - 1)))
    if managed:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=figsize, dpi=STYLE["dpi"], layout="constrained")
    else:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        fig = Figure(figsize=figsize, dpi=STYLE["dpi"], layout="constrained")
        # A canvas of its own: its renderer (and the renderer's cache of typeset mathtext)
        # is then reused from one redraw to the next instead of being rebuilt by savefig.
        FigureCanvasAgg(fig)
    fig.patch.set_facecolor(STYLE["facecolor"])
    axes = fig.subplots(nrows, ncols, squeeze=True, **subplot_kw)
    for ax in np.atleast_1d(axes).ravel():
        style_axes(ax)
    return fig, axes


def _figure_for(ax, **kwargs):
    """(fig, ax): a new styled figure if ``ax`` is None, else ``ax``'s figure, styled."""
    if ax is None:
        return new_figure(**kwargs)
    ax.figure.patch.set_facecolor(STYLE["facecolor"])
    style_axes(ax)
    return ax.figure, ax


def shade_interval(
    ax: Axes,
    a: float,
    b: float,
    label: str | None = None,
    color: str | None = None,
    alpha: float | None = None,
    **kwargs: Any,
) -> Any:
    """Shade the parameter interval ``a <= u <= b`` of ``ax`` (a vertical band)."""
    return ax.axvspan(
        a,
        b,
        color=STYLE["domain_color"] if color is None else color,
        alpha=STYLE["domain_alpha"] if alpha is None else alpha,
        label=label,
        lw=0,
        **kwargs,
    )


def legend_outside(ax: Axes) -> Legend:
    """A legend outside the axes on the right, in columns when there are many entries."""
    _handles, labels = ax.get_legend_handles_labels()
    ncol = 1 + (len(labels) - 1) // 12 if labels else 1
    return ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), ncol=ncol, frameon=False)


_legend = legend_outside  # the name the drawing modules use


def _basis_axes(ax, lo, hi, top, ylabel, title, legend=True):
    """Dress an axes of basis functions of u on [lo, hi]: the limits (values from just below 0
    to ``top``), the axis labels u and ``ylabel``, the ``title`` and, if ``legend``, the legend
    outside."""
    ax.set_xlim(lo, hi)
    ax.set_ylim(-0.05, top)
    style_axes(ax, xlabel=r"$u$", ylabel=ylabel, title=title)
    if legend:
        _legend(ax)
    return ax
