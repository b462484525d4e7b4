"""Checks of geolab's live 3D views (pyvista scenes as View3D panels) in a lesson run live.

Used by the lessons' browser suite (suite.py) on every lesson it runs, and by
tests/test_browser_lessons3d.py:

* :func:`check_geolab_views`: every view of the current notebook, scrolled to, is drawn (its
  pixels, read back from its WebGL context, are not one colour in any panel), and the texts
  of its labels and titles are in the page;
* :func:`check_saved_and_reopened`: the live notebook saved through the server (as JupyterLab
  saves it, so geolab's saving hook runs) onto a copy of the committed lesson equals the
  committed lesson but for execution counts; reopened, every picture shows and no widget
  error does.
"""

from __future__ import annotations

import json
import shutil
import time

from .server import ARTIFACTS, ROOT

WAIT = 60  # seconds for a view to get its context and draw (polled)
#: The lesson saved after its live run (a copy of it: the lesson itself is never written).
SAVED_LESSON = "notebooks/07_loop_subdivision.ipynb"
#: Labels each lesson's views must show (read from the page, not the pictures).
LESSON_LABELS = {
    "notebooks/05_nurbs_surfaces.ipynb": ("exact NURBS torus, welded", "step 3: 48 triangles"),
    # the stencil weights and the extraordinary vertices' valence
    SAVED_LESSON: ("3/8", "1/8", "1/16", "3/32", "n=4"),
    "notebooks/08_differential_coordinates.ipynb": (
        "ant: angle phi_i between the uniform d_i and the normal nu_i",
    ),
    "notebooks/09_laplacian_editing.ipynb": (
        "fixed ring ∂Ω",
        "handle x_c and its sphere",
        "linear, θ = 90°",
        "rigid (converged), θ = 90°",
    ),
    "notebooks/10_procedural_deformation.ipynb": (
        "twist, 90 degrees",
        "taper, alpha = 1/Lambda",
        "bend, half circle",
        "stretch, delta = 0.4",
    ),
}

#: the texts of a view: a scene's labels and panel texts, a plain View3D's labels and title
_TEXTS = "'.geolab-view3d-label, .geolab-view3d-text, .geolab-view3d-title'"

JS_COUNT = """() => {
    const node = window.jupyterapp.shell.currentWidget.node;
    return node.querySelectorAll('.jp-OutputArea-output .geolab-view3d').length;
}"""

JS_TEXTS = """() => {
    const node = window.jupyterapp.shell.currentWidget.node;
    return [...node.querySelectorAll('.jp-OutputArea-output .geolab-view3d')].map(
        root => [...root.querySelectorAll(TEXTS)]
            .map(n => n.textContent));
}"""

JS_VIEW = """(k) => {
    const node = window.jupyterapp.shell.currentWidget.node;
    const root = node.querySelectorAll('.jp-OutputArea-output .geolab-view3d')[k];
    root.scrollIntoView({block: 'center'});
    const probe = root.geolabProbe ? root.geolabProbe() : null;
    const texts = [...root.querySelectorAll(TEXTS)]
        .map(n => n.textContent);
    const frames = root.dataset.frames || (root.geolabStats || {}).frames || 0;
    // a scene's probe reads each panel; a plain View3D's, its one picture
    return {probe: probe && !Array.isArray(probe) ? [probe] : probe, texts,
            frames: Number(frames),
            contexts: Number(document.body.dataset.geolabContexts || 0)};
}"""

JS_TEXTS = JS_TEXTS.replace("TEXTS", _TEXTS)
JS_VIEW = JS_VIEW.replace("TEXTS", _TEXTS)

JS_SAVE_AS = """async (path) => {
    // what JupyterLab's save does (context.save), to another path: the server's save hooks run
    const app = window.jupyterapp;
    const model = app.shell.currentWidget.context.model;
    await app.serviceManager.contents.save(path,
        {type: 'notebook', format: 'json', content: model.toJSON()});
}"""

JS_REOPEN = """async (path) => {
    // opened as a student opens a saved lesson, but with no kernel at all: the outputs alone
    const app = window.jupyterapp;
    const widget = await app.commands.execute('docmanager:open',
        {path, kernelPreference: {shouldStart: false, canStart: false}});
    // polled on a timer, not awaited: see JS_OPEN in page.py
    const deadline = Date.now() + 60000;
    while (!(widget.context.isReady && app.shell.currentWidget === widget)) {
        if (widget.isDisposed || Date.now() > deadline) {
            throw new Error(`${path}: not shown (disposed: ${widget.isDisposed})`);
        }
        if (widget.context.isReady) app.shell.activateById(widget.id);
        await new Promise((resolve) => setTimeout(resolve, 100));
    }
    const session = widget.sessionContext.session;
    return {kernel: !!(session && session.kernel)};
}"""

JS_DISPOSE = """(path) => {
    // close the tab of the notebook at path without touching its kernel (the reopened copy has
    // none); by path, since the current tab may not have followed activateById yet
    for (const widget of Array.from(window.jupyterapp.shell.widgets('main'))) {
        if (widget.context && widget.context.path === path) widget.dispose();
    }
}"""


def _view(page, k, limit=WAIT):
    deadline = time.monotonic() + limit
    while True:
        view = page.evaluate(JS_VIEW, k)
        if (view["probe"] and view["frames"] > 0) or time.monotonic() > deadline:
            return view
        time.sleep(0.1)


