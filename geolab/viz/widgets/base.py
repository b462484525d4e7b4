r"""Building blocks of the geolab widgets: a figure shown as an image, sliders, a control base.

:class:`FigureView` keeps one matplotlib figure that pyplot does not track and shows it as a
PNG in an ``ipywidgets.Image``, redrawn in place. :class:`_Blit` makes a redraw cheaper still
by keeping a bitmap of everything that does not move and drawing only the moving artists over
it. :func:`float_slider` is a slider in the shared look, and :class:`CurveControl` is the base
of every control: it owns the current curve, the view and a status line, and a subclass only
builds its widgets and says how to draw.
"""

from __future__ import annotations

import io

import ipywidgets
import numpy as np

from ...checks import as_int
from .. import plot
from .._image import png_image

#: Number of slider steps across a slider's range.
SLIDER_STEPS = 400


class FigureView:
    """A matplotlib figure shown as a PNG inside an ``ipywidgets.Image``, redrawn in place.

    Parameters
    ----------
    nrows, ncols : int
        The axes grid, as for :func:`geolab.viz.plot.new_figure`.
    **kwargs
        Passed on to :func:`geolab.viz.plot.new_figure` (``figsize``, ``gridspec_kw``, ...).

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        Not tracked by pyplot, so it is never shown twice or leaked by repeated redraws.
    axes : Axes or array of Axes
    image : ipywidgets.Image
        Holds the last rendering (``image.value`` is PNG bytes).
    """

    def __init__(self, nrows=1, ncols=1, **kwargs):
        self.figure, self.axes = plot.new_figure(nrows, ncols, managed=False, **kwargs)
        width = round(self.figure.get_figwidth() * self.figure.dpi)
        self.image = png_image(width)  # never wider than the cell, nor than the figure

    def render(self):
        """Draw the figure into ``self.image`` and return the PNG bytes.

        The first rendering lays the axes out (constrained layout); later ones keep that
        layout, which makes a redraw several times faster and keeps the picture still.
        """
        buf = io.BytesIO()
        # Light compression: the PNG is encoded on every slider step, and speed matters more
        # than a few kilobytes on the wire.
        self.figure.savefig(
            buf,
            format="png",
            facecolor=self.figure.get_facecolor(),
            pil_kwargs={"compress_level": 1},
        )
        if self.figure.get_layout_engine() is not None:
            # None (not "none", whose placeholder engine still makes savefig draw twice)
            self.figure.set_layout_engine(None)
        self.image.value = buf.getvalue()
        return self.image.value


def slider_look():
    """The options every geolab slider shares: live updates, a wide label, a fixed width."""
    return dict(
        continuous_update=True,
        style={"description_width": "initial"},
        layout=ipywidgets.Layout(width="260px"),
    )


def controls_box(children):
    """A row of controls that wraps onto further rows when the cell is too narrow for it."""
    return ipywidgets.HBox(
        list(children),
        layout=ipywidgets.Layout(
            flex_flow="row wrap", align_items="center", width="100%", max_width="100%"
        ),
    )


def grid_step(lo, hi, steps=SLIDER_STEPS):
    """The largest "round" step (1, 2, 2.5 or 5 times a power of ten) that cuts [lo, hi] into at
    least ``steps`` steps.

    A slider's front end snaps every value to ``min + k * step``: with a round step and a
    ``min`` on that grid, round values (0, 0.3, ...) are grid points and show as themselves.

    Examples
    --------
    >>> grid_step(-0.5, 1.0), grid_step(-0.45, 0.45), grid_step(0.0, 2 * 3.14159)
    (0.0025, 0.002, 0.01)
    """
    lo, hi = float(lo), float(hi)
    if not (np.isfinite(lo) and np.isfinite(hi) and hi > lo):
        raise ValueError(f"a slider range must be finite with hi > lo, got [{lo}, {hi}]")
    raw = (hi - lo) / as_int(steps, "steps", minimum=1)
    power = 10.0 ** np.floor(np.log10(raw))
    mantissa = max(m for m in (1.0, 2.0, 2.5, 5.0) if m * power <= raw * (1 + 1e-12))
    return float(mantissa * power)


def grid_range(lo, hi, step, anchor=0.0):
    """The widest [lo', hi'] inside [lo, hi] whose ends are ``anchor`` plus whole steps.

    Examples
    --------
    >>> grid_range(-1.5708, 1.5708, 0.005)
    (-1.57, 1.57)
    """

    def on_grid(x):  # anchor + k step, rounded so that 0.3 prints as 0.3
        return float(np.round(x, max(0, int(-np.floor(np.log10(step))) + 8)))

    k_lo = np.ceil((lo - anchor) / step - 1e-9)
    k_hi = np.floor((hi - anchor) / step + 1e-9)
    if not k_hi > k_lo:
        raise ValueError(
            f"the range [{lo}, {hi}] holds no two points of the grid {anchor} + k * {step}"
        )
    return on_grid(anchor + k_lo * step), on_grid(anchor + k_hi * step)


