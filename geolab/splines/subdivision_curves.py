r"""Subdivision curves: split every edge of a control polygon, move the points, repeat.

One step turns a polygon P_0 … P_n (points as rows, shape (n+1, d)) into a finer polygon by a
fixed linear rule, ``P1 = S @ P`` with a sparse matrix S. Every new point is an affine
combination of a few neighbouring old points (each row of S sums to 1), so the rule commutes
with affine maps. Three rules are offered; i runs over the old points, indices are taken modulo
n+1 on a closed polygon.

``"chaikin"``: corner cutting (Chaikin 1974). Each edge P_i P_{i+1} is replaced by the two
points at a quarter and three quarters of its length,

.. math:: Q_{2i} = \tfrac34 P_i + \tfrac14 P_{i+1}, \qquad
          Q_{2i+1} = \tfrac14 P_i + \tfrac34 P_{i+1},

and the old points are dropped. This is midpoint knot insertion for the uniform quadratic
B-spline of the polygon (Riesenfeld 1975), so the polygons converge to that curve.

``"cubic"``: the uniform cubic B-spline rule (Lane and Riesenfeld 1980). A new *edge point*
goes to the middle of each edge and every old point moves to a *vertex point*,

.. math:: E_i = \tfrac12 P_i + \tfrac12 P_{i+1}, \qquad
          V_i = \tfrac18 P_{i-1} + \tfrac68 P_i + \tfrac18 P_{i+1},

in the order V_0, E_0, V_1, E_1, …; the polygons converge to the uniform cubic B-spline.

``"four_point"``: the interpolating scheme of Dyn, Levin and Gregory (1987). Old points are kept
and a new point is put on each edge by the cubic through the four nearest points,

.. math:: Q_{2i} = P_i, \qquad
          Q_{2i+1} = -\tfrac{1}{16} P_{i-1} + \tfrac{9}{16} P_i + \tfrac{9}{16} P_{i+1}
                     - \tfrac{1}{16} P_{i+2}.

Its limit passes through every control point, is C¹ but not C², and is no B-spline: the
weights are not all positive and every polygon's points stay on the limit curve.

Open polygons
-------------
On an open polygon the end points are kept by all three schemes, as modelling tools do:

- ``"chaikin"`` (needs 3 points or more): the first and the last edge get only their midpoint,
  the inner edges the two points above; the result is
  ``P_0, (P_0+P_1)/2, 3/4 P_1 + 1/4 P_2, 1/4 P_1 + 3/4 P_2, …, (P_{n-1}+P_n)/2, P_n``,
  2n points. This is midpoint knot insertion for the *clamped* quadratic B-spline on the knots
  0, 0, 0, 1, 2, …, n−1, n−1, n−1, which the polygons converge to over its whole domain
  [0, n−1]; on [1, n−2], all segments but the first and last, it is the uniform quadratic
  B-spline of P.
- ``"cubic"`` (needs 2 points or more): V_0 = P_0 and V_n = P_n are kept, the first and last
  edge points are midpoints like all the others, and the inner vertices follow the rule above:
  2n+1 points. This is the uniform rule applied to the polygon extended by the reflected points
  P_{-1} = 2P_0 − P_1 and P_{n+1} = 2P_n − P_{n−1} (the extension is carried over exactly from
  one level to the next), so the limit is the uniform cubic B-spline of
  P_{-1}, P_0, …, P_n, P_{n+1} over its whole trimmed domain: it starts at P_0, ends at P_n,
  and on its n−2 middle segments it is the uniform cubic B-spline of P itself.
- ``"four_point"`` (needs 3 points or more): the first and the last new point come from the
  parabola through the three end points, Q_1 = 3/8 P_0 + 6/8 P_1 − 1/8 P_2 and
  Q_{2n−1} = −1/8 P_{n−2} + 6/8 P_{n−1} + 3/8 P_n (the 3-point rule, exact for
  quadratics); the other edges use the four-point rule; 2n+1 points.

A closed polygon needs 3 points for ``"chaikin"`` and ``"cubic"`` and 4 for ``"four_point"``
(its stencil spans four different points); it doubles its number of points at every step.

References
----------
G. Chaikin, An algorithm for high-speed curve generation, Computer Graphics and Image
Processing 3 (1974) 346–349. R. F. Riesenfeld, On Chaikin's algorithm, CGIP 4 (1975) 304–310.
J. M. Lane, R. F. Riesenfeld, A theoretical development for the computer generation and display
of piecewise polynomial surfaces, IEEE PAMI 2 (1980) 35–46. N. Dyn, D. Levin, J. A. Gregory,
A 4-point interpolatory subdivision scheme for curve design, CAGD 4 (1987) 257–268.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

import numpy as np

from ..checks import (
    as_bool,
    as_choice,
    as_int,
    as_points,
    check_enough_polygon_points,
)
from .bspline_curve import BSplineCurve

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray
    from scipy.sparse import csr_matrix

    #: The names of :data:`CURVE_SCHEMES`.
    CurveScheme = Literal["chaikin", "cubic", "four_point"]

__all__ = [
    "CURVE_SCHEMES",
    "MAX_CURVE_POINTS",
    "subdivide_curve",
    "curve_subdivision_matrix",
    "subdivided_point_count",
    "subdivision_limit_curve",
    "subdivision_parameters",
]

#: The schemes, in the order of the lesson.
CURVE_SCHEMES = ("chaikin", "cubic", "four_point")

#: The fewest points each scheme accepts, as {scheme: (closed, open)}.
_MIN_POINTS = {"chaikin": (3, 3), "cubic": (3, 2), "four_point": (4, 3)}

#: The most points ``subdivide_curve`` will make: a request beyond it (too many ``steps``) is
#: refused before any work instead of exhausting the memory.
MAX_CURVE_POINTS = 10_000_000

# The stencils as (column offset from the row's base point, weight); every weight is a dyadic
# rational, so the float entries of S are exact.
_CHAIKIN_NEAR = ((0, 0.75), (1, 0.25))
_CHAIKIN_FAR = ((0, 0.25), (1, 0.75))
_MIDPOINT = ((0, 0.5), (1, 0.5))
_CUBIC_VERTEX = ((-1, 0.125), (0, 0.75), (1, 0.125))
_KEEP = ((0, 1.0),)
_FOUR_POINT = ((-1, -0.0625), (0, 0.5625), (1, 0.5625), (2, -0.0625))
_THREE_POINT_FIRST = ((0, 0.375), (1, 0.75), (2, -0.125))
_THREE_POINT_LAST = ((-1, -0.125), (0, 0.75), (1, 0.375))


def _check_scheme(scheme, n_points, closed, name):
    scheme = as_choice(scheme, "scheme", CURVE_SCHEMES)
    closed = as_bool(closed, "closed")
    need_closed, need_open = _MIN_POINTS[scheme]
    kind = "a closed" if closed else "an open"
    check_enough_polygon_points(
        n_points, need_closed if closed else need_open,
        f"{kind} polygon under the {scheme!r} scheme (closed: at least {need_closed}, "
        f"open: at least {need_open})", name=name)
    return scheme, closed


def subdivided_point_count(n_points: int, scheme: CurveScheme, steps: int = 1,
                           closed: bool = True) -> int:
    """How many points ``steps`` steps of ``scheme`` make from ``n_points`` points.

    Closed: ``n_points * 2**steps``. Open, with n = n_points − 1 edges: ``"chaikin"`` gives
    2n points per step, ``"cubic"`` and ``"four_point"`` 2n + 1.

    Examples
    --------
    >>> subdivided_point_count(5, "cubic", steps=3)
    40
    >>> subdivided_point_count(5, "chaikin", steps=1, closed=False)
    8
    """
    n_points = as_int(n_points, "n_points", minimum=0)
    scheme, closed = _check_scheme(scheme, n_points, closed, "n_points")
    steps = as_int(steps, "steps", minimum=0)
    if closed:
        return n_points << steps
    edges = n_points - 1
    if scheme == "chaikin":  # 2n points: n - 1 knot intervals become twice as many
        return ((edges - 1) << steps) + 2
    return (edges << steps) + 1


def _stencil(rows, base, stencil):
    """(rows, cols, weights) of one stencil applied at the rows ``rows`` around ``base``."""
    offsets = np.array([o for o, _ in stencil], dtype=np.int64)
    weights = np.array([w for _, w in stencil])
    r = np.repeat(rows, offsets.size)
    c = (base[:, None] + offsets[None, :]).ravel()
    v = np.tile(weights, rows.size)
    return r, c, v


def curve_subdivision_matrix(n_points: int, scheme: CurveScheme,
                             closed: bool = True) -> csr_matrix:
    """The sparse matrix S of one subdivision step: ``P1 = S @ P``.

    Parameters
    ----------
    n_points : int
        Number of points n+1 of the polygon.
    scheme : {"chaikin", "cubic", "four_point"}
    closed : bool
        Whether P_n is joined back to P_0 (the rules at open ends are in the module docstring).

    Returns
    -------
    S : scipy.sparse.csr_matrix, shape (n_new, n_points)
        Row r holds the weights of the old points in new point r; every row sums to 1.
        ``n_new`` is :func:`subdivided_point_count` ``(n_points, scheme, 1, closed)``.

    Examples
    --------
    >>> S = curve_subdivision_matrix(4, "cubic")
    >>> S.shape
    (8, 4)
    >>> (8 * S.toarray()[:2]).tolist()
    [[6.0, 1.0, 0.0, 1.0], [4.0, 4.0, 0.0, 0.0]]
    """
    n_points = as_int(n_points, "n_points", minimum=0)
    scheme, closed = _check_scheme(scheme, n_points, closed, "n_points")
    n_new = subdivided_point_count(n_points, scheme, 1, closed)
    i = np.arange(n_points if closed else n_points - 1, dtype=np.int64)  # edge i: P_i P_{i+1}
    parts = []
    if closed:
        even, odd = {
            "chaikin": (_CHAIKIN_NEAR, _CHAIKIN_FAR),
            "cubic": (_CUBIC_VERTEX, _MIDPOINT),
            "four_point": (_KEEP, _FOUR_POINT),
        }[scheme]
        parts += [_stencil(2 * i, i, even), _stencil(2 * i + 1, i, odd)]
    else:
        n = n_points - 1
        first, last = np.array([0]), np.array([n])
        if scheme == "chaikin":
            inner = i[1:-1]
            parts += [
                _stencil(np.array([0]), first, _KEEP),
                _stencil(np.array([1]), first, _MIDPOINT),
                _stencil(2 * inner, inner, _CHAIKIN_NEAR),
                _stencil(2 * inner + 1, inner, _CHAIKIN_FAR),
                _stencil(np.array([2 * n - 2]), last - 1, _MIDPOINT),
                _stencil(np.array([2 * n - 1]), last, _KEEP),
            ]
        elif scheme == "cubic":
            inner = np.arange(1, n, dtype=np.int64)
            parts += [
                _stencil(np.array([0, 2 * n]), np.array([0, n]), _KEEP),
                _stencil(2 * inner, inner, _CUBIC_VERTEX),
                _stencil(2 * i + 1, i, _MIDPOINT),
            ]
        else:
            old = np.arange(n_points, dtype=np.int64)
            inner = i[1:-1]
            parts += [
                _stencil(2 * old, old, _KEEP),
                _stencil(np.array([1]), first, _THREE_POINT_FIRST),
                _stencil(2 * inner + 1, inner, _FOUR_POINT),
                _stencil(np.array([2 * n - 1]), last - 1, _THREE_POINT_LAST),
            ]
    rows, cols, vals = (np.concatenate(a) for a in zip(*parts))
    if closed:
        cols %= n_points
    import scipy.sparse as sp

    S = sp.csr_matrix((vals, (rows, cols)), shape=(n_new, n_points))
    S.sum_duplicates()
    return S


def subdivide_curve(P: ArrayLike, scheme: CurveScheme, steps: int = 1,
                    closed: bool = True) -> NDArray[np.float64]:
    """Subdivide the polygon P ``steps`` times by ``scheme``.

    Parameters
    ----------
    P : (n+1, d) array_like
        The control polygon P_0 … P_n, points as rows, any dimension d >= 1.
    scheme : {"chaikin", "cubic", "four_point"}
        Corner cutting (limit: quadratic B-spline), the cubic B-spline rule, or the
        interpolating four-point rule; the stencils and the rules at open ends are in the
        module docstring.
    steps : int
        How many times to subdivide (0 gives a copy of P).
    closed : bool
        Whether P_n is joined back to P_0.

    Returns
    -------
    (m, d) ndarray
        The points after ``steps`` steps, ``S_steps @ … @ S_1 @ P`` with the matrices of
        :func:`curve_subdivision_matrix`; m is :func:`subdivided_point_count`.

    Raises
    ------
    ValueError
        For an unknown scheme, too few points for the scheme, ``steps`` that is not a
        non-negative integer (or would make more than :data:`MAX_CURVE_POINTS` points), and P
        that is not a finite 2-D array.

    Examples
    --------
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> subdivide_curve(square, "chaikin")[:2].tolist()
    [[0.25, 0.0], [0.75, 0.0]]
    >>> subdivide_curve(square, "four_point", steps=2).shape
    (16, 2)
    """
    pts = as_points(P)
    scheme, closed = _check_scheme(scheme, pts.shape[0], closed, "P")
    steps = as_int(steps, "steps", minimum=0)
    total = subdivided_point_count(pts.shape[0], scheme, steps, closed)
    if total > MAX_CURVE_POINTS:
        raise ValueError(f"steps={steps} would make {total} points from {pts.shape[0]}, more "
                         f"than MAX_CURVE_POINTS = {MAX_CURVE_POINTS}")
    for _ in range(steps):
        pts = curve_subdivision_matrix(pts.shape[0], scheme, closed) @ pts
    return pts.copy() if steps == 0 else pts


def _bspline_scheme(scheme):
    scheme = as_choice(scheme, "scheme", CURVE_SCHEMES)
    if scheme == "four_point":
        raise ValueError("scheme 'four_point' interpolates its points and converges to no "
                         "B-spline: use 'chaikin' or 'cubic'")
    return scheme


def subdivision_limit_curve(P: ArrayLike, scheme: CurveScheme,
                            closed: bool = True) -> BSplineCurve:
    """The B-spline that ``scheme``'s polygons converge to, as a :class:`BSplineCurve`.

    Closed: the uniform B-spline of degree 2 (``"chaikin"``) or 3 (``"cubic"``) of the points
    repeated around, ``P_0 … P_n, P_0, P_1`` for chaikin and ``P_n, P_0 … P_n, P_0, P_1`` for
    cubic, on the default uniform knots: its trimmed domain is one full turn. Open chaikin: the
    clamped quadratic B-spline of P on the knots 0, 0, 0, 1, …, n−1, n−1, n−1. Open cubic:
    the uniform cubic B-spline of P_{-1} = 2P_0 − P_1, P_0 … P_n, P_{n+1} = 2P_n − P_{n−1}.
    The four-point scheme has no such curve (a ValueError).

    Examples
    --------
    >>> curve = subdivision_limit_curve([[0, 0], [1, 0], [1, 1], [0, 1]], "cubic")
    >>> curve.domain
    (3.0, 7.0)
    >>> curve(3.0).tolist()   # the limit of the vertex point of P_0
    [0.16666666666666666, 0.16666666666666666]
    """
    scheme = _bspline_scheme(scheme)
    pts = as_points(P)
    scheme, closed = _check_scheme(scheme, pts.shape[0], closed, "P")
    n = pts.shape[0] - 1
    if closed:
        if scheme == "chaikin":
            return BSplineCurve(pts[np.arange(n + 3) % (n + 1)], 2)
        return BSplineCurve(pts[(np.arange(n + 4) - 1) % (n + 1)], 3)
    if scheme == "chaikin":
        knots = np.concatenate([[0.0, 0.0], np.arange(n, dtype=float), [n - 1.0, n - 1.0]])
        return BSplineCurve(pts, 2, knots)
    extended = np.vstack([2 * pts[0] - pts[1], pts, 2 * pts[-1] - pts[-2]])
    return BSplineCurve(extended, 3)


def subdivision_parameters(n_points: int, scheme: CurveScheme, steps: int = 1,
                           closed: bool = True) -> NDArray[np.float64]:
    """Where the points after ``steps`` steps sit on :func:`subdivision_limit_curve`.

    The points after k steps are the control points of the same B-spline on knots refined k
    times at their midpoints; each belongs to the parameter of its Greville abscissa (the mean
    of the p knots inside its basis function's support), and converges to the curve's point
    there. On a closed polygon the parameters are taken into the domain [a, b), one turn.

    Returns
    -------
    (m,) ndarray
        One parameter per point, in the order of :func:`subdivide_curve`'s output.

    Examples
    --------
    >>> subdivision_parameters(4, "cubic", steps=1).tolist()
    [3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5]
    >>> subdivision_parameters(4, "chaikin", steps=0).tolist()
    [5.5, 2.5, 3.5, 4.5]
    """
    scheme = _bspline_scheme(scheme)
    n_points = as_int(n_points, "n_points", minimum=0)
    m = subdivided_point_count(n_points, scheme, steps, closed)
    h = 0.5 ** as_int(steps, "steps", minimum=0)
    n = n_points - 1
    if closed:
        first = 2.0 - h / 2 if scheme == "chaikin" else 3.0
        a = 2.0 if scheme == "chaikin" else 3.0
        return a + np.mod(first + h * np.arange(m) - a, n_points)
    if scheme == "chaikin":
        inner = np.arange(m - 1) * h  # the refined clamped knots 0, h, 2h, ..., n-1
        t = np.concatenate([[0.0, 0.0], inner, [n - 1.0, n - 1.0]])
        return (t[1:-2] + t[2:-1]) / 2
    return 3.0 + h * np.arange(m)
