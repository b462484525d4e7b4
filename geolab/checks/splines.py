"""Checks of the spline arguments: degrees, knot vectors, control points, weights, parameters.

What :mod:`geolab.splines` calls before any work (moved here unchanged from the old single
module; their signatures are part of the spline code's contract).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from .arrays import as_float_array, as_int
from .arrays import show as _show
from .tolerances import DOMAIN_RTOL, DOMAIN_ULPS

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray


def as_degree(p: object, name: str = "p") -> int:
    """The degree of a B-spline: an integer >= 0 (the notes call it the order p)."""
    return as_int(p, name, minimum=0)


def as_knots(knots: ArrayLike, name: str = "knots") -> NDArray[np.float64]:
    """A knot vector: a 1-D, finite, non-decreasing float array with at least two knots.

    Knots are never sorted or normalised behind the caller's back: decreasing knots are an
    error.

    Examples
    --------
    >>> as_knots([0, 1, 2])
    array([0., 1., 2.])
    >>> as_knots([0, 2, 1])
    Traceback (most recent call last):
    ...
    ValueError: knots must be non-decreasing, but knots[2] = 1.0 < knots[1] = 2.0
    """
    u = as_float_array(knots, name, ndim=1)
    if u.size < 2:
        raise ValueError(f"{name} must hold at least two knots, got {u.size}")
    steps = np.diff(u)
    if np.any(steps < 0):
        j = int(np.flatnonzero(steps < 0)[0])
        raise ValueError(
            f"{name} must be non-decreasing, but {name}[{j + 1}] = {_show(u[j + 1])} < "
            f"{name}[{j}] = {_show(u[j])}"
        )
    if u[-1] == u[0]:
        raise ValueError(
            f"{name} must span an interval of positive length, all are {_show(u[0])}"
        )
    return u


def check_knots_for_degree(knots: NDArray[np.float64], p: int, name: str = "knots",
                           degree_name: str = "p") -> None:
    """Check that a knot vector has enough knots for at least one basis function of degree p."""
    if knots.size < p + 2:
        raise ValueError(
            f"{name} has {knots.size} knots, but degree {degree_name}={p} needs at least "
            f"{degree_name}+2 = {p + 2}"
        )


def check_multiplicity(knots: NDArray[np.float64], p: int, name: str = "knots",
                       degree_name: str = "p") -> None:
    """No knot of a spline may repeat more than p+1 times.

    A run of p+2 equal knots makes a basis function vanish identically, so its control point
    would be silently ignored. (The basis functions alone may be drawn on such knots: there
    the zero function is the lesson, and this check is not made.)
    """
    if knots.size > p + 1:
        same = knots[p + 1 :] == knots[: knots.size - p - 1]
        if np.any(same):
            j = int(np.flatnonzero(same)[0])
            count = int(np.count_nonzero(knots == knots[j]))
            raise ValueError(
                f"{name} repeats the knot {_show(knots[j])} {count} times, but degree "
                f"{degree_name}={p} allows a multiplicity of at most {degree_name}+1 = {p + 1} "
                f"(N_{{{j},{p}}} would vanish identically and its control point be ignored)"
            )


def check_domain(knots: NDArray[np.float64], p: int, name: str = "knots",
                 degree_name: str = "p") -> tuple[float, float]:
    """Return the trimmed domain (u_p, u_{k-p}) of a knot vector, checking that it is not empty."""
    k = knots.size - 1
    if k - p <= p or not knots[k - p] > knots[p]:
        d = degree_name
        raise ValueError(
            f"{name} with {k} intervals leaves no trimmed domain for degree {d}={p}: the domain "
            f"[u_{d}, u_(k-{d})] needs k > 2{d} intervals with u_(k-{d}) > u_{d}"
        )
    return float(knots[p]), float(knots[k - p])


def as_points(P: ArrayLike, name: str = "P", n_expected: int | None = None) -> NDArray[np.float64]:
    """Control points as rows: a finite float array of shape (n+1, d) with d >= 1."""
    pts = as_float_array(P, name)
    if pts.ndim != 2:
        raise ValueError(
            f"{name} must be a 2-D array of points as rows, shape (n+1, d), got shape {pts.shape}"
        )
    if pts.shape[0] < 1 or pts.shape[1] < 1:
        raise ValueError(f"{name} must hold at least one point of dimension >= 1, got {pts.shape}")
    if n_expected is not None and pts.shape[0] != n_expected:
        raise ValueError(f"{name} must hold {n_expected} points, got {pts.shape[0]}")
    return pts


def check_point_count(n_points: int, knots: NDArray[np.float64], p: int, name: str = "P",
                      knots_name: str = "knots", degree_name: str = "p") -> None:
    """The number of control points must equal the number of basis functions, len(knots)-p-1."""
    expected = knots.size - p - 1
    if n_points != expected:
        d = degree_name
        raise ValueError(
            f"{name} has {n_points} control points, but {len(knots)} {knots_name} with degree "
            f"{d}={p} define {expected} basis functions (len({knots_name}) - {d} - 1): they must "
            f"match"
        )


def check_enough_points(n_points: int, p: int, name: str = "P", degree_name: str = "p") -> None:
    """A spline of degree p needs at least p+1 control points (else its domain is empty)."""
    if n_points < p + 1:
        d = degree_name
        where = "" if d == "p" else f" in the {'v' if d == 'q' else d} direction"
        raise ValueError(
            f"{name} has {n_points} control points{where}, but degree {d}={p} needs at least "
            f"{d}+1 = {p + 1} (with fewer, the trimmed domain [u_{d}, u_(k-{d})] is empty)"
        )


def as_spline_knots(knots: ArrayLike | None, n_points: int, p: int, name: str = "knots",
                    degree_name: str = "p", points_name: str = "P"
                    ) -> tuple[NDArray[np.float64], tuple[float, float]]:
    """Check the knots of a spline with ``n_points`` control points of degree p: (knots, domain).

    The one check shared by curves and by each direction of a surface: enough control points
    for the degree, the knots valid (:func:`as_knots`, :func:`check_knots_for_degree`), one
    control point per basis function and a non-empty trimmed domain. ``knots=None`` stands for
    the notes' uniform knots 0, 1, ..., n_points + p. Returns the float knots and the domain
    ``(u_p, u_{k-p})``.
    """
    check_enough_points(n_points, p, points_name, degree_name)
    if knots is None:
        knots = np.arange(n_points + p + 1, dtype=float)
    t = as_knots(knots, name)
    check_knots_for_degree(t, p, name, degree_name)
    check_multiplicity(t, p, name, degree_name)
    check_point_count(n_points, t, p, points_name, name, degree_name)
    return t, check_domain(t, p, name, degree_name)


def as_parameters(u: ArrayLike, interval: tuple[float, float],
                  name: str = "u") -> NDArray[np.float64]:
    """Parameters as a float array inside the closed ``interval`` (a, b).

    Values within ``DOMAIN_RTOL * (b - a)`` (at least ``DOMAIN_ULPS`` units in the last place of
    the ends) of an end are snapped onto it; anything else outside
    is an error (no extrapolation), as is a NaN or an infinity.
    """
    a, b = interval
    arr = as_float_array(u, name, finite=False)
    if arr.size:
        # min and max carry any NaN or infinity along, so two passes check everything
        lo, hi = arr.min(), arr.max()
        if not (np.isfinite(lo) and np.isfinite(hi)):
            raise ValueError(f"{name} must contain only finite numbers (no NaN or infinity)")
        if lo < a or hi > b:
            slack = max(DOMAIN_RTOL * (b - a), DOMAIN_ULPS * float(np.spacing(max(abs(a), abs(b)))))
            if lo < a - slack or hi > b + slack:
                bad = lo if lo < a - slack else hi
                raise ValueError(
                    f"{name} = {_show(bad)} lies outside the domain [{_show(a)}, {_show(b)}]; "
                    f"the curve or surface is defined only there and geolab does not extrapolate"
                )
            arr = np.clip(arr, a, b)
    return arr


def as_weights(w: ArrayLike, name: str = "w",
               shape: Sequence[int] | None = None) -> NDArray[np.float64]:
    """Weights of a rational curve or surface: finite and strictly positive, of ``shape``.

    A zero weight would remove its control point's influence and make the denominator of the
    rational basis vanish wherever only that point acts; negative weights can make it vanish
    anywhere. Both are errors, as are NaN and infinity.
    """
    arr = as_float_array(w, name)
    if shape is not None and arr.shape != tuple(shape):
        raise ValueError(
            f"{name} must have shape {tuple(shape)} (one weight per control point), "
            f"got shape {arr.shape}"
        )
    if arr.size and not np.all(arr > 0):
        bad = arr.ravel()[np.flatnonzero(~(arr.ravel() > 0))[0]]
        raise ValueError(f"{name} must be strictly positive, got a weight {_show(bad)}")
    return arr


def check_enough_polygon_points(n_points: int, needed: int, what: str, name: str = "P") -> None:
    """A subdivision rule needs at least ``needed`` points; ``what`` says which rule and why."""
    if n_points < needed:
        raise ValueError(f"{name} has {n_points} points, but {what} needs at least {needed}")
