r"""The analysis of Loop subdivision near one vertex (lesson 7): local matrix, eigenvalues, masks.

Near a vertex of valence n, a Loop step maps the k-ring of old vertices around it to the k-ring
of new vertices around it by a fixed square matrix, the *local subdivision matrix* A. Its
eigenvalues and eigenvectors say everything about the limit surface there (Doo and Sabin 1978;
Reif 1995; Zorin and Schröder, SIGGRAPH 2000 course notes, ch. 3; Stam 1998):

* the left eigenvector of eigenvalue 1 is the **limit mask**: the weights that give the
  vertex's point on the limit surface, (1 − nγ_n, γ_n, …, γ_n) with
  γ_n = 1 / (n + 3 / (8β_n));
* the subdominant eigenvalue λ₁ = 3/8 + ¼ cos(2π/n) is double, and its two left eigenvectors,
  the weights cos(2πj/n) and sin(2πj/n) on the ring, are the **tangent masks**: two tangents
  of the limit surface, whose cross product is its normal;
* the eigenvalue 5/8 − nβ_n belongs to the radially symmetric ("cup") mode; Loop (1987) chose
  his β so that it equals λ₁², as it does at a regular vertex.

Functions:

* :func:`extraordinary_patch`: a planar patch whose centre has valence n and every other
  interior vertex valence 6, the mesh on which the local matrices are read off;
* :func:`loop_local_matrix`: the local matrix A of the k-ring, read off
  :func:`geolab.loop_matrix` (so it is the code's own step, not a second implementation);
* :func:`loop_eigenvalues`: its eigenvalues, largest first;
* :func:`loop_limit_mask`, :func:`loop_tangent_masks`: the left eigenvectors above;
* :func:`loop_limit_tangents`, :func:`loop_limit_normals`: the masks applied to every vertex of
  a closed mesh.

References: C. Loop, *Smooth subdivision surfaces based on triangles*, MS thesis, University of
Utah, 1987; H. Hoppe et al., *Piecewise smooth surface reconstruction*, SIGGRAPH 1994 (the
tangent masks); J. Stam, *Evaluation of Loop subdivision surfaces*, SIGGRAPH 1998 course notes.
numpy and scipy only.
"""

from __future__ import annotations

import numpy as np

from ..checks import as_choice, as_int, check_mesh
from .connectivity import adjacency_matrix, boundary_edges, edges
from .loop import loop_matrix

__all__ = ["extraordinary_patch", "loop_local_matrix", "loop_eigenvalues", "loop_limit_mask",
           "loop_tangent_masks", "loop_limit_tangents", "loop_limit_normals"]

_RULES = ("warren", "loop")


def _valence(n):
    n = as_int(n, "n", minimum=3)
    return n


