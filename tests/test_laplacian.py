"""Differential coordinates, the uniform and cotangent Laplacians, face and vertex normals.

D = M X is checked against a direct loop over the one-rings written here from the definition;
the cotangent Laplacian and the normals against libigl (an independent implementation).
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import geolab
import geolab.meshes.laplacian as gl
from geolab.meshes.primitives import grid_patch, icosphere, octahedron, tetrahedron, torus

MESHES = {
    "tetrahedron": tetrahedron,
    "octahedron": octahedron,
    "icosphere2": lambda: icosphere(2),
    "grid": lambda: grid_patch(6, 4),
    "torus": lambda: torus(1.0, 0.3, 12, 8),
}


def jittered(V, seed, amount=0.02):
    rng = np.random.default_rng(seed)
    return V + amount * rng.standard_normal(V.shape)


def direct_differential_coordinates(V, F):
    """d_i = x_i − mean of the neighbours, with the neighbours collected as Python sets."""
    neighbours = [set() for _ in range(len(V))]
    for a, b, c in F.tolist():
        neighbours[a] |= {b, c}
        neighbours[b] |= {a, c}
        neighbours[c] |= {a, b}
    return np.array([V[i] - V[sorted(N)].mean(axis=0) for i, N in enumerate(neighbours)])


@pytest.mark.parametrize("name", sorted(MESHES))
def test_D_equals_M_X_against_the_definition(name):
    V, F = MESHES[name]()
    V = jittered(V, 1)
    M = gl.uniform_laplacian(F, len(V))
    assert M.format == "csr" and M.shape == (len(V), len(V))
    expected = direct_differential_coordinates(V, F)
    got = M @ V
    err = abs(got - expected).max()
    assert err < 1e-13, f"{name}: M X differs from the direct sum by {err:.2e}"
    err = abs(gl.differential_coordinates(V, F) - expected).max()
    assert err < 1e-13, f"{name}: differential_coordinates differs by {err:.2e}"


def test_M_rows_sum_to_zero_and_the_diagonal_is_one():
    V, F = icosphere(2)
    M = gl.uniform_laplacian(F, len(V))
    assert abs(M @ np.ones(len(V))).max() < 1e-14
    assert np.allclose(M.diagonal(), 1.0)


def test_the_interior_of_a_flat_regular_grid_has_D_zero():
    V, F = grid_patch(7, 5, size=(2.0, 1.5))
    D = gl.differential_coordinates(V, F)
    interior = ~geolab.boundary_vertices(F, len(V))
    # grid_patch splits each quad with one diagonal: interior vertices have 6 neighbours in
    # symmetric pairs, so their average is the vertex itself
    assert interior.sum() == 6 * 4
    err = abs(D[interior]).max()
    assert err < 1e-14, f"interior D of a flat grid should vanish, got max |d_i| = {err:.2e}"
    assert abs(D[~interior]).max() > 1e-3, "boundary vertices of a grid have d_i != 0"


def test_D_on_spheres_points_along_the_normal_and_scales_with_the_radius():
    V, F = icosphere(3)
    D1 = gl.differential_coordinates(V, F)
    D2 = gl.differential_coordinates(2.0 * V, F)
    assert np.allclose(D2, 2.0 * D1, atol=1e-14)  # linear in X
    cos = np.einsum("ij,ij->i", D1, V) / np.linalg.norm(D1, axis=1)
    assert cos.max() > 0.99 and np.all(cos > 0), "d_i points outwards along x_i on a sphere"


@given(
    seed=st.integers(0, 2**31 - 1),
    shift=st.lists(st.floats(-10, 10), min_size=3, max_size=3),
    angle=st.floats(-np.pi, np.pi),
    s=st.floats(0.1, 10),
)
def test_D_under_translation_rotation_and_scaling(seed, shift, angle, s):
    V, F = icosphere(1)
    V = jittered(V, seed)
    D = gl.differential_coordinates(V, F)
    c, si = np.cos(angle), np.sin(angle)
    R = np.array([[c, -si, 0], [si, c, 0], [0, 0, 1]])
    assert np.allclose(gl.differential_coordinates(V + np.array(shift), F), D, atol=1e-12)
    assert np.allclose(gl.differential_coordinates(V @ R.T, F), D @ R.T, atol=1e-12)
    assert np.allclose(gl.differential_coordinates(s * V, F), s * D, atol=1e-12)


@pytest.mark.parametrize("name", sorted(MESHES))
def test_cotangent_laplacian_is_minus_libigl_cotmatrix(name, igl):
    V, F = MESHES[name]()
    V = jittered(V, 2)
    L = gl.cotangent_laplacian(V, F)
    assert L.format == "csr" and L.shape == (len(V), len(V))
    ref = igl.cotmatrix(V, F)
    err = abs(L + ref).max()
    assert err < 1e-12, f"{name}: L_c differs from -igl.cotmatrix by {err:.2e}"


def test_cotangent_laplacian_is_symmetric_psd_with_zero_row_sums():
    V, F = torus(1.0, 0.3, 10, 6)
    V = jittered(V, 3)
    L = gl.cotangent_laplacian(V, F).toarray()
    assert np.allclose(L, L.T, atol=1e-14)
    assert abs(L.sum(axis=1)).max() < 1e-12
    assert np.all(np.diag(L) > 0)
    assert np.linalg.eigvalsh(L).min() > -1e-10


@pytest.mark.parametrize("name", sorted(MESHES))
def test_normals_against_libigl(name, igl):
    V, F = MESHES[name]()
    V = jittered(V, 4)
    err = abs(gl.face_normals(V, F) - igl.per_face_normals(V, F, np.zeros(3))).max()
    assert err < 1e-12, f"{name}: face normals differ from libigl's by {err:.2e}"
    ref = igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA)
    err = abs(gl.vertex_normals(V, F) - ref).max()
    assert err < 1e-12, f"{name}: area-weighted vertex normals differ from libigl's by {err:.2e}"


def test_vertex_normals_of_a_sphere_point_outwards():
    V, F = icosphere(3)
    N = gl.vertex_normals(V, F)
    assert np.allclose(np.linalg.norm(N, axis=1), 1.0)
    assert np.einsum("ij,ij->i", N, V).min() > 0.999


def test_bad_input_is_refused_with_the_argument_named():
    V, F = octahedron()
    assert gl.uniform_laplacian(F, 6).shape == (6, 6)  # valid input works
    with pytest.raises(ValueError, match="vertex 6 belongs to no face"):
        gl.uniform_laplacian(F, 7)
    with pytest.raises(ValueError, match="missing vertex"):
        gl.uniform_laplacian(F, 5)
    with pytest.raises(ValueError, match="n_vertices"):
        gl.uniform_laplacian(F, 6.0)
    with pytest.raises(ValueError, match="F must be triangles"):
        gl.uniform_laplacian(F[:, :2], 6)
    with pytest.raises(ValueError, match="V must"):
        gl.differential_coordinates(V[:, :2], F)
    bad = V.copy()
    bad[0] = np.nan
    with pytest.raises(ValueError, match="V"):
        gl.cotangent_laplacian(bad, F)
    flat = V.copy()
    flat[0] = 0.5 * (flat[2] + flat[4])  # vertices 0, 2, 4 collinear: face (0, 2, 4) is flat
    with pytest.raises(ValueError, match="zero area"):
        gl.cotangent_laplacian(flat, F)
    with pytest.raises(ValueError, match="zero area"):
        gl.face_normals(flat, F)


def test_public_names():
    # (their doctests run once, in tests/test_doctests.py)
    for name in gl.__all__:
        assert getattr(geolab, name) is getattr(gl, name)


@pytest.mark.parametrize("build", ["uniform_laplacian", "differential_coordinates"])
def test_uniform_laplacian_refuses_a_non_manifold_edge(build):
    # edge (0, 1) shared by three faces: bad input by the course's rules (as for the cotangent one)
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]])
    with pytest.raises(ValueError, match=r"^F has a non-manifold edge \(0, 1\)"):
        if build == "uniform_laplacian":
            geolab.uniform_laplacian(F, len(V))
        else:
            geolab.differential_coordinates(V, F)


def test_face_cross_is_twice_the_heron_area_and_names_the_flat_face():
    # the one zero-area check shared by cotangent_laplacian and face_normals
    from geolab.meshes.laplacian import _face_cross

    rng = np.random.default_rng(7)
    V = rng.normal(size=(5, 3))
    F = np.array([[0, 1, 2], [1, 3, 4], [4, 2, 0]])
    N, length = _face_cross(V, F, "why")
    a, b, c = (np.linalg.norm(V[F[:, i]] - V[F[:, (i + 1) % 3]], axis=1) for i in range(3))
    s = (a + b + c) / 2
    heron = np.sqrt(s * (s - a) * (s - b) * (s - c))
    np.testing.assert_allclose(length, 2 * heron, rtol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", N, V[F[:, 1]] - V[F[:, 0]]), 0, atol=1e-12)
    V[3] = 0.5 * (V[1] + V[4])  # face 1 flat
    with pytest.raises(ValueError, match=r"^G\[1\] = \[1, 3, 4\] has zero area .*: the reason$"):
        _face_cross(V, F, "the reason", "G")
