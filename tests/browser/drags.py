"""The lessons' drag views grabbed with the mouse in JupyterLab: start, middle and end.

Lessons 5, 7, 9 and 10 each show plain View3D views that a student drags (a NURBS control point,
a control vertex of Loop's mesh, the handle of the linear and of the rigid editor, a deformer's
gizmo point). For each, once its lesson has run: the view is scrolled to; the control point (or the
handle vertex) nearest the camera is pressed with the mouse and
moved up in two legs, 30 px and 60 px, and at the start, the middle and the end the view's
screenshot is saved and the kernel is asked what it computed. Checked at each step:

- the press picked what was under the mouse;
- the positions drawn in the page are the kernel's latest answer, bit for bit (SHA-256 of the
  float32 positions, in the page and in the kernel);
- the picture changed around the dragged item;
- what the lesson's text says of the drag holds for the kernel's answer (``CLAIMS``): lesson 5's
  surface moves only inside the point's support, lesson 7's level-3 vertices move only where
  column k of S_3 is nonzero, lesson 9's handle reaches its target with no triangle folded over,
  lesson 10's gizmo sets the slider it stands for;

and after the release, the item can be grabbed again where it now is.
"""

from __future__ import annotations

import io
import json
import time
from pathlib import Path

import numpy as np

from .page import JS_RUN

WAIT = 60  # seconds for a view to be drawn, or the kernel to answer (polled)
LEGS = (30, 60)  # pixels above the press: the middle and the end of the drag
#: the drag views of each lesson, in the order they appear: the Python names the lesson gives them
DRAG_VIEWS = {
    "notebooks/05_nurbs_surfaces.ipynb": ("point_drag",),
    "notebooks/07_loop_subdivision.ipynb": ("loop_drag",),
    "notebooks/09_laplacian_editing.ipynb": ("drag", "rigid_drag"),
    "notebooks/10_procedural_deformation.ipynb": ("ant_gizmo",),
}

_ROOT = """const node = window.jupyterapp.shell.currentWidget.node;
    const root = node.querySelectorAll(
        '.jp-OutputArea-output .geolab-view3d:not(.geolab-view3d-panels)')[k];"""

JS_COUNT = """() => window.jupyterapp.shell.currentWidget.node.querySelectorAll(
    '.jp-OutputArea-output .geolab-view3d:not(.geolab-view3d-panels)').length"""

JS_SHOW = f"""(k) => {{
    {_ROOT}
    root.scrollIntoView({{block: 'center'}});
    const s = root.geolabStats;
    return {{ready: root.dataset.ready === '1' && root.dataset.context === 'on',
             box: (() => {{ const r = root.getBoundingClientRect();
                           return {{x: r.left, y: r.top, width: r.width, height: r.height}}; }})(),
             sent: s.sent, answered: s.answered, updates: s.updates, frames: s.frames,
             picked: root.dataset.picked || null}};
}}"""

JS_FORGET_PICK = f"""(k) => {{ {_ROOT} delete root.dataset.picked; }}"""

JS_TARGETS = f"""(k) => {{ {_ROOT} return root.geolabTargets(); }}"""

JS_DIGEST = f"""async (k) => {{ {_ROOT} return await root.geolabDigest(); }}"""

KERNEL_STATE = """\
import hashlib as _h, json as _j, numpy as _np
def _digest(a):
    return _h.sha256(_np.ascontiguousarray(a, dtype=_np.float32).tobytes()).hexdigest()
_w = {name}
print(_j.dumps({{"mesh": _digest(_w.view.vertices), "points": _digest(_w.view.control_points),
    "report": getattr(_w, "report", None), "last": getattr(_w, "last", None),
    "shape": getattr(_w, "shape", None),
    "handles": [int(i) for i in getattr(_w, "handles", [])],
    "names": list(getattr(_w, "names", [])),
    "sliders": {{n: float(s.value) for n, s in getattr(getattr(_w, "controls", None), "sliders",
                                                        {{}}).items()}},
    "text": getattr(_w, "text", None),
    "steps": {{n: float(s.step) for n, s in getattr(getattr(_w, "controls", None), "sliders",
                                                     {{}}).items()}},
    "mesh_is_the_sliders": bool(hasattr(_w, "controls")
                                and _np.array_equal(_w.view.vertices, _w.controls.V)),
    "finite": bool(_np.isfinite(_w.view.vertices).all())}}, default=float))
"""


