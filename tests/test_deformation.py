"""Procedural deformations (geolab.meshes.deformation) and the bar they are shown on.

Cross-checks: the twist against scipy's Rotation applied point by point, the bend's image of the
axis against an exact circle and its interior against a rotation about the line of centres
(scipy again), volumes against trimesh's own mass properties.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

import geolab
import geolab.meshes.deformation
from geolab import bar, bend, signed_volume, stretch, taper, twist
from geolab.checks import check_mesh
from geolab.meshes.connectivity import euler_characteristic

DEFORMATIONS = {"twist": twist, "bend": bend, "taper": taper, "stretch": stretch}
AXES = {"x": (0, 1, 2), "y": (1, 2, 0), "z": (2, 0, 1)}
E = np.eye(3)
ORIGIN = np.zeros(3)


def random_points(n=200, seed=0, scale=1.0):
    return np.random.default_rng(seed).uniform(-scale, scale, size=(n, 3))


# ---------------------------------------------------------------------------------------- bar


@pytest.mark.parametrize("n", [(1, 1, 1), (1, 1, 6), (2, 3, 4)])
def test_bar_is_a_closed_outward_box_of_the_right_size(n):
    size = (0.5, 1.5, 3.0)
    V, F = bar(size=size, n=n)
    check_mesh(V, F)
    nx, ny, nz = n
    assert len(F) == 4 * (nx * ny + ny * nz + nz * nx)
    assert len(V) == (nx + 1) * (ny + 1) * (nz + 1) - (nx - 1) * (ny - 1) * (nz - 1)
    assert euler_characteristic(F, len(V)) == 2
    np.testing.assert_allclose(V.min(axis=0), -np.array(size) / 2, rtol=0, atol=1e-15)
    np.testing.assert_allclose(V.max(axis=0), np.array(size) / 2, rtol=0, atol=1e-15)
    assert signed_volume(V, F) == pytest.approx(np.prod(size), rel=1e-13)


def test_signed_volume_against_trimesh_and_orientation():
    trimesh = pytest.importorskip("trimesh")
    V, F = bar(size=(1.0, 2.0, 3.0), n=(2, 2, 5))
    W = twist(bend(V, 0.3), 0.4)
    expected = trimesh.Trimesh(W, F, process=False).volume
    assert signed_volume(W, F) == pytest.approx(expected, rel=1e-12)
    assert signed_volume(W, F[:, ::-1]) == pytest.approx(-expected, rel=1e-12)


# ------------------------------------------------------------------------- shared properties


@pytest.mark.parametrize("name", sorted(DEFORMATIONS))
@pytest.mark.parametrize("axis", sorted(AXES))
def test_amount_zero_is_exactly_the_identity(name, axis):
    V = random_points(seed=3) + [2.0, -1.0, 0.5]
    W = DEFORMATIONS[name](V, 0.0, axis=axis)
    assert W is not V
    np.testing.assert_array_equal(W, V)


@pytest.mark.parametrize("name", sorted(DEFORMATIONS))
def test_input_is_not_modified_and_shape_is_kept(name):
    V = random_points(seed=4)
    before = V.copy()
    W = DEFORMATIONS[name](V, 0.3)
    np.testing.assert_array_equal(V, before)
    assert W.shape == V.shape and W.dtype == np.float64


def test_default_center_is_the_bounding_box_centre():
    V = random_points(seed=5) * [1.0, 2.0, 3.0] + [4.0, -2.0, 7.0]
    c = 0.5 * (V.min(axis=0) + V.max(axis=0))
    for name, f in DEFORMATIONS.items():
        np.testing.assert_array_equal(f(V, 0.2), f(V, 0.2, center=c), err_msg=name)


# ---------------------------------------------------------------------------------------- twist


@pytest.mark.parametrize("axis", sorted(AXES))
def test_twist_against_scipy_rotation_point_by_point(axis):
    V = random_points(seed=6)
    center = np.array([0.3, -0.2, 0.1])
    a = AXES[axis][0]
    k = 1.7
    # the cross-section at height t turns by k t about the axis through center
    rotations = Rotation.from_rotvec(np.outer(k * (V[:, a] - center[a]), E[a]))
    expected = rotations.apply(V - center) + center
    np.testing.assert_allclose(twist(V, k, axis=axis, center=center), expected, rtol=0, atol=1e-14)


def test_twist_then_untwist_and_what_it_keeps():
    V, F = bar(n=(2, 2, 12))
    center = np.array([0.1, 0.2, 0.0])
    W = twist(V, 0.9, axis="z", center=center)
    back = twist(W, -0.9, axis="z", center=center)
    assert np.max(np.abs(back - V)) < 1e-12
    radius = lambda X: np.hypot(X[:, 0] - center[0], X[:, 1] - center[1])  # noqa: E731
    assert np.max(np.abs(radius(W) - radius(V))) < 1e-12
    np.testing.assert_array_equal(W[:, 2], V[:, 2])
    # a twist is a change of angle in each cross-section: volume kept up to the faces' bending
    assert signed_volume(W, F) == pytest.approx(signed_volume(V, F), rel=0.05)


# ---------------------------------------------------------------------------------------- stretch


@pytest.mark.parametrize("axis", sorted(AXES))
@pytest.mark.parametrize("e", [-0.4, 0.25, 1.5])
def test_stretch_changes_the_length_by_the_amount(axis, e):
    V, F = bar(size=(1.0, 2.0, 3.0), n=(2, 2, 3))
    a, b, c = AXES[axis]
    W = stretch(V, e, axis=axis)
    length = lambda X, i: np.ptp(X[:, i])  # noqa: E731
    assert length(W, a) == pytest.approx((1 + e) * length(V, a), rel=1e-14)
    for i in (b, c):
        np.testing.assert_array_equal(W[:, i], V[:, i])
    assert signed_volume(W, F) == pytest.approx((1 + e) * signed_volume(V, F), rel=1e-13)


def test_stretch_preserving_volume_keeps_the_bars_volume():
    V, F = bar(size=(1.0, 1.0, 4.0), n=(2, 2, 8))
    v0 = signed_volume(V, F)
    amounts = np.array([-0.3, -0.1, -0.01, 0.01, 0.1, 0.5, 2.0])
    kept = np.array([signed_volume(stretch(V, e, preserve_volume=True), F) for e in amounts])
    plain = np.array([signed_volume(stretch(V, e), F) for e in amounts])
    # without the cross-section's shrinking the volume changes to first order, by e exactly
    np.testing.assert_allclose(plain / v0 - 1, amounts, rtol=1e-12)
    # with it, the first- and second-order terms both vanish: (1+e) (1/sqrt(1+e))^2 = 1
    second_order = (kept / v0 - 1) / amounts**2
    assert np.max(np.abs(kept / v0 - 1)) < 1e-13
    assert np.max(np.abs(second_order)) < 1e-9
    # the measurement does see a second-order term where there is one: the linearised
    # cross-section 1 - e/2 keeps the volume to first order only, (1+e)(1-e/2)^2 = 1 - 3e^2/4 + ...
    linear = []
    for e in amounts:
        W = stretch(V, e)
        W[:, :2] *= 1 - e / 2
        linear.append(signed_volume(W, F) / v0 - 1)
    c2, c3 = np.linalg.lstsq(np.column_stack([amounts**2, amounts**3]), linear, rcond=None)[0]
    assert c2 == pytest.approx(-0.75, abs=1e-9) and c3 == pytest.approx(0.25, abs=1e-9)
    # the cross-section shrinks by 1/sqrt(1+e)
    W = stretch(V, 0.44, preserve_volume=True)
    assert np.ptp(W[:, 0]) == pytest.approx(1 / 1.2, rel=1e-14)


# ---------------------------------------------------------------------------------------- taper


@pytest.mark.parametrize("axis", sorted(AXES))
def test_taper_scales_each_cross_section_linearly(axis):
    V = random_points(seed=7)
    a, b, c = AXES[axis]
    k = 0.4
    W = taper(V, k, axis=axis, center=ORIGIN)
    np.testing.assert_array_equal(W[:, a], V[:, a])
    r = 1 + k * V[:, a]
    np.testing.assert_allclose(W[:, [b, c]], r[:, None] * V[:, [b, c]], rtol=1e-15, atol=0)


def test_taper_leaves_the_centre_section_and_the_axis_in_place():
    t = np.linspace(-1, 1, 9)
    on_axis = np.stack([np.full_like(t, 0.5), np.full_like(t, -0.25), t], axis=1)
    center = np.array([0.5, -0.25, 0.0])
    np.testing.assert_allclose(taper(on_axis, 0.7, center=center), on_axis, rtol=0, atol=1e-15)
    section = random_points(seed=8)
    section[:, 2] = 0.0
    np.testing.assert_allclose(taper(section, 0.7, center=center), section, rtol=0, atol=1e-15)


def test_taper_refuses_to_collapse_a_cross_section():
    V = random_points(seed=9)
    taper(V, 0.9, center=ORIGIN)  # max |t| <= 1: still positive
    with pytest.raises(ValueError, match="^amount"):
        taper(V, 1.2, center=ORIGIN)
    with pytest.raises(ValueError, match="^amount"):
        taper(V, -1.2, center=ORIGIN)


# ---------------------------------------------------------------------------------------- bend


def exact_arc(t_hat, k):
    """The exact circle of radius 1/k through the origin, tangent to the t axis there."""
    R = 1.0 / k
    return R * np.sin(k * t_hat), R * (1 - np.cos(k * t_hat))


@pytest.mark.parametrize("axis,direction", [("z", None), ("x", "z"), ("y", "x")])
@pytest.mark.parametrize("k", [0.8, -1.3])
def test_bend_maps_the_axis_to_an_exact_arc_and_keeps_its_length(axis, direction, k):
    a, b, _ = AXES[axis]
    d = b if direction is None else AXES[direction][0]
    t = np.linspace(-2.0, 3.0, 501)
    line = np.zeros((t.size, 3))
    line[:, a] = t
    lo, hi = -1.0, 1.5
    W = bend(line, k, axis=axis, center=ORIGIN, direction=direction, region=(lo, hi))
    inside = (t >= lo) & (t <= hi)
    # inside the region: a circle of radius 1/|k| about (t, u) = (0, 1/k)
    at, au = exact_arc(t[inside], k)
    np.testing.assert_allclose(W[inside, a], at, rtol=0, atol=1e-14)
    np.testing.assert_allclose(W[inside, d], au, rtol=0, atol=1e-14)
    dist = np.hypot(W[inside, a], W[inside, d] - 1 / k)
    np.testing.assert_allclose(dist, 1 / abs(k), rtol=1e-13)
    other = 3 - a - d
    np.testing.assert_array_equal(W[:, other], 0.0)
    # beyond it: straight on along the arc's end tangent, at the distance travelled past the end
    for end, mask in ((hi, t > hi), (lo, t < lo)):
        pt, pu = exact_arc(np.array([end]), k)
        tangent = np.array([np.cos(k * end), np.sin(k * end)])
        offset = np.stack([W[mask, a] - pt, W[mask, d] - pu], axis=1)
        np.testing.assert_allclose(offset, np.outer(t[mask] - end, tangent), rtol=0, atol=1e-13)
    # isometry of the centre line: every little step keeps its length (chord of the arc)
    steps = np.linalg.norm(np.diff(W, axis=0), axis=1)
    dt = t[1] - t[0]
    chord = 2 / abs(k) * np.sin(abs(k) * dt / 2)
    both_inside = inside[1:] & inside[:-1]
    np.testing.assert_allclose(steps[both_inside], chord, rtol=1e-9)
    assert steps.sum() == pytest.approx(t[-1] - t[0], rel=1e-5)  # arc length, to O(dt^2)


def test_bend_inside_the_region_is_a_rotation_about_the_line_of_centres():
    V = random_points(seed=10, scale=0.5)
    k = 1.1
    W = bend(V, k, axis="z", center=ORIGIN, region=(-1.0, 1.0))
    # axis z, direction x, kept y: the point turns by theta = k z about the line x = 1/k
    # (parallel to y), starting from its foot (x, y, 0) in the plane z = 0
    theta = k * V[:, 2]
    pivot = np.array([1 / k, 0.0, 0.0])
    foot = V * [1, 1, 0] - pivot
    # the pivot-to-point vector starts along -x and turns towards +z: about +y by theta
    rotations = Rotation.from_rotvec(np.outer(theta, E[1]))
    expected = rotations.apply(foot) + pivot
    np.testing.assert_allclose(W, expected, rtol=0, atol=1e-14)


def test_bend_beyond_the_region_is_rigid_and_small_rates_are_accurate():
    V = random_points(seed=11)
    V[:, 2] += 3.0  # all above the region
    W = bend(V, 0.7, axis="z", center=ORIGIN, region=(-1.0, 1.0))
    before = np.linalg.norm(V[:, None] - V[None], axis=-1)
    after = np.linalg.norm(W[:, None] - W[None], axis=-1)
    assert np.max(np.abs(after - before)) < 1e-13
    # no division by k: a tiny rate moves points by about k t^2 / 2, not by round-off / k
    Y = random_points(seed=12)
    tiny = bend(Y, 1e-12, center=ORIGIN)
    assert np.max(np.abs(tiny - Y)) < 1e-11


def test_default_region_bends_everything():
    V, F = bar(n=(2, 2, 16))
    k = np.pi / 4  # the 4-long bar turns through a half circle
    W = bend(V, k)
    axis_points = np.zeros((2, 3))
    axis_points[:, 2] = [-2.0, 2.0]
    ends = bend(axis_points, k, center=ORIGIN)
    # the two ends of the axis are the ends of a half circle of radius 4/pi: 8/pi apart
    assert np.linalg.norm(ends[1] - ends[0]) == pytest.approx(8 / np.pi, rel=1e-14)
    # both at angle -+pi/2 on the circle about (x, z) = (4/pi, 0): level with its centre
    np.testing.assert_allclose(ends[:, 0], 4 / np.pi, rtol=1e-14)
    np.testing.assert_allclose(ends[:, 2], [-4 / np.pi, 4 / np.pi], rtol=1e-14)
    check_mesh(W, F)
    assert np.ptp(W[:, 2]) < np.ptp(V[:, 2])  # bent over: shorter along z than the 4-long bar


# ---------------------------------------------------------------------------- property tests

finite = st.floats(-2.0, 2.0, allow_nan=False)
points = arrays(np.float64, st.tuples(st.integers(1, 30), st.just(3)), elements=finite)
axes = st.sampled_from(sorted(AXES))
rates = st.floats(-1.5, 1.5, allow_nan=False).filter(lambda x: abs(x) > 1e-3)


@given(points, rates, axes)
def test_twist_property(V, k, axis):
    a, b, c = AXES[axis]
    W = twist(V, k, axis=axis, center=ORIGIN)
    np.testing.assert_array_equal(W[:, a], V[:, a])
    np.testing.assert_allclose(
        np.hypot(W[:, b], W[:, c]), np.hypot(V[:, b], V[:, c]), rtol=1e-12, atol=1e-12
    )
    np.testing.assert_allclose(twist(W, -k, axis=axis, center=ORIGIN), V, rtol=0, atol=1e-12)


@given(points, st.floats(-0.9, 3.0), axes, st.booleans())
def test_stretch_property(V, e, axis, keep):
    a, b, c = AXES[axis]
    W = stretch(V, e, axis=axis, center=ORIGIN, preserve_volume=keep)
    np.testing.assert_allclose(W[:, a], (1 + e) * V[:, a], rtol=1e-14, atol=1e-15)
    sigma = 1 / np.sqrt(1 + e) if keep else 1.0
    np.testing.assert_allclose(W[:, [b, c]], sigma * V[:, [b, c]], rtol=1e-14, atol=1e-15)


@given(points, st.floats(-0.45, 0.45), axes)
def test_taper_property(V, k, axis):
    a, b, c = AXES[axis]
    W = taper(V, k, axis=axis, center=ORIGIN)  # |t| <= 2, so 1 + k t >= 0.1
    r = 1 + k * V[:, a]
    np.testing.assert_allclose(
        np.hypot(W[:, b], W[:, c]), r * np.hypot(V[:, b], V[:, c]), rtol=1e-13, atol=1e-15
    )
    np.testing.assert_array_equal(W[:, a], V[:, a])


@given(points, rates, axes)
def test_bend_property(V, k, axis):
    a, d, w = AXES[axis]  # default direction: the next axis
    V = V.copy()
    V[:, d] *= 0.3  # |u| <= 0.6, so k u <= 0.9 < 1: no turned-over inner side
    W = bend(V, k, axis=axis, center=ORIGIN, region=(-2.0, 2.0))  # all inside
    np.testing.assert_array_equal(W[:, w], V[:, w])
    # distance to the line of centres (u = 1/k) is kept, and the turn angle is k t
    R = 1 / k
    np.testing.assert_allclose(
        np.hypot(W[:, a], W[:, d] - R), np.abs(R - V[:, d]), rtol=1e-10, atol=1e-10
    )
    W2 = bend(V, k, axis=axis, center=ORIGIN)  # default region: V's extent, the same here
    np.testing.assert_allclose(W2, W, rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------------- bad input

GOOD = np.zeros((4, 3))
BAD = [
    (twist, dict(V=np.zeros((4, 2)), amount=1.0), "^V"),
    (twist, dict(V=[[0, 0, np.nan]], amount=1.0), "^V"),
    (twist, dict(V=GOOD, amount=np.nan), "^amount"),
    (twist, dict(V=GOOD, amount=np.inf), "^amount"),
    (twist, dict(V=GOOD, amount=[1.0, 2.0]), "^amount"),
    (twist, dict(V=GOOD, amount="1"), "^amount"),
    (twist, dict(V=GOOD, amount=True), "^amount"),
    (twist, dict(V=GOOD, amount=1.0, axis="w"), "^axis"),
    (twist, dict(V=GOOD, amount=1.0, axis=2), "^axis"),
    (taper, dict(V=GOOD, amount=1.0, center=[0, 0]), "^center"),
    (taper, dict(V=GOOD, amount=1.0, center=[0, 0, np.inf]), "^center"),
    (stretch, dict(V=GOOD, amount=-1.0), "^amount"),
    (stretch, dict(V=GOOD, amount=0.5, preserve_volume="yes"), "^preserve_volume"),
    (bend, dict(V=GOOD, amount=1.0, direction="z"), "^direction"),
    (bend, dict(V=GOOD, amount=1.0, direction="q"), "^direction"),
    (bend, dict(V=GOOD, amount=1.0, region=(1.0, 0.0)), "^region"),
    (bend, dict(V=GOOD, amount=1.0, region=(0.0, np.nan)), "^region"),
    (bend, dict(V=GOOD, amount=1.0, region=3.0), "^region"),
    (bar, dict(size=(1.0, -1.0, 1.0)), "^size"),
    (bar, dict(n=(1, 0, 1)), "^n"),
    (bar, dict(n=(1, 1)), "^n"),
]


@pytest.mark.parametrize("f,kwargs,message", BAD)
def test_bad_input_gets_a_value_error_naming_the_argument(f, kwargs, message):
    with pytest.raises(ValueError, match=message):
        f(**kwargs)


def test_flat_exports():
    # (their doctests run once, in tests/test_doctests.py)
    for name in ("twist", "bend", "taper", "stretch", "signed_volume", "bar"):
        assert name in geolab.__all__ and hasattr(geolab, name)


# ------------------------------------------------------- bend refusal, limits and Jacobians


def test_bend_refuses_a_turned_over_inner_side_before_moving():
    V, F = bar(size=(1.0, 1.0, 4.0), n=(2, 2, 8))
    before = V.copy()
    with pytest.raises(ValueError, match=r"^amount = 3.0 makes 1 - amount\*u"):
        bend(V, 3.0)  # x = 0.5 on one side: 1 - 3 * 0.5 < 0
    np.testing.assert_array_equal(V, before)
    with pytest.raises(ValueError, match="^amount"):
        bend(V, 2.0)  # exactly 1 - kappa u = 0 at the face x = 1/2
    W = bend(V, 1.99)
    check_mesh(W, F)
    # only vertices inside the region count: the region [1, 2] holds every u, [lo, hi] beyond
    # the mesh none
    with pytest.raises(ValueError, match="^amount"):
        bend(V, 3.0, region=(1.0, 2.0))
    far = bend(V, 3.0, region=(5.0, 6.0))  # no vertex inside: every one moves rigidly

    def pairs(X):
        return np.linalg.norm(X[:, None] - X[None], axis=-1)

    np.testing.assert_allclose(pairs(far), pairs(V), atol=1e-12)


@pytest.mark.parametrize("axis", sorted(AXES))
def test_limits_are_where_the_functions_start_refusing(axis):
    V = random_points(seed=11) * [0.7, 1.3, 0.9] + [0.2, -0.1, 0.3]
    o = np.array([0.1, 0.0, -0.2])
    for f, limits in (
        (taper, geolab.taper_limits(V, axis, o)),
        (bend, geolab.bend_limits(V, axis, o, region=(-0.5, 0.8))),
    ):
        kwargs = dict(region=(-0.5, 0.8)) if f is bend else {}
        for end in limits:
            f(V, end * (1 - 1e-9), axis, o, **kwargs)  # just inside: accepted
            with pytest.raises(ValueError, match="^amount"):
                f(V, end * (1 + 1e-9), axis, o, **kwargs)


def finite_difference_jacobian(f, V, h=1e-6):
    J = np.empty((len(V), 3, 3))
    for j in range(3):
        step = np.zeros(3)
        step[j] = h
        J[:, :, j] = (f(V + step) - f(V - step)) / (2 * h)
    return J


@pytest.mark.parametrize("axis", sorted(AXES))
def test_jacobians_against_finite_differences(axis):
    V = random_points(seed=12)
    o = np.array([0.1, 0.2, -0.1])
    cases = [
        (lambda X: twist(X, 0.9, axis, o), geolab.twist_jacobian(V, 0.9, axis, o), 1.0),
        (
            lambda X: taper(X, 0.3, axis, o),
            geolab.taper_jacobian(V, 0.3, axis, o),
            (1 + 0.3 * (V - o)[:, AXES[axis][0]]) ** 2,
        ),
        (
            lambda X: stretch(X, 0.5, axis, o, True),
            geolab.stretch_jacobian(V, 0.5, axis, o, True),
            1.0,
        ),
        (
            lambda X: bend(X, 0.4, axis, o, region=(-0.4, 0.5)),
            geolab.bend_jacobian(V, 0.4, axis, o, region=(-0.4, 0.5)),
            None,
        ),
    ]
    for f, J, det in cases:
        np.testing.assert_allclose(J, finite_difference_jacobian(f, V), rtol=0, atol=1e-8)
        if det is not None:
            np.testing.assert_allclose(np.linalg.det(J), det, rtol=1e-12)
    a, d = AXES[axis][0], AXES[axis][1]
    inside = (V[:, a] >= -0.4) & (V[:, a] <= 0.5)
    det = np.linalg.det(cases[-1][1])
    np.testing.assert_allclose(det[inside], 1 - 0.4 * (V - o)[inside, d], rtol=1e-12)
    np.testing.assert_allclose(det[~inside], 1.0, rtol=1e-12)


def test_transformed_normals_match_the_deformed_triangles():
    # a tiny triangle at each point: its deformed normal tends to cof(J) n as its size -> 0
    rng = np.random.default_rng(13)
    P = rng.uniform(-0.5, 0.5, (300, 3))
    e1, e2 = rng.standard_normal((2, 300, 3))
    n = np.cross(e1, e2)
    eps = 1e-6

    def f(X):
        return bend(twist(X, 0.8, center=ORIGIN), 0.6, center=ORIGIN)

    J = np.einsum(
        "kij,kjl->kil",
        geolab.bend_jacobian(twist(P, 0.8, center=ORIGIN), 0.6, center=ORIGIN),
        geolab.twist_jacobian(P, 0.8, center=ORIGIN),
    )  # chain rule
    deformed = np.cross(f(P + eps * e1) - f(P), f(P + eps * e2) - f(P))
    deformed /= np.linalg.norm(deformed, axis=1)[:, None]
    barr = geolab.transform_normals(J, n)
    assert np.max(np.linalg.norm(barr - deformed, axis=1)) < 1e-4
    naive = np.einsum("kij,kj->ki", J, n)  # J n is not a normal: far off
    naive /= np.linalg.norm(naive, axis=1)[:, None]
    assert np.max(np.linalg.norm(naive - deformed, axis=1)) > 0.1
    with pytest.raises(ValueError, match="^J"):
        geolab.transform_normals(np.eye(3), n[:1])
    with pytest.raises(ValueError, match="^N"):
        geolab.transform_normals(J, n[:3])


def test_taper_volume_is_the_integral_of_det_j():
    # the tapered bar's sides stay planar, so the mesh volume is exactly the integral of
    # det J = (1 + alpha z)^2 over the 1 x 1 x 4 bar: 4 + 16 alpha^2 / 3
    V, F = bar(size=(1.0, 1.0, 4.0), n=(2, 2, 6))
    for alpha in (-0.3, 0.2, 0.45):
        assert signed_volume(taper(V, alpha), F) == pytest.approx(4 + 16 * alpha**2 / 3, rel=1e-13)


@pytest.mark.parametrize("amount", [-1.0, -2.5])
def test_stretch_and_its_jacobian_refuse_the_same_amounts(amount):
    # one check (_stretch_sigma) serves the map and its Jacobian
    V = np.array([[0.0, 0.0, 1.0], [1.0, 1.0, -1.0]])
    for f in (geolab.stretch, geolab.stretch_jacobian):
        with pytest.raises(ValueError, match=r"^amount must be greater than -1 .*squash V flat"):
            f(V, amount)
        with pytest.raises(ValueError, match="^preserve_volume"):
            f(V, 0.5, preserve_volume="yes")
