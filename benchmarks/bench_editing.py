"""Benchmark: Laplacian editing on a mesh of 100,000 vertices, side by side with its peers.

The mesh is a torus of 400 x 250 vertices. Two handles (spheres of radius 0.2 around opposite
points of the outer equator): the first is dragged, the second stays (its targets are its rest
positions); the region of influence is the whole mesh. Printed, with ratios:

1. the linear editor (uniform Laplacian, the default): the factorisation in the constructor,
   then one drag (``.deform`` with new targets) against what one would write without it:
   rebuild the normal equations and call ``scipy.sparse.linalg.spsolve`` at every drag;
2. the affine fast path (``.deform_affine``: a rotation and translation of the dragged handle);
3. 10 as-rigid-as-possible iterations (``rigid=True``) against libigl's ``arap_precomputation``
   and ``arap_solve`` (``max_iter = 10``, the "spokes" energy) on the same mesh and handles
   (libigl holds the handles exactly, geolab softly with weight 10), each timed after its
   precomputation, side by side for geolab's two rigid energies: pure ARAP
   (``laplacian_weight=0``: the same energy as libigl's, a 1-ring cotangent system; the
   like-for-like comparison) and the default (the Laplacian term with rotated d_i added: a
   2-ring system);
4. with ``--candidates``: sparse factorisations of the editor's matrix (scipy's SuperLU with
   COLAMD, as spsolve uses it; with minimum degree on AᵀA + A in symmetric mode, the editor's
   fallback; with METIS's nested dissection from pymetis, what the editor uses where pymetis
   is installed; ``qdldl`` and ``cholespy`` where installed), factorisation and 3-column solve.

Each time is the best of several repeats (the machine may be shared). Agreement is checked
before any time is printed. Run with
``python benchmarks/bench_editing.py [--candidates]`` (about two minutes on one core), or
``python benchmarks/bench_editing.py --construct`` to time only the construction of one rigid
cotangent editor, ``LaplacianEditor(V, F, handles, rigid=True, laplacian="cotangent")`` (the
mesh check, the topology, the weights and the factorisations; issue 15).
"""

import argparse
import time

import numpy as np
import scipy.sparse as sp
from _timing import best_times
from scipy.sparse.linalg import spsolve

from geolab import LaplacianEditor, select_sphere, torus, uniform_laplacian

NU, NV = 400, 250


def timed(f, repeats=1):
    """(best time in seconds over ``repeats`` calls, the last result)."""
    best, out = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - start)
    return best, out


def rotation_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def spsolve_drag(V, F, handles, targets, weight):
    """One drag without an editor: build M, the normal equations, and spsolve them."""
    n = V.shape[0]
    M = uniform_laplacian(F, n)
    S = sp.csr_matrix(
        (np.ones(handles.size), (np.arange(handles.size), handles)), shape=(handles.size, n)
    )
    Q = (M.T @ M + weight**2 * (S.T @ S)).tocsc()
    rhs = M.T @ (M @ V) + weight**2 * (S.T @ targets)
    return spsolve(Q, rhs)