def float_slider(description, value, lo, hi, steps=SLIDER_STEPS, anchor=None, **kwargs):
    """A ``FloatSlider`` in the shared look, with about ``steps`` steps across ``[lo, hi]``.

    The step is round (:func:`grid_step`) and the ends lie on the grid through ``anchor``
    (default: ``value``, clipped into the range), narrowed to fit inside [lo, hi]: the slider
    never offers a value outside [lo, hi], and the anchor (a rest value) is one of its
    positions, so the front end does not snap it to a neighbour.
    """
    lo, hi = float(lo), float(hi)
    if not hi > lo:
        raise ValueError(f"slider range for {description!r} must have hi > lo, got [{lo}, {hi}]")
    step = grid_step(lo, hi, steps)
    value = float(np.clip(value, lo, hi))
    lo, hi = grid_range(lo, hi, step, value if anchor is None else float(anchor))
    options = dict(
        description=description,
        min=lo,
        max=hi,
        step=step,
        value=float(np.clip(value, lo, hi)),
        readout_format=".2f",
        **slider_look(),
    )
    options.update(kwargs)
    return ipywidgets.FloatSlider(**options)


def set_slider_range(slider, lo, hi, anchor=0.0):
    """Narrow or widen a ``FloatSlider`` to the grid points of its step inside [lo, hi].

    The value is clipped into the new range (by the slider). min and max are set in an order
    that never makes min > max on the way.
    """
    lo, hi = grid_range(lo, hi, slider.step, anchor)
    if lo > slider.max:
        slider.max, slider.min = hi, lo
    else:
        slider.min, slider.max = lo, hi


class RefusalGuard:
    """The course-wide rule for widget callbacks: a refused value never freezes a control.

    Wrap every callback with :meth:`_guarded`. When the mathematics refuses a value (it raises
    ``ValueError`` before changing anything), the wrapper

    * shows the message in :attr:`message`, under the picture,
    * leaves the state and the picture as they were (the last valid ones), and
    * puts the widget that sent the value back to its previous value, so that the sliders
      always show the state drawn and every later move works from a valid state.

    The next accepted change clears the message. :attr:`refusals` counts the refused values.
    """

    def _init_refusals(self):
        self.message = ipywidgets.HTML(layout=ipywidgets.Layout(margin="2px 0 0 0"))
        self.refusals = 0
        self._reverting = False

    def _guarded(self, callback):
        """``callback`` wrapped by the rule above (for ``observe`` and ``on_click``)."""

        def guarded(change=None):
            if self._reverting:
                return None
            try:
                result = callback(change)
            except ValueError as error:
                self._refuse(error, change)
                return None
            self.message.value = ""
            return result

        guarded.__name__ = getattr(callback, "__name__", "callback")
        guarded.__doc__ = getattr(callback, "__doc__", None)
        return guarded

    def _refuse(self, error, change=None):
        import html

        self.refusals += 1
        what = ""
        if isinstance(change, dict) and "owner" in change and "old" in change:
            owner = change["owner"]
            name = getattr(owner, "description", "") or "value"
            what = f"{html.escape(str(name))} = {html.escape(_short(change['new']))} refused; "
            self._reverting = True
            try:
                owner.value = change["old"]
            finally:
                self._reverting = False
        self.message.value = (
            f'<span style="color:#b00020">{what}{html.escape(str(error))} '
            f"(the picture shows the last accepted values)</span>"
        )


def _short(value):
    if isinstance(value, (tuple, list)):
        return "(" + ", ".join(_short(v) for v in value) + ")"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


class _ShownFigure:
    """What a control that draws into a :class:`FigureView` (its ``view``) shows: the figure
    and the PNG of its last rendering."""

    @property
    def figure(self):
        """The matplotlib figure the control draws."""
        return self.view.figure

    def image_bytes(self):
        """The PNG shown by the widget (the last rendering of :attr:`figure`)."""
        return bytes(self.view.image.value)


