"""Accuracy on any knots: geolab against exact rational arithmetic, side by side with scipy.

The reference is the curve evaluated exactly: the float knots, points, weights and parameters
are read as ``fractions.Fraction`` (every float is a rational number) and de Boor's algorithm
runs in rational arithmetic, so it has no rounding at all. Derivatives come from the exact
derivative curve (control points p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1})). The same inputs
go to scipy's ``BSpline``; geolab's error must stay within ``RATIO`` times scipy's, both
measured relative to the largest control point of the curve evaluated (for a derivative, of
the exact derivative curve), with one rounding unit as the floor of scipy's error (scipy may be
exact by luck at every sampled parameter).
"""

from fractions import Fraction

import numpy as np
import pytest
from _exact import exact_de_boor
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from geolab import BSplineCurve, NurbsCurve

RATIO = 32
EPS = np.finfo(float).eps


# -- exact reference ----------------------------------------------------------------------------
def exact_control_points(knots, P, p, derivative):
    """The knots, points and degree of the exact ``derivative``-th derivative curve."""
    t = [Fraction(float(x)) for x in knots]
    Q = [[Fraction(float(x)) for x in row] for row in np.asarray(P)]
    q = p
    for _ in range(derivative):
        if q == 0:
            return t, [[Fraction(0)] * len(Q[0])] * len(Q), 0
        Q = [
            [
                q * (b - a) / (t[i + q + 1] - t[i + 1]) if t[i + q + 1] != t[i + 1] else Fraction(0)
                for a, b in zip(Q[i], Q[i + 1])
            ]
            for i in range(len(Q) - 1)
        ]
        t, q = t[1:-1], q - 1
    return t, Q, q


def exact_curve(knots, P, p, u, derivative=0):
    """Rows of exact points (lists of Fractions) and the largest |control point| of the curve."""
    t, Q, q = exact_control_points(knots, P, p, derivative)
    scale = max(abs(c) for row in Q for c in row)
    return [exact_de_boor(t, Q, q, x) for x in u], scale


def error(approx, exact, scale):
    """max |approx - exact| / scale, computed exactly (inf if approx is not finite)."""
    approx = np.asarray(approx, dtype=float)
    if not np.all(np.isfinite(approx)):
        return np.inf
    if scale == 0:
        scale = Fraction(1)
    worst = max(
        abs(Fraction(float(a)) - e)
        for row_a, row_e in zip(approx, exact)
        for a, e in zip(row_a, row_e)
    )
    return float(worst / scale)


# -- random curves on any knots ---------------------------------------------------------------
@st.composite
def scaled_curves(draw, max_p=10):
    """A curve of degree 0..max_p on random knots of spacing 10^e, e in [-100, 100].

    Gaps between knots mix 0 (repeated knots, multiplicity at most p+1), uneven widths up to a
    factor 1e4 apart, an optional large offset (time stamps), and points of any sign.
    """
    p = draw(st.integers(0, max_p))
    n_points = draw(st.integers(p + 1, p + 5))
    k = n_points + p
    seed = draw(st.integers(0, 2**32 - 1))
    exponent = draw(st.integers(-100, 100))
    rng = np.random.default_rng(seed)
    gaps = rng.choice([0.0, 1.0, 1.0, 3.0, 0.01, 100.0], size=k) * rng.uniform(0.5, 1.5, k)
    # no run of zero gaps longer than p (multiplicity <= p+1), and a non-empty domain
    run = 0
    for i in range(k):
        run = run + 1 if gaps[i] == 0 else 0
        if run > p:
            gaps[i], run = 1.0, 0
    gaps[p] = max(gaps[p], 0.5)
    knots = np.concatenate([[0.0], np.cumsum(gaps)]) * 10.0**exponent
    if draw(st.booleans()):
        knots = knots + 1e3 * knots[-1]  # far from zero, as time stamps are
    P = rng.standard_normal((n_points, 2)) * 10.0 ** draw(st.integers(-3, 5))
    curve = BSplineCurve(P, p, knots)
    a, b = curve.domain
    inside = curve.knots[(curve.knots >= a) & (curve.knots <= b)]
    # (the right end b itself is checked apart, in test_the_right_end_is_the_left_limit:
    # scipy returns 0 there when the knot at b is repeated)
    u = np.concatenate([rng.uniform(a, b, 12), inside[inside < b], [a]])
    return curve, np.clip(u, a, b)


def scipy_curve(curve, values, u, derivative):
    return BSpline(curve.knots, values, curve.p, extrapolate=False)(u, nu=derivative)


def check_against_scipy(curve, u, derivative, require=assume):
    exact, scale = exact_curve(curve.knots, curve.P, curve.p, u, derivative)
    with np.errstate(over="ignore", invalid="ignore"):
        ours = error(curve(u, derivative=derivative), exact, scale)
        theirs = error(scipy_curve(curve, curve.P, u, derivative), exact, scale)
    require(np.isfinite(theirs))  # the reference must work
    assert ours <= RATIO * max(theirs, EPS), (
        f"p={curve.p}, knots {curve.knots[0]:.3g}..{curve.knots[-1]:.3g}: error {ours:.2e}, "
        f"scipy's {theirs:.2e} (allowed {RATIO}x)"
    )
    return ours, theirs


@pytest.mark.parametrize("derivative", [0, 1, 2])
@given(case=scaled_curves())
def test_bspline_within_a_few_times_scipy_error_against_exact_arithmetic(case, derivative):
    check_against_scipy(*case, derivative)


