r"""B-spline basis functions N_{i,p}: the recursive definition, a fast evaluator, exact pieces.

The notes build the basis from the piecewise-constant

.. math:: N_{i,0}(u) = 1 \text{ if } u_i \le u < u_{i+1}, \text{ else } 0,

and raise the degree with the Cox–de Boor recursion

.. math::

    N_{i,p}(u) = \frac{u - u_i}{u_{i+p} - u_i} N_{i,p-1}(u)
               + \frac{u_{i+p+1} - u}{u_{i+p+1} - u_{i+1}} N_{i+1,p-1}(u),

where a fraction whose denominator vanishes (a repeated knot) is taken as 0.

Order versus degree: the notes say "order p" for the functions made of polynomial pieces of
degree p. Most libraries (scipy, the NURBS Book, geomdl) call p the *degree* and p+1 the
*order*. geolab's ``p`` is always the degree, i.e. the notes' "order p".

Three evaluators live here:

* :func:`basis_function` is the recursion above, written out literally. It is slow (up to 2^(p+1) - 1 calls)
  and meant to be read; the tests and lessons compare everything against it.
* :func:`basis_functions` evaluates all N_{i,p} (or their derivatives) at many parameters at
  once: a vectorised knot-span search, then the triangular Cox–de Boor scheme on the p+1
  functions that are nonzero on each span (The NURBS Book, algorithms A2.2 and A2.3), with no
  Python loop over parameters.
* :func:`basis_pieces` gives the exact polynomial of N_{i,p} on every interval of its support,
  with rational coefficients (sympy), as derived by hand in the notes.

On the right end of the knot range, the last non-empty interval is taken as closed, so that
``N(u_k)`` is the limit from the left instead of 0.
"""

from __future__ import annotations

from collections import namedtuple
from fractions import Fraction
from functools import lru_cache
import numbers
from typing import TYPE_CHECKING, Any

import numpy as np

from ..checks import as_degree, as_int, as_knots, as_parameters, check_knots_for_degree
from .knots import find_spans, nonempty_span_range

if TYPE_CHECKING:
    from collections.abc import Sequence

    from numpy.typing import ArrayLike, NDArray

__all__ = ["basis_function", "basis_functions", "basis_pieces", "Piece", "nonzero_basis",
           "span_basis", "basis_matrix", "dense_basis"]


def _check_basis_args(knots, p):
    p = as_degree(p)
    u = as_knots(knots)
    check_knots_for_degree(u, p)
    return u, p


def basis_function(knots: ArrayLike, i: int, p: int, u: ArrayLike) -> NDArray[np.float64]:
    r"""N_{i,p}(u) by the plain Cox–de Boor recursion, with 0/0 taken as 0.

    This is the readable reference definition: every other evaluator in geolab must agree with
    it. It is defined on the whole, closed knot range ``[u_0, u_k]`` and is zero outside the
    support ``[u_i, u_{i+p+1}]`` of N_{i,p}. The N_{i,0} are the indicator functions of the
    half-open intervals ``[u_i, u_{i+1})``, except that the last non-empty interval is closed,
    so that at ``u_k`` the functions take their limits from the left. One evaluation makes up to
    2^(p+1) - 1 calls (itself and every call below; a term whose denominator is 0 is skipped, and
    with it its call); use :func:`basis_functions` for speed.

    Parameters
    ----------
    knots : (k+1,) array_like
        Non-decreasing knots u_0 ... u_k.
    i : int
        Index of the basis function, ``0 <= i <= k - p - 1``.
    p : int
        Degree (the notes' order).
    u : float or (N,) array_like
        Parameters in ``[u_0, u_k]``.

    Returns
    -------
    N : float array of the shape of ``u``

    Examples
    --------
    >>> basis_function([0, 1, 2, 3], 0, 2, [0.5, 1.5, 2.5])
    array([0.125, 0.75 , 0.125])
    """
    t, p = _check_basis_args(knots, p)
    i = as_int(i, "i")
    n_basis = t.size - p - 1
    if not 0 <= i < n_basis:
        raise ValueError(f"i must lie in 0..{n_basis - 1} for {t.size} knots and p={p}, got {i}")
    x = as_parameters(u, (t[0], t[-1]))
    last = nonempty_span_range(t, 0, t.size - 1)[1]

    def N(i, p):
        if p == 0:
            inside = (t[i] <= x) & (x < t[i + 1])
            if i == last:  # close the last non-empty interval at the end of the knot range
                inside |= x == t[i + 1]
            return inside.astype(float)
        out = np.zeros_like(x)
        if t[i + p] != t[i]:
            out += (x - t[i]) / (t[i + p] - t[i]) * N(i, p - 1)
        if t[i + p + 1] != t[i + 1]:
            out += (t[i + p + 1] - x) / (t[i + p + 1] - t[i + 1]) * N(i + 1, p - 1)
        return out

    return N(i, p)


