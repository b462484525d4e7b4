"""geolab.viz.view3d.View3D in JupyterLab in Chromium: a mouse drag picks the handle and moves
the mesh there (and not far away); the title and labels are in the page; a slow kernel gets the
latest position, not a queue; 1,000 updates leave the kernel's and the page's memory where they
were; the view draws with contrast and readable labels in JupyterLab's dark theme; the small
-message round trip is measured with TCP_NODELAY on and off; and the server's log of the whole
pass holds no error line.

JupyterLab is started by course.py lab (tests/browser/server.py, under a hub-style base URL,
as a hub serves it), which also loads the TCP_NODELAY extension: its line in the server log is
checked. The notebook is written to artifacts/browser/ (git-ignored) for the run, with the
numbers measured (report-view3d*.json). A plate of 40 x 40 vertices is edited by the Laplacian
editor (``LaplacianEditor.deform``) as the handle is dragged. The tests run in file order and
share one server and page; the last one reads the server's log.
"""

from __future__ import annotations

import io
import json
import os
import re
import secrets
import shutil
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helpers in tests/browser/
from browser.page import JS_CLEAR_AND_RUN, JS_OPEN, JS_RUN, VIEWPORT, wait_for_run
from browser.server import ARTIFACTS, ROOT, Lab, free_port, stop_group
from browser.suite import CHROMIUM_ARGS

pytestmark = pytest.mark.xdist_group("browser-view3d")

NOTEBOOK = ARTIFACTS / "view3d_drag.ipynb"
UPDATES = 1000  # the memory test's updates, after 100 to warm up
ECHOES = 200  # small-message round trips, each way of the TCP_NODELAY measurement
WAIT = 60  # seconds for anything to appear on a loaded 2-core machine (polled, not slept)

SETUP = """\
import numpy as np
import geolab
from geolab.viz.view3d import View3D, _example_plate
V, F = _example_plate(40)
handle = int(np.argmin(np.linalg.norm(V - [0.5, 0.5, 0], axis=1)))
roi = np.flatnonzero(np.linalg.norm(V - V[handle], axis=1) < 0.3)
editor = geolab.LaplacianEditor(V, F, handles=[handle], roi=roi)
moves = []
def follow(index, position):
    moves.append(index)
    return editor.deform([position])
view = View3D(V, F, handle=[handle], region=roi, on_drag=follow, width=640, height=420,
              title="drag the red handle",
              labels=[("handle", ("vertex", handle)), ("P_0", ("vertex", 0))], picture=False)
view"""


def _write_notebook():
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(SETUP)]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    NOTEBOOK.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, NOTEBOOK)
    return NOTEBOOK.relative_to(ROOT).as_posix()


def _poll(page, script, limit=WAIT, arg=None):
    deadline = time.monotonic() + limit
    while True:
        value = page.evaluate(script, arg)
        if value or time.monotonic() > deadline:
            return value
        time.sleep(0.2)


JS_VIEW = """() => {
    const root = document.querySelector('.geolab-view3d');
    if (!root || root.dataset.ready !== '1') return null;
    const box = root.querySelector('canvas').getBoundingClientRect();
    const labels = [...root.querySelectorAll('.geolab-view3d-label')].map(n => {
        const r = n.getBoundingClientRect();
        return {text: n.textContent, x: r.left - 6, y: r.top + 8,
                shown: n.style.display !== 'none'};
    });
    const s = root.geolabStats;
    return {canvas: {x: box.left, y: box.top, width: box.width, height: box.height},
            title: root.querySelector('.geolab-view3d-title').textContent, labels,
            picked: root.dataset.picked || null, updates: s.updates, sent: s.sent,
            frames: s.frames, latencies: s.latencies.slice(), dropped: s.dropped,
            answered: s.answered, maxInFlight: s.maxInFlight};
}"""


