"""Knot insertion (Boehm) and refinement: the shape never moves, clamped or not."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from geolab import (
    BSplineCurve,
    BSplineSurface,
    NurbsCurve,
    NurbsSurface,
    basis_functions,
    clamped_knots,
    insert_knot,
    insertion_coefficients,
    nurbs_circle,
    refine_knots,
    uniform_knots,
)

HAS_SCIPY_INSERT = hasattr(BSpline, "insert_knot")


@st.composite
def curves(draw, rational=None):
    """A random B-spline or NURBS curve on clamped, uniform (notes) or random unclamped knots."""
    p = draw(st.integers(1, 4))
    n_points = draw(st.integers(p + 1, p + 6))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    P = rng.uniform(-5, 5, (n_points, draw(st.integers(1, 3))))
    kind = draw(st.sampled_from(["clamped", "uniform", "random"]))
    if kind == "clamped":
        knots = clamped_knots(n_points, p)
    elif kind == "uniform":
        knots = uniform_knots(n_points + p)
    else:
        knots = np.cumsum(np.r_[0, rng.uniform(0.2, 2.0, n_points + p)])
    if knots[n_points] <= knots[p]:  # pragma: no cover - the counts above always leave a domain
        knots = uniform_knots(n_points + p)
    if rational is None:
        rational = draw(st.booleans())
    if rational:
        return NurbsCurve(P, rng.uniform(0.2, 5.0, n_points), p, knots)
    return BSplineCurve(P, p, knots)


def pick_knot(draw, curve):
    """A parameter in the closed domain: sometimes an end, sometimes an existing knot."""
    a, b = curve.domain
    inner = [t for t in curve.knots if a <= t <= b]
    choice = draw(st.sampled_from(["end_a", "end_b", "knot", "inside", "inside"]))
    if choice == "end_a":
        return a
    if choice == "end_b":
        return b
    if choice == "knot":
        return float(draw(st.sampled_from(inner)))
    return draw(st.floats(a, b, allow_nan=False))


def snap(curve, u):
    """A parameter within round-off of a knot is that knot (as insert_knot does)."""
    from geolab.checks import KNOT_RTOL

    a, b = curve.domain
    near = np.abs(curve.knots - u) <= KNOT_RTOL * (b - a)
    return float(curve.knots[near][0]) if near.any() else u


def multiplicity(knots, u):
    return int(np.count_nonzero(knots == u))


def max_deviation(before, after):
    u = np.linspace(*before.domain, 501)
    return np.abs(before(u) - after(u)).max() / max(1.0, np.abs(before.P).max())


@given(curves(), st.data())
def test_insertion_never_moves_the_curve(curve, data):
    u = snap(curve, pick_knot(data.draw, curve))
    room = curve.p - multiplicity(curve.knots, u)
    assume(room >= 1)  # (a full knot is refused: the test below)
    times = data.draw(st.integers(1, room))
    finer = insert_knot(curve, u, times)
    assert type(finer) is type(curve)
    assert finer.domain == curve.domain
    assert len(finer.P) == len(curve.P) + times
    assert np.array_equal(finer.knots, np.sort(np.r_[curve.knots, [u] * times]))
    assert max_deviation(curve, finer) < 1e-12
    if isinstance(curve, NurbsCurve):
        assert np.all(finer.w > 0)


@given(curves(rational=False), st.data())
def test_control_points_agree_with_scipy(curve, data):
    if not HAS_SCIPY_INSERT:
        pytest.skip("scipy >= 1.15 needed for BSpline.insert_knot")
    a, b = curve.domain
    u = snap(curve, data.draw(st.floats(a, b, allow_nan=False)))
    room = curve.p - multiplicity(curve.knots, u)
    assume(room >= 1)
    times = data.draw(st.integers(1, room))
    ours = insert_knot(curve, u, times)
    ref = BSpline(curve.knots, curve.P, curve.p).insert_knot(u, times)
    assert np.array_equal(ours.knots, ref.t)
    assert np.allclose(ours.P, ref.c, atol=1e-12, rtol=1e-12)


@given(curves(), st.data())
def test_a_knot_filled_up_to_the_degree_is_refused_and_the_curve_kept(curve, data):
    """Fill a knot up to multiplicity p (from any start), then one more insertion is refused."""
    u = snap(curve, pick_knot(data.draw, curve))
    room = curve.p - multiplicity(curve.knots, u)
    full = insert_knot(curve, u, room) if room >= 1 else curve
    assert multiplicity(full.knots, u) >= curve.p
    assert max_deviation(curve, full) < 1e-12
    with pytest.raises(ValueError, match="^u = .*multiplicity"):
        insert_knot(full, u)


def test_unclamped_right_end_against_direct_evaluation():
    """Inserting the right end of the domain of unclamped knots (scipy's evaluation of the
    result at that end leaves the base interval, so compare with the basis directly)."""
    from geolab import basis_functions

    rng = np.random.default_rng(5)
    curve = BSplineCurve(rng.normal(size=(7, 2)), 3)  # knots 0..10, domain [3, 7]
    finer = insert_knot(curve, 7.0, 2)
    u = np.linspace(3, 7, 201)
    direct = basis_functions(finer.knots, 3, u) @ finer.P
    assert np.abs(direct - curve(u)).max() < 1e-12
    assert np.abs(finer(u) - curve(u)).max() < 1e-12


def test_the_boehm_step_by_step_on_the_notes_cubic():
    """Uniform knots 0..10, p = 3, 7 points: the formula Q_i = α_i P_i + (1-α_i) P_{i-1}."""
    rng = np.random.default_rng(0)
    P = rng.uniform(0, 10, (7, 2))
    curve = BSplineCurve(P, 3)
    k, alpha = insertion_coefficients(curve.knots, 3, 4.25)
    assert k == 4
    i = np.arange(k - 3 + 1, k + 1)
    assert np.allclose(alpha, (4.25 - i) / 3)  # u_i = i on uniform knots
    Q = np.vstack([P[: k - 2], alpha[:, None] * P[i] + (1 - alpha[:, None]) * P[i - 1], P[k:]])
    finer = insert_knot(curve, 4.25)
    assert np.array_equal(finer.P, Q)
    assert max_deviation(curve, finer) < 1e-14


def test_insertion_coefficients_at_existing_and_end_knots():
    k, alpha = insertion_coefficients(clamped_knots(6, 2), 2, 0.5)
    t = clamped_knots(6, 2)
    assert t[k] == 0.5 < t[k + 1]
    assert alpha[-1] == 0  # α_k = (u - u_k)/(...) vanishes when u = u_k
    k, alpha = insertion_coefficients(uniform_knots(10), 3, 7.0)
    assert k == 6 and alpha.shape == (3,)


@given(curves(), st.data())
def test_refinement_keeps_the_shape_and_matches_least_squares(curve, data):
    a, b = curve.domain
    new = data.draw(st.lists(st.floats(a, b, allow_nan=False), min_size=1, max_size=6))
    new = [snap(curve, x) for x in new]
    counts = {}
    for x in np.r_[curve.knots, new]:
        counts[x] = counts.get(x, 0) + 1
    assume(all(counts[x] <= curve.p for x in new))  # (too many: the test below)
    finer = refine_knots(curve, new)
    assert len(finer.P) == len(curve.P) + len(new)
    assert max_deviation(curve, finer) < 1e-12
    # independent reference: the refined knots are the old ones and the new ones, sorted, and
    # the refined (homogeneous) control points are the unique coefficients that reproduce the
    # old curve in the refined basis (the old space lies in the new one): least squares on a
    # dense sample, with the basis from basis_functions, not from Boehm's rule
    assert np.array_equal(finer.knots, np.sort(np.r_[curve.knots, new]))
    u = np.linspace(*curve.domain, 40 * len(finer.P))
    N = basis_functions(finer.knots, curve.p, u)
    homogeneous = isinstance(curve, NurbsCurve)
    old = curve.homogeneous_points if homogeneous else curve.P
    target = basis_functions(curve.knots, curve.p, u) @ old
    # (a function whose support misses the domain, after inserting an end of unclamped
    # knots, does not act on the curve: its coefficient is free, so it is left out)
    acts = np.abs(N).max(axis=0) > 0
    Q = np.linalg.lstsq(N[:, acts], target, rcond=None)[0]
    got = finer.homogeneous_points if homogeneous else finer.P
    assert np.allclose(got[acts], Q, atol=1e-8 * max(1.0, np.abs(old).max()))


@given(curves(), st.data())
def test_refinement_refuses_a_multiplicity_above_the_degree(curve, data):
    """Ask for one copy too many of a knot (plus other valid ones): refused as a whole."""
    u = snap(curve, pick_knot(data.draw, curve))
    extra = max(1, curve.p + 1 - multiplicity(curve.knots, u))  # one above the degree
    a, b = curve.domain
    others = [x for x in data.draw(st.lists(st.floats(a, b), max_size=3)) if snap(curve, x) != u]
    request = data.draw(st.permutations([u] * extra + others))
    with pytest.raises(ValueError, match="^new_knots holds .*exceed the degree"):
        refine_knots(curve, request)


def test_refined_circle_is_still_exact():
    circle = refine_knots(nurbs_circle(2.0), np.linspace(0.03, 0.97, 12))
    u = np.linspace(0, 1, 5001)
    assert np.abs(np.linalg.norm(circle(u), axis=1) - 2.0).max() < 1e-12
    assert np.all(circle.w > 0) and circle.p == 2


def test_bad_input():
    curve = BSplineCurve(np.arange(14.0).reshape(7, 2), 3)  # domain [3, 7]
    with pytest.raises(ValueError, match="^u = .*2.5.* lies outside"):
        insert_knot(curve, 2.5)
    with pytest.raises(ValueError, match="^u"):
        insert_knot(curve, np.nan)
    with pytest.raises(ValueError, match="^u = 5.0 already has multiplicity 1"):
        insert_knot(curve, 5.0, times=3)
    with pytest.raises(ValueError, match="^u = 4.5 already has multiplicity 3"):
        insert_knot(insert_knot(curve, 4.5, 3), 4.5)
    with pytest.raises(ValueError, match="^times"):
        insert_knot(curve, 4.5, times=0)
    with pytest.raises(ValueError, match="^direction"):
        insert_knot(curve, 4.5, direction="u")
    with pytest.raises(ValueError, match="^shape"):
        insert_knot(np.zeros((4, 2)), 0.5)
    with pytest.raises(ValueError, match="^new_knots"):
        refine_knots(curve, [4.0, 7.5])
    with pytest.raises(ValueError, match="^new_knots"):
        refine_knots(curve, [[4.0]])
    clamped = BSplineCurve(np.zeros((5, 2)), 2, clamped_knots(5, 2))
    with pytest.raises(ValueError, match="^u = 0.0 already has multiplicity 3"):
        insert_knot(clamped, 0.0)
    with pytest.raises(ValueError, match="^u"):
        insertion_coefficients(clamped.knots, 2, 1.5)
    with pytest.raises(ValueError, match="^knots"):
        insertion_coefficients([0, 2, 1, 3, 4, 5, 6], 2, 2.5)


@st.composite
def surfaces(draw):
    """A random NURBS or B-spline surface on clamped or uniform (notes) knots."""
    p, q = draw(st.integers(1, 3)), draw(st.integers(1, 3))
    n1, m1 = draw(st.integers(p + 1, p + 4)), draw(st.integers(q + 1, q + 4))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    ku = clamped_knots(n1, p) if draw(st.booleans()) else uniform_knots(n1 + p)
    kv = clamped_knots(m1, q) if draw(st.booleans()) else None
    P = rng.uniform(-3, 3, (n1, m1, 3))
    if draw(st.booleans()):
        return NurbsSurface(P, rng.uniform(0.3, 3, (n1, m1)), p, q, ku, kv)
    return BSplineSurface(P, p, q, ku, kv)


def surface_knot(S, direction, data):
    """(knots, degree, x): a parameter of the direction's domain, snapped onto a near knot."""
    knots, degree = (S.knots_u, S.p) if direction == "u" else (S.knots_v, S.q)
    domain = S.domain_u if direction == "u" else S.domain_v
    x = data.draw(st.floats(*domain, allow_nan=False))
    near = np.abs(knots - x) <= 1e-12 * (domain[1] - domain[0])
    return knots, degree, (float(knots[near][0]) if near.any() else x)


