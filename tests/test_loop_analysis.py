"""Tests of geolab.meshes.loop_analysis: the local matrix, its eigenvalues and the masks.

The local matrices are read off geolab.loop_matrix; the tests compare them with the stencils
written out by hand, their spectra with the closed forms of Loop (1987) and Stam (1998), and
the limit normals with the normals of a deeply subdivided mesh (area-weighted, geolab's
vertex_normals) and with trimesh's vertex normals where it is installed.
"""

import numpy as np
import pytest

import geolab
from geolab import (extraordinary_patch, icosahedron, loop_beta, loop_eigenvalues,
                    loop_limit_mask, loop_limit_normals, loop_limit_positions,
                    loop_limit_tangents, loop_local_matrix, loop_subdivide, loop_tangent_masks,
                    octahedron, vertex_normals)

VALENCES = range(3, 13)


def one_ring_by_hand(n, beta):
    """The one-ring matrix written out from the lesson's stencils, centre first."""
    A = np.zeros((n + 1, n + 1))
    A[0, 0], A[0, 1:] = 1 - n * beta, beta
    for j in range(n):
        A[1 + j, 0] = A[1 + j, 1 + j] = 3 / 8
        A[1 + j, 1 + (j - 1) % n] += 1 / 8
        A[1 + j, 1 + (j + 1) % n] += 1 / 8
    return A


@pytest.mark.parametrize("rule", ["warren", "loop"])
@pytest.mark.parametrize("n", VALENCES)
def test_one_ring_matrix_is_the_stencils(n, rule):
    A = loop_local_matrix(n, rule=rule)
    assert np.abs(A - one_ring_by_hand(n, loop_beta(n, rule=rule))).max() < 1e-15


@pytest.mark.parametrize("rule", ["warren", "loop"])
@pytest.mark.parametrize("n", VALENCES)
def test_one_ring_spectrum_closed_form(n, rule):
    beta = loop_beta(n, rule=rule)
    k = np.arange(1, n)
    expected = np.sort(np.concatenate([[1.0, 5 / 8 - n * beta],
                                       3 / 8 + np.cos(2 * np.pi * k / n) / 4]))[::-1]
    assert np.abs(loop_eigenvalues(n, rule=rule) - expected).max() < 1e-12


@pytest.mark.parametrize("n", VALENCES)
def test_loops_beta_makes_the_cup_eigenvalue_lambda1_squared(n):
    lam1 = 3 / 8 + np.cos(2 * np.pi / n) / 4
    assert abs(5 / 8 - n * loop_beta(n, rule="loop") - lam1**2) < 1e-15


@pytest.mark.parametrize("rule", ["warren", "loop"])
@pytest.mark.parametrize("n", [3, 4, 5, 7, 10])
def test_two_ring_keeps_one_ring_spectrum_plus_eighths_and_sixteenths(n, rule):
    # the two-ring adds n eigenvalues 1/8 and n eigenvalues 1/16 (Stam 1998) to the one-ring's
    one = loop_eigenvalues(n, rings=1, rule=rule)
    two = loop_eigenvalues(n, rings=2, rule=rule)
    assert len(two) == 3 * n + 1
    expected = np.sort(np.concatenate([one, np.full(n, 1 / 8), np.full(n, 1 / 16)]))[::-1]
    assert np.abs(two - expected).max() < 1e-10
    assert 1 > two[1] == pytest.approx(two[2]) and two[2] > two[3] + 1e-9   # C1 condition


def test_regular_two_ring_reproduces_quadratics():
    # eigenvalues 1, 1/2, 1/2, 1/4, 1/4, 1/4 with eigenvectors in span{1, x, y, x^2, xy, y^2}
    A, X = loop_local_matrix(6, rings=2, return_points=True)
    x, y = X.T
    basis = np.stack([np.ones_like(x), x, y, x * x, x * y, y * y], axis=1)
    values, vectors = np.linalg.eig(A)
    top = np.argsort(-values.real)[:6]
    assert np.abs(values.real[top] - [1, .5, .5, .25, .25, .25]).max() < 1e-12
    coef, *_ = np.linalg.lstsq(basis, vectors[:, top].real, rcond=None)
    assert np.abs(basis @ coef - vectors[:, top].real).max() < 1e-12


