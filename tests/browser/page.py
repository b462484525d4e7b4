"""What the browser test does in JupyterLab's page: JavaScript run there, and checks on it.

``jupyterapp`` is JupyterLab's application object, exposed by
``--LabApp.expose_app_in_browser``; the test drives JupyterLab's own commands through it.
"""

from __future__ import annotations

import os
import time

VIEWPORT = {"width": 1280, "height": 900}
# The narrowest and widest windows a lesson must fit: no widget may overflow its cell there.
FIT_WIDTHS = (1024, 1920)
LESSON_LIMIT = 180  # seconds for one lesson to finish running: a guard against a hang

JS_OPEN = """async (path) => {
    // Open (or reveal) a notebook, wait for its kernel and make it the current tab. The waits
    // poll on a timer instead of awaiting JupyterLab's own promises: a widget disposed meanwhile
    // leaves those pending with nothing holding them (playwright reports "Resulting promise was
    // garbage collected"); here it is reopened instead, and a deadline names what was missing.
    const app = window.jupyterapp;
    const pause = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
    const deadline = Date.now() + 120000;
    let widget = null;
    let opened = 0;
    while (Date.now() < deadline) {
        if (!widget || widget.isDisposed) {
            widget = await app.commands.execute('docmanager:open', {path});
            opened += 1;
        }
        const kernel = widget.sessionContext.session && widget.sessionContext.session.kernel;
        if (widget.context.isReady && widget.sessionContext.isReady && kernel) {
            if (app.shell.currentWidget !== widget) app.shell.activateById(widget.id);
            if (app.shell.currentWidget === widget) return widget.id;
        }
        await pause(100);
    }
    const session = widget && widget.sessionContext.session;
    throw new Error(`${path} not ready after 120 s (opened ${opened} times): ` + JSON.stringify({
        disposed: widget && widget.isDisposed, contextReady: widget && widget.context.isReady,
        sessionReady: widget && widget.sessionContext.isReady, kernel: !!(session && session.kernel),
        current: app.shell.currentWidget && app.shell.currentWidget.id}));
}"""

JS_CLEAR_AND_RUN = """async () => {
    const app = window.jupyterapp;
    await app.commands.execute('notebook:clear-all-cell-outputs');
    await app.commands.execute('notebook:run-all-cells');
}"""

JS_STATE = """() => {
    const widget = window.jupyterapp.shell.currentWidget;
    const cells = [];
    const model = widget.content.model;
    for (let i = 0; i < model.cells.length; i++) {
        const cell = model.cells.get(i);
        if (cell.type !== 'code') continue;
        const outputs = cell.outputs.toJSON();
        const timing = cell.getMetadata('execution') || {};
        const began = Date.parse(timing['iopub.execute_input']);
        const ended = Date.parse(timing['shell.execute_reply']);
        cells.push({index: i, count: cell.executionCount,
                    seconds: ended >= began ? (ended - began) / 1000 : null,
                    outputs: outputs.map(o => ({
            type: o.output_type, name: o.name || null,
            text: o.output_type === 'stream' ? String(o.text).slice(0, 2000) :
                  o.output_type === 'error' ? `${o.ename}: ${o.evalue}` : null,
            mimes: o.data ? Object.keys(o.data) : []}))});
    }
    const kernel = widget.sessionContext.session && widget.sessionContext.session.kernel;
    const busyPrompts = [...widget.node.querySelectorAll('.jp-InputPrompt')]
        .filter(p => p.textContent.includes('*')).length;
    return {status: kernel ? kernel.status : 'none', cells, busyPrompts};
}"""

JS_MEDIA = """() => {
    const node = window.jupyterapp.shell.currentWidget.node;
    const outputs = '.jp-OutputArea-output';
    const images = [...node.querySelectorAll(`${outputs} img`)].map(img => ({
        complete: img.complete, width: img.naturalWidth, height: img.naturalHeight,
        src: img.src.slice(0, 60) + '#' + img.src.length + ':' + img.src.slice(-40)}));
    const iframes = node.querySelectorAll(`${outputs} iframe`).length;
    const canvases = node.querySelectorAll(`${outputs} canvas`).length;
    const widgetErrors = [...node.querySelectorAll(`${outputs}`)]
        .filter(o => /Error displaying widget|Failed to load model class/.test(o.textContent))
        .map(o => o.textContent.slice(0, 300));
    const tracebacks = [...node.querySelectorAll(
        `${outputs}[data-mime-type="application/vnd.jupyter.stderr"]`)]
        .map(o => o.textContent).filter(t => /Traceback|Error/.test(t))
        .map(t => t.slice(0, 1500));
    return {images, iframes, canvases, widgetErrors, tracebacks};
}"""

