"""geolab.viz.view3d in Python: the bundle is the build's, the state and the messages round
trip, bad input is refused by name, the picture is drawn, and the TCP_NODELAY extension works.

What happens in the browser (picking, dragging, labels) is in tests/test_browser_view3d.py.
"""

from __future__ import annotations

import base64
import hashlib
import io
import json
import shutil
import socket
import subprocess
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("anywidget", reason="anywidget is in the plot extra")

from geolab.viz.view3d import BASE_COLOR, REGION_COLOR, View3D, _example_plate, nodelay

ROOT = Path(__file__).resolve().parents[1]
JS = ROOT / "js"
STATIC = ROOT / "geolab" / "viz" / "view3d" / "vendor"


def sha(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


# ---- the bundle --------------------------------------------------------------------------------
def test_committed_bundle_matches_the_stamp_of_its_build():
    """The stamp written by js/build.mjs names the bundle, the lock file and every source: a
    source or lock file edited without a rebuild, or a bundle edited by hand, fails here."""
    stamp = json.loads((STATIC / "widget.stamp.json").read_text())
    assert stamp["bundle"] == sha(STATIC / "widget.js"), "widget.js is not the one the build wrote"
    assert stamp["package-lock.json"] == sha(JS / "package-lock.json"), (
        "js/package-lock.json changed since the bundle was built: npm --prefix js run build"
    )
    assert stamp["build.mjs"] == sha(JS / "build.mjs")
    sources = {p.relative_to(JS).as_posix(): sha(p) for p in sorted((JS / "src").iterdir())}
    assert stamp["sources"] == sources, "js/src changed since the bundle was built"


def test_bundle_holds_the_locked_three_and_fetches_nothing():
    lock = json.loads((JS / "package-lock.json").read_text())
    three = lock["packages"]["node_modules/three"]["version"]
    bundle = (STATIC / "widget.js").read_text()
    assert f'"{three.split(".")[1]}"' in bundle  # three's REVISION string, e.g. "187"
    assert "export{" in bundle.replace(" ", "") or "export default" in bundle
    for remote in ("https://cdn", "unpkg.com", "esm.sh", "jsdelivr"):
        assert remote not in bundle, f"the bundle refers to {remote}: the course must work offline"


def test_build_reproduces_the_committed_bundle(tmp_path):
    """Rebuild from the installed js/node_modules (no network) and compare byte for byte."""
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed: the stamp test above still checks the bundle")
    if not (JS / "node_modules" / "esbuild").exists():
        pytest.skip(
            "js/node_modules is missing: `npm --prefix js ci` (needs the npm registry) "
            "installs the locked three and esbuild"
        )
    subprocess.run(
        [node, str(JS / "build.mjs"), "--outdir", str(tmp_path)],
        check=True,
        cwd=JS,
        capture_output=True,
        timeout=300,
    )
    assert (tmp_path / "widget.js").read_bytes() == (STATIC / "widget.js").read_bytes()


# ---- state ------------------------------------------------------------------------------------
@pytest.fixture
def plate():
    V, F = _example_plate(6)
    V = V + np.array([0.0, 0.0, 0.1]) * np.sin(3 * V[:, :1])  # not flat, not float32-exact
    return V, F


def rows(buffer, dtype, width):
    return np.frombuffer(bytes(buffer), dtype=dtype).reshape(-1, width)


def test_state_round_trips_as_binary_buffers(plate):
    from ipywidgets.widgets.widget import _remove_buffers

    V, F = plate
    colors = np.linspace(0, 1, 3 * len(V)).reshape(-1, 3)
    P = np.array([[0.0, 0, 1], [1, 0, 1], [1, 1, 1]])
    view = View3D(
        V,
        F,
        colors=colors,
        points=P,
        net=[[0, 1], [1, 2]],
        handle=[3],
        region=[3, 4, 9],
        labels=[("P_0", ("point", 0)), ("c", [0.5, 0.5, 0])],
        title="a plate",
        picture=False,
    )
    np.testing.assert_array_equal(rows(view.positions, "<f4", 3), V.astype(np.float32))
    np.testing.assert_array_equal(rows(view.faces, "<u4", 3), F)
    np.testing.assert_array_equal(rows(view.colors, "<f4", 3), colors.astype(np.float32))
    np.testing.assert_array_equal(rows(view.points, "<f4", 3), P.astype(np.float32))
    np.testing.assert_array_equal(rows(view.net, "<u4", 2), [[0, 1], [1, 2]])
    assert view.labels == [{"text": "P_0", "point": 0}, {"text": "c", "at": [0.5, 0.5, 0.0]}]
    assert (view.handle, view.region, view.title) == ([3], [3, 4, 9], "a plate")
    # other labels later, read as the constructor reads them
    view.set_labels([("P_2", ("point", 2)), ("x_9", ("vertex", 9))])
    assert view.labels == [{"text": "P_2", "point": 2}, {"text": "x_9", "vertex": 9}]
    with pytest.raises(ValueError, match=r"labels\[1\]'s point index"):
        view.set_labels([("P_2", ("point", 2)), ("P_3", ("point", 3))])  # only 3 points
    assert view.labels[0] == {"text": "P_2", "point": 2}  # a refused set changes nothing
    # what ipywidgets puts on the wire: the arrays travel as binary buffers, not in the JSON
    state, paths, buffers = _remove_buffers(view.get_state())
    for name in ("positions", "faces", "colors", "points", "net"):
        assert [name] in paths, f"{name} does not travel as a binary buffer"
        assert name not in state
    assert sum(len(b) for b in buffers) == 12 * len(V) * 2 + 12 * len(F) + 12 * 3 + 16
    json.dumps(state)  # the rest is plain JSON


@pytest.fixture
def wire(plate, monkeypatch):
    """A view whose outgoing custom messages are recorded as (content, buffers)."""
    V, F = plate
    calls = []
    view = View3D(V, F, points=[[0.0, 0, 1], [1, 0, 1]], picture=False)
    monkeypatch.setattr(
        view,
        "_send",
        lambda msg, buffers=None: (
            calls.append((msg["content"], [bytes(b) for b in buffers or []]))
            if msg.get("method") == "custom"
            else None
        ),
    )
    return view, calls


def test_update_sends_only_the_rows_that_changed(wire):
    view, sent = wire
    V = np.array(view.vertices)
    V[[7, 3]] += [0.0, 0.0, 0.25]
    assert view.update(V) == 2
    content, (idx, pos) = sent[-1]
    assert content == {"type": "update", "target": "mesh"}
    np.testing.assert_array_equal(np.frombuffer(idx, "<u4"), [3, 7])
    np.testing.assert_array_equal(rows(pos, "<f4", 3), V[[3, 7]].astype(np.float32))
    assert view.sent_bytes == 2 * 4 + 2 * 12
    np.testing.assert_array_equal(view.vertices, V)
    # a pair (indices, positions) is sent as given; then the full state is rebuilt by sync()
    view.update(([0], [[9.0, 9, 9]]))
    np.testing.assert_array_equal(np.frombuffer(sent[-1][1][0], "<u4"), [0])
    view.sync()
    np.testing.assert_array_equal(rows(view.positions, "<f4", 3)[0], [9, 9, 9])


def test_drag_message_calls_back_and_answers_with_its_seq(wire):
    view, sent = wire
    seen = []

    def follow(index, position):
        seen.append((index, position))
        return ([index, index + 1], np.vstack([position, position + 1]))

    view.on_drag = follow
    view._on_message(view, {"type": "pick", "target": "mesh", "index": 4}, [])
    assert view.last_pick == ("mesh", 4)
    view._on_message(
        view,
        {"type": "drag", "target": "mesh", "index": 4, "position": [0.1, 0.2, 0.3], "seq": 17},
        [],
    )
    assert seen[0][0] == 4 and isinstance(seen[0][1], np.ndarray)
    np.testing.assert_array_equal(seen[0][1], [0.1, 0.2, 0.3])
    content, (idx, pos) = sent[-1]
    assert content == {"type": "update", "target": "mesh", "seq": 17}
    np.testing.assert_array_equal(np.frombuffer(idx, "<u4"), [4, 5])
    np.testing.assert_allclose(rows(pos, "<f4", 3), [[0.1, 0.2, 0.3], [1.1, 1.2, 1.3]], rtol=1e-6)


def test_drag_without_change_is_acknowledged(wire):
    view, sent = wire
    view.on_drag = lambda index, position: None
    view._on_message(view, {"type": "drag", "index": 0, "position": [0, 0, 0], "seq": 3}, [])
    assert sent[-1] == ({"type": "ack", "seq": 3}, [])


def test_a_failing_callback_still_answers_then_raises(wire):
    view, sent = wire

    def broken(index, position):
        raise RuntimeError("no solve")

    view.on_drag = broken
    with pytest.raises(RuntimeError, match="no solve"):
        view._on_message(view, {"type": "drag", "index": 0, "position": [0, 0, 0], "seq": 8}, [])
    assert sent[-1][0] == {"type": "ack", "seq": 8, "error": "RuntimeError: no solve"}


def test_point_drag_moves_the_point_and_a_callback_may_move_the_mesh_too(wire):
    view, sent = wire
    view._on_message(
        view,
        {"type": "drag", "target": "points", "index": 1, "position": [2.0, 0, 1], "seq": 1},
        [],
    )
    assert sent[-1][0] == {"type": "update", "target": "points", "seq": 1}
    np.testing.assert_array_equal(view.control_points[1], [2, 0, 1])
    lifted = np.array(view.vertices) + np.array([0.0, 0, 1])
    view.on_drag_point = lambda index, position: {
        "points": ([index], position[None]),
        "mesh": lifted,
    }
    view._on_message(
        view,
        {"type": "drag", "target": "points", "index": 0, "position": [0.0, 0, 3], "seq": 2},
        [],
    )
    (first, _), (last, (idx, _)) = sent[-2], sent[-1]
    assert first == {"type": "update", "target": "points"}  # no seq: not the answer yet
    assert last == {"type": "update", "target": "mesh", "seq": 2}
    assert len(np.frombuffer(idx, "<u4")) == len(lifted)


def test_simulated_drag_drives_the_laplacian_editor(plate):
    import geolab

    V, F = plate
    handle = 14
    roi = np.flatnonzero(np.linalg.norm(V - V[handle], axis=1) < 0.45)
    editor = geolab.LaplacianEditor(V, F, handles=[handle], roi=roi)
    view = View3D(V, F, handle=[handle], on_drag=lambda i, p: editor.deform([p]), picture=False)
    target = V[handle] + [0, 0, 0.3]
    sent = view.simulate_drag(handle, target)
    expected = editor.deform([target])
    np.testing.assert_allclose(view.vertices, expected)
    moved = np.flatnonzero(np.any(expected != V, axis=1))
    assert sent["changed"] == len(moved) and set(moved) <= set(roi.tolist())
    assert sent["bytes"] == 16 * len(moved)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(V=np.zeros((3, 2)), F=[[0, 1, 2]]), "V"),
        (dict(F=[[0, 1, 5]]), "F"),
        (dict(F=None), "V and F"),
        (dict(colors=np.zeros((2, 3))), "colors"),
        (dict(colors=np.full((3, 3), 2.0)), "colors"),
        (dict(points=[[0, 0]]), "points"),
        (dict(points=[[0, 0, 0]], net=[[0, 1]]), "net"),
        (dict(handle=[3]), "handle"),
        (dict(region=[-1]), "region"),
        (dict(labels=["x"]), r"labels\[0\]"),
        (dict(labels=[("x", ("vertex", 7))]), r"labels\[0\]"),
        (dict(title=3), "title"),
        (dict(pick="faces"), "pick"),
        (dict(width=-1), "width"),
        (dict(height=0), "height"),
        (dict(on_drag=3), "on_drag"),
    ],
)
def test_bad_input_is_refused_by_name(kwargs, name):
    args = dict(V=np.eye(3), F=[[0, 1, 2]], picture=False)
    args.update(kwargs)
    V, F = args.pop("V"), args.pop("F")
    with pytest.raises(ValueError, match=name):
        View3D(V, F, **args)