def _claims_point_drag(state, picked):
    r = state["report"]
    i, j = divmod(picked["index"], state["shape"][1])
    assert list(r["index"]) == [i, j], f"the kernel moved P_{r['index']}, the mouse P_{i},{j}"
    assert r["moved"] > 0 and r["surface_moved"] > 0, r
    # the basis functions of P_ij vanish outside their support: the rest does not move at all
    assert r["outside_support"] == 0.0, r


def _claims_loop_drag(state, picked):
    r = state["report"]
    assert r["index"] == picked["index"], r
    assert 0 < r["changed"] <= r["support"], r  # only where column k of S_3 is nonzero


def _claims_handle_drag(state, picked):
    r = state["report"]
    assert picked["index"] in state["handles"], f"picked {picked}, not a handle vertex"
    # the handle is held by weighted (soft) constraints: within 1e-3, as tests/test_lesson_drag.py
    assert r["handle_miss"] < 1e-3, r
    assert r["inverted"] == 0, r


def _claims_gizmo(state, picked):
    name, value = state["last"]
    assert name == state["names"][picked["index"]], (state["last"], picked)
    # the slider in the page snaps the amount the drag set to its step and sends that back; the
    # mesh then follows the slider: what the page shows is the slider's amount
    assert value != 0.0 and abs(state["sliders"][name] - value) <= 0.5 * state["steps"][name]
    assert state["mesh_is_the_sliders"], state


CLAIMS = {
    "point_drag": _claims_point_drag,
    "loop_drag": _claims_loop_drag,
    "drag": _claims_handle_drag,
    "rigid_drag": _claims_handle_drag,
    "ant_gizmo": _claims_gizmo,
}


def _kernel_state(page, name):
    return json.loads(page.evaluate(JS_RUN, KERNEL_STATE.format(name=name)).strip())


def _settled(page, k):
    """Wait until every request sent has its answer applied and nothing has arrived for 0.5 s
    (the rigid editor sends its converged pose after the release)."""
    deadline = time.monotonic() + WAIT
    last, quiet = None, time.monotonic()
    while time.monotonic() < deadline:
        s = page.evaluate(JS_SHOW, k)
        now = (s["sent"], s["answered"], s["updates"])
        if now != last:
            last, quiet = now, time.monotonic()
        elif s["answered"] >= s["sent"] and time.monotonic() - quiet > 0.5:
            time.sleep(0.3)  # a frame after the last update, for the screenshot
            return s
        time.sleep(0.1)
    raise AssertionError(f"drag view {k}: the kernel's answers did not settle in {WAIT} s: {s}")


def _changed_near(before, after, x, y, rise, r=40):
    """The share of pixels that changed within ``r`` of the path the mouse took, from (x, y) up
    to (x, y - rise): where the dragged item was and where it is now."""
    from PIL import Image, ImageChops

    a = Image.open(io.BytesIO(before)).convert("RGB")
    b = Image.open(io.BytesIO(after)).convert("RGB")
    box = (
        max(0, int(x - r)),
        max(0, int(y - rise - r)),
        min(a.width, int(x + r)),
        min(a.height, int(y + r)),
    )
    diff = np.asarray(ImageChops.difference(a.crop(box), b.crop(box)).convert("L"))
    return float(np.mean(diff > 24)) if diff.size else 0.0


def _choose(targets, box):
    """The item to press: of those inside the view (room left above it for the drag), the one
    nearest the camera, so that it is in front (a control point behind the surface moves the
    back of it, out of sight; the surface lies inside its control net's convex hull)."""
    inside = [
        t
        for t in targets
        if box["x"] + 10 < t["x"] < box["x"] + box["width"] - 10
        and box["y"] + 10 + LEGS[-1] < t["y"] < box["y"] + box["height"] - 10
    ]
    assert inside, f"no pickable item inside the view: {targets[:5]}"
    return min(inside, key=lambda t: t["depth"])


def check_lesson_drags(page, lesson, artifacts: Path):
    """Drag each of the lesson's drag views with the mouse; returns a record per view."""
    names = DRAG_VIEWS.get(lesson, ())
    count = page.evaluate(JS_COUNT)
    assert count == len(names), f"{lesson}: {count} drag views in the page, {len(names)} expected"
    return [_drag_view(page, lesson, k, name, artifacts) for k, name in enumerate(names)]