def extraordinary_patch(n, rings=3):
    """A flat triangle patch: vertex 0 of valence n at the origin, regular (n = 6) elsewhere.

    The patch is n sectors of the triangular lattice, each a 60° wedge opened to 2π/n, glued
    along their rays; it reaches ``rings`` edges out from the centre.

    Parameters
    ----------
    n : int, >= 3
        The valence of the centre.
    rings : int, >= 1
        How many rings of vertices surround the centre.

    Returns
    -------
    V : (#V, 3) float array
        Planar (z = 0); the lattice point a·u_s + b·u_(s+1) of sector s, with u_s the unit
        vector at angle 2πs/n.
    F : (#F, 3) int array
        Anticlockwise seen from +z.
    ring : (#V,) int array
        The number of edges from each vertex to the centre (0 for the centre).

    Examples
    --------
    >>> V, F, ring = extraordinary_patch(5, rings=2)
    >>> len(V), len(F), int((ring == 1).sum()), int((ring == 2).sum())
    (16, 20, 5, 10)
    """
    n = _valence(n)
    R = as_int(rings, "rings", minimum=1)
    a, b = np.meshgrid(np.arange(R + 1), np.arange(R + 1), indexing="ij")
    owned = (a >= 1) & (a + b <= R)                # (a, 0) on ray s and the wedge's inside
    per_sector = int(owned.sum())
    local = np.full((R + 1, R + 1), -1, dtype=np.int64)
    local[owned] = np.arange(per_sector)

    def index(s, a, b):
        # (0, b) of sector s is (b, 0) of sector s + 1; (0, 0) is the centre
        s, a, b = np.broadcast_arrays(s, a, b)
        on_next = (a == 0) & (b > 0)
        s2 = np.where(on_next, (s + 1) % n, s)
        a2, b2 = np.where(on_next, b, a), np.where(on_next, 0, b)
        return np.where((a2 == 0) & (b2 == 0), 0, 1 + s2 * per_sector + local[a2, np.maximum(b2, 0)])

    s = np.arange(n)[:, None]
    up_a, up_b = a[a + b < R], b[a + b < R]
    down_a, down_b = a[a + b < R - 1], b[a + b < R - 1]
    F_up = np.stack([index(s, up_a, up_b), index(s, up_a + 1, up_b), index(s, up_a, up_b + 1)], -1)
    F_down = np.stack([index(s, down_a + 1, down_b), index(s, down_a + 1, down_b + 1),
                       index(s, down_a, down_b + 1)], -1)
    F = np.concatenate([F_up.reshape(-1, 3), F_down.reshape(-1, 3)]).astype(np.int64)

    angle = 2.0 * np.pi * np.arange(n + 1) / n
    u = np.stack([np.cos(angle), np.sin(angle)], axis=1)
    oa, ob = a[owned], b[owned]
    xy = (oa[None, :, None] * u[:n, None, :] + ob[None, :, None] * u[1:, None, :]).reshape(-1, 2)
    V = np.zeros((1 + n * per_sector, 3))
    V[1:, :2] = xy
    ring = np.concatenate([[0], np.tile(oa + ob, n)]).astype(np.int64)
    return V, F, ring


def _local_order(points, ring, k):
    """The vertices within k rings, ordered by ring, then by angle about the origin."""
    chosen = np.flatnonzero(ring <= k)
    angle = np.mod(np.arctan2(points[chosen, 1], points[chosen, 0]), 2.0 * np.pi)
    angle = np.round(angle, 9) % np.round(2.0 * np.pi, 9)
    return chosen[np.lexsort((angle, ring[chosen]))]


