r"""Grab and drag in the lessons' 3D views (:class:`geolab.viz.view3d.View3D`).

Each control holds a live three.js view and a status line, keeps its state on itself (so a test
drives it through ``control.view.simulate_drag`` exactly as a mouse would) and shows, in a saved
notebook, the view's static picture next to the widget.

- :class:`NurbsSurfaceDrag` (lesson 5): drag a control point P_ij of a NURBS surface; the
  surface is tessellated again on the same (u_r, v_s) grid, so only positions travel.
- :class:`LoopControlDrag` (lesson 7): drag a vertex of the control mesh; the subdivided mesh is
  V_k = S_k V_0 with the product S_k = S^(k-1) ⋯ S^(0) of the Loop matrices computed once, so an
  update is one sparse product.
- :class:`HandleDrag` (lesson 9): drag the handle of a :class:`geolab.LaplacianEditor`, or turn
  it about an axis (the view's rotate mode). A rigid motion of the whole handle goes through
  ``deform_affine(A, t)`` (no solve); a free one (one handle vertex moved alone) through
  ``deform``. With a :class:`geolab.RigidEditIteration` the rigid edit runs a few iterations per
  move, warm-started from the last answer, and runs to its stopping criterion on release.
- :class:`DeformerGizmo` (lesson 10): one point per deformation beside the mesh; its height sets
  the amount of a :class:`~geolab.viz.widgets.deformation.DeformationSliders`, whose sliders
  move with it (and the other way round). The amount is clipped to the slider's range, which
  never offers a refused value.
"""

from __future__ import annotations

import base64
import html

import ipywidgets
import numpy as np

from ...checks import as_float_array, as_int
from ...meshes.connectivity import edges as mesh_edges
from ...meshes.loop import loop_matrix
from ..view3d import View3D
from ..view3d.gizmo import GizmoView3D, rotation_matrix
from .editing import fold_angles, interior_edge_faces

__all__ = [
    "View3DControl",
    "NurbsSurfaceDrag",
    "LoopControlDrag",
    "HandleDrag",
    "DeformerGizmo",
]


class View3DControl:
    """The common part: a :class:`View3D` (``view``), a status line, and a display bundle that
    carries the view's picture (``image/png``) beside the widget, for saved notebooks."""

    view: View3D

    def _build(self, view, extra=()):
        self.view = view
        self.status = ipywidgets.HTML()
        self.widget = ipywidgets.VBox([*extra, view, self.status])

    def _say(self, text):
        self.text = text  # the status line as plain text (what a lesson prints)
        self.status.value = html.escape(text)

    def _repr_mimebundle_(self, **kwargs):
        self.view.sync()
        bundle = self.widget._repr_mimebundle_(**kwargs)
        data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
        data = dict(data)
        if self.view.picture:
            data["image/png"] = base64.b64encode(self.view.picture_png()).decode("ascii")
        data["text/plain"] = repr(self)
        return data, metadata


