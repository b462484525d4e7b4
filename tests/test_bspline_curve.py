"""B-spline curves: the notes' counting and cubic example, properties, scipy cross-checks.

The fast evaluation (piecewise power form, in blocks) is compared with the naive sum
Σ_i N_{i,p}(u) P_i built from the recursion :func:`geolab.splines.basis.basis_function`, with scipy's
``BSpline`` (values and derivatives) and with finite differences.
"""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from geolab import BSplineCurve, basis_function, clamped_knots, uniform_knots
from geolab.splines.bspline_curve import _BLOCK


# -- random curves ----------------------------------------------------------------------------
@st.composite
def curves(draw, max_p=4, dimension=None):
    """A curve on non-uniform knots with repeated knots (interior multiplicity <= p).

    Breakpoints are multiples of 1/4 with uneven gaps; the end knots may be repeated up to p+1
    times (clamped), interior ones up to p times, so the curve is continuous.
    """
    p = draw(st.integers(0, max_p))
    n_breaks = draw(st.integers(2, 9))
    gaps = draw(st.lists(st.integers(1, 9), min_size=n_breaks - 1, max_size=n_breaks - 1))
    breaks = [Fraction(draw(st.integers(-8, 8)), 4)]
    for g in gaps:
        breaks.append(breaks[-1] + Fraction(g, 4))
    mult = [draw(st.integers(1, p + 1))]
    mult += [draw(st.integers(1, max(p, 1))) for _ in breaks[1:-1]]
    mult += [draw(st.integers(1, p + 1))]
    knots = [b for b, m in zip(breaks, mult) for _ in range(m)]
    while not (len(knots) - 1 > 2 * p and knots[len(knots) - 1 - p] > knots[p]):
        knots.append(knots[-1] + Fraction(draw(st.integers(1, 6)), 4))
    t = np.array([float(v) for v in knots])
    d = dimension or draw(st.integers(1, 3))
    seed = draw(st.integers(0, 2**32 - 1))
    P = np.random.default_rng(seed).uniform(-5, 5, size=(t.size - p - 1, d))
    return BSplineCurve(P, p, t)


def parameters(curve, n=61, seed=0):
    """Evenly spread parameters, the knots in the domain and random ones, unsorted."""
    a, b = curve.domain
    t = curve.knots
    rng = np.random.default_rng(seed)
    return np.concatenate(
        [np.linspace(a, b, n), t[(t >= a) & (t <= b)], rng.uniform(a, b, n)[::-1]]
    )


def naive(curve, u):
    """C(u) = Σ_i N_{i,p}(u) P_i with the recursive N_{i,p}.

    With interior multiplicity <= p every N_{i,p} (p >= 1) is continuous, so the recursion's
    right-hand value at the domain's right end is also the curve's left-hand one; for p = 0
    the domain is the whole knot range, closed at its end by the recursion itself.
    """
    t, p = curve.knots, curve.p
    N = np.stack([basis_function(t, i, p, u) for i in range(curve.P.shape[0])], axis=-1)
    return N @ curve.P


def scipy_reference(curve, u, nu=0):
    """scipy's BSpline on the same knots and points, with the right end taken from the left.

    scipy returns 0 at the right end t[n] of its base interval when t[n-1] == t[n] (it lands
    on the empty interval there); the limit from the left, which geolab returns at the
    domain's end, is the value just below it.
    """
    b = curve.domain[1]
    x = np.where(u == b, np.nextafter(b, -np.inf), u)
    return BSpline(curve.knots, curve.P, curve.p, extrapolate=False)(x, nu=nu)


def scale(curve):
    return max(1.0, float(np.abs(curve.P).max()))


# -- the notes' numbers -------------------------------------------------------------------------
def test_the_notes_cubic_example():
    # 10 intervals, cubic: 10 - 3 = 7 control points, domain trimmed to [3, 7]
    P = np.array([[0, 0], [1, 2], [2, 3], [4, 3], [5, 1], [6, 0], [8, 1]], float)
    curve = BSplineCurve(P, 3)
    np.testing.assert_array_equal(curve.knots, uniform_knots(10))
    assert curve.knots.size - 1 == 10 and P.shape[0] == 10 - 3
    assert curve.domain == (3.0, 7.0)
    assert curve.n_segments == 4
    s0 = curve.segment(0)
    assert s0.interval == (3.0, 4.0)
    np.testing.assert_array_equal(s0.indices, [0, 1, 2, 3])
    for j in range(4):
        assert curve.segment(j).interval == (3.0 + j, 4.0 + j)
        np.testing.assert_array_equal(curve.segment(j).indices, np.arange(j, j + 4))


