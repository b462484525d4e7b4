"""geolab: the geometric-modeling course's package.

The mathematics (numpy and scipy only) is re-exported here, flat, in the order of the lessons.
Figures, 3D scenes and widgets live in :mod:`geolab.viz.plot`, :mod:`geolab.viz.scene` and
:mod:`geolab.viz.widgets`, which ``import geolab`` does not load.

Conventions of the spline classes
---------------------------------
:class:`BSplineCurve`, :class:`NurbsCurve` and :class:`NurbsSurface` share one API (the two
curves through :class:`geolab.splines._curve.Curve`):

* evaluation ``curve(u, derivative=r)`` and ``surface(u, v, derivative=(k, l))``: derivatives
  are a keyword of the call, never a method;
* shapes: a scalar parameter gives one point ``(d,)``; an array of any shape gives
  ``u.shape + (d,)`` on a curve and ``u.shape + v.shape + (d,)`` (the grid u × v) on a surface;
* ``.basis(u, derivative=r)`` (``.basis(u, v, derivative=(k, l))``) is the dense polynomial
  basis ``N[..., i] = N^(r)_{i,p}(u)``, shape ``u.shape + (n+1,)`` (a pair ``(Nu, Nv)`` on a
  surface), checked like the call; ``NurbsCurve.rational_basis`` is the rational one;
* ``homogeneous_points`` is the array ``(w P, w)`` on both NURBS classes, the inverse of
  ``from_homogeneous``;
* read-only data (``P``, ``w``, ``p``, ``q``, ``knots``, ``domain``, ...) are documented
  properties; ``with_points`` / ``with_weights`` keep degree and knots and share the
  knot-only tables;
* ``curve.sample(n)`` takes n sample points in all (default 60 per segment + 1), as the plots
  count their ``n``;
  ``surface.sample(nu, nv)`` and ``tessellate(nu, nv)`` take an nu × nv grid;
* ``curve.normal(u)`` is the plane normal of a 2-D curve, ``curve.principal_normal(u)`` the
  principal normal in any dimension, ``surface.normal(u, v)`` the unit S_u × S_v;
* every degeneracy test (vanishing tangent, curvature, S_u × S_v) uses
  :data:`geolab.checks.DEGENERATE_RTOL` relative to the control points' size and the domain
  widths; parameters may stray past a domain end by ``DOMAIN_RTOL`` of its width (at least
  ``DOMAIN_ULPS`` units in the last place) and are otherwise refused, never extrapolated.
"""

from . import checks, meshes, splines
from .checks import *  # noqa: F403
from .meshes import *  # noqa: F403
from .splines import *  # noqa: F403

__version__ = "0.1.0"

__all__ = list(dict.fromkeys([*checks.__all__, *splines.__all__, *meshes.__all__]))
