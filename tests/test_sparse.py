"""The editor's sparse factorisation (geolab.meshes._sparse): both fill-reducing orderings.

Solutions are checked against scipy's ``spsolve`` (SuperLU with COLAMD: a different ordering and
pivoting, so an independent solve) and by their residual; nested dissection must leave less fill
than minimum degree on a mesh system, since that is the reason it is used.
"""

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.linalg import spsolve

import geolab.meshes._sparse as sparse_mod
from geolab import LaplacianEditor, select_sphere, torus, uniform_laplacian
from geolab.meshes._sparse import ND_MIN_SIZE, SPDFactor, nested_dissection_available

needs_metis = pytest.mark.skipif(
    not nested_dissection_available(), reason="pymetis (geolab[fast]) is not installed"
)


def editor_system(nu, nv, seed=0):
    """Q = Mᵀ M + diag(s): the linear editor's matrix on a torus, 40 random soft handles."""
    V, F = torus(1.0, 0.35, nu, nv)
    n = len(V)
    M = uniform_laplacian(F, n)
    s = np.zeros(n)
    s[np.random.default_rng(seed).choice(n, 40, replace=False)] = 1.0
    return (M.T @ M + sp.diags(s)).tocsc()


@pytest.fixture(scope="module")
def Q_large():
    return editor_system(200, 100)  # 20,000 unknowns: where "auto" turns to nested dissection


@pytest.mark.parametrize(
    "ordering", ["minimum_degree", pytest.param("nested_dissection", marks=needs_metis)]
)
def test_solves_agree_with_spsolve(ordering):
    Q = editor_system(60, 30)
    B = np.random.default_rng(1).standard_normal((Q.shape[0], 3))
    factor = SPDFactor(Q, ordering=ordering)
    assert factor.ordering == ordering
    X = factor.solve(B)
    X_ref = spsolve(Q, B)
    scale = np.abs(X_ref).max()
    assert np.abs(X - X_ref).max() <= 1e-9 * scale
    x = factor.solve(B[:, 0])  # a single right-hand side keeps its shape
    assert x.shape == (Q.shape[0],)
    np.testing.assert_allclose(x, X[:, 0], rtol=0, atol=1e-12 * scale)


@pytest.mark.slow  # seconds of its own: full suite only
@needs_metis
def test_nested_dissection_leaves_less_fill_and_is_chosen_when_large(Q_large):
    nd = SPDFactor(Q_large, ordering="nested_dissection")
    md = SPDFactor(Q_large, ordering="minimum_degree")
    assert nd.fill < 0.9 * md.fill, (nd.fill, md.fill)
    assert SPDFactor(Q_large).ordering == "nested_dissection"
    assert Q_large.shape[0] >= ND_MIN_SIZE
    B = np.random.default_rng(2).standard_normal((Q_large.shape[0], 3))
    X = nd.solve(B)
    assert np.abs(Q_large @ X - B).max() <= 1e-6 * np.abs(B).max()
    np.testing.assert_allclose(X, md.solve(B), rtol=0, atol=1e-8 * np.abs(X).max())


@needs_metis
def test_the_order_is_deterministic_and_a_permutation():
    Q = editor_system(40, 20)
    p1 = sparse_mod.nested_dissection_order(Q)
    p2 = sparse_mod.nested_dissection_order(Q)
    np.testing.assert_array_equal(p1, p2)
    np.testing.assert_array_equal(np.sort(p1), np.arange(Q.shape[0]))


@needs_metis
def test_a_diagonal_matrix_has_no_graph_and_still_solves():
    Q = sp.diags(np.arange(1.0, 7.0))
    np.testing.assert_array_equal(sparse_mod.nested_dissection_order(Q), np.arange(6))
    x = SPDFactor(Q, ordering="nested_dissection").solve(np.ones(6))
    np.testing.assert_allclose(x, 1.0 / np.arange(1.0, 7.0), rtol=1e-15)


def test_small_systems_and_a_missing_pymetis_use_minimum_degree(monkeypatch, Q_large):
    assert SPDFactor(editor_system(30, 15)).ordering == "minimum_degree"
    monkeypatch.setattr(sparse_mod, "nested_dissection_available", lambda: False)
    assert SPDFactor(Q_large).ordering == "minimum_degree"
    with pytest.raises(ValueError, match=r"ordering='nested_dissection' needs pymetis"):
        SPDFactor(Q_large, ordering="nested_dissection")


def test_an_unknown_ordering_is_refused():
    with pytest.raises(ValueError, match="ordering must be one of"):
        SPDFactor(sp.identity(3), ordering="colamd")


@needs_metis
def test_the_editor_gives_the_same_mesh_with_either_ordering(monkeypatch):
    V, F = torus(1.0, 0.35, 200, 100)
    handles = np.concatenate([select_sphere(V, V[0], 0.2), select_sphere(V, -V[0], 0.2)])
    targets = V[handles] + np.where(
        np.arange(handles.size)[:, None] < handles.size // 2, [0.0, 0.0, 0.3], 0.0
    )
    nd = LaplacianEditor(V, F, handles)
    assert nd._factor.ordering == "nested_dissection"
    X_nd = nd.deform(targets)
    monkeypatch.setattr(sparse_mod, "nested_dissection_available", lambda: False)
    md = LaplacianEditor(V, F, handles)
    assert md._factor.ordering == "minimum_degree"
    np.testing.assert_allclose(X_nd, md.deform(targets), rtol=0, atol=1e-9)
