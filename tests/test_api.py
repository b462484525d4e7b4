"""One API across BSplineCurve, NurbsCurve, BSplineSurface and NurbsSurface: the conventions,
tested alike.

* derivatives: the keyword ``derivative`` of the call (an int on curves, a pair (k, l) on
  surfaces), and no method of that name;
* ``.basis``: the dense polynomial basis, checked like the call, shape ``u.shape + (n+1,)``
  (a pair of such matrices on a surface);
* parameter shapes: a scalar gives one point (d,), any array shape gives that shape plus (d,)
  (on a surface ``u.shape + v.shape + (d,)``, the grid u × v);
* homogeneous forms: ``homogeneous_points``, an array (w P, w), the inverse of
  ``from_homogeneous``;
* read-only data: documented ``@property`` everywhere;
* ``with_points`` / ``with_weights`` keep degree, knots (and weights) and share the knots and
  their tables, checking only the new argument; the caller's arrays are copied, never frozen;
* ``sample(n)`` counts n points in all, as the plots do; the defaults, per knot interval plus
  one in each direction;
* ``insert_knot`` accepts exactly the four classes;
* ``normal`` of a plane curve and ``principal_normal`` of any curve are two names.
"""

import inspect

import numpy as np
import pytest

from geolab import (
    BSplineCurve,
    BSplineSurface,
    NurbsCurve,
    NurbsSurface,
    insert_knot,
    nurbs_circle,
    nurbs_sphere,
    refine_knots,
)
from geolab.splines._curve import SAMPLES_PER_SEGMENT
from geolab.splines._surface import SURFACE_SAMPLES_PER_INTERVAL

SURFACES = (BSplineSurface, NurbsSurface)


def curves():
    rng = np.random.default_rng(1)
    P = rng.standard_normal((6, 2))
    return [BSplineCurve(P, 3), NurbsCurve(P, rng.uniform(0.5, 2, 6), 3), nurbs_circle()]


@pytest.mark.parametrize("cls", [BSplineCurve, NurbsCurve, BSplineSurface, NurbsSurface])
def test_read_only_data_are_documented_properties(cls):
    names = ["P", "p", "dimension", "domain"] + (
        ["q", "knots_u", "knots_v", "domain_u", "domain_v", "n_intervals"]
        if cls in SURFACES
        else ["knots", "n_segments"]
    )
    if cls in (NurbsCurve, NurbsSurface):
        names += ["w", "homogeneous_points"]
    for name in names:
        attr = inspect.getattr_static(cls, name, None)
        if attr is None:  # inherited from the shared curve base
            attr = next(vars(k)[name] for k in cls.__mro__ if name in vars(k))
        assert isinstance(attr, property), f"{cls.__name__}.{name} is not a property"
        assert attr.__doc__ and attr.__doc__.strip(), f"{cls.__name__}.{name} has no docstring"


@pytest.mark.parametrize("cls", [BSplineCurve, NurbsCurve, BSplineSurface, NurbsSurface])
def test_derivatives_are_a_keyword_of_the_call_and_not_a_method(cls):
    assert not hasattr(cls, "derivative")
    assert "derivative" in inspect.signature(cls.__call__).parameters
    assert "derivative" in inspect.signature(cls.basis).parameters


@pytest.mark.parametrize("curve", curves(), ids=["bspline", "nurbs", "circle"])
def test_curve_shapes(curve):
    a, b = curve.domain
    d, n1 = curve.dimension, len(curve.P)
    u = np.linspace(a, b, 12).reshape(3, 4)
    for f, tail in (
        (curve, (d,)),
        (curve.tangent, (d,)),
        (curve.normal, (2,)),
        (curve.principal_normal, (d,)),
        (curve.basis, (n1,)),
    ):
        assert f(a).shape == tail
        assert f([a, b]).shape == (2,) + tail
        assert f(u).shape == (3, 4) + tail
    assert curve(u, derivative=2).shape == (3, 4, d)
    assert curve.basis(u, derivative=1).shape == (3, 4, n1)
    if isinstance(curve, NurbsCurve):
        assert curve.rational_basis(u).shape == (3, 4, n1)
        assert curve.weight(u).shape == (3, 4)
        assert curve.homogeneous_points.shape == (n1, d + 1)


@pytest.mark.parametrize("cls", SURFACES)
def test_surface_shapes(cls):
    S = nurbs_sphere() if cls is NurbsSurface else nurbs_sphere().to_bspline()
    n1, m1 = S.P.shape[:2]
    u = np.full((2, 3), 0.4)
    v = np.linspace(0, 1, 5)
    assert S(0.4, 0.2).shape == (3,)
    assert S(u, v).shape == (2, 3, 5, 3)
    assert S(u, 0.2, derivative=(1, 1)).shape == (2, 3, 3)
    assert S.normal(u, v).shape == (2, 3, 5, 3)
    Nu, Nv = S.basis(u, v, derivative=(1, 0))
    assert Nu.shape == (2, 3, n1) and Nv.shape == (5, m1)
    if cls is NurbsSurface:
        assert S.homogeneous_points.shape == (n1, m1, 4)
    # the grid convention: S[r, s] = S(u_r, v_s), to round-off (a grid and a single point may
    # take different SIMD paths through the same sums, so the last bit can differ by machine)
    np.testing.assert_allclose(S(u, v)[1, 2, 3], S(0.4, v[3]), rtol=0, atol=1e-15)
    assert np.abs(S(u, v)[1, 2, 3] - S(0.4, v[2])).max() > 1e-3  # a swapped index would show


