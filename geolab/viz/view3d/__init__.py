"""One live 3D view for the course: a three.js scene in the browser, driven over anywidget.

:class:`View3D` shows a triangle mesh (per-vertex colours, a highlighted handle and region),
control points with their net, labels at points and a title, all drawn by three.js in the
browser (orbit with the left button, zoom with the wheel, pan with the right button). A vertex or
a control point picked by the mouse is dragged in the plane through it that faces the camera;
each move asks the kernel for new positions through a callback, and only the rows that changed
travel back, as binary float32 buffers. The browser recomputes the normals.

Pacing: the browser keeps at most one drag request waiting for its answer; moves made meanwhile
replace the one pending request. A slow kernel therefore never builds a queue, and the picture
always shows the answer to the latest position the kernel has seen. The browser applies an answer
to the changed rows only (their normals, their ranges of the GPU buffers), and with software
WebGL it shows frames through an asynchronous read-back, so that drawing never holds up the
answers (js/README.md). An ``{"type": "echo"}`` message is answered at once: the browser test
times small-message round trips with it.

Offline: the JavaScript (three.js included) is one ES module, ``vendor/widget.js`` (generated: three.js with our source bundled in), built from
``js/`` by esbuild (``npm --prefix js ci && npm --prefix js run build``) and committed; nothing is
fetched at run time. A display also carries a PNG of the scene rendered off screen by pyvista,
so a notebook saved after a run still shows the scene where no kernel is running.

Examples
--------
Drag the handle of a mesh editor; the region follows through the prefactored solve
(``geolab.LaplacianEditor.deform``; for a rigid motion of the whole handle,
``deform_affine(A, t)`` is one small dense product instead):

>>> import numpy as np
>>> import geolab
>>> from geolab.viz.view3d import View3D
>>> from geolab.viz.view3d import _example_plate
>>> V, F = _example_plate()                     # a 12 x 12 plate, z = 0
>>> handle = [int(np.argmin(np.linalg.norm(V - [0.5, 0.5, 0], axis=1)))]
>>> roi = np.flatnonzero(np.linalg.norm(V - V[handle[0]], axis=1) < 0.3)
>>> editor = geolab.LaplacianEditor(V, F, handles=handle, roi=roi)
>>> def follow(index, position):
...     return editor.deform([position])        # all positions: the view sends what changed
>>> view = View3D(V, F, handle=handle, on_drag=follow, title="drag the red vertex",
...               picture=False)
>>> sent = view.simulate_drag(handle[0], [0.5, 0.5, 0.2])   # what a mouse move does
>>> round(float(view.vertices[handle[0], 2]), 2)   # held softly (w = 1): short of 0.2
0.17
>>> sent["changed"] <= len(roi) < len(V)        # only the region travelled
True
"""

from __future__ import annotations

import base64
from pathlib import Path

import numpy as np

from geolab.checks import as_faces, as_float_array, as_integer_array, as_vertices

from ..._optional import require as _require

_require("anywidget", "plot", "geolab.viz.view3d")  # a clear message when it is missing
import anywidget
import traitlets  # comes with ipywidgets, which anywidget needs

from .framing import DRAG_FILL, FILL, FOV, fit_camera
from .labels import stack_labels

__all__ = ["View3D"]

STATIC = Path(__file__).resolve().parent / "vendor"
PICK_CHOICES = ("vertices", "points", "both", "none")
PICTURE_SIZE = (720, 480)
#: The mesh's colour where none is given, and the tint of the region's vertices: the same in the
#: browser (BASE_COLOR, REGION_COLOR in js/src/widget.js) and in the saved picture.
BASE_COLOR = (0.72, 0.78, 0.88)
REGION_COLOR = (0.98, 0.85, 0.45)


def _example_plate(n=12):
    """A flat n x n grid of triangles on [0, 1]^2 (the docstring's example mesh)."""
    s = np.linspace(0.0, 1.0, n)
    x, y = np.meshgrid(s, s, indexing="ij")
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)])
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (i * n + j).ravel()
    F = np.concatenate(
        [np.column_stack([a, a + n, a + n + 1]), np.column_stack([a, a + n + 1, a + 1])]
    )
    return V, F


def _f32(array):
    return np.ascontiguousarray(array, dtype="<f4").tobytes()


