"""Argument checks and named tolerances: the validation layer under the mathematics.

Every public function validates its input here, before doing any work, and raises a
:class:`ValueError` whose message starts with the argument's name. Keeping the checks in one
place keeps the messages uniform and keeps tolerances out of the algorithms.

The public part (``__all__``, re-exported by :mod:`geolab`): :func:`check_mesh`,
:func:`check_mesh_topology` and the tolerance constants; the ``as_*`` coercions are what the
modules of :mod:`geolab.splines` and :mod:`geolab.meshes` call.
"""

from __future__ import annotations

import numbers

import numpy as np

__all__ = ["check_mesh", "check_mesh_topology", "DOMAIN_RTOL", "DOMAIN_ULPS", "DEGENERATE_RTOL",
           "KNOT_RTOL", "WELD_RTOL", "MESH_RTOL"]


def _show(value):
    """repr() of a value for an error message, numpy scalars shown as plain Python numbers."""
    if isinstance(value, np.generic):
        value = value.item()
    return repr(value)

#: Relative tolerance (times the width of the domain) by which a parameter may stray past the
#: end of a domain and still be taken as lying on it; it absorbs round-off such as
#: ``np.linspace`` producing ``b + 1e-16``. Anything farther out is an error, never extrapolated.
DOMAIN_RTOL = 1e-12

#: ... and at least this many units in the last place of the domain's ends, so that knots far
#: from zero (time stamps such as 1.7e9) still accept the round-off of a parameter near an end.
DOMAIN_ULPS = 4

#: Relative tolerance of the degeneracy tests (a tangent, a principal normal, a surface normal
#: that vanishes). A product of r first derivatives of a curve or surface is taken as zero where
#: its length is at most ``DEGENERATE_RTOL * size**r / (h_1 ... h_r)``: ``size`` is the
#: bounding-box diagonal of the control points and h_k the width of the domain in the direction
#: of the k-th derivative, which is how such a product scales when the shape is scaled or
#: reparametrised. See :func:`degeneracy_tolerance`.
DEGENERATE_RTOL = 1e-10


def degeneracy_tolerance(points, widths):
    """The length below which a product of derivatives counts as zero (``DEGENERATE_RTOL``).

    Parameters
    ----------
    points : (..., d) float array
        The control points (any leading shape).
    widths : sequence of float
        The domain widths of the derivatives multiplied: ``(b - a,)`` for a tangent C',
        ``(b - a, b - a)`` for C' x C'', ``(wu, wv)`` for S_u x S_v.

    Returns
    -------
    float

    Examples
    --------
    A tangent of a curve 3 units across on a domain of width 0.5 is zero below:

    >>> degeneracy_tolerance([[0.0, 0.0], [3.0, 0.0]], (0.5,))
    6e-10
    """
    pts = np.asarray(points, dtype=float)
    pts = pts.reshape(-1, pts.shape[-1])
    size = float(np.linalg.norm(np.ptp(pts, axis=0)))
    tol = DEGENERATE_RTOL
    for h in widths:
        tol = tol * size / float(h)
    return tol


def _element_kind(value, arr):
    """'booleans' or 'complex numbers' if ``value`` holds any (numpy would silently convert
    True to 1.0 and drop an imaginary part), else ''."""
    if arr.dtype.kind == "b":
        return "booleans"
    if arr.dtype.kind == "c":
        return "complex numbers"
    if arr.dtype == object or isinstance(value, (list, tuple)):
        # a list mixing booleans with numbers becomes a float array: look at the elements
        try:
            items = np.asarray(value, dtype=object).ravel()
        except ValueError:  # ragged: the float conversion reports it
            return ""
        for x in items:
            if isinstance(x, (bool, np.bool_)):
                return "booleans"
            if isinstance(x, (complex, np.complexfloating)):
                return "complex numbers"
    return ""


