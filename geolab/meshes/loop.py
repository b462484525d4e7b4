r"""Loop subdivision of triangle meshes: the 1-to-4 split and the vertex and edge stencils.

One step splits every triangle into four at the midpoints of its edges and then moves every
vertex to a fixed weighted average of the old vertices around it (Loop 1987). With V of shape
(#V, 3) the step is linear, ``V1 = S @ V``, with a sparse S of shape (#V + #E, #V): the old
vertices keep their indices and come first, one new (edge) vertex per edge of ``F`` follows, in
the order of :func:`geolab.meshes.connectivity.edges`.

The stencils (n = n_i the valence of vertex i, N_i its one-ring):

* new vertex on an interior edge (a, b) whose two triangles have the opposite vertices c, d:
  :math:`\tfrac38 (v_a + v_b) + \tfrac18 (v_c + v_d)`;
* old interior vertex: :math:`(1 - n\beta_n)\, v_i + \beta_n \sum_{j \in N_i} v_j`, with
  :func:`loop_beta` giving β;
* boundary and crease (sharp) edges: new vertex :math:`\tfrac12 (v_a + v_b)`; an old vertex on
  two sharp edges, to the sharp neighbours a and b: :math:`\tfrac34 v_i + \tfrac18 (v_a + v_b)`
  (the cubic B-spline rule, so a sharp polygon subdivides as a curve of its own);
* a vertex on one sharp edge (a *dart*) keeps the interior rule; on three or more (a *corner*)
  it stays where it is (Hoppe et al. 1994).

References
----------
C. Loop, *Smooth Subdivision Surfaces Based on Triangles*, M.S. thesis, University of Utah,
1987. J. Warren, *Subdivision Methods for Geometric Design*, manuscript, 1995 (the simpler
β = 3/(8n)); J. Warren and H. Weimer, *Subdivision Methods for Geometric Design*, Morgan
Kaufmann, 2001. H. Hoppe et al., *Piecewise Smooth Surface Reconstruction*, SIGGRAPH 1994
(creases, darts and corners).

Examples
--------
>>> from geolab import icosahedron, loop_subdivide
>>> V, F = icosahedron()
>>> V1, F1 = loop_subdivide(V, F, steps=2)
>>> V1.shape, F1.shape
((162, 3), (320, 3))
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

import numpy as np

from ..checks import as_choice, as_int, as_integer_array, checked_faces, checked_mesh
from ..checks.topology import sort_edges
from .connectivity import _split_faces

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray
    from scipy.sparse import csr_matrix

__all__ = ["loop_beta", "loop_matrix", "loop_subdivide", "loop_limit_positions",
           "loop_subdivided_creases"]

#: The two choices of β: the notes' (Warren's) and Loop's original.
LOOP_RULES: tuple[Literal["warren", "loop"], ...] = ("warren", "loop")


def _check_rule(rule):
    return as_choice(rule, "rule", LOOP_RULES)


def _beta_and_centre(n, rule):
    """β_n and the vertex's own weight 1 − nβ_n, each as exactly rounded as the formula allows."""
    n = np.asarray(n, dtype=np.int64)
    if rule == "warren":
        beta = np.where(n == 3, 3.0 / 16.0, 3.0 / (8.0 * np.maximum(n, 1)))
        centre = np.where(n == 3, 7.0 / 16.0, 5.0 / 8.0)
    else:
        c = 3.0 / 8.0 + 0.25 * np.cos(2.0 * np.pi / np.maximum(n, 1))
        beta = (5.0 / 8.0 - c * c) / np.maximum(n, 1)
        centre = 3.0 / 8.0 + c * c
    return beta, centre


