r"""What :class:`~geolab.BSplineSurface` and :class:`~geolab.NurbsSurface` share: one surface API.

Both are tensor-product surfaces of degree p in u and q in v, on knots u_0 … and v_0 …, defined
on the closed trimmed domain [u_p, u_{k−p}] × [v_q, v_{l−q}]. On a grid u × v every tensor-product
sum is two matrix products: with the basis matrices N_u (a, n+1), N_u[r, i] = N^(k)_{i,p}(u_r),
and N_v (b, m+1),

.. math:: A^{(k,l)} = N_u^{(k)}\, C\, N_v^{(l)T}   \quad\text{(one product per coordinate of } C),

where C is the net that is combined: the control points P of a B-spline surface, the weighted
net (w P, w) of a NURBS surface (which then divides, :mod:`geolab.splines.nurbs_surface`). The
base class :class:`Surface` holds everything else, once, as :class:`geolab.splines._curve.Curve`
does for the two curves:

* read-only ``@property`` data: ``P``, ``p``, ``q``, ``knots_u``, ``knots_v``, ``domain_u``,
  ``domain_v``, ``domain`` (the pair), ``dimension``, ``n_intervals``;
* evaluation ``surface(u, v, derivative=(k, l))`` on the grid u × v, of shape
  ``u.shape + v.shape + (d,)`` (a scalar contributes no axis);
* ``basis(u, v, derivative=(k, l))``: the dense pair ``(Nu, Nv)``, checked like the call;
* ``with_points(P)``: the same surface (degrees, knots, weights) with another net of the same
  (n+1, m+1) shape; the knots are shared, not copied or checked again;
* ``sample(nu, nv)`` and ``tessellate(nu, nv)``: an nu × nv grid, by default
  :data:`SURFACE_SAMPLES_PER_INTERVAL` per non-empty knot interval plus one in each direction
  (the rule of the curves' ``sample``, with a density suited to a grid);
* ``normal(u, v)``: the unit S_u × S_v, with the limit from inside the domain at a pole, and
  the degeneracy tolerance of :func:`geolab.checks.degeneracy_tolerance`.

The caller's arrays are copied: a surface never keeps or freezes an array it was given.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..checks import (
    as_degree,
    as_float_array,
    as_int,
    as_parameters,
    as_spline_knots,
    as_weights,
    degeneracy_tolerance,
)
from ._curve import _frozen
from .basis import basis_matrix
from .tessellation import grid_quads, quads_to_triangles, weld_vertices

if TYPE_CHECKING:
    from collections.abc import Callable

    from numpy.typing import ArrayLike, NDArray

__all__ = ["Surface", "SURFACE_SAMPLES_PER_INTERVAL"]

#: Default number of samples per non-empty knot interval, in each direction, of
#: :meth:`Surface.sample` and :meth:`Surface.tessellate` (plus one at the end).
SURFACE_SAMPLES_PER_INTERVAL = 16


def _as_derivative_pair(derivative):
    """The orders (k, l) of a partial derivative ∂^{k+l}/∂u^k ∂v^l: a pair of ints >= 0."""
    if isinstance(derivative, (str, bytes)) or np.ndim(derivative) != 1 or len(derivative) != 2:
        raise ValueError(
            f"derivative must be a pair (k, l) of orders in u and v, got {derivative!r}"
        )
    return tuple(as_int(k, "derivative", minimum=0) for k in derivative)


def _as_net(P, name="P"):
    """A control net: a finite float array of shape (n+1, m+1, d) with no empty axis."""
    net = as_float_array(P, name)
    if net.ndim != 3 or min(net.shape) < 1:
        raise ValueError(
            f"{name} must be a control net of shape (n+1, m+1, d), got shape {net.shape}"
        )
    return net


def _intervals(knots, p):
    """The number of non-empty knot intervals in the trimmed domain [u_p, u_{k-p}]."""
    return int(np.count_nonzero(np.diff(knots[p : knots.size - p]) > 0))


class Surface:
    """The interface shared by B-spline and NURBS surfaces (not instantiated by itself).

    A subclass's constructor calls :meth:`_construct`, and the subclass implements
    ``_derivatives(x, y, du, dv)``: the dict of all S^(k,l), k <= du, l <= dv, on the grid of
    the checked 1-D float arrays x × y, each (len(x), len(y), d); it may override
    ``_value(x, y, k, l)`` (one of them) for speed, and ``_net_changed()`` to update what it
    derives from the net.
    """

    # what _set_knots and _set_net keep (declared for the type checker only)
    _P: NDArray[np.float64]
    _domain_u: tuple[float, float]
    _domain_v: tuple[float, float]
    _derivatives: Callable[
        [NDArray[np.float64], NDArray[np.float64], int, int],
        dict[tuple[int, int], NDArray[np.float64]],
    ]

    # -- construction (for the subclasses) -----------------------------------------------
    def _construct(self, P, p, q, knots_u, knots_v, w=None):
        """Both constructors: check the degrees, the net, the weights ``w`` if the surface is
        rational (one per control point), then the knots against the net; keep copies."""
        p, q = as_degree(p, "p"), as_degree(q, "q")
        net = _as_net(P)
        if w is not None:
            weights = as_weights(w, "w")
            if weights.shape != net.shape[:2]:
                raise ValueError(
                    f"w must hold one weight per control point, shape {net.shape[:2]}, "
                    f"got shape {weights.shape}"
                )
        self._set_knots(net.shape, p, q, knots_u, knots_v)
        if w is not None:
            self._w = _frozen(weights)
        self._set_net(net)

    def _set_knots(self, shape, p, q, knots_u, knots_v):
        """Check both knot vectors against the net's (n+1, m+1) ``shape``; keep copies."""
        tu, self._domain_u = as_spline_knots(knots_u, shape[0], p, "knots_u", "p")
        tv, self._domain_v = as_spline_knots(knots_v, shape[1], q, "knots_v", "q")
        self._p, self._q = p, q
        self._knots_u, self._knots_v = _frozen(tu), _frozen(tv)
        self._n_intervals = (_intervals(tu, p), _intervals(tv, q))

    def _set_net(self, net):
        """Keep a read-only copy of the checked net (n+1, m+1, d) and let the subclass update
        what it derives from it."""
        self._P = _frozen(net)
        self._net_changed()

    def _net_changed(self):
        """Called after ``_P`` (or a subclass's own data) changed: the net combined by the
        tensor product is ``_combined``."""
        self._combined = self._P

    # -- read-only data -------------------------------------------------------------------
    @property
    def P(self) -> NDArray[np.float64]:
        """(n+1, m+1, d) float array: the control net (read-only)."""
        return self._P

    @property
    def p(self) -> int:
        """int: the degree in u."""
        return self._p

    @property
    def q(self) -> int:
        """int: the degree in v."""
        return self._q

    @property
    def knots_u(self) -> NDArray[np.float64]:
        """(k+1,) float array: the knots in u (read-only)."""
        return self._knots_u

    @property
    def knots_v(self) -> NDArray[np.float64]:
        """(l+1,) float array: the knots in v (read-only)."""
        return self._knots_v

    @property
    def domain_u(self) -> tuple[float, float]:
        """(float, float): the closed trimmed domain in u."""
        return self._domain_u

    @property
    def domain_v(self) -> tuple[float, float]:
        """(float, float): the closed trimmed domain in v."""
        return self._domain_v

    @property
    def domain(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """((float, float), (float, float)): the pair (domain_u, domain_v)."""
        return self._domain_u, self._domain_v

    @property
    def dimension(self) -> int:
        """int: the dimension d of the control points."""
        return self._P.shape[2]

    @property
    def n_intervals(self) -> tuple[int, int]:
        """(int, int): the numbers of non-empty knot intervals of the domain in u and in v."""
        return self._n_intervals

    def __repr__(self) -> str:
        n1, m1 = self._P.shape[:2]
        return (
            f"{type(self).__name__}(net={n1}x{m1}, p={self._p}, q={self._q}, "
            f"domain_u={self._domain_u}, domain_v={self._domain_v})"
        )

    # -- other surfaces on the same knots ---------------------------------------------------
    def _copy(self):
        """A shallow copy sharing the knots and everything derived from them."""
        surface = object.__new__(type(self))
        surface.__dict__.update(self.__dict__)
        return surface

    def with_points(self, P: ArrayLike) -> Surface:
        """The same surface (degrees, knots and, if rational, weights) with another net.

        ``P`` must have this net's shape (n+1, m+1) in its first two axes, in any dimension d;
        it is checked and copied. The knots were checked when this surface was made: they are
        shared with the new surface (read-only), not copied or checked again. The same
        meaning as the curves' ``with_points``.
        """
        net = as_float_array(P, "P")
        if net.ndim != 3 or net.shape[:2] != self._P.shape[:2] or net.shape[2] < 1:
            raise ValueError(f"P must have shape {self._P.shape[:2]} + (d,), got {net.shape}")
        surface = self._copy()
        surface._set_net(net)
        return surface

    # -- evaluation -----------------------------------------------------------------------
    def _params(self, u, v):
        """Checked parameters (of any shape) and the same as contiguous 1-D arrays."""
        x = as_parameters(u, self._domain_u, "u")
        y = as_parameters(v, self._domain_v, "v")
        return x, y, np.ascontiguousarray(x.ravel()), np.ascontiguousarray(y.ravel())

    @staticmethod
    def _grid(out, x, y):
        """Reshape a (len(x), len(y), ...) grid to x.shape + y.shape + (...)."""
        return out.reshape(x.shape + y.shape + out.shape[2:])

    def basis(
        self, u: ArrayLike, v: ArrayLike, derivative: tuple[int, int] = (0, 0)
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The basis matrices on the grid u × v: ``(Nu, Nv)``, dense.

        ``Nu[..., i] = N^(k)_{i,p}(u)`` of shape ``u.shape + (n+1,)`` and
        ``Nv[..., j] = N^(l)_{j,q}(v)`` of shape ``v.shape + (m+1,)``, with
        ``(k, l) = derivative``; for 1-D u and v, a B-spline surface is
        ``Nu @ P @ Nv.T`` coordinate by coordinate (a NURBS surface the quotient
        ``(Nu @ (w P) @ Nv.T) / (Nu @ w @ Nv.T)``). The same dense convention as the curves'
        ``basis``.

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

    def _tensor(self, x, y, du, dv):
        """A[(k, l)] = N_u^(k) C N_v^(l)T for all k <= du, l <= dv, of the combined net C:
        each (len(x), len(y), e)."""
        Nu = [basis_matrix(self._knots_u, self._p, x, k) for k in range(du + 1)]
        Nv = [basis_matrix(self._knots_v, self._q, y, l) for l in range(dv + 1)]
        A = {}
        for k in range(du + 1):
            T = np.tensordot(Nu[k], self._combined, axes=(1, 0))  # (a, m+1, e)
            for l in range(dv + 1):
                A[k, l] = np.matmul(Nv[l], T)  # (a, b, e)
        return A

    def _value(self, x, y, k, l):
        """S^(k,l) on the grid x × y, (len(x), len(y), d)."""
        return self._derivatives(x, y, k, l)[k, l]

    def __call__(
        self, u: ArrayLike, v: ArrayLike, derivative: tuple[int, int] = (0, 0)
    ) -> NDArray[np.float64]:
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
        >>> from geolab import BSplineSurface
        >>> P = [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
        >>> S = BSplineSurface(P, 1, 1, [0, 0, 1, 1], [0, 0, 1, 1])
        >>> S(0.5, 0.5), S(0.5, 0.5, derivative=(1, 0))
        (array([0.5 , 0.5 , 0.25]), array([1. , 0. , 0.5]))
        """
        du, dv = _as_derivative_pair(derivative)
        x, y, fx, fy = self._params(u, v)
        return self._grid(self._value(fx, fy, du, dv), x, y)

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

    def normal(self, u: ArrayLike, v: ArrayLike) -> NDArray[np.float64]:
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

    def _grid_counts(self, nu, nv):
        """The checked grid size; None stands for the default of its direction."""
        nu = SURFACE_SAMPLES_PER_INTERVAL * max(self._n_intervals[0], 1) + 1 if nu is None else nu
        nv = SURFACE_SAMPLES_PER_INTERVAL * max(self._n_intervals[1], 1) + 1 if nv is None else nv
        return as_int(nu, "nu", minimum=2), as_int(nv, "nv", minimum=2)

    def sample(
        self, nu: int | None = None, nv: int | None = None
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """An nu × nv grid of parameters over the domains, both ends included, and the points.

        By default :data:`SURFACE_SAMPLES_PER_INTERVAL` per non-empty knot interval, plus one,
        in each direction (the rule of the curves' ``sample``), so that a surface with more
        intervals gets proportionally more samples.

        Returns
        -------
        u : (nu,) float array
        v : (nv,) float array
        S : (nu, nv, d) float array

        Examples
        --------
        >>> from geolab import nurbs_sphere
        >>> u, v, S = nurbs_sphere().sample()  # 2 intervals in u, 4 in v
        >>> u.shape, v.shape, S.shape
        ((33,), (65,), (33, 65, 3))
        """
        nu, nv = self._grid_counts(nu, nv)
        u = np.linspace(*self._domain_u, nu)
        v = np.linspace(*self._domain_v, nv)
        return u, v, self(u, v)

    def tessellate(
        self,
        nu: int | None = None,
        nv: int | None = None,
        normals: bool = False,
        weld: bool = False,
    ) -> (
        tuple[NDArray[np.float64], NDArray[np.int64]]
        | tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.float64]]
    ):
        """A triangle mesh of the surface from an nu × nv grid on the trimmed domain.

        The grid points S(u_i, v_j) (those of :meth:`sample`, with its defaults) become
        vertices ``i * nv + j``; the grid cells become quads
        (:func:`~geolab.splines.tessellation.grid_quads`), and each quad two triangles
        (:func:`~geolab.splines.tessellation.quads_to_triangles`) oriented like S_u × S_v.

        Parameters
        ----------
        nu, nv : int, >= 2, optional
            By default :data:`SURFACE_SAMPLES_PER_INTERVAL` per knot interval, plus one.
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
            raise ValueError(f"{name}=True needs a surface in 3-D, this one has d={self.dimension}")
        nu, nv = self._grid_counts(nu, nv)
        u, v, S = self.sample(nu, nv)
        V = S.reshape(-1, self.dimension)
        F = quads_to_triangles(grid_quads(nu, nv))
        N = self._unit_normals(u, v).reshape(-1, 3) if normals else None
        if weld:
            V, F, index = weld_vertices(V, F, return_index=True)
            if N is not None:  # normals asked for
                keep = np.zeros(V.shape[0], dtype=np.int64)
                keep[index[::-1]] = np.arange(index.size)[::-1]  # first old vertex of each
                N = N[keep]
        return (V, F, N) if N is not None else (V, F)
