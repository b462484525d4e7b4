"""Lesson 9's live slider as the learner meets it: the tube of Step 6, the linear editor, the
handle turned along an arc of the tube's length (notebooks/09_laplacian_editing.ipynb, Step 10).

The slider is driven through its start (θ = 0), middle (45°) and end (90°), and what the widget
shows is checked against what the lesson says: the rest pose at θ = 0, the tube's length kept
within the lesson's 4 %, no inverted triangles, the handle on its target, and a picture that is
a picture of the scene (not one colour, not striped), also when the slider's callback runs on
another thread, as ipykernel's comm messages may.
"""

from __future__ import annotations

import sys
import threading
from pathlib import Path

import numpy as np
import pytest

from geolab import LaplacianEditor, check_mesh, nurbs_cylinder, rotation_about

widgets_editing = pytest.importorskip("geolab.viz.widgets.editing")
sys.path.insert(0, str(Path(__file__).resolve().parent))  # tests/browser/pictures.py
from browser.pictures import picture_faults, pictures_differ  # noqa: E402

#: The lesson's statement: the linear edit keeps the tube's length within 4 %.
LENGTH_TOLERANCE = 0.04
REST_LENGTH = 2.0


def tube():
    """Step 6's set-up, as in the lesson: the welded NURBS cylinder, the top as handle."""
    V, F = nurbs_cylinder(0.25, 2.0).tessellate(41, 32, weld=True)
    V, F = check_mesh(V, F)
    z0 = 0.15
    top = np.flatnonzero(V[:, 2] >= 1.85)
    body = np.flatnonzero(V[:, 2] > z0)
    return V, F, top, body, z0


def centreline_length(V_rest, X):
    """Length of the polyline through the centroids of the tube's rings (rest height rows)."""
    rows = np.unique(np.round(V_rest[:, 2], 9), return_inverse=True)[1].ravel()
    count = np.bincount(rows)
    centres = np.stack([np.bincount(rows, weights=X[:, k]) / count for k in range(3)], axis=1)
    return float(np.linalg.norm(np.diff(centres, axis=0), axis=1).sum())


def arc_end(theta, start, length):
    """The end of an arc of ``length`` from ``start`` up along z, bent by θ towards +x: by hand."""
    if theta == 0.0:
        return start + [0.0, 0.0, length]
    rho = length / theta
    return start + [rho * (1.0 - np.cos(theta)), 0.0, rho * np.sin(theta)]


@pytest.fixture(scope="module")
def lesson():
    V, F, top, body, z0 = tube()
    editor = LaplacianEditor(V, F, top, roi=body, weight=10.0)
    centre = V[top].mean(axis=0)
    length = centre[2] - z0
    start = np.array([centre[0], centre[1], z0])     # below the handle's centre, on the ring
    drag = widgets_editing.HandleDragControl(
        editor, axis=[0.0, 1.0, 0.0], path=widgets_editing.arc_path(start, length),
        max_angle=90.0, title="linear edit, handle turned by θ",
        measure=lambda X: f"tube length {centreline_length(V, X):.3f}")
    return {"V": V, "F": F, "top": top, "start": start, "length": length, "centre": centre,
            "editor": editor, "drag": drag}


def test_arc_path_keeps_the_length_and_starts_at_rest():
    path = widgets_editing.arc_path([0.0, 0.0, 0.15], 1.8)
    start = np.array([0.0, 0.0, 0.15])
    for theta in (0.0, 1e-3, 0.3, np.pi / 4, np.pi / 2):
        assert abs(path(theta) - arc_end(theta, start, 1.8)).max() < 1e-12
    # at a tiny θ, where 1 − cos θ cancels to 0: the series ρ(1 − cos θ) ≈ length θ / 2
    assert abs(path(1e-9)[0] - 1.8 * 1e-9 / 2) < 1e-22
    # the chord of an arc of length s and angle θ is 2 (s/θ) sin(θ/2)
    chord = np.linalg.norm(path(np.pi / 2) - [0.0, 0.0, 0.15])
    assert abs(chord - 2 * (1.8 / (np.pi / 2)) * np.sin(np.pi / 4)) < 1e-12


