r"""Lesson 6's "Try it" control: a subdivision scheme, a number of steps ℓ, open or closed.

:class:`CurveSubdivisionSteps` draws the control polygon and the polygon after ℓ steps of the
chosen scheme (:func:`geolab.subdivide_curve`), with a legend that names the level shown. It
keeps what it drew (``polygon``, ``result``) on itself, so a test can drive its controls and
check the geometry against the lesson's counts.
"""

from __future__ import annotations

import ipywidgets
import numpy as np

from ...checks import as_int, as_points
from ...splines.subdivision_curves import CURVE_SCHEMES, subdivide_curve
from .. import plot
from .base import FigureView, controls_box

__all__ = ["CurveSubdivisionSteps"]


class CurveSubdivisionSteps:
    """A scheme menu, a slider over the steps ℓ and an "open polygon" box, over one figure.

    Parameters
    ----------
    closed_polygon, open_polygon : (n+1, 2) array_like
        The polygons shown with the box unticked and ticked.
    max_steps : int, >= 1
    scheme : one of :data:`geolab.CURVE_SCHEMES`
    steps : int, the starting ℓ
    figsize : (float, float)

    Attributes
    ----------
    scheme, steps, open : the three ipywidgets controls
    view : FigureView
    polygon, result : the arrays drawn last (control polygon, polygon after ℓ steps)
    widget : ipywidgets.VBox

    Examples
    --------
    >>> import numpy as np
    >>> control = CurveSubdivisionSteps(np.eye(3)[:, :2], [[0, 0], [1, 1], [2, 0]], steps=1)
    >>> control.steps.value = 3
    >>> len(control.result), control.legend_texts()[-1]
    (24, '$\\\\ell = 3$: 24 points')
    """

    def __init__(self, closed_polygon, open_polygon, max_steps=6, scheme="cubic", steps=2,
                 figsize=(7.5, 4.4)):
        self._polygons = {False: as_points(closed_polygon, "closed_polygon"),
                          True: as_points(open_polygon, "open_polygon")}
        max_steps = as_int(max_steps, "max_steps", minimum=1)
        steps = as_int(steps, "steps", minimum=0)
        if steps > max_steps:
            raise ValueError(f"steps must be at most max_steps = {max_steps}, got {steps}")
        self.view = FigureView(figsize=figsize)
        self.scheme = ipywidgets.Dropdown(options=list(CURVE_SCHEMES), value=scheme,
                                          description="scheme")
        self.steps = ipywidgets.IntSlider(value=steps, min=0, max=max_steps,
                                          description="steps ℓ", continuous_update=True)
        self.open = ipywidgets.Checkbox(value=False, description="open polygon")
        for control in (self.scheme, self.steps, self.open):
            control.observe(self.redraw, names="value")
        self.widget = ipywidgets.VBox([controls_box([self.scheme, self.steps, self.open]),
                                       self.view.image])
        self.redraw()

    def redraw(self, change=None):
        """Draw the polygon after ℓ steps of the chosen scheme (called by every control)."""
        opened = bool(self.open.value)
        self.polygon = self._polygons[opened]
        ell = int(self.steps.value)
        self.result = subdivide_curve(self.polygon, self.scheme.value, ell, closed=not opened)
        ax = self.view.axes
        ax.clear()
        plot.plot_subdivision_levels([self.polygon, self.result], closed=not opened, ax=ax,
                                     steps=[0, ell],
                                     title=f"{self.scheme.value}, {'open' if opened else 'closed'}"
                                           f": {ell} steps, {len(self.result)} points")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9)
        # lay the axes out again for every picture: the open polygon's ticks and the legend
        # take other widths than the closed one's, and a fixed layout would cut them off
        self.view.figure.set_layout_engine("constrained")
        self.view.render()

    def legend_texts(self):
        """The legend's entries of the last picture, top to bottom."""
        return [t.get_text() for t in self.view.axes.get_legend().get_texts()]

    def _ipython_display_(self):
        from IPython.display import display

        display(self.widget)


def _image_array(png):
    """The PNG bytes of a widget's image as an (h, w, channels) uint8 array (for tests)."""
    import io

    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)))