@pytest.mark.parametrize("derivative", [0, 1])
@given(case=scaled_curves())
def test_the_right_end_is_the_left_limit(case, derivative):
    curve, _ = case
    b = curve.domain[1]
    exact, scale = exact_curve(curve.knots, curve.P, curve.p, [b], derivative)
    with np.errstate(over="ignore", invalid="ignore"):
        ours = error(curve(np.array([b]), derivative=derivative), exact, scale)
    assert ours <= RATIO * EPS, (ours, curve.p)


def _must(condition):
    assert condition


@pytest.mark.parametrize("p", range(11))
def test_every_degree_at_every_scale(p):
    """Degrees 0..10 at spacings 1e-100 .. 1e100, oscillating points (the hard case for the
    power form), values and two derivatives."""
    rng = np.random.default_rng(p)
    for exponent in (-100, -37, 0, 41, 100):
        gaps = rng.choice([1.0, 0.01, 100.0], size=2 * p + 4) * rng.uniform(0.5, 1.5, 2 * p + 4)
        knots = np.concatenate([[0.0], np.cumsum(gaps)]) * 10.0**exponent
        n = knots.size - p - 1
        P = np.column_stack([(-1.0) ** np.arange(n), rng.standard_normal(n)])
        curve = BSplineCurve(P, p, knots)
        u = np.linspace(*curve.domain, 9)
        for derivative in (0, 1, 2):
            check_against_scipy(curve, u, derivative, require=_must)


@given(case=scaled_curves(max_p=6), weights_seed=st.integers(0, 2**32 - 1))
def test_nurbs_quotient_within_a_few_times_scipy_error(case, weights_seed):
    bspline, u = case
    w = np.random.default_rng(weights_seed).uniform(0.2, 5.0, len(bspline.P))
    curve = NurbsCurve(bspline.P, w, bspline.p, bspline.knots)
    Pw = curve.homogeneous_points
    # exact: the homogeneous curve A = (w P, w) exactly, then C = A_P / A_w and
    # C' = (A'_P - A'_w C) / A_w, all in rational arithmetic
    A, _ = exact_curve(curve.knots, Pw, curve.p, u)
    dA, _ = exact_curve(curve.knots, Pw, curve.p, u, 1)
    C = [[c / a[-1] for c in a[:-1]] for a in A]
    dC = [
        [(dc - da[-1] * c) / a[-1] for dc, c in zip(da[:-1], row)] for a, da, row in zip(A, dA, C)
    ]
    scale = max(abs(Fraction(float(x))) for x in curve.P.ravel())
    d_scale = max(abs(c) for row in dC for c in row)
    # scipy, the same way in floating point
    sA = scipy_curve(curve, Pw, u, 0)
    sdA = scipy_curve(curve, Pw, u, 1)
    assume(np.all(np.isfinite(sA)) and np.all(np.isfinite(sdA)))  # the reference must work
    sC = sA[:, :-1] / sA[:, -1:]
    sdC = (sdA[:, :-1] - sdA[:, -1:] * sC) / sA[:, -1:]
    for ours, theirs, exact, size in (
        (curve(u), sC, C, scale),
        (curve(u, derivative=1), sdC, dC, d_scale),
    ):
        e_ours, e_theirs = error(ours, exact, size), error(theirs, exact, size)
        assert e_ours <= RATIO * max(e_theirs, EPS), (e_ours, e_theirs, curve.p)


# -- the cases of the issue ---------------------------------------------------------------------
def test_degree_9_on_a_knot_vector_with_a_short_first_interval():
    P = [[(-1.0) ** i] for i in range(11)]
    knots = np.r_[np.zeros(10), [0.01], np.ones(10)]
    curve = BSplineCurve(P, 9, knots)
    exact, _ = exact_curve(knots, P, 9, [0.999])
    assert float(exact[0][0]) == 0.9819636890853872  # the value the issue quotes
    assert error(curve([0.999]), exact, 1) <= 4 * EPS


@pytest.mark.parametrize("scale", [1e-110, 1e110])
def test_knots_at_extreme_scales(scale):
    P = np.random.default_rng(0).standard_normal((4, 3))
    knots = scale * np.arange(8.0)
    curve = BSplineCurve(P, 3, knots)
    u = scale * np.array([3.0, 3.25, 3.5, 3.9, 4.0])
    exact, size = exact_curve(knots, P, 3, u)
    theirs = error(scipy_curve(curve, P, u, 0), exact, size)
    assert error(curve(u), exact, size) <= RATIO * max(theirs, EPS)
    # derivatives too, relative to the derivative curve's control points
    exact1, size1 = exact_curve(knots, P, 3, u, 1)
    assert error(curve(u, derivative=1), exact1, size1) <= RATIO * max(
        error(scipy_curve(curve, P, u, 1), exact1, size1), EPS
    )


def test_knots_with_a_large_offset_accept_a_parameter_one_ulp_past_the_end():
    knots = 1.7e9 + np.arange(8.0)
    curve = BSplineCurve(np.arange(8.0).reshape(4, 2), 3, knots)
    a, b = curve.domain
    np.testing.assert_array_equal(curve(np.nextafter(b, np.inf)), curve(b))
    np.testing.assert_array_equal(curve(np.nextafter(a, -np.inf)), curve(a))
    with pytest.raises(ValueError, match="^u"):
        curve(b + 1e-3)
