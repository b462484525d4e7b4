"""Bad input to knots, basis functions and B-spline curves: a ValueError naming the argument.

Every case is checked with ``pytest.raises(ValueError, match=<argument name>)``; none may
surface as a numpy IndexError, a NaN, an empty result or a silent extrapolation.
"""

import numpy as np
import pytest

from geolab import (
    BSplineCurve,
    basis_function,
    basis_functions,
    basis_pieces,
    clamped_knots,
    overlap_counts,
    uniform_knots,
    valid_domain,
)

GOOD = uniform_knots(7)  # 7 intervals: 4 cubic control points, domain [3, 4]
P4 = np.zeros((4, 2))

# (argument name, callable) pairs
CASES = {
    # knots
    "decreasing knots": ("knots", lambda: basis_functions([0, 1, 3, 2, 4], 1, 1.0)),
    "NaN knot": ("knots", lambda: basis_functions([0, 1, np.nan, 3], 1, 1.0)),
    "infinite knot": ("knots", lambda: valid_domain([0, 1, 2, np.inf], 1)),
    "2-D knots": ("knots", lambda: overlap_counts([[0, 1], [2, 3]], 1)),
    "text knots": ("knots", lambda: valid_domain(["a", "b"], 0)),
    "single knot": ("knots", lambda: basis_functions([1.0], 0, 1.0)),
    "all knots equal": ("knots", lambda: basis_functions([1.0, 1.0, 1.0], 0, 1.0)),
    "too few knots for p": ("knots", lambda: basis_functions([0, 1, 2], 2, 1.0)),
    "too few knots, pieces": ("knots", lambda: basis_pieces([0, 1, 2], 0, 2)),
    "no trimmed domain": ("knots", lambda: valid_domain(uniform_knots(6), 3)),
    "curve knots decrease": ("knots", lambda: BSplineCurve(P4, 3, [0, 1, 2, 3, 4, 6, 5, 7])),
    "curve knots NaN": ("knots", lambda: BSplineCurve(P4, 3, [0, 1, 2, 3, 4, 5, 6, np.nan])),
    "curve domain empty": ("knots", lambda: BSplineCurve(P4, 3, [0, 1, 2, 3, 3, 5, 6, 7])),
    "k negative": ("k", lambda: uniform_knots(-1)),
    "k not an integer": ("k", lambda: uniform_knots(2.5)),
    "n_points below p+1": ("n_points", lambda: clamped_knots(2, 3)),
    # degree
    "negative p": ("p", lambda: basis_functions(GOOD, -1, 1.0)),
    "fractional p": ("p", lambda: basis_functions(GOOD, 1.5, 1.0)),
    "boolean p": ("p", lambda: valid_domain(GOOD, True)),
    "text p": ("p", lambda: overlap_counts(GOOD, "2")),
    "curve negative p": ("p", lambda: BSplineCurve(P4, -2)),
    "curve fractional p": ("p", lambda: BSplineCurve(P4, 2.5)),
    "clamped negative p": ("p", lambda: clamped_knots(4, -1)),
    # control points
    "too many points": ("P", lambda: BSplineCurve(np.zeros((5, 2)), 3, GOOD)),
    "too few points": ("P", lambda: BSplineCurve(np.zeros((3, 2)), 3, GOOD)),
    "fewer than p+1 points": ("P", lambda: BSplineCurve(np.zeros((3, 2)), 3)),
    "P 1-D": ("P", lambda: BSplineCurve(np.zeros(4), 3)),
    "P 3-D": ("P", lambda: BSplineCurve(np.zeros((4, 2, 2)), 3)),
    "P empty": ("P", lambda: BSplineCurve(np.zeros((0, 2)), 0)),
    "P NaN": ("P", lambda: BSplineCurve([[0, 0], [1, np.nan], [2, 0], [3, 0]], 3)),
    "P ragged": ("P", lambda: BSplineCurve([[0, 0], [1], [2, 0], [3, 0]], 3)),
    "with_points count": ("P", lambda: BSplineCurve(P4, 3).with_points(np.zeros((5, 2)))),
    # parameters
    "u below the domain": ("u", lambda: BSplineCurve(P4, 3)(2.5)),
    "u above the domain": ("u", lambda: BSplineCurve(P4, 3)([3.5, 4.5])),
    "u outside the knot range": ("u", lambda: basis_functions(GOOD, 2, [-0.5, 1.0])),
    "u beyond the last knot": ("u", lambda: basis_function(GOOD, 0, 2, 7.5)),
    "u NaN, curve": ("u", lambda: BSplineCurve(P4, 3)([3.5, np.nan])),
    "u NaN, basis": ("u", lambda: basis_functions(GOOD, 2, np.nan)),
    "u infinite": ("u", lambda: BSplineCurve(P4, 3)(np.inf)),
    "u text": ("u", lambda: BSplineCurve(P4, 3)("3.5")),
    # indices and orders
    "segment index too large": ("j", lambda: BSplineCurve(P4, 3).segment(1)),
    "segment index negative": ("j", lambda: BSplineCurve(P4, 3).segment(-1)),
    "segment index fractional": ("j", lambda: BSplineCurve(P4, 3).segment(0.5)),
    "i too large": ("i", lambda: basis_function(GOOD, 5, 2, 1.0)),
    "i negative": ("i", lambda: basis_function(GOOD, -1, 2, 1.0)),
    "i too large, pieces": ("i", lambda: basis_pieces([0, 1, 2, 3], 1, 2)),
    "derivative negative, basis": ("derivative", lambda: basis_functions(GOOD, 2, 1.0, -1)),
    "derivative negative, curve": ("derivative", lambda: BSplineCurve(P4, 3)(3.5, -1)),
    "derivative fractional": ("derivative", lambda: BSplineCurve(P4, 3)(3.5, 0.5)),
    "sample too few": ("n", lambda: BSplineCurve(P4, 3).sample(1)),
    # multiplicity above p+1 (it would drop a control point)
    "knot repeated p+2 times": (
        "knots",
        lambda: BSplineCurve(np.zeros((5, 2)), 1, [0, 1, 2, 2, 2, 3, 4]),
    ),
    "end knot repeated p+2 times": (
        "knots",
        lambda: BSplineCurve(np.zeros((3, 2)), 1, [0, 0, 0, 1, 2, 2]),
    ),
    # complex numbers and booleans where real numbers are meant
    "complex P": ("P", lambda: BSplineCurve([[0, 0], [1, 1j], [2, 0], [3, 0]], 3)),
    "complex u": ("u", lambda: BSplineCurve(P4, 3)(3.5 + 0j)),
    "complex knots": ("knots", lambda: valid_domain(np.arange(8) + 0j, 3)),
    "boolean P": ("P", lambda: BSplineCurve(np.ones((4, 2), dtype=bool), 3)),
    "boolean in a list of P": ("P", lambda: BSplineCurve([[0, 0], [1, True], [2, 0], [3, 0]], 3)),
    "boolean u": ("u", lambda: BSplineCurve(P4, 3)(True)),
    "boolean knots": ("knots", lambda: basis_functions([False, True, True], 0, 0.5)),
    "boolean derivative": ("derivative", lambda: BSplineCurve(P4, 3)(3.5, derivative=True)),
    # the curve's basis is checked like the call
    "basis u outside": ("u", lambda: BSplineCurve(P4, 3).basis(2.0)),
    "basis u list outside": ("u", lambda: BSplineCurve(P4, 3).basis([3.5, 4.5])),
    "basis u NaN": ("u", lambda: BSplineCurve(P4, 3).basis([np.nan])),
    "basis derivative": ("derivative", lambda: BSplineCurve(P4, 3).basis(3.5, -1)),
}


