"""Basis functions N_{i,p}: the notes' exact pieces, properties, and cross-checks.

References: the recursion :func:`geolab.splines.basis.basis_function` (the notes' definition, written
out literally), scipy's ``BSpline`` (``design_matrix``, ``basis_element``, derivatives) and
sympy's ``bspline_basis`` (exact pieces).
"""

from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from geolab import basis_function, basis_functions, basis_pieces, uniform_knots

u = sympy.Symbol("u")


# -- random knot vectors ------------------------------------------------------------------
@st.composite
def knot_vectors(draw, max_p=4, max_interior_multiplicity=None, max_breaks=8):
    """(knots as floats, knots as Fractions, p): non-uniform, with repeated knots.

    Breakpoints are multiples of 1/4 (exact in binary) with uneven gaps; each gets a
    multiplicity, up to p+1 (or ``max_interior_multiplicity(p)`` inside). Breakpoints are
    appended until the trimmed domain [u_p, u_{k-p}] is non-empty.
    """
    p = draw(st.integers(0, max_p))
    n_breaks = draw(st.integers(2, max_breaks))
    gaps = draw(st.lists(st.integers(1, 9), min_size=n_breaks - 1, max_size=n_breaks - 1))
    breaks = [Fraction(draw(st.integers(-8, 8)), 4)]
    for g in gaps:
        breaks.append(breaks[-1] + Fraction(g, 4))
    inner_cap = p + 1 if max_interior_multiplicity is None else max_interior_multiplicity(p)
    mult = [draw(st.integers(1, p + 1))]
    mult += [draw(st.integers(1, inner_cap)) for _ in breaks[1:-1]]
    mult += [draw(st.integers(1, p + 1))]
    exact = [b for b, m in zip(breaks, mult) for _ in range(m)]
    while not (len(exact) - 1 > 2 * p and exact[len(exact) - 1 - p] > exact[p]):
        exact.append(exact[-1] + Fraction(draw(st.integers(1, 6)), 4))
    return np.array([float(v) for v in exact]), exact, p


def off_knot_points(t, n=57):
    """Parameters spread over [t_0, t_k], none within 1e-3 of a knot."""
    x = np.linspace(t[0], t[-1], n)
    return x[np.min(np.abs(x[:, None] - t[None, :]), axis=1) > 1e-3]


def domain_points(t, p, n=47):
    """Parameters on the trimmed domain [a, b] = [u_p, u_{k-p}], knots included.

    The right end b is left out when it is an interior knot of the whole vector: there the
    whole-range evaluators take the limit from the right, scipy's base interval (closed at b)
    the limit from the left; the two differ where N_{i,p} or its derivative jumps at b.
    """
    a, b = t[p], t[t.size - 1 - p]
    x = np.concatenate([np.linspace(a, b, n), t[(t >= a) & (t <= b)]])
    return x if b == t[-1] else x[x < b]


def single_basis_reference(t, i, p, x, nu=0):
    """N_{i,p}^(nu)(x) from scipy's basis_element (zero outside the support)."""
    local = t[i : i + p + 2]
    if local[-1] == local[0]:  # all knots equal: the function is identically zero
        return np.zeros_like(x)
    element = BSpline.basis_element(local, extrapolate=False)
    return np.nan_to_num(element(x, nu=nu) if nu <= p else np.zeros_like(x))


# -- the notes' exact pieces --------------------------------------------------------------
def _pieces_as_dict(knots, i, p):
    return {(a, b): poly for a, b, poly in basis_pieces(knots, i, p)}


def _assert_rational(poly):
    coeffs = sympy.Poly(poly, u).all_coeffs()
    assert all(isinstance(c, sympy.Rational) for c in coeffs), coeffs


def test_first_order_pieces_match_the_notes():
    knots = uniform_knots(3)
    N01 = _pieces_as_dict(knots, 0, 1)
    N11 = _pieces_as_dict(knots, 1, 1)
    assert list(N01) == [(0, 1), (1, 2)]
    assert sympy.expand(N01[0, 1] - u) == 0
    assert sympy.expand(N01[1, 2] - (2 - u)) == 0
    assert list(N11) == [(1, 2), (2, 3)]
    assert sympy.expand(N11[1, 2] - (u - 1)) == 0
    assert sympy.expand(N11[2, 3] - (3 - u)) == 0
    for poly in [*N01.values(), *N11.values()]:
        _assert_rational(poly)


