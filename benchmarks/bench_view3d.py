"""Benchmark: the kernel's side of a drag in geolab.viz.view3d.View3D, at 10k, 50k and 100k
vertices.

A torus about the z axis; the handle is the sphere of radius 0.2 around a point of the outer
equator, the region of influence the sphere of radius 0.8 around it (the rest stays). Each
"update" is what one mouse move costs the kernel: the drag callback (``deform_affine`` for a
translation of the handle, or ``deform`` with new handle targets: the full linear solve with
the factorisation reused), then ``View3D.update`` (the rows that changed, found by comparing
with the shown positions, packed as uint32 indices and float32 positions and handed to the
comm). Printed per size and path: the kernel time per update (best of several, and median), the
payload bytes per update, and those bytes against a full frame (every position as float32).

What is not measured here: the websocket and the browser (updates applied per second, latency
from mouse to picture, drawing rate); tests/test_browser_view3d.py records those for its small
mesh in artifacts/browser/report-view3d.json.

Run with ``python benchmarks/bench_view3d.py`` (about a minute on one core).
"""

import statistics
import time

import numpy as np

from geolab import LaplacianEditor, select_sphere, torus
from geolab.viz.view3d import View3D

SIZES = {10_000: (125, 80), 50_000: (250, 200), 100_000: (400, 250)}
MOVES = 12  # updates timed per path and size (each a new position, as a drag makes)


def bench(n, shape):
    V, F = torus(R=1.0, r=0.35, nu=shape[0], nv=shape[1])
    c = np.array([1.35, 0.0, 0.0])
    handle = select_sphere(V, c, 0.2)
    roi = select_sphere(V, c, 0.8)
    began = time.perf_counter()
    editor = LaplacianEditor(V, F, handles=handle, roi=roi)
    setup = time.perf_counter() - began
    rest = V[handle]
    view = View3D(V, F, handle=handle.tolist(), region=roi.tolist(), picture=False)
    paths = {
        "affine drag (deform_affine)": lambda t: editor.deform_affine(np.eye(3), t),
        "full linear solve (deform)": lambda t: editor.deform(rest + t),
    }
    rows = []
    for name, step in paths.items():
        times, sizes, changed = [], [], []
        for k in range(MOVES):
            t = np.array([0.0, 0.0, 0.02 * (k + 1)])
            before = view.sent_bytes
            start = time.perf_counter()
            changed.append(view.update(step(t)))
            times.append(time.perf_counter() - start)
            sizes.append(view.sent_bytes - before)
        rows.append((name, min(times), statistics.median(times), statistics.median(sizes),
                     statistics.median(changed)))
    return len(V), len(roi), setup, rows


def main():
    print("View3D, the kernel's side of one drag update (a shared, loaded machine: times vary)")
    print(f"{'#V':>8} {'|roi|':>7}  {'path':<30} {'best ms':>8} {'median ms':>10} "
          f"{'bytes/update':>13} {'rows':>7} {'vs full frame':>14}")
    for n, shape in SIZES.items():
        nv, nroi, setup, rows = bench(n, shape)
        for name, best, median, size, changed in rows:
            print(f"{nv:>8} {nroi:>7}  {name:<30} {1e3 * best:>8.2f} {1e3 * median:>10.2f} "
                  f"{int(size):>13,} {int(changed):>7} {size / (12 * nv):>13.1%}")
        print(f"{'':>8} {'':>7}  (editor set-up, factorisation: {setup:.2f} s)")


if __name__ == "__main__":
    main()
