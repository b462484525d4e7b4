"""3D views of Loop subdivision (lesson 7; the presentation layer, on top of :mod:`geolab.viz.scene`).

* :func:`stencil_plotter`: a mesh with one stencil drawn on it, its old vertices labelled with
  their weights and the new position marked, optionally with the move it makes;
* :func:`valence_plotter`: a mesh with its extraordinary vertices (valence n ≠ 6, or ≠ 4 on the
  boundary) highlighted and labelled with n;
* :func:`points_plotter`: a mesh with groups of labelled points and displacement lines (old
  vertices, new vertices, where they move);
* :class:`SubdivisionSteps`: a slider over the number of steps that reuses each level's matrix
  S (built once by :func:`geolab.loop_matrix`), drawing an off-screen rendering per level.

Everything draws through :func:`geolab.viz.scene.surface_plotter`, so the views share its white
background and labelled axes, and show through :func:`geolab.viz.scene.show`.
"""

from __future__ import annotations

import numpy as np

from ...checks import as_int
from .. import scene

__all__ = ["stencil_plotter", "valence_plotter", "points_plotter", "SubdivisionSteps"]

OLD_COLOR = "#7f7f7f"
NEW_COLOR = "black"
MOVE_COLOR = "#e4572e"
EXTRA_COLOR = "#d62728"
STENCIL_COLOR = "#1f5fbf"


def _labels(plotter, points, labels, color, size=14, font_size=14, name=None, text_color="black"):
    plotter.add_point_labels(
        np.asarray(points, dtype=float),
        list(labels),
        font_size=font_size,
        point_color=color,
        point_size=size,
        text_color=text_color,
        shape_color="white",
        shape_opacity=0.85,
        render_points_as_spheres=True,
        always_visible=True,
        name=name,
    )


def points_plotter(
    V, F, groups=(), moves=None, title=None, focus=None, legend=None, opacity=1.0, **kwargs
):
    """A mesh with groups of points, each with a colour, size and optional text labels.

    Parameters
    ----------
    V, F : the mesh, (#V, 3) and (#F, 3)
    groups : sequence of dict
        Each ``dict(points=(k, 3) array, color=str, size=float, labels=list of str or None,
        text_color=str)``; labelled points stay visible through the surface.
    moves : (2, k, 3) array, optional
        Lines from ``moves[0][j]`` to ``moves[1][j]`` (where a vertex goes), drawn in orange.
    title : str, optional
    focus : (3,) array, optional
        A point to look at from outside (from the direction away from the mesh's centre).
    legend : sequence of (str, color), optional
        Lines of text in the upper right corner, each in its colour (say what each colour
        shows, for example ``("grey: old vertices", "#7f7f7f")``).
    opacity : float in (0, 1]
        Of the surface; below 1 the points and lines behind or inside it show through.
    **kwargs : passed to :func:`geolab.viz.scene.surface_plotter`

    Returns
    -------
    pyvista.Plotter
    """
    import pyvista as pv

    opacity = float(opacity)
    if not 0.0 < opacity <= 1.0:
        raise ValueError(f"opacity must lie in (0, 1], got {opacity}")
    kwargs.setdefault("color", "#dfe8f3")
    plotter = scene.surface_plotter(V, F, title=title, **kwargs)
    if opacity < 1.0:
        plotter.actors["surface"].prop.opacity = float(opacity)
    for k, group in enumerate(groups):
        pts = np.asarray(group["points"], dtype=float).reshape(-1, 3)
        labels = group.get("labels")
        if labels is None:
            plotter.add_points(
                pts,
                color=group.get("color", NEW_COLOR),
                point_size=group.get("size", 10),
                render_points_as_spheres=True,
                name=f"points {k}",
            )
        else:
            _labels(
                plotter,
                pts,
                labels,
                group.get("color", NEW_COLOR),
                group.get("size", 14),
                name=f"labels {k}",
                text_color=group.get("text_color", "black"),
            )
    if moves is not None:
        start, end = (np.asarray(m, dtype=float).reshape(-1, 3) for m in moves)
        if len(start):
            segments = np.empty((2 * len(start), 3))
            segments[0::2], segments[1::2] = start, end
            lines = pv.line_segments_from_points(segments)
            plotter.add_mesh(lines, color=MOVE_COLOR, line_width=4, name="moves")
    if legend:  # one line of text per entry, in its colour, in the upper right corner
        width, height = plotter.window_size
        for k, (text, color) in enumerate(legend):
            actor = plotter.add_text(
                text,
                position=(width - 10, height - 60 - 20 * k),
                font_size=9,
                color=color,
                name=f"legend {k}",
            )
            actor.GetTextProperty().SetJustificationToRight()  # ends at the right edge
    if focus is not None:
        _look_at(plotter, np.asarray(V, dtype=float), np.asarray(focus, dtype=float))
    else:  # the isometric view, a little further away: the axes' labels clear of the title
        plotter.view_isometric()
        plotter.camera.zoom(0.85)
    return plotter


