r"""NURBS curves: rational B-splines, C(u) = Σ_i w_i N_{i,p}(u) P_i / Σ_k w_k N_{k,p}(u).

Each control point P_i carries a weight w_i > 0. Raising w_i pulls the curve towards P_i,
lowering it releases the curve; equal weights cancel out and give the plain B-spline curve.
Weights make conics exact: :func:`nurbs_circle` is a true circle, not an approximation.

Evaluation works in homogeneous coordinates (The NURBS Book, sections 4.2 and 4.3): the
weighted points P^w_i = (w_i P_i, w_i) form an ordinary, polynomial B-spline curve
A(u) = (Σ w_i N_{i,p} P_i, Σ w_i N_{i,p}) one dimension up, and the NURBS curve is its
projection C(u) = A_xyz(u) / A_w(u). A :class:`NurbsCurve` therefore holds a
:class:`~geolab.splines.bspline_curve.BSplineCurve` of the homogeneous points and divides. Derivatives
come from the quotient rule on the homogeneous derivatives (The NURBS Book, algorithm A4.2):

.. math::

    C^{(k)}(u) = \frac{1}{w(u)} \Big( A^{(k)}(u) - \sum_{i=1}^{k} \binom{k}{i}
                 w^{(i)}(u)\, C^{(k-i)}(u) \Big).
"""

from __future__ import annotations

from math import comb
from typing import TYPE_CHECKING

import numpy as np

from ..checks import as_float_array, as_points, as_weights
from ._curve import Curve, _frozen
from .basis import dense_basis
from .bspline_curve import BSplineCurve

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["NurbsCurve", "nurbs_circle", "circle_table"]


class NurbsCurve(Curve):
    r"""A NURBS curve C(u) = Σ_i R_{i,p}(u) P_i, with R_{i,p} = w_i N_{i,p} / Σ_k w_k N_{k,p}.

    The interface is that of :class:`~geolab.splines.bspline_curve.BSplineCurve` (both share
    :class:`geolab.splines._curve.Curve`) plus the weights.

    Parameters
    ----------
    P : (n+1, d) array_like
        Control points as rows.
    w : (n+1,) array_like
        Weights, finite and strictly positive.
    p : int
        Degree (the notes' "order p").
    knots : (k+1,) array_like, optional
        Non-decreasing knots with ``k - p == n + 1``; by default the notes' uniform
        ``0, 1, ..., k``.

    Attributes
    ----------
    P, w, p, knots : as given (read-only copies)
    domain : (float, float)
        The trimmed domain ``(u_p, u_{k-p})``; ``curve(u)`` accepts exactly that closed interval.
    homogeneous_points : (n+1, d+1) float array
        The weighted points (w_i P_i, w_i), the control points of the polynomial curve A(u).

    Notes
    -----
    The rational basis is a partition of unity on the domain, so the curve keeps the affine
    invariance and convex-hull property of B-splines; with all weights equal it *is* the
    B-spline curve on the same points and knots.

    Examples
    --------
    >>> curve = NurbsCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [1, 1, 1, 1], p=3)
    >>> curve(3.5)
    array([2.        , 1.91666667])
    >>> pulled = curve.with_weights([1, 5, 1, 1])
    >>> bool(np.linalg.norm(pulled(3.5) - [1, 2]) < np.linalg.norm(curve(3.5) - [1, 2]))
    True
    """

    def __init__(self, P: ArrayLike, w: ArrayLike, p: int, knots: ArrayLike | None = None) -> None:
        pts = as_points(P)
        weights = as_weights(w, "w")
        if weights.ndim != 1 or weights.size != pts.shape[0]:
            raise ValueError(
                f"w must hold one weight per control point: P has {pts.shape[0]} points, "
                f"w has shape {weights.shape}"
            )
        homogeneous = np.hstack([pts * weights[:, None], weights[:, None]])
        self._spline = BSplineCurve(homogeneous, p, knots)  # checks p, knots and counts
        self._P, self._w = _frozen(pts), _frozen(weights)

    @classmethod
    def from_homogeneous(cls, Pw: ArrayLike, p: int, knots: ArrayLike | None = None) -> NurbsCurve:
        """The curve whose homogeneous control points (w_i P_i, w_i) are the rows of ``Pw``.

        The inverse of :attr:`homogeneous_points`: ``Pw`` has shape (n+1, d+1).
        """
        Pw = as_points(Pw, "Pw")
        if Pw.shape[1] < 2:
            raise ValueError(f"Pw must have at least two columns (w P, w), got shape {Pw.shape}")
        w = as_weights(Pw[:, -1], "Pw[:, -1] (the weights)")
        return cls(Pw[:, :-1] / w[:, None], w, p, knots)

    # -- read-only data (P, p, knots, domain, dimension, n_segments: see Curve) -----------
    @property
    def w(self) -> NDArray[np.float64]:
        """(n+1,) float array: the weights (read-only)."""
        return self._w

    @property
    def homogeneous_points(self) -> NDArray[np.float64]:
        """(n+1, d+1) float array: the weighted points (w_i P_i, w_i) (read-only)."""
        return self._spline.P

    def _replace(self, pts, weights):
        """This curve with checked points and weights: the knots, their checks and their
        tables are shared (through the homogeneous B-spline's ``_replace_points``)."""
        curve = object.__new__(type(self))
        homogeneous = np.hstack([pts * weights[:, None], weights[:, None]])
        curve._spline = self._spline._replace_points(homogeneous)
        curve._P, curve._w = _frozen(pts), _frozen(weights)
        return curve

    def with_points(self, P: ArrayLike) -> NurbsCurve:
        """The same curve (weights, degree, knots) with other control points of the same count.

        As :meth:`BSplineCurve.with_points`: ``P`` (points, not homogeneous) is checked and
        copied; the knots and the tables that depend only on them are shared with this curve,
        not copied or checked again.
        """
        return self._replace(as_points(P, n_expected=self._P.shape[0]), self._w)

    def with_weights(self, w: ArrayLike) -> NurbsCurve:
        """The same control points, degree and knots with other weights (checked and copied;
        the knots and their tables shared, as in :meth:`with_points`)."""
        return self._replace(self._P, as_weights(w, "w", shape=self._w.shape))

    def to_bspline(self) -> BSplineCurve:
        """The polynomial B-spline on the same points and knots (the weights forgotten)."""
        return BSplineCurve(self._P, self.p, self.knots)

    # -- evaluation -----------------------------------------------------------------------
    def _derivatives(self, x, order):
        """[C, C', ..., C^(order)] at the 1-D checked parameters x, each of shape (N, d).

        The quotient rule on the homogeneous derivatives (The NURBS Book, algorithm A4.2).
        """
        A = [self._spline._values(x, k) for k in range(order + 1)]
        W = [a[:, -1:] for a in A]
        C: list[NDArray[np.float64]] = []
        for k in range(order + 1):
            num = A[k][:, :-1]
            for i in range(1, k + 1):
                num = num - comb(k, i) * W[i] * C[k - i]
            C.append(num / W[0])
        return C

    def _values(self, x, derivative):
        return self._derivatives(x, derivative)[derivative]

    def weight(self, u: ArrayLike) -> NDArray[np.float64]:
        """The denominator w(u) = Σ_k w_k N_{k,p}(u) at u, of the shape of u.

        Examples
        --------
        >>> float(nurbs_circle().weight(0.125))
        0.8535533905932737
        """
        x, flat = self._check(u)
        return self._spline._values(flat, 0)[:, -1].reshape(x.shape)

    def rational_basis(self, u: ArrayLike) -> NDArray[np.float64]:
        r"""All rational basis functions R_{i,p}(u) = w_i N_{i,p}(u) / Σ_k w_k N_{k,p}(u).

        Returns
        -------
        R : float array of shape ``u.shape + (n+1,)``
            Dense, like :meth:`basis`; on the domain each row sums to one.

        Examples
        --------
        >>> R = nurbs_circle().rational_basis([0.0, 0.125])
        >>> R.shape, bool(np.allclose(R.sum(axis=1), 1.0))
        ((2, 9), True)
        """
        x, flat = self._check(u)
        spans, B = self._basis(flat)
        weighted = B * self._w[spans[None, :] - self.p + np.arange(self.p + 1)[:, None]]
        weighted /= weighted.sum(axis=0, keepdims=True)
        R = dense_basis(weighted, spans, self.p, self._w.size)
        return R.reshape(x.shape + (self._w.size,))


