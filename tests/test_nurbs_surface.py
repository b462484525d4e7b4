"""NURBS surfaces: the tensor-product formula on a grid, derivatives, normals, bad input."""

import numpy as np
import pytest
from _surfaces import grid, nets
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import NdBSpline

from geolab import NurbsSurface, basis_function, clamped_knots, nurbs_sphere, uniform_knots


@st.composite
def surfaces(draw, rational=True, dim=3):
    P, p, q, ku, kv = draw(nets(dim, min_p=1))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    w = rng.uniform(0.3, 3.0, P.shape[:2]) if rational else np.ones(P.shape[:2])
    return NurbsSurface(P, w, p, q, ku, kv)


@given(surfaces())
def test_matches_the_double_sum(S):
    u, v = grid(S)
    Nu = np.stack([basis_function(S.knots_u, i, S.p, u) for i in range(S.P.shape[0])], 1)
    Nv = np.stack([basis_function(S.knots_v, j, S.q, v) for j in range(S.P.shape[1])], 1)
    num = np.einsum("ai,bj,ijd->abd", Nu, Nv, S.P * S.w[..., None])
    den = np.einsum("ai,bj,ij->ab", Nu, Nv, S.w)
    assert np.abs(S(u, v) - num / den[..., None]).max() < 1e-12 * (1 + np.abs(S.P).max())


@given(surfaces(rational=False))
def test_equal_weights_give_the_tensor_product_bspline_of_scipy(S):
    u, v = grid(S)
    ref = NdBSpline((S.knots_u, S.knots_v), S.P, (S.p, S.q))
    uu, vv = np.meshgrid(u, v, indexing="ij")
    # scipy's right ends: nudge the last parameter inside so it stays on the base interval
    uu = np.minimum(uu, np.nextafter(S.domain_u[1], -np.inf))
    vv = np.minimum(vv, np.nextafter(S.domain_v[1], -np.inf))
    expected = ref(np.stack([uu, vv], axis=-1))
    assert np.abs(S(u, v) - expected).max() < 1e-10 * (1 + np.abs(S.P).max())
    doubled = S.with_weights(np.full(S.w.shape, 2.5))
    assert np.abs(doubled(u, v) - S(u, v)).max() < 1e-12 * (1 + np.abs(S.P).max())


@given(surfaces())
def test_partial_derivatives_match_finite_differences(S):
    (a, b), (c, d) = S.domain_u, S.domain_v
    h = 1e-6 * min(b - a, d - c)
    u = np.linspace(a + 2 * h, b - 2 * h, 7)
    v = np.linspace(c + 2 * h, d - 2 * h, 8)
    far_u = np.min(np.abs(u[:, None] - S.knots_u), axis=1) > 10 * h
    far_v = np.min(np.abs(v[:, None] - S.knots_v), axis=1) > 10 * h
    mask = far_u[:, None] & far_v[None, :]
    Su = (S(u + h, v) - S(u - h, v)) / (2 * h)
    Sv = (S(u, v + h) - S(u, v - h)) / (2 * h)
    Suv = (S(u + h, v, derivative=(0, 1)) - S(u - h, v, derivative=(0, 1))) / (2 * h)
    for exact, approx in (
        (S(u, v, derivative=(1, 0)), Su),
        (S(u, v, derivative=(0, 1)), Sv),
        (S(u, v, derivative=(1, 1)), Suv),
    ):
        scale = 1 + np.abs(exact).max()
        assert np.abs(exact - approx)[mask].max(initial=0) < 1e-4 * scale
    if S.p >= 2:
        Suu = (S(u + h, v, derivative=(1, 0)) - S(u - h, v, derivative=(1, 0))) / (2 * h)
        exact = S(u, v, derivative=(2, 0))
        assert np.abs(exact - Suu)[mask].max(initial=0) < 1e-4 * (1 + np.abs(exact).max())


def test_cross_check_with_geomdl():
    from geomdl import NURBS

    rng = np.random.default_rng(7)
    P = rng.uniform(-2, 2, (5, 6, 3))
    w = rng.uniform(0.3, 3, (5, 6))
    S = NurbsSurface(P, w, 3, 2, clamped_knots(5, 3), clamped_knots(6, 2))
    ref = NURBS.Surface()
    ref.degree_u, ref.degree_v = 3, 2
    Pw = np.concatenate([P * w[..., None], w[..., None]], axis=2)
    ref.set_ctrlpts(Pw.reshape(-1, 4).tolist(), 5, 6)
    ref.knotvector_u = S.knots_u.tolist()
    ref.knotvector_v = S.knots_v.tolist()
    u, v = grid(S, 6, 7)
    pairs = [(float(a), float(b)) for a in u for b in v]
    expected = np.array(ref.evaluate_list(pairs)).reshape(6, 7, 3)
    assert np.abs(S(u, v) - expected).max() < 1e-12
    d = ref.derivatives(0.3, 0.6, order=1)
    assert np.allclose(S(0.3, 0.6, derivative=(1, 0)), d[1][0], atol=1e-10)
    assert np.allclose(S(0.3, 0.6, derivative=(0, 1)), d[0][1], atol=1e-10)


