r"""The control-point widget of lesson 2: move one P_i with sliders and watch local control.

:func:`control_point_mover` makes a :class:`ControlPointMover`: a dropdown picks the point,
two sliders move it, and the figure shows the curve before and after with the only part that
can change, ``u in [u_i, u_{i+p+1}]``, highlighted next to the basis functions. The mover
also measures how far the curve moved outside that interval (zero: local control).
"""

from __future__ import annotations

import numpy as np
import ipywidgets

from ...checks import as_index
from .. import plot
from .base import CurveControl, FigureView, float_slider


#: Parameters per segment at which local control is measured (the max change outside the
#: support reported by :meth:`ControlPointMover.max_change_outside`).
_SAMPLES_PER_SEGMENT = 64

#: How far (as a fraction of the control polygon's extent) the sliders reach past its box.
SLIDER_MARGIN = 0.4


class ControlPointMover(CurveControl):
    r"""Move one control point P_i of a planar curve with two sliders and see local control.

    Use :func:`control_point_mover` to make one. Choosing a point (the ``point`` dropdown)
    sets the x and y sliders to it and takes the current curve as the reference; moving the
    sliders moves P_i, and the figure shows the reference curve, the new curve with the part
    on ``u in [u_i, u_{i+p+1}]`` highlighted (the only part that can move, since N_{i,p} is zero
    elsewhere), and the basis functions with the support of N_{i,p} shaded.

    Attributes
    ----------
    point : ipywidgets.Dropdown
        The index i of the point being moved.
    x, y : ipywidgets.FloatSlider
        The coordinates of P_i.
    reset : ipywidgets.Button
        Back to the original control points.
    curve : BSplineCurve
        The current curve; ``curve.P`` are the current control points (read-only).
    reference : BSplineCurve
        The curve when the current point was chosen (the "before" of the figure; read-only).
    index : int
        The current i (read-only; set ``point.value`` to choose another point).
    changed_interval : (float, float)
        ``[u_i, u_{i+p+1}]`` clipped to the domain: where the curve may have moved.
    """

    def __init__(self, curve, index=0, slider_margin=SLIDER_MARGIN, figsize=None):
        if curve.P.shape[1] != 2:
            raise ValueError(
                f"curve must be planar (control points of dimension 2), got dimension "
                f"{curve.P.shape[1]}"
            )
        n_points = curve.P.shape[0]
        index = as_index(index, "index", n_points)
        margin = float(slider_margin)
        if not np.isfinite(margin) or margin < 0:
            raise ValueError(f"slider_margin must be a finite number >= 0, got {slider_margin!r}")
        super().__init__(curve, FigureView(1, 2, figsize=figsize or plot.STYLE["widget_figsize"],
                                           gridspec_kw={"width_ratios": [1.25, 1]}))
        self._reference = curve
        lo, hi = curve.P.min(axis=0), curve.P.max(axis=0)
        # Each slider reaches past the points' box by a fraction of that side (a flat side
        # gets a fifth of the longest one, so a straight polygon can still be bent).
        side = np.maximum(hi - lo, max(0.2 * float(np.max(hi - lo)), 1e-3))
        self._lo, self._hi = lo - margin * side, hi + margin * side
        Pi = curve.P[index]
        self.point = ipywidgets.Dropdown(
            options=[(f"P_{i}", i) for i in range(n_points)],
            value=index,
            description="point",
            layout=ipywidgets.Layout(width="150px"),
        )
        self.x = float_slider("x", Pi[0], self._lo[0], self._hi[0])
        self.y = float_slider("y", Pi[1], self._lo[1], self._hi[1])
        self.reset = ipywidgets.Button(description="reset", layout=ipywidgets.Layout(width="80px"))
        self.controls = [self.point, self.x, self.y, self.reset]
        self._syncing = False
        self.point.observe(self._guarded(self._on_point), names="value")
        self.x.observe(self._guarded(self._on_slider), names="value")
        self.y.observe(self._guarded(self._on_slider), names="value")
        self.reset.on_click(self._guarded(self._on_reset))
        self.update()

    # -- state ----------------------------------------------------------------------------
    @property
    def index(self):
        """The index i of the point being moved (read-only: choose it with ``point``)."""
        return self.point.value

    @property
    def reference(self):
        """The curve when the current point was chosen, the figure's "before" (read-only)."""
        return self._reference

    @property
    def changed_interval(self):
        return self.curve.support_interval(self.index)

    def move(self, x, y):
        """Move P_i to (x, y) (clipped to the sliders' ranges) with a single redraw."""
        self._syncing = True
        try:
            self.x.value, self.y.value = float(x), float(y)
        finally:
            self._syncing = False
        self._apply()

    def max_change_outside(self):
        """The largest distance between the reference and the current curve outside
        ``changed_interval``, sampled on the domain (0.0 shows local control)."""
        u, outside = self._outside_samples()
        d = np.linalg.norm(self.curve(u) - self.reference(u), axis=1)
        return float(d[outside].max()) if np.any(outside) else 0.0

    def max_change_inside(self):
        """The largest distance between the reference and the current curve on
        ``changed_interval`` (sampled)."""
        u, outside = self._outside_samples()
        d = np.linalg.norm(self.curve(u) - self.reference(u), axis=1)
        return float(d[~outside].max()) if np.any(~outside) else 0.0

    def _outside_samples(self):
        a, b = self.changed_interval
        u = np.linspace(*self.curve.domain, _SAMPLES_PER_SEGMENT * self.curve.n_segments + 1)
        return u, (u < a) | (u > b)

    # -- callbacks ------------------------------------------------------------------------
    def _apply(self):
        P = self.curve.P.copy()
        P[self.index] = (self.x.value, self.y.value)
        self._set_curve(self.curve.with_points(P))
        self.update(full=False)

    def _on_slider(self, change):
        if not self._syncing:
            self._apply()

    def _on_point(self, change):
        self._reference = self.curve
        self._sync_sliders()
        self.update()

    def _on_reset(self, button=None):
        self._set_curve(self.original)
        self._reference = self.original
        self._sync_sliders()
        self.update()

    def _sync_sliders(self):
        self._syncing = True
        try:
            self.x.value, self.y.value = (float(v) for v in self.curve.P[self.index])
        finally:
            self._syncing = False

    # -- drawing --------------------------------------------------------------------------
    def draw(self):
        """Draw everything again (a new point was chosen, or the first time)."""
        ax_c, ax_b = self.view.axes
        _, _, self._artists = plot.draw_local_control(
            self.reference, self.curve, self.index, axes=(ax_c, ax_b), fig=self.view.figure
        )
        # The sliders' reach, as an invisible box the view always holds: the picture keeps
        # still while dragging, and the equal aspect widens the view rather than shrinking
        # the axes.
        ax_c.plot([self._lo[0], self._hi[0]], [self._lo[1], self._hi[1]], ls="none")
        ax_c.autoscale_view()
        self._update_status()

    def _draw_moved(self):
        """Only P_i moved: move the artists that depend on it."""
        plot.update_local_control(self._artists, self.curve, self.index)
        self._update_status()

    def _update_status(self):
        i = self.index
        a, b = self.changed_interval
        self.status.value = (
            f"P_{i} = ({self.x.value:.2f}, {self.y.value:.2f}); the curve can change only for "
            f"u in [u_{i}, u_{i + self.curve.p + 1}] &cap; domain = [{a:g}, {b:g}]; "
            f"max change outside: {self.max_change_outside():.1f}"
        )

    def __repr__(self):
        a, b = self.changed_interval
        return (
            f"ControlPointMover(moving P_{self.index} of {self.curve.P.shape[0]} control points, "
            f"p={self.curve.p}, changed interval [{a:g}, {b:g}])"
        )