def test_bad_updates_are_refused_by_name(wire):
    view, sent = wire
    with pytest.raises(ValueError, match="target"):
        view.update(view.vertices, target="faces")
    with pytest.raises(ValueError, match="mesh positions"):
        view.update(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="mesh indices"):
        view.update(([999], [[0, 0, 0]]))
    with pytest.raises(ValueError, match="position"):
        view._drag_result("mesh", 0, [0, 0])
    assert sent == []  # nothing went out


@pytest.mark.slow
def test_display_carries_a_picture_of_the_scene(plate):
    from PIL import Image, ImageStat

    V, F = plate
    view = View3D(V, F, handle=[14], title="plate", labels=[("P_0", ("vertex", 0))])
    data, _ = view._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in data
    image = Image.open(io.BytesIO(base64.b64decode(data["image/png"]))).convert("RGB")
    assert image.size == (720, 480)
    assert max(ImageStat.Stat(image).stddev) > 10  # something is drawn on the white
    assert image.getpixel((1, 1)) == (255, 255, 255)
    data, _ = View3D(V, F, picture=False)._repr_mimebundle_()
    assert "image/png" not in data


@pytest.mark.slow
def test_the_picture_tints_the_region_as_the_browser_does(plate):
    """The saved picture shows the region of influence in the browser's tint (yellow), and its
    colours are the browser's: the constants of js/src/widget.js."""
    from PIL import Image

    source = (Path(__file__).resolve().parents[1] / "js" / "src" / "widget.js").read_text()
    for name, rgb in (("BASE_COLOR", BASE_COLOR), ("REGION_COLOR", REGION_COLOR)):
        assert f"const {name} = [{', '.join(str(c) for c in rgb)}];" in source

    def yellow_share(view):
        """Of the pixels the plate covers (not white), the share that is yellow."""
        image = np.asarray(Image.open(io.BytesIO(view.picture_png())).convert("RGB"), dtype=int)
        drawn = image.sum(axis=-1) < 720
        yellow = (image[..., 0] - image[..., 2] > 60) & (image[..., 1] > 90)
        return np.sum(yellow & drawn) / np.sum(drawn)

    V, F = plate
    half = np.flatnonzero(V[:, 0] < 0.5)
    tinted, plain = yellow_share(View3D(V, F, region=half)), yellow_share(View3D(V, F))
    assert plain == 0.0
    assert 0.3 < tinted < 0.7, tinted  # about the half of the plate that is the region