@pytest.mark.parametrize("case", list(CASES), ids=list(CASES))
def test_bad_input_gets_a_value_error_naming_the_argument(case):
    name, call = CASES[case]
    with pytest.raises(ValueError, match=rf"^{name}\b") as info:
        call()
    # raised by geolab's checks, not by numpy (whose AxisError is a ValueError subclass too)
    assert type(info.value) is ValueError


def test_parameters_a_rounding_error_past_the_end_are_accepted():
    curve = BSplineCurve(P4, 3)
    a, b = curve.domain
    np.testing.assert_array_equal(curve([a - 1e-15, b + 1e-15]), curve([a, b]))
    with pytest.raises(ValueError, match="u"):
        curve(b + 1e-6)


def test_inputs_are_not_modified_and_knots_are_never_sorted():
    knots = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
    P = np.arange(8.0).reshape(4, 2)
    curve = BSplineCurve(P, 3, knots)
    P[0, 0] = 100.0
    assert curve.P[0, 0] == 0.0
    with pytest.raises(ValueError, match="knots"):
        BSplineCurve(P, 3, knots[::-1])


def test_the_curve_basis_takes_scalars_lists_and_any_shape():
    curve = BSplineCurve(P4, 3)  # knots 0..7, domain [3, 4]
    ref = basis_functions(GOOD, 3, [3.0, 3.5, 4.0])
    np.testing.assert_allclose(curve.basis([3.0, 3.5, 4.0]), ref, rtol=0, atol=1e-15)
    np.testing.assert_allclose(curve.basis(3.5), ref[1], rtol=0, atol=1e-15)
    assert curve.basis(np.full((2, 3), 3.25)).shape == (2, 3, 4)