def candidates(Q):
    """Factorisation and solve times of the sparse candidates on the SPD matrix Q."""
    from scipy.sparse.linalg import splu

    from geolab.meshes._sparse import SPDFactor, nested_dissection_available

    B = np.random.default_rng(0).standard_normal((Q.shape[0], 3))
    rows = []

    def superlu(spec, symmetric):
        opts = dict(permc_spec=spec)
        if symmetric:
            opts.update(diag_pivot_thresh=0.0, options=dict(SymmetricMode=True))
        t_f, lu = timed(lambda: splu(Q, **opts))
        t_s, x = timed(lambda: lu.solve(B), repeats=3)
        return t_f, t_s, x

    rows.append(("scipy splu, COLAMD (spsolve's)", *superlu("COLAMD", False)))
    rows.append(("scipy splu, MMD_AT_PLUS_A, symmetric", *superlu("MMD_AT_PLUS_A", True)))
    if nested_dissection_available():
        t_f, nd = timed(lambda: SPDFactor(Q, ordering="nested_dissection"))
        t_s, x = timed(lambda: nd.solve(B), repeats=3)
        rows.append(("splu, METIS nested dissection (pymetis)", t_f, t_s, x))
    else:
        print("  pymetis not installed: nested dissection skipped")
    try:
        import qdldl
    except ImportError:
        print("  qdldl not installed: skipped")
    else:
        t_f, solver = timed(lambda: qdldl.Solver(sp.triu(Q, format="csc")))
        t_s, x = timed(
            lambda: np.stack([solver.solve(B[:, k]) for k in range(3)], axis=1), repeats=3
        )
        rows.append(("qdldl (Apache-2.0)", t_f, t_s, x))
    try:
        from cholespy import CholeskySolverD, MatrixType
    except ImportError:
        print("  cholespy not installed: skipped")
    else:
        Qc = sp.csc_matrix(Q)
        t_f, chol = timed(
            lambda: CholeskySolverD(
                Qc.shape[0],
                Qc.indptr.astype(np.int32),
                Qc.indices.astype(np.int32),
                Qc.data,
                MatrixType.CSC,
            )
        )

        def solve():
            x = np.zeros_like(B)
            chol.solve(np.ascontiguousarray(B), x)
            return x

        t_s, x = timed(solve, repeats=3)
        rows.append(("cholespy (CHOLMOD inside: LGPL)", t_f, t_s, x))
    print(f"  {'candidate':<40}{'factorise':>11}{'solve x3':>11}{'residual':>11}")
    for name, t_f, t_s, x in rows:
        res = abs(Q @ x - B).max()
        print(f"  {name:<40}{t_f:>9.2f} s{t_s * 1e3:>8.0f} ms{res:>11.1e}")


