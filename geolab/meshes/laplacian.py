"""Differential coordinates and the Laplacians of a triangle mesh; face and vertex normals.

A vertex's *differential coordinate* is how far it sits from the average of its neighbours,

    d_i = L(x_i) = x_i − (1/n_i) Σ_{j ∈ N_i} x_j ,

with n_i the valence of vertex i and N_i its one-ring. Stacking the positions as X (#V, 3)
and the coordinates as D (#V, 3), this is one sparse linear map, ``D = M @ X``, with

    M = I − diag(1/n_i) A            (A the 0/1 vertex adjacency).

M depends on the connectivity only (the *uniform* or graph Laplacian). Its geometric cousin, the
*cotangent Laplacian*, weighs each edge (i, j) by the angles α_ij, β_ij opposite to it in its
two triangles (Pinkall & Polthier 1993; Meyer et al. 2003):

    (L_c)_ij = −½ (cot α_ij + cot β_ij)   for an edge (i, j),   (L_c)_ii = −Σ_{j≠i} (L_c)_ij .

Both have the same sign convention here: a positive diagonal, rows that sum to zero, and L_c
symmetric positive semi-definite (libigl's ``cotmatrix`` is the same matrix with the opposite
sign).

Normals: :func:`face_normals` gives unit normals of the triangles, :func:`vertex_normals` the
area-weighted average at every vertex (the sum of the unnormalised face normals around it,
normalised). They are named apart from the curves' ``normal``.

Examples
--------
>>> import numpy as np
>>> from geolab.meshes.primitives import octahedron
>>> V, F = octahedron()
>>> D = differential_coordinates(V, F)
>>> np.round(D[0], 12).tolist()          # x_0 = e_x, its four neighbours average to 0
[1.0, 0.0, 0.0]
>>> M = uniform_laplacian(F, len(V))
>>> M.shape, float(abs(M @ np.ones(len(V))).max())
((6, 6), 0.0)
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..checks import MESH_RTOL, checked_faces, checked_mesh, mesh_scale
from .connectivity import _adjacency

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray
    from scipy.sparse import csr_matrix

    from ..checks import MeshTopology

__all__ = [
    "uniform_laplacian",
    "differential_coordinates",
    "cotangent_laplacian",
    "cotangent_weights",
    "face_normals",
    "vertex_normals",
]


def uniform_laplacian(
    F: ArrayLike, n_vertices: int, *, topology: MeshTopology | None = None
) -> csr_matrix:
    """The uniform Laplacian M of shape (n_vertices, n_vertices), CSR, with D = M X.

    Row i holds 1 on the diagonal and −1/n_i in the columns of the n_i neighbours of vertex i:

        (M X)_i = x_i − (1/n_i) Σ_{j ∈ N_i} x_j = d_i .

    Every row sums to zero (M maps a translation of the mesh to D = 0). M depends on F only.

    Parameters
    ----------
    F : (#F, 3) int array
        Triangles as rows of vertex indices.
    n_vertices : int
        The number of vertices #V; every vertex must belong to at least one face.
    topology : MeshTopology, optional
        F's topology from :func:`geolab.check_mesh_topology`: nothing is checked or sorted.

    Returns
    -------
    M : (n_vertices, n_vertices) scipy.sparse.csr_matrix, float64
        Sorted indices, the diagonal stored explicitly.

    Raises
    ------
    ValueError
        If F is not a valid mesh over ``n_vertices`` vertices (:func:`geolab.check_mesh`): among
        others an edge of three or more faces, a vertex of no face, a bowtie vertex or two
        neighbouring faces oriented differently, as :func:`cotangent_laplacian` refuses them.

    Examples
    --------
    >>> import numpy as np
    >>> M = uniform_laplacian(np.array([[0, 1, 2], [0, 2, 3]]), 4)
    >>> M.toarray().round(3).tolist()[0]      # vertex 0 has the three neighbours 1, 2, 3
    [1.0, -0.333, -0.333, -0.333]
    """
    from scipy.sparse import csr_matrix, diags

    t = checked_faces(F, n_vertices, topology=topology)
    n = t.n_vertices
    A = _adjacency(t)
    n_i = np.diff(A.indptr).astype(float)
    M = diags(np.ones(n), format="csr") - diags(1.0 / n_i) @ A
    M = csr_matrix(M)
    M.sort_indices()
    return M


def differential_coordinates(
    V: ArrayLike, F: ArrayLike, *, topology: MeshTopology | None = None
) -> NDArray[np.float64]:
    """The differential coordinates D = M V, shape (#V, 3): d_i = x_i − (1/n_i) Σ_{j∈N_i} x_j.

    The direction of d_i roughly follows the surface normal at x_i and its length grows with the
    curvature there (on a sphere of radius r meshed alike, |d_i| scales as 1/r relative to the
    edge length squared); on a flat region D has no normal part, and it is zero only where the
    neighbours sit evenly around x_i (elsewhere d_i is tangential).

    Parameters
    ----------
    V : (#V, 3) float array
    F : (#F, 3) int array

    Returns
    -------
    D : (#V, 3) float64 array

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.meshes.primitives import grid_patch
    >>> V, F = grid_patch(4, 4)
    >>> float(abs(differential_coordinates(V, F)[:, 2]).max())   # flat: no normal component
    0.0
    """
    V, t = checked_mesh(V, F, topology)
    return uniform_laplacian(t.F, t.n_vertices, topology=t) @ V


def _face_cross(V, F, why, name_F="F"):
    """The face cross products (P1 - P0) × (P2 - P0), (#F, 3), and their lengths (twice the
    areas); a face of zero area (relative to :data:`~geolab.checks.MESH_RTOL` of the mesh's
    size) is refused, ``why`` saying what it lacks."""
    P0 = V[F[:, 0]]
    N = np.cross(V[F[:, 1]] - P0, V[F[:, 2]] - P0)
    length = np.linalg.norm(N, axis=1)
    scale = mesh_scale(V)
    flat = length <= 2 * MESH_RTOL * scale * scale
    if np.any(flat):
        f = int(np.flatnonzero(flat)[0])
        raise ValueError(
            f"{name_F}[{f}] = {F[f].tolist()} has zero area (collinear vertices): {why}"
        )
    return N, length


def _corner_cotangents(V, F, name_F="F"):
    """cot of the angle at each corner of each face, shape (#F, 3); zero-area faces refused."""
    P0, P1, P2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    cots = np.empty(F.shape, dtype=float)
    _, doubled_area = _face_cross(V, F, "its angles' cotangents are undefined", name_F)
    for c, (A, B, C) in enumerate(((P0, P1, P2), (P1, P2, P0), (P2, P0, P1))):
        u, v = B - A, C - A
        cots[:, c] = np.einsum("ij,ij->i", u, v) / doubled_area
    return cots


def cotangent_weights(
    V: ArrayLike, F: ArrayLike, *, topology: MeshTopology | None = None
) -> csr_matrix:
    """The symmetric edge weights w_ij = ½ (cot α_ij + cot β_ij), as CSR (#V, #V), zero diagonal.

    α_ij and β_ij are the angles opposite the edge (i, j) in its two triangles (a boundary edge
    has one, and gets ½ cot α_ij). These are the weights of Sorkine & Alexa's as-rigid-as-possible
    energy, "As-Rigid-As-Possible Surface Modeling" (SGP 2007), eq. (3). A weight is negative
    where the opposite angles sum to more than π.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> W = cotangent_weights(V, np.array([[0, 1, 2]]))
    >>> np.round(W.toarray(), 12).tolist()[1]     # the right angle at 0 faces edge (1, 2)
    [0.5, 0.0, 0.0]
    """
    from scipy.sparse import csr_matrix

    V, t = checked_mesh(V, F, topology)
    F = t.F
    cots = _corner_cotangents(V, F)
    n = V.shape[0]
    # the angle at corner c faces the edge from corner c+1 to corner c+2
    i = F[:, [1, 2, 0]].reshape(-1)
    j = F[:, [2, 0, 1]].reshape(-1)
    w = 0.5 * cots.reshape(-1)
    W = csr_matrix(
        (np.concatenate([w, w]), (np.concatenate([i, j]), np.concatenate([j, i]))), shape=(n, n)
    )
    W.sum_duplicates()
    W.sort_indices()
    return W


def cotangent_laplacian(
    V: ArrayLike, F: ArrayLike, *, topology: MeshTopology | None = None
) -> csr_matrix:
    """The cotangent Laplacian L_c, CSR of shape (#V, #V), symmetric positive semi-definite.

        (L_c)_ij = −½ (cot α_ij + cot β_ij)   for an edge (i, j),
        (L_c)_ii = ½ Σ_{j ∈ N_i} (cot α_ij + cot β_ij),

    and zero elsewhere. Rows sum to zero. This is libigl's ``cotmatrix`` with the opposite sign,
    so that it shares the sign of :func:`uniform_laplacian` (positive diagonal).

    Parameters
    ----------
    V : (#V, 3) float array
    F : (#F, 3) int array
        A valid mesh (:func:`geolab.check_mesh`); faces of zero area are refused.

    Returns
    -------
    L : (#V, #V) scipy.sparse.csr_matrix, float64

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.meshes.primitives import icosphere
    >>> V, F = icosphere(1)
    >>> L = cotangent_laplacian(V, F)
    >>> bool(np.linalg.eigvalsh(L.toarray()).min() > -1e-12)
    True
    """
    return laplacian_of_weights(cotangent_weights(V, F, topology=topology))


def laplacian_of_weights(W: csr_matrix) -> csr_matrix:
    """diag(Σ_j w_ij) − W: the Laplacian of symmetric edge weights (CSR, sorted indices)."""
    from scipy.sparse import csr_matrix, diags

    L = csr_matrix(diags(np.asarray(W.sum(axis=1)).ravel()) - W)
    L.sort_indices()
    return L


def face_normals(
    V: ArrayLike, F: ArrayLike, *, topology: MeshTopology | None = None
) -> NDArray[np.float64]:
    """Unit normals of the triangles, shape (#F, 3), pointing to the side the faces run
    counter-clockwise around (outwards for a closed, consistently oriented mesh).

    n_f = (x_1 − x_0) × (x_2 − x_0) / |(x_1 − x_0) × (x_2 − x_0)|.  Zero-area faces are refused.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> face_normals(V, np.array([[0, 1, 2]])).tolist()
    [[0.0, 0.0, 1.0]]
    """
    V, t = checked_mesh(V, F, topology)
    F = t.F
    N, length = _face_cross(V, F, "it has no normal")
    return N / length[:, None]


def vertex_normals(
    V: ArrayLike, F: ArrayLike, *, topology: MeshTopology | None = None
) -> NDArray[np.float64]:
    """Area-weighted unit vertex normals, shape (#V, 3).

    n_i = Σ_{f ∋ i} A_f n_f / |Σ_{f ∋ i} A_f n_f|, with A_f n_f = ½ (x_1 − x_0) × (x_2 − x_0) the
    area-weighted normal of face f (libigl's ``per_vertex_normals`` with area weighting). A vertex
    that belongs to no face, or whose faces' normals cancel, gets the zero vector.

    Parameters
    ----------
    V : (#V, 3) float array
    F : (#F, 3) int array

    Returns
    -------
    N : (#V, 3) float64 array

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.meshes.primitives import icosphere
    >>> V, F = icosphere(2)
    >>> bool(abs(vertex_normals(V, F) - V).max() < 0.05)   # on a sphere: nearly the position
    True
    """
    V, t = checked_mesh(V, F, topology)
    F = t.F
    N_f = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    idx = F.reshape(-1)
    N = np.stack(
        [np.bincount(idx, weights=np.repeat(N_f[:, k], 3), minlength=V.shape[0]) for k in range(3)],
        axis=1,
    )
    length = np.linalg.norm(N, axis=1)
    scale = mesh_scale(V)
    ok = length > MESH_RTOL * scale * scale
    out = np.zeros_like(N)
    out[ok] = N[ok] / length[ok, None]
    return out  # type: ignore[return-value]  # numpy's stub: bincount with float weights is int
