"""3D scenes for mesh editing (lesson 9): the handle, the region of influence, its fixed ring,
and several versions of a mesh side by side. Presentation layer: pyvista, through
:mod:`geolab.viz.scene` (white background, labelled axes, headless rendering).

``import geolab`` does not load this module; import it explicitly::

    from geolab.viz.scene import editing as scene_editing
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

from ...checks import as_faces, as_vertices
from .. import scene

#: Colours of the selection, after the notes' picture: a yellow handle, a red fixed boundary.
HANDLE_COLOR = "#f1c40f"
REGION_COLOR = "#f5cba7"
RING_COLOR = "#c0392b"
POINT_SIZE = 11
SPHERE_OPACITY = 0.35


def _font_file():
    """A TrueType font with Greek letters (matplotlib's DejaVu Sans), or None.

    VTK's built-in fonts have no Ω, so a title or legend in the notes' notation would lose it.
    """
    try:
        import matplotlib
    except ImportError:  # pragma: no cover - matplotlib comes with geolab's plotting
        return None
    import os

    path = os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf")
    return path if os.path.exists(path) else None


def _add_title(plotter, text, font_size=10):
    """A title at the upper left, at a fixed size (not scaled to its length), Greek included."""
    return plotter.add_text(
        text,
        position=(0.02, 0.93),
        viewport=True,
        font_size=font_size,
        color="black",
        font_file=_font_file(),
    )


def _add_key(plotter, entries, font_size=9):
    """A legend at the lower right: a coloured dot and a black label per (colour, label) entry.

    Drawn as text actors rather than VTK's legend box, which colours each label like its symbol
    (a pale label on white) and has no font with Ω.
    """
    if not entries:
        return
    font = _font_file()
    width = plotter.window_size[0]
    # about 0.98 font_size pixels a character in DejaVu Sans, plus the dot: keep it all inside
    left = max(
        0.35, 1.0 - (0.98 * font_size * max(len(label) for _, label in entries) + 40) / width
    )
    for k, (colour, label) in enumerate(entries):
        y = 0.14 + 0.05 * (len(entries) - 1 - k)
        plotter.add_text(
            "\u25cf",
            position=(left, y),
            viewport=True,
            font_size=font_size,
            color=colour,
            font_file=font,
        )
        plotter.add_text(
            label,
            position=(left + 20 / width, y),
            viewport=True,
            font_size=font_size,
            color="black",
            font_file=font,
        )


def _faces_within(F, vertices):
    """The faces whose three corners all lie in ``vertices``, shape (k, 3)."""
    inside = np.zeros(int(F.max()) + 1, dtype=bool)
    inside[np.asarray(vertices, dtype=np.int64)] = True
    return F[inside[F].all(axis=1)]


def _add_vertices(plotter, V, indices, color, label):
    """Mark the vertices ``V[indices]`` as spheres of one colour, with a legend label."""
    plotter.add_points(
        V[np.asarray(indices)],
        color=color,
        point_size=POINT_SIZE,
        render_points_as_spheres=True,
        label=label,
    )


def _add_selection(plotter, V, F, handles=None, roi=None, ring=None, sphere=None):
    """Draw the region's faces, the ring's and the handle's vertices (and sphere) over a mesh."""
    if roi is not None:
        region = np.union1d(roi, ring) if ring is not None else np.asarray(roi)
        faces = _faces_within(F, region)
        if len(faces):
            plotter.add_mesh(
                scene.to_polydata(V, faces),
                color=REGION_COLOR,
                show_edges=True,
                edge_color=scene.EDGE_COLOR,
                label="region of influence Ω",
            )
    if ring is not None and len(ring):
        _add_vertices(plotter, V, ring, RING_COLOR, "fixed ring ∂Ω")
    if handles is not None:
        _add_vertices(plotter, V, handles, HANDLE_COLOR, "handle x_c")
    if sphere is not None:
        centre, radius = sphere
        plotter.add_mesh(
            pv.Sphere(
                radius=float(radius),
                center=np.asarray(centre, dtype=float),
                theta_resolution=32,
                phi_resolution=32,
            ),
            color=HANDLE_COLOR,
            opacity=SPHERE_OPACITY,
            smooth_shading=True,
        )


def selection_plotter(
    V,
    F,
    handles=None,
    roi=None,
    ring=None,
    title=None,
    window_size=scene.WINDOW_SIZE,
    off_screen=None,
    sphere=None,
    camera_position=None,
):
    """A mesh with its handle (yellow points), region Ω (orange faces) and fixed ring (red).

    Parameters
    ----------
    V : (#V, 3) float array
    F : (#F, 3) int array
    handles, roi, ring : int arrays, optional
        Vertex indices, e.g. from :func:`geolab.select_sphere` and
        :func:`geolab.region_boundary`.
    title : str, optional
    sphere : (centre (3,), radius), optional
        The sphere that selected the handle, drawn in translucent yellow (the notes' picture).
    camera_position : optional
        A pyvista camera position (e.g. ``"xz"`` or a (position, focal point, up) triple).

    Returns
    -------
    pyvista.Plotter
        Not yet shown: pass it to :func:`geolab.viz.scene.show`.
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    plotter = scene.surface_plotter(V, F, window_size=window_size, off_screen=off_screen)
    _add_selection(plotter, V, F, handles, roi, ring, sphere)
    if title:
        _add_title(plotter, title)
    key = []
    if handles is not None:
        key.append((HANDLE_COLOR, "handle x_c" + (" and its sphere" if sphere is not None else "")))
    if roi is not None:
        key.append((REGION_COLOR, "region of influence Ω"))
    if ring is not None and len(ring):
        key.append((RING_COLOR, "fixed ring ∂Ω"))
    _add_key(plotter, key)
    if camera_position is not None:
        plotter.camera_position = camera_position
    plotter.camera.zoom(0.8)
    return plotter


def side_by_side(
    V_list,
    F,
    titles,
    handles=None,
    roi=None,
    ring=None,
    scalars=None,
    scalar_name=None,
    clim=None,
    window_size=(1100, 460),
    off_screen=None,
    camera_position=None,
):
    """Several versions of one mesh (same F) next to each other, with linked cameras.

    Parameters
    ----------
    V_list : list of (#V, 3) float arrays
    F : (#F, 3) int array
    titles : list of str, one per mesh
    handles, roi, ring : int arrays, optional
        Drawn on every mesh (at its own positions).
    scalars : list of (#V,) arrays, optional
        One value per vertex for each mesh, coloured with one shared scale ``clim``.
    scalar_name : str, optional
        The scalar bar's title.
    camera_position : optional
        A pyvista camera position for every view (e.g. ``"xz"``).

    Returns
    -------
    pyvista.Plotter
    """
    if len(V_list) != len(titles):
        raise ValueError(f"titles must name every mesh: {len(V_list)} meshes, {len(titles)} titles")
    plotter = pv.Plotter(
        shape=(1, len(V_list)), window_size=list(window_size), off_screen=off_screen, border=False
    )
    plotter.set_background(scene.BACKGROUND)
    for k, (V, title) in enumerate(zip(V_list, titles)):
        V = as_vertices(V, f"V_list[{k}]")
        F = as_faces(F, len(V))
        plotter.subplot(0, k)
        mesh = scene.to_polydata(V, F)
        if scalars is not None:
            mesh.point_data[scalar_name or "value"] = np.asarray(scalars[k], dtype=float)
            actor = plotter.add_mesh(
                mesh,
                scalars=scalar_name or "value",
                cmap="viridis",
                clim=clim,
                show_edges=True,
                edge_color=scene.EDGE_COLOR,
                show_scalar_bar=False,
            )
        else:
            plotter.add_mesh(
                mesh, color=scene.SURFACE_COLOR, show_edges=True, edge_color=scene.EDGE_COLOR
            )
        _add_selection(plotter, V, F, handles, roi, ring)
        scene.label_axes(plotter)
        _add_title(plotter, title, font_size=9)
        if camera_position is not None:
            plotter.camera_position = camera_position
        plotter.camera.zoom(0.85)
    if scalars is not None:  # one bar for the shared scale, at the right of the last view
        plotter.add_scalar_bar(
            title=scalar_name or "value",
            mapper=actor.mapper,
            color="black",
            vertical=True,
            position_x=0.86,
            position_y=0.25,
            height=0.5,
            width=0.07,
            title_font_size=14,
            label_font_size=12,
            n_labels=5,
            fmt="%.2f",
        )
    plotter.link_views()
    return plotter


def png_bytes(plotter):
    """Render a plotter off screen and return the image as PNG bytes (for an ipywidgets.Image)."""
    import io

    from PIL import Image

    image = plotter.screenshot(return_img=True)
    buffer = io.BytesIO()
    Image.fromarray(image).save(buffer, format="png", compress_level=1)
    return buffer.getvalue()