# ---- lesson 5 ---------------------------------------------------------------------------------
class NurbsSurfaceDrag(View3DControl):
    """Drag a control point of a NURBS surface; the surface is tessellated again.

    Parameters
    ----------
    surface : geolab.NurbsSurface (any tensor-product surface with ``with_points``)
    nu, nv : the tessellation grid (fixed: the triangles never change, only positions travel)
    title, picture, height : for the view

    Attributes
    ----------
    surface : the current surface (its net moved by the drags)
    rest : the surface it was made with
    u, v : the grid's parameters u_r, v_s; ``V`` the vertices shown, S(u_r, v_s) row by row
    report : the last move's numbers: ``index`` (i, j), ``moved`` |ΔP_ij| from rest,
        ``surface_moved`` (the largest move of a vertex that ΔP_ij causes: against the same net
        with P_ij at rest, so that points moved before do not count), ``outside_support`` (the
        largest such move of a vertex whose (u, v) lies outside N_i,p(u) N_j,q(v)'s support,
        [u_i, u_{i+p+1}] × [v_j, v_{j+q+1}])
    """

    def __init__(self, surface, nu=30, nv=30, title="drag a blue control point", picture=True,
                 height=420):  # fmt: skip
        self.rest = surface
        self.surface = surface
        self.nu, self.nv = as_int(nu, "nu", minimum=2), as_int(nv, "nv", minimum=2)
        self.u, self.v, _ = surface.sample(self.nu, self.nv)
        V, F = surface.tessellate(self.nu, self.nv)
        self.V, self.F = V, F
        n1, m1 = surface.P.shape[:2]
        self.shape = (n1, m1)
        grid = np.arange(n1 * m1).reshape(n1, m1)
        net = np.concatenate(
            [
                np.column_stack([grid[:-1].ravel(), grid[1:].ravel()]),
                np.column_stack([grid[:, :-1].ravel(), grid[:, 1:].ravel()]),
            ]
        )
        self.report = {}
        self._build(
            View3D(V, F, points=surface.P.reshape(-1, 3), net=net, pick="points",
                   on_drag_point=self._drag, title=title, picture=picture, height=height)
        )  # fmt: skip
        self._say(f"{n1} x {m1} control points, {len(V)} vertices, {len(F)} triangles: at rest")

    def _drag(self, k, position):
        i, j = divmod(int(k), self.shape[1])
        P = np.array(self.surface.P)
        moved = float(np.linalg.norm(position - self.rest.P[i, j]))
        P[i, j] = position
        self.surface = self.surface.with_points(P)
        V = self.surface.tessellate(self.nu, self.nv)[0]
        # what this point's move does: against the same net with P_ij back at rest (the other
        # points stay where earlier drags, or the lesson's code, left them)
        P[i, j] = self.rest.P[i, j]
        before = self.surface.with_points(P).tessellate(self.nu, self.nv)[0]
        ku, kv = self.surface.knots_u, self.surface.knots_v
        p, q = self.surface.p, self.surface.q
        inside_u = (self.u >= ku[i]) & (self.u <= ku[i + p + 1])
        inside_v = (self.v >= kv[j]) & (self.v <= kv[j + q + 1])
        inside = (inside_u[:, None] & inside_v[None, :]).ravel()
        shift = np.linalg.norm(V - before, axis=1)
        self.report = {
            "index": (i, j),
            "moved": moved,
            "surface_moved": float(shift.max()),
            "outside_support": float(shift[~inside].max()) if np.any(~inside) else 0.0,
        }
        self.V = V
        self._say(
            f"P_{i},{j} moved {moved:.3f} from rest; the surface moved up to "
            f"{self.report['surface_moved']:.3f}, and by {self.report['outside_support']:.1e} "
            f"outside [u_{i}, u_{i + p + 1}] x [v_{j}, v_{j + q + 1}]"
        )
        return {"points": (np.array([k]), position[None, :]), "mesh": V}

    def __repr__(self):
        return (
            f"NurbsSurfaceDrag({self.shape[0]} x {self.shape[1]} net, {self.nu} x {self.nv} grid)"
        )