@st.composite
def graph_surfaces(draw):
    """Height fields: P_ij = (x_i, y_j, z_ij) with increasing x_i, y_j and weights a_i b_j.

    x then depends on u alone and y on v alone, both strictly increasing (variation
    diminishing), so S_u × S_v = (…, …, x_u y_v) never vanishes and points up: the normal is
    defined everywhere and has a positive z component.
    """
    S = draw(surfaces())
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    n1, m1 = S.P.shape[:2]
    x = np.cumsum(rng.uniform(0.2, 2.0, n1))
    y = np.cumsum(rng.uniform(0.2, 2.0, m1))
    P = np.empty((n1, m1, 3))
    P[..., 0], P[..., 1] = x[:, None], y[None, :]
    P[..., 2] = rng.uniform(-3, 3, (n1, m1))
    w = np.outer(rng.uniform(0.3, 3.0, n1), rng.uniform(0.3, 3.0, m1))
    return NurbsSurface(P, w, S.p, S.q, S.knots_u, S.knots_v)


@given(graph_surfaces())
def test_normals_are_unit_and_orthogonal_to_the_partials(S):
    u, v = grid(S, 6, 6)
    N = S.normal(u, v)  # defined everywhere on a height field: no error allowed
    assert np.all(N[..., 2] > 0)
    assert np.allclose(np.linalg.norm(N, axis=-1), 1)
    for partial in (S(u, v, derivative=(1, 0)), S(u, v, derivative=(0, 1))):
        unit = partial / np.linalg.norm(partial, axis=-1, keepdims=True)
        assert np.abs(np.sum(N * unit, axis=-1)).max() < 1e-9
    cross = np.cross(S(u, v, derivative=(1, 0)), S(u, v, derivative=(0, 1)))
    assert np.all(np.sum(cross * N, axis=-1) > 0)


def test_sphere_normals_point_outwards_even_at_the_poles():
    S = nurbs_sphere(2.0)
    u = np.linspace(0, 1, 21)  # u = 0 and u = 1 are the poles
    v = np.linspace(0, 1, 17)
    assert np.abs(S.normal(u, v) - S(u, v) / 2.0).max() < 1e-12


def test_shapes():
    S = nurbs_sphere()
    assert S(0.3, 0.4).shape == (3,)
    assert S([0.3], 0.4).shape == (1, 3)
    assert S(0.3, [0.1, 0.2]).shape == (2, 3)
    assert S([0.1, 0.2, 0.3], [0.1, 0.2]).shape == (3, 2, 3)
    assert S.normal(0.5, 0.5).shape == (3,)
    u, v, G = S.sample(4, 5)
    assert u.shape == (4,) and v.shape == (5,) and G.shape == (4, 5, 3)
    assert S.homogeneous_points.shape == (5, 9, 4)
    same = NurbsSurface.from_homogeneous(S.homogeneous_points, 2, 2, S.knots_u, S.knots_v)
    assert np.allclose(same(u, v), G)
    moved = S.with_points(S.P + [1, 0, 0])
    assert np.allclose(moved(u, v), G + [1, 0, 0])
    assert S(np.full((2, 2), 0.5), [0.1, 0.2, 0.3]).shape == (2, 2, 3, 3)
    assert S.normal(np.full((2, 2), 0.5), 0.3).shape == (2, 2, 3)
    Nu, Nv = S.basis(np.full((2, 2), 0.5), 0.3)
    assert Nu.shape == (2, 2, 5) and Nv.shape == (9,)
    flat = NurbsSurface(np.zeros((3, 3, 2)), np.ones((3, 3)), 1, 1)
    assert flat(np.linspace(1, 2, 3), np.linspace(1, 2, 4)).shape == (3, 4, 2)


@pytest.mark.parametrize(
    "w, match",
    [
        (np.r_[0.0, np.ones(8)].reshape(3, 3), "positive"),
        (np.r_[-1.0, np.ones(8)].reshape(3, 3), "positive"),
        (np.r_[np.nan, np.ones(8)].reshape(3, 3), "finite"),
        (np.r_[np.inf, np.ones(8)].reshape(3, 3), "finite"),
        (np.ones((3, 2)), "one weight per control point"),
        (np.ones(9), "one weight per control point"),
    ],
)
def test_bad_weights(w, match):
    with pytest.raises(ValueError, match="^w") as info:
        NurbsSurface(np.zeros((3, 3, 3)), w, 1, 1)
    assert match in str(info.value)


