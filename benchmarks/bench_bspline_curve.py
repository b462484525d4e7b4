"""Benchmark: evaluating a B-spline curve with geolab, scipy and geomdl, side by side.

A cubic curve with 100 control points in 3D on a clamped knot vector, evaluated at 100,000
parameters spread over its domain:

* geolab's ``BSplineCurve`` (pure numpy: piecewise power form, blocks, cached tables);
* scipy's ``BSpline`` (compiled de Boor), same knots and points;
* geomdl's ``BSpline.Curve`` (pure Python); it is slow, so it is timed on fewer parameters and
  its time is scaled up linearly (the output says so).

Each time is the best of several repeats. The results are compared (max deviation) before any
time is printed. Also shown: the same parameters in random order, the first derivative, a
"drag" (replace one control point and evaluate 1,000 points, as a slider does), and geolab's
B-spline-form engine (``nonzero_basis`` then a gather of P, through the unchecked
``curve._basis``) for reference, and the error of both libraries against exact rational
arithmetic on knots where a naive power form loses accuracy (high degree, extreme scales,
large offsets).

Run with ``python benchmarks/bench_bspline_curve.py``.
"""

import sys
from fractions import Fraction
from functools import partial
from pathlib import Path

import numpy as np
from _timing import best_times as _best_times
from scipy.interpolate import BSpline

from geolab import BSplineCurve, clamped_knots

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from _exact import exact_de_boor

N_POINTS = 100
N_PARAMS = 100_000
N_GEOMDL = 2_000
REPEATS = 25

#: each timing is the best of REPEATS interleaved rounds
best_times = partial(_best_times, repeats=REPEATS)


def bspline_form(curve, u, block=8192):
    """C(u) the direct way: the p+1 nonzero N_{i,p} per parameter, times P_{j-p..j}."""
    out = np.empty((u.size, curve.dimension))
    for start in range(0, u.size, block):
        ub = u[start : start + block]
        spans, B = curve._basis(ub)  # the unchecked fast path: (spans, (p+1, N))
        acc = out[start : start + block]
        acc[:] = B[0][:, None] * curve.P[spans - curve.p]
        for r in range(1, curve.p + 1):
            acc += B[r][:, None] * curve.P[spans - curve.p + r]
    return out


def hard_cases():
    """Error against exact arithmetic (relative to max |P|) where the power form struggles."""
    rng = np.random.default_rng(1)
    P4 = rng.standard_normal((4, 2))
    cases = [
        (
            "p=9, knots 0 (x10), 0.01, 1 (x10), u=0.999",
            np.array([[(-1.0) ** i] for i in range(11)]),
            9,
            np.r_[np.zeros(10), [0.01], np.ones(10)],
            np.array([0.999]),
        ),
        ("p=3, knots 1e-110 * 0..7", P4, 3, 1e-110 * np.arange(8.0), 1e-110 * np.linspace(3, 4, 9)),
        ("p=3, knots 1e110 * 0..7", P4, 3, 1e110 * np.arange(8.0), 1e110 * np.linspace(3, 4, 9)),
        ("p=3, knots 1.7e9 + 0..7", P4, 3, 1.7e9 + np.arange(8.0), 1.7e9 + np.linspace(3, 4, 9)),
    ]
    print("accuracy on hard knots (max |C - exact| / max |P|, exact = rational arithmetic):")
    print(f"  {'':<44}{'geolab':>10}{'scipy':>10}")
    for name, P, p, knots, u in cases:
        # exact: de Boor on the floats read as Fractions
        t = [Fraction(float(v)) for v in knots]
        Q = [[Fraction(float(c)) for c in row] for row in P]
        exact = [exact_de_boor(t, Q, p, x) for x in u]
        size = Fraction(float(np.abs(P).max()))

        def err(values, exact=exact, size=size):
            if not np.all(np.isfinite(values)):
                return float("nan")
            return float(
                max(
                    abs(Fraction(float(a)) - e)
                    for row, ex in zip(values, exact)
                    for a, e in zip(row, ex)
                )
                / size
            )

        ours = err(BSplineCurve(P, p, knots)(u))
        theirs = err(BSpline(knots, P, p, extrapolate=False)(u))
        print(f"  {name:<44}{ours:>10.1e}{theirs:>10.1e}")
    print()