def check_geolab_views(page, lesson, labels=(), every=True):
    """The live views of the current notebook drawn, every panel; ``labels`` among their texts.

    ``every``: each view is scrolled to and read back (about 2 s a view in software WebGL:
    a new context, its shaders compiled); otherwise the first and the last only (the page of
    30 views in tests/test_browser_lessons3d.py checks each one). Every view's texts are read.
    Returns a record: the number of views, panels read back, distinct texts, and the most
    WebGL contexts live at once in the page (views off screen give theirs back).
    """
    began = time.monotonic()
    n = page.evaluate(JS_COUNT)
    texts = [t for view in page.evaluate(JS_TEXTS) for t in view]
    panels, most = 0, 0
    for k in range(n) if every else sorted({0, n - 1} if n else set()):
        view = _view(page, k)
        assert view["probe"], f"{lesson}: 3D view {k} has no live WebGL context on screen"
        for j, panel in enumerate(view["probe"]):
            # a blank panel is one colour with nothing off the background; a thin strip seen
            # edge on (lesson 9's last view, as in its picture) covers under 1 % of its panel
            assert panel["colours"] >= 3 and panel["drawn"] > 0.002, (
                f"{lesson}: 3D view {k}, panel {j} is not drawn: {panel}"
            )
        panels += len(view["probe"])
        most = max(most, view["contexts"])
    missing = [label for label in labels if label not in texts]
    assert not missing, f"{lesson}: labels {missing} not in its views: {sorted(set(texts))}"
    return {
        "views": n,
        "panels": panels,
        "texts": len(set(texts)),
        "labels": sorted(set(texts))[:40],
        "most_contexts": most,
        "seconds": round(time.monotonic() - began, 1),
    }


def _text(value):
    return "".join(value) if isinstance(value, list) else value


def _coalesced(outputs):
    """Consecutive stream outputs of one name joined into one, as JupyterLab shows and saves
    them (nbclient, which executes the committed lessons, may keep them apart)."""
    out = []
    for output in outputs:
        if (
            output.get("output_type") == "stream"
            and out
            and out[-1].get("output_type") == "stream"
            and out[-1].get("name") == output.get("name")
        ):
            out[-1] = dict(out[-1], text=_text(out[-1]["text"]) + _text(output["text"]))
        else:
            out.append(dict(output, text=_text(output["text"])) if "text" in output else output)
    return out


def _normalised(notebook):
    """A notebook without what a run always changes: execution counts (and the cell timings
    that the suite's JupyterLab records, which a student's does not), streams coalesced."""
    for cell in notebook["cells"]:
        if cell["cell_type"] == "code":
            cell["execution_count"] = None
            cell["outputs"] = _coalesced(cell.get("outputs", []))
            for output in cell["outputs"]:
                if "execution_count" in output:
                    output["execution_count"] = None
        cell.get("metadata", {}).pop("execution", None)
    return notebook


def check_saved_and_reopened(page, lesson):
    """Save the live lesson onto a copy of its committed file, compare, reopen, close."""
    from .page import JS_MEDIA, JS_OPEN

    began = time.monotonic()
    copy = ARTIFACTS / "saved" / lesson.replace("/", "_")
    copy.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(ROOT / lesson, copy)  # the lesson itself is never written
    path = copy.relative_to(ROOT).as_posix()
    page.evaluate(JS_SAVE_AS, path)
    committed = json.loads((ROOT / lesson).read_text())
    saved = json.loads(copy.read_text())

    def widget_pictures(notebook):
        return sum(
            "application/vnd.jupyter.widget-view+json" in o.get("data", {})
            and "image/png" in o.get("data", {})
            for c in notebook["cells"]
            for o in c.get("outputs", [])
        )

    # the live views' outputs are saved as pictures; a widget the lesson commits with its view
    # (a drag widget) keeps it
    assert widget_pictures(saved) == widget_pictures(committed), (
        f"{lesson}: {widget_pictures(saved)} saved outputs hold a widget view and a picture, "
        f"the committed lesson {widget_pictures(committed)}"
    )
    differ = [
        k
        for k, (a, b) in enumerate(
            zip(_normalised(saved)["cells"], _normalised(committed)["cells"], strict=True)
        )
        if a != b
    ]
    assert not differ, f"{lesson} saved after a live run differs from the committed one in {differ}"
    assert _normalised(saved)["metadata"] == committed["metadata"]
    saved_at = time.monotonic()
    # reopened without a kernel: only what the file holds can show
    opened = page.evaluate(JS_REOPEN, path)
    deadline = time.monotonic() + WAIT
    while True:
        media = page.evaluate(JS_MEDIA)
        loaded = [i for i in media["images"] if i["complete"] and i["width"] > 0]
        if len(loaded) >= len(media["images"]) > 0 or time.monotonic() > deadline:
            break
        time.sleep(0.2)
    # every picture saved on its own shows; an output the lesson commits as a widget view with
    # a picture (its drag widget) is drawn by JupyterLab from the saved widget state instead
    pictures = sum(
        "image/png" in o.get("data", {}) for c in committed["cells"] for o in c.get("outputs", [])
    ) - widget_pictures(committed)
    page.evaluate(JS_DISPOSE, path)
    page.evaluate(JS_OPEN, lesson)  # the live lesson, current again for the checks after this
    assert not opened["kernel"], f"{lesson} reopened with a kernel: not the check meant"
    assert not media["widgetErrors"], f"{lesson} reopened: {media['widgetErrors'][:3]}"
    assert len(loaded) == len(media["images"]) >= pictures, (
        f"{lesson} reopened: {len(loaded)} of {len(media['images'])} pictures shown, "
        f"{pictures} saved"
    )
    return {
        "pictures_reopened": len(loaded),
        "widget_views_with_pictures": widget_pictures(committed),
        "cells_compared": len(committed["cells"]),
        "seconds_save": round(saved_at - began, 1),
        "seconds_reopen": round(time.monotonic() - saved_at, 1),
    }