def nonzero_basis(knots: NDArray[np.float64], p: int, u: NDArray[np.float64],
                  spans: NDArray[np.intp], derivative: int = 0) -> NDArray[np.float64]:
    r"""The p+1 basis functions (or their derivatives) that are nonzero on each parameter's span.

    On a non-empty span ``u_j <= u < u_{j+1}`` only N_{j-p,p} ... N_{j,p} can be nonzero.
    Row ``r`` of the result holds N_{j-p+r,p}(u), or its ``derivative``-th derivative. This
    is the engine behind :func:`basis_functions`, the curve evaluation (which converts each
    interval to a polynomial with it) and the surfaces.

    Algorithm (The NURBS Book, Piegl & Tiller, A2.2 and A2.3): starting from N_{j,0} = 1,
    raise the degree q = 1, 2, ... with the Cox–de Boor recursion restricted to the span,

    .. math:: N_{j-q+r,q} = \frac{u - u_{j-q+r}}{u_{j+r} - u_{j-q+r}} N_{j-q+r,q-1}
              + \frac{u_{j+r+1} - u}{u_{j+r+1} - u_{j-q+r+1}} N_{j-q+r+1,q-1},

    whose denominators are never zero on a non-empty span (each contains ``u_{j+1} - u_j``).
    For a derivative of order r the recursion stops at degree p-r, and the remaining r steps
    apply the derivative formula
    N'_{i,q} = q N_{i,q-1}/(u_{i+q} - u_i) - q N_{i+1,q-1}/(u_{i+q+1} - u_{i+1})
    (a term with a zero denominator is dropped). Loops run over the degree only; every
    operation is vectorised over the parameters.

    The parameters are not checked here (callers do it). ``spans`` must be non-empty spans
    containing ``u`` (the right end of an interval is allowed: the polynomial of the span is
    then evaluated there), and ``knots`` must have entries at ``j-p .. j+p+1`` for every span
    j (pad it otherwise). The naive reference is
    ``basis_function(knots, j - p + r, p, u)`` for u inside the span.

    Parameters
    ----------
    knots : (m+1,) float array
    p : int
        Degree.
    u : (N,) float array
    spans : (N,) int array
        Non-empty spans j of ``u``.
    derivative : int, optional
        Order of the derivative, >= 0 (0 above p).

    Returns
    -------
    B : (p+1, N) float array
        ``B[r, a] = N^{(derivative)}_{spans[a]-p+r, p}(u[a])``.

    Examples
    --------
    >>> nonzero_basis(np.arange(6.0), 2, np.array([2.5]), np.array([2]))
    array([[0.125],
           [0.75 ],
           [0.125]])
    """
    q_top = p - derivative  # degree reached by Cox–de Boor before differentiating
    n = u.size
    B = np.empty((p + 1, n))
    B[0] = 1.0
    if q_top < 0:
        B[:] = 0.0
        return B
    # Cox–de Boor, triangular (The NURBS Book A2.2): left[s] = u - u_{j+1-s},
    # right[s] = u_{j+s} - u; denominators right[r+1] + left[q-r] are positive on a
    # non-empty span, so no 0/0 guard is needed here.
    left = np.empty((q_top + 1, n))
    right = np.empty((q_top + 1, n))
    tmp = np.empty(n)
    saved = np.empty(n)
    for q in range(1, q_top + 1):
        np.subtract(u, knots[spans + 1 - q], out=left[q])
        np.subtract(knots[spans + q], u, out=right[q])
        saved[:] = 0.0
        for r in range(q):
            np.add(right[r + 1], left[q - r], out=tmp)
            np.divide(B[r], tmp, out=tmp)
            np.multiply(right[r + 1], tmp, out=B[r])
            B[r] += saved
            np.multiply(left[q - r], tmp, out=saved)
        B[q] = saved
    # Differentiation steps for degrees q_top+1 .. p:
    #   N'_{i,q} = q / (u_{i+q} - u_i) N_{i,q-1} - q / (u_{i+q+1} - u_{i+1}) N_{i+1,q-1},
    # applied to the q functions i = j-q+1 .. j of degree q-1 (rows 0..q-1 of B).
    for q in range(q_top + 1, p + 1):
        prev = B[:q].copy()
        rows = np.arange(q + 1)[:, None]
        i = spans[None, :] - q + rows  # (q+1, N): the functions of degree q on the span
        with np.errstate(divide="ignore", invalid="ignore"):
            d1 = knots[i + q] - knots[i]
            d2 = knots[i + q + 1] - knots[i + 1]
            c1 = np.where(d1 > 0, q / d1, 0.0)
            c2 = np.where(d2 > 0, q / d2, 0.0)
        B[: q + 1] = 0.0
        B[1 : q + 1] += c1[1:] * prev  # N_{i,q-1} term for i = j-q+1 .. j
        B[:q] -= c2[:q] * prev  # N_{i+1,q-1} term for i = j-q .. j-1
    return B