def test_bad_input():
    P = np.random.default_rng(0).normal(size=(4, 5, 3))
    w = np.ones((4, 5))
    S = NurbsSurface(P, w, 2, 2)  # domains [2, 4] and [2, 5]
    with pytest.raises(ValueError, match="^P"):
        NurbsSurface(P[0], w, 2, 2)
    with pytest.raises(ValueError, match="^P"):
        NurbsSurface(P, w, 2, 2, knots_u=uniform_knots(8))
    with pytest.raises(ValueError, match="^P.*knots_v"):
        NurbsSurface(P, w, 2, 2, knots_v=uniform_knots(6))
    with pytest.raises(ValueError, match="^knots_u"):
        NurbsSurface(P, w, 2, 2, knots_u=[0, 1, 2, 4, 3, 5, 6, 7])
    with pytest.raises(ValueError, match="^q"):
        NurbsSurface(P, w, 2, -1)
    with pytest.raises(ValueError, match="^u"):
        S([1.5, 3.0], [3.0])
    with pytest.raises(ValueError, match="^v"):
        S([3.0], [5.5])
    with pytest.raises(ValueError, match="^v"):
        S([3.0], [np.nan])
    with pytest.raises(ValueError, match="^derivative"):
        S(3.0, 3.0, derivative=1)
    with pytest.raises(ValueError, match="^P has 2 control points in the v direction"):
        NurbsSurface(P[:, :2], w[:, :2], 2, 2)
    with pytest.raises(ValueError, match="^weld"):
        NurbsSurface(P[..., :2], w, 2, 2).tessellate(4, 4, weld=True)
    with pytest.raises(ValueError, match="^normals"):
        NurbsSurface(P[..., :2], w, 2, 2).tessellate(4, 4, normals=True)
    with pytest.raises(ValueError, match="^derivative"):
        S(3.0, 3.0, derivative=(-1, 0))
    with pytest.raises(ValueError, match="^P"):
        S.with_points(P[:3])
    with pytest.raises(ValueError, match="^normal needs"):
        NurbsSurface(P[..., :2], w, 2, 2).normal(3.0, 3.0)
    collapsed = NurbsSurface(np.zeros((4, 5, 3)), w, 2, 2)
    with pytest.raises(ValueError, match="normal is undefined"):
        collapsed.normal(3.0, 3.0)


def test_basis_matrices_give_the_tensor_product_formula():
    from geolab import basis_functions

    S = nurbs_sphere(1.0)
    u, v = np.linspace(0, 1, 6), np.linspace(0, 1, 7)
    Nu, Nv = S.basis(u, v)
    assert np.allclose(Nu, basis_functions(S.knots_u, 2, u))
    assert np.allclose(Nv, basis_functions(S.knots_v, 2, v))
    assert np.allclose(Nu.sum(axis=1), 1) and np.allclose(Nv.sum(axis=1), 1)
    num = np.stack([Nu @ (S.w * S.P[..., c]) @ Nv.T for c in range(3)], axis=-1)
    assert np.abs(num / (Nu @ S.w @ Nv.T)[..., None] - S(u, v)).max() < 1e-14
    dNu, _ = S.basis(u, v, derivative=(1, 0))
    assert np.allclose(dNu, basis_functions(S.knots_u, 2, u, derivative=1))


# -- properties of the tensor-product basis ---------------------------------------------------
@given(surfaces())
def test_rational_basis_is_a_partition_of_unity(S):
    """Σ_ij R_ij(u, v) = 1: a surface whose net is constant is that constant point, and
    translating the net translates the surface."""
    u, v = grid(S, 7, 8)
    c = np.array([1.5, -2.0, 0.25])
    constant = S.with_points(np.broadcast_to(c, S.P.shape))
    np.testing.assert_allclose(constant(u, v), np.broadcast_to(c, (7, 8, 3)), rtol=0, atol=1e-13)
    moved = S.with_points(S.P + c)
    np.testing.assert_allclose(moved(u, v), S(u, v) + c, rtol=0, atol=1e-12)
    # the basis matrices themselves: each row of Nu and of Nv sums to one
    Nu, Nv = S.basis(u, v)
    np.testing.assert_allclose(Nu.sum(axis=1), 1.0, rtol=0, atol=1e-14)
    np.testing.assert_allclose(Nv.sum(axis=1), 1.0, rtol=0, atol=1e-14)


@given(surfaces(), st.data())
def test_local_support_of_each_control_point(S, data):
    """Moving P_ij (or changing w_ij) changes S only on [u_i, u_{i+p+1}] × [v_j, v_{j+q+1}]."""
    n1, m1 = S.P.shape[:2]
    i = data.draw(st.integers(0, n1 - 1))
    j = data.draw(st.integers(0, m1 - 1))
    u, v = grid(S, 13, 15)
    Q = S.P.copy()
    Q[i, j] += [1.0, -2.0, 0.5]
    w = S.w.copy()
    w[i, j] *= 3.0
    tu, tv = S.knots_u, S.knots_v
    outside = ((u < tu[i]) | (u > tu[i + S.p + 1]))[:, None] | (
        (v < tv[j]) | (v > tv[j + S.q + 1])
    )[None, :]
    for other in (S.with_points(Q), S.with_weights(w)):
        changed = np.any(np.abs(other(u, v) - S(u, v)) > 1e-12, axis=-1)
        assert not np.any(changed & outside)
    # and it does change somewhere inside (the test can fail)
    inside = ((u > tu[i]) & (u < tu[i + S.p + 1]))[:, None] & ((v > tv[j]) & (v < tv[j + S.q + 1]))[
        None, :
    ]
    if inside.any():
        assert np.any(np.abs(S.with_points(Q)(u, v) - S(u, v))[inside] > 0)