@pytest.mark.parametrize("rule", ["warren", "loop"])
@pytest.mark.parametrize("n", VALENCES)
def test_limit_mask_is_gamma_and_a_left_eigenvector(n, rule):
    mask = loop_limit_mask(n, rule=rule)
    gamma = 1 / (n + 3 / (8 * loop_beta(n, rule=rule)))
    assert np.abs(mask - np.r_[1 - n * gamma, np.full(n, gamma)]).max() < 1e-13
    A = loop_local_matrix(n, rule=rule)
    assert np.abs(mask @ A - mask).max() < 1e-14
    # and it is what loop_limit_positions does at the centre of the patch
    V, F, ring = extraordinary_patch(n, rings=2)
    V = V + np.random.default_rng(n).normal(size=V.shape) * 0.1
    ring1 = np.flatnonzero(ring == 1)
    assert np.abs(mask @ V[np.r_[0, ring1]] - loop_limit_positions(V, F, rule=rule)[0]).max() < 1e-13


@pytest.mark.parametrize("n", VALENCES)
def test_tangent_masks_are_left_eigenvectors_of_lambda1(n):
    lam1 = 3 / 8 + np.cos(2 * np.pi / n) / 4
    for rule in ("warren", "loop"):
        A = loop_local_matrix(n, rule=rule)
        T = loop_tangent_masks(n)
        assert np.abs(T @ A - lam1 * T).max() < 1e-14


def test_limit_normals_match_deeply_subdivided_normals():
    # valence 5 (at valence 4 the area-weighted normal happens to equal t1 x t2 exactly)
    V, F = icosahedron()
    V = V * np.array([1.0, 1.3, 0.8]) + 0.05 * np.random.default_rng(1).normal(size=V.shape)
    N = loop_limit_normals(V, F)
    angles = []
    for steps in (2, 4, 6):
        V_l, F_l = loop_subdivide(V, F, steps=steps)
        cos = np.sum(vertex_normals(V_l, F_l)[: len(V)] * N, axis=1)
        angles.append(np.degrees(np.arccos(np.clip(cos, -1, 1))).max())
    assert angles[-1] < 0.05 and angles[0] > angles[1] > angles[2]


def test_limit_normals_against_trimesh_on_fine_mesh():
    trimesh = pytest.importorskip("trimesh")
    V, F = icosahedron()
    V = V * np.array([1.0, 0.7, 1.2])
    V6, F6 = loop_subdivide(V, F, steps=6)
    ref = trimesh.Trimesh(V6, F6, process=False).vertex_normals[: len(V)]
    cos = np.sum(ref * loop_limit_normals(V, F), axis=1)
    assert np.degrees(np.arccos(np.clip(cos, -1, 1))).max() < 0.1


def test_tangents_are_tangent_to_the_limit_surface():
    # the limit point of a neighbour-level vertex moves along t1, t2 to first order: the
    # difference of limit points at level 8 near vertex 0 lies in the plane of t1, t2
    V, F = icosahedron()
    V = V * np.array([1.0, 0.7, 1.2])
    t1, t2 = loop_limit_tangents(V, F)
    normal = np.cross(t1[0], t2[0])
    normal /= np.linalg.norm(normal)
    V7, F7 = loop_subdivide(V, F, steps=7)
    L = loop_limit_positions(V7, F7)
    ring = geolab.adjacency_matrix(F7, len(V7))[0].indices
    chords = L[ring] - L[0]
    ratio = np.abs(chords @ normal) / np.linalg.norm(chords, axis=1)
    assert ratio.max() < 0.02


@pytest.mark.parametrize("call, name", [
    (lambda: loop_local_matrix(2), "n"),
    (lambda: loop_local_matrix(4, rings=0), "rings"),
    (lambda: loop_local_matrix(4, rule="catmull"), "rule"),
    (lambda: extraordinary_patch(2.5), "n"),
    (lambda: loop_tangent_masks(True), "n"),
    (lambda: loop_limit_normals(*extraordinary_patch(5, 2)[:2]), "F"),
])
def test_bad_input_names_the_argument(call, name):
    with pytest.raises(ValueError, match=name):
        call()