def as_int(value, name, minimum=None):
    """Return ``value`` as a Python int, or raise ``ValueError`` naming ``name``."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be an integer, got the boolean {_show(value)}")
    if not isinstance(value, numbers.Integral):
        if isinstance(value, numbers.Real) and float(value).is_integer():
            value = int(value)
        else:
            raise ValueError(f"{name} must be an integer, got {_show(value)}")
    value = int(value)
    if minimum is not None and value < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {value}")
    return value


def as_degree(p, name="p"):
    """The degree of a B-spline: an integer >= 0 (the notes call it the order p)."""
    return as_int(p, name, minimum=0)


def as_float_array(value, name, ndim=None, finite=True):
    """Convert to a float array, checking dimension and finiteness."""
    try:
        arr = np.asarray(value)
        if arr.dtype.kind in "USV":  # numpy would parse text such as "3.5": refuse it
            raise TypeError("text is not a number")
        if arr.dtype == object and any(x is None for x in arr.ravel()):
            raise TypeError("None is not a number")  # numpy would turn None into NaN
        kind = _element_kind(value, arr)
        if kind:
            raise ValueError(f"{name} must be real numbers, got {kind} {_show(value)}")
        arr = np.asarray(arr, dtype=float)
    except (TypeError, ValueError) as exc:
        if str(exc).startswith(f"{name} must be real numbers"):
            raise
        raise ValueError(f"{name} must be numeric, got {_show(value)}") from exc
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name} must be a {ndim}-dimensional array, got shape {arr.shape}")
    if finite and not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must contain only finite numbers (no NaN or infinity)")
    return arr


def as_knots(knots, name="knots"):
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


def check_knots_for_degree(knots, p, name="knots", degree_name="p"):
    """Check that a knot vector has enough knots for at least one basis function of degree p."""
    if knots.size < p + 2:
        raise ValueError(
            f"{name} has {knots.size} knots, but degree {degree_name}={p} needs at least "
            f"{degree_name}+2 = {p + 2}"
        )


def check_multiplicity(knots, p, name="knots", degree_name="p"):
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


def check_domain(knots, p, name="knots", degree_name="p"):
    """Return the trimmed domain (u_p, u_{k-p}) of a knot vector, checking that it is not empty."""
    k = knots.size - 1
    if k - p <= p or not knots[k - p] > knots[p]:
        d = degree_name
        raise ValueError(
            f"{name} with {k} intervals leaves no trimmed domain for degree {d}={p}: the domain "
            f"[u_{d}, u_(k-{d})] needs k > 2{d} intervals with u_(k-{d}) > u_{d}"
        )
    return float(knots[p]), float(knots[k - p])


def as_points(P, name="P", n_expected=None):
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


def check_point_count(n_points, knots, p, name="P", knots_name="knots", degree_name="p"):
    """The number of control points must equal the number of basis functions, len(knots)-p-1."""
    expected = knots.size - p - 1
    if n_points != expected:
        d = degree_name
        raise ValueError(
            f"{name} has {n_points} control points, but {len(knots)} {knots_name} with degree "
            f"{d}={p} define {expected} basis functions (len({knots_name}) - {d} - 1): they must "
            f"match"
        )


def check_enough_points(n_points, p, name="P", degree_name="p"):
    """A spline of degree p needs at least p+1 control points (else its domain is empty)."""
    if n_points < p + 1:
        d = degree_name
        where = "" if d == "p" else f" in the {'v' if d == 'q' else d} direction"
        raise ValueError(
            f"{name} has {n_points} control points{where}, but degree {d}={p} needs at least "
            f"{d}+1 = {p + 1} (with fewer, the trimmed domain [u_{d}, u_(k-{d})] is empty)"
        )


def as_spline_knots(knots, n_points, p, name="knots", degree_name="p", points_name="P"):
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


def as_parameters(u, interval, name="u"):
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


def as_index(i, name, n):
    """An index in range(n)."""
    i = as_int(i, name)
    if not 0 <= i < n:
        raise ValueError(f"{name} must lie in 0..{n - 1}, got {i}")
    return i


#: Relative tolerance (times the bounding-box diagonal of a mesh) within which two vertices are
#: taken as the same point when a seam or a pole of a closed surface is welded.
WELD_RTOL = 1e-9

#: Relative tolerance (times the width of the domain) within which a knot to be inserted is
#: snapped onto an existing knot instead of creating a sliver interval of round-off width.
KNOT_RTOL = 1e-12


def as_weights(w, name="w", shape=None):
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


def as_choice(value, name, choices):
    """One of a fixed set of strings, e.g. a direction ``"u"`` or ``"v"``."""
    if not isinstance(value, str) or value not in choices:
        options = ", ".join(repr(c) for c in choices)
        raise ValueError(f"{name} must be one of {options}, got {_show(value)}")
    return value


def as_vertices(V, name="V"):
    """Mesh vertices as rows: a finite float array of shape (#V, 3) with at least one vertex."""
    verts = as_float_array(V, name)
    if verts.ndim != 2 or verts.shape[1] != 3 or verts.shape[0] < 1:
        raise ValueError(f"{name} must be an array of 3-D points as rows, shape (#V, 3), "
                         f"got shape {verts.shape}")
    return verts


def as_faces(F, n_vertices, name="F"):
    """Triangles as rows of vertex indices: an int array of shape (#F, 3).

    Every index must refer to one of the ``n_vertices`` vertices, and no triangle may repeat a
    vertex (a degenerate face).
    """
    arr = np.asarray(F)
    if arr.dtype.kind not in "iu":
        if arr.dtype.kind == "f" and arr.size and np.all(np.isfinite(arr)) and np.all(
                arr == np.round(arr)):
            arr = arr.astype(np.int64)
        elif arr.size:
            raise ValueError(f"{name} must hold integer vertex indices, got dtype {arr.dtype}")
    arr = arr.astype(np.int64, copy=False)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{name} must be triangles as rows, shape (#F, 3), got shape {arr.shape}")
    if arr.shape[0] < 1:
        raise ValueError(f"{name} must hold at least one triangle")
    bad = (arr < 0) | (arr >= n_vertices)
    if np.any(bad):
        f = int(np.flatnonzero(bad.any(axis=1))[0])
        raise ValueError(f"{name}[{f}] = {arr[f].tolist()} refers to a missing vertex: indices "
                         f"must lie in 0..{n_vertices - 1}")
    degenerate = (arr[:, 0] == arr[:, 1]) | (arr[:, 1] == arr[:, 2]) | (arr[:, 0] == arr[:, 2])
    if np.any(degenerate):
        f = int(np.flatnonzero(degenerate)[0])
        raise ValueError(f"{name}[{f}] = {arr[f].tolist()} is degenerate: a triangle needs "
                         f"three different vertices")
    return arr


#: Relative tolerance (times the bounding-box diagonal of a mesh) for geometric tests on meshes:
#: a length, distance or area below ``MESH_RTOL * diagonal`` (``... * diagonal**2`` for an area)
#: counts as zero.
MESH_RTOL = 1e-12


def mesh_scale(V):
    """The length of the bounding-box diagonal of V, the scale that mesh tolerances are relative to."""
    V = np.asarray(V, dtype=float)
    if V.size == 0:
        return 1.0
    diagonal = float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))
    return diagonal if diagonal > 0 else 1.0


