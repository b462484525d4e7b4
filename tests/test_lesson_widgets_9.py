"""Lesson 9's live drag as the learner meets it: the tube of Step 6, the linear editor, the
handle turned by θ in the 3D view's rotate mode and then dragged to the end of the arc of the
tube's length (notebooks/09_laplacian_editing.ipynb, Step 10).

The control (geolab.viz.widgets.drag3d.HandleDrag) is driven through θ = 0, 45° and 90° as the
lesson drives it, and what it shows is checked against what the lesson says: the rest pose at
θ = 0, the tube's length kept within the lesson's 4 %, no inverted triangles (trimesh's fold
angles), and the handle on its target (the top turned by θ, its centre at the arc's end).
"""

from __future__ import annotations

import numpy as np
import pytest

from geolab import LaplacianEditor, check_mesh, nurbs_cylinder, rotation_about

widgets_editing = pytest.importorskip("geolab.viz.widgets.editing")
drag3d = pytest.importorskip("geolab.viz.widgets.drag3d")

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
    start = np.array([centre[0], centre[1], z0])  # below the handle's centre, on the ring
    return {"V": V, "F": F, "top": top, "start": start, "length": length, "centre": centre,
            "editor": editor}  # fmt: skip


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
def test_the_drag_shows_what_the_lesson_says(lesson, degrees):
    import trimesh

    V, F, top = lesson["V"], lesson["F"], lesson["top"]
    drag = drag3d.HandleDrag(lesson["editor"], axis=[0.0, 1.0, 0.0], picture=False,
                             measure=lambda X: f"tube length {centreline_length(V, X):.3f}")  # fmt: skip
    theta = np.radians(degrees)
    # as the lesson does it: turn in rotate mode, release, then drag the handle along
    drag.view.mode = "rotate"
    drag.view.simulate_rotate(theta)
    drag.view.simulate_release("rotate")
    drag.view.mode = "move"
    end = widgets_editing.arc_path(lesson["start"], lesson["length"])(theta)
    grab = int(top[0])
    drag.view.simulate_drag(grab, drag.T[0] + end - drag.T.mean(axis=0))
    drag.view.simulate_release("mesh", grab)
    X = drag.view.vertices
    if degrees == 0.0:  # the rest pose
        assert abs(X - V).max() < 1e-9
    turn = rotation_about([0.0, 1.0, 0.0], theta)
    targets = (V[top] - lesson["centre"]) @ turn.T + arc_end(
        theta, lesson["start"], lesson["length"]
    )
    assert abs(drag.T - targets).max() < 1e-12
    assert drag.report["path"] == "deform_affine"
    miss = np.linalg.norm(X[top] - targets, axis=1).max()
    assert miss < 1e-3, f"θ = {degrees}°: handle {miss:.1e} from its targets"
    length = centreline_length(V, X)
    assert abs(length / REST_LENGTH - 1.0) < LENGTH_TOLERANCE, f"θ = {degrees}°: length {length}"
    assert f"tube length {length:.3f}" in drag.status.value
    angles = np.degrees(trimesh.Trimesh(X, F, process=False).face_adjacency_angles)
    assert angles.max() < 90.0
    assert drag.report["inverted"] == 0
    assert abs(drag.report["largest_fold"] - angles.max()) < 1e-6