def test_knot_insertion_errors_name_the_argument_the_caller_passed():
    from geolab import insert_knot, insertion_coefficients, refine_knots

    curve = BSplineCurve(np.zeros((7, 2)), 3)  # knots 0..10, domain [3, 7]
    with pytest.raises(ValueError, match="^new_knots .*4.0.* 3 time"):
        refine_knots(curve, [4, 4, 4])
    constant = BSplineCurve(np.zeros((3, 2)), 0)
    with pytest.raises(ValueError, match="^shape .*degree 0 has no interior"):
        insert_knot(constant, 1.5)
    with pytest.raises(ValueError, match="^shape .*degree 0 has no interior"):
        refine_knots(constant, [1.5])
    with pytest.raises(ValueError, match="^p .*degree 0 has no interior"):
        insertion_coefficients([0, 1, 2, 3], 0, 1.5)


def test_surface_errors_name_the_argument_the_caller_passed():
    from geolab import NurbsSurface

    with pytest.raises(ValueError, match="^P has 2 control points, but degree p=2"):
        NurbsSurface(np.zeros((2, 4, 3)), np.ones((2, 4)), 2, 2)
    with pytest.raises(ValueError, match="^P has 1 control points in the v direction"):
        NurbsSurface(np.zeros((4, 1, 3)), np.ones((4, 1)), 2, 1)
    flat = NurbsSurface(np.zeros((3, 3, 2)), np.ones((3, 3)), 1, 1)
    with pytest.raises(ValueError, match="^weld"):
        flat.tessellate(4, 4, weld=True)
    with pytest.raises(ValueError, match="^knots_u repeats"):
        NurbsSurface(np.zeros((4, 3, 3)), np.ones((4, 3)), 1, 1, [0, 1, 1, 1, 2, 3])


def test_basis_functions_alone_may_be_drawn_on_knots_repeated_more_than_p_plus_1_times():
    # lesson 1 draws N_{i,0} on clamped cubic knots: a zero-length interval gives N = 0
    knots = [0, 0, 0, 1, 2, 2, 2]
    N = basis_functions(knots, 0, [0.0, 0.5, 1.5, 2.0])
    assert N.shape == (4, 6)
    np.testing.assert_array_equal(N[:, [0, 1, 4, 5]], 0.0)
    np.testing.assert_array_equal(N[:, 2], [1, 1, 0, 0])
