"""Where a view's labels go: right of and above their points, none covering another.

The browser (``placeLabels`` in js/src/widget.js) and the saved picture (``View3D.picture_png``)
place them with the same rule, so a label is where the student saw it: its top left corner at
``LABEL_OFFSET`` from its point's pixel, and a label that would overlap one placed before it
moved to just below that one, until it overlaps none. Pixels count from the top left corner,
y downwards, as in the page.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: a label's top left corner from its point, in pixels (x right, y down), as in widget.js
LABEL_OFFSET = (6, -8)


def stack_labels(anchors: ArrayLike, sizes: ArrayLike) -> NDArray[np.float64]:
    """Top left corners (n, 2) for labels of ``sizes`` (n, 2: width, height) at ``anchors``
    (n, 2: their points' pixels), placed in order; none overlaps one placed before it.

    A few labels a view (tens at most): a plain loop over pairs is what the browser does too.
    """
    anchors = np.asarray(anchors, dtype=float).reshape(-1, 2)
    sizes = np.asarray(sizes, dtype=float).reshape(-1, 2)
    if len(anchors) != len(sizes):
        raise ValueError(
            f"anchors and sizes must have as many rows, got {len(anchors)}, {len(sizes)}"
        )
    placed: list[tuple[float, float, float, float]] = []
    out = np.empty_like(anchors)
    for k, ((x, y), (w, h)) in enumerate(zip(anchors, sizes, strict=True)):
        left, top = x + LABEL_OFFSET[0], y + LABEL_OFFSET[1]
        moved = True
        while moved:
            moved = False
            for b in placed:
                if left < b[2] and left + w > b[0] and top < b[3] and top + h > b[1]:
                    top = b[3] + 1
                    moved = True
        placed.append((left, top, left + w, top + h))
        out[k] = left, top
    return out
