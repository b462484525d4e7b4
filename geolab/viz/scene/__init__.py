"""3D scenes of geolab's surfaces and meshes, drawn with pyvista (the presentation layer).

The mathematics hands over plain arrays, ``V`` of shape (#V, 3) and ``F`` of shape (#F, 3);
this module turns them into a :class:`pyvista.PolyData`, sets up a readable scene (white
background, labelled axes, the control net if asked for) and shows it with a backend that
suits where it runs:

* in the tests and when a notebook is executed for saving (``PYVISTA_JUPYTER_BACKEND=static``),
  a static PNG rendered off screen, through EGL when there is no display;
* for a person in a live JupyterLab, pyvista's trame-based ``"client"`` backend: the scene is
  sent to the browser and drawn there by vtk.js, so it can be rotated and zoomed with the
  mouse. On JupyterHub and Binder pyvista routes it through ``jupyter-server-proxy``;
* in a plain Python script, pyvista's own window.

``import geolab`` never loads this module (nor pyvista); import it explicitly::

    from geolab.viz.scene import show_mesh
"""

from __future__ import annotations

import contextlib
import ctypes.util
import functools
import importlib
import os
import sys


def _prefer_egl_without_display():
    """On a Linux machine with no display, let VTK render through EGL.

    Without this VTK first tries X, and prints a warning on stderr when there is no X server;
    strict notebook tests would see that warning. An explicit choice by the user wins.
    """
    if (
        sys.platform.startswith("linux")
        and not os.environ.get("DISPLAY")
        and not os.environ.get("WAYLAND_DISPLAY")
        and ctypes.util.find_library("EGL")
    ):
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")


_prefer_egl_without_display()

import numpy as np

from ..._optional import require as _require
from ...checks import as_faces, as_float_array, as_vertices


@contextlib.contextmanager
def _without_mypy_plugin():
    """Import pyvista without its mypy plugin, which is of no use at run time.

    pyvista loads mypy (tens of MB in every kernel) whenever mypy is installed, only to define
    a plugin for static type checking. While pyvista is imported, ``mypy`` is hidden (an entry
    of None in ``sys.modules``, which makes ``importlib.util.find_spec`` answer None); then it is
    visible again, so a user's own ``import mypy`` works. Nothing changes when mypy was
    imported before, or is not installed.
    """
    if "mypy" in sys.modules:
        yield
        return
    sys.modules["mypy"] = None
    try:
        yield
    finally:
        if sys.modules.get("mypy", _MISSING) is None:
            del sys.modules["mypy"]


_MISSING = object()
with _without_mypy_plugin():
    pv = _require("pyvista", "plot", "geolab.viz.scene")

#: The backend for a person in a live Jupyter session: trame with client-side (vtk.js)
#: rendering, which rotates and zooms in the browser without a round trip per frame.
INTERACTIVE_BACKEND = "client"

#: Colours of a scene, chosen to read well on a projector and on a white page.
SURFACE_COLOR = "#8fb3de"
EDGE_COLOR = "#2b3a4a"
NET_COLOR = "#c0392b"
BACKGROUND = "white"
WINDOW_SIZE = (720, 540)


