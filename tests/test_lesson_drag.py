"""Grab and drag in lessons 5, 7, 9 and 10 (geolab.viz.widgets.drag3d), driven from Python.

Every control is driven through ``view.simulate_drag`` (what one mouse move does: the callback,
then the update sent to the browser) at a start, a middle and an end position, and what the view
holds is checked against something it is not built from: scipy's B-spline basis for the NURBS
surface, loop_subdivide for the subdivided mesh, LaplacianEditor.deform and scipy's rotations for
the handle, the cold rigid iteration for the warm one, a second DeformationSliders for the gizmo.
The tests of a few seconds (the rigid drag, lesson 10's ant, the pictures) are marked slow.
"""

from __future__ import annotations

import numpy as np
import pytest

import geolab
from geolab import (
    LaplacianEditor,
    NurbsSurface,
    RigidEditIteration,
    check_mesh,
    loop_subdivide,
    nurbs_cylinder,
    rigid_edit_until_converged,
)

drag3d = pytest.importorskip("geolab.viz.widgets.drag3d")
from geolab.viz.view3d.gizmo import GizmoView3D, rotation_matrix  # noqa: E402
from geolab.viz.widgets import deformation_sliders  # noqa: E402


def flipped(X, F, rest):
    """Triangles whose normal (trimesh's, unit) points against the rest mesh's."""
    import trimesh

    n = trimesh.Trimesh(X, F, process=False).face_normals
    n0 = trimesh.Trimesh(rest, F, process=False).face_normals
    return int(np.count_nonzero(np.einsum("ij,ij->i", n, n0) < 0))


def flipped_against_barr(name, amount, X, F, rest, center):
    """Triangles of X whose normal points against Barr's normal of the deformation: the rest
    normal mapped by det(J) J^-T at the face's centroid (a large twist turns a normal past 90°
    from its rest direction without turning the triangle over)."""
    import trimesh

    jacobian = getattr(geolab, f"{name}_jacobian")
    centroids = rest[F].mean(axis=1)
    J = jacobian(centroids, amount, center=center)
    expected = geolab.transform_normals(J, trimesh.Trimesh(rest, F, process=False).face_normals)
    n = trimesh.Trimesh(X, F, process=False).face_normals
    return int(np.count_nonzero(np.einsum("ij,ij->i", n, expected) < 0))


# ---- lesson 5: a NURBS surface re-tessellated under a dragged control point -------------------
def lesson5_surface():
    i_net, j_net = np.meshgrid(np.arange(6.0), np.arange(5.0), indexing="ij")
    P = np.stack([i_net, j_net, 0.6 * np.sin(i_net) * np.cos(0.8 * j_net)], axis=-1)
    P[3, 2, 2] = 2.0
    w = np.ones((6, 5))
    w[3, 2] = 2.0
    return NurbsSurface(P, w, 2, 2)


def rational_sum(P, w, p, q, knots_u, knots_v, u, v):
    """S(u_r, v_s) = Σ N_i N_j w_ij P_ij / Σ N_i N_j w_ij with scipy's B-spline basis, rows
    numbered r * len(v) + s (the tessellation's order)."""
    from scipy.interpolate import BSpline

    Nu = BSpline.design_matrix(u, knots_u, p).toarray()
    Nv = BSpline.design_matrix(v, knots_v, q).toarray()
    den = Nu @ w @ Nv.T
    num = np.stack([Nu @ (w * P[..., c]) @ Nv.T for c in range(3)], axis=-1)
    return (num / den[..., None]).reshape(-1, 3)


@pytest.fixture(scope="module")
def nurbs_drag():
    return drag3d.NurbsSurfaceDrag(lesson5_surface(), 30, 24, picture=False)