@given(surfaces(), st.sampled_from(["u", "v"]), st.data())
def test_surface_insertion_never_moves_the_surface(S, direction, data):
    knots, degree, x = surface_knot(S, direction, data)
    room = degree - multiplicity(knots, x)
    assume(room >= 1)  # (a full knot is refused: the test below)
    times = data.draw(st.integers(1, room))
    T = insert_knot(S, x, times, direction=direction)
    assert type(T) is type(S)
    axis = 0 if direction == "u" else 1
    assert T.P.shape[axis] == S.P.shape[axis] + times
    assert T.P.shape[1 - axis] == S.P.shape[1 - axis]
    u = np.linspace(*S.domain_u, 23)
    v = np.linspace(*S.domain_v, 29)
    assert np.abs(T(u, v) - S(u, v)).max() < 1e-12 * max(1, np.abs(S.P).max())
    if HAS_SCIPY_INSERT:  # the homogeneous net agrees with scipy's insertion, row by row
        rational = isinstance(S, NurbsSurface)
        net, finer = (S.homogeneous_points, T.homogeneous_points) if rational else (S.P, T.P)
        ref = BSpline(knots, np.moveaxis(net, axis, 0), degree).insert_knot(x, times)
        assert np.array_equal(ref.t, T.knots_u if direction == "u" else T.knots_v)
        assert np.allclose(np.moveaxis(finer, axis, 0), ref.c, atol=1e-12)


