"""geolab.viz.view3d.View3D in JupyterLab in Chromium: a mouse drag picks the handle and moves
the mesh there (and not far away); the title and labels are in the page.

JupyterLab is started by course.py lab (tests/browser/server.py, under a hub-style base URL),
which also loads the TCP_NODELAY extension: its line in the server log is checked. The notebook
is written to artifacts/browser/ (git-ignored) for the run. A plate of 40 x 40 vertices is
edited by the Laplacian editor (``LaplacianEditor.deform``) as the handle is dragged.
"""

from __future__ import annotations

import io
import json
import shutil
import sys
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helpers in tests/browser/
from browser.page import JS_CLEAR_AND_RUN, JS_OPEN, VIEWPORT, wait_for_run
from browser.server import ARTIFACTS, ROOT, Lab
from browser.suite import CHROMIUM_ARGS

pytestmark = pytest.mark.xdist_group("browser-view3d")

NOTEBOOK = ARTIFACTS / "view3d_drag.ipynb"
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


JS_RUN = """async (code) => {
    const k = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
    const f = k.requestExecute({code});
    let out = '';
    f.onIOPub = m => { if (m.header.msg_type === 'stream') out += m.content.text; };
    await f.done;
    return out;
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
