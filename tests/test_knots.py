"""Knot vectors: the notes' uniform knots, counting, overlap table, domain, span look-up."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from geolab import basis_functions, clamped_knots, overlap_counts, uniform_knots, valid_domain
from geolab.splines.knots import IntervalLocator, find_spans, nonempty_span_range


@st.composite
def knot_vectors(draw, max_p=4):
    """(knots, p): non-decreasing, non-uniform, with repeated knots (up to p+1 times)."""
    p = draw(st.integers(0, max_p))
    values = draw(st.lists(st.integers(-20, 20), min_size=2, max_size=9, unique=True))
    breaks = np.sort(np.array(values, float)) / 4
    mult = [draw(st.integers(1, p + 1)) for _ in breaks]
    t = np.repeat(breaks, mult)
    if t.size < p + 2:
        t = np.concatenate([t, t[-1] + np.arange(1, p + 3 - t.size)])
    return t, p


# -- the notes' numbers -------------------------------------------------------------------------
def test_uniform_knots_are_the_notes_integers():
    np.testing.assert_array_equal(uniform_knots(4), [0.0, 1.0, 2.0, 3.0, 4.0])
    assert uniform_knots(10).size == 11  # 10 intervals


def test_overlap_table_matches_the_notes_list():
    # N_{i,0}: no overlap; N_{i,1}: none in the first and last interval, 2 inside; N_{i,2}:
    # 1, 2, then 3 inside, 2, 1; N_{i,3}: 1, 2, 3, then 4 inside, 3, 2, 1.
    knots = uniform_knots(10)
    expected = {
        0: [1] * 10,
        1: [1] + [2] * 8 + [1],
        2: [1, 2] + [3] * 6 + [2, 1],
        3: [1, 2, 3] + [4] * 4 + [3, 2, 1],
    }
    for p, counts in expected.items():
        np.testing.assert_array_equal(overlap_counts(knots, p), counts)


def test_cubic_domain_is_trimmed_by_three_intervals_each_side():
    assert valid_domain(uniform_knots(10), 3) == (3.0, 7.0)  # the notes' cubic example
    for k in range(3, 12):
        for p in range(0, (k - 1) // 2 + 1):
            assert valid_domain(uniform_knots(k), p) == (float(p), float(k - p))


# -- properties ---------------------------------------------------------------------------------
@given(knot_vectors())
def test_overlap_counts_count_the_nonzero_functions_on_each_interval(data):
    t, p = data
    counts = overlap_counts(t, p)
    assert counts.shape == (t.size - 1,)
    for j in range(t.size - 1):
        if t[j + 1] == t[j]:
            assert counts[j] == 0
            continue
        mid = 0.5 * (t[j] + t[j + 1])
        assert counts[j] == np.count_nonzero(basis_functions(t, p, mid) > 0)


@given(knot_vectors())
def test_full_overlap_exactly_on_the_trimmed_domain_of_uniform_knots(data):
    _, p = data
    k = 2 * p + 3
    counts = overlap_counts(uniform_knots(k), p)
    a, b = valid_domain(uniform_knots(k), p)
    inside = (np.arange(k) >= a) & (np.arange(k) < b)
    assert np.all(counts[inside] == p + 1) and np.all(counts[~inside] < p + 1)


@given(st.integers(0, 5), st.integers(1, 12))
def test_clamped_knots(p, extra):
    n_points = p + extra
    t = clamped_knots(n_points, p)
    assert t.size == n_points + p + 1
    assert np.all(t[: p + 1] == 0) and np.all(t[-p - 1 :] == 1)
    assert np.all(np.diff(t) >= 0)
    assert valid_domain(t, p) == (0.0, 1.0)
    inner = np.diff(t[p : t.size - p])
    np.testing.assert_allclose(inner, inner[0])  # evenly spaced interior knots


@given(knot_vectors(), st.integers(0, 2**32 - 1))
def test_find_spans_gives_non_empty_spans_containing_u(data, seed):
    t, _p = data
    lo, hi = nonempty_span_range(t, 0, t.size - 1)
    u = np.concatenate([t, np.random.default_rng(seed).uniform(t[0], t[-1], 50)])
    spans = find_spans(t, u, lo, hi)
    assert np.all(t[spans] < t[spans + 1])
    assert np.all(t[spans] <= u)
    assert np.all((u < t[spans + 1]) | ((spans == hi) & (u == t[-1])))


breakpoints = st.lists(
    st.one_of(
        st.integers(-1000, 1000).map(float),
        st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False),
        st.integers(0, 40).map(lambda i: 1e-9 * i),  # a tight cluster
    ),
    min_size=2,
    max_size=60,
    unique=True,
).map(sorted)


@given(breakpoints, st.integers(0, 2**32 - 1))
def test_interval_locator_equals_searchsorted(values, seed):
    x = np.array(values)
    loc = IntervalLocator(x)
    rng = np.random.default_rng(seed)
    u = np.concatenate(
        [x, np.nextafter(x, np.inf), np.nextafter(x, -np.inf), rng.uniform(x[0], x[-1], 200)]
    )
    u = np.clip(u, x[0], x[-1])
    ref = np.clip(np.searchsorted(x, u, side="right") - 1, 0, x.size - 2)
    np.testing.assert_array_equal(loc.locate(u), ref)
    np.testing.assert_array_equal(loc.locate(u, np.empty_like(u)), ref)


def test_interval_locator_falls_back_for_extreme_clusters():
    x = np.concatenate([1e-300 * np.arange(50), [1.0]])
    loc = IntervalLocator(x)
    assert not loc._use_table  # a table fine enough would be absurdly large: binary search
    assert IntervalLocator(np.arange(11.0))._use_table
    tiny = IntervalLocator(np.array([0.0, 1e-310, 2e-310]))  # the table's scale overflows
    np.testing.assert_array_equal(tiny.locate(np.array([0.0, 1.5e-310, 2e-310])), [0, 1, 1])
    u = np.concatenate([x, [0.5, 1e-299]])
    ref = np.clip(np.searchsorted(x, u, side="right") - 1, 0, x.size - 2)
    np.testing.assert_array_equal(loc.locate(u), ref)


def test_nonempty_span_range_skips_repeated_knots():
    t = np.array([0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0])
    assert nonempty_span_range(t, 0, t.size - 1) == (2, 3)
    with pytest.raises(ValueError, match="knots"):
        valid_domain([0.0, 0.0, 1.0], 1)