def loop_beta(n: ArrayLike, rule: Literal["warren", "loop"] = "warren"
             ) -> float | NDArray[np.float64]:
    r"""The weight β_n that an old interior vertex of valence n gives each of its neighbours.

    The vertex keeps the weight 1 − nβ_n itself (the notes leave this implicit).

    * ``rule="warren"`` (the notes' weights, Warren 1995):
      :math:`\beta_3 = \tfrac{3}{16}`, :math:`\beta_n = \tfrac{3}{8n}` for n > 3;
    * ``rule="loop"`` (Loop 1987):
      :math:`\beta_n = \tfrac1n\bigl(\tfrac58 - (\tfrac38 + \tfrac14\cos\tfrac{2\pi}{n})^2\bigr)`.

    The two agree at n = 3 (3/16) and n = 6 (1/16, the regular vertex).

    Parameters
    ----------
    n : int or array_like of int, each >= 3
        Valence(s).
    rule : {"warren", "loop"}

    Returns
    -------
    float or ndarray of float
        β_n, of the shape of ``n``.

    Examples
    --------
    >>> from fractions import Fraction
    >>> loop_beta(3), loop_beta(6), Fraction(loop_beta(4)).limit_denominator(1000)
    (0.1875, 0.0625, Fraction(3, 32))
    >>> round(float(loop_beta(4, rule="loop")), 6)
    0.121094
    """
    rule = _check_rule(rule)
    if isinstance(n, (bool, np.bool_)) or np.asarray(n).dtype.kind == "b":
        raise ValueError(f"n must be integer valences, got {n!r}")
    arr = as_integer_array(n, "n", "integer valences")
    if np.any(arr < 3):
        raise ValueError(f"n must be at least 3 (the valence of an interior vertex), got "
                         f"{int(arr.min())}")
    beta, _ = _beta_and_centre(arr, rule)
    return float(beta) if beta.ndim == 0 else beta


def _as_creases(creases, E, n, name="creases"):
    """The edge index of every crease pair, shape (m,); a ValueError if a pair is no edge."""
    if creases is None:
        return np.zeros(0, dtype=np.int64)
    arr = np.asarray(creases)
    if arr.size == 0:
        return np.zeros(0, dtype=np.int64)
    arr = as_integer_array(arr, name, "vertex index pairs (integers)")
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{name} must be vertex pairs as rows, shape (m, 2), got shape "
                         f"{arr.shape}")
    out = (arr < 0) | (arr >= n)
    if out.any():
        i = int(np.flatnonzero(out.any(axis=1))[0])
        raise ValueError(f"{name}[{i}] = {arr[i].tolist()} refers to a missing vertex: indices "
                         f"must lie in 0..{n - 1}")
    lo, hi = arr.min(axis=1), arr.max(axis=1)
    keys = lo * n + hi
    edge_keys = E[:, 0] * n + E[:, 1]  # sorted: E is in lexicographic order
    pos = np.minimum(np.searchsorted(edge_keys, keys), len(edge_keys) - 1)
    missing = edge_keys[pos] != keys
    if missing.any():
        i = int(np.flatnonzero(missing)[0])
        raise ValueError(f"{name}[{i}] = {arr[i].tolist()} is not an edge of F: a crease must "
                         f"join two vertices of one triangle")
    return pos


def _stencils(F, n, topology, rule, crease_ids):
    """The weights of one step, as arrays that both S and the direct update use.

    Returns (pairs, pair_w, centre_w, edge_cols, edge_w): the old rows are
    ``centre_w[i] v_i + sum pair_w[k] v_{pairs[k, 1]}`` over the pairs with ``pairs[k, 0] = i``;
    new row e is ``sum_c edge_w[e, c] v_{edge_cols[e, c]}`` (weights 0 where a sharp edge has
    only two entries).
    """
    E, edge_half = topology.E, topology.edge_half_edges
    n_edges = E.shape[0]
    sharp = edge_half[:, 1] < 0
    sharp[crease_ids] = True
    # vertex classes by their number of sharp edges
    ends = E[sharp].reshape(-1)
    n_sharp = np.bincount(ends, minlength=n)
    val = np.bincount(E.reshape(-1), minlength=n)
    smooth = n_sharp <= 1
    crease = n_sharp == 2
    beta, centre = _beta_and_centre(val, rule)
    centre_w = np.where(smooth, centre, np.where(crease, 0.75, 1.0))
    # old rows: both directions of every edge
    pairs = np.concatenate([E, E[:, ::-1]])
    sharp2 = np.concatenate([sharp, sharp])
    i = pairs[:, 0]
    pair_w = np.where(smooth[i], beta[i], np.where(crease[i] & sharp2, 0.125, 0.0))
    # new rows: a, b, then the vertices opposite the edge in its one or two triangles
    opposite = F[:, [2, 0, 1]].reshape(-1)
    edge_cols = np.empty((n_edges, 4), dtype=np.int64)
    edge_cols[:, :2] = E
    edge_cols[:, 2] = opposite[edge_half[:, 0]]
    edge_cols[:, 3] = np.where(sharp, edge_cols[:, 2], opposite[edge_half[:, 1]])
    edge_w = np.empty((n_edges, 4))
    edge_w[:, :2] = np.where(sharp, 0.5, 0.375)[:, None]
    edge_w[:, 2:] = np.where(sharp, 0.0, 0.125)[:, None]
    return pairs, pair_w, centre_w, edge_cols, edge_w


