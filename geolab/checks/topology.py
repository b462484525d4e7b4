"""The combinatorics of a triangle mesh from one sort: edges, face edges, twins (half-edges).

This is the one place where the edges of a mesh are found. The mesh checks
(:func:`geolab.checks.check_mesh_topology`) run the sort to look for non-manifold edges,
misoriented neighbours and bowties, and return what it found as a :class:`MeshTopology`; the
mesh functions of :mod:`geolab.meshes` accept that object (keyword ``topology=``) and read
their edges from it instead of sorting again.

Conventions (those of :mod:`geolab.meshes.connectivity`): an edge is a row ``(a, b)`` with
``a < b``, the edges numbered in lexicographic order; half-edge ``h = 3 f + c`` runs from
``F[f, c]`` to ``F[f, (c + 1) % 3]``.

Examples
--------
>>> import numpy as np
>>> t = sort_edges(np.array([[0, 1, 2], [2, 1, 3]]), 4)
>>> t.E.tolist()
[[0, 1], [0, 2], [1, 2], [1, 3], [2, 3]]
>>> t.twin.tolist()              # half-edge 1 (1 -> 2) and half-edge 3 (2 -> 1) are twins
[-1, 3, -1, 1, -1, -1]
>>> t.E.flags.writeable
False
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import NDArray

__all__ = ["MeshTopology"]


@dataclass(frozen=True, eq=False)
class MeshTopology:
    """The faces of a mesh with everything one sort of their edges gives (read-only arrays).

    Made by :func:`geolab.checks.check_mesh_topology` (or :func:`geolab.checks.check_mesh`'s
    callers inside geolab) for a mesh that passed every check; pass it on with ``topology=`` so
    that the mesh is neither checked nor sorted again.

    Attributes
    ----------
    F : (#F, 3) int64 array
        The faces.
    n_vertices : int
        #V.
    E : (#E, 2) int64 array
        The unique edges, ``a < b``, in lexicographic order.
    face_edges : (#F, 3) int64 array
        ``face_edges[f, c]`` is the edge of half-edge ``3 f + c``.
    edge_faces : (#E, 2) int64 array
        The faces on either side of each edge, the smaller first; ``-1`` on the boundary.
    twin : (3·#F,) int64 array
        The half-edge across the same edge, ``-1`` on the boundary.
    edge_counts : (#E,) int64 array
        How many half-edges run along each edge (1 on the boundary, 2 inside).
    edge_half_edges : (#E, 2) int64 array
        The first two half-edges of each edge (``-1`` in the second column on the boundary).
    """

    F: np.ndarray
    n_vertices: int
    E: np.ndarray
    face_edges: np.ndarray
    edge_faces: np.ndarray
    twin: np.ndarray
    edge_counts: np.ndarray
    edge_half_edges: np.ndarray

    def __post_init__(self) -> None:
        for value in vars(self).values():
            if isinstance(value, np.ndarray):
                value.setflags(write=False)

    @property
    def n_faces(self) -> int:
        """#F."""
        return int(self.F.shape[0])

    @property
    def boundary(self) -> NDArray[np.bool_]:
        """(#E,) bool: True on the edges of one face."""
        return self.edge_half_edges[:, 1] < 0

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                              np.ndarray]:
        """The six arrays of :func:`geolab.half_edge_topology`, in its order."""
        return (self.E, self.face_edges, self.edge_faces, self.twin, self.edge_counts,
                self.edge_half_edges)


def sort_edges(F: NDArray[np.int64], n_vertices: int) -> MeshTopology:
    """Sort the 3·#F half-edges of F by their undirected edge: the :class:`MeshTopology`.

    The one sort of integer keys ``min(a, b) · #V + max(a, b)`` that every edge quantity of
    geolab comes from. F must already be an int64 (#F, 3) array with indices in
    ``0 .. n_vertices - 1`` (:func:`geolab.checks.as_faces`); nothing else is checked here.
    A copy of F is kept.
    """
    F = np.array(F, dtype=np.int64)
    tails = F.reshape(-1)
    heads = F[:, [1, 2, 0]].reshape(-1)
    lo = np.minimum(tails, heads)
    hi = np.maximum(tails, heads)
    m = tails.size
    n = int(n_vertices)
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
    counts = np.diff(np.append(start_pos, m)).astype(np.int64)
    edge_half_edges = np.full((E.shape[0], 2), -1, dtype=np.int64)
    edge_half_edges[:, 0] = starts
    two = counts >= 2
    edge_half_edges[two, 1] = order[start_pos[two] + 1]
    edge_faces = np.where(edge_half_edges >= 0, edge_half_edges // 3, -1)
    twin = np.full(m, -1, dtype=np.int64)
    h0, h1 = edge_half_edges[two, 0], edge_half_edges[two, 1]
    twin[h0] = h1
    twin[h1] = h0
    return MeshTopology(F=F, n_vertices=n, E=E, face_edges=edge_ids.reshape(-1, 3),
                        edge_faces=edge_faces, twin=twin, edge_counts=counts,
                        edge_half_edges=edge_half_edges)
