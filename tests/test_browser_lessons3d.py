"""The course's live 3D views (pyvista scenes as geolab View3D panels) in Chromium.

A page of 30 views, each a two-panel scene from :func:`from_plotter`, drawn by the committed
bundle (``vendor/widget.js``) through a stand-in for anywidget's model: scrolled from top to
bottom, every view is drawn when it is on screen (its pixels read back from its WebGL context
are not one colour, in both panels, and both panel titles are in the page), and the page never
holds more live WebGL contexts than a few screens of views, far under Chromium's limit of 16,
because views off screen give theirs back; the first view, scrolled back to, draws again.
Mixed in are 10 plain View3D views (the drag controls of lessons 5, 7, 9 and 10), which give
their contexts back in the same way (js/src/visibility.js): each is drawn when scrolled to, one
that receives an update while it has no context shows the updated mesh once scrolled back to,
and one in a hidden container (as a JupyterLab tab in the background) gives its context back
and draws again when shown.

The lessons run live in JupyterLab are checked by the lessons' browser suite, which runs them
anyway (tests/browser/views3d.py, called from tests/browser/suite.py for every lesson): every
view drawn with its labels (lesson 7: valences "n=4", stencil weights "3/8", "1/16", "3/32"),
and lesson 7 saved after its live run equal to the committed lesson but for execution counts,
then reopened with every picture shown. A second JupyterLab running lesson 7 here took 2.5 min
(measured), over this module's share of the CI time.
"""

from __future__ import annotations

import base64
import shutil
import sys
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helpers in tests/browser/
from _launch import CHROMIUM_ARGS
from browser.server import ROOT

pytestmark = pytest.mark.xdist_group("browser-lessons3d")

BUNDLE = ROOT / "geolab" / "viz" / "view3d" / "vendor" / "widget.js"
WAIT = 60  # seconds for anything to appear on a loaded 2-core machine (polled, not slept)
N_VIEWS = 30
N_DRAG_VIEWS = 10  # plain View3D views, one after every third scene
SHRINK = 0.4  # the update sent to a released View3D scales its mesh about its centre
CHROMIUM_CONTEXT_LIMIT = 16


def _chromium():
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("no system Chromium (Debian's chromium package); no browser is downloaded")
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="the playwright package is in the test extra"
    )
    return chromium, sync_api


def _jsonable(value):
    """The view's state with its byte buffers as {"b64": ...} (the stand-in model decodes)."""
    if isinstance(value, bytes):
        return {"b64": base64.b64encode(value).decode("ascii")}
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_jsonable(v) for v in value]
    return value


# A stand-in for anywidget's model (get / on / send), with the buffers as DataViews as
# ipywidgets gives them; one view per entry of `kinds` ("panels": the scene, "drag": the plain
# View3D), one below the other, 600 px apart. The drag views' models keep their listeners, so
# the test can send them a custom message (window.geolabModels).
JS_PAGE = """async ({source, state, drag, kinds}) => {
    const url = URL.createObjectURL(new Blob([source], {type: 'text/javascript'}));
    const widget = (await import(url)).default;
    const decode = (v) => {
        if (v && typeof v === 'object' && !Array.isArray(v)) {
            if (typeof v.b64 === 'string') {
                const raw = atob(v.b64), bytes = new Uint8Array(raw.length);
                for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
                return new DataView(bytes.buffer);
            }
            return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, decode(x)]));
        }
        return Array.isArray(v) ? v.map(decode) : v;
    };
    const traits = decode(state), dragTraits = decode(drag);
    document.body.style.margin = '0';
    window.geolabModels = [];
    for (const kind of kinds) {
        const el = document.createElement('div');
        el.style.cssText = 'width: 800px; margin-bottom: 600px';
        document.body.appendChild(el);
        let model;
        if (kind === 'panels') {
            model = {get: (name) => traits[name], on() {}, off() {}, send() {}};
        } else {
            const own = {...dragTraits}, handlers = {};
            model = {get: (name) => own[name], send() {},
                     on: (event, fn) => { (handlers[event] = handlers[event] || []).push(fn); },
                     off: (event, fn) => {
                         handlers[event] = (handlers[event] || []).filter((f) => f !== fn); },
                     emit: (event, ...args) => (handlers[event] || []).forEach((f) => f(...args))};
        }
        window.geolabModels.push(model);
        widget.render({model, el});
    }
    return document.querySelectorAll('.geolab-view3d').length;
}"""