def test_counting_k_intervals_need_k_minus_p_control_points():
    # the notes: k = 6 intervals, p = 3 -> 3 basis functions, hence 3 control points
    assert uniform_knots(6).size - 1 - 3 == 3
    with pytest.raises(ValueError, match="P"):
        BSplineCurve(np.zeros((4, 2)), 3, uniform_knots(6))
    for k, p in [(7, 3), (10, 3), (5, 2), (3, 1)]:
        curve = BSplineCurve(np.zeros((k - p, 2)), p, uniform_knots(k))
        assert curve.P.shape[0] == k - p
        assert curve.domain == (float(p), float(k - p))


def test_local_control_moving_one_point_changes_only_its_support():
    P = np.array([[0, 0], [1, 2], [2, 3], [4, 3], [5, 1], [6, 0], [8, 1]], float)
    curve = BSplineCurve(P, 3)
    u = np.linspace(*curve.domain, 401)
    for i in range(P.shape[0]):
        Q = P.copy()
        Q[i] += [0.5, -1.0]
        moved = np.any(curve.with_points(Q)(u) != curve(u), axis=1)
        t = curve.knots
        inside = (u > t[i]) & (u < t[i + 4])
        np.testing.assert_array_equal(moved, inside)


# -- properties (hypothesis) -------------------------------------------------------------------
@given(curves())
def test_fast_evaluation_matches_the_naive_sum(curve):
    u = parameters(curve)
    np.testing.assert_allclose(curve(u), naive(curve, u), rtol=0, atol=1e-13 * scale(curve))


@given(curves(), st.integers(0, 3))
def test_local_support_of_each_control_point(curve, i_seed):
    i = i_seed % curve.P.shape[0]
    Q = curve.P.copy()
    Q[i] += 1.0
    u = parameters(curve)
    changed = np.any(curve.with_points(Q)(u) != curve(u), axis=1)  # exactly unchanged
    t, p = curve.knots, curve.p
    assert not np.any(changed & ((u < t[i]) | (u > t[i + p + 1])))


@given(curves(dimension=3), st.integers(0, 2**32 - 1))
def test_affine_invariance(curve, seed):
    rng = np.random.default_rng(seed)
    A = rng.uniform(-2, 2, size=(3, 3))
    b = rng.uniform(-5, 5, size=3)
    u = parameters(curve)
    mapped = curve.with_points(curve.P @ A.T + b)
    tol = 1e-12 * scale(curve) * max(1.0, np.abs(A).max()) + 1e-12 * np.abs(b).max()
    np.testing.assert_allclose(mapped(u), curve(u) @ A.T + b, rtol=0, atol=tol)


@given(curves())
def test_constant_control_points_give_a_constant_curve(curve):
    c = np.arange(1.0, curve.dimension + 1)
    u = parameters(curve)
    flat = curve.with_points(np.tile(c, (curve.P.shape[0], 1)))
    np.testing.assert_allclose(flat(u), np.broadcast_to(c, (u.size, c.size)), atol=1e-13)
    np.testing.assert_allclose(flat(u, derivative=1), 0.0, atol=1e-11)


@given(curves(), st.sampled_from([0, 1, 2, 3]))
def test_values_and_derivatives_agree_with_scipy(curve, nu):
    u = parameters(curve)
    ref = scipy_reference(curve, u, nu)
    got = curve(u, derivative=nu)
    if nu > curve.p:
        assert np.all(got == 0)
        return
    tol = 1e-12 * max(scale(curve), np.abs(ref).max())
    np.testing.assert_allclose(got, ref, rtol=0, atol=tol)


@given(curves(max_p=4))
def test_first_derivative_agrees_with_central_differences(curve):
    a, b = curve.domain
    h = 1e-6
    t = curve.knots
    u = np.linspace(a, b, 101)[1:-1]
    u = u[np.min(np.abs(u[:, None] - t[None, :]), axis=1) > 1e-3]
    fd = (curve(u + h) - curve(u - h)) / (2 * h)
    d1 = curve(u, derivative=1)
    np.testing.assert_allclose(d1, fd, rtol=0, atol=1e-6 * max(1.0, np.abs(d1).max()))


@given(curves(), st.integers(1, 3))
def test_other_values_on_the_same_knots(curve, e):
    # the combination used for quantities other than P (e.g. homogeneous coordinates)
    u = np.sort(parameters(curve))
    u = u[u < curve.domain[1]]  # scipy gives 0 at the end when the knot there is repeated
    values = np.random.default_rng(e).standard_normal((curve.P.shape[0], e))
    # independent reference: scipy's derivative of the B-spline with these coefficients
    expected = BSpline(curve.knots, values, curve.p, extrapolate=False)(u, nu=1)
    scale = max(1.0, np.abs(expected).max())
    np.testing.assert_allclose(curve._combine(u, 1, values), expected, rtol=0, atol=1e-12 * scale)


