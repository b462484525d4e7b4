"""Where the camera goes: the scene from a fixed direction, as large as the view allows.

One rule for the browser (``fitCamera`` in js/src/framing.js) and the saved picture
(``View3D.picture_png``), so that both show the scene alike: the camera looks along
``-direction`` with z up; the points' extent across the view is centred, and the camera stands
back just far enough that every point lies inside ``fill`` of the view's height and width (the
rest is a margin for the title and the labels). A point at offset (x, y) across the view and z
towards the camera from the target is inside when the camera's distance D satisfies
|x| <= (D - z) tan(fov/2) aspect fill and |y| <= (D - z) tan(fov/2) fill: D is the smallest such.
Fitting the points themselves, not their bounding sphere, lets a long or flat scene (the ant
beside its gizmo points, a strip) fill its view.
"""

from __future__ import annotations

import numpy as np

#: the camera's direction from the scene's centre (shared with the browser)
VIEW_DIRECTION = (1.0, -1.6, 1.1)
#: the vertical field of view of both cameras, in degrees
FOV = 35.0
#: the share of the view's height and width the scene may take
FILL = 0.8
#: the same for a view whose points or vertices can be dragged: room to drag them outwards
DRAG_FILL = 0.65


def fit_camera(X, aspect, direction=VIEW_DIRECTION, fov=FOV, fill=FILL):
    """``(target, position)``: a camera that shows every row of ``X`` (n, 3) as described above,
    for a view ``aspect`` = width / height; z is up."""
    X = np.asarray(X, dtype=float).reshape(-1, 3)
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    right = np.cross(-d, (0.0, 0.0, 1.0))
    right /= np.linalg.norm(right)
    up = np.cross(right, -d)
    if len(X) == 0:
        X = np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
    centre = 0.5 * (X.min(axis=0) + X.max(axis=0))
    rel = X - centre
    x, y, z = rel @ right, rel @ up, rel @ d
    mid_x, mid_y = 0.5 * (x.max() + x.min()), 0.5 * (y.max() + y.min())
    target = centre + mid_x * right + mid_y * up
    tan_v = np.tan(np.radians(fov) / 2) * fill
    tan_h = tan_v * aspect
    distance = max(
        float(np.max(np.abs(x - mid_x) / tan_h + z)),
        float(np.max(np.abs(y - mid_y) / tan_v + z)),
    )
    if not distance > 0:  # a single point: any distance shows it
        distance = 1.0
    return target, target + distance * d
