r"""B-spline curves C(u) = Σ_i N_{i,p}(u) P_i on the trimmed domain.

Counting, as in the notes: k intervals (k+1 knots) carry k−p basis functions of degree p, so a
curve needs exactly k−p control points P_0 … P_n (n+1 = k−p). The curve is evaluated only on
the trimmed domain [u_p, u_{k−p}], where p+1 basis functions overlap on every interval and sum
to one; the p first and p last intervals are left out. The interface (properties, the call
``curve(u, derivative=r)``, ``basis``, ``sample``, tangent and normals) is the one shared with
NURBS curves, documented in :mod:`geolab.splines._curve`.

How a curve is evaluated fast, and accurately
---------------------------------------------
On one knot interval [x_s, x_s + h_s] a B-spline curve is a single polynomial of degree p. The
first time a curve is evaluated it converts itself, interval by interval, from the B-spline
form to a Taylor polynomial in the interval's own coordinate t = (u − x_s)/h_s ∈ [0, 1],

.. math:: C(u) = \sum_{m=0}^{p} a_{s,m}\, t^m, \qquad
          a_{s,m} = \frac{h_s^m}{m!} \sum_{r=0}^{p} N^{(m)}_{j-p+r,p}(x_s)\, P_{j-p+r},

where j is the knot span of interval s. The table h^m N^(m)/m! is computed by the Cox–de
Boor engine :func:`geolab.splines.basis.nonzero_basis` on the knots around the interval mapped to t,
so it depends neither on the knots' scale (1e-110 or 1e110 apart) nor on their offset (time
stamps near 1.7e9). Where the factors h^-m are representable they are folded into the
coefficients (then u − x_s is used directly, saving a multiplication). Evaluating takes an
interval look-up, a gather of the coefficients and p Horner steps, processed in blocks of
parameters whose work arrays are allocated once and stay in the processor's cache.

The power form is ill-conditioned when its coefficients are much larger than the curve (high
degree with oscillating points, very uneven knots). Horner's rule then loses about
Σ_m |a_{s,m}| roundings, where the B-spline form Σ_r N_{j-p+r,p}(u) P_{j-p+r} (a sum of
nonnegative weights) loses about one. So each interval carries the bound
Σ_m Σ_r |h^m N^(m)_{j-p+r,p}(x_s)/m!| |P_{j-p+r}|; where it exceeds ``POWER_FORM_KAPPA`` times
the interval's largest control point, the parameters of that interval are evaluated in the
B-spline form instead (derivatives alike, with the factors m!/(m−r)!). The choice depends on
the interval's own p+1 points only, so moving a point changes nothing outside its support. With this, values and derivatives stay
within a few times scipy's ``BSpline`` error measured against exact rational arithmetic, for
degrees 0–10 and knot spacings from 1e-100 to 1e100 (the tests check it with
``fractions.Fraction``), while the common case (a cubic) keeps the fast power form.

At a knot the result is exactly the B-spline sum there (t is 0), so a control point has
exactly no effect outside its support; the right end of the domain, the one point taken from
the left, is stored exactly too.
"""

from __future__ import annotations

from collections import namedtuple
from math import factorial
from typing import TYPE_CHECKING

import numpy as np

from ..checks import as_degree, as_points, as_spline_knots
from ._curve import Curve, Segment, _frozen
from .basis import nonzero_basis
from .knots import IntervalLocator, nonempty_span_range

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["BSplineCurve", "Segment"]


#: Parameters are evaluated in blocks of this many: large enough that numpy's per-call overhead
#: is small, small enough that the block's work arrays stay in the processor's cache.
_BLOCK = 8192

#: An interval is evaluated in the power form only if that form's rounding-error bound,
#: Σ_m Σ_r |h^m N^(m)_{j-p+r,p}(x_s) / m!| |P_{j-p+r}|, is at most this many times the
#: largest of the interval's p+1 control points (coordinate by coordinate); beyond it (high
#: degrees with oscillating points, very uneven knots) the B-spline form
#: Σ_r N_{j-p+r,p}(u) P_{j-p+r} is used, which loses only about one rounding. 16 keeps every
#: interval of a cubic on uniform knots (bound 16/3) in the fast form.
POWER_FORM_KAPPA = 16.0

#: The factors h^-m are folded into the coefficients only if all lie in this range (so that
#: folding neither overflows nor pushes coefficients towards the subnormal numbers).
_FOLD_RANGE = (1e-200, 1e200)

_PowerForm = namedtuple(
    "_PowerForm", ["coefficients", "folded", "end", "direct", "values", "derivative"]
)