def check_mesh(V, F, name_V="V", name_F="F"):
    """A valid triangle mesh: returns ``(V, F)`` as float64 (#V, 3) and int64 (#F, 3).

    Refused, each with a ``ValueError`` naming the argument and the offending face or edge:
    faces that are not triangles; indices out of range or negative; degenerate faces (a repeated
    index); duplicate faces (the same three vertices twice, in any order); non-manifold edges
    (shared by three or more faces); inconsistent orientation (an edge run twice in the same
    direction, so two neighbouring faces disagree on which side is out); vertices that belong to
    no face; and bowtie vertices, where two fans of faces touch at a single vertex. Meshes with
    boundaries are valid.
    """
    V = as_vertices(V, name_V)
    F = as_faces(F, V.shape[0], name_F)
    check_mesh_topology(F, V.shape[0], name_V, name_F)
    return V, F


def _refuse_duplicate_faces(F, n, name_F):
    """Raise if two faces have the same three vertices (in any order)."""
    tri = np.sort(F, axis=1)
    keys = (tri[:, 0] * n + tri[:, 1]) * n + tri[:, 2]
    order = np.argsort(keys, kind="stable")
    same = np.flatnonzero(keys[order][1:] == keys[order][:-1])
    if same.size:
        f0, f1 = sorted((int(order[same[0]]), int(order[same[0] + 1])))
        raise ValueError(f"{name_F}[{f1}] = {F[f1].tolist()} duplicates {name_F}[{f0}] = "
                         f"{F[f0].tolist()}: each triangle may appear once")


#: Above this many faces at one vertex, the bowtie check counts fans by pointer jumping
#: (log rounds over all corners) instead of walking around each vertex (one round per face).
_WALK_LIMIT = 64


def _refuse_bowties(tails, nxt, used, n, name_F):
    """Count the fans at every vertex exactly (pointer jumping) and raise at the first bowtie."""
    m = tails.size
    nxt = nxt.copy()
    end = nxt < 0
    nxt[end] = np.flatnonzero(end)  # an open chain ends in a fixed point
    label = np.arange(m)
    jump = nxt
    for _ in range(int(np.ceil(np.log2(max(int(used.max()), 2)))) + 1):
        label = np.minimum(label, label[jump])
        jump = jump[jump]
    on_chain = end[jump]
    closed = (~on_chain) & (label == np.arange(m))
    fans = (np.bincount(tails[end], minlength=n)
            + np.bincount(tails[closed], minlength=n))
    if np.any(fans > 1):
        v = int(np.flatnonzero(fans > 1)[0])
        raise ValueError(f"{name_F} has a bowtie (non-manifold) vertex {v}: {fans[v]} separate "
                         f"fans of faces meet there; every vertex needs one fan")


