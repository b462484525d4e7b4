"""The course end to end in Chromium, lessons 6-10: the same checks as ``test_browser.py``.

A JupyterLab server and a page of their own, so that this part runs beside lessons 1-5 on the
other xdist worker.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helpers in tests/browser/
from browser.suite import browser_part

globals().update(browser_part(6, 10, "browser-meshes"))