class CurveControl(RefusalGuard, _ShownFigure):
    """Base for controls that change a curve from sliders and redraw a figure.

    Subclasses set ``self.curve`` and build their widgets, list the widgets in
    ``self.controls``, and implement :meth:`draw`; they call :meth:`update` when the curve
    changed. ``self.widget`` (a ``VBox``) is what a notebook displays, and an instance displays
    itself directly (``mover`` as the last line of a cell shows the widget).

    Subclasses whose slider steps move only a few artists return them from
    :meth:`_dynamic_artists`; :meth:`update` then blits them (one implementation for every
    control). The state a user may not write (``curve``, ``original``, ``view``, ``redraws``,
    and a subclass's ``index``) is read-only; subclasses change the curve with
    :meth:`_set_curve`.

    Every callback a subclass registers goes through :meth:`_guarded` (the course-wide rule
    of :class:`RefusalGuard`): a refused value shows its message under the picture and changes
    nothing.

    Attributes
    ----------
    curve : the current curve (read-only)
    original : the curve the control was created with (read-only)
    view : FigureView (read-only)
    status : ipywidgets.HTML, a line of text under the figure
    widget : ipywidgets.VBox
    figure : matplotlib Figure (``view.figure``), the last figure drawn
    redraws : int, how many times the figure was drawn (read-only)
    """

    def __init__(self, curve, view):
        self._original = curve
        self._curve = curve
        self._view = view
        self.status = ipywidgets.HTML()
        self._init_refusals()
        self.controls = []
        self._redraws = 0
        self._widget = None
        self._artists = None  # what a slider step moves, set by draw() (None: draw everything)
        self._blit = _Blit(view)

    # -- read-only state: a user changes it through the widgets, never by assignment ----------
    @property
    def curve(self):
        """The current curve (read-only: move a slider, or call a method, to change it)."""
        return self._curve

    @property
    def original(self):
        """The curve the control was made with (read-only)."""
        return self._original

    @property
    def view(self):
        """The :class:`FigureView` the control draws into (read-only)."""
        return self._view

    @property
    def redraws(self):
        """How many times the figure was drawn (read-only)."""
        return self._redraws

    def _set_curve(self, curve):
        self._curve = curve

    @property
    def P(self):
        """The current control points, shape (n+1, d) (read-only)."""
        return self.curve.P

    @property
    def widget(self):
        """The control as one ipywidgets box: the controls (wrapping onto more rows in a
        narrow cell, never clipped), the figure, the status line."""
        if self._widget is None:
            self._widget = ipywidgets.VBox(
                [controls_box(self.controls), self.view.image, self.status, self.message],
                layout=ipywidgets.Layout(width="100%", max_width="100%"),
            )
        return self._widget

    def draw(self):  # pragma: no cover - abstract
        """Draw the whole figure for the current state."""
        raise NotImplementedError

    def _draw_moved(self):
        """Update the figure after a slider move; by default, draw everything again."""
        self.draw()

    def _dynamic_artists(self):
        """The artists a slider step changes, to be blitted over a kept background; None (the
        default) renders the whole figure on every step instead."""
        return None

    def update(self, full=True):
        """Redraw the figure for the current state and render it into the image.

        ``full=True`` (or before the first drawing) draws everything and renders the figure.
        ``full=False`` (a slider moved) lets a subclass update only what changed
        (:meth:`_draw_moved`); if it names the changed artists (:meth:`_dynamic_artists`),
        the step is blitted: the unchanging part of the figure (axes, ticks, legends) is
        rendered once and kept as a bitmap, and only those artists are drawn over it before
        the PNG is encoded, several times faster than rendering the figure.
        """
        if full or self._artists is None:
            self.draw()
            self.view.render()  # the first rendering also fixes the layout
            self._blit.reset()
        else:
            self._draw_moved()
            dynamic = self._dynamic_artists()
            if dynamic is None:
                self.view.render()
            else:
                self._blit(dynamic)
        self._redraws += 1

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        # A short, stable plain-text form (the default one lists every child widget).
        bundle["text/plain"] = repr(self)
        return bundle


class _Blit:
    """Redraw a few artists of a :class:`FigureView` over a kept bitmap of all the others.

    The first call renders the figure without the given artists and keeps that bitmap; each
    call then restores it, draws the artists (projecting 3D ones first) and encodes the PNG.
    Call :meth:`reset` after anything else in the figure changed.
    """

    def __init__(self, view):
        self.view = view
        self.background = None

    def reset(self):
        self.background = None

    def __call__(self, dynamic):
        from PIL import Image

        figure = self.view.figure
        canvas = figure.canvas
        if self.background is None:
            for artist in dynamic:  # left out of this one drawing, to get the background
                artist.set_animated(True)
            canvas.draw()
            self.background = canvas.copy_from_bbox(figure.bbox)
            for artist in dynamic:  # a plain savefig (showing .figure) draws them all again
                artist.set_animated(False)
        canvas.restore_region(self.background)
        for artist in dynamic:
            if hasattr(artist, "do_3d_projection"):
                artist.do_3d_projection()
            figure.draw_artist(artist)
        buf = io.BytesIO()
        pixels = np.asarray(canvas.buffer_rgba())
        Image.fromarray(pixels).save(buf, format="png", compress_level=1)  # as FigureView
        self.view.image.value = buf.getvalue()
        return self.view.image.value
