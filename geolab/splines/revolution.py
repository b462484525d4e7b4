r"""Surfaces of revolution: a NURBS profile swept around an axis, exactly.

Every point of the profile travels on a circle about the axis, and a circular arc is an exact
rational quadratic. Revolving through an angle θ uses ``n_arcs`` = 1, 2, 3 or 4 arcs of
Δ = θ / n_arcs ≤ 90° each; the arcs' control points sit at the angles 0, Δ/2, Δ, 3Δ/2, …, θ,
the on-arc ones at the point's distance r from the axis with weight 1 and the in-between
(corner) ones at distance r / cos(Δ/2) with weight cos(Δ/2) (The NURBS Book, section 8.5 and
algorithm A8.1). For a profile point X with weight w, its circle's control points are

.. math::

    X_j = a + f_j \big(\cos θ_j\, (X - a) + \sin θ_j\, (k × X)\big), \qquad w_j = w\, g_j,

where a is the foot of X on the axis, k the unit axis, and (f_j, g_j) = (1, 1) on the arc and
(1/cos(Δ/2), cos(Δ/2)) at the corners. The surface is S(u, v): u runs along the profile (its
knots and degree), v around the axis (degree 2, knots 0,0,0, 1/n_arcs (twice), …, 1,1,1).
Rotation is anticlockwise about the axis (right-handed), so S_u × S_v points away from the axis
where the profile runs in the −axis direction: :func:`nurbs_sphere`, :func:`nurbs_torus` and
:func:`nurbs_cylinder` are built so that their normals point outwards.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from ..checks import DOMAIN_RTOL, as_choice, as_float_array
from .bspline_curve import BSplineCurve
from .nurbs_curve import NurbsCurve, circle_table
from .nurbs_surface import NurbsSurface

__all__ = ["revolve", "nurbs_cylinder", "nurbs_sphere", "nurbs_torus"]

_AXES = {"x": np.array([1.0, 0, 0]), "y": np.array([0, 1.0, 0]), "z": np.array([0, 0, 1.0])}


def _arc_factors(angle):
    """Angles θ_j, radius factors f_j, weight factors g_j and knots of the arcs in v."""
    n_arcs = int(min(4, max(1, np.ceil(angle / (np.pi / 2) - 1e-9))))
    delta = angle / n_arcs
    theta = np.arange(2 * n_arcs + 1) * (delta / 2)
    f = np.ones(theta.size)
    g = np.ones(theta.size)
    f[1::2] = 1 / np.cos(delta / 2)
    g[1::2] = np.cos(delta / 2)
    inner = np.repeat(np.arange(1, n_arcs) / n_arcs, 2)
    knots = np.concatenate([[0, 0, 0], inner, [1, 1, 1]])
    return theta, f, g, knots


def _positive(value, name):
    x = float(as_float_array(value, name, ndim=0))
    if not x > 0:
        raise ValueError(f"{name} must be positive, got {x!r}")
    return x


def revolve(profile: NurbsCurve | BSplineCurve, axis: Literal["x", "y", "z"] = "z",
            angle: float = 2 * np.pi) -> NurbsSurface:
    """Revolve a profile curve about a coordinate axis into an exact NURBS surface.

    Parameters
    ----------
    profile : NurbsCurve or BSplineCurve
        In 3-D, or in 2-D as (x, z) coordinates of the x–z plane. The profile's degree,
        knots and weights become the surface's u direction.
    axis : {"x", "y", "z"}, optional
        The axis through the origin to revolve about.
    angle : float, optional
        The sweep in radians, 0 < angle <= 2π (a full turn by default).

    Returns
    -------
    NurbsSurface
        Net (n+1, 2 n_arcs + 1, 3), degrees (p, 2); u on the profile's domain, v on [0, 1]
        from the profile (v = 0) anticlockwise about the axis.

    Examples
    --------
    A cone from a line segment:

    >>> line = BSplineCurve([[1.0, 0.0], [0.0, 1.0]], 1, [0, 0, 1, 1])
    >>> cone = revolve(line)
    >>> cone.P.shape, cone.q
    ((2, 9, 3), 2)
    >>> S = cone(np.linspace(0, 1, 5), np.linspace(0, 1, 7))
    >>> bool(np.allclose(np.hypot(S[..., 0], S[..., 1]), 1 - S[..., 2]))
    True
    """
    if isinstance(profile, BSplineCurve):
        profile = NurbsCurve(profile.P, np.ones(len(profile.P)), profile.p, profile.knots)
    if not isinstance(profile, NurbsCurve):
        raise ValueError(
            f"profile must be a NurbsCurve or BSplineCurve, got {type(profile).__name__}"
        )
    if profile.dimension not in (2, 3):
        raise ValueError(
            f"profile must be a curve in 3-D or in the x-z plane (2-D), got d={profile.dimension}"
        )
    k = _AXES[as_choice(axis, "axis", tuple(_AXES))]
    angle = _positive(angle, "angle")
    if angle > 2 * np.pi * (1 + DOMAIN_RTOL):
        raise ValueError(f"angle must be at most 2π (a full turn), got {angle!r}")
    angle = min(angle, 2 * np.pi)
    X = profile.P
    if X.shape[1] == 2:
        X = np.column_stack([X[:, 0], np.zeros(len(X)), X[:, 1]])
    theta, f, g, knots_v = _arc_factors(angle)
    foot = (X @ k)[:, None] * k  # (n+1, 3) the feet on the axis
    radial = X - foot
    turned = np.cross(k, X)
    cos, sin = np.cos(theta), np.sin(theta)
    if angle == 2 * np.pi:  # close the circle exactly: the last column repeats the first
        cos[-1], sin[-1] = 1.0, 0.0
    net = (
        foot[:, None, :]
        + f[None, :, None]
        * (cos[None, :, None] * radial[:, None, :] + sin[None, :, None] * turned[:, None, :])
    )
    w = profile.w[:, None] * g[None, :]
    return NurbsSurface(net, w, profile.p, 2, profile.knots, knots_v)


def nurbs_cylinder(radius: float = 1.0, height: float = 1.0) -> NurbsSurface:
    """The exact (open) cylinder x² + y² = radius², 0 <= z <= height, normals outwards.

    The profile is the segment from (radius, 0, height) down to (radius, 0, 0), degree 1, so
    the surface has degrees (1, 2) and a 2 × 9 net. Its two rims are boundaries.

    Examples
    --------
    >>> S = nurbs_cylinder(2.0, 3.0)(np.linspace(0, 1, 4), np.linspace(0, 1, 50))
    >>> bool(np.abs(np.hypot(S[..., 0], S[..., 1]) - 2.0).max() < 1e-12)
    True
    """
    r = _positive(radius, "radius")
    h = _positive(height, "height")
    line = NurbsCurve([[r, 0, h], [r, 0, 0]], [1, 1], 1, [0, 0, 1, 1])
    return revolve(line, "z")


def nurbs_sphere(radius: float = 1.0) -> NurbsSurface:
    """The exact sphere of ``radius`` about the origin, normals outwards.

    The profile is the half circle from the north pole (0, 0, r) through (r, 0, 0) to the
    south pole, two rational quadratic quarter arcs (5 points, weights 1, √2/2, 1, √2/2, 1,
    knots 0,0,0,½,½,1,1,1); revolved it gives a 5 × 9 net with degrees (2, 2). The poles are
    the rows u = 0 and u = 1, where every v gives the same point.

    Examples
    --------
    >>> S = nurbs_sphere(2.0)(np.linspace(0, 1, 30), np.linspace(0, 1, 30))
    >>> bool(np.abs(np.linalg.norm(S, axis=-1) - 2.0).max() < 1e-12)
    True
    """
    r = _positive(radius, "radius")
    # the circle table's left half (points 2 .. 6, from (0, 1) down to (0, -1)) mirrored to
    # the right, read as (x, z): (0, 1), (1, 1), (1, 0), (1, -1), (0, -1)
    square, w, _ = circle_table()
    half2d = square[2:7] * [-1.0, 1.0]
    P = r * np.column_stack([half2d[:, 0], np.zeros(5), half2d[:, 1]])
    half = NurbsCurve(P, w[2:7], 2, [0, 0, 0, 0.5, 0.5, 1, 1, 1])
    return revolve(half, "z")


def nurbs_torus(R: float = 2.0, r: float = 0.5) -> NurbsSurface:
    """The exact ring torus (√(x²+y²) − R)² + z² = r², normals outwards.

    The profile is the 9-point circle of radius r about (R, 0, 0) in the x–z plane, traversed
    so that it runs downwards on its outer side; revolved it gives a 9 × 9 net with degrees
    (2, 2). Needs 0 < r < R.

    Examples
    --------
    >>> S = nurbs_torus(2.0, 0.5)(np.linspace(0, 1, 30), np.linspace(0, 1, 30))
    >>> rho = np.hypot(S[..., 0], S[..., 1])
    >>> bool(np.abs((rho - 2.0) ** 2 + S[..., 2] ** 2 - 0.25).max() < 1e-12)
    True
    """
    R = _positive(R, "R")
    r = _positive(r, "r")
    if not r < R:
        raise ValueError(f"r must be smaller than R for a ring torus, got r={r!r}, R={R!r}")
    square, w, knots = circle_table()
    P = np.column_stack([R + r * square[:, 0], np.zeros(9), -r * square[:, 1]])
    return revolve(NurbsCurve(P, w, 2, knots), "z")
