"""Laplacian mesh editing with soft handles, and its as-rigid-as-possible variant.

Pick handle vertices x_c with targets t_c and a region of influence Ω that contains them.
The vertices outside Ω stay where they are; those of them next to Ω (the fixed ring, the notes'
red boundary) hold the region in place. Inside Ω the editor minimises the notes' energy

    E(X) = Σ_{i∈Ω} ‖L(x_i) − d_i‖² + w² Σ_c ‖x_c − t_c‖² ,

where L is the Laplacian (the uniform one of lesson 8 by default, the cotangent one on request),
d_i = L(x̄_i) the differential coordinates of the rest mesh x̄, and w the handles' weight. The
handles are *soft*: they are pulled towards their targets rather than nailed to them.

E is quadratic in the free positions X_Ω, so its minimiser solves the normal equations

    (L_ΩΩᵀ L_ΩΩ + w² SᵀS) X_Ω = L_ΩΩᵀ (D_Ω − L_ΩR X̄_R) + w² Sᵀ T ,

with S the (#handles, |Ω|) selection of the handles and R the fixed ring. The matrix on the left
depends on the mesh, the region and the handles only: it is factorised once, in the
constructor, and every :meth:`LaplacianEditor.deform` is two triangular solves. When the whole
handle moves by one affine map x ↦ A x + t the targets are linear in the 12 numbers of (A, t),
so the response to each of them can be computed once; :meth:`~LaplacianEditor.deform_affine`
then costs a dense (|Ω|, 4) @ (4, 3) product and no solve (a live drag of the handle).

With ``rigid=True`` a rigidity term joins E (Sorkine & Alexa, "As-Rigid-As-Possible Surface
Modeling", SGP 2007): every vertex i of Ω and of its ring gets a rotation R_i, and

    E_rigid = Σ_i Σ_{j∈N_i} w_ij ‖(x_i − x_j) − R_i (x̄_i − x̄_j)‖² ,

with their cotangent weights w_ij = ½(cot α_ij + cot β_ij). The differential coordinates turn
with their vertex (R_i d_i in place of d_i), so that a rigid motion of the handles has a rigid
motion of the mesh as its exact, zero-energy answer. E is then minimised by alternation: the
*local step* finds every R_i for fixed X (all 3 × 3 problems at once: a vectorised polar
decomposition, and a batched SVD where a reflection has to be turned into a rotation), the
*global step* solves for X with the R_i fixed, with the same factorised matrix.
Each step minimises E over its own unknowns exactly, so E never increases.

The keyword ``laplacian_weight`` λ ≥ 0 (default 1) scales the Laplacian term,

    E(X) = λ Σ_{i∈Ω} ‖L(x_i) − R_i d_i‖² + E_rigid + w² Σ_c ‖x_c − t_c‖²

(R_i = I for the linear editor, which has no E_rigid). With ``rigid=True`` and λ = 0 what is left
is Sorkine & Alexa's energy alone (libigl's "spokes" ARAP) with soft handles: its global matrix
2 L_c,ΩΩ + w² SᵀS has the 1-ring pattern of the cotangent Laplacian instead of the 2-ring one
of λ L_ΩΩᵀ L_ΩΩ + 2 L_c,ΩΩ + w² SᵀS (on a 100,000-vertex torus: a quarter of the fill, a fifth
of the time to factorise, a third of the time to solve). The linear editor needs λ > 0 (at
λ = 0 nothing but the handles would be left in E); there λ only trades against w²
(λ E_L + w² E_h has the minimiser of E_L + (w²/λ) E_h).

Examples
--------
>>> import numpy as np
>>> from geolab.meshes.primitives import grid_patch
>>> from geolab.meshes.selection import select_sphere
>>> V, F = grid_patch(8, 8)
>>> handle = select_sphere(V, [0.5, 0.5, 0.0], 0.13)
>>> editor = LaplacianEditor(V, F, handle, roi=select_sphere(V, [0.5, 0.5, 0.0], 0.4))
>>> V1 = editor.deform(V[handle] + [0.0, 0.0, 0.2])      # lift the handle by 0.2
>>> bool(V1[handle, 2].min() > 0.1), float(abs(V1[0] - V[0]).max())   # a corner stays
(True, 0.0)
>>> float(abs(editor.deform(V[handle]) - V).max()) < 1e-12           # targets at rest
True
>>> arap = LaplacianEditor(V, F, handle, rigid=True, laplacian_weight=0.0)  # pure ARAP
>>> V2 = arap.deform(V[handle] + [0.0, 0.0, 0.2])
>>> arap.energy["laplacian"], bool(arap.energies[-1] < arap.energies[0])
(0.0, True)
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from ..checks import as_bool, as_choice, as_float_array, as_int, as_positive, checked_mesh
from ._sparse import SPDFactor
from .connectivity import _adjacency
from .laplacian import cotangent_weights, laplacian_of_weights, uniform_laplacian
from .rotations import best_rotations
from .selection import _ring_of, as_index_set

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray
    from scipy.sparse import csr_matrix

__all__ = ["LaplacianEditor", "best_rotations"]


def _as_handles(handles, n):
    """Handle indices in the caller's order (the targets' rows follow it), no repeats."""
    arr = np.asarray(handles)
    if arr.dtype == bool:
        return as_index_set(arr, n, "handles")
    arr = np.atleast_1d(arr)
    if arr.size == 0:
        raise ValueError("handles is empty: the editor needs at least one handle vertex")
    unique = as_index_set(arr, n, "handles")
    arr = arr.reshape(-1).astype(np.int64)
    if unique.size != arr.size:
        values, counts = np.unique(arr, return_counts=True)
        raise ValueError(
            f"handles repeats the vertex {int(values[counts > 1][0])}: each handle "
            f"vertex may appear once"
        )
    return arr


class LaplacianEditor:
    """Laplacian mesh editing, factorised once for a mesh, a region and a handle set.

    Parameters
    ----------
    V : (#V, 3) float array
        The rest mesh x̄.
    F : (#F, 3) int array
        A valid triangle mesh (:func:`geolab.check_mesh`).
    handles : sequence of int or (#V,) bool mask
        The handle vertices x_c; the rows of ``targets`` follow this order.
    roi : sequence of int or (#V,) bool mask, optional
        The region of influence Ω; it must contain every handle. By default the whole mesh.
    weight : float, > 0
        The handles' weight w in E(X).
    rigid : bool
        Add the as-rigid-as-possible term and iterate local/global steps.
    iterations : int, ≥ 1
        Local/global iterations of a rigid edit.
    laplacian : {"uniform", "cotangent"}
        The L of the Laplacian term: the notes' uniform one, or the cotangent Laplacian.
    laplacian_weight : float, ≥ 0
        The factor λ of the Laplacian term, E = λ Σ_i ‖L(x_i) − R_i d_i‖² + E_rigid + w² E_h.
        0 is allowed with ``rigid=True`` only: pure as-rigid-as-possible editing (Sorkine &
        Alexa's energy with soft handles, a 1-ring global system; ``laplacian`` is then unused).

    Attributes
    ----------
    handles, roi, ring : int64 arrays
        The handles, the region Ω (sorted) and its fixed ring (sorted).
    energy : dict
        The terms of E for the last result: ``"laplacian"`` (with its factor λ), ``"handles"``,
        ``"rigid"`` (with ``rigid=True``) and their ``"total"``. At rest (before any edit) all
        are 0.
    energies : list of float
        With ``rigid=True``, the total E of the rest mesh (the starting guess, handles not yet at
        their targets) and after every iteration of the last edit, each iteration one local and
        one global step (never increasing); ``[]`` for a linear editor.

    Raises
    ------
    ValueError
        Before any work: no handles, a handle outside ``roi``, a part of the region with neither
        a handle nor a fixed neighbour (nothing pins it), a non-positive ``weight``, an unknown
        ``laplacian``, a negative or non-finite ``laplacian_weight`` (or 0 without ``rigid``),
        or an invalid mesh.

    Notes
    -----
    What is fixed and what changes. The set-up (the rest mesh, the handles, the region, the
    factorised matrix and every array derived from them) is fixed when the editor is built: its
    attributes cannot be set and its arrays are read-only, so one editor can serve any number of
    drags. The one piece of mutable state is the record of the last result, which every
    :meth:`deform` and :meth:`deform_affine` overwrites and :attr:`energy` and
    :attr:`energies` read; it never changes what the next deform computes (a rigid edit always
    starts at the rest mesh).

    Built once per editor: one mesh check (:func:`geolab.check_mesh`, which also sorts the
    edges once, :class:`geolab.MeshTopology`), one set of cotangent weights, one factorisation.
    """

    __slots__ = (
        "_F",
        "_L_rows",
        "_V",
        "_Y0",
        "_Z",
        "_b0",
        "_d",
        "_factor",
        "_handles",
        "_hl",
        "_iterations",
        "_lam",
        "_laplacian",
        "_last",
        "_rig",
        "_rigid",
        "_ring",
        "_roi",
        "_weight",
    )

    # the slots' types, for the type checker (each is set once, in __init__; _Y0 and _Z are
    # None on a rigid editor and _rig on a linear one, which never read them)
    _V: NDArray[np.float64]
    _F: NDArray[np.int64]
    _handles: NDArray[np.int64]
    _roi: NDArray[np.int64]
    _ring: NDArray[np.int64]
    _weight: float
    _rigid: bool
    _iterations: int
    _laplacian: Literal["uniform", "cotangent"]
    _lam: float
    _factor: SPDFactor
    _L_rows: csr_matrix
    _d: NDArray[np.float64]
    _b0: NDArray[np.float64]
    _hl: NDArray[np.int64]
    _Y0: NDArray[np.float64]
    _Z: NDArray[np.float64]
    _rig: dict[str, Any]
    _last: dict[str, Any]

    def __init__(
        self,
        V: ArrayLike,
        F: ArrayLike,
        handles: ArrayLike,
        roi: ArrayLike | None = None,
        weight: float = 1.0,
        rigid: bool = False,
        iterations: int = 10,
        laplacian: Literal["uniform", "cotangent"] = "uniform",
        laplacian_weight: float = 1.0,
    ) -> None:
        from scipy.sparse import csr_matrix, diags

        V, topology = checked_mesh(V, F)  # the one check and the one sort of the edges
        V = V.copy()  # the editor's own, read-only copies (topology.F is)
        F = topology.F
        n = V.shape[0]
        handles = _as_handles(handles, n).copy()
        roi = np.arange(n, dtype=np.int64) if roi is None else as_index_set(roi, n, "roi")
        w = as_positive(weight, "weight")
        rigid = as_bool(rigid, "rigid")
        iterations = as_int(iterations, "iterations", minimum=1)
        laplacian = as_choice(laplacian, "laplacian", ("uniform", "cotangent"))
        lam = as_float_array(laplacian_weight, "laplacian_weight")
        if lam.shape != () or not lam >= 0:
            raise ValueError(f"laplacian_weight must be a number >= 0, got {laplacian_weight!r}")
        lam = float(lam)
        if lam == 0.0 and not rigid:
            raise ValueError(
                "laplacian_weight = 0 needs rigid=True: the linear editor's energy "
                "would keep the handles' term only, which pins nothing else"
            )
        inside = np.zeros(n, dtype=bool)
        inside[roi] = True
        if not np.all(inside[handles]):
            v = int(handles[~inside[handles]][0])
            raise ValueError(
                f"handles: vertex {v} lies outside the region of influence roi; "
                f"every handle must belong to roi"
            )
        adjacency = _adjacency(topology)
        ring = _ring_of(adjacency, roi)
        self._check_pinned(adjacency, n, roi, inside, handles)

        pos = np.full(n, -1, dtype=np.int64)
        pos[roi] = np.arange(roi.size)
        hl = pos[handles]
        w2 = float(w) ** 2
        W = Lc = None  # the cotangent weights, built once if needed
        if rigid or laplacian == "cotangent":
            W = cotangent_weights(V, F, topology=topology)
            Lc = laplacian_of_weights(W)
        L = uniform_laplacian(F, n, topology=topology) if laplacian == "uniform" else Lc
        assert L is not None  # Lc is built whenever the Laplacian is the cotangent one
        L_rows = csr_matrix(L[roi])
        A = csr_matrix(L_rows[:, roi])
        s = np.zeros(roi.size)
        s[hl] = w2
        if lam == 0.0:  # pure ARAP: no Laplacian term, a 1-ring system
            Q = diags(s).tocsc()
        elif lam == 1.0:
            Q = (A.T @ A + diags(s)).tocsc()
        else:
            Q = (lam * (A.T @ A) + diags(s)).tocsc()
        d = L_rows @ V
        rig = None
        if rigid:
            rig = self._rigid_setup(V, roi, ring, W, Lc)
            Q = Q + 2.0 * rig.pop("Lc_oo")
            rig["AT"] = csr_matrix(A.T)
            V_ring_only = V.copy()
            V_ring_only[roi] = 0.0
            rig["g"] = L_rows @ V_ring_only  # L_ΩR x̄_R, the fixed ring's share of L(x_i)
        factor = SPDFactor(Q)
        b0 = A.T @ (A @ V[roi])
        if lam != 1.0:
            b0 = lam * b0
        if not rigid:  # the responses to the 12 affine parameters of the handle, and to rest
            H = np.zeros((roi.size, 4))
            H[hl, :3] = V[handles]
            H[hl, 3] = 1.0
            sol = factor.solve(np.hstack([b0, w2 * H]))
            Y0, Z = sol[:, :3], sol[:, 3:]
        else:
            Y0 = Z = None
        for name, value in (
            ("_V", V),
            ("_F", F),
            ("_handles", handles),
            ("_roi", roi),
            ("_ring", ring),
            ("_weight", float(w)),
            ("_rigid", bool(rigid)),
            ("_iterations", iterations),
            ("_laplacian", laplacian),
            ("_lam", lam),
            ("_factor", factor),
            ("_L_rows", L_rows),
            ("_d", d),
            ("_b0", b0),
            ("_hl", hl),
            ("_Y0", Y0),
            ("_Z", Z),
            ("_rig", rig),
        ):
            if isinstance(value, np.ndarray):
                value.setflags(write=False)
            object.__setattr__(self, name, value)
        # the one mutable piece: the record of the last result (see Notes)
        object.__setattr__(self, "_last", {"X": V, "T": V[handles], "energy": None, "energies": []})

    def __setattr__(self, name, value):
        raise AttributeError(
            f"a LaplacianEditor's set-up is fixed: make a new editor instead of setting {name!r}"
        )

    def _record(self, **result):
        """Overwrite the record of the last result (the editor's one mutable state)."""
        self._last.clear()
        self._last.update({"energy": None, "energies": []}, **result)

    # -- set-up -------------------------------------------------------------------------------

    @staticmethod
    def _check_pinned(Adj, n, roi, inside, handles):
        """Every connected part of Ω needs a handle or a fixed neighbour, else E has no minimum."""
        from scipy.sparse.csgraph import connected_components

        A_roi = Adj[roi][:, roi]
        n_parts, label = connected_components(A_roi, directed=False)
        pos = np.full(n, -1, dtype=np.int64)
        pos[roi] = np.arange(roi.size)
        pinned = np.zeros(n_parts, dtype=bool)
        pinned[label[pos[handles]]] = True
        outside = (~inside).astype(float)
        touches = (Adj[roi] @ outside) > 0
        pinned[label[touches]] = True
        if not np.all(pinned):
            part = int(np.flatnonzero(~pinned)[0])
            members = roi[label == part]
            raise ValueError(
                f"roi has a connected part ({members.size} vertices, among them "
                f"vertex {int(members[0])}) with no handle and no fixed neighbour: "
                f"nothing pins it, so its position is undetermined"
            )

    @staticmethod
    def _rigid_setup(V, roi, ring, W, Lc):
        """The constant pieces of the rigidity term: weights, rest edges, the block of L_c."""
        from scipy.sparse import csr_matrix, vstack

        n = V.shape[0]
        sub = np.union1d(roi, ring)  # every vertex with a rotation: Ω and its ring
        W_sub = csr_matrix(W[sub])  # rows: sub, columns: all vertices
        rows = np.repeat(sub, np.diff(W_sub.indptr))
        cols = W_sub.indices
        wdiff = W_sub.data[:, None] * (V[rows] - V[cols])  # w_ij (x̄_i − x̄_j), per entry
        p = np.stack(
            [np.bincount(rows, weights=wdiff[:, k], minlength=n)[sub] for k in range(3)], axis=1
        )  # p_i = Σ_j w_ij (x̄_i − x̄_j)
        K = vstack(
            [
                csr_matrix((wdiff[:, k], W_sub.indices, W_sub.indptr), shape=W_sub.shape)
                for k in range(3)
            ],
            format="csr",
        )  # (3 |sub|, #V): K_0, K_1, K_2 stacked
        rest = float(
            np.sum(W_sub.data * np.einsum("ij,ij->i", V[rows] - V[cols], V[rows] - V[cols]))
        )
        sub_pos = np.full(n, -1, dtype=np.int64)
        sub_pos[sub] = np.arange(sub.size)
        W_o = csr_matrix(W[roi])
        # the spokes (i, j), i ∈ sub, for Σ w_ij ‖x_i − x_j‖²: an edge with both ends in sub
        # once (i < j) with weight 2 w_ij, an edge leaving sub once with w_ij
        in_sub = np.zeros(n, dtype=bool)
        in_sub[sub] = True
        both = in_sub[cols]
        once = ~both | (rows < cols)
        edge_w = np.where(both, 2.0, 1.0)[once] * W_sub.data[once]
        # Ω's rows among sub's: a slice (views, no gathers) when the ring is empty
        roi_in_sub = slice(None) if sub.size == roi.size else sub_pos[roi]
        return {
            "sub": sub,
            "e_rows": rows[once],
            "e_cols": cols[once],
            "e_w": edge_w,
            "p": p,
            "K": K,
            "rest": rest,
            "Lc_oo": Lc[roi][:, roi],
            "roi_in_sub": roi_in_sub,
            "p_roi": p[roi_in_sub],
            "V_roi": V[roi],
            "W_os": csr_matrix(W_o[:, sub]),
            "ring_rhs": 2.0 * (W_o[:, ring] @ V[ring]),
            "Vsub": V[sub],
        }

    # -- read-only attributes -----------------------------------------------------------------

    @property
    def V(self) -> NDArray[np.float64]:
        """The rest mesh x̄, shape (#V, 3) (read-only)."""
        return self._V

    @property
    def F(self) -> NDArray[np.int64]:
        """The faces, shape (#F, 3) (read-only)."""
        return self._F

    @property
    def handles(self) -> NDArray[np.int64]:
        """The handle vertices, in targets' order."""
        return self._handles

    @property
    def roi(self) -> NDArray[np.int64]:
        """The region of influence Ω, sorted."""
        return self._roi

    @property
    def ring(self) -> NDArray[np.int64]:
        """The fixed ring around Ω, sorted."""
        return self._ring

    @property
    def weight(self) -> float:
        """The handles' weight w."""
        return self._weight

    @property
    def rigid(self) -> bool:
        """Whether the rigidity term is used."""
        return self._rigid

    @property
    def iterations(self) -> int:
        """Local/global iterations."""
        return self._iterations

    @property
    def laplacian(self) -> Literal["uniform", "cotangent"]:
        """``"uniform"`` or ``"cotangent"``: the Laplacian of the Laplacian term."""
        return self._laplacian

    @property
    def laplacian_weight(self) -> float:
        """The Laplacian term's factor λ."""
        return self._lam

    @property
    def energy(self) -> dict[str, float]:
        """The terms of E(X) for the last result (a new dict each time)."""
        last = self._last
        if last["energy"] is None:
            X = last["X"] if last["X"] is not None else last["make_X"]()
            last["energy"] = self.energy_of(X, last["T"])
        return dict(last["energy"])

    @property
    def energies(self) -> list[float]:
        """Total E of the starting guess and after each iteration of the last rigid edit."""
        return list(self._last["energies"])

    # -- editing ------------------------------------------------------------------------------

    def _check_targets(self, targets):
        T = as_float_array(targets, "targets")
        h = self._handles.size
        if T.shape != (h, 3):
            raise ValueError(
                f"targets must hold one 3-D point per handle, shape ({h}, 3), got shape {T.shape}"
            )
        return T

    def _full(self, X_roi):
        if self._roi.size == self._V.shape[0]:  # the whole mesh: roi is 0, 1, ..., #V-1
            return np.ascontiguousarray(X_roi)
        X = self._V.copy()
        X[self._roi] = X_roi
        return X

    def deform(self, targets: ArrayLike) -> NDArray[np.float64]:
        """The edited mesh for handle targets t_c, shape (#V, 3).

        Parameters
        ----------
        targets : (#handles, 3) float array
            One target per handle, in the order of ``handles``.

        Returns
        -------
        V_new : (#V, 3) float64 array
            Vertices outside ``roi`` keep their rest positions.
        """
        T = self._check_targets(targets)
        rhs_h = np.zeros((self._roi.size, 3))
        rhs_h[self._hl] = self._weight**2 * T
        if not self._rigid:
            X = self._full(self._factor.solve(self._b0 + rhs_h))
            self._record(X=X, T=T)
            return X.copy()
        X = np.array(self._V)  # start at rest, as libigl's arap_solve does
        R, C_rig, C_lap, ell = self._local_step(X)
        terms = self._rigid_terms(X, T, R, C_rig, C_lap, ell)
        energies = [terms["total"]]
        for _ in range(self._iterations):
            X = self._global_step(R, rhs_h)
            R, C_rig, C_lap, ell = self._local_step(X)
            terms = self._rigid_terms(X, T, R, C_rig, C_lap, ell)
            energies.append(terms["total"])
        self._record(X=X, T=T, energy=terms, energies=energies)
        return X.copy()

    def deform_affine(self, A: ArrayLike, t: ArrayLike | None = None) -> NDArray[np.float64]:
        """The edited mesh when every handle vertex moves by x ↦ A x + t, shape (#V, 3).

        For the linear editor no system is solved: the responses to the 12 parameters of (A, t)
        were computed in the constructor, and X_Ω = Y_0 + w² Z [Aᵀ; tᵀ] is one dense product of
        shapes (|Ω|, 4) and (4, 3). A rigid editor computes the targets A x̄_c + t and runs
        :meth:`deform`. To turn the handle by a rotation Rot about a point c, pass
        ``A = Rot`` and ``t = c − Rot @ c``.

        Parameters
        ----------
        A : (3, 3) float array
        t : (3,) float array, optional (default 0)
        """
        A = as_float_array(A, "A")
        if A.shape != (3, 3):
            raise ValueError(f"A must be a 3 x 3 matrix, got shape {A.shape}")
        t = np.zeros(3) if t is None else as_float_array(t, "t")
        if t.shape != (3,):
            raise ValueError(f"t must be a 3-D vector, shape (3,), got shape {t.shape}")
        if self._rigid:
            return self.deform(self._V[self._handles] @ A.T + t)
        G = np.vstack([A.T, t[None, :]])
        X_roi = self._Z @ G
        X_roi += self._Y0
        T = self._V[self._handles] @ A.T + t
        # the energy is computed only if asked for, from (A, t): the caller may change X
        self._record(X=None, T=T, make_X=lambda: self._full(self._Y0 + self._Z @ G))
        return self._full(X_roi)

    # -- the rigid iteration ------------------------------------------------------------------

    def _rotated_d(self, R):
        return np.einsum("kij,kj->ki", R[self._rig["roi_in_sub"]], self._d)

    def _global_step(self, R, rhs_h):
        rig = self._rig
        lam = self._lam
        if lam == 0.0:
            rhs = 0.0
        else:
            rhs = rig["AT"] @ (self._rotated_d(R) - rig["g"])
            if lam != 1.0:
                rhs = lam * rhs
        # Σ_j w_kj (R_k + R_j)(x̄_k − x̄_j) for k in Ω, from the per-vertex pieces
        Rk = R[rig["roi_in_sub"]]
        first = np.einsum("kij,kj->ki", Rk, rig["p_roi"])
        WR = (rig["W_os"] @ R.reshape(-1, 9)).reshape(-1, 3, 3)
        second = np.einsum("kij,kj->ki", WR, rig["V_roi"])
        third = rig["W_os"] @ np.einsum("kij,kj->ki", R, rig["Vsub"])
        rhs = rhs + first + second - third + rig["ring_rhs"] + rhs_h
        return self._full(self._factor.solve(rhs))

    def _local_step(self, X):
        """Best rotations for the current X; also the covariances and L X for the energy."""
        rig = self._rig
        Xs = X[rig["sub"]]
        # K = [K_0; K_1; K_2] stacked: one sparse product gives (K_k X)_i = Σ_j w_ij ē_ij,k x_j
        KX = (rig["K"] @ X).reshape(3, -1, 3).transpose(1, 2, 0)  # Σ_j w_ij x_j ē_ijᵀ
        C_rig = Xs[:, :, None] * rig["p"][:, None, :]
        C_rig -= KX  # Σ_j w_ij e_ij ē_ijᵀ
        if self._lam == 0.0:
            return best_rotations(C_rig), C_rig, None, None
        ell = self._L_rows @ X  # L(x_i), i ∈ Ω
        C_lap = ell[:, :, None] * self._d[:, None, :]  # L(x_i) d_iᵀ
        C = C_rig.copy()
        C[rig["roi_in_sub"]] += C_lap if self._lam == 1.0 else self._lam * C_lap
        return best_rotations(C), C_rig, C_lap, ell

    def _rigid_terms(self, X, T, R, C_rig, C_lap, ell):
        rig = self._rig
        e = X[rig["e_rows"]] - X[rig["e_cols"]]
        moved = float(rig["e_w"] @ np.einsum("ij,ij->i", e, e))
        rigid = moved - 2.0 * float(np.sum(R * C_rig)) + rig["rest"]
        lap = 0.0 if ell is None else self._lam * float(np.sum((ell - self._rotated_d(R)) ** 2))
        handles = self._weight**2 * float(np.sum((X[self._handles] - T) ** 2))
        return {
            "laplacian": lap,
            "handles": handles,
            "rigid": rigid,
            "total": lap + handles + rigid,
        }

    def energy_of(self, X: ArrayLike, targets: ArrayLike) -> dict[str, float]:
        """The terms of E for positions X (#V, 3) and handle targets (#handles, 3).

        For a rigid editor the rotations are the best ones for X (a local step), so this is
        min over the R_i of E(X, R).
        """
        X = as_float_array(X, "X")
        if X.shape != self._V.shape:
            raise ValueError(f"X must have the shape of V, {self._V.shape}, got {X.shape}")
        T = self._check_targets(targets)
        if self._rigid:
            return self._rigid_terms(X, T, *self._local_step(X))
        lap = self._lam * float(np.sum((self._L_rows @ X - self._d) ** 2))
        handles = self._weight**2 * float(np.sum((X[self._handles] - T) ** 2))
        return {"laplacian": lap, "handles": handles, "total": lap + handles}