def _next_creases(crease_pairs, crease_ids, n):
    """Each crease (a, b) on edge e becomes (a, n + e) and (n + e, b), interleaved."""
    if crease_ids.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    mid = n + crease_ids
    out = np.empty((2 * crease_ids.size, 2), dtype=np.int64)
    out[0::2, 0] = crease_pairs[:, 0]
    out[0::2, 1] = mid
    out[1::2, 0] = mid
    out[1::2, 1] = crease_pairs[:, 1]
    return out


def _checked_faces(F, n_vertices):
    topology = checked_faces(F, n_vertices)
    return topology.F, topology.n_vertices, topology


def loop_matrix(F: ArrayLike, n_vertices: int, rule: Literal["warren", "loop"] = "warren",
                creases: ArrayLike | None = None) -> tuple[csr_matrix, NDArray[np.int64]]:
    r"""The sparse subdivision matrix of one Loop step, and the new faces.

    Parameters
    ----------
    F : (#F, 3) int array
        Triangles (a valid manifold mesh, checked as in :func:`geolab.check_mesh`).
    n_vertices : int
        #V, the number of vertices (every one must belong to a face).
    rule : {"warren", "loop"}
        Which β (:func:`loop_beta`).
    creases : (m, 2) int array, optional
        Edges (vertex pairs, either order) to keep sharp; they must be edges of F.

    Returns
    -------
    S : scipy.sparse.csr_matrix, shape (#V + #E, #V)
        ``V1 = S @ V``. Row i < #V is the old vertex i's stencil, row #V + e the new vertex on
        edge e of :func:`geolab.meshes.connectivity.edges`. Each row sums to 1 (an affine combination).
    F1 : (4·#F, 3) int64 array
        Face f's children are rows f, #F + f, 2#F + f (the corner triangles at ``F[f, 0]``,
        ``F[f, 1]``, ``F[f, 2]``) and 3#F + f (the middle one).

    Examples
    --------
    >>> import numpy as np
    >>> from geolab import tetrahedron, loop_matrix
    >>> V, F = tetrahedron()
    >>> S, F1 = loop_matrix(F, len(V))
    >>> S.shape, F1.shape
    ((10, 4), (16, 3))
    >>> S[0].toarray().round(4).tolist()   # 1 - 3·(3/16) = 7/16 on itself, 3/16 on each neighbour
    [[0.4375, 0.1875, 0.1875, 0.1875]]
    >>> np.allclose(S.sum(axis=1), 1.0)
    True
    """
    from scipy.sparse import csr_matrix

    rule = _check_rule(rule)
    F, n, topology = _checked_faces(F, n_vertices)
    crease_ids = _as_creases(creases, topology.E, n)
    S = _assemble(F, n, topology, rule, crease_ids, csr_matrix)
    return S, _split_faces(F, topology.face_edges, n)


def _assemble(F, n, topology, rule, crease_ids, csr_matrix):
    pairs, pair_w, centre_w, edge_cols, edge_w = _stencils(F, n, topology, rule, crease_ids)
    n_edges = edge_cols.shape[0]
    # old rows: the vertex itself first, then its neighbours, rows in order
    keep = pair_w != 0
    if not keep.all():  # crease and corner vertices skip their smooth neighbours
        pairs, pair_w = pairs[keep], pair_w[keep]
    rows = np.concatenate([np.arange(n), pairs[:, 0]])
    order = np.argsort(rows, kind="stable")
    cols = np.concatenate([np.arange(n), pairs[:, 1]])[order]
    data = np.concatenate([centre_w, pair_w])[order]
    old_ptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(rows, minlength=n), out=old_ptr[1:])
    # new rows: four entries, two for a sharp edge
    nz = edge_w != 0
    if nz.all():
        new_ptr = old_ptr[-1] + 4 * np.arange(1, n_edges + 1)
        new_cols, new_data = edge_cols.reshape(-1), edge_w.reshape(-1)
    else:
        new_ptr = old_ptr[-1] + np.cumsum(nz.sum(axis=1))
        new_cols, new_data = edge_cols[nz], edge_w[nz]
    indptr = np.concatenate([old_ptr, new_ptr])
    indices = np.concatenate([cols, new_cols])
    values = np.concatenate([data, new_data])
    S = csr_matrix((values, indices, indptr), shape=(n + n_edges, n))
    S.sort_indices()
    return S


