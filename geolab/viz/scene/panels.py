"""Several meshes side by side in one pyvista scene, one labelled panel each (presentation layer).

Lesson 10 shows one mesh under several deformations at once (the notes' first slide: the same
shape twisted, bent, stretched); :func:`panels_plotter` lays such meshes out in a row (or a
grid), each panel in the look of :func:`geolab.viz.scene.surface_plotter`: white background,
labelled axes with ticks, a title. The cameras are linked, so in a live JupyterLab turning one
panel turns them all. ``import geolab`` never loads this module (nor pyvista).
"""

from __future__ import annotations

import numpy as np

from ...checks import as_int
from .. import scene

__all__ = ["panels_plotter"]


def panels_plotter(
    meshes,
    titles=None,
    shape=None,
    show_edges=True,
    panel_size=(360, 400),
    link_views=True,
    camera=None,
    off_screen=None,
):
    """A pyvista Plotter with one panel per mesh ``(V, F)``, each titled and with labelled axes.

    Parameters
    ----------
    meshes : sequence of (V, F)
        ``V`` (#V, 3) and ``F`` (#F, 3) for each panel.
    titles : sequence of str, optional
        One title per mesh, written in the panel's upper left corner.
    shape : (int, int), optional
        Rows and columns of panels; one row by default.
    show_edges : bool
    panel_size : (int, int)
        Pixels of one panel; the window is the panels' grid of them.
    link_views : bool
        Link the panels' cameras (turning one turns all); every panel starts from the same
        view of the union of the meshes either way, so that their sizes compare.
    camera : str or list, optional
        A pyvista camera position (``"xz"``, ``"iso"``, ...) for every panel; pyvista's default
        (isometric) if None.
    off_screen : bool, optional

    Returns
    -------
    pyvista.Plotter
        Not yet shown: pass it to :func:`geolab.viz.scene.show`.

    Examples
    --------
    >>> from geolab import bar, twist
    >>> from geolab.viz.scene.panels import panels_plotter
    >>> V, F = bar()
    >>> plotter = panels_plotter([(V, F), (twist(V, 0.5), F)], ["bar", "twisted"],
    ...                          off_screen=True)
    >>> plotter.shape
    (1, 2)
    >>> plotter.close()
    """
    import pyvista as pv

    meshes = list(meshes)
    if not meshes:
        raise ValueError("meshes must hold at least one (V, F) pair")
    for i, item in enumerate(meshes):
        if not (isinstance(item, (tuple, list)) and len(item) == 2):
            raise ValueError(f"meshes[{i}] must be a pair (V, F), got {type(item).__name__}")
    if titles is not None:
        titles = list(titles)
        if len(titles) != len(meshes):
            raise ValueError(
                f"titles must hold one title per mesh ({len(meshes)}), got {len(titles)}"
            )
    if shape is None:
        shape = (1, len(meshes))
    rows, cols = (as_int(n, "shape", minimum=1) for n in shape)
    if rows * cols < len(meshes):
        raise ValueError(f"shape {rows} x {cols} has fewer panels than the {len(meshes)} meshes")
    polys = [scene.to_polydata(V, F) for V, F in meshes]
    width, height = (as_int(n, "panel_size", minimum=16) for n in panel_size)
    plotter = pv.Plotter(
        shape=(rows, cols),
        window_size=[cols * width, rows * height],
        off_screen=off_screen,
        border=False,
    )
    plotter.set_background(scene.BACKGROUND)
    # one camera for every panel, framing the union of the meshes, so that sizes compare
    bounds = np.array([m.bounds for m in polys]).reshape(-1, 3, 2)
    lo, hi = bounds[:, :, 0].min(axis=0), bounds[:, :, 1].max(axis=0)
    focal = 0.5 * (lo + hi)
    radius = 0.5 * float(np.linalg.norm(hi - lo)) or 1.0
    view = np.array([1.0, 1.0, 0.8]) if camera is None else None
    for i, mesh in enumerate(polys):
        plotter.subplot(i // cols, i % cols)
        plotter.add_mesh(
            mesh,
            color=scene.SURFACE_COLOR,
            show_edges=show_edges,
            edge_color=scene.EDGE_COLOR,
            line_width=0.5,
            name=f"mesh {i}",
        )
        # three labels an axis, one decimal: a narrow panel's ticks must not run together
        scene.label_axes(plotter, font_size=9, n_xlabels=3, n_ylabels=3, n_zlabels=3, fmt="%.1f")
        if titles is not None:
            # a fixed size at the upper left (the "upper_left" corner annotation scales each
            # title to its length, so that short titles would come out larger than long ones)
            plotter.add_text(
                titles[i], position=(0.02, 0.94), viewport=True, font_size=8, color="black"
            )
        if view is not None:
            # 30 degree view angle: the bounding sphere fits at radius / sin(15 degrees)
            # (and 30 % further back, to leave the top of the panel to the title)
            position = focal + view / np.linalg.norm(view) * 1.3 * radius / np.sin(np.radians(15))
            plotter.camera_position = [tuple(position), tuple(focal), (0.0, 0.0, 1.0)]
        else:
            plotter.camera_position = camera
    if link_views and len(polys) > 1:
        plotter.link_views()
    return plotter
