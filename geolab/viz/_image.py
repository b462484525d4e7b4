"""The picture widget in which geolab's views show their PNG renderings (private helper).

Shared by the matplotlib widgets (:mod:`geolab.viz.widgets`) and the pyvista views that render
to an image (:mod:`geolab.viz.scene.loop`). ipywidgets is imported on the first call only.
"""

from __future__ import annotations

from typing import Any


def png_image(width: int, **kwargs: Any) -> Any:
    """An ``ipywidgets.Image`` for PNG bytes, shown at most ``width`` pixels wide.

    The picture fills the cell's width up to its own size and is never stretched: in a
    narrower cell it shrinks, keeping its proportions. Its margin is 0, because a widget's
    default margin would push a 100 % wide image a few pixels out of its cell. ``kwargs``
    (for example ``value``) go on to the widget.

    Examples
    --------
    >>> image = png_image(480)
    >>> image.format, image.layout.width, image.layout.max_width
    ('png', '100%', '480px')
    """
    import ipywidgets

    return ipywidgets.Image(
        format="png",
        layout=ipywidgets.Layout(
            width="100%",
            max_width=f"{width}px",
            height="auto",
            object_fit="contain",
            margin="0",
        ),
        **kwargs,
    )
