r"""Knot insertion (Boehm's algorithm) and knot refinement, for curves and surfaces.

Inserting a knot u into the knot vector of a degree-p spline adds one basis function and one
control point, and leaves the shape exactly where it was: the same piecewise polynomials, cut
once more. If u lies in the span [u_k, u_{k+1}), only the p points P_{k-p+1} … P_k are
replaced, each by a point on the control-polygon leg before it (The NURBS Book, eq. 5.15 and
algorithm A5.1; W. Boehm, "Inserting new knots into B-spline curves", CAD 12, 1980):

.. math::

    Q_i = \alpha_i P_i + (1 - \alpha_i) P_{i-1}, \qquad
    \alpha_i = \frac{u - u_i}{u_{i+p} - u_i}, \qquad i = k-p+1, \dots, k,

while Q_i = P_i for i ≤ k−p and Q_i = P_{i−1} for i ≥ k+1. For a rational (NURBS) shape the
rule is applied to the homogeneous points (w_i P_i, w_i), and for a surface (B-spline or NURBS)
to every row (or column) of the control net at once.

The rule needs nothing from the ends of the knot vector, so it is the same on clamped knots and
on the notes' unclamped uniform knots 0, 1, …, k; any u in the closed trimmed domain
[u_p, u_{k−p}] can be inserted, up to a total multiplicity of p.
"""

from __future__ import annotations

from collections import namedtuple
from typing import TYPE_CHECKING, Literal, TypeVar

import numpy as np

from ..checks import (
    DOMAIN_ULPS,
    KNOT_RTOL,
    as_choice,
    as_degree,
    as_float_array,
    as_int,
    as_knots,
    as_parameters,
    check_domain,
    check_knots_for_degree,
)
from .bspline_curve import BSplineCurve
from .bspline_surface import BSplineSurface
from .knots import find_spans, nonempty_span_range
from .nurbs_curve import NurbsCurve
from .nurbs_surface import NurbsSurface

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    #: What knot insertion takes and gives back: one of the four spline classes.
    Shape = TypeVar("Shape", BSplineCurve, NurbsCurve, BSplineSurface, NurbsSurface)

__all__ = ["insert_knot", "refine_knots", "insertion_coefficients", "InsertionStep"]

InsertionStep = namedtuple("InsertionStep", ["j", "alpha"])
InsertionStep.__doc__ = """One Boehm step: the span ``j`` with u_j <= u < u_{j+1} and the ``alpha``
(p,) of α_i for i = j-p+1 .. j, so that Q_i = α_i P_i + (1 - α_i) P_{i-1} there. (The span is
``j``, the course's interval index; ``k`` is the number of intervals.)"""


def _prepare(knots, p, u, name="u"):
    """Snap u onto a nearby knot, find its span k and its current multiplicity s."""
    a, b = check_domain(knots, p)
    x = float(as_parameters(u, (a, b), name))
    # (at least a few units in the last place, for knots far from zero such as time stamps)
    tol = max(KNOT_RTOL * (b - a), DOMAIN_ULPS * float(np.spacing(max(abs(a), abs(b)))))
    near = np.abs(knots - x) <= tol
    if np.any(near):
        x = float(knots[np.flatnonzero(near)[0]])
    m = knots.size - 1
    lo, hi = nonempty_span_range(knots, p, m - p)
    k = int(find_spans(knots, np.array([x]), lo, hi)[0])
    s = int(np.count_nonzero(knots == x))
    return x, k, s


def _check_degree(p, name, degree_name="p"):
    """Degree 0 has no interior knot insertion: a knot may appear at most p = 0 times inside."""
    if p == 0:
        raise ValueError(
            f"{name} has degree {degree_name}=0, and degree 0 has no interior knot insertion: an "
            f"interior knot may have multiplicity at most {degree_name} = 0 (a piecewise "
            f"constant is already cut at every knot it has)"
        )


def _check_multiplicity(x, s, times, p, degree_name="p", name="u"):
    if s + times > p:
        raise ValueError(
            f"{name} = {x!r} already has multiplicity {s} in the knots; inserting it {times} more "
            f"time(s) would exceed the degree {degree_name} = {p} (the largest multiplicity "
            f"allowed here)"
        )


