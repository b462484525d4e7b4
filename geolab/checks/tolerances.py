"""The named tolerances of geolab: one policy, relative to the size of the data.

Every test that compares floating-point numbers against zero or against each other uses one of
these constants, scaled by the data's own size (a domain's width, a mesh's bounding-box
diagonal), so that a shape and its scaled copy get the same answers.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Iterable

    from numpy.typing import ArrayLike

#: The names of the tolerance constants below (public in :mod:`geolab.checks` and :mod:`geolab`).
TOLERANCES = (
    "DOMAIN_RTOL",
    "DOMAIN_ULPS",
    "DEGENERATE_RTOL",
    "KNOT_RTOL",
    "WELD_RTOL",
    "MESH_RTOL",
)

__all__ = [*TOLERANCES, "degeneracy_tolerance", "mesh_scale"]

#: Relative tolerance (times the width of the domain) by which a parameter may stray past the
#: end of a domain and still be taken as lying on it; it absorbs round-off such as
#: ``np.linspace`` producing ``b + 1e-16``. Anything farther out is an error, never extrapolated.
DOMAIN_RTOL = 1e-12

#: ... and at least this many units in the last place of the domain's ends, so that knots far
#: from zero (time stamps such as 1.7e9) still accept the round-off of a parameter near an end.
DOMAIN_ULPS = 4

#: Relative tolerance of the degeneracy tests (a tangent, a principal normal, a surface normal
#: that vanishes). A product of r first derivatives of a curve or surface is taken as zero where
#: its length is at most ``DEGENERATE_RTOL * size**r / (h_1 ... h_r)``: ``size`` is the
#: bounding-box diagonal of the control points and h_k the width of the domain in the direction
#: of the k-th derivative, which is how such a product scales when the shape is scaled or
#: reparametrised. See :func:`degeneracy_tolerance`.
DEGENERATE_RTOL = 1e-10


def degeneracy_tolerance(points: ArrayLike, widths: Iterable[float]) -> float:
    """The length below which a product of derivatives counts as zero (``DEGENERATE_RTOL``).

    Parameters
    ----------
    points : (..., d) float array
        The control points (any leading shape).
    widths : sequence of float
        The domain widths of the derivatives multiplied: ``(b - a,)`` for a tangent C',
        ``(b - a, b - a)`` for C' x C'', ``(wu, wv)`` for S_u x S_v.

    Returns
    -------
    float

    Examples
    --------
    A tangent of a curve 3 units across on a domain of width 0.5 is zero below:

    >>> degeneracy_tolerance([[0.0, 0.0], [3.0, 0.0]], (0.5,))
    6e-10
    """
    pts = np.asarray(points, dtype=float)
    pts = pts.reshape(-1, pts.shape[-1])
    size = float(np.linalg.norm(np.ptp(pts, axis=0)))
    tol = DEGENERATE_RTOL
    for h in widths:
        tol = tol * size / float(h)
    return tol


#: Relative tolerance (times the bounding-box diagonal of a mesh) within which two vertices are
#: taken as the same point when a seam or a pole of a closed surface is welded.
WELD_RTOL = 1e-9

#: Relative tolerance (times the width of the domain) within which a knot to be inserted is
#: snapped onto an existing knot instead of creating a sliver interval of round-off width.
KNOT_RTOL = 1e-12


#: Relative tolerance (times the bounding-box diagonal of a mesh) for geometric tests on meshes:
#: a length, distance or area below ``MESH_RTOL * diagonal`` (``... * diagonal**2`` for an area)
#: counts as zero.
MESH_RTOL = 1e-12


def mesh_scale(V: ArrayLike) -> float:
    """The length of the bounding-box diagonal of V, the scale that mesh tolerances are relative to."""
    V = np.asarray(V, dtype=float)
    if V.size == 0:
        return 1.0
    diagonal = float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))
    return diagonal if diagonal > 0 else 1.0
