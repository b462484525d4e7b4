r"""NURBS surfaces: the tensor-product rational surface, evaluated on a (u, v) grid.

.. math::

    S(u, v) = \frac{\sum_i \sum_j N_{i,p}(u) N_{j,q}(v)\, w_{ij} P_{ij}}
                   {\sum_i \sum_j N_{i,p}(u) N_{j,q}(v)\, w_{ij}}

On a grid u_0 … u_{a−1} × v_0 … v_{b−1} both sums are matrix products. With the basis matrices
N_u (a, n+1), N_u[r, i] = N_{i,p}(u_r), and N_v (b, m+1), the homogeneous surface is

    A = N_u (w P) N_v^T   (one (a, b) product per coordinate, and one for the weights),

and S = A_xyz / A_w. Two dense matrix products (BLAS) replace any loop over points; the basis
matrices come from the vectorised Cox–de Boor engine :func:`geolab.splines.basis.nonzero_basis`.
Partial derivatives use the same products with differentiated basis matrices and the
two-variable quotient rule (The NURBS Book, algorithm A4.4):

.. math::

    S^{(k,l)} = \frac{1}{w}\Big(A^{(k,l)} - \sum_{(i,j) \ne (0,0)}^{i \le k,\ j \le l}
                \binom{k}{i}\binom{l}{j} w^{(i,j)} S^{(k-i,\,l-j)}\Big).

The interface (properties, the call ``S(u, v, derivative=(k, l))`` on the grid u × v,
``basis``, ``with_points``, ``sample``, ``tessellate``, ``normal``) is the one shared with
:class:`~geolab.BSplineSurface`, documented in :mod:`geolab.splines._surface`; this class adds
the weights: ``w``, ``homogeneous_points`` (the array (w P, w)), ``from_homogeneous``,
``with_weights`` and ``to_bspline``.
"""

from __future__ import annotations

from math import comb
from typing import TYPE_CHECKING

import numpy as np

from ..checks import as_float_array, as_weights
from ._curve import _frozen
from ._surface import Surface
from .bspline_surface import BSplineSurface

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["NurbsSurface"]


class NurbsSurface(Surface):
    r"""A tensor-product NURBS surface S(u, v) of degree p in u and q in v.

    Parameters
    ----------
    P : (n+1, m+1, d) array_like
        The control net; ``P[i, j]`` is P_{ij}. Usually d = 3.
    w : (n+1, m+1) array_like
        Weights, finite and strictly positive.
    p, q : int
        Degrees in u and in v.
    knots_u, knots_v : array_like, optional
        Knot vectors with ``len(knots_u) - p - 1 == n + 1`` and ``len(knots_v) - q - 1 == m + 1``;
        by default the notes' uniform knots 0, 1, …, k in each direction.

    Attributes
    ----------
    P, w, p, q, knots_u, knots_v : as given (read-only copies)
    domain_u, domain_v : (float, float)
        The trimmed domains; ``surface(u, v)`` accepts exactly these closed intervals.
    domain : the pair (domain_u, domain_v)
    homogeneous_points : (n+1, m+1, d+1) float array
        The weighted net (w P, w).

    Examples
    --------
    A quarter of the unit cylinder: the rational quadratic quarter circle in u (middle weight
    sqrt(1/2)), swept linearly in v. Every sample lies on the cylinder x² + y² = 1:

    >>> h = np.sqrt(0.5)
    >>> P = [[[1, 0, 0], [1, 0, 1]], [[1, 1, 0], [1, 1, 1]], [[0, 1, 0], [0, 1, 1]]]
    >>> S = NurbsSurface(P, [[1, 1], [h, h], [1, 1]], 2, 1, [0, 0, 0, 1, 1, 1], [0, 0, 1, 1])
    >>> S(0.5, 0.5).round(6)
    array([0.707107, 0.707107, 0.5     ])
    >>> u, v, X = S.sample()
    >>> float(np.abs(np.hypot(X[..., 0], X[..., 1]) - 1).max()) < 1e-12
    True
    """

    def __init__(
        self,
        P: ArrayLike,
        w: ArrayLike,
        p: int,
        q: int,
        knots_u: ArrayLike | None = None,
        knots_v: ArrayLike | None = None,
    ) -> None:
        self._construct(P, p, q, knots_u, knots_v, w=w)

    def _net_changed(self):
        """The weighted net (w P, w) is what the tensor product combines."""
        Pw = np.concatenate([self._P * self._w[..., None], self._w[..., None]], axis=2)
        Pw.flags.writeable = False
        self._combined = Pw

    @classmethod
    def from_homogeneous(
        cls,
        Pw: ArrayLike,
        p: int,
        q: int,
        knots_u: ArrayLike | None = None,
        knots_v: ArrayLike | None = None,
    ) -> NurbsSurface:
        """The surface whose weighted net (w P, w) is ``Pw``, shape (n+1, m+1, d+1)."""
        Pw = as_float_array(Pw, "Pw")
        if Pw.ndim != 3 or Pw.shape[2] < 2:
            raise ValueError(f"Pw must have shape (n+1, m+1, d+1) with d >= 1, got {Pw.shape}")
        w = as_weights(Pw[..., -1], "Pw[..., -1] (the weights)")
        return cls(Pw[..., :-1] / w[..., None], w, p, q, knots_u, knots_v)

    # -- read-only data (P, p, q, knots, domains, dimension: see Surface) ----------------
    @property
    def w(self) -> NDArray[np.float64]:
        """(n+1, m+1) float array: the weights (read-only)."""
        return self._w

    @property
    def homogeneous_points(self) -> NDArray[np.float64]:
        """(n+1, m+1, d+1) float array: the weighted net (w P, w) (read-only)."""
        return self._combined

    def with_weights(self, w: ArrayLike) -> NurbsSurface:
        """The same net, degrees and knots with other weights of the same shape.

        The weights are checked (shape, positivity) and copied; the knots are shared, not
        copied or checked again, as in :meth:`with_points`.
        """
        weights = as_weights(w, "w", shape=self._w.shape)
        surface = self._copy()
        surface._w = _frozen(weights)
        surface._net_changed()
        return surface

    def to_bspline(self) -> BSplineSurface:
        """The polynomial B-spline surface on the same net and knots (the weights forgotten)."""
        return BSplineSurface(self._P, self._p, self._q, self._knots_u, self._knots_v)

    # -- evaluation -----------------------------------------------------------------------
    def _derivatives(self, x, y, du, dv):
        """All S^(k,l) for k <= du, l <= dv on the grid x × y, each (len(x), len(y), d).

        The two-variable quotient rule on the homogeneous derivatives (The NURBS Book,
        algorithm A4.4).
        """
        A = self._tensor(x, y, du, dv)
        d = self.dimension
        W = {key: a[..., d:] for key, a in A.items()}
        S: dict[tuple[int, int], NDArray[np.float64]] = {}
        for k in range(du + 1):
            for l in range(dv + 1):
                num = A[k, l][..., :d].copy()
                for i in range(k + 1):
                    for j in range(l + 1):
                        if i or j:
                            num -= comb(k, i) * comb(l, j) * W[i, j] * S[k - i, l - j]
                S[k, l] = num / W[0, 0]
        return S

    def _value(self, x, y, k, l):
        if k == 0 and l == 0:
            A = self._tensor(x, y, 0, 0)[0, 0]
            d = self.dimension
            return A[..., :d] / A[..., d:]
        return self._derivatives(x, y, k, l)[k, l]
