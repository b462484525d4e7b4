r"""Figures that take basis functions and curves apart: lessons 1 and 2.

- :func:`plot_indicator_basis`: the N_{i,0} as the indicators of half-open intervals, with a
  filled end marker where an interval is closed and an open one where it is open;
- :func:`plot_basis_pieces`: one N_{i,p} coloured piece by piece, each polynomial piece drawn
  faintly beyond its own interval so that the joins can be seen;
- :func:`plot_counting`: the notes' counting figure, every N_{i,p} of k intervals with its
  support drawn as a bar under it, the k − p functions that exist boxed;
- :func:`plot_untrimmed_curve`: Σ N_{i,p}(u) P_i on the whole knot range, the part outside the
  trimmed domain [u_p, u_{k−p}] dashed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ...splines.basis import basis_functions, basis_pieces
from ...splines.knots import valid_domain
from ...checks import as_degree, as_int, as_knots, check_knots_for_degree
from .style import (SAMPLES_PER_INTERVAL, STYLE, _figure_for, _legend, basis_label, color,
                    sample_count, style_axes)

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike, NDArray


def _last_nonempty(t):
    """Index j of the last non-empty knot interval [u_j, u_{j+1}]."""
    return int(np.nonzero(np.diff(t) > 0)[0][-1])


def plot_indicator_basis(knots: ArrayLike, ax: Axes | None = None, legend: bool = True
                        ) -> tuple[Figure, Axes]:
    r"""The degree-0 functions N_{i,0}: each is 1 on ``[u_i, u_{i+1})`` and 0 elsewhere.

    Each non-empty N_{i,0} gets its own row (stacked, so that no marker hides another), drawn
    over the whole knot range. At each jump a filled dot marks the value the function takes
    there and an open circle the value it does not: N_{i,0}(u_i) = 1, N_{i,0}(u_{i+1}) = 0,
    except on the last non-empty interval, which is closed on the right too (so that ``u_k``
    gets a value). Empty intervals (repeated knots) have no function to draw.

    Parameters
    ----------
    knots : (k+1,) array_like
        Non-decreasing knots.
    ax : Axes, optional
    legend : bool

    Returns
    -------
    fig, ax

    Examples
    --------
    >>> fig, ax = plot_indicator_basis([0, 1, 2, 3])
    >>> [t.get_text() for t in ax.texts]
    ['$N_{2,0}(u)$', '$N_{1,0}(u)$', '$N_{0,0}(u)$']
    """
    t = as_knots(knots)
    check_knots_for_degree(t, 0)
    rows = [i for i in range(t.size - 1) if t[i + 1] > t[i]]
    fig, ax = _figure_for(ax, figsize=(7.0, 1.0 + 0.9 * len(rows)))
    last = _last_nonempty(t)
    ms, gap = 7, 1.6
    ticks, labels = [], []
    for row, i in enumerate(rows[::-1]):
        y0 = row * gap
        a, b = t[i], t[i + 1]
        c = color(i)
        closed = i == last
        lw = STYLE["linewidth"]
        ax.plot([t[0], a], [y0, y0], color=c, lw=lw)
        ax.plot([a, b], [y0 + 1, y0 + 1], color=c, lw=lw, label=basis_label(i, 0))
        if b < t[-1]:
            ax.plot([b, t[-1]], [y0, y0], color=c, lw=lw)
        if a > t[0]:
            ax.plot([a], [y0], "o", ms=ms, color=c, mfc="white", mew=1.5)
        ax.plot([a], [y0 + 1], "o", ms=ms, color=c)
        ax.plot([b], [y0 + 1], "o", ms=ms, color=c, mfc=c if closed else "white", mew=1.5)
        if not closed:
            ax.plot([b], [y0], "o", ms=ms, color=c)
        ax.annotate(basis_label(i, 0), (t[-1], y0 + 0.5), xytext=(10, 0),
                    textcoords="offset points", va="center", color=c, fontsize=11)
        ticks += [y0, y0 + 1]
        labels += ["0", "1"]
    order = np.argsort(ticks)
    ax.set_yticks(np.asarray(ticks)[order], [labels[k] for k in order])
    span = t[-1] - t[0]
    ax.set_xlim(t[0] - 0.03 * span, t[-1] + 0.15 * span)
    ax.set_ylim(-0.4, (len(rows) - 1) * gap + 1.4)
    ax.set_xticks(np.unique(t))
    style_axes(ax, xlabel=r"$u$",
               title=r"$N_{i,0}=1$ on $[u_i, u_{i+1})$: $\bullet$ value taken, "
                     r"$\circ$ value not taken")
    return fig, ax


def plot_basis_pieces(knots: ArrayLike, i: int, p: int, ax: Axes | None = None, n: int | None = None
                     ) -> tuple[Figure, Axes]:
    r"""One basis function N_{i,p}, coloured by its polynomial pieces.

    Each piece (from :func:`geolab.basis_pieces`, exact) is drawn solid on its own knot
    interval and dotted, faintly, on the rest of the support, so that one sees that N_{i,p}
    is made of different polynomials that meet at the knots.

    Parameters
    ----------
    knots : (k+1,) array_like of exact numbers (ints, fractions)
    i, p : int
    ax : Axes, optional
    n : int, optional
        Number of sample points over the support, shared out between the pieces; by default
        ``SAMPLES_PER_INTERVAL`` per piece.

    Returns
    -------
    fig, ax

    Examples
    --------
    >>> fig, ax = plot_basis_pieces([0, 1, 2, 3], 0, 2)
    >>> len(ax.get_legend().get_texts())
    3
    """
    import sympy

    p = as_degree(p)
    pieces = basis_pieces(knots, i, p)
    n = sample_count(n, len(pieces))
    per_piece = max(2, -(-n // len(pieces)))
    fig, ax = _figure_for(ax)
    lo, hi = float(pieces[0].start), float(pieces[-1].end)
    u_all = np.linspace(lo, hi, n)
    x = sympy.Symbol("u")
    for j, piece in enumerate(pieces):
        f = sympy.lambdify(x, piece.poly, "numpy")
        a, b = float(piece.start), float(piece.end)
        c = color(j)
        ax.plot(u_all, np.broadcast_to(f(u_all), u_all.shape), ":", color=c, lw=1, alpha=0.6)
        u = np.linspace(a, b, per_piece)
        text = sympy.sstr(piece.poly).replace("**2", "²").replace("**3", "³").replace("*", "")
        ax.plot(u, np.broadcast_to(f(u), u.shape), color=c, lw=STYLE["linewidth"] + 1,
                label=rf"on $[{piece.start}, {piece.end}]$: {text.replace('-', '−')}")
    ax.set_xlim(lo, hi)
    ax.set_ylim(-0.1, 1.05)
    style_axes(ax, xlabel=r"$u$", ylabel=basis_label(i, p),
               title=rf"{basis_label(i, p)}: one polynomial piece per knot interval")
    ax.legend(loc="upper right", fontsize=9, framealpha=0.9)
    return fig, ax


def plot_counting(k: int, p: int, ax: Axes | None = None) -> tuple[Figure, Axes]:
    r"""The notes' counting figure: on k uniform intervals there are k − p functions N_{i,p}.

    Every N_{i,p} is drawn, and under the axis its support ``[u_i, u_{i+p+1}]`` (p + 1
    intervals) as a bar; a box frames the k − p bars that fit in the k intervals.

    Parameters
    ----------
    k : int
        Number of knot intervals (knots 0, 1, ..., k).
    p : int
        Degree.
    ax : Axes, optional

    Returns
    -------
    fig, ax

    Examples
    --------
    >>> fig, ax = plot_counting(6, 3)
    >>> ax.get_title()
    '$k=6$ intervals, degree $p=3$: $k-p=3$ functions $N_{i,3}$'
    """
    k = as_int(k, "k", minimum=1)
    p = as_degree(p)
    if k - p < 1:
        raise ValueError(f"k must exceed p to leave a basis function, got k={k}, p={p}")
    from matplotlib.patches import Rectangle

    t = np.arange(k + 1, dtype=float)
    fig, ax = _figure_for(ax, figsize=(7.0, 4.6))
    u = np.linspace(0, k, SAMPLES_PER_INTERVAL * k + 1)
    N = basis_functions(t, p, u)
    for i in range(k - p):
        inside = (u >= t[i]) & (u <= t[i + p + 1])
        ax.plot(u[inside], N[inside, i], color=color(i), lw=STYLE["linewidth"],
                label=basis_label(i, p))
        y = -0.2 - 0.16 * i
        ax.plot([t[i], t[i + p + 1]], [y, y], color=color(i), lw=6, solid_capstyle="butt")
        ax.annotate(rf"support of $N_{{{i},{p}}}$: $[u_{{{i}}}, u_{{{i + p + 1}}}]$",
                    (t[i], y), xytext=(2, 5), textcoords="offset points", fontsize=9,
                    color=color(i))
    bottom = -0.2 - 0.16 * (k - p - 1) - 0.07
    ax.add_patch(Rectangle((0, bottom), k, -0.08 - bottom, fill=False, ec=STYLE["box_color"], lw=2))
    ax.set_xlim(-0.2, k + 0.2)
    ax.set_ylim(bottom - 0.05, 1.0)
    ax.set_xticks(t)
    style_axes(ax, xlabel=r"$u$", ylabel=rf"$N_{{i,{p}}}(u)$",
               title=rf"$k={k}$ intervals, degree $p={p}$: $k-p={k - p}$ functions "
                     rf"$N_{{i,{p}}}$")
    ax.legend(loc="upper right", fontsize=9, framealpha=0.9)
    return fig, ax


def untrimmed_points(P: ArrayLike, p: int, knots: ArrayLike, u: ArrayLike) -> NDArray[np.float64]:
    r"""Σ_i N_{i,p}(u) P_i at parameters anywhere on the knot range (no trimming).

    This is what a curve would be without domain trimming; outside ``[u_p, u_{k−p}]`` the
    N_{i,p} do not add up to 1, so the result is not an average of the P_i there. It is a
    figure helper of lesson 2, not a curve: :class:`geolab.BSplineCurve` refuses such u.

    Returns
    -------
    (len(u), d) float array
    """
    P = np.asarray(P, dtype=float)
    return basis_functions(knots, p, u) @ P


def plot_untrimmed_curve(P: ArrayLike, p: int, knots: ArrayLike, ax: Axes | None = None,
                         n: int | None = None, label: str | None = r"$\sum_i N_{i,p}(u)\,P_i$",
                         polygon: bool = True, **kwargs: Any) -> tuple[Figure, Axes]:
    r"""Σ_i N_{i,p}(u) P_i over the whole knot range: solid on the trimmed domain, dashed off it.

    Parameters
    ----------
    P : (n+1, 2) array_like
    p : int
    knots : (k+1,) array_like
        With k = n + p + 1.
    ax : Axes, optional
    n : int, optional
        Number of sample points over the knot range.
    label : str
    polygon : bool
        Draw the control polygon too.
    **kwargs
        Passed to ``ax.plot`` for both parts (e.g. ``color``).

    Returns
    -------
    fig, ax

    Examples
    --------
    >>> fig, ax = plot_untrimmed_curve([[0, 0], [1, 1], [2, 0]], 1, [0, 1, 2, 3, 4])
    >>> len(ax.get_lines()) >= 2
    True
    """
    from .curves import plot_control_polygon

    P = np.asarray(P, dtype=float)
    p = as_degree(p)
    t = as_knots(knots)
    check_knots_for_degree(t, p)
    k = t.size - 1
    n = sample_count(n, k)
    fig, ax = _figure_for(ax)
    if polygon:
        plot_control_polygon(P, ax=ax)
    a, b = valid_domain(t, p)
    u = np.linspace(t[0], t[-1], n)
    C = untrimmed_points(P, p, t, u)
    style = dict(color=STYLE["curve_color"], lw=STYLE["linewidth"])
    style.update(kwargs)
    inside = (u >= a) & (u <= b)
    ax.plot(*np.where(inside[:, None], C, np.nan).T, label=rf"{label}, $u\in[u_{{{p}}}, "
            rf"u_{{{k - p}}}]$", **style)
    ax.plot(*np.where(inside[:, None], np.nan, C).T, ls="--", alpha=0.8,
            label=rf"{label}, outside: trimmed", **style)
    ax.set_aspect("equal", adjustable="datalim")
    style_axes(ax, xlabel=r"$x$", ylabel=r"$y$",
               title=rf"untrimmed sum on $[u_0, u_{{{k}}}]$, $p={p}$")
    _legend(ax)
    return fig, ax


__all__ = ["plot_indicator_basis", "plot_basis_pieces", "plot_counting", "untrimmed_points",
           "plot_untrimmed_curve"]
