"""NURBS curves: rational evaluation, weights, derivatives, the exact circle, bad input."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from geolab import BSplineCurve, NurbsCurve, basis_function, clamped_knots, nurbs_circle


@st.composite
def nurbs_data(draw, dim=2):
    """A random NURBS curve: degree, points, positive weights, clamped or uniform knots."""
    p = draw(st.integers(1, 4))
    n_points = draw(st.integers(p + 1, p + 6))
    seed = draw(st.integers(0, 2**31))
    rng = np.random.default_rng(seed)
    P = rng.uniform(-5, 5, (n_points, dim))
    w = rng.uniform(0.2, 4.0, n_points)
    if draw(st.booleans()):
        knots = clamped_knots(n_points, p)
    else:
        knots = np.cumsum(np.r_[0, rng.uniform(0.5, 2.0, n_points + p)])
        if n_points <= p:  # pragma: no cover - excluded by the strategy
            knots = None
    return P, w, p, knots


def naive(P, w, p, knots, u):
    """C(u) = Σ w_i N_i P_i / Σ w_k N_k with the readable recursion."""
    N = np.stack([basis_function(knots, i, p, u) for i in range(len(P))], axis=1)
    return (N * w) @ P / (N @ w)[:, None]


@given(nurbs_data())
def test_matches_the_rational_formula(data):
    P, w, p, knots = data
    curve = NurbsCurve(P, w, p, knots)
    u = np.linspace(*curve.domain, 37)
    assert np.allclose(curve(u), naive(P, w, p, curve.knots, u), atol=1e-11)


@given(nurbs_data(dim=3), st.floats(0.1, 10.0))
def test_equal_weights_give_the_bspline(data, c):
    P, _, p, knots = data
    nurbs = NurbsCurve(P, np.full(len(P), c), p, knots)
    t = BSplineCurve(P, p, knots).knots  # (the default knots when knots is None)
    u = np.linspace(*nurbs.domain, 51)[:-1]  # (scipy's end value is off on repeated end knots)
    # the reference is scipy's B-spline on the same data, not geolab's
    ref = BSpline(t, P, p, extrapolate=False)
    assert np.abs(nurbs(u) - ref(u)).max() < 1e-12
    assert np.abs(nurbs(u, 1) - ref(u, nu=1)).max() < 1e-9
    # to_bspline forgets the weights
    assert (
        np.abs(nurbs.with_weights(np.linspace(1, 3, len(P))).to_bspline()(u) - ref(u)).max() < 1e-12
    )


def peak_parameter(curve, i):
    """Where N_{i,p} is largest on the trimmed domain (dense sampling)."""
    u = np.linspace(*curve.domain, 2001)
    return u[np.argmax(basis_function(curve.knots, i, curve.p, u))]


@given(nurbs_data(), st.data(), st.floats(1.5, 20.0))
def test_raising_a_weight_pulls_the_curve_towards_its_point(data, draw, factor):
    P, w, p, knots = data
    curve = NurbsCurve(P, w, p, knots)
    i = draw.draw(st.integers(0, len(P) - 1))
    u_star = peak_parameter(curve, i)
    if basis_function(curve.knots, i, p, [u_star])[0] < 1e-3:
        return  # N_{i,p} barely reaches the domain: no pull to measure
    w_up = w.copy()
    w_up[i] *= factor
    w_down = w.copy()
    w_down[i] /= factor
    dist = [
        np.linalg.norm(c(u_star) - P[i])
        for c in (curve.with_weights(w_down), curve, curve.with_weights(w_up))
    ]
    if dist[1] < 1e-9:
        return  # the curve already passes through P_i (e.g. a clamped end)
    assert dist[2] < dist[1] < dist[0]


@given(nurbs_data(dim=3))
def test_derivatives_match_finite_differences(data):
    P, w, p, knots = data
    curve = NurbsCurve(P, w, p, knots)
    a, b = curve.domain
    h = 1e-5 * (b - a)
    u = np.linspace(a + 2 * h, b - 2 * h, 23)
    # derivative p jumps at the knots: compare away from them
    far = np.min(np.abs(u[:, None] - curve.knots[None, :]), axis=1) > 10 * h
    d1 = (curve(u + h) - curve(u - h)) / (2 * h)
    scale = 1 + np.abs(curve(u, 1)).max()
    assert np.abs(curve(u, 1) - d1)[far].max(initial=0) < 1e-5 * scale
    if p >= 2:
        d2 = (curve(u + h, 1) - curve(u - h, 1)) / (2 * h)
        scale = 1 + np.abs(curve(u, 2)).max()
        assert np.abs(curve(u, 2) - d2)[far].max(initial=0) < 1e-4 * scale


def test_cross_check_with_geomdl():
    from geomdl import NURBS

    rng = np.random.default_rng(3)
    P = rng.uniform(-2, 2, (7, 3))
    w = rng.uniform(0.3, 3, 7)
    knots = clamped_knots(7, 3)
    ref = NURBS.Curve()
    ref.degree = 3
    ref.ctrlptsw = np.hstack([P * w[:, None], w[:, None]]).tolist()
    ref.knotvector = knots.tolist()
    u = np.linspace(0, 1, 41)
    expected = np.array(ref.evaluate_list(u.tolist()))
    curve = NurbsCurve(P, w, 3, knots)
    assert np.abs(curve(u) - expected).max() < 1e-12
    d = np.array([ref.derivatives(float(x), order=2) for x in u])
    assert np.abs(curve(u, 1) - d[:, 1]).max() < 1e-9
    assert np.abs(curve(u, 2) - d[:, 2]).max() < 1e-8


@pytest.mark.parametrize("radius, center", [(1.0, (0, 0)), (2.5, (1, -3)), (1e-3, (4, 5, 6))])
def test_circle_is_exact(radius, center):
    circle = nurbs_circle(radius, center)
    assert circle.p == 2 and len(circle.P) == 9
    assert np.allclose(circle.w[1::2], np.sqrt(2) / 2) and np.all(circle.w[::2] == 1)
    assert circle.knots.tolist() == [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]
    u = np.linspace(0, 1, 20001)
    C = circle(u) - np.asarray(center, float)
    assert np.abs(np.linalg.norm(C[:, :2], axis=1) - radius).max() < 1e-12 * max(radius, 1)
    if C.shape[1] == 3:
        assert np.abs(C[:, 2]).max() < 1e-14  # z = 6 up to round-off
    # the velocity is perpendicular to the radius, and the curve closes up
    dot = np.sum(C * circle(u, 1), axis=1)
    assert np.abs(dot).max() < 1e-12 * max(radius, 1) ** 2 * 10
    assert np.allclose(circle(0.0), circle(1.0), atol=1e-15)


def test_circle_normals_point_to_the_center():
    circle = nurbs_circle(3.0, (1, 1))
    u = np.linspace(0, 1, 101)
    to_center = np.array([1, 1]) - circle(u)
    # anticlockwise, so the plane normal (the tangent turned left) points to the centre
    assert np.allclose(circle.normal(u), to_center / 3.0, atol=1e-12)
    assert np.allclose(circle.principal_normal(u), to_center / 3.0, atol=1e-12)
    T = circle.tangent(u)
    assert np.allclose(np.linalg.norm(T, axis=1), 1)
    assert np.abs(np.sum(T * circle.normal(u), axis=1)).max() < 1e-14
    # in 3-D the principal normal of a circle points to its centre too; the plane normal
    # does not exist there
    circle3 = nurbs_circle(3.0, (1, 1, 2))
    assert np.allclose(
        circle3.principal_normal(u), np.c_[to_center / 3.0, np.zeros(len(u))], atol=1e-9
    )
    with pytest.raises(ValueError, match="^normal .*principal_normal"):
        circle3.normal(u)
    # clockwise: the plane normal points away from the centre, the principal one still in
    reverse = nurbs_circle(3.0, (1, 1)).with_points(nurbs_circle(3.0, (1, 1)).P * [1, -1] + [0, 2])
    assert np.allclose(
        reverse.principal_normal(u), (np.array([1, 1]) - reverse(u)) / 3.0, atol=1e-12
    )
    assert np.allclose(reverse.normal(u), -(np.array([1, 1]) - reverse(u)) / 3.0, atol=1e-12)


def test_scalar_and_shapes():
    curve = nurbs_circle()
    assert curve(0.3).shape == (2,)
    assert curve([0.3]).shape == (1, 2)
    assert curve(np.zeros((2, 3))).shape == (2, 3, 2)
    assert curve.tangent(0.2).shape == (2,)
    R = curve.rational_basis(np.linspace(0, 1, 9))
    assert R.shape == (9, 9) and np.allclose(R.sum(axis=1), 1)
    u, C = curve.sample(50)  # 50 points in all
    assert u.shape == (50,) and C.shape == (50, 2)
    assert curve.basis(np.zeros((2, 3))).shape == (2, 3, 9)
    assert curve.rational_basis(np.zeros((2, 3))).shape == (2, 3, 9)
    assert curve.weight(np.zeros((2, 3))).shape == (2, 3)
    assert curve.principal_normal(np.zeros((2, 3))).shape == (2, 3, 2)
    assert curve.segment(0).interval == (0.0, 0.25)
    moved = curve.with_points(curve.P * 2)
    assert np.allclose(moved(0.1), 2 * curve(0.1))
    again = NurbsCurve.from_homogeneous(
        np.hstack([curve.P * curve.w[:, None], curve.w[:, None]]), curve.p, curve.knots
    )
    assert np.allclose(again(u), C)


@pytest.mark.parametrize(
    "w, match",
    [
        ([1, 0, 1, 1], "positive"),
        ([1, -1, 1, 1], "positive"),
        ([1, np.nan, 1, 1], "finite"),
        ([1, np.inf, 1, 1], "finite"),
        ([1, 1, 1], "one weight per control point"),
        ([[1, 1], [1, 1]], "one weight per control point"),
        (["a", 1, 1, 1], "numeric"),
    ],
)
def test_bad_weights(w, match):
    P = [[0, 0], [1, 2], [3, 2], [4, 0]]
    with pytest.raises(ValueError, match=r"^w") as info:
        NurbsCurve(P, w, 3)
    assert match in str(info.value)


def test_bad_input():
    P = [[0, 0], [1, 2], [3, 2], [4, 0]]
    curve = NurbsCurve(P, [1, 1, 1, 1], 3)
    with pytest.raises(ValueError, match="^u"):
        curve(2.5)
    with pytest.raises(ValueError, match="^u"):
        curve(np.nan)
    with pytest.raises(ValueError, match="^u"):
        curve.tangent(4.5)
    with pytest.raises(ValueError, match="^P"):
        curve.with_points(P[:3])
    with pytest.raises(ValueError, match="^w"):
        curve.with_weights([1, 1, 0, 1])
    with pytest.raises(ValueError, match="^P"):
        NurbsCurve(P, [1, 1, 1, 1], 3, knots=[0, 1, 2, 3, 4, 5, 6])
    with pytest.raises(ValueError, match="^knots"):
        NurbsCurve(P, [1, 1, 1, 1], 3, knots=[0, 1, 2, 3, 5, 4, 6, 7])
    with pytest.raises(ValueError, match="^derivative"):
        curve(3.5, derivative=-1)
    with pytest.raises(ValueError, match="^radius"):
        nurbs_circle(0)
    with pytest.raises(ValueError, match="^center"):
        nurbs_circle(1, center=(1,))
    flat = NurbsCurve([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], [1, 2, 1, 1], 3)
    with pytest.raises(ValueError, match="^u: the curvature vanishes"):
        flat.principal_normal(3.5)
    still = NurbsCurve([[1, 1], [1, 1], [1, 1], [1, 1]], [1, 2, 1, 1], 3)
    with pytest.raises(ValueError, match="^u: C'"):
        still.tangent(3.5)


def test_basis_is_the_polynomial_one():
    curve = nurbs_circle()
    u = np.linspace(0, 1, 11)
    # the polynomial N_{i,p}, column by column the recursion (an independent evaluator)
    N = curve.basis(u)
    ref = np.stack([basis_function(curve.knots, i, curve.p, u) for i in range(9)], axis=1)
    np.testing.assert_allclose(N, ref, rtol=0, atol=1e-15)


# -- properties of the rational basis -------------------------------------------------------
@given(nurbs_data(dim=3), st.integers(0, 2**31))
def test_affine_invariance(data, seed):
    """Mapping the control points by x -> A x + t maps the curve the same way (the rational
    basis sums to one), and its derivatives by A alone."""
    P, w, p, knots = data
    rng = np.random.default_rng(seed)
    A = rng.uniform(-2, 2, (3, 3))
    t = rng.uniform(-10, 10, 3)
    curve = NurbsCurve(P, w, p, knots)
    mapped = curve.with_points(P @ A.T + t)
    u = np.linspace(*curve.domain, 41)
    scale = max(1.0, np.abs(P).max()) * max(1.0, np.abs(A).max()) + np.abs(t).max()
    np.testing.assert_allclose(mapped(u), curve(u) @ A.T + t, rtol=0, atol=1e-12 * scale)
    d1 = curve(u, derivative=1)
    np.testing.assert_allclose(
        mapped(u, derivative=1), d1 @ A.T, rtol=0, atol=1e-10 * scale * max(1.0, np.abs(d1).max())
    )


@given(nurbs_data())
def test_the_rational_basis_is_a_nonnegative_partition_of_unity_with_local_support(data):
    P, w, p, knots = data
    curve = NurbsCurve(P, w, p, knots)
    u = np.linspace(*curve.domain, 57)
    R = curve.rational_basis(u)
    assert np.all(R >= 0)
    np.testing.assert_allclose(R.sum(axis=1), 1.0, rtol=0, atol=1e-14)
    # R_{i,p} vanishes outside [u_i, u_{i+p+1}], like N_{i,p}
    t = curve.knots
    for i in range(len(P)):
        outside = (u < t[i]) | (u > t[i + p + 1])
        assert np.all(R[outside, i] == 0)
    # and it is the rational formula of the recursion (independent of the fast engine)
    N = np.stack([basis_function(t, i, p, u) for i in range(len(P))], axis=1)
    np.testing.assert_allclose(R, N * w / (N @ w)[:, None], rtol=0, atol=1e-14)
