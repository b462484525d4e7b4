r"""pyvista views of lesson 5's three steps: grid points, quads, triangles on the surface.

Each function returns a :class:`pyvista.Plotter` from :func:`geolab.viz.scene.surface_plotter`
(white background, labelled axes), not yet shown: pass it to :func:`geolab.viz.scene.show`. The
surface is drawn from its triangles; what the step adds is drawn over it:

- :func:`grid_points_view`: the samples S(u_r, v_s) as black dots (and the control net);
- :func:`quads_view`: the quads with their edges, the grid's connectivity kept;
- :func:`triangles_view`: the triangles with their edges, each quad cut along a diagonal.

pyvista (and VTK) are loaded only when one of these is called.
"""

from __future__ import annotations

import numpy as np

from ...checks import as_float_array


def grid_points_view(V, F, P=None, title=None):
    r"""The grid samples V = S(u_r, v_s) as dots over the (faint) surface they sample.

    Parameters
    ----------
    V : (n_u n_v, 3) array_like
    F : (#F, 3) array_like of int
        Triangles of the same grid (for the faint surface under the dots).
    P : (n+1, m+1, 3) array_like, optional
        The control net, drawn in red.
    title : str, optional

    Returns
    -------
    pyvista.Plotter
    """
    from .. import scene

    V = as_float_array(V, "V")
    plotter = scene.surface_plotter(V, F, control_points=P, show_edges=False, title=title)
    plotter.add_points(
        V, color="black", point_size=10, render_points_as_spheres=True, name="samples"
    )
    return plotter


def quads_view(V, quads, F, title=None):
    r"""The quads of the grid, drawn as quads with their edges.

    Parameters
    ----------
    V : (n_u n_v, 3) array_like
    quads : (#Q, 4) array_like of int
    F : (#F, 3) array_like of int
        The triangles of the same grid (they set up the view; the quads are drawn).
    title : str, optional

    Returns
    -------
    pyvista.Plotter
    """
    from .. import scene

    V = as_float_array(V, "V")
    import pyvista as pv

    quads = np.asarray(quads, dtype=np.int64)
    plotter = scene.surface_plotter(V, F, show_edges=False, title=title)
    # The quads themselves replace the triangles, so their edges are the mesh's own edges
    # (no lines fighting the faces for depth).
    plotter.remove_actor("surface")
    cells = np.hstack([np.full((len(quads), 1), 4, dtype=np.int64), quads]).ravel()
    plotter.add_mesh(
        pv.PolyData(V, faces=cells),
        color=scene.SURFACE_COLOR,
        show_edges=True,
        edge_color="black",
        line_width=2,
        name="quads",
    )
    return plotter


def triangles_view(V, F, title=None):
    r"""The triangles F with their edges (each quad split along a diagonal).

    Returns
    -------
    pyvista.Plotter
    """
    from .. import scene

    V = as_float_array(V, "V")
    return scene.surface_plotter(V, F, show_edges=True, title=title)


__all__ = ["grid_points_view", "quads_view", "triangles_view"]
