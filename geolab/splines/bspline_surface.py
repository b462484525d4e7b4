r"""B-spline surfaces: the polynomial tensor product S(u, v) = Σ_i Σ_j N_{i,p}(u) N_{j,q}(v) P_ij.

The surface counterpart of :class:`~geolab.BSplineCurve`: each direction is counted as a
curve is (n+1 = k−p control points along u on k+1 knots, m+1 = l−q along v) and trimmed to its
domain, so S is defined on [u_p, u_{k−p}] × [v_q, v_{l−q}]. Fixing v gives a B-spline curve in
u whose control points are the curves Σ_j N_{j,q}(v) P_ij of the net's rows, and so on: on a
grid every evaluation is the matrix product N_u P N_v^T (:mod:`geolab.splines._surface`, which
holds the interface shared with :class:`~geolab.NurbsSurface`). A partial derivative takes the
differentiated basis in its direction, S^(k,l) = N_u^(k) P N_v^(l)T: no quotient rule, since
nothing is divided.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ._surface import Surface
from .basis import basis_matrix

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["BSplineSurface"]


class BSplineSurface(Surface):
    r"""A tensor-product B-spline surface S(u, v) = Σ_i Σ_j N_{i,p}(u) N_{j,q}(v) P_ij.

    Parameters
    ----------
    P : (n+1, m+1, d) array_like
        The control net; ``P[i, j]`` is P_ij. Usually d = 3.
    p, q : int
        Degrees in u and in v.
    knots_u, knots_v : array_like, optional
        Knot vectors with ``len(knots_u) - p - 1 == n + 1`` and ``len(knots_v) - q - 1 == m + 1``;
        by default the notes' uniform knots 0, 1, …, k in each direction.

    Attributes
    ----------
    P, p, q, knots_u, knots_v : as given (read-only copies)
    domain_u, domain_v : (float, float)
        The trimmed domains; ``surface(u, v)`` accepts exactly these closed intervals.
    domain : the pair (domain_u, domain_v)
    n_intervals : (int, int)
        Non-empty knot intervals of the domain in u and in v.

    Notes
    -----
    The naive formula the evaluation matches is the double sum

    ``S(u, v) = sum(basis_function(knots_u, i, p, u) * basis_function(knots_v, j, q, v)
    * P[i, j] for i in range(n + 1) for j in range(m + 1))``;

    at an interior knot it takes the polynomial to the right, at the right end of a domain the
    one to the left, as the curves do. A :class:`~geolab.NurbsSurface` with all weights equal
    is this surface.

    Examples
    --------
    A bilinear patch:

    >>> P = [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
    >>> S = BSplineSurface(P, 1, 1, [0, 0, 1, 1], [0, 0, 1, 1])
    >>> S([0.5], [0.5])
    array([[[0.5 , 0.5 , 0.25]]])
    >>> V, F = S.tessellate(3, 3)
    >>> V.shape, F.shape
    ((9, 3), (8, 3))
    """

    def __init__(
        self,
        P: ArrayLike,
        p: int,
        q: int,
        knots_u: ArrayLike | None = None,
        knots_v: ArrayLike | None = None,
    ) -> None:
        self._construct(P, p, q, knots_u, knots_v)

    def _derivatives(self, x, y, du, dv):
        """All S^(k,l) for k <= du, l <= dv on the grid x × y: the tensor products themselves."""
        return self._tensor(x, y, du, dv)

    def _value(self, x, y, k, l):
        """S^(k,l) alone: one pair of products with the differentiated basis matrices."""
        Nu = basis_matrix(self._knots_u, self._p, x, k)
        Nv = basis_matrix(self._knots_v, self._q, y, l)
        return Nv @ (Nu @ self._P.reshape(self._P.shape[0], -1)).reshape(
            x.size, self._P.shape[1], -1
        )