def test_second_order_pieces_match_the_notes_exactly():
    N02 = _pieces_as_dict(uniform_knots(3), 0, 2)
    half = sympy.Rational(1, 2)
    assert list(N02) == [(0, 1), (1, 2), (2, 3)]
    assert sympy.expand(N02[0, 1] - half * u**2) == 0
    # the notes write the middle piece two ways; both must be the same polynomial
    assert sympy.expand(N02[1, 2] - (half * u * (2 - u) + half * (3 - u) * (u - 1))) == 0
    assert (
        sympy.expand(N02[1, 2] - (-((u - sympy.Rational(3, 2)) ** 2) + sympy.Rational(3, 4))) == 0
    )
    assert sympy.expand(N02[2, 3] - half * (3 - u) ** 2) == 0
    for poly in N02.values():
        _assert_rational(poly)
        assert not poly.has(sympy.Float)


def test_pieces_of_float_knots_are_read_as_decimals():
    (piece,) = basis_pieces([0.1, 0.3], 0, 0)
    assert piece.start == sympy.Rational(1, 10) and piece.end == sympy.Rational(3, 10)


def test_counting_k_intervals_give_k_minus_p_functions():
    # the notes: k = 6 intervals and p = 3 give 3 basis functions
    knots = uniform_knots(6)
    assert basis_functions(knots, 3, [3.0, 3.5]).shape == (2, 3)
    for k in range(1, 9):
        for p in range(0, k):
            assert basis_functions(uniform_knots(k), p, [0.0]).shape == (1, k - p)


# -- properties (hypothesis) ----------------------------------------------------------------
@given(knot_vectors())
def test_vectorised_basis_agrees_with_the_recursion(data):
    t, _, p = data
    x = np.concatenate([np.linspace(t[0], t[-1], 41), t])  # knots included
    N = basis_functions(t, p, x)
    for i in range(t.size - p - 1):
        np.testing.assert_allclose(N[:, i], basis_function(t, i, p, x), rtol=0, atol=1e-13)


@given(knot_vectors())
def test_partition_of_unity_and_non_negativity_on_the_trimmed_domain(data):
    t, _, p = data
    a, b = t[p], t[t.size - 1 - p]
    x = np.concatenate([np.linspace(a, b, 53), t[(t >= a) & (t <= b)]])
    N = basis_functions(t, p, x)
    assert np.all(N >= 0)
    np.testing.assert_allclose(N.sum(axis=1), 1.0, rtol=0, atol=1e-13)


@given(knot_vectors())
def test_non_negative_on_the_whole_range_and_zero_outside_the_support(data):
    t, _, p = data
    x = np.concatenate([np.linspace(t[0], t[-1], 61), t])
    N = basis_functions(t, p, x)
    assert np.all(N >= 0)
    for i in range(t.size - p - 1):
        outside = (x < t[i]) | (x > t[i + p + 1])
        assert np.all(N[outside, i] == 0)
        assert np.all(basis_function(t, i, p, x[outside]) == 0)


@given(knot_vectors(), st.integers(0, 5))
def test_derivatives_on_the_whole_range_agree_with_scipy_basis_element(data, nu):
    t, _, p = data
    x = off_knot_points(t)
    D = basis_functions(t, p, x, derivative=nu)
    for i in range(t.size - p - 1):
        ref = single_basis_reference(t, i, p, x, nu)
        scale = max(1.0, np.abs(ref).max())
        np.testing.assert_allclose(D[:, i], ref, rtol=0, atol=1e-11 * scale)


def derivative_and_central_difference(t, p, derivative, h=1e-6):
    """basis_functions' derivative at off-knot points, and the central difference of the
    derivative one order lower there."""
    x = off_knot_points(t)
    x = x[(x - h > t[0]) & (x + h < t[-1])]
    D = basis_functions(t, p, x, derivative=derivative)
    lower = derivative - 1
    fd = (basis_functions(t, p, x + h, lower) - basis_functions(t, p, x - h, lower)) / (2 * h)
    return D, fd


@given(knot_vectors())
def test_first_derivative_agrees_with_central_differences(data):
    t, _, p = data
    D, fd = derivative_and_central_difference(t, p, 1)
    np.testing.assert_allclose(D, fd, rtol=0, atol=1e-6 * max(1.0, np.abs(D).max()))


@given(knot_vectors())
def test_second_derivative_agrees_with_differences_of_the_first(data):
    t, _, p = data
    D2, fd = derivative_and_central_difference(t, p, 2)
    np.testing.assert_allclose(D2, fd, rtol=0, atol=1e-5 * max(1.0, np.abs(D2).max()))