def test_labels_are_stacked_so_that_none_covers_another():
    """labels.stack_labels: the browser's rule (widget.js's placeLabels, same offset) for the
    picture: right of and above the point; an overlapping label moves just below."""
    from geolab.viz.view3d.labels import LABEL_OFFSET, stack_labels

    source = (ROOT / "js" / "src" / "widget.js").read_text()
    assert f"const LABEL_OFFSET = [{LABEL_OFFSET[0]}, {LABEL_OFFSET[1]}];" in source
    # three labels at nearly one point (lesson 10's gizmo seen edge on), one far away
    corners = stack_labels([(100, 100), (104, 103), (108, 106), (400, 50)], [(80, 16)] * 4)
    assert corners[0].tolist() == [106, 92] and corners[3].tolist() == [406, 42]
    assert corners[1].tolist() == [110, 92 + 16 + 1]  # just below the first
    assert corners[2][1] == corners[1][1] + 17
    rng = np.random.default_rng(3)
    anchors, sizes = rng.uniform(0, 200, (40, 2)), rng.uniform(10, 90, (40, 2))
    corners = stack_labels(anchors, sizes)
    boxes = np.hstack([corners, corners + sizes])
    for i in range(len(boxes)):
        for j in range(i):
            a, b = boxes[i], boxes[j]
            assert not (a[0] < b[2] and a[2] > b[0] and a[1] < b[3] and a[3] > b[1]), (i, j)
    assert np.all(corners[:, 0] == anchors[:, 0] + LABEL_OFFSET[0])  # only moved down
    assert np.all(corners[:, 1] >= anchors[:, 1] + LABEL_OFFSET[1])
    with pytest.raises(ValueError, match="anchors and sizes"):
        stack_labels([(0, 0)], [(1, 1), (2, 2)])


