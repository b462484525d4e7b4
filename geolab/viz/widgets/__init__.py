r"""Interactive controls (ipywidgets) for the lessons; ``import geolab`` never loads them.

Every public name is re-exported here, flat (``from geolab.viz.widgets import weight_sliders``):

- :mod:`~geolab.viz.widgets.base`: :class:`FigureView` (a matplotlib figure shown as a PNG and
  redrawn in place), :func:`float_slider` and :class:`CurveControl`, the base of every control;
- :mod:`~geolab.viz.widgets.curves`: :func:`control_point_mover`, drag one control point P_i and
  see local control (lesson 2);
- :mod:`~geolab.viz.widgets.nurbs`: :func:`weight_sliders` and :func:`surface_weight_slider`,
  logarithmic sliders for NURBS weights (lessons 3 and 5);
- :mod:`~geolab.viz.widgets.deformation`: :func:`deformation_sliders`, the procedural
  deformations on sliders (lesson 10);
- :mod:`~geolab.viz.widgets.editing`: the fold angles of an edited mesh and the arc path of
  lesson 9's bent tube;
- :mod:`~geolab.viz.widgets.drag3d`: grab and drag in a three.js view
  (:class:`~geolab.viz.view3d.View3D`): :class:`NurbsSurfaceDrag` (lesson 5),
  :class:`LoopControlDrag` (lesson 7), :class:`HandleDrag` (lesson 9, drag or turn the handle)
  and :class:`DeformerGizmo` (lesson 10). It is loaded on first use, so that the other
  controls import neither anywidget nor pyvista.

A control keeps its state (current curve, widgets, last figure) on itself, so it behaves the
same when dragged in JupyterLab, when stored in a saved notebook and when driven from a test
by setting ``slider.value``. Nothing is printed into the cell while a slider moves, so saved
outputs do not depend on how many redraws happened and strict nbval compares them reliably.
"""

from ..._optional import require as _require

_require("ipywidgets", "plot", "geolab.viz.widgets")  # a clear message when the extra is missing

from .base import SLIDER_STEPS, CurveControl, FigureView, controls_box, float_slider
from .curves import SLIDER_MARGIN, ControlPointMover, control_point_mover
from .deformation import DeformationSliders, deformation_sliders
from .nurbs import (
    WEIGHT_RANGE,
    SurfaceWeightSlider,
    WeightSliders,
    distance_to_point,
    surface_weight_slider,
    weight_slider,
    weight_sliders,
)

#: Names loaded on first use, with the module that defines them (it imports pyvista).
_LAZY = {
    name: "drag3d"
    for name in ("NurbsSurfaceDrag", "LoopControlDrag", "HandleDrag", "DeformerGizmo")
}

__all__ = [
    "FigureView",
    "float_slider",
    "controls_box",
    "CurveControl",
    "ControlPointMover",
    "control_point_mover",
    "WEIGHT_RANGE",
    "weight_slider",
    "WeightSliders",
    "weight_sliders",
    "SurfaceWeightSlider",
    "surface_weight_slider",
    "DeformationSliders",
    "deformation_sliders",
    "NurbsSurfaceDrag",
    "LoopControlDrag",
    "HandleDrag",
    "DeformerGizmo",
]


def __getattr__(name):
    if name in _LAZY:
        import importlib

        module = importlib.import_module(f"{__name__}.{_LAZY[name]}")
        value = getattr(module, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
