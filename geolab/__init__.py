"""geolab: the geometric-modeling course's package.

The mathematics (numpy and scipy only) is re-exported here, flat, in the order of the lessons.
Figures, 3D scenes and widgets live in :mod:`geolab.viz.plot`, :mod:`geolab.viz.scene` and
:mod:`geolab.viz.widgets`, which ``import geolab`` does not load.

Conventions of the spline classes
---------------------------------
:class:`BSplineCurve`, :class:`NurbsCurve`, :class:`BSplineSurface` and :class:`NurbsSurface`
share one API: the two curves through the base :class:`geolab.splines._curve.Curve`, the two
tensor-product surfaces through the base :class:`geolab.splines._surface.Surface`; each NURBS
class adds its weights to its polynomial twin (all weights equal give the twin exactly).

* evaluation ``curve(u, derivative=r)`` and ``surface(u, v, derivative=(k, l))``: derivatives
  are a keyword of the call, never a method;
* shapes: a scalar parameter gives one point ``(d,)``; an array of any shape gives
  ``u.shape + (d,)`` on a curve and ``u.shape + v.shape + (d,)`` (the grid u × v) on a surface;
* ``.basis(u, derivative=r)`` (``.basis(u, v, derivative=(k, l))``) is the dense polynomial
  basis ``N[..., i] = N^(r)_{i,p}(u)``, shape ``u.shape + (n+1,)`` (a pair ``(Nu, Nv)`` on a
  surface), checked like the call; ``NurbsCurve.rational_basis`` is the rational one;
* ``homogeneous_points`` is the array ``(w P, w)`` on both NURBS classes, the inverse of
  ``from_homogeneous``; ``to_bspline()`` forgets the weights;
* read-only data (``P``, ``w``, ``p``, ``q``, ``knots``, ``knots_u``, ``domain``, ...) are
  documented properties; ``domain`` is ``(a, b)`` on a curve and the pair
  ``(domain_u, domain_v)`` on a surface. Every constructor copies what it is given: the
  caller's arrays are never kept or made read-only;
* ``with_points(P)`` means one thing everywhere: the same degree(s), knots and (NURBS)
  weights with new control points of the same count (the same (n+1, m+1) net), in any
  dimension d, given as points P (not homogeneous); only P is checked, and the knots and
  the tables built from them are shared, not copied or checked again. ``with_weights(w)``
  likewise, with new weights;
* sampling follows one rule: ``curve.sample(n)`` takes n points in all (as the plots count
  their ``n``), ``surface.sample(nu, nv)`` and ``surface.tessellate(nu, nv)`` an nu × nv grid;
  by default a fixed number per non-empty knot interval, plus one, in each direction:
  :data:`geolab.splines._curve.SAMPLES_PER_SEGMENT` = 60 per curve segment and
  :data:`geolab.splines._surface.SURFACE_SAMPLES_PER_INTERVAL` = 16 per interval of a surface (a grid grows with the product of its two counts);
* ``insert_knot`` and ``refine_knots`` accept exactly these four classes (``direction="u"``
  or ``"v"`` for a surface) and refuse anything else with a ``ValueError`` naming ``shape``;
* ``curve.normal(u)`` is the plane normal of a 2-D curve, ``curve.principal_normal(u)`` the
  principal normal in any dimension, ``surface.normal(u, v)`` the unit S_u × S_v;
* every degeneracy test (vanishing tangent, curvature, S_u × S_v) uses
  :data:`geolab.checks.DEGENERATE_RTOL` relative to the control points' size and the domain
  widths; parameters may stray past a domain end by ``DOMAIN_RTOL`` of its width (at least
  ``DOMAIN_ULPS`` units in the last place) and are otherwise refused, never extrapolated.
"""

from typing import TYPE_CHECKING

from . import checks, meshes, splines
from .checks import *  # noqa: F403
from .meshes import *  # noqa: F403
from .splines import *  # noqa: F403

__version__ = "0.1.0"

if not TYPE_CHECKING:  # computed: a type checker reads every public name of this module
    __all__ = list(dict.fromkeys([*checks.__all__, *splines.__all__, *meshes.__all__]))