def _alphas(knots, p, x, k):
    i = np.arange(k - p + 1, k + 1)
    return (x - knots[i]) / (knots[i + p] - knots[i])


def _insert_array(knots, p, Pw, u, times, degree_name="p", name="u"):
    """Insert u ``times`` times into (knots, Pw); Pw has the control points along axis 0."""
    x, k, s = _prepare(knots, p, u, name)
    _check_multiplicity(x, s, times, p, degree_name, name)
    for step in range(times):
        if step:  # the span of x in the grown knot vector
            x, k, _ = _prepare(knots, p, x)
        alpha = _alphas(knots, p, x, k)
        alpha = alpha.reshape((p,) + (1,) * (Pw.ndim - 1))
        Q = np.empty((Pw.shape[0] + 1,) + Pw.shape[1:])
        Q[: k - p + 1] = Pw[: k - p + 1]
        Q[k + 1 :] = Pw[k:]
        Q[k - p + 1 : k + 1] = alpha * Pw[k - p + 1 : k + 1] + (1 - alpha) * Pw[k - p : k]
        Pw = Q
        knots = np.insert(knots, k + 1, x)
    return knots, Pw


def insertion_coefficients(knots: ArrayLike, p: int, u: float) -> InsertionStep:
    r"""The span k and the coefficients α_i of one Boehm insertion of u.

    Parameters
    ----------
    knots : (k+1,) array_like
        Non-decreasing knots, clamped or not.
    p : int
        Degree.
    u : float
        The knot to insert, in the closed trimmed domain [u_p, u_{k-p}], with multiplicity
        below p so far.

    Returns
    -------
    InsertionStep(j, alpha)
        ``j`` is the span with u_j <= u < u_{j+1} (the last span of the domain if u is its right
        end); ``alpha`` has shape (p,), ``alpha[r]`` = α_i for i = j-p+1+r, with
        α_i = (u - u_i) / (u_{i+p} - u_i).

    Examples
    --------
    The notes' cubic on uniform knots 0..10, a knot at u = 5.5:

    >>> step = insertion_coefficients(range(11), 3, 5.5)
    >>> step.j, step.alpha.tolist()
    (5, [0.8333333333333334, 0.5, 0.16666666666666666])
    """
    p = as_degree(p)
    t = as_knots(knots)
    check_knots_for_degree(t, p)
    _check_degree(p, "p")
    u = as_float_array(u, "u", ndim=0, finite=False)
    x, k, s = _prepare(t, p, u)
    _check_multiplicity(x, s, 1, p)
    return InsertionStep(k, _alphas(t, p, x, k))


#: The shapes knot insertion accepts, and whether each is rational (its homogeneous points
#: (w P, w) are refined) or polynomial (its points P are).
_CURVES = {BSplineCurve: False, NurbsCurve: True}
_SURFACES = {BSplineSurface: False, NurbsSurface: True}


def _direction_of(shape, direction):
    """Check ``shape``'s class and ``direction``: None for curves, "u"/"v" for surfaces."""
    kind = type(shape)
    if kind in _CURVES:
        if direction is not None:
            raise ValueError(f"direction applies only to surfaces; got {direction!r} for a curve")
        return None
    if kind in _SURFACES:
        if direction is None:
            raise ValueError('direction must be given for a surface: "u" or "v"')
        return as_choice(direction, "direction", ("u", "v"))
    raise ValueError(
        "shape must be a BSplineCurve, NurbsCurve, BSplineSurface or NurbsSurface, got "
        f"{kind.__name__}"
    )


