"""A live slider for Laplacian editing (lesson 9): turn the handle, the mesh follows.

Each slider step asks the editor for :meth:`geolab.LaplacianEditor.deform_affine`, which costs
one small dense product (no linear solve), moves the points of a pyvista mesh in place, and
renders the scene off screen into an ``ipywidgets.Image``.
"""

from __future__ import annotations

import ipywidgets
import numpy as np

from ..scene import editing as scene_editing
from ...meshes.rotations import rotation_about  # kept importable from here, where lesson 9 first found it
from .base import float_slider


class HandleDragControl:
    """A slider that turns an editor's handle by θ about ``axis`` and moves it along ``path``.

    The handle's affine map for a slider value θ (degrees) is x ↦ R_θ (x − c) + path(θ), with
    c the handle's centre and R_θ the rotation about ``axis``; ``path(θ)`` gives the point the
    centre goes to (by default c itself).

    Parameters
    ----------
    editor : geolab.LaplacianEditor
        A linear editor (its ``deform_affine`` needs no solve).
    axis : (3,) array
    path : callable θ (radians) -> (3,) array, optional
    max_angle : float
        The slider's range is [0, max_angle] degrees.
    title : str

    Attributes
    ----------
    slider : ipywidgets.FloatSlider
    image : ipywidgets.Image (PNG of the last rendering)
    status : ipywidgets.HTML
    widget : ipywidgets.VBox, what a notebook shows (an instance shows itself too)
    V : (#V, 3) the mesh shown now
    """

    def __init__(self, editor, axis, path=None, max_angle=90.0, title="Laplacian edit"):
        self.editor = editor
        self.axis = np.asarray(axis, dtype=float)
        self.centre = editor.V[editor.handles].mean(axis=0)
        self.path = path if path is not None else (lambda angle: self.centre)
        self.slider = float_slider("θ (degrees)", 0.0, 0.0, float(max_angle), steps=90)
        self.image = ipywidgets.Image(format="png")
        self.status = ipywidgets.HTML()
        self.V = np.array(editor.V)
        self.plotter = scene_editing.selection_plotter(self.V, editor.F, handles=editor.handles,
                                                       ring=editor.ring, title=title,
                                                       window_size=(640, 480), off_screen=True)
        self._mesh = self.plotter.meshes[0]
        self.plotter.camera_position = "xz"
        self._handle_points = self.plotter.meshes[-1]
        self.widget = ipywidgets.VBox([self.slider, self.image, self.status])
        self.slider.observe(lambda change: self.update(), names="value")
        self.update()

    def affine(self, degrees):
        """(A, t) of the handle's motion for a slider value in degrees."""
        angle = np.radians(degrees)
        A = rotation_about(self.axis, angle)
        return A, np.asarray(self.path(angle), dtype=float) - A @ self.centre

    def update(self):
        """Deform for the slider's value, redraw, and report the handle's distance to target."""
        A, t = self.affine(self.slider.value)
        self.V = self.editor.deform_affine(A, t)
        self._mesh.points[:] = self.V
        self._handle_points.points[:] = self.V[self.editor.handles]
        self._mesh.Modified()
        self.plotter.update_bounds_axes()      # the labelled axes follow the deformed mesh
        self.plotter.reset_camera()
        self.plotter.camera.zoom(0.85)         # room for the axes' labels and the legend
        self.image.value = scene_editing.png_bytes(self.plotter)
        target = self.editor.V[self.editor.handles] @ A.T + t
        miss = np.linalg.norm(self.V[self.editor.handles] - target, axis=1).max()
        self.status.value = (f"θ = {self.slider.value:.0f}°: largest distance of a handle vertex "
                             f"from its target {miss:.1e}")

    def close(self):
        self.plotter.close()

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        bundle["text/plain"] = f"HandleDragControl(θ = {self.slider.value:.0f}°)"
        return bundle


__all__ = ["HandleDragControl", "rotation_about"]