@pytest.mark.parametrize("lift", [0.0, 0.5, 1.2])
def test_lesson5_the_shown_surface_is_the_nurbs_of_the_dragged_net(nurbs_drag, lift):
    rest = lesson5_surface()
    k = 3 * 5 + 2  # P_3,2, the lifted point of the lesson
    target = rest.P[3, 2] + [0.3 * lift, -0.2 * lift, lift]
    sent = nurbs_drag.view.simulate_drag(k, target, target="points")
    P = np.array(rest.P)
    P[3, 2] = target
    expected = rational_sum(P, rest.w, 2, 2, rest.knots_u, rest.knots_v, nurbs_drag.u, nurbs_drag.v)
    assert abs(nurbs_drag.view.vertices - expected).max() < 1e-12
    assert abs(nurbs_drag.view.control_points[k] - target).max() == 0.0
    rest_V = rest.tessellate(30, 24)[0]
    if lift == 0.0:  # the start: the rest surface, nothing but the point's own row sent
        assert abs(nurbs_drag.view.vertices - rest_V).max() < 1e-12
        assert nurbs_drag.report["surface_moved"] < 1e-12
    else:  # local support: the part outside [u_3, u_6] x [v_2, v_5] does not move
        assert nurbs_drag.report["outside_support"] == 0.0
        assert sent["changed"] < len(rest_V) + 1
    assert flipped(nurbs_drag.view.vertices, nurbs_drag.F, rest_V) == 0


def test_lesson5_a_second_point_moves_the_surface_only_inside_its_own_support():
    """As in the lesson: its code lifts P_3,2 first, then the student drags P_1,4. The status
    line must speak of P_1,4's move alone (it once compared with the rest surface, so the
    earlier lift showed as a move outside P_1,4's support)."""
    rest = lesson5_surface()
    drag = drag3d.NurbsSurfaceDrag(rest, 30, 24, picture=False)
    drag.view.simulate_drag(3 * 5 + 2, rest.P[3, 2] + [0.0, 0.0, 1.0], target="points")
    target = rest.P[1, 4] + [0.1, -0.2, 0.7]
    drag.view.simulate_drag(1 * 5 + 4, target, target="points")
    r = drag.report
    assert r["index"] == (1, 4) and r["outside_support"] == 0.0
    # against the formula: the net with both moves, less the net with P_1,4 at rest
    P = np.array(rest.P)
    P[3, 2] += [0.0, 0.0, 1.0]
    after = rational_sum(P, rest.w, 2, 2, rest.knots_u, rest.knots_v, drag.u, drag.v)
    P[1, 4] = target
    after, before = rational_sum(P, rest.w, 2, 2, rest.knots_u, rest.knots_v, drag.u, drag.v), after
    assert abs(r["surface_moved"] - np.linalg.norm(after - before, axis=1).max()) < 1e-12
    assert abs(drag.view.vertices - after).max() < 1e-12


# ---- lesson 7: the subdivided mesh of the dragged control mesh -------------------------------
@pytest.mark.parametrize("move", [0.0, 0.15, 0.4])
def test_lesson7_the_shown_surface_is_s_k_v0_and_loop_subdivide(move):
    V0, F0 = geolab.octahedron()
    V0, F0 = loop_subdivide(V0, F0, steps=1)  # 18 vertices, as the lesson's mesh
    control = drag3d.LoopControlDrag(V0, F0, steps=3, picture=False)
    i = 0
    target = V0[i] * (1.0 + move) + [0.0, 0.5 * move, 0.0]
    control.view.simulate_drag(i, target, target="points")
    moved = V0.copy()
    moved[i] = target
    shown = control.view.vertices
    # S_k V_0 of the dragged control mesh, with S_k built here from the one-step matrices
    S, F, n = None, F0, len(V0)
    for _ in range(3):
        S1, F = geolab.loop_matrix(F, n)
        S = S1 if S is None else S1 @ S
        n = S1.shape[0]
    assert abs(shown - S @ moved).max() < 1e-14
    # and an independent subdivision of the dragged mesh, step by step
    V3, F3 = loop_subdivide(moved, F0, steps=3)
    assert np.array_equal(control.F, F3)
    assert abs(shown - V3).max() < 1e-13
    rest3 = loop_subdivide(V0, F0, steps=3)[0]
    if move == 0.0:
        assert abs(shown - rest3).max() < 1e-14
    assert flipped(shown, F3, rest3) == 0


# ---- lesson 9: the handle dragged and turned ---------------------------------------------------
def tube():
    V, F = nurbs_cylinder(0.25, 2.0).tessellate(41, 32, weld=True)
    V, F = check_mesh(V, F)
    top = np.flatnonzero(V[:, 2] >= 1.85)
    body = np.flatnonzero(V[:, 2] > 0.15)
    return V, F, top, body


