r"""Figures of lesson 5: the (u, v) parameter grid, control nets and meshes in 3D.

:func:`plot_parameter_grid` draws the grid points (u_r, v_s) in the parameter plane, with the
quads or triangles built on them; :func:`plot_control_net` draws a net P_{i,j} in 3D as points
joined along both directions, and :func:`plot_mesh3d` a quad or triangle mesh (V, F).
:func:`limits3d` frames a 3D axes on given points with equal scales on x, y and z, so that
surfaces are not squashed.
"""

from __future__ import annotations

import numpy as np

from .style import STYLE, _figure_for, new_figure, style_axes

__all__ = ["plot_parameter_grid", "plot_control_net", "plot_mesh3d", "limits3d"]


def _grid_points(u, v):
    """The (u_r, v_s) pairs of a grid as rows, u varying slowest (index r * len(v) + s)."""
    uu, vv = np.meshgrid(np.asarray(u, float), np.asarray(v, float), indexing="ij")
    return np.column_stack([uu.ravel(), vv.ravel()])


def plot_parameter_grid(u, v, ax=None, faces=None, title=None):
    r"""The grid of parameters (u_r, v_s) in the (u, v) plane, optionally with its cells.

    Parameters
    ----------
    u : (nu,) array_like
    v : (nv,) array_like
    ax : Axes, optional
    faces : (#Q, 4) or (#F, 3) int array_like, optional
        Quads or triangles on the grid's vertex numbering (vertex ``i * nv + j`` sits at
        (u_r, v_s)), drawn as polygons.
    title : str, optional

    Returns
    -------
    fig, ax
    """
    from matplotlib.collections import PolyCollection

    fig, ax = _figure_for(ax)
    X = _grid_points(u, v)
    if faces is not None:
        faces = np.asarray(faces, dtype=int)
        polys = PolyCollection(
            X[faces],
            facecolors=STYLE["domain_color"],
            edgecolors=STYLE["curve_color"],
            linewidths=1.0,
            alpha=0.6,
        )
        ax.add_collection(polys)
    ax.plot(X[:, 0], X[:, 1], "o", ms=4, color="black", label=r"$(u_r, v_s)$")
    ax.set_aspect("equal", adjustable="datalim")
    style_axes(
        ax,
        xlabel=r"$u$",
        ylabel=r"$v$",
        title=title or rf"parameter grid: {len(u)} $\times$ {len(v)} points $(u_r, v_s)$",
    )
    return fig, ax


def _axes3d(ax, figsize=None):
    """A 3D axes in the shared style (a new figure when ``ax`` is None)."""
    if ax is None:
        fig, ax = new_figure(figsize=figsize, subplot_kw={"projection": "3d"})
    fig = ax.figure
    fig.patch.set_facecolor(STYLE["facecolor"])
    ax.set_facecolor(STYLE["facecolor"])
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_pane_color((1.0, 1.0, 1.0, 1.0))
    ax.set_xlabel(r"$x$")
    ax.set_ylabel(r"$y$")
    ax.set_zlabel(r"$z$")
    return fig, ax


def plot_control_net(P, ax=None, labels=False, highlight=None):
    r"""Draw a control net P_{i,j} (shape (n+1, m+1, 3)) in 3D: points and grid lines.

    Parameters
    ----------
    P : (n+1, m+1, 3) array_like
    ax : 3D Axes, optional
    labels : bool
        Write ``$P_{i,j}$`` by each point.
    highlight : (int, int), optional
        Circle the point P_{i,j}.

    Returns
    -------
    fig, ax
    """
    P = np.asarray(P, dtype=float)
    if P.ndim != 3 or P.shape[-1] != 3:
        raise ValueError(f"P must be a control net of shape (n+1, m+1, 3), got shape {P.shape}")
    fig, ax = _axes3d(ax)
    c = STYLE["polygon_color"]
    for row in P:
        ax.plot(row[:, 0], row[:, 1], row[:, 2], "--", color=c, lw=0.8)
    for col in P.transpose(1, 0, 2):
        ax.plot(col[:, 0], col[:, 1], col[:, 2], "--", color=c, lw=0.8)
    flat = P.reshape(-1, 3)
    ax.scatter(flat[:, 0], flat[:, 1], flat[:, 2], color=c, s=12, label=r"control net $P_{i,j}$")
    if labels:
        for i in range(P.shape[0]):
            for j in range(P.shape[1]):
                ax.text(*P[i, j], rf"$P_{{{i},{j}}}$", fontsize=7, color=STYLE["textcolor"])
    if highlight is not None:
        i, j = highlight
        ax.scatter(
            *P[i, j],
            s=120,
            facecolors="none",
            edgecolors=STYLE["highlight_color"],
            linewidths=2,
            label=rf"$P_{{{i},{j}}}$",
        )
    return fig, ax


def plot_mesh3d(
    V, faces, ax=None, title=None, facecolor=None, edgecolor=None, alpha=0.85, figsize=None
):
    r"""Draw quads (#Q, 4) or triangles (#F, 3) on the vertices V (#V, 3) with matplotlib 3D.

    Parameters
    ----------
    V : (#V, 3) array_like
    faces : (#Q, 4) or (#F, 3) int array_like
    ax : 3D Axes, optional
    title : str, optional
    facecolor, edgecolor : optional
    alpha : float
    figsize : (float, float), optional

    Returns
    -------
    fig, ax
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    V = np.asarray(V, dtype=float)
    faces = np.asarray(faces, dtype=int)
    fig, ax = _axes3d(ax, figsize=figsize)
    polys = Poly3DCollection(
        V[faces],
        facecolors=facecolor or STYLE["surface_color"],
        edgecolors=edgecolor or STYLE["curve_color"],
        linewidths=0.6,
        alpha=alpha,
    )
    ax.add_collection3d(polys)
    limits3d(ax, V)
    if title:
        ax.set_title(title, color=STYLE["textcolor"])
    return fig, ax


def limits3d(ax, points):
    """Fit a 3D axes to ``points`` (N, 3) with equal scales on x, y and z."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    lo, hi = points.min(axis=0), points.max(axis=0)
    # A flat direction (a planar mesh) gets a small thickness instead of a singular range.
    pad = np.where(hi > lo, 0.0, 0.05 * max(float(np.max(hi - lo)), 1.0))
    lo, hi = lo - pad, hi + pad
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(np.maximum(hi - lo, 1e-3 * max(float(np.max(hi - lo)), 1.0)))
    return ax