@pytest.mark.parametrize("curve", curves(), ids=["bspline", "nurbs", "circle"])
def test_the_basis_is_checked_like_the_call(curve):
    a, b = curve.domain
    for bad in (b + 1.0, [a, np.nan], "0.5"):
        with pytest.raises(ValueError, match="^u"):
            curve.basis(bad)
        with pytest.raises(ValueError, match="^u"):
            curve(bad)
    N = curve.basis(np.linspace(a, b, 9))
    np.testing.assert_allclose(N.sum(axis=1), 1.0, rtol=0, atol=1e-14)


def test_homogeneous_points_round_trip_on_curves_and_surfaces():
    circle = nurbs_circle(2.0)
    again = NurbsCurve.from_homogeneous(circle.homogeneous_points, circle.p, circle.knots)
    np.testing.assert_allclose(again.P, circle.P, rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        circle.homogeneous_points[:, :2], circle.P * circle.w[:, None], rtol=0, atol=0
    )
    S = nurbs_sphere()
    same = NurbsSurface.from_homogeneous(S.homogeneous_points, S.p, S.q, S.knots_u, S.knots_v)
    np.testing.assert_allclose(same.P, S.P, rtol=0, atol=1e-15)
    assert type(circle.homogeneous_points) is type(S.homogeneous_points) is np.ndarray


@pytest.mark.parametrize("curve", curves(), ids=["bspline", "nurbs", "circle"])
def test_with_points_and_with_weights_share_the_knot_tables(curve):
    curve(curve.domain[0])  # build the tables
    spline = curve._spline
    others = [curve.with_points(curve.P + 1.0)]
    if isinstance(curve, NurbsCurve):
        others.append(curve.with_weights(curve.w * 2.0))
    for other in others:
        assert other._spline._tables is spline._tables
        assert other.p == curve.p and np.array_equal(other.knots, curve.knots)
    S = nurbs_sphere()
    for other in (S.with_points(S.P * 2.0), S.with_weights(S.w * 2.0)):
        assert other.knots_u is S.knots_u and other.knots_v is S.knots_v


@pytest.mark.parametrize("curve", curves(), ids=["bspline", "nurbs", "circle"])
def test_sample_counts_points_as_the_plots_do(curve):
    import matplotlib

    matplotlib.use("Agg")
    from geolab.viz import plot

    u, C = curve.sample(10)
    assert u.shape == (10,) and C.shape == u.shape + (curve.dimension,)
    assert curve.sample()[0].shape == (60 * curve.n_segments + 1,)
    assert (u[0], u[-1]) == curve.domain
    fig, ax = plot.plot_curve(curve, n=10, control_polygon=False)
    drawn = ax.get_lines()[-1].get_xydata()
    np.testing.assert_allclose(drawn, C, rtol=0, atol=1e-15)
    matplotlib.pyplot.close(fig)


def test_normal_and_principal_normal_are_two_things():
    circle = nurbs_circle()  # anticlockwise
    mirrored = circle.with_points(circle.P * [1, -1])  # clockwise
    u = np.linspace(0, 1, 7)
    # the plane normal turns the tangent left; the principal normal points to the centre
    np.testing.assert_allclose(circle.normal(u), circle.principal_normal(u), atol=1e-12)
    np.testing.assert_allclose(mirrored.normal(u), -mirrored.principal_normal(u), atol=1e-12)
    space = nurbs_circle(1.0, (0, 0, 0))
    assert space.principal_normal(u).shape == (7, 3)
    with pytest.raises(ValueError, match="^normal"):
        space.normal(u)


def test_with_points_and_with_weights_still_check_their_argument():
    circle = nurbs_circle()
    with pytest.raises(ValueError, match="^P"):
        circle.with_points(circle.P[:5])
    with pytest.raises(ValueError, match="^w .*shape"):
        circle.with_weights(np.ones(8))
    with pytest.raises(ValueError, match="^w .*positive"):
        circle.with_weights(np.r_[0.0, np.ones(8)])
    curve = BSplineCurve(np.zeros((5, 2)), 2)
    with pytest.raises(ValueError, match="^P"):
        curve.with_points(np.zeros((5, 2, 1)))
    moved = curve.with_points(np.ones((5, 3)))  # another dimension is allowed
    np.testing.assert_allclose(moved(np.linspace(*curve.domain, 4)), 1.0, rtol=0, atol=1e-15)
    assert moved.P.flags.writeable is False and curve(curve.domain[0]).shape == (2,)