def loop_local_matrix(n, rings=1, rule="warren", return_points=False):
    r"""The local subdivision matrix A of the k-ring around a vertex of valence n.

    Row r of A is the stencil of the r-th new vertex within ``rings`` edges of the centre, on
    the old vertices within ``rings`` edges; both are ordered as the centre first, then ring by
    ring, each ring anticlockwise starting on the ray at angle 0. The rows are read off
    :func:`geolab.loop_matrix` on :func:`extraordinary_patch` (every other vertex regular),
    so that the new k-ring is ``A @`` the old k-ring, and A can be raised to powers.

    For ``rings=1`` the matrix is (n + 1) × (n + 1): the centre's row (1 − nβ_n, β_n, …, β_n)
    and, for the new vertex on edge (0, j), 3/8 on the centre and on v_j, 1/8 on v_(j−1) and
    v_(j+1).

    Parameters
    ----------
    n : int, >= 3
    rings : int, >= 1
        1 gives the one-ring (n + 1 vertices), 2 the two-ring (3n + 1 vertices).
    rule : {"warren", "loop"}
        The β of :func:`geolab.loop_beta`.
    return_points : bool
        Also return where the old k-ring's vertices sit in the flat patch (for reading an
        eigenvector as a function of position).

    Returns
    -------
    A : (m, m) float array
    X : (m, 2) float array, only with ``return_points``
        The patch positions of the old k-ring, in the order of A's columns.

    Examples
    --------
    >>> A = loop_local_matrix(4)
    >>> A.shape, A[0].tolist()
    ((5, 5), [0.625, 0.09375, 0.09375, 0.09375, 0.09375])
    >>> A[1].tolist()                      # the new vertex on edge (0, 1)
    [0.375, 0.375, 0.125, 0.0, 0.125]
    """
    from scipy.sparse.csgraph import shortest_path  # here: `import geolab` stays light

    n = _valence(n)
    k = as_int(rings, "rings", minimum=1)
    rule = as_choice(rule, "rule", _RULES)
    V, F, ring = extraordinary_patch(n, rings=k + 1)   # the k-ring's stencils all interior
    S, F1 = loop_matrix(F, len(V), rule=rule)
    S = S.tocsr()
    V1 = np.vstack([V, V[edges(F)].mean(axis=1)])      # the split, where the new vertices sit
    ring1 = shortest_path(adjacency_matrix(F1, len(V1)), indices=0, unweighted=True)
    old = _local_order(V, ring, k)
    new = _local_order(2.0 * V1, np.round(ring1).astype(np.int64), k)
    A = S[new].toarray()
    outside = np.abs(A).sum(axis=1) - np.abs(A[:, old]).sum(axis=1)
    if np.abs(outside).max() > 1e-12:  # a stencil reached beyond the k-ring: a bug, not input
        raise RuntimeError("the local stencils reach beyond the k-ring")
    if return_points:
        return A[:, old], V[old, :2]
    return A[:, old]


def loop_eigenvalues(n, rings=1, rule="warren"):
    """The eigenvalues of :func:`loop_local_matrix`, real, largest first.

    Examples
    --------
    >>> [round(float(x), 6) for x in loop_eigenvalues(6)]
    [1.0, 0.5, 0.5, 0.25, 0.25, 0.25, 0.125]
    """
    A = loop_local_matrix(n, rings=rings, rule=rule)
    values = np.linalg.eigvals(A)
    if np.abs(values.imag).max() > 1e-9:  # Loop's local matrices have real spectra
        raise RuntimeError("complex eigenvalues in a Loop local matrix")
    return np.sort(values.real)[::-1]


def loop_limit_mask(n, rule="warren"):
    r"""The limit mask: the left eigenvector of eigenvalue 1 of the one-ring matrix, summing to 1.

    Returns (1 − nγ_n, γ_n, …, γ_n), shape (n + 1,), with γ_n = 1 / (n + 3/(8β_n)): the
    weights on the vertex and its neighbours that give its point on the limit surface (the
    weights :func:`geolab.loop_limit_positions` uses).

    Examples
    --------
    >>> from fractions import Fraction
    >>> [str(Fraction(float(w)).limit_denominator(100)) for w in loop_limit_mask(6)[:2]]
    ['1/2', '1/12']
    """
    A = loop_local_matrix(n, rings=1, rule=rule)
    values, vectors = np.linalg.eig(A.T)
    mask = vectors[:, np.argmin(np.abs(values - 1.0))].real
    return mask / mask.sum()


def loop_tangent_masks(n):
    r"""The two tangent masks of a vertex of valence n, shape (2, n + 1).

    Row 0 puts cos(2πj/n), row 1 sin(2πj/n), on the j-th neighbour (anticlockwise), and 0 on
    the vertex itself: the left eigenvectors of the subdominant eigenvalue
    λ₁ = 3/8 + ¼ cos(2π/n) of the one-ring matrix, for either β (Hoppe et al. 1994).

    Examples
    --------
    >>> T = loop_tangent_masks(4)
    >>> (T.round(12) + 0.0).tolist()
    [[0.0, 1.0, 0.0, -1.0, 0.0], [0.0, 0.0, 1.0, 0.0, -1.0]]
    """
    n = _valence(n)
    angle = 2.0 * np.pi * np.arange(n) / n
    T = np.zeros((2, n + 1))
    T[0, 1:], T[1, 1:] = np.cos(angle), np.sin(angle)
    return T