def _canvas_png(page, canvas):
    clip = {k: canvas[k] for k in ("x", "y", "width", "height")}
    return page.screenshot(clip=clip)


def _changed(before, after, box):
    """Fraction of pixels inside box (x0, y0, x1, y1) that differ between two PNGs."""
    import numpy as np
    from PIL import Image

    a = np.asarray(Image.open(io.BytesIO(before)).convert("RGB"), dtype=int)
    b = np.asarray(Image.open(io.BytesIO(after)).convert("RGB"), dtype=int)
    x0, y0, x1, y1 = (round(v) for v in box)
    diff = np.abs(a - b).max(axis=2)[max(y0, 0) : y1, max(x0, 0) : x1] > 24
    return float(diff.mean()) if diff.size else 0.0


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("no system Chromium (Debian's chromium package); no browser is downloaded")
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="the playwright package is in the test extra"
    )
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    server = Lab(tmp_path_factory.mktemp("lab-view3d"))
    try:
        server.wait_until_up()
        with sync_api.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport=VIEWPORT)
            page.set_default_timeout(WAIT * 1000)
            page.goto(f"{server.url}/lab?token={server.token}")
            page.wait_for_function("window.jupyterapp && window.jupyterapp.shell")
            page.evaluate("async () => { await window.jupyterapp.restored; }")
            yield page, server
            browser.close()
    finally:
        server.stop()


