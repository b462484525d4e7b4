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

With ``--browser`` the same drags run in JupyterLab in Chromium (software WebGL; the server
started by course.py lab, as in tests/test_browser_view3d.py): the handle is grabbed with the
mouse, then moves are dispatched in the page at 60 per second for a few seconds, and printed are
the updates applied per second in the browser, the latency from a mouse move to the picture
drawn with its answer (median and 90th percentile), the frames drawn per second, and how many
moves were replaced before they were sent (the pacing at work).

Run with ``python benchmarks/bench_view3d.py [--browser]`` (seconds; a few minutes with
``--browser``).
"""

import argparse
import json
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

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
        rows.append(
            (
                name,
                min(times),
                statistics.median(times),
                statistics.median(sizes),
                statistics.median(changed),
            )
        )
    return len(V), len(roi), setup, rows


def main():
    print("View3D, the kernel's side of one drag update (a shared, loaded machine: times vary)")
    print(
        f"{'#V':>8} {'|roi|':>7}  {'path':<30} {'best ms':>8} {'median ms':>10} "
        f"{'bytes/update':>13} {'rows':>7} {'vs full frame':>14}"
    )
    for n, shape in SIZES.items():
        nv, nroi, setup, rows = bench(n, shape)
        for name, best, median, size, changed in rows:
            print(
                f"{nv:>8} {nroi:>7}  {name:<30} {1e3 * best:>8.2f} {1e3 * median:>10.2f} "
                f"{int(size):>13,} {int(changed):>7} {size / (12 * nv):>13.1%}"
            )
        print(f"{'':>8} {'':>7}  (editor set-up, factorisation: {setup:.2f} s)")


NOTEBOOK_SETUP = """\
import numpy as np
from geolab import LaplacianEditor, select_sphere, torus
from geolab.viz.view3d import View3D
views = {}
def make(nu, nv):
    V, F = torus(R=1.0, r=0.35, nu=nu, nv=nv)
    c = np.array([1.35, 0.0, 0.0])
    handle = select_sphere(V, c, 0.2)
    roi = select_sphere(V, c, 0.8)
    editor = LaplacianEditor(V, F, handles=handle, roi=roi)
    centre = int(handle[np.argmin(np.linalg.norm(V[handle] - c, axis=1))])
    rest = V[handle]
    paths = {"affine": lambda i, p: editor.deform_affine(np.eye(3), p - V[i]),
             "solve": lambda i, p: editor.deform(rest + (p - V[i]))}
    view = View3D(V, F, handle=[centre], region=roi, width=720, height=480, picture=False,
                  labels=[("handle", ("vertex", centre))], title=f"{len(V)} vertices")
    view.paths = paths
    view.on_drag = paths["affine"]
    views[len(V)] = view
    return view
