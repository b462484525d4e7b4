"""B-spline surfaces: against the naive double sum, scipy's NdBSpline and BSpline.design_matrix,
the NURBS surface with equal weights, finite differences; the shared surface API; bad input."""

import numpy as np
import pytest
from _surfaces import grid, nets  # (tests/ is on the path)
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline, NdBSpline

from geolab import (
    BSplineSurface,
    NurbsSurface,
    basis_function,
    clamped_knots,
    insert_knot,
    refine_knots,
)
from geolab.splines._surface import SURFACE_SAMPLES_PER_INTERVAL, Surface


def scale(S):
    return 1 + np.abs(S.P).max()


@pytest.mark.slow  # seconds of its own: full suite only
@given(nets())
def test_matches_the_naive_double_sum_of_basis_function_products(net):
    S = BSplineSurface(*net)
    P, p, q, ku, kv = net
    u, v = grid(S, 5, 6)
    expected = np.zeros(u.shape + v.shape + (3,))
    for a, x in enumerate(u):
        for b, y in enumerate(v):
            for i in range(P.shape[0]):
                for j in range(P.shape[1]):
                    expected[a, b] += (
                        basis_function(ku, i, p, x) * basis_function(kv, j, q, y) * P[i, j]
                    )
    assert np.abs(S(u, v) - expected).max() < 1e-12 * scale(S)


@given(nets())
def test_matches_scipy_ndbspline_and_the_design_matrices(net):
    S = BSplineSurface(*net)
    P, p, q, ku, kv = net
    u, v = grid(S)
    # NdBSpline leaves the base interval at the right end: nudge the last parameter inside
    uu, vv = np.meshgrid(
        np.minimum(u, np.nextafter(S.domain_u[1], -np.inf)),
        np.minimum(v, np.nextafter(S.domain_v[1], -np.inf)),
        indexing="ij",
    )
    ours = S(u, v)
    ref = NdBSpline((ku, kv), P, (p, q))(np.stack([uu, vv], axis=-1))
    assert np.abs(ours - ref).max() < 1e-10 * scale(S)
    # the tensor product of scipy's design matrices, N_u P N_v^T, with the right ends inside
    Du = BSpline.design_matrix(np.minimum(u, np.nextafter(S.domain_u[1], -np.inf)), ku, p)
    Dv = BSpline.design_matrix(np.minimum(v, np.nextafter(S.domain_v[1], -np.inf)), kv, q)
    product = np.einsum("ai,ijd,bj->abd", Du.toarray(), P, Dv.toarray())
    assert np.abs(ours - product).max() < 1e-10 * scale(S)


@given(nets(), st.integers(0, 2), st.integers(0, 2))
def test_partial_derivatives_match_scipy(net, k, l):
    S = BSplineSurface(*net)
    P, p, q, ku, kv = net
    u, v = grid(S, 7, 8)
    # inside the domain, off the knots, where both sides' polynomials agree
    u = u[1:-1] + 1e-3 * (u[1] - u[0])
    v = v[1:-1] + 1e-3 * (v[1] - v[0])
    uu, vv = np.meshgrid(u, v, indexing="ij")
    ref = NdBSpline((ku, kv), P, (p, q))(np.stack([uu, vv], axis=-1), nu=(k, l))
    assert np.abs(S(u, v, derivative=(k, l)) - ref).max() < 1e-8 * scale(S) * (
        1 + np.abs(ref).max()
    )


@given(nets())
def test_a_nurbs_surface_with_all_weights_one_is_the_bspline_surface(net):
    S = BSplineSurface(*net)
    P, p, q, ku, kv = net
    R = NurbsSurface(P, np.ones(P.shape[:2]), p, q, ku, kv)
    u, v = grid(S)
    assert np.abs(R(u, v) - S(u, v)).max() < 1e-13 * scale(S)
    for order in [(1, 0), (0, 1), (1, 1), (2, 1)]:
        np.testing.assert_allclose(
            R(u, v, derivative=order), S(u, v, derivative=order), rtol=1e-10, atol=1e-10 * scale(S)
        )
    back = R.to_bspline()
    assert type(back) is BSplineSurface and np.array_equal(back(u, v), S(u, v))
    Nu, Nv = S.basis(u, v)
    Ru, Rv = R.basis(u, v)
    assert np.array_equal(Nu, Ru) and np.array_equal(Nv, Rv)


