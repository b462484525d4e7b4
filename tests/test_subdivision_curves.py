"""Subdivision curves: exact stencils, the matrix S, convergence to scipy's B-splines, bad input.

The limits are checked against ``scipy.interpolate.BSpline`` built here from the control points
(wrapped around for a closed polygon, extended or clamped for an open one, as the module
docstring states), never against geolab's own curves alone.
"""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from geolab import (
    CURVE_SCHEMES,
    curve_subdivision_matrix,
    subdivide_curve,
    subdivided_point_count,
    subdivision_limit_curve,
    subdivision_parameters,
)

F = Fraction
# The stencils of the notes' schemes as exact rationals: (offset from the base point, weight).
CLOSED_RULES = {
    "chaikin": ([(0, F(3, 4)), (1, F(1, 4))], [(0, F(1, 4)), (1, F(3, 4))]),
    "cubic": ([(-1, F(1, 8)), (0, F(6, 8)), (1, F(1, 8))], [(0, F(1, 2)), (1, F(1, 2))]),
    "four_point": ([(0, F(1))], [(-1, F(-1, 16)), (0, F(9, 16)), (1, F(9, 16)), (2, F(-1, 16))]),
}


def rng_points(n, d=2, seed=0):
    return np.random.default_rng(seed).uniform(-3, 3, size=(n, d))


def exact_closed_step(P, scheme):
    """One closed step in exact rational arithmetic, point by point (the reference)."""
    even, odd = CLOSED_RULES[scheme]
    n = len(P)
    out = []
    for i in range(n):
        for rule in (even, odd):
            out.append([sum(w * P[(i + o) % n][c] for o, w in rule) for c in range(len(P[0]))])
    return out


def exact_open_step(P, scheme):
    """One open step in exact rational arithmetic, with the end rules of the module docstring."""
    n = len(P) - 1
    d = range(len(P[0]))

    def comb(rule, i):
        return [sum(w * P[i + o][c] for o, w in rule) for c in d]

    out = []
    if scheme == "chaikin":
        out.append(list(P[0]))
        out.append(comb([(0, F(1, 2)), (1, F(1, 2))], 0))
        for i in range(1, n - 1):
            out += [comb(CLOSED_RULES["chaikin"][0], i), comb(CLOSED_RULES["chaikin"][1], i)]
        out.append(comb([(0, F(1, 2)), (1, F(1, 2))], n - 1))
        out.append(list(P[n]))
        return out
    for i in range(n + 1):
        if scheme == "cubic":
            out.append(list(P[i]) if i in (0, n) else comb(CLOSED_RULES["cubic"][0], i))
        else:
            out.append(list(P[i]))
        if i == n:
            break
        if scheme == "cubic":
            out.append(comb(CLOSED_RULES["cubic"][1], i))
        elif i == 0:
            out.append(comb([(0, F(3, 8)), (1, F(6, 8)), (2, F(-1, 8))], 0))
        elif i == n - 1:
            out.append(comb([(-1, F(-1, 8)), (0, F(6, 8)), (1, F(3, 8))], i))
        else:
            out.append(comb(CLOSED_RULES["four_point"][1], i))
    return out


def integer_polygon(n, d, seed):
    return np.random.default_rng(seed).integers(-20, 21, size=(n, d))


# -- the stencils, exactly -------------------------------------------------------------------
@pytest.mark.parametrize("scheme", CURVE_SCHEMES)
@pytest.mark.parametrize("closed", [True, False])
@pytest.mark.parametrize("n", [4, 5, 9])
def test_matrix_entries_are_the_exact_stencils(scheme, closed, n):
    S = curve_subdivision_matrix(n, scheme, closed)
    dense = S.toarray()
    exact = (exact_closed_step if closed else exact_open_step)(
        [[F(int(j == i)) for j in range(n)] for i in range(n)], scheme
    )
    expected = np.array(exact, dtype=object)  # row r = new point r as weights of the unit points
    assert dense.shape == expected.shape
    got = np.vectorize(Fraction)(dense)  # a float's exact rational value
    mismatch = np.argwhere(got != expected)
    assert mismatch.size == 0, (
        f"S[{mismatch[0].tolist()}] = {got[tuple(mismatch[0])]}, "
        f"expected {expected[tuple(mismatch[0])]}"
    )


@pytest.mark.parametrize("scheme", CURVE_SCHEMES)
@pytest.mark.parametrize("closed", [True, False])
def test_subdivide_matches_exact_arithmetic_for_several_steps(scheme, closed):
    P = integer_polygon(6, 3, seed=1)
    exact = [[F(int(x)) for x in row] for row in P]
    step = exact_closed_step if closed else exact_open_step
    got = subdivide_curve(P, scheme, steps=3, closed=closed)
    for _ in range(3):
        exact = step(exact, scheme)
    # dyadic rationals with small numerators are exact in floating point
    assert np.vectorize(Fraction)(got).tolist() == exact


