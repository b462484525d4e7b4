"""Connectivity of a triangle mesh: edges, faces around edges, boundary, valence, one-rings.

A mesh is a pair of plain arrays, as in libigl and gpytoolbox: ``V`` of shape (#V, 3) holds
the vertex positions as rows and ``F`` of shape (#F, 3) the triangles as rows of vertex
indices, counter-clockwise seen from outside. Everything here looks at ``F`` only (and at the
number of vertices): subdivision, the Laplacians, editing and the argument checks all read the
mesh's combinatorics from this one module.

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

import numpy as np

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


def _as_F(F):
    """F as an int64 (#F, 3) array, without the full mesh checks (callers validated it)."""
    F = np.asarray(F)
    if F.ndim != 2 or F.shape[1] != 3:
        raise ValueError(f"F must be triangles as rows, shape (#F, 3), got shape {F.shape}")
    return F.astype(np.int64, copy=False)


def _half_edges(F):
    """The 3·#F directed face edges as two arrays (tails, heads), face-major, corner-minor."""
    tails = F.reshape(-1)
    heads = F[:, [1, 2, 0]].reshape(-1)
    return tails, heads


def edge_topology(F):
    """The unique edges of F, the edge of every face edge, and the faces of every edge.

    Parameters
    ----------
    F : (#F, 3) int array
        Triangles as rows of vertex indices.

    Returns
    -------
    E : (#E, 2) int64 array
        The unique undirected edges, each row ``(a, b)`` with ``a < b``, in lexicographic order.
    face_edges : (#F, 3) int64 array
        ``face_edges[f, c]`` is the index in ``E`` of the edge from ``F[f, c]`` to
        ``F[f, (c + 1) % 3]``.
    edge_faces : (#E, 2) int64 array
        The faces on either side of each edge, the smaller face index first; ``-1`` in the
        second column for a boundary edge. (An edge of three or more faces, which a valid mesh
        does not have, keeps its first two.)

    Examples
    --------
    >>> import numpy as np
    >>> E, FE, EF = edge_topology(np.array([[0, 1, 2], [2, 1, 3]]))
    >>> E.tolist(), FE.tolist(), EF.tolist()
    ([[0, 1], [0, 2], [1, 2], [1, 3], [2, 3]], [[0, 2, 1], [2, 3, 4]], [[0, -1], [0, -1], [0, 1], [1, -1], [1, -1]])
    """
    F = _as_F(F)
    tails, heads = _half_edges(F)
    lo = np.minimum(tails, heads)
    hi = np.maximum(tails, heads)
    n = int(hi.max()) + 1 if hi.size else 1
    keys = lo * n + hi
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    first = np.ones(sorted_keys.size, dtype=bool)
    first[1:] = sorted_keys[1:] != sorted_keys[:-1]
    edge_of_sorted = np.cumsum(first) - 1
    edge_ids = np.empty_like(edge_of_sorted)
    edge_ids[order] = edge_of_sorted
    starts = order[first]
    E = np.stack([lo[starts], hi[starts]], axis=1)
    face_edges = edge_ids.reshape(-1, 3)

    # faces per edge: the first and the second half-edge of each edge in the sorted order
    face_of_sorted = order // 3
    edge_faces = np.full((E.shape[0], 2), -1, dtype=np.int64)
    start_pos = np.flatnonzero(first)
    edge_faces[:, 0] = face_of_sorted[start_pos]
    counts = np.diff(np.append(start_pos, sorted_keys.size))
    two = counts >= 2
    edge_faces[two, 1] = face_of_sorted[start_pos[two] + 1]
    return E, face_edges, edge_faces


def edges(F):
    """The unique undirected edges of F, shape (#E, 2), each ``(a, b)`` with ``a < b``.

    Examples
    --------
    >>> import numpy as np
    >>> edges(np.array([[0, 1, 2]])).tolist()
    [[0, 1], [0, 2], [1, 2]]
    """
    return edge_topology(F)[0]


def boundary_edges(F):
    """The edges that belong to one face only, oriented as that face runs, shape (#B, 2).

    Following the faces' counter-clockwise order, a boundary edge ``(a, b)`` has the mesh on its
    left. A closed mesh has none (shape (0, 2)).

    Examples
    --------
    >>> import numpy as np
    >>> boundary_edges(np.array([[0, 1, 2], [0, 2, 3]])).tolist()
    [[0, 1], [1, 2], [2, 3], [3, 0]]
    """
    F = _as_F(F)
    _, face_edges, edge_faces = edge_topology(F)
    on_boundary = edge_faces[:, 1] < 0
    mask = on_boundary[face_edges].reshape(-1)
    tails, heads = _half_edges(F)
    B = np.stack([tails[mask], heads[mask]], axis=1)
    return B[np.lexsort((B[:, 1], B[:, 0]))]


def boundary_vertices(F, n_vertices):
    """A boolean mask of shape (n_vertices,): True on the vertices of boundary edges."""
    mask = np.zeros(int(n_vertices), dtype=bool)
    mask[boundary_edges(F).reshape(-1)] = True
    return mask


def boundary_loops(F):
    """The closed boundary curves of F, each an int64 array of vertices in the faces' order.

    Each loop starts at its smallest vertex index and runs with the mesh on its left. Loops are
    sorted by their first vertex. The ordering is found by pointer jumping (list ranking), so
    it costs O(#B log #B) array work and no Python loop over vertices.

    Requires a manifold boundary (each boundary vertex has one outgoing boundary edge), which
    :func:`geolab.checks.check_mesh` guarantees.

    Examples
    --------
    >>> import numpy as np
    >>> [loop.tolist() for loop in boundary_loops(np.array([[0, 1, 2], [2, 3, 0]]))]
    [[0, 1, 2, 3]]
    """
    B = boundary_edges(F)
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


def adjacency_matrix(F, n_vertices):
    """The vertex adjacency of F as a symmetric CSR matrix of shape (n_vertices, n_vertices).

    Entry (i, j) is 1.0 where ``i`` and ``j`` share an edge, 0 elsewhere (and on the diagonal).

    Examples
    --------
    >>> import numpy as np
    >>> adjacency_matrix(np.array([[0, 1, 2]]), 3).toarray().tolist()
    [[0.0, 1.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1.0, 0.0]]
    """
    from scipy.sparse import csr_matrix

    E = edges(F)
    n = int(n_vertices)
    rows = np.concatenate([E[:, 0], E[:, 1]])
    cols = np.concatenate([E[:, 1], E[:, 0]])
    A = csr_matrix((np.ones(rows.size), (rows, cols)), shape=(n, n))
    A.sort_indices()
    return A


def valence(F, n_vertices):
    """The number of neighbours n_i of each vertex (its number of edges), shape (n_vertices,)."""
    E = edges(F)
    return np.bincount(E.reshape(-1), minlength=int(n_vertices)).astype(np.int64)


def one_rings(F, n_vertices):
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
    A = adjacency_matrix(F, n_vertices)
    return A.indptr.astype(np.int64), A.indices.astype(np.int64)


def vertex_face_counts(F, n_vertices):
    """How many faces meet at each vertex, shape (n_vertices,)."""
    return np.bincount(_as_F(F).reshape(-1), minlength=int(n_vertices)).astype(np.int64)


def euler_characteristic(F, n_vertices):
    """χ = #V − #E + #F (2 for a closed surface of genus 0, 0 for a torus, 1 for a disc)."""
    F = _as_F(F)
    return int(n_vertices) - edges(F).shape[0] + F.shape[0]


def half_edge_topology(F, n_vertices=None):
    """Everything :func:`edge_topology` gives, plus the twin of every face edge, from one sort.

    Face edge ``(f, c)`` is numbered ``h = 3 f + c`` (a *half-edge*, running from ``F[f, c]``
    to ``F[f, (c + 1) % 3]``). Subdivision and the mesh checks read all of a mesh's
    combinatorics from this one pass: a single sort of integer edge keys.

    Parameters
    ----------
    F : (#F, 3) int array
    n_vertices : int, optional
        The number of vertices (at least ``F.max() + 1``); taken from F when None.

    Returns
    -------
    E, face_edges, edge_faces
        As in :func:`edge_topology` (identical arrays).
    twin : (3·#F,) int64 array
        ``twin[h]`` is the half-edge on the other side of the same edge (the first other one,
        for an edge of three or more faces), ``-1`` on the boundary.
    edge_counts : (#E,) int64 array
        How many face edges run along each edge (1 on the boundary, 2 inside, more where the
        mesh is non-manifold).
    edge_half_edges : (#E, 2) int64 array
        The first two half-edges of each edge, ``-1`` in the second column on the boundary;
        ``edge_half_edges // 3`` is ``edge_faces``.

    Examples
    --------
    >>> import numpy as np
    >>> E, FE, EF, twin, counts, EH = half_edge_topology(np.array([[0, 1, 2], [2, 1, 3]]))
    >>> twin.tolist(), counts.tolist()
    ([-1, 3, -1, 1, -1, -1], [1, 1, 2, 1, 1])
    """
    F = _as_F(F)
    tails, heads = _half_edges(F)
    lo = np.minimum(tails, heads)
    hi = np.maximum(tails, heads)
    m = tails.size
    n = int(n_vertices) if n_vertices is not None else (int(hi.max()) + 1 if m else 1)
    keys = lo * n + hi
    # a key made unique by the half-edge's index sorts like a stable sort, only faster
    if m and float(n) * n * m < 2.0**62:
        order = np.argsort(keys * m + np.arange(m))
    else:
        order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    first = np.ones(m, dtype=bool)
    first[1:] = sorted_keys[1:] != sorted_keys[:-1]
    edge_of_sorted = np.cumsum(first) - 1
    edge_ids = np.empty(m, dtype=np.int64)
    edge_ids[order] = edge_of_sorted
    start_pos = np.flatnonzero(first)
    starts = order[start_pos]
    E = np.stack([lo[starts], hi[starts]], axis=1)
    face_edges = edge_ids.reshape(-1, 3)
    counts = np.diff(np.append(start_pos, m))
    edge_half_edges = np.full((E.shape[0], 2), -1, dtype=np.int64)
    edge_half_edges[:, 0] = starts
    two = counts >= 2
    edge_half_edges[two, 1] = order[start_pos[two] + 1]
    edge_faces = np.where(edge_half_edges >= 0, edge_half_edges // 3, -1)
    twin = np.full(m, -1, dtype=np.int64)
    h0, h1 = edge_half_edges[two, 0], edge_half_edges[two, 1]
    twin[h0] = h1
    twin[h1] = h0
    return E, face_edges, edge_faces, twin, counts.astype(np.int64), edge_half_edges
