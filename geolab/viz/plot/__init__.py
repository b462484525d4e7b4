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

from . import curves, insertion, nurbs, pieces, style, subdivision, surfaces
from .curves import *  # noqa: F403
from .insertion import *  # noqa: F403
from .nurbs import *  # noqa: F403
from .nurbs import NURBS_CURVE_FORMULA
from .pieces import *  # noqa: F403
from .style import *  # noqa: F403
from .style import SAMPLES_PER_INTERVAL
from .subdivision import *  # noqa: F403
from .surfaces import *  # noqa: F403

__all__ = [
    *style.__all__,  # the shared look
    *curves.__all__,  # basis functions, curves, local control (lessons 1 and 2)
    *nurbs.__all__,  # NURBS curves, knot insertion (lessons 3 and 4)
    *surfaces.__all__,  # the parameter grid, control nets and meshes (lesson 5)
    *pieces.__all__,  # taking basis functions and curves apart (lessons 1 and 2)
    *insertion.__all__,  # knot insertion in detail (lesson 4)
    *subdivision.__all__,  # subdivision curves (lesson 6)
]