JS_FACES = """async () => {
    // The colour of each figure's corner pixel, read back through a canvas: a figure keeps a
    // white, opaque face on a dark page only if this is (255, 255, 255, 255) or close.
    const node = window.jupyterapp.shell.currentWidget.node;
    const result = [];
    for (const img of node.querySelectorAll('.jp-OutputArea-output img')) {
        await img.decode().catch(() => null);
        const canvas = document.createElement('canvas');
        canvas.width = img.naturalWidth; canvas.height = img.naturalHeight;
        const ctx = canvas.getContext('2d');
        ctx.drawImage(img, 0, 0);
        const px = (x, y) => Array.from(ctx.getImageData(x, y, 1, 1).data);
        result.push({corners: [px(1, 1), px(canvas.width - 2, canvas.height - 2)],
                     width: img.naturalWidth});
    }
    return result;
}"""

JS_SCROLL_TOP = """() => {
    const node = window.jupyterapp.shell.currentWidget.node;
    const scroller = node.querySelector('.jp-WindowedPanel-outer') || node;
    scroller.scrollTop = 0;
    return scroller.scrollHeight;
}"""

JS_OVERFLOW = """() => {
    // Everything a widget shows must lie inside its output cell, and no slider's value or
    // label may be cut off: report every element that sticks out or whose text is clipped.
    const node = window.jupyterapp.shell.currentWidget.node;
    const problems = [];
    const describe = el => (el.className && el.className.baseVal === undefined ?
        String(el.className).split(' ').filter(c => c.startsWith('widget') ||
        c.startsWith('jupyter')).slice(0, 2).join('.') : el.tagName.toLowerCase()) || el.tagName;
    const outputs = [...node.querySelectorAll('.jp-OutputArea-output')];
    outputs.forEach((out, k) => {
        const box = out.getBoundingClientRect();
        if (box.width === 0) return;
        const parts = out.querySelectorAll(
            '.jupyter-widgets, .widget-readout, .widget-label, .widget-slider, img');
        for (const el of parts) {
            const r = el.getBoundingClientRect();
            if (r.width === 0 || r.height === 0) continue;
            if (r.right > box.right + 1 || r.left < box.left - 1) {
                problems.push({output: k, element: describe(el), kind: 'outside its cell',
                               right: Math.round(r.right), cell_right: Math.round(box.right)});
            }
        }
        for (const el of out.querySelectorAll('.widget-readout, .widget-label')) {
            if (el.offsetWidth > 0 && el.scrollWidth > el.clientWidth + 1) {
                problems.push({output: k, element: describe(el), kind: 'text cut off',
                               text: el.textContent.trim().slice(0, 40),
                               needs: el.scrollWidth, has: el.clientWidth});
            }
        }
        if (out.querySelector('.jupyter-widgets') && out.scrollWidth > out.clientWidth + 1) {
            problems.push({output: k, element: 'output', kind: 'scrolls sideways',
                           needs: out.scrollWidth, has: out.clientWidth});
        }
    });
    return {problems, widgets: node.querySelectorAll('.jp-OutputArea-output .jupyter-widgets').length};
}"""

# run code in the current notebook's kernel; resolves to what it printed
JS_RUN = """async (code) => {
    const k = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
    const f = k.requestExecute({code});
    let out = '';
    f.onIOPub = m => { if (m.header.msg_type === 'stream') out += m.content.text; };
    await f.done;
    return out;
}"""

JS_CLOSE = """async (path) => {
    // shut the kernel of the notebook at path down and close its tab (the one named, whichever
    // tab is current)
    const app = window.jupyterapp;
    for (const widget of Array.from(app.shell.widgets('main'))) {
        if (widget.context && widget.context.path === path) {
            await widget.sessionContext.shutdown();
            widget.dispose();
        }
    }
}"""


def wait_for_run(page, lesson):
    """Poll until every code cell has run and the kernel is idle; return the final state."""
    deadline = time.monotonic() + LESSON_LIMIT
    stable = 0
    while time.monotonic() < deadline:
        state = page.evaluate(JS_STATE)
        done = (
            state["status"] == "idle"
            and state["busyPrompts"] == 0
            and all(c["count"] is not None for c in state["cells"])
        )
        errors = [o["text"] for c in state["cells"] for o in c["outputs"] if o["type"] == "error"]
        if errors:
            return state
        stable = stable + 1 if done else 0
        if stable >= 2:  # idle twice in a row: not a pause between two queued cells
            return state
        time.sleep(0.2)
    raise AssertionError(f"{lesson} did not finish running within {LESSON_LIMIT} s")


def wait_for_media(page, lesson, limit=30):
    deadline = time.monotonic() + limit
    while True:
        media = page.evaluate(JS_MEDIA)
        loaded = all(i["complete"] and i["width"] > 0 for i in media["images"])
        if loaded or time.monotonic() > deadline:
            return media
        time.sleep(0.2)


