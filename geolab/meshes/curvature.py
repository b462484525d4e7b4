r"""Discrete mean and Gaussian curvature of a triangle mesh (lesson 8).

The operators of M. Meyer, M. Desbrun, P. Schröder and A. H. Barr, "Discrete
differential-geometry operators for triangulated 2-manifolds", in *Visualization and
Mathematics III* (2003), 35–57:

* the **mixed area** A_i of a vertex: its Voronoi cell inside each non-obtuse triangle around
  it, and a half or a quarter of an obtuse triangle (so that the A_i tile the surface);
* the **mean-curvature normal** :math:`H_i \nu_i \approx (L_c X)_i / (2 A_i)`, with L_c the
  cotangent Laplacian of :func:`geolab.cotangent_laplacian` (positive semi-definite, so that
  (L_c X)_i points outwards on a sphere): the cotangent Laplacian is the gradient of the
  surface's area, and the area gradient of a smooth surface is 2 H ν per unit area;
* the **Gaussian curvature** from the angle defect, :math:`K_i = (2\pi - \sum \theta_i) / A_i`
  (Gauss–Bonnet over the vertex's cell).

Signs: H = (κ₁ + κ₂)/2 is positive where the surface bends away from its outward normal (a
sphere of radius ρ with outward normals has H = 1/ρ, K = 1/ρ²); a saddle has K < 0.

The values are meaningful at interior vertices. At a boundary vertex the angle defect is
taken against π (the turning of the boundary, not a curvature), and the mean-curvature normal
holds the boundary's pull; mask them with :func:`geolab.boundary_vertices`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..checks import check_mesh
from .connectivity import boundary_vertices
from .laplacian import cotangent_laplacian, vertex_normals

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["corner_angles", "mixed_areas", "mean_curvature_normals", "mean_curvature",
           "gaussian_curvature"]


def corner_angles(V: ArrayLike, F: ArrayLike) -> NDArray[np.float64]:
    r"""The angle at each corner of each triangle, shape (#F, 3), in radians.

    ``corner_angles(V, F)[f, c]`` is the angle of triangle f at its vertex ``F[f, c]``,
    computed as atan2(|u × v|, u · v) (accurate for tiny and for nearly straight angles).

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> np.round(np.degrees(corner_angles(V, [[0, 1, 2]])), 9).tolist()
    [[90.0, 45.0, 45.0]]
    """
    V, F = check_mesh(V, F)
    return _angles(V, F)


def _angles(V, F):
    angles = np.empty(F.shape)
    for c in range(3):
        u = V[F[:, (c + 1) % 3]] - V[F[:, c]]
        v = V[F[:, (c + 2) % 3]] - V[F[:, c]]
        angles[:, c] = np.arctan2(np.linalg.norm(np.cross(u, v), axis=1),
                                  np.einsum("ij,ij->i", u, v))
    return angles


def mixed_areas(V: ArrayLike, F: ArrayLike) -> NDArray[np.float64]:
    r"""Meyer et al.'s mixed area A_i of every vertex, shape (#V,); they sum to the mesh's area.

    In a triangle with no obtuse angle a vertex P gets its Voronoi part,
    :math:`\tfrac18 (|PR|^2 \cot Q + |PQ|^2 \cot R)`; in an obtuse triangle the obtuse
    corner gets half the triangle's area and the two others a quarter each (Meyer et al. 2003,
    section 3.3, fig. 4).

    Examples
    --------
    >>> from geolab.meshes.primitives import icosphere
    >>> V, F = icosphere(3)
    >>> round(float(mixed_areas(V, F).sum()), 6)   # a little less than 4 pi = 12.566371
    12.506493
    """
    V, F = check_mesh(V, F)
    return _mixed_areas(V, F, _angles(V, F))


def _mixed_areas(V, F, angles):
    P = V[F]                                                   # (#F, 3 corners, 3)
    area = 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    # squared length of the edge opposite each corner c (from c+1 to c+2)
    opposite = np.stack([np.sum((P[:, (c + 2) % 3] - P[:, (c + 1) % 3]) ** 2, axis=1)
                         for c in range(3)], axis=1)
    cot = 1.0 / np.tan(angles)
    # Voronoi part of corner c: (|e_{c+1}|^2 cot(angle c+1) + |e_{c+2}|^2 cot(angle c+2)) / 8,
    # where e_k is the edge opposite corner k (both edges meet at corner c)
    voronoi = np.stack([(opposite[:, (c + 1) % 3] * cot[:, (c + 1) % 3]
                         + opposite[:, (c + 2) % 3] * cot[:, (c + 2) % 3]) / 8.0
                        for c in range(3)], axis=1)
    obtuse = angles > np.pi / 2
    any_obtuse = obtuse.any(axis=1)
    part = np.where(any_obtuse[:, None], np.where(obtuse, 0.5, 0.25) * area[:, None], voronoi)
    return np.bincount(F.ravel(), part.ravel(), minlength=len(V))


def mean_curvature_normals(V: ArrayLike, F: ArrayLike) -> NDArray[np.float64]:
    r"""The discrete mean-curvature normal H_i ν_i = (L_c X)_i / (2 A_i), shape (#V, 3).

    (L_c X)_i is the gradient of the mesh's total area with respect to x_i (Pinkall and
    Polthier 1993; Desbrun et al. 1999). On a smooth surface, pushing a patch of area A_i
    along its normal changes the area at the rate 2 H A_i, so (L_c X)_i ≈ 2 A_i H_i ν_i, and
    dividing by 2 A_i gives H ν (Meyer et al. 2003, eq. 8). On a mesh the vector is
    parallel to ν only in the limit of fine meshes.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.meshes.primitives import icosphere
    >>> V, F = icosphere(4, radius=2.0)
    >>> Hn = mean_curvature_normals(V, F)
    >>> bool(np.allclose(np.linalg.norm(Hn, axis=1), 0.5, rtol=0.01))   # H = 1/rho
    True
    """
    V, F = check_mesh(V, F)
    A = _mixed_areas(V, F, _angles(V, F))
    return (cotangent_laplacian(V, F) @ V) / (2.0 * A[:, None])


def mean_curvature(V: ArrayLike, F: ArrayLike) -> NDArray[np.float64]:
    r"""The discrete mean curvature H_i = ±|H_i ν_i|, shape (#V,), signed by the vertex normal.

    Positive where (L_c X)_i points along the outward (area-weighted) vertex normal, as on a
    sphere (H = 1/ρ); zero on a plane and at the saddle point of z = (x² − y²)/2.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.meshes.primitives import icosphere
    >>> V, F = icosphere(4)
    >>> bool(np.allclose(mean_curvature(V, F), 1.0, rtol=0.01))
    True
    """
    V, F = check_mesh(V, F)
    Hn = mean_curvature_normals(V, F)
    sign = np.sign(np.einsum("ij,ij->i", Hn, vertex_normals(V, F)))
    return sign * np.linalg.norm(Hn, axis=1)


def gaussian_curvature(V: ArrayLike, F: ArrayLike) -> NDArray[np.float64]:
    r"""The discrete Gaussian curvature K_i = (2π − Σ θ) / A_i, shape (#V,) (the angle defect).

    Σ θ is the sum of the angles at vertex i of its triangles and A_i its mixed area. At a
    boundary vertex the defect is π − Σ θ (see the module's note). Over a closed mesh
    Σ_i K_i A_i = 2π χ exactly (discrete Gauss–Bonnet).

    Examples
    --------
    >>> import numpy as np
    >>> from geolab.meshes.primitives import icosphere
    >>> V, F = icosphere(2)
    >>> K, A = gaussian_curvature(V, F), mixed_areas(V, F)
    >>> round(float(K @ A / (2 * np.pi)), 12)    # the Euler characteristic of a sphere
    2.0
    """
    V, F = check_mesh(V, F)
    angles = _angles(V, F)
    total = np.bincount(F.ravel(), angles.ravel(), minlength=len(V))
    full = np.where(boundary_vertices(F, len(V)), np.pi, 2.0 * np.pi)
    return (full - total) / _mixed_areas(V, F, angles)