@given(surfaces(), st.sampled_from(["u", "v"]), st.data())
def test_a_full_surface_knot_is_refused(S, direction, data):
    knots, degree, x = surface_knot(S, direction, data)
    room = degree - multiplicity(knots, x)
    full = insert_knot(S, x, room, direction=direction) if room >= 1 else S
    with pytest.raises(ValueError, match=f"exceed the degree {'pq'[direction == 'v']}"):
        insert_knot(full, x, direction=direction)


def test_surface_refinement_and_bad_directions():
    from geolab import nurbs_sphere

    S = nurbs_sphere(1.0)
    T = refine_knots(refine_knots(S, [0.1, 0.3, 0.9], direction="u"), [0.6, 0.7], direction="v")
    assert T.P.shape == (8, 11, 3)
    G = T(np.linspace(0, 1, 51), np.linspace(0, 1, 51))
    assert np.abs(np.linalg.norm(G, axis=-1) - 1).max() < 1e-12
    with pytest.raises(ValueError, match="^direction must be given"):
        insert_knot(S, 0.3)
    with pytest.raises(ValueError, match="^direction must be one of"):
        insert_knot(S, 0.3, direction="w")
    with pytest.raises(ValueError, match="^direction must be one of"):
        refine_knots(S, [0.3], direction=0)
    with pytest.raises(ValueError, match="exceed the degree q = 2"):
        insert_knot(S, 0.5, direction="v")
    with pytest.raises(ValueError, match="^u = .* lies outside"):
        insert_knot(S, 1.5, direction="v")


def test_a_knot_one_ulp_from_an_existing_one_far_from_zero_is_that_knot():
    knots = 1.7e9 + np.arange(11.0)  # time stamps: one ulp is 2.4e-7 here
    curve = BSplineCurve(np.random.default_rng(2).normal(size=(7, 2)), 3, knots)
    x = np.nextafter(knots[5], np.inf)
    finer = insert_knot(curve, x)
    assert np.count_nonzero(finer.knots == knots[5]) == 2  # no sliver interval of one ulp
    u = np.linspace(*curve.domain, 51)
    assert np.abs(finer(u) - curve(u)).max() < 1e-12 * np.abs(curve.P).max()