def _drag_view(page, lesson, k, name, artifacts):
    stem = f"{Path(lesson).stem}-drag{k}"
    deadline = time.monotonic() + WAIT
    while not (shown := page.evaluate(JS_SHOW, k))["ready"]:
        assert time.monotonic() < deadline, f"{lesson}: drag view {k} ({name}) was not drawn"
        time.sleep(0.2)
    time.sleep(0.5)  # JupyterLab's scrolling settles
    shown = page.evaluate(JS_SHOW, k)
    box = shown["box"]
    chosen = _choose(page.evaluate(JS_TARGETS, k), box)
    root = page.locator(
        ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-OutputArea-output "
        ".geolab-view3d:not(.geolab-view3d-panels)"
    ).nth(k)
    pictures = {"start": root.screenshot()}
    (artifacts / f"{stem}-start.png").write_bytes(pictures["start"])
    x, y = chosen["x"], chosen["y"]
    page.mouse.move(x, y)
    page.mouse.down()
    record = {"view": name, "target": chosen["target"], "index": chosen["index"], "legs": []}
    try:
        below = 0
        for leg, rise in zip(("middle", "end"), LEGS, strict=True):
            for step in range(1, 11):  # from where the last leg ended, in ten moves
                page.mouse.move(x, y - below - (rise - below) * step / 10)
                page.wait_for_timeout(30)
            below = rise
            settled = _settled(page, k)
            picked = (settled["picked"] or ":").split(":")
            picked = {"target": picked[0], "index": int(picked[1]) if picked[1] else -1}
            assert picked["target"] == chosen["target"], f"{lesson} {name}: picked {picked}"
            if chosen["target"] == "points":
                assert picked["index"] == chosen["index"], f"{lesson} {name}: picked {picked}"
            state = _kernel_state(page, name)
            drawn = page.evaluate(JS_DIGEST, k)
            assert state["finite"], f"{lesson} {name}: the kernel's positions hold NaN or inf"
            assert (drawn["mesh"], drawn["points"]) == (state["mesh"], state["points"]), (
                f"{lesson} {name} at the {leg}: the page draws other positions than the kernel's"
            )
            CLAIMS[name](state, picked)
            pictures[leg] = root.screenshot()
            (artifacts / f"{stem}-{leg}.png").write_bytes(pictures[leg])
            near = _changed_near(pictures["start"], pictures[leg], x - box["x"], y - box["y"], rise)
            assert near > 0.02, (
                f"{lesson} {name} at the {leg}: nothing moved under the mouse ({near:.3f} of "
                f"the pixels around ({x - box['x']:.0f}, {y - box['y']:.0f}) changed): {state}; "
                f"the view before the press {shown}, now {settled}; pressed {chosen}"
            )
            record["legs"].append(
                {"leg": leg, "updates": settled["updates"], "changed_near": round(near, 3)}
            )
    finally:
        page.mouse.up()
    released = _settled(page, k)
    state = _kernel_state(page, name)
    CLAIMS[name](state, picked)
    record["report_after_release"] = state["report"] if state["report"] else state["last"]
    # grabbed again where it is now (a stale bounding box once made this miss), then let go
    again = [t for t in page.evaluate(JS_TARGETS, k) if t["index"] == picked["index"]]
    assert again, f"{lesson} {name}: the dragged item is off the view after the release"
    page.evaluate(JS_FORGET_PICK, k)
    page.mouse.move(again[0]["x"], again[0]["y"])
    page.mouse.down()
    page.wait_for_timeout(100)
    page.mouse.up()
    target, _, index = (page.evaluate(JS_SHOW, k)["picked"] or "none:").partition(":")
    # a control point is picked on screen; a mesh vertex is the handle vertex nearest the mouse
    # on screen (within 14 px, in front): any of the handle's vertices, whose dots may overlap
    expected = [picked["index"]] if target == "points" else state["handles"]
    assert target == picked["target"] and index and int(index) in expected, (
        f"{lesson} {name}: pressed where {picked} is now, picked {target}:{index}"
    )
    _settled(page, k)
    record["updates"] = released["updates"]
    return record
