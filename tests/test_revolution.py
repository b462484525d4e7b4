"""Surfaces of revolution: exact cylinder, sphere and torus; revolve about any axis."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from geolab import (
    BSplineCurve,
    NurbsCurve,
    clamped_knots,
    nurbs_circle,
    nurbs_cylinder,
    nurbs_sphere,
    nurbs_torus,
    revolve,
)

AXES = {"x": 0, "y": 1, "z": 2}


def dense(S, n=201):
    return S(np.linspace(*S.domain_u, n), np.linspace(*S.domain_v, n))


@pytest.mark.parametrize("radius, height", [(1.0, 1.0), (0.01, 5.0), (30.0, 0.2)])
def test_cylinder_is_exact(radius, height):
    S = nurbs_cylinder(radius, height)
    G = dense(S)
    rel = np.abs(np.hypot(G[..., 0], G[..., 1]) - radius) / radius
    assert rel.max() < 1e-12
    assert G[..., 2].min() == 0 and abs(G[..., 2].max() - height) < 1e-15 * height
    N = S.normal(np.linspace(0, 1, 7), np.linspace(0, 1, 9))
    assert np.abs(N[..., 2]).max() < 1e-15
    radial = S(np.linspace(0, 1, 7), np.linspace(0, 1, 9))[..., :2] / radius
    assert np.abs(N[..., :2] - radial).max() < 1e-12  # outwards


@pytest.mark.parametrize("radius", [1.0, 1e-3, 250.0])
def test_sphere_is_exact(radius):
    S = nurbs_sphere(radius)
    assert S.P.shape == (5, 9, 3) and (S.p, S.q) == (2, 2)
    G = dense(S)
    assert np.abs(np.linalg.norm(G, axis=-1) / radius - 1).max() < 1e-12
    assert np.allclose(G[0], [0, 0, radius]) and np.allclose(G[-1], [0, 0, -radius])


@pytest.mark.parametrize("R, r", [(2.0, 0.5), (1.0, 0.99), (10.0, 0.1)])
def test_torus_is_exact(R, r):
    S = nurbs_torus(R, r)
    G = dense(S)
    rho = np.hypot(G[..., 0], G[..., 1])
    assert np.abs(np.hypot(rho - R, G[..., 2]) - r).max() < 1e-12 * max(R, 1)
    u = np.linspace(0, 1, 13)
    center = np.zeros_like(G[:13, :13])
    P = S(u, u)
    center[..., :2] = P[..., :2] * (R / np.hypot(P[..., 0], P[..., 1]))[..., None]
    assert np.abs(S.normal(u, u) - (P - center) / r).max() < 1e-10  # outwards from the tube


@st.composite
def profiles(draw):
    p = draw(st.integers(1, 3))
    n = draw(st.integers(p + 1, p + 4))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    P = np.column_stack([rng.uniform(0.1, 3, n), rng.uniform(-3, 3, n)])  # (x, z)
    knots = clamped_knots(n, p) if draw(st.booleans()) else None
    return NurbsCurve(P, rng.uniform(0.3, 3, n), p, knots)


@given(profiles(), st.sampled_from(sorted(AXES)), st.floats(0.1, 2 * np.pi))
def test_revolve_keeps_distance_and_height_and_sweeps_the_angle(profile, axis, angle):
    X = np.column_stack([profile.P[:, 0], np.zeros(len(profile.P)), profile.P[:, 1]])
    curve3 = NurbsCurve(X, profile.w, profile.p, profile.knots)
    S = revolve(profile, axis, angle)
    assert S.domain_u == profile.domain and S.domain_v == (0.0, 1.0)
    u = np.linspace(*S.domain_u, 25)
    v = np.linspace(0, 1, 31)
    G = S(u, v)
    C = curve3(u)
    k = AXES[axis]
    others = [i for i in range(3) if i != k]
    dist = np.linalg.norm(G[..., others], axis=-1)
    assert np.abs(dist - np.linalg.norm(C[:, others], axis=1)[:, None]).max() < 1e-12 * 10
    assert np.abs(G[..., k] - C[:, None, k]).max() < 1e-12 * 10
    assert np.abs(G[:, 0] - C).max() < 1e-12 * 10  # v = 0 is the profile itself
    # v = 1 is the profile turned by the angle about the axis (right-handed)
    c, s = np.cos(angle), np.sin(angle)
    a, b = [(1, 2), (2, 0), (0, 1)][k]
    turned = C.copy()
    turned[:, a] = c * C[:, a] - s * C[:, b]
    turned[:, b] = s * C[:, a] + c * C[:, b]
    assert np.abs(G[:, -1] - turned).max() < 1e-12 * 10


def test_revolving_a_bspline_and_a_3d_profile():
    line = BSplineCurve([[1.0, 0.0], [0.0, 1.0]], 1, [0, 0, 1, 1])
    cone = revolve(line)
    G = dense(cone, 51)
    assert np.abs(np.hypot(G[..., 0], G[..., 1]) - (1 - G[..., 2])).max() < 1e-12
    # a profile off the x-z plane, about x: distances to the x axis are kept
    circle = nurbs_circle(0.5, (0.0, 2.0, 1.0))
    S = revolve(circle, "x", np.pi / 3)
    u = np.linspace(0, 1, 41)
    G = S(u, np.linspace(0, 1, 11))
    C = circle(u)
    assert (
        np.abs(np.hypot(G[..., 1], G[..., 2]) - np.hypot(C[:, 1], C[:, 2])[:, None]).max() < 1e-12
    )


def test_bad_input():
    circle = nurbs_circle()
    with pytest.raises(ValueError, match="^profile"):
        revolve(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="^profile"):
        revolve(NurbsCurve([[0.0], [1.0]], [1, 1], 1, [0, 0, 1, 1]))
    with pytest.raises(ValueError, match="^axis"):
        revolve(circle, axis="w")
    for angle in (0.0, -1.0, 7.0, np.nan):
        with pytest.raises(ValueError, match="^angle"):
            revolve(circle, angle=angle)
    with pytest.raises(ValueError, match="^radius"):
        nurbs_sphere(0)
    with pytest.raises(ValueError, match="^height"):
        nurbs_cylinder(1, -2)
    with pytest.raises(ValueError, match="^r must be smaller"):
        nurbs_torus(1, 2)
    with pytest.raises(ValueError, match="^R"):
        nurbs_torus(np.inf, 0.5)
