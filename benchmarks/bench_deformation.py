"""Benchmark: procedural deformations with geolab against scipy's Rotation, side by side.

No common library implements Barr's deformations, so the peer is what a user would write with
scipy: a ``Rotation`` per point (``from_rotvec`` of the point's own angle, then ``apply``). On
a million random points:

* twist: ``geolab.twist`` against a rotation about the axis by τ z for every point;
* bend (every point inside the bent region): ``geolab.bend`` against dropping each point to the
  centre slice and rotating it about the line of centres;
* taper and stretch, timed alone for reference (no peer: they are a scaling per point).

The results are compared (max deviation) before any time is printed. Each time is the best of
several rounds, the functions taking turns within a round. Also timed: one slider step of
``geolab.viz.widgets.deformation_sliders`` on a bar of a few thousand faces (deform and redraw).

Run with ``python benchmarks/bench_deformation.py``.
"""

from functools import partial

import numpy as np
from _timing import best_times as _best_times
from scipy.spatial.transform import Rotation

from geolab import bar, bend, stretch, taper, twist

N = 1_000_000
REPEATS = 7

#: each timing is the best of REPEATS interleaved rounds
best_times = partial(_best_times, repeats=REPEATS)


def main():
    rng = np.random.default_rng(0)
    V = rng.uniform(-1.0, 1.0, size=(N, 3))
    origin = np.zeros(3)
    tau, kappa = 0.8, 0.6

    def scipy_twist():
        return Rotation.from_rotvec(np.outer(tau * V[:, 2], [0.0, 0.0, 1.0])).apply(V)

    pivot = np.array([1 / kappa, 0.0, 0.0])

    def scipy_bend():
        turns = Rotation.from_rotvec(np.outer(kappa * V[:, 2], [0.0, 1.0, 0.0]))
        return turns.apply(V * [1.0, 1.0, 0.0] - pivot) + pivot

    def geolab_twist():
        return twist(V, tau, center=origin)

    def geolab_bend():
        return bend(V, kappa, center=origin, region=(-1.0, 1.0))

    print(f"{N:,} random points in [-1, 1]^3")
    for name, ours, theirs in [
        ("twist", geolab_twist, scipy_twist),
        ("bend", geolab_bend, scipy_bend),
    ]:
        deviation = np.max(np.abs(ours() - theirs()))
        t_ours, t_theirs = best_times(ours, theirs)
        print(
            f"{name:>7}: geolab {1e3 * t_ours:8.1f} ms, scipy Rotation per point "
            f"{1e3 * t_theirs:8.1f} ms, ratio {t_theirs / t_ours:5.1f}x "
            f"(max deviation {deviation:.1e})"
        )
    t_taper, t_stretch = best_times(
        lambda: taper(V, 0.3, center=origin),
        lambda: stretch(V, 0.3, center=origin, preserve_volume=True),
    )
    print(
        f"  taper: geolab {1e3 * t_taper:8.1f} ms; stretch (volume kept): {1e3 * t_stretch:8.1f} ms"
    )

    from geolab.viz.widgets import deformation_sliders

    Vb, Fb = bar(size=(1.0, 1.0, 4.0), n=(8, 8, 48))
    control = deformation_sliders(Vb, Fb)
    values = iter(np.linspace(0.01, 1.0, 1000))  # every step a new value

    def slider_step():
        control.sliders["twist"].value = float(next(values))

    (t_step,) = best_times(slider_step, repeats=20)
    print(
        f"slider step (deform and redraw) on a bar of {len(Vb)} vertices, {len(Fb)} faces: "
        f"{1e3 * t_step:.1f} ms"
    )


if __name__ == "__main__":
    main()
