"""Does a picture show a scene? Checks on the pixels of a rendered image (PNG bytes).

A broken render is not always blank. An off-screen OpenGL context drawn from the wrong thread
gives one flat colour, a black box, or bands of colour that repeat down the picture; none of
them is what the scene looks like. :func:`picture_faults` names what is wrong with a picture
(an empty list: it looks like a scene), and :func:`pictures_differ` says whether two pictures
differ by more than noise (a slider step must change what is shown).

Used by the browser test (``tests/browser/page.py``) on what Chromium displays, and by the
widget tests on the PNG a widget sends.
"""

from __future__ import annotations

import io

import numpy as np

#: Below this standard deviation (0-255 scale, the largest of R, G, B) a picture is one colour.
MIN_SPREAD = 8.0
#: A picture whose variation lies (all but this fraction) along one direction is striped: each
#: row (or each column) is one colour.
STRIPE_FRACTION = 0.03
#: A picture whose non-blank rows repeat with a short period is banded: at most this many
#: distinct rows among every `BAND_PERIOD_LIMIT` consecutive non-blank ones, over most of it.
BAND_PERIOD_LIMIT = 64
BAND_SHARE = 0.6


def pixels(png_bytes):
    """The picture as a float (height, width, 3) array of 0-255 RGB values (alpha over white)."""
    from PIL import Image

    image = Image.open(io.BytesIO(png_bytes))
    if image.mode in ("RGBA", "LA", "P"):
        image = image.convert("RGBA")
        white = Image.new("RGBA", image.size, (255, 255, 255, 255))
        image = Image.alpha_composite(white, image)
    return np.asarray(image.convert("RGB"), dtype=float)


def _periodic_rows(a):
    """Share of the picture's rows that belong to a short repeating band pattern.

    A rendered scene has many rows that differ from all rows near them; a smeared buffer
    repeats a few rows over and over. Rows with content (not one colour) are compared
    exactly, after quantising to 16 levels.
    """
    rows = (a // 16).astype(np.uint8)
    busy = rows.reshape(len(rows), -1).std(axis=1) > 0
    content = rows[busy]
    if len(content) < 2 * BAND_PERIOD_LIMIT:
        return 0.0
    keys = np.array([hash(r.tobytes()) for r in content])
    best = 0.0
    for period in range(2, BAND_PERIOD_LIMIT + 1):
        same = np.mean(keys[period:] == keys[:-period])
        # a region of identical rows (a flat band of a real scene) matches at every period;
        # a true repeat matches at its period but not at period 1
        if same > best and np.mean(keys[1:] == keys[:-1]) < 0.5 * same:
            best = same
    return float(best) * busy.mean()


def picture_faults(png_bytes, min_spread=MIN_SPREAD):
    """What is wrong with a rendered picture, as short sentences; [] when it looks like a scene.

    Checks: not one colour (uniform, or a black box); not striped (every row, or every column,
    one colour: all but ``STRIPE_FRACTION`` of the variance along one axis); not banded (rows
    repeating with a period of 2 to ``BAND_PERIOD_LIMIT``).
    """
    a = pixels(png_bytes)
    faults = []
    spread = float(a.reshape(-1, 3).std(axis=0).max())
    if spread < min_spread:
        colour = tuple(int(round(c)) for c in a.reshape(-1, 3).mean(axis=0))
        return [f"one colour {colour} (spread {spread:.1f} < {min_spread})"]
    total = float(a.var(axis=(0, 1)).sum())
    within_rows = float((a - a.mean(axis=1, keepdims=True)).var(axis=(0, 1)).sum())
    within_cols = float((a - a.mean(axis=0, keepdims=True)).var(axis=(0, 1)).sum())
    if within_rows < STRIPE_FRACTION * total:
        faults.append(f"horizontal stripes: each row is one colour ({within_rows / total:.3f} of "
                      f"the variance within rows, < {STRIPE_FRACTION})")
    if within_cols < STRIPE_FRACTION * total:
        faults.append(f"vertical stripes: each column is one colour ({within_cols / total:.3f} "
                      f"of the variance within columns, < {STRIPE_FRACTION})")
    banded = _periodic_rows(a)
    if banded > BAND_SHARE:
        faults.append(f"banded: {banded:.2f} of its rows repeat with a short period "
                      f"(> {BAND_SHARE})")
    return faults


def pictures_differ(png_a, png_b, threshold=0.5):
    """Whether two pictures differ by more than ``threshold`` (mean absolute 0-255 difference,
    over the smaller common size)."""
    a, b = pixels(png_a), pixels(png_b)
    h, w = min(a.shape[0], b.shape[0]), min(a.shape[1], b.shape[1])
    return float(abs(a[:h, :w] - b[:h, :w]).mean()) > threshold