def construct(V, F, handles, repeats=3):
    """Print the best construction time of one rigid cotangent editor (nothing else)."""
    (t,) = best_times(
        lambda: LaplacianEditor(V, F, handles, rigid=True, laplacian="cotangent"), repeats=repeats
    )
    print(
        f"torus {NU} x {NV}: {V.shape[0]:,} vertices, {F.shape[0]:,} faces, "
        f"{handles.size} handle vertices"
    )
    print(
        f"LaplacianEditor(V, F, handles, rigid=True, laplacian='cotangent'): "
        f"{t:.2f} s (best of {repeats})"
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--candidates", action="store_true", help="also time the sparse factorisation candidates"
    )
    parser.add_argument(
        "--construct",
        action="store_true",
        help="time only the construction of a rigid cotangent editor",
    )
    args = parser.parse_args()

    V, F = torus(1.0, 0.35, NU, NV)
    n = V.shape[0]
    drag = select_sphere(V, V[0], 0.2)
    anchor = select_sphere(V, -V[0], 0.2)
    handles = np.concatenate([drag, anchor])
    if args.construct:
        construct(V, F, handles)
        return
    c = V[drag].mean(axis=0)
    print(
        f"torus {NU} x {NV}: {n:,} vertices, {F.shape[0]:,} faces; handles: {drag.size} "
        f"dragged + {anchor.size} fixed vertices; region: the whole mesh"
    )
    print()

    def targets_for(A, t):
        T = V[handles].copy()
        T[: drag.size] = V[drag] @ A.T + t
        return T

    # 1. the linear editor against a rebuild + spsolve per drag
    t_factor, editor = timed(lambda: LaplacianEditor(V, F, handles))
    rng = np.random.default_rng(0)
    drags = [targets_for(np.eye(3), rng.normal(0, 0.05, 3)) for _ in range(10)]
    t_drag = min(timed(lambda T=T: editor.deform(T))[0] for T in drags)
    t_spsolve, X_ref = timed(lambda: spsolve_drag(V, F, handles, drags[-1], 1.0))
    X = editor.deform(drags[-1])
    print("1. linear editor (uniform L), one drag = .deform(new targets)")
    print(f"   agreement with spsolve: max deviation {abs(X - X_ref).max():.1e}")
    print(
        f"   factorisation (constructor)       {t_factor:8.2f} s   "
        f"(ordering: {editor._factor.ordering}, fill {editor._factor.fill:,})"
    )
    print(f"   drag, geolab .deform              {t_drag * 1e3:8.1f} ms")
    print(f"   drag, rebuild + spsolve           {t_spsolve * 1e3:8.1f} ms")
    print(f"   spsolve / geolab per drag         {t_spsolve / t_drag:8.0f}x   (target >= 100x)")
    print()

    # 2. the affine fast path: only the dragged handle moves, so it is an affine map of the
    #    handle set's rest positions only when the anchor is held by the identity; use an
    #    editor whose one handle is the dragged sphere, with the anchor outside the region.
    roi = np.setdiff1d(np.arange(n), anchor)
    affine_editor = LaplacianEditor(V, F, drag, roi=roi)
    Rz = rotation_z(0.3)
    t_affine = min(
        timed(lambda k=k: affine_editor.deform_affine(Rz, c - Rz @ c + [0.0, 0.0, 0.01 * k]))[0]
        for k in range(50)
    )
    X_fast = affine_editor.deform_affine(Rz, c - Rz @ c)
    X_full = affine_editor.deform(V[drag] @ Rz.T + c - Rz @ c)
    t_full, _ = timed(lambda: affine_editor.deform(V[drag] @ Rz.T + c - Rz @ c), repeats=3)
    print("2. affine fast path, .deform_affine(A, t): one dense (|roi|, 4) @ (4, 3) product")
    print(f"   agreement with .deform: max deviation {abs(X_fast - X_full).max():.1e}")
    print(f"   drag, .deform_affine              {t_affine * 1e3:8.2f} ms   (target <= 5 ms)")
    print(
        f"   drag, .deform                     {t_full * 1e3:8.1f} ms   "
        f"({t_full / t_affine:.0f}x slower)"
    )
    print()

    # 3. ARAP: 10 local/global iterations against libigl, geolab's two rigid energies
    T_rot = targets_for(rotation_z(0.6), c - rotation_z(0.6) @ c + [0.0, 0.0, 0.3])
    modes = (("pure ARAP (laplacian_weight=0)", 0.0), ("default rigid (laplacian_weight=1)", 1.0))
    results = {}
    print("3. as-rigid-as-possible, 10 iterations")
    for name, lam in modes:
        t_pre, rigid = timed(
            lambda lam=lam: LaplacianEditor(
                V, F, handles, rigid=True, iterations=10, weight=10.0, laplacian_weight=lam
            )
        )
        t_arap, X_arap = timed(lambda rigid=rigid: rigid.deform(T_rot), repeats=3)
        E = rigid.energies
        print(
            f"   geolab {name}: energies {E[0]:.4g} -> {E[-1]:.4g}, never increasing: "
            f"{bool(np.all(np.diff(E) <= 1e-12 * E[0]))}"
        )
        results[name] = (t_pre, t_arap, X_arap)
    try:
        import igl
    except ImportError:
        print("   libigl is not installed: skipped")
    else:

        def igl_pre():
            data = igl.ARAPData()
            data.max_iter = 10
            if hasattr(igl, "ARAP_ENERGY_TYPE_SPOKES"):
                data.energy = igl.ARAP_ENERGY_TYPE_SPOKES  # Sorkine & Alexa's energy
            igl.arap_precomputation(V, F, 3, handles.astype(np.int32), data)
            return data

        t_igl_pre, data = timed(igl_pre)
        t_igl, U = timed(lambda: igl.arap_solve(T_rot, data, V.copy()), repeats=3)
        print(
            "   deviation from libigl's result, of the mesh size (soft vs hard handles, and "
            "libigl starts its first local step with the handles at their targets):"
        )
        for name, _ in modes:
            dev = abs(U - results[name][2]).max() / abs(V).max()
            print(f"     {name:<42}{dev:.1e}")
        print(f"   {'':<42}{'precompute':>12}{'ratio':>8}{'10 iterations':>15}{'ratio':>8}")
        print(
            f"   {'libigl arap_precomputation/solve':<42}{t_igl_pre:>10.2f} s{'':>8}"
            f"{t_igl:>13.2f} s"
        )
        for name, _ in modes:
            t_pre, t_arap, _ = results[name]
            print(
                f"   {'geolab ' + name:<42}{t_pre:>10.2f} s{t_pre / t_igl_pre:>7.2f}x"
                f"{t_arap:>13.2f} s{t_arap / t_igl:>7.2f}x"
            )
        print(
            "   (ratio geolab / libigl; target <= 1x on the like-for-like pure ARAP, moonshot 0.5x)"
        )
    print()

    if args.candidates:
        print("4. sparse factorisations of the linear editor's matrix (uniform L, whole mesh)")
        M = uniform_laplacian(F, n)
        s = np.zeros(n)
        s[handles] = 1.0
        candidates((M.T @ M + sp.diags(s)).tocsc())


if __name__ == "__main__":
    main()
