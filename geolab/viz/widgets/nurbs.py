r"""The NURBS weight widgets of lessons 3 and 5: logarithmic sliders for the weights.

:func:`weight_sliders` gives a planar NURBS curve one slider per weight w_i and redraws the
curve and its rational basis R_{j,p}; :func:`surface_weight_slider` does the same for the
weight w_{i,j} of one control point of a NURBS surface, drawn in 3D. Both report how close the
curve or surface comes to the weighted point, the measure of a weight's pull. The sliders are
logarithmic (:data:`WEIGHT_RANGE`): a weight is a ratio, and it must never reach zero.
"""

from __future__ import annotations

import ipywidgets
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from ...checks import as_index, as_int
from .. import plot
from .base import SLIDER_STEPS, CurveControl, FigureView, slider_look

#: Weight sliders are logarithmic, from WEIGHT_RANGE[0] to WEIGHT_RANGE[1]: equal steps
#: multiply w_i by the same factor, 1 sits in the middle, and the slider can never reach 0
#: (a zero weight would make the rational basis undefined where only that point acts).
WEIGHT_RANGE = (0.1, 10.0)

#: Samples per segment (per direction, for surfaces) at which the distance from the curve or
#: surface to a control point is measured.
_DISTANCE_SAMPLES = 200


def weight_slider(description, value, weight_range=WEIGHT_RANGE, **kwargs):
    """A logarithmic ``FloatLogSlider`` for one weight, over ``weight_range`` (both ends > 0).

    The range is widened (by powers of ten) to contain ``value`` if needed, so that a slider
    never clips a weight it was given.
    """
    lo, hi = (float(x) for x in weight_range)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise ValueError(
            f"weight_range must be two finite numbers 0 < lo < hi, got {weight_range!r}"
        )
    value = float(value)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"value must be a finite, strictly positive weight, got {value!r}")
    exp_lo, exp_hi = _exponents(value, lo, hi)
    options = dict(
        description=description,
        value=value,
        base=10.0,
        min=float(exp_lo),
        max=float(exp_hi),
        step=float(exp_hi - exp_lo) / SLIDER_STEPS,
        readout_format=".3g",
        **slider_look(),
    )
    options.update(kwargs)
    return ipywidgets.FloatLogSlider(**options)


def _exponents(value, lo, hi):
    """The exponents (base 10) of a log range [lo, hi] widened to powers of ten around value."""
    return (
        min(np.log10(lo), np.floor(np.log10(value))),
        max(np.log10(hi), np.ceil(np.log10(value))),
    )


def _widen_to(slider, value):
    """Widen a ``FloatLogSlider``'s range (min, max are exponents) to contain ``value``."""
    exp_lo, exp_hi = _exponents(value, slider.base**slider.min, slider.base**slider.max)
    if exp_lo < slider.min or exp_hi > slider.max:
        steps = round((slider.max - slider.min) / slider.step)
        slider.min, slider.max = float(exp_lo), float(exp_hi)
        slider.step = float(exp_hi - exp_lo) / steps


def distance_to_point(points, target):
    """The smallest distance from sampled points (N, d) to one point ``target`` (d,)."""
    return float(np.min(np.linalg.norm(np.asarray(points) - np.asarray(target), axis=-1)))