# ---- lesson 7 ---------------------------------------------------------------------------------
class LoopControlDrag(View3DControl):
    """Drag a vertex of a control mesh; its Loop subdivision follows as V_k = S_k V_0.

    Parameters
    ----------
    V0, F0 : the control mesh (closed or with a boundary, as :func:`geolab.loop_matrix` takes)
    steps : k, the number of Loop steps shown
    rule : Loop's β rule, as for :func:`geolab.loop_matrix`

    Attributes
    ----------
    S : the (#V_k, #V_0) sparse product S^(k-1) ⋯ S^(0), computed once
    F : the faces of level k; ``V0`` the control mesh now, ``V`` = S @ V0 the surface shown
    """

    def __init__(self, V0, F0, steps=3, rule="warren", title="drag a blue control vertex",
                 picture=True, height=420):  # fmt: skip
        self.steps = as_int(steps, "steps", minimum=1)
        V0 = as_float_array(V0, "V0")
        S = None
        F = np.asarray(F0)
        n = len(V0)
        for _ in range(self.steps):
            S1, F = loop_matrix(F, n, rule=rule)
            S = S1 if S is None else (S1 @ S).tocsr()
            n = S1.shape[0]
        self.S, self.F = S.tocsr(), F
        self.rest = V0.copy()
        self.V0 = V0.copy()
        self.V = self.S @ self.V0
        self.report = {}
        self._build(
            View3D(self.V, F, points=self.V0, net=mesh_edges(F0), pick="points",
                   on_drag_point=self._drag, title=title, picture=picture, height=height)
        )  # fmt: skip
        self._say(f"S_{self.steps}: {S.shape[0]} x {S.shape[1]}, {S.nnz} nonzeros: at rest")

    def _drag(self, k, position):
        self.V0[k] = position
        V = self.S @ self.V0  # one sparse product; unchanged rows come out bit for bit the same
        changed = int(np.count_nonzero(np.any(V != self.V, axis=1)))
        self.V = V
        self.report = {"index": int(k), "changed": changed, "support": int(self.S[:, k].nnz)}
        self._say(
            f"x_{k} moved {np.linalg.norm(position - self.rest[k]):.3f} from rest; {changed} of "
            f"{len(V)} vertices of level {self.steps} moved (column {k} of S_{self.steps} has "
            f"{self.report['support']} nonzeros)"
        )
        return {"points": (np.array([k]), position[None, :]), "mesh": V}

    def __repr__(self):
        return f"LoopControlDrag({len(self.V0)} control vertices, {self.steps} steps)"