def _apply(shape, direction, inserts):
    """Run ``inserts(knots, p, Pw, degree_name) -> (knots, Pw)`` and rebuild the shape.

    ``shape`` and ``direction`` were checked by :func:`_direction_of`.
    """
    kind = type(shape)
    if kind in _CURVES:
        _check_degree(shape.p, "shape")
        if _CURVES[kind]:
            t, Q = inserts(shape.knots, shape.p, shape.homogeneous_points, "p")
            return NurbsCurve.from_homogeneous(Q, shape.p, t)
        t, Q = inserts(shape.knots, shape.p, shape.P, "p")
        return BSplineCurve(Q, shape.p, t)
    rational = _SURFACES[kind]
    net = shape.homogeneous_points if rational else shape.P  # (n+1, m+1, e)
    if direction == "u":
        _check_degree(shape.p, "shape")
        t, Q = inserts(shape.knots_u, shape.p, net, "p")
        knots_u, knots_v = t, shape.knots_v
    else:
        _check_degree(shape.q, "shape", "q")
        t, Q = inserts(shape.knots_v, shape.q, np.swapaxes(net, 0, 1), "q")
        Q = np.swapaxes(Q, 0, 1)
        knots_u, knots_v = shape.knots_u, t
    if rational:
        return NurbsSurface.from_homogeneous(Q, shape.p, shape.q, knots_u, knots_v)
    return BSplineSurface(Q, shape.p, shape.q, knots_u, knots_v)


def insert_knot(shape: Shape, u: float, times: int = 1,
                direction: Literal["u", "v"] | None = None) -> Shape:
    """Insert the knot u ``times`` times (Boehm); the shape stays exactly the same.

    Parameters
    ----------
    shape : BSplineCurve, NurbsCurve, BSplineSurface or NurbsSurface
        Exactly one of these classes; anything else is a ``ValueError`` naming ``shape``.
    u : float
        The new knot, in the closed trimmed domain (of the ``direction`` for a surface).
    times : int, optional
        How often to insert it; its multiplicity afterwards may be at most p (q in v).
    direction : {"u", "v"}, optional
        Required for a surface, not allowed for a curve.

    Returns
    -------
    A new object of the same type with ``times`` more control points (rows of the net in u,
    columns in v) and u added to the knots.

    Examples
    --------
    >>> curve = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], p=3)
    >>> finer = insert_knot(curve, 3.5)
    >>> finer.knots.tolist()
    [0.0, 1.0, 2.0, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0]
    >>> bool(np.abs(finer([3.2, 3.7]) - curve([3.2, 3.7])).max() < 1e-14)
    True
    """
    direction = _direction_of(shape, direction)
    times = as_int(times, "times", minimum=1)
    x = as_float_array(u, "u", ndim=0, finite=False)
    return _apply(shape, direction, lambda t, p, Pw, name: _insert_array(t, p, Pw, x, times, name))


def refine_knots(shape: Shape, new_knots: ArrayLike,
                 direction: Literal["u", "v"] | None = None) -> Shape:
    """Insert many knots at once (knot refinement), by repeated Boehm insertion.

    Parameters
    ----------
    shape : BSplineCurve, NurbsCurve, BSplineSurface or NurbsSurface
        Exactly one of these classes; anything else is a ``ValueError`` naming ``shape``.
    new_knots : (r,) array_like
        Knots to insert, each in the closed trimmed domain, in any order and possibly repeated;
        no knot may end up with a multiplicity above p (q in v).
    direction : {"u", "v"}, optional
        Required for a surface, not allowed for a curve.

    Returns
    -------
    A new object of the same type with r more control points in that direction.

    Examples
    --------
    >>> curve = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], p=3)
    >>> len(refine_knots(curve, [3.25, 3.5, 3.75]).P)
    7
    """
    direction = _direction_of(shape, direction)
    x = as_float_array(new_knots, "new_knots", ndim=1, finite=False)

    def inserts(t, p, Pw, name):
        a, b = check_domain(t, p)
        as_parameters(x, (a, b), name="new_knots")
        # every multiplicity first, so the error names the whole request, not one step of it
        snapped = np.array([_prepare(t, p, value, "new_knots")[0] for value in x])
        values, counts = np.unique(snapped, return_counts=True)
        for value, count in zip(values, counts):
            s = int(np.count_nonzero(t == value))
            if s + count > p:
                raise ValueError(
                    f"new_knots holds {value!r} {count} time(s) and the knots already "
                    f"{s} time(s): its multiplicity {s + count} would exceed the degree "
                    f"{name} = {p} (the largest multiplicity allowed here)"
                )
        for value in np.sort(x):
            t, Pw = _insert_array(t, p, Pw, value, 1, name, "new_knots")
        return t, Pw

    return _apply(shape, direction, inserts)
