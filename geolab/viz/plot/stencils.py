r"""Loop subdivision's stencils as labelled 2D diagrams (lesson 7; the presentation layer).

A *stencil* is the set of old vertices that one new position averages, with their weights.
:func:`plot_loop_stencil` draws one of the four of Loop's scheme in the plane, the new
position as a black dot and every old vertex as a grey one with its weight written beside it:

* ``"edge"``: a new vertex on an interior edge, 3/8 on the edge's ends and 1/8 on the two
  opposite vertices;
* ``"vertex"``: an old vertex of valence n, β_n on each neighbour and 1 − nβ_n on itself (n = 6
  is the regular case, any other n is extraordinary);
* ``"boundary edge"`` (½, ½) and ``"boundary vertex"`` (⅛, ¾, ⅛), the cubic B-spline rule.

The weights come from :func:`geolab.loop_beta`; Warren's are written as exact fractions.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ...checks import as_choice, as_int
from .style import STYLE, new_figure, style_axes

__all__ = ["plot_loop_stencil", "weight_text", "STENCIL_KINDS"]

#: The stencils :func:`plot_loop_stencil` can draw.
STENCIL_KINDS = ("edge", "vertex", "boundary edge", "boundary vertex")

OLD_COLOR = "0.55"
NEW_COLOR = "black"


def weight_text(w, exact=True):
    """A weight as the notes write it: ``'3/8'`` when it is a small fraction, else decimals.

    Examples
    --------
    >>> weight_text(0.375), weight_text(3 / 40), weight_text(0.1211, exact=False)
    ('3/8', '3/40', '0.1211')
    """
    if exact:
        f = Fraction(float(w)).limit_denominator(1000)
        if abs(float(f) - float(w)) < 1e-15:
            return f"{f.numerator}/{f.denominator}" if f.denominator != 1 else f"{f.numerator}"
    return f"{float(w):.4f}"


def _dot(ax, xy, color, size=90, zorder=3, **kwargs):
    ax.scatter(
        [xy[0]],
        [xy[1]],
        s=size,
        color=color,
        zorder=zorder,
        edgecolors="black",
        linewidths=0.6,
        **kwargs,
    )


def _label(ax, xy, text, offset, color="black", fontsize=12):
    ax.annotate(
        text,
        xy,
        xytext=offset,
        textcoords="offset points",
        ha="center",
        va="center",
        fontsize=fontsize,
        color=color,
        bbox=dict(boxstyle="round,pad=0.2", facecolor="white", edgecolor="0.8"),
    )


def plot_loop_stencil(kind, n=6, rule="warren", ax=None, title=None):
    """Draw one of Loop's stencils with its weights written at its vertices.

    Parameters
    ----------
    kind : {"edge", "vertex", "boundary edge", "boundary vertex"}
    n : int, >= 3
        The valence, for ``kind="vertex"``.
    rule : {"warren", "loop"}
        Which β (:func:`geolab.loop_beta`); Warren's weights are written as fractions.
    ax : matplotlib Axes, optional
    title : str, optional
        By default it names the stencil and, for a vertex, n and β_n.

    Returns
    -------
    fig, ax

    Examples
    --------
    >>> fig, ax = plot_loop_stencil("vertex", n=5)
    >>> ax.get_title()
    'extraordinary old vertex, $n = 5$\\n$\\\\beta_{5}$ = 3/40, $1 - 5\\\\beta_{5}$ = 5/8'
    """
    from ... import loop_beta

    kind = as_choice(kind, "kind", STENCIL_KINDS)
    n = as_int(n, "n", minimum=3)
    exact = rule == "warren"
    if ax is None:
        fig, ax = new_figure(figsize=(4.6, 4.2))
    else:
        fig = ax.figure
    style_axes(ax, grid=False)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    line = dict(color=STYLE["polygon_color"], linewidth=1.4, zorder=1)
    if kind == "edge":
        a, b, c, d = np.array([[-1.0, 0], [1, 0], [0, 1.2], [0, -1.2]])
        for p, q in ((a, b), (a, c), (b, c), (a, d), (b, d)):
            ax.plot(*np.stack([p, q]).T, **line)
        for xy, w, off, name in (
            (a, 3 / 8, (-22, 12), "a"),
            (b, 3 / 8, (22, 12), "b"),
            (c, 1 / 8, (0, 16), "o_1"),
            (d, 1 / 8, (0, -16), "o_2"),
        ):
            _dot(ax, xy, OLD_COLOR)
            _label(ax, xy, weight_text(w), off)
            ax.annotate(
                f"${name}$",
                xy,
                xytext=(-off[0] * 0.8, -off[1] * 0.9),
                textcoords="offset points",
                ha="center",
                va="center",
                fontsize=12,
                color=STYLE["textcolor"],
            )
        _dot(ax, (0, 0), NEW_COLOR, size=70)
        ax.annotate(
            "$x_e'$",
            (0, 0),
            xytext=(0, 12),
            textcoords="offset points",
            ha="center",
            va="center",
            fontsize=12,
            color=STYLE["textcolor"],
        )
        default = "new vertex $x_e'$ on an interior edge $e = (a, b)$"
    elif kind == "vertex":
        beta = float(loop_beta(n, rule))
        t = 2 * np.pi * np.arange(n) / n + np.pi / 2
        ring = np.stack([np.cos(t), np.sin(t)], axis=1)
        for k in range(n):
            ax.plot(*np.stack([ring[k], ring[(k + 1) % n]]).T, **line)
            ax.plot(*np.stack([(0, 0), ring[k]]).T, **line)
        for k in range(n):
            _dot(ax, ring[k], OLD_COLOR)
            _label(ax, ring[k], weight_text(beta, exact), 24 * ring[k])
        _dot(ax, (0, 0), NEW_COLOR, size=110)
        _label(ax, (0, 0), weight_text(1 - n * beta, exact), (0, -20))
        which = "regular" if n == 6 else "extraordinary"
        default = (
            rf"{which} old vertex, $n = {n}$"
            "\n"
            rf"$\beta_{{{n}}}$ = "
            rf"{weight_text(beta, exact)}, $1 - {n}\beta_{{{n}}}$ = "
            rf"{weight_text(1 - n * beta, exact)}"
        )
    else:
        a, i, b = np.array([[-1.2, 0], [0, 0], [1.2, 0]])
        inside = np.array([[-0.6, 1.0], [0.6, 1.0]])
        faint = dict(color="0.8", linewidth=1.0, zorder=0)
        for p, q in (
            (a, inside[0]),
            (i, inside[0]),
            (i, inside[1]),
            (b, inside[1]),
            (inside[0], inside[1]),
        ):
            ax.plot(*np.stack([p, q]).T, **faint)
        ax.plot(*np.stack([a, b]).T, color="black", linewidth=2.4, zorder=1)
        ax.fill_between([-1.5, 1.5], -0.5, 0, color="0.93", zorder=0)
        ax.text(0, -0.35, "outside the mesh", ha="center", color="0.45", fontsize=9)
        if kind == "boundary edge":
            for xy in (a, i):
                _dot(ax, xy, OLD_COLOR)
            for xy, off in ((a, (0, 18)), (i, (0, 18))):
                _label(ax, xy, "1/2", off)
            _dot(ax, (a + i) / 2, NEW_COLOR, size=70)
            _dot(ax, b, OLD_COLOR, size=40)
            default = "new vertex on a boundary (or crease) edge"
        else:
            for xy, w in ((a, 1 / 8), (i, 3 / 4), (b, 1 / 8)):
                _dot(ax, xy, OLD_COLOR if w < 0.5 else NEW_COLOR, size=90 if w < 0.5 else 110)
                _label(ax, xy, weight_text(w), (0, 18))
            default = "old vertex on a boundary (or crease)"
    ax.margins(0.25)
    ax.set_title(default if title is None else title, color=STYLE["textcolor"], fontsize=10)
    return fig, ax