def _bspline_form(knots, p, u, spans, values, derivative):
    """Σ_r N^(derivative)_{j-p+r,p}(u) values_{j-p+r} on the given spans: (N, e)."""
    B = nonzero_basis(knots, p, u, spans, derivative)
    out = B[0][:, None] * values[spans - p]
    for r in range(1, p + 1):
        out += B[r][:, None] * values[spans - p + r]
    return out


class _KnotTables:
    """What evaluation needs from the knots and the degree alone, computed once.

    Shared by every curve with the same knots and degree (``with_points`` passes it on), so that
    moving a control point does not redo it.
    """

    def __init__(self, knots, p, lo, hi):
        #: the knot span j of each non-empty interval s of the domain
        self.spans = lo + np.flatnonzero(np.diff(knots[lo : hi + 2]) > 0)
        #: the distinct knots of the domain, x_0 < ... < x_m (m = number of intervals)
        self.breaks = np.append(knots[self.spans], knots[hi + 1])
        self.locator = IntervalLocator(self.breaks)
        #: the control-point indices j-p .. j of each interval, shape (m, p+1)
        self.windows = self.spans[:, None] - p + np.arange(p + 1)
        #: the width h_s of each interval and its reciprocal
        self.widths = np.diff(self.breaks)
        self.inverse_widths = 1.0 / self.widths
        # The knots u_{j-p} .. u_{j+p+1} around each interval, in the interval's own coordinate
        # t = (u - x_s) / h_s (so the interval is [0, 1] whatever the knots' scale and offset),
        # laid end to end: interval s owns entries s*(2p+2) .. s*(2p+2) + 2p+1, its span is at
        # s*(2p+2) + p.
        m = self.spans.size
        around = self.spans[:, None] - p + np.arange(2 * p + 2)
        local = (knots[around] - self.breaks[:-1, None]) / self.widths[:, None]
        local_spans = np.arange(m) * (2 * p + 2) + p
        zero = np.zeros(m)
        # taylor[s, m, r] = h_s^m N^(m)_{j-p+r,p}(x_s) / m!: the m-th Taylor coefficient in t.
        # Multiplying it with the interval's p+1 control points gives the coefficients a_{s,m}
        # of C(u) = sum_m a_{s,m} t^m.
        self.taylor = np.stack(
            [
                nonzero_basis(local.ravel(), p, zero, local_spans, d).T / factorial(d)
                for d in range(p + 1)
            ],
            axis=1,
        )
        self._derived = {}
        #: the basis functions (row m: m-th derivatives) at the right end, from the left
        end = self.breaks[-1:]
        with np.errstate(over="ignore", invalid="ignore"):
            self.end_basis = np.stack(
                [nonzero_basis(knots, p, end, self.spans[-1:], d)[:, 0] for d in range(p + 1)]
            )


    def derived(self, derivative):
        """The tables of the ``derivative``-th derivative's power form (cached).

        ``taylor`` (m, p+1-r, p+1): the Taylor table times m!/(m-r)! (powers m >= r) and
        h^-r, so that it gives the derivative's coefficients in t; ``fold`` (m, p+1-r): the
        factors h^-(m-r) that turn coefficients in t into coefficients in u - x_s, and
        ``unfold`` (m,) the factors h^-r alone; ``bound_gain`` (m, 2, p+1): the sums over m
        of |taylor| m!/(m-r)!, and r! |taylor[:, r]|, for the error bounds;
        ``foldable``: whether every factor of ``fold`` lies in ``_FOLD_RANGE``;
        ``never_direct``: whether no values can make an interval need the B-spline form.
        """
        if derivative not in self._derived:
            p = self.taylor.shape[1] - 1
            orders = np.arange(derivative, p + 1)
            falling = np.array(
                [factorial(m) // factorial(m - derivative) for m in orders], float
            )
            table = self.taylor[:, orders] * falling[None, :, None]
            with np.errstate(over="ignore", under="ignore", invalid="ignore"):
                unfold = self.inverse_widths**derivative
                fold = unfold[:, None] * self.inverse_widths[:, None] ** (orders - derivative)
            bound = np.abs(table).sum(axis=1)[:, None, :]
            gain = factorial(derivative) * np.abs(self.taylor[:, derivative])[:, None, :]
            foldable = bool(np.all(np.isfinite(fold)) and np.all(fold >= _FOLD_RANGE[0])
                            and np.all(fold <= _FOLD_RANGE[1]))
            # bound <= Σ_r bound[s, r] * (the interval's largest value): if that sum stays
            # within POWER_FORM_KAPPA on every interval, no values can make one ill-conditioned
            never_direct = bool(np.all(bound.sum(axis=-1) <= POWER_FORM_KAPPA))
            bound_gain = np.concatenate([bound, gain], axis=1)
            self._derived[derivative] = _Derived(table, fold, unfold, bound_gain, foldable,
                                                 never_direct)
        return self._derived[derivative]


_Derived = namedtuple(
    "_Derived", ["taylor", "fold", "unfold", "bound_gain", "foldable", "never_direct"]
)


class BSplineCurve(Curve):
    r"""A B-spline curve C(u) = Σ_{i=0}^{n} N_{i,p}(u) P_i.

    Parameters
    ----------
    P : (n+1, d) array_like
        Control points as rows, in any dimension d.
    p : int
        Degree (the notes' "order p"; 3 is cubic).
    knots : (k+1,) array_like, optional
        Non-decreasing knots with ``k - p == n + 1``. The default is the notes' uniform
        ``0, 1, ..., k`` with ``k = n + 1 + p``.

    Attributes
    ----------
    P, p, knots : as given (copies, read-only)
    domain : (float, float)
        The trimmed domain ``(u_p, u_{k-p})``: ``curve(u)`` accepts exactly ``a <= u <= b``.
    n_segments : int
        Number of non-empty knot intervals in the domain (segments s_0, s_1, ...).

    Notes
    -----
    ``curve(u)`` is valid on the closed domain ``u_p <= u <= u_{k-p}``. At an interior knot it
    takes the polynomial of the interval to the right (the limit from the right, as
    scipy's ``BSpline`` does), and at the right end of the domain the one to the left. The
    naive formula the fast evaluation matches is

    ``C(u) = sum(basis_function(knots, i, p, u) * P[i] for i in range(n + 1))``

    (and its derivatives, with the derivatives of N_{i,p}). The module docstring explains how
    the evaluation is organised (piecewise power form, blocks).

    Examples
    --------
    >>> curve = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], p=3)
    >>> curve.knots
    array([0., 1., 2., 3., 4., 5., 6., 7.])
    >>> curve.domain
    (3.0, 4.0)
    >>> curve(3.5)
    array([2.        , 1.91666667])
    """

    def __init__(self, P: ArrayLike, p: int, knots: ArrayLike | None = None) -> None:
        self._p = as_degree(p)
        pts = as_points(P)
        t, self._domain = as_spline_knots(knots, pts.shape[0], self._p)
        self._P = _frozen(pts)
        self._knots = _frozen(t)
        k = t.size - 1
        self._spans = nonempty_span_range(t, self._p, k - self._p)
        self._spline = self  # the curve owning the knots and tables (see Curve)
        self._tables: _KnotTables | None = None  # built on first evaluation
        self._coefficients: dict[int, _PowerForm | None] = {}  # derivative order -> power form of C

    def with_points(self, P: ArrayLike) -> BSplineCurve:
        """The same curve (degree, knots) with other control points of the same count.

        ``P`` has this curve's number of points, in any dimension d; it is checked and copied.
        The knots and the tables that depend only on them are shared with this curve, not
        copied or checked again, so dragging a control point (a new curve per frame) costs
        only the new points' coefficients. (The one meaning of ``with_points`` on every
        spline class, see :mod:`geolab`.)
        """
        pts = as_points(P, n_expected=self._P.shape[0])
        return self._replace_points(pts)

    def _replace_points(self, pts):
        """This curve with the checked (n+1, e) points ``pts``: the knots, their checks and
        their tables are shared, not redone."""
        curve = object.__new__(type(self))
        curve.__dict__.update(self.__dict__)
        curve._P = _frozen(pts)
        curve._spline = curve
        curve._coefficients = {}
        return curve

    def _knot_tables(self):
        if self._tables is None:
            self._tables = _KnotTables(self._knots, self._p, *self._spans)
        return self._tables

    def _power_form(self, values, derivative):
        """Σ_i N^(derivative)_{i,p}(u) values_i as one polynomial per interval.

        Returns a :class:`_PowerForm`, or None if the derivative exceeds p (the result is then
        zero). The coefficients are stored highest power first (the order Horner's rule reads
        them), as a (p+1-derivative, e, m) array, in the interval's own coordinate
        t = (u - x_s)/h_s or, when that scaling is representable without overflow or
        underflow, folded into the coefficients so that s = u - x_s is used directly. The
        intervals where the power form would lose more than ``POWER_FORM_KAPPA`` times the
        rounding of the values are marked for the B-spline form instead.
        """
        if derivative > self._p:
            return None
        tables = self._knot_tables()
        p = self._p
        with np.errstate(over="ignore", invalid="ignore"):
            end = tables.end_basis[derivative] @ values[tables.windows[-1]]
        window = values[tables.windows]  # (m, p+1, e)
        # a[s, m, :] = Σ_r taylor[s, m, r] values[j_s - p + r, :]: C(u) = Σ_m a_m t^m, and
        # differentiated r times, a_m t^m -> a_m m!/(m - r)! t^(m-r) / h^r; the table holds
        # these factors already.
        derived = tables.derived(derivative)
        b = np.matmul(derived.taylor, window)
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            c = b * derived.fold[:, :, None]
        # (whether to fold depends on the knots alone, so a change of one control point
        # changes nothing outside its support; overflowing values fall back to t)
        folded = derived.foldable and bool(np.isfinite(c).all())
        coefficients = c if folded else b * derived.unfold[:, None, None]
        # Rounding-error bound of the power form: Σ_m Σ_r |coefficient table| |values|, in
        # the interval's coordinate t. The B-spline form's error is about one rounding of the
        # larger of the interval's largest value and Σ_r |N^(r)| |values|; where the power
        # form's bound exceeds POWER_FORM_KAPPA of those, that interval uses the B-spline form.
        # (Each interval decides from its own p+1 values, so that moving a control point
        # changes nothing outside its support, not even the rounding.)
        direct = None
        if values.size and not derived.never_direct:
            magnitude = np.abs(window)
            size = magnitude.max(axis=1)  # (m, e)
            bound, gain = np.matmul(derived.bound_gain, magnitude).transpose(1, 0, 2)
            marked = np.any(bound > POWER_FORM_KAPPA * np.maximum(size, gain), axis=1)
            if marked.any():
                direct = marked
        coefficients = np.ascontiguousarray(coefficients[:, ::-1].transpose(1, 2, 0))
        return _PowerForm(coefficients, folded, end, direct, values, derivative)

    def _evaluate(self, u, power_form, dimension):
        """Evaluate a power form (from :meth:`_power_form`) at the 1-D float array ``u``."""
        if power_form is None or u.size == 0:
            return np.zeros((u.size, dimension))
        coefficients = power_form.coefficients
        out = np.empty((u.size, dimension))
        tables = self._knot_tables()
        locate, left, b = tables.locator.locate, tables.breaks, self._domain[1]
        inverse_widths = None if power_form.folded else tables.inverse_widths
        direct = power_form.direct
        n_terms = coefficients.shape[0]
        rows = coefficients.reshape(n_terms * dimension, -1)  # one row per (power, coordinate)
        block = min(_BLOCK, u.size)
        s = np.empty(block)  # u - x_s (or (u - x_s)/h_s), the offset of u in its interval
        scratch = np.empty(block) if inverse_widths is not None else None
        terms = np.empty((n_terms, dimension, block))  # gathered coefficients, then the sum
        for start in range(0, u.size, block):
            stop = min(start + block, u.size)
            n = stop - start
            ub, sb, tb = u[start:stop], s[:n], terms[:, :, :n]
            intervals = locate(ub, sb)
            # The intervals are valid indices by construction, so take's bounds check
            # (mode="raise") is skipped: mode="clip" gathers about twice as fast.
            left.take(intervals, out=sb, mode="clip")
            np.subtract(ub, sb, out=sb)
            if inverse_widths is not None and scratch is not None:  # both or neither
                sb *= inverse_widths.take(intervals, out=scratch[:n], mode="clip")
            for row, dest in zip(rows, tb.reshape(n_terms * dimension, n)):
                row.take(intervals, out=dest, mode="clip")
            acc = tb[0]  # Horner: ((c_p s + c_{p-1}) s + ...) s + c_0, in place
            for r in range(1, n_terms):
                acc *= sb
                acc += tb[r]
            for k in range(dimension):  # column by column: faster than copying acc.T at once
                out[start:stop, k] = acc[k]
            if direct is not None:
                picked = np.flatnonzero(direct[intervals])
                if picked.size:
                    spans = tables.spans[intervals[picked]]
                    out[start + picked] = _bspline_form(
                        self._knots, self._p, ub[picked], spans, power_form.values,
                        power_form.derivative)
            at_end = ub == b
            if at_end.any():
                out[start:stop][at_end] = power_form.end
        return out

    def _values(self, x, derivative):
        """C^(derivative) at the checked 1-D float array x: (N, d), from the cached power form."""
        if derivative not in self._coefficients:
            self._coefficients[derivative] = self._power_form(self._P, derivative)
        return self._evaluate(x, self._coefficients[derivative], self.dimension)

    def _combine(self, x, derivative, values):
        """Σ_i N^(derivative)_{i,p}(x) values_i for a checked 1-D ``x`` and any (n+1, e) values.

        Used for quantities other than P on the same knots; ``values`` must have one row per
        control point. Not cached (the call's own P is).
        """
        values = np.asarray(values, dtype=float)
        return self._evaluate(x, self._power_form(values, derivative), values.shape[1])