def control_point_mover(curve, index=0, slider_margin=SLIDER_MARGIN, figsize=None):
    r"""Sliders for the x and y of one control point P_i of a planar B-spline curve.

    Parameters
    ----------
    curve : BSplineCurve
        A planar curve (control points of dimension 2); it is not modified.
    index : int
        The point to start with (another one can be chosen from the dropdown).
    slider_margin : float
        How far the sliders reach past the control points' bounding box, as a fraction of
        its side along each axis.
    figsize : (float, float), optional
        Size of the figure in inches.

    Returns
    -------
    ControlPointMover
        Display it (last line of a cell) to get the widget. Its state can be driven from code:
        ``mover.x.value = 2.0`` moves P_i and updates ``mover.curve``, ``mover.P`` and
        ``mover.figure``; ``mover.point.value = j`` picks another point.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab import BSplineCurve
    >>> P = np.array([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 1], [6, 0]], float)
    >>> mover = control_point_mover(BSplineCurve(P, 3), index=1)
    >>> mover.y.value = 3.0
    >>> mover.P[1].tolist(), mover.changed_interval, mover.max_change_outside()
    ([1.0, 3.0], (3.0, 5.0), 0.0)
    """
    return ControlPointMover(curve, index=index, slider_margin=slider_margin, figsize=figsize)