def to_polydata(V, F, normals=None):
    """A triangle mesh as a :class:`pyvista.PolyData`.

    Parameters
    ----------
    V : array_like, shape (#V, 3)
        Vertex positions, one per row.
    F : array_like of int, shape (#F, 3)
        Triangles as rows of indices into ``V``.
    normals : array_like, shape (#V, 3), optional
        Vertex normals; stored as the mesh's active point normals (for smooth shading).

    Returns
    -------
    pyvista.PolyData
        ``#V`` points and ``#F`` triangle cells, in the given order.

    Notes
    -----
    VTK stores polygons in one flat array ``[3, a, b, c, 3, d, e, f, ...]``; building it is a
    single ``np.hstack``, no loop over faces.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.viz.scene import to_polydata
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 1, 2], [0, 1, 3]])
    >>> mesh = to_polydata(V, F)
    >>> mesh.n_points, mesh.n_cells
    (4, 2)
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    cells = np.hstack([np.full((len(F), 1), 3, dtype=np.int64), F]).ravel()
    mesh = pv.PolyData(V, cells)
    if normals is not None:
        N = as_float_array(normals, "normals", ndim=2)
        if N.shape != V.shape:
            raise ValueError(f"normals must have the shape of V, {V.shape}, got {N.shape}")
        mesh.point_data["Normals"] = N
        mesh.point_data.active_normals_name = "Normals"
    return mesh


def control_net(P):
    """The control polygon (P of shape (n+1, 3)) or control net (shape (n+1, m+1, 3)) as lines.

    Parameters
    ----------
    P : array_like, shape (n+1, 3) or (n+1, m+1, 3)
        Control points of a curve, or the grid of control points P_{i,j} of a surface.

    Returns
    -------
    pyvista.PolyData
        The points and the line segments joining neighbours (along i, and along j for a net).

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.viz.scene import control_net
    >>> P = np.zeros((3, 4, 3))
    >>> P[..., 0], P[..., 1] = np.meshgrid(np.arange(3.0), np.arange(4.0), indexing="ij")
    >>> net = control_net(P)
    >>> net.n_points, net.n_lines  # 2*4 segments along i, 3*3 along j
    (12, 17)
    """
    P = as_float_array(P, "P")
    if P.ndim == 2:
        P = P[:, None, :]
    if P.ndim != 3 or P.shape[-1] != 3 or P.shape[0] * P.shape[1] < 2:
        raise ValueError(
            f"P must be control points of shape (n+1, 3) or a net of shape (n+1, m+1, 3), with "
            f"at least two points, got shape {P.shape}"
        )
    rows, cols = P.shape[:2]
    index = np.arange(rows * cols).reshape(rows, cols)
    along_i = np.column_stack([index[:-1, :].ravel(), index[1:, :].ravel()])
    along_j = np.column_stack([index[:, :-1].ravel(), index[:, 1:].ravel()])
    segments = np.vstack([along_i, along_j])
    lines = np.hstack([np.full((len(segments), 1), 2, dtype=np.int64), segments]).ravel()
    return pv.PolyData(P.reshape(-1, 3), lines=lines)


def label_axes(plotter, font_size=10, **ticks):
    """Ticks with x, y, z titles in black around the scene, and the orientation triad.

    ``font_size`` is the ticks' and titles'; ``ticks`` go on to ``plotter.show_bounds`` (for
    example ``n_xlabels=3`` or ``fmt="%.1f"`` for a narrow panel).
    """
    plotter.show_bounds(
        xtitle="x",
        ytitle="y",
        ztitle="z",
        color="black",
        font_size=font_size,
        grid=False,
        location="outer",
        **ticks,
    )
    plotter.add_axes(xlabel="x", ylabel="y", zlabel="z", color="black")


def surface_plotter(
    V,
    F,
    normals=None,
    control_points=None,
    scalars=None,
    title=None,
    show_edges=True,
    color=SURFACE_COLOR,
    axes=True,
    window_size=WINDOW_SIZE,
    off_screen=None,
):
    """A pyvista Plotter showing a triangle mesh on a white background with labelled axes.

    Parameters
    ----------
    V : array_like, shape (#V, 3)
        Vertex positions.
    F : array_like of int, shape (#F, 3)
        Triangles.
    normals : array_like, shape (#V, 3), optional
        Vertex normals; with them the surface is shaded smoothly.
    control_points : array_like, shape (n+1, 3) or (n+1, m+1, 3), optional
        A control polygon or net drawn over the surface, points and lines.
    scalars : array_like, shape (#V,), optional
        A value per vertex, shown with a colour map and a scalar bar.
    title : str, optional
        Text in the upper left corner.
    show_edges : bool
        Draw the triangles' edges (the tessellation).
    color : str
        Surface colour when there are no scalars.
    axes : bool
        Label the axes x, y, z with ticks around the mesh's bounds, plus an orientation marker.
    window_size : (int, int)
        Size in pixels of the rendering (and of a static image).
    off_screen : bool, optional
        Render without a window; pyvista decides when None (always off screen in Jupyter).

    Returns
    -------
    pyvista.Plotter
        Not yet shown: add to it, then pass it to :func:`show`.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.viz.scene import surface_plotter
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> plotter = surface_plotter(V, [[0, 1, 2]], off_screen=True)
    >>> image = plotter.screenshot(return_img=True)
    >>> image.shape
    (540, 720, 3)
    >>> plotter.close()
    """
    mesh = to_polydata(V, F, normals=normals)
    plotter = pv.Plotter(window_size=list(window_size), off_screen=off_screen)
    plotter.set_background(BACKGROUND)
    mesh_kwargs = dict(
        show_edges=show_edges,
        edge_color=EDGE_COLOR,
        smooth_shading=normals is not None,
        name="surface",
    )
    if scalars is not None:
        values = as_float_array(scalars, "scalars", ndim=1)
        if len(values) != mesh.n_points:
            raise ValueError(
                f"scalars must hold one value per vertex, {mesh.n_points}, got {len(values)}"
            )
        mesh.point_data["value"] = values
        plotter.add_mesh(
            mesh,
            scalars="value",
            cmap="viridis",
            scalar_bar_args=dict(color="black"),
            **mesh_kwargs,
        )
    else:
        plotter.add_mesh(mesh, color=color, **mesh_kwargs)
    if control_points is not None:
        net = control_net(control_points)
        plotter.add_mesh(net, color=NET_COLOR, line_width=2, name="control net")
        plotter.add_points(
            net.points,
            color=NET_COLOR,
            point_size=9,
            render_points_as_spheres=True,
            name="control points",
        )
    if axes:
        label_axes(plotter)
    if title:
        plotter.add_text(title, position="upper_left", font_size=11, color="black")
    return plotter


def _in_jupyter_kernel():
    """True inside an IPython kernel (JupyterLab, Notebook, VS Code), False in a script."""
    ipython = sys.modules.get("IPython")
    if ipython is None:
        return False
    shell = ipython.get_ipython()
    return shell is not None and "IPKernelApp" in getattr(shell, "config", {})


def choose_backend(backend=None):
    """The Jupyter backend :func:`show` uses.

    An explicit ``backend`` wins; then the environment variable ``PYVISTA_JUPYTER_BACKEND``
    (the tests and the saved notebooks set ``static``); then, in a live Jupyter kernel,
    :data:`INTERACTIVE_BACKEND` when trame is installed and ``"static"`` when it is not.
    Outside Jupyter it returns None (pyvista opens a window, or renders off screen).

    Examples
    --------
    >>> from geolab.viz.scene import choose_backend
    >>> choose_backend("static")
    'static'
    """
    if backend:
        return backend
    chosen = os.environ.get("PYVISTA_JUPYTER_BACKEND")
    if chosen:
        return chosen
    if not _in_jupyter_kernel():
        return None
    return INTERACTIVE_BACKEND if _trame_available() else "static"


def _trame_available():
    """True when pyvista can draw through trame (``pip install 'pyvista[jupyter]'``).

    pyvista 0.49 moved its trame integration into the separate package ``trame_pyvista``;
    older versions ship it as ``pyvista.trame``, which imports only when trame is installed.
    Newer versions keep ``pyvista.trame`` as a shim over ``trame_pyvista``, so trying the new
    name first and the old one second answers rightly for every version, and never imports
    the deprecated shim where the new package exists.
    """
    for name in ("trame_pyvista", "pyvista.trame"):
        try:
            importlib.import_module(name)
        except ImportError:
            continue
        return True
    return False


def show(plotter, backend=None, **kwargs):
    """Show a plotter with the backend :func:`choose_backend` picks.

    Parameters
    ----------
    plotter : pyvista.Plotter
        A scene, e.g. from :func:`surface_plotter`.
    backend : str, optional
        ``"static"``, ``"client"``, ``"trame"``, ``"server"``, ``"html"``; chosen for you when
        None.
    **kwargs
        Passed to :meth:`pyvista.Plotter.show`.

    Returns
    -------
    object
        Whatever :meth:`pyvista.Plotter.show` returns (None in a notebook, where the view has
        been displayed).
    """
    chosen = choose_backend(backend)
    if chosen is None:
        return plotter.show(**kwargs)
    if chosen in TRAME_BACKENDS:
        with _without_wasm_views():
            return plotter.show(jupyter_backend=chosen, **kwargs)
    return plotter.show(jupyter_backend=chosen, **kwargs)


def show_once(plotter, backend=None, **kwargs):
    """Show a plotter like :func:`show`, then, for a picture (the static backend, or a script
    off screen), close it and give its memory back.

    A static picture needs nothing of the plotter once it is shown, while an open plotter
    keeps its render window, its VTK objects and their buffers (tens of MB each): a lesson
    that shows many views with :func:`show` grows by that much per view. After closing,
    :func:`release_memory` returns the freed heap to the system. A live (trame) view needs
    its plotter, so with a trame backend the plotter stays open.

    Returns what :func:`show` returns.
    """
    chosen = choose_backend(backend)
    result = show(plotter, backend=backend, **kwargs)
    if chosen not in TRAME_BACKENDS:
        plotter.close()
        if hasattr(plotter, "deep_clean"):
            plotter.deep_clean()
        release_memory()
        _trim_after_each_cell()
    return result


def _trim_after_each_cell():
    """In an IPython kernel, hand freed heap back to the system after every cell from now on.

    Once a 3D view has been drawn, the kernel holds the renderer's libraries, and the heap
    that later cells free would otherwise stay with the process. ``malloc_trim`` after a cell
    takes a millisecond or so. Registered once per kernel.
    """
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None else None
    if shell is None or getattr(shell, "_geolab_trims", False):
        return
    shell.events.register("post_run_cell", lambda result=None: _malloc_trim())
    shell._geolab_trims = True


def _malloc_trim():
    libc = _glibc()
    if libc is not None:
        libc.malloc_trim(0)


@functools.lru_cache(maxsize=1)
def _glibc():
    """The C library when it is glibc (it has ``malloc_trim`` and ``mallopt``), else None."""
    if not sys.platform.startswith("linux"):
        return None
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name) if name else None
        return libc if libc is not None and hasattr(libc, "malloc_trim") else None
    except (OSError, AttributeError):
        return None


def release_memory():
    """Collect garbage, then ask glibc to return freed heap pages to the system.

    VTK frees its buffers into the C heap, where glibc keeps them for later use; the
    process's resident memory falls only once they are handed back (``malloc_trim``). glibc
    also raises its threshold for giving large blocks their own pages after the first such
    block is freed, and then keeps freed arrays of up to 32 MB in its heap; the threshold is
    fixed at 1 MB (``mallopt(M_MMAP_THRESHOLD)``), so that a large array freed later goes back
    to the system at once, and more than 4 MB free at the top of the heap is handed back
    without waiting for the next call (``M_TRIM_THRESHOLD``). On a C library without these (macOS, musl) only the garbage
    collection runs.
    """
    import gc

    gc.collect()
    libc = _glibc()
    if libc is not None:
        libc.mallopt(_M_MMAP_THRESHOLD, 1 << 20)
        libc.mallopt(_M_TRIM_THRESHOLD, 4 << 20)
        libc.malloc_trim(0)


_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3  # glibc's malloc.h


#: pyvista's backends that draw through a trame server in the kernel.
TRAME_BACKENDS = ("client", "server", "trame", "html")


@contextlib.contextmanager
def _without_wasm_views():
    """Start pyvista's trame server without the VTK.wasm views of trame-vtklocal.

    When it starts its server, pyvista enables trame-vtklocal if it can import it, and that
    fetches VTK compiled to WebAssembly (tens of megabytes) from gitlab.kitware.com, in each
    new session: a class on Binder would download it once per student, and where there is no
    network (an offline hub, the tests) the failed download prints a traceback in the cell.
    geolab's views are drawn by vtk.js and never use it, so it is hidden while pyvista
    starts (an import of a module set to None in ``sys.modules`` raises ImportError, which
    pyvista expects for a missing optional package) and put back afterwards.
    """
    name = "trame.widgets.vtklocal"
    try:
        import trame.widgets as trame_widgets
    except ImportError:  # no trame at all: pyvista falls back to static images itself
        yield
        return
    saved_module = sys.modules.get(name, _MISSING)
    saved_attribute = trame_widgets.__dict__.pop("vtklocal", _MISSING)
    sys.modules[name] = None
    try:
        yield
    finally:
        if saved_module is _MISSING:
            sys.modules.pop(name, None)
        else:
            sys.modules[name] = saved_module
        if saved_attribute is not _MISSING:
            trame_widgets.vtklocal = saved_attribute


def show_mesh(V, F, backend=None, **kwargs):
    """Build :func:`surface_plotter` (V, F, ``**kwargs``) and :func:`show` it.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.viz.scene import show_mesh
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> show_mesh(V, [[0, 1, 2]], title="one triangle")  # doctest: +SKIP
    """
    return show(surface_plotter(V, F, **kwargs), backend=backend)


#: The triangle meshes that the pyvista wheel itself ships (in ``pyvista/examples/``), so that
#: loading them needs no download. (The wheel's ``airplane.ply`` has non-manifold edges, which
#: the mesh lessons refuse, so it is not offered.) ``ant`` is 15 closed pieces, ``nut`` has
#: genus 1, ``sphere`` genus 0.
EXAMPLE_MESHES = ("ant", "nut", "sphere")


def from_polydata(mesh):
    """A :class:`pyvista.PolyData` as plain arrays ``(V, F)``, polygons split into triangles.

    Returns
    -------
    V : (#V, 3) float64 array
    F : (#F, 3) int64 array
        The triangles, in the order of VTK's cells (each polygon fanned into triangles by
        VTK's own triangulation). Lines and vertices are dropped.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.viz.scene import from_polydata, to_polydata
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> V1, F1 = from_polydata(to_polydata(V, np.array([[0, 1, 2]])))
    >>> F1.tolist()
    [[0, 1, 2]]
    """
    if not isinstance(mesh, pv.PolyData):
        raise ValueError(f"mesh must be a pyvista.PolyData, got {type(mesh).__name__}")
    tri = mesh if mesh.is_all_triangles else mesh.triangulate()
    V = np.asarray(tri.points, dtype=np.float64)
    faces = np.asarray(tri.faces, dtype=np.int64)
    if faces.size == 0:
        raise ValueError("mesh has no polygons to turn into triangles")
    F = faces.reshape(-1, 4)[:, 1:]
    return V, np.ascontiguousarray(F)


def load_example_mesh(name):
    """One of the meshes shipped inside the pyvista wheel, as ``(V, F)``, cleaned and checked.

    Parameters
    ----------
    name : {"ant", "nut", "sphere"}
        The file ``pyvista/examples/<name>.ply``; nothing is downloaded.

    Returns
    -------
    V : (#V, 3) float64 array
    F : (#F, 3) int64 array
        Triangles, with coincident points merged and unused points dropped (VTK's ``clean``),
        so that the result passes :func:`geolab.checks.check_mesh`.

    Examples
    --------
    >>> from geolab.viz.scene import load_example_mesh
    >>> V, F = load_example_mesh("ant")
    >>> V.shape[1], F.shape[1]
    (3, 3)
    """
    from pathlib import Path

    import pyvista.examples

    from ...checks import as_choice, check_mesh

    name = as_choice(name, "name", EXAMPLE_MESHES)
    path = Path(pyvista.examples.__file__).parent / f"{name}.ply"
    mesh = pv.read(path).clean()
    V, F = from_polydata(mesh)
    return check_mesh(V, F)


# the tessellation steps of lesson 5, one view each (their module imports this one)
from .views import grid_points_view, quads_view, triangles_view
