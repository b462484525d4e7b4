"""Connectivity of a triangle mesh: edges, faces around edges, boundary, valence, one-rings.

A mesh is a pair of plain arrays, as in libigl and gpytoolbox: ``V`` of shape (#V, 3) holds
the vertex positions as rows and ``F`` of shape (#F, 3) the triangles as rows of vertex
indices, counter-clockwise seen from outside. Everything here looks at ``F`` only (and at the
number of vertices). The edges come from one sort, made where the mesh is checked
(:func:`geolab.checks.check_mesh_topology`, which returns a
:class:`~geolab.checks.MeshTopology`); subdivision, the Laplacians, selection and editing read
the mesh's combinatorics from that object and from the functions here, never from a sort of
their own.

Validation: every function checks F at :func:`geolab.check_mesh`'s level (see
:mod:`geolab.meshes`); those without ``n_vertices`` take ``F.max() + 1``. Each accepts
``topology=``, the :class:`~geolab.checks.MeshTopology` of a mesh already checked, and then
neither checks nor sorts again.

Conventions
-----------
- An *edge* is an unordered pair of vertices, stored as a row ``(a, b)`` with ``a < b``. The
  edges of a mesh are numbered 0 … #E−1 in lexicographic order of their rows.
- Corner ``c`` of face ``f`` is vertex ``F[f, c]``; the *face edge* ``(f, c)`` joins corner
  ``c`` to corner ``c + 1 (mod 3)``, that is, it is the edge opposite corner ``c + 2``.
- A *boundary edge* belongs to one face only; its orientation is the one that face gives it.

Every function is vectorised (sorts, ``bincount``, sparse matrices): no Python loop runs over
the faces or the vertices.

Examples
--------
>>> import numpy as np
>>> F = np.array([[0, 1, 2], [0, 2, 3]])
>>> edges(F).tolist()
[[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]]
>>> valence(F, 4).tolist()
[3, 2, 3, 2]
>>> boundary_loops(F)[0].tolist()
[0, 1, 2, 3]
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..checks import checked_faces

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray
    from scipy.sparse import csr_matrix

    from ..checks import MeshTopology

__all__ = [
    "edges",
    "edge_topology",
    "boundary_edges",
    "boundary_vertices",
    "boundary_loops",
    "valence",
    "adjacency_matrix",
    "one_rings",
    "vertex_face_counts",
    "euler_characteristic",
    "half_edge_topology",
]


def _split_faces(F, face_edges, n):
    """The four children of every face, with the new vertex of edge e numbered ``n + e``:
    the three corner triangles (at ``F[:, 0]``, ``F[:, 1]``, ``F[:, 2]``), then the middle one.
    The one 1-to-4 split, shared by Loop subdivision and the icosphere."""
    m = face_edges + n
    a, b, c = F[:, 0], F[:, 1], F[:, 2]
    mab, mbc, mca = m[:, 0], m[:, 1], m[:, 2]
    return np.concatenate(
        [
            np.stack([a, mab, mca], axis=1),
            np.stack([mab, b, mbc], axis=1),
            np.stack([mca, mbc, c], axis=1),
            np.stack([mab, mbc, mca], axis=1),
        ]
    )


def edge_topology(
    F: ArrayLike, *, topology: MeshTopology | None = None
) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """The unique edges of F, the edge of every face edge, and the faces of every edge.

    Parameters
    ----------
    F : (#F, 3) int array
        Triangles as rows of vertex indices (a valid mesh, :func:`geolab.check_mesh`).
    topology : MeshTopology, optional
        F's topology from :func:`geolab.check_mesh_topology`: nothing is checked or sorted.

    Returns
    -------
    E : (#E, 2) int64 array
        The unique undirected edges, each row ``(a, b)`` with ``a < b``, in lexicographic order.
    face_edges : (#F, 3) int64 array
        ``face_edges[f, c]`` is the index in ``E`` of the edge from ``F[f, c]`` to
        ``F[f, (c + 1) % 3]``.
    edge_faces : (#E, 2) int64 array
        The faces on either side of each edge, the smaller face index first; ``-1`` in the
        second column for a boundary edge.

    Examples
    --------
    >>> import numpy as np
    >>> E, FE, EF = edge_topology(np.array([[0, 1, 2], [2, 1, 3]]))
    >>> E.tolist(), FE.tolist(), EF.tolist()
    ([[0, 1], [0, 2], [1, 2], [1, 3], [2, 3]], [[0, 2, 1], [2, 3, 4]], [[0, -1], [0, -1], [0, 1], [1, -1], [1, -1]])
    """
    t = checked_faces(F, topology=topology)
    return t.E.copy(), t.face_edges.copy(), t.edge_faces.copy()  # the caller's to change


def edges(F: ArrayLike, *, topology: MeshTopology | None = None) -> NDArray[np.int64]:
    """The unique undirected edges of F, shape (#E, 2), each ``(a, b)`` with ``a < b``.

    Examples
    --------
    >>> import numpy as np
    >>> edges(np.array([[0, 1, 2]])).tolist()
    [[0, 1], [0, 2], [1, 2]]
    """
    return checked_faces(F, topology=topology).E.copy()


def _boundary_edges(t):
    """The boundary half-edges of a MeshTopology as (a, b) rows, lexicographically sorted."""
    mask = t.boundary[t.face_edges].reshape(-1)
    tails = t.F.reshape(-1)
    heads = t.F[:, [1, 2, 0]].reshape(-1)
    B = np.stack([tails[mask], heads[mask]], axis=1)
    return B[np.lexsort((B[:, 1], B[:, 0]))]


def boundary_edges(F: ArrayLike, *, topology: MeshTopology | None = None) -> NDArray[np.int64]:
    """The edges that belong to one face only, oriented as that face runs, shape (#B, 2).

    Following the faces' counter-clockwise order, a boundary edge ``(a, b)`` has the mesh on its
    left. A closed mesh has none (shape (0, 2)).

    Examples
    --------
    >>> import numpy as np
    >>> boundary_edges(np.array([[0, 1, 2], [0, 2, 3]])).tolist()
    [[0, 1], [1, 2], [2, 3], [3, 0]]
    """
    return _boundary_edges(checked_faces(F, topology=topology))


def boundary_vertices(
    F: ArrayLike, n_vertices: int, *, topology: MeshTopology | None = None
) -> NDArray[np.bool_]:
    """A boolean mask of shape (n_vertices,): True on the vertices of boundary edges."""
    t = checked_faces(F, n_vertices, topology=topology)
    mask = np.zeros(t.n_vertices, dtype=bool)
    mask[_boundary_edges(t).reshape(-1)] = True
    return mask


def boundary_loops(
    F: ArrayLike, *, topology: MeshTopology | None = None
) -> list[NDArray[np.int64]]:
    """The closed boundary curves of F, each an int64 array of vertices in the faces' order.

    Each loop starts at its smallest vertex index and runs with the mesh on its left. Loops are
    sorted by their first vertex. The ordering is found by pointer jumping (list ranking), so
    it costs O(#B log #B) array work and no Python loop over vertices.

    F must be a valid mesh (:func:`geolab.checks.check_mesh`), which makes its boundary
    manifold: each boundary vertex has one outgoing boundary edge (a bowtie is refused).

    Examples
    --------
    >>> import numpy as np
    >>> [loop.tolist() for loop in boundary_loops(np.array([[0, 1, 2], [2, 3, 0]]))]
    [[0, 1, 2, 3]]
    """
    B = _boundary_edges(checked_faces(F, topology=topology))
    if B.shape[0] == 0:
        return []
    verts, local = np.unique(B, return_inverse=True)
    local = local.reshape(B.shape)
    m = verts.size
    nxt = np.empty(m, dtype=np.int64)
    nxt[local[:, 0]] = local[:, 1]
    # label the cycles: connected components of the successor graph
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    graph = coo_matrix((np.ones(m), (np.arange(m), nxt)), shape=(m, m))
    n_loops, label = connected_components(graph, directed=False)
    # the start of each loop: its smallest vertex (local indices are sorted like verts)
    start = np.full(n_loops, m, dtype=np.int64)
    np.minimum.at(start, label, np.arange(m))
    # cut each cycle just before its start, then rank every vertex by its distance to the cut
    is_last = nxt == start[label]
    jump = np.where(is_last, np.arange(m), nxt)
    dist = (~is_last).astype(np.int64)
    for _ in range(int(np.ceil(np.log2(max(m, 2)))) + 1):
        dist = dist + dist[jump]
        jump = jump[jump]
    # position in the loop: loops with larger distance-to-end come first
    order = np.lexsort((-dist, label))
    sizes = np.bincount(label, minlength=n_loops)
    pieces = np.split(verts[order], np.cumsum(sizes)[:-1])
    return sorted(pieces, key=lambda loop: int(loop[0]))


def _adjacency(t):
    """The 0/1 vertex adjacency of a MeshTopology, symmetric CSR with sorted indices."""
    from scipy.sparse import csr_matrix

    n = t.n_vertices
    E = t.E
    rows = np.concatenate([E[:, 0], E[:, 1]])
    cols = np.concatenate([E[:, 1], E[:, 0]])
    A = csr_matrix((np.ones(rows.size), (rows, cols)), shape=(n, n))
    A.sort_indices()
    return A


def adjacency_matrix(
    F: ArrayLike, n_vertices: int, *, topology: MeshTopology | None = None
) -> csr_matrix:
    """The vertex adjacency of F as a symmetric CSR matrix of shape (n_vertices, n_vertices).

    Entry (i, j) is 1.0 where ``i`` and ``j`` share an edge, 0 elsewhere (and on the diagonal).

    Examples
    --------
    >>> import numpy as np
    >>> adjacency_matrix(np.array([[0, 1, 2]]), 3).toarray().tolist()
    [[0.0, 1.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1.0, 0.0]]
    """
    return _adjacency(checked_faces(F, n_vertices, topology=topology))


def _per_vertex(index_array, n_vertices):
    """How often each of the n_vertices vertices occurs in ``index_array`` (edges or faces)."""
    return np.bincount(index_array.reshape(-1), minlength=n_vertices).astype(np.int64)


def valence(
    F: ArrayLike, n_vertices: int, *, topology: MeshTopology | None = None
) -> NDArray[np.int64]:
    """The number of neighbours n_i of each vertex (its number of edges), shape (n_vertices,)."""
    t = checked_faces(F, n_vertices, topology=topology)
    return _per_vertex(t.E, t.n_vertices)


def one_rings(
    F: ArrayLike, n_vertices: int, *, topology: MeshTopology | None = None
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """The one-ring N_i of every vertex, in compressed form.

    Returns
    -------
    indptr : (n_vertices + 1,) int64 array
    indices : (2·#E,) int64 array
        The neighbours of vertex ``i`` are ``indices[indptr[i]:indptr[i + 1]]``, in increasing
        order (the layout of a CSR matrix's row).

    Examples
    --------
    >>> import numpy as np
    >>> indptr, indices = one_rings(np.array([[0, 1, 2], [0, 2, 3]]), 4)
    >>> indices[indptr[0]:indptr[1]].tolist()
    [1, 2, 3]
    """
    A = adjacency_matrix(F, n_vertices, topology=topology)
    return A.indptr.astype(np.int64), A.indices.astype(np.int64)


def vertex_face_counts(
    F: ArrayLike, n_vertices: int, *, topology: MeshTopology | None = None
) -> NDArray[np.int64]:
    """How many faces meet at each vertex, shape (n_vertices,)."""
    t = checked_faces(F, n_vertices, topology=topology)
    return _per_vertex(t.F, t.n_vertices)


def euler_characteristic(
    F: ArrayLike, n_vertices: int, *, topology: MeshTopology | None = None
) -> int:
    """χ = #V − #E + #F (2 for a closed surface of genus 0, 0 for a torus, 1 for a disc)."""
    t = checked_faces(F, n_vertices, topology=topology)
    return t.n_vertices - t.E.shape[0] + t.n_faces


def half_edge_topology(
    F: ArrayLike, n_vertices: int | None = None, *, topology: MeshTopology | None = None
) -> tuple[NDArray[np.int64], ...]:
    """Everything :func:`edge_topology` gives, plus the twin of every face edge, from one sort.

    Face edge ``(f, c)`` is numbered ``h = 3 f + c`` (a *half-edge*, running from ``F[f, c]``
    to ``F[f, (c + 1) % 3]``). These are the arrays of the
    :class:`~geolab.checks.MeshTopology` that :func:`geolab.check_mesh_topology` returns (the
    one sort of integer edge keys, made while checking the mesh).

    Parameters
    ----------
    F : (#F, 3) int array
    n_vertices : int, optional
        The number of vertices; ``F.max() + 1`` when None.
    topology : MeshTopology, optional
        F's topology, already computed: nothing is checked or sorted.

    Returns
    -------
    E, face_edges, edge_faces
        As in :func:`edge_topology` (identical arrays).
    twin : (3·#F,) int64 array
        ``twin[h]`` is the half-edge on the other side of the same edge, ``-1`` on the boundary.
    edge_counts : (#E,) int64 array
        How many face edges run along each edge (1 on the boundary, 2 inside).
    edge_half_edges : (#E, 2) int64 array
        The two half-edges of each edge, ``-1`` in the second column on the boundary;
        ``edge_half_edges // 3`` is ``edge_faces``.

    Examples
    --------
    >>> import numpy as np
    >>> E, FE, EF, twin, counts, EH = half_edge_topology(np.array([[0, 1, 2], [2, 1, 3]]))
    >>> twin.tolist(), counts.tolist()
    ([-1, 3, -1, 1, -1, -1], [1, 1, 2, 1, 1])
    """
    return tuple(a.copy() for a in checked_faces(F, n_vertices, topology=topology).arrays())
