"""3D views of Loop subdivision (lesson 7; the presentation layer, on top of :mod:`geolab.scene`).

* :func:`stencil_plotter`: a mesh with one stencil drawn on it, its old vertices labelled with
  their weights and the new position marked, optionally with the move it makes;
* :func:`valence_plotter`: a mesh with its extraordinary vertices (valence n ≠ 6, or ≠ 4 on the
  boundary) highlighted and labelled with n;
* :func:`points_plotter`: a mesh with groups of labelled points and displacement lines (old
  vertices, new vertices, where they move);
* :class:`SubdivisionSteps`: a slider over the number of steps that reuses each level's matrix
  S (built once by :func:`geolab.loop_matrix`), drawing an off-screen rendering per level.

Everything draws through :func:`geolab.scene.surface_plotter`, so the views share its white
background and labelled axes, and show through :func:`geolab.scene.show`.
"""

from __future__ import annotations

import numpy as np

from . import scene
from ._checks import as_int

__all__ = ["stencil_plotter", "valence_plotter", "points_plotter", "SubdivisionSteps"]

OLD_COLOR = "#7f7f7f"
NEW_COLOR = "black"
MOVE_COLOR = "#e4572e"
EXTRA_COLOR = "#d62728"


def _labels(plotter, points, labels, color, size=14, font_size=14, name=None):
    plotter.add_point_labels(np.asarray(points, dtype=float), list(labels), font_size=font_size,
                             point_color=color, point_size=size, text_color="black",
                             shape_color="white", shape_opacity=0.85,
                             render_points_as_spheres=True, always_visible=True, name=name)


def points_plotter(V, F, groups=(), moves=None, title=None, focus=None, **kwargs):
    """A mesh with groups of points, each with a colour, size and optional text labels.

    Parameters
    ----------
    V, F : the mesh, (#V, 3) and (#F, 3)
    groups : sequence of dict
        Each ``dict(points=(k, 3) array, color=str, size=float, labels=list of str or None)``.
    moves : (2, k, 3) array, optional
        Lines from ``moves[0][j]`` to ``moves[1][j]`` (where a vertex goes), drawn in orange.
    title : str, optional
    focus : (3,) array, optional
        A point to look at from outside (from the direction away from the mesh's centre).
    **kwargs : passed to :func:`geolab.scene.surface_plotter`
    """
    import pyvista as pv

    kwargs.setdefault("color", "#dfe8f3")
    plotter = scene.surface_plotter(V, F, title=title, **kwargs)
    for k, group in enumerate(groups):
        pts = np.asarray(group["points"], dtype=float).reshape(-1, 3)
        labels = group.get("labels")
        if labels is None:
            plotter.add_points(pts, color=group.get("color", NEW_COLOR),
                               point_size=group.get("size", 10), render_points_as_spheres=True,
                               name=f"points {k}")
        else:
            _labels(plotter, pts, labels, group.get("color", NEW_COLOR), group.get("size", 14),
                    name=f"labels {k}")
    if moves is not None:
        start, end = (np.asarray(m, dtype=float).reshape(-1, 3) for m in moves)
        if len(start):
            segments = np.empty((2 * len(start), 3))
            segments[0::2], segments[1::2] = start, end
            lines = pv.line_segments_from_points(segments)
            plotter.add_mesh(lines, color=MOVE_COLOR, line_width=4, name="moves")
    if focus is not None:
        _look_at(plotter, np.asarray(V, dtype=float), np.asarray(focus, dtype=float))
    return plotter


def _look_at(plotter, V, point):
    """Aim the camera at ``point`` from outside the mesh, a little from above."""
    centre = V.mean(axis=0)
    direction = point - centre
    length = np.linalg.norm(direction)
    direction = direction / length if length > 0 else np.array([1.0, 0.0, 0.0])
    direction = direction + np.array([0.0, 0.0, 0.35])
    direction /= np.linalg.norm(direction)
    size = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
    plotter.camera.focal_point = tuple(point)
    plotter.camera.position = tuple(point + 1.6 * size * direction)
    plotter.camera.up = (0.0, 0.0, 1.0)


def stencil_plotter(V, F, target, stencil, new_point=None, title=None, weight_labels=None,
                    **kwargs):
    """A mesh with one stencil drawn on it: the old vertices labelled with their weights.

    Parameters
    ----------
    V, F : the mesh the stencil reads (the old vertices)
    target : (3,) array
        Where the new position starts (an edge's midpoint, or the old vertex itself), drawn
        black.
    stencil : dict {vertex index: weight}
        The old vertices and their weights.
    new_point : (3,) array, optional
        The position the stencil gives, drawn orange, with a line from ``target``.
    weight_labels : dict {vertex index: str}, optional
        Text for each weight (default: the weight as a fraction,
        :func:`geolab.plot.stencils.weight_text`).
    title : str, optional
    **kwargs : passed to :func:`points_plotter` (``focus`` defaults to ``target``)

    Returns
    -------
    pyvista.Plotter
    """
    from .plot.stencils import weight_text

    idx = np.array(list(stencil), dtype=np.int64)
    if weight_labels is None:
        weight_labels = {i: weight_text(w) for i, w in stencil.items()}
    groups = [dict(points=np.asarray(V, dtype=float)[idx], color=OLD_COLOR, size=16,
                   labels=[weight_labels[int(i)] for i in idx]),
              dict(points=np.asarray(target, dtype=float), color=NEW_COLOR, size=14)]
    moves = None
    if new_point is not None:
        groups.append(dict(points=np.asarray(new_point, dtype=float), color=MOVE_COLOR, size=16))
        moves = (np.asarray(target)[None], np.asarray(new_point)[None])
    kwargs.setdefault("focus", np.asarray(target, dtype=float))
    return points_plotter(V, F, groups=groups, moves=moves, title=title, **kwargs)


