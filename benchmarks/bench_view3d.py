"""Benchmark: a drag in geolab.viz.view3d.View3D, in the kernel and in the browser, at 10k, 20k,
50k and 100k vertices.

A torus about the z axis; the handle is the sphere of radius 0.2 around a point of the outer
equator, the region of influence the sphere of radius 0.8 around it (the rest stays). Each
"update" is what one mouse move costs the kernel: the drag callback (``deform_affine`` for a
translation of the handle; ``deform`` with new handle targets, the full linear solve with the
factorisation reused; or, at 10k, the rigid editor's ``deform`` with three local/global ARAP
iterations), then ``View3D.update`` (the rows that changed, found by comparing with the shown
positions, packed as uint32 indices and float32 positions and handed to the comm). Printed per
size and path: the kernel time per update (best of several, and median), the payload bytes per
update, and those bytes against a full frame (every position as float32).

With ``--browser`` the same drags run in JupyterLab in Chromium (software WebGL; the server
started by course.py lab, as in tests/test_browser_view3d.py), one notebook a size, alone in the
page as a lesson's drag view is (measured with all four views in one notebook, the 50k drag
applied 24.5 updates a second; alone, 41.8): the handle is grabbed with the mouse, then moves
are dispatched in the page at 60 per second for a few seconds. Printed are
the updates applied per second in the browser (an update is applied when its rows are in the
geometry's buffers: the next frame drawn shows it), the kernel's time per answered request
(measured in the kernel, callback and packing), the bytes per update, the latency from a mouse
move to the first picture on screen that shows its answer (median and 90th percentile), the
frames drawn per second (separately: software WebGL limits them here, not the updates) and how
many moves were replaced before they were sent (the pacing at work). Then the small-message
round trip kernel <-> browser, 200 comm echoes one at a time: through View3D's comm, and on a new
kernel of the course's server (geolab's TCP_NODELAY extension on) and of a plain jupyter_server
without it (off), as tests/test_browser_view3d.py measures them.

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

SIZES = {10_000: (125, 80), 20_000: (160, 125), 50_000: (250, 200), 100_000: (400, 250)}
MOVES = 12  # updates timed per path and size (each a new position, as a drag makes)
ARAP_ITERATIONS = 3  # local/global iterations per update of the rigid editor
#: (path, sizes) measured in the browser: the issue's targets are affine at 50k (>= 30/s),
#: solve at 20k (>= 10/s), ARAP at 10k (>= 5/s)
BROWSER_RUNS = [
    ("affine", (10_000, 20_000, 50_000, 100_000)),
    ("solve", (10_000, 20_000, 50_000, 100_000)),
    ("arap", (10_000,)),
]
ECHOES = 200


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
    if n <= 10_000:
        rigid = LaplacianEditor(
            V, F, handles=handle, roi=roi, rigid=True, iterations=ARAP_ITERATIONS
        )
        paths[f"ARAP, {ARAP_ITERATIONS} iterations"] = lambda t: rigid.deform(rest + t)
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
        print(f"{'':>8} {'':>7}  (linear editor's set-up, factorisation: {setup:.2f} s)")


NOTEBOOK_SETUP = """\
import json, time
import numpy as np
from geolab import LaplacianEditor, select_sphere, torus
from geolab.viz.view3d import View3D
views = {}
def make(nu, nv, arap=False):
    V, F = torus(R=1.0, r=0.35, nu=nu, nv=nv)
    c = np.array([1.35, 0.0, 0.0])
    handle = select_sphere(V, c, 0.2)
    roi = select_sphere(V, c, 0.8)
    editor = LaplacianEditor(V, F, handles=handle, roi=roi)
    centre = int(handle[np.argmin(np.linalg.norm(V[handle] - c, axis=1))])
    rest = V[handle]
    paths = {"affine": lambda i, p: editor.deform_affine(np.eye(3), p - V[i]),
             "solve": lambda i, p: editor.deform(rest + (p - V[i]))}
    if arap:
        rigid = LaplacianEditor(V, F, handles=handle, roi=roi, rigid=True, iterations=ITERATIONS)
        paths["arap"] = lambda i, p: rigid.deform(rest + (p - V[i]))
    view = View3D(V, F, handle=[centre], region=roi, width=720, height=480, picture=False,
                  labels=[("handle", ("vertex", centre))], title=f"{len(V)} vertices")
    view.paths = paths
    view.on_drag = paths["affine"]
    view.kernel_s = []
    answer = view._answer_drag
    def timed(content):  # the kernel's time per request: callback, diff, packing, send
        began = time.perf_counter()
        answer(content)
        view.kernel_s.append(time.perf_counter() - began)
    view._answer_drag = timed
    views[len(V)] = view
    return view
def begin(n, path):
    v = views[n]
    v.on_drag = v.paths[path]
    v.kernel_s.clear()
    v.bytes0 = v.sent_bytes
def report(n):
    v = views[n]
    print(json.dumps({"kernel_ms": [1e3 * t for t in v.kernel_s], "bytes": v.sent_bytes - v.bytes0}))