def test_matrix_is_csr_of_documented_shape():
    for scheme in CURVE_SCHEMES:
        for closed in (True, False):
            S = curve_subdivision_matrix(7, scheme, closed)
            assert S.format == "csr"
            assert S.shape == (subdivided_point_count(7, scheme, 1, closed), 7)
    assert curve_subdivision_matrix(7, "chaikin", closed=False).shape == (12, 7)  # 2n
    assert curve_subdivision_matrix(7, "cubic", closed=False).shape == (13, 7)  # 2n + 1
    assert curve_subdivision_matrix(7, "four_point", closed=True).shape == (14, 7)


@given(st.sampled_from(CURVE_SCHEMES), st.booleans(), st.integers(4, 40))
def test_every_row_sums_to_one(scheme, closed, n):
    S = curve_subdivision_matrix(n, scheme, closed)
    assert np.array_equal(np.asarray(S.sum(axis=1)).ravel(), np.ones(S.shape[0]))


@given(
    st.sampled_from(CURVE_SCHEMES),
    st.booleans(),
    st.integers(4, 12),
    st.integers(0, 3),
    st.integers(1, 4),
    st.integers(0, 2**31),
)
def test_subdivide_is_S_applied_steps_times(scheme, closed, n, steps, d, seed):
    P = rng_points(n, d, seed)
    Q = P
    for _ in range(steps):
        Q = curve_subdivision_matrix(Q.shape[0], scheme, closed) @ Q
    got = subdivide_curve(P, scheme, steps, closed)
    assert got.shape == (subdivided_point_count(n, scheme, steps, closed), d)
    np.testing.assert_allclose(got, Q, rtol=0, atol=1e-13)


@given(st.sampled_from(CURVE_SCHEMES), st.booleans(), st.integers(4, 10), st.integers(0, 2**31))
def test_affine_invariance(scheme, closed, n, seed):
    rng = np.random.default_rng(seed)
    P = rng.uniform(-2, 2, size=(n, 3))
    A = rng.uniform(-2, 2, size=(3, 3))
    b = rng.uniform(-5, 5, size=3)
    lhs = subdivide_curve(P @ A.T + b, scheme, 2, closed)
    rhs = subdivide_curve(P, scheme, 2, closed) @ A.T + b
    np.testing.assert_allclose(lhs, rhs, rtol=0, atol=1e-11)


def test_any_dimension_and_steps_zero():
    P = rng_points(5, 1)
    assert subdivide_curve(P, "cubic", 2).shape == (20, 1)
    Q = subdivide_curve(P, "cubic", 0)
    assert np.array_equal(Q, P) and Q is not P
    assert subdivide_curve(rng_points(5, 4), "chaikin", 1, closed=False).shape == (8, 4)


# -- the four-point scheme interpolates --------------------------------------------------------
@pytest.mark.parametrize("closed", [True, False])
def test_four_point_keeps_old_points_exactly(closed):
    P = rng_points(6, 2, seed=3)
    for steps in range(1, 5):
        Q = subdivide_curve(P, "four_point", steps, closed)
        assert np.array_equal(Q[:: 2**steps], P), f"step {steps}: old points moved"
        previous = subdivide_curve(P, "four_point", steps - 1, closed)
        assert np.array_equal(Q[::2], previous)


def test_four_point_reproduces_cubics_and_its_end_rule_quadratics():
    i = np.arange(9, dtype=float)
    cubic = lambda t: 2 - t + 0.5 * t**2 - 0.125 * t**3  # noqa: E731
    Q = subdivide_curve(cubic(i)[:, None], "four_point", 1, closed=False)[:, 0]
    t = np.arange(17) / 2
    np.testing.assert_allclose(Q[2:-2], cubic(t)[2:-2], rtol=0, atol=1e-12)  # inner edges
    quadratic = lambda t: 1 + 3 * t - 0.75 * t**2  # noqa: E731
    Q = subdivide_curve(quadratic(i)[:, None], "four_point", 1, closed=False)[:, 0]
    np.testing.assert_allclose(Q, quadratic(t), rtol=0, atol=1e-12)  # end rules too


def test_chaikin_and_cubic_do_not_interpolate():
    P = rng_points(6, 2, seed=4)
    for scheme in ("chaikin", "cubic"):
        Q = subdivide_curve(P, scheme, 1)
        assert np.min(np.linalg.norm(Q[:, None] - P[None], axis=2), axis=0).max() > 1e-3


# -- convergence to scipy's B-splines --------------------------------------------------------
def greville(t, p):
    """The Greville abscissae of the knots t for degree p (mean of p inner knots)."""
    return np.array([np.mean(t[j + 1 : j + p + 1]) for j in range(len(t) - p - 1)])


