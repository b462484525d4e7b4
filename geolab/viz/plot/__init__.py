r"""Matplotlib figures for the lessons (the presentation layer; ``import geolab`` never loads it).

Every public name is re-exported here, flat, so lessons write ``from geolab import plot`` and
then ``plot.plot_curve(...)`` without knowing the modules behind it:

- :mod:`~geolab.viz.plot.style`: the shared look (:data:`STYLE`, :func:`new_figure`,
  :func:`style_axes`) and the mathtext names of the notes (``$N_{i,p}(u)$``, ``$P_i$``);
- :mod:`~geolab.viz.plot.curves`: basis functions, B-spline curves, control polygons and local
  control (lessons 1 and 2);
- :mod:`~geolab.viz.plot.nurbs`: NURBS curves, weights, the rational basis and knot insertion
  (lessons 3 and 4);
- :mod:`~geolab.viz.plot.pieces`: N_{i,0} with open and closed ends, a basis function by its
  pieces, the counting figure, the untrimmed sum (lessons 1 and 2);
- :mod:`~geolab.viz.plot.insertion`: one knot insertion in close-up, polygons labelled once
  (lesson 4);
- :mod:`~geolab.viz.plot.surfaces`: the (u, v) parameter grid, control nets and meshes in 3D
  (lesson 5);
- :mod:`~geolab.viz.plot.subdivision`: subdivision steps, levels and matrices (lesson 6).

Everything here is matplotlib; the pyvista views (lesson 5's grid points, quads and triangles
among them) are in :mod:`geolab.viz.scene`.

A drawing function's ``n`` is the number of sample points, as in ``curve.sample(n)``
(:func:`sample_count` gives the default, :data:`SAMPLES_PER_INTERVAL` per interval). Each
drawing function takes an optional ``ax`` and returns ``(fig, ax)``, so several of them
can share one figure. Figures come from pyplot and show inline in a notebook;
``new_figure(managed=False)`` gives one pyplot does not track, which the widgets redraw in
place.
"""

from ..._optional import require as _require

_require("matplotlib", "plot", "geolab.viz.plot")  # a clear message when the extra is missing

from .curves import (
    draw_local_control,
    highlight_parameter_interval,
    plot_basis,
    plot_control_polygon,
    plot_curve,
    plot_local_control,
    update_local_control,
)
from .insertion import label_polygons, plot_insertion_detail
from .nurbs import (
    NURBS_CURVE_FORMULA,
    plot_knot_insertion,
    plot_nurbs_curve,
    plot_rational_basis,
    plot_weight_family,
    rational_label,
    weight_label,
)
from .pieces import (
    plot_basis_pieces,
    plot_counting,
    plot_indicator_basis,
    plot_untrimmed_curve,
    untrimmed_points,
)
from .style import (
    SAMPLES_PER_INTERVAL,
    STYLE,
    basis_label,
    color,
    legend_outside,
    new_figure,
    point_label,
    ring,
    sample_count,
    shade_interval,
    style_axes,
)
from .subdivision import plot_subdivision_levels, plot_subdivision_matrix, plot_subdivision_step
from .surfaces import limits3d, plot_control_net, plot_mesh3d, plot_parameter_grid

__all__ = [
    "STYLE",
    "new_figure",
    "style_axes",
    "basis_label",
    "point_label",
    "color",
    "shade_interval",
    "legend_outside",
    "sample_count",
    "ring",
    "plot_basis",
    "plot_control_polygon",
    "plot_curve",
    "highlight_parameter_interval",
    "plot_local_control",
    "draw_local_control",
    "update_local_control",
    # NURBS curves, knot insertion and surfaces (lessons 3-5)
    "weight_label",
    "rational_label",
    "plot_nurbs_curve",
    "plot_rational_basis",
    "plot_weight_family",
    "plot_knot_insertion",
    "plot_parameter_grid",
    "plot_control_net",
    "plot_mesh3d",
    "limits3d",
    # taking basis functions and curves apart (lessons 1 and 2)
    "plot_indicator_basis",
    "plot_basis_pieces",
    "plot_counting",
    "untrimmed_points",
    "plot_untrimmed_curve",
    # knot insertion in detail (lesson 4)
    "label_polygons",
    "plot_insertion_detail",
    # subdivision curves (lesson 6)
    "plot_subdivision_step",
    "plot_subdivision_levels",
    "plot_subdivision_matrix",
]
