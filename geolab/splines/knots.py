"""Knot vectors: the notes' uniform knots, clamped knots, the trimmed domain and overlap counts.

A knot vector ``knots = [u_0, u_1, ..., u_k]`` has ``k`` intervals ``[u_j, u_{j+1}]``. With
degree ``p`` (the notes' "order p") it carries ``k - p`` basis functions N_{0,p} ... N_{k-p-1,p},
and a curve built on it is defined on the trimmed domain ``[u_p, u_{k-p}]``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..checks import as_degree, as_int, as_knots, check_domain, check_knots_for_degree

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = [
    "uniform_knots",
    "clamped_knots",
    "valid_domain",
    "overlap_counts",
    "find_spans",
    "IntervalLocator",
]


def uniform_knots(k: int) -> NDArray[np.float64]:
    """The notes' knots ``u_i = i`` for ``i = 0, 1, ..., k``: ``k`` unit intervals.

    With degree p they carry ``k - p`` basis functions, each a shifted copy of the same
    piecewise polynomial (N_{i,p}(u) = N_{0,p}(u - i)); the trimmed domain is ``[p, k - p]``.

    Parameters
    ----------
    k : int
        Number of intervals, at least 1.

    Returns
    -------
    knots : (k+1,) float array

    Examples
    --------
    >>> uniform_knots(3)
    array([0., 1., 2., 3.])
    """
    k = as_int(k, "k", minimum=1)
    return np.arange(k + 1, dtype=float)


def clamped_knots(n_points: int, p: int) -> NDArray[np.float64]:
    r"""An open-uniform (clamped) knot vector on [0, 1] for ``n_points`` control points.

    The first and last knots are repeated ``p + 1`` times, so the curve starts at the first
    control point and ends at the last; the ``n_points - p - 1`` interior knots are evenly
    spaced,

    .. math:: 0 = u_0 = \dots = u_p < u_{p+1} < \dots < u_{n} < u_{n+1} = \dots = u_{n+p+1} = 1,
              \qquad u_{p+j} = j / (n - p + 1),

    with ``n + 1 = n_points``. The trimmed domain of this vector is the whole of [0, 1].

    Parameters
    ----------
    n_points : int
        Number of control points (n+1), at least p+1.
    p : int
        Degree, >= 0.

    Returns
    -------
    knots : (n_points + p + 1,) float array

    Examples
    --------
    >>> clamped_knots(4, 2)
    array([0. , 0. , 0. , 0.5, 1. , 1. , 1. ])
    """
    p = as_degree(p)
    n_points = as_int(n_points, "n_points", minimum=1)
    if n_points < p + 1:
        raise ValueError(
            f"n_points must be at least p+1 = {p + 1} for degree p={p}, got {n_points}"
        )
    n_inner = n_points - p - 1
    inner = np.arange(1, n_inner + 1, dtype=float) / (n_inner + 1)
    return np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])


def valid_domain(knots: ArrayLike, p: int) -> tuple[float, float]:
    """The trimmed domain ``(u_p, u_{k-p})`` on which a degree-p B-spline is defined.

    On the ``p`` first and ``p`` last intervals fewer than ``p + 1`` basis functions overlap,
    they do not sum to one, and the notes leave them out. On the closed domain returned here,
    ``u_p <= u <= u_{k-p}``, the basis functions form a partition of unity,
    Σ_i N_{i,p}(u) = 1. It is non-empty only if ``k > 2p`` and ``u_{k-p} > u_p``; otherwise
    this is a ``ValueError`` naming ``knots``.

    Parameters
    ----------
    knots : (k+1,) array_like
        Non-decreasing knots.
    p : int
        Degree.

    Returns
    -------
    (a, b) : tuple of float

    Examples
    --------
    >>> valid_domain(uniform_knots(10), 3)
    (3.0, 7.0)
    """
    p = as_degree(p)
    u = as_knots(knots)
    check_knots_for_degree(u, p)
    return check_domain(u, p)


def overlap_counts(knots: ArrayLike, p: int) -> NDArray[np.int64]:
    r"""For each interval ``[u_j, u_{j+1}]``, how many N_{i,p} are nonzero on it.

    N_{i,p} is nonzero exactly on ``(u_i, u_{i+p+1})``, so on interval j the functions
    ``i = j-p, ..., j`` that exist (``0 <= i <= k-p-1``) are nonzero there:

    .. math:: \text{count}_j = \min(j, k-p-1) - \max(j-p, 0) + 1,

    up to ``p + 1``, which is reached exactly on the trimmed domain. An interval of zero
    length carries no function, and gets 0. For the notes' 10 uniform intervals this is the
    table of the notes: all 1 for p = 0; 1, 2, ..., 2, 1 for p = 1; 1, 2, 3, ..., 3, 2, 1
    for p = 2; 1, 2, 3, 4, ..., 4, 3, 2, 1 for p = 3.

    Parameters
    ----------
    knots : (k+1,) array_like
        Non-decreasing knots.
    p : int
        Degree.

    Returns
    -------
    counts : (k,) int array

    Examples
    --------
    >>> overlap_counts(uniform_knots(10), 3)
    array([1, 2, 3, 4, 4, 4, 4, 3, 2, 1])
    """
    p = as_degree(p)
    u = as_knots(knots)
    check_knots_for_degree(u, p)
    k = u.size - 1
    n_basis = k - p
    j = np.arange(k)
    first = np.maximum(j - p, 0)
    last = np.minimum(j, n_basis - 1)
    counts = np.maximum(last - first + 1, 0)
    counts[np.diff(u) == 0] = 0
    return counts


def find_spans(knots: NDArray[np.float64], u: NDArray[np.float64], lo: int,
               hi: int) -> NDArray[np.intp]:
    """The knot span index j of each parameter, with ``u_j <= u < u_{j+1}`` and ``u_j < u_{j+1}``.

    Spans are searched only among indices ``lo..hi`` (inclusive); a parameter equal to the right
    end ``u_{hi+1}`` is given span ``hi``, so the range is closed on the right. The parameters
    must already have been checked to lie in ``[u_lo, u_{hi+1}]``.

    Parameters
    ----------
    knots : (k+1,) float array
    u : (N,) float array
    lo, hi : int
        The first and last admissible span; both must be non-empty intervals.

    Returns
    -------
    spans : (N,) int array
    """
    # searchsorted(side="right") - 1 gives the last knot <= u, which skips zero-length spans
    # automatically; clipping closes the range at the right end.
    spans = np.searchsorted(knots, u, side="right") - 1
    np.clip(spans, lo, hi, out=spans)
    return spans


def nonempty_span_range(knots: NDArray[np.float64], lo_knot: int,
                        hi_knot: int) -> tuple[int, int]:
    """The first and last non-empty span lying inside ``[knots[lo_knot], knots[hi_knot]]``."""
    steps = np.flatnonzero(np.diff(knots[lo_knot : hi_knot + 1]) > 0) + lo_knot
    return int(steps[0]), int(steps[-1])


class IntervalLocator:
    r"""Find which interval of a sorted list of breakpoints holds each parameter, fast.

    The breakpoints ``x_0 < x_1 < ... < x_m`` are the distinct knots of a domain. For ``u`` in
    ``[x_0, x_m]``, :meth:`locate` returns the interval index ``i`` with ``x_i <= u < x_{i+1}``,
    and ``m - 1`` for ``u = x_m`` (the last interval is closed). It gives exactly
    ``np.clip(np.searchsorted(x, u, side="right") - 1, 0, m - 1)``, which is the reference the
    tests compare it with, but in a few passes of plain arithmetic instead of a binary search.

    How: the domain is cut into ``n_cells`` equal cells, and a cell is computed by one
    subtraction, one multiplication and a truncation, ``c(u) = floor((u - x_0) * n_cells /
    (x_m - x_0))``. That map is monotone in floating point (each step is), so every breakpoint
    whose cell is below ``c(u)`` lies at or left of ``u`` and every breakpoint whose cell is above
    lies right of it: a table gives, per cell, how many breakpoints lie in lower cells, and only
    the few breakpoints inside ``u``'s own cell are compared with ``u``. The result is exact for
    any knots, however clustered; the cell count grows until each cell holds at most
    ``MAX_PER_CELL`` breakpoints, and for pathological clusters where a sensible table cannot
    achieve that, ``searchsorted`` is used instead.

    Parameters
    ----------
    breaks : (m+1,) float array
        Strictly increasing breakpoints, m >= 1.

    Examples
    --------
    >>> loc = IntervalLocator(np.array([0.0, 1.0, 2.5, 3.0]))
    >>> loc.locate(np.array([0.0, 0.99, 1.0, 2.7, 3.0]))
    array([0, 0, 1, 2, 2])
    """

    #: Breakpoints allowed in one cell before the table is refined (comparisons per parameter).
    MAX_PER_CELL = 2
    #: The table is refined to at most this many cells per interval ...
    MAX_CELLS_PER_INTERVAL = 64
    #: ... and at most this many cells in all (beyond the first 2 per interval).
    MAX_CELLS = 2**20

    def __init__(self, breaks: ArrayLike) -> None:
        x = np.asarray(breaks, dtype=float)
        self.breaks = x
        self.n_intervals = m = x.size - 1
        self._start = x[0]
        # The interior breakpoints, then +inf: comparing u with _next[i] asks "is u beyond
        # interval i?", and the sentinel keeps the last interval from ever being left.
        self._next = np.append(x[1:-1], np.inf)
        n_cells = 2 * m
        limit = max(n_cells, min(self.MAX_CELLS_PER_INTERVAL * m, self.MAX_CELLS))
        while True:
            with np.errstate(over="ignore"):
                self._scale = n_cells / (x[-1] - x[0])
            if not np.isfinite(self._scale):  # a domain so short that the scale overflows
                self._steps = np.inf
                break
            self._last_cell = n_cells - 1
            cells = self._cells(x[1:-1])
            per_cell = np.bincount(cells, minlength=n_cells)
            self._steps = int(per_cell.max())
            if self._steps <= self.MAX_PER_CELL or n_cells * 4 > limit:
                break
            n_cells *= 4
        self._use_table = self._steps <= 2 * self.MAX_PER_CELL
        if not self._use_table:
            return
        # _below[c]: number of interior breakpoints in cells before c = the interval of the
        # cell's first parameter.
        self._below = np.concatenate([[0], np.cumsum(per_cell)[:-1]]).astype(np.intp)

    def _cells(self, u, work=None):
        """The cell index of each parameter: floor((u - x_0) * scale), at most the last cell."""
        work = np.subtract(u, self._start, out=work)
        work *= self._scale
        cells = work.astype(np.intp)
        np.minimum(cells, self._last_cell, out=cells)
        return cells

    def locate(self, u: NDArray[np.float64],
               work: NDArray[np.float64] | None = None) -> NDArray[np.intp]:
        """Interval index of each parameter of the 1-D float array ``u`` (already checked to
        lie in ``[x_0, x_m]``); ``work``, if given, is a scratch float array like ``u``."""
        if not self._use_table:
            i = np.searchsorted(self.breaks, u, side="right")
            i -= 1
            return np.clip(i, 0, self.n_intervals - 1, out=i)
        # mode="clip" skips numpy's bounds check (twice as fast); every index is in range here.
        i = self._below.take(self._cells(u, work), mode="clip")
        for _ in range(int(self._steps)):
            i += u >= self._next.take(i, mode="clip")
        return i