@pytest.fixture(scope="module")
def lesson9():
    V, F, top, body = tube()
    editor = LaplacianEditor(V, F, top, roi=body, weight=10.0)
    return {"V": V, "F": F, "top": top, "body": body, "editor": editor}


def test_lesson9_a_handle_drag_is_deform_affine_and_equals_deform(lesson9):
    V, F, top, editor = lesson9["V"], lesson9["F"], lesson9["top"], lesson9["editor"]
    drag = drag3d.HandleDrag(editor, picture=False)
    grab = int(top[3])
    for shift in ([0.0, 0.0, 0.0], [0.1, 0.0, 0.05], [0.3, 0.1, 0.1]):
        drag.view.simulate_drag(grab, V[grab] + shift)
        targets = V[top] + shift  # the whole handle follows the grabbed vertex
        assert drag.report["path"] == "deform_affine"
        assert abs(drag.T - targets).max() < 1e-15
        assert abs(drag.view.vertices - editor.deform(targets)).max() < 1e-10
        miss = np.linalg.norm(drag.view.vertices[top] - targets, axis=1).max()
        assert miss < 1e-3 and abs(drag.report["handle_miss"] - miss) < 1e-12
        assert flipped(drag.view.vertices, F, V) == drag.report["inverted"] == 0
        if shift == [0.0, 0.0, 0.0]:
            assert abs(drag.view.vertices - V).max() < 1e-9
    # a vertex outside the handle is not grabbed: nothing changes
    before = drag.view.vertices.copy()
    assert (
        drag.view.simulate_drag(int(np.setdiff1d(lesson9["body"], top)[0]), [9.0, 9.0, 9.0])[
            "changed"
        ]
        == 0
    )
    assert np.array_equal(drag.view.vertices, before)


def test_lesson9_a_turn_is_the_rotation_about_the_handles_centre(lesson9):
    from scipy.spatial.transform import Rotation

    V, F, top, editor = lesson9["V"], lesson9["F"], lesson9["top"], lesson9["editor"]
    drag = drag3d.HandleDrag(editor, axis=[0.0, 1.0, 0.0], picture=False)
    drag.view.mode = "rotate"
    c = V[top].mean(axis=0)
    for degrees in (0.0, 20.0, 40.0):
        drag.view.simulate_rotate(np.radians(degrees))
        if degrees == 0.0:  # a turn by 0 is the rest pose
            assert abs(drag.view.vertices - V).max() < 1e-9
        turn = Rotation.from_rotvec(np.radians(degrees) * np.array([0.0, 1.0, 0.0])).as_matrix()
        targets = (V[top] - c) @ turn.T + c
        assert abs(drag.T - targets).max() < 1e-14
        assert drag.report["path"] == "deform_affine"
        assert abs(drag.view.vertices - editor.deform(targets)).max() < 1e-10
        assert np.linalg.norm(drag.view.vertices[top] - targets, axis=1).max() < 1e-3
        assert flipped(drag.view.vertices, F, V) == 0
    # a release commits the pose: the next gesture starts from it (a turn by 0 keeps it)
    drag.view.simulate_release("rotate")
    kept = drag.view.vertices.copy()
    drag.view.simulate_rotate(0.0)
    assert abs(drag.view.vertices - kept).max() < 1e-12
    assert drag.view.rotate_center == pytest.approx(targets.mean(axis=0).tolist())


def test_lesson9_a_free_drag_moves_one_handle_vertex_through_deform(lesson9):
    V, F, top, editor = lesson9["V"], lesson9["F"], lesson9["top"], lesson9["editor"]
    drag = drag3d.HandleDrag(editor, picture=False)
    drag.free.value = True
    grab = int(top[5])
    for lift in (0.0, 0.05, 0.1):
        drag.view.simulate_drag(grab, V[grab] + [0.0, 0.0, lift])
        targets = V[top].copy()
        targets[5, 2] += lift
        assert drag.report["path"] == "deform"
        assert abs(drag.view.vertices - editor.deform(targets)).max() < 1e-12
        assert flipped(drag.view.vertices, F, V) == 0