def nurbs_circle(radius: float = 1.0, center: ArrayLike = (0, 0)) -> NurbsCurve:
    r"""The exact circle as a quadratic NURBS curve with 9 control points.

    Four 90° arcs, each a rational quadratic Bézier: the on-circle points (±r, 0), (0, ±r) with
    weight 1 and the corners (±r, ±r) of the circumscribed square with weight cos 45° = √2/2,
    on the knots [0, 0, 0, ¼, ¼, ½, ½, ¾, ¾, 1, 1, 1] (The NURBS Book, section 7.5). The
    distance from the centre is ``radius`` up to round-off for every u in [0, 1], although the
    parametrisation is not by arc length.

    Parameters
    ----------
    radius : float, > 0
    center : (d,) array_like, d >= 2
        The circle lies in the plane of the first two coordinates through ``center``.

    Returns
    -------
    NurbsCurve
        Degree 2, 9 points, domain [0, 1], starting and ending at center + (r, 0),
        anticlockwise.

    Examples
    --------
    >>> circle = nurbs_circle(2.0)
    >>> u, C = circle.sample(1000)
    >>> bool(np.abs(np.linalg.norm(C, axis=1) - 2.0).max() < 1e-12)
    True
    """
    r = as_float_array(radius, "radius", ndim=0)
    if not r > 0:
        raise ValueError(f"radius must be positive, got {float(r)!r}")
    c = as_float_array(center, "center", ndim=1)
    if c.size < 2:
        raise ValueError(f"center must have at least two coordinates, got {c.size}")
    square, w, knots = circle_table()
    P = np.tile(c, (9, 1))
    P[:, :2] += float(r) * square
    return NurbsCurve(P, w, 2, knots)


def circle_table() -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """The unit circle's quadratic NURBS data: (square (9, 2), w (9,), knots (12,)).

    The corners and edge midpoints of the square [-1, 1]², anticlockwise from (1, 0) back to
    it; weight 1 on the circle and cos 45° = √2/2 at the corners; knots
    0,0,0, ¼,¼, ½,½, ¾,¾, 1,1,1. Shared by :func:`nurbs_circle` and
    :func:`geolab.splines.revolution.nurbs_torus`.

    Examples
    --------
    >>> square, w, knots = circle_table()
    >>> square[:3].tolist(), w[:3].round(4).tolist()
    ([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1.0, 0.7071, 1.0])
    """
    square = np.array(
        [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]], float
    )
    w = np.ones(9)
    w[1::2] = np.sqrt(0.5)
    knots = np.array([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1])
    return square, w, knots