def screenshot_notebook(page, path, width=None):
    """The whole notebook in one picture: a viewport as tall as its content, then back."""
    width = VIEWPORT["width"] if width is None else width
    page.set_viewport_size({"width": width, "height": VIEWPORT["height"]})
    page.wait_for_timeout(300)
    height = min(page.evaluate(JS_SCROLL_TOP) + 160, 14000)
    page.set_viewport_size({"width": width, "height": max(height, 900)})
    page.wait_for_timeout(400)
    page.evaluate(JS_SCROLL_TOP)
    page.screenshot(path=str(path))
    page.set_viewport_size(VIEWPORT)


def check_fit(page, lesson, folder, widths=FIT_WIDTHS):
    """At each window width: a screenshot, and no widget that overflows its cell or clips text.

    Returns one record per width; fails listing what sticks out.
    """
    from pathlib import Path

    records = []
    for width in widths:
        page.set_viewport_size({"width": width, "height": VIEWPORT["height"]})
        page.wait_for_timeout(600)  # JupyterLab lays the cells out again
        found = page.evaluate(JS_OVERFLOW)
        records.append({"width": width, "widgets": found["widgets"], "problems": found["problems"]})
        # the window as the student sees it at this width (the whole notebook is shot once, at
        # the default width, by the caller: a full-height picture costs seconds)
        page.screenshot(path=str(Path(folder) / f"{Path(lesson).stem}-{width}px.png"))
    page.set_viewport_size(VIEWPORT)
    bad = [(r["width"], p) for r in records for p in r["problems"]]
    assert not bad, f"{lesson}: widgets that do not fit their cell (width, problem): {bad}"
    return records


def run_lesson(page, lesson, theme):
    start = time.monotonic()
    page.evaluate(JS_OPEN, lesson)
    opened = time.monotonic() - start  # the notebook is shown and its kernel is ready
    page.evaluate(JS_CLEAR_AND_RUN)
    state = wait_for_run(page, lesson)
    ran = time.monotonic() - start
    media = wait_for_media(page, lesson)
    rendered = time.monotonic() - start
    counts = [c["count"] for c in state["cells"]]
    errors = [
        f"cell {c['index']}: {o['text']}"
        for c in state["cells"]
        for o in c["outputs"]
        if o["type"] == "error"
    ]
    stderr = [
        f"cell {c['index']}: {o['text']}"
        for c in state["cells"]
        for o in c["outputs"]
        if o["type"] == "stream" and o["name"] == "stderr"
    ]
    slowest = sorted(
        (c for c in state["cells"] if c["seconds"] is not None), key=lambda c: -c["seconds"]
    )[:3]
    record = {
        "lesson": lesson,
        "theme": theme,
        "seconds_to_last_output": round(ran, 1),
        "seconds_to_kernel_ready": round(opened, 1),
        "seconds_to_rendered": round(rendered, 1),
        "seconds_in_cells": round(sum(c["seconds"] or 0 for c in state["cells"]), 1),
        "slowest_cells": [(c["index"], round(c["seconds"], 2)) for c in slowest],
        "load_average": [round(x, 1) for x in os.getloadavg()],
        "code_cells": len(counts),
        "images": len(media["images"]),
        "iframes": media["iframes"],
        "stderr": stderr,
    }
    assert not errors, f"{lesson}: error outputs:\n" + "\n".join(errors)
    assert not media["tracebacks"], f"{lesson}: tracebacks:\n" + "\n".join(media["tracebacks"])
    assert not media["widgetErrors"], f"{lesson}: widgets failed:\n{media['widgetErrors']}"
    assert counts == list(range(1, len(counts) + 1)), (
        f"{lesson}: cells did not run once each, in order, in a fresh kernel: {counts}"
    )
    broken = [i for i in media["images"] if not (i["complete"] and i["width"] > 0)]
    assert not broken, f"{lesson}: images that did not load: {broken}"
    return record