# a released View3D gets an update of every position (no indices): its mesh shrunk about its
# centre; what applies it is the view's message handler, as for the kernel's answers
JS_SHRINK = """({k, shrink}) => {
    const model = window.geolabModels[k];
    const p = model.get('positions');
    const xyz = new Float32Array(p.buffer.slice(p.byteOffset, p.byteOffset + p.byteLength));
    const n = xyz.length / 3, c = [0, 1, 2].map((a) => {
        let s = 0; for (let i = 0; i < n; i++) s += xyz[3 * i + a]; return s / n; });
    for (let i = 0; i < xyz.length; i++) xyz[i] = c[i % 3] + shrink * (xyz[i] - c[i % 3]);
    model.emit('msg:custom', {type: 'update', target: 'mesh', seq: 1},
               [new DataView(new Uint32Array(0).buffer), new DataView(xyz.buffer)]);
}"""

JS_DISPLAY = """([k, how]) => {
    document.querySelectorAll('.geolab-view3d')[k].parentElement.style.display = how;
}"""

JS_VIEWS = """() => [...document.querySelectorAll('.geolab-view3d')].map((root) => {
    const r = root.getBoundingClientRect();
    return {top: r.top, bottom: r.bottom, context: root.dataset.context || 'off',
            frames: Number(root.dataset.frames || (root.geolabStats || {}).frames || 0),
            texts: [...root.querySelectorAll(
                       '.geolab-view3d-label, .geolab-view3d-text, .geolab-view3d-title')]
                   .filter(n => n.style.display !== 'none').map(n => n.textContent)};
})"""

JS_PROBE = """(k) => {
    const root = document.querySelectorAll('.geolab-view3d')[k];
    return root && root.geolabProbe ? root.geolabProbe() : null;
}"""


def _two_panel_state():
    import geolab
    from geolab.viz.scene.panels import panels_plotter
    from geolab.viz.view3d.from_plotter import from_plotter

    V, F = geolab.octahedron()
    view = from_plotter(panels_plotter([(V, F), (geolab.twist(V, 0.5), F)], ["left", "right"]))
    return _jsonable({"panels": view.panels, "window": view.window})


def _drag_state():
    """The traits of a plain View3D as lessons 7-10's drag controls make it."""
    import geolab
    from geolab.viz.view3d import View3D

    V, F = geolab.octahedron()
    view = View3D(V, F, handle=[0], labels=[("v0", ("vertex", 0))], title="drag", height=360)
    names = ("positions", "faces", "colors", "points", "net", "handle", "region", "labels")
    names += ("title", "pick", "width", "height", "camera_reset")
    return _jsonable({name: getattr(view, name) for name in names})


def _kinds():
    """30 scenes with a plain View3D after every third: 40 views."""
    kinds = []
    for k in range(N_VIEWS):
        kinds.append("panels")
        if k % 3 == 2 and kinds.count("drag") < N_DRAG_VIEWS:
            kinds.append("drag")
    return kinds


def _scroll_to(page, k):
    page.evaluate(
        "(k) => document.querySelectorAll('.geolab-view3d')[k].scrollIntoView({block: 'center'})",
        k,
    )


