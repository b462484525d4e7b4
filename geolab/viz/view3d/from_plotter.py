"""A pyvista Plotter as a live :class:`~geolab.viz.view3d.View3D`: the course's one 3D view.

Every scene of the course is built as a :class:`pyvista.Plotter` (``geolab.viz.scene`` and its
helpers), which renders the static picture that the tests, the saved notebooks and the site keep.
In a live kernel, :func:`geolab.viz.scene.show` hands the same plotter to :func:`from_plotter`,
which reads what VTK would draw and sends it to the browser, where three.js draws it:

* every renderer (a subplot) becomes a panel of **one** canvas, so a row of panels costs one
  WebGL context; each panel starts from its renderer's camera (position, focal point, view up,
  view angle) and can be turned on its own, or with the others when pyvista linked the views;
* each actor's data set becomes triangles (polygons are triangulated by VTK), line segments
  (control nets, moves, the edges of ``show_edges``) or points, with the actor's colour, opacity,
  line width and point size; scalars are mapped to colours by **the actor's own lookup table**
  (``vtkMapper.MapScalars``), so the colours are the picture's;
* text becomes HTML: titles and legends (``add_text``, corner annotations) at their place in the
  panel, point labels (``add_point_labels``: valences, stencil weights, P_i) at their 3-D points,
  a scalar bar as a colour ramp with its range, and the axes' bounds with x, y, z;
* the picture is the plotter's own screenshot, displayed exactly as pyvista's static backend
  displays it (the same PNG, JPEG and text), so a notebook saved after a live run and stripped
  of its widget views (:mod:`geolab.viz.view3d.saving`) equals one run statically.

The plotter is closed after the conversion: the view needs none of its VTK objects.
"""

from __future__ import annotations

import numpy as np

from . import View3D, _f32, _u32, traitlets

__all__ = ["PlotterView", "from_plotter", "plotter_panels"]

#: Corner annotation slots (vtkCornerAnnotation's order): where each text sits in its panel.
CORNERS = (
    ("left", "bottom"),
    ("right", "bottom"),
    ("left", "top"),
    ("right", "top"),
    ("center", "bottom"),
    ("right", "middle"),
    ("left", "middle"),
    ("center", "top"),
)
_JUSTIFY = ("left", "center", "right")
_VJUSTIFY = ("bottom", "middle", "top")
_RAMP_STEPS = 16


def _rgb(value):
    return [float(c) for c in tuple(value)[:3]]


def _vtk_to_numpy(array):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    return vtk_to_numpy(array)


def _cell_segments(cells):
    """Line segments (k, 2) of a vtkCellArray of polylines: each run of points, pairwise."""
    if cells is None or cells.GetNumberOfCells() == 0:
        return np.zeros((0, 2), dtype=np.int64)
    offsets = _vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64)
    conn = _vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
    if len(conn) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    keep = np.ones(len(conn) - 1, dtype=bool)
    starts = offsets[1:-1]
    keep[starts[starts >= 1] - 1] = False  # no segment from one polyline's end to the next
    k = np.flatnonzero(keep)
    return np.column_stack([conn[k], conn[k + 1]])


def _mapped_colors(mapper, data):
    """The colours VTK gives ``data``'s points or cells through ``mapper``'s lookup table.

    Returns ``(rgb, where)``: rgb (n, 3) floats in [0, 1] and where "point" or "cell", or
    ``(None, None)`` when the mapper shows no scalars (the actor's colour is used).
    """
    if mapper is None or not mapper.GetScalarVisibility():
        return None, None
    # with interpolation before mapping VTK colours through a texture and MapScalars gives no
    # colours: ask for them per point (the same table, looked up at the vertices)
    interpolate = mapper.GetInterpolateScalarsBeforeMapping()
    mapper.SetInterpolateScalarsBeforeMapping(False)
    try:
        colors = mapper.MapScalars(1.0)
        colors = None if colors is None else _vtk_to_numpy(colors).copy()
    finally:
        mapper.SetInterpolateScalarsBeforeMapping(interpolate)
    if colors is None or len(colors) == 0:
        return None, None
    rgba = colors.reshape(len(colors), -1)
    rgb = rgba[:, :3].astype(np.float64) / 255.0
    mode = mapper.GetScalarMode()  # 2, 4: cell data or cell field data
    n_points, n_cells = data.GetNumberOfPoints(), data.GetNumberOfCells()
    if mode in (2, 4) or (len(rgb) == n_cells and len(rgb) != n_points):
        return (rgb, "cell") if len(rgb) == n_cells else (None, None)
    return (rgb, "point") if len(rgb) == n_points else (None, None)