def _scenes():
    rng = np.random.default_rng(11)
    strip = np.column_stack([np.linspace(0, 4, 50), np.zeros(50), 0.1 * np.sin(np.arange(50))])
    return {
        "cloud": rng.normal(size=(200, 3)) * [1.0, 0.3, 2.0] + [5.0, -1.0, 0.5],
        "strip": strip,  # long and flat: a bounding sphere would leave it small
        "point": np.array([[0.5, 0.5, 0.5]]),
    }


@pytest.mark.slow
@pytest.mark.parametrize("aspect", [1.5, 848 / 420, 0.75])
def test_the_fitted_camera_shows_every_point_inside_the_fill_and_one_on_its_edge(aspect):
    """framing.fit_camera, checked through VTK's own camera (world -> view coordinates): every
    point projects inside FILL of the view, and the fit is tight (some point on the edge)."""
    import vtk

    from geolab.viz.view3d.framing import FILL, FOV, fit_camera

    for name, X in _scenes().items():
        target, position = fit_camera(X, aspect)
        renderer, window = vtk.vtkRenderer(), vtk.vtkRenderWindow()
        window.SetOffScreenRendering(True)
        window.SetSize(round(400 * aspect), 400)
        window.AddRenderer(renderer)
        camera = renderer.GetActiveCamera()
        camera.SetViewAngle(FOV)
        camera.SetFocalPoint(*target)
        camera.SetPosition(*position)
        camera.SetViewUp(0.0, 0.0, 1.0)
        camera.SetClippingRange(1e-3, 1e4)
        coords = []
        for x in X:
            renderer.SetWorldPoint(*x, 1.0)
            renderer.WorldToView()
            coords.append(renderer.GetViewPoint()[:2])
        coords = np.abs(np.array(coords))
        assert coords.max() <= FILL + 1e-9, (name, coords.max())
        if name != "point":  # tight: some point on the edge (the window's whole pixels aside)
            assert coords.max() > FILL - 2e-3, (name, coords.max())
        window.Finalize()


