"""The course's live 3D views (pyvista scenes as geolab View3D panels) in Chromium.

* A page of 30 views, each a two-panel scene from :func:`from_plotter`, drawn by the committed
  bundle (``vendor/widget.js``) through a stand-in for anywidget's model: scrolled from top to
  bottom, every view is drawn when it is on screen (its pixels read back from its WebGL context
  are not one colour), and the page never holds more live WebGL contexts than a few screens of
  views, far under Chromium's limit of 16, because views off screen give theirs back.
* Lesson 7 (13 views) run live in JupyterLab (started by course.py lab, tests/browser/server.py):
  every view is drawn, with its labels (valences "n=...", stencil weights "3/8", titles) in the
  page; then the notebook is saved, and the saved file differs from the committed lesson in
  execution counts only (geolab's saving extension keeps each view's static picture, the same
  bytes as the static run's); reopened, every picture shows and no widget error does.
"""

from __future__ import annotations

import base64
import difflib
import json
import re
import shutil
import sys
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helpers in tests/browser/
from browser.page import JS_CLEAR_AND_RUN, JS_MEDIA, JS_OPEN, VIEWPORT, wait_for_run
from browser.server import ARTIFACTS, ROOT, Lab
from browser.suite import CHROMIUM_ARGS

pytestmark = pytest.mark.xdist_group("browser-lessons3d")

BUNDLE = ROOT / "geolab" / "viz" / "view3d" / "vendor" / "widget.js"
LESSON = "notebooks/07_loop_subdivision.ipynb"
WAIT = 60  # seconds for anything to appear on a loaded 2-core machine (polled, not slept)
N_VIEWS = 30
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
# ipywidgets gives them; N views of the same state, one below the other, 900 px apart.
JS_PAGE = """async ({source, state, n}) => {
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
    const traits = decode(state);
    document.body.style.margin = '0';
    for (let k = 0; k < n; k++) {
        const el = document.createElement('div');
        el.style.cssText = 'width: 800px; margin-bottom: 600px';
        document.body.appendChild(el);
        const model = {get: (name) => traits[name], on() {}, off() {}, send() {}};
        widget.render({model, el});
    }
    return document.querySelectorAll('.geolab-view3d-panels').length;
}"""

JS_VIEWS = """() => [...document.querySelectorAll('.geolab-view3d-panels')].map((root) => {
    const r = root.getBoundingClientRect();
    return {top: r.top, bottom: r.bottom, context: root.dataset.context || 'off',
            frames: Number(root.dataset.frames || 0),
            texts: [...root.querySelectorAll('.geolab-view3d-label, .geolab-view3d-text')]
                   .filter(n => n.style.display !== 'none').map(n => n.textContent)};
})"""

JS_PROBE = """(k) => {
    const root = document.querySelectorAll('.geolab-view3d-panels')[k];
    return root && root.geolabProbe ? root.geolabProbe() : null;
}"""


def _two_panel_state():
    import geolab
    from geolab.viz.scene.panels import panels_plotter
    from geolab.viz.view3d.from_plotter import from_plotter

    V, F = geolab.octahedron()
    view = from_plotter(panels_plotter([(V, F), (geolab.twist(V, 0.5), F)], ["left", "right"]))
    return _jsonable({"panels": view.panels, "window": view.window})


def _wait_drawn(page, k, limit=WAIT):
    """Poll view k until its context is live and it has drawn; its probe (per panel)."""
    deadline = time.monotonic() + limit
    while True:
        probe = page.evaluate(JS_PROBE, k)
        views = page.evaluate(JS_VIEWS)
        if (probe and views[k]["frames"] > 0) or time.monotonic() > deadline:
            return probe, views
        time.sleep(0.1)


def test_thirty_views_each_drawn_when_scrolled_to(tmp_path):
    chromium, sync_api = _chromium()
    state = _two_panel_state()
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1000, "height": 800})
        page.goto("about:blank")
        count = page.evaluate(JS_PAGE, {"source": BUNDLE.read_text(), "state": state, "n": N_VIEWS})
        assert count == N_VIEWS
        most_live = 0
        for k in range(N_VIEWS):
            page.evaluate(
                "(k) => document.querySelectorAll('.geolab-view3d-panels')[k]"
                ".scrollIntoView({block: 'center'})",
                k,
            )
            probe, views = _wait_drawn(page, k)
            live = sum(v["context"] == "on" for v in views)
            most_live = max(most_live, live)
            assert probe is not None, f"view {k} has no live WebGL context once on screen"
            assert len(probe) == 2, f"view {k}: {len(probe)} panels drawn, not 2"
            for side, panel in zip(("left", "right"), probe):
                # a drawn mesh: background, edges and shaded faces, a good share of the panel
                assert panel["colours"] >= 3 and panel["drawn"] > 0.05, (
                    f"view {k}, {side} panel is not drawn: {panel}"
                )
            assert {"left", "right"} <= set(views[k]["texts"]), views[k]["texts"]
        # views far off screen gave their contexts back: only those near the window are live
        assert most_live <= 4 < CHROMIUM_CONTEXT_LIMIT, most_live
        # the first view, scrolled back to, draws again in a new context
        page.evaluate("() => window.scrollTo(0, 0)")
        probe, _ = _wait_drawn(page, 0)
        assert probe is not None and all(panel["colours"] >= 3 for panel in probe)
        browser.close()