def _as_polydata(data):
    import pyvista as pv

    data = pv.wrap(data)
    if not isinstance(data, pv.PolyData):
        data = data.extract_surface()
    return data


def _actor_items(actor):
    """What one vtkActor draws: a list of dicts of kind "mesh", "lines" or "points"."""
    import pyvista as pv

    mapper = actor.GetMapper()
    if mapper is None:
        return []
    mapper.Update()
    data = mapper.GetInput()
    if data is None:
        return []
    source = _as_polydata(data)
    if source.n_points == 0:
        return []
    prop = actor.GetProperty()
    color = _rgb(prop.GetColor())
    opacity = float(prop.GetOpacity())
    rgb, where = _mapped_colors(mapper, source)
    style = prop.GetRepresentation()  # 0 points, 1 wireframe, 2 surface
    round_points = bool(prop.GetRenderPointsAsSpheres())
    point_size = float(prop.GetPointSize())
    line_width = float(prop.GetLineWidth())
    items = []
    V = np.asarray(source.points, dtype=np.float64)
    point_rgb = rgb if where == "point" else None

    def points_item(P, colors):
        return {
            "kind": "points",
            "positions": _f32(P),
            "colors": b"" if colors is None else _f32(colors),
            "color": color,
            "opacity": opacity,
            "size": point_size,
            "round": round_points,
        }

    def lines_item(P, segments, colors, line_color, width):
        return {
            "kind": "lines",
            "positions": _f32(P),
            "segments": _u32(segments),
            "colors": b"" if colors is None else _f32(colors),
            "color": line_color,
            "opacity": opacity,
            "width": width,
        }

    if style == 0:
        return [points_item(V, point_rgb)]
    if style == 1:
        edges = source.extract_all_edges()
        segments = _cell_segments(edges.GetLines())
        edge_rgb = None
        if point_rgb is not None and edges.n_points == source.n_points:
            edge_rgb = point_rgb
        return [lines_item(np.asarray(edges.points), segments, edge_rgb, color, line_width)]

    # a surface: polygons as triangles (VTK's triangulation, which keeps the points and
    # drops lines and vertices), plus the lines and vertices the data set holds
    n_lines, n_verts = source.GetNumberOfLines(), source.GetNumberOfVerts()
    if source.GetNumberOfPolys() or source.GetNumberOfStrips():
        marked = pv.PolyData(V, faces=source.GetPolys(), strips=source.GetStrips())
        if where == "cell":
            first = n_verts + n_lines  # VTK numbers cells: vertices, lines, polygons, strips
            marked.cell_data["__geolab_cell"] = first + np.arange(marked.n_cells)
        tri = marked.triangulate()
        faces = _vtk_to_numpy(tri.GetPolys().GetConnectivityArray()).astype(np.int64)
        faces = faces.reshape(-1, 3)
        TV = np.asarray(tri.points, dtype=np.float64)
        mesh = {"kind": "mesh", "color": color, "opacity": opacity}
        mesh["flat"] = prop.GetInterpolation() == 0
        if where == "cell":
            cells = np.asarray(tri.cell_data["__geolab_cell"])
            # a colour per face: each triangle gets corners of its own
            mesh["positions"] = _f32(TV[faces].reshape(-1, 3))
            mesh["faces"] = _u32(np.arange(3 * len(faces)))
            mesh["colors"] = _f32(np.repeat(rgb[cells], 3, axis=0))
            mesh["flat"] = True
        else:
            mesh["positions"] = _f32(TV)
            mesh["faces"] = _u32(faces)
            mesh["colors"] = b"" if point_rgb is None else _f32(point_rgb)
        items.append(mesh)
        if prop.GetEdgeVisibility():
            edges = marked.extract_all_edges()
            items.append(
                lines_item(
                    np.asarray(edges.points),
                    _cell_segments(edges.GetLines()),
                    None,
                    _rgb(prop.GetEdgeColor()),
                    line_width,
                )
            )
    if n_lines:
        segments = _cell_segments(source.GetLines())
        items.append(lines_item(V, segments, point_rgb, color, line_width))
    if n_verts:
        ids = np.unique(_vtk_to_numpy(source.GetVerts().GetConnectivityArray()).astype(np.int64))
        items.append(points_item(V[ids], None if point_rgb is None else point_rgb[ids]))
    return items


