r"""What :class:`~geolab.BSplineCurve` and :class:`~geolab.NurbsCurve` share: one curve API.

Both are curves C(u) of degree p on knots u_0 … u_k, defined on the closed trimmed domain
[u_p, u_{k−p}]; they differ only in how a point is computed (a B-spline sum, or the
projection of a homogeneous B-spline). The base class :class:`Curve` holds everything else,
once, so the two cannot drift apart:

* read-only ``@property`` data: ``P``, ``p``, ``knots``, ``domain``, ``dimension``,
  ``n_segments``;
* evaluation ``curve(u, derivative=r)``: a scalar u gives one point, shape (d,); an array of
  any shape gives ``u.shape + (d,)``;
* ``curve.basis(u, derivative=r)``: the dense matrix of the polynomial basis functions
  N^(r)_{i,p}(u), shape ``u.shape + (n+1,)``, checked like the call;
* ``sample(n)``: n parameters in all spread evenly over the domain (as the plots count their
  ``n``; by default 60 per segment + 1), and the points there;
* ``segment(j)``, ``support_interval(i)``;
* ``tangent(u)``; ``normal(u)`` for a plane curve (the tangent turned by +90°) and
  ``principal_normal(u)`` in any dimension (the part of C'' orthogonal to C'), two
  different things kept under two names.

Degeneracy (a vanishing C', or C'' parallel to C') is decided by the one tolerance policy of
:func:`geolab.checks.degeneracy_tolerance`, relative to the control points' size and the
domain's width.
"""

from __future__ import annotations

from collections import namedtuple
from typing import TYPE_CHECKING

import numpy as np

from ..checks import as_index, as_int, as_parameters, degeneracy_tolerance
from .basis import basis_matrix, span_basis

if TYPE_CHECKING:
    from collections.abc import Callable

    from numpy.typing import ArrayLike, NDArray

    from .bspline_curve import BSplineCurve

__all__ = ["Curve", "Segment", "SAMPLES_PER_SEGMENT"]

#: Default number of samples per segment of :meth:`Curve.sample`.
SAMPLES_PER_SEGMENT = 60

Segment = namedtuple("Segment", ["interval", "indices"])
Segment.__doc__ = """A curve segment s_j: its parameter ``interval`` (a, b) and the ``indices`` of
the p+1 control points that shape it."""


