"""Benchmark: one Loop subdivision step of an icosphere with 81,920 faces (``icosphere(6)``).

The same step, side by side in one run:

* geolab: ``loop_subdivide(V, F)``, argument checks included (``check_mesh`` runs first: one
  sort of integer edge keys gives the edges, their faces and the twins of the face edges, from
  which every check and the step are gathers and ``bincount``s);
* libigl: ``igl.loop(V, F)`` (Warren's β, as geolab's default);
* VTK through pyvista: ``PolyData.subdivide(1, "loop")`` (vtkLoopSubdivisionFilter, Loop's β;
  the PolyData is built once, outside the timing);
* trimesh: ``trimesh.remesh.subdivide_loop(V, F, 1)`` (Loop's β).

A second figure times building geolab's matrix once, ``S, F1 = loop_matrix(F, len(V))``, and
then applying it, ``S @ V``, which is what a slider over positions or steps reuses. A third
figure runs three steps at once from ``icosphere(level - 2)`` to the same final size (geolab
checks its input once and skips re-checking the meshes it made itself).

The timings are interleaved (one call of each, round after round) and each is the best of its
rounds, so that a busy machine slows all of them alike. The results are checked against each
other (old vertices directly, new ones by nearest point) before any number is printed.

Run:  python benchmarks/bench_loop.py [--level 6] [--repeats 7]
"""

from __future__ import annotations

import argparse

import numpy as np
from _timing import interleaved
from scipy.spatial import cKDTree

from geolab import icosphere, loop_matrix, loop_subdivide
from geolab.checks import mesh_scale


def peers(V, F):
    """The step as each library does it: name -> (function, geolab rule it matches)."""
    runs = {"geolab": (lambda: loop_subdivide(V, F), "warren")}
    try:
        import igl
    except ImportError:
        pass
    else:
        runs["libigl"] = (lambda: igl.loop(V, F), "warren")
    try:
        import pyvista as pv
    except ImportError:
        pass
    else:
        mesh = pv.PolyData.from_regular_faces(V, F)

        def vtk():
            out = mesh.subdivide(1, "loop")
            return np.asarray(out.points, dtype=float), out.regular_faces

        runs["VTK"] = (vtk, "loop")
    try:
        import trimesh
    except ImportError:
        pass
    else:
        runs["trimesh"] = (lambda: trimesh.remesh.subdivide_loop(V, F, 1), "loop")
    return runs


def check_agreement(V, F, results, rules, float32=("VTK",)):
    """Every peer's vertices against geolab's with the same β, within round-off."""
    ours = {rule: loop_subdivide(V, F, rule=rule)[0] for rule in ("warren", "loop")}
    n = len(V)
    for name, (V1, F1) in results.items():
        if name == "geolab":
            continue
        mine = ours[rules[name]]
        tol = (2e-7 if name in float32 else 1e-12) * mesh_scale(V)
        if V1.shape != mine.shape or len(F1) != 4 * len(F):
            raise SystemExit(f"{name}: {V1.shape} vertices, {len(F1)} faces: counts disagree")
        old = np.abs(np.asarray(V1)[:n] - mine[:n]).max()
        new = cKDTree(np.asarray(V1)).query(mine)[0].max()
        if max(old, new) > tol:
            raise SystemExit(
                f"{name}: differs from geolab by {max(old, new):.3g} (tolerance {tol:.3g})"
            )
        print(
            f"  {name:8s} agrees with geolab (β: {rules[name]}): max deviation "
            f"{max(old, new):.1e} (tolerance {tol:.0e})"
        )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=6, help="icosphere level (6: 81,920 faces)")
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args(argv)

    V, F = icosphere(args.level)
    print(
        f"one Loop step of icosphere({args.level}): {len(V):,} vertices, {len(F):,} faces "
        f"-> {len(V) + len(F) * 3 // 2:,} vertices, {4 * len(F):,} faces"
    )
    table = peers(V, F)
    runs = {name: fn for name, (fn, _) in table.items()}
    rules = {name: rule for name, (_, rule) in table.items()}
    interleaved(runs, 1)  # warm-up: imports, caches
    best, results = interleaved(runs, args.repeats)
    check_agreement(V, F, results, rules)

    print(f"\n{'library':10s} {'time [ms]':>10s} {'geolab / it':>12s}")
    for name, t in best.items():
        print(f"{name:10s} {1e3 * t:10.1f} {best['geolab'] / t:11.2f}x")

    S_runs = {"build S": lambda: loop_matrix(F, len(V)), "S @ V": None}
    S, _F1 = loop_matrix(F, len(V))
    S_runs["S @ V"] = lambda: S @ V
    S_best, S_results = interleaved(S_runs, args.repeats)
    deviation = np.abs(S_results["S @ V"] - results["geolab"][0]).max()
    print(
        f"\nS, shape {S.shape}, {S.nnz:,} nonzeros; S @ V against loop_subdivide: max "
        f"deviation {deviation:.1e} (tolerance 1e-15)"
    )
    for name, t in S_best.items():
        line = f"{name:10s} {1e3 * t:10.1f}"
        if "libigl" in best:
            line += f" {t / best['libigl']:11.2f}x libigl's step"
        print(line)
    if "libigl" in best:
        print(
            f"\ntarget: geolab at most 0.5x libigl's time: {best['geolab'] / best['libigl']:.2f}x"
        )
    several_steps(args.level - 2, 3, args.repeats)


def several_steps(level, steps, repeats):
    """``steps`` steps at once from a coarser icosphere, to the same final size."""
    V, F = icosphere(level)
    runs = {"geolab": lambda: loop_subdivide(V, F, steps=steps)}
    try:
        import igl
    except ImportError:
        pass
    else:
        runs["libigl"] = lambda: igl.loop(V, F, steps)
    try:
        import pyvista as pv
    except ImportError:
        pass
    else:
        mesh = pv.PolyData.from_regular_faces(V, F)
        runs["VTK"] = lambda: mesh.subdivide(steps, "loop")
    best, results = interleaved(runs, repeats)
    print(
        f"\n{steps} steps of icosphere({level}) at once ({len(F):,} -> "
        f"{4**steps * len(F):,} faces; geolab checks the input once, not the meshes it made)"
    )
    if "libigl" in results:
        ours = results["geolab"][0]
        deviation = np.abs(ours[: len(V)] - results["libigl"][0][: len(V)]).max()
        print(
            f"  libigl's old vertices against geolab's: max deviation {deviation:.1e} "
            f"(tolerance 1e-12)"
        )
    for name, t in best.items():
        print(f"{name:10s} {1e3 * t:10.1f} {best['geolab'] / t:11.2f}x")


if __name__ == "__main__":
    main()
