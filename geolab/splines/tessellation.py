"""From a grid of surface points to a triangle mesh: grid → quads → triangles → welded mesh.

A tensor-product surface evaluated on parameters u_0 < … < u_{nu−1} and v_0 < … < v_{nv−1}
gives a grid of points S(u_i, v_j). Numbering them row by row, vertex ``i * nv + j``, keeps the
grid's connectivity for free: each cell is the quad

    (i, j) → (i+1, j) → (i+1, j+1) → (i, j+1),

which runs anticlockwise in the (u, v) plane, so its normal agrees with S_u × S_v. Each quad
is cut along its diagonal (i, j)–(i+1, j+1) into two triangles with the same orientation. On a
closed surface (a surface of revolution, say) the first and last rows or columns coincide and
pole rows collapse to a point; :func:`weld_vertices` merges such coincident vertices and drops
the triangles that collapse, which leaves a watertight mesh.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal, overload

import numpy as np

from ..checks import WELD_RTOL, as_faces, as_float_array, as_int, as_vertices

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["grid_quads", "quads_to_triangles", "weld_vertices"]


def grid_quads(nu: int, nv: int) -> NDArray[np.int64]:
    """The quads of an nu × nv grid of vertices numbered ``i * nv + j``.

    Parameters
    ----------
    nu, nv : int, >= 2
        Number of grid points in u and in v.

    Returns
    -------
    Q : ((nu-1)*(nv-1), 4) int array
        Quad (i, j) is row ``i * (nv-1) + j``: vertices (i, j), (i+1, j), (i+1, j+1), (i, j+1),
        anticlockwise in the (u, v) plane.

    Examples
    --------
    >>> grid_quads(2, 3)
    array([[0, 3, 4, 1],
           [1, 4, 5, 2]])
    """
    nu = as_int(nu, "nu", minimum=2)
    nv = as_int(nv, "nv", minimum=2)
    corner = (np.arange(nu - 1)[:, None] * nv + np.arange(nv - 1)[None, :]).ravel()
    return np.stack([corner, corner + nv, corner + nv + 1, corner + 1], axis=1)


def quads_to_triangles(Q: ArrayLike) -> NDArray[np.int64]:
    """Cut every quad (a, b, c, d) along its diagonal a–c into (a, b, c) and (a, c, d).

    Both triangles keep the quad's orientation, so a consistently oriented quad mesh gives a
    consistently oriented triangle mesh, with twice as many faces.

    Parameters
    ----------
    Q : (#Q, 4) int array_like

    Returns
    -------
    F : (2 #Q, 3) int array
        Rows ``2 q`` and ``2 q + 1`` are the two halves of quad q.

    Examples
    --------
    >>> quads_to_triangles([[0, 3, 4, 1]])
    array([[0, 3, 4],
           [0, 4, 1]])
    """
    arr = np.asarray(Q)
    if arr.dtype.kind not in "iu" or arr.ndim != 2 or arr.shape[1] != 4 or arr.shape[0] < 1:
        raise ValueError(
            f"Q must be a non-empty integer array of quads as rows, shape (#Q, 4), got "
            f"shape {arr.shape} and dtype {arr.dtype}"
        )
    if np.any(arr < 0):
        raise ValueError("Q must hold vertex indices >= 0")
    F = np.empty((2 * arr.shape[0], 3), dtype=np.int64)
    F[0::2] = arr[:, [0, 1, 2]]
    F[1::2] = arr[:, [0, 2, 3]]
    return F


@overload
def weld_vertices(V: ArrayLike, F: ArrayLike, tol: float | None = None,
                  return_index: Literal[False] = False
                  ) -> tuple[NDArray[np.float64], NDArray[np.int64]]: ...
@overload
def weld_vertices(V: ArrayLike, F: ArrayLike, tol: float | None = None, *,
                  return_index: Literal[True]
                  ) -> tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64]]: ...
@overload
def weld_vertices(V: ArrayLike, F: ArrayLike, tol: float | None = None,
                  return_index: bool = False
                  ) -> (tuple[NDArray[np.float64], NDArray[np.int64]]
                        | tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64]]): ...
def weld_vertices(V: ArrayLike, F: ArrayLike, tol: float | None = None,
                  return_index: bool = False
                  ) -> (tuple[NDArray[np.float64], NDArray[np.int64]]
                        | tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64]]):
    """Merge vertices closer than ``tol`` and drop the triangles that collapse.

    Coincident vertices (a seam where a closed surface meets itself, all the vertices of a pole
    row) become one; every face then refers to the merged vertex, and a face left with a
    repeated vertex (a sliver at a pole) is removed. Vertices keep their order of first
    appearance.

    Parameters
    ----------
    V : (#V, 3) float array_like
    F : (#F, 3) int array_like
    tol : float, optional
        Merging distance; by default ``WELD_RTOL`` times the diagonal of the bounding box.
    return_index : bool, optional
        Also return ``index`` (#V,), the new index of every old vertex.

    Returns
    -------
    V : (#V', 3) float array
    F : (#F', 3) int array
    index : (#V,) int array, only if ``return_index``

    Notes
    -----
    Close pairs come from a k-d tree (``scipy.spatial.cKDTree.query_pairs``) and the groups
    from the connected components of the pairs (``scipy.sparse.csgraph``), so chains of close
    vertices merge into one, with no loop over vertices.

    Examples
    --------
    >>> V = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 0]]
    >>> V2, F2 = weld_vertices(V, [[0, 1, 2], [3, 4, 2]])
    >>> len(V2), F2.tolist()
    (4, [[0, 1, 2], [1, 3, 2]])
    """
    V = as_vertices(V)
    F = np.asarray(F)
    F = as_faces(F, V.shape[0])
    if tol is None:
        tol = WELD_RTOL * float(np.linalg.norm(np.ptp(V, axis=0)))
    tol = float(as_float_array(tol, "tol", ndim=0))
    if tol < 0:
        raise ValueError(f"tol must be >= 0, got {tol!r}")
    n = V.shape[0]
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree
    pairs = cKDTree(V).query_pairs(tol, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    # number the groups in the order of their first vertex
    _, first = np.unique(labels, return_index=True)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    index = rank[labels]
    V2 = V[np.sort(first)]
    F2 = index[F]
    keep = (F2[:, 0] != F2[:, 1]) & (F2[:, 1] != F2[:, 2]) & (F2[:, 0] != F2[:, 2])
    F2 = F2[keep]
    return (V2, F2, index) if return_index else (V2, F2)