@pytest.mark.slow  # a few seconds: the full suite runs it
def test_lesson9_the_warm_started_rigid_drag_reaches_the_cold_fixed_point(lesson9):
    V, F, top, body, editor = (lesson9[k] for k in ("V", "F", "top", "body", "editor"))
    rigid = RigidEditIteration(V, F, top, roi=body, weight=10.0)
    drag = drag3d.HandleDrag(editor, axis=[0.0, 1.0, 0.0], rigid=rigid, tolerance=1e-9,
                             picture=False)  # fmt: skip
    drag.view.simulate_rotate(0.0)
    assert abs(drag.view.vertices - V).max() < 1e-9  # rest: the iteration stays at rest
    for degrees in (10.0, 20.0, 30.0):  # a few warm-started iterations per mouse move
        drag.view.simulate_rotate(np.radians(degrees))
        assert drag.report["path"] == "rigid"
    drag.view.simulate_release("rotate")  # the mouse stops: iterate to the criterion
    assert drag.report["converged"]
    cold = rigid_edit_until_converged(V, F, top, drag.T, roi=body, weight=10.0, tolerance=1e-9)
    assert cold.converged
    assert abs(drag.view.vertices - cold.X).max() < 1e-3
    assert drag.report["iterations"] < cold.iterations  # the warm start saved iterations
    assert flipped(drag.view.vertices, F, V) == 0


def test_rigid_edit_iteration_warm_and_cold_share_the_fixed_point():
    from geolab.meshes.primitives import grid_patch
    from geolab.meshes.selection import select_sphere

    V, F = grid_patch(8, 8)
    handle = select_sphere(V, [0.5, 0.5, 0.0], 0.15)
    roi = select_sphere(V, [0.5, 0.5, 0.0], 0.45)
    T = V[handle] + [0.05, 0.0, 0.25]
    warm = RigidEditIteration(V, F, handle, roi=roi)
    for s in np.linspace(0.2, 1.0, 5):
        warm.iterate(V[handle] + s * (T - V[handle]), iterations=2)
    w = warm.converge(T, tolerance=1e-12)
    c = rigid_edit_until_converged(V, F, handle, T, roi=roi, tolerance=1e-12)
    assert w.converged and c.converged
    assert abs(w.X - c.X).max() < 1e-5
    assert abs(w.energies[-1] - c.energies[-1]) <= 1e-9 * c.energies[-1]
    assert np.all(np.diff(w.energies) <= 1e-12)  # E never rises, warm or cold
    # a cold restart of the same object is the cold iteration, iteration for iteration
    warm.reset()
    again = warm.converge(T, tolerance=1e-12)
    assert again.iterations == c.iterations and abs(again.X - c.X).max() < 1e-12
    with pytest.raises(ValueError, match="targets"):
        warm.iterate(T[:2])
    with pytest.raises(ValueError, match="start"):
        warm.reset(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="iterations"):
        warm.iterate(T, iterations=0)


def test_gizmo_view_answers_a_rotate_message_and_rotation_matrix_is_rodrigues():
    from scipy.spatial.transform import Rotation

    R = rotation_matrix([1.0, 2.0, 2.0], 0.7)
    assert (
        abs(R - Rotation.from_rotvec(0.7 * np.array([1.0, 2.0, 2.0]) / 3).as_matrix()).max() < 1e-14
    )
    V, F = geolab.octahedron()
    view = GizmoView3D(V, F, on_rotate=lambda axis, angle: V @ rotation_matrix(axis, angle).T,
                       picture=False)  # fmt: skip
    sent = []
    view.send = lambda content, buffers=None: sent.append((content, buffers))
    view._on_message(view, {"type": "rotate", "axis": [0, 0, 1], "angle": np.pi, "seq": "r1"}, [])
    assert sent[-1][0] == {"type": "update", "target": "mesh", "seq": "r1"}
    assert abs(view.vertices - V * [-1, -1, 1]).max() < 1e-12
    with pytest.raises(ValueError, match="axis"):
        GizmoView3D(V, F, axis=[0, 0, 0])
    with pytest.raises(ValueError, match="mode"):
        GizmoView3D(V, F, mode="spin")
    with pytest.raises(ValueError, match="on_rotate"):
        GizmoView3D(V, F, on_rotate=3)