def _lut_color(lut, value):
    rgb = [0.0, 0.0, 0.0]
    lut.GetColor(value, rgb)  # the form every VTK wrapping (and pyvista's subclass) offers
    return [float(c) for c in rgb]


def _format(fmt, value):
    """A number in a VTK label format: printf style ("%.2f") or Python's ("{:.1f}")."""
    fmt = fmt or "%.3g"
    try:
        return fmt.format(value) if "{" in fmt else fmt % value
    except (ValueError, TypeError):
        return f"{value:.3g}"


def _text_style(tp, scale=1.0):
    return {
        "size": float(tp.GetFontSize()) * scale,
        "color": _rgb(tp.GetColor()),
        "bold": bool(tp.GetBold()),
    }


def _point_labels(actor2d):
    """Labels at points of ``add_point_labels``: [{text, at, size, color, background, ...}]."""
    mapper = actor2d.GetMapper()
    if mapper is None or not mapper.IsA("vtkLabelPlacementMapper"):
        return []
    hierarchy = mapper.GetInputAlgorithm()
    if hierarchy is None or not hierarchy.IsA("vtkPointSetToLabelHierarchy"):
        return []
    data = hierarchy.GetInputDataObject(0, 0)
    if data is None:
        return []
    names = data.GetPointData().GetAbstractArray(hierarchy.GetLabelArrayName())
    if names is None:
        return []
    P = _vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
    style = _text_style(hierarchy.GetTextProperty())
    background = None
    if mapper.GetShape() != 0 and mapper.GetBackgroundOpacity() > 0:
        background = _rgb(mapper.GetBackgroundColor()) + [float(mapper.GetBackgroundOpacity())]
    return [
        dict(style, text=str(names.GetValue(i)), at=P[i].tolist(), background=background)
        for i in range(names.GetNumberOfValues())
    ]


def _panel_fraction(renderer, display_xy):
    """A display position (pixels from the window's lower left) as fractions of the panel."""
    width, height = renderer.GetRenderWindow().GetSize()
    x0, y0, x1, y1 = renderer.GetViewport()
    fx = (display_xy[0] / width - x0) / max(x1 - x0, 1e-9)
    fy = (display_xy[1] / height - y0) / max(y1 - y0, 1e-9)
    return [float(fx), float(fy)]