def test_the_bilinear_patch_by_hand():
    P = [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
    S = BSplineSurface(P, 1, 1, [0, 0, 1, 1], [0, 0, 1, 1])
    # S(u, v) = (u, v, u v): S_u = (1, 0, v), S_v = (0, 1, u), S_uv = (0, 0, 1)
    np.testing.assert_allclose(S(0.25, 0.5), [0.25, 0.5, 0.125], rtol=0, atol=1e-15)
    np.testing.assert_allclose(S(0.25, 0.5, derivative=(1, 0)), [1, 0, 0.5], atol=1e-15)
    np.testing.assert_allclose(S(0.25, 0.5, derivative=(0, 1)), [0, 1, 0.25], atol=1e-15)
    np.testing.assert_allclose(S(0.25, 0.5, derivative=(1, 1)), [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(S(0.25, 0.5, derivative=(2, 0)), [0, 0, 0], atol=0)
    n = np.array([-0.5, -0.25, 1.0])
    np.testing.assert_allclose(S.normal(0.25, 0.5), n / np.linalg.norm(n), atol=1e-15)


def test_shapes_properties_and_sampling_defaults():
    rng = np.random.default_rng(3)
    S = BSplineSurface(rng.normal(size=(6, 5, 3)), 3, 2)  # uniform knots: 3 x 3 intervals
    assert isinstance(S, Surface) and S.n_intervals == (3, 3)
    assert S.domain == (S.domain_u, S.domain_v) == ((3.0, 6.0), (2.0, 5.0))
    u = np.full((2, 3), 4.0)
    v = np.linspace(2, 5, 4)
    assert S(4.0, 3.0).shape == (3,)
    assert S(u, v).shape == (2, 3, 4, 3) and S.normal(u, v).shape == (2, 3, 4, 3)
    assert S(u, 3.0, derivative=(1, 2)).shape == (2, 3, 3)
    Nu, Nv = S.basis(u, v, derivative=(1, 0))
    assert Nu.shape == (2, 3, 6) and Nv.shape == (4, 5)
    n = SURFACE_SAMPLES_PER_INTERVAL * 3 + 1
    su, sv, G = S.sample()
    assert su.shape == (n,) and sv.shape == (n,) and G.shape == (n, n, 3)
    V, F = S.tessellate()
    assert V.shape == (n * n, 3) and F.shape == (2 * (n - 1) ** 2, 3)
    np.testing.assert_array_equal(V, G.reshape(-1, 3))
    V, F, N = S.tessellate(4, 5, normals=True)
    assert V.shape == (20, 3) and N.shape == (20, 3)
    assert "BSplineSurface(net=6x5, p=3, q=2" in repr(S)


def test_with_points_shares_the_knots_and_checks_only_the_net():
    rng = np.random.default_rng(4)
    S = BSplineSurface(rng.normal(size=(4, 5, 3)), 2, 2, clamped_knots(4, 2))
    Q = rng.normal(size=(4, 5, 2))  # another dimension is allowed
    T = S.with_points(Q)
    assert T.knots_u is S.knots_u and T.knots_v is S.knots_v
    u, v = grid(S)
    np.testing.assert_allclose(
        T(u, v), BSplineSurface(Q, 2, 2, S.knots_u, S.knots_v)(u, v), rtol=0, atol=1e-15
    )
    assert S.dimension == 3 and T.dimension == 2 and not T.P.flags.writeable
    with pytest.raises(ValueError, match="^P must have shape"):
        S.with_points(Q[:3])
    with pytest.raises(ValueError, match="^P"):
        S.with_points(np.full((4, 5, 3), np.nan))


@pytest.mark.parametrize("direction", ["u", "v"])
def test_knot_insertion_keeps_the_surface_and_matches_scipy(direction):
    rng = np.random.default_rng(6)
    S = BSplineSurface(rng.normal(size=(6, 5, 3)), 3, 2, None, clamped_knots(5, 2))
    x = 4.3 if direction == "u" else 0.45
    T = insert_knot(S, x, 2, direction=direction)
    assert type(T) is BSplineSurface
    axis = "uv".index(direction)
    assert T.P.shape[axis] == S.P.shape[axis] + 2
    u, v = grid(S, 31, 37)
    assert np.abs(T(u, v) - S(u, v)).max() < 1e-12 * scale(S)
    knots, degree = (S.knots_u, S.p) if direction == "u" else (S.knots_v, S.q)
    ref = BSpline(knots, np.moveaxis(S.P, axis, 0), degree).insert_knot(x, 2)
    np.testing.assert_array_equal(T.knots_u if direction == "u" else T.knots_v, ref.t)
    np.testing.assert_allclose(np.moveaxis(T.P, axis, 0), ref.c, rtol=0, atol=1e-12)
    R = refine_knots(S, [x, x + 0.01], direction=direction)
    assert np.abs(R(u, v) - S(u, v)).max() < 1e-12 * scale(S)


@pytest.mark.parametrize("cls", [BSplineSurface, NurbsSurface])
def test_the_callers_arrays_are_neither_frozen_nor_kept(cls):
    rng = np.random.default_rng(7)
    P = rng.normal(size=(4, 5, 3))
    w = rng.uniform(0.5, 2.0, (4, 5))
    ku, kv = clamped_knots(4, 2), clamped_knots(5, 3)
    args = (P, w, 2, 3, ku, kv) if cls is NurbsSurface else (P, 2, 3, ku, kv)
    S = cls(*args)
    u, v = grid(S)
    before = S(u, v)
    for arr in (P, w, ku, kv):
        assert arr.flags.writeable
    P[:] = 0.0
    w[:] = 9.0
    ku[-3:] = 5.0  # (knots that the surface would refuse, had it kept them)
    kv[:] = np.arange(kv.size)
    np.testing.assert_array_equal(S(u, v), before)
    assert not S.P.flags.writeable and not S.knots_u.flags.writeable
    # with_points and with_weights copy too
    Q = rng.normal(size=(4, 5, 3))
    T = S.with_points(Q)
    after = T(u, v)
    Q[:] = 0.0
    assert Q.flags.writeable and np.array_equal(T(u, v), after)
    if cls is NurbsSurface:
        w2 = rng.uniform(0.5, 2.0, (4, 5))
        W = S.with_weights(w2)
        after = W(u, v)
        w2[:] = 1.0
        assert w2.flags.writeable and np.array_equal(W(u, v), after)


@pytest.mark.parametrize(
    "args, match",
    [
        (([[[0.0, 0.0]]], 1, 1), "^P has 1 control points"),
        ((np.zeros((3, 3)), 1, 1), "^P must be a control net"),
        ((np.zeros((3, 3, 2)), -1, 1), "^p"),
        ((np.zeros((3, 3, 2)), 1, 1.5), "^q"),
        ((np.zeros((3, 3, 2)), 1, 1, [0, 1, 2]), "^P has 3 control points, but 3 knots_u"),
        ((np.zeros((3, 3, 2)), 1, 1, None, [0, 2, 1, 3, 4]), "^knots_v"),
        ((np.full((3, 3, 2), np.nan), 1, 1), "^P must contain only finite"),
    ],
)
def test_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        BSplineSurface(*args)


def test_bad_parameters():
    S = BSplineSurface(np.zeros((3, 3, 3)) + np.arange(3.0)[:, None, None], 1, 1)
    with pytest.raises(ValueError, match="^u = .* lies outside"):
        S(0.5, 1.5)
    with pytest.raises(ValueError, match="^v"):
        S(1.5, np.nan)
    with pytest.raises(ValueError, match="^derivative"):
        S(1.5, 1.5, derivative=1)
    with pytest.raises(ValueError, match="^nu"):
        S.sample(1, 5)
    with pytest.raises(ValueError, match="normal is undefined"):
        S.normal(1.5, 1.5)  # the net is a line: S_v = 0 everywhere
    with pytest.raises(ValueError, match="^normals=True needs a surface in 3-D"):
        BSplineSurface(np.zeros((3, 3, 2)), 1, 1).tessellate(4, 4, normals=True)