def _look_at(plotter, V, point):
    """Aim the camera at ``point`` from outside the mesh, a little from above and aside.

    The view is turned away from the coordinate axes, so that none of the three labelled axes is
    seen end on (a point straight above the centre is not looked at straight down).
    """
    centre = V.mean(axis=0)
    direction = point - centre
    length = np.linalg.norm(direction)
    direction = direction / length if length > 0 else np.array([1.0, 0.0, 0.0])
    side = np.cross([0.0, 0.0, 1.0], direction)
    if np.linalg.norm(side) < 0.3:  # above or below the centre: turn aside towards x and y
        side = np.array([0.6, 0.8, 0.0])
    # about 30 degrees aside and 25 above the outward direction: a move inwards or outwards
    # shows as a line, not as a point, and no axis is seen end on
    direction = direction + 0.6 * side / np.linalg.norm(side) + np.array([0.0, 0.0, 0.45])
    direction /= np.linalg.norm(direction)
    up = np.array([0.0, 0.0, 1.0])
    if abs(direction @ up) > 0.9:  # looking almost along z: x is "up" on the screen
        up = np.array([1.0, 0.0, 0.0])
    size = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
    plotter.camera.focal_point = tuple(point)
    plotter.camera.position = tuple(point + 1.6 * size * direction)
    plotter.camera.up = tuple(up)