NODE_FRAMING = r"""
import { fitCamera } from "./src/framing.js";
const scenes = JSON.parse(process.argv[2]);
const out = {};
for (const [name, [X, aspect]] of Object.entries(scenes)) {
  out[name] = fitCamera([Float64Array.from(X.flat())], aspect);
}
console.log(JSON.stringify(out));
"""


@pytest.mark.slow  # node starts: a second
def test_the_browser_fits_its_camera_as_the_picture_does(tmp_path):
    """js/src/framing.js's fitCamera, run by node, agrees with framing.fit_camera."""
    from geolab.viz.view3d.framing import fit_camera

    node = shutil.which("node")
    if node is None:
        pytest.skip("node is needed to run framing.js")
    scenes = {f"{n}-{a}": (X.tolist(), a) for n, X in _scenes().items() for a in (1.5, 0.75)}
    script = JS / "node_check_framing.mjs"
    script.write_text(NODE_FRAMING)
    try:
        out = subprocess.run(
            [node, str(script), json.dumps(scenes)],
            check=True,
            capture_output=True,
            text=True,
            timeout=60,
        ).stdout
    finally:
        script.unlink()
    got = json.loads(out)
    for key, (X, aspect) in scenes.items():
        target, position = fit_camera(np.array(X), aspect)
        assert np.allclose(got[key]["target"], target, rtol=0, atol=1e-9), key
        assert np.allclose(got[key]["position"], position, rtol=0, atol=1e-9), key


# ---- the TCP_NODELAY server extension -----------------------------------------------------------
class _Stub:
    """A websocket handler's two methods that the extension uses."""

    def __init__(self, fails=False):
        self.calls = []
        self.fails = fails

    def set_nodelay(self, value):
        if self.fails:
            raise AssertionError("no stream")  # e.g. the connection already closed
        self.calls.append(("set_nodelay", value))

    def open(self, kernel_id):
        self.calls.append(("open", kernel_id))
        return "opened"