class WeightSliders(CurveControl):
    r"""One logarithmic slider per weight w_i of a planar NURBS curve, and the redrawn figure.

    Use :func:`weight_sliders` to make one. Moving the slider of w_i replaces the curve by the
    same curve with the new weight, and redraws: left, the curve over the original one (dotted)
    with its control polygon, each point labelled with its weight and P_i circled; right, the
    rational basis functions R_{j,p}(u) = w_j N_{j,p}(u) / Σ_l w_l N_{l,p}(u) with R_{i,p} bold.

    Attributes
    ----------
    sliders : list of ipywidgets.FloatLogSlider
        ``sliders[i]`` holds w_i.
    reset : ipywidgets.Button
        Back to the original weights.
    curve : NurbsCurve
        The current curve; ``curve.w`` are the current weights (read-only).
    original : NurbsCurve
        The curve the sliders were made with (read-only).
    index : int
        The weight moved last (the circled point; read-only).
    figure : matplotlib Figure
        The last figure drawn (also ``view.figure``); ``view.image.value`` is its PNG.
    """

    def __init__(self, curve, weight_range=WEIGHT_RANGE, index=0, figsize=None):
        if curve.P.shape[1] != 2:
            raise ValueError(
                f"curve must be planar (control points of dimension 2), got dimension "
                f"{curve.P.shape[1]}"
            )
        n_points = curve.P.shape[0]
        self._index = as_index(index, "index", n_points)
        super().__init__(
            curve,
            FigureView(
                1,
                2,
                figsize=figsize or plot.STYLE["widget_figsize"],
                gridspec_kw={"width_ratios": [1.25, 1]},
            ),
        )
        self.sliders = [weight_slider(f"w_{i}", wi, weight_range) for i, wi in enumerate(curve.w)]
        self.reset = ipywidgets.Button(description="reset", layout=ipywidgets.Layout(width="80px"))
        lo, hi = curve.P.min(axis=0), curve.P.max(axis=0)
        pad = 0.15 * max(float(np.max(hi - lo)), 1e-9)
        self._lo, self._hi = lo - pad, hi + pad
        self._syncing = False
        self._original_distances = {}
        for i, slider in enumerate(self.sliders):
            slider.observe(self._guarded(self._on_slider(i)), names="value")
        self.reset.on_click(self._guarded(self._on_reset))
        # All sliders in rows above the figure (wrapping to the cell's width), so that neither
        # their values nor the figure are clipped in a narrow notebook.
        self.controls = self.sliders + [self.reset]
        self.update()

    @property
    def w(self):
        """The current weights, shape (n+1,)."""
        return self.curve.w

    def distance(self, i=None):
        """The smallest distance from the current curve to P_i (sampled; i: the last moved)."""
        i = self.index if i is None else as_index(i, "i", self.curve.P.shape[0])
        _, C = self.curve.sample(_DISTANCE_SAMPLES * max(self.curve.n_segments, 1))
        return distance_to_point(C, self.curve.P[i])

    @property
    def index(self):
        """The weight moved last, whose point is circled (read-only)."""
        return self._index

    def set_weights(self, w):
        """Set all weights at once (one redraw), e.g. ``set_weights(np.ones(n + 1))``.

        A weight outside its slider's range widens that range (to the powers of ten around
        it), so that the slider shows exactly the weight the curve has: the curve and the
        sliders never disagree.
        """
        curve = self.curve.with_weights(w)  # checks count and positivity
        self._syncing = True
        try:
            for slider, wi in zip(self.sliders, curve.w):
                _widen_to(slider, float(wi))
                slider.value = float(wi)
        finally:
            self._syncing = False
        self._set_curve(curve)
        self.update(full=False)

    def _on_slider(self, i):
        def callback(change):
            if self._syncing:
                return
            w = np.array(self.curve.w, dtype=float)
            w[i] = change["new"]
            curve = self.curve.with_weights(w)  # a refused weight raises here, changing nothing
            self._index = i
            self._set_curve(curve)
            self.update(full=False)

        return callback

    def _on_reset(self, button=None):
        self.set_weights(self.original.w)

    def _frame(self):
        """What every drawing needs: samples u, C(u), R_{j,p}(u), the distance, the title."""
        i = self.index
        u = np.linspace(*self.curve.domain, plot.sample_count(None, self.curve.n_segments))
        d = self.distance(i)
        self.status.value = (
            f"w_{i} = {self.curve.w[i]:.3g}: closest distance from C(u) to P_{i} = {d:.3f} "
            f"(with the original weights: {self._original_distance(i):.3f})"
        )
        title = (
            rf"$w_{{{i}}}={self.curve.w[i]:.3g}$: closest distance from $C(u)$ to "
            rf"$P_{{{i}}}$ = {d:.3f}"
        )
        return u, self.curve(u), self.curve.rational_basis(u), title

    def _draw_moved(self):
        # Only move what changed (no new axes, ticks or text layout): a drag stays fluid.
        if self._artists is None:
            return self.draw()
        _u, C, R, title = self._frame()
        i, art = self.index, self._artists
        art["curve"].set_data(C[:, 0], C[:, 1])
        for j, line in enumerate(art["basis"]):
            line.set_ydata(R[:, j])
            line.set_linewidth(plot.STYLE["linewidth"] * (2.0 if j == i else 1.0))
        for j, text in enumerate(art["weights"]):
            text.set_text(rf"$w_{{{j}}}={self.curve.w[j]:.3g}$")
        art["circle"].set_data([self.curve.P[i, 0]], [self.curve.P[i, 1]])
        art["title"].set_text(title)

    def draw(self):
        u, C, R, title = self._frame()
        i, p, P = self.index, self.curve.p, self.curve.P
        ax_c, ax_b = self.view.axes
        ax_c.clear()
        ax_b.clear()
        C0 = self.original(u)
        ax_c.plot(
            C0[:, 0],
            C0[:, 1],
            ls=":",
            color=plot.STYLE["reference_color"],
            lw=plot.STYLE["linewidth"],
            label="original weights",
        )
        plot.plot_control_polygon(P, ax=ax_c)
        (curve,) = ax_c.plot(
            C[:, 0],
            C[:, 1],
            color=plot.STYLE["curve_color"],
            lw=plot.STYLE["linewidth"],
            label=r"$C(u)$",
        )
        weights = [
            ax_c.annotate(
                rf"$w_{{{j}}}={wj:.3g}$",
                (x, y),
                xytext=(6, -14),
                textcoords="offset points",
                color=plot.STYLE["polygon_color"],
                fontsize=9,
            )
            for j, ((x, y), wj) in enumerate(zip(P, self.curve.w))
        ]
        (circle,) = ax_c.plot([P[i, 0]], [P[i, 1]], **plot.ring())
        ax_c.set_xlim(self._lo[0], self._hi[0])
        ax_c.set_ylim(self._lo[1], self._hi[1])
        ax_c.set_aspect("equal", adjustable="box")
        plot.style_axes(ax_c, xlabel=r"$x$", ylabel=r"$y$", title=title)
        # A fixed place: "best" would be searched again on every redraw.
        ax_c.legend(loc="upper right", fontsize=8, framealpha=0.9)
        basis = [
            ax_b.plot(
                u,
                R[:, j],
                color=plot.color(j),
                lw=plot.STYLE["linewidth"] * (2.0 if j == i else 1.0),
                label=plot.rational_label(j, p),
            )[0]
            for j in range(R.shape[1])
        ]
        ax_b.set_xlim(*self.curve.domain)
        ax_b.set_ylim(-0.05, 1.05)
        plot.style_axes(
            ax_b,
            xlabel=r"$u$",
            ylabel=rf"$\tilde N_{{j,{p}}}(u)$",
            title=rf"$\tilde N_{{j,{p}}}=w_j N_{{j,{p}}}\,/\,\sum_{{i'}} w_{{i'}} N_{{i',{p}}}$",
        )
        legend = ax_b.legend(loc="upper right", fontsize=7, ncol=2, framealpha=0.9)
        for line in legend.get_lines():  # the bold line changes with the slider; not its key
            line.set_linewidth(plot.STYLE["linewidth"])
        self._artists = dict(
            curve=curve, basis=basis, weights=weights, circle=circle, title=ax_c.title
        )

    def _dynamic_artists(self):
        art = self._artists
        return [art["curve"], art["circle"], art["title"], *art["basis"], *art["weights"]]

    def _original_distance(self, i):
        if i not in self._original_distances:
            _, C = self.original.sample(_DISTANCE_SAMPLES * max(self.original.n_segments, 1))
            self._original_distances[i] = distance_to_point(C, self.original.P[i])
        return self._original_distances[i]

    def __repr__(self):
        w = ", ".join(f"{x:.3g}" for x in self.curve.w)
        return f"WeightSliders({self.curve.P.shape[0]} weights w_i = [{w}], p={self.curve.p})"


