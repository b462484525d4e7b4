"""Selection and Laplacian editing (linear and as-rigid-as-possible).

The linear editor is checked against a least-squares solve of the stacked system written here
from the notes' E(X) (numpy's lstsq, no normal equations, no factorisation); the best rotations
against scipy's Wahba-problem solver; the rigid editor by its energies and its answer to a rigid
motion of the handles.
"""

import numpy as np
import pytest
from _counting import count_calls  # tests/ is on the path
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import geolab
import geolab.meshes.editing as ge
import geolab.meshes.rotations as gr
import geolab.meshes.selection as gs
from geolab.meshes.editing import LaplacianEditor, best_rotations
from geolab.meshes.laplacian import cotangent_laplacian, uniform_laplacian
from geolab.meshes.primitives import grid_patch, icosphere, tetrahedron, torus


def jittered(V, seed, amount=0.01):
    return V + amount * np.random.default_rng(seed).standard_normal(V.shape)


def small_torus():
    return torus(1.0, 0.3, 24, 12)


def rotation(angle, axis=(0.0, 0.0, 1.0)):
    return Rotation.from_rotvec(angle * np.asarray(axis) / np.linalg.norm(axis)).as_matrix()


def lstsq_edit(V, F, handles, roi, T, w, L):
    """argmin E(X) by a dense least-squares solve of [L_ΩΩ; w S] X_Ω = [D_Ω − L_ΩR x̄_R; w T]."""
    L = L.toarray()
    out = np.setdiff1d(np.arange(len(V)), roi)
    D = L @ V
    rows = np.vstack([L[np.ix_(roi, roi)], w * (roi[None, :] == np.asarray(handles)[:, None])])
    rhs = np.vstack([D[roi] - L[np.ix_(roi, out)] @ V[out], w * T])
    X = V.copy()
    X[roi] = np.linalg.lstsq(rows, rhs, rcond=None)[0]
    return X


# -- selection --------------------------------------------------------------------------------


def test_select_sphere_includes_the_surface_and_sorts():
    V, _F = grid_patch(4, 4)
    got = gs.select_sphere(V, [0.0, 0.0, 0.0], 0.25)
    assert got.tolist() == [0, 1, 5], (
        f"distance <= 0.25 from the corner: expected [0, 1, 5], got {got}"
    )
    direct = np.flatnonzero(np.linalg.norm(V - [0.4, 0.6, 0], axis=1) <= 0.3)
    assert gs.select_sphere(V, [0.4, 0.6, 0.0], 0.3).tolist() == direct.tolist()


def test_select_rings_is_the_graph_distance():
    from scipy.sparse.csgraph import shortest_path

    V, F = icosphere(2)
    dist = shortest_path(geolab.adjacency_matrix(F, len(V)), unweighted=True, indices=[0, 5])
    for rings in range(4):
        expected = np.flatnonzero(dist.min(axis=0) <= rings)
        got = gs.select_rings(F, [5, 0], rings)
        assert got.tolist() == expected.tolist(), f"rings={rings}: expected {expected}, got {got}"


def test_region_boundary_is_the_outer_neighbourhood():
    V, F = icosphere(2)
    roi = gs.select_rings(F, [3], 2)
    ring = gs.region_boundary(F, roi)
    assert ring.tolist() == np.setdiff1d(gs.select_rings(F, [3], 3), roi).tolist()
    assert gs.region_boundary(F, np.arange(len(V))).size == 0


def test_selection_bad_input():
    V, F = grid_patch(3, 3)
    assert gs.select_sphere(V, [0, 0, 0], 0.5).size > 0
    with pytest.raises(ValueError, match="radius"):
        gs.select_sphere(V, [5, 5, 5], 0.1)
    with pytest.raises(ValueError, match="radius"):
        gs.select_sphere(V, [0, 0, 0], -1.0)
    with pytest.raises(ValueError, match="center"):
        gs.select_sphere(V, [0, 0], 1.0)
    with pytest.raises(ValueError, match="rings"):
        gs.select_rings(F, [0], -1)
    with pytest.raises(ValueError, match="seeds"):
        gs.select_rings(F, [], 1)
    with pytest.raises(ValueError, match="roi"):
        gs.region_boundary(F, [99])