def _texts(renderer, prop):
    """Text in the panel's plane (titles, legends, corner annotations, a scalar bar)."""
    out = []
    if prop.IsA("vtkCornerAnnotation"):
        tp = prop.GetTextProperty()
        for slot, (h, v) in enumerate(CORNERS):
            text = prop.GetText(slot)
            if text:
                x = {"left": 0.005, "center": 0.5, "right": 0.995}[h]
                y = {"bottom": 0.005, "middle": 0.5, "top": 0.995}[v]
                # VTK sizes corner text with the panel (about 1.2 times the property's size in
                # the course's 720 x 540 windows), and down to fit: "fit" asks the browser to
                # shrink it the same way
                style = _text_style(tp, scale=1.2)
                out.append(dict(style, kind="text", text=text, at=[x, y], h=h, v=v, fit=True))
    elif prop.IsA("vtkTextActor"):
        text = prop.GetInput()
        if text:
            tp = prop.GetTextProperty()
            at = prop.GetPositionCoordinate().GetComputedDisplayValue(renderer)
            out.append(
                dict(
                    _text_style(tp),
                    kind="text",
                    text=text,
                    at=_panel_fraction(renderer, at),
                    h=_JUSTIFY[tp.GetJustification()],
                    v=_VJUSTIFY[tp.GetVerticalJustification()],
                )
            )
    elif prop.IsA("vtkScalarBarActor"):
        lut = prop.GetLookupTable()
        if lut is not None:
            lo, hi = lut.GetRange()
            values = np.linspace(lo, hi, _RAMP_STEPS)
            ramp = [_lut_color(lut, float(v)) for v in values]
            lower = prop.GetPositionCoordinate().GetComputedDisplayValue(renderer)
            upper = prop.GetPosition2Coordinate().GetComputedDisplayValue(renderer)
            n = max(prop.GetNumberOfLabels(), 2)
            ticks = [_format(prop.GetLabelFormat(), v) for v in np.linspace(lo, hi, n)]
            out.append(
                dict(
                    _text_style(prop.GetLabelTextProperty()),
                    kind="colorbar",
                    text=prop.GetTitle() or "",
                    at=_panel_fraction(renderer, lower),
                    to=_panel_fraction(renderer, upper),
                    vertical=bool(prop.GetOrientation() == 1),
                    ramp=ramp,
                    ticks=ticks,
                )
            )
    return out


def _axes(prop):
    """The bounds and titles of a vtkCubeAxesActor (``show_bounds``), drawn as a box's edges."""
    bounds = [float(b) for b in prop.GetBounds()]
    if not np.all(np.isfinite(bounds)) or bounds[0] > bounds[1]:
        return None
    counts = []
    fmt = prop.GetXLabelFormat() or "%.1f"
    for axis in range(3):
        labels = prop.GetAxisLabels(axis)
        counts.append(labels.GetNumberOfValues() if labels is not None else 0)
    return {
        "bounds": bounds,
        "titles": [prop.GetXTitle() or "x", prop.GetYTitle() or "y", prop.GetZTitle() or "z"],
        "format": fmt,
        "labels": [int(c) if c else 3 for c in counts],
        "color": _rgb(prop.GetTitleTextProperty(0).GetColor()),
        "size": float(prop.GetLabelTextProperty(0).GetFontSize()),
    }


def _camera(camera):
    return {
        "position": [float(c) for c in camera.GetPosition()],
        "focal": [float(c) for c in camera.GetFocalPoint()],
        "up": [float(c) for c in camera.GetViewUp()],
        "angle": float(camera.GetViewAngle()),
        "parallel": bool(camera.GetParallelProjection()),
        "scale": float(camera.GetParallelScale()),
    }


def plotter_panels(plotter):
    """The panels of a rendered plotter as the view's state: a list of dicts, one per renderer.

    Each panel holds ``viewport`` (x0, y0, x1, y1 as fractions of the window, from the lower
    left, as VTK's), ``background``, ``camera``, ``group`` (panels of one group share a
    camera), ``items`` (meshes, lines, points), ``labels`` (text at 3-D points), ``texts``
    (text and scalar bars placed in the panel) and ``axes`` (or None).
    """
    panels, cameras = [], []
    for renderer in plotter.renderers:
        camera = renderer.GetActiveCamera()
        group = next((k for k, c in enumerate(cameras) if c is camera), None)
        if group is None:
            cameras.append(camera)
            group = len(cameras) - 1
        panel = {
            "viewport": [float(c) for c in renderer.GetViewport()],
            "background": _rgb(renderer.GetBackground()),
            "camera": _camera(camera),
            "group": group,
            "items": [],
            "labels": [],
            "texts": [],
            "axes": None,
        }
        props = renderer.GetViewProps()
        props.InitTraversal()
        for _ in range(props.GetNumberOfItems()):
            prop = props.GetNextProp()
            if prop is None or not prop.GetVisibility():
                continue
            if prop.IsA("vtkCubeAxesActor"):
                panel["axes"] = _axes(prop)
            elif prop.IsA("vtkActor"):
                panel["items"].extend(_actor_items(prop))
            elif prop.IsA("vtkTextActor") or not prop.IsA("vtkActor2D"):
                panel["texts"].extend(_texts(renderer, prop))
            elif prop.IsA("vtkScalarBarActor") or prop.IsA("vtkCornerAnnotation"):
                panel["texts"].extend(_texts(renderer, prop))
            else:
                panel["labels"].extend(_point_labels(prop))
        panels.append(panel)
    return panels


