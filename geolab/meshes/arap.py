"""The rigid (hybrid) edit of lesson 9, iterated until it has converged.

:class:`geolab.LaplacianEditor` with ``rigid=True`` runs a fixed number of local/global
iterations. This module runs the same iteration, on the same energy, until a stopping
criterion holds, and writes the global step out as the linear system it is.

The energy (Sorkine, Cohen-Or, Lipman, Alexa, Rössl & Seidel, "Laplacian Surface Editing", SGP
2004, for the Laplacian term with rotated d_i; Sorkine & Alexa, "As-Rigid-As-Possible Surface
Modeling", SGP 2007, for the rigid term) is

    E(X, R) = λ Σ_{i∈Ω} ‖L(x_i) − R_i d_i‖² + Σ_{i∈Ω∪∂Ω} Σ_{j∈N_i} w_ij ‖e_ij − R_i ē_ij‖²
              + w² Σ_c ‖x_c − t_c‖² ,

with e_ij = x_i − x_j, ē_ij = x̄_i − x̄_j and the cotangent weights w_ij. For fixed rotations
its minimiser over X_Ω solves the **global system**

    (λ AᵀA + 2 L_c,ΩΩ + w² SᵀS) X_Ω = λ Aᵀ(R d − L_Ω∂Ω X̄_∂Ω) + Σ_j w_ij (R_i + R_j) ē_ij
                                     + 2 W_Ω∂Ω X̄_∂Ω + w² Sᵀ T ,

(A = L_ΩΩ the Laplacian's block, L_c the cotangent Laplacian, W its weights, S the handles'
selection, T the targets); for fixed X each R_i maximises tr(R_iᵀ C_i) with
C_i = Σ_j w_ij e_ij ē_ijᵀ + λ L(x_i) d_iᵀ (:func:`geolab.best_rotations`).

The iteration stops when the relative fall of E in one iteration, (E_{k−1} − E_k) / E_k, is at
most ``tolerance`` (E never rises: each step minimises E over its own unknowns exactly).

Examples
--------
>>> import numpy as np
>>> from geolab.meshes.primitives import grid_patch
>>> from geolab.meshes.selection import select_rings
>>> V, F = grid_patch(6, 6)                 # 7 x 7 vertices; vertex 24 is the middle one
>>> handle = select_rings(F, [24], 1)       # it and its one-ring
>>> roi = select_rings(F, [24], 2)          # two rings around it
>>> result = rigid_edit_until_converged(V, F, handle, V[handle] + [0, 0, 0.2], roi=roi,
...                                     tolerance=1e-6)
>>> result.converged, bool(result.relative_change <= 1e-6)
(True, True)
>>> bool(np.all(np.diff(result.energies) <= 1e-12))                  # E never rises
True

A drag asks for an answer at every mouse move: :class:`RigidEditIteration` factors the global
matrix once and runs a few iterations per move, each time **warm-started** from the last answer
(its positions and their best rotations), and runs to the stopping criterion when the mouse
stops. Warm or cold, the iteration has the same fixed points:

>>> drag = RigidEditIteration(V, F, handle, roi=roi)
>>> for lift in (0.05, 0.1, 0.15, 0.2):                  # four mouse moves, 3 iterations each
...     X = drag.iterate(V[handle] + [0, 0, lift], iterations=3)
>>> warm = drag.converge(V[handle] + [0, 0, 0.2], tolerance=1e-10)
>>> cold = rigid_edit_until_converged(V, F, handle, V[handle] + [0, 0, 0.2], roi=roi,
...                                   tolerance=1e-10)
>>> bool(abs(warm.X - cold.X).max() < 1e-4), warm.iterations < cold.iterations
(True, True)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..checks import as_float_array, as_int, checked_mesh
from ._sparse import SPDFactor
from .laplacian import cotangent_weights, uniform_laplacian
from .rotations import best_rotations
from .selection import as_index_set, region_boundary

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from ..checks import MeshTopology


def _number(value, name):
    arr = as_float_array(value, name)
    if arr.shape != ():
        raise ValueError(f"{name} must be one number, got shape {arr.shape}")
    return float(arr)


__all__ = [
    "RigidEditResult",
    "RigidEditIteration",
    "rigid_global_system",
    "rigid_edit_until_converged",
]


@dataclass(frozen=True)
class RigidEditResult:
    """What :func:`rigid_edit_until_converged` found.

    Attributes
    ----------
    X : (#V, 3) the edited mesh
    rotations : (|Ω ∪ ∂Ω|, 3, 3) the R_i of its last local step, in the order of ``rotated``
    rotated : the vertices with a rotation, Ω ∪ ∂Ω, sorted
    energies : (iterations + 1,) the total E of the start (the rest mesh) and after each iteration
    iterations : int, how many local/global iterations ran
    relative_change : float, (E_{k−1} − E_k) / E_k of the last iteration
    converged : bool, whether that change reached the tolerance
    """

    X: np.ndarray
    rotations: np.ndarray
    rotated: np.ndarray
    energies: np.ndarray
    iterations: int
    relative_change: float
    converged: bool


def rigid_global_system(
    V: ArrayLike,
    F: ArrayLike,
    handles: ArrayLike,
    roi: ArrayLike,
    weight: float = 1.0,
    laplacian_weight: float = 1.0,
    *,
    topology: MeshTopology | None = None,
) -> dict[str, Any]:
    """The pieces of the global step, for a mesh, its region Ω and handles (uniform L).

    Returns a dict: ``Q`` (the sparse |Ω| × |Ω| matrix λ AᵀA + 2 L_c,ΩΩ + w² SᵀS), and a
    function ``rhs(R, T)`` giving the right-hand side for rotations R (one per vertex of
    ``rotated`` = Ω ∪ ∂Ω) and targets T; also ``roi``, ``ring``, ``rotated``, ``handles``, ``W``
    (cotangent weights), ``L`` (the uniform Laplacian) and ``d`` (the rest d_i of Ω).
    ``topology`` (from :func:`geolab.check_mesh_topology`) skips checking the mesh again.
    """
    from scipy.sparse import csr_matrix, diags

    V, topology = checked_mesh(V, F, topology)  # one check, one sort of the edges
    F = topology.F
    n = len(V)
    roi = as_index_set(roi, n, "roi")
    handles = np.asarray(handles, dtype=np.int64).reshape(-1)
    w = _number(weight, "weight")
    lam = _number(laplacian_weight, "laplacian_weight")
    if not w > 0:
        raise ValueError(f"weight must be a positive number, got {weight!r}")
    w2 = w**2
    if not lam >= 0:
        raise ValueError(f"laplacian_weight must be >= 0, got {laplacian_weight!r}")
    pos = np.full(n, -1, dtype=np.int64)
    pos[roi] = np.arange(roi.size)
    if np.any(pos[handles] < 0):
        raise ValueError("handles: every handle must belong to roi")
    ring = region_boundary(F, roi, n, topology=topology)
    rotated = np.union1d(roi, ring)
    L = uniform_laplacian(F, n, topology=topology)
    W = cotangent_weights(V, F, topology=topology)
    Lc = csr_matrix(diags(np.asarray(W.sum(axis=1)).ravel()) - W)
    A = csr_matrix(L[roi][:, roi])
    S = csr_matrix(
        (np.ones(handles.size), (np.arange(handles.size), pos[handles])),
        shape=(handles.size, roi.size),
    )
    Q = (lam * (A.T @ A) + 2.0 * Lc[roi][:, roi] + w2 * (S.T @ S)).tocsc()
    d = (L @ V)[roi]
    fixed = V.copy()
    fixed[roi] = 0.0
    g = (L @ fixed)[roi]  # L_Ω∂Ω X̄_∂Ω, the ring's share of L(x_i)
    ring_rhs = 2.0 * (W[roi] @ fixed)  # 2 W_Ω∂Ω X̄_∂Ω
    W_rot = csr_matrix(W[roi][:, rotated])
    rot_pos = np.full(n, -1, dtype=np.int64)
    rot_pos[rotated] = np.arange(rotated.size)
    at_roi = rot_pos[roi]

    p = np.asarray(W_rot.sum(axis=1)).ravel()[:, None] * V[roi] - W_rot @ V[rotated]

    def rhs(R, T):
        R = np.asarray(R, dtype=float)
        Rk = R[at_roi]
        # Σ_j w_kj (R_k + R_j)(x̄_k − x̄_j) = R_k p_k + Σ_j w_kj R_j x̄_k − Σ_j w_kj R_j x̄_j
        first = np.einsum("kij,kj->ki", Rk, p)
        WR = (W_rot @ R.reshape(-1, 9)).reshape(-1, 3, 3)
        second = np.einsum("kij,kj->ki", WR, V[roi])
        third = W_rot @ np.einsum("kij,kj->ki", R, V[rotated])
        out = first + second - third + ring_rhs
        if lam:
            out = out + lam * (A.T @ (np.einsum("kij,kj->ki", Rk, d) - g))
        out[pos[handles]] += w2 * np.asarray(T, dtype=float)
        return out

    Wr = W[rotated].tocoo()  # the spokes (i, j) from every rotated vertex i
    i, j = rotated[Wr.row], Wr.col
    spokes = (Wr.row, i, j, Wr.data, V[i] - V[j])
    return {
        "Q": Q,
        "rhs": rhs,
        "spokes": spokes,
        "at_roi": at_roi,
        "L_roi": csr_matrix(L[roi]),
        "roi": roi,
        "ring": ring,
        "rotated": rotated,
        "handles": handles,
        "W": W,
        "L": L,
        "d": d,
        "lam": lam,
        "w2": w2,
    }


def _local_step(V, X, system):
    """Best rotations R_i (i ∈ Ω ∪ ∂Ω) for positions X, and the total energy E(X, R)."""
    rotated = system["rotated"]
    row, i, j, w, e_bar = system["spokes"]
    at_roi = system["at_roi"]
    e = X[i] - X[j]
    outer = (w[:, None, None] * e[:, :, None] * e_bar[:, None, :]).reshape(-1, 9)
    C = np.stack(
        [np.bincount(row, weights=outer[:, k], minlength=rotated.size) for k in range(9)], axis=1
    ).reshape(-1, 3, 3)
    lam = system["lam"]
    ell = system["L_roi"] @ X
    if lam:
        C[at_roi] += lam * ell[:, :, None] * system["d"][:, None, :]
    R = best_rotations(C)
    rigid = float(np.sum(w * np.sum((e - np.einsum("kij,kj->ki", R[row], e_bar)) ** 2, axis=1)))
    lap = lam * float(np.sum((ell - np.einsum("kij,kj->ki", R[at_roi], system["d"])) ** 2))
    return R, rigid + lap


def rigid_edit_until_converged(
    V: ArrayLike,
    F: ArrayLike,
    handles: ArrayLike,
    targets: ArrayLike,
    roi: ArrayLike | None = None,
    weight: float = 1.0,
    laplacian_weight: float = 1.0,
    tolerance: float = 1e-6,
    max_iterations: int = 2000,
) -> RigidEditResult:
    """The rigid edit of :class:`geolab.LaplacianEditor` (``rigid=True``, uniform L), iterated
    from the rest mesh until E falls by at most ``tolerance`` (relative) in one iteration.

    Parameters
    ----------
    V, F : the rest mesh
    handles : int array, the handle vertices (the rows of ``targets`` follow them)
    targets : (#handles, 3)
    roi : int array, optional (default: the whole mesh)
    weight, laplacian_weight : the handles' w and the Laplacian term's λ, as for the editor
    tolerance : float > 0
    max_iterations : int ≥ 1, a guard: the result says whether it converged before it

    Returns
    -------
    RigidEditResult
    """
    V, topology = checked_mesh(V, F)
    tolerance = _number(tolerance, "tolerance")
    if not tolerance > 0:
        raise ValueError(f"tolerance must be a positive number, got {tolerance!r}")
    max_iterations = as_int(max_iterations, "max_iterations", minimum=1)
    roi = np.arange(len(V)) if roi is None else roi
    system = rigid_global_system(
        V, topology.F, handles, roi, weight, laplacian_weight, topology=topology
    )
    T = as_float_array(targets, "targets")
    if T.shape != (system["handles"].size, 3):
        raise ValueError(f"targets must have shape ({system['handles'].size}, 3), got {T.shape}")
    factor = SPDFactor(system["Q"])
    X = V.copy()
    handle_term = lambda X: system["w2"] * float(np.sum((X[system["handles"]] - T) ** 2))  # noqa: E731
    R, E = _local_step(V, X, system)
    energies = [E + handle_term(X)]
    change, k = np.inf, 0
    while k < max_iterations:
        X = V.copy()
        X[system["roi"]] = factor.solve(system["rhs"](R, T))
        R, E = _local_step(V, X, system)
        energies.append(E + handle_term(X))
        k += 1
        change = (energies[-2] - energies[-1]) / energies[-1]
        if change <= tolerance:
            break
    return RigidEditResult(
        X=X,
        rotations=R,
        rotated=system["rotated"],
        energies=np.array(energies),
        iterations=k,
        relative_change=float(change),
        converged=bool(change <= tolerance),
    )


class RigidEditIteration:
    """The rigid edit's iteration kept alive between calls, for a drag (warm starts).

    The global matrix of :func:`rigid_global_system` is factorised once, here. Each call
    starts from where the last one stopped (the positions X and the rotations that fit them),
    not from the rest mesh: a drag's consecutive targets are close, so a few iterations per
    mouse move keep up, and :meth:`converge` finishes when the mouse stops. The energy and the
    stopping criterion are those of :func:`rigid_edit_until_converged`, which starts cold
    (from the rest mesh) and so reaches the same fixed points.

    Parameters
    ----------
    V, F, handles, roi, weight, laplacian_weight : as for :func:`rigid_edit_until_converged`

    Attributes
    ----------
    X : (#V, 3) the last answer (the rest mesh at first)
    iterations : int, local/global iterations run so far, over all calls
    """

    def __init__(
        self,
        V: ArrayLike,
        F: ArrayLike,
        handles: ArrayLike,
        roi: ArrayLike | None = None,
        weight: float = 1.0,
        laplacian_weight: float = 1.0,
    ) -> None:
        V, topology = checked_mesh(V, F)
        roi = np.arange(len(V)) if roi is None else roi
        self._system = rigid_global_system(
            V, topology.F, handles, roi, weight, laplacian_weight, topology=topology
        )
        self._V = V
        self._factor = SPDFactor(self._system["Q"])
        self.iterations = 0
        self.reset()

    def reset(self, start: ArrayLike | None = None) -> None:
        """Start again from ``start`` (#V, 3), by default the rest mesh (a cold start)."""
        X = self._V.copy() if start is None else as_float_array(start, "start")
        if X.shape != self._V.shape:
            raise ValueError(f"start must have the shape of V, {self._V.shape}, got {X.shape}")
        self.X = X.copy()
        self._R, self._E = _local_step(self._V, self.X, self._system)

    def _targets(self, targets):
        T = as_float_array(targets, "targets")
        h = self._system["handles"].size
        if T.shape != (h, 3):
            raise ValueError(f"targets must have shape ({h}, 3), got {T.shape}")
        return T

    def _energy(self, E, X, T):
        return E + self._system["w2"] * float(np.sum((X[self._system["handles"]] - T) ** 2))

    def _step(self, T):
        X = self._V.copy()
        X[self._system["roi"]] = self._factor.solve(self._system["rhs"](self._R, T))
        self.X = X
        self._R, self._E = _local_step(self._V, X, self._system)
        self.iterations += 1
        return self._energy(self._E, X, T)

    def iterate(self, targets: ArrayLike, iterations: int = 3) -> np.ndarray:
        """Run ``iterations`` local/global iterations for ``targets`` from the last answer;
        returns the new positions (#V, 3)."""
        T = self._targets(targets)
        iterations = as_int(iterations, "iterations", minimum=1)
        for _ in range(iterations):
            self._step(T)
        return self.X.copy()

    def converge(
        self, targets: ArrayLike, tolerance: float = 1e-6, max_iterations: int = 2000
    ) -> RigidEditResult:
        """Iterate from the last answer until E falls by at most ``tolerance`` (relative) in
        one iteration (the criterion of :func:`rigid_edit_until_converged`)."""
        T = self._targets(targets)
        tolerance = _number(tolerance, "tolerance")
        if not tolerance > 0:
            raise ValueError(f"tolerance must be a positive number, got {tolerance!r}")
        max_iterations = as_int(max_iterations, "max_iterations", minimum=1)
        energies = [self._energy(self._E, self.X, T)]
        change, k = np.inf, 0
        while k < max_iterations:
            energies.append(self._step(T))
            k += 1
            # E = 0 (the rest pose for targets at rest) is a fixed point: nothing is left to fall
            change = (energies[-2] - energies[-1]) / energies[-1] if energies[-1] > 0 else 0.0
            if change <= tolerance:
                break
        return RigidEditResult(
            X=self.X.copy(),
            rotations=self._R,
            rotated=self._system["rotated"],
            energies=np.array(energies),
            iterations=k,
            relative_change=float(change),
            converged=bool(change <= tolerance),
        )
