r"""Sliders for the procedural deformations of lesson 10: stretch, taper, twist and bend a mesh.

:func:`deformation_sliders` shows a triangle mesh in a matplotlib 3D view and gives each of the
four deformations of :mod:`geolab.meshes.deformation` a slider for its amount (plus a range slider for
the bent region and a check box for keeping the volume when stretching). The deformations are
applied one after the other, always to the original mesh and about the same centre, in the
order of :data:`DEFORMATION_ORDER` (stretch, taper, twist, bend; the order matters, since
these maps do not commute in general). A redraw moves only the mesh (blitting over a kept
background), so a drag stays fluid on meshes of a few thousand faces.

The sliders never offer an amount the functions refuse: the taper's range follows the
stretch (``taper_limits`` of the stretched mesh) and the bend's range follows the three
others and the region (``bend_limits``), each kept a tenth inside the limit (the thinnest
cross-section keeps at least a tenth of its size, and the inner side of a bend at least a
tenth of its length). A value refused all the same (from code, or a stale value from the
browser) follows the course-wide rule of :class:`~geolab.viz.widgets.base.RefusalGuard`.
"""

from __future__ import annotations

import ipywidgets
import numpy as np
from matplotlib.ticker import MaxNLocator
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from ...checks import as_choice, as_faces, as_float_array, as_vertices
from ...meshes import deformation
from .. import plot
from .base import (
    FigureView,
    RefusalGuard,
    _Blit,
    _ShownFigure,
    float_slider,
    set_slider_range,
    slider_look,
)

#: The order in which :class:`DeformationSliders` applies the deformations.
DEFORMATION_ORDER = ("stretch", "taper", "twist", "bend")

#: How far inside a refusal limit a slider stops: the fraction of the limit it may reach.
SAFE_FRACTION = 0.9

#: Direction of the light that shades the faces (towards the viewer, from the upper left).
_LIGHT = np.array([-0.4, -0.6, 0.7]) / np.linalg.norm([-0.4, -0.6, 0.7])


def default_ranges(length):
    """Slider ranges for a mesh of ``length`` along the axis: one full turn of twist over the
    length, a bend up to a full circle, a taper that scales the ends by 0.1 to 1.9, a stretch
    from half to double the length."""
    return {
        "stretch": (-0.5, 1.0),
        "taper": (-1.8 / length, 1.8 / length),
        "twist": (-2 * np.pi / length, 2 * np.pi / length),
        "bend": (-2 * np.pi / length, 2 * np.pi / length),
    }


def shaded_colors(V, F, base="#8fb3de"):
    """One RGBA colour per face: ``base`` darkened by the angle between its normal and the light.

    Both sides are lit alike (|n·l|), so a face seen from behind is not black.
    """
    from matplotlib.colors import to_rgba

    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    length = np.linalg.norm(n, axis=1)
    n = n / np.where(length > 0, length, 1.0)[:, None]
    light = 0.5 + 0.5 * np.abs(n @ _LIGHT)
    rgba = np.tile(np.array(to_rgba(base)), (len(F), 1))
    rgba[:, :3] *= light[:, None]
    return rgba


