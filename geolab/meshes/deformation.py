r"""Procedural deformations of a point set: twist, bend, taper and stretch (Barr 1984).

A few numbers (an amount, an axis, a centre) move every vertex of a mesh at once, by a formula
of its position alone. The faces ``F`` are never needed: each function maps points ``V`` of
shape (#V, 3) to new points of the same shape, and a mesh keeps its connectivity.

Conventions shared by all four functions
----------------------------------------
* ``axis`` is ``"x"``, ``"y"`` or ``"z"``: the direction a along which the deformation varies.
  The two other coordinates (b, c) follow in cyclic order, so that (a, b, c) is right-handed:
  (x, y, z) for ``axis="z"`` gives (b, c) = (x, y); ``axis="x"`` gives (y, z); ``axis="y"``
  gives (z, x).
* ``center`` is the point the deformation is centred on, shape (3,). Coordinates are measured
  from it: t = (v - center)_a along the axis and (s_b, s_c) = (v - center)_(b, c) across it.
  The default (None) is the centre of V's bounding box, ``(V.min(0) + V.max(0)) / 2``, so a
  mesh is deformed about its own middle. That default depends on V: to undo a deformation (or
  to compare two meshes), pass the same ``center`` explicitly to both calls.
* ``amount = 0`` returns an unchanged copy of V, exactly.
* Everything is vectorised (no loop over vertices); bad arguments raise a ``ValueError``
  naming the argument before any work is done.

References
----------
A. H. Barr, "Global and local deformations of solid primitives", Computer Graphics
(SIGGRAPH '84) 18(3), 21-30, 1984.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

import numpy as np

from ..checks import as_bool, as_choice, as_float_array, as_vertices, checked_mesh

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = [
    "twist",
    "bend",
    "taper",
    "stretch",
    "signed_volume",
    "AXES",
    "taper_limits",
    "bend_limits",
    "twist_jacobian",
    "taper_jacobian",
    "stretch_jacobian",
    "bend_jacobian",
    "transform_normals",
]

#: The axes a deformation can act along, with the two coordinates across each in cyclic
#: (right-handed) order: a -> (b, c).
AXES = {"x": (0, 1, 2), "y": (1, 2, 0), "z": (2, 0, 1)}


def _amount(amount, name="amount"):
    if isinstance(amount, (bool, np.bool_)):
        raise ValueError(f"{name} must be a number, got the boolean {amount!r}")
    value = as_float_array(amount, name, ndim=None, finite=False)
    if value.ndim != 0:
        raise ValueError(f"{name} must be a single number, got an array of shape {value.shape}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    return value


def _axis(axis, name="axis"):
    return AXES[as_choice(axis, name, tuple(AXES))]


def _center(V, center):
    if center is None:
        return 0.5 * (V.min(axis=0) + V.max(axis=0))
    c = as_float_array(center, "center")
    if c.shape != (3,):
        raise ValueError(f"center must be one 3-D point, shape (3,), got shape {c.shape}")
    return c


def _setup(V, amount, axis, center):
    """Checked (V, amount, (a, b, c), center), in the order the arguments are documented."""
    V = as_vertices(V)
    amount = _amount(amount)
    abc = _axis(axis)
    return V, amount, abc, _center(V, center)


def _twisted(S, tau, abc):
    """The twist of the centred points S: cos θ, sin θ (θ = τt) and the turned (s_b', s_c')."""
    a, b, c = abc
    theta = tau * S[:, a]
    cos, sin = np.cos(theta), np.sin(theta)
    return cos, sin, cos * S[:, b] - sin * S[:, c], sin * S[:, b] + cos * S[:, c]


def twist(
    V: ArrayLike, amount: float, axis: Literal["x", "y", "z"] = "z", center: ArrayLike | None = None
) -> NDArray[np.float64]:
    r"""Twist V about an axis: each cross-section turns by an angle proportional to its height.

    With t the coordinate along the axis and (s_b, s_c) across it, both measured from
    ``center`` (see the module's conventions), Barr's twist is

    .. math::

        \theta(t) = \tau\,t, \qquad
        \begin{pmatrix} s_b' \\ s_c' \end{pmatrix} =
        \begin{pmatrix} \cos\theta & -\sin\theta \\ \sin\theta & \cos\theta \end{pmatrix}
        \begin{pmatrix} s_b \\ s_c \end{pmatrix}, \qquad t' = t,

    with τ = ``amount``: a rotation angle **per unit length** along the axis (radians per unit).
    The cross-section through ``center`` stays put; the one at height t turns by τ·t, counter-
    clockwise seen from the axis' positive end. To twist by a total angle Θ over a mesh of
    length ℓ along the axis, pass ``amount = Θ / ℓ``. Distances to the axis and heights along it
    are kept, and ``twist(twist(V, tau, center=c), -tau, center=c)`` is V again.

    Parameters
    ----------
    V : array_like, shape (#V, 3)
        Points (a mesh's vertices), one per row.
    amount : float
        τ, the twist rate in radians per unit length.
    axis : {"x", "y", "z"}
    center : array_like, shape (3,), optional
        A point of the axis, where the twist angle is zero; the bounding-box centre of V if None.

    Returns
    -------
    ndarray, shape (#V, 3)
        The twisted points (a new array).

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 1.0]])
    >>> np.round(twist(V, np.pi / 2, axis="z", center=[0, 0, 0]), 12).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 1.0]]
    """
    V, tau, (a, b, c), center = _setup(V, amount, axis, center)
    if tau == 0.0:
        return V.copy()
    S = V - center
    _cos, _sin, sb, sc = _twisted(S, tau, (a, b, c))
    out = S.copy()
    out[:, b], out[:, c] = sb, sc
    return out + center


def _stretch_sigma(e, preserve_volume):
    """The checked stretch: e > -1, and the factor σ across the axis (1, or 1/sqrt(1 + e) to
    keep volumes)."""
    preserve_volume = as_bool(preserve_volume, "preserve_volume")
    if not e > -1.0:
        raise ValueError(
            f"amount must be greater than -1 (a relative change in length; -1 "
            f"would squash V flat), got {e!r}"
        )
    return 1.0 / np.sqrt(1.0 + e) if preserve_volume else 1.0


def stretch(
    V: ArrayLike,
    amount: float,
    axis: Literal["x", "y", "z"] = "z",
    center: ArrayLike | None = None,
    preserve_volume: bool = False,
) -> NDArray[np.float64]:
    r"""Stretch V along an axis by the relative change in length ``amount``.

    With t along the axis and (s_b, s_c) across it, measured from ``center``,

    .. math::

        t' = (1 + e)\,t, \qquad
        (s_b', s_c') = \sigma\,(s_b, s_c), \qquad
        \sigma = \begin{cases} 1 & \text{(default)} \\
                               1/\sqrt{1 + e} & \text{(preserve\_volume=True)} \end{cases}

    with e = ``amount`` > -1: a length ℓ along the axis becomes (1 + e)·ℓ (e = 0.2 lengthens by
    20 %, e = -0.5 halves). The map is linear in v - center with determinant (1 + e)·σ², so
    volumes scale by 1 + e, and with ``preserve_volume=True`` by (1 + e)/(1 + e) = 1: the
    volume of a closed mesh is kept (exactly, up to round-off; the cross-section shrinks as
    the length grows). Barr's scaling deformation with the factors (σ, σ, 1 + e).

    Parameters
    ----------
    V : array_like, shape (#V, 3)
    amount : float, > -1
        e, the relative change in length along the axis.
    axis : {"x", "y", "z"}
    center : array_like, shape (3,), optional
        The point that stays put; the bounding-box centre of V if None.
    preserve_volume : bool
        Shrink (or widen) the cross-section by 1/sqrt(1 + e) so that volumes are kept.

    Returns
    -------
    ndarray, shape (#V, 3)

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[1.0, 1.0, -1.0], [1.0, 1.0, 1.0]])
    >>> stretch(V, 0.5, axis="z", center=[0, 0, 0]).tolist()
    [[1.0, 1.0, -1.5], [1.0, 1.0, 1.5]]
    >>> np.round(stretch(V, 3.0, center=[0, 0, 0], preserve_volume=True), 12).tolist()
    [[0.5, 0.5, -4.0], [0.5, 0.5, 4.0]]
    """
    V, e, (a, b, c), center = _setup(V, amount, axis, center)
    sigma = _stretch_sigma(e, preserve_volume)
    if e == 0.0:
        return V.copy()
    S = V - center
    S[:, a] *= 1.0 + e
    if sigma != 1.0:
        S[:, b] *= sigma
        S[:, c] *= sigma
    return S + center


def taper(
    V: ArrayLike, amount: float, axis: Literal["x", "y", "z"] = "z", center: ArrayLike | None = None
) -> NDArray[np.float64]:
    r"""Taper V: scale each cross-section by a factor that changes linearly along the axis.

    With t along the axis and (s_b, s_c) across it, measured from ``center``,

    .. math::

        \rho(t) = 1 + \alpha\,t, \qquad (s_b', s_c') = \rho(t)\,(s_b, s_c), \qquad t' = t,

    with α = ``amount`` the relative change of the cross-section per unit length: the
    cross-section through ``center`` keeps its size, the one at height t is scaled by
    1 + α·t (Barr's taper with a linear scaling function). Points on the axis do not move.
    ρ(t) must stay positive on V (else the cross-section would shrink to a point or turn
    over), which is checked.

    Parameters
    ----------
    V : array_like, shape (#V, 3)
    amount : float
        α, the taper rate (per unit length).
    axis : {"x", "y", "z"}
    center : array_like, shape (3,), optional
        Where ρ = 1; the bounding-box centre of V if None.

    Returns
    -------
    ndarray, shape (#V, 3)

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[1.0, 0.0, -1.0], [1.0, 0.0, 0.0], [1.0, 0.0, 1.0]])
    >>> taper(V, 0.5, center=[0, 0, 0]).tolist()
    [[0.5, 0.0, -1.0], [1.0, 0.0, 0.0], [1.5, 0.0, 1.0]]
    """
    V, alpha, (a, b, c), center = _setup(V, amount, axis, center)
    if alpha == 0.0:
        return V.copy()
    S = V - center
    r = 1.0 + alpha * S[:, a]
    if not np.all(r > 0):
        i = int(np.argmin(r))
        raise ValueError(
            f"amount = {alpha!r} makes the scale factor 1 + amount*t = {r[i]:.6g} <= 0 "
            f"at V[{i}] (t = {S[i, a]:.6g} from the centre): the cross-section "
            f"would collapse or turn over; use |amount| < 1/max|t|"
        )
    S[:, b] *= r
    S[:, c] *= r
    return S + center


def _region(region, V, a, name="region"):
    if region is None:
        return float(V[:, a].min()), float(V[:, a].max())
    lo_hi = as_float_array(region, name)
    if lo_hi.shape != (2,):
        raise ValueError(
            f"{name} must be two positions (lo, hi) along the axis, got shape {lo_hi.shape}"
        )
    lo, hi = float(lo_hi[0]), float(lo_hi[1])
    if not lo <= hi:
        raise ValueError(f"{name} must have lo <= hi, got ({lo!r}, {hi!r})")
    return lo, hi


def _bend_frame(V, amount, axis, center, direction, region):
    """The checked bend arguments and its frame: (V, κ, a, d, center, S = V - center, t̂)."""
    V, kappa, (a, b, _c), center = _setup(V, amount, axis, center)
    if direction is None:
        d = b
    else:
        d = _axis(direction, "direction")[0]
        if d == a:
            raise ValueError(f"direction must differ from axis ({axis!r}), got {direction!r}")
    lo, hi = _region(region, V, a)
    S = V - center
    t_hat = np.clip(S[:, a], lo - center[a], hi - center[a])
    return V, kappa, a, d, center, S, t_hat


def bend(
    V: ArrayLike,
    amount: float,
    axis: Literal["x", "y", "z"] = "z",
    center: ArrayLike | None = None,
    direction: Literal["x", "y", "z"] | None = None,
    region: tuple[float, float] | None = None,
) -> NDArray[np.float64]:
    r"""Bend V: the part of it in a region along the axis is bent around a circle (Barr 1984).

    Coordinates are measured from ``center``: t along ``axis``, u along ``direction`` (the way
    the bend turns) and w along the third axis, which is kept. With κ = ``amount`` the bending
    rate (the curvature, 1/radius) and the region [lo, hi] of positions along the axis
    (absolute coordinates, converted to t), let

    .. math::

        \hat t = \min(\max(t, t_{lo}), t_{hi}), \qquad \theta = \kappa\,\hat t .

    Inside the region (t = t̂) the point turns by θ about the line of centres at u = 1/κ:

    .. math::

        t' = \frac{\sin\theta}{\kappa} - u\,\sin\theta, \qquad
        u' = u\,\cos\theta + \frac{1 - \cos\theta}{\kappa},

    and beyond the region each end continues rigidly along the tangent of the arc's end:
    t' += (t - t̂) cos θ, u' += (t - t̂) sin θ. So the axis line (u = w = 0) becomes a circular
    arc of radius 1/|κ| about (t, u) = (0, 1/κ) on [t_lo, t_hi], then straight lines; its length
    is kept (the bend is an isometry of the centre line), the cross-section through ``center``
    stays put, and κ < 0 bends towards -u. Inside the region the Jacobian determinant is
    1 - κu (:func:`bend_jacobian`): a point with κu >= 1 lies at or beyond the centre of
    curvature, where the inner side would turn over, so such an amount is refused with a
    ``ValueError`` before any vertex moves (the open interval of accepted amounts is
    :func:`bend_limits`). The map is evaluated without dividing by κ, through
    sin θ / κ = t̂ sinc(θ) and (1 - cos θ)/κ = t̂ sinc(θ/2) sin(θ/2) (sinc x = sin x / x), so
    small κ are accurate.

    Parameters
    ----------
    V : array_like, shape (#V, 3)
    amount : float
        κ, the bending rate: curvature 1/R of the bent axis, radians per unit length.
    axis : {"x", "y", "z"}
        The axis that gets bent (the long direction of a bar).
    center : array_like, shape (3,), optional
        Where the bend angle is zero; the bounding-box centre of V if None.
    direction : {"x", "y", "z"}, optional
        The direction towards which the axis bends (the centre of curvature lies at
        ``center + direction / κ``); it must differ from ``axis``. Default: the next axis in
        cyclic order (z -> x, x -> y, y -> z).
    region : (float, float), optional
        (lo, hi), the positions along the axis (absolute coordinates) between which V is bent;
        outside it V moves rigidly. The default is V's whole extent along the axis, so that
        everything is bent.

    Returns
    -------
    ndarray, shape (#V, 3)

    Raises
    ------
    ValueError
        Bad arguments, or an ``amount`` with 1 - κu <= 0 at a vertex inside the region.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, np.pi / 2]])
    >>> np.round(bend(V, 1.0, axis="z", center=[0, 0, 0]), 12).tolist()  # a quarter circle
    [[0.0, 0.0, 0.0], [1.0, 0.0, 1.0]]
    """
    V, kappa, a, d, center, S, t_hat = _bend_frame(V, amount, axis, center, direction, region)
    if kappa == 0.0:
        return V.copy()
    t, u = S[:, a], S[:, d]
    inside = t == t_hat
    stretch_factor = 1.0 - kappa * u[inside]  # det J inside the region (Barr's 1 - κu)
    if stretch_factor.size and not np.all(stretch_factor > 0):
        k = int(np.argmin(stretch_factor))
        i = int(np.flatnonzero(inside)[k])
        raise ValueError(
            f"amount = {kappa!r} makes 1 - amount*u = {stretch_factor[k]:.6g} <= 0 at V[{i}] "
            f"(u = {u[i]:.6g} from the centre towards the bend, inside the region): the inner "
            f"side would pass the centre of curvature and turn over; inside the region use "
            f"amount*u < 1 at every vertex, i.e. amount in the open interval bend_limits(V, ...)"
        )
    theta = kappa * t_hat
    cos, sin = np.cos(theta), np.sin(theta)
    sin_over_kappa = t_hat * np.sinc(theta / np.pi)  # sin θ / κ
    versine_over_kappa = t_hat * np.sinc(theta / (2 * np.pi)) * np.sin(theta / 2)  # (1 - cos θ)/κ
    beyond = t - t_hat
    out = S.copy()
    out[:, a] = sin_over_kappa - u * sin + beyond * cos
    out[:, d] = u * cos + versine_over_kappa + beyond * sin
    return out + center


def signed_volume(V: ArrayLike, F: ArrayLike) -> float:
    r"""The signed volume enclosed by a closed, consistently oriented triangle mesh.

    By the divergence theorem it is a sum over the faces of the tetrahedra they span with the
    origin, :math:`\mathrm{vol} = \frac16 \sum_f x_a \cdot (x_b \times x_c)`; positive when the
    faces run counter-clockwise seen from outside. The volume that :func:`stretch` with
    ``preserve_volume=True`` keeps.

    Parameters
    ----------
    V : array_like, shape (#V, 3)
    F : array_like of int, shape (#F, 3)

    Returns
    -------
    float

    Examples
    --------
    >>> from geolab.meshes.primitives import bar
    >>> V, F = bar(size=(1.0, 2.0, 3.0))
    >>> round(signed_volume(V, F), 12)
    6.0
    """
    V, t = checked_mesh(V, F)
    F = t.F
    return float(np.einsum("ij,ij->", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])) / 6.0)


# -------------------------------------------------------------- limits of the accepted amounts


def _open_interval(values):
    """The open interval of amounts k with 1 + k*v > 0 for every v in ``values``."""
    values = np.asarray(values, dtype=float)
    top, bottom = (values.max(), values.min()) if values.size else (0.0, 0.0)
    lo = -1.0 / top if top > 0 else -np.inf
    hi = -1.0 / bottom if bottom < 0 else np.inf
    return float(lo), float(hi)


def taper_limits(
    V: ArrayLike, axis: Literal["x", "y", "z"] = "z", center: ArrayLike | None = None
) -> tuple[float, float]:
    r"""The open interval (lo, hi) of taper rates α that :func:`taper` accepts on V.

    The cross-section at height t is scaled by 1 + α t, which must be positive at every vertex:
    α > -1/max t and α < 1/max(-t) (an infinite end where V has no t on that side).

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0.0, 0.0, -1.0], [0.0, 0.0, 2.0]])
    >>> taper_limits(V, center=[0, 0, 0])
    (-0.5, 1.0)
    """
    V, _, (a, _b, _c), center = _setup(V, 0.0, axis, center)
    return _open_interval(V[:, a] - center[a])


def bend_limits(
    V: ArrayLike,
    axis: Literal["x", "y", "z"] = "z",
    center: ArrayLike | None = None,
    direction: Literal["x", "y", "z"] | None = None,
    region: tuple[float, float] | None = None,
) -> tuple[float, float]:
    r"""The open interval (lo, hi) of bending rates κ that :func:`bend` accepts on V.

    Inside the region the Jacobian determinant of the bend is 1 - κu (u measured from
    ``center`` along ``direction``), which must stay positive at every vertex there:
    κ < 1/max u and κ > -1/max(-u). Arguments as for :func:`bend`.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0.5, 0.0, -1.0], [-0.25, 0.0, 1.0]])
    >>> bend_limits(V, center=[0, 0, 0])
    (-4.0, 2.0)
    """
    V, _, a, d, _, S, t_hat = _bend_frame(V, 0.0, axis, center, direction, region)
    return _open_interval(-S[t_hat == S[:, a], d])


# ------------------------------------------------------------------------------- Jacobians


def _jacobian_frame(V, amount, axis, center):
    V, amount, (a, b, c), center = _setup(V, amount, axis, center)
    return V - center, amount, (a, b, c), _identities(len(V))


def _identities(n):
    """n 3 × 3 identity matrices, (n, 3, 3): the Jacobians are filled in from these."""
    return np.broadcast_to(np.eye(3), (n, 3, 3)).copy()


def twist_jacobian(
    V: ArrayLike, amount: float, axis: Literal["x", "y", "z"] = "z", center: ArrayLike | None = None
) -> NDArray[np.float64]:
    r"""The Jacobian J = ∂v'/∂v of :func:`twist` at each point, shape (#V, 3, 3).

    With θ = τt and (s_b', s_c') the turned point, the rows of (s_b', s_c', t') are

    .. math::

        J = \begin{pmatrix} \cos\theta & -\sin\theta & -\tau s_c' \\
                            \sin\theta & \cos\theta & \tau s_b' \\ 0 & 0 & 1 \end{pmatrix},
        \qquad \det J = 1 ,

    written in the coordinates (b, c, a); ``J[k, i, j]`` is ∂v'_i/∂v_j in x, y, z.

    Examples
    --------
    >>> import numpy as np
    >>> J = twist_jacobian([[1.0, 0.0, 0.0]], 2.0, center=[0, 0, 0])
    >>> J[0].tolist()
    [[1.0, -0.0, -0.0], [0.0, 1.0, 2.0], [0.0, 0.0, 1.0]]
    """
    S, tau, (a, b, c), J = _jacobian_frame(V, amount, axis, center)
    cos, sin, sb, sc = _twisted(S, tau, (a, b, c))
    J[:, b, b], J[:, b, c], J[:, b, a] = cos, -sin, -tau * sc
    J[:, c, b], J[:, c, c], J[:, c, a] = sin, cos, tau * sb
    return J


def taper_jacobian(
    V: ArrayLike, amount: float, axis: Literal["x", "y", "z"] = "z", center: ArrayLike | None = None
) -> NDArray[np.float64]:
    r"""The Jacobian of :func:`taper`, shape (#V, 3, 3): with ρ = 1 + αt,

    .. math::

        J = \begin{pmatrix} \rho & 0 & \alpha s_b \\ 0 & \rho & \alpha s_c \\ 0 & 0 & 1
        \end{pmatrix}, \qquad \det J = \rho^2 .

    Examples
    --------
    >>> J = taper_jacobian([[1.0, 0.0, 2.0]], 0.5, center=[0, 0, 0])
    >>> J[0].tolist()
    [[2.0, 0.0, 0.5], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]]
    """
    S, alpha, (a, b, c), J = _jacobian_frame(V, amount, axis, center)
    rho = 1.0 + alpha * S[:, a]
    J[:, b, b] = J[:, c, c] = rho
    J[:, b, a], J[:, c, a] = alpha * S[:, b], alpha * S[:, c]
    return J


def stretch_jacobian(
    V: ArrayLike,
    amount: float,
    axis: Literal["x", "y", "z"] = "z",
    center: ArrayLike | None = None,
    preserve_volume: bool = False,
) -> NDArray[np.float64]:
    r"""The Jacobian of :func:`stretch`, shape (#V, 3, 3): the constant diag(σ, σ, 1 + e) in
    (b, c, a), with det J = (1 + e)σ² (1 with ``preserve_volume=True``).

    Examples
    --------
    >>> J = stretch_jacobian([[1.0, 0.0, 2.0]], 3.0, preserve_volume=True)
    >>> J[0].tolist()
    [[0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 4.0]]
    """
    _S, e, (a, b, c), J = _jacobian_frame(V, amount, axis, center)
    sigma = _stretch_sigma(e, preserve_volume)
    J[:, a, a] = 1.0 + e
    J[:, b, b] = J[:, c, c] = sigma
    return J


def bend_jacobian(
    V: ArrayLike,
    amount: float,
    axis: Literal["x", "y", "z"] = "z",
    center: ArrayLike | None = None,
    direction: Literal["x", "y", "z"] | None = None,
    region: tuple[float, float] | None = None,
) -> NDArray[np.float64]:
    r"""The Jacobian of :func:`bend`, shape (#V, 3, 3), arguments as for :func:`bend`.

    Inside the region (θ = κt), in the coordinates (u, t) of the bend's plane (w is kept):

    .. math::

        \frac{\partial(u', t')}{\partial(u, t)} =
        \begin{pmatrix} \cos\theta & (1 - \kappa u)\sin\theta \\
                        -\sin\theta & (1 - \kappa u)\cos\theta \end{pmatrix},
        \qquad \det J = 1 - \kappa u ;

    beyond it each end moves rigidly: the rotation by θ̂ = κ t̂ (the same matrix with
    1 - κu replaced by 1), det J = 1. (At the ends of the region the map is continuous but
    its Jacobian jumps.)

    Examples
    --------
    >>> import numpy as np
    >>> J = bend_jacobian([[0.5, 0.0, 0.0]], 1.0, center=[0, 0, 0])
    >>> J[0].tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-0.0, 0.0, 0.5]]
    """
    V, kappa, a, d, center, S, t_hat = _bend_frame(V, amount, axis, center, direction, region)
    J = _identities(len(V))
    theta = kappa * t_hat
    cos, sin = np.cos(theta), np.sin(theta)
    scale = np.where(S[:, a] == t_hat, 1.0 - kappa * S[:, d], 1.0)
    J[:, d, d], J[:, d, a] = cos, scale * sin
    J[:, a, d], J[:, a, a] = -sin, scale * cos
    return J


def transform_normals(J: ArrayLike, N: ArrayLike) -> NDArray[np.float64]:
    r"""Barr's transformation of normals: n' ∝ det(J) J^{-T} n, the cofactor matrix applied.

    A tangent vector t goes to J t; a normal must stay perpendicular to every J t, and
    (J^{-T} n)·(J t) = n·t = 0 does. det(J) J^{-T} is the cofactor matrix of J, defined
    without inverting J and pointing outwards when det J > 0. Barr (1984), section 2.

    Parameters
    ----------
    J : array_like, shape (#N, 3, 3)
        Jacobians at the points where the normals sit (e.g. :func:`bend_jacobian`).
    N : array_like, shape (#N, 3)
        Normals before the deformation (any length, not zero).

    Returns
    -------
    ndarray, shape (#N, 3)
        Unit normals after the deformation.

    Examples
    --------
    >>> import numpy as np
    >>> J = np.array([[[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]])
    >>> transform_normals(J, [[1.0, 1.0, 0.0]]).round(6).tolist()  # a shear-free stretch in x
    [[0.447214, 0.894427, 0.0]]
    """
    J = as_float_array(J, "J")
    N = as_float_array(N, "N")
    if J.ndim != 3 or J.shape[1:] != (3, 3):
        raise ValueError(f"J must have shape (#N, 3, 3), got {J.shape}")
    if N.shape != (len(J), 3):
        raise ValueError(f"N must have shape ({len(J)}, 3), one normal per Jacobian, got {N.shape}")
    # cofactor matrix: columns are cross products of J's columns
    c0, c1, c2 = J[:, :, 0], J[:, :, 1], J[:, :, 2]
    cof = np.stack([np.cross(c1, c2), np.cross(c2, c0), np.cross(c0, c1)], axis=2)
    out = np.einsum("kij,kj->ki", cof, N)
    length = np.linalg.norm(out, axis=1)
    if not np.all(length > 0):
        raise ValueError(
            "N must hold nonzero normals and J invertible matrices; got a zero "
            f"normal after the transformation at row {int(np.argmin(length))}"
        )
    return out / length[:, None]