def weight_sliders(curve, weight_range=WEIGHT_RANGE, index=0, figsize=None):
    r"""A logarithmic slider for each weight w_i of a planar NURBS curve, redrawing the curve.

    Parameters
    ----------
    curve : NurbsCurve
        A planar curve (control points of dimension 2); it is not modified.
    weight_range : (float, float)
        The sliders' range, both ends > 0 (a slider never reaches 0); widened to powers of
        ten around any weight outside it.
    index : int
        The point circled before any slider moves.
    figsize : (float, float), optional

    Returns
    -------
    WeightSliders
        Display it (last line of a cell) to get the widget. Drive it from code:
        ``ws.sliders[i].value = 4.0`` sets w_i and updates ``ws.curve`` and ``ws.figure``;
        ``ws.distance(i)`` measures how close the curve comes to P_i.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab import NurbsCurve
    >>> P = np.array([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 1], [6, 0]], float)
    >>> ws = weight_sliders(NurbsCurve(P, np.ones(7), 3))
    >>> before = ws.distance(3)
    >>> ws.sliders[3].value = 5.0
    >>> float(ws.curve.w[3]), bool(ws.distance(3) < before)
    (5.0, True)
    """
    return WeightSliders(curve, weight_range=weight_range, index=index, figsize=figsize)