def _static_display(image):
    """The display bundle pyvista's static backend gives this picture (a PIL image)."""
    try:
        from IPython import get_ipython

        shell = get_ipython()
    except ImportError:  # pragma: no cover - the plot extra brings IPython
        shell = None
    if shell is not None:
        data, metadata = shell.display_formatter.format(image)
        return dict(data), dict(metadata)
    import base64

    data = {"text/plain": repr(image)}
    for mime, method in (("image/png", "_repr_png_"), ("image/jpeg", "_repr_jpeg_")):
        raw = getattr(image, method, lambda: None)()
        if raw is not None:
            data[mime] = base64.b64encode(raw).decode("ascii")
    return data, {}


class PlotterView(View3D):
    """A :class:`View3D` of a whole pyvista scene, made by :func:`from_plotter`.

    ``panels`` holds the scene (see :func:`plotter_panels`); ``window`` the plotter's window
    size in pixels, whose aspect the view keeps (its width fits the notebook's).
    """

    panels = traitlets.List(traitlets.Dict()).tag(sync=True)
    window = traitlets.List(traitlets.Int()).tag(sync=True)

    def __init__(self, panels, window, static=None):
        super().__init__(picture=static is not None, height=max(1, int(window[1])))
        self._static = static
        self.panels = panels
        self.window = [int(window[0]), int(window[1])]

    def picture_png(self, size=None):
        """The plotter's own screenshot as PNG bytes (the static backend's picture)."""
        import base64

        if self._static is None:
            return b""
        return base64.b64decode(self._static[0]["image/png"])

    def __repr__(self):
        return f"PlotterView({len(self.panels)} panel{'s' * (len(self.panels) != 1)})"

    def _repr_mimebundle_(self, **kwargs):
        bundle = super(View3D, self)._repr_mimebundle_(**kwargs)  # the widget's, no picture
        if bundle is None or self._static is None:
            return bundle
        data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
        picture, picture_metadata = self._static
        data = dict(data)
        data.update(picture)  # image/png, image/jpeg and text/plain exactly as static
        return data, dict(metadata, **picture_metadata)


def from_plotter(plotter, close=True):
    """A live view of a pyvista Plotter's scene, with its static picture for saved notebooks.

    The plotter is rendered once (as pyvista's static backend renders it: the first render sets
    the cameras), its screenshot kept for the display, its scene read into a
    :class:`PlotterView`; then, unless ``close=False``, it is closed.

    Parameters
    ----------
    plotter : pyvista.Plotter
        A scene not yet shown (or shown and still open).
    close : bool
        Close the plotter afterwards (its VTK objects and buffers are freed).

    Returns
    -------
    PlotterView

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.viz.scene import surface_plotter
    >>> from geolab.viz.view3d.from_plotter import from_plotter
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> view = from_plotter(surface_plotter(V, [[0, 1, 2]], title="one triangle"))
    >>> len(view.panels), view.panels[0]["texts"][0]["text"]
    (1, 'one triangle')
    """
    import pyvista as pv

    if not isinstance(plotter, pv.BasePlotter):
        raise ValueError(f"plotter must be a pyvista.Plotter, got {type(plotter).__name__}")
    if plotter.render_window is None:
        raise ValueError("plotter has been closed: build the scene again to show it")
    try:
        from PIL import Image

        if plotter.last_image is None:  # as pyvista's static backend does
            plotter.render()
            plotter.last_image = plotter.screenshot(None, return_img=True)
        image = Image.fromarray(np.asarray(plotter.last_image))
        static = _static_display(image)
        panels = plotter_panels(plotter)
        window = list(plotter.window_size)
    finally:
        if close:
            plotter.close()
    return PlotterView(panels, window, static=static)
