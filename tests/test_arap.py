"""geolab.meshes.arap: the rigid edit run to a stopping criterion, and its global system."""

import numpy as np
import pytest

from geolab import LaplacianEditor, best_rotations, cotangent_weights, select_sphere
from geolab.meshes.arap import rigid_edit_until_converged, rigid_global_system
from geolab.meshes.primitives import grid_patch


def patch():
    V, F = grid_patch(8, 8)
    V[:, 2] = 0.1 * np.sin(3 * V[:, 0]) * np.cos(2 * V[:, 1])        # a gentle bump
    handles = select_sphere(V, [0.5, 0.5, V[40, 2]], 0.15)
    roi = select_sphere(V, [0.5, 0.5, 0.0], 0.42)
    targets = V[handles] + [0.1, 0.0, 0.25]
    return V, F, handles, roi, targets


@pytest.mark.parametrize("k", [1, 2, 7])
def test_k_iterations_are_the_editors_k_iterations(k):
    V, F, handles, roi, targets = patch()
    editor = LaplacianEditor(V, F, handles, roi=roi, weight=3.0, rigid=True, iterations=k)
    X = editor.deform(targets)
    result = rigid_edit_until_converged(V, F, handles, targets, roi=roi, weight=3.0,
                                        tolerance=1e-300, max_iterations=k)
    assert result.iterations == k and not result.converged
    assert abs(result.X - X).max() < 1e-10
    assert abs(result.energies - np.array(editor.energies)).max() < 1e-10 * editor.energies[0]


def test_the_global_step_is_the_least_squares_solution_for_fixed_rotations():
    """Q X = rhs(R, T) against a dense lstsq over the stacked residuals of E(X, R)."""
    V, F, handles, roi, targets = patch()
    system = rigid_global_system(V, F, handles, roi, weight=2.0)
    rng = np.random.default_rng(1)
    R = best_rotations(rng.standard_normal((system["rotated"].size, 3, 3)))
    from scipy.sparse.linalg import spsolve

    X_roi = spsolve(system["Q"].tocsc(), system["rhs"](R, targets))
    # the residuals, one block of rows per term, as a dense linear map of X_Ω
    n, m = len(V), roi.size
    col = np.full(n, -1)
    col[roi] = np.arange(m)
    rot = {v: R[k] for k, v in enumerate(system["rotated"])}
    L = system["L"].toarray()
    W = cotangent_weights(V, F).toarray()
    rows, rhs = [], []
    fixed = V.copy()
    fixed[roi] = 0.0
    weights, rows, rhs = [], [], []
    for a, i in enumerate(roi):                       # ‖L(x_i) − R_i d_i‖²
        weights.append(1.0)
        rows.append(L[i, roi])
        rhs.append(rot[i] @ system["d"][a] - L[i] @ fixed)
    for i in system["rotated"]:                       # w_ij ‖e_ij − R_i ē_ij‖² (w_ij may be < 0)
        for j in np.flatnonzero(W[i]):
            row = np.zeros(m)
            target = rot[i] @ (V[i] - V[j])
            for v, sign in ((i, 1.0), (j, -1.0)):
                if col[v] >= 0:
                    row[col[v]] += sign
                else:
                    target = target - sign * V[v]
            weights.append(W[i, j])
            rows.append(row)
            rhs.append(target)
    for c, t in zip(handles, targets):                # w² ‖x_c − t_c‖², w = 2
        row = np.zeros(m)
        row[col[c]] = 1.0
        weights.append(4.0)
        rows.append(row)
        rhs.append(t)
    # the minimiser of Σ_r weight_r ‖row_r · X − rhs_r‖²: its normal equations, assembled densely
    A, b, w = np.array(rows), np.array(rhs), np.array(weights)
    assert (w < 0).any(), "the patch has negative cotangent weights: they must be handled too"
    X_lstsq = np.linalg.solve(A.T @ (w[:, None] * A), A.T @ (w[:, None] * b))
    assert abs(X_roi - X_lstsq).max() < 1e-10


def test_it_stops_at_its_tolerance_and_energy_never_rises():
    V, F, handles, roi, targets = patch()
    result = rigid_edit_until_converged(V, F, handles, targets, roi=roi, tolerance=1e-6)
    assert result.converged and 0 <= result.relative_change <= 1e-6
    assert result.iterations == len(result.energies) - 1
    assert np.all(np.diff(result.energies) <= 1e-12 * result.energies[0])
    change = (result.energies[-3] - result.energies[-2]) / result.energies[-2]
    assert change > 1e-6, "it stopped at the first iteration that reached the tolerance"


def test_targets_at_rest_give_the_rest_mesh():
    V, F, handles, roi, _ = patch()
    result = rigid_edit_until_converged(V, F, handles, V[handles], roi=roi, tolerance=1e-8)
    assert abs(result.X - V).max() < 1e-10


@pytest.mark.parametrize("kwargs, match", [
    ({"tolerance": 0.0}, "tolerance"), ({"tolerance": -1.0}, "tolerance"),
    ({"max_iterations": 0}, "max_iterations"), ({"weight": -1.0}, "weight"),
    ({"targets": np.zeros((2, 3))}, "targets"),
])
def test_bad_input_is_refused(kwargs, match):
    V, F, handles, roi, targets = patch()
    args = {"targets": targets, **kwargs}
    with pytest.raises(ValueError, match=match):
        rigid_edit_until_converged(V, F, handles, args.pop("targets"), roi=roi, **args)