"""

JS_STATS = """(k) => { const r = document.querySelectorAll('.geolab-view3d')[k];
    if (!r || r.dataset.ready !== '1') return null;
    const l = r.querySelector('.geolab-view3d-label').getBoundingClientRect();
    const s = r.geolabStats;
    return {x: l.left - 6, y: l.top + 8, updates: s.updates, sent: s.sent, answered: s.answered,
            frames: s.frames, dropped: s.dropped, latencies: s.latencies.slice()}; }"""

JS_MOVES = """async ([k, x, y, seconds]) => {
    const root = document.querySelectorAll('.geolab-view3d')[k];
    const canvas = root.querySelector('canvas');
    const s = root.geolabStats;
    s.latencies.length = 0;
    const began = performance.now();
    let m = 0;
    while (performance.now() - began < 1000 * seconds) {
        m += 1;  // up and down along a line, 60 moves a second
        const dy = 60 * Math.sin(m / 20);
        canvas.dispatchEvent(new PointerEvent('pointermove', {clientX: x, clientY: y - dy,
            pointerId: 1, pointerType: 'mouse', isPrimary: true, bubbles: true}));
        await new Promise(r => setTimeout(r, 1000 / 60));
    }
    return m;
}"""


def browser(seconds=4.0):
    root = Path(__file__).resolve().parents[1]
    sys.path.insert(0, str(root / "tests"))
    import nbformat
    from browser.page import JS_CLEAR_AND_RUN, JS_OPEN, VIEWPORT, wait_for_run
    from browser.server import ARTIFACTS, Lab
    from browser.suite import CHROMIUM_ARGS
    from playwright.sync_api import sync_playwright

    run_js = """async (code) => {
        const k = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
        const f = k.requestExecute({code}); await f.done; }"""
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    path = ARTIFACTS / "bench_view3d.ipynb"
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(NOTEBOOK_SETUP)] + [
        nbformat.v4.new_code_cell(f"make({nu}, {nv})") for nu, nv in SIZES.values()
    ]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    nbformat.write(nb, path)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        server = Lab(Path(tmp))
        try:
            server.wait_until_up()
            with sync_playwright() as p:
                chromium = p.chromium.launch(
                    executable_path=shutil.which("chromium"), args=CHROMIUM_ARGS
                )
                page = chromium.new_page(viewport=VIEWPORT)
                page.set_default_timeout(120_000)
                page.goto(f"{server.url}/lab?token={server.token}")
                page.wait_for_function("window.jupyterapp && window.jupyterapp.shell")
                page.evaluate("async () => { await window.jupyterapp.restored; }")
                page.evaluate(JS_OPEN, path.relative_to(root).as_posix())
                page.evaluate(JS_CLEAR_AND_RUN)
                wait_for_run(page, path.name)
                for k, n in enumerate(SIZES):
                    deadline = time.monotonic() + 120
                    while not page.evaluate(JS_STATS, k) and time.monotonic() < deadline:
                        time.sleep(0.3)
                    page.locator(".geolab-view3d canvas").nth(k).scroll_into_view_if_needed()
                    time.sleep(0.5)
                    for name in ("affine", "solve"):
                        page.evaluate(run_js, f"views[{n}].on_drag = views[{n}].paths[{name!r}]")
                        s0 = page.evaluate(JS_STATS, k)
                        page.mouse.move(s0["x"], s0["y"])
                        page.mouse.down()
                        t0 = time.monotonic()
                        moves = page.evaluate(JS_MOVES, [k, s0["x"], s0["y"], seconds])
                        elapsed = time.monotonic() - t0
                        page.mouse.up()
                        s1 = page.evaluate(JS_STATS, k)
                        lat = sorted(s1["latencies"])
                        results.append(
                            {
                                "vertices": n,
                                "path": name,
                                "moves": moves,
                                "updates_per_s": (s1["updates"] - s0["updates"]) / elapsed,
                                "frames_per_s": (s1["frames"] - s0["frames"]) / elapsed,
                                "latency_ms_median": lat[len(lat) // 2] if lat else None,
                                "latency_ms_p90": lat[int(0.9 * len(lat))] if lat else None,
                                "replaced": s1["dropped"] - s0["dropped"],
                            }
                        )
                        time.sleep(1.0)  # the last answer lands before the next run
                chromium.close()
        finally:
            server.stop()
    (ARTIFACTS / "bench-view3d-browser.json").write_text(json.dumps(results, indent=2))
    print(f"\nIn Chromium (software WebGL, headless), moves at 60/s for {seconds:.0f} s:")
    print(
        f"{'#V':>8}  {'path':<8} {'updates/s':>10} {'frames/s':>9} {'latency ms':>11} "
        f"{'p90 ms':>7} {'moves':>6} {'replaced':>9}"
    )
    for r in results:
        med = "-" if r["latency_ms_median"] is None else f"{r['latency_ms_median']:.0f}"
        p90 = "-" if r["latency_ms_p90"] is None else f"{r['latency_ms_p90']:.0f}"
        print(
            f"{r['vertices']:>8}  {r['path']:<8} {r['updates_per_s']:>10.1f} "
            f"{r['frames_per_s']:>9.1f} {med:>11} {p90:>7} {r['moves']:>6} {r['replaced']:>9}"
        )


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--browser",
        action="store_true",
        help="also drag in JupyterLab in Chromium and measure there",
    )
    args = parser.parse_args()
    main()
    if args.browser:
        browser()
