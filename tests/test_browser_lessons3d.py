"""The course's live 3D views (pyvista scenes as geolab View3D panels) in Chromium.

A page of 30 views, each a two-panel scene from :func:`from_plotter`, drawn by the committed
bundle (``vendor/widget.js``) through a stand-in for anywidget's model: scrolled from top to
bottom, every view is drawn when it is on screen (its pixels read back from its WebGL context
are not one colour, in both panels, and both panel titles are in the page), and the page never
holds more live WebGL contexts than a few screens of views, far under Chromium's limit of 16,
because views off screen give theirs back; the first view, scrolled back to, draws again.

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