class DeformationSliders(RefusalGuard, _ShownFigure):
    r"""A mesh in 3D and a slider per deformation amount; use :func:`deformation_sliders`.

    Attributes
    ----------
    sliders : dict of str -> ipywidgets.FloatSlider
        ``sliders["twist"]`` holds the twist rate k (radians per unit length), ``"bend"`` the
        bending rate (1/radius), ``"taper"`` the taper rate, ``"stretch"`` the relative change
        in length e.
    region : ipywidgets.FloatRangeSlider
        The positions (lo, hi) along the axis between which the mesh is bent (absolute
        coordinates, after the stretch, taper and twist). At its full range (the default)
        the whole mesh is bent, however far a stretch has lengthened it. Its value is shown
        in ``region_readout`` (the slider's own readout is too narrow for two numbers).
    ranges : dict of str -> (float, float)
        The ranges asked for (:func:`default_ranges`, updated by ``ranges``); a slider shows
        the part of its range that the functions accept for the current other amounts
        (``sliders[name].min``, ``.max``).
    message : ipywidgets.HTML
        Empty, or the message of the last refused value.
    preserve_volume : ipywidgets.Checkbox
        Stretch with the cross-section scaled by 1/sqrt(1 + e), keeping the volume.
    reset : ipywidgets.Button
    V : ndarray, shape (#V, 3)
        The current deformed vertices (the faces F never change).
    original, F : the mesh the control was made with
    center : ndarray, shape (3,)
        The centre of every deformation (the original mesh's bounding-box centre by default).
    figure : matplotlib Figure; ``image_bytes()`` is its last rendering as PNG
    redraws : int
    """

    def __init__(self, V, F, axis="z", center=None, ranges=None, title=None, figsize=None):
        self.original = as_vertices(V)
        self.F = as_faces(F, len(self.original))
        self.axis = as_choice(axis, "axis", tuple(deformation.AXES))
        a = deformation.AXES[self.axis][0]
        self.center = (
            0.5 * (self.original.min(axis=0) + self.original.max(axis=0))
            if center is None
            else as_float_array(center, "center", ndim=1)
        )
        if self.center.shape != (3,):
            raise ValueError(f"center must be one 3-D point, shape (3,), got {self.center.shape}")
        lo, hi = float(self.original[:, a].min()), float(self.original[:, a].max())
        if not hi > lo:
            raise ValueError(f"V must have an extent along the axis {self.axis!r}, got none")
        self.length = hi - lo
        chosen = default_ranges(self.length)
        if ranges is not None:
            unknown = set(ranges) - set(chosen)
            if unknown:
                raise ValueError(
                    f"ranges has unknown deformations {sorted(unknown)}; expected "
                    f"some of {list(DEFORMATION_ORDER)}"
                )
            chosen.update({name: tuple(float(x) for x in r) for name, r in ranges.items()})
        self.ranges = chosen
        self.title = title
        self._init_refusals()
        for name, (r_lo, r_hi) in chosen.items():
            if not (np.isfinite(r_lo) and np.isfinite(r_hi) and r_lo < 0.0 < r_hi):
                raise ValueError(
                    f"ranges[{name!r}] must be finite (lo, hi) with lo < 0 < hi "
                    f"(0 is the rest pose), got {(r_lo, r_hi)}"
                )
        self.sliders = {
            # fixed point: a rest value the browser computes as min + k step (-5.55e-17)
            # reads 0.0000, not a number too wide for the readout
            name: float_slider(name, 0.0, *chosen[name], anchor=0.0, readout_format=".4f")
            for name in DEFORMATION_ORDER
        }
        self.region = ipywidgets.FloatRangeSlider(
            description="bend region",
            value=(lo, hi),
            min=lo,
            max=hi,
            step=self.length / 200,
            readout=False,
            **slider_look(),
        )
        self.region_readout = ipywidgets.HTML()
        self.preserve_volume = ipywidgets.Checkbox(
            value=False, description="preserve volume", indent=False
        )
        self._followers = []
        self.reset = ipywidgets.Button(description="reset", layout=ipywidgets.Layout(width="80px"))
        self.status = ipywidgets.HTML()
        self.view = FigureView(figsize=figsize or (6.5, 5.5), subplot_kw={"projection": "3d"})
        self._blit = _Blit(self.view)
        self._artists = None
        self._syncing = False
        self.redraws = 0
        self.V = self.original.copy()
        self._fit_ranges()
        self._limits = self._extreme_points()
        for widget in (*self.sliders.values(), self.region, self.preserve_volume):
            widget.observe(self._guarded(self._on_change), names="value")
        self.reset.on_click(self._guarded(self._on_reset))
        self._widget = None
        self.update()

    # -- state ---------------------------------------------------------------------------
    @property
    def amounts(self):
        """The current amounts, a dict in the order they are applied."""
        return {name: float(self.sliders[name].value) for name in DEFORMATION_ORDER}

    def deformed(self, amounts=None, region=None, preserve_volume=None):
        """The original vertices with the given (default: current) settings applied.

        ``region=None`` takes the region slider's value, or the whole mesh when the slider
        spans its full range.
        """
        amounts = (
            self.amounts
            if amounts is None
            else {**dict.fromkeys(DEFORMATION_ORDER, 0.0), **amounts}
        )
        if region is None:
            region = tuple(self.region.value)
            if region == (self.region.min, self.region.max):
                region = None  # the whole range: bend all of the (stretched) mesh
        keep = self.preserve_volume.value if preserve_volume is None else preserve_volume
        X = self.original
        X = deformation.stretch(X, amounts["stretch"], self.axis, self.center, keep)
        X = deformation.taper(X, amounts["taper"], self.axis, self.center)
        X = deformation.twist(X, amounts["twist"], self.axis, self.center)
        X = deformation.bend(X, amounts["bend"], self.axis, self.center, region=region)
        return X

    def set_amounts(self, **amounts):
        """Set several amounts at once, with one redraw: ``set_amounts(twist=0.5, bend=0.2)``.

        The amounts are set in the order of application, each slider's range fitted to the
        ones before it; an amount the functions refuse raises a ``ValueError`` (naming it)
        before anything changes, and one outside its slider's range is clipped to it.
        """
        unknown = set(amounts) - set(DEFORMATION_ORDER)
        if unknown:
            raise ValueError(
                f"unknown deformations {sorted(unknown)}; expected some of "
                f"{list(DEFORMATION_ORDER)}"
            )
        target = {**self.amounts, **{name: float(value) for name, value in amounts.items()}}
        self.deformed(target)  # refuses before any slider moves
        self._syncing = True
        try:
            for name in DEFORMATION_ORDER:
                if name in amounts:
                    self.sliders[name].value = target[name]
                self._fit_ranges(after=name)
        finally:
            self._syncing = False
        self._on_change()

    def _region_or_none(self):
        region = tuple(self.region.value)
        return None if region == (self.region.min, self.region.max) else region

    def _safe(self, limits, name):
        """The requested range of ``name`` cut to SAFE_FRACTION of the open interval."""
        lo, hi = self.ranges[name]
        return max(lo, SAFE_FRACTION * limits[0]), min(hi, SAFE_FRACTION * limits[1])

    def _fit_ranges(self, skip=None, after=None):
        """Cut the taper and bend sliders to the amounts accepted for the current others.

        Each range depends only on the deformations applied before it, so they are fitted in
        the order of application, and a value outside its new range is clipped (by the
        slider) before the next range is computed. ``skip`` (a slider) keeps its range: the
        one whose value is being tried (a refused value then raises, from the function).
        ``after`` (a name) fits only the sliders applied after it.
        """
        o, keep = self.center, self.preserve_volume.value
        later = (
            DEFORMATION_ORDER[DEFORMATION_ORDER.index(after) + 1 :] if after else DEFORMATION_ORDER
        )
        syncing, self._syncing = self._syncing, True
        try:
            X = deformation.stretch(
                self.original, self.sliders["stretch"].value, self.axis, o, keep
            )
            if "taper" in later and self.sliders["taper"] is not skip:
                set_slider_range(
                    self.sliders["taper"],
                    *self._safe(deformation.taper_limits(X, self.axis, o), "taper"),
                )
            X = deformation.taper(X, self.sliders["taper"].value, self.axis, o)
            X = deformation.twist(X, self.sliders["twist"].value, self.axis, o)
            if "bend" in later and self.sliders["bend"] is not skip:
                limits = deformation.bend_limits(X, self.axis, o, region=self._region_or_none())
                set_slider_range(self.sliders["bend"], *self._safe(limits, "bend"))
        finally:
            self._syncing = syncing

    def _on_change(self, change=None):
        if self._syncing:
            return
        owner = change.get("owner") if isinstance(change, dict) else None
        self._fit_ranges(skip=owner)
        self.V = self.deformed()  # a refused amount raises here, before V changes
        self.update(full=False)

    def _on_reset(self, button=None):
        self._syncing = True
        try:
            for slider in self.sliders.values():
                slider.value = 0.0
            self.region.value = (self.region.min, self.region.max)
            self.preserve_volume.value = False
        finally:
            self._syncing = False
        self._on_change()

    def _extreme_points(self):
        """Vertices of the mesh at the ends of every slider, to fix the view's limits once."""
        samples = [self.original]
        for name in DEFORMATION_ORDER:
            for value in (self.sliders[name].min, self.sliders[name].max):
                samples.append(self.deformed({name: value}, preserve_volume=False))
        X = np.concatenate(samples)
        # A margin of a twentieth of the largest extent: the view's box holds the mesh with
        # room to spare (a face exactly at a limit pokes out of the drawn box in perspective).
        lo, hi = X.min(axis=0), X.max(axis=0)
        pad = 0.05 * float(np.max(hi - lo))
        return np.array([lo - pad, hi + pad])

    # -- drawing -------------------------------------------------------------------------
    def _frame(self):
        amounts = self.amounts
        a = deformation.AXES[self.axis][0]
        parts = [f"{name} = {value:.3f}" for name, value in amounts.items()]
        length = float(np.ptp(self.V[:, a]))
        self.status.value = (
            ", ".join(parts) + f"; extent along {self.axis}: {length:.3f} (was {self.length:.3f})"
        )
        r_lo, r_hi = self.region.value
        whole = " (the whole mesh)" if self._region_or_none() is None else ""
        self.region_readout.value = f"bend region: {self.axis} from {r_lo:.4g} to {r_hi:.4g}{whole}"
        title = self.title or "procedural deformation"
        return self.V[self.F], shaded_colors(self.V, self.F), title

    def draw(self):
        polys, colors, title = self._frame()
        ax = self.view.axes
        ax.clear()
        plot.surfaces._axes3d(ax)
        mesh = Poly3DCollection(
            polys, facecolors=colors, edgecolors=plot.STYLE["curve_color"], linewidths=0.15
        )
        ax.add_collection3d(mesh)
        plot.limits3d(ax, self._limits)
        # A low eye (15 degrees, matplotlib's default is 30): the top of a tall mesh in the
        # middle of the box then stays below the box's back edge, inside the drawn box.
        ax.view_init(elev=15, azim=-60)
        ax.set_box_aspect(ax.get_box_aspect(), zoom=0.8)  # room for the axis labels below
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # few ticks: a thin side stays readable
            axis.set_major_locator(MaxNLocator(3))
        ax.set_title(title, color=plot.STYLE["textcolor"])
        self._artists = dict(mesh=mesh)

    def update(self, full=True):
        """Redraw everything (``full``), or blit the moved mesh over the kept background."""
        if full or self._artists is None:
            self.draw()
            self.view.render()
            self._blit.reset()
        else:
            polys, colors, _ = self._frame()
            self._artists["mesh"].set_verts(polys)
            self._artists["mesh"].set_facecolor(colors)
            self._blit([self._artists["mesh"]])
        self.redraws += 1
        for follower in self._followers:
            follower()

    def follow(self, callback):
        """Call ``callback()`` after every redraw (a slider, reset, :meth:`set_amounts`), once
        ``V`` holds the new mesh: how another view of the same deformation keeps up."""
        self._followers.append(callback)

    @property
    def widget(self):
        if self._widget is None:
            controls = ipywidgets.VBox(
                [
                    *self.sliders.values(),
                    self.region,
                    self.region_readout,
                    self.preserve_volume,
                    self.reset,
                ]
            )
            self._widget = ipywidgets.HBox(
                [controls, ipywidgets.VBox([self.view.image, self.status, self.message])]
            )
        return self._widget

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        bundle["text/plain"] = repr(self)
        return bundle

    def __repr__(self):
        amounts = ", ".join(f"{k}={v:.3g}" for k, v in self.amounts.items())
        return (
            f"DeformationSliders({len(self.original)} vertices, {len(self.F)} faces, "
            f"axis={self.axis!r}: {amounts})"
        )


def deformation_sliders(V, F, axis="z", center=None, ranges=None, title=None, figsize=None):
    r"""Sliders for stretch, taper, twist and bend of the mesh (V, F), with a 3D view.

    Parameters
    ----------
    V : array_like, shape (#V, 3)
    F : array_like of int, shape (#F, 3)
    axis : {"x", "y", "z"}
        The axis along which every deformation acts.
    center : array_like, shape (3,), optional
        The centre of every deformation; the bounding-box centre of V if None.
    ranges : dict, optional
        ``{"twist": (lo, hi), ...}``, replacing some of :func:`default_ranges`.
    title : str, optional
    figsize : (float, float), optional

    Returns
    -------
    DeformationSliders
        Display it to get the widget; ``d.sliders["twist"].value = 0.5`` twists and updates
        ``d.V`` and ``d.figure``.

    Examples
    --------
    >>> from geolab import bar, twist
    >>> V, F = bar()
    >>> d = deformation_sliders(V, F)
    >>> d.sliders["twist"].value = 0.5
    >>> bool(np.allclose(d.V, twist(V, 0.5)))
    True
    """
    return DeformationSliders(
        V, F, axis=axis, center=center, ranges=ranges, title=title, figsize=figsize
    )