def stencil_plotter(
    V,
    F,
    target,
    stencil,
    new_point=None,
    title=None,
    weight_labels=None,
    start_label="the midpoint",
    new_label="v'",
    **kwargs,
):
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
        :func:`geolab.viz.plot.stencils.weight_text`).
    title : str, optional
    start_label : str
        What ``target`` is, for the legend ("the midpoint", or "the old vertex").
    new_label : str
        The name of the new position, for the legend.
    **kwargs : passed to :func:`points_plotter` (``focus`` defaults to ``target``, ``opacity``
        to 0.5 so that a new position inside the mesh shows through, ``legend`` to the three
        kinds of point)

    The edges of ``F`` between two vertices of the stencil are drawn thick, in blue.

    Returns
    -------
    pyvista.Plotter
    """
    import pyvista as pv

    from ...meshes.connectivity import edges
    from ..plot.stencils import weight_text

    V = np.asarray(V, dtype=float)
    target = np.asarray(target, dtype=float)
    idx = np.array(list(stencil), dtype=np.int64)
    if weight_labels is None:
        weight_labels = {i: weight_text(w) for i, w in stencil.items()}
    # a stencil vertex at the start itself (an old vertex's own weight) is named in the legend,
    # so that its label does not hide the new position next to it
    at_start = np.all(V[idx] == target, axis=1)
    if at_start.any():
        start_label += f", its own weight {weight_labels[int(idx[at_start][0])]}"
    groups = [
        dict(
            points=V[idx[~at_start]],
            color=OLD_COLOR,
            size=16,
            labels=[weight_labels[int(i)] for i in idx[~at_start]],
        ),
        dict(points=target, color=NEW_COLOR, size=14),
    ]
    moves = None
    if new_point is not None:
        groups.append(dict(points=np.asarray(new_point, dtype=float), color=MOVE_COLOR, size=16))
        moves = (np.asarray(target)[None], np.asarray(new_point)[None])
    kwargs.setdefault("focus", np.asarray(target, dtype=float))
    kwargs.setdefault("opacity", 0.5)
    kwargs.setdefault(
        "legend",
        [
            ("grey: old vertices, with their weights", "#555555"),
            ("black: " + start_label, NEW_COLOR),
        ]
        + (
            [(f"orange: the new position {new_label} (line: its move)", MOVE_COLOR)]
            if new_point is not None
            else []
        ),
    )
    plotter = points_plotter(V, F, groups=groups, moves=moves, title=title, **kwargs)
    # the stencil's own edges (those of F between two of its vertices), drawn thick
    E = edges(F)
    inside = np.isin(E, idx).all(axis=1)
    if inside.any():
        P = np.asarray(V, dtype=float)[E[inside]].reshape(-1, 3)
        plotter.add_mesh(
            pv.line_segments_from_points(P), color=STENCIL_COLOR, line_width=5, name="stencil"
        )
    return plotter


def valence_plotter(V, F, title=None, **kwargs):
    """A mesh with every extraordinary vertex in red and labelled with its valence n.

    Interior vertices are extraordinary when n ≠ 6; boundary vertices when n ≠ 4.
    """
    from ...meshes.connectivity import boundary_vertices, valence

    V = np.asarray(V, dtype=float)
    n = valence(F, len(V))
    regular = np.where(boundary_vertices(F, len(V)), 4, 6)
    extra = np.flatnonzero(n != regular)
    groups = (
        [dict(points=V[extra], color=EXTRA_COLOR, size=18, labels=[f"n={k}" for k in n[extra]])]
        if extra.size
        else []
    )
    return points_plotter(V, F, groups=groups, title=title, **kwargs)


class SubdivisionSteps:
    """A slider over the number of Loop steps, drawn from matrices built once per level.

    Level ℓ's vertices are ``S_ℓ @ V^(ℓ-1)``; the matrices ``S_1, …, S_max_steps`` come from
    :func:`geolab.loop_matrix` when the widget is made, so moving the slider (or changing the
    control vertices with :meth:`set_vertices`) costs sparse products and one rendering.

    Parameters
    ----------
    V, F : the control mesh
    max_steps : int, >= 1
    rule : {"warren", "loop"}
    creases : (m, 2) int array, optional
    window_size : (int, int)
        Of each rendering, in pixels; the image widget shows it at that size, no larger.

    Examples
    --------
    >>> from geolab import octahedron
    >>> from geolab.viz.scene.loop import SubdivisionSteps
    >>> steps = SubdivisionSteps(*octahedron(), max_steps=2)
    >>> [len(F) for F in steps.faces]
    [8, 32, 128]
    """

    def __init__(
        self,
        V,
        F,
        max_steps=4,
        rule="warren",
        creases=None,
        window_size=(720, 540),
        title="Loop subdivision",
    ):
        from ... import loop_matrix, loop_subdivided_creases
        from ...checks import check_mesh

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

    def counts(self, level):
        """(#V, #F) at level ℓ (``level``)."""
        return len(self.levels[level]), len(self.faces[level])

    def render(self, level):
        """A PNG (bytes) of level ℓ (``level``), rendered off screen and cached."""
        if level not in self._images:
            import io

            from PIL import Image

            nV, nF = self.counts(level)
            plotter = scene.surface_plotter(
                self.levels[level],
                self.faces[level],
                show_edges=level <= 3,
                title=f"{self.title}: {level} steps, {nV} vertices, {nF} faces",
                window_size=self.window_size,
                off_screen=True,
            )
            plotter.camera_position = "iso"
            plotter.camera.zoom(0.85)  # the axes' labels clear of the title
            image = plotter.screenshot(return_img=True)
            plotter.close()
            buffer = io.BytesIO()
            Image.fromarray(image).save(buffer, format="png")
            self._images[level] = buffer.getvalue()
        return self._images[level]

    @property
    def widget(self):
        """The ipywidgets box: an IntSlider over the steps and the image of the level."""
        import ipywidgets as widgets

        from .._image import png_image

        if self._slider is None:
            self._slider = widgets.IntSlider(
                value=0, min=0, max=len(self.matrices), description="steps", continuous_update=False
            )
            self._image = png_image(self.window_size[0], value=self.render(0))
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