@pytest.mark.parametrize("degrees", [0.0, 45.0, 90.0])
def test_the_slider_shows_what_the_lesson_says(lesson, degrees):
    import trimesh

    drag, V, F, top = lesson["drag"], lesson["V"], lesson["F"], lesson["top"]
    drag.slider.value = degrees
    assert drag.error is None, drag.error
    X = drag.V
    theta = np.radians(degrees)
    if degrees == 0.0:   # the rest pose: the slider's first position leaves the tube as it is
        assert abs(X - V).max() < 1e-9
    # the handle on its target: the top turned by θ, its centre at the end of the arc
    turn = rotation_about([0.0, 1.0, 0.0], theta)
    targets = (V[top] - lesson["centre"]) @ turn.T + arc_end(theta, lesson["start"], lesson["length"])
    miss = np.linalg.norm(X[top] - targets, axis=1).max()
    assert miss < 1e-3, f"θ = {degrees}°: handle {miss:.1e} from its targets"
    assert abs(drag.report["handle_miss"] - miss) < 1e-12
    # the tube's length kept within the lesson's tolerance
    length = centreline_length(V, X)
    assert abs(length / REST_LENGTH - 1.0) < LENGTH_TOLERANCE, f"θ = {degrees}°: length {length}"
    assert f"tube length {length:.3f}" in drag.status.value
    # no inverted triangles: trimesh's angles between adjacent faces, independently
    angles = np.degrees(trimesh.Trimesh(X, F, process=False).face_adjacency_angles)
    assert angles.max() < 90.0
    assert drag.report["inverted"] == 0
    assert abs(drag.report["largest_fold"] - angles.max()) < 1e-6
    # a real picture, not one colour or stripes
    assert picture_faults(bytes(drag.image.value)) == []


def test_the_picture_moves_with_the_slider(lesson):
    drag = lesson["drag"]
    pictures = []
    for degrees in (0.0, 45.0, 90.0):
        drag.slider.value = degrees
        pictures.append(bytes(drag.image.value))
    assert pictures_differ(pictures[0], pictures[1]) and pictures_differ(pictures[1], pictures[2])


def test_a_drag_from_another_thread_still_shows_the_scene(lesson):
    """ipykernel may run a slider's callback on its comm thread: the picture must survive it
    (one plotter kept and redrawn from another thread rendered one flat colour here)."""
    drag = lesson["drag"]
    drag.slider.value = 10.0
    before = bytes(drag.image.value)
    worker = threading.Thread(target=lambda: setattr(drag.slider, "value", 60.0))
    worker.start()
    worker.join()
    after = bytes(drag.image.value)
    assert picture_faults(after) == []
    assert pictures_differ(before, after)


def test_the_picture_is_shown_at_its_own_size(lesson):
    from PIL import Image
    import io

    drag = lesson["drag"]
    width, height = Image.open(io.BytesIO(bytes(drag.image.value))).size
    assert (width, height) == drag.window_size
    assert drag.image.layout.max_width == f"{width}px", "never stretched wider than rendered"


def test_a_refused_value_keeps_the_last_picture_and_the_control_working(lesson):
    V, F, top, body, z0 = tube()
    editor = lesson["editor"]

    def path(angle):
        if angle > np.radians(50.0):
            raise ValueError("the handle may not turn past 50°")
        return lesson["centre"]

    drag = widgets_editing.HandleDragControl(editor, axis=[0.0, 1.0, 0.0], path=path)
    drag.slider.value = 30.0
    picture, shown = bytes(drag.image.value), drag.V.copy()
    drag.slider.value = 70.0
    assert drag.error == "the handle may not turn past 50°"
    assert "refused" in drag.status.value and "50°" in drag.status.value
    assert bytes(drag.image.value) == picture and np.array_equal(drag.V, shown)
    drag.slider.value = 20.0          # and it keeps working
    assert drag.error is None and "θ = 20°" in drag.status.value
    assert bytes(drag.image.value) != picture
