"""Meshes made from scratch: the Platonic solids, an icosphere, a flat grid patch, a torus.

Each function returns ``(V, F)``: ``V`` of shape (#V, 3) float64 and ``F`` of shape (#F, 3)
int64, faces counter-clockwise seen from outside (their normals point out of a closed mesh).
They are the test meshes of the subdivision and editing lessons; real meshes shipped with
pyvista are loaded by :func:`geolab.viz.scene.load_example_mesh`.

Examples
--------
>>> V, F = icosphere(2)
>>> V.shape, F.shape
((162, 3), (320, 3))
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..checks import as_float_array, as_int
from ..checks import as_positive as _positive

if TYPE_CHECKING:
    from numpy.typing import NDArray

__all__ = ["tetrahedron", "octahedron", "icosahedron", "icosphere", "grid_patch", "torus"]


def tetrahedron() -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The regular tetrahedron inscribed in the unit sphere: 4 vertices, 4 faces, valence 3.

    Examples
    --------
    >>> V, F = tetrahedron()
    >>> np.allclose(np.linalg.norm(V, axis=1), 1.0)
    True
    """
    V = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float) / np.sqrt(3)
    F = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], dtype=np.int64)
    return V, F


def octahedron() -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The regular octahedron with vertices ±e_x, ±e_y, ±e_z: 6 vertices, 8 faces, valence 4."""
    V = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
                 dtype=float)
    F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                  [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]], dtype=np.int64)
    return V, F


def icosahedron() -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The regular icosahedron inscribed in the unit sphere: 12 vertices, 20 faces, valence 5.

    Its vertices are the cyclic permutations of (0, ±1, ±φ), φ = (1 + √5)/2, scaled to unit
    length.
    """
    phi = (1.0 + np.sqrt(5.0)) / 2.0
    V = np.array([[-1, phi, 0], [1, phi, 0], [-1, -phi, 0], [1, -phi, 0],
                  [0, -1, phi], [0, 1, phi], [0, -1, -phi], [0, 1, -phi],
                  [phi, 0, -1], [phi, 0, 1], [-phi, 0, -1], [-phi, 0, 1]], dtype=float)
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    F = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
                  [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
                  [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
                  [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    return V, F


def _midpoint_split(V, F):
    """One 1-to-4 split: a new vertex at the middle of every edge, appended after the old ones."""
    from ..checks.topology import sort_edges
    from .connectivity import _split_faces

    t = sort_edges(F, V.shape[0])   # the icosahedron's splits are valid meshes by construction
    V1 = np.concatenate([V, 0.5 * (V[t.E[:, 0]] + V[t.E[:, 1]])])
    return V1, _split_faces(F, t.face_edges, V.shape[0])


def icosphere(n: int = 2, radius: float = 1.0) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The icosahedron split ``n`` times 1-to-4, every vertex pushed onto the sphere.

    It has 20·4^n faces, 10·4^n + 2 vertices and 30·4^n edges; its 12 original vertices keep
    valence 5, all others have valence 6.

    Parameters
    ----------
    n : int, >= 0
        The number of splits.
    radius : float, > 0

    Examples
    --------
    >>> V, F = icosphere(1)
    >>> len(V), len(F)
    (42, 80)
    """
    n = as_int(n, "n", minimum=0)
    radius = _positive(radius, "radius")
    V, F = icosahedron()
    for _ in range(n):  # a handful of levels, each one vectorised
        V, F = _midpoint_split(V, F)
        V /= np.linalg.norm(V, axis=1, keepdims=True)
    return radius * V, F


def grid_patch(nx: int = 8, ny: int = 8, size: tuple[float, float] = (1.0, 1.0)
              ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """A flat rectangular patch in the plane z = 0, split into 2·nx·ny triangles.

    Vertex ``r * (nx + 1) + s`` sits at ``(s / nx · size[0], r / ny · size[1], 0)``; every square
    is cut along the same diagonal, so interior vertices have valence 6 and the patch has one
    boundary loop. Faces face +z.

    Examples
    --------
    >>> V, F = grid_patch(2, 1)
    >>> V.shape, F.shape
    ((6, 3), (4, 3))
    """
    nx = as_int(nx, "nx", minimum=1)
    ny = as_int(ny, "ny", minimum=1)
    sx, sy = (_positive(s, "size") for s in as_float_array(size, "size", ndim=1))
    xs = np.linspace(0.0, sx, nx + 1)
    ys = np.linspace(0.0, sy, ny + 1)
    X, Y = np.meshgrid(xs, ys)
    V = np.stack([X.ravel(), Y.ravel(), np.zeros(X.size)], axis=1)
    r, s = np.meshgrid(np.arange(ny), np.arange(nx), indexing="ij")
    v00 = (r * (nx + 1) + s).ravel()
    v01, v10 = v00 + 1, v00 + nx + 1
    v11 = v10 + 1
    F = np.concatenate([np.stack([v00, v01, v11], axis=1), np.stack([v00, v11, v10], axis=1)])
    return V, F.astype(np.int64)


def torus(R: float = 1.0, r: float = 0.35, nu: int = 32, nv: int = 16
         ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """A torus about the z axis, tube radius ``r`` around a circle of radius ``R``.

    Vertex ``a * nv + b`` sits at angle 2πa/nu around the axis and 2πb/nv around the tube:
    ((R + r cos θ_b) cos φ_a, (R + r cos θ_b) sin φ_a, r sin θ_b). 2·nu·nv faces, every vertex of
    valence 6, Euler characteristic 0.
    """
    R = _positive(R, "R")
    r = _positive(r, "r")
    if not r < R:
        raise ValueError(f"r must be smaller than R for a torus without self-intersection, "
                         f"got r={r}, R={R}")
    nu = as_int(nu, "nu", minimum=3)
    nv = as_int(nv, "nv", minimum=3)
    phi = 2 * np.pi * np.arange(nu) / nu
    theta = 2 * np.pi * np.arange(nv) / nv
    P, T = np.meshgrid(phi, theta, indexing="ij")
    ring = R + r * np.cos(T)
    V = np.stack([ring * np.cos(P), ring * np.sin(P), r * np.sin(T)], axis=-1).reshape(-1, 3)
    a, b = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a1, b1 = (a + 1) % nu, (b + 1) % nv
    v00, v10, v01, v11 = a * nv + b, a1 * nv + b, a * nv + b1, a1 * nv + b1
    F = np.concatenate([np.stack([v00, v10, v11], axis=-1).reshape(-1, 3),
                        np.stack([v00, v11, v01], axis=-1).reshape(-1, 3)])
    return V, F.astype(np.int64)


__all__ += ["bar"]


def bar(size: tuple[float, float, float] = (1.0, 1.0, 4.0), n: tuple[int, int, int] = (2, 2, 8)
       ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """A closed box centred at the origin, its six sides split into grids of triangles.

    The box spans ``[-size[i]/2, size[i]/2]`` along axis i and is cut into ``n[i]`` equal steps
    along it: the lattice points of an (n_x+1) × (n_y+1) × (n_z+1) grid that lie on the box's
    surface are the vertices (numbered in lattice order, x slowest), and each side's squares
    are cut into two triangles, counter-clockwise seen from outside. With the default size it is
    a bar along z, the test body of the procedural deformations (lesson 10): many steps along
    the axis let it bend and twist smoothly. It is closed, of genus 0 (Euler characteristic 2),
    with 4·(n_x n_y + n_y n_z + n_z n_x) faces.

    Parameters
    ----------
    size : (float, float, float), each > 0
        The edge lengths along x, y, z.
    n : (int, int, int), each >= 1
        The number of steps along x, y, z.

    Examples
    --------
    >>> V, F = bar(size=(1.0, 1.0, 4.0), n=(1, 1, 4))
    >>> V.shape, F.shape
    ((20, 3), (36, 3))
    >>> V.min(axis=0).tolist(), V.max(axis=0).tolist()
    ([-0.5, -0.5, -2.0], [0.5, 0.5, 2.0])
    """
    sizes = as_float_array(size, "size", ndim=1)
    if sizes.shape != (3,):
        raise ValueError(f"size must be three edge lengths (x, y, z), got shape {sizes.shape}")
    sizes = np.array([_positive(s, "size") for s in sizes])
    counts = np.asarray(n)
    if counts.shape != (3,):
        raise ValueError(f"n must be three step counts (x, y, z), got {n!r}")
    counts = np.array([as_int(m, "n", minimum=1) for m in counts])
    shape = tuple(counts + 1)
    lattice = np.arange(np.prod(shape)).reshape(shape)
    quads = []
    for f in range(3):
        g, h = (f + 1) % 3, (f + 2) % 3  # e_g x e_h = e_f
        side = np.moveaxis(lattice, (f, g, h), (0, 1, 2))  # side[i_f, i_g, i_h]
        for end, outward in ((0, False), (-1, True)):
            grid = side[end]
            q = np.stack([grid[:-1, :-1], grid[1:, :-1], grid[1:, 1:], grid[:-1, 1:]],
                         axis=-1).reshape(-1, 4)
            quads.append(q if outward else q[:, ::-1])
    Q = np.concatenate(quads)
    T = np.concatenate([Q[:, [0, 1, 2]], Q[:, [0, 2, 3]]])
    used, F = np.unique(T, return_inverse=True)
    ijk = np.stack(np.unravel_index(used, shape), axis=1)
    V = (ijk / counts - 0.5) * sizes
    return V.astype(np.float64), F.reshape(-1, 3).astype(np.int64)