class SurfaceWeightSlider(CurveControl):
    r"""A logarithmic slider for the weight w_{i,j} of one control point of a NURBS surface.

    Use :func:`surface_weight_slider` to make one. Moving the slider replaces the surface by
    the same surface with the new weight and redraws it in 3D (matplotlib): the tessellated
    surface, its control net, and P_{i,j} circled; the status line gives the closest distance
    from the surface to P_{i,j}.

    Attributes
    ----------
    slider : ipywidgets.FloatLogSlider
        Holds w_{i,j}.
    reset : ipywidgets.Button
        Back to the original weight.
    surface : NurbsSurface
        The current surface (also ``curve``, the name the base class uses).
    original : NurbsSurface
    index : (int, int)
        (i, j) of the weighted point.
    figure : matplotlib Figure
        The last figure drawn; ``view.image.value`` is its PNG.
    """

    def __init__(self, surface, i, j, weight_range=WEIGHT_RANGE, samples=(16, 16), figsize=None):
        n, m = surface.w.shape
        self._index = (as_index(i, "i", n), as_index(j, "j", m))
        if surface.P.shape[2] != 3:
            raise ValueError(
                f"surface must lie in 3-D space (points of dimension 3), got "
                f"dimension {surface.P.shape[2]}"
            )
        self._samples = tuple(as_int(s, "samples", minimum=2) for s in samples)
        super().__init__(
            surface,
            FigureView(
                figsize=figsize or plot.STYLE["widget_figsize_3d"], subplot_kw={"projection": "3d"}
            ),
        )
        i, j = self.index
        self.slider = weight_slider(f"w_{i},{j}", surface.w[i, j], weight_range)
        self.reset = ipywidgets.Button(description="reset", layout=ipywidgets.Layout(width="80px"))
        self.controls = [self.slider, self.reset]
        self._original_distance = self.distance(surface)
        self.slider.observe(self._guarded(self._on_slider), names="value")
        self.reset.on_click(self._guarded(self._on_reset))
        self.update()

    @property
    def surface(self):
        """The current surface (read-only; also ``curve``, the base class's name)."""
        return self.curve

    @property
    def index(self):
        """(i, j) of the weighted point (read-only)."""
        return self._index

    def distance(self, surface=None):
        """The smallest distance from the (current) surface to P_{i,j}, on a sampled grid."""
        surface = self.curve if surface is None else surface
        i, j = self.index
        _, _, S = surface.sample(_DISTANCE_SAMPLES // 4, _DISTANCE_SAMPLES // 4)
        return distance_to_point(S, surface.P[i, j])

    def _weights_with(self, value):
        w = np.array(self.curve.w, dtype=float)
        w[self.index] = value
        return w

    def _on_slider(self, change):
        self._set_curve(self.curve.with_weights(self._weights_with(change["new"])))
        self.update(full=False)

    def _on_reset(self, button=None):
        self.slider.value = float(self.original.w[self.index])  # redraws through _on_slider

    def _frame(self):
        i, j = self.index
        V, F = self.curve.tessellate(*self._samples)
        d = self.distance()
        wij = self.curve.w[i, j]
        self.status.value = (
            f"w_{i},{j} = {wij:.3g}: closest distance from S(u, v) to P_{i},{j} = {d:.3f} "
            f"(with the original weights: {self._original_distance:.3f})"
        )
        title = rf"$w_{{{i},{j}}}={wij:.3g}$: distance from $S$ to $P_{{{i},{j}}}$ = {d:.3f}"
        return V[F], title

    def draw(self):
        polys, title = self._frame()
        ax = self.view.axes
        ax.clear()
        plot.plot_control_net(self.curve.P, ax=ax, highlight=self.index)
        plot.limits3d(ax, self.curve.P)
        mesh = Poly3DCollection(
            polys,
            facecolors=plot.STYLE["surface_color"],
            edgecolors=plot.STYLE["curve_color"],
            linewidths=0.3,
            alpha=0.8,
        )
        ax.add_collection3d(mesh)
        ax.set_title(title, color=plot.STYLE["textcolor"])
        ax.legend(loc="upper left", fontsize=8)
        self._artists = dict(mesh=mesh, title=ax.title)

    def _draw_moved(self):
        if self._artists is None:
            return self.draw()
        polys, title = self._frame()
        self._artists["mesh"].set_verts(polys)
        self._artists["title"].set_text(title)

    def _dynamic_artists(self):
        return [self._artists["mesh"], self._artists["title"]]

    def __repr__(self):
        i, j = self.index
        return (
            f"SurfaceWeightSlider(w_{i},{j} = {self.curve.w[i, j]:.3g} of a "
            f"{self.curve.w.shape[0]} x {self.curve.w.shape[1]} net, "
            f"degrees p={self.curve.p}, q={self.curve.q})"
        )


def surface_weight_slider(surface, i, j, weight_range=WEIGHT_RANGE, samples=(16, 16), figsize=None):
    r"""A slider for the weight w_{i,j} of one control point P_{i,j} of a NURBS surface.

    Parameters
    ----------
    surface : NurbsSurface
        In 3-D (control net of shape (n+1, m+1, 3)); it is not modified.
    i, j : int
        The control point.
    weight_range : (float, float)
        The slider's range (logarithmic, both ends > 0).
    samples : (int, int)
        The tessellation drawn: nu × nv grid points.
    figsize : (float, float), optional

    Returns
    -------
    SurfaceWeightSlider
        Display it to get the widget; ``s.slider.value = 5.0`` sets w_{i,j} and updates
        ``s.surface`` and ``s.figure``; ``s.distance()`` measures how close the surface comes
        to P_{i,j}.

    Examples
    --------
    >>> import numpy as np
    >>> from geolab import NurbsSurface
    >>> u, v = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    >>> P = np.stack([u, v, np.zeros_like(u)], axis=-1)
    >>> P[1, 2, 2] = 1.0
    >>> s = surface_weight_slider(NurbsSurface(P, np.ones((4, 4)), 2, 2), 1, 2)
    >>> before = s.distance()
    >>> s.slider.value = 4.0
    >>> bool(s.distance() < before), float(s.surface.w[1, 2])
    (True, 4.0)
    """
    return SurfaceWeightSlider(
        surface, i, j, weight_range=weight_range, samples=samples, figsize=figsize
    )
