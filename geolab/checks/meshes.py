"""Checks of a triangle mesh (V, F): shapes, indices, and the combinatorial checks.

The level every public (V, F) function of :mod:`geolab.meshes` validates at is
:func:`check_mesh`'s: V a finite (#V, 3) float array; F an (#F, 3) array of integer indices
(integral floats such as ``2.0`` are accepted, ``2.7`` is not) into V, with no degenerate or
duplicate triangle; every vertex used; every edge shared by at most two faces; neighbouring
faces oriented alike; one fan of faces at every vertex (no bowtie). A function given F and the
number of vertices checks F at that level; a function given F alone takes
``n_vertices = F.max() + 1``. Each violation raises a ``ValueError`` naming the argument.

The combinatorial checks sort the edges once (:func:`geolab.checks.topology.sort_edges`) and
return what the sort found as a :class:`~geolab.checks.topology.MeshTopology`; a caller that
holds one passes it on with ``topology=`` and nothing is checked or sorted again.

Examples
--------
>>> t = check_mesh_topology(as_faces([[0, 1, 2], [2, 1, 3]], 4), 4)
>>> t.E.tolist(), t.edge_faces[2].tolist()      # edge (1, 2) lies between faces 0 and 1
([[0, 1], [0, 2], [1, 2], [1, 3], [2, 3]], [0, 1])
>>> as_faces([[0, 1, 2.7]], 3)
Traceback (most recent call last):
...
ValueError: F must hold integer vertex indices, got the non-integral value 2.7
>>> check_mesh_topology(as_faces([[0, 1, 2], [0, 1, 3]], 4), 4)
Traceback (most recent call last):
...
ValueError: F is inconsistently oriented: faces [0, 1] both run the edge 0 -> 1 in the same direction; neighbouring faces must run a shared edge in opposite directions
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .arrays import as_float_array, as_int, as_integer_array
from .topology import MeshTopology, sort_edges

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["check_mesh", "check_mesh_topology"]


def as_vertices(V: ArrayLike, name: str = "V") -> NDArray[np.float64]:
    """Mesh vertices as rows: a finite float array of shape (#V, 3) with at least one vertex."""
    verts = as_float_array(V, name)
    if verts.ndim != 2 or verts.shape[1] != 3 or verts.shape[0] < 1:
        raise ValueError(f"{name} must be an array of 3-D points as rows, shape (#V, 3), "
                         f"got shape {verts.shape}")
    return verts


def as_faces(F: ArrayLike, n_vertices: int, name: str = "F") -> NDArray[np.int64]:
    """Triangles as rows of vertex indices: an int array of shape (#F, 3).

    Every index must refer to one of the ``n_vertices`` vertices, and no triangle may repeat a
    vertex (a degenerate face).
    """
    arr = as_integer_array(F, name)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{name} must be triangles as rows, shape (#F, 3), got shape {arr.shape}")
    if arr.shape[0] < 1:
        raise ValueError(f"{name} must hold at least one triangle")
    bad = (arr < 0) | (arr >= n_vertices)
    if np.any(bad):
        f = int(np.flatnonzero(bad.any(axis=1))[0])
        raise ValueError(f"{name}[{f}] = {arr[f].tolist()} refers to a missing vertex: indices "
                         f"must lie in 0..{n_vertices - 1}")
    degenerate = (arr[:, 0] == arr[:, 1]) | (arr[:, 1] == arr[:, 2]) | (arr[:, 0] == arr[:, 2])
    if np.any(degenerate):
        f = int(np.flatnonzero(degenerate)[0])
        raise ValueError(f"{name}[{f}] = {arr[f].tolist()} is degenerate: a triangle needs "
                         f"three different vertices")
    return arr


def check_mesh(V: ArrayLike, F: ArrayLike, name_V: str = "V",
               name_F: str = "F") -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """A valid triangle mesh: returns ``(V, F)`` as float64 (#V, 3) and int64 (#F, 3).

    Refused, each with a ``ValueError`` naming the argument and the offending face or edge:
    faces that are not triangles; indices out of range or negative; degenerate faces (a repeated
    index); duplicate faces (the same three vertices twice, in any order); non-manifold edges
    (shared by three or more faces); inconsistent orientation (an edge run twice in the same
    direction, so two neighbouring faces disagree on which side is out); vertices that belong to
    no face; and bowtie vertices, where two fans of faces touch at a single vertex. Meshes with
    boundaries are valid.

    This is the one level at which every public (V, F) function of :mod:`geolab.meshes`
    validates its mesh (functions given only F and ``n_vertices`` check the F part).
    """
    V = as_vertices(V, name_V)
    F = as_faces(F, V.shape[0], name_F)
    check_mesh_topology(F, V.shape[0], name_V, name_F)
    return V, F


def _refuse_duplicate_faces(F, n, name_F):
    """Raise if two faces have the same three vertices (in any order)."""
    tri = np.sort(F, axis=1)
    keys = (tri[:, 0] * n + tri[:, 1]) * n + tri[:, 2]
    order = np.argsort(keys, kind="stable")
    same = np.flatnonzero(keys[order][1:] == keys[order][:-1])
    if same.size:
        f0, f1 = sorted((int(order[same[0]]), int(order[same[0] + 1])))
        raise ValueError(f"{name_F}[{f1}] = {F[f1].tolist()} duplicates {name_F}[{f0}] = "
                         f"{F[f0].tolist()}: each triangle may appear once")


#: Above this many faces at one vertex, the bowtie check counts fans by pointer jumping
#: (log rounds over all corners) instead of walking around each vertex (one round per face).
_WALK_LIMIT = 64


def _refuse_bowties(tails, nxt, used, n, name_F):
    """Count the fans at every vertex exactly (pointer jumping) and raise at the first bowtie."""
    m = tails.size
    nxt = nxt.copy()
    end = nxt < 0
    nxt[end] = np.flatnonzero(end)  # an open chain ends in a fixed point
    label = np.arange(m)
    jump = nxt
    for _ in range(int(np.ceil(np.log2(max(int(used.max()), 2)))) + 1):
        label = np.minimum(label, label[jump])
        jump = jump[jump]
    on_chain = end[jump]
    closed = (~on_chain) & (label == np.arange(m))
    fans = (np.bincount(tails[end], minlength=n)
            + np.bincount(tails[closed], minlength=n))
    if np.any(fans > 1):
        v = int(np.flatnonzero(fans > 1)[0])
        raise ValueError(f"{name_F} has a bowtie (non-manifold) vertex {v}: {fans[v]} separate "
                         f"fans of faces meet there; every vertex needs one fan")


def check_mesh_topology(F: NDArray[np.int64], n_vertices: int, name_V: str | None = "V",
                        name_F: str = "F") -> MeshTopology:
    """The combinatorial half of :func:`check_mesh`, on faces already checked by :func:`as_faces`.

    Returns the mesh's :class:`~geolab.checks.topology.MeshTopology` (computed once, by one
    sort of its edges), so that a caller such as subdivision or the editor passes it on
    (``topology=``) instead of checking and sorting the edges again.

    Every check is vectorised. Bowtie vertices are found by walking the corners around every
    vertex at once (corner ``h`` to the corner across its incoming edge): a vertex has one fan
    when the walk from one of its corners meets all of them. The rounds number the faces at the
    busiest vertex; above ``_WALK_LIMIT`` (and to count the fans for the message) pointer
    jumping labels the cycles and open chains of the walk in log rounds instead.
    """
    n = int(n_vertices)
    topology = sort_edges(F, n)
    E, face_edges, twin, counts, edge_half_edges = (
        topology.E, topology.face_edges, topology.twin, topology.edge_counts,
        topology.edge_half_edges)
    tails = F.reshape(-1)
    bad_manifold = counts >= 3
    pair = edge_half_edges[:, 1] >= 0
    same_way = np.zeros(E.shape[0], dtype=bool)
    same_way[pair] = tails[edge_half_edges[pair, 0]] == tails[edge_half_edges[pair, 1]]
    if bad_manifold.any() or same_way.any():
        _refuse_duplicate_faces(F, n, name_F)
        heads = F[:, [1, 2, 0]].reshape(-1)
        edge_ids = face_edges.reshape(-1)
        if bad_manifold.any():
            e = int(np.flatnonzero(bad_manifold)[0])
            a, b = E[e].tolist()
            faces = np.unique(np.flatnonzero(edge_ids == e) // 3).tolist()
            raise ValueError(f"{name_F} has a non-manifold edge ({a}, {b}), shared by the "
                             f"{len(faces)} faces {faces}; an edge may belong to at most two "
                             f"faces")
        # the smallest directed edge run twice, as the full sort of directed edges finds it
        dup = np.flatnonzero(same_way)
        h = edge_half_edges[dup, 0]
        key_of = tails[h] * n + heads[h]
        k = int(np.argmin(key_of))
        a, b = int(tails[h[k]]), int(heads[h[k]])
        directed = tails * n + heads
        faces = np.flatnonzero((directed == a * n + b).reshape(-1, 3).any(axis=1)).tolist()
        raise ValueError(f"{name_F} is inconsistently oriented: faces {faces} both run the edge "
                         f"{a} -> {b} in the same direction; neighbouring faces must run a "
                         f"shared edge in opposite directions")
    # two faces on the same three vertices, oppositely oriented, glued along all three edges
    across = np.where(twin >= 0, twin // 3, -1).reshape(-1, 3)
    pillow = (across[:, 0] >= 0) & (across[:, 0] == across[:, 1]) & (across[:, 1] == across[:, 2])
    if pillow.any():
        _refuse_duplicate_faces(F, n, name_F)
    used = np.bincount(tails, minlength=n)
    if np.any(used == 0):
        v = int(np.flatnonzero(used == 0)[0])
        if name_V is None:  # F and a vertex count, no V
            raise ValueError(f"n_vertices = {n}, but vertex {v} belongs to no face of {name_F}: "
                             f"every vertex must belong to a face")
        raise ValueError(f"{name_V}[{v}] belongs to no face of {name_F}; remove unreferenced "
                         f"vertices")
    # bowtie vertices: corner h = 3f + c sits at vertex tails[h]; the next corner around that
    # vertex is the twin of the corner's incoming edge (3f + (c + 2) % 3). One fan means that
    # the walk from one corner of the vertex (from the start of its open chain, on the
    # boundary) meets all of the vertex's corners before it closes (or ends).
    m = tails.size
    incoming = np.arange(m) + np.array([2, -1, -1])[np.arange(m) % 3]
    nxt = twin[incoming]
    open_side = twin < 0  # an outgoing boundary edge: the corner starts an open chain
    starts_per_vertex = np.bincount(tails[open_side], minlength=n)
    if starts_per_vertex.max(initial=0) > 1 or used.max() > _WALK_LIMIT:
        _refuse_bowties(tails, nxt, used, n, name_F)
        return topology
    start = np.empty(n, dtype=np.int64)
    start[tails] = np.arange(m)
    start[tails[open_side]] = np.flatnonzero(open_side)
    seen = np.ones(n, dtype=np.int64)
    active = np.arange(n)
    here = start.copy()
    while active.size:  # at most max(used) rounds, over ever fewer vertices
        step = nxt[here]
        going = (step >= 0) & (step != start[active])
        active, here = active[going], step[going]
        seen[active] += 1
    if np.any(seen != used):
        _refuse_bowties(tails, nxt, used, n, name_F)
    return topology


def as_n_vertices(n_vertices: int | None, F: ArrayLike | None = None,
                  name: str = "n_vertices") -> int:
    """The number of vertices #V: an integer >= 1; ``None`` stands for ``F.max() + 1``."""
    if n_vertices is None:
        arr = np.asarray(F)
        if arr.size == 0 or arr.dtype.kind not in "iuf":
            return 1
        top = np.max(arr)
        return int(top) + 1 if np.isfinite(top) and top >= 0 else 1
    if isinstance(n_vertices, (bool, np.bool_)) or not isinstance(n_vertices, (int, np.integer)):
        raise ValueError(f"{name} must be an integer number of vertices, got {n_vertices!r}")
    return as_int(n_vertices, name, minimum=1)


def _given_topology(topology, F, n, name_F):
    """The caller's MeshTopology, after a cheap test that it belongs to these faces."""
    if not isinstance(topology, MeshTopology):
        raise ValueError(f"topology must be the MeshTopology that check_mesh_topology returns, "
                         f"got {type(topology).__name__}")
    if n is not None and int(n) != topology.n_vertices:
        raise ValueError(f"topology belongs to a mesh of {topology.n_vertices} vertices, but "
                         f"n_vertices = {n}")
    if F is not None and F is not topology.F:
        arr = np.asarray(F)
        if arr.shape != topology.F.shape or not np.array_equal(arr, topology.F):
            raise ValueError(f"topology belongs to other faces than {name_F}: pass the faces "
                             f"it was computed from")
    return topology


def checked_faces(F: ArrayLike, n_vertices: int | None = None,
                  topology: MeshTopology | None = None, name_F: str = "F",
                  name_n: str = "n_vertices") -> MeshTopology:
    """F checked at :func:`check_mesh`'s level over ``n_vertices`` vertices: its MeshTopology.

    With ``topology`` (a :class:`MeshTopology` from an earlier check of the same faces),
    nothing is checked or sorted again.
    """
    if topology is not None:
        return _given_topology(topology, F, n_vertices, name_F)
    n = as_n_vertices(n_vertices, F, name_n)
    faces = as_faces(F, n, name_F)
    return check_mesh_topology(faces, n, None, name_F)


def checked_mesh(V: ArrayLike, F: ArrayLike, topology: MeshTopology | None = None,
                 name_V: str = "V", name_F: str = "F"
                 ) -> tuple[NDArray[np.float64], MeshTopology]:
    """(V, its MeshTopology): :func:`check_mesh` once, or V alone checked against ``topology``."""
    V = as_vertices(V, name_V)
    if topology is not None:
        return V, _given_topology(topology, F, V.shape[0], name_F)
    faces = as_faces(F, V.shape[0], name_F)
    return V, check_mesh_topology(faces, V.shape[0], name_V, name_F)
