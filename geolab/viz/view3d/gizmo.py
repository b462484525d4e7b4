"""A rotate gizmo for :class:`~geolab.viz.view3d.View3D`: turn a handle about an axis.

:class:`GizmoView3D` is a View3D with two modes. In **move** mode it is the plain view: a picked
vertex or control point is dragged in the plane facing the camera. In **rotate** mode (the
"rotate" button of the view's bar, or the key ``r`` while the view has the focus) a press of the
left button anywhere on the canvas starts a turn about the axis ``rotate_axis`` through
``rotate_center`` (x, y, z on the bar or the keyboard choose the axis), drawn as an orange ring.
The browser measures the angle the mouse sweeps about the centre's projection on the screen and
sends it, with the axis, to the kernel; the callback ``on_rotate(axis, angle)`` answers with the
new positions, as ``on_drag`` does. The angle is counted from the start of the turn (the press),
so a callback that keeps a committed pose turns it by ``angle`` and commits on release
(``on_release("rotate", -1)``). The pacing is the drag's: one request in flight.

Examples
--------
>>> import numpy as np
>>> from geolab.viz.view3d import _example_plate
>>> V, F = _example_plate(4)
>>> def turned(axis, angle):                      # the whole plate about z through the centre
...     R = rotation_matrix(axis, angle)
...     return (V - 0.5) @ R.T + 0.5
>>> view = GizmoView3D(V, F, axis=[0, 0, 1], center=[0.5, 0.5, 0.0], on_rotate=turned,
...                    picture=False)
>>> _ = view.simulate_rotate(np.pi / 2)
>>> np.round(view.vertices[0], 12).tolist()       # the corner (0, 0) went to (1, 0)
[1.0, 0.0, 0.0]
"""

from __future__ import annotations

import numpy as np
import traitlets

from geolab.checks import as_float_array
from geolab.meshes.rotations import rotation_about

from . import View3D

__all__ = ["GizmoView3D", "rotation_matrix"]

MODES = ("move", "rotate")


#: The 3 x 3 rotation by ``angle`` (radians) about ``axis``: Rodrigues' formula, as
#: :func:`geolab.rotation_about` computes it (one implementation, kept under this name here).
rotation_matrix = rotation_about


def _unit(axis, name="axis"):
    a = as_float_array(axis, name)
    if a.shape != (3,) or not np.linalg.norm(a) > 0:
        raise ValueError(f"{name} must be a nonzero 3-D vector, got {axis!r}")
    return a / np.linalg.norm(a)


class GizmoView3D(View3D):
    """A :class:`View3D` whose handle can also be turned about an axis (see the module).

    Parameters
    ----------
    V, F : the mesh, as for View3D
    axis : (3,) the axis of a turn (the bar's x / y / z change it in the browser)
    center : (3,) the point the axis goes through; default the handle's centroid
    radius : float, the drawn ring's radius; default a fifth of the mesh's extent
    on_rotate : callable ``(axis, angle) -> update``
        ``angle`` (radians) is counted from the start of the turn; the update is what
        ``on_drag`` returns (all positions, or ``(indices, positions)``).
    mode : {"move", "rotate"}
    **kwargs : everything else View3D takes (handle, region, on_drag, on_release, title, ...)
    """

    gizmo = traitlets.Bool(True).tag(sync=True)
    mode = traitlets.Enum(MODES, "move").tag(sync=True)
    rotate_axis = traitlets.List(traitlets.Float(), [0.0, 0.0, 1.0]).tag(sync=True)
    rotate_center = traitlets.List(traitlets.Float(), [0.0, 0.0, 0.0]).tag(sync=True)
    rotate_radius = traitlets.Float(0.2).tag(sync=True)

    def __init__(
        self, V, F, *, axis=(0.0, 0.0, 1.0), center=None, radius=None, on_rotate=None,
        mode="move", **kwargs,
    ):  # fmt: skip
        axis = _unit(axis)
        if on_rotate is not None and not callable(on_rotate):
            raise ValueError(f"on_rotate must be callable, got {type(on_rotate).__name__}")
        if mode not in MODES:
            raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
        super().__init__(V, F, **kwargs)
        if center is None:
            rows = self._V[self.handle] if self.handle else self._V
            center = rows.mean(axis=0) if len(rows) else np.zeros(3)
        center = as_float_array(center, "center")
        if center.shape != (3,):
            raise ValueError(f"center must be a 3-D point, got shape {center.shape}")
        if radius is None:
            extent = np.ptp(self._V, axis=0).max() if len(self._V) else 1.0
            radius = 0.2 * float(extent)
        if not float(radius) > 0:
            raise ValueError(f"radius must be a positive number, got {radius!r}")
        self.on_rotate = on_rotate
        self.rotate_axis = axis.tolist()
        self.rotate_center = center.tolist()
        self.rotate_radius = float(radius)
        self.mode = mode
        self.last_turn = None  # (axis, angle) of the last turn answered

    def _on_message(self, widget, content, buffers):
        if isinstance(content, dict) and content.get("type") == "rotate":
            self._answer_rotate(content)
            return
        super()._on_message(widget, content, buffers)

    def _rotate_result(self, axis, angle):
        axis = _unit(axis if axis is not None else self.rotate_axis)
        angle = as_float_array(angle, "angle")
        if angle.shape != ():
            raise ValueError(f"angle must be one number, got shape {angle.shape}")
        self.last_turn = (axis, float(angle))
        if self.on_rotate is None:
            return {}
        return {"mesh": self.on_rotate(axis, float(angle))}

    def _answer_rotate(self, content):
        seq = content.get("seq")
        try:
            result = self._rotate_result(content.get("axis"), content.get("angle"))
            self._send_result(result, seq)
        except Exception as exc:
            self.last_error = exc
            self.send({"type": "ack", "seq": seq, "error": f"{type(exc).__name__}: {exc}"})
            raise

    def simulate_rotate(self, angle, axis=None):
        """Do what one mouse move of a turn does (angle from the turn's start), from Python.
        Returns ``{"changed": rows sent, "bytes": payload bytes}``."""
        before = self.sent_bytes
        rows = 0
        for target, update in self._rotate_result(axis, angle).items():
            if update is not None:
                rows += self.update(update, target=target)
        return {"changed": rows, "bytes": self.sent_bytes - before}

    def simulate_release(self, target="mesh", index=-1):
        """Do what releasing the mouse button does: ``on_release(target, index)``."""
        if self.on_release is not None:
            self.on_release(target, index)