def closed_spline(P, p, h):
    """scipy's uniform periodic B-spline of the closed polygon P on knot spacing h.

    Coefficients P_{(j-s) mod N} for j = 0 .. N+p-1 (s = 1 for p = 3, 0 for p = 2), knots
    offset so that the domain is [p, p + N h_0] of the coarse curve: the same alignment as
    the subdivided points at every level.
    """
    N = len(P)
    shift = 1 if p == 3 else 0
    c = P[(np.arange(N + p) - shift) % N]
    if p == 3:
        offset = 3 - 3 * h
    else:
        offset = 2 - 2 * h
    t = offset + h * np.arange(N + 2 * p + 1)
    return BSpline(t, c, p), (t[p], t[N + p]), greville(t, p)[shift : shift + N]


@pytest.mark.parametrize("scheme, p", [("cubic", 3), ("chaikin", 2)])
def test_closed_polygons_converge_to_scipy_periodic_bspline(scheme, p):
    P = rng_points(7, 2, seed=5)
    coarse, (a, b), _ = closed_spline(P, p, 1.0)
    u = np.linspace(a, b, 701)
    distances = []
    for k in range(0, 7):
        Q = subdivide_curve(P, scheme, k)
        fine, (a_k, b_k), g = closed_spline(Q, p, 0.5**k)
        assert (a_k, b_k) == (a, b)
        # the subdivided polygon is the control polygon of the very same curve
        np.testing.assert_allclose(fine(u), coarse(u), rtol=0, atol=1e-12)
        # and its points approach the curve at their Greville parameters
        g = a + np.mod(g - a, b - a)
        distances.append(np.max(np.linalg.norm(Q - coarse(g), axis=1)))
        np.testing.assert_allclose(subdivision_parameters(7, scheme, k), g, rtol=0, atol=1e-12)
    ratios = np.array(distances[2:]) / np.array(distances[1:-1])
    np.testing.assert_allclose(ratios, 0.25, rtol=0, atol=0.02)
    # geolab's limit curve is that curve
    np.testing.assert_allclose(subdivision_limit_curve(P, scheme)(u), coarse(u), atol=1e-12)


def test_open_cubic_converges_to_scipy_spline_of_the_extended_polygon():
    P = rng_points(6, 2, seed=6)
    n = len(P) - 1

    def extended_spline(Q, h):
        E = np.vstack([2 * Q[0] - Q[1], Q, 2 * Q[-1] - Q[-2]])
        t = (3 - 3 * h) + h * np.arange(len(E) + 4)
        return BSpline(t, E, 3), greville(t, 3)[1:-1]

    coarse, _ = extended_spline(P, 1.0)
    u = np.linspace(3, n + 3, 601)
    np.testing.assert_allclose(coarse(3.0), P[0], atol=1e-12)  # the end points are kept
    np.testing.assert_allclose(coarse(n + 3.0), P[-1], atol=1e-12)
    middle = BSpline(np.arange(len(P) + 4.0), P, 3)  # uniform cubic of P alone, domain [3, n+1]
    distances, middle_distances = [], []
    for k in range(0, 7):
        Q = subdivide_curve(P, "cubic", k, closed=False)
        fine, g = extended_spline(Q, 0.5**k)
        np.testing.assert_allclose(fine(u), coarse(u), rtol=0, atol=1e-12)
        distances.append(np.max(np.linalg.norm(Q - coarse(g), axis=1)))
        inner = (g >= 4) & (g <= n + 2)  # the n-2 segments untouched by the reflected points
        middle_distances.append(np.max(np.linalg.norm(Q[inner] - middle(g[inner] - 1), axis=1)))
    np.testing.assert_allclose(
        coarse(u[(u >= 4) & (u <= n + 2)]),
        middle(u[(u >= 4) & (u <= n + 2)] - 1),
        rtol=0,
        atol=1e-12,
    )
    for d in (distances, middle_distances):
        ratios = np.array(d[2:]) / np.array(d[1:-1])
        np.testing.assert_allclose(ratios, 0.25, rtol=0, atol=0.02)
    np.testing.assert_allclose(
        subdivision_limit_curve(P, "cubic", closed=False)(u), coarse(u), atol=1e-12
    )


