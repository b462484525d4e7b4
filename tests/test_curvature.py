"""Discrete curvature (geolab.meshes.curvature): Meyer et al. 2003's operators.

Cross-checks: mixed areas against libigl's Voronoi mass matrix, angle defects against libigl's
``gaussian_curvature``, mean curvature against libigl's quadric-fitting ``principal_curvature``
and against the analytic H and K of a sphere, a cylinder, a saddle and a paraboloid; discrete
Gauss-Bonnet on a sphere and a torus.
"""

import numpy as np
import pytest

from geolab import (boundary_vertices, corner_angles, gaussian_curvature, grid_patch, icosphere,
                    mean_curvature, mean_curvature_normals, mixed_areas, torus)


def graph(f, n=24, size=1.0):
    """A grid of the graph z = f(x, y) over [-size/2, size/2]^2, spacing size/n."""
    V, F = grid_patch(n, n, (size, size))
    V[:, :2] -= size / 2
    V[:, 2] = f(V[:, 0], V[:, 1])
    return V, F


def cylinder(rho=0.5, n_around=48, n_up=16, height=1.0):
    """Half a cylinder of radius rho about the z axis (open, with a boundary)."""
    V, F = grid_patch(n_around, n_up, (np.pi, height))
    phi, z = V[:, 0].copy(), V[:, 1].copy()
    return np.column_stack([rho * np.cos(phi), rho * np.sin(phi), z]), F


def graph_curvatures(fx, fy, fxx, fyy, fxy):
    W2 = 1 + fx**2 + fy**2
    H = ((1 + fy**2) * fxx - 2 * fx * fy * fxy + (1 + fx**2) * fyy) / (2 * W2**1.5)
    K = (fxx * fyy - fxy**2) / W2**2
    return H, K


def test_mixed_areas_against_libigl_and_they_tile_the_surface():
    igl = pytest.importorskip("igl")
    for V, F in (icosphere(3), graph(lambda x, y: x * y, n=10), torus(16, 8)):
        A = mixed_areas(V, F)
        M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal()
        np.testing.assert_allclose(A, M, rtol=1e-10)
        total = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]),
                                     axis=1).sum()
        assert A.sum() == pytest.approx(total, rel=1e-12)


def test_angle_defect_against_libigl_and_gauss_bonnet():
    igl = pytest.importorskip("igl")
    for (V, F), chi in ((icosphere(2), 2), (torus(20, 10), 0)):
        K, A = gaussian_curvature(V, F), mixed_areas(V, F)
        np.testing.assert_allclose(K * A, igl.gaussian_curvature(V, F), atol=1e-12)
        assert K @ A == pytest.approx(2 * np.pi * chi, abs=1e-10)
    angles = corner_angles(*icosphere(1))
    np.testing.assert_allclose(angles.sum(axis=1), np.pi, rtol=1e-13)


@pytest.mark.parametrize("rho", [0.5, 2.0])
def test_sphere_and_cylinder_have_their_analytic_curvatures(rho):
    V, F = icosphere(4, radius=rho)
    np.testing.assert_allclose(mean_curvature(V, F), 1 / rho, rtol=0.01)
    np.testing.assert_allclose(gaussian_curvature(V, F), 1 / rho**2, rtol=0.02)
    Vc, Fc = cylinder(rho)
    inner = ~boundary_vertices(Fc, len(Vc))
    np.testing.assert_allclose(mean_curvature(Vc, Fc)[inner], 1 / (2 * rho), rtol=1e-3)
    np.testing.assert_allclose(gaussian_curvature(Vc, Fc)[inner], 0.0, atol=1e-9)
    # the mean-curvature normal points at the axis's outside: along the radial direction
    Hn = mean_curvature_normals(Vc, Fc)[inner]
    radial = Vc[inner] * [1, 1, 0] / rho
    np.testing.assert_allclose(Hn, radial / (2 * rho), atol=1e-3 / rho)


def test_saddle_and_paraboloid_against_the_analytic_formulas():
    for f, derivatives in (
            (lambda x, y: (x**2 - y**2) / 2, lambda x, y: (x, -y, 1.0, -1.0, 0.0)),
            (lambda x, y: (x**2 + y**2) / 2, lambda x, y: (x, y, 1.0, 1.0, 0.0))):
        V, F = graph(f, n=40)
        inner = ~boundary_vertices(F, len(V))
        H, K = graph_curvatures(*derivatives(V[:, 0], V[:, 1]))
        # graph normals point up (+z) and the grid's faces run anticlockwise seen from above
        np.testing.assert_allclose(-mean_curvature(V, F)[inner], H[inner], atol=5e-3)
        np.testing.assert_allclose(gaussian_curvature(V, F)[inner], K[inner], atol=2e-2)


def test_against_libigl_principal_curvature_on_a_sphere():
    igl = pytest.importorskip("igl")
    V, F = icosphere(4, radius=1.5)
    result = igl.principal_curvature(V, F)
    k1, k2 = np.asarray(result[2]), np.asarray(result[3])
    H_igl = (np.abs(k1) + np.abs(k2)) / 2
    H = mean_curvature(V, F)
    np.testing.assert_allclose(H, H_igl, rtol=0.04)  # libigl's quadric fit is off by up to 3 %
    assert np.max(np.abs(H - 1 / 1.5)) < np.max(np.abs(H_igl - 1 / 1.5))


def test_bad_meshes_are_refused_naming_the_argument():
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="^F"):
        mean_curvature(V, F[:, :2])
    with pytest.raises(ValueError, match="^V"):
        gaussian_curvature(V[:, :2], F)
    with pytest.raises(ValueError, match="^F"):
        mixed_areas(V, F + 100)