def valence_plotter(V, F, title=None, **kwargs):
    """A mesh with every extraordinary vertex in red and labelled with its valence n.

    Interior vertices are extraordinary when n ≠ 6; boundary vertices when n ≠ 4.
    """
    from .mesh import boundary_vertices, valence

    V = np.asarray(V, dtype=float)
    n = valence(F, len(V))
    regular = np.where(boundary_vertices(F, len(V)), 4, 6)
    extra = np.flatnonzero(n != regular)
    groups = [dict(points=V[extra], color=EXTRA_COLOR, size=18,
                   labels=[f"n={k}" for k in n[extra]])] if extra.size else []
    return points_plotter(V, F, groups=groups, title=title, **kwargs)


class SubdivisionSteps:
    """A slider over the number of Loop steps, drawn from matrices built once per level.

    Level k's vertices are ``S_k @ V_{k-1}``; the matrices ``S_1, …, S_steps`` come from
    :func:`geolab.loop_matrix` when the widget is made, so moving the slider (or changing the
    control vertices with :meth:`set_vertices`) costs sparse products and one rendering.

    Parameters
    ----------
    V, F : the control mesh
    max_steps : int, >= 1
    rule : {"warren", "loop"}
    creases : (m, 2) int array, optional
    window_size : (int, int)

    Examples
    --------
    >>> from geolab import octahedron
    >>> from geolab.scene_loop import SubdivisionSteps
    >>> steps = SubdivisionSteps(*octahedron(), max_steps=2)
    >>> [len(F) for F in steps.faces]
    [8, 32, 128]
    """

    def __init__(self, V, F, max_steps=4, rule="warren", creases=None,
                 window_size=(560, 420), title="Loop subdivision"):
        from . import loop_matrix, loop_subdivided_creases
        from ._checks import check_mesh

        V, F = check_mesh(V, F)
        max_steps = as_int(max_steps, "max_steps", minimum=1)
        self.matrices, self.faces = [], [F]
        crease = creases
        n = len(V)
        for _ in range(max_steps):
            S, F1 = loop_matrix(self.faces[-1], n, rule=rule, creases=crease)
            if crease is not None and len(crease):
                crease = loop_subdivided_creases(crease, self.faces[-1], n)
            self.matrices.append(S)
            self.faces.append(F1)
            n = S.shape[0]
        self.window_size = tuple(window_size)
        self.title = title
        self._images = {}
        self.set_vertices(V)
        self._slider = None
        self._image = None

    def set_vertices(self, V):
        """New control vertices: every level is recomputed by the stored matrices."""
        self.levels = [np.asarray(V, dtype=float)]
        for S in self.matrices:
            self.levels.append(S @ self.levels[-1])
        self._images = {}

    def counts(self, k):
        """(#V, #F) at level k."""
        return len(self.levels[k]), len(self.faces[k])

    def render(self, k):
        """A PNG (bytes) of level k, rendered off screen and cached."""
        if k not in self._images:
            import io

            from PIL import Image

            nV, nF = self.counts(k)
            plotter = scene.surface_plotter(self.levels[k], self.faces[k], show_edges=k <= 3,
                                            title=f"{self.title}: {k} steps, {nV} vertices, "
                                                  f"{nF} faces",
                                            window_size=self.window_size, off_screen=True)
            plotter.camera_position = "iso"
            image = plotter.screenshot(return_img=True)
            plotter.close()
            buffer = io.BytesIO()
            Image.fromarray(image).save(buffer, format="png")
            self._images[k] = buffer.getvalue()
        return self._images[k]

    @property
    def widget(self):
        """The ipywidgets box: an IntSlider over the steps and the image of the level."""
        import ipywidgets as widgets

        if self._slider is None:
            self._slider = widgets.IntSlider(value=0, min=0, max=len(self.matrices),
                                             description="steps", continuous_update=False)
            self._image = widgets.Image(value=self.render(0), format="png")
            self._slider.observe(self._on_slider, names="value")
        return widgets.VBox([self._slider, self._image])

    @property
    def slider(self):
        self.widget  # noqa: B018  (builds the slider on first use)
        return self._slider

    def _on_slider(self, change):
        self._image.value = self.render(int(change["new"]))

    def _ipython_display_(self):
        from IPython.display import display

        display(self.widget)