def drag_weight_slider(page):
    """Drag a weight slider's handle to the right; the figure beside it must change."""
    sliders = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .widget-slider")
    assert sliders.count() > 0, "the NURBS lesson shows no slider"
    labels = [
        sliders.nth(k).locator(".widget-label").first.inner_text().strip()
        for k in range(sliders.count())
    ]
    # a weight slider is labelled w_i (as text, or typeset by MathJax); else take the first
    k = next((k for k, text in enumerate(labels) if text.lower().startswith("w")), 0)
    slider = sliders.nth(k)
    handle = slider.locator(".noUi-handle").first
    readout = slider.locator(".widget-readout").first
    value_before = readout.inner_text() if readout.count() else None
    images_before = [i["src"] for i in page.evaluate(JS_MEDIA)["images"]]
    handle.scroll_into_view_if_needed()
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 60, y, steps=10)
    page.mouse.up()
    deadline = time.monotonic() + 15
    while time.monotonic() < deadline:
        images_after = [i["src"] for i in page.evaluate(JS_MEDIA)["images"]]
        if images_after != images_before and all(
            i["complete"] and i["width"] > 0 for i in page.evaluate(JS_MEDIA)["images"]
        ):
            break
        time.sleep(0.2)
    value_after = readout.inner_text() if readout.count() else None
    result = {
        "slider": labels[k],
        "value_before": value_before,
        "value_after": value_after,
        "figure_changed": images_after != images_before,
    }
    assert value_after != value_before, f"the slider did not move: {result}"
    assert result["figure_changed"], "dragging the weight slider left the figure as it was"
    return result


# -- the picture is the scene -----------------------------------------------------------------

JS_IMAGE_DATA = """async () => {
    // Every image in the lesson's outputs as PNG data (a data: URL), as the page decoded it.
    const node = window.jupyterapp.shell.currentWidget.node;
    const result = [];
    for (const img of node.querySelectorAll('.jp-OutputArea-output img')) {
        await img.decode().catch(() => null);
        if (!img.naturalWidth) { result.push(null); continue; }
        const canvas = document.createElement('canvas');
        canvas.width = img.naturalWidth; canvas.height = img.naturalHeight;
        canvas.getContext('2d').drawImage(img, 0, 0);
        result.push(canvas.toDataURL('image/png'));
    }
    return result;
}"""

#: Seconds a widget's picture may take to change after its slider is dragged.
WIDGET_DRAG_WAIT = 20.0


def _png_from_data_url(url):
    import base64

    return base64.b64decode(url.split(",", 1)[1])


def check_pictures(page, lesson):
    """Every image in the lesson's outputs shows a scene: not one colour, striped or banded."""
    from .pictures import picture_faults

    faults = []
    urls = page.evaluate(JS_IMAGE_DATA)
    for k, url in enumerate(urls):
        found = ["did not decode"] if url is None else picture_faults(_png_from_data_url(url))
        if found:
            faults.append((k, found))
    assert not faults, f"{lesson}: images that do not show their scene (image, faults): {faults}"
    return {"images_checked": len(urls)}


def drag_widget_sliders(page, lesson, folder):
    """Drag the first slider of every widget that shows a picture; the picture must change and
    still show the scene (what the learner sees after a drag, drawn from the comm's thread)."""
    from pathlib import Path

    from .pictures import picture_faults, pictures_differ

    outputs = (
        page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-OutputArea-output")
        .filter(has=page.locator(".widget-slider"))
        .filter(has=page.locator("img"))
    )
    records = []
    for k in range(outputs.count()):
        out = outputs.nth(k)
        img, slider = out.locator("img").first, out.locator(".widget-slider").first
        handle = slider.locator(".noUi-handle").first
        readout = slider.locator(".widget-readout").first
        handle.scroll_into_view_if_needed()
        src_before = img.get_attribute("src")
        before = img.screenshot()
        value_before = readout.inner_text() if readout.count() else None
        box = handle.bounding_box()
        track = slider.locator(".noUi-target").first.bounding_box() or box
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        # towards the middle of the track: a slider left at its end by the lesson's cells
        step = 70 if x < track["x"] + track["width"] / 2 else -70
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x + step, y, steps=4)  # few steps: each is a redraw in the kernel
        page.mouse.up()
        deadline = time.monotonic() + WIDGET_DRAG_WAIT
        while time.monotonic() < deadline and img.get_attribute("src") == src_before:
            time.sleep(0.2)
        time.sleep(0.5)  # the last of the drag's steps may still be drawing
        img.evaluate("i => i.decode().catch(() => null)")
        after = img.screenshot()
        stem = Path(lesson).stem
        (Path(folder) / f"{stem}-widget{k}-before.png").write_bytes(before)
        (Path(folder) / f"{stem}-widget{k}-after.png").write_bytes(after)
        record = {
            "widget": k,
            "slider": slider.locator(".widget-label").first.inner_text().strip(),
            "value_before": value_before,
            "value_after": readout.inner_text() if readout.count() else None,
            "faults_before": picture_faults(before),
            "faults_after": picture_faults(after),
            "changed": pictures_differ(before, after),
        }
        records.append(record)
        assert record["value_after"] != value_before, f"{lesson}: the slider did not move: {record}"
        assert not record["faults_before"] and not record["faults_after"], (
            f"{lesson}: widget {k}'s picture does not show its scene: {record}"
        )
        assert record["changed"], (
            f"{lesson}: dragging widget {k}'s slider left its picture as it was"
        )
    return records