# ---- lesson 9 ---------------------------------------------------------------------------------
class HandleDrag(View3DControl):
    """Drag the handle of a Laplacian editor, or turn it about an axis, in a 3D view.

    Parameters
    ----------
    editor : geolab.LaplacianEditor, a linear one (its ``deform_affine`` needs no solve)
    axis : (3,) the axis of a turn (the view's bar changes it)
    rigid : geolab.RigidEditIteration, optional, for the same mesh and handles: then every
        update is ``iterations`` warm-started rigid iterations, and a release runs them to
        ``tolerance``
    iterations, tolerance : for ``rigid``
    measure : callable X -> str, optional, more for the status line
    title, picture, height : for the view

    The handle's pose is kept as its targets T (one per handle vertex) and, while every move
    has been rigid, the affine map (A, t) with T = x̄_c A^T + t. A drag of a handle vertex
    moves the whole handle with it (free: only that vertex, with the "free" box ticked); a turn
    by θ about the axis through the handle's current centre c maps T to (T − c) R_θ^T + c.
    A gesture starts from the pose left by the last one (committed on release).

    Attributes
    ----------
    X : the mesh shown; ``T`` the targets now; ``A``, ``t`` the affine pose (None after a free move)
    free : ipywidgets.Checkbox
    report : ``handle_miss`` (largest |x_c − t_c|), ``inverted`` (interior edges whose two
        triangles fold by more than 90°: one turned over its neighbour), ``largest_fold`` (degrees), ``path`` ("deform_affine", "deform" or
        "rigid"), and for the rigid editor ``iterations`` / ``converged`` after a release
    """

    def __init__(self, editor, axis=(0.0, 1.0, 0.0), rigid=None, iterations=3, tolerance=1e-6,
                 measure=None, title="drag the red handle; r: turn it", picture=True,
                 height=420):  # fmt: skip
        if editor.rigid:
            raise ValueError("editor must be a linear LaplacianEditor (rigid=False)")
        self.editor = editor
        self.rigid = rigid
        self.iterations = as_int(iterations, "iterations", minimum=1)
        self.tolerance = float(tolerance)
        self.measure = measure
        self.rest = np.array(editor.V)
        self.handles = np.asarray(editor.handles)
        self._row = {int(h): k for k, h in enumerate(self.handles)}
        self._pairs = interior_edge_faces(editor.F)
        self.free = ipywidgets.Checkbox(value=False, description="free (move one handle vertex)",
                                        indent=False)  # fmt: skip
        # the committed pose (the last gesture's end) and the live one
        self._commit(self.rest[self.handles].copy(), np.eye(3), np.zeros(3))
        self.X = self.rest.copy()
        self.report = {}
        view = GizmoView3D(
            self.rest, editor.F, axis=axis, handle=self.handles.tolist(),
            region=np.asarray(editor.roi).tolist(), on_drag=self._drag, on_rotate=self._rotate,
            on_release=self._release, title=title, picture=picture, height=height,
        )  # fmt: skip
        self._build(view, extra=[self.free])
        self._measure(self.X, "rest")

    def reset(self):
        """Back to the rest pose (the view too); a rigid iteration starts cold again."""
        self._commit(self.rest[self.handles].copy(), np.eye(3), np.zeros(3))
        if self.rigid is not None:
            self.rigid.reset()
        self.X = self.rest.copy()
        self.view.update(self.X)
        self.view.rotate_center = self.T.mean(axis=0).tolist()
        self._measure(self.X, "rest")

    def _commit(self, T, A, t):
        self.T, self.A, self.t = T, A, t
        self._T0, self._A0, self._t0 = T.copy(), None if A is None else A.copy(), t

    def _solve(self, T, A=None, t=None):
        if self.rigid is not None:
            X, path = self.rigid.iterate(T, self.iterations), "rigid"
        elif A is not None:
            X, path = self.editor.deform_affine(A, t), "deform_affine"
        else:
            X, path = self.editor.deform(T), "deform"
        self.T, self.A, self.t = T, A, t
        self.X = X
        self._measure(X, path)
        return X

    def _drag(self, index, position):
        k = self._row.get(int(index))
        if k is None:
            return None  # not a handle vertex: nothing moves
        if self.free.value:
            T = self._T0.copy()
            T[k] = position
            return self._solve(T)
        delta = position - self._T0[k]
        t = None if self._A0 is None else self._t0 + delta
        return self._solve(self._T0 + delta, self._A0, t)

    def _rotate(self, axis, angle):
        R = rotation_matrix(axis, angle)
        c = self._T0.mean(axis=0)
        T = (self._T0 - c) @ R.T + c
        if self._A0 is None:
            return self._solve(T)
        A = R @ self._A0
        return self._solve(T, A, R @ (self._t0 - c) + c)

    def _release(self, target=None, index=None):
        self._commit(self.T, self.A, self.t if self.A is not None else None)
        self.view.rotate_center = self.T.mean(axis=0).tolist()  # the ring follows the handle
        if self.rigid is None:
            return
        result = self.rigid.converge(self.T, tolerance=self.tolerance)
        self.X = result.X
        self._measure(result.X, "rigid")
        self.report.update(iterations=result.iterations, converged=result.converged)
        self._say(self._text() + f"; converged after {result.iterations} more iterations")
        self.view.update(result.X)

    def _measure(self, X, path):
        miss = float(np.linalg.norm(X[self.handles] - self.T, axis=1).max())
        folds = fold_angles(X, self.editor.F, self._pairs)
        self.report = {
            "handle_miss": miss,
            "inverted": int(np.count_nonzero(folds > 90.0)),
            "largest_fold": float(folds.max()) if len(folds) else 0.0,
            "path": path,
        }
        self._say(self._text())

    def _text(self):
        r = self.report
        extra = f"; {self.measure(self.X)}" if self.measure is not None else ""
        return (
            f"{r['path']}: handle vertices at most {r['handle_miss']:.1e} from their targets; "
            f"largest fold {r['largest_fold']:.1f}°, {r['inverted']} inverted triangles (fold > 90°)"
            f"{extra}"
        )

    def __repr__(self):
        kind = "rigid" if self.rigid is not None else "linear"
        return f"HandleDrag({kind}, {len(self.handles)} handle vertices)"


