"""3D scenes for mesh editing (lesson 9): the handle, the region of influence, its fixed ring,
and several versions of a mesh side by side. Presentation layer: pyvista, through
:mod:`geolab.scene` (white background, labelled axes, headless rendering).

``import geolab`` does not load this module; import it explicitly::

    from geolab import scene_editing
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

from . import scene
from ._checks import as_faces, as_vertices

#: Colours of the selection, after the notes' picture: a yellow handle, a red fixed boundary.
HANDLE_COLOR = "#f1c40f"
REGION_COLOR = "#f5cba7"
RING_COLOR = "#c0392b"
POINT_SIZE = 11


def _faces_within(F, vertices):
    """The faces whose three corners all lie in ``vertices``, shape (k, 3)."""
    inside = np.zeros(int(F.max()) + 1, dtype=bool)
    inside[np.asarray(vertices, dtype=np.int64)] = True
    return F[inside[F].all(axis=1)]


def _add_selection(plotter, V, F, handles=None, roi=None, ring=None):
    """Draw the region's faces, the ring's and the handle's vertices over a mesh."""
    if roi is not None:
        region = np.union1d(roi, ring) if ring is not None else np.asarray(roi)
        faces = _faces_within(F, region)
        if len(faces):
            plotter.add_mesh(scene.to_polydata(V, faces), color=REGION_COLOR, show_edges=True,
                             edge_color=scene.EDGE_COLOR, label="region of influence Ω")
    if ring is not None and len(ring):
        plotter.add_points(V[np.asarray(ring)], color=RING_COLOR, point_size=POINT_SIZE,
                           render_points_as_spheres=True, label="fixed ring (boundary of Ω)")
    if handles is not None:
        plotter.add_points(V[np.asarray(handles)], color=HANDLE_COLOR, point_size=POINT_SIZE,
                           render_points_as_spheres=True, label="handle x_c")


def _label_axes(plotter):
    plotter.show_bounds(xtitle="x", ytitle="y", ztitle="z", color="black", font_size=10,
                        grid=False, location="outer")
    plotter.add_axes(xlabel="x", ylabel="y", zlabel="z", color="black")


def selection_plotter(V, F, handles=None, roi=None, ring=None, title=None,
                      window_size=scene.WINDOW_SIZE, off_screen=None):
    """A mesh with its handle (yellow points), region Ω (orange faces) and fixed ring (red).

    Parameters
    ----------
    V : (#V, 3) float array
    F : (#F, 3) int array
    handles, roi, ring : int arrays, optional
        Vertex indices, e.g. from :func:`geolab.select_sphere` and
        :func:`geolab.region_boundary`.
    title : str, optional

    Returns
    -------
    pyvista.Plotter
        Not yet shown: pass it to :func:`geolab.scene.show`.
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    plotter = scene.surface_plotter(V, F, title=title, window_size=window_size,
                                    off_screen=off_screen)
    _add_selection(plotter, V, F, handles, roi, ring)
    plotter.add_legend(bcolor="white", face="circle", size=(0.42, 0.16), loc="lower right")
    return plotter


def side_by_side(V_list, F, titles, handles=None, roi=None, ring=None, scalars=None,
                 scalar_name=None, clim=None, window_size=(1100, 460), off_screen=None,
                 camera_position=None):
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
        raise ValueError(f"titles must name every mesh: {len(V_list)} meshes, "
                         f"{len(titles)} titles")
    plotter = pv.Plotter(shape=(1, len(V_list)), window_size=list(window_size),
                         off_screen=off_screen, border=False)
    plotter.set_background(scene.BACKGROUND)
    for k, (V, title) in enumerate(zip(V_list, titles)):
        V = as_vertices(V, f"V_list[{k}]")
        F = as_faces(F, len(V))
        plotter.subplot(0, k)
        mesh = scene.to_polydata(V, F)
        if scalars is not None:
            mesh.point_data[scalar_name or "value"] = np.asarray(scalars[k], dtype=float)
            plotter.add_mesh(mesh, scalars=scalar_name or "value", cmap="viridis", clim=clim,
                             show_edges=True, edge_color=scene.EDGE_COLOR,
                             scalar_bar_args=dict(color="black", title=scalar_name or "value",
                                                  vertical=True, position_x=0.84,
                                                  position_y=0.25, height=0.5))
        else:
            plotter.add_mesh(mesh, color=scene.SURFACE_COLOR, show_edges=True,
                             edge_color=scene.EDGE_COLOR)
        _add_selection(plotter, V, F, handles, roi, ring)
        _label_axes(plotter)
        plotter.add_text(title, position="upper_left", font_size=10, color="black")
        if camera_position is not None:
            plotter.camera_position = camera_position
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