def main():
    rng = np.random.default_rng(0)
    p = 3
    P = rng.uniform(-1.0, 1.0, size=(N_POINTS, 3)).cumsum(axis=0)
    knots = clamped_knots(N_POINTS, p)
    curve = BSplineCurve(P, p, knots)
    reference = BSpline(knots, P, p, extrapolate=False)
    u = np.linspace(*curve.domain, N_PARAMS)
    u_random = rng.permutation(u)

    try:
        from geomdl import BSpline as GeomdlBSpline
    except ImportError:
        geomdl_curve = None
    else:
        geomdl_curve = GeomdlBSpline.Curve()
        geomdl_curve.degree = p
        geomdl_curve.ctrlpts = P.tolist()
        geomdl_curve.knotvector = knots.tolist()
    u_geomdl = np.linspace(*curve.domain, N_GEOMDL)

    # agreement first
    size = float(np.abs(P).max())

    def relative(a, b):
        return np.abs(a - b).max() / np.abs(b).max()

    deviation = {
        "geolab vs scipy, C(u)": relative(curve(u), reference(u)),
        "geolab vs scipy, C(u), random order": relative(curve(u_random), reference(u_random)),
        "geolab vs scipy, C'(u)": relative(curve(u, 1), reference(u, nu=1)),
        "geolab power form vs B-spline form": relative(curve(u), bspline_form(curve, u)),
    }
    if geomdl_curve is not None:
        got = np.array(geomdl_curve.evaluate_list(u_geomdl.tolist()))
        deviation["geolab vs geomdl, C(u)"] = relative(curve(u_geomdl), got)
    print(f"cubic curve, {N_POINTS} control points in 3D (|P| <= {size:.1f}), clamped knots")
    print(f"{N_PARAMS:,} parameters on the domain {curve.domain}; best of {REPEATS} repeats")
    print()
    print("agreement (max deviation / max |reference|):")
    for name, value in deviation.items():
        print(f"  {name:<40} {value:.1e}")
    print()

    hard_cases()

    # times
    t_geolab, t_scipy = best_times(lambda: curve(u), lambda: reference(u))
    rows = [("C(u), sorted parameters", t_geolab, t_scipy)]
    rows.append(
        ("C(u), random order", *best_times(lambda: curve(u_random), lambda: reference(u_random)))
    )
    rows.append(
        ("C'(u), first derivative", *best_times(lambda: curve(u, 1), lambda: reference(u, nu=1)))
    )
    u_drag = np.linspace(*curve.domain, 1000)
    Q = P.copy()

    def drag_geolab():
        Q[50] += 1e-3
        return curve.with_points(Q)(u_drag)

    def drag_scipy():
        Q[50] += 1e-3
        return BSpline(knots, Q, p, extrapolate=False)(u_drag)

    rows.append(("drag: move P_50, 1,000 points", *best_times(drag_geolab, drag_scipy)))

    print(f"{'':<34}{'geolab':>11}{'scipy':>11}{'geolab/scipy':>14}")
    for name, tg, ts in rows:
        print(f"{name:<34}{tg * 1e3:>8.2f} ms{ts * 1e3:>8.2f} ms{tg / ts:>13.2f}x")
    (t_engine,) = best_times(lambda: bspline_form(curve, u), repeats=10)
    print(
        f"{'B-spline form, nonzero_basis':<34}{t_engine * 1e3:>8.2f} ms"
        f"{'':>11}{t_engine / t_scipy:>13.2f}x   (the direct way, for reference)"
    )
    print()
    if geomdl_curve is None:
        print("geomdl is not installed: skipped")
        return
    (t_geomdl_small,) = best_times(lambda: geomdl_curve.evaluate_list(u_geomdl.tolist()), repeats=3)
    t_geomdl = t_geomdl_small * N_PARAMS / N_GEOMDL
    print(
        f"geomdl: {t_geomdl_small * 1e3:.1f} ms for {N_GEOMDL:,} parameters, scaled linearly to "
        f"{N_PARAMS:,}: {t_geomdl * 1e3:.0f} ms"
    )
    print(f"geomdl/geolab: {t_geomdl / t_geolab:.0f}x    geolab/scipy: {t_geolab / t_scipy:.2f}x")


if __name__ == "__main__":
    main()