def test_drag_picks_the_handle_and_moves_the_mesh_there(lab):
    page = lab[0]
    path = _write_notebook()
    page.evaluate(JS_OPEN, path)
    page.evaluate(JS_CLEAR_AND_RUN)
    state = wait_for_run(page, path)
    errors = [o["text"] for c in state["cells"] for o in c["outputs"] if o["type"] == "error"]
    assert not errors, errors
    view = _poll(page, JS_VIEW)
    assert view, "the View3D widget did not appear in the page (anywidget front end loaded?)"
    # the title and the labels are HTML in the page, so they show in any browser
    assert view["title"] == "drag the red handle"
    assert [label["text"] for label in view["labels"]] == ["handle", "P_0"]
    assert all(label["shown"] for label in view["labels"])
    canvas = view["canvas"]
    page.locator(".geolab-view3d canvas").scroll_into_view_if_needed()
    view = page.evaluate(JS_VIEW)
    canvas = view["canvas"]
    hx, hy = view["labels"][0]["x"], view["labels"][0]["y"]  # where the handle projects
    cx, cy = view["labels"][1]["x"], view["labels"][1]["y"]  # the corner P_0, far from it
    assert canvas["x"] < hx < canvas["x"] + canvas["width"]
    time.sleep(0.5)  # let the first frames settle before the reference picture
    before = _canvas_png(page, canvas)

    page.mouse.move(hx, hy)
    page.mouse.down()
    began = time.monotonic()
    for k in range(1, 13):
        page.mouse.move(hx, hy - 5 * k)
        page.wait_for_timeout(40)
    page.mouse.up()
    picked = _poll(
        page,
        "() => (document.querySelector('.geolab-view3d') || {dataset: {}}).dataset.picked || null",
        limit=10,
    )
    handle = json.loads(page.evaluate(JS_RUN, "print(handle)").strip())
    assert picked == f"mesh:{handle}", f"the mouse picked {picked}, the handle is {handle}"
    # the kernel answered (the last answer arrives after the mouse is released)
    assert _poll(
        page,
        "() => { const r = document.querySelector('.geolab-view3d');"
        " return r.geolabStats.updates > 0 && r.geolabStats.updates >= "
        "r.geolabStats.sent - 1; }",
        limit=WAIT,
    )
    time.sleep(0.5)
    after = _canvas_png(page, canvas)
    seconds = time.monotonic() - began
    view = page.evaluate(JS_VIEW)
    x, y = hx - canvas["x"], hy - canvas["y"]
    near = _changed(before, after, (x - 40, y - 70, x + 40, y + 10))
    far = _changed(
        before,
        after,
        (
            cx - canvas["x"] - 15,
            cy - canvas["y"] - 15,
            cx - canvas["x"] + 15,
            cy - canvas["y"] + 15,
        ),
    )
    lat = sorted(view["latencies"])
    report = {
        "picked": picked,
        "updates_applied": view["updates"],
        "requests_sent": view["sent"],
        "moves_replaced_before_sending": view["dropped"],
        "frames": view["frames"],
        "seconds_drag_to_settled": round(seconds, 2),
        "latency_ms_median": round(lat[len(lat) // 2], 1) if lat else None,
        "latency_ms_max": round(lat[-1], 1) if lat else None,
        "changed_near_handle": round(near, 3),
        "changed_far_corner": round(far, 3),
    }
    (ARTIFACTS / "report-view3d.json").write_text(json.dumps(report, indent=2))
    (ARTIFACTS / "view3d-before.png").write_bytes(before)
    (ARTIFACTS / "view3d-after.png").write_bytes(after)
    assert near > 0.05, f"the mesh did not move where the handle is: {report}"
    assert far < 0.01, f"the mesh moved far from the handle: {report}"
    # the kernel saw the handle's index in every request
    assert json.loads(page.evaluate(JS_RUN, "print(sorted(set(moves)))")) == [handle]


def test_a_slow_kernel_gets_the_latest_position_not_a_queue(lab):
    """With a callback taking 0.3 s, 20 mouse moves in about 1 s: one request at a time, the
    moves in between replace the pending one, and the last answer is for the last position."""
    page = lab[0]
    view = page.evaluate(JS_VIEW)
    if not view:
        pytest.skip("the widget is not shown: see the drag test's failure")
    page.evaluate(
        JS_RUN,
        "import time\n"
        "def slow(index, position):\n"
        "    time.sleep(0.3)\n"
        "    return follow(index, position)\n"
        "view.on_drag = slow\n"
        "n_moves = len(moves)",
    )
    hx, hy = view["labels"][0]["x"], view["labels"][0]["y"]  # the handle, wherever it is now
    sent0, answered0 = view["sent"], view["answered"]
    page.mouse.move(hx, hy)
    page.mouse.down()
    # the moves are dispatched in the page, 50 ms apart: playwright's own mouse.move waits for
    # Chromium to draw a frame, which on a loaded machine can take longer than the slow kernel
    page.evaluate(
        """async ([x, y]) => {
        const canvas = document.querySelector('.geolab-view3d canvas');
        for (let k = 1; k <= 20; k++) {
            canvas.dispatchEvent(new PointerEvent('pointermove', {clientX: x, clientY: y + 2 * k,
                pointerId: 1, pointerType: 'mouse', isPrimary: true, bubbles: true}));
            await new Promise(r => setTimeout(r, 50));
        }
    }""",
        [hx, hy],
    )
    page.mouse.up()
    settled = _poll(
        page,
        """() => { const s = document.querySelector('.geolab-view3d').geolabStats;
        return s.answered === s.sent ? s.sent : 0; }""",
        limit=WAIT,
    )
    view = page.evaluate(JS_VIEW)
    calls = int(page.evaluate(JS_RUN, "print(len(moves) - n_moves)"))
    sent = settled - sent0
    record = {
        "moves": 20,
        "requests": sent,
        "answered": view["answered"] - answered0,
        "kernel_calls": calls,
        "max_in_flight": view["maxInFlight"],
    }
    (ARTIFACTS / "report-view3d-slow.json").write_text(json.dumps(record, indent=2))
    assert view["maxInFlight"] == 1, record
    assert 1 <= sent < 12, f"a request per mouse move queued up on the slow kernel: {record}"
    assert calls == sent, record
    # the last request carried the last mouse position: the handle sits under the mouse's end
    end = page.evaluate(JS_VIEW)["labels"][0]
    assert abs(end["y"] - (hy + 40)) < 6 and abs(end["x"] - hx) < 6, (end, hx, hy + 40)


KERNEL_PUMP = """\
import json, tracemalloc
import psutil
view.on_drag = lambda index, position: editor.deform([position])
def pump(count, start):
    # what count mouse moves of a drag do in the kernel: callback, diff, packing, comm send
    for k in range(start, start + count):
        view.simulate_drag(handle, V[handle] + [0.0, 0.0, 0.1 * np.sin(k / 7)])
"""

KERNEL_MEASURED = """\
rss0 = psutil.Process().memory_info().rss
tracemalloc.start()
first = tracemalloc.take_snapshot()
pump(UPDATES, 100)
second = tracemalloc.take_snapshot()
tracemalloc.stop()
growth = sum(d.size_diff for d in second.compare_to(first, "filename"))
print(json.dumps({"heap_growth": growth, "rss_growth": psutil.Process().memory_info().rss - rss0,
                  "sent_bytes": view.sent_bytes}))
"""

JS_UPDATES = """() => document.querySelector('.geolab-view3d').geolabStats.updates"""


def _page_memory(cdp):
    """The page's JS memory after a full collection (V8's heap, the embedder's, and array
    buffers' backing stores), and its DOM nodes and listeners."""
    cdp.send("HeapProfiler.collectGarbage")
    heap = cdp.send("Runtime.getHeapUsage")
    dom = cdp.send("Memory.getDOMCounters")
    return {
        # typed arrays' bytes live outside V8's heap: counted too (backingStorageSize)
        "js_heap": heap["usedSize"]
        + heap.get("embedderHeapUsedSize", 0)
        + heap.get("backingStorageSize", 0),
        "nodes": dom["nodes"],
        "listeners": dom["jsEventListeners"],
    }


def _settled_memory(cdp, page):
    """The page's memory once its DOM has stopped changing (JupyterLab finishes drawing its own
    status and toolbar a moment after a run: two readings 0.5 s apart agree)."""
    last = _page_memory(cdp)
    for _ in range(20):
        time.sleep(0.5)
        now = _page_memory(cdp)
        if (now["nodes"], now["listeners"]) == (last["nodes"], last["listeners"]):
            return now
        last = now
    return last


def test_memory_does_not_grow_over_1000_updates(lab):
    """1,000 drag updates through the real comm (the Laplacian editor's answer, about 450 rows
    each) leave the kernel's Python heap, the page's JS heap and its DOM where 100 left them:
    nothing is kept per update on either side (a page that kept each update's buffers would
    grow by their 7 MB)."""
    page = lab[0]
    view = page.evaluate(JS_VIEW)
    if not view:
        pytest.skip("the widget is not shown: see the drag test's failure")
    cdp = page.context.new_cdp_session(page)
    page.evaluate(JS_RUN, KERNEL_PUMP)
    start = page.evaluate(JS_UPDATES)
    # warm up with the measured code itself (first allocations, JIT, caches, and JupyterLab's
    # own one-time elements for a run that prints: 15 nodes, 133 listeners here)
    page.evaluate(JS_RUN, KERNEL_MEASURED.replace("UPDATES", "100"))
    assert _poll(page, f"() => {JS_UPDATES[6:]} >= {start + 100}", limit=WAIT)
    before = _settled_memory(cdp, page)
    kernel = json.loads(page.evaluate(JS_RUN, KERNEL_MEASURED.replace("UPDATES", str(UPDATES))))
    applied = _poll(page, f"() => {JS_UPDATES[6:]} >= {start + 100 + UPDATES}", limit=WAIT)
    after = _settled_memory(cdp, page)
    cdp.detach()
    record = {
        "updates": UPDATES,
        "kernel_heap_growth_bytes": kernel["heap_growth"],
        "kernel_rss_growth_bytes": kernel["rss_growth"],
        "page_before": before,
        "page_after": after,
        "page_js_heap_growth_bytes": after["js_heap"] - before["js_heap"],
        "page_dom_node_growth": after["nodes"] - before["nodes"],
    }
    (ARTIFACTS / "report-view3d-memory.json").write_text(json.dumps(record, indent=2))
    print(json.dumps(record))
    assert applied, f"the page applied {page.evaluate(JS_UPDATES) - start} of {100 + UPDATES}"
    grew = {  # every bound at once, so that a failure names all that grew
        "kernel heap >= 256 KiB": kernel["heap_growth"] >= 256 * 1024,
        "page JS heap >= 2 MiB": after["js_heap"] - before["js_heap"] >= 2 * 2**20,
        # (a node or a listener kept per update would add 1,000)
        "page DOM nodes > 300": after["nodes"] - before["nodes"] > 300,
        "page listeners > 300": after["listeners"] - before["listeners"] > 300,
    }
    assert not any(grew.values()), f"{[k for k, v in grew.items() if v]}: {record}"
    page.evaluate(JS_RUN, "view.on_drag = follow")


JS_TEXT = """() => {
    // each label's and the title's colour, and the background colours behind it (own first)
    const root = document.querySelector('.geolab-view3d');
    const chain = (node) => { const out = []; for (let n = node; n; n = n.parentElement) {
        out.push(getComputedStyle(n).backgroundColor); } return out; };
    const nodes = [...root.querySelectorAll('.geolab-view3d-label, .geolab-view3d-title')];
    return nodes.map(n => ({text: n.textContent, color: getComputedStyle(n).color,
                            backgrounds: chain(n)}));
}"""


def _rgba(css):
    values = [float(v) for v in re.findall(r"[\d.]+", css)]
    return (values + [1.0])[:4] if len(values) >= 3 else [0.0, 0.0, 0.0, 0.0]


def _luminance(rgb):
    """WCAG 2 relative luminance of an sRGB colour (0-255)."""
    c = [v / 255 for v in rgb[:3]]
    c = [v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4 for v in c]
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]


def _contrast(a, b):
    la, lb = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def _behind(backgrounds):
    """The colour behind a node: its ancestors' backgrounds composited from the first opaque."""
    layers = [_rgba(css) for css in backgrounds]
    k = next((i for i, c in enumerate(layers) if c[3] >= 0.999), len(layers) - 1)
    colour = layers[k][:3] if layers[k][3] >= 0.999 else [255.0, 255.0, 255.0]
    for c in reversed(layers[:k]):
        colour = [c[3] * c[i] + (1 - c[3]) * colour[i] for i in range(3)]
    return colour


def test_the_view_draws_with_contrast_in_the_dark_theme(lab):
    """In JupyterLab Dark the mesh stands out from the view's background (WCAG contrast of the
    mesh's median colour against it at least 1.3, on at least 5% of the canvas) and every label
    and the title read at WCAG AA (contrast at least 4.5 against what is behind them)."""
    import numpy as np
    from PIL import Image

    page = lab[0]
    if not page.evaluate(JS_VIEW):
        pytest.skip("the widget is not shown: see the drag test's failure")
    change = "async (theme) => { await window.jupyterapp.commands.execute("
    change += "'apputils:change-theme', {theme}); }"
    page.evaluate(change, "JupyterLab Dark")
    try:
        assert _poll(page, "() => document.body.dataset.jpThemeLight === 'false'"), "no dark theme"
        assert _poll(page, "() => document.body.dataset.jpThemeName === 'JupyterLab Dark'")
        page.locator(".geolab-view3d canvas").scroll_into_view_if_needed()
        time.sleep(1.0)  # the theme's style sheet applied, a frame drawn
        view = page.evaluate(JS_VIEW)
        image = np.asarray(Image.open(io.BytesIO(_canvas_png(page, view["canvas"]))).convert("RGB"))
        page_colour = _behind(
            page.evaluate(
                """() => { const out = [];
                for (let n = document.querySelector('.geolab-view3d').parentElement; n;
                     n = n.parentElement) out.push(getComputedStyle(n).backgroundColor);
                return out; }"""
            )
        )  # what the notebook shows around the view
        text = page.evaluate(JS_TEXT)
    finally:
        page.evaluate(change, "JupyterLab Light")
        _poll(page, "() => document.body.dataset.jpThemeLight === 'true'")
    background = np.median(image[:8, :].reshape(-1, 3), axis=0)  # the top rows: no mesh there
    mesh = np.abs(image.astype(int) - background).max(axis=2) > 24
    mesh_colour = np.median(image[mesh], axis=0) if mesh.any() else background
    record = {
        "page_background": page_colour,
        "view_background": background.tolist(),
        "mesh_fraction": round(float(mesh.mean()), 3),
        "mesh_colour": mesh_colour.tolist(),
        "mesh_contrast": round(_contrast(mesh_colour, background), 2),
        "text": [
            {
                "text": t["text"],
                "contrast": round(_contrast(_rgba(t["color"]), _behind(t["backgrounds"])), 2),
            }
            for t in text
        ],
    }
    (ARTIFACTS / "report-view3d-dark.json").write_text(json.dumps(record, indent=2))
    assert _luminance(page_colour) < 0.05, f"the notebook is not dark around the view: {record}"
    assert mesh.mean() > 0.05, f"no mesh drawn in the dark theme: {record}"
    assert record["mesh_contrast"] >= 1.3, record
    assert {t["text"] for t in text} >= {"handle", "P_0", "drag the red handle"}, record
    assert all(t["contrast"] >= 4.5 for t in record["text"]), record
    assert all(label["shown"] for label in view["labels"]), view["labels"]


JS_RAW_ECHO = """async ([base, token, count, id]) => {
    // a websocket of its own (Jupyter's JSON protocol) to kernel id (or to a new kernel), a comm
    // that echoes, and count comm messages sent one at a time, each timed until its echo
    const url = (path) => `${base}${path}?token=${token}`;
    const kernel = id ? {id} : await (await fetch(url('/api/kernels'), {method: 'POST',
        body: '{}', headers: {'Content-Type': 'application/json'}})).json();
    const ws = new WebSocket(url(`/api/kernels/${kernel.id}/channels`).replace(/^http/, 'ws'));
    await new Promise((resolve, reject) => { ws.onopen = resolve; ws.onerror = reject; });
    const session = crypto.randomUUID();
    let n = 0, waiting = null;
    const send = (channel, msg_type, content) => {
        const header = {msg_id: `${session}-${++n}`, msg_type, username: 'test', session,
                        date: new Date().toISOString(), version: '5.3'};
        ws.send(JSON.stringify({channel, header, parent_header: {}, metadata: {}, content,
                                buffers: []}));
        return header.msg_id;
    };
    ws.onmessage = (event) => {
        const msg = JSON.parse(event.data);
        if (waiting && waiting.test(msg)) { const w = waiting; waiting = null; w.resolve(msg); }
    };
    const until = (test) => new Promise((resolve) => { waiting = {test, resolve}; });
    let reply = until((m) => m.msg_type === 'kernel_info_reply');
    send('shell', 'kernel_info_request', {});
    await reply;
    const code = "import comm\\n" +
        "def _open(c, msg):\\n" +
        "    c.on_msg(lambda m: c.send(m['content']['data']))\\n" +
        "comm.get_comm_manager().register_target('geolab_echo', _open)\\n";
    reply = until((m) => m.msg_type === 'execute_reply');
    send('shell', 'execute_request', {code, silent: false, store_history: false,
                                       user_expressions: {}, allow_stdin: false});
    if ((await reply).content.status !== 'ok') throw new Error('the echo target failed');
    const comm_id = crypto.randomUUID();
    send('shell', 'comm_open', {comm_id, target_name: 'geolab_echo', data: {}});
    const times = [];
    for (let k = 0; k < count; k++) {
        const echoed = until((m) => m.msg_type === 'comm_msg' && m.content.data.k === k);
        const began = performance.now();
        send('shell', 'comm_msg', {comm_id, data: {k}});
        await echoed;
        times.push(performance.now() - began);
    }
    ws.close();
    if (!id) await fetch(url(`/api/kernels/${kernel.id}`), {method: 'DELETE'});
    return times;
}"""


def _summary(times):
    import statistics

    ordered = sorted(times)
    return {
        "round_trips": len(times),
        "ms_median": round(statistics.median(times), 2),
        "ms_p90": round(ordered[int(0.9 * len(ordered))], 2),
        "per_s": round(len(times) / (sum(times) / 1e3), 1),
    }


PLAIN_SERVER_OFF = (
    "geolab.viz.view3d.nodelay",
    "jupyterlab",
    "jupyter_lsp",
    "jupyter_resource_usage",
    "jupyter_server_proxy",
    "jupyter_server_terminals",
    "nbgitpuller",
    "nbgrader.server_extensions.assignment_list",
    "nbgrader.server_extensions.course_list",
    "nbgrader.server_extensions.formgrader",
    "nbgrader.server_extensions.validate_assignment",
    "notebook",
    "notebook_shim",
)


class _PlainServer:
    """jupyter_server without geolab's extension (and told to leave it off, should a
    configuration load it): the round trip as Jupyter gives it."""

    def __init__(self, tmp):
        self.port = free_port()
        self.token = secrets.token_hex(16)
        self.url = f"http://127.0.0.1:{self.port}"
        self.log_path = tmp / "plain-server.log"
        env = dict(os.environ, GEOLAB_TCP_NODELAY="0")
        for name in ("CONFIG", "RUNTIME", "DATA"):
            env[f"JUPYTER_{name}_DIR"] = str(tmp / name.lower())
        # no server extension at all (the environment's configuration enables several): a
        # bare kernel websocket, and a quicker start
        config = tmp / "config-path"
        config.mkdir()
        off = dict.fromkeys(PLAIN_SERVER_OFF, False)
        (config / "jupyter_server_config.json").write_text(
            json.dumps({"ServerApp": {"jpserver_extensions": off}})
        )
        env["JUPYTER_CONFIG_PATH"] = str(config)
        cmd = [
            sys.executable,
            "-m",
            "jupyter_server",
            "--no-browser",
            "--ip=127.0.0.1",
            f"--port={self.port}",
            "--ServerApp.port_retries=0",
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={tmp}",
            "--ServerApp.allow_origin=*",  # driven from the course server's page (its API pages
            # forbid scripts to connect anywhere); a throw-away server with its token, on 127.0.0.1
        ]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            cmd.append("--allow-root")  # as course.py does
        self.log = open(self.log_path, "w")
        self.process = subprocess.Popen(
            cmd, cwd=tmp, env=env, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True
        )

    def wait_until_up(self):
        deadline = time.monotonic() + WAIT
        while time.monotonic() < deadline:
            assert self.process.poll() is None, self.log_path.read_text()[-3000:]
            try:
                with urllib.request.urlopen(f"{self.url}/api/status?token={self.token}", timeout=2):
                    return
            except OSError:
                time.sleep(0.3)
        raise AssertionError(f"jupyter_server did not answer within {WAIT} s")

    def stop(self):
        stop_group(self.process)
        self.log.close()


def test_small_message_round_trip_with_and_without_nodelay(lab, tmp_path):
    """200 comm echoes kernel <-> browser, one at a time, through the course's server (TCP_NODELAY
    on) and through a plain jupyter_server without the extension (off). The times are written to
    report-view3d-echo.json and printed (measured, not asserted: a loaded machine varies);
    asserted is that every echo came back and which server set the option."""
    page, server = lab
    began = time.monotonic()
    # a new kernel on each server: the notebook's kernel would also send every echo's status
    # messages to JupyterLab's own connection, whose handling in this page slows the echo down
    on = page.evaluate(JS_RAW_ECHO, [server.url, server.token, ECHOES, None])
    plain = _PlainServer(tmp_path)
    try:
        plain.wait_until_up()
        off = page.evaluate(JS_RAW_ECHO, [plain.url, plain.token, ECHOES, None])
    finally:
        plain.stop()
    record = {
        "seconds": round(time.monotonic() - began, 1),
        "nodelay_on": _summary(on),
        "nodelay_off": _summary(off),
    }
    (ARTIFACTS / "report-view3d-echo.json").write_text(json.dumps(record, indent=2))
    print(json.dumps(record))
    assert len(on) == len(off) == ECHOES, record
    assert "TCP_NODELAY on kernel websockets (enabled)" in server.log_path.read_text()
    assert "TCP_NODELAY on kernel websockets (enabled)" not in plain.log_path.read_text()


def test_the_server_loaded_the_nodelay_extension(lab):
    _, server = lab
    log = server.log_path.read_text()
    assert "geolab: TCP_NODELAY on kernel websockets (enabled)" in log


def test_a_saved_view_without_its_model_shows_its_picture(lab):
    """A notebook saved with a View3D output (the widget reference and the PNG beside it),
    reopened where the widget's model does not exist: JupyterLab shows the picture, no error."""
    import nbformat

    from geolab.viz.view3d import View3D, _example_plate

    page = lab[0]
    V, F = _example_plate(10)
    data, _ = View3D(V, F, title="saved", labels=[("P_0", ("vertex", 0))])._repr_mimebundle_()
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("view")
    cell.outputs = [nbformat.v4.new_output("display_data", data=data)]
    nb.cells = [cell]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    path = ARTIFACTS / "view3d_saved.ipynb"
    nbformat.write(nb, path)
    page.evaluate(
        """async (path) => { const app = window.jupyterapp;
        const w = await app.commands.execute('docmanager:open', {path});
        await w.context.ready; app.shell.activateById(w.id); }""",
        path.relative_to(ROOT).as_posix(),
    )
    shown = _poll(
        page,
        """() => { const n = window.jupyterapp.shell.currentWidget.node;
        const imgs = [...n.querySelectorAll('.jp-OutputArea-output img')]
            .filter(i => i.complete && i.naturalWidth > 0);
        return imgs.length ? {width: imgs[0].naturalWidth, text: [...n.querySelectorAll(
            '.jp-OutputArea-output')].map(o => o.textContent).join(' ')} : null; }""",
    )
    assert shown, "the saved view shows no picture"
    assert shown["width"] == 720
    assert "Error displaying widget" not in shown["text"], shown["text"]


#: A line of the server's log that reports a failure: an error-level record ("[E ..."), an
#: ERROR, a Python traceback, or a request refused with 405 (pyvista's trame proxy once filled
#: the log with "405 POST /proxy/<port>/paraview/").
ERROR_LINE = re.compile(r"^\[E |\bERROR\b|Traceback|\s405\s+(GET|POST|PUT|PATCH|DELETE|HEAD)\b")


def test_the_server_log_of_the_pass_holds_no_error_line(lab):
    """Last in this file: everything above ran on this server (the drags, 1,000 updates, the
    theme switch, the echoes, the saved notebook); its log (stdout and stderr) is clean."""
    _, server = lab
    server.log.flush()
    lines = server.log_path.read_text().splitlines()
    bad = [line for line in lines if ERROR_LINE.search(line)]
    assert lines, "the server wrote no log at all"
    assert not bad, "\n".join(bad[:20])
