"""Tessellation: grid → quads → triangles, orientation, welding into watertight meshes."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from geolab import (
    NurbsSurface,
    grid_quads,
    nurbs_cylinder,
    nurbs_sphere,
    nurbs_torus,
    quads_to_triangles,
    weld_vertices,
)


def directed_edges(F):
    return np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])


def edge_face_counts(F):
    """Each undirected edge and how many faces share it."""
    e = np.sort(directed_edges(F), axis=1)
    return np.unique(e, axis=0, return_counts=True)


def assert_consistently_oriented(F):
    """No directed edge twice, and every interior edge is traversed both ways."""
    d = directed_edges(F)
    assert len(np.unique(d, axis=0)) == len(d)
    edges, counts = edge_face_counts(F)
    assert counts.max() <= 2
    interior = {tuple(e) for e in edges[counts == 2]}
    seen = {tuple(e) for e in d.tolist()}
    for a, b in interior:
        assert (a, b) in seen and (b, a) in seen


def assert_watertight(V, F):
    _, counts = edge_face_counts(F)
    assert np.all(counts == 2)
    assert_consistently_oriented(F)
    import trimesh

    mesh = trimesh.Trimesh(V, F, process=False)
    assert mesh.is_watertight and mesh.is_winding_consistent
    return mesh


@given(st.integers(2, 12), st.integers(2, 12))
def test_grid_quads_and_triangles(nu, nv):
    Q = grid_quads(nu, nv)
    assert Q.shape == ((nu - 1) * (nv - 1), 4)
    i, j = np.divmod(Q[:, 0], nv)
    assert np.all(j < nv - 1) and np.all(i < nu - 1)
    assert np.array_equal(Q[:, 1], Q[:, 0] + nv)
    assert np.array_equal(Q[:, 2], Q[:, 0] + nv + 1)
    assert np.array_equal(Q[:, 3], Q[:, 0] + 1)
    F = quads_to_triangles(Q)
    assert F.shape == (2 * (nu - 1) * (nv - 1), 3)
    assert np.array_equal(F[0::2], Q[:, :3]) and np.array_equal(F[1::2], Q[:, [0, 2, 3]])
    assert_consistently_oriented(F)
    _edges, counts = edge_face_counts(F)
    # boundary edges of the grid: 2 (nu-1) + 2 (nv-1), each used once
    assert np.count_nonzero(counts == 1) == 2 * (nu - 1) + 2 * (nv - 1)


@given(st.integers(2, 25), st.integers(2, 25), st.integers(0, 2**31))
def test_tessellate_counts_and_orientation(nu, nv, seed):
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.arange(5.0), np.arange(6.0), indexing="ij")
    P = np.stack([x, y, rng.uniform(-0.3, 0.3, x.shape)], axis=-1)  # a height field
    S = NurbsSurface(P, rng.uniform(0.5, 2.0, x.shape), 2, 3)
    V, F, N = S.tessellate(nu, nv, normals=True)
    assert V.shape == (nu * nv, 3) and N.shape == (nu * nv, 3)
    assert F.shape == (2 * (nu - 1) * (nv - 1), 3)
    u = np.linspace(*S.domain_u, nu)
    v = np.linspace(*S.domain_v, nv)
    assert np.array_equal(V, S(u, v).reshape(-1, 3))
    assert_consistently_oriented(F)
    # every triangle faces the way the surface normal does
    face_n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    assert np.all(np.sum(face_n * N[F].mean(axis=1), axis=1) > 0)


@pytest.mark.parametrize("nu, nv", [(12, 20), (31, 17)])
def test_welded_sphere_is_watertight_and_closed(nu, nv):
    S = nurbs_sphere(1.5)
    V, F, N = S.tessellate(nu, nv, normals=True, weld=True)
    # seam column and the two pole rows merged; one sliver per pole quad dropped
    assert len(V) == (nu - 2) * (nv - 1) + 2
    assert len(F) == 2 * (nu - 1) * (nv - 1) - 2 * (nv - 1)
    mesh = assert_watertight(V, F)
    assert len(V) - len(edge_face_counts(F)[0]) + len(F) == 2  # Euler characteristic
    assert mesh.volume > 0  # outward orientation
    assert np.abs(N - V / 1.5).max() < 1e-12
    assert np.abs(np.linalg.norm(V, axis=1) - 1.5).max() < 1e-12


def test_welded_torus_is_watertight():
    V, F = nurbs_torus(2.0, 0.5).tessellate(24, 40, weld=True)
    assert len(V) == 23 * 39 and len(F) == 2 * 23 * 39
    mesh = assert_watertight(V, F)
    assert len(V) - len(edge_face_counts(F)[0]) + len(F) == 0
    assert mesh.volume > 0
    assert abs(mesh.volume - 2 * np.pi**2 * 2.0 * 0.5**2) < 0.05 * mesh.volume


def test_welded_cylinder_has_only_its_rims_as_boundary():
    V, F = nurbs_cylinder(1.0, 2.0).tessellate(5, 30, weld=True)
    assert len(V) == 5 * 29
    assert_consistently_oriented(F)
    edges, counts = edge_face_counts(F)
    rim = edges[counts == 1]
    assert len(rim) == 2 * 29
    z = V[rim][..., 2]
    assert np.all((z == 0) | (np.abs(z - 2.0) < 1e-15))


def test_weld_vertices_merges_chains_and_keeps_order():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1e-12, 0], [1, 2e-12, 0], [2, 2, 0]])
    F = np.array([[0, 1, 2], [3, 5, 2], [4, 3, 5]])
    V2, F2, index = weld_vertices(V, F, tol=1.5e-12, return_index=True)
    assert index.tolist() == [0, 1, 2, 1, 1, 3]
    assert np.array_equal(V2, V[[0, 1, 2, 5]])
    assert F2.tolist() == [[0, 1, 2], [1, 3, 2]]  # the third face collapsed
    V3, F3 = weld_vertices(V, F, tol=0.0)
    assert len(V3) == len(V) and np.array_equal(F3, F)


def test_bad_input():
    with pytest.raises(ValueError, match="^nu"):
        grid_quads(1, 5)
    with pytest.raises(ValueError, match="^nv"):
        grid_quads(3, 2.5)
    with pytest.raises(ValueError, match="^Q"):
        quads_to_triangles([[0, 1, 2]])
    with pytest.raises(ValueError, match="^Q"):
        quads_to_triangles([[0.0, 1.0, 2.0, 3.0]])
    with pytest.raises(ValueError, match="^Q"):
        quads_to_triangles([[0, -1, 2, 3]])
    V = np.eye(3)
    with pytest.raises(ValueError, match="^F"):
        weld_vertices(V, [[0, 1, 3]])
    with pytest.raises(ValueError, match="^V"):
        weld_vertices(V[:, :2], [[0, 1, 2]])
    with pytest.raises(ValueError, match="^tol"):
        weld_vertices(V, [[0, 1, 2]], tol=-1)
    with pytest.raises(ValueError, match="^nu"):
        nurbs_sphere().tessellate(1, 10)