class Curve:
    """The interface shared by B-spline and NURBS curves (not instantiated by itself).

    A subclass sets ``_P`` (the control points) and ``_spline`` (the
    :class:`~geolab.BSplineCurve` that owns the knots and the evaluation tables: the curve
    itself, or a NURBS curve's homogeneous B-spline), and implements ``_values(x, r)``: the
    r-th derivative at a checked 1-D float array ``x``, shape (N, d).
    """

    # what a subclass provides (declared for the type checker only)
    _P: NDArray[np.float64]
    _spline: BSplineCurve
    _values: Callable[[NDArray[np.float64], int], NDArray[np.float64]]

    # -- read-only data -------------------------------------------------------------------
    @property
    def P(self) -> NDArray[np.float64]:
        """(n+1, d) float array: the control points (read-only)."""
        return self._P

    @property
    def p(self) -> int:
        """int: the degree (the notes' "order p")."""
        return self._spline._p

    @property
    def knots(self) -> NDArray[np.float64]:
        """(k+1,) float array: the knots (read-only)."""
        return self._spline._knots

    @property
    def domain(self) -> tuple[float, float]:
        """(float, float): the closed trimmed domain (u_p, u_{k-p})."""
        return self._spline._domain

    @property
    def dimension(self) -> int:
        """int: the dimension d of the control points."""
        return self._P.shape[1]

    @property
    def n_segments(self) -> int:
        """int: the number of non-empty knot intervals in the domain (segments s_0, s_1, ...)."""
        return int(self._spline._knot_tables().spans.size)

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(n_points={self._P.shape[0]}, p={self.p}, "
            f"domain={self.domain})"
        )

    # -- structure ------------------------------------------------------------------------
    def segment(self, j: int) -> Segment:
        """The parameter interval of segment s_j and the indices of the p+1 points shaping it.

        Segment s_0 is the first non-empty knot interval of the domain. With the notes' cubic
        on 10 uniform intervals, s_0 is [3, 4] and is shaped by P_0 … P_3.

        Parameters
        ----------
        j : int
            ``0 <= j < n_segments``.

        Returns
        -------
        Segment(interval=(a, b), indices=(p+1,) int array)

        Examples
        --------
        >>> from geolab import BSplineCurve
        >>> BSplineCurve([[float(i), 0.0] for i in range(7)], 3).segment(0)
        Segment(interval=(3.0, 4.0), indices=array([0, 1, 2, 3]))
        """
        tables = self._spline._knot_tables()
        j = as_index(j, "j", tables.spans.size)
        interval = (float(tables.breaks[j]), float(tables.breaks[j + 1]))
        return Segment(interval, tables.windows[j].copy())

    def support_interval(self, i: int) -> tuple[float, float]:
        """Where moving P_i can change the curve: ``[u_i, u_{i+p+1}]`` clipped to the domain.

        N_{i,p} (and so the rational R_{i,p}) is zero outside ``[u_i, u_{i+p+1}]``, so C(u)
        there does not depend on P_i (nor on w_i).

        Parameters
        ----------
        i : int
            Index of the control point, ``0 <= i <= n``.

        Returns
        -------
        (a, b) : tuple of float

        Examples
        --------
        >>> from geolab import BSplineCurve
        >>> BSplineCurve([[float(i)] for i in range(7)], 3).support_interval(1)
        (3.0, 5.0)
        """
        i = as_index(i, "i", self._P.shape[0])
        t, p = self.knots, self.p
        lo, hi = self.domain
        return max(float(t[i]), lo), min(float(t[i + p + 1]), hi)

    # -- evaluation -----------------------------------------------------------------------
    def _check(self, u):
        """(checked parameters of u's shape, the same as a contiguous 1-D array)."""
        x = as_parameters(u, self.domain)
        return x, np.ascontiguousarray(x.ravel())

    def __call__(self, u: ArrayLike, derivative: int = 0) -> NDArray[np.float64]:
        r"""Evaluate C(u), or its ``derivative``-th derivative, on the trimmed domain.

        Parameters
        ----------
        u : float or array_like of any shape
            Parameters with ``domain[0] <= u <= domain[1]``; anything outside, or NaN, is a
            ``ValueError`` (no extrapolation).
        derivative : int, optional
            0 for the point, 1 for C'(u), 2 for C''(u), ...

        Returns
        -------
        C : float array of shape ``u.shape + (d,)``; (d,) for a scalar u.

        Examples
        --------
        >>> from geolab import BSplineCurve
        >>> line = BSplineCurve([[0.0], [1.0], [2.0]], p=1, knots=[0, 0, 1, 2, 2])
        >>> line([0.5, 1.5]), line(0.5, derivative=1)
        (array([[0.5],
               [1.5]]), array([1.]))
        """
        derivative = as_int(derivative, "derivative", minimum=0)
        x, flat = self._check(u)
        return self._values(flat, derivative).reshape(x.shape + (self.dimension,))

    def _derivatives(self, x, order):
        """[C, C', ..., C^(order)] at the checked 1-D parameters x, each of shape (N, d)."""
        return [self._values(x, r) for r in range(order + 1)]

    def basis(self, u: ArrayLike, derivative: int = 0) -> NDArray[np.float64]:
        """The polynomial B-spline basis at u: ``N[..., i] = N^(derivative)_{i,p}(u)``.

        Parameters
        ----------
        u : float or array_like of any shape
            Parameters on the closed trimmed domain, checked as by the call.
        derivative : int, optional

        Returns
        -------
        N : float array of shape ``u.shape + (n+1,)``
            Dense; each row has at most p+1 nonzero entries, and on the domain the rows of
            the values sum to one. (A NURBS curve's rational basis is ``rational_basis``.)

        Examples
        --------
        >>> from geolab import BSplineCurve
        >>> BSplineCurve([[0.0], [1.0], [2.0]], 1, [0, 0, 1, 2, 2]).basis([0.5, 2.0])
        array([[0.5, 0.5, 0. ],
               [0. , 0. , 1. ]])
        """
        derivative = as_int(derivative, "derivative", minimum=0)
        x, flat = self._check(u)
        N = basis_matrix(self.knots, self.p, flat, derivative)
        return N.reshape(x.shape + (N.shape[1],))

    def _basis(self, x, derivative=0):
        """Unchecked: (spans, B) with ``B[r, a] = N^(derivative)_{spans[a]-p+r,p}(x[a])``,
        shape (p+1, N), for a 1-D float array ``x`` already on the domain (the fast path of
        :func:`geolab.splines.basis.span_basis`)."""
        return span_basis(self.knots, self.p, x, derivative)

    def sample(self, n: int | None = None) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``n`` parameters evenly spread over the domain, both ends included, and the points there.

        ``n`` counts sample points in all, as the drawing functions of :mod:`geolab.viz.plot` count
        their ``n``; by default :data:`SAMPLES_PER_SEGMENT` per segment, plus one, so that a
        curve with more segments gets proportionally more samples.

        Returns
        -------
        u : (n,) float array
        C : (n, d) float array

        Examples
        --------
        >>> from geolab import BSplineCurve
        >>> u, C = BSplineCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]], 1).sample(5)
        >>> u.shape, C.shape
        ((5,), (5, 2))
        >>> BSplineCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]], 1).sample()[0].shape
        (121,)
        """
        if n is None:
            n = SAMPLES_PER_SEGMENT * max(self.n_segments, 1) + 1
        n = as_int(n, "n", minimum=2)
        u = np.linspace(*self.domain, n)
        return u, self(u)

    # -- differential geometry --------------------------------------------------------------
    def _width(self):
        a, b = self.domain
        return b - a

    def tangent(self, u: ArrayLike) -> NDArray[np.float64]:
        """The unit tangent C'(u) / |C'(u)|, of shape ``u.shape + (d,)``.

        A ``ValueError`` where C'(u) vanishes (below :func:`geolab.checks.degeneracy_tolerance`):
        the tangent is then undefined.

        Examples
        --------
        >>> from geolab import BSplineCurve
        >>> BSplineCurve([[0.0, 0.0], [2.0, 2.0]], 1, [0, 0, 1, 1]).tangent(0.5)
        array([0.70710678, 0.70710678])
        """
        x, flat = self._check(u)
        d1 = self._derivatives(flat, 1)[1]
        tol = degeneracy_tolerance(self._P, (self._width(),))
        T = _unit(d1, tol, "C'(u) vanishes, so the tangent is undefined")
        return T.reshape(x.shape + (self.dimension,))

    def normal(self, u: ArrayLike) -> NDArray[np.float64]:
        """The unit normal of a plane curve (d = 2): the unit tangent turned by +90°, (−T_y, T_x).

        Defined wherever the tangent is; it points to the left of the direction of travel. A
        space curve has no single normal: see :meth:`principal_normal`.

        Returns
        -------
        float array of shape ``u.shape + (2,)``

        Examples
        --------
        >>> from geolab import BSplineCurve
        >>> BSplineCurve([[0.0, 0.0], [1.0, 0.0]], 1, [0, 0, 1, 1]).normal(0.5) + 0.0
        array([0., 1.])
        """
        if self.dimension != 2:
            raise ValueError(
                f"normal is the normal of a plane curve (d=2), this curve has d={self.dimension}"
                f"; use principal_normal for a space curve"
            )
        T = self.tangent(u)
        return np.stack([-T[..., 1], T[..., 0]], axis=-1)

    def principal_normal(self, u: ArrayLike) -> NDArray[np.float64]:
        """The unit principal normal: the part of C''(u) orthogonal to C'(u), normalised.

        Defined in any dimension d >= 2 where the curve is not straight; a ``ValueError``
        where C'(u) vanishes or C''(u) is parallel to it (zero curvature). For a plane curve it
        is ±:meth:`normal`, pointing towards the centre of curvature.

        Returns
        -------
        float array of shape ``u.shape + (d,)``

        Examples
        --------
        >>> from geolab import nurbs_circle
        >>> nurbs_circle(2.0).principal_normal(0.0)
        array([-1.,  0.])
        """
        if self.dimension < 2:
            raise ValueError(f"principal_normal needs a curve with d >= 2, this one has d=1")
        x, flat = self._check(u)
        _, d1, d2 = self._derivatives(flat, 2)
        width = self._width()
        T = _unit(d1, degeneracy_tolerance(self._P, (width,)),
                  "C'(u) vanishes, so the principal normal is undefined")
        perp = d2 - np.sum(d2 * T, axis=1, keepdims=True) * T
        Nrm = _unit(perp, degeneracy_tolerance(self._P, (width, width)),
                    "the curvature vanishes, so the principal normal is undefined")
        return Nrm.reshape(x.shape + (self.dimension,))


def _frozen(array):
    """A read-only float copy of ``array``: never the caller's own array, never frozen in place.

    Every spline class keeps its data (points, weights, knots) this way.
    """
    out = np.array(array, dtype=float, copy=True)
    out.flags.writeable = False
    return out


def _unit(vectors, tol, why):
    """Rows of ``vectors`` normalised, or a ValueError naming u if one is at most ``tol`` long."""
    length = np.linalg.norm(vectors, axis=1, keepdims=True)
    if np.any(length <= tol):
        raise ValueError(f"u: {why} at some of the given parameters")
    return vectors / length
