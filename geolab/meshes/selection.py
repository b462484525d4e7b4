"""Selecting vertices for mesh editing: the handle, the region of influence and its fixed ring.

Laplacian editing (lesson 9) moves a small set of *handle* vertices x_c, lets a larger *region of
influence* Ω follow, and keeps everything else where it is. The vertices just outside Ω that
share an edge with it (the notes' red boundary) are the ones that hold the region in place.

* :func:`select_sphere` — the vertices within a distance of a point (the notes' yellow sphere);
* :func:`select_rings` — the vertices within a number of edges of some seeds (graph distance);
* :func:`region_boundary` — the fixed ring of a region: the vertices outside it with a neighbour
  inside.

All return sorted int64 index arrays.

Examples
--------
>>> import numpy as np
>>> from geolab.meshes.primitives import grid_patch
>>> V, F = grid_patch(4, 4)                  # a 5 x 5 grid of vertices on [0, 1]^2
>>> select_sphere(V, [0.5, 0.5, 0.0], 0.26).tolist()
[7, 11, 12, 13, 17]
>>> select_rings(F, [12], 1).tolist()        # the centre and its six neighbours
[6, 7, 11, 12, 13, 17, 18]
>>> region_boundary(F, [12]).tolist()
[6, 7, 11, 13, 17, 18]
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..checks import (
    MESH_RTOL,
    as_float_array,
    as_integer_array,
    as_vertices,
    checked_faces,
    mesh_scale,
)
from .connectivity import _adjacency

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

    from ..checks import MeshTopology

__all__ = ["select_sphere", "select_rings", "region_boundary"]


def as_index_set(indices: ArrayLike, n_vertices: int, name: str) -> NDArray[np.int64]:
    """Vertex indices as a sorted, duplicate-free int64 array, each in 0..n_vertices−1.

    Accepts a sequence of integers or a boolean mask of length ``n_vertices``. An empty set is
    refused.
    """
    arr = np.asarray(indices)
    if arr.dtype == bool:
        if arr.shape != (n_vertices,):
            raise ValueError(f"{name} as a boolean mask must have shape ({n_vertices},), got "
                             f"shape {arr.shape}")
        arr = np.flatnonzero(arr)
    else:
        arr = arr.reshape(-1) if arr.ndim <= 1 else arr
        if arr.ndim != 1:
            raise ValueError(f"{name} must be a 1-D array of vertex indices, got shape "
                             f"{np.shape(indices)}")
        arr = as_integer_array(arr, name)
    if arr.size == 0:
        raise ValueError(f"{name} is empty: it must hold at least one vertex index")
    bad = (arr < 0) | (arr >= n_vertices)
    if np.any(bad):
        raise ValueError(f"{name} holds the vertex index {int(arr[bad][0])}, outside "
                         f"0..{n_vertices - 1}")
    return np.unique(arr)


def select_sphere(V: ArrayLike, center: ArrayLike, radius: float) -> NDArray[np.int64]:
    """The vertices within ``radius`` of ``center`` (the sphere's surface included), sorted.

    Returns the indices i with |x_i − center| ≤ radius, to a round-off tolerance of
    ``MESH_RTOL`` times the mesh's size.

    Parameters
    ----------
    V : (#V, 3) float array
    center : (3,) float array
    radius : float, > 0

    Returns
    -------
    indices : (k,) int64 array, k ≥ 1, increasing

    Raises
    ------
    ValueError
        If ``center`` is not a finite 3-D point, ``radius`` is not a positive finite number, or
        no vertex lies in the sphere (``radius`` names it).

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [2, 0, 0]])
    >>> select_sphere(V, [0, 0, 0], 1.0).tolist()       # distance 1 counts as inside
    [0, 1]
    """
    V = as_vertices(V)
    c = as_float_array(center, "center")
    if c.shape != (3,):
        raise ValueError(f"center must be a 3-D point, shape (3,), got shape {c.shape}")
    r = as_float_array(radius, "radius")
    if r.shape != () or not r > 0:
        raise ValueError(f"radius must be a positive number, got {radius!r}")
    r = float(r)
    dist = np.linalg.norm(V - c, axis=1)
    inside = np.flatnonzero(dist <= r + MESH_RTOL * mesh_scale(V))
    if inside.size == 0:
        raise ValueError(f"radius = {r:g} around center = {c.tolist()} holds no vertex: the "
                         f"nearest one is at distance {dist.min():.6g}")
    return inside.astype(np.int64)


def select_rings(F: ArrayLike, seeds: ArrayLike, rings: int, n_vertices: int | None = None, *,
                 topology: MeshTopology | None = None) -> NDArray[np.int64]:
    """The vertices within ``rings`` edges of the ``seeds`` (graph distance ≤ rings), sorted.

    ``rings = 0`` gives the seeds themselves, ``rings = 1`` adds their one-rings N_i, and so on.
    Each ring is one sparse product with the adjacency matrix.

    Parameters
    ----------
    F : (#F, 3) int array
    seeds : sequence of int or (#V,) bool mask
    rings : int, ≥ 0
    n_vertices : int, optional
        #V; by default the largest index in F plus one.
    topology : MeshTopology, optional
        F's topology from :func:`geolab.check_mesh_topology`: nothing is checked or sorted.

    Returns
    -------
    indices : (k,) int64 array, increasing

    Examples
    --------
    >>> import numpy as np
    >>> select_rings(np.array([[0, 1, 2], [0, 2, 3], [3, 2, 4]]), [1], 2).tolist()
    [0, 1, 2, 3, 4]
    """
    t = checked_faces(F, n_vertices, topology=topology)
    n = t.n_vertices
    if isinstance(rings, bool) or not isinstance(rings, (int, np.integer)) or rings < 0:
        raise ValueError(f"rings must be a non-negative integer, got {rings!r}")
    seeds = as_index_set(seeds, n, "seeds")
    A = _adjacency(t)
    inside = np.zeros(n, dtype=bool)
    inside[seeds] = True
    for _ in range(int(rings)):
        grown = inside | ((A @ inside.astype(float)) > 0)
        if np.array_equal(grown, inside):
            break
        inside = grown
    return np.flatnonzero(inside).astype(np.int64)


def region_boundary(F: ArrayLike, roi: ArrayLike, n_vertices: int | None = None, *,
                    topology: MeshTopology | None = None) -> NDArray[np.int64]:
    """The fixed ring of a region: the vertices outside ``roi`` with a neighbour inside, sorted.

    In Laplacian editing these are the vertices that stay put and anchor the region (the notes'
    red boundary). A region that is a whole connected component of the mesh has an empty ring.

    Parameters
    ----------
    F : (#F, 3) int array
    roi : sequence of int or (#V,) bool mask
        The region of influence Ω.
    n_vertices : int, optional
        #V; by default the largest index in F plus one.
    topology : MeshTopology, optional
        F's topology from :func:`geolab.check_mesh_topology`: nothing is checked or sorted.

    Returns
    -------
    ring : (k,) int64 array, increasing (possibly empty)

    Examples
    --------
    >>> import numpy as np
    >>> region_boundary(np.array([[0, 1, 2], [0, 2, 3]]), [0]).tolist()
    [1, 2, 3]
    """
    t = checked_faces(F, n_vertices, topology=topology)
    return _ring_of(_adjacency(t), as_index_set(roi, t.n_vertices, "roi"))


def _ring_of(A, roi):
    """The vertices outside the sorted index set ``roi`` with a neighbour in it (A: adjacency)."""
    inside = np.zeros(A.shape[0], dtype=bool)
    inside[roi] = True
    touched = (A @ inside.astype(float)) > 0
    return np.flatnonzero(touched & ~inside).astype(np.int64)
