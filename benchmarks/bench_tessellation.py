"""Benchmark: tessellating a bicubic NURBS surface (20 x 20 control points) into triangles.

Three ways to get the same (V, F) mesh from the same surface, side by side (and, for the
polynomial B-spline surface on the same net, geolab's ``BSplineSurface.tessellate`` against
``NdBSpline`` on P):

* geolab: ``NurbsSurface.tessellate(nu, nv)`` (basis matrices on the grid, two matrix
  products, one division; quads split into triangles with numpy).
* scipy: ``scipy.interpolate.NdBSpline`` on the homogeneous net (w P, w), evaluated at the
  nu * nv grid points (4 components), divided by the weight, plus the same numpy triangles.
* geomdl: ``NURBS.Surface`` with its ``TriangularTessellate`` (pure Python). It is slow, so by
  default it runs at a smaller grid, and geolab is timed at that grid too for a like-for-like
  ratio; ``--full`` also runs it (once) at the full size.

Each timing is the best of several repeats, the candidates taking turns
(``_timing.best_times``). The meshes are checked to agree before any number
is printed.

Run:  python benchmarks/bench_tessellation.py [--full] [--samples 200] [--geomdl-samples 50]
"""

from __future__ import annotations

import argparse

import numpy as np
from _timing import best_times
from scipy.interpolate import NdBSpline

from geolab import BSplineSurface, NurbsSurface, clamped_knots, grid_quads, quads_to_triangles


def make_surface(n=20, p=3, seed=0):
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    P = np.stack([x, y, 0.2 * rng.standard_normal(x.shape)], axis=-1)
    w = rng.uniform(0.5, 2.0, (n, n))
    return NurbsSurface(P, w, p, p, clamped_knots(n, p), clamped_knots(n, p))


def scipy_tessellate(S, nu, nv):
    """NdBSpline on the combined net: (w P, w) then a division for a NURBS surface, P for a
    B-spline surface."""
    rational = isinstance(S, NurbsSurface)
    net = S.homogeneous_points if rational else S.P
    spline = NdBSpline((S.knots_u, S.knots_v), net, (S.p, S.q))

    def run():
        u = np.linspace(*S.domain_u, nu)
        v = np.linspace(*S.domain_v, nv)
        uu, vv = np.meshgrid(u, v, indexing="ij")
        A = spline(np.column_stack([uu.ravel(), vv.ravel()]))
        V = A[:, :3] / A[:, 3:] if rational else A
        return V, quads_to_triangles(grid_quads(nu, nv))

    return run


def geomdl_tessellate(S, n):
    from geomdl import NURBS, tessellate

    def run():
        surf = NURBS.Surface()
        surf.degree_u, surf.degree_v = S.p, S.q
        n1, m1 = S.P.shape[:2]
        surf.set_ctrlpts(S.homogeneous_points.reshape(-1, 4).tolist(), n1, m1)
        surf.knotvector_u = S.knots_u.tolist()
        surf.knotvector_v = S.knots_v.tolist()
        surf.tessellator = tessellate.TriangularTessellate()
        surf.sample_size = n
        surf.tessellate()
        V = np.array([vertex.data for vertex in surf.vertices])
        F = np.array([face.vertex_ids for face in surf.faces])
        return V, F

    return run


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--samples", type=int, default=200, help="grid size n (n x n)")
    parser.add_argument("--geomdl-samples", type=int, default=50, help="geomdl's grid size")
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--full", action="store_true", help="also run geomdl at --samples")
    args = parser.parse_args()
    n, ng = args.samples, args.geomdl_samples
    S = make_surface()
    print(
        f"bicubic NURBS surface, {S.P.shape[0]}x{S.P.shape[1]} control points, "
        f"{n}x{n} samples -> {2 * (n - 1) ** 2} triangles; best of {args.repeats}"
    )

    B = BSplineSurface(S.P, S.p, S.q, S.knots_u, S.knots_v)
    runs = {
        "geo": lambda: S.tessellate(n, n),
        "sci": scipy_tessellate(S, n, n),
        "geo_b": lambda: B.tessellate(n, n),
        "sci_b": scipy_tessellate(B, n, n),
        "geo_small": lambda: S.tessellate(ng, ng),
    }
    out = {key: run() for key, run in runs.items()}  # checked before anything is timed
    V, F = out["geo"]
    dev_sci = np.abs(V - out["sci"][0]).max()
    assert dev_sci < 1e-12 and np.array_equal(F, out["sci"][1]), dev_sci
    dev_b = np.abs(out["geo_b"][0] - out["sci_b"][0]).max()
    assert dev_b < 1e-12 and np.array_equal(out["geo_b"][1], out["sci_b"][1]), dev_b
    gml = geomdl_tessellate(S, ng)
    Vm, Fm = gml()
    Vg, Fg = out["geo_small"]
    dev_gml = np.abs(Vg - Vm).max()
    assert dev_gml < 1e-12 and np.array_equal(Fg, Fm), dev_gml
    t_geo, t_sci, t_geo_b, t_sci_b, t_geo_small = best_times(*runs.values(), repeats=args.repeats)
    (t_gml,) = best_times(gml, repeats=2)

    rows = [
        (f"geolab      {n}x{n}", t_geo, "1"),
        (f"scipy NdBSpline {n}x{n}", t_sci, f"geolab/scipy = {t_geo / t_sci:.3f}"),
        (f"geolab B-spline {n}x{n}", t_geo_b, ""),
        (f"scipy NdBSpline on P {n}x{n}", t_sci_b, f"geolab/scipy = {t_geo_b / t_sci_b:.3f}"),
        (f"geolab      {ng}x{ng}", t_geo_small, ""),
        (f"geomdl      {ng}x{ng}", t_gml, f"geomdl/geolab = {t_gml / t_geo_small:,.0f}x"),
    ]
    if args.full:
        full = geomdl_tessellate(S, n)
        assert np.abs(full()[0] - V).max() < 1e-12
        (t_full,) = best_times(full, repeats=1)
        rows.append((f"geomdl      {n}x{n}", t_full, f"geomdl/geolab = {t_full / t_geo:,.0f}x"))
    else:
        est = t_gml * (n / ng) ** 2
        rows.append(
            (
                f"geomdl      {n}x{n} (est.)",
                est,
                f"geomdl/geolab ~ {est / t_geo:,.0f}x (scaled by sample count)",
            )
        )
    for name, t, note in rows:
        print(f"  {name:<28s} {1e3 * t:10.2f} ms   {note}")
    print(
        f"agreement: max |V_geolab - V_scipy| = {dev_sci:.1e} (B-spline {dev_b:.1e}), "
        f"max |V_geolab - V_geomdl| = {dev_gml:.1e}; identical faces"
    )
    print(f"target geolab <= 0.5 x scipy: {'met' if t_geo <= 0.5 * t_sci else 'NOT met'}")


if __name__ == "__main__":
    main()