def test_open_chaikin_converges_to_scipy_clamped_quadratic():
    P = rng_points(7, 2, seed=7)
    n = len(P) - 1

    def clamped(h):
        return np.concatenate([[0, 0], np.arange(0, n - 1 + h / 2, h), [n - 1, n - 1]])

    coarse = BSpline(clamped(1.0), P, 2)
    u = np.linspace(0, n - 1, 601)
    np.testing.assert_allclose(coarse(0.0), P[0], atol=1e-12)
    np.testing.assert_allclose(coarse(n - 1.0), P[-1], atol=1e-12)
    distances = []
    for k in range(0, 7):
        Q = subdivide_curve(P, "chaikin", k, closed=False)
        t = clamped(0.5**k)
        np.testing.assert_allclose(BSpline(t, Q, 2)(u), coarse(u), rtol=0, atol=1e-12)
        g = greville(t, 2)
        distances.append(np.max(np.linalg.norm(Q - coarse(g), axis=1)))
        np.testing.assert_allclose(
            subdivision_parameters(n + 1, "chaikin", k, closed=False), g, rtol=0, atol=1e-12
        )
    ratios = np.array(distances[2:]) / np.array(distances[1:-1])
    np.testing.assert_allclose(ratios, 0.25, rtol=0, atol=0.02)
    # away from the ends (all segments but the first and last) it is the uniform quadratic
    uniform = BSpline(np.arange(len(P) + 3.0), P, 2)
    inner = u[(u >= 1) & (u <= n - 2)]
    np.testing.assert_allclose(coarse(inner), uniform(inner + 2), rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        subdivision_limit_curve(P, "chaikin", closed=False)(u), coarse(u), atol=1e-12
    )


def test_point_counts():
    assert subdivided_point_count(5, "cubic", 3) == 40
    for scheme in CURVE_SCHEMES:
        for closed in (True, False):
            for steps in range(4):
                got = subdivide_curve(rng_points(6), scheme, steps, closed).shape[0]
                assert got == subdivided_point_count(6, scheme, steps, closed)


# -- bad input ---------------------------------------------------------------------------------
P5 = rng_points(5)
BAD = {
    "unknown scheme": (
        "scheme",
        "'chaikin', 'cubic', 'four_point'",
        lambda: subdivide_curve(P5, "loop"),
    ),
    "scheme not a string": ("scheme", "must be one of", lambda: subdivide_curve(P5, 3)),
    "closed cubic, 2 points": ("P", "at least 3", lambda: subdivide_curve(P5[:2], "cubic")),
    "open cubic, 1 point": (
        "P",
        "at least 2",
        lambda: subdivide_curve(P5[:1], "cubic", closed=False),
    ),
    "closed four-point, 3 points": (
        "P",
        "at least 4",
        lambda: subdivide_curve(P5[:3], "four_point"),
    ),
    "open four-point, 2 points": (
        "P",
        "open: at least 3",
        lambda: subdivide_curve(P5[:2], "four_point", closed=False),
    ),
    "open chaikin, 2 points": (
        "P",
        "at least 3",
        lambda: subdivide_curve(P5[:2], "chaikin", closed=False),
    ),
    "steps negative": ("steps", "at least 0", lambda: subdivide_curve(P5, "cubic", -1)),
    "steps fractional": ("steps", "integer", lambda: subdivide_curve(P5, "cubic", 1.5)),
    "steps boolean": ("steps", "boolean", lambda: subdivide_curve(P5, "cubic", True)),
    "steps text": ("steps", "integer", lambda: subdivide_curve(P5, "cubic", "2")),
    "steps too many": ("steps", "MAX_CURVE_POINTS", lambda: subdivide_curve(P5, "cubic", 40)),
    "NaN point": ("P", "finite", lambda: subdivide_curve([[0, 0], [1, np.nan], [2, 0]], "cubic")),
    "infinite point": (
        "P",
        "finite",
        lambda: subdivide_curve([[0, 0], [1, np.inf], [2, 0]], "chaikin"),
    ),
    "1-D P": ("P", "2-D", lambda: subdivide_curve([0.0, 1.0, 2.0, 3.0], "cubic")),
    "3-D P": ("P", "2-D", lambda: subdivide_curve(np.zeros((4, 2, 2)), "cubic")),
    "closed not a bool": (
        "closed",
        "True or False",
        lambda: subdivide_curve(P5, "cubic", closed="no"),
    ),
    "matrix: too few points": (
        "n_points",
        "at least 3",
        lambda: curve_subdivision_matrix(2, "chaikin"),
    ),
    "matrix: n_points not int": (
        "n_points",
        "integer",
        lambda: curve_subdivision_matrix(4.5, "cubic"),
    ),
    "matrix: unknown scheme": (
        "scheme",
        "four_point",
        lambda: curve_subdivision_matrix(5, "butterfly"),
    ),
    "limit of four-point": (
        "scheme",
        "no B-spline",
        lambda: subdivision_limit_curve(P5, "four_point"),
    ),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_input_raises_value_error_naming_the_argument(case):
    name, detail, call = BAD[case]
    with pytest.raises(ValueError) as info:
        call()
    message = str(info.value)
    assert message.startswith(name), message
    assert detail in message, message