def check_mesh_topology(F, n_vertices, name_V="V", name_F="F"):
    """The combinatorial half of :func:`check_mesh`, on faces already checked by :func:`as_faces`.

    Returns the mesh's :func:`geolab.meshes.connectivity.half_edge_topology` (computed once, by one sort), so
    that a caller such as subdivision reuses it instead of sorting the edges again.

    Every check is vectorised. Bowtie vertices are found by walking the corners around every
    vertex at once (corner ``h`` to the corner across its incoming edge): a vertex has one fan
    when the walk from one of its corners meets all of them. The rounds number the faces at the
    busiest vertex; above ``_WALK_LIMIT`` (and to count the fans for the message) pointer
    jumping labels the cycles and open chains of the walk in log rounds instead.
    """
    from ..meshes.connectivity import half_edge_topology  # the connectivity module sits above the checks

    n = int(n_vertices)
    E, face_edges, edge_faces, twin, counts, edge_half_edges = topology = \
        half_edge_topology(F, n)
    tails = F.reshape(-1)
    bad_manifold = counts >= 3
    pair = edge_half_edges[:, 1] >= 0
    same_way = np.zeros(E.shape[0], dtype=bool)
    same_way[pair] = tails[edge_half_edges[pair, 0]] == tails[edge_half_edges[pair, 1]]
    if bad_manifold.any() or same_way.any():
        _refuse_duplicate_faces(F, n, name_F)
        heads = F[:, [1, 2, 0]].reshape(-1)
        edge_ids = face_edges.reshape(-1)
        if bad_manifold.any():
            e = int(np.flatnonzero(bad_manifold)[0])
            a, b = E[e].tolist()
            faces = np.unique(np.flatnonzero(edge_ids == e) // 3).tolist()
            raise ValueError(f"{name_F} has a non-manifold edge ({a}, {b}), shared by the "
                             f"{len(faces)} faces {faces}; an edge may belong to at most two "
                             f"faces")
        # the smallest directed edge run twice, as the full sort of directed edges finds it
        dup = np.flatnonzero(same_way)
        h = edge_half_edges[dup, 0]
        key_of = tails[h] * n + heads[h]
        k = int(np.argmin(key_of))
        a, b = int(tails[h[k]]), int(heads[h[k]])
        directed = tails * n + heads
        faces = np.flatnonzero((directed == a * n + b).reshape(-1, 3).any(axis=1)).tolist()
        raise ValueError(f"{name_F} is inconsistently oriented: faces {faces} both run the edge "
                         f"{a} -> {b} in the same direction; neighbouring faces must run a "
                         f"shared edge in opposite directions")
    # two faces on the same three vertices, oppositely oriented, glued along all three edges
    across = np.where(twin >= 0, twin // 3, -1).reshape(-1, 3)
    pillow = (across[:, 0] >= 0) & (across[:, 0] == across[:, 1]) & (across[:, 1] == across[:, 2])
    if pillow.any():
        _refuse_duplicate_faces(F, n, name_F)
    used = np.bincount(tails, minlength=n)
    if np.any(used == 0):
        v = int(np.flatnonzero(used == 0)[0])
        raise ValueError(f"{name_V}[{v}] belongs to no face of {name_F}; remove unreferenced "
                         f"vertices")
    # bowtie vertices: corner h = 3f + c sits at vertex tails[h]; the next corner around that
    # vertex is the twin of the corner's incoming edge (3f + (c + 2) % 3). One fan means that
    # the walk from one corner of the vertex (from the start of its open chain, on the
    # boundary) meets all of the vertex's corners before it closes (or ends).
    m = tails.size
    incoming = np.arange(m) + np.array([2, -1, -1])[np.arange(m) % 3]
    nxt = twin[incoming]
    open_side = twin < 0  # an outgoing boundary edge: the corner starts an open chain
    starts_per_vertex = np.bincount(tails[open_side], minlength=n)
    if starts_per_vertex.max(initial=0) > 1 or used.max() > _WALK_LIMIT:
        _refuse_bowties(tails, nxt, used, n, name_F)
        return topology
    start = np.empty(n, dtype=np.int64)
    start[tails] = np.arange(m)
    start[tails[open_side]] = np.flatnonzero(open_side)
    seen = np.ones(n, dtype=np.int64)
    active = np.arange(n)
    here = start.copy()
    while active.size:  # at most max(used) rounds, over ever fewer vertices
        step = nxt[here]
        going = (step >= 0) & (step != start[active])
        active, here = active[going], step[going]
        seen[active] += 1
    if np.any(seen != used):
        _refuse_bowties(tails, nxt, used, n, name_F)
    return topology


def as_bool(value, name):
    """A flag given as a real boolean (``True``/``False``, numpy's too), nothing else."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {_show(value)}")
    return bool(value)


def check_enough_polygon_points(n_points, needed, what, name="P"):
    """A subdivision rule needs at least ``needed`` points; ``what`` says which rule and why."""
    if n_points < needed:
        raise ValueError(f"{name} has {n_points} points, but {what} needs at least {needed}")