def test_extension_sets_nodelay_before_open_on_a_stub():
    class Handler(_Stub):
        pass

    assert nodelay.patch_handler(Handler) is True
    assert nodelay.patch_handler(Handler) is False  # never wrapped twice
    handler = Handler()
    assert handler.open("k1") == "opened"
    assert handler.calls == [("set_nodelay", True), ("open", "k1")]
    failing = Handler(fails=True)
    assert failing.open("k2") == "opened"  # a socket without the option still opens
    assert failing.calls == [("open", "k2")]


def test_extension_points_and_loading_patch_the_kernel_websocket(monkeypatch):
    from jupyter_server.services.kernels.websocket import KernelWebsocketHandler

    monkeypatch.setattr(KernelWebsocketHandler, "open", KernelWebsocketHandler.open)
    assert nodelay._jupyter_server_extension_points() == [{"module": "geolab.viz.view3d.nodelay"}]
    messages = []

    class App:
        class log:
            info = staticmethod(lambda *args: messages.append(args[0] % args[1:]))

    nodelay._load_jupyter_server_extension(App)
    assert getattr(KernelWebsocketHandler.open, "_geolab_nodelay", False)
    assert messages == ["geolab: TCP_NODELAY on kernel websockets (enabled)"]


@pytest.mark.parametrize("patched", [True, False])
def test_extension_sets_the_socket_option_on_a_real_websocket(patched):
    """A tornado websocket server on localhost: the server side's socket reads TCP_NODELAY = 1
    with the patch and 0 without it (so the check can fail)."""
    import asyncio

    from tornado.httpserver import HTTPServer
    from tornado.web import Application
    from tornado.websocket import WebSocketHandler, websocket_connect

    seen = []

    class Echo(WebSocketHandler):
        def open(self):
            sock = self.ws_connection.stream.socket
            seen.append(sock.getsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY))

        def on_message(self, message):
            self.write_message(message)

    if patched:
        nodelay.patch_handler(Echo)

    async def run():
        sock = socket.socket()
        sock.bind(("127.0.0.1", 0))
        sock.listen()
        sock.setblocking(False)
        server = HTTPServer(Application([("/ws", Echo)]))
        server.add_sockets([sock])
        port = sock.getsockname()[1]
        client = await websocket_connect(f"ws://127.0.0.1:{port}/ws")
        await client.write_message("ping")
        assert await asyncio.wait_for(client.read_message(), 10) == "ping"
        client.close()
        server.stop()

    asyncio.run(run())
    assert seen == [1 if patched else 0]


def test_kernel_memory_does_not_grow_over_1000_updates(plate):
    """1,000 drag updates (callback, diff, packing, send) leave the Python heap where 100 did:
    nothing is kept per update (the browser's side is for the next session's browser test)."""
    import tracemalloc

    V, F = plate
    view = View3D(V, F, picture=False, on_drag=lambda i, p: (np.arange(len(V)), V + p[None, :]))

    def drag(count, start):
        for k in range(start, start + count):
            view.simulate_drag(0, [0.0, 0.0, 1e-3 * k])

    drag(100, 0)  # warm up: caches, first allocations
    tracemalloc.start()
    try:
        drag(100, 100)
        first = tracemalloc.take_snapshot()
        drag(1000, 200)
        second = tracemalloc.take_snapshot()
    finally:
        tracemalloc.stop()
    growth = sum(s.size_diff for s in second.compare_to(first, "filename"))
    assert growth < 64 * 1024, f"the heap grew by {growth} bytes over 1,000 updates"
    assert view.sent_bytes == 1200 * 16 * len(V)


def test_echo_is_answered_with_its_id(wire):
    """The browser times small-message round trips with these (the TCP_NODELAY measurement)."""
    view, sent = wire
    view._on_message(view, {"type": "echo", "id": 41}, [])
    assert sent[-1] == ({"type": "echo", "id": 41}, [])