# ---- lesson 10 --------------------------------------------------------------------------------
class DeformerGizmo(View3DControl):
    """Points beside the mesh whose heights set a :class:`DeformationSliders`' amounts.

    Parameters
    ----------
    controls : geolab.viz.widgets.DeformationSliders
    names : the deformations given a point (some of stretch, taper, twist, bend)
    title, picture, height : for the view

    A point's height above its rest place, h (along the controls' axis), sets the amount
    h / H · r, with H half the mesh's length and r the larger end of that deformation's requested
    range, clipped to the slider's current range (which never offers a refused value). Moving
    a slider moves the point to the height of its amount, and the mesh with it.

    Attributes
    ----------
    amounts : the controls' current amounts; ``last`` the amount the last drag set
    """

    def __init__(self, controls, names=("twist", "taper", "bend"), title=None, picture=True,
                 height=420):  # fmt: skip
        from ...meshes import deformation as _deformation

        self.controls = controls
        self.names = tuple(names)
        for name in self.names:
            if name not in controls.sliders:
                raise ValueError(f"names holds {name!r}: expected some of {list(controls.sliders)}")
        self.a = _deformation.AXES[controls.axis][0]
        V = controls.original
        lo, hi = V.min(axis=0), V.max(axis=0)
        self.half = 0.5 * float(hi[self.a] - lo[self.a])
        side = (self.a + 1) % 3  # the points stand in a row beside the mesh
        gap = 0.35 * self.half
        base = np.tile(0.5 * (lo + hi), (len(self.names), 1))
        base[:, side] = hi[side] + gap * np.arange(1, len(self.names) + 1)
        self.base = base
        self.scale = {n: max(abs(x) for x in controls.ranges[n]) for n in self.names}
        self.last = None
        self._dragging = False
        view = View3D(controls.V, controls.F, points=self._points(), pick="points",
                      on_drag_point=self._drag, labels=self._labels(),
                      title=title or "drag a blue point up or down", picture=picture,
                      height=height)  # fmt: skip
        self._build(view)
        controls.follow(self._follow)  # every redraw of the sliders moves the points too
        self._say(self._text())

    @property
    def amounts(self):
        return self.controls.amounts

    def height_of(self, name, amount):
        """The point's height above its rest place for an amount."""
        return float(amount) / self.scale[name] * self.half

    def amount_at(self, name, height):
        """The amount a point at ``height`` above its rest place sets (clipped to the slider)."""
        slider = self.controls.sliders[name]
        return float(np.clip(float(height) / self.half * self.scale[name], slider.min, slider.max))

    def _points(self):
        P = self.base.copy()
        for k, name in enumerate(self.names):
            P[k, self.a] += self.height_of(name, self.controls.sliders[name].value)
        return P

    def _labels(self):
        return [(f"{n} {self.controls.sliders[n].value:.4f}", ("point", k))
                for k, n in enumerate(self.names)]  # fmt: skip

    def _text(self):
        return ", ".join(f"{n} = {v:.4f}" for n, v in self.amounts.items())

    def _drag(self, k, position):
        name = self.names[int(k)]
        value = self.amount_at(name, position[self.a] - self.base[k, self.a])
        self._dragging = True
        try:
            self.controls.set_amounts(**{name: value})
        finally:
            self._dragging = False
        self.last = (name, float(self.controls.sliders[name].value))
        self._show_readouts()
        return {"points": self._points(), "mesh": self.controls.V}

    def _follow(self):
        if self._dragging:
            return
        self.view.update(self.controls.V)
        self.view.update(self._points(), target="points")
        self._show_readouts()

    def _show_readouts(self):
        """The points' labels and the status line, from the sliders' values."""
        self.view.set_labels(self._labels())
        self._say(self._text())

    def __repr__(self):
        return f"DeformerGizmo({', '.join(self.names)})"