""".replace("ITERATIONS", str(ARAP_ITERATIONS))

# where to press: the handle's vertex nearest the camera, where it projects now
_HANDLE = """const t = r.geolabTargets().reduce((a, b) => (b.depth < a.depth ? b : a));"""

JS_STATS = """(k) => { const r = document.querySelectorAll('.geolab-view3d')[k];
    if (!r || r.dataset.ready !== '1') return null;
    HANDLE
    const s = r.geolabStats;
    return {x: t.x, y: t.y, updates: s.updates, sent: s.sent, answered: s.answered,
            frames: s.frames, dropped: s.dropped, latencies: s.latencies.slice(),
            applyMs: s.applyMs, readback: s.readback}; }"""

JS_PRESS = """async (k) => { const r = document.querySelectorAll('.geolab-view3d')[k];
    HANDLE
    r.geolabStats.picked = null;
    r.querySelector('canvas').dispatchEvent(new PointerEvent('pointerdown', {clientX: t.x,
        clientY: t.y, button: 0, buttons: 1, pointerId: 1, pointerType: 'mouse',
        isPrimary: true, bubbles: true, cancelable: true}));
    return r.geolabStats.picked !== null; }"""

JS_RELEASE = """(k) => { const r = document.querySelectorAll('.geolab-view3d')[k];
    r.querySelector('canvas').dispatchEvent(new PointerEvent('pointerup', {button: 0,
        pointerId: 1, pointerType: 'mouse', isPrimary: true, bubbles: true})); }"""

JS_STATS = JS_STATS.replace("HANDLE", _HANDLE)
JS_PRESS = JS_PRESS.replace("HANDLE", _HANDLE)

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

JS_ECHO = """async ([k, count]) => {
    const root = document.querySelectorAll('.geolab-view3d')[k];
    return await root.geolabEcho(count);
}"""


def _quantile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(q * len(values)))] if values else None


def _write_notebook(path, cells):
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(code) for code in cells]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    nbformat.write(nb, path)


def _open_lab(p, server):
    from browser.page import VIEWPORT
    from browser.suite import CHROMIUM_ARGS

    chromium = p.chromium.launch(executable_path=shutil.which("chromium"), args=CHROMIUM_ARGS)
    page = chromium.new_page(viewport=VIEWPORT)
    page.set_default_timeout(300_000)
    page.goto(f"{server.url}/lab?token={server.token}")
    page.wait_for_function("window.jupyterapp && window.jupyterapp.shell")
    page.evaluate("async () => { await window.jupyterapp.restored; }")
    return chromium, page


def _run_notebook(page, notebook, root):
    """Open the notebook (the only one open), run it, and return its path as the page has it."""
    from browser.page import JS_CLEAR_AND_RUN, JS_OPEN, wait_for_run

    path = notebook.relative_to(root).as_posix()
    page.evaluate(JS_OPEN, path)
    page.evaluate(JS_CLEAR_AND_RUN)
    state = wait_for_run(page, notebook.name)
    errors = [o["text"] for c in state["cells"] for o in c["outputs"] if o["type"] == "error"]
    if errors:
        raise RuntimeError(f"the benchmark's notebook failed: {errors}")
    return path


def _wait_view(page, k, limit=300):
    deadline = time.monotonic() + limit
    while not page.evaluate(JS_STATS, k):
        if time.monotonic() > deadline:
            raise RuntimeError(f"view {k} was not drawn within {limit} s")
        time.sleep(0.3)


def _drag(page, k, n, path, seconds):
    from browser.page import JS_RUN

    page.evaluate(JS_RUN, f"begin({n}, {path!r})")
    page.locator(".geolab-view3d canvas").nth(k).scroll_into_view_if_needed()
    time.sleep(0.5)
    # the press, the moves and the release are dispatched in the page, at the handle's label as
    # it is at that moment (a press through the mouse could land after JupyterLab scrolled)
    picked = False
    for _attempt in range(3):
        s0 = page.evaluate(JS_STATS, k)
        picked = page.evaluate(JS_PRESS, k)
        if picked:
            break
        time.sleep(1.0)
    t0 = time.monotonic()
    moves = page.evaluate(JS_MOVES, [k, s0["x"], s0["y"], seconds])
    elapsed = time.monotonic() - t0
    s1 = page.evaluate(JS_STATS, k)
    page.evaluate(JS_RELEASE, k)
    time.sleep(1.0)  # the last answer lands before the next run
    kernel = json.loads(page.evaluate(JS_RUN, f"report({n})"))
    updates = s1["updates"] - s0["updates"]
    return {
        "vertices": n,
        "path": path,
        "moves": moves,
        "updates_per_s": updates / elapsed,
        "frames_per_s": (s1["frames"] - s0["frames"]) / elapsed,
        "kernel_ms_median": statistics.median(kernel["kernel_ms"]) if kernel["kernel_ms"] else None,
        "bytes_per_update": kernel["bytes"] / max(1, len(kernel["kernel_ms"])),
        "apply_ms": (s1["applyMs"] - s0["applyMs"]) / max(1, updates),
        "latency_ms_median": _quantile(s1["latencies"], 0.5),
        "latency_ms_p90": _quantile(s1["latencies"], 0.9),
        "replaced": s1["dropped"] - s0["dropped"],
        "readback": s1["readback"],
        "picked": picked,
    }


def _echo(page, count=ECHOES):
    return _summarise(page.evaluate(JS_ECHO, [0, count]))


def _summarise(times):
    return {
        "count": len(times),
        "ms_median": statistics.median(times),
        "ms_p90": _quantile(times, 0.9),
        "per_s": len(times) / (sum(times) / 1e3),
    }


def browser(seconds=4.0):
    root = Path(__file__).resolve().parents[1]
    sys.path.insert(0, str(root / "tests"))
    from browser.page import JS_CLOSE
    from browser.server import ARTIFACTS, Lab
    from playwright.sync_api import sync_playwright
    from test_browser_view3d import JS_RAW_ECHO, _PlainServer

    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    sizes = sorted({n for _, ns in BROWSER_RUNS for n in ns})
    results, echoes = [], {}
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        server = Lab(Path(tmp) / "on")
        try:
            server.wait_until_up()
            chromium, page = _open_lab(p, server)
            # one notebook a size, alone in the page, as a lesson shows its one drag view: the
            # other sizes' views (their meshes, their outputs in the page) are not around
            for n in sizes:
                notebook = ARTIFACTS / f"bench_view3d_{n}.ipynb"
                _write_notebook(
                    notebook,
                    [NOTEBOOK_SETUP, f"make({SIZES[n][0]}, {SIZES[n][1]}, arap={n == 10_000})"],
                )
                path = _run_notebook(page, notebook, root)
                _wait_view(page, 0)
                if not echoes:
                    echoes["view3d comm, on"] = _echo(page)
                for run, ns in BROWSER_RUNS:
                    if n in ns:
                        results.append(_drag(page, 0, n, run, seconds))
                page.evaluate(JS_CLOSE, path)
            results.sort(
                key=lambda r: ([run for run, _ in BROWSER_RUNS].index(r["path"]), r["vertices"])
            )
            # comm echoes on a new kernel of this server (on) and of a plain jupyter_server
            # without the extension (off), as tests/test_browser_view3d.py measures them
            echoes["raw comm, on"] = _summarise(
                page.evaluate(JS_RAW_ECHO, [server.url, server.token, ECHOES, None])
            )
            (Path(tmp) / "off").mkdir()
            plain = _PlainServer(Path(tmp) / "off")
            try:
                plain.wait_until_up()
                echoes["raw comm, off"] = _summarise(
                    page.evaluate(JS_RAW_ECHO, [plain.url, plain.token, ECHOES, None])
                )
            finally:
                plain.stop()
            chromium.close()
        finally:
            server.stop()
    (ARTIFACTS / "bench-view3d-browser.json").write_text(
        json.dumps({"drags": results, "echo": echoes}, indent=2)
    )
    print(
        f"\nIn Chromium (software WebGL, headless; frames read back asynchronously: "
        f"{results[0]['readback']}), moves at 60/s for {seconds:.0f} s:"
    )
    print(
        f"{'#V':>8}  {'path':<7} {'updates/s':>10} {'kernel ms':>10} {'bytes/update':>13} "
        f"{'apply ms':>9} {'latency ms':>11} {'p90 ms':>7} {'frames/s':>9} {'moves':>6} "
        f"{'replaced':>9}"
    )
    fmt = lambda v, spec: "-" if v is None else format(v, spec)  # noqa: E731
    for r in results:
        print(
            f"{r['vertices']:>8}  {r['path']:<7} {r['updates_per_s']:>10.1f} "
            f"{fmt(r['kernel_ms_median'], '.1f'):>10} {int(r['bytes_per_update']):>13,} "
            f"{r['apply_ms']:>9.2f} {fmt(r['latency_ms_median'], '.0f'):>11} "
            f"{fmt(r['latency_ms_p90'], '.0f'):>7} {r['frames_per_s']:>9.1f} {r['moves']:>6} "
            f"{r['replaced']:>9}"
        )
    slower = [r for r in results if r["updates_per_s"] > r["frames_per_s"]]
    if slower:
        print(
            "Updates applied per second exceed frames drawn per second in "
            f"{len(slower)} of {len(results)} runs: software WebGL draws slower than the answers "
            "arrive; each frame shows the latest update applied."
        )
    print(f"\nSmall-message round trip kernel <-> browser ({ECHOES} comm echoes, one at a time):")
    for key, e in echoes.items():
        print(
            f"  {key + ':':<18} median {e['ms_median']:.1f} ms, p90 {e['ms_p90']:.1f} ms, "
            f"{e['per_s']:.0f} round trips/s"
        )
    missed = [f"{r['vertices']} {r['path']}" for r in results if not r["picked"]]
    if missed:
        print(f"The mouse missed the handle (no drag) in: {', '.join(missed)}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--browser",
        action="store_true",
        help="also drag in JupyterLab in Chromium and measure there",
    )
    parser.add_argument(
        "--browser-only", action="store_true", help="only the browser's measurements"
    )
    args = parser.parse_args()
    if not args.browser_only:
        main()
    if args.browser or args.browser_only:
        browser()
