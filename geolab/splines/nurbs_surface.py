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

Conventions (shared with the curves, see :mod:`geolab.splines._curve`): ``S(u, v, derivative=(k, l))``
takes parameters of any shape and returns ``u.shape + v.shape + (d,)``, the grid u × v (a
scalar contributes no axis); ``basis(u, v, derivative=(k, l))`` returns the dense pair
``(Nu, Nv)``; ``homogeneous_points`` is the array (w P, w); ``normal(u, v)`` is the unit
S_u × S_v, with the degeneracy tolerance of :func:`geolab.checks.degeneracy_tolerance`.
"""

from __future__ import annotations

from math import comb

import numpy as np

from ..checks import as_degree, as_float_array, as_int, as_parameters, as_spline_knots, as_weights
from ..checks import degeneracy_tolerance
from .basis import basis_matrix
from .tessellation import grid_quads, quads_to_triangles, weld_vertices

__all__ = ["NurbsSurface"]


def _as_derivative_pair(derivative):
    """The orders (k, l) of a partial derivative ∂^{k+l}/∂u^k ∂v^l: a pair of ints >= 0."""
    if isinstance(derivative, (str, bytes)) or np.ndim(derivative) != 1 or len(derivative) != 2:
        raise ValueError(
            f"derivative must be a pair (k, l) of orders in u and v, got {derivative!r}"
        )
    return tuple(as_int(k, "derivative", minimum=0) for k in derivative)


class NurbsSurface:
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
    homogeneous_points : (n+1, m+1, d+1) float array
        The weighted net (w P, w).

    Examples
    --------
    A bilinear patch (all weights 1):

    >>> P = [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
    >>> S = NurbsSurface(P, [[1, 1], [1, 1]], 1, 1, [0, 0, 1, 1], [0, 0, 1, 1])
    >>> S([0.5], [0.5])
    array([[[0.5 , 0.5 , 0.25]]])
    >>> V, F = S.tessellate(3, 3)
    >>> V.shape, F.shape
    ((9, 3), (8, 3))
    """

    def __init__(self, P, w, p, q, knots_u=None, knots_v=None):
        self._p = as_degree(p, "p")
        self._q = as_degree(q, "q")
        net = as_float_array(P, "P")
        if net.ndim != 3 or min(net.shape) < 1:
            raise ValueError(
                f"P must be a control net of shape (n+1, m+1, d), got shape {net.shape}"
            )
        weights = as_weights(w, "w")
        if weights.shape != net.shape[:2]:
            raise ValueError(
                f"w must hold one weight per control point, shape {net.shape[:2]}, "
                f"got shape {weights.shape}"
            )
        self._knots_u, self._domain_u = as_spline_knots(knots_u, net.shape[0], self._p,
                                                        "knots_u", "p")
        self._knots_v, self._domain_v = as_spline_knots(knots_v, net.shape[1], self._q,
                                                        "knots_v", "q")
        self._P = net.copy()
        self._w = weights.copy()
        self._Pw = np.concatenate([net * weights[..., None], weights[..., None]], axis=2)
        for arr in (self._P, self._w, self._Pw, self._knots_u, self._knots_v):
            arr.flags.writeable = False

    @classmethod
    def from_homogeneous(cls, Pw, p, q, knots_u=None, knots_v=None):
        """The surface whose weighted net (w P, w) is ``Pw``, shape (n+1, m+1, d+1)."""
        Pw = as_float_array(Pw, "Pw")
        if Pw.ndim != 3 or Pw.shape[2] < 2:
            raise ValueError(f"Pw must have shape (n+1, m+1, d+1) with d >= 1, got {Pw.shape}")
        w = as_weights(Pw[..., -1], "Pw[..., -1] (the weights)")
        return cls(Pw[..., :-1] / w[..., None], w, p, q, knots_u, knots_v)

    # -- read-only data -------------------------------------------------------------------
    @property
    def P(self):
        """(n+1, m+1, d) float array: the control net (read-only)."""
        return self._P

    @property
    def w(self):
        """(n+1, m+1) float array: the weights (read-only)."""
        return self._w

    @property
    def p(self):
        """int: the degree in u."""
        return self._p

    @property
    def q(self):
        """int: the degree in v."""
        return self._q

    @property
    def knots_u(self):
        """(k+1,) float array: the knots in u (read-only)."""
        return self._knots_u

    @property
    def knots_v(self):
        """(l+1,) float array: the knots in v (read-only)."""
        return self._knots_v

    @property
    def domain_u(self):
        """(float, float): the closed trimmed domain in u."""
        return self._domain_u

    @property
    def domain_v(self):
        """(float, float): the closed trimmed domain in v."""
        return self._domain_v

    @property
    def homogeneous_points(self):
        """(n+1, m+1, d+1) float array: the weighted net (w P, w) (read-only)."""
        return self._Pw

    @property
    def dimension(self):
        """int: the dimension d of the control points."""
        return self._P.shape[2]

    def __repr__(self):
        n1, m1 = self._P.shape[:2]
        return (
            f"{type(self).__name__}(net={n1}x{m1}, p={self._p}, q={self._q}, "
            f"domain_u={self._domain_u}, domain_v={self._domain_v})"
        )

    def with_points(self, P):
        """The same surface (weights, degrees, knots) with another net of the same shape.

        Like the curves' ``with_points``: the knots are not copied or checked again (the new
        surface shares this one's read-only knot arrays).
        """
        net = as_float_array(P, "P")
        if net.ndim != 3 or net.shape[:2] != self._P.shape[:2]:
            raise ValueError(f"P must have shape {self._P.shape[:2]} + (d,), got {net.shape}")
        return self._share(type(self)(net, self._w, self._p, self._q, self._knots_u,
                                      self._knots_v))

    def with_weights(self, w):
        """The same net, degrees and knots with other weights (knot arrays shared)."""
        return self._share(type(self)(self._P, w, self._p, self._q, self._knots_u,
                                      self._knots_v))

    def _share(self, surface):
        surface._knots_u, surface._knots_v = self._knots_u, self._knots_v
        return surface

    # -- evaluation -----------------------------------------------------------------------
    def _params(self, u, v):
        """Checked parameters (of any shape) and the same as contiguous 1-D arrays."""
        x = as_parameters(u, self._domain_u, "u")
        y = as_parameters(v, self._domain_v, "v")
        return x, y, np.ascontiguousarray(x.ravel()), np.ascontiguousarray(y.ravel())

    def _grid(self, out, x, y):
        """Reshape a (len(x), len(y), ...) grid to x.shape + y.shape + (...)."""
        return out.reshape(x.shape + y.shape + out.shape[2:])

    def basis(self, u, v, derivative=(0, 0)):
        """The basis matrices on the grid u × v: ``(Nu, Nv)``, dense.

        ``Nu[..., i] = N^(k)_{i,p}(u)`` of shape ``u.shape + (n+1,)`` and
        ``Nv[..., j] = N^(l)_{j,q}(v)`` of shape ``v.shape + (m+1,)``, with
        ``(k, l) = derivative``; for 1-D u and v,
        ``S = (Nu @ (w P) @ Nv.T) / (Nu @ w @ Nv.T)`` coordinate by coordinate. The same
        dense convention as the curves' ``basis``.

        Examples
        --------
        >>> from geolab import nurbs_sphere
        >>> S = nurbs_sphere()
        >>> u, v = np.linspace(0, 1, 4), np.linspace(0, 1, 5)
        >>> Nu, Nv = S.basis(u, v)
        >>> num = np.einsum("ai,ijd,bj->abd", Nu, S.P * S.w[..., None], Nv)
        >>> bool(np.allclose(num / (Nu @ S.w @ Nv.T)[..., None], S(u, v)))
        True
        """
        k, l = _as_derivative_pair(derivative)
        x, y, fx, fy = self._params(u, v)
        Nu = basis_matrix(self._knots_u, self._p, fx, k)
        Nv = basis_matrix(self._knots_v, self._q, fy, l)
        return Nu.reshape(x.shape + Nu.shape[1:]), Nv.reshape(y.shape + Nv.shape[1:])

    def _homogeneous(self, x, y, du, dv):
        """A[(k, l)] = ∂^{k+l}/∂u^k ∂v^l of the homogeneous surface, (len(x), len(y), d+1)."""
        Nu = [basis_matrix(self._knots_u, self._p, x, k) for k in range(du + 1)]
        Nv = [basis_matrix(self._knots_v, self._q, y, l) for l in range(dv + 1)]
        A = {}
        for k in range(du + 1):
            T = np.tensordot(Nu[k], self._Pw, axes=(1, 0))  # (a, m+1, d+1)
            for l in range(dv + 1):
                A[k, l] = np.matmul(Nv[l], T)  # (a, b, d+1)
        return A

    def _derivatives(self, x, y, du, dv):
        """All S^(k,l) for k <= du, l <= dv on the grid x × y, each (len(x), len(y), d)."""
        A = self._homogeneous(x, y, du, dv)
        d = self.dimension
        W = {key: a[..., d:] for key, a in A.items()}
        S = {}
        for k in range(du + 1):
            for l in range(dv + 1):
                num = A[k, l][..., :d].copy()
                for i in range(k + 1):
                    for j in range(l + 1):
                        if i or j:
                            num -= comb(k, i) * comb(l, j) * W[i, j] * S[k - i, l - j]
                S[k, l] = num / W[0, 0]
        return S

    def __call__(self, u, v, derivative=(0, 0)):
        """S(u, v), or the partial derivative ∂^{k+l} S / ∂u^k ∂v^l, on the grid u × v.

        Parameters
        ----------
        u, v : float or array_like of any shape
            Parameters in the closed domains; anything outside, or NaN, is a ``ValueError``.
        derivative : (int, int), optional
            The orders (k, l) of the partial derivative; (0, 0) for the point.

        Returns
        -------
        S : float array of shape ``u.shape + v.shape + (d,)``
            ``S[r, s] = S(u[r], v[s])`` for 1-D u and v; a scalar u or v contributes no axis,
            so two scalars give one point (d,).

        Examples
        --------
        >>> P = [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
        >>> S = NurbsSurface(P, [[1, 1], [1, 1]], 1, 1, [0, 0, 1, 1], [0, 0, 1, 1])
        >>> S(0.5, 0.5), S(0.5, 0.5, derivative=(1, 0))
        (array([0.5 , 0.5 , 0.25]), array([1. , 0. , 0.5]))
        """
        du, dv = _as_derivative_pair(derivative)
        x, y, fx, fy = self._params(u, v)
        if du == 0 and dv == 0:
            A = self._homogeneous(fx, fy, 0, 0)[0, 0]
            d = self.dimension
            out = A[..., :d] / A[..., d:]
        else:
            out = self._derivatives(fx, fy, du, dv)[du, dv]
        return self._grid(out, x, y)

    def _unit_normals(self, x, y):
        """Unit normals (S_u × S_v normalised) on the grid, with the limit used at poles."""
        S = self._derivatives(x, y, 1, 1)
        Su, Sv, Suv = S[1, 0], S[0, 1], S[1, 1]
        n = np.cross(Su, Sv)
        wu = self._domain_u[1] - self._domain_u[0]
        wv = self._domain_v[1] - self._domain_v[0]
        small = degeneracy_tolerance(self._P, (wu, wv))
        length = np.linalg.norm(n, axis=-1)
        bad = length <= small
        if np.any(bad):
            # Where S_v = 0 (a pole), S_v(u + h, v) ≈ h S_uv, so the normal tends to
            # sign(h) S_u × S_uv, with h pointing into the domain; likewise where S_u = 0.
            sign_u = np.where(x >= self._domain_u[1], -1.0, 1.0)[:, None, None]
            sign_v = np.where(y >= self._domain_v[1], -1.0, 1.0)[None, :, None]
            sv_small = np.linalg.norm(Sv, axis=-1) <= np.linalg.norm(Su, axis=-1)
            alt = np.where(
                sv_small[..., None],
                sign_u * np.cross(Su, Suv),
                sign_v * np.cross(Suv, Sv),
            )
            n = np.where(bad[..., None], alt, n)
            length = np.linalg.norm(n, axis=-1)
            if np.any(length <= small):
                raise ValueError(
                    "u, v: the surface normal is undefined at some of the given parameters "
                    "(S_u × S_v and its limit both vanish there)"
                )
        return n / length[..., None]

    def normal(self, u, v):
        """Unit normals (S_u × S_v)/|S_u × S_v| on the grid u × v: ``u.shape + v.shape + (3,)``.

        Where the cross product vanishes (below :func:`geolab.checks.degeneracy_tolerance`,
        e.g. a pole of a surface of revolution) the limit from inside the domain is returned;
        if that vanishes too, a ``ValueError``. Only for surfaces in 3-D.

        Examples
        --------
        >>> from geolab import nurbs_sphere
        >>> nurbs_sphere().normal(0.5, 0.0).round(12) + 0.0  # (+ 0.0 turns -0. into 0.)
        array([1., 0., 0.])
        """
        if self.dimension != 3:
            raise ValueError(f"normal needs a surface in 3-D, this one has d={self.dimension}")
        x, y, fx, fy = self._params(u, v)
        return self._grid(self._unit_normals(fx, fy), x, y)

    def sample(self, nu=20, nv=20):
        """An nu × nv grid of parameters over the domains and the points there: (u, v, S)."""
        nu = as_int(nu, "nu", minimum=2)
        nv = as_int(nv, "nv", minimum=2)
        u = np.linspace(*self._domain_u, nu)
        v = np.linspace(*self._domain_v, nv)
        return u, v, self(u, v)

    def tessellate(self, nu=50, nv=50, normals=False, weld=False):
        """A triangle mesh of the surface from an nu × nv grid on the trimmed domain.

        The grid points S(u_i, v_j) become vertices ``i * nv + j``; the grid cells become quads
        (:func:`~geolab.splines.tessellation.grid_quads`), and each quad two triangles
        (:func:`~geolab.splines.tessellation.quads_to_triangles`) oriented like S_u × S_v.

        Parameters
        ----------
        nu, nv : int, >= 2
        normals : bool, optional
            Also return unit vertex normals from the partial derivatives.
        weld : bool, optional
            Merge coincident vertices (seams, poles) and drop collapsed triangles
            (:func:`~geolab.splines.tessellation.weld_vertices`); a closed surface then gives a
            watertight mesh.

        Returns
        -------
        V : (#V, d) float array
            ``nu * nv`` vertices unless welded.
        F : (#F, 3) int array
            ``2 (nu-1)(nv-1)`` triangles unless welded.
        N : (#V, 3) float array, only if ``normals``
        """
        if (normals or weld) and self.dimension != 3:
            name = "normals" if normals else "weld"
            raise ValueError(f"{name}=True needs a surface in 3-D, this one has "
                             f"d={self.dimension}")
        u, v, S = self.sample(nu, nv)
        V = S.reshape(-1, self.dimension)
        F = quads_to_triangles(grid_quads(nu, nv))
        N = self._unit_normals(u, v).reshape(-1, 3) if normals else None
        if weld:
            V, F, index = weld_vertices(V, F, return_index=True)
            if normals:
                keep = np.zeros(V.shape[0], dtype=np.int64)
                keep[index[::-1]] = np.arange(index.size)[::-1]  # first old vertex of each
                N = N[keep]
        return (V, F, N) if normals else (V, F)