def _assert_drawn(kind, k, probe, texts):
    assert probe is not None, f"view {k} ({kind}) has no live WebGL context once on screen"
    if kind == "drag":
        # a drawn mesh: background and shaded faces (the octahedron fills ~4% of the picture)
        assert probe["colours"] >= 3 and probe["drawn"] > 0.02, f"View3D {k} not drawn: {probe}"
        assert {"v0", "drag"} <= set(texts), texts
        return
    assert len(probe) == 2, f"view {k}: {len(probe)} panels drawn, not 2"
    for side, panel in zip(("left", "right"), probe):
        # a drawn mesh: background, edges and shaded faces, a good share of the panel
        assert panel["colours"] >= 3 and panel["drawn"] > 0.05, (
            f"view {k}, {side} panel is not drawn: {panel}"
        )
    assert {"left", "right"} <= set(texts), texts


def _assert_shrunk(k, probe, before):
    """View3D k draws its mesh shrunk by SHRINK: about SHRINK**2 of the pixels it had."""
    assert probe is not None, f"View3D {k} has no live WebGL context once on screen"
    ratio = probe["drawn"] / before["drawn"]
    assert probe["colours"] >= 3 and 0.5 * SHRINK**2 < ratio < 2 * SHRINK**2, (probe, before)


def _wait_drawn(page, k, limit=WAIT):
    """Poll view k until its context is live and it has drawn; its probe (per panel)."""
    deadline = time.monotonic() + limit
    while True:
        probe = page.evaluate(JS_PROBE, k)
        views = page.evaluate(JS_VIEWS)
        if (probe and views[k]["frames"] > 0 and views[k]["context"] == "on") or (
            time.monotonic() > deadline
        ):
            return probe, views
        time.sleep(0.1)


def test_thirty_views_each_drawn_when_scrolled_to(tmp_path):
    chromium, sync_api = _chromium()
    state, drag = _two_panel_state(), _drag_state()
    kinds = _kinds()
    first_drag = kinds.index("drag")
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1000, "height": 800})
        page.goto("about:blank")
        source = BUNDLE.read_text()
        count = page.evaluate(
            JS_PAGE, {"source": source, "state": state, "drag": drag, "kinds": kinds}
        )
        assert count == len(kinds) == N_VIEWS + N_DRAG_VIEWS
        most_live = 0
        first_seen = None
        for k, kind in enumerate(kinds):
            _scroll_to(page, k)
            probe, views = _wait_drawn(page, k)
            live = sum(v["context"] == "on" for v in views)
            most_live = max(most_live, live)
            _assert_drawn(kind, k, probe, views[k]["texts"])
            if k == first_drag:
                first_seen = probe
        # views far off screen gave their contexts back: only those near the window are live
        assert most_live <= 4 < CHROMIUM_CONTEXT_LIMIT, most_live
        # the first View3D, released at the bottom of the page, gets an update: applied to its
        # arrays now, drawn once it is back on screen (a quarter or less of the pixels it had)
        views = page.evaluate(JS_VIEWS)
        assert views[first_drag]["context"] == "off", views[first_drag]
        page.evaluate(JS_SHRINK, {"k": first_drag, "shrink": SHRINK})
        _scroll_to(page, first_drag)
        probe, views = _wait_drawn(page, first_drag)
        _assert_shrunk(first_drag, probe, first_seen)
        # on screen but in a hidden container (a JupyterLab tab in the background): released,
        # then drawn again when shown
        page.evaluate(JS_DISPLAY, [first_drag, "none"])
        deadline = time.monotonic() + WAIT
        while page.evaluate(JS_VIEWS)[first_drag]["context"] != "off":
            assert time.monotonic() < deadline, "a hidden View3D kept its WebGL context"
            time.sleep(0.1)
        page.evaluate(JS_DISPLAY, [first_drag, ""])
        probe, views = _wait_drawn(page, first_drag)
        _assert_shrunk(first_drag, probe, first_seen)
        assert {"v0", "drag"} <= set(views[first_drag]["texts"]), views[first_drag]["texts"]
        # the first view, scrolled back to, draws again in a new context
        page.evaluate("() => window.scrollTo(0, 0)")
        probe, _ = _wait_drawn(page, 0)
        assert probe is not None and all(panel["colours"] >= 3 for panel in probe)
        browser.close()