def _vertex_rows(V, centre_w, pairs, pair_w, n):
    """centre_w[i] v_i + Σ_k pair_w[k] v_{pairs[k, 1]} over the pairs with pairs[k, 0] = i."""
    out = centre_w[:, None] * V
    gathered = pair_w[:, None] * V[pairs[:, 1]]
    for d in range(V.shape[1]):
        out[:, d] += np.bincount(pairs[:, 0], weights=gathered[:, d], minlength=n)
    return out


def _step(V, F, n, topology, rule, crease_ids):
    """One step applied directly (gathers and bincounts, no matrix), and the new faces.

    The weights are :func:`_stencils`'s, the ones :func:`loop_matrix` assembles into S; here
    they are applied to V without building S (the same numbers, ``S @ V``, in fewer passes).
    """
    pairs, pair_w, centre_w, edge_cols, edge_w = _stencils(F, n, topology, rule, crease_ids)
    old = _vertex_rows(V, centre_w, pairs, pair_w, n)
    new = np.einsum("ec,ecd->ed", edge_w, V[edge_cols])
    return np.concatenate([old, new]), _split_faces(F, topology.face_edges, n)


def loop_subdivide(V: ArrayLike, F: ArrayLike, steps: int = 1,
                   rule: Literal["warren", "loop"] = "warren", creases: ArrayLike | None = None
                  ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    r"""Loop subdivision, ``steps`` times: each step splits every triangle into four.

    After each step the mesh has #V + #E vertices, 4·#F faces and 2#E + 3#F edges; the Euler
    characteristic #V − #E + #F stays the same. The stencils are those of the module docstring:
    :math:`\tfrac38, \tfrac38, \tfrac18, \tfrac18` for a new vertex,
    :math:`1 - n\beta_n` and :math:`\beta_n` for an old one; ½, ½ and ¾, ⅛, ⅛ on the boundary
    and on creases.

    Parameters
    ----------
    V : (#V, 3) float array
    F : (#F, 3) int array
        A valid manifold mesh (:func:`geolab.check_mesh`), closed or with boundary.
    steps : int, >= 0
    rule : {"warren", "loop"}
        Which β (:func:`loop_beta`): the notes' (Warren's) or Loop's original.
    creases : (m, 2) int array, optional
        Edges marked sharp; they stay sharp through all steps (each one split in two per step,
        see :func:`loop_subdivided_creases`).

    Returns
    -------
    V1 : (#V_steps, 3) float64 array
        The old vertices first, with their indices kept, then the new (edge) vertices of each
        step in the order of :func:`geolab.meshes.connectivity.edges` of that step's mesh.
    F1 : (4^steps · #F, 3) int64 array

    Examples
    --------
    >>> import numpy as np
    >>> from geolab import octahedron, loop_subdivide
    >>> V, F = octahedron()
    >>> V1, F1 = loop_subdivide(V, F)
    >>> len(V1), len(F1)
    (18, 32)
    >>> V1[0].tolist()    # (1 - 4·3/32)·(1, 0, 0) + 3/32·(0 ± 1 ...) = (5/8, 0, 0)
    [0.625, 0.0, 0.0]
    """
    steps = as_int(steps, "steps", minimum=0)
    rule = _check_rule(rule)
    V1, F1, n, topology = _checked_mesh(V, F)
    crease_ids = _as_creases(creases, topology.E, n)
    crease_pairs: NDArray[np.int64] | None = None  # set by step 0, read from step 1 on
    for step in range(steps):  # a handful of levels, each one vectorised
        if step:  # the split of a valid mesh is valid: its topology needs no new checks
            topology = sort_edges(F1, n)
            crease_ids = _as_creases(crease_pairs, topology.E, n)
        crease_pairs = _next_creases(topology.E[crease_ids], crease_ids, n)
        V1, F1 = _step(V1, F1, n, topology, rule, crease_ids)
        n = V1.shape[0]
    return V1, F1


def _checked_mesh(V, F):
    """check_mesh's checks, keeping the topology they computed: (V, F, #V, topology)."""
    V, topology = checked_mesh(V, F)
    return V.copy(), topology.F, V.shape[0], topology


def loop_subdivided_creases(creases: ArrayLike, F: ArrayLike, n_vertices: int) -> NDArray[np.int64]:
    """The crease edges of the next level: each crease (a, b) becomes (a, m) and (m, b).

    Here m = n_vertices + e is the new vertex on the crease's edge e (:func:`geolab.meshes.connectivity.edges`
    order), as in :func:`loop_subdivide` and :func:`loop_matrix`. Use it to step level by level
    with :func:`loop_matrix` and keep the creases sharp.

    Parameters
    ----------
    creases : (m, 2) int array
        Edges of F.
    F : (#F, 3) int array
    n_vertices : int

    Returns
    -------
    (2m, 2) int64 array
        Row 2k is (a_k, m_k), row 2k + 1 is (m_k, b_k), for the k-th crease (a_k, b_k).

    Examples
    --------
    >>> from geolab import tetrahedron, loop_subdivided_creases
    >>> V, F = tetrahedron()
    >>> loop_subdivided_creases([[0, 1], [1, 2]], F, 4).tolist()
    [[0, 4], [4, 1], [1, 7], [7, 2]]
    """
    F, n, topology = _checked_faces(F, n_vertices)
    crease_ids = _as_creases(creases, topology.E, n)
    if crease_ids.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    pairs = np.asarray(creases).astype(np.int64).reshape(-1, 2)
    return _next_creases(pairs, crease_ids, n)


def loop_limit_positions(V: ArrayLike, F: ArrayLike, rule: Literal["warren", "loop"] = "warren"
                        ) -> NDArray[np.float64]:
    r"""Every vertex of the control mesh pushed to the limit surface of Loop subdivision.

    An interior vertex of valence n goes to
    :math:`(1 - n\gamma)\, v_i + \gamma \sum_{j\in N_i} v_j` with
    :math:`\gamma = 1 / (n + \tfrac{3}{8\beta_n})` (for the regular vertex, ½ and 1/12);
    a boundary vertex to :math:`\tfrac16 v_a + \tfrac23 v_i + \tfrac16 v_b` with its two
    boundary neighbours a, b (the limit of the cubic B-spline rule). These are the left
    eigenvectors of eigenvalue 1 of the step's local matrix (Loop 1987; Hoppe et al. 1994), so
    a vertex's position after k steps approaches them as λ^k, λ = 5/8 − nβ_n (¼ for Warren's β
    and n > 3), and ¼ on the boundary.

    Parameters
    ----------
    V : (#V, 3) float array
    F : (#F, 3) int array
    rule : {"warren", "loop"}

    Returns
    -------
    (#V, 3) float64 array

    Examples
    --------
    >>> import numpy as np
    >>> from geolab import octahedron, loop_limit_positions
    >>> V, F = octahedron()
    >>> L = loop_limit_positions(V, F)
    >>> float(np.round(L[0, 0], 12))   # gamma = 1/(4 + 4) on each neighbour: 1 - 4/8 = 1/2
    0.5
    """
    rule = _check_rule(rule)
    V, F, n, topology = _checked_mesh(V, F)
    E, edge_half = topology.E, topology.edge_half_edges
    boundary = edge_half[:, 1] < 0
    on_boundary = np.zeros(n, dtype=bool)
    on_boundary[E[boundary].reshape(-1)] = True
    val = np.bincount(E.reshape(-1), minlength=n)
    beta, _ = _beta_and_centre(np.maximum(val, 3), rule)
    gamma = 1.0 / (val + 3.0 / (8.0 * beta))
    pairs = np.concatenate([E, E[:, ::-1]])
    i = pairs[:, 0]
    both = np.concatenate([boundary, boundary])
    w = np.where(on_boundary[i], np.where(both, 1.0 / 6.0, 0.0), gamma[i])
    centre = np.where(on_boundary, 2.0 / 3.0, 1.0 - val * gamma)
    return _vertex_rows(V, centre, pairs, w, n)