def basis_functions(knots: ArrayLike, p: int, u: ArrayLike,
                    derivative: int = 0) -> NDArray[np.float64]:
    r"""All basis functions N_{0,p} ... N_{k-p-1,p} (or a derivative of them) at many parameters.

    .. math:: N[a, i] = N^{(r)}_{i,p}(u_a), \qquad u_0 \le u_a \le u_k,

    with ``r = derivative``. Vectorised: one ``searchsorted`` finds every parameter's knot
    span, the triangular Cox–de Boor scheme of :func:`nonzero_basis` computes the ``p + 1``
    functions that are nonzero there, and these are scattered into the dense matrix.

    The valid interval is the whole, closed knot range ``[u_0, u_k]``, so the functions can be
    plotted outside the trimmed domain too (only on the trimmed domain ``[u_p, u_{k-p}]`` do
    they sum to one). At an interior knot the values are the limits from the right; at
    ``u_k`` the last non-empty interval counts as closed, so there they are the limits from
    the left. The naive formula this matches is the recursion, column by column:
    ``basis_functions(knots, p, u)[:, i] == basis_function(knots, i, p, u)``; derivatives
    match the derivative of the recursion,

    .. math:: N'_{i,p}(u) = \frac{p}{u_{i+p} - u_i} N_{i,p-1}(u)
                         - \frac{p}{u_{i+p+1} - u_{i+1}} N_{i+1,p-1}(u)

    (applied ``r`` times, 0/0 taken as 0), which is what scipy's
    ``BSpline.basis_element(knots[i:i+p+2], extrapolate=False)`` computes too.

    Parameters
    ----------
    knots : (k+1,) array_like
        Non-decreasing knots.
    p : int
        Degree.
    u : float or array_like
        Parameters in ``[u_0, u_k]``; anything outside, NaN or infinite is a ``ValueError``.
    derivative : int, optional
        0 for the values, 1 for dN/du, 2 for d²N/du², and so on (0 above p).

    Returns
    -------
    N : float array of shape ``u.shape + (k-p,)``
        ``N[a, i] = N_{i,p}(u[a])`` (or its derivative): (N, k-p) for a 1-D ``u``, (k-p,) for
        a scalar.

    Examples
    --------
    >>> basis_functions([0, 1, 2, 3, 4], 1, [0.5, 1.5, 2.5])
    array([[0.5, 0. , 0. ],
           [0.5, 0.5, 0. ],
           [0. , 0.5, 0.5]])
    """
    t, p = _check_basis_args(knots, p)
    derivative = as_int(derivative, "derivative", minimum=0)
    x_in = as_parameters(u, (t[0], t[-1]))
    x = np.ascontiguousarray(x_in.ravel())
    out = basis_matrix(t, p, x, derivative, full=True)
    return out.reshape(x_in.shape + (t.size - p - 1,))


