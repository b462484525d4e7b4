"""A live slider for Laplacian editing (lesson 9): turn the handle, the mesh follows.

Each slider step asks the editor for :meth:`geolab.LaplacianEditor.deform_affine`, which costs
one small dense product (no linear solve), and renders the edited mesh off screen into an
``ipywidgets.Image``.

Every picture comes from a **fresh** off-screen plotter, closed as soon as its screenshot is
taken. In JupyterLab a slider's callback runs wherever ipykernel handles the widget's comm
message, which need not be the thread that made an earlier plotter; an OpenGL context made
current in one thread and drawn into from another gives a blank or striped picture (VTK then
logs "attempt to add attribute without a handleless buffer"). A plotter made, drawn and closed
within one call has one thread only, and holds no memory between steps.
"""

from __future__ import annotations

import html

import ipywidgets
import numpy as np

from ...meshes.rotations import (
    rotation_about,  # kept importable from here, where lesson 9 first found it
)
from .._image import png_image
from ..scene import editing as scene_editing
from ..scene import release_memory
from .base import float_slider

#: The picture's size in pixels: the widget is never shown wider than this (no stretching), and
#: 840 px is about the width of a notebook cell's output in a 1280 px wide JupyterLab window
#: (848 px, measured in the browser test), so there it is shown at its own size.
WINDOW_SIZE = (840, 560)


def interior_edge_faces(F):
    """The two faces of every interior edge, shape (#interior edges, 2)."""
    from ...meshes.connectivity import edge_topology

    _, _, edge_faces = edge_topology(np.asarray(F))
    return edge_faces[edge_faces[:, 1] >= 0]


def fold_angles(V, F, pairs=None):
    """The angle (degrees) between the normals of the two triangles of every interior edge.

    An angle above 90° means one triangle has turned over its neighbour (an inverted triangle).
    ``pairs`` (from :func:`interior_edge_faces`) saves recomputing the topology.
    """
    from ...meshes.laplacian import face_normals

    pairs = interior_edge_faces(F) if pairs is None else pairs
    normals = face_normals(np.asarray(V, dtype=float), np.asarray(F))
    cos = np.einsum("ij,ij->i", normals[pairs[:, 0]], normals[pairs[:, 1]])
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