# ---- lesson 10: the deformer gizmo on the ant --------------------------------------------------
@pytest.fixture(scope="module")
def ant():
    from geolab.viz import scene

    return scene.load_example_mesh("ant")


@pytest.mark.slow  # a few seconds: the full suite runs it
@pytest.mark.parametrize("name", ["twist", "taper", "bend"])
def test_lesson10_a_gizmo_height_gives_the_mesh_of_its_slider(ant, name):
    V, F = ant
    controls = deformation_sliders(V, F, axis="z", title="the ant")
    gizmo = drag3d.DeformerGizmo(controls, picture=False)
    k = gizmo.names.index(name)
    # the start: the point at its rest place is the rest pose, every readout 0.0000
    gizmo.view.simulate_drag(k, gizmo.base[k], target="points")
    assert all(f"{value:.4f}" == "0.0000" for value in controls.amounts.values())
    assert "twist = 0.0000" in gizmo.status.value
    assert abs(gizmo.view.vertices - V).max() == 0.0
    slider = controls.sliders[name]
    for height in (0.3 * gizmo.half, 50.0 * gizmo.half):  # the middle, and far past the end
        gizmo.view.simulate_drag(k, gizmo.base[k] + [0.0, 0.0, height], target="points")
        amount = gizmo.last[1]
        assert slider.min <= amount <= slider.max  # never a refused value: clipped
        assert not controls.message.value
        fresh = deformation_sliders(V, F, axis="z")
        fresh.sliders[name].value = amount
        assert abs(gizmo.view.vertices - fresh.V).max() < 1e-12
        assert (
            abs(
                gizmo.view.control_points[k, 2] - (gizmo.base[k, 2] + gizmo.height_of(name, amount))
            )
            < 1e-12
        )
    if name == "bend":  # at the end of its range κ x stays below 1 (Barr's bend refuses 1)
        assert amount == slider.max
        assert amount * np.abs(V[:, 0] - controls.center[0]).max() < 1.0
        flips = flipped_against_barr(name, amount, gizmo.view.vertices, F, V, controls.center)
        assert flips == 0


@pytest.mark.slow  # a few seconds: the full suite runs it
def test_lesson10_a_slider_moves_the_gizmo_and_the_mesh(ant):
    V, F = ant
    controls = deformation_sliders(V, F, axis="z")
    gizmo = drag3d.DeformerGizmo(controls, picture=False)
    controls.sliders["twist"].value = 0.05
    assert abs(gizmo.view.vertices - controls.V).max() == 0.0
    k = gizmo.names.index("twist")
    assert (
        abs(gizmo.view.control_points[k, 2] - gizmo.base[k, 2] - gizmo.height_of("twist", 0.05))
        < 1e-12
    )
    assert "twist 0.0500" in [label["text"] for label in gizmo.view.labels]
    controls.reset.click()  # the reset button: back to rest, and the gizmo with it
    assert abs(gizmo.view.vertices - V).max() == 0.0
    assert abs(gizmo.view.control_points - gizmo.base).max() == 0.0


# ---- saved notebooks keep a picture ------------------------------------------------------------
@pytest.mark.slow
def test_every_drag_control_shows_its_picture_in_a_saved_output(lesson9, ant):
    import base64

    from PIL import Image

    V0, F0 = geolab.octahedron()
    controls = [
        drag3d.NurbsSurfaceDrag(lesson5_surface(), 12, 10),
        drag3d.LoopControlDrag(V0, F0, steps=1),
        drag3d.HandleDrag(lesson9["editor"]),
        drag3d.DeformerGizmo(deformation_sliders(*ant)),
    ]
    import io

    for control in controls:
        data, _ = control._repr_mimebundle_()
        assert "application/vnd.jupyter.widget-view+json" in data
        image = Image.open(io.BytesIO(base64.b64decode(data["image/png"])))
        pixels = np.asarray(image.convert("L"), dtype=float)
        assert image.size == (720, 480) and pixels.std() > 5, "a picture of the scene"
        assert data["text/plain"] == repr(control)