def span_basis(knots: NDArray[np.float64], p: int, x: NDArray[np.float64], derivative: int = 0,
               full: bool = False) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """Find each parameter's knot span, then the p+1 basis functions nonzero there: (spans, B).

    The one "spans, then nonzero basis" path of geolab: the curves, the surfaces and
    :func:`basis_functions` all go through it. ``x`` must be a checked 1-D float array on the
    trimmed domain ``[u_p, u_{k-p}]`` (or, with ``full``, on the whole knot range
    ``[u_0, u_k]``, where the knots are padded at both ends so that the scheme has the knots
    it reads). ``B[r, a]`` is N^(derivative)_{spans[a]-p+r, p}(x[a]), shape (p+1, N); with
    ``full``, rows naming a function outside 0 .. k-p-1 are zero and :func:`dense_basis`
    drops them.
    """
    k = knots.size - 1
    if full:
        lo, hi = nonempty_span_range(knots, 0, k)
        spans = find_spans(knots, x, lo, hi)
        padded = np.concatenate([np.full(p, knots[0]), knots, np.full(p, knots[-1])])
        return spans, nonzero_basis(padded, p, x, spans + p, derivative)
    lo, hi = nonempty_span_range(knots, p, k - p)
    spans = find_spans(knots, x, lo, hi)
    return spans, nonzero_basis(knots, p, x, spans, derivative)


def basis_matrix(knots: NDArray[np.float64], p: int, x: NDArray[np.float64], derivative: int = 0,
                 full: bool = False) -> NDArray[np.float64]:
    """The dense matrix ``N[a, i] = N^(derivative)_{i,p}(x[a])``, shape (N, k-p).

    :func:`span_basis` scattered by :func:`dense_basis`; ``x`` as there (checked, 1-D).
    """
    spans, B = span_basis(knots, p, x, derivative, full)
    return dense_basis(B, spans, p, knots.size - p - 1)


def dense_basis(B: NDArray[np.float64], spans: NDArray[np.intp], p: int,
                n_basis: int) -> NDArray[np.float64]:
    """Scatter the nonzero basis values of :func:`nonzero_basis` into a dense matrix.

    Parameters
    ----------
    B : (p+1, N) float array
        ``B[r, a]`` is N_{spans[a]-p+r, p} at the a-th parameter.
    spans : (N,) int array
    p : int
    n_basis : int
        Number of basis functions (columns); rows of ``B`` that name a function outside
        ``0 .. n_basis-1`` (those of padded knots) are dropped.

    Returns
    -------
    N : (N, n_basis) float array with ``N[a, i] = N_{i,p}`` at the a-th parameter.
    """
    out = np.zeros((spans.size, n_basis))
    cols = spans[None, :] - p + np.arange(p + 1)[:, None]  # (p+1, N) function indices
    rows = np.broadcast_to(np.arange(spans.size), cols.shape)
    keep = (cols >= 0) & (cols < n_basis)
    out[rows[keep], cols[keep]] = B[keep]
    return out