# -- evaluation details ---------------------------------------------------------------------
def test_the_domain_is_closed_and_the_right_end_is_the_left_limit():
    P = np.array([[0.0], [1.0], [3.0], [2.0], [5.0]])
    curve = BSplineCurve(P, 2)  # uniform knots 0..7, domain [2, 5]
    a, b = curve.domain
    ref = BSpline(curve.knots, P, 2, extrapolate=False)
    np.testing.assert_allclose(curve([a, b]), ref([a, b]), atol=1e-14)
    np.testing.assert_allclose(curve(b, 1), ref(b, nu=1), atol=1e-13)
    # a parameter a rounding error past an end is taken as the end
    np.testing.assert_allclose(curve(b + 1e-15), curve(b), atol=1e-14)


def test_clamped_curves_interpolate_their_end_points():
    P = np.array([[0.0, 0.0], [1.0, 3.0], [4.0, 3.0], [5.0, 0.0], [7.0, 1.0]])
    for p in range(1, 5):
        curve = BSplineCurve(P, p, clamped_knots(5, p))
        np.testing.assert_allclose(curve([0.0, 1.0]), P[[0, -1]], atol=1e-14)


def test_shapes():
    curve = BSplineCurve(np.arange(12.0).reshape(6, 2), 2)
    a, b = curve.domain
    assert curve(a).shape == (2,)
    assert curve([a, b]).shape == (2, 2)
    assert curve(np.full((3, 4), a)).shape == (3, 4, 2)
    assert curve(np.array([])).shape == (0, 2)
    assert curve(a, derivative=5).shape == (2,)
    u, C = curve.sample(7)  # 7 points in all, counted like the plots
    n = 7
    assert u.shape == (n,) and C.shape == (n, 2) and (u[0], u[-1]) == (a, b)
    assert curve.basis(np.full((3, 4), a)).shape == (3, 4, 6)
    assert curve.basis(a).shape == (6,)


def test_many_parameters_in_several_blocks_and_in_any_order():
    rng = np.random.default_rng(3)
    P = rng.standard_normal((40, 3))
    knots = np.sort(np.concatenate([rng.uniform(0, 10, 40), [0, 0, 10, 10]]))
    curve = BSplineCurve(P, 3, knots)
    u = rng.uniform(*curve.domain, 2 * _BLOCK + 123)
    ref = BSpline(knots, P, 3, extrapolate=False)
    np.testing.assert_allclose(curve(u), ref(u), rtol=0, atol=1e-12)
    np.testing.assert_allclose(curve(u, 2), ref(u, nu=2), rtol=0, atol=1e-8)


def test_clustered_knots():
    # intervals of very different lengths: the interval look-up refines its table or falls
    # back to a binary search, and the result stays exact
    clustered = np.concatenate([[0, 0, 0], 1e-9 * np.arange(1, 40), [0.5, 1, 1, 1]])
    P = np.random.default_rng(5).standard_normal((clustered.size - 3, 2))
    curve = BSplineCurve(P, 2, clustered)
    u = np.concatenate([np.linspace(0, 1, 500), clustered, np.linspace(0, 5e-8, 300)])
    ref = BSpline(clustered, P, 2, extrapolate=False)(u)
    np.testing.assert_allclose(curve(u), ref, rtol=0, atol=1e-12)


def test_with_points_keeps_degree_and_knots_and_shares_the_knot_tables():
    curve = BSplineCurve(np.zeros((7, 3)), 3)
    curve(3.5)  # build the tables
    other = curve.with_points(np.ones((7, 3)))
    assert other.p == 3 and np.array_equal(other.knots, curve.knots)
    assert other._tables is curve._tables
    np.testing.assert_allclose(other(np.linspace(3, 7, 9)), 1.0, atol=1e-14)


def test_read_only_data():
    curve = BSplineCurve(np.zeros((4, 2)), 3)
    with pytest.raises(ValueError):
        curve.P[0, 0] = 1.0
    with pytest.raises(ValueError):
        curve.knots[0] = 1.0
    assert "BSplineCurve" in repr(curve) and curve.dimension == 2


def test_support_interval_is_clipped_to_the_domain():
    curve = BSplineCurve(np.zeros((7, 2)), 3)  # the notes' cubic on 0..10
    # N_{i,3} lives on [i, i+4]; the domain is [3, 7]
    assert [curve.support_interval(i) for i in range(7)] == [
        (3.0, 4.0),
        (3.0, 5.0),
        (3.0, 6.0),
        (3.0, 7.0),
        (4.0, 7.0),
        (5.0, 7.0),
        (6.0, 7.0),
    ]
    with pytest.raises(ValueError, match="^i"):
        curve.support_interval(7)