# ---- lesson 7 live in JupyterLab, saved, reopened ------------------------------------------
COPY = ARTIFACTS / "lessons3d" / Path(LESSON).name
EXECUTION_COUNT = re.compile(r'^\s*"execution_count": (\d+|null),?$')
LABELS_EXPECTED = ("3/8", "1/8", "1/16", "3/32", "n=4")  # stencil weights, valences

JS_SAVE = """async () => {
    const app = window.jupyterapp;
    await app.commands.execute('docmanager:save');
}"""

JS_CLOSE = """async () => {
    const widget = window.jupyterapp.shell.currentWidget;
    await widget.sessionContext.shutdown();
    widget.dispose();
}"""


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    chromium, sync_api = _chromium()
    COPY.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(ROOT / LESSON, COPY)  # saved over by the test, never the lesson itself
    server = Lab(tmp_path_factory.mktemp("lab-lessons3d"))
    try:
        server.wait_until_up()
        # a student's JupyterLab records no cell timings (the suite's settings do): a saved
        # lesson would carry them
        import urllib.request

        request = urllib.request.Request(
            f"{server.url}/lab/api/settings/@jupyterlab/notebook-extension:tracker"
            f"?token={server.token}",
            data=json.dumps(
                {"raw": json.dumps({"windowingMode": "none", "recordTiming": False})}
            ).encode(),
            method="PUT",
            headers={"Content-Type": "application/json"},
        )
        urllib.request.urlopen(request, timeout=30).close()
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


JS_NOTEBOOK_VIEWS = """() => {
    const node = window.jupyterapp.shell.currentWidget.node;
    return [...node.querySelectorAll('.jp-OutputArea-output .geolab-view3d-panels')].length;
}"""

JS_NOTEBOOK_VIEW = """(k) => {
    const node = window.jupyterapp.shell.currentWidget.node;
    const root = node.querySelectorAll('.jp-OutputArea-output .geolab-view3d-panels')[k];
    root.scrollIntoView({block: 'center'});
    const probe = root.geolabProbe ? root.geolabProbe() : null;
    const texts = [...root.querySelectorAll('.geolab-view3d-label, .geolab-view3d-text')]
        .map(n => n.textContent);
    return {probe, texts, frames: Number(root.dataset.frames || 0)};
}"""


def _view_drawn(page, k, limit=WAIT):
    deadline = time.monotonic() + limit
    while True:
        view = page.evaluate(JS_NOTEBOOK_VIEW, k)
        if (view["probe"] and view["frames"] > 0) or time.monotonic() > deadline:
            return view
        time.sleep(0.1)


def _changed_lines(before, after):
    """The lines of a diff of two texts (git's view of the saved notebook), +/- marked."""
    diff = difflib.unified_diff(before.splitlines(), after.splitlines(), lineterm="", n=0)
    return [line for line in diff if line[:1] in "+-" and not line.startswith(("+++", "---"))]


def test_lesson7_live_views_drawn_saved_and_reopened(lab):
    page, server = lab
    path = COPY.relative_to(ROOT).as_posix()
    committed = (ROOT / LESSON).read_text()
    page.evaluate(JS_OPEN, path)
    page.evaluate(JS_CLEAR_AND_RUN)
    state = wait_for_run(page, path)
    errors = [o["text"] for c in state["cells"] for o in c["outputs"] if o["type"] == "error"]
    assert not errors, errors
    n = page.evaluate(JS_NOTEBOOK_VIEWS)
    pictures = json.loads(committed)
    expected = sum(
        "image/jpeg" in o.get("data", {}) for c in pictures["cells"] for o in c.get("outputs", [])
    )  # the lesson's 3D pictures are pyvista's (PNG and JPEG); matplotlib's are PNG only
    assert n == expected >= 13, (n, expected)  # the issue counted 13
    texts = []
    for k in range(n):
        view = _view_drawn(page, k)
        assert view["probe"], f"view {k} of {LESSON} has no live WebGL context on screen"
        for j, panel in enumerate(view["probe"]):
            assert panel["colours"] >= 3 and panel["drawn"] > 0.02, (k, j, panel)
        texts.extend(view["texts"])
    for label in LABELS_EXPECTED:
        assert label in texts, f"no label {label!r} in the lesson's views: {sorted(set(texts))}"
    titles = [t for t in texts if t.startswith("initial mesh")]
    assert titles, "the first view's title is missing"

    # saved: the file differs from the committed lesson in execution counts only
    page.evaluate(JS_SAVE)
    saved = COPY.read_text()
    changed = _changed_lines(committed, saved)
    others = [line for line in changed if not EXECUTION_COUNT.match(line[1:])]
    assert not others, f"{len(others)} changed lines besides execution counts: {others[:6]}"
    assert "geolab.viz.view3d.saving" in server.log_path.read_text()

    # reopened (a new kernel, which holds none of the run's widgets): every picture shows
    page.evaluate(JS_CLOSE)
    page.evaluate(JS_OPEN, path)
    deadline = time.monotonic() + WAIT
    while True:
        media = page.evaluate(JS_MEDIA)
        loaded = [i for i in media["images"] if i["complete"] and i["width"] > 0]
        if len(loaded) >= len(media["images"]) > 0 or time.monotonic() > deadline:
            break
        time.sleep(0.2)
    assert not media["widgetErrors"], media["widgetErrors"][:3]
    assert len(loaded) == len(media["images"]) >= expected, (len(loaded), len(media["images"]))
    page.evaluate(JS_CLOSE)