# ---- the browser's update path (js/src/transport.js), run by node ---------------------------------
NODE_CHECK = r"""
import * as THREE from "three";
import { MeshDelta, itemRanges, typedView } from "./src/transport.js";

// a closed grid of triangles (a torus) with jittered vertices, and random partial updates
const nu = 23, nv = 17, n = nu * nv;
let seed = 7;
const random = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
const P = new Float32Array(3 * n), F = [];
for (let i = 0; i < nu; i++) for (let j = 0; j < nv; j++) {
  const u = (2 * Math.PI * i) / nu, v = (2 * Math.PI * j) / nv, k = 3 * (i * nv + j);
  P[k] = (1 + 0.35 * Math.cos(v)) * Math.cos(u) + 0.01 * random();
  P[k + 1] = (1 + 0.35 * Math.cos(v)) * Math.sin(u);
  P[k + 2] = 0.35 * Math.sin(v);
  const a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
        d = i * nv + (j + 1) % nv;
  F.push(a, b, c, a, c, d);
}
const faces = new Uint32Array(F);
const delta = new MeshDelta(P, faces);
const geometry = new THREE.BufferGeometry();
const reference = new THREE.BufferAttribute(new Float32Array(P), 3);
geometry.setAttribute("position", reference);
geometry.setIndex(new THREE.BufferAttribute(faces, 1));
const worst = [];
const compare = () => {
  geometry.computeVertexNormals();
  const N = geometry.attributes.normal.array;
  let e = 0;
  for (let k = 0; k < N.length; k++) e = Math.max(e, Math.abs(N[k] - delta.normals[k]));
  worst.push(e);
};
compare();
const covered = [];
for (let step = 0; step < 40; step++) {
  const count = 1 + Math.floor(random() * 60);
  const set = new Set();
  while (set.size < count) set.add(Math.floor(random() * n));
  const indices = Uint32Array.from(set);
  const values = new Float32Array(3 * count);
  for (let k = 0; k < values.length; k++) values[k] = P[3 * indices[Math.floor(k / 3)] + (k % 3)] + 0.2 * (random() - 0.5);
  const changed = delta.apply(indices, values);
  for (let k = 0; k < count; k++) reference.setXYZ(indices[k], values[3 * k], values[3 * k + 1], values[3 * k + 2]);
  compare();
  covered.push(indices.every((i) => changed.positions.some(([s, e]) => s <= i && i < e)));
}
// a whole frame (no indices), a bad index (refused, nothing written), zero-copy views
const all = new Float32Array(P.length).map((_, k) => P[k] * 1.1);
delta.apply(new Uint32Array(0), all);
reference.copyArray(all);
compare();
const before = Float32Array.from(P);
const refused = delta.apply(Uint32Array.of(0, n), new Float32Array(6)) === null;
const untouched = P.every((x, k) => x === before[k]);
const bytes = new ArrayBuffer(64);
const view = typedView(new DataView(bytes, 16, 32), Float32Array);
const misaligned = typedView(new DataView(bytes, 2, 8), Uint32Array);
console.log(JSON.stringify({ worst, covered, refused, untouched,
  sharesMemory: view.buffer === bytes && view.length === 8,
  misalignedCopied: misaligned.buffer !== bytes && misaligned.length === 2,
  ranges: itemRanges(Uint32Array.of(5, 1, 2, 900, 3), 5, 10) }));
"""


@pytest.mark.slow  # node starts and loads three: a few seconds
def test_partial_normals_match_three_and_updates_touch_only_their_rows(tmp_path):
    """transport.js's MeshDelta after 40 random partial updates (and a whole frame) holds the
    normals three's own computeVertexNormals gives for the same positions (to float32
    round-off); the upload ranges cover every changed row; a bad index is refused before any
    row is written; aligned message bytes are viewed without a copy."""
    node = shutil.which("node")
    if node is None or not (JS / "node_modules" / "three").exists():
        pytest.skip("node and js/node_modules (npm --prefix js ci) are needed to run transport.js")
    script = JS / "node_check_transport.mjs"  # inside js/, so that "three" resolves
    script.write_text(NODE_CHECK)
    try:
        out = subprocess.run(
            [node, str(script)], check=True, capture_output=True, text=True, timeout=120
        ).stdout
    finally:
        script.unlink()
    result = json.loads(out)
    assert len(result["worst"]) == 42
    assert max(result["worst"]) < 1e-5, result["worst"]
    assert all(result["covered"])
    assert result["refused"] and result["untouched"]
    assert result["sharesMemory"] and result["misalignedCopied"]
    assert result["ranges"] == [[1, 6], [900, 901]]
