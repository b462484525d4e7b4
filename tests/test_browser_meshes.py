"""The course end to end in Chromium, lessons 6-10: the same checks as ``test_browser.py``.

A JupyterLab server and a page of their own, so that this part runs beside lessons 1-5 on the
other xdist worker.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helpers in tests/browser/
from browser.suite import browser_tests, lessons_of_part

LESSONS = lessons_of_part(6, 10)

pytestmark = [
    pytest.mark.skipif(not LESSONS, reason="no lessons 6-10 in notebooks/"),
    pytest.mark.xdist_group("browser-meshes"),
]

globals().update(browser_tests(LESSONS, "lessons06-10"))