def _shapes():
    rng = np.random.default_rng(8)
    P, Q = rng.normal(size=(5, 2)), rng.normal(size=(4, 5, 3))
    return [
        BSplineCurve(P, 2),
        NurbsCurve(P, rng.uniform(0.5, 2, 5), 2),
        BSplineSurface(Q, 2, 3),
        NurbsSurface(Q, rng.uniform(0.5, 2, (4, 5)), 2, 3),
    ]


def _evaluate(shape):
    if isinstance(shape, (BSplineSurface, NurbsSurface)):
        return shape(np.linspace(*shape.domain_u, 5), np.linspace(*shape.domain_v, 6))
    return shape(np.linspace(*shape.domain, 7))


@pytest.mark.parametrize("shape", _shapes(), ids=lambda s: type(s).__name__)
def test_with_points_has_one_meaning(shape):
    """Same degree(s), knots and weights, another net of the same count in any dimension;
    the new points are checked and copied, the knots shared and not checked again."""
    rng = np.random.default_rng(9)
    Q = rng.normal(size=shape.P.shape[:-1] + (3,))
    moved = shape.with_points(Q)
    assert type(moved) is type(shape) and moved.dimension == 3
    if isinstance(shape, (BSplineSurface, NurbsSurface)):
        assert (moved.p, moved.q) == (shape.p, shape.q)
        assert moved.knots_u is shape.knots_u and moved.knots_v is shape.knots_v
        fresh_args = (shape.p, shape.q, shape.knots_u, shape.knots_v)
    else:
        assert moved.p == shape.p and moved.knots is shape.knots
        fresh_args = (shape.p, shape.knots)
    if hasattr(shape, "w"):
        assert np.array_equal(moved.w, shape.w)
        fresh = type(shape)(Q, shape.w, *fresh_args)
    else:
        fresh = type(shape)(Q, *fresh_args)
    np.testing.assert_allclose(_evaluate(moved), _evaluate(fresh), rtol=0, atol=1e-14)
    before = _evaluate(moved)
    Q[...] = 0.0  # the new points were copied
    assert Q.flags.writeable and np.array_equal(_evaluate(moved), before)
    with pytest.raises(ValueError, match="^P"):
        shape.with_points(Q[:2])


@pytest.mark.parametrize("shape", _shapes(), ids=lambda s: type(s).__name__)
def test_the_callers_arrays_are_copied_and_left_writeable(shape):
    P = np.array(shape.P)
    extra = [np.array(shape.w)] if hasattr(shape, "w") else []
    knots = (
        [np.array(shape.knots_u), np.array(shape.knots_v)]
        if isinstance(shape, (BSplineSurface, NurbsSurface))
        else [np.array(shape.knots)]
    )
    degrees = (shape.p, shape.q) if len(knots) == 2 else (shape.p,)
    made = type(shape)(P, *extra, *degrees, *knots)
    before = _evaluate(made)
    for arr in [P, *extra, *knots]:
        assert arr.flags.writeable
        arr[...] = arr[::-1] if arr.ndim == 1 else 0.0  # reversed knots: refused, if read
    np.testing.assert_array_equal(_evaluate(made), before)


@pytest.mark.parametrize("shape", _shapes(), ids=lambda s: type(s).__name__)
def test_sampling_defaults_follow_one_rule(shape):
    """By default, a fixed number per non-empty knot interval, plus one, in each direction."""
    if isinstance(shape, (BSplineSurface, NurbsSurface)):
        nu, nv = (SURFACE_SAMPLES_PER_INTERVAL * k + 1 for k in shape.n_intervals)
        u, v, S = shape.sample()
        assert S.shape == (nu, nv, shape.dimension)
        assert (u[0], u[-1]) == shape.domain_u and (v[0], v[-1]) == shape.domain_v
        assert shape.tessellate()[0].shape == (nu * nv, shape.dimension)
        # uniform knots: p + 1 + ... intervals counted directly from the knots
        assert shape.n_intervals == (
            len(shape.knots_u) - 2 * shape.p - 1,
            len(shape.knots_v) - 2 * shape.q - 1,
        )
    else:
        u, _C = shape.sample()
        assert u.shape == (SAMPLES_PER_SEGMENT * shape.n_segments + 1,)


class _NotASurface(NurbsSurface):
    """A subclass: insert_knot dispatches on the exact class, not on what an object has."""


def test_insert_knot_dispatches_on_the_exact_class():
    S = nurbs_sphere()
    for bad in (np.zeros((4, 2)), object.__new__(_NotASurface), "curve"):
        with pytest.raises(
            ValueError,
            match="^shape must be a BSplineCurve, NurbsCurve, BSplineSurface or NurbsSurface, got",
        ):
            insert_knot(bad, 0.5, direction="u")
        with pytest.raises(ValueError, match="^shape"):
            refine_knots(bad, [0.5])
    B = S.to_bspline()
    assert type(insert_knot(B, 0.3, direction="u")) is BSplineSurface
    assert type(insert_knot(S, 0.3, direction="v")) is NurbsSurface
    with pytest.raises(ValueError, match="^direction must be given"):
        insert_knot(B, 0.3)