class HandleDragControl:
    """A slider that turns an editor's handle by θ about ``axis`` and moves it along ``path``.

    The handle's affine map for a slider value θ (degrees) is x ↦ R_θ (x − c) + path(θ), with
    c the handle's centre and R_θ the rotation about ``axis``; ``path(θ)`` gives the point the
    centre goes to (by default c itself). θ = 0 must be the rest pose: ``path(0)`` = c.

    Parameters
    ----------
    editor : geolab.LaplacianEditor
        A linear editor (its ``deform_affine`` needs no solve).
    axis : (3,) array
    path : callable θ (radians) -> (3,) array, optional
    max_angle : float
        The slider's range is [0, max_angle] degrees.
    title : str
    measure : callable V -> str, optional
        More for the status line (e.g. a length the lesson says is kept).
    window_size : (width, height)
        The picture's size in pixels; the widget shows it at that size or smaller, never larger.

    Attributes
    ----------
    slider : ipywidgets.FloatSlider
    image : ipywidgets.Image (PNG of the last valid rendering)
    status : ipywidgets.HTML: the handle's distance from its target, the largest fold, the
        inverted triangles, the ``measure``; or the message of a refused value
    widget : ipywidgets.VBox, what a notebook shows (an instance shows itself too)
    V : (#V, 3) the mesh shown now (the last valid one)
    target : (3,) where the handle's centre should be now
    report : dict of the last valid step's numbers: ``angle`` (degrees), ``handle_miss`` (the
        largest distance of a handle vertex from its target A x̄_c + t), ``largest_fold``
        (degrees), ``inverted`` (interior edges whose triangles fold by more than 90°)
    error : str or None, the message of the last refused value
    renders : int, how many pictures were drawn
    axes_bounds : the labelled axes' bounds in the last picture (they follow the edited mesh)
    """

    def __init__(
        self,
        editor,
        axis,
        path=None,
        max_angle=90.0,
        title="Laplacian edit",
        measure=None,
        window_size=WINDOW_SIZE,
    ):
        self.editor = editor
        self.axis = np.asarray(axis, dtype=float)
        self.centre = editor.V[editor.handles].mean(axis=0)
        self.path = path if path is not None else (lambda angle: self.centre)
        self.measure = measure
        self.title = title
        self.window_size = (int(window_size[0]), int(window_size[1]))
        self.slider = float_slider("θ (degrees)", 0.0, 0.0, float(max_angle), steps=90)
        self.image = png_image(self.window_size[0])
        self.status = ipywidgets.HTML()
        self.V = np.array(editor.V)
        self.target = np.array(self.centre)
        self.report = {}
        self.error = None
        self.renders = 0
        self._pairs = interior_edge_faces(editor.F)
        self.widget = ipywidgets.VBox(
            [self.slider, self.image, self.status],
            layout=ipywidgets.Layout(width="100%", max_width="100%"),
        )
        self.slider.observe(lambda change: self.update(), names="value")
        self.update()

    def affine(self, degrees):
        """(A, t) of the handle's motion for a slider value in degrees."""
        angle = np.radians(degrees)
        A = rotation_about(self.axis, angle)
        return A, np.asarray(self.path(angle), dtype=float) - A @ self.centre

    def render(self, V):
        """PNG bytes of V with its handle and fixed ring, from a plotter made and closed here."""
        editor = self.editor
        plotter = scene_editing.selection_plotter(
            V,
            editor.F,
            handles=editor.handles,
            ring=editor.ring,
            title=self.title,
            window_size=self.window_size,
            off_screen=True,
        )
        try:
            plotter.camera_position = "xz"
            plotter.update_bounds_axes()
            plotter.reset_camera()
            plotter.camera.zoom(0.85)  # room for the axes' labels and the key
            self.axes_bounds = (
                tuple(plotter.renderer.cube_axes_actor.bounds)
                if getattr(plotter.renderer, "cube_axes_actor", None) is not None
                else None
            )
            return scene_editing.png_bytes(plotter)
        finally:  # closed, its VTK objects freed, the heap handed back to the system
            plotter.close()
            plotter.deep_clean()
            release_memory()

    def update(self):
        """Deform for the slider's value and redraw; a refused value keeps the last picture."""
        degrees = float(self.slider.value)
        try:
            A, t = self.affine(degrees)
            V = self.editor.deform_affine(A, t)
            if not np.all(np.isfinite(V)):
                raise ValueError("the edit gave non-finite positions")
            png = self.render(V)
        except ValueError as error:  # a refused value: say so, keep the last valid state
            self.error = str(error)
            self.status.value = (
                f"<span style='color:#c0392b'>θ = {degrees:.0f}° refused: "
                f"{html.escape(self.error)}</span> (the picture shows the last "
                f"valid position)"
            )
            return
        self.error = None
        self.V = V
        self.image.value = png
        self.renders += 1
        self.target = t + A @ self.centre
        handle_targets = self.editor.V[self.editor.handles] @ A.T + t
        miss = np.linalg.norm(V[self.editor.handles] - handle_targets, axis=1).max()
        folds = fold_angles(V, self.editor.F, self._pairs)
        self.report = {
            "angle": degrees,
            "handle_miss": float(miss),
            "largest_fold": float(folds.max()),
            "inverted": int(np.count_nonzero(folds > 90.0)),
        }
        extra = f"; {self.measure(V)}" if self.measure is not None else ""
        self.status.value = (
            f"θ = {degrees:.0f}°: handle vertices at most "
            f"{self.report['handle_miss']:.1e} from their targets; largest fold {self.report['largest_fold']:.1f}°, "
            f"{self.report['inverted']} inverted triangles (fold > 90°){extra}"
        )

    def close(self):
        """Nothing to free: every picture's plotter is closed as soon as it is taken."""

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        bundle["text/plain"] = f"HandleDragControl(θ = {self.slider.value:.0f}°)"
        return bundle


def arc_path(start, length, up=(0.0, 0.0, 1.0), towards=(1.0, 0.0, 0.0)):
    """Where the end of a bent rod goes: the end of a circular arc of fixed ``length``.

    The arc starts at ``start`` heading along ``up`` and, for a bend angle θ, turns by θ towards
    ``towards`` (perpendicular to ``up``) on the radius ρ(θ) = length / θ, so its length is the
    same at every θ. Its end is

        start + ρ(θ) (1 − cos θ) towards + ρ(θ) sin θ up ,

    and at θ = 0 (ρ infinite) the limit, start + length · up: the rest pose. Written with
    ``np.sinc`` so that small θ loses no digits.

    Returns
    -------
    callable θ (radians) -> (3,) array, for :class:`HandleDragControl`'s ``path``.
    """
    start = np.asarray(start, dtype=float)
    up = np.asarray(up, dtype=float)
    towards = np.asarray(towards, dtype=float)
    length = float(length)

    def path(angle):
        angle = float(angle)
        half = np.sinc(angle / (2.0 * np.pi))  # sin(θ/2) / (θ/2)
        sideways = length * 0.5 * angle * half**2  # ρ (1 − cos θ) = (2/θ) sin²(θ/2) length
        forward = length * np.sinc(angle / np.pi)  # ρ sin θ
        return start + sideways * towards + forward * up

    return path


__all__ = ["HandleDragControl", "arc_path", "fold_angles", "interior_edge_faces", "rotation_about"]