Piece = namedtuple("Piece", ["start", "end", "poly"])
Piece.__doc__ = """One polynomial piece of a basis function: ``poly`` (a sympy expression in u with
rational coefficients) on the interval [start, end] (sympy Rationals)."""


def _exact(value, name):
    """A knot as an exact sympy Rational (floats through their shortest decimal repr)."""
    import sympy

    if isinstance(value, sympy.Basic):
        if not value.is_Rational:
            raise ValueError(f"{name} must hold rational numbers, got {value!r}")
        return sympy.Rational(value)
    if isinstance(value, (numbers.Integral, Fraction)):
        return sympy.Rational(value)
    if isinstance(value, numbers.Real):
        return sympy.Rational(repr(float(value)))
    raise ValueError(f"{name} must hold numbers, got {value!r}")


@lru_cache(maxsize=256)
def _pieces(knots, i, p):
    """Exact pieces of N_{i,p} as {interval index j: sympy Poly in u over the rationals}."""
    import sympy

    u = sympy.Symbol("u")
    if p == 0:
        return {i: sympy.Poly(1, u, domain="QQ")} if knots[i] < knots[i + 1] else {}
    out: dict[int, Any] = {}  # interval index -> sympy Poly
    d1 = knots[i + p] - knots[i]
    d2 = knots[i + p + 1] - knots[i + 1]
    if d1 != 0:  # (u - u_i) / (u_{i+p} - u_i) N_{i,p-1}
        rise = sympy.Poly((u - knots[i]) / d1, u, domain="QQ")
        for j, e in _pieces(knots, i, p - 1).items():
            out[j] = out[j] + rise * e if j in out else rise * e
    if d2 != 0:  # (u_{i+p+1} - u) / (u_{i+p+1} - u_{i+1}) N_{i+1,p-1}
        fall = sympy.Poly((knots[i + p + 1] - u) / d2, u, domain="QQ")
        for j, e in _pieces(knots, i + 1, p - 1).items():
            out[j] = out[j] + fall * e if j in out else fall * e
    return {j: e for j, e in sorted(out.items()) if not e.is_zero}


def basis_pieces(knots: ArrayLike | Sequence[Any], i: int, p: int) -> list[Piece]:
    r"""The exact polynomial pieces of N_{i,p}, interval by interval.

    The recursion is carried out symbolically with rational arithmetic (sympy), exactly as the
    notes derive N_{0,1} and N_{0,2} by hand, so the coefficients are fractions, never floats.
    Knots given as floats are read through their decimal representation (0.1 becomes 1/10).

    Parameters
    ----------
    knots : sequence of numbers
        Non-decreasing knots (ints, Fractions, sympy Rationals or floats).
    i : int
        Index of the basis function.
    p : int
        Degree.

    Returns
    -------
    pieces : list of Piece(start, end, poly)
        One entry per non-empty interval of the support ``[u_i, u_{i+p+1}]``; ``poly`` is an
        expanded sympy expression in the symbol ``u``.

    Examples
    --------
    >>> [(str(a), str(b), str(e)) for a, b, e in basis_pieces([0, 1, 2, 3], 0, 2)]
    [('0', '1', 'u**2/2'), ('1', '2', '-u**2 + 3*u - 3/2'), ('2', '3', 'u**2/2 - 3*u + 9/2')]
    """
    t, p = _check_basis_args(knots, p)
    i = as_int(i, "i")
    n_basis = t.size - p - 1
    if not 0 <= i < n_basis:
        raise ValueError(f"i must lie in 0..{n_basis - 1} for {t.size} knots and p={p}, got {i}")
    exact = tuple(_exact(v, "knots") for v in np.asarray(knots, dtype=object).ravel())
    pieces = _pieces(exact, i, p)
    return [Piece(exact[j], exact[j + 1], e.as_expr()) for j, e in pieces.items()]