def _u32(array):
    return np.ascontiguousarray(array, dtype="<u4").tobytes()


def _as_rows(value, name, n_rows=None):
    """A finite float array of 3-D points as rows, shape (n, 3) (n_rows when given)."""
    arr = as_float_array(value, name)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{name} must be 3-D points as rows, shape (n, 3), got shape {arr.shape}")
    if n_rows is not None and arr.shape[0] != n_rows:
        raise ValueError(f"{name} must hold {n_rows} rows, got {arr.shape[0]}")
    return arr


def _as_indices(value, name, n):
    arr = as_integer_array(value, name).ravel()
    bad = (arr < 0) | (arr >= n)
    if np.any(bad):
        raise ValueError(f"{name} holds {int(arr[bad][0])}: indices must lie in 0..{n - 1}")
    return arr


class View3D(anywidget.AnyWidget):
    """A live three.js view of a mesh and control points, with picking and dragging.

    Parameters
    ----------
    V : (#V, 3) float array, optional
        Mesh vertices (sent as float32).
    F : (#F, 3) int array, optional
        Triangles (sent as uint32); required with ``V``.
    colors : (#V, 3) float array in [0, 1], optional
        A colour per vertex (RGB).
    points : (#P, 3) float array, optional
        Control points, drawn as blue dots.
    net : (#E, 2) int array, optional
        Edges of the control net, as pairs of indices into ``points``.
    handle, region : sequences of vertex indices
        Handle vertices (red dots) and the region of influence (tinted).
    labels : sequence of ``(text, where)``
        ``where`` is a 3-D point, or ``("vertex", i)`` / ``("point", i)`` to follow one.
    title : str
        Shown above the scene (HTML, so it always shows), and in the picture.
    pick : {"vertices", "points", "both", "none"}
        What the mouse picks; a press elsewhere orbits.
    on_drag : callable ``(index, position) -> update``, optional
        Called for each move of a dragged mesh vertex with its index and the (3,) position under
        the mouse. Returns None (nothing changes), all positions (#V, 3) (only the rows that
        differ are sent), or ``(indices, positions)`` for the region that changed.
    on_drag_point : callable ``(index, position) -> update``, optional
        The same for a control point; the update may also be a dict ``{"points": ..., "mesh":
        ...}`` (move the point and re-tessellate the surface). Without it the point just moves.
    on_release : callable ``(target, index)``, optional
        Called when the mouse button is released ("mesh" or "points").
    width, height : int
        Pixels; width 0 fits the notebook cell.
    picture : bool
        Add a PNG of the scene to the display (for saved notebooks).
    """

    _esm = STATIC / "widget.js"

    positions = traitlets.Bytes(b"").tag(sync=True)
    faces = traitlets.Bytes(b"").tag(sync=True)
    colors = traitlets.Bytes(b"").tag(sync=True)
    points = traitlets.Bytes(b"").tag(sync=True)
    net = traitlets.Bytes(b"").tag(sync=True)
    handle = traitlets.List(traitlets.Int()).tag(sync=True)
    region = traitlets.List(traitlets.Int()).tag(sync=True)
    labels = traitlets.List(traitlets.Dict()).tag(sync=True)
    title = traitlets.Unicode("").tag(sync=True)
    pick = traitlets.Enum(PICK_CHOICES, "vertices").tag(sync=True)
    width = traitlets.Int(0).tag(sync=True)
    height = traitlets.Int(420).tag(sync=True)
    camera_reset = traitlets.Int(0).tag(sync=True)

    def __init__(
        self,
        V=None,
        F=None,
        *,
        colors=None,
        points=None,
        net=None,
        handle=(),
        region=(),
        labels=(),
        title="",
        pick="vertices",
        on_drag=None,
        on_drag_point=None,
        on_release=None,
        width=0,
        height=420,
        picture=True,
    ):
        # every argument is checked before anything is sent
        if (V is None) != (F is None):
            raise ValueError("V and F must be given together (or neither)")
        if V is not None:
            V = as_vertices(V, "V")
            F = as_faces(F, len(V), "F")
        else:
            V, F = np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
        n = len(V)
        rgb = None
        if colors is not None:
            rgb = _as_rows(colors, "colors", n)
            if np.any((rgb < 0) | (rgb > 1)):
                raise ValueError("colors must lie in [0, 1] (RGB per vertex)")
        P = np.zeros((0, 3)) if points is None else _as_rows(points, "points")
        E = np.zeros((0, 2), dtype=np.int64)
        if net is not None:
            E = as_integer_array(net, "net", "integer point indices")
            if E.ndim != 2 or E.shape[1] != 2:
                raise ValueError(f"net must be edges as rows, shape (#E, 2), got shape {E.shape}")
            _as_indices(E, "net", len(P))
        handle = _as_indices(list(handle), "handle", n).tolist()
        region = _as_indices(list(region), "region", n).tolist()
        label_list = [self._label(item, k, n, len(P)) for k, item in enumerate(labels)]
        if not isinstance(title, str):
            raise ValueError(f"title must be text, got {type(title).__name__}")
        if pick not in PICK_CHOICES:
            raise ValueError(f"pick must be one of {', '.join(PICK_CHOICES)}, got {pick!r}")
        for name, fn in (
            ("on_drag", on_drag),
            ("on_drag_point", on_drag_point),
            ("on_release", on_release),
        ):
            if fn is not None and not callable(fn):
                raise ValueError(f"{name} must be callable, got {type(fn).__name__}")
        for name, value in (("width", width), ("height", height)):
            if not isinstance(value, (int, np.integer)) or value < 0 or value > 10000:
                raise ValueError(
                    f"{name} must be a whole number of pixels in 0..10000, got {value!r}"
                )
        if height == 0:
            raise ValueError("height must be at least 1 pixel")
        self._V = V.astype(np.float64, copy=True)
        self._F = F
        self._rgb = rgb
        self._P = P.astype(np.float64, copy=True)
        self._E = E
        self._stale = False  # positions changed by updates since the traits were last set
        self.on_drag = on_drag
        self.on_drag_point = on_drag_point
        self.on_release = on_release
        self.picture = bool(picture)
        self.last_pick = None
        self.last_error = None
        self.sent_bytes = 0  # payload of update messages so far (the benchmark reads it)
        super().__init__(
            positions=_f32(V),
            faces=_u32(F),
            colors=b"" if rgb is None else _f32(rgb),
            points=_f32(P),
            net=_u32(E),
            handle=handle,
            region=region,
            labels=label_list,
            title=title,
            pick=pick,
            width=int(width),
            height=int(height),
        )
        self.on_msg(self._on_message)

    # ---- what the view holds ----------------------------------------------------------------
    @property
    def vertices(self):
        """The mesh's current positions, (#V, 3), updates included (a read-only view)."""
        out = self._V.view()
        out.flags.writeable = False
        return out

    @property
    def control_points(self):
        """The current control points, (#P, 3) (a read-only view)."""
        out = self._P.view()
        out.flags.writeable = False
        return out

    def set_labels(self, labels):
        """Show other labels: a sequence of ``(text, where)``, checked as the constructor's."""
        self.labels = [
            self._label(item, k, len(self._V), len(self._P)) for k, item in enumerate(labels)
        ]

    @staticmethod
    def _label(item, k, n, n_points):
        name = f"labels[{k}]"
        try:
            text, where = item
        except (TypeError, ValueError):
            raise ValueError(f"{name} must be a pair (text, where), got {item!r}") from None
        if isinstance(where, tuple) and len(where) == 2 and where[0] in ("vertex", "point"):
            kind, i = where
            limit = n if kind == "vertex" else n_points
            i = int(_as_indices([i], f"{name}'s {kind} index", limit)[0])
            return {"text": str(text), kind: i}
        at = as_float_array(where, f"{name}'s position")
        if at.shape != (3,):
            raise ValueError(f"{name}'s position must be a 3-D point, got shape {at.shape}")
        return {"text": str(text), "at": at.tolist()}

    # ---- updates: only what changed travels --------------------------------------------------
    def _rows_to_send(self, current, update, name):
        """(indices, positions) of the rows an update changes; ``update`` is all positions or
        a pair ``(indices, positions)``."""
        if isinstance(update, tuple) and len(update) == 2:
            idx = _as_indices(update[0], f"{name} indices", len(current))
            rows = _as_rows(update[1], f"{name} positions", len(idx))
        else:
            full = _as_rows(update, f"{name} positions", len(current))
            idx = np.flatnonzero(np.any(full != current, axis=1))
            rows = full[idx]
        return idx, rows

    def update(self, positions, target="mesh", seq=None):
        """Move vertices (``target="mesh"``) or control points (``"points"``) in the browser.

        ``positions`` is every position (#V, 3), of which only the rows that differ from the
        current ones are sent, or a pair ``(indices, positions)``. Returns the number of rows
        sent. The browser recomputes the normals.
        """
        if target not in ("mesh", "points"):
            raise ValueError(f"target must be 'mesh' or 'points', got {target!r}")
        current = self._V if target == "mesh" else self._P
        idx, rows = self._rows_to_send(current, positions, target)
        current[idx] = rows
        self._stale = True
        buffers = [_u32(idx), _f32(rows)]
        content = {"type": "update", "target": target}
        if seq is not None:
            content["seq"] = seq
        self.sent_bytes += sum(len(b) for b in buffers)
        self.send(content, buffers)
        return len(idx)

    def sync(self):
        """Send the whole current state again (after updates): a new view starts from it."""
        if self._stale:
            self.positions = _f32(self._V)
            self.points = _f32(self._P)
            self._stale = False

    # ---- messages from the browser --------------------------------------------------------
    def _on_message(self, _widget, content, _buffers):
        kind = content.get("type") if isinstance(content, dict) else None
        if kind == "echo":  # a small-message round trip, timed by the browser (TCP_NODELAY)
            self.send({"type": "echo", "id": content.get("id")})
        elif kind == "pick":
            self.last_pick = (content.get("target"), content.get("index"))
        elif kind == "drag":
            self._answer_drag(content)
        elif kind == "release" and self.on_release is not None:
            self.on_release(content.get("target"), content.get("index"))

    def _answer_drag(self, content):
        seq = content.get("seq")
        try:
            result = self._drag_result(
                content.get("target"), content.get("index"), content.get("position")
            )
            self._send_result(result, seq)
        except Exception as exc:
            self.last_error = exc
            self.send({"type": "ack", "seq": seq, "error": f"{type(exc).__name__}: {exc}"})
            raise

    def _drag_result(self, target, index, position):
        target = "points" if target == "points" else "mesh"
        n = len(self._P) if target == "points" else len(self._V)
        index = int(_as_indices([index], "index", n)[0])
        position = as_float_array(position, "position")
        if position.shape != (3,):
            raise ValueError(f"position must be a 3-D point, got shape {position.shape}")
        self.last_pick = (target, index)
        if target == "mesh":
            return {} if self.on_drag is None else {"mesh": self.on_drag(index, position)}
        if self.on_drag_point is None:
            return {"points": (np.array([index]), position[None, :])}
        result = self.on_drag_point(index, position)
        return result if isinstance(result, dict) else {"points": result}

    def _send_result(self, result, seq):
        todo = [(k, v) for k, v in result.items() if v is not None]
        for key, _ in todo:
            if key not in ("mesh", "points"):
                raise ValueError(
                    f"a drag callback's dict may hold 'mesh' and 'points', got {key!r}"
                )
        if not todo:
            self.send({"type": "ack", "seq": seq})
        for j, (target, update) in enumerate(todo):
            self.update(update, target=target, seq=seq if j == len(todo) - 1 else None)

    def simulate_drag(self, index, position, target="mesh"):
        """Do what one mouse move of a drag does, from Python: call the callback, send the
        update. Returns ``{"changed": rows sent, "bytes": payload bytes}`` (tests, benchmarks)."""
        before = self.sent_bytes
        result = self._drag_result(target, index, position)
        rows = 0
        for target_k, update in result.items():
            if update is not None:
                rows += self.update(update, target=target_k)
        return {"changed": rows, "bytes": self.sent_bytes - before}

    # ---- the static picture ---------------------------------------------------------------
    def picture_png(self, size=PICTURE_SIZE):
        """The scene rendered off screen by pyvista, as PNG bytes (same camera direction)."""
        # geolab.viz.scene makes VTK render through EGL where there is no display (else VTK
        # tries X first and warns on stderr, which the strict notebook tests would see)
        from geolab.viz import scene as _scene

        pv = _scene.pv

        plotter = pv.Plotter(off_screen=True, window_size=list(size))
        try:
            plotter.set_background("white")
            if len(self._F):
                faces = np.column_stack([np.full(len(self._F), 3), self._F]).ravel()
                surface = pv.PolyData(self._V.copy(), faces)
                if self._rgb is not None or self.region:
                    rgb = np.empty((len(self._V), 3))
                    rgb[:] = BASE_COLOR if self._rgb is None else self._rgb
                    rgb[np.asarray(self.region, dtype=int)] = REGION_COLOR  # as the browser tints
                    surface.point_data["rgb"] = np.round(255 * rgb).astype(np.uint8)
                    plotter.add_mesh(surface, scalars="rgb", rgb=True, smooth_shading=True)
                else:
                    plotter.add_mesh(surface, color=BASE_COLOR, smooth_shading=True)
                if self.handle:
                    plotter.add_points(
                        self._V[self.handle],
                        color="#d62728",
                        point_size=9,
                        render_points_as_spheres=True,
                    )
            if len(self._P):
                plotter.add_points(
                    self._P, color="#1f77b4", point_size=10, render_points_as_spheres=True
                )
                if len(self._E):
                    lines = np.column_stack([np.full(len(self._E), 2), self._E]).ravel()
                    plotter.add_mesh(pv.PolyData(self._P.copy(), lines=lines), color="#1f77b4")
            if self.title:
                plotter.add_text(self.title, position="upper_edge", font_size=11, color="black")
            # the browser's camera (framing.py): same direction, same field of view, same fit
            shown = [self._V] if len(self._F) else []
            fill = FILL if self.pick == "none" else DRAG_FILL
            target, position = fit_camera(
                np.vstack([*shown, self._P]), size[0] / size[1], fill=fill
            )
            camera = plotter.camera
            camera.view_angle = FOV
            camera.focal_point, camera.position, camera.up = target, position, (0.0, 0.0, 1.0)
            plotter.renderer.ResetCameraClippingRange()
            if self.labels:
                self._add_labels(plotter, size)
            image = plotter.screenshot(return_img=True)
        finally:
            plotter.close()
        from io import BytesIO

        from PIL import Image

        out = BytesIO()
        Image.fromarray(image).save(out, format="PNG")
        return out.getvalue()

    def _add_labels(self, plotter, size):
        """The labels as text on the picture, where the browser puts them (labels.py)."""
        import vtk  # pyvista's own VTK

        renderer = plotter.renderer
        height = size[1]
        to_pixels = vtk.vtkCoordinate()
        to_pixels.SetCoordinateSystemToWorld()
        actors, anchors, sizes = [], [], []
        for label in self.labels:
            to_pixels.SetValue(*map(float, self._label_point(label)))
            x, y = to_pixels.GetComputedDoubleDisplayValue(renderer)
            actor = vtk.vtkTextActor()
            actor.SetInput(str(label["text"]))
            text = actor.GetTextProperty()
            text.SetFontSize(12)
            text.SetColor(0.07, 0.07, 0.07)
            text.SetBackgroundColor(1.0, 1.0, 1.0)
            text.SetBackgroundOpacity(0.75)
            box = [0.0] * 4
            actor.GetBoundingBox(renderer, box)  # xmin, xmax, ymin, ymax in pixels
            actors.append(actor)
            anchors.append((x, height - y))  # from the top, as in the page
            sizes.append((box[1] - box[0] + 4, box[3] - box[2] + 2))  # the page's 2 px padding
        for actor, (left, top), (_w, h) in zip(
            actors, stack_labels(anchors, sizes), sizes, strict=True
        ):
            actor.SetPosition(left + 2, height - top - h + 1)  # VTK counts from the bottom
            renderer.AddViewProp(actor)

    def _label_point(self, label):
        if "vertex" in label:
            return self._V[label["vertex"]]
        if "point" in label:
            return self._P[label["point"]]
        return np.asarray(label["at"], dtype=float)

    def _repr_mimebundle_(self, **kwargs):
        self.sync()
        bundle = super()._repr_mimebundle_(**kwargs)
        if bundle is None or not self.picture:
            return bundle
        data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
        data = dict(data)
        data["image/png"] = base64.b64encode(self.picture_png()).decode("ascii")
        return data, metadata
