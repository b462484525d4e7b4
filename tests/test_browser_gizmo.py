"""The rotate gizmo of GizmoView3D (js/src/gizmo.js) in Chromium, with no kernel.

The committed bundle's ``render`` is given a stand-in for the anywidget model (get / set / on /
send, answering each rotate request with an ack), so the test needs no JupyterLab: it presses
"rotate", sweeps the mouse a quarter turn anticlockwise about the centre of the view (the axis z
points towards the camera) and reads back what the page sent: paced rotate requests whose last
angle is +π/2, then one release; the keys x and r choose the axis and the mode.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import threading
from pathlib import Path

import pytest

STATIC = Path(__file__).resolve().parents[1] / "geolab" / "viz" / "view3d" / "vendor"

PAGE = """<!doctype html><html><body><div id="out" style="width:600px"></div>
<script type="module">
import widget from "./widget.js";
const f32 = (a) => new DataView(new Float32Array(a).buffer);
const u32 = (a) => new DataView(new Uint32Array(a).buffer);
const empty = new DataView(new ArrayBuffer(0));
const state = { positions: f32([0,0,0, 1,0,0, 0,1,0, 1,1,0]), faces: u32([0,1,3, 0,3,2]),
  colors: empty, points: empty, net: empty, handle: [3], region: [], labels: [], title: "t",
  pick: "vertices", width: 600, height: 400, camera_reset: 0, gizmo: true, mode: "move",
  rotate_axis: [0, 0, 1], rotate_center: [0.5, 0.5, 0], rotate_radius: 0.3 };
const handlers = {};
const fire = (ev, ...args) => (handlers[ev] || []).forEach((h) => h(...args));
window.sent = []; window.state = state;
const model = { get: (k) => state[k], set: (k, v) => { state[k] = v; fire("change:" + k); },
  save_changes: () => {}, on: (ev, h) => { (handlers[ev] = handlers[ev] || []).push(h); },
  send: (m) => { window.sent.push(m);
    if (m.type === "rotate") setTimeout(() => fire("msg:custom", {type: "ack", seq: m.seq}, []), 30); } };
widget.render({ model, el: document.getElementById("out") });
window.ready = true;
</script></body></html>"""


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    playwright = pytest.importorskip("playwright.sync_api")
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("Debian's chromium is not installed")
    root = tmp_path_factory.mktemp("gizmo")
    (root / "index.html").write_text(PAGE)
    (root / "widget.js").write_bytes((STATIC / "widget.js").read_bytes())
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(root))
    handler.log_message = lambda *args: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        with playwright.sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path=chromium, args=["--no-sandbox", "--disable-gpu"]
            )
            tab = browser.new_page()
            errors = []
            tab.on("pageerror", lambda e: errors.append(str(e)))
            tab.goto(f"http://127.0.0.1:{server.server_address[1]}/index.html")
            tab.wait_for_function("window.ready === true", timeout=60000)
            yield tab, errors
            browser.close()
    finally:
        server.shutdown()


def test_a_quarter_sweep_sends_paced_turns_of_a_quarter_then_a_release(page):
    import math

    tab, errors = page
    names = tab.eval_on_selector_all(
        ".geolab-view3d-gizmo button", "b => b.map(e => e.textContent)"
    )
    assert names == ["move", "rotate (r)", "x", "y", "z"]
    tab.click(".geolab-view3d-gizmo button:nth-child(2)")
    assert tab.evaluate("state.mode") == "rotate"
    left, top, width, height = tab.eval_on_selector(
        "canvas",
        "e => { const r = e.getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; }",
    )
    cx, cy = left + width / 2, top + height / 2  # the centre (0.5, 0.5, 0) projects here
    tab.mouse.move(cx + 100, cy)
    tab.mouse.down()
    steps = 20
    for k in range(1, steps + 1):  # a quarter circle, anticlockwise on the screen
        a = (math.pi / 2) * k / steps
        tab.mouse.move(cx + 100 * math.cos(a), cy - 100 * math.sin(a))
    tab.mouse.up()
    tab.wait_for_function(
        "window.sent.length && window.sent[window.sent.length - 1].type === 'release'",
        timeout=30000,
    )
    sent = tab.evaluate("window.sent")
    turns = [m for m in sent if m["type"] == "rotate"]
    assert sent[-1] == {"type": "release", "target": "rotate", "index": -1}
    assert all(m["axis"] == [0, 0, 1] for m in turns)
    assert abs(turns[-1]["angle"] - math.pi / 2) < 0.05, turns[-1]
    assert len({m["gesture"] for m in turns}) == 1
    # one request in flight at a time: later moves replaced the pending one (none lost at the end)
    assert len(turns) <= steps
    assert [m for m in sent if m["type"] in ("pick", "drag")] == [], "a turn is no pick"
    tab.focus(".geolab-view3d")
    tab.keyboard.press("x")
    tab.keyboard.press("r")
    assert tab.evaluate("state.rotate_axis") == [1, 0, 0]
    assert tab.evaluate("state.mode") == "move"
    assert errors == []