@settings(max_examples=30)
@given(knot_vectors(max_p=3, max_breaks=6))
def test_values_and_derivatives_at_knots_are_the_exact_right_hand_pieces(data):
    # at a knot the evaluators take the interval to the right (the last one is closed on the
    # right): compare with the exact piece there, derivatives included
    t, exact, p = data
    for i in range(t.size - p - 1):
        for piece in basis_pieces(exact, i, p):
            ends = [piece.start] + ([piece.end] if piece.end == exact[-1] else [])
            for nu in range(p + 1):
                poly = sympy.diff(piece.poly, u, nu)
                for end in ends:
                    got = basis_functions(t, p, float(end), nu)[i]
                    assert got == pytest.approx(float(poly.subs(u, end)), rel=1e-12, abs=1e-12)


# -- cross-checks against scipy and sympy -----------------------------------------------------
@given(knot_vectors())
def test_values_agree_with_scipy_design_matrix(data):
    t, _, p = data
    x = domain_points(t, p)
    ref = BSpline.design_matrix(x, t, p, extrapolate=False).toarray()
    np.testing.assert_allclose(basis_functions(t, p, x), ref, rtol=0, atol=1e-13)


@given(knot_vectors(), st.sampled_from([1, 2]))
def test_derivatives_agree_with_scipy_on_the_domain(data, nu):
    t, _, p = data
    x = domain_points(t, p)
    n_basis = t.size - p - 1
    ref = BSpline(t, np.eye(n_basis), p, extrapolate=False)(x, nu=nu)  # all N_i^(nu) at once
    got = basis_functions(t, p, x, derivative=nu)
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-11 * max(1.0, np.abs(ref).max()))


@given(knot_vectors())
def test_single_functions_agree_with_scipy_basis_element_on_their_support(data):
    t, _, p = data
    for i in range(t.size - p - 1):
        lo, hi = t[i], t[i + p + 1]
        if hi == lo:
            continue
        x = np.linspace(lo, hi, 23)[:-1]  # the right end belongs to the next interval
        ref = single_basis_reference(t, i, p, x)
        np.testing.assert_allclose(basis_function(t, i, p, x), ref, rtol=0, atol=1e-13)


@pytest.mark.slow  # seconds of its own: full suite only
@settings(max_examples=12)  # sympy's bspline_basis takes a while
@given(knot_vectors(max_p=3, max_breaks=5))
def test_exact_pieces_agree_with_sympy_bspline_basis(data):
    t, exact, p = data
    x = sympy.Symbol("x")
    for i in range(len(exact) - p - 1):
        reference = sympy.bspline_basis(p, tuple(sympy.Rational(v) for v in exact), i, x)
        pieces = basis_pieces(exact, i, p)
        # the support [u_i, u_{i+p+1}] is covered, interval by interval, with no gap
        nonempty = [(a, b) for a, b in zip(exact[i : i + p + 1], exact[i + 1 : i + p + 2]) if a < b]
        assert [(pc.start, pc.end) for pc in pieces] == [
            (sympy.Rational(a), sympy.Rational(b)) for a, b in nonempty
        ]
        for piece in pieces:
            mid = (piece.start + piece.end) / 2
            active = next(e for e, c in reference.args if c.subs(x, mid) == sympy.true)
            assert sympy.expand(active.subs(x, u) - piece.poly) == 0
            _assert_rational(piece.poly)
            # and the float evaluators agree with the exact piece
            value = float(piece.poly.subs(u, mid))
            assert basis_function(t, i, p, float(mid)) == pytest.approx(value, abs=1e-13)


def test_pieces_are_cached_but_independent_of_the_knot_type():
    a = basis_pieces([0, 1, 2, 3], 0, 2)
    b = basis_pieces([Fraction(0), 1.0, sympy.Integer(2), np.int64(3)], 0, 2)
    assert [tuple(pc) for pc in a] == [tuple(pc) for pc in b]


# -- shapes and special cases ---------------------------------------------------------------
def test_shapes_of_scalar_and_array_parameters():
    t = uniform_knots(6)
    assert basis_functions(t, 2, 1.5).shape == (4,)
    assert basis_functions(t, 2, [[1.0, 2.0], [3.0, 4.5]]).shape == (2, 2, 4)
    assert basis_functions(t, 2, np.array([])).shape == (0, 4)
    assert np.shape(basis_function(t, 1, 2, 2.5)) == ()


def test_derivative_above_the_degree_is_zero():
    t = uniform_knots(7)
    x = np.linspace(0, 7, 30)
    for p in range(4):
        assert np.all(basis_functions(t, p, x, derivative=p + 1) == 0)


def test_the_last_interval_is_closed_at_the_end_of_the_knot_range():
    t = np.array([0.0, 1.0, 2.0, 2.0])  # N_{1,1} rises to 1 at u = 2
    assert basis_functions(t, 1, 2.0)[-1] == 1.0
    assert basis_function(t, 1, 1, 2.0) == 1.0