# -- best rotations ---------------------------------------------------------------------------


def test_best_rotations_against_scipy_wahba_including_reflections():
    rng = np.random.default_rng(0)
    k = 40
    a = rng.standard_normal((k, 6, 3))
    b = rng.standard_normal((k, 6, 3))
    b[::2] = a[::2] @ Rotation.random(k // 2, random_state=1).as_matrix().transpose(0, 2, 1)
    b[1::4, :, 2] *= -1  # mirrored point sets: the best R_i must still be a rotation
    C = np.einsum("kni,knj->kij", b, a)  # maximise tr(Rᵀ Σ b aᵀ): R a ≈ b
    R = best_rotations(C)
    assert np.allclose(np.linalg.det(R), 1.0), "every result must be a rotation (det = +1)"
    for i in range(k):
        ref = Rotation.align_vectors(b[i], a[i])[0].as_matrix()
        err = abs(R[i] - ref).max()
        assert err < 1e-9, f"set {i}: best rotation differs from scipy's by {err:.2e}"


# -- the linear editor ------------------------------------------------------------------------


@pytest.mark.parametrize("laplacian", ["uniform", "cotangent"])
def test_linear_edit_is_the_least_squares_minimiser(laplacian):
    V, F = small_torus()
    V = jittered(V, 0)
    handles = gs.select_sphere(V, V[0], 0.3)[::-1]  # any order: targets follow it
    roi = gs.select_sphere(V, V[0], 1.0)
    T = V[handles] + np.random.default_rng(1).normal(0, 0.1, (len(handles), 3))
    w = 2.5
    ed = LaplacianEditor(V, F, handles, roi=roi, weight=w, laplacian=laplacian)
    L = uniform_laplacian(F, len(V)) if laplacian == "uniform" else cotangent_laplacian(V, F)
    expected = lstsq_edit(V, F, handles, roi, T, w, L)
    got = ed.deform(T)
    err = abs(got - expected).max()
    assert err < 1e-9, f"{laplacian}: editor differs from the least-squares solution by {err:.2e}"
    outside = np.setdiff1d(np.arange(len(V)), roi)
    assert np.array_equal(got[outside], V[outside]), "vertices outside roi must not move"
    e = ed.energy
    assert set(e) == {"laplacian", "handles", "total"}
    direct = ed.energy_of(expected, T)
    assert abs(e["total"] - direct["total"]) < 1e-12
    assert abs(e["laplacian"] + e["handles"] - e["total"]) < 1e-15


@given(
    seed=st.integers(0, 2**31 - 1),
    rigid=st.booleans(),
    laplacian=st.sampled_from(["uniform", "cotangent"]),
)
def test_targets_at_rest_return_the_rest_mesh(seed, rigid, laplacian):
    V, F = icosphere(2)
    rng = np.random.default_rng(seed)
    V = jittered(V, seed)
    centre = int(rng.integers(len(V)))
    handles = gs.select_rings(F, [centre], int(rng.integers(0, 2)))
    roi = gs.select_rings(F, [centre], int(rng.integers(2, 5)))
    ed = LaplacianEditor(V, F, handles, roi=roi, rigid=rigid, laplacian=laplacian, iterations=3)
    err = abs(ed.deform(V[handles]) - V).max()
    assert err < 1e-10, f"targets at rest moved the mesh by {err:.2e} (seed {seed})"
    # the rigid term is summed as Σ w|e|² − 2 tr(RᵀC) + Σ w|ē|²: round-off of order 1e-14
    assert abs(ed.energy["total"]) < 1e-10, f"E at rest should be 0, got {ed.energy}"


@given(
    shift=st.lists(st.floats(-5, 5), min_size=3, max_size=3),
    laplacian=st.sampled_from(["uniform", "cotangent"]),
)
def test_translating_all_handles_with_the_whole_mesh_as_region_translates_it(shift, laplacian):
    V, F = icosphere(2)
    handles = gs.select_sphere(V, V[0], 0.4)
    ed = LaplacianEditor(V, F, handles, laplacian=laplacian)
    got = ed.deform(V[handles] + shift)
    err = abs(got - (V + shift)).max()
    assert err < 1e-10, f"translation by {shift}: mesh deviates from V + t by {err:.2e}"


@given(seed=st.integers(0, 2**31 - 1))
def test_affine_fast_path_equals_a_full_solve(seed):
    V, F = small_torus()
    handles = gs.select_sphere(V, V[3], 0.35)
    ed = LaplacianEditor(V, F, handles, roi=gs.select_sphere(V, V[3], 1.2))
    rng = np.random.default_rng(seed)
    A = rng.normal(0, 0.5, (3, 3)) + np.eye(3)
    t = rng.normal(0, 1, 3)
    fast = ed.deform_affine(A, t)
    full = ed.deform(V[handles] @ A.T + t)
    err = abs(fast - full).max()
    assert err < 1e-10, f"deform_affine differs from deform by {err:.2e} (seed {seed})"


def test_the_set_up_is_fixed_and_only_the_last_result_changes():
    V, F = icosphere(1)
    ed = LaplacianEditor(V, F, [0, 5], rigid=True, iterations=3)
    with pytest.raises(AttributeError, match="set-up is fixed"):
        ed.weight = 2.0
    with pytest.raises(AttributeError):
        ed._frozen  # noqa: B018 (the attribute is gone: reading it must raise)
    with pytest.raises(ValueError):
        ed.roi[0] = 5
    V[0] = 10.0  # the caller's array is not the editor's
    assert abs(ed.V[0]).max() <= 1.0
    V, F = icosphere(1)
    rest = {name: np.array(getattr(ed, name)) for name in ("V", "F", "handles", "roi", "ring")}
    assert ed.energies == [] and abs(ed.energy["total"]) < 1e-12
    T = V[[0, 5]] + [[0.0, 0.0, 0.3], [0.0, 0.0, 0.0]]  # pull one handle, hold the other
    X1 = ed.deform(T)
    first = (ed.energy, ed.energies)
    assert first[0]["total"] > 1e-3 and len(first[1]) == 4  # the record changed: documented
    X2 = ed.deform(T)
    assert np.array_equal(X1, X2), "a second deform with the same targets must not drift"
    assert ed.energy == first[0] and ed.energies == first[1]
    for name, value in rest.items():
        assert np.array_equal(getattr(ed, name), value), f"{name} changed on deform"
        assert not getattr(ed, name).flags.writeable
    assert "mutable state" in LaplacianEditor.__doc__


def test_one_rigid_cotangent_editor_checks_and_sorts_once():
    """Issue 15: one mesh check, one sort of the edges, one set of cotangent weights."""
    V, F = torus(1.0, 0.35, 24, 12)
    handles = gs.select_sphere(V, V[0], 0.3)
    names = (
        "check_mesh_topology",
        "sort_edges",
        "half_edge_topology",
        "edge_topology",
        "_corner_cotangents",
    )
    counts, stop = count_calls(names)
    try:
        LaplacianEditor(V, F, handles, rigid=True, laplacian="cotangent")
    finally:
        stop()
    assert counts == {
        "check_mesh_topology": 1,
        "sort_edges": 1,
        "half_edge_topology": 0,
        "edge_topology": 0,
        "_corner_cotangents": 1,
    }, counts


# -- the rigid editor -------------------------------------------------------------------------


def test_arap_energy_never_increases_on_a_large_rotation():
    V, F = small_torus()
    V = jittered(V, 5, 0.02)  # irregular triangles: some cotangent weights are negative
    handles = gs.select_sphere(V, V[0], 0.3)
    roi = gs.select_sphere(V, V[0], 1.5)
    ed = LaplacianEditor(V, F, handles, roi=roi, rigid=True, iterations=25)
    R = rotation(2.0, (1, 1, 0))
    c = V[handles].mean(axis=0)
    X = ed.deform_affine(R, c - R @ c + [0, 0, 0.5])
    E = np.array(ed.energies)
    assert E.size == 26
    rises = np.diff(E)
    assert rises.max() <= 1e-12 * E[0], f"energy rose by {rises.max():.2e} in {E}"
    assert E[-1] < 0.9 * E[0]
    assert set(ed.energy) == {"laplacian", "handles", "rigid", "total"}
    assert abs(ed.energy["total"] - E[-1]) < 1e-12 * E[0]
    # the reported terms are those of the returned mesh with its best rotations
    again = ed.energy_of(X, V[handles] @ R.T + c - R @ c + [0, 0, 0.5])
    assert abs(again["total"] - E[-1]) < 1e-9 * E[0]


def test_a_rigid_motion_of_the_handles_moves_the_mesh_rigidly():
    V, F = small_torus()
    centres = (V[0], -V[0], np.array([0.0, 1.0, 0.3]))
    handles = np.unique(np.concatenate([gs.select_sphere(V, c, 0.35) for c in centres]))
    ed = LaplacianEditor(V, F, handles, rigid=True, iterations=60, weight=10.0)
    R, t = rotation(0.8, (0, 1, 0)), np.array([0.5, -1.0, 2.0])
    moved = V @ R.T + t
    zero = ed.energy_of(moved, moved[handles])["total"]
    assert abs(zero) < 1e-10, f"a rigid motion should have E = 0, got {zero:.2e}"
    X = ed.deform(moved[handles])
    err = abs(X - moved).max()
    # local/global iterations approach the rigid motion slowly (libigl's arap alike)
    assert err < 1e-3, f"rigid motion of the handles: mesh deviates from it by {err:.2e}"
    lin = LaplacianEditor(V, F, handles, weight=10.0).deform(moved[handles])
    lin_err = abs(lin - moved).max()
    assert lin_err > 100 * err, f"the linear editor should miss the rotation: {lin_err:.2e}"


# -- bad input --------------------------------------------------------------------------------


def test_bad_input_gets_a_value_error_naming_the_argument():
    V, F = small_torus()
    handles = gs.select_sphere(V, V[0], 0.3)
    roi = gs.select_sphere(V, V[0], 0.8)
    ed = LaplacianEditor(V, F, handles, roi=roi)  # valid input works
    assert ed.deform(V[handles]).shape == V.shape
    with pytest.raises(ValueError, match="handles is empty"):
        LaplacianEditor(V, F, [], roi=roi)
    with pytest.raises(ValueError, match="handles: vertex .* outside the region"):
        LaplacianEditor(
            V, F, np.append(handles, int(np.setdiff1d(np.arange(len(V)), roi)[0])), roi=roi
        )
    with pytest.raises(ValueError, match="targets must hold one 3-D point per handle"):
        ed.deform(V[handles][:-1])
    with pytest.raises(ValueError, match="targets must hold one 3-D point per handle"):
        ed.deform(V[handles][:, :2])
    bad = V[handles].copy()
    bad[0, 1] = np.nan
    with pytest.raises(ValueError, match="targets must contain only finite"):
        ed.deform(bad)
    bad[0, 1] = np.inf
    with pytest.raises(ValueError, match="targets must contain only finite"):
        ed.deform(bad)
    # two separate tetrahedra, the handle on the first: the second has nothing to pin it
    V4, F4 = tetrahedron()
    V2, F2 = np.vstack([V4, V4 + 3.0]), np.vstack([F4, F4 + 4])
    assert LaplacianEditor(V2, F2, [0, 4]).deform(V2[[0, 4]]).shape == (8, 3)
    with pytest.raises(ValueError, match="roi has a connected part .* nothing pins it"):
        LaplacianEditor(V2, F2, [0])
    with pytest.raises(ValueError, match="weight"):
        LaplacianEditor(V, F, handles, roi=roi, weight=0.0)
    with pytest.raises(ValueError, match="laplacian"):
        LaplacianEditor(V, F, handles, roi=roi, laplacian="cot")
    for bad in (-1.0, np.nan, np.inf, [1.0, 2.0], "1"):
        with pytest.raises(ValueError, match="laplacian_weight"):
            LaplacianEditor(V, F, handles, roi=roi, rigid=True, laplacian_weight=bad)
    with pytest.raises(ValueError, match="laplacian_weight = 0 needs rigid=True"):
        LaplacianEditor(V, F, handles, roi=roi, laplacian_weight=0.0)
    assert (
        LaplacianEditor(V, F, handles, roi=roi, rigid=True, laplacian_weight=0.0).laplacian_weight
        == 0.0
    )
    with pytest.raises(ValueError, match="iterations"):
        LaplacianEditor(V, F, handles, roi=roi, rigid=True, iterations=0)
    with pytest.raises(ValueError, match="handles repeats"):
        LaplacianEditor(V, F, [0, 0], roi=roi)
    with pytest.raises(ValueError, match="A must be a 3 x 3"):
        ed.deform_affine(np.eye(2))
    with pytest.raises(ValueError, match="t must"):
        ed.deform_affine(np.eye(3), [0, 0, np.nan])


def test_public_names():
    # (their doctests run once, in tests/test_doctests.py)
    for module in (ge, gs, gr):
        for name in module.__all__:
            assert getattr(geolab, name) is getattr(module, name)


def test_best_rotations_on_rank_deficient_and_near_rotation_stacks():
    rng = np.random.default_rng(3)
    Q = Rotation.random(30, random_state=4).as_matrix()
    S = rng.standard_normal((30, 3, 3))
    C = np.concatenate(
        [
            Q @ (S @ S.transpose(0, 2, 1) + 0.1 * np.eye(3)),  # det > 0
            rng.standard_normal((30, 3, 2)) @ rng.standard_normal((30, 2, 3)),  # rank 2
            np.zeros((1, 3, 3)),
        ]
    )
    R = best_rotations(C)
    assert np.allclose(R[:30], Q, atol=1e-12), "C = Q S with S positive definite: R must be Q"
    assert np.allclose(np.linalg.det(R), 1.0) and np.allclose(R @ R.transpose(0, 2, 1), np.eye(3))
    for k in range(30, 60):
        ref = Rotation.align_vectors(C[k].T, np.eye(3))[0].as_matrix()  # maximises tr(Rᵀ C)
        assert np.trace(R[k].T @ C[k]) >= np.trace(ref.T @ C[k]) - 1e-9, f"rank-2 C number {k}"


def test_energy_after_an_affine_drag_is_that_of_the_returned_mesh():
    V, F = small_torus()
    handles = gs.select_sphere(V, V[3], 0.35)
    ed = LaplacianEditor(V, F, handles)
    A, t = rotation(0.3, (1, 0, 0)), np.array([0.0, 0.1, 0.0])
    X = ed.deform_affine(A, t)
    expected = ed.energy_of(X, V[handles] @ A.T + t)
    X[:] = 0.0  # the caller's copy may change; the editor's record does not
    assert abs(ed.energy["total"] - expected["total"]) < 1e-12


# -- pure as-rigid-as-possible editing (laplacian_weight = 0) ---------------------------------


def two_handles(V, angle=0.5, lift=0.2):
    """A sphere of handles around V[0] turned about z and lifted, one around -V[0] at rest."""
    a, b = gs.select_sphere(V, V[0], 0.35), gs.select_sphere(V, -V[0], 0.35)
    handles = np.concatenate([a, b])
    R, c = rotation(angle), V[a].mean(axis=0)
    T = V[handles].copy()
    T[: a.size] = V[a] @ R.T + c - R @ c + [0.0, 0.0, lift]
    return handles, T


def test_pure_arap_energy_never_increases():
    V, F = small_torus()
    V = jittered(V, 6, 0.02)  # some cotangent weights negative: 2 L_c is still semi-definite
    handles = gs.select_sphere(V, V[0], 0.3)
    roi = gs.select_sphere(V, V[0], 1.5)
    ed = LaplacianEditor(V, F, handles, roi=roi, rigid=True, iterations=25, laplacian_weight=0)
    R, c = rotation(2.0, (1, 1, 0)), V[handles].mean(axis=0)
    X = ed.deform_affine(R, c - R @ c + [0, 0, 0.5])
    E = np.array(ed.energies)
    assert E.size == 26 and ed.energy["laplacian"] == 0.0
    assert np.diff(E).max() <= 1e-12 * E[0], f"energy rose by {np.diff(E).max():.2e}"
    assert E[-1] < 0.5 * E[0]
    again = ed.energy_of(X, V[handles] @ R.T + c - R @ c + [0, 0, 0.5])
    assert abs(again["total"] - E[-1]) < 1e-9 * E[0]
    # the Laplacian term is what makes the default editor different
    full = LaplacianEditor(V, F, handles, roi=roi, rigid=True, iterations=25)
    assert abs(full.deform_affine(R, c - R @ c + [0, 0, 0.5]) - X).max() > 1e-3


def test_pure_arap_moves_the_mesh_rigidly_with_a_rigid_motion_of_the_handles():
    V, F = small_torus()
    centres = (V[0], -V[0], np.array([0.0, 1.0, 0.3]))
    handles = np.unique(np.concatenate([gs.select_sphere(V, c, 0.35) for c in centres]))
    ed = LaplacianEditor(
        V, F, handles, rigid=True, iterations=60, weight=10.0, laplacian_weight=0.0
    )
    R, t = rotation(0.8, (0, 1, 0)), np.array([0.5, -1.0, 2.0])
    moved = V @ R.T + t
    assert abs(ed.energy_of(moved, moved[handles])["total"]) < 1e-10
    err = abs(ed.deform(moved[handles]) - moved).max()
    assert err < 1e-3, f"rigid motion of the handles: mesh deviates from it by {err:.2e}"


def test_pure_arap_global_step_is_the_dense_least_squares_minimiser_at_fixed_rotations():
    """Iteration 2's X is argmin_X E(X, R) for the rotations R of iteration 1's X.

    E(X, R) = Σ_{i∈Ω∪ring} Σ_j w_ij ‖(x_i − x_j) − R_i (x̄_i − x̄_j)‖² + w² Σ_c ‖x_c − t_c‖² is
    written here as one stacked residual, one row per spoke (i, j) and per handle, and solved by
    numpy's dense lstsq (the weights are positive on this icosphere, so √w_ij exists).
    """
    from geolab.meshes.laplacian import cotangent_weights

    V, F = icosphere(2)
    handles = gs.select_sphere(V, V[0], 0.45)
    roi = gs.select_sphere(V, V[0], 1.5)
    w = 3.0
    T = V[handles] @ rotation(0.7, (1, 0, 1)).T + [0.1, 0.0, 0.3]
    X1 = LaplacianEditor(
        V, F, handles, roi=roi, rigid=True, iterations=1, weight=w, laplacian_weight=0
    ).deform(T)
    X2 = LaplacianEditor(
        V, F, handles, roi=roi, rigid=True, iterations=2, weight=w, laplacian_weight=0
    ).deform(T)
    W = cotangent_weights(V, F).tocoo()
    assert W.data.min() > 0
    ring = gs.region_boundary(F, roi, len(V))
    sub = np.union1d(roi, ring)
    keep = np.isin(W.row, sub)
    i, j, wij = W.row[keep], W.col[keep], W.data[keep]
    C = np.zeros((len(V), 3, 3))  # covariances Σ_j w_ij e_ij ē_ijᵀ of X1, spoke by spoke
    for a, b, s in zip(i, j, wij):
        C[a] += s * np.outer(X1[a] - X1[b], V[a] - V[b])
    R = best_rotations(C)
    col = np.full(len(V), -1)
    col[roi] = np.arange(roi.size)
    rows = np.zeros((i.size + handles.size, roi.size))
    rhs = np.zeros((i.size + handles.size, 3))
    s = np.sqrt(wij)
    rhs[: i.size] = s[:, None] * np.einsum("kab,kb->ka", R[i], V[i] - V[j])
    for k, (a, b) in enumerate(zip(i, j)):
        for v, sign in ((a, 1.0), (b, -1.0)):
            if col[v] >= 0:
                rows[k, col[v]] += sign * s[k]
            else:
                rhs[k] -= sign * s[k] * V[v]
    rows[i.size + np.arange(handles.size), col[handles]] = w
    rhs[i.size :] = w * T
    X_ref = V.copy()
    X_ref[roi] = np.linalg.lstsq(rows, rhs, rcond=None)[0]
    dev = abs(X2 - X_ref).max()
    assert dev < 1e-10, f"global step against dense least squares: {dev:.2e}"
    assert abs(X1 - X_ref).max() > 1e-4  # iteration 2 did move


def test_pure_arap_approaches_libigl_spokes_arap_as_the_handle_weight_grows():
    """Soft handles of weight w against libigl's hard ones: the converged results differ by
    O(1/w²) (measured: about 0.3 / w² on this mesh, of size 1.3)."""
    igl = pytest.importorskip("igl")  # this test alone skips without libigl
    V, F = small_torus()
    handles, T = two_handles(V)
    data = igl.ARAPData()
    data.max_iter = 200
    data.energy = igl.ARAP_ENERGY_TYPE_SPOKES
    igl.arap_precomputation(V, F, 3, handles.astype(np.int32), data)
    U = igl.arap_solve(T, data, V.copy())
    devs = {}
    for w in (10.0, 30.0, 100.0):
        X = LaplacianEditor(
            V, F, handles, rigid=True, iterations=200, weight=w, laplacian_weight=0
        ).deform(T)
        devs[w] = abs(X - U).max()
        assert devs[w] < 0.6 / w**2, f"w = {w}: deviation from libigl {devs[w]:.2e}"
    assert devs[100.0] < devs[10.0] / 50, devs


def test_rotation_about_against_scipy_and_its_bad_input():
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(7)
    for _ in range(20):
        axis, angle = rng.normal(size=3), rng.uniform(-2 * np.pi, 2 * np.pi)
        expected = Rotation.from_rotvec(angle * axis / np.linalg.norm(axis)).as_matrix()
        np.testing.assert_allclose(geolab.rotation_about(axis, angle), expected, rtol=0, atol=1e-14)
    for axis, angle, message in [
        ([0.0, 0.0, 0.0], 1.0, "axis must not be the zero vector"),
        ([1.0, 0.0], 1.0, r"axis must be a 3-D vector"),
        ([1.0, 0.0, np.nan], 1.0, "axis"),
        ([1.0, 0.0, 0.0], [1.0, 2.0], "angle must be one number"),
        ([1.0, 0.0, 0.0], np.inf, "angle"),
    ]:
        with pytest.raises(ValueError, match=message):
            geolab.rotation_about(axis, angle)