def _ordered_rings(F, n_vertices):
    """For each face corner (vertex i, next neighbour b), the place of b in i's ring, and n_i.

    Around vertex i, the faces (i, b, c) (anticlockwise) take neighbour b to c; walking that
    map from one neighbour visits the ring anticlockwise. Returns (centre, neighbour, place,
    valence) with one row per face corner (each neighbour once on a closed mesh).
    """
    centre = F.reshape(-1)
    frm = F[:, [1, 2, 0]].reshape(-1)
    to = F[:, [2, 0, 1]].reshape(-1)
    key = centre * n_vertices + frm
    order = np.argsort(key)
    key, centre, frm, to = key[order], centre[order], frm[order], to[order]
    valence = np.bincount(centre, minlength=n_vertices)
    first = np.concatenate([[0], np.cumsum(valence)[:-1]])   # each vertex's first corner
    place = np.full(len(key), -1, dtype=np.int64)
    current = first.copy()
    alive = valence > 0
    for step in range(int(valence.max())):                    # the ring's length, not #V
        walking = np.flatnonzero(alive & (step < valence))
        place[current[walking]] = step
        current[walking] = np.searchsorted(key, walking * n_vertices + to[current[walking]])
    return centre, frm, place, valence


def loop_limit_tangents(V, F):
    r"""The tangent masks applied at every vertex of a closed mesh: t₁, t₂, each (#V, 3).

    t₁ = Σ_j cos(2πj/n_i) v_j and t₂ = Σ_j sin(2πj/n_i) v_j over the one-ring, anticlockwise
    seen from outside; they span the tangent plane of the limit surface at the vertex's limit
    point (for either β: the masks do not depend on it).

    Parameters
    ----------
    V : (#V, 3) float array
    F : (#F, 3) int array, closed (every edge in two faces)

    Examples
    --------
    >>> from geolab import octahedron
    >>> V, F = octahedron()
    >>> t1, t2 = loop_limit_tangents(V, F)
    >>> float(abs(t1[0] @ V[0])), float(abs(t2[0] @ V[0]))   # both at right angles to the ray
    (0.0, 0.0)
    """
    V, F = check_mesh(V, F)
    if len(boundary_edges(F)):
        raise ValueError(f"F must be closed (every edge in two faces); it has "
                         f"{len(boundary_edges(F))} boundary edges, where the tangent masks "
                         f"differ (Hoppe et al. 1994)")
    centre, frm, place, valence = _ordered_rings(F, len(V))
    angle = 2.0 * np.pi * place / valence[centre]
    T = np.zeros((2, len(V), 3))
    for t, w in enumerate((np.cos(angle), np.sin(angle))):
        for d in range(3):
            T[t, :, d] = np.bincount(centre, weights=w * V[frm, d], minlength=len(V))
    return T[0], T[1]


def loop_limit_normals(V, F):
    r"""The unit normals of the Loop limit surface at the limit points of a closed mesh's vertices.

    n_i = t₁ × t₂ / ‖t₁ × t₂‖ from :func:`loop_limit_tangents`; outward when F is anticlockwise
    seen from outside.

    Examples
    --------
    >>> from geolab import icosahedron
    >>> V, F = icosahedron()
    >>> N = loop_limit_normals(V, F)
    >>> float(np.abs(N - V / np.linalg.norm(V, axis=1, keepdims=True)).max()) < 1e-12
    True
    """
    t1, t2 = loop_limit_tangents(V, F)
    N = np.cross(t1, t2)
    length = np.linalg.norm(N, axis=1, keepdims=True)
    if np.any(length <= 1e-300):
        raise ValueError("V has a vertex whose tangent masks are parallel (a degenerate ring); "
                         "its limit normal is undefined")
    return N / length
